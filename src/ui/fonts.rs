//! Fonts: egui's own faces, with a smaller monospace one.
//!
//! Proportional text is Ubuntu Light and monospace text (the listings, the variables) Hack, both
//! as egui ships them but cut down to the characters pixelstep shows (`web/fonts/subset.sh`;
//! `tests/fonts.rs` checks every character the sources use is in one of the two), which keeps
//! the wasm about 270 kB (gzip) smaller than egui's whole faces. The listing's notation
//! (⇐ ⌈ ⌉ ⌊ ⌋ → ◀ ▶) is in Hack but not in Ubuntu, so Hack also stands behind Ubuntu.

use std::sync::Arc;

/// Hack Regular, subset (its licence beside it in `web/fonts/`).
pub const HACK_SUBSET: &[u8] = include_bytes!("../../web/fonts/Hack-Subset.ttf");

/// Ubuntu Light, subset (its licence beside it in `web/fonts/`).
pub const UBUNTU_LIGHT_SUBSET: &[u8] = include_bytes!("../../web/fonts/Ubuntu-Light-Subset.ttf");

/// The app's font definitions.
pub fn definitions() -> egui::FontDefinitions {
    let mut fonts = egui::FontDefinitions::empty();
    let data = |bytes: &'static [u8]| Arc::new(egui::FontData::from_static(bytes));
    fonts.font_data.insert("Hack".to_owned(), data(HACK_SUBSET));
    fonts
        .font_data
        .insert("Ubuntu-Light".to_owned(), data(UBUNTU_LIGHT_SUBSET));
    // The handful of icons egui draws as text, last, smaller, as egui's defaults have them.
    fonts.font_data.insert(
        "egui-icons".to_owned(),
        Arc::new(
            egui::FontData::from_static(epaint_default_fonts::EGUI_ICONS).tweak(egui::FontTweak {
                scale: 0.90,
                ..Default::default()
            }),
        ),
    );
    let family = |names: &[&str]| names.iter().map(|n| (*n).to_owned()).collect::<Vec<_>>();
    fonts.families.insert(
        egui::FontFamily::Monospace,
        family(&["Hack", "Ubuntu-Light", "egui-icons"]),
    );
    fonts.families.insert(
        egui::FontFamily::Proportional,
        family(&["Ubuntu-Light", "Hack", "egui-icons"]),
    );
    fonts
}

/// Installs the app's fonts in `ctx`; they take effect from the next frame.
pub fn install(ctx: &egui::Context) {
    ctx.set_fonts(definitions());
}
