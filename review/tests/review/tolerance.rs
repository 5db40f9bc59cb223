//! Tolerance files: every key, every error, the shipped preset.

use fluxgate_model::{ChannelKey, LayoutKey};
use fluxgate_review::{MWD_GRADE_JSON, Term, Tolerance, ToleranceError};

review_test! {
    fn every_key_reads_and_missing_keys_are_zero() {
        for term in Term::ALL {
            let t = Tolerance::from_json(&format!("{{\"{}\": 0.0625}}", term.name())).unwrap();
            for other in Term::ALL {
                let expected = if other == term { 0.0625 } else { 0.0 };
                assert_eq!(t.sigma(other), expected, "{term} / {other}");
            }
            assert_eq!(t.terms().collect::<Vec<_>>(), [term]);
        }
        assert_eq!(Tolerance::from_json("{}").unwrap(), Tolerance::ZERO);
        assert_eq!(Tolerance::from_json(r#"{"noise_m": 0}"#).unwrap().terms().count(), 0);
    }
}

review_test! {
    fn bad_files_name_the_problem() {
        let err = |text: &str| Tolerance::from_json(text).unwrap_err();
        assert!(matches!(err("{"), ToleranceError::Json(_)));
        assert!(matches!(err("[0.1]"), ToleranceError::NotAnObject(_)));
        let unknown = err(r#"{"dbeta1": 0.1, "noise": 0.1}"#);
        assert_eq!(unknown, ToleranceError::UnknownKey { key: "noise".into() });
        assert!(unknown.to_string().contains("noise_g, noise_m"), "{unknown}");
        let text = err(r#"{"delta_x": "0.1"}"#).to_string();
        assert!(text.contains("`delta_x`") && text.contains("a string") && text.contains("degrees"), "{text}");
        let negative = err(r#"{"noise_g": -1e-3}"#).to_string();
        assert!(negative.contains("`noise_g`") && negative.contains("-0.001"), "{negative}");
        assert!(matches!(err(r#"{"lambda": null}"#), ToleranceError::NotANumber { .. }));
        assert!(matches!(err(r#"{"lambda": 1e999}"#), ToleranceError::Json(_)));
        let mut t = Tolerance::ZERO;
        assert!(t.set(Term::NoiseM, f64::NAN).is_err());
        assert!(t.set(Term::NoiseM, f64::INFINITY).is_err());
        assert_eq!(t, Tolerance::ZERO, "a refused value changes nothing");
    }
}

review_test! {
    fn the_preset_parses_and_round_trips() {
        let preset = Tolerance::from_json(MWD_GRADE_JSON).unwrap();
        assert_eq!(preset, Tolerance::mwd_grade());
        assert_eq!(preset.sigma(Term::Layout(LayoutKey::DeltaX)), 0.1);
        assert_eq!(preset.sigma(Term::NoiseM), 0.0);
        assert_eq!(preset.sigma(Term::Channel(ChannelKey::BiasZ)), 0.0014);
        assert_eq!(preset.sigma(Term::Channel(ChannelKey::GscaleX)), 0.0005);
        assert!(preset.varies_layout() && preset.varies_channels());
        assert_eq!(Tolerance::from_json(&preset.to_json()).unwrap(), preset);
        let bias = Term::Channel(ChannelKey::BiasY);
        assert_eq!(preset.only(bias).terms().collect::<Vec<_>>(), [bias]);
        assert_eq!(preset.only(Term::NoiseG).terms().count(), 0, "the preset has no noise");
    }
}
