//! `delfin bench`: particle-steps per second and nanoseconds per neighbour pair, per scheme,
//! resolution and thread count, on the Taylor–Green vortex or on any case (`--case`).

use super::resolve_case;
use crate::args::BenchArgs;
use crate::checks;
use crate::failure::Failure;
use delfin_cases::case::file::CaseInput;
use delfin_cases::case::guard::{check_size, Limits};
use delfin_cases::driver::checkpoint;
use delfin_cases::registry::names;
use delfin_cases::studies::bench::{run_bench, BenchConfig};
use delfin_cases::Case;
use delfin_core::schemes::SchemeKind;
use std::path::{Path, PathBuf};

/// The schemes measured when `--schemes` is not given.
const DEFAULT_SCHEMES: [SchemeKind; 4] = [
    SchemeKind::DeltaPlus,
    SchemeKind::Wcsph,
    SchemeKind::Tvf,
    SchemeKind::Edac,
];

/// The resolutions measured when `--nx` is not given (without `--case`).
const DEFAULT_NX: [usize; 2] = [100, 200];

/// Checks every option (and that the results can be written) before measuring.
pub fn run(b: &BenchArgs, quiet: bool) -> Result<(), Failure> {
    let schemes = checks::schemes(b.schemes.as_deref(), &DEFAULT_SCHEMES)?;
    let nx = b.nx.clone().unwrap_or_else(|| DEFAULT_NX.to_vec());
    checks::nx_list(&nx, true)?;
    checks::thread_counts(&b.threads)?;
    if !(b.work > 0.0 && b.work <= 1e12) {
        return Err(Failure::Input(format!(
            "invalid --work = {}: allowed a positive number up to 1e12 particle-steps",
            b.work
        )));
    }
    let (cases, start) = match &b.from {
        Some(dir) => {
            let (case, path) = checkpointed_case(dir)?;
            (vec![case], Some(path))
        }
        None => (requested_cases(b)?, None),
    };
    for case in &cases {
        check_size(case.as_ref(), Limits::default()).map_err(Failure::from)?;
    }
    checks::output_parent(&b.out)?;
    let config = BenchConfig {
        schemes,
        nx,
        cases,
        start,
        threads: b.threads.clone(),
        work: b.work,
        out: Some(b.out.clone()),
    };
    run_bench(&config, quiet).map(|_| ()).map_err(Failure::from)
}

/// The cases `--case` (with `--set` and `--nx`) names: one per resolution given.
fn requested_cases(b: &BenchArgs) -> Result<Vec<Box<dyn Case>>, Failure> {
    match &b.case {
        None => Ok(Vec::new()),
        Some(name) => match &b.nx {
            None => Ok(vec![resolve_case(name, &b.sets)?]),
            Some(list) => list
                .iter()
                .map(|n| {
                    let mut sets = b.sets.clone();
                    sets.push(format!("nx={n}"));
                    resolve_case(name, &sets)
                })
                .collect(),
        },
    }
}

/// The case a run directory's checkpoint was written with, and the checkpoint's path.
fn checkpointed_case(dir: &Path) -> Result<(Box<dyn Case>, PathBuf), Failure> {
    let path = dir.join(checkpoint::FILE);
    if !path.is_file() {
        return Err(Failure::Input(format!(
            "--from {}: no checkpoint in the directory (run with --checkpoint-every T)",
            dir.display()
        )));
    }
    let (text, _, _) = checkpoint::run_settings(&path)
        .map_err(|e| Failure::Input(format!("--from {}: {e}", dir.display())))?;
    let input =
        CaseInput::from_text(&dir.join("case.toml"), &text, &names()).map_err(Failure::input)?;
    let case = delfin_cases::registry::parse(&input).map_err(Failure::input)?;
    Ok((case, path))
}
