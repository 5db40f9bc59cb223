//! The review's tables as CSV, written the same way wherever they are written: `fluxgate
//! sweep | budget | housing` on stdout, and the lab's exports. Numbers in shortest round-trip
//! form, byte for byte as ryu writes them (printed with zmij, about twice as fast), so a number
//! read back is the number computed; an undefined value is an empty cell; text quoted only
//! where it must be.

use std::io::{self, Write};

use crate::{AngleErrors, Contribution, GridPoint, HousingFit, Outcome, QuantitySummary, Trial};

/// `fluxgate sweep`'s columns (and `fluxgate budget --output samples`'s): the point, then
/// `recovered − true` per quantity, then why some are missing.
pub const SWEEP_COLUMNS: [&str; 10] = [
    "alpha",
    "theta",
    "phi",
    "dip",
    "err_alpha",
    "err_theta",
    "err_phi",
    "err_dip",
    "err_toolface_mag",
    "error",
];

/// `fluxgate budget --output summary`'s columns.
pub const SUMMARY_COLUMNS: [&str; 10] = [
    "quantity",
    "samples",
    "mean",
    "std",
    "rms",
    "p50_abs",
    "p95_abs",
    "p99_abs",
    "max_abs",
    "linear_rms",
];

/// `fluxgate budget --output contributions`'s columns.
pub const CONTRIBUTION_COLUMNS: [&str; 7] = [
    "term",
    "rms_alpha",
    "p95_abs_alpha",
    "rms_theta",
    "p95_abs_theta",
    "linear_rms_alpha",
    "linear_rms_theta",
];

/// `fluxgate housing`'s columns.
pub const HOUSING_COLUMNS: [&str; 4] = ["beta", "inner_diameter", "axial_extent", "noise_gain"];

/// `fluxgate housing --tolerance …`'s columns: [`HOUSING_COLUMNS`] and the p95 |α error| of
/// the budget at each tilt ([`crate::tilt_p95`]).
pub const HOUSING_ERROR_COLUMNS: [&str; 5] = [
    "beta",
    "inner_diameter",
    "axial_extent",
    "noise_gain",
    "p95_abs_alpha",
];

/// A CSV writer for rows of numbers and the odd text field, over a buffered `W` (it
/// writes a few bytes at a time: give it a `BufWriter`, or a `Vec<u8>`).
///
/// The csv crate's writer would do, but it inspects every field for characters that need
/// quoting; numbers never do, and skipping that is a tenth of `fluxgate solve`'s time. Text
/// fields are quoted exactly as the csv crate quotes them (`QuoteStyle::Necessary`, proven
/// by a test below against the csv crate's own writer).
///
/// Every method fails only when writing to `W` fails, with `W`'s error.
pub struct RowWriter<W: Write> {
    out: W,
    digits: zmij::Buffer,
    at_row_start: bool,
}

// Every method fails only when `W` does, with `W`'s error: said once, here.
#[allow(clippy::missing_errors_doc)]
impl<W: Write> RowWriter<W> {
    /// A writer over `output`, which should be buffered.
    pub fn new(output: W) -> Self {
        Self {
            out: output,
            digits: zmij::Buffer::new(),
            at_row_start: true,
        }
    }

    fn separate(&mut self) -> io::Result<()> {
        if self.at_row_start {
            self.at_row_start = false;
            Ok(())
        } else {
            self.out.write_all(b",")
        }
    }

    /// A number in shortest round-trip decimal form, negative zero printed as `0.0`: the
    /// bytes ryu writes (`1e-7`, `1e16`, `NaN`, `inf`), proven by a test below on a million
    /// random values.
    pub fn number(&mut self, x: f64) -> io::Result<()> {
        self.separate()?;
        // `-0.0 + 0.0` is `+0.0`; every other value is unchanged.
        let digits = self.digits.format(x + 0.0).as_bytes();
        // zmij writes a positive exponent with its sign (`1e+16`), ryu without (`1e16`);
        // nothing else differs. Below 10⁹ neither writes an exponent that is not negative,
        // so only larger numbers are searched (the search was a third of this function's
        // time). The sign, when there is one, is among the last five bytes (`e+308` at most).
        if x.abs() < 1e9 {
            return self.out.write_all(digits);
        }
        let tail = digits.len().saturating_sub(5);
        match digits[tail..].iter().position(|&b| b == b'+') {
            None => self.out.write_all(digits),
            Some(i) => {
                self.out.write_all(&digits[..tail + i])?;
                self.out.write_all(&digits[tail + i + 1..])
            }
        }
    }

    /// A whole number, in decimal.
    pub fn integer(&mut self, n: u64) -> io::Result<()> {
        self.separate()?;
        write!(self.out, "{n}")
    }

    /// An empty field.
    pub fn empty(&mut self) -> io::Result<()> {
        self.separate()
    }

    /// A text field, in double quotes (doubled inside) when it holds a comma, a quote or a
    /// line break.
    pub fn text(&mut self, text: &str) -> io::Result<()> {
        self.separate()?;
        if !text
            .bytes()
            .any(|b| matches!(b, b',' | b'"' | b'\n' | b'\r'))
        {
            return self.out.write_all(text.as_bytes());
        }
        self.out.write_all(b"\"")?;
        for (i, part) in text.split('"').enumerate() {
            if i > 0 {
                self.out.write_all(b"\"\"")?;
            }
            self.out.write_all(part.as_bytes())?;
        }
        self.out.write_all(b"\"")
    }

    /// A whole row of text fields.
    pub fn text_row(&mut self, fields: &[&str]) -> io::Result<()> {
        for field in fields {
            self.text(field)?;
        }
        self.end_row()
    }

    /// Ends the current row.
    pub fn end_row(&mut self) -> io::Result<()> {
        self.at_row_start = true;
        self.out.write_all(b"\n")
    }

    /// Flushes `W`.
    pub fn flush(&mut self) -> io::Result<()> {
        self.out.flush()
    }
}

// Every method fails only when `W` does, with `W`'s error: said once, here.
#[allow(clippy::missing_errors_doc)]
impl<W: Write> RowWriter<W> {
    /// A number, or an empty cell for `None`.
    pub fn maybe(&mut self, value: Option<f64>) -> io::Result<()> {
        match value {
            Some(x) => self.number(x),
            None => self.empty(),
        }
    }

    /// One row of [`SWEEP_COLUMNS`]: a grid point and its outcome.
    pub fn sweep_row(&mut self, point: &GridPoint, outcome: &Outcome) -> io::Result<()> {
        for x in [point.alpha, point.theta, point.phi, point.dip] {
            self.number(x)?;
        }
        self.error_cells(&outcome.errors, outcome.error.as_ref())
    }

    /// One row of [`SWEEP_COLUMNS`] for a budget's trial, at the dip `dip`.
    pub fn sample_row(&mut self, trial: &Trial, dip: f64) -> io::Result<()> {
        let o = trial.orientation;
        for x in [
            o.azimuth.degrees(),
            o.zenith.degrees(),
            o.visir.degrees(),
            dip,
        ] {
            self.number(x)?;
        }
        self.error_cells(&trial.errors, trial.error.as_ref())
    }

    fn error_cells(
        &mut self,
        errors: &AngleErrors,
        error: Option<&fluxgate_model::SolveError>,
    ) -> io::Result<()> {
        for e in errors.to_array() {
            self.maybe(e)?;
        }
        self.text(&error.map(ToString::to_string).unwrap_or_default())?;
        self.end_row()
    }

    /// The header and one row per quantity of [`SUMMARY_COLUMNS`].
    pub fn summary_table(&mut self, lines: &[QuantitySummary]) -> io::Result<()> {
        self.text_row(&SUMMARY_COLUMNS)?;
        for line in lines {
            self.text(line.quantity.name())?;
            self.integer(line.samples)?;
            let stats = line.stats;
            for value in [
                stats.map(|s| s.mean),
                stats.map(|s| s.std),
                stats.map(|s| s.rms),
                stats.map(|s| s.p50_abs),
                stats.map(|s| s.p95_abs),
                stats.map(|s| s.p99_abs),
                stats.map(|s| s.max_abs),
                line.linear_rms,
            ] {
                self.maybe(value)?;
            }
            self.end_row()?;
        }
        Ok(())
    }

    /// The header and one row per term of [`CONTRIBUTION_COLUMNS`].
    pub fn contributions_table(&mut self, rows: &[Contribution]) -> io::Result<()> {
        self.text_row(&CONTRIBUTION_COLUMNS)?;
        for row in rows {
            self.text(row.term.name())?;
            let (a, t) = (row.azimuth, row.zenith);
            for value in [
                a.stats.map(|s| s.rms),
                a.stats.map(|s| s.p95_abs),
                t.stats.map(|s| s.rms),
                t.stats.map(|s| s.p95_abs),
                a.linear_rms,
                t.linear_rms,
            ] {
                self.maybe(value)?;
            }
            self.end_row()?;
        }
        Ok(())
    }

    /// One row of [`HOUSING_COLUMNS`].
    pub fn housing_row(&mut self, fit: &HousingFit) -> io::Result<()> {
        for x in [
            fit.beta_deg,
            fit.inner_diameter,
            fit.axial_extent,
            fit.noise_gain,
        ] {
            self.number(x)?;
        }
        self.end_row()
    }

    /// One row of [`HOUSING_ERROR_COLUMNS`]: `fit`'s, then the p95 |α error| at its tilt
    /// (empty where it is undefined).
    pub fn housing_error_row(
        &mut self,
        fit: &HousingFit,
        p95_abs_alpha: Option<f64>,
    ) -> io::Result<()> {
        for x in [
            fit.beta_deg,
            fit.inner_diameter,
            fit.axial_extent,
            fit.noise_gain,
        ] {
            self.number(x)?;
        }
        self.maybe(p95_abs_alpha)?;
        self.end_row()
    }
}

/// The QC table's results columns (`fluxgate qc`), after the passthrough columns.
pub const QC_COLUMNS: [&str; 14] = [
    "alpha",
    "theta",
    "phi",
    "dip",
    "gtotal",
    "btotal",
    "d_gtotal",
    "d_btotal",
    "d_dip",
    "lim_gtotal",
    "lim_btotal",
    "lim_dip",
    "status",
    "reason",
];

// Every method fails only when `W` does, with `W`'s error: said once, here.
#[allow(clippy::missing_errors_doc)]
impl<W: Write> RowWriter<W> {
    /// One row of the QC table, as `fluxgate qc` prints it (and the lab exports it): the
    /// passthrough fields, then the station's [`QC_COLUMNS`]; for a row whose readings could
    /// not be read (`Err(why)`), empty results, `undefined` and why. A limit that is not finite
    /// (none known) is an empty cell.
    pub fn qc_row(
        &mut self,
        passthrough: &[&str],
        qc: Result<&crate::qc::StationQc, &str>,
    ) -> io::Result<()> {
        use fluxgate_model::Angle;
        for field in passthrough {
            self.text(field)?;
        }
        match qc {
            Ok(qc) => {
                let a = qc.angles;
                for value in [
                    a.azimuth.map(Angle::full_turn_degrees),
                    a.zenith.map(Angle::degrees),
                    a.visir.map(Angle::full_turn_degrees),
                    a.dip.map(Angle::degrees),
                    qc.gtotal,
                    qc.btotal,
                    qc.d_gtotal_mg,
                    qc.d_btotal_nt,
                    qc.d_dip_deg,
                ] {
                    self.maybe(value)?;
                }
                let l = &qc.limits;
                for limit in [l.gtotal_mg, l.btotal_nt, l.dip_deg] {
                    self.maybe(limit.is_finite().then_some(limit))?;
                }
                self.text(qc.status.name())?;
                self.text(&qc.status.reason())?;
            }
            Err(why) => {
                for _ in 0..12 {
                    self.empty()?;
                }
                self.text("undefined")?;
                self.text(why)?;
            }
        }
        self.end_row()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn written(write: impl FnOnce(&mut RowWriter<&mut Vec<u8>>) -> io::Result<()>) -> String {
        let mut bytes = Vec::new();
        {
            let mut out = RowWriter::new(&mut bytes);
            write(&mut out).unwrap();
            out.flush().unwrap();
        }
        String::from_utf8(bytes).unwrap()
    }

    #[test]
    fn numbers_round_trip_and_zero_has_no_sign() {
        let text = written(|out| {
            for x in [0.1 + 0.2, -0.0, 1e-300, 359.999_999_999_999_94, -2.5] {
                out.number(x)?;
            }
            out.maybe(None)?;
            out.end_row()
        });
        assert_eq!(
            text,
            "0.30000000000000004,0.0,1e-300,359.99999999999994,-2.5,\n"
        );
    }

    /// The numbers' bytes are ryu's (the formatter before zmij), `-0.0` aside, on a million
    /// seeded random values: half random bit patterns (every exponent, subnormals, NaN and
    /// the infinities), half angles in degrees as the CLI writes them, and the edges of the
    /// switch to exponent notation.
    #[test]
    fn numbers_are_ryus_bytes_on_a_million_random_values() {
        let mut state = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = move || {
            // splitmix64
            state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
            let mut z = state;
            z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
            z ^ (z >> 31)
        };
        let mut values: Vec<f64> = (0..1_000_000)
            .map(|i| {
                let bits = next();
                if i % 2 == 0 {
                    f64::from_bits(bits)
                } else {
                    // [-360, 360) from 53 random bits
                    ((bits >> 11) as f64 / (1_u64 << 53) as f64).mul_add(720.0, -360.0)
                }
            })
            .collect();
        for e in -20..25 {
            let p = 10_f64.powi(e);
            values.extend([p, -p, p.next_up(), p.next_down(), 9.999_999_999_999_999 * p]);
        }
        values.extend([0.0, -0.0, f64::MIN_POSITIVE, 5e-324, f64::MAX, f64::MIN]);
        values.extend([f64::NAN, f64::INFINITY, f64::NEG_INFINITY]);

        let text = written(|out| {
            for &x in &values {
                out.number(x)?;
            }
            out.end_row()
        });
        let mut ryu = ryu::Buffer::new();
        let mut expected = String::new();
        for (i, &x) in values.iter().enumerate() {
            if i > 0 {
                expected.push(',');
            }
            expected.push_str(ryu.format(x + 0.0));
        }
        expected.push('\n');
        if text != expected {
            let first = text
                .split(',')
                .zip(expected.split(','))
                .find(|(a, b)| a != b);
            panic!("first difference (ours, ryu's): {first:?}");
        }
    }

    #[test]
    fn text_is_quoted_as_the_csv_crate_quotes_it() {
        let fields = [
            "plain",
            "",
            "a, b",
            "say \"hi\"",
            "\"",
            "two\nlines",
            "cr\r",
            " padded ",
            "#hash",
            "θ = 0.000000°, sin θ below 1e-6",
            "line 3, column gz: \"1,5\" is not a number",
        ];
        let ours = written(|out| {
            for field in fields {
                out.text(field)?;
                out.number(1.0)?;
                out.end_row()?;
            }
            Ok(())
        });
        let mut theirs = csv::Writer::from_writer(Vec::new());
        for field in fields {
            theirs.write_record([field, "1.0"]).unwrap();
        }
        let theirs = String::from_utf8(theirs.into_inner().unwrap()).unwrap();
        assert_eq!(ours, theirs);
        // And it reads back.
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(false)
            .from_reader(ours.as_bytes());
        let back: Vec<String> = reader.records().map(|r| r.unwrap()[0].to_owned()).collect();
        assert_eq!(back, fields);
    }
}
