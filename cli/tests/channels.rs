//! Bias and scale through the command line: a layout file's channel terms reach `simulate`
//! (the readings carry them) and `solve` (it undoes them), so the round trip is exact with
//! them and off without them; an unusable scale is a usage error that names it.

mod common;

use common::{angular_gap_deg, assert_usage_error, code, layout_file, number, run, stderr, table};

const BIASED: &str = r#"{"beta1": 40, "beta2": -35, "dbeta1": 0.5, "lambda": 0.15,
    "bias_x": 0.0014, "bias_y": -0.002, "bias_z": 0.001, "scale_x": 1.0016, "scale_y": 0.998,
    "scale_z": 1.001, "gbias_x": 0.0004, "gbias_y": -0.0004, "gbias_z": 0.0002,
    "gscale_x": 1.0005, "gscale_y": 0.9995, "gscale_z": 1.0003}"#;

const AS_DRAWN: &str = r#"{"beta1": 40, "beta2": -35, "dbeta1": 0.5, "lambda": 0.15}"#;

fn readings(layout: &str, input: &str) -> String {
    let out = run(&["simulate", "--layout", layout], input);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    String::from_utf8(out.stdout).expect("UTF-8")
}

#[test]
fn solve_undoes_the_channels_the_layout_file_gives() {
    let biased = layout_file("biased", BIASED).display().to_string();
    let drawn = layout_file("biased-drawn", AS_DRAWN).display().to_string();
    let angles = [
        (123.0, 37.0, 250.0, 70.0),
        (10.0, 80.0, 20.0, 60.0),
        (300.0, 120.0, 5.0, -40.0),
    ];
    let input: String = std::iter::once("alpha,theta,phi,dip".to_owned())
        .chain(angles.iter().map(|(a, t, f, d)| format!("{a},{t},{f},{d}")))
        .map(|l| l + "\n")
        .collect();
    let with = readings(&biased, &input);
    let without = readings(&drawn, &input);
    assert_ne!(with, without, "the channel terms change the readings");
    let solved = run(&["solve", "--layout", &biased, "--method", "exact"], &with);
    assert_eq!(code(&solved), 0, "{}", stderr(&solved));
    let (header, rows) = table(&solved);
    let alpha = header
        .iter()
        .position(|h| h == "alpha")
        .expect("alpha column");
    let theta = header
        .iter()
        .position(|h| h == "theta")
        .expect("theta column");
    for (row, &(a, t, _, _)) in rows.iter().zip(&angles) {
        assert!(angular_gap_deg(number(&row[alpha]), a) < 1e-9, "{row:?}");
        assert!((number(&row[theta]) - t).abs() < 1e-9, "{row:?}");
    }
    // The same readings solved by an instrument that ignores its channels are off.
    let ignorant = run(&["solve", "--layout", &drawn, "--method", "exact"], &with);
    let (_, rows) = table(&ignorant);
    let worst = rows
        .iter()
        .zip(&angles)
        .map(|(row, &(a, ..))| angular_gap_deg(number(&row[alpha]), a))
        .fold(0.0, f64::max);
    assert!(worst > 0.01, "{worst}");
}

#[test]
fn an_unusable_scale_is_named() {
    let dead = layout_file("dead-channel", r#"{"scale_y": 0}"#)
        .display()
        .to_string();
    let out = run(
        &["solve", "--layout", &dead, "--method", "exact"],
        "gx,gy,gz,Fx,Fy,Fz\n0,0,1,1,0,0\n",
    );
    assert_usage_error(&out, "scale_y");
    let unknown = layout_file("gain", r#"{"gain_x": 1}"#)
        .display()
        .to_string();
    let out = run(
        &["solve", "--layout", &unknown, "--method", "exact"],
        "gx,gy,gz,Fx,Fy,Fz\n0,0,1,1,0,0\n",
    );
    assert_usage_error(&out, "gscale_z");
}
