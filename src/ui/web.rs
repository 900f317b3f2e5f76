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
    let clicked = click_download(&document, &url, name);
    let _ = web_sys::Url::revoke_object_url(&url);
    clicked
}

/// Offers `url` as a file called `name`: clicks a link that downloads it.
fn click_download(document: &web_sys::Document, url: &str, name: &str) -> Result<(), String> {
    use wasm_bindgen::JsCast as _;
    let anchor: web_sys::HtmlAnchorElement = document
        .create_element("a")
        .ok()
        .and_then(|a| a.dyn_into().ok())
        .ok_or_else(|| format!("could not save {name}: no link"))?;
    anchor.set_href(url);
    anchor.set_download(name);
    anchor.click();
    Ok(())
}

/// Paints a figure on a browser canvas (2-D context), `scale` canvas pixels per figure unit;
/// the browser's own sans-serif font draws the text.
struct CanvasPainter {
    cx: web_sys::CanvasRenderingContext2d,
    scale: f64,
}

impl CanvasPainter {
    fn css(c: crate::export::Rgb, opacity: f64) -> String {
        format!(
            "rgba({}, {}, {}, {:.3})",
            c[0],
            c[1],
            c[2],
            opacity.clamp(0.0, 1.0)
        )
    }

    fn pen(&self, pen: crate::export::Pen) {
        self.cx
            .set_stroke_style_str(&Self::css(pen.rgb, pen.opacity));
        self.cx.set_line_width(pen.width * self.scale);
        let dash = js_sys::Array::new();
        if let Some([on, off]) = pen.dash {
            dash.push(&JsValue::from_f64(on * self.scale));
            dash.push(&JsValue::from_f64(off * self.scale));
        }
        let _ = self.cx.set_line_dash(&dash);
    }
}

impl crate::export::Painter for CanvasPainter {
    fn rect(&mut self, r: [f64; 4], fill: crate::export::Rgb, opacity: f64, _pixel: bool) {
        let s = self.scale;
        self.cx.set_fill_style_str(&Self::css(fill, opacity));
        self.cx.fill_rect(r[0] * s, r[1] * s, r[2] * s, r[3] * s);
    }
    fn rect_outline(&mut self, r: [f64; 4], pen: crate::export::Pen) {
        let s = self.scale;
        self.pen(pen);
        self.cx.stroke_rect(r[0] * s, r[1] * s, r[2] * s, r[3] * s);
    }
    fn segments(&mut self, segments: &[[(f64, f64); 2]], pen: crate::export::Pen) {
        let s = self.scale;
        self.pen(pen);
        self.cx.begin_path();
        for [a, b] in segments {
            self.cx.move_to(a.0 * s, a.1 * s);
            self.cx.line_to(b.0 * s, b.1 * s);
        }
        self.cx.stroke();
    }
    fn circle(
        &mut self,
        c: (f64, f64),
        r: f64,
        fill: Option<crate::export::Rgb>,
        outline: Option<crate::export::Pen>,
    ) {
        let s = self.scale;
        self.cx.begin_path();
        let _ = self
            .cx
            .arc(c.0 * s, c.1 * s, r * s, 0.0, std::f64::consts::TAU);
        if let Some(fill) = fill {
            self.cx.set_fill_style_str(&Self::css(fill, 1.0));
            self.cx.fill();
        }
        if let Some(pen) = outline {
            self.pen(pen);
            self.cx.stroke();
        }
    }
    fn dots(&mut self, centres: &[(f64, f64)], r: f64, fill: crate::export::Rgb) {
        let s = self.scale;
        self.cx.set_fill_style_str(&Self::css(fill, 1.0));
        self.cx.begin_path();
        for (x, y) in centres {
            self.cx.move_to(x * s + r * s, y * s);
            let _ = self.cx.arc(x * s, y * s, r * s, 0.0, std::f64::consts::TAU);
        }
        self.cx.fill();
    }
    fn text(
        &mut self,
        at: (f64, f64),
        size: f64,
        anchor: crate::export::Anchor,
        fill: crate::export::Rgb,
        text: &str,
    ) {
        let s = self.scale;
        self.cx.set_font(&format!("{:.1}px sans-serif", size * s));
        self.cx.set_text_align(match anchor {
            crate::export::Anchor::Start => "start",
            crate::export::Anchor::Middle => "center",
            crate::export::Anchor::End => "end",
        });
        self.cx.set_fill_style_str(&Self::css(fill, 1.0));
        let _ = self.cx.fill_text(text, at.0 * s, at.1 * s);
    }
    fn clip(&mut self, r: Option<[f64; 4]>) {
        match r {
            Some(r) => {
                let s = self.scale;
                self.cx.save();
                self.cx.begin_path();
                self.cx.rect(r[0] * s, r[1] * s, r[2] * s, r[3] * s);
                self.cx.clip();
            }
            None => self.cx.restore(),
        }
    }
}

/// Offers the figure of step `step` (the export's layout, `scale` image pixels per unit) to
/// the user as a PNG file called `name`: painted on a canvas the page does not show, which
/// the browser then encodes.
pub fn download_png(
    name: &str,
    lesson: &dyn crate::lessons::Lesson,
    trace: &crate::trace::Trace,
    step: usize,
    scale: f64,
) -> Result<(), String> {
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
    let [w, h] = crate::export::figure_size(lesson, trace, step, 24.0);
    canvas.set_width((w * scale).ceil() as u32);
    canvas.set_height((h * scale).ceil() as u32);
    let cx: web_sys::CanvasRenderingContext2d = canvas
        .get_context("2d")
        .ok()
        .flatten()
        .ok_or_else(|| fail("no 2-D context"))?
        .dyn_into()
        .map_err(|_| fail("no 2-D context"))?;
    let mut painter = CanvasPainter { cx, scale };
    crate::export::paint_figure(lesson, trace, step, 24.0, &mut painter);
    let url = canvas
        .to_data_url_with_type("image/png")
        .map_err(|_| fail("the browser cannot encode PNG"))?;
    click_download(&document, &url, name)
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

/// The CPU time of the app's last frame, in milliseconds, as eframe measured it (bits of an
/// `f32`; 0 before the first frame).
static LAST_FRAME_CPU_MS: std::sync::atomic::AtomicU32 = std::sync::atomic::AtomicU32::new(0);

/// The CPU times of the frames since the page last read them (milliseconds, oldest first; at
/// most [`FRAME_LOG_LEN`]), for the speed figures.
static FRAME_LOG: std::sync::Mutex<Vec<f32>> = std::sync::Mutex::new(Vec::new());
const FRAME_LOG_LEN: usize = 1024;

/// Notes the CPU time eframe measured for the last frame (seconds).
pub fn note_frame_cpu(seconds: f32) {
    LAST_FRAME_CPU_MS.store(
        (seconds * 1000.0).to_bits(),
        std::sync::atomic::Ordering::Relaxed,
    );
    if let Ok(mut log) = FRAME_LOG.lock() {
        if log.len() < FRAME_LOG_LEN {
            log.push(seconds * 1000.0);
        }
    }
}

/// The CPU time (milliseconds) of every frame since the last call, oldest first, as eframe
/// measured it; the log starts empty again. A frame's time is noted at the start of the next
/// frame, so the browser test reads it once a frame has followed the one it measures.
#[wasm_bindgen::prelude::wasm_bindgen]
pub fn pixelstep_frame_times() -> Vec<f32> {
    FRAME_LOG
        .lock()
        .map(|mut log| std::mem::take(&mut *log))
        .unwrap_or_default()
}

/// Milliseconds of CPU the app's last frame took (egui's layout, painting and tessellation,
/// as eframe measures it), for the large-grid figures; the browser test reads it.
#[wasm_bindgen::prelude::wasm_bindgen]
pub fn pixelstep_last_frame_cpu_ms() -> f64 {
    f64::from(f32::from_bits(
        LAST_FRAME_CPU_MS.load(std::sync::atomic::Ordering::Relaxed),
    ))
}

/// Shows a panic over the canvas: what happened, what to report (the message, the link to the
/// view and the browser), and two ways on (index.html's script handles the buttons, since the
/// wasm stops after a panic).
pub fn show_panic(message: &str) {
    let Some(window) = web_sys::window() else {
        return;
    };
    let Some(document) = window.document() else {
        return;
    };
    if document.get_element_by_id("pixelstep_panic").is_some() {
        return;
    }
    let link = window.location().href().unwrap_or_default();
    let agent = window.navigator().user_agent().unwrap_or_default();
    let report = format!("{message}\n\nLink: {link}\nBrowser: {agent}");
    let build = || -> Option<()> {
        let make = |tag: &str, text: &str| -> Option<web_sys::Element> {
            let e = document.create_element(tag).ok()?;
            e.set_text_content(Some(text));
            Some(e)
        };
        let overlay = document.create_element("div").ok()?;
        overlay.set_id("pixelstep_panic");
        overlay.set_class_name("panic");
        overlay.set_attribute("role", "alert").ok()?;
        let title = make("h2", "pixelstep stopped because of a bug")?;
        let ask = make(
            "p",
            "Please report it to the pixelstep developers (or to whoever gave you the link), \
             with the text below: it says what went wrong and which view was open.",
        )?;
        let text = make("pre", &report)?;
        text.set_id("pixelstep_panic_text");
        let buttons = document.create_element("p").ok()?;
        for (label, action) in [
            ("Reload this view", "reload"),
            ("Start afresh (the first lesson)", "afresh"),
        ] {
            let b = make("button", label)?;
            b.set_attribute("data-action", action).ok()?;
            buttons.append_child(&b).ok()?;
        }
        for child in [&title, &ask, &text, &buttons] {
            overlay.append_child(child).ok()?;
        }
        document.body()?.append_child(&overlay).ok()?;
        Some(())
    };
    let _ = build();
}

/// Panics on purpose: the browser test calls it to check that a panic is shown over the
/// canvas and that the page comes back after a reload.
#[wasm_bindgen::prelude::wasm_bindgen]
pub fn pixelstep_test_panic() {
    panic!("pixelstep_test_panic: a panic on purpose, for the browser test");
}

/// Where the handles were drawn in the last frame, in CSS pixels (cleared as a frame starts).
static HANDLES: std::sync::Mutex<Vec<[f32; 2]>> = std::sync::Mutex::new(Vec::new());

/// Forgets the last frame's handles.
pub fn clear_handles() {
    if let Ok(mut h) = HANDLES.lock() {
        h.clear();
    }
}

/// Notes a handle drawn at `at` (CSS pixels).
pub fn note_handle(at: egui::Pos2) {
    if let Ok(mut h) = HANDLES.lock() {
        h.push([at.x, at.y]);
    }
}

/// The handles drawn in the last frame as `[x0, y0, x1, y1, …]` in CSS pixels, so that the
/// browser test can drag them.
#[wasm_bindgen::prelude::wasm_bindgen]
pub fn pixelstep_handles() -> Vec<f32> {
    HANDLES
        .lock()
        .map(|h| h.iter().flatten().copied().collect())
        .unwrap_or_default()
}

/// A text (JSON) the app notes after each frame for the page to read through one of the
/// `pixelstep_*` exports.
struct Noted(std::sync::Mutex<String>);

impl Noted {
    const fn new() -> Self {
        Self(std::sync::Mutex::new(String::new()))
    }

    fn set(&self, text: String) {
        if let Ok(mut noted) = self.0.lock() {
            *noted = text;
        }
    }

    fn get(&self) -> String {
        self.0.lock().map(|n| n.clone()).unwrap_or_default()
    }
}

/// The debugger's state after the last frame, as JSON (see [`pixelstep_debug`]).
static DEBUG: Noted = Noted::new();

/// Notes the debugger's state for [`pixelstep_debug`].
pub fn note_debug(json: String) {
    DEBUG.set(json);
}

/// The debugger's state after the last frame, as JSON: the lesson `step` shown (from 0) and
/// its `line`, the breakpoints as the link has them (`bp`), the steps that stop at them
/// (`hits`), and the open list of the steps behind a pixel (`why`: its `pixel` and `steps`,
/// each `[step, line, role]`), for the browser test.
#[wasm_bindgen::prelude::wasm_bindgen]
pub fn pixelstep_debug() -> String {
    DEBUG.get()
}

/// Whether the page's device has a touch screen (its pointer can be a finger).
pub fn touch_screen() -> bool {
    web_sys::window().is_some_and(|w| w.navigator().max_touch_points() > 0)
}

/// The last frame's layout as JSON, in CSS pixels (see [`pixelstep_layout`]).
static LAYOUT: Noted = Noted::new();

/// Notes what the frame just drawn laid out: its form, the canvases, the shell's controls,
/// the zoom and the step, for [`pixelstep_layout`].
pub fn note_layout(ctx: &egui::Context, zoom: f32, step: usize, lecture: bool, embed: bool) {
    let Some(drawn) = super::controls::drawn(ctx) else {
        return;
    };
    let css = ctx.zoom_factor();
    let rect = |r: egui::Rect| {
        format!(
            "[{:.1},{:.1},{:.1},{:.1}]",
            r.min.x * css,
            r.min.y * css,
            r.width() * css,
            r.height() * css
        )
    };
    let quote = |s: &str| {
        let mut out = String::from('"');
        for c in s.chars() {
            match c {
                '"' => out.push_str("\\\""),
                '\\' => out.push_str("\\\\"),
                c if c < ' ' => out.push(' '),
                c => out.push(c),
            }
        }
        out.push('"');
        out
    };
    let controls: Vec<String> = drawn
        .controls
        .iter()
        .map(|c| {
            format!(
                "{{\"name\":{},\"rect\":{},\"enabled\":{}}}",
                quote(&c.name),
                rect(c.rect),
                c.enabled
            )
        })
        .collect();
    let canvases: Vec<String> = drawn.canvases.iter().map(|&r| rect(r)).collect();
    let places: Vec<String> = drawn
        .places
        .iter()
        .map(|c| format!("{{\"name\":{},\"rect\":{}}}", quote(&c.name), rect(c.rect)))
        .collect();
    let view = ctx.content_rect();
    let json = format!(
        "{{\"form\":\"{}\",\"touch\":{},\"lecture\":{lecture},\"embed\":{embed},\"zoom\":{zoom},\
         \"step\":{step},\"viewport\":[{:.1},{:.1}],\"canvases\":[{}],\"controls\":[{}],\
         \"places\":[{}],\"min_target\":{}}}",
        drawn.layout.form.name(),
        drawn.layout.target > 0.0,
        view.width() * css,
        view.height() * css,
        canvases.join(","),
        controls.join(","),
        places.join(","),
        drawn.layout.target * css,
    );
    LAYOUT.set(json);
}

/// The last frame's layout, as JSON: `form` (`wide`, `narrow` or `phone`), `touch`, `lecture`,
/// `embed`, the canvas `zoom` (1 is the whole grid), the `step` shown (from 0), the `viewport`
/// `[w, h]`, the `canvases` and each control's `rect` as `[x, y, w, h]`, the `places` the test
/// finds by name (a grid's corner pixels, a listing line's number), and `min_target`, the
/// smallest side a control promises (CSS pixels, from the page's canvas), for the browser test.
#[wasm_bindgen::prelude::wasm_bindgen]
pub fn pixelstep_layout() -> String {
    LAYOUT.get()
}

/// Makes the page's canvas hold one pixel per device pixel when the browser reported its size
/// wrongly. eframe sizes the canvas from the `ResizeObserver`'s device-pixel box; headless
/// Chromium under device emulation (and, eframe warns, some other browsers) reports CSS pixels
/// there, which halves the app's space at a device pixel ratio of 2 and shrinks every layout
/// to a phone's. Only a size off by more than a tenth is corrected, so that the rounding of a
/// fractional ratio is left to the browser.
pub fn fix_canvas_backing(ctx: &egui::Context) {
    use wasm_bindgen::JsCast as _;
    let Some(window) = web_sys::window() else {
        return;
    };
    let Some(canvas) = window
        .document()
        .and_then(|d| d.get_element_by_id("pixelstep_canvas"))
        .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok())
    else {
        return;
    };
    let dpr = window.device_pixel_ratio();
    let want = |css: i32| (f64::from(css.max(0)) * dpr).round() as u32;
    let (w, h) = (want(canvas.client_width()), want(canvas.client_height()));
    let off = |now: u32, want: u32| f64::from(now.abs_diff(want)) > 0.1 * f64::from(want.max(1));
    if w > 0 && h > 0 && (off(canvas.width(), w) || off(canvas.height(), h)) {
        canvas.set_width(w);
        canvas.set_height(h);
        ctx.request_repaint();
    }
}

/// Your code's state as JSON, as the last frame left it (see [`pixelstep_your_code`]).
static YOUR_CODE: Noted = Noted::new();

/// Notes Your code's state for [`pixelstep_your_code`].
pub fn note_your_code(json: String) {
    YOUR_CODE.set(json);
}

/// Your code's state, as JSON, for the browser test: `on`, `running`, the lesson's `code`, the
/// `verdict` (as `pixelstep check --json` gives it), the random `check`'s report, a
/// `problem`, whether the run is `side_by_side`, and the `student_step` and `lesson_step`
/// shown.
#[wasm_bindgen::prelude::wasm_bindgen]
pub fn pixelstep_your_code() -> String {
    YOUR_CODE.get()
}
