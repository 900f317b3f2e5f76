//! Lesson `sampling`: §2.8, sub-sampling, super-sampling and image-space importance sampling
//! of the ray-traced scene, with the rays spent per pixel.

use super::params::{parse_choice, parse_int, parse_num, set_xy, unknown_input};
use super::refine::Part;
use super::{
    chosen_pixel_handle, full_view_factor, full_view_of, line, pixel_outline, step_pixel_mark,
    About, FullView, Lesson, ListingLine, Mark, Param, Role, Version,
};
use crate::algo::camera::Camera;
use crate::algo::raytrace::{demo_camera, demo_scene, trace, Kind, Scene};
use crate::algo::{hash01, Screen};
use crate::trace::{Fragment, Recorder, Step, Trace, Value};

/// The first steps, shared: the chosen pixel's own rays.
const FIRST: ListingLine = line(1, 0, "the chosen pixel first: each of its rays, one by one");
/// One ray through each pixel's centre, shared by one ray per pixel and importance sampling.
const ONE_RAY: ListingLine = line(2, 0, "for each pixel: one ray through its centre").writes();

/// One ray per pixel.
pub const ONE: [ListingLine; 3] = [FIRST, ONE_RAY, line(3, 0, "rays spent ⇐ W·H")];

/// Sub-sampling.
pub const SUB: [ListingLine; 5] = [
    FIRST,
    line(
        2,
        0,
        "for every k-th pixel in x and y: one ray through its centre",
    )
    .writes(),
    line(
        3,
        0,
        "for each other pixel: blend the four traced pixels around it",
    )
    .writes(),
    line(
        0,
        1,
        "— bilinearly, by its distance to each; past the last traced column (or row), that \
         column's (or row's) colours carry on",
    ),
    line(4, 0, "rays spent ⇐ ⌈W/k⌉·⌈H/k⌉"),
];

/// Super-sampling.
pub const SUPER: [ListingLine; 4] = [
    FIRST,
    line(
        2,
        0,
        "for each pixel: n × n rays, one jittered in each cell",
    ),
    line(3, 1, "colour ⇐ their average").writes(),
    line(4, 0, "rays spent ⇐ n²·W·H"),
];

/// Image-space importance sampling.
pub const ADAPTIVE: [ListingLine; 6] = [
    FIRST,
    ONE_RAY,
    line(
        3,
        0,
        "for each pixel: does it differ from a neighbour by > threshold?",
    ),
    line(
        4,
        1,
        "if so: n × n jittered rays more, colour ⇐ the average of all",
    )
    .writes(),
    line(0, 1, "— boring areas keep their one ray"),
    line(5, 0, "rays spent ⇐ W·H + n²·(pixels that differ)"),
];

const METHODS: &[&str] = &["one", "sub", "super", "adaptive"];
const SHOWS: &[&str] = &["image", "rays"];
const W: i64 = 24;
const H: i64 = 18;

/// The sampling lesson.
#[derive(Clone, Debug, PartialEq)]
pub struct Sampling {
    /// The method's name (one of [`METHODS`]).
    pub method: &'static str,
    /// Sub-sampling's step k.
    pub k: i64,
    /// Rays per side of a super-sampled pixel.
    pub n: i64,
    /// How different (summed over r, g, b) a neighbour must be to earn more rays.
    pub threshold: f64,
    /// The jitter's seed.
    pub seed: i64,
    /// Show the image, or the rays spent per pixel.
    pub show: &'static str,
    /// The pixel whose sample positions are drawn.
    pub pixel: (i64, i64),
}

impl Default for Sampling {
    fn default() -> Self {
        Self {
            method: "adaptive",
            k: 2,
            n: 3,
            threshold: 0.3,
            seed: 1,
            show: "image",
            pixel: (12, 9),
        }
    }
}

/// The colour seen through device point `(x, y)` of a `w × h` image.
fn sample(scene: &Scene, cam: &Camera, x: f64, y: f64, w: i64, h: i64) -> [f64; 3] {
    trace(
        scene,
        cam.ray_through(x, y, w, h),
        Kind::Primary,
        0,
        true,
        &mut None,
    )
}

/// Whether pixel `(x, y)` of a `w × h` image differs from a 4-neighbour by more than
/// `threshold`, summed over r, g, b; `colour(a, b)` gives a pixel's one-ray colour.
fn differs_from_a_neighbour(
    x: i64,
    y: i64,
    w: i64,
    h: i64,
    threshold: f64,
    colour: impl Fn(i64, i64) -> [f64; 3],
) -> bool {
    let c = colour(x, y);
    [(1, 0), (-1, 0), (0, 1), (0, -1)].iter().any(|(dx, dy)| {
        let (a, b) = (x + dx, y + dy);
        if !((0..w).contains(&a) && (0..h).contains(&b)) {
            return false;
        }
        let d = colour(a, b);
        (0..3).map(|k| (d[k] - c[k]).abs()).sum::<f64>() > threshold
    })
}

fn average(list: &[[f64; 3]]) -> [f64; 3] {
    let n = list.len().max(1) as f64;
    std::array::from_fn(|k| list.iter().map(|c| c[k]).sum::<f64>() / n)
}

/// The heat map's colour for `rays` out of at most `most`.
fn heat(rays: i64, most: i64) -> [f64; 3] {
    let t = (rays as f64 / most.max(1) as f64).clamp(0.0, 1.0);
    [
        0.1 + 0.9 * t,
        0.15 + 0.5 * (1.0 - (2.0 * t - 1.0).abs()),
        0.5 * (1.0 - t),
    ]
}

/// Each pixel's first, one-ray colour, row-major (importance sampling's line 2).
type FirstColours = Vec<[f64; 3]>;

impl Sampling {
    /// Each pixel's colour and rays spent, row-major, for a `w × h` image.
    pub fn image(&self, w: i64, h: i64) -> Vec<([f64; 3], i64)> {
        self.image_where(w, h, |_, _| true).0
    }

    /// [`Self::image`] with only the pixels `wanted` traced where each pixel is its own (one
    /// ray, or a supersampled pixel's rays); the others are left black with no rays.
    /// Subsampling and adaptive sampling read their neighbours, so they trace every pixel.
    /// Adaptive sampling also gives each pixel's first, one-ray colour (line 2), before its
    /// extra rays (line 4); the other methods give no first colours.
    fn image_where(
        &self,
        w: i64,
        h: i64,
        wanted: impl Fn(i64, i64) -> bool,
    ) -> (Vec<([f64; 3], i64)>, FirstColours) {
        let scene = demo_scene();
        let cam = demo_camera();
        let at = |x: f64, y: f64| sample(&scene, &cam, x, y, w, h);
        let idx = |x: i64, y: i64| (y * w + x) as usize;
        let n = self.n.max(1);
        let jittered = |px: i64, py: i64| -> Vec<[f64; 3]> {
            self.jittered_points(px, py)
                .into_iter()
                .map(|[x, y]| at(x, y))
                .collect()
        };
        let mut img = vec![([0.0; 3], 0_i64); (w * h) as usize];
        let mut first = Vec::new();
        match self.method {
            "sub" => {
                let k = self.k.max(1);
                let traced = |x: i64, y: i64| x % k == 0 && y % k == 0;
                for y in 0..h {
                    for x in 0..w {
                        if traced(x, y) {
                            img[idx(x, y)] = (at(x as f64, y as f64), 1);
                        }
                    }
                }
                for y in 0..h {
                    for x in 0..w {
                        if traced(x, y) {
                            continue;
                        }
                        // The traced lattice points around (x, y), clamped to the image.
                        let (x0, y0) = ((x / k) * k, (y / k) * k);
                        let x1 = if x0 + k < w { x0 + k } else { x0 };
                        let y1 = if y0 + k < h { y0 + k } else { y0 };
                        let (fx, fy) = ((x - x0) as f64 / k as f64, (y - y0) as f64 / k as f64);
                        let (fx, fy) = (
                            if x1 == x0 { 0.0 } else { fx },
                            if y1 == y0 { 0.0 } else { fy },
                        );
                        let c = |a: i64, b: i64| img[idx(a, b)].0;
                        let mix: [f64; 3] = std::array::from_fn(|ch| {
                            let bottom = c(x0, y0)[ch] * (1.0 - fx) + c(x1, y0)[ch] * fx;
                            let top = c(x0, y1)[ch] * (1.0 - fx) + c(x1, y1)[ch] * fx;
                            bottom * (1.0 - fy) + top * fy
                        });
                        img[idx(x, y)] = (mix, 0);
                    }
                }
            }
            "super" => {
                for y in 0..h {
                    for x in (0..w).filter(|&x| wanted(x, y)) {
                        img[idx(x, y)] = (average(&jittered(x, y)), n * n);
                    }
                }
            }
            _ => {
                let every = self.method == "adaptive";
                for y in 0..h {
                    for x in (0..w).filter(|&x| every || wanted(x, y)) {
                        img[idx(x, y)] = (at(x as f64, y as f64), 1);
                    }
                }
                if every {
                    first = img.iter().map(|p| p.0).collect();
                    for y in 0..h {
                        for x in 0..w {
                            if differs_from_a_neighbour(x, y, w, h, self.threshold, |a, b| {
                                first[idx(a, b)]
                            }) {
                                let mut all = jittered(x, y);
                                all.push(first[idx(x, y)]);
                                img[idx(x, y)] = (average(&all), 1 + n * n);
                            }
                        }
                    }
                }
            }
        }
        (img, first)
    }

    /// How many rays pixel `(px, py)` of the lesson's image costs, found without rendering
    /// the whole image (the canvas asks every frame).
    fn rays_at(&self, px: i64, py: i64) -> i64 {
        let n = self.n.max(1);
        match self.method {
            "super" => n * n,
            "sub" => {
                let k = self.k.max(1);
                i64::from(px % k == 0 && py % k == 0)
            }
            "adaptive" => {
                let scene = demo_scene();
                let cam = demo_camera();
                let at = |x: i64, y: i64| sample(&scene, &cam, x as f64, y as f64, W, H);
                if differs_from_a_neighbour(px, py, W, H, self.threshold, at) {
                    1 + n * n
                } else {
                    1
                }
            }
            _ => 1,
        }
    }

    /// Where pixel `(px, py)`'s n × n jittered rays go, device coordinates.
    fn jittered_points(&self, px: i64, py: i64) -> Vec<[f64; 2]> {
        let n = self.n.max(1);
        let mut out = Vec::with_capacity((n * n) as usize);
        for j in 0..n {
            for i in 0..n {
                let (a, b) = if n == 1 {
                    (0.5, 0.5)
                } else {
                    (
                        hash01(px, py, j * n + i, self.seed),
                        hash01(py, px, j * n + i + 7, self.seed),
                    )
                };
                out.push([
                    px as f64 - 0.5 + (i as f64 + a) / n as f64,
                    py as f64 - 0.5 + (j as f64 + b) / n as f64,
                ]);
            }
        }
        out
    }

    /// The chosen pixel's own rays (where each goes and what it sees) as the first steps.
    fn chosen_pixel_steps<R: Recorder>(&self, rec: &mut R) {
        let (px, py) = self.pixel;
        let rays = self.rays_at(px, py);
        let centre = [px as f64, py as f64];
        let points: Vec<[f64; 2]> = match self.method {
            "super" => self.jittered_points(px, py),
            "adaptive" if rays > 1 => {
                let mut p = vec![centre];
                p.extend(self.jittered_points(px, py));
                p
            }
            "sub" if rays == 0 => Vec::new(),
            _ => vec![centre],
        };
        let scene = demo_scene();
        let cam = demo_camera();
        for (k, [x, y]) in points.iter().enumerate() {
            let c = sample(&scene, &cam, *x, *y, W, H);
            rec.step(1, || {
                vec![
                    ("chosen pixel", Value::Pixel(px, py)),
                    ("its rays", Value::Int(rays)),
                    ("ray", Value::Int(k as i64 + 1)),
                    ("through", Value::Numbers(vec![*x, *y])),
                    ("it sees", Value::rgb(c)),
                ]
            });
        }
        if points.is_empty() {
            rec.step(1, || {
                vec![
                    ("chosen pixel", Value::Pixel(px, py)),
                    ("its rays", Value::Int(0)),
                    (
                        "note",
                        Value::Text("not traced: blended from its traced neighbours"),
                    ),
                ]
            });
        }
    }

    /// The image pixel by pixel, in the listing's order: sub-sampling traces its lattice
    /// (line 2) before it blends the rest (line 3), importance sampling traces every pixel
    /// once (line 2) before it looks for differences (lines 3 and 4); the last line counts.
    fn render<R: Recorder>(&self, w: i64, h: i64, heat_map: bool, rec: &mut R) {
        let (img, first) = self.image_where(w, h, |x, y| rec.wants(x, y));
        let most = img.iter().map(|p| p.1).max().unwrap_or(1);
        let passes: &[Pass] = match self.method {
            "sub" => &[Pass::Lattice, Pass::Blend],
            "adaptive" => &[Pass::OneRay, Pass::Differ],
            "super" => &[Pass::Average],
            _ => &[Pass::OneRay],
        };
        let mut spent = 0;
        for &pass in passes {
            for y in 0..h {
                for x in 0..w {
                    if rec.is_full() {
                        return;
                    }
                    if !rec.wants(x, y) {
                        continue;
                    }
                    let k = (y * w + x) as usize;
                    let (c, rays) = img[k];
                    let (line, colour, here) = match pass {
                        Pass::Lattice if rays == 0 => continue,
                        Pass::Blend if rays > 0 => continue,
                        Pass::Lattice | Pass::Blend => (pass.line(), c, rays),
                        Pass::Average => {
                            // Line 2 traces the pixel's rays, line 3 averages what they saw.
                            spent += rays;
                            rec.step(2, || {
                                vec![
                                    ("pixel", Value::Pixel(x, y)),
                                    ("rays here", Value::Int(rays)),
                                    ("rays so far", Value::Int(spent)),
                                ]
                            });
                            (pass.line(), c, 0)
                        }
                        // Importance sampling: the first ray, then the extra ones where needed.
                        Pass::OneRay => {
                            (pass.line(), first.get(k).copied().unwrap_or(c), rays.min(1))
                        }
                        Pass::Differ => {
                            let differs = rays > 1;
                            rec.step(3, || {
                                vec![
                                    ("pixel", Value::Pixel(x, y)),
                                    ("differs from a neighbour", Value::Bool(differs)),
                                    ("rays so far", Value::Int(spent)),
                                ]
                            });
                            if !differs {
                                continue;
                            }
                            (pass.line(), c, rays - 1)
                        }
                    };
                    spent += here;
                    let shown = match (heat_map, pass) {
                        (true, Pass::OneRay) => heat(1, most),
                        (true, _) => heat(rays, most),
                        (false, _) => colour,
                    };
                    // The step first: the pixel it writes belongs to it.
                    rec.step(line, || {
                        vec![
                            ("pixel", Value::Pixel(x, y)),
                            (
                                match pass {
                                    Pass::Differ => "rays added",
                                    _ => "rays here",
                                },
                                Value::Int(if pass == Pass::Average { rays } else { here }),
                            ),
                            ("colour", Value::rgb(colour)),
                            ("rays so far", Value::Int(spent)),
                        ]
                    });
                    rec.plot(Fragment {
                        x,
                        y,
                        rgba: [shown[0], shown[1], shown[2], 1.0],
                    });
                }
            }
        }
        let last = self.listing().last().map_or(1, |l| l.number);
        rec.step(last, || {
            vec![
                ("rays spent", Value::Int(spent)),
                ("one ray per pixel would spend", Value::Int(w * h)),
                ("ratio", Value::Num(spent as f64 / (w * h) as f64)),
            ]
        });
    }
}

/// One pass of [`Sampling::render`] over the image.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Pass {
    /// One ray through each pixel's centre (line 2).
    OneRay,
    /// Sub-sampling's traced lattice (line 2).
    Lattice,
    /// Sub-sampling's blended pixels (line 3).
    Blend,
    /// Super-sampling's averages (line 3).
    Average,
    /// Importance sampling: differs from a neighbour (line 3), and if so more rays (line 4).
    Differ,
}

impl Pass {
    /// The listing line that writes this pass's pixels.
    fn line(self) -> u32 {
        match self {
            Self::OneRay | Self::Lattice => 2,
            Self::Blend | Self::Average => 3,
            Self::Differ => 4,
        }
    }
}

/// The lesson's fixed facts.
const ABOUT: About = About {
    id: "sampling",
    section: "2.8",
    title: "Sub-, super- and importance sampling",
    resizable: false,
    listed_by: &["method"],
    versions: &[
        Version {
            caption: "§2.8 — one ray per pixel",
            listing: &ONE,
        },
        Version {
            caption: "§2.8 — sub-sampling: fewer rays, interpolated",
            listing: &SUB,
        },
        Version {
            caption: "§2.8 — super-sampling: n × n jittered rays per pixel",
            listing: &SUPER,
        },
        Version {
            caption: "§2.8 — image-space importance sampling",
            listing: &ADAPTIVE,
        },
    ],
    notes: &[
        "The scene is the raytrace lesson's. Beside the grid is the same image with one \
         ray per pixel at 8× the resolution, the reference the samplings approximate.",
        "show = rays draws how many rays each pixel cost as a heat map (dark few, bright \
         many); the last step compares the total with one ray per pixel.",
        "adaptive spends its extra rays only where a pixel differs from a neighbour: the \
         edges, the checks and the reflections. Jitter is from a fixed hash of the pixel \
         and the seed, so a permalink gives the same image.",
    ],
};
impl Lesson for Sampling {
    fn about(&self) -> &'static About {
        &ABOUT
    }
    fn inputs(&self) -> Vec<Param> {
        let mut p = vec![Param::choice(
            "method",
            self.method,
            METHODS,
            "one ray per pixel, sub (every k-th traced), super (n × n jittered) or adaptive",
        )];
        match self.method {
            "sub" => p.push(Param::int(
                "k",
                self.k,
                "1..8",
                "every k-th pixel is traced, the rest interpolated",
            )),
            "super" => p.push(Param::int(
                "n",
                self.n,
                "1..8",
                "n × n jittered rays per pixel (adaptive: only where a pixel needs more)",
            )),
            "adaptive" => {
                p.push(Param::int(
                    "n",
                    self.n,
                    "1..8",
                    "n × n jittered rays per pixel (adaptive: only where a pixel needs more)",
                ));
                p.push(Param::num(
                    "threshold",
                    self.threshold,
                    "0..3",
                    "how far a pixel may differ from a neighbour before it gets more rays",
                ));
            }
            _ => {}
        }
        if matches!(self.method, "super" | "adaptive") {
            p.push(Param::int(
                "seed",
                self.seed,
                "0..1000000",
                "the jitter's random seed",
            ));
        }
        p.push(Param::choice(
            "show",
            self.show,
            SHOWS,
            "the image, or the rays spent per pixel as a heat map",
        ));
        p.push(Param::int(
            "px",
            self.pixel.0,
            "0..23",
            "x of the pixel whose rays come first",
        ));
        p.push(Param::int(
            "py",
            self.pixel.1,
            "0..17",
            "y of the pixel whose rays come first",
        ));
        p
    }
    fn set_input(&mut self, name: &str, text: &str) -> Result<(), String> {
        match name {
            "method" => self.method = parse_choice(name, text, METHODS)?,
            "k" => self.k = parse_int(name, text, 1..=8)?,
            "n" => self.n = parse_int(name, text, 1..=8)?,
            "seed" => self.seed = parse_int(name, text, 0..=1_000_000)?,
            "threshold" => {
                let v = parse_num(name, text)?;
                if !(0.0..=3.0).contains(&v) {
                    return Err(format!("threshold: {v} is outside 0..3"));
                }
                self.threshold = v;
            }
            "show" => self.show = parse_choice(name, text, SHOWS)?,
            "px" | "py" => set_xy(name, text, &mut self.pixel, 0..=W - 1, 0..=H - 1)?,
            _ => return Err(unknown_input(name, &self.params())),
        }
        Ok(())
    }
    fn screen(&self) -> Screen {
        Screen::new(W, H)
    }
    fn record(&self, mut trace: Trace) -> Trace {
        self.chosen_pixel_steps(&mut trace);
        self.render(W, H, self.show == "rays", &mut trace);
        trace
    }
    fn outline_overdraw(&self) -> bool {
        false
    }
    fn full_view_caption(&self, factor: i64) -> String {
        format!("one ray per pixel, {factor}× finer: the reference the samplings approximate")
    }
    fn full_view_part(&self, part: &Part) -> Option<FullView> {
        let k = full_view_factor(self.screen());
        let one = Self {
            method: "one",
            ..self.clone()
        };
        let mut out = part.pixels();
        one.render(W * k, H * k, false, &mut out);
        Some(full_view_of(
            Screen::new(W * k, H * k),
            &out.fragments,
            [1.0; 3],
            k,
        ))
    }
    /// The reference is one ray a pixel, each pixel its own.
    fn full_view_refines(&self) -> bool {
        true
    }
    chosen_pixel_handle!(W, H, clamped_pixel);
    fn backdrop(&self) -> bool {
        true
    }
    fn marks(&self, step: &Step) -> Vec<Mark> {
        let mut marks = vec![pixel_outline(self.pixel)];
        marks.extend(step_pixel_mark(step));
        // Where the chosen pixel's rays go.
        let (px, py) = self.pixel;
        let rays = self.rays_at(px, py);
        let centre = [px as f64, py as f64];
        let dot = |at: [f64; 2]| Mark::circle(at, 0.06, Role::Ideal);
        match self.method {
            "super" => marks.extend(self.jittered_points(px, py).into_iter().map(dot)),
            "adaptive" if rays > 1 => {
                marks.push(dot(centre));
                marks.extend(self.jittered_points(px, py).into_iter().map(dot));
            }
            "sub" if rays == 0 => {
                let k = self.k.max(1);
                let (x0, y0) = ((px / k) * k, (py / k) * k);
                for (a, b) in [(x0, y0), (x0 + k, y0), (x0, y0 + k), (x0 + k, y0 + k)] {
                    if a < W && b < H {
                        marks.push(Mark::segment(centre, [a as f64, b as f64], Role::Extension));
                    }
                }
            }
            _ => marks.push(dot(centre)),
        }
        marks
    }
}
