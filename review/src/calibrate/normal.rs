//! The normal equations of a fit whose unknowns are a few shared terms and, optionally, one
//! nuisance unknown per station (the field mode's azimuths), each moving only its own
//! station's residuals.
//!
//! `Jᵀ W J` is then a block arrow: a dense k × k block of the shared terms, a border of one
//! k-vector per station, and a diagonal of one number per station. The per-station unknowns
//! are eliminated (the Schur complement `S = A − Σ b bᵀ / d`), so a solve costs O(N k²) for N
//! stations rather than O((N + k)³), and memory grows as N, not N².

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

    /// Its rows (and columns).
    #[must_use]
    pub fn size(&self) -> usize {
        self.n
    }

    /// The entry at row `i`, column `j`.
    #[must_use]
    pub fn get(&self, i: usize, j: usize) -> f64 {
        self.data[i * self.n + j]
    }

    pub(crate) fn set(&mut self, i: usize, j: usize, v: f64) {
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
    pub(crate) fn cholesky(&self, tiny: f64) -> Option<Self> {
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
    pub(crate) fn cholesky_solve(&self, b: &[f64]) -> Vec<f64> {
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

    /// Every entry times `factor`.
    pub(crate) fn scale(&mut self, factor: f64) {
        for x in &mut self.data {
            *x *= factor;
        }
    }

    /// `xᵀ self x`.
    pub(crate) fn quadratic(&self, x: &[f64]) -> f64 {
        (0..self.n)
            .map(|i| x[i] * (0..self.n).map(|j| self.get(i, j) * x[j]).sum::<f64>())
            .sum()
    }
}

/// The Jacobian of a fit's residuals: a dense column per shared term, and, when there are
/// per-station unknowns, one derivative per residual row: row `i`'s per-station unknown is
/// station `i / stride`'s, and it moves no other station's rows.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Jacobian {
    /// `∂r/∂p` of each shared term, over every residual.
    pub shared: Vec<Vec<f64>>,
    /// `∂r_i/∂q_(i / stride)` for each residual row `i` (empty: no per-station unknowns).
    pub local: Vec<f64>,
}

impl Jacobian {
    /// Only shared terms, one column each.
    pub(crate) fn dense(columns: Vec<Vec<f64>>) -> Self {
        Self {
            shared: columns,
            local: Vec::new(),
        }
    }

    /// How many unknowns there are per station (0 or 1).
    pub(crate) fn has_local(&self) -> bool {
        !self.local.is_empty()
    }

    /// This Jacobian with each column (shared, and each station's local one) scaled to unit
    /// length, and those lengths; a column of zero length is left as it is.
    pub(crate) fn unit_columns(&self, stride: usize) -> (Self, Vec<f64>, Vec<f64>) {
        let norm = |c: &[f64]| libm::sqrt(c.iter().map(|x| x * x).sum());
        let shared_norms: Vec<f64> = self.shared.iter().map(|c| norm(c)).collect();
        let local_norms: Vec<f64> = if self.has_local() {
            self.local.chunks(stride).map(norm).collect()
        } else {
            Vec::new()
        };
        let scale = |x: f64, n: f64| if n > 0.0 { x / n } else { x };
        let shared = self
            .shared
            .iter()
            .zip(&shared_norms)
            .map(|(c, &n)| c.iter().map(|&x| scale(x, n)).collect())
            .collect();
        let local = self
            .local
            .iter()
            .enumerate()
            .map(|(i, &x)| scale(x, local_norms[i / stride]))
            .collect();
        (Self { shared, local }, shared_norms, local_norms)
    }
}

/// `Jᵀ W J` and `Jᵀ W r` in block-arrow form.
#[derive(Clone, Debug)]
pub(crate) struct Normal {
    /// The shared terms' block, k × k.
    a: Dense,
    /// Each station's border: `Σ w ∂r/∂p ∂r/∂q` over its rows, one k-vector a station.
    border: Vec<Vec<f64>>,
    /// Each station's diagonal: `Σ w (∂r/∂q)²` over its rows.
    diagonal: Vec<f64>,
    /// `Jᵀ W r` of the shared terms.
    gradient_shared: Vec<f64>,
    /// `Jᵀ W r` of each station's unknown.
    gradient_local: Vec<f64>,
}

/// A solve of the normal equations.
pub(crate) struct Solution {
    /// The shared terms' unknowns, then each station's.
    pub step: Vec<f64>,
}

impl Normal {
    /// The normal equations of `j` with residuals `r`, row `i` weighted by `weight(i)`.
    pub(crate) fn new(
        j: &Jacobian,
        r: &[f64],
        stride: usize,
        weight: impl Fn(usize) -> f64,
    ) -> Self {
        let k = j.shared.len();
        let m = r.len();
        let mut a = Dense::zeros(k);
        let mut gradient_shared = vec![0.0; k];
        let mut row = vec![0.0; k];
        let stations = if j.has_local() { m / stride.max(1) } else { 0 };
        let mut border = vec![vec![0.0; k]; stations];
        let mut diagonal = vec![0.0; stations];
        let mut gradient_local = vec![0.0; stations];
        for i in 0..m {
            let w = weight(i);
            for (p, c) in row.iter_mut().zip(&j.shared) {
                *p = c[i];
            }
            for p in 0..k {
                let wp = w * row[p];
                if wp == 0.0 {
                    continue;
                }
                for (q, &x) in row.iter().enumerate().take(p + 1) {
                    a.add(p, q, wp * x);
                }
                gradient_shared[p] += wp * r[i];
            }
            if stations > 0 {
                let s = i / stride;
                let v = j.local[i];
                let wv = w * v;
                for p in 0..k {
                    border[s][p] += wv * row[p];
                }
                diagonal[s] += wv * v;
                gradient_local[s] += wv * r[i];
            }
        }
        for p in 0..k {
            for q in 0..p {
                a.set(q, p, a.get(p, q));
            }
        }
        Self {
            a,
            border,
            diagonal,
            gradient_shared,
            gradient_local,
        }
    }

    /// The shared terms' Schur complement `S = A' − Σ b bᵀ / d'`, with every diagonal entry
    /// of `A` and each `d` multiplied by `1 + lambda` (Marquardt's damping); `None` when a
    /// station's unknown moves nothing.
    fn schur(&self, lambda: f64) -> Option<(Dense, Vec<f64>)> {
        let k = self.a.n;
        let mut s = self.a.clone();
        for i in 0..k {
            s.set(i, i, self.a.get(i, i) * (1.0 + lambda));
        }
        let mut d = Vec::with_capacity(self.diagonal.len());
        for (b, &diag) in self.border.iter().zip(&self.diagonal) {
            let dd = diag * (1.0 + lambda);
            if !(dd > 0.0 && dd.is_finite()) {
                return None;
            }
            for p in 0..k {
                let bp = b[p] / dd;
                if bp == 0.0 {
                    continue;
                }
                for (q, &x) in b.iter().enumerate() {
                    s.add(p, q, -bp * x);
                }
            }
            d.push(dd);
        }
        Some((s, d))
    }

    /// The Gauss–Newton step `δ` of `(JᵀWJ + λ diag) δ = −JᵀWr`, shared terms first, or `None`
    /// when the damped equations are not positive definite.
    pub(crate) fn solve(&self, lambda: f64) -> Option<Solution> {
        let (s, d) = self.schur(lambda)?;
        let k = self.a.n;
        let mut rhs: Vec<f64> = self.gradient_shared.iter().map(|g| -g).collect();
        for ((b, &dd), &gl) in self.border.iter().zip(&d).zip(&self.gradient_local) {
            for p in 0..k {
                rhs[p] += b[p] * gl / dd;
            }
        }
        let shared = s.cholesky(0.0)?.cholesky_solve(&rhs);
        let mut step = shared.clone();
        for ((b, &dd), &gl) in self.border.iter().zip(&d).zip(&self.gradient_local) {
            let coupling: f64 = b.iter().zip(&shared).map(|(x, y)| x * y).sum();
            step.push((-gl - coupling) / dd);
        }
        if step.iter().all(|x| x.is_finite()) {
            Some(Solution { step })
        } else {
            None
        }
    }

    /// What the covariance needs of these (undamped) equations: the shared block of
    /// `(JᵀWJ)⁻¹` (= `S⁻¹`) and each station's `b / d` and `d`, or `None` when they are
    /// singular.
    pub(crate) fn inverse(&self) -> Option<Inverse> {
        let (s, d) = self.schur(0.0)?;
        let shared = s.inverse()?;
        let coupling = self
            .border
            .iter()
            .zip(&d)
            .map(|(b, &dd)| b.iter().map(|x| x / dd).collect())
            .collect();
        Some(Inverse {
            shared,
            coupling,
            diagonal: d,
        })
    }

    /// The damped Schur complement's Cholesky factor exists (with pivots above `tiny` of
    /// the diagonal): every unknown is determined.
    pub(crate) fn determined(&self, tiny: f64) -> bool {
        self.schur(0.0)
            .is_some_and(|(s, _)| s.cholesky(tiny).is_some())
    }

    /// The shared terms' Schur complement, undamped (for naming what is not determined).
    pub(crate) fn shared_complement(&self) -> Option<Dense> {
        self.schur(0.0).map(|(s, _)| s)
    }
}

/// `(JᵀWJ)⁻¹` in block-arrow form: enough for the shared terms' covariance and for the
/// leverage of each residual row.
pub(crate) struct Inverse {
    /// The shared terms' block of the inverse, `S⁻¹`.
    pub shared: Dense,
    /// Each station's `b / d`.
    coupling: Vec<Vec<f64>>,
    /// Each station's `d`.
    diagonal: Vec<f64>,
}

impl Inverse {
    /// The leverage `w_i J_iᵀ (JᵀWJ)⁻¹ J_i` of residual row `i` (weight `w`): with `u` the
    /// row's shared part and `v` its station's local derivative,
    /// `(u − v b/d)ᵀ S⁻¹ (u − v b/d) + v²/d`, times `w`.
    pub(crate) fn leverage(&self, j: &Jacobian, i: usize, stride: usize, w: f64) -> f64 {
        let mut u: Vec<f64> = j.shared.iter().map(|c| c[i]).collect();
        let mut local = 0.0;
        if j.has_local() {
            let s = i / stride;
            let v = j.local[i];
            for (x, c) in u.iter_mut().zip(&self.coupling[s]) {
                *x -= v * c;
            }
            local = v * v / self.diagonal[s];
        }
        w * (self.shared.quadratic(&u) + local)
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

    /// A small block-arrow problem, written out dense: 2 shared unknowns, 3 stations of 2
    /// rows with one local unknown each.
    fn problem() -> (Jacobian, Vec<f64>, Vec<f64>) {
        let shared = vec![
            vec![1.0, 0.5, -0.3, 2.0, 0.7, -1.1],
            vec![0.2, -1.0, 0.9, 0.4, -0.6, 1.3],
        ];
        let local = vec![0.8, -0.4, 1.5, 0.3, -0.9, 0.6];
        let r = vec![0.1, -0.2, 0.05, 0.3, -0.15, 0.25];
        let w = vec![1.0, 4.0, 1.0, 4.0, 1.0, 4.0];
        (Jacobian { shared, local }, r, w)
    }

    /// The same Jacobian as 5 dense columns.
    fn dense_columns(j: &Jacobian) -> Vec<Vec<f64>> {
        let mut columns = j.shared.clone();
        for s in 0..3 {
            let mut c = vec![0.0; 6];
            c[2 * s] = j.local[2 * s];
            c[2 * s + 1] = j.local[2 * s + 1];
            columns.push(c);
        }
        columns
    }

    #[test]
    fn the_schur_solve_and_leverages_are_the_dense_ones() {
        let (j, r, w) = problem();
        let normal = Normal::new(&j, &r, 2, |i| w[i]);
        let columns = dense_columns(&j);
        let dense = Normal::new(&Jacobian::dense(columns.clone()), &r, 2, |i| w[i]);
        for lambda in [0.0, 1e-3, 0.5] {
            let a = normal.solve(lambda).expect("solves").step;
            let b = dense.solve(lambda).expect("solves").step;
            for (x, y) in a.iter().zip(&b) {
                assert!((x - y).abs() < 1e-12, "{a:?} vs {b:?}");
            }
        }
        let arrow = normal.inverse().expect("inverse");
        let full = dense.inverse().expect("inverse");
        for p in 0..2 {
            for q in 0..2 {
                assert!((arrow.shared.get(p, q) - full.shared.get(p, q)).abs() < 1e-12);
            }
        }
        let mut trace = 0.0;
        for (i, &wi) in w.iter().enumerate() {
            let a = arrow.leverage(&j, i, 2, wi);
            let b = full.leverage(&Jacobian::dense(columns.clone()), i, 2, wi);
            assert!((a - b).abs() < 1e-12, "row {i}: {a} vs {b}");
            trace += a;
        }
        // The leverages add up to the number of unknowns.
        assert!((trace - 5.0).abs() < 1e-12, "{trace}");
    }
}
