//! The lab's plain state, below everything: what a link carries, a reload restores and
//! *Reset everything* sets back — every input angle and every panel's settings. Plain data:
//! nothing here imports a panel, the app shell, the renderer or the UI's texts. Each part
//! declares its own address settings ([`setting::Setting`] tables); the address
//! ([`crate::address`]) chains them, the panels show and change the state.

pub mod analysis;
pub mod appearance;
pub mod budget;
pub mod calibration;
pub mod candidates;
pub mod housing;
pub mod live;
pub mod measured;
pub mod panels;
pub mod place;
pub mod setting;

use crate::camera::OrbitCamera;
use crate::lang::tx;
use crate::params::Params;
use crate::value::number_in;

use setting::Setting;

/// The UI's plain state: what a link or a saved session would restore.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct UiState {
    /// Every input angle.
    pub params: Params,
    /// The 3D view's camera.
    pub camera: OrbitCamera,
    /// Which panels are open.
    pub panels: panels::PanelState,
    /// Theme and lecture mode.
    pub appearance: appearance::Appearance,
    /// What the analysis panel shows and how.
    pub analysis: analysis::AnalysisSettings,
    /// The tolerance budget's inputs.
    pub budget: budget::BudgetSettings,
    /// The housing panel's core.
    pub housing: housing::HousingSettings,
    /// Where the walk from R0 to Rb is (0 to 3), when stepping through the rotations.
    pub walk: Option<f64>,
    /// The step of the tour being shown (0-based), while the tour is open.
    pub tour_step: Option<usize>,
    /// The place on Earth (WMM2025), and whether the dip follows it.
    pub place: place::PlaceSettings,
    /// The calibration tab's stand.
    pub calibration: calibration::CalibrationSettings,
    /// Readings from data (a survey's station, a live sensor) shown in place of the simulated
    /// ones; `None`: the simulation. Not in the address: a link opens the simulation.
    pub measured: Option<measured::Measured>,
    /// The orientation and dip the sliders held when measured readings began to be shown:
    /// *Back to the simulation* gives them back ([`crate::readout::back_to_simulation`]).
    pub simulated: Option<measured::SimulatedAngles>,
    /// The live sensor's settings (its stream is the Live tab's).
    pub live: live::LiveSettings,
    /// The design review's candidates and requirements (the Compare tab).
    pub candidates: candidates::CandidateSettings,
}

impl UiState {
    /// The walk the 3D view shows: [`UiState::walk`] while the Rotations tab is the analysis
    /// chosen, else none — the full orientation, which every other tab's tables show, so the
    /// view and the tables agree at all times (issue 17, item 8). The walk itself stays where
    /// it was, for when the Rotations tab is chosen again.
    #[must_use]
    pub fn walk_in_view(&self) -> Option<f64> {
        self.walk
            .filter(|_| self.analysis.shown == analysis::Analysis::Rotations)
    }
}

/// The walk's address setting, [`UiState::walk`]: `walk=0..3`; absent or `off`: not walking.
pub const WALK: &[Setting<Option<f64>>] = &[Setting::one(
    "walk",
    |walk, v| {
        if v == "off" {
            *walk = None;
            return Ok(());
        }
        number_in(
            v,
            &(0.0..=3.0),
            tx("off, or a position from 0 (R0) to 3 (Rb)"),
        )
        .map(|p| *walk = Some(p))
    },
    |walk, _| walk.map(|p| p.to_string()),
)];

/// The tour's address setting, [`UiState::tour_step`]: `tour=N` from 1; absent or `off`: the
/// tour is closed.
pub const TOUR: &[Setting<Option<usize>>] = &[Setting::one(
    "tour",
    |step, v| {
        if v == "off" {
            *step = None;
            return Ok(());
        }
        v.parse::<usize>()
            .ok()
            .filter(|&n| n >= 1)
            .map(|n| *step = Some(n - 1))
            .ok_or(tx("off, or a step of the tour from 1"))
    },
    |step, _| step.map(|s| (s + 1).to_string()),
)];
