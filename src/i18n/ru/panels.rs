//! Russian: what an address or a `set()` call takes, named in its messages.

pub const ENTRIES: &[(&str, &str)] = &[
    // Measured readings in place of the simulated ones (the angles panel's strip).
    (
        "Readings from the survey, station {}",
        "Показания из инклинограммы, точка {}",
    ),
    ("Readings from the live sensor", "Показания живого датчика"),
    (
        "α, θ, φ and ν show the angles the exact method solves from these readings with the \
         believed layout; they follow the data, not the sliders.",
        "α, θ, φ и ν показывают углы, которые точный метод находит по этим показаниям с \
         принятой схемой; они следуют данным, а не ползункам.",
    ),
    ("Back to the simulation", "Вернуться к моделированию"),
    ("1 or 0", "1 или 0"),
    ("en or ru", "en или ru"),
    ("light or dark", "light или dark"),
    (
        "off, or a position from 0 (R0) to 3 (Rb)",
        "off или положение от 0 (R0) до 3 (Rb)",
    ),
    (
        "off, or a step of the tour from 1",
        "off или номер шага экскурсии от 1",
    ),
    ("a latitude from -90 to 90 (°)", "широта от -90 до 90 (°)"),
    (
        "a longitude from -180 to 360 (°)",
        "долгота от -180 до 360 (°)",
    ),
    (
        "an altitude from -1 to 850 (km)",
        "высота от -1 до 850 (км)",
    ),
    ("a date YYYY-MM-DD", "дата ГГГГ-ММ-ДД"),
    ("a length from 1 to 200 (mm)", "длина от 1 до 200 (мм)"),
    (
        "a diameter from 0.1 to 50 (mm)",
        "диаметр от 0.1 до 50 (мм)",
    ),
    ("a 1σ from 0 to 10 (degrees)", "1σ от 0 до 10 (градусов)"),
    (
        "a 1σ from 0 to 0.1 (a scale error)",
        "1σ от 0 до 0.1 (погрешность масштаба)",
    ),
    (
        "a 1σ from 0 to 0.1 (a fraction of the field)",
        "1σ от 0 до 0.1 (доля модуля поля)",
    ),
    (
        "exact, paper, nominal or orthogonal",
        "exact, paper, nominal или orthogonal",
    ),
    (
        "a whole number of trials from 100 to 1000000",
        "целое число испытаний от 100 до 1000000",
    ),
    (
        "a whole number from 0 to 18446744073709551615",
        "целое число от 0 до 18446744073709551615",
    ),
    (
        "lo:hi, inclinations in degrees with 0 ≤ lo ≤ hi ≤ 180",
        "lo:hi, зенитные углы в градусах, 0 ≤ lo ≤ hi ≤ 180",
    ),
    (
        "field, or a dip from -90 to 90 (°)",
        "field или наклонение от -90 до 90 (°)",
    ),
    (
        "readouts, rotations, sweep, map, budget, housing, calibration, survey, live or compare",
        "readouts, rotations, sweep, map, budget, housing, calibration, survey, live или compare",
    ),
    ("alpha, theta or phi", "alpha, theta или phi"),
    (
        "“{}” is not a number: nothing changed",
        "«{}» — не число: ничего не изменено",
    ),
    (
        "{}{} is outside the range: set to {}{}",
        "{}{} вне диапазона: установлено {}{}",
    ),
    (
        "{}{} is the same direction as {}{}",
        "{}{} — то же направление, что {}{}",
    ),
    (
        "a list of one or more of exact, paper, nominal, orthogonal, separated by commas",
        "список через запятую из одного или нескольких: exact, paper, nominal, orthogonal",
    ),
    (
        "alpha, theta, phi, dip or toolface_mag",
        "alpha, theta, phi, dip или toolface_mag",
    ),
    // The singular places and the toolfaces, under the readouts.
    ("A singular place", "Особая точка"),
    (
        "{} The cores drawn in red in the view are the axes that coincide.",
        "{} Сердечники, выделенные в виде красным, — это совпадающие оси.",
    ),
    (
        "Near vertical (θ = {}°) α and φ dissolve: an error of 1 % of |g| in the \
         accelerometers moves α by up to {}° and φ by up to {}°, growing like \
         1 / sin θ as θ goes to 0, while α + φ (the magnetic toolface, {}°) moves by at most \
         {}°. Drillers therefore steer by the magnetic toolface below a few degrees \
         of inclination and by the gravity toolface above.",
        "Вблизи вертикали (θ = {}°) α и φ теряют смысл: погрешность акселерометров в 1 % \
         от |g| сдвигает α до {}°, а φ до {}°, и это растёт как 1 / sin θ при θ, стремящемся к 0, тогда \
         как α + φ (магнитный угол отклонителя, {}°) сдвигается не более чем на {}°. \
         Поэтому при зенитном угле меньше нескольких градусов бурильщики ориентируют \
         отклонитель по магнитному углу, а выше — по гравитационному.",
    ),
    (
        "Near vertical (θ = {}°) α and φ dissolve: an error of 1 % of |g| in the \
         accelerometers can turn α and φ any way at all (a first-order figure of \
         over 180°), while α + φ (the magnetic toolface, {}°) moves by at most {}°. \
         Drillers therefore steer by the magnetic toolface below a few degrees of \
         inclination and by the gravity toolface above.",
        "Вблизи вертикали (θ = {}°) α и φ теряют смысл: погрешность акселерометров в 1 % \
         от |g| может повернуть α и φ как угодно (линейная оценка больше 180°), тогда как \
         α + φ (магнитный угол отклонителя, {}°) сдвигается не более чем на {}°. Поэтому \
         при зенитном угле меньше нескольких градусов бурильщики ориентируют отклонитель \
         по магнитному углу, а выше — по гравитационному.",
    ),
    (
        "Near a magnetic pole (ν = {}°) the horizontal field is only cos ν = {} of \
         the total, about an error of 1 % of |m| or less: such an error can turn α \
         any way at all (a first-order figure of over 180°). At the pole itself \
         there is no azimuth at all.",
        "Вблизи магнитного полюса (ν = {}°) горизонтальная составляющая — лишь cos ν = {} \
         от модуля поля, порядка погрешности в 1 % от |m| или меньше: такая погрешность \
         может повернуть α как угодно (линейная оценка больше 180°). На самом полюсе \
         азимута нет вовсе.",
    ),
    (
        "Vertical (θ = {}°): α and φ are not defined, only their sum α + φ = {}°, \
         the magnetic toolface.",
        "Вертикаль (θ = {}°): α и φ не определены, определена только их сумма \
         α + φ = {}° — магнитный угол отклонителя.",
    ),
    (
        "Near straight up (θ = {}°): here only φ − α stays defined (the tool's x_b seen \
         from below turns the other way); α, φ and α + φ dissolve.",
        "Прибор почти вертикально вверх (θ = {}°): здесь определена только разность φ − α \
         (ось x_b, если смотреть снизу, поворачивается в другую сторону); α, φ и α + φ \
         теряют смысл.",
    ),
    (
        "Near a magnetic pole (ν = {}°) the horizontal field is only cos ν = {} of \
         the total: an error of 1 % of |m| moves α by up to {}°, growing like \
         1 / cos ν. At the pole itself there is no azimuth at all.",
        "Вблизи магнитного полюса (ν = {}°) горизонтальная составляющая — лишь cos ν = {} \
         от модуля поля: погрешность в 1 % от |m| сдвигает α до {}°, и это растёт как \
         1 / cos ν. На самом полюсе азимута нет вовсе.",
    ),
    (
        "At a magnetic pole (ν = {}°): no horizontal field, so no azimuth; θ and \
         φ are still defined.",
        "На магнитном полюсе (ν = {}°): горизонтальной составляющей нет, значит нет и \
         азимута; θ и φ по-прежнему определены.",
    ),
    (
        "Toolface: the driller's conventions",
        "Угол отклонителя: как его определяют бурильщики",
    ),
    (
        "Undefined here: the gravity toolfaces need gravity across the tool (θ not 0 or \
         180°).",
        "Здесь не определён: гравитационному углу отклонителя нужна составляющая силы \
         тяжести поперёк прибора (θ не 0 и не 180°).",
    ),
    (
        "gravity toolface (from the high side to x_b, clockwise looking down-hole)",
        "гравитационный угол отклонителя (от верхней стороны к x_b по часовой стрелке, \
         если смотреть вниз по скважине)",
    ),
    ("= φ = {}°", "= φ = {}°"),
    (
        "welleng sensor_to_survey: atan2(g_y, g_x)",
        "welleng sensor_to_survey: atan2(g_y, g_x)",
    ),
    ("= 180° − φ", "= 180° − φ"),
    (
        "magnetic toolface (from north across the tool to x_b): atan2(−m_y, m_x)",
        "магнитный угол отклонителя (от севера в сечении прибора к x_b): atan2(−m_y, m_x)",
    ),
    (
        "α + φ = {}° (equal at θ = 0)",
        "α + φ = {}° (совпадают при θ = 0)",
    ),
    (
        "Sources and derivations: docs/model.md, 'Toolface conventions'. The paper's φ is \
         the driller's gravity toolface of the x_b axis.",
        "Источники и вывод — в docs/model.md. Визирный угол φ статьи — это гравитационный угол \
         отклонителя оси x_b.",
    ),
];
