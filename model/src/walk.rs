//! R0 → Rb one turn at a time (eq. 1 taken apart), for teaching: after α about z0, after θ
//! about the new y, after φ about the new z (which is z_b). A position `p` in `[0, 3]` says
//! how far along: `0` is R0, `1` the frame after α, `2` after θ, `3` Rb; a fraction is a turn
//! in flight (`1.5`: θ half turned).
//!
//! ```
//! use fluxgate_model::{Orientation, Turn};
//! let orientation = Orientation::from_degrees(30.0, 60.0, 45.0);
//! let rb = orientation.walk(3.0).unwrap();
//! assert!(rb.frame_from_reference.matrix().abs_diff_eq(orientation.body_from_reference().matrix(), 1e-15));
//! let half_theta = orientation.walk(1.5).unwrap();
//! assert_eq!(half_theta.turn, Some(Turn::Zenith));
//! assert!((half_theta.angle_in_flight.degrees() - 30.0).abs() < 1e-12);
//! assert!(orientation.walk(3.5).is_none());
//! ```

use glam::DMat3;

use crate::angle::Angle;
use crate::frame::{Frame, Reference, Transform, Vector};
use crate::orientation::{Field, Orientation};
use crate::rotation::{Axis, plane_rotation};

/// A frame on the way from R0 to Rb: R0 turned by the turns made so far.
#[derive(Clone, Copy, Debug)]
pub struct Intermediate;

impl Frame for Intermediate {
    const NAME: &'static str = "R'";
}

/// One of the three turns of eq. 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Turn {
    /// By α (azimuth) about z0.
    Azimuth,
    /// By θ (zenith angle) about the y axis of the frame after α.
    Zenith,
    /// By φ (visir angle) about the z axis of the frame after θ: z_b.
    Visir,
}

impl Turn {
    /// The three, in the order they are made.
    pub const ALL: [Self; 3] = [Self::Azimuth, Self::Zenith, Self::Visir];

    /// The axis it turns about, in the frame it starts from.
    #[must_use]
    pub const fn axis(self) -> Axis {
        match self {
            Self::Azimuth | Self::Visir => Axis::Z,
            Self::Zenith => Axis::Y,
        }
    }

    /// Its full angle for `orientation`.
    #[must_use]
    pub const fn angle(self, orientation: &Orientation) -> Angle {
        match self {
            Self::Azimuth => orientation.azimuth,
            Self::Zenith => orientation.zenith,
            Self::Visir => orientation.visir,
        }
    }
}

/// Where a walk from R0 to Rb is at one position.
#[derive(Clone, Copy, Debug)]
pub struct WalkFrame {
    /// The position, in `[0, 3]`.
    pub position: f64,
    /// The turn being made; at a whole position, the one just completed (`None` at R0).
    pub turn: Option<Turn>,
    /// How much of [`WalkFrame::turn`] has been turned so far (its full angle at a whole
    /// position).
    pub angle_in_flight: Angle,
    /// The plane rotation being applied: `A(axis, angle_in_flight)` (identity at R0).
    pub rotation: DMat3,
    /// The turns completed before the current one, as one map: components in the frame the
    /// current turn starts from, from components in R0.
    pub start_from_reference: Transform<Intermediate, Reference>,
    /// The running product: components in the frame reached, from components in R0
    /// (`rotation · start_from_reference`).
    pub frame_from_reference: Transform<Intermediate, Reference>,
}

impl WalkFrame {
    /// Gravity's components in the frame reached: `G` stays fixed in R0 while the frames
    /// turn, so these become `g` (eq. 2) at Rb.
    #[must_use]
    pub fn gravity(&self) -> Vector<Intermediate> {
        self.frame_from_reference * Field::gravity_in_reference()
    }

    /// The field's components in the frame reached; `m` (eq. 3) at Rb.
    #[must_use]
    pub fn magnetic(&self, field: &Field) -> Vector<Intermediate> {
        self.frame_from_reference * field.magnetic_in_reference()
    }
}

impl Orientation {
    /// The walk from R0 to Rb at `position` (see the module's documentation); `None` when
    /// `position` is not a number in `[0, 3]`.
    #[must_use]
    pub fn walk(&self, position: f64) -> Option<WalkFrame> {
        if !(0.0..=3.0).contains(&position) {
            return None;
        }
        let mut start = DMat3::IDENTITY;
        let mut done = 0.0;
        for turn in Turn::ALL {
            let left = position - done;
            let full = turn.angle(self);
            if left <= 1.0 {
                if left <= 0.0 {
                    break; // position 0: nothing turned
                }
                // At a whole position (left = 1) the full angle itself, not 1 × it.
                let angle = if left >= 1.0 {
                    full
                } else {
                    Angle::from_radians(full.radians() * left)
                };
                let rotation = plane_rotation(turn.axis(), angle);
                return Some(WalkFrame {
                    position,
                    turn: Some(turn),
                    angle_in_flight: angle,
                    rotation,
                    start_from_reference: Transform::from_matrix(start),
                    frame_from_reference: Transform::from_matrix(rotation * start),
                });
            }
            start = plane_rotation(turn.axis(), full) * start;
            done += 1.0;
        }
        Some(WalkFrame {
            position,
            turn: None,
            angle_in_flight: Angle::ZERO,
            rotation: DMat3::IDENTITY,
            start_from_reference: Transform::from_matrix(DMat3::IDENTITY),
            frame_from_reference: Transform::from_matrix(DMat3::IDENTITY),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::forward;

    fn close(a: DMat3, b: DMat3) -> bool {
        a.abs_diff_eq(b, 1e-14)
    }

    #[test]
    fn the_whole_positions_are_the_partial_products_of_eq_1() {
        let o = Orientation::from_degrees(123.0, 37.0, 250.0);
        let (a, t, f) = (
            plane_rotation(Axis::Z, o.azimuth),
            plane_rotation(Axis::Y, o.zenith),
            plane_rotation(Axis::Z, o.visir),
        );
        let at = |p| o.walk(p).unwrap().frame_from_reference.matrix();
        assert_eq!(at(0.0), DMat3::IDENTITY);
        assert!(close(at(1.0), a));
        assert!(close(at(2.0), t * a));
        assert!(close(at(3.0), f * t * a));
        assert!(close(at(3.0), o.body_from_reference().matrix()));
        assert_eq!(o.walk(0.0).unwrap().turn, None);
        assert_eq!(o.walk(2.0).unwrap().turn, Some(Turn::Zenith));
    }

    #[test]
    fn a_turn_in_flight_is_its_fraction_of_the_angle_about_its_axis() {
        let o = Orientation::from_degrees(80.0, 50.0, 300.0);
        let w = o.walk(2.25).unwrap();
        assert_eq!(w.turn, Some(Turn::Visir));
        assert!((w.angle_in_flight.degrees() - 75.0).abs() < 1e-12);
        // The axis it turns about is the same in the frame before and after: z here.
        let start = w.start_from_reference.matrix();
        let reached = w.frame_from_reference.matrix();
        assert!(close(
            reached,
            plane_rotation(Axis::Z, Angle::from_degrees(75.0)) * start
        ));
        assert!((reached.row(2) - start.row(2)).length() < 1e-14);
        // A walk is continuous across a whole position.
        let (before, after) = (o.walk(1.0 - 1e-12).unwrap(), o.walk(1.0 + 1e-12).unwrap());
        assert!(
            before
                .frame_from_reference
                .matrix()
                .abs_diff_eq(after.frame_from_reference.matrix(), 1e-9)
        );
    }

    #[test]
    fn g_and_m_in_the_last_frame_are_eq_2_and_eq_3() {
        let o = Orientation::from_degrees(33.0, 71.0, 12.0);
        let field = Field::from_dip_degrees(64.0);
        let w = o.walk(3.0).unwrap();
        let g = forward::gravity_in_body(&o).components();
        let m = forward::field_in_body(&o, &field).components();
        assert!(w.gravity().components().abs_diff_eq(g, 1e-14));
        assert!(w.magnetic(&field).components().abs_diff_eq(m, 1e-14));
        // In R0 they are G and M themselves.
        let r0 = o.walk(0.0).unwrap();
        assert_eq!(
            r0.gravity().components(),
            Field::gravity_in_reference().components()
        );
    }

    #[test]
    fn outside_zero_to_three_there_is_no_walk() {
        let o = Orientation::default();
        for p in [-0.1, 3.000_001, f64::NAN, f64::INFINITY] {
            assert!(o.walk(p).is_none(), "{p}");
        }
    }
}
