//! The layout file: a JSON object of the eight layout angles, in degrees (a missing key is
//! 0). `fluxgate` reads it; the lab opens and saves it.

use fluxgate_model::{Angle, Layout, LayoutKey};
use serde_json::{Map, Value};

use crate::json::describe;

/// Parses and checks a layout file's text.
///
/// ```
/// use fluxgate_review::layout_file;
/// let layout = layout_file::parse(r#"{"beta1": 40, "dbeta1": 0.5}"#)?;
/// assert_eq!(layout_file::parse(&layout_file::to_json(&layout))?, layout);
/// # Ok::<(), String>(())
/// ```
///
/// # Errors
/// A message naming the problem: not JSON, not an object, an unknown key, a value that is
/// not a number (its key named), or a layout the model rejects ([`Layout::check`]).
pub fn parse(text: &str) -> Result<Layout, String> {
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
/// # Ok::<(), String>(())
/// ```
///
/// # Errors
/// As [`parse`].
pub fn parse_degrees(text: &str) -> Result<[f64; 8], String> {
    let value: Value = serde_json::from_str(text).map_err(|e| format!("not valid JSON: {e}"))?;
    let Value::Object(map) = value else {
        return Err(format!(
            "expected a JSON object such as {{\"beta1\": 30, \"beta2\": -30}}, found {}",
            describe(&value)
        ));
    };
    let mut degrees = [0.0; 8];
    for (key, value) in &map {
        let layout_key: LayoutKey = key
            .parse()
            .map_err(|_| format!("unknown key `{key}`; the keys are {}", key_list()))?;
        degrees[layout_key as usize] = value.as_f64().ok_or_else(|| {
            format!(
                "the value of `{key}` must be a number of degrees, found {}",
                describe(value)
            )
        })?;
    }
    layout_of(&degrees).check().map_err(|e| e.to_string())?;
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
fn key_list() -> String {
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
        let err = parse(r#"{"beta1": 10, "gamma": 3}"#).unwrap_err();
        assert!(err.contains("unknown key `gamma`"), "{err}");
        let err = parse(r#"{"beta2": "ten"}"#).unwrap_err();
        assert!(err.contains("`beta2`") && err.contains("a string"), "{err}");
        let err = parse(r#"{"beta2": null}"#).unwrap_err();
        assert!(err.contains("`beta2`") && err.contains("null"), "{err}");
        assert!(parse("[1, 2]").unwrap_err().contains("JSON object"));
        assert!(parse("{beta1: 1}").unwrap_err().contains("not valid JSON"));
        assert!(
            parse(r#"{"beta1": 90}"#)
                .unwrap_err()
                .contains("degenerate")
        );
    }
}
