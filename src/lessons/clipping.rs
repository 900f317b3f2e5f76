//! Lesson `clipping`: §1.8, rasterization-time clipping, the naive DDA beside the clipped one.

use super::line_inputs::{dda_marks, LineInputs};
use super::params::parse_choice;
use super::{dda_line, fixed, join, line, About, Lesson, ListingLine, Mark, Param, Version};
use crate::algo::dda_line::{dda_line_with, Clip};
use crate::trace::{Step, Trace};

const VARIANTS: &[&str] = &["naive", "clipped"];

/// Algorithm 1.1 as §1.4.1 prints it: every column, on the screen or not.
pub const NAIVE: [ListingLine; 17] = join(
    dda_line::SETUP,
    [
        fixed(
            12,
            0,
            "dp0 ⇐ (⌈p1_i⌉ − p1_i) dp",
            "§1.4.1's start: the first whole column, wherever it is. §1.8 replaces it with \
             the first column on the screen.",
        ),
        line(13, 0, "q ⇐ p1 + dp0"),
        fixed(
            14,
            0,
            "while q_i < p2_i do",
            "No stop at the screen's edge: the work grows with the line, not the screen. Far \
             out, q_i + 1 = q_i in floating point and the loop would never end (§1.8); the app \
             stops it there, and after a million fragments.",
        ),
        line(0, 1, "— q_i is already whole; only q_j is rounded"),
        fixed(
            16,
            1,
            "plotPixel(round(q_x), round(q_y), q colour)",
            "Every fragment is made; those off the screen are thrown away here, after the work \
             of making them (counted in the variables).",
        )
        .writes(),
        line(17, 1, "q ⇐ q + dp"),
    ],
);

/// The clipping lesson: one line, far longer than the screen, drawn naively or clipped.
#[derive(Clone, Debug, PartialEq)]
pub struct Clipping {
    /// The end points, colours and screen.
    pub inputs: LineInputs,
    /// Which version runs.
    pub clip: Clip,
}

impl Default for Clipping {
    fn default() -> Self {
        Self {
            inputs: LineInputs {
                p0: [-60.0, -27.5],
                p1: [20.5, 12.75],
                ..LineInputs::default()
            },
            clip: Clip::Naive,
        }
    }
}

/// The lesson's fixed facts.
const ABOUT: About = About {
    id: "clipping",
    section: "1.8",
    title: "Rasterization-time clipping",
    resizable: true,
    listed_by: &["variant"],
    versions: &[
        Version {
            caption: "Algorithm 1.1, unclipped (§1.4.1)",
            listing: &NAIVE,
        },
        Version {
            caption: "Algorithm 1.1 with §1.8's clipped dp0 and early stop",
            listing: &dda_line::LISTING,
        },
    ],
    notes: &[
        "p1 is far off the screen. naive: every column from ⌈p1_x⌉ is stepped and its \
         fragment made, then thrown away; compare 'fragments made' with 'off the screen, \
         thrown away'.",
        "clipped: dp0 jumps straight to column 0 and the loop stops at the screen's edge, \
         so nothing off the screen in i is ever made; the same pixels are written.",
        "In j the line is not clipped: a fragment above or below the screen is still made \
         and skipped (ERRATA 21).",
    ],
};

impl Lesson for Clipping {
    fn about(&self) -> &'static About {
        &ABOUT
    }
    fn params(&self) -> Vec<Param> {
        let mut p = self.inputs.params();
        p.push(Param::choice(
            "variant",
            match self.clip {
                Clip::Naive => "naive",
                Clip::Screen => "clipped",
            },
            VARIANTS,
            "naive: every column from ⌈p1_i⌉, off-screen fragments thrown away; clipped: dp0 jumps to the screen",
        ));
        p
    }
    fn set_param(&mut self, name: &str, text: &str) -> Result<(), String> {
        if name == "variant" {
            self.clip = match parse_choice(name, text, VARIANTS)? {
                "clipped" => Clip::Screen,
                _ => Clip::Naive,
            };
            return Ok(());
        }
        self.inputs.set(name, text)
    }
    fn screen(&self) -> crate::algo::Screen {
        self.inputs.screen()
    }
    fn record(&self, mut trace: Trace) -> Trace {
        let (p1, p2) = self.inputs.points();
        dda_line_with(p1, p2, self.screen(), self.clip, &mut trace);
        trace
    }
    fn handles(&self) -> Vec<super::Handle> {
        self.inputs.handles()
    }
    fn drag(&mut self, index: usize, to: [f64; 2]) {
        self.inputs.drag(index, to);
    }
    fn marks(&self, step: &Step) -> Vec<Mark> {
        dda_marks(&self.inputs, step)
    }
}
