//! The Live tab under egui_kittest, on the simulated board (issue 20): `live=sim` makes its
//! readings the lab's (the sliders follow, greyed), a still board is captured by itself,
//! stations go to the Calibration tab, an unplug gives a notice and keeps every state, a
//! recording is read back by `fluxgate solve`; and the live angles equal `fluxgate solve
//! --format` on the same lines.
#![cfg(not(target_arch = "wasm32"))] // renders natively (tests/support)

use std::path::PathBuf;
use std::process::{Command, Stdio};

use eframe::egui;
use egui_kittest::kittest::Queryable as _;
use fluxgate_lab::live::pipeline::{FormatChoice, Pipeline};
use fluxgate_lab::live::session::Source;
use fluxgate_lab::state::analysis::Analysis;
use fluxgate_lab::state::measured::MeasuredSource;
use fluxgate_model::{Method, Readings, Recovery, survey};
use fluxgate_review::line_protocol::LineFormat;
use fluxgate_review::profile::{Reference, STANDARD_GRAVITY, ToolProfile};

mod support;
use support::fluxgate;

fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("fluxgate-live-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn run(args: &[&str], stdin: &[u8]) -> String {
    let mut child = Command::new(fluxgate())
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // A command that does not read stdin may be gone already: a broken pipe is no failure.
    let _ = std::io::Write::write_all(&mut child.stdin.take().unwrap(), stdin);
    let out = child.wait_with_output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// Rows of `alpha,theta,phi,…` from `fluxgate solve`'s output (the columns before them
/// skipped).
fn angles(csv: &str) -> Vec<[f64; 3]> {
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let at = header.iter().position(|h| *h == "alpha").unwrap();
    lines
        .map(|l| {
            let f: Vec<f64> = l
                .split(',')
                .skip(at)
                .take(3)
                .map(|x| x.parse().unwrap())
                .collect();
            [f[0], f[1], f[2]]
        })
        .collect()
}

#[test]
fn the_live_angles_equal_fluxgate_solve_on_the_same_lines() {
    let dir = temp_dir("solve");
    let layout = dir.join("layout.json");
    std::fs::write(
        &layout,
        r#"{"beta1": 32, "beta2": 21, "dbeta1": 0.4, "bias_z": 0.01}"#,
    )
    .unwrap();
    let layout_arg = layout.to_str().unwrap();
    for format in ["motioncal", "uni"] {
        let lines = run(
            &[
                "emit", "--layout", layout_arg, "--format", format, "--rate", "0", "--count",
                "300", "--noise", "0.002", "--seed", "5",
            ],
            b"",
        );
        let solved = angles(&run(
            &[
                "solve",
                "--format",
                format,
                "--layout",
                layout_arg,
                "--method",
                "exact",
                "--field-total",
                "50000",
                "--gravity",
                "9.80665",
            ],
            lines.as_bytes(),
        ));
        let reference = Reference {
            gravity: STANDARD_GRAVITY,
            field: 50_000.0,
            dip: 70.0,
        };
        let mut p = Pipeline::new(
            FormatChoice::Detect,
            ToolProfile::normalised(),
            reference,
            1,
        );
        let built = fluxgate_review::layout_file::parse(&std::fs::read_to_string(&layout).unwrap())
            .unwrap();
        let recovery = Recovery::new(Method::Exact, &built).unwrap();
        let mut live = Vec::new();
        // In uneven chunks, as a port hands them over.
        for (i, chunk) in lines.as_bytes().chunks(97).enumerate() {
            #[allow(clippy::cast_precision_loss)]
            p.feed(chunk, i as f64);
            for r in p.drain() {
                let a = survey(&Readings::from_array(r.values), &recovery).unwrap();
                live.push([
                    a.azimuth.full_turn_degrees(),
                    a.zenith.degrees(),
                    a.visir.full_turn_degrees(),
                ]);
            }
        }
        assert_eq!(live.len(), 300, "{format}");
        assert_eq!(solved.len(), 300, "{format}");
        for (a, b) in live.iter().zip(&solved) {
            for k in 0..3 {
                let d = (a[k] - b[k] + 180.0).rem_euclid(360.0) - 180.0;
                assert!(d.abs() < 1e-9, "{format}: {a:?} {b:?}");
            }
        }
    }
}

fn lab(address: &str) -> egui_kittest::Harness<'static, fluxgate_lab::FluxgateLab> {
    support::lab_at(address, egui::vec2(1440.0, 900.0))
}

#[test]
fn a_simulated_board_drives_the_readouts_and_a_still_one_is_captured() {
    let mut harness = lab("#analysis=live&alpha=40&theta=60&phi=25&live=sim&live_noise=0.0005");
    harness.run_steps(8);
    let app = harness.state();
    let m = app.state.measured.expect("the live readings are shown");
    assert_eq!(m.source, MeasuredSource::Live);
    let truth = m.truth.expect("the simulated board knows its truth");
    assert!((truth.alpha - 40.0).abs() < 1e-9);
    assert!(
        (app.state.params.alpha - 40.0).abs() < 0.5,
        "{}",
        app.state.params.alpha
    );
    assert!((app.state.params.theta - 60.0).abs() < 0.5);
    let s = app.panels.live.session.as_ref().unwrap();
    let c = s.pipeline.counters();
    assert!(c.parsed > 50 && c.malformed == 0, "{c:?}");
    assert_eq!(s.stations.len(), 1, "still: captured once");
    let texts: Vec<String> = support::painted::texts(&harness)
        .into_iter()
        .map(|t| t.text)
        .collect();
    assert!(
        texts
            .iter()
            .any(|t| t.starts_with("lines ") && t.contains("Hz")),
        "{texts:?}"
    );
    assert!(
        texts
            .iter()
            .any(|t| t.starts_with("simulated board: lines read as motioncal"))
    );
    assert!(
        texts.iter().any(|t| t == "Readings from the live sensor"),
        "{texts:?}"
    );
    // *Back to the simulation* stops the stream.
    harness.get_by_label("Back to the simulation").click();
    harness.run_steps(2);
    assert!(harness.state().state.measured.is_none());
    assert!(harness.state().panels.live.session.is_none());
    assert_eq!(
        harness.state().state.live.source,
        fluxgate_lab::state::live::LiveSource::Off
    );
    // `live=sim` again, then off through the state as `set({live: 'off'})` does.
    harness.state_mut().apply_query("#live=sim");
    harness.run_steps(4);
    assert!(harness.state().state.measured.is_some());
    harness.state_mut().apply_query("#live=off");
    harness.run_steps(2);
    assert!(harness.state().state.measured.is_none());
    assert!(harness.state().panels.live.session.is_none());
}

#[test]
fn the_strip_chart_legend_is_above_it_not_over_the_newest_readings() {
    let mut harness = lab("#analysis=live&live=sim&live_motion=tumble");
    harness.run_steps(10);
    // The angles' plot: its y axis label turned on its side, centred on a frame of about 150
    // points (180 less the x axis).
    let texts = support::painted::texts(&harness);
    let axis = texts
        .iter()
        .find(|t| t.text == "angle (°)" && t.rect.height() > t.rect.width())
        .expect("the strip chart's y axis label")
        .rect;
    let frame = (axis.center().y - 70.0)..=(axis.center().y + 70.0);
    for name in ["α", "θ", "φ", "ν"] {
        let inside: Vec<_> = texts
            .iter()
            .filter(|t| t.text == name && frame.contains(&t.rect.center().y))
            .collect();
        assert!(inside.is_empty(), "{name} over the plot: {inside:?}");
        let entry = harness
            .get_all_by_label(name)
            .map(|n| n.rect())
            .find(|r| r.bottom() < *frame.start() && *frame.start() - r.bottom() < 30.0);
        assert!(entry.is_some(), "{name}'s entry just above the plot");
    }
}

/// The stations captured: the session's, or the ones kept while no source is on.
fn stations(harness: &egui_kittest::Harness<'_, fluxgate_lab::FluxgateLab>) -> usize {
    harness.state().panels.live.stations().len()
}

fn painted_texts(harness: &egui_kittest::Harness<'_, fluxgate_lab::FluxgateLab>) -> Vec<String> {
    support::painted::texts(harness)
        .into_iter()
        .map(|t| t.text)
        .collect()
}

#[test]
fn stations_outlive_the_stream_so_a_still_board_gives_one_per_orientation() {
    // A simulated board held still gives a station at the sliders' orientation; back in the
    // simulation the sliders move, and the board started again gives the next one.
    let mut harness = lab("#analysis=live&alpha=40&theta=60&phi=25&live=sim&live_noise=0.0005");
    harness.run_steps(8);
    assert_eq!(stations(&harness), 1);
    harness.get_by_label("Back to the simulation").click();
    harness.run_steps(2);
    assert!(harness.state().panels.live.session.is_none());
    assert_eq!(
        stations(&harness),
        1,
        "Back to the simulation keeps the station"
    );
    let texts = painted_texts(&harness);
    assert!(
        texts.iter().any(|t| t.starts_with("stations: 1; ")),
        "the kept stations are shown with no source on: {texts:?}"
    );
    assert!(
        texts
            .iter()
            .any(|t| t.starts_with("The stations captured are kept while no source is on")),
        "{texts:?}"
    );
    for (n, address) in [
        (2, "#alpha=130&theta=100&phi=200"),
        (3, "#alpha=250&theta=30&phi=80"),
    ] {
        harness.state_mut().apply_query(address);
        harness.run_steps(2);
        harness.state_mut().apply_query("#live=sim");
        harness.run_steps(8);
        assert_eq!(stations(&harness), n, "a station at {address}");
        // Off through the state, as `set({live: 'off'})` does: the stations stay.
        harness.state_mut().apply_query("#live=off");
        harness.run_steps(2);
        assert!(harness.state().panels.live.session.is_none());
        assert_eq!(stations(&harness), n);
    }
    // Three stations in three orientations: enough for the Calibration tab, with none on.
    let kept: Vec<_> = harness
        .state()
        .panels
        .live
        .station_orientations()
        .iter()
        .map(|o| o.azimuth.full_turn_degrees())
        .collect();
    for (got, want) in kept.iter().zip([40.0, 130.0, 250.0]) {
        assert!((got - want).abs() < 0.5, "{kept:?}");
    }
    // A replay opened with no source on continues them too.
    let recording: String = std::iter::once("t_ms,ax,ay,az,wx,wy,wz,mx,my,mz\n".to_owned())
        .chain((0..100).map(|i| format!("{},714,0,-8161,0,0,0,-174,277,483\n", i * 20)))
        .collect();
    let app = harness.state_mut();
    app.panels
        .live
        .open_replay(&mut app.state, "still.csv", &recording);
    harness.run_steps(2);
    assert!(harness.state().panels.live.session.is_some());
    assert!(stations(&harness) >= 3, "{}", stations(&harness));
    harness.get_by_label("Off").click();
    harness.run_steps(2);
    assert!(harness.state().panels.live.session.is_none());
    harness.get_by_label("To the Calibration tab").click();
    harness.run_steps(2);
    assert_eq!(harness.state().state.analysis.shown, Analysis::Calibration);
    let handed = harness
        .state()
        .panels
        .calibration
        .file
        .as_ref()
        .map(|f| f.readings.len());
    assert_eq!(handed, Some(stations(&harness)));
    // *Forget the stations* forgets the kept ones; so does *Reset everything*.
    harness.state_mut().apply_query("#analysis=live");
    harness.run_steps(2);
    harness.get_by_label("Forget the stations").click();
    harness.run_steps(2);
    assert_eq!(stations(&harness), 0);
    assert!(
        !painted_texts(&harness)
            .iter()
            .any(|t| t.starts_with("stations: ")),
        "no stations, none shown: {:?}",
        painted_texts(&harness)
            .iter()
            .filter(|t| t.starts_with("stations: "))
            .collect::<Vec<_>>()
    );
    harness.state_mut().apply_query("#live=sim");
    harness.run_steps(8);
    assert_eq!(stations(&harness), 1);
    harness.state_mut().reset_everything();
    harness.run_steps(2);
    assert!(harness.state().panels.live.session.is_none());
    assert_eq!(
        stations(&harness),
        0,
        "Reset everything forgets the stations"
    );
}

#[test]
fn stations_captured_by_hand_go_to_the_calibration_tab() {
    let mut harness = lab("#analysis=live&live=sim&live_motion=tumble&live_rate=100");
    for _ in 0..6 {
        harness.run_steps(8);
        harness.get_by_label("Capture").click();
        harness.run_steps(1);
    }
    let n = harness
        .state()
        .panels
        .live
        .session
        .as_ref()
        .unwrap()
        .stations
        .len();
    assert!(n >= 6, "{n}");
    harness.get_by_label("To the Calibration tab").click();
    harness.run_steps(2);
    let app = harness.state();
    assert_eq!(app.state.analysis.shown, Analysis::Calibration);
    assert!(app.state.calibration.field);
    let file = app
        .panels
        .calibration
        .file
        .as_ref()
        .expect("stations handed over");
    assert_eq!(file.readings.len(), n);
    assert!(app.panels.calibration.use_file);
}

#[test]
fn an_unplugged_board_gives_a_notice_keeps_every_state_and_reconnects() {
    let mut harness = lab("#analysis=live&alpha=10&theta=80&phi=5&live=sim");
    harness.run_steps(6);
    let before = harness.state().state.params;
    {
        let s = harness.state_mut().panels.live.session.as_mut().unwrap();
        let Source::Sim(port) = &mut s.source else {
            panic!("a simulated board")
        };
        port.unplug("the board was unplugged");
    }
    harness.run_steps(3);
    let app = harness.state();
    let s = app.panels.live.session.as_ref().unwrap();
    assert!(!s.connected);
    assert_eq!(s.stations.len(), 1);
    assert_eq!(app.state.params, before, "the state is kept");
    let notices = app.notices();
    assert!(
        notices.iter().any(|n| n
            .lines_in(fluxgate_lab::i18n::Lang::En)
            .iter()
            .any(|l| l == "the board was unplugged")),
        "{notices:?}"
    );
    drop(notices);
    let texts: Vec<String> = support::painted::texts(&harness)
        .into_iter()
        .map(|t| t.text)
        .collect();
    assert!(
        texts
            .iter()
            .any(|t| t == "Disconnected: the board was unplugged"),
        "{texts:?}"
    );
    harness.get_by_label("Reconnect").click();
    harness.run_steps(4);
    let s = harness.state().panels.live.session.as_ref().unwrap();
    assert!(s.connected);
    assert_eq!(s.stations.len(), 1, "the stations are kept");
}

#[test]
fn a_recording_is_read_back_by_the_cli() {
    let mut harness = lab("#analysis=live&alpha=40&theta=60&phi=25&live=sim&live_noise=0");
    harness.run_steps(3);
    harness.get_by_label("Record").click();
    harness.run_steps(8);
    let (csv, profile, rows) = {
        let s = harness.state().panels.live.session.as_ref().unwrap();
        let rec = s.recording.as_ref().expect("recording");
        (rec.csv(), rec.profile_json(), rec.rows())
    };
    assert!(rows > 50, "{rows}");
    let texts: Vec<String> = support::painted::texts(&harness)
        .into_iter()
        .map(|t| t.text)
        .collect();
    assert!(
        texts.iter().any(|t| t.starts_with("recording: ")),
        "{texts:?}"
    );
    let dir = temp_dir("record");
    let (layout, profile_path) = (dir.join("layout.json"), dir.join("rec.profile.json"));
    std::fs::write(
        &layout,
        fluxgate_lab::files::layout_text(
            &harness.state().state.params,
            fluxgate_lab::files::LayoutTarget::Built,
        ),
    )
    .unwrap();
    std::fs::write(&profile_path, &profile).unwrap();
    let solved = angles(&run(
        &[
            "solve",
            "--layout",
            layout.to_str().unwrap(),
            "--method",
            "exact",
            "--profile",
            profile_path.to_str().unwrap(),
        ],
        csv.as_bytes(),
    ));
    assert_eq!(solved.len(), rows);
    // MotionCal's counts: within a few hundredths of a degree of the truth.
    for a in &solved {
        assert!(
            (a[0] - 40.0).abs() < 0.1 && (a[1] - 60.0).abs() < 0.1,
            "{a:?}"
        );
    }
    // `fluxgate qc` reads it too, against the lab's place (Surgut, 2026-01-01): every row
    // passes (MotionCal's counts are 0.12 mg and 100 nT).
    let qc = run(
        &[
            "qc",
            "--layout",
            layout.to_str().unwrap(),
            "--profile",
            profile_path.to_str().unwrap(),
            "--place",
            "61.25,73.4,0,2026-01-01",
        ],
        csv.as_bytes(),
    );
    let statuses: Vec<&str> = qc.lines().skip(1).collect();
    assert_eq!(statuses.len(), rows);
    assert!(statuses.iter().all(|l| l.contains(",pass")), "{qc}");
    // The same file replayed gives the same readings.
    support::drop_file(&mut harness, "rec.csv", &csv);
    harness.run_steps(8);
    let app = harness.state();
    let s = app.panels.live.session.as_ref().unwrap();
    assert!(matches!(s.source, Source::Replay(_)));
    assert_eq!(
        s.format(),
        Some(&LineFormat::Csv(Box::new(
            fluxgate_lab::live::record::profile(&LineFormat::MotionCal)
        )))
    );
    assert!(s.pipeline.counters().parsed > 0 && s.pipeline.counters().malformed == 0);
    assert!((app.state.params.alpha - 40.0).abs() < 0.1);
}

#[test]
fn a_hard_iron_bias_misleads_the_live_angles_until_the_layout_believes_it() {
    let truth = "alpha=40&theta=60&phi=25";
    let mut harness = lab(&format!(
        "#analysis=live&{truth}&bias_x=0.05&cal_bias_x=0&live=sim&live_noise=0"
    ));
    harness.run_steps(6);
    let alpha = harness.state().state.params.alpha;
    assert!(
        (alpha - 40.0).abs() > 1.0,
        "a 5 % bias the instrument does not believe: {alpha}"
    );
    let qc = harness
        .state()
        .panels
        .live
        .session
        .as_ref()
        .unwrap()
        .qc
        .clone()
        .unwrap();
    assert!(qc.d_btotal_nt.unwrap().abs() > 300.0, "{qc:?}");
    // Believing the build (as *Use the fit as the believed layout* does) corrects the stream.
    harness.state_mut().state.params.believed = None;
    harness.run_steps(3);
    let alpha = harness.state().state.params.alpha;
    assert!((alpha - 40.0).abs() < 0.1, "{alpha}");
}
