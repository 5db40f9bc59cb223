//! The Survey tab's errors: a survey file that cannot be read, a profile file that cannot be
//! used. In English the engine's own words; in Russian said here, the names and values
//! quoted as the engine quotes them.

use fluxgate_review::profile::ProfileError;
use fluxgate_review::qc::LimitsError;

use crate::i18n::Lang;
use crate::survey::SurveyError;

/// Why a survey file cannot be read, in `lang`.
#[must_use]
pub fn survey_error(lang: Lang, error: &SurveyError) -> String {
    if lang == Lang::En {
        return error.to_string();
    }
    match error {
        SurveyError::Empty => {
            "файл пуст: файл замеров начинается со строки заголовка с именами столбцов".into()
        }
        SurveyError::NoHeader => "строка 1 — числа, а не заголовок: файл замеров начинается со \
             строки с именами столбцов (например station,depth_m,GX,GY,GZ,HX,HY,HZ)"
            .into(),
        SurveyError::Profile(why) => format!("профиль не подходит к файлу: {why}"),
        SurveyError::Layout(why) => format!("схему прибора нельзя обратить: {why}"),
    }
}

/// Why a profile file cannot be used, in `lang`.
#[must_use]
pub fn profile_file_error(lang: Lang, error: &ProfileError) -> String {
    if lang == Lang::En {
        return error.to_string();
    }
    format!("файл профиля не прочитан: {error}")
}

/// Why a limits file cannot be used, in `lang`.
#[must_use]
pub fn limits_file_error(lang: Lang, error: &LimitsError) -> String {
    if lang == Lang::En {
        return format!("limits file: {error}");
    }
    format!("файл допусков не прочитан: {error}")
}
