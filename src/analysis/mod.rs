//! The lab's analyses, computed by `fluxgate-review` from the parameters and kept between
//! frames: the error sweep (live, a few thousand model evaluations) and the (α, θ) error map
//! (coarse at once, refined to 1° cells over the next frames). No UI here: the panels in
//! [`crate::panels`] draw what these hold.

use fluxgate_model::{LayoutError, Method};
use fluxgate_review::{Grid, Instrument, Quantity, Span, Stats, sweep};

use crate::params::Params;

mod map;

pub use crate::state::analysis::{Analysis, AnalysisSettings, SweepAxis};
pub use map::{
    COARSE_CELL, COARSE_ROWS_PER_BATCH, ErrorMap, FINE_ROWS_PER_BATCH, MAP_SIZE, MapSummary, Pace,
};

/// The span `axis` sweeps, 1° apart.
fn span(axis: SweepAxis) -> Span {
    let stop = if axis == SweepAxis::Theta {
        180.0
    } else {
        360.0
    };
    Span::range(0.0, stop, 1.0).unwrap_or_else(|_| single(0.0))
}

fn single(value: f64) -> Span {
    Span::single(if value.is_finite() { value } else { 0.0 }).unwrap_or_else(|_| single(0.0))
}

/// One method's curve of a sweep: runs of defined points (a gap where undefined), its worst
/// |error| and rms over the defined points.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepCurve {
    /// The method.
    pub method: Method,
    /// `[x, error]` runs, degrees.
    pub runs: Vec<Vec<[f64; 2]>>,
    /// Largest |error|, degrees (`None` when nowhere defined).
    pub worst: Option<f64>,
    /// Root mean square error, degrees.
    pub rms: Option<f64>,
    /// Why the method cannot be used with the believed layout, if it cannot.
    pub unusable: Option<LayoutError>,
}

/// The sweep panel's grid: `axis` over its span, 1° apart, the other angles as they are.
#[must_use]
pub fn sweep_grid(params: &Params, axis: SweepAxis) -> Option<Grid> {
    let span = span(axis);
    let at = |a: SweepAxis, value: f64| if a == axis { span } else { single(value) };
    Grid::new(
        at(SweepAxis::Alpha, params.alpha),
        at(SweepAxis::Theta, params.theta),
        at(SweepAxis::Phi, params.phi),
        single(params.dip),
    )
    .ok()
}

/// The 1° map's grid: the cell centres α = 0.5, …, 359.5 and θ = 0.5, …, 179.5 at the current
/// φ and ν (`fluxgate sweep --alpha 0.5:359.5:1 --theta 0.5:179.5:1`).
#[must_use]
pub fn map_grid(params: &Params) -> Option<Grid> {
    Grid::new(
        Span::range(0.5, 359.5, 1.0).ok()?,
        Span::range(0.5, 179.5, 1.0).ok()?,
        single(params.phi),
        single(params.dip),
    )
    .ok()
}

/// The sweep of `quantity`'s error along `axis` at the other current angles, per method.
#[must_use]
pub fn sweep_curves(params: &Params, axis: SweepAxis, quantity: Quantity) -> Vec<SweepCurve> {
    let (built, believed) = (params.layout(), params.believed_layout());
    let Some(grid) = sweep_grid(params, axis) else {
        return Vec::new();
    };
    Method::ALL
        .into_iter()
        .map(|method| match Instrument::new(method, &built, &believed) {
            Err(e) => SweepCurve {
                method,
                runs: Vec::new(),
                worst: None,
                rms: None,
                unusable: Some(e),
            },
            Ok(instrument) => {
                let mut runs: Vec<Vec<[f64; 2]>> = vec![Vec::new()];
                let mut errors = Vec::new();
                for (point, outcome) in sweep(&instrument, &grid) {
                    let x = match axis {
                        SweepAxis::Alpha => point.alpha,
                        SweepAxis::Theta => point.theta,
                        SweepAxis::Phi => point.phi,
                    };
                    match outcome.errors.get(quantity) {
                        Some(e) => {
                            if let Some(run) = runs.last_mut() {
                                run.push([x, e]);
                            }
                            errors.push(e);
                        }
                        None if runs.last().is_some_and(|r| !r.is_empty()) => runs.push(Vec::new()),
                        None => {}
                    }
                }
                runs.retain(|r| !r.is_empty());
                let stats = Stats::of(&errors);
                SweepCurve {
                    method,
                    runs,
                    worst: stats.map(|s| s.max_abs),
                    rms: stats.map(|s| s.rms),
                    unusable: None,
                }
            }
        })
        .collect()
}
