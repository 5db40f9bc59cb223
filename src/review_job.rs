//! The design review's report as the lab makes it: each pinned candidate's figures run by the
//! review engine ([`CandidateRun`]) a few thousand trials per frame within the frame's work
//! budget, as the Budget tab's budget is; then the report ([`Report`]) of the candidates as
//! they are named now and the requirements as they are set now, the same numbers, bit for
//! bit, as `fluxgate report` prints on the candidates' files. Renaming a candidate or editing a
//! requirement runs nothing again: a run is kept for as long as its candidate's drawing, its
//! tolerance and the common inputs (the Budget tab's method, trials, seed, θ range and dip,
//! the Housing tab's core) stay as they were.

use fluxgate_review::report::{Candidate, CandidateRun, Report, ReportError, ReportSpec};
use fluxgate_review::{BudgetSpec, Core, HousingError};

use crate::state::UiState;
use crate::state::candidates::PinnedCandidate;

/// Trials drawn between two looks at the clock.
const BATCH: u64 = 500;

/// The report's spec for `state`: its candidates as named now, the requirements, the Budget
/// tab's method, trials, seed, θ range and dip, the Housing tab's core.
///
/// # Errors
/// The core the Housing tab has is not one (which its inputs do not allow).
pub fn report_spec(state: &UiState) -> Result<ReportSpec, HousingError> {
    let budget = state.budget.spec(&state.params);
    Ok(ReportSpec {
        candidates: state
            .candidates
            .pinned
            .iter()
            .map(engine_candidate)
            .collect(),
        core: Core::new(state.housing.length, state.housing.diameter)?,
        requirements: state.candidates.requirements,
        method: budget.method,
        theta_deg: budget.theta_deg,
        dip_deg: budget.dip_deg,
        samples: budget.samples,
        seed: budget.seed,
    })
}

/// The engine's candidate for a pinned one.
#[must_use]
pub fn engine_candidate(pinned: &PinnedCandidate) -> Candidate {
    Candidate {
        name: pinned.name.clone(),
        layout: pinned.layout.layout(),
        tolerance: pinned.tolerance(),
    }
}

/// What a run depends on: its candidate's budget and the core (not the name).
type RunKey = (BudgetSpec, Core);

/// One candidate's run, or why it could not start.
struct Slot {
    key: RunKey,
    run: Result<CandidateRun, ReportError>,
}

/// The candidates' runs, in the order pinned.
#[derive(Default)]
pub struct ReviewJob {
    slots: Vec<Slot>,
    /// Why there is no spec at all (the core), if so.
    core_problem: Option<HousingError>,
}

/// Where the report is.
#[derive(Debug)]
pub enum ReportState {
    /// No candidate pinned.
    Empty,
    /// Some budgets are still running: trials drawn of all.
    Running {
        /// Trials drawn in every candidate's stages.
        drawn: u64,
        /// Trials of every stage of every candidate.
        of: u64,
    },
    /// A candidate cannot be run (the engine's reason, naming it) or the core is not one.
    Refused(ReportError),
    /// Every candidate has run.
    Ready(Box<Report>),
}

impl ReviewJob {
    /// Matches the runs to `state`'s candidates: a run whose candidate and inputs are as they
    /// were is kept (wherever it was), any other is started.
    pub fn sync(&mut self, state: &UiState) {
        let spec = match report_spec(state) {
            Ok(spec) => spec,
            Err(e) => {
                self.slots.clear();
                self.core_problem = Some(e);
                return;
            }
        };
        self.core_problem = None;
        let mut old = std::mem::take(&mut self.slots);
        for candidate in &spec.candidates {
            let key = (
                fluxgate_review::report::budget_spec(&spec, candidate),
                spec.core,
            );
            // A refusal names the candidate: started again, so it names it as it is now.
            let kept = old
                .iter()
                .position(|s| s.key == key && s.run.is_ok())
                .map(|i| old.swap_remove(i));
            self.slots.push(kept.unwrap_or_else(|| Slot {
                key,
                run: CandidateRun::start(&spec, candidate),
            }));
        }
    }

    /// Runs trials until `budget_ms` of `clock` has passed (at least one batch if any is
    /// left), the first unfinished candidate first.
    pub fn advance(&mut self, budget_ms: f64, clock: &dyn Fn() -> f64) {
        let start = clock();
        for slot in &mut self.slots {
            let Ok(run) = &mut slot.run else { continue };
            while !run.is_done() {
                run.step(BATCH);
                if clock() - start >= budget_ms {
                    return;
                }
            }
        }
    }

    /// Whether any candidate's run has trials left.
    #[must_use]
    pub fn is_running(&self) -> bool {
        self.slots
            .iter()
            .any(|s| s.run.as_ref().is_ok_and(|r| !r.is_done()))
    }

    /// How far along, 0 to 1.
    #[must_use]
    pub fn progress(&self) -> f32 {
        match self.counts() {
            (_, 0) => 1.0,
            #[allow(clippy::cast_precision_loss, clippy::cast_possible_truncation)] // 0 to 1
            (drawn, of) => (drawn as f64 / of as f64) as f32,
        }
    }

    /// (trials drawn, trials in all) over every candidate that runs.
    fn counts(&self) -> (u64, u64) {
        self.slots
            .iter()
            .filter_map(|s| s.run.as_ref().ok())
            .fold((0, 0), |(d, n), r| {
                (d + r.trials_drawn(), n + r.trials_in_all())
            })
    }

    /// The report for `state` (the runs [`ReviewJob::sync`]ed to it), or where it is.
    #[must_use]
    pub fn report(&self, state: &UiState) -> ReportState {
        if let Some(e) = self.core_problem {
            return ReportState::Refused(ReportError::Housing {
                name: String::new(),
                source: e,
            });
        }
        if state.candidates.pinned.is_empty() || self.slots.is_empty() {
            return ReportState::Empty;
        }
        if let Some(Err(e)) = self
            .slots
            .iter()
            .map(|s| s.run.as_ref())
            .find(Result::is_err)
        {
            return ReportState::Refused(e.clone());
        }
        if self.is_running() {
            let (drawn, of) = self.counts();
            return ReportState::Running { drawn, of };
        }
        let Ok(spec) = report_spec(state) else {
            return ReportState::Empty;
        };
        if spec.candidates.len() != self.slots.len() {
            return ReportState::Empty; // not synced to this state
        }
        let candidates = self
            .slots
            .iter()
            .zip(&spec.candidates)
            .filter_map(|(slot, candidate)| {
                let mut report = slot.run.as_ref().ok()?.report(&spec.requirements)?;
                report.candidate.name.clone_from(&candidate.name);
                Some(report)
            })
            .collect::<Vec<_>>();
        if candidates.len() != spec.candidates.len() {
            return ReportState::Empty;
        }
        ReportState::Ready(Box::new(Report { spec, candidates }))
    }
}
