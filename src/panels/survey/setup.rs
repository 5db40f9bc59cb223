//! The Survey tab's choices: the survey file and its *Open…* buttons, the profile (a
//! built-in, a profile file, or the columns, signs, units and scales picked here from the
//! survey's header), the reference (the place and date, or numbers) and the limits (the
//! common defaults, a limits file, or each station's own from the Budget tab's tolerance).
//! What is picked here is what the QC export's command says: a picked profile is saved as
//! the profile file it names, and a picked profile is checked by the review crate's own
//! parser ([`ToolProfile::parse`] of its file), so the lab refuses what the CLI would.

use eframe::egui::{self, RichText};
use fluxgate_review::profile::{Columns, FieldUnit, GravityUnit, READINGS, Reference};
use fluxgate_review::profile::{STANDARD_GRAVITY, ToolProfile};
use fluxgate_review::qc::Limits;

use super::{LimitsChoice, ProfileChoice, ReferenceChoice, Survey};
use crate::files::Destination;
use crate::i18n::{Lang, tx};
use crate::lab_ctx::LabCtx;
use crate::state::UiState;

/// The choices, above the survey's results.
pub fn ui(survey: &mut Survey, state: &UiState, ctx: &LabCtx<'_>, ui: &mut egui::Ui) {
    let lang = ctx.lang;
    ui.horizontal_wrapped(|ui| {
        let _ = open_button(ctx, ui, tx("Open a survey file…"), Destination::Survey);
        let _ = open_button(ctx, ui, tx("Open a profile file…"), Destination::Profile);
        let _ = open_button(ctx, ui, tx("Open a limits file…"), Destination::Limits);
    });
    profile(survey, lang, ui);
    if let ProfileChoice::Picked(picked) = &mut survey.profile {
        let header = survey
            .source
            .as_ref()
            .map(|(_, text)| crate::survey::header_names(text))
            .unwrap_or_default();
        picker(picked, &header, lang, ui);
    }
    reference(survey, state, lang, ui);
    limits(survey, state, lang, ui);
}

/// An *Open…* button (`label`, English): the browser's file picker for `destination`;
/// natively a disabled button saying to drop the file. Whether it was clicked (a menu
/// closes then).
pub fn open_button(
    ctx: &LabCtx<'_>,
    ui: &mut egui::Ui,
    label: &'static str,
    destination: Destination,
) -> bool {
    let lang = ctx.lang;
    #[cfg(target_arch = "wasm32")]
    {
        let clicked = ui.button(lang.tr(label)).clicked();
        if clicked && let Err(why) = crate::web::files::pick(ctx.inbox, destination, ui.ctx()) {
            ctx.notify(
                crate::notice::Said::tr("file picker"),
                crate::notice::NoticeKind::Refused,
                vec![why],
            );
        }
        clicked
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        let _ = destination;
        ui.add_enabled(false, egui::Button::new(lang.tr(label)))
            .on_disabled_hover_text(lang.tr("Drop the file onto the window"));
        false
    }
}

/// The profile: the built-ins, the profile file opened, or the columns picked here.
fn profile(survey: &mut Survey, lang: Lang, ui: &mut egui::Ui) {
    ui.horizontal_wrapped(|ui| {
        ui.label(lang.tr("Profile:"));
        for name in ["normalised", "si"] {
            let chosen = survey.profile == ProfileChoice::BuiltIn(name);
            if ui.selectable_label(chosen, name).clicked() {
                survey.profile = ProfileChoice::BuiltIn(name);
            }
        }
        if let Some((name, file)) = &survey.profile_file {
            let chosen = matches!(&survey.profile, ProfileChoice::File(n, _) if n == name);
            if ui.selectable_label(chosen, name.as_str()).clicked() {
                survey.profile = ProfileChoice::File(name.clone(), file.clone());
            }
        }
        let picked = matches!(survey.profile, ProfileChoice::Picked(_));
        if ui
            .selectable_label(picked, lang.tr("picked here"))
            .on_hover_text(lang.tr(
                "Pick the survey header's columns for gx, gy, gz and Fx, Fy, Fz, their signs, \
                 units and scales; saved as the profile file the QC table's command names",
            ))
            .clicked()
            && !picked
        {
            survey.profile = ProfileChoice::Picked(Box::new(survey.profile.profile()));
        }
    })
    .response
    .on_hover_text(lang.tr(
        "normalised: gx … Fz in the model's units (fractions of the reference); si: the same \
         columns in m/s² and nT; or drop a profile file (JSON) naming the columns, signs \
         and units",
    ));
}

/// The columns, signs, unit and scale of each sensor, picked from `header`: a line of three
/// columns with their signs, and a line of the unit and scale, for each sensor (narrow enough
/// for the analysis panel).
fn picker(profile: &mut ToolProfile, header: &[String], lang: Lang, ui: &mut egui::Ui) {
    let ToolProfile { gravity, field } = profile;
    ui.group(|ui| {
        let g = (&READINGS[..3], tx("gravity unit"));
        sensor(ui, lang, header, g, gravity, &GravityUnit::ALL);
        let f = (&READINGS[3..], tx("field unit"));
        sensor(ui, lang, header, f, field, &FieldUnit::ALL);
    });
}

/// One sensor's lines of the picker.
fn sensor<U: Copy + PartialEq>(
    ui: &mut egui::Ui,
    lang: Lang,
    header: &[String],
    (readings, unit_label): (&[&str], &'static str),
    columns: &mut Columns<U>,
    units: &[(&'static str, U)],
) {
    ui.horizontal_wrapped(|ui| {
        for (k, reading) in readings.iter().enumerate() {
            egui::ComboBox::from_label(*reading)
                .width(56.0)
                .selected_text(columns.names[k].as_str())
                .show_ui(ui, |ui| {
                    for name in header {
                        ui.selectable_value(&mut columns.names[k], name.clone(), name.as_str());
                    }
                });
            let mut flipped = columns.signs[k] < 0.0;
            if ui
                .toggle_value(&mut flipped, format!("−{reading}"))
                .on_hover_text(lang.tr("The column's sign flipped (−1)"))
                .changed()
            {
                columns.signs[k] = if flipped { -1.0 } else { 1.0 };
            }
            ui.add_space(4.0);
        }
    });
    ui.horizontal_wrapped(|ui| {
        let unit_name = units
            .iter()
            .find(|(_, u)| *u == columns.unit)
            .map_or("", |(n, _)| n);
        egui::ComboBox::from_label(lang.tr(unit_label))
            .width(56.0)
            .selected_text(unit_name)
            .show_ui(ui, |ui| {
                for (name, unit) in units {
                    ui.selectable_value(&mut columns.unit, *unit, *name);
                }
            })
            .response
            .on_hover_text(lang.tr("The unit of sign × scale × raw"));
        ui.label(lang.tr("scale"));
        ui.add(egui::DragValue::new(&mut columns.scale).speed(0.001))
            .on_hover_text(lang.tr("Multiplies each raw value (for counts)"));
    });
}

/// The reference: the place and date, or numbers.
fn reference(survey: &mut Survey, state: &UiState, lang: Lang, ui: &mut egui::Ui) {
    ui.horizontal_wrapped(|ui| {
        ui.label(lang.tr("Reference:"));
        let from_place = survey.reference == ReferenceChoice::Place;
        if ui
            .selectable_label(from_place, lang.tr("the place and date"))
            .on_hover_text(lang.tr(
                "WMM2025 and WGS 84 normal gravity at the Place on Earth section's place and date",
            ))
            .clicked()
        {
            survey.reference = ReferenceChoice::Place;
        }
        if ui
            .selectable_label(!from_place, lang.tr("numbers"))
            .clicked()
            && from_place
        {
            let now = survey.reference_now(state, lang).unwrap_or(Reference {
                gravity: STANDARD_GRAVITY,
                field: 50_000.0,
                dip: 70.0,
            });
            survey.reference = ReferenceChoice::Given(now);
        }
    });
    if let ReferenceChoice::Given(r) = &mut survey.reference {
        ui.horizontal_wrapped(|ui| {
            ui.label(lang.tr("field (nT)"));
            ui.add(
                egui::DragValue::new(&mut r.field)
                    .range(1.0..=1e6)
                    .speed(10.0),
            );
            ui.label(lang.tr("dip (°)"));
            ui.add(
                egui::DragValue::new(&mut r.dip)
                    .range(-90.0..=90.0)
                    .speed(0.01),
            );
            ui.label(lang.tr("gravity (m/s²)"));
            ui.add(
                egui::DragValue::new(&mut r.gravity)
                    .range(1.0..=100.0)
                    .speed(0.001),
            );
        });
    } else if let Ok(r) = survey.reference_now(state, lang) {
        ui.label(
            RichText::new(lang.fill(
                "the Earth there: {} nT, dip {}°, gravity {} m/s²",
                &[
                    &format!("{:.0}", r.field),
                    &format!("{:.2}", r.dip),
                    &format!("{:.5}", r.gravity),
                ],
            ))
            .small(),
        );
    }
}

/// The limits: the common defaults, the limits file opened, or each station's own from the
/// Budget tab's tolerance; and which are in use.
fn limits(survey: &mut Survey, state: &UiState, lang: Lang, ui: &mut egui::Ui) {
    ui.horizontal_wrapped(|ui| {
        ui.label(lang.tr("Limits:"));
        let choice = &mut survey.limits;
        ui.selectable_value(
            choice,
            LimitsChoice::Defaults,
            lang.tr("the common defaults"),
        );
        if let Some((name, file)) = &survey.limits_file {
            let chosen = LimitsChoice::File(name.clone(), *file);
            let on = *choice == chosen;
            if ui.selectable_label(on, name.as_str()).clicked() {
                *choice = chosen;
            }
        }
        ui.selectable_value(
            choice,
            LimitsChoice::Budget,
            lang.tr("from the tool's budget"),
        )
        .on_hover_text(lang.tr(
            "Each station's own limits: three times the linearised 1σ of the total \
                 gravity, total field and dip at its orientation, for the build the Budget \
                 tab's tolerance describes (`fluxgate qc --limits-from`)",
        ));
    });
    let in_use = match &survey.limits {
        LimitsChoice::Defaults => fixed(lang, &Limits::default(), lang.tr("the common defaults")),
        LimitsChoice::File(name, l) => fixed(lang, l, name),
        LimitsChoice::Budget => {
            let terms = state.budget.tolerance().terms().count();
            if terms == 0 {
                lang.tr(
                    "limits: the Budget tab's tolerance has no term, so no station has a \
                     limit; set its 1σ there",
                )
                .to_owned()
            } else {
                lang.fill(
                    "limits: each station's own, 3σ of the Budget tab's tolerance ({} terms) \
                     at its orientation (the table's lim columns, the plot's band)",
                    &[&terms],
                )
            }
        }
    };
    ui.label(RichText::new(in_use).small().weak());
}

/// The line saying fixed limits and where they come from.
fn fixed(lang: Lang, l: &Limits, from: &str) -> String {
    lang.fill(
        "limits: {} mg, {} nT, {}° ({})",
        &[&l.gtotal_mg, &l.btotal_nt, &l.dip_deg, &from],
    )
}
