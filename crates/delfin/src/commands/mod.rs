//! One file per command, and what several of them share: the Taylor–Green case from its
//! options, and resolving and running a registered case.

pub mod bench;
pub mod check;
pub mod compare;
pub mod presets;
pub mod redraw;
pub mod resume;
pub mod run;
pub mod schemes;
pub mod sweep;
pub mod taylor_green;
pub mod validate;

use crate::args::CaseArgs;
use crate::failure::Failure;
use crate::progress::Bar;
use delfin_cases::case::file::CaseInput;
use delfin_cases::case::guard::Limits;
use delfin_cases::driver::DriverOptions;
use delfin_cases::driver::Finished;
use delfin_cases::registry::names;
use delfin_cases::Case;
use std::path::Path;

/// The Taylor–Green case of the aliases `taylor-green` and `compare taylor-green`: their
/// options as the case's keys (each error names the option), with `extra` options on top.
fn taylor_green_input(
    args: &CaseArgs,
    extra: Vec<(&'static str, &'static str, toml::Value)>,
) -> CaseInput {
    use toml::Value;
    let mut options = vec![
        ("--nx", "nx", Value::Integer(args.nx)),
        ("--perturb", "perturb", Value::Float(args.flow.perturb)),
        ("--re", "re", Value::Float(args.flow.re)),
        ("--tf", "tf", Value::Float(args.flow.tf)),
        (
            "--output-interval",
            "output_interval",
            Value::Float(args.output_interval),
        ),
    ];
    options.extend(extra);
    let mut input = CaseInput::from_preset("taylor-green");
    input.apply_options(&options);
    input
}

/// Reads a case name or a case file, applies the sets, and validates.
fn resolve_case(case: &str, sets: &[String]) -> Result<Box<dyn Case>, Failure> {
    let mut input = if case.ends_with(".toml") || Path::new(case).is_file() {
        CaseInput::from_file(Path::new(case), &names()).map_err(Failure::input)?
    } else if names().contains(&case) {
        CaseInput::from_preset(case)
    } else {
        return Err(Failure::Input(format!(
            "unknown case `{case}` (allowed: {}, or a case file ending in .toml)",
            names().join(", ")
        )));
    };
    input.apply_sets(sets).map_err(Failure::input)?;
    delfin_cases::registry::parse(&input).map_err(Failure::input)
}

/// How [`run_case`] begins a run.
enum Start<'a> {
    /// From the case's initial state.
    Fresh,
    /// From the checkpoint in the run directory.
    Resume,
    /// From the checkpoint, with the case changed from this one (the checkpoint's) in how
    /// long it runs.
    Extend(&'a dyn Case),
}

/// Runs (or continues) a case and hands back the finished run (a run that failed is a
/// [`Failure::Run`]).
fn run_case(
    case: &dyn Case,
    options: &DriverOptions,
    start: Start,
    limits: Limits,
    quiet: bool,
) -> Result<Finished, Failure> {
    use delfin_cases::driver::{extend_with_limits, run_with_limits};
    let mut bar = Bar::new(quiet);
    let finished = match start {
        Start::Fresh => run_with_limits(case, options, false, limits, &mut bar),
        Start::Resume => run_with_limits(case, options, true, limits, &mut bar),
        Start::Extend(saved) => extend_with_limits(case, saved, options, limits, &mut bar),
    }
    .map_err(Failure::from_case_keys)?;
    if let Some(f) = &finished.failure {
        return Err(Failure::Run(f.clone()));
    }
    Ok(finished)
}

/// Prints where the finished run of `case` ended (unless `quiet`).
fn report(case: &dyn Case, finished: &Finished, options: &DriverOptions, quiet: bool) {
    if !quiet {
        println!(
            "{}: t = {:.6} after {} steps, {} particles + {} ghosts; output in {}",
            case.name(),
            finished.sim.time(),
            finished.sim.steps(),
            finished.sim.fluid.len(),
            finished.sim.boundary.ghosts.len(),
            options.out.display()
        );
    }
}
