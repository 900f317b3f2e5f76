//! Lesson `lighting`: §2.5, the lighting-model explorer: a lit sphere, every term at a chosen
//! point, and each term plotted across the sphere.

use glam::DVec3;

use super::params::{parse_choice, parse_color, parse_num_in, set_xy, unknown_input};
use super::refine::Part;
use super::{
    fixed, full_view_factor, full_view_of, line, screen_field, step_pixel_mark, About, FullView,
    Handle, Lesson, ListingLine, Mark, Param, Role, Version,
};
use crate::algo::lighting::{
    diffuse, gaussian_as_printed, minnaert_as_printed, specular, Diffuse, Geometry, Specular,
};
use crate::algo::Screen;
use crate::trace::{Clamp, Fragment, PushSome, Recorder, Step, Trace, Value, Var};

/// The explorer's listing: one line per model, the chosen ones lit.
pub const LISTING: [ListingLine; 15] = [
    line(1, 0, "n ⇐ the sphere's normal at the pixel;  e ⇐ (0, 0, 1)"),
    line(2, 0, "r ⇐ 2(n·l)n − l;  h ⇐ (l + e) ÷ ‖l + e‖"),
    fixed(
        3,
        0,
        "la ⇐ ambient",
        "A constant stand-in for light bounced off other things; keep it small. It is not \
         attenuated with distance (ERRATA 30).",
    ),
    line(4, 0, "Lambert:      ld ⇐ ⌊n·l⌋₊"),
    fixed(
        5,
        0,
        "Minnaert:     ld ⇐ ⌊n·l⌋₊^k · ⌊n·e⌋₊^(k−1)",
        "Corrected: the booklet prints ⌊n·e⌋₊^(1−k), which darkens the rim as k falls and \
         equals Lambert when l = e; the moon it models brightens at the rim (ERRATA 32). The \
         printed value is in the variables.",
    ),
    fixed(
        6,
        0,
        "Oren–Nayar:   ld ⇐ ⌊n·l⌋₊(A + B sin(max θ) tan(min θ) ⌊f_e·f_l⌋₊)",
        "A = 1 − 0.5σ²/(σ² + 0.33), B = 0.45σ²/(σ² + 0.09); θ the angles of l and e from n, \
         f_e and f_l their directions along the surface (the azimuth term is 0 when either \
         lies along n). Spelled Oren–Nayar (ERRATA 33).",
    ),
    line(7, 0, "toon:         ld ⇐ 1 if ld > cutoff, else 0"),
    fixed(
        0,
        0,
        "— each ls below is 0 where n·l ≤ 0 (the light behind the surface)",
        "Added: the booklet's specular formulas do not say; without it Phong's r·e and \
         Blinn–Phong's h·n can be positive on the unlit side and put a highlight where no \
         light arrives.",
    ),
    fixed(
        8,
        0,
        "Phong:        ls ⇐ ⌊r·e⌋₊^s        — s: the hardness",
        "The booklet writes this exponent, the hardness, as n, and tells it from the normal by \
         a hat over the normal's n. This listing writes the normal n, so the hardness is s, as \
         in gouraud-phong; it is the input hardness, s ≥ 1.",
    ),
    fixed(
        9,
        0,
        "Blinn–Phong:  ls ⇐ ⌊h·n⌋₊^s",
        "The hardness s as on line 8 (the booklet's n). Blinn–Phong needs an s about four \
         times Phong's for a highlight of the same size (ERRATA 35).",
    ),
    fixed(
        10,
        0,
        "Gaussian:     ls ⇐ exp(−m (arccos ⌊n·h⌋₊)²)",
        "Corrected reading: printed as e^(−m cos⁻²⌊n·h⌋₊), which taken literally peaks at \
         e^(−m), not 1 (ERRATA 36); that value is in the variables.",
    ),
    fixed(
        11,
        0,
        "Beckmann:     ls ⇐ m ÷ ⌊n·h⌋₊⁴ · exp(−m tan²(arccos ⌊n·h⌋₊))",
        "As printed, which is π times the normalised distribution (ERRATA 37).",
    ),
    fixed(
        12,
        0,
        "Cook–Torrance: ls ⇐ β F G ÷ (π (n·e))",
        "Corrected: β the Beckmann term, F = F0 + (1 − F0)(1 − e·h)⁵ (Schlick), G = min(1, \
         2(n·h)(n·e)/(e·h), 2(n·h)(n·l)/(e·h)). The booklet's (1 + e·n) factor has no \
         counterpart and its masking terms carry an extra 2 (ERRATA 38).",
    ),
    fixed(
        13,
        0,
        "colour ⇐ c·(la + ld) + ls         — white light; c the input colour",
        "The booklet's sum over the lights of the material colours ma, md, ms times each light's \
         colour lc and its terms la, ld, ls (channel by channel), for one white light (lc = 1), \
         with ma = md = c, the input colour, and ms = 1, a white highlight; each channel is \
         then clamped to [0, 1] for display (the step says so where that changes one).",
    )
    .writes(),
    line(14, 0, "every other pixel of the sphere: the same").writes(),
];

const DIFFUSES: &[&str] = &["lambert", "minnaert", "oren-nayar"];
const SPECULARS: &[&str] = &[
    "phong",
    "blinn-phong",
    "gaussian",
    "beckmann",
    "cook-torrance",
    "none",
];
const ON_OFF: &[&str] = &["off", "on"];

/// The lighting explorer.
#[derive(Clone, Debug, PartialEq)]
pub struct Lighting {
    /// The diffuse model's name.
    pub diffuse: &'static str,
    /// The specular model's name.
    pub specular: &'static str,
    /// Toon-shade the diffuse term.
    pub toon: bool,
    /// Minnaert's k.
    pub k: f64,
    /// Oren–Nayar's σ.
    pub sigma: f64,
    /// Phong and Blinn–Phong hardness, the exponent s (the booklet's n).
    pub hardness: f64,
    /// Gaussian, Beckmann and Cook–Torrance m.
    pub m: f64,
    /// Cook–Torrance F0.
    pub f0: f64,
    /// The toon cutoff.
    pub cutoff: f64,
    /// The ambient term.
    pub ambient: f64,
    /// The light direction's x and y.
    pub light: [f64; 2],
    /// The surface colour.
    pub colour: [f64; 3],
    /// The pixel examined first.
    pub pixel: (i64, i64),
    /// The screen (its width and height are inputs).
    pub screen: Screen,
}

impl Default for Lighting {
    fn default() -> Self {
        Self {
            diffuse: "lambert",
            specular: "phong",
            toon: false,
            k: 0.7,
            sigma: 0.5,
            hardness: 20.0,
            m: 20.0,
            f0: 0.2,
            cutoff: 0.5,
            ambient: 0.1,
            light: [-0.35, 0.45],
            colour: [0.85, 0.4, 0.25],
            pixel: (8, 12),
            screen: Screen::new(44, 22),
        }
    }
}

impl Lighting {
    fn sphere(&self) -> ([f64; 2], f64) {
        let h = self.screen.height as f64;
        let r = (h / 2.0 - 1.5).max(1.0);
        ([r + 1.0, (h - 1.0) / 2.0], r)
    }

    fn models(&self) -> (Diffuse, Specular) {
        let d = match self.diffuse {
            "minnaert" => Diffuse::Minnaert { k: self.k },
            "oren-nayar" => Diffuse::OrenNayar { sigma: self.sigma },
            _ => Diffuse::Lambert,
        };
        let s = match self.specular {
            "blinn-phong" => Specular::BlinnPhong { s: self.hardness },
            "gaussian" => Specular::Gaussian { m: self.m },
            "beckmann" => Specular::Beckmann { m: self.m },
            "cook-torrance" => Specular::CookTorrance {
                m: self.m,
                f0: self.f0,
            },
            "none" => Specular::None,
            _ => Specular::Phong { s: self.hardness },
        };
        (d, s)
    }

    fn l(&self) -> DVec3 {
        let [x, y] = self.light;
        DVec3::new(x, y, (1.0 - x * x - y * y).max(0.0).sqrt())
    }

    /// The normal where the sphere is seen at device point `p`, if on it.
    fn normal_at(&self, p: [f64; 2], centre: [f64; 2], r: f64) -> Option<DVec3> {
        let (x, y) = ((p[0] - centre[0]) / r, (p[1] - centre[1]) / r);
        let s = 1.0 - x * x - y * y;
        (s >= 0.0).then(|| DVec3::new(x, y, s.sqrt()))
    }

    /// Every term at normal `n`: (la, ld, ls, colour).
    pub fn terms(&self, n: DVec3) -> (f64, f64, f64, [f64; 3]) {
        let (dm, sm) = self.models();
        let g = Geometry::new(n, self.l(), DVec3::Z);
        let mut ld = diffuse(dm, &g);
        if self.toon {
            ld = if ld > self.cutoff { 1.0 } else { 0.0 };
        }
        let ls = specular(sm, &g);
        let colour = self.sum(ld, ls).map(|c| c.clamp(0.0, 1.0));
        (self.ambient, ld, ls, colour)
    }

    /// Line 13's sum c·(la + ld) + ls, before each channel is clamped to `[0, 1]`.
    fn sum(&self, ld: f64, ls: f64) -> [f64; 3] {
        self.colour.map(|c| c * (self.ambient + ld) + ls)
    }

    fn render<R: Recorder>(
        &self,
        screen: Screen,
        scale: f64,
        detail: Option<(i64, i64)>,
        rec: &mut R,
    ) {
        let (c, r) = self.sphere();
        let (c, r) = (
            [(c[0] + 0.5) * scale - 0.5, (c[1] + 0.5) * scale - 0.5],
            r * scale,
        );
        let (dm, sm) = self.models();
        let diffuse_line = match dm {
            Diffuse::Lambert => 4,
            Diffuse::Minnaert { .. } => 5,
            Diffuse::OrenNayar { .. } => 6,
        };
        let specular_line = match sm {
            Specular::Phong { .. } => 8,
            Specular::None => 0,
            Specular::BlinnPhong { .. } => 9,
            Specular::Gaussian { .. } => 10,
            Specular::Beckmann { .. } => 11,
            Specular::CookTorrance { .. } => 12,
        };
        let one = |px: i64, py: i64, n: DVec3, rec: &mut R, detailed: bool| {
            let (la, ld, ls, colour) = self.terms(n);
            let head: [Var; 2] = [("pixel", Value::Pixel(px, py)), ("n", Value::dvec3(n))];
            if detailed {
                let g = Geometry::new(n, self.l(), DVec3::Z);
                let mut v: Vec<Var> = head.to_vec();
                v.push(("l", Value::dvec3(g.l)));
                v.push(("e", Value::dvec3(g.e)));
                rec.step(1, || v.clone());
                v.push(("r", Value::dvec3(g.r)));
                v.push(("h", Value::dvec3(g.h)));
                v.push(("n·l", Value::Num(n.dot(g.l))));
                v.push(("n·e", Value::Num(n.dot(g.e))));
                v.push(("n·h", Value::Num(n.dot(g.h))));
                rec.step(2, || v.clone());
                v.push(("la", Value::Num(la)));
                rec.step(3, || v.clone());
                let raw = diffuse(dm, &g);
                v.push(("ld", Value::Num(raw)));
                if let Diffuse::Minnaert { k } = dm {
                    v.push(("ld as printed", Value::Num(minnaert_as_printed(k, &g))));
                }
                rec.step(diffuse_line, || v.clone());
                if self.toon {
                    v.push(("ld (toon)", Value::Num(ld)));
                    rec.step(7, || v.clone());
                }
                if let Specular::Phong { s } | Specular::BlinnPhong { s } = sm {
                    v.push(("s", Value::Num(s)));
                }
                v.push(("ls", Value::Num(ls)));
                if let Specular::Gaussian { m } = sm {
                    v.push(("ls as printed", Value::Num(gaussian_as_printed(m, &g))));
                }
                // No highlight: no specular line to stop at (ls = 0 goes on to line 13).
                if specular_line != 0 {
                    rec.step(specular_line, || v.clone());
                }
                v.push(("colour", Value::rgb(colour)));
                v.push_some(
                    "colour by the formula",
                    Clamp::rgb("colour", self.sum(ld, ls)),
                    Value::clamped,
                );
                // The step first: a pixel belongs to the step before it (the line that writes it).
                rec.step(13, || v);
            } else {
                // Its variables made only if the recorder keeps them: most of a large screen's
                // pixels are outside the app's window, and each drag records them all again.
                rec.step(14, || {
                    let mut v = head.to_vec();
                    v.extend([
                        ("la", Value::Num(la)),
                        ("ld", Value::Num(ld)),
                        ("ls", Value::Num(ls)),
                        ("colour", Value::rgb(colour)),
                    ]);
                    v.push_some(
                        "colour by the formula",
                        Clamp::rgb("colour", self.sum(ld, ls)),
                        Value::clamped,
                    );
                    v
                });
            }
            rec.plot(Fragment {
                x: px,
                y: py,
                rgba: [colour[0], colour[1], colour[2], 1.0],
            });
        };
        // The chosen pixel only while it is on the screen (a smaller screen can leave it off).
        let detail = detail.filter(|&(px, py)| screen.contains(px, py));
        if let Some((px, py)) = detail {
            if let Some(n) = self.normal_at([px as f64, py as f64], c, r) {
                one(px, py, n, rec, true);
            }
        }
        super::each_pixel_but(screen.width, screen.height, detail, rec, |rec, px, py| {
            if let Some(n) = self.normal_at([px as f64, py as f64], c, r) {
                one(px, py, n, rec, false);
            }
        });
    }
}

/// The lesson's fixed facts.
const ABOUT: About = About {
    id: "lighting",
    section: "2.5",
    title: "Lighting models",
    resizable: true,
    listed_by: &[],
    versions: &[Version {
        caption: "§2.5 — direct illumination: ambient, diffuse, specular",
        listing: &LISTING,
    }],
    notes: &[
        "The sphere is lit by one directional light (drag it) and seen from +z. The first \
         steps take the chosen pixel (drag its handle) through every term: n, l, e, r, h \
         and the models chosen above; the listing lights the model's line.",
        "Right: each term along the sphere's row through the chosen pixel, from its left \
         rim to its right: ambient (blue, dashed), diffuse (black), specular (thick \
         orange) and the resulting colour's red channel (grey, dashed); the dashed \
         upright marks the chosen pixel.",
        "Try minnaert with k = 0.3 (a bright rim, like the full moon), oren-nayar with σ \
         = 1 (flatter, dusty), and the specular models at the same m or hardness s: \
         Phong and Blinn–Phong narrow as s grows, Gaussian and Beckmann as m grows.",
        "n is the surface normal throughout; the hardness exponent, which the booklet also \
         calls n, is written s here (the input hardness), as in gouraud-phong.",
    ],
};
impl Lesson for Lighting {
    fn about(&self) -> &'static About {
        &ABOUT
    }
    fn inputs(&self) -> Vec<Param> {
        let unit = "0..1";
        let num = |name, v, range, doc| Param::num(name, v, range, doc);
        let mut p = vec![
            Param::choice(
                "diffuse",
                self.diffuse,
                DIFFUSES,
                "the diffuse model: Lambert, Minnaert (k) or Oren–Nayar (σ)",
            ),
            Param::choice(
                "specular",
                self.specular,
                SPECULARS,
                "the specular model (none: diffuse only)",
            ),
            Param::choice(
                "toon",
                if self.toon { "on" } else { "off" },
                ON_OFF,
                "toon shading: the diffuse term becomes 1 above the cutoff, else 0",
            ),
        ];
        match self.diffuse {
            "minnaert" => p.push(num("k", self.k, unit, "Minnaert's darkening exponent k")),
            "oren-nayar" => p.push(num("sigma", self.sigma, unit, "Oren–Nayar's roughness σ")),
            _ => {}
        }
        if self.toon {
            p.push(num(
                "cutoff",
                self.cutoff,
                unit,
                "the toon cutoff: ld ⇐ 1 if ld > cutoff, else 0",
            ));
        }
        let m = "m, how tight the highlight is: a larger m gives a smaller, sharper highlight \
                 (a smoother surface; m multiplies the squared angle or tangent)";
        match self.specular {
            "phong" | "blinn-phong" => p.push(num(
                "hardness",
                self.hardness,
                "1..1000",
                "the hardness s, the specular exponent (the booklet's n)",
            )),
            "gaussian" | "beckmann" => p.push(num("m", self.m, "0.01..1000", m)),
            "cook-torrance" => {
                p.push(num("m", self.m, "0.01..1000", m));
                p.push(num(
                    "f0",
                    self.f0,
                    unit,
                    "Cook–Torrance's Fresnel reflectance F0 at normal incidence",
                ));
            }
            _ => {}
        }
        p.extend([
            num("ambient", self.ambient, unit, "the ambient term"),
            num(
                "lx",
                self.light[0],
                "-1..1, lx² + ly² ≤ 1",
                "x of the light's direction (within the unit circle with ly)",
            ),
            num(
                "ly",
                self.light[1],
                "-1..1, lx² + ly² ≤ 1",
                "y of the light's direction",
            ),
            Param::color("colour", self.colour, "the sphere's colour"),
            Param::int(
                "px",
                self.pixel.0,
                "0..1023",
                "x of the chosen pixel, whose terms are shown",
            ),
            Param::int(
                "py",
                self.pixel.1,
                "0..1023",
                "y of the chosen pixel, whose row is plotted",
            ),
        ]);
        p
    }
    fn set_input(&mut self, name: &str, text: &str) -> Result<(), String> {
        let within = |lo: f64, hi: f64| parse_num_in(name, text, lo, hi);
        match name {
            "diffuse" => self.diffuse = parse_choice(name, text, DIFFUSES)?,
            "specular" => self.specular = parse_choice(name, text, SPECULARS)?,
            "toon" => self.toon = parse_choice(name, text, ON_OFF)? == "on",
            "k" => self.k = within(0.0, 1.0)?,
            "sigma" => self.sigma = within(0.0, 1.0)?,
            "hardness" => self.hardness = within(1.0, 1000.0)?,
            "m" => self.m = within(0.01, 1000.0)?,
            "f0" => self.f0 = within(0.0, 1.0)?,
            "cutoff" => self.cutoff = within(0.0, 1.0)?,
            "ambient" => self.ambient = within(0.0, 1.0)?,
            "lx" | "ly" => {
                let v = within(-1.0, 1.0)?;
                let mut l = self.light;
                l[usize::from(name == "ly")] = v;
                if l[0].hypot(l[1]) > 1.0 {
                    return Err(format!("{name}: lx² + ly² must be at most 1"));
                }
                self.light = l;
            }
            "colour" => self.colour = parse_color(name, text)?,
            "px" | "py" => set_xy(name, text, &mut self.pixel, 0..=1023, 0..=1023)?,
            _ => return Err(unknown_input(name, &self.params())),
        }
        Ok(())
    }
    screen_field!();
    /// The sphere's image; right of it (when there is room), the plot of the terms.
    fn grid_columns(&self) -> i64 {
        let (c, r) = self.sphere();
        let plot_from = c[0] + r + 2.5;
        if self.screen.width as f64 - 1.5 - plot_from < 4.0 {
            self.screen.width
        } else {
            ((c[0] + r + 1.5).ceil() as i64).clamp(1, self.screen.width)
        }
    }
    fn record(&self, mut trace: Trace) -> Trace {
        self.render(self.screen(), 1.0, Some(self.pixel), &mut trace);
        trace
    }
    /// The chosen pixel's geometry and specular term (what a student's script of the
    /// specular term is given and must give back), or that it is off the sphere.
    fn result(&self) -> Option<serde_json::Value> {
        let (px, py) = self.pixel;
        let (c, r) = self.sphere();
        let n = self
            .screen()
            .contains(px, py)
            .then(|| self.normal_at([px as f64, py as f64], c, r))
            .flatten();
        Some(match n {
            Some(n) => {
                let g = Geometry::new(n, self.l(), DVec3::Z);
                let (_, _, ls, _) = self.terms(n);
                serde_json::json!({
                    "pixel": [px, py],
                    "n": n.to_array(),
                    "l": g.l.to_array(),
                    "e": g.e.to_array(),
                    "ls": ls,
                })
            }
            None => serde_json::json!({
                "pixel": [px, py],
                "ls": null,
                "miss": "the chosen pixel is off the sphere",
            }),
        })
    }
    fn full_view_part(&self, part: &Part) -> Option<FullView> {
        let k = full_view_factor(self.screen());
        let big = Screen::new(self.screen.width * k, self.screen.height * k);
        let mut out = part.pixels();
        self.render(big, k as f64, None, &mut out);
        Some(full_view_of(big, &out.fragments, [1.0, 1.0, 1.0], k))
    }
    fn full_view_refines(&self) -> bool {
        true
    }
    fn pick(&self) -> Option<usize> {
        Some(1)
    }
    fn handles(&self) -> Vec<Handle> {
        let (c, r) = self.sphere();
        vec![
            Handle {
                // (Its name away from the centre: the highlight lies between them.)
                away_from: Some(c),
                ..Handle::new(
                    "light",
                    [c[0] + r * self.light[0], c[1] + r * self.light[1]],
                    [0.941, 0.894, 0.259],
                )
            },
            // A ring: the chosen pixel's own colour shows through it.
            Handle::ring(
                "pixel",
                [self.pixel.0 as f64, self.pixel.1 as f64],
                [0.8, 0.475, 0.655],
            ),
        ]
    }
    fn drag(&mut self, index: usize, to: [f64; 2]) {
        if !(to[0].is_finite() && to[1].is_finite()) {
            return;
        }
        let (c, r) = self.sphere();
        match index {
            0 => {
                let mut l = [(to[0] - c[0]) / r, (to[1] - c[1]) / r];
                let len = l[0].hypot(l[1]);
                if len > 0.98 {
                    l = [l[0] / len * 0.98, l[1] / len * 0.98];
                }
                let round = |v: f64| (v * 1000.0).round() / 1000.0;
                self.light = [round(l[0]), round(l[1])];
            }
            1 => {
                if let Some(p) = super::clamped_pixel(to, self.screen.width, self.screen.height) {
                    self.pixel = p;
                }
            }
            _ => {}
        }
    }
    fn input_marks(&self) -> Vec<Mark> {
        let (c, r) = self.sphere();
        vec![
            Mark::circle(c, r, Role::Ideal),
            Mark::PixelOutline {
                x: self.pixel.0,
                y: self.pixel.1,
            },
        ]
    }
    fn marks(&self, step: &Step) -> Vec<Mark> {
        let (c, r) = self.sphere();
        let mut marks = vec![
            Mark::circle(c, r, Role::Ideal),
            Mark::PixelOutline {
                x: self.pixel.0,
                y: self.pixel.1,
            },
        ];
        marks.extend(step_pixel_mark(step));
        // The plot: each term along the chosen row, x from the left rim to the right.
        let (x0, x1) = (c[0] + r + 2.5, self.screen.width as f64 - 1.5);
        let (y0, y1) = (1.0, self.screen.height as f64 - 2.5);
        if x1 - x0 < 4.0 {
            return marks;
        }
        let row = (self.pixel.1 as f64 - c[1]) / r;
        let half = (1.0 - row * row).max(0.0).sqrt();
        let top = 1.5;
        let to_plot = |s: f64, v: f64| {
            [
                x0 + (x1 - x0) * (s + 1.0) / 2.0,
                y0 + (y1 - y0) * (v.clamp(0.0, top) / top),
            ]
        };
        marks.push(Mark::Polyline {
            points: vec![to_plot(-1.0, top), to_plot(-1.0, 0.0), to_plot(1.0, 0.0)],
            role: Role::Ideal,
        });
        marks.push(Mark::segment(
            to_plot(-1.0, 1.0),
            to_plot(1.0, 1.0),
            Role::Extension,
        ));
        marks.push(Mark::label([x0 - 1.2, y0 + (y1 - y0) / top], "1".into()));
        marks.push(Mark::label(
            [x0, y1 + 1.0],
            // (Short: on a phone a longer title ran across the sphere; the notes say rim to rim.)
            format!("terms along row {}", self.pixel.1).into(),
        ));
        if half > 0.0 {
            let mut curves: [Vec<[f64; 2]>; 4] = Default::default();
            for k in 0..=120 {
                let s = -1.0 + 2.0 * f64::from(k) / 120.0;
                let x = s * half;
                let n = DVec3::new(x, row, (1.0 - x * x - row * row).max(0.0).sqrt());
                let (la, ld, ls, colour) = self.terms(n);
                for (curve, v) in curves.iter_mut().zip([la, ld, ls, colour[0]]) {
                    curve.push(to_plot(s, v));
                }
            }
            let roles = [Role::Boundary, Role::Ideal, Role::Focus, Role::Extension];
            for (points, role) in curves.into_iter().zip(roles) {
                marks.push(Mark::Polyline { points, role });
            }
            // Where the chosen pixel sits on the row.
            let s = ((self.pixel.0 as f64 - c[0]) / r / half).clamp(-1.0, 1.0);
            marks.push(Mark::segment(
                to_plot(s, 0.0),
                to_plot(s, top),
                Role::Extension,
            ));
        }
        marks
    }
}
