//! `delfin`: the command-line front end. Parses flags into typed case parameters, validates
//! them, and hands them to `delfin-cases`. With no arguments it runs the Taylor–Green
//! comparison at nx = 50 into `out/taylor-green`.

mod args;
mod checks;
mod commands;
mod failure;
mod progress;

use args::{Cli, Command, CompareCase};
use clap::Parser;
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
        Command::Check { file, sets } => commands::check::run(&file, &sets),
        Command::Presets => {
            commands::presets::run();
            Ok(())
        }
        Command::Resume { dir, threads } => commands::resume::run(&dir, threads, quiet),
    }
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(
                e.kind(),
                ErrorKind::DisplayHelp
                    | ErrorKind::DisplayVersion
                    | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
            ) {
                e.exit();
            }
            // one line: clap's first line names the option and the problem
            let text = e.to_string();
            eprintln!(
                "{}",
                text.lines().next().unwrap_or("error: invalid arguments")
            );
            return ExitCode::from(2);
        }
    };
    let quiet = cli.quiet;
    match dispatch(cli.command_or_default(), quiet) {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => {
            eprintln!("error: {}", failure.message());
            failure.exit_code()
        }
    }
}
