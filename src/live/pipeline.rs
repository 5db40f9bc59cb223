//! The live pipeline, the same for every source: a [`crate::live::port::Port`]'s bytes →
//! lines ([`LineSplitter`]) → readings in the model's units ([`LineParser`], the format
//! detected from the first lines or chosen; the profile's units and the place's reference
//! field and gravity divided out) → a bounded queue (what overflows it is dropped and
//! counted, never a growing buffer) → a smoothing window of the last N readings. Plain, no
//! UI: natively testable.

use std::collections::VecDeque;

use fluxgate_review::line_protocol::{Line, LineFormat, LineParser, LineSplitter, Split, detect};
use fluxgate_review::profile::{Reference, ToolProfile};

/// Readings the queue holds between two frames; more are dropped (the oldest first) and
/// counted in [`Counters::dropped`].
pub const QUEUE: usize = 4096;

/// Lines held to detect the format from.
pub const DETECT_LINES: usize = 6;

pub use crate::state::live::MAX_WINDOW;

/// Which format the lines are read in.
#[derive(Clone, Debug, PartialEq)]
pub enum FormatChoice {
    /// Detected from the first lines ([`detect`]).
    Detect,
    /// This one.
    Fixed(LineFormat),
}

/// What the pipeline has seen.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Counters {
    /// Lines ended.
    pub lines: u64,
    /// Readings parsed.
    pub parsed: u64,
    /// Lines that were not the format's (garbage, overlong, a baud mismatch's noise).
    pub malformed: u64,
    /// Readings dropped because the queue was full.
    pub dropped: u64,
    /// Readings per second over the last second.
    pub rate_hz: f64,
}

/// One reading out of the pipeline.
#[derive(Clone, Debug, PartialEq)]
pub struct LiveReading {
    /// When its line ended, ms on the pipeline's clock (spread evenly over the time between
    /// two feeds, for the lines of one chunk).
    pub t_ms: f64,
    /// `g_x … F_z` in the model's units.
    pub values: [f64; 6],
    /// The line's text, as received (for a recording).
    pub line: String,
}

/// The pipeline from bytes to readings.
#[derive(Debug)]
pub struct Pipeline {
    splitter: LineSplitter,
    parser: Option<LineParser>,
    choice: FormatChoice,
    csv: ToolProfile,
    reference: Reference,
    /// Lines held while the format is detected (each at most `MAX_LINE` bytes).
    held: VecDeque<Vec<u8>>,
    /// The CSV header seen, as received.
    header: Option<String>,
    queue: VecDeque<LiveReading>,
    window: VecDeque<[f64; 6]>,
    window_len: usize,
    recent: VecDeque<f64>,
    last_feed_ms: Option<f64>,
    counters: Counters,
}

impl Pipeline {
    /// A pipeline reading `choice`'s format (`csv` for CSV lines), readings divided by
    /// `reference`, smoothed over `window` readings (1 to [`MAX_WINDOW`]).
    #[must_use]
    pub fn new(
        choice: FormatChoice,
        csv: ToolProfile,
        reference: Reference,
        window: usize,
    ) -> Self {
        let parser = match &choice {
            FormatChoice::Detect => None,
            FormatChoice::Fixed(f) => Some(LineParser::new(f.clone(), reference)),
        };
        Self {
            splitter: LineSplitter::default(),
            parser,
            choice,
            csv,
            reference,
            held: VecDeque::new(),
            header: None,
            queue: VecDeque::new(),
            window: VecDeque::new(),
            window_len: window.clamp(1, MAX_WINDOW),
            recent: VecDeque::new(),
            last_feed_ms: None,
            counters: Counters::default(),
        }
    }

    /// The format the lines are read in; `None` while it is being detected.
    #[must_use]
    pub fn format(&self) -> Option<&LineFormat> {
        self.parser.as_ref().map(LineParser::format)
    }

    /// How the format is chosen.
    #[must_use]
    pub const fn choice(&self) -> &FormatChoice {
        &self.choice
    }

    /// The reference the readings are divided by.
    #[must_use]
    pub const fn reference(&self) -> &Reference {
        &self.reference
    }

    /// The CSV header line the stream sent, if any.
    #[must_use]
    pub fn header(&self) -> Option<&str> {
        self.header.as_deref()
    }

    /// The counters so far.
    #[must_use]
    pub const fn counters(&self) -> Counters {
        self.counters
    }

    /// The smoothing window's length.
    #[must_use]
    pub const fn window_len(&self) -> usize {
        self.window_len
    }

    /// Sets the smoothing window's length (1 to [`MAX_WINDOW`]), dropping the oldest readings
    /// beyond it.
    pub fn set_window(&mut self, n: usize) {
        self.window_len = n.clamp(1, MAX_WINDOW);
        while self.window.len() > self.window_len {
            self.window.pop_front();
        }
    }

    /// Feeds a chunk of bytes received by `now_ms`.
    pub fn feed(&mut self, chunk: &[u8], now_ms: f64) {
        let mut ended: Vec<Result<LiveReading, ()>> = Vec::new();
        let mut splitter = std::mem::take(&mut self.splitter);
        splitter.feed(chunk, |split| self.split(split, &mut ended));
        self.splitter = splitter;
        let from = self.last_feed_ms.unwrap_or(now_ms).min(now_ms);
        self.last_feed_ms = Some(now_ms);
        let readings: Vec<LiveReading> = ended.into_iter().filter_map(Result::ok).collect();
        #[allow(clippy::cast_precision_loss)] // a chunk's lines, far below 2^52
        let n = readings.len() as f64;
        for (i, mut r) in (1u32..).zip(readings) {
            r.t_ms = from + (now_ms - from) * f64::from(i) / n;
            self.push(r);
        }
        self.rate(now_ms);
    }

    /// One line out of the splitter: held while the format is detected, else parsed.
    fn split(&mut self, split: Split<'_>, out: &mut Vec<Result<LiveReading, ()>>) {
        if self.parser.is_some() {
            self.parse(split, out);
            return;
        }
        self.counters.lines += 1;
        match split {
            Split::Overlong => self.counters.malformed += 1,
            Split::Line(bytes) if bytes.iter().all(u8::is_ascii_whitespace) => {}
            Split::Line(bytes) => {
                self.held.push_back(bytes.to_vec());
                if self.held.len() >= DETECT_LINES {
                    self.try_detect(out);
                }
            }
        }
    }

    /// Detects the format from the lines held; if none reads them, the oldest is malformed.
    fn try_detect(&mut self, out: &mut Vec<Result<LiveReading, ()>>) {
        let lines: Vec<&[u8]> = self.held.iter().map(Vec::as_slice).collect();
        if let Some(format) = detect(&lines, &self.csv, &self.reference) {
            self.parser = Some(LineParser::new(format, self.reference));
            let held = std::mem::take(&mut self.held);
            for line in held {
                // Counted already when held.
                self.counters.lines -= 1;
                self.parse(Split::Line(&line), out);
            }
        } else {
            self.held.pop_front();
            self.counters.malformed += 1;
        }
    }

    fn parse(&mut self, split: Split<'_>, out: &mut Vec<Result<LiveReading, ()>>) {
        let Some(parser) = self.parser.as_mut() else {
            return;
        };
        self.counters.lines += 1;
        let text = match split {
            Split::Line(bytes) => String::from_utf8_lossy(bytes).into_owned(),
            Split::Overlong => String::new(),
        };
        match parser.line(split) {
            Line::Reading(values) if values.iter().all(|v| v.is_finite()) => {
                self.counters.parsed += 1;
                out.push(Ok(LiveReading {
                    t_ms: 0.0,
                    values,
                    line: text.trim().to_owned(),
                }));
            }
            Line::Reading(_) | Line::Malformed(_) => self.counters.malformed += 1,
            Line::Skipped => {
                if matches!(parser.format(), LineFormat::Csv(_)) && !text.trim().is_empty() {
                    self.header = Some(text.trim().to_owned());
                }
            }
        }
    }

    /// Queues a reading; the oldest is dropped when the queue is full.
    fn push(&mut self, reading: LiveReading) {
        if self.queue.len() >= QUEUE {
            self.queue.pop_front();
            self.counters.dropped += 1;
        }
        self.window.push_back(reading.values);
        if self.window.len() > self.window_len {
            self.window.pop_front();
        }
        self.recent.push_back(reading.t_ms);
        if self.recent.len() > QUEUE {
            self.recent.pop_front();
        }
        self.queue.push_back(reading);
    }

    fn rate(&mut self, now_ms: f64) {
        while self.recent.front().is_some_and(|&t| t < now_ms - 1000.0) {
            self.recent.pop_front();
        }
        #[allow(clippy::cast_precision_loss)] // at most QUEUE
        let n = self.recent.len() as f64;
        self.counters.rate_hz = n;
    }

    /// The readings queued since the last call, oldest first.
    pub fn drain(&mut self) -> Vec<LiveReading> {
        self.queue.drain(..).collect()
    }

    /// Readings waiting in the queue.
    #[must_use]
    pub fn queued(&self) -> usize {
        self.queue.len()
    }

    /// The mean of the last [`Pipeline::window_len`] readings; `None` before the first.
    #[must_use]
    pub fn smoothed(&self) -> Option<[f64; 6]> {
        if self.window.is_empty() {
            return None;
        }
        let mut sum = [0.0; 6];
        for r in &self.window {
            for (s, v) in sum.iter_mut().zip(r) {
                *s += v;
            }
        }
        #[allow(clippy::cast_precision_loss)] // at most MAX_WINDOW
        let n = self.window.len() as f64;
        Some(sum.map(|s| s / n))
    }

    /// Bytes held for the line under way (at most the protocol's `MAX_LINE`).
    #[must_use]
    pub fn pending_bytes(&self) -> usize {
        self.splitter.pending() + self.held.iter().map(Vec::len).sum::<usize>()
    }
}

#[cfg(test)]
mod tests;
