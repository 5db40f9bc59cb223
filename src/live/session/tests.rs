//! A session on the simulated board: what it shows, captures, covers, and an unplug.

use super::{Session, Source, uncovered, uncovered_by};
use crate::live::pipeline::FormatChoice;
use crate::live::sim::SimPort;
use fluxgate_model::{Method, Orientation, Recovery, survey};
use fluxgate_review::board::{Board, Motion};
use fluxgate_review::line_protocol::LineFormat;
use fluxgate_review::profile::{Reference, ToolProfile};

fn session(motion: Motion, noise: f64) -> Session {
    let board = Board {
        layout: fluxgate_review::layout_file::parse(r#"{"beta1": 30, "beta2": 20}"#).unwrap(),
        reference: Reference {
            gravity: 9.81,
            field: 52_000.0,
            dip: 72.0,
        },
        noise,
        motion,
        rate_hz: 100.0,
        seed: 4,
    };
    let reference = board.reference;
    Session::new(
        Source::Sim(Box::new(SimPort::new(board, LineFormat::MotionCal))),
        FormatChoice::Detect,
        ToolProfile::normalised(),
        reference,
        5,
    )
}

#[test]
fn a_still_board_shows_its_orientation_and_is_captured_once() {
    let truth = Orientation::from_degrees(40.0, 60.0, 25.0);
    let mut s = session(Motion::Still(truth), 1e-4);
    let layout = match &s.source {
        Source::Sim(p) => p.board.layout,
        _ => unreachable!(),
    };
    let mut shown = None;
    for _ in 0..40 {
        shown = s.step(50.0, &layout).or(shown);
    }
    let m = shown.expect("readings");
    assert_eq!(s.format(), Some(&LineFormat::MotionCal));
    let t = m.truth.unwrap();
    assert!((t.alpha - 40.0).abs() < 1e-9 && (t.dip - 72.0).abs() < 1e-12);
    let angles = survey(&m.readings, &Recovery::new(Method::Exact, &layout).unwrap()).unwrap();
    // Counts of 1/8192 g and 0.1 µT, noise 1e-4: within 0.1°.
    assert!(
        (angles.azimuth.full_turn_degrees() - 40.0).abs() < 0.1,
        "{angles:?}"
    );
    assert!(s.is_still(), "{:?}", s.stillness());
    assert_eq!(s.stations.len(), 1, "still at one orientation: one station");
    let c = s.pipeline.counters();
    assert_eq!((c.malformed, c.dropped), (0, 0));
    assert!((c.rate_hz - 100.0).abs() <= 2.0, "{c:?}");
    assert!(s.history.len() > 30);
    // Unplugged: the stations and counters stay.
    if let Source::Sim(p) = &mut s.source {
        p.unplug("the board was unplugged");
    }
    s.step(50.0, &layout);
    assert!(!s.connected);
    assert_eq!(s.closed_because.as_deref(), Some("the board was unplugged"));
    assert_eq!(s.stations.len(), 1);
    assert_eq!(s.pipeline.counters().parsed, c.parsed);
}

#[test]
fn a_tumbling_board_is_not_still_and_stations_by_hand_cover_the_sphere() {
    let mut s = session(Motion::Tumble, 0.0);
    s.auto_capture = false;
    let layout = fluxgate_review::layout_file::parse(r#"{"beta1": 30, "beta2": 20}"#).unwrap();
    assert!((uncovered_by(&s.stations) - 1.0).abs() < 1e-12);
    let mut before = 1.0;
    for k in 0..40 {
        s.step(500.0, &layout);
        assert!(!s.is_still(), "{:?}", s.stillness());
        if k % 4 == 3 {
            assert!(s.capture());
            let u = uncovered_by(&s.stations);
            assert!(u <= before, "{u} {before}");
            before = u;
        }
    }
    assert_eq!(s.stations.len(), 10);
    assert!(before < 0.8, "{before}");
    // Six directions ±x, ±y, ±z leave about half the sphere beyond 30°.
    let six = [
        [1.0, 0.0, 0.0],
        [-1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, -1.0, 0.0],
        [0.0, 0.0, 1.0],
        [0.0, 0.0, -1.0],
    ];
    let u = uncovered(&six);
    // Each cap is (1 − cos 30°)/2 of the sphere; six of them do not overlap.
    let expected = 1.0 - 6.0 * (1.0 - 30f64.to_radians().cos()) / 2.0;
    assert!((u - expected).abs() < 0.01, "{u} {expected}");
}

#[test]
fn a_minute_of_2000_lines_a_second_keeps_every_buffer_bounded() {
    let mut s = session(Motion::Tumble, 1e-3);
    if let Source::Sim(p) = &mut s.source {
        p.board.rate_hz = 2000.0;
    }
    let layout = fluxgate_review::layout_file::parse(r#"{"beta1": 30, "beta2": 20}"#).unwrap();
    // 60 s of frames at 60 Hz.
    for _ in 0..3600 {
        let shown = s.step(1000.0 / 60.0, &layout);
        assert!(shown.is_some_and(|m| m.readings.to_array().iter().all(|v| v.is_finite())));
        assert!(s.pipeline.queued() == 0);
        assert!(s.last_second.len() <= 2100, "{}", s.last_second.len());
        assert!(s.history.len() <= 1802, "{}", s.history.len());
    }
    let c = s.pipeline.counters();
    assert!(c.parsed >= 119_990 && c.parsed <= 120_001, "{c:?}");
    assert_eq!((c.malformed, c.dropped), (0, 0));
    assert!((c.rate_hz - 2000.0).abs() <= 40.0, "{c:?}");
}
