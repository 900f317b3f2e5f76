//! A value clamped to a range before it is shown or written (a colour channel past 1, a fog
//! factor past 1): recorded beside the clamped variable, only where the clamp changed it, so
//! that the step's sentence says so and a student checking the line's formula by hand finds the
//! formula's own value too.

use super::format::fmt_num;

/// What a clamp did to one variable.
#[derive(Clone, Debug, PartialEq)]
pub struct Clamp {
    /// The clamped variable's name ("colour", "f").
    pub of: &'static str,
    /// The components' names (`r`, `g`, `b`), or none for a single number.
    pub labels: &'static [&'static str],
    /// The values the formula gives, before the clamp.
    pub raw: Vec<f64>,
    /// The range clamped to.
    pub lo: f64,
    /// The range's top.
    pub hi: f64,
}

impl Clamp {
    /// The clamp of the number `raw` (variable `of`) to `[lo, hi]`, if it changes it.
    pub fn num(of: &'static str, raw: f64, lo: f64, hi: f64) -> Option<Self> {
        Self::of_values(of, &[], vec![raw], lo, hi)
    }

    /// The clamp of colour `raw` (variable `of`) to `[0, 1]`, if it changes a channel.
    pub fn rgb(of: &'static str, raw: [f64; 3]) -> Option<Self> {
        Self::of_values(of, super::RGB, raw.to_vec(), 0.0, 1.0)
    }

    fn of_values(
        of: &'static str,
        labels: &'static [&'static str],
        raw: Vec<f64>,
        lo: f64,
        hi: f64,
    ) -> Option<Self> {
        raw.iter().any(|&v| v < lo || v > hi).then_some(Self {
            of,
            labels,
            raw,
            lo,
            hi,
        })
    }

    /// The values after the clamp.
    pub fn clamped(&self) -> Vec<f64> {
        self.raw.iter().map(|v| v.clamp(self.lo, self.hi)).collect()
    }

    /// The components the clamp changed: name (empty for a number), before, after.
    fn changed(&self) -> Vec<(&'static str, f64, f64)> {
        self.raw
            .iter()
            .enumerate()
            .filter(|(_, &v)| v < self.lo || v > self.hi)
            .map(|(k, &v)| {
                (
                    self.labels.get(k).copied().unwrap_or(""),
                    v,
                    v.clamp(self.lo, self.hi),
                )
            })
            .collect()
    }

    fn range(&self) -> String {
        format!("[{}, {}]", fmt_num(self.lo), fmt_num(self.hi))
    }
}

/// The variable's text: the formula's values, and the range they were clamped to.
pub fn fmt_clamp(c: &Clamp) -> String {
    let values: Vec<String> = if c.labels.is_empty() {
        c.raw.iter().map(|v| fmt_num(*v)).collect()
    } else {
        c.labels
            .iter()
            .zip(&c.raw)
            .map(|(l, v)| format!("{l} {}", fmt_num(*v)))
            .collect()
    };
    format!("{}, then clamped to {}", values.join("  "), c.range())
}

/// What the step's sentence says of a clamp: which components it changed, from what to what.
pub fn clamp_sentence(c: &Clamp) -> String {
    let parts: Vec<String> = c
        .changed()
        .into_iter()
        .map(|(l, from, to)| {
            let l = if l.is_empty() {
                String::new()
            } else {
                format!("{l} ")
            };
            format!("{l}{} becomes {}", fmt_num(from), fmt_num(to))
        })
        .collect();
    format!(
        "{} is clamped to {}: {}.",
        c.of,
        c.range(),
        parts.join(", ")
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_clamp_is_recorded_only_where_it_changes_a_value() {
        assert_eq!(Clamp::rgb("colour", [0.2, 1.0, 0.0]), None);
        let c = Clamp::rgb("colour", [1.4999, 0.5, -0.25]).expect("clamped");
        assert_eq!(c.clamped(), vec![1.0, 0.5, 0.0]);
        assert_eq!(
            clamp_sentence(&c),
            "colour is clamped to [0, 1]: r 1.4999 becomes 1, b −0.25 becomes 0."
        );
        let f = Clamp::num("f", 1.145, 0.0, 1.0).expect("clamped");
        assert_eq!(
            clamp_sentence(&f),
            "f is clamped to [0, 1]: 1.145 becomes 1."
        );
        assert_eq!(fmt_clamp(&f), "1.145, then clamped to [0, 1]");
    }
}
