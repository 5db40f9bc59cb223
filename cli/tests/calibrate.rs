//! `fluxgate calibrate`: stations simulated from a known build come back as that build (to
//! 1e-9°), the fitted file solves the stand's readings exactly, the JSON report has its
//! fields, and bad input is a usage error that names the problem.

mod common;

use common::{assert_usage_error, code, layout_file, run, stderr, stdout};
use fluxgate_review::layout_file as file;

const NOMINAL: &str = r#"{"beta1": 35, "beta2": 35}"#;
const BUILT: &str = r#"{"beta1": 35, "beta2": 35, "dbeta1": 0.8, "dbeta2": -0.5,
    "delta_x": 0.3, "delta_y": -0.4, "lambda": 0.2, "epsilon": 0.35, "bias_x": 0.004,
    "bias_y": -0.003, "bias_z": 0.002, "scale_x": 1.006, "scale_y": 0.996, "scale_z": 1.003}"#;

/// 24 stations of a stand (θ 30°, 90°, 150°; eight toolfaces each) with the readings the
/// built sensor gives there, as `alpha,theta,phi,dip,gx,…,Fz`.
fn stations(built: &str) -> String {
    let mut plan = vec!["alpha,theta,phi,dip".to_owned()];
    for (t, theta) in [30, 90, 150].into_iter().enumerate() {
        for k in 0..8 {
            plan.push(format!(
                "{},{theta},{},60",
                (20 + 45 * k + 15 * t) % 360,
                45 * k
            ));
        }
    }
    let plan = plan.join("\n") + "\n";
    let layout = layout_file("calibrate-built", built).display().to_string();
    let out = run(&["simulate", "--layout", &layout], &plan);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    common::paste(&plan, &stdout(&out))
}

#[test]
fn a_known_build_comes_back_and_solves_its_stand_exactly() {
    let nominal = layout_file("calibrate-nominal", NOMINAL)
        .display()
        .to_string();
    let input = stations(BUILT);
    let out = run(&["calibrate", "--layout", &nominal], &input);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let fitted = file::parse(&stdout(&out)).expect("a layout file solve accepts");
    let built = file::parse(BUILT).unwrap();
    let (f, b) = (file::to_json(&fitted), file::to_json(&built));
    let (f, b): (serde_json::Value, serde_json::Value) = (
        serde_json::from_str(&f).unwrap(),
        serde_json::from_str(&b).unwrap(),
    );
    for (key, want) in b.as_object().unwrap() {
        let got = f[key].as_f64().unwrap();
        assert!(
            (got - want.as_f64().unwrap()).abs() < 1e-9,
            "{key}: {got} vs {want}"
        );
    }
    let report = stderr(&out);
    assert!(
        report.contains("24 stations, 12 terms") && report.contains("converged"),
        "{report}"
    );
    assert!(
        report.contains("dbeta1") && report.contains("no outliers"),
        "{report}"
    );
    // The fitted file makes the stand's readings give the stand's angles back.
    let fitted_path = layout_file("calibrate-fitted", &stdout(&out))
        .display()
        .to_string();
    let readings: String = input
        .lines()
        .map(|l| l.split(',').skip(4).collect::<Vec<_>>().join(",") + "\n")
        .collect();
    let solved = run(
        &["solve", "--layout", &fitted_path, "--method", "exact"],
        &readings,
    );
    assert_eq!(code(&solved), 0, "{}", stderr(&solved));
    for (row, station) in stdout(&solved).lines().skip(1).zip(input.lines().skip(1)) {
        let theta: f64 = row.split(',').nth(1).unwrap().parse().unwrap();
        let want: f64 = station.split(',').nth(1).unwrap().parse().unwrap();
        assert!((theta - want).abs() < 1e-9, "{row} vs {station}");
    }
}

#[test]
fn the_json_report_has_its_fields() {
    let nominal = layout_file("calibrate-nominal-json", NOMINAL)
        .display()
        .to_string();
    let report = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("calibrate-report-{}.json", std::process::id()));
    let report_arg = report.display().to_string();
    let out = run(
        &[
            "calibrate",
            "--layout",
            &nominal,
            "--fit",
            "dbeta1,bias_z,gscale_x",
            "--report",
            &report_arg,
            "--report-format",
            "json",
        ],
        &stations(BUILT),
    );
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    assert!(out.stderr.is_empty(), "the report went to the file");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&report).unwrap()).unwrap();
    assert_eq!(json["mode"], "stand");
    assert_eq!(json["stations"], 24);
    assert_eq!(json["parameters"].as_object().unwrap().len(), 3);
    for key in [
        "iterations",
        "converged",
        "residual_rms",
        "correlations",
        "outliers",
    ] {
        assert!(!json[key].is_null(), "{key}");
    }
    let p = &json["parameters"]["gscale_x"];
    assert_eq!(p["nominal"], 1.0);
    assert!(
        p["sigma"].as_f64().unwrap() > 0.0,
        "the other terms are not fitted: a residual"
    );
    assert_eq!(json["correlations"].as_array().unwrap().len(), 3);
}

#[test]
fn bad_input_is_named() {
    let nominal = layout_file("calibrate-nominal-bad", NOMINAL)
        .display()
        .to_string();
    let good = stations(BUILT);
    let two: String = good.lines().take(3).map(|l| l.to_owned() + "\n").collect();
    let out = run(
        &[
            "calibrate",
            "--layout",
            &nominal,
            "--fit",
            "dbeta1,dbeta2,delta_x,delta_y,lambda,epsilon,bias_x,bias_y,bias_z,scale_x,scale_y,scale_z,gbias_x",
        ],
        &two,
    );
    assert_usage_error(&out, "2 stations give 12 readings, fewer than the 13 terms");
    let mut broken: Vec<String> = good.lines().map(str::to_owned).collect();
    broken[5] = broken[5].replacen(",60,", ",sixty,", 1);
    let out = run(
        &["calibrate", "--layout", &nominal],
        &(broken.join("\n") + "\n"),
    );
    assert_usage_error(&out, "line 6, column dip: `sixty` is not a number");
    let out = run(
        &["calibrate", "--layout", &nominal],
        "alpha,theta,phi,gx,gy,gz,Fx,Fy,Fz\n",
    );
    assert_usage_error(&out, "no `dip` column");
    let out = run(
        &["calibrate", "--layout", &nominal, "--fit", "beta1"],
        &good,
    );
    assert_usage_error(&out, "`beta1` is not a term the fit can estimate");
    let out = run(
        &["calibrate", "--layout", &nominal, "--mode", "field"],
        &good,
    );
    assert_usage_error(&out, "--mode field needs --dip D");
    let out = run(&["calibrate", "--layout", &nominal, "--dip", "60"], &good);
    assert_usage_error(&out, "are for --mode field");
    let far: String = good.replace(",60,", ",95,");
    let out = run(&["calibrate", "--layout", &nominal], &far);
    assert_usage_error(&out, "station 1: the dip 95 is outside -90 to 90 degrees");
    // θ = 200 is what `simulate` refuses in a row: a station there is a mistake too.
    let theta = good
        .lines()
        .next()
        .and_then(|h| h.split(',').position(|c| c == "theta"))
        .expect("a theta column");
    let upside: String = good
        .lines()
        .enumerate()
        .map(|(i, line)| {
            let mut cells: Vec<&str> = line.split(',').collect();
            if i == 2 {
                cells[theta] = "200";
            }
            cells.join(",") + "\n"
        })
        .collect();
    let out = run(&["calibrate", "--layout", &nominal], &upside);
    assert_usage_error(
        &out,
        "station 2: the zenith angle 200 is outside 0 to 180 degrees",
    );
}

#[test]
fn the_field_mode_finds_the_build_without_the_orientations() {
    let nominal = layout_file("calibrate-nominal-field", NOMINAL)
        .display()
        .to_string();
    // Forty stations at orientations the fit is not told (a fixed scatter), dip 60°.
    let mut plan = vec!["alpha,theta,phi,dip".to_owned()];
    for k in 0..40_u32 {
        let k = f64::from(k);
        plan.push(format!(
            "{},{},{},60",
            (k * 137.5) % 360.0,
            10.0 + (k * 61.8) % 160.0,
            (k * 97.3) % 360.0
        ));
    }
    let plan = plan.join("\n") + "\n";
    let built = layout_file("calibrate-built-field", BUILT)
        .display()
        .to_string();
    let readings = run(&["simulate", "--layout", &built], &plan);
    assert_eq!(code(&readings), 0, "{}", stderr(&readings));
    for fit_dip in [false, true] {
        let mut args = vec![
            "calibrate",
            "--layout",
            &nominal,
            "--mode",
            "field",
            "--dip",
        ];
        if fit_dip {
            args.extend(["55", "--fit", "dbeta1,dbeta2,delta_x,delta_y,lambda,epsilon,bias_x,bias_y,bias_z,scale_x,scale_y,scale_z,dip"]);
        } else {
            args.push("60");
        }
        args.extend(["--report-format", "json"]);
        let out = run(&args, &stdout(&readings));
        assert_eq!(code(&out), 0, "{}", stderr(&out));
        let fitted = file::parse(&stdout(&out)).unwrap();
        let built = file::parse(BUILT).unwrap();
        assert!((fitted.dbeta1.degrees() - built.dbeta1.degrees()).abs() < 1e-8);
        assert!((fitted.channels.fluxgate_scale.y - 0.996).abs() < 1e-10);
        let report: serde_json::Value = serde_json::from_str(&stderr(&out)).unwrap();
        assert_eq!(report["mode"], "field");
        if fit_dip {
            assert!(
                (report["dip"]["estimate"].as_f64().unwrap() - 60.0).abs() < 1e-8,
                "{report}"
            );
        }
    }
}

#[test]
fn a_term_held_fixed_comes_back_exactly_as_given() {
    let nominal = layout_file("calibrate-fixed", r#"{"beta1": 30, "beta2": 35.7}"#)
        .display()
        .to_string();
    let out = run(&["calibrate", "--layout", &nominal], &stations(BUILT));
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let text = stdout(&out);
    assert!(text.contains("\"beta1\": 30.0,"), "{text}");
    assert!(text.contains("\"beta2\": 35.7,"), "{text}");
}

#[test]
fn no_degree_of_freedom_left_or_an_overflowing_fit_is_a_usage_error() {
    let nominal = layout_file("calibrate-dof", NOMINAL).display().to_string();
    // Four stations: twelve fluxgate readings for the twelve fluxgate terms.
    let four: String = stations(BUILT)
        .lines()
        .take(5)
        .flat_map(|l| [l, "\n"])
        .collect();
    let out = run(&["calibrate", "--layout", &nominal], &four);
    assert_usage_error(
        &out,
        "sigma cannot be estimated: the 12 fluxgate readings leave no degrees of freedom",
    );
    let five: String = stations(BUILT)
        .lines()
        .take(6)
        .flat_map(|l| [l, "\n"])
        .collect();
    let out = run(&["calibrate", "--layout", &nominal], &five);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    assert!(stderr(&out).contains("fluxgate noise"), "{}", stderr(&out));
    // One station read at 1e300: refused by name, not "converged" with every sigma inf.
    let mut rows: Vec<String> = stations(BUILT).lines().map(str::to_owned).collect();
    rows[3] = "20,30,90,60,1e300,1e300,1e300,1e300,1e300,1e300".to_owned();
    let out = run(
        &["calibrate", "--layout", &nominal],
        &(rows.join("\n") + "\n"),
    );
    assert_usage_error(&out, "station 3: reading gx = 1e300 is far outside");
}

#[test]
fn the_report_gives_each_sensors_noise() {
    let nominal = layout_file("calibrate-noise", NOMINAL)
        .display()
        .to_string();
    let out = run(
        &["calibrate", "--layout", &nominal, "--report-format", "json"],
        &stations(BUILT),
    );
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let report: serde_json::Value = serde_json::from_str(&stderr(&out)).expect("json");
    let noise = report["noise"].as_array().expect("noise");
    assert_eq!(
        noise.len(),
        1,
        "only the fluxgates' terms are fitted: {noise:?}"
    );
    assert_eq!(noise[0]["sensor"], "fluxgate");
    assert_eq!(noise[0]["dof"].as_f64().map(f64::round), Some(60.0));
}

/// Calibration in units (issue 19): the same stand written as an MWD tool writes it (mg and
/// nT, y axes inverted) fits to the same build as the normalised file, the report gives each
/// bias in nT and mg too, and readings in units without a reference are named.
#[test]
fn a_stand_in_a_tools_units_fits_the_same_build() {
    let profile = layout_file(
        "calibrate-profile",
        r#"{"gravity": {"columns": ["GX", "GY", "GZ"], "signs": [1, -1, 1], "unit": "mg"},
            "field": {"columns": ["HX", "HY", "HZ"], "signs": [1, -1, 1], "unit": "nT"}}"#,
    );
    let p = profile.to_str().unwrap();
    let built = layout_file("calibrate-built-units", BUILT)
        .display()
        .to_string();
    let nominal = layout_file("calibrate-nominal-units", NOMINAL)
        .display()
        .to_string();
    let normalised = stations(BUILT);
    let plan: String = normalised
        .lines()
        .map(|l| l.split(',').take(4).collect::<Vec<_>>().join(",") + "\n")
        .collect();
    let magnitudes = ["--field-total", "51200", "--gravity", "9.81"];
    let mut simulate = vec!["simulate", "--layout", &built, "--profile", p];
    simulate.extend(magnitudes);
    let readings = run(&simulate, &plan);
    assert_eq!(code(&readings), 0, "{}", stderr(&readings));
    let in_units = common::paste(&plan, &stdout(&readings));
    assert!(in_units.starts_with("alpha,theta,phi,dip,GX,GY,GZ,HX,HY,HZ\n"));
    let mut calibrate = vec!["calibrate", "--layout", &nominal, "--profile", p];
    calibrate.extend(magnitudes);
    let out = run(&calibrate, &in_units);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let plain = run(&["calibrate", "--layout", &nominal], &normalised);
    let (a, b): (serde_json::Value, serde_json::Value) = (
        serde_json::from_str(&stdout(&out)).unwrap(),
        serde_json::from_str(&stdout(&plain)).unwrap(),
    );
    for (key, want) in b.as_object().unwrap() {
        let got = a[key].as_f64().unwrap();
        assert!(
            (got - want.as_f64().unwrap()).abs() < 1e-9,
            "{key}: {got} vs {want}"
        );
    }
    // bias_x 0.004 of 51 200 nT is 204.8 nT.
    let report = stderr(&out);
    assert!(report.contains("biases in the profile's units"), "{report}");
    assert!(report.contains("bias_x   +204.80 nT"), "{report}");
    // The JSON report carries the same.
    let mut json = calibrate.clone();
    json.extend(["--report-format", "json"]);
    let out = run(&json, &in_units);
    let report: serde_json::Value = serde_json::from_str(&stderr(&out)).unwrap();
    let bias = &report["parameters"]["bias_y"]["in_unit"];
    assert_eq!(bias["unit"], "nT");
    assert!(
        (bias["estimate"].as_f64().unwrap() + 0.003 * 51_200.0).abs() < 1e-6,
        "{bias}"
    );
    // In units without the reference: named.
    assert_usage_error(
        &run(
            &["calibrate", "--layout", &nominal, "--profile", p],
            &in_units,
        ),
        "give --place LAT,LON,ALT_KM,DATE or --field-total NT",
    );
}
