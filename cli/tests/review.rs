//! `fluxgate sweep`, `budget` and `housing` through the binary: every figure against the
//! model or the review engine called directly, and every bad input a usage error with
//! nothing on stdout.

mod common;

use common::{assert_usage_error, code, layout_file, number, run, stderr, stdout, table};
use fluxgate_model::{Angle, Field, Layout, Method, Orientation, PartialAngles, Recovery};
use fluxgate_model::{forward, survey};
use fluxgate_review::{BudgetSpec, Quantity, Tolerance, Trials, budget};

const DRAWING: &str = r#"{"beta1": 45, "beta2": 45}"#;
const BUILT: &str = r#"{"beta1": 45, "beta2": 45, "dbeta1": 0.2, "dbeta2": -0.1,
    "delta_x": 0.1, "delta_y": 0.15, "lambda": -0.05, "epsilon": 0.08}"#;
const FIXTURE: &str = r#"{"dbeta1": 0.2, "dbeta2": 0.2, "delta_x": 0.1, "delta_y": 0.1}"#;

fn drawing() -> Layout {
    Layout::tilted(Angle::from_degrees(45.0), Angle::from_degrees(45.0))
}

fn built() -> Layout {
    Layout {
        dbeta1: Angle::from_degrees(0.2),
        dbeta2: Angle::from_degrees(-0.1),
        delta_x: Angle::from_degrees(0.1),
        delta_y: Angle::from_degrees(0.15),
        lambda: Angle::from_degrees(-0.05),
        epsilon: Angle::from_degrees(0.08),
        ..drawing()
    }
}

fn path(name: &str, contents: &str) -> String {
    layout_file(&format!("review-{name}"), contents)
        .display()
        .to_string()
}

const SWEEP_HEADER: [&str; 10] = [
    "alpha",
    "theta",
    "phi",
    "dip",
    "err_alpha",
    "err_theta",
    "err_phi",
    "err_dip",
    "err_toolface_mag",
    "error",
];

fn optional(field: &str) -> Option<f64> {
    (!field.is_empty()).then(|| number(field))
}

// ---------------------------------------------------------------- sweep

#[test]
fn sweep_rows_are_simulate_with_built_then_solve_with_believed() {
    let (believed, built_file) = (path("drawing", DRAWING), path("built", BUILT));
    for method in Method::ALL {
        let output = run(
            &[
                "sweep",
                "--layout",
                &believed,
                "--built",
                &built_file,
                "--method",
                method.name(),
                "--alpha",
                "0:350:25",
                "--theta",
                "0.5:179.5:22",
                "--phi",
                "10:300:145",
                "--dip",
                "-30:80:55",
            ],
            "",
        );
        assert_eq!(code(&output), 0, "{method}: {}", stderr(&output));
        let (header, rows) = table(&output);
        assert_eq!(header, SWEEP_HEADER);
        assert_eq!(rows.len(), 15 * 9 * 3 * 3);
        let recovery = Recovery::new(method, &drawing()).unwrap();
        let mut previous: Option<[f64; 4]> = None;
        for row in &rows {
            let point: [f64; 4] = std::array::from_fn(|i| number(&row[i]));
            if let Some(p) = previous {
                assert!(p < point, "nested order: {p:?} then {point:?}");
            }
            previous = Some(point);
            let [alpha, theta, phi, dip] = point;
            let truth = Orientation::from_degrees(alpha, theta, phi);
            let field = Field::from_dip_degrees(dip);
            let readings = forward::simulate(&truth, &field, &built());
            let got = PartialAngles::of(&survey(&readings, &recovery));
            let expected = [
                got.azimuth.map(|a| a.difference(truth.azimuth)),
                got.zenith.map(|a| a.difference(truth.zenith)),
                got.visir.map(|a| a.difference(truth.visir)),
                got.dip.map(|a| a.difference(field.dip)),
                got.toolface_mag
                    .map(|a| a.difference(truth.azimuth + truth.visir)),
            ];
            for (i, e) in expected.into_iter().enumerate() {
                let printed = optional(&row[4 + i]);
                match (e, printed) {
                    (Some(e), Some(p)) => {
                        let gap = (e.degrees() - p).rem_euclid(360.0);
                        assert!(gap.min(360.0 - gap) < 1e-9, "{method} {row:?}: {e:?}");
                        assert!(p > -180.0 && p <= 180.0);
                    }
                    (None, None) => assert!(!row[9].is_empty()),
                    other => panic!("{method} {row:?}: {other:?}"),
                }
            }
        }
    }
}

#[test]
fn sweep_without_built_is_the_plain_model_and_singular_rows_keep_their_place() {
    let believed = path("built-only", BUILT);
    let output = run(
        &[
            "sweep", "--layout", &believed, "--method", "exact", "--alpha", "30", "--theta",
            "0:180:45", "--phi", "0", "--dip", "70",
        ],
        "",
    );
    assert_eq!(code(&output), 1);
    assert!(
        stderr(&output).contains("2 of 5 grid points do not determine every angle")
            && stderr(&output).contains("output line 2"),
        "{}",
        stderr(&output)
    );
    let (_, rows) = table(&output);
    assert_eq!(rows.len(), 5);
    let vertical = &rows[0];
    assert!(vertical[4].is_empty() && vertical[6].is_empty() && !vertical[8].is_empty());
    assert!(vertical[9].contains("vertical"), "{vertical:?}");
    let up = &rows[4];
    assert!(up[4].is_empty() && up[8].is_empty() && up[9].contains("straight up"));
    for row in &rows[1..4] {
        assert!(row[9].is_empty());
        for cell in &row[4..9] {
            assert!(number(cell).abs() < 1e-9, "{row:?}");
        }
    }
}

#[test]
fn sweep_usage_errors_write_nothing() {
    let l = path("drawing-usage", DRAWING);
    let base = ["sweep", "--layout", &l, "--method", "exact"];
    let with = |extra: &[&'static str]| {
        let mut args: Vec<&str> = base.to_vec();
        args.extend_from_slice(extra);
        run(&args, "")
    };
    let grid = ["--alpha", "0", "--theta", "30", "--phi", "0", "--dip", "70"];
    assert_eq!(code(&with(&grid)), 0);
    let cases: &[(&[&str], &str)] = &[
        (
            &[
                "--alpha", "0:360:0", "--theta", "30", "--phi", "0", "--dip", "70",
            ],
            "step must be positive",
        ),
        (
            &[
                "--alpha", "0:360:-1", "--theta", "30", "--phi", "0", "--dip", "70",
            ],
            "--alpha",
        ),
        (
            &["--alpha", "0", "--theta", "x", "--phi", "0", "--dip", "70"],
            "`x` in `x` is not a number",
        ),
        (
            &[
                "--alpha", "0", "--theta", "30", "--phi", "0:10", "--dip", "70",
            ],
            "--phi",
        ),
        (
            &[
                "--alpha", "0", "--theta", "90:0:1", "--phi", "0", "--dip", "70",
            ],
            "before start",
        ),
        (
            &[
                "--alpha", "0", "--theta", "30", "--phi", "0", "--dip", "nan",
            ],
            "finite",
        ),
        (
            &[
                "--alpha",
                "0:359:0.001",
                "--theta",
                "0:179:1",
                "--phi",
                "0",
                "--dip",
                "70",
            ],
            "more than the limit of 10000000",
        ),
        (&["--alpha", "0", "--theta", "30", "--phi", "0"], "--dip"),
        (
            &[
                "--alpha", "0", "--alpha", "1", "--theta", "30", "--phi", "0", "--dip", "70",
            ],
            "more than once",
        ),
        (
            &[
                "--alpha",
                "0",
                "--theta",
                "30",
                "--phi",
                "0",
                "--dip",
                "70",
                "--samples",
                "3",
            ],
            "--samples",
        ),
    ];
    for (extra, needle) in cases {
        assert_usage_error(&with(extra), needle);
    }
    let bad_built = path("bad-built", r#"{"beta1": 45, "gamma": 1}"#);
    let mut args = base.to_vec();
    args.extend_from_slice(&["--built", &bad_built]);
    args.extend_from_slice(&grid);
    assert_usage_error(&run(&args, ""), "unknown key `gamma`");
    let pole = path("pole", r#"{"beta1": 90}"#);
    let output = run(
        &[
            "sweep", "--layout", &pole, "--method", "nominal", "--alpha", "0", "--theta", "30",
            "--phi", "0", "--dip", "70",
        ],
        "",
    );
    assert_usage_error(&output, "degenerate");
    assert_usage_error(&run(&["sweep", "--layout", &l], ""), "--method");
}

// ---------------------------------------------------------------- budget

fn budget_args<'a>(layout: &'a str, tolerance: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let mut args = vec![
        "budget",
        "--layout",
        layout,
        "--tolerance",
        tolerance,
        "--method",
        "exact",
    ];
    args.extend_from_slice(extra);
    args
}

#[test]
fn budget_summary_is_the_engines_bit_for_bit_and_deterministic() {
    let (l, t) = (path("drawing-budget", DRAWING), path("fixture", FIXTURE));
    let args = budget_args(&l, &t, &["--samples", "20000", "--seed", "7"]);
    let output = run(&args, "");
    assert_eq!(code(&output), 0, "{}", stderr(&output));
    assert!(stderr(&output).is_empty());
    let (header, rows) = table(&output);
    assert_eq!(
        header,
        [
            "quantity",
            "samples",
            "mean",
            "std",
            "rms",
            "p50_abs",
            "p95_abs",
            "p99_abs",
            "max_abs",
            "linear_rms"
        ]
    );
    let spec = BudgetSpec {
        believed: drawing(),
        tolerance: Tolerance::from_json(FIXTURE).unwrap(),
        method: Method::Exact,
        samples: 20_000,
        seed: 7,
        ..BudgetSpec::default()
    };
    let engine = budget(&spec).unwrap();
    for (row, quantity) in rows.iter().zip(Quantity::ALL) {
        assert_eq!(row[0], quantity.name());
        assert_eq!(row[1], "20000");
        let line = engine.get(quantity);
        let s = line.stats.unwrap();
        let expected = [
            s.mean,
            s.std,
            s.rms,
            s.p50_abs,
            s.p95_abs,
            s.p99_abs,
            s.max_abs,
            line.linear_rms.unwrap(),
        ];
        for (cell, value) in row[2..].iter().zip(expected) {
            assert_eq!(number(cell).to_bits(), (value + 0.0).to_bits(), "{row:?}");
        }
    }
    assert_eq!(rows.len(), 5);
    // Linearisation holds at these tolerances: Monte Carlo and first order agree.
    let alpha = &rows[0];
    assert!(
        (number(&alpha[4]) / number(&alpha[9]) - 1.0).abs() < 0.03,
        "{alpha:?}"
    );
    // Same seed, same bytes; another seed, other numbers.
    assert_eq!(stdout(&run(&args, "")), stdout(&output));
    let other = run(
        &budget_args(&l, &t, &["--samples", "20000", "--seed", "8"]),
        "",
    );
    assert_ne!(stdout(&other), stdout(&output));
}

#[test]
fn budget_samples_are_one_row_per_trial() {
    let (l, t) = (
        path("drawing-samples", DRAWING),
        path("fixture-samples", FIXTURE),
    );
    let output = run(
        &budget_args(
            &l,
            &t,
            &["--samples", "300", "--output", "samples", "--dip", "60"],
        ),
        "",
    );
    assert_eq!(code(&output), 0, "{}", stderr(&output));
    let (header, rows) = table(&output);
    assert_eq!(header, SWEEP_HEADER);
    assert_eq!(rows.len(), 300);
    let spec = BudgetSpec {
        believed: drawing(),
        tolerance: Tolerance::from_json(FIXTURE).unwrap(),
        samples: 300,
        dip_deg: 60.0,
        ..BudgetSpec::default()
    };
    for (row, trial) in rows.iter().zip(Trials::new(&spec, false).unwrap()) {
        assert_eq!(
            number(&row[0]).to_bits(),
            trial.orientation.azimuth.degrees().to_bits()
        );
        assert_eq!(
            number(&row[1]).to_bits(),
            trial.orientation.zenith.degrees().to_bits()
        );
        assert!((5.0..=175.0).contains(&number(&row[1])));
        assert_eq!(row[3], "60.0");
        assert_eq!(optional(&row[4]), trial.errors.azimuth);
        assert_eq!(optional(&row[7]), trial.errors.dip);
    }
}

#[test]
fn budget_contributions_name_each_term_largest_first() {
    let l = path("drawing-contrib", DRAWING);
    let t = path(
        "contrib",
        r#"{"dbeta1": 0.2, "delta_x": 0.05, "noise_m": 0.002, "noise_g": 0.0005}"#,
    );
    let output = run(
        &budget_args(&l, &t, &["--samples", "5000", "--output", "contributions"]),
        "",
    );
    assert_eq!(code(&output), 0, "{}", stderr(&output));
    let (header, rows) = table(&output);
    assert_eq!(
        header,
        [
            "term",
            "rms_alpha",
            "p95_abs_alpha",
            "rms_theta",
            "p95_abs_theta",
            "linear_rms_alpha",
            "linear_rms_theta"
        ]
    );
    let mut terms: Vec<&str> = rows.iter().map(|r| r[0].as_str()).collect();
    let rms: Vec<f64> = rows.iter().map(|r| number(&r[1])).collect();
    assert!(rms.windows(2).all(|w| w[0] >= w[1]), "{rms:?}");
    terms.sort_unstable();
    assert_eq!(terms, ["dbeta1", "delta_x", "noise_g", "noise_m"]);
    // Only the accelerometers move θ.
    for row in &rows {
        let theta_rms = number(&row[3]);
        assert_eq!(row[0] == "noise_g", theta_rms > 1e-6, "{row:?}");
    }
}

#[test]
fn budget_says_how_many_trials_lost_an_angle() {
    // At the pole, with nothing to tilt the field off the vertical, no trial has an azimuth.
    let (l, t) = (path("drawing-pole", DRAWING), path("nothing", "{}"));
    let output = run(
        &budget_args(&l, &t, &["--samples", "200", "--dip", "90"]),
        "",
    );
    assert_eq!(code(&output), 0);
    let note = stderr(&output);
    assert!(
        note.contains("alpha in 200") && note.contains("toolface_mag in 200"),
        "{note}"
    );
    let (_, rows) = table(&output);
    assert_eq!(
        rows[0][..3],
        ["alpha".to_owned(), "0".to_owned(), String::new()]
    );
    assert_eq!(rows[1][1], "200");
    // With build deviations the field is no longer along the believed vertical and the
    // instrument reports an azimuth; but at the pole there is no true azimuth to hold it to,
    // so α has no error (it had one of up to 180°, against a truth that is not an angle).
    // ν is defined but has no first-order figure at its extreme, and the cell is empty
    // rather than NaN.
    let t = path("fixture-pole-2", FIXTURE);
    let output = run(
        &budget_args(&l, &t, &["--samples", "200", "--dip", "90"]),
        "",
    );
    assert!(!stdout(&output).contains("NaN"), "{}", stdout(&output));
    assert!(
        stderr(&output).contains("alpha in 200"),
        "{}",
        stderr(&output)
    );
    let (_, rows) = table(&output);
    assert_eq!(
        rows[0][..2],
        ["alpha".to_owned(), "0".to_owned()],
        "{:?}",
        rows[0]
    );
    assert_eq!(rows[3][0], "dip");
    assert!(
        rows[3][9].is_empty() && !rows[3][4].is_empty(),
        "{:?}",
        rows[3]
    );
}

#[test]
fn budget_usage_errors_write_nothing() {
    let l = path("drawing-budget-usage", DRAWING);
    let t = path("fixture-usage", FIXTURE);
    let cases: &[(&[&str], &str)] = &[
        (&["--samples", "0"], "--samples: must be 1 to 10000000"),
        (&["--samples", "many"], "`many` is not a whole number"),
        (&["--samples", "-5"], "--samples"),
        (&["--seed", "1.5"], "--seed"),
        (&["--theta", "10:5"], "0 ≤ A ≤ B ≤ 180"),
        (&["--theta", "5"], "not a range A:B"),
        (&["--theta", "0:200"], "0 ≤ A ≤ B ≤ 180"),
        (&["--dip", "95"], "within ±90"),
        (&["--dip", "north"], "--dip"),
        (
            &["--output", "table"],
            "not one of summary, samples, contributions",
        ),
        (&["--alpha", "0"], "--alpha"),
    ];
    for (extra, needle) in cases {
        assert_usage_error(&run(&budget_args(&l, &t, extra), ""), needle);
    }
    for (contents, needle) in [
        (r#"{"dbeta1": 0.2, "noise": 1}"#, "unknown key `noise`"),
        (
            r#"{"noise_m": -0.001}"#,
            "`noise_m` must be a finite 1σ ≥ 0",
        ),
        (r#"{"lambda": "small"}"#, "`lambda` must be a number"),
        (
            r#"{"dbeta1": 1e300}"#,
            "`dbeta1` is 1e300, above the largest 1σ taken, 10 (degrees)",
        ),
        (r#"{"noise_m": 1e308}"#, "above the largest 1σ taken, 0.1"),
        ("[0.1]", "expected a JSON object"),
        ("{", "not valid JSON"),
    ] {
        let bad = path("bad-tolerance", contents);
        assert_usage_error(&run(&budget_args(&l, &bad, &[]), ""), needle);
    }
    let missing = format!("{t}-missing");
    assert_usage_error(
        &run(&budget_args(&l, &missing, &[]), ""),
        "cannot read the tolerance file",
    );
    assert_usage_error(
        &run(&["budget", "--layout", &l, "--method", "exact"], ""),
        "--tolerance",
    );
    let degenerate = path("degenerate-budget", r#"{"beta2": 90}"#);
    assert_usage_error(&run(&budget_args(&degenerate, &t, &[]), ""), "degenerate");
    let huge = path("huge-angle-budget", r#"{"beta1": 1e308}"#);
    assert_usage_error(
        &run(&budget_args(&huge, &t, &[]), ""),
        "`beta1` = 1e308 is beyond ±1e6 degrees",
    );
}

#[test]
fn the_shipped_preset_runs() {
    let preset = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../review/presets/mwd-grade.json"
    );
    let l = path("drawing-preset", DRAWING);
    let output = run(&budget_args(&l, preset, &["--samples", "2000"]), "");
    assert_eq!(code(&output), 0, "{}", stderr(&output));
    let (_, rows) = table(&output);
    let alpha_rms = number(&rows[0][4]);
    assert!(alpha_rms > 0.05 && alpha_rms < 5.0, "{alpha_rms}");
}

// ---------------------------------------------------------------- housing

#[test]
fn housing_rows_follow_the_formula() {
    let output = run(
        &[
            "housing",
            "--length",
            "30",
            "--diameter",
            "3",
            "--beta",
            "-60:60:5",
        ],
        "",
    );
    assert_eq!(code(&output), 0, "{}", stderr(&output));
    let (header, rows) = table(&output);
    assert_eq!(
        header,
        ["beta", "inner_diameter", "axial_extent", "noise_gain"]
    );
    assert_eq!(rows.len(), 25);
    for row in rows {
        let [beta, bore, axial, gain] = [0, 1, 2, 3].map(|i| number(&row[i]));
        let b = beta.abs().to_radians();
        let expected = if 30.0 * b.tan() <= 3.0 {
            909.0_f64.sqrt()
        } else {
            30.0 * b.cos() + 3.0 * b.sin()
        };
        assert!((bore - expected).abs() < 1e-12, "{row:?}");
        assert!(
            (axial - (30.0 * b.sin() + 3.0 * b.cos())).abs() < 1e-12,
            "{row:?}"
        );
        assert!(
            (gain - (1.0 + b.sin().powi(2)).sqrt() / b.cos()).abs() < 1e-12,
            "{row:?}"
        );
    }
}

/// With `--tolerance`, each row has the p95 |α error| of the budget at its tilt: the engine's
/// `tilt_p95`, bit for bit (the lab's Housing tab plots it and exports it in this column).
#[test]
fn housing_with_a_tolerance_adds_the_p95_of_the_budget_at_each_tilt() {
    let preset = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../review/presets/mwd-grade.json"
    );
    let l = path("drawing-housing", DRAWING);
    let output = run(
        &[
            "housing",
            "--length",
            "25",
            "--diameter",
            "3",
            "--beta",
            "0:70:35",
            "--layout",
            &l,
            "--tolerance",
            preset,
            "--method",
            "exact",
            "--samples",
            "600",
            "--seed",
            "7",
            "--dip",
            "60",
        ],
        "",
    );
    assert_eq!(code(&output), 0, "{}", stderr(&output));
    let (header, rows) = table(&output);
    assert_eq!(
        header,
        [
            "beta",
            "inner_diameter",
            "axial_extent",
            "noise_gain",
            "p95_abs_alpha"
        ]
    );
    let base = BudgetSpec {
        believed: drawing(),
        tolerance: Tolerance::mwd_grade(),
        method: Method::Exact,
        samples: 600,
        seed: 7,
        dip_deg: 60.0,
        ..BudgetSpec::default()
    };
    assert_eq!(rows.len(), 3);
    for row in &rows {
        let beta = number(&row[0]);
        let expected = fluxgate_review::tilt_p95(&base, beta).expect("defined");
        assert_eq!(number(&row[4]).to_bits(), expected.to_bits(), "{row:?}");
    }
    assert!(number(&rows[2][4]) > number(&rows[0][4]), "{rows:?}");
    // The budget's options want the tolerance they are the budget of.
    assert_usage_error(
        &run(
            &[
                "housing",
                "--length",
                "25",
                "--diameter",
                "3",
                "--beta",
                "30",
                "--method",
                "exact",
            ],
            "",
        ),
        "give --tolerance FILE",
    );
    assert_usage_error(
        &run(
            &[
                "housing",
                "--length",
                "25",
                "--diameter",
                "3",
                "--beta",
                "30",
                "--tolerance",
                preset,
                "--method",
                "exact",
            ],
            "",
        ),
        "--layout",
    );
}

#[test]
fn housing_usage_errors_write_nothing() {
    let cases: &[(&[&str], &str)] = &[
        (
            &["--length", "0", "--diameter", "3", "--beta", "30"],
            "core length must be a positive",
        ),
        (
            &["--length", "-30", "--diameter", "3", "--beta", "30"],
            "core length",
        ),
        (
            &["--length", "30", "--diameter", "0", "--beta", "30"],
            "core diameter must be a positive",
        ),
        // No core is a metre long; 1e308 mm made the report's housing sums infinite.
        (
            &["--length", "1e308", "--diameter", "1", "--beta", "30"],
            "millimetres up to 1000, got 1e308",
        ),
        (
            &["--length", "3", "--diameter", "30", "--beta", "30"],
            "d ≤ L",
        ),
        (
            &["--length", "30", "--diameter", "3", "--beta", "90"],
            "|β| < 90",
        ),
        (
            &["--length", "30", "--diameter", "3", "--beta", "0:95:5"],
            "|β| < 90",
        ),
        (
            &["--length", "30", "--diameter", "3", "--beta", "-90:0:5"],
            "|β| < 90",
        ),
        (
            &["--length", "thirty", "--diameter", "3", "--beta", "30"],
            "--length",
        ),
        (&["--length", "30", "--diameter", "3"], "--beta"),
        (
            &["--length", "30", "--diameter", "3", "--beta", "0:60:0"],
            "step must be positive",
        ),
    ];
    for (extra, needle) in cases {
        let mut args = vec!["housing"];
        args.extend_from_slice(extra);
        assert_usage_error(&run(&args, ""), needle);
    }
}

// ---------------------------------------------------------------- help

#[test]
fn each_review_command_documents_itself_with_an_example() {
    for (command, needles) in [
        (
            "sweep",
            &[
                "--built FILE",
                "err_toolface_mag",
                "start:stop:step",
                "EXAMPLE",
                "(-180, 180]",
            ][..],
        ),
        (
            "budget",
            &[
                "--tolerance FILE",
                "linear_rms",
                "contributions",
                "EXAMPLE",
                "noise_g",
            ],
        ),
        (
            "housing",
            &["sqrt(L² + d²)", "noise_gain", "EXAMPLE", "--diameter d"],
        ),
    ] {
        let output = run(&[command, "--help"], "");
        assert_eq!(code(&output), 0);
        let text = stdout(&output);
        for needle in needles {
            assert!(text.contains(needle), "{command} --help lacks {needle:?}");
        }
        assert_eq!(stdout(&run(&["help", command], "")), text);
    }
    let top = stdout(&run(&["--help"], ""));
    for command in ["sweep", "budget", "housing"] {
        assert!(
            top.contains(&format!("fluxgate {command} --")),
            "--help lacks {command}"
        );
    }
}

/// The examples in the help texts are real: their commands print exactly the rows shown.
#[test]
fn the_help_examples_print_what_they_show() {
    let (drawing, built) = (
        path("help-drawing", DRAWING),
        path(
            "help-built",
            r#"{"beta1": 45, "beta2": 45, "dbeta1": 0.2, "delta_x": 0.1}"#,
        ),
    );
    let fixture = path("help-fixture", FIXTURE);
    let cut = |output: &std::process::Output, columns: &[usize]| -> Vec<String> {
        stdout(output)
            .lines()
            .map(|line| {
                let fields: Vec<&str> = line.split(',').collect();
                columns
                    .iter()
                    .map(|&c| fields[c - 1])
                    .collect::<Vec<_>>()
                    .join(",")
            })
            .collect()
    };
    let sweep = run(
        &[
            "sweep", "--layout", &drawing, "--built", &built, "--method", "exact", "--alpha",
            "0:90:90", "--theta", "30", "--phi", "0", "--dip", "70",
        ],
        "",
    );
    let budget = run(&budget_args(&drawing, &fixture, &[]), "");
    let housing = run(
        &[
            "housing",
            "--length",
            "30",
            "--diameter",
            "3",
            "--beta",
            "0:60:30",
        ],
        "",
    );
    for (command, lines) in [
        ("sweep", cut(&sweep, &[1, 5, 8, 9])),
        ("budget", cut(&budget, &[1, 2, 5, 7, 10])),
        ("housing", cut(&housing, &[1, 2, 3, 4])),
    ] {
        let help = stdout(&run(&[command, "--help"], ""));
        assert!(lines.len() >= 3, "{command}: {lines:?}");
        for line in lines {
            assert!(
                help.contains(&format!("    {line}\n")),
                "{command} --help lacks {line}"
            );
        }
    }
}
