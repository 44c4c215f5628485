//! Continuity and momentum right-hand sides of the δ-SPH family, in one pass over the pairs.
//!
//! Sun, Colagrossi, Marrone & Zhang (2017), CMAME 315:25, Eq. 1–4, and docs/theory.md §3–4:
//! - continuity `Dρ_i/Dt = −ρ_i Σ_j (u_j − u_i)·∇_i W_ij V_j + δ h c0 Σ_j ψ_ij (r_ji·∇_i W_ij)/|r_ji|² V_j`
//!   with `ψ_ij = 2(ρ_j − ρ_i) − (⟨∇ρ⟩_i + ⟨∇ρ⟩_j)·r_ji` (Antuono et al. 2010; without RDGC the
//!   gradient term is dropped);
//! - momentum `Du_i/Dt = −(1/ρ_i) Σ_j F_ij ∇_i W_ij V_j + K ν (ρ0/ρ_i) Σ_j π_ij ∇_i W_ij V_j + f`,
//!   `F_ij = p_j + p_i` unless tensile-instability control is on, `p_i < 0` and i is not in a
//!   free-surface region, then `p_j − p_i` (Sun et al. 2018, AOR 72:60, Eq. 9);
//!   `π_ij = u_ji·r_ji / |r_ji|²`, `K = 2(d + 2)`; or, with Morris et al. (1997)'s pair form
//!   (`viscosity.rs`), `2ν (ρ0/ρ_i) Σ_j u_ij (r_ij·∇_i W_ij)/|r_ij|² V_j`.
//!
//! With consistent shifting (Sun, Colagrossi, Marrone, Antuono & Zhang 2019, CMAME 348:912;
//! docs/theory.md §7.2–7.3) the particles move with `u + δu` and the rates follow them:
//! continuity `−ρ_i ⟨∇·(u + δu)⟩_i + ⟨∇·(ρ δu)⟩_i`, per pair
//! `ρ_i [(u_i − u_j) + 2δu_i + (ρ_j/ρ_i − 1) δu_j]·∇_i W_ij V_j` (the sum form of ∇·(ρδu) makes
//! the volume Σ m/ρ a conserved quantity), and momentum
//! `+ ⟨∇·(u ⊗ δu)⟩_i − u_i ⟨∇·δu⟩_i`, per pair
//! `[u_i (2δu_i − δu_j)·∇_i W_ij + u_j (δu_j·∇_i W_ij)] V_j`. The ghosts carry δu = 0.
//!
//! The diffusive terms (δ-term and viscosity) go to separate outputs so that RK4 can freeze them.
//! Neighbours are taken two at a time in lanes ([`crate::lanes`]). The kernel takes each pair's
//! `h_ij`; the δ-term's `δ h c0` and the artificial viscosity's `α h c0` take `h_i`
//! (`smoothing.rs`).

use crate::domain::Domain;
use crate::kernel::Kernel;
use crate::neighbours::NeighbourList;
use crate::pairs::{group_lists, padding_distance, pair_geometry_wide, Group, Image};
use crate::smoothing::Lengths;
use crate::vector::Vector;
use crate::viscosity::{correction_at, Correction, Viscosity};
use crate::wide::{by_groups, GroupPass, Path, Source, Steps, Wide, MAX_GROUP};
use rayon::prelude::*;
use std::marker::PhantomData;

/// Inputs of the rates pass.
pub struct RateInputs<'a, const D: usize, L> {
    /// Box.
    pub domain: &'a Domain<D>,
    /// Neighbour lists.
    pub list: &'a NeighbourList,
    /// Smoothing lengths.
    pub lengths: L,
    /// Positions.
    pub x: &'a [Vector<D>],
    /// Velocities.
    pub u: &'a [Vector<D>],
    /// Densities.
    pub rho: &'a [f64],
    /// Pressures.
    pub p: &'a [f64],
    /// Volumes V = m/ρ.
    pub volume: &'a [f64],
    /// Renormalised density gradients (used when `rdgc`).
    pub grad_rho: &'a [Vector<D>],
    /// Use the density gradient in ψ.
    pub rdgc: bool,
    /// Tensile-instability control.
    pub tic: bool,
    /// The free-surface indicator λ of the fluid particles, where the flow has a free surface:
    /// TIC is off where `λ_i ≤ INTERIOR_LAMBDA` (docs/theory.md §6.4).
    pub lambda: Option<&'a [f64]>,
    /// δ of the δ-term.
    pub delta: f64,
    /// The speed of sound c0.
    pub c0: f64,
    /// The viscous coefficient.
    pub viscosity: Viscosity,
    /// With the corrected viscous term, the fourth-moment corrections of the fluid
    /// (`viscosity.rs`), one per destination particle; a source beyond them (a ghost) takes
    /// the destination's. Empty otherwise.
    pub viscous_correction: &'a [Correction],
    /// The shifting velocity δu of the fluid, then 0 for the ghosts, with consistent shifting.
    pub shift_velocity: Option<&'a [Vector<D>]>,
    /// Body force.
    pub body_force: Vector<D>,
}

/// Outputs of the rates pass: non-diffusive parts, and (when `DIFFUSE`) diffusive parts.
pub struct RateOutputs<'a, const D: usize> {
    /// Du/Dt from pressure and body force.
    pub du: &'a mut [Vector<D>],
    /// Dρ/Dt from the velocity divergence.
    pub drho: &'a mut [f64],
    /// Du/Dt from viscosity.
    pub diffusive_du: &'a mut [Vector<D>],
    /// Dρ/Dt from the δ-term.
    pub diffusive_drho: &'a mut [f64],
}

/// Evaluates the rates; with `DIFFUSE = false` the diffusive outputs are left untouched.
pub fn rates<K: Kernel<D>, const D: usize, const DIFFUSE: bool, L: Lengths>(
    inp: &RateInputs<D, L>,
    out: RateOutputs<D>,
) {
    // monomorphised on consistent shifting, so that the classic loop is unchanged
    // and on the viscous term's pair form
    let form = if inp.viscosity.is_morris() {
        MORRIS
    } else if inp.viscosity.is_corrected() {
        CORRECTED
    } else {
        MONAGHAN
    };
    match (inp.shift_velocity, form) {
        (Some(du), MORRIS) => rates_with::<K, D, DIFFUSE, true, MORRIS, L>(inp, out, du),
        (None, MORRIS) => rates_with::<K, D, DIFFUSE, false, MORRIS, L>(inp, out, &[]),
        (Some(du), CORRECTED) => rates_with::<K, D, DIFFUSE, true, CORRECTED, L>(inp, out, du),
        (None, CORRECTED) => rates_with::<K, D, DIFFUSE, false, CORRECTED, L>(inp, out, &[]),
        (Some(du), _) => rates_with::<K, D, DIFFUSE, true, MONAGHAN, L>(inp, out, du),
        (None, _) => rates_with::<K, D, DIFFUSE, false, MONAGHAN, L>(inp, out, &[]),
    }
}

/// The viscous term's pair forms, as `rates_with`'s `FORM`.
const MONAGHAN: u8 = 0;
const MORRIS: u8 = 1;
const CORRECTED: u8 = 2;

fn rates_with<
    K: Kernel<D>,
    const D: usize,
    const DIFFUSE: bool,
    const SHIFT: bool,
    const FORM: u8,
    L: Lengths,
>(
    inp: &RateInputs<D, L>,
    out: RateOutputs<D>,
    shift: &[Vector<D>],
) {
    let RateOutputs {
        du,
        drho,
        diffusive_du,
        diffusive_drho,
    } = out;
    let pass = RatesPass::<K, D, DIFFUSE, SHIFT, FORM, L> {
        inp,
        shift,
        n: du.len(),
        _kernel: PhantomData,
    };
    let g = Path::active().group();
    let chunks = du.par_chunks_mut(g).zip(drho.par_chunks_mut(g)).zip(
        diffusive_du
            .par_chunks_mut(g)
            .zip(diffusive_drho.par_chunks_mut(g)),
    );
    by_groups(&pass, chunks, |((du, drho), (ddu, ddrho)), r| {
        for (d, r) in r.iter().enumerate().take(du.len()) {
            du[d] = r.du;
            drho[d] = r.drho;
            if DIFFUSE {
                ddu[d] = r.diffusive_du;
                ddrho[d] = r.diffusive_drho;
            }
        }
    });
}

/// The rates pass over `n` destinations.
struct RatesPass<
    'a,
    'b,
    K,
    const D: usize,
    const DIFFUSE: bool,
    const SHIFT: bool,
    const FORM: u8,
    L,
> {
    inp: &'a RateInputs<'b, D, L>,
    shift: &'a [Vector<D>],
    n: usize,
    _kernel: PhantomData<K>,
}

/// One destination's rates.
#[derive(Clone, Copy)]
struct Rates<const D: usize> {
    du: Vector<D>,
    drho: f64,
    diffusive_du: Vector<D>,
    diffusive_drho: f64,
}

impl<K: Kernel<D>, const D: usize, const DIFFUSE: bool, const SHIFT: bool, const FORM: u8, L>
    GroupPass for RatesPass<'_, '_, K, D, DIFFUSE, SHIFT, FORM, L>
where
    L: Lengths,
{
    type Out = Rates<D>;

    #[inline(always)]
    fn group<V: Wide>(&self, first: usize) -> [Rates<D>; MAX_GROUP] {
        rates_of::<V, K, D, DIFFUSE, SHIFT, FORM, L>(self, &Image::of(self.inp.domain), first)
    }
}

/// The rates of destinations `first..first + V::GROUP`.
#[inline(always)]
fn rates_of<
    V: Wide,
    K: Kernel<D>,
    const D: usize,
    const DIFFUSE: bool,
    const SHIFT: bool,
    const FORM: u8,
    L: Lengths,
>(
    pass: &RatesPass<K, D, DIFFUSE, SHIFT, FORM, L>,
    image: &Image<D, V>,
    first: usize,
) -> [Rates<D>; MAX_GROUP] {
    let (inp, shift, n) = (pass.inp, pass.shift, pass.n);
    let lengths = inp.lengths;
    let far = padding_distance::<K, D>(lengths.largest());
    let group = Group::<V, D>::of(first, n, &lengths, inp.x);
    let dest = |d: usize| group.dest(d);
    let (h_i, xi) = (group.h_i, group.xi);
    let z = V::splat(0.0);
    let rho_i = V::per_destination(|d| inp.rho[dest(d)]);
    let mut ui = [z; D];
    let mut gi = [z; D];
    let mut si = [z; D];
    for k in 0..D {
        ui[k] = V::per_destination(|d| inp.u[dest(d)][k]);
        gi[k] = V::per_destination(|d| inp.grad_rho[dest(d)][k]);
        if SHIFT {
            si[k] = V::per_destination(|d| shift[dest(d)][k]);
        }
    }
    let inv_rho_i = V::per_destination(|d| 1.0 / inp.rho[dest(d)]);
    // TIC sign of p_i, hoisted out of the pair loop
    // (off in the free-surface region, λ_i ≤ INTERIOR_LAMBDA, where there is one)
    let p_i_term = V::per_destination(|d| {
        let i = dest(d);
        let p_i = inp.p[i];
        let surface = inp
            .lambda
            .is_some_and(|l| l[i] <= super::surface::INTERIOR_LAMBDA);
        let tic = inp.tic && !surface;
        if tic && p_i < 0.0 {
            -p_i
        } else {
            p_i
        }
    });
    let mut divergence = z;
    let mut pressure = [z; D];
    let mut diffusion = z;
    let mut viscous = [z; D];
    let mut transport = [z; D];
    let lists = group_lists::<V>(inp.list, first, n);
    let sources = inp.x.len();
    let (xs, us, rhos, ps, vols) = (
        Source::new(inp.x, sources),
        Source::new(inp.u, sources),
        Source::new(inp.rho, sources),
        Source::new(inp.p, sources),
        Source::new(inp.volume, sources),
    );
    let shifts = SHIFT.then(|| Source::new(shift, sources));
    let grads = (DIFFUSE && inp.rdgc).then(|| Source::new(inp.grad_rho, sources));
    for (lanes, pad) in Steps::<V, D>::of(&lists, sources) {
        let idx = &lanes;
        let (r_ij, r2, _w, f) =
            pair_geometry_wide::<K, D, L, V>(image, &xi, &xs, idx, &lengths, &h_i, pad, far);
        let fv = f * vols.at(idx);
        // u_ji and u_ji·r_ij
        let mut u_ji = [z; D];
        let mut u_dot_r = z;
        let uj = us.all(idx);
        for k in 0..D {
            u_ji[k] = uj[k] - ui[k];
            u_dot_r = u_dot_r + u_ji[k] * r_ij[k];
        }
        divergence = divergence + fv * u_dot_r;
        if SHIFT {
            // continuity: [−2δu_i + (1 − ρ_j/ρ_i) δu_j]·r_ij beside u_ji·r_ij;
            // momentum: u_i (2δu_i − δu_j)·r_ij + u_j (δu_j·r_ij)
            let rho_ratio = rhos.at(idx) * inv_rho_i;
            let (mut si_r, mut sj_r) = (z, z);
            let sj = shifts.as_ref().expect("shifts").all(idx);
            for k in 0..D {
                si_r = si_r + si[k] * r_ij[k];
                sj_r = sj_r + sj[k] * r_ij[k];
            }
            let extra = (V::splat(1.0) - rho_ratio) * sj_r - V::splat(2.0) * si_r;
            divergence = divergence + fv * extra;
            let own = V::splat(2.0) * si_r - sj_r;
            for k in 0..D {
                transport[k] = transport[k] + fv * (ui[k] * own + uj[k] * sj_r);
            }
        }
        let pf = (ps.at(idx) + p_i_term) * fv;
        for k in 0..D {
            pressure[k] = pressure[k] + pf * r_ij[k];
        }
        if DIFFUSE {
            let rho_j = rhos.at(idx);
            let mut psi = V::splat(2.0) * (rho_j - rho_i);
            if inp.rdgc {
                // −(⟨∇ρ⟩_i + ⟨∇ρ⟩_j)·r_ji = +(…)·r_ij
                let mut s = z;
                let gj = grads.as_ref().expect("gradients").all(idx);
                for k in 0..D {
                    let gj = gj[k];
                    s = s + (gi[k] + gj) * r_ij[k];
                }
                psi = psi + s;
            }
            // (r_ji·∇_i W_ij)/r² = −f
            diffusion = diffusion - psi * fv;
            if FORM == MORRIS {
                // u_ij (r_ij·∇_i W_ij)/r² V_j = −u_ji f V_j
                for k in 0..D {
                    viscous[k] = viscous[k] - fv * u_ji[k];
                }
            } else if FORM == CORRECTED {
                // φ_ij π_ij ∇_i W_ij V_j, φ_ij = (C_i(e_ij) + C_j(e_ij))/2 (C_i for a
                // ghost j); a padding lane's φ is finite and its fv zero
                let r = r_ij.map(V::to_array);
                let r2s = r2.to_array();
                let phi = V::from_fn(|l| {
                    let mut s = [0.0; D];
                    for k in 0..D {
                        s[k] = r[k][l];
                    }
                    pair_factor(inp.viscous_correction, dest(l / 2), idx.idx[l], &s, r2s[l])
                });
                let pv = -u_dot_r / r2 * fv * phi;
                for k in 0..D {
                    viscous[k] = viscous[k] + pv * r_ij[k];
                }
            } else {
                // π_ij ∇_i W_ij V_j with π_ij = u_ji·r_ji/r² = −u_ji·r_ij/r²
                let pv = -u_dot_r / r2 * fv;
                for k in 0..D {
                    viscous[k] = viscous[k] + pv * r_ij[k];
                }
            }
        }
    }
    let divergence = divergence.sums();
    let diffusion = diffusion.sums();
    let pressure = pressure.map(V::sums);
    let viscous = viscous.map(V::sums);
    let transport = transport.map(V::sums);
    let mut out = [Rates {
        du: [0.0; D],
        drho: 0.0,
        diffusive_du: [0.0; D],
        diffusive_drho: 0.0,
    }; MAX_GROUP];
    for (d, o) in out.iter_mut().enumerate().take(V::GROUP) {
        let rho_i = inp.rho[dest(d)];
        o.drho = -rho_i * divergence[d];
        let inv_rho = 1.0 / rho_i;
        for k in 0..D {
            o.du[k] = -inv_rho * pressure[k][d] + inp.body_force[k];
        }
        if SHIFT {
            for k in 0..D {
                o.du[k] += transport[k][d];
            }
        }
        if DIFFUSE {
            let h_i = h_i[d];
            o.diffusive_drho = inp.delta * h_i * inp.c0 * diffusion[d];
            let c = inp.viscosity.coefficient(h_i) * inv_rho;
            for k in 0..D {
                o.diffusive_du[k] = c * viscous[k][d];
            }
        }
    }
    out
}

/// The corrected form's pair factor of destination `i` and source `j` at separation `r_ij`
/// (`|r_ij|² = r2`): `(C_i(e_ij) + C_j(e_ij))/2`, or `C_i(e_ij)` where `j` is a ghost (beyond the
/// fluid's corrections). The loads on the bodies take the same (`boundary/loads.rs`).
#[inline(always)]
pub(crate) fn pair_factor<const D: usize>(
    corrections: &[Correction],
    i: usize,
    j: usize,
    r_ij: &Vector<D>,
    r2: f64,
) -> f64 {
    let c_i = correction_at::<D>(&corrections[i], r_ij, r2);
    match corrections.get(j) {
        Some(c_j) => 0.5 * (c_i + correction_at::<D>(c_j, r_ij, r2)),
        None => c_i,
    }
}
