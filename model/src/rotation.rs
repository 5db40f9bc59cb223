//! The paper's plane-rotation matrices `A(axis, a)`.
//!
//! They are *passive* (coordinate transforms): `A(z, a) · v` gives the components of a fixed
//! vector `v` in a frame turned by `a` about z, so `A(z, a)` is the transpose of the active
//! rotation `DMat3::from_rotation_z(a)`.

use glam::DMat3;

use crate::angle::Angle;

/// A coordinate axis about which a plane rotation turns.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Axis {
    /// The x axis.
    X,
    /// The y axis.
    Y,
    /// The z axis.
    Z,
}

/// `A(axis, a)`, the passive plane rotation by `a` about `axis` (c = cos a, s = sin a):
///
/// ```text
/// A(z, a) = [[ c, s, 0], [-s, c, 0], [0, 0, 1]]
/// A(y, a) = [[ c, 0,-s], [ 0, 1, 0], [s, 0, c]]
/// A(x, a) = [[ 1, 0, 0], [ 0, c, s], [0,-s, c]]
/// ```
///
/// ```
/// use fluxgate_model::{plane_rotation, Angle, Axis};
/// use glam::DMat3;
/// let a = Angle::from_degrees(33.0);
/// let active = [DMat3::from_rotation_x, DMat3::from_rotation_y, DMat3::from_rotation_z];
/// for (axis, active) in [Axis::X, Axis::Y, Axis::Z].into_iter().zip(active) {
///     assert!(plane_rotation(axis, a).abs_diff_eq(active(a.radians()).transpose(), 1e-15));
/// }
/// ```
#[must_use]
pub fn plane_rotation(axis: Axis, a: Angle) -> DMat3 {
    let (s, c) = (a.sin(), a.cos());
    let rows = match axis {
        Axis::Z => [[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]],
        Axis::Y => [[c, 0.0, -s], [0.0, 1.0, 0.0], [s, 0.0, c]],
        Axis::X => [[1.0, 0.0, 0.0], [0.0, c, s], [0.0, -s, c]],
    };
    DMat3::from_cols_array_2d(&rows).transpose()
}
