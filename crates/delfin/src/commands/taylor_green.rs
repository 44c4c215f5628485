//! `delfin taylor-green`: one scheme on the Taylor–Green vortex, into a run directory.

use super::taylor_green_case;
use crate::args::TaylorGreenArgs;
use crate::checks;
use crate::failure::Failure;
use crate::progress::Bar;
use delfin_cases::driver::DriverOptions;
use delfin_cases::studies::taylor_green_runs::run_taylor_green_with_limits;
use delfin_cases::taylor_green::TaylorGreen;

/// Runs the case of `args` and prints its final errors.
pub fn run(a: &TaylorGreenArgs, quiet: bool) -> Result<(), Failure> {
    let case = taylor_green_case(&a.case)?;
    let kind = checks::scheme(&a.scheme, "--scheme")?;
    let case = TaylorGreen {
        shift_factor: a
            .shift_factor
            .map(|f| checks::factor("--shift-factor", f))
            .transpose()?,
        cfl: a.cfl.map(|c| checks::factor("--cfl", c)).transpose()?,
        frozen_diffusion: a.frozen_diffusion,
        ..case.with_scheme(kind)
    };
    let options = DriverOptions {
        out: a.out.clone(),
        snapshots: !a.no_snapshots,
        threads: checks::threads(a.case.threads)?,
        checkpoint_every: None,
        stop_at: None,
    };
    let mut bar = Bar::new(quiet);
    let summary = run_taylor_green_with_limits(&case, &options, a.guards.limits(), &mut bar)?;
    if let Some(f) = summary.failure {
        return Err(Failure::Run(format!(
            "{f} (output so far is in {})",
            a.out.display()
        )));
    }
    if !quiet {
        let m = summary.metrics.last().copied().unwrap_or_default();
        println!(
            "{}: {} particles, {} steps, {:.2} s; at t = {:.3}: L1 = {:.3e}, L∞ = {:.3e}, p L1 = {:.3e} (local) {:.3e} (global) → {}",
            summary.scheme, summary.particles, summary.steps, summary.wall_seconds, m.t, m.l1, m.linf, m.p_l1,
            m.p_l1_global, a.out.display()
        );
    }
    Ok(())
}
