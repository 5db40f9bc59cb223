//! Russian: the Live tab (a live sensor: the simulated board, a serial port, a replay).

pub const ENTRIES: &[(&str, &str)] = &[
    ("Live", "Датчик"),
    (
        "A sensor board's stream as the lab's readings: the recovered angles drive the \
         sliders (greyed) and the 3D view. Raw: and Uni: lines carry specific force (a \
         board at rest reads +1 g upward), so the gravity reading is g = −a; the board's \
         x, y, z are x_b, y_b, z_b and its magnetometer's axes the fluxgates F_x, F_y, F_z.",
        "Поток показаний платы датчиков вместо моделируемых: восстановленные углы двигают \
         ползунки (серые) и 3D-вид. Строки `Raw:` и `Uni:` несут кажущееся ускорение (плата в \
         покое показывает +1 g вверх), поэтому показание гравитации g = −a; оси платы x, y, z \
         — это x_b, y_b, z_b, а оси её магнитометра — феррозонды F_x, F_y, F_z.",
    ),
    ("Off", "Выкл."),
    ("Simulated board", "Моделируемая плата"),
    ("simulated board", "моделируемая плата"),
    ("Connect a sensor…", "Подключить датчик…"),
    ("Replay a recording…", "Воспроизвести запись…"),
    (
        "Drop a recording (.csv with a t_ms column, as Record saves it) onto the window",
        "Перетащите запись (.csv со столбцом t_ms, как её сохраняет «Записать») в окно",
    ),
    ("baud", "бод"),
    ("format", "формат"),
    (
        "detect from the first lines",
        "определить по первым строкам",
    ),
    ("detecting…", "определяется…"),
    ("rate (Hz)", "частота (Гц)"),
    ("noise", "шум"),
    ("still", "неподвижно"),
    ("tumble", "вращение"),
    (
        "held at the orientation the sliders had when it started",
        "в ориентации, которую задавали ползунки при запуске",
    ),
    ("as fast as frames allow", "так быстро, как позволяют кадры"),
    ("paused", "пауза"),
    ("the stream ended", "поток закончился"),
    ("Disconnected: {}", "Отключено: {}"),
    ("Reconnect", "Подключить снова"),
    ("{}: lines read as {}", "{}: строки читаются как {}"),
    (
        "lines {} · parsed {} · malformed {} · dropped {} · {} Hz",
        "строк {} · прочитано {} · с ошибкой {} · отброшено {} · {} Гц",
    ),
    ("smoothing (readings)", "сглаживание (показаний)"),
    ("btotal {} nT", "btotal {} нТл"),
    ("dip {}°", "наклонение {}°"),
    (
        "Measured − the place's reference (WMM2025, normal gravity); limits 2.5 mg, 300 nT, 0.45°",
        "Измеренное − опорное для места (WMM2025, нормальная сила тяжести); пределы 2,5 mg, \
         300 нТл, 0,45°",
    ),
    ("Record", "Записать"),
    ("recording: {} rows", "запись: {} строк"),
    ("Stop and save", "Остановить и сохранить"),
    (
        "the format is not known yet: record once it is",
        "формат ещё не определён: запишите, когда он станет известен",
    ),
    ("Capture", "Снять положение"),
    ("when still", "когда неподвижна"),
    (
        "stillness {} (still below {})",
        "подвижность {} (неподвижна ниже {})",
    ),
    (
        "The rms over the six channels of their standard deviation over the last second, \
         a fraction of |G| and |M|",
        "Среднеквадратичное по шести каналам их стандартного отклонения за последнюю \
         секунду, в долях |G| и |M|",
    ),
    (
        "stations: {}; {} % of the sphere's directions are more than 30° from every station",
        "положений: {}; {} % направлений сферы дальше 30° от каждого положения",
    ),
    ("To the Calibration tab", "На вкладку «Калибровка»"),
    ("live stations", "положения с датчика"),
    ("Forget the stations", "Забыть положения"),
    (
        "The stations captured are kept while no source is on: the next source continues them",
        "Снятые положения хранятся, пока источник выключен: следующий источник продолжит их",
    ),
    (
        "a field calibration needs stations in many directions",
        "полевой калибровке нужны положения во многих направлениях",
    ),
    ("time (s)", "время (с)"),
    ("angle (°)", "угол (°)"),
    ("|B| (nT)", "|B| (нТл)"),
    (
        "every state is kept: Reconnect on the Live tab",
        "всё состояние сохранено: «Подключить снова» на вкладке «Датчик»",
    ),
    (
        "opened as a recording to replay on the Live tab",
        "открыт как запись для воспроизведения на вкладке «Датчик»",
    ),
    ("off, sim or serial", "`off`, `sim` или `serial`"),
    (
        "a baud rate: 9600, 19200, 38400, 57600, 115200, 230400, 460800, \
                         921600 or 2000000",
        "скорость в бодах: 9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600 или \
         2000000",
    ),
    (
        "a rate from 1 to 2000 (lines per second)",
        "частота от 1 до 2000 (строк в секунду)",
    ),
    (
        "a noise from 0 to 0.05 (of |G| and |M|)",
        "шум от 0 до 0,05 (от |G| и |M|)",
    ),
    ("still or tumble", "`still` или `tumble`"),
    (
        "a window of 1 to 1000 readings",
        "окно от 1 до 1000 показаний",
    ),
];
