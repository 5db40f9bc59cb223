//! What a fit reports: the estimates with their 1σ, the correlations, the residuals per
//! channel and per station, the outliers.

use fluxgate_model::Layout;

use super::solver::{Fit, Group};
use super::{
    Calibration, CalibrationError, Estimate, FitKey, FitParameter, Mode, OUTLIER_FLOOR,
    SensorNoise, layout_with,
};

/// A fit whose numbers overflowed (readings far outside the unit fields) is an error, named,
/// not a report of `inf`.
pub(crate) fn check_finite(fit: &Calibration) -> Result<(), CalibrationError> {
    if !fit.residual_rms.is_finite() {
        return Err(CalibrationError::NotFinite("residual"));
    }
    for p in &fit.parameters {
        if !p.estimate.is_finite() {
            return Err(CalibrationError::NotFinite(p.key.name()));
        }
        if !p.sigma.is_finite() {
            return Err(CalibrationError::NotFinite("1 sigma"));
        }
    }
    if let Some(d) = fit.dip
        && !(d.estimate.is_finite() && d.sigma.is_finite())
    {
        return Err(CalibrationError::NotFinite("dip"));
    }
    if fit.azimuths.iter().any(|a| !a.is_finite()) {
        return Err(CalibrationError::NotFinite("a station's azimuth"));
    }
    Ok(())
}

/// The report of `fit` over `keys` (its first parameters; in the field mode the dip and the
/// stations' azimuths follow), with `channels` naming each station's residuals in order.
pub(crate) fn report(
    nominal: &Layout,
    keys: &[FitKey],
    fit: &Fit,
    channels: &[&'static str],
    mode: Mode,
) -> Calibration {
    let stride = channels.len();
    let m = fit.residuals.len();
    let rss: f64 = fit.residuals.iter().map(|r| r * r).sum();
    #[allow(clippy::cast_precision_loss)] // counts far below 2^52
    let m_f = m as f64;
    // The covariance is in true units already: each group weighted by its own s².
    let sigma = |i: usize| libm::sqrt(fit.covariance.get(i, i).max(0.0));
    let n = keys.len();
    let parameters = keys
        .iter()
        .enumerate()
        .map(|(i, &key)| FitParameter {
            key,
            nominal: key.value(nominal),
            estimate: fit.parameters[i],
            sigma: sigma(i),
        })
        .collect();
    let mut correlations = Vec::new();
    for a in 0..n {
        for b in a + 1..n {
            let d = libm::sqrt(fit.covariance.get(a, a) * fit.covariance.get(b, b));
            let r = if d > 0.0 {
                fit.covariance.get(a, b) / d
            } else {
                0.0
            };
            correlations.push((keys[a], keys[b], r));
        }
    }
    correlations.sort_by(|x, y| y.2.abs().total_cmp(&x.2.abs()));
    let rms = |values: &mut dyn Iterator<Item = f64>, count: usize| {
        #[allow(clippy::cast_precision_loss)]
        let c = count.max(1) as f64;
        libm::sqrt(values.map(|r| r * r).sum::<f64>() / c)
    };
    let stations = m / stride.max(1);
    let channel_rms = channels
        .iter()
        .enumerate()
        .map(|(c, &name)| {
            let values = &mut fit.residuals.iter().skip(c).step_by(stride).copied();
            (name, rms(values, stations))
        })
        .collect();
    let station_rms = fit
        .residuals
        .chunks(stride)
        .map(|r| rms(&mut r.iter().copied(), stride))
        .collect();
    // 3σ of the residual (its own sensor's s and its own leverage), but not below rounding:
    // noise-free readings leave residuals of ~1e-17, of which some are "3σ" by chance.
    let outliers = fit
        .residuals
        .chunks(stride)
        .zip(fit.standardized.chunks(stride))
        .enumerate()
        .filter(|(_, (r, z))| {
            r.iter()
                .zip(*z)
                .any(|(r, z)| z.abs() > 3.0 && r.abs() > OUTLIER_FLOOR)
        })
        .map(|(i, _)| i)
        .collect();
    let (dip, azimuths) = match mode {
        Mode::Stand => (None, Vec::new()),
        Mode::Field => {
            let extra = fit.covariance.size() - n;
            let dip = (extra == 1).then(|| Estimate {
                start: fit.start[n],
                estimate: fit.parameters[n],
                sigma: sigma(n),
            });
            let azimuths = fit.parameters[n + extra..]
                .iter()
                .map(|a| a.rem_euclid(360.0))
                .collect();
            (dip, azimuths)
        }
    };
    Calibration {
        mode,
        dip,
        azimuths,
        layout: layout_with(nominal, keys, &fit.parameters),
        parameters,
        iterations: fit.iterations,
        converged: fit.converged,
        residual_rms: libm::sqrt(rss / m_f),
        channel_rms,
        station_rms,
        correlations,
        outliers,
        noise: noise(fit),
    }
}

/// Each moved group's estimated noise, fluxgates first.
fn noise(fit: &Fit) -> Vec<SensorNoise> {
    [Group::Fluxgates, Group::Accelerometers]
        .into_iter()
        .filter_map(|g| {
            let f = fit.groups[g as usize];
            f.moved().then(|| SensorNoise {
                sensor: g.name(),
                sigma: libm::sqrt(f.rss / f.dof().max(1e-300)),
                dof: f.dof(),
            })
        })
        .collect()
}
