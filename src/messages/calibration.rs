//! The calibration's messages in the UI's language: why a fit cannot be made, why a stations
//! file cannot be read. English is the review engine's own `Display` (the same words as
//! `fluxgate calibrate`); Russian says the same, with the same names and numbers.

use fluxgate_review::calibrate::CalibrationError;
use fluxgate_review::calibrate::stations_file::StationsFileError;

use crate::calibration_run::StationsError;
use crate::i18n::{Lang, tx};

/// Why the calibration tab cannot take a stations file's stations for a fit.
#[must_use]
pub fn stations_error(lang: Lang, error: &StationsError) -> String {
    match *error {
        StationsError::TooManyForTheLab { count, max } => lang.fill(
            tx(
                "{} field stations are more than the {} the lab fits (each iteration takes one \
                frame, and the page must stay responsive): fit them with `fluxgate calibrate \
                --mode field`, which takes 50 000",
            ),
            &[&count, &max],
        ),
        StationsError::NoOrientations => lang
            .tr(tx(
                "the file has no alpha, theta, phi, dip columns: a stand fit needs the \
                    stations' orientations (fit it in the field mode)",
            ))
            .to_owned(),
    }
}

/// Why a fit cannot be made.
#[must_use]
pub fn calibration_error(lang: Lang, error: &CalibrationError) -> String {
    if lang == Lang::En {
        return error.to_string();
    }
    match error {
        CalibrationError::TooFewStations {
            stations,
            parameters,
        } => format!(
            "станций: {stations}, отсчётов: {} — меньше, чем подбираемых членов: {parameters} \
             (каждая станция даёт шесть)",
            6 * stations
        ),
        CalibrationError::TooManyStations { stations, max } => format!(
            "{stations} полевых замеров — больше {max}, наибольшего числа, которое принимает \
             полевой режим (подгоните выборку из съёмки)"
        ),
        CalibrationError::NoDegreesOfFreedom {
            sensors,
            readings,
            unknowns,
        } => format!(
            "σ нельзя оценить: {readings} отсчётов {} не оставляют степеней свободы сверх \
             {unknowns} неизвестных, которые они определяют (добавьте станции)",
            if *sensors == "fluxgate" {
                "феррозондов"
            } else {
                "акселерометров"
            }
        ),
        CalibrationError::NotFinite(what) => format!(
            "подгонка непригодна: {} — не конечное число (отсчёты в единицах поля \
             модели, |G| = |M| = 1?)",
            match *what {
                "residual" => "невязка",
                "1 sigma" => "1σ",
                "dip" => "наклонение",
                "a station's azimuth" => "азимут станции",
                key => key,
            }
        ),
        CalibrationError::BadStation { station, why } => {
            format!("станция {station}: {}", bad_station_ru(why))
        }
        CalibrationError::NotExcited(key) => format!(
            "ни одна станция не возбуждает `{key}`: отсчёты от него не зависят (добавьте \
             станции, которые зависят)"
        ),
        CalibrationError::NotSeparable(a, b) => format!(
            "по этим станциям нельзя отличить `{a}` от `{b}` (их влияние на отсчёты одинаково): \
             добавьте станции в других ориентациях или подбирайте только один из них"
        ),
        CalibrationError::Noise { gravity, field } => format!(
            "чтобы предсказать 1σ, шум отсчётов обоих датчиков должен быть конечным и больше \
             нуля (noise_g = {gravity}, noise_m = {field} в файле допусков)"
        ),
        CalibrationError::Dip(dip) => {
            format!("наклонение {dip} вне диапазона от -90 до 90 градусов")
        }
        CalibrationError::Duplicate(key) => format!("`{key}` указан дважды"),
        CalibrationError::Layout(e) => format!("схема: {}", super::layout_error(lang, e)),
    }
}

/// A station's problem ("reading gx is not a finite number", "the dip … is outside …").
fn bad_station_ru(why: &str) -> String {
    if let Some(reading) = why
        .strip_prefix("reading ")
        .and_then(|r| r.strip_suffix(" is not a finite number"))
    {
        return format!("отсчёт {reading} — не конечное число");
    }
    if why == "an angle is not a finite number" {
        return "угол — не конечное число".to_owned();
    }
    if let Some(dip) = why
        .strip_prefix("the dip ")
        .and_then(|r| r.strip_suffix(" is outside -90 to 90 degrees"))
    {
        return format!("наклонение {dip} вне диапазона от -90 до 90 градусов");
    }
    if let Some(zenith) = why
        .strip_prefix("the zenith angle ")
        .and_then(|r| r.strip_suffix(" is outside 0 to 180 degrees"))
    {
        return format!("зенитный угол {zenith} вне диапазона от 0 до 180 градусов");
    }
    why.to_owned()
}

/// Why a stations file cannot be read.
#[must_use]
pub fn stations_file_error(lang: Lang, error: &StationsFileError) -> String {
    if lang == Lang::En {
        return error.to_string();
    }
    match error {
        StationsFileError::MissingColumn { column, stand } => {
            let (who, columns) = if *stand {
                (
                    "станциям стенда нужны",
                    fluxgate_review::calibrate::stations_file::STAND_COLUMNS.join(","),
                )
            } else {
                (
                    "полевым станциям нужны",
                    fluxgate_review::calibrate::stations_file::FIELD_COLUMNS.join(","),
                )
            };
            format!("во входных данных нет столбца `{column}` ({who} {columns})")
        }
        StationsFileError::NotANumber {
            line,
            column,
            value,
        } => format!("строка {line}, столбец {column}: `{value}` — не число"),
        StationsFileError::Csv { doing, why } => {
            let doing = if *doing == "reading the header" {
                "чтение заголовка"
            } else {
                "чтение станций"
            };
            format!("{doing}: {why}")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_lab_s_stations_errors_in_english_are_their_own_display() {
        for e in [
            StationsError::TooManyForTheLab {
                count: 2001,
                max: 2000,
            },
            StationsError::NoOrientations,
        ] {
            assert_eq!(stations_error(Lang::En, &e), e.to_string());
            assert_ne!(stations_error(Lang::Ru, &e), e.to_string());
        }
    }

    #[test]
    fn russian_calibration_messages_keep_the_names_and_numbers() {
        let e = CalibrationError::NotSeparable("bias_x", "delta_x");
        let ru = calibration_error(Lang::Ru, &e);
        assert!(ru.contains("`bias_x`") && ru.contains("`delta_x`"), "{ru}");
        assert_eq!(calibration_error(Lang::En, &e), e.to_string());
        let e = CalibrationError::BadStation {
            station: 4,
            why: "reading Fy is not a finite number".into(),
        };
        assert_eq!(
            calibration_error(Lang::Ru, &e),
            "станция 4: отсчёт Fy — не конечное число"
        );
        let e = CalibrationError::BadStation {
            station: 2,
            why: "the zenith angle 200 is outside 0 to 180 degrees".into(),
        };
        assert_eq!(
            calibration_error(Lang::Ru, &e),
            "станция 2: зенитный угол 200 вне диапазона от 0 до 180 градусов"
        );
        let e = StationsFileError::NotANumber {
            line: 7,
            column: "gz",
            value: "abc".into(),
        };
        assert_eq!(
            stations_file_error(Lang::Ru, &e),
            "строка 7, столбец gz: `abc` — не число"
        );
        let e = StationsFileError::MissingColumn {
            column: "alpha",
            stand: true,
        };
        assert!(stations_file_error(Lang::Ru, &e).contains("alpha,theta,phi,dip,gx"));
    }
}
