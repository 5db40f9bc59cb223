//! The design review's candidates, as plain state: each a name, a drawing (the layout as
//! drawn, with its channel terms) and the Budget tab's tolerance when it was pinned, at most
//! [`MAX_CANDIDATES`], names unique; and the requirements they are judged by, each an optional
//! maximum. The address keys: `cand1` … `cand8` (`NAME~LAYOUT~TOLERANCE`, [`encode`]),
//! `req_<requirement>` (`req_p95_abs_alpha=0.5`, `off` for none) and `pin=NAME` (pins the
//! current drawing and tolerance; never written). Running their budgets and the report is the
//! Compare tab's.

use core::fmt;

use fluxgate_model::{ChannelKey, LayoutKey};
use fluxgate_review::Term;
use fluxgate_review::layout_file::LayoutValues;
pub use fluxgate_review::report::{MAX_CANDIDATES, REQUIREMENT_KEYS, Requirements};

use crate::lang::tx;
use crate::params::Params;

use super::UiState;
use super::budget::{BudgetSettings, max_sigma};
use super::setting::Setting;

/// The longest name a candidate takes, in characters.
pub const NAME_CHARS: usize = 40;

/// One pinned candidate.
#[derive(Clone, Debug, PartialEq)]
pub struct PinnedCandidate {
    /// Its name (trimmed, unique, without `=`).
    pub name: String,
    /// The drawing: the layout as drawn, with its channel terms.
    pub layout: LayoutValues,
    /// The Budget tab's 1σ per term when it was pinned, in [`Term::ALL`] order.
    pub sigma: [f64; Term::COUNT],
}

impl PinnedCandidate {
    /// Its tolerance.
    #[must_use]
    pub fn tolerance(&self) -> fluxgate_review::Tolerance {
        BudgetSettings {
            sigma: self.sigma,
            ..BudgetSettings::default()
        }
        .tolerance()
    }
}

/// The candidates and the requirements.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CandidateSettings {
    /// The candidates, in the order pinned.
    pub pinned: Vec<PinnedCandidate>,
    /// The requirements, each a maximum.
    pub requirements: Requirements,
}

/// Why a candidate cannot be pinned or renamed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum CandidateError {
    /// Already [`MAX_CANDIDATES`].
    Full,
    /// Another candidate has this name.
    SameName(String),
    /// No name (or only spaces).
    NoName,
    /// A name with `=` (the command line's `NAME=FILE`), a control character, or too long.
    BadName,
}

impl CandidateError {
    /// What is wrong, in English (a template for [`crate::lang::Lang::fill`] with the name).
    #[must_use]
    pub const fn template(&self) -> &'static str {
        match self {
            Self::Full => tx("at most 8 candidates: remove one first"),
            Self::SameName(_) => tx("another candidate is named `{}`: give this one its own"),
            Self::NoName => tx("a candidate needs a name"),
            Self::BadName => {
                tx("a name of at most 40 characters, without `=` or control characters")
            }
        }
    }
}

/// In English, for scripts.
impl fmt::Display for CandidateError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::SameName(name) => f.write_str(&self.template().replacen("{}", name, 1)),
            _ => f.write_str(self.template()),
        }
    }
}

impl CandidateSettings {
    /// `name` trimmed, if it is one a new candidate (or candidate `except`, renamed) can have.
    ///
    /// # Errors
    /// [`CandidateError`]: no name, a bad one, another candidate's.
    pub fn check_name(&self, name: &str, except: Option<usize>) -> Result<String, CandidateError> {
        let name = name.trim();
        if name.is_empty() {
            return Err(CandidateError::NoName);
        }
        if name.chars().count() > NAME_CHARS
            || name.contains('=')
            || name.contains(char::is_control)
        {
            return Err(CandidateError::BadName);
        }
        let taken = self
            .pinned
            .iter()
            .enumerate()
            .any(|(i, c)| Some(i) != except && c.name == name);
        if taken {
            return Err(CandidateError::SameName(name.to_owned()));
        }
        Ok(name.to_owned())
    }

    /// Pins the drawing and tolerance of `params` and `budget` as `name`; nothing changes on a
    /// problem.
    ///
    /// # Errors
    /// [`CandidateError`]: eight already, or the name.
    pub fn pin(
        &mut self,
        name: &str,
        params: &Params,
        budget: &BudgetSettings,
    ) -> Result<(), CandidateError> {
        if self.pinned.len() >= MAX_CANDIDATES {
            return Err(CandidateError::Full);
        }
        let name = self.check_name(name, None)?;
        self.pinned.push(PinnedCandidate {
            name,
            layout: drawing(params),
            sigma: budget.sigma,
        });
        Ok(())
    }

    /// Renames candidate `index`; nothing changes on a problem (or with no such candidate).
    ///
    /// # Errors
    /// [`CandidateError`] for the name.
    pub fn rename(&mut self, index: usize, name: &str) -> Result<(), CandidateError> {
        let name = self.check_name(name, Some(index))?;
        if let Some(c) = self.pinned.get_mut(index) {
            c.name = name;
        }
        Ok(())
    }

    /// Removes candidate `index` (nothing if there is none).
    pub fn remove(&mut self, index: usize) {
        if index < self.pinned.len() {
            self.pinned.remove(index);
        }
    }

    /// A name no candidate has: `A`, `B`, … (then `candidate 9`, …).
    #[must_use]
    pub fn free_name(&self) -> String {
        ('A'..='Z')
            .map(String::from)
            // Nine of these for eight candidates: one is free.
            .chain((1..=MAX_CANDIDATES + 1).map(|n| format!("candidate {n}")))
            .find(|n| self.pinned.iter().all(|c| c.name != *n))
            .unwrap_or_default()
    }
}

/// The drawing the Budget tab runs: the believed layout when it is set apart, else the built.
#[must_use]
pub fn drawing(params: &Params) -> LayoutValues {
    params.believed.unwrap_or(params.built)
}

/// Makes `candidate` the current drawing (where [`drawing`] reads it) and its tolerance the
/// Budget tab's.
///
/// # Errors
/// A value outside its slider's range (which a pinned candidate does not have); nothing
/// changes then.
pub fn reopen(
    candidate: &PinnedCandidate,
    params: &mut Params,
    budget: &mut BudgetSettings,
) -> Result<(), crate::params::ParamError> {
    params.set_layout(params.believed.is_some(), &candidate.layout)?;
    budget.sigma = candidate.sigma;
    Ok(())
}

/// The address settings of the candidates, over the whole state (`pin` reads the drawing and
/// the tolerance): `req_<requirement>`, `cand<n>`, `pin`.
pub const SETTINGS: &[Setting<UiState>] = &[
    Setting::Family {
        prefix: "req_",
        member: "requirement",
        apply: |s, name, v| {
            let slot = s.candidates.requirements.slot(name)?;
            if v == "off" {
                *slot = None;
                return Some(Ok(()));
            }
            let limit = v.parse::<f64>().ok().filter(|x| x.is_finite() && *x > 0.0);
            Some(
                limit
                    .map(|x| *slot = Some(x))
                    .ok_or(tx("off, or a positive number (a maximum)")),
            )
        },
        write: |s, d| {
            let (r, d) = (s.candidates.requirements, d.candidates.requirements);
            REQUIREMENT_KEYS
                .into_iter()
                .filter(|k| r.get(k).map(f64::to_bits) != d.get(k).map(f64::to_bits))
                .map(|k| {
                    (
                        k,
                        r.get(k).map_or_else(|| "off".to_owned(), |x| x.to_string()),
                    )
                })
                .collect()
        },
    },
    Setting::Family {
        prefix: "cand",
        member: "n",
        apply: |s, n, v| {
            let n = n
                .parse::<usize>()
                .ok()
                .filter(|n| (1..=MAX_CANDIDATES).contains(n))?;
            Some(apply_candidate(&mut s.candidates, n - 1, v))
        },
        write: |s, _| {
            const NUMBERS: [&str; MAX_CANDIDATES] = ["1", "2", "3", "4", "5", "6", "7", "8"];
            NUMBERS
                .into_iter()
                .zip(&s.candidates.pinned)
                .map(|(n, c)| (n, encode(c)))
                .collect()
        },
    },
    Setting::one(
        "pin",
        |s, v| {
            let name = decode_name(v).ok_or(tx("a candidate's name"))?;
            let (params, budget) = (s.params, s.budget);
            s.candidates
                .pin(&name, &params, &budget)
                .map_err(|e| match e {
                    CandidateError::Full => tx("a name, with fewer than 8 candidates pinned"),
                    _ => tx("a name no other candidate has, without `=`"),
                })
        },
        |_, _| None,
    ),
];

/// `cand<n+1>=value`: candidate `n` replaced, one more after the last, or (`off`) removed.
fn apply_candidate(
    settings: &mut CandidateSettings,
    n: usize,
    value: &str,
) -> Result<(), &'static str> {
    if value == "off" {
        settings.remove(n);
        return Ok(());
    }
    if n > settings.pinned.len() {
        return Err(tx("candidates numbered in order from 1"));
    }
    let mut candidate = decode(value).ok_or(tx(
        "NAME~LAYOUT~TOLERANCE: a name, the layout's 20 values and the 22 1σ, comma-separated",
    ))?;
    candidate.name = settings
        .check_name(&candidate.name, Some(n))
        .map_err(|_| tx("a name no other candidate has, without `=`"))?;
    if n == settings.pinned.len() {
        settings.pinned.push(candidate);
    } else {
        settings.pinned[n] = candidate;
    }
    Ok(())
}

/// A candidate in the address: `NAME~LAYOUT~TOLERANCE`. The name is percent-encoded (all but
/// letters, digits, `-`, `_` and `.`); the layout is its 8 angles then its 12 channel terms
/// ([`ChannelKey::ALL`]), the tolerance its 22 1σ ([`Term::ALL`]), each comma-separated in its
/// shortest exact form, left empty where ideal (0, a scale's 1) and the empty tail dropped:
/// `A~35,35,1,-0.5~0.1,0.1,,,0.2`.
#[must_use]
pub fn encode(candidate: &PinnedCandidate) -> String {
    let ideal = LayoutValues::angles([0.0; LayoutKey::ALL.len()]);
    let layout: Vec<(f64, f64)> = LayoutKey::ALL
        .iter()
        .map(|&k| (candidate.layout.get(k), ideal.get(k)))
        .chain(
            ChannelKey::ALL
                .iter()
                .map(|&k| (candidate.layout.channel(k), ideal.channel(k))),
        )
        .collect();
    let sigma: Vec<(f64, f64)> = candidate.sigma.iter().map(|&s| (s, 0.0)).collect();
    format!(
        "{}~{}~{}",
        encode_name(&candidate.name),
        list(&layout),
        list(&sigma)
    )
}

/// Values beside their ideal, comma-separated, the ideal ones empty, the empty tail dropped.
fn list(values: &[(f64, f64)]) -> String {
    let mut items: Vec<String> = values
        .iter()
        .map(|&(v, ideal)| {
            if v.to_bits() == ideal.to_bits() {
                String::new()
            } else {
                v.to_string()
            }
        })
        .collect();
    while items.last().is_some_and(String::is_empty) {
        items.pop();
    }
    items.join(",")
}

/// Reads [`encode`]'s text, every value checked against its slider's range; `None` if it is
/// not one.
#[must_use]
pub fn decode(text: &str) -> Option<PinnedCandidate> {
    let mut parts = text.split('~');
    let (name, layout, sigma) = (parts.next()?, parts.next()?, parts.next()?);
    if parts.next().is_some() {
        return None;
    }
    let mut values = LayoutValues::angles([0.0; LayoutKey::ALL.len()]);
    let ideal = values;
    let n_layout = LayoutKey::ALL.len() + ChannelKey::ALL.len();
    let layout = numbers(layout, n_layout)?;
    for (i, v) in layout.into_iter().enumerate() {
        match (i.checked_sub(LayoutKey::ALL.len()), v) {
            (None, Some(v)) => *values.get_mut(LayoutKey::ALL[i]) = v,
            (Some(c), v) => {
                let key = ChannelKey::ALL[c];
                *values.channel_mut(key) = v.unwrap_or(ideal.channel(key));
            }
            (None, None) => {}
        }
    }
    Params::default().set_layout(false, &values).ok()?;
    let mut out = [0.0; Term::COUNT];
    for (i, v) in numbers(sigma, Term::COUNT)?.into_iter().enumerate() {
        let v = v.unwrap_or(0.0);
        if !(0.0..=max_sigma(Term::ALL[i])).contains(&v) {
            return None;
        }
        out[i] = v;
    }
    Some(PinnedCandidate {
        name: decode_name(name)?,
        layout: values,
        sigma: out,
    })
}

/// Up to `n` comma-separated numbers (empty ones `None`), padded to `n` with `None`.
fn numbers(text: &str, n: usize) -> Option<Vec<Option<f64>>> {
    let mut out: Vec<Option<f64>> = if text.is_empty() {
        Vec::new()
    } else {
        text.split(',')
            .map(|t| match t.trim() {
                "" => Some(None),
                t => t.parse::<f64>().ok().filter(|v| v.is_finite()).map(Some),
            })
            .collect::<Option<_>>()?
    };
    if out.len() > n {
        return None;
    }
    out.resize(n, None);
    Some(out)
}

/// `name` with every byte but letters, digits, `-`, `_` and `.` as `%XX`.
#[must_use]
pub fn encode_name(name: &str) -> String {
    use std::fmt::Write as _;
    let mut out = String::with_capacity(name.len());
    for b in name.bytes() {
        if b.is_ascii_alphanumeric() || b"-_.".contains(&b) {
            out.push(char::from(b));
        } else {
            let _ = write!(out, "%{b:02X}");
        }
    }
    out
}

/// [`encode_name`] undone (any `%XX` decoded, the rest as it is); `None` for a bad escape or
/// bytes that are not UTF-8.
#[must_use]
pub fn decode_name(text: &str) -> Option<String> {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = std::str::from_utf8(bytes.get(i + 1..i + 3)?).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

#[cfg(test)]
#[path = "candidates_tests.rs"]
mod tests;
