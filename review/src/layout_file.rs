//! The layout file: a JSON object of the eight layout angles, in degrees (a missing key is
//! 0). `fluxgate` reads it; the lab opens and saves it.

use fluxgate_model::{Angle, Layout, LayoutError, LayoutKey};
use serde_json::{Map, Value};
use thiserror::Error;

use crate::json::describe;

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
    #[error("the value of `{key}` must be a number of degrees, found {found}")]
    NotANumber {
        /// The key.
        key: String,
        /// What it holds, described.
        found: String,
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
    let degrees = parse_degrees(text)?;
    Ok(layout_of(&degrees))
}

/// Parses and checks a layout file's text, giving the angles exactly as written: degrees in
/// [`LayoutKey::ALL`] order (a missing key is 0). For a program that keeps degrees (the lab's
/// sliders), so that a file read and written again is the same file.
///
/// ```
/// use fluxgate_review::layout_file;
/// let degrees = layout_file::parse_degrees(r#"{"beta1": 40, "lambda": -0.75}"#)?;
/// assert_eq!(degrees, [40.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.75, 0.0]);
/// assert_eq!(layout_file::parse_degrees(&layout_file::degrees_to_json(&degrees))?, degrees);
/// # Ok::<(), fluxgate_review::layout_file::LayoutFileError>(())
/// ```
///
/// # Errors
/// As [`parse`].
pub fn parse_degrees(text: &str) -> Result<[f64; 8], LayoutFileError> {
    let value: Value =
        serde_json::from_str(text).map_err(|e| LayoutFileError::NotJson(e.to_string()))?;
    let Value::Object(map) = value else {
        return Err(LayoutFileError::NotAnObject(describe(&value)));
    };
    let mut degrees = [0.0; 8];
    for (key, value) in &map {
        let layout_key: LayoutKey = key
            .parse()
            .map_err(|_| LayoutFileError::UnknownKey(key.clone()))?;
        degrees[layout_key as usize] =
            value.as_f64().ok_or_else(|| LayoutFileError::NotANumber {
                key: key.clone(),
                found: describe(value),
            })?;
    }
    layout_of(&degrees).check()?;
    Ok(degrees)
}

fn layout_of(degrees: &[f64; 8]) -> Layout {
    let mut layout = Layout::ORTHOGONAL;
    for key in LayoutKey::ALL {
        *layout.get_mut(key) = Angle::from_degrees(degrees[key as usize]);
    }
    layout
}

/// The layout as a layout file, every key, pretty-printed; [`parse`] reads it back to the same
/// layout.
#[must_use]
pub fn to_json(layout: &Layout) -> String {
    degrees_to_json(&LayoutKey::ALL.map(|key| layout.get(key).degrees()))
}

/// A layout file of these degrees ([`LayoutKey::ALL`] order), every key, pretty-printed, each
/// number in its shortest form that reads back exactly ([`parse_degrees`]).
#[must_use]
pub fn degrees_to_json(degrees: &[f64; 8]) -> String {
    let map: Map<String, Value> = LayoutKey::ALL
        .into_iter()
        .map(|key| (key.name().to_owned(), Value::from(degrees[key as usize])))
        .collect();
    serde_json::to_string_pretty(&Value::Object(map)).unwrap_or_default()
}

/// `beta1, beta2, …, epsilon`.
/// The layout keys, comma-separated, for the unknown-key message.
#[must_use]
pub fn key_list() -> String {
    LayoutKey::ALL.map(LayoutKey::name).join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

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
}
