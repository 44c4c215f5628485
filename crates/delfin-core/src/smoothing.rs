//! Smoothing lengths as the pair passes read them: each particle's own `h_i` and, for a pair,
//! `h_ij = (h_i + h_j)/2` in the kernel (docs/theory.md §1.4; adaptive refinement gives particles
//! of one set different lengths, docs/theory.md §16).
//!
//! The passes are monomorphised over how the lengths are stored ([`Lengths`]): [`Uniform`] when
//! every particle and ghost has the same h, which keeps the kernel's loop invariants out of the
//! pair loop, and [`PerParticle`] otherwise. With equal lengths both give the same bits:
//! `(h + h)/2 = h` exactly, and a lane of the kernel is the scalar kernel operation for
//! operation ([`crate::kernel::Kernel::value_and_factor_wide`]).
//!
//! What is per particle rather than per pair: the prefactors outside a neighbour sum (the
//! δ-term's `δ h_i c0`, the artificial viscosity `α h_i c0`, the shifting's `(2h_i)²`) take the
//! destination's `h_i`, and the lattice spacing is `Δx_i = h_i / (h/Δx)`.

use crate::kernel::Kernel;
use crate::wide::{Wide, MAX_GROUP, MAX_LANES};

/// How a pass reads smoothing lengths (indices are source indices: fluid, then ghosts).
pub trait Lengths: Copy + Send + Sync {
    /// `h_i`.
    fn of(&self, i: usize) -> f64;

    /// The largest `h` (padding lanes are placed beyond its support).
    fn largest(&self) -> f64;

    /// The lattice spacing `Δx_i` of particle `i`.
    fn spacing(&self, i: usize) -> f64;

    /// `h_ij` of one pair.
    fn pair(&self, i: usize, j: usize) -> f64;

    /// The pairs' `h_ij` of a group: lane `l` is destination `l / 2` (of length `h_i[l / 2]`)
    /// and source `idx[l]`.
    fn pair_wide<V: Wide>(&self, h_i: &[f64; MAX_GROUP], idx: &[usize; MAX_LANES]) -> V;

    /// The kernel value and gradient factor of a group's pairs at distances `r`: lane `l` is
    /// destination `l / 2` (of length `h_i[l / 2]`) and source `idx[l]`.
    fn kernel_wide<K: Kernel<D>, const D: usize, V: Wide>(
        &self,
        r: V,
        h_i: &[f64; MAX_GROUP],
        idx: &[usize; MAX_LANES],
    ) -> (V, V);
}

/// Every particle and ghost has the same smoothing length.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Uniform {
    /// The smoothing length h.
    pub h: f64,
    /// The lattice spacing Δx.
    pub dx: f64,
}

impl Lengths for Uniform {
    #[inline(always)]
    fn of(&self, _i: usize) -> f64 {
        self.h
    }

    #[inline(always)]
    fn largest(&self) -> f64 {
        self.h
    }

    #[inline(always)]
    fn spacing(&self, _i: usize) -> f64 {
        self.dx
    }

    #[inline(always)]
    fn pair(&self, _i: usize, _j: usize) -> f64 {
        self.h
    }

    #[inline(always)]
    fn pair_wide<V: Wide>(&self, _h_i: &[f64; MAX_GROUP], _idx: &[usize; MAX_LANES]) -> V {
        V::splat(self.h)
    }

    #[inline(always)]
    fn kernel_wide<K: Kernel<D>, const D: usize, V: Wide>(
        &self,
        r: V,
        _h_i: &[f64; MAX_GROUP],
        _idx: &[usize; MAX_LANES],
    ) -> (V, V) {
        K::value_and_factor_wide(r, self.h)
    }
}

/// Each particle and ghost has its own smoothing length.
#[derive(Debug, Clone, Copy)]
pub struct PerParticle<'a> {
    /// `h` per source (fluid, then ghosts).
    pub h: &'a [f64],
    /// `h/Δx`, the same for every particle (refinement halves both).
    pub hdx: f64,
    /// The largest of `h`.
    pub largest: f64,
}

impl Lengths for PerParticle<'_> {
    #[inline(always)]
    fn of(&self, i: usize) -> f64 {
        self.h[i]
    }

    #[inline(always)]
    fn largest(&self) -> f64 {
        self.largest
    }

    #[inline(always)]
    fn spacing(&self, i: usize) -> f64 {
        self.h[i] / self.hdx
    }

    #[inline(always)]
    fn pair(&self, i: usize, j: usize) -> f64 {
        (self.h[i] + self.h[j]) * 0.5
    }

    #[inline(always)]
    fn pair_wide<V: Wide>(&self, h_i: &[f64; MAX_GROUP], idx: &[usize; MAX_LANES]) -> V {
        // (h_i + h_j)·½, as `pair`
        V::from_fn(|l| (h_i[l / 2] + self.h[idx[l]]) * 0.5)
    }

    #[inline(always)]
    fn kernel_wide<K: Kernel<D>, const D: usize, V: Wide>(
        &self,
        r: V,
        h_i: &[f64; MAX_GROUP],
        idx: &[usize; MAX_LANES],
    ) -> (V, V) {
        let r = r.to_array();
        let (mut w, mut f) = ([0.0; MAX_LANES], [0.0; MAX_LANES]);
        for l in 0..2 * V::GROUP {
            // (h_i + h_j)·½, as `pair`
            let h = (h_i[l / 2] + self.h[idx[l]]) * 0.5;
            (w[l], f[l]) = K::value_and_factor(r[l], h);
        }
        (V::from_fn(|l| w[l]), V::from_fn(|l| f[l]))
    }
}

/// The smoothing lengths of a simulation's sources (fluid, then ghosts), gathered from the
/// particle sets when the simulation is built, re-sorted or resized.
#[derive(Debug, Clone, Default)]
pub struct SmoothingLengths {
    /// Every length, when they are not all equal (empty otherwise).
    h: Vec<f64>,
    uniform: Option<Uniform>,
    hdx: f64,
    smallest: f64,
    largest: f64,
    /// Store the lengths per particle even when they are all equal.
    always_per_particle: bool,
}

/// The lengths a pass reads, by storage.
#[derive(Debug, Clone, Copy)]
pub enum LengthsRef<'a> {
    /// All equal.
    Uniform(Uniform),
    /// Per particle.
    PerParticle(PerParticle<'a>),
}

impl SmoothingLengths {
    /// Gathers `fluid` then `ghosts`. `h` and `dx` are the scheme's nominal length and spacing:
    /// where every length equals `h` the spacing is `dx` itself, elsewhere `h_i / (h/dx)`.
    pub fn gather(&mut self, fluid: &[f64], ghosts: &[f64], h: f64, dx: f64) {
        let all = || fluid.iter().chain(ghosts);
        let first = all().next().copied().unwrap_or(h);
        self.hdx = h / dx;
        self.smallest = all().copied().fold(first, f64::min);
        self.largest = all().copied().fold(first, f64::max);
        self.h.clear();
        let equal = all().all(|&x| x.to_bits() == first.to_bits());
        if equal && !self.always_per_particle {
            let spacing = if first.to_bits() == h.to_bits() {
                dx
            } else {
                first / self.hdx
            };
            self.uniform = Some(Uniform {
                h: first,
                dx: spacing,
            });
        } else {
            self.uniform = None;
            self.h.extend(all());
        }
    }

    /// With `on`, the next [`gather`](Self::gather) stores the lengths per particle even when
    /// they are all equal, so that the passes take the path adaptive refinement takes (which
    /// gives the same bits, at another cost).
    pub fn set_always_per_particle(&mut self, on: bool) {
        self.always_per_particle = on;
    }

    /// The lengths for the passes.
    pub fn get(&self) -> LengthsRef<'_> {
        match self.uniform {
            Some(u) => LengthsRef::Uniform(u),
            None => LengthsRef::PerParticle(PerParticle {
                h: &self.h,
                hdx: self.hdx,
                largest: self.largest,
            }),
        }
    }

    /// The smallest length (it sets the time step).
    pub fn smallest(&self) -> f64 {
        self.smallest
    }

    /// The largest length (it sets the neighbour radius).
    pub fn largest(&self) -> f64 {
        self.largest
    }

    /// True when every length is the same.
    pub fn is_uniform(&self) -> bool {
        self.uniform.is_some()
    }

    /// Bytes held, from the capacity.
    pub fn bytes(&self) -> usize {
        crate::footprint::bytes(&self.h)
    }
}
