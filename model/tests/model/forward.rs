//! The forward model: closed forms against the matrix products, and the misprints pinned.

use fluxgate_model::forward::{self, closed_form};
use fluxgate_model::printed;
use fluxgate_model::{Angle, Axis, Field, Fluxgate, Layout, Orientation, plane_rotation};
use glam::{DMat3, DVec3};

use crate::support::{CASES, Sweep};

model_test! {
    /// `A(axis, a)` is glam's active rotation transposed, and orthonormal.
    fn plane_rotations_are_passive_and_orthonormal() {
        let mut sweep = Sweep::new(1);
        for _ in 0..CASES {
            let a = Angle::from_degrees(sweep.uniform(-360.0, 360.0));
            for (axis, active) in [
                (Axis::X, DMat3::from_rotation_x(a.radians())),
                (Axis::Y, DMat3::from_rotation_y(a.radians())),
                (Axis::Z, DMat3::from_rotation_z(a.radians())),
            ] {
                let passive = plane_rotation(axis, a);
                assert!(passive.abs_diff_eq(active.transpose(), 1e-15), "{axis:?} {a:?}");
                assert!((passive * passive.transpose()).abs_diff_eq(DMat3::IDENTITY, 1e-15));
                assert!((passive.determinant() - 1.0).abs() < 1e-15);
            }
        }
    }
}

model_test! {
    /// Eq. (2) equals `A(z, φ) A(y, θ) G`.
    fn gravity_closed_form_matches_matrices() {
        let mut sweep = Sweep::new(2);
        for _ in 0..CASES {
            let o = sweep.orientation();
            let by_matrices = forward::gravity_in_body(&o).components();
            let by_closed_form = closed_form::gravity_in_body(&o).components();
            assert!(by_matrices.abs_diff_eq(by_closed_form, 1e-15), "{o:?}");
        }
    }
}

model_test! {
    /// Eq. (3), corrected, equals `A(z, φ) A(y, θ) A(z, α) M`.
    fn field_closed_form_matches_matrices() {
        let mut sweep = Sweep::new(3);
        for _ in 0..CASES {
            let (o, f) = (sweep.orientation(), sweep.field());
            let by_matrices = forward::field_in_body(&o, &f).components();
            let by_closed_form = closed_form::field_in_body(&o, &f).components();
            assert!(by_matrices.abs_diff_eq(by_closed_form, 1e-15), "{o:?} {f:?}");
        }
    }
}

model_test! {
    /// The printed m_y (eq. 3, "− sin φ · sin α") disagrees with the matrices: pinned at a
    /// generic orientation, and its error is exactly the misprinted term.
    fn printed_m_y_is_a_misprint() {
        let o = Orientation::from_degrees(30.0, 50.0, 20.0);
        let f = Field::from_dip_degrees(60.0);
        let true_m_y = forward::field_in_body(&o, &f).components().y;
        let printed_m_y = printed::field_y_in_body_as_printed(&o, &f);
        assert!((true_m_y - printed_m_y).abs() > 0.1, "{true_m_y} vs {printed_m_y}");
        // printed − true = cos ν · sin α · (sin φ + cos φ)
        let (a, phi) = (o.azimuth, o.visir);
        let expected = f.dip.cos() * a.sin() * (phi.sin() + phi.cos());
        assert!((printed_m_y - true_m_y - expected).abs() < 1e-15);
        // Over a sweep the printed form is wrong whenever that term is not zero.
        let mut sweep = Sweep::new(4);
        for _ in 0..CASES {
            let (o, f) = (sweep.orientation(), sweep.field());
            let term = f.dip.cos() * o.azimuth.sin() * (o.visir.sin() + o.visir.cos());
            let diff = printed::field_y_in_body_as_printed(&o, &f)
                - forward::field_in_body(&o, &f).components().y;
            assert!((diff - term).abs() < 1e-14);
        }
    }
}

model_test! {
    /// The closed-form coefficients k, l, n (after eq. 10) equal the rows of the matrix
    /// products of eqs. (8)–(9), and every row is a unit vector.
    fn coefficients_match_matrices() {
        let mut sweep = Sweep::new(5);
        for _ in 0..CASES {
            let layout = sweep.layout();
            let k = layout.fluxgates_from_body();
            let rows = layout.coefficients().rows();
            for (i, row) in rows.iter().enumerate() {
                assert!(k.row(i).abs_diff_eq(*row, 1e-15), "{layout:?} row {i}");
                assert!((row.length() - 1.0).abs() < 1e-15);
            }
        }
    }
}

model_test! {
    /// Eq. (6): with no deviations, M_x = cos β1 m_x − sin β1 m_z, M_y = cos β2 m_y +
    /// sin β2 m_z, M_z = m_z, and the fluxgate axes lie in their planes at β to their axes.
    fn tilted_readings_match_eq_6() {
        let mut sweep = Sweep::new(6);
        for _ in 0..CASES {
            let (o, f, layout) = (sweep.orientation(), sweep.field(), sweep.tilted_layout());
            let m = forward::field_in_body(&o, &f).components();
            let readings = forward::simulate(&o, &f, &layout).fluxgates.components();
            let (b1, b2) = (layout.beta1, layout.beta2);
            let expected = DVec3::new(
                b1.cos() * m.x - b1.sin() * m.z,
                b2.cos() * m.y + b2.sin() * m.z,
                m.z,
            );
            assert!(readings.abs_diff_eq(expected, 1e-15));
            let fx = layout.axis_in_body(Fluxgate::X).components();
            assert!(fx.y.abs() < 1e-15 && (fx.x.atan2(-fx.z) - (90f64.to_radians() - b1.radians())).abs() < 1e-12);
            let fy = layout.axis_in_body(Fluxgate::Y).components();
            assert!(fy.x.abs() < 1e-15 && (fy.z.atan2(fy.y) - b2.radians()).abs() < 1e-12);
        }
    }
}

model_test! {
    /// Each deviation turns its fluxgate the way the docs say: δx about z_b (F_x gains +y),
    /// δy about z_b (F_y gains −x), λ about x_b (F_z gains −y), ε about y_b (F_z gains +x).
    /// This is the paper's matrices; its prose swaps the planes of λ and ε.
    fn deviations_turn_the_documented_way() {
        let small = Angle::from_degrees(1.0);
        let axis = |layout: Layout, f| layout.axis_in_body(f).components();
        let o = Layout::ORTHOGONAL;
        assert!(axis(Layout { delta_x: small, ..o }, Fluxgate::X).y > 0.0);
        assert!(axis(Layout { delta_y: small, ..o }, Fluxgate::Y).x < 0.0);
        let lambda = axis(Layout { lambda: small, ..o }, Fluxgate::Z);
        assert!(lambda.y < 0.0 && lambda.x == 0.0, "λ tilts F_z in the y_b z_b plane");
        let epsilon = axis(Layout { epsilon: small, ..o }, Fluxgate::Z);
        assert!(epsilon.x > 0.0 && epsilon.y == 0.0, "ε tilts F_z in the x_b z_b plane");
        let beta1 = axis(Layout { dbeta1: small, ..o }, Fluxgate::X);
        assert!(beta1.z < 0.0 && beta1.y == 0.0, "β1 tilts F_x towards −z_b");
    }
}

model_test! {
    /// The simulated readings are F = K m with K from the coefficients.
    fn simulate_is_k_times_m() {
        let mut sweep = Sweep::new(7);
        for _ in 0..CASES {
            let (o, f, layout) = (sweep.orientation(), sweep.field(), sweep.layout());
            let m = forward::field_in_body(&o, &f).components();
            let readings = forward::simulate(&o, &f, &layout);
            let expected = layout.coefficients().rows().map(|row| row.dot(m));
            assert!(readings.fluxgates.components().abs_diff_eq(DVec3::from_array(expected), 1e-15));
            assert_eq!(readings.gravity, forward::gravity_in_body(&o));
        }
    }
}
