//! TVF's and EDAC's pair terms, one evaluation on a small 2D lattice (docs/theory.md §10.2–10.3): TVF's
//! pressure, viscous and artificial-stress terms and its background-pressure (transport) term
//! conserve momentum; EDAC's pressure diffusion conserves Σ m p; EDAC's pressure term vanishes
//! for a uniform pressure on a perturbed lattice (p̄ removed), where TVF's does not; and the
//! transport term pushes a displaced particle back to its lattice site.

use super::{PressureLaw, Tvf};
use crate::boundary::Boundary;
use crate::context::Evaluation;
use crate::domain::Domain;
use crate::kernel::QuinticSpline;
use crate::particles::ParticleSet;
use crate::schemes::wcsph::tests::{lattice, total, Rng};
use crate::schemes::{Scheme, SchemeKind, SchemeParameters};

const N: usize = 16;
const DX: f64 = 1.0 / N as f64;

fn evaluated(
    kind: SchemeKind,
    law: PressureLaw,
    fluid: &mut ParticleSet<2>,
    uhat: Option<&[[f64; 2]]>,
) -> Tvf<QuinticSpline, 2> {
    let domain = Domain::periodic([0.0; 2], [1.0; 2]);
    let prm = SchemeParameters::preset(kind, DX, 1.0, 10.0, 0.01, 1.0);
    let mut scheme = Tvf::<QuinticSpline, 2>::with_law(prm, law);
    let mut boundary = Boundary::new();
    let mut context = Evaluation::new(prm.evaluation_settings());
    context.resize(fluid, &boundary.ghosts);
    scheme.resize(fluid.len(), &boundary).unwrap();
    if let Some(v) = uhat {
        scheme.uhat.copy_from_slice(v);
    }
    scheme
        .evaluate(fluid, &mut boundary, &domain, &mut context, 0.0)
        .unwrap();
    scheme
}

fn random_fluid(seed: u64) -> (ParticleSet<2>, Vec<[f64; 2]>) {
    let mut rng = Rng::new(seed);
    let domain = Domain::periodic([0.0; 2], [1.0; 2]);
    let mut fluid = lattice(
        N,
        DX,
        DX,
        0.25,
        &mut rng,
        &domain,
        |r, _| [r.between(-1.0, 1.0), r.between(-1.0, 1.0)],
        |_, _| 1.0,
    );
    for p in fluid.pressure.iter_mut() {
        *p = rng.between(-1.0, 1.0);
    }
    let uhat = (0..fluid.len())
        .map(|i| {
            [
                fluid.velocity[i][0] + rng.between(-0.1, 0.1),
                fluid.velocity[i][1],
            ]
        })
        .collect();
    (fluid, uhat)
}

#[test]
fn tvf_momentum_and_transport_terms_conserve_momentum() {
    let (mut fluid, uhat) = random_fluid(31);
    let s = evaluated(
        SchemeKind::Tvf,
        PressureLaw::StateEquation,
        &mut fluid,
        Some(&uhat),
    );
    // (σ_i⁻² + σ_j⁻²) times p̃_ij, η̄_ij (r·∇W)/(r² + η²) u_ij, ½(A_i + A_j)·∇W and p_b ∇W: each
    // antisymmetric in (i, j), and a_i carries 1/m_i, so Σ m a cancels pair by pair to the
    // round-off of N sums of ~28 terms (1e-13 of Σ m|a| is ~500 ulps of it)
    for (name, v) in [("a", &s.au), ("â", &s.auhat)] {
        let (t, m) = total(&fluid, v);
        assert!(m > 0.0 && t < 1e-13 * m, "TVF Σ m {name} = {t:e} of {m:e}");
    }
}

#[test]
fn edac_pressure_diffusion_conserves_the_pressure_sum() {
    // at rest, EDAC's pressure rate is its diffusion alone, (1/m_i)(σ_i⁻² + σ_j⁻²) η_ij
    // (r·∇W)/(r² + η²) (p_i − p_j), with η_ij symmetric: Σ m_i ṗ_i = 0 to round-off
    let (mut fluid, _) = random_fluid(32);
    fluid.velocity.iter_mut().for_each(|u| *u = [0.0; 2]);
    let s = evaluated(SchemeKind::Edac, PressureLaw::Edac, &mut fluid, None);
    let (mut sum, mut magnitude) = (0.0, 0.0);
    for i in 0..fluid.len() {
        sum += fluid.mass[i] * s.ap[i];
        magnitude += (fluid.mass[i] * s.ap[i]).abs();
    }
    assert!(
        magnitude > 0.0 && sum.abs() < 1e-13 * magnitude,
        "{sum:e} of {magnitude:e}"
    );
}

#[test]
fn edac_removes_a_uniform_pressure_and_tvf_does_not() {
    let (mut fluid, _) = random_fluid(33);
    fluid.velocity.iter_mut().for_each(|u| *u = [0.0; 2]);
    // a power of two, so the neighbourhood mean p̄ of a uniform p is p exactly
    fluid.pressure.iter_mut().for_each(|p| *p = 2.0);
    let zero = vec![[0.0; 2]; fluid.len()];
    let edac = evaluated(
        SchemeKind::Edac,
        PressureLaw::Edac,
        &mut fluid.clone(),
        Some(&zero),
    );
    // at rest (u = ũ = 0) only the pressure term is left, with p − p̄ = 0 in every pair
    for i in 0..fluid.len() {
        assert_eq!(edac.au[i], [0.0, 0.0], "EDAC at {i}");
        assert_eq!(edac.ap[i], 0.0, "EDAC ṗ at {i}");
    }
    // TVF's pressure comes from the summation density, which the perturbed lattice makes
    // uneven: its pressure term does not vanish (the EDAC check is not empty)
    let tvf = evaluated(
        SchemeKind::Tvf,
        PressureLaw::StateEquation,
        &mut fluid,
        Some(&zero),
    );
    let largest = tvf.au.iter().flatten().fold(0.0f64, |m, a| m.max(a.abs()));
    assert!(largest > 1e-3, "TVF {largest:e}");
}

#[test]
fn the_transport_term_pushes_a_displaced_particle_back() {
    let mut rng = Rng::new(0);
    let domain = Domain::periodic([0.0; 2], [1.0; 2]);
    let mut fluid = lattice(
        N,
        DX,
        DX,
        0.0,
        &mut rng,
        &domain,
        |_, _| [0.0; 2],
        |_, _| 1.0,
    );
    let regular = evaluated(
        SchemeKind::Tvf,
        PressureLaw::StateEquation,
        &mut fluid.clone(),
        None,
    );
    // a regular lattice: −p_b (σ_i⁻² + σ_j⁻²) ∇W cancels between the pairs at ±r; one pair
    // term is ~p_b Δx⁴ |∇W|/m ~ 1e2 (p_b = ρ0 c0²), so 1e-11 is round-off
    let largest = regular
        .auhat
        .iter()
        .flatten()
        .fold(0.0f64, |m, a| m.max(a.abs()));
    assert!(largest < 1e-11, "{largest:e}");
    let k = N * (N / 2) + N / 2;
    let d = [0.2 * DX, -0.1 * DX];
    fluid.position[k] = [fluid.position[k][0] + d[0], fluid.position[k][1] + d[1]];
    let s = evaluated(
        SchemeKind::Tvf,
        PressureLaw::StateEquation,
        &mut fluid,
        None,
    );
    let a = s.auhat[k];
    let dot = a[0] * d[0] + a[1] * d[1];
    assert!(
        dot < -0.9 * a[0].hypot(a[1]) * d[0].hypot(d[1]),
        "â {a:?} against d {d:?}"
    );
}
