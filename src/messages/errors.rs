//! The model's and the address's messages in the UI's language. English is the model's own
//! `Display` (the same words as `fluxgate`); Russian says the same, with the same numbers.

use fluxgate_model::{
    LayoutError, MAX_CONDITION, MIN_HORIZONTAL_FIELD, MIN_PIVOT, Method, SolveError,
    VERTICAL_SIN_ZENITH,
};

use fluxgate_review::layout_file::{LayoutFileError, key_list};

use crate::address::SETTING_KEYS;
use crate::i18n::Lang;
use crate::params::{Param, ParamError};
use crate::tour::TourError;

/// A recovery method's name in Russian (the address and the CLI keep the English names).
fn method_ru(method: Method) -> &'static str {
    match method {
        Method::Orthogonal => "ортогональный",
        Method::Nominal => "номинальный",
        Method::Paper => "уточнённый (ф. 10)",
        Method::Exact => "точный",
    }
}

/// Why a layout cannot be used.
#[must_use]
pub fn layout_error(lang: Lang, error: &LayoutError) -> String {
    if lang == Lang::En {
        return error.to_string();
    }
    match *error {
        LayoutError::NonFinite { key } => {
            format!("угол схемы `{key}` — не конечное число")
        }
        LayoutError::BadChannel { key, value } => {
            let why = if !value.is_finite() {
                "это не конечное число".to_owned()
            } else if key.is_scale() && value < fluxgate_model::MIN_SCALE {
                "масштаб меньше 0.001 почти ничего не читает или читает наоборот".to_owned()
            } else {
                let (lo, hi) = key.sensor_range();
                if key.is_scale() {
                    format!("масштаб датчика — от {lo} до {hi} (идеальный 1)")
                } else {
                    format!("смещение датчика — от {lo} до {hi} доли поля (идеальное 0)")
                }
            };
            format!("канал `{key}` = {value:?} нельзя использовать: {why}")
        }
        LayoutError::ParallelAxes {
            first,
            second,
            angle_deg,
            opposite,
        } => format!(
            "вырожденная схема: оси чувствительности {first} и {second} параллельны \
             (угол между ними {angle_deg:.4}°{}), и составляющие поля вдоль них не различить",
            if opposite {
                ", направлены в противоположные стороны"
            } else {
                ""
            }
        ),
        LayoutError::CoplanarAxes { condition } => format!(
            "вырожденная схема: F_x, F_y и F_z лежат (почти) в одной плоскости (число \
             обусловленности K {}, предел {MAX_CONDITION:e}), и поле поперёк этой плоскости \
             не измерить",
            if condition.is_finite() {
                format!("{condition:.3e}")
            } else {
                "бесконечно: K вырождена".to_owned()
            }
        ),
        LayoutError::DivisionByZero {
            method,
            divisor,
            value,
        } => format!(
            "{} метод делит на {divisor} = {value:.3e}, что меньше {MIN_PIVOT:e}: для этой \
             схемы он не может восстановить поле",
            capitalise(method_ru(method))
        ),
    }
}

/// Why some or all angles cannot be recovered from these readings.
#[must_use]
pub fn solve_error(lang: Lang, error: &SolveError) -> String {
    if lang == Lang::En {
        return error.to_string();
    }
    match *error {
        SolveError::NonFiniteReading { reading } => {
            format!("показание {reading} — не конечное число")
        }
        SolveError::NonFiniteField => {
            "восстановленное поле не конечно: показания слишком велики для этой схемы".to_owned()
        }
        SolveError::ZeroGravity => "все показания акселерометров равны нулю: нет силы \
                                    тяжести, значит нет ни зенитного, ни визирного угла"
            .to_owned(),
        SolveError::ZeroField => "показания феррозондов дают нулевое магнитное поле: нет ни \
                                  азимута, ни наклонения"
            .to_owned(),
        SolveError::Vertical { zenith, .. } => format!(
            "прибор вертикален (θ = {:.6}°, sin θ меньше {VERTICAL_SIN_ZENITH:e}): азимут α и \
             визирный угол φ по отдельности не определены, определена только их сумма α + φ \
             (магнитный угол отклонителя)",
            zenith.degrees()
        ),
        SolveError::VerticalUp {
            zenith,
            visir_minus_azimuth,
            ..
        } => format!(
            "прибор направлен вертикально вверх (θ = {:.6}°, sin θ меньше \
             {VERTICAL_SIN_ZENITH:e}): азимут α, визирный угол φ и сумма α + φ не определены; \
             определена только разность φ − α ({:.6}°)",
            zenith.degrees(),
            visir_minus_azimuth.full_turn_degrees()
        ),
        SolveError::NoHorizontalField { .. } => format!(
            "нет горизонтальной составляющей поля (|cos ν| меньше {MIN_HORIZONTAL_FIELD:e}, как \
             на магнитном полюсе): азимут α и магнитный угол отклонителя не определены"
        ),
    }
}

/// A problem with an address or a `set()` call.
#[must_use]
pub fn param_error(lang: Lang, error: &ParamError) -> String {
    if lang == Lang::En {
        return error.to_string();
    }
    match error {
        ParamError::UnknownKey(key) => format!(
            "неизвестный ключ `{key}` (ожидается один из: {}, cal_…, {SETTING_KEYS})",
            Param::ALL.map(Param::key).join(", ")
        ),
        ParamError::BadSetting {
            key,
            value,
            expected,
        } => format!("`{key}`: `{value}` — не {}", lang.tr(expected)),
        ParamError::NotANumber { param, value } if param.is_channel() => {
            format!("`{param}`: `{value}` — не число")
        }
        ParamError::NotANumber { param, value } => {
            format!("`{param}`: `{value}` — не число градусов")
        }
        ParamError::OutOfRange { param, value } => format!(
            "`{param}` = {}{unit} вне допустимого диапазона {}{unit}",
            fluxgate_review::shown::number(*value),
            param.range(),
            unit = param.unit()
        ),
    }
}

/// Why a text is not a layout file (the JSON parser's own detail stays as it says it).
#[must_use]
pub fn layout_file_error(lang: Lang, error: &LayoutFileError) -> String {
    if lang == Lang::En {
        return error.to_string();
    }
    match error {
        LayoutFileError::NotJson(detail) => format!("не JSON: {detail}"),
        LayoutFileError::NotAnObject(found) => format!(
            "ожидается объект JSON, например {{\"beta1\": 30, \"beta2\": -30}}, а найдено: {}",
            json_kind_ru(found)
        ),
        LayoutFileError::UnknownKey(key) => {
            format!("неизвестный ключ `{key}`; ключи: {}", key_list())
        }
        LayoutFileError::NotANumber { key, found } => {
            format!(
                "значение `{key}` должно быть числом, а найдено: {}",
                json_kind_ru(found)
            )
        }
        LayoutFileError::AngleTooLarge { key, value } => format!(
            "`{key}` = {} — больше ±1e6 градусов: угол периодичен, но в таком большом числе \
             не осталось цифр доли оборота",
            fluxgate_review::shown::number(*value)
        ),
        LayoutFileError::Layout(e) => layout_error(lang, e),
    }
}

/// Why a text is not a tour.
#[must_use]
pub fn tour_error(lang: Lang, error: &TourError) -> String {
    if lang == Lang::En {
        return error.to_string();
    }
    match error {
        TourError::NotJson(detail) => format!("не JSON: {detail}"),
        TourError::NotATour => {
            "не экскурсия: файл экскурсии — это объект со списком \"steps\"".to_owned()
        }
        TourError::NoSteps => "в экскурсии нет шагов".to_owned(),
        TourError::Missing { step, key } => format!(
            "в шаге {step} нет \"{key}\" (строка{})",
            if *key == "address" {
                ""
            } else {
                " или {\"en\": …, \"ru\": …}"
            }
        ),
        TourError::BadAddress { step, error } => {
            format!("адрес шага {step}: {}", param_error(lang, error))
        }
    }
}

/// A JSON value as the review crate describes it ("a string, \"ten\""), its kind in Russian.
fn json_kind_ru(found: &str) -> String {
    const KINDS: [(&str, &str); 6] = [
        ("a boolean", "логическое значение"),
        ("a number", "число"),
        ("a string", "строка"),
        ("an array", "массив"),
        ("an object", "объект"),
        ("null", "null"),
    ];
    KINDS
        .iter()
        .find_map(|(en, ru)| found.strip_prefix(en).map(|rest| format!("{ru}{rest}")))
        .unwrap_or_else(|| found.to_owned())
}

/// `text` with its first letter a capital.
pub(crate) fn capitalise(text: &str) -> String {
    let mut chars = text.chars();
    chars.next().map_or_else(String::new, |first| {
        first.to_uppercase().chain(chars).collect()
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use fluxgate_model::{Angle, Fluxgate};

    #[test]
    fn russian_messages_carry_the_same_numbers_as_the_english() {
        let e = LayoutError::ParallelAxes {
            first: Fluxgate::X,
            second: Fluxgate::Z,
            angle_deg: 0.000_123_4,
            opposite: true,
        };
        let en = layout_error(Lang::En, &e);
        let ru = layout_error(Lang::Ru, &e);
        assert!(
            en.contains("0.0001°") && ru.contains("0.0001°"),
            "{en} / {ru}"
        );
        assert!(ru.contains("вырожденная схема") && ru.contains("F_x") && ru.contains("F_z"));

        let v = SolveError::Vertical {
            zenith: Angle::from_degrees(1e-5),
            dip: Angle::from_degrees(60.0),
            toolface_mag: Angle::from_degrees(10.0),
        };
        assert!(solve_error(Lang::Ru, &v).contains("0.000010°"));
        assert!(solve_error(Lang::En, &v).contains("0.000010°"));
    }

    #[test]
    fn every_layout_file_problem_is_said_in_russian_naming_the_same_key() {
        for (text, key) in [
            ("{", ""),
            ("[1]", ""),
            (r#"{"gamma": 1}"#, "gamma"),
            (r#"{"beta2": "ten"}"#, "beta2"),
            (r#"{"beta1": 90}"#, "F_x"),
            (r#"{"epsilon": -2e6}"#, "`epsilon` = -2000000"),
        ] {
            let e = fluxgate_review::layout_file::parse(text).unwrap_err();
            let (en, ru) = (
                layout_file_error(Lang::En, &e),
                layout_file_error(Lang::Ru, &e),
            );
            assert_eq!(en, e.to_string());
            assert!(ru.chars().any(|c| matches!(c, 'а'..='я')), "{ru}");
            assert!(en.contains(key) && ru.contains(key), "{en} / {ru}");
        }
        let e = fluxgate_review::layout_file::parse(r#"{"beta2": "ten"}"#).unwrap_err();
        assert!(layout_file_error(Lang::Ru, &e).contains("строка, \"ten\""));
    }
}
