//! Unit tests of the consistent-shifting terms of the rates pass (Sun et al. 2019, CMAME
//! 348:912; docs/theory.md §7.2–7.3), on a small periodic lattice. Each test isolates the new terms as
//! the difference between the rates with δu and without, so that the classic terms (tested
//! elsewhere) drop out:
//! `D_i = Dρ_i(u, δu) − Dρ_i(u) = −ρ_i ⟨∇·δu⟩_i + ⟨∇·(ρδu)⟩_i` and
//! `E_i = Du_i(u, δu) − Du_i(u) = ⟨∇·(u ⊗ δu)⟩_i − u_i ⟨∇·δu⟩_i`.

use super::rates::{rates, RateInputs, RateOutputs};
use crate::domain::Domain;
use crate::kernel::{Kernel, WendlandC2};
use crate::neighbours::{CellGrid, NeighbourList};
use crate::smoothing::Uniform;
use crate::vector::Vector;
use crate::viscosity::Viscosity;

const N: usize = 16;
const DX: f64 = 1.0 / N as f64;
const H: f64 = 2.0 * DX;

struct Lattice {
    domain: Domain<2>,
    x: Vec<Vector<2>>,
    list: NeighbourList,
}

/// A periodic N × N lattice, each point moved by `jitter(i)` (in Δx).
fn lattice(jitter: impl Fn(usize) -> Vector<2>) -> Lattice {
    let domain = Domain::periodic([0.0, 0.0], [1.0, 1.0]);
    let mut x = Vec::new();
    for j in 0..N {
        for i in 0..N {
            let d = jitter(x.len());
            x.push([(i as f64 + 0.5 + d[0]) * DX, (j as f64 + 0.5 + d[1]) * DX]);
        }
    }
    let radius = <WendlandC2 as Kernel<2>>::SUPPORT * H;
    let mut grid = CellGrid::default();
    grid.build(&x, &domain, radius).unwrap();
    let mut list = NeighbourList::default();
    list.build(&x, &x, &grid, &domain, radius, true);
    Lattice { domain, x, list }
}

/// A reproducible number in [−1, 1) from an index (a 64-bit LCG step).
fn noise(i: usize, salt: u64) -> f64 {
    let s = (i as u64 ^ salt)
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    ((s >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
}

/// The non-diffusive rates (Du, Dρ) of the lattice with velocities `u`, densities `rho` and
/// shifting velocity `shift` (None: the classic rates). TIC off, no δ-term or viscosity in
/// these outputs.
fn rates_of(
    lat: &Lattice,
    u: &[Vector<2>],
    rho: &[f64],
    shift: Option<&[Vector<2>]>,
) -> (Vec<Vector<2>>, Vec<f64>) {
    let n = lat.x.len();
    let volume = vec![DX * DX; n];
    let p: Vec<f64> = rho.iter().map(|r| 100.0 * (r - 1.0)).collect();
    let zero = vec![[0.0; 2]; n];
    let inputs = RateInputs {
        domain: &lat.domain,
        list: &lat.list,
        lengths: Uniform { h: H, dx: DX },
        x: &lat.x,
        u,
        rho,
        p: &p,
        volume: &volume,
        grad_rho: &zero,
        rdgc: false,
        tic: false,
        lambda: None,
        delta: 0.1,
        c0: 10.0,
        viscosity: Viscosity::Physical {
            k_nu: 0.08,
            rho0: 1.0,
        },
        viscous_correction: &[],
        shift_velocity: shift,
        body_force: [0.0; 2],
    };
    let mut du = vec![[0.0; 2]; n];
    let mut drho = vec![0.0; n];
    let mut ddu = vec![[0.0; 2]; n];
    let mut ddrho = vec![0.0; n];
    rates::<WendlandC2, 2, true, Uniform>(
        &inputs,
        RateOutputs {
            du: &mut du,
            drho: &mut drho,
            diffusive_du: &mut ddu,
            diffusive_drho: &mut ddrho,
        },
    );
    (du, drho)
}

/// `D_i` and `E_i` of the module header.
fn consistent_terms(
    lat: &Lattice,
    u: &[Vector<2>],
    rho: &[f64],
    shift: &[Vector<2>],
) -> (Vec<Vector<2>>, Vec<f64>) {
    let (du_s, drho_s) = rates_of(lat, u, rho, Some(shift));
    let (du_c, drho_c) = rates_of(lat, u, rho, None);
    let e = du_s
        .iter()
        .zip(&du_c)
        .map(|(a, b)| [a[0] - b[0], a[1] - b[1]])
        .collect();
    let d = drho_s.iter().zip(&drho_c).map(|(a, b)| a - b).collect();
    (e, d)
}

fn largest(v: impl Iterator<Item = f64>) -> f64 {
    v.fold(0.0, |m, x| m.max(x.abs()))
}

#[test]
fn consistent_terms_vanish_on_a_uniform_field_for_any_shift() {
    // uniform ρ and u on a perfect lattice: D_i = 2ρ δu_i·Σ_j ∇W V_j and
    // E_i = 2u (δu_i·Σ_j ∇W V_j), zero by the lattice's symmetry, whatever δu is
    let lat = lattice(|_| [0.0, 0.0]);
    let n = lat.x.len();
    let u = vec![[0.3, -0.2]; n];
    let rho = vec![1.0; n];
    let shift: Vec<Vector<2>> = (0..n)
        .map(|i| [0.05 * noise(i, 1), 0.05 * noise(i, 2)])
        .collect();
    let (e, d) = consistent_terms(&lat, &u, &rho, &shift);
    // scale of one term: ρ |δu| |∇W| V summed over ~12 neighbours ≈ 0.05 × 12 / h
    let scale = 0.05 * 12.0 / H;
    assert!(
        largest(d.iter().copied()) < 1e-12 * scale,
        "D {:e}",
        largest(d.into_iter())
    );
    assert!(largest(e.iter().flatten().copied()) < 1e-12 * scale);
    // and a non-zero δu with a non-uniform density does give a term (the test can fail)
    let rho: Vec<f64> = (0..n).map(|i| 1.0 + 0.01 * noise(i, 3)).collect();
    let (_, d) = consistent_terms(&lat, &u, &rho, &shift);
    assert!(largest(d.into_iter()) > 1e-6 * scale);
}

#[test]
fn consistent_continuity_is_exact_for_a_linear_density_and_uniform_shift() {
    // ρ linear about particle i0 (over its support), δu = c uniform: the continuum term is
    // δu·∇ρ = c·g, and the discrete one is c·(Σ_j (r_j − r_i) ⊗ ∇_i W_ij V_j)ᵀ g ρ0 exactly,
    // the lattice moment M that renormalisation would divide out (here computed directly)
    let lat = lattice(|_| [0.0, 0.0]);
    let n = lat.x.len();
    let i0 = N * (N / 2) + N / 2;
    let g = [0.03, -0.02];
    let c = [0.04, 0.01];
    let rho: Vec<f64> = (0..n)
        .map(|j| {
            let r = lat.domain.displacement(&lat.x[j], &lat.x[i0]);
            1.0 + g[0] * r[0] + g[1] * r[1]
        })
        .collect();
    let u = vec![[0.0; 2]; n];
    let shift = vec![c; n];
    let (_, d) = consistent_terms(&lat, &u, &rho, &shift);
    let mut moment = [[0.0; 2]; 2];
    for &j in lat.list.of(i0) {
        let r_ij = lat.domain.displacement(&lat.x[i0], &lat.x[j as usize]);
        let r = (r_ij[0] * r_ij[0] + r_ij[1] * r_ij[1]).sqrt();
        let (_, f) = <WendlandC2 as Kernel<2>>::value_and_factor(r, H);
        for a in 0..2 {
            for b in 0..2 {
                // (r_j − r_i)_a (∇_i W)_b V_j
                moment[a][b] += -r_ij[a] * f * r_ij[b] * DX * DX;
            }
        }
    }
    let mut expected = 0.0;
    for a in 0..2 {
        for b in 0..2 {
            expected += c[b] * moment[a][b] * g[a];
        }
    }
    let exact = c[0] * g[0] + c[1] * g[1];
    assert!(
        (d[i0] - expected).abs() < 1e-12,
        "{} vs {}",
        d[i0],
        expected
    );
    // and the lattice moment is close to the identity (within 1 %, Wendland C2 at h = 2Δx)
    assert!(
        (expected - exact).abs() < 0.01 * exact.abs(),
        "{expected} vs {exact}"
    );
}

#[test]
fn sum_form_of_the_shift_flux_conserves_volume() {
    // the sum form ⟨∇·(ρδu)⟩_i = Σ_j (ρ_j δu_j + ρ_i δu_i)·∇_i W_ij V_j is antisymmetric in
    // the pair, so Σ_i V_i ⟨∇·(ρδu)⟩_i = 0 to round-off (what conserves Σ m/ρ); it is D_i
    // with the difference form −ρ_i ⟨∇·δu⟩_i removed, that being Dρ_i(u := δu) classic
    let lat = lattice(|i| [0.2 * noise(i, 4), 0.2 * noise(i, 5)]);
    let n = lat.x.len();
    let u: Vec<Vector<2>> = (0..n).map(|i| [noise(i, 6), noise(i, 7)]).collect();
    let rho: Vec<f64> = (0..n).map(|i| 1.0 + 0.02 * noise(i, 8)).collect();
    let shift: Vec<Vector<2>> = (0..n)
        .map(|i| [0.05 * noise(i, 9), 0.05 * noise(i, 10)])
        .collect();
    let (_, d) = consistent_terms(&lat, &u, &rho, &shift);
    let (_, difference_form) = rates_of(&lat, &shift, &rho, None);
    let volume = DX * DX;
    let (mut total, mut size) = (0.0, 0.0);
    for i in 0..n {
        let flux = d[i] - difference_form[i];
        total += volume * flux;
        size += volume * flux.abs();
    }
    assert!(size > 1e-3, "the flux term is not trivially zero: {size}");
    assert!(
        total.abs() < 1e-13 * size,
        "Σ V ∇·(ρδu) = {total:e} of {size:e}"
    );
}

#[test]
fn shift_momentum_flux_is_antisymmetric() {
    // E_i + u_i ⟨∇·δu⟩_i = ⟨∇·(u ⊗ δu)⟩_i, a sum form: Σ_i V_i of it is zero to round-off
    // (uniform V); ⟨∇·δu⟩_i = −Dρ_i(u := δu)/ρ_i classic
    let lat = lattice(|i| [0.2 * noise(i, 11), 0.2 * noise(i, 12)]);
    let n = lat.x.len();
    let u: Vec<Vector<2>> = (0..n).map(|i| [noise(i, 13), noise(i, 14)]).collect();
    let rho = vec![1.0; n];
    let shift: Vec<Vector<2>> = (0..n)
        .map(|i| [0.05 * noise(i, 15), 0.05 * noise(i, 16)])
        .collect();
    let (e, _) = consistent_terms(&lat, &u, &rho, &shift);
    let (_, drho_shift) = rates_of(&lat, &shift, &rho, None);
    let (mut total, mut size) = ([0.0; 2], 0.0);
    for i in 0..n {
        let div = -drho_shift[i] / rho[i];
        for k in 0..2 {
            let flux = e[i][k] + u[i][k] * div;
            total[k] += flux;
            size += flux.abs();
        }
    }
    assert!(size > 1e-3, "the flux term is not trivially zero: {size}");
    for t in total {
        assert!(t.abs() < 1e-13 * size, "Σ ∇·(u⊗δu) = {t:e} of {size:e}");
    }
}
