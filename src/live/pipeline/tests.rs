//! The pipeline at every chunk boundary, under a flood, and fed garbage.

use super::{Counters, FormatChoice, Pipeline, QUEUE};
use fluxgate_model::Orientation;
use fluxgate_review::board::{Board, Motion};
use fluxgate_review::line_protocol::{LineFormat, MAX_LINE};
use fluxgate_review::profile::{Reference, STANDARD_GRAVITY, ToolProfile};

const EARTH: Reference = Reference {
    gravity: STANDARD_GRAVITY,
    field: 50_000.0,
    dip: 70.0,
};

fn board(motion: Motion) -> Board {
    Board {
        layout: fluxgate_review::layout_file::parse(r#"{"beta1": 30, "beta2": 30}"#).unwrap(),
        reference: EARTH,
        noise: 0.0,
        motion,
        rate_hz: 100.0,
        seed: 1,
    }
}

fn text(format: &LineFormat, n: u64, ending: &str) -> String {
    let b = board(Motion::Tumble);
    let mut out = Board::header(format)
        .map(|h| h + ending)
        .unwrap_or_default();
    for i in 0..n {
        out.push_str(&b.line(format, i));
        out.push_str(ending);
    }
    out
}

fn run(chunks: &[&[u8]]) -> (Vec<[f64; 6]>, Counters, Option<LineFormat>) {
    let mut p = Pipeline::new(FormatChoice::Detect, ToolProfile::normalised(), EARTH, 1);
    let mut out = Vec::new();
    for (t, chunk) in (0u32..).zip(chunks) {
        p.feed(chunk, f64::from(t));
        out.extend(p.drain().into_iter().map(|r| r.values));
    }
    (out, p.counters(), p.format().cloned())
}

#[test]
fn every_chunk_boundary_gives_the_same_readings_and_counts() {
    let mut stream = b"\xff\xfe garbage\r\n".to_vec();
    stream.extend(text(&LineFormat::MotionCal, 12, "\r").as_bytes());
    stream.extend(b"Raw:1,2\n");
    stream.extend(text(&LineFormat::MotionCal, 3, "\r\n").as_bytes());
    let (whole, counts, format) = run(&[&stream]);
    assert_eq!(format, Some(LineFormat::MotionCal));
    assert_eq!(whole.len(), 15);
    assert_eq!((counts.lines, counts.parsed, counts.malformed), (17, 15, 2));
    for cut in 0..=stream.len() {
        let (a, b) = stream.split_at(cut);
        let (r, c, _) = run(&[a, b]);
        assert_eq!(
            (&r, c.lines, c.parsed, c.malformed),
            (&whole, 17, 15, 2),
            "cut {cut}"
        );
    }
    let bytes: Vec<&[u8]> = stream.chunks(1).collect();
    let (r, c, _) = run(&bytes);
    assert_eq!((r, c.parsed, c.malformed), (whole, 15, 2), "byte by byte");
}

#[test]
fn each_format_is_detected_and_reads_the_boards_readings() {
    let csv = LineFormat::Csv(Box::new(ToolProfile::normalised()));
    for format in [LineFormat::Uni, LineFormat::MotionCal, csv] {
        for ending in ["\r", "\n", "\r\n"] {
            let t = text(&format, 20, ending);
            let (r, c, f) = run(&[t.as_bytes()]);
            assert_eq!(f.as_ref().map(LineFormat::name), Some(format.name()));
            assert_eq!(
                (r.len(), c.malformed),
                (20, 0),
                "{} {ending:?}",
                format.name()
            );
            let truth = board(Motion::Tumble).readings(7);
            let tolerance = if format == LineFormat::MotionCal {
                3e-3
            } else {
                1e-12
            };
            assert!(
                r[7].iter()
                    .zip(truth)
                    .all(|(a, b)| (a - b).abs() < tolerance)
            );
        }
    }
}

#[test]
fn a_flood_keeps_the_queue_bounded_and_counts_what_it_drops() {
    let t = text(&LineFormat::Uni, 10_000, "\n");
    let mut p = Pipeline::new(
        FormatChoice::Fixed(LineFormat::Uni),
        ToolProfile::normalised(),
        EARTH,
        5,
    );
    for (i, chunk) in (0u32..).zip(t.as_bytes().chunks(4096)) {
        p.feed(chunk, f64::from(i));
        assert!(p.queued() <= QUEUE);
    }
    let c = p.counters();
    assert_eq!(c.parsed, 10_000);
    assert_eq!(c.dropped, 10_000 - QUEUE as u64);
    assert_eq!(p.drain().len(), QUEUE);
    assert_eq!(p.queued(), 0);
}

#[test]
fn garbage_long_lines_and_noise_are_malformed_never_a_nan() {
    let mut rng = fluxgate_review::Draws::new(9);
    // A baud mismatch's noise: random bytes, line endings among them.
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let noise: Vec<u8> = (0..200_000)
        .map(|_| (rng.uniform() * 256.0) as u8)
        .collect();
    let mut p = Pipeline::new(FormatChoice::Detect, ToolProfile::normalised(), EARTH, 3);
    for chunk in noise.chunks(777) {
        p.feed(chunk, 0.0);
        assert!(p.pending_bytes() <= (super::DETECT_LINES + 1) * MAX_LINE);
    }
    // A line of 1 MB, then good lines.
    p.feed(&vec![b'7'; 1 << 20], 1.0);
    assert!(p.pending_bytes() <= (super::DETECT_LINES + 1) * MAX_LINE);
    p.feed(b"\n", 1.0);
    p.feed(text(&LineFormat::Uni, 10, "\n").as_bytes(), 2.0);
    let c = p.counters();
    assert!(c.malformed > 100, "{c:?}");
    assert_eq!(p.format(), Some(&LineFormat::Uni));
    let read = p.drain();
    assert!(read.len() >= 10 && read.len() <= 16, "{}", read.len());
    assert!(read.iter().all(|r| r.values.iter().all(|v| v.is_finite())));
    assert!(p.smoothed().unwrap().iter().all(|v| v.is_finite()));
    // A NaN spelled out is not a reading.
    p.feed(b"Uni:nan,0,0,0,0,0,1,0,0\nUni:1e999,0,0,0,0,0,1,0,0\n", 3.0);
    assert_eq!(p.counters().malformed, c.malformed + 2);
}

#[test]
fn the_window_smooths_and_the_rate_counts_the_last_second() {
    let b = board(Motion::Still(Orientation::from_degrees(10.0, 50.0, 20.0)));
    let mut p = Pipeline::new(
        FormatChoice::Fixed(LineFormat::Uni),
        ToolProfile::normalised(),
        EARTH,
        4,
    );
    let mut noisy = b.clone();
    noisy.noise = 1e-2;
    for i in 0..200u32 {
        let line = format!("{}\n", noisy.line(&LineFormat::Uni, u64::from(i)));
        p.feed(line.as_bytes(), f64::from(i) * 10.0);
    }
    assert!(
        (p.counters().rate_hz - 100.0).abs() <= 1.0,
        "{:?}",
        p.counters()
    );
    let read = p.drain();
    let last4: Vec<[f64; 6]> = read[read.len() - 4..].iter().map(|r| r.values).collect();
    let mean: Vec<f64> = (0..6)
        .map(|k| last4.iter().map(|r| r[k]).sum::<f64>() / 4.0)
        .collect();
    let s = p.smoothed().unwrap();
    assert!(s.iter().zip(&mean).all(|(a, b)| (a - b).abs() < 1e-15));
    // Lines of one chunk get times spread over the time since the previous feed.
    let mut q = Pipeline::new(
        FormatChoice::Fixed(LineFormat::Uni),
        ToolProfile::normalised(),
        EARTH,
        1,
    );
    q.feed(b"", 100.0);
    q.feed(text(&LineFormat::Uni, 4, "\n").as_bytes(), 200.0);
    let times: Vec<f64> = q.drain().iter().map(|r| r.t_ms).collect();
    assert_eq!(times, [125.0, 150.0, 175.0, 200.0]);
}
