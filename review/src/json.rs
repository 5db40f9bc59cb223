//! Small helpers for reading JSON files.

use serde_json::Value;

/// What a JSON value is, for a message (the value itself when short).
pub(crate) fn describe(value: &Value) -> String {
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
