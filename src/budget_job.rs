//! The tolerance budget as the lab runs it: the review engine's trials, a few thousand per
//! frame within a time budget, so the UI never stops for more than a frame; then each
//! non-zero term alone (the contributions), with the same seed. The numbers are the ones
//! `fluxgate budget` prints for the same inputs, bit for bit: the same trials, in the same
//! order, through the same accumulator.

use fluxgate_review::{
    Accumulator, BudgetError, BudgetSpec, BudgetSummary, Contribution, Quantity, Term, Trials,
    sort_contributions,
};

pub use crate::state::budget::BudgetSettings;

/// Trials drawn between two looks at the clock.
const BATCH: usize = 500;

/// One run of the engine: the whole tolerance, then each term alone.
struct Stage {
    /// `None` for the whole tolerance, else the term alone.
    term: Option<Term>,
    trials: Trials,
    accumulator: Accumulator,
}

/// A budget in progress (or done).
pub struct BudgetJob {
    spec: BudgetSpec,
    stage: Option<Stage>,
    /// Terms still to run alone.
    pending: Vec<Term>,
    summary: Option<BudgetSummary>,
    /// The whole run's accumulator, kept for the histograms.
    whole: Option<Accumulator>,
    contributions: Vec<Contribution>,
}

impl BudgetJob {
    /// Starts the budget of `spec`.
    ///
    /// # Errors
    /// [`BudgetError`] for a spec the engine refuses (nothing starts).
    pub fn start(spec: BudgetSpec) -> Result<Self, BudgetError> {
        let trials = Trials::new(&spec, true)?;
        Ok(Self {
            pending: spec.tolerance.terms().collect(),
            spec,
            stage: Some(Stage {
                term: None,
                trials,
                accumulator: Accumulator::default(),
            }),
            summary: None,
            whole: None,
            contributions: Vec::new(),
        })
    }

    /// The spec being run.
    #[must_use]
    pub const fn spec(&self) -> &BudgetSpec {
        &self.spec
    }

    /// Runs trials until `budget_ms` of `clock` has passed (at least one batch).
    pub fn advance(&mut self, budget_ms: f64, clock: &dyn Fn() -> f64) {
        let start = clock();
        while let Some(stage) = &mut self.stage {
            for _ in 0..BATCH {
                match stage.trials.next_trial() {
                    Some(trial) => stage.accumulator.add(&trial),
                    None => break,
                }
            }
            if stage.trials.is_done() {
                self.finish_stage();
            }
            if clock() - start >= budget_ms {
                break;
            }
        }
    }

    fn finish_stage(&mut self) {
        let Some(stage) = self.stage.take() else {
            return;
        };
        let summary = stage.accumulator.summary();
        match stage.term {
            None => {
                self.summary = Some(summary);
                self.whole = Some(stage.accumulator);
            }
            Some(term) => self.contributions.push(Contribution {
                term,
                azimuth: *summary.get(Quantity::Azimuth),
                zenith: *summary.get(Quantity::Zenith),
            }),
        }
        if self.pending.is_empty() {
            sort_contributions(&mut self.contributions);
            return;
        }
        let term = self.pending.remove(0);
        let alone = BudgetSpec {
            tolerance: self.spec.tolerance.only(term),
            ..self.spec
        };
        // The spec was accepted whole; with one term alone it is accepted too.
        if let Ok(trials) = Trials::new(&alone, true) {
            self.stage = Some(Stage {
                term: Some(term),
                trials,
                accumulator: Accumulator::default(),
            });
        }
    }

    /// Whether every stage has run.
    #[must_use]
    pub const fn is_done(&self) -> bool {
        self.stage.is_none()
    }

    /// How far along, 0 to 1 (the whole run and each term alone count the same).
    #[must_use]
    pub fn progress(&self) -> f32 {
        let stages = 1 + self.spec.tolerance.terms().count();
        let done_stages = usize::from(self.summary.is_some()) + self.contributions.len();
        let within = self.stage.as_ref().map_or(0.0, |s| {
            #[allow(clippy::cast_precision_loss)]
            let f = s.trials.drawn() as f32 / self.spec.samples as f32;
            f
        });
        #[allow(clippy::cast_precision_loss)]
        let p = (done_stages as f32 + within) / stages as f32;
        p.min(1.0)
    }

    /// The summary of the whole tolerance, once that stage has run.
    #[must_use]
    pub const fn summary(&self) -> Option<&BudgetSummary> {
        self.summary.as_ref()
    }

    /// The contributions, sorted, once every term has run alone (empty before).
    #[must_use]
    pub fn contributions(&self) -> &[Contribution] {
        if self.is_done() {
            &self.contributions
        } else {
            &[]
        }
    }

    /// The whole run's errors of `quantity`, for a histogram.
    #[must_use]
    pub fn errors(&self, quantity: Quantity) -> &[f64] {
        self.whole.as_ref().map_or(&[], |a| a.errors(quantity))
    }
}
