//! Predict the next step: the quiz's state, how it stops before each of the lesson's
//! decisions and checks the answer against the trace, and its line under the canvas.

use egui::{RichText, Ui};

use super::controls;
use super::PixelstepApp;
use crate::lessons;

/// Predict the next step: before each of the lesson's decisions (a step that writes a pixel,
/// the sign of P, the next active edge table, where a ray hits) the app stops and the student
/// answers; the trace says whether it is right.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Quiz {
    /// Whether the quiz is on.
    pub on: bool,
    /// Questions answered, and how many of them right.
    pub asked: u32,
    /// Right answers.
    pub right: u32,
    /// The step being asked about, while the app waits for an answer.
    pub awaiting: Option<usize>,
    /// What is asked about that step.
    pub question: Option<lessons::quiz::Question>,
    /// What the last answer was told: right or not, and why.
    pub feedback: Option<(bool, String)>,
    /// The step just answered (by a button, earlier in the frame than the gate), which the
    /// gate must not ask about again.
    answered: Option<usize>,
}

impl PixelstepApp {
    /// The quiz's state.
    pub fn quiz(&self) -> &Quiz {
        &self.quiz
    }

    /// Turns the quiz on (with a fresh score) or off. Not side by side: it asks about one
    /// lesson.
    pub fn set_quiz(&mut self, on: bool) {
        if on && self.compare.is_some() {
            self.message = Some("The quiz asks about one lesson: stop comparing first.".to_owned());
            return;
        }
        self.quiz = Quiz {
            on,
            ..Quiz::default()
        };
        self.keep_window();
    }

    /// The first step after `from` (up to `to`) the lesson asks about, and the question.
    fn first_question(&self, from: usize, to: usize) -> Option<(usize, lessons::quiz::Question)> {
        let last = self.trace.len().saturating_sub(1);
        (from + 1..=to.min(last))
            .find_map(|k| self.lesson().question(&self.trace, k).map(|q| (k, q)))
    }

    /// Holds the timeline before the next pixel-writing step while the quiz waits for an answer.
    pub(super) fn quiz_gate(&mut self, before: usize) {
        let before = match self.quiz.answered.take() {
            Some(k) if k > before => k,
            _ => before,
        };
        if !self.quiz.on {
            return;
        }
        let now = self.timeline.step;
        if let Some(k) = self.quiz.awaiting {
            if now >= k {
                self.timeline.step = k - 1;
                self.timeline.playing = false;
                return;
            }
            if now + 1 == k {
                return;
            }
            // Stepped back: the question no longer stands.
            self.quiz.awaiting = None;
            self.quiz.question = None;
            return;
        }
        if now > before {
            if let Some((k, q)) = self.first_question(before, now) {
                self.timeline.step = k - 1;
                self.timeline.playing = false;
                self.quiz.awaiting = Some(k);
                self.quiz.question = Some(q);
            }
        }
    }

    /// Scores an answer to the question about step `k`, says why, and takes the step.
    fn settle(&mut self, k: usize, (right, text): (bool, String)) {
        self.quiz.asked += 1;
        if right {
            self.quiz.right += 1;
        }
        self.quiz.feedback = Some((right, text));
        self.quiz.awaiting = None;
        self.quiz.question = None;
        self.quiz.answered = Some(k);
        self.timeline.step = k;
    }

    /// Takes option `i` as the answer to a waiting choice (the sign of P, the next table, what
    /// a ray meets).
    pub fn answer_choice(&mut self, i: usize) {
        let (Some(k), Some(q)) = (self.quiz.awaiting, &self.quiz.question) else {
            return;
        };
        if let Some(verdict) = q.check_choice(i) {
            self.settle(k, verdict);
        }
    }

    /// Answers a waiting "where does the ray hit?" with "it misses".
    pub fn answer_miss(&mut self) {
        let (Some(k), Some(q)) = (self.quiz.awaiting, &self.quiz.question) else {
            return;
        };
        if let Some(verdict) = q.check_point(None) {
            self.settle(k, verdict);
        }
    }

    /// Takes a click at device point `at` as the answer to the waiting question (a pixel, or
    /// where a ray hits).
    pub fn answer(&mut self, at: [f64; 2]) {
        let Some(k) = self.quiz.awaiting else {
            return;
        };
        match &self.quiz.question {
            Some(q @ lessons::quiz::Question::Point { .. }) => {
                if let Some(verdict) = q.check_point(Some(at)) {
                    self.settle(k, verdict);
                }
                return;
            }
            Some(lessons::quiz::Question::Choice { .. }) => return,
            _ => {}
        }
        self.quiz.awaiting = None;
        self.quiz.question = None;
        let steps = &self.trace.steps;
        let (from, to) = (
            steps[k - 1].pixels(),
            steps[k].pixels().min(self.trace.pixels.len()),
        );
        let written = &self.trace.pixels[from.min(to)..to];
        let (x, y) = lessons::nearest_pixel(at, 1e6);
        let right = written.iter().any(|f| (f.x, f.y) == (x, y));
        let truth = written
            .iter()
            .map(|f| crate::trace::fmt_pixel(f.x, f.y))
            .collect::<Vec<_>>()
            .join(", ");
        let text = if right {
            format!("Right: step {} writes {truth}.", k + 1)
        } else {
            format!(
                "Not ({x}, {y}): step {} (line {}) writes {truth}; the sentence above says why.",
                k + 1,
                steps[k].line
            )
        };
        self.settle(k, (right, text));
    }

    /// The quiz's line: the question, or what the last answer was told, and the score.
    pub(super) fn quiz_ui(&mut self, ui: &mut Ui) {
        ui.horizontal_wrapped(|ui| {
            let score = format!("Quiz: {} right of {}", self.quiz.right, self.quiz.asked);
            ui.label(RichText::new(score).strong());
            let next = self.practice.map_or(1, |s| s.wrapping_add(1));
            if controls::button(ui, true, "New practice input")
                .on_hover_text(
                    "Random inputs from a numbered seed; the link keeps the seed (practice=N), \
                     so the same exercise can be shared",
                )
                .clicked()
            {
                self.practise(next);
            }
            if let Some(seed) = self.practice {
                ui.label(RichText::new(format!("practice #{seed}")).weak());
            }
            ui.separator();
            match (&self.quiz.awaiting, &self.quiz.feedback) {
                (Some(k), _) => {
                    let warn = ui.visuals().warn_fg_color;
                    match self.quiz.question.clone() {
                        Some(lessons::quiz::Question::Choice {
                            prompt, options, ..
                        }) => {
                            ui.label(RichText::new(format!("Predict: {prompt}")).color(warn));
                            for (i, option) in options.iter().enumerate() {
                                if controls::button(ui, true, option).clicked() {
                                    self.answer_choice(i);
                                }
                            }
                        }
                        Some(lessons::quiz::Question::Point { prompt, .. }) => {
                            ui.label(RichText::new(format!("Predict: {prompt}")).color(warn));
                            if controls::button(ui, true, "It misses").clicked() {
                                self.answer_miss();
                            }
                        }
                        _ => {
                            ui.label(
                                RichText::new(format!(
                                    "Predict: click the pixel step {} writes.",
                                    k + 1
                                ))
                                .color(warn),
                            );
                        }
                    }
                }
                (None, Some((right, text))) => {
                    let colour = if *right {
                        egui::Color32::from_rgb(0, 158, 115)
                    } else {
                        egui::Color32::from_rgb(213, 94, 0)
                    };
                    ui.label(RichText::new(text).color(colour));
                }
                (None, None) => {
                    ui.label(
                        "Step on: before each decision (a pixel, a sign, a table, a ray's hit, a \
                         hierarchy's next node) \
                         you are asked what comes next.",
                    );
                }
            }
        });
    }
}
