//! Russian: the calibration tab.

pub const ENTRIES: &[(&str, &str)] = &[
    ("Calibration", "Калибровка"),
    (
        "12 stations: down, level, up × 4 toolfaces",
        "12 положений: вниз, горизонтально, вверх × 4 угла отклонителя",
    ),
    (
        "24 stations: θ 30°, 90°, 150° × 8 toolfaces",
        "24 положения: θ 30°, 90°, 150° × 8 углов отклонителя",
    ),
    ("the fit failed: {}", "подгонка не удалась: {}"),
    ("the stand's plan", "план стенда"),
    (
        "A test stand turns the tool through known orientations; the readings of the sensor \
         as built, with noise, are fitted for the six build deviations, starting from the \
         layout the instrument believes (as `fluxgate calibrate` does). Use the fit as the \
         believed layout, and the other tabs show what the calibration leaves.",
        "Поверочный стенд поворачивает прибор в известные положения; показания изготовленного \
         датчика с шумом подгоняются по шести погрешностям изготовления, начиная со схемы, \
         которую считает верной прибор (как `fluxgate calibrate`). Сделайте результат схемой \
         прибора — и другие вкладки покажут, что остаётся после калибровки.",
    ),
    (
        "reading noise, 1σ of the field",
        "шум показаний, 1σ от модуля поля",
    ),
    (
        "Take the stand's readings and fit",
        "Снять показания на стенде и подогнать",
    ),
    (
        "The inputs changed since this fit: take the readings again.",
        "Исходные данные изменились после этой подгонки: снимите показания заново.",
    ),
    (
        "Use the fit as the believed layout",
        "Принять результат как схему прибора",
    ),
    (
        "The instrument believes the fitted deviations from now on (the section \
         “The instrument believes…”)",
        "С этого момента прибор считает верными подогнанные отклонения (раздел \
         «Прибор считает…»)",
    ),
    (
        "{} stations, {} iterations; residual rms {}",
        "{} положений, {} итераций; СКО невязки {}",
    ),
    ("believed", "по мнению прибора"),
    ("fitted", "подогнано"),
    ("as built", "изготовлено"),
    ("station", "положение"),
    ("residual rms", "СКО невязки"),
    ("correlation {} ~ {}: {}", "корреляция {} ~ {}: {}"),
    (
        " — not separable with these stations",
        " — при этих положениях не разделяются",
    ),
    ("classic12 or classic24", "classic12 или classic24"),
    (
        "a reading noise from 0 to 0.05 (a fraction of the field)",
        "шум показаний от 0 до 0.05 (доля модуля поля)",
    ),
];
