//! The passes of one TVF (and EDAC) evaluation: summation density (EDAC: and the
//! neighbourhood mean pressure), then momentum, transport acceleration and (EDAC) the pressure
//! rate, in one pass over the pairs (docs/theory.md §10.2–10.3; the formulas are in the module header).

use super::{PressureLaw, Tvf};
use crate::boundary::Boundary;
use crate::context::Evaluation;
use crate::dimension::{Dim, Rotations};
use crate::domain::Domain;
use crate::kernel::Kernel;
use crate::neighbours::NeighbourList;
use crate::pairs::{group_lists, padding_distance, pair_geometry_wide, Group, Image};
use crate::particles::ParticleSet;
use crate::schemes::SchemeError;
use crate::smoothing::{Lengths, LengthsRef};
use crate::vector::Vector;
use crate::wide::{by_groups, GroupPass, Path, Source, Steps, Wide, MAX_GROUP};
use rayon::prelude::*;
use std::marker::PhantomData;

impl<K: Kernel<D>, const D: usize> Tvf<K, D>
where
    Dim<D>: Rotations<D>,
{
    /// Summation density (and, for EDAC, the neighbourhood mean pressure), then pressure.
    fn density_pass<L: Lengths>(
        &mut self,
        fluid: &mut ParticleSet<D>,
        domain: &Domain<D>,
        context: &mut Evaluation<D>,
        lengths: L,
    ) {
        let start = std::time::Instant::now();
        let list = context.list();
        let src = context.view(fluid);
        let (x, p) = (src.x, src.p);
        let edac = self.law == PressureLaw::Edac;
        let pass = DensityPass::<K, D, L> {
            domain,
            list,
            lengths,
            x,
            p,
            edac,
            n: self.sigma.len(),
            _kernel: PhantomData,
        };
        let g = Path::active().group();
        by_groups(
            &pass,
            self.sigma
                .par_chunks_mut(g)
                .zip(self.pressure_mean.par_chunks_mut(g)),
            |(s, pm), r| {
                for ((s, pm), r) in s.iter_mut().zip(pm.iter_mut()).zip(r) {
                    (*s, *pm) = *r;
                }
            },
        );
        context.count_pass("density", start);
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
        let walls = WALLS;
        let n = fluid.len();
        context.prepare(fluid, boundary, domain, time)?;
        context.count_evaluation();
        let edac = self.law == PressureLaw::Edac;
        if walls && edac {
            // PySPH's EDAC: the wall pressure first, then the fluid's mean pressure over fluid
            // and walls
            self.update_ghosts(fluid, boundary, domain, context, lengths);
        }
        self.density_pass(fluid, domain, context, lengths);
        if walls {
            if edac {
                context.sources.rho[..n].copy_from_slice(&fluid.density);
                self.extra.sigma[..n].copy_from_slice(&self.sigma);
            } else {
                self.update_ghosts(fluid, boundary, domain, context, lengths);
            }
        }
        let start = std::time::Instant::now();
        let prm = &self.parameters;
        let nu = prm.nu;
        let c2 = prm.c0 * prm.c0;
        let pb = prm.tvf.pb_factor * prm.rho0 * c2;
        let (edac_alpha, c0) = (prm.tvf.edac_alpha, prm.c0);
        let mut g = [0.0; D];
        g.copy_from_slice(&prm.body_force[..D]);
        let list = context.list();
        let src = context.view(fluid);
        let (x, u, rho, p, m) = (src.x, src.u, src.rho, src.p, src.mass);
        let (sigma, uhat, u_wall) = if walls {
            let s = &self.extra;
            (&s.sigma[..], &s.uhat[..], &s.u_wall[..])
        } else {
            (&self.sigma[..], &self.uhat[..], &fluid.velocity[..])
        };
        let pass = RatesPass::<K, D, WALLS, L> {
            domain,
            list,
            lengths,
            x,
            u,
            rho,
            p,
            m,
            sigma,
            uhat,
            u_wall,
            pmean: &self.pressure_mean,
            edac,
            fluid: n,
            nu,
            c2,
            pb,
            edac_alpha,
            c0,
            g,
            n: self.au.len(),
            _kernel: PhantomData,
        };
        let gs = Path::active().group();
        by_groups(
            &pass,
            self.au
                .par_chunks_mut(gs)
                .zip(self.auhat.par_chunks_mut(gs))
                .zip(self.ap.par_chunks_mut(gs)),
            |((au, auhat), ap), r| {
                for (((au, auhat), ap), r) in au.iter_mut().zip(auhat).zip(ap).zip(r) {
                    (*au, *auhat, *ap) = *r;
                }
            },
        );
        context.count_pass("rates", start);
        if walls {
            self.ghost_loads(fluid, boundary, domain, context, lengths);
        }
        Ok(())
    }
}

/// The summation density (and EDAC's neighbourhood mean pressure) over `n` destinations.
struct DensityPass<'a, K, const D: usize, L> {
    domain: &'a Domain<D>,
    list: &'a NeighbourList,
    lengths: L,
    x: &'a [Vector<D>],
    p: &'a [f64],
    edac: bool,
    n: usize,
    _kernel: PhantomData<K>,
}

impl<K: Kernel<D>, const D: usize, L: Lengths> GroupPass for DensityPass<'_, K, D, L> {
    type Out = (f64, f64);

    #[inline(always)]
    fn group<V: Wide>(&self, first: usize) -> [(f64, f64); MAX_GROUP] {
        let image = Image::<D, V>::of(self.domain);
        let (lengths, x, p, n) = (self.lengths, self.x, self.p, self.n);
        let far = padding_distance::<K, D>(lengths.largest());
        let (support, one) = (V::splat(K::SUPPORT), V::splat(1.0));
        let group = Group::<V, D>::of(first, n, &lengths, x);
        let dest = |d: usize| group.dest(d);
        let (h_i, xi) = (group.h_i, group.xi);
        // the self terms ride in each destination's lane 0
        let own =
            |v: &dyn Fn(usize) -> f64| V::from_fn(|l| if l % 2 == 0 { v(l / 2) } else { 0.0 });
        let mut s = own(&|d| K::value(0.0, h_i[d]));
        let mut psum = own(&|d| p[dest(d)]);
        let mut count = own(&|_| 1.0);
        let lists = group_lists::<V>(self.list, first, n);
        let sources = x.len();
        let (xs, ps) = (Source::new(x, sources), Source::new(p, sources));
        for (lanes, pad) in Steps::<V, D>::of(&lists, sources) {
            let (_r_ij, r2, w, _f) = pair_geometry_wide::<K, D, L, V>(
                &image, &xi, &xs, &lanes, &lengths, &h_i, pad, far,
            );
            s = s + w;
            if self.edac {
                let reach = support * lengths.pair_wide::<V>(&h_i, &lanes.idx);
                let support2 = reach * reach;
                psum = psum + r2.where_less(support2, ps.at(&lanes));
                count = count + r2.where_less(support2, one);
            }
        }
        let (s, psum, count) = (s.sums(), psum.sums(), count.sums());
        std::array::from_fn(|d| (s[d], psum[d] / count[d]))
    }
}

/// TVF's (and EDAC's) momentum, transport acceleration and pressure rate over `n`
/// destinations.
struct RatesPass<'a, K, const D: usize, const WALLS: bool, L> {
    domain: &'a Domain<D>,
    list: &'a NeighbourList,
    lengths: L,
    x: &'a [Vector<D>],
    u: &'a [Vector<D>],
    rho: &'a [f64],
    p: &'a [f64],
    m: &'a [f64],
    sigma: &'a [f64],
    uhat: &'a [Vector<D>],
    u_wall: &'a [Vector<D>],
    pmean: &'a [f64],
    edac: bool,
    /// Fluid particles (the sources past them are ghosts).
    fluid: usize,
    nu: f64,
    c2: f64,
    pb: f64,
    edac_alpha: f64,
    c0: f64,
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
        tvf_rates_of::<V, K, D, WALLS, L>(self, first)
    }
}

/// The TVF rates of destinations `first..first + V::GROUP`.
#[inline(always)]
fn tvf_rates_of<V: Wide, K: Kernel<D>, const D: usize, const WALLS: bool, L: Lengths>(
    ps: &RatesPass<K, D, WALLS, L>,
    first: usize,
) -> [(Vector<D>, Vector<D>, f64); MAX_GROUP] {
    let (x, u, rho, p, m) = (ps.x, ps.u, ps.rho, ps.p, ps.m);
    let (sigma, uhat, u_wall, pmean) = (ps.sigma, ps.uhat, ps.u_wall, ps.pmean);
    let (lengths, n, edac) = (ps.lengths, ps.n, ps.edac);
    let image = Image::<D, V>::of(ps.domain);
    let far = padding_distance::<K, D>(lengths.largest());
    let z = V::splat(0.0);
    let (one, two, half) = (V::splat(1.0), V::splat(2.0), V::splat(0.5));
    let (nu2, c2, pb) = (V::splat(ps.nu), V::splat(ps.c2), V::splat(ps.pb));
    let hundredth = V::splat(0.01);
    let group = Group::<V, D>::of(first, n, &lengths, x);
    let dest = |d: usize| group.dest(d);
    let (h_i, xi) = (group.h_i, group.xi);
    // ν_e = α_e h c0 / 8 at the particle's own h
    let two_nu_edac = V::per_destination(|d| 2.0 * (ps.edac_alpha * h_i[d] * ps.c0 / 8.0));
    let inv_m = |d: usize| 1.0 / m[dest(d)];
    let vi2 = V::per_destination(|d| 1.0 / (sigma[dest(d)] * sigma[dest(d)]));
    let p_ref = V::per_destination(|d| if edac { pmean[dest(d)] } else { 0.0 });
    let mut a_i = [[z; D]; D];
    for a in 0..D {
        for b in 0..D {
            a_i[a][b] = V::per_destination(|d| {
                let i = dest(d);
                rho[i] * u[i][a] * (uhat[i][b] - u[i][b])
            });
        }
    }
    let mut u_i = [z; D];
    for k in 0..D {
        u_i[k] = V::per_destination(|d| u[dest(d)][k]);
    }
    let rho_i = V::per_destination(|d| rho[dest(d)]);
    let p_i = V::per_destination(|d| p[dest(d)]);
    let inv_m2 = V::per_destination(inv_m);
    let eta_i = nu2 * rho_i;
    let mut acc = [z; D];
    let mut acc_hat = [z; D];
    let mut dp = z;
    let lists = group_lists::<V>(ps.list, first, n);
    let sources = x.len();
    let (xs, us, uhats, rhos, pss, sigmas) = (
        Source::new(x, sources),
        Source::new(u, sources),
        Source::new(uhat, sources),
        Source::new(rho, sources),
        Source::new(p, sources),
        Source::new(sigma, sources),
    );
    let walls = (WALLS && edac).then(|| Source::new(u_wall, sources));
    let masses = edac.then(|| Source::new(m, sources));
    for (lanes, pad) in Steps::<V, D>::of(&lists, sources) {
        let (r_ij, r2, _w, f) =
            pair_geometry_wide::<K, D, L, V>(&image, &xi, &xs, &lanes, &lengths, &h_i, pad, far);
        let h = lengths.pair_wide::<V>(&h_i, &lanes.idx);
        let eta2 = hundredth * h * h;
        let (rho_j, p_j, s_j) = (rhos.at(&lanes), pss.at(&lanes), sigmas.at(&lanes));
        let v2 = vi2 + one / (s_j * s_j);
        let p_tilde = (rho_j * (p_i - p_ref) + rho_i * (p_j - p_ref)) / (rho_i + rho_j);
        let u_j = us.all(&lanes);
        let uhat_j = uhats.all(&lanes);
        let mut u_ij = [z; D];
        for k in 0..D {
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
        // artificial stress ½(A_i + A_j)·∇W, A_j = ρ_j u_j ⊗ (ũ_j − u_j), over the fluid only
        let stress = if WALLS {
            let fluid = ps.fluid;
            v2 * V::from_fn(|l| if lanes.idx[l] < fluid { 1.0 } else { 0.0 })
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
            let uw = walls.as_ref().map(|w| w.all(&lanes));
            for k in 0..D {
                let d = match &uw {
                    Some(uw) => u_i[k] - uw[k],
                    None => u_ij[k],
                };
                u_dot = u_dot + d * r_ij[k];
            }
            let eta_e = two_nu_edac * rho_i * rho_j / (rho_i + rho_j);
            let m_j = masses.as_ref().expect("masses").at(&lanes);
            dp = dp
                + (rho_i / rho_j * c2 * m_j * f * u_dot
                    + inv_m2 * v2 * eta_e * x_dot_grad / (r2 + eta2) * (p_i - p_j));
        }
    }
    let acc = acc.map(V::sums);
    let acc_hat = acc_hat.map(V::sums);
    let dp = dp.sums();
    std::array::from_fn(|d| {
        let inv_m = inv_m(d);
        (
            std::array::from_fn(|k| inv_m * acc[k][d] + ps.g[k]),
            std::array::from_fn(|k| inv_m * acc_hat[k][d]),
            dp[d],
        )
    })
}
