//! `fluxgate solve`: the six readings in, the angles out.

use std::io::{Read, Write};

use fluxgate_model::{Angle, PartialAngles, Reading, Readings, Recovery, survey};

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
    };
    // The messages are in the `error` column: none kept for stderr.
    stream::run(source, columns, output, header, &each, 0, |_, _| Ok(()))
}
