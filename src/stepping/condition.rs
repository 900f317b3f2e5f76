//! A breakpoint's condition on a variable, as a student types it: `P > 0`, `Y = 7`,
//! `pixel = (5, 3)`, `q.y ≤ 2.5`, `in shadow = true`.

use crate::trace::{Step, Value};

/// How a condition compares.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Op {
    Eq,
    Ne,
    Lt,
    Le,
    Gt,
    Ge,
}

/// The operators as they may be typed, longest first (so `<=` is not read as `<`).
const OPS: &[(&str, Op)] = &[
    ("==", Op::Eq),
    ("!=", Op::Ne),
    ("<=", Op::Le),
    (">=", Op::Ge),
    ("≠", Op::Ne),
    ("≤", Op::Le),
    ("≥", Op::Ge),
    ("=", Op::Eq),
    ("<", Op::Lt),
    (">", Op::Gt),
];

/// What the variable is compared with.
#[derive(Clone, Debug, PartialEq)]
enum Want {
    Number(f64),
    /// `(5, 3)`: a pixel, or a point's first components.
    Tuple(Vec<f64>),
    Truth(bool),
    /// A word, for a variable that holds one (`kind = reflection`).
    Word(String),
}

/// A condition on one variable (or one component of it), checked at each step.
#[derive(Clone, Debug, PartialEq)]
pub struct Condition {
    /// As typed, trimmed.
    pub text: String,
    /// The variable's name as typed (a component's too: `q.y`, `q_y`).
    pub name: String,
    op: Op,
    want: Want,
}

/// A number as typed: `−2.5` (the app's minus sign too), `1e3`, `∞`.
fn number(text: &str) -> Option<f64> {
    let t = text.trim().replace('−', "-");
    match t.as_str() {
        "∞" | "inf" | "+∞" => Some(f64::INFINITY),
        "-∞" | "-inf" => Some(f64::NEG_INFINITY),
        _ => t.parse::<f64>().ok().filter(|v| v.is_finite()),
    }
}

impl Condition {
    /// Reads `text`; the error says what is wrong, in words.
    pub fn parse(text: &str) -> Result<Self, String> {
        let text = text.trim();
        if text.is_empty() {
            return Err("the condition is empty".to_owned());
        }
        if text.chars().count() > 80 {
            return Err("the condition is longer than 80 characters".to_owned());
        }
        if text.contains(['[', ']', '&', '|']) {
            return Err("a condition is one comparison, with no [ ] & or |".to_owned());
        }
        let Some((at, op_text, op)) = OPS
            .iter()
            .filter_map(|&(s, op)| text.find(s).map(|at| (at, s, op)))
            .min_by_key(|&(at, s, _)| (at, std::cmp::Reverse(s.len())))
        else {
            return Err(format!(
                "'{text}' compares nothing: write a variable, one of = ≠ < ≤ > ≥, and a value, \
                 such as P > 0"
            ));
        };
        let name = text[..at].trim();
        let value = text[at + op_text.len()..].trim();
        if name.is_empty() {
            return Err(format!("'{text}' names no variable before {op_text}"));
        }
        if value.is_empty() {
            return Err(format!("'{text}' has no value after {op_text}"));
        }
        let want = if let Some(inner) = value.strip_prefix('(').and_then(|v| v.strip_suffix(')')) {
            let parts: Option<Vec<f64>> = inner.split(',').map(number).collect();
            match parts {
                Some(p) if !p.is_empty() => Want::Tuple(p),
                _ => return Err(format!("'{value}' is not a list of numbers such as (5, 3)")),
            }
        } else if let Some(v) = number(value) {
            Want::Number(v)
        } else {
            match value.to_lowercase().as_str() {
                "true" | "yes" => Want::Truth(true),
                "false" | "no" => Want::Truth(false),
                word => Want::Word(word.to_owned()),
            }
        };
        let ordered = matches!(op, Op::Lt | Op::Le | Op::Gt | Op::Ge);
        if ordered && !matches!(want, Want::Number(_)) {
            return Err(format!(
                "{op_text} compares numbers, and '{value}' is not one"
            ));
        }
        Ok(Self {
            text: text.to_owned(),
            name: name.to_owned(),
            op,
            want,
        })
    }

    /// The value this condition reads at `step`, if the step has it: the variable named, or
    /// one component of a vector (`q.y` or `q_y`, when no variable is called that).
    fn value(&self, step: &Step) -> Option<Value> {
        if let Some(v) = step.var(&self.name) {
            return Some(v.clone());
        }
        let (var, part) = self.name.rsplit_once(['.', '_'])?;
        match step.var(var.trim())? {
            Value::Vector { labels, values } => labels
                .iter()
                .position(|l| *l == part.trim())
                .map(|i| Value::Num(values[i])),
            Value::Pixel(x, y) => match part.trim() {
                "x" => Some(Value::Int(*x)),
                "y" => Some(Value::Int(*y)),
                _ => None,
            },
            _ => None,
        }
    }

    /// Whether step `step` has the variable at all.
    pub fn reads(&self, step: &Step) -> bool {
        self.value(step).is_some()
    }

    /// Whether the condition holds at `step` (false where the step has no such variable).
    pub fn holds(&self, step: &Step) -> bool {
        self.value(step).is_some_and(|v| self.holds_for(&v))
    }

    fn holds_for(&self, v: &Value) -> bool {
        let eq = |same: bool| match self.op {
            Op::Eq => same,
            Op::Ne => !same,
            _ => false,
        };
        match (v, &self.want) {
            (Value::Int(_) | Value::Num(_) | Value::Tie(_), Want::Number(w)) => {
                let a = match v {
                    Value::Int(i) => *i as f64,
                    Value::Num(n) | Value::Tie(n) => *n,
                    _ => return false,
                };
                compare(a, *w, self.op)
            }
            (Value::Bool(b), Want::Truth(w)) => eq(b == w),
            (Value::Text(t), Want::Word(w)) => eq(t.trim().to_lowercase() == *w),
            (Value::Pixel(x, y), Want::Tuple(w)) => {
                eq(w.len() == 2 && close(*x as f64, w[0]) && close(*y as f64, w[1]))
            }
            (Value::Pixels(list), Want::Tuple(w)) => eq(w.len() == 2
                && list
                    .iter()
                    .any(|&(x, y)| close(x as f64, w[0]) && close(y as f64, w[1]))),
            (Value::Vector { values, .. }, Want::Tuple(w)) => {
                eq(w.len() <= values.len()
                    && w.iter().zip(values.iter()).all(|(a, b)| close(*b, *a)))
            }
            (Value::Numbers(list), Want::Number(w)) => eq(list.iter().any(|v| close(*v, *w))),
            _ => false,
        }
    }
}

/// Whether `a` equals `b` as typed: to the four decimals the panel shows (relative for big
/// values).
fn close(a: f64, b: f64) -> bool {
    a == b || (a - b).abs() <= 5e-5 * b.abs().max(1.0)
}

fn compare(a: f64, b: f64, op: Op) -> bool {
    match op {
        Op::Eq => close(a, b),
        Op::Ne => !close(a, b),
        Op::Lt => a < b,
        Op::Le => a <= b || close(a, b),
        Op::Gt => a > b,
        Op::Ge => a >= b || close(a, b),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn step(vars: Vec<(&'static str, Value)>) -> Step {
        Step::new(1, 0, vars)
    }

    #[test]
    fn conditions_read_as_typed_and_hold_where_the_value_agrees() {
        let s = step(vec![
            ("P", Value::Int(-3)),
            ("Y", Value::Int(7)),
            ("pixel", Value::Pixel(5, 3)),
            (
                "q",
                Value::Vector {
                    labels: &["x", "y", "r"],
                    values: [7.0, 3.52, 0.5].into(),
                },
            ),
            ("in shadow", Value::Bool(true)),
            ("kind", Value::Text("reflection")),
        ]);
        let holds = |t: &str| Condition::parse(t).expect(t).holds(&s);
        assert!(!holds("P > 0"));
        assert!(holds("P < 0"));
        assert!(holds("P ≤ −3"));
        assert!(holds("Y = 7") && holds("Y == 7") && !holds("Y != 7") && !holds("Y ≠ 7"));
        assert!(holds("pixel = (5, 3)") && !holds("pixel = (3, 5)") && holds("pixel ≠ (3,5)"));
        assert!(holds("q = (7, 3.52)") && holds("q.y > 3.5") && holds("q_y <= 3.52"));
        assert!(holds("in shadow = true") && !holds("in shadow = no"));
        assert!(holds("kind = Reflection") && !holds("kind = shadow"));
        assert!(holds("pixel.x = 5"));
        assert!(
            !holds("nothing = 1"),
            "a step without the variable does not stop"
        );
    }

    #[test]
    fn a_condition_that_cannot_be_read_says_why() {
        for (text, says) in [
            ("", "empty"),
            ("P", "compares nothing"),
            ("= 3", "names no variable"),
            ("P >", "no value"),
            ("kind < word", "compares numbers"),
            ("pixel = (a, b)", "list of numbers"),
            ("P > 0 & Y = 1", "one comparison"),
        ] {
            let e = Condition::parse(text).expect_err(text);
            assert!(e.contains(says), "{text}: {e}");
        }
    }
}
