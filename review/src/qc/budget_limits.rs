//! QC limits from the tool's own tolerance budget: three times the linearised 1σ of the total
//! gravity, the total field and the dip at a station's orientation and the reference field,
//! from the same closed-form derivatives the budget's linearised figure uses
//! ([`crate::linear`]). A tool whose build is known to 0.1° and 0.14 % is held to what that
//! build allows, station by station, instead of one number for every tool and orientation.

use fluxgate_model::{ChannelKey, Field, Layout, LayoutKey, Orientation, Recovery, forward};
use glam::DVec3;

use super::Limits;
use crate::linear::{AngleGradients, axes_derivative};
use crate::profile::{Reference, STANDARD_GRAVITY};
use crate::tolerance::{Term, Tolerance};

/// The 1σ of `|g|` and `|m|` (in the model's units, fractions of the reference) and of the
/// dip (radians) at `orientation`, for the build of `tolerance` around `believed`, recovered
/// by `recovery`. `None` where a σ is not finite.
#[must_use]
pub fn sigmas(
    tolerance: &Tolerance,
    believed: &Layout,
    recovery: &Recovery,
    orientation: &Orientation,
    dip_deg: f64,
) -> Option<[f64; 3]> {
    let field = Field::from_dip_degrees(dip_deg);
    let k = believed.fluxgates_from_body();
    let nominal = forward::simulate_with(orientation, &field, k, &believed.channels);
    let g = recovery.gravity_in_body(nominal.gravity).components();
    let m = recovery.field_in_body(nominal.fluxgates).components();
    let (g_hat, m_hat) = (g.normalize_or_zero(), m.normalize_or_zero());
    let dip = AngleGradients::at(g, m);
    let (dip_g, dip_m) = (dip.by_gravity[3], dip.by_field[3]);
    let channels = &believed.channels;
    let recover = recovery.body_from_fluxgates().matrix();
    // A raw fluxgate change δF moves m by P (δF / s); a raw accelerometer change δg moves g by
    // δg / s_g (the believed scales undone).
    let field_change = |raw: DVec3| recover * (raw / channels.fluxgate_scale);
    let gravity_change = |raw: DVec3| raw / channels.gravity_scale;
    let mut variance = [0.0; 3];
    let mut add = |dg: DVec3, dm: DVec3, sigma: f64| {
        let change = [g_hat.dot(dg), m_hat.dot(dm), dip_g.dot(dg) + dip_m.dot(dm)];
        for (v, c) in variance.iter_mut().zip(change) {
            *v += (c * sigma) * (c * sigma);
        }
    };
    let m_true = forward::field_in_body(orientation, &field).components();
    for key in LayoutKey::ALL {
        let sigma = tolerance.sigma(Term::Layout(key));
        if sigma > 0.0 {
            let rows = axes_derivative(believed, key);
            let df = DVec3::new(
                rows[0].dot(m_true),
                rows[1].dot(m_true),
                rows[2].dot(m_true),
            );
            // The raw reading moves by s ∘ δ(K m); undoing the scale leaves P δ(K m).
            add(DVec3::ZERO, recover * df, sigma.to_radians());
        }
    }
    let axes = [DVec3::X, DVec3::Y, DVec3::Z];
    for axis in axes {
        add(
            gravity_change(axis),
            DVec3::ZERO,
            tolerance.sigma(Term::NoiseG),
        );
        add(
            DVec3::ZERO,
            field_change(axis),
            tolerance.sigma(Term::NoiseM),
        );
    }
    let ideal_f = k.matrix() * m_true;
    let g_true = forward::gravity_in_body(orientation).components();
    for key in ChannelKey::ALL {
        let sigma = tolerance.sigma(Term::Channel(key));
        let axis = axes[key.axis()];
        let (dg, dm) = match (key.is_fluxgate(), key.is_scale()) {
            (true, false) => (DVec3::ZERO, field_change(axis)),
            (true, true) => (DVec3::ZERO, field_change(axis * ideal_f.dot(axis))),
            (false, false) => (gravity_change(axis), DVec3::ZERO),
            (false, true) => (gravity_change(axis * g_true.dot(axis)), DVec3::ZERO),
        };
        add(dg, dm, sigma);
    }
    let sigmas = variance.map(libm::sqrt);
    sigmas.iter().all(|s| s.is_finite()).then_some(sigmas)
}

/// The station's limits: 3σ of each check in the QC's units (mg, nT, degrees). A check no
/// term of the tolerance moves (a σ of zero: no accelerometer term moves the total gravity)
/// has no limit, `NaN`, and is not judged, since a zero limit would fail every reading; the
/// others are. `None` where no check has a limit, or a σ is not finite.
#[must_use]
pub fn limits_from(
    tolerance: &Tolerance,
    believed: &Layout,
    recovery: &Recovery,
    orientation: &Orientation,
    reference: &Reference,
) -> Option<Limits> {
    let [g, b, d] = sigmas(tolerance, believed, recovery, orientation, reference.dip)?;
    let limit = |three_sigma: f64| {
        if three_sigma.is_finite() && three_sigma > 0.0 {
            three_sigma
        } else {
            f64::NAN
        }
    };
    let limits = Limits {
        gtotal_mg: limit(3.0 * g * reference.gravity / STANDARD_GRAVITY * 1e3),
        btotal_nt: limit(3.0 * b * reference.field),
        dip_deg: limit(3.0 * d.to_degrees()),
    };
    [limits.gtotal_mg, limits.btotal_nt, limits.dip_deg]
        .iter()
        .any(|l| l.is_finite())
        .then_some(limits)
}
