//! How a setting's text becomes its value, one parser per kind, shared by every setting of
//! that kind (the address, `fluxgateLab.set()`, tour steps): an on/off switch, a number or a
//! whole number in a range, one of a list of names. A leaf: each returns what it expected,
//! in English (marked for translation), for the caller's message.

use crate::lang::tx;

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

/// `value` as a whole number (`u32`, `u64`, `usize`…) inside `range`.
///
/// # Errors
/// `expected`, when it is not one.
pub fn whole_in<T: std::str::FromStr + PartialOrd>(
    value: &str,
    range: &std::ops::RangeInclusive<T>,
    expected: &'static str,
) -> Result<T, &'static str> {
    value
        .parse::<T>()
        .ok()
        .filter(|n| range.contains(n))
        .ok_or(expected)
}

/// The one of `all` whose `name` is `value`.
///
/// # Errors
/// `expected`, when none is.
pub fn named<T: Copy>(
    value: &str,
    all: &[T],
    name: fn(T) -> &'static str,
    expected: &'static str,
) -> Result<T, &'static str> {
    all.iter()
        .copied()
        .find(|&t| name(t) == value)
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

    #[test]
    fn whole_numbers_and_names() {
        assert_eq!(whole_in("200", &(10_usize..=500), "n"), Ok(200));
        assert_eq!(whole_in("5", &(10_usize..=500), "n"), Err("n"));
        assert_eq!(whole_in("-3", &(0_u64..=u64::MAX), "n"), Err("n"));
        assert_eq!(whole_in("2.5", &(0_u32..=9), "n"), Err("n"));
        let name = |b: bool| if b { "yes" } else { "no" };
        assert_eq!(named("no", &[true, false], name, "yes or no"), Ok(false));
        assert_eq!(
            named("maybe", &[true, false], name, "yes or no"),
            Err("yes or no")
        );
    }
}
