//! The pixels written so far as one image, for the canvas's texture when it is zoomed out or
//! many pixels are written: kept between frames, so that a step, forward or back, remakes only
//! the pixels the steps between wrote (on a 512 × 512 screen the whole image is 262,144 pixels,
//! which took most of a frame to make again at every step).
//!
//! A trace's pixels are one list, and the step shown writes a prefix of it, `all[..n]`; the
//! rest, `all[n..]`, may be shown faint under it (the finished picture). A pixel's colour is its
//! fragments blended in order: the faint ones at half opacity first, then the written ones.
//! The image keeps, for each pixel, which fragments land on it, so that a new `n` recomputes
//! just the pixels of the fragments between the old `n` and the new.

use crate::algo::Screen;
use crate::trace::Fragment;

/// The written pixels of one trace as an image, at one step.
#[derive(Debug)]
pub struct PixelImage {
    width: usize,
    height: usize,
    /// Whether the fragments not yet written are shown faint.
    faint: bool,
    /// How many fragments are written.
    n: usize,
    /// Pixel `k`'s fragments are `order[starts[k]..starts[k + 1]]`, indices into the list, in
    /// order (`k` counts rows from the top).
    starts: Vec<u32>,
    order: Vec<u32>,
    /// Each pixel's colour as RGBA bytes, unmultiplied.
    rgba: Vec<u8>,
    /// How many pixels are written more than once.
    twice: usize,
}

/// Pixels `x0..x1` of rows `y0..y1` (rows from the top): what a step changed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Changed {
    /// The first column.
    pub x0: usize,
    /// The first row, from the top.
    pub y0: usize,
    /// One past the last column.
    pub x1: usize,
    /// One past the last row.
    pub y1: usize,
}

impl PixelImage {
    /// The image of `all[..n]` on `screen`, over `all[n..]` at half opacity when `faint`.
    pub fn new(screen: Screen, all: &[Fragment], n: usize, faint: bool) -> Self {
        let (width, height) = (screen.width.max(1) as usize, screen.height.max(1) as usize);
        let slot = |f: &Fragment| {
            screen
                .contains(f.x, f.y)
                .then(|| (height - 1 - f.y as usize) * width + f.x as usize)
        };
        // A counting sort of the fragments by pixel, each pixel's in list order.
        let mut starts = vec![0_u32; width * height + 1];
        for k in all.iter().filter_map(slot) {
            starts[k + 1] += 1;
        }
        for k in 0..width * height {
            starts[k + 1] += starts[k];
        }
        let mut next = starts.clone();
        let mut order = vec![0_u32; starts[width * height] as usize];
        for (i, f) in all.iter().enumerate() {
            if let Some(k) = slot(f) {
                order[next[k] as usize] = i as u32;
                next[k] += 1;
            }
        }
        let mut image = Self {
            width,
            height,
            faint,
            n: n.min(all.len()),
            starts,
            order,
            rgba: vec![0; width * height * 4],
            twice: 0,
        };
        // A pixel no fragment lands on stays clear (all four bytes 0, as painting it would
        // leave it): on a big screen most are, and painting each took a frame's share.
        for k in 0..width * height {
            if image.starts[k + 1] > image.starts[k] {
                image.twice += usize::from(image.paint(all, k));
            }
        }
        image
    }

    /// Moves the image to step `n` of the same list (forward or back), remaking only the pixels
    /// of the fragments between: gives the rectangle that holds them, if any.
    pub fn show(&mut self, screen: Screen, all: &[Fragment], n: usize) -> Option<Changed> {
        let (old, n) = (self.n, n.min(all.len()));
        let (from, to) = (old.min(n), old.max(n));
        let mut touched: Vec<usize> = all[from..to]
            .iter()
            .filter(|f| screen.contains(f.x, f.y))
            .map(|f| (self.height - 1 - f.y as usize) * self.width + f.x as usize)
            .collect();
        touched.sort_unstable();
        touched.dedup();
        self.n = n;
        let mut changed: Option<Changed> = None;
        for k in touched {
            let was_twice = self.count_below(k, old) > 1;
            let now_twice = self.paint(all, k);
            self.twice = self.twice + usize::from(now_twice) - usize::from(was_twice);
            let (x, y) = (k % self.width, k / self.width);
            let c = changed.get_or_insert(Changed {
                x0: x,
                y0: y,
                x1: x + 1,
                y1: y + 1,
            });
            c.x0 = c.x0.min(x);
            c.y0 = c.y0.min(y);
            c.x1 = c.x1.max(x + 1);
            c.y1 = c.y1.max(y + 1);
        }
        changed
    }

    /// How many of pixel `k`'s fragments come before `n`.
    fn count_below(&self, k: usize, n: usize) -> usize {
        self.fragments_of(k).partition_point(|&i| (i as usize) < n)
    }

    fn fragments_of(&self, k: usize) -> &[u32] {
        &self.order[self.starts[k] as usize..self.starts[k + 1] as usize]
    }

    /// Blends pixel `k` again from its fragments; gives whether it is written more than once.
    fn paint(&mut self, all: &[Fragment], k: usize) -> bool {
        let mut p = [0.0_f32; 4];
        let blend = |p: &mut [f32; 4], f: &Fragment, opacity: f32| {
            let a = f.rgba[3].clamp(0.0, 1.0) as f32 * opacity;
            for (c, v) in p.iter_mut().zip(f.rgba).take(3) {
                *c = a * v.clamp(0.0, 1.0) as f32 + (1.0 - a) * *c;
            }
            p[3] = a + (1.0 - a) * p[3];
        };
        let ids = &self.order[self.starts[k] as usize..self.starts[k + 1] as usize];
        let split = self.count_below(k, self.n);
        if self.faint {
            for &i in &ids[split..] {
                blend(&mut p, &all[i as usize], 0.5);
            }
        }
        for &i in &ids[..split] {
            blend(&mut p, &all[i as usize], 1.0);
        }
        // Colours blended over nothing: undo the weight the blend gave them.
        let a = p[3];
        let c = |v: f32| {
            let v = if a > 0.0 { v / a } else { 0.0 };
            (v.clamp(0.0, 1.0) * 255.0 + 0.5) as u8
        };
        self.rgba[k * 4..k * 4 + 4].copy_from_slice(&[
            c(p[0]),
            c(p[1]),
            c(p[2]),
            (a.clamp(0.0, 1.0) * 255.0 + 0.5) as u8,
        ]);
        split > 1
    }

    /// The image's size, columns and rows.
    pub fn size(&self) -> [usize; 2] {
        [self.width, self.height]
    }

    /// How many pixels are written more than once.
    pub fn twice(&self) -> usize {
        self.twice
    }

    /// The RGBA bytes (unmultiplied) of the pixels in `part`, row by row from the top.
    pub fn bytes(&self, part: Changed) -> Vec<u8> {
        let mut out = Vec::with_capacity((part.x1 - part.x0) * (part.y1 - part.y0) * 4);
        for y in part.y0..part.y1 {
            let row = y * self.width;
            out.extend_from_slice(&self.rgba[(row + part.x0) * 4..(row + part.x1) * 4]);
        }
        out
    }

    /// The whole image.
    pub fn whole(&self) -> Changed {
        Changed {
            x0: 0,
            y0: 0,
            x1: self.width,
            y1: self.height,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The image made the plain way, as the canvas made it before it kept one: every fragment
    /// blended into a fresh image, the faint ones first.
    fn plain(screen: Screen, all: &[Fragment], n: usize, faint: bool) -> (Vec<u8>, usize) {
        let (w, h) = (screen.width as usize, screen.height as usize);
        let mut rgba = vec![[0.0_f32; 4]; w * h];
        let mut count = vec![0_u16; w * h];
        let mut put = |f: &Fragment, opacity: f32, counted: bool| {
            if !screen.contains(f.x, f.y) {
                return;
            }
            let k = (h - 1 - f.y as usize) * w + f.x as usize;
            let a = f.rgba[3].clamp(0.0, 1.0) as f32 * opacity;
            let slot = &mut rgba[k];
            for (c, v) in slot.iter_mut().zip(f.rgba).take(3) {
                *c = a * v.clamp(0.0, 1.0) as f32 + (1.0 - a) * *c;
            }
            slot[3] = a + (1.0 - a) * slot[3];
            if counted {
                count[k] += 1;
            }
        };
        if faint {
            all[n..].iter().for_each(|f| put(f, 0.5, false));
        }
        all[..n].iter().for_each(|f| put(f, 1.0, true));
        let bytes = rgba
            .iter()
            .flat_map(|p| {
                let a = p[3];
                let c = |v: f32| {
                    let v = if a > 0.0 { v / a } else { 0.0 };
                    (v.clamp(0.0, 1.0) * 255.0 + 0.5) as u8
                };
                [
                    c(p[0]),
                    c(p[1]),
                    c(p[2]),
                    (a.clamp(0.0, 1.0) * 255.0 + 0.5) as u8,
                ]
            })
            .collect();
        (bytes, count.iter().filter(|&&c| c > 1).count())
    }

    #[test]
    fn stepping_to_and_fro_gives_the_image_made_afresh() {
        let h = |a: i64, b: i64| crate::algo::hash01(a, b, 11, 5);
        for case in 0..40 {
            let screen = Screen::new(3 + case % 9, 2 + case % 7);
            // Fragments anywhere near the screen (some off it), opaque and not, many on the
            // same pixels.
            let all: Vec<Fragment> = (0..(20 + case * 7))
                .map(|i| Fragment {
                    x: (h(case, i) * (screen.width + 2) as f64) as i64 - 1,
                    y: (h(case, i + 1000) * (screen.height + 2) as f64) as i64 - 1,
                    rgba: [
                        h(case, i + 2000) * 1.2 - 0.1,
                        h(case, i + 3000),
                        h(case, i + 4000),
                        if i % 3 == 0 { 1.0 } else { h(case, i + 5000) },
                    ],
                })
                .collect();
            for faint in [false, true] {
                let mut image = PixelImage::new(screen, &all, 0, faint);
                let mut n = 0;
                for move_ in 0..30 {
                    let before = image.bytes(image.whole());
                    let next = (h(case * 31 + move_, 77) * (all.len() + 3) as f64) as usize;
                    let changed = image.show(screen, &all, next);
                    n = next.min(all.len());
                    let (bytes, twice) = plain(screen, &all, n, faint);
                    assert_eq!(image.bytes(image.whole()), bytes, "case {case} to {n}");
                    assert_eq!(image.twice(), twice, "case {case} to {n}");
                    // Outside the rectangle said to have changed, nothing did.
                    let after = image.bytes(image.whole());
                    for k in 0..after.len() / 4 {
                        let (x, y) = (k % screen.width as usize, k / screen.width as usize);
                        let inside = changed.is_some_and(|c| {
                            (c.x0..c.x1).contains(&x) && (c.y0..c.y1).contains(&y)
                        });
                        if !inside {
                            assert_eq!(after[k * 4..k * 4 + 4], before[k * 4..k * 4 + 4]);
                        }
                    }
                }
                assert_eq!(image.n, n);
                let fresh = PixelImage::new(screen, &all, n, faint);
                assert_eq!(fresh.bytes(fresh.whole()), image.bytes(image.whole()));
            }
        }
    }
}
