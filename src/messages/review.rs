//! The review engine's errors in the UI's language: a tolerance budget's, a housing's and a
//! report's.
//! English is each error's own `Display` (the same words as `fluxgate`).

use fluxgate_review::report::ReportError;
use fluxgate_review::{BudgetError, HousingError, MAX_POINTS};

use super::layout_error;
use crate::i18n::Lang;

/// Why a budget cannot be run, in `lang` (English: the engine's own message, as `fluxgate
/// budget` prints it).
#[must_use]
pub fn budget_error(lang: Lang, error: &BudgetError) -> String {
    match *error {
        BudgetError::Layout { method, source } => lang.fill(
            "the {} method cannot be used with this layout: {}",
            &[&lang.tr(method.name()), &layout_error(lang, &source)],
        ),
        BudgetError::Samples(n) => lang.fill(
            "the number of samples must be 1 to {}, got {}",
            &[&MAX_POINTS, &n],
        ),
        BudgetError::Theta { lo, hi } => lang.fill(
            "the θ range must satisfy 0 ≤ A ≤ B ≤ 180 (degrees), got {}:{}",
            &[&lo, &hi],
        ),
        BudgetError::Dip(dip) => lang.fill(
            "the dip must be a finite angle within ±90 degrees, got {}",
            &[&dip],
        ),
    }
}

/// Why a core or a tilt cannot be used, in `lang` (English: the engine's own message).
#[must_use]
pub fn housing_error(lang: Lang, error: &HousingError) -> String {
    match *error {
        HousingError::Length(length) => lang.fill(
            "the core length must be a positive number of millimetres up to 1000, got {}",
            &[&length],
        ),
        HousingError::Diameter(diameter) => lang.fill(
            "the core diameter must be a positive number of millimetres up to 1000, got {}",
            &[&diameter],
        ),
        HousingError::Squat { length, diameter } => lang.fill(
            "the core diameter ({} mm) is larger than its length ({} mm): a fluxgate \
             core is a rod, d ≤ L",
            &[&diameter, &length],
        ),
        HousingError::Tilt(beta) => lang.fill(
            "the tilt must be a finite angle with |β| < 90 degrees (at 90° the core lies along the \
             housing axis and senses no cross-axis field), got {}",
            &[&beta],
        ),
    }
}

/// Why the candidates cannot be run, in `lang`: the candidate named, the engine's reason.
#[must_use]
pub fn report_error(lang: Lang, why: &ReportError) -> String {
    let (name, reason) = match why {
        ReportError::Budget { name, source } => (name, budget_error(lang, source)),
        ReportError::Housing { name, source } => (name, housing_error(lang, source)),
        other => return other.to_string(),
    };
    if name.is_empty() {
        reason
    } else {
        lang.fill("candidate `{}`: {}", &[name, &reason])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fluxgate_model::{Fluxgate, LayoutError, Method};

    #[test]
    fn i18n_budget_errors_in_english_are_the_engines() {
        for e in [
            BudgetError::Layout {
                method: Method::Paper,
                source: LayoutError::ParallelAxes {
                    first: Fluxgate::X,
                    second: Fluxgate::Y,
                    angle_deg: 0.5,
                    opposite: false,
                },
            },
            BudgetError::Samples(0),
            BudgetError::Theta { lo: 10.0, hi: 5.5 },
            BudgetError::Dip(91.0),
        ] {
            assert_eq!(budget_error(Lang::En, &e), e.to_string());
            let ru = budget_error(Lang::Ru, &e);
            assert_ne!(ru, e.to_string());
        }
    }

    #[test]
    fn i18n_housing_errors_in_english_are_the_engines() {
        for e in [
            HousingError::Length(-1.0),
            HousingError::Diameter(0.0),
            HousingError::Squat {
                length: 2.0,
                diameter: 3.5,
            },
            HousingError::Tilt(90.0),
        ] {
            assert_eq!(housing_error(Lang::En, &e), e.to_string());
            assert_ne!(housing_error(Lang::Ru, &e), e.to_string());
        }
    }
}
