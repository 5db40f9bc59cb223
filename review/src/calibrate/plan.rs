//! Planning a test stand before a reading is taken: the classic station sequences, a greedy
//! D-optimal plan over a grid of candidate orientations, and the 1σ each fitted term would
//! have with a plan and a reading noise.
//!
//! With readings `y = f(p) + e`, `e` independent with 1σ `σ_g` on the accelerometers and
//! `σ_m` on the fluxgates, the fit's covariance is `(Jᵀ W J)⁻¹`, `W = diag(1/σ²)`, with `J` the
//! readings' Jacobian at the nominal layout. D-optimal: each station added is the candidate
//! that most increases `log det(Jᵀ W J)`.

use fluxgate_model::{Angle, Field, Layout, Orientation, forward};

use super::normal::Dense;
use super::{CalibrationError, FitKey};

/// A station of a plan: where the stand puts the tool.
pub type PlannedStation = Orientation;

/// The 12-position sequence: the tool axis down, level and up, each at four toolfaces
/// 90° apart (the stand's heading fixed at 30°).
#[must_use]
pub fn classic_12() -> Vec<PlannedStation> {
    [0.0, 90.0, 180.0]
        .into_iter()
        .flat_map(|theta| {
            [0.0, 90.0, 180.0, 270.0].map(|phi| Orientation::from_degrees(30.0, theta, phi))
        })
        .collect()
}

/// The 24-position sequence: the tool at 30°, 90° and 150° from vertical, each at eight
/// toolfaces 45° apart, the heading turning with the station.
#[must_use]
pub fn classic_24() -> Vec<PlannedStation> {
    let mut stations = Vec::new();
    for (t, theta) in [30.0, 90.0, 150.0].into_iter().enumerate() {
        for k in 0..8_u8 {
            let k = f64::from(k);
            let turn = 15.0 * f64::from(u8::try_from(t).unwrap_or(0));
            stations.push(Orientation::from_degrees(
                (20.0 + 45.0 * k + turn) % 360.0,
                theta,
                45.0 * k,
            ));
        }
    }
    stations
}

/// The candidates a D-optimal plan chooses from: θ every 30° from 0 to 180, toolface every
/// 45°, heading every 90°.
#[must_use]
pub fn candidates() -> Vec<PlannedStation> {
    let mut all = Vec::new();
    for t in 0..=6_u8 {
        for f in 0..8_u8 {
            for a in 0..4_u8 {
                all.push(Orientation::from_degrees(
                    90.0 * f64::from(a),
                    30.0 * f64::from(t),
                    45.0 * f64::from(f),
                ));
            }
        }
    }
    all
}

/// The reading noise a plan is judged against (1σ per reading, fractions of the field).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Noise {
    /// On each accelerometer.
    pub gravity: f64,
    /// On each fluxgate.
    pub field: f64,
}

/// The six readings' derivatives with respect to each key at `station`, weighted by 1/σ:
/// `n` columns of six.
fn weighted_rows(
    nominal: &Layout,
    keys: &[FitKey],
    station: &PlannedStation,
    dip: Angle,
    noise: Noise,
) -> Vec<[f64; 6]> {
    let field = Field { dip };
    keys.iter()
        .map(|&key| {
            let h = key.step();
            let at = |delta: f64| {
                let mut layout = *nominal;
                key.set(&mut layout, key.value(nominal) + delta);
                forward::simulate(station, &field, &layout).to_array()
            };
            let (up, down) = (at(h), at(-h));
            core::array::from_fn(|i| {
                let sigma = if i < 3 { noise.gravity } else { noise.field };
                (up[i] - down[i]) / (2.0 * h) / sigma
            })
        })
        .collect()
}

/// `Jᵀ W J` of a plan.
fn information(rows: &[Vec<[f64; 6]>], n: usize) -> Dense {
    let mut info = Dense::zeros(n);
    for station in rows {
        for p in 0..n {
            for q in 0..=p {
                let v: f64 = (0..6).map(|i| station[p][i] * station[q][i]).sum();
                info.add(p, q, v);
                if p != q {
                    info.add(q, p, v);
                }
            }
        }
    }
    info
}

fn check_noise(noise: Noise) -> Result<(), CalibrationError> {
    if noise.gravity > 0.0
        && noise.field > 0.0
        && noise.gravity.is_finite()
        && noise.field.is_finite()
    {
        Ok(())
    } else {
        Err(CalibrationError::Noise {
            gravity: noise.gravity,
            field: noise.field,
        })
    }
}

/// The 1σ each key would have from `plan` at `dip` with `noise`, or why the plan cannot
/// determine them (a key no station excites, two it cannot tell apart).
///
/// # Errors
/// [`CalibrationError`]: zero noise, too few stations, or an unidentifiable key.
pub fn predicted_sigma(
    nominal: &Layout,
    keys: &[FitKey],
    plan: &[PlannedStation],
    dip: Angle,
    noise: Noise,
) -> Result<Vec<f64>, CalibrationError> {
    check_noise(noise)?;
    if 6 * plan.len() < keys.len() {
        return Err(CalibrationError::TooFewStations {
            stations: plan.len(),
            parameters: keys.len(),
        });
    }
    let rows: Vec<_> = plan
        .iter()
        .map(|s| weighted_rows(nominal, keys, s, dip, noise))
        .collect();
    let n = keys.len();
    let info = information(&rows, n);
    let columns: Vec<Vec<f64>> = (0..n)
        .map(|k| rows.iter().flat_map(|r| r[k]).collect())
        .collect();
    let names: Vec<&'static str> = keys.iter().map(|k| k.name()).collect();
    super::solver::identifiable_names(&names, &columns)?;
    let covariance = info
        .inverse()
        .ok_or(CalibrationError::NotExcited(keys[0].name()))?;
    Ok((0..n)
        .map(|i| libm::sqrt(covariance.get(i, i).max(0.0)))
        .collect())
}

/// A plan of `count` stations chosen greedily from [`candidates`]: each the one that most
/// increases `log det(Jᵀ W J)` (with a small ridge until the plan determines every key).
///
/// # Errors
/// [`CalibrationError`] as [`predicted_sigma`] for the plan found.
pub fn d_optimal(
    nominal: &Layout,
    keys: &[FitKey],
    count: usize,
    dip: Angle,
    noise: Noise,
) -> Result<Vec<PlannedStation>, CalibrationError> {
    check_noise(noise)?;
    let n = keys.len();
    let pool = candidates();
    let rows: Vec<_> = pool
        .iter()
        .map(|s| weighted_rows(nominal, keys, s, dip, noise))
        .collect();
    // A ridge far below any station's information, so that the first picks are defined.
    let mut info = Dense::zeros(n);
    let scale = rows
        .iter()
        .flat_map(|r| r.iter().flatten())
        .fold(0.0_f64, |m, x| m.max(x * x));
    for i in 0..n {
        info.add(i, i, 1e-9 * scale);
    }
    let mut chosen = Vec::with_capacity(count);
    for _ in 0..count {
        let mut best: Option<(usize, f64)> = None;
        for (c, candidate) in rows.iter().enumerate() {
            let mut trial = info.clone();
            let add = information(core::slice::from_ref(candidate), n);
            trial.add_all(&add);
            if let Some(logdet) = trial.log_det()
                && best.is_none_or(|(_, b)| logdet > b)
            {
                best = Some((c, logdet));
            }
        }
        let Some((c, _)) = best else { break };
        info.add_all(&information(core::slice::from_ref(&rows[c]), n));
        chosen.push(pool[c]);
    }
    predicted_sigma(nominal, keys, &chosen, dip, noise)?;
    Ok(chosen)
}
