//! Each unit and sign against hand computation, files written in one profile and read in
//! another, and every bad profile named.

use super::{FieldUnit, GravityUnit, ProfileError, Reference, ToolProfile};

const EARTH: Reference = Reference {
    gravity: 9.81,
    field: 50_000.0,
    dip: 70.0,
};

fn profile(gravity: &str, field: &str) -> ToolProfile {
    ToolProfile::parse(&format!(
        r#"{{"gravity": {{"columns": ["GX", "GY", "GZ"], {gravity}}},
             "field": {{"columns": ["HX", "HY", "HZ"], {field}}}}}"#
    ))
    .expect("a profile")
}

#[test]
#[allow(clippy::float_cmp)] // `reference` passes the values through untouched
fn each_unit_against_hand_computation() {
    // One reference magnitude along each axis, written in each unit by hand.
    let cases: [(&str, f64, &str, f64); 4] = [
        ("m/s2", 9.81, "nT", 50_000.0),
        ("g", 9.81 / 9.806_65, "uT", 50.0),
        ("mg", 9810.0 / 9.806_65, "mG", 500.0),
        ("reference", 1.0, "G", 0.5),
    ];
    for (g_unit, g_raw, f_unit, f_raw) in cases {
        let p = profile(
            &format!(r#""unit": "{g_unit}""#),
            &format!(r#""unit": "{f_unit}""#),
        );
        let model = p.to_model([g_raw, -g_raw, 0.5 * g_raw, f_raw, 0.0, -f_raw], &EARTH);
        let expected = [1.0, -1.0, 0.5, 1.0, 0.0, -1.0];
        for (m, e) in model.iter().zip(expected) {
            assert!((m - e).abs() <= 1e-14, "{g_unit} {f_unit}: {model:?}");
        }
    }
    // `reference` is the model's unit whatever the reference.
    let p = ToolProfile::normalised();
    assert_eq!(
        p.to_model([0.1, 0.2, 0.3, 0.4, 0.5, 0.6], &EARTH),
        [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]
    );
}

#[test]
fn signs_and_scale_apply_to_each_column() {
    let p = profile(
        r#""signs": [1, -1, 1], "unit": "mg", "scale": 0.5"#,
        r#""signs": [-1, 1, -1], "unit": "nT", "scale": 2"#,
    );
    let one_g_in_mg = 1000.0 * 9.81 / 9.806_65;
    // Counts of 2 mg each (scale 0.5 → 1 count = 0.5 mg).
    let model = p.to_model(
        [
            2.0 * one_g_in_mg,
            2.0 * one_g_in_mg,
            0.0,
            25_000.0,
            25_000.0,
            0.0,
        ],
        &EARTH,
    );
    let expected = [1.0, -1.0, 0.0, -1.0, 1.0, 0.0];
    for (m, e) in model.iter().zip(expected) {
        assert!((m - e).abs() <= 1e-14, "{model:?}");
    }
    assert_eq!(p.gravity.unit, GravityUnit::MilliG);
    assert_eq!(p.field.unit, FieldUnit::NanoTesla);
}

#[test]
fn a_file_written_in_one_profile_reads_the_same_in_another() {
    let model = [0.3, -0.5, 0.81, 0.2, 0.35, -0.9];
    let tool = profile(
        r#""signs": [1, -1, 1], "unit": "mg""#,
        r#""signs": [-1, 1, 1], "unit": "uT", "scale": 0.01"#,
    );
    for p in [ToolProfile::normalised(), ToolProfile::si(), tool] {
        let raw = p.from_model(model, &EARTH);
        let back = p.to_model(raw, &EARTH);
        for (a, b) in back.iter().zip(model) {
            assert!((a - b).abs() <= 1e-15, "{p:?}: {back:?}");
        }
        // And through the SI profile: the same readings in m/s² and nT.
        let si = ToolProfile::si().from_model(back, &EARTH);
        assert!((si[2] - 0.81 * 9.81).abs() <= 1e-12 && (si[5] + 0.9 * 50_000.0).abs() <= 1e-9);
    }
}

#[test]
fn profiles_read_back_from_their_files_and_by_name() {
    for p in [
        ToolProfile::normalised(),
        ToolProfile::si(),
        profile(
            r#""signs": [1, -1, 1], "unit": "g", "scale": 3e-5"#,
            r#""unit": "G""#,
        ),
    ] {
        assert_eq!(ToolProfile::parse(&p.to_json()), Ok(p));
    }
    assert_eq!(ToolProfile::built_in("si"), Ok(ToolProfile::si()));
    assert_eq!(
        ToolProfile::built_in("normalised").map(|p| p.column_names().map(str::to_owned)),
        Ok(["gx", "gy", "gz", "Fx", "Fy", "Fz"].map(str::to_owned))
    );
    assert!(matches!(
        ToolProfile::built_in("sl"),
        Err(ProfileError::UnknownBuiltIn(_))
    ));
}

#[test]
fn columns_are_found_in_any_order_and_a_missing_one_is_named() {
    let p = profile(r#""unit": "mg""#, r#""unit": "nT""#);
    let header = ["depth", "HZ", "HY", "HX", "GZ", "GY", "GX"];
    assert_eq!(p.find(&header), Ok([6, 5, 4, 3, 2, 1]));
    let e = p.find(&["GX", "GY", "GZ", "HX", "HZ"]).unwrap_err();
    assert_eq!(
        e.to_string(),
        "the profile's column `HY` (Fy) is not in the header (GX,GY,GZ,HX,HZ)"
    );
    // A raw and a corrected GX: which holds the reading is not guessed.
    let e = p
        .find(&["GX", "GY", "GZ", "HX", "HY", "HZ", " GX ", "depth"])
        .unwrap_err();
    assert_eq!(
        e.to_string(),
        "the profile's column `GX` (gx) is in the header 2 times (fields 1, 7): which holds the \
         reading? Rename all but one"
    );
    // A column the profile does not use may repeat: it is copied as it is.
    assert!(
        p.find(&["GX", "GY", "GZ", "HX", "HY", "HZ", "x", "x"])
            .is_ok()
    );
}

#[test]
fn every_bad_profile_is_named() {
    let g = r#""gravity": {"columns": ["a", "b", "c"], "unit": "mg"}"#;
    let f = r#""field": {"columns": ["d", "e", "f"], "unit": "nT"}"#;
    let cases = [
        (
            "[1]".to_owned(),
            "`profile` must be a JSON object, found an array, [1]",
        ),
        ("{".to_owned(), "not valid JSON"),
        (format!("{{{g}}}"), "`field` is missing"),
        (format!("{{{g}, {f}, \"x\": 1}}"), "unknown key `x`"),
        (
            format!("{{{g}, {f}, {g}}}"),
            "the key `gravity` is given twice",
        ),
        (
            format!(r#"{{{g}, "field": {{"columns": ["d", "e"], "unit": "nT"}}}}"#),
            "`field.columns` must be three different column names, found an array, [\"d\",\"e\"]",
        ),
        (
            format!(r#"{{{g}, "field": {{"columns": ["d", "d", "f"], "unit": "nT"}}}}"#),
            "`field.columns` must be three different column names",
        ),
        (
            format!(r#"{{{g}, "field": {{"columns": ["a", "e", "f"], "unit": "nT"}}}}"#),
            "the column `a` is named for two readings",
        ),
        (
            format!(
                r#"{{{g}, "field": {{"columns": ["d", "e", "f"], "unit": "nT", "signs": [1, 2, 1]}}}}"#
            ),
            "`field.signs` must be three numbers, each 1 or -1, found an array, [1,2,1]",
        ),
        (
            format!(r#"{{{g}, "field": {{"columns": ["d", "e", "f"], "unit": "mg"}}}}"#),
            "`field.unit` a string, \"mg\" is not a unit of field; the units are `reference`, `nT`, `uT`, `mG`, `G`",
        ),
        (
            format!(
                r#"{{{f}, "gravity": {{"columns": ["a", "b", "c"], "unit": "mg", "scale": 0}}}}"#
            ),
            "`gravity.scale` must be a finite number other than 0, found a number, 0",
        ),
        (
            format!(
                r#"{{{f}, "gravity": {{"columns": ["a", "b", "c"], "unit": "mg", "scale": "1"}}}}"#
            ),
            "`gravity.scale` must be a finite number other than 0, found a string, \"1\"",
        ),
        (
            format!(r#"{{{f}, "gravity": {{"columns": ["a", "b", "c"]}}}}"#),
            "`gravity.unit` is missing",
        ),
        (
            format!(
                r#"{{{f}, "gravity": {{"columns": ["a", "b", "c"], "unit": "mg", "sign": [1, 1, 1]}}}}"#
            ),
            "unknown key `gravity.sign`",
        ),
    ];
    for (text, expected) in cases {
        let e = ToolProfile::parse(&text).expect_err(&text).to_string();
        assert!(e.contains(expected), "{text}: {e}");
    }
}
