//! Helpers shared by the CLI's integration tests: run the binary, read its CSV, check usage
//! errors. (Each test crate uses its own subset.)
#![allow(dead_code)]

use std::io::Write;
use std::path::PathBuf;
use std::process::{Command, Output, Stdio};

/// The `fluxgate` binary under test.
pub const BIN: &str = env!("CARGO_BIN_EXE_fluxgate");

/// Writes `contents` to a file of its own under cargo's temporary directory.
///
/// Each call writes a file of its own: tests run in parallel, and rewriting a shared file
/// truncates it under a `fluxgate` another test has just started on it.
pub fn layout_file(name: &str, contents: &str) -> PathBuf {
    static CALLS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let call = CALLS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let path = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!(
        "cli-test-{name}-{}-{call}.json",
        std::process::id()
    ));
    std::fs::write(&path, contents).unwrap();
    path
}

/// Runs the binary with `args`, feeding `stdin` (from another thread, so large inputs
/// cannot deadlock against a full stdout pipe).
pub fn run(args: &[&str], stdin: &str) -> Output {
    run_with(std::path::Path::new(BIN), args, stdin.as_bytes().to_vec())
}

/// Runs `binary` with `args`, feeding `stdin` as bytes (not necessarily UTF-8) from another
/// thread. An argument cannot hold a NUL (the operating system's strings end there): any is
/// dropped.
pub fn run_with(binary: &std::path::Path, args: &[&str], stdin: Vec<u8>) -> Output {
    let mut child = Command::new(binary)
        .args(args.iter().map(|a| a.replace('\0', "")))
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the fluxgate binary runs");
    let mut input = child.stdin.take().unwrap();
    let feeder = std::thread::spawn(move || {
        // A command that exits early (usage error) closes its stdin: not a test failure.
        let _ = input.write_all(&stdin);
    });
    let output = child.wait_with_output().unwrap();
    feeder.join().unwrap();
    output
}

/// `left` and `right` side by side, line by line, joined by a comma (a plan and the readings
/// `simulate` gives for it: a stations file).
pub fn paste(left: &str, right: &str) -> String {
    let mut joined = String::new();
    for (a, b) in left.lines().zip(right.lines()) {
        joined.push_str(a);
        joined.push(',');
        joined.push_str(b);
        joined.push('\n');
    }
    joined
}

pub fn stdout(output: &Output) -> String {
    String::from_utf8(output.stdout.clone()).unwrap()
}

pub fn stderr(output: &Output) -> String {
    String::from_utf8(output.stderr.clone()).unwrap()
}

pub fn code(output: &Output) -> i32 {
    output.status.code().expect("exited, not killed")
}

/// The output as CSV: the header, then every row (fields unquoted by the csv crate).
pub fn table(output: &Output) -> (Vec<String>, Vec<Vec<String>>) {
    let text = stdout(output);
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .from_reader(text.as_bytes());
    let mut rows: Vec<Vec<String>> = reader
        .records()
        .map(|r| r.unwrap().iter().map(str::to_owned).collect())
        .collect();
    assert!(!rows.is_empty(), "no header in {text:?}");
    let header = rows.remove(0);
    (header, rows)
}

pub fn number(field: &str) -> f64 {
    field
        .parse()
        .unwrap_or_else(|_| panic!("not a number: {field:?}"))
}

/// `|a − b|` as directions, in degrees (so 359.9999… and 0 are close).
pub fn angular_gap_deg(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(360.0);
    d.min(360.0 - d)
}

/// Usage errors: exit status 2, a message on stderr, nothing on stdout.
pub fn assert_usage_error(output: &Output, needle: &str) {
    assert_eq!(code(output), 2, "stderr: {}", stderr(output));
    assert!(output.stdout.is_empty(), "stdout: {}", stdout(output));
    let message = stderr(output);
    assert!(
        message.contains(needle),
        "stderr lacks {needle:?}: {message}"
    );
}
