//! `fluxgate simulate`: orientations and dip in, the six readings out.

use std::io::{Read, Write};

use fluxgate_model::{Field, Layout, Orientation, Reading, forward};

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
            for x in readings.to_array() {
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
