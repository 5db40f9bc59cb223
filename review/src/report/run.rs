//! One candidate's figures made a slice at a time ([`CandidateRun`]): what a browser app runs a
//! few thousand trials per frame and the command line runs whole ([`super::report`] is this
//! run to its end), so the two give the same numbers, bit for bit, however it is sliced.
//!
//! The stages are those of `fluxgate budget`: the whole tolerance (with the θ bands, from the
//! same pass), then each non-zero term alone; the housing, the noise gain and the condition
//! number need no trials and are known from the start.

use crate::budget::{Accumulator, BudgetSpec, BudgetSummary, Contribution, Trials};
use crate::budget::{BudgetError, sort_contributions};
use crate::instrument::Quantity;
use crate::stats::Stats;
use crate::tolerance::Term;

use super::{
    Candidate, CandidateReport, ReportError, ReportSpec, Requirements, THETA_BAND,
    TOP_CONTRIBUTIONS, ThetaBand, budget_spec, condition_number, noise_gain, verdicts,
};

/// The θ bands of one pass over the trials: the errors of α and θ in each band.
#[derive(Clone, Debug)]
struct Bands {
    /// The first band's index (its low edge over [`THETA_BAND`]).
    first: usize,
    /// The spec's θ range, degrees.
    range: (f64, f64),
    alpha: Vec<Vec<f64>>,
    theta: Vec<Vec<f64>>,
}

impl Bands {
    fn new((lo, hi): (f64, f64)) -> Self {
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // 0 to 36 bands
        let first = (lo / THETA_BAND).floor() as usize;
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let last = ((hi / THETA_BAND).ceil() as usize).max(first + 1);
        Self {
            first,
            range: (lo, hi),
            alpha: vec![Vec::new(); last - first],
            theta: vec![Vec::new(); last - first],
        }
    }

    fn add(&mut self, trial: &crate::budget::Trial) {
        let last = self.first + self.alpha.len();
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let band = ((trial.orientation.zenith.degrees() / THETA_BAND).floor() as usize)
            .clamp(self.first, last - 1)
            - self.first;
        if let Some(e) = trial.errors.azimuth {
            self.alpha[band].push(e);
        }
        if let Some(e) = trial.errors.zenith {
            self.theta[band].push(e);
        }
    }

    fn finish(&self) -> Vec<ThetaBand> {
        let (lo, hi) = self.range;
        self.alpha
            .iter()
            .zip(&self.theta)
            .enumerate()
            .map(|(i, (a, t))| {
                #[allow(clippy::cast_precision_loss)]
                let edge = (self.first + i) as f64 * THETA_BAND;
                ThetaBand {
                    theta_lo: edge.max(lo),
                    theta_hi: (edge + THETA_BAND).min(hi),
                    samples: t.len().max(a.len()),
                    p95_abs_alpha: Stats::of(a).map(|s| s.p95_abs),
                    p95_abs_theta: Stats::of(t).map(|s| s.p95_abs),
                }
            })
            .collect()
    }
}

/// The stage running: the whole tolerance (with its θ bands), or one term alone.
struct Stage {
    /// `None` for the whole tolerance.
    term: Option<Term>,
    trials: Trials,
    accumulator: Accumulator,
}

/// One candidate's figures in progress, or done.
pub struct CandidateRun {
    spec: BudgetSpec,
    report: CandidateReport,
    stage: Option<Stage>,
    bands: Bands,
    /// Terms still to run alone, in the tolerance's order.
    pending: Vec<Term>,
    /// The terms' contributions so far, in the order run.
    contributions: Vec<Contribution>,
    /// Stages finished.
    stages_done: u64,
}

impl CandidateRun {
    /// Starts `candidate` under `spec`'s method, range, dip, trials, seed and core (its
    /// candidates and requirements are not read). Everything that can fail fails here: the
    /// budget's spec and the cores' fit in the housing.
    ///
    /// # Errors
    /// [`ReportError::Budget`] or [`ReportError::Housing`], naming the candidate.
    pub fn start(spec: &ReportSpec, candidate: &Candidate) -> Result<Self, ReportError> {
        let budget_error = |source| ReportError::Budget {
            name: candidate.name.clone(),
            source,
        };
        let bspec = budget_spec(spec, candidate);
        let trials = Trials::new(&bspec, true).map_err(budget_error)?;
        let l = &candidate.layout;
        let tilts = [
            (l.beta1 + l.dbeta1).degrees(),
            (l.beta2 + l.dbeta2).degrees(),
        ];
        let mut bore = spec.core.diameter();
        let mut extent = spec.core.length();
        for beta in tilts {
            let fit = spec.core.fit(beta).map_err(|source| ReportError::Housing {
                name: candidate.name.clone(),
                source,
            })?;
            bore = bore.max(fit.inner_diameter);
            extent += fit.axial_extent;
        }
        let k = l.fluxgates_from_body().matrix();
        let empty = Accumulator::default().summary();
        Ok(Self {
            report: CandidateReport {
                candidate: candidate.clone(),
                budget: empty,
                contributions: Vec::new(),
                by_theta: Vec::new(),
                bore_mm: bore,
                axial_extent_mm: extent,
                noise_gain: noise_gain(k),
                condition: condition_number(k),
                verdicts: Vec::new(),
            },
            stage: Some(Stage {
                term: None,
                trials,
                accumulator: Accumulator::default(),
            }),
            bands: Bands::new(bspec.theta_deg),
            pending: bspec.tolerance.terms().collect(),
            contributions: Vec::new(),
            stages_done: 0,
            spec: bspec,
        })
    }

    /// Draws up to `trials` more trials (fewer at the end); returns how many were drawn.
    pub fn step(&mut self, trials: u64) -> u64 {
        let mut drawn = 0;
        while drawn < trials {
            let Some(stage) = &mut self.stage else {
                break;
            };
            match stage.trials.next_trial() {
                Some(trial) => {
                    drawn += 1;
                    stage.accumulator.add(&trial);
                    if stage.term.is_none() {
                        self.bands.add(&trial);
                    }
                }
                None => self.finish_stage(),
            }
            if self.stage.as_ref().is_some_and(|s| s.trials.is_done()) {
                self.finish_stage();
            }
        }
        drawn
    }

    /// Runs every trial left.
    pub fn run_to_end(&mut self) {
        while !self.is_done() {
            self.step(u64::MAX);
        }
    }

    fn finish_stage(&mut self) {
        let Some(stage) = self.stage.take() else {
            return;
        };
        self.stages_done += 1;
        let summary: BudgetSummary = stage.accumulator.summary();
        match stage.term {
            None => {
                self.report.budget = summary;
                self.report.by_theta = self.bands.finish();
                self.bands.alpha = Vec::new();
                self.bands.theta = Vec::new();
            }
            Some(term) => self.contributions.push(Contribution {
                term,
                azimuth: *summary.get(Quantity::Azimuth),
                zenith: *summary.get(Quantity::Zenith),
            }),
        }
        if self.pending.is_empty() {
            let mut top = std::mem::take(&mut self.contributions);
            sort_contributions(&mut top);
            top.truncate(TOP_CONTRIBUTIONS);
            self.report.contributions = top;
            return;
        }
        let term = self.pending.remove(0);
        let alone = BudgetSpec {
            tolerance: self.spec.tolerance.only(term),
            ..self.spec
        };
        // The whole spec was accepted; with one term alone it is too (only the tolerance
        // differs, and the engine checks none of it).
        let trials: Result<Trials, BudgetError> = Trials::new(&alone, true);
        if let Ok(trials) = trials {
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

    /// Trials drawn so far, in every stage.
    #[must_use]
    pub fn trials_drawn(&self) -> u64 {
        self.stages_done * self.spec.samples + self.stage.as_ref().map_or(0, |s| s.trials.drawn())
    }

    /// Trials of every stage: the whole tolerance and each non-zero term alone.
    #[must_use]
    pub fn trials_in_all(&self) -> u64 {
        (1 + self.spec.tolerance.terms().count() as u64) * self.spec.samples
    }

    /// The budget's spec being run.
    #[must_use]
    pub const fn spec(&self) -> &BudgetSpec {
        &self.spec
    }

    /// The candidate's figures once every stage has run (`None` before), each of
    /// `requirements` judged.
    #[must_use]
    pub fn report(&self, requirements: &Requirements) -> Option<CandidateReport> {
        self.is_done().then(|| {
            let mut report = self.report.clone();
            report.verdicts = verdicts(&report, requirements);
            report
        })
    }

    /// The figures that need no trials (housing, noise gain, condition), known from the
    /// start; its budget is empty until [`CandidateRun::report`] is ready.
    #[must_use]
    pub const fn known(&self) -> &CandidateReport {
        &self.report
    }
}
