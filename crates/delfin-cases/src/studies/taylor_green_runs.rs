//! Runs of the Taylor–Green vortex for the comparison and convergence studies: the case run
//! by the one driver ([`crate::driver`]), with its metrics read back from `metrics.csv`.

use crate::case::error::CaseError;
use crate::case::guard::Limits;
use crate::cases::taylor_green::{Metrics, TaylorGreen};
use crate::driver::{DriverOptions, Progress};
use crate::numerics::tables::{column, read_csv};
use serde_json::Value;

/// What a finished run reports.
#[derive(Debug, Clone)]
pub struct RunSummary {
    /// Scheme name.
    pub scheme: String,
    /// Particles.
    pub particles: usize,
    /// Steps taken.
    pub steps: u64,
    /// Wall-clock seconds of the time loop.
    pub wall_seconds: f64,
    /// Metrics at every output time.
    pub metrics: Vec<Metrics>,
    /// The run record written to `run.json`.
    pub record: Value,
    /// The error that stopped the run early, if any.
    pub failure: Option<String>,
}

/// Runs `case` (its scheme and overrides included) into `options.out`.
pub fn run_taylor_green(
    case: &TaylorGreen,
    options: &DriverOptions,
    progress: &mut (dyn Progress + Send),
) -> Result<RunSummary, CaseError> {
    run_taylor_green_with_limits(case, options, Limits::default(), progress)
}

/// [`run_taylor_green`] within the resource guards of `limits`.
pub fn run_taylor_green_with_limits(
    case: &TaylorGreen,
    options: &DriverOptions,
    limits: Limits,
    progress: &mut (dyn Progress + Send),
) -> Result<RunSummary, CaseError> {
    case.validate()?;
    let finished = crate::driver::run_with_limits(case, options, false, limits, progress)?;
    let (header, rows) = read_csv(&options.out.join("metrics.csv"))?;
    let columns: Vec<Vec<f64>> = Metrics::HEADER
        .iter()
        .map(|name| column(&header, &rows, name))
        .collect();
    let metrics = (0..rows.len())
        .map(|k| Metrics {
            t: columns[0][k],
            decay: columns[1][k],
            decay_exact: columns[2][k],
            l1: columns[3][k],
            linf: columns[4][k],
            p_l1: columns[5][k],
            p_l1_global: columns[6][k],
            ke: columns[7][k],
        })
        .collect();
    Ok(RunSummary {
        scheme: case.scheme.name().to_string(),
        particles: finished.sim.fluid.len(),
        steps: finished.sim.steps(),
        wall_seconds: finished.record["wall_seconds"].as_f64().unwrap_or(0.0),
        metrics,
        record: finished.record,
        failure: finished.failure,
    })
}
