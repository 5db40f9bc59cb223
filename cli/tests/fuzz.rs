//! A seeded fuzz of every input the CLI reads: random bytes and mutated valid files on the
//! stdin of `simulate`, `solve`, `field` and `calibrate`, mutated layout and tolerance files,
//! random values of the flags of `sweep`, `budget`, `housing` and `stations`. Whatever comes
//! in, the binary must
//! - exit with status 0, 1 or 2 (not be killed by a signal), without a panic message;
//! - write no NaN or infinite number (an `error` cell may name such a value);
//! - say nothing on stderr in lines over 1000 bytes (what a message names is cut short);
//! - for the streaming commands, write one row per input row whenever it wrote rows: every
//!   row on exit status 0, and the count its summary names on status 1;
//! - write nothing on stdout with exit status 2.
//!
//! The same seed gives the same inputs on every run; `FLUXGATE_FUZZ_SEED` picks another,
//! `FLUXGATE_FUZZ_RUNS` scales the number of runs, `FLUXGATE_FUZZ_BIN` points the test at
//! another build (an older one, to see it fail). A failure prints the input that caused it.

mod common;

use std::path::PathBuf;
use std::process::{Command, Output};

/// A small, seeded generator (xorshift64*): the same inputs on every machine.
struct Rng(u64);

impl Rng {
    fn new(seed: u64) -> Self {
        Self(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }

    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }

    /// 0 ≤ result < n.
    fn below(&mut self, n: usize) -> usize {
        usize::try_from(self.next() % n as u64).unwrap()
    }

    fn chance(&mut self, percent: usize) -> bool {
        self.below(100) < percent
    }

    fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }
}

fn seed() -> u64 {
    std::env::var("FLUXGATE_FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(15)
}

/// `base` runs, times `FLUXGATE_FUZZ_RUNS` (default 1).
fn runs(base: usize) -> usize {
    let scale: usize = std::env::var("FLUXGATE_FUZZ_RUNS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1);
    base * scale
}

fn binary() -> PathBuf {
    std::env::var_os("FLUXGATE_FUZZ_BIN").map_or_else(|| PathBuf::from(common::BIN), PathBuf::from)
}

/// A file of its own under cargo's temporary directory.
fn file(name: &str, contents: &[u8]) -> String {
    static CALLS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let call = CALLS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let path = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("fuzz-{name}-{}-{call}", std::process::id()));
    std::fs::write(&path, contents).unwrap();
    path.display().to_string()
}

fn run(args: &[String], stdin: &[u8]) -> Output {
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    common::run_with(&binary(), &args, stdin.to_vec())
}

// ------------------------------------------------------------------ mutations

/// Values worth putting anywhere a number goes.
const TOKENS: &[&str] = &[
    "NaN",
    "nan",
    "inf",
    "-inf",
    "Infinity",
    "1e308",
    "-1e308",
    "1.7976931348623157e308",
    "1e309",
    "1e-320",
    "1e-300",
    "0",
    "-0",
    "1e20",
    "-1e20",
    "1e300",
    "200",
    "-10",
    "95",
    "-91",
    "180",
    "90",
    "-90",
    "360",
    "1e6",
    "1000001",
    "0.5",
    "2",
    "2.5",
    "-0.5",
    "0.49",
    "",
    " ",
    "\"",
    "\"\"",
    "\"1\"",
    "x",
    "1,2",
    "1e",
    "--1",
    "0x10",
    "\u{feff}",
    "\r",
    "\n",
    "\r\n",
    ",",
    "99999999999999999999999999999999999999999",
    "2026-01-01",
    "2031-01-01",
    "1.5e-5",
    "é",
    "\u{0}",
    "null",
    "true",
    "[]",
    "{}",
];

/// Bytes worth putting anywhere.
const BYTES: &[u8] = b"0123456789,,,\n\n\r\"\".e-+ NaNinf\xff\xfe\x00{}[]:";

/// `text` mutated a few times: bytes and lines deleted, inserted, repeated, replaced by
/// tokens; numbers replaced by tokens.
fn mutate(rng: &mut Rng, text: &[u8]) -> Vec<u8> {
    let mut bytes = text.to_vec();
    for _ in 0..=rng.below(4) {
        let at = rng.below(bytes.len() + 1);
        match rng.below(9) {
            8 => {
                // A quoted note opened at a line's end (closed later, or never).
                if let Some(end) = (at..bytes.len()).find(|&i| bytes[i] == b'\n') {
                    bytes.splice(
                        end..end,
                        rng.pick(&[&b",\"note"[..], b",\"", b",\"a\"\"b"]).to_vec(),
                    );
                }
            }
            0 => {
                let end = (at + rng.below(12)).min(bytes.len());
                bytes.drain(at..end);
            }
            1 => {
                let n = rng.below(8) + 1;
                let inserted: Vec<u8> = (0..n).map(|_| *rng.pick(BYTES)).collect();
                bytes.splice(at..at, inserted);
            }
            2 => {
                let token = rng.pick(TOKENS).as_bytes().to_vec();
                bytes.splice(at..at, token);
            }
            3 => bytes.truncate(at),
            4 => {
                // A line repeated.
                let text = bytes.clone();
                let lines: Vec<&[u8]> = text.split(|&b| b == b'\n').collect();
                let line = lines[rng.below(lines.len())].to_vec();
                let mut out = line.clone();
                out.push(b'\n');
                bytes.splice(at..at, out);
            }
            _ => {
                // A number (a run of number characters) replaced by a token.
                let is_number = |b: u8| b.is_ascii_digit() || b"-+.e".contains(&b);
                if let Some(start) = (at..bytes.len()).find(|&i| is_number(bytes[i])) {
                    let end = (start..bytes.len())
                        .find(|&i| !is_number(bytes[i]))
                        .unwrap_or(bytes.len());
                    let token = rng.pick(TOKENS).as_bytes().to_vec();
                    bytes.splice(start..end, token);
                }
            }
        }
    }
    bytes
}

/// Random bytes, biased to what CSV and JSON are made of.
fn noise(rng: &mut Rng) -> Vec<u8> {
    let n = rng.below(300);
    (0..n)
        .map(|_| {
            if rng.chance(10) {
                u8::try_from(rng.below(256)).unwrap()
            } else {
                *rng.pick(BYTES)
            }
        })
        .collect()
}

/// An input: mostly a mutated valid one, sometimes noise, sometimes a header and noise.
fn input(rng: &mut Rng, valid: &str, header: &str) -> Vec<u8> {
    match rng.below(10) {
        0 => noise(rng),
        1 => {
            let mut bytes = format!("{header}\n").into_bytes();
            bytes.extend(noise(rng));
            bytes
        }
        2 => valid.as_bytes().to_vec(),
        3 if rng.chance(10) => {
            // A line longer than the commands read (64 kB), among good ones.
            let mut bytes = valid.as_bytes().to_vec();
            let at = bytes.len() / 2;
            let long = vec![*rng.pick(b"1,\""); 70_000 + rng.below(100_000)];
            bytes.splice(at..at, long);
            bytes
        }
        _ => mutate(rng, valid.as_bytes()),
    }
}

// ------------------------------------------------------------------ valid inputs

const ANGLES: &str = "alpha,theta,phi,dip\n0,0,0,0\n123,37,250,70\n10.5,90,-30,-45\n\
                      359.9,179.9,720,89.9\n45,30,60,60\n";
const READINGS: &str = "gx,gy,gz,Fx,Fy,Fz\n-0.5,0.1,0.86,0.3,-0.2,0.9\n0,0,1,0.5,0,0.8\n\
                        0.2,0.3,-0.93,-0.1,0.7,0.1\n0,0,0,1,0,0\n1e-3,1e-3,1,1,1,1\n";
const PLACES: &str = "lat,lon,alt_km,date\n70.26,-148.6,0,2026-01-01\n61.0,73.4,0,2026-06-01\n\
                      -80,240,10,2025-01-01\n0,0,0,2029-12-31\n";
const LAYOUT: &str = r#"{"beta1": 40, "beta2": -35, "dbeta1": 0.5, "lambda": 0.1, "bias_x": 0.001, "scale_y": 1.002}"#;
const TOLERANCE: &str = r#"{"dbeta1": 0.2, "delta_x": 0.1, "noise_m": 1e-3, "noise_g": 1e-3}"#;

/// A layout file: the valid one mutated, or random JSON-ish bytes.
fn layout(rng: &mut Rng) -> Vec<u8> {
    match rng.below(6) {
        0 => LAYOUT.as_bytes().to_vec(),
        1 => noise(rng),
        _ => mutate(rng, LAYOUT.as_bytes()),
    }
}

/// The stations a stand would give: the classic twelve positions simulated on `LAYOUT`.
fn stand_stations() -> String {
    let plan = run(&args(&["stations", "--plan", "classic12"]), b"");
    let plan = String::from_utf8(plan.stdout).unwrap();
    let layout = file("stand-layout", LAYOUT.as_bytes());
    let readings = run(&args(&["simulate", "--layout", &layout]), plan.as_bytes());
    let readings = String::from_utf8(readings.stdout).unwrap();
    common::paste(&plan, &readings)
}

fn args(items: &[&str]) -> Vec<String> {
    items.iter().map(|&s| s.to_owned()).collect()
}

// ------------------------------------------------------------------ the checks

/// What went in, for the message of a failure.
fn shown(args: &[String], stdin: &[u8]) -> String {
    let stdin = String::from_utf8_lossy(stdin);
    let cut: String = stdin.chars().take(2000).collect();
    format!("fluxgate {args:?} with stdin {cut:?}")
}

/// The checks every run passes.
fn check_any(args: &[String], stdin: &[u8], output: &Output) {
    let stderr = String::from_utf8_lossy(&output.stderr);
    let code = output.status.code();
    assert!(
        matches!(code, Some(0..=2)),
        "{}: status {:?}, stderr {stderr}",
        shown(args, stdin),
        output.status
    );
    assert!(
        !stderr.contains("panicked"),
        "{}: {stderr}",
        shown(args, stdin)
    );
    // Messages quote what they name short (a value of 1e300, a 100 kB key).
    assert!(
        stderr.lines().all(|l| l.len() < 1000),
        "{}: a long message {stderr}",
        shown(args, stdin)
    );
    if code == Some(2) {
        assert!(
            output.stdout.is_empty(),
            "{}: a usage error wrote {:?}",
            shown(args, stdin),
            String::from_utf8_lossy(&output.stdout)
        );
    }
    let stdout = String::from_utf8_lossy(&output.stdout);
    if stdout.trim_start().starts_with('{') {
        // A layout file (calibrate): serde_json writes a NaN as null.
        for bad in ["NaN", "inf", "null"] {
            assert!(
                !stdout.contains(bad),
                "{}: {bad} in {stdout}",
                shown(args, stdin)
            );
        }
    } else {
        check_numbers(args, stdin, &stdout);
    }
}

/// No cell of a CSV output but `error` holds a NaN or an infinite number.
fn check_numbers(args: &[String], stdin: &[u8], stdout: &str) {
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_reader(stdout.as_bytes());
    let mut header: Vec<String> = Vec::new();
    for record in reader.records() {
        let record = record.unwrap_or_else(|e| panic!("{}: {e}", shown(args, stdin)));
        if header.is_empty() {
            header = record.iter().map(str::to_owned).collect();
            continue;
        }
        // The message columns quote the bad text as it came.
        for (k, cell) in record.iter().enumerate() {
            if header.get(k).is_some_and(|h| h == "error" || h == "reason") {
                continue;
            }
            let lower = cell.to_ascii_lowercase();
            let not_finite = cell.parse::<f64>().is_ok_and(|x| !x.is_finite());
            assert!(
                !not_finite && !lower.contains("nan") && !lower.contains("inf"),
                "{}: column {:?} holds {cell:?}",
                shown(args, stdin),
                header.get(k)
            );
        }
    }
}

/// Whether a data record of the input runs over lines (a quoted field holding a line
/// break): then it is one row, but not one line.
fn spans_lines(stdin: &[u8]) -> bool {
    csv::ReaderBuilder::new()
        .flexible(true)
        .terminator(csv::Terminator::Any(b'\n'))
        .from_reader(stdin)
        .byte_records()
        .any(|r| r.is_ok_and(|r| r.as_slice().contains(&b'\n')))
}

/// The data records of a CSV input as the commands read it (blank lines skipped), if it
/// has a header.
fn input_rows(stdin: &[u8]) -> Option<usize> {
    let mut reader = csv::ReaderBuilder::new()
        .flexible(true)
        .has_headers(false)
        .terminator(csv::Terminator::Any(b'\n'))
        .from_reader(stdin);
    let mut count = 0;
    let mut header = true;
    for record in reader.byte_records() {
        let record = record.ok()?;
        if record.len() == 1 && record[0].trim_ascii().is_empty() {
            continue;
        }
        if header {
            header = false;
        } else {
            count += 1;
        }
    }
    (!header).then_some(count)
}

/// The streaming commands' promise: one output row per input row.
fn check_rows(args: &[String], stdin: &[u8], output: &Output) {
    let written = String::from_utf8_lossy(&output.stdout);
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(true)
        .flexible(true)
        .from_reader(written.as_bytes());
    let rows = reader.records().count();
    let stderr = String::from_utf8_lossy(&output.stderr);
    let expected = match output.status.code() {
        Some(0) => input_rows(stdin),
        // "fluxgate solve: 3 of 7 rows have an error …": seven rows written.
        Some(1) => stderr
            .split_once(" of ")
            .and_then(|(_, rest)| rest.split_once(' '))
            .and_then(|(n, rest)| rest.starts_with("rows").then_some(n))
            .and_then(|n| n.parse().ok()),
        _ => None,
    };
    if output.status.success() {
        assert!(
            !spans_lines(stdin),
            "{}: a row over several lines was taken (exit status 0); stdout {written}",
            shown(args, stdin)
        );
    }
    if let Some(expected) = expected {
        assert_eq!(
            rows,
            expected,
            "{}: {rows} rows written for {expected}; stderr {stderr}",
            shown(args, stdin)
        );
        if output.status.code() == Some(1) {
            assert_eq!(Some(expected), input_rows(stdin), "{}", shown(args, stdin));
        }
    }
}

// ------------------------------------------------------------------ the fuzz

#[test]
fn simulate_and_solve_take_any_stdin_and_any_layout() {
    let mut rng = Rng::new(seed());
    let valid_layout = file("layout", LAYOUT.as_bytes());
    for i in 0..runs(300) {
        let layout = if rng.chance(25) {
            file("layout", &layout(&mut rng))
        } else {
            valid_layout.clone()
        };
        let (args, stdin) = if i % 2 == 0 {
            (
                args(&["simulate", "--layout", &layout]),
                input(&mut rng, ANGLES, "alpha,theta,phi,dip"),
            )
        } else {
            let method = *rng.pick(&["exact", "paper", "nominal", "orthogonal"]);
            let mut a = args(&["solve", "--layout", &layout, "--method", method]);
            if rng.chance(20) {
                a.extend(args(&["--declination", *rng.pick(TOKENS)]));
            }
            (a, input(&mut rng, READINGS, "gx,gy,gz,Fx,Fy,Fz"))
        };
        let output = run(&args, &stdin);
        check_any(&args, &stdin, &output);
        check_rows(&args, &stdin, &output);
    }
}

#[test]
fn field_takes_any_stdin() {
    let mut rng = Rng::new(seed() ^ 1);
    for _ in 0..runs(150) {
        let args = args(&["field"]);
        let stdin = input(&mut rng, PLACES, "lat,lon,alt_km,date");
        let output = run(&args, &stdin);
        check_any(&args, &stdin, &output);
        check_rows(&args, &stdin, &output);
    }
}

#[test]
fn qc_takes_any_stdin_and_any_layout() {
    let mut rng = Rng::new(seed() ^ 3);
    let valid_layout = file("layout", LAYOUT.as_bytes());
    for _ in 0..runs(150) {
        let layout = if rng.chance(25) {
            file("layout", &layout(&mut rng))
        } else {
            valid_layout.clone()
        };
        let mut a = args(&["qc", "--layout", &layout]);
        if rng.chance(50) {
            a.extend(args(&["--place", "57.1,-2.1,0,2026-06-01"]));
        } else {
            a.extend(args(&[
                "--field-total",
                *rng.pick(TOKENS),
                "--dip",
                *rng.pick(TOKENS),
            ]));
        }
        if rng.chance(20) {
            a.extend(args(&["--profile", *rng.pick(&["si", "normalised", "x"])]));
        }
        let stdin = input(&mut rng, READINGS, "gx,gy,gz,Fx,Fy,Fz");
        let output = run(&a, &stdin);
        check_any(&a, &stdin, &output);
        check_rows(&a, &stdin, &output);
    }
}

#[test]
fn calibrate_takes_any_stations_and_any_layout() {
    let mut rng = Rng::new(seed() ^ 2);
    let stations = stand_stations();
    let field_readings: String = stations
        .lines()
        .map(|l| l.splitn(5, ',').nth(4).unwrap_or_default().to_owned() + "\n")
        .collect();
    let valid_layout = file("nominal", b"{\"beta1\": 40, \"beta2\": -35}");
    for i in 0..runs(100) {
        let layout = if rng.chance(25) {
            file("nominal", &layout(&mut rng))
        } else {
            valid_layout.clone()
        };
        let (args, stdin) = if i % 4 == 3 {
            (
                args(&[
                    "calibrate",
                    "--layout",
                    &layout,
                    "--mode",
                    "field",
                    "--dip",
                    "60",
                    "--fit",
                    "bias_x,bias_y,bias_z",
                ]),
                input(&mut rng, &field_readings, "gx,gy,gz,Fx,Fy,Fz"),
            )
        } else {
            let mut a = args(&["calibrate", "--layout", &layout]);
            if rng.chance(30) {
                a.extend(args(&["--report-format", "json"]));
            }
            (
                a,
                input(&mut rng, &stations, "alpha,theta,phi,dip,gx,gy,gz,Fx,Fy,Fz"),
            )
        };
        let output = run(&args, &stdin);
        check_any(&args, &stdin, &output);
        // A report of a fit (text or JSON) has no NaN either.
        let report = String::from_utf8_lossy(&output.stderr);
        if output.status.success() {
            for bad in ["NaN", "null"] {
                assert!(
                    !report.contains(bad),
                    "{}: {bad} in {report}",
                    shown(&args, &stdin)
                );
            }
        }
    }
}

/// A span for a flag: a token, or a range of tokens.
fn span(rng: &mut Rng) -> String {
    if rng.chance(50) {
        (*rng.pick(TOKENS)).to_owned()
    } else {
        format!(
            "{}:{}:{}",
            rng.pick(TOKENS),
            rng.pick(TOKENS),
            rng.pick(&["1", "45", "90", "0.5", "1e-300", "0", "-1", "1e300", "x"])
        )
    }
}

#[test]
fn the_review_commands_take_any_flags_and_files() {
    let mut rng = Rng::new(seed() ^ 3);
    let valid_layout = file("review-layout", LAYOUT.as_bytes());
    let valid_tolerance = file("tolerance", TOLERANCE.as_bytes());
    for i in 0..runs(240) {
        let layout = if rng.chance(30) {
            file("review-layout", &layout(&mut rng))
        } else {
            valid_layout.clone()
        };
        let method = *rng.pick(&["exact", "paper", "nominal", "orthogonal"]);
        let args = match i % 4 {
            0 => sweep_args(&mut rng, &layout, method),
            1 => budget_args(&mut rng, &layout, &valid_tolerance, method),
            2 => housing_args(&mut rng),
            _ => stations_args(&mut rng, &layout),
        };
        let output = run(&args, b"");
        check_any(&args, b"", &output);
    }
}

fn sweep_args(rng: &mut Rng, layout: &str, method: &str) -> Vec<String> {
    let mut a = args(&["sweep", "--layout", layout, "--method", method]);
    if rng.chance(30) {
        let built = file("built", &layout_bytes(rng));
        a.extend(args(&["--built", &built]));
    }
    for flag in ["--alpha", "--theta", "--phi", "--dip"] {
        // Mostly small valid grids, so that some runs get through.
        let value = if rng.chance(60) {
            (*rng.pick(&["0", "30", "0:90:45", "60", "-30", "90", "180"])).to_owned()
        } else {
            span(rng)
        };
        a.extend([flag.to_owned(), value]);
    }
    a
}

fn budget_args(rng: &mut Rng, layout: &str, valid_tolerance: &str, method: &str) -> Vec<String> {
    let tolerance = if rng.chance(50) {
        let bytes = match rng.below(3) {
            0 => noise(rng),
            _ => mutate(rng, TOLERANCE.as_bytes()),
        };
        file("tolerance", &bytes)
    } else {
        valid_tolerance.to_owned()
    };
    let samples = *rng.pick(&["1", "20", "50", "0", "x", "1e3"]);
    let mut a = args(&[
        "budget",
        "--layout",
        layout,
        "--tolerance",
        &tolerance,
        "--method",
        method,
        "--samples",
        samples,
    ]);
    if rng.chance(40) {
        let theta = format!("{}:{}", rng.pick(TOKENS), rng.pick(TOKENS));
        a.extend(args(&["--theta", &theta]));
    }
    if rng.chance(40) {
        a.extend(args(&["--dip", *rng.pick(TOKENS)]));
    }
    if rng.chance(50) {
        let output = *rng.pick(&["summary", "samples", "contributions"]);
        a.extend(args(&["--output", output]));
    }
    a
}

fn housing_args(rng: &mut Rng) -> Vec<String> {
    const SIZES: &[&str] = &[
        "30", "3", "1e300", "1e200", "1e-300", "0", "-1", "NaN", "5e307",
    ];
    let (length, diameter) = (*rng.pick(SIZES), *rng.pick(SIZES));
    let beta = if rng.chance(50) {
        "0:60:30".to_owned()
    } else {
        span(rng)
    };
    args(&[
        "housing",
        "--length",
        length,
        "--diameter",
        diameter,
        "--beta",
        &beta,
    ])
}

fn stations_args(rng: &mut Rng, layout: &str) -> Vec<String> {
    let count = *rng.pick(&["1", "6", "12", "0", "x"]);
    let mut a = args(&["stations", "--count", count]);
    if rng.chance(50) {
        a.extend(args(&["--layout", layout]));
    }
    if rng.chance(50) {
        let bytes = mutate(rng, TOLERANCE.as_bytes());
        a.extend(args(&["--tolerance", &file("stations-tolerance", &bytes)]));
    }
    if rng.chance(30) {
        a.extend(args(&["--dip", *rng.pick(TOKENS)]));
    }
    a
}

fn layout_bytes(rng: &mut Rng) -> Vec<u8> {
    layout(rng)
}

/// The checks themselves catch what they are meant to: a NaN cell, a row missing, a status
/// that is a signal.
#[test]
fn the_checks_can_fail() {
    let fake = |status: i32, stdout: &str, stderr: &str| {
        let output = Command::new("sh")
            .args([
                "-c",
                &format!("printf '%s' \"$0\"; printf '%s' \"$1\" >&2; exit {status}"),
                stdout,
                stderr,
            ])
            .output()
            .unwrap();
        assert_eq!(output.status.code(), Some(status));
        output
    };
    let none: Vec<String> = Vec::new();
    let caught = |f: &dyn Fn()| std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)).is_err();
    let nan = fake(0, "gx,gy\n1,NaN\n", "");
    assert!(caught(&|| check_any(&none, b"", &nan)));
    let inf = fake(1, "alpha,error\ninf,\n", "");
    assert!(caught(&|| check_any(&none, b"", &inf)));
    let named = fake(1, "alpha,error\n,line 2: NaN is not finite\n", "");
    check_any(&none, b"", &named);
    let short = fake(0, "gx\n1\n", "");
    assert!(caught(&|| check_rows(&none, b"a\n1\n2\n", &short)));
    let counted = fake(1, "gx\n1\n", "fluxgate solve: 1 of 2 rows have an error");
    assert!(caught(&|| check_rows(&none, b"a\n1\n2\n", &counted)));
    let panicked = fake(1, "", "thread 'main' panicked at src/main.rs");
    assert!(caught(&|| check_any(&none, b"", &panicked)));
    let usage = fake(2, "gx\n", "");
    assert!(caught(&|| check_any(&none, b"", &usage)));
    let killed = Command::new("sh")
        .args(["-c", "kill -ABRT $$"])
        .output()
        .unwrap();
    assert!(caught(&|| check_any(&none, b"", &killed)));
}
