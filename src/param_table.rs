//! The table of the input angles: each [`Param`]'s key (as in the address and the CLI), its
//! symbol and plain name, what it means, its range and step, and its group on the side panel.

use core::fmt;

use fluxgate_model::LayoutKey;

/// One of the twelve input angles.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Param {
    /// α, azimuth.
    Alpha,
    /// θ, zenith angle.
    Theta,
    /// φ, visir angle.
    Phi,
    /// ν, magnetic dip.
    Dip,
    /// One of the layout's eight angles, as built (what the readings come from).
    Layout(LayoutKey),
    /// One of the eight angles the instrument's algorithm believes (address `cal_…`).
    Believed(LayoutKey),
}

/// The groups of the side panel, each with its own reset button.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Group {
    /// α, θ, φ.
    Orientation,
    /// ν.
    Field,
    /// β1, β2.
    Tilt,
    /// Δβ1, Δβ2, δx, δy, λ, ε.
    Deviations,
    /// The eight angles the instrument believes, when they differ from the build.
    Believed,
}

impl Group {
    /// The four groups of the sensor as it is, top to bottom ([`Group::Believed`] has a
    /// section of its own).
    pub const ALL: [Self; 4] = [Self::Orientation, Self::Field, Self::Tilt, Self::Deviations];

    /// The heading shown above the group.
    #[must_use]
    pub const fn title(self) -> &'static str {
        match self {
            Self::Orientation => "Orientation of the tool",
            Self::Field => "Geomagnetic field",
            Self::Tilt => "Fluxgate tilts (as drawn)",
            Self::Deviations => "Build deviations",
            Self::Believed => "The instrument believes…",
        }
    }

    /// The parameters in this group, in display order.
    pub fn params(self) -> impl Iterator<Item = Param> {
        Param::ALL
            .into_iter()
            .chain(Param::BELIEVED)
            .filter(move |p| p.group() == self)
    }
}

/// Whether a range includes its upper end.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Upper {
    /// `[lo, hi]`.
    Inclusive,
    /// `[lo, hi)`: a direction, where `hi` is the same as `lo`.
    Exclusive,
}

/// The allowed values of a parameter, in degrees.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    /// Lowest allowed value.
    pub lo: f64,
    /// Upper end.
    pub hi: f64,
    /// Whether `hi` itself is allowed.
    pub upper: Upper,
}

impl Range {
    const fn closed(lo: f64, hi: f64) -> Self {
        Self {
            lo,
            hi,
            upper: Upper::Inclusive,
        }
    }
    const fn turn() -> Self {
        Self {
            lo: 0.0,
            hi: 360.0,
            upper: Upper::Exclusive,
        }
    }

    /// Whether `value` (finite) lies in the range.
    #[must_use]
    pub fn contains(&self, value: f64) -> bool {
        value >= self.lo
            && match self.upper {
                Upper::Inclusive => value <= self.hi,
                Upper::Exclusive => value < self.hi,
            }
    }
}

impl fmt::Display for Range {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let close = match self.upper {
            Upper::Inclusive => ']',
            Upper::Exclusive => ')',
        };
        write!(f, "[{}, {}{close}", self.lo, self.hi)
    }
}

impl Param {
    /// All twelve, in the address's order.
    pub const ALL: [Self; 12] = [
        Self::Alpha,
        Self::Theta,
        Self::Phi,
        Self::Dip,
        Self::Layout(LayoutKey::Beta1),
        Self::Layout(LayoutKey::Beta2),
        Self::Layout(LayoutKey::Dbeta1),
        Self::Layout(LayoutKey::Dbeta2),
        Self::Layout(LayoutKey::DeltaX),
        Self::Layout(LayoutKey::DeltaY),
        Self::Layout(LayoutKey::Lambda),
        Self::Layout(LayoutKey::Epsilon),
    ];

    /// The eight believed angles, in the address's order (after [`Param::ALL`]).
    pub const BELIEVED: [Self; 8] = [
        Self::Believed(LayoutKey::Beta1),
        Self::Believed(LayoutKey::Beta2),
        Self::Believed(LayoutKey::Dbeta1),
        Self::Believed(LayoutKey::Dbeta2),
        Self::Believed(LayoutKey::DeltaX),
        Self::Believed(LayoutKey::DeltaY),
        Self::Believed(LayoutKey::Lambda),
        Self::Believed(LayoutKey::Epsilon),
    ];

    /// The key in the address and in the CLI's files: `alpha`, `theta`, `phi`, `dip`,
    /// `beta1`, … `epsilon`.
    #[must_use]
    pub const fn key(self) -> &'static str {
        match self {
            Self::Alpha => "alpha",
            Self::Theta => "theta",
            Self::Phi => "phi",
            Self::Dip => "dip",
            Self::Layout(k) => k.name(),
            Self::Believed(k) => match k {
                LayoutKey::Beta1 => "cal_beta1",
                LayoutKey::Beta2 => "cal_beta2",
                LayoutKey::Dbeta1 => "cal_dbeta1",
                LayoutKey::Dbeta2 => "cal_dbeta2",
                LayoutKey::DeltaX => "cal_delta_x",
                LayoutKey::DeltaY => "cal_delta_y",
                LayoutKey::Lambda => "cal_lambda",
                LayoutKey::Epsilon => "cal_epsilon",
            },
        }
    }

    /// The paper's symbol.
    #[must_use]
    pub const fn symbol(self) -> &'static str {
        match self {
            Self::Alpha => "α",
            Self::Theta => "θ",
            Self::Phi => "φ",
            Self::Dip => "ν",
            Self::Layout(k) | Self::Believed(k) => k.symbol(),
        }
    }

    /// A plain name, shown next to the symbol.
    #[must_use]
    pub const fn plain_name(self) -> &'static str {
        match self {
            Self::Believed(k) => match k {
                LayoutKey::Beta1 => "believed tilt of F_x",
                LayoutKey::Beta2 => "believed tilt of F_y",
                LayoutKey::Dbeta1 => "believed error of β1",
                LayoutKey::Dbeta2 => "believed error of β2",
                LayoutKey::DeltaX => "believed δx",
                LayoutKey::DeltaY => "believed δy",
                LayoutKey::Lambda => "believed λ",
                LayoutKey::Epsilon => "believed ε",
            },
            Self::Alpha => "azimuth",
            Self::Theta => "inclination",
            Self::Phi => "toolface (visir)",
            Self::Dip => "magnetic dip",
            Self::Layout(k) => match k {
                LayoutKey::Beta1 => "tilt of F_x",
                LayoutKey::Beta2 => "tilt of F_y",
                LayoutKey::Dbeta1 => "error of β1",
                LayoutKey::Dbeta2 => "error of β2",
                LayoutKey::DeltaX => "F_x out of plane",
                LayoutKey::DeltaY => "F_y out of plane",
                LayoutKey::Lambda => "F_z tilt about x_b",
                LayoutKey::Epsilon => "F_z tilt about y_b",
            },
        }
    }

    /// The slider's label (and accessibility name): symbol and plain name.
    #[must_use]
    pub fn label(self) -> String {
        format!("{} {}", self.symbol(), self.plain_name())
    }

    /// The slider's label in `lang`.
    #[must_use]
    pub fn label_in(self, lang: crate::i18n::Lang) -> String {
        format!("{} {}", self.symbol(), lang.tr(self.plain_name()))
    }

    /// What the angle is, for the hover text.
    #[must_use]
    pub const fn explanation(self) -> &'static str {
        match self {
            Self::Believed(_) => {
                "The value of this layout angle that the instrument's algorithm uses (from the \
                 drawing or a calibration). The readings come from the sensor as built; every \
                 method recovers with the believed layout, so the errors show what the \
                 mismatch costs."
            }
            Self::Alpha => {
                "Magnetic azimuth α: the direction of the tool's axis projected on the \
                 horizontal, measured from magnetic north (x0) towards east (y0)."
            }
            Self::Theta => {
                "Zenith angle θ (inclination): 0° for a vertical tool pointing down, 90° for a \
                 horizontal one. At θ = 0 azimuth and visir are not separately defined."
            }
            Self::Phi => {
                "Visir angle φ (gravity toolface): the roll of the housing about its own axis z_b."
            }
            Self::Dip => {
                "Magnetic dip ν: the angle of the geomagnetic field M below the horizontal; 0° at \
                 the magnetic equator, ±90° at the magnetic poles (tan ν = |Z| / |H|)."
            }
            Self::Layout(k) => match k {
                LayoutKey::Beta1 => {
                    "β1: the intended tilt of fluxgate F_x from x_b towards −z_b, in the x_b z_b \
                     plane. Tilting lets a long core fit a narrow housing."
                }
                LayoutKey::Beta2 => {
                    "β2: the intended tilt of fluxgate F_y from y_b towards +z_b, in the y_b z_b \
                     plane."
                }
                LayoutKey::Dbeta1 => "Δβ1: how far the built tilt of F_x differs from β1.",
                LayoutKey::Dbeta2 => "Δβ2: how far the built tilt of F_y differs from β2.",
                LayoutKey::DeltaX => {
                    "δx: F_x turned out of the x_b z_b plane, about z_b (a build error)."
                }
                LayoutKey::DeltaY => {
                    "δy: F_y turned out of the y_b z_b plane, about z_b (a build error)."
                }
                LayoutKey::Lambda => {
                    "λ: F_z tilted off z_b by a turn about x_b, i.e. in the y_b z_b plane \
                     (the matrix A(x, λ); the paper's text says the x_b z_b plane)."
                }
                LayoutKey::Epsilon => {
                    "ε: F_z tilted off z_b by a turn about y_b, i.e. in the x_b z_b plane \
                     (the matrix A(y, ε); the paper's text says the y_b z_b plane)."
                }
            },
        }
    }

    /// The allowed values, in degrees.
    #[must_use]
    pub const fn range(self) -> Range {
        match self {
            Self::Alpha | Self::Phi => Range::turn(),
            Self::Theta => Range::closed(0.0, 180.0),
            Self::Dip => Range::closed(-90.0, 90.0),
            Self::Layout(LayoutKey::Beta1 | LayoutKey::Beta2)
            | Self::Believed(LayoutKey::Beta1 | LayoutKey::Beta2) => Range::closed(-75.0, 75.0),
            Self::Layout(_) | Self::Believed(_) => Range::closed(-10.0, 10.0),
        }
    }

    /// The slider's step, degrees: 0.01° everywhere (the deviations need it; the rest
    /// gain it for free).
    #[must_use]
    pub const fn step(self) -> f64 {
        0.01
    }

    /// The group the parameter is shown in.
    #[must_use]
    pub const fn group(self) -> Group {
        match self {
            Self::Alpha | Self::Theta | Self::Phi => Group::Orientation,
            Self::Dip => Group::Field,
            Self::Layout(LayoutKey::Beta1 | LayoutKey::Beta2) => Group::Tilt,
            Self::Layout(_) => Group::Deviations,
            Self::Believed(_) => Group::Believed,
        }
    }

    /// The parameter whose key is `key` (the twelve and the eight `cal_…`).
    #[must_use]
    pub fn from_key(key: &str) -> Option<Self> {
        Self::ALL
            .into_iter()
            .chain(Self::BELIEVED)
            .find(|p| p.key() == key)
    }
}

impl fmt::Display for Param {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.key())
    }
}
