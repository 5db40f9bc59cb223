//! `fluxgate qc`: a real tool's file (its own columns, axis order, flipped signs, mg and nT,
//! a depth column) checked against WMM2025 and normal gravity at the place, with a magnetised
//! collar and a dip off flagged where they are; the deltas against the readings' own
//! construction; every bad option, profile, limits file and row named.

mod common;

use std::fmt::Write as _;

use common::{assert_usage_error, code, layout_file, number, run, stderr, table};
use fluxgate_model::{Field, Orientation, forward};
use fluxgate_review::gravity::normal_gravity;
use fluxgate_review::place::{Place, field_at};

const LAYOUT: &str = r#"{"beta1": 35, "beta2": 35, "dbeta1": 1, "dbeta2": -0.5, "delta_x": 0.5,
    "delta_y": -0.3, "lambda": 0.2, "epsilon": 0.4}"#;

/// An MWD-style profile: z, y, x order, Gx and Bx inverted, mg and nT.
const MWD: &str = r#"{"gravity": {"columns": ["GX", "GY", "GZ"], "signs": [-1, 1, 1], "unit": "mg"},
    "field": {"columns": ["BX", "BY", "BZ"], "signs": [-1, 1, 1], "unit": "nT"}}"#;

const PLACE: &str = "57.1,-2.1,0.05,2026-06-01";

/// The survey: depth, then GZ, GY, GX, BZ, BY, BX as the tool writes them; station 3 read
/// with a magnetised collar (+450 nT along the field), station 4 with its dip 0.6° steep.
fn survey() -> (String, f64, f64) {
    let place = Place {
        latitude_deg: 57.1,
        longitude_deg: -2.1,
        altitude_km: 0.05,
        date: (2026, 6, 1),
    };
    let earth = field_at(&place).expect("WMM2025 covers it");
    let gravity = normal_gravity(57.1, 0.05);
    let layout = fluxgate_review::layout_file::parse(LAYOUT).unwrap();
    let mut text = String::from("Depth,GZ,GY,GX,BZ,BY,BX\n");
    for (i, (a, t, p)) in [
        (10.0, 3.0, 20.0),
        (45.0, 30.0, 100.0),
        (80.0, 60.0, 200.0),
        (120.0, 85.0, 300.0),
        (250.0, 95.0, 45.0),
    ]
    .into_iter()
    .enumerate()
    {
        let dip = earth.dip_deg + if i == 3 { 0.6 } else { 0.0 };
        let field_scale = if i == 2 {
            1.0 + 450.0 / earth.total_nt
        } else {
            1.0
        };
        let r = forward::simulate(
            &Orientation::from_degrees(a, t, p),
            &Field::from_dip_degrees(dip),
            &layout,
        )
        .to_array();
        let mg = |g: f64| g * gravity / 9.806_65e-3;
        let nt = |f: f64| f * earth.total_nt * field_scale;
        writeln!(
            text,
            "{},{},{},{},{},{},{}",
            1000 + 30 * i,
            mg(r[2]),
            mg(r[1]),
            -mg(r[0]),
            nt(r[5]),
            nt(r[4]),
            -nt(r[3])
        )
        .unwrap();
    }
    (text, earth.total_nt, earth.dip_deg)
}

#[test]
fn a_tools_own_file_is_checked_against_the_earth_at_the_place() {
    let (text, _, _) = survey();
    let layout = layout_file("qc-layout", LAYOUT);
    let profile = layout_file("qc-mwd", MWD);
    let out = run(
        &[
            "qc",
            "--layout",
            layout.to_str().unwrap(),
            "--profile",
            profile.to_str().unwrap(),
            "--place",
            PLACE,
        ],
        &text,
    );
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let (header, rows) = table(&out);
    assert_eq!(header[0], "Depth", "the passthrough column first");
    assert_eq!(header[1..], fluxgate_cli_output());
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let statuses: Vec<(&str, &str)> = rows
        .iter()
        .map(|r| (r[col("status")].as_str(), r[col("reason")].as_str()))
        .collect();
    assert_eq!(
        statuses,
        [
            ("pass", ""),
            ("pass", ""),
            ("fail", "btotal"),
            ("fail", "dip"),
            ("pass", "")
        ]
    );
    assert_eq!(rows[2][0], "1060");
    // The deltas are what the readings were made with.
    assert!(
        (number(&rows[2][col("d_btotal")]) - 450.0).abs() < 1e-6,
        "{:?}",
        rows[2]
    );
    assert!(
        (number(&rows[3][col("d_dip")]) - 0.6).abs() < 1e-9,
        "{:?}",
        rows[3]
    );
    for row in &rows {
        assert!(number(&row[col("d_gtotal")]).abs() < 1e-9, "{row:?}");
        assert_eq!(row[col("lim_btotal")], "300.0");
    }
    // The angles are the orientations read, through the profile's order and signs.
    assert!(common::angular_gap_deg(number(&rows[1][col("alpha")]), 45.0) < 1e-9);
    assert!((number(&rows[1][col("theta")]) - 30.0).abs() < 1e-9);
}

fn fluxgate_cli_output() -> Vec<String> {
    [
        "alpha",
        "theta",
        "phi",
        "dip",
        "gtotal",
        "btotal",
        "d_gtotal",
        "d_btotal",
        "d_dip",
        "lim_gtotal",
        "lim_btotal",
        "lim_dip",
        "status",
        "reason",
    ]
    .map(str::to_owned)
    .to_vec()
}

#[test]
fn the_reference_given_as_numbers_and_limits_from_a_file() {
    // Today's columns in the model's units: no passthrough, the same rows as `solve` reads.
    let layout = layout_file("qc-layout-2", LAYOUT);
    let readings = forward::simulate(
        &Orientation::from_degrees(30.0, 60.0, 45.0),
        &Field::from_dip_degrees(70.2),
        &fluxgate_review::layout_file::parse(LAYOUT).unwrap(),
    )
    .to_array()
    .map(|v| v.to_string())
    .join(",");
    let input = format!("gx,gy,gz,Fx,Fy,Fz\n{readings}\n");
    let args = |limits: Option<&str>| {
        let mut a = vec![
            "qc",
            "--layout",
            layout.to_str().unwrap(),
            "--field-total",
            "50000",
            "--dip",
            "70",
        ]
        .into_iter()
        .map(str::to_owned)
        .collect::<Vec<_>>();
        if let Some(l) = limits {
            a.extend(["--limits".to_owned(), l.to_owned()]);
        }
        a
    };
    let out = run(
        &args(None).iter().map(String::as_str).collect::<Vec<_>>(),
        &input,
    );
    let (header, rows) = table(&out);
    assert_eq!(header, fluxgate_cli_output());
    assert_eq!(rows[0][12], "pass");
    assert!((number(&rows[0][8]) - 0.2).abs() < 1e-9);
    assert!((number(&rows[0][5]) - 50_000.0).abs() < 1e-9);
    let tight = layout_file("qc-limits", r#"{"dip_deg": 0.1}"#);
    let out = run(
        &args(Some(tight.to_str().unwrap()))
            .iter()
            .map(String::as_str)
            .collect::<Vec<_>>(),
        &input,
    );
    let (_, rows) = table(&out);
    assert_eq!(
        (rows[0][11].as_str(), rows[0][12].as_str()),
        ("0.1", "fail")
    );
    assert_eq!(rows[0][9], "2.5", "a missing key keeps its default");
}

#[test]
fn bad_options_profiles_limits_and_rows_are_named() {
    let layout = layout_file("qc-layout-3", "{}");
    let l = layout.to_str().unwrap();
    let good = "gx,gy,gz,Fx,Fy,Fz\n0,0,1,0.34,0,0.94\n";
    let reference = ["--field-total", "50000", "--dip", "70"];
    let with = |extra: &[&str]| {
        let mut a = vec!["qc", "--layout", l];
        a.extend_from_slice(extra);
        a.iter().map(|s| (*s).to_owned()).collect::<Vec<_>>()
    };
    let go = |args: Vec<String>, input: &str| {
        run(&args.iter().map(String::as_str).collect::<Vec<_>>(), input)
    };
    let bad_sign = layout_file(
        "qc-bad-sign",
        r#"{"gravity": {"columns": ["gx","gy","gz"], "unit": "g", "signs": [1, 0, 1]},
            "field": {"columns": ["Fx","Fy","Fz"], "unit": "nT"}}"#,
    );
    let bad_unit = layout_file(
        "qc-bad-unit",
        r#"{"gravity": {"columns": ["gx","gy","gz"], "unit": "gal"},
            "field": {"columns": ["Fx","Fy","Fz"], "unit": "nT"}}"#,
    );
    let bad_limits = layout_file("qc-bad-limits", r#"{"btotal_nT": -3}"#);
    let cases: Vec<(Vec<String>, &str, &str)> = vec![
        (with(&[]), good, "missing the reference"),
        (with(&["--place", "57,-2,0,2031-01-01"]), good, "--place"),
        (
            with(&["--place", "57,-2"]),
            good,
            "is not LAT,LON,ALT_KM,DATE",
        ),
        (
            with(&["--place", PLACE, "--dip", "70"]),
            good,
            "--place gives the reference",
        ),
        (
            with(&["--field-total", "-5", "--dip", "70"]),
            good,
            "--field-total",
        ),
        (
            with(&[&reference[..], &["--profile", "mwd"]].concat()),
            good,
            "unknown profile `mwd`",
        ),
        (
            with(&[&reference[..], &["--profile", bad_sign.to_str().unwrap()]].concat()),
            good,
            "`gravity.signs` must be three numbers, each 1 or -1",
        ),
        (
            with(&[&reference[..], &["--profile", bad_unit.to_str().unwrap()]].concat()),
            good,
            "`gravity.unit` a string, \"gal\" is not a unit of gravity",
        ),
        (
            with(&[&reference[..], &["--limits", bad_limits.to_str().unwrap()]].concat()),
            good,
            "`btotal_nT` must be a positive number",
        ),
        (
            with(&reference),
            "gx,gy,gz,Fx,Fz\n0,0,1,0.3,0.9\n",
            "the profile's column `Fy` (Fy) is not in the header (gx,gy,gz,Fx,Fz); the \
             header's 5 fields were parted by `,`",
        ),
        (
            with(&reference),
            "gx;gy;gz;Fx;Fz\n0;0;1;0,3;0,9\n",
            "the header's 5 fields were parted by `;`, the separator it has most of",
        ),
        (
            with(&reference),
            "gx,gy,gz,Fx,Fy,Fz,gx\n0,0,1,0.3,0.1,0.9,0\n",
            "the profile's column `gx` (gx) is in the header 2 times (fields 1, 7)",
        ),
        // Nothing on stdin: said so (it read "… is not in the header ()").
        (
            with(&reference),
            "",
            "the input is empty (no header line): expected the columns gx,gy,gz,Fx,Fy,Fz",
        ),
        (
            with(&[&reference[..], &["--method", "best"]].concat()),
            good,
            "`best`",
        ),
    ];
    for (args, input, needle) in cases {
        assert_usage_error(&go(args.clone(), input), needle);
    }
}

#[test]
fn a_bad_row_keeps_its_place_and_is_named() {
    let layout = layout_file("qc-layout-4", "{}");
    let out = run(
        &[
            "qc",
            "--layout",
            layout.to_str().unwrap(),
            "--field-total",
            "50000",
            "--dip",
            "70",
        ],
        "id,gx,gy,gz,Fx,Fy,Fz\nA,0,0,1,0.34,0,0.94\nB,0,zero,1,0.3,0,0.9\nC,0,0,0,0,0,0\n",
    );
    // Undefined with its reason; exit 1 with the line named.
    assert_eq!(code(&out), 1, "{}", stderr(&out));
    assert!(
        stderr(&out).contains("2 of 3 rows are undefined"),
        "{}",
        stderr(&out)
    );
    let (_, rows) = table(&out);
    assert_eq!(rows.len(), 3);
    assert_eq!((rows[0][0].as_str(), rows[0][13].as_str()), ("A", "pass"));
    assert_eq!(rows[1][13], "undefined");
    assert!(
        rows[1][14].contains("line 3, column gy: \"zero\" is not a number"),
        "{:?}",
        rows[1]
    );
    assert_eq!(rows[2][13], "undefined");
    assert!(!rows[2][14].is_empty());
    assert!(
        rows.iter()
            .flatten()
            .all(|f| !f.contains("NaN") && !f.contains("inf"))
    );
}

/// `--limits-from`: each station is held to 3σ of the tool's own tolerance budget at its
/// orientation (the engine's `limits_from`, held to Monte Carlo in its own test), so one dip
/// error passes where the budget allows it and fails where it does not.
#[test]
fn limits_from_a_tolerance_file_are_each_stations_own() {
    use fluxgate_model::{Method, Recovery};
    use fluxgate_review::profile::Reference;
    use fluxgate_review::qc::limits_from;
    let believed = fluxgate_review::layout_file::parse(LAYOUT).unwrap();
    let layout = layout_file("qc-layout-5", LAYOUT);
    let tolerance = layout_file("qc-mwd-grade", fluxgate_review::MWD_GRADE_JSON);
    let reference = Reference {
        gravity: 9.806_65,
        field: 50_000.0,
        dip: 70.0,
    };
    // The same 0.5° dip error at two orientations.
    let orientations = [(30.0, 60.0, 45.0), (120.0, 85.0, 300.0)];
    let mut input = String::from("gx,gy,gz,Fx,Fy,Fz\n");
    for (a, t, p) in orientations {
        let r = forward::simulate(
            &Orientation::from_degrees(a, t, p),
            &Field::from_dip_degrees(70.5),
            &believed,
        )
        .to_array()
        .map(|v| v.to_string());
        writeln!(input, "{}", r.join(",")).unwrap();
    }
    let args = [
        "qc",
        "--layout",
        layout.to_str().unwrap(),
        "--field-total",
        "50000",
        "--dip",
        "70",
        "--limits-from",
        tolerance.to_str().unwrap(),
    ];
    let out = run(&args, &input);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let (header, rows) = table(&out);
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let recovery = Recovery::new(Method::Exact, &believed).unwrap();
    let tolerance = fluxgate_review::Tolerance::mwd_grade();
    let mut statuses = Vec::new();
    for (row, (a, t, p)) in rows.iter().zip(orientations) {
        let own = limits_from(
            &tolerance,
            &believed,
            &recovery,
            &Orientation::from_degrees(a, t, p),
            &reference,
        )
        .unwrap();
        // At the solved orientation, which is the true one to 1e-12°.
        assert!(
            (number(&row[col("lim_dip")]) - own.dip_deg).abs() < 1e-9,
            "{row:?}"
        );
        assert!((number(&row[col("lim_btotal")]) - own.btotal_nt).abs() < 1e-6);
        assert!((number(&row[col("lim_gtotal")]) - own.gtotal_mg).abs() < 1e-9);
        let expected = if own.dip_deg < 0.5 { "fail" } else { "pass" };
        assert_eq!(row[col("status")], expected, "{row:?} {own:?}");
        statuses.push(row[col("status")].clone());
    }
    assert_eq!(statuses, ["pass", "fail"], "the budget tells the two apart");
    // Both kinds of limits at once: named.
    let limits_file = layout_file("qc-limits-both", "{}");
    let mut both = args.to_vec();
    both.extend(["--limits", limits_file.to_str().unwrap()]);
    assert_usage_error(&run(&both, &input), "--limits and --limits-from: give one");
    // A tolerance that moves nothing: each station undefined, said why; exit 1.
    let zero = layout_file("qc-zero-tolerance", "{}");
    let mut none = args.to_vec();
    none[8] = zero.to_str().unwrap();
    let out = run(&none, &input);
    assert_eq!(code(&out), 1);
    let (_, rows) = table(&out);
    assert!(rows.iter().all(|r| r[col("status")] == "undefined"
        && r[col("reason")].contains("gives this station no limit")
        && r[col("lim_dip")].is_empty()));
    // A tolerance of fluxgate build terms moves the field and the dip, not the gravity: those
    // two limited and judged (the 0.5° dip error fails both stations against 3σ of
    // hundredth-degree deviations), the gravity's limit empty; exit 0 (every station checked).
    let fluxgates = layout_file(
        "qc-fluxgate-tolerance",
        r#"{"dbeta1": 0.02, "dbeta2": 0.02, "delta_x": 0.01, "delta_y": 0.01}"#,
    );
    let mut some = args.to_vec();
    some[8] = fluxgates.to_str().unwrap();
    let out = run(&some, &input);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let (_, rows) = table(&out);
    for r in &rows {
        assert!(r[col("lim_gtotal")].is_empty(), "{r:?}");
        assert!(number(&r[col("lim_btotal")]) > 0.0 && number(&r[col("lim_dip")]) > 0.0);
        assert_eq!(
            (&*r[col("status")], &*r[col("reason")]),
            ("fail", "dip"),
            "{r:?}"
        );
    }
}
