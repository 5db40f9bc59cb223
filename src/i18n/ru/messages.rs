//! Russian: messages.

pub const ENTRIES: &[(&str, &str)] = &[
    // Notices about files (src/files.rs, src/panels/export_menu.rs).
    ("file `{}`", "файл `{}`"),
    (
        "not a text file (not UTF-8)",
        "не текстовый файл (не UTF-8)",
    ),
    ("dropped file", "перетащенный файл"),
    (
        "opened as a tour: {} ({} steps)",
        "открыт как экскурсия: {} (шагов: {})",
    ),
    (
        "opened as the layout as built",
        "открыт как схема датчика «как изготовлен»",
    ),
    (
        "opened as the layout as believed",
        "открыт как схема датчика «как считает прибор»",
    ),
    ("the layout as built", "схема «как изготовлен»"),
    ("the layout as believed", "схема «как считает прибор»"),
    ("downloaded as {}", "скачан как {}"),
    ("no working directory: {}", "нет рабочего каталога: {}"),
    ("saved to {}", "сохранён в {}"),
    ("{} — what `{}` prints", "{} — то же, что выводит `{}`"),
    ("export", "экспорт"),
    (
        "the budget is still running",
        "бюджет допусков ещё считается",
    ),
    (
        "run the budget first",
        "сначала запустите расчёт бюджета допусков",
    ),
    // Exports (src/export.rs).
    ("the {} method: {}", "метод «{}»: {}"),
    ("the sweep's grid is empty", "сетка развёртки пуста"),
    ("the map's grid is empty", "сетка карты пуста"),
    (
        "the {} method cannot be used with this layout: {}",
        "метод «{}» нельзя использовать с этой схемой: {}",
    ),
    // Figures (src/figures.rs).
    ("PNG of the view", "PNG трёхмерного вида"),
    ("PNG of the sweep", "PNG развёртки"),
    ("PNG of the map", "PNG карты"),
    ("PNG of the budget", "PNG бюджета допусков"),
    ("PNG of the housing", "PNG корпуса"),
    ("a picture is already being taken", "снимок уже делается"),
    (
        "the figure does not fit in the window: make the window taller",
        "рисунок не помещается в окне: увеличьте высоту окна",
    ),
    (
        "the figure is still being computed: ask again when it is done",
        "рисунок ещё рассчитывается: повторите, когда расчёт закончится",
    ),
    (
        "the view is not on screen: open its panel first",
        "трёхмерного вида нет на экране: сначала откройте его панель",
    ),
    (
        "the sweep is not on screen: open its panel first",
        "развёртки нет на экране: сначала откройте её панель",
    ),
    (
        "the map is not on screen: open its panel first",
        "карты нет на экране: сначала откройте её панель",
    ),
    (
        "the budget is not on screen: open its panel first",
        "бюджета допусков нет на экране: сначала откройте его панель",
    ),
    (
        "the housing is not on screen: open its panel first",
        "корпуса нет на экране: сначала откройте его панель",
    ),
    // The Export and File menus (src/panels/export_menu.rs, src/panels/file_menu.rs).
    ("Export", "Экспорт"),
    ("File", "Файл"),
    (
        "…or drop a layout file onto the window",
        "…или перетащите файл схемы в окно",
    ),
    (
        "Save the layout as built ({})",
        "Сохранить схему «как изготовлен» ({})",
    ),
    (
        "Save the layout as believed ({})",
        "Сохранить схему «как считает прибор» ({})",
    ),
    (
        "what the readings come from: `fluxgate sweep --built`",
        "из неё получаются показания: `fluxgate sweep --built`",
    ),
    (
        "what the algorithm uses: `fluxgate … --layout` (the same as built \
         unless the instrument believes otherwise)",
        "её использует алгоритм: `fluxgate … --layout` (совпадает со схемой «как \
         изготовлен», если прибор не считает иначе)",
    ),
    ("Reset everything…", "Сбросить всё…"),
    (
        "Angles, both layouts, every panel's settings and the camera go back to a first \
         visit's; the saved state is forgotten.",
        "Углы, обе схемы, настройки всех панелей и камера вернутся к первому посещению; \
         сохранённое состояние будет забыто.",
    ),
    ("Reset everything", "Сбросить всё"),
    (
        "Open the layout as built…",
        "Открыть схему «как изготовлен»…",
    ),
    (
        "Open the layout as believed…",
        "Открыть схему «как считает прибор»…",
    ),
    (
        "A JSON layout file, as `fluxgate` reads",
        "Файл схемы в формате JSON, как его читает `fluxgate`",
    ),
    ("file picker", "окно выбора файла"),
    (
        "Drop the file onto the window (a file named *believed* becomes the layout as \
         believed)",
        "Перетащите файл в окно (файл, в имени которого есть *believed*, станет схемой «как \
         считает прибор»)",
    ),
    // The browser's files (src/web/files.rs).
    ("no document", "нет документа (document)"),
    ("not a link", "не ссылка"),
    ("not a canvas", "не холст (canvas)"),
    ("no 2D canvas", "нет 2D-холста"),
    ("not a 2D context", "не 2D-контекст"),
    ("not an input", "не поле ввода (input)"),
    // Presets (src/presets.rs).
    ("Classic orthogonal", "Классическая ортогональная"),
    (
        "Fluxgates along the body axes, no deviations: every method is exact.",
        "Феррозонды вдоль осей связанной системы координат, без отклонений: каждый метод \
         точен.",
    ),
    ("Tilted 30°", "Наклон 30°"),
    (
        "β1 = β2 = 30° as drawn: the orthogonal formulas fail, eq. 7 is exact.",
        "β1 = β2 = 30° по чертежу: ортогональные формулы неверны, ф. 7 точна.",
    ),
    ("Compact 45°", "Компактная 45°"),
    (
        "β1 = β2 = 45°: a smaller housing, noise amplified √1.5/cos 45° = 1.73 times.",
        "β1 = β2 = 45°: корпус меньше, шум усиливается в √1.5/cos 45° = 1.73 раза.",
    ),
    ("Near vertical (θ = 1°)", "Почти вертикально (θ = 1°)"),
    (
        "Azimuth and visir dissolve; only the magnetic toolface α + φ stays well defined.",
        "Азимут и визирный угол теряют определённость; хорошо определён только магнитный \
         угол отклонителя α + φ.",
    ),
    (
        "Near the magnetic pole (ν = 89°)",
        "Вблизи магнитного полюса (ν = 89°)",
    ),
    (
        "Almost no horizontal field: tiny errors in m become large azimuth errors.",
        "Горизонтальной составляющей поля почти нет: малые погрешности m дают большие \
         погрешности азимута.",
    ),
    (
        "As built (realistic deviations)",
        "Как изготовлен (реальные отклонения)",
    ),
    (
        "Tenths of a degree of build error on a 35° layout, known exactly to the instrument.",
        "Десятые доли градуса погрешности изготовления на схеме 35°, точно известные прибору.",
    ),
    ("Believed = drawing", "Прибор считает = чертёж"),
    (
        "Built with those deviations, but the instrument knows only β: what the build costs.",
        "Изготовлен с теми же отклонениями, но прибор знает только β: во что обходятся \
         погрешности изготовления.",
    ),
];
