//! The simulated board as a [`Port`]: review's [`Board`] (the layout as built, with its
//! biases and scales; reading noise; still at an orientation or the scripted tumble) writing
//! its lines as time passes — the same bytes a real board sends, through the same pipeline,
//! with its truth known.

use fluxgate_model::Orientation;
use fluxgate_review::board::Board;
use fluxgate_review::line_protocol::LineFormat;

use super::port::{Port, PortEvent};
use crate::state::measured::Truth;

/// The most lines one poll writes; lines due beyond them (a long pause) are skipped.
pub const MAX_LINES_PER_POLL: u64 = 10_000;

/// Whether the board is plugged in.
#[derive(Clone, Debug, PartialEq, Eq)]
enum Plug {
    /// Streaming (once opened).
    In,
    /// Pulled out (`Some`: unplugged, why) or asked to close (`None`): the next poll says so.
    Pulled(Option<String>),
    /// Closed, and said so.
    Out,
}

/// The simulated board, streaming.
#[derive(Clone, Debug)]
pub struct SimPort {
    /// The board.
    pub board: Board,
    /// The lines' format.
    pub format: LineFormat,
    elapsed_ms: f64,
    next_line: u64,
    opened: bool,
    plug: Plug,
    skipped_bytes: u64,
    last_line: Option<u64>,
}

impl SimPort {
    /// The board writing `format`'s lines from time 0.
    #[must_use]
    pub const fn new(board: Board, format: LineFormat) -> Self {
        Self {
            board,
            format,
            elapsed_ms: 0.0,
            next_line: 0,
            opened: false,
            plug: Plug::In,
            skipped_bytes: 0,
            last_line: None,
        }
    }

    /// Lets `dt_ms` pass: the lines due by then are written at the next poll.
    pub fn advance(&mut self, dt_ms: f64) {
        if dt_ms.is_finite() && dt_ms > 0.0 {
            self.elapsed_ms += dt_ms;
        }
    }

    /// Unplugs the board: the next poll reports it closed with `reason` (for tests and the
    /// lesson on what an unplugged board does).
    pub fn unplug(&mut self, reason: &str) {
        self.plug = Plug::Pulled(Some(reason.to_owned()));
    }

    /// The orientation and dip of the last line written; `None` before the first.
    #[must_use]
    pub fn truth(&self) -> Option<Truth> {
        let o: Orientation = self.board.orientation(self.last_line?);
        Some(Truth {
            alpha: o.azimuth.full_turn_degrees(),
            theta: o.zenith.degrees(),
            phi: o.visir.full_turn_degrees(),
            dip: self.board.reference.dip,
        })
    }

    /// Lines due by now: those whose time `i / rate` has come.
    fn due(&self) -> u64 {
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // finite, ≥ 0
        let n = (self.elapsed_ms / 1000.0 * self.board.rate_hz).floor() as u64;
        n + 1
    }
}

impl Port for SimPort {
    fn poll(&mut self, max_bytes: usize) -> Vec<PortEvent> {
        let mut events = Vec::new();
        if self.plug != Plug::In {
            let Plug::Pulled(reason) = std::mem::replace(&mut self.plug, Plug::Out) else {
                return events;
            };
            if self.opened {
                self.opened = false;
                events.push(PortEvent::Closed { reason });
            }
            return events;
        }
        let mut bytes = Vec::new();
        if !self.opened {
            self.opened = true;
            events.push(PortEvent::Opened {
                name: "simulated board".to_owned(),
            });
            if let Some(header) = Board::header(&self.format) {
                bytes.extend(header.as_bytes());
                bytes.push(b'\n');
            }
        }
        let due = self.due();
        if due > self.next_line + MAX_LINES_PER_POLL {
            let skip = due - MAX_LINES_PER_POLL - self.next_line;
            self.skipped_bytes += skip * 64;
            self.next_line += skip;
        }
        while self.next_line < due && bytes.len() < max_bytes {
            bytes.extend(self.board.line(&self.format, self.next_line).as_bytes());
            bytes.extend(b"\r\n");
            self.last_line = Some(self.next_line);
            self.next_line += 1;
        }
        if !bytes.is_empty() {
            events.push(PortEvent::Bytes(bytes));
        }
        events
    }

    fn dropped_bytes(&self) -> u64 {
        self.skipped_bytes
    }

    fn close(&mut self) {
        if self.plug == Plug::In {
            self.plug = Plug::Pulled(None);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::live::pipeline::{FormatChoice, Pipeline};
    use fluxgate_review::board::Motion;
    use fluxgate_review::profile::{Reference, ToolProfile};

    fn port(motion: Motion) -> SimPort {
        let board = Board {
            layout: fluxgate_review::layout_file::parse(r#"{"beta1": 30, "bias_x": 0.02}"#)
                .unwrap(),
            reference: Reference {
                gravity: 9.81,
                field: 50_000.0,
                dip: 70.0,
            },
            noise: 0.0,
            motion,
            rate_hz: 50.0,
            seed: 1,
        };
        SimPort::new(board, LineFormat::Uni)
    }

    #[test]
    fn lines_come_with_time_and_read_back_as_the_boards_readings() {
        let mut p = port(Motion::Tumble);
        let reference = p.board.reference;
        let mut pipe = Pipeline::new(
            FormatChoice::Detect,
            ToolProfile::normalised(),
            reference,
            1,
        );
        let mut t = 0.0;
        let mut read = Vec::new();
        let mut opened = false;
        for _ in 0..40 {
            p.advance(25.0);
            t += 25.0;
            for e in p.poll(1 << 16) {
                match e {
                    PortEvent::Opened { .. } => opened = true,
                    PortEvent::Bytes(b) => pipe.feed(&b, t),
                    PortEvent::Closed { .. } => panic!("closed"),
                }
            }
            read.extend(pipe.drain());
        }
        assert!(opened);
        // One second at 50 Hz: lines 0 to 50.
        assert_eq!(read.len(), 51);
        for (i, r) in (0u64..).zip(&read) {
            let truth = p.board.readings(i);
            assert!(
                r.values
                    .iter()
                    .zip(truth)
                    .all(|(a, b)| (a - b).abs() < 1e-12)
            );
        }
        let truth = p.truth().unwrap();
        let o = p.board.orientation(50);
        assert!((truth.theta - o.zenith.degrees()).abs() < 1e-12);
        p.unplug("the cable came out");
        assert_eq!(
            p.poll(100),
            vec![PortEvent::Closed {
                reason: Some("the cable came out".into())
            }]
        );
        assert!(p.poll(100).is_empty());
    }

    #[test]
    fn a_poll_writes_at_most_about_max_bytes_and_a_long_pause_skips() {
        let mut p = port(Motion::Still(Orientation::from_degrees(1.0, 2.0, 3.0)));
        p.advance(1000.0 * 3600.0);
        let events = p.poll(1000);
        let bytes: usize = events
            .iter()
            .map(|e| match e {
                PortEvent::Bytes(b) => b.len(),
                _ => 0,
            })
            .sum();
        assert!((1000..1200).contains(&bytes), "{bytes}");
        assert!(p.dropped_bytes() > 0);
    }
}
