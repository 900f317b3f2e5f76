//! The canvas's written pixels: each fragment's colour, the pixels so far as one texture kept
//! up to date a step at a time, and how many there are in words.

use egui::{Color32, Ui};

use crate::trace::Fragment;
use crate::ui::pixel_image::{Changed, PixelImage};

/// A fragment's colour on screen.
pub(super) fn fragment_color(f: &Fragment) -> Color32 {
    let c = |v: f64| (v.clamp(0.0, 1.0) * 255.0 + 0.5) as u8;
    Color32::from_rgba_unmultiplied(c(f.rgba[0]), c(f.rgba[1]), c(f.rgba[2]), c(f.rgba[3]))
}

/// Below this many screen points per pixel the written pixels are drawn as one texture.
pub const TEXTURE_BELOW_SCALE: f32 = 6.0;
/// With more pixels written than this they are drawn as one texture at any zoom.
pub const TEXTURE_ABOVE_PIXELS: usize = 20_000;

/// The pixels written so far (over the rest of the trace's, faint, when `faint`) as one
/// texture the size of the screen, and how many pixels were written more than once. The image
/// is kept between frames (see [`PixelImage`]): a step remakes only the pixels it and the steps
/// between wrote, and sends only their rectangle to the texture.
///
/// `pixels` is a prefix of `all` (the step shown, of the whole run), as the trace gives them.
/// The image is for one list, told apart by where it is and how long it is, and by its first
/// and last fragment: a new run is a new list.
pub(super) fn pixels_texture(
    ui: &Ui,
    screen: crate::algo::Screen,
    pixels: &[Fragment],
    all: &[Fragment],
    faint: bool,
) -> (egui::TextureHandle, usize) {
    let prefix = all.as_ptr() == pixels.as_ptr() && pixels.len() <= all.len();
    let (all, n) = if prefix {
        (all, pixels.len())
    } else {
        (pixels, pixels.len())
    };
    let list = (
        all.as_ptr() as usize,
        all.len(),
        all.first().copied(),
        all.last().copied(),
        screen,
        faint,
    );
    type Key = (
        usize,
        usize,
        Option<Fragment>,
        Option<Fragment>,
        crate::algo::Screen,
        bool,
    );
    type Kept = std::sync::Arc<std::sync::Mutex<Option<(Key, PixelImage, egui::TextureHandle)>>>;
    let id = ui.scope_id().with("pixelstep-pixels");
    let slot = ui.data_mut(|d| d.get_temp_mut_or_default::<Kept>(id).clone());
    let mut kept = slot
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    let image_of = |image: &PixelImage, part: Changed| {
        egui::ColorImage::from_rgba_unmultiplied(
            [part.x1 - part.x0, part.y1 - part.y0],
            &image.bytes(part),
        )
    };
    match &mut *kept {
        Some((key, image, texture)) if *key == list => {
            if let Some(part) = image.show(screen, all, n) {
                texture.set_partial(
                    [part.x0, part.y0],
                    image_of(image, part),
                    egui::TextureOptions::NEAREST,
                );
            }
        }
        other => {
            let image = PixelImage::new(screen, all, n, faint);
            let whole = image_of(&image, image.whole());
            let texture = match other.take() {
                // The same texture, new pixels: no new texture at each run.
                Some((_, old, mut t)) if old.size() == image.size() => {
                    t.set(whole, egui::TextureOptions::NEAREST);
                    t
                }
                _ => ui
                    .ctx()
                    .load_texture("pixels", whole, egui::TextureOptions::NEAREST),
            };
            *other = Some((list, image, texture));
        }
    }
    let (_, image, texture) = kept.as_ref().expect("made above");
    (texture.clone(), image.twice())
}

/// "1 pixel", "2 pixels".
pub(super) fn pixels_count(n: usize) -> String {
    if n == 1 {
        "1 pixel".to_owned()
    } else {
        format!("{n} pixels")
    }
}
