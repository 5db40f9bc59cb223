//! A live session recorded as CSV: a time column `t_ms` (ms since the recording began), the
//! board's raw columns as it sent them, and the tool profile that reads them — so that
//! `fluxgate solve --profile`, `fluxgate qc --profile` and the Survey tab read the file as it
//! is. `Raw:` lines keep their counts (the profile's scales make them g and µT, its signs make
//! the specific force the model's gravity), `Uni:` lines their m/s², rad/s and µT; CSV lines
//! are kept whole, under their profile.

use fluxgate_review::line_protocol::LineFormat;
use fluxgate_review::profile::ToolProfile;

/// The most rows a recording keeps (about 5.5 hours at 100 Hz, some 100 MB); later readings
/// are not recorded and the Live tab says so.
pub const MAX_ROWS: usize = 2_000_000;

/// A recording under way.
#[derive(Clone, Debug)]
pub struct Recording {
    format: LineFormat,
    header: String,
    rows: Vec<String>,
    start_ms: Option<f64>,
    /// Readings that came after [`MAX_ROWS`].
    pub over: u64,
}

/// The profile that reads a recording of `format`'s lines (the one the parser converts them
/// through: [`LineFormat::profile`]).
#[must_use]
pub fn profile(format: &LineFormat) -> ToolProfile {
    format.profile()
}

/// The profile of a recording whose header is `header` (`t_ms,…`): a `Raw:` or `Uni:`
/// recording's, known by its column names; else `csv`.
#[must_use]
pub fn profile_of_header(header: &str, csv: &ToolProfile) -> ToolProfile {
    for format in [LineFormat::MotionCal, LineFormat::Uni] {
        let names = format.nine_columns().map(|n| n.join(","));
        if names.is_some_and(|n| header.trim().strip_prefix("t_ms,") == Some(n.as_str())) {
            return profile(&format);
        }
    }
    csv.clone()
}

impl Recording {
    /// A recording of `format`'s lines; `stream_header` is the CSV header the stream sent
    /// (else the profile's column names are written).
    #[must_use]
    pub fn new(format: &LineFormat, stream_header: Option<&str>) -> Self {
        let columns = match (format, format.nine_columns()) {
            (_, Some(names)) => names.join(","),
            (LineFormat::Csv(p), None) => {
                stream_header.map_or_else(|| p.column_names().join(","), str::to_owned)
            }
            _ => String::new(),
        };
        Self {
            format: format.clone(),
            header: format!("t_ms,{columns}"),
            rows: Vec::new(),
            start_ms: None,
            over: 0,
        }
    }

    /// Records one reading's line, received at `t_ms`.
    pub fn push(&mut self, t_ms: f64, line: &str) {
        if self.rows.len() >= MAX_ROWS {
            self.over += 1;
            return;
        }
        let start = *self.start_ms.get_or_insert(t_ms);
        let values = match self.format {
            LineFormat::MotionCal => line.trim().strip_prefix("Raw:"),
            LineFormat::Uni => line.trim().strip_prefix("Uni:"),
            LineFormat::Csv(_) => Some(line.trim()),
        };
        if let Some(values) = values {
            let values: Vec<&str> = values.split(',').map(str::trim).collect();
            self.rows.push(format!(
                "{:.0},{}",
                (t_ms - start).max(0.0),
                values.join(",")
            ));
        }
    }

    /// Rows recorded.
    #[must_use]
    pub fn rows(&self) -> usize {
        self.rows.len()
    }

    /// The CSV's text: the header, then a row per reading.
    #[must_use]
    pub fn csv(&self) -> String {
        let mut out = String::with_capacity(self.header.len() + 1 + self.rows.len() * 64);
        out.push_str(&self.header);
        out.push('\n');
        for row in &self.rows {
            out.push_str(row);
            out.push('\n');
        }
        out
    }

    /// The profile file that reads it (JSON, as `--profile FILE` takes).
    #[must_use]
    pub fn profile_json(&self) -> String {
        profile(&self.format).to_json()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::live::pipeline::{FormatChoice, Pipeline};
    use fluxgate_review::board::{Board, Motion};
    use fluxgate_review::profile::{Reference, STANDARD_GRAVITY};

    /// A recording read back under its profile gives the readings the lines gave, for each
    /// format; its profile survives JSON.
    #[test]
    fn a_recording_reads_back_under_its_profile_as_the_lines_did() {
        let reference = Reference {
            gravity: STANDARD_GRAVITY,
            field: 50_000.0,
            dip: 70.0,
        };
        let board = Board {
            layout: fluxgate_review::layout_file::parse(r#"{"beta1": 30}"#).unwrap(),
            reference,
            noise: 0.0,
            motion: Motion::Tumble,
            rate_hz: 100.0,
            seed: 1,
        };
        let csv = LineFormat::Csv(Box::new(ToolProfile::si()));
        for format in [LineFormat::MotionCal, LineFormat::Uni, csv] {
            let mut live = Pipeline::new(
                FormatChoice::Fixed(format.clone()),
                ToolProfile::normalised(),
                reference,
                1,
            );
            let mut text = Board::header(&format).map(|h| h + "\n").unwrap_or_default();
            for i in 0..30 {
                text.push_str(&board.line(&format, i));
                text.push('\n');
            }
            live.feed(text.as_bytes(), 10.0);
            let mut rec = Recording::new(&format, live.header());
            let read = live.drain();
            for r in &read {
                rec.push(r.t_ms, &r.line);
            }
            let file = rec.csv();
            let p = ToolProfile::parse(&rec.profile_json()).unwrap();
            assert_eq!(p, profile(&format));
            let header = file.lines().next().unwrap();
            assert_eq!(profile_of_header(header, &ToolProfile::si()), p);
            let mut back = Pipeline::new(
                FormatChoice::Fixed(LineFormat::Csv(Box::new(p))),
                ToolProfile::normalised(),
                reference,
                1,
            );
            back.feed(file.as_bytes(), 0.0);
            let again = back.drain();
            assert_eq!(again.len(), 30, "{}", format.name());
            for (a, b) in read.iter().zip(&again) {
                assert!(
                    a.values
                        .iter()
                        .zip(b.values)
                        .all(|(x, y)| (x - y).abs() < 1e-12),
                    "{} {:?} {:?}",
                    format.name(),
                    a.values,
                    b.values
                );
            }
        }
    }
}
