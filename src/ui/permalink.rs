//! The URL hash: `lesson=dda-line&x0=1.5&y0=2.25&…&at=4`.
//!
//! The app writes it after every change, so a copied address reopens the same view, and reads
//! it at start (and when it changes). Garbage falls back to defaults field by field, and the
//! fields that were ignored are named in a message.
//!
//! Steps count from 1 everywhere a person reads them, as the screen's "Step 4 of 57" does:
//! `at=4` opens step 4. Links written before `at` carried `step=3` for the same view (counted
//! from 0); they are still read so.

use crate::lessons::Lesson;

/// What a hash asks for.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Link {
    /// The lesson id, if one was given.
    pub lesson: Option<String>,
    /// `name=value` pairs for the lesson's inputs, in order.
    pub params: Vec<(String, String)>,
    /// The step, counted from 0 (`at=4` and the older `step=3` both give 3), if one was given
    /// and is a whole number.
    pub step: Option<usize>,
    /// Fields that could not be read at all (not `name=value`, or a bad step).
    pub ignored: Vec<String>,
    /// The view's own fields ([`VIEW_FIELDS`]: theme, snapping, speed, embedding, the lesson
    /// beside this one and its `vs.` inputs), as given.
    pub view: Vec<(String, String)>,
}

/// Field names that belong to the view, not to a lesson's inputs.
pub const VIEW_FIELDS: &[&str] = &[
    "theme", "snap", "speed", "embed", "lecture", "deck", "slide", "vs", "quiz", "practice",
    "zoom", "yours", "code", "bp",
];

/// Reads a hash (with or without the leading `#`). Never fails: what it cannot read it lists in
/// [`Link::ignored`].
pub fn parse(hash: &str) -> Link {
    let mut link = Link::default();
    let mut at = false;
    let body = hash.strip_prefix('#').unwrap_or(hash);
    for field in body.split('&').filter(|f| !f.is_empty()) {
        let field = decode(field);
        let Some((name, value)) = field.split_once('=') else {
            link.ignored.push(field);
            continue;
        };
        match name {
            "lesson" => link.lesson = Some(value.to_owned()),
            // Written by the app since steps count from 1 in links too; it wins over `step`.
            "at" => match value.parse::<usize>() {
                Ok(s) if s >= 1 => {
                    link.step = Some(s - 1);
                    at = true;
                }
                Ok(_) => link.ignored.push("at=0 (steps count from 1)".to_owned()),
                Err(_) => link.ignored.push(format!("at={value}")),
            },
            // Older links: the step counted from 0.
            "step" => match value.parse::<usize>() {
                Ok(s) if !at => link.step = Some(s),
                Ok(_) => {}
                Err(_) => link.ignored.push(format!("step={value}")),
            },
            // `vs.name=value`: an input of the lesson shown beside this one.
            _ if VIEW_FIELDS.contains(&name) || name.starts_with("vs.") => {
                link.view.push((name.to_owned(), value.to_owned()))
            }
            _ => link.params.push((name.to_owned(), value.to_owned())),
        }
    }
    link
}

/// A link's title in a list (the deck's menu): its lesson and step and, for a comparison,
/// what is beside it and how that differs, and how far it is zoomed in, e.g. `circle, step 4,
/// vs circle (listing = corrected)`.
pub fn title(link: &str) -> String {
    let link = parse(link);
    let id = link.lesson.unwrap_or_default();
    let step = link.step.map_or(0, |s| s + 1);
    let own: Vec<String> = link
        .view
        .iter()
        .filter_map(|(n, v)| n.strip_prefix("vs.").map(|n| format!("{n} = {v}")))
        .collect();
    let mut title = match link.view.iter().find(|(n, _)| n == "vs") {
        Some((_, other)) if own.is_empty() => format!("{id}, step {step}, vs {other}"),
        Some((_, other)) => format!("{id}, step {step}, vs {other} ({})", own.join(", ")),
        None => format!("{id}, step {step}"),
    };
    if let Some((_, zoom)) = link.view.iter().find(|(n, _)| n == "zoom") {
        if let Some(factor) = zoom.split(',').next() {
            title.push_str(&format!(", zoomed {factor}×"));
        }
    }
    title
}

/// The hash for `lesson` with its current inputs at `step` (counted from 0; the link says
/// `at=step + 1`, as the screen does), without the leading `#`.
pub fn format(lesson: &dyn Lesson, step: usize) -> String {
    let mut out = format!("lesson={}", lesson.id());
    for p in lesson.params() {
        out.push('&');
        out.push_str(p.name);
        out.push('=');
        out.push_str(&p.value.to_text());
    }
    out.push_str(&format!("&at={}", step + 1));
    out
}

/// Applies `link`'s inputs to `lesson`; returns a message for each one that was refused.
/// Refused ones are tried once more after the rest, since an input's range can depend on
/// another that comes later (the light's `lx` must stay in the unit circle with `ly`).
pub fn apply_params(link: &Link, lesson: &mut dyn Lesson) -> Vec<String> {
    let refused: Vec<&(String, String)> = link
        .params
        .iter()
        .filter(|(name, value)| lesson.set_param(name, value).is_err())
        .collect();
    refused
        .into_iter()
        .filter_map(|(name, value)| lesson.set_param(name, value).err())
        .collect()
}

/// Percent-encodes the characters that would end a field or a deck entry (`%`, `&`, `=`, `#`,
/// `|`), so that a whole link can be one field's value.
pub fn encode(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '%' => out.push_str("%25"),
            '&' => out.push_str("%26"),
            '=' => out.push_str("%3D"),
            '#' => out.push_str("%23"),
            '|' => out.push_str("%7C"),
            _ => out.push(c),
        }
    }
    out
}

/// Percent-encodes what a browser would encode in a page's hash (spaces, `<`, `>`, quotes,
/// every character beyond ASCII), and what [`encode`] does, so that the hash the app writes
/// is the hash the page then reads back, character for character (a breakpoint's condition,
/// `P ≥ 0`).
pub fn encode_for_hash(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in encode(text).chars() {
        match c {
            'A'..='Z' | 'a'..='z' | '0'..='9' => out.push(c),
            '-' | '_' | '.' | '~' | '!' | '$' | '\'' | '(' | ')' | '*' | '+' | ',' | ';' | ':'
            | '@' | '/' | '?' | '[' | ']' | '%' => out.push(c),
            c => {
                let mut bytes = [0; 4];
                for b in c.encode_utf8(&mut bytes).bytes() {
                    out.push_str(&format!("%{b:02X}"));
                }
            }
        }
    }
    out
}

/// Whether two hashes are the same link once percent-encoding is undone (a browser may encode
/// what the app wrote plainly).
pub fn same_hash(a: &str, b: &str) -> bool {
    a == b || decode(a) == decode(b)
}

/// Undoes percent-encoding (`%20`, `%2C`), which browsers may add; bad escapes stay as they are.
fn decode(text: &str) -> String {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut k = 0;
    while k < bytes.len() {
        let hex = |b: u8| (b as char).to_digit(16);
        if bytes[k] == b'%' && k + 2 < bytes.len() {
            if let (Some(h), Some(l)) = (hex(bytes[k + 1]), hex(bytes[k + 2])) {
                out.push((h * 16 + l) as u8);
                k += 3;
                continue;
            }
        }
        out.push(bytes[k]);
        k += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lessons;

    #[test]
    fn round_trip_restores_lesson_inputs_and_step() {
        let mut lesson = lessons::by_id("grid-walk").expect("registered");
        lesson.set_param("x0", "3.25").expect("valid");
        let hash = format(lesson.as_ref(), 7);
        assert!(hash.ends_with("&at=8"), "{hash}");
        let link = parse(&format!("#{hash}"));
        assert_eq!(link.lesson.as_deref(), Some("grid-walk"));
        assert_eq!(link.step, Some(7));
        let mut fresh = lessons::by_id("grid-walk").expect("registered");
        assert!(apply_params(&link, fresh.as_mut()).is_empty());
        assert_eq!(fresh.params(), lesson.params());
    }

    #[test]
    fn links_count_steps_as_the_screen_does_and_old_links_still_open() {
        // The screen's "Step 8": `at=8` now, `step=7` in a link written before.
        assert_eq!(parse("lesson=circle&at=8").step, Some(7));
        assert_eq!(parse("lesson=circle&step=7").step, Some(7));
        assert_eq!(parse("lesson=circle&step=3&at=8").step, Some(7));
        assert_eq!(parse("lesson=circle&at=8&step=3").step, Some(7));
        let zero = parse("lesson=circle&at=0");
        assert_eq!(zero.step, None);
        assert_eq!(zero.ignored, vec!["at=0 (steps count from 1)".to_owned()]);
        assert_eq!(title("lesson=circle&at=8"), "circle, step 8");
        assert_eq!(title("lesson=circle&step=7"), "circle, step 8");
    }

    #[test]
    fn a_condition_goes_into_the_hash_as_a_browser_keeps_it() {
        let text = "15[P ≥ 0],16[pixel = (5, 3)],4[ray # > 1]";
        let hashed = encode_for_hash(text);
        assert_eq!(
            hashed,
            "15[P%20%E2%89%A5%200],16[pixel%20%3D%20(5,%203)],4[ray%20%23%20%3E%201]"
        );
        assert!(hashed.is_ascii() && !hashed.contains(['&', '#', ' ', '<', '>', '|']));
        assert_eq!(decode(&hashed), text);
    }

    #[test]
    fn garbage_is_listed_not_fatal() {
        let link = parse("#lesson=dda-line&x0=NaN&&junk&step=-3&y0=%32");
        assert_eq!(link.ignored, vec!["junk".to_owned(), "step=-3".to_owned()]);
        let mut lesson = lessons::by_id("dda-line").expect("registered");
        let errors = apply_params(&link, lesson.as_mut());
        assert_eq!(errors.len(), 1, "{errors:?}");
        assert!(errors[0].contains("x0"));
        assert_eq!(lesson.params()[1].value.to_text(), "2");
        assert_eq!(decode("%zz%4"), "%zz%4");
    }
}
