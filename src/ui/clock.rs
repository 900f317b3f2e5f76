//! The wall clock: real seconds, for what must not use egui's time (which tests simulate): a
//! script run's time limit, and how long the full view may refine in one frame.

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
