//! `fluxgate field`: the help's example is what it prints, an official WMM2025 test value
//! comes through, bad rows keep their place with a reason, and usage errors exit 2 with
//! nothing but the message.

mod common;

use common::run;

fn rows(stdout: &[u8]) -> Vec<Vec<String>> {
    let mut reader = csv::Reader::from_reader(stdout);
    assert_eq!(
        reader.headers().unwrap().iter().collect::<Vec<_>>(),
        [
            "lat",
            "lon",
            "alt_km",
            "date",
            "declination",
            "dip",
            "total_nT",
            "horizontal_nT",
            "vertical_nT",
            "zone",
            "error"
        ]
    );
    reader
        .records()
        .map(|r| r.unwrap().iter().map(str::to_owned).collect())
        .collect()
}

#[test]
fn the_help_example_is_what_it_prints() {
    let help = String::from_utf8(run(&["field", "--help"], "").stdout).unwrap();
    let input = "lat,lon,alt_km,date\n70.26,-148.6,0,2026-01-01\n61.0,73.4,0,2026-06-01\n";
    let out = run(&["field"], input);
    assert!(out.status.success());
    for line in String::from_utf8(out.stdout).unwrap().lines() {
        assert!(
            help.contains(&format!("    {line}\n")) || help.ends_with(&format!("    {line}")),
            "{line}"
        );
    }
}

#[test]
fn an_official_test_value_comes_through() {
    // WMM2025 report: 2025.0, sea level, 80° N 0° E: X 6521.6, Y 145.9, Z 54791.5 nT, D 1.28°;
    // and 80° S 240° E (a longitude past 180°): D 68.78°.
    let out = run(
        &["field"],
        "date,lat,lon,alt_km\n2025-01-01,80,0,0\n2025-01-01,-80,240,0\n",
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let rows = rows(&out.stdout);
    let num = |r: &Vec<String>, i: usize| r[i].parse::<f64>().unwrap();
    assert!((num(&rows[0], 4) - 1.28).abs() <= 0.005, "{:?}", rows[0]);
    assert!((num(&rows[0], 8) - 54_791.5).abs() <= 0.06, "{:?}", rows[0]);
    assert!((num(&rows[0], 7) - 6521.6_f64.hypot(145.9)).abs() <= 0.1);
    assert!((num(&rows[1], 4) - 68.78).abs() <= 0.005, "{:?}", rows[1]);
    assert_eq!(rows[0][9], "ok");
    assert_eq!(rows[0][10], "");
}

#[test]
fn a_bad_row_keeps_its_place_and_says_why() {
    let input = "lat,lon,alt_km,date\n91,0,0,2026-01-01\n10,20,0,2031-01-01\n10,x,0,2026-01-01\n\
                 10,20,0,2026-02-30\n10,20,0,26-1-1\n85.8,139,0,2025-06-01\n10,20,0,2026-05-05\n";
    let out = run(&["field"], input);
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("5 of 7 rows") && stderr.contains("line 2"),
        "{stderr}"
    );
    let rows = rows(&out.stdout);
    assert_eq!(rows.len(), 7);
    for (row, why) in [
        (0, "line 2: latitude 91°"),
        (1, "line 3: 2031-01-01 is outside WMM2025's span"),
        (2, "line 4, column lon: \"x\" is not a number"),
        (
            3,
            "line 5, column date: `2026-02-30` is not a day of the calendar",
        ),
        (4, "line 6, column date: `26-1-1` is not a date YYYY-MM-DD"),
    ] {
        assert!(rows[row][10].contains(why), "{:?}", rows[row]);
        assert!(
            rows[row][4..10].iter().all(String::is_empty),
            "{:?}",
            rows[row]
        );
    }
    assert_eq!(
        rows[5][9], "blackout",
        "by the north magnetic pole: {:?}",
        rows[5]
    );
    assert_eq!(rows[6][10], "");
}

#[test]
fn usage_errors_exit_2_with_nothing_on_stdout() {
    let out = run(&["field"], "lat,lon\n1,2\n");
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    assert!(String::from_utf8_lossy(&out.stderr).contains("`alt_km`, `date`"));
    let out = run(&["field", "--dip", "3"], "");
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("takes no options"));
}

#[test]
fn solve_with_a_declination_adds_the_true_azimuth() {
    let layout = common::layout_file("field-orthogonal", "{}");
    let layout = layout.to_str().unwrap();
    let angles = "alpha,theta,phi,dip\n350,60,20,80.6\n10,45,0,70\n30,0,0,70\n";
    let readings = run(&["simulate", "--layout", layout], angles);
    assert!(readings.status.success());
    let readings = String::from_utf8(readings.stdout).unwrap();
    let out = run(
        &[
            "solve",
            "--layout",
            layout,
            "--method",
            "exact",
            "--declination",
            "14.25",
        ],
        &readings,
    );
    assert_eq!(out.status.code(), Some(1), "the vertical row has no α");
    let mut reader = csv::Reader::from_reader(out.stdout.as_slice());
    assert_eq!(
        reader.headers().unwrap().iter().next_back(),
        Some("alpha_true")
    );
    let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    let true_of = |i: usize| rows[i][6].parse::<f64>().unwrap();
    assert!(
        (true_of(0) - 4.25).abs() < 1e-9,
        "350 + 14.25 wraps to 4.25: {:?}",
        rows[0]
    );
    assert!((true_of(1) - 24.25).abs() < 1e-9, "{:?}", rows[1]);
    assert_eq!(&rows[2][6], "", "vertical: no azimuth, no true azimuth");
    // Without it, the columns are as before.
    let plain = run(
        &["solve", "--layout", layout, "--method", "exact"],
        &readings,
    );
    assert!(!String::from_utf8_lossy(&plain.stdout).contains("alpha_true"));
    for bad in ["east", "200", "NaN"] {
        let out = run(
            &[
                "solve",
                "--layout",
                layout,
                "--method",
                "exact",
                "--declination",
                bad,
            ],
            "",
        );
        assert_eq!(out.status.code(), Some(2), "{bad}");
        assert!(
            String::from_utf8_lossy(&out.stderr).contains("--declination"),
            "{bad}"
        );
    }
}
