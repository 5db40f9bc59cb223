//! Bias and scale: the readings carry them exactly as `F = diag(s) K m + b`,
//! `g_read = diag(s_g) g + b_g`, every method undoes them when it knows them, ideal channels
//! change nothing, and unusable ones are named.

use fluxgate_model::{
    ChannelKey, Channels, Layout, LayoutError, Method, Recovery, forward, survey,
};
use glam::DVec3;

use crate::support::{ANGLE_TOLERANCE_RAD, CASES, Sweep, angle_error};

/// Channels of a real instrument, a few times the industry's 1σ (ISCWSA MWD: 70 nT of a
/// ~50 000 nT field, scale 0.0016; accelerometers 0.004 m/s², scale 0.0005).
fn channels(sweep: &mut Sweep) -> Channels {
    let mut c = Channels::IDENTITY;
    for key in ChannelKey::ALL {
        let spread = if key.is_scale() { 0.005 } else { 0.01 };
        *c.get_mut(key) = key.ideal() + sweep.uniform(-spread, spread);
    }
    c
}

model_test! {
    /// The readings are the ideal ones through each channel's scale and bias, computed here
    /// component by component from `K` and the ideal `g` (not through `Channels`).
    fn readings_carry_each_channels_scale_and_bias() {
        let mut sweep = Sweep::new(40);
        for _ in 0..CASES / 4 {
            let (o, f) = (sweep.orientation(), sweep.field());
            let layout = Layout { channels: channels(&mut sweep), ..sweep.layout() };
            let ideal = forward::simulate(&o, &f, &Layout { channels: Channels::IDENTITY, ..layout });
            let read = forward::simulate(&o, &f, &layout);
            let c = layout.channels;
            let (fi, gi) = (ideal.fluxgates.components(), ideal.gravity.components());
            let (fr, gr) = (read.fluxgates.components(), read.gravity.components());
            for i in 0..3 {
                let expected_f = c.fluxgate_scale[i] * fi[i] + c.fluxgate_bias[i];
                let expected_g = c.gravity_scale[i] * gi[i] + c.gravity_bias[i];
                assert!((fr[i] - expected_f).abs() < 1e-15, "F {i}");
                assert!((gr[i] - expected_g).abs() < 1e-15, "g {i}");
            }
        }
    }
}

model_test! {
    /// A recovery that knows the channels recovers every angle to 1e-9 rad, with any method
    /// that is exact for the axes (exact always; nominal when the axes are as drawn); one
    /// that does not know them is off.
    fn every_method_undoes_the_channels_it_knows() {
        let mut sweep = Sweep::new(41);
        let mut ignorant_worst = 0.0_f64;
        for _ in 0..CASES / 4 {
            let (o, f) = (sweep.orientation(), sweep.field());
            let drawn = sweep.tilted_layout();
            let c = channels(&mut sweep);
            for (method, axes) in [(Method::Exact, sweep.layout()), (Method::Nominal, drawn)] {
                let layout = Layout { channels: c, ..axes };
                let readings = forward::simulate(&o, &f, &layout);
                let recovery = Recovery::new(method, &layout).expect("invertible");
                let a = survey(&readings, &recovery).expect("solvable");
                let errors = [
                    angle_error(a.azimuth, o.azimuth),
                    angle_error(a.zenith, o.zenith),
                    angle_error(a.visir, o.visir),
                    angle_error(a.dip, f.dip),
                ];
                assert!(errors.iter().all(|&e| e < ANGLE_TOLERANCE_RAD), "{method}: {errors:?}");
                let unaware =
                    Recovery::new(method, &Layout { channels: Channels::IDENTITY, ..layout })
                        .expect("invertible");
                if let Ok(b) = survey(&readings, &unaware) {
                    ignorant_worst = ignorant_worst.max(angle_error(b.azimuth, o.azimuth));
                }
            }
        }
        assert!(ignorant_worst > 1e-3, "ignoring 1 % channel errors costs: {ignorant_worst}");
    }
}

model_test! {
    /// Ideal channels give the paper's readings bit for bit (−0 stays −0).
    fn ideal_channels_change_nothing() {
        let c = Channels::IDENTITY;
        let v = DVec3::new(-0.0, 0.25, -1.5);
        assert_eq!(c.read_fluxgates(v).to_array().map(f64::to_bits), v.to_array().map(f64::to_bits));
        assert_eq!(c.undo_gravity(v).to_array().map(f64::to_bits), v.to_array().map(f64::to_bits));
        assert!(Layout::ORTHOGONAL.channels.is_identity());
        assert!(Layout::ORTHOGONAL.has_no_deviations());
        let biased = Layout {
            channels: Channels { fluxgate_bias: DVec3::X * 0.01, ..c },
            ..Layout::ORTHOGONAL
        };
        assert!(!biased.has_no_deviations(), "a bias is a build error too");
        assert!(biased.as_drawn().channels.is_identity());
    }
}

model_test! {
    /// A scale of zero (a dead channel), a negative one (wired backwards) or a NaN bias is
    /// refused by name, by every method.
    fn unusable_channels_are_named() {
        for (key, value) in [(ChannelKey::ScaleX, 0.0), (ChannelKey::GscaleZ, -1.0), (ChannelKey::BiasY, f64::NAN)] {
            let mut layout = Layout::ORTHOGONAL;
            *layout.channels.get_mut(key) = value;
            for method in Method::ALL {
                match Recovery::new(method, &layout) {
                    Err(LayoutError::BadChannel { key: k, .. }) => assert_eq!(k, key),
                    other => panic!("{method} {key}: {other:?}"),
                }
            }
            let message = layout.check().unwrap_err().to_string();
            assert!(message.contains(key.name()), "{message}");
        }
    }
}
