//! The table of the inputs: each [`Param`]'s key (as in the address and the CLI), its symbol
//! and plain name, what it means, its range, step and unit, and its group on the side panel.

use core::fmt;

use fluxgate_model::{ChannelKey, LayoutKey};

/// One of the inputs: the twelve angles, the eight believed ones, and the twelve channel
/// terms (biases and scales) as built and as believed.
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
    /// A channel's bias or scale as built (`bias_x` … `gscale_z`): a bias as a fraction of
    /// |M| (fluxgates) or |G| (accelerometers), a scale as a pure number.
    Channel(ChannelKey),
    /// A channel's bias or scale as the instrument believes it (`cal_bias_x` …).
    BelievedChannel(ChannelKey),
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
    /// The channels' biases and scales as built.
    Channels,
    /// The eight angles the instrument believes, when they differ from the build.
    Believed,
    /// The channels' biases and scales the instrument believes.
    BelievedChannels,
}

impl Group {
    /// The four groups of the sensor as it is, top to bottom, always open ([`Group::Channels`]
    /// and the believed groups have sections of their own).
    pub const ALL: [Self; 4] = [Self::Orientation, Self::Field, Self::Tilt, Self::Deviations];

    /// The heading shown above the group.
    #[must_use]
    pub const fn title(self) -> &'static str {
        match self {
            Self::Orientation => "Orientation of the tool",
            Self::Field => "Geomagnetic field",
            Self::Tilt => "Fluxgate tilts (as drawn)",
            Self::Deviations => "Build deviations",
            Self::Channels => "Channel biases and scales",
            Self::Believed => "The instrument believes…",
            Self::BelievedChannels => "Believed biases and scales",
        }
    }

    /// The parameters in this group, in display order.
    pub fn params(self) -> impl Iterator<Item = Param> {
        Param::every().filter(move |p| p.group() == self)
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

/// The allowed values of a parameter, in its unit ([`Param::unit`]).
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
    /// All twelve, in the address's order: α, θ, φ, ν, then the layout's angles as built in
    /// [`LayoutKey::ALL`]'s order.
    pub const ALL: [Self; 4 + LayoutKey::ALL.len()] = sensor_params();

    /// The eight believed angles, in the address's order (after [`Param::ALL`]), in
    /// [`LayoutKey::ALL`]'s order.
    pub const BELIEVED: [Self; LayoutKey::ALL.len()] = believed_angles();

    /// The twelve channel terms as built (written in the address only where not ideal).
    pub const CHANNELS: [Self; ChannelKey::ALL.len()] = channels(false);

    /// The twelve channel terms as believed (`cal_bias_x` …).
    pub const BELIEVED_CHANNELS: [Self; ChannelKey::ALL.len()] = channels(true);

    /// Every input: [`Param::ALL`], [`Param::BELIEVED`], [`Param::CHANNELS`],
    /// [`Param::BELIEVED_CHANNELS`].
    pub fn every() -> impl Iterator<Item = Self> {
        Self::ALL
            .into_iter()
            .chain(Self::BELIEVED)
            .chain(Self::CHANNELS)
            .chain(Self::BELIEVED_CHANNELS)
    }

    /// Whether this is a channel term (not an angle).
    #[must_use]
    pub const fn is_channel(self) -> bool {
        matches!(self, Self::Channel(_) | Self::BelievedChannel(_))
    }

    /// The key in the address and in the CLI's files: `alpha`, `theta`, `phi`, `dip`,
    /// `beta1`, … `epsilon`, `bias_x` … `gscale_z`, and `cal_` before each believed one.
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
            Self::Channel(k) => k.name(),
            Self::BelievedChannel(k) => match k {
                ChannelKey::BiasX => "cal_bias_x",
                ChannelKey::BiasY => "cal_bias_y",
                ChannelKey::BiasZ => "cal_bias_z",
                ChannelKey::ScaleX => "cal_scale_x",
                ChannelKey::ScaleY => "cal_scale_y",
                ChannelKey::ScaleZ => "cal_scale_z",
                ChannelKey::GbiasX => "cal_gbias_x",
                ChannelKey::GbiasY => "cal_gbias_y",
                ChannelKey::GbiasZ => "cal_gbias_z",
                ChannelKey::GscaleX => "cal_gscale_x",
                ChannelKey::GscaleY => "cal_gscale_y",
                ChannelKey::GscaleZ => "cal_gscale_z",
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
            Self::Channel(k) | Self::BelievedChannel(k) => k.symbol(),
        }
    }

    /// A plain name, shown next to the symbol.
    #[must_use]
    pub const fn plain_name(self) -> &'static str {
        match self {
            Self::Channel(k) | Self::BelievedChannel(k) => channel_name(k),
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

    /// What the angle is, for the hover text.
    #[must_use]
    pub const fn explanation(self) -> &'static str {
        match self {
            Self::Channel(k) if k.is_scale() => {
                "A channel's scale factor as built: the reading is this times the field's \
                 component along the axis, plus the bias (1: ideal)."
            }
            Self::Channel(_) => {
                "A channel's bias as built: added to the reading, as a fraction of |M| for a \
                 fluxgate, of |G| for an accelerometer (0: ideal)."
            }
            Self::BelievedChannel(_) => {
                "The bias or scale of this channel that the instrument's algorithm takes away \
                 before it recovers the angles (from the data sheet or a calibration)."
            }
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
            // What a sensor can have: the same ranges a layout file takes (the model's).
            Self::Channel(k) | Self::BelievedChannel(k) => {
                let (lo, hi) = k.sensor_range();
                Range::closed(lo, hi)
            }
        }
    }

    /// The slider's step: 0.01° for every angle (the deviations need it; the rest gain it
    /// for free), 0.0001 for a bias or a scale (the industry's magnitudes are 0.001).
    #[must_use]
    pub const fn step(self) -> f64 {
        if self.is_channel() { 1e-4 } else { 0.01 }
    }

    /// The decimals a slider shows.
    #[must_use]
    pub const fn decimals(self) -> usize {
        if self.is_channel() { 4 } else { 2 }
    }

    /// The unit after the value: `°` for an angle, `|M|` or `|G|` for a bias, none for a
    /// scale.
    #[must_use]
    pub const fn unit(self) -> &'static str {
        match self {
            Self::Channel(k) | Self::BelievedChannel(k) => {
                if k.is_scale() {
                    ""
                } else if k.is_fluxgate() {
                    " |M|"
                } else {
                    " |G|"
                }
            }
            _ => "°",
        }
    }

    /// The value an ideal sensor has (0 for an angle or a bias, 1 for a scale): what a
    /// reset sets a channel term back to.
    #[must_use]
    pub const fn ideal(self) -> f64 {
        match self {
            Self::Channel(k) | Self::BelievedChannel(k) => k.ideal(),
            _ => 0.0,
        }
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
            Self::Channel(_) => Group::Channels,
            Self::BelievedChannel(_) => Group::BelievedChannels,
        }
    }

    /// The parameter whose key is `key` (any of [`Param::every`]).
    #[must_use]
    pub fn from_key(key: &str) -> Option<Self> {
        Self::every().find(|p| p.key() == key)
    }
}

/// α, θ, φ, ν, then the layout's angles as built, in [`LayoutKey::ALL`]'s order.
const fn sensor_params() -> [Param; 4 + LayoutKey::ALL.len()] {
    let mut out = [Param::Alpha; 4 + LayoutKey::ALL.len()];
    out[1] = Param::Theta;
    out[2] = Param::Phi;
    out[3] = Param::Dip;
    let mut i = 0;
    while i < LayoutKey::ALL.len() {
        out[4 + i] = Param::Layout(LayoutKey::ALL[i]);
        i += 1;
    }
    out
}

/// The layout's angles as believed, in [`LayoutKey::ALL`]'s order.
const fn believed_angles() -> [Param; LayoutKey::ALL.len()] {
    let mut out = [Param::Believed(LayoutKey::ALL[0]); LayoutKey::ALL.len()];
    let mut i = 0;
    while i < LayoutKey::ALL.len() {
        out[i] = Param::Believed(LayoutKey::ALL[i]);
        i += 1;
    }
    out
}

/// The twelve channel terms, as built or as believed, in [`ChannelKey::ALL`]'s order.
const fn channels(believed: bool) -> [Param; ChannelKey::ALL.len()] {
    let mut out = [Param::Channel(ChannelKey::ALL[0]); ChannelKey::ALL.len()];
    let mut i = 0;
    while i < ChannelKey::ALL.len() {
        let key = ChannelKey::ALL[i];
        out[i] = if believed {
            Param::BelievedChannel(key)
        } else {
            Param::Channel(key)
        };
        i += 1;
    }
    out
}

/// A channel term's plain name.
const fn channel_name(key: ChannelKey) -> &'static str {
    match key {
        ChannelKey::BiasX => "bias of F_x",
        ChannelKey::BiasY => "bias of F_y",
        ChannelKey::BiasZ => "bias of F_z",
        ChannelKey::ScaleX => "scale of F_x",
        ChannelKey::ScaleY => "scale of F_y",
        ChannelKey::ScaleZ => "scale of F_z",
        ChannelKey::GbiasX => "bias of g_x",
        ChannelKey::GbiasY => "bias of g_y",
        ChannelKey::GbiasZ => "bias of g_z",
        ChannelKey::GscaleX => "scale of g_x",
        ChannelKey::GscaleY => "scale of g_y",
        ChannelKey::GscaleZ => "scale of g_z",
    }
}

impl fmt::Display for Param {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.key())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_lists_are_the_models_keys_in_the_address_order() {
        // Spelled out: the address, the stored state and the side panel depend on this order.
        assert_eq!(
            Param::ALL.map(Param::key),
            [
                "alpha", "theta", "phi", "dip", "beta1", "beta2", "dbeta1", "dbeta2", "delta_x",
                "delta_y", "lambda", "epsilon",
            ]
        );
        assert_eq!(
            Param::BELIEVED.map(Param::key),
            [
                "cal_beta1",
                "cal_beta2",
                "cal_dbeta1",
                "cal_dbeta2",
                "cal_delta_x",
                "cal_delta_y",
                "cal_lambda",
                "cal_epsilon",
            ]
        );
        let channels = [
            "bias_x", "bias_y", "bias_z", "scale_x", "scale_y", "scale_z", "gbias_x", "gbias_y",
            "gbias_z", "gscale_x", "gscale_y", "gscale_z",
        ];
        assert_eq!(Param::CHANNELS.map(Param::key), channels);
        assert_eq!(
            Param::BELIEVED_CHANNELS.map(Param::key),
            channels
                .map(|k| format!("cal_{k}"))
                .each_ref()
                .map(String::as_str)
        );
    }
}
