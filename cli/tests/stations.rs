//! `fluxgate stations`: a plan that `simulate` and `calibrate` take as it is, the predicted
//! 1σ with a noise, the optimal plan no worse than the classic one of its size, usage errors.

mod common;

use common::{assert_usage_error, code, layout_file, run, stderr, stdout};

fn sigmas(report: &str) -> Vec<f64> {
    report
        .lines()
        .skip(1)
        .map(|l| {
            let v = l.split_whitespace().nth(1).unwrap();
            v.trim_end_matches('°').parse().unwrap()
        })
        .collect()
}

#[test]
fn a_plan_goes_through_simulate_and_calibrate_and_predicts_its_sigma() {
    let nominal = layout_file("stations-nominal", r#"{"beta1": 35, "beta2": 35}"#);
    let nominal = nominal.display().to_string();
    let noise = layout_file("stations-noise", r#"{"noise_g": 2e-4, "noise_m": 2e-4}"#);
    let noise = noise.display().to_string();
    let mut logs = Vec::new();
    for args in [vec!["--plan", "classic24"], vec!["--count", "24"]] {
        let mut all = vec![
            "stations",
            "--layout",
            &nominal,
            "--tolerance",
            &noise,
            "--dip",
            "60",
        ];
        all.extend(args);
        let out = run(&all, "");
        assert_eq!(code(&out), 0, "{}", stderr(&out));
        let plan = stdout(&out);
        assert_eq!(plan.lines().count(), 25, "{plan}");
        assert!(plan.starts_with("alpha,theta,phi,dip\n"));
        let s = sigmas(&stderr(&out));
        assert_eq!(s.len(), 12);
        assert!(s.iter().all(|x| *x > 0.0 && x.is_finite()), "{s:?}");
        logs.push(s.iter().map(|x| x.ln()).sum::<f64>());
        // The plan feeds simulate, and its readings beside it feed calibrate.
        let built = layout_file(
            "stations-built",
            r#"{"beta1": 35, "beta2": 35, "dbeta1": 0.3, "scale_y": 1.002}"#,
        );
        let readings = run(
            &["simulate", "--layout", &built.display().to_string()],
            &plan,
        );
        assert_eq!(code(&readings), 0, "{}", stderr(&readings));
        let mut stations = String::new();
        for (a, b) in plan.lines().zip(stdout(&readings).lines()) {
            stations.push_str(a);
            stations.push(',');
            stations.push_str(b);
            stations.push('\n');
        }
        let fit = run(&["calibrate", "--layout", &nominal], &stations);
        assert_eq!(code(&fit), 0, "{}", stderr(&fit));
        let fitted: serde_json::Value = serde_json::from_str(&stdout(&fit)).unwrap();
        assert!(
            (fitted["dbeta1"].as_f64().unwrap() - 0.3).abs() < 1e-9,
            "{fitted}"
        );
        assert!(
            (fitted["scale_y"].as_f64().unwrap() - 1.002).abs() < 1e-11,
            "{fitted}"
        );
    }
    assert!(
        logs[1] <= logs[0] + 0.5,
        "optimal {} vs classic {}",
        logs[1],
        logs[0]
    );
}

#[test]
fn bad_plans_are_named() {
    assert_usage_error(&run(&["stations"], ""), "missing required option --count N");
    assert_usage_error(
        &run(&["stations", "--plan", "classic12", "--count", "5"], ""),
        "the classic12 plan has 12 stations",
    );
    assert_usage_error(
        &run(&["stations", "--plan", "spiral"], ""),
        "not classic12, classic24 or optimal",
    );
    let silent = layout_file("stations-silent", r#"{"noise_m": 2e-4}"#)
        .display()
        .to_string();
    assert_usage_error(
        &run(&["stations", "--count", "24", "--tolerance", &silent], ""),
        "noise must be finite and above zero",
    );
    assert_usage_error(
        &run(&["stations", "--count", "0"], ""),
        "not a whole number 1 to 1000",
    );
    assert_usage_error(
        &run(&["stations", "--count", "1"], ""),
        "1 station gives 6 readings, fewer than the 12 terms to fit",
    );
    assert_usage_error(
        &run(&["stations", "--count", "3"], ""),
        "the stations cannot tell `dbeta2` from `delta_y`",
    );
    assert_eq!(
        code(&run(&["stations", "--count", "4"], "")),
        0,
        "the least plan"
    );
}

/// With a profile and a reference (issue 19), each bias's predicted 1σ is also given in the
/// profile's unit: σ × the reference magnitude; without the reference, named.
#[test]
fn the_biases_sigma_in_the_profiles_units() {
    let noise = common::layout_file(
        "stations-noise-units",
        r#"{"noise_g": 2e-4, "noise_m": 5e-4}"#,
    );
    let profile = common::layout_file(
        "stations-profile",
        r#"{"gravity": {"columns": ["GX","GY","GZ"], "unit": "mg"}, "field": {"columns": ["HX","HY","HZ"], "unit": "uT"}}"#,
    );
    let (n, p) = (noise.to_str().unwrap(), profile.to_str().unwrap());
    let out = run(
        &[
            "stations",
            "--plan",
            "classic24",
            "--tolerance",
            n,
            "--profile",
            p,
            "--field-total",
            "50000",
        ],
        "",
    );
    assert_eq!(common::code(&out), 0, "{}", common::stderr(&out));
    let report = common::stderr(&out);
    let line = report.lines().find(|l| l.starts_with("bias_x")).unwrap();
    let sigma: f64 = line.split_whitespace().nth(1).unwrap().parse().unwrap();
    let shown = format!("({:.2} uT)", sigma * 50.0);
    assert!(line.ends_with(&shown), "{line} {shown}");
    assert!(
        !report
            .lines()
            .any(|l| l.starts_with("scale_x") && l.contains('('))
    );
    assert_usage_error(
        &run(
            &[
                "stations",
                "--plan",
                "classic24",
                "--tolerance",
                n,
                "--profile",
                p,
            ],
            "",
        ),
        "--profile and the reference",
    );
}
