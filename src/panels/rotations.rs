//! The Rotations tab: R0 to Rb one turn at a time (eq. 1), forwards, backwards or played, with
//! the plane rotation being applied and the running product in numbers, and G and M in the
//! frame reached — so `g` (eq. 2) and `m` (eq. 3) are seen to emerge. The 3D view follows
//! ([`crate::scene::walk`]). The position is part of the address (`walk=0..3`).

use eframe::egui::{self, RichText};
use fluxgate_model::{Axis, Turn};
use glam::DMat3;

use crate::lab_ctx::LabCtx;
use crate::scene::walk::FRAME_AXES;
use crate::state::UiState;

/// Playing the walk: on or paused, and how fast.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Player {
    /// Whether the walk is moving.
    pub playing: bool,
    /// Turns per second.
    pub speed: f64,
}

impl Default for Player {
    fn default() -> Self {
        Self {
            playing: false,
            speed: 0.25,
        }
    }
}

/// The Rotations tab: the walk's position is the state's (`walk`, in the address); how it is
/// played is the panel's own.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Rotations {
    /// Playing the walk.
    pub player: Player,
}

impl Rotations {
    /// Moves a playing walk on by `dt` seconds; it stops at Rb.
    pub fn advance(&mut self, state: &mut UiState, dt: f64) {
        advance(&mut self.player, state, dt);
    }

    /// The walk from R0 to Rb, one rotation at a time: its slider, Play, and each step's
    /// matrix and angle.
    pub fn ui(&mut self, state: &mut UiState, ctx: &LabCtx, ui: &mut egui::Ui) {
        tab(&mut self.player, state, ctx, ui);
    }
}

/// Moves a playing walk on by `dt` seconds; it stops at Rb, and pauses where it is when the
/// Rotations tab is not shown (the view then shows the full orientation,
/// [`UiState::walk_in_view`]).
fn advance(player: &mut Player, state: &mut UiState, dt: f64) {
    let Some(position) = &mut state.walk else {
        player.playing = false;
        return;
    };
    if state.analysis.shown != crate::analysis::Analysis::Rotations {
        player.playing = false;
        return;
    }
    if !player.playing {
        return;
    }
    *position = (*position + player.speed * dt.clamp(0.0, 0.25)).min(3.0);
    if *position >= 3.0 {
        player.playing = false;
    }
}

const fn symbol(turn: Turn) -> &'static str {
    match turn {
        Turn::Azimuth => "α",
        Turn::Zenith => "θ",
        Turn::Visir => "φ",
    }
}

const fn axis_name(axis: Axis) -> &'static str {
    match axis {
        Axis::X => "x",
        Axis::Y => "y",
        Axis::Z => "z",
    }
}

/// The walk's switch, slider and player, and the steps of the walk so far.
fn tab(player: &mut Player, state: &mut UiState, ctx: &LabCtx, ui: &mut egui::Ui) {
    let lang = ctx.lang;
    let mut on = state.walk.is_some();
    if ui
        .checkbox(
            &mut on,
            lang.tr("Step through the rotations, R0 to Rb (eq. 1)"),
        )
        .changed()
    {
        state.walk = on.then_some(0.0);
        player.playing = false;
    }
    let Some(mut position) = state.walk else {
        ui.label(
            RichText::new(lang.tr(
                "R0 becomes Rb in three turns: α about z0, then θ about the new y, then φ about \
                 the new z, which is z_b. Switch this on to make them one at a time; the 3D view \
                 follows, with G and M fixed in R0.",
            ))
            .weak(),
        );
        return;
    };
    buttons(player, lang, ui, &mut position);
    // No step: a stepped slider rounds the value it is shown, which would stop a walk in
    // flight (and snap it) on the first frame.
    // The slider's own text never wraps: its words go under it, where they can.
    let slider = ui.add(egui::Slider::new(&mut position, 0.0..=3.0));
    let words = ui.label(lang.tr("position: 0 = R0, 1 after α, 2 after θ, 3 = Rb"));
    if slider.labelled_by(words.id).changed() {
        player.playing = false;
    }
    state.walk = Some(position);
    let params = state.params;
    let orientation = params.orientation();
    let Some(walk) = orientation.walk(position) else {
        return;
    };
    let stage = match walk.turn {
        None => lang.tr("R0: nothing turned yet.").to_owned(),
        Some(turn) => {
            let full = turn.angle(&orientation).degrees();
            let from = FRAME_AXES[Turn::ALL.iter().position(|t| *t == turn).unwrap_or(0)];
            let axis = from[match turn.axis() {
                Axis::X => 0,
                Axis::Y => 1,
                Axis::Z => 2,
            }];
            if walk.position.fract() == 0.0 {
                lang.fill(
                    "{} = {}° turned about {}.",
                    &[&symbol(turn), &format!("{full:.2}"), &axis],
                )
            } else {
                lang.fill(
                    "Turning {} about {}: {}° of {}°.",
                    &[
                        &symbol(turn),
                        &axis,
                        &format!("{:.2}", walk.angle_in_flight.degrees()),
                        &format!("{full:.2}"),
                    ],
                )
            }
        }
    };
    ui.label(RichText::new(stage).strong());
    // Two matrices, one above the other, each framed under its own title: side by side they
    // read as one six-column block.
    let (axis, angle) = walk.turn.map_or(("·", 0.0), |t| {
        (axis_name(t.axis()), walk.angle_in_flight.degrees())
    });
    let rotation = format!("A({axis}, {angle:.2}°)");
    matrix(
        ui,
        &lang.fill("the turn being made: {}", &[&rotation]),
        "the turn being made",
        walk.rotation,
    );
    ui.add_space(6.0);
    matrix(
        ui,
        lang.tr("running product: R' from R0"),
        "running product: R' from R0",
        walk.frame_from_reference.matrix(),
    );
    ui.add_space(6.0);
    vectors(ui, lang, &walk, &params, position);
}

/// G and M in the frame reached, and what they become at Rb.
fn vectors(
    ui: &mut egui::Ui,
    lang: crate::i18n::Lang,
    walk: &fluxgate_model::WalkFrame,
    params: &crate::params::Params,
    position: f64,
) {
    let g = walk.gravity().components();
    let m = walk.magnetic(&params.field()).components();
    egui::Grid::new("walk vectors")
        .striped(true)
        .show(ui, |ui| {
            for h in [lang.tr("in the frame reached"), "x", "y", "z"] {
                ui.label(RichText::new(h).strong());
            }
            ui.end_row();
            for (name, v) in [("G", g), ("M", m)] {
                ui.label(name);
                for c in v.to_array() {
                    ui.monospace(format!("{c:+.6}"));
                }
                ui.end_row();
            }
        });
    let note = if position >= 3.0 {
        lang.tr(
            "At Rb these are g (eq. 2) and m (eq. 3): the accelerometers' readings, and the \
             field the fluxgates sample (see the Readouts tab).",
        )
    } else {
        lang.tr("G and M stay fixed in R0; their components change because the frame turns.")
    };
    ui.label(RichText::new(note).small().weak());
}

/// Back, play or pause, forward.
fn buttons(player: &mut Player, lang: crate::i18n::Lang, ui: &mut egui::Ui, position: &mut f64) {
    ui.horizontal_wrapped(|ui| {
        if ui
            .button("|< R0")
            .on_hover_text(lang.tr("Back to R0"))
            .clicked()
        {
            *position = 0.0;
            player.playing = false;
        }
        if ui
            .button(lang.tr("< turn"))
            .on_hover_text(lang.tr("Back to the previous whole turn"))
            .clicked()
        {
            *position = (position.ceil() - 1.0).max(0.0);
            player.playing = false;
        }
        let label = if player.playing {
            lang.tr("Pause")
        } else {
            lang.tr("Play")
        };
        if ui.button(label).clicked() {
            if !player.playing && *position >= 3.0 {
                *position = 0.0;
            }
            player.playing = !player.playing;
        }
        if ui
            .button(lang.tr("turn >"))
            .on_hover_text(lang.tr("On to the next whole turn"))
            .clicked()
        {
            *position = (position.floor() + 1.0).min(3.0);
            player.playing = false;
        }
        if ui
            .button("Rb >|")
            .on_hover_text(lang.tr("On to Rb"))
            .clicked()
        {
            *position = 3.0;
            player.playing = false;
        }
        let label = ui.label(lang.tr("speed"));
        let unit = lang.tr(" turns/s");
        super::typed::drag(ui, &mut player.speed, 0.05..=2.0, 0.01, unit).labelled_by(label.id);
    });
    if player.playing {
        ui.ctx().request_repaint();
    }
}

/// A 3×3 matrix with its title, to six decimals, in a frame of its own; `id` names its grid
/// (the same in every language).
fn matrix(ui: &mut egui::Ui, title: &str, id: &str, m: DMat3) {
    ui.group(|ui| {
        ui.label(RichText::new(title).strong());
        egui::Grid::new(id).show(ui, |ui| {
            for i in 0..3 {
                for c in m.row(i).to_array() {
                    ui.monospace(format!("{c:+.6}"));
                }
                ui.end_row();
            }
        });
    });
}
