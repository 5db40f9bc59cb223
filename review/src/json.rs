//! Small helpers for reading JSON files.

use core::fmt;

use serde::de::{self, Deserialize, Deserializer, MapAccess, Visitor};
use serde_json::Value;

use crate::shown;

/// A JSON file's text read as an object.
pub(crate) enum Read {
    /// Not JSON, or a key given twice (the message, with the parser's line and column).
    NotJson(String),
    /// JSON, but not an object (what it is, described).
    NotAnObject(String),
    /// The object's entries, in the file's order, each key once.
    Entries(Vec<(String, Value)>),
}

/// Reads `text` as a JSON object: a UTF-8 byte-order mark before it is skipped (as editors on
/// Windows write it, and as the CSV readers skip it), a key given twice is refused by name
/// (JSON parsers differ on which value wins).
pub(crate) fn object(text: &str) -> Read {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let value: Value = match serde_json::from_str(text) {
        Ok(value) => value,
        Err(e) => return Read::NotJson(e.to_string()),
    };
    if !value.is_object() {
        return Read::NotAnObject(describe(&value));
    }
    match serde_json::from_str::<Entries>(text) {
        Ok(Entries(entries)) => Read::Entries(entries),
        Err(e) => Read::NotJson(e.to_string()),
    }
}

/// An object's entries as written; a repeated key is an error.
struct Entries(Vec<(String, Value)>);

impl<'de> Deserialize<'de> for Entries {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_map(EntriesVisitor)
    }
}

struct EntriesVisitor;

impl<'de> Visitor<'de> for EntriesVisitor {
    type Value = Entries;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a JSON object")
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Entries, A::Error> {
        let mut entries: Vec<(String, Value)> = Vec::new();
        while let Some((key, value)) = map.next_entry::<String, Value>()? {
            if entries.iter().any(|(k, _)| *k == key) {
                return Err(de::Error::custom(format!(
                    "the key `{}` is given twice (each key once: which value was meant?)",
                    shown::text(&key)
                )));
            }
            entries.push((key, value));
        }
        Ok(Entries(entries))
    }
}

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
