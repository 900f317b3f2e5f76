//! How the canvas maps the grid to the screen: the fit of the whole grid, the zoom and its
//! centre, and the mapping between device coordinates and screen points.

use egui::{Pos2, Rect, Vec2};

/// Maps device coordinates (pixel centres at integers, y up) to screen points and back.
#[derive(Clone, Copy, Debug)]
pub struct View {
    /// The screen point of the grid's bottom-left corner, device `(−½, −½)`.
    pub origin: Pos2,
    /// Screen points per device unit.
    pub scale: f32,
    /// Grid columns.
    pub width: i64,
    /// Grid rows.
    pub height: i64,
    /// Device units of room on every side of the grid for marks drawn outside it.
    pub margin: f64,
    /// The screen rectangle the grid is drawn in (the canvas less its axis labels); zoomed
    /// in, the grid overflows it and is clipped to it.
    pub frame: Rect,
}

/// How far the canvas is zoomed in, and on what: one for the app, shared by both canvases
/// when two lessons are side by side.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Zoom {
    /// Times the scale at which the whole grid fits (1: it fits; never less).
    pub factor: f32,
    /// The device point at the middle of the frame (only used when zoomed in).
    pub centre: [f64; 2],
}

impl Default for Zoom {
    fn default() -> Self {
        Self::FIT
    }
}

/// The most screen points per pixel zooming in goes to.
pub const MAX_POINTS_PER_PIXEL: f32 = 160.0;

impl Zoom {
    /// The whole grid fits.
    pub const FIT: Self = Self {
        factor: 1.0,
        centre: [0.0, 0.0],
    };

    /// True when the whole grid fits (not zoomed in).
    pub fn is_fit(&self) -> bool {
        self.factor <= 1.0
    }

    /// The zoom `by` times this one, about the middle of the view, on a `width × height`
    /// grid (whose middle it zooms in on from the fit). Zooming out to 1 or less fits.
    pub fn times(self, by: f32, width: i64, height: i64) -> Self {
        let factor = self.factor * by;
        if !factor.is_finite() || factor <= 1.0 {
            return Self::FIT;
        }
        let centre = if self.is_fit() {
            grid_middle(width, height)
        } else {
            self.centre
        };
        Self { factor, centre }
    }

    /// This zoom as a link's field value, `factor,x,y`; `None` when the grid fits.
    pub fn to_link(&self) -> Option<String> {
        let r = |v: f64| (v * 100.0).round() / 100.0;
        (!self.is_fit()).then(|| {
            format!(
                "{},{},{}",
                r(f64::from(self.factor)),
                r(self.centre[0]),
                r(self.centre[1])
            )
        })
    }

    /// Reads [`Zoom::to_link`]'s `factor,x,y`: a finite factor of at least 1 and a finite
    /// centre (kept on the grid when drawn).
    pub fn from_link(text: &str) -> Option<Self> {
        let v: Vec<f64> = text
            .split(',')
            .map(|t| t.trim().parse::<f64>())
            .collect::<Result<_, _>>()
            .ok()?;
        match v[..] {
            [f, x, y] if f.is_finite() && f >= 1.0 && x.is_finite() && y.is_finite() => {
                Some(Self {
                    factor: (f as f32).min(1e6),
                    centre: [x, y],
                })
            }
            _ => None,
        }
    }
}

impl View {
    /// Fits a `width × height` grid, with `margin` device units of room around it, into
    /// `rect`, leaving room for the axis labels.
    pub fn fit(rect: Rect, width: i64, height: i64, margin: f64) -> Self {
        // Room for the axis labels (left, bottom) and a line of text above the grid.
        let (left, bottom, top, right) = (34.0, 26.0, 22.0, 10.0);
        let m = margin.clamp(0.0, 64.0) as f32;
        let avail = Vec2::new(rect.width() - left - right, rect.height() - bottom - top);
        let (w, h) = (width as f32 + 2.0 * m, height as f32 + 2.0 * m);
        let scale = (avail.x / w).min(avail.y / h).max(1.0);
        let grid = Vec2::new(scale * w, scale * h);
        let slack = (avail - grid).max(Vec2::ZERO) * 0.5;
        let origin = Pos2::new(
            rect.left() + left + slack.x + m * scale,
            rect.bottom() - bottom - slack.y - m * scale,
        );
        Self {
            origin,
            scale,
            width,
            height,
            margin: f64::from(m),
            frame: Rect::from_min_size(Pos2::new(rect.left() + left, rect.top() + top), avail),
        }
    }

    /// This fitted view zoomed in by `zoom`, which is made to fit what this view can show:
    /// its factor at most [`MAX_POINTS_PER_PIXEL`] points per pixel, its centre on the grid.
    /// Zoomed in by 1 it is this view.
    pub fn zoomed(self, zoom: &mut Zoom) -> Self {
        let most = (MAX_POINTS_PER_PIXEL / self.scale).max(1.0);
        zoom.factor = zoom.factor.clamp(1.0, most);
        if zoom.is_fit() {
            *zoom = Zoom::FIT;
            return self;
        }
        let (lo, hi) = self.device_box();
        let scale = self.scale * zoom.factor;
        // The grid covers the frame along each axis it is longer than the frame in (as a map
        // does), and is centred along the others.
        let reach = |c: f64, lo: f64, hi: f64, frame: f32| {
            let half = f64::from(frame / scale) / 2.0;
            if hi - lo > 2.0 * half {
                c.clamp(lo + half, hi - half)
            } else {
                (lo + hi) / 2.0
            }
        };
        zoom.centre = [
            reach(zoom.centre[0], lo[0], hi[0], self.frame.width()),
            reach(zoom.centre[1], lo[1], hi[1], self.frame.height()),
        ];
        // The middle of the fitted grid (the frame's middle) stays where it is; the centre
        // moves there.
        let middle = self.to_screen(self.grid_middle());
        let origin = Pos2::new(
            middle.x - (zoom.centre[0] + 0.5) as f32 * scale,
            middle.y + (zoom.centre[1] + 0.5) as f32 * scale,
        );
        Self {
            origin,
            scale,
            ..self
        }
    }

    /// The zoom that makes this view `by` times bigger while the device point under `pointer`
    /// stays under it. `fit` is the view this one was zoomed from.
    pub fn zoom_about(&self, fit: &View, zoom: Zoom, by: f32, pointer: Pos2) -> Zoom {
        let p = self.to_device(pointer);
        let factor = (zoom.factor * by).clamp(1.0, (MAX_POINTS_PER_PIXEL / fit.scale).max(1.0));
        if !factor.is_finite() || factor <= 1.0 {
            return Zoom::FIT;
        }
        let middle = fit.to_screen(fit.grid_middle());
        let scale = fit.scale * factor;
        Zoom {
            factor,
            centre: [
                p[0] - f64::from((pointer.x - middle.x) / scale),
                p[1] + f64::from((pointer.y - middle.y) / scale),
            ],
        }
    }

    /// The device point at the middle of the grid.
    pub fn grid_middle(&self) -> [f64; 2] {
        grid_middle(self.width, self.height)
    }

    /// The part of the grid's screen rectangle that is shown (all of it unless zoomed in).
    pub fn visible(&self) -> Rect {
        let (lo, hi) = self.device_box();
        Rect::from_two_pos(self.to_screen(lo), self.to_screen(hi)).intersect(self.frame)
    }

    /// The columns and rows with some part shown.
    pub fn visible_cells(&self) -> (std::ops::Range<i64>, std::ops::Range<i64>) {
        let v = self.visible();
        let a = self.to_device(v.left_bottom());
        let b = self.to_device(v.right_top());
        let cells = |from: f64, to: f64, n: i64| {
            let first = ((from + 0.5).floor() as i64).clamp(0, n);
            let last = ((to + 0.5).ceil() as i64).clamp(0, n);
            first..last
        };
        (
            cells(a[0], b[0], self.width),
            cells(a[1], b[1], self.height),
        )
    }

    /// The screen point of device point `p_device`.
    pub fn to_screen(&self, p_device: [f64; 2]) -> Pos2 {
        Pos2::new(
            self.origin.x + ((p_device[0] + 0.5) as f32) * self.scale,
            self.origin.y - ((p_device[1] + 0.5) as f32) * self.scale,
        )
    }

    /// The device point under screen point `p_screen`.
    pub fn to_device(&self, p_screen: Pos2) -> [f64; 2] {
        [
            f64::from((p_screen.x - self.origin.x) / self.scale) - 0.5,
            f64::from((self.origin.y - p_screen.y) / self.scale) - 0.5,
        ]
    }

    /// The device box the grid covers, `[−½, W − ½] × [−½, H − ½]`.
    pub fn device_box(&self) -> ([f64; 2], [f64; 2]) {
        (
            [-0.5, -0.5],
            [self.width as f64 - 0.5, self.height as f64 - 0.5],
        )
    }

    /// The screen rectangle of pixel `(x, y)`.
    pub fn pixel_rect(&self, x: i64, y: i64) -> Rect {
        let c = self.to_screen([x as f64, y as f64]);
        Rect::from_center_size(c, Vec2::splat(self.scale))
    }
}

/// The device point at the middle of a `width × height` grid.
fn grid_middle(width: i64, height: i64) -> [f64; 2] {
    [(width as f64 - 1.0) / 2.0, (height as f64 - 1.0) / 2.0]
}

/// Whether the zoom `asked` for can stay as it is while the view shows `shown` (the same, kept
/// inside the grid): when its factor is one the canvas can show and its centre is on the grid
/// of `screen`. A centre near an edge stays where it was asked, so that a re-layout that briefly
/// makes the view wider does not move it for good.
pub(super) fn keeps(asked: Zoom, shown: Zoom, screen: crate::algo::Screen) -> bool {
    let on_grid = |v: f64, n: i64| (-0.5..=n as f64 - 0.5).contains(&v);
    asked.factor == shown.factor
        && on_grid(asked.centre[0], screen.width)
        && on_grid(asked.centre[1], screen.height)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algo::clip_segment;

    #[test]
    fn view_round_trips_and_puts_y_up() {
        let view = View::fit(
            Rect::from_min_size(Pos2::ZERO, Vec2::new(800.0, 600.0)),
            20,
            10,
            0.0,
        );
        let p = view.to_screen([3.0, 2.0]);
        let back = view.to_device(p);
        assert!((back[0] - 3.0).abs() < 1e-4 && (back[1] - 2.0).abs() < 1e-4);
        assert!(
            view.to_screen([0.0, 5.0]).y < view.to_screen([0.0, 1.0]).y,
            "y points up"
        );
    }

    #[test]
    fn zooming_keeps_the_point_under_the_pointer_and_the_centre_on_the_grid() {
        let fit = View::fit(
            Rect::from_min_size(Pos2::ZERO, Vec2::new(800.0, 600.0)),
            64,
            48,
            1.0,
        );
        let mut zoom = Zoom::FIT;
        assert_eq!(fit.zoomed(&mut zoom).origin, fit.origin, "1× is the fit");
        let mut view = fit;
        let pointer = Pos2::new(200.0, 450.0);
        let under = fit.to_device(pointer);
        for by in [1.5, 3.0, 0.8, 10.0] {
            zoom = view.zoom_about(&fit, zoom, by, pointer);
            view = fit.zoomed(&mut zoom);
            let now = view.to_device(pointer);
            assert!(
                (now[0] - under[0]).abs() < 1e-3 && (now[1] - under[1]).abs() < 1e-3,
                "{by}: {now:?} ≠ {under:?}"
            );
        }
        assert!(view.scale <= MAX_POINTS_PER_PIXEL + 1e-3);
        let (columns, rows) = view.visible_cells();
        assert!(columns.end - columns.start < 64 && rows.end - rows.start < 48);
        assert!(view.visible().width() <= view.frame.width() + 1e-3);
        // A centre off the grid comes back to its edge.
        let mut far = Zoom {
            factor: 4.0,
            centre: [1e9, -1e9],
        };
        let corner = fit.zoomed(&mut far).to_screen([63.5, -0.5]);
        // …as far as the grid still covers the frame: its corner is the frame's.
        let frame = fit.frame.right_bottom();
        assert!((corner - frame).length() < 1e-2, "{corner:?} ≠ {frame:?}");
        assert!(far.centre[0] < 63.5 && far.centre[1] > -0.5);
        // Zooming out past the fit fits.
        assert!(view.zoom_about(&fit, zoom, 1e-6, pointer).is_fit());
        assert_eq!(Zoom::FIT.times(2.0, 64, 48).centre, [31.5, 23.5]);
        assert!(Zoom::FIT.times(f32::NAN, 64, 48).is_fit());
    }

    #[test]
    fn clipping_keeps_far_points_out_of_f32() {
        let (a, b) =
            clip_segment([-1e300, 0.0], [1e300, 0.0], [-0.5, -0.5], [9.5, 9.5]).expect("crosses");
        assert_eq!((a, b), ([-0.5, 0.0], [9.5, 0.0]));
        assert!(clip_segment([20.0, 20.0], [30.0, 40.0], [-0.5, -0.5], [9.5, 9.5]).is_none());
    }
}
