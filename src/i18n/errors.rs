//! The model's and the address's messages in the UI's language. English is the model's own
//! `Display` (the same words as `fluxgate`); Russian says the same, with the same numbers.

use fluxgate_model::{
    LayoutError, MAX_CONDITION, MIN_HORIZONTAL_FIELD, MIN_PIVOT, Method, SolveError,
    VERTICAL_SIN_ZENITH,
};

use super::Lang;
use crate::params::{Param, ParamError, SETTING_KEYS};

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
        ParamError::NotANumber { param, value } => {
            format!("`{param}`: `{value}` — не число градусов")
        }
        ParamError::OutOfRange { param, value } => format!(
            "`{param}` = {value}° вне допустимого диапазона {}°",
            param.range()
        ),
    }
}

fn capitalise(text: &str) -> String {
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
}
