//! Time for the app's background work: a clock, and how much of a frame that work may take.
//! A leaf: it knows no other module of the app.

/// Milliseconds of background work (map refinement, budgets, fits) a frame may take: 8 ms, or
/// 15 % of the last frame's time when frames are slow (a software-rendered display), at most 40.
#[must_use]
pub fn frame_work_budget_ms(ui: &eframe::egui::Ui) -> f64 {
    let dt = ui.input(|i| f64::from(i.unstable_dt));
    (0.15 * dt * 1e3).clamp(8.0, 40.0)
}

/// The current time in milliseconds, from an arbitrary origin (on the web: since navigation,
/// `performance.now()`).
#[must_use]
pub fn now_ms() -> f64 {
    #[cfg(target_arch = "wasm32")]
    {
        web_sys::window()
            .and_then(|w| w.performance())
            .map_or(0.0, |p| p.now())
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        use std::sync::OnceLock;
        static START: OnceLock<std::time::Instant> = OnceLock::new();
        START
            .get_or_init(std::time::Instant::now)
            .elapsed()
            .as_secs_f64()
            * 1e3
    }
}
