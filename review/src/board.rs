//! A simulated sensor board: the lines a board would send ([`crate::line_protocol`]'s
//! formats) for the sensor as built (its layout, biases and scales: a hard-iron bias is a
//! bias), reading noise and a motion. `fluxgate emit` prints them, the lab's simulated board
//! streams them through the same parser a real board's bytes go through.

use fluxgate_model::{Angle, Field, Layout, Orientation, forward};

use crate::Draws;
use crate::line_protocol::LineFormat;
use crate::profile::{Reference, STANDARD_GRAVITY};

/// How the board moves.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Motion {
    /// Held at one orientation.
    Still(Orientation),
    /// A slow scripted tumble through every direction: [`tumble`].
    Tumble,
}

/// The tumble's orientation `t` seconds in: α turns at 15°/s, φ at 40°/s, and θ swings
/// through 5°…175° once every 40 s (`θ = 90° − 85° cos(2π t / 40)`), so the board passes near
/// vertical (where α is undefined) twice a period.
#[must_use]
pub fn tumble(t: f64) -> Orientation {
    let theta = 90.0 - 85.0 * libm::cos(core::f64::consts::TAU * t / 40.0);
    Orientation {
        azimuth: Angle::from_degrees(15.0 * t).wrapped_full_turn(),
        zenith: Angle::from_degrees(theta),
        visir: Angle::from_degrees(40.0 * t).wrapped_full_turn(),
    }
}

/// Adds reading noise to `values` (`g_x … F_z`, the model's units): normal, 1σ `sigma[0]` on
/// the accelerometers and `sigma[1]` on the fluxgates, from a stream of its own seeded by
/// `seed` and `row`, so that a row reads the same whatever rows come before it and whichever
/// core makes it (`fluxgate simulate --noise-*` and the simulated board both draw here).
pub fn add_noise(values: &mut [f64; 6], sigma: [f64; 2], seed: u64, row: u64) {
    let mut draws = Draws::new(seed ^ row.wrapping_mul(0x9E37_79B9_7F4A_7C15));
    for (k, v) in values.iter_mut().enumerate() {
        *v += sigma[k / 3] * draws.normal();
    }
}

/// A simulated board.
#[derive(Clone, Debug)]
pub struct Board {
    /// The sensor as built.
    pub layout: Layout,
    /// The place's magnitudes and dip.
    pub reference: Reference,
    /// Reading noise, 1σ per channel as a fraction of |G| and |M|.
    pub noise: f64,
    /// How it moves.
    pub motion: Motion,
    /// Lines per second (the tumble's clock).
    pub rate_hz: f64,
    /// The noise's seed.
    pub seed: u64,
}

impl Board {
    /// The orientation of line `i`.
    #[must_use]
    pub fn orientation(&self, i: u64) -> Orientation {
        match self.motion {
            Motion::Still(o) => o,
            #[allow(clippy::cast_precision_loss)] // line counts far below 2^52
            Motion::Tumble => tumble(i as f64 / self.rate_hz),
        }
    }

    /// Line `i`'s readings in the model's units (with noise from a stream of its own, seeded
    /// by the seed and `i`).
    #[must_use]
    pub fn readings(&self, i: u64) -> [f64; 6] {
        let o = self.orientation(i);
        let r = forward::simulate_with(
            &o,
            &Field::from_dip_degrees(self.reference.dip),
            self.layout.fluxgates_from_body(),
            &self.layout.channels,
        );
        let mut values = r.to_array();
        if self.noise > 0.0 {
            add_noise(&mut values, [self.noise; 2], self.seed, i);
        }
        values
    }

    /// Line `i` as the board writes it in `format` (no line ending; a CSV board's header is
    /// [`Board::header`]).
    #[must_use]
    pub fn line(&self, format: &LineFormat, i: u64) -> String {
        let v = self.readings(i);
        let g = [v[0], v[1], v[2]].map(|x| x * self.reference.gravity);
        let f = [v[3], v[4], v[5]].map(|x| x * self.reference.field);
        match format {
            // Specific force a = −g; counts of 1/8192 g and 0.1 µT.
            LineFormat::MotionCal => {
                #[allow(clippy::cast_possible_truncation)] // rounded, far within i64
                let count = |x: f64| libm::round(x) as i64;
                let a = g.map(|x| count(-x / STANDARD_GRAVITY * 8192.0));
                let m = f.map(|x| count(x / 100.0));
                format!(
                    "Raw:{},{},{},0,0,0,{},{},{}",
                    a[0], a[1], a[2], m[0], m[1], m[2]
                )
            }
            // Each float's shortest decimal that reads back to it, so that the motion comes
            // back to 1e-9° (a sketch prints 3 to 5 decimals); `+ 0.0` makes −0 a 0.
            LineFormat::Uni => {
                let a = g.map(|x| -x + 0.0);
                let m = f.map(|x| x / 1e3 + 0.0);
                format!(
                    "Uni:{},{},{},0,0,0,{},{},{}",
                    a[0], a[1], a[2], m[0], m[1], m[2]
                )
            }
            LineFormat::Csv(profile) => {
                let raw = profile.from_model(v, &self.reference);
                raw.map(|x| x.to_string()).join(",")
            }
        }
    }

    /// The first line a CSV board sends: its profile's columns; `None` for the other formats.
    #[must_use]
    pub fn header(format: &LineFormat) -> Option<String> {
        match format {
            LineFormat::Csv(profile) => Some(profile.column_names().join(",")),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{Board, Motion, tumble};
    use crate::line_protocol::{Line, LineFormat, LineParser, LineSplitter};
    use crate::profile::{Reference, ToolProfile};
    use fluxgate_model::{Method, Orientation, Readings, Recovery, survey};

    fn board(motion: Motion, noise: f64) -> Board {
        Board {
            layout: crate::layout_file::parse(r#"{"beta1": 35, "beta2": 35, "bias_z": 0.01}"#)
                .unwrap(),
            reference: Reference {
                gravity: 9.81,
                field: 51_000.0,
                dip: 68.0,
            },
            noise,
            motion,
            rate_hz: 50.0,
            seed: 3,
        }
    }

    /// The board's lines through the parser give back its readings: exactly in the `uni` and
    /// CSV formats (shortest round-trip floats), to a count in `motioncal`; and they solve to
    /// the board's orientation.
    #[test]
    fn lines_parse_back_to_the_readings_and_solve_to_the_motion() {
        let b = board(Motion::Tumble, 0.0);
        let recovery = Recovery::new(Method::Exact, &b.layout).unwrap();
        let csv = LineFormat::Csv(Box::new(ToolProfile::si()));
        for (format, tolerance) in [
            (LineFormat::Uni, 1e-15),
            (csv, 1e-15),
            (LineFormat::MotionCal, 3e-3),
        ] {
            let mut text = Board::header(&format).map(|h| h + "\n").unwrap_or_default();
            for i in 0..400 {
                text.push_str(&b.line(&format, i));
                text.push_str("\r\n");
            }
            let mut parser = LineParser::new(format.clone(), b.reference);
            let mut read = Vec::new();
            LineSplitter::default().feed(text.as_bytes(), |s| {
                if let Line::Reading(r) = parser.line(s) {
                    read.push(r);
                }
            });
            assert_eq!(read.len(), 400, "{}", format.name());
            for (i, r) in (0u64..).zip(&read) {
                let truth = b.readings(i);
                for (a, t) in r.iter().zip(truth) {
                    assert!(
                        (a - t).abs() <= tolerance * (1.0 + t.abs()),
                        "{} {i}: {r:?} {truth:?}",
                        format.name()
                    );
                }
                if tolerance < 1e-9
                    && let Ok(angles) = survey(&Readings::from_array(*r), &recovery)
                {
                    let o = b.orientation(i);
                    let gap = (angles.zenith - o.zenith).degrees().abs();
                    assert!(gap < 1e-9, "{} {i}", format.name());
                }
            }
        }
    }

    #[test]
    fn a_uni_line_has_no_negative_zero() {
        // Level and heading north: gy is −0.0 before the sign is normalised.
        let b = board(Motion::Still(Orientation::from_degrees(0.0, 0.0, 0.0)), 0.0);
        let line = b.line(&LineFormat::Uni, 0);
        assert!(line.starts_with("Uni:"), "{line}");
        assert!(
            line[4..].split(',').all(|v| v != "-0"),
            "no value is written as -0: {line}"
        );
    }

    #[test]
    #[allow(clippy::float_cmp)] // the same bits, by design
    fn the_tumble_passes_near_vertical_and_noise_is_seeded_by_line() {
        let thetas: Vec<f64> = (0..4000)
            .map(|i| tumble(f64::from(i) / 100.0).zenith.degrees())
            .collect();
        let (lo, hi) = thetas
            .iter()
            .fold((180.0f64, 0.0f64), |(l, h), t| (l.min(*t), h.max(*t)));
        assert!(lo < 5.001 && hi > 174.999, "{lo} {hi}");
        let still = Motion::Still(Orientation::from_degrees(30.0, 60.0, 45.0));
        let (a, b) = (board(still, 1e-3), board(still, 1e-3));
        assert_eq!(a.readings(17), b.readings(17));
        assert_ne!(a.readings(17), a.readings(18));
        let clean = board(still, 0.0).readings(17);
        assert!(
            a.readings(17)
                .iter()
                .zip(clean)
                .all(|(x, y)| (x - y).abs() < 1e-2)
        );
    }
}
