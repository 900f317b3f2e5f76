//! Stepping like a debugger, in the app: breakpoints (a click on a listing line's number, a
//! condition typed beside it), *run to* the next or previous one (Shift+→, Shift+←; Play stops
//! at them), *step over* (↓) and *out* (↑), the pixels a step wrote marked for a moment, and
//! the steps behind a clicked pixel. What they compute is `crate::stepping`'s; this is where it
//! meets the timeline and the panels.

use std::collections::HashMap;

use egui::{Key, Modifiers, RichText, Ui};

use super::controls;
use super::permalink;
use super::PixelstepApp;
use crate::stepping::{self, Breakpoints, Cause, Nesting};

/// How long the pixels a step wrote stay marked after the step is shown, in seconds.
const FLASH: f64 = 0.5;

/// The most causes the pixel's list shows (a pixel a long run keeps testing).
const MOST_CAUSES: usize = 200;

/// The steps behind one pixel, for the inputs they were found for.
#[derive(Clone, Debug, PartialEq)]
pub struct WhyList {
    /// The pixel.
    pub pixel: (i64, i64),
    /// The steps that wrote it or name it, in order.
    pub causes: Vec<Cause>,
    /// The lesson and inputs they belong to (see [`inputs_key`]).
    key: String,
}

/// The steps that stop at a breakpoint, and the conditions that name a variable their line
/// never has, for the run and breakpoints they were found for.
#[derive(Clone, Debug, Default)]
struct Hits {
    /// The lesson, its inputs and its breakpoints, as text.
    key: String,
    /// The steps that stop, in order.
    steps: Vec<usize>,
    /// Conditions on unknown variables: the line, and what to say.
    unknown: Vec<(u32, String)>,
}

/// The debugger's state: every lesson's breakpoints, and what is worked out from them.
#[derive(Clone, Debug, Default)]
pub struct Debugger {
    /// The breakpoints, by lesson id (a line number means something in its listing only).
    breaks: HashMap<&'static str, Breakpoints>,
    /// A condition being typed, by line, while its field has the focus.
    typing: HashMap<u32, String>,
    /// Why a condition typed was not taken, by line.
    refused: HashMap<u32, String>,
    /// The steps that stop at a breakpoint, worked out last.
    hits: Option<Hits>,
    /// The list of the steps behind a clicked pixel, while it is open.
    pub(super) why: Option<WhyList>,
    /// The lesson step shown last frame, and since when (egui's clock).
    shown: Option<(usize, f64)>,
    /// The nesting of the run's steps, for the lesson's inputs and the trace's length it was
    /// worked out for: the buttons ask for it every frame, and on a 512 × 512 screen working
    /// it out goes through 100,000 steps.
    nesting: std::cell::RefCell<Option<(String, std::sync::Arc<Nesting>)>>,
}

/// What the debugger's buttons can do at the step shown (worked out before the timeline is
/// drawn, which holds the timeline while it draws them).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DebugBar {
    /// Whether *over* goes anywhere.
    over: bool,
    /// Whether *out* goes anywhere.
    out: bool,
    /// Whether any breakpoint is set.
    any: bool,
    /// The step's line, and whether it has a breakpoint.
    line: Option<(u32, bool)>,
}

/// A debugger button pressed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum DebugAction {
    /// Step over.
    Over,
    /// Step out.
    Out,
    /// To the next (or previous) breakpoint.
    Break {
        /// Forward.
        forward: bool,
    },
    /// Set or clear the breakpoint on this line.
    Toggle(u32),
}

impl DebugBar {
    /// The buttons on the timeline's row: over, out, and, once a breakpoint is set, to the
    /// previous and next one. With a mouse they are glyphs (their tips and the keys' line say
    /// what they do), so that the row keeps its width; on a touch screen, where nothing may
    /// be left to hovering, they say their names, and one more sets or clears a breakpoint
    /// on the step's line (a line's number is a small target for a finger). Returns the one
    /// pressed.
    pub fn ui(self, ui: &mut Ui, touch: bool) -> Option<DebugAction> {
        let mut act = None;
        let mut button = |ui: &mut Ui, on: bool, words: &str, glyph: &str, tip: &str, a| {
            let text = if touch { words } else { glyph };
            if controls::button(ui, on, text).on_hover_text(tip).clicked() {
                act = Some(a);
            }
        };
        button(
            ui,
            self.over,
            "↓ Over",
            "↓",
            "Step over (↓): the next step at this depth or shallower, past what is nested \
             under this one",
            DebugAction::Over,
        );
        button(
            ui,
            self.out,
            "↑ Out",
            "↑",
            "Step out (↑): the first step after the loop this one is in",
            DebugAction::Out,
        );
        if self.any {
            button(
                ui,
                true,
                "◀ Break",
                "◀●",
                "Back to the previous step that stops at a breakpoint (Shift+←)",
                DebugAction::Break { forward: false },
            );
            button(
                ui,
                true,
                "Break ▶",
                "●▶",
                "On to the next step that stops at a breakpoint (Shift+→)",
                DebugAction::Break { forward: true },
            );
        }
        if let (Some((line, set)), true) = (self.line, touch) {
            let text = if set {
                format!("● {line}")
            } else {
                format!("○ {line}")
            };
            if controls::toggle(ui, set, &text)
                .on_hover_text("Set or clear a breakpoint on the line this step is at")
                .clicked()
            {
                act = Some(DebugAction::Toggle(line));
            }
        }
        act
    }
}

/// What identifies a run: the lesson and its inputs.
fn inputs_key(app: &PixelstepApp) -> String {
    permalink::format(app.lesson(), 0)
}

impl PixelstepApp {
    /// The current lesson's breakpoints.
    pub fn breakpoints(&self) -> &Breakpoints {
        static NONE: std::sync::OnceLock<Breakpoints> = std::sync::OnceLock::new();
        self.debug
            .breaks
            .get(self.lesson().id())
            .unwrap_or_else(|| NONE.get_or_init(Breakpoints::default))
    }

    fn breakpoints_mut(&mut self) -> &mut Breakpoints {
        let id = self.lesson().id();
        self.debug.breaks.entry(id).or_default()
    }

    /// Sets a breakpoint on listing line `line` of the lesson shown, or clears the one there.
    pub fn toggle_breakpoint(&mut self, line: u32) {
        self.breakpoints_mut().toggle(line);
        self.debug.typing.remove(&line);
        self.debug.refused.remove(&line);
    }

    /// Gives the breakpoint on `line` the condition `text` (blank: none).
    pub fn set_breakpoint_condition(&mut self, line: u32, text: &str) -> Result<(), String> {
        let done = self.breakpoints_mut().set_condition(line, text);
        match &done {
            Ok(()) => self.debug.refused.remove(&line),
            Err(e) => self.debug.refused.insert(line, e.clone()),
        };
        done
    }

    /// Replaces the lesson's breakpoints with a link's (`bp=14,16[P > 0]`); returns what it
    /// could not use.
    pub(super) fn breakpoints_from_link(&mut self, text: Option<&str>) -> Vec<String> {
        let lines: Vec<u32> = self
            .lesson()
            .listing()
            .iter()
            .map(|l| l.number)
            .filter(|&n| n != 0)
            .collect();
        let (breaks, problems) = match text {
            Some(text) => Breakpoints::from_link(text, &lines),
            None => (Breakpoints::default(), Vec::new()),
        };
        *self.breakpoints_mut() = breaks;
        self.debug.typing.clear();
        self.debug.refused.clear();
        problems
    }

    /// The link's `&bp=…` field for the lesson's breakpoints ("" without any), encoded as the
    /// page's address keeps it (a condition's spaces and `>`).
    pub(super) fn breakpoints_link_field(&self) -> String {
        let bp = self.breakpoints();
        if bp.is_empty() {
            String::new()
        } else {
            format!("&bp={}", permalink::encode_for_hash(&bp.to_link()))
        }
    }

    /// The steps of the lesson's run that stop at a breakpoint (worked out once for each
    /// input and set of breakpoints: a condition reads every step's variables).
    pub fn breakpoint_hits(&mut self) -> Vec<usize> {
        self.hits_and_unknown().0
    }

    fn hits_and_unknown(&mut self) -> (Vec<usize>, Vec<(u32, String)>) {
        let bp = self.breakpoints().clone();
        let key = format!("{}|{}", inputs_key(self), bp.to_link());
        if let Some(h) = self.debug.hits.as_ref().filter(|h| h.key == key) {
            return (h.steps.clone(), h.unknown.clone());
        }
        let (steps, unknown) = bp.run_through(self.lesson(), &self.trace);
        self.debug.hits = Some(Hits {
            key,
            steps: steps.clone(),
            unknown: unknown.clone(),
        });
        (steps, unknown)
    }

    /// Shows step `k` of the lesson (side by side: the joint position where it is shown).
    pub fn go_to_lesson_step(&mut self, k: usize) {
        let k = k.min(self.trace.len().saturating_sub(1));
        self.timeline.step = self.compare.as_ref().map_or(k, |c| c.position_of(k));
        self.timeline.playing = false;
        self.keep_window();
    }

    /// Goes to the next step (or the one before) that stops at a breakpoint; says so when
    /// there is none.
    pub fn run_to_breakpoint(&mut self, forward: bool) {
        if self.breakpoints().is_empty() {
            self.message = Some(
                "No breakpoints yet: click a line's number in the listing to set one.".to_owned(),
            );
            return;
        }
        let hits = self.breakpoint_hits();
        let here = self.lesson_step();
        match stepping::next_hit(&hits, here, forward) {
            Some(k) => {
                self.message = None;
                self.go_to_lesson_step(k);
            }
            None => {
                self.message = Some(
                    if forward {
                        "No breakpoint stops after this step."
                    } else {
                        "No breakpoint stops before this step."
                    }
                    .to_owned(),
                );
            }
        }
    }

    /// The nesting of the lesson's steps (for over and out). The same inputs give the same
    /// steps whatever the trace's window, so it is kept until they change (or the trace ends
    /// elsewhere: the quiz's trace, with every step's variables, may stop sooner).
    fn nesting(&self) -> std::sync::Arc<Nesting> {
        let key = format!("{}|{}", inputs_key(self), self.trace.len());
        let mut kept = self.debug.nesting.borrow_mut();
        match &*kept {
            Some((k, n)) if *k == key => n.clone(),
            _ => {
                let n = std::sync::Arc::new(Nesting::of(self.lesson().listing(), &self.trace));
                *kept = Some((key, n.clone()));
                n
            }
        }
    }

    /// Step over: the next step at the same depth or shallower.
    pub fn step_over(&mut self) {
        match self.nesting().over(self.lesson_step()) {
            Some(k) => self.go_to_lesson_step(k),
            None => self.message = Some("Nothing comes after this step.".to_owned()),
        }
    }

    /// Step out: the first step after the loop this one is in.
    pub fn step_out(&mut self) {
        match self.nesting().out(self.lesson_step()) {
            Some(k) => self.go_to_lesson_step(k),
            None => {
                self.message = Some(
                    "This step is in no loop (or the run ends here): nothing to step out of."
                        .to_owned(),
                )
            }
        }
    }

    /// After the play clock moved from lesson step `before`: stops at the first breakpoint it
    /// passed.
    pub(super) fn stop_at_breakpoints(&mut self, before: usize) {
        let now = self.lesson_step();
        if now <= before || self.breakpoints().is_empty() {
            return;
        }
        let hits = self.breakpoint_hits();
        if let Some(k) = stepping::next_hit(&hits, before, true).filter(|&k| k <= now) {
            self.go_to_lesson_step(k);
            self.message = Some(format!(
                "Stopped at the breakpoint on line {}.",
                self.trace.steps[k].line
            ));
        }
    }

    /// The keys: ↓ over, ↑ out, Shift+→ and Shift+← the next and previous breakpoint. Read
    /// before the timeline's own keys, which would take Shift+→ for →.
    pub(super) fn debug_keys(&mut self, ui: &mut Ui) {
        if ui.ctx().egui_wants_keyboard_input() {
            return;
        }
        let count = |ui: &mut Ui, mods, key| ui.input_mut(|i| i.count_and_consume_key(mods, key));
        for _ in 0..count(ui, Modifiers::SHIFT, Key::ArrowRight) {
            self.run_to_breakpoint(true);
        }
        for _ in 0..count(ui, Modifiers::SHIFT, Key::ArrowLeft) {
            self.run_to_breakpoint(false);
        }
        for _ in 0..count(ui, Modifiers::NONE, Key::ArrowDown) {
            self.step_over();
        }
        for _ in 0..count(ui, Modifiers::NONE, Key::ArrowUp) {
            self.step_out();
        }
    }

    /// What the debugger's buttons on the timeline can do at the step shown.
    pub(super) fn debug_bar(&self) -> DebugBar {
        let k = self.lesson_step();
        let nesting = self.nesting();
        let line = self
            .trace
            .steps
            .get(k)
            .map(|s| (s.line, self.breakpoints().on(s.line).is_some()));
        DebugBar {
            over: nesting.over(k).is_some(),
            out: nesting.out(k).is_some(),
            any: !self.breakpoints().is_empty(),
            line,
        }
    }

    /// Does what a debugger button asked.
    pub(super) fn debug_act(&mut self, action: DebugAction) {
        match action {
            DebugAction::Over => self.step_over(),
            DebugAction::Out => self.step_out(),
            DebugAction::Break { forward } => self.run_to_breakpoint(forward),
            DebugAction::Toggle(line) => self.toggle_breakpoint(line),
        }
    }

    /// Under the listing: each breakpoint with its condition field and how often it stops,
    /// or a line on how to set one.
    pub(super) fn breakpoints_ui(&mut self, ui: &mut Ui) {
        ui.add_space(6.0);
        let list = self.breakpoints().list().to_vec();
        if list.is_empty() {
            ui.label(
                RichText::new(
                    "Click a line's number to set a breakpoint: Break ▶ (Shift+→) runs to it, \
                     Play stops at it. ↓ steps over, ↑ out of a loop.",
                )
                .weak()
                .small(),
            );
            return;
        }
        let (hits, unknown) = self.hits_and_unknown();
        ui.label(RichText::new("Breakpoints").strong());
        let mut remove = None;
        let mut take: Option<(u32, String)> = None;
        for b in &list {
            let stops = hits
                .iter()
                .filter(|&&k| self.trace.steps[k].line == b.line)
                .count();
            ui.horizontal_wrapped(|ui| {
                let dot = RichText::new(format!("● line {}", b.line))
                    .monospace()
                    .strong()
                    .color(super::panels::breakpoint_colour(ui));
                ui.label(dot);
                let times = match stops {
                    0 => "never stops".to_owned(),
                    1 => "stops once".to_owned(),
                    n => format!("stops {n} times"),
                };
                ui.label(RichText::new(times).weak());
                if controls::button(ui, true, "Remove")
                    .on_hover_text(format!("Clear the breakpoint on line {}", b.line))
                    .clicked()
                {
                    remove = Some(b.line);
                }
            });
            ui.horizontal(|ui| {
                ui.label("only if");
                let now = b
                    .condition
                    .as_ref()
                    .map_or(String::new(), |c| c.text.clone());
                // A condition that was refused stays in the field as typed, beside its reason.
                let refused = self.debug.refused.contains_key(&b.line);
                let text = self
                    .debug
                    .typing
                    .entry(b.line)
                    .or_insert_with(|| now.clone());
                let field = egui::TextEdit::singleline(text)
                    .id_salt(("condition", b.line))
                    .hint_text("P > 0, pixel = (5, 3) …")
                    .desired_width(ui.available_width().clamp(80.0, 260.0));
                let r = ui.add(field).on_hover_text(
                    "A condition on one variable, checked at each step on this line: P > 0, \
                     Y = 7, pixel = (5, 3), q.y ≤ 2.5, in shadow = true. Enter takes it; blank \
                     stops every time.",
                );
                controls::note_place(ui.ctx(), &format!("condition {}", b.line), r.rect);
                if r.lost_focus() {
                    if *text != now {
                        take = Some((b.line, text.clone()));
                    }
                } else if !r.has_focus() && !refused {
                    *text = now;
                }
            });
        }
        for (line, e) in self
            .debug
            .refused
            .iter()
            .map(|(l, e)| (*l, e.clone()))
            .chain(unknown)
            .collect::<Vec<_>>()
        {
            ui.colored_label(ui.visuals().warn_fg_color, format!("▲ line {line}: {e}"));
        }
        if let Some((line, text)) = take {
            if self.set_breakpoint_condition(line, &text).is_ok() {
                self.debug.typing.remove(&line);
            }
        }
        if let Some(line) = remove {
            self.toggle_breakpoint(line);
        }
        if controls::button(ui, true, "Clear all breakpoints").clicked() {
            self.breakpoints_mut().clear();
            self.debug.typing.clear();
            self.debug.refused.clear();
        }
    }

    /// Lists the steps behind pixel `pixel` of the lesson's run (the list opens over the
    /// canvas).
    pub fn why_pixel(&mut self, pixel: (i64, i64)) {
        let mut causes = stepping::why(self.lesson(), &self.trace, pixel.0, pixel.1);
        causes.truncate(MOST_CAUSES);
        self.debug.why = Some(WhyList {
            pixel,
            causes,
            key: inputs_key(self),
        });
    }

    /// The pixel whose steps are listed, to mark on the canvas.
    pub(super) fn asked_pixel(&self) -> Option<(i64, i64)> {
        self.debug.why.as_ref().map(|w| w.pixel)
    }

    /// The list of the steps behind a pixel, if one is open (for the tests).
    pub fn why_list(&self) -> Option<&WhyList> {
        self.debug.why.as_ref()
    }

    /// Closes the pixel's list.
    pub fn close_why(&mut self) {
        self.debug.why = None;
    }

    /// The pixel's list, as a window over the canvas: each step that wrote or named it, with
    /// its line and sentence; a click on one goes there. It follows the inputs (a drag), and
    /// closes with its ✕ or Escape.
    pub(super) fn why_ui(&mut self, ctx: &egui::Context) {
        let Some(list) = &self.debug.why else {
            return;
        };
        if list.key != inputs_key(self) {
            let pixel = list.pixel;
            self.why_pixel(pixel);
        }
        if ctx.input(|i| i.key_pressed(Key::Escape)) && !ctx.egui_wants_keyboard_input() {
            self.debug.why = None;
            return;
        }
        let Some(list) = self.debug.why.clone() else {
            return;
        };
        let here = self.lesson_step();
        let (x, y) = list.pixel;
        let mut open = true;
        let mut go = None;
        let space = ctx.content_rect();
        let width = (space.width() - 24.0).clamp(200.0, 420.0);
        // At first over the canvas's top right corner (last frame's), clear of the listing;
        // it can be dragged away.
        let canvas = controls::drawn(ctx)
            .and_then(|d| d.canvases.first().copied())
            .unwrap_or(space);
        let at = egui::pos2(
            (canvas.right() - width - 16.0).max(space.left() + 8.0),
            canvas.top() + 8.0,
        );
        // On a phone the canvas is the whole width: the list sits at the foot, over the tabs,
        // and leaves the grid in view.
        let phone = controls::layout(ctx).form == super::layout::Form::Phone;
        let window = egui::Window::new(format!("Why is pixel ({x}, {y}) as it is?"))
            .id(egui::Id::unique("why this pixel"))
            .open(&mut open)
            .collapsible(false)
            .resizable(false)
            .default_width(width)
            .max_width(width)
            .constrain(true);
        let window = if phone {
            window.anchor(egui::Align2::CENTER_BOTTOM, egui::vec2(0.0, -8.0))
        } else {
            window.default_pos(at)
        };
        let list_height = if phone { 0.22 } else { 0.45 } * space.height();
        let mut close = false;
        window.show(ctx, |ui| {
            // A close button a finger can hit (the title bar's ✕ is small on a phone).
            close = controls::button(ui, true, "Close")
                .on_hover_text("Close this list (Escape)")
                .clicked();
            if list.causes.is_empty() {
                ui.label(format!(
                    "No step wrote pixel ({x}, {y}) or named it: the algorithm never came \
                         near it."
                ));
                return;
            }
            let writes = list
                .causes
                .iter()
                .filter(|c| c.role == stepping::Role::Wrote)
                .count();
            ui.label(format!(
                "{} wrote it, {} more named it. Click one to go there.",
                match writes {
                    0 => "No step".to_owned(),
                    1 => "One step".to_owned(),
                    n => format!("{n} steps"),
                },
                list.causes.len() - writes
            ));
            egui::ScrollArea::vertical()
                .max_height(list_height.max(120.0))
                .show(ui, |ui| {
                    for c in &list.causes {
                        let head =
                            format!("Step {} · line {} · {}", c.step + 1, c.line, c.role_text());
                        let body = format!("{head}\n{}", c.text());
                        let r = ui.add(
                            egui::Button::selectable(c.step == here, RichText::new(body))
                                .wrap()
                                .min_size(egui::vec2(ui.available_width(), 0.0)),
                        );
                        controls::note_place(ui.ctx(), &format!("why step {}", c.step + 1), r.rect);
                        if r.clicked() {
                            go = Some(c.step);
                        }
                    }
                });
        });
        if let Some(k) = go {
            self.go_to_lesson_step(k);
        }
        if !open || close {
            self.debug.why = None;
        }
    }

    /// The debugger's state as JSON, for the page (see `web::pixelstep_debug`).
    pub fn debug_json(&mut self) -> String {
        let k = self.lesson_step();
        let hits = if self.breakpoints().is_empty() {
            Vec::new()
        } else {
            self.breakpoint_hits()
        };
        let why = self.debug.why.as_ref().map(|w| {
            serde_json::json!({
                "pixel": [w.pixel.0, w.pixel.1],
                "steps": w.causes.iter().map(|c| serde_json::json!([c.step, c.line, c.role_text()])).collect::<Vec<_>>(),
            })
        });
        serde_json::json!({
            "step": k,
            "line": self.trace.steps.get(k).map(|s| s.line),
            "bp": self.breakpoints().to_link(),
            "hits": hits,
            "why": why,
        })
        .to_string()
    }

    /// How many of the pixels shown the current step wrote, and how strongly to mark them:
    /// fully when the step is first shown, fading out over [`FLASH`] seconds.
    pub(super) fn flash(&mut self, ui: &Ui) -> Option<(usize, f32)> {
        let k = self.lesson_step();
        let now = ui.input(|i| i.time);
        let since = match self.debug.shown {
            Some((shown, since)) if shown == k => since,
            _ => {
                self.debug.shown = Some((k, now));
                now
            }
        };
        let left = 1.0 - (now - since) / FLASH;
        if left <= 0.0 {
            return None;
        }
        let step = self.trace.steps.get(k)?;
        let before = k
            .checked_sub(1)
            .and_then(|j| self.trace.steps.get(j))
            .map_or(0, |s| s.pixels());
        let wrote = step.pixels().saturating_sub(before);
        if wrote == 0 {
            return None;
        }
        ui.ctx().request_repaint();
        Some((wrote, left as f32))
    }
}
