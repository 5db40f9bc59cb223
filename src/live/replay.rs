//! A recording ([`super::record`]) played back as a [`Port`]: its rows at their recorded
//! times, at 1×, 10× or as fast as frames allow, pausable, with a position to seek to. The
//! pipeline reads it under the recording's profile
//! ([`super::record::profile_of_header`]).

use super::port::{Port, PortEvent};

/// How fast a replay plays.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Speed {
    /// As recorded.
    #[default]
    One,
    /// Ten times as fast.
    Ten,
    /// As many rows a frame as the pipeline takes.
    Fast,
}

impl Speed {
    /// All three, in order.
    pub const ALL: [Self; 3] = [Self::One, Self::Ten, Self::Fast];

    /// The label, in English (shown through `Lang::tr`).
    #[must_use]
    pub const fn label(self) -> &'static str {
        match self {
            Self::One => "1×",
            Self::Ten => "10×",
            Self::Fast => crate::lang::tx("as fast as frames allow"),
        }
    }
}

/// A recording, playing.
#[derive(Clone, Debug)]
pub struct ReplayPort {
    /// The recording's file name.
    pub name: String,
    header: String,
    rows: Vec<(f64, String)>,
    next: usize,
    position_ms: f64,
    /// How fast it plays.
    pub speed: Speed,
    /// Whether it is paused.
    pub paused: bool,
    phase: Phase,
}

/// Where a replay's port is in its life.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Phase {
    /// Not yet reported open.
    Opening,
    /// Playing.
    Playing,
    /// Asked to close: the next poll says so.
    Closing,
    /// Closed.
    Closed,
}

impl ReplayPort {
    /// The recording `text` called `name`.
    ///
    /// # Errors
    /// Why it is not a recording (no `t_ms` column first, a time that is not a number), in
    /// English.
    pub fn new(name: &str, text: &str) -> Result<Self, String> {
        let mut lines = text.lines();
        let header = lines.next().unwrap_or_default().trim().to_owned();
        if !header.starts_with("t_ms,") {
            return Err(format!(
                "{name} is not a recording of the Live tab: its first line does not start \
                 with t_ms,"
            ));
        }
        let mut rows = Vec::new();
        for (n, line) in (2..).zip(lines) {
            let line = line.trim();
            if line.is_empty() {
                continue;
            }
            let t = line
                .split(',')
                .next()
                .and_then(|t| t.trim().parse::<f64>().ok())
                .filter(|t| t.is_finite() && *t >= 0.0)
                .ok_or_else(|| format!("{name}, line {n}: the time is not a number of ms"))?;
            rows.push((t, line.to_owned()));
        }
        Ok(Self {
            name: name.to_owned(),
            header,
            rows,
            next: 0,
            position_ms: 0.0,
            speed: Speed::One,
            paused: false,
            phase: Phase::Opening,
        })
    }

    /// The recording's header line.
    #[must_use]
    pub fn header(&self) -> &str {
        &self.header
    }

    /// The recording's length, ms.
    #[must_use]
    pub fn duration_ms(&self) -> f64 {
        self.rows.last().map_or(0.0, |r| r.0)
    }

    /// Where it is, ms from the start.
    #[must_use]
    pub const fn position_ms(&self) -> f64 {
        self.position_ms
    }

    /// Rows played so far.
    #[must_use]
    pub const fn played(&self) -> usize {
        self.next
    }

    /// Rows in the recording.
    #[must_use]
    pub fn len(&self) -> usize {
        self.rows.len()
    }

    /// Whether the recording has no rows.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// Goes to `ms` from the start (clamped to the recording).
    pub fn seek(&mut self, ms: f64) {
        let ms = if ms.is_finite() { ms } else { 0.0 };
        self.position_ms = ms.clamp(0.0, self.duration_ms());
        self.next = self.rows.partition_point(|r| r.0 < self.position_ms);
    }

    /// Lets `dt_ms` of the frame's time pass.
    pub fn advance(&mut self, dt_ms: f64) {
        if self.paused || !dt_ms.is_finite() || dt_ms <= 0.0 {
            return;
        }
        let factor = match self.speed {
            Speed::One => 1.0,
            Speed::Ten => 10.0,
            Speed::Fast => f64::INFINITY,
        };
        self.position_ms = (self.position_ms + dt_ms * factor).min(self.duration_ms());
    }
}

impl Port for ReplayPort {
    fn poll(&mut self, max_bytes: usize) -> Vec<PortEvent> {
        let mut events = Vec::new();
        if self.phase == Phase::Closed {
            return events;
        }
        let mut bytes = Vec::new();
        if self.phase == Phase::Opening {
            self.phase = Phase::Playing;
            events.push(PortEvent::Opened {
                name: self.name.clone(),
            });
            bytes.extend(self.header.as_bytes());
            bytes.push(b'\n');
        }
        while self.phase == Phase::Playing
            && self.next < self.rows.len()
            && self.rows[self.next].0 <= self.position_ms
            && bytes.len() < max_bytes
        {
            bytes.extend(self.rows[self.next].1.as_bytes());
            bytes.push(b'\n');
            self.next += 1;
        }
        if self.speed == Speed::Fast && self.next < self.rows.len() && !self.paused {
            // Fast: the position is where the rows taken have got to.
            self.position_ms = self.rows[self.next].0;
        }
        if !bytes.is_empty() {
            events.push(PortEvent::Bytes(bytes));
        }
        if self.phase == Phase::Closing {
            self.phase = Phase::Closed;
            events.push(PortEvent::Closed { reason: None });
        }
        events
    }

    fn close(&mut self) {
        if self.phase != Phase::Closed {
            self.phase = Phase::Closing;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const REC: &str = "t_ms,gx,gy,gz,Fx,Fy,Fz\n0,0,0,1,1,0,0\n10,0,0,1,1,0,0\n20,0,0,1,1,0,0\n\
                       1000,0,0,1,1,0,0\n";

    #[allow(clippy::naive_bytecount)] // a test's few bytes
    fn rows(events: &[PortEvent]) -> usize {
        events
            .iter()
            .map(|e| match e {
                PortEvent::Bytes(b) => b.iter().filter(|&&c| c == b'\n').count(),
                _ => 0,
            })
            .sum()
    }

    #[test]
    fn rows_come_at_their_times_at_each_speed_and_a_seek_jumps() {
        let mut r = ReplayPort::new("a.csv", REC).unwrap();
        assert_eq!(r.len(), 4);
        // The header and the row at 0.
        assert_eq!(rows(&r.poll(1 << 16)), 2);
        r.advance(15.0);
        assert_eq!(rows(&r.poll(1 << 16)), 1);
        r.paused = true;
        r.advance(5000.0);
        assert_eq!(rows(&r.poll(1 << 16)), 0);
        r.paused = false;
        r.speed = Speed::Ten;
        r.advance(50.0);
        assert_eq!(rows(&r.poll(1 << 16)), 1, "at 500 ms");
        r.seek(0.0);
        assert_eq!(r.played(), 0);
        r.speed = Speed::Fast;
        r.advance(1.0);
        assert_eq!(rows(&r.poll(1 << 16)), 4);
        assert!((r.position_ms() - 1000.0).abs() < 1e-12);
        r.close();
        assert_eq!(r.poll(10), vec![PortEvent::Closed { reason: None }]);
        assert!(ReplayPort::new("b.csv", "gx,gy\n1,2\n").is_err());
        let bad = ReplayPort::new("c.csv", "t_ms,gx\nx,1\n").unwrap_err();
        assert!(bad.contains("line 2"), "{bad}");
    }
}
