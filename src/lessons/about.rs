//! A lesson's fixed facts, written once as a `const` [`About`]: its id, booklet section, title,
//! listing (with its caption, one [`Version`] for each form the listing takes) and notes. The
//! [`Lesson`](super::Lesson) trait's default methods read them, so a lesson's own code is its
//! inputs and its arithmetic.

/// One line of a lesson's listing.
#[derive(Clone, Copy, Debug)]
pub struct ListingLine {
    /// The line number a step reports, or 0 for a comment line no step stops at.
    pub number: u32,
    /// Indentation depth.
    pub indent: u8,
    /// The line, in the listing's notation.
    pub text: &'static str,
    /// Where this line differs from (or adds to) the booklet, what changed and why.
    pub fix: Option<&'static str>,
    /// Whether this line writes pixels (plots, fills, shades a pixel): only a step at such a
    /// line may write one, so that the step credited with a pixel is the line that wrote it.
    pub writes: bool,
    /// The variables this line computes, which its steps' sentences say first whether or not
    /// they changed (a sphere test's `t = miss`, the same as the last one's, is still its
    /// outcome); none for most lines, whose sentences say what changed.
    pub says: &'static [&'static str],
}

impl ListingLine {
    /// This line, marked as one that writes pixels.
    pub const fn writes(self) -> Self {
        Self {
            writes: true,
            ..self
        }
    }

    /// This line, with the variables its steps' sentences say first.
    pub const fn says(self, names: &'static [&'static str]) -> Self {
        Self {
            says: names,
            ..self
        }
    }
}

/// A listing line's ◆ words for a decision the app makes exactly (DESIGN: exact decisions,
/// shown floats): `$what` says what the line decides and how, then one shared explanation,
/// with why hardware rasterizers decide in fixed point.
macro_rules! decided_exactly {
    ($what:literal) => {
        concat!(
            $what,
            " Decided exactly for the given inputs: the variables show the listing's floats, \
             whose round-off can cross a half or a pixel centre, and the step then says so. \
             Hardware rasterizers decide in fixed point for the same reason."
        )
    };
}
pub(crate) use decided_exactly;

/// Shorthand for a listing line without a fix.
pub const fn line(number: u32, indent: u8, text: &'static str) -> ListingLine {
    ListingLine {
        number,
        indent,
        text,
        fix: None,
        writes: false,
        says: &[],
    }
}

/// Shorthand for a listing line that corrects or extends the booklet.
pub const fn fixed(number: u32, indent: u8, text: &'static str, fix: &'static str) -> ListingLine {
    ListingLine {
        number,
        indent,
        text,
        fix: Some(fix),
        writes: false,
        says: &[],
    }
}

/// `a` followed by `b`, for listings that share their first lines (`C` must be `A + B`).
pub const fn join<const A: usize, const B: usize, const C: usize>(
    a: [ListingLine; A],
    b: [ListingLine; B],
) -> [ListingLine; C] {
    assert!(A + B == C, "join: C must be A + B");
    let mut out = [line(0, 0, ""); C];
    let mut k = 0;
    while k < C {
        out[k] = if k < A { a[k] } else { b[k - A] };
        k += 1;
    }
    out
}

/// One form of a lesson's listing (a variant's, say), with the caption above it.
#[derive(Clone, Copy, Debug)]
pub struct Version {
    /// The listing's caption (`Algorithm 1.1 — basic DDA`).
    pub caption: &'static str,
    /// The listing, lines in order.
    pub listing: &'static [ListingLine],
}

/// What a lesson is, whatever its inputs.
#[derive(Clone, Copy, Debug)]
pub struct About {
    /// The id used on the command line and in permalinks (`dda-line`).
    pub id: &'static str,
    /// The booklet section (`1.4.1`).
    pub section: &'static str,
    /// The title shown in the lesson picker.
    pub title: &'static str,
    /// Whether the student may set the screen's size: then the inputs `width` and `height`
    /// follow the lesson's own (see `Lesson::params`).
    pub resizable: bool,
    /// The forms its listing takes; the lesson's `version` picks one, the first by default.
    pub versions: &'static [Version],
    /// The choice inputs whose values pick the version: its index counts through their
    /// options, the first input's fastest (with two inputs of two options each: 0 for both
    /// first options, 1 for the first input's second, 2 for the second input's second, 3 for
    /// both second). Empty where the listing does not change or the lesson picks it itself.
    pub listed_by: &'static [&'static str],
    /// Short notes on the conventions and corrections the lesson follows, in order.
    pub notes: &'static [&'static str],
}

impl About {
    /// Version `k`, or the first for an index past the end (never for a lesson in the
    /// registry: the test below checks each lesson's versions).
    pub fn version(&self, k: usize) -> Version {
        self.versions
            .get(k)
            .or(self.versions.first())
            .copied()
            .unwrap_or(Version {
                caption: "",
                listing: &[],
            })
    }
}

#[cfg(test)]
mod tests {
    use crate::lessons::{all, ParamValue};

    /// Every lesson, on its defaults and with every combination of its choice inputs, picks one
    /// of its own versions; each version has a caption and a listing, and each is shown by
    /// some inputs.
    #[test]
    fn every_lesson_shows_one_of_its_versions() {
        for mut lesson in all() {
            let about = lesson.about();
            assert!(!about.versions.is_empty(), "{}: no version", about.id);
            let sized =
                |l: &dyn crate::lessons::Lesson| l.params().iter().any(|p| p.name == "width");
            assert_eq!(
                about.resizable,
                sized(lesson.as_ref()),
                "{}: resizable",
                about.id
            );
            for v in about.versions {
                assert!(
                    !v.caption.is_empty() && !v.listing.is_empty(),
                    "{}",
                    about.id
                );
            }
            let mut seen = vec![false; about.versions.len()];
            let choices: Vec<(&str, Vec<&str>)> = lesson
                .params()
                .into_iter()
                .filter_map(|p| match p.value {
                    ParamValue::Choice { options, .. } => Some((p.name, options.to_vec())),
                    _ => None,
                })
                .collect();
            // Every combination of the choices (a version may depend on two of them).
            let combinations: usize = choices.iter().map(|(_, o)| o.len()).product();
            for mut n in 0..combinations {
                lesson.reset();
                for (name, options) in &choices {
                    let option = options[n % options.len()];
                    n /= options.len();
                    lesson
                        .set_param(name, option)
                        .expect("a listed choice is taken");
                }
                let k = lesson.version();
                assert!(
                    k < about.versions.len(),
                    "{}: {:?}",
                    about.id,
                    lesson.params()
                );
                seen[k] = true;
            }
            lesson.reset();
            let k = lesson.version();
            assert!(k < about.versions.len(), "{}: on its defaults", about.id);
            seen[k] = true;
            assert!(
                seen.iter().all(|&s| s),
                "{}: a version no input shows: {seen:?}",
                about.id
            );
        }
    }
}
