//! The Survey tab's choices under egui_kittest: a profile picked in the tab from the
//! survey's header (columns, signs, units) reads the example survey as its profile file does,
//! and `fluxgate qc` on the files the lab saves prints the lab's table byte for byte; the
//! limits from a limits file or from the Budget tab's tolerance (each station's own) do the
//! same with `--limits` and `--limits-from`; bad picks and bad files are refused with the
//! column or key named; a point clicked on a plot selects its station.
#![cfg(not(target_arch = "wasm32"))] // renders natively (tests/support)

use eframe::egui::{self, accesskit::Role};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use fluxgate_lab::FluxgateLab;
use fluxgate_lab::panels::survey::{LimitsChoice, ProfileChoice};
use fluxgate_lab::state::measured::MeasuredSource;
use fluxgate_review::profile::ToolProfile;

mod support;
use support::survey::{PLACE, example, example_lab, lab_and_cli_tables, read_whole};

/// Whether some text painted contains `wanted`.
fn said(harness: &Harness<'_, FluxgateLab>, wanted: &str) -> bool {
    support::painted::texts(harness)
        .iter()
        .any(|t| t.text.contains(wanted))
}

/// Picks `option` in the combo box labelled `label`.
fn pick(harness: &mut Harness<'_, FluxgateLab>, label: &str, option: &str) {
    harness.get_by_role_and_label(Role::ComboBox, label).click();
    harness.run();
    harness.get_by_label(option).click();
    harness.run();
}

/// The lab at the survey's place with the example's build believed and the survey dropped,
/// without its profile.
fn survey_without_profile() -> Harness<'static, FluxgateLab> {
    let mut harness = support::lab_at(PLACE, egui::vec2(1440.0, 1100.0));
    support::drop_file(&mut harness, "mwd-built.json", &example("mwd-built.json"));
    support::drop_file(&mut harness, "survey.csv", &example("survey.csv"));
    harness.run();
    harness
}

#[test]
fn a_profile_picked_in_the_tab_reads_the_survey_as_its_profile_file_and_the_cli_agrees() {
    let mut harness = survey_without_profile();
    // The normalised profile's columns are not in the header: said, the column named.
    assert!(said(
        &harness,
        "the profile's column `gx` (gx) is not in the header"
    ));
    harness.get_by_label("picked here").click();
    harness.run();
    for (reading, column) in [
        ("gx", "GX"),
        ("gy", "GY"),
        ("gz", "GZ"),
        ("Fx", "HX"),
        ("Fy", "HY"),
        ("Fz", "HZ"),
    ] {
        pick(&mut harness, reading, column);
    }
    harness.get_by_label("−gy").click();
    harness.get_by_label("−Fy").click();
    harness.run();
    pick(&mut harness, "gravity unit", "mg");
    pick(&mut harness, "field unit", "nT");
    read_whole(&mut harness);
    let app = harness.state();
    let ProfileChoice::Picked(picked) = &app.panels.survey.profile else {
        panic!("the profile is the one picked here");
    };
    let file = ToolProfile::parse(&example("mwd-profile.json")).unwrap();
    assert_eq!(**picked, file, "the picks are the example's profile file");
    let read = app
        .panels
        .survey
        .survey()
        .expect("read with the picked profile");
    let c = read.counts;
    assert_eq!((c.pass, c.fail, c.undefined), (27, 3, 0));
    let command = read.command();
    assert!(
        command.contains("--profile survey-profile.json "),
        "{command}"
    );
    assert_eq!(
        read.setup.files,
        [("survey-profile.json".to_owned(), file.to_json() + "\n")]
    );
    let (lab, cli) = lab_and_cli_tables(app, &example("survey.csv"));
    assert_eq!(lab, cli, "the lab's QC table is the CLI's, byte for byte");
}

#[test]
fn a_bad_pick_or_profile_file_is_refused_with_the_column_or_key_named() {
    let mut harness = survey_without_profile();
    harness.get_by_label("picked here").click();
    harness.run();
    for reading in ["gx", "gy", "gz", "Fx", "Fy", "Fz"] {
        pick(&mut harness, reading, "GX");
    }
    harness.run();
    assert!(
        said(
            &harness,
            "the profile picked here cannot be used: `gravity.columns` must be three \
             different column names"
        ),
        "{:?}",
        support::painted::texts(&harness)
            .iter()
            .map(|t| &t.text)
            .collect::<Vec<_>>()
    );
    assert!(harness.state().panels.survey.survey().is_none());
    // A profile file naming a column the header lacks: the column named.
    let missing = example("mwd-profile.json").replace("\"HZ\"", "\"HZZ\"");
    support::drop_file(&mut harness, "missing-profile.json", &missing);
    harness.run();
    assert!(said(
        &harness,
        "the profile's column `HZZ` (Fz) is not in the header"
    ));
    let before = harness.state().state.params;
    // A limits file with an unknown key: refused, the key named, nothing changed.
    support::drop_file(&mut harness, "tight.json", r#"{"btotal_nt": 250}"#);
    let notices = format!("{:?}", harness.state().notices());
    assert!(notices.contains("unknown key `btotal_nt`"), "{notices}");
    assert_eq!(harness.state().panels.survey.limits, LimitsChoice::Defaults);
    assert_eq!(harness.state().state.params, before);
}

#[test]
fn a_limits_file_is_used_and_named_in_the_command_the_cli_agreeing() {
    let mut harness = example_lab();
    support::drop_file(
        &mut harness,
        "tight.json",
        r#"{"btotal_nT": 120, "dip_deg": 0.02}"#,
    );
    read_whole(&mut harness);
    let app = harness.state();
    assert!(matches!(
        app.panels.survey.limits,
        LimitsChoice::File(ref name, _) if name == "tight.json"
    ));
    let read = app.panels.survey.survey().unwrap();
    let command = read.command();
    assert!(
        command.contains(" --limits survey-limits.json"),
        "{command}"
    );
    assert!(said(&harness, "limits: 2.5 mg, 120 nT, 0.02° (tight.json)"));
    let c = read.counts;
    assert!(c.fail > 3, "tighter limits fail more stations: {c:?}");
    let (lab, cli) = lab_and_cli_tables(app, &example("survey.csv"));
    assert_eq!(lab, cli, "byte for byte, with --limits");
    // Back to the defaults: the command names no limits file.
    harness.get_by_label("the common defaults").click();
    read_whole(&mut harness);
    let read = harness.state().panels.survey.survey().unwrap();
    assert!(!read.command().contains("--limits"));
    assert_eq!(read.counts.fail, 3);
}

#[test]
fn limits_from_the_tools_budget_are_each_stations_own_the_cli_agreeing() {
    let mut harness = example_lab();
    harness.get_by_label("from the tool's budget").click();
    read_whole(&mut harness);
    let app = harness.state();
    let read = app.panels.survey.survey().unwrap();
    let command = read.command();
    assert!(
        command.contains(" --limits-from tolerance.json"),
        "{command}"
    );
    let tolerance = app.state.budget.tolerance().to_json() + "\n";
    assert!(
        read.setup
            .files
            .contains(&("tolerance.json".to_owned(), tolerance))
    );
    let limits: Vec<f64> = read
        .rows
        .iter()
        .filter_map(|r| r.limits.map(|l| l.btotal_nt))
        .collect();
    assert_eq!(limits.len(), 30, "every station has its own limits");
    assert!(
        limits.iter().any(|l| (l - limits[0]).abs() > 1e-3),
        "{limits:?}"
    );
    assert!(said(
        &harness,
        "limits: each station's own, 3σ of the Budget tab's tolerance"
    ));
    assert!(
        harness.query_by_label("lim ΔB (nT)").is_some(),
        "the table shows each station's limits"
    );
    let (lab, cli) = lab_and_cli_tables(app, &example("survey.csv"));
    assert_eq!(lab, cli, "byte for byte, with --limits-from");
}

#[test]
fn clicking_a_point_on_a_plot_selects_its_station() {
    let mut harness = example_lab();
    // The ΔB plot (slot 1 of the deltas), station 6's point.
    let ctx = harness.ctx.clone();
    let memory = egui_plot::PlotMemory::load(&ctx, fluxgate_lab::panels::survey::plot::plot_id(1))
        .expect("the ΔB plot was drawn");
    let read = harness.state().panels.survey.survey().unwrap();
    let y = read.rows[5].deltas[1].unwrap();
    let at = memory
        .transform()
        .position_from_point(&egui_plot::PlotPoint::new(6.0, y));
    let input = harness.input_mut();
    input.events.push(egui::Event::PointerMoved(at));
    for pressed in [true, false] {
        input.events.push(egui::Event::PointerButton {
            pos: at,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: egui::Modifiers::NONE,
        });
    }
    harness.run();
    let app = harness.state();
    assert_eq!(app.panels.survey.selected, Some(5));
    let measured = app.state.measured.expect("a station is shown");
    assert_eq!(measured.source, MeasuredSource::Survey { station: 5 });
}

#[test]
fn one_station_with_deltas_is_plotted_in_one_narrow_range_on_all_three_plots() {
    // Row 1 vertical (its azimuth undefined, its deltas not), row 2 unreadable: one point per
    // plot, far from zero on ΔB. egui_plot alone would widen each plot's x range by its own y
    // range (station 1 between −15 000 and 15 000 on ΔB, −20 and 20 on Δν).
    let mut harness = support::lab_at("#analysis=survey", egui::vec2(1440.0, 900.0));
    support::drop_file(
        &mut harness,
        "one.csv",
        "depth,gx,gy,gz,Fx,Fy,Fz\n1,0,0,1,0.3,0,0.95\n2,0,0,one,0.3,0,0.95\n",
    );
    harness.run_steps(3);
    let ctx = harness.ctx.clone();
    for slot in 0..3 {
        let memory =
            egui_plot::PlotMemory::load(&ctx, fluxgate_lab::panels::survey::plot::plot_id(slot))
                .expect("the plot was drawn");
        let bounds = memory.bounds();
        let [x0, _] = bounds.min();
        let [x1, _] = bounds.max();
        assert!(
            x0 < 1.0 && 1.0 < x1 && x1 - x0 <= 3.0,
            "plot {slot}: station 1 in x from {x0} to {x1}"
        );
    }
}
