//! Time for the app's background work: a clock, and how much of a frame that work may take.
//! A leaf: it knows no other module of the app.

use eframe::egui;

/// Seconds without pointer or keyboard input (and no drag) after which the user counts as not
/// interacting, and background work may take most of each frame.
pub const IDLE_AFTER_S: f64 = 0.5;

/// The least a frame gives background work while the user is not interacting (ms): at 60 Hz
/// about three quarters of the frame.
pub const IDLE_MIN_MS: f64 = 45.0;

/// The most a frame gives background work while the user is not interacting (ms): the longest
/// the first click after a pause can wait for the frame in progress.
pub const IDLE_MAX_MS: f64 = 250.0;

/// The most a frame gives the map while a slider is held (ms): the app's own work per dragged
/// frame is 2–3 ms in the page, and its budget 4 ms. Work that takes longer (the 4° map of a
/// new φ, ~1.2 ms in wasm) is spread over frames, the last whole result shown meanwhile.
pub const HELD_WORK_MS: f64 = 1.0;

/// Milliseconds of background work (map refinement, budgets, fits, the housing's curve) a frame
/// may take. While the user is interacting: 8 ms, or 15 % of the last frame's time when frames
/// are slow (a software-rendered display), at most 40. While not ([`IDLE_AFTER_S`] without
/// input, nothing dragged): three times what the last frame spent besides that work (the
/// drawing, the display), so the work has three quarters of the time, at least
/// [`IDLE_MIN_MS`] and at most [`IDLE_MAX_MS`]. `frame_ms` is the last frame's whole time and
/// `last_budget_ms` what it gave background work; a value that is not finite counts as 0.
#[must_use]
pub fn work_budget_ms(frame_ms: f64, last_budget_ms: f64, interacting: bool) -> f64 {
    let finite = |v: f64| if v.is_finite() { v.max(0.0) } else { 0.0 };
    let frame_ms = finite(frame_ms);
    if interacting {
        (0.15 * frame_ms).clamp(8.0, 40.0)
    } else {
        let rest = (frame_ms - finite(last_budget_ms)).max(0.0);
        (3.0 * rest).clamp(IDLE_MIN_MS, IDLE_MAX_MS)
    }
}

/// Whether `event` is the user's doing (pointer, keys, text, wheel, touch, a screen reader's
/// action), not the window's (focus, the pointer leaving it).
#[must_use]
pub const fn is_input(event: &egui::Event) -> bool {
    !matches!(
        event,
        egui::Event::PointerGone | egui::Event::WindowFocused(_)
    )
}

/// What [`frame_work_budget_ms`] remembers between frames (in egui's temporary memory).
#[derive(Clone, Copy, Debug)]
struct WorkClock {
    /// The pass this budget is of (every panel of a pass gets the same).
    pass: u64,
    /// The budget of that pass (ms).
    budget_ms: f64,
    /// When that pass began, [`now_ms`].
    began_ms: f64,
    /// egui's time of the last input (s).
    last_input_s: f64,
}

/// This frame's [`work_budget_ms`]: interacting or not from this frame's input, the frame's
/// time measured by [`now_ms`] between passes. The same for every panel of one pass.
#[must_use]
pub fn frame_work_budget_ms(ui: &egui::Ui) -> f64 {
    let ctx = ui.ctx();
    let id = egui::Id::unique("fluxgate work clock");
    let pass = ctx.cumulative_pass_nr();
    let (time, input) = ui.input(|i| {
        let input = i.events.iter().any(is_input) || i.pointer.any_down();
        (i.time, input)
    });
    let dragging = ctx.dragged_id().is_some();
    let now = now_ms();
    ctx.data_mut(|d| {
        let last: Option<WorkClock> = d.get_temp(id);
        if let Some(w) = last
            && w.pass == pass
        {
            return w.budget_ms;
        }
        let mut last_input_s = last.map_or(f64::NEG_INFINITY, |w| w.last_input_s);
        if input || dragging {
            last_input_s = time;
        }
        let interacting = time - last_input_s < IDLE_AFTER_S;
        // A pass right after the last one: its time; after a pause (nothing repainting), or
        // on the first pass, the frame's time is not known: counted as a 60 Hz frame.
        let frame_ms = last
            .filter(|w| w.pass + 1 == pass)
            .map_or(1e3 / 60.0, |w| now - w.began_ms);
        let budget_ms = work_budget_ms(frame_ms, last.map_or(0.0, |w| w.budget_ms), interacting);
        d.insert_temp(
            id,
            WorkClock {
                pass,
                budget_ms,
                began_ms: now,
                last_input_s,
            },
        );
        budget_ms
    })
}

/// The current time in milliseconds, from an arbitrary origin (on the web: since navigation,
/// `performance.now()`).
#[must_use]
pub fn now_ms() -> f64 {
    #[cfg(target_arch = "wasm32")]
    {
        // Looked up once: `window()` and `performance()` are a call into JavaScript each, and
        // the frame asks the time a dozen times.
        thread_local! {
            static PERFORMANCE: Option<web_sys::Performance> =
                web_sys::window().and_then(|w| w.performance());
        }
        PERFORMANCE.with(|p| p.as_ref().map_or(0.0, web_sys::Performance::now))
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

#[cfg(test)]
#[allow(clippy::float_cmp)] // the clamps' bounds, exactly
mod tests {
    use super::*;

    #[test]
    fn interacting_keeps_the_small_budget() {
        assert_eq!(work_budget_ms(16.7, 45.0, true), 8.0);
        assert!((work_budget_ms(200.0, 0.0, true) - 30.0).abs() < 1e-9);
        assert_eq!(work_budget_ms(1000.0, 0.0, true), 40.0);
    }

    #[test]
    fn not_interacting_gives_the_work_most_of_the_frame() {
        // A fast display: the frame drew in 12 ms besides the work: at least 45 ms of work.
        assert_eq!(work_budget_ms(12.0, 0.0, false), IDLE_MIN_MS);
        // 60 Hz (16.7 ms besides the work): three times that.
        assert!((work_budget_ms(16.7 + 50.1, 50.1, false) - 50.1).abs() < 1e-9);
        // A software-rendered display: 200 ms to draw, 30 ms of work last frame.
        assert_eq!(work_budget_ms(230.0, 30.0, false), IDLE_MAX_MS);
        // Between: three times the rest.
        assert!((work_budget_ms(100.0, 50.0, false) - 150.0).abs() < 1e-9);
        // Never NaN.
        assert_eq!(work_budget_ms(f64::NAN, f64::INFINITY, false), IDLE_MIN_MS);
        assert_eq!(work_budget_ms(f64::INFINITY, 0.0, true), 8.0);
    }

    #[test]
    fn window_events_are_not_input() {
        assert!(!is_input(&egui::Event::PointerGone));
        assert!(!is_input(&egui::Event::WindowFocused(true)));
        assert!(is_input(&egui::Event::PointerMoved(egui::pos2(1.0, 2.0))));
        assert!(is_input(&egui::Event::Text("a".to_owned())));
    }
}
