//! Russian: the angles panel, the toolbar, the help, the sliders' names and explanations.

pub const ENTRIES: &[(&str, &str)] = &[
    // The angles panel.
    ("Angles", "Углы"),
    (
        "A three-component fluxgate azimuth sensor with tilted fluxgates \
         (Milovzorov & Yasoveev, 2018). Move an angle; every number is recomputed.",
        "Трёхкомпонентный феррозондовый датчик азимута с наклонными феррозондами \
         (Миловзоров и Ясовеев, 2018). Измените угол — все числа пересчитываются.",
    ),
    ("Reset", "Сброс"),
    (
        "Set {} back to the defaults",
        "Вернуть значения по умолчанию: {}",
    ),
    ("Problems in the {}:", "Ошибки — {}:"),
    (
        "Every other value was applied.",
        "Все остальные значения применены.",
    ),
    ("Could not use the {}:", "Не удалось применить — {}:"),
    ("Nothing was changed.", "Ничего не изменено."),
    ("The {}:", "{}:"),
    ("Dismiss", "Закрыть"),
    ("address", "адрес"),
    ("tour", "экскурсия"),
    (
        "step {} asked, and the tour has {}: its last step shown",
        "запрошен шаг {}, а в экскурсии шагов {}: показан последний",
    ),
    ("saved state", "сохранённое состояние"),
    ("set() call", "вызов set()"),
    (
        "Misprints in the paper (the app uses the corrections)",
        "Опечатки в статье (программа использует исправленные формулы)",
    ),
    ("printed: {}", "напечатано: {}"),
    ("correct: {}", "верно: {}"),
    ("eq. (3), m_y", "ф. (3), m_y"),
    ("eq. (5), α", "ф. (5), α"),
    ("text before eq. (9), λ and ε", "текст перед ф. (9), λ и ε"),
    (
        "λ tilts F_z in the x_b z_b plane, ε in the y_b z_b plane",
        "λ наклоняет F_z в плоскости x_b z_b, ε — в плоскости y_b z_b",
    ),
    (
        "A(x, λ) tilts F_z in the y_b z_b plane, A(y, ε) in the x_b z_b plane",
        "A(x, λ) наклоняет F_z в плоскости y_b z_b, A(y, ε) — в плоскости x_b z_b",
    ),
    ("Renderer: {}", "Отрисовка: {}"),
    ("none", "нет"),
    ("the same as built", "такая же, как изготовлена"),
    (
        "Whether the algorithm knows the layout exactly as built. Switch off to give \
         it a layout of its own: the drawing, or what a calibration found.",
        "Знает ли алгоритм схему датчика в точности такой, какой её изготовили. Выключите, \
         чтобы задать ему свою схему: по чертежу или найденную калибровкой.",
    ),
    ("Copy from as built", "Скопировать из изготовленной"),
    (
        "Set every believed angle, bias and scale to the built one",
        "Приравнять каждый угол, смещение и масштаб прибора изготовленному",
    ),
    ("The drawing", "По чертежу"),
    (
        "Believe β1, β2 only: every deviation zero, every channel ideal",
        "Знать только β1, β2: все отклонения нулевые, все каналы идеальные",
    ),
    // The channels' biases and scales.
    (
        "read: diag(s_g) g + b_g = ({}, {}, {}) (the accelerometers as built)",
        "отсчёт: diag(s_g) g + b_g = ({}, {}, {}) (акселерометры как изготовлены)",
    ),
    (
        "read: F = diag(s) K m + b = ({}, {}, {}) (the channels as built)",
        "отсчёт: F = diag(s) K m + b = ({}, {}, {}) (каналы как изготовлены)",
    ),
    (
        "F′ = (F − b) / s = ({}, {}, {}) (the believed fluxgate channels undone)",
        "F′ = (F − b) / s = ({}, {}, {}) (известные прибору каналы феррозондов устранены)",
    ),
    (
        "g = (read − b_g) / s_g = ({}, {}, {}) (the believed accelerometer channels undone)",
        "g = (отсчёт − b_g) / s_g = ({}, {}, {}) (известные прибору каналы акселерометров \
         устранены)",
    ),
    ("Channel biases and scales", "Смещения и масштабы каналов"),
    (
        "Believed biases and scales",
        "Смещения и масштабы по мнению прибора",
    ),
    (
        "Each reading is scale × component + bias; the instrument takes away the \
         believed bias and scale before recovering the angles.",
        "Каждый отсчёт — масштаб × проекция + смещение; прибор вычитает известное ему \
         смещение и делит на масштаб, прежде чем восстанавливать углы.",
    ),
    ("Ideal channels", "Идеальные каналы"),
    (
        "Every bias 0, every scale 1",
        "Все смещения 0, все масштабы 1",
    ),
    ("bias of F_x", "смещение F_x"),
    ("bias of F_y", "смещение F_y"),
    ("bias of F_z", "смещение F_z"),
    ("scale of F_x", "масштаб F_x"),
    ("scale of F_y", "масштаб F_y"),
    ("scale of F_z", "масштаб F_z"),
    ("bias of g_x", "смещение g_x"),
    ("bias of g_y", "смещение g_y"),
    ("bias of g_z", "смещение g_z"),
    ("scale of g_x", "масштаб g_x"),
    ("scale of g_y", "масштаб g_y"),
    ("scale of g_z", "масштаб g_z"),
    (
        "A channel's scale factor as built: the reading is this times the field's \
         component along the axis, plus the bias (1: ideal).",
        "Масштабный коэффициент канала в изготовленном датчике: отсчёт равен ему, \
         умноженному на проекцию поля на ось, плюс смещение (1 — идеально).",
    ),
    (
        "A channel's bias as built: added to the reading, as a fraction of |M| for a \
         fluxgate, of |G| for an accelerometer (0: ideal).",
        "Смещение канала в изготовленном датчике: прибавляется к отсчёту, в долях |M| для \
         феррозонда и |G| для акселерометра (0 — идеально).",
    ),
    (
        "The bias or scale of this channel that the instrument's algorithm takes away \
         before it recovers the angles (from the data sheet or a calibration).",
        "Смещение или масштаб канала, которые алгоритм прибора устраняет, прежде чем \
         восстанавливать углы (по паспорту или по калибровке).",
    ),
    // The groups.
    ("Orientation of the tool", "Ориентация прибора"),
    ("Geomagnetic field", "Геомагнитное поле"),
    (
        "Fluxgate tilts (as drawn)",
        "Наклоны феррозондов (по чертежу)",
    ),
    ("Build deviations", "Погрешности изготовления"),
    ("The instrument believes…", "Прибор считает…"),
    // The angles' names.
    ("toolface (visir)", "визирный угол"),
    ("magnetic dip", "магнитное наклонение"),
    ("tilt of F_x", "наклон F_x"),
    ("tilt of F_y", "наклон F_y"),
    ("error of β1", "погрешность β1"),
    ("error of β2", "погрешность β2"),
    ("F_x out of plane", "выход F_x из плоскости"),
    ("F_y out of plane", "выход F_y из плоскости"),
    ("F_z tilt about x_b", "наклон F_z вокруг x_b"),
    ("F_z tilt about y_b", "наклон F_z вокруг y_b"),
    ("believed tilt of F_x", "наклон F_x по мнению прибора"),
    ("believed tilt of F_y", "наклон F_y по мнению прибора"),
    ("believed error of β1", "погрешность β1 по мнению прибора"),
    ("believed error of β2", "погрешность β2 по мнению прибора"),
    ("believed δx", "δx по мнению прибора"),
    ("believed δy", "δy по мнению прибора"),
    ("believed λ", "λ по мнению прибора"),
    ("believed ε", "ε по мнению прибора"),
    // What each angle is (the sliders' hover texts).
    (
        "The value of this layout angle that the instrument's algorithm uses (from the \
         drawing or a calibration). The readings come from the sensor as built; every \
         method recovers with the believed layout, so the errors show what the \
         mismatch costs.",
        "Значение этого угла схемы, которым пользуется алгоритм прибора (по чертежу или по \
         калибровке). Показания дают датчик, каким он изготовлен; каждый метод \
         восстанавливает углы по схеме, которую считает верной прибор, — погрешности \
         показывают цену расхождения.",
    ),
    (
        "Magnetic azimuth α: the direction of the tool's axis projected on the \
         horizontal, measured from magnetic north (x0) towards east (y0).",
        "Магнитный азимут α: направление проекции оси прибора на горизонтальную плоскость, \
         отсчитываемое от магнитного севера (x0) к востоку (y0).",
    ),
    (
        "Zenith angle θ (inclination): 0° for a vertical tool pointing down, 90° for a \
         horizontal one. At θ = 0 azimuth and visir are not separately defined.",
        "Зенитный угол θ: 0° у вертикального прибора, направленного вниз, 90° у \
         горизонтального. При θ = 0 азимут и визирный угол по отдельности не определены.",
    ),
    (
        "Visir angle φ (gravity toolface): the roll of the housing about its own axis z_b.",
        "Визирный угол φ (гравитационный угол отклонителя): поворот корпуса вокруг \
         собственной оси z_b.",
    ),
    (
        "Magnetic dip ν: the angle of the geomagnetic field M below the horizontal; 0° at \
         the magnetic equator, ±90° at the magnetic poles (tan ν = |Z| / |H|).",
        "Магнитное наклонение ν: угол вектора геомагнитного поля M под горизонтом; 0° на \
         магнитном экваторе, ±90° на магнитных полюсах (tg ν = |Z| / |H|).",
    ),
    (
        "β1: the intended tilt of fluxgate F_x from x_b towards −z_b, in the x_b z_b \
         plane. Tilting lets a long core fit a narrow housing.",
        "β1: заданный наклон феррозонда F_x от x_b к −z_b в плоскости x_b z_b. Наклон \
         позволяет разместить длинный сердечник в узком корпусе.",
    ),
    (
        "β2: the intended tilt of fluxgate F_y from y_b towards +z_b, in the y_b z_b \
         plane.",
        "β2: заданный наклон феррозонда F_y от y_b к +z_b в плоскости y_b z_b.",
    ),
    (
        "Δβ1: how far the built tilt of F_x differs from β1.",
        "Δβ1: на сколько изготовленный наклон F_x отличается от β1.",
    ),
    (
        "Δβ2: how far the built tilt of F_y differs from β2.",
        "Δβ2: на сколько изготовленный наклон F_y отличается от β2.",
    ),
    (
        "δx: F_x turned out of the x_b z_b plane, about z_b (a build error).",
        "δx: поворот F_x из плоскости x_b z_b вокруг z_b (погрешность изготовления).",
    ),
    (
        "δy: F_y turned out of the y_b z_b plane, about z_b (a build error).",
        "δy: поворот F_y из плоскости y_b z_b вокруг z_b (погрешность изготовления).",
    ),
    (
        "λ: F_z tilted off z_b by a turn about x_b, i.e. in the y_b z_b plane \
         (the matrix A(x, λ); the paper's text says the x_b z_b plane).",
        "λ: наклон F_z от z_b поворотом вокруг x_b, то есть в плоскости y_b z_b \
         (матрица A(x, λ); в тексте статьи сказано — в плоскости x_b z_b).",
    ),
    (
        "ε: F_z tilted off z_b by a turn about y_b, i.e. in the x_b z_b plane \
         (the matrix A(y, ε); the paper's text says the y_b z_b plane).",
        "ε: наклон F_z от z_b поворотом вокруг y_b, то есть в плоскости x_b z_b \
         (матрица A(y, ε); в тексте статьи сказано — в плоскости y_b z_b).",
    ),
    // The toolbar.
    ("Analysis", "Анализ"),
    (
        "Show the angles under the view ([)",
        "Показать углы под видом ([)",
    ),
    (
        "Show the readouts, the sweep or the map under the view (])",
        "Показать показания, развёртку или карту под видом (])",
    ),
    (
        "Show or hide the angles panel ([)",
        "Показать или скрыть панель углов ([)",
    ),
    (
        "Show or hide the analysis panel: readouts, sweep, map (])",
        "Показать или скрыть панель анализа: показания, развёртка, карта (])",
    ),
    ("Presets", "Примеры"),
    ("Tour", "Экскурсия"),
    (
        "A guided tour of the sensor and the lab, step by step: each step sets the lab; \
         closing the tour brings your angles and settings back",
        "Пошаговая экскурсия по датчику и лаборатории: каждый шаг устанавливает лабораторию; \
         когда экскурсия закрыта, ваши углы и настройки возвращаются",
    ),
    ("Lecture", "Лекция"),
    (
        "Lecture mode: larger text, thicker lines, less on screen (L)",
        "Режим лекции: крупнее текст, толще линии, меньше на экране (L)",
    ),
    ("Light theme", "Светлая тема"),
    ("Dark theme", "Тёмная тема"),
    (
        "Switch between the dark and the light theme (T)",
        "Переключить тёмную и светлую тему (T)",
    ),
    ("Speak", "Озвучивать"),
    (
        "Read the focused control aloud as you move with Tab (the browser's speech)",
        "Читать вслух элемент в фокусе при переходе клавишей Tab (речь браузера)",
    ),
    (
        "Switch the language of the whole lab (English / Russian)",
        "Переключить язык всей лаборатории (английский / русский)",
    ),
    ("Keyboard shortcuts and help (?)", "Клавиши и справка (?)"),
    // The help.
    ("Keyboard and help", "Клавиатура и справка"),
    ("move between controls", "переход между элементами"),
    (
        "nudge the focused slider by its step",
        "сдвинуть ползунок в фокусе на один шаг",
    ),
    ("nudge it by ten steps", "сдвинуть его на десять шагов"),
    (
        "show or hide the angles panel",
        "показать или скрыть панель углов",
    ),
    (
        "show or hide the analysis panel",
        "показать или скрыть панель анализа",
    ),
    ("view along the tool axis z_b", "вид вдоль оси прибора z_b"),
    ("view the tool from the side", "вид на прибор сбоку"),
    ("view from above", "вид сверху"),
    ("reset the view", "сбросить вид"),
    (
        "lecture mode on or off",
        "включить или выключить режим лекции",
    ),
    ("light or dark theme", "светлая или тёмная тема"),
    (
        "this help, open or closed",
        "открыть или закрыть эту справку",
    ),
    (
        "In the 3D view: drag (one finger) to orbit, wheel or pinch (two fingers) to \
         zoom, double-click to reset.",
        "В трёхмерном виде: перетаскивание (одним пальцем) вращает, колесо или щипок (двумя \
         пальцами) масштабирует, двойной щелчок сбрасывает.",
    ),
    ("Close", "Закрыть"),
    (
        "Drop a layout file (JSON, as `fluxgate` reads):\nit becomes the layout as built —\n\
         or, if its name says \"believed\", the layout as believed.",
        "Перетащите файл схемы (JSON, как читает `fluxgate`):\nон станет изготовленной схемой —\n\
         а если в имени есть «believed», схемой, которую считает верной прибор.",
    ),
];
