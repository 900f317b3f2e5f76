//! Lesson `gouraud-phong`: §1.7, the same lit sphere shaded per vertex (Gouraud) and per
//! fragment (Phong), side by side.

use glam::DVec3;

use super::params::{parse_choice, parse_color, parse_int, parse_num_in, unknown_input};
use super::{
    fixed, full_view_factor, full_view_of, line, screen_field, step_pixel_mark, About, FullView,
    Handle, Lesson, ListingLine, Mark, Param, Role, Version,
};
use crate::algo::shading::{gouraud, phong, sphere_mesh, Lighting, Vertex};
use crate::algo::Screen;
use crate::trace::{Step, Trace, Value};

const HEAD: [ListingLine; 3] = [
    line(0, 0, "— left: Gouraud shading"),
    line(1, 0, "for each vertex: colour ⇐ lighting at its normal n"),
    line(
        2,
        0,
        "for each fragment: colour ⇐ the corners' colours, blended",
    )
    .writes(),
];

const TAIL: [ListingLine; 2] = [
    line(4, 1, "r ⇐ 2(n·l)n − l           — l and e are constant"),
    line(5, 1, "colour ⇐ ka·m + kd·⌊n·l⌋₊·m + ks·⌊r·e⌋₊^s").writes(),
];

/// With the interpolated normal renormalised (right).
pub const RENORMALISED: [ListingLine; 7] = super::join(
    HEAD,
    super::join::<2, 2, 4>(
        [
            line(0, 0, "— right: Phong shading"),
            fixed(
                3,
                0,
                "for each fragment: n ⇐ interpolated normal ÷ |n|",
                "A blend of unit normals is shorter than one (|n| is in the variables), so it \
                 must be renormalised before lighting (ERRATA 20); set renormalise = off to see \
                 the triangles' middles go dark.",
            ),
        ],
        TAIL,
    ),
);

/// Without renormalising (wrong, to compare).
pub const RAW: [ListingLine; 7] = super::join(
    HEAD,
    super::join::<2, 2, 4>(
        [
            line(0, 0, "— right: Phong shading"),
            fixed(
                3,
                0,
                "for each fragment: n ⇐ interpolated normal (|n| ≤ 1)",
                "Not renormalised, as a careless shader does: n·l shrinks with |n| in the \
                 middle of every triangle, so the mesh shows through (ERRATA 20).",
            ),
        ],
        TAIL,
    ),
);

const ON_OFF: &[&str] = &["on", "off"];

/// The Gouraud-versus-Phong lesson.
#[derive(Clone, Debug, PartialEq)]
pub struct GouraudPhong {
    /// The light direction's x and y (its z is what makes it a unit vector toward the eye).
    pub light: [f64; 2],
    /// The material colour.
    pub colour: [f64; 3],
    /// Ambient, diffuse and specular weights.
    pub k: [f64; 3],
    /// The Phong exponent.
    pub shininess: f64,
    /// Rings of vertices from the pole to the silhouette.
    pub rings: i64,
    /// Vertices per ring.
    pub segments: i64,
    /// Whether Phong shading renormalises the interpolated normal.
    pub renormalise: bool,
    /// The screen (its width and height are inputs).
    pub screen: Screen,
}

impl Default for GouraudPhong {
    fn default() -> Self {
        Self {
            light: [-0.3, 0.4],
            colour: [0.9, 0.45, 0.25],
            k: [0.12, 0.8, 0.7],
            shininess: 20.0,
            rings: 3,
            segments: 8,
            renormalise: true,
            screen: Screen::new(44, 22),
        }
    }
}

impl GouraudPhong {
    /// The two spheres' centres and their common radius.
    fn spheres(&self) -> ([[f64; 2]; 2], f64) {
        let (w, h) = (self.screen.width as f64, self.screen.height as f64);
        let r = (w / 4.0).min(h / 2.0) - 1.5;
        let y = (h - 1.0) / 2.0 - 0.5;
        ([[w / 4.0 - 0.5, y], [3.0 * w / 4.0 - 0.5, y]], r.max(1.0))
    }

    /// The lighting inputs.
    pub fn lighting(&self) -> Lighting {
        let [x, y] = self.light;
        let z = (1.0 - x * x - y * y).max(0.0).sqrt();
        Lighting {
            light: DVec3::new(x, y, z),
            colour: self.colour,
            ka: self.k[0],
            kd: self.k[1],
            ks: self.k[2],
            shininess: self.shininess,
        }
    }

    fn mesh(&self, which: usize) -> Vec<[Vertex; 3]> {
        let (c, r) = self.spheres();
        sphere_mesh(c[which], r, self.rings as usize, self.segments as usize)
    }
}

/// The lesson's fixed facts.
const ABOUT: About = About {
    id: "gouraud-phong",
    section: "1.7",
    title: "Gouraud vs Phong shading",
    resizable: true,
    listed_by: &["renormalise"],
    versions: &[
        Version {
            caption: "§1.7 — Gouraud (per vertex) and Phong (per fragment) shading",
            listing: &RENORMALISED,
        },
        Version {
            caption: "§1.7 — Gouraud (per vertex) and Phong (per fragment) shading",
            listing: &RAW,
        },
    ],
    notes: &[
        "The same coarse sphere twice, lit by the same directional light (drag either \
         light handle). Left, Gouraud shading lights only the vertices; right, Phong \
         shading lights every fragment with the interpolated normal.",
        "Gouraud can only blend its corners' colours, so a highlight that falls inside a \
         triangle is lost or smeared into a star along the edges. Phong finds it \
         wherever it falls. Raise rings and segments and the two converge.",
        "The lighting is Phong's model (§2.5) with white light and an orthographic eye, \
         e = (0, 0, 1): ambient ka·m, diffuse kd·⌊n·l⌋₊·m, specular ks·⌊r·e⌋₊^s. Not \
         to be confused: Phong shading is the interpolation, Phong lighting the model.",
        "Arrows at the current fragment show n, l and r seen from the eye (their x and y).",
    ],
};
impl Lesson for GouraudPhong {
    fn about(&self) -> &'static About {
        &ABOUT
    }
    fn inputs(&self) -> Vec<Param> {
        let unit = "0..1";
        vec![
            Param::num(
                "lx",
                self.light[0],
                "-1..1, lx² + ly² ≤ 1",
                "x of the light's direction (within the unit circle with ly)",
            ),
            Param::num(
                "ly",
                self.light[1],
                "-1..1, lx² + ly² ≤ 1",
                "y of the light's direction",
            ),
            Param::color("m", self.colour, "the sphere's colour"),
            Param::num("ka", self.k[0], unit, "the ambient coefficient"),
            Param::num("kd", self.k[1], unit, "the diffuse coefficient"),
            Param::num("ks", self.k[2], unit, "the specular coefficient"),
            Param::num(
                "s",
                self.shininess,
                "1..500",
                "the specular exponent (shininess)",
            ),
            Param::int(
                "rings",
                self.rings,
                "1..12",
                "how coarse the sphere is: rings of facets",
            ),
            Param::int(
                "segments",
                self.segments,
                "3..48",
                "how coarse the sphere is: facets around",
            ),
            Param::choice(
                "renormalise",
                if self.renormalise { "on" } else { "off" },
                ON_OFF,
                "whether Phong shading renormalises the interpolated normal",
            ),
        ]
    }
    fn set_input(&mut self, name: &str, text: &str) -> Result<(), String> {
        let within = |lo: f64, hi: f64| parse_num_in(name, text, lo, hi);
        match name {
            "lx" | "ly" => {
                let v = within(-1.0, 1.0)?;
                let k = usize::from(name == "ly");
                let mut l = self.light;
                l[k] = v;
                if l[0].hypot(l[1]) > 1.0 {
                    return Err(format!(
                        "{name}: the light's x and y must lie within the unit circle \
                         (lx² + ly² ≤ 1)"
                    ));
                }
                self.light = l;
            }
            "m" => self.colour = parse_color(name, text)?,
            "ka" => self.k[0] = within(0.0, 1.0)?,
            "kd" => self.k[1] = within(0.0, 1.0)?,
            "ks" => self.k[2] = within(0.0, 1.0)?,
            "s" => self.shininess = within(1.0, 500.0)?,
            "rings" => self.rings = parse_int(name, text, 1..=12)?,
            "segments" => self.segments = parse_int(name, text, 3..=48)?,
            "renormalise" => self.renormalise = parse_choice(name, text, ON_OFF)? == "on",
            _ => return Err(unknown_input(name, &self.params())),
        }
        Ok(())
    }
    screen_field!();
    fn record(&self, mut trace: Trace) -> Trace {
        let light = self.lighting();
        gouraud(&self.mesh(0), &light, self.screen(), &mut trace);
        phong(
            &self.mesh(1),
            &light,
            self.renormalise,
            self.screen(),
            &mut trace,
        );
        trace
    }
    fn handles(&self) -> Vec<Handle> {
        let (c, r) = self.spheres();
        c.iter()
            .zip(["light (left)", "light (right)"])
            .map(|(c, name)| Handle {
                name,
                at: [c[0] + r * self.light[0], c[1] + r * self.light[1]],
                rgb: [0.941, 0.894, 0.259],
                hollow: false,
                // (Its name away from the centre: the highlight lies between them.)
                away_from: Some(*c),
            })
            .collect()
    }
    fn drag(&mut self, index: usize, to: [f64; 2]) {
        if !(to[0].is_finite() && to[1].is_finite()) || index > 1 {
            return;
        }
        let (c, r) = self.spheres();
        let mut l = [(to[0] - c[index][0]) / r, (to[1] - c[index][1]) / r];
        let len = l[0].hypot(l[1]);
        if len > 0.98 {
            l = [l[0] / len * 0.98, l[1] / len * 0.98];
        }
        let round = |v: f64| (v * 1000.0).round() / 1000.0;
        self.light = [round(l[0]), round(l[1])];
    }
    fn full_view_part(&self, part: &super::refine::Part) -> Option<FullView> {
        let k = full_view_factor(self.screen());
        let mut big = self.clone();
        big.screen = Screen::new(self.screen.width * k, self.screen.height * k);
        let light = big.lighting();
        let mut out = part.pixels();
        gouraud(&big.mesh(0), &light, big.screen(), &mut out);
        phong(
            &big.mesh(1),
            &light,
            big.renormalise,
            big.screen(),
            &mut out,
        );
        Some(full_view_of(
            big.screen(),
            &out.fragments,
            [1.0, 1.0, 1.0],
            k,
        ))
    }
    fn full_view_refines(&self) -> bool {
        // The two meshes do not overlap and nothing is depth-tested: a pixel is lit from its
        // own interpolated values alone.
        true
    }
    fn marks(&self, step: &Step) -> Vec<Mark> {
        let (centres, r) = self.spheres();
        let mut marks = Vec::new();
        let shading = match step.var("shading") {
            Some(Value::Text(t)) => Some(*t),
            _ => None,
        };
        let triangle = match step.var("triangle") {
            Some(Value::Int(t)) => Some(*t as usize),
            _ => None,
        };
        for (which, name) in [(0, "Gouraud"), (1, "Phong")] {
            // Each edge of the mesh once, dashed (drawn once per triangle, a shared edge's two
            // dash patterns filled each other in, and edges read solid or dashed at random);
            // the current triangle thick over them.
            let mesh = self.mesh(which);
            // (Marks are made every frame: a set of the ends' bits, not a search of a list.)
            let bits = |p: [f64; 2]| p.map(f64::to_bits);
            let mut seen = std::collections::HashSet::new();
            let mut edges: Vec<([f64; 2], [f64; 2])> = Vec::new();
            for tri in &mesh {
                for k in 0..3 {
                    let (a, b) = (tri[k].at, tri[(k + 1) % 3].at);
                    let key = if bits(a) <= bits(b) {
                        (bits(a), bits(b))
                    } else {
                        (bits(b), bits(a))
                    };
                    if seen.insert(key) {
                        edges.push((a, b));
                    }
                }
            }
            marks.extend(
                edges
                    .into_iter()
                    .map(|(a, b)| Mark::segment(a, b, Role::Extension)),
            );
            for (t, tri) in mesh.iter().enumerate() {
                if shading == Some(name) && triangle == Some(t) {
                    let points = [0, 1, 2, 0].iter().map(|&k| tri[k].at).collect();
                    marks.push(Mark::Polyline {
                        points,
                        role: Role::Focus,
                    });
                }
            }
            let c = centres[which];
            marks.push(Mark::label([c[0] - 2.0, c[1] + r + 0.7], name.into()));
        }
        let vec2 = |name: &str| match step.var(name) {
            Some(Value::Vector { values, .. }) if values.len() >= 2 => Some([values[0], values[1]]),
            _ => None,
        };
        let at = match (step.var("pixel"), vec2("vertex")) {
            (Some(Value::Pixel(x, y)), _) => Some([*x as f64, *y as f64]),
            (_, Some(v)) => Some(v),
            _ => None,
        };
        if let Some(p) = at {
            let scale = (r / 2.5).max(1.5);
            for (name, label, role) in [
                ("n", "n", Role::Current),
                ("l", "l", Role::Increment),
                ("r = 2(n·l)n − l", "r", Role::StartOffset),
            ] {
                if let Some(v) = vec2(name) {
                    marks.push(Mark::Arrow {
                        from: p,
                        to: [p[0] + scale * v[0], p[1] + scale * v[1]],
                        label,
                        role,
                    });
                }
            }
        }
        marks.extend(step_pixel_mark(step));
        marks
    }
}
