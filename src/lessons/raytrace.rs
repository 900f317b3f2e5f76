//! Lesson `raytrace`: §2.6, a small scene ray traced pixel by pixel; the chosen pixel's ray
//! tree (primary, shadow, reflection and refraction rays) stepped through and drawn on a top
//! view of the scene beside the image.

use glam::DVec3;

use super::params::{parse_choice, set_xy, unknown_input};
use super::refine::Part;
use super::{
    chosen_pixel_handle, fixed, full_view_factor, full_view_of, line, About, FullView, Lesson,
    ListingLine, Mark, Param, Role, Version,
};
use crate::algo::camera::Camera;
use crate::algo::raytrace::{
    demo_camera, demo_scene, room_camera, room_scene, trace, Kind, Node, Scene, Shape,
};
use crate::algo::Screen;
use crate::trace::{Clamp, Fragment, PushSome, Recorder, Step, Trace, Value, Var};

/// The listing, in the app's words.
pub const LISTING: [ListingLine; 7] = [
    line(
        1,
        0,
        "primary ray ⇐ (eye, through the pixel); nearest hit p, n",
    ),
    fixed(
        2,
        1,
        "shadow ray ⇐ (p + εn, toward the light): blocked?",
        "Start ε off the surface and count only hits nearer than the light (ERRATA 39). \
         offset = off starts exactly on the surface: round-off lets the ray hit its own \
         surface at t ≈ 0, speckling lit areas with shadow (acne).",
    ),
    line(3, 1, "local ⇐ ambient + (unblocked) diffuse + specular"),
    fixed(
        4,
        1,
        "mirror: reflection ray ⇐ (p + εn, 2(n·e)n − e)",
        "The booklet's formula is right; it has a stray ')' (ERRATA 40).",
    ),
    fixed(
        5,
        1,
        "glass: refraction ray ⇐ (p − εn, T), or reflect if b ≥ 1",
        "T by the corrected §2.6.3 listing (see the refract lesson): n faces the incoming ray, \
         n1 is the medium the ray is in, and past the critical angle the ray reflects \
         (ERRATA 41).",
    ),
    line(6, 0, "colour ⇐ local, mixed with what the child rays bring").writes(),
    line(7, 0, "every other pixel: the same").writes(),
];

const OFFSETS: &[&str] = &["on", "off"];
const SCENES: &[&str] = &["demo", "room"];
/// The image's columns; the rest of the screen is the top view.
const IMAGE_W: i64 = 24;
const SCREEN_W: i64 = 44;
const SCREEN_H: i64 = 18;
/// The top view: world x from −4 and z from −5.5, `MAP_SCALE` cells per unit.
const MAP_X0: f64 = (IMAGE_W + 3) as f64;
const MAP_SCALE: f64 = 1.6;

/// The ray-tracing lesson.
#[derive(Clone, Debug, PartialEq)]
pub struct Raytrace {
    /// The preset scene's name.
    pub scene: &'static str,
    /// The pixel whose ray tree is shown.
    pub pixel: (i64, i64),
    /// Whether secondary rays start ε off the surface.
    pub offset: bool,
}

impl Default for Raytrace {
    fn default() -> Self {
        Self {
            scene: "demo",
            pixel: (14, 8),
            offset: true,
        }
    }
}

/// Where world point `p` lands on the top view. Seen from above (looking down −y) with z up
/// the page, x runs to the left, as it does in the image: the camera looks along +z.
fn map(p: DVec3) -> [f64; 2] {
    [MAP_X0 + (4.0 - p.x) * MAP_SCALE, (p.z + 5.5) * MAP_SCALE]
}

impl Raytrace {
    fn world(&self) -> Scene {
        match self.scene {
            "room" => room_scene(),
            _ => demo_scene(),
        }
    }

    fn camera(&self) -> Camera {
        match self.scene {
            "room" => room_camera(),
            _ => demo_camera(),
        }
    }

    /// The ray tree of image pixel `(px, py)` on an image `w × h`.
    pub fn tree(&self, px: i64, py: i64, w: i64, h: i64) -> (Vec<Node>, [f64; 3]) {
        let ray = self.camera().ray_through(px as f64, py as f64, w, h);
        let mut nodes = Vec::new();
        let colour = trace(
            &self.world(),
            ray,
            Kind::Primary,
            0,
            self.offset,
            &mut Some(&mut nodes),
        );
        (nodes, colour)
    }

    fn render<R: Recorder>(&self, w: i64, h: i64, detail: Option<(i64, i64)>, rec: &mut R) {
        let scene = self.world();
        let cam = self.camera();
        let plot = |rec: &mut R, px: i64, py: i64, c: [f64; 3]| {
            rec.plot(Fragment {
                x: px,
                y: py,
                rgba: [c[0], c[1], c[2], 1.0],
            });
        };
        if let Some((px, py)) = detail {
            let (nodes, colour) = self.tree(px, py, w, h);
            for (k, node) in nodes.iter().enumerate() {
                let line = match node.kind {
                    Kind::Primary => 1,
                    Kind::Shadow => 2,
                    Kind::Reflection => 4,
                    Kind::Refraction => 5,
                };
                // A ray cast at depth d (line 4 or 5) sits inside its parent's lines (depth
                // d − 1); its own shadow ray and lighting one level further in.
                let level = node.depth.saturating_sub(1);
                rec.level(u8::try_from(level).unwrap_or(u8::MAX));
                let mut vars = vec![("pixel", Value::Pixel(px, py))];
                vars.extend(node_vars(k, node));
                rec.step(line, || vars.clone());
                if node.kind == Kind::Shadow {
                    if let Some(parent) = nodes[..k].iter().rev().find(|n| n.kind != Kind::Shadow) {
                        if let Some(([a, d, s], blocked)) = parent.terms {
                            let mut v = vars.clone();
                            v.push(("ambient", Value::Num(a)));
                            v.push(("diffuse", Value::Num(d)));
                            v.push(("specular", Value::Num(s)));
                            v.push(("in shadow", Value::Bool(blocked)));
                            rec.step(3, || v);
                        }
                    }
                }
            }
            rec.level(0);
            rec.step(6, || {
                let mut v = vec![
                    ("pixel", Value::Pixel(px, py)),
                    ("rays in its tree", Value::Int(nodes.len() as i64)),
                    ("colour", Value::rgb(colour)),
                ];
                let root = nodes
                    .first()
                    .and_then(|n| Clamp::rgb("colour", n.unclamped));
                v.push_some("colour by the formula", root, Value::clamped);
                v
            });
            plot(rec, px, py, colour);
        }
        super::each_pixel_but(w, h, detail, rec, |rec, px, py| {
            let c = trace(
                &scene,
                cam.ray_through(px as f64, py as f64, w, h),
                Kind::Primary,
                0,
                self.offset,
                &mut None,
            );
            rec.step(7, || {
                vec![("pixel", Value::Pixel(px, py)), ("colour", Value::rgb(c))]
            });
            plot(rec, px, py, c);
        });
    }
}

fn node_vars(k: usize, node: &Node) -> Vec<Var> {
    let mut v: Vec<Var> = vec![
        ("ray #", Value::Int(k as i64 + 1)),
        ("kind", Value::Text(node.kind.name())),
        ("depth", Value::Int(node.depth as i64)),
        ("ro", Value::dvec3(node.ray.origin)),
        ("rd", Value::dvec3(node.ray.dir)),
        ("hit", Value::Text(node.object)),
    ];
    if let Some(h) = node.hit {
        v.push(("t", Value::Num(h.t)));
        v.push(("p", Value::dvec3(h.point)));
        v.push(("n", Value::dvec3(h.normal)));
    }
    if node.kind != Kind::Shadow {
        v.push(("colour back", Value::rgb(node.colour)));
        v.push_some(
            "colour back by the formula",
            Clamp::rgb("colour back", node.unclamped),
            Value::clamped,
        );
    }
    v
}

/// The lesson's fixed facts.
const ABOUT: About = About {
    id: "raytrace",
    section: "2.6",
    title: "Ray tracing: shadows, mirrors, glass",
    resizable: false,
    listed_by: &[],
    versions: &[Version { caption: "§2.6 — recursive ray tracing", listing: &LISTING }],
    notes: &[
        "Left, the image (one ray tree per pixel); right, the scene seen from above (z \
         up the page, away from the eye; x to the left, as in the image): spheres, the box, the triangle, the eye and the light. \
         The chosen pixel's rays are drawn there, the current one thick: primary (black), \
         shadow (dashed), reflection (pink) and refraction (green).",
        "Drag the pixel handle onto the mirror or the glass sphere to follow the tree \
         further (to depth 4). The variables give each ray's origin, direction, t, hit \
         point and normal and the lighting terms at its hit.",
        "offset = off starts secondary rays on the surface itself: the ground and spheres \
         catch their own shadow rays and speckle.",
        "scene = room is the global-illumination lesson's room, all matte: here a flat \
         ambient term stands in for the light the walls bounce, which that lesson \
         traces.",
    ],
};
impl Lesson for Raytrace {
    fn about(&self) -> &'static About {
        &ABOUT
    }
    fn inputs(&self) -> Vec<Param> {
        vec![
            Param::choice("scene", self.scene, SCENES, "demo: ground, mirror, glass and matte spheres, a box; room: the global-illumination room"),
            Param::int("px", self.pixel.0, "0..23", "x of the pixel whose ray tree is followed"),
            Param::int("py", self.pixel.1, "0..17", "y of the pixel whose ray tree is followed"),
            Param::choice("offset", if self.offset { "on" } else { "off" }, OFFSETS, "whether secondary rays start a little off the surface (off shows shadow acne)"),
        ]
    }
    fn set_input(&mut self, name: &str, text: &str) -> Result<(), String> {
        match name {
            "scene" => self.scene = parse_choice(name, text, SCENES)?,
            "px" | "py" => set_xy(
                name,
                text,
                &mut self.pixel,
                0..=IMAGE_W - 1,
                0..=SCREEN_H - 1,
            )?,
            "offset" => self.offset = parse_choice(name, text, OFFSETS)? == "on",
            _ => return Err(unknown_input(name, &self.params())),
        }
        Ok(())
    }
    fn screen(&self) -> Screen {
        Screen::new(SCREEN_W, SCREEN_H)
    }
    /// The image; right of it, the top view of the scene.
    fn grid_columns(&self) -> i64 {
        IMAGE_W
    }
    fn record(&self, mut trace: Trace) -> Trace {
        self.render(IMAGE_W, SCREEN_H, Some(self.pixel), &mut trace);
        trace
    }
    fn result(&self) -> Option<serde_json::Value> {
        let (nodes, colour) = self.tree(self.pixel.0, self.pixel.1, IMAGE_W, SCREEN_H);
        let rays: Vec<serde_json::Value> = nodes
            .iter()
            .map(|n| {
                serde_json::json!({
                    "kind": n.kind.name(),
                    "depth": n.depth,
                    "origin": n.ray.origin.to_array(),
                    "direction": n.ray.dir.to_array(),
                    "t": n.hit.map(|h| h.t),
                    "object": n.object,
                    "point": n.hit.map(|h| h.point.to_array()),
                    "normal": n.hit.map(|h| h.normal.to_array()),
                })
            })
            .collect();
        Some(serde_json::json!({
            "pixel": [self.pixel.0, self.pixel.1],
            "colour": colour,
            "rays": rays,
        }))
    }
    fn full_view_part(&self, part: &Part) -> Option<FullView> {
        let k = full_view_factor(Screen::new(IMAGE_W, SCREEN_H));
        let (w, h) = (IMAGE_W * k, SCREEN_H * k);
        let mut out = part.pixels();
        self.render(w, h, None, &mut out);
        Some(full_view_of(
            Screen::new(w, h),
            &out.fragments,
            [1.0, 1.0, 1.0],
            k,
        ))
    }
    fn full_view_refines(&self) -> bool {
        true
    }
    chosen_pixel_handle!(IMAGE_W, SCREEN_H, clamped_pixel);
    fn backdrop(&self) -> bool {
        true
    }
    fn question(&self, trace: &Trace, k: usize) -> Option<super::quiz::Question> {
        // What each of the chosen pixel's rays meets first; the image's pixels are not asked.
        let world = self.world();
        let mut names: Vec<&str> = world.objects.iter().map(|o| o.name).collect();
        names.push("nothing");
        names.push("nothing: the light is seen");
        super::quiz::first_hit_question(trace, k, &names)
    }
    fn marks(&self, step: &Step) -> Vec<Mark> {
        let mut marks = super::beside_panel_marks(self.pixel, IMAGE_W, SCREEN_H);
        marks.push(Mark::label(
            [MAP_X0, SCREEN_H as f64 - 1.0],
            "seen from above (x ←, z ↑)".into(),
        ));
        let scene = self.world();
        for o in &scene.objects {
            match o.shape {
                Shape::Sphere { c, r } => {
                    marks.push(Mark::circle(map(c), r * MAP_SCALE, Role::Ideal))
                }
                Shape::Box { min, max } => {
                    let (a, b) = (map(min), map(max));
                    marks.push(Mark::Polyline {
                        points: vec![a, [b[0], a[1]], b, [a[0], b[1]], a],
                        role: Role::Ideal,
                    });
                }
                Shape::Triangle { p } => marks.push(Mark::Polyline {
                    points: [p[0], p[1], p[2], p[0]].iter().map(|q| map(*q)).collect(),
                    role: Role::Ideal,
                }),
                Shape::Plane { .. } => {}
            }
        }
        let eye = self.camera().eye;
        marks.push(Mark::point(map(eye), "eye", Role::Current));
        marks.push(Mark::point(map(scene.light), "light", Role::Boundary));
        let current = match step.var("ray #") {
            Some(Value::Int(k)) => Some(*k as usize - 1),
            _ => None,
        };
        let (nodes, _) = self.tree(self.pixel.0, self.pixel.1, IMAGE_W, SCREEN_H);
        for (k, n) in nodes.iter().enumerate() {
            if current.is_some_and(|c| k > c) {
                break;
            }
            let end = n.hit.map_or(n.ray.at(4.0), |h| h.point);
            let (from, to) = (map(n.ray.origin), map(end));
            let role = if current == Some(k) {
                Role::Focus
            } else {
                match n.kind {
                    Kind::Primary => Role::Ideal,
                    Kind::Shadow => Role::Extension,
                    Kind::Reflection => Role::Increment,
                    Kind::Refraction => Role::StartOffset,
                }
            };
            if matches!(n.kind, Kind::Reflection | Kind::Refraction) && current != Some(k) {
                marks.push(Mark::Arrow {
                    from,
                    to,
                    label: "",
                    role,
                });
            } else {
                marks.push(Mark::Segment { from, to, role });
            }
        }
        marks
    }
}
