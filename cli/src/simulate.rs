//! `fluxgate simulate`: orientations and dip in, the six readings out.

use std::io::{Read, Write};

use fluxgate_model::{Field, Layout, Orientation, Reading, forward};

use crate::angles;
use crate::stream;
use crate::table::{self, Columns};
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
pub fn run<R: Read + Send, W: Write + Send, E: Write>(
    input: R,
    output: W,
    layout: &Layout,
    diagnostics: &mut E,
) -> Result<Summary, Fatal> {
    let mut reader = table::reader(input);
    let header = table::header(&mut reader)?;
    let columns = Columns::find(&header, INPUT).map_err(Fatal::Usage)?;

    let write_failed = |e: std::io::Error| Fatal::io("writing the output", &e);

    let fluxgates_from_body = layout.fluxgates_from_body();
    let mut summary = Summary::default();
    stream::run(
        reader,
        columns,
        output,
        &Reading::ALL.map(Reading::name),
        |(line, values), out| {
            match values.and_then(|v| in_range(v, line)) {
                Ok([alpha, theta, phi, dip]) => {
                    let orientation = Orientation::from_degrees(alpha, theta, phi);
                    let field = Field::from_dip_degrees(dip);
                    let readings = forward::simulate_with(
                        &orientation,
                        &field,
                        fluxgates_from_body,
                        &layout.channels,
                    );
                    for x in readings.to_array() {
                        out.number(x).map_err(write_failed)?;
                    }
                    summary.count(None);
                }
                Err(message) => {
                    if summary.failed < MAX_MESSAGES {
                        report(diagnostics, &message)?;
                    } else if summary.failed == MAX_MESSAGES {
                        report(diagnostics, "further bad rows are not reported one by one")?;
                    }
                    for _ in Reading::ALL {
                        out.empty().map_err(write_failed)?;
                    }
                    summary.count(Some(line));
                }
            }
            out.end_row().map_err(write_failed)
        },
    )?;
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
