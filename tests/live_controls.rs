//! The Live tab's controls under egui_kittest, driven by clicks (issue 20): a replay's speed
//! (1×, 10×, as fast as frames allow), pause and position slider; Record counting rows, then
//! *Stop and save* writing the recording and its profile (the native save path: the working
//! directory), which `fluxgate solve --profile` reads back row for row.
#![cfg(not(target_arch = "wasm32"))] // renders natively (tests/support)

use std::process::{Command, Stdio};

use eframe::egui;
use egui_kittest::kittest::Queryable as _;
use fluxgate_lab::live::replay::Speed;
use fluxgate_lab::live::session::Source;

mod support;
use support::fluxgate;

fn lab(address: &str) -> egui_kittest::Harness<'static, fluxgate_lab::FluxgateLab> {
    support::lab_at(address, egui::vec2(1440.0, 900.0))
}

/// A recording of `seconds` s of one still board's `Raw:` values, a row every 20 ms.
fn recording(seconds: u32) -> String {
    use std::fmt::Write as _;
    let mut text = "t_ms,ax,ay,az,wx,wy,wz,mx,my,mz\n".to_owned();
    for i in 0..seconds * 50 {
        let _ = writeln!(text, "{},714,0,-8161,0,0,0,-174,277,483", i * 20);
    }
    text
}

/// The replay's (position in ms, rows played, speed, paused).
fn replay(
    harness: &egui_kittest::Harness<'_, fluxgate_lab::FluxgateLab>,
) -> (f64, usize, Speed, bool) {
    let s = harness
        .state()
        .panels
        .live
        .session
        .as_ref()
        .expect("a session");
    let Source::Replay(r) = &s.source else {
        panic!("a replay")
    };
    (r.position_ms(), r.played(), r.speed, r.paused)
}

#[test]
fn the_replay_plays_at_1x_and_10x_pauses_seeks_and_plays_as_fast_as_frames_allow() {
    let mut harness = lab("#analysis=live");
    support::drop_file(&mut harness, "board.csv", &recording(60));
    let (start, _, speed, paused) = replay(&harness);
    assert_eq!((speed, paused), (Speed::One, false), "1×, playing");
    // 1×: as recorded (the harness's frames are 0.25 s).
    harness.run_steps(4);
    let (at, played, ..) = replay(&harness);
    let one = at - start;
    assert!((one - 1000.0).abs() < 1.0, "1× over 1 s: {one} ms");
    assert!(played > 0);
    harness.get_by_label("10×").click();
    harness.run_steps(1);
    let (from, _, speed, _) = replay(&harness);
    assert_eq!(speed, Speed::Ten);
    harness.run_steps(4);
    let ten = replay(&harness).0 - from;
    assert!((ten - 10_000.0).abs() < 1.0, "10× over 1 s: {ten} ms");
    // Paused: the position holds.
    harness.get_by_label("paused").click();
    harness.run_steps(1);
    let (held, rows, _, paused) = replay(&harness);
    assert!(paused);
    harness.run_steps(4);
    assert!(
        (replay(&harness).0 - held).abs() < 1e-9,
        "paused: the position holds"
    );
    assert_eq!(replay(&harness).1, rows, "paused: no rows played");
    // The position slider seeks (paused still).
    harness
        .get_by_role_and_label(egui::accesskit::Role::Slider, "position")
        .set_value_accesskit(3.0);
    harness.run_steps(2);
    let (at, played, ..) = replay(&harness);
    assert!((at - 3000.0).abs() < 1e-6, "sought to 3 s: {at}");
    assert_eq!(played, 151, "the rows up to 3 s: t ≤ 3000 ms");
    // As fast as frames allow: to the end within a few frames.
    harness.get_by_label("paused").click();
    harness.get_by_label("as fast as frames allow").click();
    harness.run_steps(4);
    let (at, played, speed, _) = replay(&harness);
    assert_eq!(speed, Speed::Fast);
    assert!((at - 59_980.0).abs() < 1e-9, "played to the end: {at}");
    assert_eq!(played, 3000, "every row played");
    let s = harness.state().panels.live.session.as_ref().unwrap();
    assert_eq!(s.pipeline.counters().malformed, 0);
}

#[test]
fn record_counts_rows_and_stop_and_save_writes_what_fluxgate_solve_reads() {
    let dir = std::env::temp_dir().join(format!("fluxgate-live-save-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // The native save path writes to the working directory (no other test here uses it).
    std::env::set_current_dir(&dir).unwrap();
    let mut harness = lab("#analysis=live&alpha=40&theta=60&phi=25&live=sim&live_noise=0");
    harness.run_steps(3);
    harness.get_by_label("Record").click();
    harness.run_steps(6);
    let rows = {
        let s = harness.state().panels.live.session.as_ref().unwrap();
        s.recording.as_ref().expect("recording").rows()
    };
    assert!(rows > 20, "{rows}");
    let shown = format!("recording: {rows} rows");
    let texts: Vec<String> = support::painted::texts(&harness)
        .into_iter()
        .map(|t| t.text)
        .collect();
    assert!(texts.contains(&shown), "{shown} in {texts:?}");
    harness.get_by_label("Stop and save").click();
    harness.run_steps(2);
    let s = harness.state().panels.live.session.as_ref().unwrap();
    assert!(s.recording.is_none(), "saved: the recording stops");
    let notices = harness.state().notices();
    let line = notices
        .iter()
        .flat_map(|n| n.lines_in(fluxgate_lab::i18n::Lang::En))
        .find(|l| l.contains("live-recording.csv"))
        .unwrap_or_else(|| panic!("a notice names the file: {notices:?}"));
    assert!(
        line.contains("— what `fluxgate solve --profile live-recording.profile.json --layout layout-believed.json --method exact"),
        "{line}"
    );
    drop(notices);
    let csv = std::fs::read_to_string(dir.join("live-recording.csv")).unwrap();
    let saved_rows = csv.lines().count() - 1;
    assert!(
        saved_rows >= rows,
        "{saved_rows} rows saved, {rows} counted before the click"
    );
    assert!(csv.starts_with("t_ms,ax,ay,az,wx,wy,wz,mx,my,mz\n"));
    std::fs::write(
        dir.join("layout-believed.json"),
        fluxgate_lab::files::layout_text(
            &harness.state().state.params,
            fluxgate_lab::files::LayoutTarget::Believed,
        ),
    )
    .unwrap();
    let out = Command::new(fluxgate())
        .args([
            "solve",
            "--profile",
            "live-recording.profile.json",
            "--layout",
            "layout-believed.json",
            "--method",
            "exact",
        ])
        .current_dir(&dir)
        .stdin(std::fs::File::open(dir.join("live-recording.csv")).unwrap())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let solved = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = solved.lines().collect();
    assert_eq!(
        lines[0],
        "t_ms,wx,wy,wz,alpha,theta,phi,dip,toolface_mag,error"
    );
    assert_eq!(lines.len() - 1, saved_rows, "a row for each");
    for row in &lines[1..] {
        let alpha: f64 = row.split(',').nth(4).unwrap().parse().unwrap();
        assert!((alpha - 40.0).abs() < 0.1, "{row}");
    }
}

#[test]
fn the_live_tab_with_the_simulated_board_tumbling() {
    // Seeded and stepped by the harness's fixed 0.25 s frames: the same picture every run.
    let mut harness = lab("#analysis=live&live=sim&live_motion=tumble&live_rate=50");
    harness.run_steps(40);
    let s = harness.state().panels.live.session.as_ref().unwrap();
    assert!(s.history.len() >= 40, "{} samples", s.history.len());
    // An absolute path: another test here changes the working directory.
    let snapshots = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/snapshots");
    harness.snapshot_options(
        "live_sim",
        &egui_kittest::SnapshotOptions::new()
            .output_path(snapshots)
            .threshold(2.0)
            .max_failed_pixels(2000),
    );
}
