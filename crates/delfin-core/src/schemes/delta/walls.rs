//! The δ family's walls: the ghost values extrapolated from the fluid before each evaluation
//! (docs/theory.md §11.2–11.3), written into the context's source arrays.

use super::DeltaSph;
use crate::boundary::{extrapolate, Boundary, ExtrapolationInputs};
use crate::context::Evaluation;
use crate::dimension::{Dim, Rotations};
use crate::domain::Domain;
use crate::kernel::Kernel;
use crate::smoothing::{Lengths, LengthsRef};

impl<K: Kernel<D>, const D: usize> DeltaSph<K, D>
where
    Dim<D>: Rotations<D>,
{
    /// Extrapolates the ghost values from the fluid in the sources and writes them into the
    /// sources, the volumes and the density gradients.
    pub(super) fn update_ghosts<L: Lengths>(
        &mut self,
        boundary: &mut Boundary<D>,
        domain: &Domain<D>,
        context: &mut Evaluation<D>,
        lengths: L,
    ) {
        let prm = &self.parameters;
        let n = context.n_fluid();
        let mut body_force = [0.0; D];
        body_force.copy_from_slice(&prm.body_force[..D]);
        let s = &context.sources;
        let inputs = ExtrapolationInputs {
            domain,
            list: context.list(),
            n_fluid: n,
            lengths,
            x: &s.x,
            u: &s.u,
            rho: &s.rho,
            p: &s.p,
            body_force,
            rho0: prm.rho0,
            c0: prm.c0,
            slip: &self.slip,
        };
        let start = std::time::Instant::now();
        extrapolate::<K, D, L>(&inputs, &mut boundary.ghosts);
        context.count_ghost_pass("ghost extrapolation", start);
        let g = &boundary.ghosts;
        context.gather_ghosts(g);
        self.volume[n..].copy_from_slice(&g.volume);
        self.grad_rho[n..].copy_from_slice(&g.density_gradient);
    }

    /// [`update_ghosts`](Self::update_ghosts) with the context's lengths.
    pub(super) fn update_ghosts_now(
        &mut self,
        boundary: &mut Boundary<D>,
        domain: &Domain<D>,
        context: &mut Evaluation<D>,
    ) {
        context.with_lengths(|context, lengths| match lengths {
            LengthsRef::Uniform(l) => self.update_ghosts(boundary, domain, context, l),
            LengthsRef::PerParticle(l) => self.update_ghosts(boundary, domain, context, l),
        })
    }
}
