//! The commands for cases with walls: `run`, `check`, `presets`, `resume`, and
//! `validate <case>`.

use crate::progress::Bar;
use crate::{threads, Failure, RunArgs};
use clap::Args;
use delfin_cases::case_file::CaseInput;
use delfin_cases::walls::driver::DriverOptions;
use delfin_cases::walls::presets::{names, Preset, PRESETS};
use delfin_cases::CaseError;
use std::path::{Path, PathBuf};

/// Options of `validate <case>`.
#[derive(Args, Debug)]
pub struct ValidateArgs {
    /// Override a parameter: key=value (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    sets: Vec<String>,
    /// Comma-separated resolutions (particles across the reference length; default per case).
    #[arg(long, value_delimiter = ',')]
    nx: Option<Vec<usize>>,
    /// Output directory (default: out/validate-<case>).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Worker threads (default: all cores).
    #[arg(long, allow_negative_numbers = true)]
    threads: Option<usize>,
}

fn input_error(e: impl std::fmt::Display) -> Failure {
    Failure::Input(e.to_string())
}

/// Reads a preset name or a case file, applies the sets, and validates.
fn resolve(case: &str, sets: &[String]) -> Result<Preset, Failure> {
    let mut input = if case.ends_with(".toml") || Path::new(case).is_file() {
        CaseInput::from_file(Path::new(case), &names()).map_err(input_error)?
    } else if names().contains(&case) {
        CaseInput::from_preset(case)
    } else {
        return Err(Failure::Input(format!(
            "unknown case `{case}` (allowed: {}, or a case file ending in .toml)",
            names().join(", ")
        )));
    };
    input.apply_sets(sets).map_err(input_error)?;
    Preset::from_input(&input).map_err(input_error)
}

pub fn run(args: &RunArgs, quiet: bool) -> Result<(), Failure> {
    let preset = resolve(&args.case, &args.sets)?;
    if let Some(c) = args.checkpoint_every {
        if !(c.is_finite() && c > 0.0) {
            return Err(Failure::Input(format!(
                "invalid --checkpoint-every = {c}: allowed a time > 0"
            )));
        }
    }
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(preset.name()));
    let options = DriverOptions {
        out,
        threads: threads(args.threads)?,
        snapshots: !args.no_snapshots,
        checkpoint_every: args.checkpoint_every,
        stop_at: None,
    };
    execute(&preset, &options, false, quiet)
}

fn execute(
    preset: &Preset,
    options: &DriverOptions,
    resume: bool,
    quiet: bool,
) -> Result<(), Failure> {
    let mut bar = Bar::new(quiet);
    let finished = preset.run(options, resume, &mut bar).map_err(|e| match e {
        CaseError::Parameter(p) => Failure::Input(format!(
            "invalid {} = {}: allowed {}",
            p.field, p.value, p.allowed
        )),
        CaseError::Output { .. } => Failure::Input(format!("--out: {e}")),
        other => Failure::Run(other.to_string()),
    })?;
    if let Some(f) = finished.failure {
        return Err(Failure::Run(f));
    }
    if !quiet {
        println!(
            "{}: t = {:.6} after {} steps, {} particles + {} ghosts; output in {}",
            preset.name(),
            finished.sim.time(),
            finished.sim.steps(),
            finished.sim.fluid.len(),
            finished.sim.boundary.ghosts.len(),
            options.out.display()
        );
    }
    Ok(())
}

pub fn check(file: &Path, sets: &[String]) -> Result<(), Failure> {
    let preset = resolve(&file.to_string_lossy(), sets)?;
    let setup = preset.setup().map_err(input_error)?;
    println!(
        "{}: ok ({} case, {} particles, {} ghosts, scheme {})",
        file.display(),
        preset.name(),
        setup.fluid.len(),
        setup.boundary.ghosts.len(),
        setup.parameters.kind.name()
    );
    Ok(())
}

pub fn presets() {
    for (name, description) in PRESETS {
        println!("{name:<12} {description}");
    }
}

pub fn resume(dir: &Path, threads: usize, quiet: bool) -> Result<(), Failure> {
    let path = dir.join(delfin_cases::checkpoint::FILE);
    if !path.is_file() {
        return Err(Failure::Input(format!(
            "{}: no checkpoint to resume from (run with --checkpoint-every T)",
            path.display()
        )));
    }
    let (text, checkpoint_every, snapshots) =
        delfin_cases::checkpoint::run_settings(&path).map_err(|e| Failure::Run(e.to_string()))?;
    let input =
        CaseInput::from_text(&dir.join("case.toml"), &text, &names()).map_err(input_error)?;
    let preset = Preset::from_input(&input).map_err(input_error)?;
    let options = DriverOptions {
        out: dir.to_path_buf(),
        threads,
        snapshots,
        checkpoint_every,
        stop_at: None,
    };
    execute(&preset, &options, true, quiet)
}

pub fn validate(case: &str, args: &ValidateArgs, quiet: bool) -> Result<(), Failure> {
    let preset = resolve(case, &args.sets)?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from(format!("out/validate-{case}")));
    let threads = threads(args.threads)?;
    let mut bar = Bar::new(quiet);
    let report = delfin_cases::walls::validation::validate(
        &preset,
        args.nx.as_deref(),
        &out,
        threads,
        &mut bar,
    )
    .map_err(|e| match e {
        CaseError::Parameter(p) => Failure::Input(format!(
            "invalid {} = {}: allowed {}",
            p.field, p.value, p.allowed
        )),
        CaseError::Output { .. } => Failure::Input(format!("--out: {e}")),
        other => Failure::Run(other.to_string()),
    })?;
    if !quiet {
        println!("{report}");
    }
    Ok(())
}
