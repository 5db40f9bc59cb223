//! The Compare tab: candidates pinned, renamed, removed and re-opened through the UI, the
//! comparison table and the verdicts at and just over a limit, the frame kept while the
//! budgets run (progress shown), bad input refused with a message and the state intact; and
//! Export → Review report's HTML and JSON, byte for byte what `fluxgate report` prints on the
//! exported files (the built target/debug/fluxgate).
#![cfg(not(target_arch = "wasm32"))]
#![allow(clippy::float_cmp)] // the angles are exact: the ones set

use std::process::Command;

use eframe::egui::{self, accesskit::Role};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use fluxgate_lab::FluxgateLab;
use fluxgate_lab::export::review;
use fluxgate_lab::review_job::{ReportState, ReviewJob};
use fluxgate_lab::state::UiState;

mod support;

use support::{fluxgate, lab_at};

/// Few trials and three terms, so a budget runs in a few frames.
const QUICK: &str = "analysis=compare&budget_samples=400&tol_beta1=0.1&tol_noise_m=0.001\
                     &tol_bias_x=0&tol_bias_y=0&tol_bias_z=0";

/// The lab at the Compare tab with a tolerance of only β1, the noise of M and whatever else
/// the MWD-grade preset has zeroed by `extra`.
fn quick_lab(extra: &str) -> Harness<'static, FluxgateLab> {
    quick_lab_of(extra, egui::vec2(1440.0, 900.0))
}

/// [`quick_lab`] in a window of `size`.
fn quick_lab_of(extra: &str, size: egui::Vec2) -> Harness<'static, FluxgateLab> {
    let mut harness = lab_at(&format!("{QUICK}{extra}"), size);
    // Only two terms: quick stages.
    let state = &mut harness.state_mut().state;
    state.budget.sigma = [0.0; fluxgate_review::Term::COUNT];
    state.budget.sigma[0] = 0.1;
    state.budget.sigma[9] = 0.001;
    harness.run_steps(2);
    harness
}

/// Pins a candidate per `(name, β)`: the built layout's β1 = β2 = β, the Budget tab's budget.
fn pin_tilted(harness: &mut Harness<'_, FluxgateLab>, candidates: &[(&str, f64)]) {
    let budget = harness.state().state.budget;
    for &(name, beta) in candidates {
        let state = &mut harness.state_mut().state;
        state.params.built.degrees[0] = beta;
        state.params.built.degrees[1] = beta;
        let params = state.params;
        state.candidates.pin(name, &params, &budget).unwrap();
        harness.run_steps(2);
    }
}

fn pin(harness: &mut Harness<'_, FluxgateLab>) {
    harness
        .get_by_role_and_label(Role::Button, "Pin as candidate")
        .click();
    harness.run_steps(2);
}

/// Steps until the candidates' budgets have all run; the number of frames it took.
fn run_budgets(harness: &mut Harness<'_, FluxgateLab>) -> usize {
    for frame in 0..2000 {
        harness.step();
        if !harness.state().panels.compare.job.is_running() {
            harness.run_steps(2);
            return frame;
        }
    }
    panic!("the budgets did not finish");
}

#[test]
fn pin_two_rename_remove_reopen_and_the_table_is_shown() {
    let mut harness = quick_lab("");
    pin(&mut harness);
    harness.state_mut().state.params.built.degrees[0] = 45.0;
    harness.state_mut().state.params.built.degrees[1] = -45.0;
    harness.run_steps(2);
    pin(&mut harness);
    let names: Vec<String> = harness
        .state()
        .state
        .candidates
        .pinned
        .iter()
        .map(|c| c.name.clone())
        .collect();
    assert_eq!(names, ["A", "B"]);
    assert_eq!(
        harness.state().state.candidates.pinned[1].layout.degrees[0],
        45.0
    );
    run_budgets(&mut harness);
    // The best of each of the eight rows is marked (ties each).
    let all = std::cell::RefCell::new(Vec::new());
    let _ = harness
        .query_all_by(|n| {
            all.borrow_mut().extend(n.label().or_else(|| n.value()));
            false
        })
        .count();
    let marked = all.borrow().iter().filter(|l| l.starts_with("• ")).count();
    assert!(marked >= 8, "{marked} marked: {all:?}");
    harness.get_by_label_contains("marks the best of each row");
    harness.get_by_label("p95 |Δα| (°)");

    // Renamed by typing over its name: the run is kept (nothing runs again).
    let field =
        harness.get_by(|n| n.role() == Role::TextInput && n.value().as_deref() == Some("B"));
    field.click();
    harness.run_steps(2);
    harness.key_press(egui::Key::End);
    harness.key_press(egui::Key::Backspace);
    harness.run_steps(1);
    harness
        .input_mut()
        .events
        .push(egui::Event::Text("45 in 25".into()));
    harness.run_steps(1);
    harness.key_press(egui::Key::Enter);
    harness.run_steps(2);
    assert_eq!(harness.state().state.candidates.pinned[1].name, "45 in 25");
    assert!(
        !harness.state().panels.compare.job.is_running(),
        "renaming runs nothing"
    );
    assert!(
        harness.get_all_by_label("45 in 25").count() >= 1,
        "the table's column renamed"
    );

    // Re-open A: the current drawing is A's again.
    harness
        .get_all_by_role_and_label(Role::Button, "Re-open")
        .next()
        .unwrap()
        .click();
    harness.run_steps(2);
    assert_eq!(harness.state().state.params.built.degrees[0], 35.0);
    // Remove A.
    harness
        .get_all_by_role_and_label(Role::Button, "Remove")
        .next()
        .unwrap()
        .click();
    harness.run_steps(2);
    let names: Vec<String> = harness
        .state()
        .state
        .candidates
        .pinned
        .iter()
        .map(|c| c.name.clone())
        .collect();
    assert_eq!(names, ["45 in 25"]);
}

#[test]
fn long_names_show_whole_the_legend_is_above_the_plots_and_units_speak_russian() {
    let mut harness = quick_lab("&lang=ru&req_bore_mm=30&req_p95_abs_alpha=0.5");
    pin_tilted(&mut harness, &[("Ортогональный", 0.0), ("Наклон 35", 35.0)]);
    run_budgets(&mut harness);
    // Each name field is as wide as asked, not the grid's minimum column (it was 40 points,
    // «Орт»), and its text fits in it.
    for name in ["Ортогональный", "Наклон 35"] {
        let field =
            harness.get_by(|n| n.role() == Role::TextInput && n.value().as_deref() == Some(name));
        let width = field.rect().width();
        let text = support::painted::texts(&harness)
            .into_iter()
            .find(|t| t.text == name && field.rect().contains(t.rect.center()))
            .unwrap_or_else(|| panic!("{name} painted in its field"));
        assert!(
            width >= 130.0 && text.rect.right() <= field.rect().right(),
            "{name}: field {:?}, text {:?}",
            field.rect(),
            text.rect
        );
    }
    // The legend: a row above the two plots, in the candidates' order, not a box over the
    // curves. Each name is a label three times (the two tables' headers and the legend), and
    // none is painted beside the plots' y axes' labels (inside the plots).
    // The plot's y axis label: the painted «p95 |Δα| (°)» turned on its side.
    let axis = support::painted::texts(&harness)
        .into_iter()
        .find(|t| t.text == "p95 |Δα| (°)" && t.rect.height() > t.rect.width())
        .expect("the plot's y axis label")
        .rect;
    // Their frames (180 points less the x axis) are about 150 tall, the label centred on them.
    let plots = (axis.center().y - 70.0)..=(axis.center().y + 70.0);
    let legend: Vec<_> = ["Ортогональный", "Наклон 35"]
        .iter()
        .map(|name| {
            let labels: Vec<_> = harness.get_all_by_label(name).map(|n| n.rect()).collect();
            assert_eq!(labels.len(), 3, "{name}: {labels:?}");
            labels
                .into_iter()
                .max_by(|a, b| a.top().total_cmp(&b.top()))
                .unwrap()
        })
        .collect();
    assert!(legend[0].left() < legend[1].left(), "{legend:?}");
    assert!(
        legend[0].bottom() < *plots.start() && *plots.start() - legend[0].bottom() < 30.0,
        "just above the plots: {legend:?} {plots:?}"
    );
    let inside: Vec<_> = support::painted::texts(&harness)
        .into_iter()
        .filter(|t| {
            ["Ортогональный", "Наклон 35"].contains(&t.text.as_str())
                && plots.contains(&t.rect.center().y)
        })
        .collect();
    assert!(
        inside.is_empty(),
        "names drawn inside the plots: {inside:?}"
    );
    russian_units_verdicts_and_ticks(&harness);
    // Every text of the tab with its report was asked for in Russian and found.
    assert_eq!(fluxgate_lab::i18n::missing(), Vec::<&str>::new());
}

/// The Russian Compare tab's units, two-line verdicts and plot ticks (of
/// [`long_names_show_whole_the_legend_is_above_the_plots_and_units_speak_russian`]).
fn russian_units_verdicts_and_ticks(harness: &Harness<'_, FluxgateLab>) {
    // Millimetres in Russian, after a space; degrees close up.
    let texts: Vec<String> = support::painted::texts(harness)
        .into_iter()
        .map(|t| t.text)
        .collect();
    for want in ["диаметр корпуса (мм)", "≤ 30 мм", "≤ 0.5°"] {
        assert!(texts.iter().any(|t| t == want), "{want}: {texts:?}");
    }
    // The verdicts on two lines each, so the table fits the panel (one line per cell put the
    // third candidate of a 1280-wide window past its edge).
    assert!(
        texts
            .windows(2)
            .any(|w| w[0] == "годен" && w[1].ends_with("≤ 0.5")),
        "{texts:?}"
    );
    assert!(
        texts.windows(2).any(|w| w[0] == "30.00" && w[1] == " мм"),
        "the bore's limit in mm: {texts:?}"
    );
    // p95 |Δθ| is rounding here (no term of this tolerance moves θ): the plot's y axis has
    // round ticks, not fifteen decimals.
    assert!(
        !texts.iter().any(|t| t.starts_with("0.0000000")),
        "{texts:?}"
    );
    // … with one count of decimals up the axis, 0 included (it read 0.000, 0.0005, 0.0010:
    // egui_plot gives the mark at 0 the coarsest step).
    for tick in ["0.0000", "0.0005", "0.0010"] {
        assert!(texts.iter().any(|t| t == tick), "{tick}: {texts:?}");
    }
    assert!(!texts.iter().any(|t| t == "0.000"), "{texts:?}");
    // The p95 |Δα| plot's y ticks read upwards (painted just before its rotated label):
    // egui_plot's default labelled 0.5 as "0" on this 1-2-5 grid (0, 0.1 … 0.4, 0, 0.6).
    let painted = support::painted::texts(harness);
    let label = painted
        .iter()
        .position(|t| t.text == "p95 |Δα| (°)" && t.rect.height() > t.rect.width())
        .expect("the plot's y axis label");
    let ticks: Vec<f64> = painted[..label]
        .iter()
        .rev()
        .map_while(|t| t.text.parse::<f64>().ok())
        .collect::<Vec<_>>()
        .into_iter()
        .rev()
        .collect();
    assert!(
        ticks.len() >= 3 && ticks.windows(2).all(|w| w[0] < w[1]),
        "the y ticks: {ticks:?}"
    );
}

#[test]
fn the_budget_tab_pins_too_and_the_frame_is_kept_while_the_budgets_run() {
    let mut harness = lab_at(
        "analysis=budget&budget_samples=30000",
        egui::vec2(1440.0, 900.0),
    );
    pin(&mut harness);
    harness.state_mut().state.params.built.degrees[0] = 20.0;
    pin(&mut harness);
    assert_eq!(harness.state().state.candidates.pinned.len(), 2);
    harness.get_by_label_contains("pinned as B: see the Compare tab");
    harness.state_mut().state.analysis.shown = fluxgate_lab::analysis::Analysis::Compare;
    harness.step();
    let mut frames = 0;
    let mut progress_seen = false;
    while harness.state().panels.compare.job.is_running() && frames < 4000 {
        harness.step();
        frames += 1;
        if harness
            .query_by_label_contains("the candidates' budgets: trials ")
            .is_some()
        {
            progress_seen = true;
        }
    }
    assert!(progress_seen, "the progress is shown while they run");
    assert!(
        frames > 5,
        "a slice per frame, not all at once: {frames} frames"
    );
}

#[test]
fn verdicts_at_and_just_over_a_limit() {
    let mut harness = quick_lab("");
    pin(&mut harness);
    run_budgets(&mut harness);
    let bore = match harness
        .state()
        .panels
        .compare
        .job
        .report(&harness.state().state)
    {
        ReportState::Ready(r) => r.candidates[0].bore_mm,
        other => panic!("{other:?}"),
    };
    // At the limit: a pass; the limit just under the value: a fail. Each cell is the verdict
    // above the value against the limit.
    let verdict_above = |harness: &Harness<'_, FluxgateLab>, value: &str| {
        let at = harness.get_by_label(value).rect();
        ["pass", "fail"]
            .into_iter()
            .find(|word| {
                harness.query_all_by_label(word).any(|n| {
                    let r = n.rect();
                    (r.left() - at.left()).abs() < 1.0 && (at.top() - r.bottom()).abs() < 8.0
                })
            })
            .unwrap_or_else(|| panic!("no verdict above {value} at {at:?}"))
    };
    harness.state_mut().state.candidates.requirements.bore_mm = Some(bore);
    harness.run_steps(2);
    assert_eq!(
        verdict_above(&harness, &format!("{bore:.3} ≤ {bore}")),
        "pass"
    );
    let under = bore * (1.0 - 1e-12);
    harness.state_mut().state.candidates.requirements.bore_mm = Some(under);
    harness.run_steps(2);
    assert_eq!(
        verdict_above(&harness, &format!("{bore:.3} > {under}")),
        "fail"
    );
    assert!(
        !harness.state().panels.compare.job.is_running(),
        "a limit runs nothing"
    );
}

#[test]
fn a_duplicate_name_and_a_ninth_candidate_are_refused_and_the_state_kept() {
    let mut harness = quick_lab("");
    pin(&mut harness);
    // The name field: type "A" again.
    let field = harness.get_by_role_and_label(Role::TextInput, "name");
    field.click();
    harness.run_steps(2);
    harness
        .input_mut()
        .events
        .push(egui::Event::Text("A".into()));
    harness.run_steps(1);
    let before = harness.state().state.candidates.clone();
    harness
        .get_by_role_and_label(Role::Button, "Pin as candidate")
        .click();
    harness.run_steps(2);
    assert_eq!(harness.state().state.candidates, before);
    // Under the field and in a notice.
    assert!(
        harness
            .get_all_by_label_contains("another candidate is named `A`: give this one its own")
            .count()
            >= 1
    );

    for _ in 1..8 {
        let state = &mut harness.state_mut().state;
        let (params, budget) = (state.params, state.budget);
        let name = state.candidates.free_name();
        state.candidates.pin(&name, &params, &budget).unwrap();
    }
    harness.run_steps(2);
    let full = harness.state().state.candidates.clone();
    assert_eq!(full.pinned.len(), 8);
    pin(&mut harness);
    assert_eq!(harness.state().state.candidates, full);
    assert!(
        harness
            .get_all_by_label_contains("at most 8 candidates: remove one first")
            .count()
            >= 1
    );
}

#[test]
fn the_exported_report_is_what_fluxgate_report_prints_on_the_exported_files() {
    let mut state = UiState::default();
    assert!(
        fluxgate_lab::address::apply(
            &mut state,
            "budget_samples=500&budget_seed=7&budget_theta=10:120&budget_dip=-62.5\
             &core_length=25&core_diameter=2.5&req_p95_abs_alpha=0.3&req_bore_mm=30"
        )
        .is_empty()
    );
    let (params, budget) = (state.params, state.budget);
    state
        .candidates
        .pin("35° in 30 mm, 'tilted'", &params, &budget)
        .unwrap();
    state.params.built = fluxgate_review::layout_file::LayoutValues::angles([
        45.0, -45.0, 0.3, 0.0, 0.1, 0.0, 0.0, 0.2,
    ]);
    *state
        .params
        .built
        .channel_mut(fluxgate_model::ChannelKey::BiasX) = 0.004;
    state.budget.sigma[1] = 0.2;
    let (params, budget) = (state.params, state.budget);
    state
        .candidates
        .pin("Ортогональный", &params, &budget)
        .unwrap();

    let mut job = ReviewJob::default();
    job.sync(&state);
    while job.is_running() {
        job.advance(5.0, &fluxgate_lab::clock::now_ms);
    }
    let ReportState::Ready(report) = job.report(&state) else {
        panic!("the report is ready");
    };
    let files = review::review_files(&state, &report);
    let dir = std::env::temp_dir().join(format!("fluxgate-review-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for f in &files[2..] {
        std::fs::write(dir.join(&f.name), &f.bytes).unwrap();
    }
    for (i, json) in [(0, false), (1, true)] {
        let args = review::command_args(&report, json);
        let out = Command::new(fluxgate())
            .args(&args)
            .current_dir(&dir)
            .output()
            .expect("fluxgate runs");
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let cli = std::fs::read(dir.join(&files[i].name)).unwrap();
        let ours = &files[i].bytes;
        assert!(ours.len() > 1000);
        if *ours != cli {
            let (a, b) = (String::from_utf8_lossy(ours), String::from_utf8_lossy(&cli));
            let line = a.lines().zip(b.lines()).position(|(x, y)| x != y);
            panic!(
                "{} differs from the CLI's at line {line:?}:\n{:?}\n{:?}",
                files[i].name,
                line.and_then(|l| a.lines().nth(l)),
                line.and_then(|l| b.lines().nth(l))
            );
        }
        assert_eq!(files[i].command, review::command(&report, json));
        let text = String::from_utf8_lossy(ours);
        assert!(
            text.contains("Ортогональный") && text.contains("--output"),
            "{}",
            files[i].name
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_candidate_whose_cores_cannot_fit_is_named_and_nothing_runs() {
    let mut harness = quick_lab("");
    pin(&mut harness);
    // β1 + Δβ1 = 91°: the core lies past the housing's axis.
    harness.state_mut().state.params.built.degrees[..2].copy_from_slice(&[90.0, 90.0]);
    harness.run_steps(2);
    pin(&mut harness);
    harness.run_steps(2);
    assert!(!harness.state().panels.compare.job.is_running());
    harness.get_by_label_contains(
        "candidate `B`: the tilt must be a finite angle with |β| < 90 degrees",
    );
    let refused = harness.state_mut().perform(
        &egui::Context::default(),
        fluxgate_lab::export::Action::Review,
    );
    assert!(
        refused.unwrap_err().starts_with("candidate `B`: "),
        "the export is refused by name"
    );
}

/// Three candidates in Russian in a 1280 × 800 window: every verdict is inside the panel.
/// On one line a cell («не годен: 0.5621 > 0.5») was 128 points wide, and the third
/// candidate's column lay past the panel's edge, to be scrolled to.
#[test]
fn three_verdicts_fit_a_1280_window_in_russian() {
    let mut harness = quick_lab_of(
        "&lang=ru&req_bore_mm=30&req_p95_abs_alpha=0.5",
        egui::vec2(1280.0, 800.0),
    );
    pin_tilted(
        &mut harness,
        &[
            ("Ортогональный", 0.0),
            ("Наклон 35", 35.0),
            ("Наклон 45", 45.0),
        ],
    );
    run_budgets(&mut harness);
    let verdicts: Vec<_> = support::painted::texts(&harness)
        .into_iter()
        .filter(|t| t.text.contains("годен") || t.text.contains(" ≤ ") || t.text.contains(" > "))
        .collect();
    assert!(verdicts.len() >= 12, "{verdicts:?}");
    for t in &verdicts {
        assert!(
            t.rect.right() <= t.clip.right() && t.rect.left() >= t.clip.left(),
            "{:?} at {:?} beyond the panel {:?}",
            t.text,
            t.rect,
            t.clip
        );
    }
}
