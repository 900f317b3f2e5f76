//! Label placement, shared by the canvas and the figure export (no egui).
//!
//! Every label has an *anchor* (the thing it names: a handle's circle, a point's dot, an
//! arrow's middle, a device point), the size of its text box measured by the caller, and a
//! first, preferred box (where the painters used to draw it). The placer tries that box, then
//! the boxes of [`ORDER`] around the anchor, then the same sides [`RINGS`] times further out,
//! and keeps the first one that
//! - lies inside the bounds (the canvas or the figure), and
//! - overlaps no obstacle (handles, dots, axis numbers) and no label placed before it.
//!
//! An anchor that lies on an obstacle (a point under a handle) is grown to cover it first, so
//! that the sides are tried around both, not over the handle.
//!
//! Labels are placed in the order given (the callers put the handles' names first, then the
//! marks' labels in the lesson's order). When no candidate is free, the label takes the one
//! inside the bounds with the least overlap (ties: the earlier candidate), so that a label is
//! never cut by the edge: a clipped "z 0.25" reads "z 0.2", a different, plausible value.
//! Candidates that stick out of the bounds are also tried moved just inside them before that.
//!
//! Coordinates are the painter's: any unit, y down.
//!
//! What label a mark carries, in which size and colour and where it is tried first, is
//! written once too ([`mark_label`]); each painter measures the text with its own fonts.

use crate::lessons::{Mark, Role};

/// An axis-aligned box, y down.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bbox {
    /// Left.
    pub x0: f64,
    /// Top.
    pub y0: f64,
    /// Right.
    pub x1: f64,
    /// Bottom.
    pub y1: f64,
}

impl Bbox {
    /// The box with top-left corner `(x, y)`, `w` wide and `h` high.
    pub fn new(x: f64, y: f64, w: f64, h: f64) -> Self {
        Self {
            x0: x,
            y0: y,
            x1: x + w,
            y1: y + h,
        }
    }

    /// The square of half-side `r` around `c` (a circle's or a dot's box).
    pub fn around(c: [f64; 2], r: f64) -> Self {
        Self {
            x0: c[0] - r,
            y0: c[1] - r,
            x1: c[0] + r,
            y1: c[1] + r,
        }
    }

    /// The box `w × h` centred on `c`.
    pub fn centred(c: [f64; 2], w: f64, h: f64) -> Self {
        Self::new(c[0] - w / 2.0, c[1] - h / 2.0, w, h)
    }

    /// Width.
    pub fn width(&self) -> f64 {
        self.x1 - self.x0
    }

    /// Height.
    pub fn height(&self) -> f64 {
        self.y1 - self.y0
    }

    /// The middle.
    pub fn centre(&self) -> [f64; 2] {
        [(self.x0 + self.x1) / 2.0, (self.y0 + self.y1) / 2.0]
    }

    /// The area both boxes cover (0 when they only touch or are apart).
    pub fn overlap(&self, other: &Bbox) -> f64 {
        let w = self.x1.min(other.x1) - self.x0.max(other.x0);
        let h = self.y1.min(other.y1) - self.y0.max(other.y0);
        if w > 0.0 && h > 0.0 {
            w * h
        } else {
            0.0
        }
    }

    /// Whether this box lies within `bounds` (to a millionth of a unit).
    pub fn inside(&self, bounds: &Bbox) -> bool {
        const E: f64 = 1e-6;
        self.x0 >= bounds.x0 - E
            && self.y0 >= bounds.y0 - E
            && self.x1 <= bounds.x1 + E
            && self.y1 <= bounds.y1 + E
    }

    /// Whether point `p` lies within this box.
    pub fn contains(&self, p: [f64; 2]) -> bool {
        (self.x0..=self.x1).contains(&p[0]) && (self.y0..=self.y1).contains(&p[1])
    }

    /// This box moved (not resized) the least way that puts it inside `bounds`; a box wider
    /// or higher than `bounds` keeps its left or top edge on theirs.
    pub fn moved_into(&self, bounds: &Bbox) -> Bbox {
        let shift = |lo: f64, hi: f64, blo: f64, bhi: f64| {
            if hi > bhi {
                (bhi - hi).max(blo - lo)
            } else if lo < blo {
                blo - lo
            } else {
                0.0
            }
        };
        let dx = shift(self.x0, self.x1, bounds.x0, bounds.x1);
        let dy = shift(self.y0, self.y1, bounds.y0, bounds.y1);
        Bbox {
            x0: self.x0 + dx,
            y0: self.y0 + dy,
            x1: self.x1 + dx,
            y1: self.y1 + dy,
        }
    }

    /// The smallest box covering both.
    pub fn union(&self, other: &Bbox) -> Bbox {
        Bbox {
            x0: self.x0.min(other.x0),
            y0: self.y0.min(other.y0),
            x1: self.x1.max(other.x1),
            y1: self.y1.max(other.y1),
        }
    }

    fn finite(&self) -> bool {
        [self.x0, self.y0, self.x1, self.y1]
            .iter()
            .all(|v| v.is_finite())
    }
}

/// Where a label's box sits beside its anchor.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// Right of the anchor, below it (a handle's name, a point's).
    RightBelow,
    /// Right of the anchor, above it (a boundary point's).
    RightAbove,
    /// Left, below.
    LeftBelow,
    /// Left, above.
    LeftAbove,
    /// Centred above.
    Above,
    /// Centred below.
    Below,
    /// Right, centred vertically.
    Right,
    /// Left, centred vertically.
    Left,
}

/// The sides tried after a label's first box, in order.
pub const ORDER: [Side; 8] = [
    Side::RightBelow,
    Side::RightAbove,
    Side::LeftBelow,
    Side::LeftAbove,
    Side::Above,
    Side::Below,
    Side::Right,
    Side::Left,
];

/// How many rings of [`ORDER`] further out are tried, each one label height beyond the last.
pub const RINGS: usize = 5;

/// The box of a `size` label on `side` of `anchor`, `gap` away from it.
pub fn side_box(anchor: &Bbox, size: [f64; 2], gap: f64, side: Side) -> Bbox {
    let [w, h] = size;
    let [cx, cy] = anchor.centre();
    let (right, left) = (anchor.x1 + gap, anchor.x0 - gap - w);
    let (below, above) = (anchor.y1 + gap, anchor.y0 - gap - h);
    let (x, y) = match side {
        Side::RightBelow => (right, below),
        Side::RightAbove => (right, above),
        Side::LeftBelow => (left, below),
        Side::LeftAbove => (left, above),
        Side::Above => (cx - w / 2.0, above),
        Side::Below => (cx - w / 2.0, below),
        Side::Right => (right, cy - h / 2.0),
        Side::Left => (left, cy - h / 2.0),
    };
    Bbox::new(x, y, w, h)
}

/// One label to place.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Label {
    /// What it names.
    pub anchor: Bbox,
    /// Its box's width and height (the text's, with any backing around it).
    pub size: [f64; 2],
    /// Room between the anchor and the box.
    pub gap: f64,
    /// The box tried first.
    pub first: Bbox,
    /// Whether it may be left out: then it takes its first box if that is free and inside
    /// the bounds, or no box at all (it is never moved away from what it names).
    pub optional: bool,
}

impl Label {
    /// A label tried first on `side` of `anchor`.
    pub fn beside(anchor: Bbox, size: [f64; 2], gap: f64, side: Side) -> Self {
        Self {
            anchor,
            size,
            gap,
            first: side_box(&anchor, size, gap, side),
            optional: false,
        }
    }

    /// A label tried first at box `first` (its old, fixed place), then around `anchor`.
    pub fn at(anchor: Bbox, size: [f64; 2], gap: f64, first: Bbox) -> Self {
        Self {
            anchor,
            size,
            gap,
            first,
            optional: false,
        }
    }

    /// The boxes tried, in order: the first box, [`ORDER`] around the anchor, then the rings.
    pub fn candidates(&self) -> Vec<Bbox> {
        let step = self.size[1].max(1.0);
        let mut out = vec![self.first];
        for ring in 0..=RINGS {
            let gap = self.gap + ring as f64 * step;
            for side in ORDER {
                let b = side_box(&self.anchor, self.size, gap, side);
                if !out.contains(&b) {
                    out.push(b);
                }
            }
        }
        out
    }
}

/// A thin line from what a label names to the box it was given, when the placer had to put the
/// box further from its anchor than one label height: without it, a name moved out of a
/// crowd ("z 0.2" above the grid) reads as another thing's. Runs from the anchor's edge to
/// the box's nearest point.
pub fn leader(label: &Label, placed: &Bbox) -> Option<([f64; 2], [f64; 2])> {
    let a = &label.anchor;
    let dx = (a.x0 - placed.x1).max(placed.x0 - a.x1).max(0.0);
    let dy = (a.y0 - placed.y1).max(placed.y0 - a.y1).max(0.0);
    if dx.hypot(dy) <= label.gap + label.size[1] {
        return None;
    }
    let nearest = |b: &Bbox, p: [f64; 2]| [p[0].clamp(b.x0, b.x1), p[1].clamp(b.y0, b.y1)];
    let to = nearest(placed, a.centre());
    Some((nearest(a, to), to))
}

/// Places `labels` in order (see the module's rules) among `obstacles`, inside `bounds`, and
/// returns each one's box, in the same order: `None` for an optional label with no room at
/// its first box. Optional labels also keep off `dots` (coloured dots, [`dot_box`]), which
/// the others may cover (a cloud of photons would leave them no room).
pub fn place(
    labels: &[Label],
    obstacles: &[Bbox],
    dots: &[Bbox],
    bounds: Bbox,
) -> Vec<Option<Bbox>> {
    let mut placed: Vec<Bbox> = Vec::with_capacity(labels.len());
    let mut out = Vec::with_capacity(labels.len());
    for label in labels {
        let cost = |b: &Bbox, placed: &[Bbox]| -> f64 {
            obstacles
                .iter()
                .chain(placed)
                .map(|o| b.overlap(o))
                .sum::<f64>()
        };
        if label.optional {
            let b = label.first;
            let fits = b.finite()
                && b.inside(&bounds)
                && cost(&b, &placed) == 0.0
                && dots.iter().all(|d| b.overlap(d) == 0.0);
            if fits {
                placed.push(b);
            }
            out.push(fits.then_some(b));
            continue;
        }
        // A point under a handle: its sides are tried around the handle too.
        let centre = label.anchor.centre();
        let grown = Label {
            anchor: obstacles
                .iter()
                .filter(|o| o.contains(centre))
                .fold(label.anchor, |a, o| a.union(o)),
            ..*label
        };
        let candidates: Vec<Bbox> = grown
            .candidates()
            .into_iter()
            .filter(Bbox::finite)
            .collect();
        let inside: Vec<Bbox> = candidates
            .iter()
            .copied()
            .filter(|b| b.inside(&bounds))
            .collect();
        let moved: Vec<Bbox> = candidates
            .iter()
            .filter(|b| !b.inside(&bounds))
            .map(|b| b.moved_into(&bounds))
            .collect();
        let free = inside
            .iter()
            .chain(&moved)
            .find(|b| cost(b, &placed) == 0.0)
            .copied();
        let chosen = free.unwrap_or_else(|| {
            let mut best: Option<(f64, Bbox)> = None;
            for b in inside.iter().chain(&moved) {
                let c = cost(b, &placed);
                if best.is_none_or(|(least, _)| c < least) {
                    best = Some((c, *b));
                }
            }
            best.map_or_else(|| label.first.moved_into(&bounds), |(_, b)| b)
        });
        placed.push(chosen);
        out.push(Some(chosen));
    }
    out
}

/// The side a handle's name is tried first on (painter's coordinates, y down): right below
/// it, or, for a handle whose name must keep off a point (`away`), on the side away from it.
pub fn handle_side(at: [f64; 2], away: Option<[f64; 2]>) -> Side {
    match away {
        None => Side::RightBelow,
        Some(a) => match (a[0] > at[0], a[1] > at[1]) {
            (true, true) => Side::LeftAbove,
            (true, false) => Side::LeftBelow,
            (false, true) => Side::RightAbove,
            (false, false) => Side::RightBelow,
        },
    }
}

/// Room between a label's text and the edge of its backing, x and y, in the painter's units.
pub const PADDING: [f64; 2] = [2.0, 1.0];

/// The size of a handle's, an arrow's or a point's name.
pub const NAME_SIZE: f64 = 15.0;

/// The size of free text on the grid (`Mark::Label`).
pub const TEXT_SIZE: f64 = 14.0;

/// Whether a mark's point can be drawn and labelled: finite, and not absurdly far off (a
/// mark at infinity is left out).
pub fn finite(p: [f64; 2]) -> bool {
    p[0].is_finite() && p[1].is_finite() && p[0].abs() < 1e7 && p[1].abs() < 1e7
}

/// Which of its palette's colours a painter draws a mark's label in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tone {
    /// The ink: free text, and an arrow of no particular role.
    Ink,
    /// An arrow that is a start offset ([`Role::StartOffset`]).
    StartOffset,
    /// An arrow that is an increment ([`Role::Increment`]).
    Increment,
    /// A boundary point ([`Role::Boundary`]).
    Boundary,
    /// Any other point: the current one.
    Current,
}

/// Which side of an arrow, looking along it, its label is tried first. The figure export puts
/// it on the right, the canvas on the left (as each always has).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ArrowSide {
    /// On the arrow's left (the canvas).
    Left,
    /// On the arrow's right (the figure export).
    Right,
}

/// How a mark's label is tried first.
#[derive(Clone, Copy, Debug, PartialEq)]
enum First {
    /// An arrow's: centred on this point, 14 units beside the arrow's middle.
    Centred([f64; 2]),
    /// A point's: on this side of its dot.
    Beside(Side),
    /// Free text's: starting at its point, centred on it vertically (where it always was).
    Right,
}

/// A mark's label, to be measured by its painter ([`MarkLabel::request`] then asks the
/// placer for a box of that size).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MarkLabel<'a> {
    /// Its text.
    pub text: &'a str,
    /// Its size ([`NAME_SIZE`] or [`TEXT_SIZE`]).
    pub size: f64,
    /// Its colour.
    pub tone: Tone,
    /// What it names: an arrow's middle, a point's dot, free text's point.
    anchor: Bbox,
    first: First,
    /// A tag's: left out where it does not fit (see [`Label::optional`]).
    optional: bool,
}

impl MarkLabel<'_> {
    /// The label to place, its text measured `size` (with the backing's padding, [`PADDING`]).
    pub fn request(&self, size: [f64; 2]) -> Label {
        let anchor = self.anchor;
        let label = match self.first {
            First::Centred(at) => Label::at(anchor, size, 6.0, Bbox::centred(at, size[0], size[1])),
            First::Beside(side) => Label::beside(anchor, size, 2.0, side),
            First::Right => Label::at(anchor, size, 2.0, side_box(&anchor, size, 0.0, Side::Right)),
        };
        Label {
            optional: self.optional,
            ..label
        }
    }
}

/// The box of a [`Mark::Dot`] as drawn (`screen` maps device coordinates to the painter's,
/// `scale` is one device unit there; a dot is drawn at least 2 across), which tags keep off.
pub fn dot_box(mark: &Mark, screen: impl Fn([f64; 2]) -> [f64; 2], scale: f64) -> Option<Bbox> {
    match *mark {
        Mark::Dot { at, radius, .. } if finite(at) && radius.is_finite() => {
            Some(Bbox::around(screen(at), (radius * scale).max(2.0)))
        }
        _ => None,
    }
}

/// The label `mark` carries, if it has one and it is shown, and what no label may cover (a
/// point's dot; an outlined pixel and the half cell around it), for either painter: `screen` maps device coordinates to the painter's,
/// `shown` says whether a painter's point is on what is shown of the grid, `dot` is a point
/// mark's radius there, and `side` is the side of an arrow its label is tried first on.
pub fn mark_label<'a>(
    mark: &'a Mark,
    screen: impl Fn([f64; 2]) -> [f64; 2],
    shown: impl Fn([f64; 2]) -> bool,
    dot: f64,
    side: ArrowSide,
) -> (Option<MarkLabel<'a>>, Option<Bbox>) {
    let label = |text, size, tone, anchor, first| MarkLabel {
        text,
        size,
        tone,
        anchor,
        first,
        optional: false,
    };
    match *mark {
        Mark::Arrow {
            from,
            to,
            label: text,
            role,
        } => {
            if text.is_empty() || !(finite(from) && finite(to)) {
                return (None, None);
            }
            let (a, b) = (screen(from), screen(to));
            let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
            let len = dx.hypot(dy);
            let mid = [a[0] + dx / 2.0, a[1] + dy / 2.0];
            if len < 1.0 || !shown(mid) {
                return (None, None);
            }
            let (ux, uy) = (dx / len, dy / len);
            let at = match side {
                ArrowSide::Right => [mid[0] - uy * 14.0, mid[1] + ux * 14.0],
                ArrowSide::Left => [mid[0] + uy * 14.0, mid[1] - ux * 14.0],
            };
            let tone = match role {
                Role::StartOffset => Tone::StartOffset,
                Role::Increment => Tone::Increment,
                _ => Tone::Ink,
            };
            let anchor = Bbox::around(mid, 0.0);
            (
                Some(label(text, NAME_SIZE, tone, anchor, First::Centred(at))),
                None,
            )
        }
        Mark::Point {
            at,
            label: text,
            role,
        } => {
            if !finite(at) {
                return (None, None);
            }
            let c = screen(at);
            if !shown(c) {
                return (None, None);
            }
            let dot = Bbox::around(c, dot);
            if text.is_empty() {
                return (None, Some(dot));
            }
            let (side, tone) = if role == Role::Boundary {
                (Side::RightAbove, Tone::Boundary)
            } else {
                (Side::RightBelow, Tone::Current)
            };
            let first = First::Beside(side);
            (Some(label(text, NAME_SIZE, tone, dot, first)), Some(dot))
        }
        Mark::Label { at, ref text } | Mark::Tag { at, ref text } => {
            if text.is_empty() || !finite(at) {
                return (None, None);
            }
            let c = screen(at);
            if !shown(c) {
                return (None, None);
            }
            let anchor = Bbox::around(c, 0.0);
            let text = MarkLabel {
                optional: matches!(mark, Mark::Tag { .. }),
                ..label(text, TEXT_SIZE, Tone::Ink, anchor, First::Right)
            };
            (Some(text), None)
        }
        // The pixel the step works on, and half a cell around it (where its short arrows start: a
        // fragment's n, l and r): no label may sit on it.
        Mark::PixelOutline { x, y } => {
            let (x, y) = (x as f64, y as f64);
            let [a, b] = [screen([x - 1.0, y - 1.0]), screen([x + 1.0, y + 1.0])];
            let area = Bbox {
                x0: a[0].min(b[0]),
                y0: a[1].min(b[1]),
                x1: a[0].max(b[0]),
                y1: a[1].max(b[1]),
            };
            (
                None,
                (area.finite() && shown(area.centre())).then_some(area),
            )
        }
        _ => (None, None),
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_label_moved_away_gets_a_leader_and_one_beside_its_anchor_none() {
        let anchor = Bbox::around([50.0, 50.0], 5.0);
        let label = Label::beside(anchor, [30.0, 12.0], 2.0, Side::RightBelow);
        // Beside it: no line.
        assert_eq!(leader(&label, &label.first), None);
        // Forty units above: a line from the anchor's top edge to the box's bottom.
        let far = Bbox::new(40.0, -10.0, 30.0, 12.0);
        let (from, to) = leader(&label, &far).expect("a leader");
        assert_eq!(from, [50.0, 45.0]);
        assert_eq!(to, [50.0, 2.0]);
    }

    use super::*;

    const BOUNDS: Bbox = Bbox {
        x0: 0.0,
        y0: 0.0,
        x1: 200.0,
        y1: 100.0,
    };

    fn label_at(x: f64, y: f64) -> Label {
        Label::beside(
            Bbox::around([x, y], 4.0),
            [30.0, 12.0],
            2.0,
            Side::RightBelow,
        )
    }

    /// The boxes of labels none of which is optional: every one is placed.
    fn place(labels: &[Label], obstacles: &[Bbox], bounds: Bbox) -> Vec<Bbox> {
        super::place(labels, obstacles, &[], bounds)
            .into_iter()
            .map(|b| b.expect("a label that is not optional is always placed"))
            .collect()
    }

    #[test]
    fn an_optional_label_takes_its_first_box_or_none_and_never_moves() {
        let tag = |x, y| Label {
            optional: true,
            ..label_at(x, y)
        };
        let first = Bbox::new(56.0, 56.0, 30.0, 12.0);
        // Free: its first box, as a plain label would have.
        assert_eq!(
            super::place(&[tag(50.0, 50.0)], &[], &[], BOUNDS),
            vec![Some(first)]
        );
        // Taken by a label placed before it, or covering an obstacle: left out, where a plain
        // label would have moved.
        let got = super::place(&[label_at(50.0, 50.0), tag(50.0, 50.0)], &[], &[], BOUNDS);
        assert_eq!(got, vec![Some(first), None]);
        let handle = Bbox::around([70.0, 62.0], 10.0);
        assert_eq!(
            super::place(&[tag(50.0, 50.0)], &[handle], &[], BOUNDS),
            vec![None]
        );
        // Sticking out of the bounds: left out, not moved in.
        assert_eq!(
            super::place(&[tag(195.0, 50.0)], &[], &[], BOUNDS),
            vec![None]
        );
        // One left out takes no room: the label after it gets that box.
        let got = super::place(
            &[tag(50.0, 50.0), label_at(50.0, 50.0)],
            &[handle],
            &[],
            BOUNDS,
        );
        // (right-above, as it is alone: obstacles_are_avoided)
        assert_eq!(got, vec![None, Some(Bbox::new(56.0, 32.0, 30.0, 12.0))]);
        // A dot under its first box: left out; a plain label covers the dot as it may.
        let dot = [Bbox::around([60.0, 62.0], 3.0)];
        assert_eq!(
            super::place(&[tag(50.0, 50.0)], &[], &dot, BOUNDS),
            vec![None]
        );
        let plain = super::place(&[label_at(50.0, 50.0)], &[], &dot, BOUNDS);
        assert_eq!(plain, vec![Some(first)]);
    }

    #[test]
    fn a_free_label_keeps_its_first_box() {
        let got = place(&[label_at(50.0, 50.0)], &[], BOUNDS);
        // Right of the dot's box (54) by the gap, below it (54) by the gap.
        assert_eq!(got, vec![Bbox::new(56.0, 56.0, 30.0, 12.0)]);
    }

    #[test]
    fn two_labels_on_one_point_do_not_overlap() {
        let got = place(&[label_at(50.0, 50.0), label_at(50.0, 50.0)], &[], BOUNDS);
        assert_eq!(got[0], Bbox::new(56.0, 56.0, 30.0, 12.0));
        // The second takes the next side in the order: right, above (46 − 2 − 12 = 32).
        assert_eq!(got[1], Bbox::new(56.0, 32.0, 30.0, 12.0));
        assert_eq!(got[0].overlap(&got[1]), 0.0);
    }

    #[test]
    fn obstacles_are_avoided() {
        // A handle right-below the point: the label goes right-above.
        let handle = Bbox::around([70.0, 62.0], 10.0);
        let got = place(&[label_at(50.0, 50.0)], &[handle], BOUNDS);
        assert_eq!(got[0], Bbox::new(56.0, 32.0, 30.0, 12.0));
    }

    #[test]
    fn a_point_under_a_handle_is_labelled_beside_the_handle() {
        // The handle's circle (box 40..60) covers the point at 50: the point's label is tried
        // around the circle's box, not the dot's, once its first box (over the circle) is
        // found taken.
        let handle = Bbox::around([50.0, 50.0], 10.0);
        let got = place(&[label_at(50.0, 50.0)], &[handle], BOUNDS);
        // Right-below the circle's box: 60 + 2.
        assert_eq!(got[0], Bbox::new(62.0, 62.0, 30.0, 12.0));
    }

    #[test]
    fn a_label_at_the_edge_is_moved_in_never_cut() {
        // At the right edge: right-below and right-above stick out; left-below is free
        // (the dot's left edge 191, less the gap 2 and the width 30).
        let got = place(&[label_at(195.0, 50.0)], &[], BOUNDS);
        assert_eq!(got[0], Bbox::new(159.0, 56.0, 30.0, 12.0));
        assert!(got[0].inside(&BOUNDS));
        // In a corner too small for any side, the box is moved inside.
        let tight = Bbox::new(0.0, 0.0, 32.0, 14.0);
        let got = place(&[label_at(16.0, 7.0)], &[], tight);
        assert!(got[0].inside(&tight), "{:?}", got[0]);
    }

    #[test]
    fn with_no_free_room_the_least_overlap_wins() {
        // Bounds just the size of one label: everything overlaps the first; the second still
        // stays inside.
        let tight = Bbox::new(0.0, 0.0, 40.0, 30.0);
        let got = place(&[label_at(5.0, 5.0), label_at(5.0, 5.0)], &[], tight);
        for b in &got {
            assert!(b.inside(&tight), "{b:?}");
        }
        let area = got[0].overlap(&got[1]);
        assert!(area < 30.0 * 12.0, "{area}");
    }

    #[test]
    fn candidates_start_with_the_first_box_and_have_no_repeats() {
        let l = label_at(0.0, 0.0);
        let c = l.candidates();
        assert_eq!(c[0], l.first);
        assert_eq!(c.len(), ORDER.len() * (RINGS + 1));
        for (i, a) in c.iter().enumerate() {
            assert!(!c[i + 1..].contains(a));
        }
    }

    #[test]
    fn moved_into_keeps_the_size() {
        let b = Bbox::new(190.0, -5.0, 30.0, 12.0).moved_into(&BOUNDS);
        assert_eq!(b, Bbox::new(170.0, 0.0, 30.0, 12.0));
    }

    #[test]
    fn a_marks_label_is_tried_first_beside_it_and_a_points_dot_is_an_obstacle() {
        use crate::lessons::{Mark, Role};
        let screen = |p: [f64; 2]| [p[0] * 10.0, 100.0 - p[1] * 10.0];
        let shown = |p: [f64; 2]| BOUNDS.contains(p);
        // An arrow to the right (on the screen too): 14 units below its middle for the figure,
        // above it for the canvas.
        let arrow = Mark::arrow([1.0, 5.0], [5.0, 5.0], "dx", Role::Increment);
        let first = |side| {
            let (label, dot) = mark_label(&arrow, screen, shown, 4.0, side);
            assert_eq!(dot, None);
            let label = label.expect("a label");
            assert_eq!((label.text, label.tone), ("dx", Tone::Increment));
            label.request([20.0, 10.0]).first.centre()
        };
        assert_eq!(first(ArrowSide::Right), [30.0, 64.0]);
        assert_eq!(first(ArrowSide::Left), [30.0, 36.0]);
        // A point: its dot is an obstacle even when it has no label, and one off the grid has
        // neither.
        let point = |at, label| Mark::Point {
            at,
            label,
            role: Role::Current,
        };
        let (bare, off) = (point([2.0, 2.0], ""), point([2.0, 20.0], "p"));
        let (label, dot) = mark_label(&bare, screen, shown, 4.0, ArrowSide::Right);
        assert_eq!((label, dot), (None, Some(Bbox::around([20.0, 80.0], 4.0))));
        let (label, dot) = mark_label(&off, screen, shown, 4.0, ArrowSide::Right);
        assert_eq!((label, dot), (None, None));
    }
}
