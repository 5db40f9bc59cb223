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
        "reading noise, 1σ of the field",
        "шум показаний, 1σ от модуля поля",
    ),
    (
        "Use the fit as the believed layout",
        "Принять результат как схему прибора",
    ),
    (
        "The instrument believes the fitted terms from now on (the section “The \
             instrument believes…”)",
        "С этого момента прибор считает верными подогнанные члены (раздел \
         «Прибор считает…»)",
    ),
    (
        "{} stations, {} iterations; residual rms {}",
        "{} положений, {} итераций; СКО невязки {}",
    ),
    ("believed", "по мнению прибора"),
    ("believed when fitted", "до подгонки"),
    ("fitted", "подогнано"),
    ("as built", "изготовлено"),
    ("station", "положение"),
    ("residual", "невязка"),
    ("residual (×1e{})", "невязка (×1e{})"),
    (
        "The residual rms of each station, in units of the fields (|G| = |M| = 1).",
        "СКО невязки каждого положения, в единицах полей (|G| = |M| = 1).",
    ),
    ("correlation {} ~ {}: {}", "корреляция {} ~ {}: {}"),
    (
        " — not separable with these stations",
        " — при этих положениях не разделяются",
    ),
    (
        "On a test stand the tool is turned through known orientations; in the field only \
         the readings are known, tied together by the field's strength and dip. The readings \
         (simulated from the sensor as built, with noise, or from a stations file) are fitted \
         from the layout the instrument believes, as `fluxgate calibrate` does. Use the fit \
         as the believed layout, and the other tabs show what the calibration leaves.",
        "На поверочном стенде прибор поворачивают в известные положения; в поле известны \
         только показания, связанные между собой модулем и наклонением поля. Показания \
         (смоделированные по изготовленному датчику с шумом или из файла положений) \
         подгоняются, начиная со схемы, которую считает верной прибор, как в `fluxgate \
         calibrate`. Сделайте результат схемой прибора — и другие вкладки покажут, что \
         остаётся после калибровки.",
    ),
    ("Test stand", "Поверочный стенд"),
    ("Field survey", "Полевые замеры"),
    (
        "Known orientations: every term of the layout can be fitted",
        "Известные положения: можно подогнать любой член схемы",
    ),
    (
        "Orientations unknown: each station's azimuth is fitted too; the field's \
                 strength (1) and the dip tie the stations together",
        "Положения неизвестны: азимут каждого замера тоже подгоняется; модуль поля (1) и \
         наклонение связывают замеры между собой",
    ),
    ("simulated", "смоделированные"),
    ("a stations file (none yet)", "файл положений (пока нет)"),
    ("the file {}", "файл {}"),
    ("Open a stations file…", "Открыть файл положений…"),
    (
        "A CSV as `fluxgate stations` and `simulate` write it",
        "CSV в том виде, в каком его пишут `fluxgate stations` и `simulate`",
    ),
    (
        "Drop a .csv file onto the window",
        "Перетащите файл .csv в окно",
    ),
    ("stations in the survey", "замеров в съёмке"),
    ("fit", "подгонять"),
    ("the six deviations", "шесть погрешностей изготовления"),
    (
        "deviations, fluxgate biases and scales (12)",
        "погрешности, смещения и масштабы феррозондов (12)",
    ),
    (
        "and the accelerometers' biases and scales (18)",
        "и смещения и масштабы акселерометров (18)",
    ),
    ("fit the dip too", "подгонять и наклонение"),
    (
        "Else the dip is held at ν (the Field section, or the place)",
        "Иначе наклонение равно ν (раздел поля или место на Земле)",
    ),
    ("Fit", "Подогнать"),
    (
        "Take the stations and fit the chosen terms",
        "Взять положения и подогнать выбранные члены",
    ),
    ("Stop", "Остановить"),
    (
        "fitting: iteration {}, residual rms {}",
        "подгонка: итерация {}, СКО невязки {}",
    ),
    ("stopped before it converged", "остановлено до сходимости"),
    (
        "The inputs changed since this fit: fit again.",
        "Исходные данные изменились после этой подгонки: подгоните заново.",
    ),
    (
        "These results are of a field survey: press Fit for the test stand.",
        "Это результаты полевых замеров: нажмите «Подогнать» для стенда.",
    ),
    (
        "These results are of a test stand: press Fit for the field survey.",
        "Это результаты стенда: нажмите «Подогнать» для полевых замеров.",
    ),
    (
        "The fit is the believed layout now: the other tabs show what the calibration leaves. \
         Fit again to see what is left to find.",
        "Подгонка теперь — схема, известная прибору: другие вкладки показывают, что остаётся \
         после калибровки. Подгоните снова, чтобы увидеть, что ещё осталось найти.",
    ),
    (
        "the file has no alpha, theta, phi, dip columns: a stand fit needs the \
             stations' orientations (fit it in the field mode)",
        "в файле нет столбцов alpha, theta, phi, dip: подгонке по стенду нужны положения \
         прибора (подгоните его как полевые замеры)",
    ),
    (
        "{} field stations are more than the {} the lab fits (each iteration takes one \
         frame, and the page must stay responsive): fit them with `fluxgate calibrate --mode \
         field`, which takes 50 000",
        "{} полевых замеров — больше {}, которые подгоняет лаборатория (каждая итерация идёт \
         за один кадр, а страница должна отвечать): подгоните их `fluxgate calibrate --mode \
         field`, которая принимает 50 000",
    ),
    (
        "the fit cannot be believed: {}",
        "результат нельзя принять: {}",
    ),
    (
        "The fit stopped at the iteration limit before converging.",
        "Подгонка остановилась на пределе итераций, не сойдясь.",
    ),
    (
        "stations off the fit by more than 3σ: {}",
        "положения, отклонившиеся от подгонки больше чем на 3σ: {}",
    ),
    (
        "Correlations of the fitted terms",
        "Корреляции подогнанных членов",
    ),
    (
        "opened as {} stations for the calibration tab ({})",
        "открыт как {} положений для вкладки калибровки ({})",
    ),
    ("with their orientations: a stand", "с ориентациями: стенд"),
    (
        "readings only: a field survey",
        "только показания: полевые замеры",
    ),
    ("stand or field", "stand или field"),
    (
        "a number of stations from 10 to 500",
        "число замеров от 10 до 500",
    ),
    (
        "deviations, fluxgates or all",
        "deviations, fluxgates или all",
    ),
    ("PNG of the calibration", "PNG калибровки"),
    (
        "the calibration's results are not on screen: fit, on its tab, first",
        "результатов калибровки нет на экране: сначала выполните подгонку на её вкладке",
    ),
    (
        "there are no stations yet: fit first",
        "положений ещё нет: сначала выполните подгонку",
    ),
    (
        "there is no fit yet: fit first",
        "подгонки ещё нет: сначала выполните её",
    ),
    ("CSV of the stations", "CSV положений"),
    ("The fitted layout (JSON)", "Подогнанная схема (JSON)"),
    ("classic12 or classic24", "classic12 или classic24"),
    (
        "a reading noise from 0 to 0.05 (a fraction of the field)",
        "шум показаний от 0 до 0.05 (доля модуля поля)",
    ),
];
