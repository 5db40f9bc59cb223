//! The (α, θ) error map: a coarse version at once, then 1° cells over the next frames, each
//! frame within a time budget. While a slider the map depends on is held, only coarse maps, in
//! slices of a millisecond or so a frame: the map shown stays the last whole one, and says
//! which state it is of, until the next is done.

use fluxgate_model::{LayoutError, Method};
use fluxgate_review::{Grid, Instrument, Span, Stats, sweep};

use super::single;
use crate::params::Params;

/// Columns and rows of the full-resolution map: 1° cells over α 0–360°, θ 0–180°.
pub const MAP_SIZE: [usize; 2] = [360, 180];
/// The coarse map's cell, degrees: drawn at once, and while a slider is dragged.
pub const COARSE_CELL: usize = 4;
/// Rows of the fine map computed at a time while refining (360 cells each); as many such
/// batches as the frame's time budget allows follow.
pub const FINE_ROWS_PER_BATCH: usize = 4;
/// Rows of the coarse map computed at a time while a slider is held (90 cells each).
pub const COARSE_ROWS_PER_BATCH: usize = 1;

/// The coarse map's columns and rows.
const COARSE_SIZE: [usize; 2] = [MAP_SIZE[0] / COARSE_CELL, MAP_SIZE[1] / COARSE_CELL];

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

/// How much of this frame the map may take, by `clock` (milliseconds).
#[derive(Clone, Copy)]
pub enum Pace<'a> {
    /// A slider is held: coarse maps only, for about `budget_ms` (at least one row). A new
    /// state waits until the coarse map in progress is done; until then the last whole map
    /// is shown ([`ErrorMap::is_for`] says whether it is of the current state).
    Held {
        /// Milliseconds of work this frame.
        budget_ms: f64,
        /// The clock.
        clock: &'a dyn Fn() -> f64,
    },
    /// Nothing held: a new state's coarse map at once, whole; otherwise rows of the fine map
    /// for about `budget_ms` (at least one batch).
    Free {
        /// Milliseconds of work this frame.
        budget_ms: f64,
        /// The clock.
        clock: &'a dyn Fn() -> f64,
    },
}

/// What a map is of: the parameters but α and θ (see [`map_key`]), and the method.
type Key = (Params, Method);

/// The (α, θ) map of |α error| for one method at the current φ and ν: a coarse version at
/// once, then 1° cells over the next frames, within a time budget per frame. Cell centres are α = 0.5, 1.5, …, 359.5 and
/// θ = 0.5, …, 179.5 — the grid of `fluxgate sweep --alpha 0.5:359.5:1 --theta 0.5:179.5:1`.
#[derive(Clone, Debug, Default)]
pub struct ErrorMap {
    /// What the map in progress is of.
    key: Option<Key>,
    /// Coarse cells, row-major from θ = 0 (`COARSE_CELL`° each); signed α error. Complete when
    /// `coarse_rows` = 45.
    coarse: Vec<Option<f64>>,
    coarse_rows: usize,
    /// Fine cells, row-major from θ = 0.5°; signed α error. Complete when `fine_rows` = 180.
    fine: Vec<Option<f64>>,
    fine_rows: usize,
    /// The last whole map and what it is of, with its cell size: shown while the coarse map
    /// of `key` is unfinished.
    previous: Option<(Key, Vec<Option<f64>>, usize)>,
    /// The 1° map's summary, taken once when it completes.
    summary: Option<MapSummary>,
    /// Bumped whenever what [`ErrorMap::cells`] returns changes (to re-upload a texture).
    pub version: u64,
    /// Why the method cannot be used, if it cannot.
    pub unusable: Option<LayoutError>,
}

impl ErrorMap {
    /// Brings the map up to date with `params` and `method` as far as `pace` allows.
    pub fn update(&mut self, params: &Params, method: Method, pace: Pace<'_>) {
        let asked = (map_key(params), method);
        match pace {
            Pace::Held { budget_ms, clock } => self.follow_held(&asked, budget_ms, clock),
            Pace::Free { budget_ms, clock } => {
                if self.key != Some(asked) {
                    self.restart(&asked);
                }
                if !self.coarse_is_complete() {
                    self.coarse_rows_for(COARSE_SIZE[1]);
                    return;
                }
                self.refine(budget_ms, clock);
            }
        }
    }

    /// While a slider is held: finish the coarse map in progress, then start on `asked`'s.
    fn follow_held(&mut self, asked: &Key, budget_ms: f64, clock: &dyn Fn() -> f64) {
        if self.key.is_none() {
            // Nothing to show meanwhile: the first coarse map at once.
            self.restart(asked);
            self.coarse_rows_for(COARSE_SIZE[1]);
            return;
        }
        let start = clock();
        loop {
            if self.coarse_is_complete() {
                if self.key.as_ref() == Some(asked) {
                    return;
                }
                self.restart(asked);
            }
            self.coarse_rows_for(COARSE_ROWS_PER_BATCH);
            if clock() - start >= budget_ms {
                return;
            }
        }
    }

    /// Starts the map of `key` from its first coarse row, keeping the map shown until then.
    fn restart(&mut self, key: &Key) {
        if let Some(shown) = self.shown_key().copied() {
            let (cells, _, _, cell) = self.cells();
            self.previous = Some((shown, cells.to_vec(), cell));
        }
        self.key = Some(*key);
        self.coarse.clear();
        self.coarse_rows = 0;
        self.fine.clear();
        self.fine_rows = 0;
        self.summary = None;
        self.unusable = None;
    }

    /// Computes up to `rows` more rows of the coarse map in progress.
    fn coarse_rows_for(&mut self, rows: usize) {
        let Some((params, method)) = self.key else {
            return;
        };
        let end = (self.coarse_rows + rows).min(COARSE_SIZE[1]);
        let cells = self.compute_rows(&params, method, COARSE_CELL, self.coarse_rows..end);
        self.coarse.extend(cells);
        self.coarse_rows = end;
        if self.coarse_is_complete() {
            self.previous = None;
            self.version += 1;
        }
    }

    /// Rows of the fine map for about `budget_ms` of `clock`, at least one batch.
    fn refine(&mut self, budget_ms: f64, clock: &dyn Fn() -> f64) {
        let Some((params, method)) = self.key else {
            return;
        };
        let start = clock();
        while !self.is_complete() && self.unusable.is_none() {
            let end = (self.fine_rows + FINE_ROWS_PER_BATCH).min(MAP_SIZE[1]);
            let rows = self.compute_rows(&params, method, 1, self.fine_rows..end);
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

    /// `rows` of the map with `cell`° cells (θ rows from 0; every column).
    fn compute_rows(
        &mut self,
        params: &Params,
        method: Method,
        cell: usize,
        rows: core::ops::Range<usize>,
    ) -> Vec<Option<f64>> {
        let cols = MAP_SIZE[0] / cell;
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

    fn coarse_is_complete(&self) -> bool {
        self.coarse_rows == COARSE_SIZE[1]
    }

    /// What the map [`ErrorMap::cells`] returns is of.
    fn shown_key(&self) -> Option<&Key> {
        if self.coarse_is_complete() {
            self.key.as_ref()
        } else {
            self.previous.as_ref().map(|(key, _, _)| key)
        }
    }

    /// Whether the map shown ([`ErrorMap::cells`]) is of `params` (the same φ, ν and layouts,
    /// whatever α and θ) and the method in progress; false while it is an earlier state's.
    #[must_use]
    pub fn is_for(&self, params: &Params) -> bool {
        self.key.is_some_and(|(p, _)| p == map_key(params)) && self.coarse_is_complete()
    }

    /// The parameters the map shown is of (α and θ zeroed: the map spans them), if any map is
    /// shown.
    #[must_use]
    pub fn shown_params(&self) -> Option<&Params> {
        self.shown_key().map(|(p, _)| p)
    }

    /// Whether the 1° map is complete.
    #[must_use]
    pub fn is_complete(&self) -> bool {
        self.fine_rows == MAP_SIZE[1]
    }

    /// The best whole map available: `(signed α errors, columns, rows, cell size in
    /// degrees)`: the 1° map once complete, else the coarse map, else (while the coarse map of
    /// a new state is unfinished) the last whole map of an earlier state.
    #[must_use]
    pub fn cells(&self) -> (&[Option<f64>], usize, usize, usize) {
        if self.is_complete() {
            (&self.fine, MAP_SIZE[0], MAP_SIZE[1], 1)
        } else if let Some((_, cells, cell)) = self
            .previous
            .as_ref()
            .filter(|_| !self.coarse_is_complete())
        {
            (cells, MAP_SIZE[0] / cell, MAP_SIZE[1] / cell, *cell)
        } else {
            (&self.coarse, COARSE_SIZE[0], COARSE_SIZE[1], COARSE_CELL)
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
#[allow(clippy::float_cmp)] // φ compared with the φ it was set to, exactly
mod tests {
    use super::{COARSE_CELL, COARSE_SIZE, ErrorMap, MAP_SIZE, Pace};
    use crate::params::Params;
    use fluxgate_model::Method;

    /// A clock that never moves: every budget is spent after one batch.
    fn stopped() -> f64 {
        0.0
    }

    const FREE: Pace<'static> = Pace::Free {
        budget_ms: 0.0,
        clock: &stopped,
    };
    const HELD: Pace<'static> = Pace::Held {
        budget_ms: 0.0,
        clock: &stopped,
    };

    fn coarse(params: &Params) -> ErrorMap {
        let mut map = ErrorMap::default();
        map.update(params, Method::Nominal, FREE);
        map
    }

    fn refined(params: &Params) -> ErrorMap {
        let mut map = coarse(params);
        while !map.is_complete() {
            map.update(params, Method::Nominal, FREE);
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
        map.update(&moved, Method::Nominal, HELD);
        map.update(&moved, Method::Nominal, FREE);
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
        map.update(&turned, Method::Nominal, FREE);
        assert!(!map.is_complete(), "φ changes the map");
        assert!(
            map.is_for(&turned),
            "its coarse map at once when nothing is held"
        );
        assert_ne!(map.version, version);
    }

    /// Dragging φ: each frame computes a slice of the coarse map (here one row, the budget
    /// being spent at once); meanwhile the map shown is the last whole one, is said to be of
    /// the state it is of, and equals that state's map made afresh, bit for bit. After the
    /// drag the map ends equal to the final state's 1° map made from scratch.
    #[test]
    fn dragging_phi_shows_whole_maps_of_the_state_they_are_of() {
        let start = Params::default();
        let mut map = refined(&start);
        let (mut params, mut frames_per_map, mut version) = (start, Vec::new(), map.version);
        let mut frames = 0;
        for step in 1..=150 {
            params.phi = start.phi + f64::from(step) * 0.5;
            map.update(&params, Method::Nominal, HELD);
            frames += 1;
            let shown = *map.shown_params().expect("a map is always shown");
            assert_eq!(map.is_for(&params), shown.phi == params.phi);
            assert!(map.summary().is_none() || map.is_for(&start));
            if map.version != version {
                version = map.version;
                frames_per_map.push(frames);
                frames = 0;
                let (cells, cols, rows, cell) = map.cells();
                assert_eq!(
                    (cols, rows, cell),
                    (COARSE_SIZE[0], COARSE_SIZE[1], COARSE_CELL)
                );
                assert_eq!(cells, coarse(&shown).cells().0, "φ {}", shown.phi);
            } else if step < 45 {
                // Until the first new coarse map is done, the 1° map of where the drag began.
                assert_eq!(map.cells().0, refined(&start).cells().0);
                assert_eq!(shown.phi, start.phi);
            }
        }
        // One row a frame: a coarse map every 45 frames, of the φ where it began.
        assert_eq!(frames_per_map, [45, 45, 45], "frames per new coarse map");
        // Let go: the coarse map in progress is given up for the final φ's, then refined.
        map.update(&params, Method::Nominal, FREE);
        assert!(map.is_for(&params));
        assert_eq!(map.cells().0, coarse(&params).cells().0);
        while !map.is_complete() {
            map.update(&params, Method::Nominal, FREE);
        }
        let afresh = refined(&params);
        assert_eq!(map.cells().0, afresh.cells().0);
        assert_eq!(map.summary(), afresh.summary());
    }

    /// With a clock that runs, a held frame computes rows until its budget is spent: with room
    /// for the whole coarse map, a dragged frame shows the current state's map at once.
    #[test]
    fn a_held_frame_with_room_shows_the_current_map() {
        let start = Params::default();
        let mut map = refined(&start);
        let ticks = std::cell::Cell::new(0.0);
        let clock = || {
            ticks.set(ticks.get() + 1.0);
            ticks.get()
        };
        let turned = Params {
            phi: start.phi + 7.0,
            ..start
        };
        map.update(
            &turned,
            Method::Nominal,
            Pace::Held {
                budget_ms: 10.0,
                clock: &clock,
            },
        );
        assert!(
            !map.is_for(&turned),
            "10 rows of 45 in a budget of 10 ticks"
        );
        map.update(
            &turned,
            Method::Nominal,
            Pace::Held {
                budget_ms: 100.0,
                clock: &clock,
            },
        );
        assert!(map.is_for(&turned));
        assert_eq!(map.cells().0, coarse(&turned).cells().0);
        assert!(!map.is_complete(), "no 1° cells while held");
    }
}
