//! `--profile` on `solve`: the `normalised` profile gives today's bytes, a tool's own file
//! (its columns, order, signs and units, a depth column copied ahead) gives the orientations
//! it was read at, and readings in units with a layout's channel biases need the reference.

mod common;

use std::fmt::Write as _;

use common::{assert_usage_error, code, layout_file, number, run, stderr, stdout, table};
use fluxgate_model::{Field, Orientation, forward};

const LAYOUT: &str = r#"{"beta1": 35, "beta2": 35, "dbeta1": 1, "delta_x": 0.5, "lambda": 0.2}"#;

/// Rows of readings, bad ones among them: numbers, text, blanks, too few fields.
fn readings(seed: u64, rows: usize) -> String {
    let mut state = seed;
    let mut next = || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut text = String::from("gx,gy,gz,Fx,Fy,Fz\n");
    for i in 0..rows {
        match i % 17 {
            5 => text.push_str("0.1,x,0.9,0.3,0.2,0.8\n"),
            9 => text.push('\n'),
            11 => text.push_str("0.1,0.2\n"),
            13 => text.push_str("0,0,1,0.3,0.1,0.9\n"),
            _ => {
                let v: Vec<String> = (0..6).map(|_| (2.0 * next() - 1.0).to_string()).collect();
                writeln!(text, "{}", v.join(",")).unwrap();
            }
        }
    }
    text
}

#[test]
fn the_normalised_profile_gives_todays_bytes() {
    let layout = layout_file("profiles-layout", LAYOUT);
    let l = layout.to_str().unwrap();
    for seed in 1..=6 {
        let input = readings(seed, 200);
        for method in ["exact", "paper"] {
            let plain = run(&["solve", "--layout", l, "--method", method], &input);
            let profiled = run(
                &[
                    "solve",
                    "--layout",
                    l,
                    "--method",
                    method,
                    "--profile",
                    "normalised",
                ],
                &input,
            );
            assert_eq!(stdout(&plain), stdout(&profiled), "seed {seed} {method}");
            assert_eq!(code(&plain), code(&profiled));
            assert_eq!(stderr(&plain), stderr(&profiled));
            assert_eq!(code(&plain), 1, "bad rows among them");
        }
    }
    let with_declination = |extra: &[&str]| {
        let mut a = vec![
            "solve",
            "--layout",
            l,
            "--method",
            "exact",
            "--declination",
            "-3.5",
        ];
        a.extend_from_slice(extra);
        stdout(&run(&a, &readings(9, 50)))
    };
    assert_eq!(
        with_declination(&[]),
        with_declination(&["--profile", "normalised"])
    );
}

/// An MWD-style tool: z, y, x order, G_x and B_x inverted, mg and µT, a depth column.
const MWD: &str = r#"{"gravity": {"columns": ["GX", "GY", "GZ"], "signs": [-1, 1, 1], "unit": "mg"},
    "field": {"columns": ["BX", "BY", "BZ"], "signs": [-1, 1, 1], "unit": "uT"}}"#;

fn mwd_survey(layout: &fluxgate_model::Layout, orientations: &[(f64, f64, f64)]) -> String {
    let mut text = String::from("Depth,GZ,GY,GX,BZ,BY,BX\n");
    for (i, &(a, t, p)) in orientations.iter().enumerate() {
        let r = forward::simulate(
            &Orientation::from_degrees(a, t, p),
            &Field::from_dip_degrees(66.0),
            layout,
        )
        .to_array();
        let mg = |g: f64| g * 9.81 / 9.806_65e-3;
        let ut = |f: f64| f * 51.2;
        writeln!(
            text,
            "{},{},{},{},{},{},{}",
            500 + 30 * i,
            mg(r[2]),
            mg(r[1]),
            -mg(r[0]),
            ut(r[5]),
            ut(r[4]),
            -ut(r[3])
        )
        .unwrap();
    }
    text
}

#[test]
fn a_tools_own_file_solves_to_the_orientations_it_was_read_at() {
    let orientations = [(10.0, 3.0, 20.0), (45.0, 30.0, 100.0), (250.0, 95.0, 45.0)];
    let believed = fluxgate_review::layout_file::parse(LAYOUT).unwrap();
    let input = mwd_survey(&believed, &orientations);
    let layout = layout_file("profiles-layout-2", LAYOUT);
    let profile = layout_file("profiles-mwd", MWD);
    let args = [
        "solve",
        "--layout",
        layout.to_str().unwrap(),
        "--method",
        "exact",
        "--profile",
        profile.to_str().unwrap(),
    ];
    // Ideal channels: the angles need no reference.
    let out = run(&args, &input);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let (header, rows) = table(&out);
    assert_eq!(
        header,
        [
            "Depth",
            "alpha",
            "theta",
            "phi",
            "dip",
            "toolface_mag",
            "error"
        ]
    );
    for (row, (a, t, p)) in rows.iter().zip(orientations) {
        assert!(
            common::angular_gap_deg(number(&row[1]), a) < 1e-9,
            "{row:?}"
        );
        assert!((number(&row[2]) - t).abs() < 1e-9, "{row:?}");
        assert!(
            common::angular_gap_deg(number(&row[3]), p) < 1e-9,
            "{row:?}"
        );
        assert!((number(&row[4]) - 66.0).abs() < 1e-9, "{row:?}");
    }
    assert_eq!(rows[2][0], "560");
    // With channel biases the readings must be put in the model's units first.
    let biased = format!(
        "{}, \"bias_x\": 0.004, \"gbias_z\": -0.001}}",
        &LAYOUT[..LAYOUT.len() - 1]
    );
    let believed = fluxgate_review::layout_file::parse(&biased).unwrap();
    let biased_layout = layout_file("profiles-biased", &biased);
    let mut args = args.to_vec();
    args[2] = biased_layout.to_str().unwrap();
    let input = mwd_survey(&believed, &orientations);
    assert_usage_error(&run(&args, &input), "give the reference");
    args.extend(["--field-total", "51200", "--gravity", "9.81"]);
    let out = run(&args, &input);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let (_, rows) = table(&out);
    for (row, (a, t, _)) in rows.iter().zip(orientations) {
        assert!(
            common::angular_gap_deg(number(&row[1]), a) < 1e-9,
            "{row:?}"
        );
        assert!((number(&row[2]) - t).abs() < 1e-9, "{row:?}");
    }
    // A profile whose column the file lacks, and a profile given twice: named.
    args.truncate(7);
    args[2] = layout.to_str().unwrap();
    assert_usage_error(
        &run(&args, "Depth,GZ,GY,BZ,BY,BX\n1,2,3,4,5,6\n"),
        "the profile's column `GX` (gx) is not in the header",
    );
    let mut twice = args.clone();
    twice.extend(["--profile", "si"]);
    assert_usage_error(&run(&twice, &input), "--profile given more than once");
}

/// `simulate --profile` writes what `solve --profile` and `qc --profile` read: a round trip
/// through a tool's own units; the same file read through a second profile that describes it
/// differently (g with a scale of 1e-3 for mg, nT with a scale of 1000 for µT) gives the same
/// angles; noise is the same with and without a profile, and seeded.
#[test]
fn simulate_writes_a_profile_that_solve_and_qc_read_back() {
    let layout = layout_file("profiles-layout-3", LAYOUT);
    let l = layout.to_str().unwrap();
    let profile = layout_file("profiles-mwd-2", MWD);
    let same_file = layout_file(
        "profiles-mwd-other",
        r#"{"gravity": {"columns": ["GX", "GY", "GZ"], "signs": [-1, 1, 1], "unit": "g", "scale": 0.001},
            "field": {"columns": ["BX", "BY", "BZ"], "signs": [-1, 1, 1], "unit": "nT", "scale": 1000}}"#,
    );
    let angles = "station,alpha,theta,phi,dip,depth\nA,10,3,20,66,500\nB,45,30,100,66,530\nC,250,95,45,66,560\n";
    let magnitudes = ["--field-total", "51200", "--gravity", "9.81"];
    let mut args = vec![
        "simulate",
        "--layout",
        l,
        "--profile",
        profile.to_str().unwrap(),
    ];
    args.extend(magnitudes);
    let written = run(&args, angles);
    assert_eq!(code(&written), 0, "{}", stderr(&written));
    let survey = stdout(&written);
    assert!(
        survey.starts_with("station,depth,GX,GY,GZ,BX,BY,BZ\nA,500,"),
        "{survey}"
    );
    for reader in [&profile, &same_file] {
        let out = run(
            &[
                "solve",
                "--layout",
                l,
                "--method",
                "exact",
                "--profile",
                reader.to_str().unwrap(),
            ],
            &survey,
        );
        let (header, rows) = table(&out);
        assert_eq!(header[..3], ["station", "depth", "alpha"]);
        for (row, (a, t)) in rows.iter().zip([(10.0, 3.0), (45.0, 30.0), (250.0, 95.0)]) {
            assert!(
                common::angular_gap_deg(number(&row[2]), a) < 1e-9,
                "{row:?}"
            );
            assert!((number(&row[3]) - t).abs() < 1e-9, "{row:?}");
        }
        let qc = run(
            &[
                "qc",
                "--layout",
                l,
                "--profile",
                reader.to_str().unwrap(),
                "--field-total",
                "51200",
                "--gravity",
                "9.81",
                "--dip",
                "66",
            ],
            &survey,
        );
        let (header, rows) = table(&qc);
        let status = header.iter().position(|h| h == "status").unwrap();
        assert!(rows.iter().all(|r| r[status] == "pass"), "{}", stdout(&qc));
    }
    // In units without the magnitudes: named.
    assert_usage_error(
        &run(&["simulate", "--layout", l, "--profile", "si"], angles),
        "readings in units need the magnitudes",
    );
    // Magnitudes for readings that are fractions of them: named, not ignored.
    for profile in [&[][..], &["--profile", "normalised"][..]] {
        let args = [
            &["simulate", "--layout", l, "--field-total", "50000"][..],
            profile,
        ]
        .concat();
        assert_usage_error(
            &run(&args, angles),
            "without --profile (or with `normalised`) the readings are fractions of |G| and |M|",
        );
    }
}

/// `simulate --noise-m/--noise-g --seed`: seeded, by row, the same with and without a profile;
/// bad values named.
#[test]
fn simulated_noise_is_seeded_by_row() {
    let layout = layout_file("profiles-layout-4", LAYOUT);
    let l = layout.to_str().unwrap();
    let angles = "station,alpha,theta,phi,dip,depth\nA,10,3,20,66,500\nB,45,30,100,66,530\nC,250,95,45,66,560\n";
    let noisy = |extra: &[&str]| {
        let mut a = vec![
            "simulate",
            "--layout",
            l,
            "--noise-m",
            "1e-3",
            "--noise-g",
            "2e-4",
            "--seed",
            "5",
        ];
        a.extend_from_slice(extra);
        stdout(&run(&a, angles))
    };
    let plain = noisy(&[]);
    assert_eq!(plain, noisy(&[]));
    let profiled = noisy(&["--profile", "normalised"]);
    let strip = |t: &str| {
        t.lines()
            .skip(1)
            .map(|l| l.split(',').skip(2).collect::<Vec<_>>().join(","))
            .collect::<Vec<_>>()
    };
    assert_eq!(
        strip(&profiled),
        plain.lines().skip(1).map(str::to_owned).collect::<Vec<_>>()
    );
    let clean = stdout(&run(&["simulate", "--layout", l], angles));
    assert_ne!(plain, clean);
    for (a, b) in plain.lines().skip(1).zip(clean.lines().skip(1)) {
        for (x, y) in a.split(',').zip(b.split(',')) {
            assert!((number(x) - number(y)).abs() < 1e-2, "{a} {b}");
        }
    }
    assert_usage_error(
        &run(&["simulate", "--layout", l, "--seed", "3"], angles),
        "--seed goes with",
    );
    assert_usage_error(
        &run(&["simulate", "--layout", l, "--noise-m", "2"], angles),
        "--noise-m: `2` is not a 1 sigma",
    );
    assert_usage_error(
        &run(&["simulate", "--layout", l, "--dip", "70"], angles),
        "--dip",
    );
}
