//! Russian: teaching — the readouts and the equations with today's numbers, the rotations
//! tab, the place on Earth, the tour window, and the words the 3D view paints.

pub const ENTRIES: &[(&str, &str)] = &[
    // The readouts panel.
    (
        "Unit fields |G| = |M| = 1; all numbers from the model crate.",
        "Единичные поля |G| = |M| = 1; все числа — из крейта модели.",
    ),
    ("Sensor readings", "Показания датчиков"),
    (
        "Field in the body frame, m, as each method recovers it",
        "Поле в связанной системе координат, m, как его восстанавливает каждый метод",
    ),
    ("method", "метод"),
    ("cannot", "невозможно"),
    (
        "Angles recovered, and their error against the truth",
        "Восстановленные углы и их погрешность относительно истинных",
    ),
    ("true", "истинные"),
    (
        "Angles recovered from the measured readings",
        "Углы, восстановленные по измеренным показаниям",
    ),
    (
        "α+φ is the magnetic toolface, defined even when the tool is vertical.",
        "α+φ — магнитный угол отклонителя, определённый и при вертикальном приборе.",
    ),
    (
        "the truth: {} (so those angles have no error, whatever a method recovers)",
        "истина: {} (поэтому у этих углов нет погрешности, что бы ни восстановил метод)",
    ),
    (
        "Error colours: green < 0.01°, yellow < 0.1°, orange < 1°, red ≥ 1°. \
         α+φ is the magnetic toolface, defined even when the tool is vertical.",
        "Цвета погрешностей: зелёный < 0.01°, жёлтый < 0.1°, оранжевый < 1°, красный ≥ 1°. \
         α+φ — магнитный угол отклонителя, определённый и при вертикальном приборе.",
    ),
    (
        "The equations, with today's numbers",
        "Формулы с текущими числами",
    ),
    (
        "True azimuth α + D (D = {}° at the place)",
        "Истинный азимут α + D (D = {}° в этом месте)",
    ),
    ("{} {} by the {} method", "{} ({}), метод: {}"),
    ("true {}°", "истинный {}°"),
    ("  error", "  погрешность"),
    (
        "Measured readings: there is no truth to compare with, so no errors are shown; the \
         methods differ by what each assumes of the layout.",
        "Измеренные показания: истинных углов нет, поэтому погрешности не показаны; методы \
         различаются тем, что каждый предполагает о схеме.",
    ),
    ("undefined", "не определён"),
    // What the readouts' columns are (crate::readout::Reported::plain_name).
    ("azimuth", "азимут"),
    ("inclination", "зенитный угол"),
    ("visir (toolface)", "визирный угол (угол отклонителя)"),
    ("dip", "магнитное наклонение"),
    ("magnetic toolface", "магнитный угол отклонителя"),
    // What each recovery method assumes (fluxgate_model::Method::summary).
    (
        "F taken as m, as if the fluxgates were orthogonal (eq. 5)",
        "F принимается за m, как если бы феррозонды были ортогональны (ф. 5)",
    ),
    (
        "knows β1, β2 as drawn, not the deviations (eq. 7)",
        "знает β1, β2 по чертежу, но не отклонения (ф. 7)",
    ),
    (
        "the paper's refined eq. 10 as printed, with all deviations",
        "уточнённая ф. 10 статьи, как она напечатана, со всеми отклонениями",
    ),
    (
        "m = K⁻¹F, exact, with all deviations",
        "m = K⁻¹F, точно, со всеми отклонениями",
    ),
    // The equations, with today's numbers.
    ("Recover m by", "Восстановить m методом"),
    ("as printed", "как напечатано"),
    (
        "Also compute the paper's printed eq. 3 m_y and eq. 5 α",
        "Вычислить также m_y по ф. 3 и α по ф. 5 в том виде, как они напечатаны в статье",
    ),
    (
        "eq. 2  g = (−cos φ sin θ, sin φ sin θ, cos θ)",
        "ф. 2  g = (−cos φ sin θ, sin φ sin θ, cos θ)",
    ),
    ("(corrected)", "(исправлено)"),
    (
        "as printed (… − sin φ sin α): m_y = {}, off by {}",
        "как напечатано (… − sin φ sin α): m_y = {}, отличается на {}",
    ),
    ("eq. 3  m in Rb", "ф. 3  m в Rb"),
    (
        "eqs. 8–9  the readings F = K m, K of the layout as built",
        "ф. 8–9  показания F = K m, K схемы, как она изготовлена",
    ),
    (
        "eq. 4  φ = atan2(g_y, −g_x),  θ = atan2(√(g_x² + g_y²), g_z)",
        "ф. 4  φ = atan2(g_y, −g_x),  θ = atan2(√(g_x² + g_y²), g_z)",
    ),
    (
        "north = m_z sin θ + cos θ (m_x cos φ − m_y sin φ)",
        "север  = m_z sin θ + cos θ (m_x cos φ − m_y sin φ)",
    ),
    (
        "east  = −(m_x sin φ + m_y cos φ)",
        "восток = −(m_x sin φ + m_y cos φ)",
    ),
    (
        "down  = m_z cos θ + sin θ (m_y sin φ − m_x cos φ)",
        "вниз   = m_z cos θ + sin θ (m_y sin φ − m_x cos φ)",
    ),
    (
        "north = {}, east = {}, down = {}",
        "север = {}, восток = {}, вниз = {}",
    ),
    (
        "α = atan2(east, north) = {}",
        "α = atan2(восток, север) = {}",
    ),
    (
        "ν = atan2(down, √(north² + east²)) = {}",
        "ν = atan2(вниз, √(север² + восток²)) = {}",
    ),
    (
        "as printed, α = atan2(east, down) = {}{}: it moves with ν",
        "как напечатано, α = atan2(восток, вниз) = {}{}: меняется вместе с ν",
    ),
    (", off by {}°", ", отличается на {}°"),
    (
        "undefined here (vertical, or no horizontal field)",
        "здесь не определено (прибор вертикален или нет горизонтальной составляющей поля)",
    ),
    (
        "eq. 5 (corrected)  α = atan2(east, north),  ν = atan2(down, √(north² + east²))",
        "ф. 5 (исправленная)  α = atan2(восток, север),  ν = atan2(вниз, √(север² + восток²))",
    ),
    (
        "recovery: orthogonal  m = F",
        "восстановление: ортогональный  m = F",
    ),
    ("(the tilts ignored)", "(наклоны не учитываются)"),
    (
        "eq. 7  recovery with the tilts known",
        "ф. 7  восстановление с известными наклонами",
    ),
    (
        "eq. 10  the paper's refined recovery",
        "ф. 10  уточнённое восстановление из статьи",
    ),
    ("exact  m = K⁻¹ F", "точный  m = K⁻¹ F"),
    (
        "Names: M is the geomagnetic field and m its components in the body frame; F_x, F_y, F_z \
         are the fluxgates' readings (the paper writes them M_x, M_y, M_z; the lab, like \
         `fluxgate`, names them after the fluxgates); g is gravity in the body frame.",
        "Обозначения: M — геомагнитное поле, m — его компоненты в связанной системе; F_x, F_y, \
         F_z — показания феррозондов (в статье M_x, M_y, M_z; лаборатория, как и `fluxgate`, \
         называет их по феррозондам); g — сила тяжести в связанной системе.",
    ),
    (
        "K of the layout as believed, inverted",
        "обращённая K схемы, как её считает прибор",
    ),
    (
        "P row {}: ({}, {}, {})",
        "строка {} матрицы P: ({}, {}, {})",
    ),
    ("cannot: {}", "невозможно: {}"),
    (
        "With the layout as believed; exact only when it has no deviations.",
        "По схеме, как её считает прибор; точно, только если в ней нет отклонений.",
    ),
    // The rotations tab.
    (
        "Step through the rotations, R0 to Rb (eq. 1)",
        "Пройти повороты по шагам, от R0 к Rb (ф. 1)",
    ),
    (
        "R0 becomes Rb in three turns: α about z0, then θ about the new y, then φ about \
         the new z, which is z_b. Switch this on to make them one at a time; the 3D view \
         follows, with G and M fixed in R0.",
        "R0 переходит в Rb за три поворота: α вокруг z0, затем θ вокруг новой оси y, затем \
         φ вокруг новой оси z, которая и есть z_b. Включите, чтобы выполнять их по одному; \
         трёхмерный вид следует за ними, G и M неподвижны в R0.",
    ),
    (
        "position: 0 = R0, 1 after α, 2 after θ, 3 = Rb",
        "положение: 0 = R0, 1 после α, 2 после θ, 3 = Rb",
    ),
    ("R0: nothing turned yet.", "R0: поворотов ещё не было."),
    (
        "{} = {}° turned about {}.",
        "{} = {}°: поворот вокруг {} выполнен.",
    ),
    (
        "Turning {} about {}: {}° of {}°.",
        "Поворот {} вокруг {}: {}° из {}°.",
    ),
    ("the turn being made: {}", "выполняемый поворот: {}"),
    (
        "running product: R' from R0",
        "накопленное произведение: R' из R0",
    ),
    ("in the frame reached", "в достигнутой системе"),
    (
        "At Rb these are g (eq. 2) and m (eq. 3): the accelerometers' readings, and the field \
         the fluxgates sample (see the Readouts tab).",
        "В Rb это g (ф. 2) и m (ф. 3): показания акселерометров и поле, которое измеряют \
         феррозонды (см. вкладку «Показания»).",
    ),
    (
        "G and M stay fixed in R0; their components change because the frame turns.",
        "G и M неподвижны в R0; их составляющие меняются, потому что поворачивается система \
         координат.",
    ),
    ("Back to R0", "Назад к R0"),
    ("< turn", "< поворот"),
    (
        "Back to the previous whole turn",
        "Назад к предыдущему целому повороту",
    ),
    ("Pause", "Пауза"),
    ("Play", "Воспроизвести"),
    ("turn >", "поворот >"),
    (
        "On to the next whole turn",
        "Вперёд к следующему целому повороту",
    ),
    ("On to Rb", "Вперёд к Rb"),
    ("speed", "скорость"),
    (" turns/s", " пов./с"),
    // The place on Earth.
    ("Place on Earth (WMM2025)", "Место на Земле (WMM2025)"),
    ("ν from the place", "ν по месту"),
    (
        "The dip follows the place and date (WMM2025); off: the slider sets it",
        "Наклонение следует за местом и датой (WMM2025); выключено — его задаёт ползунок",
    ),
    ("lat", "шир."),
    ("lon", "долг."),
    ("alt", "выс."),
    (" km", " км"),
    ("date", "дата"),
    ("Named places", "Известные места"),
    ("Prudhoe Bay, Alaska", "Прадхо-Бей, Аляска"),
    ("Surgut, West Siberia", "Сургут, Западная Сибирь"),
    ("Aberdeen, North Sea", "Абердин, Северное море"),
    ("Singapore, near the equator", "Сингапур, у экватора"),
    (
        "Resolute Bay, Canada (caution zone)",
        "Резольют, Канада (зона осторожности)",
    ),
    (
        "By the north magnetic pole (blackout)",
        "У северного магнитного полюса (зона недостоверности)",
    ),
    ("D {}°", "D {}°"),
    ("ν {}°", "ν {}°"),
    ("F {} nT", "F {} нТл"),
    ("H {} nT", "H {} нТл"),
    ("Z {} nT", "Z {} нТл"),
    (
        "Caution zone: H under 6000 nT; the compass is to be used with caution.",
        "Зона осторожности: H меньше 6000 нТл; компасом следует пользоваться с осторожностью.",
    ),
    (
        "Blackout zone: H under 2000 nT; the declination (and the azimuth) are not reliable here.",
        "Зона недостоверности (blackout): H меньше 2000 нТл; склонение (а с ним и азимут) здесь \
         ненадёжно.",
    ),
    // The place's and the date's problems (fluxgate_review::place::PlaceError).
    (
        "latitude {}° is not within −90° to 90°",
        "широта {}° вне диапазона от −90° до 90°",
    ),
    (
        "longitude {}° is not within −180° to 360°",
        "долгота {}° вне диапазона от −180° до 360°",
    ),
    (
        "altitude {} km is not within −1 to 850 km above the WGS 84 ellipsoid",
        "высота {} км вне диапазона от −1 до 850 км над эллипсоидом WGS 84",
    ),
    (
        "{} is outside WMM2025's span, 2025-01-01 to 2029-12-31",
        "{} вне срока действия WMM2025 (с 2025-01-01 по 2029-12-31)",
    ),
    (
        "`{}` is not a date YYYY-MM-DD",
        "«{}» — не дата вида ГГГГ-ММ-ДД",
    ),
    (
        "`{}` is not a day of the calendar",
        "«{}» — такого дня нет в календаре",
    ),
    ("month {} does not exist", "месяца {} не существует"),
    (
        "{} is not a day of the calendar",
        "{} — такого дня нет в календаре",
    ),
    // The 3D view's painted words (crate::scene::Label::text_in).
    ("x0 north", "x0 север"),
    ("y0 east", "y0 восток"),
    ("z0 down", "z0 вниз"),
    ("M as printed", "M как напечатано"),
    // The tour window.
    ("Back", "Назад"),
    ("Next", "Далее"),
    ("step {} of {}", "шаг {} из {}"),
    ("This step's address: #{}", "Адрес этого шага: #{}"),
    (
        "Each step sets the lab to its own state; closing the tour brings back your angles and \
         settings as they were before it.",
        "Каждый шаг устанавливает лабораторию в своё состояние; когда экскурсия закрыта, \
         ваши углы и настройки возвращаются такими, какими были до неё.",
    ),
];

#[cfg(test)]
mod tests {
    use crate::i18n::Lang;

    #[test]
    fn the_places_problems_are_said_in_russian_with_their_values() {
        use crate::panels::place::place_error;
        use fluxgate_review::place::{PlaceError, parse_date};
        for (text, russian) in [
            ("tomorrow", "«tomorrow» — не дата вида ГГГГ-ММ-ДД"),
            ("2026-02-30", "«2026-02-30» — такого дня нет в календаре"),
        ] {
            let error = parse_date(text).expect_err("not a day");
            assert_eq!(place_error(Lang::En, &error), error.to_string());
            assert_eq!(place_error(Lang::Ru, &error), russian);
        }
        assert_eq!(
            place_error(Lang::Ru, &PlaceError::Latitude(91.0)),
            "широта 91° вне диапазона от −90° до 90°"
        );
        assert_eq!(
            place_error(Lang::En, &PlaceError::Latitude(91.0)),
            PlaceError::Latitude(91.0).to_string()
        );
    }

    #[test]
    fn the_views_words_are_painted_in_russian_and_its_symbols_as_they_are() {
        let params = crate::params::Params::default();
        let readout = crate::readout::Readout::compute(&params);
        let mut scene = crate::scene::Scene::build(&params, &readout.readings);
        scene.add_printed_field(&params);
        let painted = |text: &str| {
            scene.labels.iter().find(|l| l.text == text).map(|l| {
                (
                    l.text_in(Lang::En).to_owned(),
                    l.text_in(Lang::Ru).to_owned(),
                )
            })
        };
        assert_eq!(
            painted("x0 north"),
            Some(("x0 north".to_owned(), "x0 север".to_owned()))
        );
        assert_eq!(
            painted("M as printed"),
            Some(("M as printed".to_owned(), "M как напечатано".to_owned()))
        );
        assert_eq!(painted("F_x"), Some(("F_x".to_owned(), "F_x".to_owned())));
    }
}
