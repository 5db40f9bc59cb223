//! Tests of the scene: what it shows for the model's numbers, and the palettes' contrast.
#![allow(clippy::float_cmp)] // values must come back exactly, not approximately

use super::*;
use crate::readout::Readout;

/// sRGB (0..1) to linear light.
fn linear(c: f32) -> f64 {
    let c = f64::from(c);
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// Linear RGB to CIELAB (D65).
fn lab(rgb: [f64; 3]) -> [f64; 3] {
    let [r, g, b] = rgb.map(|c| c.clamp(0.0, 1.0));
    let xyz = [
        (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.950_47,
        0.2126 * r + 0.7152 * g + 0.0722 * b,
        (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.088_83,
    ];
    let f = xyz.map(|t| {
        if t > 0.008_856 {
            t.cbrt()
        } else {
            7.787 * t + 16.0 / 116.0
        }
    });
    [
        116.0 * f[1] - 16.0,
        500.0 * (f[0] - f[1]),
        200.0 * (f[1] - f[2]),
    ]
}

/// How `colour` looks with a colour-vision deficiency given by its linear-RGB matrix.
fn seen(colour: Rgba, deficiency: &[[f64; 3]; 3]) -> [f64; 3] {
    let rgb = [colour[0], colour[1], colour[2]].map(linear);
    lab(deficiency.map(|row| row[0] * rgb[0] + row[1] * rgb[1] + row[2] * rgb[2]))
}

fn delta_e(l: [f64; 3], r: [f64; 3]) -> f64 {
    ((l[0] - r[0]).powi(2) + (l[1] - r[1]).powi(2) + (l[2] - r[2]).powi(2)).sqrt()
}

#[test]
fn vector_colours_stay_apart_for_common_colour_vision_deficiencies() {
    // Machado, Oliveira & Fernandes (2009), severity 1, on linear RGB.
    let normal = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let deuteranopia = [
        [0.367_322, 0.860_646, -0.227_968],
        [0.280_085, 0.672_501, 0.047_413],
        [-0.011_820, 0.042_940, 0.968_881],
    ];
    let protanopia = [
        [0.152_286, 1.052_583, -0.204_868],
        [0.114_503, 0.786_281, 0.099_216],
        [-0.003_882, -0.048_116, 1.051_998],
    ];
    for (theme, p) in [("dark", Palette::DARK), ("light", Palette::LIGHT)] {
        let vectors = [
            ("G", p.gravity),
            ("M", p.magnetic),
            ("F_x", p.fluxgate[0]),
            ("F_y", p.fluxgate[1]),
            ("F_z", p.fluxgate[2]),
        ];
        for (vision, m) in [
            ("normal", normal),
            ("deuteranopia", deuteranopia),
            ("protanopia", protanopia),
        ] {
            let background = seen(p.background, &m);
            for (i, (a, ca)) in vectors.iter().enumerate() {
                let la = seen(*ca, &m);
                let d = delta_e(la, background);
                assert!(d >= 15.0, "{theme}, {vision}: {a} vs background: ΔE {d:.1}");
                for (b, cb) in &vectors[i + 1..] {
                    let d = delta_e(la, seen(*cb, &m));
                    assert!(d >= 15.0, "{theme}, {vision}: {a} vs {b}: ΔE {d:.1}");
                }
            }
        }
    }
}

#[test]
fn the_housing_lies_along_the_tool_axis_and_is_last() {
    let params = Params::default();
    let readout = Readout::compute(&params);
    let scene = Scene::build(&params, &readout.readings);
    let housing = scene.solids.last().expect("the housing");
    assert!(housing.color[3] < 1.0);
    let axis = (housing.to - housing.from).normalize();
    assert!(axis.abs_diff_eq(scene.tool_axis, 1e-6));
    assert!(scene.solids.iter().rev().skip(1).all(|s| s.color[3] >= 1.0));
    // θ = 60° from the vertical: z_b's down component is cos θ.
    assert!((scene.tool_axis.z - 0.5).abs() < 1e-6);
}

#[test]
fn every_label_is_finite() {
    let params = Params {
        dip: 90.0,
        theta: 0.0,
        ..Params::default()
    };
    let readout = Readout::compute(&params);
    let scene = Scene::build(&params, &readout.readings);
    assert!(scene.labels.iter().all(|l| l.at.is_finite()));
    assert!(scene.labels.iter().any(|l| l.text == "F_x"));
}

#[test]
fn a_degenerate_layout_draws_its_parallel_axes_in_red() {
    use fluxgate_review::layout_file::LayoutValues;
    let count_red = |params: &Params| {
        let readout = Readout::compute(params);
        Scene::build(params, &readout.readings)
            .solids
            .iter()
            .filter(|s| s.color == DEGENERATE)
            .count()
    };
    assert_eq!(count_red(&Params::default()), 0);
    // β1 = 90° with F_x's and F_z's deviations zero: F_x along −z_b, parallel to F_z.
    let parallel = Params {
        built: LayoutValues::angles([90.0, 35.0, 0.0, -0.5, 0.0, -0.3, 0.0, 0.0]),
        ..Params::default()
    };
    assert_eq!(count_red(&parallel), 2, "F_x and F_z");
    assert_eq!(
        degenerate_axes(&parallel.layout()),
        [true, false, true],
        "the two that are parallel"
    );
}
