//! The paper's formulas exactly as printed where they are wrong — kept so that the tests can
//! pin each misprint against the matrices and the app can show what the print gives.

use crate::frame::{Body, Vector};
use crate::orientation::{Field, Orientation};
use crate::{Angle, math};

/// One misprint in the paper, and its correction.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Erratum {
    /// Where: the equation or passage.
    pub place: &'static str,
    /// What is printed.
    pub printed: &'static str,
    /// What the rotation matrices give.
    pub corrected: &'static str,
}

/// Every known misprint, each pinned by a test against the matrices.
pub const ERRATA: [Erratum; 3] = [
    Erratum {
        place: "eq. (3), m_y",
        printed: "m_y = sin ν sin φ sin θ − cos ν (cos α cos θ sin φ − sin φ sin α)",
        corrected: "m_y = sin ν sin φ sin θ − cos ν (cos α cos θ sin φ + cos φ sin α)",
    },
    Erratum {
        place: "eq. (5), α",
        printed: "α = arctg[−(m_x sin φ + m_y cos φ) / (m_z cos θ + sin θ (m_y sin φ − m_x cos φ))]",
        corrected: "α = atan2(−(m_x sin φ + m_y cos φ), m_z sin θ + cos θ (m_x cos φ − m_y sin φ))",
    },
    Erratum {
        place: "text before eq. (9), λ and ε",
        printed: "λ tilts F_z in the x_b z_b plane, ε in the y_b z_b plane",
        corrected: "A(x, λ) tilts F_z in the y_b z_b plane, A(y, ε) in the x_b z_b plane",
    },
];

/// `m_y` as eq. (3) prints it (with `− sin φ · sin α`): wrong unless `sin α = 0` or
/// `cos ν = 0`, or `sin φ = −cos φ`.
#[must_use]
pub fn field_y_in_body_as_printed(orientation: &Orientation, field: &Field) -> f64 {
    let (sa, ca) = (orientation.azimuth.sin(), orientation.azimuth.cos());
    let (st, ct) = (orientation.zenith.sin(), orientation.zenith.cos());
    let (sf, _) = (orientation.visir.sin(), orientation.visir.cos());
    let (sn, cn) = (field.dip.sin(), field.dip.cos());
    sn * sf * st - cn * (ca * ct * sf - sf * sa)
}

/// α as eq. (5) prints it: the east component over the *vertical* one (`down`, which is
/// `|M| sin ν`), taken with atan2 into `[0, 2π)` to be generous about the quadrant.
/// Its value depends on the dip, which the true azimuth does not.
#[must_use]
pub fn azimuth_as_printed(field_in_body: Vector<Body>, zenith: Angle, visir: Angle) -> Angle {
    let m = field_in_body.components();
    let (sf, cf) = (visir.sin(), visir.cos());
    let (st, ct) = (zenith.sin(), zenith.cos());
    let east = -(m.x * sf + m.y * cf);
    let down = m.z * ct + st * (m.y * sf - m.x * cf);
    Angle::from_radians(math::atan2(east, down)).wrapped_full_turn()
}
