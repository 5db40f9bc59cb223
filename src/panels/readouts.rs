//! The readouts panel: what the sensors read, what each method recovers, and the errors.

use eframe::egui::{self, RichText};

use crate::format::{BAD, WARN, direction, error_color, error_text, fixed, number, on_theme};
use crate::i18n::Lang;
use crate::lab_ctx::LabCtx;
use crate::panels::equations::{self, Equation};
use crate::readout::{Readout, Reported, Shown as _, Solution};
use crate::state::UiState;

/// The readouts panel: the readings, the recovered field and angles with their errors.
/// The Readouts tab: what its panel keeps of its own is the equation a hovered readout came
/// from (lit in the equations below it).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Readouts {
    /// The equation the readout under the pointer came from, if one is.
    pub lit_equation: Option<crate::panels::equations::Equation>,
    /// Where the table of the angles recovered and their errors was drawn in the last frame
    /// (points, on the screen), for the tests: it should be on screen whole.
    pub error_table: Option<egui::Rect>,
}

impl Readouts {
    /// The readouts of the state's parameters (recovered angles, their errors, the
    /// projections), hovering one lights the equation it came from.
    pub fn ui(&mut self, state: &mut UiState, ctx: &LabCtx, ui: &mut egui::Ui) {
        let (lit, table) = tab(state, ctx, ui);
        self.lit_equation = lit;
        self.error_table = Some(table);
    }
}

/// The readouts and the equations; returns the equation the hovered readout came from, and
/// where the table of the errors went.
fn tab(
    state: &mut UiState,
    ctx: &LabCtx,
    ui: &mut egui::Ui,
) -> (Option<crate::panels::equations::Equation>, egui::Rect) {
    let lang = ctx.lang;
    let readout = ctx.readout;
    // The width shown: a table wider than the panel scrolls sideways and widens the ui behind
    // it, so the paragraphs after it are kept to this width (else they wrap past the edge).
    let visible = ui.available_width();
    ui.heading(lang.tr("Readouts"));
    ui.label(lang.tr("Unit fields |G| = |M| = 1; all numbers from the model crate."));
    ui.add_space(4.0);
    ui.strong(lang.tr("Sensor readings"));
    let [gx, gy, gz, fx, fy, fz] = readout.readings.to_array();
    // Which equation a hovered number came from, for the equations below.
    let mut lit = None;
    let mut from = |r: &egui::Response, equation| {
        if r.hovered() {
            lit = Some(equation);
        }
    };
    egui::Grid::new("readings").striped(true).show(ui, |ui| {
        for (name, v) in [("g_x", gx), ("g_y", gy), ("g_z", gz)] {
            ui.label(name);
            from(&ui.monospace(number(v)), Equation::Gravity);
        }
        ui.end_row();
        for (name, v) in [("F_x", fx), ("F_y", fy), ("F_z", fz)] {
            ui.label(name);
            from(&ui.monospace(number(v)), Equation::Readings);
        }
        ui.end_row();
    });
    ui.add_space(6.0);
    ui.strong(lang.tr("Field in the body frame, m, as each method recovers it"));
    egui::Grid::new("fields").striped(true).show(ui, |ui| {
        ui.label(lang.tr("method"));
        for name in ["m_x", "m_y", "m_z"] {
            ui.label(name);
        }
        ui.end_row();
        for s in &readout.solutions {
            ui.label(lang.tr(s.method.name()))
                .on_hover_text(lang.tr(s.method.summary()));
            match &s.field_in_body {
                Ok(m) => {
                    let m = m.components();
                    for v in [m.x, m.y, m.z] {
                        from(&ui.monospace(number(v)), Equation::Recovery);
                    }
                }
                Err(_) => {
                    ui.label(RichText::new(lang.tr("cannot")).color(on_theme(BAD, ui)));
                }
            }
            ui.end_row();
        }
    });
    ui.add_space(6.0);
    let table = angles_table(ui, lang, readout, &mut from);
    ui.scope(|ui| {
        ui.set_max_width(visible);
        if state.measured.is_some() && readout.truth.is_none() {
            ui.label(
                RichText::new(lang.tr(
                    "Measured readings: there is no truth to compare with, so no errors are shown; \
                 the methods differ by what each assumes of the layout.",
                ))
                .weak(),
            );
        }
        problems(ui, lang, readout);
        crate::panels::singular::ui(lang, ui, readout);
        true_azimuth(state, lang, ui, readout);
        ui.add_space(6.0);
        equations_section(state, ctx, ui, lit);
    });
    (lit, table)
}

/// The table of the angles each method recovers, with their errors where the truth is known;
/// returns where it was drawn.
fn angles_table(
    ui: &mut egui::Ui,
    lang: Lang,
    readout: &Readout,
    from: &mut impl FnMut(&egui::Response, Equation),
) -> egui::Rect {
    ui.strong(if readout.truth.is_some() {
        lang.tr("Angles recovered, and their error against the truth")
    } else {
        lang.tr("Angles recovered from the measured readings")
    });
    // Columns 6 points apart (not the default 8), and the rows named in short forms (in
    // Russian: ортог., ф. 10…; the full names in their hover text): the table at the body
    // size fits the analysis panel of a 1280-pixel projector in lecture mode.
    egui::Grid::new("angles")
        .striped(true)
        .min_col_width(52.0)
        .spacing(egui::vec2(6.0, ui.spacing().item_spacing.y))
        .show(ui, |ui| {
            ui.label("");
            for which in Reported::ALL {
                ui.label(RichText::new(which.symbol()).strong())
                    .on_hover_text(lang.tr(which.plain_name()));
            }
            ui.end_row();
            if readout.truth.is_some() {
                ui.label(RichText::new(lang.tr_short("true")).weak())
                    .on_hover_text(lang.tr("true"));
                for which in Reported::ALL {
                    // An angle the truth lacks (α at a pole) is "—", not a bare "°".
                    let text = match readout.truth(which) {
                        Some(t) if which.is_direction() => {
                            format!("{}°", direction(t.full_turn_degrees(), 3))
                        }
                        Some(t) => format!("{}°", fixed(t.degrees(), 3)),
                        None => "—".to_owned(),
                    };
                    ui.monospace(text);
                }
                ui.end_row();
            }
            for s in &readout.solutions {
                solution_rows(ui, lang, readout, s, from);
            }
        })
        .response
        .rect
}

/// *The equations, with today's numbers*: open or folded as the state says (a tour step opens
/// it), a click on the header toggles the state. Opened by the state (a tour step, a link),
/// the panel scrolls down to eq. 5, the last block, once the section has unfolded.
fn equations_section(state: &mut UiState, ctx: &LabCtx, ui: &mut egui::Ui, lit: Option<Equation>) {
    let lang = ctx.lang;
    let scroll = ui.make_persistent_id("scroll to the equations");
    let was_open = ui.data(|d| d.get_temp::<bool>(scroll.with("open")));
    let open = state.analysis.equations_open;
    let section = egui::CollapsingHeader::new(lang.tr("The equations, with today's numbers"))
        .id_salt("equations")
        .open(Some(open))
        .show(ui, |ui| equations::ui(state, ctx, ui, lit));
    let pending = ui.data_mut(|d| {
        d.insert_temp(scroll.with("open"), open);
        let pending = d.get_temp_mut_or_default::<bool>(scroll);
        *pending = open && (*pending || was_open != Some(true));
        *pending
    });
    if section.header_response.clicked() {
        // The user's own click: the section unfolds where it is.
        state.analysis.equations_open = !open;
        ui.data_mut(|d| {
            d.insert_temp(scroll.with("open"), !open);
            d.insert_temp(scroll, false);
        });
    } else if let Some(body) = section.body_response.filter(|_| pending)
        && section.openness >= 1.0
    {
        ui.scroll_to_rect(body.rect, Some(egui::Align::Max));
        ui.data_mut(|d| d.insert_temp(scroll, false));
    }
}

/// The azimuth from true north, α + D, with D from the place on Earth.
fn true_azimuth(state: &UiState, lang: Lang, ui: &mut egui::Ui, readout: &Readout) {
    let Ok(field) = state.place.field() else {
        return;
    };
    let d = field.declination_deg;
    let of = |alpha: f64| direction((alpha + d).rem_euclid(360.0), 3);
    let mut parts = Vec::new();
    if let Some(alpha) = readout.truth(Reported::Azimuth) {
        parts.push(lang.fill("true {}°", &[&of(alpha.full_turn_degrees())]));
    }
    for s in &readout.solutions {
        if let Some(alpha) = s.degrees(Reported::Azimuth) {
            parts.push(format!("{} {}°", lang.tr(s.method.name()), of(alpha)));
        }
    }
    let text = format!(
        "{}: {}",
        lang.fill(
            "True azimuth α + D (D = {}° at the place)",
            &[&format!("{d:+.2}")]
        ),
        parts.join(", ")
    );
    ui.label(text);
}

fn solution_rows(
    ui: &mut egui::Ui,
    lang: Lang,
    readout: &Readout,
    s: &Solution,
    from: &mut impl FnMut(&egui::Response, Equation),
) {
    ui.label(lang.tr_short(s.method.name()))
        .on_hover_text(format!(
            "{}: {}",
            lang.tr(s.method.name()),
            lang.tr(s.method.summary())
        ));
    for which in Reported::ALL {
        let cell = match s.degrees(which) {
            Some(v) => {
                let text = if which.is_direction() {
                    direction(v, 3)
                } else {
                    fixed(v, 3)
                };
                RichText::new(format!("{text}°")).monospace()
            }
            None => RichText::new("—").color(on_theme(WARN, ui)),
        };
        let r = ui.label(cell).on_hover_text(lang.fill(
            "{} {} by the {} method",
            &[
                &which.symbol(),
                &lang.tr(which.plain_name()),
                &lang.tr(s.method.name()),
            ],
        ));
        let equation = match which {
            Reported::Zenith | Reported::Visir => Equation::Inclination,
            _ => Equation::Azimuth,
        };
        from(&r, equation);
    }
    ui.end_row();
    if readout.truth.is_none() {
        return;
    }
    ui.label(RichText::new(lang.tr_short("  error")).weak())
        .on_hover_text(lang.tr("  error").trim_start());
    for which in Reported::ALL {
        match readout.error_degrees(s, which) {
            Some(e) => ui.label(
                RichText::new(error_text(e))
                    .monospace()
                    .color(on_theme(error_color(e), ui)),
            ),
            None => ui.label(RichText::new(lang.tr("undefined")).color(on_theme(WARN, ui))),
        };
    }
    ui.end_row();
}

/// Why a method's angles are (partly) undefined, why some have no error (the truth lacks
/// them), and what the colours mean.
fn problems(ui: &mut egui::Ui, lang: Lang, readout: &Readout) {
    ui.add_space(6.0);
    if let Some(lacks) = readout.truth_undefined() {
        ui.label(
            RichText::new(lang.fill(
                "the truth: {} (so those angles have no error, whatever a method recovers)",
                &[&crate::messages::solve_error(lang, &lacks)],
            ))
            .color(on_theme(WARN, ui)),
        );
    }
    for s in &readout.solutions {
        if let Some(problem) = s.problem_in(lang) {
            ui.label(
                RichText::new(format!("{}: {problem}", lang.tr(s.method.name())))
                    .color(on_theme(WARN, ui)),
            );
        }
    }
    ui.add_space(6.0);
    ui.label(if readout.truth.is_some() {
        lang.tr(
            "Error colours: green < 0.01°, yellow < 0.1°, orange < 1°, red ≥ 1°. \
             α+φ is the magnetic toolface, defined even when the tool is vertical.",
        )
    } else {
        lang.tr("α+φ is the magnetic toolface, defined even when the tool is vertical.")
    });
}
