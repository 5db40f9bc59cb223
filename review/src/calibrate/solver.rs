//! Levenberg–Marquardt on a small problem: central-difference Jacobian, Marquardt's diagonal
//! damping, Cholesky solves of the block-arrow normal equations ([`super::normal`]), and the
//! covariance at the solution.
//!
//! **Two sensor groups, two noises.** A station's residuals come from two sensors whose noise
//! differs by orders of magnitude on a real tool (MWD-grade: 0.004 m/s² of g against 70 nT of
//! 50 000), so one pooled residual variance would be wrong for both. Each group's variance is
//! estimated from its own residuals, with its own degrees of freedom:
//! `s²_g = RSS_g / (m_g − tr_g H)`, where `tr_g H` is the sum of the leverages of the group's
//! rows (`H = J (JᵀWJ)⁻¹ JᵀW`); the leverages of all rows add up to the number of unknowns,
//! and a group no fitted term moves has none. For weighted least squares with the true
//! weights `W = diag(1/σ²_g)`, `E[RSS_g] = σ²_g (m_g − tr_g H)` exactly, so `s²_g` is
//! unbiased. The fit is weighted by `1/s²_g` (re-estimated until the weights settle: only a
//! fit whose terms move both groups, the field mode's accelerometer terms, depends on them),
//! and the covariance is `(JᵀWJ)⁻¹` with those weights.

use fluxgate_model::LayoutError;

use super::CalibrationError;
use super::normal::{Inverse, Jacobian, Normal};

/// The sensor whose reading a residual row is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Group {
    /// The accelerometers (on a stand, g_x, g_y, g_z; in the field, |g| against 1).
    Accelerometers = 0,
    /// The fluxgates F_x, F_y, F_z.
    Fluxgates = 1,
}

impl Group {
    /// The sensor's name, for the messages.
    pub(crate) const fn name(self) -> &'static str {
        match self {
            Self::Accelerometers => "accelerometer",
            Self::Fluxgates => "fluxgate",
        }
    }
}

/// A least-squares problem: parameters → residuals, and how to differentiate them.
pub(crate) trait LeastSquares {
    /// The residuals at `p`, or why the layout there cannot be used.
    fn residuals(&self, p: &[f64]) -> Result<Vec<f64>, LayoutError>;
    /// The finite-difference step of parameter `i`.
    fn step(&self, i: usize) -> f64;
    /// Parameter `i`'s name, for the messages.
    fn name(&self, i: usize) -> &'static str;
    /// The sensor group of each of a station's residuals, in order (its length is the rows a
    /// station has).
    fn groups(&self) -> &'static [Group];
    /// `J`; by default a dense column per parameter, by central differences of
    /// [`LeastSquares::residuals`].
    fn jacobian(&self, p: &[f64]) -> Result<Jacobian, CalibrationError> {
        Ok(Jacobian::dense(
            (0..p.len())
                .map(|i| central_difference(self, p, i))
                .collect::<Result<_, _>>()?,
        ))
    }
}

/// Column `i` of `J` at `p` by central differences of `problem`'s residuals.
pub(crate) fn central_difference(
    problem: &(impl LeastSquares + ?Sized),
    p: &[f64],
    i: usize,
) -> Result<Vec<f64>, CalibrationError> {
    let h = problem.step(i);
    let mut up = p.to_vec();
    up[i] += h;
    let mut down = p.to_vec();
    down[i] -= h;
    let (ru, rd) = (problem.residuals(&up)?, problem.residuals(&down)?);
    Ok(ru
        .iter()
        .zip(&rd)
        .map(|(a, b)| (a - b) / (2.0 * h))
        .collect())
}

/// What one sensor group's residuals say at the solution.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct GroupFit {
    /// Residual rows of the group.
    pub rows: usize,
    /// The sum of their leverages: how many unknowns they determine.
    pub leverage: f64,
    /// Their sum of squares.
    pub rss: f64,
}

impl GroupFit {
    /// Whether some fitted term moves this group's readings.
    pub(crate) fn moved(&self) -> bool {
        self.leverage > 1e-9
    }

    /// Degrees of freedom, `rows − leverage`.
    pub(crate) fn dof(&self) -> f64 {
        self.rows as f64 - self.leverage
    }

    /// The residual variance `s²`, floored far below any real noise (noise-free readings
    /// leave rounding only).
    fn variance(&self) -> f64 {
        (self.rss / self.dof().max(1e-300)).max(VARIANCE_FLOOR)
    }
}

/// The least a group's residual variance is taken to be: (1e-15)², rounding of the unit
/// fields.
const VARIANCE_FLOOR: f64 = 1e-30;

/// Fewer degrees of freedom than this (of a group some term moves) leave σ unknown.
const MIN_DOF: f64 = 0.5;

/// What the solver found.
pub(crate) struct Fit {
    /// Where the fit started.
    pub start: Vec<f64>,
    /// Every unknown at the solution (shared terms, then each station's).
    pub parameters: Vec<f64>,
    pub residuals: Vec<f64>,
    /// The shared terms' covariance, `(JᵀWJ)⁻¹` with `W = diag(1/s²_g)`.
    pub covariance: super::normal::Dense,
    /// Each residual over its 1σ (`s_g √(1 − h_ii)`, its group's and its own leverage).
    pub standardized: Vec<f64>,
    /// The accelerometers' and the fluxgates' residuals ([`Group`] order).
    pub groups: [GroupFit; 2],
    pub iterations: usize,
    pub converged: bool,
}

const MAX_ITERATIONS: usize = 200;

/// Rounds of re-estimating the groups' weights, at most.
const MAX_REWEIGHTS: usize = 5;

fn cost(r: &[f64], w: impl Fn(usize) -> f64) -> f64 {
    r.iter().enumerate().map(|(i, x)| w(i) * x * x).sum()
}

/// [`identifiable`] for the Jacobian's columns `j` of the parameters `names` (shared only).
pub(crate) fn identifiable_names(
    keys: &[&'static str],
    j: &[Vec<f64>],
) -> Result<(), CalibrationError> {
    identifiable(&|i| keys[i], &Jacobian::dense(j.to_vec()), 1)
}

/// Names a term no reading depends on, or two the readings cannot tell apart (`name(i)`:
/// shared term `i`; a station's own unknown is "a station's azimuth").
fn identifiable(
    name: &dyn Fn(usize) -> &'static str,
    j: &Jacobian,
    stride: usize,
) -> Result<(), CalibrationError> {
    let (unit, shared_norms, local_norms) = j.unit_columns(stride);
    for (i, &norm) in shared_norms.iter().enumerate() {
        // Per unit of the key: a reading that moves less than 1e-12 per degree (or per unit
        // of a channel term) is not moved at all.
        if norm.is_nan() || norm <= 1e-12 {
            return Err(CalibrationError::NotExcited(name(i)));
        }
    }
    if local_norms.iter().any(|n| n.is_nan() || *n <= 1e-12) {
        return Err(CalibrationError::NotExcited(AZIMUTH));
    }
    // The normal equations of the columns scaled to unit length: their Cholesky factor
    // exists unless some combination of columns (nearly) vanishes.
    let m = j.shared.first().map_or(j.local.len(), Vec::len);
    let normal = Normal::new(&unit, &vec![0.0; m], stride, |_| 1.0);
    if normal.determined(1e-12) {
        return Ok(());
    }
    let k = j.shared.len();
    let Some(s) = normal.shared_complement() else {
        return Err(CalibrationError::NotExcited(AZIMUTH));
    };
    // A term the stations' own unknowns alone reproduce.
    for i in 0..k {
        if s.get(i, i) <= 1e-12 {
            return Err(CalibrationError::NotSeparable(name(i), AZIMUTH));
        }
    }
    // Else the pair of terms most alike once the stations' unknowns are taken out.
    let mut worst = (0, 1.min(k.saturating_sub(1)), 0.0_f64);
    for a in 0..k {
        for b in a + 1..k {
            let r = s.get(a, b).abs() / libm::sqrt(s.get(a, a) * s.get(b, b));
            if r > worst.2 {
                worst = (a, b, r);
            }
        }
    }
    Err(CalibrationError::NotSeparable(name(worst.0), name(worst.1)))
}

/// What a station's own unknown is called in the messages.
pub(crate) const AZIMUTH: &str = "a station's azimuth";

/// Levenberg–Marquardt one iteration at a time, so that a caller (the lab, once a frame) can
/// show progress and stay responsive: [`Solver::new`], [`Solver::iterate`] until
/// [`Solver::done`], then [`Solver::finish`].
#[derive(Clone, Debug)]
pub(crate) struct Solver {
    start: Vec<f64>,
    p: Vec<f64>,
    r: Vec<f64>,
    j: Jacobian,
    /// Each group's weight, relative ([`Group`] order).
    weights: [f64; 2],
    /// The rows' groups, one station's worth.
    groups: &'static [Group],
    lambda: f64,
    iterations: usize,
    reweights: usize,
    converged: bool,
}

impl Solver {
    /// Starts from `p`: the residuals and the Jacobian there, the check that every
    /// parameter is excited and separable, and that each sensor group some term moves has
    /// readings to spare for its σ.
    pub(crate) fn new(
        problem: &(impl LeastSquares + ?Sized),
        p: Vec<f64>,
    ) -> Result<Self, CalibrationError> {
        let r = problem.residuals(&p)?;
        let j = problem.jacobian(&p)?;
        let groups = problem.groups();
        let name = |i: usize| problem.name(i);
        identifiable(&name, &j, groups.len())?;
        let solver = Self {
            start: p.clone(),
            p,
            r,
            j,
            weights: [1.0; 2],
            groups,
            lambda: 1e-3,
            iterations: 0,
            reweights: 0,
            converged: false,
        };
        let (group_fits, _) = solver.group_fits(&name)?;
        check_dof(&group_fits)?;
        Ok(solver)
    }

    fn stride(&self) -> usize {
        self.groups.len()
    }

    fn group_of(&self, i: usize) -> Group {
        self.groups[i % self.groups.len()]
    }

    fn weight(&self, i: usize) -> f64 {
        self.weights[self.group_of(i) as usize]
    }

    fn normal(&self) -> Normal {
        Normal::new(&self.j, &self.r, self.stride(), |i| self.weight(i))
    }

    /// Whether the fit has converged or reached the iteration limit.
    pub(crate) fn done(&self) -> bool {
        self.converged || self.iterations >= MAX_ITERATIONS
    }

    /// Iterations taken so far.
    pub(crate) fn iterations(&self) -> usize {
        self.iterations
    }

    /// The residuals' root mean square at the current parameters.
    pub(crate) fn rms(&self) -> f64 {
        libm::sqrt(cost(&self.r, |_| 1.0) / self.r.len().max(1) as f64)
    }

    /// One iteration: the damped step that lowers the cost (raising the damping until one
    /// does), then the Jacobian at the new point; once converged, the groups' weights
    /// re-estimated, and the iterations go on if they moved.
    pub(crate) fn iterate(
        &mut self,
        problem: &(impl LeastSquares + ?Sized),
    ) -> Result<(), CalibrationError> {
        if self.done() {
            return Ok(());
        }
        self.iterations += 1;
        let normal = self.normal();
        let current = cost(&self.r, |i| self.weight(i));
        let mut accepted = false;
        while self.lambda < 1e20 {
            let Some(solution) = normal.solve(self.lambda) else {
                self.lambda *= 10.0;
                continue;
            };
            let step = solution.step;
            let trial: Vec<f64> = self.p.iter().zip(&step).map(|(x, d)| x + d).collect();
            let Ok(rt) = problem.residuals(&trial) else {
                self.lambda *= 10.0;
                continue;
            };
            let trial_cost = cost(&rt, |i| self.weight(i));
            if trial_cost <= current {
                let small = step
                    .iter()
                    .zip(&trial)
                    .all(|(d, x)| d.abs() <= 1e-11 * (1.0 + x.abs()));
                self.p = trial;
                self.r = rt;
                self.lambda = (self.lambda / 10.0).max(1e-15);
                accepted = true;
                self.converged = small || trial_cost == 0.0;
                break;
            }
            self.lambda *= 10.0;
        }
        if accepted {
            self.j = problem.jacobian(&self.p)?;
        } else {
            // No step lowers the cost: at the floor of rounding, the minimum.
            self.converged = true;
        }
        if self.converged {
            self.reweight()?;
        }
        Ok(())
    }

    /// Re-estimates the groups' weights from their residuals; if they moved (only a fit
    /// whose terms move both groups depends on them), the iterations go on.
    fn reweight(&mut self) -> Result<(), CalibrationError> {
        if self.reweights >= MAX_REWEIGHTS {
            return Ok(());
        }
        let (fits, _) = self.group_fits(&|_| AZIMUTH)?;
        if !fits.iter().all(GroupFit::moved) || !self.coupled() {
            return Ok(());
        }
        // Relative to the fluxgates', so that the cost keeps its scale.
        let reference = fits[Group::Fluxgates as usize].variance();
        let weights = fits.map(|g| reference / g.variance());
        let moved = weights
            .iter()
            .zip(&self.weights)
            .any(|(a, b)| (a - b).abs() > 1e-3 * b);
        if moved {
            self.weights = weights;
            self.reweights += 1;
            self.converged = false;
            self.lambda = 1e-3;
        }
        Ok(())
    }

    /// Whether some unknown moves rows of both groups (then the weights change the fit).
    fn coupled(&self) -> bool {
        let stride = self.stride();
        let touches = |c: &[f64], g: Group| {
            c.iter()
                .enumerate()
                .any(|(i, &x)| x != 0.0 && self.groups[i % stride] == g)
        };
        let shared = self
            .j
            .shared
            .iter()
            .any(|c| touches(c, Group::Accelerometers) && touches(c, Group::Fluxgates));
        shared
            || (touches(&self.j.local, Group::Accelerometers)
                && touches(&self.j.local, Group::Fluxgates))
    }

    /// Each group's rows, leverage and residual sum of squares at the current point, and
    /// the inverse they came from (`name`s the terms when the equations are singular).
    fn group_fits(
        &self,
        name: &dyn Fn(usize) -> &'static str,
    ) -> Result<([GroupFit; 2], Inverse), CalibrationError> {
        let inverse = self.normal().inverse().ok_or_else(|| {
            identifiable(name, &self.j, self.stride())
                .err()
                .unwrap_or(CalibrationError::NotExcited(name(0)))
        })?;
        let mut fits = [GroupFit {
            rows: 0,
            leverage: 0.0,
            rss: 0.0,
        }; 2];
        for (i, r) in self.r.iter().enumerate() {
            let g = &mut fits[self.group_of(i) as usize];
            g.rows += 1;
            g.leverage += inverse.leverage(&self.j, i, self.stride(), self.weight(i));
            g.rss += r * r;
        }
        Ok((fits, inverse))
    }

    /// The fit: the parameters, residuals, covariance and standardized residuals where the
    /// iterations stopped.
    pub(crate) fn finish(
        self,
        problem: &(impl LeastSquares + ?Sized),
    ) -> Result<Fit, CalibrationError> {
        let name = |i: usize| problem.name(i);
        let (groups, inverse) = self.group_fits(&name)?;
        check_dof(&groups)?;
        // The weights in true units: 1/s²_g of each group some term moves.
        let variance = groups.map(|g| g.variance());
        let moved: Vec<usize> = (0..2).filter(|&g| groups[g].moved()).collect();
        // The inverse was taken with the relative weights w_g; (JᵀWJ)⁻¹ with W = 1/s²_g is
        // it times s²_g / w_g... equal for every moved group once the weights have settled
        // (and exactly so when only one group is moved); else the covariance is recomputed.
        let settled = moved.iter().all(|&g| {
            let a = variance[g] * self.weights[g];
            let b = variance[moved[0]] * self.weights[moved[0]];
            (a - b).abs() <= 1e-9 * b
        });
        let (covariance, inverse) = if settled {
            let scale = moved
                .first()
                .map_or(1.0, |&g| variance[g] * self.weights[g]);
            let mut c = inverse.shared.clone();
            c.scale(scale);
            (c, inverse)
        } else {
            let w = |i: usize| 1.0 / variance[self.group_of(i) as usize];
            let exact = Normal::new(&self.j, &self.r, self.stride(), w)
                .inverse()
                .ok_or(CalibrationError::NotExcited(problem.name(0)))?;
            (exact.shared.clone(), exact)
        };
        let standardized = self
            .r
            .iter()
            .enumerate()
            .map(|(i, &r)| {
                let g = self.group_of(i) as usize;
                let w = if settled {
                    self.weights[g]
                } else {
                    1.0 / variance[g]
                };
                let h = inverse
                    .leverage(&self.j, i, self.stride(), w)
                    .clamp(0.0, 1.0);
                r / libm::sqrt(variance[g] * (1.0 - h).max(1e-12))
            })
            .collect();
        Ok(Fit {
            start: self.start,
            parameters: self.p,
            residuals: self.r,
            covariance,
            standardized,
            groups,
            iterations: self.iterations,
            converged: self.converged,
        })
    }
}

/// Each group some term moves must leave a degree of freedom for its σ.
fn check_dof(groups: &[GroupFit; 2]) -> Result<(), CalibrationError> {
    for (g, fit) in [Group::Accelerometers, Group::Fluxgates].iter().zip(groups) {
        if fit.moved() && fit.dof() < MIN_DOF {
            #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // ≤ the rows
            let unknowns = fit.leverage.round().max(0.0) as usize;
            return Err(CalibrationError::NoDegreesOfFreedom {
                sensors: g.name(),
                readings: fit.rows,
                unknowns,
            });
        }
    }
    Ok(())
}
