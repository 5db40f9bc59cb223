//! Russian: the Survey tab (a survey's quality control).

pub const ENTRIES: &[(&str, &str)] = &[
    ("Survey", "Замеры"),
    (
        "A survey file (CSV with a header, in the tool's own columns and units) checked \
         station by station against the Earth's field and gravity at the place, as \
         `fluxgate qc` does: total gravity, total field and dip within the limits. Drop \
         the file onto the window, and its profile (JSON) if it is not in the model's \
         units.",
        "Файл замеров (CSV с заголовком, в столбцах и единицах самого прибора) проверяется \
         замер за замером по полю и тяжести Земли в этом месте, как это делает \
         `fluxgate qc`: полная тяжесть, полное поле и наклонение в пределах допусков. \
         Перетащите файл в окно, а с ним его профиль (JSON), если он не в единицах модели.",
    ),
    (
        "No survey is open: drop a survey file (CSV).",
        "Замеры не открыты: перетащите файл замеров (CSV).",
    ),
    (
        "{}: {} stations — {} pass, {} fail, {} undefined",
        "{}: замеров {} — годны {}, брак {}, не определены {}",
    ),
    ("reading and checking: {}%", "чтение и проверка: {}%"),
    (
        "Fields parted by {}: a number's decimal point may be a comma (-8,25), as fluxgate qc \
         reads it",
        "Поля разделены знаком {}: десятичный разделитель числа может быть запятой (-8,25), \
         как читает fluxgate qc",
    ),
    ("a tab", "табуляции"),
    ("no survey is open", "замеры не открыты"),
    (
        "no station {}: the survey has {} rows",
        "нет замера {}: строк в файле замеров {}",
    ),
    (
        "Stopped reading at line {}: a record longer than {} bytes (a line without its end, or \
         a quoted field that never closes), where fluxgate qc stops too",
        "Чтение остановлено на строке {}: запись длиннее {} байт (строка без конца или \
         кавычка, которая не закрывается) — здесь останавливается и fluxgate qc",
    ),
    ("Profile:", "Профиль:"),
    (
        "normalised: gx … Fz in the model's units (fractions of the reference); si: the same \
             columns in m/s² and nT; or drop a profile file (JSON) naming the columns, signs \
             and units",
        "normalised: gx … Fz в единицах модели (доли опорных модулей); si: те же столбцы в \
         м/с² и нТл; или перетащите файл профиля (JSON) со столбцами, знаками и единицами",
    ),
    ("Reference:", "Опорное поле:"),
    ("the place and date", "место и дата"),
    (
        "WMM2025 and WGS 84 normal gravity at the Place on Earth section's place and date",
        "WMM2025 и нормальная тяжесть WGS 84 в месте и на дату раздела «Место на Земле»",
    ),
    ("numbers", "числа"),
    ("field (nT)", "поле (нТл)"),
    ("dip (°)", "наклонение (°)"),
    ("gravity (m/s²)", "тяжесть (м/с²)"),
    (
        "the Earth there: {} nT, dip {}°, gravity {} m/s²",
        "Земля там: {} нТл, наклонение {}°, тяжесть {} м/с²",
    ),
    ("QC", "Контроль"),
    (
        "Show this station's readings in the lab",
        "Показать показания этого замера в лаборатории",
    ),
    ("pass", "годен"),
    // Also the Compare tab's verdicts on a requirement.
    ("fail", "не годен"),
    ("station number", "номер замера"),
    ("limits", "допуски"),
    ("selected", "выбран"),
    ("survey", "замеры"),
    (
        "opened as a survey file for the Survey tab",
        "открыт как файл замеров для вкладки «Замеры»",
    ),
    (
        "opened as the Survey tab's tool profile",
        "открыт как профиль прибора для вкладки «Замеры»",
    ),
    ("CSV: the QC table", "CSV: таблица контроля"),
    ("what `{}` prints", "что печатает `{}`"),
    ("The profile file (JSON)", "Файл профиля (JSON)"),
    (
        "open a survey file on the Survey tab first",
        "сначала откройте файл замеров на вкладке «Замеры»",
    ),
    ("the survey is still being read", "замеры ещё читаются"),
    (
        "a row of the open survey, from 0",
        "строка открытых замеров, от 0",
    ),
    (
        "Calibrate from these stations",
        "Калибровать по этим замерам",
    ),
    (
        "The stations' readings (divided by the reference's magnitudes) go to \
                         the Calibration tab as a field survey, to fit there",
        "Показания замеров (делённые на опорные модули) передаются на вкладку «Калибровка» \
         как полевые замеры для подгонки",
    ),
    (
        "the survey has no station with readings",
        "в замерах нет ни одного замера с показаниями",
    ),
];
