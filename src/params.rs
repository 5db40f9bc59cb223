//! [`Params`]: every input angle of the lab, in degrees — the whole UI state that matters,
//! plain data (serde), with the address-bar encoding `alpha=..&theta=..&…`.

use core::fmt;

use fluxgate_model::{Angle, Field, Layout, LayoutKey, Orientation};
use serde::{Deserialize, Serialize};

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
    /// One of the layout's eight angles.
    Layout(LayoutKey),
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
}

impl Group {
    /// All four, top to bottom.
    pub const ALL: [Self; 4] = [Self::Orientation, Self::Field, Self::Tilt, Self::Deviations];

    /// The heading shown above the group.
    #[must_use]
    pub const fn title(self) -> &'static str {
        match self {
            Self::Orientation => "Orientation of the tool",
            Self::Field => "Geomagnetic field",
            Self::Tilt => "Fluxgate tilts (as drawn)",
            Self::Deviations => "Build deviations",
        }
    }

    /// The parameters in this group, in display order.
    pub fn params(self) -> impl Iterator<Item = Param> {
        Param::ALL.into_iter().filter(move |p| p.group() == self)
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
            Self::Layout(k) => k.symbol(),
        }
    }

    /// A plain name, shown next to the symbol.
    #[must_use]
    pub const fn plain_name(self) -> &'static str {
        match self {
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
            Self::Layout(LayoutKey::Beta1 | LayoutKey::Beta2) => Range::closed(-75.0, 75.0),
            Self::Layout(_) => Range::closed(-10.0, 10.0),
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
        }
    }

    /// The parameter whose key is `key`.
    #[must_use]
    pub fn from_key(key: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|p| p.key() == key)
    }
}

impl fmt::Display for Param {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.key())
    }
}

/// Every input angle, in degrees, as shown on the sliders.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
#[allow(missing_docs)] // each field is named by its key; see `Param::explanation`
pub struct Params {
    pub alpha: f64,
    pub theta: f64,
    pub phi: f64,
    pub dip: f64,
    pub beta1: f64,
    pub beta2: f64,
    pub dbeta1: f64,
    pub dbeta2: f64,
    pub delta_x: f64,
    pub delta_y: f64,
    pub lambda: f64,
    pub epsilon: f64,
}

impl Default for Params {
    /// A tilted sensor with small build errors, in a mid-latitude field: every method
    /// gives a different answer from the first frame.
    fn default() -> Self {
        Self {
            alpha: 30.0,
            theta: 60.0,
            phi: 45.0,
            dip: 70.0,
            beta1: 35.0,
            beta2: 35.0,
            dbeta1: 1.0,
            dbeta2: -0.5,
            delta_x: 0.5,
            delta_y: -0.3,
            lambda: 0.2,
            epsilon: 0.4,
        }
    }
}

/// A problem with one `key=value` pair of an address or a `set()` call.
#[derive(Clone, Debug, PartialEq)]
pub enum ParamError {
    /// The key is not one of the twelve.
    UnknownKey(String),
    /// The value is not a finite number.
    NotANumber {
        /// The parameter.
        param: Param,
        /// What was given.
        value: String,
    },
    /// The value lies outside the parameter's range.
    OutOfRange {
        /// The parameter.
        param: Param,
        /// What was given.
        value: f64,
    },
    /// A setting of the lab (not an angle) with a value it does not take.
    BadSetting {
        /// The key (`theme`, `lecture`).
        key: &'static str,
        /// What was given.
        value: String,
        /// What it takes.
        expected: &'static str,
    },
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::UnknownKey(key) => write!(
                f,
                "unknown key `{key}` (expected one of {}, theme, lecture, speak)",
                Param::ALL.map(Param::key).join(", ")
            ),
            Self::BadSetting {
                key,
                value,
                expected,
            } => write!(f, "`{key}`: `{value}` is not {expected}"),
            Self::NotANumber { param, value } => {
                write!(f, "`{param}`: `{value}` is not a number of degrees")
            }
            Self::OutOfRange { param, value } => write!(
                f,
                "`{param}` = {value}° is outside its range {}°",
                param.range()
            ),
        }
    }
}

impl Params {
    /// The value of `param`, degrees.
    #[must_use]
    pub fn get(&self, param: Param) -> f64 {
        *self.get_ref(param)
    }

    fn get_ref(&self, param: Param) -> &f64 {
        match param {
            Param::Alpha => &self.alpha,
            Param::Theta => &self.theta,
            Param::Phi => &self.phi,
            Param::Dip => &self.dip,
            Param::Layout(k) => match k {
                LayoutKey::Beta1 => &self.beta1,
                LayoutKey::Beta2 => &self.beta2,
                LayoutKey::Dbeta1 => &self.dbeta1,
                LayoutKey::Dbeta2 => &self.dbeta2,
                LayoutKey::DeltaX => &self.delta_x,
                LayoutKey::DeltaY => &self.delta_y,
                LayoutKey::Lambda => &self.lambda,
                LayoutKey::Epsilon => &self.epsilon,
            },
        }
    }

    /// The value of `param`, degrees, for writing.
    pub fn get_mut(&mut self, param: Param) -> &mut f64 {
        match param {
            Param::Alpha => &mut self.alpha,
            Param::Theta => &mut self.theta,
            Param::Phi => &mut self.phi,
            Param::Dip => &mut self.dip,
            Param::Layout(k) => match k {
                LayoutKey::Beta1 => &mut self.beta1,
                LayoutKey::Beta2 => &mut self.beta2,
                LayoutKey::Dbeta1 => &mut self.dbeta1,
                LayoutKey::Dbeta2 => &mut self.dbeta2,
                LayoutKey::DeltaX => &mut self.delta_x,
                LayoutKey::DeltaY => &mut self.delta_y,
                LayoutKey::Lambda => &mut self.lambda,
                LayoutKey::Epsilon => &mut self.epsilon,
            },
        }
    }

    /// Sets every parameter of `group` back to its default.
    pub fn reset_group(&mut self, group: Group) {
        let defaults = Self::default();
        for p in group.params() {
            *self.get_mut(p) = defaults.get(p);
        }
    }

    /// Brings directions edited past a full turn back into `[0, 360)` (a slider can reach
    /// 360 itself). Other values are left exactly as they are.
    pub fn wrap_directions(&mut self) {
        for p in [Param::Alpha, Param::Phi] {
            let v = self.get_mut(p);
            if v.is_finite() && !Param::Alpha.range().contains(*v) {
                *v = v.rem_euclid(360.0);
            }
        }
    }

    /// Sets `param` to `value` if it is allowed; the value is stored exactly as given.
    ///
    /// # Errors
    /// [`ParamError::NotANumber`] for NaN or infinity, [`ParamError::OutOfRange`].
    pub fn set(&mut self, param: Param, value: f64) -> Result<(), ParamError> {
        if !value.is_finite() {
            return Err(ParamError::NotANumber {
                param,
                value: value.to_string(),
            });
        }
        if !param.range().contains(value) {
            return Err(ParamError::OutOfRange { param, value });
        }
        *self.get_mut(param) = value;
        Ok(())
    }

    /// Applies an address such as `#alpha=30&theta=60`: every good pair is applied, every
    /// bad one is reported (missing keys keep their values). A leading `#` is optional;
    /// empty pieces are ignored.
    pub fn apply_query(&mut self, query: &str) -> Vec<ParamError> {
        let query = query.strip_prefix('#').unwrap_or(query);
        let mut errors = Vec::new();
        for pair in query.split('&').filter(|p| !p.is_empty()) {
            let (key, value) = pair.split_once('=').unwrap_or((pair, ""));
            let Some(param) = Param::from_key(key) else {
                errors.push(ParamError::UnknownKey(key.to_owned()));
                continue;
            };
            let result = value
                .trim()
                .parse::<f64>()
                .map_err(|_| ParamError::NotANumber {
                    param,
                    value: value.to_owned(),
                })
                .and_then(|v| self.set(param, v));
            if let Err(e) = result {
                errors.push(e);
            }
        }
        errors
    }

    /// The address encoding of every parameter, `alpha=30&theta=60&…`, each number in its
    /// shortest form that reads back exactly.
    #[must_use]
    pub fn to_query(&self) -> String {
        Param::ALL
            .iter()
            .map(|&p| format!("{}={}", p.key(), self.get(p)))
            .collect::<Vec<_>>()
            .join("&")
    }

    /// The tool's orientation.
    #[must_use]
    pub fn orientation(&self) -> Orientation {
        Orientation::from_degrees(self.alpha, self.theta, self.phi)
    }

    /// The local field.
    #[must_use]
    pub fn field(&self) -> Field {
        Field::from_dip_degrees(self.dip)
    }

    /// The fluxgates' layout.
    #[must_use]
    pub fn layout(&self) -> Layout {
        let mut layout = Layout::ORTHOGONAL;
        for key in LayoutKey::ALL {
            *layout.get_mut(key) = Angle::from_degrees(self.get(Param::Layout(key)));
        }
        layout
    }
}

#[cfg(test)]
#[allow(clippy::float_cmp)] // values must come back exactly, not approximately
mod tests {
    use super::*;

    #[test]
    fn query_round_trips_exactly() {
        let mut p = Params {
            alpha: 123.456_789_012_345,
            dbeta1: -0.1 - 0.2,
            ..Params::default()
        };
        p.epsilon = 1.0 / 3.0;
        let mut q = Params {
            alpha: 0.0,
            ..Params::default()
        };
        assert!(q.apply_query(&format!("#{}", p.to_query())).is_empty());
        assert_eq!(p, q);
    }

    #[test]
    fn bad_pairs_are_named_and_the_rest_applied() {
        let mut p = Params::default();
        let errors = p.apply_query("alpha=10&bogus=1&theta=abc&dip=95&phi=359.5");
        assert_eq!(p.alpha, 10.0);
        assert_eq!(p.phi, 359.5);
        assert_eq!(p.theta, Params::default().theta);
        assert_eq!(p.dip, Params::default().dip);
        let text: Vec<String> = errors.iter().map(ToString::to_string).collect();
        assert_eq!(text.len(), 3, "{text:?}");
        assert!(text[0].contains("bogus"));
        assert!(text[1].contains("theta"));
        assert!(text[2].contains("dip"));
    }

    #[test]
    fn a_full_turn_is_out_of_range_but_zero_is_not() {
        let mut p = Params::default();
        assert!(p.set(Param::Alpha, 360.0).is_err());
        assert!(p.set(Param::Alpha, 0.0).is_ok());
        assert!(p.set(Param::Theta, 180.0).is_ok());
        assert!(p.set(Param::Theta, f64::NAN).is_err());
    }

    #[test]
    fn layout_keys_map_to_the_model() {
        let p = Params::default();
        let layout = p.layout();
        for key in LayoutKey::ALL {
            assert!((layout.get(key).degrees() - p.get(Param::Layout(key))).abs() < 1e-12);
        }
    }
}
