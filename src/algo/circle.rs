//! The midpoint circle algorithm, §1.6.6, Algorithm 1.3: integer-only, one octant, mirrored.
//!
//! The walk covers the octant `0 ≤ y ≤ −x` (from 180° up to 135°), starting at `(−r, 0)`. Each
//! row steps `y` by one and keeps `P`, the circle's implicit function `x² + y² − r²`, up to date
//! by forward differences; when `P > 0` the point is outside and `x` moves one step inward.
//! Every point is plotted with its seven mirror images.
//!
//! Two variants, both corrected from the booklet:
//! - [`Variant::Interior`]: `P` is evaluated at the pixel itself, so the plotted pixels are the
//!   outermost ones inside the circle (the interior border).
//! - [`Variant::Midpoint`]: `P` is evaluated at the midpoint `(x + ½, y)` between the pixel and
//!   the next one inward, scaled by 4 to stay integral, so each row gets the pixel nearest the
//!   circle. The booklet's initial values for it are wrong (ERRATA 19): the right ones are
//!   `P = 1 − 4r`, `Px = 8 − 8r`, `Py = 4`, `Pxx = Pyy = 8`.
//! - In both, the loop runs `while y ≤ −x`; the booklet's `y < −x` never plots the diagonal
//!   pixel and draws nothing for `r = 0` (ERRATA 18).
//!
//! Pixels on the axes and the diagonals are their own mirror images, so they are written two
//! to four times, as the listing says; the trace keeps every write.
//!
//! ```text
//! r = 3, midpoint (nearest pixel per row)   r = 3, interior border
//!    3  . . # # # . .                          . . . # . . .
//!    2  . # . . . # .                          . # # . # # .
//!    1  # . . . . . #                          . # . . . # .
//!    0  # . . o . . #      o: the centre       # . . o . . #
//!   −1  # . . . . . #                          . # . . . # .
//!   −2  . # . . . # .                          . # # . # # .
//!   −3  . . # # # . .                          . . . # . . .
//! ```

use super::Screen;
use crate::trace::{Fragment, PushSome, Recorder, Value, Var};

/// Which decision variable the walk keeps.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variant {
    /// `P` at the pixel: plots the interior border.
    Interior,
    /// `4P` at the inward midpoint: plots the pixel nearest the circle in each row.
    Midpoint,
}

impl Variant {
    /// The variant's name, as in `--set variant=…`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Interior => "interior",
            Self::Midpoint => "midpoint",
        }
    }
}

pub use super::Reading;

/// The largest radius the walk accepts: it bounds the loop (about `r / √2` rows).
pub const MAX_RADIUS: i64 = 4096;

/// The colour of each octant's mirror image, in the order the listing plots them (Okabe–Ito).
pub const OCTANT_RGB: [[f64; 3]; 8] = super::okabe_ito::ALL;

/// The eight mirror images of `(x, y)` relative to the centre, in plotting order:
/// `(x, y), (−x, y), (x, −y), (−x, −y), (y, x), (−y, x), (y, −x), (−y, −x)`.
pub fn mirrors(x: i64, y: i64) -> [(i64, i64); 8] {
    [
        (x, y),
        (-x, y),
        (x, -y),
        (-x, -y),
        (y, x),
        (-y, x),
        (y, -x),
        (-y, -x),
    ]
}

/// The mirror images of `(x, y)` as pixels around `centre`. Saturating: a centre far off the
/// screen (any i64) must not overflow; its pixels are skipped as off the screen either way.
fn points(x: i64, y: i64, centre: (i64, i64)) -> [(i64, i64); 8] {
    mirrors(x, y).map(|(dx, dy)| (centre.0.saturating_add(dx), centre.1.saturating_add(dy)))
}

/// Pixel `(x, y)` in the colour of octant `k`, opaque.
#[inline]
fn octant_fragment(k: usize, x: i64, y: i64) -> Fragment {
    let [r, g, b] = OCTANT_RGB[k];
    Fragment {
        x,
        y,
        rgba: [r, g, b, 1.0],
    }
}

#[derive(Default)]
struct State {
    xy: Option<(i64, i64)>,
    p: Option<i64>,
    pxy: Option<(i64, i64)>,
    second: Option<(i64, i64, i64)>,
    looping: Option<(bool, &'static str)>,
    outside: Option<bool>,
    plotted: Option<Vec<(i64, i64)>>,
}

impl State {
    fn vars(&self) -> Vec<Var> {
        let mut v = Vec::with_capacity(11);
        if let Some((x, y)) = self.xy {
            v.push(("x", Value::Int(x)));
            v.push(("y", Value::Int(y)));
        }
        v.push_some("P", self.p, Value::Int);
        if let Some((px, py)) = self.pxy {
            v.push(("Px", Value::Int(px)));
            v.push(("Py", Value::Int(py)));
        }
        if let Some((pxx, pxy, pyy)) = self.second {
            v.push(("Pxx", Value::Int(pxx)));
            v.push(("Pxy", Value::Int(pxy)));
            v.push(("Pyy", Value::Int(pyy)));
        }
        if let Some((b, name)) = self.looping {
            v.push((name, Value::Bool(b)));
        }
        v.push_some("P > 0", self.outside, Value::Bool);
        v.push_some("pixels", self.plotted.as_ref(), |px| {
            Value::Pixels(px.clone())
        });
        v
    }
}

/// Walks the circle of radius `r` (clamped to `0..=MAX_RADIUS`) around the pixel `centre`,
/// writing each octant's pixels in its colour; pixels off the screen are skipped.
pub fn circle<R: Recorder>(
    r: i64,
    centre: (i64, i64),
    variant: Variant,
    screen: Screen,
    rec: &mut R,
) {
    circle_read(r, centre, variant, Reading::Corrected, screen, rec);
}

/// [`circle`], following the listing as `reading` has it: [`Reading::Printed`] runs the
/// booklet's errors (it still ends, since `y` grows every row).
pub fn circle_read<R: Recorder>(
    r: i64,
    centre: (i64, i64),
    variant: Variant,
    reading: Reading,
    screen: Screen,
    rec: &mut R,
) {
    let r = r.clamp(0, MAX_RADIUS);
    let mut st = State::default();
    let (mut x, mut y) = (-r, 0_i64);
    st.xy = Some((x, y));
    rec.step(1, || st.vars());
    let (mut p, mut px, mut py, pxx, pxy, pyy) = match (variant, reading) {
        (Variant::Interior, _) => (0, 1 - 2 * r, 1, 2, 0, 2),
        (Variant::Midpoint, Reading::Corrected) => (1 - 4 * r, 8 - 8 * r, 4, 8, 0, 8),
        (Variant::Midpoint, Reading::Printed) => (-r - 1, -8 * r, 4, 8, 0, 8),
    };
    st.p = Some(p);
    rec.step(2, || st.vars());
    st.pxy = Some((px, py));
    rec.step(3, || st.vars());
    st.second = Some((pxx, pxy, pyy));
    rec.step(4, || st.vars());
    let condition = match reading {
        Reading::Corrected => "y ≤ −x",
        Reading::Printed => "y < −x",
    };
    // Every mirror image lies within r of the centre: when that square is on the screen, no
    // pixel needs testing (and no sum can overflow).
    let inside = centre.0.checked_sub(r).is_some_and(|v| v >= 0)
        && centre.1.checked_sub(r).is_some_and(|v| v >= 0)
        && centre.0.checked_add(r).is_some_and(|v| v < screen.width)
        && centre.1.checked_add(r).is_some_and(|v| v < screen.height);

    loop {
        let looping = match reading {
            Reading::Corrected => y <= -x,
            Reading::Printed => y < -x,
        };
        st.looping = Some((looping, condition));
        rec.step(5, || st.vars());
        if !looping || rec.is_full() {
            break;
        }
        // The list allocates: it is built only while a step may still show it.
        if rec.keeps_steps() {
            st.plotted = Some(points(x, y, centre).to_vec());
        }
        rec.step(6, || st.vars());
        if inside {
            for (k, (dx, dy)) in mirrors(x, y).into_iter().enumerate() {
                rec.plot(octant_fragment(k, centre.0 + dx, centre.1 + dy));
            }
        } else {
            for (k, (px_x, px_y)) in points(x, y, centre).into_iter().enumerate() {
                if screen.contains(px_x, px_y) {
                    rec.plot(octant_fragment(k, px_x, px_y));
                }
            }
        }
        y += 1;
        st.xy = Some((x, y));
        rec.step(7, || st.vars());
        p += py;
        st.p = Some(p);
        rec.step(8, || st.vars());
        py += pyy;
        st.pxy = Some((px, py));
        rec.step(9, || st.vars());
        let outside = p > 0;
        st.outside = Some(outside);
        rec.step(10, || st.vars());
        if outside {
            x += 1;
            st.xy = Some((x, y));
            rec.step(11, || st.vars());
            p += px;
            st.p = Some(p);
            rec.step(12, || st.vars());
            px += pxx;
            st.pxy = Some((px, py));
            rec.step(13, || st.vars());
        }
        st.outside = None;
    }
}
