//! Starting and stopping the Live tab's sources as the state asks.

use fluxgate_review::board::{Board, Motion};
use fluxgate_review::gravity::normal_gravity;
use fluxgate_review::line_protocol::LineFormat;
use fluxgate_review::profile::{Reference, STANDARD_GRAVITY, ToolProfile};

use super::Live;
use crate::live::pipeline::FormatChoice;
use crate::live::record::profile_of_header;
use crate::live::replay::ReplayPort;
use crate::live::serial::open_serial;
use crate::live::session::{Session, Source};
use crate::live::sim::SimPort;
use crate::state::UiState;
use crate::state::live::LiveSource;

/// The place's reference: WMM2025's field and dip and the normal gravity there; where the
/// place has none, 50 000 nT, the dip slider's ν and standard gravity.
#[must_use]
pub fn reference(state: &UiState) -> Reference {
    let p = state.place;
    match p.field() {
        Ok(f) => Reference {
            gravity: normal_gravity(p.latitude, p.altitude_km),
            field: f.total_nt,
            dip: f.dip_deg,
        },
        Err(_) => Reference {
            gravity: STANDARD_GRAVITY,
            field: 50_000.0,
            dip: state.params.dip,
        },
    }
}

/// Starts or stops the source when the state's choice changed (a click, the address, a
/// script), and restarts the simulated board when its settings did.
pub fn follow_source(live: &mut Live, state: &mut UiState) {
    let wanted = state.live.source;
    let sim_now = (state.live.rate_hz, state.live.noise, state.live.motion);
    let restart_sim = wanted == LiveSource::Sim && live.sim_of.is_some_and(|s| s != sim_now);
    if wanted == live.last_source && !restart_sim {
        if let Some(s) = &mut live.session {
            s.pipeline.set_window(state.live.window);
        }
        return;
    }
    live.last_source = wanted;
    live.problem = None;
    // The session before closes; its stations go on in the next (`Live::install`), or wait
    // in `kept_stations` for one.
    live.shelve();
    match wanted {
        LiveSource::Off => live.stop(state),
        LiveSource::Sim => {
            live.replay_of = None;
            sim(live, state);
        }
        LiveSource::Serial => {
            live.replay_of = None;
            serial(live, state);
        }
    }
}

fn session(live: &Live, state: &UiState, source: Source) -> Session {
    Session::new(
        source,
        live.format.choice(),
        ToolProfile::normalised(),
        reference(state),
        state.live.window,
    )
}

/// The simulated board: the layout as built, still at the sliders' orientation or tumbling.
fn sim(live: &mut Live, state: &UiState) {
    let s = state.live;
    let board = Board {
        layout: state.params.layout(),
        reference: reference(state),
        noise: s.noise,
        motion: match s.motion {
            crate::state::live::SimMotion::Still => Motion::Still(state.params.orientation()),
            crate::state::live::SimMotion::Tumble => Motion::Tumble,
        },
        rate_hz: s.rate_hz,
        seed: 1,
    };
    let port = SimPort::new(board, LineFormat::MotionCal);
    live.install(session(live, state, Source::Sim(Box::new(port))));
    live.sim_of = Some((s.rate_hz, s.noise, s.motion));
}

/// The platform's serial port, or why there is none (the source goes back to off).
fn serial(live: &mut Live, state: &mut UiState) {
    match open_serial(state.live.baud) {
        Ok(port) => live.install(session(live, state, Source::Serial(port))),
        Err(why) => {
            live.problem = Some(crate::notice::Said::new(move |lang| {
                crate::live::serial::in_lang(&why, lang)
            }));
            state.live.source = LiveSource::Off;
            live.last_source = LiveSource::Off;
        }
    }
}

/// Replays the recording held in `live`.
pub fn replay(live: &mut Live, state: &mut UiState) {
    let Some((name, text)) = live.replay_of.clone() else {
        return;
    };
    match ReplayPort::new(&name, &text) {
        Ok(port) => {
            let profile = profile_of_header(port.header(), &ToolProfile::normalised());
            live.install(Session::new(
                Source::Replay(Box::new(port)),
                FormatChoice::Fixed(LineFormat::Csv(Box::new(profile))),
                ToolProfile::normalised(),
                reference(state),
                state.live.window,
            ));
            live.problem = None;
            live.replay_of = Some((name, text));
        }
        Err(why) => {
            live.problem = Some(crate::notice::Said::same(why));
            live.replay_of = None;
        }
    }
}

/// Opens the same source again, keeping the stations.
pub fn reconnect(live: &mut Live, state: &mut UiState) {
    if live.replay_of.is_some() {
        replay(live, state);
        return;
    }
    // A change of the last source seen makes `follow_source` open it again.
    live.last_source = LiveSource::Off;
    live.sim_of = None;
    let wanted = state.live.source;
    if wanted == LiveSource::Off {
        return;
    }
    follow_source(live, state);
}
