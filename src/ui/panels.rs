//! The side panels: the listing with the current line lit, and the variables.

use egui::{Color32, RichText, Ui};

use crate::lessons::Lesson;
use crate::trace::{Step, Value};

pub use crate::trace::{fmt_num, fmt_value};

/// The listing, with the line of `step` lit and the booklet corrections flagged.
pub fn listing_ui(ui: &mut Ui, lesson: &dyn Lesson, step: Option<&Step>) {
    let current = step.map(|s| s.line);
    ui.label(RichText::new(lesson.caption()).strong());
    let lit = if ui.visuals().dark_mode {
        Color32::from_rgb(90, 70, 0)
    } else {
        Color32::from_rgb(255, 226, 140)
    };
    for l in lesson.listing() {
        let is_current = l.number != 0 && Some(l.number) == current;
        let number = if l.number == 0 {
            "   ".to_owned()
        } else {
            format!("{:>2}:", l.number)
        };
        let flag = if l.fix.is_some() { "◆" } else { " " };
        let text = format!(
            "{number}{flag}{}{}",
            "  ".repeat(usize::from(l.indent) + 1),
            l.text
        );
        let mut rich = RichText::new(text).monospace();
        if is_current {
            rich = rich.background_color(lit).strong();
        }
        if l.number == 0 {
            rich = rich.italics().weak();
        }
        let response = ui.label(rich);
        if let Some(fix) = l.fix {
            response.on_hover_text(fix);
        }
    }
    let fix = lesson
        .listing()
        .iter()
        .filter(|l| l.number != 0 && Some(l.number) == current)
        .find_map(|l| l.fix);
    if let Some(fix) = fix {
        ui.add_space(6.0);
        egui::Frame::group(ui.style()).show(ui, |ui| {
            ui.label(RichText::new("◆ Where this line differs from the booklet").strong());
            ui.label(fix);
        });
    }
}

/// A table variable (an edge table) as a small grid with a header row.
fn table_ui(ui: &mut Ui, name: &str, columns: &[&str], rows: &[Vec<f64>]) {
    if rows.is_empty() {
        ui.label(RichText::new("(empty)").monospace().weak());
        return;
    }
    egui::Grid::new(("table", name))
        .striped(true)
        .spacing([10.0, 1.0])
        .show(ui, |ui| {
            for c in columns {
                ui.label(RichText::new(*c).monospace().weak());
            }
            ui.end_row();
            for row in rows {
                for v in row {
                    ui.label(RichText::new(fmt_num(*v)).monospace());
                }
                ui.end_row();
            }
        });
}

/// The variables at `step`, one per row.
pub fn vars_ui(ui: &mut Ui, step: Option<&Step>) {
    let Some(step) = step else {
        ui.label("Nothing has run yet.");
        return;
    };
    // A value wider than the panel scrolls sideways here rather than widening the panel: the
    // panel's width, and so the grid's scale, must not change from one step to the next.
    egui::ScrollArea::horizontal()
        .id_salt("vars scroll")
        .show(ui, |ui| {
            egui::Grid::new("vars")
                .num_columns(2)
                .striped(true)
                .spacing([12.0, 3.0])
                .show(ui, |ui| {
                    for (name, value) in &step.vars {
                        ui.label(RichText::new(*name).monospace().strong());
                        if let Value::Table { columns, rows } = value {
                            table_ui(ui, name, columns, rows);
                        } else {
                            ui.label(RichText::new(fmt_value(value)).monospace());
                        }
                        ui.end_row();
                    }
                });
        });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_read_as_a_student_writes_them() {
        assert_eq!(fmt_num(3.0), "3");
        assert_eq!(fmt_num(-0.0), "0");
        assert_eq!(fmt_num(0.421875), "0.4219");
        assert_eq!(fmt_num(-2.5), "−2.5");
        assert_eq!(fmt_num(f64::INFINITY), "∞");
        assert_eq!(fmt_num(1e30), "1.0000e30");
    }

    #[test]
    fn points_show_their_position_first_and_colours_their_names() {
        let point = Value::Vector {
            labels: &["x", "y", "r"],
            values: [1.0, 2.5, 0.25].into(),
        };
        assert_eq!(fmt_value(&point), "(1, 2.5)  r 0.25");
        let colour = Value::Vector {
            labels: &["r", "g", "b"],
            values: [1.0, 0.5, 0.0].into(),
        };
        assert_eq!(fmt_value(&colour), "r 1  g 0.5  b 0");
    }
}
