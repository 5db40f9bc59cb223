//! The two figures of a layout's `K` a review table shows: how much it amplifies reading
//! noise, and how close it is to singular.

use glam::DMat3;

/// The noise gain of the exact recovery `m = K⁻¹ F`: independent noise σ on each fluxgate
/// becomes σ‖row i of K⁻¹‖ on `m_i`; the largest of the three. For a single tilt β it is
/// eq. (7)'s `√(1 + sin²β) / cos β`; 1 for the orthogonal sensor.
#[must_use]
pub fn noise_gain(k: DMat3) -> f64 {
    let p = k.inverse().transpose(); // columns of Pᵀ are the rows of P
    [p.x_axis, p.y_axis, p.z_axis]
        .iter()
        .map(|row| row.length())
        .fold(0.0, f64::max)
}

/// `K`'s condition number in the 2-norm, `‖K‖ ‖K⁻¹‖ = σ_max / σ_min`: each norm the square
/// root of the largest eigenvalue of `KᵀK` and of `K⁻ᵀK⁻¹` (cyclic Jacobi rotations to
/// convergence). Taking both largest eigenvalues, rather than the smallest of `KᵀK`, keeps the
/// figure accurate for an ill-conditioned `K`.
#[must_use]
pub fn condition_number(k: DMat3) -> f64 {
    let largest = |m: DMat3| {
        symmetric_eigenvalues(m.transpose() * m)
            .into_iter()
            .fold(0.0, f64::max)
    };
    libm::sqrt(largest(k) * largest(k.inverse()))
}

/// The eigenvalues of a symmetric 3×3 matrix, by cyclic Jacobi rotations (each zeroes one
/// off-diagonal pair: `a'_pp = a_pp − t a_pq`, `a'_qq = a_qq + t a_pq`, with `t = tan` of the
/// rotation's angle, the smaller root of `t² + 2ϑt − 1 = 0`, `ϑ = (a_qq − a_pp) / 2a_pq`).
pub(crate) fn symmetric_eigenvalues(m: DMat3) -> [f64; 3] {
    let mut a = m.to_cols_array_2d();
    for _ in 0..64 {
        let off = a[0][1].abs() + a[0][2].abs() + a[1][2].abs();
        let diagonal = a[0][0].abs() + a[1][1].abs() + a[2][2].abs();
        if off <= 1e-17 * diagonal {
            break;
        }
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            let apq = a[p][q];
            if apq == 0.0 {
                continue;
            }
            let theta = (a[q][q] - a[p][p]) / (2.0 * apq);
            let t = if theta >= 0.0 {
                1.0 / (theta + libm::sqrt(theta * theta + 1.0))
            } else {
                -1.0 / (-theta + libm::sqrt(theta * theta + 1.0))
            };
            let c = 1.0 / libm::sqrt(t * t + 1.0);
            let s = t * c;
            a[p][p] -= t * apq;
            a[q][q] += t * apq;
            a[p][q] = 0.0;
            a[q][p] = 0.0;
            let r = 3 - p - q; // the third index
            let (arp, arq) = (a[r][p], a[r][q]);
            a[r][p] = c * arp - s * arq;
            a[p][r] = a[r][p];
            a[r][q] = s * arp + c * arq;
            a[q][r] = a[r][q];
        }
    }
    [a[0][0], a[1][1], a[2][2]]
}

#[cfg(test)]
mod tests {
    use super::{condition_number, noise_gain, symmetric_eigenvalues};
    use glam::{DMat3, DVec3};

    /// A matrix built as `R₁ diag(s) R₂` has singular values `s`: the condition number is
    /// their ratio; eigenvalues of a rotated diagonal come back.
    #[test]
    fn against_matrices_of_known_singular_values() {
        for (s, a1, a2) in [
            ([1.0, 1.0, 1.0], 0.3, -1.2),
            ([2.0, 0.5, 1.0], 0.7, 0.2),
            ([1e3, 1.0, 1e-2], -2.1, 1.4),
        ] {
            let r1 = DMat3::from_axis_angle(DVec3::new(1.0, 2.0, -0.5).normalize(), a1);
            let r2 = DMat3::from_axis_angle(DVec3::new(-0.3, 0.1, 1.0).normalize(), a2);
            let k = r1 * DMat3::from_diagonal(DVec3::from_array(s)) * r2;
            let want = s.iter().fold(0.0f64, |m, v| m.max(*v))
                / s.iter().fold(f64::INFINITY, |m, v| m.min(*v));
            assert!(
                (condition_number(k) / want - 1.0).abs() < 1e-9,
                "{s:?}: {}",
                condition_number(k)
            );
            let mut e = symmetric_eigenvalues(
                r1 * DMat3::from_diagonal(DVec3::from_array(s)) * r1.transpose(),
            );
            e.sort_by(f64::total_cmp);
            let mut sorted = s;
            sorted.sort_by(f64::total_cmp);
            for (a, b) in e.iter().zip(sorted) {
                assert!((a - b).abs() < 1e-9 * b.max(1.0), "{e:?} {s:?}");
            }
        }
    }

    /// Eq. (7)'s noise price for a single tilt, and 1 for the orthogonal sensor.
    #[test]
    fn the_noise_gain_is_eq_7s_for_one_tilt() {
        assert!((noise_gain(DMat3::IDENTITY) - 1.0).abs() < 1e-15);
        for beta in [10.0f64, 35.0, 60.0] {
            let (s, c) = beta.to_radians().sin_cos();
            // Rows: F_x tilted in the x z plane, F_y and F_z along their axes.
            let k = DMat3::from_cols(
                DVec3::new(c, 0.0, 0.0),
                DVec3::new(0.0, 1.0, 0.0),
                DVec3::new(-s, 0.0, 1.0),
            );
            let want = (1.0 + s * s).sqrt() / c;
            assert!((noise_gain(k) - want).abs() < 1e-12, "{beta}");
        }
    }
}
