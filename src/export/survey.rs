//! The Survey tab's files: the QC table (what `fluxgate qc` prints for the command its notice
//! names), the profile file and the limits' file that command names.

use super::Export;
use crate::i18n::tx;
use crate::notice::Said;
use crate::survey::{PROFILE_FILE, SurveyRead};

/// Why there is nothing to export.
fn no_survey() -> Said {
    Said::tr(tx("open a survey file on the Survey tab first"))
}

/// The survey's QC table, when every row has been read.
pub fn qc_table(survey: Option<&SurveyRead>) -> Result<Export, Said> {
    let survey = survey.ok_or_else(no_survey)?;
    if !survey.done() {
        return Err(Said::tr(tx("the survey is still being read")));
    }
    Ok(Export {
        name: "survey-qc.csv".to_owned(),
        bytes: survey.qc_table().into_bytes(),
        command: survey.command(),
    })
}

/// The profile file the QC table's command names (`--profile survey-profile.json`).
pub fn profile_file(survey: Option<&SurveyRead>) -> Result<Export, Said> {
    let survey = survey.ok_or_else(no_survey)?;
    Ok(Export {
        name: PROFILE_FILE.to_owned(),
        bytes: (survey.setup.profile.to_json() + "\n").into_bytes(),
        command: String::new(),
    })
}

/// The limits file (`--limits survey-limits.json`) or tolerance file (`--limits-from
/// tolerance.json`) the QC table's command names.
pub fn limits_file(survey: Option<&SurveyRead>) -> Result<Export, Said> {
    let survey = survey.ok_or_else(no_survey)?;
    let (name, text) = survey
        .setup
        .files
        .iter()
        .find(|(name, _)| name != PROFILE_FILE)
        .ok_or_else(|| {
            Said::tr(tx(
                "the survey is held to the common default limits: no limits file to save",
            ))
        })?;
    Ok(Export {
        name: name.clone(),
        bytes: text.clone().into_bytes(),
        command: String::new(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_surveys_limits_file_is_what_its_command_names_or_refused_with_the_defaults() {
        use fluxgate_review::profile::{Reference, ToolProfile};
        use fluxgate_review::qc::{LimitSource, Limits};

        use crate::survey::SurveySetup;
        let limits = Limits {
            btotal_nt: 120.0,
            ..Limits::default()
        };
        let setup = |limits: LimitSource, files: Vec<(String, String)>| SurveySetup {
            profile: ToolProfile::normalised(),
            reference: Reference::UNIT,
            limits,
            believed: fluxgate_model::Layout::ORTHOGONAL,
            flags: String::new(),
            files,
        };
        let text = "gx,gy,gz,Fx,Fy,Fz\n0,0,1,0.3,0,0.95\n".to_owned();
        let file = ("survey-limits.json".to_owned(), limits.to_json() + "\n");
        let read = SurveyRead::open(
            "s.csv",
            text.clone(),
            setup(LimitSource::Fixed(limits), vec![file.clone()]),
        )
        .unwrap();
        let export = limits_file(Some(&read)).unwrap();
        assert_eq!(export.name, file.0);
        assert_eq!(String::from_utf8(export.bytes).unwrap(), file.1);
        let defaults =
            SurveyRead::open("s.csv", text, setup(LimitSource::default(), vec![])).unwrap();
        let why = limits_file(Some(&defaults)).unwrap_err();
        assert!(
            why.english().contains("common default limits"),
            "{}",
            why.english()
        );
        assert_eq!(
            limits_file(None).unwrap_err().english(),
            no_survey().english()
        );
    }
}
