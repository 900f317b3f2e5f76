//! Ray–plane, ray–sphere and ray–box intersection, §2.3, each recording its steps.
//!
//! A ray is `ro + t·rd` for `t ≥ 0`; `rd` need not have unit length, and every `t` here is in
//! units of `rd` (so a hit is at `ro + t·rd` whatever `‖rd‖` is).
//!
//! Corrections (ERRATA 25–27):
//! - Plane: `t = (p − ro)·n ÷ (rd·n)`; `rd·n = 0` (parallel) and `t < 0` (behind the origin)
//!   are misses, named as such.
//! - Sphere (Algorithm 2.1): the closest approach is at `tc = (c − ro)·rd ÷ ‖rd‖²`; the booklet
//!   divides by `‖rd‖`, which is right only for unit directions. `toffset = √(r² − d²) ÷ ‖rd‖`
//!   is right as printed. From inside the sphere the hit is the exit, `tc + toffset`.
//! - Box: each slab's interval is `[min(t₁, t₂), max(t₁, t₂)]` (the printed `[t_a, t_A]` is
//!   empty for a negative direction); a zero direction component makes the slab `(−∞, ∞)` when
//!   the origin lies between its planes and a miss otherwise (never `0·∞`). The hit is the
//!   start of `[0, ∞) ∩` all three slabs, so a ray starting inside hits at `t = 0`.

use glam::DVec3;

use crate::trace::{Recorder, Value, Var, Vars};

/// A ray: origin and direction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ray {
    /// The origin `ro`.
    pub origin: DVec3,
    /// The direction `rd` (any length but zero).
    pub dir: DVec3,
}

impl Ray {
    /// The point at parameter `t`.
    pub fn at(&self, t: f64) -> DVec3 {
        self.origin + t * self.dir
    }

    fn problem(&self) -> Option<&'static str> {
        if !(self.origin.is_finite() && self.dir.is_finite()) {
            Some("the ray is not finite: no intersection")
        } else if self.dir.length_squared() == 0.0 {
            Some("rd = 0: a ray needs a direction")
        } else {
            None
        }
    }
}

/// Why a ray missed, or `None` when it hit.
pub type Outcome = Result<f64, &'static str>;

/// Ends a test that misses at listing `line`: the step says `why`, which is given back.
fn miss<R: Recorder>(v: &mut Vars, rec: &mut R, line: u32, why: &'static str) -> &'static str {
    v.add("result", || Value::Text(why));
    rec.step(line, || v.get());
    why
}

/// Starts an intersection test: the variables `ro`, `rd` and the target's `inputs`; or, when
/// the ray cannot be used or the target is `unusable` (the ray is checked first), the miss
/// at line 1 that says why.
#[inline]
fn start<R: Recorder>(
    ray: Ray,
    inputs: impl FnOnce() -> [Var; 2],
    unusable: Option<&'static str>,
    rec: &mut R,
) -> Result<Vars, &'static str> {
    let mut v = Vars::new(rec);
    v.add("ro", || Value::dvec3(ray.origin));
    v.add("rd", || Value::dvec3(ray.dir));
    if v.kept() {
        for (name, value) in inputs() {
            v.add(name, || value);
        }
    }
    match ray.problem().or(unusable) {
        Some(why) => Err(miss(&mut v, rec, 1, why)),
        None => Ok(v),
    }
}

/// Ray–plane intersection with the plane through `p` with normal `n`.
pub fn ray_plane<R: Recorder>(ray: Ray, p: DVec3, n: DVec3, rec: &mut R) -> Outcome {
    let unusable = !(p.is_finite() && n.is_finite()) || n.length_squared() == 0.0;
    let mut v = start(
        ray,
        || [("p", Value::dvec3(p)), ("n", Value::dvec3(n))],
        unusable.then_some("the plane needs a finite point and a non-zero normal"),
        rec,
    )?;
    let len = n.length();
    let denom = ray.dir.dot(n);
    let num = (p - ray.origin).dot(n);
    v.add("rd·n", || Value::Num(denom));
    v.add("dist", || Value::Num(-num / len));
    v.add("speed", || Value::Num(denom / len));
    rec.step(1, || v.get());
    let parallel = denom == 0.0;
    v.add("rd·n = 0", || Value::Bool(parallel));
    rec.step(2, || v.get());
    if parallel {
        let why = if num == 0.0 {
            "parallel, in the plane: every t touches it, no single hit"
        } else {
            "parallel: the ray never meets the plane"
        };
        return Err(miss(&mut v, rec, 3, why));
    }
    v.add("(p − ro)·n", || Value::Num(num));
    let t = num / denom;
    v.add("t", || Value::Num(t));
    rec.step(4, || v.get());
    let behind = t < 0.0;
    v.add("t < 0", || Value::Bool(behind));
    rec.step(5, || v.get());
    if behind {
        let why = "behind the origin: the line meets the plane at t < 0";
        return Err(miss(&mut v, rec, 6, why));
    }
    v.add("hit", || Value::dvec3(ray.at(t)));
    rec.step(7, || v.get());
    Ok(t)
}

/// Ray–sphere intersection, Algorithm 2.1 corrected.
pub fn ray_sphere<R: Recorder>(ray: Ray, c: DVec3, r: f64, rec: &mut R) -> Outcome {
    ray_sphere_read(ray, c, r, super::Reading::Corrected, rec)
}

/// [`ray_sphere`] as `reading` has it: [`super::Reading::Printed`] divides `tc` by `‖rd‖`
/// instead of `‖rd‖²` (ERRATA 26), so unless `rd` is a unit vector the closest point, and
/// with it the hit, is wrong.
pub fn ray_sphere_read<R: Recorder>(
    ray: Ray,
    c: DVec3,
    r: f64,
    reading: super::Reading,
    rec: &mut R,
) -> Outcome {
    let unusable = !(c.is_finite() && r.is_finite() && r >= 0.0);
    let mut v = start(
        ray,
        || [("c", Value::dvec3(c)), ("r", Value::Num(r))],
        unusable.then_some("the sphere needs a finite centre and a radius ≥ 0"),
        rec,
    )?;
    let oc = c - ray.origin;
    let inside = oc.length_squared() < r * r;
    v.add("‖c − ro‖²", || Value::Num(oc.length_squared()));
    v.add("inside", || Value::Bool(inside));
    rec.step(1, || v.get());
    let len2 = ray.dir.length_squared();
    let tc = match reading {
        super::Reading::Corrected => oc.dot(ray.dir) / len2,
        super::Reading::Printed => oc.dot(ray.dir) / len2.sqrt(),
    };
    v.add("tc", || Value::Num(tc));
    match reading {
        super::Reading::Corrected => v.add("booklet's tc, ÷ ‖rd‖", || {
            Value::Num(oc.dot(ray.dir) / len2.sqrt())
        }),
        super::Reading::Printed => v.add("corrected tc, ÷ ‖rd‖²", || {
            Value::Num(oc.dot(ray.dir) / len2)
        }),
    }
    rec.step(2, || v.get());
    let behind = !inside && tc < 0.0;
    v.add("not inside and tc < 0", || Value::Bool(behind));
    rec.step(3, || v.get());
    if behind {
        let why = "the sphere is behind the origin";
        return Err(miss(&mut v, rec, 4, why));
    }
    let closest = ray.at(tc);
    let d2 = (closest - c).length_squared();
    v.add("closest point", || Value::dvec3(closest));
    v.add("d²", || Value::Num(d2));
    rec.step(5, || v.get());
    let wide = !inside && d2 > r * r;
    v.add("not inside and d² > r²", || Value::Bool(wide));
    rec.step(6, || v.get());
    if wide {
        let why = "the ray passes the sphere by: d² > r²";
        return Err(miss(&mut v, rec, 7, why));
    }
    // Inside, d² ≤ r² holds in exact arithmetic; round-off can push it a hair over.
    let toffset = (r * r - d2).max(0.0).sqrt() / len2.sqrt();
    v.add("toffset", || Value::Num(toffset));
    rec.step(8, || v.get());
    rec.step(9, || v.get());
    let (t, line) = if inside {
        (tc + toffset, 10)
    } else {
        (tc - toffset, 12)
    };
    if !inside {
        rec.step(11, || v.get());
    }
    v.add("t", || Value::Num(t));
    v.add("hit", || Value::dvec3(ray.at(t)));
    rec.step(line, || v.get());
    Ok(t)
}

/// One slab's interval along the ray as the booklet prints it, `[t_{x=a}, t_{x=A}]` in that
/// order (ERRATA 27): empty whenever the ray runs toward −x. Parallel rays as [`slab`].
pub fn slab_as_printed(o: f64, d: f64, lo: f64, hi: f64) -> Result<(f64, f64), &'static str> {
    if d == 0.0 {
        slab(o, d, lo, hi)
    } else {
        Ok(((lo - o) / d, (hi - o) / d))
    }
}

/// One slab's interval along the ray, or why the ray misses that slab.
pub fn slab(o: f64, d: f64, lo: f64, hi: f64) -> Result<(f64, f64), &'static str> {
    if d == 0.0 {
        if lo <= o && o <= hi {
            Ok((f64::NEG_INFINITY, f64::INFINITY))
        } else {
            Err("parallel to a slab and outside it")
        }
    } else {
        let (t1, t2) = ((lo - o) / d, (hi - o) / d);
        Ok((t1.min(t2), t1.max(t2)))
    }
}

const SLAB_NAMES: [&str; 3] = ["x slab", "y slab", "z slab"];
const AXIS_NAMES: [&str; 3] = ["x", "y", "z"];

/// Ray–box intersection with the axis-aligned box `[min, max]`, slab by slab.
pub fn ray_aabb<R: Recorder>(ray: Ray, min: DVec3, max: DVec3, rec: &mut R) -> Outcome {
    ray_aabb_read(ray, min, max, super::Reading::Corrected, rec)
}

/// [`ray_aabb`] as `reading` has it: [`super::Reading::Printed`] takes each slab's interval
/// in the printed order ([`slab_as_printed`]).
pub fn ray_aabb_read<R: Recorder>(
    ray: Ray,
    min: DVec3,
    max: DVec3,
    reading: super::Reading,
    rec: &mut R,
) -> Outcome {
    let unusable = !(min.is_finite() && max.is_finite()) || min.cmpgt(max).any();
    let v = start(
        ray,
        || [("min", Value::dvec3(min)), ("max", Value::dvec3(max))],
        unusable.then_some("the box needs finite corners with min ≤ max on every axis"),
        rec,
    )?;
    let (mut lo, mut hi) = (0.0_f64, f64::INFINITY);
    let interval = |lo: f64, hi: f64| Value::Numbers(vec![lo, hi]);
    rec.step(1, || {
        let mut base = v.get();
        base.push(("interval", interval(lo, hi)));
        base
    });
    let mut slabs: Vec<Var> = Vec::new();
    for k in 0..3 {
        let current = |slabs: &[Var], lo: f64, hi: f64, extra: &[Var]| {
            let mut out = v.get();
            out.push(("axis", Value::Text(AXIS_NAMES[k])));
            out.extend(slabs.iter().cloned());
            out.push(("interval", interval(lo, hi)));
            out.extend(extra.iter().cloned());
            out
        };
        rec.step(2, || current(&slabs, lo, hi, &[]));
        let (o, d, a, b) = (ray.origin[k], ray.dir[k], min[k], max[k]);
        let s = match reading {
            super::Reading::Corrected => slab(o, d, a, b),
            super::Reading::Printed => slab_as_printed(o, d, a, b),
        };
        match s {
            Ok((s0, s1)) => {
                if v.kept() {
                    slabs.push((SLAB_NAMES[k], interval(s0, s1)));
                }
                let line = if d == 0.0 { 3 } else { 4 };
                rec.step(line, || current(&slabs, lo, hi, &[]));
                lo = lo.max(s0);
                hi = hi.min(s1);
                rec.step(5, || current(&slabs, lo, hi, &[]));
                let empty = lo > hi;
                rec.step(6, || {
                    current(&slabs, lo, hi, &[("interval empty", Value::Bool(empty))])
                });
                if empty {
                    let why = "the slabs' intervals do not overlap beyond t = 0";
                    rec.step(6, || {
                        current(&slabs, lo, hi, &[("result", Value::Text(why))])
                    });
                    return Err(why);
                }
            }
            Err(why) => {
                rec.step(3, || {
                    current(&slabs, lo, hi, &[("result", Value::Text(why))])
                });
                return Err(why);
            }
        }
    }
    let hit = ray.at(lo);
    rec.step(7, || {
        let mut out = v.get();
        out.extend(slabs.iter().cloned());
        out.push(("interval", interval(lo, hi)));
        out.push(("t", Value::Num(lo)));
        out.push(("hit", Value::dvec3(hit)));
        out
    });
    Ok(lo)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ray(o: [f64; 3], d: [f64; 3]) -> Ray {
        Ray {
            origin: DVec3::from_array(o),
            dir: DVec3::from_array(d),
        }
    }

    #[test]
    fn the_erratas_sphere_example() {
        let unit = |o, d| ray_sphere(ray(o, d), DVec3::ZERO, 1.0, &mut ());
        // ro = (0, 0, −5), rd = (0, 0, 2), the unit sphere: t = 2 (the printed tc misses).
        assert_eq!(unit([0.0, 0.0, -5.0], [0.0, 0.0, 2.0]), Ok(2.0));
        // From the centre, the exit at t = r / ‖rd‖.
        let t = ray_sphere(ray([0.0; 3], [0.0, 4.0, 0.0]), DVec3::ZERO, 2.0, &mut ());
        assert_eq!(t, Ok(0.5));
        // Tangent: one touching point.
        assert_eq!(unit([-3.0, 1.0, 0.0], [1.0, 0.0, 0.0]), Ok(3.0));
        // Passing by, and behind the origin.
        assert!(unit([-3.0, 1.5, 0.0], [1.0, 0.0, 0.0]).is_err());
        assert!(unit([3.0, 0.0, 0.0], [1.0, 0.0, 0.0]).is_err());
    }

    #[test]
    fn planes_by_hand() {
        // From (0, 4) toward the plane y = 0: straight down, parallel to it, away from it.
        let toward = |d| ray_plane(ray([0.0, 4.0, 0.0], d), DVec3::ZERO, DVec3::Y, &mut ());
        assert_eq!(toward([0.0, -2.0, 0.0]), Ok(2.0));
        assert!(toward([1.0, 0.0, 0.0]).is_err());
        assert!(toward([0.0, 1.0, 0.0]).is_err());
    }

    #[test]
    fn boxes_by_hand() {
        let (lo, hi) = (DVec3::splat(-1.0), DVec3::splat(1.0));
        assert_eq!(
            ray_aabb(ray([-3.0, 0.0, 0.0], [2.0, 0.0, 0.0]), lo, hi, &mut ()),
            Ok(1.0)
        );
        // A negative direction: the printed interval would be empty.
        assert_eq!(
            ray_aabb(ray([3.0, 0.5, 0.0], [-1.0, 0.0, 0.0]), lo, hi, &mut ()),
            Ok(2.0)
        );
        // Inside: t = 0.
        assert_eq!(
            ray_aabb(ray([0.0; 3], [0.0, 0.0, 1.0]), lo, hi, &mut ()),
            Ok(0.0)
        );
        // Parallel to the y slab and outside it.
        assert!(ray_aabb(ray([-3.0, 2.0, 0.0], [1.0, 0.0, 0.0]), lo, hi, &mut ()).is_err());
    }
}
