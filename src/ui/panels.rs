//! The listing with the current line lit (or that line alone), and the variables.

use egui::{Color32, RichText, Ui};

use crate::lessons::{Lesson, ListingLine};
use crate::trace::{Step, Value};

pub use crate::trace::{fmt_num, fmt_value};

/// The colour behind the current listing line.
fn lit(ui: &Ui) -> Color32 {
    if ui.visuals().dark_mode {
        Color32::from_rgb(90, 70, 0)
    } else {
        Color32::from_rgb(255, 226, 140)
    }
}

/// A listing line as shown: its number, ◆ if the app corrects it, its indent and text.
fn line_text(l: &ListingLine) -> String {
    let number = if l.number == 0 {
        "   ".to_owned()
    } else {
        format!("{:>2}:", l.number)
    };
    let flag = if l.fix.is_some() { "◆" } else { " " };
    format!(
        "{number}{flag}{}{}",
        "  ".repeat(usize::from(l.indent) + 1),
        l.text
    )
}

/// The listing, with the line of `step` lit and the booklet corrections flagged. A ◆ line's
/// note shows when the line is current, or when the line is clicked or tapped (nothing is
/// left to hovering alone).
pub fn listing_ui(ui: &mut Ui, lesson: &dyn Lesson, step: Option<&Step>) {
    let current = step.map(|s| s.line);
    ui.label(RichText::new(lesson.caption()).strong());
    let lit = lit(ui);
    let opened_id = ui.make_persistent_id(("◆ opened", lesson.id()));
    let mut opened: Option<u32> = ui.data(|d| d.get_temp(opened_id));
    for l in lesson.listing() {
        let is_current = l.number != 0 && Some(l.number) == current;
        let mut rich = RichText::new(line_text(l)).monospace();
        if is_current {
            rich = rich.background_color(lit).strong();
        }
        if l.number == 0 {
            rich = rich.italics().weak();
        }
        if let Some(fix) = l.fix {
            let response = ui
                .add(egui::Label::new(rich).sense(egui::Sense::click()))
                .on_hover_text(fix);
            if response.clicked() {
                opened = if opened == Some(l.number) {
                    None
                } else {
                    Some(l.number)
                };
            }
        } else {
            ui.label(rich);
        }
    }
    ui.data_mut(|d| {
        if let Some(n) = opened {
            d.insert_temp(opened_id, n);
        } else {
            d.remove::<u32>(opened_id);
        }
    });
    let shown = |n: Option<u32>| {
        lesson
            .listing()
            .iter()
            .filter(|l| l.number != 0 && Some(l.number) == n)
            .find_map(|l| l.fix.map(|fix| (l.number, fix)))
    };
    let fixes = [shown(current), shown(opened).filter(|_| opened != current)];
    for (number, fix) in fixes.into_iter().flatten() {
        ui.add_space(6.0);
        egui::Frame::group(ui.style()).show(ui, |ui| {
            let heading = if Some(number) == current {
                "◆ Where this line differs from the booklet".to_owned()
            } else {
                format!("◆ Line {number}: where it differs from the booklet")
            };
            ui.label(RichText::new(heading).strong());
            ui.label(fix);
        });
    }
}

/// The listing line of `step` on its own, lit, for when the listing is out of view (`large`
/// in lecture mode, to be read from the back of the room).
pub fn current_line_ui(ui: &mut Ui, lesson: &dyn Lesson, step: Option<&Step>, large: bool) {
    let Some(step) = step else {
        return;
    };
    let Some(line) = lesson.listing().iter().find(|l| l.number == step.line) else {
        return;
    };
    let flag = if line.fix.is_some() { " ◆" } else { "" };
    let text = format!("line {}{flag}:  {}", line.number, line.text);
    let size = if large { 20.0 } else { 15.0 };
    let rich = RichText::new(text)
        .monospace()
        .size(size)
        .strong()
        .background_color(lit(ui));
    ui.add(egui::Label::new(rich).wrap());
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
