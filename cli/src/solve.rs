//! `fluxgate solve`: the six readings in, the angles out.

use std::io::{self, Read, Write};

use fluxgate_model::{Angle, PartialAngles, Reading, Readings, Recovery, survey};

use fluxgate_review::profile::{Reference, ToolProfile};

use crate::profiled::ProfiledInput;
use crate::stream::{self, Row};
use crate::table::{Columns, RowWriter};
use crate::{Fatal, Summary};

/// The output's columns: angles in degrees, then why some are missing.
pub const OUTPUT: [&str; 6] = ["alpha", "theta", "phi", "dip", "toolface_mag", "error"];

/// The same with `--declination`: the true azimuth α + D after them.
pub const OUTPUT_TRUE: [&str; 7] = [
    "alpha",
    "theta",
    "phi",
    "dip",
    "toolface_mag",
    "error",
    "alpha_true",
];

/// Reads `gx,gy,gz,Fx,Fy,Fz` rows from `input` and writes
/// `alpha,theta,phi,dip,toolface_mag,error` rows to `output`, exactly one per input row and
/// in order. A row that cannot be read or solved keeps its place: the angles it does not
/// determine are left empty and `error` says why. With a `declination` (degrees east), a last
/// column `alpha_true` holds the true azimuth α + D in `[0, 360)`.
///
/// # Errors
/// [`Fatal::Usage`] when the header lacks a required column; [`Fatal::Io`] when reading or
/// writing fails.
pub fn run<R: Read + Send, W: Write>(
    input: R,
    output: W,
    recovery: &Recovery,
    declination: Option<f64>,
) -> Result<Summary, Fatal> {
    let (source, header) = stream::open(input)?;
    let columns = Columns::find(&header, Reading::ALL.map(Reading::name)).map_err(Fatal::Usage)?;

    let header: &[&str] = if declination.is_some() {
        &OUTPUT_TRUE
    } else {
        &OUTPUT
    };
    let each = |(_line, values): Row<6>, out: &mut RowWriter<&mut Vec<u8>>| {
        write_solved(out, values, recovery, declination)
    };
    // The messages are in the `error` column: none kept for stderr.
    stream::run(source, columns, output, header, &each, 0, |_, _| Ok(()))
}

/// Solves one row's readings (or writes why they could not be read) as the row's angles, its
/// `error` cell and, with a `declination`, `alpha_true`; ends the row. The error, if any.
pub(crate) fn write_solved<W: Write>(
    out: &mut RowWriter<W>,
    values: Result<[f64; 6], String>,
    recovery: &Recovery,
    declination: Option<f64>,
) -> io::Result<Option<String>> {
    let (angles, error) = match values {
        Ok(values) => {
            let result = survey(&Readings::from_array(values), recovery);
            (
                PartialAngles::of(&result),
                result.err().map(|e| e.to_string()),
            )
        }
        Err(message) => (PartialAngles::default(), Some(message)),
    };
    let PartialAngles {
        azimuth,
        zenith,
        visir,
        dip,
        toolface_mag,
    } = angles;
    let fields = [
        azimuth.map(Angle::full_turn_degrees),
        zenith.map(Angle::degrees),
        visir.map(Angle::full_turn_degrees),
        dip.map(Angle::degrees),
        toolface_mag.map(Angle::full_turn_degrees),
    ];
    for field in fields {
        out.maybe(field)?;
    }
    out.text(error.as_deref().unwrap_or_default())?;
    if let Some(d) = declination {
        // α_true = α + D, into [0, 360).
        let true_azimuth = azimuth.map(|a| (a + Angle::from_degrees(d)).full_turn_degrees());
        out.maybe(true_azimuth)?;
    }
    out.end_row()?;
    Ok(error)
}

/// `solve --profile`: rows read through `profile` (the csv crate, row by row), the readings
/// divided by `reference`'s magnitudes; the columns the profile does not use are copied ahead
/// of the angles. With the `normalised` profile and no other columns the bytes are
/// [`run`]'s.
///
/// # Errors
/// As [`run`].
pub fn run_profiled<R: Read, W: Write>(
    input: R,
    output: W,
    recovery: &Recovery,
    profile: &ToolProfile,
    reference: &Reference,
    declination: Option<f64>,
) -> Result<Summary, Fatal> {
    let mut rows = ProfiledInput::open(input, profile)?;
    let mut out = RowWriter::new(io::BufWriter::new(output));
    let write_failed = |e: &io::Error| Fatal::io("writing the output", e);
    let mut heading = rows.passthrough_names();
    heading.extend(if declination.is_some() {
        &OUTPUT_TRUE[..]
    } else {
        &OUTPUT[..]
    });
    out.text_row(&heading).map_err(|e| write_failed(&e))?;
    let mut summary = Summary::default();
    while let Some(row) = rows.next_row()? {
        let error = (|| {
            for field in &row.passthrough {
                out.text(field)?;
            }
            let values = row.raw.map(|raw| profile.to_model(raw, reference));
            write_solved(&mut out, values, recovery, declination)
        })()
        .map_err(|e| write_failed(&e))?;
        summary.count(error.is_some().then_some(row.line));
    }
    out.flush().map_err(|e| write_failed(&e))?;
    Ok(summary)
}
