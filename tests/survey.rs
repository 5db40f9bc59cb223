//! The Survey tab under egui_kittest: the example survey dropped with its profile is checked
//! as `fluxgate qc` checks it (the same counts, the same QC table byte for byte); selecting a
//! station makes its readings the lab's; bad files are refused or read row by row with the
//! row named, the lab keeping its state; a big file is read a slice a frame with progress.
#![cfg(not(target_arch = "wasm32"))] // renders natively (tests/support)

use std::fmt::Write as _;

use eframe::egui::{self, accesskit::Role};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use fluxgate_lab::FluxgateLab;
use fluxgate_lab::analysis::Analysis;
use fluxgate_lab::state::measured::MeasuredSource;

mod support;

use support::survey::{example, example_lab, lab_and_cli_tables};

#[test]
fn the_example_survey_is_checked_as_fluxgate_qc_checks_it() {
    let harness = example_lab();
    let app = harness.state();
    assert_eq!(app.state.analysis.shown, Analysis::Survey);
    let read = app.panels.survey.survey().expect("the survey is read");
    assert!(read.done());
    assert_eq!(read.rows.len(), 30);
    // What the CLI prints, run on the files the lab exports (the believed layout, the
    // profile) and the survey file.
    let command = read.command();
    assert!(
        command.starts_with(
            "fluxgate qc --layout layout-believed.json --profile survey-profile.json \
             --place 58.4,1.9,0,2026-06-01"
        ),
        "{command}"
    );
    let (lab, cli) = lab_and_cli_tables(app, &example("survey.csv"));
    assert_eq!(lab, cli, "the lab's QC table is the CLI's, byte for byte");
    let count = |status: &str| {
        cli.lines()
            .skip(1)
            .filter(|l| l.split(',').nth(14) == Some(status))
            .count()
    };
    let c = read.counts;
    assert_eq!(
        (c.pass, c.fail, c.undefined),
        (count("pass"), count("fail"), count("undefined"))
    );
    // The README's claim: the calibrated tool fails exactly stations 18-20.
    assert_eq!((c.pass, c.fail, c.undefined), (27, 3, 0));
    let texts = support::painted::texts(&harness);
    let said = "survey.csv: 30 stations — 27 pass, 3 fail, 0 undefined";
    assert!(texts.iter().any(|t| t.text == said), "{said}");
    assert!(!texts.iter().any(|t| t.text.contains("NaN")));
}

#[test]
fn selecting_a_station_shows_its_readings_and_solved_angles() {
    let mut harness = example_lab();
    // The table is under the three plots: scrolled into view as a person would.
    harness
        .get_by_role_and_label(Role::Button, "4")
        .scroll_to_me();
    harness.run();
    harness.get_by_role_and_label(Role::Button, "4").click();
    harness.run();
    let app = harness.state();
    let measured = app.state.measured.expect("a station is shown");
    assert_eq!(measured.source, MeasuredSource::Survey { station: 3 });
    assert_eq!(app.panels.survey.selected, Some(3));
    let read = app.panels.survey.survey().unwrap();
    let qc = read.station(3).unwrap().unwrap();
    let p = app.state.params;
    let a = qc.angles;
    assert!((p.alpha - a.azimuth.unwrap().full_turn_degrees()).abs() < 1e-9);
    assert!((p.theta - a.zenith.unwrap().degrees()).abs() < 1e-9);
    assert!((p.phi - a.visir.unwrap().full_turn_degrees()).abs() < 1e-9);
    let texts: Vec<String> = support::painted::texts(&harness)
        .into_iter()
        .map(|t| t.text)
        .collect();
    assert!(
        texts
            .iter()
            .any(|t| t == "Readings from the survey, station 4"),
        "{texts:?}"
    );
}

#[test]
fn bad_survey_files_are_refused_or_read_row_by_row_the_lab_keeping_its_state() {
    let mut harness = support::lab_at("#alpha=12&theta=34", egui::vec2(1440.0, 900.0));
    let before = harness.state().state.params;
    let said = |harness: &Harness<'_, FluxgateLab>, wanted: &str| {
        support::painted::texts(harness)
            .iter()
            .any(|t| t.text.contains(wanted))
    };
    support::drop_file(&mut harness, "numbers.csv", "0,0,1,0.3,0,0.95\n");
    assert!(said(&harness, "line 1 is numbers, not a header"));
    support::drop_file(&mut harness, "short.csv", "gx,gy,gz,Fx,Fy\n0,0,1,0,0\n");
    // Not a stations file (no Fz): a survey, whose profile's column is missing.
    assert!(
        said(
            &harness,
            "the profile's column `Fz` (Fz) is not in the header"
        ),
        "{:?}",
        support::painted::texts(&harness)
            .iter()
            .map(|t| &t.text)
            .collect::<Vec<_>>()
    );
    support::drop_file(
        &mut harness,
        "text.csv",
        "depth,gx,gy,gz,Fx,Fy,Fz\n1,0,0,0,0.3,0,0.95\n2,0,0,one,0.3,0,0.95\n",
    );
    let read = harness.state().panels.survey.survey().expect("read");
    assert_eq!(read.rows.len(), 2);
    // A row of numbers the model cannot solve (no gravity): undefined, the model's words.
    assert!(said(&harness, "the accelerometer readings are all zero"));
    assert_eq!(
        read.rows[1].readings.as_ref().unwrap_err().to_string(),
        "line 3, column gz: \"one\" is not a number"
    );
    assert!(said(&harness, "line 3, column gz: \"one\" is not a number"));
    // In Russian the table says why in Russian, the line, column and field kept; selecting the
    // row is refused in Russian too; the export (the CLI's table) stays in the CLI's words.
    harness.state_mut().state.appearance.lang = Some(fluxgate_lab::i18n::Lang::Ru);
    harness.run_steps(2);
    assert!(said(&harness, "строка 3, столбец gz: «one» — не число"));
    assert!(said(&harness, "все показания акселерометров равны нулю"));
    assert!(!said(&harness, "is not a number") && !said(&harness, "accelerometer"));
    // The last row, at the bottom of the table (under where the horizontal scroll bar floats),
    // takes the click.
    harness
        .get_by_role_and_label(Role::Button, "2")
        .scroll_to_me();
    harness.run();
    harness.get_by_role_and_label(Role::Button, "2").click();
    harness.run_steps(2);
    {
        let notices = harness.state().notices();
        let refused = notices
            .iter()
            .find(|n| n.source.english() == "survey")
            .unwrap_or_else(|| panic!("the click on the bad row is refused: {notices:?}"));
        assert_eq!(
            refused.lines_in(fluxgate_lab::i18n::Lang::Ru),
            ["строка 3, столбец gz: «one» — не число"]
        );
        assert_eq!(
            refused.lines_in(fluxgate_lab::i18n::Lang::En),
            ["line 3, column gz: \"one\" is not a number"]
        );
    }
    let read = harness.state().panels.survey.survey().expect("read");
    assert!(
        read.qc_table()
            .contains("line 3, column gz: \"\"one\"\" is not a number")
    );
    harness.state_mut().state.appearance.lang = Some(fluxgate_lab::i18n::Lang::En);
    harness.run_steps(2);
    assert_eq!(
        harness.state().state.params,
        before,
        "the lab keeps its state"
    );
    // A bad profile file is refused with the key named.
    support::drop_file(
        &mut harness,
        "bad-profile.json",
        r#"{"gravity": {"columns": ["a","b","c"], "unit": "furlong"}, "field": {"columns": ["d","e","f"]}}"#,
    );
    let notices = harness.state().notices();
    let refused = notices
        .iter()
        .any(|n| format!("{n:?}").contains("gravity.unit"));
    assert!(refused, "{notices:?}");
}

#[test]
fn a_big_survey_is_read_a_slice_a_frame_with_progress() {
    let mut text = String::from("station,gx,gy,gz,Fx,Fy,Fz\n");
    for i in 0..1_000_000 {
        writeln!(text, "{i},0.1,0.2,0.97,0.3,0.1,0.95").unwrap();
    }
    // With the Survey tab shown, a `.csv` with the stations file's columns is a survey too.
    let mut harness = support::lab_at("#analysis=survey", egui::vec2(1440.0, 900.0));
    support::drop_file(&mut harness, "big.csv", &text);
    let mut last = 0;
    // What a frame reads is counted, not timed (a debug build on a loaded machine is slow; the
    // frame time is the browser's to measure): more rows each frame, never the whole file.
    for _ in 0..3 {
        harness.step();
        let rows = harness.state().panels.survey.survey().unwrap().rows.len();
        assert!(rows > last, "each frame reads more rows");
        assert!(rows < 1_000_000, "a slice, not the whole file, a frame");
        last = rows;
    }
    let texts = support::painted::texts(&harness);
    assert!(
        texts
            .iter()
            .any(|t| t.text.starts_with("reading and checking: ")),
        "progress is shown"
    );
}

#[test]
fn calibrate_from_these_stations_hands_them_to_the_calibration_tab() {
    let mut harness = example_lab();
    harness
        .get_by_role_and_label(Role::Button, "Calibrate from these stations")
        .click();
    harness.run();
    let app = harness.state();
    assert_eq!(app.state.analysis.shown, Analysis::Calibration);
    assert!(app.state.calibration.field, "the field mode");
    let file = app.panels.calibration.file.as_ref().expect("handed over");
    assert!(app.panels.calibration.use_file);
    assert_eq!(file.stand, None);
    let read = app.panels.survey.survey().unwrap();
    let survey: Vec<_> = read
        .rows
        .iter()
        .map(|r| r.readings.clone().unwrap())
        .collect();
    assert_eq!(file.readings, survey);
    // Normalised by the reference: each station's |G| and |M| near 1.
    for r in &file.readings {
        let g = r.gravity.components().length();
        assert!((g - 1.0).abs() < 5e-3, "|G| = {g}");
    }
}

#[test]
fn the_surveys_stations_are_marked_on_the_sphere_at_their_solved_orientations() {
    let harness = example_lab();
    let survey = &harness.state().panels.survey;
    let marks = survey.orientations();
    assert_eq!(marks.len(), 30, "one mark a station");
    let read = survey.survey().unwrap();
    for (i, mark) in marks.iter().enumerate() {
        let qc = read.station(i).unwrap().unwrap();
        assert_eq!(Some(*mark), qc.orientation(), "station {}", i + 1);
    }
}

/// A survey as a spreadsheet in a decimal-comma locale saves it (`;` between fields, `-8,269`)
/// dropped as a `.txt`, and as tab-separated text dropped as a `.tsv`: each is the survey,
/// read with the same verdicts as the CSV, and the tab says it read decimal commas.
#[test]
fn a_semicolon_txt_or_a_tab_tsv_survey_is_read_as_the_survey() {
    let csv = example("survey.csv");
    let counts = |harness: &Harness<'_, FluxgateLab>| {
        let c = harness.state().panels.survey.survey().expect("read").counts;
        (c.pass, c.fail, c.undefined)
    };
    let plain = counts(&example_lab());
    for (name, text, by) in [
        ("survey.txt", csv.replace(',', ";").replace('.', ","), "`;`"),
        (
            "survey.tsv",
            csv.replace(',', "\t").replace('.', ","),
            "a tab",
        ),
    ] {
        let mut harness = support::lab_at(support::survey::PLACE, egui::vec2(1440.0, 900.0));
        support::drop_file(&mut harness, "mwd-built.json", &example("mwd-built.json"));
        support::drop_file(&mut harness, name, &text);
        support::drop_file(
            &mut harness,
            "mwd-profile.json",
            &example("mwd-profile.json"),
        );
        support::survey::read_whole(&mut harness);
        harness.run();
        assert_eq!(counts(&harness), plain, "{name}");
        let said = format!("Fields parted by {by}: a number's decimal point may be a comma");
        assert!(
            harness.query_by_label_contains(&said).is_some(),
            "{name}: {said}"
        );
    }
}
