//! A fit that runs one Levenberg–Marquardt iteration at a time: the lab runs one a frame, so a
//! 200-station field fit shows its progress and never freezes the page; [`calibrate_stand`]
//! and [`calibrate_field`] run it to the end at once.
//!
//! [`calibrate_stand`]: super::calibrate_stand
//! [`calibrate_field`]: super::calibrate_field

use fluxgate_model::{Layout, Readings};

use super::field::{FIELD_CHANNELS, FieldProblem, field_problem};
use super::solver::Solver;
use super::{
    Calibration, CalibrationError, DipInput, FitKey, Mode, Problem, STAND_CHANNELS, StandStation,
    check_inputs, report,
};

/// The problem a job solves, owned.
#[derive(Clone, Debug)]
enum Owned {
    Stand(Problem),
    Field(FieldProblem),
}

/// A calibration under way.
///
/// ```
/// use fluxgate_model::{Angle, Field, Layout, LayoutKey, forward};
/// use fluxgate_review::calibrate::{CalibrationJob, FitKey, StandStation, plan};
///
/// let mut built = Layout::tilted(Angle::from_degrees(35.0), Angle::from_degrees(35.0));
/// built.dbeta1 = Angle::from_degrees(0.4);
/// let field = Field::from_dip_degrees(60.0);
/// let stations: Vec<StandStation> = plan::classic_12()
///     .iter()
///     .map(|o| StandStation {
///         orientation: *o,
///         dip: field.dip,
///         readings: forward::simulate(o, &field, &built),
///     })
///     .collect();
/// let nominal = built.as_drawn();
/// let mut job = CalibrationJob::stand(&nominal, &[FitKey::Layout(LayoutKey::Dbeta1)], &stations)?;
/// while !job.done() {
///     job.iterate()?; // one a frame, in the lab
/// }
/// let fit = job.finish()?;
/// assert!((fit.parameters[0].estimate - 0.4).abs() < 1e-9);
/// # Ok::<(), fluxgate_review::calibrate::CalibrationError>(())
/// ```
#[derive(Clone, Debug)]
pub struct CalibrationJob {
    problem: Owned,
    solver: Solver,
}

impl CalibrationJob {
    /// A stand fit of `keys` of `nominal` (see [`super::calibrate_stand`]).
    ///
    /// # Errors
    /// As [`super::calibrate_stand`]: the inputs, and whether the stations excite and separate
    /// every key, are checked here.
    pub fn stand(
        nominal: &Layout,
        keys: &[FitKey],
        stations: &[StandStation],
    ) -> Result<Self, CalibrationError> {
        check_inputs(nominal, keys, stations)?;
        let problem = Problem {
            nominal: *nominal,
            keys: keys.to_vec(),
            stations: stations.to_vec(),
        };
        let start: Vec<f64> = keys.iter().map(|k| k.value(nominal)).collect();
        let solver = Solver::new(&problem, start)?;
        Ok(Self {
            problem: Owned::Stand(problem),
            solver,
        })
    }

    /// A field fit of `keys` of `nominal` (see [`super::calibrate_field`]).
    ///
    /// # Errors
    /// As [`super::calibrate_field`].
    pub fn field(
        nominal: &Layout,
        keys: &[FitKey],
        readings: &[Readings],
        dip: DipInput,
    ) -> Result<Self, CalibrationError> {
        let (problem, start) = field_problem(nominal, keys, readings, dip)?;
        let solver = Solver::new(&problem, start)?;
        Ok(Self {
            problem: Owned::Field(problem),
            solver,
        })
    }

    /// One iteration (nothing once [`CalibrationJob::done`]).
    ///
    /// # Errors
    /// A layout the model cannot use along the way.
    pub fn iterate(&mut self) -> Result<(), CalibrationError> {
        match &self.problem {
            Owned::Stand(p) => self.solver.iterate(p),
            Owned::Field(p) => self.solver.iterate(p),
        }
    }

    /// Whether the fit has converged or reached the iteration limit.
    #[must_use]
    pub fn done(&self) -> bool {
        self.solver.done()
    }

    /// Iterations taken so far.
    #[must_use]
    pub fn iterations(&self) -> usize {
        self.solver.iterations()
    }

    /// The residuals' root mean square now (in the model's unit fields).
    #[must_use]
    pub fn residual_rms(&self) -> f64 {
        self.solver.rms()
    }

    /// The result where the iterations stand (done or not).
    ///
    /// # Errors
    /// Terms the stations cannot separate at the solution, a sensor whose readings leave no
    /// degree of freedom for its σ, numbers that overflowed.
    pub fn finish(self) -> Result<Calibration, CalibrationError> {
        let calibration = self.report()?;
        report::check_finite(&calibration)?;
        Ok(calibration)
    }

    fn report(self) -> Result<Calibration, CalibrationError> {
        match self.problem {
            Owned::Stand(p) => {
                let fit = self.solver.finish(&p)?;
                Ok(report::report(
                    &p.nominal,
                    &p.keys,
                    &fit,
                    &STAND_CHANNELS,
                    Mode::Stand,
                ))
            }
            Owned::Field(p) => {
                let fit = self.solver.finish(&p)?;
                Ok(report::report(
                    p.nominal(),
                    p.keys(),
                    &fit,
                    &FIELD_CHANNELS,
                    Mode::Field,
                ))
            }
        }
    }

    /// Iterates to the end and gives the result.
    ///
    /// # Errors
    /// As [`CalibrationJob::iterate`] and [`CalibrationJob::finish`].
    pub fn run(mut self) -> Result<Calibration, CalibrationError> {
        while !self.done() {
            self.iterate()?;
        }
        self.finish()
    }
}
