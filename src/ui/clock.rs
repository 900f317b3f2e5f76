//! The wall clock: real seconds, for what must not use egui's time (which tests simulate): a
//! script run's time limit, and how long the full view may refine in one frame (what the rest
//! of the frame leaves of it).

/// Seconds from some fixed moment, monotonic where the platform allows.
pub fn seconds() -> f64 {
    #[cfg(target_arch = "wasm32")]
    {
        web_sys::window()
            .and_then(|w| w.performance())
            .map_or_else(js_sys::Date::now, |p| p.now())
            / 1000.0
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        static START: std::sync::OnceLock<std::time::Instant> = std::sync::OnceLock::new();
        START
            .get_or_init(std::time::Instant::now)
            .elapsed()
            .as_secs_f64()
    }
}

/// Marks the first time the page's start reaches `name` on the browser's performance timeline
/// (as `pixelstep:name`), for `web/budgets.mjs` to time the start's phases by; later calls
/// with the same name, and every call natively, do nothing.
pub fn mark_once(name: &'static str) {
    #[cfg(target_arch = "wasm32")]
    {
        thread_local! {
            static MARKED: std::cell::RefCell<Vec<&'static str>> =
                const { std::cell::RefCell::new(Vec::new()) };
        }
        let first = MARKED.with_borrow_mut(|m| {
            let first = !m.contains(&name);
            if first {
                m.push(name);
            }
            first
        });
        if let (true, Some(p)) = (first, web_sys::window().and_then(|w| w.performance())) {
            let _ = p.mark(&format!("pixelstep:{name}"));
        }
    }
    #[cfg(not(target_arch = "wasm32"))]
    let _ = name;
}

/// What the frames spend, kept between them so that the full view's refining can take what
/// the rest of a frame leaves ([`refine_allowance_ms`]).
#[derive(Clone, Copy, Debug, Default)]
struct FrameWork {
    /// The CPU milliseconds of the frame before, as eframe measured it (all of it: the app's
    /// work, egui's layout, tessellation and painting).
    last_cpu_ms: Option<f64>,
    /// The milliseconds refining took in the frame before.
    last_refining_ms: f64,
    /// The milliseconds refining has taken in this frame so far.
    refining_ms: f64,
}

fn work_id() -> egui::Id {
    egui::Id::unique("pixelstep frame work")
}

/// Notes that a frame begins, after one that took `last_cpu_seconds` of CPU (when eframe
/// measured it).
pub fn frame_begins(ctx: &egui::Context, last_cpu_seconds: Option<f32>) {
    ctx.data_mut(|d| {
        let w = d.get_temp_mut_or_default::<FrameWork>(work_id());
        *w = FrameWork {
            last_cpu_ms: last_cpu_seconds.map(|s| f64::from(s) * 1e3),
            last_refining_ms: w.refining_ms,
            refining_ms: 0.0,
        };
    });
}

/// How many milliseconds refining may take in this frame for the frame to take about
/// `frame_ms` in all: what the frame before spent on everything else (re-recording a trace
/// after a drag, drawing) is likely to come again, so it is taken off; what other canvases
/// refined this frame is taken off too. `frame_ms` itself when nothing was measured. Never
/// negative; the caller makes one part whatever this says, so that the picture always moves on.
pub fn refine_allowance_ms(ctx: &egui::Context, frame_ms: f64) -> f64 {
    let w = ctx.data(|d| d.get_temp::<FrameWork>(work_id()).unwrap_or_default());
    let other = w
        .last_cpu_ms
        .map_or(0.0, |cpu| (cpu - w.last_refining_ms).max(0.0));
    (frame_ms - other - w.refining_ms).max(0.0)
}

/// Notes that refining took `ms` more of this frame.
pub fn note_refining(ctx: &egui::Context, ms: f64) {
    ctx.data_mut(|d| {
        d.get_temp_mut_or_default::<FrameWork>(work_id())
            .refining_ms += ms
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refining_takes_what_the_rest_of_the_frame_left() {
        let ctx = egui::Context::default();
        // Nothing measured yet: the whole frame.
        frame_begins(&ctx, None);
        assert_eq!(refine_allowance_ms(&ctx, 7.0), 7.0);
        note_refining(&ctx, 3.0);
        // The frame took 5 ms, 3 of them refining: 2 ms of other work will likely come again.
        frame_begins(&ctx, Some(0.005));
        assert!((refine_allowance_ms(&ctx, 7.0) - 5.0).abs() < 1e-6);
        // A second canvas this frame gets what the first left.
        note_refining(&ctx, 4.0);
        assert!((refine_allowance_ms(&ctx, 7.0) - 1.0).abs() < 1e-6);
        // A drag whose re-recording alone fills the frame leaves nothing (one part is still
        // made: see the canvas).
        frame_begins(&ctx, Some(0.012));
        assert_eq!(refine_allowance_ms(&ctx, 7.0), 0.0);
    }
}
