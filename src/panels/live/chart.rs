//! The Live tab's figures: the counters and QC lamps, the stations, the strip chart.

use eframe::egui::{self, RichText};
use egui_plot::{Line, Plot, PlotPoints};
use fluxgate_model::Readings;

use super::{Live, lamp};
use crate::calibration_run::StationsFile;
use crate::i18n::{Lang, tx};
use crate::lab_ctx::LabCtx;
use crate::live::session::{HISTORY_S, uncovered_by};
use crate::notice::Said;
use crate::state::UiState;
use crate::state::live::MAX_WINDOW;

/// The format, the counters, the smoothing window, the QC lamps and Record.
pub fn status(live: &mut Live, state: &mut UiState, ctx: &LabCtx<'_>, ui: &mut egui::Ui) {
    let lang = ctx.lang;
    let Some(s) = &mut live.session else { return };
    let format = s
        .format()
        .map_or_else(|| lang.tr("detecting…").to_owned(), |f| f.name().to_owned());
    let name = match s.name.as_deref() {
        Some("simulated board") | None => lang.tr("simulated board").to_owned(),
        Some(other) => other.to_owned(),
    };
    ui.label(lang.fill("{}: lines read as {}", &[&name, &format]));
    let c = s.pipeline.counters();
    ui.label(lang.fill(
        "lines {} · parsed {} · malformed {} · dropped {} · {} Hz",
        &[
            &c.lines,
            &c.parsed,
            &c.malformed,
            &c.dropped,
            &format!("{:.0}", c.rate_hz),
        ],
    ));
    ui.horizontal(|ui| {
        ui.label(lang.tr("smoothing (readings)"));
        ui.add(egui::DragValue::new(&mut state.live.window).range(1..=MAX_WINDOW));
    });
    ui.horizontal_wrapped(|ui| {
        let Some(qc) = &s.qc else { return };
        let l = qc.limits;
        // No lamp's colour for a check without a limit.
        let within =
            |d: Option<f64>, limit: f64| d.filter(|_| limit.is_finite()).map(|d| d.abs() <= limit);
        let shown = |d: Option<f64>, digits: usize| {
            d.map_or_else(|| "—".to_owned(), |d| format!("{d:+.digits$}"))
        };
        lamp(
            ui,
            within(qc.d_gtotal_mg, l.gtotal_mg),
            // The same in both languages.
            &format!("gtotal {} mg", shown(qc.d_gtotal_mg, 2)),
        );
        lamp(
            ui,
            within(qc.d_btotal_nt, l.btotal_nt),
            &lang.fill("btotal {} nT", &[&shown(qc.d_btotal_nt, 0)]),
        );
        lamp(
            ui,
            within(qc.d_dip_deg, l.dip_deg),
            &lang.fill("dip {}°", &[&shown(qc.d_dip_deg, 3)]),
        );
    })
    .response
    .on_hover_text(lang.tr(
        "Measured − the place's reference (WMM2025, normal gravity); limits 2.5 mg, 300 nT, 0.45°",
    ));
    ui.horizontal_wrapped(|ui| match &s.recording {
        None => {
            if ui.button(lang.tr("Record")).clicked() && !s.start_recording() {
                live.problem = Some(Said::tr(tx(
                    "the format is not known yet: record once it is",
                )));
            }
        }
        Some(rec) => {
            ui.label(lang.fill("recording: {} rows", &[&rec.rows()]));
            if ui.button(lang.tr("Stop and save")).clicked() {
                // The shell saves it (the script's `export('csv:recording')` path) and stops it.
                ctx.export(crate::export::Action::Recording);
            }
        }
    });
}

/// Capture, the stillness, the stations' coverage and *To the Calibration tab*.
pub fn stations(live: &mut Live, state: &mut UiState, ctx: &LabCtx<'_>, ui: &mut egui::Ui) {
    let lang = ctx.lang;
    let Some(s) = &mut live.session else { return };
    ui.horizontal_wrapped(|ui| {
        if ui.button(lang.tr("Capture")).clicked() {
            s.capture();
        }
        ui.checkbox(&mut s.auto_capture, lang.tr("when still"));
        let still = s
            .stillness()
            .map_or_else(|| "—".to_owned(), |v| format!("{v:.1e}"));
        ui.label(lang.fill(
            "stillness {} (still below {})",
            &[&still, &format!("{:.1e}", s.still_below)],
        ))
        .on_hover_text(lang.tr(
            "The rms over the six channels of their standard deviation over the last second, \
             a fraction of |G| and |M|",
        ));
    });
    station_list(live, state, lang, ui);
}

/// The stations kept while no source is on, if there are any: what the next source continues.
pub fn kept_stations(live: &mut Live, state: &mut UiState, ctx: &LabCtx<'_>, ui: &mut egui::Ui) {
    if live.kept_stations.is_empty() {
        return;
    }
    let lang = ctx.lang;
    ui.label(
        RichText::new(lang.tr(
            "The stations captured are kept while no source is on: the next source continues them",
        ))
        .weak(),
    );
    station_list(live, state, lang, ui);
}

/// How many stations, their coverage, *To the Calibration tab* and *Forget the stations*.
fn station_list(live: &mut Live, state: &mut UiState, lang: Lang, ui: &mut egui::Ui) {
    let stations = live.stations();
    let count = stations.len();
    #[allow(clippy::cast_possible_truncation)]
    let uncovered = (uncovered_by(stations) * 100.0).round() as i64;
    ui.label(lang.fill(
        "stations: {}; {} % of the sphere's directions are more than 30° from every station",
        &[&count, &uncovered],
    ));
    ui.horizontal_wrapped(|ui| {
        if ui
            .add_enabled(
                count >= 3,
                egui::Button::new(lang.tr("To the Calibration tab")),
            )
            .clicked()
        {
            live.to_calibration = Some(StationsFile {
                name: lang.tr("live stations").to_owned(),
                stand: None,
                readings: live
                    .stations()
                    .iter()
                    .map(|st| Readings::from_array(st.readings))
                    .collect(),
            });
            state.calibration.field = true;
            state.analysis.shown = crate::analysis::Analysis::Calibration;
        }
        if ui
            .add_enabled(count > 0, egui::Button::new(lang.tr("Forget the stations")))
            .clicked()
        {
            live.forget_stations();
        }
    });
    if count < 3 {
        ui.label(
            RichText::new(lang.tr("a field calibration needs stations in many directions")).weak(),
        );
    }
}

/// α, θ, φ and ν, and |B|, over the last 30 s: each plot with ticks and units on both axes,
/// the y axes as wide as their labels need.
pub fn strip_chart(live: &Live, lang: Lang, ui: &mut egui::Ui) {
    /// Room for the y axis: its tick labels (`-59 700`) and its rotated label.
    const Y_AXIS_WIDTH: f32 = 64.0;
    let Some(s) = &live.session else { return };
    let now = s.clock_ms / 1000.0;
    let series = |k: usize| -> Vec<[f64; 2]> {
        s.history
            .iter()
            .filter_map(|p| p.values[k].map(|v| [p.t_s - now, v]))
            .collect()
    };
    // α and φ wrap at 360° and α is undefined near the vertical: a line is broken there, not
    // drawn across the plot (or across the gap) from 359° to 1°.
    let segments = |k: usize| -> Vec<Vec<[f64; 2]>> {
        let mut out: Vec<Vec<[f64; 2]>> = vec![Vec::new()];
        for p in &s.history {
            let last = out.last_mut().expect("never empty");
            match p.values[k] {
                Some(v) => {
                    if last.last().is_some_and(|q| (v - q[1]).abs() > 180.0) {
                        out.push(Vec::new());
                    }
                    out.last_mut().expect("never empty").push([p.t_s - now, v]);
                }
                None if !last.is_empty() => out.push(Vec::new()),
                None => {}
            }
        }
        out.retain(|segment| !segment.is_empty());
        out
    };
    let names = ["α", "θ", "φ", "", "ν"];
    // One colour a quantity (egui_plot's own sequence of hues).
    let colour = |i: usize| {
        #[allow(clippy::cast_precision_loss)]
        let hue = i as f32 * (5.0_f32.sqrt() - 1.0) / 2.0;
        egui::Color32::from(egui::ecolor::Hsva::new(hue, 0.85, 0.5, 1.0))
    };
    let drawn = [0, 1, 2, 4];
    // The legend above the plot, not over its right edge, where the newest readings are.
    super::super::legend::row(
        ui,
        drawn
            .iter()
            .enumerate()
            .map(|(i, &k)| (names[k], colour(i))),
    );
    Plot::new("live angles")
        .height(180.0)
        .include_x(-HISTORY_S)
        .include_x(0.0)
        .include_y(0.0)
        .include_y(360.0)
        .x_axis_label(lang.tr("time (s)"))
        .y_axis_label(lang.tr("angle (°)"))
        .y_axis_min_width(Y_AXIS_WIDTH)
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .show(ui, |plot| {
            for (i, &k) in drawn.iter().enumerate() {
                for segment in segments(k) {
                    plot.line(Line::new(names[k], PlotPoints::from(segment)).color(colour(i)));
                }
            }
        });
    let btotal = series(3);
    // At least ±100 nT about the data (a still board's |B| is nearly constant): several ticks.
    let (low, high) = btotal
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p[1]), hi.max(p[1]))
        });
    let mut plot = Plot::new("live btotal")
        .height(150.0)
        .include_x(-HISTORY_S)
        .include_x(0.0)
        .x_axis_label(lang.tr("time (s)"))
        .y_axis_label(lang.tr("|B| (nT)"))
        .y_axis_min_width(Y_AXIS_WIDTH)
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false);
    if low.is_finite() && high.is_finite() {
        let pad = (0.2 * (high - low)).max(100.0);
        plot = plot.include_y(low - pad).include_y(high + pad);
    }
    plot.show(ui, |plot| {
        plot.line(Line::new("|B|", PlotPoints::from(btotal)));
    });
}
