//! The web page's script module: the Rhai engine and one function, loaded by
//! `web/script-worker.js` in a Web Worker only when a student opens *Your code*, so that the
//! app's first load carries no script engine. Natively the app runs scripts itself (on a
//! thread of its own), so this binary does nothing there.

/// Runs `code` on `inputs` (the JSON of [`pixelstep::student::run::inputs_json`]) on a
/// `width` × `height` screen with the default limits, and gives back the run as the JSON of
/// [`pixelstep::student::Run::to_json`]. Inputs that are not that JSON run the script with
/// none (its first use of one says which is missing).
#[cfg(target_arch = "wasm32")]
#[wasm_bindgen::prelude::wasm_bindgen]
pub fn run_script(code: &str, inputs: &str, width: i32, height: i32) -> String {
    use pixelstep::student::run::inputs_from_json;
    let inputs = serde_json::from_str(inputs)
        .ok()
        .and_then(|j| inputs_from_json(&j))
        .unwrap_or_default();
    let limits = pixelstep::script::Limits::default();
    let run = pixelstep::script::run(code, &inputs, (width.into(), height.into()), &limits);
    run.to_json().to_string()
}

fn main() {}
