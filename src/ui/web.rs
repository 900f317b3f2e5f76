//! The page around the web app: its URL hash.

use wasm_bindgen::JsValue;

/// The page's hash, with its `#`, if there is a window.
pub fn hash() -> Option<String> {
    web_sys::window()?.location().hash().ok()
}

/// The page's address without its hash.
pub fn page_url() -> Option<String> {
    let location = web_sys::window()?.location();
    let href = location.href().ok()?;
    Some(href.split('#').next().unwrap_or(&href).to_owned())
}

/// Puts `text` into the page's live region (`#pixelstep_live`), which screen readers read out
/// when it changes; does nothing when the text is already there.
pub fn announce(text: &str) {
    let Some(document) = web_sys::window().and_then(|w| w.document()) else {
        return;
    };
    let Some(live) = document.get_element_by_id("pixelstep_live") else {
        return;
    };
    if live.text_content().as_deref() != Some(text) {
        live.set_text_content(Some(text));
    }
}

/// Puts the page in full screen, or takes it out (browsers allow it after a key press).
pub fn toggle_fullscreen() {
    let Some(document) = web_sys::window().and_then(|w| w.document()) else {
        return;
    };
    if document.fullscreen_element().is_some() {
        document.exit_fullscreen();
    } else if let Some(root) = document.document_element() {
        if root.request_fullscreen().is_err() {
            log::warn!("the browser refused full screen");
        }
    }
}

/// Offers `text` to the user as a downloaded file called `name`.
pub fn download(name: &str, mime: &str, text: &str) -> Result<(), String> {
    use wasm_bindgen::JsCast as _;
    let fail = |what: &str| format!("could not save {name}: {what}");
    let document = web_sys::window()
        .and_then(|w| w.document())
        .ok_or_else(|| fail("no page"))?;
    let parts = js_sys::Array::of1(&JsValue::from_str(text));
    let options = web_sys::BlobPropertyBag::new();
    options.set_type(mime);
    let blob = web_sys::Blob::new_with_str_sequence_and_options(&parts, &options)
        .map_err(|_| fail("no blob"))?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(|_| fail("no URL"))?;
    let anchor: web_sys::HtmlAnchorElement = document
        .create_element("a")
        .map_err(|_| fail("no link"))?
        .dyn_into()
        .map_err(|_| fail("no link"))?;
    anchor.set_href(&url);
    anchor.set_download(name);
    anchor.click();
    let _ = web_sys::Url::revoke_object_url(&url);
    Ok(())
}

/// Offers an RGBA image (`width × height`, opaque, row by row from the top) to the user as a
/// PNG file called `name`; the browser's canvas encodes it.
pub fn download_png(name: &str, width: u32, height: u32, rgba: &[u8]) -> Result<(), String> {
    use wasm_bindgen::JsCast as _;
    let fail = |what: &str| format!("could not save {name}: {what}");
    let document = web_sys::window()
        .and_then(|w| w.document())
        .ok_or_else(|| fail("no page"))?;
    let canvas: web_sys::HtmlCanvasElement = document
        .create_element("canvas")
        .map_err(|_| fail("no canvas"))?
        .dyn_into()
        .map_err(|_| fail("no canvas"))?;
    canvas.set_width(width);
    canvas.set_height(height);
    let context: web_sys::CanvasRenderingContext2d = canvas
        .get_context("2d")
        .ok()
        .flatten()
        .ok_or_else(|| fail("no 2-D context"))?
        .dyn_into()
        .map_err(|_| fail("no 2-D context"))?;
    let image = web_sys::ImageData::new_with_u8_clamped_array_and_sh(
        wasm_bindgen::Clamped(rgba),
        width,
        height,
    )
    .map_err(|_| fail("the image does not fit"))?;
    context
        .put_image_data(&image, 0.0, 0.0)
        .map_err(|_| fail("cannot draw the image"))?;
    let url = canvas
        .to_data_url_with_type("image/png")
        .map_err(|_| fail("the browser cannot encode PNG"))?;
    let anchor: web_sys::HtmlAnchorElement = document
        .create_element("a")
        .map_err(|_| fail("no link"))?
        .dyn_into()
        .map_err(|_| fail("no link"))?;
    anchor.set_href(&url);
    anchor.set_download(name);
    anchor.click();
    Ok(())
}

/// Replaces the page's hash without adding a history entry (so dragging does not fill the
/// back button's list).
pub fn replace_hash(hash: &str) {
    let Some(window) = web_sys::window() else {
        return;
    };
    let Ok(history) = window.history() else {
        return;
    };
    let url = format!("#{hash}");
    if history
        .replace_state_with_url(&JsValue::NULL, "", Some(&url))
        .is_err()
    {
        log::warn!("could not update the address bar's hash");
    }
}

/// Asks `ctx` for a frame whenever the page's hash changes (a pasted or followed permalink).
pub fn repaint_on_hash_change(ctx: &egui::Context) {
    use wasm_bindgen::closure::Closure;
    use wasm_bindgen::JsCast as _;
    let Some(window) = web_sys::window() else {
        return;
    };
    let ctx = ctx.clone();
    let closure = Closure::<dyn FnMut()>::new(move || ctx.request_repaint());
    if window
        .add_event_listener_with_callback("hashchange", closure.as_ref().unchecked_ref())
        .is_ok()
    {
        // The listener lives as long as the page.
        closure.forget();
    }
}

/// Milliseconds to ray trace one `width × height` frame of the `raytrace` lesson's demo scene
/// (shadows, reflection, refraction; untraced), for the speed figures in the README. The
/// browser test calls it from the page.
#[wasm_bindgen::prelude::wasm_bindgen]
pub fn pixelstep_frame_ms(width: u32, height: u32) -> f64 {
    use crate::algo::raytrace::{demo_camera, demo_scene, render_frame};
    let (w, h) = (i64::from(width.min(4096)), i64::from(height.min(4096)));
    let (scene, cam) = (demo_scene(), demo_camera());
    let start = js_sys::Date::now();
    let frame = render_frame(&scene, &cam, w, h, true);
    let ms = js_sys::Date::now() - start;
    // Keep the frame alive so that no optimiser can skip the work.
    if frame.len() != (w * h) as usize {
        log::warn!("frame has {} pixels", frame.len());
    }
    ms
}
