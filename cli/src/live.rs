//! A live sensor's lines on the command line: `fluxgate emit` writes a simulated board's
//! lines ([`fluxgate_review::board`]); `fluxgate solve --format` reads a board's lines on
//! stdin ([`fluxgate_review::line_protocol`]) and writes each row as its line completes, so
//! `cat /dev/ttyACM0 | fluxgate solve --format motioncal --layout L --method exact` is a
//! live log. Lines that are not the format's are counted on stderr, never fatal.

use std::io::{self, Read, Write};
use std::path::PathBuf;
use std::time::{Duration, Instant};

use fluxgate_model::{Orientation, Recovery};
use fluxgate_review::board::{Board, Motion};
use fluxgate_review::line_protocol::{Line, LineFormat, LineParser, LineSplitter};
use fluxgate_review::profile::{Reference, STANDARD_GRAVITY};
use lexopt::prelude::*;

use crate::profiled::{self, ReferenceArgs, ReferenceFlags};
use crate::review_args::{path, set_once, text};
use crate::solve::{OUTPUT, OUTPUT_TRUE, write_solved};
use crate::table::RowWriter;
use crate::{Fatal, Summary, layout_file};

/// A format by name: `motioncal`, `uni`, or `csv` under `profile` (`normalised` by default).
///
/// # Errors
/// A usage message naming the formats, or the profile's problem.
pub fn format(name: &str, profile: Option<&str>) -> Result<LineFormat, Fatal> {
    match name {
        "motioncal" | "uni" if profile.is_some() => Err(Fatal::Usage(format!(
            "--profile goes with --format csv: `{name}` lines have their own columns and units"
        ))),
        "motioncal" => Ok(LineFormat::MotionCal),
        "uni" => Ok(LineFormat::Uni),
        "csv" => Ok(LineFormat::Csv(Box::new(profiled::profile(profile)?))),
        _ => Err(Fatal::Usage(format!(
            "--format: `{}` is not motioncal, uni or csv",
            crate::angles::short(name)
        ))),
    }
}

/// Reads a board's lines from `input` as they come and writes one row of angles per reading,
/// flushed after each chunk read. The last line needs no ending.
///
/// # Errors
/// [`Fatal::Io`] when reading or writing fails.
pub fn solve_lines<R: Read, W: Write, E: Write>(
    mut input: R,
    output: W,
    recovery: &Recovery,
    format: LineFormat,
    reference: &Reference,
    declination: Option<f64>,
    diagnostics: &mut E,
) -> Result<Summary, Fatal> {
    let mut out = RowWriter::new(io::BufWriter::new(output));
    let write_failed = |e: &io::Error| Fatal::io("writing the output", e);
    let header: &[&str] = if declination.is_some() {
        &OUTPUT_TRUE
    } else {
        &OUTPUT
    };
    out.text_row(header).map_err(|e| write_failed(&e))?;
    out.flush().map_err(|e| write_failed(&e))?;
    let mut splitter = LineSplitter::default();
    let mut parser = LineParser::new(format, *reference);
    let mut summary = Summary::default();
    let mut failure = None;
    let mut buffer = vec![0u8; 1 << 13];
    loop {
        let n = match input.read(&mut buffer) {
            Ok(0) => 0,
            Ok(n) => n,
            Err(e) if e.kind() == io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(Fatal::io("reading the input", &e)),
        };
        let chunk: &[u8] = if n == 0 { b"\n" } else { &buffer[..n] };
        splitter.feed(chunk, |split| {
            let line = parser.tally.lines + 1;
            if let (Line::Reading(values), None) = (parser.line(split), &failure) {
                match write_solved(&mut out, Ok(values), recovery, declination) {
                    Ok(error) => summary.count(error.is_some().then_some(line)),
                    Err(e) => failure = Some(e),
                }
            }
        });
        if let Some(e) = failure {
            return Err(write_failed(&e));
        }
        out.flush().map_err(|e| write_failed(&e))?;
        if n == 0 {
            break;
        }
    }
    // The final "\n" ends a last line without one, or makes an empty line of its own: not
    // counted.
    let t = parser.tally;
    let lines = t.lines - u64::from(t.skipped > 0 && splitter.pending() == 0);
    writeln!(
        diagnostics,
        "fluxgate solve: {} lines: {} readings, {} malformed, the rest skipped (headers, \
         other kinds of line, blank)",
        lines, t.parsed, t.malformed
    )
    .map_err(|e| Fatal::io("writing to stderr", &e))?;
    Ok(summary)
}

/// `fluxgate emit …`.
#[derive(Clone, Debug, PartialEq)]
pub struct EmitArgs {
    /// The sensor as built.
    pub layout: PathBuf,
    /// `motioncal`, `uni` or `csv`.
    pub format: String,
    /// The CSV's profile.
    pub profile: Option<String>,
    /// Lines per second; 0: as fast as they can be written.
    pub rate: f64,
    /// Lines to write.
    pub count: u64,
    /// 1σ per channel, a fraction of |G| and |M|.
    pub noise: f64,
    /// How the board moves.
    pub motion: Motion,
    /// The noise's seed.
    pub seed: u64,
    /// The place's magnitudes and dip (50 000 nT, 70°, 9.80665 m/s² if not given).
    pub reference: Option<ReferenceArgs>,
}

/// The slowest `--rate` but 0: a line every 1000 s (10⁸ lines then take 3000 years, still a
/// time the clock can hold).
const MIN_RATE_HZ: f64 = 1e-3;

/// Parses `fluxgate emit`'s options. `Ok(None)` means `--help`.
///
/// # Errors
/// A usage message.
pub fn parse_emit(parser: &mut lexopt::Parser) -> Result<Option<EmitArgs>, String> {
    let (mut layout, mut format, mut profile, mut rate) = (None, None, None, None);
    let (mut count, mut noise, mut motion, mut seed) = (None, None, None, None);
    let mut flags = ReferenceFlags::default();
    while let Some(arg) = parser.next().map_err(|e| e.to_string())? {
        match arg {
            Short('h') | Long("help") => return Ok(None),
            Long("layout") => path(parser, "--layout", &mut layout)?,
            Long("format") => set_once(&mut format, "--format", text(parser)?)?,
            Long("profile") => set_once(&mut profile, "--profile", text(parser)?)?,
            Long("rate") => {
                let hz = number(parser, "--rate", 0.0, 1e6)?;
                if hz > 0.0 && hz < MIN_RATE_HZ {
                    return Err(format!(
                        "--rate: {} lines per second is slower than one in {} s: give 0 (as \
                         fast as they can be written) or a rate from {MIN_RATE_HZ} to 1e6",
                        fluxgate_review::shown::number(hz),
                        1.0 / MIN_RATE_HZ
                    ));
                }
                set_once(&mut rate, "--rate", hz)?;
            }
            Long("count") => {
                let value = text(parser)?;
                let n = value
                    .trim()
                    .parse::<u64>()
                    .ok()
                    .filter(|n| *n <= 100_000_000);
                let n = n.ok_or_else(|| {
                    format!(
                        "--count: `{}` is not a whole number of lines up to 1e8",
                        crate::angles::short(&value)
                    )
                })?;
                set_once(&mut count, "--count", n)?;
            }
            Long("noise") => set_once(&mut noise, "--noise", number(parser, "--noise", 0.0, 0.1)?)?,
            Long("motion") => set_once(&mut motion, "--motion", motion_of(&text(parser)?)?)?,
            Long("seed") => {
                let value = text(parser)?;
                let s = value.trim().parse::<u64>().map_err(|_| {
                    format!(
                        "--seed: `{}` is not a whole number from 0",
                        crate::angles::short(&value)
                    )
                })?;
                set_once(&mut seed, "--seed", s)?;
            }
            Long(flag) if ReferenceFlags::FLAGS.contains(&flag) => {
                let flag = flag.to_owned();
                flags.take(&flag, parser)?;
            }
            _ => return Err(arg.unexpected().to_string()),
        }
    }
    Ok(Some(EmitArgs {
        layout: layout.ok_or("missing required option --layout FILE (the sensor as built)")?,
        format: format.ok_or("missing required option --format motioncal|uni|csv")?,
        profile,
        rate: rate.unwrap_or(100.0),
        count: count.ok_or("missing required option --count N")?,
        noise: noise.unwrap_or(0.0),
        motion: motion.unwrap_or(Motion::Tumble),
        seed: seed.unwrap_or(1),
        reference: flags.finish_with_dip()?,
    }))
}

/// A number in `[lo, hi]` for `flag`.
fn number(parser: &mut lexopt::Parser, flag: &str, lo: f64, hi: f64) -> Result<f64, String> {
    let value = text(parser)?;
    value
        .trim()
        .parse::<f64>()
        .ok()
        .filter(|v| (lo..=hi).contains(v))
        .ok_or_else(|| {
            format!(
                "{flag}: `{}` is not a number from {lo} to {hi}",
                crate::angles::short(&value)
            )
        })
}

/// `still:α,θ,φ` or `tumble`.
fn motion_of(value: &str) -> Result<Motion, String> {
    if value == "tumble" {
        return Ok(Motion::Tumble);
    }
    let bad = || {
        format!(
            "--motion: `{}` is not still:ALPHA,THETA,PHI (degrees, theta 0 to 180) or tumble",
            crate::angles::short(value)
        )
    };
    let angles: Vec<f64> = value
        .strip_prefix("still:")
        .ok_or_else(bad)?
        .split(',')
        .map(|a| {
            a.trim()
                .parse::<f64>()
                .ok()
                .filter(|a| a.is_finite() && a.abs() <= 1e6)
        })
        .collect::<Option<_>>()
        .ok_or_else(bad)?;
    match angles[..] {
        [a, t, p] if (0.0..=180.0).contains(&t) => {
            Ok(Motion::Still(Orientation::from_degrees(a, t, p)))
        }
        _ => Err(bad()),
    }
}

/// Writes the board's lines to `output`, paced at the rate (flushed line by line) unless it
/// is 0.
///
/// # Errors
/// [`Fatal::Usage`] for a bad layout, profile or place; [`Fatal::Io`] when writing fails.
pub fn emit<W: Write>(args: &EmitArgs, output: W) -> Result<(), Fatal> {
    let layout = layout_file::read(&args.layout).map_err(Fatal::Usage)?;
    let format = format(&args.format, args.profile.as_deref())?;
    let reference = match &args.reference {
        Some(r) => profiled::reference(r)?,
        None => Reference {
            gravity: STANDARD_GRAVITY,
            field: 50_000.0,
            dip: 70.0,
        },
    };
    let board = Board {
        layout,
        reference,
        noise: args.noise,
        motion: args.motion,
        rate_hz: if args.rate > 0.0 { args.rate } else { 100.0 },
        seed: args.seed,
    };
    let mut out = io::BufWriter::new(output);
    let write_failed = |e: &io::Error| Fatal::io("writing the lines", e);
    if let Some(header) = Board::header(&format) {
        writeln!(out, "{header}").map_err(|e| write_failed(&e))?;
    }
    let start = Instant::now();
    for i in 0..args.count {
        if args.rate > 0.0 {
            #[allow(clippy::cast_precision_loss)]
            let due = Duration::try_from_secs_f64(i as f64 / args.rate)
                .ok()
                .and_then(|after| start.checked_add(after));
            if let Some(wait) = due.and_then(|due| due.checked_duration_since(Instant::now())) {
                out.flush().map_err(|e| write_failed(&e))?;
                std::thread::sleep(wait);
            }
        }
        writeln!(out, "{}", board.line(&format, i)).map_err(|e| write_failed(&e))?;
    }
    out.flush().map_err(|e| write_failed(&e))
}
