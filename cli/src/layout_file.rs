//! The layout file: a JSON object of the eight layout angles, in degrees.

use std::path::Path;

use fluxgate_model::{Angle, Layout, LayoutKey};
use serde_json::Value;

/// Reads and checks the layout in `path`.
///
/// # Errors
/// A message naming the file and the problem: unreadable, not JSON, not an object, an unknown
/// key, a value that is not a number, or a layout the model rejects ([`Layout::check`]).
pub fn read(path: &Path) -> Result<Layout, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("cannot read the layout file {}: {e}", path.display()))?;
    parse(&text).map_err(|e| format!("layout file {}: {e}", path.display()))
}

/// Parses and checks a layout file's text.
///
/// # Errors
/// As [`read`], without the file name.
pub fn parse(text: &str) -> Result<Layout, String> {
    let value: Value = serde_json::from_str(text).map_err(|e| format!("not valid JSON: {e}"))?;
    let Value::Object(map) = value else {
        return Err(format!(
            "expected a JSON object such as {{\"beta1\": 30, \"beta2\": -30}}, found {}",
            kind(&value)
        ));
    };
    let mut layout = Layout::ORTHOGONAL;
    for (key, value) in &map {
        let layout_key: LayoutKey = key
            .parse()
            .map_err(|_| format!("unknown key `{key}`; the keys are {}", key_list()))?;
        let degrees = value.as_f64().ok_or_else(|| {
            format!(
                "the value of `{key}` must be a number of degrees, found {}",
                kind(value)
            )
        })?;
        *layout.get_mut(layout_key) = Angle::from_degrees(degrees);
    }
    layout.check().map_err(|e| e.to_string())?;
    Ok(layout)
}

/// `beta1, beta2, …, epsilon`.
fn key_list() -> String {
    LayoutKey::ALL.map(LayoutKey::name).join(", ")
}

/// What a JSON value is, for a message (the value itself when short).
fn kind(value: &Value) -> String {
    let what = match value {
        Value::Null => return "null".into(),
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    };
    let shown = value.to_string();
    if shown.chars().count() <= 40 {
        format!("{what}, {shown}")
    } else {
        what.into()
    }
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
