//! `fluxgate emit` and `fluxgate solve --format`: a simulated board's lines solve to its
//! motion; a row comes out as soon as its line is in, before the input ends; lines that are
//! not the format's are counted, never fatal; bad options named.

mod common;

use std::io::{BufRead, BufReader, Write};
use std::process::{Command, Stdio};

use common::{BIN, assert_usage_error, code, layout_file, number, run, stderr, stdout, table};

const LAYOUT: &str = r#"{"beta1": 35, "beta2": 35, "dbeta1": 0.4, "delta_y": -0.2}"#;

#[test]
fn a_still_board_solves_to_where_it_is_held_in_every_format() {
    let layout = layout_file("live-layout", LAYOUT);
    let l = layout.to_str().unwrap();
    let plan = "alpha,theta,phi,dip\n30,60,45,70\n";
    let simulated = run(&["simulate", "--layout", l], plan);
    let reference = stdout(&run(
        &["solve", "--layout", l, "--method", "exact"],
        &stdout(&simulated),
    ));
    let (_, expected) = table(&run(
        &["solve", "--layout", l, "--method", "exact"],
        &stdout(&simulated),
    ));
    assert!(!reference.is_empty());
    for (format, tolerance) in [("uni", 1e-9), ("csv", 1e-9), ("motioncal", 0.2)] {
        let lines = run(
            &[
                "emit",
                "--layout",
                l,
                "--format",
                format,
                "--count",
                "5",
                "--rate",
                "0",
                "--motion",
                "still:30,60,45",
            ],
            "",
        );
        assert_eq!(code(&lines), 0, "{}", stderr(&lines));
        let out = run(
            &[
                "solve", "--format", format, "--layout", l, "--method", "exact",
            ],
            &stdout(&lines),
        );
        assert_eq!(code(&out), 0, "{}", stderr(&out));
        let (header, rows) = table(&out);
        assert_eq!(
            header,
            ["alpha", "theta", "phi", "dip", "toolface_mag", "error"]
        );
        assert_eq!(rows.len(), 5, "{format}");
        for row in rows {
            for k in 0..4 {
                let gap = common::angular_gap_deg(number(&row[k]), number(&expected[0][k]));
                assert!(gap < tolerance, "{format}: {row:?} vs {:?}", expected[0]);
            }
        }
        assert!(
            stderr(&out).contains(" lines: 5 readings, 0 malformed"),
            "{}",
            stderr(&out)
        );
    }
}

#[test]
fn a_tumbling_board_solves_to_its_motion_line_by_line() {
    let layout = layout_file("live-layout-2", LAYOUT);
    let l = layout.to_str().unwrap();
    let lines = stdout(&run(
        &[
            "emit", "--layout", l, "--format", "uni", "--count", "400", "--rate", "0", "--motion",
            "tumble",
        ],
        "",
    ));
    let out = run(
        &[
            "solve", "--format", "uni", "--layout", l, "--method", "exact",
        ],
        &lines,
    );
    let (_, rows) = table(&out);
    assert_eq!(rows.len(), 400);
    for (i, row) in rows.iter().enumerate() {
        #[allow(clippy::cast_precision_loss)]
        let truth = fluxgate_review::board::tumble(i as f64 / 100.0);
        assert!(
            (number(&row[1]) - truth.zenith.degrees()).abs() < 1e-9,
            "{i}: {row:?}"
        );
        if !row[0].is_empty() {
            let gap = common::angular_gap_deg(number(&row[0]), truth.azimuth.degrees());
            assert!(gap < 1e-6, "{i}: {row:?} {truth:?}");
        }
    }
}

#[test]
fn each_row_comes_out_as_its_line_completes() {
    let layout = layout_file("live-layout-3", LAYOUT);
    let mut child = Command::new(BIN)
        .args([
            "solve",
            "--format",
            "motioncal",
            "--layout",
            layout.to_str().unwrap(),
            "--method",
            "exact",
        ])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdin = child.stdin.take().unwrap();
    // The rows are read on a thread of their own, so that a solve that held its rows back
    // fails the test in seconds instead of hanging it.
    let (rows_in, rows) = std::sync::mpsc::channel();
    let out = child.stdout.take().unwrap();
    std::thread::spawn(move || {
        for line in BufReader::new(out).lines() {
            if rows_in.send(line.unwrap()).is_err() {
                return;
            }
        }
    });
    let next = || rows.recv_timeout(std::time::Duration::from_secs(20));
    assert_eq!(next().unwrap(), "alpha,theta,phi,dip,toolface_mag,error");
    for k in 0..3 {
        // One line in (CR, as MotionCal's own tool sends), stdin still open: its row comes out.
        write!(stdin, "Raw:5017,-5017,-4096,0,0,0,-451,352,363\r").unwrap();
        stdin.flush().unwrap();
        let Ok(row) = next() else {
            let _ = child.kill();
            panic!("no row {k} while the input is open: rows are held back");
        };
        let fields: Vec<&str> = row.split(',').collect();
        assert!(
            fields.len() == 6 && (number(fields[1]) - 60.0).abs() < 0.01,
            "{k}: {row}"
        );
    }
    drop(stdin);
    assert!(next().is_err(), "no more rows");
    assert!(child.wait().unwrap().success());
}

#[test]
fn lines_not_of_the_format_are_counted_never_fatal() {
    let layout = layout_file("live-layout-4", LAYOUT);
    let l = layout.to_str().unwrap();
    let mut input = b"garbage\r\nRaw:1,2,3\n\xff\xfe\x00\n".to_vec();
    input.extend(std::iter::repeat_n(b'9', 1 << 20));
    input.extend_from_slice(b"\nCal1:1,2\nRaw:5017,-5017,-4096,0,0,0,-451,352,363\n");
    let out = common::run_with(
        std::path::Path::new(BIN),
        &[
            "solve",
            "--format",
            "motioncal",
            "--layout",
            l,
            "--method",
            "exact",
        ],
        input,
    );
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let (_, rows) = table(&out);
    assert_eq!(rows.len(), 1);
    assert!(
        stderr(&out).contains("6 lines: 1 readings, 4 malformed"),
        "{}",
        stderr(&out)
    );
}

#[test]
fn bad_emit_and_format_options_are_named() {
    let layout = layout_file("live-layout-5", LAYOUT);
    let l = layout.to_str().unwrap();
    for (args, needle) in [
        (
            vec!["emit", "--layout", l, "--format", "raw", "--count", "1"],
            "--format: `raw` is not motioncal, uni or csv",
        ),
        (
            vec!["emit", "--layout", l, "--format", "uni"],
            "missing required option --count N",
        ),
        (
            vec![
                "emit", "--layout", l, "--format", "uni", "--count", "1", "--motion", "spin",
            ],
            "--motion: `spin` is not",
        ),
        (
            vec![
                "emit",
                "--layout",
                l,
                "--format",
                "uni",
                "--count",
                "1",
                "--motion",
                "still:0,200,0",
            ],
            "is not still:",
        ),
        (
            vec![
                "emit", "--layout", l, "--format", "uni", "--count", "1", "--noise", "1",
            ],
            "--noise: `1` is not a number from 0 to 0.1",
        ),
        (
            vec![
                "emit", "--layout", l, "--format", "uni", "--count", "1", "--rate", "-3",
            ],
            "--rate",
        ),
        // The board's field without its dip: it was read as a dip of 0.
        (
            vec![
                "emit",
                "--layout",
                l,
                "--format",
                "uni",
                "--count",
                "1",
                "--field-total",
                "50000",
            ],
            "--field-total goes with --dip DEG",
        ),
        // A rate above 0 so slow that a line's time overflowed the clock: it panicked.
        (
            vec![
                "emit", "--layout", l, "--format", "csv", "--count", "2", "--rate", "1e-20",
            ],
            "--rate: 1e-20 lines per second is slower than one in 1000 s",
        ),
        (
            vec![
                "emit",
                "--layout",
                l,
                "--format",
                "motioncal",
                "--count",
                "1",
                "--profile",
                "si",
            ],
            "--profile goes with --format csv",
        ),
        (
            vec![
                "solve", "--layout", l, "--method", "exact", "--format", "nmea",
            ],
            "--format: `nmea`",
        ),
    ] {
        assert_usage_error(&run(&args, ""), needle);
    }
}

/// A recording as the lab's Live tab saves it (`t_ms`, then the line's nine values under
/// `LineFormat::nine_columns`), read by `solve --profile` with its profile, gives after the
/// copied columns exactly the bytes `solve --format` prints on the lines themselves: the
/// parser converts `Raw:` and `Uni:` values through that same profile.
#[test]
fn a_recording_read_through_its_profile_gives_the_lines_bytes() {
    use fluxgate_review::line_protocol::LineFormat;
    let layout = layout_file("live-recording-layout", LAYOUT);
    let l = layout.to_str().unwrap();
    for format in [LineFormat::MotionCal, LineFormat::Uni] {
        let name = format.name();
        let lines = stdout(&run(
            &[
                "emit", "--layout", l, "--format", name, "--count", "300", "--rate", "0",
                "--motion", "tumble", "--noise", "0.002", "--seed", "3",
            ],
            "",
        ));
        let prefix = if name == "motioncal" { "Raw:" } else { "Uni:" };
        let mut csv = format!("t_ms,{}\n", format.nine_columns().unwrap().join(","));
        for (i, line) in lines.lines().enumerate() {
            csv.push_str(&(i * 10).to_string());
            csv.push(',');
            csv.push_str(line.strip_prefix(prefix).unwrap());
            csv.push('\n');
        }
        let profile = layout_file(
            &format!("live-recording-{name}.profile"),
            &format.profile().to_json(),
        );
        let reference = [
            "--field-total",
            "59671.656",
            "--gravity",
            "9.82014634300418",
        ];
        let common = ["--layout", l, "--method", "exact"];
        let mut args = vec!["solve", "--profile", profile.to_str().unwrap()];
        args.extend(common.iter().chain(&reference));
        let recorded = stdout(&run(&args, &csv));
        let mut args = vec!["solve", "--format", name];
        args.extend(common.iter().chain(&reference));
        let direct = stdout(&run(&args, &lines));
        let angles: Vec<String> = recorded
            .lines()
            .map(|row| row.splitn(5, ',').nth(4).unwrap().to_owned())
            .collect();
        assert_eq!(
            recorded.lines().next().unwrap().split(',').nth(4),
            Some("alpha")
        );
        assert_eq!(angles.len(), 301, "{name}");
        assert_eq!(angles.join("\n") + "\n", direct, "{name}: byte for byte");
    }
}
