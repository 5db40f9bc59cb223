//! The address (`#alpha=30&theta=60&…&analysis=map&tol_beta1=0.1`): the whole plain state of
//! the lab that a link shares, a reload restores ([`crate::persist`]) and `fluxgateLab.set()`
//! takes. One table of keys, read and written here and nowhere else.
//!
//! - The twelve angles and the eight believed ones (`cal_…`): [`Params`], every key always
//!   written, so a link opens exactly what its sender saw.
//! - The settings, written only where they differ from the defaults: the appearance
//!   (`theme`, `lecture`, `speak`), the analysis panel ([`AnalysisSettings::apply`]), the
//!   budget (`tol_<term>`, `budget_method`, `budget_samples`, `budget_seed`,
//!   `budget_theta=lo:hi`, `budget_dip=field|ν`) and the housing (`core_length`,
//!   `core_diameter`, millimetres), and the walk through the rotations (`walk=0..3`, absent or
//!   `off`: not walking), the tour's step (`tour=N`) and the place on Earth (`lat`, `lon`,
//!   `alt_km`, `date=YYYY-MM-DD`, `dip_from_place=1`).
//!
//! Every good pair is applied and every bad one reported by its key, leaving that setting as
//! it was; old links (angles only) open as they always did.

use std::fmt::Write as _;

use fluxgate_model::Method;
use fluxgate_review::Term;

use crate::appearance::Theme;
use crate::budget_job::BudgetSettings;
use crate::i18n::tx;
use crate::params::{Param, ParamError};
use crate::state::UiState;
use crate::state::housing::HousingSettings;
use crate::value::{number_in, switch};

/// The trials a budget may run, as the budget panel allows.
pub const SAMPLES: std::ops::RangeInclusive<u32> = 100..=1_000_000;
/// Core length, millimetres, as the housing panel allows.
pub const CORE_LENGTH: std::ops::RangeInclusive<f64> = 1.0..=200.0;
/// Core diameter, millimetres, as the housing panel allows.
pub const CORE_DIAMETER: std::ops::RangeInclusive<f64> = 0.1..=50.0;

/// The largest 1σ the budget panel takes for `term`: 10° for a layout angle, 0.1 of the
/// field for a noise or a bias, 0.1 for a scale.
#[must_use]
pub const fn max_sigma(term: Term) -> f64 {
    match term {
        Term::Layout(_) => 10.0,
        Term::NoiseG | Term::NoiseM | Term::Channel(_) => 0.1,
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

/// Applies one `key=value` pair.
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
    let bad = |expected: &'static str| ParamError::BadSetting {
        key: key.to_owned(),
        value: value.to_owned(),
        expected,
    };
    let value = value.trim();
    let result = match key {
        "theme" => Theme::from_name(value)
            .map(|t| state.appearance.theme = Some(t))
            .ok_or(tx("light or dark")),
        "lecture" => switch(value).map(|on| state.appearance.lecture = on),
        "speak" => switch(value).map(|on| state.appearance.speak = on),
        "lang" => crate::i18n::Lang::from_name(value)
            .map(|l| state.appearance.lang = Some(l))
            .ok_or(tx("en or ru")),
        "walk" if value == "off" => {
            state.walk = None;
            Ok(())
        }
        "walk" => number_in(
            value,
            &(0.0..=3.0),
            tx("off, or a position from 0 (R0) to 3 (Rb)"),
        )
        .map(|p| state.walk = Some(p)),
        "tour" if value == "off" => {
            state.tour_step = None;
            Ok(())
        }
        "tour" => value
            .parse::<usize>()
            .ok()
            .filter(|&n| n >= 1)
            .map(|n| state.tour_step = Some(n - 1))
            .ok_or(tx("off, or a step of the tour from 1")),
        "lat" => number_in(value, &(-90.0..=90.0), tx("a latitude from -90 to 90 (°)"))
            .map(|x| state.place.latitude = x),
        "lon" => number_in(
            value,
            &(-180.0..=360.0),
            tx("a longitude from -180 to 360 (°)"),
        )
        .map(|x| state.place.longitude = x),
        "alt_km" => number_in(
            value,
            &(-1.0..=850.0),
            tx("an altitude from -1 to 850 (km)"),
        )
        .map(|x| state.place.altitude_km = x),
        "date" => fluxgate_review::place::parse_date(value)
            .map(|d| state.place.date = d)
            .map_err(|_| tx("a date YYYY-MM-DD")),
        "dip_from_place" => switch(value).map(|on| state.place.dip_from_place = on),
        "core_length" => number_in(value, &CORE_LENGTH, tx("a length from 1 to 200 (mm)"))
            .map(|x| state.housing.length = x),
        "core_diameter" => number_in(value, &CORE_DIAMETER, tx("a diameter from 0.1 to 50 (mm)"))
            .map(|x| state.housing.diameter = x),
        _ => match budget_pair(&mut state.budget, key, value) {
            Some(result) => result,
            None => match state
                .analysis
                .apply(key, value)
                .or_else(|| state.calibration.apply(key, value))
            {
                Some(result) => result,
                None => return Err(ParamError::UnknownKey(key.to_owned())),
            },
        },
    };
    result.map_err(bad)
}

/// One of the budget's keys; `None`: not a budget key.
fn budget_pair(
    budget: &mut BudgetSettings,
    key: &str,
    value: &str,
) -> Option<Result<(), &'static str>> {
    if let Some(name) = key.strip_prefix("tol_") {
        let i = Term::ALL.iter().position(|t| t.name() == name)?;
        let expected = match Term::ALL[i] {
            Term::Layout(_) => tx("a 1σ from 0 to 10 (degrees)"),
            Term::Channel(key) if key.is_scale() => tx("a 1σ from 0 to 0.1 (a scale error)"),
            _ => tx("a 1σ from 0 to 0.1 (a fraction of the field)"),
        };
        let max = max_sigma(Term::ALL[i]);
        return Some(number_in(value, &(0.0..=max), expected).map(|x| budget.sigma[i] = x));
    }
    let result = match key {
        "budget_method" => Method::ALL
            .iter()
            .position(|m| m.name() == value)
            .map(|i| budget.method = u8::try_from(i).unwrap_or(3))
            .ok_or(tx("exact, paper, nominal or orthogonal")),
        "budget_samples" => value
            .parse::<u32>()
            .ok()
            .filter(|n| SAMPLES.contains(n))
            .map(|n| budget.samples = n)
            .ok_or(tx("a whole number of trials from 100 to 1000000")),
        "budget_seed" => value
            .parse::<u64>()
            .map(|s| budget.seed = s)
            .map_err(|_| tx("a whole number from 0 to 18446744073709551615")),
        "budget_theta" => value
            .split_once(':')
            .and_then(|(lo, hi)| Some((lo.trim().parse::<f64>().ok()?, hi.trim().parse().ok()?)))
            .filter(|&(lo, hi)| (0.0..=hi).contains(&lo) && hi <= 180.0)
            .map(|(lo, hi)| budget.theta = [lo, hi])
            .ok_or(tx("lo:hi, inclinations in degrees with 0 ≤ lo ≤ hi ≤ 180")),
        "budget_dip" if value == "field" => {
            budget.dip_from_field = true;
            Ok(())
        }
        "budget_dip" => number_in(
            value,
            &(-90.0..=90.0),
            tx("field, or a dip from -90 to 90 (°)"),
        )
        .map(|dip| {
            budget.dip_from_field = false;
            budget.dip = dip;
        }),
        _ => return None,
    };
    Some(result)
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
    let mut query = String::new();
    let appearance = &state.appearance;
    if let Some(theme) = appearance.theme {
        push(&mut query, "theme", theme.name());
    }
    if appearance.lecture {
        push(&mut query, "lecture", "1");
    }
    if appearance.speak {
        push(&mut query, "speak", "1");
    }
    if let Some(lang) = appearance.lang {
        push(&mut query, "lang", lang.name());
    }
    query.push_str(&state.analysis.to_query());
    let (budget, d) = (&state.budget, BudgetSettings::default());
    for (i, term) in Term::ALL.into_iter().enumerate() {
        if budget.sigma[i].to_bits() != d.sigma[i].to_bits() {
            push(&mut query, &format!("tol_{}", term.name()), budget.sigma[i]);
        }
    }
    if budget.method != d.method {
        push(&mut query, "budget_method", budget.method().name());
    }
    if budget.samples != d.samples {
        push(&mut query, "budget_samples", budget.samples);
    }
    if budget.seed != d.seed {
        push(&mut query, "budget_seed", budget.seed);
    }
    if budget.theta.map(f64::to_bits) != d.theta.map(f64::to_bits) {
        let [lo, hi] = budget.theta;
        push(&mut query, "budget_theta", format!("{lo}:{hi}"));
    }
    if !budget.dip_from_field {
        push(&mut query, "budget_dip", budget.dip);
    }
    if let Some(position) = state.walk {
        push(&mut query, "walk", position);
    }
    let (place, d) = (&state.place, crate::state::place::PlaceSettings::default());
    if place.latitude.to_bits() != d.latitude.to_bits() {
        push(&mut query, "lat", place.latitude);
    }
    if place.longitude.to_bits() != d.longitude.to_bits() {
        push(&mut query, "lon", place.longitude);
    }
    if place.altitude_km.to_bits() != d.altitude_km.to_bits() {
        push(&mut query, "alt_km", place.altitude_km);
    }
    if place.date != d.date {
        push(&mut query, "date", place.date_text());
    }
    if place.dip_from_place {
        push(&mut query, "dip_from_place", "1");
    }
    if let Some(step) = state.tour_step {
        push(&mut query, "tour", step + 1);
    }
    for (key, value) in state.calibration.to_pairs() {
        push(&mut query, key, value);
    }
    let (housing, d) = (&state.housing, HousingSettings::default());
    if housing.length.to_bits() != d.length.to_bits() {
        push(&mut query, "core_length", housing.length);
    }
    if housing.diameter.to_bits() != d.diameter.to_bits() {
        push(&mut query, "core_diameter", housing.diameter);
    }
    query
}

fn push(query: &mut String, key: &str, value: impl std::fmt::Display) {
    let _ = write!(query, "&{key}={value}");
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
        let before = state;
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
