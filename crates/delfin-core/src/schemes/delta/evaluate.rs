//! One right-hand-side evaluation of the δ family, in the order the module header gives.

use super::rates::{rates, RateInputs, RateOutputs};
use super::renormalisation::renormalised_density_gradient;
use super::volume::hold_volume;
use super::DeltaSph;
use crate::boundary::{ghost_loads, take_up_pressure_changes, Boundary, LoadInputs};
use crate::context::Evaluation;
use crate::dimension::{Dim, Rotations};
use crate::domain::Domain;
use crate::kernel::Kernel;
use crate::particles::ParticleSet;
use crate::schemes::SchemeError;
use crate::smoothing::{Lengths, LengthsRef};
use crate::viscosity::{fourth_moment_corrections, Viscosity};
use rayon::prelude::*;
use std::time::Instant;

impl<K: Kernel<D>, const D: usize> DeltaSph<K, D>
where
    Dim<D>: Rotations<D>,
{
    /// One right-hand-side evaluation at the fluid's current state and time `time`. With
    /// `diffuse`, the diffusive terms are recomputed; otherwise the stored (frozen) ones are kept.
    pub(super) fn evaluate(
        &mut self,
        fluid: &mut ParticleSet<D>,
        boundary: &mut Boundary<D>,
        domain: &Domain<D>,
        context: &mut Evaluation<D>,
        time: f64,
        diffuse: bool,
    ) -> Result<(), SchemeError> {
        context.with_lengths(|context, lengths| match lengths {
            LengthsRef::Uniform(l) => {
                self.evaluate_with(fluid, boundary, domain, context, l, time, diffuse)
            }
            LengthsRef::PerParticle(l) => {
                self.evaluate_with(fluid, boundary, domain, context, l, time, diffuse)
            }
        })
    }

    /// The viscous coefficient and pair form of the pair terms (docs/theory.md §4.2–4.4).
    pub(super) fn viscosity(&self) -> Viscosity {
        let prm = &self.parameters;
        Viscosity::new(
            prm.viscosity.term,
            D,
            prm.nu,
            prm.rho0,
            prm.viscosity.artificial_alpha,
            prm.c0,
        )
    }

    #[allow(clippy::too_many_arguments)]
    fn evaluate_with<L: Lengths>(
        &mut self,
        fluid: &mut ParticleSet<D>,
        boundary: &mut Boundary<D>,
        domain: &Domain<D>,
        context: &mut Evaluation<D>,
        lengths: L,
        time: f64,
        diffuse: bool,
    ) -> Result<(), SchemeError> {
        context.count_evaluation();
        let n = fluid.len();
        let eos = self.eos;
        fluid
            .pressure
            .par_iter_mut()
            .zip(self.volume[..n].par_iter_mut())
            .zip(fluid.density.par_iter().zip(fluid.mass.par_iter()))
            .for_each(|((p, v), (&rho, &m))| {
                *p = eos.pressure(rho);
                *v = m / rho;
            });
        context.prepare(fluid, boundary, domain, time)?;
        context.gather_fluid(fluid);
        let walls = context.has_ghosts();
        if walls {
            self.update_ghosts(boundary, domain, context, lengths);
        }
        let viscosity = self.viscosity();
        let prm = &self.parameters;
        let rdgc = diffuse && prm.diffusion.rdgc;
        let surface = prm.free_surface;
        let src = context.view(fluid);
        let list = context.list();
        if rdgc || (diffuse && surface) {
            let start = Instant::now();
            renormalised_density_gradient::<K, D, L>(
                domain,
                list,
                lengths,
                src.x,
                &self.volume,
                src.rho,
                &mut self.grad_rho[..n],
                surface.then(|| &mut self.lambda[..n]),
            );
            context.count_pass("density gradient", start);
        }
        let consistent = prm.consistent_shifting();
        if consistent {
            // δu is recomputed with the diffusive terms when it is frozen over the stages
            let recompute = diffuse || !prm.shifting.frozen_velocity;
            self.shift_velocity(fluid, boundary, domain, context, lengths, recompute);
        }
        if diffuse && viscosity.is_corrected() {
            let start = Instant::now();
            fourth_moment_corrections::<K, D, L>(
                domain,
                context.list(),
                lengths,
                context.view(fluid).x,
                &self.volume,
                &mut self.viscous_correction[..n],
            );
            context.count_pass("viscous corrections", start);
        }
        let prm = &self.parameters;
        let src = context.view(fluid);
        let list = context.list();
        let mut body_force = [0.0; D];
        body_force.copy_from_slice(&prm.body_force[..D]);
        let inputs = RateInputs {
            domain,
            list,
            lengths,
            x: src.x,
            u: src.u,
            rho: src.rho,
            p: src.p,
            volume: &self.volume,
            grad_rho: &self.grad_rho,
            rdgc,
            tic: prm.tic,
            lambda: surface.then(|| &self.lambda[..n]),
            delta: prm.diffusion.delta,
            c0: prm.c0,
            viscosity,
            viscous_correction: &self.viscous_correction,
            shift_velocity: consistent.then_some(&self.shift_velocity[..]),
            body_force,
        };
        let outputs = RateOutputs {
            du: &mut self.du,
            drho: &mut self.drho,
            diffusive_du: &mut self.diffusive_du,
            diffusive_drho: &mut self.diffusive_drho,
        };
        let start = Instant::now();
        if diffuse {
            rates::<K, D, true, L>(&inputs, outputs);
            context.count_pass("rates, diffusive", start);
        } else {
            rates::<K, D, false, L>(&inputs, outputs);
            context.count_pass("rates, frozen", start);
        }
        if prm.fixed_volume {
            hold_volume(
                &fluid.density,
                &fluid.mass,
                &mut self.drho,
                &self.diffusive_drho,
            );
        }
        let prm = &self.parameters;
        if walls {
            boundary.update_load_references(prm.tic);
            // the loads pass's inputs, built twice: the counters are updated between
            macro_rules! load_inputs {
                () => {{
                    let src = context.view(fluid);
                    LoadInputs {
                        domain,
                        list: context.list(),
                        n_fluid: n,
                        lengths,
                        x: src.x,
                        u: src.u,
                        rho: src.rho,
                        p: src.p,
                        mass: src.mass,
                        volume: &self.volume,
                        viscosity,
                        viscous_correction: &self.viscous_correction,
                    }
                }};
            }
            let start = Instant::now();
            {
                let loads = load_inputs!();
                let Boundary {
                    ghosts,
                    load_reference,
                    ..
                } = &mut *boundary;
                if diffuse {
                    ghost_loads::<K, D, true, L>(&loads, load_reference, ghosts);
                } else {
                    ghost_loads::<K, D, false, L>(&loads, load_reference, ghosts);
                }
                boundary.sum_stage_loads(domain);
            }
            context.count_ghost_pass("loads", start);
            if boundary.has_free_bodies() {
                let start = Instant::now();
                let mut f = [0.0; D];
                f.copy_from_slice(&prm.body_force[..D]);
                boundary.solve_free_bodies(&f, domain);
                let loads = load_inputs!();
                take_up_pressure_changes::<K, D, L>(&loads, &boundary.ghosts, &mut self.du);
                context.count_work("body solve", start);
            }
        }
        Ok(())
    }
}
