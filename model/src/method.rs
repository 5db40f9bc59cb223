//! The four methods of recovering the field from the fluxgate readings, by name: what a
//! [`crate::Recovery`] applies, and what a [`crate::LayoutError`] names when one cannot be used.

use core::fmt;
use core::str::FromStr;

/// A method of recovering `m` from the fluxgate readings.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Method {
    /// The classic orthogonal sensor: takes `F` as `m` (eq. 5 on raw readings), whatever
    /// the layout. Right only when the fluxgates really are along the body axes.
    Orthogonal,
    /// Knows β1, β2 only, the layout as drawn (eq. 7):
    /// `m_x = (M_x + M_z sin β1)/cos β1`, `m_y = (M_y − M_z sin β2)/cos β2`, `m_z = M_z`.
    Nominal,
    /// The paper's "refined" eq. (10), exactly as printed: one decoupling step using all
    /// deviations. Not the solution of `F = K m`; its error grows with β.
    Paper,
    /// `m = K⁻¹ F`, the exact solution, using all deviations.
    Exact,
}

impl Method {
    /// All four, from the least to the most informed.
    pub const ALL: [Self; 4] = [Self::Orthogonal, Self::Nominal, Self::Paper, Self::Exact];

    /// The name used on the command line and in the app's state: `orthogonal`, `nominal`,
    /// `paper`, `exact`.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Orthogonal => "orthogonal",
            Self::Nominal => "nominal",
            Self::Paper => "paper",
            Self::Exact => "exact",
        }
    }

    /// One line on what the method assumes.
    #[must_use]
    pub const fn summary(self) -> &'static str {
        match self {
            Self::Orthogonal => "F taken as m, as if the fluxgates were orthogonal (eq. 5)",
            Self::Nominal => "knows β1, β2 as drawn, not the deviations (eq. 7)",
            Self::Paper => "the paper's refined eq. 10 as printed, with all deviations",
            Self::Exact => "m = K⁻¹F, exact, with all deviations",
        }
    }
}

impl fmt::Display for Method {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A name that is not one of the four methods.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct UnknownMethod;

impl fmt::Display for UnknownMethod {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("unknown method: expected exact, paper, nominal or orthogonal")
    }
}

impl FromStr for Method {
    type Err = UnknownMethod;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Self::ALL
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or(UnknownMethod)
    }
}
