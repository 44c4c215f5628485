//! `delfin compare taylor-green`: several schemes on the Taylor–Green vortex, with the
//! comparison figures and summary tables.

use super::taylor_green_input;
use crate::args::CompareArgs;
use crate::checks;
use crate::failure::Failure;
use crate::progress::Bar;
use delfin_cases::case::located;
use delfin_cases::studies::compare::compare_taylor_green;
use delfin_cases::taylor_green::TaylorGreen;
use delfin_core::schemes::SchemeKind;

/// Runs the comparison of `a` and prints one line per scheme.
pub fn run(a: &CompareArgs, quiet: bool) -> Result<(), Failure> {
    let input = taylor_green_input(&a.case, Vec::new());
    let case: TaylorGreen = input.typed().map_err(Failure::input)?;
    case.validate()
        .map_err(|e| Failure::input(located(&input, e)))?;
    let schemes = checks::schemes(a.schemes.as_deref(), &SchemeKind::ALL)?;
    let mut bar = Bar::new(quiet);
    let threads = checks::threads(a.case.threads)?;
    let results = compare_taylor_green(&case, &schemes, &a.out, threads, &mut bar)?;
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
        println!("figures and summary in {}", a.out.display());
    }
    Ok(())
}
