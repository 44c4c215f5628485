//! The δ family's rates pass on a small 2D lattice, and the same rates by brute force from
//! docs/theory.md §3–4, shared by `terms_delta.rs` and `terms_delta_lattice.rs`.

use super::{grad_w, lattice, neighbours, pairs_of, unit_periodic, Rng};
use delfin_core::schemes::delta::{
    rates, renormalised_density_gradient, RateInputs, RateOutputs, Viscosity,
};
use delfin_core::smoothing::Uniform;
use delfin_core::vector::inverse;
use delfin_core::{Domain, WendlandC2};

pub type K = WendlandC2;
pub const N: usize = 16;
pub const DX: f64 = 1.0 / N as f64;
/// δ⁺-SPH's h = 2Δx (Sun et al. 2017 §2).
pub const H: f64 = 2.0 * DX;
pub const SUPPORT: f64 = 2.0 * H;
pub const RHO0: f64 = 1.0;
pub const C0: f64 = 10.0;
pub const NU: f64 = 0.01;

/// A fluid state on a lattice: positions, velocities, densities, pressures, volumes.
pub struct State {
    pub domain: Domain<2>,
    pub x: Vec<[f64; 2]>,
    pub u: Vec<[f64; 2]>,
    pub rho: Vec<f64>,
    pub p: Vec<f64>,
    pub volume: Vec<f64>,
}

impl State {
    /// The lattice with velocity, density and pressure from the given fields (mass ρ Δx²).
    pub fn new(
        domain: Domain<2>,
        x: Vec<[f64; 2]>,
        mut u: impl FnMut(usize, &[f64; 2]) -> [f64; 2],
        mut rho: impl FnMut(usize, &[f64; 2]) -> f64,
        mut p: impl FnMut(usize, &[f64; 2]) -> f64,
    ) -> Self {
        let u: Vec<_> = x.iter().enumerate().map(|(i, x)| u(i, x)).collect();
        let rho: Vec<_> = x.iter().enumerate().map(|(i, x)| rho(i, x)).collect();
        let p: Vec<_> = x.iter().enumerate().map(|(i, x)| p(i, x)).collect();
        // m = ρ Δx² with a random spread of masses would be as valid; V = m/ρ = Δx² here
        let volume = vec![DX * DX; x.len()];
        State {
            domain,
            x,
            u,
            rho,
            p,
            volume,
        }
    }

    /// A random perturbed periodic lattice (±`perturb` Δx) with random fields: u in ±1, ρ in
    /// ρ0 (1 ± 1 %), p in ±`p_spread` (around `p_mean`), random volumes (±10 %).
    pub fn random(seed: u64, perturb: f64, p_mean: f64, p_spread: f64) -> Self {
        let mut rng = Rng::new(seed);
        let domain = unit_periodic::<2>();
        let x = lattice(N, DX, 0.0, perturb, &mut rng, &domain);
        let n = x.len();
        let mut s = State::new(domain, x, |_, _| [0.0; 2], |_, _| RHO0, |_, _| 0.0);
        for i in 0..n {
            s.u[i] = [rng.between(-1.0, 1.0), rng.between(-1.0, 1.0)];
            s.rho[i] = RHO0 * (1.0 + rng.between(-0.01, 0.01));
            s.p[i] = p_mean + rng.between(-p_spread, p_spread);
            s.volume[i] = DX * DX * (1.0 + rng.between(-0.1, 0.1));
        }
        s
    }

    pub fn mass(&self, i: usize) -> f64 {
        self.rho[i] * self.volume[i]
    }
}

/// The switches and coefficients of one rates evaluation.
#[derive(Clone, Copy)]
pub struct Switches {
    pub rdgc: bool,
    pub tic: bool,
    pub delta: f64,
    pub body_force: [f64; 2],
}

pub const PLAIN: Switches = Switches {
    rdgc: false,
    tic: false,
    delta: 0.1,
    body_force: [0.0, 0.0],
};

/// du (pressure + body force), dρ (continuity), du (viscosity), dρ (δ-term).
pub struct Rates {
    pub du: Vec<[f64; 2]>,
    pub drho: Vec<f64>,
    pub viscous: Vec<[f64; 2]>,
    pub diffusion: Vec<f64>,
}

pub fn viscosity() -> Viscosity {
    // K = 2(d + 2) in 2D (docs/theory.md §4.2)
    Viscosity::Physical {
        k_nu: 8.0 * NU,
        rho0: RHO0,
    }
}

/// The renormalised density gradient of the state, as the scheme computes it.
pub fn gradient(s: &State) -> Vec<[f64; 2]> {
    let list = neighbours(&s.x, &s.domain, SUPPORT);
    let mut g = vec![[0.0; 2]; s.x.len()];
    renormalised_density_gradient::<K, 2, Uniform>(
        &s.domain,
        &list,
        Uniform { h: H, dx: DX },
        &s.x,
        &s.volume,
        &s.rho,
        &mut g,
        None,
    );
    g
}

/// The scheme's rates pass on the state.
pub fn evaluate(s: &State, sw: Switches) -> Rates {
    evaluate_with(s, sw, viscosity())
}

/// The scheme's rates pass on the state, with the viscous coefficient and form given.
pub fn evaluate_with(s: &State, sw: Switches, viscosity: Viscosity) -> Rates {
    let n = s.x.len();
    let list = neighbours(&s.x, &s.domain, SUPPORT);
    let grad_rho = if sw.rdgc {
        gradient(s)
    } else {
        vec![[0.0; 2]; n]
    };
    // the corrected form's fourth-moment corrections, as the scheme computes them (every
    // particle is fluid here)
    let mut correction = Vec::new();
    if viscosity.is_corrected() {
        correction = vec![[0.0; delfin_core::viscosity::MAX_QUARTICS]; n];
        delfin_core::viscosity::fourth_moment_corrections::<K, 2, Uniform>(
            &s.domain,
            &list,
            Uniform { h: H, dx: DX },
            &s.x,
            &s.volume,
            &mut correction,
        );
    }
    let inputs = RateInputs {
        domain: &s.domain,
        list: &list,
        lengths: Uniform { h: H, dx: DX },
        x: &s.x,
        u: &s.u,
        rho: &s.rho,
        p: &s.p,
        volume: &s.volume,
        grad_rho: &grad_rho,
        rdgc: sw.rdgc,
        tic: sw.tic,
        lambda: None,
        delta: sw.delta,
        c0: C0,
        viscosity,
        viscous_correction: &correction,
        shift_velocity: None,
        body_force: sw.body_force,
    };
    let mut r = Rates {
        du: vec![[0.0; 2]; n],
        drho: vec![0.0; n],
        viscous: vec![[0.0; 2]; n],
        diffusion: vec![0.0; n],
    };
    rates::<K, 2, true, Uniform>(
        &inputs,
        RateOutputs {
            du: &mut r.du,
            drho: &mut r.drho,
            diffusive_du: &mut r.viscous,
            diffusive_drho: &mut r.diffusion,
        },
    );
    r
}

/// The same four rates by brute force over all pairs, written from docs/theory.md §3–4 (the
/// gradient from its definition with an explicit inverse of L_i⁻¹).
pub fn reference(s: &State, sw: Switches) -> Rates {
    let n = s.x.len();
    let all: Vec<_> = (0..n)
        .map(|i| pairs_of(&s.x, &s.domain, i, SUPPORT))
        .collect();
    let mut grad = vec![[0.0; 2]; n];
    if sw.rdgc {
        for i in 0..n {
            let mut b = [[0.0; 2]; 2];
            let mut g = [0.0; 2];
            for &(j, r_ij, _) in &all[i] {
                let dw = grad_w::<K, 2>(&r_ij, H);
                for p in 0..2 {
                    for q in 0..2 {
                        b[p][q] += -r_ij[p] * dw[q] * s.volume[j];
                    }
                    g[p] += (s.rho[j] - s.rho[i]) * dw[p] * s.volume[j];
                }
            }
            let l = inverse(&b).unwrap();
            grad[i] = [
                l[0][0] * g[0] + l[0][1] * g[1],
                l[1][0] * g[0] + l[1][1] * g[1],
            ];
        }
    }
    let mut r = Rates {
        du: vec![[0.0; 2]; n],
        drho: vec![0.0; n],
        viscous: vec![[0.0; 2]; n],
        diffusion: vec![0.0; n],
    };
    for i in 0..n {
        let (mut div, mut psi_sum, mut pres, mut visc) = (0.0, 0.0, [0.0; 2], [0.0; 2]);
        for &(j, r_ij, r) in &all[i] {
            let dw = grad_w::<K, 2>(&r_ij, H);
            let v = s.volume[j];
            let r_ji = [-r_ij[0], -r_ij[1]];
            let u_ji = [s.u[j][0] - s.u[i][0], s.u[j][1] - s.u[i][1]];
            div += (u_ji[0] * dw[0] + u_ji[1] * dw[1]) * v;
            let correction =
                (grad[i][0] + grad[j][0]) * r_ji[0] + (grad[i][1] + grad[j][1]) * r_ji[1];
            let psi = 2.0 * (s.rho[j] - s.rho[i]) - correction;
            psi_sum += psi * (r_ji[0] * dw[0] + r_ji[1] * dw[1]) / (r * r) * v;
            let f_ij = if sw.tic && s.p[i] < 0.0 {
                s.p[j] - s.p[i]
            } else {
                s.p[j] + s.p[i]
            };
            let pi_ij = (u_ji[0] * r_ji[0] + u_ji[1] * r_ji[1]) / (r * r);
            for k in 0..2 {
                pres[k] += f_ij * dw[k] * v;
                visc[k] += pi_ij * dw[k] * v;
            }
        }
        r.drho[i] = -s.rho[i] * div;
        r.diffusion[i] = sw.delta * H * C0 * psi_sum;
        for k in 0..2 {
            r.du[i][k] = -pres[k] / s.rho[i] + sw.body_force[k];
            r.viscous[i][k] = 8.0 * NU * (RHO0 / s.rho[i]) * visc[k];
        }
    }
    r
}

/// Largest |a − b| over the particles, against the largest |b|.
pub fn mismatch(a: &[f64], b: &[f64]) -> (f64, f64) {
    let d = a
        .iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    (d, b.iter().fold(0.0f64, |m, y| m.max(y.abs())))
}

pub fn components(v: &[[f64; 2]], k: usize) -> Vec<f64> {
    v.iter().map(|a| a[k]).collect()
}
