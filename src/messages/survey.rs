//! The Survey tab's errors: a survey file that cannot be read, a profile file that cannot be
//! used. In English the engine's own words; in Russian said here, the names and values
//! quoted as the engine quotes them.

use fluxgate_review::delimiter::DecimalMark;
use fluxgate_review::profile::ProfileError;
use fluxgate_review::qc::{LimitsError, Undefined};
use fluxgate_review::row_error::RowError;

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
        SurveyError::Profile(why) => format!("профиль не подходит к файлу: {}", profile_ru(why)),
        SurveyError::Layout(why) => format!("схему прибора нельзя обратить: {why}"),
        SurveyError::TooLong => format!(
            "строка 1: запись длиннее {} байт (строка без конца или кавычка, которая не \
             закрывается)",
            crate::survey::MAX_RECORD
        ),
    }
}

/// Why a profile file cannot be used, in `lang`.
#[must_use]
pub fn profile_file_error(lang: Lang, error: &ProfileError) -> String {
    if lang == Lang::En {
        return error.to_string();
    }
    format!("файл профиля не прочитан: {}", profile_ru(error))
}

/// A profile's error in Russian: the keys, columns and values quoted as the engine quotes them.
fn profile_ru(error: &ProfileError) -> String {
    match error {
        ProfileError::NotJson(why) => format!("это не JSON: {why}"),
        ProfileError::NotAnObject { key, found } => {
            format!("`{key}` должен быть объектом JSON, а найдено {found}")
        }
        ProfileError::UnknownKey(key) => format!(
            "неизвестный ключ `{key}`; в профиле есть `gravity` и `field`, у каждого `columns`, \
             `signs`, `unit` и `scale`"
        ),
        ProfileError::Missing(key) => format!("нет `{key}`"),
        ProfileError::BadColumns { key, found } => {
            format!("`{key}.columns` — это три разных имени столбцов, а найдено {found}")
        }
        ProfileError::BadSigns { key, found } => {
            format!("`{key}.signs` — это три числа, каждое 1 или -1, а найдено {found}")
        }
        ProfileError::BadUnit { key, found, units } => {
            format!("`{key}.unit` {found} — не единица для {key}; единицы: {units}")
        }
        ProfileError::BadScale { key, found } => {
            format!("`{key}.scale` — конечное число, не 0, а найдено {found}")
        }
        ProfileError::SharedColumn(column) => {
            format!("столбец `{column}` назван для двух показаний")
        }
        ProfileError::UnknownBuiltIn(name) => format!(
            "неизвестный профиль `{name}`; встроенные профили — `normalised` и `si`, или укажите \
             файл профиля"
        ),
        ProfileError::MissingColumn {
            column,
            reading,
            header,
        } => format!("столбца профиля `{column}` ({reading}) нет в заголовке ({header})"),
        ProfileError::RepeatedColumn {
            column,
            reading,
            count,
            fields,
        } => format!(
            "столбец профиля `{column}` ({reading}) встречается в заголовке несколько раз \
             ({count}: поля {fields}): в каком из них показание? Переименуйте все, кроме одного"
        ),
    }
}

/// Why a limits file cannot be used, in `lang`.
#[must_use]
pub fn limits_file_error(lang: Lang, error: &LimitsError) -> String {
    if lang == Lang::En {
        return format!("limits file: {error}");
    }
    format!("файл допусков не прочитан: {error}")
}

/// Why a survey row's readings cannot be read, in `lang`: in English as `fluxgate qc` writes
/// it (and the QC table exports it), in Russian with the same line, column and field.
#[must_use]
pub fn row_error(lang: Lang, error: &RowError) -> String {
    if lang == Lang::En {
        return error.to_string();
    }
    match error {
        RowError::RunsOverLines { line, breaks } => format!(
            "строка {line}: поле в кавычках содержит переводы строки ({breaks}) (`\"` без \
             закрывающей `\"`?); числам кавычки не нужны, и каждая строка таблицы — одна строка \
             файла"
        ),
        RowError::Missing {
            line,
            column,
            fields,
        } => format!(
            "строка {line}, столбец {column}: нет поля (полей в строке: {fields}, в заголовке \
             больше)"
        ),
        RowError::Empty { line, column } => {
            format!("строка {line}, столбец {column}: пусто, а нужно число")
        }
        RowError::NotANumber {
            line,
            column,
            field,
        } => format!("строка {line}, столбец {column}: «{field}» — не число"),
        RowError::NotFinite {
            line,
            column,
            field,
        } => format!("строка {line}, столбец {column}: «{field}» — не конечное число"),
        RowError::OtherDecimalMark {
            line,
            column,
            field,
            file,
        } => {
            let (this, before) = match file {
                DecimalMark::Comma => ("точка", "запятая"),
                DecimalMark::Point => ("запятая", "точка"),
            };
            format!(
                "строка {line}, столбец {column}: в «{field}» десятичный разделитель — {this}, \
                 а в числах файла до него — {before} (разделитель тысяч?)"
            )
        }
    }
}

/// Why a station's QC is undefined, in `lang` (in English `fluxgate qc`'s `reason`).
#[must_use]
pub fn undefined_station(lang: Lang, why: &Undefined) -> String {
    match why {
        _ if lang == Lang::En => why.to_string(),
        Undefined::Solve(e) => super::solve_error(lang, e),
        Undefined::NoMagnitude => {
            "по показаниям нечего проверить: нет модуля поля или тяжести".into()
        }
        Undefined::NoBudgetLimit => "файл допусков не даёт этому замеру допуска (ни один его \
                                     член не меняет здесь полную тяжесть, полное поле или \
                                     наклонение)"
            .into(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_undefined_station_in_russian_leaves_no_english() {
        use fluxgate_model::SolveError;
        for why in [
            Undefined::Solve(SolveError::ZeroGravity),
            Undefined::NoMagnitude,
            Undefined::NoBudgetLimit,
        ] {
            let ru = undefined_station(Lang::Ru, &why);
            assert_eq!(undefined_station(Lang::En, &why), why.to_string());
            assert!(!ru.is_empty() && ru != why.to_string(), "{ru}");
            assert!(!ru.chars().any(|c| c.is_ascii_alphabetic()), "{ru}");
        }
    }

    #[test]
    fn a_bad_row_in_russian_keeps_its_line_column_and_field_and_leaves_no_english() {
        let errors = [
            RowError::RunsOverLines { line: 5, breaks: 2 },
            RowError::of_field(6, "GZ", None, || 3),
            RowError::of_field(7, "HX", Some(b"  "), || 8),
            RowError::of_field(8, "HY", Some(b"1,5 nT"), || 8),
        ];
        for error in &errors {
            let ru = row_error(Lang::Ru, error);
            assert_eq!(row_error(Lang::En, error), error.to_string());
            assert!(ru.starts_with(&format!("строка {}", error.line())), "{ru}");
            for (kept, english) in [
                ("GZ", "missing"),
                ("HX", "empty"),
                ("1,5 nT", "is not a number"),
            ] {
                assert_eq!(ru.contains(kept), error.to_string().contains(kept), "{ru}");
                assert!(!ru.contains(english), "{ru}");
            }
            assert!(!ru.contains("line") && !ru.contains("column"), "{ru}");
        }
        assert!(row_error(Lang::Ru, &errors[0]).contains("(2)"));
        assert!(row_error(Lang::Ru, &errors[1]).contains("полей в строке: 3"));
    }

    #[test]
    fn a_profile_error_in_russian_keeps_the_names_and_leaves_no_english() {
        let errors = [
            ProfileError::NotJson("EOF".into()),
            ProfileError::NotAnObject {
                key: "gravity".into(),
                found: "3".into(),
            },
            ProfileError::UnknownKey("colums".into()),
            ProfileError::Missing("field".into()),
            ProfileError::BadColumns {
                key: "gravity",
                found: "[\"a\"]".into(),
            },
            ProfileError::BadSigns {
                key: "field",
                found: "[2, 1, 1]".into(),
            },
            ProfileError::BadUnit {
                key: "gravity",
                found: "\"furlong\"".into(),
                units: "m/s2, g, mg".into(),
            },
            ProfileError::BadScale {
                key: "field",
                found: "0".into(),
            },
            ProfileError::SharedColumn("GX".into()),
            ProfileError::UnknownBuiltIn("mwd".into()),
            ProfileError::MissingColumn {
                column: "HZZ".into(),
                reading: "Fz",
                header: "GX,GY,GZ,HX,HY,HZ".into(),
            },
            ProfileError::RepeatedColumn {
                column: "GX".into(),
                reading: "gx",
                count: 2,
                fields: "3, 9".into(),
            },
        ];
        for error in &errors {
            let ru = profile_file_error(Lang::Ru, error);
            let survey = survey_error(Lang::Ru, &SurveyError::Profile(error.clone()));
            // The quoted names and values are the engine's; the words around them Russian.
            let english = error.to_string();
            let quoted: Vec<&str> = english.split('`').skip(1).step_by(2).collect();
            for name in &quoted {
                assert!(ru.contains(name) && survey.contains(name), "{ru} | {name}");
            }
            for word in [
                "must be",
                "is missing",
                "is not",
                "unknown",
                "found",
                "named for",
            ] {
                assert!(!ru.contains(word), "{ru}");
            }
        }
    }
}
