//! Transport-velocity formulation (Adami, Hu & Adams 2013, J. Comput. Phys. 241:292) with PySPH
//! 1.0b2's `TVFScheme` semantics (equations.md §3).
//!
//! Summation density `ρ_i = m_i σ_i`, `σ_i = Σ_j W_ij` (self included); EOS `p = p0(ρ/ρ0 − 1)`;
//! pressure `a_i = −(1/m_i) Σ_j (σ_i⁻² + σ_j⁻²) p̃_ij ∇_i W_ij`,
//! `p̃_ij = (ρ_j p_i + ρ_i p_j)/(ρ_i + ρ_j)`; background pressure into the transport
//! acceleration `â_i = −(p_b/m_i) Σ_j (σ_i⁻² + σ_j⁻²) ∇_i W_ij`; viscosity
//! `(1/m_i) Σ_j (σ_i⁻² + σ_j⁻²) η̄_ij (r_ij·∇_i W_ij)/(r² + 0.01h²) u_ij`; artificial stress
//! `(1/m_i) Σ_j (σ_i⁻² + σ_j⁻²) ½(A_i + A_j)·∇_i W_ij` with `A = ρ u ⊗ (ũ − u)`.
//! Kick–drift–kick: `u += Δt/2 a; ũ = u + Δt/2 â; r += Δt ũ;` evaluate; `u += Δt/2 a`.
//!
//! Walls as in PySPH's `TVFScheme` with solids (Adami, Hu & Adams 2012, JCP 231:7057): the
//! summation density and the pressure and background-pressure terms run over fluid and ghosts;
//! the ghosts carry the Shepard-extrapolated pressure (`SolidWallPressureBC`), the density
//! `ρ0(p/p0 + 1)`, the inverse volume of their lattice, and the no-slip velocity `2u_w − ũ`
//! that the viscous term sees (`SetWallVelocity`, `SolidWallNoSlipBC`); the artificial stress
//! runs over the fluid only.

mod walls;

use super::{
    for_each_neighbour_pair, pair_geometry_x2, Counters, Image, Scheme, SchemeError,
    SchemeParameters,
};
use crate::boundary::{Boundary, Slip};
use crate::domain::Domain;
use crate::eos::EquationOfState;
use crate::kernel::Kernel;
use crate::lanes::F64x2;
use crate::neighbours::{NeighbourList, NeighbourSearch};
use crate::particles::ParticleSet;
use crate::vector::Vector;
use rayon::prelude::*;
use std::marker::PhantomData;
pub(crate) use walls::finish_loads;
use walls::WallSources;

/// Which pressure-rate law runs alongside the transport-velocity momentum equation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum PressureLaw {
    /// TVF: pressure from summation density through `p = p0(ρ/ρ0 − 1)`.
    StateEquation,
    /// EDAC: pressure evolved by its own equation, with the neighbourhood mean subtracted.
    Edac,
}

/// Transport-velocity scheme; also the core of [`super::edac::Edac`].
pub struct Tvf<K: Kernel<D>, const D: usize> {
    pub(crate) parameters: SchemeParameters,
    law: PressureLaw,
    eos: EquationOfState,
    pub(crate) search: NeighbourSearch<D>,
    sigma: Vec<f64>,
    pressure_mean: Vec<f64>,
    au: Vec<Vector<D>>,
    auhat: Vec<Vector<D>>,
    uhat: Vec<Vector<D>>,
    ap: Vec<f64>,
    scratch_vectors: Vec<Vector<D>>,
    scratch_scalars: Vec<f64>,
    sources: WallSources<D>,
    slip: Vec<Slip>,
    pub(crate) counters: Counters,
    _kernel: PhantomData<K>,
}

impl<K: Kernel<D>, const D: usize> Tvf<K, D> {
    /// A TVF scheme with the given parameters.
    pub fn new(parameters: SchemeParameters) -> Self {
        Self::with_law(parameters, PressureLaw::StateEquation)
    }

    pub(crate) fn with_law(parameters: SchemeParameters, law: PressureLaw) -> Self {
        let support = K::SUPPORT * parameters.h();
        let p0 = parameters.rho0 * parameters.c0 * parameters.c0;
        Tvf {
            parameters,
            law,
            eos: EquationOfState::Background {
                rho0: parameters.rho0,
                p0,
                b: 1.0,
            },
            search: NeighbourSearch::new(support, parameters.skin * support),
            sigma: Vec::new(),
            pressure_mean: Vec::new(),
            au: Vec::new(),
            auhat: Vec::new(),
            uhat: Vec::new(),
            ap: Vec::new(),
            scratch_vectors: Vec::new(),
            scratch_scalars: Vec::new(),
            sources: WallSources::default(),
            slip: Vec::new(),
            counters: Counters::default(),
            _kernel: PhantomData,
        }
    }

    fn count_pass(&mut self, name: &'static str, start: std::time::Instant) {
        self.counters.timed_pass(name, &self.search.list, start);
    }

    /// Summation density (and, for EDAC, the neighbourhood mean pressure), then pressure.
    fn density_pass(&mut self, fluid: &mut ParticleSet<D>, domain: &Domain<D>, walls: bool) {
        let start = std::time::Instant::now();
        let h = self.parameters.h();
        let w0 = K::value(0.0, h);
        let list = &self.search.list;
        let x = if walls {
            &self.sources.x
        } else {
            &fluid.position
        };
        let p = if walls {
            &self.sources.p
        } else {
            &fluid.pressure
        };
        let edac = self.law == PressureLaw::Edac;
        let support2 = (K::SUPPORT * h) * (K::SUPPORT * h);
        let image = Image::of(domain);
        let far = 2.0 * K::SUPPORT * h;
        let (support2, one) = (F64x2::splat(support2), F64x2::splat(1.0));
        self.sigma
            .par_iter_mut()
            .zip(self.pressure_mean.par_iter_mut())
            .enumerate()
            .for_each(|(i, (s_i, pm_i))| {
                // the self terms ride in lane 0
                let mut s = F64x2::new(w0, 0.0);
                let mut psum = F64x2::new(p[i], 0.0);
                let mut count = F64x2::new(1.0, 0.0);
                for_each_neighbour_pair(list.of(i), |a, b, pad| {
                    let (_r_ij, r2, w, _f) = pair_geometry_x2::<K, D>(
                        &image,
                        &x[i],
                        &x[a],
                        &x[b],
                        h,
                        pad.then_some(far),
                    );
                    s = s + w;
                    if edac {
                        psum = psum + r2.where_less(support2, F64x2::new(p[a], p[b]));
                        count = count + r2.where_less(support2, one);
                    }
                });
                *s_i = s.sum();
                *pm_i = psum.sum() / count.sum();
            });
        self.count_pass("density", start);
        let (sigma, eos) = (&self.sigma, self.eos);
        fluid
            .density
            .par_iter_mut()
            .zip(fluid.pressure.par_iter_mut())
            .zip(fluid.mass.par_iter())
            .enumerate()
            .for_each(|(i, ((rho, p), &m))| {
                *rho = m * sigma[i];
                if !edac {
                    *p = eos.pressure(*rho);
                }
            });
    }

    /// One evaluation: density, then momentum (and the EDAC pressure rate).
    pub(crate) fn evaluate(
        &mut self,
        fluid: &mut ParticleSet<D>,
        boundary: &mut Boundary<D>,
        domain: &Domain<D>,
        time: f64,
    ) -> Result<(), SchemeError> {
        // monomorphised on the walls, so that a run without them keeps the plain pair loop
        if boundary.is_empty() {
            self.evaluate_with::<false>(fluid, boundary, domain, time)
        } else {
            self.evaluate_with::<true>(fluid, boundary, domain, time)
        }
    }

    fn evaluate_with<const WALLS: bool>(
        &mut self,
        fluid: &mut ParticleSet<D>,
        boundary: &mut Boundary<D>,
        domain: &Domain<D>,
        time: f64,
    ) -> Result<(), SchemeError> {
        let walls = WALLS;
        let n = fluid.len();
        if walls {
            boundary.place(domain, time);
            self.sources.x[..n].copy_from_slice(&fluid.position);
            self.sources.x[n..].copy_from_slice(&boundary.ghosts.position);
        }
        let positions = if walls {
            &self.sources.x
        } else {
            &fluid.position
        };
        let start = std::time::Instant::now();
        if self.search.update(positions, domain)? {
            self.counters.neighbour_builds += 1;
            self.counters.time("neighbour lists", start);
        }
        self.counters.evaluations += 1;
        let edac = self.law == PressureLaw::Edac;
        if walls && edac {
            // PySPH's EDAC: the wall pressure first, then the fluid's mean pressure over fluid
            // and walls
            self.update_ghosts(fluid, boundary, domain);
        }
        self.density_pass(fluid, domain, walls);
        if walls {
            if edac {
                let n = fluid.len();
                self.sources.rho[..n].copy_from_slice(&fluid.density);
                self.sources.sigma[..n].copy_from_slice(&self.sigma);
            } else {
                self.update_ghosts(fluid, boundary, domain);
            }
        }
        let start = std::time::Instant::now();
        let prm = &self.parameters;
        let h = prm.h();
        let eta2 = 0.01 * h * h;
        let nu = prm.nu;
        let c2 = prm.c0 * prm.c0;
        let pb = prm.pb_factor * prm.rho0 * c2;
        let nu_edac = prm.edac_alpha * h * prm.c0 / 8.0;
        let mut g = [0.0; D];
        g.copy_from_slice(&prm.body_force[..D]);
        let list = &self.search.list;
        let (x, u, rho, p, m, sigma, uhat, u_wall) = if walls {
            let s = &self.sources;
            (&s.x, &s.u, &s.rho, &s.p, &s.m, &s.sigma, &s.uhat, &s.u_wall)
        } else {
            (
                &fluid.position,
                &fluid.velocity,
                &fluid.density,
                &fluid.pressure,
                &fluid.mass,
                &self.sigma,
                &self.uhat,
                &fluid.velocity,
            )
        };
        let pmean = &self.pressure_mean;
        let image = Image::of(domain);
        let far = 2.0 * K::SUPPORT * h;
        let z = F64x2::splat(0.0);
        let (one, two, half) = (F64x2::splat(1.0), F64x2::splat(2.0), F64x2::splat(0.5));
        let (nu2, eta2, c2, pb) = (
            F64x2::splat(nu),
            F64x2::splat(eta2),
            F64x2::splat(c2),
            F64x2::splat(pb),
        );
        let two_nu_edac = F64x2::splat(2.0 * nu_edac);
        self.au
            .par_iter_mut()
            .zip(self.auhat.par_iter_mut())
            .zip(self.ap.par_iter_mut())
            .enumerate()
            .for_each(|(i, ((au_i, auhat_i), ap_i))| {
                let (xi, ui) = (&x[i], &u[i]);
                let inv_m = 1.0 / m[i];
                let vi2 = F64x2::splat(1.0 / (sigma[i] * sigma[i]));
                let p_ref = F64x2::splat(if edac { pmean[i] } else { 0.0 });
                let mut a_i = [[z; D]; D];
                for a in 0..D {
                    for b in 0..D {
                        a_i[a][b] = F64x2::splat(rho[i] * ui[a] * (uhat[i][b] - ui[b]));
                    }
                }
                let mut u_i = [z; D];
                for k in 0..D {
                    u_i[k] = F64x2::splat(ui[k]);
                }
                let (rho_i, p_i) = (F64x2::splat(rho[i]), F64x2::splat(p[i]));
                let inv_m2 = F64x2::splat(inv_m);
                let eta_i = nu2 * rho_i;
                let mut acc = [z; D];
                let mut acc_hat = [z; D];
                let mut dp = z;
                for_each_neighbour_pair(list.of(i), |ja, jb, pad| {
                    let (r_ij, r2, _w, f) =
                        pair_geometry_x2::<K, D>(&image, xi, &x[ja], &x[jb], h, pad.then_some(far));
                    let lanes = |v: &[f64]| F64x2::new(v[ja], v[jb]);
                    let (rho_j, p_j, s_j) = (lanes(rho), lanes(p), lanes(sigma));
                    let v2 = vi2 + one / (s_j * s_j);
                    let p_tilde = (rho_j * (p_i - p_ref) + rho_i * (p_j - p_ref)) / (rho_i + rho_j);
                    let mut u_ij = [z; D];
                    let mut u_j = [z; D];
                    let mut uhat_j = [z; D];
                    for k in 0..D {
                        u_j[k] = F64x2::new(u[ja][k], u[jb][k]);
                        uhat_j[k] = F64x2::new(uhat[ja][k], uhat[jb][k]);
                        u_ij[k] = u_i[k] - u_j[k];
                    }
                    let eta_j = nu2 * rho_j;
                    let eta_sum = eta_i + eta_j;
                    // 2 η_i η_j/(η_i + η_j), zero where both vanish
                    let eta_ij = eta_sum.where_greater(z, two * eta_i * eta_j / eta_sum);
                    let x_dot_grad = f * r2;
                    let visc = v2 * eta_ij * x_dot_grad / (r2 + eta2);
                    let pres = -p_tilde * v2 * f;
                    let back = -pb * v2 * f;
                    // artificial stress ½(A_i + A_j)·∇W, A_j = ρ_j u_j ⊗ (ũ_j − u_j), over
                    // the fluid only
                    let stress = if WALLS {
                        let keep = |j: usize| if j < n { 1.0 } else { 0.0 };
                        v2 * F64x2::new(keep(ja), keep(jb))
                    } else {
                        v2
                    };
                    for a in 0..D {
                        let mut s = z;
                        for b in 0..D {
                            let a_j = rho_j * u_j[a] * (uhat_j[b] - u_j[b]);
                            s = s + half * (a_i[a][b] + a_j) * f * r_ij[b];
                        }
                        acc[a] = acc[a] + (pres * r_ij[a] + visc * u_ij[a] + stress * s);
                        acc_hat[a] = acc_hat[a] + back * r_ij[a];
                    }
                    if edac {
                        // the walls enter with their own velocity (PySPH's EDACEquation)
                        let mut u_dot = z;
                        for k in 0..D {
                            let d = if WALLS {
                                u_i[k] - F64x2::new(u_wall[ja][k], u_wall[jb][k])
                            } else {
                                u_ij[k]
                            };
                            u_dot = u_dot + d * r_ij[k];
                        }
                        let eta_e = two_nu_edac * rho_i * rho_j / (rho_i + rho_j);
                        dp = dp
                            + (rho_i / rho_j * c2 * lanes(m) * f * u_dot
                                + inv_m2 * v2 * eta_e * x_dot_grad / (r2 + eta2) * (p_i - p_j));
                    }
                });
                for k in 0..D {
                    au_i[k] = inv_m * acc[k].sum() + g[k];
                    auhat_i[k] = inv_m * acc_hat[k].sum();
                }
                *ap_i = dp.sum();
            });
        self.count_pass("rates", start);
        if walls {
            self.ghost_loads(boundary, domain, n);
        }
        Ok(())
    }

    pub(crate) fn resize(
        &mut self,
        fluid: &ParticleSet<D>,
        boundary: &Boundary<D>,
    ) -> Result<(), SchemeError> {
        let n = fluid.len();
        if boundary.has_free_bodies() {
            return Err(SchemeError::FreeBodiesUnsupported(
                self.parameters.kind.name(),
            ));
        }
        self.slip = boundary.bodies().iter().map(|b| b.slip).collect();
        let all = if boundary.is_empty() {
            0
        } else {
            n + boundary.ghosts.len()
        };
        let z = [0.0; D];
        let s = &mut self.sources;
        s.x.resize(all, z);
        s.u.resize(all, z);
        s.u_wall.resize(all, z);
        s.uhat.resize(all, z);
        s.rho.resize(all, 0.0);
        s.p.resize(all, 0.0);
        s.m.resize(all, 0.0);
        s.sigma.resize(all, 0.0);
        self.sigma.resize(n, 0.0);
        self.pressure_mean.resize(n, 0.0);
        self.au.resize(n, [0.0; D]);
        self.auhat.resize(n, [0.0; D]);
        self.ap.resize(n, 0.0);
        // PySPH 1.0b2 starts with ũ = 0, so the artificial stress of the initial evaluation is
        // −ρ u ⊗ u (a one-off start-up error that delfin reproduces for comparability).
        self.uhat.clear();
        self.uhat.resize(n, [0.0; D]);
        self.scratch_vectors.reserve(n);
        self.scratch_scalars.reserve(n);
        self.search.invalidate();
        Ok(())
    }

    /// First kick and drift: `u += Δt/2 a; ũ = u + Δt/2 â; r += Δt ũ`.
    pub(crate) fn kick_drift(&mut self, fluid: &mut ParticleSet<D>, domain: &Domain<D>, dt: f64) {
        let (au, auhat) = (&self.au, &self.auhat);
        fluid
            .position
            .par_iter_mut()
            .zip(fluid.velocity.par_iter_mut())
            .zip(self.uhat.par_iter_mut())
            .enumerate()
            .for_each(|(i, ((x, u), uh))| {
                for k in 0..D {
                    u[k] += 0.5 * dt * au[i][k];
                    uh[k] = u[k] + 0.5 * dt * auhat[i][k];
                    x[k] += dt * uh[k];
                }
                domain.wrap(x);
            });
    }

    /// Second kick `u += Δt/2 a`.
    pub(crate) fn kick(&mut self, fluid: &mut ParticleSet<D>, dt: f64) {
        let au = &self.au;
        fluid
            .velocity
            .par_iter_mut()
            .enumerate()
            .for_each(|(i, u)| {
                for k in 0..D {
                    u[k] += 0.5 * dt * au[i][k];
                }
            });
    }

    /// EDAC's stage from the saved state: `u = u⁰ + c a; ũ = u + c â; r = r⁰ + c ũ; p = p⁰ + c ṗ`.
    pub(crate) fn midpoint_update(
        &mut self,
        fluid: &mut ParticleSet<D>,
        domain: &Domain<D>,
        saved: (&[Vector<D>], &[Vector<D>], &[f64]),
        c: f64,
    ) {
        let (x0, u0, p0) = saved;
        let (au, auhat, ap) = (&self.au, &self.auhat, &self.ap);
        fluid
            .position
            .par_iter_mut()
            .zip(fluid.velocity.par_iter_mut())
            .zip(fluid.pressure.par_iter_mut().zip(self.uhat.par_iter_mut()))
            .enumerate()
            .for_each(|(i, ((x, u), (p, uh)))| {
                for k in 0..D {
                    u[k] = u0[i][k] + c * au[i][k];
                    uh[k] = u[k] + c * auhat[i][k];
                    x[k] = x0[i][k] + c * uh[k];
                }
                *p = p0[i] + c * ap[i];
                domain.wrap(x);
            });
    }

    pub(crate) fn reorder_arrays(&mut self, order: &[u32]) {
        super::gather(&mut self.au, order, &mut self.scratch_vectors);
        super::gather(&mut self.auhat, order, &mut self.scratch_vectors);
        super::gather(&mut self.uhat, order, &mut self.scratch_vectors);
        super::gather(&mut self.ap, order, &mut self.scratch_scalars);
        super::gather(&mut self.sigma, order, &mut self.scratch_scalars);
        super::gather(&mut self.pressure_mean, order, &mut self.scratch_scalars);
        self.search.invalidate();
    }

    pub(crate) fn work_bytes(&self) -> usize {
        3 * std::mem::size_of::<Vector<D>>()
            + 3 * 8
            + std::mem::size_of::<Vector<D>>()
            + 8
            + self.search.list.bytes_per_particle()
    }
}

impl<K: Kernel<D>, const D: usize> Scheme<D> for Tvf<K, D> {
    fn parameters(&self) -> &SchemeParameters {
        &self.parameters
    }

    fn initialise(
        &mut self,
        fluid: &mut ParticleSet<D>,
        boundary: &mut Boundary<D>,
        domain: &Domain<D>,
    ) -> Result<(), SchemeError> {
        self.resize(fluid, boundary)?;
        boundary.begin_step();
        self.evaluate(fluid, boundary, domain, 0.0)?;
        finish_loads(boundary);
        Ok(())
    }

    fn supports_walls(&self) -> bool {
        true
    }

    fn time_step(&self, _fluid: &ParticleSet<D>) -> f64 {
        self.parameters.pysph_time_step()
    }

    fn step(
        &mut self,
        fluid: &mut ParticleSet<D>,
        boundary: &mut Boundary<D>,
        domain: &Domain<D>,
        time: f64,
        dt: f64,
    ) -> Result<(), SchemeError> {
        self.kick_drift(fluid, domain, dt);
        boundary.begin_step();
        self.evaluate(fluid, boundary, domain, time + dt)?;
        finish_loads(boundary);
        self.kick(fluid, dt);
        Ok(())
    }

    fn reorder(&mut self, order: &[u32]) {
        self.reorder_arrays(order);
    }

    fn counters(&self) -> Counters {
        self.counters
    }

    fn neighbours(&self) -> &NeighbourList {
        &self.search.list
    }

    fn bytes_per_particle(&self) -> usize {
        self.work_bytes()
    }
}
