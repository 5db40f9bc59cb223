//! Tool profiles: how a survey file's columns become the model's readings.
//!
//! A real tool writes gravity in m/s², g or mg and the field in nT, µT, mG or G (or counts),
//! under its own column names, sometimes in another axis order and with flipped signs. A
//! profile says, for the accelerometers and for the fluxgates, which three columns hold the
//! model's `g_x, g_y, g_z` (along `x_b, y_b, z_b`) and `F_x, F_y, F_z` (the fluxgates in the
//! model's order), their signs, the unit and a scale for counts:
//!
//! ```json
//! {"gravity": {"columns": ["GX", "GY", "GZ"], "signs": [1, -1, 1], "unit": "mg", "scale": 1},
//!  "field":   {"columns": ["HX", "HY", "HZ"], "signs": [1, -1, 1], "unit": "nT", "scale": 1}}
//! ```
//!
//! A value in the unit is `sign × scale × raw`. The model's readings are fractions of the
//! reference magnitudes (|G| = |M| = 1): a reading in a unit is divided by the reference
//! ([`Reference`]) in that unit. The unit `reference` means the column already holds such a
//! fraction; the built-in profile [`ToolProfile::normalised`] (columns `gx … Fz`, unit
//! `reference`) is what every file meant before profiles, and [`ToolProfile::si`] is the same
//! columns in m/s² and nT.

use serde_json::Value;
use thiserror::Error;

use crate::json::{self, describe};
use crate::shown;

/// Standard gravity, m/s²: one g (the unit `g`, and `mg` is a thousandth of it).
pub const STANDARD_GRAVITY: f64 = 9.806_65;

/// A gravity unit of a profile.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GravityUnit {
    /// Fractions of the reference gravity (the model's own unit).
    Reference,
    /// m/s².
    MetresPerSecondSquared,
    /// g, 9.80665 m/s².
    G,
    /// mg, 9.80665e-3 m/s².
    MilliG,
}

/// A field unit of a profile.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FieldUnit {
    /// Fractions of the reference field (the model's own unit).
    Reference,
    /// nT.
    NanoTesla,
    /// µT, 1000 nT.
    MicroTesla,
    /// mG, 100 nT.
    MilliGauss,
    /// G, 10⁵ nT.
    Gauss,
}

impl GravityUnit {
    /// Every unit, as a profile names it.
    pub const ALL: [(&'static str, Self); 4] = [
        ("reference", Self::Reference),
        ("m/s2", Self::MetresPerSecondSquared),
        ("g", Self::G),
        ("mg", Self::MilliG),
    ];

    /// The name a profile gives it.
    #[must_use]
    pub fn name(self) -> &'static str {
        Self::ALL
            .iter()
            .find(|(_, u)| *u == self)
            .map_or("reference", |(n, _)| n)
    }

    /// One of this unit in m/s²; `None` for [`GravityUnit::Reference`].
    #[must_use]
    pub const fn in_si(self) -> Option<f64> {
        match self {
            Self::Reference => None,
            Self::MetresPerSecondSquared => Some(1.0),
            Self::G => Some(STANDARD_GRAVITY),
            Self::MilliG => Some(STANDARD_GRAVITY * 1e-3),
        }
    }
}

impl FieldUnit {
    /// Every unit, as a profile names it.
    pub const ALL: [(&'static str, Self); 5] = [
        ("reference", Self::Reference),
        ("nT", Self::NanoTesla),
        ("uT", Self::MicroTesla),
        ("mG", Self::MilliGauss),
        ("G", Self::Gauss),
    ];

    /// The name a profile gives it.
    #[must_use]
    pub fn name(self) -> &'static str {
        Self::ALL
            .iter()
            .find(|(_, u)| *u == self)
            .map_or("reference", |(n, _)| n)
    }

    /// One of this unit in nT; `None` for [`FieldUnit::Reference`].
    #[must_use]
    pub const fn in_si(self) -> Option<f64> {
        match self {
            Self::Reference => None,
            Self::NanoTesla => Some(1.0),
            Self::MicroTesla => Some(1e3),
            Self::MilliGauss => Some(1e2),
            Self::Gauss => Some(1e5),
        }
    }
}

/// One sensor's three columns: where they are, their signs, unit and scale.
#[derive(Clone, Debug, PartialEq)]
pub struct Columns<U> {
    /// The header's names of the columns holding the model's x, y, z (for the fluxgates:
    /// `F_x, F_y, F_z`).
    pub names: [String; 3],
    /// +1 or −1 per column.
    pub signs: [f64; 3],
    /// The unit of `sign × scale × raw`.
    pub unit: U,
    /// Multiplies each raw value (for counts); finite and not zero.
    pub scale: f64,
}

impl<U: Copy> Columns<U> {
    fn plain(names: [&str; 3], unit: U) -> Self {
        Self {
            names: names.map(str::to_owned),
            signs: [1.0; 3],
            unit,
            scale: 1.0,
        }
    }

    /// `sign × scale × raw` for each column: the values in the unit.
    #[must_use]
    pub fn in_unit(&self, raw: [f64; 3]) -> [f64; 3] {
        core::array::from_fn(|k| self.signs[k] * self.scale * raw[k])
    }
}

/// The reference magnitudes readings are divided by: what the Earth has at the place.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reference {
    /// Gravity's magnitude, m/s².
    pub gravity: f64,
    /// The field's magnitude, nT.
    pub field: f64,
    /// The dip, degrees, positive down.
    pub dip: f64,
}

impl Reference {
    /// Magnitudes of 1: readings taken as they are (for angles alone, which do not depend on
    /// the readings' scale).
    pub const UNIT: Self = Self {
        gravity: 1.0,
        field: 1.0,
        dip: 0.0,
    };
}

/// How a file's columns become the model's six readings.
#[derive(Clone, Debug, PartialEq)]
pub struct ToolProfile {
    /// The accelerometers' columns.
    pub gravity: Columns<GravityUnit>,
    /// The fluxgates' columns.
    pub field: Columns<FieldUnit>,
}

/// Why a text is not a tool profile.
#[derive(Clone, Debug, PartialEq, Eq, Error)]
pub enum ProfileError {
    /// Not JSON, or a key given twice (the parser's words).
    #[error("not valid JSON: {0}")]
    NotJson(String),
    /// Not an object where one belongs.
    #[error("`{key}` must be a JSON object, found {found}")]
    NotAnObject {
        /// Where (`profile`, `gravity` or `field`).
        key: String,
        /// What was found.
        found: String,
    },
    /// A key the profile does not have.
    #[error(
        "unknown key `{0}`; a profile has `gravity` and `field`, each with `columns`, `signs`, `unit` and `scale`"
    )]
    UnknownKey(String),
    /// `gravity` or `field` (or a sensor's `columns`) missing.
    #[error("`{0}` is missing")]
    Missing(String),
    /// `columns` not three distinct non-empty names.
    #[error("`{key}.columns` must be three different column names, found {found}")]
    BadColumns {
        /// The sensor.
        key: &'static str,
        /// What was found.
        found: String,
    },
    /// A sign other than ±1.
    #[error("`{key}.signs` must be three numbers, each 1 or -1, found {found}")]
    BadSigns {
        /// The sensor.
        key: &'static str,
        /// What was found.
        found: String,
    },
    /// A unit not in the sensor's list.
    #[error("`{key}.unit` {found} is not a unit of {key}; the units are {units}")]
    BadUnit {
        /// The sensor.
        key: &'static str,
        /// What was found.
        found: String,
        /// The units it can have.
        units: String,
    },
    /// A scale that is zero, not a number or not finite.
    #[error("`{key}.scale` must be a finite number other than 0, found {found}")]
    BadScale {
        /// The sensor.
        key: &'static str,
        /// What was found.
        found: String,
    },
    /// A column used twice across the two sensors.
    #[error("the column `{0}` is named for two readings")]
    SharedColumn(String),
    /// A name that is neither a built-in profile nor a file (the CLI's and the lab's word).
    #[error(
        "unknown profile `{0}`; the built-in profiles are `normalised` and `si`, or give a profile file"
    )]
    UnknownBuiltIn(String),
    /// A column of the profile that the header names more than once: which of them holds the
    /// reading is not for a reader to guess (a raw and a corrected `GX`).
    #[error(
        "the profile's column `{column}` ({reading}) is in the header {count} times (fields \
         {fields}): which holds the reading? Rename all but one"
    )]
    RepeatedColumn {
        /// The column's name.
        column: String,
        /// The reading it holds (`gx` … `Fz`).
        reading: &'static str,
        /// How many times the header has it.
        count: usize,
        /// Where, 1-based, comma-separated.
        fields: String,
    },
    /// A column the header lacks.
    #[error("the profile's column `{column}` ({reading}) is not in the header ({header})")]
    MissingColumn {
        /// The column's name.
        column: String,
        /// The reading it holds (`gx` … `Fz`).
        reading: &'static str,
        /// The header, shortened.
        header: String,
    },
}

/// The model's readings in order: `g_x, g_y, g_z, F_x, F_y, F_z`.
pub const READINGS: [&str; 6] = ["gx", "gy", "gz", "Fx", "Fy", "Fz"];

impl ToolProfile {
    /// Today's files: columns `gx … Fz`, already in the model's units.
    #[must_use]
    pub fn normalised() -> Self {
        Self {
            gravity: Columns::plain(["gx", "gy", "gz"], GravityUnit::Reference),
            field: Columns::plain(["Fx", "Fy", "Fz"], FieldUnit::Reference),
        }
    }

    /// Columns `gx … Fz` in m/s² and nT.
    #[must_use]
    pub fn si() -> Self {
        Self {
            gravity: Columns::plain(["gx", "gy", "gz"], GravityUnit::MetresPerSecondSquared),
            field: Columns::plain(["Fx", "Fy", "Fz"], FieldUnit::NanoTesla),
        }
    }

    /// A built-in profile by name (`normalised`, `si`).
    ///
    /// # Errors
    /// [`ProfileError::UnknownBuiltIn`] for any other name.
    pub fn built_in(name: &str) -> Result<Self, ProfileError> {
        match name {
            "normalised" => Ok(Self::normalised()),
            "si" => Ok(Self::si()),
            _ => Err(ProfileError::UnknownBuiltIn(shown::text(name))),
        }
    }

    /// Parses a profile file's text. `signs` default to all +1 and `scale` to 1; `columns`
    /// and `unit` are required.
    ///
    /// ```
    /// use fluxgate_review::profile::{FieldUnit, GravityUnit, ToolProfile};
    /// let p = ToolProfile::parse(r#"{
    ///     "gravity": {"columns": ["GX", "GY", "GZ"], "signs": [1, -1, 1], "unit": "mg"},
    ///     "field": {"columns": ["HX", "HY", "HZ"], "unit": "nT", "scale": 2}}"#)?;
    /// assert_eq!(p.gravity.unit, GravityUnit::MilliG);
    /// assert_eq!(p.field.in_unit([1.0, 2.0, 3.0]), [2.0, 4.0, 6.0]);
    /// assert_eq!(ToolProfile::parse(&p.to_json())?, p);
    /// # Ok::<(), fluxgate_review::profile::ProfileError>(())
    /// ```
    ///
    /// # Errors
    /// [`ProfileError`], naming the key: not JSON, an unknown key, columns that are not three
    /// different names (or a column named for two readings), a sign other than ±1, an
    /// unknown unit, a scale that is zero or not finite.
    pub fn parse(text: &str) -> Result<Self, ProfileError> {
        let entries = match json::object(text) {
            json::Read::NotJson(e) => return Err(ProfileError::NotJson(e)),
            json::Read::NotAnObject(found) => {
                return Err(ProfileError::NotAnObject {
                    key: "profile".into(),
                    found,
                });
            }
            json::Read::Entries(entries) => entries,
        };
        let (mut gravity, mut field) = (None, None);
        for (key, value) in entries {
            match key.as_str() {
                "gravity" => {
                    gravity = Some(sensor("gravity", &value, &GravityUnit::ALL)?);
                }
                "field" => field = Some(sensor("field", &value, &FieldUnit::ALL)?),
                _ => return Err(ProfileError::UnknownKey(shown::text(&key))),
            }
        }
        let profile = Self {
            gravity: gravity.ok_or_else(|| ProfileError::Missing("gravity".into()))?,
            field: field.ok_or_else(|| ProfileError::Missing("field".into()))?,
        };
        let names = profile.column_names();
        for (i, name) in names.iter().enumerate() {
            if names[..i].contains(name) {
                return Err(ProfileError::SharedColumn(shown::text(name)));
            }
        }
        Ok(profile)
    }

    /// The profile as a file: one line, every key written.
    #[must_use]
    pub fn to_json(&self) -> String {
        fn sensor<U: Copy>(c: &Columns<U>, unit: &str) -> Value {
            serde_json::json!({
                "columns": c.names,
                "signs": c.signs.map(|s| if s < 0.0 { -1 } else { 1 }),
                "unit": unit,
                "scale": c.scale,
            })
        }
        let value = serde_json::json!({
            "gravity": sensor(&self.gravity, self.gravity.unit.name()),
            "field": sensor(&self.field, self.field.unit.name()),
        });
        // serde_json keeps keys sorted (no preserve_order): write them in the profile's order.
        format!(
            "{{\"gravity\": {}, \"field\": {}}}",
            value["gravity"], value["field"]
        )
    }

    /// Whether either sensor's readings are in a unit (not fractions of the reference).
    #[must_use]
    pub const fn in_units(&self) -> bool {
        self.gravity.unit.in_si().is_some() || self.field.unit.in_si().is_some()
    }

    /// The six columns' names, in the model's reading order.
    #[must_use]
    pub fn column_names(&self) -> [&str; 6] {
        let [a, b, c] = &self.gravity.names;
        let [d, e, f] = &self.field.names;
        [a, b, c, d, e, f].map(String::as_str)
    }

    /// Where each reading's column is in `header`, in the model's reading order.
    ///
    /// # Errors
    /// [`ProfileError::MissingColumn`] for the first column the header lacks,
    /// [`ProfileError::RepeatedColumn`] for one it names more than once.
    pub fn find(&self, header: &[&str]) -> Result<[usize; 6], ProfileError> {
        let names = self.column_names();
        let mut at = [0; 6];
        for (k, name) in names.iter().enumerate() {
            let mut found = header
                .iter()
                .enumerate()
                .filter(|(_, h)| h.trim() == *name)
                .map(|(i, _)| i);
            at[k] = found.next().ok_or_else(|| ProfileError::MissingColumn {
                column: shown::text(name),
                reading: READINGS[k],
                header: shown::text(&header.join(",")),
            })?;
            let more: Vec<usize> = found.collect();
            if !more.is_empty() {
                let fields: Vec<String> = std::iter::once(at[k])
                    .chain(more)
                    .map(|i| (i + 1).to_string())
                    .collect();
                return Err(ProfileError::RepeatedColumn {
                    column: shown::text(name),
                    reading: READINGS[k],
                    count: fields.len(),
                    fields: fields.join(", "),
                });
            }
        }
        Ok(at)
    }

    /// The model's readings (fractions of the reference magnitudes) from a row's six raw
    /// values in the model's reading order.
    #[must_use]
    pub fn to_model(&self, raw: [f64; 6], reference: &Reference) -> [f64; 6] {
        let g = self.gravity.in_unit([raw[0], raw[1], raw[2]]);
        let f = self.field.in_unit([raw[3], raw[4], raw[5]]);
        let g_per = self
            .gravity
            .unit
            .in_si()
            .map_or(1.0, |si| si / reference.gravity);
        let f_per = self
            .field
            .unit
            .in_si()
            .map_or(1.0, |si| si / reference.field);
        [
            g[0] * g_per,
            g[1] * g_per,
            g[2] * g_per,
            f[0] * f_per,
            f[1] * f_per,
            f[2] * f_per,
        ]
    }

    /// The raw values this profile writes for the model's readings `model` (the inverse of
    /// [`ToolProfile::to_model`]).
    #[must_use]
    pub fn from_model(&self, model: [f64; 6], reference: &Reference) -> [f64; 6] {
        let g_unit = self
            .gravity
            .unit
            .in_si()
            .map_or(1.0, |si| reference.gravity / si);
        let f_unit = self
            .field
            .unit
            .in_si()
            .map_or(1.0, |si| reference.field / si);
        core::array::from_fn(|k| {
            let (c, per) = if k < 3 {
                (self.gravity.signs[k] * self.gravity.scale, g_unit)
            } else {
                (self.field.signs[k - 3] * self.field.scale, f_unit)
            };
            model[k] * per / c
        })
    }
}

/// One sensor's object: `columns`, `signs`, `unit`, `scale`.
fn sensor<U: Copy>(
    key: &'static str,
    value: &Value,
    units: &[(&'static str, U)],
) -> Result<Columns<U>, ProfileError> {
    let Value::Object(object) = value else {
        return Err(ProfileError::NotAnObject {
            key: key.into(),
            found: describe(value),
        });
    };
    let (mut names, mut signs, mut unit, mut scale) = (None, [1.0; 3], None, 1.0);
    for (k, v) in object {
        match k.as_str() {
            "columns" => names = Some(columns(key, v)?),
            "signs" => signs = signs_of(key, v)?,
            "unit" => {
                let found = v.as_str().and_then(|s| units.iter().find(|(n, _)| *n == s));
                unit = Some(found.map(|(_, u)| *u).ok_or_else(|| {
                    ProfileError::BadUnit {
                        key,
                        found: describe(v),
                        units: units
                            .iter()
                            .map(|(n, _)| format!("`{n}`"))
                            .collect::<Vec<_>>()
                            .join(", "),
                    }
                })?);
            }
            "scale" => {
                scale = v
                    .as_f64()
                    .filter(|s| s.is_finite() && *s != 0.0)
                    .ok_or_else(|| ProfileError::BadScale {
                        key,
                        found: describe(v),
                    })?;
            }
            _ => {
                return Err(ProfileError::UnknownKey(format!(
                    "{key}.{}",
                    shown::text(k)
                )));
            }
        }
    }
    Ok(Columns {
        names: names.ok_or_else(|| ProfileError::Missing(format!("{key}.columns")))?,
        signs,
        unit: unit.ok_or_else(|| ProfileError::Missing(format!("{key}.unit")))?,
        scale,
    })
}

fn columns(key: &'static str, v: &Value) -> Result<[String; 3], ProfileError> {
    let bad = || ProfileError::BadColumns {
        key,
        found: describe(v),
    };
    let names: Vec<String> = v
        .as_array()
        .ok_or_else(bad)?
        .iter()
        .map(|n| n.as_str().map(|s| s.trim().to_owned()))
        .collect::<Option<_>>()
        .ok_or_else(bad)?;
    let names: [String; 3] = names.try_into().map_err(|_| bad())?;
    if names.iter().any(String::is_empty)
        || names[0] == names[1]
        || names[1] == names[2]
        || names[0] == names[2]
    {
        return Err(bad());
    }
    Ok(names)
}

fn signs_of(key: &'static str, v: &Value) -> Result<[f64; 3], ProfileError> {
    let bad = || ProfileError::BadSigns {
        key,
        found: describe(v),
    };
    let signs: Vec<f64> = v
        .as_array()
        .ok_or_else(bad)?
        .iter()
        .map(|s| match s.as_i64() {
            Some(1) => Some(1.0),
            Some(-1) => Some(-1.0),
            _ => None,
        })
        .collect::<Option<_>>()
        .ok_or_else(bad)?;
    signs.try_into().map_err(|_| bad())
}

#[cfg(test)]
mod tests;
