//! pixelstep's entry points: the native window and command line, and the web app.

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    use pixelstep::cli::{run, Command};
    use std::io::Write as _;
    use std::process::ExitCode;

    // `std::env::args` panics on an argument that is not UTF-8: refuse it in one line instead.
    let args: Result<Vec<String>, _> = std::env::args_os()
        .skip(1)
        .map(|a| a.into_string())
        .collect();
    let Ok(args) = args else {
        eprintln!("pixelstep: an argument is not valid UTF-8 text");
        return ExitCode::from(2);
    };
    match run(&args) {
        Ok(Command::Print(text)) => {
            // A closed pipe (`pixelstep trace … | head`) is not an error worth a panic.
            let _ = std::io::stdout().lock().write_all(text.as_bytes());
            ExitCode::SUCCESS
        }
        Ok(Command::Verdict { text, status }) => {
            let _ = std::io::stdout().lock().write_all(text.as_bytes());
            ExitCode::from(status)
        }
        Ok(Command::Window(link)) => window(link),
        Ok(Command::Write {
            path,
            contents,
            note,
        }) => match std::fs::write(&path, contents) {
            Ok(()) => {
                let _ = std::io::stdout().lock().write_all(note.as_bytes());
                ExitCode::SUCCESS
            }
            Err(e) => {
                eprintln!("pixelstep: could not write {path}: {e}");
                ExitCode::from(2)
            }
        },
        Err(message) => {
            eprintln!("pixelstep: {}", message.replace('\n', " "));
            ExitCode::from(2)
        }
    }
}

/// Opens the app in a native window, on permalink `link` if given.
#[cfg(all(not(target_arch = "wasm32"), feature = "app"))]
fn window(link: Option<String>) -> std::process::ExitCode {
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("pixelstep")
            .with_inner_size([1280.0, 800.0])
            .with_min_inner_size([640.0, 420.0]),
        ..Default::default()
    };
    let result = eframe::run_native(
        "pixelstep",
        options,
        Box::new(move |_cc| {
            let mut app = pixelstep::ui::PixelstepApp::new(link.as_deref());
            app.keep_code_in(pixelstep::ui::kept::Kept::native());
            Ok(Box::new(app))
        }),
    );
    match result {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("pixelstep: could not open a window: {e}");
            std::process::ExitCode::from(1)
        }
    }
}

/// Without the `app` feature there is no window, only the command line.
#[cfg(all(not(target_arch = "wasm32"), not(feature = "app")))]
fn window(_link: Option<String>) -> std::process::ExitCode {
    eprintln!("pixelstep: built without the app feature; try: pixelstep --help");
    std::process::ExitCode::from(2)
}

/// Starts the web app on the page's canvas `pixelstep_canvas`.
#[cfg(target_arch = "wasm32")]
fn main() {
    use eframe::wasm_bindgen::JsCast as _;

    // Log warnings and errors to the browser console.
    eframe::WebLogger::init(log::LevelFilter::Warn).ok();

    wasm_bindgen_futures::spawn_local(async {
        let Some(document) = web_sys::window().and_then(|w| w.document()) else {
            return;
        };
        let Some(canvas) = document
            .get_element_by_id("pixelstep_canvas")
            .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok())
        else {
            log::error!("pixelstep: the page has no canvas with id pixelstep_canvas");
            return;
        };
        let hash = pixelstep::ui::web::hash();
        // eframe's runner installs its own panic hook (it logs the panic and stops drawing);
        // ours runs after it and puts the message over the canvas.
        let runner = eframe::WebRunner::new();
        let eframes = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            eframes(info);
            pixelstep::ui::web::show_panic(&info.to_string());
        }));
        let result = runner
            .start(
                canvas,
                eframe::WebOptions::default(),
                Box::new(move |cc| {
                    pixelstep::ui::web::repaint_on_hash_change(&cc.egui_ctx);
                    let app = pixelstep::ui::PixelstepApp::new(hash.as_deref());
                    pixelstep::ui::clock::mark_once("app");
                    Ok(Box::new(app))
                }),
            )
            .await;
        if let Err(e) = result {
            log::error!("pixelstep failed to start: {e:?}");
            show_failure(&document, &format!("pixelstep failed to start: {e:?}"));
        }
    });
}

/// Puts `text` on the page where the loading message was, so a failed start is never a blank
/// page.
#[cfg(target_arch = "wasm32")]
fn show_failure(document: &web_sys::Document, text: &str) {
    let status = document.get_element_by_id("pixelstep_status").or_else(|| {
        let div = document.create_element("div").ok()?;
        document.body()?.append_child(&div).ok()?;
        Some(div)
    });
    if let Some(status) = status {
        status.set_class_name("status error");
        status.set_text_content(Some(text));
    }
}
