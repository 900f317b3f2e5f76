//! Which layout the app takes, decided in one place from the space it has (in points, not
//! device pixels), whether the input is touch, and lecture mode. Every panel asks this module;
//! none measures the screen on its own.
//!
//! The layouts, canvas first in each:
//! - **Wide** (landscape, at least [`WIDE_WIDTH`] points): the listing, variables and notes in a
//!   resizable panel beside the canvas, at most [`SIDE_SHARE`] of the width by default.
//! - **Narrow** (portrait, or landscape under [`WIDE_WIDTH`]): the canvas at full width. In
//!   portrait the listing, variables, notes and inputs are tabs under it; in landscape they are a
//!   panel that slides over from the right and back (closed at first). While the listing is not
//!   in view, the current listing line is shown under the canvas.
//! - **Phone** (under [`PHONE_WIDTH`] wide, or under [`PHONE_HEIGHT`] high): the canvas at full
//!   width; under it the step's sentence, the current listing line, the timeline with large
//!   buttons in one short row, then the tabs; the top bar keeps the lesson picker and puts the
//!   rest in one menu. Held sideways, the sentence, timeline and tabs stand in a column beside
//!   the canvas, which keeps the full height.
//! - **Lecture mode** keeps the listing out of the way (the current line stays, large) so that
//!   the grid has most of the screen, whatever the size.
//!
//! On touch every control is at least [`TOUCH_TARGET`] points on a side.

/// Under this width (points) the app takes the phone layout.
pub const PHONE_WIDTH: f32 = 600.0;
/// Under this height (points), as on a phone held sideways, the app takes the phone layout too.
pub const PHONE_HEIGHT: f32 = 480.0;
/// From this width (points), in landscape, the listing goes beside the canvas.
pub const WIDE_WIDTH: f32 = 1100.0;
/// The most of the width the side panel takes by default.
pub const SIDE_SHARE: f32 = 0.4;
/// The side panel's default width, when that is under [`SIDE_SHARE`] of the width.
pub const SIDE_WIDTH: f32 = 480.0;
/// The side of the smallest control on a touch screen (CSS pixels at zoom 1: Apple's and
/// WCAG 2.5.5's 44).
pub const TOUCH_TARGET: f32 = 44.0;

/// The three layouts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Form {
    /// The listing beside the canvas.
    Wide,
    /// The canvas at full width, the listing under it or sliding over.
    Narrow,
    /// A phone: the canvas, then the step, then tabs.
    Phone,
}

impl Form {
    /// The name the page's test reads (`pixelstep_layout`).
    pub fn name(self) -> &'static str {
        match self {
            Self::Wide => "wide",
            Self::Narrow => "narrow",
            Self::Phone => "phone",
        }
    }
}

/// Where the listing, variables, notes and inputs go.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Panels {
    /// A panel on the right of the canvas: its default and largest widths (points).
    Beside {
        /// The width it opens at.
        width: f32,
        /// The widest it can be dragged to.
        max: f32,
    },
    /// Tabs under the canvas; an open tab takes at most `height` points (what the grid
    /// leaves, but at least a quarter of the screen).
    Tabs {
        /// The most an open tab takes.
        height: f32,
    },
}

/// The layout for one frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Layout {
    /// Which of the three layouts.
    pub form: Form,
    /// Where the listing and variables go.
    pub panels: Panels,
    /// Whether they are shown until the user opens or closes them.
    pub panels_open: bool,
    /// The top bar shows the lesson picker and one menu, instead of every control.
    pub compact_bar: bool,
    /// The smallest side of a control (points): [`TOUCH_TARGET`] on touch, else 0.
    pub target: f32,
    /// The line of keyboard hints under the timeline (not on touch, not on a phone, not in
    /// lecture mode, where every point of height goes to the grid).
    pub key_hints: bool,
    /// The timeline in one short row (a phone, lecture mode): short labels, the speed in the
    /// menu.
    pub compact_steps: bool,
    /// The step's sentence, the timeline and the tabs in a column beside the canvas instead of
    /// under it (a phone held sideways has no height to spare).
    pub steps_beside: bool,
    /// The room around the canvas (points): less where every point counts.
    pub margin: f32,
}

impl Layout {
    /// The layout for `width × height` points of space, on a touch screen or not, in lecture
    /// mode or not.
    pub fn decide(width: f32, height: f32, touch: bool, lecture: bool) -> Self {
        let (width, height) = (finite(width), finite(height));
        let form = if width < PHONE_WIDTH || height < PHONE_HEIGHT {
            Form::Phone
        } else if width >= WIDE_WIDTH && width > height {
            Form::Wide
        } else {
            Form::Narrow
        };
        let portrait = height >= width;
        let beside = Panels::Beside {
            width: SIDE_WIDTH.min(SIDE_SHARE * width),
            max: 0.6 * width,
        };
        let tabs = Panels::Tabs {
            height: 0.5 * height,
        };
        let (panels, panels_open) = match form {
            Form::Wide => (beside, !lecture),
            Form::Narrow if portrait => (tabs, !lecture),
            Form::Narrow => (beside, false),
            Form::Phone => (tabs, portrait && !lecture),
        };
        Self {
            form,
            panels,
            panels_open,
            compact_bar: form != Form::Wide,
            target: if touch { TOUCH_TARGET } else { 0.0 },
            key_hints: !touch && !lecture && form != Form::Phone,
            compact_steps: form == Form::Phone || lecture,
            steps_beside: form == Form::Phone && !portrait,
            margin: if form == Form::Wide && !lecture {
                8.0
            } else {
                2.0
            },
        }
    }

    /// The smallest size a control takes: `target` on each side.
    pub fn min_size(&self) -> [f32; 2] {
        [self.target, self.target]
    }
}

/// A size that is not a finite number counts as none.
fn finite(v: f32) -> f32 {
    if v.is_finite() {
        v.max(0.0)
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_screen_gets_its_layout() {
        let form = |w, h, lecture| Layout::decide(w, h, false, lecture).form;
        assert_eq!(form(390.0, 844.0, false), Form::Phone, "phone");
        assert_eq!(
            form(844.0, 390.0, false),
            Form::Phone,
            "phone held sideways"
        );
        assert_eq!(form(768.0, 1024.0, false), Form::Narrow, "tablet portrait");
        assert_eq!(form(1024.0, 768.0, false), Form::Narrow, "tablet landscape");
        assert_eq!(form(1280.0, 800.0, false), Form::Wide, "laptop");
        assert_eq!(form(1920.0, 1080.0, false), Form::Wide, "desktop");
        assert_eq!(form(1200.0, 1600.0, false), Form::Narrow, "a tall window");
        assert_eq!(
            form(f32::NAN, 800.0, false),
            Form::Phone,
            "no size: the smallest"
        );
    }

    #[test]
    fn the_side_panel_takes_at_most_forty_percent_by_default() {
        for w in [1100.0, 1280.0, 1920.0, 3840.0] {
            let l = Layout::decide(w, 800.0, false, false);
            let Panels::Beside { width, .. } = l.panels else {
                panic!("{w}: not beside");
            };
            assert!(width <= SIDE_SHARE * w + 1e-3, "{w}: {width}");
            assert!(l.panels_open);
        }
    }

    #[test]
    fn lecture_mode_keeps_the_listing_out_of_the_grids_way() {
        for (w, h) in [(731.0, 548.0), (914.0, 514.0), (1371.0, 771.0)] {
            let l = Layout::decide(w, h, false, true);
            assert!(!l.panels_open, "{w}×{h}: {l:?}");
        }
    }

    #[test]
    fn touch_makes_every_control_a_finger_wide() {
        assert_eq!(Layout::decide(390.0, 844.0, true, false).target, 44.0);
        assert_eq!(Layout::decide(1280.0, 800.0, false, false).target, 0.0);
        assert!(!Layout::decide(1280.0, 800.0, true, false).key_hints);
    }
}
