//! The frame: which panels go where for the layout (see `layout.rs`), the canvas or the two
//! canvases side by side, the step's sentence and the timeline, and the page's hash kept in step.

use egui::{RichText, Ui};

use super::app::LECTURE_ZOOM;
use super::canvas::{canvas_ui, CanvasOptions, Zoom};
use super::controls;
use super::layout::{Layout, Panels};
use super::panels::current_line_ui;
use super::PixelstepApp;
use crate::lessons;

impl PixelstepApp {
    /// Whether the screen is a touch screen: as the caller said, else as the page's pointer
    /// says, else whether a touch has been seen.
    fn touch_screen(&self, ui: &Ui) -> bool {
        #[cfg(target_arch = "wasm32")]
        let page = super::web::touch_screen();
        #[cfg(not(target_arch = "wasm32"))]
        let page = false;
        self.touch
            .unwrap_or_else(|| page || ui.input(|i| i.has_touch_screen()))
    }

    /// Decides this frame's layout and notes it; when the form or lecture mode changed since
    /// the last frame, the panels go back to the new layout's own choice.
    fn lay_out(&mut self, ui: &Ui) -> Layout {
        let space = ui.ctx().content_rect().size();
        let layout = Layout::decide(space.x, space.y, self.touch_screen(ui), self.lecture);
        let now = (layout.form, self.lecture);
        if self.laid_out.is_some_and(|was| was != now) {
            self.panels_open = None;
        }
        self.laid_out = Some(now);
        controls::begin(ui.ctx(), layout);
        controls::size_for_touch(ui.ctx(), &layout);
        layout
    }

    /// The whole app in `ui` (the native window, the web page and the UI tests all call this).
    pub fn ui(&mut self, ui: &mut Ui) {
        if !self.fonts_ready {
            // One empty frame, so that no text is laid out before the fonts that can draw it.
            super::clock::mark_once("first-pass");
            super::fonts::install(ui.ctx());
            self.fonts_ready = true;
            ui.ctx().request_repaint();
            return;
        }
        // The first pass with the app's fonts: egui has built them (and the atlas) by now.
        super::clock::mark_once("fonts");
        self.poll_code(ui.ctx());
        self.view_keys(ui);
        if self.blank {
            egui::CentralPanel::default()
                .frame(egui::Frame::NONE.fill(egui::Color32::BLACK))
                .show(ui, |ui| {
                    ui.label(
                        RichText::new("B: back to the lesson")
                            .color(egui::Color32::from_gray(40))
                            .small(),
                    );
                });
            return;
        }
        if self.applied_lecture != Some(self.lecture) {
            ui.ctx()
                .set_zoom_factor(if self.lecture { LECTURE_ZOOM } else { 1.0 });
            self.applied_lecture = Some(self.lecture);
        }
        let layout = self.lay_out(ui);
        // The height of the top bar and of the step's panel, measured as they are drawn.
        let mut chrome = 0.0;
        let before = self.timeline.step;
        self.debug_keys(ui);
        self.deck_keys(ui);
        self.timeline.keys(ui, self.span());
        let ticked = self.lesson_step();
        self.timeline.tick(ui, self.span());
        if self.timeline.playing {
            self.stop_at_breakpoints(ticked);
        }
        self.keep_window();
        let want = self
            .theme
            .map_or(egui::ThemePreference::System, egui::ThemePreference::from);
        if ui.ctx().options(|o| o.theme_preference) != want {
            ui.ctx().set_theme(want);
        }

        if !self.embed {
            let top = egui::Panel::top("top").resizable(false).show(ui, |ui| {
                ui.add_space(4.0);
                self.top_bar_ui(ui);
                ui.add_space(2.0);
            });
            chrome += top.response.rect.height();
        }
        let tabs = match layout.panels {
            Panels::Tabs { height } if !self.embed => Some(self.tabs_height(ui, height)),
            _ => None,
        };
        if layout.steps_beside {
            // A phone held sideways: the canvas keeps the full height.
            let width = 0.42 * ui.ctx().content_rect().width();
            egui::Panel::right("steps")
                .resizable(false)
                .exact_size(width)
                .show(ui, |ui| {
                    // The timeline and the tabs stay put at the column's foot; a long
                    // sentence scrolls above them.
                    let foot = egui::Panel::bottom("steps foot")
                        .resizable(false)
                        .show(ui, |ui| {
                            self.timeline_ui(ui, &layout);
                            if let Some(height) = tabs {
                                self.tabs_ui(ui, height);
                            }
                        });
                    // Placed at last frame's height, as the bars below are.
                    let height = foot.response.rect.height();
                    if (height - self.foot).abs() > 0.5 {
                        ui.ctx().request_discard("the column's foot changed height");
                    }
                    self.foot = height;
                    egui::ScrollArea::vertical().show(ui, |ui| self.sentence_ui(ui, &layout));
                });
        } else {
            // The tabs are the bottom-most panel, under the timeline.
            if let Some(height) = tabs {
                // A sheet of a set height: the panel would otherwise keep the height of its
                // first frame, taken before the page had its size.
                let row = ui.spacing().interact_size.y + 16.0;
                let open = self.open_tab(&layout).is_some();
                egui::Panel::bottom("tabs")
                    .resizable(false)
                    .exact_size(if open { height.max(row + 80.0) } else { row })
                    .show(ui, |ui| self.tabs_ui(ui, height));
            }
            let steps = egui::Panel::bottom("timeline")
                .resizable(false)
                .show(ui, |ui| self.step_ui(ui, &layout));
            chrome += steps.response.rect.height();
        }
        // The bars are placed at last frame's height: when a longer sentence makes them grow,
        // draw the frame again at once rather than leave the timeline off the screen's edge.
        if (chrome - self.chrome).abs() > 0.5 {
            ui.ctx().request_discard("the bars changed height");
        }
        self.chrome = chrome;
        self.quiz_gate(before);
        self.keep_window();
        if let Panels::Beside { width, max } = layout.panels {
            if !self.embed && self.panels_shown(&layout) {
                egui::Panel::right("side")
                    .resizable(true)
                    .default_size(width)
                    .min_size(260.0_f32.min(width))
                    .max_size(max)
                    .show(ui, |ui| self.side_ui(ui));
            }
        }
        let centre = egui::CentralPanel::default().frame(
            egui::Frame::NONE
                .fill(ui.visuals().panel_fill)
                .inner_margin(layout.margin),
        );
        if self.compare.is_some() {
            centre.show(ui, |ui| self.side_by_side_ui(ui));
            self.sync_hash();
            self.note_code(ui.ctx());
            return;
        }
        let flash = self.flash(ui);
        let asked = self.asked_pixel();
        centre.show(ui, |ui| {
            let step = self.trace.steps.get(self.timeline.step);
            let pixels = self.trace.pixels_at(self.timeline.step);
            let last = self.trace.pixels_at(self.trace.len().saturating_sub(1));
            let lesson = self.lessons[self.current].as_mut();
            let thick = if self.lecture { 1.8 } else { 1.0 };
            // A click answers a pixel or a hit; a choice is answered with its buttons.
            let answering = self.quiz.awaiting.is_some()
                && !matches!(
                    self.quiz.question,
                    Some(lessons::quiz::Question::Choice { .. })
                );
            let options = CanvasOptions {
                snap: self.snap,
                thick,
                answering,
                zoom: self.zoom,
                ring: None,
                asked,
                flash,
                full_view: true,
                refine: self.refine,
            };
            let events = canvas_ui(ui, lesson, pixels, last, step, options);
            self.zoom = events.zoom;
            self.canvas_wants = events.wants_height;
            if events.changed {
                self.rerun();
                self.quiz.awaiting = None;
            }
            if let Some(at) = events.clicked {
                self.answer(at);
            }
            if let Some(pixel) = events.why {
                self.why_pixel(pixel);
            }
        });
        self.why_ui(ui.ctx());

        self.sync_hash();
        self.note_code(ui.ctx());
    }

    /// How high the open tabs are, at most `most`: what the canvas leaves when it has the
    /// height its grid needs at the full width (as the last frame measured the canvas and the
    /// bars), but never under a quarter of the screen.
    fn tabs_height(&self, ui: &Ui, most: f32) -> f32 {
        let space = ui.ctx().content_rect();
        let least = 0.25 * space.height();
        (space.height() - self.chrome - self.canvas_wants).clamp(least, most.max(least))
    }

    /// The step in words (both sides' steps side by side), saying which side waits.
    fn sentence(&self) -> String {
        match (self.description_beside(), &self.compare) {
            (Some(b), Some(c)) => {
                // A side that holds its step while the other catches up says so.
                let now = c.steps(self.timeline.step);
                let before = self.timeline.step.checked_sub(1).map(|k| c.steps(k));
                let waits = |side: fn((usize, usize)) -> usize| {
                    if before.is_some_and(|b| side(b) == side(now)) {
                        " (waiting)"
                    } else {
                        ""
                    }
                };
                format!(
                    "Left{}: {}\nRight{}: {b}",
                    waits(|p| p.0),
                    self.description(),
                    waits(|p| p.1)
                )
            }
            _ => self.description(),
        }
    }

    /// Under the canvas: the step in words, then the timeline.
    fn step_ui(&mut self, ui: &mut Ui, layout: &Layout) {
        self.sentence_ui(ui, layout);
        self.timeline_ui(ui, layout);
    }

    /// The step's sentence, the quiz, and the current listing line when the listing is out of
    /// view.
    fn sentence_ui(&mut self, ui: &mut Ui, layout: &Layout) {
        let sentence = self.sentence();
        #[cfg(target_arch = "wasm32")]
        super::web::announce(&sentence);
        // With the current line shown on its own (and the step's number in the timeline),
        // the sentence goes on from there.
        let line_alone = !self.listing_in_view(layout);
        let head = lessons::describe_line(self.lesson(), &self.trace, self.lesson_step())
            .filter(|_| line_alone && self.compare.is_none());
        let rest = head
            .and_then(|h| sentence.strip_prefix(&h).map(str::trim_start))
            .unwrap_or(&sentence);
        ui.add_space(4.0);
        if line_alone {
            let step = self.trace.steps.get(self.lesson_step());
            current_line_ui(ui, self.lesson(), step, self.lecture);
        }
        if !rest.is_empty() {
            ui.add(egui::Label::new(RichText::new(rest).size(15.0)).wrap());
        }
        if self.quiz.on {
            self.quiz_ui(ui);
        }
        if self.embed {
            if let Some(message) = &self.message {
                ui.colored_label(ui.visuals().warn_fg_color, format!("▲ {message}"));
            }
        }
    }

    /// The timeline with the zoom (and, beside a panel that slides, the button that opens it),
    /// and the keys.
    fn timeline_ui(&mut self, ui: &mut Ui, layout: &Layout) {
        let len = self.span();
        let line = self.trace.steps.get(self.lesson_step()).map(|s| s.line);
        let screen = self.lesson().screen();
        let beside = !self.embed && matches!(layout.panels, Panels::Beside { .. });
        let shown = self.panels_shown(layout);
        let bar = (!self.embed).then(|| self.debug_bar());
        let touch = layout.target > 0.0;
        let zoom = &mut self.zoom;
        let mut toggled = false;
        let compact = layout.form == super::layout::Form::Phone;
        let short_zoom = layout.compact_steps;
        let mut acted = None;
        let mut after_steps = |ui: &mut Ui| {
            if let Some(bar) = bar {
                // (Its buttons wrap as egui wraps them; the separator only between groups.)
                controls::separated(ui, 0.0);
                acted = bar.ui(ui, touch);
            }
        };
        let mut more = |ui: &mut Ui| {
            zoom_controls(ui, zoom, screen, short_zoom);
            if beside {
                controls::separated(ui, controls::button_width(ui, "Listing"));
                let r = controls::toggle(ui, shown, "Listing")
                    .on_hover_text("Show or put away the listing and the variables (H)");
                toggled = r.clicked();
            }
        };
        self.timeline.ui(
            ui,
            len,
            line,
            (compact, !layout.compact_steps),
            &mut after_steps,
            &mut more,
        );
        if toggled {
            self.panels_open = Some(!shown);
        }
        if let Some(action) = acted {
            self.debug_act(action);
        }
        if layout.key_hints {
            ui.label(
                RichText::new(
                    "Keys: → next · ← back · Space play · Home · End · ↓ over · ↑ out · \
                     Shift+→ ← breakpoints · + − 0 zoom · L lecture · H listing · B blank · \
                     F full screen · Q quiz",
                )
                .weak()
                .small(),
            );
        }
        ui.add_space(2.0);
    }

    /// The two canvases side by side, each headed by what it shows; a drag on either moves the
    /// inputs of both.
    fn side_by_side_ui(&mut self, ui: &mut Ui) {
        let ring = self.code_ring();
        let flash = self.flash(ui);
        let asked = self.asked_pixel();
        let Some(c) = self.compare.as_mut() else {
            return;
        };
        let (sa, sb) = c.steps(self.timeline.step);
        let options = CanvasOptions {
            snap: self.snap,
            thick: if self.lecture { 1.8 } else { 1.0 },
            answering: false,
            zoom: self.zoom,
            ring,
            asked,
            flash,
            full_view: true,
            refine: self.refine,
        };
        let a = self.lessons[self.current].as_mut();
        // A's values of the inputs that make B differ, so both headings say what differs.
        let a_values: Vec<String> = c
            .own
            .iter()
            .filter_map(|(name, _)| {
                a.params()
                    .into_iter()
                    .find(|p| p.name == name)
                    .map(|p| format!(", {name} = {}", p.value.to_text()))
            })
            .collect();
        let a_title = format!("Left · §{} {}{}", a.section(), a.title(), a_values.concat());
        let b_title = format!("Right · {}", c.label());
        let trace = &self.trace;
        let (mut moved_a, mut moved_b) = (false, false);
        let mut why_a = None;
        let (mut zoom_a, mut zoom_b) = (self.zoom, self.zoom);
        ui.columns(2, |cols| {
            cols[0].label(RichText::new(a_title).strong());
            let last = trace.pixels_at(trace.len().saturating_sub(1));
            let events = canvas_ui(
                &mut cols[0],
                a,
                trace.pixels_at(sa),
                last,
                trace.steps.get(sa),
                options,
            );
            (moved_a, zoom_a, why_a) = (events.changed, events.zoom, events.why);
            cols[1].label(RichText::new(b_title).strong());
            let last = c.trace.pixels_at(c.trace.len().saturating_sub(1));
            // A student's steps hold their own variables, which the lesson's marks do not
            // read: their canvas shows the pixels, the inputs and the handles.
            let step = c.trace.steps.get(sb).filter(|_| !c.student);
            // (The flash marks the left-hand step's pixels.)
            let options = CanvasOptions {
                full_view: !c.student,
                refine: self.refine,
                flash: None,
                asked: None,
                ..options
            };
            let events = canvas_ui(
                &mut cols[1],
                c.lesson.as_mut(),
                c.trace.pixels_at(sb),
                last,
                step,
                options,
            );
            (moved_b, zoom_b) = (events.changed, events.zoom);
        });
        // Both show the same part of the grid: whichever was zoomed or panned leads.
        self.zoom = if zoom_b == self.zoom { zoom_a } else { zoom_b };
        if moved_b {
            c.lead(a);
        }
        if moved_a || moved_b {
            self.rerun();
        }
        if let Some(pixel) = why_a {
            self.why_pixel(pixel);
        }
        self.why_ui(ui.ctx());
    }

    /// Keeps the page's hash and the app in step: opens a hash the user changed, and writes the
    /// current view back (web only; natively this just remembers it).
    fn sync_hash(&mut self) {
        #[cfg(target_arch = "wasm32")]
        if let Some(page) = super::web::hash() {
            let page = page.trim_start_matches('#').to_owned();
            // (The same link encoded otherwise is not a new link: opening it would put the
            // view back to the link's step at every frame.)
            if !page.is_empty() && !super::permalink::same_hash(&page, &self.hash) {
                self.open_link(&page);
                // A link that is the view already (lesson=dda-line while it is open) is still
                // written back in full below.
                self.hash = page;
            }
        }
        let hash = self.permalink();
        if hash != self.hash {
            #[cfg(target_arch = "wasm32")]
            super::web::replace_hash(&hash);
            self.hash = hash;
        }
    }
}

/// The zoom controls, on the timeline's row: out, how far, in, and back to the whole grid of
/// `screen` (`compact`: how far in fewer words).
fn zoom_controls(ui: &mut Ui, zoom: &mut Zoom, screen: crate::algo::Screen, compact: bool) {
    let tenths = (f64::from(zoom.factor) * 10.0).round() / 10.0;
    let label = match (zoom.is_fit(), compact) {
        (true, false) => "Zoom: whole grid".to_owned(),
        (true, true) => "1×".to_owned(),
        (false, false) => format!("Zoom {}×", crate::trace::fmt_num(tenths)),
        (false, true) => format!("{}×", crate::trace::fmt_num(tenths)),
    };
    // The buttons and how far, on one row.
    let width = ["−", "+", "Fit"]
        .iter()
        .map(|t| controls::button_width(ui, t))
        .sum::<f32>()
        + controls::text_width(ui, &label, egui::TextStyle::Monospace)
        + ui.spacing().item_spacing.x;
    controls::separated(ui, width);
    if controls::button(ui, !zoom.is_fit(), "−")
        .on_hover_text("Zoom out (−)")
        .clicked()
    {
        *zoom = zoom.times(0.5, screen.width, screen.height);
    }
    // (Whole: it is measured above as one line.)
    ui.add(
        egui::Label::new(RichText::new(label).monospace()).wrap_mode(egui::TextWrapMode::Extend),
    )
    .on_hover_text("The wheel or a pinch zooms about the pointer; drag the grid to pan");
    if controls::button(ui, true, "+")
        .on_hover_text("Zoom in (+)")
        .clicked()
    {
        *zoom = zoom.times(2.0, screen.width, screen.height);
    }
    if controls::button(ui, !zoom.is_fit(), "Fit")
        .on_hover_text("Show the whole grid (0)")
        .clicked()
    {
        *zoom = Zoom::FIT;
    }
}

/// Full screen on or off: the window natively, the page on the web.
pub(super) fn toggle_fullscreen(ui: &Ui) {
    #[cfg(target_arch = "wasm32")]
    super::web::toggle_fullscreen();
    #[cfg(not(target_arch = "wasm32"))]
    {
        let on = ui.ctx().input(|i| i.viewport().fullscreen.unwrap_or(false));
        ui.ctx()
            .send_viewport_cmd(egui::ViewportCommand::Fullscreen(!on));
    }
    #[cfg(target_arch = "wasm32")]
    let _ = ui;
}
