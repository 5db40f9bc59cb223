//! The candidates' rules and their address: pinned, renamed, removed, re-opened, refused with
//! the state intact, and every candidate read back exactly from its link.

#![allow(clippy::float_cmp)] // the values are exact: parsed from the decimals written

use fluxgate_model::{ChannelKey, LayoutKey};

use super::*;
use crate::address::{apply, to_query};
use crate::params::ParamError;

fn state_with(names: &[&str]) -> UiState {
    let mut state = UiState::default();
    for name in names {
        let (params, budget) = (state.params, state.budget);
        state.candidates.pin(name, &params, &budget).unwrap();
    }
    state
}

#[test]
fn pin_rename_remove_and_reopen() {
    let mut state = state_with(&["orthogonal 48"]);
    state.params.built = LayoutValues::angles([45.0, -45.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    *state.params.built.channel_mut(ChannelKey::BiasX) = 0.004;
    state.budget.sigma[0] = 0.3;
    let (params, budget) = (state.params, state.budget);
    let c = &mut state.candidates;
    c.pin("  45 in 25  ", &params, &budget).unwrap();
    assert_eq!(c.pinned[1].name, "45 in 25", "trimmed");
    assert_eq!(
        c.pinned[1].layout, params.built,
        "the drawing, channels and all"
    );
    assert_eq!(c.pinned[1].sigma[0], 0.3);
    assert_eq!(c.pinned[1].tolerance().sigma(Term::ALL[0]), 0.3);

    assert_eq!(
        c.rename(1, "orthogonal 48"),
        Err(CandidateError::SameName("orthogonal 48".into()))
    );
    c.rename(1, "45° in 25 mm").unwrap();
    c.rename(1, "45° in 25 mm").unwrap(); // its own name again is no clash
    assert_eq!(c.pinned[1].name, "45° in 25 mm");

    // Re-opened: the current drawing and the Budget tab's tolerance are the candidate's.
    let mut fresh = UiState::default();
    reopen(&c.pinned[1], &mut fresh.params, &mut fresh.budget).unwrap();
    assert_eq!(drawing(&fresh.params), c.pinned[1].layout);
    assert_eq!(fresh.budget.sigma, c.pinned[1].sigma);
    // With a believed layout set apart, that is the drawing re-opened (the budget's layout).
    fresh.params.believed = Some(LayoutValues::angles([0.0; 8]));
    reopen(&c.pinned[0], &mut fresh.params, &mut fresh.budget).unwrap();
    assert_eq!(fresh.params.believed, Some(c.pinned[0].layout));
    assert_eq!(fresh.params.built, c.pinned[1].layout, "the built one kept");

    c.remove(0);
    c.remove(7); // none such: nothing
    assert_eq!(c.pinned.len(), 1);
    assert_eq!(c.pinned[0].name, "45° in 25 mm");
}

#[test]
fn bad_names_and_a_ninth_candidate_are_refused_and_change_nothing() {
    let mut state = state_with(&["A", "B"]);
    let (params, budget) = (state.params, state.budget);
    let before = state.candidates.clone();
    let c = &mut state.candidates;
    for (name, why) in [
        ("A", CandidateError::SameName("A".into())),
        (" A ", CandidateError::SameName("A".into())),
        ("   ", CandidateError::NoName),
        ("a=b", CandidateError::BadName),
        ("tab\there", CandidateError::BadName),
        (&"x".repeat(41), CandidateError::BadName),
    ] {
        assert_eq!(c.pin(name, &params, &budget), Err(why.clone()), "{name:?}");
        assert_eq!(
            c.rename(0, name).is_err(),
            why != CandidateError::SameName("A".into())
        );
        assert_eq!(*c, before, "{name:?}");
    }
    assert_eq!(
        CandidateError::SameName("A".into()).to_string(),
        "another candidate is named `A`: give this one its own"
    );
    assert_eq!(c.free_name(), "C");
    for _ in 2..MAX_CANDIDATES {
        let name = c.free_name();
        c.pin(&name, &params, &budget).unwrap();
    }
    let full = c.clone();
    assert_eq!(c.pin("I", &params, &budget), Err(CandidateError::Full));
    assert_eq!(*c, full);
}

#[test]
fn candidates_and_requirements_round_trip_through_the_address() {
    let mut state = state_with(&["orthogonal", "35° in 30 mm", "Вариант & co, 'x'~%"]);
    let c = &mut state.candidates;
    c.pinned[0].layout = LayoutValues::angles([0.0; 8]);
    c.pinned[1].layout.degrees[2] = -0.1 - 0.2;
    *c.pinned[1].layout.channel_mut(ChannelKey::GscaleZ) = 0.999;
    *c.pinned[1].layout.channel_mut(ChannelKey::BiasY) = -0.0;
    c.pinned[2].sigma = [0.0; Term::COUNT];
    c.pinned[2].sigma[Term::COUNT - 1] = 1.0 / 3.0 / 10.0;
    c.requirements.p95_abs_alpha = Some(0.5);
    c.requirements.bore_mm = Some(30.0);
    let query = to_query(&state);
    assert!(
        query.contains("&req_p95_abs_alpha=0.5&req_bore_mm=30&cand1=orthogonal~~"),
        "{query}"
    );
    assert!(
        query.contains(
            "&cand3=%D0%92%D0%B0%D1%80%D0%B8%D0%B0%D0%BD%D1%82%20%26%20co%2C%20%27x%27%7E%25~"
        ),
        "{query}"
    );
    let mut again = UiState::default();
    assert_eq!(apply(&mut again, &query), vec![]);
    assert_eq!(again, state);
    // `off` takes a requirement away, and a candidate.
    assert_eq!(apply(&mut again, "req_bore_mm=off&cand1=off"), vec![]);
    assert_eq!(again.candidates.requirements.bore_mm, None);
    assert_eq!(again.candidates.pinned.len(), 2);
    assert_eq!(again.candidates.pinned[0].name, "35° in 30 mm");
}

#[test]
fn pin_by_address_and_bad_candidates_named_by_their_key() {
    let mut state = UiState::default();
    assert_eq!(
        apply(&mut state, "beta1=40&pin=tilted%2040&tol_beta1=2"),
        vec![]
    );
    assert_eq!(state.candidates.pinned[0].name, "tilted 40");
    assert_eq!(
        state.candidates.pinned[0].layout.get(LayoutKey::Beta1),
        40.0
    );
    assert_ne!(
        state.candidates.pinned[0].sigma[0], 2.0,
        "the tolerance when pinned"
    );
    assert!(!to_query(&state).contains("pin="), "never written");

    let before = state.clone();
    let bad = [
        "pin=tilted%2040",
        "cand3=X~~",
        "cand2=tilted%2040~~",
        "cand1=Y~400~",
        "cand1=Y~~11",
        "cand1=Y~1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,19,20,21~",
        "cand1=Y~~~",
        "cand1=Y~nan~",
        "cand1=%ZZ~~",
        "req_bore_mm=-1",
        "req_p95=1",
    ];
    for pair in bad {
        let errors = apply(&mut state, pair);
        let key = pair.split('=').next().unwrap();
        match &errors[..] {
            [ParamError::BadSetting { key: k, .. } | ParamError::UnknownKey(k)] => {
                assert_eq!(k, key, "{pair}");
            }
            other => panic!("{pair}: {other:?}"),
        }
        assert_eq!(state, before, "{pair}");
    }
}
