//! The passes of one TVF (and EDAC) evaluation: summation density (EDAC: and the
//! neighbourhood mean pressure), then momentum, transport acceleration and (EDAC) the pressure
//! rate, in one pass over the pairs (docs/theory.md §10.2–10.3; the formulas are in the module header).

use super::{PressureLaw, Tvf};
use crate::boundary::Boundary;
use crate::context::Evaluation;
use crate::dimension::{Dim, Rotations};
use crate::domain::Domain;
use crate::kernel::Kernel;
use crate::lanes::F64x2;
use crate::pairs::{for_each_neighbour_pair, padding_distance, pair_geometry_x2, Image};
use crate::particles::ParticleSet;
use crate::schemes::SchemeError;
use crate::smoothing::{Lengths, LengthsRef};
use rayon::prelude::*;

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
        let image = Image::of(domain);
        let far = padding_distance::<K, D>(lengths.largest());
        let (support, one) = (F64x2::splat(K::SUPPORT), F64x2::splat(1.0));
        self.sigma
            .par_iter_mut()
            .zip(self.pressure_mean.par_iter_mut())
            .enumerate()
            .for_each(|(i, (s_i, pm_i))| {
                let h_i = lengths.of(i);
                let w0 = K::value(0.0, h_i);
                // the self terms ride in lane 0
                let mut s = F64x2::new(w0, 0.0);
                let mut psum = F64x2::new(p[i], 0.0);
                let mut count = F64x2::new(1.0, 0.0);
                for_each_neighbour_pair(list.of(i), |a, b, pad| {
                    let h = lengths.pair_lanes(h_i, a, b);
                    let (_r_ij, r2, w, _f) = pair_geometry_x2::<K, D, L>(
                        &image,
                        &x[i],
                        &x[a],
                        &x[b],
                        h,
                        pad.then_some(far),
                    );
                    s = s + w;
                    if edac {
                        let reach = support * L::lanes(h);
                        let support2 = reach * reach;
                        psum = psum + r2.where_less(support2, F64x2::new(p[a], p[b]));
                        count = count + r2.where_less(support2, one);
                    }
                });
                *s_i = s.sum();
                *pm_i = psum.sum() / count.sum();
            });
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
        let pmean = &self.pressure_mean;
        let image = Image::of(domain);
        let far = padding_distance::<K, D>(lengths.largest());
        let z = F64x2::splat(0.0);
        let (one, two, half) = (F64x2::splat(1.0), F64x2::splat(2.0), F64x2::splat(0.5));
        let (nu2, c2, pb) = (F64x2::splat(nu), F64x2::splat(c2), F64x2::splat(pb));
        let hundredth = F64x2::splat(0.01);
        self.au
            .par_iter_mut()
            .zip(self.auhat.par_iter_mut())
            .zip(self.ap.par_iter_mut())
            .enumerate()
            .for_each(|(i, ((au_i, auhat_i), ap_i))| {
                let (xi, ui) = (&x[i], &u[i]);
                let h_i = lengths.of(i);
                // ν_e = α_e h c0 / 8 at the particle's own h
                let nu_edac = edac_alpha * h_i * c0 / 8.0;
                let two_nu_edac = F64x2::splat(2.0 * nu_edac);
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
                    let h = lengths.pair_lanes(h_i, ja, jb);
                    let (r_ij, r2, _w, f) = pair_geometry_x2::<K, D, L>(
                        &image,
                        xi,
                        &x[ja],
                        &x[jb],
                        h,
                        pad.then_some(far),
                    );
                    let h = L::lanes(h);
                    let eta2 = hundredth * h * h;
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
        context.count_pass("rates", start);
        if walls {
            self.ghost_loads(fluid, boundary, domain, context, lengths);
        }
        Ok(())
    }
}
