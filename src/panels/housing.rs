//! The housing trade-off: the bore a tilted core needs and the azimuth error the tilt costs,
//! against β (the paper's reason to tilt, quantified), and a cross-section of the bore with
//! the cores to scale at the current β1, β2. The bore comes from `fluxgate_review::Core`, the
//! error from a small tolerance budget per β (the Budget tab's tolerance and method), run a
//! few tilts per frame.

use eframe::egui::{self, Color32, RichText, Stroke};
use egui_plot::{Line, Plot, PlotPoint, PlotPoints, Text, VLine};
use fluxgate_review::{BudgetSpec, Core, TILT_TRIALS, tilt_p95};

use crate::figures::Figure;
use crate::format::{WARN, on_theme};
use crate::i18n::Lang;
use crate::lab_ctx::LabCtx;
use crate::messages::housing_error;
use crate::panels::axes;
use crate::panels::export_menu::{self, Action};
use crate::state::UiState;

pub use crate::state::housing::HousingSettings;

/// Tilts on the curve, degrees: every fifth row of the CSV export (`csv:housing`, 0° to 80°
/// by 1°), whose `p95_abs_alpha` column has the same numbers (the same engine function,
/// [`tilt_p95`], on the same budget); to 80° as the bore's curve and the axis go (it stopped
/// at 75°, short of both).
const BETAS: [f64; 17] = [
    0.0, 5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 35.0, 40.0, 45.0, 50.0, 55.0, 60.0, 65.0, 70.0, 75.0,
    80.0,
];
/// Trials of each tilt's budget: enough for a p95 to a few per cent.
const TRIALS_PER_TILT: u64 = TILT_TRIALS;

/// The p95 |α error| against β for one tolerance and method, filled in a few tilts a frame.
#[derive(Clone, Debug, Default)]
pub struct TiltErrors {
    key: Option<BudgetSpec>,
    /// `[β, p95 |α error|]`, β from 0° to 80° by 5°, as far as computed.
    pub points: Vec<[f64; 2]>,
}

impl TiltErrors {
    /// Computes the next tilts (for about `budget_ms`) of the curve for `base` (its believed
    /// layout's β1 = β2 = β with the deviations it has).
    fn update(&mut self, base: &BudgetSpec, budget_ms: f64) {
        let base = BudgetSpec {
            samples: TRIALS_PER_TILT,
            ..*base
        };
        if self.key != Some(base) {
            self.key = Some(base);
            self.points.clear();
        }
        let start = crate::clock::now_ms();
        while self.points.len() < BETAS.len() && crate::clock::now_ms() - start < budget_ms {
            let beta = BETAS[self.points.len()];
            let p95 = tilt_p95(&base, beta);
            self.points.push([beta, p95.unwrap_or(f64::NAN)]);
        }
    }
}

/// The housing tab: its error-against-tilt curve, filled in over frames.
#[derive(Clone, Debug, Default)]
pub struct Housing {
    /// The p95 azimuth error against the tilt.
    pub tilt_errors: TiltErrors,
}

impl Housing {
    /// The core's inputs, the bore and error plots against β, the cross-section, and the
    /// Export menu.
    pub fn ui(&mut self, state: &mut UiState, ctx: &LabCtx<'_>, ui: &mut egui::Ui) {
        let lang = ctx.lang;
        let settings = &mut state.housing;
        inputs(settings, ui, lang);
        let core = match Core::new(settings.length, settings.diameter) {
            Ok(core) => core,
            Err(e) => {
                ui.label(RichText::new(housing_error(lang, &e)).color(on_theme(WARN, ui)));
                return;
            }
        };
        let params = state.params;
        let spec = state.budget.spec(&params);
        self.tilt_errors.update(&spec, ctx.work_budget_ms);
        if self.tilt_errors.points.len() < BETAS.len() {
            ui.ctx().request_repaint();
        }
        let bore: Vec<[f64; 2]> = (0..=80)
            .filter_map(|b| {
                core.fit(f64::from(b))
                    .ok()
                    .map(|f| [f64::from(b), f.inner_diameter])
            })
            .collect();
        let beta_now = params.built.get(fluxgate_model::LayoutKey::Beta1);
        let width = ui.available_width();
        let top = ui.cursor().min;
        let marker = on_theme(MARKER, ui);
        let marker_label = lang.fill("current β1 = {}°", &[&format!("{beta_now:.1}")]);
        tilt_plot("housing bore", width, lang.tr("bore (mm)")).show(ui, |plot| {
            plot.line(
                Line::new(lang.tr("bore diameter"), PlotPoints::from(bore))
                    .color(Color32::from_rgb(0x00, 0x72, 0xB2))
                    .width(2.0),
            );
            current_beta(plot, beta_now, marker, &marker_label);
        });
        let errors: Vec<[f64; 2]> = self
            .tilt_errors
            .points
            .iter()
            .copied()
            .filter(|p| p[1].is_finite())
            .collect();
        // Δα as the Budget and Compare tabs write it: the label fits beside the plot in
        // Russian too («p95 |погрешность α| (°)» ran past it).
        tilt_plot("housing error", width, lang.tr("p95 |Δα| (°)"))
            .x_axis_label(lang.tr("tilt β1 = β2 (°)"))
            .show(ui, |plot| {
                plot.line(
                    Line::new(lang.tr("p95 azimuth error"), PlotPoints::from(errors))
                        .color(Color32::from_rgb(0xD5, 0x5E, 0x00))
                        .width(2.0),
                );
                current_beta(plot, beta_now, marker, "");
            });
        ui.label(lang.fill(
            "Error: the Budget tab's tolerance and method, {} trials per tilt, deviations as \
             believed. Line: the current β1.",
            &[&TRIALS_PER_TILT],
        ));
        cross_section(
            ui,
            &core,
            params.built.get(fluxgate_model::LayoutKey::Beta1),
            params.built.get(fluxgate_model::LayoutKey::Beta2),
            lang,
        );
        // To the bottom of the cross-section, not the cursor below it (which is past the item
        // spacing, where the next row's first pixels would be in the picture).
        let drawn =
            egui::Rect::from_min_max(top, egui::pos2(top.x + width, ui.min_rect().bottom()));
        ctx.figure_drawn(ui, Figure::Housing, drawn);
        if self.tilt_errors.points.len() < BETAS.len() {
            ctx.figure_incomplete(Figure::Housing);
        }
        let items = [(
            lang.tr("CSV: bore, axial extent, noise gain and p95 azimuth error against β (fluxgate housing)")
                .to_owned(),
            Action::Housing,
        )];
        export_menu::ui(ctx, ui, Figure::Housing, &items);
    }
}

/// The current β's marker: the Okabe–Ito reddish purple, apart from both curves' colours and
/// from the grey grid.
pub const MARKER: Color32 = Color32::from_rgb(0xCC, 0x79, 0xA7);

/// Width of the plots' y axes (their label and tick labels), the same for both so that their
/// x axes line up; egui_plot widens an axis whose label and ticks need more (ticks up to
/// "100" fit).
const Y_AXIS_WIDTH: f32 = 56.0;

/// Each plot's height, points, its x axis included: a frame of 125, as tall as the longest y
/// axis label, «внутр. диаметр (мм)» (`tests/readability.rs` holds them beside their plots).
const PLOT_HEIGHT: f32 = 140.0;

/// One of the two plots against the tilt: the x axis 0–80° with a labelled tick every 10°
/// (egui_plot's default shows only "0" at this width), linked to the other plot's, and a y
/// axis of the same width as the other plot's, from 0, with about four round ticks
/// ([`axes`]).
fn tilt_plot<'a>(id: &'a str, width: f32, y_label: &str) -> Plot<'a> {
    Plot::new(id)
        .height(PLOT_HEIGHT)
        .width(width)
        .link_axis(egui::Id::unique("housing plots"), [true, false])
        .custom_x_axes(vec![axes::x_axis()])
        .custom_y_axes(vec![axes::y_axis()])
        .y_grid_spacer(axes::grid(4.0))
        .y_axis_label(y_label)
        .y_axis_min_width(Y_AXIS_WIDTH)
        .include_x(0.0)
        .include_x(80.0)
        .include_y(0.0)
}

/// The current β as a thick coloured line across a plot, named at its foot (on the side with
/// room) when `label` is not empty.
fn current_beta(plot: &mut egui_plot::PlotUi<'_>, beta: f64, colour: Color32, label: &str) {
    plot.vline(VLine::new("", beta).color(colour).width(2.5));
    if !label.is_empty() {
        let anchor = if beta > 50.0 {
            egui::Align2::RIGHT_BOTTOM
        } else {
            egui::Align2::LEFT_BOTTOM
        };
        plot.text(
            Text::new(
                "",
                PlotPoint::new(beta, 0.0),
                RichText::new(format!(" {label} ")).text_style(egui::TextStyle::Body),
            )
            .color(colour)
            .anchor(anchor),
        );
    }
}

/// The core's length and diameter.
fn inputs(settings: &mut HousingSettings, ui: &mut egui::Ui, lang: Lang) {
    ui.horizontal_wrapped(|ui| {
        let label = ui.label(lang.tr("core length L"));
        let (length, mm) = (crate::address::CORE_LENGTH, lang.tr(" mm"));
        super::typed::drag(ui, &mut settings.length, length, 1.0, mm).labelled_by(label.id);
        let label = ui.label(lang.tr("diameter d"));
        let diameter = crate::address::CORE_DIAMETER;
        super::typed::drag(ui, &mut settings.diameter, diameter, 1.0, mm).labelled_by(label.id);
    });
}

/// The bore (for the larger of the two tilts) with F_x's and F_y's cores projected on the
/// cross-section and F_z end-on at the centre, to scale.
fn cross_section(ui: &mut egui::Ui, core: &Core, beta1: f64, beta2: f64, lang: Lang) {
    let fits = [beta1, beta2].map(|b| core.fit(b.clamp(-89.0, 89.0)));
    let (Ok(f1), Ok(f2)) = (fits[0], fits[1]) else {
        return;
    };
    let bore = f1.inner_diameter.max(f2.inner_diameter);
    let flat = core.fit(0.0).map_or(f64::NAN, |f| f.inner_diameter);
    ui.label(lang.fill(
        "Cross-section at β1 = {}°, β2 = {}°: bore {} mm (flat cores need {} mm)",
        &[
            &format!("{beta1:.1}"),
            &format!("{beta2:.1}"),
            &format!("{bore:.2}"),
            &format!("{flat:.2}"),
        ],
    ));
    let side = 170.0_f32;
    let (rect, _) = ui.allocate_exact_size(egui::vec2(side, side), egui::Sense::hover());
    let painter = ui.painter_at(rect);
    let c = rect.center();
    #[allow(clippy::cast_possible_truncation)]
    let scale = (f64::from(side) * 0.45 / (bore / 2.0)) as f32;
    let mm = |v: f64| {
        #[allow(clippy::cast_possible_truncation)]
        let v = v as f32;
        v * scale
    };
    let ink = ui.visuals().text_color();
    painter.circle_stroke(c, mm(bore / 2.0), Stroke::new(1.5, ink));
    // A core tilted by β out of the section projects to a rectangle L cos β long, d wide.
    let (l, d) = (core.length(), core.diameter());
    for (beta, along_x, colour) in [
        (beta1, true, Color32::from_rgb(0xD5, 0x5E, 0x00)),
        (beta2, false, Color32::from_rgb(0x56, 0xB4, 0xE9)),
    ] {
        let half_long =
            mm(l * beta.to_radians().cos() / 2.0 + d * beta.to_radians().sin().abs() / 2.0);
        let half_wide = mm(d / 2.0);
        let r = if along_x {
            egui::Rect::from_center_size(c, egui::vec2(2.0 * half_long, 2.0 * half_wide))
        } else {
            egui::Rect::from_center_size(c, egui::vec2(2.0 * half_wide, 2.0 * half_long))
        };
        painter.rect_filled(r, 1.0, colour.gamma_multiply(0.6));
    }
    painter.circle_filled(c, mm(d / 2.0), Color32::from_rgb(0xF0, 0xE4, 0x42));
}
