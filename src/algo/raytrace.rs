//! A small recursive ray tracer, §2.6: primary rays, shadow rays, mirror reflection and glass
//! refraction, recording every ray of a pixel's tree.
//!
//! Each hit is lit by one point light: ambient, Lambert diffuse and Phong specular (§2.5), the
//! diffuse and specular terms only if a shadow ray toward the light reaches it (§2.6.1). A
//! mirror adds the colour seen along `2(n·e)n − e` (§2.6.2); glass the colour seen along the
//! refracted ray, or the reflected one under total internal reflection (§2.6.3, corrected).
//!
//! Secondary rays start at the hit point pushed off the surface by `ε = 10⁻⁶` along the normal,
//! on the side they leave by (ERRATA 39). With the offset off they start exactly on the
//! surface and, by round-off, often hit it again at a tiny t: that is shadow acne.

use glam::DVec3;

use super::camera::Camera;
use super::inverse::Barycentric;
use super::rays::{ray_aabb, ray_plane, ray_sphere, Ray};
use super::refract::{reflect, refract};

/// A shape of the scene.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape {
    /// A sphere.
    Sphere {
        /// Centre.
        c: DVec3,
        /// Radius.
        r: f64,
    },
    /// An infinite plane.
    Plane {
        /// A point on it.
        p: DVec3,
        /// Its unit normal.
        n: DVec3,
    },
    /// An axis-aligned box.
    Box {
        /// Minimum corner.
        min: DVec3,
        /// Maximum corner.
        max: DVec3,
    },
    /// A triangle.
    Triangle {
        /// Corners.
        p: [DVec3; 3],
    },
}

/// How a surface answers light.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Material {
    /// Matte with a small highlight.
    Diffuse([f64; 3]),
    /// A checkerboard of unit squares in x and z.
    Checker,
    /// A mirror (with a little of its own colour).
    Mirror,
    /// Clear glass of the given index.
    Glass(f64),
}

/// The colour of a [`Material::Checker`] at `p`: `even` on the unit squares of x and z whose
/// corner indices add up to an even number, `odd` on the others.
pub fn checker(p: DVec3, even: [f64; 3], odd: [f64; 3]) -> [f64; 3] {
    if (p.x.floor() + p.z.floor()).rem_euclid(2.0) == 0.0 {
        even
    } else {
        odd
    }
}

/// One object.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Object {
    /// Its name in the trace.
    pub name: &'static str,
    /// Its shape.
    pub shape: Shape,
    /// Its material.
    pub material: Material,
}

/// A scene: objects and one point light.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// The objects.
    pub objects: Vec<Object>,
    /// The light's position.
    pub light: DVec3,
    /// The colour of rays that hit nothing.
    pub sky: [f64; 3],
}

/// The offset secondary rays start at.
pub const EPSILON: f64 = 1e-6;
/// The deepest recursion.
pub const MAX_DEPTH: usize = 4;

/// A hit: where, on what, and the outward normal there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    /// The ray's t.
    pub t: f64,
    /// The object's index in the scene.
    pub object: usize,
    /// The point.
    pub point: DVec3,
    /// The outward unit normal.
    pub normal: DVec3,
}

fn shape_hit(shape: &Shape, ray: Ray) -> Option<(f64, DVec3)> {
    match *shape {
        Shape::Sphere { c, r } => {
            let t = ray_sphere(ray, c, r, &mut ()).ok()?;
            Some((t, (ray.at(t) - c) / r))
        }
        Shape::Plane { p, n } => Some((ray_plane(ray, p, n, &mut ()).ok()?, n)),
        Shape::Box { min, max } => {
            let t = ray_aabb(ray, min, max, &mut ()).ok()?;
            let q = ray.at(t);
            // The face nearest the point gives the normal.
            let faces = [
                (q.x - min.x, -DVec3::X),
                (max.x - q.x, DVec3::X),
                (q.y - min.y, -DVec3::Y),
                (max.y - q.y, DVec3::Y),
                (q.z - min.z, -DVec3::Z),
                (max.z - q.z, DVec3::Z),
            ];
            let n = faces
                .iter()
                .min_by(|a, b| a.0.abs().total_cmp(&b.0.abs()))
                .map_or(DVec3::Y, |f| f.1);
            Some((t, n))
        }
        Shape::Triangle { p } => {
            let b = Barycentric::new(p[0], p[1], p[2])?;
            let n = b.n.normalize();
            let t = ray_plane(ray, p[0], n, &mut ()).ok()?;
            let w = b.of(ray.at(t));
            w.iter().all(|&x| x >= 0.0).then_some((t, n))
        }
    }
}

impl Scene {
    /// The nearest hit with `t > 0`.
    pub fn nearest(&self, ray: Ray) -> Option<Hit> {
        let mut best: Option<Hit> = None;
        for (k, o) in self.objects.iter().enumerate() {
            if let Some((t, n)) = shape_hit(&o.shape, ray) {
                if t > 0.0 && t.is_finite() && best.is_none_or(|b| t < b.t) {
                    best = Some(Hit {
                        t,
                        object: k,
                        point: ray.at(t),
                        normal: n,
                    });
                }
            }
        }
        best
    }
}

/// What kind of ray a node of the tree is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// From the eye through the pixel.
    Primary,
    /// From a hit toward the light.
    Shadow,
    /// A mirror's (or glass's total internal) reflection.
    Reflection,
    /// Through glass.
    Refraction,
}

impl Kind {
    /// Its name in the trace.
    pub fn name(self) -> &'static str {
        match self {
            Self::Primary => "primary",
            Self::Shadow => "shadow",
            Self::Reflection => "reflection",
            Self::Refraction => "refraction",
        }
    }
}

/// One ray of a pixel's tree, with what it found.
#[derive(Clone, Debug, PartialEq)]
pub struct Node {
    /// Its kind.
    pub kind: Kind,
    /// Its recursion depth (0 for the primary ray).
    pub depth: usize,
    /// The ray.
    pub ray: Ray,
    /// What it hit, if anything (for a shadow ray: what blocks the light).
    pub hit: Option<Hit>,
    /// The hit object's name, or "nothing".
    pub object: &'static str,
    /// For a hit: ambient, diffuse and specular terms, and whether the light was blocked.
    pub terms: Option<([f64; 3], bool)>,
    /// The colour this ray brings back.
    pub colour: [f64; 3],
    /// That colour before each channel is clamped to `[0, 1]`.
    pub unclamped: [f64; 3],
}

fn lerp(a: [f64; 3], b: [f64; 3], k: f64) -> [f64; 3] {
    std::array::from_fn(|i| a[i] * (1.0 - k) + b[i] * k)
}

/// Traces `ray` to `depth`, appending every ray to `tree` (when given) and returning the
/// colour.
pub fn trace(
    scene: &Scene,
    ray: Ray,
    kind: Kind,
    depth: usize,
    offset: bool,
    tree: &mut Option<&mut Vec<Node>>,
) -> [f64; 3] {
    let index = tree.as_ref().map(|t| t.len());
    if let Some(t) = tree.as_deref_mut() {
        t.push(Node {
            kind,
            depth,
            ray,
            hit: None,
            object: "nothing",
            terms: None,
            colour: scene.sky,
            unclamped: scene.sky,
        });
    }
    let Some(hit) = scene.nearest(ray) else {
        return scene.sky;
    };
    let obj = scene.objects[hit.object];
    let e = -ray.dir.normalize();
    // The normal facing the incoming ray.
    let facing = if hit.normal.dot(e) < 0.0 {
        -hit.normal
    } else {
        hit.normal
    };
    let start = |toward: DVec3| {
        if offset {
            let side = if toward.dot(facing) >= 0.0 { 1.0 } else { -1.0 };
            hit.point + side * EPSILON * facing
        } else {
            hit.point
        }
    };

    // Local lighting with a shadow ray.
    let to_light = scene.light - hit.point;
    let dist = to_light.length();
    let l = to_light / dist;
    let shadow_ray = Ray {
        origin: start(l),
        dir: l,
    };
    let blocker = scene.nearest(shadow_ray).filter(|b| b.t < dist);
    if let Some(t) = tree.as_deref_mut() {
        t.push(Node {
            kind: Kind::Shadow,
            depth: depth + 1,
            ray: shadow_ray,
            hit: blocker,
            object: blocker.map_or("nothing: the light is seen", |b| {
                scene.objects[b.object].name
            }),
            terms: None,
            colour: [0.0; 3],
            unclamped: [0.0; 3],
        });
    }
    let base = match obj.material {
        Material::Diffuse(c) => c,
        Material::Checker => checker(hit.point, [0.9, 0.9, 0.85], [0.3, 0.3, 0.35]),
        Material::Mirror => [0.9, 0.9, 0.9],
        Material::Glass(_) => [1.0, 1.0, 1.0],
    };
    let lit = blocker.is_none();
    let nl = facing.dot(l).max(0.0);
    let r = 2.0 * nl * facing - l;
    let spec = if lit && nl > 0.0 {
        0.5 * r.dot(e).max(0.0).powi(30)
    } else {
        0.0
    };
    let diff = if lit { 0.85 * nl } else { 0.0 };
    let local: [f64; 3] = std::array::from_fn(|k| base[k] * (0.12 + diff) + spec);
    let terms = ([0.12, diff, spec], !lit);

    let colour = if depth >= MAX_DEPTH {
        local
    } else {
        match obj.material {
            Material::Mirror => {
                let d = reflect(e, facing);
                let c = trace(
                    scene,
                    Ray {
                        origin: start(d),
                        dir: d,
                    },
                    Kind::Reflection,
                    depth + 1,
                    offset,
                    tree,
                );
                lerp(local, c, 0.85)
            }
            Material::Glass(ior) => {
                let entering = hit.normal.dot(e) > 0.0;
                let (n1, n2) = if entering { (1.0, ior) } else { (ior, 1.0) };
                match refract(e, facing, n1, n2, &mut ()) {
                    Ok(b) => {
                        let kind = if b.reflected {
                            Kind::Reflection
                        } else {
                            Kind::Refraction
                        };
                        let c = trace(
                            scene,
                            Ray {
                                origin: start(b.direction),
                                dir: b.direction,
                            },
                            kind,
                            depth + 1,
                            offset,
                            tree,
                        );
                        lerp(local.map(|v| v * 0.3), c, 0.9)
                    }
                    Err(_) => local,
                }
            }
            _ => local,
        }
    };
    let unclamped = colour;
    let colour = colour.map(|v| v.clamp(0.0, 1.0));
    if let (Some(t), Some(k)) = (tree.as_deref_mut(), index) {
        let node = &mut t[k];
        node.hit = Some(hit);
        node.object = obj.name;
        node.terms = Some(terms);
        node.colour = colour;
        node.unclamped = unclamped;
    }
    colour
}

/// A whole `w × h` image, one ray tree per pixel (untraced), rows from the bottom: the work
/// the lesson does for its picture, and what the speed figures measure.
pub fn render_frame(scene: &Scene, cam: &Camera, w: i64, h: i64, offset: bool) -> Vec<[f64; 3]> {
    let mut out = Vec::with_capacity((w.max(0) * h.max(0)) as usize);
    for py in 0..h {
        for px in 0..w {
            let ray = cam.ray_through(px as f64, py as f64, w, h);
            out.push(trace(scene, ray, Kind::Primary, 0, offset, &mut None));
        }
    }
    out
}

/// The camera the demo scene is seen through.
pub fn demo_camera() -> Camera {
    Camera::looking_at(
        DVec3::new(0.0, 1.6, -5.0),
        DVec3::new(0.0, 0.8, 1.5),
        DVec3::Y,
        30_f64.to_radians(),
    )
}

/// The demo scene: a checkered ground, a mirror sphere, a glass sphere, a matte sphere, a box
/// and a triangle, lit from above on the left.
pub fn demo_scene() -> Scene {
    Scene {
        objects: vec![
            Object {
                name: "ground",
                shape: Shape::Plane {
                    p: DVec3::ZERO,
                    n: DVec3::Y,
                },
                material: Material::Checker,
            },
            Object {
                name: "mirror sphere",
                shape: Shape::Sphere {
                    c: DVec3::new(-1.4, 1.0, 2.0),
                    r: 1.0,
                },
                material: Material::Mirror,
            },
            Object {
                name: "glass sphere",
                shape: Shape::Sphere {
                    c: DVec3::new(0.9, 0.8, 0.2),
                    r: 0.8,
                },
                material: Material::Glass(1.5),
            },
            Object {
                name: "matte sphere",
                shape: Shape::Sphere {
                    c: DVec3::new(2.2, 0.6, 2.8),
                    r: 0.6,
                },
                material: Material::Diffuse([0.85, 0.3, 0.2]),
            },
            Object {
                name: "box",
                shape: Shape::Box {
                    min: DVec3::new(-3.2, 0.0, 0.0),
                    max: DVec3::new(-2.4, 0.8, 0.8),
                },
                material: Material::Diffuse([0.3, 0.55, 0.85]),
            },
            Object {
                name: "triangle",
                shape: Shape::Triangle {
                    p: [
                        DVec3::new(0.0, 0.0, 4.0),
                        DVec3::new(1.6, 0.0, 4.5),
                        DVec3::new(0.6, 2.2, 4.2),
                    ],
                },
                material: Material::Diffuse([0.4, 0.75, 0.35]),
            },
        ],
        light: DVec3::new(-3.0, 6.0, -2.0),
        sky: [0.65, 0.8, 1.0],
    }
}

/// A wall of the room: a thin box whose inner face is at the room's side.
fn slab(name: &'static str, min: [f64; 3], max: [f64; 3], rgb: [f64; 3]) -> Object {
    Object {
        name,
        shape: Shape::Box {
            min: DVec3::from_array(min),
            max: DVec3::from_array(max),
        },
        material: Material::Diffuse(rgb),
    }
}

/// The camera the room is seen through: from outside its open front.
pub fn room_camera() -> Camera {
    Camera::looking_at(
        DVec3::new(0.0, 2.0, -4.2),
        DVec3::new(0.0, 2.0, 2.0),
        DVec3::Y,
        26_f64.to_radians(),
    )
}

/// The room: a box 4 wide, 4 high and 4 deep, open at the front (z = 0), with a red left
/// wall (x = 2) and a green right wall (x = −2) as the camera sees them, white floor, ceiling and back, a tall white block and a pale
/// sphere, lit by a point light under a black lamp shade. The shade keeps direct light off
/// the ceiling: seen by direct light only the ceiling is black, so the room shows what light
/// bouncing off the floor and walls adds (§2.6.4).
pub fn room_scene() -> Scene {
    let white = [0.75, 0.75, 0.72];
    Scene {
        objects: vec![
            slab("floor", [-2.1, -0.1, 0.0], [2.1, 0.0, 4.1], white),
            slab("ceiling", [-2.1, 4.0, 0.0], [2.1, 4.1, 4.1], white),
            slab("back wall", [-2.1, 0.0, 4.0], [2.1, 4.0, 4.1], white),
            // x runs to the left in the image (the camera looks along +z, y up).
            slab(
                "left wall",
                [2.0, 0.0, 0.0],
                [2.1, 4.0, 4.0],
                [0.75, 0.15, 0.12],
            ),
            slab(
                "right wall",
                [-2.1, 0.0, 0.0],
                [-2.0, 4.0, 4.0],
                [0.15, 0.6, 0.15],
            ),
            slab("block", [-1.3, 0.0, 2.0], [-0.3, 2.2, 3.0], white),
            Object {
                name: "sphere",
                shape: Shape::Sphere {
                    c: DVec3::new(0.9, 0.8, 1.5),
                    r: 0.8,
                },
                material: Material::Diffuse([0.8, 0.78, 0.6]),
            },
            slab("lamp shade", [-0.5, 3.5, 1.5], [0.5, 3.55, 2.5], [0.0; 3]),
        ],
        light: DVec3::new(0.0, 3.4, 2.0),
        sky: [0.0; 3],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_mirror_sends_its_ray_back_at_equal_angles() {
        let scene = demo_scene();
        let ray = Ray {
            origin: DVec3::new(-1.4, 1.0, -3.0),
            dir: DVec3::Z,
        };
        let mut nodes = Vec::new();
        trace(&scene, ray, Kind::Primary, 0, true, &mut Some(&mut nodes));
        assert_eq!(nodes[0].object, "mirror sphere");
        let refl = nodes
            .iter()
            .find(|n| n.kind == Kind::Reflection)
            .expect("a reflection");
        assert!(
            (refl.ray.dir - (-DVec3::Z)).length() < 1e-9,
            "{:?}",
            refl.ray.dir
        );
    }

    #[test]
    fn the_offset_removes_self_shadowing() {
        // Rays from the eye at the matte sphere's lit side: with the offset every shadow ray
        // sees the light; without it, round-off makes some hit their own sphere at t ≈ 0.
        let scene = demo_scene();
        let target = DVec3::new(2.2, 0.6, 2.8);
        let eye = DVec3::new(2.2, 1.0, -2.0); // nothing between it and the sphere
        let mut acne = 0;
        for k in 0..400 {
            let jitter = DVec3::new(
                (f64::from(k) * 0.618).fract() - 0.5,
                (f64::from(k) * 0.414).fract() * 0.5,
                0.0,
            ) * 0.6;
            let ray = Ray {
                origin: eye,
                dir: (target + jitter - eye).normalize(),
            };
            let mut on = Vec::new();
            trace(&scene, ray, Kind::Primary, 0, true, &mut Some(&mut on));
            if on[0].object != "matte sphere" || on[0].terms.is_some_and(|(t, _)| t[1] == 0.0) {
                continue; // missed, or the light is behind this point anyway
            }
            assert!(on[1].hit.is_none(), "with the offset the light is seen");
            let mut off = Vec::new();
            trace(&scene, ray, Kind::Primary, 0, false, &mut Some(&mut off));
            acne += usize::from(off[1].hit.is_some());
        }
        assert!(acne > 0, "no acne at all without the offset");
    }
}
