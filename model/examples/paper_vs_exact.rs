//! How far the paper's eq. (10) is from the exact recovery as the tilt grows.
//!
//! `cargo run -p fluxgate-model --example paper_vs_exact`
//!
//! For each β (= β1 = β2), with every deviation at 1°, prints the worst azimuth, zenith-
//! independent dip and toolface errors of each method over a grid of orientations.

use fluxgate_model::{Angle, Field, Layout, Method, Orientation, Recovery, forward, survey};

fn main() {
    let field = Field::from_dip_degrees(70.0);
    let one = Angle::from_degrees(1.0);
    println!("worst |error| over α, φ in 15° steps, θ in 10°..170°, ν = 70°, all deviations 1°");
    println!(
        "{:>6} | {:>32} | {:>32}",
        "β", "azimuth error (°)", "dip error (°)"
    );
    let header: Vec<&str> = Method::ALL.iter().map(|m| m.name()).collect();
    println!(
        "{:>6} | {:>10}{:>11}{:>11} | {:>10}{:>11}{:>11}",
        "", header[1], header[2], header[3], header[1], header[2], header[3]
    );
    for beta_deg in [0.0, 15.0, 30.0, 45.0, 60.0] {
        let beta = Angle::from_degrees(beta_deg);
        let layout = Layout {
            dbeta1: one,
            dbeta2: one,
            delta_x: one,
            delta_y: one,
            lambda: one,
            epsilon: one,
            ..Layout::tilted(beta, beta)
        };
        let mut worst = [[0.0_f64; 2]; 4];
        for a in (0..360).step_by(15) {
            for t in (10..=170).step_by(10) {
                for f in (0..360).step_by(15) {
                    let o = Orientation::from_degrees(f64::from(a), f64::from(t), f64::from(f));
                    let readings = forward::simulate(&o, &field, &layout);
                    for (i, method) in Method::ALL.into_iter().enumerate() {
                        let Ok(recovery) = Recovery::new(method, &layout) else {
                            continue;
                        };
                        let Ok(angles) = survey(&readings, &recovery) else {
                            continue;
                        };
                        let az = angles.azimuth.difference(o.azimuth).degrees().abs();
                        let dip = angles.dip.difference(field.dip).degrees().abs();
                        worst[i][0] = worst[i][0].max(az);
                        worst[i][1] = worst[i][1].max(dip);
                    }
                }
            }
        }
        println!(
            "{beta_deg:>5}° | {:>10.4}{:>11.4}{:>11.1e} | {:>10.4}{:>11.4}{:>11.1e}",
            worst[1][0], worst[2][0], worst[3][0], worst[1][1], worst[2][1], worst[3][1]
        );
    }
}
