//! Inputs that used to slip through (issue 15): values outside their range, quoted line
//! breaks, endless lines, oversized files, layout files that the model took but could not
//! use. Each is refused by name — exit status 2, or a bad row that keeps its place — never
//! a wrong number with exit status 0, a panic, or a NaN in the output.

mod common;

use std::process::{Command, Output, Stdio};

use common::{BIN, assert_usage_error, code, layout_file, run, stderr, stdout, table};

fn orthogonal() -> String {
    layout_file("orthogonal", "{}").display().to_string()
}

/// Runs the binary with `stdin` from a file (e.g. `/dev/zero`), with a time limit.
fn run_from(args: &[&str], stdin: &str) -> Output {
    let child = Command::new(BIN)
        .args(args)
        .stdin(std::fs::File::open(stdin).unwrap())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child.wait_with_output().unwrap()
}

/// Runs the binary with `stdin` as bytes (not necessarily UTF-8).
fn run_bytes(args: &[&str], stdin: Vec<u8>) -> Output {
    common::run_with(std::path::Path::new(common::BIN), args, stdin)
}

/// No number cell of the output is NaN or infinite (an `error` cell may name such a value).
fn no_nan_or_inf(output: &Output) {
    let (header, rows) = table(output);
    for row in &rows {
        for (name, cell) in header.iter().zip(row) {
            assert!(
                name == "error" || !(cell.contains("NaN") || cell.contains("inf")),
                "{name} = {cell} in {row:?}"
            );
        }
    }
}

// ------------------------------------------------------------------ ranges of the angles

#[test]
fn simulate_refuses_angles_outside_their_ranges_row_by_row() {
    let layout = orthogonal();
    let input = "alpha,theta,phi,dip\n\
                 1e300,30,0,60\n\
                 10,30,1e20,60\n\
                 10,-10,0,60\n\
                 10,200,0,60\n\
                 10,30,0,95\n\
                 10,30,0,-91\n\
                 10,30,0,1e300\n\
                 -1e6,180,1e6,-90\n";
    let output = run(&["simulate", "--layout", &layout], input);
    assert_eq!(code(&output), 1, "{}", stderr(&output));
    let (_, rows) = table(&output);
    assert_eq!(rows.len(), 8);
    for row in &rows[..7] {
        assert!(row.iter().all(String::is_empty), "{row:?}");
    }
    assert!(
        rows[7].iter().all(|c| !c.is_empty()),
        "the ends of the ranges are taken"
    );
    let messages = stderr(&output);
    for needle in [
        "line 2, column alpha: 1e300 is beyond ±1e6 degrees",
        "line 3, column phi: 1e20 is beyond",
        "line 4, column theta: -10 is outside 0 to 180 degrees",
        "line 5, column theta: 200 is outside 0 to 180 degrees",
        "line 6, column dip: 95 is outside -90 to 90 degrees",
        "line 7, column dip: -91 is outside",
        "line 8, column dip: 1e300 is outside",
        "7 of 8 rows",
    ] {
        assert!(messages.contains(needle), "{needle:?} not in {messages}");
    }
    no_nan_or_inf(&output);
}

#[test]
fn sweep_refuses_a_grid_outside_the_ranges() {
    let layout = orthogonal();
    let sweep = |alpha: &str, theta: &str, phi: &str, dip: &str| {
        run(
            &[
                "sweep", "--layout", &layout, "--method", "exact", "--alpha", alpha, "--theta",
                theta, "--phi", phi, "--dip", dip,
            ],
            "",
        )
    };
    assert_usage_error(
        &sweep("10", "200", "0", "60"),
        "--theta: 200 is outside 0 to 180 degrees",
    );
    assert_usage_error(
        &sweep("10", "0:190:10", "0", "60"),
        "--theta: 190 is outside",
    );
    assert_usage_error(
        &sweep("10", "30", "0", "95"),
        "--dip: 95 is outside -90 to 90 degrees",
    );
    assert_usage_error(&sweep("1e20", "30", "0", "60"), "--alpha: 1e20 is beyond");
    assert_usage_error(
        &sweep("0", "30", "-2e6:0:1e6", "60"),
        "--phi: -2000000 is beyond",
    );
    let fine = sweep("0:360:90", "0:180:90", "-720", "-90:90:90");
    assert!(code(&fine) <= 1, "{}", stderr(&fine));
    no_nan_or_inf(&fine);
}

// ------------------------------------------------------------------ `field`'s bad rows

#[test]
fn a_bad_field_row_writes_no_number_back() {
    let digits = "9".repeat(60_000);
    let input = format!(
        "lat,lon,alt_km,date\nNaN,10,0,2026-01-01\n10,inf,0,2026-01-01\n{digits},10,0,2026-01-01\n\
         10,20,1e300,2026-01-01\n10,20,0,2031-01-01\n10,20,0,2026-05-05\n"
    );
    let output = run(&["field"], &input);
    assert_eq!(code(&output), 1, "{}", stderr(&output));
    no_nan_or_inf(&output);
    let (_, rows) = table(&output);
    assert_eq!(rows.len(), 6);
    for row in &rows[..5] {
        assert!(row[..3].iter().all(String::is_empty), "{row:?}");
        assert!(row[4..10].iter().all(String::is_empty), "{row:?}");
        assert!(row[10].len() < 200, "the message is short: {row:?}");
    }
    // Not finite: named by line and column as the file has it (60 000 nines overflow to inf).
    assert_eq!(
        rows[0][10], "line 2, column lat: \"NaN\" is not a finite number",
        "{:?}",
        rows[0]
    );
    assert!(rows[1][10].contains("line 3, column lon: \"inf\" is not a finite number"));
    assert!(
        rows[2][10].starts_with("line 4, column lat: \"999"),
        "{:?}",
        rows[2]
    );
    assert!(
        rows[2][10].ends_with("…\" is not a finite number"),
        "{:?}",
        rows[2]
    );
    assert!(rows[3][10].contains("altitude 1e300 km"), "{:?}", rows[3]);
    assert_eq!(rows[4][3], "2031-01-01", "a date is kept");
    assert!(rows[5][10].is_empty(), "{:?}", rows[5]);
}

// ------------------------------------------------------------------ quoted line breaks

#[test]
fn a_quoted_line_break_is_a_bad_row_in_every_streaming_command() {
    let layout = orthogonal();
    let cases: [(&[&str], &str); 3] = [
        (
            &["simulate", "--layout", &layout],
            "alpha,theta,phi,dip\n1,2,3,4\n1,2,3,4,\"oops\n5,6,7,8\n9,10,11,12\n",
        ),
        (
            &["solve", "--layout", &layout, "--method", "exact"],
            "gx,gy,gz,Fx,Fy,Fz\n0.5,0,0.8,1,0,0\n0.5,0,0.8,1,0,0,\"oops\n0.5,0,0.8,1,0,0\n",
        ),
        (
            &["field"],
            "lat,lon,alt_km,date\n10,20,0,2026-01-01\n10,20,0,2026-01-01,\"oops\n10,20,0,2026-01-01\n",
        ),
    ];
    for (args, input) in cases {
        let output = run(args, input);
        assert_eq!(code(&output), 1, "{args:?}: {}", stderr(&output));
        let (_, rows) = table(&output);
        assert_eq!(rows.len(), 2, "{args:?}: the good row, then the bad one");
        assert!(
            rows[0].iter().filter(|c| !c.is_empty()).count() >= 4,
            "{rows:?}"
        );
        let said = format!("{}{}", stdout(&output), stderr(&output));
        assert!(
            said.contains("line 3: a quoted field runs over"),
            "{args:?}: {said}"
        );
    }
    // The quote left open in a column that is read: the same message, not "… is not a
    // number" with the swallowed lines in it (nor raw line breaks in solve's error cell).
    let cases: [(&[&str], &str); 3] = [
        (
            &["simulate", "--layout", &layout],
            "alpha,theta,phi,dip\n1,2,3,4\n\"1,2,3,4\n5,6,7,8\n",
        ),
        (
            &["solve", "--layout", &layout, "--method", "exact"],
            "gx,gy,gz,Fx,Fy,Fz\n0.5,0,0.8,1,0,0\n\"0.5,0,0.8,1,0,0\n0.5,0,0.8,1,0,0\n",
        ),
        (
            &["field"],
            "lat,lon,alt_km,date\n10,20,0,2026-01-01\n\"10,20,0,2026-01-01\n1,2,0,2026-01-01\n",
        ),
    ];
    for (args, input) in cases {
        let output = run(args, input);
        assert_eq!(code(&output), 1, "{args:?}: {}", stderr(&output));
        let said = format!("{}{}", stdout(&output), stderr(&output));
        assert!(
            said.contains("line 3: a quoted field runs over") && !said.contains("not a number"),
            "{args:?}: {said}"
        );
        assert_eq!(stdout(&output).lines().count(), 3, "{args:?}: {said}");
    }
    // A quote that closes on its own line is fine.
    let output = run(
        &["simulate", "--layout", &layout],
        "alpha,theta,phi,dip,note\n1,2,3,4,\"a, b\"\n",
    );
    assert_eq!(code(&output), 0, "{}", stderr(&output));
}

// ------------------------------------------------------------------ endless lines

#[test]
fn an_endless_line_stops_with_its_line_named() {
    let layout = orthogonal();
    for args in [
        &["simulate", "--layout", &layout][..],
        &["solve", "--layout", &layout, "--method", "exact"],
        &["field"],
    ] {
        let output = run_from(args, "/dev/zero");
        assert_usage_error(&output, "line 1: a record longer than 65536 bytes");
    }
    // A good header, a good row, then a 3 MB row: the good row is written, the long one
    // named, exit status 1 (the input failed mid-stream).
    let mut input = b"alpha,theta,phi,dip\n10,20,30,40\n".to_vec();
    input.extend(std::iter::repeat_n(b'1', 3 << 20));
    input.extend(b"\n10,20,30,40\n");
    let output = run_bytes(&["simulate", "--layout", &layout], input);
    assert_eq!(code(&output), 1, "{}", stderr(&output));
    assert!(
        stderr(&output).contains("line 3: a record longer than 65536 bytes"),
        "{}",
        stderr(&output)
    );
    assert_eq!(
        stdout(&output).lines().count(),
        2,
        "the header and the good row"
    );
    // Just under the limit is a row like any other (a bad one: not a number).
    let mut input = b"gx,gy,gz,Fx,Fy,Fz\n".to_vec();
    input.extend(std::iter::repeat_n(b'1', 60_000));
    input.extend(b",0,1,0,0,1\n");
    let output = run_bytes(&["solve", "--layout", &layout, "--method", "exact"], input);
    assert_eq!(code(&output), 1);
    let (_, rows) = table(&output);
    assert_eq!(rows.len(), 1);
    assert!(!rows[0][5].is_empty());
    assert!(stderr(&output).contains("line 2"), "{}", stderr(&output));
}

// ------------------------------------------------------------------ layout and tolerance files

#[test]
fn a_layout_with_a_bias_or_scale_no_sensor_has_is_refused_by_name() {
    for (file, needle) in [
        (
            r#"{"scale_x": 1.7e308}"#,
            "channel `scale_x` = 1.7e308 cannot be used",
        ),
        (
            r#"{"bias_x": 1.7e308}"#,
            "channel `bias_x` = 1.7e308 cannot be used",
        ),
        (
            r#"{"bias_y": 1e300, "bias_z": 1e300}"#,
            "channel `bias_y` = 1e300",
        ),
        (
            r#"{"gscale_z": 2.5}"#,
            "a sensor's scale is within 0.5 to 2",
        ),
        (
            r#"{"gbias_x": -0.6}"#,
            "a sensor's bias is within -0.5 to 0.5",
        ),
        (
            r#"{"scale_y": 1e-300}"#,
            "channel `scale_y` = 1e-300 cannot be used",
        ),
    ] {
        let layout = layout_file("channels", file).display().to_string();
        for args in [
            &["simulate", "--layout", &layout][..],
            &["solve", "--layout", &layout, "--method", "exact"],
        ] {
            let output = run(args, "alpha,theta,phi,dip\n10,30,0,60\n");
            assert_usage_error(&output, needle);
            assert!(stderr(&output).len() < 500, "short: {}", stderr(&output));
        }
    }
    // The ends of the ranges are taken.
    let layout = layout_file(
        "channel-ends",
        r#"{"bias_x": 0.5, "bias_y": -0.5, "scale_z": 2, "gscale_x": 0.5}"#,
    );
    let output = run(
        &["simulate", "--layout", &layout.display().to_string()],
        "alpha,theta,phi,dip\n10,30,0,60\n",
    );
    assert_eq!(code(&output), 0, "{}", stderr(&output));
}

#[test]
fn a_json_file_says_each_key_once_may_start_with_a_bom_and_is_echoed_short() {
    let twice = layout_file("twice", r#"{"beta1": 10, "beta2": 0, "beta1": 20}"#);
    let output = run(
        &["simulate", "--layout", &twice.display().to_string()],
        "alpha,theta,phi,dip\n",
    );
    assert_usage_error(&output, "the key `beta1` is given twice");
    let layout = orthogonal();
    let tolerance = layout_file("tolerance-twice", r#"{"noise_m": 1e-3, "noise_m": 0}"#);
    let output = run(
        &[
            "budget",
            "--layout",
            &layout,
            "--tolerance",
            &tolerance.display().to_string(),
            "--method",
            "exact",
            "--samples",
            "10",
        ],
        "",
    );
    assert_usage_error(&output, "the key `noise_m` is given twice");

    let bom = layout_file("bom", "\u{feff}{\"beta1\": 10}");
    let output = run(
        &["simulate", "--layout", &bom.display().to_string()],
        "alpha,theta,phi,dip\n10,30,0,60\n",
    );
    assert_eq!(code(&output), 0, "{}", stderr(&output));

    let long_key = format!("{{\"{}\": 1}}", "k".repeat(500_000));
    let long = layout_file("long-key", &long_key);
    let output = run(&["simulate", "--layout", &long.display().to_string()], "");
    assert_usage_error(&output, &format!("unknown key `{}…`", "k".repeat(40)));
    assert!(stderr(&output).len() < 1000, "{}", stderr(&output).len());
}

#[test]
fn layout_and_tolerance_files_are_capped_at_a_megabyte() {
    let layout = orthogonal();
    let big = layout_file("big", &format!("{{\"beta1\": 1{}}}", " ".repeat(2 << 20)));
    let big = big.display().to_string();
    for args in [
        &["simulate", "--layout", &big][..],
        &[
            "budget",
            "--layout",
            &layout,
            "--tolerance",
            &big,
            "--method",
            "exact",
        ],
        &["stations", "--count", "12", "--tolerance", &big],
        &["calibrate", "--layout", &big],
    ] {
        assert_usage_error(&run(args, ""), "is larger than 1 MB");
    }
    let started = std::time::Instant::now();
    for args in [
        &["simulate", "--layout", "/dev/urandom"][..],
        &["simulate", "--layout", "/dev/zero"],
        &[
            "budget",
            "--layout",
            &layout,
            "--tolerance",
            "/dev/urandom",
            "--method",
            "exact",
        ],
    ] {
        assert_usage_error(&run(args, ""), "is larger than 1 MB");
    }
    assert!(started.elapsed().as_secs() < 10, "{:?}", started.elapsed());
}

#[test]
fn a_huge_count_of_points_is_said_as_a_number() {
    let layout = orthogonal();
    let output = run(
        &[
            "sweep",
            "--layout",
            &layout,
            "--method",
            "exact",
            "--alpha",
            "0:1e300:1e-1",
            "--theta",
            "30",
            "--phi",
            "0",
            "--dip",
            "60",
        ],
        "",
    );
    assert_usage_error(&output, "has 1e301 points");
    let output = run(
        &[
            "sweep",
            "--layout",
            &layout,
            "--method",
            "exact",
            "--alpha",
            "0:9999:0.001",
            "--theta",
            "0:180:0.00002",
            "--phi",
            "0:9999:0.001",
            "--dip",
            "-90:90:0.00002",
        ],
        "",
    );
    assert_usage_error(&output, "the grid has 8.098383500478558e27 points");
    assert!(!stderr(&output).contains("18446744073709551615"));
}

// ------------------------------------------------------------------ calibrate's stations

/// A stand's stations file: the twelve classic positions with ideal readings.
fn stand_stations() -> String {
    let plan = run(&["stations", "--plan", "classic12"], "");
    assert_eq!(code(&plan), 0, "{}", stderr(&plan));
    let plan = stdout(&plan);
    let layout = orthogonal();
    let readings = run(&["simulate", "--layout", &layout], &plan);
    assert_eq!(code(&readings), 0, "{}", stderr(&readings));
    common::paste(&plan, &stdout(&readings))
}

#[test]
fn calibrate_names_a_non_finite_value_by_line_and_column() {
    let layout = orthogonal();
    let good = stand_stations();
    let mut lines: Vec<String> = good.lines().map(str::to_owned).collect();
    // Station 5 is on line 6; its phi (column 3) made NaN.
    let mut cells: Vec<&str> = lines[5].split(',').collect();
    cells[2] = "NaN";
    lines[5] = cells.join(",");
    let output = run(
        &["calibrate", "--layout", &layout],
        &(lines.join("\n") + "\n"),
    );
    assert_usage_error(&output, "line 6, column phi: `NaN` is not a finite number");
    let output = run(
        &["calibrate", "--layout", &layout],
        &good.replacen(",0.0,", ",inf,", 1),
    );
    assert_usage_error(&output, "is not a finite number");
}

#[test]
fn calibrate_exit_status_follows_the_convention() {
    let layout = orthogonal();
    let good = stand_stations();
    // Stdin that is not UTF-8 is bad input, named by line: a usage error, 2.
    let mut bytes = good.clone().into_bytes();
    let third_line = good.lines().take(2).map(|l| l.len() + 1).sum::<usize>();
    bytes[third_line] = 0xff;
    let output = run_bytes(&["calibrate", "--layout", &layout], bytes);
    assert_usage_error(&output, "line 3, byte 1: not UTF-8 text");
    // So is an endless input (capped at 32 MB, not read until memory runs out).
    let output = run_from(&["calibrate", "--layout", &layout], "/dev/zero");
    assert_usage_error(&output, "larger than 32 MB");
    // A report that cannot be written is an output failure: 1, nothing on stdout.
    let output = run(
        &[
            "calibrate",
            "--layout",
            &layout,
            "--report",
            "/nonexistent-directory/report.txt",
        ],
        &good,
    );
    assert_eq!(code(&output), 1, "{}", stderr(&output));
    assert!(output.stdout.is_empty());
    assert!(stderr(&output).contains("writing the report to /nonexistent-directory/report.txt"));
    // And the help says so.
    let help = stdout(&run(&["calibrate", "--help"], ""));
    assert!(
        help.contains("1 the report or the fitted layout could not be written"),
        "{help}"
    );
}

#[test]
fn a_long_flag_value_is_echoed_short() {
    let long = "x".repeat(100_000);
    let layout = orthogonal();
    for args in [
        &[long.as_str()][..],
        &[
            "sweep", "--layout", &layout, "--method", "exact", "--alpha", &long,
        ],
        &["budget", "--samples", &long],
        &["stations", "--count", &long],
        &["calibrate", "--layout", &layout, "--mode", &long],
        &["solve", "--layout", &layout, "--method", &long],
    ] {
        let output = run(args, "");
        assert_usage_error(&output, &format!("{}…", "x".repeat(40)));
        let first = stderr(&output).lines().next().unwrap_or_default().len();
        assert!(first < 400, "{args:?}: {first} bytes");
    }
}
