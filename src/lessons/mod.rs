//! Lessons: one booklet section each, with its inputs, listing, trace and canvas marks.
//!
//! A lesson is UI-free on purpose: it describes what the canvas shows as plain [`Mark`]s in
//! device coordinates, so the egui canvas, the command line and the tests all see the same
//! lesson. The registry [`all`] is sorted by booklet section; a lesson's id is its permalink
//! anchor and its test name. Adding a lesson: the checklist in [`registry`].

pub mod aa_line;
pub mod about;
pub mod bresenham;
pub mod circle;
pub mod clipping;
pub mod dda_line;
pub mod depth_scene;
pub mod fog;
pub mod forward_diff;
pub mod global_illumination;
pub mod gouraud_phong;
pub mod grid_walk;
pub mod hierarchy;
pub mod implicit_curve;
pub mod inverse_mapping;
pub mod lighting;
pub mod line_inputs;
pub mod marks;
pub mod ndc;
pub mod params;
pub mod perspective;
pub mod photon_map;
pub mod polygon_fill;
mod provided;
pub mod quiz;
pub mod ray_aabb;
pub mod ray_generation;
pub mod ray_inputs;
pub mod ray_plane;
pub mod ray_sphere;
pub mod raytrace;
pub mod refine;
pub mod refract;
pub mod registry;
pub mod sampling;
pub mod texture;
pub mod transparency;
pub mod triangle_fill;
pub mod zbuffer;

pub use registry::{all, by_id, SECTIONS};

use crate::trace::{Step, Trace};
pub use about::{fixed, join, line, About, ListingLine, Version};
pub use marks::{
    beside_panel_marks, decision_marks, depth_triangle_marks, pixel_handle, pixel_outline,
    step_pixel_mark, Handle, Mark, Role,
};
pub use params::{Param, ParamValue};

/// The pixel nearest device point `p`, each coordinate clamped to `±limit`: where a handle that
/// must sit on whole coordinates lands when dragged.
pub fn nearest_pixel(p: [f64; 2], limit: f64) -> (i64, i64) {
    let c = |v: f64| ((v + 0.5).floor().clamp(-limit, limit)) as i64;
    (c(p[0]), c(p[1]))
}

/// The lesson's final picture at a finer resolution, for the view beside the enlarged grid.
#[derive(Clone, Debug, PartialEq)]
pub struct FullView {
    /// Columns.
    pub width: usize,
    /// Rows.
    pub height: usize,
    /// The pixels, row by row from the top, each channel in `[0, 1]`.
    pub rgb: Vec<[f64; 3]>,
    /// How many of its pixels span one pixel of the grid, along each axis.
    pub factor: i64,
}

/// What `make` returns for `key`, made once and kept in `cell` (a thread-local slot of the
/// caller's) until a call with another key: for work that depends on a few of a lesson's
/// inputs and not on the step or the frame (a grid of ray-traced colours, a reference
/// estimate), which the app would otherwise do again on every step or drag of another input.
pub fn remembered<K: PartialEq, V: Clone>(
    cell: &'static std::thread::LocalKey<std::cell::RefCell<Option<(K, V)>>>,
    key: K,
    make: impl FnOnce() -> V,
) -> V {
    if let Some(v) = cell.with_borrow(|made| match made {
        Some((k, v)) if *k == key => Some(v.clone()),
        _ => None,
    }) {
        return v;
    }
    let v = make();
    cell.with_borrow_mut(|made| *made = Some((key, v.clone())));
    v
}

/// Every pixel of a `w × h` image, row by row from the bottom, but `skip` (the chosen pixel,
/// whose steps came first) and those the recorder does not [want](crate::trace::Recorder::wants): `each` is
/// called with the recorder and the pixel until the recorder is full.
pub fn each_pixel_but<R: crate::trace::Recorder>(
    w: i64,
    h: i64,
    skip: Option<(i64, i64)>,
    rec: &mut R,
    mut each: impl FnMut(&mut R, i64, i64),
) {
    for py in 0..h {
        for px in 0..w {
            if rec.is_full() {
                return;
            }
            if Some((px, py)) != skip && rec.wants(px, py) {
                each(rec, px, py);
            }
        }
    }
}

/// The [`Lesson`] methods of a [resizable](About::resizable) lesson whose screen is its field
/// `screen`: reading it, and its width and height as the inputs set them.
macro_rules! screen_field {
    () => {
        fn screen(&self) -> $crate::algo::Screen {
            self.screen
        }
        fn size_mut(&mut self) -> Option<(&mut i64, &mut i64)> {
            Some((&mut self.screen.width, &mut self.screen.height))
        }
    };
}
pub(crate) use screen_field;

/// The [`Lesson`] methods of a lesson whose one handle is its chosen pixel, `self.pixel`, on a
/// `$w × $h` image (or the whole `screen`): a click picks it, and a drag moves it onto the pixel
/// `$onto` gives ([`clamped_pixel`] keeps it on the image; [`pixel_within`] ignores a drop
/// beside it).
macro_rules! chosen_pixel_handle {
    (screen, $onto:ident) => {
        $crate::lessons::chosen_pixel_handle!(@pick);
        fn drag(&mut self, index: usize, to: [f64; 2]) {
            let screen = self.screen();
            if let (0, Some(p)) = (index, $crate::lessons::$onto(to, screen.width, screen.height)) {
                self.pixel = p;
            }
        }
    };
    ($w:expr, $h:expr, $onto:ident) => {
        $crate::lessons::chosen_pixel_handle!(@pick);
        fn drag(&mut self, index: usize, to: [f64; 2]) {
            if let (0, Some(p)) = (index, $crate::lessons::$onto(to, $w, $h)) {
                self.pixel = p;
            }
        }
    };
    (@pick) => {
        fn pick(&self) -> Option<usize> {
            Some(0)
        }
        fn handles(&self) -> Vec<$crate::lessons::Handle> {
            vec![$crate::lessons::pixel_handle(self.pixel)]
        }
    };
}
pub(crate) use chosen_pixel_handle;

/// The pixel of a `w × h` image nearest device point `to`, clamped onto the image; `None` for a
/// point that is not finite.
pub fn clamped_pixel(to: [f64; 2], w: i64, h: i64) -> Option<(i64, i64)> {
    (to[0].is_finite() && to[1].is_finite()).then(|| {
        let (x, y) = nearest_pixel(to, 1023.0);
        (x.clamp(0, w - 1), y.clamp(0, h - 1))
    })
}

/// The pixel of a `w × h` image nearest device point `to`, or `None` when that is off the image
/// (a click on another part of the canvas) or the point is not finite.
pub fn pixel_within(to: [f64; 2], w: i64, h: i64) -> Option<(i64, i64)> {
    if !(to[0].is_finite() && to[1].is_finite()) {
        return None;
    }
    let (x, y) = nearest_pixel(to, 1023.0);
    ((0..w).contains(&x) && (0..h).contains(&y)).then_some((x, y))
}

/// How much finer the full view is than a `screen`: 8×, less for big screens (at most 512
/// pixels a side).
pub fn full_view_factor(screen: crate::algo::Screen) -> i64 {
    (512 / screen.width.max(screen.height)).clamp(1, 8)
}

/// Where device coordinate `v` lands on a screen `k` times finer covering the same area
/// (pixel edges at `−½` stay at `−½`).
pub fn upscale(v: f64, k: i64) -> f64 {
    (v + 0.5) * k as f64 - 0.5
}

/// [`upscale`]s the x and y of corners `x, y, z` (or `x, y, w`), leaving the third as it is.
pub fn upscale_corners<'a>(corners: impl IntoIterator<Item = &'a mut [f64; 3]>, k: i64) {
    for c in corners {
        c[0] = upscale(c[0], k);
        c[1] = upscale(c[1], k);
    }
}

/// The picture `fragments` leave on `screen` (the last write to a pixel wins), over
/// `background`, as a [`FullView`] `factor` times finer than the grid.
pub fn full_view_of(
    screen: crate::algo::Screen,
    fragments: &[crate::trace::Fragment],
    background: [f64; 3],
    factor: i64,
) -> FullView {
    let (w, h) = (screen.width as usize, screen.height as usize);
    let mut rgb = vec![background; w * h];
    for f in fragments {
        if screen.contains(f.x, f.y) {
            let row = h - 1 - f.y as usize;
            let a = f.rgba[3].clamp(0.0, 1.0);
            let slot = &mut rgb[row * w + f.x as usize];
            *slot = std::array::from_fn(|k| a * f.rgba[k] + (1.0 - a) * slot[k]);
        }
    }
    FullView {
        width: w,
        height: h,
        rgb,
        factor,
    }
}

/// What [`Lesson::reset`] does: every lesson is its inputs, so its defaults are its
/// `Default`.
pub trait Defaults {
    /// Puts every input back to its default.
    fn restore_defaults(&mut self);
}

impl<T: Default> Defaults for T {
    fn restore_defaults(&mut self) {
        *self = T::default();
    }
}

/// Any lesson as a trait object: the trait's provided methods hand themselves to one body
/// written for `&dyn Lesson` (in `provided.rs`) rather than being compiled once for each
/// lesson type (in the web module those copies weighed about 80 kB).
pub trait AsLesson {
    /// `self` as a lesson.
    fn as_lesson(&self) -> &dyn Lesson;
    /// `self` as a lesson, to change.
    fn as_lesson_mut(&mut self) -> &mut dyn Lesson;
}

impl<T: Lesson> AsLesson for T {
    fn as_lesson(&self) -> &dyn Lesson {
        self
    }
    fn as_lesson_mut(&mut self) -> &mut dyn Lesson {
        self
    }
}

/// A lesson: a booklet section the student can step through.
pub trait Lesson: Defaults + AsLesson {
    /// The lesson's fixed facts: id, section, title, listings and notes.
    fn about(&self) -> &'static About;
    /// Which of [`About::versions`] the current inputs show (a variant's listing): by default,
    /// the one the values of [`About::listed_by`] pick.
    fn version(&self) -> usize {
        provided::version(self.as_lesson())
    }

    /// The id used on the command line and in permalinks (`dda-line`).
    fn id(&self) -> &'static str {
        self.about().id
    }
    /// The booklet section (`1.4.1`).
    fn section(&self) -> &'static str {
        self.about().section
    }
    /// The title shown in the lesson picker.
    fn title(&self) -> &'static str {
        self.about().title
    }
    /// The listing's caption (`Algorithm 1.1 — basic DDA`), for the current inputs.
    fn caption(&self) -> &'static str {
        provided::caption(self.as_lesson())
    }
    /// The listing, lines in order, for the current inputs.
    fn listing(&self) -> &'static [ListingLine] {
        provided::listing(self.as_lesson())
    }
    /// Short notes on the conventions and corrections this lesson follows, in order.
    fn notes(&self) -> &'static [&'static str] {
        self.about().notes
    }

    /// The inputs, in a fixed order, with their current values: the lesson's own
    /// ([`Self::inputs`]), then the screen's `width` and `height` where the student may set
    /// them ([`About::resizable`]). A scaffold that owns the screen's size as well (the line,
    /// ray and depth-tested lessons') gives the whole list itself.
    fn params(&self) -> Vec<Param> {
        provided::params(self.as_lesson())
    }
    /// Sets input `name` from its text form (the screen's size through [`Self::size_mut`], the
    /// lesson's own through [`Self::set_input`]); on error the lesson is unchanged.
    fn set_param(&mut self, name: &str, text: &str) -> Result<(), String> {
        provided::set_param(self.as_lesson_mut(), name, text)
    }
    /// The lesson's own inputs, in a fixed order, with their current values.
    fn inputs(&self) -> Vec<Param> {
        Vec::new()
    }
    /// Sets the lesson's own input `name` from its text form; on error the lesson is
    /// unchanged.
    fn set_input(&mut self, name: &str, text: &str) -> Result<(), String> {
        let _ = text;
        Err(params::unknown_input(name, &self.as_lesson().params()))
    }
    /// The screen's width and height, for a [resizable](About::resizable) lesson.
    fn size_mut(&mut self) -> Option<(&mut i64, &mut i64)> {
        None
    }
    /// Puts every input back to its default.
    fn reset(&mut self) {
        self.restore_defaults();
    }

    /// The size of the pixel grid.
    fn screen(&self) -> crate::algo::Screen;
    /// Runs the algorithm on the current inputs into `trace` (empty, with its caps and window
    /// set) and gives it back.
    fn record(&self, trace: Trace) -> Trace;

    /// Runs the algorithm on the current inputs, keeping every step's variables.
    fn trace(&self) -> Trace {
        provided::trace_around(self.as_lesson(), None)
    }

    /// Runs the algorithm on the current inputs, keeping the variables of the steps around
    /// step `k` only (as the app shows one step at a time; see [`Trace::around`]).
    fn trace_around(&self, k: usize) -> Trace {
        provided::trace_around(self.as_lesson(), Some(k))
    }

    /// Moves the window of `trace` (recorded by [`Self::trace_around`] on the same inputs) to
    /// step `k` if `k` has left it, running only as far as the new window's end.
    fn show_step(&self, trace: &mut Trace, k: usize) {
        provided::show_step(self.as_lesson(), trace, k);
    }

    /// The draggable inputs.
    fn handles(&self) -> Vec<Handle>;
    /// Moves handle `index` to `to` (device coordinates); out-of-range indices are ignored.
    fn drag(&mut self, index: usize, to: [f64; 2]);
    /// The marks to draw over the grid at `step`.
    fn marks(&self, step: &Step) -> Vec<Mark>;
    /// The marks that depend on the inputs only, drawn where no step of this lesson is shown
    /// (beside a student's run of their own code): by default the segment between the first
    /// two handles (a line's end points).
    fn input_marks(&self) -> Vec<Mark> {
        provided::input_marks(self.as_lesson())
    }

    /// What the run computes, for the command line's `"result"` (a ray's `{"t": …}`); `None`
    /// where the pixels are the result.
    fn result(&self) -> Option<serde_json::Value> {
        None
    }

    /// The final picture at a finer resolution (the same scene, the same algorithm, untraced),
    /// shown beside the grid; `None` where the grid itself is the picture. It is
    /// [`Self::full_view_part`] of every pixel.
    fn full_view(&self) -> Option<FullView> {
        self.full_view_part(&refine::Part::WHOLE)
    }

    /// The full view with the pixels of `part` computed (the others may be left as the
    /// background): what the app makes a part at a time when the lesson
    /// [refines](Self::full_view_refines). A lesson that does not refine renders every pixel
    /// whatever the part.
    fn full_view_part(&self, part: &refine::Part) -> Option<FullView> {
        let _ = part;
        None
    }

    /// Whether [`Self::full_view_part`] computes only the part's pixels, each as it would in
    /// the whole picture (its pixels do not depend on one another), so that the app may show
    /// the picture coarse first and refine it over frames ([`refine`]).
    fn full_view_refines(&self) -> bool {
        false
    }

    /// The words above the full view, which is `factor` times finer than the grid.
    fn full_view_caption(&self, factor: i64) -> String {
        format!("the same scene, {factor}× finer: the picture the steps add up to")
    }

    /// What the full view depends on: it is made again only when this changes. By default
    /// every input but the chosen pixel (`px`, `py`), which a lesson only inspects and never
    /// draws into its full view, so that picking a pixel does not render the picture again.
    fn full_view_key(&self) -> String {
        provided::full_view_key(self.as_lesson())
    }

    /// Whether the canvas shows the finished picture faintly under the pixels written so far
    /// (where the steps of one pixel come before the rest of the image).
    fn backdrop(&self) -> bool {
        false
    }

    /// The handle a click on the canvas moves (the chosen pixel), if any: a click is quicker
    /// than a drag when the pixel to inspect is far away.
    fn pick(&self) -> Option<usize> {
        None
    }

    /// How many columns, from the left, are the pixel grid the axis numbers count. A lesson
    /// that draws a panel of its own on the screen's right (a plot, a top view, the texture)
    /// says where the grid ends, so that the panel gets its own axes or none, not column
    /// numbers that mean nothing there. By default the whole screen.
    fn grid_columns(&self) -> i64 {
        self.screen().width
    }

    /// Device units of room the canvas leaves around the grid for marks drawn outside it (such
    /// as a second, linked axis).
    fn margin(&self) -> f64 {
        0.0
    }

    /// Whether the canvas outlines and counts pixels written more than once. True for
    /// rasterizers, where overdraw is what the conventions avoid; false where writing a pixel
    /// again is the point (blending).
    fn outline_overdraw(&self) -> bool {
        true
    }

    /// The question the quiz asks before step `k` (about what step `k` does), if any. By
    /// default: which pixel it writes, for a step that writes one. Lessons add their own
    /// decisions (see [`quiz`]).
    fn question(&self, trace: &Trace, k: usize) -> Option<quiz::Question> {
        quiz::pixel_question(trace, k)
    }

    /// Random inputs for practice, the same for the same `seed`: the defaults, then each
    /// handle dragged to a random point of the grid's middle (a tenth of it left free on each
    /// side) on a quarter-pixel lattice. The lesson's own drag rules keep every input valid,
    /// and whole-number inputs land on whole numbers.
    fn practise(&mut self, seed: u32) {
        let lesson = self.as_lesson_mut();
        lesson.reset();
        lesson.scatter(seed);
    }

    /// [`Self::practise`]'s random drags from the current inputs rather than the defaults (a
    /// variant chosen, a screen resized), the same for the same `seed`.
    fn scatter(&mut self, seed: u32) {
        provided::scatter(self.as_lesson_mut(), seed);
    }

    /// Buttons the lesson offers beside its inputs (such as "Add vertex").
    fn actions(&self) -> &'static [&'static str] {
        &[]
    }
    /// Carries out action `name` (one of [`Self::actions`]); returns false when it cannot.
    fn act(&mut self, name: &str) -> bool {
        let _ = name;
        false
    }
}

/// A number in `[0, 1)` for practice input `k`, coordinate `axis`, from `seed`.
pub fn practice_draw(seed: u32, k: i64, axis: i64) -> f64 {
    crate::algo::hash01(k, axis, 0x5eed, i64::from(seed))
}

/// The trace of `lesson` as the command line's JSON document.
pub fn trace_json(lesson: &dyn Lesson, trace: &Trace) -> serde_json::Value {
    let params: serde_json::Map<String, serde_json::Value> = lesson
        .params()
        .iter()
        .map(|p| (p.name.to_owned(), p.value.to_json()))
        .collect();
    let (steps, pixels) = trace.to_json();
    let mut doc = serde_json::json!({
        "lesson": lesson.id(),
        "section": lesson.section(),
        "title": lesson.title(),
        "params": params,
        "step_cap": trace.step_cap,
        "capped": trace.capped,
        "steps": steps,
        "pixels": pixels,
    });
    if let (Some(result), Some(map)) = (lesson.result(), doc.as_object_mut()) {
        map.insert("result".to_owned(), result);
    }
    doc
}

/// A run that reached no listing line (its figure lies wholly off the screen, say) gets one
/// step that says so, at the listing's first line, so that the timeline and the sentence under
/// the canvas have something to show.
pub fn at_least_one_step(listing: &[ListingLine], mut trace: Trace) -> Trace {
    use crate::trace::{Recorder as _, Value};
    if trace.is_empty() {
        let line = listing.first().map_or(1, |l| l.number);
        trace.step(line, || {
            vec![(
                "result",
                Value::Text("nothing to draw: no pixel of the figure is on the screen"),
            )]
        });
    }
    trace
}

/// The head of step `k`'s sentence: its number, its listing line and that line's text, ended
/// with a full stop (none after a question); `None` past the trace's end.
pub fn describe_line(lesson: &dyn Lesson, trace: &crate::trace::Trace, k: usize) -> Option<String> {
    describe_line_in(&listing_text(lesson), trace, k)
}

/// The text of each line of `lesson`'s listing, by its number ("" for none).
pub fn listing_text(lesson: &dyn Lesson) -> impl Fn(u32) -> &'static str + '_ {
    |number| {
        lesson
            .listing()
            .iter()
            .find(|l| l.number == number)
            .map_or("", |l| l.text)
    }
}

/// [`describe_line`] for a trace of any listing (a student's own code): `text_of` gives line
/// `n`'s text.
pub fn describe_line_in<'a>(
    text_of: &dyn Fn(u32) -> &'a str,
    trace: &crate::trace::Trace,
    k: usize,
) -> Option<String> {
    let step = trace.steps.get(k)?;
    Some(line_head(text_of, k, trace.len(), step))
}

/// The head of the sentence of step `k` (of `len`): its number, line and that line's text.
fn line_head<'a>(
    text_of: &dyn Fn(u32) -> &'a str,
    k: usize,
    len: usize,
    step: &crate::trace::Step,
) -> String {
    let text = text_of(step.line)
        .trim_end_matches([':', '.'])
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ");
    let mut out = format!("Step {} of {len}, line {}", k + 1, step.line);
    if !text.is_empty() {
        out.push_str(": ");
        out.push_str(&text);
    }
    // (A line that ends in a question, "— nearer?", needs no full stop after it.)
    if !out.ends_with('?') {
        out.push('.');
    }
    out
}

/// One plain-language sentence or three for step `k` of `trace` (for the line under the
/// canvas and for screen readers): where the listing is, the step's first variables, and the
/// pixels it wrote.
pub fn describe(lesson: &dyn Lesson, trace: &crate::trace::Trace, k: usize) -> String {
    let Some(step) = trace.steps.get(k) else {
        return describe_in(&listing_text(lesson), trace, k);
    };
    let prev = k.checked_sub(1).and_then(|j| trace.steps.get(j));
    let says = says_of(lesson, step.line);
    describe_step(
        &listing_text(lesson),
        says,
        k,
        trace.len(),
        step,
        prev,
        written_by(trace, k),
    )
}

/// The variables that line `number` of `lesson`'s listing says first (see
/// [`ListingLine::says`]).
pub fn says_of(lesson: &dyn Lesson, number: u32) -> &'static [&'static str] {
    lesson
        .listing()
        .iter()
        .find(|l| l.number == number)
        .map_or(&[], |l| l.says)
}

/// The fragments step `k` of `trace` wrote.
pub fn written_by(trace: &crate::trace::Trace, k: usize) -> &[crate::trace::Fragment] {
    let Some(step) = trace.steps.get(k) else {
        return &[];
    };
    let prev = k.checked_sub(1).and_then(|j| trace.steps.get(j));
    let before = prev.map_or(0, |s| s.pixels());
    let end = step.pixels().min(trace.pixels.len());
    &trace.pixels[before.min(end)..end]
}

/// [`describe`] for a trace of any listing (a student's own code): `text_of` gives line `n`'s
/// text.
pub fn describe_in<'a>(
    text_of: &dyn Fn(u32) -> &'a str,
    trace: &crate::trace::Trace,
    k: usize,
) -> String {
    let Some(step) = trace.steps.get(k) else {
        return "Nothing to step through: this run recorded no steps.".to_owned();
    };
    let prev = k.checked_sub(1).and_then(|j| trace.steps.get(j));
    describe_step(
        text_of,
        &[],
        k,
        trace.len(),
        step,
        prev,
        written_by(trace, k),
    )
}

/// [`describe_in`] from the pieces of one step: step `k` of `len`, the step before it
/// (`prev`), the fragments the step wrote, and the variables its line says first (`says`).
pub fn describe_step<'a>(
    text_of: &dyn Fn(u32) -> &'a str,
    says: &[&str],
    k: usize,
    len: usize,
    step: &crate::trace::Step,
    prev: Option<&crate::trace::Step>,
    written: &[crate::trace::Fragment],
) -> String {
    let mut out = line_head(text_of, k, len, step);
    // What this step changed comes first (q moving, P updated), then the rest in order.
    let changed = crate::trace::changed(prev, step);
    // (A table is said only where the line says it is its result, and then only a table of
    // two columns, row by row: line 18's coverage of each row.)
    let mut order: Vec<&crate::trace::Var> = step
        .vars
        .iter()
        .filter(|(name, v)| match v {
            crate::trace::Value::Table { columns, .. } => columns.len() == 2 && says.contains(name),
            crate::trace::Value::Tie(_)
            | crate::trace::Value::Decided(_)
            | crate::trace::Value::Clamped(_) => false,
            _ => true,
        })
        .collect();
    // The line's own results first, in its order; then what changed; then the rest.
    order.sort_by_key(|(name, _)| {
        (
            says.iter().position(|s| s == name).unwrap_or(says.len()),
            !changed.contains(name),
        )
    });
    let vars: Vec<String> = order
        .into_iter()
        .take(4)
        .map(|(name, v)| match v {
            crate::trace::Value::Table { columns, rows } => {
                let rows: Vec<String> = rows
                    .iter()
                    .map(|r| {
                        let cell = |k: usize| {
                            r.get(k)
                                .map_or(String::new(), |v| crate::trace::fmt_num(*v))
                        };
                        format!("{}: {}", cell(0), cell(1))
                    })
                    .collect();
                format!(
                    "{name} ({}: {}) = {}",
                    columns[0],
                    columns[1],
                    rows.join(", ")
                )
            }
            v => {
                let v = crate::trace::fmt_value(v).replace('\n', " ");
                format!("{name} = {v}")
            }
        })
        .collect();
    if !vars.is_empty() {
        out.push(' ');
        out.push_str(&vars.join("; "));
        out.push('.');
    }
    match written {
        [] => {}
        [f] => out.push_str(&format!(
            " Writes pixel {}.",
            crate::trace::fmt_pixel(f.x, f.y)
        )),
        many => out.push_str(&format!(" Writes {} pixels.", many.len())),
    }
    // A rounding tie, and a decision floating point would have made otherwise, is always said:
    // a student checking by hand would otherwise "find a bug".
    for (name, v) in step.vars.iter() {
        if let Some(said) = crate::trace::tie_or_decision_sentence(name, v) {
            out.push(' ');
            out.push_str(&said);
        }
    }
    out
}
