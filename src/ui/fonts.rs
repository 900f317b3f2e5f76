//! Fonts: egui's bundled ones, with the monospace face as a fallback for proportional text.
//!
//! The listing's notation (⇐ ⌈ ⌉ ⌊ ⌋ → ◀ ▶) is in the bundled Hack face but not in the
//! proportional Ubuntu face, so Hack is added behind Ubuntu: no extra font is shipped.

/// Installs the app's fonts in `ctx`; they take effect from the next frame.
pub fn install(ctx: &egui::Context) {
    let mut fonts = egui::FontDefinitions::default();
    let monospace = fonts
        .families
        .get(&egui::FontFamily::Monospace)
        .cloned()
        .unwrap_or_default();
    if let Some(proportional) = fonts.families.get_mut(&egui::FontFamily::Proportional) {
        for face in monospace {
            if !proportional.contains(&face) {
                proportional.push(face);
            }
        }
    }
    ctx.set_fonts(fonts);
}
