//! Runs of the Taylor–Green vortex for the comparison and convergence studies: the case run
//! by the one driver ([`crate::driver`]), or a finished run read back from its directory
//! (`run.json` and `metrics.csv`).

use crate::case::error::CaseError;
use crate::case::guard::Limits;
use crate::cases::taylor_green::{Metrics, TaylorGreen};
use crate::driver::{DriverOptions, Progress};
use crate::numerics::tables::{column, read_csv};
use serde_json::Value;
use std::path::Path;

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
    let metrics = read_metrics(&options.out)?;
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

/// The metrics at every output time that the run in `dir` wrote to its `metrics.csv`.
pub fn read_metrics(dir: &Path) -> Result<Vec<Metrics>, CaseError> {
    let (header, rows) = read_csv(&dir.join("metrics.csv"))?;
    let columns: Vec<Vec<f64>> = Metrics::HEADER
        .iter()
        .map(|name| column(&header, &rows, name))
        .collect();
    Ok((0..rows.len())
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
        .collect())
}

impl RunSummary {
    /// The summary of the finished run in `dir`, read from its `run.json` and `metrics.csv`.
    pub fn read(dir: &Path) -> Result<RunSummary, CaseError> {
        let path = dir.join("run.json");
        let text = std::fs::read_to_string(&path).map_err(CaseError::io(&path))?;
        let record: Value = serde_json::from_str(&text)
            .map_err(|e| CaseError::Refused(format!("{}: {e}", path.display())))?;
        let failure = match record["status"].as_str() {
            Some("completed") => None,
            _ => Some(
                record["error"]
                    .as_str()
                    .unwrap_or("the run did not complete")
                    .to_string(),
            ),
        };
        Ok(RunSummary {
            scheme: record["scheme"].as_str().unwrap_or("").to_string(),
            particles: record["particles"].as_u64().unwrap_or(0) as usize,
            steps: record["steps"].as_u64().unwrap_or(0),
            wall_seconds: record["wall_seconds"].as_f64().unwrap_or(0.0),
            metrics: read_metrics(dir)?,
            record,
            failure,
        })
    }
}
