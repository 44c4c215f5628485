//! The groups of [`SchemeParameters`](super::SchemeParameters), one per term or per scheme.
//! Each group's `Default` is the δ⁺-SPH preset's value; every field names its source.

use crate::viscosity::ViscousTerm;

/// The time step of the δ family: `Δt = min(CFL h/c0, C h²/ν)` (Sun et al. 2017, §3.3). The
/// reference schemes take PySPH's fixed step
/// ([`SchemeParameters::pysph_time_step`](super::SchemeParameters::pysph_time_step)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimeStep {
    /// Acoustic CFL number, Δt ≤ CFL h / c0 (Sun et al. 2017: 1.5 for RK4; the Euler-stepped
    /// seed iterations take `EULER_CFL`, 0.05).
    pub cfl: f64,
    /// Viscous time-step factor C in `Δt ≤ C h²/ν`. Sun et al. 2017 give 0.125. With no-slip
    /// ghost walls the mirrored velocity `2u_w − ũ` doubles the viscous coupling of the first
    /// fluid rows, and 0.125 gives a step-to-step oscillation there (measured on the Poiseuille
    /// flow); wall cases use 0.0625.
    pub viscous_factor: f64,
}

impl Default for TimeStep {
    fn default() -> Self {
        TimeStep {
            cfl: 1.5,
            viscous_factor: 0.125,
        }
    }
}

/// The δ-term of the δ family's continuity equation (Antuono et al. 2010; Sun et al. 2017,
/// Eq. 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DensityDiffusion {
    /// The diffusion coefficient δ (Antuono et al. 2010: 0.1).
    pub delta: f64,
    /// Renormalised density gradient in the δ-term (Antuono et al. 2010; on in δ⁺-SPH).
    pub rdgc: bool,
}

impl Default for DensityDiffusion {
    fn default() -> Self {
        DensityDiffusion {
            delta: 0.1,
            rdgc: true,
        }
    }
}

/// The δ family's viscous term (`viscosity.rs`); ν itself is the case's
/// ([`SchemeParameters::nu`](super::SchemeParameters::nu)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ViscousParameters {
    /// The pair form of the physical viscous term (Sun et al. 2017's Monaghan form by default).
    pub term: ViscousTerm,
    /// Artificial viscosity α used in place of Kν when ν = 0 (Sun et al. 2017: 0.01).
    pub artificial_alpha: f64,
}

impl Default for ViscousParameters {
    fn default() -> Self {
        ViscousParameters {
            term: ViscousTerm::Monaghan,
            artificial_alpha: 0.01,
        }
    }
}

/// The particle shifting technique (Sun et al. 2017, Eq. 6–8; docs/theory.md §5), and with
/// [`SchemeKind::DeltaPlusConsistent`](super::SchemeKind::DeltaPlusConsistent) its consistent
/// form (Sun et al. 2019, CMAME 348:912).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shifting {
    /// Shift the particles (after every step, or in every stage when consistent; on in δ⁺-SPH).
    pub enabled: bool,
    /// PST prefactor on m_j/(ρ_i + ρ_j): 1 or 2 (docs/theory.md §5.2; 2).
    pub factor: f64,
    /// PST anti-clustering coefficient R (Monaghan 2000: 0.2).
    pub r: f64,
    /// PST exponent n (Monaghan 2000: 4).
    pub n: i32,
    /// Zero shifts with |δr|/Δx above this (the seed's 0.075, iteration 3); `None` to keep all.
    pub clamp: Option<f64>,
    /// Consistent shifting: compute δu once per step (with the diffusive terms, at the step's
    /// first stage) and keep it over the RK4 stages, instead of at every stage (off).
    pub frozen_velocity: bool,
    /// Consistent shifting: cap on |δu| as a fraction of the largest particle speed (Sun et
    /// al. 2019: 1/2).
    pub velocity_cap: f64,
}

impl Default for Shifting {
    fn default() -> Self {
        Shifting {
            enabled: true,
            factor: 2.0,
            r: 0.2,
            n: 4,
            clamp: None,
            frozen_velocity: false,
            velocity_cap: 0.5,
        }
    }
}

/// WCSPH's own numbers (PySPH 1.0b2's `WCSPHScheme`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WcsphParameters {
    /// Tait exponent γ (PySPH WCSPH: 7).
    pub gamma: f64,
    /// XSPH ε (PySPH WCSPH: 0.5).
    pub xsph_eps: f64,
}

impl Default for WcsphParameters {
    fn default() -> Self {
        WcsphParameters {
            gamma: 7.0,
            xsph_eps: 0.5,
        }
    }
}

/// TVF's numbers, and EDAC's, which runs on TVF's core (PySPH 1.0b2's `TVFScheme` and
/// `EDACScheme`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TvfParameters {
    /// Background pressure of TVF and EDAC as a multiple of ρ0 c0² (PySPH taylor_green: 1).
    pub pb_factor: f64,
    /// EDAC's α_e (Ramachandran & Puri 2019: 0.5).
    pub edac_alpha: f64,
}

impl Default for TvfParameters {
    fn default() -> Self {
        TvfParameters {
            pb_factor: 1.0,
            edac_alpha: 0.5,
        }
    }
}
