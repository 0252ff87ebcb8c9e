//! The `ringlab` program: the subcommand list, argument parsing and how errors are shown.

use crate::commands;
use crate::error::{to_report, CliError};
use crate::flags::{FlagError, ValueProblem};
use clap::error::{ContextKind, ContextValue, ErrorKind};
use clap::{Parser, Subcommand};

/// Piston ring-pack simulator for high-performance engines and the running-in of new rings.
///
/// Every study reads an engine description (a built-in preset or a TOML file), writes CSV
/// tables, JSON summaries and SVG plots into an output folder, and with --json prints its
/// summary on stdout. Quantities in files and flags accept units ("95 mm", "1.013 bar").
#[derive(Debug, Parser)]
#[command(name = "ringlab", version, propagate_version = true)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// The main job: simulate the running-in schedule on the engine (default: ktm520)
    Run(commands::run::RunArgs),
    /// Fit configuration coefficients to a dynamometer log, with standard errors and a hold-out prediction
    Calibrate(crate::calibrate::CalibrateArgs),
    /// Uncertainty bands of the running-in schedule: uncertain keys sampled by Latin hypercube, per-step 5/50/95 % percentiles
    Uncertain(crate::uncertain::UncertainArgs),
    /// One engine cycle at one operating point: kinematics, cylinder gas, forces
    Cycle(commands::cycle::CycleArgs),
    /// One compression ring in the (distorted) bore: mechanics, hot gap, conformability, light gaps
    Conform(commands::conform::ConformArgs),
    /// Ring cross-section stresses over contact-chamfer lengths and engine speeds (FE)
    Chamfer(commands::chamfer::ChamferArgs),
    /// Ring rotation over the first cycles at one operating point, and the ring-height sweep
    Rotation(commands::rotation::RotationArgs),
    /// One ring-liner conjunction: film, pressure, asperity contact and friction
    Film(commands::film::FilmArgs),
    /// Designs of experiments, parallel resumable studies, response surfaces, desirability
    #[command(subcommand)]
    Doe(crate::doe::DoeCommand),
    /// Surface roughness of measured profiles (ISO 16610-21 filter, ISO 21920/13565 parameters)
    Rough(commands::rough::RoughArgs),
    /// Gauge R&R of a crossed measurement study (ANOVA or average-and-range)
    Grr(commands::grr::GrrArgs),
    /// Per-step statistics of a dynamometer log
    Dyno(commands::dyno::DynoArgs),
    /// Ring rotation angle from a scratch arc measured on the ring flank
    Scratch(commands::scratch::ScratchArgs),
    /// Overlay finished `ringlab run` folders: plots, differences from the first, comparison.csv, report
    Compare(commands::compare::CompareArgs),
    /// Build a self-contained report.html from any output folder
    Report(commands::report::ReportArgs),
    /// List built-in presets or print one as a commented TOML file
    #[command(subcommand)]
    Preset(commands::preset::PresetCommand),
}

/// Run one parsed command.
pub fn dispatch(command: &Command) -> Result<(), CliError> {
    match command {
        Command::Run(a) => commands::run::run(a),
        Command::Calibrate(a) => crate::calibrate::run(a),
        Command::Uncertain(a) => crate::uncertain::run(a),
        Command::Cycle(a) => commands::cycle::run(a),
        Command::Conform(a) => commands::conform::run(a),
        Command::Chamfer(a) => commands::chamfer::run(a),
        Command::Rotation(a) => commands::rotation::run(a),
        Command::Film(a) => commands::film::run(a),
        Command::Doe(c) => commands::doe::run(c),
        Command::Rough(a) => commands::rough::run(a),
        Command::Grr(a) => commands::grr::run(a),
        Command::Dyno(a) => commands::dyno::run(a),
        Command::Scratch(a) => commands::scratch::run(a),
        Command::Compare(a) => commands::compare::run(a),
        Command::Report(a) => commands::report::run(a),
        Command::Preset(c) => commands::preset::run(c),
    }
}

/// Parse `args` (the first is the program name) as the ringlab command line.
pub fn parse<I, T>(args: I) -> Result<Cli, clap::Error>
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    Cli::try_parse_from(args)
}

/// A value a flag's parser refused, in the house style `FLAG = VALUE: PROBLEM`; `None` for
/// every other clap error (usage, help, version), which clap prints itself.
pub fn flag_error(e: &clap::Error) -> Option<FlagError> {
    if e.kind() != ErrorKind::ValueValidation {
        return None;
    }
    let problem = std::error::Error::source(e)?.downcast_ref::<ValueProblem>()?;
    let flag = match e.get(ContextKind::InvalidArg)? {
        // "--rpm <N>": the flag without its value name
        ContextValue::String(s) => s.split_whitespace().next().unwrap_or(s).to_string(),
        _ => return None,
    };
    Some(FlagError::from_problem(&flag, problem))
}

/// The program: parse, run, report. Exit status 0 on success (also when the reader of stdout
/// closed the pipe early), 1 when a command fails, 2 on a command line that cannot be used.
pub fn main() -> std::process::ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            if let Some(fe) = flag_error(&e) {
                crate::errln!("error: {fe}\n\nFor more information, try '--help'.");
                return std::process::ExitCode::from(2);
            }
            e.exit()
        }
    };
    match dispatch(&cli.command) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(CliError::Stdout(crate::stdout::StdoutError::Closed)) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            crate::errln!("{:?}", to_report(e));
            std::process::ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn value_errors_are_shown_in_the_house_style() {
        let e = parse(["ringlab", "cycle", "--rpm", "7000 furlong"]).unwrap_err();
        let fe = flag_error(&e).expect("a flag error");
        assert_eq!(fe.flag, "--rpm");
        assert_eq!(fe.value, "7000 furlong");
        assert!(fe.to_string().starts_with("--rpm = 7000 furlong: unknown unit `furlong`"), "{fe}");
        // negative numbers are values, not flags
        let cli = parse(["ringlab", "cycle", "--rpm", "-1"]).unwrap();
        match cli.command {
            Command::Cycle(a) => assert_eq!(a.rpm, Some(-1.0)),
            other => panic!("{other:?}"),
        }
        assert!(flag_error(&parse(["ringlab", "cycle", "--nope"]).unwrap_err()).is_none());
    }
}
