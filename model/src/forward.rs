//! The forward model: from orientation, field and layout to what each sensor reads.

use crate::channels::Channels;
use crate::frame::{Body, Fluxgates, Transform, Vector};
use crate::layout::Layout;
use crate::orientation::{Field, Orientation};

/// `g`, gravity in Rb, by the matrices of eq. (1): `A(z, φ) A(y, θ) G`.
#[must_use]
pub fn gravity_in_body(orientation: &Orientation) -> Vector<Body> {
    orientation.body_from_reference() * Field::gravity_in_reference()
}

/// `m`, the geomagnetic field in Rb, by the matrices of eq. (1):
/// `A(z, φ) A(y, θ) A(z, α) M`. These are what ideal orthogonal fluxgates would read.
#[must_use]
pub fn field_in_body(orientation: &Orientation, field: &Field) -> Vector<Body> {
    orientation.body_from_reference() * field.magnetic_in_reference()
}

/// The paper's closed forms of eq. (1)'s products — an independent derivation that the tests
/// hold against the matrices.
pub mod closed_form {
    use crate::frame::{Body, Vector};
    use crate::orientation::{Field, Orientation};

    /// Eq. (2): `g = (−cos φ sin θ, sin φ sin θ, cos θ)`. Printed correctly.
    #[must_use]
    pub fn gravity_in_body(orientation: &Orientation) -> Vector<Body> {
        let (sf, cf) = (orientation.visir.sin(), orientation.visir.cos());
        let (st, ct) = (orientation.zenith.sin(), orientation.zenith.cos());
        Vector::from_xyz(-cf * st, sf * st, ct)
    }

    /// Eq. (3), corrected:
    ///
    /// ```text
    /// m_x = −sin ν cos φ sin θ + cos ν (cos α cos θ cos φ − sin φ sin α)
    /// m_y =  sin ν sin φ sin θ − cos ν (cos α cos θ sin φ + cos φ sin α)
    /// m_z =  sin ν cos θ + cos ν cos α sin θ
    /// ```
    ///
    /// The paper prints `− sin φ · sin α` inside `m_y`; the matrices give `+ cos φ · sin α`
    /// (see [`crate::printed::field_y_in_body_as_printed`]).
    #[must_use]
    pub fn field_in_body(orientation: &Orientation, field: &Field) -> Vector<Body> {
        let (sa, ca) = (orientation.azimuth.sin(), orientation.azimuth.cos());
        let (st, ct) = (orientation.zenith.sin(), orientation.zenith.cos());
        let (sf, cf) = (orientation.visir.sin(), orientation.visir.cos());
        let (sn, cn) = (field.dip.sin(), field.dip.cos());
        Vector::from_xyz(
            -sn * cf * st + cn * (ca * ct * cf - sf * sa),
            sn * sf * st - cn * (ca * ct * sf + cf * sa),
            sn * ct + cn * ca * st,
        )
    }
}

/// One of the six sensor outputs, for naming a bad one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reading {
    /// Accelerometer along x_b.
    Gx,
    /// Accelerometer along y_b.
    Gy,
    /// Accelerometer along z_b.
    Gz,
    /// Fluxgate F_x.
    Fx,
    /// Fluxgate F_y.
    Fy,
    /// Fluxgate F_z.
    Fz,
}

impl Reading {
    /// All six, in the order of the CLI's columns.
    pub const ALL: [Self; 6] = [Self::Gx, Self::Gy, Self::Gz, Self::Fx, Self::Fy, Self::Fz];

    /// The column name: `gx`, `gy`, `gz`, `Fx`, `Fy`, `Fz`.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Gx => "gx",
            Self::Gy => "gy",
            Self::Gz => "gz",
            Self::Fx => "Fx",
            Self::Fy => "Fy",
            Self::Fz => "Fz",
        }
    }
}

impl core::fmt::Display for Reading {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(self.name())
    }
}

/// The six raw outputs of the instrument, in any consistent units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Readings {
    /// `g_x, g_y, g_z`: the accelerometers, aligned with Rb.
    pub gravity: Vector<Body>,
    /// `F_x, F_y, F_z`: each fluxgate's projection of the field on its sensitivity axis.
    pub fluxgates: Vector<Fluxgates>,
}

impl Readings {
    /// The readings in the CLI's column order `gx, gy, gz, Fx, Fy, Fz`.
    #[must_use]
    pub fn to_array(&self) -> [f64; 6] {
        let g = self.gravity.components();
        let f = self.fluxgates.components();
        [g.x, g.y, g.z, f.x, f.y, f.z]
    }

    /// Readings from the CLI's column order `gx, gy, gz, Fx, Fy, Fz`.
    #[must_use]
    pub const fn from_array(values: [f64; 6]) -> Self {
        let [gx, gy, gz, fx, fy, fz] = values;
        Self {
            gravity: Vector::from_xyz(gx, gy, gz),
            fluxgates: Vector::from_xyz(fx, fy, fz),
        }
    }

    /// The first reading that is NaN or infinite, if any.
    #[must_use]
    pub fn first_non_finite(&self) -> Option<Reading> {
        Reading::ALL
            .into_iter()
            .zip(self.to_array())
            .find_map(|(reading, value)| (!value.is_finite()).then_some(reading))
    }
}

/// Everything the instrument reads in `orientation`, in `field`, with `layout`
/// (|G| = |M| = 1): `g` by eq. (1)–(2), `F = K m` by eqs. (8)–(9), each channel then through
/// its bias and scale (`layout.channels`; ideal in the paper).
///
/// For many readings on one layout, build `K` once and call [`simulate_with`].
#[must_use]
pub fn simulate(orientation: &Orientation, field: &Field, layout: &Layout) -> Readings {
    simulate_with(
        orientation,
        field,
        layout.fluxgates_from_body(),
        &layout.channels,
    )
}

/// [`simulate`] with the layout's `K` ([`Layout::fluxgates_from_body`]) already built.
#[must_use]
pub fn simulate_with(
    orientation: &Orientation,
    field: &Field,
    fluxgates_from_body: Transform<Fluxgates, Body>,
    channels: &Channels,
) -> Readings {
    let ideal = (fluxgates_from_body * field_in_body(orientation, field)).components();
    let g = gravity_in_body(orientation).components();
    Readings {
        gravity: Vector::new(channels.read_gravity(g)),
        fluxgates: Vector::new(channels.read_fluxgates(ideal)),
    }
}
