//! Russian: the live sensor's serial port (src/live/serial.rs, src/live/device.rs,
//! src/web/serial.rs): why a port cannot be opened, and why it closed.

pub const ENTRIES: &[(&str, &str)] = &[
    (
        "The baud rate must be from 9600 to 2 000 000.",
        "Скорость порта должна быть от 9600 до 2 000 000 бод.",
    ),
    (
        "No serial device was named: start the lab with `--serial PATH --baud N` (or \
         `--serial -` to read standard input), or use the simulated board or a recording.",
        "Последовательный порт не указан: запустите лабораторию с `--serial PATH --baud N` \
         (или `--serial -`, чтобы читать стандартный ввод) либо используйте имитатор платы \
         или запись.",
    ),
    ("standard input", "стандартный ввод"),
    (
        "The serial port's reader stopped.",
        "Чтение последовательного порта остановилось.",
    ),
    (
        "The board was unplugged, or the device hung up.",
        "Плата отключена, или устройство разорвало связь.",
    ),
    ("The input ended.", "Входной поток закончился."),
    (
        "Web Serial needs a secure context: this page came over plain http from another \
         computer. Open it over https or from localhost — or use the simulated board or a \
         recording.",
        "Web Serial работает только в защищённом контексте, а эта страница открыта по http с \
         другого компьютера. Откройте её по https или с localhost — или используйте имитатор \
         платы или запись.",
    ),
    (
        "This browser has no Web Serial (Firefox and Safari do not offer it): connect the \
         board in Chrome, Edge or another Chromium browser — or use the simulated board or a \
         recording.",
        "В этом браузере нет Web Serial (его нет в Firefox и Safari): подключите плату в \
         Chrome, Edge или другом браузере на Chromium — или используйте имитатор платы или \
         запись.",
    ),
    (
        "The browser refused the port picker.",
        "Браузер не открыл выбор порта.",
    ),
    ("No port was chosen.", "Порт не выбран."),
    (
        "The port could not be opened: is another program (an Arduino serial monitor, \
         MotionCal) using it?",
        "Порт не открылся: не занят ли он другой программой (монитором порта Arduino, \
         MotionCal)?",
    ),
    ("The port could not be read.", "Порт не читается."),
    (
        "The port stopped sending.",
        "Порт перестал передавать данные.",
    ),
    ("serial port", "последовательный порт"),
    ("no window", "нет окна браузера"),
];
