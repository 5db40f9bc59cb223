//! How a part of the state declares its address settings, each once, in one table: its key,
//! how its text is read (with its range and what it expects) and how it is written.
//! [`crate::address`] chains the parts' tables; the unknown-key message, the page's address
//! and `fluxgateLab.set()` all come from them.

use core::fmt;
use std::fmt::Write as _;

/// What a setting takes, in English, marked with [`crate::lang::tx`] (the message translates
/// it).
pub type Expected = &'static str;

/// One address setting of `S`, a part of the state.
pub enum Setting<S> {
    /// One key: `theme=light`.
    One {
        /// The key.
        key: &'static str,
        /// Applies a (trimmed) value, or says what the key takes; the part is unchanged then.
        apply: fn(&mut S, &str) -> Result<(), Expected>,
        /// The value to write, `None` where the part has the defaults' (the second argument).
        write: fn(&S, &S) -> Option<String>,
    },
    /// A family of keys, a prefix and a member's name: `tol_beta1`, named `tol_<term>`.
    Family {
        /// What every key of the family starts with (`tol_`).
        prefix: &'static str,
        /// What the rest names, for the message (`term`).
        member: &'static str,
        /// Applies a (trimmed) value to the member named; `None`: there is no such member.
        apply: fn(&mut S, &str, &str) -> Option<Result<(), Expected>>,
        /// Each member's name and value to write, where the part's differs from the defaults'.
        write: fn(&S, &S) -> Vec<(&'static str, String)>,
    },
}

impl<S> Setting<S> {
    /// A setting of one key.
    pub const fn one(
        key: &'static str,
        apply: fn(&mut S, &str) -> Result<(), Expected>,
        write: fn(&S, &S) -> Option<String>,
    ) -> Self {
        Self::One { key, apply, write }
    }

    /// Applies `key=value` to `part` if `key` is this setting's (`None` if not).
    ///
    /// # Errors
    /// `Some(Err(expected))`: the key is this setting's, the value is not one it takes.
    pub fn apply(&self, part: &mut S, key: &str, value: &str) -> Option<Result<(), Expected>> {
        match self {
            Self::One { key: k, apply, .. } => (*k == key).then(|| apply(part, value)),
            Self::Family { prefix, apply, .. } => apply(part, key.strip_prefix(prefix)?, value),
        }
    }

    /// Appends `&key=value` for what `part` has apart from `defaults`.
    pub fn write(&self, part: &S, defaults: &S, out: &mut String) {
        match self {
            Self::One { key, write, .. } => {
                if let Some(value) = write(part, defaults) {
                    let _ = write!(out, "&{key}={value}");
                }
            }
            Self::Family { prefix, write, .. } => {
                for (member, value) in write(part, defaults) {
                    let _ = write!(out, "&{prefix}{member}={value}");
                }
            }
        }
    }
}

/// How the unknown-key message names it: `theme`, `tol_<term>`.
impl<S> fmt::Display for Setting<S> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::One { key, .. } => f.write_str(key),
            Self::Family { prefix, member, .. } => write!(f, "{prefix}<{member}>"),
        }
    }
}

/// Applies `key=value` to `part` if one of `settings` has `key` (`None` if none has).
///
/// # Errors
/// `Some(Err(expected))`: the value is not one the key takes; `part` is unchanged.
pub fn apply<S>(
    settings: &[Setting<S>],
    part: &mut S,
    key: &str,
    value: &str,
) -> Option<Result<(), Expected>> {
    settings.iter().find_map(|s| s.apply(part, key, value))
}

/// Appends `&key=value` for each of `settings` where `part` differs from `defaults`, in the
/// table's order.
pub fn write<S>(settings: &[Setting<S>], part: &S, defaults: &S, out: &mut String) {
    for setting in settings {
        setting.write(part, defaults, out);
    }
}

/// A number's text where it differs from the default's (bit for bit: −0 is not 0).
#[must_use]
pub fn number_apart(value: f64, default: f64) -> Option<String> {
    (value.to_bits() != default.to_bits()).then(|| value.to_string())
}

/// A value's text where it differs from the default's.
#[must_use]
pub fn apart<T: PartialEq + Copy + fmt::Display>(value: T, default: T) -> Option<String> {
    (value != default).then(|| value.to_string())
}

/// A switch's text (`1` or `0`) where it differs from the default's.
#[must_use]
pub fn switch_apart(on: bool, default: bool) -> Option<String> {
    (on != default).then(|| if on { "1" } else { "0" }.to_owned())
}

/// A name's text where it differs from the default's (`name` gives each value's).
#[must_use]
pub fn name_apart<T: PartialEq + Copy>(
    value: T,
    default: T,
    name: fn(T) -> &'static str,
) -> Option<String> {
    (value != default).then(|| name(value).to_owned())
}
