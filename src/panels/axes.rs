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

pub use fluxgate_review::ticks::{round_step, tick_label_on_axis};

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
/// each with the decimals the axis' step needs ([`tick_label_on_axis`]: one count of
/// decimals along the axis, 0 included).
#[must_use]
pub fn x_axis<'a>() -> AxisHints<'a> {
    AxisHints::new_x()
        .label_spacing(24.0..=24.5)
        .formatter(|mark, range| {
            tick_label_on_axis(mark.value, mark.step_size, range.end() - range.start())
        })
}

/// A y axis whose tick labels are drawn in full once they are 16 points apart (a line of
/// text), else not, with one count of decimals as [`x_axis`].
#[must_use]
pub fn y_axis<'a>() -> AxisHints<'a> {
    AxisHints::new_y()
        .label_spacing(16.0..=16.5)
        .formatter(|mark, range| {
            tick_label_on_axis(mark.value, mark.step_size, range.end() - range.start())
        })
}
