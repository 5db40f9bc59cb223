//! What the Survey tab's tests share: the example survey's files, the lab with them dropped,
//! and the command an export names run on the files saved beside it.

use std::io::Write as _;
use std::path::Path;
use std::process::{Command, Stdio};

use eframe::egui;
use egui_kittest::Harness;
use fluxgate_lab::FluxgateLab;

use super::fluxgate;

/// The North Sea place the example survey was made at.
pub const PLACE: &str = "#lat=58.4&lon=1.9&date=2026-06-01";

pub fn example(name: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("docs/examples")
        .join(name);
    std::fs::read_to_string(path).unwrap()
}

/// Runs the export's `command` (`fluxgate qc … < survey.csv`) in `dir`, the input fed from
/// `dir`'s file; returns all it gave.
pub fn command_output(command: &str, dir: &Path) -> std::process::Output {
    let (args, input) = command.split_once(" < ").expect("the command reads a file");
    let words: Vec<&str> = args.split_whitespace().collect();
    assert_eq!(words[..2], ["fluxgate", "qc"], "{command}");
    let mut child = Command::new(fluxgate())
        .args(&words[1..])
        .current_dir(dir)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("fluxgate runs");
    let text = std::fs::read(dir.join(input.trim())).unwrap();
    // The CLI may stop reading early (a line too long): a closed pipe is its answer.
    let _ = child.stdin.take().unwrap().write_all(&text);
    child.wait_with_output().unwrap()
}

/// The lab at the survey's place with the example's build as the believed layout, the survey
/// and its profile dropped, run until the survey is read.
pub fn example_lab() -> Harness<'static, FluxgateLab> {
    lab_with_survey(&example("survey.csv"))
}

/// The same with `survey` as the survey file.
pub fn lab_with_survey(survey: &str) -> Harness<'static, FluxgateLab> {
    let mut harness = super::lab_at(PLACE, egui::vec2(1440.0, 900.0));
    super::drop_file(&mut harness, "mwd-built.json", &example("mwd-built.json"));
    super::drop_file(&mut harness, "survey.csv", survey);
    super::drop_file(
        &mut harness,
        "mwd-profile.json",
        &example("mwd-profile.json"),
    );
    read_whole(&mut harness);
    harness
}

/// Runs frames until the survey is read whole (it is read a slice a frame).
pub fn read_whole(harness: &mut Harness<'_, FluxgateLab>) {
    for _ in 0..20 {
        if harness
            .state()
            .panels
            .survey
            .survey()
            .is_some_and(fluxgate_lab::survey::SurveyRead::done)
        {
            break;
        }
        harness.step();
    }
    harness.run();
}

/// The QC table the lab shows, and what `fluxgate qc` prints for the command the QC export
/// names, run on the files the lab saves beside it (the believed layout, and the profile,
/// limits or tolerance files the command names) and the survey file `survey_text`.
pub fn lab_and_cli_tables(app: &FluxgateLab, survey_text: &str) -> (String, String) {
    let read = app.panels.survey.survey().expect("the survey is read");
    assert!(read.done());
    let out = cli_output(app, read.setup.files.iter(), &read.command(), survey_text);
    assert!(
        out.status.success() || out.status.code() == Some(1),
        "{}: {}",
        read.command(),
        String::from_utf8_lossy(&out.stderr)
    );
    (read.qc_table(), String::from_utf8(out.stdout).unwrap())
}

/// What `command` gives run where the lab's believed layout is saved as
/// `layout-believed.json`, with `files` beside it and `survey_text` as `survey.csv`.
pub fn cli_output<'a>(
    app: &FluxgateLab,
    files: impl Iterator<Item = &'a (String, String)>,
    command: &str,
    survey_text: &str,
) -> std::process::Output {
    let dir = std::env::temp_dir().join(format!(
        "fluxgate-survey-{}-{:?}",
        std::process::id(),
        std::thread::current().id()
    ));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("layout-believed.json"),
        fluxgate_lab::files::layout_text(
            &app.state.params,
            fluxgate_lab::files::LayoutTarget::Believed,
        ),
    )
    .unwrap();
    for (name, text) in files {
        std::fs::write(dir.join(name), text).unwrap();
    }
    std::fs::write(dir.join("survey.csv"), survey_text).unwrap();
    let out = command_output(command, &dir);
    let _ = std::fs::remove_dir_all(&dir);
    out
}
