//! The booklet's "one big vector" (§1.3): everything known about a point, interpolated together.

use std::ops::{Add, Div, Index, Mul, Neg, Sub};

/// A point as an `N`-vector: position first (`x`, `y`), then its attributes (colour, …).
///
/// The DDA moves the whole vector at once, so attributes are interpolated along the line for
/// free: `q ⇐ q + dp` steps the colour as well as the position.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PVec<const N: usize>(pub [f64; N]);

impl<const N: usize> PVec<N> {
    /// Component `k`, or NaN when `k` is out of range (so a wrong index never panics).
    pub fn get(&self, k: usize) -> f64 {
        self.0.get(k).copied().unwrap_or(f64::NAN)
    }

    /// Sets component `k`; an out-of-range `k` is ignored.
    pub fn set(&mut self, k: usize, v: f64) {
        if let Some(c) = self.0.get_mut(k) {
            *c = v;
        }
    }

    /// True when every component is finite.
    pub fn is_finite(&self) -> bool {
        self.0.iter().all(|c| c.is_finite())
    }

    /// The components as a `Vec`, for a trace snapshot.
    pub fn to_vec(&self) -> Vec<f64> {
        self.0.to_vec()
    }
}

impl<const N: usize> Index<usize> for PVec<N> {
    type Output = f64;
    fn index(&self, k: usize) -> &f64 {
        &self.0[k]
    }
}

impl<const N: usize> Add for PVec<N> {
    type Output = Self;
    fn add(self, rhs: Self) -> Self {
        Self(std::array::from_fn(|k| self.0[k] + rhs.0[k]))
    }
}

impl<const N: usize> Sub for PVec<N> {
    type Output = Self;
    fn sub(self, rhs: Self) -> Self {
        Self(std::array::from_fn(|k| self.0[k] - rhs.0[k]))
    }
}

impl<const N: usize> Neg for PVec<N> {
    type Output = Self;
    fn neg(self) -> Self {
        Self(self.0.map(|c| -c))
    }
}

impl<const N: usize> Mul<f64> for PVec<N> {
    type Output = Self;
    fn mul(self, s: f64) -> Self {
        Self(self.0.map(|c| c * s))
    }
}

impl<const N: usize> Div<f64> for PVec<N> {
    type Output = Self;
    fn div(self, s: f64) -> Self {
        Self(self.0.map(|c| c / s))
    }
}
