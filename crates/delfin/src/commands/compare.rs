//! `delfin compare taylor-green`: an alias of `delfin sweep taylor-green --vary scheme=…`
//! with the vortex's parameters as options of their own (`--nx 50` for `--set nx=50`, the
//! schemes as `--schemes`), each scheme's run in `OUT/<scheme>/`. The options are read and
//! checked as `taylor-green` reads them (an error names the option) before the sweep plans
//! its runs; the sweep's table is written as any sweep's, and the alias adds the comparison's
//! figures and summaries, read back from the runs' directories
//! (`delfin_cases::studies::compare`). A scheme that goes unstable is a result of the
//! comparison (listed `unstable`); a run that fails otherwise fails the command.

use super::sweep::launch;
use super::taylor_green_input;
use crate::args::{CompareArgs, GuardArgs, SweepArgs};
use crate::checks;
use crate::failure::Failure;
use delfin_cases::case::located;
use delfin_cases::studies::compare::{write_comparison, SchemeSummary};
use delfin_cases::studies::sweep;
use delfin_cases::taylor_green::TaylorGreen;
use delfin_core::schemes::SchemeKind;

/// Runs the comparison of `a` and prints one line per scheme.
pub fn run(a: &CompareArgs, quiet: bool) -> Result<(), Failure> {
    let input = taylor_green_input(&a.case, Vec::new());
    let case: TaylorGreen = input.typed().map_err(Failure::input)?;
    case.validate()
        .map_err(|e| Failure::input(located(&input, e)))?;
    let schemes = checks::schemes(a.schemes.as_deref(), &SchemeKind::ALL)?;
    for (k, s) in schemes.iter().enumerate() {
        if schemes[..k].contains(s) {
            return Err(Failure::Input(format!(
                "invalid --schemes: {} is given twice (allowed: each scheme once)",
                s.name()
            )));
        }
    }
    let threads = checks::threads(a.case.threads)?;
    let names: Vec<&str> = schemes.iter().map(|s| s.name()).collect();
    let c = &a.case;
    let sets = [
        format!("nx={}", c.nx),
        format!("perturb={:?}", c.flow.perturb),
        format!("re={:?}", c.flow.re),
        format!("tf={:?}", c.flow.tf),
        format!("output_interval={:?}", c.output_interval),
    ];
    let args = SweepArgs {
        case: "taylor-green".into(),
        vary: vec![format!("scheme={}", names.join(","))],
        sets: sets.to_vec(),
        jobs: 1,
        threads: Some(threads),
        out: Some(a.out.clone()),
        snapshots: false,
        checkpoint_every: None,
        // the comparison's own limits, as before it was a sweep: the default guards
        guards: GuardArgs::default(),
    };
    // each scheme's run in a directory named after the scheme alone
    let by_scheme = |combo: &[(String, String)]| combo[0].1.clone();
    let mut done = launch(&args, "compare", &by_scheme, quiet)?;
    sweep::write_sweep(
        &done.case,
        &done.varies,
        &done.runs,
        done.quantities,
        &mut done.study,
    )
    .map_err(Failure::from_case_keys)?;
    let mut results = Vec::new();
    let mut failed = Vec::new();
    for r in &done.runs {
        match SchemeSummary::read(&r.dir) {
            Ok(s) if r.exit_code == Some(0) || s.run.record["status"] == "unstable" => {
                results.push(s)
            }
            _ => failed.push(r.combo[0].1.clone()),
        }
    }
    write_comparison(&case, &results, &mut done.study).map_err(Failure::from_case_keys)?;
    let out = done.study.path().to_path_buf();
    let status = if failed.is_empty() {
        "completed"
    } else {
        "failed"
    };
    done.study.finish(status).map_err(Failure::from_case_keys)?;
    if !quiet {
        for r in &results {
            let status = r.run.failure.as_deref().unwrap_or("completed");
            println!(
                "{:>11}: L1 {:.3e}  L∞ {:.3e}  p L1 {:.3e}/{:.3e}  {:6.2} s  {}",
                r.run.scheme,
                r.last.l1,
                r.last.linf,
                r.last.p_l1,
                r.last.p_l1_global,
                r.run.wall_seconds,
                status
            );
        }
        println!("figures and summary in {}", out.display());
    }
    if !failed.is_empty() {
        return Err(Failure::Run(format!(
            "the runs of {} failed (their errors are in {}/<scheme>/run.json and stderr.txt); the figures show the other schemes",
            failed.join(", "),
            out.display()
        )));
    }
    Ok(())
}
