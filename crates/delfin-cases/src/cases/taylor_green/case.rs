//! The Taylor–Green vortex as a registered case: run by the one driver like every other case
//! (`delfin run taylor-green --set …`, checkpoints and resume included), with its metrics
//! written to `metrics.csv` and its convergence measured against the exact solution.

use super::{Metrics, TaylorGreen, C0, RHO0, U};
use crate::case::error::{CaseError, ParameterError};
use crate::case::file::CaseInput;
use crate::case::guard::Footprint;
use crate::case::{typed, Entry};
use crate::case::{Case, Figures, Monitor, Setup, Study, StudyRuns};
use crate::driver::Finished;
use crate::numerics::plots::plot;
use crate::numerics::tables::{column, read_csv};
use delfin_core::{Boundary, Simulation};
use delfin_plot::{Chart, LineStyle, Series};
use serde_json::{json, Map, Value};
use std::path::Path;

/// The registry entry.
pub const ENTRY: Entry = Entry {
    name: "taylor-green",
    description: "the decaying 2D Taylor–Green vortex, periodic, against its exact solution",
    parse: typed::<TaylorGreen>,
};

/// `metrics.csv`: decay, errors against the exact solution and kinetic energy
/// ([`Metrics::HEADER`]).
pub struct TaylorGreenMonitor(pub TaylorGreen);

impl Monitor for TaylorGreenMonitor {
    fn file(&self) -> &'static str {
        "metrics.csv"
    }
    fn header(&self) -> Vec<String> {
        Metrics::HEADER.map(String::from).to_vec()
    }
    fn row(&mut self, sim: &Simulation<2>) -> Vec<f64> {
        self.0.metrics(sim).row()
    }
}

impl Case for TaylorGreen {
    fn name(&self) -> &'static str {
        ENTRY.name
    }

    fn label(&self) -> String {
        self.scheme.name().to_string()
    }

    fn validate(&self) -> Result<(), ParameterError> {
        TaylorGreen::validate(self)
    }

    fn resolved(&self) -> String {
        CaseInput::resolved(ENTRY.name, self).expect("parameters serialise to TOML")
    }

    fn parameters_json(&self) -> Value {
        json!({
            "nx": self.nx, "perturb": self.perturb, "re": self.re, "tf": self.tf,
            "output_interval": self.output_interval, "seed": self.seed,
            "u": U, "rho0": RHO0, "c0": C0,
        })
    }

    fn setup(&self) -> Result<Setup, ParameterError> {
        TaylorGreen::validate(self)?;
        let parameters = self.resolved_parameters()?;
        Ok(Setup {
            parameters,
            fluid: self.build_fluid(&parameters),
            boundary: Boundary::new(),
            domain: self.domain(),
            tf: self.tf,
            output_interval: self.output_interval,
        })
    }

    fn monitor(&self) -> Box<dyn Monitor + Send> {
        Box::new(TaylorGreenMonitor(self.clone()))
    }

    fn record_start(&self) -> Map<String, Value> {
        let mut m = Map::new();
        m.insert("nx".into(), json!(self.nx));
        m
    }

    /// The metrics at the last output.
    fn record_end(&self, _sim: &Simulation<2>, last_row: &[f64]) -> Map<String, Value> {
        let mut final_metrics = Map::new();
        for (k, v) in Metrics::HEADER.iter().zip(last_row) {
            final_metrics.insert(k.to_string(), json!(v));
        }
        let mut m = Map::new();
        m.insert("final_metrics".into(), Value::Object(final_metrics));
        m
    }

    fn footprint(&self) -> Footprint {
        // a periodic square of nx × nx particles, no walls
        let n = self.nx as f64;
        Footprint {
            particles: n * n,
            parameters: "nx",
        }
    }

    fn study(&self) -> Option<&dyn Study> {
        Some(self)
    }
}

impl Study for TaylorGreen {
    fn with_resolution(&self, nx: usize) -> Box<dyn Study> {
        Box::new(TaylorGreen { nx, ..self.clone() })
    }

    fn studied(&self) -> Box<dyn Study> {
        Box::new(self.clone())
    }

    fn resolutions(&self) -> Vec<usize> {
        vec![25, 50, 100]
    }

    /// The errors at the final time.
    fn measure(&self, _finished: &Finished, dir: &Path) -> Result<Figures, CaseError> {
        let (h, rows) = read_csv(&dir.join("metrics.csv"))?;
        let mut f = Figures::new();
        for name in ["l1", "linf", "p_l1", "p_l1_global"] {
            let v = column(&h, &rows, name).last().copied().unwrap_or(f64::NAN);
            f.push((name.into(), v));
        }
        Ok(f)
    }

    fn references(&self) -> Value {
        let mut m = Map::new();
        m.insert("case".into(), json!(ENTRY.name));
        m.insert("re".into(), json!(self.re));
        m.insert("perturb".into(), json!(self.perturb));
        m.insert("scheme".into(), json!(self.scheme.name()));
        m.extend(crate::numerics::references::of(ENTRY.name));
        Value::Object(m)
    }

    /// The L1 error against time at every resolution.
    fn figures(&self, runs: &StudyRuns, out: &Path) -> Result<(), CaseError> {
        let mut series = Vec::new();
        for (n, _, dir) in runs {
            let (h, rows) = read_csv(&dir.join("metrics.csv"))?;
            let t = column(&h, &rows, "t");
            let l1 = column(&h, &rows, "l1");
            series.push(Series::new(
                format!("nx = {n}"),
                t.into_iter().zip(l1).skip(1).collect(),
                LineStyle::Solid,
            ));
        }
        plot(
            &out.join("l1.png"),
            &Chart {
                title: format!("Taylor–Green vortex, Re = {}: L1 velocity error", self.re),
                x_label: "t".into(),
                y_label: "L1".into(),
                log_y: true,
            },
            &series,
        )
    }
}
