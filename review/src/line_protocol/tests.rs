//! The splitter at every chunk boundary and each line ending; each format's units and
//! conventions by hand; malformed, overlong and binary lines counted, never a panic.

use super::{Line, LineFormat, LineParser, LineSplitter, MAX_LINE, detect};
use crate::Draws;
use crate::profile::{Reference, STANDARD_GRAVITY, ToolProfile};

const EARTH: Reference = Reference {
    gravity: STANDARD_GRAVITY,
    field: 50_000.0,
    dip: 70.0,
};

/// Every line of `bytes` fed in `chunks`, parsed as `format`.
fn lines(format: &LineFormat, chunks: &[&[u8]]) -> (Vec<Line>, super::Tally) {
    let mut splitter = LineSplitter::default();
    let mut parser = LineParser::new(format.clone(), EARTH);
    let mut out = Vec::new();
    for chunk in chunks {
        splitter.feed(chunk, |split| out.push(parser.line(split)));
        assert!(splitter.pending() <= MAX_LINE);
    }
    (out, parser.tally)
}

const STREAM: &[u8] = b"Raw:0,0,8192,1,2,3,500,0,-200\r\
Raw:-8192,0,0,0,0,0,0,300,400\n\
Cal1:0,0,0\r\n\
\r\n\
Raw:1,2\n\
Raw:1.5,0,0,0,0,0,0,0,0\r\
garbage \xff\xfe here\n\
Raw:0,8192,0,0,0,0,10,20,30\r\n";

#[test]
fn every_chunk_boundary_gives_the_same_lines() {
    let whole = lines(&LineFormat::MotionCal, &[STREAM]);
    for cut in 0..=STREAM.len() {
        let (a, b) = STREAM.split_at(cut);
        assert_eq!(
            lines(&LineFormat::MotionCal, &[a, b]),
            whole,
            "cut at {cut}"
        );
    }
    let bytes: Vec<&[u8]> = STREAM.chunks(1).collect();
    assert_eq!(lines(&LineFormat::MotionCal, &bytes), whole, "byte by byte");
    // CR, LF and CRLF each end one line; the blank line between is a line of its own.
    let tally = whole.1;
    assert_eq!(
        (tally.lines, tally.parsed, tally.skipped, tally.malformed),
        (8, 3, 2, 3),
        "{whole:?}"
    );
}

#[test]
fn motioncal_counts_and_the_specific_force() {
    let (out, _) = lines(&LineFormat::MotionCal, &[STREAM]);
    // At rest, z up: a = +1 g on z, so the gravity reading (down) is −1 g on z; 500 counts are
    // 50 µT = 50 000 nT, one reference field.
    assert_eq!(out[0], Line::Reading([0.0, 0.0, -1.0, 1.0, 0.0, -0.4]));
    assert_eq!(out[1], Line::Reading([1.0, 0.0, 0.0, 0.0, 0.6, 0.8]));
    assert_eq!(out[2], Line::Skipped, "Cal1: lines are known and skipped");
    let Line::Malformed(why) = &out[4] else {
        panic!("{out:?}")
    };
    assert_eq!(why, "2 values, nine expected");
    let Line::Malformed(why) = &out[5] else {
        panic!("{out:?}")
    };
    assert_eq!(why, "`1.5` is not a whole number");
    let Line::Malformed(why) = &out[6] else {
        panic!("{out:?}")
    };
    assert!(why.contains("not UTF-8"), "{why}");
}

#[test]
fn uni_lines_in_metres_per_second_squared_and_microtesla() {
    let (out, tally) = lines(
        &LineFormat::Uni,
        &[b"Uni:0.0,0.0,9.80665,0.1,0.2,0.3,17.1,0,-47\nUni:1,2,3\nRaw:1,2,3,4,5,6,7,8,9\n"],
    );
    let Line::Reading(r) = out[0] else {
        panic!("{out:?}")
    };
    let expected = [0.0, 0.0, -1.0, 0.342, 0.0, -0.94];
    for (a, b) in r.iter().zip(expected) {
        assert!((a - b).abs() < 1e-15, "{r:?}");
    }
    assert_eq!((tally.parsed, tally.malformed), (1, 2));
}

#[test]
fn csv_under_a_profile_with_and_without_a_header() {
    let profile = ToolProfile::parse(
        r#"{"gravity": {"columns": ["GX", "GY", "GZ"], "signs": [1, -1, 1], "unit": "mg"},
            "field": {"columns": ["HX", "HY", "HZ"], "unit": "nT"}}"#,
    )
    .unwrap();
    let format = LineFormat::Csv(Box::new(profile));
    // No header: the profile's order.
    let (out, _) = lines(&format, &[b"0,0,1000,50000,0,0\n"]);
    let Line::Reading(r) = out[0] else {
        panic!("{out:?}")
    };
    assert!(
        (r[2] - 1.0).abs() < 1e-15 && (r[3] - 1.0).abs() < 1e-15,
        "{r:?}"
    );
    // A header in another order, then rows in it; text in a number is malformed.
    let (out, tally) = lines(
        &format,
        &[b"t_ms,HZ,HY,HX,GZ,GY,GX\r\n5,0,0,50000,1000,500,0\r\n6,0,0,1,x,0,0\r\n7,1,2\r\n"],
    );
    assert_eq!(out[0], Line::Skipped);
    let Line::Reading(r) = out[1] else {
        panic!("{out:?}")
    };
    assert!(
        (r[1] + 0.5).abs() < 1e-15 && (r[2] - 1.0).abs() < 1e-15,
        "{r:?}"
    );
    assert!(matches!(&out[2], Line::Malformed(w) if w == "`x` is not a number"));
    assert!(matches!(&out[3], Line::Malformed(w) if w.contains("3 fields")));
    assert_eq!((tally.parsed, tally.malformed, tally.skipped), (1, 2, 1));
}

#[test]
fn an_overlong_line_is_dropped_whole_and_the_splitter_stays_bounded() {
    let mut stream = b"Raw:0,0,8192,0,0,0,500,0,0\n".to_vec();
    stream.extend(std::iter::repeat_n(b'7', 1 << 20));
    stream.extend_from_slice(b"\nRaw:0,0,8192,0,0,0,500,0,0\n");
    for chunk in [1 << 12, 1000, 7] {
        let chunks: Vec<&[u8]> = stream.chunks(chunk).collect();
        let (out, tally) = lines(&LineFormat::MotionCal, &chunks);
        assert_eq!((tally.lines, tally.parsed, tally.malformed), (3, 2, 1));
        assert!(matches!(&out[1], Line::Malformed(w) if w.contains("longer than 4096")));
    }
}

#[test]
fn binary_noise_is_counted_never_a_panic_or_a_nan() {
    let mut draws = Draws::new(11);
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let noise: Vec<u8> = (0..200_000)
        .map(|_| (draws.uniform() * 256.0) as u8)
        .collect();
    for format in [
        LineFormat::MotionCal,
        LineFormat::Uni,
        LineFormat::Csv(Box::new(ToolProfile::normalised())),
    ] {
        let chunks: Vec<&[u8]> = noise.chunks(333).collect();
        let (out, tally) = lines(&format, &chunks);
        assert_eq!(tally.lines, tally.parsed + tally.skipped + tally.malformed);
        for line in out {
            if let Line::Reading(r) = line {
                assert!(r.iter().all(|x| x.is_finite()), "{r:?}");
            }
        }
    }
}

#[test]
fn the_format_is_detected_from_the_first_lines() {
    let csv = ToolProfile::normalised();
    let detect = |lines: &[&[u8]]| detect(lines, &csv, &EARTH).map(|f| f.name());
    assert_eq!(
        detect(&[b"Raw:0,0,8192,0,0,0,500,0,0", b"Cal1:1"]),
        Some("motioncal")
    );
    assert_eq!(detect(&[b"Uni:0,0,9.8,0,0,0,50,0,0"]), Some("uni"));
    assert_eq!(
        detect(&[b"gx,gy,gz,Fx,Fy,Fz", b"0,0,1,0.3,0,0.9"]),
        Some("csv")
    );
    assert_eq!(detect(&[b"hello", b"\xff"]), None);
}
