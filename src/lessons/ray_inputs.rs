//! What the ray-intersection lessons (§2.3) share: a ray's inputs, its handles and its marks,
//! drawn to scale in the cross-section z = 0 (one grid cell per world unit).

use glam::DVec3;

use super::params::parse_num;
use super::{Handle, Mark, Param, Role};
use crate::algo::rays::Ray;
use crate::trace::{Step, Value};

/// The largest coordinate an input may have.
pub const LIMIT: f64 = 1e6;

/// Three number inputs named `names` holding `v`, each in ±[`LIMIT`], meaning `docs`.
pub fn vec3_params(names: [&'static str; 3], v: DVec3, docs: [&'static str; 3]) -> [Param; 3] {
    std::array::from_fn(|k| Param::num(names[k], v[k], "-1e6..1e6", docs[k]))
}

/// What the ray's origin inputs (`ox oy oz`) mean.
pub const RAY_ORIGIN_DOCS: [&str; 3] = [
    "x of the ray's origin ro",
    "y of the ray's origin ro",
    "z of the ray's origin ro",
];

/// What the ray's direction inputs (`dx dy dz`) mean.
pub const RAY_DIR_DOCS: [&str; 3] = [
    "x of the ray's direction rd (need not be unit length)",
    "y of the ray's direction rd",
    "z of the ray's direction rd",
];

/// The names of the ray's origin inputs.
pub const ORIGIN: [&str; 3] = ["ox", "oy", "oz"];
/// The names of the ray's direction inputs.
pub const DIR: [&str; 3] = ["dx", "dy", "dz"];

/// The ray's six inputs: its origin (`ox oy oz`), then its direction (`dx dy dz`).
pub fn ray_params(ray: &Ray) -> Vec<Param> {
    let mut p = Vec::from(vec3_params(ORIGIN, ray.origin, RAY_ORIGIN_DOCS));
    p.extend(vec3_params(DIR, ray.dir, RAY_DIR_DOCS));
    p
}

/// Sets the component of `v` that `name` (one of `names`) stands for; `None` when `name` is
/// none of them.
pub fn set_vec3(
    name: &str,
    text: &str,
    names: [&'static str; 3],
    v: &mut DVec3,
) -> Option<Result<(), String>> {
    let k = names.iter().position(|n| *n == name)?;
    Some(parse_num(name, text).and_then(|x| {
        if x.abs() > LIMIT {
            Err(format!("{name}: {x} is outside ±1e6"))
        } else {
            v[k] = x;
            Ok(())
        }
    }))
}

/// A dragged position in the cross-section, rounded to hundredths; its z stays.
pub fn dragged(to: [f64; 2], z: f64) -> Option<DVec3> {
    if !(to[0].is_finite() && to[1].is_finite()) {
        return None;
    }
    let r = |v: f64| ((v * 100.0).round() / 100.0).clamp(-LIMIT, LIMIT);
    Some(DVec3::new(r(to[0]), r(to[1]), z))
}

/// The ray's two handles: its origin and the tip of `rd` (one unit of t along).
pub fn ray_handles(ray: &Ray) -> [Handle; 2] {
    [
        Handle {
            name: "ro",
            at: [ray.origin.x, ray.origin.y],
            rgb: [0.9, 0.15, 0.1],
        },
        Handle {
            name: "ro + rd",
            at: [ray.origin.x + ray.dir.x, ray.origin.y + ray.dir.y],
            rgb: [0.902, 0.624, 0.0],
        },
    ]
}

/// Moves the ray's handle `index` (0 origin, 1 the tip of `rd`, which keeps `rd ≠ 0`).
pub fn drag_ray(ray: &mut Ray, index: usize, to: [f64; 2]) {
    match index {
        0 => {
            if let Some(p) = dragged(to, ray.origin.z) {
                ray.origin = p;
            }
        }
        1 => {
            if let Some(tip) = dragged(to, ray.origin.z + ray.dir.z) {
                let d = tip - ray.origin;
                if d.length_squared() > 1e-6 {
                    ray.dir = d;
                }
            }
        }
        _ => {}
    }
}

/// The ray's marks: the half-line from `ro` (dashed beyond `reach`), `rd` as an arrow.
pub fn ray_marks(ray: &Ray, reach: f64) -> Vec<Mark> {
    let o = [ray.origin.x, ray.origin.y];
    let d = [ray.dir.x, ray.dir.y];
    let len = d[0].hypot(d[1]);
    let mut marks = Vec::new();
    if len > 0.0 && len.is_finite() {
        let far = reach / len;
        marks.push(Mark::Segment {
            from: o,
            to: [o[0] + far * d[0], o[1] + far * d[1]],
            role: Role::Extension,
        });
    }
    marks.push(Mark::Arrow {
        from: o,
        to: [o[0] + d[0], o[1] + d[1]],
        label: "rd",
        role: Role::Increment,
    });
    marks
}

/// A caption for the canvas when some input leaves the plane z = 0 (`off`): the drawing is
/// then the inputs' projection onto it, and lengths with a z part are foreshortened, while
/// the variables stay exact.
pub fn off_plane_note(off: bool, height: i64) -> Option<Mark> {
    off.then(|| Mark::Label {
        at: [0.0, height as f64 - 1.0],
        text: "z ≠ 0: drawn projected onto z = 0 (lengths with a z part look shorter); \
               the variables are exact"
            .into(),
    })
}

/// The `(x, y)` of a vector variable of `step`.
pub fn xy(step: &Step, name: &str) -> Option<[f64; 2]> {
    match step.var(name)? {
        Value::Vector { values, .. } if values.len() >= 2 => Some([values[0], values[1]]),
        _ => None,
    }
}

/// A number variable of `step`.
pub fn num(step: &Step, name: &str) -> Option<f64> {
    match step.var(name)? {
        Value::Num(v) => Some(*v),
        _ => None,
    }
}

/// The `result` object of the command line: `{"t": t}` or `{"t": null}` for a miss.
pub fn t_result(outcome: Result<f64, &'static str>) -> serde_json::Value {
    match outcome {
        Ok(t) => serde_json::json!({ "t": t }),
        Err(why) => serde_json::json!({ "t": null, "miss": why }),
    }
}
