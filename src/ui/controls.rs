//! The shell's controls sized for the layout (a finger wide on a touch screen), and a note of
//! where each frame drew them and the canvases: the page exports it (`pixelstep_layout`) so
//! that the browser test can check that nothing is clipped, and the UI tests read it too.

use egui::{Context, Id, Rect, Response, Ui, Vec2};

use super::layout::Layout;

/// One control as drawn.
#[derive(Clone, Debug, PartialEq)]
pub struct Control {
    /// Its visible text.
    pub name: String,
    /// Where it was drawn (points).
    pub rect: Rect,
    /// Whether it could be used.
    pub enabled: bool,
}

/// What one frame drew: its layout, the shell's controls and the canvases.
#[derive(Clone, Debug, PartialEq)]
pub struct Drawn {
    /// The layout the frame used.
    pub layout: Layout,
    /// The shell's controls outside scrolled areas (points).
    pub controls: Vec<Control>,
    /// The canvas areas (points): one, or two side by side.
    pub canvases: Vec<Rect>,
    /// Where the open tab's contents were shown (points), when a tab is open.
    pub sheet: Option<Rect>,
    /// Places that are not the shell's controls (points): a grid's corner pixels, a listing
    /// line's number, a step in the list behind a pixel, which may be small or scrolled out
    /// of view. The browser test finds them by name.
    pub places: Vec<Control>,
}

fn key() -> Id {
    Id::unique("pixelstep drawn")
}

/// Starts a frame's note with its layout, and sizes the controls for it.
pub fn begin(ctx: &Context, layout: Layout) {
    let drawn = Drawn {
        layout,
        controls: Vec::new(),
        canvases: Vec::new(),
        sheet: None,
        places: Vec::new(),
    };
    ctx.data_mut(|d| d.insert_temp(key(), drawn));
}

/// Sizes every widget for the layout, menus and pop-ups too: on touch, at least a finger high
/// with room between them; otherwise egui's own sizes. Changes the style only when the target
/// changes.
pub fn size_for_touch(ctx: &Context, layout: &Layout) {
    let sized = Id::unique("pixelstep sized for");
    if ctx.data(|d| d.get_temp::<f32>(sized)) == Some(layout.target) {
        return;
    }
    ctx.data_mut(|d| d.insert_temp(sized, layout.target));
    let target = layout.target;
    ctx.all_styles_mut(|style| {
        let plain = egui::style::Spacing::default();
        let s = &mut style.spacing;
        if target > 0.0 {
            s.interact_size = Vec2::splat(target);
            s.button_padding = Vec2::new(12.0, 6.0);
            s.item_spacing = Vec2::new(10.0, 8.0);
            s.icon_width = 24.0;
            s.icon_width_inner = 14.0;
        } else {
            s.interact_size = plain.interact_size;
            s.button_padding = plain.button_padding;
            s.item_spacing = plain.item_spacing;
            s.icon_width = plain.icon_width;
            s.icon_width_inner = plain.icon_width_inner;
        }
    });
}

/// The layout of the frame being drawn (the default wide one before the first).
pub fn layout(ctx: &Context) -> Layout {
    ctx.data(|d| d.get_temp::<Drawn>(key()))
        .map_or_else(|| Layout::decide(1280.0, 800.0, false, false), |d| d.layout)
}

/// What the frame has drawn so far (all of it, once the frame is over).
pub fn drawn(ctx: &Context) -> Option<Drawn> {
    ctx.data(|d| d.get_temp::<Drawn>(key()))
}

/// Notes control `name` drawn as `response`, and hands the response back.
pub fn note(ui: &Ui, name: &str, response: Response) -> Response {
    push(
        ui.ctx(),
        Control {
            name: name.to_owned(),
            rect: response.rect,
            enabled: response.enabled(),
        },
    );
    response
}

fn push(ctx: &Context, control: Control) {
    ctx.data_mut(|d| {
        if let Some(mut drawn) = d.get_temp::<Drawn>(key()) {
            drawn.controls.push(control);
            d.insert_temp(key(), drawn);
        }
    });
}

/// Notes a place drawn in `rect` under `name` (see [`Drawn::places`]).
pub fn note_place(ctx: &Context, name: &str, rect: Rect) {
    ctx.data_mut(|d| {
        if let Some(mut drawn) = d.get_temp::<Drawn>(key()) {
            drawn.places.push(Control {
                name: name.to_owned(),
                rect,
                enabled: true,
            });
            d.insert_temp(key(), drawn);
        }
    });
}

/// Notes a canvas drawn in `rect`.
pub fn note_canvas(ctx: &Context, rect: Rect) {
    ctx.data_mut(|d| {
        if let Some(mut drawn) = d.get_temp::<Drawn>(key()) {
            drawn.canvases.push(rect);
            d.insert_temp(key(), drawn);
        }
    });
}

/// Notes the open tab's contents shown in `rect`.
pub fn note_sheet(ctx: &Context, rect: Rect) {
    ctx.data_mut(|d| {
        if let Some(mut drawn) = d.get_temp::<Drawn>(key()) {
            drawn.sheet = Some(rect);
            d.insert_temp(key(), drawn);
        }
    });
}

/// The size a control with these widgets' look takes at least.
fn min_size(ui: &Ui) -> Vec2 {
    Vec2::from(layout(ui.ctx()).min_size())
}

/// A drop-down with its name on its left, noted by that name. (egui puts a box's own label on
/// its right, where in a row of drop-downs it reads as the next box's name: "Lesson [0.2]
/// radius" said the radius was the lesson.) The two do not wrap apart, nor as one: for a box
/// at the start of its row. Gives the box's response, and what `contents` gave while the box
/// was open.
pub fn combo<R>(
    ui: &mut Ui,
    name: &str,
    combo: egui::ComboBox,
    contents: impl FnOnce(&mut Ui) -> R,
) -> egui::InnerResponse<Option<R>> {
    ui.horizontal(|ui| {
        let label = ui.label(name);
        let mut shown = combo.show_ui(ui, contents);
        shown.response = note(ui, name, shown.response.labelled_by(label.id));
        shown
    })
    .inner
}

/// Gives a drop-down drawn without egui's label its `name` for screen readers, with `value`
/// as what it shows.
pub fn name_combo(response: &Response, name: &str, value: &str) {
    response.widget_info(|| {
        let mut info = egui::WidgetInfo::labeled(egui::Role::ComboBox, response.enabled(), name);
        info.current_text_value = Some(value.to_owned());
        info
    });
}

/// How wide `text` is in `style`'s font, on one line.
pub fn text_width(ui: &Ui, text: &str, style: egui::TextStyle) -> f32 {
    let job = egui::text::LayoutJob::simple_singleline(
        text.to_owned(),
        style.resolve(ui.style()),
        egui::Color32::WHITE,
    );
    ui.fonts_mut(|f| f.layout_job(job)).size().x
}

/// How much of a row a [`button`] saying `text` takes, with the room after it.
pub fn button_width(ui: &Ui, text: &str) -> f32 {
    let padding = 2.0 * ui.spacing().button_padding.x;
    (text_width(ui, text, egui::TextStyle::Button) + padding).max(min_size(ui).x)
        + ui.spacing().item_spacing.x
}

/// In a wrapping row, starts the next row first unless `width` more fits on this one (and
/// this one has something on it): a group of controls then moves down as one, where egui
/// would wrap between any two of them ("−" at the end of a row, "Zoom: whole grid + Fit"
/// under it). Whether the group starts a row (where a separator before it has no place).
fn keep_together(ui: &mut Ui, width: f32) -> bool {
    let whole = ui.max_rect().width() - 1.0;
    let left = ui.available_size_before_wrap().x;
    let starts = left >= whole || left < width;
    if left < whole && left < width {
        ui.end_row();
    }
    if starts {
        // A row as high as its buttons from the start, so that a label first on it is
        // centred on them as it is on the row above, not set along the row's top.
        let high = min_size(ui).y.max(ui.spacing().interact_size.y);
        ui.set_row_height(high);
    }
    starts
}

/// In a wrapping row, a separator and then a group of controls `width` wide, kept together
/// ([`keep_together`]); where the group starts a row the separator is left out (at the start
/// of a row it would stand alone, a stray tick under the first button).
pub fn separated(ui: &mut Ui, width: f32) {
    let separator = 6.0 + ui.spacing().item_spacing.x;
    if !keep_together(ui, separator + width) {
        ui.separator();
    }
}

/// A button, at least a finger wide on touch, noted.
pub fn button(ui: &mut Ui, enabled: bool, text: &str) -> Response {
    let b = egui::Button::new(text).min_size(min_size(ui));
    let r = ui.add_enabled(enabled, b);
    note(ui, text, r)
}

/// A button that shows whether it is on, at least a finger wide on touch, noted.
pub fn toggle(ui: &mut Ui, on: bool, text: &str) -> Response {
    let b = egui::Button::selectable(on, text).min_size(min_size(ui));
    let r = ui.add(b);
    note(ui, text, r)
}
