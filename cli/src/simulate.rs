//! `fluxgate simulate`: orientations and dip in, the six readings out.

use std::io::{Read, Write};

use fluxgate_model::{Field, Layout, Orientation, Reading, Readings, forward};
use fluxgate_review::profile::{Reference, ToolProfile};

use crate::profiled::ProfiledInput;

use crate::angles;
use crate::stream::{self, Row};
use crate::table::{Columns, RowWriter};
use crate::{Fatal, Summary};

/// The input's required columns, in degrees.
pub const INPUT: [&str; 4] = ["alpha", "theta", "phi", "dip"];

/// At most this many bad rows are reported on stderr, one line each; the rest are counted.
const MAX_MESSAGES: u64 = 20;

/// Reads `alpha,theta,phi,dip` rows from `input` and writes `gx,gy,gz,Fx,Fy,Fz` rows to
/// `output` (|G| = |M| = 1), one per input row. A row that cannot be read (or holds an
/// angle out of its range) is written as an empty row and reported on `diagnostics` with its line.
///
/// # Errors
/// [`Fatal::Usage`] when the header lacks a required column; [`Fatal::Io`] when reading or
/// writing fails.
pub fn run<R: Read + Send, W: Write, E: Write>(
    input: R,
    output: W,
    layout: &Layout,
    noise: Option<&Noise>,
    diagnostics: &mut E,
) -> Result<Summary, Fatal> {
    let (source, header) = stream::open(input)?;
    let columns = Columns::find(&header, INPUT).map_err(Fatal::Usage)?;

    let fluxgates_from_body = layout.fluxgates_from_body();
    let each = |(line, values): Row<4>, out: &mut RowWriter<&mut Vec<u8>>| match values
        .and_then(|v| in_range(v, line))
    {
        Ok([alpha, theta, phi, dip]) => {
            let orientation = Orientation::from_degrees(alpha, theta, phi);
            let field = Field::from_dip_degrees(dip);
            let readings =
                forward::simulate_with(&orientation, &field, fluxgates_from_body, &layout.channels);
            let readings = noise.map_or(readings.to_array(), |n| n.added(readings, line));
            for x in readings {
                out.number(x)?;
            }
            out.end_row()?;
            Ok(None)
        }
        Err(message) => {
            for _ in Reading::ALL {
                out.empty()?;
            }
            out.end_row()?;
            Ok(Some(message))
        }
    };
    // The first MAX_MESSAGES bad rows are reported one by one, then that there are more.
    let kept = usize::try_from(MAX_MESSAGES + 1).unwrap_or(usize::MAX);
    stream::run(
        source,
        columns,
        output,
        &Reading::ALL.map(Reading::name),
        &each,
        kept,
        |before, message| {
            if before < MAX_MESSAGES {
                report(diagnostics, message)
            } else {
                report(diagnostics, "further bad rows are not reported one by one")
            }
        },
    )
}
/// Reading noise: independent normal noise on each channel, 1σ as a fraction of |G| or
/// |M|, drawn from a stream seeded by `seed` and the row's line, so that a row reads the same
/// whichever core simulates it and whatever rows come before it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Noise {
    /// Per accelerometer channel, a fraction of |G|.
    pub gravity: f64,
    /// Per fluxgate channel, a fraction of |M|.
    pub field: f64,
    /// The seed.
    pub seed: u64,
}

impl Noise {
    /// `readings` with this noise added, for the row on `line`.
    #[must_use]
    pub fn added(&self, readings: Readings, line: u64) -> [f64; 6] {
        let mut r = readings.to_array();
        fluxgate_review::board::add_noise(&mut r, [self.gravity, self.field], self.seed, line);
        r
    }
}

/// `--noise-g`, `--noise-m` and `--seed` as given.
#[derive(Debug, Default)]
pub struct NoiseFlags {
    gravity: Option<f64>,
    field: Option<f64>,
    seed: Option<u64>,
}

impl NoiseFlags {
    /// Takes the value of `--{flag}` (`noise-g`, `noise-m` or `seed`).
    ///
    /// # Errors
    /// A usage message for a bad or repeated value.
    pub fn take(&mut self, flag: &str, parser: &mut lexopt::Parser) -> Result<(), String> {
        let value = crate::review_args::text(parser)?;
        let shown = crate::angles::short(&value);
        if flag == "seed" {
            let seed = value
                .trim()
                .parse()
                .map_err(|_| format!("--seed: `{shown}` is not a whole number from 0"))?;
            return crate::review_args::set_once(&mut self.seed, "--seed", seed);
        }
        let sigma = value
            .trim()
            .parse::<f64>()
            .ok()
            .filter(|s| (0.0..=0.1).contains(s))
            .ok_or_else(|| {
                format!(
                    "--{flag}: `{shown}` is not a 1 sigma from 0 to 0.1 (a fraction of the field)"
                )
            })?;
        let slot = if flag == "noise-g" {
            &mut self.gravity
        } else {
            &mut self.field
        };
        crate::review_args::set_once(slot, &format!("--{flag}"), sigma)
    }

    /// The noise, if any was asked for.
    ///
    /// # Errors
    /// `--seed` without a noise.
    pub fn finish(self) -> Result<Option<Noise>, String> {
        match (self.gravity, self.field, self.seed) {
            (None, None, None) => Ok(None),
            (None, None, Some(_)) => Err("--seed goes with --noise-g or --noise-m".into()),
            (g, f, seed) => Ok(Some(Noise {
                gravity: g.unwrap_or(0.0),
                field: f.unwrap_or(0.0),
                seed: seed.unwrap_or(1),
            })),
        }
    }
}

/// `simulate --profile`: the readings written as the profile's tool writes them (its columns,
/// signs and units, the magnitudes of `reference`), the input's other columns copied ahead;
/// rows read one by one.
///
/// # Errors
/// As [`run`].
pub fn run_profiled<R: Read, W: Write, E: Write>(
    input: R,
    output: W,
    layout: &Layout,
    profile: &ToolProfile,
    reference: &Reference,
    noise: Option<&Noise>,
    diagnostics: &mut E,
) -> Result<Summary, Fatal> {
    let mut rows = ProfiledInput::named(input, INPUT)?;
    let mut out = RowWriter::new(std::io::BufWriter::new(output));
    let write_failed = |e: &std::io::Error| Fatal::io("writing the output", e);
    let mut heading = rows.passthrough_names();
    heading.extend(profile.column_names());
    out.text_row(&heading).map_err(|e| write_failed(&e))?;
    let k = layout.fluxgates_from_body();
    let mut summary = Summary::default();
    while let Some(row) = rows.next_row()? {
        let line = row.line;
        let readings = row
            .raw
            .and_then(|v| in_range(v, line))
            .map(|[a, t, p, dip]| {
                let o = Orientation::from_degrees(a, t, p);
                let r =
                    forward::simulate_with(&o, &Field::from_dip_degrees(dip), k, &layout.channels);
                let model = noise.map_or(r.to_array(), |n| n.added(r, line));
                profile.from_model(model, reference)
            });
        (|| {
            for field in &row.passthrough {
                out.text(field)?;
            }
            match &readings {
                Ok(values) => values.iter().try_for_each(|x| out.number(*x))?,
                Err(_) => (0..6).try_for_each(|_| out.empty())?,
            }
            out.end_row()
        })()
        .map_err(|e| write_failed(&e))?;
        if let Err(message) = &readings {
            if summary.failed < MAX_MESSAGES {
                report(diagnostics, message)?;
            } else if summary.failed == MAX_MESSAGES {
                report(diagnostics, "further bad rows are not reported one by one")?;
            }
        }
        summary.count(readings.is_err().then_some(line));
    }
    out.flush().map_err(|e| write_failed(&e))?;
    Ok(summary)
}

/// The angles, unless one is outside its range ([`angles::Angle::takes`]: θ in [0, 180], ν
/// in [−90, 90], α and φ within ±1e6°) or not finite (which would give NaN readings).
fn in_range(values: [f64; 4], line: u64) -> Result<[f64; 4], String> {
    for ((name, angle), v) in INPUT.iter().zip(angles::Angle::ALL).zip(values) {
        angle
            .check(v)
            .map_err(|why| format!("line {line}, column {name}: {why}"))?;
    }
    Ok(values)
}

fn report<E: Write>(diagnostics: &mut E, message: &str) -> Result<(), Fatal> {
    writeln!(diagnostics, "fluxgate simulate: {message}")
        .map_err(|e| Fatal::io("writing to stderr", &e))
}
