//! The 2D Taylor–Green vortex in the form of PySPH's `taylor_green` example (docs/cases.md §9).
//!
//! Unit square, periodic both ways, U = 1, ρ0 = 1, c0 = 10 U, ν = U L / Re, b = −8π²/Re:
//! `u = −U e^{bt} cos(2πx) sin(2πy)`, `v = U e^{bt} sin(2πx) cos(2πy)`,
//! `p = −(U e^{bt})² (cos 4πx + cos 4πy)/4` (Taylor & Green 1937; docs/cases.md §9.1).

mod case;

pub use case::{TaylorGreenMonitor, ENTRY};

use crate::case::error::ParameterError;
use crate::numerics::analysis;
use delfin_core::schemes::SchemeKind;
use delfin_core::{Domain, ParticleSet, SchemeParameters, Simulation};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Parameters of the Taylor–Green case. Defaults are the 2020 report's runs (docs/cases.md §9.4) and
/// PySPH's `taylor_green` example.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TaylorGreen {
    /// Particles along each side (Δx = 1/nx). Default 50 (docs/cases.md §9.4).
    pub nx: usize,
    /// Random perturbation of the initial lattice as a fraction of Δx, in [0, 1). Default 0.
    pub perturb: f64,
    /// Reynolds number U L / ν. Default 100 (PySPH example, seed).
    pub re: f64,
    /// Final time. Default 2 (docs/cases.md §9.4).
    pub tf: f64,
    /// Time between outputs. Default 0.04 (50 outputs to t = 2).
    pub output_interval: f64,
    /// Seed of the perturbation generator (MT19937, numpy's legacy conventions). Default 1, as
    /// PySPH's example seeds numpy, so both codes start from the same particles.
    pub seed: u64,
    /// Scheme. Default δ⁺-SPH.
    #[serde(with = "crate::case::names::scheme")]
    pub scheme: SchemeKind,
    /// The PST prefactor on m_j/(ρ_i + ρ_j), 1 or 2 (default: the scheme's).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub shift_factor: Option<f64>,
    /// The δ family's acoustic CFL number (default: the scheme's).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cfl: Option<f64>,
    /// Freeze the diffusive terms over the RK4 stages (default: the scheme's).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub frozen_diffusion: Option<bool>,
    /// Consistent shifting only: compute δu once per step and keep it over the RK4 stages
    /// (default: the scheme's, every stage).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub frozen_shift_velocity: Option<bool>,
    /// Hold the fluid's total volume Σ m/ρ (δ family only; default off):
    /// `SchemeParameters::fixed_volume`, measured in docs/validation-taylor-green.md §8.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fixed_volume: Option<bool>,
    /// The viscous term's pair form, `monaghan` or `morris` (δ family only; default the
    /// scheme's, `monaghan`): `delfin_core::ViscousTerm`.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[serde(default, with = "crate::case::names::optional_viscous_term")]
    pub viscous_term: Option<delfin_core::ViscousTerm>,
}

impl Default for TaylorGreen {
    fn default() -> Self {
        TaylorGreen {
            nx: 50,
            perturb: 0.0,
            re: 100.0,
            tf: 2.0,
            output_interval: 0.04,
            seed: 1,
            scheme: SchemeKind::DeltaPlus,
            shift_factor: None,
            cfl: None,
            frozen_diffusion: None,
            frozen_shift_velocity: None,
            fixed_volume: None,
            viscous_term: None,
        }
    }
}

/// Reference velocity U.
pub const U: f64 = 1.0;
/// Reference density ρ0.
pub const RHO0: f64 = 1.0;
/// Artificial speed of sound c0 = 10 U (PySPH example).
pub const C0: f64 = 10.0;

/// One row of metrics at an output time (docs/cases.md §9.3).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Metrics {
    /// Time.
    pub t: f64,
    /// max |u|.
    pub decay: f64,
    /// U e^{bt}.
    pub decay_exact: f64,
    /// mean(| |u| − |u_e| |) / mean(|u_e|).
    pub l1: f64,
    /// | max|u| − U e^{bt} | / (U e^{bt}).
    pub linf: f64,
    /// mean(|p − p̄_local − p_e|) / max|p_e|, p̄_local the mean over r < 3Δx (PySPH's form).
    pub p_l1: f64,
    /// mean(|p − p̄ − p_e|) / max|p_e| with the global mean p̄.
    pub p_l1_global: f64,
    /// Kinetic energy ½ Σ m |u|².
    pub ke: f64,
}

impl Metrics {
    /// Column names of `metrics.csv`.
    pub const HEADER: [&'static str; 8] = [
        "t",
        "decay",
        "decay_exact",
        "l1",
        "linf",
        "p_l1",
        "p_l1_global",
        "ke",
    ];

    /// The row as numbers in [`Metrics::HEADER`] order.
    pub fn row(&self) -> Vec<f64> {
        vec![
            self.t,
            self.decay,
            self.decay_exact,
            self.l1,
            self.linf,
            self.p_l1,
            self.p_l1_global,
            self.ke,
        ]
    }
}

impl TaylorGreen {
    /// Checks every parameter, naming the first one out of range.
    pub fn validate(&self) -> Result<(), ParameterError> {
        let bad = |field, value: String, allowed| {
            Err(ParameterError {
                field,
                value,
                allowed,
            })
        };
        if self.nx < 4 || self.nx > 20_000 {
            return bad("nx", self.nx.to_string(), "an integer in [4, 20000]");
        }
        if !(self.perturb >= 0.0 && self.perturb < 1.0) {
            return bad("perturb", crate::number(self.perturb), "a number in [0, 1)");
        }
        if !(self.re > 0.0 && self.re.is_finite()) {
            return bad("re", crate::number(self.re), "a positive number");
        }
        if !(self.tf > 0.0 && self.tf.is_finite()) {
            return bad("tf", crate::number(self.tf), "a positive number");
        }
        if !(self.output_interval > 0.0 && self.output_interval.is_finite()) {
            return bad(
                "output_interval",
                crate::number(self.output_interval),
                "a positive number",
            );
        }
        crate::case::checks::check_fixed_volume(self.scheme, self.fixed_volume.unwrap_or(false))?;
        if let Some(v) = self.viscous_term {
            crate::case::checks::viscous_term(self.scheme, v)?;
        }
        if let Some(f) = self.shift_factor {
            if !(f > 0.0 && f <= 4.0) {
                return bad("shift_factor", crate::number(f), "a number in (0, 4]");
            }
        }
        if let Some(c) = self.cfl {
            if !(c > 0.0 && c <= 4.0) {
                return bad("cfl", crate::number(c), "a number in (0, 4]");
            }
        }
        Ok(())
    }

    /// The case with `kind` as its scheme (and the scheme's own defaults).
    pub fn with_scheme(&self, kind: SchemeKind) -> TaylorGreen {
        TaylorGreen {
            scheme: kind,
            shift_factor: None,
            cfl: None,
            frozen_diffusion: None,
            frozen_shift_velocity: None,
            fixed_volume: None,
            viscous_term: None,
            ..self.clone()
        }
    }

    /// The resolved parameters of the case's scheme, with its overrides.
    pub fn resolved_parameters(&self) -> Result<SchemeParameters, ParameterError> {
        let mut prm = self.scheme_parameters(self.scheme);
        if let Some(f) = self.shift_factor {
            prm.shifting.factor = f;
        }
        if let Some(c) = self.cfl {
            prm.time_step.cfl = c;
        }
        if let Some(z) = self.frozen_diffusion {
            prm.frozen_diffusion = z;
        }
        if let Some(c) = self.frozen_shift_velocity {
            prm.shifting.frozen_velocity = c;
        }
        if let Some(v) = self.fixed_volume {
            prm.fixed_volume = v;
        }
        if let Some(v) = self.viscous_term {
            prm.viscosity.term = crate::case::checks::viscous_term(prm.kind, v)?;
        }
        Ok(prm)
    }

    /// Particle spacing.
    pub fn dx(&self) -> f64 {
        1.0 / self.nx as f64
    }

    /// Kinematic viscosity ν = U L / Re.
    pub fn nu(&self) -> f64 {
        U / self.re
    }

    /// Decay rate b = −8π²/Re.
    pub fn decay_rate(&self) -> f64 {
        -8.0 * PI * PI / self.re
    }

    /// Exact velocity at `x`, time `t`.
    pub fn exact_velocity(&self, x: &[f64; 2], t: f64) -> [f64; 2] {
        let a = U * (self.decay_rate() * t).exp();
        let (sx, cx) = (2.0 * PI * x[0]).sin_cos();
        let (sy, cy) = (2.0 * PI * x[1]).sin_cos();
        [-a * cx * sy, a * sx * cy]
    }

    /// Exact pressure at `x`, time `t`.
    pub fn exact_pressure(&self, x: &[f64; 2], t: f64) -> f64 {
        let a = U * (self.decay_rate() * t).exp();
        -a * a * ((4.0 * PI * x[0]).cos() + (4.0 * PI * x[1]).cos()) / 4.0
    }

    /// The periodic unit square.
    pub fn domain(&self) -> Domain<2> {
        Domain::periodic([0.0, 0.0], [1.0, 1.0])
    }

    /// The resolved parameters of `kind` for this case.
    pub fn scheme_parameters(&self, kind: SchemeKind) -> SchemeParameters {
        SchemeParameters::preset(kind, self.dx(), RHO0, C0, self.nu(), U)
    }

    /// Initial particles: a cell-centred lattice, perturbed by a one-sided uniform shift in
    /// [0, perturb Δx) along x then y, with the exact velocity and pressure. The reference
    /// schemes start from ρ = ρ0 and m = ρ0 Δx² as PySPH does; the δ family starts from the
    /// density consistent with the exact pressure through its linear EOS, with m = ρ Δx².
    pub fn build_fluid(&self, parameters: &SchemeParameters) -> ParticleSet<2> {
        let nx = self.nx;
        let dx = self.dx();
        let n = nx * nx;
        let mut positions = Vec::with_capacity(n);
        for j in 0..nx {
            for i in 0..nx {
                positions.push([(i as f64 + 0.5) * dx, (j as f64 + 0.5) * dx]);
            }
        }
        if self.perturb > 0.0 {
            // numpy's legacy generator, as PySPH's example draws it: all x shifts, then all y
            let mut rng = crate::numerics::mersenne::Mt19937::new(self.seed as u32);
            for p in positions.iter_mut() {
                p[0] += self.perturb * dx * rng.next_f64();
            }
            for p in positions.iter_mut() {
                p[1] += self.perturb * dx * rng.next_f64();
            }
        }
        let domain = self.domain();
        let eos = parameters.equation_of_state();
        let mut fluid = ParticleSet::with_capacity(n);
        for (k, mut x) in positions.into_iter().enumerate() {
            domain.wrap(&mut x);
            let u = self.exact_velocity(&x, 0.0);
            let p = self.exact_pressure(&x, 0.0);
            // the δ family starts from the density of the exact pressure, the reference
            // schemes from ρ0 (docs/cases.md §9.2)
            let rho = match eos {
                Some(eos) if parameters.kind.is_delta_family() => eos.density(p),
                Some(_) | None => RHO0,
            };
            fluid.push(x, u, rho, p, rho * dx * dx, parameters.h(), k as u64);
        }
        fluid
    }

    /// The metrics of docs/cases.md §9.3 at the simulation's current state. Call
    /// [`Simulation::refresh_pressure`] first so that p matches ρ.
    pub fn metrics(&self, sim: &Simulation<2>) -> Metrics {
        let t = sim.time();
        let f = &sim.fluid;
        let n = f.len() as f64;
        let amplitude = U * (self.decay_rate() * t).exp();
        let mut decay: f64 = 0.0;
        let mut sum_err = 0.0;
        let mut sum_exact = 0.0;
        let mut p_exact = Vec::with_capacity(f.len());
        for (x, u) in f.position.iter().zip(&f.velocity) {
            let speed = (u[0] * u[0] + u[1] * u[1]).sqrt();
            let ue = self.exact_velocity(x, t);
            let exact_speed = (ue[0] * ue[0] + ue[1] * ue[1]).sqrt();
            decay = decay.max(speed);
            sum_err += (speed - exact_speed).abs();
            sum_exact += exact_speed;
            p_exact.push(self.exact_pressure(x, t));
        }
        let p_max = p_exact.iter().fold(0.0f64, |m, p| m.max(p.abs()));
        let local =
            analysis::neighbourhood_mean(&sim.domain, &f.position, &f.pressure, 3.0 * self.dx());
        let global = f.pressure.iter().sum::<f64>() / n;
        let mut p_local = 0.0;
        let mut p_global = 0.0;
        for k in 0..f.len() {
            p_local += (f.pressure[k] - local[k] - p_exact[k]).abs();
            p_global += (f.pressure[k] - global - p_exact[k]).abs();
        }
        Metrics {
            t,
            decay,
            decay_exact: amplitude,
            l1: sum_err / sum_exact,
            linf: (decay - amplitude).abs() / amplitude,
            p_l1: p_local / n / p_max,
            p_l1_global: p_global / n / p_max,
            ke: f.kinetic_energy(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_solution_is_divergence_free_and_satisfies_momentum() {
        // finite-difference check of the exact field against the Navier–Stokes equations
        let tg = TaylorGreen::default();
        let (x, t, e) = ([0.31, 0.77], 0.4, 1e-5);
        let u = |x: [f64; 2], t| tg.exact_velocity(&x, t);
        let d =
            |k: usize, c: usize| (u(shift(x, k, e), t)[c] - u(shift(x, k, -e), t)[c]) / (2.0 * e);
        let div = d(0, 0) + d(1, 1);
        assert!(div.abs() < 1e-8, "divergence {div}");
        let lap = |c: usize| {
            let mut s = 0.0;
            for k in 0..2 {
                s += (u(shift(x, k, e), t)[c] - 2.0 * u(x, t)[c] + u(shift(x, k, -e), t)[c])
                    / (e * e);
            }
            s
        };
        let dpdx = (tg.exact_pressure(&shift(x, 0, e), t) - tg.exact_pressure(&shift(x, 0, -e), t))
            / (2.0 * e);
        let dudt = (u(x, t + e)[0] - u(x, t - e)[0]) / (2.0 * e);
        let uu = u(x, t);
        let residual = dudt + uu[0] * d(0, 0) + uu[1] * d(1, 0) + dpdx / RHO0 - tg.nu() * lap(0);
        assert!(residual.abs() < 1e-4, "momentum residual {residual}");
    }

    fn shift(mut x: [f64; 2], k: usize, e: f64) -> [f64; 2] {
        x[k] += e;
        x
    }

    #[test]
    fn validation_names_the_field() {
        let bad = TaylorGreen {
            perturb: 1.0,
            ..Default::default()
        };
        assert_eq!(bad.validate().unwrap_err().field, "perturb");
        let bad = TaylorGreen {
            tf: 0.0,
            ..Default::default()
        };
        assert_eq!(bad.validate().unwrap_err().field, "tf");
        let bad = TaylorGreen {
            nx: 0,
            ..Default::default()
        };
        assert_eq!(bad.validate().unwrap_err().field, "nx");
        assert!(TaylorGreen::default().validate().is_ok());
    }

    #[test]
    fn perturbation_matches_pysph_initial_positions() {
        // first particles of PySPH 1.0b2's taylor_green --nx 50 --perturb 0.2 initial state
        let tg = TaylorGreen {
            nx: 50,
            perturb: 0.2,
            ..Default::default()
        };
        let f = tg.build_fluid(&tg.scheme_parameters(SchemeKind::Edac));
        let pysph = [
            [0.011668088018810297, 0.01383644807007681],
            [0.03288129797376863, 0.012213375797838082],
        ];
        for (k, x) in pysph.iter().enumerate() {
            assert!(
                (f.position[k][0] - x[0]).abs() < 1e-17 && (f.position[k][1] - x[1]).abs() < 1e-17
            );
        }
    }

    #[test]
    fn perturbation_is_one_sided_and_bounded() {
        let tg = TaylorGreen {
            nx: 20,
            perturb: 0.2,
            ..Default::default()
        };
        let prm = tg.scheme_parameters(SchemeKind::Edac);
        let f = tg.build_fluid(&prm);
        let dx = tg.dx();
        for (k, x) in f.position.iter().enumerate() {
            let (i, j) = (k % 20, k / 20);
            let sx = x[0] - (i as f64 + 0.5) * dx;
            let sy = x[1] - (j as f64 + 0.5) * dx;
            let sx = sx - sx.round(); // undo periodic wrapping
            let sy = sy - sy.round();
            assert!((0.0..0.2 * dx).contains(&sx) && (0.0..0.2 * dx).contains(&sy));
        }
    }
}
