//! What a fit reports: the estimates with their 1σ, the correlations, the residuals per
//! channel and per station, the outliers.

use fluxgate_model::Layout;

use super::solver::Fit;
use super::{Calibration, Estimate, FitKey, FitParameter, Mode, OUTLIER_FLOOR, layout_with};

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
    let n_all = fit.parameters.len();
    let m = fit.residuals.len();
    let rss: f64 = fit.residuals.iter().map(|r| r * r).sum();
    #[allow(clippy::cast_precision_loss)] // counts far below 2^52
    let (m_f, dof) = (m as f64, (m.saturating_sub(n_all)).max(1) as f64);
    let s2 = rss / dof;
    let sigma = |i: usize| libm::sqrt((fit.covariance.get(i, i) * s2).max(0.0));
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
    // 3σ of the residual, but not below rounding: noise-free readings leave residuals of
    // ~1e-17, of which some are "3σ" by chance.
    let limit = (3.0 * libm::sqrt(s2)).max(OUTLIER_FLOOR);
    let outliers = fit
        .residuals
        .chunks(stride)
        .enumerate()
        .filter(|(_, r)| r.iter().any(|x| x.abs() > limit))
        .map(|(i, _)| i)
        .collect();
    let (dip, azimuths) = match mode {
        Mode::Stand => (None, Vec::new()),
        Mode::Field => {
            let extra = n_all - n - stations;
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
    }
}
