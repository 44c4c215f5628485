//! Scheme presets and their resolved parameters, grouped per term and per scheme
//! (`groups.rs`). Every default names its source.

mod groups;
mod kind;

pub use groups::{
    DensityDiffusion, Shifting, TimeStep, TvfParameters, ViscousParameters, WcsphParameters,
};
pub use kind::{IntegratorKind, SchemeFamily, SchemeKind, UnknownScheme};

use crate::kernel::KernelKind;

/// Fully resolved parameters of a scheme. Built from a preset by [`SchemeParameters::preset`]
/// and then adjusted field by field.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SchemeParameters {
    /// Which scheme.
    pub kind: SchemeKind,
    /// Smoothing kernel (Wendland C2, Sun et al. 2017; the seed's iterations 1–2 and PySPH's
    /// schemes: the quintic spline).
    pub kernel: KernelKind,
    /// Initial particle spacing Δx.
    pub dx: f64,
    /// Smoothing length as a multiple of Δx (Sun et al. 2017: 2; the quintic spline: 1).
    pub hdx: f64,
    /// Reference density ρ0.
    pub rho0: f64,
    /// Artificial speed of sound c0.
    pub c0: f64,
    /// Kinematic viscosity ν.
    pub nu: f64,
    /// Reference velocity U (time step and background pressure).
    pub u_ref: f64,
    /// Constant body force per unit mass.
    pub body_force: [f64; 3],
    /// Time integrator.
    pub integrator: IntegratorKind,
    /// Verlet skin as a fraction of the kernel support (0.15).
    pub skin: f64,
    /// The δ family's time step.
    pub time_step: TimeStep,
    /// The δ family's density diffusion (the δ-term).
    pub diffusion: DensityDiffusion,
    /// The δ family's viscous term.
    pub viscosity: ViscousParameters,
    /// Particle shifting (δ family).
    pub shifting: Shifting,
    /// Tensile-instability control (Sun et al. 2018, AOR 72:60, Eq. 9; on in δ⁺-SPH).
    pub tic: bool,
    /// Freeze the diffusive terms (the δ-term and the viscous term) over the RK4 stages (Sun et
    /// al. 2017 §3.3).
    pub frozen_diffusion: bool,
    /// The flow has a free surface: the δ family detects it by λ (the smallest eigenvalue of
    /// the renormalisation tensor's inverse), shifts along it only and turns
    /// tensile-instability control off next to it (docs/theory.md §6). Off for flows without
    /// one, whose results it leaves unchanged.
    pub free_surface: bool,
    /// Hold the fluid's total volume Σ m/ρ (δ family; a fluid filling a closed or periodic
    /// domain): the volume rate of the difference-form continuity is removed as a uniform
    /// relative rate in every stage (`schemes/delta/volume.rs`; docs/validation.md). Off.
    pub fixed_volume: bool,
    /// WCSPH's numbers.
    pub wcsph: WcsphParameters,
    /// TVF's and EDAC's numbers.
    pub tvf: TvfParameters,
}

/// Acoustic CFL number of the 2020 report's Euler iterations, Δt = CFL h/c0. Measured on the
/// Taylor–Green vortex at nx = 50 (docs/validation-taylor-green.md): at PySPH's step
/// `0.25 h/(c0 + U)` (CFL 0.23) forward Euler amplifies the acoustic modes and iteration 3 blows
/// up by t ≈ 1; at 0.05 it is stable and accurate.
pub const EULER_CFL: f64 = 0.05;

impl SchemeParameters {
    /// The preset for `kind` at spacing `dx`, with ρ0, c0, ν and U set by the case.
    pub fn preset(kind: SchemeKind, dx: f64, rho0: f64, c0: f64, nu: f64, u_ref: f64) -> Self {
        let base = SchemeParameters {
            kind,
            kernel: KernelKind::WendlandC2,
            dx,
            hdx: 2.0,
            rho0,
            c0,
            nu,
            u_ref,
            body_force: [0.0; 3],
            integrator: IntegratorKind::RungeKutta4,
            skin: 0.15,
            time_step: TimeStep::default(),
            diffusion: DensityDiffusion::default(),
            viscosity: ViscousParameters::default(),
            shifting: Shifting::default(),
            tic: true,
            frozen_diffusion: true,
            free_surface: false,
            fixed_volume: false,
            wcsph: WcsphParameters::default(),
            tvf: TvfParameters::default(),
        };
        let no_shifting = Shifting {
            enabled: false,
            ..base.shifting
        };
        let no_rdgc = DensityDiffusion {
            rdgc: false,
            ..base.diffusion
        };
        let euler_step = TimeStep {
            cfl: EULER_CFL,
            ..base.time_step
        };
        let reference = SchemeParameters {
            kernel: KernelKind::QuinticSpline,
            hdx: 1.0,
            shifting: no_shifting,
            tic: false,
            diffusion: no_rdgc,
            ..base
        };
        match kind {
            SchemeKind::DeltaPlus | SchemeKind::DeltaPlusConsistent => base,
            SchemeKind::DeltaSph => SchemeParameters {
                shifting: no_shifting,
                ..base
            },
            SchemeKind::Iteration1 => SchemeParameters {
                time_step: euler_step,
                kernel: KernelKind::QuinticSpline,
                hdx: 1.0,
                integrator: IntegratorKind::Euler,
                diffusion: no_rdgc,
                tic: false,
                shifting: no_shifting,
                frozen_diffusion: false,
                ..base
            },
            SchemeKind::Iteration2 => SchemeParameters {
                time_step: euler_step,
                kernel: KernelKind::QuinticSpline,
                hdx: 1.0,
                integrator: IntegratorKind::Euler,
                tic: false,
                shifting: no_shifting,
                frozen_diffusion: false,
                ..base
            },
            SchemeKind::Iteration3 => SchemeParameters {
                time_step: euler_step,
                integrator: IntegratorKind::Euler,
                tic: false,
                frozen_diffusion: false,
                shifting: Shifting {
                    clamp: Some(0.075),
                    ..base.shifting
                },
                ..base
            },
            SchemeKind::Wcsph => SchemeParameters {
                integrator: IntegratorKind::PredictorCorrector,
                ..reference
            },
            SchemeKind::Tvf => SchemeParameters {
                integrator: IntegratorKind::KickDriftKick,
                ..reference
            },
            SchemeKind::Edac => SchemeParameters {
                integrator: IntegratorKind::KickDriftKick,
                ..reference
            },
        }
    }

    /// True where the particles move with u + δu in every stage: the scheme is
    /// [`SchemeKind::DeltaPlusConsistent`] and shifting is on.
    pub fn consistent_shifting(&self) -> bool {
        self.shifting.enabled && self.kind == SchemeKind::DeltaPlusConsistent
    }

    /// Smoothing length h = hdx Δx.
    pub fn h(&self) -> f64 {
        self.hdx * self.dx
    }

    /// What the evaluation context takes from these parameters.
    pub fn evaluation_settings(&self) -> crate::context::EvaluationSettings {
        crate::context::EvaluationSettings {
            support_factor: self.kernel.support(),
            skin_fraction: self.skin,
            h: self.h(),
            dx: self.dx,
        }
    }

    /// Kernel support radius.
    pub fn support(&self) -> f64 {
        self.kernel.support() * self.h()
    }

    /// The fixed PySPH time step `min(0.25 h/(c0 + U), 0.125 h²/ν)` of the reference schemes
    /// at smoothing length `h` (the smallest of a run's).
    pub fn pysph_time_step(&self, h: f64) -> f64 {
        let mut dt = 0.25 * h / (self.c0 + self.u_ref);
        if self.nu > 0.0 {
            dt = dt.min(0.125 * h * h / self.nu);
        }
        dt
    }

    /// The equation of state that gives p from ρ, or `None` where p is a state variable (EDAC).
    pub fn equation_of_state(&self) -> Option<crate::eos::EquationOfState> {
        use crate::eos::EquationOfState;
        match self.kind.family() {
            SchemeFamily::Wcsph => Some(EquationOfState::Tait {
                rho0: self.rho0,
                c0: self.c0,
                gamma: self.wcsph.gamma,
            }),
            SchemeFamily::Tvf => Some(EquationOfState::Background {
                rho0: self.rho0,
                p0: self.rho0 * self.c0 * self.c0,
                b: 1.0,
            }),
            SchemeFamily::Edac => None,
            SchemeFamily::Delta => Some(EquationOfState::Linear {
                rho0: self.rho0,
                c0: self.c0,
            }),
        }
    }

    /// Key–value description of every parameter, for run records (the keys are those of the
    /// flat parameter list the records have always had).
    pub fn describe(&self) -> Vec<(&'static str, String)> {
        let (s, t) = (&self.shifting, &self.time_step);
        vec![
            ("scheme", self.kind.name().to_string()),
            ("kernel", self.kernel.name().to_string()),
            ("dx", format!("{}", self.dx)),
            ("hdx", format!("{}", self.hdx)),
            ("h", format!("{}", self.h())),
            ("rho0", format!("{}", self.rho0)),
            ("c0", format!("{}", self.c0)),
            ("nu", format!("{}", self.nu)),
            ("u_ref", format!("{}", self.u_ref)),
            ("integrator", self.integrator.name().to_string()),
            ("delta", format!("{}", self.diffusion.delta)),
            ("rdgc", format!("{}", self.diffusion.rdgc)),
            ("tic", format!("{}", self.tic)),
            ("frozen_diffusion", format!("{}", self.frozen_diffusion)),
            (
                "artificial_alpha",
                format!("{}", self.viscosity.artificial_alpha),
            ),
            ("shifting", format!("{}", s.enabled)),
            ("shift_factor", format!("{}", s.factor)),
            ("shift_r", format!("{}", s.r)),
            ("shift_n", format!("{}", s.n)),
            (
                "shift_clamp",
                s.clamp.map_or("none".into(), |c| format!("{c}")),
            ),
            (
                "consistent_shifting",
                format!("{}", self.consistent_shifting()),
            ),
            ("frozen_shift_velocity", format!("{}", s.frozen_velocity)),
            ("fixed_volume", format!("{}", self.fixed_volume)),
            ("viscous_term", self.viscosity.term.name().to_string()),
            ("shift_velocity_cap", format!("{}", s.velocity_cap)),
            ("cfl", format!("{}", t.cfl)),
            ("gamma", format!("{}", self.wcsph.gamma)),
            ("xsph_eps", format!("{}", self.wcsph.xsph_eps)),
            ("pb_factor", format!("{}", self.tvf.pb_factor)),
            ("edac_alpha", format!("{}", self.tvf.edac_alpha)),
            ("skin", format!("{}", self.skin)),
            ("viscous_dt_factor", format!("{}", t.viscous_factor)),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_consistent_scheme_is_delta_plus_with_consistent_shifting() {
        let p = |k| SchemeParameters::preset(k, 0.1, 1.0, 10.0, 0.01, 1.0);
        let (plus, consistent) = (p(SchemeKind::DeltaPlus), p(SchemeKind::DeltaPlusConsistent));
        assert!(consistent.consistent_shifting() && !plus.consistent_shifting());
        assert_eq!(
            SchemeParameters {
                kind: SchemeKind::DeltaPlus,
                ..consistent
            },
            plus
        );
        let mut off = consistent;
        off.shifting.enabled = false;
        assert!(!off.consistent_shifting());
    }
}
