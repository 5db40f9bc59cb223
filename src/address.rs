//! The address (`#alpha=30&theta=60&…&analysis=map&tol_beta1=0.1`): the whole plain state of
//! the lab that a link shares, a reload restores ([`crate::persist`]) and `fluxgateLab.set()`
//! takes. This module only chains the parts: each part of the state declares its own keys,
//! how each is read and how it is written ([`crate::state::setting`]).
//!
//! - The twelve angles and the eight believed ones (`cal_…`): [`Params`](crate::params::Params),
//!   every key always written, so a link opens exactly what its sender saw.
//! - The settings, written only where they differ from the defaults, part by part in
//!   [`PARTS`]' order: the appearance (`theme`, `lecture`, `speak`, `lang`), the analysis
//!   panel, the budget (`tol_<term>`, `budget_method`, `budget_samples`, `budget_seed`,
//!   `budget_theta=lo:hi`, `budget_dip=field|ν`), the housing (`core_length`,
//!   `core_diameter`, millimetres), the walk through the rotations (`walk=0..3`, absent or
//!   `off`: not walking), the tour's step (`tour=N`), the place on Earth (`lat`, `lon`,
//!   `alt_km`, `date=YYYY-MM-DD`, `dip_from_place=1`), the calibration tab (`calib_…`) and
//!   the design review's candidates (`req_<requirement>`, `cand1` … `cand8`, `pin=NAME`:
//!   [`crate::state::candidates`]).
//!
//! Every good pair is applied and every bad one reported by its key, leaving that setting as
//! it was; old links (angles only) open as they always did.

use core::fmt;

use crate::params::{Param, ParamError};
use crate::state::analysis::AnalysisSettings;
use crate::state::appearance::Appearance;
use crate::state::budget::BudgetSettings;
use crate::state::calibration::CalibrationSettings;
use crate::state::candidates;
use crate::state::housing::HousingSettings;
use crate::state::live::LiveSettings;
use crate::state::place::PlaceSettings;
use crate::state::setting::{self, Expected};
use crate::state::{TOUR, UiState, WALK};

pub use crate::state::budget::{SAMPLES, max_sigma};
pub use crate::state::housing::{CORE_DIAMETER, CORE_LENGTH};

/// A part of the state the address carries, reached from the whole state: its table of
/// settings applied, written and named.
pub struct Part {
    apply: fn(&mut UiState, &str, &str) -> Option<Result<(), Expected>>,
    write: fn(&UiState, &UiState, &mut String),
    names: fn() -> Vec<String>,
}

/// The part of `UiState::$field` whose settings are `$settings`.
macro_rules! part {
    ($field:ident, $settings:expr) => {
        Part {
            apply: |state, key, value| setting::apply($settings, &mut state.$field, key, value),
            write: |state, defaults, out| {
                setting::write($settings, &state.$field, &defaults.$field, out);
            },
            names: || $settings.iter().map(ToString::to_string).collect(),
        }
    };
}

/// The parts, in the order the unknown-key message names their keys and the address writes
/// them.
pub const PARTS: [Part; 10] = [
    part!(appearance, Appearance::SETTINGS),
    part!(analysis, AnalysisSettings::SETTINGS),
    part!(budget, BudgetSettings::SETTINGS),
    part!(housing, HousingSettings::SETTINGS),
    part!(walk, WALK),
    part!(tour_step, TOUR),
    part!(place, PlaceSettings::SETTINGS),
    part!(calibration, CalibrationSettings::SETTINGS),
    part!(live, LiveSettings::SETTINGS),
    // Over the whole state: `pin` reads the drawing and the Budget tab's tolerance.
    Part {
        apply: |state, key, value| setting::apply(candidates::SETTINGS, state, key, value),
        write: |state, defaults, out| setting::write(candidates::SETTINGS, state, defaults, out),
        names: || {
            candidates::SETTINGS
                .iter()
                .map(ToString::to_string)
                .collect()
        },
    },
];

/// Every key of the address that is not an angle, as the message about an unknown key names
/// them (`theme, lecture, …, tol_<term>, …`): the parts' own, in [`PARTS`]' order.
pub const SETTING_KEYS: SettingKeys = SettingKeys;

/// [`SETTING_KEYS`]: shown, it lists the keys.
#[derive(Clone, Copy, Debug)]
pub struct SettingKeys;

impl fmt::Display for SettingKeys {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let names: Vec<String> = PARTS.iter().flat_map(|part| (part.names)()).collect();
        f.write_str(&names.join(", "))
    }
}

/// The problem, in English (the UI's language: [`crate::messages`]).
impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::UnknownKey(key) => write!(
                f,
                "unknown key `{key}` (expected one of {}, cal_…, {SETTING_KEYS})",
                Param::ALL.map(Param::key).join(", ")
            ),
            Self::BadSetting {
                key,
                value,
                expected,
            } => write!(f, "`{key}`: `{value}` is not {expected}"),
            Self::NotANumber { param, value } if param.is_channel() => {
                write!(f, "`{param}`: `{value}` is not a number")
            }
            Self::NotANumber { param, value } => {
                write!(f, "`{param}`: `{value}` is not a number of degrees")
            }
            // 1e308 as 1e308, not its 309 digits.
            Self::OutOfRange { param, value } => write!(
                f,
                "`{param}` = {}{unit} is outside its range {}{unit}",
                fluxgate_review::shown::number(*value),
                param.range(),
                unit = param.unit()
            ),
        }
    }
}

/// Applies every pair of `query` (a leading `#` is optional) to `state`; returns the
/// problems, one per bad pair.
pub fn apply(state: &mut UiState, query: &str) -> Vec<ParamError> {
    let query = query.strip_prefix('#').unwrap_or(query);
    query
        .split('&')
        .filter(|p| !p.is_empty())
        .filter_map(|pair| {
            let (key, value) = pair.split_once('=').unwrap_or((pair, ""));
            apply_pair(state, key, value).err()
        })
        .collect()
}

/// Applies one `key=value` pair: an angle, or the setting of the part that has `key`.
///
/// # Errors
/// [`ParamError::UnknownKey`], or the angle's or the setting's problem; `state` is unchanged.
pub fn apply_pair(state: &mut UiState, key: &str, value: &str) -> Result<(), ParamError> {
    if let Some(param) = Param::from_key(key) {
        let number = value
            .trim()
            .parse::<f64>()
            .map_err(|_| ParamError::NotANumber {
                param,
                value: value.to_owned(),
            })?;
        return state.params.set(param, number);
    }
    let trimmed = value.trim();
    match PARTS
        .iter()
        .find_map(|part| (part.apply)(state, key, trimmed))
    {
        None => Err(ParamError::UnknownKey(key.to_owned())),
        Some(result) => result.map_err(|expected| ParamError::BadSetting {
            key: key.to_owned(),
            value: value.to_owned(),
            expected,
        }),
    }
}

/// The whole address of `state`, without the `#`: every angle, then each setting that
/// differs from its default.
#[must_use]
pub fn to_query(state: &UiState) -> String {
    let mut query = state.params.to_query();
    query.push_str(&settings_query(state));
    query
}

/// The settings' pairs that differ from the defaults, each starting with `&`.
#[must_use]
pub fn settings_query(state: &UiState) -> String {
    let defaults = UiState::default();
    let mut query = String::new();
    for part in &PARTS {
        (part.write)(state, &defaults, &mut query);
    }
    query
}

#[cfg(test)]
#[allow(clippy::float_cmp)] // the values are exact: parsed from the decimals written
mod tests {
    use super::*;

    #[test]
    fn every_switch_takes_the_same_words() {
        for (key, read) in [
            (
                "map_log",
                (|s: &UiState| s.analysis.map_log) as fn(&UiState) -> bool,
            ),
            ("printed", |s| s.analysis.printed),
            ("equations", |s| s.analysis.equations_open),
            ("lecture", |s| s.appearance.lecture),
            ("calib_fit_dip", |s| s.calibration.fit_dip),
        ] {
            for (word, on) in [("true", true), ("off", false), ("on", true), ("0", false)] {
                let mut state = UiState::default();
                assert!(
                    apply(&mut state, &format!("{key}={word}")).is_empty(),
                    "{key}={word}"
                );
                assert_eq!(read(&state), on, "{key}={word}");
            }
            let mut state = UiState::default();
            assert_eq!(
                apply(&mut state, &format!("{key}=yes")).len(),
                1,
                "{key}=yes refused"
            );
        }
    }

    #[test]
    fn every_setting_round_trips() {
        let mut state = UiState::default();
        let query = "#alpha=12&theme=light&lecture=1&analysis=budget&tol_beta1=0.25\
                     &tol_noise_m=0.002&budget_method=paper&budget_samples=2000\
                     &budget_seed=18446744073709551615&budget_theta=10:80&budget_dip=-45.5\
                     &core_length=40&core_diameter=2.5";
        assert_eq!(apply(&mut state, query), vec![]);
        assert_eq!(state.budget.sigma[0], 0.25);
        assert_eq!(state.budget.sigma[9], 0.002);
        assert_eq!(state.budget.method().name(), "paper");
        assert_eq!(state.budget.samples, 2000);
        assert_eq!(state.budget.seed, u64::MAX);
        assert_eq!(state.budget.theta, [10.0, 80.0]);
        assert!(!state.budget.dip_from_field);
        assert_eq!(state.budget.dip, -45.5);
        assert_eq!(state.housing.length, 40.0);
        assert_eq!(state.housing.diameter, 2.5);
        let mut again = UiState::default();
        assert_eq!(apply(&mut again, &to_query(&state)), vec![]);
        assert_eq!(again, state);
        assert_eq!(settings_query(&UiState::default()), "");
    }

    #[test]
    fn a_bad_setting_is_named_and_changes_nothing() {
        let mut state = UiState::default();
        let before = state.clone();
        let errors = apply(
            &mut state,
            "tol_beta1=-1&tol_noise_g=0.5&tol_gamma=1&budget_samples=10&budget_seed=-3\
             &budget_theta=90:10&budget_dip=north&core_length=0&core_diameter=NaN&budget_method=best",
        );
        let keys: Vec<String> = errors
            .iter()
            .map(|e| match e {
                ParamError::BadSetting { key, .. } | ParamError::UnknownKey(key) => key.clone(),
                other => panic!("{other}"),
            })
            .collect();
        assert_eq!(
            keys,
            [
                "tol_beta1",
                "tol_noise_g",
                "tol_gamma",
                "budget_samples",
                "budget_seed",
                "budget_theta",
                "budget_dip",
                "core_length",
                "core_diameter",
                "budget_method"
            ]
        );
        assert_eq!(state, before);
        assert!(
            errors[5].to_string().contains("0 ≤ lo ≤ hi ≤ 180"),
            "{}",
            errors[5]
        );
    }
}

#[cfg(test)]
mod declared {
    use super::*;

    #[test]
    fn the_unknown_key_message_names_every_setting() {
        assert_eq!(
            SETTING_KEYS.to_string(),
            "theme, lecture, speak, lang, analysis, map_method, map_log, sweep_axis, \
             sweep_quantity, sweep_methods, eq_method, printed, equations, tol_<term>, budget_method, budget_samples, \
             budget_seed, budget_theta, budget_dip, core_length, core_diameter, walk, tour, \
             lat, lon, alt_km, date, dip_from_place, calib_mode, calib_plan, calib_stations, \
             calib_fit, calib_fit_dip, calib_noise, calib_seed, live, live_baud, live_rate, live_noise, live_motion, live_window, req_<requirement>, cand<n>, pin"
        );
    }

    #[test]
    fn every_declared_setting_is_written_in_the_declared_order_and_reads_back() {
        let query = "&theme=light&lecture=1&speak=1&lang=ru&analysis=map&map_method=exact\
                     &map_log=1&sweep_axis=phi&sweep_quantity=dip&eq_method=paper&printed=1\
                     &equations=1&tol_beta1=0.3&budget_method=paper&budget_samples=2000&budget_seed=9\
                     &budget_theta=10:80&budget_dip=-45&core_length=40&core_diameter=2.5\
                     &walk=1.5&tour=2&lat=10&lon=20&alt_km=1&date=2027-02-03&dip_from_place=1\
                     &calib_mode=field&calib_plan=classic12&calib_stations=200&calib_fit=all\
                     &calib_fit_dip=1&calib_noise=0.001&calib_seed=5";
        let mut state = UiState::default();
        assert_eq!(apply(&mut state, query), vec![]);
        assert_eq!(settings_query(&state), query);
        // Back to the defaults by the same keys: nothing is written.
        let defaults = "theme=dark&lang=en&lecture=0&analysis=readouts&walk=off&tour=off\
                        &budget_dip=field&calib_mode=stand";
        let mut state = UiState::default();
        assert_eq!(apply(&mut state, defaults), vec![]);
        assert_eq!(settings_query(&state), "&theme=dark&lang=en");
        assert_eq!(
            apply(&mut state, "tol_bogus=1")[0],
            ParamError::UnknownKey("tol_bogus".to_owned())
        );
    }
}
