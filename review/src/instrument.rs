//! As built vs as believed: readings come from the sensor as it was built, recovery uses the
//! layout the instrument's algorithm believes in (the drawing, or a calibration).

use fluxgate_model::{
    Angles, Body, Field, Fluxgates, Layout, LayoutError, MIN_HORIZONTAL_FIELD, Method, Orientation,
    PartialAngles, Readings, Recovery, SolveError, Transform, VERTICAL_SIN_ZENITH, forward, survey,
};

/// `x` degrees wrapped into `(−180, 180]`, never `−0`.
///
/// ```
/// use fluxgate_review::wrap_half_turn_degrees as wrap;
/// assert_eq!(wrap(190.0), -170.0);
/// assert_eq!(wrap(-180.0), 180.0);
/// assert_eq!(wrap(540.0), 180.0);
/// assert!(wrap(-0.0).is_sign_positive());
/// ```
#[must_use]
pub fn wrap_half_turn_degrees(x: f64) -> f64 {
    let mut r = libm::fmod(x, 360.0);
    if r > 180.0 {
        r -= 360.0;
    } else if r <= -180.0 {
        r += 360.0;
    }
    r + 0.0
}

/// The errors of one recovery, each `recovered − true` in degrees, wrapped into
/// `(−180, 180]`; `None` where the readings do not determine that angle.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AngleErrors {
    /// Error of α, the magnetic azimuth.
    pub azimuth: Option<f64>,
    /// Error of θ, the zenith angle.
    pub zenith: Option<f64>,
    /// Error of φ, the visir angle.
    pub visir: Option<f64>,
    /// Error of ν, the magnetic dip.
    pub dip: Option<f64>,
    /// Error of the magnetic toolface α + φ.
    pub toolface_mag: Option<f64>,
}

/// The five reported quantities, in the order of every table: α, θ, φ, ν, α + φ.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Quantity {
    /// α, magnetic azimuth.
    Azimuth,
    /// θ, zenith angle (inclination).
    Zenith,
    /// φ, visir angle (gravity toolface).
    Visir,
    /// ν, magnetic dip.
    Dip,
    /// α + φ, magnetic toolface.
    ToolfaceMag,
}

impl Quantity {
    /// All five, in table order.
    pub const ALL: [Self; 5] = [
        Self::Azimuth,
        Self::Zenith,
        Self::Visir,
        Self::Dip,
        Self::ToolfaceMag,
    ];

    /// The name used in tables and files: `alpha`, `theta`, `phi`, `dip`, `toolface_mag`.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Azimuth => "alpha",
            Self::Zenith => "theta",
            Self::Visir => "phi",
            Self::Dip => "dip",
            Self::ToolfaceMag => "toolface_mag",
        }
    }

    /// Position in [`Quantity::ALL`].
    #[must_use]
    pub const fn index(self) -> usize {
        self as usize
    }
}

/// Why the true `orientation` in `field` itself lacks some angles, in the model's words and
/// by its thresholds, as if exact readings of it were solved: the tool vertical (sin θ below
/// [`VERTICAL_SIN_ZENITH`]: α and φ apart undefined, pointing up α + φ too), no horizontal
/// field (|cos ν| below [`MIN_HORIZONTAL_FIELD`], at a magnetic pole: α and α + φ undefined),
/// or both (no angle about the vertical).
/// `None` where every angle is one.
///
/// ```
/// use fluxgate_model::{Field, Orientation, SolveError};
/// use fluxgate_review::truth_undefined;
/// let o = Orientation::from_degrees(30.0, 60.0, 45.0);
/// assert!(truth_undefined(&o, &Field::from_dip_degrees(70.0)).is_none());
/// let pole = truth_undefined(&o, &Field::from_dip_degrees(90.0));
/// assert!(matches!(pole, Some(SolveError::NoHorizontalField { .. })));
/// let down = Orientation::from_degrees(30.0, 0.0, 45.0);
/// assert!(matches!(
///     truth_undefined(&down, &Field::from_dip_degrees(70.0)),
///     Some(SolveError::Vertical { .. })
/// ));
/// ```
#[must_use]
pub fn truth_undefined(orientation: &Orientation, field: &Field) -> Option<SolveError> {
    let Orientation {
        azimuth,
        zenith,
        visir,
    } = *orientation;
    let dip = field.dip;
    let no_horizontal = dip.cos().abs() < MIN_HORIZONTAL_FIELD;
    if zenith.sin().abs() < VERTICAL_SIN_ZENITH {
        // Vertical at a pole: no angle about the vertical at all (as the model says it).
        return Some(if no_horizontal {
            SolveError::NoHorizontalField {
                zenith,
                visir: None,
                dip,
            }
        } else if zenith.cos() > 0.0 {
            SolveError::Vertical {
                zenith,
                dip,
                toolface_mag: (azimuth + visir).wrapped_full_turn(),
            }
        } else {
            SolveError::VerticalUp {
                zenith,
                dip,
                visir_minus_azimuth: (visir - azimuth).wrapped_full_turn(),
            }
        });
    }
    no_horizontal.then_some(SolveError::NoHorizontalField {
        zenith,
        visir: Some(visir),
        dip,
    })
}

impl AngleErrors {
    /// The errors of `result` against the true `orientation` in `field`. An angle the true
    /// orientation does not have ([`truth_undefined`]) has no error, whatever was recovered:
    /// a build error or noise can make the readings give an azimuth at a magnetic pole, and
    /// compared with a truth that is not an angle it was an error of up to 180°.
    #[must_use]
    pub fn of(
        orientation: &Orientation,
        field: &Field,
        result: &Result<Angles, SolveError>,
    ) -> Self {
        Self::lacking(
            orientation,
            field,
            result,
            truth_undefined(orientation, field).as_ref(),
        )
    }

    /// [`AngleErrors::of`] with the truth's lack already known (`lacks`, from
    /// [`truth_undefined`]), for a caller that also reports it.
    fn lacking(
        orientation: &Orientation,
        field: &Field,
        result: &Result<Angles, SolveError>,
        lacks: Option<&SolveError>,
    ) -> Self {
        let recovered = PartialAngles::of(result);
        let error = |got: Option<fluxgate_model::Angle>, truth: f64| {
            got.map(|a| wrap_half_turn_degrees(a.degrees() - truth))
        };
        let (a, t, f) = (
            orientation.azimuth.degrees(),
            orientation.zenith.degrees(),
            orientation.visir.degrees(),
        );
        let truth = lacks.map(SolveError::known_angles);
        let has = |known: fn(&PartialAngles) -> bool| truth.as_ref().is_none_or(known);
        Self {
            azimuth: error(recovered.azimuth, a).filter(|_| has(|t| t.azimuth.is_some())),
            zenith: error(recovered.zenith, t),
            visir: error(recovered.visir, f).filter(|_| has(|t| t.visir.is_some())),
            dip: error(recovered.dip, field.dip.degrees()),
            toolface_mag: error(recovered.toolface_mag, a + f)
                .filter(|_| has(|t| t.toolface_mag.is_some())),
        }
    }

    /// The error of one quantity.
    #[must_use]
    pub const fn get(&self, quantity: Quantity) -> Option<f64> {
        match quantity {
            Quantity::Azimuth => self.azimuth,
            Quantity::Zenith => self.zenith,
            Quantity::Visir => self.visir,
            Quantity::Dip => self.dip,
            Quantity::ToolfaceMag => self.toolface_mag,
        }
    }

    /// All five, in [`Quantity::ALL`] order.
    #[must_use]
    pub const fn to_array(&self) -> [Option<f64>; 5] {
        [
            self.azimuth,
            self.zenith,
            self.visir,
            self.dip,
            self.toolface_mag,
        ]
    }
}

/// What one orientation gives: the errors, and why some are missing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outcome {
    /// `recovered − true` for each quantity the readings determine.
    pub errors: AngleErrors,
    /// Why the readings do not determine every angle, if they do not.
    pub error: Option<SolveError>,
}

impl Outcome {
    /// The errors of `result` against the true `orientation` in `field`, and why some are
    /// missing: the truth's own lack first (the readings of a sensor built off the drawing
    /// can seem vertical but not at the pole), else the readings'. The truth is asked once.
    #[must_use]
    pub fn of(
        orientation: &Orientation,
        field: &Field,
        result: Result<Angles, SolveError>,
    ) -> Self {
        let lacks = truth_undefined(orientation, field);
        Self {
            errors: AngleErrors::lacking(orientation, field, &result, lacks.as_ref()),
            error: lacks.or_else(|| result.err()),
        }
    }
}

/// A sensor as built, read by an algorithm that believes in another layout.
///
/// When `built == believed`, this is the plain model: `exact` recovers every orientation to
/// rounding. Otherwise the errors are exactly what the mismatch costs.
///
/// ```
/// use fluxgate_model::{Angle, Field, Layout, Method, Orientation};
/// use fluxgate_review::Instrument;
/// let drawing = Layout::tilted(Angle::from_degrees(40.0), Angle::from_degrees(-35.0));
/// let built = Layout { dbeta1: Angle::from_degrees(0.2), ..drawing };
/// let field = Field::from_dip_degrees(70.0);
/// let truth = Orientation::from_degrees(123.0, 37.0, 250.0);
/// // Believing the drawing, the exact method is off by the build error …
/// let believing_drawing = Instrument::new(Method::Exact, &built, &drawing)?;
/// let off = believing_drawing.outcome(&truth, &field).errors.azimuth.unwrap();
/// assert!(off.abs() > 1e-3);
/// // … and knowing the build, it is not.
/// let knowing_build = Instrument::new(Method::Exact, &built, &built)?;
/// assert!(knowing_build.outcome(&truth, &field).errors.azimuth.unwrap().abs() < 1e-9);
/// # Ok::<(), fluxgate_model::LayoutError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Instrument {
    built: Layout,
    built_fluxgates_from_body: Transform<Fluxgates, Body>,
    believed: Layout,
    recovery: Recovery,
}

impl Instrument {
    /// An instrument whose readings come from `built` and whose `method` recovers with
    /// `believed`.
    ///
    /// # Errors
    /// [`LayoutError`] when `method` cannot use `believed` ([`Recovery::new`]), or `built`
    /// has an angle that is not finite.
    pub fn new(method: Method, built: &Layout, believed: &Layout) -> Result<Self, LayoutError> {
        if let Err(e @ LayoutError::NonFinite { .. }) = built.check() {
            return Err(e);
        }
        Ok(Self {
            built: *built,
            built_fluxgates_from_body: built.fluxgates_from_body(),
            believed: *believed,
            recovery: Recovery::new(method, believed)?,
        })
    }

    /// The layout the readings come from.
    #[must_use]
    pub const fn built(&self) -> &Layout {
        &self.built
    }

    /// The layout the recovery uses.
    #[must_use]
    pub const fn believed(&self) -> &Layout {
        &self.believed
    }

    /// The prepared recovery (method and matrix).
    #[must_use]
    pub const fn recovery(&self) -> &Recovery {
        &self.recovery
    }

    /// What the built sensor reads in `orientation` and `field`.
    #[must_use]
    pub fn readings(&self, orientation: &Orientation, field: &Field) -> Readings {
        forward::simulate_with(
            orientation,
            field,
            self.built_fluxgates_from_body,
            &self.built.channels,
        )
    }

    /// What the instrument reports in `orientation` and `field`.
    ///
    /// # Errors
    /// As [`survey`]: where some angles are undefined.
    pub fn survey(&self, orientation: &Orientation, field: &Field) -> Result<Angles, SolveError> {
        survey(&self.readings(orientation, field), &self.recovery)
    }

    /// The errors of what the instrument reports in `orientation` and `field`.
    #[must_use]
    pub fn outcome(&self, orientation: &Orientation, field: &Field) -> Outcome {
        Outcome::of(orientation, field, self.survey(orientation, field))
    }
}

#[cfg(test)]
mod tests {
    use fluxgate_model::{Angle, Field, Layout, Method, Orientation, SolveError};

    use super::{Instrument, Quantity};

    /// A sensor built off its drawing reports an azimuth at a magnetic pole and at the
    /// vertical (its readings are not quite either); the truth has none there, so those angles
    /// have no error, and the outcome says why in the model's words. Off those places every
    /// angle has its error, and the same build's errors are small.
    #[test]
    fn angles_the_truth_lacks_have_no_error() {
        let drawing = Layout::tilted(Angle::from_degrees(45.0), Angle::from_degrees(45.0));
        let mut built = drawing;
        built.dbeta1 = Angle::from_degrees(0.2);
        built.delta_x = Angle::from_degrees(0.1);
        let instrument = Instrument::new(Method::Exact, &built, &drawing).unwrap();
        let errors = |alpha, theta, dip| {
            instrument.outcome(
                &Orientation::from_degrees(alpha, theta, 10.0),
                &Field::from_dip_degrees(dip),
            )
        };
        let defined = |o: &super::Outcome| Quantity::ALL.map(|q| o.errors.get(q).is_some());
        let tilted = errors(30.0, 45.0, 70.0);
        assert_eq!(defined(&tilted), [true; 5]);
        assert!(tilted.errors.azimuth.unwrap().abs() < 1.0);
        // At the pole: θ, φ and ν only.
        let pole = errors(30.0, 45.0, 90.0);
        assert_eq!(defined(&pole), [false, true, true, true, false], "{pole:?}");
        assert!(matches!(
            pole.error,
            Some(SolveError::NoHorizontalField { .. })
        ));
        // Vertical, pointing down: θ, ν and α + φ; up: θ and ν; vertical at the pole: the same.
        let down = errors(30.0, 0.0, 70.0);
        assert_eq!(defined(&down), [false, true, false, true, true], "{down:?}");
        assert!(matches!(down.error, Some(SolveError::Vertical { .. })));
        let up = errors(30.0, 180.0, 70.0);
        assert_eq!(defined(&up), [false, true, false, true, false], "{up:?}");
        assert!(matches!(up.error, Some(SolveError::VerticalUp { .. })));
        let both = errors(30.0, 0.0, 90.0);
        assert_eq!(
            defined(&both),
            [false, true, false, true, false],
            "{both:?}"
        );
        assert!(matches!(
            both.error,
            Some(SolveError::NoHorizontalField { visir: None, .. })
        ));
        // The pole's α error was up to 180° before: the recovered one is the build's noise.
        let raw = instrument.survey(
            &Orientation::from_degrees(30.0, 45.0, 10.0),
            &Field::from_dip_degrees(90.0),
        );
        assert!(raw.is_ok(), "the readings do give an azimuth: {raw:?}");
    }
}
