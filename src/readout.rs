//! [`Readout`]: every number the lab shows, computed by the model crate from [`Params`] —
//! what the side panel displays and what `window.fluxgateLab.state()` returns.

use fluxgate_model::{
    Angle, Body, Field, LayoutError, Method, Orientation, PartialAngles, Readings, Recovery,
    SolveError, Vector, forward, survey,
};

use crate::params::Params;
use crate::state::UiState;
use crate::state::measured::{Measured, SimulatedAngles};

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
    /// The orientation the 3D view shows: the sliders' (with measured readings, the angles
    /// solved from them: [`show_measured`]).
    pub orientation: Orientation,
    /// The dip shown.
    pub dip: Angle,
    /// The six readings: simulated for the orientation, or measured.
    pub readings: Readings,
    /// One per method, in [`Method::ALL`] order.
    pub solutions: Vec<Solution>,
    /// What the readings were made at, where it is known: the orientation and dip shown for
    /// simulated readings, a measurement's own truth (the simulated board's) or `None` (real
    /// data: no errors can be told).
    pub truth: Option<(Orientation, Angle)>,
    /// Why the truth lacks some angles ([`fluxgate_review::truth_undefined`]), where it is
    /// known and does; asked once, when the readout is made.
    truth_lacks: Option<SolveError>,
}

impl Readout {
    /// Simulates the readings for `params` and recovers them with every method.
    #[must_use]
    pub fn compute(params: &Params) -> Self {
        Self::of(params, None)
    }

    /// The readout of `params`, with `measured` readings in place of the simulated ones where
    /// given (recovered with the believed layout, as the instrument would).
    #[must_use]
    pub fn of(params: &Params, measured: Option<&Measured>) -> Self {
        let orientation = params.orientation();
        let field = params.field();
        let built = params.layout();
        let believed = params.believed_layout();
        let (readings, truth) = match measured {
            None => (
                forward::simulate(&orientation, &field, &built),
                Some((orientation, field.dip)),
            ),
            Some(m) => (
                m.readings,
                m.truth.map(|t| {
                    (
                        Orientation::from_degrees(t.alpha, t.theta, t.phi),
                        Angle::from_degrees(t.dip),
                    )
                }),
            ),
        };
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
        let truth_lacks = truth
            .as_ref()
            .and_then(|(o, dip)| fluxgate_review::truth_undefined(o, &Field { dip: *dip }));
        Self {
            orientation,
            dip: field.dip,
            readings,
            solutions,
            truth,
            truth_lacks,
        }
    }

    /// The true value of `which`, where the truth is known and has it: at a magnetic pole
    /// (and for α and φ apart, with the tool vertical) the true orientation has no such angle
    /// ([`fluxgate_review::truth_undefined`]), whatever a method recovers from readings a
    /// wrong layout tilts off the vertical.
    #[must_use]
    pub fn truth(&self, which: Reported) -> Option<Angle> {
        let (o, dip) = self.truth.as_ref()?;
        if let Some(lacks) = self.truth_undefined() {
            angle_of(which, &lacks.known_angles())?;
        }
        Some(match which {
            Reported::Azimuth => o.azimuth,
            Reported::Zenith => o.zenith,
            Reported::Visir => o.visir,
            Reported::Dip => *dip,
            Reported::ToolfaceMag => (o.azimuth + o.visir).wrapped_full_turn(),
        })
    }

    /// Why the truth lacks some angles ([`fluxgate_review::truth_undefined`]), where it is
    /// known and does.
    #[must_use]
    pub const fn truth_undefined(&self) -> Option<SolveError> {
        self.truth_lacks
    }

    /// Recovered minus true, degrees (directions: the smallest signed turn), when defined
    /// and the truth is known.
    #[must_use]
    pub fn error_degrees(&self, solution: &Solution, which: Reported) -> Option<f64> {
        let recovered = angle_of(which, &solution.angles)?;
        let truth = self.truth(which)?;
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

/// Shows `measured` readings as the lab's current ones: the sliders take the angles the
/// exact method recovers from them with the believed layout (each angle it cannot recover — α
/// and α+φ's parts when vertical — keeps its value), and `state.measured` holds them; the
/// first such readings keep the simulation's angles for [`back_to_simulation`]. Returns the
/// model's reason when some angle could not be recovered.
pub fn show_measured(state: &mut UiState, measured: Measured) -> Option<String> {
    if state.measured.is_none() {
        let p = &state.params;
        state.simulated = Some(SimulatedAngles {
            alpha: p.alpha,
            theta: p.theta,
            phi: p.phi,
            dip: p.dip,
        });
    }
    let believed = state.params.believed_layout();
    let result = Recovery::new(Method::Exact, &believed).map(|r| survey(&measured.readings, &r));
    let problem = match result {
        Err(e) => Some(e.to_string()),
        Ok(result) => {
            let angles = PartialAngles::of(&result);
            let p = &mut state.params;
            if let Some(a) = angles.azimuth {
                p.alpha = a.full_turn_degrees();
            }
            if let Some(t) = angles.zenith {
                p.theta = t.degrees();
            }
            match (angles.visir, angles.toolface_mag) {
                (Some(f), _) => p.phi = f.full_turn_degrees(),
                // Vertical: only α + φ is defined; α keeps its value, φ makes up the sum.
                (None, Some(sum)) => p.phi = (sum.degrees() - p.alpha).rem_euclid(360.0),
                (None, None) => {}
            }
            if let Some(d) = angles.dip {
                p.dip = d.degrees();
            }
            result.err().map(|e| e.to_string())
        }
    };
    state.measured = Some(measured);
    problem
}

/// *Back to the simulation*: the measured readings are put away and the sliders get back the
/// orientation and dip they held before them.
pub fn back_to_simulation(state: &mut UiState) {
    state.measured = None;
    if let Some(s) = state.simulated.take() {
        let p = &mut state.params;
        (p.alpha, p.theta, p.phi, p.dip) = (s.alpha, s.theta, s.phi, s.dip);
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

    /// At a magnetic pole the methods that believe a wrong layout still recover an azimuth
    /// (the default's built layout is off its drawing), but the truth has none: no error for
    /// α or α + φ, as the Sweep and Map tabs say it (they showed "+152.148°" in red here).
    #[test]
    fn at_a_pole_no_method_has_an_azimuth_error() {
        let pole = Readout::compute(&Params {
            dip: 90.0,
            ..Params::default()
        });
        assert!(matches!(
            pole.truth_undefined(),
            Some(SolveError::NoHorizontalField { .. })
        ));
        let nominal = pole.solution(Method::Nominal).expect("computed");
        assert!(
            nominal.degrees(Reported::Azimuth).is_some(),
            "it recovers one"
        );
        assert_eq!(pole.truth(Reported::Azimuth), None);
        for s in &pole.solutions {
            assert_eq!(
                pole.error_degrees(s, Reported::Azimuth),
                None,
                "{:?}",
                s.method
            );
            assert_eq!(pole.error_degrees(s, Reported::ToolfaceMag), None);
            assert!(pole.error_degrees(s, Reported::Zenith).is_some());
        }
        let tilted = Readout::compute(&Params::default());
        assert!(tilted.truth_undefined().is_none());
        assert!(
            tilted
                .error_degrees(tilted.solution(Method::Nominal).unwrap(), Reported::Azimuth)
                .is_some()
        );
    }

    fn measured_from(params: &Params, truth: bool) -> Measured {
        use crate::state::measured::{MeasuredSource, Truth};
        Measured {
            readings: forward::simulate(&params.orientation(), &params.field(), &params.layout()),
            source: MeasuredSource::Live,
            truth: truth.then_some(Truth {
                alpha: params.alpha,
                theta: params.theta,
                phi: params.phi,
                dip: params.dip,
            }),
        }
    }

    #[test]
    fn measured_readings_with_their_truth_read_as_the_simulation_does() {
        let params = Params::default();
        let measured = measured_from(&params, true);
        assert_eq!(
            Readout::of(&params, Some(&measured)),
            Readout::compute(&params)
        );
    }

    #[test]
    fn measured_readings_without_a_truth_have_no_errors_and_move_the_sliders() {
        let truth = Params {
            alpha: 123.4,
            theta: 37.5,
            phi: 291.0,
            dip: 61.25,
            ..Params::default()
        };
        let mut state = UiState::default();
        // The believed layout is the built one: the exact method recovers the truth.
        state.params.built = truth.built;
        let measured = measured_from(&truth, false);
        assert_eq!(show_measured(&mut state, measured), None);
        let p = &state.params;
        for (got, want) in [
            (p.alpha, truth.alpha),
            (p.theta, truth.theta),
            (p.phi, truth.phi),
            (p.dip, truth.dip),
        ] {
            assert!((got - want).abs() < 1e-9, "{got} against {want}");
        }
        let readout = Readout::of(&state.params, state.measured.as_ref());
        assert_eq!(readout.readings, measured.readings);
        assert!(readout.truth(Reported::Azimuth).is_none());
        for s in &readout.solutions {
            for which in Reported::ALL {
                assert_eq!(readout.error_degrees(s, which), None, "{:?}", s.method);
            }
        }
        let exact = readout.solution(Method::Exact).expect("computed");
        assert!((exact.degrees(Reported::Azimuth).expect("defined") - 123.4).abs() < 1e-9);
    }

    #[test]
    fn back_to_the_simulation_gives_the_sliders_back_their_angles() {
        let mut state = UiState::default();
        let simulated = (state.params.alpha, state.params.theta, state.params.phi);
        state.params.dip = 12.5;
        let data = Params {
            alpha: 123.4,
            theta: 37.5,
            phi: 291.0,
            dip: 61.25,
            ..Params::default()
        };
        // Two readings in a row (a stream): the angles kept are the simulation's, not the
        // first reading's.
        for alpha in [123.4, 150.0] {
            let data = Params { alpha, ..data };
            assert_eq!(show_measured(&mut state, measured_from(&data, false)), None);
        }
        assert!((state.params.alpha - 150.0).abs() < 1e-9);
        back_to_simulation(&mut state);
        assert_eq!(state.measured, None);
        let p = &state.params;
        assert_eq!((p.alpha, p.theta, p.phi), simulated);
        assert_eq!(p.dip, 12.5);
        assert_eq!(state.simulated, None, "used once");
        back_to_simulation(&mut state);
        assert_eq!(
            state.params.alpha, simulated.0,
            "a second time changes nothing"
        );
    }

    #[test]
    fn a_vertical_measurement_keeps_alpha_and_makes_up_the_sum_with_phi() {
        let truth = Params {
            alpha: 10.0,
            theta: 0.0,
            phi: 50.0,
            ..Params::default()
        };
        let mut state = UiState::default();
        state.params.alpha = 200.0;
        let problem = show_measured(&mut state, measured_from(&truth, false));
        assert!(problem.is_some_and(|p| p.contains("vertical")));
        assert_eq!(state.params.alpha, 200.0);
        assert!(state.params.theta.abs() < 1e-9);
        let sum = (state.params.alpha + state.params.phi).rem_euclid(360.0);
        assert!((sum - 60.0).abs() < 1e-9, "{sum}");
    }
}
