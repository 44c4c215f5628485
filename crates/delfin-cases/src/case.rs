//! What a case is: typed parameters with sourced defaults that build a simulation, a monitor
//! for its time series, and what its validation study measures against which references.
//! Every case is registered once in [`crate::registry`]; the one driver
//! ([`crate::driver`]) runs any of them into a run directory and restarts any of them from a
//! checkpoint.

use crate::driver::Finished;
use crate::error::{CaseError, ParameterError};
use delfin_core::{Boundary, Domain, ParticleSet, SchemeParameters, Simulation};
use serde_json::{Map, Value};
use std::path::{Path, PathBuf};

/// Everything a run needs, built by a case from its parameters.
pub struct Setup {
    /// Scheme parameters.
    pub parameters: SchemeParameters,
    /// Fluid particles.
    pub fluid: ParticleSet<2>,
    /// Walls and bodies (empty for a periodic flow).
    pub boundary: Boundary<2>,
    /// The box.
    pub domain: Domain<2>,
    /// End time.
    pub tf: f64,
    /// Time between outputs.
    pub output_interval: f64,
}

/// A case's own time series, written at every output.
pub trait Monitor {
    /// The file it writes in the run directory.
    fn file(&self) -> &'static str {
        "series.csv"
    }
    /// Column names (the first is `t`).
    fn header(&self) -> Vec<String>;
    /// One row for the current state (its pressure refreshed from its density).
    fn row(&mut self, sim: &Simulation<2>) -> Vec<f64>;
    /// Called after each output's row with the run directory: a case's own pictures.
    fn after_output(&mut self, _dir: &Path, _sim: &Simulation<2>) -> Result<(), CaseError> {
        Ok(())
    }
    /// A case's own reason to end the run at this output (a body about to leave its tank,
    /// say): the run then stops as an unstable one does, with its outputs kept, its summary
    /// written, this diagnostic in `run.json` and the status `halted`.
    fn halt(&self, _sim: &Simulation<2>) -> Option<String> {
        None
    }
}

/// One resolution's measured figures, in order.
pub type Figures = Vec<(String, f64)>;

/// The finished runs of a study: resolution, run, run directory.
pub type StudyRuns = [(usize, Finished, PathBuf)];

/// A case: its parameters, set-up, time series and validation study.
pub trait Case: Send + Sync {
    /// The registry name.
    fn name(&self) -> &'static str;

    /// What the progress bar shows.
    fn label(&self) -> String {
        self.name().to_string()
    }

    /// Checks every parameter's range.
    fn validate(&self) -> Result<(), ParameterError>;

    /// The resolved case file (TOML, every value written out), which runs the case again.
    fn resolved(&self) -> String;

    /// The parameters as `run.json` records them.
    fn parameters_json(&self) -> Value {
        let text = self.resolved();
        let table: toml::Table = toml::from_str(&text).expect("a resolved case parses");
        serde_json::to_value(table).expect("TOML values are JSON values")
    }

    /// The particles and ghosts the case's parameters ask for, estimated without building
    /// them (checked against the machine's memory before [`setup`](Self::setup)). The
    /// default is the square of the resolution plus a border of ghosts; a case whose size
    /// depends on other parameters too overrides it.
    fn footprint(&self) -> crate::guard::Footprint {
        let n = self.resolution() as f64 + 8.0;
        crate::guard::Footprint {
            particles: n * n,
            parameters: "nx",
        }
    }

    /// Builds the particles, walls and scheme.
    fn setup(&self) -> Result<Setup, ParameterError>;

    /// The monitor of the case's time series.
    fn monitor(&self) -> Box<dyn Monitor + Send>;

    /// Entries the run record gains at the start of a run.
    fn record_start(&self) -> Map<String, Value> {
        Map::new()
    }

    /// Entries the run record gains at the end of a run; `last_row` is the monitor's row at
    /// the last output.
    fn record_end(&self, _sim: &Simulation<2>, _last_row: &[f64]) -> Map<String, Value> {
        Map::new()
    }

    /// Writes the case's own end-of-run files into the run directory `dir` (after `run.json`;
    /// e.g. the swimmer's `summary.json`). Nothing by default.
    fn finish(&self, _dir: &Path, _sim: &Simulation<2>) -> Result<(), CaseError> {
        Ok(())
    }

    /// The keys that set how long the run lasts: the only ones `delfin resume DIR --set` may
    /// change ([`crate::driver::extend_with_limits`]).
    fn end_keys(&self) -> &'static [&'static str] {
        &["tf"]
    }

    /// The figures `delfin sweep` draws against each varied parameter (scalars of the
    /// run's `summary.json`); empty, the default: every number the run reports.
    fn sweep_quantities(&self) -> &'static [&'static str] {
        &[]
    }

    /// The resolution: particles across the case's reference length.
    fn resolution(&self) -> usize;

    /// The case at another resolution.
    fn with_resolution(&self, nx: usize) -> Box<dyn Case>;

    /// The case as its validation study runs it (e.g. with a body that the study measures).
    fn study(&self) -> Box<dyn Case>;

    /// The resolutions of the validation study.
    fn resolutions(&self) -> Vec<usize>;

    /// The figures the study measures on one finished run (its directory is `dir`).
    fn measure(&self, finished: &Finished, dir: &Path) -> Result<Figures, CaseError>;

    /// A study of the case's own that `delfin validate` runs instead of the resolution study
    /// (e.g. the towed swimmer's search for its zero-force speed), returning its report as
    /// Markdown; `None`, the default: the resolution study.
    fn own_study(
        &self,
        _nx: Option<&[usize]>,
        _out: &Path,
        _threads: usize,
        _progress: &mut (dyn crate::driver::Progress + Send),
    ) -> Option<Result<String, CaseError>> {
        None
    }

    /// The reference values (with their sources) and the inputs that define them, for
    /// `validation.json`.
    fn references(&self) -> Value;

    /// The study's figures, from its finished runs, into `out`.
    fn figures(&self, runs: &StudyRuns, out: &Path) -> Result<(), CaseError>;
}
