//! Weakly compressible SPH with PySPH 1.0b2's `WCSPHScheme` semantics (docs/theory.md §10.1).
//!
//! Monaghan (1994), J. Comput. Phys. 110:399; Morris, Fox & Zhu (1997), J. Comput. Phys. 136:214
//! for the viscous term; XSPH after Monaghan (1989). Tait EOS `p = (ρ0 c0²/γ)[(ρ/ρ0)^γ − 1]`;
//! continuity `Dρ_i/Dt = Σ_j m_j u_ij·∇_i W_ij`; momentum
//! `a_i = −Σ_j m_j (p_i/ρ_i² + p_j/ρ_j²) ∇_i W_ij + Σ_j m_j 4ν (r_ij·∇_i W_ij)/((ρ_i + ρ_j)(r² + 0.01h²)) u_ij`;
//! XSPH velocity `ẋ_i = u_i − ε Σ_j m_j u_ij W_ij / ρ̄_ij`, ρ̄_ij = (ρ_i + ρ_j)/2.
//! Integrator: PySPH's `PECIntegrator` with `WCSPHStep` — predict half a step with the previous
//! rates, evaluate, correct the full step from the saved state.
//!
//! Walls as in PySPH's `WCSPHScheme` with solids: dynamic boundary particles (Monaghan 1994;
//! Crespo et al. 2007). The ghosts move with their body, carry the wall velocity, and evolve
//! their density by continuity from the fluid, `Dρ_g/Dt = Σ_f m_f u_gf·∇_g W_gf`, integrated
//! with the fluid's steps; their pressure follows from the Tait EOS. Continuity, momentum and
//! viscosity of the fluid run over fluid and ghosts; XSPH over the fluid only.

use super::{Scheme, SchemeError, SchemeParameters, ShiftStatistics};
use crate::boundary::{finish_loads, Boundary};
use crate::context::Evaluation;
use crate::dimension::{Dim, Rotations};
use crate::domain::Domain;
use crate::eos::EquationOfState;
use crate::footprint::bytes;
use crate::integrator::{StageRates, StageTarget, Stages};
use crate::kernel::Kernel;
use crate::neighbours::NeighbourList;
use crate::pairs::{
    group_lists, padding_distance, pair_geometry, pair_geometry_wide, Group, Image,
};
use crate::particles::{gather, ParticleSet};
use crate::smoothing::{Lengths, LengthsRef};
use crate::vector::{dot, Vector};
use crate::wide::{by_groups, GroupPass, Path, Source, Steps, Wide, MAX_GROUP};
use rayon::prelude::*;
use std::marker::PhantomData;

/// WCSPH scheme.
pub struct Wcsph<K: Kernel<D>, const D: usize> {
    parameters: SchemeParameters,
    eos: EquationOfState,
    stages: Stages<D>,
    ax: Vec<Vector<D>>,
    au: Vec<Vector<D>>,
    arho: Vec<f64>,
    scratch_vectors: Vec<Vector<D>>,
    scratch_scalars: Vec<f64>,
    walls: DynamicWalls,
    _kernel: PhantomData<K>,
}

/// Dynamic boundary particles: the ghosts' density state, its value at the start of the step
/// and its rate.
#[derive(Debug, Default)]
struct DynamicWalls {
    rho: Vec<f64>,
    rho0: Vec<f64>,
    arho: Vec<f64>,
}

impl<K: Kernel<D>, const D: usize> Wcsph<K, D>
where
    Dim<D>: Rotations<D>,
{
    /// A scheme with the given parameters.
    pub fn new(parameters: SchemeParameters) -> Self {
        Wcsph {
            parameters,
            eos: EquationOfState::Tait {
                rho0: parameters.rho0,
                c0: parameters.c0,
                gamma: parameters.wcsph.gamma,
            },
            stages: Stages::default(),
            ax: Vec::new(),
            au: Vec::new(),
            arho: Vec::new(),
            scratch_vectors: Vec::new(),
            scratch_scalars: Vec::new(),
            walls: DynamicWalls::default(),
            _kernel: PhantomData,
        }
    }

    fn evaluate(
        &mut self,
        fluid: &mut ParticleSet<D>,
        boundary: &mut Boundary<D>,
        domain: &Domain<D>,
        context: &mut Evaluation<D>,
        time: f64,
    ) -> Result<(), SchemeError> {
        // monomorphised on the walls, so that a run without them keeps the plain pair loop
        let walls = context.has_ghosts();
        context.with_lengths(|context, lengths| match (walls, lengths) {
            (true, LengthsRef::Uniform(l)) => {
                self.evaluate_with::<true, _>(fluid, boundary, domain, context, l, time)
            }
            (true, LengthsRef::PerParticle(l)) => {
                self.evaluate_with::<true, _>(fluid, boundary, domain, context, l, time)
            }
            (false, LengthsRef::Uniform(l)) => {
                self.evaluate_with::<false, _>(fluid, boundary, domain, context, l, time)
            }
            (false, LengthsRef::PerParticle(l)) => {
                self.evaluate_with::<false, _>(fluid, boundary, domain, context, l, time)
            }
        })
    }

    fn evaluate_with<const WALLS: bool, L: Lengths>(
        &mut self,
        fluid: &mut ParticleSet<D>,
        boundary: &mut Boundary<D>,
        domain: &Domain<D>,
        context: &mut Evaluation<D>,
        lengths: L,
        time: f64,
    ) -> Result<(), SchemeError> {
        let eos = self.eos;
        fluid
            .pressure
            .par_iter_mut()
            .zip(fluid.density.par_iter())
            .for_each(|(p, &rho)| *p = eos.pressure(rho));
        let n = fluid.len();
        let has_walls = WALLS;
        context.prepare(fluid, boundary, domain, time)?;
        if has_walls {
            // the ghosts carry the wall velocity and their own (dynamic) density
            context.gather_fluid(fluid);
            let g = &boundary.ghosts;
            let w = &self.walls;
            let s = &mut context.sources;
            s.u[n..].copy_from_slice(&g.wall_velocity);
            s.rho[n..].copy_from_slice(&w.rho);
            for k in 0..g.len() {
                s.p[n + k] = eos.pressure(w.rho[k]);
                s.mass[n + k] = self.parameters.rho0 * g.volume[k];
            }
        }
        context.count_evaluation();
        let start = std::time::Instant::now();
        let prm = &self.parameters;
        let (nu, eps) = (prm.nu, prm.wcsph.xsph_eps);
        let mut g = [0.0; D];
        g.copy_from_slice(&prm.body_force[..D]);
        let list = context.list();
        let src = context.view(fluid);
        let (x, u, rho, p, m) = (src.x, src.u, src.rho, src.p, src.mass);
        let pass = RatesPass::<K, D, WALLS, L> {
            domain,
            list,
            lengths,
            x,
            u,
            rho,
            p,
            m,
            fluid: n,
            nu,
            eps,
            g,
            n: self.ax.len(),
            _kernel: PhantomData,
        };
        let gs = Path::active().group();
        by_groups(
            &pass,
            self.ax
                .par_chunks_mut(gs)
                .zip(self.au.par_chunks_mut(gs))
                .zip(self.arho.par_chunks_mut(gs)),
            |((ax, au), arho), r| {
                for (((ax, au), arho), r) in ax.iter_mut().zip(au).zip(arho).zip(r) {
                    (*ax, *au, *arho) = *r;
                }
            },
        );
        context.count_pass("rates", start);
        if has_walls {
            self.wall_rates(boundary, domain, context, lengths);
        }
        Ok(())
    }

    /// The ghosts' continuity rates and the loads: minus the pressure and viscous pair
    /// forces each ghost exerts on its fluid neighbours.
    fn wall_rates<L: Lengths>(
        &mut self,
        boundary: &mut Boundary<D>,
        domain: &Domain<D>,
        context: &mut Evaluation<D>,
        lengths: L,
    ) {
        let prm = &self.parameters;
        let n = context.n_fluid();
        let nu = prm.nu;
        let list = context.list();
        let s = &context.sources;
        let (x, u, density, p, m) = (&s.x, &s.u, &s.rho, &s.p, &s.mass);
        let arho = &mut self.walls.arho;
        let g = &mut boundary.ghosts;
        arho.par_iter_mut()
            .zip(g.pressure_force.par_iter_mut())
            .zip(g.viscous_force.par_iter_mut())
            .enumerate()
            .for_each(|(k, ((arho_g, fp), fv))| {
                let a = n + k;
                let (xg, ug, rho_g, p_g, m_g) = (&x[a], &u[a], density[a], p[a], m[a]);
                let pg_rho2 = p_g / (rho_g * rho_g);
                let mut drho = 0.0;
                let mut pressure = [0.0; D];
                let mut viscous = [0.0; D];
                for &i in list.of(a) {
                    let i = i as usize;
                    if i >= n {
                        continue;
                    }
                    // the ghost's continuity: ∇_g W_gi = f r_gi
                    let h = lengths.pair(a, i);
                    let eta2 = 0.01 * h * h;
                    let (r_gi, r, _w, f) = pair_geometry::<K, D>(domain, xg, &x[i], h);
                    let mut u_gi = [0.0; D];
                    for d in 0..D {
                        u_gi[d] = ug[d] - u[i][d];
                    }
                    drho += m[i] * f * dot(&u_gi, &r_gi);
                    // force on the ghost = −m_i a_i(from g); r_ig = −r_gi, u_ig = −u_gi
                    let rho_i = density[i];
                    let pres = m[i] * m_g * (p[i] / (rho_i * rho_i) + pg_rho2) * f;
                    let visc =
                        m[i] * m_g * 4.0 * nu * f * r * r / ((rho_i + rho_g) * (r * r + eta2));
                    for d in 0..D {
                        pressure[d] -= pres * r_gi[d];
                        viscous[d] -= visc * u_gi[d];
                    }
                }
                *arho_g = drho;
                *fp = pressure;
                *fv = viscous;
            });
        context.count_untimed_pass();
        boundary.sum_stage_loads(domain);
    }

    /// `y = y⁰ + c k` for the fluid (positions moving with the XSPH velocity) and the ghosts'
    /// densities.
    fn update(&mut self, fluid: &mut ParticleSet<D>, domain: &Domain<D>, c: f64) {
        let w = &mut self.walls;
        for k in 0..w.rho.len() {
            w.rho[k] = w.rho0[k] + c * w.arho[k];
        }
        let target = StageTarget {
            x: &mut fluid.position,
            u: &mut fluid.velocity,
            s: &mut fluid.density,
        };
        let rates = StageRates {
            position: Some(&self.ax),
            velocity: &self.au,
            velocity_part: None,
            scalar: &self.arho,
            scalar_part: None,
        };
        self.stages.set(target, &rates, c, domain);
    }
}

impl<K: Kernel<D>, const D: usize> Scheme<D> for Wcsph<K, D>
where
    Dim<D>: Rotations<D>,
{
    fn parameters(&self) -> &SchemeParameters {
        &self.parameters
    }

    fn resize(&mut self, n: usize, boundary: &Boundary<D>) -> Result<(), SchemeError> {
        if boundary.has_free_bodies() {
            return Err(SchemeError::FreeBodiesUnsupported(
                self.parameters.kind.name(),
            ));
        }
        let ng = boundary.ghosts.len();
        let w = &mut self.walls;
        // dynamic boundary particles start at the reference density
        w.rho.resize(ng, self.parameters.rho0);
        w.rho0.resize(ng, self.parameters.rho0);
        w.arho.resize(ng, 0.0);
        self.stages.resize(n, false);
        self.ax.resize(n, [0.0; D]);
        self.au.resize(n, [0.0; D]);
        self.arho.resize(n, 0.0);
        self.scratch_vectors.reserve(n);
        self.scratch_scalars.reserve(n);
        Ok(())
    }

    fn initialise(
        &mut self,
        fluid: &mut ParticleSet<D>,
        boundary: &mut Boundary<D>,
        domain: &Domain<D>,
        context: &mut Evaluation<D>,
    ) -> Result<(), SchemeError> {
        boundary.begin_step();
        self.evaluate(fluid, boundary, domain, context, 0.0)?;
        finish_loads(boundary);
        Ok(())
    }

    fn time_step(&self, h: f64) -> f64 {
        self.parameters.pysph_time_step(h)
    }

    fn step(
        &mut self,
        fluid: &mut ParticleSet<D>,
        boundary: &mut Boundary<D>,
        domain: &Domain<D>,
        context: &mut Evaluation<D>,
        time: f64,
        dt: f64,
    ) -> Result<(), SchemeError> {
        self.stages
            .save(&fluid.position, &fluid.velocity, &fluid.density);
        self.walls.rho0.copy_from_slice(&self.walls.rho);
        self.update(fluid, domain, 0.5 * dt);
        boundary.begin_step();
        self.evaluate(fluid, boundary, domain, context, time + 0.5 * dt)?;
        finish_loads(boundary);
        self.update(fluid, domain, dt);
        if !boundary.is_empty() {
            boundary.place(domain, time + dt);
        }
        Ok(())
    }

    fn reorder(&mut self, order: &[u32]) {
        gather(&mut self.ax, order, &mut self.scratch_vectors);
        gather(&mut self.au, order, &mut self.scratch_vectors);
        gather(&mut self.arho, order, &mut self.scratch_scalars);
    }

    /// The predictor's rates of the last evaluation and the ghosts' densities and their rates.
    fn restart_state(&self) -> Vec<f64> {
        let mut v = Vec::new();
        super::carried::push_vectors(&mut v, &self.ax);
        super::carried::push_vectors(&mut v, &self.au);
        v.extend_from_slice(&self.arho);
        v.extend_from_slice(&self.walls.rho);
        v.extend_from_slice(&self.walls.arho);
        v
    }

    fn restore_restart_state(&mut self, state: &[f64]) -> bool {
        let mut r = super::carried::Reader::new(state);
        r.vectors(&mut self.ax)
            && r.vectors(&mut self.au)
            && r.scalars(&mut self.arho)
            && r.scalars(&mut self.walls.rho)
            && r.scalars(&mut self.walls.arho)
            && r.finished()
    }

    fn shift_statistics(&self) -> Option<&ShiftStatistics> {
        None
    }

    fn bytes(&self) -> usize {
        let w = &self.walls;
        self.stages.bytes()
            + bytes(&self.ax)
            + bytes(&self.au)
            + bytes(&self.arho)
            + bytes(&self.scratch_vectors)
            + bytes(&self.scratch_scalars)
            + bytes(&w.rho)
            + bytes(&w.rho0)
            + bytes(&w.arho)
    }
}

#[cfg(test)]
pub(crate) mod tests;

/// WCSPH's rates over `n` destinations: dx/dt with XSPH, du/dt and dρ/dt.
struct RatesPass<'a, K, const D: usize, const WALLS: bool, L> {
    domain: &'a Domain<D>,
    list: &'a NeighbourList,
    lengths: L,
    x: &'a [Vector<D>],
    u: &'a [Vector<D>],
    rho: &'a [f64],
    p: &'a [f64],
    m: &'a [f64],
    /// Fluid particles (the sources past them are ghosts).
    fluid: usize,
    nu: f64,
    eps: f64,
    g: [f64; D],
    n: usize,
    _kernel: PhantomData<K>,
}

impl<K: Kernel<D>, const D: usize, const WALLS: bool, L: Lengths> GroupPass
    for RatesPass<'_, K, D, WALLS, L>
{
    type Out = (Vector<D>, Vector<D>, f64);

    #[inline(always)]
    fn group<V: Wide>(&self, first: usize) -> [Self::Out; MAX_GROUP] {
        wcsph_rates_of::<V, K, D, WALLS, L>(self, first)
    }
}

/// The WCSPH rates of destinations `first..first + V::GROUP`.
#[inline(always)]
fn wcsph_rates_of<V: Wide, K: Kernel<D>, const D: usize, const WALLS: bool, L: Lengths>(
    ps: &RatesPass<K, D, WALLS, L>,
    first: usize,
) -> [(Vector<D>, Vector<D>, f64); MAX_GROUP] {
    let (x, u, rho, p, m) = (ps.x, ps.u, ps.rho, ps.p, ps.m);
    let (lengths, n) = (ps.lengths, ps.n);
    let image = Image::<D, V>::of(ps.domain);
    let far = padding_distance::<K, D>(lengths.largest());
    let z = V::splat(0.0);
    let group = Group::<V, D>::of(first, n, &lengths, x);
    let dest = |d: usize| group.dest(d);
    let (h_i, xi) = (group.h_i, group.xi);
    let pi_rho2 = V::per_destination(|d| {
        let i = dest(d);
        p[i] / (rho[i] * rho[i])
    });
    let rho_i = V::per_destination(|d| rho[dest(d)]);
    let mut ui = [z; D];
    // the body force rides in each destination's lane 0, the sum of the pair terms in both
    let mut acc = [z; D];
    for k in 0..D {
        ui[k] = V::per_destination(|d| u[dest(d)][k]);
        let gk = ps.g[k];
        acc[k] = V::from_fn(|l| if l % 2 == 0 { gk } else { 0.0 });
    }
    let mut drho = z;
    let mut xsph = [z; D];
    let (four_nu, hundredth, minus_eps) =
        (V::splat(4.0 * ps.nu), V::splat(0.01), V::splat(-ps.eps));
    let lists = group_lists::<V>(ps.list, first, n);
    let sources = x.len();
    let (xs, us, rhos, pss, ms) = (
        Source::new(x, sources),
        Source::new(u, sources),
        Source::new(rho, sources),
        Source::new(p, sources),
        Source::new(m, sources),
    );
    for (lanes, pad) in Steps::<V, D>::of(&lists, sources) {
        let (r_ij, r2, w, f) =
            pair_geometry_wide::<K, D, L, V>(&image, &xi, &xs, &lanes, &lengths, &h_i, pad, far);
        let h = lengths.pair_wide::<V>(&h_i, &lanes.idx);
        let eta2 = hundredth * h * h;
        let uj = us.all(&lanes);
        let mut u_ij = [z; D];
        let mut u_dot_r = z;
        for k in 0..D {
            u_ij[k] = ui[k] - uj[k];
            u_dot_r = u_dot_r + u_ij[k] * r_ij[k];
        }
        let mj = ms.at(&lanes);
        let rho_j = rhos.at(&lanes);
        // ∇_i W_ij = f r_ij
        drho = drho + mj * f * u_dot_r;
        let pj_rho2 = pss.at(&lanes) / (rho_j * rho_j);
        let pressure = -mj * (pi_rho2 + pj_rho2) * f;
        let viscous = mj * four_nu * f * r2 / ((rho_i + rho_j) * (r2 + eta2));
        let mut xs = minus_eps * mj * w / (V::splat(0.5) * (rho_i + rho_j));
        if WALLS {
            // XSPH over the fluid only
            let fluid = ps.fluid;
            xs = xs * V::from_fn(|l| if lanes.idx[l] < fluid { 1.0 } else { 0.0 });
        }
        for k in 0..D {
            acc[k] = acc[k] + (pressure * r_ij[k] + viscous * u_ij[k]);
            xsph[k] = xsph[k] + xs * u_ij[k];
        }
    }
    let drho = drho.sums();
    let acc = acc.map(V::sums);
    let xsph = xsph.map(V::sums);
    std::array::from_fn(|d| {
        let i = dest(d);
        (
            std::array::from_fn(|k| u[i][k] + xsph[k][d]),
            std::array::from_fn(|k| acc[k][d]),
            drho[d],
        )
    })
}
