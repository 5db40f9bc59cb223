//! The place on Earth, under the dip slider: latitude, longitude, altitude and date → WMM2025's
//! dip, declination and field ([`fluxgate_review::place`]); named places; a switch that makes
//! the dip follow the place (or leaves it to the slider). The true azimuth α + D is shown
//! with the readouts.

use eframe::egui::{self, RichText};
use fluxgate_review::place::{self, PlaceError, Zone};

use crate::format::{BAD, WARN, on_theme};
use crate::i18n::{Lang, tx};
use crate::state::UiState;

pub use crate::state::place::PlaceSettings;

/// Named places: a high-latitude field where the horizontal field is weak, the West Siberian
/// fields, the North Sea, the equator, and two near the north magnetic pole. The names are
/// English (shown through [`Lang::tr`]).
pub const NAMED: [(&str, f64, f64); 6] = [
    (tx("Prudhoe Bay, Alaska"), 70.26, -148.6),
    (tx("Surgut, West Siberia"), 61.25, 73.4),
    (tx("Aberdeen, North Sea"), 57.15, -2.1),
    (tx("Singapore, near the equator"), 1.35, 103.8),
    (tx("Resolute Bay, Canada (caution zone)"), 74.7, -94.9),
    (tx("By the north magnetic pole (blackout)"), 85.8, 139.0),
];

/// A place's (or a date's) problem in `lang`: the review crate's own words in English.
#[must_use]
pub fn place_error(lang: Lang, error: &PlaceError) -> String {
    if lang == Lang::En {
        return error.to_string();
    }
    match error {
        PlaceError::Latitude(v) => lang.fill("latitude {}° is not within −90° to 90°", &[v]),
        PlaceError::Longitude(v) => lang.fill("longitude {}° is not within −180° to 360°", &[v]),
        PlaceError::Altitude(v) => lang.fill(
            "altitude {} km is not within −1 to 850 km above the WGS 84 ellipsoid",
            &[v],
        ),
        PlaceError::Date(why) => date_problem(lang, why),
        PlaceError::OutsideModel(date) => lang.fill(
            "{} is outside WMM2025's span, 2025-01-01 to 2029-12-31",
            &[date],
        ),
    }
}

/// A date's problem, as the review crate words it, in `lang` (read back from its English;
/// words it does not know are left as they are).
fn date_problem(lang: Lang, why: &str) -> String {
    let between = |prefix: &str, suffix: &str| {
        why.strip_prefix(prefix)
            .and_then(|rest| rest.strip_suffix(suffix))
            .map(str::to_owned)
    };
    if let Some(text) = between("`", "` is not a date YYYY-MM-DD") {
        lang.fill("`{}` is not a date YYYY-MM-DD", &[&text])
    } else if let Some(text) = between("`", "` is not a day of the calendar") {
        lang.fill("`{}` is not a day of the calendar", &[&text])
    } else if let Some(month) = between("month ", " does not exist") {
        lang.fill("month {} does not exist", &[&month])
    } else if let Some(date) = between("", " is not a day of the calendar") {
        lang.fill("{} is not a day of the calendar", &[&date])
    } else {
        why.to_owned()
    }
}

/// Sets the dip from the place when it follows it (a place without a field leaves it).
pub fn follow(state: &mut UiState) {
    let settings = state.place;
    if settings.dip_from_place
        && let Ok(field) = settings.field()
        && field.dip_deg.to_bits() != state.params.dip.to_bits()
    {
        state.params.dip = field.dip_deg.clamp(-90.0, 90.0);
    }
}

/// The place section.
pub fn ui(state: &mut UiState, lang: Lang, ui: &mut egui::Ui) {
    let id = ui.make_persistent_id("place date text");
    egui::CollapsingHeader::new(lang.tr("Place on Earth (WMM2025)"))
        .id_salt("place")
        .show(ui, |ui| {
            let settings = &mut state.place;
            ui.checkbox(&mut settings.dip_from_place, lang.tr("ν from the place"))
                .on_hover_text(
                    lang.tr(
                        "The dip follows the place and date (WMM2025); off: the slider sets it",
                    ),
                );
            ui.horizontal_wrapped(|ui| {
                // A latitude past a pole is clamped, a longitude past a full turn wraps.
                for (label, value, range, outside) in [
                    (
                        lang.tr("lat"),
                        &mut settings.latitude,
                        -90.0..=90.0,
                        super::typed::Outside::Clamp,
                    ),
                    (
                        lang.tr("lon"),
                        &mut settings.longitude,
                        -180.0..=360.0,
                        super::typed::Outside::Wrap,
                    ),
                ] {
                    let l = ui.label(label);
                    super::typed::drag_field(ui, value, range, outside, "°", |d| {
                        d.speed(0.05).max_decimals(4)
                    })
                    .labelled_by(l.id);
                }
                let l = ui.label(lang.tr("alt"));
                let km = lang.tr(" km");
                super::typed::drag(ui, &mut settings.altitude_km, -1.0..=850.0, 0.1, km)
                    .labelled_by(l.id);
            });
            date_field(ui, lang, id, settings);
            ui.menu_button(lang.tr("Named places"), |ui| {
                for (name, lat, lon) in NAMED {
                    if ui.button(lang.tr(name)).clicked() {
                        settings.latitude = lat;
                        settings.longitude = lon;
                        ui.close();
                    }
                }
            });
            match settings.field() {
                Ok(f) => {
                    // Each quantity whole, wrapped between quantities (one label broke between
                    // "H" and "12140 nT" at 1440 wide).
                    ui.horizontal_wrapped(|ui| {
                        for (template, value) in [
                            ("D {}°", format!("{:+.2}", f.declination_deg)),
                            ("ν {}°", format!("{:.2}", f.dip_deg)),
                            ("F {} nT", format!("{:.0}", f.total_nt)),
                            ("H {} nT", format!("{:.0}", f.horizontal_nt)),
                            ("Z {} nT", format!("{:.0}", f.vertical_nt)),
                        ] {
                            ui.add(
                                egui::Label::new(
                                    RichText::new(lang.fill(template, &[&value])).monospace(),
                                )
                                .extend(),
                            );
                        }
                    });
                    match f.zone {
                        Zone::Ok => {}
                        Zone::Caution => {
                            ui.label(
                                RichText::new(lang.tr(
                                    "Caution zone: H under 6000 nT; the compass is to be used \
                                     with caution.",
                                ))
                                .color(on_theme(WARN, ui)),
                            );
                        }
                        Zone::Blackout => {
                            ui.label(
                                RichText::new(lang.tr(
                                    "Blackout zone: H under 2000 nT; the declination (and the \
                                     azimuth) are not reliable here.",
                                ))
                                .color(on_theme(BAD, ui)),
                            );
                        }
                    }
                }
                Err(e) => {
                    ui.label(RichText::new(place_error(lang, &e)).color(on_theme(BAD, ui)));
                }
            }
        });
}

/// The date as text, applied when it reads as a day; a bad one is named and keeps the last.
fn date_field(ui: &mut egui::Ui, lang: Lang, id: egui::Id, settings: &mut PlaceSettings) {
    let mut text: String = ui
        .data_mut(|d| d.get_temp(id))
        .unwrap_or_else(|| settings.date_text());
    ui.horizontal(|ui| {
        let l = ui.label(lang.tr("date"));
        let response = ui
            .add(egui::TextEdit::singleline(&mut text).desired_width(90.0))
            .labelled_by(l.id);
        if response.changed() {
            if let Ok(date) = place::parse_date(&text) {
                settings.date = date;
            }
        } else if !response.has_focus() {
            text = settings.date_text();
        }
        if let Err(e) = place::parse_date(&text) {
            ui.label(RichText::new(place_error(lang, &e)).color(on_theme(WARN, ui)));
        }
    });
    ui.data_mut(|d| d.insert_temp(id, text));
}
