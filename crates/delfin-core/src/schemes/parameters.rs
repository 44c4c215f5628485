//! Scheme presets and their resolved parameters. Every default names its source.

use crate::kernel::KernelKind;

/// The schemes delfin implements, selectable by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SchemeKind {
    /// δ⁺-SPH (Sun et al. 2017): Wendland C2, RK4, RDGC, TIC, particle shifting.
    DeltaPlus,
    /// δ⁺-SPH with consistent shifting (Sun, Colagrossi, Marrone, Antuono & Zhang 2019): the
    /// particles move with u + δu and continuity and momentum gain the quasi-Lagrangian terms.
    DeltaPlusConsistent,
    /// δ-SPH: δ⁺-SPH without shifting.
    DeltaSph,
    /// Seed iteration 1: quintic spline, Euler, continuity without RDGC.
    Iteration1,
    /// Seed iteration 2: iteration 1 with the renormalised density gradient (RDGC).
    Iteration2,
    /// Seed iteration 3: Wendland C2, Euler, RDGC and particle shifting.
    Iteration3,
    /// Weakly compressible SPH with PySPH's `WCSPHScheme` semantics.
    Wcsph,
    /// Transport-velocity formulation (Adami, Hu & Adams 2013), PySPH's `TVFScheme`.
    Tvf,
    /// Entropically damped artificial compressibility (Ramachandran & Puri 2019), PySPH's `EDACScheme`.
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
            SchemeKind::names().join(", ")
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

    /// True for the δ-SPH family.
    pub fn is_delta_family(self) -> bool {
        match self {
            SchemeKind::DeltaPlus
            | SchemeKind::DeltaPlusConsistent
            | SchemeKind::DeltaSph
            | SchemeKind::Iteration1
            | SchemeKind::Iteration2
            | SchemeKind::Iteration3 => true,
            SchemeKind::Wcsph | SchemeKind::Tvf | SchemeKind::Edac => false,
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
    /// Forward Euler (the seed's iterations).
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

/// Fully resolved parameters of a scheme. Built from a preset by [`SchemeParameters::preset`]
/// and then adjusted field by field.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SchemeParameters {
    /// Which scheme.
    pub kind: SchemeKind,
    /// Smoothing kernel.
    pub kernel: KernelKind,
    /// Initial particle spacing Δx.
    pub dx: f64,
    /// Smoothing length as a multiple of Δx.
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
    /// δ-SPH diffusion coefficient δ (Antuono et al. 2010: 0.1).
    pub delta: f64,
    /// Renormalised density gradient in the δ-term (Antuono et al. 2010).
    pub rdgc: bool,
    /// Tensile-instability control (Sun et al. 2018, Eq. 9).
    pub tic: bool,
    /// Freeze the diffusive terms over the RK4 stages (Sun et al. 2017 §3.3).
    pub frozen_diffusion: bool,
    /// Artificial viscosity α used in place of Kν when ν = 0 (Sun et al. 2017: 0.01).
    pub artificial_alpha: f64,
    /// Apply the particle shifting technique after every step.
    pub shifting: bool,
    /// The flow has a free surface: the δ family detects it by λ (the smallest eigenvalue of
    /// the renormalisation tensor's inverse), shifts along it only and turns
    /// tensile-instability control off next to it (equations.md §2). Off for flows without
    /// one, whose results it leaves unchanged.
    pub free_surface: bool,
    /// PST prefactor on m_j/(ρ_i + ρ_j): 1 or 2 (equations.md §2, ambiguity settled in docs).
    pub shift_factor: f64,
    /// PST anti-clustering coefficient R (Monaghan 2000: 0.2).
    pub shift_r: f64,
    /// PST exponent n (Monaghan 2000: 4).
    pub shift_n: i32,
    /// Zero shifts with |δr|/Δx above this (the seed's 0.075); `None` to keep all.
    pub shift_clamp: Option<f64>,
    /// Consistent shifting (Sun, Colagrossi, Marrone, Antuono & Zhang 2019, CMAME 348:912;
    /// equations.md §2): the particles move with u + δu in every stage and continuity and
    /// momentum gain the quasi-Lagrangian terms, instead of the positions being shifted after
    /// each step. Needs `shifting`.
    pub consistent_shifting: bool,
    /// Consistent shifting: compute δu once per step (with the diffusive terms, at the step's
    /// first stage) and keep it over the RK4 stages, instead of at every stage.
    pub frozen_shift_velocity: bool,
    /// Hold the fluid's total volume Σ m/ρ (δ family; a fluid filling a closed or periodic
    /// domain): the volume rate of the difference-form continuity is removed as a uniform
    /// relative rate in every stage (`schemes/delta/volume.rs`; docs/validation.md).
    pub fixed_volume: bool,
    /// The pair form of the physical viscous term (δ family; `viscosity.rs`).
    pub viscous_term: crate::viscosity::ViscousTerm,
    /// Cap on |δu| as a fraction of the largest particle speed (consistent shifting; Sun et
    /// al. 2019: 1/2).
    pub shift_velocity_cap: f64,
    /// Acoustic CFL number of the δ family, Δt ≤ CFL h / c0 (Sun et al. 2017: 1.5 for RK4).
    pub cfl: f64,
    /// Tait exponent γ (PySPH WCSPH: 7).
    pub gamma: f64,
    /// XSPH ε (PySPH WCSPH: 0.5).
    pub xsph_eps: f64,
    /// Background pressure of TVF/EDAC as a multiple of ρ0 c0² (PySPH taylor_green: 1).
    pub pb_factor: f64,
    /// EDAC α_e (Ramachandran & Puri 2019: 0.5).
    pub edac_alpha: f64,
    /// Verlet skin as a fraction of the kernel support.
    pub skin: f64,
    /// Viscous time-step factor C in `Δt ≤ C h²/ν` (δ family). Sun et al. 2017 give 0.125. With
    /// no-slip ghost walls the mirrored velocity `2u_w − ũ` doubles the viscous coupling of the
    /// first fluid rows, and 0.125 gives a step-to-step oscillation there (measured on the
    /// Poiseuille flow); wall cases use 0.0625.
    pub viscous_dt_factor: f64,
}

/// Acoustic CFL number of the Euler-integrated seed iterations, Δt = CFL h/c0. Measured on the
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
            delta: 0.1,
            rdgc: true,
            tic: true,
            frozen_diffusion: true,
            artificial_alpha: 0.01,
            shifting: true,
            free_surface: false,
            shift_factor: 2.0,
            shift_r: 0.2,
            shift_n: 4,
            shift_clamp: None,
            consistent_shifting: false,
            frozen_shift_velocity: false,
            fixed_volume: false,
            viscous_term: crate::viscosity::ViscousTerm::Monaghan,
            shift_velocity_cap: 0.5,
            cfl: 1.5,
            gamma: 7.0,
            xsph_eps: 0.5,
            pb_factor: 1.0,
            edac_alpha: 0.5,
            skin: 0.15,
            viscous_dt_factor: 0.125,
        };
        let reference = SchemeParameters {
            kernel: KernelKind::QuinticSpline,
            hdx: 1.0,
            shifting: false,
            tic: false,
            rdgc: false,
            ..base
        };
        match kind {
            SchemeKind::DeltaPlus => base,
            SchemeKind::DeltaPlusConsistent => SchemeParameters {
                consistent_shifting: true,
                ..base
            },
            SchemeKind::DeltaSph => SchemeParameters {
                shifting: false,
                ..base
            },
            SchemeKind::Iteration1 => SchemeParameters {
                cfl: EULER_CFL,
                kernel: KernelKind::QuinticSpline,
                hdx: 1.0,
                integrator: IntegratorKind::Euler,
                rdgc: false,
                tic: false,
                shifting: false,
                frozen_diffusion: false,
                ..base
            },
            SchemeKind::Iteration2 => SchemeParameters {
                cfl: EULER_CFL,
                kernel: KernelKind::QuinticSpline,
                hdx: 1.0,
                integrator: IntegratorKind::Euler,
                tic: false,
                shifting: false,
                frozen_diffusion: false,
                ..base
            },
            SchemeKind::Iteration3 => SchemeParameters {
                cfl: EULER_CFL,
                integrator: IntegratorKind::Euler,
                tic: false,
                frozen_diffusion: false,
                shift_clamp: Some(0.075),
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
        match self.kind {
            SchemeKind::Wcsph => Some(EquationOfState::Tait {
                rho0: self.rho0,
                c0: self.c0,
                gamma: self.gamma,
            }),
            SchemeKind::Tvf => Some(EquationOfState::Background {
                rho0: self.rho0,
                p0: self.rho0 * self.c0 * self.c0,
                b: 1.0,
            }),
            SchemeKind::Edac => None,
            SchemeKind::DeltaPlus
            | SchemeKind::DeltaPlusConsistent
            | SchemeKind::DeltaSph
            | SchemeKind::Iteration1
            | SchemeKind::Iteration2
            | SchemeKind::Iteration3 => Some(EquationOfState::Linear {
                rho0: self.rho0,
                c0: self.c0,
            }),
        }
    }

    /// Key–value description of every parameter, for run records.
    pub fn describe(&self) -> Vec<(&'static str, String)> {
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
            ("delta", format!("{}", self.delta)),
            ("rdgc", format!("{}", self.rdgc)),
            ("tic", format!("{}", self.tic)),
            ("frozen_diffusion", format!("{}", self.frozen_diffusion)),
            ("artificial_alpha", format!("{}", self.artificial_alpha)),
            ("shifting", format!("{}", self.shifting)),
            ("shift_factor", format!("{}", self.shift_factor)),
            ("shift_r", format!("{}", self.shift_r)),
            ("shift_n", format!("{}", self.shift_n)),
            (
                "shift_clamp",
                self.shift_clamp.map_or("none".into(), |c| format!("{c}")),
            ),
            (
                "consistent_shifting",
                format!("{}", self.consistent_shifting),
            ),
            (
                "frozen_shift_velocity",
                format!("{}", self.frozen_shift_velocity),
            ),
            ("fixed_volume", format!("{}", self.fixed_volume)),
            ("viscous_term", self.viscous_term.name().to_string()),
            ("shift_velocity_cap", format!("{}", self.shift_velocity_cap)),
            ("cfl", format!("{}", self.cfl)),
            ("gamma", format!("{}", self.gamma)),
            ("xsph_eps", format!("{}", self.xsph_eps)),
            ("pb_factor", format!("{}", self.pb_factor)),
            ("edac_alpha", format!("{}", self.edac_alpha)),
            ("skin", format!("{}", self.skin)),
            ("viscous_dt_factor", format!("{}", self.viscous_dt_factor)),
        ]
    }
}
