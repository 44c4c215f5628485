//! `delfin`: the command-line front end. Parses flags into typed case parameters, validates
//! them, and hands them to `delfin-cases`. With no arguments it runs the main job, a coarse
//! free swimmer into `out/swimmer` (`args::MAIN_JOB`).

mod args;
mod checks;
mod commands;
mod failure;
mod progress;
mod signals;

use args::{Cli, Command, CompareCase};
use failure::Failure;
use std::process::ExitCode;

/// Runs `command`.
fn dispatch(command: Command, quiet: bool) -> Result<(), Failure> {
    match command {
        Command::TaylorGreen(a) => commands::taylor_green::run(&a, quiet),
        Command::Compare {
            case: CompareCase::TaylorGreen(a),
        } => commands::compare::run(&a, quiet),
        Command::Bench(b) => commands::bench::run(&b, quiet),
        Command::Validate { case } => commands::validate::run(&case, quiet),
        Command::Schemes => {
            commands::schemes::run();
            Ok(())
        }
        Command::Run(a) => commands::run::run(&a, quiet),
        Command::Check {
            file,
            sets,
            allow_large,
        } => commands::check::run(&file, &sets, allow_large),
        Command::Presets => {
            commands::presets::run();
            Ok(())
        }
        Command::Sweep(a) => commands::sweep::run(&a, quiet),
        Command::Resume { dir, threads, sets } => {
            commands::resume::run(&dir, threads, &sets, quiet)
        }
        Command::Redraw { dir, out } => commands::redraw::run(&dir, out.as_deref(), quiet),
    }
}

/// The command line, with the registered cases listed under `run`, `validate` and `presets`.
fn command() -> clap::Command {
    use clap::CommandFactory;
    let cases: Vec<String> = delfin_cases::registry::CASES
        .iter()
        .map(|e| format!("  {:<14} {}", e.name, e.description))
        .collect();
    let list = format!("Cases:\n{}", cases.join("\n"));
    Cli::command()
        .mut_subcommand("run", |c| c.after_help(list.clone()))
        .mut_subcommand("validate", |c| c.after_help(list.clone()))
        .mut_subcommand("sweep", |c| c.after_help(list.clone()))
}

fn main() -> ExitCode {
    use clap::FromArgMatches;
    let parsed = command()
        .try_get_matches()
        .and_then(|m| Cli::from_arg_matches(&m));
    let cli = match parsed {
        Ok(cli) => cli,
        Err(e) => {
            let failure = failure::from_clap(e);
            eprintln!("error: {}", failure.message());
            return failure.exit_code();
        }
    };
    let quiet = cli.quiet;
    // the pair loops' vector path: DELFIN_LANES, checked before anything runs
    if let Err(e) = delfin_core::wide::Path::from_environment() {
        let failure = Failure::input(e);
        eprintln!("error: {}", failure.message());
        return failure.exit_code();
    }
    match dispatch(cli.command_or_default(), quiet) {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => {
            eprintln!("error: {}", one_line(failure.message()));
            failure.exit_code()
        }
    }
}

/// A message on one line (line breaks become spaces) of at most 2000 characters.
fn one_line(message: &str) -> String {
    let line = message.split_whitespace().collect::<Vec<_>>().join(" ");
    match line.char_indices().nth(2000) {
        Some((at, _)) => format!("{}…", &line[..at]),
        None => line,
    }
}
