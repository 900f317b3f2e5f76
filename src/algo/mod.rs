//! The booklet's algorithms: pure Rust, no egui, one file per algorithm.
//!
//! Every algorithm is written once, generic over a [`Recorder`](crate::trace::Recorder), and
//! follows the numbering of its listing so that a recorded step names the line a student reads.
//!
//! | module | booklet | what it draws |
//! |---|---|---|
//! | [`dda_line`] | §1.4.1, Algorithm 1.1 | one pixel per column (or row) nearest the line |
//! | [`grid_walk`] | §1.4.2 | every pixel the segment passes through |
//! | [`aa_line`] | §1.4.2, exercise | an anti-aliased line, coverage from the grid walk's offsets |
//! | [`triangle`] | §1.5, Algorithm 1.2 | the double-DDA triangle fill |
//! | [`exact`] | — | the rasterizers' decisions made exactly: which side of an edge, which half |
//! | [`zbuffer`] | §1.7 | depth buffering: the nearest fragment per pixel |
//! | [`camera`] | §2.2 | primary rays: perspective, fish-eye, cylindrical |
//! | [`inverse`] | §2.4 | inverse mapping: sphere longitude/latitude, triangle barycentrics |
//! | [`lighting`] | §2.5 | ambient, diffuse and specular models, corrected |
//! | [`rays`] | §2.3, Algorithm 2.1 | ray–plane, ray–sphere and ray–box intersection |
//! | [`bvh`] | §2.1 | a bounding volume hierarchy over spheres: built, then traversed near child first |
//! | [`kdtree`] | §2.1 | a k-d tree over spheres: median splits, cells traversed front to back |
//! | [`raytrace`] | §2.6 | a recursive ray tracer: shadow, reflection and refraction rays |
//! | [`refract`] | §2.6.3 | Snell's law and total internal reflection |
//! | [`global`] | §2.6.4 | global illumination: diffuse bounces sampled by Lambert's cosine |
//! | [`photon`] | §2.7 | photon mapping: caustics from photons shot through glass |
//! | [`shading`] | §1.7 | Gouraud and Phong shading of a lit sphere mesh |
//! | [`texture`] | §1.7 | texture mapping in perspective, filtering, mip-maps, bump maps |
//! | [`fog`] | §1.7 | fragments blended toward a fog colour by depth |
//! | [`transparency`] | §1.7 | blending, sorted by triangle or by per-pixel lists |
//! | [`polygon`] | §1.5 | polygon fill with the global and active edge tables, even-odd |
//! | [`perspective`] | §1.6.1 | perspective-correct (hyperbolic) interpolation along a line |
//! | [`forward_diff`] | §1.6.2 | a cubic plotted by forward differences |
//! | [`implicit`] | §1.6.3 | an implicit curve followed by forward differences |
//! | [`bresenham`] | §1.6.4 | the DDA with integers only, in both of the booklet's forms |
//! | [`circle`] | §1.6.6, Algorithm 1.3 | the midpoint circle: one octant by forward differences, mirrored |
//!
//! Conventions shared by all of them:
//! - Device coordinates: pixel `(x, y)` is the unit square centred on the integer point `(x, y)`,
//!   y up. A screen of `width × height` pixels holds the centres `0..width × 0..height`.
//! - Rounding is [`round_half_up`], `⌊v + ½⌋`, never banker's rounding.
//! - Pixel squares are half-open, `[x − ½, x + ½) × [y − ½, y + ½)`, so that every point of the
//!   plane lies in exactly one pixel.
//! - Decisions are exact, shown values are the listing's: the rasterizers round, start and end
//!   spans and place crossings by [`exact`]'s predicates on the inputs, while the variables show
//!   the floats the listing computes; where those would have decided otherwise, the step
//!   records a [`Decision`](crate::trace::Decision) and its sentence says so.

pub mod aa_line;
pub mod bresenham;
pub mod bvh;
pub mod camera;
pub mod circle;
pub mod dda_line;
pub mod depth_test;
pub mod exact;
pub mod fog;
pub mod forward_diff;
pub mod global;
pub mod grid_walk;
pub mod implicit;
pub mod inverse;
pub mod kdtree;
pub mod lighting;
pub mod perspective;
pub mod photon;
pub mod polygon;
pub mod rays;
pub mod raytrace;
pub mod refract;
pub mod shading;
pub mod texture;
pub mod transparency;
pub mod triangle;
pub mod zbuffer;

/// The booklet's "one big vector" lives on the trace model's floor (a line point is one).
pub use crate::trace::pvec::{self, PVec};

/// The Okabe–Ito colours, told apart with any colour vision; the lessons colour their
/// figures' parts with them.
pub mod okabe_ito {
    /// Orange.
    pub const ORANGE: [f64; 3] = [0.902, 0.624, 0.0];
    /// Sky blue.
    pub const SKY_BLUE: [f64; 3] = [0.337, 0.706, 0.914];
    /// Bluish green.
    pub const BLUISH_GREEN: [f64; 3] = [0.0, 0.620, 0.451];
    /// Yellow.
    pub const YELLOW: [f64; 3] = [0.941, 0.894, 0.259];
    /// Blue.
    pub const BLUE: [f64; 3] = [0.0, 0.447, 0.698];
    /// Vermillion.
    pub const VERMILLION: [f64; 3] = [0.835, 0.369, 0.0];
    /// Reddish purple.
    pub const PURPLE: [f64; 3] = [0.800, 0.475, 0.655];
    /// Grey.
    pub const GREY: [f64; 3] = [0.6, 0.6, 0.6];
    /// All eight, in that order.
    pub const ALL: [[f64; 3]; 8] = [
        ORANGE,
        SKY_BLUE,
        BLUISH_GREEN,
        YELLOW,
        BLUE,
        VERMILLION,
        PURPLE,
        GREY,
    ];
}

/// The pixel grid an algorithm may write to: centres `0..width` by `0..height`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Screen {
    /// Number of columns.
    pub width: i64,
    /// Number of rows.
    pub height: i64,
}

impl Screen {
    /// The largest screen side a lesson accepts; it bounds every loop (§1.8).
    pub const MAX_SIDE: i64 = 1024;

    /// A screen of `width × height` pixels, each side clamped to `1..=MAX_SIDE`.
    pub fn new(width: i64, height: i64) -> Self {
        Self {
            width: width.clamp(1, Self::MAX_SIDE),
            height: height.clamp(1, Self::MAX_SIDE),
        }
    }

    /// The screen's size along axis `axis` (0 = x, 1 = y).
    pub fn size(self, axis: usize) -> i64 {
        if axis == 0 {
            self.width
        } else {
            self.height
        }
    }

    /// True when pixel `(x, y)` is on the screen.
    pub fn contains(self, x: i64, y: i64) -> bool {
        (0..self.width).contains(&x) && (0..self.height).contains(&y)
    }
}

/// Which reading of a listing an algorithm follows: the corrected one, or the booklet's as
/// printed, run so that its errors can be seen beside the correction.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reading {
    /// The corrected listing (the default everywhere).
    Corrected,
    /// The listing as printed, errors and all (each lesson says which ERRATA rows).
    Printed,
}

impl Reading {
    /// The reading's name, as in `--set listing=…`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Corrected => "corrected",
            Self::Printed => "printed",
        }
    }

    /// The names offered, in order.
    pub const NAMES: &'static [&'static str] = &["corrected", "printed"];

    /// The reading called `name` (anything but `printed` is the corrected one).
    pub fn from_name(name: &str) -> Self {
        if name == "printed" {
            Self::Printed
        } else {
            Self::Corrected
        }
    }
}

/// A number in `[0, 1)` from `(a, b, c, seed)`: a fixed hash, so every run (and every
/// machine) draws the same "random" samples and a trace is reproducible.
pub fn hash01(a: i64, b: i64, c: i64, seed: i64) -> f64 {
    let mut h = (a as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15)
        ^ (b as u64).wrapping_mul(0xC2B2_AE3D_27D4_EB4F)
        ^ (c as u64).wrapping_mul(0x1656_67B1_9E37_79F9)
        ^ (seed as u64).wrapping_mul(0x27D4_EB2F_1656_67C5);
    h ^= h >> 31;
    h = h.wrapping_mul(0xBF58_476D_1CE4_E5B9);
    h ^= h >> 29;
    (h >> 11) as f64 / (1u64 << 53) as f64
}

/// Rounds to the nearest integer with halves going up: `⌊v + ½⌋`.
///
/// The booklet never says which rounding its `round` is; this is the one that keeps the
/// half-open pixel squares consistent (ERRATA row 4b). `f64::round` would send −0.5 to −1.
#[inline]
pub fn round_half_up(v: f64) -> f64 {
    floor(v + 0.5)
}

/// `⌊v⌋` without a library call: on x86-64's baseline instruction set `f64::floor` calls
/// libm, while a truncating cast is one instruction. Every `f64` of magnitude 2⁵² or more is
/// already whole, and NaN and the infinities pass through unchanged.
#[inline]
pub fn floor(v: f64) -> f64 {
    if v.abs() < 4_503_599_627_370_496.0 {
        let t = v as i64 as f64;
        if t > v {
            t - 1.0
        } else {
            t
        }
    } else {
        v
    }
}

/// The integer pixel coordinate for a value already rounded to a whole number. Non-finite and
/// out-of-range values saturate (`as` never panics), and such pixels fall off the screen.
#[inline]
pub fn to_pixel(v: f64) -> i64 {
    if v.is_nan() {
        i64::MIN
    } else {
        v as i64
    }
}

/// Clips the segment `a → b` to the box `lo..hi` (Liang–Barsky), in f64 so that far-away end
/// points never reach f32 drawing code.
pub fn clip_segment(
    a: [f64; 2],
    b: [f64; 2],
    lo: [f64; 2],
    hi: [f64; 2],
) -> Option<([f64; 2], [f64; 2])> {
    let d = [b[0] - a[0], b[1] - a[1]];
    // Each end: its parameter t, and the box side (axis, value) that cut it, if one did.
    let (mut t0, mut cut0) = (0.0_f64, None);
    let (mut t1, mut cut1) = (1.0_f64, None);
    for k in 0..2 {
        for (p, q, side) in [(-d[k], a[k] - lo[k], lo[k]), (d[k], hi[k] - a[k], hi[k])] {
            if p == 0.0 {
                if q < 0.0 {
                    return None;
                }
            } else {
                let r = q / p;
                if p < 0.0 && r > t0 {
                    (t0, cut0) = (r, Some((k, side)));
                } else if p > 0.0 && r < t1 {
                    (t1, cut1) = (r, Some((k, side)));
                }
            }
        }
    }
    // Empty, or NaN from a non-finite end point: nothing to draw.
    if t0
        .partial_cmp(&t1)
        .is_none_or(|o| o == std::cmp::Ordering::Greater)
    {
        return None;
    }
    // Put the cut coordinate exactly on the box side: a + t·d loses it for far-away ends.
    let at = |t: f64, cut: Option<(usize, f64)>| {
        let mut p = [a[0] + t * d[0], a[1] + t * d[1]];
        if let Some((k, side)) = cut {
            p[k] = side;
        }
        p
    };
    Some((at(t0, cut0), at(t1, cut1)))
}
