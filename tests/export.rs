//! The lab's CSV exports are what `fluxgate` prints for the command each names, byte for byte:
//! the command is run, with the layout and tolerance files the lab saves.
#![cfg(not(target_arch = "wasm32"))]

use std::process::Command;

use fluxgate_lab::analysis::SweepAxis;
use fluxgate_lab::budget_job::{BudgetJob, BudgetSettings};
use fluxgate_lab::export::{self, Export};
use fluxgate_lab::files::LayoutTarget;
use fluxgate_lab::{Params, UiState};
use fluxgate_model::Method;
use fluxgate_review::{Core, layout_file};

mod support;
use support::fluxgate;

/// Writes the layout (and tolerance) files into a fresh directory and runs `export.command`
/// there; returns its stdout.
fn run(export: &Export, params: &Params, tolerance: Option<&str>) -> Vec<u8> {
    let dir = std::env::temp_dir().join(format!(
        "fluxgate-export-{}-{}",
        std::process::id(),
        export.name
    ));
    std::fs::create_dir_all(&dir).unwrap();
    let believed = params.believed.unwrap_or(params.built);
    for (target, degrees) in [
        (LayoutTarget::Built, params.built),
        (LayoutTarget::Believed, believed),
    ] {
        std::fs::write(
            dir.join(target.file_name()),
            layout_file::degrees_to_json(&degrees.degrees),
        )
        .unwrap();
    }
    if let Some(tolerance) = tolerance {
        std::fs::write(dir.join("tolerance.json"), tolerance).unwrap();
    }
    let words: Vec<&str> = export.command.split_whitespace().collect();
    assert_eq!(words[0], "fluxgate", "{}", export.command);
    let out = Command::new(fluxgate())
        .args(&words[1..])
        .current_dir(&dir)
        .output()
        .expect("fluxgate runs");
    assert!(
        out.status.success() || out.status.code() == Some(1),
        "{}: {}",
        export.command,
        String::from_utf8_lossy(&out.stderr)
    );
    let _ = std::fs::remove_dir_all(&dir);
    out.stdout
}

fn same(export: &Export, cli: &[u8]) {
    assert!(export.bytes.len() > 100, "{}", export.name);
    if export.bytes != cli {
        let ours = String::from_utf8_lossy(&export.bytes);
        let theirs = String::from_utf8_lossy(cli);
        let line = ours.lines().zip(theirs.lines()).position(|(a, b)| a != b);
        panic!(
            "{} differs from `{}` at line {line:?}",
            export.name, export.command
        );
    }
}

/// A believed layout apart from the build, a negative dip, the default angles otherwise.
fn reviewed() -> Params {
    let mut state = UiState::default();
    let errors =
        fluxgate_lab::address::apply(&mut state, "cal_dbeta1=0&cal_lambda=0&dip=-62.5&phi=100");
    assert!(errors.is_empty(), "{errors:?}");
    state.params
}

#[test]
fn the_sweep_export_is_fluxgate_sweeps_output() {
    let params = reviewed();
    for (axis, method) in [
        (SweepAxis::Alpha, Method::Nominal),
        (SweepAxis::Theta, Method::Exact),
        (SweepAxis::Phi, Method::Paper),
    ] {
        let export = export::sweep_csv(&params, axis, method).unwrap();
        same(&export, &run(&export, &params, None));
    }
}

#[test]
fn the_map_export_is_fluxgate_sweep_over_the_cell_centres() {
    let params = reviewed();
    let export = export::map_csv(&params, Method::Nominal).unwrap();
    assert_eq!(
        String::from_utf8_lossy(&export.bytes).lines().count(),
        1 + 360 * 180
    );
    same(&export, &run(&export, &params, None));
}

#[test]
fn the_budget_exports_are_fluxgate_budgets_output() {
    let params = reviewed();
    let settings = BudgetSettings {
        samples: 3000,
        seed: 11,
        theta: [10.0, 100.0],
        ..BudgetSettings::default()
    };
    let spec = settings.spec(&params);
    let mut job = BudgetJob::start(spec).unwrap();
    while !job.is_done() {
        job.advance(1e9, &|| 0.0);
    }
    let tolerance = export::tolerance_file(&spec);
    let tolerance_text = String::from_utf8(tolerance.bytes.clone()).unwrap();
    for export in [
        export::budget_summary_csv(&job).unwrap(),
        export::budget_contributions_csv(&job).unwrap(),
        export::budget_samples_csv(&spec).unwrap(),
    ] {
        same(&export, &run(&export, &params, Some(&tolerance_text)));
    }
}

#[test]
fn the_housing_export_is_fluxgate_housings_output() {
    // With the p95 |α error| column the tab plots: the Budget tab's tolerance (MWD-grade, its
    // default) and method, on a tilted believed layout with a deviation (the CLI reads both
    // from the files the lab saves).
    let params = Params {
        believed: Some(fluxgate_review::layout_file::LayoutValues::angles([
            30.0, 30.0, 0.3, 0.0, 0.1, 0.0, 0.0, 0.0,
        ])),
        ..Params::default()
    };
    let spec = UiState::default().budget.spec(&params);
    let core = Core::new(31.5, 2.75).unwrap();
    let export = export::housing_csv(&core, &spec).unwrap();
    let text = String::from_utf8(export.bytes.clone()).unwrap();
    assert!(
        text.starts_with("beta,inner_diameter,axial_extent,noise_gain,p95_abs_alpha\n"),
        "{text}"
    );
    let p95 = |line: &str| line.rsplit(',').next().unwrap().parse::<f64>().unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert!(
        p95(lines[81]) > p95(lines[1]),
        "the tilt costs: {} then {}",
        lines[1],
        lines[81]
    );
    let tolerance = spec.tolerance.to_json() + "\n";
    same(&export, &run(&export, &params, Some(&tolerance)));
}

#[test]
fn an_unusable_method_is_said_not_exported() {
    // A believed layout no slider reaches (β1 = 90°: the x fluxgate along the tool's axis):
    // the exact and nominal methods cannot invert it; the orthogonal one always can.
    let params = Params {
        believed: Some(fluxgate_review::layout_file::LayoutValues::angles([
            90.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        ])),
        ..Params::default()
    };
    for method in [Method::Exact, Method::Nominal] {
        let why = export::sweep_csv(&params, SweepAxis::Alpha, method).unwrap_err();
        assert!(
            why.starts_with(&format!("the {} method: ", method.name())),
            "{why}"
        );
        assert!(export::map_csv(&params, method).is_err());
    }
    assert!(export::sweep_csv(&params, SweepAxis::Alpha, Method::Orthogonal).is_ok());
}
