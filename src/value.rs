//! How a setting's text becomes its value, one parser per kind, shared by every setting of
//! that kind (the address, `fluxgateLab.set()`, tour steps): an on/off switch, a number in a
//! range. A leaf: each returns what it expected, in English (marked for translation), for the
//! caller's message.

use crate::i18n::tx;

/// An on/off value: `1`, `true`, `on` or `0`, `false`, `off`.
///
/// # Errors
/// What it takes, in English.
pub fn switch(value: &str) -> Result<bool, &'static str> {
    match value {
        "1" | "true" | "on" => Ok(true),
        "0" | "false" | "off" => Ok(false),
        _ => Err(tx("1 or 0")),
    }
}

/// `value` as a number inside `range`.
///
/// # Errors
/// `expected`, when it is not one.
pub fn number_in(
    value: &str,
    range: &std::ops::RangeInclusive<f64>,
    expected: &'static str,
) -> Result<f64, &'static str> {
    value
        .parse::<f64>()
        .ok()
        .filter(|x| range.contains(x))
        .ok_or(expected)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_switch_takes_the_same_words() {
        for on in ["1", "true", "on"] {
            assert_eq!(switch(on), Ok(true), "{on}");
        }
        for off in ["0", "false", "off"] {
            assert_eq!(switch(off), Ok(false), "{off}");
        }
        assert_eq!(switch("yes"), Err("1 or 0"));
        assert_eq!(number_in("2.5", &(0.0..=3.0), "x"), Ok(2.5));
        assert_eq!(number_in("4", &(0.0..=3.0), "x"), Err("x"));
        assert_eq!(number_in("NaN", &(0.0..=3.0), "x"), Err("x"));
    }
}
