//! The named presets with walls, read from a case file or a preset name plus `--set` values,
//! and run into a run directory.

use super::cavity::{Cavity, CavityMonitor};
use super::channel::{Channel, ChannelFlow, ChannelMonitor};
use super::cylinder::{Cylinder, CylinderMonitor};
use super::driver::{run_setup, DriverOptions, Finished, Monitor};
use super::hydrostatic::{Hydrostatic, HydrostaticMonitor};
use super::Setup;
use crate::case_file::{CaseFileError, CaseInput};
use crate::error::CaseError;
use crate::run::Progress;
use crate::ParameterError;

/// Every preset with a one-line description.
pub const PRESETS: [(&str, &str); 5] = [
    (
        "cavity",
        "lid-driven cavity, Re = 100 or 1000, against Ghia et al. 1982's centre-line profiles",
    ),
    (
        "poiseuille",
        "body-force driven start-up flow between plates, against Morris et al. 1997's series",
    ),
    (
        "couette",
        "shear-driven start-up flow between plates, against Morris et al. 1997's series",
    ),
    (
        "hydrostatic",
        "fluid at rest in a tank under gravity, optionally with a submerged disc (buoyancy)",
    ),
    (
        "cylinder",
        "a cylinder towed through a tank at rest: Cd, Cl, Strouhal number, wake length",
    ),
];

/// The names of the presets.
pub fn names() -> Vec<&'static str> {
    PRESETS.iter().map(|p| p.0).collect()
}

/// A preset with its typed, validated parameters.
#[derive(Debug, Clone, PartialEq)]
pub enum Preset {
    /// Lid-driven cavity.
    Cavity(Cavity),
    /// Poiseuille flow.
    Poiseuille(Channel),
    /// Couette flow.
    Couette(Channel),
    /// Hydrostatic tank.
    Hydrostatic(Hydrostatic),
    /// Towed cylinder.
    Cylinder(Cylinder),
}

fn located(input: &CaseInput, e: ParameterError) -> CaseFileError {
    input.out_of_range(e.field, &e.value, e.allowed)
}

impl Preset {
    /// Reads and validates the parameters of `input`'s case.
    pub fn from_input(input: &CaseInput) -> Result<Preset, CaseFileError> {
        let preset = match input.case() {
            "cavity" => Preset::Cavity(input.typed()?),
            "poiseuille" => Preset::Poiseuille(input.typed()?),
            "couette" => Preset::Couette(input.typed()?),
            "hydrostatic" => Preset::Hydrostatic(input.typed()?),
            "cylinder" => Preset::Cylinder(input.typed()?),
            other => {
                return Err(input.invalid(
                    "case",
                    format!("unknown case `{other}` (allowed: {})", names().join(", ")),
                ))
            }
        };
        preset.validate().map_err(|e| located(input, e))?;
        Ok(preset)
    }

    /// The preset's name.
    pub fn name(&self) -> &'static str {
        match self {
            Preset::Cavity(_) => "cavity",
            Preset::Poiseuille(_) => "poiseuille",
            Preset::Couette(_) => "couette",
            Preset::Hydrostatic(_) => "hydrostatic",
            Preset::Cylinder(_) => "cylinder",
        }
    }

    /// Checks every parameter's range.
    pub fn validate(&self) -> Result<(), ParameterError> {
        match self {
            Preset::Cavity(c) => c.validate(),
            Preset::Poiseuille(c) | Preset::Couette(c) => c.validate(),
            Preset::Hydrostatic(c) => c.validate(),
            Preset::Cylinder(c) => c.validate(),
        }
    }

    /// The resolved case file.
    pub fn resolved(&self) -> String {
        let r = match self {
            Preset::Cavity(c) => CaseInput::resolved(self.name(), c),
            Preset::Poiseuille(c) | Preset::Couette(c) => CaseInput::resolved(self.name(), c),
            Preset::Hydrostatic(c) => CaseInput::resolved(self.name(), c),
            Preset::Cylinder(c) => CaseInput::resolved(self.name(), c),
        };
        r.expect("parameters serialise to TOML")
    }

    /// Builds the particles, walls and scheme.
    pub fn setup(&self) -> Result<Setup, ParameterError> {
        match self {
            Preset::Cavity(c) => c.setup(),
            Preset::Poiseuille(c) => c.setup(ChannelFlow::Poiseuille),
            Preset::Couette(c) => c.setup(ChannelFlow::Couette),
            Preset::Hydrostatic(c) => c.setup(),
            Preset::Cylinder(c) => c.setup(),
        }
    }

    /// The case's monitor for `series.csv`.
    pub fn monitor(&self) -> Box<dyn Monitor + Send> {
        match self {
            Preset::Cavity(c) => Box::new(CavityMonitor(c.clone())),
            Preset::Poiseuille(c) => Box::new(ChannelMonitor(c.clone(), ChannelFlow::Poiseuille)),
            Preset::Couette(c) => Box::new(ChannelMonitor(c.clone(), ChannelFlow::Couette)),
            Preset::Hydrostatic(c) => Box::new(HydrostaticMonitor(c.clone())),
            Preset::Cylinder(_) => Box::new(CylinderMonitor),
        }
    }

    /// Runs the preset (or resumes it from the checkpoint in `options.out`).
    pub fn run(
        &self,
        options: &DriverOptions,
        resume: bool,
        progress: &mut (dyn Progress + Send),
    ) -> Result<Finished, CaseError> {
        let setup = self.setup()?;
        let mut monitor = self.monitor();
        run_setup(
            setup,
            &self.resolved(),
            monitor.as_mut(),
            options,
            resume,
            progress,
        )
    }
}
