//! Russian: the live recording's export (src/export/recording.rs), the scripts' `live_record`
//! (src/web/handle.rs), the replay's Open… button and the strip chart's axes
//! (src/panels/live.rs, src/panels/live/chart.rs).

pub const ENTRIES: &[(&str, &str)] = &[
    (
        "no live source is on: start one on the Live tab, then Record",
        "живой источник не включён: включите его на вкладке «Датчик», затем «Записать»",
    ),
    (
        "nothing is being recorded: press Record on the Live tab",
        "запись не идёт: нажмите «Записать» на вкладке «Датчик»",
    ),
    ("the recording has no rows yet", "в записи ещё нет строк"),
    (
        "{} rows: {}, its profile {} — what `{}` reads",
        "строк: {}; {}, её профиль {} — их читает `{}`",
    ),
    (
        "a live source on (live=sim or live=serial) to record",
        "включённый живой источник (live=sim или live=serial), чтобы записывать",
    ),
    (
        "1 to record, 0 to stop without saving",
        "1 — записывать, 0 — остановить без сохранения",
    ),
    ("Open…", "Открыть…"),
    ("position", "положение"),
    (
        "A recording (.csv with a t_ms column, as Record saves it)",
        "Запись (.csv со столбцом t_ms, как её сохраняет «Записать»)",
    ),
    (
        "not a recording: its first column is not t_ms (as Record saves it)",
        "это не запись: её первый столбец не t_ms (как сохраняет «Записать»)",
    ),
];
