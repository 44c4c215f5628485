//! `delfin taylor-green`: an alias of `delfin run taylor-green`, with the vortex's parameters
//! as options of their own (`--nx 50` for `--set nx=50`). The options become the case's keys,
//! the case is read and checked as `run` reads it (an error names the option), and it runs
//! through the same driver into the same run directory; the alias adds only its last line,
//! the errors at the final time.

use super::{run_case, taylor_green_input, Start};
use crate::args::TaylorGreenArgs;
use crate::checks;
use crate::failure::Failure;
use delfin_cases::driver::DriverOptions;
use toml::Value;

/// Runs the case of `args` and prints its final errors.
pub fn run(a: &TaylorGreenArgs, quiet: bool) -> Result<(), Failure> {
    let mut extra = vec![("--scheme", "scheme", Value::String(a.scheme.clone()))];
    if let Some(f) = a.shift_factor {
        extra.push(("--shift-factor", "shift_factor", Value::Float(f)));
    }
    if let Some(c) = a.cfl {
        extra.push(("--cfl", "cfl", Value::Float(c)));
    }
    if let Some(b) = a.frozen_diffusion {
        extra.push(("--frozen-diffusion", "frozen_diffusion", Value::Boolean(b)));
    }
    let input = taylor_green_input(&a.case, extra);
    let case = delfin_cases::registry::parse(&input).map_err(Failure::input)?;
    let options = DriverOptions {
        out: a.out.clone(),
        snapshots: !a.no_snapshots,
        threads: checks::threads(a.case.threads)?,
        checkpoint_every: None,
        stop_at: None,
    };
    let finished = run_case(
        case.as_ref(),
        &options,
        Start::Fresh,
        a.guards.limits(),
        quiet,
    )?;
    if !quiet {
        let r = &finished.record;
        let m = |k: &str| r["final_metrics"][k].as_f64().unwrap_or(f64::NAN);
        println!(
            "{}: {} particles, {} steps, {:.2} s; at t = {:.3}: L1 = {:.3e}, L∞ = {:.3e}, p L1 = {:.3e} (local) {:.3e} (global) → {}",
            a.scheme, finished.sim.fluid.len(), finished.sim.steps(),
            r["wall_seconds"].as_f64().unwrap_or(0.0), m("t"), m("l1"), m("linf"), m("p_l1"),
            m("p_l1_global"), a.out.display()
        );
    }
    Ok(())
}
