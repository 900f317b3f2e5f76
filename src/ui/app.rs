//! The app's state and what it does: the lessons, the trace and the step shown, permalinks,
//! decks, the quiz and comparison. What it draws, and where, is in `shell.rs` (the frame and
//! its layouts), `menus.rs` (the top bar) and `side.rs` (listing, variables, notes, inputs).

use egui::Ui;

use super::canvas::Zoom;
use super::permalink;
pub use super::quiz::Quiz;
use super::timeline::{Timeline, SPEEDS};
use crate::compare::Comparison;
use crate::lessons::{self, Lesson};
use crate::trace::Trace;

/// The lesson a bare URL opens: the first algorithm, Algorithm 1.1 (§1.2 before it is a
/// mapping, not a rasterizer).
pub const START_LESSON: &str = "dda-line";

/// The whole app's state.
pub struct PixelstepApp {
    /// Every lesson, each keeping its own inputs while another is shown.
    pub(super) lessons: Vec<Box<dyn Lesson>>,
    /// The index of the lesson shown.
    pub(super) current: usize,
    /// The current lesson's trace; rebuilt only when an input changes.
    pub(super) trace: Trace,
    /// Which step is shown, and playback.
    pub(super) timeline: Timeline,
    /// When true, dragged handles snap to pixel centres (Shift does the same while held).
    pub(super) snap: bool,
    /// A message for the user (such as the permalink fields that were ignored).
    pub(super) message: Option<String>,
    /// True once the app's fonts are installed (they apply from the frame after).
    pub(super) fonts_ready: bool,
    /// The hash the page shows (as last written or opened), to notice when the user changes it.
    pub(super) hash: String,
    /// The text being typed into an input's field, by input name, while it has the focus.
    pub(super) edits: std::collections::HashMap<&'static str, String>,
    /// The theme chosen (by the buttons or a link), or `None` to follow the system.
    pub(super) theme: Option<egui::Theme>,
    /// Embedded in another page: only the canvas and the timeline.
    pub(super) embed: bool,
    /// Lecture (projector) mode: large type, thick lines.
    pub(super) lecture: bool,
    /// The zoom lecture mode last applied, to leave the user's own zoom alone otherwise.
    pub(super) applied_lecture: Option<bool>,
    /// The listing and variables shown (true) or put away (false) by the user (key H, the
    /// *Listing* button, a tab); `None` keeps the layout's own choice.
    pub(super) panels_open: Option<bool>,
    /// The tab open under the canvas, in the layouts that use tabs.
    pub(super) tab: super::side::Tab,
    /// The form and lecture mode of the last frame's layout: when either changes (a phone
    /// turned, a window resized) the panels go back to the new layout's own choice.
    pub(super) laid_out: Option<(super::layout::Form, bool)>,
    /// A touch screen (true) or not, when set by the caller; otherwise as detected.
    pub(super) touch: Option<bool>,
    /// The height of the top bar and the step's panel in the last frame (points), from which
    /// the tabs know how much the grid leaves them.
    pub(super) chrome: f32,
    /// The height of the phone's side column's foot (timeline and tabs) in the last frame.
    pub(super) foot: f32,
    /// The height the canvas wanted in the last frame (see `CanvasEvents::wants_height`).
    pub(super) canvas_wants: f32,
    /// The screen blanked (key B), as a slide show does.
    pub(super) blank: bool,
    /// Predict-the-next-pixel practice.
    pub(super) quiz: Quiz,
    /// A lecture's deck: links (without the view's fields) to step through in order.
    pub(super) deck: Vec<String>,
    /// Which of the deck's links is shown.
    pub(super) slide: usize,
    /// A second lesson (or variant) beside the first, on its inputs and one timeline.
    pub(super) compare: Option<Comparison>,
    /// The seed the inputs were made from for practice, until they are changed.
    pub(super) practice: Option<u32>,
    /// How far the canvas is zoomed in, and on what (both canvases, side by side).
    pub(super) zoom: Zoom,
    /// Your code: the student's own script, run beside the lesson.
    pub(super) yours: super::your_code::YourCode,
    /// Breakpoints, and the steps behind a clicked pixel.
    pub(super) debug: super::debugger::Debugger,
    /// How much of a frame the full view may take to refine: a few milliseconds in the app;
    /// tests that want each frame settled set
    /// [`RefineBudget::Whole`](super::canvas::RefineBudget::Whole).
    pub refine: super::canvas::RefineBudget,
}

/// How much bigger everything is in lecture mode.
pub const LECTURE_ZOOM: f32 = 1.4;

impl Default for PixelstepApp {
    fn default() -> Self {
        Self::new(None)
    }
}

impl PixelstepApp {
    /// The app, opened on the permalink `hash` if one is given (else on [`START_LESSON`]).
    pub fn new(hash: Option<&str>) -> Self {
        let lessons = lessons::all();
        let current = lessons
            .iter()
            .position(|l| l.id() == START_LESSON)
            .unwrap_or(0);
        let trace = lessons[current].trace_around(0);
        let mut app = Self {
            lessons,
            current,
            trace,
            timeline: Timeline::default(),
            snap: false,
            message: None,
            fonts_ready: false,
            hash: String::new(),
            edits: std::collections::HashMap::new(),
            theme: None,
            embed: false,
            lecture: false,
            applied_lecture: None,
            panels_open: None,
            tab: super::side::Tab::default(),
            laid_out: None,
            touch: None,
            chrome: 0.0,
            canvas_wants: 0.0,
            foot: 0.0,
            blank: false,
            deck: Vec::new(),
            slide: 0,
            quiz: Quiz::default(),
            compare: None,
            practice: None,
            zoom: Zoom::FIT,
            yours: super::your_code::YourCode::default(),
            debug: super::debugger::Debugger::default(),
            refine: super::canvas::RefineBudget::default(),
        };
        if let Some(hash) = hash.filter(|h| !h.trim_start_matches('#').is_empty()) {
            app.open_link(hash);
            // The page still shows the link as given; the first frame rewrites it in full.
            app.hash = hash.trim_start_matches('#').to_owned();
        }
        app
    }

    /// The lesson shown.
    pub fn lesson(&self) -> &dyn Lesson {
        self.lessons[self.current].as_ref()
    }

    /// The lesson shown, to change its inputs (call [`Self::rerun`] after).
    pub fn lesson_mut(&mut self) -> &mut dyn Lesson {
        self.lessons[self.current].as_mut()
    }

    /// The current trace.
    pub fn trace(&self) -> &Trace {
        &self.trace
    }

    /// The timeline's position: the step shown (side by side, a position of the joint
    /// timeline; see [`Self::lesson_step`]).
    pub fn step(&self) -> usize {
        self.timeline.step
    }

    /// The step of the (left-hand) lesson shown.
    pub fn lesson_step(&self) -> usize {
        match &self.compare {
            Some(c) => c.steps(self.timeline.step).0,
            None => self.timeline.step,
        }
    }

    /// How many positions the timeline has: the trace's steps, or side by side the joint
    /// timeline's positions.
    pub fn span(&self) -> usize {
        self.compare
            .as_ref()
            .map_or(self.trace.len(), Comparison::len)
    }

    /// The lesson shown beside this one, if any.
    pub fn comparison(&self) -> Option<&Comparison> {
        self.compare.as_ref()
    }

    /// Puts lesson `id` beside the current one, on its inputs but for `own`; the timeline
    /// becomes the joint one, at the position of the step shown. The quiz stops (it asks
    /// about one lesson).
    pub fn compare_with(&mut self, id: &str, own: Vec<(String, String)>) -> Result<(), String> {
        let step = self.lesson_step();
        let (made, problems) = Comparison::new(self.lesson(), &self.trace, id, own)?;
        self.timeline.step = made.position_of(step);
        self.timeline.playing = false;
        self.compare = Some(made);
        self.set_quiz(false);
        self.keep_window();
        if problems.is_empty() {
            Ok(())
        } else {
            Err(problems.join("; "))
        }
    }

    /// New inputs for practice from `seed` (the same seed gives the same inputs, and the link
    /// says which), from the first step.
    pub fn practise(&mut self, seed: u32) {
        self.lesson_mut().practise(seed);
        self.rerun();
        self.practice = Some(seed);
        self.timeline.step = 0;
        self.timeline.playing = false;
        self.keep_window();
    }

    /// The seed the inputs were made from for practice, while they are unchanged.
    pub fn practice(&self) -> Option<u32> {
        self.practice
    }

    /// Back to one lesson, at the step it showed.
    pub fn stop_comparing(&mut self) {
        self.timeline.step = self.lesson_step();
        self.compare = None;
        self.keep_window();
    }

    /// The message shown to the user, if any.
    pub fn message(&self) -> Option<&str> {
        self.message.as_deref()
    }

    /// Shows lesson `index` (its inputs as it last had them), from its first step.
    pub fn select(&mut self, index: usize) {
        if index >= self.lessons.len() {
            return;
        }
        self.current = index;
        self.compare = None;
        self.close_why();
        self.lesson_changed_for_code();
        self.zoom = Zoom::FIT;
        let speed = self.timeline.speed;
        self.timeline = Timeline::default();
        self.timeline.speed = speed;
        self.trace = self.record();
    }

    /// Records the lesson shown: with every step's variables while the quiz is on (it looks
    /// ahead for its next question), otherwise with those around the step shown.
    fn record(&self) -> Trace {
        if self.quiz.on {
            self.lesson().trace()
        } else {
            self.lesson().trace_around(self.lesson_step())
        }
    }

    /// Records again when the step shown has left the trace's window (or the quiz wants every
    /// step's variables), and the same for the lesson beside it. The steps and pixels do not
    /// change, only which steps have their variables.
    pub fn keep_window(&mut self) {
        if self.quiz.on {
            if !self.trace.keeps_all() {
                self.trace = self.record();
                // A trace with every step's variables can stop earlier, at its memory cap.
                self.timeline.step = self.timeline.step.min(self.span().saturating_sub(1));
            }
        } else {
            let k = self.lesson_step();
            self.lessons[self.current].show_step(&mut self.trace, k);
        }
        let position = self.timeline.step;
        if let Some(c) = self.compare.as_mut() {
            c.keep_window(position);
        }
    }

    /// Re-runs the algorithm after an input changed, keeping the step position sensible.
    pub fn rerun(&mut self) {
        self.quiz.awaiting = None;
        self.quiz.question = None;
        self.practice = None;
        let old_len = self.span();
        self.trace = self.record();
        if let Some(c) = self.compare.as_mut() {
            c.follow(self.lessons[self.current].as_ref(), &self.trace);
        }
        self.inputs_changed_for_code();
        self.timeline.rerun(old_len, self.span());
        self.keep_window();
    }

    /// The permalink of what is shown (without `#`): the lesson's inputs and step, then the
    /// view's own fields where they differ from the defaults.
    pub fn permalink(&self) -> String {
        let mut out = permalink::format(self.lesson(), self.timeline.step);
        if let Some(c) = &self.compare {
            out.push_str(&c.link_fields());
        }
        out.push_str(&self.code_link_fields());
        out.push_str(&self.breakpoints_link_field());
        match self.theme {
            Some(egui::Theme::Light) => out.push_str("&theme=light"),
            Some(egui::Theme::Dark) => out.push_str("&theme=dark"),
            None => {}
        }
        if self.snap {
            out.push_str("&snap=1");
        }
        if self.timeline.speed != Timeline::default().speed {
            out.push_str(&format!("&speed={}", self.timeline.speed));
        }
        if self.embed {
            out.push_str("&embed=1");
        }
        if self.lecture {
            out.push_str("&lecture=1");
        }
        if self.quiz.on {
            out.push_str("&quiz=1");
        }
        if let Some(seed) = self.practice {
            out.push_str(&format!("&practice={seed}"));
        }
        if let Some(zoom) = self.zoom.to_link() {
            out.push_str(&format!("&zoom={zoom}"));
        }
        if !self.deck.is_empty() {
            let entries: Vec<String> = self.deck.iter().map(|l| permalink::encode(l)).collect();
            out.push_str(&format!(
                "&deck={}&slide={}",
                entries.join("%7C"),
                self.slide + 1
            ));
        }
        out
    }

    /// The deck's links and which one is shown.
    pub fn deck(&self) -> (&[String], usize) {
        (&self.deck, self.slide)
    }

    /// Adds the current view (lesson, inputs, step, the lesson beside it, the zoom) to the end
    /// of the deck and shows it there.
    pub fn add_to_deck(&mut self) {
        let mut link = permalink::format(self.lesson(), self.timeline.step);
        if let Some(c) = &self.compare {
            link.push_str(&c.link_fields());
        }
        // A slide can show a student's code run beside the lesson (a mistake to discuss), and
        // the breakpoints a lecturer set to run to.
        link.push_str(&self.code_link_fields());
        link.push_str(&self.breakpoints_link_field());
        // A slide can show a detail: it keeps the zoom too.
        if let Some(zoom) = self.zoom.to_link() {
            link.push_str(&format!("&zoom={zoom}"));
        }
        self.deck.push(link);
        self.slide = self.deck.len() - 1;
    }

    /// Opens deck entry `k`, keeping the view (lecture mode, theme, the deck itself).
    pub fn go_to_slide(&mut self, k: usize) {
        let Some(link) = self.deck.get(k).cloned() else {
            return;
        };
        self.open_keeping_view(&link);
        self.slide = k;
    }

    /// Opens `link` (lesson, inputs, step, the lesson beside it) but keeps the view's own
    /// settings: theme, snapping, speed, embedding, lecture mode and the deck.
    pub fn open_keeping_view(&mut self, link: &str) {
        let quiz = self.quiz.on;
        let keep = (
            self.theme,
            self.snap,
            self.timeline.speed,
            self.embed,
            self.lecture,
            std::mem::take(&mut self.deck),
            self.slide,
        );
        self.open_link(link);
        (
            self.theme,
            self.snap,
            self.timeline.speed,
            self.embed,
            self.lecture,
            self.deck,
            self.slide,
        ) = keep;
        if quiz && !self.quiz.on && self.compare.is_none() {
            self.set_quiz(true);
        }
    }

    /// In a deck, the clicker's keys go on to the next link past a lesson's last step and back
    /// to the previous one before its first.
    pub(super) fn deck_keys(&mut self, ui: &mut Ui) {
        if self.deck.is_empty() || ui.ctx().egui_wants_keyboard_input() {
            return;
        }
        let last = self.span().saturating_sub(1);
        let pressed = |ui: &mut Ui, keys: [egui::Key; 2]| {
            ui.input(|i| keys.iter().any(|&k| i.key_pressed(k)))
        };
        let consume = |ui: &mut Ui, keys: [egui::Key; 2]| {
            ui.input_mut(|i| {
                for k in keys {
                    i.consume_key(egui::Modifiers::NONE, k);
                }
            });
        };
        let forward = [egui::Key::ArrowRight, egui::Key::PageDown];
        let back = [egui::Key::ArrowLeft, egui::Key::PageUp];
        if self.timeline.step >= last && pressed(ui, forward) && self.slide + 1 < self.deck.len() {
            consume(ui, forward);
            self.go_to_slide(self.slide + 1);
        } else if self.timeline.step == 0 && pressed(ui, back) && self.slide > 0 {
            consume(ui, back);
            self.go_to_slide(self.slide - 1);
        }
    }

    /// Saves an exported file: a download on the web, a file in the working directory
    /// natively. Says where in the message line.
    pub(super) fn save(&mut self, name: &str, mime: &str, text: &str) {
        #[cfg(target_arch = "wasm32")]
        let done = super::web::download(name, mime, text).map(|()| format!("Saved {name}."));
        #[cfg(not(target_arch = "wasm32"))]
        let done = {
            let _ = mime;
            std::fs::write(name, text)
                .map(|()| format!("Saved {name} in the working directory."))
                .map_err(|e| format!("could not save {name}: {e}"))
        };
        self.message = Some(done.unwrap_or_else(|e| e));
    }

    /// Saves the step shown as a PNG figure (2 image pixels per figure unit): on the web the
    /// browser's canvas paints and encodes it, natively tiny-skia, into the working directory.
    pub(super) fn save_png(&mut self) {
        let step = self.lesson_step();
        let name = format!("pixelstep-{}-step{}.png", self.lesson().id(), step + 1);
        #[cfg(target_arch = "wasm32")]
        let done = super::web::download_png(&name, self.lesson(), &self.trace, step, 2.0)
            .map(|()| format!("Saved {name}."));
        #[cfg(not(target_arch = "wasm32"))]
        let done =
            crate::export::png(self.lesson(), &self.trace, step, 24.0, 2.0).and_then(|bytes| {
                std::fs::write(&name, bytes)
                    .map(|()| format!("Saved {name} in the working directory."))
                    .map_err(|e| format!("could not save {name}: {e}"))
            });
        self.message = Some(done.unwrap_or_else(|e| e));
    }

    /// The timeline (which step is shown).
    pub fn timeline(&self) -> &Timeline {
        &self.timeline
    }

    /// Whether the listing and variables are shown in `layout`: the user's choice, else the
    /// layout's.
    pub fn panels_shown(&self, layout: &super::layout::Layout) -> bool {
        self.panels_open.unwrap_or(layout.panels_open)
    }

    /// Says whether the screen is a touch screen (the UI tests do; the app otherwise detects
    /// it: the page's pointer, or a touch seen).
    pub fn set_touch(&mut self, touch: bool) {
        self.touch = Some(touch);
    }

    /// Whether lecture mode is on.
    pub fn lecture(&self) -> bool {
        self.lecture
    }

    /// Turns lecture mode on or off.
    pub fn set_lecture(&mut self, on: bool) {
        self.lecture = on;
    }

    /// The keys that act on the whole view: L lecture mode, H the side panel, B blank, F full
    /// screen (not while typing into a field).
    pub(super) fn view_keys(&mut self, ui: &mut Ui) {
        if ui.ctx().egui_wants_keyboard_input() {
            return;
        }
        let pressed = |ui: &mut Ui, key| {
            ui.input_mut(|i| i.count_and_consume_key(egui::Modifiers::NONE, key)) % 2 == 1
        };
        if pressed(ui, egui::Key::B) {
            self.blank = !self.blank;
        }
        if self.blank {
            return;
        }
        if pressed(ui, egui::Key::L) {
            self.lecture = !self.lecture;
        }
        if pressed(ui, egui::Key::H) {
            let layout = super::controls::layout(ui.ctx());
            self.panels_open = Some(!self.panels_shown(&layout));
        }
        if pressed(ui, egui::Key::Q) {
            self.set_quiz(!self.quiz.on);
        }
        if pressed(ui, egui::Key::F) {
            super::shell::toggle_fullscreen(ui);
        }
        // + (or =) zooms the canvas in, − out, 0 back to the whole grid.
        let count = |ui: &mut Ui, key| {
            ui.input_mut(|i| i.count_and_consume_key(egui::Modifiers::NONE, key)) as i32
        };
        let zoom_in = count(ui, egui::Key::Plus) + count(ui, egui::Key::Equals);
        let zoom_out = count(ui, egui::Key::Minus);
        if zoom_in != zoom_out {
            self.zoom_by(2f32.powi(zoom_in - zoom_out));
        }
        if count(ui, egui::Key::Num0) > 0 {
            self.zoom = Zoom::FIT;
        }
    }

    /// Zooms the canvas in `by` times (out for less than 1) about the middle of the view.
    pub(super) fn zoom_by(&mut self, by: f32) {
        let screen = self.lesson().screen();
        self.zoom = self.zoom.times(by, screen.width, screen.height);
    }

    /// How far the canvas is zoomed in, and on what.
    pub fn zoom(&self) -> Zoom {
        self.zoom
    }

    /// The address to share: the page's own address with this view's hash (natively, the
    /// hash alone, which `pixelstep open` takes).
    pub fn share_url(&self) -> String {
        #[cfg(target_arch = "wasm32")]
        if let Some(page) = super::web::page_url() {
            return format!("{page}#{}", self.permalink());
        }
        format!("#{}", self.permalink())
    }

    /// The current step in words (shown under the canvas and read by screen readers).
    pub fn description(&self) -> String {
        lessons::describe(self.lesson(), &self.trace, self.lesson_step())
    }

    /// The step of the lesson beside this one in words, when there is one.
    pub fn description_beside(&self) -> Option<String> {
        self.compare.as_ref().map(|c| {
            let step = c.steps(self.timeline.step).1;
            match self.code_run_shown().filter(|_| c.student) {
                // A student's steps are at the lines of the code that ran.
                Some(code) => {
                    let lines: Vec<&str> = code.lines().collect();
                    let text_of = |n: u32| -> &str {
                        (n as usize)
                            .checked_sub(1)
                            .and_then(|k| lines.get(k))
                            .map_or("", |l| l.trim_end().trim_end_matches([';', '{']).trim_end())
                    };
                    lessons::describe_in(&text_of, &c.trace, step)
                }
                None => lessons::describe(c.lesson.as_ref(), &c.trace, step),
            }
        })
    }

    /// Whether the app is embedded (only the canvas and the timeline).
    pub fn embedded(&self) -> bool {
        self.embed
    }

    /// The theme the link or the buttons chose, if any.
    pub fn theme(&self) -> Option<egui::Theme> {
        self.theme
    }

    /// Applies a link's view fields; returns what it could not use.
    fn apply_view(&mut self, view: &[(String, String)]) -> Vec<String> {
        let mut problems = Vec::new();
        // Absent fields mean the defaults.
        self.theme = None;
        self.snap = false;
        self.embed = false;
        self.lecture = false;
        self.deck.clear();
        self.slide = 0;
        self.timeline.speed = Timeline::default().speed;
        self.zoom = Zoom::FIT;
        let mut slide = None;
        let mut beside: Option<String> = None;
        let mut own = Vec::new();
        let mut quiz = false;
        let (mut yours, mut code) = (false, None);
        let mut breaks = None;
        for (name, value) in view {
            if let Some(input) = name.strip_prefix("vs.") {
                own.push((input.to_owned(), value.clone()));
                continue;
            }
            let flag = match value.as_str() {
                "1" | "on" | "true" => Some(true),
                "0" | "off" | "false" => Some(false),
                _ => None,
            };
            let ok = match (name.as_str(), value.as_str()) {
                ("theme", "light") => {
                    self.theme = Some(egui::Theme::Light);
                    true
                }
                ("theme", "dark") => {
                    self.theme = Some(egui::Theme::Dark);
                    true
                }
                ("theme", "system") => true,
                ("snap", _) => flag.map(|on| self.snap = on).is_some(),
                ("embed", _) => flag.map(|on| self.embed = on).is_some(),
                ("lecture", _) => flag.map(|on| self.lecture = on).is_some(),
                ("quiz", _) => flag.map(|on| quiz = on).is_some(),
                ("yours", _) => flag.map(|on| yours = on).is_some(),
                ("code", packed) => {
                    code = Some(packed.to_owned());
                    true
                }
                ("bp", lines) => {
                    breaks = Some(lines.to_owned());
                    true
                }
                // Applied before the link's inputs, by `open_link`.
                ("practice", seed) => seed.parse::<u32>().is_ok(),
                ("vs", id) => {
                    beside = Some(id.to_owned());
                    true
                }
                ("deck", links) => {
                    self.deck = links
                        .split('|')
                        .filter(|l| l.starts_with("lesson="))
                        .map(str::to_owned)
                        .collect();
                    !self.deck.is_empty()
                }
                ("slide", k) => match k.parse::<usize>() {
                    Ok(k) if k >= 1 => {
                        slide = Some(k - 1);
                        true
                    }
                    _ => false,
                },
                ("zoom", v) => Zoom::from_link(v).map(|z| self.zoom = z).is_some(),
                ("speed", v) => match v.parse::<f32>() {
                    Ok(speed) if SPEEDS.contains(&speed) => {
                        self.timeline.speed = speed;
                        true
                    }
                    _ => false,
                },
                _ => false,
            };
            if !ok {
                problems.push(format!("{name}={value}"));
            }
        }
        match beside {
            Some(id) => {
                if let Err(e) = self.compare_with(&id, own) {
                    problems.push(format!("vs={id}: {e}"));
                }
            }
            None if !own.is_empty() => {
                problems.push("vs. inputs without vs= (the lesson to show beside)".to_owned());
            }
            None => {}
        }
        problems.extend(self.breakpoints_from_link(breaks.as_deref()));
        self.set_quiz(quiz);
        if yours || code.is_some() {
            if let Err(e) = self.open_code_link(code.as_deref()) {
                problems.push(e);
            }
        } else if self.your_code() {
            self.set_your_code(false);
        }
        if let Some(k) = slide {
            if k < self.deck.len() {
                self.slide = k;
            } else {
                problems.push(format!(
                    "slide={} (the deck has {})",
                    k + 1,
                    self.deck.len()
                ));
            }
        }
        problems
    }

    /// Opens a permalink: lesson, inputs, step. What cannot be used is named in the message and
    /// left at its default.
    pub fn open_link(&mut self, hash: &str) {
        let link = permalink::parse(hash);
        let mut problems = link.ignored.clone();
        let index = match &link.lesson {
            Some(id) => match self.lessons.iter().position(|l| l.id() == id) {
                Some(k) => k,
                None => {
                    problems.push(format!("unknown lesson '{id}'"));
                    self.current
                }
            },
            None => self.current,
        };
        self.current = index;
        self.lesson_mut().reset();
        // Practice inputs come from their seed first; inputs the link names win over them.
        let seed = link
            .view
            .iter()
            .find(|(name, _)| name == "practice")
            .and_then(|(_, v)| v.parse::<u32>().ok());
        if let Some(seed) = seed {
            self.lesson_mut().practise(seed);
        }
        problems.extend(permalink::apply_params(&link, self.lesson_mut()));
        self.select(index);
        problems.extend(self.apply_view(&link.view));
        self.practice = seed;
        // With a student's code the joint timeline comes with its run: the step waits for it.
        let waits = self.your_code() && self.yours.again;
        self.yours.link_step = link.step.filter(|_| waits);
        if let Some(step) = link.step.filter(|_| !waits) {
            let last = self.span().saturating_sub(1);
            if step > last {
                // Said as the screen counts: from 1.
                problems.push(format!(
                    "step {} is past the last step, {}",
                    step + 1,
                    last + 1
                ));
            }
            self.timeline.step = step.min(last);
        }
        self.keep_window();
        self.message = if problems.is_empty() {
            None
        } else {
            Some(format!("Ignored in the link: {}", problems.join("; ")))
        };
    }
}

impl eframe::App for PixelstepApp {
    fn ui(&mut self, ui: &mut Ui, frame: &mut eframe::Frame) {
        super::clock::frame_begins(ui.ctx(), frame.info().cpu_usage);
        #[cfg(target_arch = "wasm32")]
        if let Some(seconds) = frame.info().cpu_usage {
            super::web::note_frame_cpu(seconds);
        }
        #[cfg(target_arch = "wasm32")]
        super::web::clear_handles();
        #[cfg(target_arch = "wasm32")]
        super::web::fix_canvas_backing(ui.ctx());
        let fonts_were_ready = self.fonts_ready;
        PixelstepApp::ui(self, ui);
        if fonts_were_ready {
            super::clock::mark_once("laid-out");
        }
        #[cfg(target_arch = "wasm32")]
        super::web::note_debug(self.debug_json());
        #[cfg(target_arch = "wasm32")]
        super::web::note_layout(
            ui.ctx(),
            self.zoom.factor,
            self.timeline.step,
            self.lecture,
            self.embed,
        );
    }
}
