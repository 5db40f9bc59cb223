//! The equations the readouts come from, with today's numbers: eq. 2 (g), eq. 3 (m,
//! corrected), eqs. 8–9 (the rows of K, and the readings M = K m), the recovery of m by the
//! chosen method (eq. 7, eq. 10 or K⁻¹, its matrix in numbers), eq. 4 (φ, θ) and eq. 5 (α, ν,
//! corrected). *As printed* adds the paper's printed eq. 3 m_y and eq. 5 α beside the
//! corrections, with their errors. Every result is the model's; this module only writes
//! them out. Hovering a readout highlights the equation it came from.

use eframe::egui::{self, Color32, RichText};
use fluxgate_model::{Method, Recovery, eq5_sums, forward, printed};

use crate::format::{WARN, on_theme};
use crate::i18n::Lang;
use crate::lab_ctx::LabCtx;
use crate::state::UiState;

/// An equation block, as a readout points to it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Equation {
    /// Eq. 2: gravity in Rb.
    Gravity,
    /// Eq. 3: the field in Rb.
    Field,
    /// Eqs. 8–9: the readings M = K m.
    Readings,
    /// The recovery of m by a method.
    Recovery,
    /// Eq. 4: φ and θ.
    Inclination,
    /// Eq. 5: α and ν.
    Azimuth,
}

fn n(x: f64) -> String {
    format!("{x:+.6}")
}

fn deg(x: f64) -> String {
    format!("{x:.3}°")
}

/// One equation: its title, the formula, the numbers; framed when highlighted.
fn block(ui: &mut egui::Ui, lit: bool, title: &str, lines: &[String]) {
    let fill = if lit {
        ui.visuals().selection.bg_fill.gamma_multiply(0.35)
    } else {
        Color32::TRANSPARENT
    };
    egui::Frame::new()
        .fill(fill)
        .inner_margin(4.0)
        .corner_radius(3.0)
        .show(ui, |ui| {
            ui.label(RichText::new(title).strong());
            for line in lines {
                ui.monospace(line);
            }
        });
}

/// The equations section, `lit` the equation a hovered readout came from: the recovery
/// method and *as printed* are the state's; every number is `ctx`'s readout.
pub fn ui(state: &mut UiState, ctx: &LabCtx, ui: &mut egui::Ui, lit: Option<Equation>) {
    let lang = ctx.lang;
    let settings = &mut state.analysis;
    ui.horizontal_wrapped(|ui| {
        ui.label(lang.tr("Recover m by"));
        for m in Method::ALL {
            ui.selectable_value(&mut settings.equations_method, m, lang.tr(m.name()));
        }
        ui.checkbox(&mut settings.printed, lang.tr("as printed"))
            .on_hover_text(lang.tr("Also compute the paper's printed eq. 3 m_y and eq. 5 α"));
    });
    ui.label(
        egui::RichText::new(lang.tr(
            "Names: M is the geomagnetic field and m its components in the body frame; F_x, F_y, \
             F_z are the fluxgates' readings (the paper writes them M_x, M_y, M_z; the lab, like \
             `fluxgate`, names them after the fluxgates); g is gravity in the body frame.",
        ))
        .small()
        .weak(),
    );
    let (method, as_printed) = (settings.equations_method(), settings.printed);
    let params = state.params;
    let readout = ctx.readout;
    forward_blocks(ui, lang, &params, readout, lit, as_printed);
    recovery(
        ui,
        lang,
        readout,
        &params,
        method,
        lit == Some(Equation::Recovery),
    );
    let believed = params.believed_layout().channels;
    inverse_blocks(ui, lang, readout, &believed, method, lit, as_printed);
}

/// Eqs. 2, 3 and 8–9: from the orientation to the readings.
fn forward_blocks(
    ui: &mut egui::Ui,
    lang: Lang,
    params: &crate::params::Params,
    readout: &crate::readout::Readout,
    lit: Option<Equation>,
    as_printed: bool,
) {
    let (o, field) = (params.orientation(), params.field());
    let (a, t, f, nu) = (params.alpha, params.theta, params.phi, params.dip);
    let channels = params.layout().channels;
    let g = forward::gravity_in_body(&o).components();
    let mut lines = vec![
        format!("φ = {}, θ = {}", deg(f), deg(t)),
        format!("g = ({}, {}, {})", n(g.x), n(g.y), n(g.z)),
    ];
    if channels.gravity_bias != glam::DVec3::ZERO || channels.gravity_scale != glam::DVec3::ONE {
        let read = readout.readings.gravity.components();
        lines.push(lang.fill(
            "read: diag(s_g) g + b_g = ({}, {}, {}) (the accelerometers as built)",
            &[&n(read.x), &n(read.y), &n(read.z)],
        ));
    }
    block(
        ui,
        lit == Some(Equation::Gravity),
        lang.tr("eq. 2  g = (−cos φ sin θ, sin φ sin θ, cos θ)"),
        &lines,
    );
    let m = forward::field_in_body(&o, &field).components();
    let mut lines = vec![
        "m_x = −sin ν cos φ sin θ + cos ν (cos α cos θ cos φ − sin φ sin α)".to_owned(),
        format!(
            "m_y =  sin ν sin φ sin θ − cos ν (cos α cos θ sin φ + cos φ sin α)   {}",
            lang.tr("(corrected)")
        ),
        "m_z =  sin ν cos θ + cos ν cos α sin θ".to_owned(),
        format!(
            "α = {}, θ = {}, φ = {}, ν = {}",
            deg(a),
            deg(t),
            deg(f),
            deg(nu)
        ),
        format!("m = ({}, {}, {})", n(m.x), n(m.y), n(m.z)),
    ];
    if as_printed {
        let printed_y = printed::field_y_in_body_as_printed(&o, &field);
        lines.push(lang.fill(
            "as printed (… − sin φ sin α): m_y = {}, off by {}",
            &[&n(printed_y), &n(printed_y - m.y)],
        ));
    }
    block(
        ui,
        lit == Some(Equation::Field),
        lang.tr("eq. 3  m in Rb"),
        &lines,
    );
    let k = params.layout().coefficients().rows();
    let fl = readout.readings.fluxgates.components();
    let ideal =
        channels.fluxgate_bias == glam::DVec3::ZERO && channels.fluxgate_scale == glam::DVec3::ONE;
    let mut lines = Vec::new();
    for (row, name) in k
        .iter()
        .zip(["(k_x, l_x, n_x)", "(k_y, l_y, n_y)", "(k_z, l_z, n_z)"])
    {
        lines.push(format!(
            "{name} = ({}, {}, {})",
            n(row.x),
            n(row.y),
            n(row.z)
        ));
    }
    if ideal {
        lines.push(format!("F = K m = ({}, {}, {})", n(fl.x), n(fl.y), n(fl.z)));
    } else {
        let km = params.layout().fluxgates_from_body() * forward::field_in_body(&o, &field);
        let km = km.components();
        lines.push(format!("K m = ({}, {}, {})", n(km.x), n(km.y), n(km.z)));
        lines.push(lang.fill(
            "read: F = diag(s) K m + b = ({}, {}, {}) (the channels as built)",
            &[&n(fl.x), &n(fl.y), &n(fl.z)],
        ));
    }
    block(
        ui,
        lit == Some(Equation::Readings),
        lang.tr("eqs. 8–9  the readings F = K m, K of the layout as built"),
        &lines,
    );
}

/// Eqs. 4 and 5: from g and the recovered m to the angles.
fn inverse_blocks(
    ui: &mut egui::Ui,
    lang: Lang,
    readout: &crate::readout::Readout,
    believed: &fluxgate_model::Channels,
    method: Method,
    lit: Option<Equation>,
    as_printed: bool,
) {
    // Gravity as the instrument takes it: the readings with the believed accelerometer
    // channels undone (the readings themselves when they are ideal).
    let read = readout.readings.gravity.components();
    let g = believed.undo_gravity(read);
    let undone = (g != read).then(|| {
        lang.fill(
            "g = (read − b_g) / s_g = ({}, {}, {}) (the believed accelerometer channels undone)",
            &[&n(g.x), &n(g.y), &n(g.z)],
        )
    });
    let solution = readout.solution(method);
    let angles = solution.map(|s| s.angles).unwrap_or_default();
    let undefined = lang.tr("undefined");
    let shown = |x: Option<fluxgate_model::Angle>| {
        x.map_or(undefined.to_owned(), |x| deg(x.full_turn_degrees()))
    };
    block(
        ui,
        lit == Some(Equation::Inclination),
        lang.tr("eq. 4  φ = atan2(g_y, −g_x),  θ = atan2(√(g_x² + g_y²), g_z)"),
        &undone
            .into_iter()
            .chain([
                format!(
                    "φ = atan2({}, {}) = {}",
                    n(g.y),
                    n(-g.x),
                    shown(angles.visir)
                ),
                format!(
                    "θ = atan2({}, {}) = {}",
                    n(g.x.hypot(g.y)),
                    n(g.z),
                    angles
                        .zenith
                        .map_or(undefined.to_owned(), |x| deg(x.degrees()))
                ),
            ])
            .collect::<Vec<_>>(),
    );
    let mut lines = vec![
        lang.tr("north = m_z sin θ + cos θ (m_x cos φ − m_y sin φ)")
            .to_owned(),
        lang.tr("east  = −(m_x sin φ + m_y cos φ)").to_owned(),
        lang.tr("down  = m_z cos θ + sin θ (m_y sin φ − m_x cos φ)")
            .to_owned(),
    ];
    match (
        solution.and_then(|s| s.field_in_body.ok()),
        angles.zenith,
        angles.visir,
    ) {
        (Some(m_hat), Some(zenith), Some(visir)) => {
            let [north, east, down] = eq5_sums(m_hat, zenith, visir);
            lines.push(lang.fill(
                "north = {}, east = {}, down = {}",
                &[&n(north), &n(east), &n(down)],
            ));
            lines.push(lang.fill("α = atan2(east, north) = {}", &[&shown(angles.azimuth)]));
            lines.push(
                lang.fill(
                    "ν = atan2(down, √(north² + east²)) = {}",
                    &[&angles
                        .dip
                        .map_or(undefined.to_owned(), |x| deg(x.degrees()))],
                ),
            );
            if as_printed {
                let alpha = printed::azimuth_as_printed(m_hat, zenith, visir);
                let off = angles
                    .azimuth
                    .map(|good| alpha.difference(good).wrapped_half_turn().degrees());
                lines.push(lang.fill(
                    "as printed, α = atan2(east, down) = {}{}: it moves with ν",
                    &[
                        &deg(alpha.full_turn_degrees()),
                        &off.map_or(String::new(), |e| {
                            lang.fill(", off by {}°", &[&format!("{e:+.3}")])
                        }),
                    ],
                ));
            }
        }
        _ => lines.push(
            lang.tr("undefined here (vertical, or no horizontal field)")
                .to_owned(),
        ),
    }
    block(
        ui,
        lit == Some(Equation::Azimuth),
        lang.tr("eq. 5 (corrected)  α = atan2(east, north),  ν = atan2(down, √(north² + east²))"),
        &lines,
    );
}

/// The recovery of m from M by `method`, with its matrix P of m = P M in numbers.
fn recovery(
    ui: &mut egui::Ui,
    lang: Lang,
    readout: &crate::readout::Readout,
    params: &crate::params::Params,
    method: Method,
    lit: bool,
) {
    let (title, mut lines): (&str, Vec<String>) = match method {
        Method::Orthogonal => (
            lang.tr("recovery: orthogonal  m = F"),
            vec![lang.tr("(the tilts ignored)").to_owned()],
        ),
        Method::Nominal => (
            lang.tr("eq. 7  recovery with the tilts known"),
            vec![
                "m_x = (F_x + F_z sin β1) / cos β1".to_owned(),
                "m_y = (F_y − F_z sin β2) / cos β2".to_owned(),
                "m_z = F_z".to_owned(),
            ],
        ),
        Method::Paper => (
            lang.tr("eq. 10  the paper's refined recovery"),
            vec![
                "m_x = [F_x − (l_x/l_y) F_y − (n_x/n_z) F_z] / k_x".to_owned(),
                "m_y = [F_y − (k_y/k_x) F_x − (n_y/n_z) F_z] / l_y".to_owned(),
                "m_z = [F_z − (l_z/l_y) F_y − (k_z/k_x) F_x] / n_z".to_owned(),
            ],
        ),
        Method::Exact => (
            lang.tr("exact  m = K⁻¹ F"),
            vec![lang.tr("K of the layout as believed, inverted").to_owned()],
        ),
    };
    match Recovery::new(method, &params.believed_layout()) {
        Ok(recovery) => {
            let p = recovery.body_from_fluxgates().matrix();
            for i in 0..3 {
                let r = p.row(i);
                lines.push(lang.fill(
                    "P row {}: ({}, {}, {})",
                    &[&(i + 1), &n(r.x), &n(r.y), &n(r.z)],
                ));
            }
            let channels = params.believed_layout().channels;
            let read = readout.readings.fluxgates.components();
            let undone = channels.undo_fluxgates(read);
            if undone != read {
                lines.push(lang.fill(
                    "F′ = (F − b) / s = ({}, {}, {}) (the believed fluxgate channels undone)",
                    &[&n(undone.x), &n(undone.y), &n(undone.z)],
                ));
            }
            if let Some(Ok(m)) = readout.solution(method).map(|s| s.field_in_body) {
                let m = m.components();
                let product = if undone == read {
                    "m = P F"
                } else {
                    "m = P F′"
                };
                lines.push(format!("{product} = ({}, {}, {})", n(m.x), n(m.y), n(m.z)));
            }
        }
        Err(e) => lines.push(lang.fill("cannot: {}", &[&crate::messages::layout_error(lang, &e)])),
    }
    block(ui, lit, title, &lines);
    if method == Method::Paper || method == Method::Nominal {
        ui.label(
            RichText::new(
                lang.tr("With the layout as believed; exact only when it has no deviations."),
            )
            .small()
            .color(on_theme(WARN, ui)),
        );
    }
}
