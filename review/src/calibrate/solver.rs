//! Levenberg–Marquardt on a small dense problem: central-difference Jacobian, Marquardt's
//! diagonal damping, Cholesky solves, and the covariance `(JᵀJ)⁻¹` at the solution.

use fluxgate_model::LayoutError;

use super::CalibrationError;

/// A least-squares problem: parameters → residuals, and how to differentiate them.
pub(crate) trait LeastSquares {
    /// The residuals at `p`, or why the layout there cannot be used.
    fn residuals(&self, p: &[f64]) -> Result<Vec<f64>, LayoutError>;
    /// The finite-difference step of parameter `i`.
    fn step(&self, i: usize) -> f64;
    /// Parameter `i`'s name, for the messages.
    fn name(&self, i: usize) -> &'static str;
    /// `J` column by column (each of the residuals' length); by default central differences
    /// of [`LeastSquares::residuals`].
    fn jacobian(&self, p: &[f64]) -> Result<Vec<Vec<f64>>, CalibrationError> {
        (0..p.len())
            .map(|i| central_difference(self, p, i))
            .collect()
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

/// A square matrix, row-major, for the normal equations.
#[derive(Clone, Debug, PartialEq)]
pub struct Dense {
    n: usize,
    data: Vec<f64>,
}

impl Dense {
    pub(crate) fn zeros(n: usize) -> Self {
        Self {
            n,
            data: vec![0.0; n * n],
        }
    }

    /// The entry at row `i`, column `j`.
    #[must_use]
    pub fn get(&self, i: usize, j: usize) -> f64 {
        self.data[i * self.n + j]
    }

    fn set(&mut self, i: usize, j: usize, v: f64) {
        self.data[i * self.n + j] = v;
    }

    pub(crate) fn add(&mut self, i: usize, j: usize, v: f64) {
        self.data[i * self.n + j] += v;
    }

    pub(crate) fn add_all(&mut self, other: &Self) {
        for (a, b) in self.data.iter_mut().zip(&other.data) {
            *a += b;
        }
    }

    /// `log det` of this symmetric positive definite matrix, or `None` when it is not.
    pub(crate) fn log_det(&self) -> Option<f64> {
        let l = self.cholesky(0.0)?;
        Some((0..self.n).map(|i| 2.0 * libm::log(l.get(i, i))).sum())
    }

    /// The inverse of this symmetric positive definite matrix, or `None` when it is not
    /// (pivots below 1e-14 of the diagonal).
    pub(crate) fn inverse(&self) -> Option<Self> {
        let l = self.cholesky(1e-14)?;
        let n = self.n;
        let mut inverse = Self::zeros(n);
        for col in 0..n {
            let mut e = vec![0.0; n];
            e[col] = 1.0;
            for (row, v) in l.cholesky_solve(&e).into_iter().enumerate() {
                inverse.set(row, col, v);
            }
        }
        Some(inverse)
    }

    /// `L` with `L Lᵀ = self`, or `None` when a pivot is not positive (relative to the
    /// diagonal: below `tiny` of it).
    fn cholesky(&self, tiny: f64) -> Option<Self> {
        let n = self.n;
        let mut l = Self::zeros(n);
        for i in 0..n {
            for j in 0..=i {
                let mut sum = self.get(i, j);
                for k in 0..j {
                    sum -= l.get(i, k) * l.get(j, k);
                }
                if i == j {
                    let positive = sum.is_finite() && sum > tiny * self.get(i, i).abs();
                    if !positive {
                        return None;
                    }
                    l.set(i, i, libm::sqrt(sum));
                } else {
                    l.set(i, j, sum / l.get(j, j));
                }
            }
        }
        Some(l)
    }

    /// Solves `L Lᵀ x = b` for this `L`.
    fn cholesky_solve(&self, b: &[f64]) -> Vec<f64> {
        let n = self.n;
        let mut y = b.to_vec();
        for i in 0..n {
            for k in 0..i {
                y[i] -= self.get(i, k) * y[k];
            }
            y[i] /= self.get(i, i);
        }
        for i in (0..n).rev() {
            for k in i + 1..n {
                y[i] -= self.get(k, i) * y[k];
            }
            y[i] /= self.get(i, i);
        }
        y
    }
}

/// What the solver found.
pub(crate) struct Fit {
    /// Where the fit started.
    pub start: Vec<f64>,
    pub parameters: Vec<f64>,
    pub residuals: Vec<f64>,
    /// `(JᵀJ)⁻¹` at the solution.
    pub covariance: Dense,
    pub iterations: usize,
    pub converged: bool,
}

const MAX_ITERATIONS: usize = 200;

/// `JᵀJ` and `Jᵀr`.
fn normal_equations(j: &[Vec<f64>], r: &[f64]) -> (Dense, Vec<f64>) {
    let n = j.len();
    let mut a = Dense::zeros(n);
    for p in 0..n {
        for q in 0..=p {
            let v: f64 = j[p].iter().zip(&j[q]).map(|(x, y)| x * y).sum();
            a.set(p, q, v);
            a.set(q, p, v);
        }
    }
    let g = j
        .iter()
        .map(|col| col.iter().zip(r).map(|(x, y)| x * y).sum())
        .collect();
    (a, g)
}

fn cost(r: &[f64]) -> f64 {
    r.iter().map(|x| x * x).sum()
}

/// Names a term no reading depends on, or two the readings cannot tell apart.
fn identifiable(
    problem: &(impl LeastSquares + ?Sized),
    j: &[Vec<f64>],
) -> Result<(), CalibrationError> {
    let names: Vec<&'static str> = (0..j.len()).map(|i| problem.name(i)).collect();
    identifiable_names(&names, j)
}

/// [`identifiable`] for the Jacobian's columns `j` of the parameters `names`.
pub(crate) fn identifiable_names(
    keys: &[&'static str],
    j: &[Vec<f64>],
) -> Result<(), CalibrationError> {
    let norms: Vec<f64> = j.iter().map(|c| libm::sqrt(cost(c))).collect();
    for (i, &norm) in norms.iter().enumerate() {
        // Per unit of the key: a reading that moves less than 1e-12 per degree (or per unit
        // of a channel term) is not moved at all.
        if norm.is_nan() || norm <= 1e-12 {
            return Err(CalibrationError::NotExcited(keys[i]));
        }
    }
    // The normal equations of the columns scaled to unit length: their Cholesky factor
    // exists unless some combination of columns (nearly) vanishes.
    let scaled: Vec<Vec<f64>> = j
        .iter()
        .zip(&norms)
        .map(|(c, n)| c.iter().map(|x| x / n).collect())
        .collect();
    let (c, _) = normal_equations(&scaled, &vec![0.0; scaled[0].len()]);
    if c.cholesky(1e-12).is_some() {
        return Ok(());
    }
    let n = keys.len();
    let mut worst = (0, 1.min(n - 1), 0.0_f64);
    for a in 0..n {
        for b in a + 1..n {
            if c.get(a, b).abs() > worst.2 {
                worst = (a, b, c.get(a, b).abs());
            }
        }
    }
    Err(CalibrationError::NotSeparable(keys[worst.0], keys[worst.1]))
}

/// Levenberg–Marquardt one iteration at a time, so that a caller (the lab, once a frame) can
/// show progress and stay responsive: [`Solver::new`], [`Solver::iterate`] until
/// [`Solver::done`], then [`Solver::finish`].
#[derive(Clone, Debug)]
pub(crate) struct Solver {
    start: Vec<f64>,
    p: Vec<f64>,
    r: Vec<f64>,
    j: Vec<Vec<f64>>,
    lambda: f64,
    iterations: usize,
    converged: bool,
}

impl Solver {
    /// Starts from `p`: the residuals and the Jacobian there, and the check that every
    /// parameter is excited and separable.
    pub(crate) fn new(
        problem: &(impl LeastSquares + ?Sized),
        p: Vec<f64>,
    ) -> Result<Self, CalibrationError> {
        let r = problem.residuals(&p)?;
        let j = problem.jacobian(&p)?;
        identifiable(problem, &j)?;
        Ok(Self {
            start: p.clone(),
            p,
            r,
            j,
            lambda: 1e-3,
            iterations: 0,
            converged: false,
        })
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
        libm::sqrt(cost(&self.r) / self.r.len().max(1) as f64)
    }

    /// One iteration: the damped step that lowers the cost (raising the damping until one
    /// does), then the Jacobian at the new point.
    pub(crate) fn iterate(
        &mut self,
        problem: &(impl LeastSquares + ?Sized),
    ) -> Result<(), CalibrationError> {
        if self.done() {
            return Ok(());
        }
        self.iterations += 1;
        let (a, g) = normal_equations(&self.j, &self.r);
        let current = cost(&self.r);
        let mut accepted = false;
        while self.lambda < 1e20 {
            let mut damped = a.clone();
            for i in 0..self.p.len() {
                damped.set(i, i, a.get(i, i) * (1.0 + self.lambda));
            }
            let Some(l) = damped.cholesky(0.0) else {
                self.lambda *= 10.0;
                continue;
            };
            let step = l.cholesky_solve(&g.iter().map(|x| -x).collect::<Vec<_>>());
            let trial: Vec<f64> = self.p.iter().zip(&step).map(|(x, d)| x + d).collect();
            let Ok(rt) = problem.residuals(&trial) else {
                self.lambda *= 10.0;
                continue;
            };
            if cost(&rt) <= current {
                let small = step
                    .iter()
                    .zip(&trial)
                    .all(|(d, x)| d.abs() <= 1e-11 * (1.0 + x.abs()));
                self.p = trial;
                self.r = rt;
                self.lambda = (self.lambda / 10.0).max(1e-15);
                accepted = true;
                self.converged = small || cost(&self.r) == 0.0;
                break;
            }
            self.lambda *= 10.0;
        }
        if !accepted {
            // No step lowers the cost: at the floor of rounding, the minimum.
            self.converged = true;
            return Ok(());
        }
        self.j = problem.jacobian(&self.p)?;
        Ok(())
    }

    /// The fit: the parameters, residuals and `(JᵀJ)⁻¹` where the iterations stopped.
    pub(crate) fn finish(
        self,
        problem: &(impl LeastSquares + ?Sized),
    ) -> Result<Fit, CalibrationError> {
        let (a, _) = normal_equations(&self.j, &self.r);
        let covariance = a.inverse().ok_or_else(|| {
            identifiable(problem, &self.j)
                .err()
                .unwrap_or(CalibrationError::NotExcited(problem.name(0)))
        })?;
        Ok(Fit {
            start: self.start,
            parameters: self.p,
            residuals: self.r,
            covariance,
            iterations: self.iterations,
            converged: self.converged,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cholesky_solves_and_refuses_a_singular_matrix() {
        let mut a = Dense::zeros(2);
        for (i, j, v) in [(0, 0, 4.0), (0, 1, 2.0), (1, 0, 2.0), (1, 1, 3.0)] {
            a.set(i, j, v);
        }
        let x = a
            .cholesky(0.0)
            .expect("positive definite")
            .cholesky_solve(&[2.0, 1.0]);
        assert!((4.0 * x[0] + 2.0 * x[1] - 2.0).abs() < 1e-15);
        assert!((2.0 * x[0] + 3.0 * x[1] - 1.0).abs() < 1e-15);
        a.set(1, 1, 1.0);
        assert!(a.cholesky(1e-12).is_none(), "singular");
    }
}
