//! A tolerance budget's inputs: the 1σ of each build deviation and of the reading noise.

use core::fmt;

use fluxgate_model::{ChannelKey, LayoutKey};
use serde_json::{Map, Value};
use thiserror::Error;

use crate::json::{self, describe};
use crate::shown;

/// One independent source of error in a tolerance budget.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Term {
    /// A layout angle as built differs from the believed one (1σ in degrees).
    Layout(LayoutKey),
    /// Independent noise on each accelerometer channel (1σ as a fraction of |G|).
    NoiseG,
    /// Independent noise on each fluxgate channel (1σ as a fraction of |M|).
    NoiseM,
    /// A channel's bias or scale as built differs from the believed one (1σ as a fraction
    /// of |M| or |G| for a bias, as a pure number for a scale).
    Channel(ChannelKey),
}

impl Term {
    /// How many terms there are: the model's layout keys, the two noises, the model's
    /// channel keys.
    pub const COUNT: usize = LAYOUT_TERMS + 2 + ChannelKey::ALL.len();

    /// All twenty-two, in file order: the eight layout keys ([`LayoutKey::ALL`]), `noise_g`,
    /// `noise_m`, then the twelve channel terms `bias_x` … `gscale_z` ([`ChannelKey::ALL`]).
    pub const ALL: [Self; Self::COUNT] = all_terms();

    /// The key in a tolerance file: a layout key's name, `noise_g`, `noise_m`, or a channel
    /// key's name (`bias_x` … `gscale_z`).
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Layout(key) => key.name(),
            Self::NoiseG => "noise_g",
            Self::NoiseM => "noise_m",
            Self::Channel(key) => key.name(),
        }
    }

    /// What the 1σ is measured in.
    #[must_use]
    pub const fn unit(self) -> &'static str {
        match self {
            Self::Layout(_) => "degrees",
            Self::NoiseG => "fraction of |G| per channel",
            Self::NoiseM => "fraction of |M| per channel",
            Self::Channel(key) if key.is_scale() => "scale error (a pure number)",
            Self::Channel(key) if key.is_fluxgate() => "fraction of |M|",
            Self::Channel(_) => "fraction of |G|",
        }
    }

    /// The largest 1σ a tolerance takes for this term: [`MAX_SIGMA_DEG`] for a layout angle,
    /// [`MAX_SIGMA_FRACTION`] for a noise, a bias or a scale. Beyond them a trial's
    /// deviations are not small any more: a σ of 1e300° draws angles with no fraction of a
    /// turn left, a noise of 1e308 readings of ±inf.
    ///
    /// ```
    /// use fluxgate_model::LayoutKey;
    /// use fluxgate_review::{Term, Tolerance};
    /// assert_eq!(Term::Layout(LayoutKey::Dbeta1).max_sigma(), 10.0);
    /// assert_eq!(Term::NoiseM.max_sigma(), 0.1);
    /// let mut tolerance = Tolerance::ZERO;
    /// assert!(tolerance.set(Term::NoiseM, 0.1).is_ok());
    /// assert!(tolerance.set(Term::NoiseM, 0.11).is_err());
    /// ```
    #[must_use]
    pub const fn max_sigma(self) -> f64 {
        match self {
            Self::Layout(_) => MAX_SIGMA_DEG,
            Self::NoiseG | Self::NoiseM | Self::Channel(_) => MAX_SIGMA_FRACTION,
        }
    }

    const fn index(self) -> usize {
        match self {
            Self::Layout(key) => layout_index(key),
            Self::NoiseG => NOISE_G,
            Self::NoiseM => NOISE_G + 1,
            Self::Channel(key) => FIRST_CHANNEL + key as usize,
        }
    }
}

/// The largest 1σ of a layout angle, degrees ([`Term::max_sigma`]).
pub const MAX_SIGMA_DEG: f64 = 10.0;
/// The largest 1σ of a noise, a bias (fractions of the field) or a scale error
/// ([`Term::max_sigma`]).
pub const MAX_SIGMA_FRACTION: f64 = 0.1;

/// How many layout terms there are; they come first.
const LAYOUT_TERMS: usize = LayoutKey::ALL.len();
/// Where `noise_g` stands (`noise_m` after it).
const NOISE_G: usize = LAYOUT_TERMS;
/// Where the channel terms begin.
const FIRST_CHANNEL: usize = NOISE_G + 2;

/// [`Term::ALL`], built from the model's key tables.
const fn all_terms() -> [Term; Term::COUNT] {
    let mut out = [Term::NoiseG; Term::COUNT];
    let mut i = 0;
    while i < LayoutKey::ALL.len() {
        out[i] = Term::Layout(LayoutKey::ALL[i]);
        i += 1;
    }
    out[NOISE_G] = Term::NoiseG;
    out[NOISE_G + 1] = Term::NoiseM;
    let mut i = 0;
    while i < ChannelKey::ALL.len() {
        out[FIRST_CHANNEL + i] = Term::Channel(ChannelKey::ALL[i]);
        i += 1;
    }
    out
}

/// Position of `key` in [`LayoutKey::ALL`].
pub(crate) const fn layout_index(key: LayoutKey) -> usize {
    key as usize
}

impl fmt::Display for Term {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Why a tolerance file cannot be used.
#[derive(Clone, Debug, PartialEq, Eq, Error)]
pub enum ToleranceError {
    /// Not JSON.
    #[error("not valid JSON: {0}")]
    Json(String),
    /// JSON, but not an object.
    #[error("expected a JSON object such as {{\"dbeta1\": 0.2, \"noise_m\": 0.001}}, found {0}")]
    NotAnObject(String),
    /// A key that is not a term.
    #[error("unknown key `{key}`; the keys are {}", key_list())]
    UnknownKey {
        /// The key as written.
        key: String,
    },
    /// A value that is not a number.
    #[error(
        "the value of `{key}` must be a number ({}), found {found}",
        unit_of(key)
    )]
    NotANumber {
        /// The term's key.
        key: String,
        /// What was there instead.
        found: String,
    },
    /// A negative or non-finite 1σ.
    #[error("the value of `{key}` must be a finite 1σ ≥ 0, found {value}")]
    Negative {
        /// The term's key.
        key: String,
        /// The value.
        value: String,
    },
    /// A 1σ above the term's [`Term::max_sigma`].
    #[error(
        "the value of `{key}` is {value}, above the largest 1σ taken, {max} ({unit}): \
         a budget is of small deviations"
    )]
    TooLarge {
        /// The term's key.
        key: String,
        /// The value.
        value: String,
        /// The largest taken.
        max: String,
        /// The term's unit ([`Term::unit`]).
        unit: &'static str,
    },
}

fn key_list() -> String {
    Term::ALL.map(Term::name).join(", ")
}

fn unit_of(key: &str) -> &'static str {
    Term::ALL
        .into_iter()
        .find(|t| t.name() == key)
        .map_or("", Term::unit)
}

/// The 1σ of every term; zero where a term is left out.
///
/// ```
/// use fluxgate_model::LayoutKey;
/// use fluxgate_review::{Term, Tolerance};
/// let tolerance = Tolerance::from_json(r#"{"dbeta1": 0.2, "delta_x": 0.1, "noise_m": 1e-3}"#)?;
/// assert_eq!(tolerance.sigma(Term::Layout(LayoutKey::Dbeta1)), 0.2);
/// assert_eq!(tolerance.sigma(Term::NoiseG), 0.0);
/// assert_eq!(tolerance.terms().count(), 3);
/// assert!(Tolerance::from_json(r#"{"dbeta": 0.2}"#).is_err());
/// # Ok::<(), fluxgate_review::ToleranceError>(())
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Tolerance {
    sigma: [f64; Term::COUNT],
}

/// The preset shipped for a realistic MWD-grade build (see `docs/cli.md`, "The MWD-grade
/// preset", for where each number comes from).
pub const MWD_GRADE_JSON: &str = include_str!("../presets/mwd-grade.json");

impl Tolerance {
    /// No tolerance at all: every term zero.
    pub const ZERO: Self = Self {
        sigma: [0.0; Term::COUNT],
    };

    /// The 1σ of `term`.
    #[must_use]
    pub const fn sigma(&self, term: Term) -> f64 {
        self.sigma[term.index()]
    }

    /// Sets the 1σ of `term`.
    ///
    /// # Errors
    /// [`ToleranceError::Negative`] for a negative or non-finite value,
    /// [`ToleranceError::TooLarge`] for one above [`Term::max_sigma`] (nothing changes).
    pub fn set(&mut self, term: Term, sigma: f64) -> Result<(), ToleranceError> {
        if !(sigma.is_finite() && sigma >= 0.0) {
            return Err(ToleranceError::Negative {
                key: term.name().to_owned(),
                value: shown::number(sigma),
            });
        }
        if sigma > term.max_sigma() {
            return Err(ToleranceError::TooLarge {
                key: term.name().to_owned(),
                value: shown::number(sigma),
                max: shown::number(term.max_sigma()),
                unit: term.unit(),
            });
        }
        self.sigma[term.index()] = sigma + 0.0;
        Ok(())
    }

    /// This tolerance with every term but `term` set to zero.
    #[must_use]
    pub fn only(&self, term: Term) -> Self {
        let mut alone = Self::ZERO;
        alone.sigma[term.index()] = self.sigma(term);
        alone
    }

    /// The terms with a non-zero 1σ, in file order.
    pub fn terms(&self) -> impl Iterator<Item = Term> + '_ {
        Term::ALL.into_iter().filter(|&t| self.sigma(t) > 0.0)
    }

    /// Whether any layout term is non-zero (so the as-built layout varies from trial to
    /// trial).
    #[must_use]
    pub fn varies_layout(&self) -> bool {
        self.sigma[..LAYOUT_TERMS].iter().any(|&s| s > 0.0)
    }

    /// Whether any channel term (bias or scale) is non-zero (so the as-built channels vary
    /// from trial to trial).
    #[must_use]
    pub fn varies_channels(&self) -> bool {
        self.sigma[FIRST_CHANNEL..].iter().any(|&s| s > 0.0)
    }

    /// The MWD-grade preset ([`MWD_GRADE_JSON`]; a test proves that it parses). Parsed once:
    /// the lab builds its default state, which holds it, for every address it writes.
    #[must_use]
    pub fn mwd_grade() -> Self {
        static PRESET: std::sync::OnceLock<Tolerance> = std::sync::OnceLock::new();
        *PRESET.get_or_init(|| Self::from_json(MWD_GRADE_JSON).unwrap_or(Self::ZERO))
    }

    /// Parses a tolerance file: a JSON object of 1σ values, the eight layout keys in
    /// degrees, `noise_g` and `noise_m` as fractions of |G| and |M| per channel, the
    /// channels' biases as fractions of |M| (`bias_*`) or |G| (`gbias_*`) and their scales as
    /// pure numbers. Missing keys are zero.
    ///
    /// # Errors
    /// [`ToleranceError`] naming the problem (and the key).
    pub fn from_json(text: &str) -> Result<Self, ToleranceError> {
        let entries = match json::object(text) {
            json::Read::NotJson(why) => return Err(ToleranceError::Json(why)),
            json::Read::NotAnObject(found) => return Err(ToleranceError::NotAnObject(found)),
            json::Read::Entries(entries) => entries,
        };
        let mut tolerance = Self::ZERO;
        for (key, value) in &entries {
            let term = Term::ALL
                .into_iter()
                .find(|t| t.name() == key)
                .ok_or_else(|| ToleranceError::UnknownKey {
                    key: shown::text(key),
                })?;
            let sigma = value.as_f64().ok_or_else(|| ToleranceError::NotANumber {
                key: key.clone(),
                found: describe(value),
            })?;
            tolerance.set(term, sigma)?;
        }
        Ok(tolerance)
    }

    /// The tolerance as a JSON object with every key (that [`Tolerance::from_json`] reads
    /// back to the same value).
    #[must_use]
    pub fn to_json(&self) -> String {
        let map: Map<String, Value> = Term::ALL
            .into_iter()
            .map(|t| (t.name().to_owned(), Value::from(self.sigma(t))))
            .collect();
        serde_json::to_string_pretty(&Value::Object(map)).unwrap_or_default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    #[allow(clippy::float_cmp)] // the value set, exactly
    fn a_sigma_above_the_terms_largest_is_named() {
        let err = Tolerance::from_json(r#"{"dbeta1": 1e300}"#).unwrap_err();
        assert_eq!(
            err.to_string(),
            "the value of `dbeta1` is 1e300, above the largest 1σ taken, 10 (degrees): a budget \
             is of small deviations"
        );
        let err = Tolerance::from_json(r#"{"noise_m": 0.2}"#).unwrap_err();
        assert!(matches!(err, ToleranceError::TooLarge { ref key, .. } if key == "noise_m"));
        for term in Term::ALL {
            let mut t = Tolerance::ZERO;
            assert!(t.set(term, term.max_sigma()).is_ok(), "{term}");
            assert!(t.set(term, term.max_sigma() * 1.000_001).is_err(), "{term}");
            assert_eq!(
                t.sigma(term),
                term.max_sigma(),
                "{term}: unchanged by the refusal"
            );
        }
        let preset = Tolerance::mwd_grade();
        assert!(Term::ALL.into_iter().any(|t| preset.sigma(t) > 0.0));
    }

    #[test]
    fn the_terms_are_the_models_keys_in_file_order() {
        // Spelled out: the tolerance files, the budget's order and the lab's address keys
        // depend on this order.
        assert_eq!(
            Term::ALL.map(Term::name),
            [
                "beta1", "beta2", "dbeta1", "dbeta2", "delta_x", "delta_y", "lambda", "epsilon",
                "noise_g", "noise_m", "bias_x", "bias_y", "bias_z", "scale_x", "scale_y",
                "scale_z", "gbias_x", "gbias_y", "gbias_z", "gscale_x", "gscale_y", "gscale_z",
            ]
        );
        for (i, term) in Term::ALL.into_iter().enumerate() {
            assert_eq!(term.index(), i, "{term}");
        }
        let layout = Term::ALL.map(|t| matches!(t, Term::Layout(_)));
        assert_eq!(layout.iter().filter(|&&l| l).count(), LAYOUT_TERMS);
        assert!(layout[..LAYOUT_TERMS].iter().all(|&l| l));
        assert!(
            Term::ALL[FIRST_CHANNEL..]
                .iter()
                .all(|t| matches!(t, Term::Channel(_)))
        );
    }
}
