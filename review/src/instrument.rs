//! As built vs as believed: readings come from the sensor as it was built, recovery uses the
//! layout the instrument's algorithm believes in (the drawing, or a calibration).

use fluxgate_model::{
    Angles, Body, Field, Fluxgates, Layout, LayoutError, Method, Orientation, PartialAngles,
    Readings, Recovery, SolveError, Transform, forward, survey,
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

impl AngleErrors {
    /// The errors of `result` against the true `orientation` in `field`.
    #[must_use]
    pub fn of(
        orientation: &Orientation,
        field: &Field,
        result: &Result<Angles, SolveError>,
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
        Self {
            azimuth: error(recovered.azimuth, a),
            zenith: error(recovered.zenith, t),
            visir: error(recovered.visir, f),
            dip: error(recovered.dip, field.dip.degrees()),
            toolface_mag: error(recovered.toolface_mag, a + f),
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
        let result = self.survey(orientation, field);
        Outcome {
            errors: AngleErrors::of(orientation, field, &result),
            error: result.err(),
        }
    }
}
