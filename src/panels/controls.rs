//! The angles panel: a slider for every input angle, grouped, and the paper's misprints.

use eframe::egui::{self, RichText};
use fluxgate_model::printed;
use fluxgate_review::layout_file::LayoutValues;

use crate::lab_ctx::LabCtx;
use crate::params::{Group, Param, Upper};
use crate::state::UiState;

/// The angles panel: where its sliders were drawn.
#[derive(Clone, Debug, Default)]
pub struct Controls {
    /// Where each slider was last drawn (points), for scripts that drag them.
    pub slider_rects: Vec<(Param, egui::Rect)>,
    /// The graphics backend, as the user should hear of it (`WebGPU`, `WebGL2`, `Vulkan`…).
    pub backend: String,
}

impl Controls {
    /// The angles panel: a slider for every input angle, grouped.
    pub fn ui(&mut self, state: &mut UiState, ctx: &LabCtx<'_>, ui: &mut egui::Ui) {
        let lang = ctx.lang;
        ui.heading(lang.tr("Angles"));
        ui.label(lang.tr(
            "A three-component fluxgate azimuth sensor with tilted fluxgates \
         (Milovzorov & Yasoveev, 2018). Move an angle; every number is recomputed.",
        ));
        self.slider_rects.clear();
        measured_strip(state, lang, ui);
        for group in Group::ALL {
            ui.add_space(6.0);
            ui.horizontal_wrapped(|ui| {
                ui.strong(lang.tr(group.title()));
                if ui
                    .small_button(lang.tr("Reset"))
                    .on_hover_text(
                        lang.fill("Set {} back to the defaults", &[&lang.tr(group.title())]),
                    )
                    .clicked()
                {
                    state.params.reset_group(group);
                }
            });
            for param in group.params() {
                self.slider(state, ctx, ui, param);
            }
            if group == Group::Field {
                crate::panels::place::ui(state, lang, ui);
            }
        }
        self.channels(state, ctx, ui, Group::Channels);
        self.believed(state, ctx, ui);
        state.params.wrap_directions();
        ui.add_space(8.0);
        let title = wrapped_title(
            ui,
            lang.tr("Misprints in the paper (the app uses the corrections)"),
        );
        egui::CollapsingHeader::new(title).show(ui, |ui| {
            for e in &printed::ERRATA {
                ui.label(RichText::new(lang.tr(e.place)).strong());
                ui.label(lang.fill("printed: {}", &[&lang.tr_str(e.printed)]));
                ui.label(lang.fill("correct: {}", &[&lang.tr_str(e.corrected)]));
                ui.add_space(4.0);
            }
        });
        if !state.appearance.lecture {
            // What a lecture does not need.
            ui.add_space(4.0);
            ui.label(
                RichText::new(lang.fill("Renderer: {}", &[&self.backend]))
                    .small()
                    .weak(),
            );
        }
    }
}

/// With Shift held, an arrow key moves a focused slider by ten steps: the slider itself has
/// just moved it by one, this adds the other nine (clamped to the slider's range).
fn shift_nudge(ui: &egui::Ui, value: &mut f64, step: f64, range: std::ops::RangeInclusive<f64>) {
    let (shift, left, right) = ui.input(|i| {
        (
            i.modifiers.shift,
            i.num_presses(egui::Key::ArrowLeft),
            i.num_presses(egui::Key::ArrowRight),
        )
    });
    if !shift || left == right {
        return;
    }
    let presses =
        f64::from(u32::try_from(right).unwrap_or(0)) - f64::from(u32::try_from(left).unwrap_or(0));
    *value = (*value + 9.0 * step * presses).clamp(*range.start(), *range.end());
}

/// `text` laid out to wrap at `width` points, in `style`.
///
/// egui never wraps a slider's label or a collapsing header's title: a panel grew to fit them
/// (and stayed wider after, issue 17 item 3), or clipped them (a tablet held upright, issue
/// 15). The panel keeps its width ([`crate::app`]'s placement), and text laid out here wraps at
/// it; where it fits, it is the same single line.
fn wrapped(
    ui: &egui::Ui,
    text: &str,
    width: f32,
    style: egui::TextStyle,
) -> std::sync::Arc<egui::Galley> {
    egui::WidgetText::from(text).into_galley(ui, Some(egui::TextWrapMode::Wrap), width, style)
}

/// A collapsing header's title, wrapped where the panel cannot grow to fit it ([`wrapped`]).
fn wrapped_title(ui: &egui::Ui, title: &str) -> egui::WidgetText {
    let spacing = ui.spacing();
    let width = ui.available_width() - spacing.indent - spacing.button_padding.x;
    wrapped(ui, title, width, egui::TextStyle::Button).into()
}

/// While measured readings are shown: where they came from, that the orientation sliders
/// show the angles solved from them, and the way back to the simulation.
fn measured_strip(state: &mut UiState, lang: crate::i18n::Lang, ui: &mut egui::Ui) {
    use crate::state::measured::MeasuredSource;
    let Some(measured) = state.measured else {
        return;
    };
    let from = match measured.source {
        MeasuredSource::Survey { station } => {
            lang.fill("Readings from the survey, station {}", &[&(station + 1)])
        }
        MeasuredSource::Live => lang.tr("Readings from the live sensor").to_owned(),
    };
    egui::Frame::group(ui.style()).show(ui, |ui| {
        ui.strong(from);
        ui.label(lang.tr(
            "α, θ, φ and ν show the angles the exact method solves from these readings \
             with the believed layout; they follow the data, not the sliders.",
        ));
        if ui.button(lang.tr("Back to the simulation")).clicked() {
            crate::readout::back_to_simulation(state);
        }
    });
}

/// Less room than this (points) beside a slider, and its label goes on a line of its own below
/// it rather than wrapping into a narrow column.
const MIN_LABEL_BESIDE: f32 = 80.0;

impl Controls {
    /// One angle's slider, with its hover text and keyboard nudges; its rectangle is recorded.
    ///
    /// The label is egui's slider label, except that it wraps: egui's never does, and a narrow
    /// panel (a tablet held upright) would clip it.
    fn slider(&mut self, state: &mut UiState, ctx: &LabCtx<'_>, ui: &mut egui::Ui, param: Param) {
        let lang = ctx.lang;
        let range = param.range();
        // The dip follows the place when it is switched to; the orientation and the dip
        // follow measured readings while they are shown.
        let from_data = state.measured.is_some()
            && matches!(param, Param::Alpha | Param::Theta | Param::Phi | Param::Dip);
        let enabled = !(from_data || param == Param::Dip && state.place.dip_from_place);
        let value = state.params.get_mut(param);
        let text = format!("{} {}", param.symbol(), lang.tr(param.plain_name()));
        let label = |ui: &mut egui::Ui| {
            let width = ui.available_width();
            ui.add(egui::Label::new(wrapped(
                ui,
                &text,
                width,
                egui::TextStyle::Body,
            )))
        };
        // What became of a typed value (wrapped, clamped, refused): said under the field.
        let typed = std::cell::Cell::new(None);
        let wraps = range.upper == Upper::Exclusive;
        let row = ui.add_enabled_ui(enabled, |ui| {
            let row = ui.horizontal(|ui| {
                let slider = ui.add(
                    egui::Slider::new(value, range.lo..=range.hi)
                        .suffix(param.unit())
                        .step_by(param.step())
                        .fixed_decimals(param.decimals())
                        .clamping(egui::SliderClamping::Edits)
                        .custom_parser(super::typed::parser(
                            &typed,
                            range.lo,
                            range.hi,
                            wraps,
                            param.unit(),
                        )),
                );
                let beside = ui.available_width() >= MIN_LABEL_BESIDE;
                (slider, beside.then(|| label(ui)))
            });
            let (slider, beside) = row.inner;
            super::typed::note(ui, &slider, typed.take(), param.unit());
            let label = beside.unwrap_or_else(|| label(ui));
            // Named as egui names a slider with a label (the number beside it takes its name
            // from the slider), so screen readers and the UI tests find it by its label.
            ui.ctx().accesskit_node_builder(slider.id, |node| {
                node.set_label(text.as_str());
            });
            let rect = row.response.rect.union(label.rect);
            (slider | label, rect)
        });
        let (response, rect) = row.inner;
        let response = response.on_hover_text(lang.tr(param.explanation()));
        if response.has_focus() {
            shift_nudge(ui, value, param.step(), range.lo..=range.hi);
        }
        self.slider_rects.push((param, rect));
    }

    /// The twelve channel terms of `group` ([`Group::Channels`] or [`Group::BelievedChannels`]),
    /// folded away until opened (most lessons never touch them), with their own reset.
    fn channels(&mut self, state: &mut UiState, ctx: &LabCtx<'_>, ui: &mut egui::Ui, group: Group) {
        let lang = ctx.lang;
        let title = lang.tr(group.title());
        let open = !match group {
            Group::BelievedChannels => state.params.believed.is_none_or(|b| b.ideal_channels()),
            _ => state.params.built.ideal_channels(),
        };
        egui::CollapsingHeader::new(wrapped_title(ui, title))
            .id_salt(group.title())
            .default_open(open)
            .show(ui, |ui| {
                ui.label(
                    RichText::new(lang.tr(
                        "Each reading is scale × component + bias; the instrument takes away the \
                     believed bias and scale before recovering the angles.",
                    ))
                    .small(),
                );
                if ui
                    .small_button(lang.tr("Ideal channels"))
                    .on_hover_text(lang.tr("Every bias 0, every scale 1"))
                    .clicked()
                {
                    state.params.reset_group(group);
                }
                for param in group.params() {
                    self.slider(state, ctx, ui, param);
                }
            });
    }

    /// "The instrument believes…": by default the same layout as built; switched off, eight
    /// sliders of its own (the drawing, or a calibration) and a one-click copy of the build.
    fn believed(&mut self, state: &mut UiState, ctx: &LabCtx<'_>, ui: &mut egui::Ui) {
        let lang = ctx.lang;
        ui.add_space(6.0);
        let params = &mut state.params;
        ui.horizontal_wrapped(|ui| {
            ui.strong(lang.tr(Group::Believed.title()));
            let mut same = params.believed.is_none();
            if ui
                .checkbox(&mut same, lang.tr("the same as built"))
                .on_hover_text(lang.tr(
                    "Whether the algorithm knows the layout exactly as built. Switch off to give \
                 it a layout of its own: the drawing, or what a calibration found.",
                ))
                .changed()
            {
                params.believed = if same { None } else { Some(params.built) };
            }
        });
        if params.believed.is_none() {
            return;
        }
        ui.horizontal_wrapped(|ui| {
            if ui
                .small_button(lang.tr("Copy from as built"))
                .on_hover_text(lang.tr("Set every believed angle, bias and scale to the built one"))
                .clicked()
            {
                params.believed = Some(params.built);
            }
            if ui
                .small_button(lang.tr("The drawing"))
                .on_hover_text(
                    lang.tr("Believe β1, β2 only: every deviation zero, every channel ideal"),
                )
                .clicked()
            {
                let drawing = LayoutValues::of(&params.layout().as_drawn());
                params.believed = Some(drawing);
            }
        });
        for param in Param::BELIEVED {
            self.slider(state, ctx, ui, param);
        }
        self.channels(state, ctx, ui, Group::BelievedChannels);
    }
}
