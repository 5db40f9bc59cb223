//! The command line: `fluxgate [--help|--version] COMMAND [OPTIONS]`.

use std::ffi::OsString;
use std::path::PathBuf;

use fluxgate_model::Method;
use lexopt::prelude::*;

use crate::help;
use crate::review_args::{self, BudgetArgs, HousingArgs, SweepArgs};

/// What the command line asks for.
#[derive(Debug, PartialEq)]
pub enum Command {
    /// Print this text on stdout and exit 0.
    Help(&'static str),
    /// Print the version and exit 0.
    Version,
    /// `fluxgate simulate --layout FILE`.
    Simulate {
        /// The layout file.
        layout: PathBuf,
        /// `--profile P`: write the readings as a tool does.
        profile: Option<String>,
        /// The reference magnitudes readings in units are multiplied by.
        reference: Option<crate::profiled::ReferenceArgs>,
        /// Reading noise, if any.
        noise: Option<crate::simulate::Noise>,
    },
    /// `fluxgate solve --layout FILE --method METHOD [--declination D]`.
    Solve {
        /// The layout file.
        layout: PathBuf,
        /// The recovery method.
        method: Method,
        /// The declination, degrees east: adds the `alpha_true` column.
        declination: Option<f64>,
        /// `--profile P`: a built-in profile's name or a profile file.
        profile: Option<String>,
        /// The reference magnitudes readings in units are divided by.
        reference: Option<crate::profiled::ReferenceArgs>,
        /// `--format motioncal|uni|csv`: a live board's lines instead of a CSV file.
        format: Option<String>,
    },
    /// `fluxgate sweep …`.
    Sweep(SweepArgs),
    /// `fluxgate budget …`.
    Budget(BudgetArgs),
    /// `fluxgate housing …`.
    Housing(HousingArgs),
    /// `fluxgate field`: places on stdin, the geomagnetic field on stdout.
    Field,
    /// `fluxgate calibrate …`.
    Calibrate(crate::calibrate::CalibrateArgs),
    /// `fluxgate stations …`.
    Stations(crate::stations::StationsArgs),
    /// `fluxgate qc …`.
    Qc(crate::qc::QcArgs),
    /// `fluxgate emit …`.
    Emit(crate::live::EmitArgs),
    /// `fluxgate report …`.
    Report(crate::report::ReportArgs),
}

/// Which subcommand, once its name has been read.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Sub {
    Simulate,
    Solve,
    Sweep,
    Budget,
    Housing,
    Field,
    Calibrate,
    Stations,
    Qc,
    Emit,
    Report,
}

impl Sub {
    fn from_name(name: &str) -> Option<Self> {
        match name {
            "simulate" => Some(Self::Simulate),
            "solve" => Some(Self::Solve),
            "sweep" => Some(Self::Sweep),
            "budget" => Some(Self::Budget),
            "housing" => Some(Self::Housing),
            "field" => Some(Self::Field),
            "calibrate" => Some(Self::Calibrate),
            "stations" => Some(Self::Stations),
            "qc" => Some(Self::Qc),
            "emit" => Some(Self::Emit),
            "report" => Some(Self::Report),
            _ => None,
        }
    }

    const fn help(self) -> &'static str {
        match self {
            Self::Simulate => help::SIMULATE,
            Self::Solve => help::SOLVE,
            Self::Sweep => help::SWEEP,
            Self::Budget => help::BUDGET,
            Self::Housing => help::HOUSING,
            Self::Field => help::FIELD,
            Self::Calibrate => help::CALIBRATE,
            Self::Stations => help::STATIONS,
            Self::Qc => help::QC,
            Self::Emit => help::EMIT,
            Self::Report => help::REPORT,
        }
    }
}

/// Parses the arguments after the program name.
///
/// # Errors
/// A message for stderr (exit status 2): unknown command or option, a missing or repeated
/// value, an unknown method.
pub fn parse(args: impl IntoIterator<Item = OsString>) -> Result<Command, String> {
    let args: Vec<OsString> = args.into_iter().collect();
    let command = std::iter::once("fluxgate".to_owned())
        .chain(args.iter().map(|a| quoted(&a.to_string_lossy())))
        .collect::<Vec<_>>()
        .join(" ");
    let mut parser = lexopt::Parser::from_args(args);
    let sub = match parser.next().map_err(|e| e.to_string())? {
        None => return Err("no command given".into()),
        Some(Short('h') | Long("help")) => return Ok(Command::Help(help::TOP)),
        Some(Short('V') | Long("version")) => return Ok(Command::Version),
        Some(Value(name)) => {
            let name = name.string().map_err(|e| e.to_string())?;
            if name == "help" {
                return help_for(&mut parser);
            }
            Sub::from_name(&name).ok_or_else(|| {
                format!(
                    "unknown command `{}` (expected `simulate`, `solve`, `sweep`, `budget`, \
                     `housing`, `field`, `calibrate`, `stations`, `qc`, `emit`, `report` or `help`)",
                    crate::angles::short(&name)
                )
            })?
        }
        Some(arg) => return Err(arg.unexpected().to_string()),
    };
    let help = Command::Help(sub.help());
    match sub {
        Sub::Sweep => Ok(review_args::sweep(&mut parser)?.map_or(help, Command::Sweep)),
        Sub::Budget => Ok(review_args::budget(&mut parser)?.map_or(help, Command::Budget)),
        Sub::Housing => Ok(review_args::housing(&mut parser)?.map_or(help, Command::Housing)),
        Sub::Field => match parser.next().map_err(|e| e.to_string())? {
            None => Ok(Command::Field),
            Some(Short('h') | Long("help")) => Ok(help),
            Some(arg) => Err(format!(
                "{} (`fluxgate field` takes no options: places come on stdin)",
                arg.unexpected()
            )),
        },
        Sub::Calibrate => {
            Ok(crate::calibrate::parse(&mut parser)?.map_or(help, Command::Calibrate))
        }
        Sub::Stations => Ok(crate::stations::parse(&mut parser)?.map_or(help, Command::Stations)),
        Sub::Qc => Ok(crate::qc::parse(&mut parser)?.map_or(help, Command::Qc)),
        Sub::Emit => Ok(crate::live::parse_emit(&mut parser)?.map_or(help, Command::Emit)),
        Sub::Report => {
            Ok(crate::report::parse(&mut parser, command)?.map_or(help, Command::Report))
        }
        Sub::Simulate | Sub::Solve => simulate_or_solve(sub, &mut parser),
    }
}

/// `fluxgate simulate` and `fluxgate solve`'s options.
fn simulate_or_solve(sub: Sub, parser: &mut lexopt::Parser) -> Result<Command, String> {
    let mut layout: Option<PathBuf> = None;
    let mut method: Option<Method> = None;
    let mut declination: Option<f64> = None;
    let mut profile: Option<String> = None;
    let mut format: Option<String> = None;
    let mut flags = crate::profiled::ReferenceFlags::default();
    let mut noise = crate::simulate::NoiseFlags::default();
    while let Some(arg) = parser.next().map_err(|e| e.to_string())? {
        match arg {
            Short('h') | Long("help") => return Ok(Command::Help(sub.help())),
            Long("format") if sub == Sub::Solve => {
                let value = parser.value().map_err(|e| e.to_string())?;
                let name = value.string().map_err(|e| e.to_string())?;
                set_once(&mut format, "--format", name)?;
            }
            Long("profile") => {
                let value = parser.value().map_err(|e| e.to_string())?;
                let name = value.string().map_err(|e| e.to_string())?;
                set_once(&mut profile, "--profile", name)?;
            }
            // The dip comes from each row (simulate) or does not matter (solve): not a flag.
            Long(flag)
                if flag != "dip" && crate::profiled::ReferenceFlags::FLAGS.contains(&flag) =>
            {
                let flag = flag.to_owned();
                flags.take(&flag, parser)?;
            }
            Long("layout") => review_args::path(parser, "--layout", &mut layout)?,
            Long(flag @ ("noise-g" | "noise-m" | "seed")) if sub == Sub::Simulate => {
                let flag = flag.to_owned();
                noise.take(&flag, parser)?;
            }
            Long("method") if sub == Sub::Solve => {
                let value = parser.value().map_err(|e| e.to_string())?;
                let name = value.string().map_err(|e| e.to_string())?;
                let parsed = name
                    .parse::<Method>()
                    .map_err(|e| format!("`{}`: {e}", crate::angles::short(&name)))?;
                set_once(&mut method, "--method", parsed)?;
            }
            Long("declination") if sub == Sub::Solve => {
                let value = parser.value().map_err(|e| e.to_string())?;
                let text = value.string().map_err(|e| e.to_string())?;
                let d = text
                    .trim()
                    .parse::<f64>()
                    .ok()
                    .filter(|d| (-180.0..=180.0).contains(d))
                    .ok_or_else(|| {
                        format!(
                            "--declination: `{}` is not a number of degrees from -180 to 180",
                            crate::angles::short(&text)
                        )
                    })?;
                set_once(&mut declination, "--declination", d)?;
            }
            _ => return Err(arg.unexpected().to_string()),
        }
    }

    let layout = layout.ok_or("missing required option --layout FILE")?;
    Ok(match sub {
        Sub::Solve => Command::Solve {
            layout,
            method: method.ok_or(
                "missing required option --method METHOD (exact, paper, nominal or orthogonal)",
            )?,
            declination,
            reference: flags.finish(false)?,
            profile,
            format,
        },
        _ => Command::Simulate {
            layout,
            reference: flags.finish(false)?,
            profile,
            noise: noise.finish()?,
        },
    })
}

/// An argument as a shell would need it: as it is when plain, else in single quotes.
fn quoted(arg: &str) -> String {
    let plain = !arg.is_empty()
        && arg
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_=.,:/+@%".contains(c));
    if plain {
        arg.to_owned()
    } else {
        format!("'{}'", arg.replace('\'', "'\\''"))
    }
}

/// `fluxgate help [COMMAND]`.
fn help_for(parser: &mut lexopt::Parser) -> Result<Command, String> {
    match parser.next().map_err(|e| e.to_string())? {
        None => Ok(Command::Help(help::TOP)),
        Some(Value(name)) => {
            let name = name.string().map_err(|e| e.to_string())?;
            let sub = Sub::from_name(&name).ok_or_else(|| {
                format!(
                    "no help for `{}`: the commands are `simulate`, `solve`, `sweep`, \
                     `budget`, `housing`, `field`, `calibrate`, `stations`, `qc`, `emit` and `report`",
                    crate::angles::short(&name)
                )
            })?;
            Ok(Command::Help(sub.help()))
        }
        Some(arg) => Err(arg.unexpected().to_string()),
    }
}

fn set_once<T>(slot: &mut Option<T>, flag: &str, value: T) -> Result<(), String> {
    if slot.replace(value).is_some() {
        Err(format!("{flag} given more than once"))
    } else {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse_str(args: &[&str]) -> Result<Command, String> {
        parse(args.iter().map(OsString::from))
    }

    #[test]
    fn both_spellings_of_a_value() {
        let expected = Command::Solve {
            layout: "l.json".into(),
            method: Method::Paper,
            declination: None,
            profile: None,
            reference: None,
            format: None,
        };
        assert_eq!(
            parse_str(&["solve", "--layout", "l.json", "--method", "paper"]),
            Ok(expected)
        );
        let expected = Command::Solve {
            layout: "l.json".into(),
            method: Method::Paper,
            declination: None,
            profile: None,
            reference: None,
            format: None,
        };
        assert_eq!(
            parse_str(&["solve", "--method=paper", "--layout=l.json"]),
            Ok(expected)
        );
    }

    #[test]
    fn errors_name_the_problem() {
        let err = |args: &[&str]| parse_str(args).unwrap_err();
        assert!(err(&[]).contains("no command"));
        assert!(err(&["frobnicate"]).contains("unknown command `frobnicate`"));
        assert!(err(&["solve", "--layout", "x"]).contains("--method"));
        assert!(err(&["simulate"]).contains("--layout"));
        assert!(err(&["simulate", "--layout"]).contains("--layout"));
        assert!(err(&["simulate", "--method", "exact", "--layout", "x"]).contains("--method"));
        assert!(err(&["solve", "--layout", "x", "--method", "best"]).contains("`best`"));
        assert!(err(&["simulate", "--layout", "a", "--layout", "b"]).contains("more than once"));
        assert!(err(&["simulate", "--layout", "a", "extra"]).contains("extra"));
    }

    #[test]
    fn help_everywhere() {
        for args in [
            &["--help"][..],
            &["-h"],
            &["help"],
            &["help", "solve"],
            &["solve", "--help"],
            &["simulate", "-h"],
            &["solve", "--layout", "x", "--help"],
        ] {
            assert!(matches!(parse_str(args), Ok(Command::Help(_))), "{args:?}");
        }
        assert_eq!(parse_str(&["--version"]), Ok(Command::Version));
    }
}
