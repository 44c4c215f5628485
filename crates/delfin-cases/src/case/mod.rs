//! The bottom layer: what a case is. A case is typed parameters with sourced defaults that
//! build a simulation ([`Setup`]), a [`Monitor`] for its time series, and the files it writes
//! ([`Case::files`]); that is all the one driver ([`crate::driver`]) needs to run it into a run
//! directory and to restart it from a checkpoint. Its validation study is a separate trait,
//! [`Study`], that a case may implement once it has references to meet. Every case is
//! registered once, by its [`Entry`], in [`crate::registry`].
//!
//! Beside the contract: the shared parameter checks ([`checks`]), case files ([`file`]), the
//! resource guards ([`guard`]) and the errors ([`error`]).

pub mod checks;
mod entry;
pub mod error;
pub mod file;
pub mod guard;
pub mod names;

pub use entry::{located, typed, Entry};

use delfin_core::{Boundary, Domain, ParticleSet, SchemeParameters, Simulation};
use error::{CaseError, ParameterError};
use guard::Footprint;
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
    /// Called on a resume from the checkpoint at time `t`, before any file of the run
    /// directory `dir` changes: reads back and checks what the monitor's own files carry over
    /// the checkpoint (the swimmer's FTLE reference configuration); an error refuses the
    /// resume. Nothing by default.
    fn resume(&mut self, _dir: &Path, _t: f64) -> Result<(), CaseError> {
        Ok(())
    }
    /// A case's own reason to end the run at this output (a body about to leave its tank,
    /// say): the run then stops as an unstable one does, with its outputs kept, its summary
    /// written, this diagnostic in `run.json` and the status `halted`.
    fn halt(&self, _sim: &Simulation<2>) -> Option<String> {
        None
    }
}

/// Receives progress reports from a run.
pub trait Progress {
    /// Called once before the first step with the end time.
    fn start(&mut self, _label: &str, _t_end: f64) {}
    /// Called after every step.
    fn advance(&mut self, _t: f64, _step: u64) {}
    /// Called once at the end.
    fn finish(&mut self) {}
}

/// A progress sink that reports nothing.
pub struct Silent;
impl Progress for Silent {}

/// The result of a run, as the driver hands it back.
pub struct Finished {
    /// The simulation at the end.
    pub sim: Simulation<2>,
    /// The run record.
    pub record: Value,
    /// Why the run stopped early, if it did.
    pub failure: Option<String>,
}

/// A case: its parameters, set-up and time series. Six methods are required; the rest have
/// defaults that a case overrides where it writes more than the driver's files.
pub trait Case: Send + Sync {
    /// The registry name.
    fn name(&self) -> &'static str;

    /// Checks every parameter's range.
    fn validate(&self) -> Result<(), ParameterError>;

    /// The resolved case file (TOML, every value written out), which runs the case again.
    fn resolved(&self) -> String;

    /// The particles and ghosts the case's parameters ask for, estimated without building
    /// them (checked against the machine's memory before [`setup`](Self::setup); a test
    /// compares it with what `setup` builds for every registered case).
    fn footprint(&self) -> Footprint;

    /// Builds the particles, walls and scheme.
    fn setup(&self) -> Result<Setup, ParameterError>;

    /// The monitor of the case's time series.
    fn monitor(&self) -> Box<dyn Monitor + Send>;

    /// What the progress bar shows.
    fn label(&self) -> String {
        self.name().to_string()
    }

    /// The parameters as `run.json` records them.
    fn parameters_json(&self) -> Value {
        let text = self.resolved();
        let table: toml::Table = toml::from_str(&text).expect("a resolved case parses");
        serde_json::to_value(table).expect("TOML values are JSON values")
    }

    /// The files the case writes into its run directory beyond the driver's own (its
    /// summary, pictures, fields), as names relative to the directory in which `{n}` stands
    /// for a number of one or more digits (`frames/vorticity_{n}.png`). The driver clears
    /// exactly these, with its own, before a fresh run, and records them in `run.json` so that
    /// the next run into the directory clears them too. None by default.
    fn files(&self) -> &'static [&'static str] {
        &[]
    }

    /// Draws the case's figures again from the series a finished run in `dir` stored, into
    /// `out` (`delfin redraw DIR`); returns the files drawn. Nothing by default.
    fn redraw(&self, _dir: &Path, _out: &Path) -> Result<Vec<PathBuf>, CaseError> {
        Ok(Vec::new())
    }

    /// The case's numbered files (patterns of [`files`](Self::files) with `{n}`) that a run
    /// ending at `tf` does not reach, each pattern with the first number past that end: a
    /// resume to an earlier end removes the old run's files from there on. None by default.
    fn numbered_past(&self, _tf: f64) -> Vec<(&'static str, u64)> {
        Vec::new()
    }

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

    /// The case's validation study (`delfin validate CASE`), if it has one.
    fn study(&self) -> Option<&dyn Study> {
        None
    }
}

/// One resolution's measured figures, in order.
pub type Figures = Vec<(String, f64)>;

/// The finished runs of a study: resolution, run, run directory.
pub type StudyRuns = [(usize, Finished, PathBuf)];

/// A case's validation study: the resolutions it runs at, what it measures on each finished
/// run, the references it is measured against and its figures. The generic runner is
/// [`crate::studies::validation::validate`]; a case with a study of its own kind (a search,
/// say) returns it from [`own_study`](Self::own_study) instead.
pub trait Study: Case {
    /// The case as its study runs it (e.g. with a body that the study measures).
    fn studied(&self) -> Box<dyn Study>;

    /// The case at another resolution.
    fn with_resolution(&self, nx: usize) -> Box<dyn Study>;

    /// The resolutions of the study.
    fn resolutions(&self) -> Vec<usize>;

    /// The figures the study measures on one finished run (its directory is `dir`).
    fn measure(&self, finished: &Finished, dir: &Path) -> Result<Figures, CaseError>;

    /// The reference values (with their sources) and the inputs that define them, for
    /// `validation.json`.
    fn references(&self) -> Value;

    /// The study's figures, from its finished runs, into `out`.
    fn figures(&self, runs: &StudyRuns, out: &Path) -> Result<(), CaseError>;

    /// A study of the case's own that `delfin validate` runs instead of the resolution study
    /// (e.g. the towed swimmer's search for its zero-force speed), returning its report as
    /// Markdown; `None`, the default: the resolution study.
    fn own_study(
        &self,
        _nx: Option<&[usize]>,
        _out: &Path,
        _threads: usize,
        _progress: &mut (dyn Progress + Send),
    ) -> Option<Result<String, CaseError>> {
        None
    }
}
