//! The Survey tab reads a survey file as `fluxgate qc` does, on the files a user brings: a
//! spreadsheet's byte-order mark, Windows line ends, quoted fields, blank lines, short and
//! long rows, a quote left open, a line too long, numbers padded with blanks of any kind, `;`
//! or tabs between fields with decimal commas (a spreadsheet in such a locale). For
//! each, the lab's QC table is the CLI's output on the same file, byte for byte (the rows the
//! CLI writes before it stops, where it stops).
#![cfg(not(target_arch = "wasm32"))] // renders natively (tests/support)

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use fluxgate_lab::FluxgateLab;

mod support;

use support::survey::{cli_output, example, lab_with_survey};

/// The example survey's header and its first `n` data lines.
fn example_lines(n: usize) -> (String, Vec<String>) {
    let text = example("survey.csv");
    let mut lines = text.lines().map(str::to_owned);
    let header = lines.next().unwrap();
    (header, lines.take(n).collect())
}

/// The variants of the example survey a user's files come as, by name.
fn variants() -> Vec<(&'static str, String)> {
    let (header, rows) = example_lines(6);
    let join = |lines: &[String]| lines.join("\n") + "\n";
    let mut all = vec![header.clone()];
    all.extend(rows.iter().cloned());
    let plain = join(&all);
    let with_row = |i: usize, row: String| {
        let mut lines = all.clone();
        lines[i] = row;
        join(&lines)
    };
    let fields = |i: usize| -> Vec<String> { rows[i].split(',').map(str::to_owned).collect() };
    let edit = |i: usize, k: usize, f: &dyn Fn(&str) -> String| {
        let mut row = fields(i);
        row[k] = f(&row[k]);
        with_row(i + 1, row.join(","))
    };
    vec![
        ("as it is", plain.clone()),
        ("a byte-order mark", format!("\u{feff}{plain}")),
        ("CRLF line ends", plain.replace('\n', "\r\n")),
        ("no line end at the end", plain.trim_end().to_owned()),
        (
            "blank and blank-looking lines",
            plain.replacen('\n', "\n\n   \n\t\n", 3),
        ),
        ("a reading quoted", edit(0, 2, &|v| format!("\"{v}\""))),
        (
            "a station with a comma",
            edit(1, 0, &|v| format!("\"A,{v}\"")),
        ),
        (
            "a quote inside quotes",
            edit(1, 0, &|v| format!("\"{v}\"\"x\"")),
        ),
        (
            "blanks around a reading",
            edit(2, 3, &|v| format!("  {v}\t ")),
        ),
        (
            "a non-breaking space before a reading",
            edit(2, 4, &|v| format!("\u{a0}{v}")),
        ),
        (
            "a blank before a quote",
            edit(3, 5, &|v| format!(" \"{v}\"")),
        ),
        ("a reading with a unit", edit(3, 6, &|v| format!("{v} nT"))),
        ("a NaN reading", edit(4, 2, &|_| "NaN".into())),
        ("an inf reading", edit(4, 5, &|_| "-inf".into())),
        ("an empty reading", edit(4, 7, &|_| String::new())),
        ("a short row", with_row(2, fields(1)[..5].join(","))),
        ("a long row", with_row(2, format!("{},9,9", rows[1]))),
        ("a trailing comma", with_row(3, format!("{},", rows[2]))),
        ("a quote left open", edit(2, 0, &|v| format!("\"{v}"))),
        (
            "a quoted line break",
            edit(2, 1, &|v| format!("\"{v}\nmore\"")),
        ),
        (
            "a line over 64 kB",
            with_row(4, format!("{},{}", rows[3], "9".repeat(70_000))),
        ),
        ("header names quoted", {
            let quoted: Vec<String> = header.split(',').map(|n| format!("\"{n}\"")).collect();
            plain.replacen(&header, &quoted.join(","), 1)
        }),
        ("header names padded", {
            let padded: Vec<String> = header.split(',').map(|n| format!(" {n} ")).collect();
            plain.replacen(&header, &padded.join(","), 1)
        }),
        ("blank lines before the header", format!("\n  \n{plain}")),
        (
            "a CRLF blank line before the header",
            format!("\r\n{plain}"),
        ),
        (
            "a byte-order mark and blank lines before the header",
            format!("\u{feff} \r\n\t\n{plain}"),
        ),
        // A spreadsheet in a locale with a decimal comma writes `;` between fields.
        ("semicolons and decimal commas", decimal_comma(&plain, ";")),
        ("semicolons and decimal points", plain.replace(',', ";")),
        ("tabs and decimal commas", decimal_comma(&plain, "\t")),
        ("tabs and decimal points", plain.replace(',', "\t")),
        (
            "semicolons, a decimal comma in a column copied ahead",
            decimal_comma(&plain, ";").replacen(";300;", ";300,5;", 1),
        ),
        (
            "semicolons, a reading with a thousands separator",
            decimal_comma(&plain, ";").replacen(";1001,", ";1.001,", 1),
        ),
        (
            "semicolons, a decimal point among decimal commas",
            decimal_comma(&plain, ";").replacen(";1001,5765102422046;", ";1.002;", 1),
        ),
        (
            "semicolons, a station name with a comma, quoted",
            decimal_comma(&plain, ";").replacen("\n2;", "\n\"B,2\";", 1),
        ),
    ]
}

/// `plain` (the example survey's CSV) with `separator` between fields and a decimal comma.
fn decimal_comma(plain: &str, separator: &str) -> String {
    plain.replace(',', separator).replace('.', ",")
}

/// What the lab made of a survey file: its QC table, or why it refused the file.
fn lab_says(harness: &Harness<'_, FluxgateLab>) -> Result<String, String> {
    let app = harness.state();
    match app.panels.survey.survey() {
        Some(read) => {
            assert!(read.done());
            Ok(read.qc_table())
        }
        None => Err(format!("{:?}", app.panels.survey)),
    }
}

/// Whether the lab's table is the CLI's output (exit 0, or 1 for failed stations or a stop),
/// or both refused the file (the CLI's usage error, 2).
fn agree(lab: &Result<String, String>, cli: &std::process::Output) -> bool {
    match (lab, cli.status.code()) {
        (Ok(table), Some(0 | 1)) => table.as_bytes() == cli.stdout,
        (Err(_), Some(2)) => true,
        _ => false,
    }
}

/// Whether the lab stopped reading where the CLI did (at a record too long), or neither did.
fn stops_alike(
    read: Option<&fluxgate_lab::survey::SurveyRead>,
    cli: &std::process::Output,
) -> bool {
    let stderr = String::from_utf8_lossy(&cli.stderr);
    let stopped = read.and_then(|r| r.stopped_at);
    match stopped {
        Some(line) => stderr.contains(&format!("line {line}: a record longer than")),
        None => !stderr.contains("a record longer than"),
    }
}

#[test]
fn the_lab_reads_every_kind_of_survey_file_as_the_cli_does() {
    let reference = lab_with_survey(&example("survey.csv"));
    let read = reference.state().panels.survey.survey().expect("read");
    let (command, files) = (read.command(), read.setup.files.clone());
    let mut differ = Vec::new();
    for (name, text) in variants() {
        let harness = lab_with_survey(&text);
        let lab = lab_says(&harness);
        if name.starts_with("semicolons")
            || name.starts_with("tabs")
            || name.ends_with("before the header")
        {
            // Read, not refused alike: every station checked, the readings' own numbers.
            let table = lab.as_ref().expect(name);
            assert_eq!(table.lines().count(), 1 + 6, "{name}: {table}");
            let plain = lab_says(&reference).unwrap();
            let verdicts = |t: &str| -> Vec<String> {
                t.lines()
                    .take(7)
                    .map(|l| l.rsplit(',').nth(1).unwrap().to_owned())
                    .collect()
            };
            if !name.contains("thousands") && !name.contains("a decimal point among") {
                assert_eq!(verdicts(table), verdicts(&plain), "{name}");
            }
        }
        if let Some(line) = harness
            .state()
            .panels
            .survey
            .survey()
            .and_then(|r| r.stopped_at)
        {
            let said = format!("Stopped reading at line {line}: a record longer than 65536 bytes");
            assert!(
                harness.query_by_label_contains(&said).is_some(),
                "{name}: the tab says where reading stopped"
            );
        }
        let out = cli_output(harness.state(), files.iter(), &command, &text);
        let cli = String::from_utf8_lossy(&out.stdout).into_owned();
        let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
        let agree = agree(&lab, &out) && stops_alike(harness.state().panels.survey.survey(), &out);
        if !agree {
            differ.push(format!(
                "{name}:\n  lab: {lab:?}\n  cli ({:?}): {cli:?} {stderr:?}",
                out.status.code()
            ));
        }
    }
    assert!(differ.is_empty(), "{}", differ.join("\n"));
}

/// Seeded random edits of the example survey (the bytes CSV is made of, and blanks of other
/// kinds, put anywhere), read by the lab's reader and by the CLI: the same table, every time.
#[test]
fn random_edits_of_a_survey_are_read_alike() {
    let reference = lab_with_survey(&example("survey.csv"));
    let app = reference.state();
    let read = app.panels.survey.survey().expect("read");
    let (command, files, setup) = (read.command(), read.setup.files.clone(), read.setup.clone());
    let (header, rows) = example_lines(8);
    let plain = format!("{header}\n{}\n", rows.join("\n"));
    // Every other case edits the same survey as a spreadsheet with a decimal comma writes it.
    let bases = [plain.clone(), decimal_comma(&plain, ";")];
    let pieces = [
        ",", "\"", "\"\"", "\n", "\r\n", "\r", " ", "\t", "\u{a0}", "x", "1e", "-", "\u{feff}",
        ",,", ";", ".",
    ];
    let mut seed = 0x5eed_u64;
    let mut next = |n: usize| {
        // xorshift64*: reproducible without a dependency.
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        usize::try_from(seed.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 33).unwrap() % n
    };
    let mut differ = Vec::new();
    for case in 0..200 {
        let mut text = bases[case % 2].clone();
        for _ in 0..=next(4) {
            let mut at = next(text.len());
            while !text.is_char_boundary(at) {
                at -= 1;
            }
            text.insert_str(at, pieces[next(pieces.len())]);
        }
        let lab = fluxgate_lab::survey::SurveyRead::open("survey.csv", text.clone(), setup.clone())
            .map(|mut read| {
                read.advance(f64::INFINITY, &|| 0.0);
                read
            });
        let out = cli_output(app, files.iter(), &command, &text);
        let table = lab
            .as_ref()
            .map(fluxgate_lab::survey::SurveyRead::qc_table)
            .map_err(ToString::to_string);
        if !agree(&table, &out) || !stops_alike(lab.as_ref().ok(), &out) {
            differ.push(format!(
                "case {case} {text:?}:\n  lab: {table:?}\n  cli ({:?}): {:?} {:?}",
                out.status.code(),
                String::from_utf8_lossy(&out.stdout),
                String::from_utf8_lossy(&out.stderr)
            ));
        }
    }
    assert!(differ.is_empty(), "{}", differ.join("\n"));
}
