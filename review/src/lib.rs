//! # fluxgate-review
//!
//! The analyses a design review of a fluxgate azimuth sensor needs, on top of
//! [`fluxgate_model`]:
//!
//! - **As built vs as believed** ([`Instrument`]): readings come from the sensor as built,
//!   the recovery uses the layout the instrument's algorithm believes in (the drawing, or a
//!   calibration). The residual error is what the mismatch costs.
//! - **Sweeps and maps** ([`sweep`] over a [`Grid`] of [`Span`]s): the errors at every
//!   point of an (α, θ, φ, ν) grid.
//! - **Tolerance budgets** ([`budget`], [`contributions`]): Monte Carlo over random builds,
//!   noise and orientations, beside the first-order (linearised) prediction.
//! - **Housing size against tilt** ([`Core::fit`]): the bore a tilted core needs and what
//!   the tilt costs in noise.
//! - **Calibration on a test stand** ([`calibrate`]): the build deviations and channel
//!   biases and scales behind readings at known orientations, with their 1σ.
//! - **Conventions and singular places** ([`conventions`]): the driller's gravity and
//!   magnetic toolfaces beside φ and α + φ, and how ill-determined α and φ become near
//!   vertical and near a magnetic pole.
//!
//! ## Conventions
//! - **Errors** are `recovered − true`, in degrees, wrapped into `(−180, 180]`
//!   ([`wrap_half_turn_degrees`]), for α, θ, φ, ν and the magnetic toolface α + φ
//!   ([`Quantity`]); `None` where the readings do not determine that angle.
//! - **Angles in and out** are degrees, as in the layout files and the CLI.
//! - **Determinism**: every random number comes from a seeded PCG stream through `libm`
//!   ([`Draws`]), so a spec gives the same bits natively and on wasm32.
//!
//! No I/O and no UI here: the `fluxgate` CLI and the lab both call this crate (files are
//! parsed from and written to strings: [`layout_file`], [`Tolerance::from_json`]).

pub mod board;
mod budget;
pub mod calibrate;
pub mod conventions;
pub mod delimiter;
mod draws;
pub mod gravity;
mod housing;
mod instrument;
mod json;
pub mod layout_file;
pub mod line_protocol;
pub mod linear;
pub mod place;
pub mod profile;
pub mod qc;
pub mod report;
pub mod row_error;
pub mod shown;
mod span;
mod stats;
mod sweep;
pub mod table;
pub mod ticks;
mod tolerance;

pub use budget::{
    Accumulator, BudgetError, BudgetSpec, BudgetSummary, Contribution, QuantitySummary, Trial,
    Trials, budget, contributions, sort_contributions,
};
pub use draws::Draws;
pub use housing::{Core, HousingError, HousingFit, MAX_CORE_MM, TILT_TRIALS, tilt_p95};
pub use instrument::{
    AngleErrors, Instrument, Outcome, Quantity, truth_undefined, wrap_half_turn_degrees,
};
pub use span::{MAX_POINTS, Span, SpanError};
pub use stats::Stats;
pub use sweep::{Grid, GridPoint, GridTooLarge, sweep};
pub use tolerance::{
    MAX_SIGMA_DEG, MAX_SIGMA_FRACTION, MWD_GRADE_JSON, Term, Tolerance, ToleranceError,
};
