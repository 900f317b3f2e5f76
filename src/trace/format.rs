//! Values as a student reads them: numbers ([`fmt_num`]), pixels, variables ([`fmt_value`]),
//! and what a step says of a value that lies near a half when rounded ([`tie_sentence`]).

use super::value::{Value, Var};

/// How near a half a value rounded by `⌊v + ½⌋` must lie for the step to say that it is a tie:
/// closer than this, floating-point round-off in the sums before it (not the rounding rule) may
/// have decided which pixel it gives.
pub const TIE: f64 = 1e-9;

/// Whether `v`, about to be rounded to a pixel by `⌊v + ½⌋`, lies within [`TIE`] of a half.
pub fn near_tie(v: f64) -> bool {
    v.is_finite() && v.abs() < 1e15 && ((v - v.floor()) - 0.5).abs() < TIE
}

/// The variable a step adds when the value it rounds to a pixel is [`near_tie`], named `name`
/// ("q_j near a half": its first word names the value): the lessons' one way of saying so (the
/// step's sentence then explains it: [`tie_sentence`]).
pub fn tie_var(name: &'static str, v: f64) -> Option<Var> {
    near_tie(v).then_some((name, Value::Tie(v)))
}

/// `v` with every digit it has (the shortest text that reads back as `v`), its sign the minus
/// sign − as everywhere else on screen.
pub(crate) fn every_digit(v: f64) -> String {
    if v.is_sign_negative() && v != 0.0 {
        format!("−{:?}", -v)
    } else {
        format!("{v:?}")
    }
}

/// What the sentence under the canvas says of a [`Value::Tie`] `v` named `name` (see
/// [`tie_var`]).
pub fn tie_sentence(name: &str, v: f64) -> String {
    let what = name.split_whitespace().next().unwrap_or("the value");
    let all = every_digit(v);
    let half = v.floor() + 0.5;
    let (down, up) = (fmt_num(half - 0.5), fmt_num(half + 0.5));
    let half_text = fmt_num(half);
    if v == half {
        format!(
            "{what} = {half_text} is exactly halfway between two pixels: ⌊v + ½⌋ takes the \
             upper one, {up}."
        )
    } else if v < half {
        format!(
            "{what} is {all}, not {half_text}: it lies within 1e-9 below the half, so \
             floating-point round-off, not the rule ⌊v + ½⌋, sent it down to {down}; exactly \
             {half_text} would round to {up}."
        )
    } else {
        format!(
            "{what} is {all}, within 1e-9 above the half {half_text}: it rounds to {up}, as \
             exactly {half_text} would, but round-off the other way would have given {down}."
        )
    }
}

/// What a step's sentence says of its variable `name` = `v`, when `v` is a rounding tie
/// ([`Value::Tie`]), an exact decision ([`Value::Decided`]) or a clamp ([`Value::Clamped`]);
/// `None` for any other value.
pub fn tie_or_decision_sentence(name: &str, v: &Value) -> Option<String> {
    match v {
        Value::Tie(t) => Some(tie_sentence(name, *t)),
        Value::Decided(d) => Some(super::decision::decision_sentence(name, d)),
        Value::Clamped(c) => Some(super::clamp::clamp_sentence(c)),
        _ => None,
    }
}

/// Below this magnitude a number is floating-point noise (a difference of values that are equal
/// in exact arithmetic, such as 1 − 0.1 · 10) and is shown as 0.
pub const NOISE: f64 = 1e-12;

/// A number as a student wants to read it: whole numbers plain, others to four places, noise
/// (|v| < [`NOISE`]) as 0.
pub fn fmt_num(v: f64) -> String {
    if v.is_nan() {
        return "NaN".to_owned();
    }
    if v.is_infinite() {
        return if v > 0.0 { "∞" } else { "−∞" }.to_owned();
    }
    if v.abs() < NOISE {
        return "0".to_owned();
    }
    if v != 0.0 && (v.abs() >= 1e7 || v.abs() < 1e-4) {
        // The same minus sign as the plain numbers below (the exponent's stays ASCII).
        let s = format!("{v:.4e}");
        return match s.strip_prefix('-') {
            Some(rest) => format!("−{rest}"),
            None => s,
        };
    }
    let s = format!("{v:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".to_owned()
    } else {
        s.replace('-', "−")
    }
}

/// A whole number with the same minus sign as [`fmt_num`]'s (−7, not -7).
pub fn fmt_int(v: i64) -> String {
    if v < 0 {
        format!("−{}", v.unsigned_abs())
    } else {
        v.to_string()
    }
}

/// A pixel's coordinates, `(x, y)`, with [`fmt_int`]'s minus sign.
pub fn fmt_pixel(x: i64, y: i64) -> String {
    format!("({}, {})", fmt_int(x), fmt_int(y))
}

/// A variable's value as text.
pub fn fmt_value(value: &Value) -> String {
    match value {
        Value::Int(v) => fmt_int(*v),
        Value::Num(v) => fmt_num(*v),
        Value::Bool(b) => if *b { "true" } else { "false" }.to_owned(),
        Value::Text(t) => (*t).to_owned(),
        Value::Vector { labels, values } if !labels.first().is_some_and(|l| l.starts_with('x')) => {
            // Not a point (a colour, say): every component with its name.
            labels
                .iter()
                .zip(values)
                .map(|(l, v)| format!("{l} {}", fmt_num(*v)))
                .collect::<Vec<_>>()
                .join("  ")
        }
        Value::Vector { labels, values } => {
            let pos: Vec<String> = values.iter().take(2).map(|v| fmt_num(*v)).collect();
            let mut s = format!("({})", pos.join(", "));
            let rest: Vec<String> = labels
                .iter()
                .zip(values)
                .skip(2)
                .map(|(l, v)| format!("{l} {}", fmt_num(*v)))
                .collect();
            if !rest.is_empty() {
                s.push_str("  ");
                s.push_str(&rest.join(" "));
            }
            s
        }
        Value::Pixel(x, y) => fmt_pixel(*x, *y),
        Value::Decided(d) => super::decision::fmt_decision(d),
        Value::Clamped(c) => super::clamp::fmt_clamp(c),
        Value::Tie(v) => format!(
            "{} (within 1e-9 of {})",
            every_digit(*v),
            fmt_num(v.floor() + 0.5)
        ),
        // An empty list says so, rather than showing nothing after "stack =".
        Value::Numbers(list) if list.is_empty() => "(empty)".to_owned(),
        Value::Numbers(list) => list
            .iter()
            .map(|v| fmt_num(*v))
            .collect::<Vec<_>>()
            .join(", "),
        Value::Table { columns, rows } => {
            let mut lines = vec![columns.join(" │ ")];
            lines.extend(rows.iter().map(|row| {
                row.iter()
                    .map(|v| fmt_num(*v))
                    .collect::<Vec<_>>()
                    .join(" │ ")
            }));
            if rows.is_empty() {
                lines.push("(empty)".to_owned());
            }
            lines.join("\n")
        }
        // Four to a line, so that eight mirror images do not widen the panel.
        Value::Pixels(list) => list
            .chunks(4)
            .map(|chunk| {
                chunk
                    .iter()
                    .map(|&(x, y)| fmt_pixel(x, y))
                    .collect::<Vec<_>>()
                    .join(" ")
            })
            .collect::<Vec<_>>()
            .join("\n"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A tie's every digit is written with the minus sign the rest of the screen uses.
    #[test]
    fn a_negative_tie_has_the_minus_sign() {
        let v = -0.5 - 1e-12;
        let text = fmt_value(&Value::Tie(v));
        assert!(text.starts_with("−0.500000000001"), "{text}");
        assert!(!text.replace("1e-9", "").contains('-'), "{text}");
        let s = tie_sentence("y near a half", v);
        assert!(s.starts_with("y is −0.500000000001,"), "{s}");
        assert_eq!(every_digit(0.25), "0.25");
    }
}
