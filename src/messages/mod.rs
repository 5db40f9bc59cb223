//! Errors said in the user's language, where they are shown: the model's, the review
//! engine's, the address's and the tour file's. English is each error's own `Display` (the
//! same words as `fluxgate`); Russian says the same, with the same names and numbers.
//!
//! Above [`crate::i18n`] (which knows no app module) and beside the errors it words: an error
//! is raised as a typed value and turned into text only here.

mod calibration;
mod errors;
mod review;
mod survey;

pub use calibration::{calibration_error, stations_error, stations_file_error};
pub(crate) use errors::capitalise;
pub use errors::{layout_error, layout_file_error, param_error, solve_error, tour_error};
pub use review::{budget_error, housing_error, report_error};
pub use survey::{
    limits_file_error, profile_file_error, row_error, survey_error, undefined_station,
};
