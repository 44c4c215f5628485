//! The schemes by name, the implementation each one runs on, and the time integrators.

use crate::boundary::WallModel;
use std::sync::OnceLock;

/// The schemes delfin implements, selectable by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SchemeKind {
    /// δ⁺-SPH (Sun et al. 2017): Wendland C2, RK4, RDGC, TIC, particle shifting.
    DeltaPlus,
    /// δ⁺-SPH with consistent shifting (Sun, Colagrossi, Marrone, Antuono & Zhang 2019, CMAME
    /// 348:912; docs/theory.md §7): the particles move with u + δu in every stage and continuity
    /// and momentum gain the quasi-Lagrangian terms, instead of the positions being shifted
    /// after each step. This kind is the one statement of it
    /// ([`SchemeParameters::consistent_shifting`](super::SchemeParameters::consistent_shifting)).
    DeltaPlusConsistent,
    /// δ-SPH: δ⁺-SPH without shifting.
    DeltaSph,
    /// The 2020 report's iteration 1: quintic spline, Euler, continuity without RDGC.
    Iteration1,
    /// The 2020 report's iteration 2: iteration 1 with the renormalised density gradient (RDGC).
    Iteration2,
    /// The 2020 report's iteration 3: Wendland C2, Euler, RDGC and particle shifting.
    Iteration3,
    /// Weakly compressible SPH with PySPH's `WCSPHScheme` semantics.
    Wcsph,
    /// Transport-velocity formulation (Adami, Hu & Adams 2013), PySPH's `TVFScheme`.
    Tvf,
    /// Entropically damped artificial compressibility (Ramachandran & Puri 2019), PySPH's `EDACScheme`.
    Edac,
}

/// The implementation a scheme runs on: the δ family shares one, the reference schemes have
/// theirs (EDAC on TVF's core, with its own pressure law). Matching on it says "the δ family"
/// once while staying exhaustive.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SchemeFamily {
    /// δ⁺-SPH, δ-SPH and the seed's iterations (`delta/`).
    Delta,
    /// WCSPH (`wcsph.rs`).
    Wcsph,
    /// TVF (`tvf/`).
    Tvf,
    /// EDAC (`edac.rs`).
    Edac,
}

/// Error for an unrecognised scheme name.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UnknownScheme(pub String);

impl std::fmt::Display for UnknownScheme {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "unknown scheme '{}' (allowed: {})",
            self.0,
            SchemeKind::allowed()
        )
    }
}

impl std::error::Error for UnknownScheme {}

impl SchemeKind {
    /// Every scheme, in the order figures list them.
    pub const ALL: [SchemeKind; 9] = [
        SchemeKind::DeltaPlus,
        SchemeKind::DeltaPlusConsistent,
        SchemeKind::DeltaSph,
        SchemeKind::Iteration1,
        SchemeKind::Iteration2,
        SchemeKind::Iteration3,
        SchemeKind::Wcsph,
        SchemeKind::Tvf,
        SchemeKind::Edac,
    ];

    /// The scheme's command-line name.
    pub fn name(self) -> &'static str {
        match self {
            SchemeKind::DeltaPlus => "delta-plus",
            SchemeKind::DeltaPlusConsistent => "delta-plus-consistent",
            SchemeKind::DeltaSph => "delta-sph",
            SchemeKind::Iteration1 => "iteration1",
            SchemeKind::Iteration2 => "iteration2",
            SchemeKind::Iteration3 => "iteration3",
            SchemeKind::Wcsph => "wcsph",
            SchemeKind::Tvf => "tvf",
            SchemeKind::Edac => "edac",
        }
    }

    /// All names.
    pub fn names() -> Vec<&'static str> {
        Self::ALL.iter().map(|s| s.name()).collect()
    }

    /// Every name, joined by commas (for "allowed: …" messages).
    pub fn allowed() -> &'static str {
        static ALLOWED: OnceLock<String> = OnceLock::new();
        ALLOWED.get_or_init(|| Self::names().join(", "))
    }

    /// The δ family's names, joined by commas.
    pub fn delta_family_allowed() -> &'static str {
        static ALLOWED: OnceLock<String> = OnceLock::new();
        ALLOWED.get_or_init(|| {
            let names: Vec<&str> = Self::ALL
                .iter()
                .filter(|k| k.is_delta_family())
                .map(|k| k.name())
                .collect();
            names.join(", ")
        })
    }

    /// The implementation the scheme runs on.
    pub fn family(self) -> SchemeFamily {
        match self {
            SchemeKind::DeltaPlus
            | SchemeKind::DeltaPlusConsistent
            | SchemeKind::DeltaSph
            | SchemeKind::Iteration1
            | SchemeKind::Iteration2
            | SchemeKind::Iteration3 => SchemeFamily::Delta,
            SchemeKind::Wcsph => SchemeFamily::Wcsph,
            SchemeKind::Tvf => SchemeFamily::Tvf,
            SchemeKind::Edac => SchemeFamily::Edac,
        }
    }

    /// True for the δ-SPH family.
    pub fn is_delta_family(self) -> bool {
        self.family() == SchemeFamily::Delta
    }

    /// The wall model a body takes under this scheme unless it names one
    /// ([`crate::boundary::Body::wall_model`]).
    pub fn wall_model(self) -> WallModel {
        match self.family() {
            SchemeFamily::Delta => WallModel::Extrapolated,
            SchemeFamily::Wcsph => WallModel::Dynamic,
            SchemeFamily::Tvf | SchemeFamily::Edac => WallModel::Adami,
        }
    }

    /// The wall models the scheme implements: today each its own one. A new combination is
    /// implemented in the scheme's wall passes (matched per body or per pass, never per pair)
    /// and then listed here.
    pub fn wall_models(self) -> &'static [WallModel] {
        match self.family() {
            SchemeFamily::Delta => &[WallModel::Extrapolated],
            SchemeFamily::Wcsph => &[WallModel::Dynamic],
            SchemeFamily::Tvf | SchemeFamily::Edac => &[WallModel::Adami],
        }
    }
}

impl std::str::FromStr for SchemeKind {
    type Err = UnknownScheme;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        SchemeKind::ALL
            .iter()
            .copied()
            .find(|k| k.name() == s)
            .ok_or_else(|| UnknownScheme(s.to_string()))
    }
}

/// Time integrators.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum IntegratorKind {
    /// Classical fourth-order Runge–Kutta (Sun et al. 2017).
    RungeKutta4,
    /// Forward Euler (the 2020 report's iterations).
    Euler,
    /// PySPH's predict–evaluate–correct midpoint scheme (WCSPH).
    PredictorCorrector,
    /// Kick–drift–kick (TVF, EDAC).
    KickDriftKick,
}

impl IntegratorKind {
    /// Name for output.
    pub fn name(self) -> &'static str {
        match self {
            IntegratorKind::RungeKutta4 => "rk4",
            IntegratorKind::Euler => "euler",
            IntegratorKind::PredictorCorrector => "predictor-corrector",
            IntegratorKind::KickDriftKick => "kick-drift-kick",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_every_message_lists_them_all() {
        for k in SchemeKind::ALL {
            assert_eq!(k.name().parse::<SchemeKind>(), Ok(k));
        }
        assert_eq!(
            SchemeKind::allowed(),
            "delta-plus, delta-plus-consistent, delta-sph, iteration1, iteration2, iteration3, \
             wcsph, tvf, edac"
        );
        assert_eq!(
            SchemeKind::delta_family_allowed(),
            "delta-plus, delta-plus-consistent, delta-sph, iteration1, iteration2, iteration3"
        );
        let e = "sph".parse::<SchemeKind>().unwrap_err().to_string();
        assert!(
            e.ends_with(&format!("(allowed: {})", SchemeKind::allowed())),
            "{e}"
        );
    }

    #[test]
    fn every_scheme_implements_its_own_wall_model() {
        for k in SchemeKind::ALL {
            assert!(k.wall_models().contains(&k.wall_model()), "{}", k.name());
        }
    }
}
