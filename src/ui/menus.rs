//! The top bar: the lesson picker, the lesson's variants, and the view's settings and
//! actions (export, quiz, deck, comparison, link). On a wide screen they stand in a row; where
//! they would not fit, everything but the picker goes into one menu.

use egui::{RichText, Ui};

use super::controls;
use super::layout::Layout;
use super::permalink;
use super::PixelstepApp;
use crate::compare;
use crate::lessons::{self, ParamValue, SECTIONS};

impl PixelstepApp {
    /// The layout of the frame being drawn.
    pub(super) fn layout(&self, ui: &Ui) -> Layout {
        controls::layout(ui.ctx())
    }

    /// The top bar, as the layout wants it: every control in a row, or the picker and a menu.
    pub(super) fn top_bar_ui(&mut self, ui: &mut Ui) {
        if self.layout(ui).compact_bar {
            ui.horizontal(|ui| {
                // The picker takes the row but for the menu's button; a long title is cut
                // short with "…".
                let menu_width = 70.0_f32.max(self.layout(ui).target + 14.0);
                let size = egui::vec2(
                    (ui.available_width() - menu_width).max(120.0),
                    ui.spacing().interact_size.y,
                );
                ui.allocate_ui_with_layout(
                    size,
                    egui::Layout::left_to_right(egui::Align::Center),
                    |ui| {
                        let width = (ui.available_width() - 70.0).clamp(100.0, 360.0);
                        self.picker_ui(ui, width);
                    },
                );
                let menu = ui.menu_button("Menu", |ui| {
                    ui.set_min_width(220.0);
                    self.settings_ui(ui);
                });
                controls::note(ui, "Menu", menu.response);
            });
        } else {
            ui.horizontal_wrapped(|ui| {
                ui.label(RichText::new("pixelstep").strong().size(18.0));
                ui.separator();
                self.picker_ui(ui, 280.0);
                self.choices_ui(ui);
                ui.separator();
                self.settings_ui(ui);
            });
        }
        if let Some(message) = self.message.clone() {
            ui.horizontal_wrapped(|ui| {
                ui.colored_label(ui.visuals().warn_fg_color, format!("▲ {message}"));
                if controls::button(ui, true, "Dismiss").clicked() {
                    self.message = None;
                }
            });
        }
    }

    /// The view's settings and actions: in the top bar's row, or one under the other in its
    /// menu.
    fn settings_ui(&mut self, ui: &mut Ui) {
        ui.checkbox(&mut self.snap, "Snap to pixel centres")
            .on_hover_text(
                "Dragged end points land on whole coordinates. Holding Shift does the same.",
            );
        if controls::button(ui, true, "Reset inputs")
            .on_hover_text("Put the end points and colours back to the lesson's defaults")
            .clicked()
        {
            self.lesson_mut().reset();
            self.rerun();
        }
        let theme = |ui: &mut Ui, app: &mut Self| {
            let dark = ui.visuals().dark_mode;
            if controls::toggle(ui, !dark, "Light").clicked() {
                app.theme = Some(egui::Theme::Light);
            }
            if controls::toggle(ui, dark, "Dark").clicked() {
                app.theme = Some(egui::Theme::Dark);
            }
        };
        if self.layout(ui).compact_bar {
            // In the menu, one under the other but for these two.
            ui.horizontal(|ui| theme(ui, self));
        } else {
            theme(ui, self);
        }
        if controls::toggle(ui, self.lecture, "Lecture")
            .on_hover_text("Projector mode: large type and thick lines, the grid first (key L)")
            .clicked()
        {
            self.lecture = !self.lecture;
        }
        self.export_menu_ui(ui);
        if controls::toggle(ui, self.quiz.on, "Quiz")
            .on_hover_text("Predict each pixel before it is written (key Q)")
            .clicked()
        {
            self.set_quiz(!self.quiz.on);
        }
        let takes = crate::student::contract(self.lesson().id()).is_some();
        let hint = if takes {
            "Write this algorithm yourself and run it beside the lesson's"
        } else {
            "This lesson does not take your code yet (the line, fill, curve and ray lessons and the specular term do)"
        };
        if controls::toggle(ui, self.your_code(), "Your code")
            .on_hover_text(hint)
            .clicked()
        {
            self.set_your_code(!self.your_code());
        }
        self.deck_menu_ui(ui);
        self.compare_menu_ui(ui);
        if self.layout(ui).compact_steps {
            // On a phone the timeline has no room for the speed.
            self.timeline.speed_ui(ui);
        }
        if controls::button(ui, true, "Copy link")
            .on_hover_text("Copy the address of this view: lesson, inputs, step and theme")
            .clicked()
        {
            let link = self.share_url();
            ui.ctx().copy_text(link);
            self.message = Some("Link copied.".to_owned());
        }
    }

    /// The Export menu: the step as a figure, the trace as JSON.
    fn export_menu_ui(&mut self, ui: &mut Ui) {
        let menu = ui.menu_button("Export", |ui| {
            if ui
                .button("This step as SVG")
                .on_hover_text(
                    "The grid, the pixels so far, the marks and the step's sentence (side by \
                     side: the left-hand lesson)",
                )
                .clicked()
            {
                let step = self.lesson_step();
                let doc = crate::export::svg(self.lesson(), &self.trace, step, 24.0);
                let name = format!("pixelstep-{}-step{}.svg", self.lesson().id(), step + 1);
                self.save(&name, "image/svg+xml", &doc);
                ui.close();
            }
            if ui
                .button("This step as PNG")
                .on_hover_text(
                    "The same figure as a picture for slides, 2 image pixels per unit (the \
                     command line's --scale chooses)",
                )
                .clicked()
            {
                self.save_png();
                ui.close();
            }
            if ui
                .button("The trace as JSON")
                .on_hover_text("Every step, as pixelstep trace prints it")
                .clicked()
            {
                // Every step's variables, not only the window's.
                let json = lessons::trace_json(self.lesson(), &self.lesson().trace());
                let name = format!("pixelstep-{}-trace.json", self.lesson().id());
                self.save(&name, "application/json", &format!("{json}\n"));
                ui.close();
            }
        });
        controls::note(ui, "Export", menu.response);
    }

    /// The Deck menu: the views of a lecture, in order.
    fn deck_menu_ui(&mut self, ui: &mut Ui) {
        let title = if self.deck.is_empty() {
            "Deck".to_owned()
        } else {
            format!("Deck: {} of {}", self.slide + 1, self.deck.len())
        };
        let menu = ui.menu_button(&title, |ui| {
            ui.label(
                RichText::new(
                    "Views to step through in a lecture: past a view's last step, → or \
                     PageDown opens the next; before its first, ← or PageUp the one \
                     before. The link carries the deck.",
                )
                .small(),
            );
            if ui.button("Add this view").clicked() {
                self.add_to_deck();
                ui.close();
            }
            let titles: Vec<String> = self.deck.iter().map(|l| permalink::title(l)).collect();
            for (k, title) in titles.iter().enumerate() {
                if ui
                    .selectable_label(k == self.slide, format!("{}. {title}", k + 1))
                    .clicked()
                {
                    self.go_to_slide(k);
                    ui.close();
                }
            }
            if !self.deck.is_empty() && ui.button("Clear the deck").clicked() {
                self.deck.clear();
                self.slide = 0;
                ui.close();
            }
        });
        controls::note(ui, &title, menu.response);
    }

    /// The lesson picker, `width` points wide, with the booklet's sections as headings.
    fn picker_ui(&mut self, ui: &mut Ui, width: f32) {
        let current = self.lesson();
        let title = format!("§{} {}", current.section(), current.title());
        let mut chosen = None;
        // The title cut short with "…" where it would be wider than the picker.
        let room = width - ui.spacing().icon_width - 2.0 * ui.spacing().button_padding.x;
        let shown = shorten(ui, &title, room);
        let picker = egui::ComboBox::from_id_salt("lesson")
            .selected_text(RichText::new(shown).strong())
            .width(width);
        controls::combo(ui, "Lesson", picker, |ui| {
            let mut heading = "";
            for (k, lesson) in self.lessons.iter().enumerate() {
                // The deepest booklet section that holds this lesson is its heading.
                let heading_here = SECTIONS
                    .iter()
                    .filter(|(s, _)| {
                        lesson.section() == *s || lesson.section().starts_with(&format!("{s}."))
                    })
                    .max_by_key(|(s, _)| s.len())
                    .map_or(("", ""), |&(s, name)| (s, name));
                if heading_here.0 != heading {
                    heading = heading_here.0;
                    let (number, name) = heading_here;
                    ui.label(RichText::new(format!("§{number} {name}")).weak());
                }
                let text = format!("§{} {}", lesson.section(), lesson.title());
                if ui.selectable_label(k == self.current, text).clicked() {
                    chosen = Some(k);
                }
            }
        });
        if let Some(k) = chosen {
            if k != self.current {
                self.select(k);
            }
        }
    }

    /// A drop-down for each of the lesson's variant-like inputs, and the lesson's action
    /// buttons.
    pub(super) fn choices_ui(&mut self, ui: &mut Ui) {
        let mut chosen = None;
        for param in self.lesson().params() {
            let ParamValue::Choice { value, options } = param.value else {
                continue;
            };
            // The name inside the box, with its value: a name beside the box would have to
            // wrap with it, and egui's own goes on the box's right, where it reads as the
            // next box's.
            let combo = egui::ComboBox::from_id_salt(("choice", param.name))
                .selected_text(format!("{}: {value}", param.name))
                .show_ui(ui, |ui| {
                    for &option in options {
                        if ui.selectable_label(option == value, option).clicked() && option != value
                        {
                            chosen = Some((param.name, option));
                        }
                    }
                });
            controls::name_combo(&combo.response, param.name, value);
            controls::note(ui, param.name, combo.response);
        }
        let mut acted = false;
        for &action in self.lesson().actions() {
            if controls::button(ui, true, action).clicked() {
                acted |= self.lesson_mut().act(action);
            }
        }
        if acted {
            self.rerun();
        }
        if let Some((name, option)) = chosen {
            if let Err(e) = self.lesson_mut().set_param(name, option) {
                self.message = Some(e);
            }
            self.rerun();
        }
    }

    /// The Compare menu: ready-made comparisons, and what can go beside the lesson shown.
    fn compare_menu_ui(&mut self, ui: &mut Ui) {
        let title = if self.compare.is_some() {
            "Compare: on"
        } else {
            "Compare"
        };
        let menu = ui.menu_button(title, |ui| {
            ui.label(
                RichText::new(
                    "Two lessons, or two variants of one, side by side on the same input and one \
                     timeline: the k-th pixel of each is written at the same moment. A drag on \
                     either canvas moves both.",
                )
                .small(),
            );
            if self.compare.is_some() && ui.button("Stop comparing").clicked() {
                self.stop_comparing();
                ui.close();
            }
            ui.separator();
            ui.label(RichText::new("Beside this lesson").strong());
            let mut chosen = None;
            for s in compare::suggestions(self.lesson()) {
                let on = self
                    .compare
                    .as_ref()
                    .is_some_and(|c| c.lesson.id() == s.id && c.own == s.own);
                if ui.selectable_label(on, &s.label).clicked() {
                    chosen = Some(s);
                }
            }
            if let Some(s) = chosen {
                if let Err(e) = self.compare_with(s.id, s.own) {
                    self.message = Some(e);
                }
                ui.close();
            }
            ui.separator();
            ui.label(RichText::new("Ready-made").strong());
            for f in compare::FEATURED {
                if ui.button(f.label).clicked() {
                    self.open_keeping_view(&f.link());
                    ui.close();
                }
            }
        });
        controls::note(ui, title, menu.response);
    }
}

/// `text` as it fits in `room` points in the button font, strong: whole, or cut short with "…".
fn shorten(ui: &Ui, text: &str, room: f32) -> String {
    let width = |t: &str| controls::text_width(ui, t, egui::TextStyle::Button);
    if width(text) <= room {
        return text.to_owned();
    }
    let chars: Vec<char> = text.chars().collect();
    let mut keep = chars.len();
    while keep > 1 {
        keep -= 1;
        let cut: String = chars[..keep]
            .iter()
            .collect::<String>()
            .trim_end()
            .to_owned()
            + "…";
        if width(&cut) <= room {
            return cut;
        }
    }
    "…".to_owned()
}
