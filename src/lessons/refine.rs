//! A lesson's full view made a part at a time, coarse first, so that the app never holds a
//! frame for the whole picture: while a handle moves it shows a preview, and it refines it
//! over the next frames. The refined picture is, pixel for pixel, the one made in one go.
//!
//! The parts come in four passes, each finer than the one before: pass 0 has the pixels whose
//! x and y are both multiples of 8, pass 1 those of 4 that are not in pass 0, pass 2 those of
//! 2, pass 3 the rest. Until a finer pass comes, a pixel stands in for the block of its pass's
//! stride above and right of it (no pixel of an earlier pass lies in that block, so nothing
//! exact is covered). Passes after the first are split into bands of rows, so that each part
//! is about a sixty-fourth of the picture.
//!
//! A lesson whose pixels do not depend on one another [refines](super::Lesson::full_view_refines):
//! it renders a [`Part`] by asking its recorder which pixels it [wants](Recorder::wants). The
//! others make their picture in one part.

use std::ops::Range;

use super::{FullView, Lesson};
use crate::trace::{Fragment, Recorder, Var};

/// Each pass's stride: a pixel is in the first pass whose stride divides both its x and y.
const STRIDES: [i64; 4] = [8, 4, 2, 1];
/// Bands of rows per pass: 1, 3, 12 and 48 sixty-fourths of the pixels, a sixty-fourth each.
const BANDS: [i64; 4] = [1, 3, 12, 48];

/// The pass pixel `(x, y)` belongs to (pixels off the picture's left or bottom, with negative
/// coordinates, count as if mirrored).
pub fn pass_of(x: i64, y: i64) -> usize {
    STRIDES
        .iter()
        .position(|&s| x % s == 0 && y % s == 0)
        .unwrap_or(STRIDES.len() - 1)
}

/// Which pixels of a full view one render computes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Part {
    /// The pass (see the module's doc); `None` for every pass.
    pub pass: Option<usize>,
    /// The rows, device y (0 at the bottom).
    pub rows: Range<i64>,
}

impl Part {
    /// Every pixel: the picture in one go.
    pub const WHOLE: Self = Self {
        pass: None,
        rows: i64::MIN..i64::MAX,
    };

    /// Whether pixel `(x, y)` is in the part.
    pub fn contains(&self, x: i64, y: i64) -> bool {
        self.rows.contains(&y) && self.pass.is_none_or(|p| pass_of(x, y) == p)
    }

    /// Whether any pixel of row `y` is in the part: a pass of stride `s` has pixels on the rows
    /// that are multiples of `s` only (and on every one of them, some x being in the pass).
    pub fn has_row(&self, y: i64) -> bool {
        self.rows.contains(&y) && self.pass.is_none_or(|p| y.rem_euclid(STRIDES[p]) == 0)
    }

    /// The parts of a picture `height` rows high, in the order they refine it; together they
    /// hold every pixel once.
    pub fn all(height: i64) -> Vec<Self> {
        let height = height.max(1);
        let mut parts = Vec::new();
        for (pass, bands) in BANDS.iter().enumerate() {
            let bands = (*bands).min(height);
            for b in 0..bands {
                let rows = (height * b / bands)..(height * (b + 1) / bands);
                if !rows.is_empty() {
                    parts.push(Self {
                        pass: Some(pass),
                        rows,
                    });
                }
            }
        }
        parts
    }

    /// A recorder for rendering this part.
    pub fn pixels(&self) -> PartPixels<'_> {
        PartPixels {
            part: self,
            fragments: Vec::new(),
        }
    }
}

/// The recorder a part is rendered into: it asks the algorithm for the part's pixels only, and
/// keeps every fragment it is given (also one outside the part, so that a lesson computing
/// more than it was asked is seen doing so, not hidden).
#[derive(Debug)]
pub struct PartPixels<'a> {
    part: &'a Part,
    /// The fragments plotted, in order.
    pub fragments: Vec<Fragment>,
}

impl Recorder for PartPixels<'_> {
    fn step(&mut self, _line: u32, _vars: impl FnOnce() -> Vec<Var>) {}

    fn plot(&mut self, fragment: Fragment) {
        self.fragments.push(fragment);
    }

    fn wants(&self, x: i64, y: i64) -> bool {
        self.part.contains(x, y)
    }

    fn wants_row(&self, y: i64) -> bool {
        self.part.has_row(y)
    }

    fn keeps_steps(&self) -> bool {
        false
    }

    fn records_steps(&self) -> bool {
        false
    }
}

/// A full view on its way: the parts made so far, the picture as they leave it, and which
/// part comes next.
#[derive(Clone, Debug, Default)]
pub struct Refining {
    /// The parts still to make, the next first (known once the first part gives the size).
    parts: Vec<Part>,
    /// The picture so far: exact at the pixels made, a coarser pixel's colour elsewhere.
    view: Option<FullView>,
    /// Whether every part is made (or the lesson has no full view).
    done: bool,
    /// Pixels made so far.
    made: usize,
}

impl Refining {
    /// Makes the next part of `lesson`'s full view (the whole of it, for a lesson that does not
    /// refine). Gives false when there was nothing left to make.
    pub fn advance(&mut self, lesson: &dyn Lesson) -> bool {
        if self.done {
            return false;
        }
        if !lesson.full_view_refines() {
            self.view = lesson.full_view().filter(FullView::is_whole);
            self.made = self.view.as_ref().map_or(0, |v| v.rgb.len());
            self.done = true;
            return true;
        }
        let part = match self.view {
            None => Part {
                pass: Some(0),
                rows: Part::WHOLE.rows,
            },
            Some(_) => self.parts.remove(0),
        };
        let Some(got) = lesson.full_view_part(&part).filter(FullView::is_whole) else {
            self.view = None;
            self.done = true;
            return true;
        };
        let view = self.view.get_or_insert_with(|| got.clone());
        if view.width != got.width || view.height != got.height {
            // The size changed under us (it cannot, for one set of inputs): start again.
            *self = Self::default();
            return true;
        }
        let (w, h) = (got.width as i64, got.height as i64);
        let rows = part.rows.start.max(0)..part.rows.end.min(h);
        for y in rows {
            for x in 0..w {
                if !part.contains(x, y) {
                    continue;
                }
                let colour = got.rgb[((h - 1 - y) * w + x) as usize];
                let s = STRIDES[pass_of(x, y)];
                for by in y..(y + s).min(h) {
                    for bx in x..(x + s).min(w) {
                        view.rgb[((h - 1 - by) * w + bx) as usize] = colour;
                    }
                }
                self.made += 1;
            }
        }
        if part.pass == Some(0) {
            // The rest of the parts, now that the height is known.
            self.parts = Part::all(h).into_iter().skip(1).collect();
        }
        self.done = self.parts.is_empty();
        true
    }

    /// The picture so far, if the lesson has one.
    pub fn view(&self) -> Option<&FullView> {
        self.view.as_ref()
    }

    /// Whether the picture is finished.
    pub fn done(&self) -> bool {
        self.done
    }

    /// The share of the picture's pixels made so far, `0..=1`.
    pub fn progress(&self) -> f64 {
        match &self.view {
            Some(v) if !v.rgb.is_empty() => self.made as f64 / v.rgb.len() as f64,
            _ => f64::from(u8::from(self.done)),
        }
    }

    /// `lesson`'s full view made part after part to the end (what the app shows once it has
    /// refined it).
    pub fn whole(lesson: &dyn Lesson) -> Option<FullView> {
        let mut r = Self::default();
        while r.advance(lesson) {}
        r.view
    }
}

impl FullView {
    /// Whether the picture has a pixel and its pixels fill it.
    pub fn is_whole(&self) -> bool {
        self.width > 0 && self.height > 0 && self.rgb.len() == self.width * self.height
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_part_has_a_row_exactly_when_it_has_a_pixel_on_it() {
        for height in [1, 7, 8, 24, 97] {
            for part in Part::all(height).iter().chain([&Part::WHOLE]) {
                for y in -9..height + 9 {
                    let any = (-16..16).any(|x| part.contains(x, y));
                    assert_eq!(part.has_row(y), any, "{part:?} row {y}");
                }
            }
        }
    }
}
