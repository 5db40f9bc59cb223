use super::*;

const SURVEY: &str = include_str!("../../docs/examples/survey.csv");
const PROFILE: &str = include_str!("../../docs/examples/mwd-profile.json");

fn setup(profile: ToolProfile) -> SurveySetup {
    SurveySetup {
        profile,
        reference: Reference {
            gravity: 9.81,
            field: 50_929.0,
            dip: 71.68,
        },
        limits: LimitSource::default(),
        believed: Layout::ORTHOGONAL,
        flags: String::new(),
        files: Vec::new(),
    }
}

fn read_all(text: &str, profile: ToolProfile) -> SurveyRead {
    let mut read = SurveyRead::open("s.csv", text.to_owned(), setup(profile)).unwrap();
    read.advance(f64::INFINITY, &|| 0.0);
    read
}

#[test]
fn every_row_read_with_its_line_and_passthrough() {
    let read = read_all(SURVEY, ToolProfile::parse(PROFILE).unwrap());
    assert!(read.done());
    assert_eq!(read.rows.len(), 30);
    assert_eq!(read.passthrough_names(), ["station", "depth_m"]);
    assert_eq!(read.passthrough(0), ["1", "300"]);
    assert_eq!(read.rows[0].line, 2);
    let c = read.counts;
    assert_eq!(c.pass + c.fail + c.undefined, 30);
}

#[test]
fn a_slice_a_call_with_progress() {
    let mut big = String::from("gx,gy,gz,Fx,Fy,Fz\n");
    for _ in 0..1000 {
        big.push_str("0,0,1,0.3,0,0.95\n");
    }
    let mut read = SurveyRead::open("big.csv", big, setup(ToolProfile::normalised())).unwrap();
    // A budget already spent: one look's rows a call.
    read.advance(0.0, &|| 0.0);
    assert_eq!(read.rows.len(), ROWS_PER_LOOK);
    assert!(
        read.progress() > 0.2 && read.progress() < 0.3,
        "{}",
        read.progress()
    );
    while !read.done() {
        read.advance(0.0, &|| 0.0);
    }
    assert_eq!(read.rows.len(), 1000);
    assert!((read.progress() - 1.0).abs() < 1e-12);
}

#[test]
fn bad_rows_keep_their_place_and_say_why() {
    let text = "depth,gx,gy,gz,Fx,Fy,Fz\n\n1,0,0,1,0.3,0,0.95\n2,0,0,x,0.3,0,0.95\n3,0,0\n4,0,,1,0,0,1\r\n";
    let read = read_all(text, ToolProfile::normalised());
    assert_eq!(read.rows.len(), 4);
    let why = |i: usize| read.rows[i].readings.clone().unwrap_err().to_string();
    assert!(read.rows[0].readings.is_ok());
    assert_eq!(read.rows[0].line, 3, "the blank line 2 is counted");
    assert_eq!(why(1), "line 4, column gz: \"x\" is not a number");
    assert_eq!(
        why(2),
        "line 5, column gz: missing (the row has 3 fields, the header more)"
    );
    assert_eq!(why(3), "line 6, column gy: empty, expected a number");
    assert_eq!(read.counts.undefined, 3);
    assert_eq!(read.passthrough(3), ["4"]);
}

#[test]
fn files_that_cannot_be_read_say_so() {
    let open =
        |text: &str| SurveyRead::open("f.csv", text.to_owned(), setup(ToolProfile::normalised()));
    assert_eq!(open("\n \n").unwrap_err(), SurveyError::Empty);
    assert_eq!(open("").unwrap_err(), SurveyError::Empty);
    assert_eq!(open("\u{feff}").unwrap_err(), SurveyError::Empty);
    assert_eq!(open("1,2,3,4,5,6\n").unwrap_err(), SurveyError::NoHeader);
    let missing = open("gx,gy,gz,Fx,Fy\n").unwrap_err().to_string();
    assert!(missing.contains("`Fz`"), "{missing}");
}

/// The fields of `text`'s first record.
fn first_record(text: &str) -> Vec<String> {
    let mut fields = Fields::default();
    read_record(&mut csv_reader(Delimiter::Comma), text, 0, &mut fields).expect("a record");
    fields.iter().map(str::to_owned).collect()
}

#[test]
fn quoted_fields_as_csv() {
    assert_eq!(first_record(r#"a,"b,c",d"#), ["a", "b,c", "d"]);
    assert_eq!(first_record(r#""say ""hi""",2"#), [r#"say "hi""#, "2"]);
    // A quote only opens a field at its start, as the csv crate reads it.
    assert_eq!(first_record(r#"a, "b",c"#), ["a", r#" "b""#, "c"]);
    assert_eq!(first_record("a,\"b\nc\",d\n"), ["a", "b\nc", "d"]);
    // A field longer than the reader's first buffer, and more fields than its first ends.
    let long = "x".repeat(1000);
    let many = vec!["1"; 40].join(",");
    assert_eq!(
        first_record(&format!("{long},y\n")),
        [long.clone(), "y".into()]
    );
    assert_eq!(first_record(&many).len(), 40);
}

#[test]
fn the_header_names_are_those_of_the_first_record_not_blank() {
    assert_eq!(
        header_names("\n\n depth ,\"G,X\" , GY\n1,2,3\n"),
        ["depth", "G,X", "GY"]
    );
    assert_eq!(header_names("\u{feff}a,b\n"), ["a", "b"]);
    // One mark is skipped, as the CLI skips one.
    assert_eq!(header_names("\u{feff}\u{feff}a,b\n"), ["\u{feff}a", "b"]);
    assert!(header_names("\n\n").is_empty());
    // A line of blanks before the header is skipped, as the CLI skips it.
    assert_eq!(header_names("\r\n \t\nA\n"), ["A"]);
    assert!(header_names(" \r\n\t\n").is_empty());
}

#[test]
fn rows_are_numbered_by_their_first_line_and_a_quoted_break_is_a_bad_row() {
    let text = "\u{feff}gx,gy,gz,Fx,Fy,Fz\r\n\n  \n0,0,1,0.3,0,0.95\r\n\"0\n\",0,1,0.3,0,0.95\n0,0,1,0.3,0,0.95";
    let read = read_all(text, ToolProfile::normalised());
    let lines: Vec<u64> = read.rows.iter().map(|r| r.line).collect();
    assert_eq!(lines, [4, 5, 7]);
    assert_eq!(read.passthrough_names(), Vec::<&str>::new());
    assert!(read.rows[0].readings.is_ok() && read.rows[2].readings.is_ok());
    assert_eq!(
        read.rows[1].readings.as_ref().unwrap_err().to_string(),
        "line 5: a quoted field runs over 1 line break (a `\"` without its closing `\"`?); \
         numbers need no quotes, and every row is one line"
    );
    assert!(read.done() && read.stopped_at.is_none());
}

#[test]
fn reading_stops_at_a_record_too_long_as_the_cli_does() {
    let row = "0,0,1,0.3,0,0.95\n";
    let text = format!(
        "gx,gy,gz,Fx,Fy,Fz\n{row}{row}0,0,1,0.3,0,{}\n{row}",
        "9".repeat(MAX_RECORD)
    );
    let read = read_all(&text, ToolProfile::normalised());
    assert_eq!(read.rows.len(), 2);
    assert_eq!(read.stopped_at, Some(4));
    assert!(read.done());
    assert!((read.progress() - 1.0).abs() < 1e-12);
    let header = format!("gx,gy,gz,Fx,Fy,{}\n{row}", "F".repeat(MAX_RECORD));
    let open = SurveyRead::open("f.csv", header, setup(ToolProfile::normalised()));
    assert_eq!(open.unwrap_err(), SurveyError::TooLong);
    // Just under the limit is read.
    let near = format!(
        "gx,gy,gz,Fx,Fy,Fz\n0,0,1,0.3,0,0.95{}\n",
        " ".repeat(MAX_RECORD - 18)
    );
    let read = read_all(&near, ToolProfile::normalised());
    assert_eq!((read.rows.len(), read.stopped_at), (1, None));
}

#[test]
fn budget_limits_are_each_stations_own() {
    let mut setup = setup(ToolProfile::parse(PROFILE).unwrap());
    let tolerance = fluxgate_review::Tolerance::mwd_grade();
    setup.limits = LimitSource::Budget(Box::new((tolerance, Layout::ORTHOGONAL)));
    let mut read = SurveyRead::open("s.csv", SURVEY.to_owned(), setup).unwrap();
    read.advance(f64::INFINITY, &|| 0.0);
    assert!(read.limits_vary());
    let limits: Vec<Limits> = read.rows.iter().filter_map(|r| r.limits).collect();
    assert_eq!(limits.len(), 30);
    assert!(
        limits
            .iter()
            .any(|l| (l.btotal_nt - limits[0].btotal_nt).abs() > 1e-6),
        "the limits vary from station to station"
    );
    assert_ne!(limits[0], Limits::default());
    // The row's limits are its QC's.
    let qc = read.station(5).unwrap().unwrap();
    assert_eq!(Some(qc.limits), read.rows[5].limits);
}
