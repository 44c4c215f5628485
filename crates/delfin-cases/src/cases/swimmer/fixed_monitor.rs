//! The towed swimmer's monitor: its `series.csv` and its FTLE window.

use super::{foil_index, ftle};
use crate::case::error::CaseError;
use crate::case::Monitor;
use delfin_core::Simulation;
use std::path::Path;

/// `series.csv` of the towed swimmer: the foil's head position and speed, the stream-wise and
/// lateral force and the power the foil spends on the fluid (means since the last output,
/// summed step by step), `c_x = −2 F_x/(ρ U² L)`, the stream-wise force's pressure and viscous
/// parts (means since the last output too, so that they add up to `F_x`) and the surface
/// pressure p̄ the loads remove
/// ([`delfin_core::Body`]).
pub struct FixedMonitor {
    pub(super) speed: f64,
    /// The FTLE window, where there is one.
    pub(super) ftle: Option<ftle::Window>,
}

impl Monitor for FixedMonitor {
    fn header(&self) -> Vec<String> {
        [
            "t",
            "x",
            "u",
            "fx",
            "fy",
            "cx",
            "power",
            "fx_pressure",
            "fx_viscous",
            "surface_pressure",
        ]
        .map(String::from)
        .to_vec()
    }

    fn row(&mut self, sim: &Simulation<2>) -> Vec<f64> {
        let Some(b) = foil_index(sim) else {
            return vec![f64::NAN; 10];
        };
        let body = &sim.boundary.bodies()[b];
        let loads = sim.boundary.interval_loads(b);
        let u2 = self.speed * self.speed;
        let fx_pressure = loads.pressure[0];
        let fx_viscous = loads.force[0] - fx_pressure;
        vec![
            sim.time(),
            body.state.centre[0],
            body.state.velocity[0],
            loads.force[0],
            loads.force[1],
            -2.0 * loads.force[0] / u2,
            loads.power,
            fx_pressure,
            fx_viscous,
            body.surface_pressure,
        ]
    }

    /// The FTLE window's reference and fields.
    fn after_output(&mut self, dir: &Path, sim: &Simulation<2>) -> Result<(), CaseError> {
        match self.ftle.as_mut() {
            Some(window) => window.after_output(dir, sim),
            None => Ok(()),
        }
    }
    /// The FTLE window's reference, read back and checked where the checkpoint is inside it.
    fn resume(&mut self, dir: &Path, t: f64) -> Result<(), CaseError> {
        match self.ftle.as_mut() {
            Some(window) => window.resume(dir, t),
            None => Ok(()),
        }
    }
}
