//! The δ family's walls: gathering fluid-then-ghost source arrays, placing the bodies and
//! extrapolating the ghost values before each evaluation (equations.md §4).

use super::DeltaSph;
use crate::boundary::{extrapolate, Boundary, ExtrapolationInputs};
use crate::domain::Domain;
use crate::kernel::Kernel;
use crate::particles::ParticleSet;
use crate::schemes::SchemeError;
use crate::vector::Vector;

impl<K: Kernel<D>, const D: usize> DeltaSph<K, D> {
    /// Places the walls and bodies at `time`, gathers the source arrays (fluid, then ghosts)
    /// and brings the neighbour lists up to date. Ghost values are those of the last
    /// extrapolation.
    pub(super) fn prepare_sources(
        &mut self,
        fluid: &ParticleSet<D>,
        boundary: &mut Boundary<D>,
        domain: &Domain<D>,
        time: f64,
    ) -> Result<(), SchemeError> {
        let walls = !boundary.is_empty();
        if walls {
            boundary.place(domain, time);
            let n = fluid.len();
            let g = &boundary.ghosts;
            let s = &mut self.sources;
            s.x[..n].copy_from_slice(&fluid.position);
            s.x[n..].copy_from_slice(&g.position);
            s.u[..n].copy_from_slice(&fluid.velocity);
            s.u[n..].copy_from_slice(&g.velocity);
            s.rho[..n].copy_from_slice(&fluid.density);
            s.rho[n..].copy_from_slice(&g.density);
            s.p[..n].copy_from_slice(&fluid.pressure);
            s.p[n..].copy_from_slice(&g.pressure);
            s.mass[..n].copy_from_slice(&fluid.mass);
            for (k, m) in s.mass[n..].iter_mut().enumerate() {
                *m = g.mass(k);
            }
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
        Ok(())
    }

    /// Extrapolates the ghost values from the fluid and writes them into the source arrays.
    pub(super) fn update_ghosts(
        &mut self,
        boundary: &mut Boundary<D>,
        domain: &Domain<D>,
        n: usize,
    ) {
        let prm = &self.parameters;
        let s = &mut self.sources;
        let mut body_force = [0.0; D];
        body_force.copy_from_slice(&prm.body_force[..D]);
        let inputs = ExtrapolationInputs {
            domain,
            list: &self.search.list,
            n_fluid: n,
            h: prm.h(),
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
        extrapolate::<K, D>(&inputs, &mut boundary.ghosts);
        self.counters
            .timed_pass("ghost extrapolation", &self.search.list, start);
        let g = &boundary.ghosts;
        s.u[n..].copy_from_slice(&g.velocity);
        s.rho[n..].copy_from_slice(&g.density);
        s.p[n..].copy_from_slice(&g.pressure);
        for (k, m) in s.mass[n..].iter_mut().enumerate() {
            *m = g.mass(k);
        }
        self.volume[n..].copy_from_slice(&g.volume);
        self.grad_rho[n..].copy_from_slice(&g.density_gradient);
    }
}

/// Source arrays (fluid followed by ghosts) for runs with walls.
#[derive(Debug, Default)]
pub(super) struct Sources<const D: usize> {
    pub(super) x: Vec<Vector<D>>,
    pub(super) u: Vec<Vector<D>>,
    pub(super) rho: Vec<f64>,
    pub(super) p: Vec<f64>,
    pub(super) mass: Vec<f64>,
}

/// Borrowed source arrays.
#[derive(Clone, Copy)]
pub(super) struct SourceView<'a, const D: usize> {
    pub(super) x: &'a [Vector<D>],
    pub(super) u: &'a [Vector<D>],
    pub(super) rho: &'a [f64],
    pub(super) p: &'a [f64],
    pub(super) mass: &'a [f64],
}

impl<const D: usize> Sources<D> {
    /// The gathered sources with walls, the fluid's own arrays without.
    pub(super) fn view_or<'a>(
        &'a self,
        fluid: &'a ParticleSet<D>,
        walls: bool,
    ) -> SourceView<'a, D> {
        if walls {
            self.view()
        } else {
            SourceView {
                x: &fluid.position,
                u: &fluid.velocity,
                rho: &fluid.density,
                p: &fluid.pressure,
                mass: &fluid.mass,
            }
        }
    }

    pub(super) fn view(&self) -> SourceView<'_, D> {
        SourceView {
            x: &self.x,
            u: &self.u,
            rho: &self.rho,
            p: &self.p,
            mass: &self.mass,
        }
    }
}
