//! A decision made exactly where the listing's floating-point arithmetic would have made it
//! otherwise (DESIGN: exact decisions, shown floats).
//!
//! The rasterizers decide every rounding, span end and crossing exactly for the given inputs
//! (`crate::algo::exact`). The variables still show the values the listing computes in floating
//! point; where such a value lies on the other side of the boundary from the exact one, the step
//! records a [`Decision`] and its sentence says so, with both values ([`decision_sentence`]).

use std::cmp::Ordering;

use super::format::{every_digit, fmt_num, fmt_pixel};

/// Which rule turned the value into pixels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Rule {
    /// `⌊v + ½⌋`: the pixel whose half-open square `[m − ½, m + ½)` holds `v`; the boundary is
    /// a half.
    Round,
    /// A span's first pixel, `⌈v⌉`: a centre exactly on a left edge is in; the boundary is a
    /// whole number.
    Start,
    /// A span's end: the pixels below `v`, so `⌈v⌉` is the first one out (a centre exactly on a
    /// right edge is out); the boundary is a whole number.
    End,
    /// The last row a segment reaches before an end it leaves out: the largest `m` with
    /// `m − ½ < v`; the boundary is a half.
    Last,
}

/// One decision that the exact value and the listing's floating-point value make differently,
/// or (for [`Rule::Round`]) an exact half, which the rule settles upwards.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Decision {
    /// The rule that decided.
    pub rule: Rule,
    /// The value as the listing computes it, in floating point.
    pub float: f64,
    /// The half or whole number between the exact value and the float one (or the half the
    /// exact value is, when both decide alike).
    pub boundary: f64,
    /// Where the exact value lies against `boundary`.
    pub exact: Ordering,
    /// The pixel the exact decision writes and the float one would not.
    pub exact_pixel: Option<(i64, i64)>,
    /// The pixel the float decision would write and the exact one does not.
    pub float_pixel: Option<(i64, i64)>,
}

impl Decision {
    /// The whole number the exact decision gives.
    pub fn exact_result(&self) -> f64 {
        let b = self.boundary;
        match self.rule {
            Rule::Round => {
                if self.exact == Ordering::Less {
                    b - 0.5
                } else {
                    b + 0.5
                }
            }
            Rule::Start | Rule::End => {
                if self.exact == Ordering::Greater {
                    b + 1.0
                } else {
                    b
                }
            }
            Rule::Last => {
                if self.exact == Ordering::Greater {
                    b + 0.5
                } else {
                    b - 0.5
                }
            }
        }
    }

    /// The whole number the float decision gives.
    pub fn float_result(&self) -> f64 {
        let f = self.float;
        match self.rule {
            Rule::Round => (f + 0.5).floor(),
            Rule::Start | Rule::End => f.ceil(),
            Rule::Last => (f + 0.5).ceil() - 1.0,
        }
    }

    /// Whether the two decisions differ (else this is an exact half both round alike).
    pub fn differs(&self) -> bool {
        self.exact_result() != self.float_result()
    }
}

/// The exact value against the boundary, in words: "exactly 9.5", "a little below 26".
fn exact_words(d: &Decision) -> String {
    let b = fmt_num(d.boundary);
    match d.exact {
        Ordering::Equal => format!("exactly {b}"),
        Ordering::Less => format!("a little below {b} (exactly)"),
        Ordering::Greater => format!("a little above {b} (exactly)"),
    }
}

/// What the value of a [`Decision`] reads in the variables: the exact value against the
/// boundary, and the float value with every digit.
pub fn fmt_decision(d: &Decision) -> String {
    if d.differs() {
        format!(
            "{}; in floating point {}",
            exact_words(d),
            every_digit(d.float)
        )
    } else {
        format!("{}: halfway, rounds up", exact_words(d))
    }
}

/// What the sentence under the canvas says of the decision `d` recorded as the variable
/// `name` ("q_j, exactly": the words before the comma name the value).
pub fn decision_sentence(name: &str, d: &Decision) -> String {
    let what = name.split(',').next().unwrap_or("the value").trim();
    let e = fmt_num(d.exact_result());
    if !d.differs() {
        return format!(
            "{what} = {} is exactly halfway between two pixels: ⌊v + ½⌋ takes the upper one, \
             {e}.",
            fmt_num(d.boundary)
        );
    }
    let f = fmt_num(d.float_result());
    let rule = match d.rule {
        Rule::Round => format!("⌊{what} + ½⌋ gives {e}"),
        Rule::Start => {
            format!("⌈{what}⌉ = {e} is the first pixel in (a centre on a left edge is in)")
        }
        Rule::End => {
            format!("the pixels stop before ⌈{what}⌉ = {e} (a centre on a right edge is out)")
        }
        Rule::Last => format!("the last row it reaches before its excluded end is {e}"),
    };
    let pixels = match (d.exact_pixel, d.float_pixel) {
        (Some(p), Some(q)) => format!(
            ": pixel {} instead of {}",
            fmt_pixel(q.0, q.1),
            fmt_pixel(p.0, p.1)
        ),
        (Some(p), None) => format!(" and leave pixel {} out", fmt_pixel(p.0, p.1)),
        (None, Some(q)) => format!(" and also write pixel {}", fmt_pixel(q.0, q.1)),
        (None, None) => String::new(),
    };
    format!(
        "{what} is {}, so {rule}; the listing's floating-point arithmetic makes it {}, which \
         would give {f}{pixels}.",
        exact_words(d),
        every_digit(d.float)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The example: (11, 33) → (8, 19) at y = 26.
    #[test]
    fn a_half_the_floats_send_down_is_said_with_both_values() {
        let d = Decision {
            rule: Rule::Round,
            float: 9.499_999_999_999_998,
            boundary: 9.5,
            exact: Ordering::Equal,
            exact_pixel: Some((10, 26)),
            float_pixel: Some((9, 26)),
        };
        assert!(d.differs());
        let s = decision_sentence("q_j, exactly", &d);
        assert_eq!(
            s,
            "q_j is exactly 9.5, so ⌊q_j + ½⌋ gives 10; the listing's floating-point arithmetic \
             makes it 9.499999999999998, which would give 9: pixel (9, 26) instead of (10, 26)."
        );
    }

    #[test]
    fn an_exact_half_both_round_alike_is_halfway() {
        let d = Decision {
            rule: Rule::Round,
            float: 0.5,
            boundary: 0.5,
            exact: Ordering::Equal,
            exact_pixel: None,
            float_pixel: None,
        };
        assert!(!d.differs());
        assert!(decision_sentence("q_j, exactly", &d).contains("exactly halfway"));
    }

    #[test]
    fn each_rule_gives_its_whole_number() {
        let (up, half) = (26.000_000_000_000_004, 21.499_999_999_999_996);
        // (rule, float, boundary, exact against it) → (exact result, float result)
        for (rule, float, boundary, exact, results) in [
            (Rule::Start, up, 26.0, Ordering::Equal, (26.0, 27.0)),
            (Rule::End, up, 26.0, Ordering::Less, (26.0, 27.0)),
            (Rule::Last, half, 21.5, Ordering::Greater, (22.0, 21.0)),
            (Rule::Last, 21.5, 21.5, Ordering::Equal, (21.0, 21.0)),
            (Rule::Round, 9.5, 9.5, Ordering::Equal, (10.0, 10.0)),
        ] {
            let d = Decision {
                rule,
                float,
                boundary,
                exact,
                exact_pixel: None,
                float_pixel: None,
            };
            assert_eq!((d.exact_result(), d.float_result()), results, "{d:?}");
        }
    }
}
