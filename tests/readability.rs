//! Readability under egui_kittest, judged on what egui painted (`support::painted`): the
//! numbers a user reads are at least the body text size with a WCAG contrast of at least
//! 4.5:1 against what is behind them, on both themes (and, as `scene::tests` does for the 3D
//! view's colours, as seen with the common colour-vision deficiencies); the plots have ticks
//! on both axes and the housing plots' axes line up; no table header is cut off; the Rotations
//! tab's two matrices are apart (issue 17, item 4).
#![cfg(not(target_arch = "wasm32"))] // renders natively (tests/support)

use eframe::egui::{self, Color32, TextStyle, accesskit::Role};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use fluxgate_lab::FluxgateLab;
use fluxgate_lab::format::{BAD, FAIR, GOOD, WARN, for_theme};
use fluxgate_lab::i18n::Lang;

mod support;
use support::lab_at;
use support::painted::{
    self, Painted, contrast, contrast_of, is_number, linear_rgb, luminance, over,
};

const WCAG_AA: f64 = 4.5;

fn body_size(harness: &Harness<'_, FluxgateLab>) -> f32 {
    harness.ctx.global_style().text_styles[&TextStyle::Body].size
}

/// Every section of `t` at least `body` points and readable on what is behind it.
fn assert_readable(t: &Painted, body: f32, theme: &str) {
    for (color, size) in &t.sections {
        assert!(
            *size >= body,
            "{theme}: {:?} is {size} pt, below the body's {body} pt",
            t.text
        );
        let c = contrast(*color, t.background);
        assert!(
            c >= WCAG_AA,
            "{theme}: {:?} in {color:?} on {:?}: contrast {c:.2}",
            t.text,
            t.background
        );
    }
}

#[test]
fn the_status_colours_read_on_every_background_of_both_themes_and_with_colour_blindness() {
    // Machado, Oliveira & Fernandes (2009), severity 1, on linear RGB (as in scene::tests).
    let normal = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let deuteranopia = [
        [0.367_322, 0.860_646, -0.227_968],
        [0.280_085, 0.672_501, 0.047_413],
        [-0.011_820, 0.042_940, 0.968_881],
    ];
    let protanopia = [
        [0.152_286, 1.052_583, -0.204_868],
        [0.114_503, 0.786_281, 0.099_216],
        [-0.003_882, -0.048_116, 1.051_998],
    ];
    let seen = |c: Color32, m: &[[f64; 3]; 3]| {
        let rgb = linear_rgb(c);
        luminance(
            m.map(|row| (row[0] * rgb[0] + row[1] * rgb[1] + row[2] * rgb[2]).clamp(0.0, 1.0)),
        )
    };
    for (theme, v) in [
        ("dark", egui::Visuals::dark()),
        ("light", egui::Visuals::light()),
    ] {
        // The panels, a striped grid's rows, windows, and a plot's or text field's inside.
        let backgrounds = [
            ("panel", v.panel_fill),
            ("stripe", over(v.faint_bg_color, v.panel_fill)),
            ("window", v.window_fill),
            ("plot", v.extreme_bg_color),
        ];
        for (name, status) in [("good", GOOD), ("fair", FAIR), ("warn", WARN), ("bad", BAD)] {
            let fg = for_theme(status, v.dark_mode);
            for (on, bg) in backgrounds {
                for (vision, m) in [
                    ("normal", normal),
                    ("deuteranopia", deuteranopia),
                    ("protanopia", protanopia),
                ] {
                    let c = contrast_of(seen(fg, &m), seen(bg, &m));
                    assert!(
                        c >= WCAG_AA,
                        "{theme}, {vision}: {name} {fg:?} on the {on} {bg:?}: contrast {c:.2}"
                    );
                }
            }
        }
    }
}

#[test]
fn the_readouts_numbers_are_body_sized_and_readable_on_both_themes() {
    for theme in ["dark", "light"] {
        let harness = lab_at(
            &format!("analysis=readouts&theme={theme}"),
            egui::vec2(1440.0, 900.0),
        );
        assert_eq!(
            harness.ctx.global_style().visuals.dark_mode,
            theme == "dark"
        );
        let body = body_size(&harness);
        let left = harness
            .get_by_label("Unit fields |G| = |M| = 1; all numbers from the model crate.")
            .rect()
            .left()
            - 4.0;
        let numbers: Vec<Painted> = painted::texts(&harness)
            .into_iter()
            .filter(|t| t.rect.left() >= left && is_number(&t.text))
            .collect();
        let errors = numbers
            .iter()
            .filter(|t| t.text.ends_with('°') && (t.text.starts_with(['+', '-']) || t.text == "0°"))
            .count();
        assert!(
            errors >= 12,
            "{theme}: the error row of each method is painted ({errors} errors among {:?})",
            numbers.iter().map(|t| &t.text).collect::<Vec<_>>()
        );
        for t in &numbers {
            assert_readable(t, body, theme);
        }
    }
}

/// The numeric texts right of `left`, grouped into rows of the same top (an x axis's ticks),
/// top to bottom; and the rest (y axes' ticks, single numbers).
fn tick_rows(texts: &[Painted], left: f32) -> (Vec<Vec<Painted>>, Vec<Painted>) {
    let mut rows: Vec<Vec<Painted>> = Vec::new();
    for t in texts
        .iter()
        .filter(|t| t.rect.left() >= left && is_number(&t.text))
    {
        match rows
            .iter_mut()
            .find(|r| (r[0].rect.top() - t.rect.top()).abs() < 0.5)
        {
            Some(row) => row.push(t.clone()),
            None => rows.push(vec![t.clone()]),
        }
    }
    rows.sort_by(|a, b| a[0].rect.top().total_cmp(&b[0].rect.top()));
    let (rows, rest): (Vec<_>, Vec<_>) = rows.into_iter().partition(|r| r.len() >= 3);
    (rows, rest.into_iter().flatten().collect())
}

#[test]
fn the_housing_plots_have_ticks_aligned_x_axes_and_a_marked_current_beta() {
    for theme in ["dark", "light"] {
        let mut harness = lab_at(
            &format!("analysis=housing&theme={theme}"),
            egui::vec2(1440.0, 900.0),
        );
        harness.run_steps(40);
        let body = body_size(&harness);
        let left = harness
            .get_by_role_and_label(Role::Label, "core length L")
            .rect()
            .left()
            - 4.0;
        let texts = painted::texts(&harness);
        let (rows, rest) = tick_rows(&texts, left);
        assert_eq!(
            rows.len(),
            2,
            "{theme}: each plot's tilt axis has a row of ticks: {rows:#?}"
        );
        for row in &rows {
            let labels: Vec<&str> = row.iter().map(|t| t.text.as_str()).collect();
            assert!(
                labels.len() >= 5 && labels.contains(&"0") && labels.contains(&"40"),
                "{theme}: ticks along the tilt: {labels:?}; other numbers {:?}",
                rest.iter().map(|t| (&t.text, t.rect)).collect::<Vec<_>>()
            );
            for t in row {
                assert_readable(t, body, theme);
            }
        }
        // The same tilt is at the same x in both plots.
        for t in &rows[0] {
            let below = rows[1]
                .iter()
                .find(|u| u.text == t.text)
                .unwrap_or_else(|| panic!("{theme}: tick {} in both plots", t.text));
            assert!(
                (t.rect.center().x - below.rect.center().x).abs() < 0.5,
                "{theme}: tick {} at x {} above, {} below",
                t.text,
                t.rect.center().x,
                below.rect.center().x
            );
        }
        // Each plot's y axis has ticks too.
        let (top, bottom) = (rows[0][0].rect.top(), rows[1][0].rect.top());
        for (plot, within) in [("bore", 0.0..top), ("error", top..bottom)] {
            let ticks: Vec<&Painted> = rest
                .iter()
                .filter(|t| within.contains(&t.rect.top()))
                .collect();
            assert!(
                ticks.len() >= 3,
                "{theme}: the {plot} plot's y ticks: {ticks:#?}"
            );
            for t in ticks {
                assert_readable(t, body, theme);
            }
        }
        // The current β: a thick line in its own colour at the same x in both plots, named.
        let marker = for_theme(fluxgate_lab::panels::housing::MARKER, theme == "dark");
        let lines: Vec<_> = painted::segments(&harness)
            .into_iter()
            .filter(|s| s.color == marker && s.width >= 2.0)
            .collect();
        assert_eq!(lines.len(), 2, "{theme}: one marker per plot: {lines:?}");
        assert!((lines[0].points[0].x - lines[1].points[0].x).abs() < 0.5);
        assert!(
            (lines[0].points[0].x - lines[0].points[1].x).abs() < 0.5,
            "vertical"
        );
        let label = texts
            .iter()
            .find(|t| t.text.trim() == "current β1 = 35.0°")
            .expect("the marker is named");
        assert_readable(label, body, theme);
    }
}

#[test]
fn the_housing_plots_y_axis_labels_fit_beside_their_plots_in_either_language() {
    for lang in ["en", "ru"] {
        let mut harness = lab_at(
            &format!("analysis=housing&lang={lang}"),
            egui::vec2(1440.0, 900.0),
        );
        harness.run_steps(40);
        // Each plot's frame, top to bottom: the current β's marker runs across it.
        let marker = for_theme(fluxgate_lab::panels::housing::MARKER, true);
        let mut frames: Vec<(f32, f32)> = painted::segments(&harness)
            .into_iter()
            .filter(|s| s.color == marker && s.width >= 2.0)
            .map(|s| {
                let (a, b) = (s.points[0].y, s.points[1].y);
                (a.min(b), a.max(b))
            })
            .collect();
        frames.sort_by(|a, b| a.0.total_cmp(&b.0));
        assert_eq!(frames.len(), 2, "{lang}: {frames:?}");
        // Each y axis label, turned on its side, from the top.
        let mut labels: Vec<Painted> = painted::texts(&harness)
            .into_iter()
            .filter(|t| t.rect.height() > 2.0 * t.rect.width() && t.text.chars().count() > 2)
            .collect();
        labels.sort_by(|a, b| a.rect.top().total_cmp(&b.rect.top()));
        assert_eq!(labels.len(), 2, "{lang}: {labels:?}");
        for (label, (top, bottom)) in labels.iter().zip(&frames) {
            assert!(
                label.rect.top() >= *top - 1.0 && label.rect.bottom() <= *bottom + 1.0,
                "{lang}: {:?} runs from {} to {}, beside a plot from {top} to {bottom}",
                label.text,
                label.rect.top(),
                label.rect.bottom()
            );
        }
    }
}

#[test]
fn errors_that_are_only_rounding_plot_as_a_line_at_zero() {
    // The orthogonal sensor as drawn, solved exactly: every error is rounding (1e-14°).
    let mut harness = lab_at(
        "beta1=0&beta2=0&dbeta1=0&dbeta2=0&delta_x=0&delta_y=0&lambda=0&epsilon=0&analysis=sweep",
        egui::vec2(1440.0, 900.0),
    );
    harness.run_steps(3);
    let [lo, hi] = harness.state().panels.sweep.y_range.expect("drawn");
    assert!(hi - lo >= 1e-3, "{lo}..{hi}");
    let ticks: Vec<String> = painted::texts(&harness)
        .into_iter()
        .map(|t| t.text)
        .filter(|t| t.starts_with("0.0000000"))
        .collect();
    assert!(ticks.is_empty(), "an axis of rounding: {ticks:?}");
}

#[test]
fn no_text_runs_past_the_side_of_what_shows_it_on_any_tab_in_either_language() {
    // The Calibration tab's row of sources ran past the panel's right edge in Russian
    // («Открыть файл положений…» cut at «по»). A panel scrolls up and down, never sideways,
    // so a row too wide for it is cut; tables that scroll sideways clip to their own area.
    for size in [egui::vec2(1440.0, 900.0), egui::vec2(1280.0, 800.0)] {
        for lang in ["en", "ru"] {
            for tab in fluxgate_lab::analysis::Analysis::ALL {
                let mut harness = lab_at(
                    &format!("analysis={}&lang={lang}&live=sim", tab.name()),
                    size,
                );
                harness.run_steps(10);
                let cut = cut_at_a_side(&harness);
                assert!(
                    cut.is_empty(),
                    "{size:?} {lang} {tab:?}: cut at a side: {cut:?}"
                );
            }
        }
    }
}

/// The texts painted past the side of what shows them (a clip rect): none where a row fits.
fn cut_at_a_side(harness: &Harness<'_, FluxgateLab>) -> Vec<(String, egui::Rect, egui::Rect)> {
    painted::texts(harness)
        .into_iter()
        .filter(|t| {
            !t.text.trim().is_empty()
                && (t.rect.right() > t.clip.right() + 2.0 || t.rect.left() < t.clip.left() - 2.0)
        })
        .map(|t| (t.text, t.rect, t.clip))
        .collect()
}

#[test]
fn the_budget_and_calibration_results_fit_a_1280_window_in_either_language() {
    // In Russian the second histogram ran past the panel (the first one's headline pushed
    // it), and the fit's table lost its as-built column and half its 1σ past the edge.
    for lang in [Lang::En, Lang::Ru] {
        let code = if lang == Lang::Ru { "ru" } else { "en" };
        for (address, press) in [
            (
                format!("analysis=budget&budget_samples=2000&lang={code}"),
                "Run",
            ),
            (format!("analysis=calibration&lang={code}"), "Fit"),
        ] {
            let mut harness = lab_at(&address, egui::vec2(1280.0, 800.0));
            harness.run_steps(2);
            harness.get_by_label(lang.tr(press)).click();
            for _ in 0..400 {
                harness.step();
                let app = harness.state();
                let budget_done = app
                    .panels
                    .budget
                    .job
                    .as_ref()
                    .is_some_and(fluxgate_lab::budget_job::BudgetJob::is_done);
                let fit_done = app
                    .panels
                    .calibration
                    .run
                    .as_ref()
                    .is_some_and(|r| r.progress().is_none());
                if budget_done || fit_done {
                    break;
                }
            }
            harness.run_steps(3);
            let texts: Vec<String> = painted::texts(&harness)
                .into_iter()
                .map(|t| t.text)
                .collect();
            let shown = if press == "Run" {
                lang.fill("Summary of {} trials, degrees", &[&2000])
            } else {
                lang.tr("as built").to_owned()
            };
            assert!(
                texts.contains(&shown),
                "{code} {press}: the results shown: {texts:?}"
            );
            let cut = cut_at_a_side(&harness);
            assert!(cut.is_empty(), "{code} {press}: cut at a side: {cut:?}");
        }
    }
}

#[test]
fn the_map_and_its_colour_bar_are_whole_under_the_view_of_a_1024_by_700_window() {
    // The analysis panel under the view has ~240 points: the map, twice as wide as high at the
    // panel's width, was cut at its middle by the window's bottom.
    let mut harness = lab_at("analysis=map", egui::vec2(1024.0, 700.0));
    harness.run_steps(30);
    let texts = painted::texts(&harness);
    let find = |want: &str| {
        texts
            .iter()
            .find(|t| t.text.ends_with(want))
            .unwrap_or_else(|| panic!("{want} is painted"))
            .rect
    };
    let (bar, axis) = (find("° |α error|"), find("true α (°)"));
    assert!(
        bar.bottom() <= 700.0 && axis.bottom() <= bar.top(),
        "the map's x axis {axis:?} and the colour bar {bar:?} within the window"
    );
}

/// Fits the calibration tab's stations at `address` and checks the residual plot's y axis:
/// it says its power of ten, and its ticks show values.
fn residual_axis_shows_values(address: &str) {
    let mut harness = lab_at(address, egui::vec2(1440.0, 1200.0));
    harness.get_by_role_and_label(Role::Button, "Fit").click();
    let mut fit = None;
    for _ in 0..400 {
        harness.run_steps(1);
        let run = harness
            .state()
            .panels
            .calibration
            .run
            .as_ref()
            .expect("a run");
        if let Some(result) = run.result.clone() {
            fit = Some(result.expect("a fit"));
            break;
        }
    }
    let fit = fit.expect("the fit finished in 400 frames");
    harness.run_steps(2);
    let largest = fit.station_rms.iter().copied().fold(0.0, f64::max);
    let power = fluxgate_lab::panels::calibration_results::power_of_ten(largest);
    assert!(
        power < 0,
        "{address}: residuals this small are scaled: {largest}"
    );
    let texts = painted::texts(&harness);
    let axis = texts
        .iter()
        .find(|t| t.text.starts_with("residual (×1e"))
        .unwrap_or_else(|| panic!("{address}: the residual axis says its scale"));
    assert_eq!(axis.text, format!("residual (×1e{power})"));
    // The y ticks: numbers just right of the (rotated) axis label, within its span.
    let ticks: Vec<&Painted> = texts
        .iter()
        .filter(|t| {
            is_number(&t.text)
                && t.rect.left() > axis.rect.right()
                && t.rect.left() < axis.rect.right() + 60.0
                && t.rect.top() > axis.rect.top() - 40.0
                && t.rect.bottom() < axis.rect.bottom() + 40.0
        })
        .collect();
    let values: Vec<f64> = ticks
        .iter()
        .map(|t| t.text.parse::<f64>().expect("a number"))
        .collect();
    assert!(
        values.len() >= 3 && values.iter().filter(|v| **v != 0.0).count() >= 2,
        "{address}: ticks with real values: {values:?}"
    );
    let body = body_size(&harness);
    for t in ticks {
        assert_readable(t, body, "dark");
    }
}

#[test]
fn the_residual_axis_shows_its_values_for_a_noisy_field_survey_and_a_noise_free_stand() {
    // Residuals of about 1e-4 (the field survey) and 1e-17 (rounding: egui_plot draws no grid
    // for steps that small unless the values are scaled).
    residual_axis_shows_values(
        "analysis=calibration&calib_mode=field&calib_stations=40&calib_noise=0.0002",
    );
    // The calibration snapshot's stand: the drawing believed, the build's biases and scales.
    residual_axis_shows_values(
        "analysis=calibration&calib_mode=stand&calib_noise=0&cal_beta1=35&cal_beta2=35\
         &cal_dbeta1=0&cal_dbeta2=0&cal_delta_x=0&cal_delta_y=0&cal_lambda=0&cal_epsilon=0\
         &bias_x=0.012&bias_y=-0.004&bias_z=0.0021&scale_x=1.003&scale_y=0.9984&scale_z=1.0012",
    );
}

#[test]
fn the_budget_summary_headers_are_not_cut_off_in_either_language() {
    use fluxgate_lab::i18n::Lang;
    for lang in [Lang::En, Lang::Ru] {
        let code = if lang == Lang::En { "en" } else { "ru" };
        let mut harness = lab_at(
            &format!("analysis=budget&lang={code}"),
            egui::vec2(1440.0, 900.0),
        );
        harness.state_mut().state.budget.samples = 2000;
        harness
            .get_by_role_and_label(Role::Button, lang.tr("Run"))
            .click();
        for _ in 0..200 {
            harness.step();
            let done = harness
                .state()
                .panels
                .budget
                .job
                .as_ref()
                .is_some_and(fluxgate_lab::budget_job::BudgetJob::is_done);
            if done {
                break;
            }
        }
        harness.run_steps(2);
        let texts = painted::texts(&harness);
        let title = lang.fill("Summary of {} trials, degrees", &[&2000]);
        let below = texts
            .iter()
            .find(|t| t.text == title)
            .unwrap_or_else(|| panic!("{code}: {title:?} is painted"))
            .rect
            .bottom();
        let end = texts
            .iter()
            .find(|t| t.text == lang.tr("Which term dominates (each alone, same seed), degrees"))
            .unwrap_or_else(|| panic!("{code}: the contributions are painted"))
            .rect
            .top();
        let table: Vec<&Painted> = texts
            .iter()
            .filter(|t| t.rect.top() > below && t.rect.bottom() < end)
            .collect();
        for header in [
            lang.tr("samples"),
            lang.tr("mean"),
            lang.tr("std"),
            lang.tr("rms"),
            "p95 |e|",
            lang.tr("max |e|"),
            lang.tr("linear rms"),
        ] {
            assert!(
                table.iter().any(|t| t.text.replace('\n', " ") == header),
                "{code}: the header {header:?} is painted"
            );
        }
        // Every header and number inside what may be painted, left of the panel's right
        // margin (8 points) and of the floating scroll bar egui draws over the content's edge.
        let bar = harness.ctx.global_style().spacing.scroll.bar_width;
        for t in table {
            let inside = t.clip.with_max_x(t.clip.right() - 8.0 - bar);
            assert!(
                inside.contains_rect(t.rect),
                "{code}: {:?} at {:?} is cut off (may paint in {inside:?})",
                t.text,
                t.rect
            );
        }
    }
}

#[test]
fn the_turn_and_the_running_product_are_two_matrices_one_above_the_other() {
    let harness = lab_at("analysis=rotations&walk=1.5", egui::vec2(1440.0, 900.0));
    let turn = harness.get_by_label_contains("A(y, 30.00°)").rect();
    let product = harness.get_by_label("running product: R' from R0").rect();
    assert!(
        product.top() > turn.bottom(),
        "the product's title is below the turn's"
    );
    let params = harness.state().state.params;
    let walk = params.orientation().walk(1.5).expect("in range");
    let cells = |m: glam::DMat3| -> Vec<String> {
        (0..3)
            .flat_map(|i| m.row(i).to_array())
            .map(|c| format!("{c:+.6}"))
            .collect()
    };
    // The turn's nine numbers lie between the two titles, the product's below its own.
    for (what, m, from, to) in [
        ("turn", walk.rotation, turn.bottom(), product.top()),
        (
            "product",
            walk.frame_from_reference.matrix(),
            product.bottom(),
            product.bottom() + 100.0,
        ),
    ] {
        for cell in cells(m) {
            assert!(
                harness.get_all_by_label(&cell).any(|n| {
                    let r = n.rect();
                    r.top() >= from && r.bottom() <= to
                }),
                "the {what}'s {cell} lies under its title"
            );
        }
    }
}
