//! *Your code*: a student writes the lesson's algorithm as a script, runs it off the UI thread
//! ([`super::runner`]) and sees their run beside the lesson's own on one timeline, with the
//! verdict in words: it agrees, or here is the first difference, with both timelines at that
//! point and the pixel ringed. *Check on random inputs* does the same on practice inputs and
//! opens the first failing one, shrunk. The code is kept per lesson ([`super::kept`]) and in
//! the link (compressed), so a reload or a crash loses nothing.

mod panel;

use std::collections::HashMap;

use super::kept::Kept;
use super::runner::{Reply, ScriptRunner};
use super::PixelstepApp;
use crate::compare::Comparison;
use crate::student::practice::{Checking, Report};
use crate::student::verdict::{judge, Verdict};
use crate::student::{self, packed, Input, Run};

/// How many practice inputs *Check on random inputs* tries, and from which seed (the same as
/// `pixelstep check --random N` without `--seed`, so a grader sees what the student saw).
pub const RANDOM_INPUTS: usize = 200;
const RANDOM_SEED: u32 = 1;

/// Your code's state.
#[derive(Default)]
pub struct YourCode {
    /// The editor is open and runs show beside the lesson.
    pub(super) on: bool,
    /// Each lesson's code as the student left it, by lesson id.
    codes: HashMap<&'static str, String>,
    /// Where the code is kept across reloads.
    pub(super) kept: Kept,
    /// Runs the scripts.
    runner: ScriptRunner,
    /// What the run in flight is for.
    asked: Option<Asked>,
    /// The last run's verdict, for the lesson and code it ran.
    shown: Option<Shown>,
    /// The check on random inputs, while it runs and after.
    check: Option<Check>,
    /// The app's own version is shown.
    reveal: bool,
    /// The inputs changed since the run shown: run again when the runner is free.
    pub(super) again: bool,
    /// What went wrong that is not the script's doing (the engine, local storage).
    problem: Option<String>,
    /// The code that a reset or a link replaced in the editor, to go back to.
    replaced: Option<(&'static str, String)>,
    /// The step a link asked for: a position of the joint timeline, taken when the run comes.
    pub(super) link_step: Option<usize>,
    /// The link's fields for the code last written there, by lesson and code, so that the
    /// code is packed once, not every frame.
    link: std::cell::RefCell<Option<(&'static str, String, String)>>,
}

/// What a run is for.
enum Asked {
    /// Showing it beside the lesson, run on `inputs`; `jump`: moving the timeline to its
    /// first difference.
    Show {
        code: String,
        inputs: Vec<(String, Input)>,
        jump: bool,
    },
    /// The next input of the check on random inputs.
    Check,
}

/// A verdict shown, and what it is of.
struct Shown {
    lesson: &'static str,
    /// The code that ran (the lit line is of this code).
    code: String,
    verdict: Verdict,
    /// What the script printed.
    printed: Vec<String>,
    /// The inputs changed after it ran.
    stale: bool,
}

/// A check on random inputs.
struct Check {
    lesson: &'static str,
    code: String,
    checking: Checking,
    /// Why it stopped before its end, if it did.
    stopped: Option<String>,
}

impl PixelstepApp {
    /// Whether Your code is open.
    pub fn your_code(&self) -> bool {
        self.yours.on
    }

    /// Opens or closes Your code. It opens on a lesson that takes a student's code only (see
    /// [`student::CONTRACTS`]); closing puts the student's run away.
    pub fn set_your_code(&mut self, on: bool) {
        if on && student::contract(self.lesson().id()).is_none() {
            let ids: Vec<&str> = student::CONTRACTS.iter().map(|c| c.id).collect();
            self.message = Some(format!(
                "This lesson does not take your code yet; these do: {}.",
                ids.join(", ")
            ));
            return;
        }
        if on {
            self.set_quiz(false);
            if self.compare.as_ref().is_some_and(|c| !c.student) {
                self.stop_comparing();
            }
            let _ = self.code();
            // Where the panels are tabs, the editor's tab opens.
            self.tab = super::side::Tab::Code;
            self.panels_open = Some(true);
        } else {
            self.yours.runner.stop();
            self.yours.asked = None;
            self.yours.check = None;
            if self.compare.as_ref().is_some_and(|c| c.student) {
                self.stop_comparing();
            }
        }
        self.yours.on = on;
    }

    /// Where Your code keeps the students' code (a native window's folder; tests keep none).
    pub fn keep_code_in(&mut self, kept: Kept) {
        self.yours.kept = kept;
    }

    /// The current lesson's code: as the student left it, else as kept from before, else the
    /// lesson's starter.
    pub fn code(&mut self) -> String {
        let id = self.lesson().id();
        if let Some(code) = self.yours.codes.get(id) {
            return code.clone();
        }
        let code = self
            .yours
            .kept
            .load(id)
            .unwrap_or_else(|| student::starter(self.lesson()));
        self.yours.codes.insert(id, code.clone());
        code
    }

    /// Replaces the current lesson's code (and keeps it).
    pub fn set_code(&mut self, code: String) {
        let id = self.lesson().id();
        if let Err(e) = self.yours.kept.save(id, &code) {
            self.yours.problem = Some(e);
        }
        self.yours.codes.insert(id, code);
    }

    /// The verdict on the last run, if one is shown.
    pub fn verdict(&self) -> Option<&Verdict> {
        self.yours
            .shown
            .as_ref()
            .filter(|s| s.lesson == self.lesson().id())
            .map(|s| &s.verdict)
    }

    /// The check on random inputs: its report once it is done.
    pub fn check_report(&self) -> Option<&Report> {
        self.yours.check.as_ref()?.checking.report()
    }

    /// Whether a script is running (a run, or the check on random inputs).
    pub fn code_running(&self) -> bool {
        self.yours.runner.busy() || self.yours.asked.is_some()
    }

    /// Runs the current lesson's code on its inputs, to show beside it; `jump` moves the
    /// timeline to the first difference when it comes back.
    pub fn run_code(&mut self, ctx: &egui::Context, jump: bool) {
        let code = self.code();
        // (A check's report stays: its failing input is opened by a run like this one.)
        self.yours.again = false;
        self.yours.problem = None;
        let lesson = self.lesson();
        let screen = lesson.screen();
        let inputs = student::inputs(lesson);
        self.yours
            .runner
            .start(ctx, &code, &inputs, (screen.width, screen.height));
        self.yours.asked = Some(Asked::Show { code, inputs, jump });
    }

    /// Checks the current lesson's code on [`RANDOM_INPUTS`] practice inputs, one run at a
    /// time (see [`Self::poll_code`]).
    pub fn check_code(&mut self, ctx: &egui::Context) {
        let code = self.code();
        self.yours.problem = None;
        let checking = Checking::new(self.lesson(), RANDOM_INPUTS, RANDOM_SEED);
        self.yours.check = Some(Check {
            lesson: self.lesson().id(),
            code,
            checking,
            stopped: None,
        });
        self.next_check_run(ctx);
    }

    /// Stops the run in flight (and the check on random inputs).
    pub fn stop_code(&mut self) {
        self.yours.runner.stop();
        if let (Some(Asked::Check), Some(check)) = (&self.yours.asked, &mut self.yours.check) {
            check.stopped = Some("stopped".to_owned());
        }
        self.yours.asked = None;
        self.yours.again = false;
    }

    /// Called once a frame: takes a run that came back, goes on with the check on random
    /// inputs, and runs the code again on inputs that changed.
    pub(super) fn poll_code(&mut self, ctx: &egui::Context) {
        if let Some(reply) = self.yours.runner.poll() {
            match self.yours.asked.take() {
                Some(Asked::Show { code, inputs, jump }) => {
                    self.show_run(reply, code, &inputs, jump);
                }
                Some(Asked::Check) => self.take_check_run(ctx, reply),
                None => {}
            }
        }
        if self.yours.on && self.yours.again && !self.code_running() {
            self.run_code(ctx, false);
        }
        if self.code_running() {
            // The timeout is checked each frame, however quiet the page.
            ctx.request_repaint_after(std::time::Duration::from_millis(250));
        }
    }

    /// Stops what runs for the lesson shown before; Your code closes on a lesson that takes
    /// no code.
    pub(super) fn lesson_changed_for_code(&mut self) {
        self.yours.runner.stop();
        self.yours.asked = None;
        self.yours.again = false;
        if student::contract(self.lesson().id()).is_none() {
            self.yours.on = false;
        }
    }

    /// Notes that the inputs changed: the run shown is of the old ones, and runs again.
    pub(super) fn inputs_changed_for_code(&mut self) {
        if self.compare.as_ref().is_some_and(|c| c.student) {
            self.yours.again = true;
            if let Some(s) = &mut self.yours.shown {
                s.stale = true;
            }
        }
    }

    /// Shows a run that came back beside the lesson, with its verdict.
    fn show_run(&mut self, reply: Reply, code: String, inputs: &[(String, Input)], jump: bool) {
        let run = match reply {
            Reply::Run(run) => run,
            Reply::Failed(why) => {
                self.yours.problem = Some(why);
                return;
            }
        };
        let Run {
            trace,
            printed,
            error,
            ..
        } = run.as_ref();
        let lesson = self.lessons[self.current].as_ref();
        // The inputs changed while it ran (a drag goes on): the run is of inputs no longer
        // shown, so it is dropped, and the code runs again on the new ones.
        if student::inputs(lesson) != inputs {
            self.yours.again = true;
            return;
        }
        let verdict = judge(lesson, &lesson.trace(), &run);
        let syntax = error.as_ref().is_some_and(|e| e.syntax);
        self.yours.shown = Some(Shown {
            lesson: lesson.id(),
            code,
            verdict,
            printed: printed.clone(),
            stale: false,
        });
        if syntax || trace.is_empty() {
            // Nothing ran: nothing to show beside the lesson.
            if self.compare.as_ref().is_some_and(|c| c.student) {
                self.stop_comparing();
            }
            return;
        }
        let step = self.lesson_step();
        let asked = self.yours.link_step.take();
        match self.compare.as_mut().filter(|c| c.student) {
            Some(c) => c.set_run(lesson, &self.trace, trace.clone()),
            None => {
                self.compare = Comparison::of_run(lesson, &self.trace, trace.clone());
                self.timeline.playing = false;
            }
        }
        let Some(c) = &self.compare else {
            return;
        };
        self.timeline.step = match self.yours.shown.as_ref().map(|s| &s.verdict) {
            Some(Verdict::Differs(d)) if jump => c.position_of_both(d.lesson_step, d.student_step),
            // A script that stopped: where it stopped.
            Some(Verdict::Failed(_)) if jump => c.position_of_both(0, c.trace.len() - 1),
            _ => asked.map_or_else(|| c.position_of(step), |k| k.min(c.len() - 1)),
        };
        self.keep_window();
    }

    /// Asks for the check's next run, or leaves it done.
    fn next_check_run(&mut self, ctx: &egui::Context) {
        let Some(check) = &self.yours.check else {
            return;
        };
        match check.checking.need() {
            Some((inputs, screen)) => {
                let code = check.code.clone();
                self.yours.runner.start(ctx, &code, &inputs, screen);
                self.yours.asked = Some(Asked::Check);
            }
            None => self.yours.asked = None,
        }
    }

    /// Gives the check a run that came back, and asks for the next.
    fn take_check_run(&mut self, ctx: &egui::Context, reply: Reply) {
        let Some(check) = &mut self.yours.check else {
            return;
        };
        match reply {
            Reply::Run(run) => {
                check.checking.give(&run);
                self.next_check_run(ctx);
            }
            Reply::Failed(why) => check.stopped = Some(why),
        }
    }

    /// Opens the check's failing input (shrunk) and runs the code on it, at its difference.
    fn open_failure(&mut self, ctx: &egui::Context) {
        let Some(failure) = self.check_report().and_then(|r| r.failure.clone()) else {
            return;
        };
        for (name, value) in &failure.inputs {
            let _ = self.lesson_mut().set_param(name, value);
        }
        self.rerun();
        self.run_code(ctx, true);
    }

    /// The permalink's fields for Your code: `yours=1`, and `code=` (packed) when the code is
    /// not the starter.
    pub(super) fn code_link_fields(&self) -> String {
        if !self.yours.on {
            return String::new();
        }
        let id = self.lesson().id();
        let Some(code) = self.yours.codes.get(id) else {
            return "&yours=1".to_owned();
        };
        let mut kept = self.yours.link.borrow_mut();
        if let Some((_, _, fields)) = kept.as_ref().filter(|(l, c, _)| *l == id && c == code) {
            return fields.clone();
        }
        let fields = if *code == student::starter(self.lesson()) {
            "&yours=1".to_owned()
        } else {
            format!("&yours=1&code={}", packed::pack(code))
        };
        *kept = Some((id, code.clone(), fields.clone()));
        fields
    }

    /// Opens Your code from a link: `packed` is its `code=` field, if any. The code the student
    /// had for this lesson is kept, to go back to. Gives what could not be read.
    pub(super) fn open_code_link(&mut self, packed: Option<&str>) -> Result<(), String> {
        self.set_your_code(true);
        if !self.yours.on {
            return Err("yours=1: this lesson does not take your code".to_owned());
        }
        self.yours.shown = None;
        let Some(text) = packed else {
            return Ok(());
        };
        let code = packed::unpack(text).map_err(|e| format!("code=…: {e}"))?;
        let mine = self.code();
        let starter = student::starter(self.lesson());
        if mine != code {
            if mine != starter {
                self.yours.replaced = Some((self.lesson().id(), mine));
            }
            self.set_code(code.clone());
        }
        // The code a link brings runs at once (the starter has nothing to show).
        self.yours.again = code != starter;
        Ok(())
    }

    /// The ring on the canvases: the pixel of the first difference shown, if any.
    pub(super) fn code_ring(&self) -> Option<(i64, i64)> {
        match self.verdict()? {
            Verdict::Differs(d) if self.compare.as_ref().is_some_and(|c| c.student) => d.pixel,
            _ => None,
        }
    }

    /// The code whose lines a student's trace names: the code of the run shown.
    pub(super) fn code_run_shown(&self) -> Option<&str> {
        self.yours.shown.as_ref().map(|s| s.code.as_str())
    }

    /// Your code's state for the browser test (see `web::pixelstep_your_code`); `ctx` says
    /// whether a text field (the editor, when Your code is on) has the keyboard.
    pub(super) fn note_code(&self, ctx: &egui::Context) {
        #[cfg(not(target_arch = "wasm32"))]
        let _ = ctx;
        #[cfg(target_arch = "wasm32")]
        {
            let id = self.lesson().id();
            let code = self.yours.codes.get(id).cloned().unwrap_or_default();
            let verdict = self.verdict().map(Verdict::to_json);
            let check = self.check_report().map(|r| {
                serde_json::json!({
                    "tried": r.tried,
                    "agreed": r.agreed,
                    "failure": r.failure.as_ref().map(|f| f.link_fields()),
                })
            });
            let state = serde_json::json!({
                "on": self.yours.on,
                "running": self.code_running(),
                "typing": ctx.egui_wants_keyboard_input(),
                "code": code,
                "verdict": verdict,
                "check": check,
                "problem": self.yours.problem,
                "side_by_side": self.compare.as_ref().is_some_and(|c| c.student),
                "student_step": self.compare.as_ref().filter(|c| c.student).map(|c| c.steps(self.timeline.step).1),
                "lesson_step": self.lesson_step(),
            });
            super::web::note_your_code(state.to_string());
        }
    }
}
