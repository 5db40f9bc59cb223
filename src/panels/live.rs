//! The Live tab: a live sensor's stream in the lab — the source (the simulated board, a
//! sensor on the serial port, a recording replayed), the baud rate and the line format, the
//! pipeline's counters, QC lamps against the place, a strip chart of the last 30 s, stations
//! captured by hand or when the board is still (marked on the sphere, with their coverage),
//! sent to the Calibration tab, and a recording. The stream runs every frame
//! ([`Live::advance`]), whichever tab is shown; an unplugged port keeps every state and offers
//! *Reconnect*.

mod chart;
mod start;

use eframe::egui::{self, RichText};
use fluxgate_model::Orientation;
use fluxgate_review::line_protocol::LineFormat;
use fluxgate_review::profile::ToolProfile;

use crate::calibration_run::StationsFile;
use crate::format::{GOOD, WARN, on_theme};
use crate::i18n::tx;
use crate::lab_ctx::LabCtx;
use crate::live::pipeline::FormatChoice;
use crate::live::replay::{ReplayPort, Speed};
use crate::live::session::{Session, Source, Station};
use crate::notice::Said;
use crate::state::UiState;
use crate::state::live::{BAUDS, LiveSource, SimMotion};

/// The format chosen in the tab.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum FormatPick {
    /// Detected from the first lines.
    #[default]
    Detect,
    /// `Raw:` counts.
    MotionCal,
    /// `Uni:` floats.
    Uni,
    /// CSV, as the normalised profile reads it.
    Csv,
}

impl FormatPick {
    /// All four.
    pub const ALL: [Self; 4] = [Self::Detect, Self::MotionCal, Self::Uni, Self::Csv];

    fn label(self) -> &'static str {
        match self {
            Self::Detect => tx("detect from the first lines"),
            Self::MotionCal => "motioncal",
            Self::Uni => "uni",
            Self::Csv => "csv",
        }
    }

    /// The pipeline's choice.
    #[must_use]
    pub fn choice(self) -> FormatChoice {
        match self {
            Self::Detect => FormatChoice::Detect,
            Self::MotionCal => FormatChoice::Fixed(LineFormat::MotionCal),
            Self::Uni => FormatChoice::Fixed(LineFormat::Uni),
            Self::Csv => FormatChoice::Fixed(LineFormat::Csv(Box::new(ToolProfile::normalised()))),
        }
    }
}

/// The Live tab's own state: the session, and what it was started for.
#[derive(Default)]
pub struct Live {
    /// The session, while there is one (kept after its port closed, for *Reconnect*).
    pub session: Option<Session>,
    /// The format chosen.
    pub format: FormatPick,
    /// The source the state asked for at the last frame.
    last_source: LiveSource,
    /// The simulated board's settings its session was started with.
    sim_of: Option<(f64, f64, SimMotion)>,
    /// Whether the last frame showed the stream's readings.
    showing: bool,
    /// Why a source could not be opened.
    pub problem: Option<Said>,
    /// A recording waiting to be replayed, or replaying: its name and text (for Reconnect).
    replay_of: Option<(String, String)>,
    /// Stations on their way to the Calibration tab.
    pub to_calibration: Option<StationsFile>,
    /// The stations captured, while no source is on (after *Off* or *Back to the
    /// simulation*): the next session continues them, so that a simulated board held still
    /// at one orientation after another gives a station each time. *Forget the stations* and
    /// *Reset everything* forget them.
    pub kept_stations: Vec<Station>,
}

impl Live {
    /// Steps the stream by `dt_s`: starts or stops the source the state asks for, reads the
    /// port, shows the readings. Returns why the port closed, the frame it did so unasked.
    pub fn advance(&mut self, state: &mut UiState, dt_s: f64) -> Option<String> {
        start::follow_source(self, state);
        let session = self.session.as_mut()?;
        let was_connected = session.connected;
        let believed = state.params.believed_layout();
        let measured = session.step(dt_s * 1000.0, &believed);
        let closed = (was_connected && !session.connected)
            .then(|| session.closed_because.clone())
            .flatten();
        if self.showing && state.measured.is_none() {
            // *Back to the simulation*: the stream stops.
            self.stop(state);
            return closed;
        }
        if let Some(m) = measured
            && session.connected
        {
            let _ = crate::readout::show_measured(state, m);
            self.showing = true;
        }
        closed
    }

    /// Closes the session, if there is one, keeping its stations for the next.
    fn shelve(&mut self) {
        if let Some(mut s) = self.session.take() {
            s.close();
            self.kept_stations = s.stations;
        }
    }

    /// Makes `session` the one on: it continues the stations of the one before, or the
    /// stations kept while none was on.
    fn install(&mut self, mut session: Session) {
        self.shelve();
        session.stations = std::mem::take(&mut self.kept_stations);
        self.session = Some(session);
    }

    /// Forgets the stations captured, the session's and the ones kept.
    pub fn forget_stations(&mut self) {
        self.kept_stations.clear();
        if let Some(s) = &mut self.session {
            s.stations.clear();
        }
    }

    /// The stations captured: the session's, or the ones kept while none is on.
    #[must_use]
    pub fn stations(&self) -> &[Station] {
        self.session
            .as_ref()
            .map_or(&self.kept_stations, |s| &s.stations)
    }

    /// Stops the stream, keeping the stations; the simulation is shown again.
    pub fn stop(&mut self, state: &mut UiState) {
        self.shelve();
        self.sim_of = None;
        self.replay_of = None;
        if self.showing {
            crate::readout::back_to_simulation(state);
        }
        self.showing = false;
        state.live.source = LiveSource::Off;
        self.last_source = LiveSource::Off;
    }

    /// Replays the recording `text` called `name`.
    pub fn open_replay(&mut self, state: &mut UiState, name: &str, text: &str) {
        self.stop(state);
        self.replay_of = Some((name.to_owned(), text.to_owned()));
        start::replay(self, state);
    }

    /// Starts a recording (`on`), or stops it without saving: the script's
    /// `set({live_record: 1|0})`, the Record button's.
    ///
    /// # Errors
    /// Why a recording cannot start: no source on, or its format not known yet.
    pub fn set_recording(&mut self, on: bool) -> Result<(), &'static str> {
        let Some(s) = &mut self.session else {
            // Nothing to stop; nothing to record.
            return if on {
                Err(tx("a live source on (live=sim or live=serial) to record"))
            } else {
                Ok(())
            };
        };
        if !on {
            s.recording = None;
            return Ok(());
        }
        if s.recording.is_none() && !s.start_recording() {
            return Err(tx("the format is not known yet: record once it is"));
        }
        Ok(())
    }

    /// Opens the source again at the next frame if its port has closed (a script's
    /// `set({live: 'serial'})` after an unplug does what *Reconnect* does); the stations kept.
    pub fn reopen_if_closed(&mut self) {
        if self
            .session
            .as_ref()
            .is_some_and(|s| !s.connected && s.name.is_some())
        {
            self.last_source = LiveSource::Off;
            self.sim_of = None;
        }
    }

    /// Whether a stream is on (a port open or closed but kept).
    #[must_use]
    pub const fn is_on(&self) -> bool {
        self.session.is_some()
    }

    /// The captured stations' orientations, for the 3D view.
    #[must_use]
    pub fn station_orientations(&self) -> Vec<Orientation> {
        self.stations()
            .iter()
            .filter_map(|st| st.orientation)
            .collect()
    }

    /// The tab.
    pub fn ui(&mut self, state: &mut UiState, ctx: &LabCtx<'_>, ui: &mut egui::Ui) {
        let lang = ctx.lang;
        ui.label(lang.tr(
            "A sensor board's stream as the lab's readings: the recovered angles drive the \
             sliders (greyed) and the 3D view. Raw: and Uni: lines carry specific force (a \
             board at rest reads +1 g upward), so the gravity reading is g = −a; the board's \
             x, y, z are x_b, y_b, z_b and its magnetometer's axes the fluxgates F_x, F_y, F_z.",
        ));
        self.source_row(state, ctx, ui);
        if let Some(why) = &self.problem {
            ui.label(RichText::new(why.in_lang(lang)).color(on_theme(WARN, ui)));
        }
        let Some(session) = &mut self.session else {
            chart::kept_stations(self, state, ctx, ui);
            return;
        };
        if !session.connected && session.name.is_some() {
            let why = session.closed_because.as_deref().map_or_else(
                || lang.tr("the stream ended").to_owned(),
                |why| crate::live::serial::in_lang(why, lang),
            );
            ui.label(
                RichText::new(lang.fill("Disconnected: {}", &[&why])).color(on_theme(WARN, ui)),
            );
            if ui.button(lang.tr("Reconnect")).clicked() {
                start::reconnect(self, state);
                return;
            }
        }
        chart::status(self, state, ctx, ui);
        chart::stations(self, state, ctx, ui);
        chart::strip_chart(self, lang, ui);
    }

    fn source_row(&mut self, state: &mut UiState, ctx: &LabCtx<'_>, ui: &mut egui::Ui) {
        let lang = ctx.lang;
        let replaying = self.replay_of.is_some();
        ui.horizontal_wrapped(|ui| {
            let mut source = state.live.source;
            if ui
                .radio(source == LiveSource::Off && !replaying, lang.tr("Off"))
                .clicked()
            {
                self.stop(state);
                return;
            }
            ui.radio_value(&mut source, LiveSource::Sim, lang.tr("Simulated board"));
            ui.radio_value(
                &mut source,
                LiveSource::Serial,
                lang.tr("Connect a sensor…"),
            );
            if source != state.live.source {
                self.replay_of = None;
                state.live.source = source;
            }
            let _ = ui
                .radio(replaying, lang.tr("Replay a recording…"))
                .on_hover_text(lang.tr(
                "Drop a recording (.csv with a t_ms column, as Record saves it) onto the window",
            ));
            open_recording(ctx, ui);
        });
        ui.horizontal_wrapped(|ui| {
            let label = ui.label(lang.tr("baud"));
            egui::ComboBox::from_id_salt("live baud")
                .selected_text(state.live.baud.to_string())
                .show_ui(ui, |ui| {
                    for b in BAUDS {
                        ui.selectable_value(&mut state.live.baud, b, b.to_string());
                    }
                })
                .response
                .labelled_by(label.id);
            let label = ui.label(lang.tr("format"));
            let before = self.format;
            egui::ComboBox::from_id_salt("live format")
                .selected_text(lang.tr(self.format.label()))
                .show_ui(ui, |ui| {
                    for f in FormatPick::ALL {
                        ui.selectable_value(&mut self.format, f, lang.tr(f.label()));
                    }
                })
                .response
                .labelled_by(label.id);
            if before != self.format
                && let Some(s) = &mut self.session
            {
                s.set_format(self.format.choice(), ToolProfile::normalised());
            }
        });
        if state.live.source == LiveSource::Sim {
            ui.horizontal_wrapped(|ui| {
                ui.label(lang.tr("rate (Hz)"));
                ui.add(egui::DragValue::new(&mut state.live.rate_hz).range(1.0..=2000.0));
                ui.label(lang.tr("noise"));
                ui.add(
                    egui::DragValue::new(&mut state.live.noise)
                        .range(0.0..=0.05)
                        .speed(1e-4),
                );
                ui.radio_value(&mut state.live.motion, SimMotion::Still, lang.tr("still"))
                    .on_hover_text(
                        lang.tr("held at the orientation the sliders had when it started"),
                    );
                ui.radio_value(&mut state.live.motion, SimMotion::Tumble, lang.tr("tumble"));
            });
        }
        if let Some(Session {
            source: Source::Replay(r),
            ..
        }) = &mut self.session
        {
            replay_row(r, lang, ui);
        }
    }
}

/// *Open…*: the browser's file picker for a recording to replay (natively, disabled: drop it).
fn open_recording(ctx: &LabCtx<'_>, ui: &mut egui::Ui) {
    let lang = ctx.lang;
    let label = lang.tr("Open…");
    #[cfg(target_arch = "wasm32")]
    if ui
        .button(label)
        .on_hover_text(lang.tr("A recording (.csv with a t_ms column, as Record saves it)"))
        .clicked()
        && let Err(why) =
            crate::web::files::pick(ctx.inbox, crate::files::Destination::Recording, ui.ctx())
    {
        ctx.notify(
            Said::tr("file picker"),
            crate::notice::NoticeKind::Refused,
            vec![why],
        );
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        ui.add_enabled(false, egui::Button::new(label))
            .on_disabled_hover_text(lang.tr(
                "Drop a recording (.csv with a t_ms column, as Record saves it) onto the window",
            ));
    }
}

/// A replay's speed, pause and position.
fn replay_row(r: &mut ReplayPort, lang: crate::i18n::Lang, ui: &mut egui::Ui) {
    ui.horizontal_wrapped(|ui| {
        for s in Speed::ALL {
            ui.selectable_value(&mut r.speed, s, lang.tr(s.label()));
        }
        ui.checkbox(&mut r.paused, lang.tr("paused"));
        let mut at = r.position_ms() / 1000.0;
        let end = r.duration_ms() / 1000.0;
        if ui
            .add(
                egui::Slider::new(&mut at, 0.0..=end.max(1e-3))
                    .suffix(" s")
                    .text(lang.tr("position")),
            )
            .changed()
        {
            r.seek(at * 1000.0);
        }
    });
}

/// A lamp: a coloured dot and its text.
fn lamp(ui: &mut egui::Ui, pass: Option<bool>, text: &str) {
    let color = match pass {
        Some(true) => on_theme(GOOD, ui),
        Some(false) => on_theme(WARN, ui),
        None => ui.visuals().weak_text_color(),
    };
    ui.label(RichText::new(text).color(color));
}
