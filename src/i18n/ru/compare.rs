//! Russian: the Compare tab, the candidates and the review report.

pub const ENTRIES: &[(&str, &str)] = &[
    // The report's own labels, the same in both (`SAME_IN_BOTH`): entries, so that asking
    // for them in Russian finds them.
    ("p95 |Δα|", "p95 |Δα|"),
    ("p95 |Δθ|", "p95 |Δθ|"),
    ("p95 |Δα| (°)", "p95 |Δα| (°)"),
    ("p95 |Δθ| (°)", "p95 |Δθ| (°)"),
    ("Compare", "Сравнение"),
    ("Pin as candidate", "Закрепить как вариант"),
    (
        "keeps the current drawing (the layout the Budget tab runs, channel terms and all) and \
         the Budget tab's tolerance under this name",
        "сохраняет текущую схему (ту, что считает вкладка «Бюджет», с параметрами каналов) и \
         допуски вкладки «Бюджет» под этим именем",
    ),
    (
        "keeps the current drawing and this tolerance under the next free name, for the \
         Compare tab",
        "сохраняет текущую схему и эти допуски под следующим свободным именем, для вкладки \
         «Сравнение»",
    ),
    (
        "pinned as {}: see the Compare tab",
        "закреплено как {}: см. вкладку «Сравнение»",
    ),
    ("{} of {} candidates", "вариантов: {} из {}"),
    (
        "at most 8 candidates: remove one first",
        "не более 8 вариантов: сначала удалите один",
    ),
    (
        "another candidate is named `{}`: give this one its own",
        "вариант с именем `{}` уже есть: дайте этому своё имя",
    ),
    ("a candidate needs a name", "у варианта должно быть имя"),
    (
        "a name of at most 40 characters, without `=` or control characters",
        "имя не длиннее 40 знаков, без `=` и управляющих символов",
    ),
    (
        "off, or a positive number (a maximum)",
        "off или положительное число (максимум)",
    ),
    ("a candidate's name", "имя варианта"),
    (
        "a name, with fewer than 8 candidates pinned",
        "имя, когда закреплено меньше 8 вариантов",
    ),
    (
        "a name no other candidate has, without `=`",
        "имя, которого нет у других вариантов, без `=`",
    ),
    (
        "candidates numbered in order from 1",
        "варианты по порядку номеров с 1",
    ),
    (
        "NAME~LAYOUT~TOLERANCE: a name, the layout's 20 values and the 22 1σ, comma-separated",
        "ИМЯ~СХЕМА~ДОПУСКИ: имя, 20 значений схемы и 22 значения 1σ через запятую",
    ),
    (
        "Pin the current drawing and the Budget tab's tolerance as a candidate, change the \
         layout, pin again: the candidates are compared here.",
        "Закрепите текущую схему и допуски вкладки «Бюджет» как вариант, измените схему, \
         закрепите снова: варианты сравниваются здесь.",
    ),
    ("name", "имя"),
    ("Re-open", "Открыть"),
    (
        "makes it the current drawing and its tolerance the Budget tab's",
        "делает его текущей схемой, а его допуски — допусками вкладки «Бюджет»",
    ),
    ("Remove", "Удалить"),
    (
        "each with the Budget tab's {} method, {} trials, seed {}, θ {}–{}°, dip {}° and the \
         Housing tab's core {} × {} mm",
        "каждый — с методом вкладки «Бюджет» ({}), {} испытаний, зерно {}, θ {}–{}°, \
         наклонение {}° и сердечником вкладки «Корпус» {} × {} мм",
    ),
    (
        "Requirements (each a maximum)",
        "Требования (каждое — максимум)",
    ),
    (
        "the candidates' budgets: trials {} of {}",
        "бюджеты вариантов: испытаний {} из {}",
    ),
    (
        "Review report (HTML, JSON and the candidates' files)",
        "Отчёт для рассмотрения (HTML, JSON и файлы вариантов)",
    ),
    ("candidate", "вариант"),
    ("candidate `{}`: {}", "вариант `{}`: {}"),
    ("rms Δα", "ско Δα"),
    ("max |Δα|", "макс. |Δα|"),
    ("bore", "диаметр корпуса"),
    ("axial extent", "осевая длина"),
    ("noise gain", "усиление шума"),
    ("condition of K", "обусловленность K"),
    ("the best of the row", "лучшее в строке"),
    (
        "{} marks the best of each row (the least)",
        "{} отмечает лучшее (наименьшее) в каждой строке",
    ),
    (
        "No requirement set: tick one above.",
        "Требования не заданы: отметьте их выше.",
    ),
    ("requirement", "требование"),
    (
        "the candidates' budgets are still running",
        "бюджеты вариантов ещё считаются",
    ),
    (
        "pin a candidate first (the Compare tab)",
        "сначала закрепите вариант (вкладка «Сравнение»)",
    ),
    (
        "{} — what `{}` prints on the {} files saved beside it; the JSON is what `{}` prints",
        "{} — то, что печатает `{}` для {} файлов, сохранённых рядом; JSON — то, что печатает `{}`",
    ),
];
