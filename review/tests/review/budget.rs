//! Tolerance budgets: Monte Carlo against the linearised figure, both against closed forms
//! for a single noise term, and the bookkeeping of undefined trials.

use core::f64::consts::PI;

use fluxgate_model::{Angle, ChannelKey, Layout, LayoutKey, Method};
use fluxgate_review::{
    BudgetError, BudgetSpec, Draws, Quantity, Term, Tolerance, Trials, budget, contributions,
};

use crate::support::drawing;

fn tolerance(terms: &[(Term, f64)]) -> Tolerance {
    let mut t = Tolerance::ZERO;
    for &(term, sigma) in terms {
        t.set(term, sigma).unwrap();
    }
    t
}

fn ratio(spec: &BudgetSpec, quantity: Quantity) -> f64 {
    let line = *budget(spec).unwrap().get(quantity);
    line.stats.unwrap().rms / line.linear_rms.unwrap()
}

review_test! {
    fn monte_carlo_agrees_with_the_linearised_figure_for_small_tolerances() {
        let small = 0.01; // degrees, and 1e-4 of the field: deep in the linear regime
        let all: Vec<(Term, f64)> = Term::ALL
            .into_iter()
            .map(|t| (t, if matches!(t, Term::Layout(_)) { small } else { 1e-4 }))
            .collect();
        for method in [Method::Exact, Method::Nominal] {
            let believed = drawing();
            let spec = BudgetSpec {
                believed,
                tolerance: tolerance(&all),
                method,
                samples: 20_000,
                ..BudgetSpec::default()
            };
            for quantity in Quantity::ALL {
                let r = ratio(&spec, quantity);
                // The rms of 20 000 draws is within ~0.5 % (1σ) of its expectation.
                assert!((r - 1.0).abs() < 0.03, "{method} {}: MC/linear = {r}", quantity.name());
            }
        }
        // Each term alone, too (every layout key, both noises).
        for (term, sigma) in all {
            let spec = BudgetSpec {
                believed: drawing(),
                tolerance: tolerance(&[(term, sigma)]),
                samples: 20_000,
                ..BudgetSpec::default()
            };
            let r = ratio(&spec, Quantity::Azimuth);
            assert!((r - 1.0).abs() < 0.03, "{term}: MC/linear = {r}");
        }
    }
}

review_test! {
    fn noise_alone_matches_closed_forms() {
        // Isotropic noise σ on unit g moves θ by σ rad (1σ) at any orientation, and φ by
        // σ / sin θ; isotropic noise σ on unit m (orthogonal sensor) moves ν by σ and α by
        // σ / cos ν.
        let sigma = 1e-4;
        let deg = 180.0 / PI;
        let at_60 = BudgetSpec {
            tolerance: tolerance(&[(Term::NoiseG, sigma)]),
            method: Method::Orthogonal,
            samples: 40_000,
            theta_deg: (60.0, 60.0),
            ..BudgetSpec::default()
        };
        let summary = budget(&at_60).unwrap();
        let theta = summary.get(Quantity::Zenith);
        let phi = summary.get(Quantity::Visir);
        let close = |a: f64, b: f64, rel: f64| (a / b - 1.0).abs() < rel;
        assert!(close(theta.linear_rms.unwrap(), sigma * deg, 1e-9), "{theta:?}");
        assert!(close(theta.stats.unwrap().rms, sigma * deg, 0.02), "{theta:?}");
        let sin60 = Angle::from_degrees(60.0).sin();
        assert!(close(phi.linear_rms.unwrap(), sigma / sin60 * deg, 1e-9), "{phi:?}");
        assert!(close(phi.stats.unwrap().rms, sigma / sin60 * deg, 0.02), "{phi:?}");
        assert!(summary.get(Quantity::Dip).stats.unwrap().rms > 0.0); // ν uses g too

        let magnetic = BudgetSpec {
            tolerance: tolerance(&[(Term::NoiseM, sigma)]),
            method: Method::Orthogonal,
            samples: 40_000,
            dip_deg: 60.0,
            ..BudgetSpec::default()
        };
        let summary = budget(&magnetic).unwrap();
        let dip = summary.get(Quantity::Dip);
        let alpha = summary.get(Quantity::Azimuth);
        assert!(close(dip.linear_rms.unwrap(), sigma * deg, 1e-9), "{dip:?}");
        assert!(close(dip.stats.unwrap().rms, sigma * deg, 0.02), "{dip:?}");
        let cos60 = Angle::from_degrees(60.0).cos();
        assert!(close(alpha.linear_rms.unwrap(), sigma / cos60 * deg, 1e-9), "{alpha:?}");
        assert!(close(alpha.stats.unwrap().rms, sigma / cos60 * deg, 0.02), "{alpha:?}");
        // g is exact here: θ and φ have no error at all.
        assert!(summary.get(Quantity::Zenith).stats.unwrap().max_abs < 1e-9);
    }
}

review_test! {
    fn no_tolerance_means_no_error_for_the_exact_method() {
        let spec = BudgetSpec {
            believed: drawing(),
            samples: 2_000,
            ..BudgetSpec::default()
        };
        let summary = budget(&spec).unwrap();
        for line in summary.quantities {
            assert!(line.stats.unwrap().max_abs < 1e-9, "{line:?}");
            assert!(line.linear_rms.unwrap() < 1e-9, "{line:?}");
        }
    }
}

review_test! {
    /// A believed layout with real channels (biases, scales far from ideal): the exact
    /// method undoes them (no error without tolerance), and with the channel terms and the
    /// noise the first-order figure still matches Monte Carlo, every term alone.
    fn channels_as_believed_are_undone_and_their_terms_linearise() {
        let mut believed = drawing();
        for (i, key) in ChannelKey::ALL.into_iter().enumerate() {
            #[allow(clippy::cast_precision_loss)]
            let offset = 0.02 * (i as f64 - 5.5) / 6.0;
            *believed.channels.get_mut(key) = key.ideal() + offset;
        }
        let clean = BudgetSpec { believed, samples: 2_000, ..BudgetSpec::default() };
        for line in budget(&clean).unwrap().quantities {
            assert!(line.stats.unwrap().max_abs < 1e-9, "{line:?}");
        }
        let terms = ChannelKey::ALL
            .map(|k| (Term::Channel(k), 1e-4))
            .into_iter()
            .chain([(Term::NoiseG, 1e-4), (Term::NoiseM, 1e-4)]);
        for (term, sigma) in terms {
            let spec = BudgetSpec {
                tolerance: tolerance(&[(term, sigma)]),
                samples: 20_000,
                ..clean
            };
            for quantity in [Quantity::Azimuth, Quantity::Zenith, Quantity::Dip] {
                let r = ratio(&spec, quantity);
                // A fluxgate's term leaves θ alone: 0 / 0 there, and Monte Carlo must agree.
                if r.is_nan() {
                    let line = *budget(&spec).unwrap().get(quantity);
                    assert!(line.stats.unwrap().rms < 1e-12, "{term} {}: {line:?}", quantity.name());
                    continue;
                }
                assert!((r - 1.0).abs() < 0.03, "{term} {}: MC/linear = {r}", quantity.name());
            }
        }
    }
}

review_test! {
    fn an_approximate_method_carries_its_bias_into_both_figures() {
        // The paper's eq. (10) on a tilted layout with deviations is wrong even with no
        // tolerance: e₀ ≠ 0, and both figures report it.
        let believed = Layout {
            dbeta1: Angle::from_degrees(1.0),
            delta_x: Angle::from_degrees(1.0),
            lambda: Angle::from_degrees(1.0),
            ..Layout::tilted(Angle::from_degrees(45.0), Angle::from_degrees(45.0))
        };
        let spec = BudgetSpec {
            believed,
            method: Method::Paper,
            samples: 5_000,
            tolerance: tolerance(&[(Term::NoiseM, 1e-5)]),
            ..BudgetSpec::default()
        };
        let line = *budget(&spec).unwrap().get(Quantity::Azimuth);
        let rms = line.stats.unwrap().rms;
        assert!(rms > 0.1, "{line:?}");
        assert!((rms / line.linear_rms.unwrap() - 1.0).abs() < 0.01, "{line:?}");
    }
}

review_test! {
    fn contributions_add_up_and_are_sorted() {
        let mut t = Tolerance::mwd_grade();
        t.set(Term::Layout(LayoutKey::Beta1), 0.05).unwrap();
        let spec = BudgetSpec {
            believed: drawing(),
            tolerance: t,
            samples: 5_000,
            ..BudgetSpec::default()
        };
        let rows = contributions(&spec).unwrap();
        assert_eq!(rows.len(), t.terms().count());
        // Six deviations, β1 (set here), twelve channel terms; β2 and the noises are 0.
        assert_eq!(rows.len(), 19);
        for pair in rows.windows(2) {
            assert!(pair[0].azimuth.stats.unwrap().rms >= pair[1].azimuth.stats.unwrap().rms);
        }
        // First order, the terms are independent: their variances add up to the total's.
        let total = budget(&spec).unwrap();
        for (quantity, pick) in [
            (Quantity::Azimuth, (|c: &fluxgate_review::Contribution| c.azimuth) as fn(&_) -> _),
            (Quantity::Zenith, |c| c.zenith),
        ] {
            let sum: f64 = rows.iter().map(|c| pick(c).linear_rms.unwrap().powi(2)).sum();
            let whole = total.get(quantity).linear_rms.unwrap().powi(2);
            assert!((sum / whole - 1.0).abs() < 1e-9, "{}: {sum} vs {whole}", quantity.name());
        }
        // With the same seed, each term alone sees the same orientations as the full run.
        let full: Vec<_> = Trials::new(&spec, false).unwrap().take(50).map(|t| t.orientation).collect();
        let alone = BudgetSpec { tolerance: t.only(Term::Channel(ChannelKey::GscaleY)), ..spec };
        let one: Vec<_> = Trials::new(&alone, false).unwrap().take(50).map(|t| t.orientation).collect();
        assert_eq!(full, one);
    }
}

review_test! {
    fn undefined_trials_are_counted_not_hidden() {
        // At the magnetic pole no trial has an azimuth; θ, φ, ν are all there.
        let spec = BudgetSpec { dip_deg: 90.0, samples: 500, ..BudgetSpec::default() };
        let summary = budget(&spec).unwrap();
        assert_eq!(summary.trials, 500);
        let alpha = summary.get(Quantity::Azimuth);
        assert_eq!((alpha.samples, alpha.stats, alpha.linear_rms), (0, None, None));
        assert_eq!(summary.get(Quantity::ToolfaceMag).samples, 0);
        assert_eq!(summary.get(Quantity::Zenith).samples, 500);
        assert_eq!(summary.get(Quantity::Dip).samples, 500);
        let trial = Trials::new(&spec, false).unwrap().next().unwrap();
        assert!(trial.error.unwrap().to_string().contains("no horizontal"));
    }
}

review_test! {
    fn bad_specs_are_refused_by_name() {
        let spec = BudgetSpec::default();
        let err = |s: BudgetSpec| Trials::new(&s, true).unwrap_err();
        assert_eq!(err(BudgetSpec { samples: 0, ..spec }), BudgetError::Samples(0));
        assert_eq!(err(BudgetSpec { samples: 10_000_001, ..spec }), BudgetError::Samples(10_000_001));
        assert!(matches!(err(BudgetSpec { theta_deg: (10.0, 5.0), ..spec }), BudgetError::Theta { .. }));
        assert!(matches!(err(BudgetSpec { theta_deg: (-1.0, 5.0), ..spec }), BudgetError::Theta { .. }));
        assert!(matches!(err(BudgetSpec { theta_deg: (0.0, 181.0), ..spec }), BudgetError::Theta { .. }));
        assert!(matches!(err(BudgetSpec { theta_deg: (f64::NAN, 5.0), ..spec }), BudgetError::Theta { .. }));
        assert_eq!(err(BudgetSpec { dip_deg: 91.0, ..spec }), BudgetError::Dip(91.0));
        assert!(matches!(err(BudgetSpec { dip_deg: f64::NAN, ..spec }), BudgetError::Dip(_)));
        let degenerate = Layout::tilted(Angle::from_degrees(90.0), Angle::ZERO);
        let e = err(BudgetSpec { believed: degenerate, method: Method::Nominal, ..spec });
        assert!(e.to_string().contains("nominal method cannot be used"), "{e}");
        assert!(contributions(&BudgetSpec { samples: 0, ..spec }).is_err());
    }
}

review_test! {
    fn the_normals_are_standard() {
        let mut draws = Draws::new(99);
        let n = 200_000;
        let z: Vec<f64> = (0..n).map(|_| draws.normal()).collect();
        let mean = z.iter().sum::<f64>() / f64::from(n);
        let var = z.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / f64::from(n);
        let beyond_2 = z.iter().filter(|x| x.abs() > 2.0).count() as f64 / f64::from(n);
        assert!(mean.abs() < 4.0 / f64::from(n).sqrt(), "{mean}");
        assert!((var - 1.0).abs() < 0.015, "{var}");
        assert!((beyond_2 - 0.0455).abs() < 0.003, "{beyond_2}"); // 2-sided tail of N(0,1)
        let u: Vec<f64> = (0..n).map(|_| draws.uniform()).collect();
        assert!(u.iter().all(|&x| (0.0..1.0).contains(&x)));
    }
}
