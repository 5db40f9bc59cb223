//! Russian: the Survey tab's choices (the profile picked in the tab, the limits, the *Open…*
//! buttons) and its stacked plots.

pub const ENTRIES: &[(&str, &str)] = &[
    ("Open a survey file…", "Открыть файл замеров…"),
    ("Open a profile file…", "Открыть файл профиля…"),
    ("Open a limits file…", "Открыть файл допусков…"),
    ("Drop the file onto the window", "Перетащите файл в окно"),
    ("picked here", "выбран здесь"),
    (
        "Pick the survey header's columns for gx, gy, gz and Fx, Fy, Fz, their signs, \
         units and scales; saved as the profile file the QC table's command names",
        "Выберите столбцы заголовка замеров для gx, gy, gz и Fx, Fy, Fz, их знаки, единицы \
         и масштабы; сохраняется как файл профиля, который называет команда таблицы контроля",
    ),
    (
        "The column's sign flipped (−1)",
        "Знак столбца обращён (−1)",
    ),
    (
        "The unit of sign × scale × raw",
        "Единица величины знак × масштаб × отсчёт",
    ),
    ("scale", "масштаб"),
    ("gravity unit", "единица тяжести"),
    ("field unit", "единица поля"),
    (
        "Multiplies each raw value (for counts)",
        "Умножает каждый отсчёт (для отсчётов АЦП)",
    ),
    ("Limits:", "Допуски:"),
    ("the common defaults", "общепринятые"),
    ("from the tool's budget", "из бюджета прибора"),
    (
        "Each station's own limits: three times the linearised 1σ of the total \
                 gravity, total field and dip at its orientation, for the build the Budget \
                 tab's tolerance describes (`fluxgate qc --limits-from`)",
        "Свои допуски каждого замера: три линеаризованных 1σ полной тяжести, полного поля и \
         наклонения при его ориентации для сборки, которую описывают допуски вкладки \
         «Бюджет» (`fluxgate qc --limits-from`)",
    ),
    (
        "limits: the Budget tab's tolerance has no term, so no station has a \
                     limit; set its 1σ there",
        "допуски: в допусках вкладки «Бюджет» нет ни одного члена, и ни у одного замера нет \
         допуска; задайте там 1σ",
    ),
    (
        "limits: each station's own, 3σ of the Budget tab's tolerance ({} terms) \
                     at its orientation (the table's lim columns, the plot's band)",
        "допуски: у каждого замера свои, 3σ допусков вкладки «Бюджет» ({} членов) при его \
         ориентации (столбцы доп. в таблице, полоса на графике)",
    ),
    (
        "limits: {} mg, {} nT, {}° ({})",
        "допуски: {} mg, {} нТл, {}° ({})",
    ),
    (
        "the profile picked here cannot be used: {}",
        "выбранный здесь профиль нельзя использовать: {}",
    ),
    ("The limits' file (JSON)", "Файл допусков (JSON)"),
    (
        "{}: what the QC table's command names",
        "{}: его называет команда таблицы контроля",
    ),
    ("Plot the deltas against", "Отклонения в зависимости от"),
    ("ΔB (nT)", "ΔB (нТл)"),
    // The symbols and units read the same in Russian (as the table's other entries write mg).
    ("Δν (°)", "Δν (°)"),
    ("Δg (mg)", "Δg (mg)"),
    ("lim Δg (mg)", "доп. Δg (mg)"),
    ("lim ΔB (nT)", "доп. ΔB (нТл)"),
    ("lim Δν (°)", "доп. Δν (°)"),
    (
        "The station's own limit: 3σ of the Budget tab's tolerance \
                                 at its orientation",
        "Собственный допуск замера: 3σ допусков вкладки «Бюджет» при его ориентации",
    ),
    (
        "opened as the Survey tab's limits file",
        "открыт как файл допусков вкладки «Замеры»",
    ),
    (
        "the survey is held to the common default limits: no limits file to save",
        "замеры проверяются по общепринятым допускам: файла допусков для сохранения нет",
    ),
];
