//! Plot axes a person can read: a handful of ticks at round values (1, 2 or 5 times a power
//! of ten), each label drawn in full or not at all. egui_plot's defaults subdivide by ten and
//! fade labels it finds close together, which leaves a short axis with one "0" tick, or with
//! labels below a readable contrast.

use egui_plot::{AxisHints, GridInput, GridMark, uniform_grid_spacer};

/// The least span of a plot of errors in degrees: a plot includes this above (or below) zero,
/// so that errors which are only rounding (1e-14° from an exact method on an exact layout)
/// draw a line at zero, not an axis ticked 0.00000000000001 apart. Errors this small are no
/// design's concern; the figures beside the plots still say them.
pub const MIN_ERROR_SPAN_DEG: f64 = 1e-3;

/// The round step (1, 2 or 5 × 10^k) that cuts `span` into about `ticks` intervals, at least
/// `min_step`.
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

/// A grid of about `ticks` labelled intervals at round values (and fainter lines at a fifth
/// of the step).
pub fn grid(ticks: f64) -> impl Fn(GridInput) -> Vec<GridMark> {
    uniform_grid_spacer(move |input: GridInput| {
        let (lo, hi) = input.bounds;
        let step = round_step(hi - lo, ticks, input.base_step_size);
        [step / 5.0, step, step * 5.0]
    })
}

/// An x axis whose tick labels are drawn in full once they are 24 points apart, else not,
/// each with the decimals its step needs ([`tick_label`]).
#[must_use]
pub fn x_axis<'a>() -> AxisHints<'a> {
    AxisHints::new_x()
        .label_spacing(24.0..=24.5)
        .formatter(|mark, _| tick_label(mark.value, mark.step_size))
}

/// A y axis whose tick labels are drawn in full once they are 16 points apart (a line of
/// text), else not.
#[must_use]
pub fn y_axis<'a>() -> AxisHints<'a> {
    AxisHints::new_y()
        .label_spacing(16.0..=16.5)
        .formatter(|mark, _| tick_label(mark.value, mark.step_size))
}

/// A tick's label with as many decimals as its step needs (0.5 → one, 0.05 → two), never
/// `-0`: egui_plot's default rounds the decimals of a step of 5 × 10⁻ᵏ down by one, labelling
/// 0.5 as "0" and 0.05 as "0.1" (so a plot read 0, 0, 1 up its axis). Every axis of
/// [`x_axis`] and [`y_axis`] uses it.
#[must_use]
pub fn tick_label(value: f64, step: f64) -> String {
    let decimals = if step > 0.0 && step.is_finite() {
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // clamped to 0..=9
        let d = (-step.log10() - 1e-9).ceil().clamp(0.0, 9.0) as usize;
        d
    } else {
        0
    };
    let text = format!("{value:.decimals$}");
    if text
        .trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        text.trim_start_matches('-').to_owned()
    } else {
        text
    }
}

#[cfg(test)]
mod tests {
    use super::{round_step, tick_label};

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
}
