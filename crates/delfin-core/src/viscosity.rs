//! Viscosity, below both the schemes and the walls: the pair form of the δ family's physical
//! viscous term, selectable by name ([`ViscousTerm`]), and the coefficient the rates pass and
//! the loads on the bodies (`boundary/loads.rs`) multiply it by ([`Viscosity`]).
//!
//! - Monaghan (Monaghan & Gingold 1983; Sun et al. 2017, CMAME 315:25, Eq. 3):
//!   `K ν (ρ0/ρ_i) Σ_j π_ij ∇_i W_ij V_j`, `π_ij = u_ji·r_ji/|r_ji|²`, `K = 2(d + 2)`. The force of
//!   each pair lies along r_ij, so angular momentum is conserved; its response to a shear is
//!   set by the fourth moment of the particle arrangement, which on the unturned square lattice
//!   is 4 % low (docs/validation.md, finding 2).
//! - Morris (Morris, Fox & Zhu 1997, JCP 136:214, Eq. 8): `2ν (ρ0/ρ_i) Σ_j u_ij
//!   (r_ij·∇_i W_ij)/|r_ij|² V_j`, the Brookshaw Laplacian of each velocity component. Its
//!   response to any quadratic field is set by the second moment `−Σ_j V_j (W'/r) s ⊗ s`, which
//!   the lattice gives to 8e-4 in any orientation; the pair force lies along u_ij, so linear
//!   momentum is conserved and angular momentum is not exactly.
//!
//! - Corrected (delfin's own, docs/theory.md §4.6): Monaghan's pair term times the symmetric
//!   pair factor `φ_ij = (C_i(e_ij) + C_j(e_ij))/2` (`C_i(e_ij)` where j is a ghost), where
//!   `C_i(e) = Σ_α c_α e^α` is a quartic in the pair direction solved per particle from its own
//!   neighbours ([`fourth_moment_corrections`]) so that the weighted fourth moment
//!   `Σ_j (−V_j F_ij |r_ij|²) C_i(e_ij) e_ij⊗e_ij⊗e_ij⊗e_ij` is the continuum's isotropic
//!   `(δδ + δδ + δδ)/(d + 2)`. Where the correction is uniform (the lattice in any orientation)
//!   the pair sum of every quadratic field is `ν (∇²u + 2∇(∇·u))`, Monaghan's continuum limit,
//!   exactly: the square lattice's anisotropy is removed. The pair force still lies along r_ij
//!   with a coefficient symmetric in i and j, so linear and angular momentum are conserved pair
//!   by pair and a rigid rotation feels none.
//!
//! All three are antisymmetric pair by pair, so the loads on a body stay minus the pair forces
//! of its ghosts (`boundary/loads.rs`). An inviscid run (ν = 0) takes the artificial viscosity
//! `α h c0 ρ0` (Sun et al. 2017 §2.2) in Monaghan's form whichever is chosen.

use crate::domain::Domain;
use crate::kernel::Kernel;
use crate::neighbours::NeighbourList;
use crate::pairs::{group_lists, padding_distance, pair_geometry_wide, Group, Image};
use crate::smoothing::Lengths;
use crate::vector::Vector;
use crate::wide::{by_groups, GroupPass, Path, Source, Steps, Wide, MAX_GROUP};
use rayon::prelude::*;
use std::marker::PhantomData;
use std::sync::OnceLock;

/// Which pair form the physical viscous term takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ViscousTerm {
    /// `K ν Σ π_ij ∇W V`, Sun et al. 2017's form (the default).
    #[default]
    Monaghan,
    /// `2ν Σ u_ij (r_ij·∇W)/r² V`, Morris et al. 1997's form.
    Morris,
    /// `K ν Σ φ_ij π_ij ∇W V`, Monaghan's form with the pair factor `φ_ij` that makes the
    /// fourth moment of each particle's support isotropic ([`Correction`]).
    Corrected,
}

impl ViscousTerm {
    /// Every form.
    pub const ALL: [ViscousTerm; 3] = [
        ViscousTerm::Monaghan,
        ViscousTerm::Morris,
        ViscousTerm::Corrected,
    ];

    /// The case-file name.
    pub fn name(self) -> &'static str {
        match self {
            ViscousTerm::Monaghan => "monaghan",
            ViscousTerm::Morris => "morris",
            ViscousTerm::Corrected => "corrected",
        }
    }

    /// Every form's name, joined by commas (for "allowed: …" messages).
    pub fn allowed() -> &'static str {
        static ALLOWED: OnceLock<String> = OnceLock::new();
        ALLOWED.get_or_init(|| {
            let names: Vec<&str> = Self::ALL.iter().map(|v| v.name()).collect();
            names.join(", ")
        })
    }

    /// The form of a name, `None` for an unknown one.
    pub fn parse(name: &str) -> Option<ViscousTerm> {
        Self::ALL.into_iter().find(|v| v.name() == name)
    }

    /// The pair sum's coefficient of ν: `K = 2(d + 2)` for Monaghan's form and the corrected
    /// one, 2 for Morris's.
    pub fn factor(self, d: usize) -> f64 {
        match self {
            ViscousTerm::Monaghan | ViscousTerm::Corrected => 2.0 * (d as f64 + 2.0),
            ViscousTerm::Morris => 2.0,
        }
    }
}

/// The viscous term's coefficient `K ν ρ0`, or for inviscid runs the artificial viscosity's
/// `α h c0 ρ0` (Sun et al. 2017 §2.2), at a particle's smoothing length.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Viscosity {
    /// `K ν ρ0` with `K = 2(d + 2)`.
    Physical {
        /// `K ν`.
        k_nu: f64,
        /// ρ0.
        rho0: f64,
    },
    /// `2ν ρ0`, with the pair term in Morris et al. (1997)'s form `u_ij (r_ij·∇_i W_ij)/r²`.
    Morris {
        /// 2ν.
        two_nu: f64,
        /// ρ0.
        rho0: f64,
    },
    /// `K ν ρ0` with `K = 2(d + 2)`, the pair term Monaghan's times the pair factor `φ_ij`
    /// ([`Correction`]).
    Corrected {
        /// `K ν`.
        k_nu: f64,
        /// ρ0.
        rho0: f64,
    },
    /// `α h c0 ρ0`.
    Artificial {
        /// α.
        alpha: f64,
        /// c0.
        c0: f64,
        /// ρ0.
        rho0: f64,
    },
}

impl Viscosity {
    /// The coefficient and pair form in `d` dimensions of `term` at viscosity `nu` (physical
    /// where `nu > 0`, otherwise the artificial one with coefficient `alpha`), reference
    /// density `rho0` and sound speed `c0` (docs/theory.md §4.2–4.4).
    pub fn new(term: ViscousTerm, d: usize, nu: f64, rho0: f64, alpha: f64, c0: f64) -> Self {
        if nu > 0.0 {
            let k_nu = term.factor(d) * nu;
            match term {
                ViscousTerm::Monaghan => Viscosity::Physical { k_nu, rho0 },
                ViscousTerm::Morris => Viscosity::Morris { two_nu: k_nu, rho0 },
                ViscousTerm::Corrected => Viscosity::Corrected { k_nu, rho0 },
            }
        } else {
            Viscosity::Artificial { alpha, c0, rho0 }
        }
    }

    /// True for Morris et al.'s pair form.
    #[inline(always)]
    pub fn is_morris(&self) -> bool {
        matches!(self, Viscosity::Morris { .. })
    }

    /// True for the corrected Monaghan form (the rates and the loads then need the particles'
    /// [`Correction`]s).
    #[inline(always)]
    pub fn is_corrected(&self) -> bool {
        matches!(self, Viscosity::Corrected { .. })
    }

    /// The coefficient at smoothing length `h`.
    #[inline(always)]
    pub fn coefficient(&self, h: f64) -> f64 {
        match *self {
            Viscosity::Physical { k_nu, rho0 } | Viscosity::Corrected { k_nu, rho0 } => k_nu * rho0,
            Viscosity::Morris { two_nu, rho0 } => two_nu * rho0,
            Viscosity::Artificial { alpha, c0, rho0 } => alpha * h * c0 * rho0,
        }
    }
}

/// The most quartic monomials of a direction (15, in 3D; 5 in 2D).
pub const MAX_QUARTICS: usize = 15;

/// A particle's fourth-moment correction: the coefficients `c_α` of the quartic
/// `C_i(e) = Σ_α c_α e^α` over the monomials of [`quartic_exponents`], unused entries zero.
/// The corrected form's pair factor is `φ_ij = (C_i(e_ij) + C_j(e_ij))/2`, or `C_i(e_ij)` where
/// j is a ghost; `C_i ≡ 1` is Monaghan's form (docs/theory.md §4.6).
pub type Correction = [f64; MAX_QUARTICS];

const QUARTICS_1: [[u8; 3]; 1] = [[4, 0, 0]];
const QUARTICS_2: [[u8; 3]; 5] = [[4, 0, 0], [3, 1, 0], [2, 2, 0], [1, 3, 0], [0, 4, 0]];
const QUARTICS_3: [[u8; 3]; 15] = [
    [4, 0, 0],
    [3, 1, 0],
    [3, 0, 1],
    [2, 2, 0],
    [2, 1, 1],
    [2, 0, 2],
    [1, 3, 0],
    [1, 2, 1],
    [1, 1, 2],
    [1, 0, 3],
    [0, 4, 0],
    [0, 3, 1],
    [0, 2, 2],
    [0, 1, 3],
    [0, 0, 4],
];

/// The exponents of the quartic monomials `e^α = Π_k e_k^{α_k}` in `d` dimensions.
#[inline(always)]
pub fn quartic_exponents(d: usize) -> &'static [[u8; 3]] {
    match d {
        1 => &QUARTICS_1,
        2 => &QUARTICS_2,
        _ => &QUARTICS_3,
    }
}

/// The quartic monomials `r^α` of the components of `r` (not normalised), in the order of
/// [`quartic_exponents`]; generic over plain numbers and lanes.
#[inline(always)]
fn quartics<T, const D: usize>(r: &[T; D], one: T) -> [T; MAX_QUARTICS]
where
    T: Copy + std::ops::Mul<Output = T>,
{
    let mut powers = [[one; 5]; D];
    for k in 0..D {
        for p in 1..5 {
            powers[k][p] = powers[k][p - 1] * r[k];
        }
    }
    let mut m = [one; MAX_QUARTICS];
    for (a, e) in quartic_exponents(D).iter().enumerate() {
        let mut v = powers[0][e[0] as usize];
        for k in 1..D {
            v = v * powers[k][e[k] as usize];
        }
        m[a] = v;
    }
    m
}

/// `C(e)` for the pair separation `r` with `|r|² = r2`: `Σ_α c_α r^α / r2²`.
#[inline(always)]
pub fn correction_at<const D: usize>(c: &Correction, r: &Vector<D>, r2: f64) -> f64 {
    let m = quartics::<f64, D>(r, 1.0);
    let mut sum = 0.0;
    for a in 0..quartic_exponents(D).len() {
        sum += c[a] * m[a];
    }
    sum / (r2 * r2)
}

/// The correction that is 1 in every direction, `(Σ_k e_k²)² = Σ_α (2!/Π_k (α_k/2)!) e^α`
/// over the even α: Monaghan's form.
pub fn isotropic_correction(d: usize) -> Correction {
    let mut c = [0.0; MAX_QUARTICS];
    for (a, e) in quartic_exponents(d).iter().enumerate() {
        if e.iter().all(|&p| p % 2 == 0) {
            // 2!/Π (α_k/2)!: 1 for e_k⁴, 2 for e_k² e_l²
            c[a] = if e.contains(&4) { 1.0 } else { 2.0 };
        }
    }
    c
}

/// The isotropic fourth moment of the continuum, `T_abcd = (δ_ab δ_cd + δ_ac δ_bd +
/// δ_ad δ_bc)/(d + 2)`, component α: `Π_k (α_k − 1)!!/(d + 2)`, zero where an α_k is odd.
fn isotropic_moment(d: usize) -> Correction {
    let mut t = [0.0; MAX_QUARTICS];
    for (a, e) in quartic_exponents(d).iter().enumerate() {
        if e.iter().all(|&p| p % 2 == 0) {
            let double_factorial: f64 = e.iter().map(|&p| if p == 4 { 3.0 } else { 1.0 }).product();
            t[a] = double_factorial / (d as f64 + 2.0);
        }
    }
    t
}

/// Solves `A c = T` ([`isotropic_moment`]) for the first `n` unknowns by Gaussian elimination
/// with partial pivoting; `None` where a pivot is below `1e-10` of the largest diagonal entry.
fn solve_correction(mut a: [[f64; MAX_QUARTICS]; MAX_QUARTICS], d: usize) -> Option<Correction> {
    let n = quartic_exponents(d).len();
    let mut b = isotropic_moment(d);
    let scale = (0..n).map(|k| a[k][k].abs()).fold(0.0, f64::max);
    if !(scale > 0.0 && scale.is_finite()) {
        return None;
    }
    for col in 0..n {
        let mut pivot = col;
        for row in col + 1..n {
            if a[row][col].abs() > a[pivot][col].abs() {
                pivot = row;
            }
        }
        if a[pivot][col].abs() <= 1e-10 * scale {
            return None;
        }
        a.swap(col, pivot);
        b.swap(col, pivot);
        for row in col + 1..n {
            let factor = a[row][col] / a[col][col];
            for k in col..n {
                a[row][k] -= factor * a[col][k];
            }
            b[row] -= factor * b[col];
        }
    }
    let mut c = [0.0; MAX_QUARTICS];
    for row in (0..n).rev() {
        let mut v = b[row];
        for k in row + 1..n {
            v -= a[row][k] * c[k];
        }
        c[row] = v / a[row][row];
    }
    Some(c)
}

/// Fills `out` (one entry per destination particle, the fluid) with each particle's
/// [`Correction`]: the `C_i` for which `Σ_j w_ij C_i(e_ij) e_ij⊗e_ij⊗e_ij⊗e_ij = T`
/// ([`isotropic_moment`]), `w_ij = −V_j F_ij |r_ij|²` (`∇_i W_ij = F_ij r_ij`), over the
/// particle's neighbour list (fluid and ghosts) in list order, so that the bits do not depend
/// on the thread count. Componentwise that is the linear system `Σ_β A_αβ c_β = T_α`,
/// `A_αβ = Σ_j w_ij e_ij^(α+β)`. A particle whose system is singular (too few directions in
/// its support) takes the isotropic correction, Monaghan's form.
pub fn fourth_moment_corrections<K: Kernel<D>, const D: usize, L: Lengths>(
    domain: &Domain<D>,
    list: &NeighbourList,
    lengths: L,
    x: &[Vector<D>],
    volume: &[f64],
    out: &mut [Correction],
) {
    let pass = MomentPass::<K, D, L> {
        domain,
        list,
        lengths,
        x,
        volume,
        n: out.len(),
        _kernel: PhantomData,
    };
    let g = Path::active().group();
    by_groups(&pass, out.par_chunks_mut(g), |out, r| {
        for (o, r) in out.iter_mut().zip(r) {
            *o = *r;
        }
    });
}

/// The fourth-moment corrections over `n` destinations.
struct MomentPass<'a, K, const D: usize, L> {
    domain: &'a Domain<D>,
    list: &'a NeighbourList,
    lengths: L,
    x: &'a [Vector<D>],
    volume: &'a [f64],
    n: usize,
    _kernel: PhantomData<K>,
}

impl<K: Kernel<D>, const D: usize, L: Lengths> GroupPass for MomentPass<'_, K, D, L> {
    type Out = Correction;

    #[inline(always)]
    fn group<V: Wide>(&self, first: usize) -> [Correction; MAX_GROUP] {
        let (lengths, x, n) = (self.lengths, self.x, self.n);
        let image = Image::<D, V>::of(self.domain);
        let far = padding_distance::<K, D>(lengths.largest());
        let terms = quartic_exponents(D).len();
        let group = Group::<V, D>::of(first, n, &lengths, x);
        let (z, one) = (V::splat(0.0), V::splat(1.0));
        let mut a = [[z; MAX_QUARTICS]; MAX_QUARTICS];
        let lists = group_lists::<V>(self.list, first, n);
        let sources = x.len();
        let (xs, vols) = (Source::new(x, sources), Source::new(self.volume, sources));
        for (lanes, pad) in Steps::<V, D>::of(&lists, sources) {
            let (r_ij, r2, _w, f) = pair_geometry_wide::<K, D, L, V>(
                &image, &group.xi, &xs, &lanes, &lengths, &group.h_i, pad, far,
            );
            // w e^α e^β = −V F r2 r^α r^β / r2⁴
            let q = -(f * vols.at(&lanes)) / (r2 * r2 * r2);
            let m = quartics::<V, D>(&r_ij, one);
            for p in 0..terms {
                let qm = q * m[p];
                for c in p..terms {
                    a[p][c] = a[p][c] + qm * m[c];
                }
            }
        }
        let mut sums = [[[0.0; MAX_QUARTICS]; MAX_QUARTICS]; MAX_GROUP];
        for p in 0..terms {
            for c in p..terms {
                let v = a[p][c].sums();
                for (d, s) in sums.iter_mut().enumerate() {
                    s[p][c] = v[d];
                    s[c][p] = v[d];
                }
            }
        }
        // the slots past the path's group are never read
        std::array::from_fn(|d| match d < V::GROUP {
            true => solve_correction(sums[d], D).unwrap_or_else(|| isotropic_correction(D)),
            false => isotropic_correction(D),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_unknown_names_are_refused() {
        for v in ViscousTerm::ALL {
            assert_eq!(ViscousTerm::parse(v.name()), Some(v));
        }
        assert_eq!(ViscousTerm::parse("fatehi"), None);
        assert_eq!(ViscousTerm::default(), ViscousTerm::Monaghan);
        assert_eq!(ViscousTerm::allowed(), "monaghan, morris, corrected");
    }
}
