//! What goes beside or under the canvas: the listing with the current line lit, the
//! variables, the notes and the inputs. On a wide screen (and a narrow one held sideways) they
//! are one scrolled panel beside the canvas; in portrait and on phones, tabs under it.

use egui::{RichText, Ui};

use super::controls;
use super::layout::{Layout, Panels};
use super::panels::{listing_ui, vars_ui};
use super::PixelstepApp;
use crate::lessons::{Param, ParamValue};

/// The tabs under the canvas.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Tab {
    /// The listing, with the current line lit.
    #[default]
    Listing,
    /// The variables of the step.
    Variables,
    /// The lesson's notes.
    Notes,
    /// The lesson's inputs.
    Inputs,
    /// The student's own code (while Your code is open).
    Code,
}

impl Tab {
    /// Every tab, in the order shown (Your code's only while it is open).
    pub const ALL: [Tab; 5] = [
        Tab::Code,
        Tab::Listing,
        Tab::Variables,
        Tab::Notes,
        Tab::Inputs,
    ];

    /// The tab's name on its button.
    pub fn name(self) -> &'static str {
        match self {
            Tab::Listing => "Listing",
            Tab::Variables => "Variables",
            Tab::Notes => "Notes",
            Tab::Inputs => "Inputs",
            Tab::Code => "Your code",
        }
    }
}

impl PixelstepApp {
    /// Whether the listing is in view in `layout` (else the current line is shown on its own
    /// under the canvas).
    pub fn listing_in_view(&self, layout: &Layout) -> bool {
        !self.embed
            && self.panels_shown(layout)
            && match layout.panels {
                Panels::Beside { .. } => true,
                Panels::Tabs { .. } => self.tab == Tab::Listing,
            }
    }

    /// The tab open under the canvas, if any.
    pub fn open_tab(&self, layout: &Layout) -> Option<Tab> {
        (matches!(layout.panels, Panels::Tabs { .. }) && self.panels_shown(layout)).then_some(
            if self.tab == Tab::Code && !self.your_code() {
                Tab::Listing
            } else {
                self.tab
            },
        )
    }

    /// Opens `tab` (or, when it is open, closes the tabs).
    pub fn choose_tab(&mut self, tab: Tab, layout: &Layout) {
        let open = self.open_tab(layout) == Some(tab);
        self.tab = tab;
        self.panels_open = Some(!open);
    }

    /// The lesson's inputs that are not drop-downs.
    fn field_params(&self) -> Vec<Param> {
        self.lesson()
            .params()
            .into_iter()
            .filter(|p| !matches!(p.value, ParamValue::Choice { .. }))
            .collect()
    }

    /// A field for each input that is not a drop-down: numbers drag (or take typing), other
    /// values (colours, point lists) are typed and taken when the field loses the focus.
    fn fields_ui(&mut self, ui: &mut Ui) {
        let params = self.field_params();
        let mut change: Option<(&'static str, String)> = None;
        egui::Grid::new("inputs").num_columns(2).show(ui, |ui| {
            for p in &params {
                ui.label(p.name);
                match p.value {
                    ParamValue::Int(v) => {
                        let mut x = v;
                        let r = ui.add(egui::DragValue::new(&mut x).speed(0.2));
                        if r.changed() && x != v {
                            change = Some((p.name, x.to_string()));
                        }
                    }
                    ParamValue::Num(v) => {
                        let mut x = v;
                        let r = ui.add(egui::DragValue::new(&mut x).speed(0.02).max_decimals(3));
                        if r.changed() && x != v {
                            change = Some((p.name, format!("{x}")));
                        }
                    }
                    _ => {
                        let now = p.value.to_text();
                        let text = self.edits.entry(p.name).or_insert_with(|| now.clone());
                        let r = ui.add(egui::TextEdit::singleline(text).desired_width(220.0));
                        if r.lost_focus() {
                            if *text != now {
                                change = Some((p.name, text.clone()));
                            }
                            self.edits.remove(p.name);
                        } else if !r.has_focus() {
                            *text = now;
                        }
                    }
                }
                ui.end_row();
            }
        });
        if let Some((name, text)) = change {
            match self.lesson_mut().set_param(name, &text) {
                Ok(()) => self.message = None,
                Err(e) => self.message = Some(e),
            }
            self.rerun();
        }
    }

    /// The inputs: the variants first when the top bar has no room for them, then a field for
    /// each other input.
    fn inputs_ui(&mut self, ui: &mut Ui) {
        if self.layout(ui).compact_bar {
            ui.horizontal_wrapped(|ui| self.choices_ui(ui));
        }
        if self.field_params().is_empty() {
            ui.label(RichText::new("The drawing's handles are this lesson's inputs.").weak());
        } else {
            self.fields_ui(ui);
        }
    }

    /// The lesson's listing, and the listing of the lesson beside it (a student's code, where
    /// the editor is not `beside` it, read only with the step's line lit).
    /// Returns the listing line whose number was clicked (a breakpoint set or cleared).
    fn listings_ui(&self, ui: &mut Ui, editor_beside: bool) -> Option<u32> {
        let step = self.trace.steps.get(self.lesson_step());
        let toggled = listing_ui(ui, self.lesson(), step, Some(self.breakpoints()));
        if let Some(c) = self.compare.as_ref().filter(|c| c.student) {
            if let Some(code) = self.code_run_shown().filter(|_| !editor_beside) {
                let line = c
                    .trace
                    .steps
                    .get(c.steps(self.timeline.step).1)
                    .map(|s| s.line);
                ui.add_space(8.0);
                ui.separator();
                ui.label(RichText::new("Beside it: your code").strong());
                ui.push_id("beside listing", |ui| code_listing_ui(ui, code, line));
            }
            return toggled;
        }
        if let Some(c) = &self.compare {
            let step = c.trace.steps.get(c.steps(self.timeline.step).1);
            ui.add_space(8.0);
            ui.separator();
            ui.label(RichText::new(format!("Beside it: {}", c.label())).strong());
            ui.push_id("beside listing", |ui| {
                listing_ui(ui, c.lesson.as_ref(), step, None)
            });
        }
        toggled
    }

    /// The listing (a click on a line's number sets or clears a breakpoint) and, under it, the
    /// breakpoints with their conditions.
    fn listing_and_breakpoints_ui(&mut self, ui: &mut Ui, editor_beside: bool) {
        if let Some(line) = self.listings_ui(ui, editor_beside) {
            self.toggle_breakpoint(line);
        }
        self.breakpoints_ui(ui);
    }

    /// The step's variables, and those of the lesson beside it.
    fn variables_ui(&self, ui: &mut Ui) {
        let k = self.lesson_step();
        let before = k.checked_sub(1).and_then(|j| self.trace.steps.get(j));
        vars_ui(ui, self.trace.steps.get(k), before);
        if let Some(c) = &self.compare {
            let k = c.steps(self.timeline.step).1;
            let before = k.checked_sub(1).and_then(|j| c.trace.steps.get(j));
            ui.add_space(8.0);
            ui.label(RichText::new(format!("Beside it: {}", c.label())).strong());
            ui.push_id("beside variables", |ui| {
                vars_ui(ui, c.trace.steps.get(k), before)
            });
        }
    }

    /// About how tall the step's variables are (and those of the lesson beside it): a row
    /// each, a long value's wrapped rows, a table's rows, and the headings.
    fn variables_height(&self, ui: &Ui) -> f32 {
        let row = ui.text_style_height(&egui::TextStyle::Monospace) + 5.0;
        let chars = (ui.available_width() * 0.62 / (row * 0.5)).max(8.0) as usize;
        let rows = |step: Option<&crate::trace::Step>| -> usize {
            step.map_or(1, |s| {
                s.vars
                    .iter()
                    .map(|(_, v)| match v {
                        crate::trace::Value::Table { rows, .. } => rows.len() + 1,
                        v => crate::trace::fmt_value(v).chars().count() / chars + 1,
                    })
                    .sum()
            })
        };
        let mut n = rows(self.trace.steps.get(self.lesson_step()));
        if let Some(c) = &self.compare {
            n += 2 + rows(c.trace.steps.get(c.steps(self.timeline.step).1));
        }
        n as f32 * row + 30.0
    }

    /// The trace's cap when it was reached, and the lesson's notes.
    fn notes_ui(&self, ui: &mut Ui) {
        if self.trace.capped {
            ui.colored_label(
                ui.visuals().warn_fg_color,
                if self.trace.len() >= self.trace.step_cap {
                    format!(
                        "▲ The trace stopped at its cap of {} steps; the rest is not shown.",
                        self.trace.step_cap
                    )
                } else {
                    format!(
                        "▲ The trace stopped at its memory cap of {} MiB ({} steps); the rest \
                         is not shown.",
                        self.trace.byte_cap >> 20,
                        self.trace.len()
                    )
                },
            );
        }
        for note in self.lesson().notes() {
            ui.label(format!("• {note}"));
        }
    }

    /// The panel beside the canvas: the lesson's title, its inputs (folded), the listing, the
    /// variables and the notes, scrolled.
    pub(super) fn side_ui(&mut self, ui: &mut Ui) {
        let full = ui.available_height();
        egui::ScrollArea::vertical().show(ui, |ui| {
            let top = ui.min_rect().top();
            let lesson = self.lesson();
            ui.heading(format!("§{} {}", lesson.section(), lesson.title()));
            if self.layout(ui).compact_bar || !self.field_params().is_empty() {
                egui::CollapsingHeader::new(RichText::new("Inputs").strong())
                    .default_open(false)
                    .show(ui, |ui| self.inputs_ui(ui));
            }
            if self.your_code() {
                ui.add_space(4.0);
                ui.label(RichText::new("Your code").strong());
                self.your_code_ui(ui);
                ui.add_space(8.0);
                ui.separator();
            }
            // Where the listing and the variables do not both fit, each scrolls on its own
            // (the listing to its lit line, the variables to what the step changed), so that
            // what the step computed is in view without scrolling; the notes come after.
            let used = ui.min_rect().bottom() - top;
            let room = (full - used - 48.0).max(160.0);
            let vars = self.variables_height(ui);
            let listing_room = if vars < room * 0.45 {
                room - vars
            } else {
                room * 0.55
            };
            egui::ScrollArea::vertical()
                .id_salt("listing scroll")
                .max_height(listing_room)
                .auto_shrink([false, true])
                .show(ui, |ui| {
                    if let Some(line) = self.listings_ui(ui, self.your_code()) {
                        self.toggle_breakpoint(line);
                    }
                });
            // The breakpoints and their conditions stay in view under it.
            self.breakpoints_ui(ui);
            ui.add_space(8.0);
            ui.label(RichText::new("Variables").strong());
            let taken = ui.min_rect().bottom() - top - used;
            let vars_room = (room - taken).max(room * 0.4);
            egui::ScrollArea::vertical()
                .id_salt("variables scroll")
                .max_height(vars_room)
                .auto_shrink([false, true])
                .show(ui, |ui| self.variables_ui(ui));
            ui.add_space(8.0);
            ui.label(RichText::new("Notes").strong());
            self.notes_ui(ui);
        });
    }

    /// The tabs under the canvas: a row of them, and under it the open one, scrolled, at most
    /// `height` points high.
    pub(super) fn tabs_ui(&mut self, ui: &mut Ui, height: f32) {
        let layout = self.layout(ui);
        let open = self.open_tab(&layout);
        let row = ui.horizontal(|ui| {
            for tab in Tab::ALL {
                if tab == Tab::Code && !self.your_code() {
                    continue;
                }
                if controls::toggle(ui, open == Some(tab), tab.name()).clicked() {
                    self.choose_tab(tab, &layout);
                }
            }
        });
        let Some(tab) = open else {
            return;
        };
        // What the sheet leaves under its row of tabs (and the panel's margins).
        let below = height - row.response.rect.height() - ui.spacing().item_spacing.y - 16.0;
        let shown = egui::ScrollArea::vertical()
            .id_salt(("tab", tab.name()))
            .max_height(below.max(80.0))
            .auto_shrink([false, true])
            .show(ui, |ui| match tab {
                Tab::Listing => self.listing_and_breakpoints_ui(ui, false),
                Tab::Code => self.your_code_ui(ui),
                Tab::Variables => self.variables_ui(ui),
                Tab::Notes => self.notes_ui(ui),
                Tab::Inputs => self.inputs_ui(ui),
            });
        controls::note_sheet(ui.ctx(), shown.inner_rect);
    }
}

/// A student's code, read only, with line numbers and line `lit` (the step's) marked.
fn code_listing_ui(ui: &mut Ui, code: &str, lit: Option<u32>) {
    let fill = ui.visuals().selection.bg_fill.gamma_multiply(0.45);
    for (k, text) in code.lines().enumerate() {
        let number = k as u32 + 1;
        let row = RichText::new(format!("{number:>3}  {text}")).monospace();
        let frame = egui::Frame::NONE.inner_margin(egui::Margin::symmetric(2, 0));
        let frame = if lit == Some(number) {
            frame.fill(fill)
        } else {
            frame
        };
        frame.show(ui, |ui| {
            ui.set_min_width(ui.available_width());
            ui.add(egui::Label::new(row).extend());
        });
    }
}
