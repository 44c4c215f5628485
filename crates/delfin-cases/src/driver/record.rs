//! `run.json`: the program version, the case and scheme parameters, sizes, status, counters,
//! conservation figures and the case's own summary, written at the start (status `running`)
//! and rewritten at the end.

use crate::case::error::CaseError;
use crate::case::Case;
use delfin_core::schemes::ShiftStatistics;
use delfin_core::{SchemeParameters, Simulation};
use serde_json::{json, Value};
use std::path::Path;

/// The record of a run as it starts.
pub(super) fn start(
    case: &dyn Case,
    parameters: &SchemeParameters,
    sim: &Simulation<2>,
    threads: usize,
    tf: f64,
    output_interval: f64,
    files: &[String],
) -> Value {
    let names: Vec<String> = sim
        .boundary
        .bodies()
        .iter()
        .map(|b| b.name.clone())
        .collect();
    let mut record = json!({
        "program": "delfin",
        "version": env!("CARGO_PKG_VERSION"),
        "case": case.name(),
        "status": "running",
        "scheme": parameters.kind.name(),
        "particles": sim.fluid.len(),
        "ghosts": sim.boundary.ghosts.len(),
        "bodies": names,
        "files": files,
        "threads": threads,
        "vector_path": delfin_core::wide::Path::active().name(),
        "tf": tf,
        "output_interval": output_interval,
        "case_parameters": case.parameters_json(),
        "scheme_parameters": describe(parameters),
    });
    let obj = record.as_object_mut().expect("object");
    obj.extend(case.record_start());
    record
}

/// What a finished (or stopped) run adds to its record.
pub(super) struct End<'a> {
    pub(super) status: &'static str,
    pub(super) first_dt: f64,
    pub(super) wall_seconds: f64,
    pub(super) steps_taken: u64,
    pub(super) momentum_initial: [f64; 2],
    pub(super) failure: Option<&'a str>,
}

/// Completes `record` at the end of a run.
pub(super) fn end(
    record: &mut Value,
    case: &dyn Case,
    sim: &Simulation<2>,
    last_row: &[f64],
    e: End,
) {
    let counters = *sim.counters();
    let obj = record.as_object_mut().expect("object");
    obj.insert("status".into(), json!(e.status));
    obj.insert("steps".into(), json!(sim.steps()));
    obj.insert("dt".into(), json!(e.first_dt));
    obj.insert("t_end".into(), json!(sim.time()));
    obj.insert("wall_seconds".into(), json!(e.wall_seconds));
    let sources = (sim.fluid.len() + sim.boundary.ghosts.len()) as f64;
    obj.insert(
        "particle_steps_per_second".into(),
        json!(sources * e.steps_taken as f64 / e.wall_seconds),
    );
    obj.insert(
        "counters".into(),
        json!({
            "pair_visits": counters.pair_visits, "passes": counters.passes,
            "neighbour_builds": counters.neighbour_builds,
            "rebuilds_by_fluid": counters.rebuilds_by_fluid,
            "rebuilds_by_ghosts": counters.rebuilds_by_ghosts,
            "evaluations": counters.evaluations,
        }),
    );
    obj.insert("mass_total".into(), json!(sim.fluid.total_mass()));
    obj.insert("momentum_initial".into(), json!(e.momentum_initial));
    obj.insert("momentum".into(), json!(sim.fluid.linear_momentum()));
    if let Some(s) = sim.scheme().shift_statistics() {
        obj.insert(
            "shift_statistics".into(),
            json!({
                "max_over_dx": s.max, "mean_over_dx": s.mean(), "clamped": s.clamped,
                "histogram_bin_edges_over_dx": ShiftStatistics::BIN_EDGES,
                "histogram_counts": s.histogram,
            }),
        );
    }
    obj.extend(case.record_end(sim, last_row));
    if let Some(f) = e.failure {
        obj.insert("error".into(), json!(f));
    }
}

/// Every scheme parameter, numbers and switches as JSON numbers and booleans.
fn describe(p: &SchemeParameters) -> Value {
    let mut map = serde_json::Map::new();
    for (k, v) in p.describe() {
        let value = v
            .parse::<f64>()
            .map(|x| json!(x))
            .or_else(|_| v.parse::<bool>().map(|b| json!(b)));
        map.insert(k.to_string(), value.unwrap_or(json!(v)));
    }
    Value::Object(map)
}

/// Marks `record` as failed with `error` and writes it as well as it can (the error may be
/// the very disk that refuses it); returns the error.
pub(super) fn fail(out: &Path, record: &mut Value, error: CaseError) -> CaseError {
    if let Some(obj) = record.as_object_mut() {
        obj.insert("status".into(), json!("failed"));
        obj.insert("error".into(), json!(error.to_string()));
    }
    let _ = write(out, record);
    error
}

/// Writes `run.json` atomically.
pub(crate) fn write(out: &Path, record: &Value) -> Result<(), CaseError> {
    let path = out.join("run.json");
    let text = serde_json::to_string_pretty(record).expect("json");
    delfin_io::atomic_write(&path, text.as_bytes()).map_err(CaseError::io(&path))
}
