//! The lab's plain state, below everything: what a link carries, a reload restores and
//! *Reset everything* sets back — every input angle and every panel's settings. Plain data:
//! nothing here imports a panel, the app shell or the renderer; the address
//! ([`crate::address`]) reads and writes it, the panels show and change it.

pub mod calibration;
pub mod housing;
pub mod place;

use crate::analysis::AnalysisSettings;
use crate::appearance::Appearance;
use crate::arrangement::PanelState;
use crate::budget_job::BudgetSettings;
use crate::camera::OrbitCamera;
use crate::params::Params;

/// The UI's plain state: what a link or a saved session would restore.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct UiState {
    /// Every input angle.
    pub params: Params,
    /// The 3D view's camera.
    pub camera: OrbitCamera,
    /// Which panels are open.
    pub panels: PanelState,
    /// Theme and lecture mode.
    pub appearance: Appearance,
    /// What the analysis panel shows and how.
    pub analysis: AnalysisSettings,
    /// The tolerance budget's inputs.
    pub budget: BudgetSettings,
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
}
