//! The live recording's export (`csv:recording`): the CSV and the profile that reads it, as
//! the Live tab's *Stop and save* and a script's `export('csv:recording')` both save it, and
//! the `fluxgate solve --profile` command that reads them back — the same angles, to the byte,
//! as `fluxgate solve --format` gives on the board's lines.

use fluxgate_review::profile::Reference;

use crate::files::LayoutTarget;
use crate::i18n::tx;
use crate::live::record::Recording;
use crate::live::session::Session;
use crate::notice::{NoticeKind, Notices, Said};

/// The recording's file name.
pub const CSV_FILE: &str = "live-recording.csv";

/// Its profile's file name.
pub const PROFILE_FILE: &str = "live-recording.profile.json";

/// The command that reads the recording back, the believed layout saved as
/// `layout-believed.json` beside it: the lab's reference magnitudes are given, so that channel
/// biases (fractions of |G| and |M|) are read as the lab read them.
#[must_use]
pub fn command(reference: &Reference) -> String {
    format!(
        "fluxgate solve --profile {PROFILE_FILE} --layout {} --method exact --field-total {} \
         --gravity {} < {CSV_FILE}",
        LayoutTarget::Believed.file_name(),
        reference.field,
        reference.gravity,
    )
}

/// The recording under way in `session`, if it has rows.
///
/// # Errors
/// Why there is nothing to save: no live source, no recording, no rows yet.
pub fn recording(session: Option<&Session>) -> Result<&Recording, Said> {
    let session = session.ok_or_else(|| {
        Said::tr(tx(
            "no live source is on: start one on the Live tab, then Record",
        ))
    })?;
    let rec = session.recording.as_ref().ok_or_else(|| {
        Said::tr(tx(
            "nothing is being recorded: press Record on the Live tab",
        ))
    })?;
    if rec.rows() == 0 {
        return Err(Said::tr(tx("the recording has no rows yet")));
    }
    Ok(rec)
}

/// Saves the recording and its profile; one notice names both and the command. The caller
/// stops the recording when this succeeds.
///
/// # Errors
/// Why not, in English (scripts get it); the notice says it in the UI's language.
pub fn perform(session: Option<&Session>, notices: &mut Notices) -> Result<(), String> {
    let refuse = |why: Said, notices: &mut Notices| {
        let english = why.english();
        notices.notify(Said::tr("export"), NoticeKind::Refused, vec![why]);
        english
    };
    let rec = recording(session).map_err(|why| refuse(why, notices))?;
    let reference = session.map(|s| *s.pipeline.reference());
    let csv = super::save(CSV_FILE, "text/csv", rec.csv().as_bytes())
        .map_err(|why| refuse(why, notices))?;
    let profile = super::save(
        PROFILE_FILE,
        "application/json",
        (rec.profile_json() + "\n").as_bytes(),
    )
    .map_err(|why| refuse(why, notices))?;
    let command = reference.map(|r| command(&r)).unwrap_or_default();
    let rows = rec.rows();
    notices.notify_file(
        CSV_FILE,
        NoticeKind::Done,
        Said::new(move |l| {
            l.fill(
                "{} rows: {}, its profile {} — what `{}` reads",
                &[&rows, &csv.in_lang(l), &profile.in_lang(l), &command],
            )
        }),
    );
    Ok(())
}
