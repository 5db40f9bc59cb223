//! Axis ticks a person can read: round values (1, 2 or 5 times a power of ten), each labelled
//! with the decimals its step needs. The lab's plots and the report's charts both use them,
//! so an axis reads the same in either.

/// The round step (1, 2 or 5 × 10^k) that cuts `span` into about `ticks` intervals, at least
/// `min_step`; 1 for a span that is not a finite positive number.
///
/// ```
/// use fluxgate_review::ticks::round_step;
/// assert_eq!(round_step(5.9, 4.0, 0.0), 2.0);
/// assert_eq!(round_step(1.34, 5.0, 0.0), 0.5);
/// assert_eq!(round_step(f64::NAN, 4.0, 0.0), 1.0);
/// ```
#[must_use]
pub fn round_step(span: f64, ticks: f64, min_step: f64) -> f64 {
    let rough = (span.abs() / ticks.max(1.0)).max(min_step.abs());
    if !rough.is_finite() || rough <= 0.0 {
        return 1.0;
    }
    let power = 10f64.powf(rough.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * power)
        .find(|s| *s >= rough * (1.0 - 1e-9))
        .unwrap_or(10.0 * power)
}

/// A tick's label with as many decimals as its step needs (0.5 → one, 0.05 → two), never
/// `-0`. (egui_plot's default rounds the decimals of a step of 5 × 10⁻ᵏ down by one, labelling
/// 0.5 as "0" and 0.05 as "0.1".)
///
/// ```
/// use fluxgate_review::ticks::tick_label;
/// assert_eq!(tick_label(0.5, 0.5), "0.5");
/// assert_eq!(tick_label(1.0, 0.2), "1.0");
/// assert_eq!(tick_label(-0.0, 1.0), "0");
/// ```
#[must_use]
pub fn tick_label(value: f64, step: f64) -> String {
    let decimals = if step > 0.0 && step.is_finite() {
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // clamped to 0..=9
        let d = (-step.log10() - 1e-9).ceil().clamp(0.0, 9.0) as usize;
        d
    } else {
        0
    };
    crate::shown::fixed(value, decimals)
}

/// A tick's label on an axis spanning `span`, with the decimals of the axis' labelled step
/// (about five intervals of the span) where the tick's own `step` is coarser: a plotting
/// library gives a mark on a coarse line (0, on every line) the coarse step, which labelled
/// 0 as "0.000" beside "0.0005" and "0.0010".
///
/// ```
/// use fluxgate_review::ticks::tick_label_on_axis;
/// assert_eq!(tick_label_on_axis(0.0, 0.0025, 0.0012), "0.0000");
/// assert_eq!(tick_label_on_axis(0.001, 0.0005, 0.0012), "0.0010");
/// assert_eq!(tick_label_on_axis(100.0, 50.0, 180.0), "100");
/// ```
#[must_use]
pub fn tick_label_on_axis(value: f64, step: f64, span: f64) -> String {
    let labelled = round_step(span, 5.0, 0.0);
    let step = if step.is_finite() && step > 0.0 {
        step.min(labelled)
    } else {
        labelled
    };
    tick_label(value, step)
}

/// The ticks of an axis from 0 up to at least `top`, about `about` intervals of a round step:
/// the step and the ticks `0, step, 2·step, …`, the last one at or above `top` (so the axis
/// ends on a labelled tick). A `top` that is not a finite positive number gives `0, 1`.
///
/// ```
/// use fluxgate_review::ticks::ticks_from_zero;
/// let (step, ticks) = ticks_from_zero(1.34, 5.0);
/// assert_eq!(step, 0.5);
/// assert_eq!(ticks, [0.0, 0.5, 1.0, 1.5]);
/// ```
#[must_use]
pub fn ticks_from_zero(top: f64, about: f64) -> (f64, Vec<f64>) {
    let top = if top.is_finite() && top > 0.0 {
        top
    } else {
        1.0
    };
    let step = round_step(top, about, 0.0);
    // k·step, not a running sum, so each tick is the round value itself.
    let mut ticks = vec![0.0];
    let mut k = 1.0_f64;
    while ticks.last().is_some_and(|&t| t < top * (1.0 - 1e-12)) {
        ticks.push(k * step);
        k += 1.0;
    }
    (step, ticks)
}

#[cfg(test)]
mod tests {
    use super::{round_step, tick_label, ticks_from_zero};

    #[test]
    #[allow(clippy::float_cmp)] // a round step is exact: 1, 2 or 5 times a power of ten
    fn steps_are_round_and_cut_the_span_into_about_so_many() {
        assert_eq!(round_step(5.9, 4.0, 0.0), 2.0);
        assert_eq!(round_step(9.9, 4.0, 0.0), 5.0);
        assert_eq!(round_step(3.0, 4.0, 0.0), 1.0);
        assert_eq!(round_step(25.0, 4.0, 0.0), 10.0);
        assert_eq!(round_step(0.0, 4.0, 0.0), 1.0);
        assert_eq!(round_step(1.0, 4.0, 0.5), 0.5);
        assert!(round_step(f64::NAN, 4.0, 0.0).is_finite());
    }

    #[test]
    fn tick_labels_have_the_decimals_their_step_needs() {
        assert_eq!(tick_label(0.5, 0.5), "0.5");
        assert_eq!(tick_label(-0.5, 0.5), "-0.5");
        assert_eq!(tick_label(0.0, 2.5), "0");
        assert_eq!(tick_label(-0.0, 0.1), "0.0");
        assert_eq!(tick_label(500.0, 500.0), "500");
        assert_eq!(tick_label(0.02, 0.01), "0.02");
        // A coarse mark of a 1-2-5 grid: egui_plot's default said "0.1" and "0".
        assert_eq!(tick_label(0.05, 0.05), "0.05");
        assert_eq!(tick_label(1.5, 0.5), "1.5");
        assert_eq!(tick_label(0.2, 0.2), "0.2");
        assert_eq!(tick_label(10.0, 5.0), "10");
        assert_eq!(tick_label(1.0, f64::NAN), "1");
    }

    #[test]
    #[allow(clippy::float_cmp)] // k times a round step
    fn ticks_from_zero_end_on_a_round_tick_at_or_above_the_top() {
        for (top, step, last) in [
            (1.34, 0.5, 1.5),
            (1.5, 0.5, 1.5),
            (0.0542, 0.02, 0.06),
            (7.0, 2.0, 8.0),
            (1e-14, 2e-15, 1e-14),
            (0.0, 0.2, 1.0),
            (f64::NAN, 0.2, 1.0),
            (-3.0, 0.2, 1.0),
        ] {
            let (s, ticks) = ticks_from_zero(top, 5.0);
            assert_eq!(s, step, "{top}");
            assert_eq!(ticks[0], 0.0);
            assert!(
                (ticks.last().unwrap() - last).abs() < 1e-12 * last,
                "{top}: {ticks:?}"
            );
            assert!(ticks.len() <= 7, "{top}: {ticks:?}");
        }
    }
}
