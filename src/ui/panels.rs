//! The listing with the current line lit (or that line alone), and the variables.

use egui::{Color32, RichText, Ui};

use crate::lessons::{Lesson, ListingLine};
use crate::stepping::Breakpoints;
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

/// The colour of a breakpoint's dot.
pub fn breakpoint_colour(ui: &Ui) -> Color32 {
    if ui.visuals().dark_mode {
        Color32::from_rgb(240, 90, 80)
    } else {
        Color32::from_rgb(200, 30, 30)
    }
}

/// A listing line as shown, in two parts: its number, ◆ if the app corrects it, and its
/// indent; then its text. The text is laid out on its own, so that a long line wraps under
/// itself and not back under the number.
fn line_parts(l: &ListingLine) -> (String, &'static str) {
    let number = if l.number == 0 {
        "   ".to_owned()
    } else {
        format!("{:>2}:", l.number)
    };
    let flag = if l.fix.is_some() { "◆" } else { " " };
    (
        format!("{number}{flag}{}", "  ".repeat(usize::from(l.indent) + 1)),
        l.text,
    )
}

/// The listing, with the line of `step` lit and the booklet corrections flagged. A ◆ line's
/// note shows when the line is current, or when the line is clicked or tapped (nothing is
/// left to hovering alone). With `breaks`, each numbered line's number can be clicked to set
/// or clear a breakpoint there (a dot in the margin marks one): the line clicked is returned.
pub fn listing_ui(
    ui: &mut Ui,
    lesson: &dyn Lesson,
    step: Option<&Step>,
    breaks: Option<&Breakpoints>,
) -> Option<u32> {
    let current = step.map(|s| s.line);
    ui.label(RichText::new(lesson.caption()).strong());
    let lit = lit(ui);
    let opened_id = ui.make_persistent_id(("◆ opened", lesson.id()));
    let mut opened: Option<u32> = ui.data(|d| d.get_temp(opened_id));
    let mut toggled = None;
    let mut lit_rect = None;
    for l in lesson.listing() {
        let is_current = l.number != 0 && Some(l.number) == current;
        let style = |rich: RichText| {
            let rich = if is_current {
                rich.background_color(lit).strong()
            } else {
                rich
            };
            if l.number == 0 {
                rich.italics().weak()
            } else {
                rich
            }
        };
        let (lead, text) = line_parts(l);
        // Top-aligned: a wrapped line's number stays beside its first row.
        let row = ui.horizontal_top(|ui| {
            ui.spacing_mut().item_spacing.x = 0.0;
            let lead = match breaks {
                Some(breaks) => {
                    // The number, in a margin wide enough for the breakpoint's dot.
                    let (number, lead) = lead.split_at(3);
                    let margin = style(RichText::new(format!("  {number}")).monospace());
                    if l.number == 0 {
                        ui.label(margin);
                    } else {
                        let bp = breaks.on(l.number);
                        let set = bp.is_some();
                        let r = ui
                            .add(egui::Label::new(margin).sense(egui::Sense::click()))
                            .on_hover_text(if set {
                                format!("Clear the breakpoint on line {}", l.number)
                            } else {
                                format!(
                                    "Set a breakpoint on line {}: Run to it with Shift+→",
                                    l.number
                                )
                            })
                            .on_hover_cursor(egui::CursorIcon::PointingHand);
                        if set {
                            let rect = r.rect;
                            let radius = (rect.height() * 0.28).min(6.0);
                            let centre = egui::pos2(rect.left() + radius + 2.0, rect.center().y);
                            let colour = breakpoint_colour(ui);
                            // A ring for a breakpoint with a condition: it stops only sometimes.
                            if bp.is_some_and(|b| b.condition.is_some()) {
                                ui.painter()
                                    .circle_stroke(centre, radius - 1.0, (2.0, colour));
                            } else {
                                ui.painter().circle_filled(centre, radius, colour);
                            }
                        }
                        super::controls::note_place(
                            ui.ctx(),
                            &format!("line {} number", l.number),
                            r.rect,
                        );
                        if r.clicked() {
                            toggled = Some(l.number);
                        }
                    }
                    lead.to_owned()
                }
                None => lead,
            };
            let lead = style(RichText::new(lead).monospace());
            let rich = style(RichText::new(text).monospace());
            // (A long line wraps at the panel's edge rather than widen the panel, each row
            // starting where the text does.)
            if let Some(fix) = l.fix {
                let sense = egui::Sense::click();
                let flag = ui.add(egui::Label::new(lead).sense(sense));
                let response = ui
                    .add(egui::Label::new(rich).wrap().sense(sense))
                    .on_hover_text(fix);
                if response.clicked() || flag.clicked() {
                    opened = if opened == Some(l.number) {
                        None
                    } else {
                        Some(l.number)
                    };
                }
            } else {
                ui.label(lead);
                ui.add(egui::Label::new(rich).wrap());
            }
        });
        if is_current {
            lit_rect = Some(row.response.rect);
        }
    }
    // When the step moves to another line, that line is scrolled into view (in a listing
    // taller than its panel), and only then: a listing scrolled by hand stays where it is.
    let lit_id = ui.make_persistent_id(("lit line", lesson.id()));
    // (Centred: the panel's height may still change a little as the variables settle.)
    scroll_into_view(ui, lit_rect, egui::Align::Center, lit_id, current);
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
    toggled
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

/// The variables at `step`, one per row; those the step changed since `before` (the step
/// before it) are lit, with the value they had beside them (`← (6, 3.1)`, or `new`).
pub fn vars_ui(ui: &mut Ui, step: Option<&Step>, before: Option<&Step>) {
    let Some(step) = step else {
        ui.label("Nothing has run yet.");
        return;
    };
    let changed = crate::trace::changed(before, step);
    let lit = lit(ui);
    // A long value wraps within the panel (a cut one would read as another value: p′ without
    // its v/w); only a table wider than the panel scrolls sideways. The panel's width, and so
    // the grid's scale, must not change from one step to the next.
    let width = ui.available_width();
    let mut changed_rows: Option<egui::Rect> = None;
    egui::ScrollArea::horizontal()
        .id_salt("vars scroll")
        .show(ui, |ui| {
            egui::Grid::new("vars")
                .num_columns(2)
                .striped(true)
                .spacing([12.0, 3.0])
                .max_col_width((width * 0.62).max(120.0))
                .show(ui, |ui| {
                    for (name, value) in &step.vars {
                        let is_changed = changed.contains(name);
                        let mut label = RichText::new(*name).monospace().strong();
                        if is_changed {
                            label = label.background_color(lit);
                        }
                        let row = ui.label(label);
                        if is_changed {
                            changed_rows =
                                Some(changed_rows.map_or(row.rect, |r| r.union(row.rect)));
                        }
                        row.on_hover_text(if is_changed {
                            "This step changed it"
                        } else {
                            "As the step before left it"
                        });
                        if let Value::Table { columns, rows } = value {
                            table_ui(ui, name, columns, rows);
                        } else if is_changed {
                            ui.horizontal_wrapped(|ui| {
                                let now = RichText::new(fmt_value(value)).monospace().strong();
                                ui.add(egui::Label::new(now.background_color(lit)).wrap());
                                // (On the first step everything is new: saying so
                                // on every row would only be noise.)
                                let was = match before.and_then(|b| b.var(name)) {
                                    Some(Value::Table { .. }) => "← (a table)".to_owned(),
                                    Some(was) => format!("← {}", fmt_value(was)),
                                    None if before.is_some() => "new".to_owned(),
                                    None => String::new(),
                                };
                                if !was.is_empty() {
                                    ui.label(RichText::new(was).monospace().weak());
                                }
                            });
                        } else {
                            let text = RichText::new(fmt_value(value)).monospace();
                            ui.add(egui::Label::new(text).wrap());
                        }
                        ui.end_row();
                    }
                });
        });
    // When the step changes, what it changed is scrolled into view (in a panel too short for
    // every variable), and only then: variables scrolled by hand stay where they are.
    let key = (step.line, step.pixels(), changed.clone());
    let key_id = ui.make_persistent_id("vars shown for");
    scroll_into_view(ui, changed_rows, egui::Align::Min, key_id, key);
}

/// Scrolls `rect` into view (placed by `align`) in the scroll area around `ui`, once for each
/// new `key` (the step's line, what it changed), on the first of the frames just after it
/// (half a second's worth: the first frames' layout may still move it) that finds it out of
/// view; then leaves it, so that a listing or variables scrolled by hand stay where they are.
/// No repaint is asked for: a scroll that moves something repaints by itself.
fn scroll_into_view<K: Clone + PartialEq + Send + Sync + 'static>(
    ui: &mut Ui,
    rect: Option<egui::Rect>,
    align: egui::Align,
    id: egui::Id,
    key: K,
) {
    let pass = ui.ctx().cumulative_pass_nr();
    let since = match ui.data(|d| d.get_temp::<(K, u64)>(id)) {
        Some((shown, since)) if shown == key => since,
        _ => {
            ui.data_mut(|d| d.insert_temp(id, (key, pass)));
            pass
        }
    };
    let Some(rect) = rect else { return };
    if pass.saturating_sub(since) > 30 || ui.clip_rect().contains_rect(rect) {
        return;
    }
    // Asked once for each key: the frames after it only catch a layout that moved it out of
    // view after the key came (the first frames of a page).
    let asked_id = id.with("asked");
    if ui.data(|d| d.get_temp::<u64>(asked_id)) == Some(since) {
        return;
    }
    ui.scroll_to_rect_animation(rect, Some(align), egui::style::ScrollAnimation::none());
    ui.data_mut(|d| d.insert_temp(asked_id, since));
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
