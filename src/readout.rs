//! [`Readout`]: every number the lab shows, computed by the model crate from [`Params`] —
//! what the side panel displays and what `window.fluxgateLab.state()` returns.

use fluxgate_model::{
    Angle, Body, LayoutError, Method, Orientation, PartialAngles, Readings, Recovery, Vector,
    forward, survey,
};

use crate::params::Params;

/// The five reported angles: the review engine's [`fluxgate_review::Quantity`] (one naming
/// for the CLI, the engine and the lab), with how the lab shows them ([`Shown`]).
pub use fluxgate_review::Quantity as Reported;

/// How the lab shows a reported angle.
pub trait Shown {
    /// The key in `state().solutions.<method>`: `alpha`, `theta`, `phi`, `dip`,
    /// `toolface_mag` (the engine's and the CLI's names).
    fn key(&self) -> &'static str;
    /// The column heading: α, θ, φ, ν, α+φ.
    fn symbol(&self) -> &'static str;
    /// What the column is.
    fn plain_name(&self) -> &'static str;
    /// Whether the angle is a direction (shown in `[0, 360)`, its error taken modulo a
    /// full turn).
    fn is_direction(&self) -> bool;
}

impl Shown for Reported {
    fn key(&self) -> &'static str {
        self.name()
    }

    fn symbol(&self) -> &'static str {
        match *self {
            Self::Azimuth => "α",
            Self::Zenith => "θ",
            Self::Visir => "φ",
            Self::Dip => "ν",
            Self::ToolfaceMag => "α+φ",
        }
    }

    fn plain_name(&self) -> &'static str {
        match *self {
            Self::Azimuth => "azimuth",
            Self::Zenith => "inclination",
            Self::Visir => "visir (toolface)",
            Self::Dip => "dip",
            Self::ToolfaceMag => "magnetic toolface",
        }
    }

    fn is_direction(&self) -> bool {
        matches!(*self, Self::Azimuth | Self::Visir | Self::ToolfaceMag)
    }
}

/// The recovered value of `which` in `a`.
fn angle_of(which: Reported, a: &PartialAngles) -> Option<Angle> {
    match which {
        Reported::Azimuth => a.azimuth,
        Reported::Zenith => a.zenith,
        Reported::Visir => a.visir,
        Reported::Dip => a.dip,
        Reported::ToolfaceMag => a.toolface_mag,
    }
}

/// One method's result.
#[derive(Clone, Debug, PartialEq)]
pub struct Solution {
    /// The method.
    pub method: Method,
    /// `m` as this method recovers it, or why it cannot.
    pub field_in_body: Result<Vector<Body>, LayoutError>,
    /// The recovered angles (`None` where undefined).
    pub angles: PartialAngles,
    /// Why some or all angles are undefined, in words (English, the model's own message, as
    /// `fluxgate` prints it); `None` when all are defined.
    pub problem: Option<String>,
    /// The same, as the model's error (to say it in another language: [`Solution::problem_in`]).
    pub error: Option<Problem>,
}

/// Why a method's angles are (partly) undefined: its layout, or the readings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Problem {
    /// The method cannot use the believed layout.
    Layout(LayoutError),
    /// Some or all angles are not defined by these readings.
    Solve(fluxgate_model::SolveError),
}

impl Solution {
    /// [`Solution::problem`] in `lang`.
    #[must_use]
    pub fn problem_in(&self, lang: crate::i18n::Lang) -> Option<String> {
        self.error.map(|e| match e {
            Problem::Layout(e) => crate::messages::layout_error(lang, &e),
            Problem::Solve(e) => crate::messages::solve_error(lang, &e),
        })
    }

    /// The recovered angle, degrees, in the range the readouts use (directions in
    /// `[0, 360)`).
    #[must_use]
    pub fn degrees(&self, which: Reported) -> Option<f64> {
        angle_of(which, &self.angles).map(|a| {
            if which.is_direction() {
                a.full_turn_degrees()
            } else {
                a.degrees()
            }
        })
    }
}

/// Everything shown for one set of parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct Readout {
    /// The true orientation.
    pub orientation: Orientation,
    /// The true dip.
    pub dip: Angle,
    /// The six simulated readings.
    pub readings: Readings,
    /// One per method, in [`Method::ALL`] order.
    pub solutions: Vec<Solution>,
}

impl Readout {
    /// Simulates the readings for `params` and recovers them with every method.
    #[must_use]
    pub fn compute(params: &Params) -> Self {
        let orientation = params.orientation();
        let field = params.field();
        let built = params.layout();
        let believed = params.believed_layout();
        let readings = forward::simulate(&orientation, &field, &built);
        let solutions = Method::ALL
            .into_iter()
            .map(|method| match Recovery::new(method, &believed) {
                Ok(recovery) => {
                    let result = survey(&readings, &recovery);
                    Solution {
                        method,
                        field_in_body: Ok(recovery.field_in_body(readings.fluxgates)),
                        angles: PartialAngles::of(&result),
                        problem: result.as_ref().err().map(ToString::to_string),
                        error: result.err().map(Problem::Solve),
                    }
                }
                Err(e) => Solution {
                    method,
                    field_in_body: Err(e),
                    angles: PartialAngles::default(),
                    problem: Some(e.to_string()),
                    error: Some(Problem::Layout(e)),
                },
            })
            .collect();
        Self {
            orientation,
            dip: field.dip,
            readings,
            solutions,
        }
    }

    /// The true value of `which`.
    #[must_use]
    pub fn truth(&self, which: Reported) -> Angle {
        let o = &self.orientation;
        match which {
            Reported::Azimuth => o.azimuth,
            Reported::Zenith => o.zenith,
            Reported::Visir => o.visir,
            Reported::Dip => self.dip,
            Reported::ToolfaceMag => (o.azimuth + o.visir).wrapped_full_turn(),
        }
    }

    /// Recovered minus true, degrees (directions: the smallest signed turn), when defined.
    #[must_use]
    pub fn error_degrees(&self, solution: &Solution, which: Reported) -> Option<f64> {
        let recovered = angle_of(which, &solution.angles)?;
        let truth = self.truth(which);
        Some(if which.is_direction() {
            recovered.difference(truth).degrees()
        } else {
            (recovered - truth).degrees()
        })
    }

    /// The solution of `method`.
    #[must_use]
    pub fn solution(&self, method: Method) -> Option<&Solution> {
        self.solutions.iter().find(|s| s.method == method)
    }
}

#[cfg(test)]
#[allow(clippy::float_cmp)] // values must come back exactly, not approximately
mod tests {
    use super::*;
    use fluxgate_review::layout_file::LayoutValues;

    #[test]
    fn exact_recovers_the_truth() {
        let readout = Readout::compute(&Params::default());
        let exact = readout.solution(Method::Exact).expect("exact is computed");
        for which in Reported::ALL {
            let e = readout.error_degrees(exact, which).expect("defined");
            assert!(e.abs() < 1e-9, "{which:?}: {e}");
        }
    }

    #[test]
    fn vertical_and_degenerate_are_explained_not_nan() {
        let vertical = Readout::compute(&Params {
            theta: 0.0,
            ..Params::default()
        });
        let exact = vertical.solution(Method::Exact).expect("computed");
        assert!(exact.degrees(Reported::Azimuth).is_none());
        assert!(exact.degrees(Reported::ToolfaceMag).is_some());
        assert!(
            exact
                .problem
                .as_deref()
                .is_some_and(|p| p.contains("vertical"))
        );

        let degenerate = Readout::compute(&Params {
            // β1 = 90°, every deviation of F_x and F_z zero: F_x along −z_b, parallel to F_z.
            built: LayoutValues::angles([90.0, 35.0, 0.0, -0.5, 0.0, -0.3, 0.0, 0.0]),
            ..Params::default()
        });
        let exact = degenerate.solution(Method::Exact).expect("computed");
        assert!(exact.field_in_body.is_err());
        assert!(
            exact
                .problem
                .as_deref()
                .is_some_and(|p| p.contains("degenerate"))
        );
    }
}
