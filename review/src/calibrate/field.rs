//! Calibration in the field (multi-station analysis): the orientations are unknown, but the
//! field's strength (1 in the model's units) and its dip are the same at every station, so
//! readings that disagree with them reveal the sensor's errors.
//!
//! Each station's θ and φ come from its accelerometers (through their bias and scale where
//! those are fitted: eq. 4); its azimuth α is a nuisance parameter of the fit. The residuals
//! of a station are its three fluxgate readings against the model's at (α, θ, φ) and the dip,
//! and its accelerometers' magnitude against 1.
//!
//! What this mode can and cannot tell (derived, and checked by the tests): `|m| = 1` at every
//! station fixes the symmetric part of `diag(s) K` and the biases (the classic ellipsoid, nine
//! terms), and `m · ĝ = sin ν` fixes the triad's turn against the accelerometers (three more),
//! *provided the stations' gravity directions in the body differ*. A turn of the triad about
//! an axis along which every station's gravity lies changes neither — so with every station
//! vertical (θ = 0) a common turn of the fluxgates about z_b is exactly a change of each
//! station's α, and the fit says it cannot separate the terms that make it up; with the dip
//! fitted too, one more combination goes. The identifiability check names such pairs.

use fluxgate_model::{Angle, Field, Layout, LayoutError, Orientation, Readings, forward};

use super::normal::Jacobian;
use super::solver::{self, Group, LeastSquares};
use super::{
    Calibration, CalibrationError, CalibrationJob, FitKey, check_layout_and_keys, layout_with,
};

/// The dip in the field mode.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum DipInput {
    /// Known (from WMM at the site): held fixed.
    Known(Angle),
    /// Fitted, starting from this value.
    Fitted(Angle),
}

/// The residual channels of a field station.
pub(super) const FIELD_CHANNELS: [&str; 4] = ["Fx", "Fy", "Fz", "|g|"];

/// The sensor of each of them.
const FIELD_GROUPS: [Group; 4] = [
    Group::Fluxgates,
    Group::Fluxgates,
    Group::Fluxgates,
    Group::Accelerometers,
];

/// Step for the stations' azimuths and the dip, degrees.
const ANGLE_STEP: f64 = 1e-5;

/// The field mode's least-squares problem: the layout terms, the dip if fitted, then one
/// azimuth per station.
#[derive(Clone, Debug)]
pub(super) struct FieldProblem {
    nominal: Layout,
    keys: Vec<FitKey>,
    readings: Vec<Readings>,
    dip: DipInput,
}

impl FieldProblem {
    pub(super) fn nominal(&self) -> &Layout {
        &self.nominal
    }

    pub(super) fn keys(&self) -> &[FitKey] {
        &self.keys
    }

    fn extra(&self) -> usize {
        usize::from(matches!(self.dip, DipInput::Fitted(_)))
    }

    fn dip_at(&self, p: &[f64]) -> Angle {
        match self.dip {
            DipInput::Known(d) => d,
            DipInput::Fitted(_) => Angle::from_degrees(p[self.keys.len()]),
        }
    }

    /// The four residuals of station `s` with azimuth `alpha` (degrees).
    fn station(
        &self,
        layout: &Layout,
        k: fluxgate_model::Transform<fluxgate_model::Fluxgates, fluxgate_model::Body>,
        dip: Angle,
        s: usize,
        alpha: f64,
    ) -> [f64; 4] {
        let read = &self.readings[s];
        let g = layout.channels.undo_gravity(read.gravity.components());
        let orientation = Orientation {
            azimuth: Angle::from_degrees(alpha),
            zenith: Angle::from_radians(libm::atan2(libm::hypot(g.x, g.y), g.z)),
            visir: Angle::from_radians(libm::atan2(g.y, -g.x)),
        };
        let m = forward::field_in_body(&orientation, &Field { dip });
        let predicted = layout.channels.read_fluxgates((k * m).components());
        let f = read.fluxgates.components();
        [
            predicted.x - f.x,
            predicted.y - f.y,
            predicted.z - f.z,
            g.length() - 1.0,
        ]
    }

    fn alpha_index(&self, s: usize) -> usize {
        self.keys.len() + self.extra() + s
    }
}

impl LeastSquares for FieldProblem {
    fn residuals(&self, p: &[f64]) -> Result<Vec<f64>, LayoutError> {
        let layout = layout_with(&self.nominal, &self.keys, p);
        layout.check()?;
        let k = layout.fluxgates_from_body();
        let dip = self.dip_at(p);
        Ok((0..self.readings.len())
            .flat_map(|s| self.station(&layout, k, dip, s, p[self.alpha_index(s)]))
            .collect())
    }

    fn step(&self, i: usize) -> f64 {
        self.keys.get(i).map_or(ANGLE_STEP, |k| k.step())
    }

    fn name(&self, i: usize) -> &'static str {
        match self.keys.get(i) {
            Some(k) => k.name(),
            None if i == self.keys.len() && self.extra() == 1 => "dip",
            None => solver::AZIMUTH,
        }
    }

    fn groups(&self) -> &'static [Group] {
        &FIELD_GROUPS
    }

    /// The layout terms' and the dip's columns by central differences over every station;
    /// each azimuth's derivative over its own station only (it moves nothing else).
    fn jacobian(&self, p: &[f64]) -> Result<Jacobian, CalibrationError> {
        let shared = self.keys.len() + self.extra();
        let mut columns = Vec::with_capacity(shared);
        for i in 0..shared {
            columns.push(solver::central_difference(self, p, i)?);
        }
        let layout = layout_with(&self.nominal, &self.keys, p);
        let k = layout.fluxgates_from_body();
        let dip = self.dip_at(p);
        let mut local = Vec::with_capacity(4 * self.readings.len());
        for s in 0..self.readings.len() {
            let alpha = p[self.alpha_index(s)];
            let up = self.station(&layout, k, dip, s, alpha + ANGLE_STEP);
            let down = self.station(&layout, k, dip, s, alpha - ANGLE_STEP);
            local.extend((0..4).map(|c| (up[c] - down[c]) / (2.0 * ANGLE_STEP)));
        }
        Ok(Jacobian {
            shared: columns,
            local,
        })
    }
}

/// Fits `keys` of `nominal` to readings taken at unknown orientations, by Levenberg–Marquardt
/// with every station's azimuth a parameter too (and the dip, if [`DipInput::Fitted`]).
///
/// # Errors
/// [`CalibrationError`]: too few stations (each gives four residuals and costs one azimuth),
/// a bad reading or dip, a key asked twice, terms the stations cannot tell apart (see the
/// module's derivation), an unusable layout.
pub fn calibrate_field(
    nominal: &Layout,
    keys: &[FitKey],
    readings: &[Readings],
    dip: DipInput,
) -> Result<Calibration, CalibrationError> {
    CalibrationJob::field(nominal, keys, readings, dip)?.run()
}

/// The field problem and where it starts, once the inputs are checked.
pub(super) fn field_problem(
    nominal: &Layout,
    keys: &[FitKey],
    readings: &[Readings],
    dip: DipInput,
) -> Result<(FieldProblem, Vec<f64>), CalibrationError> {
    check_layout_and_keys(nominal, keys)?;
    let extra = usize::from(matches!(dip, DipInput::Fitted(_)));
    // Four residuals per station against one azimuth each: 3 per station for the rest.
    if 3 * readings.len() < keys.len() + extra {
        return Err(CalibrationError::TooFewStations {
            stations: readings.len(),
            parameters: keys.len() + extra,
        });
    }
    if readings.len() > super::MAX_FIELD_STATIONS {
        return Err(CalibrationError::TooManyStations {
            stations: readings.len(),
            max: super::MAX_FIELD_STATIONS,
        });
    }
    let start_dip = match dip {
        DipInput::Known(d) | DipInput::Fitted(d) => d,
    };
    if !(start_dip.is_finite() && start_dip.degrees().abs() <= 90.0) {
        return Err(CalibrationError::Dip(start_dip.degrees()));
    }
    for (i, r) in readings.iter().enumerate() {
        if let Some(why) = super::reading_problem(r) {
            return Err(CalibrationError::BadStation {
                station: i + 1,
                why,
            });
        }
    }
    // Each station's azimuth starts where the nominal layout's exact recovery puts it.
    let recovery = fluxgate_model::Recovery::new(fluxgate_model::Method::Exact, nominal)?;
    let mut start: Vec<f64> = keys.iter().map(|k| k.value(nominal)).collect();
    if extra == 1 {
        start.push(start_dip.degrees());
    }
    start.extend(
        readings
            .iter()
            .map(|r| fluxgate_model::survey(r, &recovery).map_or(0.0, |a| a.azimuth.degrees())),
    );
    let problem = FieldProblem {
        nominal: *nominal,
        keys: keys.to_vec(),
        readings: readings.to_vec(),
        dip,
    };
    Ok((problem, start))
}
