//! The timeline: a position over the trace's steps, moved by buttons, the slider, the keys and
//! the play clock. It never re-runs the algorithm: it only picks which recorded step to show.

use egui::{Key, Modifiers, Ui};

use super::controls;

/// Playback speeds offered, in steps per second.
pub const SPEEDS: &[f32] = &[0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0];

/// Where the timeline is and whether it is playing.
#[derive(Clone, Debug, PartialEq)]
pub struct Timeline {
    /// The step shown, `0..len`.
    pub step: usize,
    /// True while the play clock advances the step.
    pub playing: bool,
    /// Steps per second while playing.
    pub speed: f32,
    /// Time owed to the play clock, in steps.
    owed: f64,
}

impl Default for Timeline {
    fn default() -> Self {
        Self {
            step: 0,
            playing: false,
            speed: 4.0,
            owed: 0.0,
        }
    }
}

impl Timeline {
    /// The last step of a trace of `len` steps.
    fn last(len: usize) -> usize {
        len.saturating_sub(1)
    }

    /// Moves by `delta` steps, staying inside the trace; stops playing at either end.
    pub fn step_by(&mut self, delta: isize, len: usize) {
        let target = self.step.saturating_add_signed(delta);
        self.step = target.min(Self::last(len));
        if self.step == Self::last(len) && delta > 0 {
            self.playing = false;
        }
    }

    /// Jumps to the first step.
    pub fn home(&mut self) {
        self.step = 0;
        self.playing = false;
    }

    /// Jumps to the last step.
    pub fn end(&mut self, len: usize) {
        self.step = Self::last(len);
        self.playing = false;
    }

    /// Starts or stops playing; playing from the end starts over.
    pub fn toggle_play(&mut self, len: usize) {
        if self.playing {
            self.playing = false;
        } else {
            if self.step >= Self::last(len) {
                self.step = 0;
            }
            self.playing = true;
            self.owed = 0.0;
        }
    }

    /// After a re-run with a new trace of `len` steps: stay at the end if we were there,
    /// otherwise keep the same step number (clamped).
    pub fn rerun(&mut self, old_len: usize, len: usize) {
        let was_at_end = old_len > 0 && self.step >= Self::last(old_len);
        self.step = if was_at_end {
            Self::last(len)
        } else {
            self.step.min(Self::last(len))
        };
    }

    /// Reads the keys: → PageDown next, ← PageUp back, Space play/pause, Home, End. Keys are
    /// consumed so that a focused widget does not act on them too; each press counts, even
    /// several in one frame.
    pub fn keys(&mut self, ui: &mut Ui, len: usize) {
        if ui.ctx().egui_wants_keyboard_input() {
            return;
        }
        let count = |ui: &mut Ui, key| {
            ui.input_mut(|i| i.count_and_consume_key(Modifiers::NONE, key)) as isize
        };
        let forward = count(ui, Key::ArrowRight) + count(ui, Key::PageDown);
        let back = count(ui, Key::ArrowLeft) + count(ui, Key::PageUp);
        if forward != back {
            self.playing = false;
            self.step_by(forward - back, len);
        }
        if count(ui, Key::Home) > 0 {
            self.home();
        }
        if count(ui, Key::End) > 0 {
            self.end(len);
        }
        if count(ui, Key::Space) % 2 == 1 {
            self.toggle_play(len);
        }
    }

    /// Advances the play clock by the frame's time and asks for the next frame while playing.
    pub fn tick(&mut self, ui: &Ui, len: usize) {
        if !self.playing {
            return;
        }
        let dt = f64::from(ui.input(|i| i.stable_dt)).min(0.25);
        self.owed += dt * f64::from(self.speed);
        let whole = self.owed.floor();
        if whole >= 1.0 {
            self.owed -= whole;
            self.step_by(whole as isize, len);
        }
        if self.playing {
            ui.ctx().request_repaint();
        }
    }

    /// The playback speed, as a drop-down.
    pub fn speed_ui(&mut self, ui: &mut Ui) {
        // "4 steps/s" names itself; a name beside it would be one more thing to wrap.
        let speed = egui::ComboBox::from_id_salt("speed")
            .selected_text(format!("{} steps/s", self.speed))
            .show_ui(ui, |ui| {
                for &s in SPEEDS {
                    ui.selectable_value(&mut self.speed, s, format!("{s} steps/s"));
                }
            })
            .response
            .on_hover_text("Playback speed");
        controls::name_combo(&speed, "Speed", &format!("{} steps/s", self.speed));
        controls::note(ui, "Speed", speed);
    }

    /// The controls: start, back, play/pause, next, end, then `after_steps` (the debugger's),
    /// the step and its line, the speed, then `more`, wrapped onto as many rows as the width
    /// needs, and the slider under them (`compact`, for a phone: short labels; `speed`:
    /// whether the speed is here, not in the menu).
    pub fn ui(
        &mut self,
        ui: &mut Ui,
        len: usize,
        line: Option<u32>,
        (compact, speed): (bool, bool),
        after_steps: &mut dyn FnMut(&mut Ui),
        more: &mut dyn FnMut(&mut Ui),
    ) {
        let last = Self::last(len);
        ui.horizontal_wrapped(|ui| {
            let at_start = self.step == 0;
            let at_end = self.step >= last;
            let start = if compact { "|◀" } else { "|◀ Start" };
            if controls::button(ui, !at_start, start)
                .on_hover_text("First step (Home)")
                .clicked()
            {
                self.home();
            }
            if controls::button(ui, !at_start, "◀ Back")
                .on_hover_text("Previous step (← or PageUp)")
                .clicked()
            {
                self.playing = false;
                self.step_by(-1, len);
            }
            let play = if self.playing { "|| Pause" } else { "▶ Play" };
            if controls::button(ui, len > 1, play)
                .on_hover_text("Play or pause (Space)")
                .clicked()
            {
                self.toggle_play(len);
            }
            if controls::button(ui, !at_end, "Next ▶")
                .on_hover_text("Next step (→ or PageDown)")
                .clicked()
            {
                self.playing = false;
                self.step_by(1, len);
            }
            let end = if compact { "▶|" } else { "End ▶|" };
            if controls::button(ui, !at_end, end)
                .on_hover_text("Last step (End)")
                .clicked()
            {
                self.end(len);
            }
            after_steps(ui);
            let label = match (line, compact) {
                (Some(n), false) => format!("Step {} of {len} · line {n}", self.step + 1),
                (Some(n), true) => format!("{}/{len} · line {n}", self.step + 1),
                (None, _) => "No steps".to_owned(),
            };
            let width = controls::text_width(ui, &label, egui::TextStyle::Monospace);
            controls::separated(ui, width + ui.spacing().item_spacing.x);
            // Whole, never broken across rows ("Step 1 of 2588 ·" above "line 1"): where the
            // row has no room left it moves down as one.
            ui.add(
                egui::Label::new(egui::RichText::new(label).strong().monospace())
                    .wrap_mode(egui::TextWrapMode::Extend),
            );
            if speed {
                // The box: its text, the arrow (as wide as the text is high) and padding.
                let text = format!("{} steps/s", self.speed);
                let width = controls::button_width(ui, &text) + ui.spacing().icon_width;
                controls::separated(ui, width);
                self.speed_ui(ui);
            }
            more(ui);
        });
        let mut step = self.step;
        let width = ui.available_width();
        ui.spacing_mut().slider_width = (width - 20.0).max(50.0);
        let slider = egui::Slider::new(&mut step, 0..=last)
            .show_value(false)
            .text("");
        let scrub = ui
            .add_enabled(len > 1, slider)
            .on_hover_text("Scrub through the steps");
        if controls::note(ui, "Steps", scrub).changed() {
            self.playing = false;
            self.step = step.min(last);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stepping_stays_inside_and_playing_stops_at_the_end() {
        let mut t = Timeline::default();
        t.step_by(-3, 10);
        assert_eq!(t.step, 0);
        t.toggle_play(10);
        t.step_by(50, 10);
        assert_eq!((t.step, t.playing), (9, false));
        t.toggle_play(10);
        assert_eq!(
            (t.step, t.playing),
            (0, true),
            "play from the end starts over"
        );
    }

    #[test]
    fn rerun_keeps_a_sensible_position() {
        let mut t = Timeline::default();
        t.end(40);
        t.rerun(40, 55);
        assert_eq!(t.step, 54, "at the end stays at the end");
        t.step = 30;
        t.rerun(55, 20);
        assert_eq!(t.step, 19, "clamped to the shorter trace");
        t.step = 5;
        t.rerun(20, 30);
        assert_eq!(t.step, 5, "otherwise the same step");
    }
}
