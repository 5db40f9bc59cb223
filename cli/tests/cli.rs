//! The `fluxgate` binary's contract, driven through `std::process::Command`: flags, formats,
//! error paths and exit codes, and simulate → solve round trips checked against the model.
//!
//! Plain `std::process` rather than `assert_cmd`: spawning a binary, feeding stdin and
//! reading the output takes a dozen lines here, and the assertions read better as plain Rust.

mod common;

use std::fmt::Write as _;
use std::io::{Read, Write};
use std::path::PathBuf;
use std::process::{Command, Stdio};

use common::{
    BIN, angular_gap_deg, assert_usage_error, code, layout_file, number, run, stderr, stdout, table,
};

use fluxgate_model::{Angle, Field, Layout, Method, Orientation, Recovery, forward, survey};

/// A tilted layout with every deviation non-zero: the case the paper is about.
const TILTED: &str = r#"{"beta1": 40, "beta2": -35, "dbeta1": 0.5, "dbeta2": -0.3,
    "delta_x": 0.2, "delta_y": -0.4, "lambda": 0.15, "epsilon": -0.25}"#;

fn tilted_layout() -> Layout {
    Layout {
        beta1: Angle::from_degrees(40.0),
        beta2: Angle::from_degrees(-35.0),
        dbeta1: Angle::from_degrees(0.5),
        dbeta2: Angle::from_degrees(-0.3),
        delta_x: Angle::from_degrees(0.2),
        delta_y: Angle::from_degrees(-0.4),
        lambda: Angle::from_degrees(0.15),
        epsilon: Angle::from_degrees(-0.25),
        ..Layout::ORTHOGONAL
    }
}

fn tilted_file() -> String {
    layout_file("tilted", TILTED).display().to_string()
}

const SOLVE_HEADER: [&str; 6] = ["alpha", "theta", "phi", "dip", "toolface_mag", "error"];
const READINGS_HEADER: [&str; 6] = ["gx", "gy", "gz", "Fx", "Fy", "Fz"];

/// Readings for one orientation as a CSV line, from the model directly.
fn readings_line(layout: &Layout, alpha: f64, theta: f64, phi: f64, dip: f64) -> String {
    let readings = forward::simulate(
        &Orientation::from_degrees(alpha, theta, phi),
        &Field::from_dip_degrees(dip),
        layout,
    );
    readings.to_array().map(|x| x.to_string()).join(",")
}

// ---------------------------------------------------------------- help and flags

#[test]
fn help_documents_formats_conventions_exit_codes_and_examples() {
    let top = run(&["--help"], "");
    assert_eq!(code(&top), 0);
    let text = stdout(&top);
    for needle in [
        "fluxgate simulate --layout FILE",
        "fluxgate solve --layout FILE --method METHOD",
        "alpha,theta,phi,dip",
        "gx,gy,gz,Fx,Fy,Fz",
        "alpha,theta,phi,dip,toolface_mag,error",
        "DEGREES",
        "magnetic north",
        "north/east/down",
        "0 = vertical pointing down",
        "visir",
        "toolface",
        "magnetic dip",
        "[0, 360)",
        "EXIT STATUS",
        "usage error",
        "EXAMPLES",
        "line 1",
    ] {
        assert!(text.contains(needle), "--help lacks {needle:?}");
    }
    for key in fluxgate_model::LayoutKey::ALL {
        assert!(text.contains(key.name()), "--help lacks layout key {key}");
    }
    for method in Method::ALL {
        assert!(text.contains(method.name()), "--help lacks method {method}");
    }
    for line in text.lines() {
        assert!(line.chars().count() <= 100, "long help line: {line}");
    }
    // Every spelling gives the same text.
    for args in [&["-h"][..], &["help"]] {
        assert_eq!(stdout(&run(args, "")), text, "{args:?}");
    }
}

#[test]
fn subcommand_help() {
    let simulate = run(&["simulate", "--help"], "");
    assert_eq!(code(&simulate), 0);
    let text = stdout(&simulate);
    for needle in [
        "fluxgate simulate --layout FILE",
        "alpha,theta,phi,dip",
        "gx,gy,gz,Fx,Fy,Fz",
        "|G| = |M| = 1",
        "empty row",
        "EXIT STATUS",
        "CONVENTIONS",
        "LAYOUT FILE",
    ] {
        assert!(text.contains(needle), "simulate --help lacks {needle:?}");
    }
    let solve = run(&["solve", "-h"], "");
    assert_eq!(code(&solve), 0);
    let text = stdout(&solve);
    for needle in [
        "--method METHOD",
        "exact",
        "paper",
        "nominal",
        "orthogonal",
        "any consistent units",
        "exactly one row per input row",
        "vertical",
        "toolface_mag",
        "EXIT STATUS",
        "CONVENTIONS",
        "EXAMPLES",
    ] {
        assert!(text.contains(needle), "solve --help lacks {needle:?}");
    }
    assert_eq!(stdout(&run(&["help", "solve"], "")), text);
    // --help wins over everything else on the line, even a missing --layout.
    assert_eq!(
        stdout(&run(&["solve", "--method", "exact", "--help"], "")),
        text
    );
}

#[test]
fn version() {
    let output = run(&["--version"], "");
    assert_eq!(code(&output), 0);
    assert!(stdout(&output).starts_with("fluxgate "));
}

#[test]
fn bad_command_lines_are_usage_errors() {
    let layout = tilted_file();
    let l = layout.as_str();
    for (args, needle) in [
        (&[][..], "no command"),
        (&["frobnicate"], "unknown command `frobnicate`"),
        (&["--frobnicate"], "--frobnicate"),
        (&["help", "frobnicate"], "frobnicate"),
        (&["simulate"], "--layout"),
        (&["simulate", "--layout"], "--layout"),
        (
            &["simulate", "--layout", l, "--method", "exact"],
            "--method",
        ),
        (
            &["simulate", "--layout", l, "--layout", l],
            "more than once",
        ),
        (&["simulate", "--layout", l, "stray"], "stray"),
        (&["solve", "--layout", l], "--method"),
        (&["solve", "--method", "exact"], "--layout"),
        (&["solve", "--layout", l, "--method"], "--method"),
        // The FILE left out: named, not `unexpected argument "exact"`.
        (
            &["solve", "--layout", "--method", "exact"],
            "--layout: missing its FILE (the next argument, `--method`, is an option)",
        ),
        (
            &["solve", "--layout", l, "--method", "best"],
            "unknown method",
        ),
        (&["solve", "--layout", l, "--method", "Exact"], "`Exact`"),
        (
            &["solve", "--layout", l, "--method", "exact", "--fast"],
            "--fast",
        ),
    ] {
        let output = run(args, "gx,gy,gz,Fx,Fy,Fz\n0,0,1,1,0,0\n");
        assert_usage_error(&output, needle);
        assert!(stderr(&output).contains("usage:"), "{args:?}");
    }
}

#[test]
fn both_flag_spellings_work() {
    let layout = tilted_file();
    let input = format!(
        "gx,gy,gz,Fx,Fy,Fz\n{}\n",
        readings_line(&tilted_layout(), 10.0, 20.0, 30.0, 40.0)
    );
    let spaced = run(&["solve", "--layout", &layout, "--method", "exact"], &input);
    let joined = run(
        &["solve", &format!("--layout={layout}"), "--method=exact"],
        &input,
    );
    let reordered = run(&["solve", "--method", "exact", "--layout", &layout], &input);
    assert_eq!(code(&spaced), 0, "{}", stderr(&spaced));
    assert_eq!(spaced.stdout, joined.stdout);
    assert_eq!(spaced.stdout, reordered.stdout);
}

// ---------------------------------------------------------------- the layout file

#[test]
fn layout_file_errors() {
    let missing = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("no-such-layout.json");
    let missing = missing.display().to_string();
    let cases = [
        (missing.clone(), "cannot read the layout file".to_owned()),
        (
            layout_file("bad-json", "{\"beta1\": 40,")
                .display()
                .to_string(),
            "not valid JSON".to_owned(),
        ),
        (
            layout_file("not-object", "[40, -35]").display().to_string(),
            "expected a JSON object".to_owned(),
        ),
        (
            layout_file("unknown-key", r#"{"beta1": 40, "gamma": 1}"#)
                .display()
                .to_string(),
            "unknown key `gamma`".to_owned(),
        ),
        (
            layout_file("string-value", r#"{"beta2": "-35"}"#)
                .display()
                .to_string(),
            "`beta2` must be a number".to_owned(),
        ),
        (
            layout_file("null-value", r#"{"lambda": null}"#)
                .display()
                .to_string(),
            "`lambda` must be a number".to_owned(),
        ),
        (
            layout_file("degenerate", r#"{"beta1": 90}"#)
                .display()
                .to_string(),
            "degenerate layout: the F_x and F_z sensitivity axes are parallel".to_owned(),
        ),
    ];
    for (path, needle) in &cases {
        for args in [
            &["simulate", "--layout", path][..],
            &["solve", "--layout", path, "--method", "orthogonal"],
        ] {
            let output = run(args, "alpha,theta,phi,dip\n1,2,3,4\n");
            assert_usage_error(&output, needle);
            // The message names the file (its directory is in the path).
            assert!(
                stderr(&output).contains(path.as_str()),
                "{}",
                stderr(&output)
            );
        }
    }
}

#[test]
fn a_method_that_cannot_use_the_layout_is_a_usage_error() {
    // F_x as built is at 60° (β1 = 90° drawn, Δβ1 = −30°): invertible, but eq. (7) divides by
    // cos β1 = 0 and eq. (10) by k_x ≈ 0.5 (fine).
    let path = layout_file("nominal-breaks", r#"{"beta1": 90, "dbeta1": -30}"#);
    let path = path.display().to_string();
    let input = "gx,gy,gz,Fx,Fy,Fz\n0.5,0.5,0.7,0.3,0.2,0.9\n";
    let nominal = run(&["solve", "--layout", &path, "--method", "nominal"], input);
    assert_usage_error(&nominal, "the nominal method cannot be used");
    assert!(stderr(&nominal).contains("cos β1"), "{}", stderr(&nominal));
    for method in ["exact", "paper", "orthogonal"] {
        let output = run(&["solve", "--layout", &path, "--method", method], input);
        assert_eq!(code(&output), 0, "{method}: {}", stderr(&output));
    }
}

#[test]
fn missing_layout_keys_are_zero() {
    let partial = layout_file("partial", r#"{"beta1": 40, "beta2": -35}"#);
    let full = layout_file(
        "full-zeros",
        r#"{"beta1": 40, "beta2": -35, "dbeta1": 0, "dbeta2": 0, "delta_x": 0,
            "delta_y": 0, "lambda": 0, "epsilon": 0}"#,
    );
    let input = "alpha,theta,phi,dip\n12,34,56,78\n";
    let a = run(
        &["simulate", "--layout", &partial.display().to_string()],
        input,
    );
    let b = run(
        &["simulate", "--layout", &full.display().to_string()],
        input,
    );
    assert_eq!(code(&a), 0);
    assert_eq!(a.stdout, b.stdout);
    // And an empty object is the orthogonal sensor: F equals m.
    let empty = layout_file("empty", "{}");
    let output = run(
        &["simulate", "--layout", &empty.display().to_string()],
        input,
    );
    let (_, rows) = table(&output);
    let expected = forward::field_in_body(
        &Orientation::from_degrees(12.0, 34.0, 56.0),
        &Field::from_dip_degrees(78.0),
    )
    .components();
    let got = [3, 4, 5].map(|i| number(&rows[0][i]).to_bits());
    assert_eq!(got, expected.to_array().map(f64::to_bits));
}

// ---------------------------------------------------------------- simulate

#[test]
fn simulate_matches_the_model_exactly() {
    let layout = tilted_file();
    let angles = [
        (0.0, 0.0, 0.0, 0.0),
        (123.0, 37.0, 250.0, 70.0),
        (359.5, 179.0, 1.0, -60.0),
        (45.0, 90.0, 90.0, 89.0),
    ];
    let input: String = std::iter::once("alpha,theta,phi,dip".to_owned())
        .chain(angles.iter().map(|(a, t, f, d)| format!("{a},{t},{f},{d}")))
        .map(|l| l + "\n")
        .collect();
    let output = run(&["simulate", "--layout", &layout], &input);
    assert_eq!(code(&output), 0, "{}", stderr(&output));
    assert!(output.stderr.is_empty());
    let (header, rows) = table(&output);
    assert_eq!(header, READINGS_HEADER);
    assert_eq!(rows.len(), angles.len());
    for (row, &(a, t, f, d)) in rows.iter().zip(&angles) {
        let expected = readings_line(&tilted_layout(), a, t, f, d);
        let got: Vec<f64> = row.iter().map(|x| number(x)).collect();
        let expected: Vec<f64> = expected.split(',').map(number).collect();
        assert_eq!(got, expected, "bit-exact, full precision");
    }
    // No negative zero is printed.
    assert!(!stdout(&output).contains("-0.0,") && !stdout(&output).contains("-0.0\n"));
}

#[test]
fn simulate_bad_rows_are_empty_rows_named_on_stderr() {
    let layout = tilted_file();
    let input = "alpha,theta,phi,dip\n1,2,3,4\n5,x,7,8\n9,10,11\n1,2,NaN,4\n1,2,3,4\n";
    let output = run(&["simulate", "--layout", &layout], input);
    assert_eq!(code(&output), 1);
    let (_, rows) = table(&output);
    assert_eq!(rows.len(), 5);
    assert!(rows[0].iter().all(|x| !x.is_empty()));
    for row in &rows[1..4] {
        assert_eq!(row, &vec![String::new(); 6]);
    }
    assert_eq!(rows[0], rows[4]);
    let message = stderr(&output);
    assert!(
        message.contains("line 3, column theta: \"x\" is not a number"),
        "{message}"
    );
    assert!(message.contains("line 4, column dip: missing"), "{message}");
    assert!(message.contains("line 5, column phi"), "{message}");
    assert!(message.contains("3 of 5 rows"), "{message}");
}

#[test]
fn simulate_needs_its_columns() {
    let layout = tilted_file();
    let output = run(
        &["simulate", "--layout", &layout],
        "alpha,theta,dip\n1,2,3\n",
    );
    assert_usage_error(&output, "`phi`");
    let output = run(&["simulate", "--layout", &layout], "");
    assert_usage_error(&output, "empty");
}

// ---------------------------------------------------------------- solve

#[test]
fn solve_header_and_one_row_per_input_row() {
    let layout = tilted_file();
    let output = run(
        &["solve", "--layout", &layout, "--method", "exact"],
        "gx,gy,gz,Fx,Fy,Fz\n",
    );
    assert_eq!(code(&output), 0);
    assert_eq!(stdout(&output), "alpha,theta,phi,dip,toolface_mag,error\n");
}

#[test]
fn solve_needs_its_columns() {
    let layout = tilted_file();
    let args = ["solve", "--layout", &layout, "--method", "exact"];
    let output = run(&args, "gx,gy,gz,Fx,Fy\n1,2,3,4,5\n");
    assert_usage_error(&output, "lacks the required column `Fz`");
    let output = run(&args, "gx,gy,gz,fx,fy,fz\n1,2,3,4,5,6\n");
    assert_usage_error(&output, "columns `Fx`, `Fy`, `Fz`");
    let output = run(&args, "gx,gy,gz,Fx,Fy,Fz,gx\n1,2,3,4,5,6,7\n");
    assert_usage_error(&output, "more than once");
    let output = run(&args, "");
    assert_usage_error(&output, "empty");
}

#[test]
fn vertical_row_keeps_theta_dip_and_toolface() {
    let layout = tilted_file();
    // θ = 0: α and φ are not separately defined; α + φ = 100° is.
    let line = readings_line(&tilted_layout(), 70.0, 0.0, 30.0, 65.0);
    let output = run(
        &["solve", "--layout", &layout, "--method", "exact"],
        &format!("gx,gy,gz,Fx,Fy,Fz\n{line}\n"),
    );
    assert_eq!(code(&output), 1);
    let (_, rows) = table(&output);
    let row = &rows[0];
    assert_eq!(row[0], "", "alpha");
    assert_eq!(row[2], "", "phi");
    assert!(number(&row[1]).abs() < 1e-9, "theta {}", row[1]);
    assert!((number(&row[3]) - 65.0).abs() < 1e-9, "dip {}", row[3]);
    assert!(
        angular_gap_deg(number(&row[4]), 100.0) < 1e-9,
        "toolface {}",
        row[4]
    );
    assert!(row[5].contains("vertical"), "{}", row[5]);
    // The message holds commas, so the writer must have quoted it.
    assert!(row[5].contains(','));
    assert!(stdout(&output).contains("\"the tool is vertical"));
}

#[test]
fn due_north_prints_zero_not_negative_zero() {
    // Horizontal, pointing north, no roll, orthogonal sensor: east comes out as −0.0, so α is
    // atan2(−0.0, north) = −0.0 before wrapping (the model's wrap now drops the sign; the CLI
    // prints any −0.0, readings included, as "0.0" too).
    let layout = layout_file("orthogonal", "{}").display().to_string();
    let output = run(
        &["solve", "--layout", &layout, "--method", "exact"],
        "gx,gy,gz,Fx,Fy,Fz\n-1,0,0,-0.5,0,0.8660254037844386\n",
    );
    assert_eq!(code(&output), 0, "{}", stderr(&output));
    let (_, rows) = table(&output);
    assert_eq!(rows[0][0], "0.0");
    assert_eq!(rows[0][1], "90.0");
    assert_eq!(rows[0][2], "0.0");
    assert!(!stdout(&output).contains("-0.0"));
}

#[test]
fn nan_and_degenerate_rows_keep_their_place() {
    let layout = tilted_file();
    let good = readings_line(&tilted_layout(), 10.0, 20.0, 30.0, 40.0);
    let input = format!(
        "gx,gy,gz,Fx,Fy,Fz\n{good}\nNaN,0,1,0.1,0.2,0.3\n0,0,0,0.1,0.2,0.3\n0.1,0.2,0.9,inf,0,0\n{good}\n"
    );
    let output = run(&["solve", "--layout", &layout, "--method", "exact"], &input);
    assert_eq!(code(&output), 1);
    let (_, rows) = table(&output);
    assert_eq!(rows.len(), 5);
    assert_eq!(rows[0], rows[4]);
    assert_eq!(rows[0][5], "");
    for (row, needle) in rows[1..4].iter().zip([
        "line 3, column gx: \"NaN\" is not a finite number",
        "accelerometer readings are all zero",
        "line 5, column Fx: \"inf\" is not a finite number",
    ]) {
        assert!(row[..5].iter().all(String::is_empty), "{row:?}");
        assert!(row[5].contains(needle), "{row:?} lacks {needle}");
    }
    assert!(
        stderr(&output).contains("3 of 5 rows"),
        "{}",
        stderr(&output)
    );
    assert!(stderr(&output).contains("line 3"), "{}", stderr(&output));
}

#[test]
fn unparseable_rows_name_line_and_column() {
    let layout = tilted_file();
    let good = readings_line(&tilted_layout(), 10.0, 20.0, 30.0, 40.0);
    let input = format!(
        "gx,gy,gz,Fx,Fy,Fz\n{good}\n{good}\n1,2,abc,4,5,6\n1,2,3,,5,6\n1,2,3\n\"1,5\",2,3,4,5,6\n{good}\n"
    );
    let output = run(&["solve", "--layout", &layout, "--method", "exact"], &input);
    assert_eq!(code(&output), 1);
    let (_, rows) = table(&output);
    assert_eq!(rows.len(), 7, "one output row per input row");
    let errors: Vec<&str> = rows.iter().map(|r| r[5].as_str()).collect();
    assert_eq!(errors[0], "");
    assert_eq!(errors[1], "");
    assert_eq!(errors[2], "line 4, column gz: \"abc\" is not a number");
    assert_eq!(errors[3], "line 5, column Fx: empty, expected a number");
    assert!(
        errors[4].starts_with("line 6, column Fx: missing"),
        "{}",
        errors[4]
    );
    assert_eq!(errors[5], "line 7, column gx: \"1,5\" is not a number");
    assert_eq!(errors[6], "");
    for row in &rows[2..6] {
        assert!(row[..5].iter().all(String::is_empty), "{row:?}");
    }
    // The error with quotes inside was written CSV-quoted, quotes doubled.
    assert!(stdout(&output).contains(r#""line 7, column gx: ""1,5"" is not a number""#));
    assert!(stderr(&output).contains("first is on line 4"));
}

#[test]
fn line_numbers_count_every_line_of_the_file() {
    // CRLF endings, blank lines (skipped, still counted), a quoted note spanning lines, and
    // no newline at the end: the line named is where the row starts in the file.
    let layout = tilted_file();
    let input = "gx,gy,gz,Fx,Fy,Fz,note\r\n\
                 a,0,1,1,0,0,\r\n\
                 \r\n\
                 b,0,1,1,0,0,\"two\r\nlines\"\r\n\
                 \n\
                 \x20\x20\n\
                 c,0,1,1,0,0,\"x\ny\"\n\
                 d,0,1,1,0,0,";
    let output = run(&["solve", "--layout", &layout, "--method", "exact"], input);
    assert_eq!(code(&output), 1);
    let (_, rows) = table(&output);
    let errors: Vec<&str> = rows.iter().map(|r| r[5].as_str()).collect();
    // A row that runs over lines is named for that first (as `qc` names it), whatever else
    // is wrong with it.
    let runs = |line: u32| {
        format!(
            "line {line}: a quoted field runs over 1 line break (a `\"` without its closing \
             `\"`?); numbers need no quotes, and every row is one line"
        )
    };
    assert_eq!(
        errors,
        [
            "line 2, column gx: \"a\" is not a number",
            &runs(4),
            &runs(8),
            "line 10, column gx: \"d\" is not a number",
        ]
    );
    // CRLF input solves like LF input.
    let good = readings_line(&tilted_layout(), 10.0, 20.0, 30.0, 40.0);
    let lf = run(
        &["solve", "--layout", &layout, "--method", "exact"],
        &format!("gx,gy,gz,Fx,Fy,Fz\n{good}\n"),
    );
    let crlf = run(
        &["solve", "--layout", &layout, "--method", "exact"],
        &format!("gx,gy,gz,Fx,Fy,Fz\r\n{good}\r\n"),
    );
    assert_eq!(code(&crlf), 0, "{}", stderr(&crlf));
    assert_eq!(lf.stdout, crlf.stdout);
}

#[test]
fn extra_columns_are_ignored_and_order_does_not_matter() {
    let layout = tilted_file();
    let model = tilted_layout();
    let lines: Vec<String> = [(10.0, 20.0, 30.0, 40.0), (200.0, 95.0, 300.0, -20.0)]
        .iter()
        .map(|&(a, t, f, d)| readings_line(&model, a, t, f, d))
        .collect();
    let plain: String = std::iter::once("gx,gy,gz,Fx,Fy,Fz".to_owned())
        .chain(lines.iter().cloned())
        .map(|l| l + "\n")
        .collect();
    // Shuffled, with extra columns before, between and after, and blanks around names.
    let shuffled: String = std::iter::once("depth, Fz ,gx,note,Fy,gz,Fx,gy,tail".to_owned())
        .chain(lines.iter().enumerate().map(|(i, l)| {
            let v: Vec<&str> = l.split(',').collect();
            format!(
                "{},{},{},\"a, note\",{},{},{},{},x",
                1000 + i,
                v[5],
                v[0],
                v[4],
                v[2],
                v[3],
                v[1]
            )
        }))
        .map(|l| l + "\n")
        .collect();
    let args = ["solve", "--layout", &layout, "--method", "exact"];
    let a = run(&args, &plain);
    let b = run(&args, &shuffled);
    assert_eq!(code(&a), 0, "{}", stderr(&a));
    assert_eq!(code(&b), 0, "{}", stderr(&b));
    assert_eq!(stdout(&a), stdout(&b));
    // simulate finds its columns by name too.
    let sim_plain = run(
        &["simulate", "--layout", &layout],
        "alpha,theta,phi,dip\n10,20,30,40\n",
    );
    let sim_shuffled = run(
        &["simulate", "--layout", &layout],
        "dip,id,phi,alpha,theta\n40,7,30,10,20\n",
    );
    assert_eq!(sim_plain.stdout, sim_shuffled.stdout);
}

#[test]
fn solve_is_scale_free() {
    let layout = tilted_file();
    let line = readings_line(&tilted_layout(), 222.0, 61.0, 17.0, 55.0);
    let v: Vec<f64> = line.split(',').map(number).collect();
    let scaled = format!(
        "{},{},{},{},{},{}",
        v[0] * 9.81,
        v[1] * 9.81,
        v[2] * 9.81,
        v[3] * 50_000.0,
        v[4] * 50_000.0,
        v[5] * 50_000.0
    );
    let args = ["solve", "--layout", &layout, "--method", "exact"];
    let (_, unit) = table(&run(&args, &format!("gx,gy,gz,Fx,Fy,Fz\n{line}\n")));
    let (_, big) = table(&run(&args, &format!("gx,gy,gz,Fx,Fy,Fz\n{scaled}\n")));
    for i in 0..5 {
        assert!(
            angular_gap_deg(number(&unit[0][i]), number(&big[0][i])) < 1e-9,
            "{unit:?} vs {big:?}"
        );
    }
}

#[test]
fn methods_differ_as_the_model_says() {
    // On the tilted layout, each method's output is what the model's Recovery gives;
    // only `exact` gets the truth back.
    let layout = tilted_file();
    let model = tilted_layout();
    let (alpha, theta, phi, dip) = (123.0, 37.0, 250.0, 70.0);
    let line = readings_line(&model, alpha, theta, phi, dip);
    let input = format!("gx,gy,gz,Fx,Fy,Fz\n{line}\n");
    let readings = forward::simulate(
        &Orientation::from_degrees(alpha, theta, phi),
        &Field::from_dip_degrees(dip),
        &model,
    );
    let mut azimuths = Vec::new();
    for method in Method::ALL {
        let output = run(
            &["solve", "--layout", &layout, "--method", method.name()],
            &input,
        );
        assert_eq!(code(&output), 0, "{method}: {}", stderr(&output));
        let (header, rows) = table(&output);
        assert_eq!(header, SOLVE_HEADER);
        let expected = survey(&readings, &Recovery::new(method, &model).unwrap()).unwrap();
        let got = number(&rows[0][0]);
        // Bit for bit: the CLI prints what the model computes, at full precision.
        assert_eq!(
            got.to_bits(),
            expected.azimuth.full_turn_degrees().to_bits(),
            "{method}"
        );
        assert_eq!(
            number(&rows[0][3]).to_bits(),
            expected.dip.degrees().to_bits(),
            "{method}"
        );
        azimuths.push(got);
    }
    assert!(
        angular_gap_deg(azimuths[3], alpha) < 1e-9,
        "exact: {azimuths:?}"
    );
    assert!(
        angular_gap_deg(azimuths[0], alpha) > 1.0,
        "orthogonal: {azimuths:?}"
    );
}

// ---------------------------------------------------------------- round trips

/// Deterministic, well-spread orientations: a small linear congruential generator.
fn orientations(n: usize) -> Vec<(f64, f64, f64, f64)> {
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut next = move || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..n)
        .map(|_| {
            (
                360.0 * next(),
                1.0 + 178.0 * next(),
                360.0 * next(),
                -85.0 + 170.0 * next(),
            )
        })
        .collect()
}

fn angles_csv(angles: &[(f64, f64, f64, f64)]) -> String {
    let mut text = String::from("alpha,theta,phi,dip\n");
    for (a, t, f, d) in angles {
        writeln!(text, "{a},{t},{f},{d}").unwrap();
    }
    text
}

fn assert_recovered(rows: &[Vec<String>], angles: &[(f64, f64, f64, f64)], tolerance_deg: f64) {
    assert_eq!(rows.len(), angles.len());
    let mut worst = 0.0_f64;
    for (row, &(a, t, f, d)) in rows.iter().zip(angles) {
        assert_eq!(row[5], "", "unexpected error for {a},{t},{f},{d}");
        let gaps = [
            angular_gap_deg(number(&row[0]), a),
            (number(&row[1]) - t).abs(),
            angular_gap_deg(number(&row[2]), f),
            (number(&row[3]) - d).abs(),
            angular_gap_deg(number(&row[4]), a + f),
        ];
        for (gap, name) in gaps.iter().zip(SOLVE_HEADER) {
            assert!(
                *gap < tolerance_deg,
                "{name} off by {gap}° for {a},{t},{f},{d}"
            );
        }
        for (i, range_end) in [(0, 360.0), (2, 360.0), (4, 360.0)] {
            let x = number(&row[i]);
            assert!(
                (0.0..range_end).contains(&x),
                "{} = {x} out of [0, 360)",
                SOLVE_HEADER[i]
            );
        }
        worst = gaps.into_iter().fold(worst, f64::max);
    }
    eprintln!(
        "worst round-trip error over {} rows: {worst:e}°",
        rows.len()
    );
}

#[test]
fn simulate_then_solve_recovers_the_angles_exactly() {
    let layout = tilted_file();
    let mut angles = orientations(500);
    // And some awkward ones: near (not at) vertical, near horizontal, near the wrap of α.
    angles.extend([
        (359.999_999, 0.01, 0.000_001, 10.0),
        (0.000_001, 179.99, 359.999_999, -10.0),
        (180.0, 90.0, 180.0, 0.0),
        (90.0, 45.0, 270.0, 84.0),
    ]);
    let simulated = run(&["simulate", "--layout", &layout], &angles_csv(&angles));
    assert_eq!(code(&simulated), 0, "{}", stderr(&simulated));
    let solved = run(
        &["solve", "--layout", &layout, "--method", "exact"],
        &stdout(&simulated),
    );
    assert_eq!(code(&solved), 0, "{}", stderr(&solved));
    let (header, rows) = table(&solved);
    assert_eq!(header, SOLVE_HEADER);
    assert_recovered(&rows, &angles, 1e-9);
}

#[test]
fn a_reader_that_stops_early_ends_the_stream_quietly() {
    // `fluxgate simulate … | head -1`: once stdout is closed the command stops with status 1,
    // without a panic or a message, and without reading the rest of its input.
    let layout = tilted_file();
    let input = angles_csv(&orientations(20_000));
    let mut child = Command::new(BIN)
        .args(["simulate", "--layout", &layout])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut feed = child.stdin.take().unwrap();
    // The feeder may see a broken pipe itself when the command stops early.
    let feeder = std::thread::spawn(move || {
        let _ = feed.write_all(input.as_bytes());
    });
    let mut first = [0_u8; 17];
    child.stdout.take().unwrap().read_exact(&mut first).unwrap();
    assert_eq!(&first, b"gx,gy,gz,Fx,Fy,Fz");
    // stdout is dropped here: the pipe is closed.
    let output = child.wait_with_output().unwrap();
    feeder.join().unwrap();
    assert_eq!(code(&output), 1);
    assert!(output.stderr.is_empty(), "{}", stderr(&output));
}

/// A stderr that cannot be written (`2>/dev/full`, or a pipe whose reader has gone: `2>&1 |
/// head -c 300`) loses the message, not the exit status: `eprintln!` panicked (status 101).
#[cfg(target_os = "linux")]
#[test]
fn a_stderr_that_cannot_be_written_keeps_the_exit_status() {
    let layout = tilted_file();
    for (args, stdin, status) in [
        (vec!["bogus"], "", 2),
        (
            vec![
                "solve",
                "--layout",
                "/nonexistent.json",
                "--method",
                "exact",
            ],
            "",
            2,
        ),
        // Rows that fail: the summary line on stderr, status 1.
        (
            vec!["solve", "--layout", &layout, "--method", "exact"],
            "gx,gy,gz,Fx,Fy,Fz\n1,x,0,0,0,0\n",
            1,
        ),
    ] {
        let full = std::fs::OpenOptions::new()
            .write(true)
            .open("/dev/full")
            .unwrap();
        let mut child = Command::new(BIN)
            .args(&args)
            .stdin(Stdio::piped())
            .stdout(Stdio::null())
            .stderr(full)
            .spawn()
            .unwrap();
        let _ = child.stdin.take().unwrap().write_all(stdin.as_bytes());
        let done = child.wait().unwrap();
        assert_eq!(done.code(), Some(status), "{args:?}");
    }
}

#[test]
fn a_hundred_thousand_rows_stream_through_simulate_and_solve() {
    const N: usize = 100_000;
    let layout = tilted_file();
    let angles = orientations(N);
    let input = angles_csv(&angles);

    // simulate | solve, as two processes joined by a pipe.
    let mut simulate = Command::new(BIN)
        .args(["simulate", "--layout", &layout])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    let solve = Command::new(BIN)
        .args(["solve", "--layout", &layout, "--method", "exact"])
        .stdin(simulate.stdout.take().unwrap())
        .stdout(Stdio::piped())
        .spawn()
        .unwrap();
    let mut feed = simulate.stdin.take().unwrap();
    let feeder = std::thread::spawn(move || feed.write_all(input.as_bytes()).unwrap());
    let mut text = String::new();
    let mut solve = solve;
    solve
        .stdout
        .take()
        .unwrap()
        .read_to_string(&mut text)
        .unwrap();
    feeder.join().unwrap();
    assert!(simulate.wait().unwrap().success());
    assert!(solve.wait().unwrap().success());

    let mut reader = csv::Reader::from_reader(text.as_bytes());
    assert_eq!(reader.headers().unwrap(), SOLVE_HEADER.as_slice());
    let rows: Vec<Vec<String>> = reader
        .records()
        .map(|r| r.unwrap().iter().map(str::to_owned).collect())
        .collect();
    assert_eq!(rows.len(), N);
    assert_recovered(&rows, &angles, 1e-9);
}

#[test]
fn many_chunks_with_bad_rows_read_as_the_csv_crate_reads() {
    // 60 000 rows (about 50 chunks of the pipeline), bad rows spread over them, read the fast
    // way (a plain header) and the csv crate's way (the same header with a quoted name,
    // which sends the whole input through the csv crate): the same bytes, exit status and
    // message, and the rows in input order.
    let layout = tilted_layout();
    let file = tilted_file();
    let mut body = String::new();
    let mut bad = Vec::new();
    for i in 0..60_000_u32 {
        let line = u64::from(i) + 2;
        match i % 4999 {
            17 => {
                body.push_str("0.1,0.2,oops,1,2,3\n");
                bad.push(line);
            }
            18 => {
                body.push_str("0.1,0.2\n");
                bad.push(line);
            }
            _ => {
                let f = f64::from(i);
                body.push_str(&readings_line(
                    &layout,
                    f * 0.37 % 360.0,
                    1.0 + f * 0.11 % 178.0,
                    f * 0.53 % 360.0,
                    40.0,
                ));
                body.push('\n');
            }
        }
    }
    let fast = run(
        &["solve", "--layout", &file, "--method", "exact"],
        &format!("gx,gy,gz,Fx,Fy,Fz\n{body}"),
    );
    let by_csv = run(
        &["solve", "--layout", &file, "--method", "exact"],
        &format!("\"gx\",gy,gz,Fx,Fy,Fz\n{body}"),
    );
    assert_eq!(code(&fast), 1);
    assert_eq!(code(&by_csv), 1);
    assert_eq!(stderr(&fast), stderr(&by_csv));
    assert_eq!(
        stderr(&fast).trim_end(),
        format!(
            "fluxgate solve: {} of 60000 rows have an error (see the `error` column); the first \
             is on line {}",
            bad.len(),
            bad[0]
        )
    );
    assert!(fast.stdout == by_csv.stdout, "the two ways differ");
    let (_, rows) = table(&fast);
    assert_eq!(rows.len(), 60_000);
    for &line in &bad {
        let error = &rows[usize::try_from(line).unwrap() - 2][5];
        assert!(
            error.starts_with(&format!("line {line}, column ")),
            "{line}: {error}"
        );
    }
    // In order: row k is orientation k (its α back to 1e-6°).
    for (k, row) in rows
        .iter()
        .enumerate()
        .filter(|(k, _)| !matches!(k % 4999, 17 | 18))
    {
        let alpha = (k as f64 * 0.37) % 360.0;
        assert!(
            angular_gap_deg(number(&row[0]), alpha) < 1e-6,
            "row {k}: {row:?}"
        );
    }
}
