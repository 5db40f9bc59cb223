//! The lab's analyses, computed by `fluxgate-review` from the parameters and kept between
//! frames: the error sweep (live, a few thousand model evaluations) and the (α, θ) error map
//! (coarse at once, refined to 1° cells over the next frames). No UI here: the panels in
//! [`crate::panels`] draw what these hold.

use fluxgate_model::{LayoutError, Method};
use fluxgate_review::{Grid, Instrument, Quantity, Span, Stats, sweep};

use crate::params::Params;

pub use crate::state::analysis::{Analysis, AnalysisSettings, SweepAxis};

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

/// Columns and rows of the full-resolution map: 1° cells over α 0–360°, θ 0–180°.
pub const MAP_SIZE: [usize; 2] = [360, 180];
/// The coarse map's cell, degrees: drawn at once, and while a slider is dragged.
pub const COARSE_CELL: usize = 4;
/// Rows of the fine map computed at a time while refining (360 cells each); as many such
/// batches as the frame's time budget allows follow.
pub const FINE_ROWS_PER_BATCH: usize = 4;

/// The map at full resolution, summarised as `state().map` reports it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MapSummary {
    /// The method mapped.
    pub method: Method,
    /// Largest |α error| over the defined cells, degrees.
    pub worst_abs_alpha: Option<f64>,
    /// Root mean square α error over the defined cells, degrees.
    pub rms_alpha: Option<f64>,
    /// Cells where α is undefined (vertical, pole, an unusable layout).
    pub undefined_cells: usize,
}

/// The (α, θ) map of |α error| for one method at the current φ and ν: a coarse version at
/// once, then 1° cells over the next frames, within a time budget per frame. Cell centres are α = 0.5, 1.5, …, 359.5 and
/// θ = 0.5, …, 179.5 — the grid of `fluxgate sweep --alpha 0.5:359.5:1 --theta 0.5:179.5:1`.
#[derive(Clone, Debug, Default)]
pub struct ErrorMap {
    key: Option<(Params, Method)>,
    /// Coarse cells, row-major from θ = 0 (`COARSE_CELL`° each); signed α error.
    coarse: Vec<Option<f64>>,
    /// Fine cells, row-major from θ = 0.5°; signed α error. Complete when `fine_rows` = 180.
    fine: Vec<Option<f64>>,
    fine_rows: usize,
    /// The 1° map's summary, taken once when it completes.
    summary: Option<MapSummary>,
    /// Bumped whenever what [`ErrorMap::cells`] returns changes (to re-upload a texture).
    pub version: u64,
    /// Why the method cannot be used, if it cannot.
    pub unusable: Option<LayoutError>,
}

impl ErrorMap {
    /// Brings the map up to date with `params` and `method`: a change restarts it from the
    /// coarse map; otherwise, with `Some(budget)`, computes rows of the fine one for about
    /// `budget` milliseconds of `clock` (at least one batch), and with `None` waits.
    pub fn update(
        &mut self,
        params: &Params,
        method: Method,
        refine: Option<(f64, &dyn Fn() -> f64)>,
    ) {
        let key = Some((map_key(params), method));
        if self.key != key {
            self.key = key;
            self.fine.clear();
            self.fine_rows = 0;
            self.summary = None;
            self.unusable = None;
            let [cols, rows] = MAP_SIZE.map(|n| n / COARSE_CELL);
            self.coarse = self.compute_rows(params, method, COARSE_CELL, 0..rows, cols);
            self.version += 1;
            return;
        }
        let Some((budget_ms, clock)) = refine else {
            return;
        };
        let start = clock();
        while !self.is_complete() && self.unusable.is_none() {
            let end = (self.fine_rows + FINE_ROWS_PER_BATCH).min(MAP_SIZE[1]);
            let rows = self.compute_rows(params, method, 1, self.fine_rows..end, MAP_SIZE[0]);
            self.fine.extend(rows);
            self.fine_rows = end;
            if self.is_complete() {
                self.version += 1;
                self.summary = Some(summarise(method, &self.fine));
            }
            if clock() - start >= budget_ms {
                break;
            }
        }
    }

    fn compute_rows(
        &mut self,
        params: &Params,
        method: Method,
        cell: usize,
        rows: core::ops::Range<usize>,
        cols: usize,
    ) -> Vec<Option<f64>> {
        let instrument = match Instrument::new(method, &params.layout(), &params.believed_layout())
        {
            Ok(i) => i,
            Err(e) => {
                self.unusable = Some(e);
                return vec![None; rows.len() * cols];
            }
        };
        #[allow(clippy::cast_precision_loss)] // small counts
        let (cell, cols_f) = (cell as f64, cols as f64);
        let alpha =
            Span::range(cell / 2.0, cell * (cols_f - 0.5), cell).unwrap_or_else(|_| single(0.0));
        let (phi, dip) = (single(params.phi), single(params.dip));
        let mut out = Vec::with_capacity(rows.len() * cols);
        for row in rows {
            #[allow(clippy::cast_precision_loss)]
            let theta = single(cell * (row as f64 + 0.5));
            match Grid::new(alpha, theta, phi, dip) {
                Ok(grid) => out.extend(sweep(&instrument, &grid).map(|(_, o)| o.errors.azimuth)),
                Err(_) => out.extend(core::iter::repeat_n(None, cols)),
            }
        }
        out
    }

    /// Whether the map was made for `params` (as opposed to an earlier state): the same φ, ν
    /// and layouts, whatever α and θ.
    #[must_use]
    pub fn is_for(&self, params: &Params) -> bool {
        self.key.is_some_and(|(p, _)| p == map_key(params))
    }

    /// Whether the 1° map is complete.
    #[must_use]
    pub fn is_complete(&self) -> bool {
        self.fine_rows == MAP_SIZE[1]
    }

    /// The best cells available: `(signed α errors, columns, rows, cell size in degrees)`.
    #[must_use]
    pub fn cells(&self) -> (&[Option<f64>], usize, usize, usize) {
        if self.is_complete() {
            (&self.fine, MAP_SIZE[0], MAP_SIZE[1], 1)
        } else {
            let [cols, rows] = MAP_SIZE.map(|n| n / COARSE_CELL);
            (&self.coarse, cols, rows, COARSE_CELL)
        }
    }

    /// The summary of the 1° map; `None` while it is being refined.
    #[must_use]
    pub const fn summary(&self) -> Option<MapSummary> {
        self.summary
    }
}

/// What the map depends on: everything but the current α and θ, which the map spans (they
/// place only its cross-hair). Dragging α or θ with the map shown keeps the map as it is.
fn map_key(params: &Params) -> Params {
    Params {
        alpha: 0.0,
        theta: 0.0,
        ..*params
    }
}

/// The worst |error|, rms and undefined count of `cells`, by the engine's statistics.
fn summarise(method: Method, cells: &[Option<f64>]) -> MapSummary {
    let defined: Vec<f64> = cells.iter().flatten().copied().collect();
    let stats = Stats::of(&defined);
    MapSummary {
        method,
        worst_abs_alpha: stats.map(|s| s.max_abs),
        rms_alpha: stats.map(|s| s.rms),
        undefined_cells: cells.len() - defined.len(),
    }
}

#[cfg(test)]
mod tests {
    use super::{ErrorMap, MAP_SIZE};
    use crate::params::Params;
    use fluxgate_model::Method;

    fn refined(params: &Params) -> ErrorMap {
        let mut map = ErrorMap::default();
        let clock = || 0.0;
        map.update(params, Method::Nominal, None);
        while !map.is_complete() {
            map.update(params, Method::Nominal, Some((0.0, &clock)));
        }
        map
    }

    /// The map spans α and θ: moving them keeps the map (no recomputation, the same version),
    /// and a map made afresh at another α and θ has the same cells, bit for bit. Moving φ
    /// starts it again.
    #[test]
    fn the_current_alpha_and_theta_do_not_change_the_map() {
        let start = Params::default();
        let mut map = refined(&start);
        let version = map.version;
        let moved = Params {
            alpha: start.alpha + 123.0,
            theta: 17.0,
            ..start
        };
        map.update(&moved, Method::Nominal, None);
        assert!(map.is_complete() && map.is_for(&moved));
        assert_eq!(map.version, version, "no new map for α and θ");
        let afresh = refined(&moved);
        assert_eq!(map.cells().0, afresh.cells().0);
        assert!(
            map.summary()
                .and_then(|s| s.worst_abs_alpha)
                .is_some_and(|w| w > 0.1),
            "a map with errors to compare"
        );
        assert_eq!(map.cells().0.len(), MAP_SIZE[0] * MAP_SIZE[1]);
        let turned = Params {
            phi: start.phi + 1.0,
            ..moved
        };
        map.update(&turned, Method::Nominal, None);
        assert!(!map.is_complete(), "φ changes the map");
        assert_ne!(map.version, version);
    }
}
