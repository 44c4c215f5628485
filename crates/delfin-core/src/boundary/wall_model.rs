//! How the ghosts of a wall or body get their values and how the loads on it are summed: the
//! wall model, chosen per body.
//!
//! - [`WallModel::Extrapolated`] — the δ family's (docs/theory.md §11.2–11.3): ghost pressure a
//!   Shepard interpolation of the fluid's with the body force and the wall acceleration (Adami,
//!   Hu & Adams 2012, JCP 231:7057, Eq. 27), density by the inverse equation of state, velocity
//!   mirrored for the wall condition (Adami et al. 2012, Eq. 22–23; Marrone et al. 2011, CMAME
//!   200:1526, §3); the loads are minus the δ⁺-SPH pair forces of the ghosts (`loads.rs`).
//! - [`WallModel::Adami`] — TVF's and EDAC's with PySPH 1.0b2's semantics (`SolidWallPressureBC`,
//!   `SetWallVelocity`; EDAC's walls at ρ0 with summed volumes): the same extrapolation, the
//!   ghosts' number densities and the loads from the schemes' own momentum pair terms
//!   (`schemes/tvf/walls.rs`).
//! - [`WallModel::Dynamic`] — WCSPH's dynamic boundary particles (Monaghan 1994; Crespo et al.
//!   2007): the ghosts carry the wall velocity and evolve their own density by continuity
//!   (`schemes/wcsph.rs`).
//!
//! A body that names no model takes its scheme's (`SchemeKind::wall_model`). The choice is
//! resolved and checked once, when the simulation sizes its arrays (`Simulation::resize`):
//! a scheme refuses a body whose model it does not implement (`SchemeKind::wall_models`), and
//! its wall passes are chosen per body or per pass, never per pair.

use std::sync::OnceLock;

/// The wall model of a body.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum WallModel {
    /// Ghost values extrapolated from the fluid; δ⁺-SPH's pair loads (the δ family's).
    Extrapolated,
    /// Adami et al. 2012's walls with PySPH's semantics (TVF's and EDAC's).
    Adami,
    /// Dynamic boundary particles (WCSPH's).
    Dynamic,
}

impl WallModel {
    /// Every model.
    pub const ALL: [WallModel; 3] = [
        WallModel::Extrapolated,
        WallModel::Adami,
        WallModel::Dynamic,
    ];

    /// The model's name.
    pub fn name(self) -> &'static str {
        match self {
            WallModel::Extrapolated => "extrapolated",
            WallModel::Adami => "adami",
            WallModel::Dynamic => "dynamic",
        }
    }

    /// The model of a name, `None` for an unknown one.
    pub fn parse(name: &str) -> Option<WallModel> {
        Self::ALL.into_iter().find(|m| m.name() == name)
    }

    /// Every model's name, joined by commas (for "allowed: …" messages).
    pub fn allowed() -> &'static str {
        static ALLOWED: OnceLock<String> = OnceLock::new();
        ALLOWED.get_or_init(|| {
            let names: Vec<&str> = Self::ALL.iter().map(|m| m.name()).collect();
            names.join(", ")
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for m in WallModel::ALL {
            assert_eq!(WallModel::parse(m.name()), Some(m));
        }
        assert_eq!(WallModel::parse("mirror"), None);
        assert_eq!(WallModel::allowed(), "extrapolated, adami, dynamic");
    }
}
