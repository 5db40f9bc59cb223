//! The layout file: a JSON object of the eight layout angles, in degrees (a missing key is
//! 0), and the channels' biases and scales (`bias_x` … `gscale_z`; a missing key is ideal).
//! `fluxgate` reads it; the lab opens and saves it. A bias must be within
//! [`fluxgate_model::BIAS_RANGE`] and a scale within [`fluxgate_model::SCALE_RANGE`] (what a
//! sensor can have); each key is given once; a UTF-8 byte-order mark before the object is
//! skipped.

use fluxgate_model::{Angle, ChannelKey, Channels, Layout, LayoutError, LayoutKey};
use serde_json::{Map, Value};
use thiserror::Error;

use crate::json::{self, describe};
use crate::shown;

/// The largest |angle| a layout file takes, degrees. An angle wraps, so any finite value is
/// one, but a 64-bit float of 1e20° has no digits of a turn left; a million degrees still
/// keeps ~1e-10° (the CLI's rows take α and φ to the same bound).
pub const MAX_ANGLE_DEG: f64 = 1e6;

/// Why a text is not a layout file the model can use.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum LayoutFileError {
    /// Not JSON (the parser's own words).
    #[error("not valid JSON: {0}")]
    NotJson(String),
    /// JSON, but not an object (what was found, described).
    #[error("expected a JSON object such as {{\"beta1\": 30, \"beta2\": -30}}, found {0}")]
    NotAnObject(String),
    /// A key that is not a layout angle.
    #[error("unknown key `{0}`; the keys are {keys}", keys = key_list())]
    UnknownKey(String),
    /// A value that is not a number.
    #[error("the value of `{key}` must be a number, found {found}")]
    NotANumber {
        /// The key.
        key: String,
        /// What it holds, described.
        found: String,
    },
    /// An angle beyond ±[`MAX_ANGLE_DEG`].
    #[error(
        "`{key}` = {} is beyond ±{MAX_ANGLE_DEG:e} degrees: an angle wraps, but a number that \
         large has no digits of a turn left",
        shown::number(*value)
    )]
    AngleTooLarge {
        /// The angle.
        key: LayoutKey,
        /// Its value, degrees.
        value: f64,
    },
    /// Angles the model rejects.
    #[error(transparent)]
    Layout(#[from] LayoutError),
}

/// Parses and checks a layout file's text.
///
/// ```
/// use fluxgate_review::layout_file;
/// let layout = layout_file::parse(r#"{"beta1": 40, "dbeta1": 0.5}"#)?;
/// assert_eq!(layout_file::parse(&layout_file::to_json(&layout))?, layout);
/// # Ok::<(), fluxgate_review::layout_file::LayoutFileError>(())
/// ```
///
/// # Errors
/// [`LayoutFileError`], naming the problem: not JSON, not an object, an unknown key, a value
/// that is not a number (its key named), or a layout the model rejects ([`Layout::check`]).
pub fn parse(text: &str) -> Result<Layout, LayoutFileError> {
    Ok(parse_values(text)?.layout())
}

/// A layout as a person writes it: the eight angles in degrees, indexed by [`LayoutKey`] in
/// [`LayoutKey::ALL`]'s order (a missing key is 0), and the channels' biases and scales (a
/// missing key is ideal: bias 0, scale 1). A layout file's numbers exactly as written, and
/// what the lab's sliders hold, for the built and the believed layout alike.
///
/// ```
/// use fluxgate_model::{ChannelKey, LayoutKey};
/// use fluxgate_review::layout_file::LayoutValues;
/// let mut values = LayoutValues::angles([35.0, 35.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
/// *values.channel_mut(ChannelKey::ScaleY) = 1.002;
/// assert_eq!(values.get(LayoutKey::Dbeta1), 1.0);
/// assert!(!values.ideal_channels());
/// assert_eq!(values.layout().channels.fluxgate_scale.y, 1.002);
/// assert_eq!(LayoutValues::of(&values.layout()).get(LayoutKey::Beta1), 35.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LayoutValues {
    /// The angles, degrees.
    pub degrees: [f64; LayoutKey::ALL.len()],
    /// The biases (fractions of |M| or |G|) and scales.
    pub channels: Channels,
}

impl LayoutValues {
    /// A layout of these angles (degrees) with ideal channels.
    #[must_use]
    pub const fn angles(degrees: [f64; LayoutKey::ALL.len()]) -> Self {
        Self {
            degrees,
            channels: Channels::IDENTITY,
        }
    }

    /// The angle of `key`, degrees.
    #[must_use]
    pub const fn get(&self, key: LayoutKey) -> f64 {
        self.degrees[key as usize]
    }

    /// The angle of `key`, degrees, for writing.
    pub const fn get_mut(&mut self, key: LayoutKey) -> &mut f64 {
        &mut self.degrees[key as usize]
    }

    /// The channel term of `key`.
    #[must_use]
    pub fn channel(&self, key: ChannelKey) -> f64 {
        self.channels.get(key)
    }

    /// The channel term of `key`, for writing.
    pub fn channel_mut(&mut self, key: ChannelKey) -> &mut f64 {
        self.channels.get_mut(key)
    }

    /// Whether every channel is ideal.
    #[must_use]
    pub fn ideal_channels(&self) -> bool {
        self.channels.is_identity()
    }

    /// The layout these numbers describe.
    #[must_use]
    pub fn layout(&self) -> Layout {
        let mut layout = Layout {
            channels: self.channels,
            ..Layout::ORTHOGONAL
        };
        for key in LayoutKey::ALL {
            *layout.get_mut(key) = Angle::from_degrees(self.get(key));
        }
        layout
    }

    /// The numbers of the model's `layout`: its angles' own degrees, its channels.
    #[must_use]
    pub fn of(layout: &Layout) -> Self {
        Self {
            degrees: LayoutKey::ALL.map(|key| layout.get(key).degrees()),
            channels: layout.channels,
        }
    }
}

/// Parses and checks a layout file's text, giving the numbers exactly as written. For a
/// program that keeps degrees (the lab's sliders), so that a file read and written again is
/// the same file.
///
/// ```
/// use fluxgate_review::layout_file;
/// let values = layout_file::parse_values(r#"{"beta1": 40, "lambda": -0.75, "scale_y": 1.002}"#)?;
/// assert_eq!(values.degrees, [40.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.75, 0.0]);
/// assert_eq!(values.channels.fluxgate_scale.y, 1.002);
/// let again = layout_file::parse_values(&layout_file::degrees_to_json(&values.degrees))?;
/// assert_eq!(again.degrees, values.degrees);
/// # Ok::<(), fluxgate_review::layout_file::LayoutFileError>(())
/// ```
///
/// # Errors
/// As [`parse`].
pub fn parse_values(text: &str) -> Result<LayoutValues, LayoutFileError> {
    let entries = match json::object(text) {
        json::Read::NotJson(why) => return Err(LayoutFileError::NotJson(why)),
        json::Read::NotAnObject(found) => return Err(LayoutFileError::NotAnObject(found)),
        json::Read::Entries(entries) => entries,
    };
    let mut values = LayoutValues::angles([0.0; LayoutKey::ALL.len()]);
    for (key, value) in &entries {
        let number = value.as_f64().ok_or_else(|| LayoutFileError::NotANumber {
            key: key.clone(),
            found: describe(value),
        });
        if let Ok(layout_key) = key.parse::<LayoutKey>() {
            let degrees = number?;
            if degrees.is_finite() && degrees.abs() > MAX_ANGLE_DEG {
                return Err(LayoutFileError::AngleTooLarge {
                    key: layout_key,
                    value: degrees,
                });
            }
            *values.get_mut(layout_key) = degrees;
        } else if let Ok(channel) = key.parse::<ChannelKey>() {
            let term = number?;
            // A bias or scale no sensor has (1e300, 1.7e308) would give readings of inf, or
            // azimuths off by any amount.
            if !channel.in_sensor_range(term) {
                return Err(LayoutError::BadChannel {
                    key: channel,
                    value: term,
                }
                .into());
            }
            *values.channel_mut(channel) = term;
        } else {
            return Err(LayoutFileError::UnknownKey(shown::text(key)));
        }
    }
    values.layout().check()?;
    Ok(values)
}

/// The layout as a layout file, every key (the eight angles and the twelve channel terms),
/// pretty-printed; [`parse`] reads it back to the same layout.
#[must_use]
pub fn to_json(layout: &Layout) -> String {
    let mut map = angles_map(&LayoutKey::ALL.map(|key| file_degrees(layout.get(key))));
    for key in ChannelKey::ALL {
        map.insert(key.name().to_owned(), Value::from(layout.channels.get(key)));
    }
    serde_json::to_string_pretty(&Value::Object(map)).unwrap_or_default()
}

/// The degrees a file writes for `angle`: the shortest decimal that reads back to exactly this
/// angle, so that 30° read in is written as 30 (not 29.999999999999996, its radians' own
/// degrees); where no decimal reads back exactly, the radians' own degrees.
fn file_degrees(angle: Angle) -> f64 {
    let exact = angle.degrees();
    (0..17)
        .filter_map(|digits| format!("{exact:.digits$e}").parse::<f64>().ok())
        .find(|d| Angle::from_degrees(*d).radians().to_bits() == angle.radians().to_bits())
        .unwrap_or(exact)
}

fn angles_map(degrees: &[f64; LayoutKey::ALL.len()]) -> Map<String, Value> {
    LayoutKey::ALL
        .into_iter()
        .map(|key| (key.name().to_owned(), Value::from(degrees[key as usize])))
        .collect()
}

/// A layout file of these degrees ([`LayoutKey::ALL`] order), the eight angle keys (the
/// channels ideal), pretty-printed, each number in its shortest form that reads back exactly
/// ([`parse_values`]).
#[must_use]
pub fn degrees_to_json(degrees: &[f64; LayoutKey::ALL.len()]) -> String {
    serde_json::to_string_pretty(&Value::Object(angles_map(degrees))).unwrap_or_default()
}

/// A layout file of these values, each number in its shortest form that reads back exactly
/// ([`parse_values`]): the eight angle keys when the channels are ideal (as
/// [`degrees_to_json`]), every key when they are not.
#[must_use]
pub fn values_to_json(values: &LayoutValues) -> String {
    let mut map = angles_map(&values.degrees);
    if !values.ideal_channels() {
        for key in ChannelKey::ALL {
            map.insert(key.name().to_owned(), Value::from(values.channel(key)));
        }
    }
    serde_json::to_string_pretty(&Value::Object(map)).unwrap_or_default()
}

/// The keys a layout file takes, comma-separated, for the unknown-key message: `beta1, …,
/// epsilon, bias_x, …, gscale_z`.
#[must_use]
pub fn key_list() -> String {
    LayoutKey::ALL
        .map(LayoutKey::name)
        .into_iter()
        .chain(ChannelKey::ALL.map(ChannelKey::name))
        .collect::<Vec<_>>()
        .join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_angle_read_is_written_as_given_and_every_layout_reads_back() {
        let layout = parse(r#"{"beta1": 30, "beta2": 35.7, "lambda": -0.1}"#).expect("parses");
        let text = to_json(&layout);
        assert!(text.contains("\"beta1\": 30.0,"), "{text}");
        assert!(text.contains("\"beta2\": 35.7,"), "{text}");
        assert!(text.contains("\"lambda\": -0.1,"), "{text}");
        let mut d = crate::Draws::new(2);
        for _ in 0..2000 {
            let mut random = Layout::ORTHOGONAL;
            for key in LayoutKey::ALL {
                *random.get_mut(key) = Angle::from_radians((d.uniform() - 0.5) * 0.3);
            }
            let again = parse(&to_json(&random)).expect("reads back");
            // Not every f64 of radians is some decimal's degrees: then within a rounding.
            for key in LayoutKey::ALL {
                let (a, b) = (again.get(key).radians(), random.get(key).radians());
                assert!(
                    (a - b).abs() <= 2.0 * f64::EPSILON * b.abs(),
                    "{key}: {a} vs {b}"
                );
            }
        }
    }

    #[test]
    fn keys_are_degrees_and_missing_ones_zero() {
        let layout = parse(r#"{"beta1": 30, "lambda": -0.5}"#).unwrap();
        assert!((layout.beta1.degrees() - 30.0).abs() < 1e-12);
        assert!((layout.lambda.degrees() + 0.5).abs() < 1e-12);
        assert_eq!(layout.beta2, Angle::ZERO);
        assert_eq!(parse("{}").unwrap(), Layout::ORTHOGONAL);
    }

    #[test]
    fn every_key_is_accepted() {
        for key in LayoutKey::ALL {
            let layout = parse(&format!("{{\"{key}\": 1.5}}")).unwrap();
            assert!((layout.get(key).degrees() - 1.5).abs() < 1e-12, "{key}");
        }
    }

    #[test]
    fn errors_name_the_key() {
        let err = parse(r#"{"beta1": 10, "gamma": 3}"#)
            .unwrap_err()
            .to_string();
        assert!(err.contains("unknown key `gamma`"), "{err}");
        let err = parse(r#"{"beta2": "ten"}"#).unwrap_err().to_string();
        assert!(err.contains("`beta2`") && err.contains("a string"), "{err}");
        let err = parse(r#"{"beta2": null}"#).unwrap_err().to_string();
        assert!(err.contains("`beta2`") && err.contains("null"), "{err}");
        let err = |text: &str| parse(text).unwrap_err().to_string();
        assert!(err("[1, 2]").contains("JSON object"));
        assert!(err("{beta1: 1}").contains("not valid JSON"));
        assert!(err(r#"{"beta1": 90}"#).contains("degenerate"));
        assert!(matches!(
            parse(r#"{"beta1": 90}"#),
            Err(LayoutFileError::Layout(LayoutError::ParallelAxes { .. }))
        ));
    }

    #[test]
    #[allow(clippy::float_cmp)] // the numbers as written come back exactly
    fn channel_terms_read_and_write_back_and_bad_ones_are_named() {
        let text = r#"{"beta1": 35, "bias_x": 0.0014, "scale_z": 1.0016, "gbias_y": -0.0004}"#;
        let layout = parse(text).unwrap();
        assert_eq!(layout.channels.fluxgate_bias.x, 0.0014);
        assert_eq!(
            layout.channels.fluxgate_scale,
            glam::DVec3::new(1.0, 1.0, 1.0016)
        );
        assert_eq!(layout.channels.gravity_bias.y, -0.0004);
        assert_eq!(
            parse(&to_json(&layout)).unwrap(),
            layout,
            "every key, back exactly"
        );
        assert!(to_json(&layout).contains("\"gscale_z\": 1.0"));
        let err = parse(r#"{"gscale_x": 0}"#).unwrap_err();
        assert!(matches!(
            err,
            LayoutFileError::Layout(LayoutError::BadChannel {
                key: ChannelKey::GscaleX,
                ..
            })
        ));
        assert!(
            parse(r#"{"gain": 1}"#)
                .unwrap_err()
                .to_string()
                .contains("bias_x")
        );
        assert!(
            degrees_to_json(&[0.0; 8]).find("bias").is_none(),
            "the lab's eight keys"
        );
    }

    #[test]
    fn a_bom_is_skipped_a_key_twice_refused_and_channels_bounded() {
        assert_eq!(
            parse("\u{feff}{\"beta1\": 10}").unwrap(),
            parse(r#"{"beta1": 10}"#).unwrap()
        );
        let err = parse(r#"{"beta1": 10, "beta1": 20}"#)
            .unwrap_err()
            .to_string();
        assert!(err.contains("the key `beta1` is given twice"), "{err}");
        for (text, key) in [
            (r#"{"scale_x": 1.7e308}"#, ChannelKey::ScaleX),
            (r#"{"bias_z": 0.5000001}"#, ChannelKey::BiasZ),
            (r#"{"gscale_y": 0.49}"#, ChannelKey::GscaleY),
        ] {
            assert!(
                matches!(
                    parse(text),
                    Err(LayoutFileError::Layout(LayoutError::BadChannel { key: k, .. })) if k == key
                ),
                "{text}"
            );
        }
        let err = parse(r#"{"scale_x": 1e-300}"#).unwrap_err().to_string();
        assert!(err.contains("= 1e-300 cannot be used"), "{err}");
        assert!(parse(r#"{"bias_x": -0.5, "scale_y": 2, "gscale_z": 0.5}"#).is_ok());
        let err = parse(&format!("{{\"{}\": 1}}", "é".repeat(1000)))
            .unwrap_err()
            .to_string();
        assert!(err.contains(&format!("`{}…`", "é".repeat(40))), "{err}");
    }

    #[test]
    fn an_angle_beyond_a_million_degrees_is_named() {
        let err = parse(r#"{"beta2": 45, "lambda": 1e308}"#).unwrap_err();
        assert_eq!(
            err,
            LayoutFileError::AngleTooLarge {
                key: LayoutKey::Lambda,
                value: 1e308
            }
        );
        let text = err.to_string();
        assert!(
            text.starts_with("`lambda` = 1e308 is beyond ±1e6 degrees"),
            "{text}"
        );
        assert!(matches!(
            parse(r#"{"dbeta1": -1000000.5}"#),
            Err(LayoutFileError::AngleTooLarge {
                key: LayoutKey::Dbeta1,
                ..
            })
        ));
        // A million degrees is still an angle: 1e6 = 2777 turns + 280°.
        let layout = parse(r#"{"beta1": 1e6, "beta2": -1e6}"#).unwrap();
        assert!((layout.beta1.degrees() - 1e6).abs() < 1e-9);
    }
}
