//! The tool's orientation (α, θ, φ) and the local geomagnetic field (dip ν).

use crate::angle::Angle;
use crate::frame::{Body, Reference, Transform, Vector};
use crate::rotation::{Axis, plane_rotation};

/// The housing's orientation in R0, as the three Euler–Krylov angles of the paper.
///
/// R0 → Rb is: turn by `azimuth` α about z0, then by `zenith` θ about the new y, then by
/// `visir` φ about the new z (which is z_b): `body_from_reference = A(z, φ) A(y, θ) A(z, α)`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Orientation {
    /// α, magnetic azimuth: the direction of the tool's axis projected on the horizontal,
    /// from magnetic north (x0) towards east (y0).
    pub azimuth: Angle,
    /// θ, zenith angle (inclination): 0 for a vertical tool pointing down, 90° horizontal.
    pub zenith: Angle,
    /// φ, visir angle (gravity toolface): roll of the housing about its own axis z_b.
    pub visir: Angle,
}

impl Orientation {
    /// The orientation from its three angles, named so they cannot be swapped silently.
    #[must_use]
    pub fn from_degrees(azimuth_deg: f64, zenith_deg: f64, visir_deg: f64) -> Self {
        Self {
            azimuth: Angle::from_degrees(azimuth_deg),
            zenith: Angle::from_degrees(zenith_deg),
            visir: Angle::from_degrees(visir_deg),
        }
    }

    /// `A(z, φ) A(y, θ) A(z, α)`: maps components in R0 to components in Rb (eq. 1).
    #[must_use]
    pub fn body_from_reference(&self) -> Transform<Body, Reference> {
        Transform::from_matrix(
            plane_rotation(Axis::Z, self.visir)
                * plane_rotation(Axis::Y, self.zenith)
                * plane_rotation(Axis::Z, self.azimuth),
        )
    }
}

/// The local Earth fields in R0, both of unit magnitude: gravity `G = (0, 0, 1)` and the
/// geomagnetic field `M = (cos ν, 0, sin ν)`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Field {
    /// ν, magnetic dip: 0 at the magnetic equator, +90° at the north magnetic pole
    /// (`tan ν = |Z| / |H|`, vertical over horizontal component).
    pub dip: Angle,
}

impl Field {
    /// A field of dip `dip_deg` degrees.
    #[must_use]
    pub fn from_dip_degrees(dip_deg: f64) -> Self {
        Self {
            dip: Angle::from_degrees(dip_deg),
        }
    }

    /// `G` in R0: unit, straight down.
    #[must_use]
    pub const fn gravity_in_reference() -> Vector<Reference> {
        Vector::from_xyz(0.0, 0.0, 1.0)
    }

    /// `M` in R0: unit, `(cos ν, 0, sin ν)`.
    #[must_use]
    pub fn magnetic_in_reference(&self) -> Vector<Reference> {
        Vector::from_xyz(self.dip.cos(), 0.0, self.dip.sin())
    }

    /// `H`, the horizontal part of `M` in R0: `(cos ν, 0, 0)`.
    #[must_use]
    pub fn horizontal_in_reference(&self) -> Vector<Reference> {
        Vector::from_xyz(self.dip.cos(), 0.0, 0.0)
    }

    /// `Z`, the vertical part of `M` in R0: `(0, 0, sin ν)`.
    #[must_use]
    pub fn vertical_in_reference(&self) -> Vector<Reference> {
        Vector::from_xyz(0.0, 0.0, self.dip.sin())
    }
}
