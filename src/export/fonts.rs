//! The text of a figure: the bundled fonts' metrics and advances, with which the labels are
//! measured and placed, and (natively) their glyph outlines, which the picture fills.
//!
//! Natively the fonts are egui's own, read with skrifa: Ubuntu Light, then Hack for the
//! symbols it lacks. The web page draws with the browser's sans-serif and uses the same
//! metrics written out, with an estimate of the advances.

#[cfg(not(target_arch = "wasm32"))]
use skrifa::prelude::{LocationRef, Size};
#[cfg(not(target_arch = "wasm32"))]
use skrifa::MetadataProvider as _;

/// The bundled fonts the raster figure draws its text with (egui's Ubuntu Light, then Hack for
/// the symbols it lacks).
#[cfg(not(target_arch = "wasm32"))]
pub(super) fn bundled_fonts() -> Result<[skrifa::FontRef<'static>; 2], String> {
    let font = |bytes: &'static [u8]| {
        skrifa::FontRef::new(bytes).map_err(|e| format!("the bundled font cannot be read: {e}"))
    };
    Ok([
        font(epaint_default_fonts::UBUNTU_LIGHT)?,
        font(epaint_default_fonts::HACK_REGULAR)?,
    ])
}

/// How far text rises above its baseline, per unit of size: Ubuntu Light's ascent.
pub(super) fn label_ascent() -> f64 {
    text_metrics().0
}

/// Ubuntu Light's ascent and descent (both positive), per unit of size. Natively read from
/// the font (skrifa); the web page, which draws with the browser's sans-serif, uses the same
/// numbers (0.932 and 0.189 of the size) written out.
pub(super) fn text_metrics() -> (f64, f64) {
    #[cfg(not(target_arch = "wasm32"))]
    {
        if let Ok([ubuntu, _]) = bundled_fonts() {
            let m = ubuntu.metrics(Size::new(1.0), LocationRef::default());
            return (f64::from(m.ascent), f64::from(-m.descent));
        }
    }
    (0.932, 0.189)
}

/// Each character of `text` that one of `fonts` has (the first that has it), as that font,
/// its glyph and its advance at `size`: how the figure lays a line of text out.
#[cfg(not(target_arch = "wasm32"))]
fn glyphs<'a>(
    fonts: &'a [skrifa::FontRef<'static>; 2],
    text: &'a str,
    size: f32,
) -> impl Iterator<Item = (&'a skrifa::FontRef<'static>, skrifa::GlyphId, f32)> + 'a {
    text.chars().filter_map(move |ch| {
        let (font, gid) = fonts
            .iter()
            .find_map(|f| f.charmap().map(ch).map(|g| (f, g)))?;
        let size = Size::new(size);
        let advance = font
            .glyph_metrics(size, LocationRef::default())
            .advance_width(gid)
            .unwrap_or(size.ppem().unwrap_or(0.0) * 0.5);
        Some((font, gid, advance))
    })
}

/// The advance width of `text` at `size`, in the units of `size`: natively the sum of the
/// bundled fonts' advances (what the raster figure lays out; a character neither font has
/// adds nothing), on the web an estimate of 0.55 of the size a character.
pub fn text_width(text: &str, size: f64) -> f64 {
    #[cfg(not(target_arch = "wasm32"))]
    {
        if let Ok(fonts) = bundled_fonts() {
            let mut width = 0.0_f64;
            for (_, _, advance) in glyphs(&fonts, text, size as f32) {
                width += f64::from(advance);
            }
            return width;
        }
    }
    0.55 * size * text.chars().count() as f64
}

/// Turns glyph outlines into a tiny-skia path, at `size` pixels from the baseline `origin`.
#[cfg(not(target_arch = "wasm32"))]
struct GlyphPen<'a> {
    path: &'a mut tiny_skia::PathBuilder,
    origin: (f32, f32),
}

#[cfg(not(target_arch = "wasm32"))]
impl skrifa::outline::OutlinePen for GlyphPen<'_> {
    fn move_to(&mut self, x: f32, y: f32) {
        self.path.move_to(self.origin.0 + x, self.origin.1 - y);
    }
    fn line_to(&mut self, x: f32, y: f32) {
        self.path.line_to(self.origin.0 + x, self.origin.1 - y);
    }
    fn quad_to(&mut self, cx0: f32, cy0: f32, x: f32, y: f32) {
        let o = self.origin;
        self.path.quad_to(o.0 + cx0, o.1 - cy0, o.0 + x, o.1 - y);
    }
    fn curve_to(&mut self, cx0: f32, cy0: f32, cx1: f32, cy1: f32, x: f32, y: f32) {
        let o = self.origin;
        self.path
            .cubic_to(o.0 + cx0, o.1 - cy0, o.0 + cx1, o.1 - cy1, o.0 + x, o.1 - y);
    }
    fn close(&mut self) {
        self.path.close();
    }
}

/// The glyphs of `text` in `fonts` laid out from `x` on the baseline `y` (device pixels), as
/// one path, and its advance width. A character neither font has is left out.
#[cfg(not(target_arch = "wasm32"))]
pub(super) fn outline(
    fonts: &[skrifa::FontRef<'static>; 2],
    text: &str,
    size: f32,
    x: f32,
    y: f32,
) -> (Option<tiny_skia::Path>, f32) {
    let mut path = tiny_skia::PathBuilder::new();
    let mut pen_x = x;
    for (font, gid, advance) in glyphs(fonts, text, size) {
        if let Some(glyph) = font.outline_glyphs().get(gid) {
            let mut pen = GlyphPen {
                path: &mut path,
                origin: (pen_x, y),
            };
            let settings =
                skrifa::outline::DrawSettings::unhinted(Size::new(size), LocationRef::default());
            let _ = glyph.draw(settings, &mut pen);
        }
        pen_x += advance;
    }
    (path.finish(), pen_x - x)
}
