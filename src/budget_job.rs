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

/// The rate of the last this many milliseconds gives the time left.
const RATE_WINDOW_MS: f64 = 3000.0;

/// The time left is said once the job has run this long (ms) and its rate has been measured
/// over [`RATE_STABLE_MS`].
const ESTIMATE_AFTER_MS: f64 = 1500.0;

/// The least span of the rate's measurement (ms) for the time left to be said.
const RATE_STABLE_MS: f64 = 1000.0;

/// A gap longer than this between two advances (ms): the job was not being run (its tab
/// hidden), and the rate is measured afresh.
const PAUSE_MS: f64 = 1000.0;

/// What a budget job is running.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Running {
    /// The whole tolerance: `drawn` trials of `samples`.
    Whole {
        /// Trials drawn so far.
        drawn: u64,
        /// Trials in all.
        samples: u64,
    },
    /// Each term alone: the `index`-th term (from 1) of `of`, `drawn` of its `samples` trials.
    Alone {
        /// The term running.
        term: Term,
        /// Its place among the terms, from 1.
        index: usize,
        /// How many terms run alone.
        of: usize,
        /// Its trials drawn so far.
        drawn: u64,
        /// Its trials in all.
        samples: u64,
    },
    /// Every stage has run.
    Done,
}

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
    /// When the job was first advanced (the clock's ms).
    began_ms: Option<f64>,
    /// (the clock's ms, trials drawn in all stages) after recent advances: the rate.
    rate: std::collections::VecDeque<(f64, u64)>,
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
            began_ms: None,
            rate: std::collections::VecDeque::new(),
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
        if self.began_ms.is_none() {
            self.began_ms = Some(start);
        }
        if self.rate.back().is_some_and(|(t, _)| start - t > PAUSE_MS) {
            self.rate.clear();
        }
        if self.rate.is_empty() {
            self.rate.push_back((start, self.trials_drawn()));
        }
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
        let end = clock();
        self.rate.push_back((end, self.trials_drawn()));
        while self.rate.len() > 2
            && self
                .rate
                .get(1)
                .is_some_and(|(t, _)| end - t >= RATE_WINDOW_MS)
        {
            self.rate.pop_front();
        }
    }

    /// Trials drawn so far, in every stage.
    fn trials_drawn(&self) -> u64 {
        let done_stages = u64::from(self.summary.is_some()) + self.contributions.len() as u64;
        done_stages * self.spec.samples + self.stage.as_ref().map_or(0, |s| s.trials.drawn())
    }

    /// Trials of every stage.
    fn trials_in_all(&self) -> u64 {
        (1 + self.spec.tolerance.terms().count() as u64) * self.spec.samples
    }

    /// What is running now.
    #[must_use]
    pub fn running(&self) -> Running {
        let Some(stage) = &self.stage else {
            return Running::Done;
        };
        let (drawn, samples) = (stage.trials.drawn(), self.spec.samples);
        match stage.term {
            None => Running::Whole { drawn, samples },
            Some(term) => Running::Alone {
                term,
                index: self.contributions.len() + 1,
                of: self.spec.tolerance.terms().count(),
                drawn,
                samples,
            },
        }
    }

    /// The time left (ms) at the rate of the last few seconds, once the job has run long
    /// enough for the rate to be known (else, and when done, `None`; never NaN or infinite).
    /// `now_ms` is the clock [`BudgetJob::advance`] is given.
    #[must_use]
    pub fn remaining_ms(&self, now_ms: f64) -> Option<f64> {
        let began = self.began_ms?;
        let (&(t0, n0), &(t1, n1)) = (self.rate.front()?, self.rate.back()?);
        if self.is_done() || now_ms - began < ESTIMATE_AFTER_MS || t1 - t0 < RATE_STABLE_MS {
            return None;
        }
        #[allow(clippy::cast_precision_loss)]
        let (drawn, left) = (
            n1.saturating_sub(n0) as f64,
            self.trials_in_all().saturating_sub(n1) as f64,
        );
        let rest = left * (t1 - t0) / drawn - (now_ms - t1).max(0.0);
        (drawn > 0.0 && rest.is_finite()).then_some(rest.max(0.0))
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
