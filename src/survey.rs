//! The Survey tab's work, kept out of its drawing: a survey file (CSV with a header) read
//! through a tool profile ([`fluxgate_review::profile`]) and checked station by station
//! against the reference ([`fluxgate_review::qc::check`], as `fluxgate qc` does), a slice of
//! rows per frame so that a million-row file keeps the frames coming; and the QC table
//! written by the same function the CLI prints it with
//! ([`fluxgate_review::table::RowWriter::qc_row`]), so the two are equal byte for byte.
//!
//! Rows are read as the CLI reads them, by the csv crate's own state machine (`csv-core`):
//! a byte-order mark skipped, fields parted by the separator the header has most of (`,`, `;`
//! or a tab, with a decimal comma after the last two: [`fluxgate_review::delimiter`]), `"…"`
//! quoting with `""` for a quote, records ended by `\n`, blank lines skipped (but counted,
//! before the header too), the numbers' ASCII blanks trimmed, a row whose quoted
//! field runs over a line break or whose value is not a number kept in its place with why (its
//! line and column named), and reading stopped at a record over [`MAX_RECORD`] bytes. Each
//! row keeps only its place in the text, its readings and its verdict; the full QC of a row is
//! computed again when it is shown or exported.

use fluxgate_model::{Layout, Method, Readings, Recovery};
use fluxgate_review::delimiter::{Delimiter, Numbers};
use fluxgate_review::profile::{Reference, ToolProfile};
use fluxgate_review::qc::{LimitSource, Limits, StationQc, Status};
use fluxgate_review::row_error::RowError;
use fluxgate_review::table::{QC_COLUMNS, RowWriter};

mod records;

pub use records::MAX_RECORD;
use records::{Fields, csv_reader, newlines, only_blank_after, read_record, reader_within};

/// The name the Survey tab exports a profile file under (and names in the QC table's
/// command).
pub const PROFILE_FILE: &str = "survey-profile.json";

/// What a survey is checked with.
#[derive(Clone, Debug, PartialEq)]
pub struct SurveySetup {
    /// How the file's columns become the model's readings.
    pub profile: ToolProfile,
    /// The Earth's field and gravity the stations are held against.
    pub reference: Reference,
    /// The limits of the three checks: the same for every station, or each station's own
    /// from the tool's tolerance budget.
    pub limits: LimitSource,
    /// The layout the instrument believes (the exact method's recovery undoes it).
    pub believed: Layout,
    /// The flags of `fluxgate qc` that say the same profile, reference and limits
    /// (`--profile survey-profile.json --place 58.4,1.9,0,2026-06-01 --limits-from
    /// tolerance.json`): the QC table's command.
    pub flags: String,
    /// The files the flags name that the lab writes beside the QC table (the profile, the
    /// limits or tolerance file): each name and text.
    pub files: Vec<(String, String)>,
}

/// Why a survey file cannot be read at all (a bad row is not this: it keeps its place).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum SurveyError {
    /// Nothing but blank lines.
    #[error("the file is empty: a survey file starts with a header line naming its columns")]
    Empty,
    /// The first line is numbers, not names.
    #[error(
        "line 1 is numbers, not a header: a survey file starts with a line naming its columns \
         (such as station,depth_m,GX,GY,GZ,HX,HY,HZ)"
    )]
    NoHeader,
    /// The profile's columns are not all in the header (the profile's message).
    #[error("{0}")]
    Profile(fluxgate_review::profile::ProfileError),
    /// The believed layout cannot be inverted.
    #[error("the believed layout cannot be inverted: {0}")]
    Layout(String),
    /// The header is longer than [`MAX_RECORD`] bytes (as the CLI refuses it).
    #[error(
        "line 1: a record longer than {MAX_RECORD} bytes (a line without its end, or a quoted \
         field that never closes)"
    )]
    TooLong,
}

/// A row's verdict, as counted.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// Every check within its limit.
    Pass,
    /// A check beyond its limit.
    Fail,
    /// Not readable, or not invertible.
    Undefined,
}

impl Verdict {
    /// The verdict of a station's QC status.
    #[must_use]
    pub const fn of(status: &Status) -> Self {
        match status {
            Status::Pass => Self::Pass,
            Status::Fail(_) => Self::Fail,
            Status::Undefined(_) => Self::Undefined,
        }
    }
}

/// One data row of the survey.
#[derive(Clone, Debug, PartialEq)]
pub struct SurveyRow {
    /// Its line in the file (1 = the header).
    pub line: u64,
    /// The byte of the file where its record starts (its passthrough fields are read again
    /// from there when shown).
    start: usize,
    /// The readings in the model's units (the profile applied, the reference divided out),
    /// or why they cannot be read.
    pub readings: Result<Readings, RowError>,
    /// The verdict.
    pub verdict: Verdict,
    /// d_gtotal (mg), d_btotal (nT), d_dip (°), where defined.
    pub deltas: [Option<f64>; 3],
    /// The limits the station was held to (mg, nT, °), where it has them (a station the
    /// tolerance budget gives no limit has none; a check no term of the tolerance moves has a
    /// `NaN` limit, not judged).
    pub limits: Option<Limits>,
}

/// The pass / fail / undefined counts.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Counts {
    /// Passed.
    pub pass: usize,
    /// Failed.
    pub fail: usize,
    /// Undefined (bad rows among them).
    pub undefined: usize,
}

/// A survey file being read (or read): its text, what it is checked with, and the rows so far.
#[derive(Clone, Debug)]
pub struct SurveyRead {
    /// The file's name.
    pub name: String,
    text: String,
    /// What the rows are checked with.
    pub setup: SurveySetup,
    recovery: Recovery,
    /// The header's names, trimmed.
    names: Vec<String>,
    /// Where the six readings are in a row, in the model's order.
    at: [usize; 6],
    /// The columns copied ahead of the results, in their order.
    passthrough: Vec<usize>,
    /// The byte where reading goes on, and its line.
    cursor: (usize, u64),
    /// What parts the fields: the header's separator ([`Delimiter::of_text`]); after `;` or
    /// a tab a number may have a decimal comma.
    pub delimiter: Delimiter,
    /// The numbers read so far: the decimal mark they have had (a file keeps to one).
    numbers: Numbers,
    /// The CSV state machine reading on from the cursor, and the last record's fields.
    csv: csv_core::Reader,
    fields: Fields,
    /// The line of a record over [`MAX_RECORD`] bytes, where reading stopped (as the CLI
    /// stops there: the rows before it are the whole table).
    pub stopped_at: Option<u64>,
    /// The rows read so far.
    pub rows: Vec<SurveyRow>,
    /// Their verdicts counted.
    pub counts: Counts,
}

/// Rows read between two looks at the clock.
const ROWS_PER_LOOK: usize = 256;

impl SurveyRead {
    /// Reads `text`'s header and finds the profile's columns in it; the rows are read by
    /// [`SurveyRead::advance`].
    ///
    /// # Errors
    /// [`SurveyError`]: no header, the profile's column missing, a layout with no inverse.
    pub fn open(name: &str, text: String, setup: SurveySetup) -> Result<Self, SurveyError> {
        let recovery = Recovery::new(Method::Exact, &setup.believed)
            .map_err(|e| SurveyError::Layout(e.to_string()))?;
        let delimiter = delimiter_of(&text);
        let mut csv = csv_reader(delimiter);
        let mut fields = Fields::default();
        // Blank lines before the header (`\r\n`, blanks) are skipped, as blank rows are.
        let mut next = 0;
        loop {
            let from = next;
            let Some(end) = read_record(&mut csv, &text, from, &mut fields) else {
                return Err(SurveyError::Empty);
            };
            if end - from > MAX_RECORD {
                return Err(SurveyError::TooLong);
            }
            next = end;
            if !fields.is_blank() {
                break;
            }
            if only_blank_after(&text, next, delimiter) {
                return Err(SurveyError::Empty);
            }
        }
        let cursor = (next, 1 + newlines(&text[..next]));
        let names: Vec<String> = fields.iter().map(|f| f.trim().to_owned()).collect();
        if names
            .iter()
            .any(|n| !n.is_empty() && n.parse::<f64>().is_ok())
        {
            return Err(SurveyError::NoHeader);
        }
        let refs: Vec<&str> = names.iter().map(String::as_str).collect();
        let at = setup.profile.find(&refs).map_err(SurveyError::Profile)?;
        let passthrough = (0..names.len()).filter(|i| !at.contains(i)).collect();
        Ok(Self {
            name: name.to_owned(),
            text,
            setup,
            recovery,
            names,
            at,
            passthrough,
            cursor,
            delimiter,
            numbers: Numbers::new(delimiter),
            csv,
            fields,
            stopped_at: None,
            rows: Vec::new(),
            counts: Counts::default(),
        })
    }

    /// The file's text.
    #[must_use]
    pub fn text(&self) -> &str {
        &self.text
    }

    /// Whether every row has been read.
    #[must_use]
    pub fn done(&self) -> bool {
        self.cursor.0 >= self.text.len()
    }

    /// How far the reading is, 0–1 (of the file's bytes).
    #[must_use]
    pub fn progress(&self) -> f64 {
        if self.text.is_empty() {
            1.0
        } else {
            self.cursor.0 as f64 / self.text.len() as f64
        }
    }

    /// Reads and checks rows until `budget_ms` of `clock` has passed (at least a few rows)
    /// or the file ends.
    pub fn advance(&mut self, budget_ms: f64, clock: &dyn Fn() -> f64) {
        let start = clock();
        while !self.done() {
            for _ in 0..ROWS_PER_LOOK {
                if !self.read_row() {
                    return;
                }
            }
            if clock() - start >= budget_ms {
                return;
            }
        }
    }

    /// Reads the next non-blank row; `false` at the end, or where a record is too long.
    fn read_row(&mut self) -> bool {
        loop {
            let from = self.cursor.0;
            let Some(next) = read_record(&mut self.csv, &self.text, from, &mut self.fields) else {
                self.cursor.0 = self.text.len();
                return false;
            };
            if next - from > MAX_RECORD {
                self.stopped_at = Some(self.cursor.1);
                self.cursor.0 = self.text.len();
                return false;
            }
            // The empty lines the reader skipped before the record are not part of it.
            let skipped = self.text.as_bytes()[from..next]
                .iter()
                .take_while(|&&b| b == b'\n')
                .count();
            let start = from + skipped;
            let number = self.cursor.1 + skipped as u64;
            self.cursor = (next, self.cursor.1 + newlines(&self.text[from..next]));
            if self.fields.is_blank() {
                continue;
            }
            let readings = self.raw(number).map(|raw| {
                Readings::from_array(self.setup.profile.to_model(raw, &self.setup.reference))
            });
            let (verdict, deltas, limits) = match &readings {
                Ok(r) => {
                    let qc = self.judge(r);
                    let l = qc.limits;
                    (
                        Verdict::of(&qc.status),
                        [qc.d_gtotal_mg, qc.d_btotal_nt, qc.d_dip_deg],
                        // Kept where any check has a limit: one a tolerance does not move
                        // is NaN, shown as "—" and drawn as no band.
                        [l.gtotal_mg, l.btotal_nt, l.dip_deg]
                            .iter()
                            .any(|v| v.is_finite())
                            .then_some(l),
                    )
                }
                Err(_) => (Verdict::Undefined, [None; 3], None),
            };
            match verdict {
                Verdict::Pass => self.counts.pass += 1,
                Verdict::Fail => self.counts.fail += 1,
                Verdict::Undefined => self.counts.undefined += 1,
            }
            self.rows.push(SurveyRow {
                line: number,
                start,
                readings,
                verdict,
                deltas,
                limits,
            });
            return true;
        }
    }

    /// The six raw values of the record just read, whose first line is `line`, or why not
    /// (in English as the CLI says it).
    fn raw(&mut self, line: u64) -> Result<[f64; 6], RowError> {
        let fields = &self.fields;
        let breaks = fields.breaks();
        if breaks > 0 {
            return Err(RowError::RunsOverLines { line, breaks });
        }
        let columns = self.setup.profile.column_names();
        let mut raw = [0.0; 6];
        for (k, value) in raw.iter_mut().enumerate() {
            let field = fields.get(self.at[k]).map(str::as_bytes);
            *value =
                RowError::number_of(line, columns[k], field, || fields.len(), &mut self.numbers)?;
        }
        Ok(raw)
    }

    /// The names of the columns copied ahead of the results.
    #[must_use]
    pub fn passthrough_names(&self) -> Vec<&str> {
        self.passthrough
            .iter()
            .map(|&i| self.names[i].as_str())
            .collect()
    }

    /// Row `i`'s passthrough fields, trimmed.
    #[must_use]
    pub fn passthrough(&self, i: usize) -> Vec<String> {
        let Some(row) = self.rows.get(i) else {
            return Vec::new();
        };
        let mut fields = Fields::default();
        let _ = read_record(
            &mut reader_within(self.delimiter),
            &self.text,
            row.start,
            &mut fields,
        );
        self.passthrough
            .iter()
            .map(|&k| fields.get(k).map_or("", str::trim).to_owned())
            .collect()
    }

    /// Row `i`'s whole QC, or why its readings could not be read (its line and column
    /// named); `None` past the rows read.
    #[must_use]
    pub fn station(&self, i: usize) -> Option<Result<StationQc, &RowError>> {
        let row = self.rows.get(i)?;
        Some(match &row.readings {
            Ok(r) => Ok(self.judge(r)),
            Err(why) => Err(why),
        })
    }

    /// One station's readings checked as `fluxgate qc` checks them.
    fn judge(&self, readings: &Readings) -> StationQc {
        self.setup
            .limits
            .judge(readings, &self.recovery, &self.setup.reference)
    }

    /// Whether the stations are held to limits of their own (from the tolerance budget).
    #[must_use]
    pub fn limits_vary(&self) -> bool {
        matches!(self.setup.limits, LimitSource::Budget(_))
    }

    /// The command whose output [`SurveyRead::qc_table`] is, run where the believed layout
    /// was saved as `layout-believed.json` and the setup's files beside it
    /// ([`SurveySetup::files`]).
    #[must_use]
    pub fn command(&self) -> String {
        let file = if self.name.is_empty() || self.name.contains(char::is_whitespace) {
            "survey.csv"
        } else {
            &self.name
        };
        format!(
            "fluxgate qc --layout layout-believed.json {} < {file}",
            self.setup.flags
        )
    }

    /// The QC table of the rows read, as `fluxgate qc` prints it.
    #[must_use]
    pub fn qc_table(&self) -> String {
        let mut bytes = Vec::new();
        {
            let mut out = RowWriter::new(&mut bytes);
            let mut heading = self.passthrough_names();
            heading.extend(QC_COLUMNS);
            // Writing to a Vec cannot fail.
            let _ = out.text_row(&heading);
            for i in 0..self.rows.len() {
                let fields = self.passthrough(i);
                let fields: Vec<&str> = fields.iter().map(String::as_str).collect();
                let _ = match self.station(i) {
                    Some(Ok(qc)) => out.qc_row(&fields, Ok(&qc)),
                    Some(Err(why)) => out.qc_row(&fields, Err(&why.to_string())),
                    None => Ok(()),
                };
            }
        }
        String::from_utf8_lossy(&bytes).into_owned()
    }
}

/// The separator of a survey file's text ([`Delimiter::of_text`]), from at most its first
/// [`MAX_RECORD`] bytes: a longer header is refused anyway.
fn delimiter_of(text: &str) -> Delimiter {
    Delimiter::of_text(&text.as_bytes()[..text.len().min(MAX_RECORD + 1)])
}

/// The names in the header of a survey file's text (its first record that is not blank),
/// trimmed; empty when it has none. What the Survey tab offers to pick a profile's columns from.
#[must_use]
pub fn header_names(text: &str) -> Vec<String> {
    let mut fields = Fields::default();
    let delimiter = delimiter_of(text);
    let mut csv = csv_reader(delimiter);
    let mut at = 0;
    while let Some(next) = read_record(&mut csv, text, at, &mut fields) {
        if !fields.is_blank() {
            return fields.iter().map(|f| f.trim().to_owned()).collect();
        }
        at = next;
    }
    Vec::new()
}

#[cfg(test)]
mod tests;
