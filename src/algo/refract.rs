//! Refraction by Snell's law, §2.6.3, corrected (ERRATA 41), with the booklet's listing kept
//! beside it for comparison.
//!
//! `e` is the unit vector from the surface toward where the ray came from (toward the eye for a
//! primary ray), `n` the unit surface normal, and the ray passes from a medium of index `n1`
//! into one of index `n2`.
//!
//! Corrected listing:
//! 1. `a ⇐ e·n`; if `a < 0` the ray is leaving through the back of the surface, so `n ⇐ −n`
//!    and `a ⇐ −a` (`n1` stays the medium the ray is in).
//! 2. `b ⇐ (n1/n2)·√(1 − a²)`, the sine of the transmitted angle (the booklet drops the square).
//! 3. If `b ≥ 1`: total internal *reflection* (the booklet says refraction): return
//!    `2(n·e)n − e`.
//! 4. `c ⇐ √(1 − (n1/n2)²(1 − a²))`, its cosine (the square again).
//! 5. `T ⇐ (n1/n2)(−e + a·n) − c·n` (the booklet prints `−a·n`), a unit vector.

use glam::DVec3;

use crate::trace::{Recorder, Value, Vars};

/// What refraction gives: the outgoing unit direction, and whether it is a reflection.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bent {
    /// The transmitted (or, under total internal reflection, reflected) unit direction.
    pub direction: DVec3,
    /// True under total internal reflection.
    pub reflected: bool,
}

/// The mirror direction of `e` about `n`: `2(n·e)n − e`.
pub fn reflect(e: DVec3, n: DVec3) -> DVec3 {
    2.0 * n.dot(e) * n - e
}

/// The booklet's listing as printed (square roots of `1 − a`, `−a·n`), for comparison only.
pub fn booklet_refract(e: DVec3, n: DVec3, n1: f64, n2: f64) -> Option<DVec3> {
    let a = e.dot(n);
    let r = n1 / n2;
    let b = r * (1.0 - a).max(0.0).sqrt();
    if b >= 1.0 {
        return None;
    }
    let c = (1.0 - r * r * (1.0 - a)).max(0.0).sqrt();
    Some(r * (-e - a * n) - c * n)
}

/// Refracts by Snell's law; `Err` when the inputs are not usable (zero or non-finite vectors,
/// indices not positive).
pub fn refract<R: Recorder>(
    e: DVec3,
    n: DVec3,
    n1: f64,
    n2: f64,
    rec: &mut R,
) -> Result<Bent, &'static str> {
    refract_read(e, n, n1, n2, super::Reading::Corrected, rec)
}

/// [`refract`] as `reading` has it: [`super::Reading::Printed`] runs lines 2, 5 and 6 as
/// printed (ERRATA 41 b–d: `√(1 − a)` for `√(1 − a²)` twice, and `−a·n` for `+a·n`). The
/// flip of `n` for a ray leaving the surface (41 f) is kept, so both readings start alike.
pub fn refract_read<R: Recorder>(
    e: DVec3,
    n: DVec3,
    n1: f64,
    n2: f64,
    reading: super::Reading,
    rec: &mut R,
) -> Result<Bent, &'static str> {
    let printed = reading == super::Reading::Printed;
    let mut v = Vars::new(rec);
    v.add("e", || Value::dvec3(e));
    v.add("n", || Value::dvec3(n));
    v.add("n1", || Value::Num(n1));
    v.add("n2", || Value::Num(n2));
    let problem = if !(e.is_finite() && n.is_finite() && n1.is_finite() && n2.is_finite()) {
        Some("the inputs must be finite")
    } else if e.length_squared() == 0.0 || n.length_squared() == 0.0 {
        Some("e and n must not be zero")
    } else if n1 <= 0.0 || n2 <= 0.0 {
        Some("indices of refraction must be positive")
    } else {
        None
    };
    if let Some(why) = problem {
        v.add("result", || Value::Text(why));
        rec.step(1, || v.get());
        return Err(why);
    }
    // Unit lengths are assumed by the formulas; normalise what was given.
    let e = e.normalize();
    let mut n = n.normalize();
    let mut a = e.dot(n);
    v.add("a = e·n", || Value::Num(a));
    rec.step(1, || v.get());
    let exiting = a < 0.0;
    v.add("leaving (a < 0)", || Value::Bool(exiting));
    if exiting {
        n = -n;
        a = -a;
        v.add("n (flipped)", || Value::dvec3(n));
        v.add("a (flipped)", || Value::Num(a));
    }
    rec.step(2, || v.get());
    let r = n1 / n2;
    let sin1 = (1.0 - a * a).max(0.0).sqrt();
    let b = if printed {
        r * (1.0 - a).max(0.0).sqrt()
    } else {
        r * sin1
    };
    v.add("sin θ1 = √(1 − a²)", || Value::Num(sin1));
    v.add("b = sin θ2", || Value::Num(b));
    rec.step(3, || v.get());
    let tir = b >= 1.0;
    v.add("b ≥ 1", || Value::Bool(tir));
    rec.step(4, || v.get());
    if tir {
        let d = reflect(e, n);
        v.add("reflected", || Value::dvec3(d));
        rec.step(5, || v.get());
        return Ok(Bent {
            direction: d,
            reflected: true,
        });
    }
    let c = if printed {
        (1.0 - r * r * (1.0 - a)).max(0.0).sqrt()
    } else {
        (1.0 - r * r * (1.0 - a * a)).max(0.0).sqrt()
    };
    v.add("c = cos θ2", || Value::Num(c));
    rec.step(6, || v.get());
    let t = if printed {
        r * (-e - a * n) - c * n
    } else {
        r * (-e + a * n) - c * n
    };
    v.add("T", || Value::dvec3(t));
    v.add("‖T‖", || Value::Num(t.length()));
    v.add("n1 sin θ1", || Value::Num(n1 * sin1));
    v.add("n2 sin θ2", || Value::Num(n2 * b));
    if !printed {
        if let Some(bt) = booklet_refract(e, n, n1, n2) {
            v.add("booklet's T", || Value::dvec3(bt));
            v.add("‖booklet's T‖", || Value::Num(bt.length()));
        }
    }
    rec.step(7, || v.get());
    Ok(Bent {
        direction: t,
        reflected: false,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_erratas_examples() {
        // 30° from the normal, air into glass (1.5): Snell's sin θ2 = 0.5 / 1.5.
        let e = DVec3::new(0.5, 3.0_f64.sqrt() / 2.0, 0.0);
        let b = refract(e, DVec3::Y, 1.0, 1.5, &mut ()).expect("refracts");
        assert!(!b.reflected);
        assert!((b.direction.length() - 1.0).abs() < 1e-12);
        assert!((b.direction.x.abs() - 1.0 / 3.0).abs() < 1e-12);
        // The printed listing gives ‖T‖ ≈ 2.15 and sin θ2 ≈ 0.155 there.
        let printed = booklet_refract(e, DVec3::Y, 1.0, 1.5).expect("printed");
        assert!((printed.length() - 2.15).abs() < 0.01);
        assert!((printed.x.abs() / printed.length() - 0.155).abs() < 0.001);
        // 50° glass into air: past the critical angle (41.8°), total internal reflection.
        let (s, c) = 50.0_f64.to_radians().sin_cos();
        let e = DVec3::new(s, c, 0.0);
        let b = refract(e, DVec3::Y, 1.5, 1.0, &mut ()).expect("reflects");
        assert!(b.reflected);
        assert!((b.direction - DVec3::new(-s, c, 0.0)).length() < 1e-12);
    }
}
