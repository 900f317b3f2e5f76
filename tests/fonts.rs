#![cfg(feature = "app")]
//! The app ships subsets of Ubuntu Light and Hack (`web/fonts/subset.sh`): every character the
//! sources put on screen must be in one of them, or it would show as a box.

use skrifa::MetadataProvider as _;

/// Every character outside ASCII in the sources' code (comment lines left out).
fn characters_used() -> std::collections::BTreeSet<char> {
    let mut out = std::collections::BTreeSet::new();
    let mut dirs = vec![std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("src")];
    while let Some(dir) = dirs.pop() {
        for entry in std::fs::read_dir(&dir).expect("the sources") {
            let path = entry.expect("an entry").path();
            if path.is_dir() {
                dirs.push(path);
            } else if path.extension().is_some_and(|e| e == "rs") {
                let text = std::fs::read_to_string(&path).expect("a source file");
                for line in text.lines() {
                    if line.trim_start().starts_with("//") {
                        continue;
                    }
                    out.extend(line.chars().filter(|c| !c.is_ascii()));
                }
            }
        }
    }
    out
}

#[test]
fn every_character_the_app_shows_is_in_its_fonts() {
    let hack = skrifa::FontRef::new(pixelstep::ui::fonts::HACK_SUBSET).expect("the subset");
    let ubuntu =
        skrifa::FontRef::new(pixelstep::ui::fonts::UBUNTU_LIGHT_SUBSET).expect("the subset");
    let used = characters_used();
    assert!(used.len() > 50, "{} characters", used.len());
    let missing: String = used
        .iter()
        .filter(|&&c| hack.charmap().map(c).is_none() && ubuntu.charmap().map(c).is_none())
        .collect();
    assert!(
        missing.is_empty(),
        "not in the fonts (run web/fonts/subset.sh): {missing}"
    );
    // The listing's notation is in the monospace face itself, and so is egui's replacement
    // character for anything else.
    for c in "⇐⌈⌉⌊⌋→◀▶◆▲‖√∞≤≥−◻?".chars() {
        assert!(
            hack.charmap().map(c).is_some(),
            "{c} is not in the Hack subset"
        );
    }
    // What people type (exercise files, notes, students' names): Latin-1, Latin Extended-A,
    // the Greek letters and the general punctuation are in the proportional face.
    let typed = (0x20..0x7f)
        .chain(0xa1..0x180)
        .chain((0x391..0x3aa).filter(|&c| c != 0x3a2))
        .chain(0x3b1..0x3ca)
        .chain([0x2013, 0x2014, 0x2018, 0x2019, 0x201c, 0x201d, 0x2026]);
    let cut: String = typed
        .filter_map(char::from_u32)
        .filter(|&c| ubuntu.charmap().map(c).is_none())
        .collect();
    assert!(cut.is_empty(), "not in the Ubuntu subset: {cut}");
}
