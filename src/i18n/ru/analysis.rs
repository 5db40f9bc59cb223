//! Russian: analysis.

pub const ENTRIES: &[(&str, &str)] = &[
    // The analyses' tabs (crate::analysis::Analysis::title).
    ("Readouts", "Показания"),
    ("Rotations", "Повороты"),
    ("Sweep", "Развёртка"),
    ("Map", "Карта"),
    ("Budget", "Бюджет"),
    ("Housing", "Корпус"),
    // The recovery methods' names (Method::name), as the panels show them.
    ("exact", "точный"),
    ("paper", "уточнённый (ф. 10)"),
    ("nominal", "номинальный"),
    ("orthogonal", "ортогональный"),
    // The sweep.
    ("true α (°)", "истинный α (°)"),
    ("true θ (°)", "истинный θ (°)"),
    ("trials", "испытаний"),
    ("true φ (°)", "истинный φ (°)"),
    ("Error of", "Погрешность"),
    ("against", "в зависимости от"),
    ("Show", "Показать"),
    (
        "The orthogonal method ignores the tilt: on a tilted layout its error (tens of degrees) \
         sets the plot's scale and flattens the others",
        "Ортогональный метод не учитывает наклон: на наклонной схеме его погрешность (десятки \
         градусов) задаёт масштаб графика и прижимает остальные кривые к нулю",
    ),
    (
        "Draw this method's curve; the plot is scaled to the curves drawn",
        "Рисовать кривую этого метода; масштаб графика — по нарисованным кривым",
    ),
    (
        "CSV: every angle's error, {} method",
        "CSV: погрешность каждого угла, метод «{}»",
    ),
    ("{} error (°)", "погрешность {} (°)"),
    ("{}: worst {}, rms {}", "{}: наихудшая {}, СКО {}"),
    ("{}: undefined", "{}: не определена"),
    (
        "Error = recovered − true. Gaps: the angle is undefined there (vertical, pole). \
         Readings from the layout as built; each method recovers with the believed one.",
        "Погрешность = восстановленное − истинное. Разрывы: там угол не определён \
         (вертикаль, магнитный полюс). Показания — от схемы как изготовлена; каждый метод \
         восстанавливает по схеме, как считает прибор.",
    ),
    // The map.
    ("|α error| of", "|погрешность α|, метод"),
    ("log scale", "логарифмическая шкала"),
    (
        "α {}°, θ {}°: α error {}°",
        "α {}°, θ {}°: погрешность α {}°",
    ),
    (
        "α {}°, θ {}°: α undefined here",
        "α {}°, θ {}°: здесь α не определён",
    ),
    (
        "Hover the map for a cell's value.",
        "Наведите указатель на карту, чтобы увидеть значение ячейки.",
    ),
    (
        "CSV: every angle's error on the 1° grid, {} method",
        "CSV: погрешность каждого угла на сетке 1°, метод «{}»",
    ),
    (
        "1° cells at the current φ and ν: worst |α error| {}, rms {}, {} undefined cells \
         (hatched)",
        "Ячейки 1° при текущих φ и ν: наихудшая |погрешность α| {}, СКО {}, ячеек, где α не \
         определён (заштрихованы): {}",
    ),
    (
        "Refining… ({}° cells shown)",
        "Уточнение… (показаны ячейки {}°)",
    ),
    ("{}° |α error|", "{}° |погрешность α|"),
    ("{}° |α error| (log)", "{}° |погрешность α| (лог.)"),
    // The tolerance budget.
    (
        "Set the tolerance and press Run.",
        "Задайте допуски и нажмите «Запустить».",
    ),
    (
        "Summary of {} trials, degrees",
        "Итоги {} испытаний, градусы",
    ),
    ("samples", "испытаний"),
    ("mean", "среднее"),
    ("std", "ст. откл."),
    ("rms", "СКО"),
    ("max |e|", "макс. |e|"),
    ("linear rms", "СКО (лин.)"),
    (
        "CSV: the summary (fluxgate budget)",
        "CSV: итоги (fluxgate budget)",
    ),
    ("CSV: the contributions", "CSV: вклады"),
    (
        "CSV: every trial's errors",
        "CSV: погрешности каждого испытания",
    ),
    ("The tolerance file (JSON)", "Файл допусков (JSON)"),
    (
        "Which term dominates (each alone, same seed), degrees",
        "Какой источник погрешности преобладает (каждый отдельно, то же начальное значение), \
         градусы",
    ),
    ("term", "источник"),
    ("rms α", "СКО α"),
    ("rms θ", "СКО θ"),
    ("linear rms α", "СКО α (лин.)"),
    (
        "The rms of the linearised (first-order) figure, beside the Monte Carlo's",
        "СКО по линеаризованной (первого порядка) оценке, рядом с оценкой Монте-Карло",
    ),
    ("1σ of each term:", "1σ каждого источника:"),
    ("MWD-grade", "Уровень MWD"),
    (
        "ISCWSA MWD magnitudes (see docs/cli.md)",
        "Величины ISCWSA для MWD (см. docs/cli.md)",
    ),
    ("Zero", "Обнулить"),
    ("degrees", "градусы"),
    ("fraction of |G| per channel", "доля |G| на канал"),
    (
        "scale error (a pure number)",
        "погрешность масштаба (безразмерная)",
    ),
    ("fraction of |M|", "доля |M|"),
    ("fraction of |G|", "доля |G|"),
    ("fraction of |M| per channel", "доля |M| на канал"),
    ("seed", "зерно ГСЧ"),
    ("noise of g", "шум g"),
    ("noise of m", "шум m"),
    (
        "1σ in {}; the address key tol_{}",
        "1σ в единицах: {}; ключ адреса tol_{}",
    ),
    ("θ from", "θ от"),
    ("to", "до"),
    ("dip ν of the field", "наклонение ν поля"),
    ("Run", "Запустить"),
    ("trials: {} of {}", "испытания: {} из {}"),
    (
        "each term alone: {} of {} ({})",
        "каждый источник отдельно: {} из {} ({})",
    ),
    ("about {} s left", "осталось около {} с"),
    ("about {} min left", "осталось около {} мин"),
    (
        "inputs changed since this run",
        "входные данные изменились после этого запуска",
    ),
    (
        "{}: undefined in every trial",
        "{}: не определён ни в одном испытании",
    ),
    ("{}: p95 {}, max {}", "{}: p95 {}, макс. {}"),
    (
        "the number of samples must be 1 to {}, got {}",
        "число испытаний должно быть от 1 до {}, задано {}",
    ),
    (
        "the θ range must satisfy 0 ≤ A ≤ B ≤ 180 (degrees), got {}:{}",
        "диапазон θ должен удовлетворять 0 ≤ A ≤ B ≤ 180 (градусы), задано {}:{}",
    ),
    (
        "the dip must be a finite angle within ±90 degrees, got {}",
        "наклонение должно быть конечным углом в пределах ±90 градусов, задано {}",
    ),
    // The housing.
    ("bore (mm)", "внутр. диаметр (мм)"),
    ("bore diameter", "внутренний диаметр корпуса"),
    ("tilt β1 = β2 (°)", "наклон β1 = β2 (°)"),
    ("p95 azimuth error", "p95 погрешности азимута"),
    ("current β1 = {}°", "текущий β1 = {}°"),
    (
        "Error: the Budget tab's tolerance and method, {} trials per tilt, deviations as \
         believed. Line: the current β1.",
        "Погрешность: допуски и метод вкладки «Бюджет», {} испытаний на каждый наклон, \
         отклонения — как считает прибор. Линия: текущий β1.",
    ),
    (
        "CSV: bore, axial extent, noise gain and p95 azimuth error against β (fluxgate housing)",
        "CSV: внутренний диаметр, осевой размер, усиление шума и p95 погрешности азимута в \
         зависимости от β (fluxgate housing)",
    ),
    ("core length L", "длина сердечника L"),
    ("diameter d", "диаметр d"),
    (" mm", " мм"),
    (
        "Cross-section at β1 = {}°, β2 = {}°: bore {} mm (flat cores need {} mm)",
        "Сечение при β1 = {}°, β2 = {}°: внутренний диаметр {} мм (ненаклонённым сердечникам \
         нужно {} мм)",
    ),
    (
        "the core length must be a positive number of millimetres up to 1000, got {}",
        "длина сердечника должна быть положительным числом миллиметров, не больше 1000, задано {}",
    ),
    (
        "the core diameter must be a positive number of millimetres up to 1000, got {}",
        "диаметр сердечника должен быть положительным числом миллиметров, не больше 1000, задано {}",
    ),
    (
        "the core diameter ({} mm) is larger than its length ({} mm): a fluxgate \
         core is a rod, d ≤ L",
        "диаметр сердечника ({} мм) больше его длины ({} мм): сердечник феррозонда — \
         стержень, d ≤ L",
    ),
    (
        "the tilt must be a finite angle with |β| < 90 degrees (at 90° the core lies along the \
         housing axis and senses no cross-axis field), got {}",
        "наклон должен быть конечным углом с |β| < 90 градусов (при 90° сердечник лежит вдоль \
         оси корпуса и не чувствует поперечного поля), задано {}",
    ),
    // The 3D view.
    ("View:", "Вид:"),
    ("Along z_b", "Вдоль z_b"),
    ("Look down the tool's axis", "Смотреть вдоль оси прибора"),
    ("Side", "Сбоку"),
    (
        "Look at the tool from the side, horizontally",
        "Смотреть на прибор сбоку, горизонтально",
    ),
    ("Above", "Сверху"),
    ("Look straight down", "Смотреть сверху вниз"),
    ("Reset view", "Сбросить вид"),
    (
        "The default view (or double-click the view)",
        "Вид по умолчанию (или двойной щелчок по виду)",
    ),
    (
        "Save the 3D view as a PNG picture",
        "Сохранить 3D-вид как картинку PNG",
    ),
    (
        "drag: rotate · wheel/pinch: zoom · double-click: reset",
        "перетаскивание: поворот · колесо/щипок: масштаб · двойной щелчок: сброс",
    ),
    (
        "No GPU renderer: the 3D view needs wgpu (WebGPU, WebGL2, Vulkan, Metal or DX12).",
        "Нет отрисовки на GPU: для 3D-вида нужен wgpu (WebGPU, WebGL2, Vulkan, Metal или DX12).",
    ),
];
