//! What the Your code panel draws: its buttons, the editor with its line numbers, the lit line
//! and the error marked, the verdict in words and the random check's report.

use egui::{RichText, Ui};

use super::{Asked, RANDOM_INPUTS, RANDOM_SEED};
use crate::student::{self, verdict::Verdict};
use crate::ui::{controls, PixelstepApp};

impl PixelstepApp {
    /// The Your code panel: the buttons, the editor, the verdict, the helpers and the app's
    /// own version.
    pub(in crate::ui) fn your_code_ui(&mut self, ui: &mut Ui) {
        let ctx = ui.ctx().clone();
        let id = self.lesson().id();
        let running = self.code_running();
        ui.horizontal_wrapped(|ui| {
            let run = controls::button(ui, !running, "▶ Run").on_hover_text(
                "Run your code on the lesson's inputs, beside the lesson (Ctrl+Enter)",
            );
            if run.clicked() {
                self.run_code(&ctx, true);
            }
            if controls::button(ui, running, "Stop")
                .on_hover_text("Stop your code")
                .clicked()
            {
                self.stop_code();
            }
            let check =
                controls::button(ui, !running, "Check on random inputs").on_hover_text(format!(
                    "Run your code and the lesson's on {RANDOM_INPUTS} practice inputs; the \
                     first where they differ opens, made as small as it can be"
                ));
            if check.clicked() {
                self.check_code(&ctx);
            }
            if controls::button(ui, true, "Reset")
                .on_hover_text("Start again from the starter (your code can be brought back)")
                .clicked()
            {
                let mine = self.code();
                let starter = student::starter(self.lesson());
                if mine != starter {
                    self.yours.replaced = Some((id, mine));
                    self.set_code(starter);
                }
            }
            if controls::toggle(ui, self.yours.reveal, "Show the app's version")
                .on_hover_text("The app's own script for this lesson: try yours first")
                .clicked()
            {
                self.yours.reveal = !self.yours.reveal;
            }
        });
        if let Some((_, before)) = self.yours.replaced.clone().filter(|(l, _)| *l == id) {
            ui.horizontal_wrapped(|ui| {
                ui.label(RichText::new("The editor holds other code than yours.").weak());
                if controls::button(ui, true, "Back to my code").clicked() {
                    self.yours.replaced = None;
                    self.set_code(before);
                }
            });
        }
        self.verdict_ui(ui);
        self.check_ui(ui);
        if let Some(problem) = &self.yours.problem {
            ui.colored_label(ui.visuals().warn_fg_color, format!("▲ {problem}"));
        }
        let ctrl_enter =
            ui.input_mut(|i| i.consume_key(egui::Modifiers::COMMAND, egui::Key::Enter));
        let mut code = self.code();
        let lit = self.lit_line(&code);
        let error = self.error_at(&code);
        let name = ui.label(
            RichText::new(format!(
                "Your script for {id} (Rhai); the lesson's inputs are its variables"
            ))
            .small()
            .weak(),
        );
        let edited = editor_ui(ui, &mut code, lit, error, ("your code", id), name.id);
        if edited {
            self.set_code(code);
        }
        if ctrl_enter && !self.code_running() {
            self.run_code(&ctx, true);
        }
        if self.yours.reveal {
            if let Some(contract) = student::contract(id) {
                let name = ui.label(
                    RichText::new("The app's version (read only; Copy puts it on the clipboard):")
                        .strong(),
                );
                if controls::button(ui, true, "Copy").clicked() {
                    ui.ctx().copy_text(contract.solution.to_owned());
                }
                let mut text = contract.solution;
                ui.add(
                    egui::TextEdit::multiline(&mut text)
                        .code_editor()
                        .desired_width(f32::INFINITY),
                )
                .labelled_by(name.id);
            }
        }
        egui::CollapsingHeader::new("Helpers your code can call")
            .id_salt("helpers")
            .show(ui, |ui| {
                ui.label(
                    RichText::new(
                        "Rhai's own too: floor, ceiling, round, abs, sqrt, min, max, to_int, \
                         to_float, and more.",
                    )
                    .weak(),
                );
                egui::Grid::new("helper list")
                    .num_columns(2)
                    .show(ui, |ui| {
                        for (name, what) in student::HELPERS {
                            ui.label(RichText::new(*name).monospace());
                            ui.add(egui::Label::new(*what).wrap());
                            ui.end_row();
                        }
                    });
            });
    }

    /// The line of `code` the step shown is at, when the run shown is of this code.
    fn lit_line(&self, code: &str) -> Option<u32> {
        let c = self.compare.as_ref().filter(|c| c.student)?;
        if self.code_run_shown()? != code {
            return None;
        }
        let (_, sb) = c.steps(self.timeline.step);
        c.trace.steps.get(sb).map(|s| s.line)
    }

    /// Where the run shown stopped with an error, when it is of this code: line and column.
    fn error_at(&self, code: &str) -> Option<(u32, u32)> {
        let shown = self.yours.shown.as_ref()?;
        match &shown.verdict {
            Verdict::Failed(e) if shown.code == code && e.line > 0 => Some((e.line, e.column)),
            _ => None,
        }
    }

    /// The verdict on the run shown, in words, with what it printed.
    fn verdict_ui(&mut self, ui: &mut Ui) {
        let id = self.lesson().id();
        let running = matches!(self.yours.asked, Some(Asked::Show { .. }));
        if running {
            ui.horizontal(|ui| {
                ui.spinner();
                ui.label("Running your code…");
            });
        }
        let Some(shown) = self.yours.shown.as_ref().filter(|s| s.lesson == id) else {
            if !running {
                ui.label(
                    RichText::new(
                        "Write the algorithm, then Run: your run plays beside the lesson's, and \
                         the first difference is named here.",
                    )
                    .weak(),
                );
            }
            return;
        };
        let (mark, colour, text) = match &shown.verdict {
            Verdict::Agrees { .. } => (
                "",
                ui.visuals().text_color(),
                format!("Your code {}", shown.verdict.sentence()),
            ),
            Verdict::Differs(d) => (
                "",
                ui.visuals().warn_fg_color,
                format!("First difference: {}", d.sentence),
            ),
            Verdict::Failed(_) => (
                "▲ ",
                ui.visuals().error_fg_color,
                capitalised(&shown.verdict.sentence()),
            ),
        };
        let text = format!("{mark}{text}");
        ui.add(egui::Label::new(RichText::new(text).color(colour).strong()).wrap());
        if shown.stale {
            ui.label(
                RichText::new("(That was on the inputs before they changed; running again.)")
                    .weak(),
            );
        } else if self.yours.codes.get(id).is_some_and(|c| *c != shown.code) {
            ui.label(
                RichText::new("(That was your code before your last edits: Run it again.)").weak(),
            );
        }
        if !shown.printed.is_empty() {
            egui::CollapsingHeader::new(format!("Printed ({} lines)", shown.printed.len()))
                .id_salt("printed")
                .show(ui, |ui| {
                    for line in &shown.printed {
                        ui.label(RichText::new(line).monospace());
                    }
                });
        }
        let go = match &shown.verdict {
            Verdict::Differs(d) if !shown.stale => Some((d.lesson_step, d.student_step)),
            _ => None,
        };
        if let Some((sa, sb)) = go {
            if controls::button(ui, true, "Go to the difference").clicked() {
                if let Some(c) = &self.compare {
                    self.timeline.step = c.position_of_both(sa, sb);
                    self.timeline.playing = false;
                    self.keep_window();
                }
            }
        }
    }

    /// The check on random inputs: how far it is, and what it found.
    fn check_ui(&mut self, ui: &mut Ui) {
        let ctx = ui.ctx().clone();
        let id = self.lesson().id();
        let Some(check) = self.yours.check.as_ref().filter(|c| c.lesson == id) else {
            return;
        };
        let (tried, agreed, shrinking) = check.checking.progress();
        if let Some(why) = &check.stopped {
            ui.label(format!(
                "Check on random inputs {why} at input {tried} of {RANDOM_INPUTS} ({agreed} \
                 agreed)."
            ));
            return;
        }
        if self.yours.codes.get(id).is_some_and(|c| *c != check.code) {
            ui.label(
                RichText::new("(The check below was of your code before your last edits.)").weak(),
            );
        }
        let Some(report) = check.checking.report() else {
            ui.horizontal_wrapped(|ui| {
                ui.spinner();
                match shrinking {
                    None => ui.label(format!(
                        "Checking random input {tried} of {RANDOM_INPUTS}: {agreed} agree so far…"
                    )),
                    Some(tries) => ui.label(format!(
                        "Input {tried} differs; making it smaller ({tries} tried)…"
                    )),
                };
            });
            return;
        };
        match &report.failure {
            None => {
                ui.label(
                    RichText::new(format!(
                        "Agrees on all {} random inputs (seed {RANDOM_SEED}).",
                        report.tried
                    ))
                    .strong(),
                );
            }
            Some(f) => {
                let agreed = match report.agreed {
                    0 => "The first random input differs".to_owned(),
                    1 => format!(
                        "Agreed on the first random input; input {} differs",
                        f.index + 1
                    ),
                    n => format!(
                        "Agreed on the first {n} random inputs; input {} differs",
                        f.index + 1
                    ),
                };
                let text = format!(
                    "{agreed}. Made as small as it could be ({} tried): {}",
                    f.tries,
                    f.verdict.sentence()
                );
                ui.add(
                    egui::Label::new(RichText::new(text).color(ui.visuals().warn_fg_color)).wrap(),
                );
                ui.label(RichText::new(f.link_fields()).monospace().weak());
                if controls::button(ui, true, "Open that input").clicked() {
                    self.open_failure(&ctx);
                }
            }
        }
    }
}

/// `text` with its first letter a capital.
fn capitalised(text: &str) -> String {
    let mut chars = text.chars();
    chars
        .next()
        .map(|c| c.to_uppercase().chain(chars).collect())
        .unwrap_or_default()
}

/// The code editor: line numbers in its left margin, the line `lit` (the step shown) and the
/// line of an `error` (line, column) marked behind the text. Gives whether the code changed.
fn editor_ui(
    ui: &mut Ui,
    code: &mut String,
    lit: Option<u32>,
    error: Option<(u32, u32)>,
    salt: impl std::hash::Hash + std::fmt::Debug,
    named_by: egui::Id,
) -> bool {
    let font = egui::TextStyle::Monospace.resolve(ui.style());
    let digits = code.lines().count().max(1).to_string().len().max(2);
    let char_width = ui.fonts_mut(|f| f.glyph_width(&font, '0'));
    let gutter = (char_width * digits as f32 + 10.0).min(120.0);
    // The editor's background, and the lines marked on it, are painted here once the rows
    // are known (the text edit's own background is left clear).
    let behind = ui.painter().add(egui::Shape::Noop);
    let output = egui::TextEdit::multiline(code)
        .id_salt(salt)
        .code_editor()
        .background_color(egui::Color32::TRANSPARENT)
        .desired_rows(12)
        .desired_width(f32::INFINITY)
        .margin(egui::Margin {
            left: gutter.ceil() as i8,
            right: 4,
            top: 4,
            bottom: 4,
        })
        .show(ui);
    let response = output.response.response.labelled_by(named_by);
    let rect = response.rect;
    controls::note(ui, "Your code editor", response.clone());
    let painter = ui.painter_at(rect);
    let visuals = ui.visuals();
    let lit_fill = visuals.selection.bg_fill.gamma_multiply(0.45);
    let error_fill = visuals.error_fg_color.gamma_multiply(0.25);
    let mut shapes = vec![egui::Shape::rect_filled(
        rect,
        visuals.widgets.inactive.corner_radius,
        visuals.extreme_bg_color,
    )];
    let mut line = 1_u32;
    let mut first_row = true;
    for row in &output.galley.rows {
        let r = row.rect().translate(output.galley_pos.to_vec2());
        let band = egui::Rect::from_x_y_ranges(rect.x_range(), r.y_range());
        if lit == Some(line) {
            shapes.push(egui::Shape::rect_filled(band, 0.0, lit_fill));
        }
        if error.is_some_and(|(l, _)| l == line) {
            shapes.push(egui::Shape::rect_filled(band, 0.0, error_fill));
        }
        if first_row {
            let colour = if lit == Some(line) {
                visuals.strong_text_color()
            } else {
                visuals.weak_text_color()
            };
            painter.text(
                egui::pos2(rect.min.x + gutter - 6.0, r.min.y),
                egui::Align2::RIGHT_TOP,
                line,
                font.clone(),
                colour,
            );
        }
        first_row = row.ends_with_newline;
        if row.ends_with_newline {
            line += 1;
        }
    }
    ui.painter().set(behind, egui::Shape::Vec(shapes));
    if let Some((l, c)) = error {
        ui.label(
            RichText::new(format!("▲ line {l}, column {c}"))
                .color(ui.visuals().error_fg_color)
                .small(),
        );
    }
    response.changed()
}
