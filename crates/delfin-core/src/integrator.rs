//! The stage arithmetic of the time integrators, shared by the schemes: the state at the start
//! of a step (positions, velocities and one scalar, the density or the pressure), stages
//! `y = y⁰ + c k` from the latest rates, and the weighted sums `Σ w k` that classical RK4
//! combines at the end of the step (`y = y⁰ + (Δt/6) Σ w k`). The order of the stages (and
//! which rates each one uses) belongs to the scheme; this is only what a stage does to a particle.

use crate::domain::Domain;
use crate::footprint::bytes;
use crate::vector::Vector;
use rayon::prelude::*;

/// The rates a stage applies: `dx/dt`, `du/dt` and the scalar's rate, each optionally the sum
/// of two parts (the δ family keeps its diffusive rates apart so that RK4 can freeze them).
#[derive(Clone, Copy)]
pub struct StageRates<'a, const D: usize> {
    /// `dx/dt`; `None`: the particles' velocity at the start of the stage.
    pub position: Option<&'a [Vector<D>]>,
    /// `du/dt`.
    pub velocity: &'a [Vector<D>],
    /// A second part of `du/dt`, added to the first.
    pub velocity_part: Option<&'a [Vector<D>]>,
    /// The scalar's rate.
    pub scalar: &'a [f64],
    /// A second part of the scalar's rate, added to the first.
    pub scalar_part: Option<&'a [f64]>,
}

impl<const D: usize> StageRates<'_, D> {
    #[inline(always)]
    fn velocity(&self, i: usize) -> Vector<D> {
        match self.velocity_part {
            Some(part) => {
                let mut k = [0.0; D];
                for a in 0..D {
                    k[a] = self.velocity[i][a] + part[i][a];
                }
                k
            }
            None => self.velocity[i],
        }
    }

    #[inline(always)]
    fn scalar(&self, i: usize) -> f64 {
        match self.scalar_part {
            Some(part) => self.scalar[i] + part[i],
            None => self.scalar[i],
        }
    }
}

/// The particle state a stage writes.
pub struct StageTarget<'a, const D: usize> {
    /// Positions (wrapped into the box after the update).
    pub x: &'a mut [Vector<D>],
    /// Velocities.
    pub u: &'a mut [Vector<D>],
    /// The scalar (density or pressure).
    pub s: &'a mut [f64],
}

/// The saved state of a step and the weighted sums of its stage rates.
#[derive(Debug, Default)]
pub struct Stages<const D: usize> {
    x0: Vec<Vector<D>>,
    u0: Vec<Vector<D>>,
    s0: Vec<f64>,
    sum_x: Vec<Vector<D>>,
    sum_u: Vec<Vector<D>>,
    sum_s: Vec<f64>,
}

impl<const D: usize> Stages<D> {
    /// Sizes the arrays for `n` particles; the sums only when `accumulate` (RK4 and Euler).
    /// Allocates nothing when the size is unchanged.
    pub fn resize(&mut self, n: usize, accumulate: bool) {
        let z = [0.0; D];
        self.x0.resize(n, z);
        self.u0.resize(n, z);
        self.s0.resize(n, 0.0);
        let m = if accumulate { n } else { 0 };
        self.sum_x.resize(m, z);
        self.sum_u.resize(m, z);
        self.sum_s.resize(m, 0.0);
    }

    /// Saves the state at the start of a step.
    pub fn save(&mut self, x: &[Vector<D>], u: &[Vector<D>], s: &[f64]) {
        self.x0.copy_from_slice(x);
        self.u0.copy_from_slice(u);
        self.s0.copy_from_slice(s);
    }

    /// The saved positions, velocities and scalar.
    pub fn saved(&self) -> (&[Vector<D>], &[Vector<D>], &[f64]) {
        (&self.x0, &self.u0, &self.s0)
    }

    /// Sets `y = y⁰ + c k` for the rates `k`.
    pub fn set(&self, target: StageTarget<D>, rates: &StageRates<D>, c: f64, domain: &Domain<D>) {
        let (x0, u0, s0) = (&self.x0, &self.u0, &self.s0);
        target
            .x
            .par_iter_mut()
            .zip(target.u.par_iter_mut())
            .zip(target.s.par_iter_mut())
            .enumerate()
            .for_each(|(i, ((x, u), s))| {
                let kx = rates.position.map_or(*u, |r| r[i]);
                let ku = rates.velocity(i);
                for k in 0..D {
                    x[k] = x0[i][k] + c * kx[k];
                    u[k] = u0[i][k] + c * ku[k];
                }
                *s = s0[i] + c * rates.scalar(i);
                domain.wrap(x);
            });
    }

    /// Sets `y = y⁰ + c k` and adds `w k` to the sums (which restart at `first`).
    pub fn stage(
        &mut self,
        target: StageTarget<D>,
        rates: &StageRates<D>,
        c: f64,
        w: f64,
        first: bool,
        domain: &Domain<D>,
    ) {
        let (x0, u0, s0) = (&self.x0, &self.u0, &self.s0);
        target
            .x
            .par_iter_mut()
            .zip(target.u.par_iter_mut())
            .zip(target.s.par_iter_mut())
            .zip(
                self.sum_x
                    .par_iter_mut()
                    .zip(self.sum_u.par_iter_mut())
                    .zip(self.sum_s.par_iter_mut()),
            )
            .enumerate()
            .for_each(|(i, (((x, u), s), ((sx, su), ss)))| {
                let kx = rates.position.map_or(*u, |r| r[i]);
                let ku = rates.velocity(i);
                let ks = rates.scalar(i);
                if first {
                    *sx = [0.0; D];
                    *su = [0.0; D];
                    *ss = 0.0;
                }
                for k in 0..D {
                    sx[k] += w * kx[k];
                    su[k] += w * ku[k];
                    x[k] = x0[i][k] + c * kx[k];
                    u[k] = u0[i][k] + c * ku[k];
                }
                *ss += w * ks;
                *s = s0[i] + c * ks;
                domain.wrap(x);
            });
    }

    /// Sets `y = y⁰ + c Σ w k`.
    pub fn finish(&self, target: StageTarget<D>, c: f64, domain: &Domain<D>) {
        let (x0, u0, s0) = (&self.x0, &self.u0, &self.s0);
        let (sx, su, ss) = (&self.sum_x, &self.sum_u, &self.sum_s);
        target
            .x
            .par_iter_mut()
            .zip(target.u.par_iter_mut())
            .zip(target.s.par_iter_mut())
            .enumerate()
            .for_each(|(i, ((x, u), s))| {
                for k in 0..D {
                    x[k] = x0[i][k] + c * sx[i][k];
                    u[k] = u0[i][k] + c * su[i][k];
                }
                *s = s0[i] + c * ss[i];
                domain.wrap(x);
            });
    }

    /// Bytes held, from the capacities.
    pub fn bytes(&self) -> usize {
        bytes(&self.x0)
            + bytes(&self.u0)
            + bytes(&self.s0)
            + bytes(&self.sum_x)
            + bytes(&self.sum_u)
            + bytes(&self.sum_s)
    }
}
