//! WCSPH's pair terms, one evaluation on a small 2D lattice (docs/theory.md §10.1): the pressure and
//! Morris viscous terms conserve momentum (Σ m a = 0 to round-off on a randomly perturbed
//! periodic lattice), so does XSPH (Σ m (ẋ − u) = 0), a uniform translation gives no density
//! rate, and the viscous term of a quadratic shear is ν∇²u within the lattice bias.

use super::Wcsph;
use crate::boundary::Boundary;
use crate::context::Evaluation;
use crate::domain::Domain;
use crate::kernel::QuinticSpline;
use crate::particles::ParticleSet;
use crate::schemes::{Scheme, SchemeKind, SchemeParameters};

pub(crate) struct Rng(u64);

impl Rng {
    pub(crate) fn new(seed: u64) -> Self {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }

    /// Uniform in [a, b) (xorshift64*, Vigna 2016).
    pub(crate) fn between(&mut self, a: f64, b: f64) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let v = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11;
        a + (b - a) * (v as f64 / (1u64 << 53) as f64)
    }
}

/// `n × n` particles at spacing `dx`, each coordinate moved by up to ±`perturb` Δx, with
/// velocity `u(x)`, density `rho(x)` and mass ρ Δx².
#[allow(clippy::too_many_arguments)]
pub(crate) fn lattice(
    n: usize,
    dx: f64,
    h: f64,
    perturb: f64,
    rng: &mut Rng,
    domain: &Domain<2>,
    mut u: impl FnMut(&mut Rng, &[f64; 2]) -> [f64; 2],
    mut rho: impl FnMut(&mut Rng, &[f64; 2]) -> f64,
) -> ParticleSet<2> {
    let mut set = ParticleSet::with_capacity(n * n);
    for k in 0..n * n {
        let mut x = [
            ((k % n) as f64 + 0.5 + perturb * rng.between(-1.0, 1.0)) * dx,
            ((k / n) as f64 + 0.5 + perturb * rng.between(-1.0, 1.0)) * dx,
        ];
        domain.wrap(&mut x);
        let (v, r) = (u(rng, &x), rho(rng, &x));
        set.push(x, v, r, 0.0, r * dx * dx, h, k as u64);
    }
    set
}

/// Σ m_i v_i and Σ m_i |v_i|.
pub(crate) fn total(f: &ParticleSet<2>, v: &[[f64; 2]]) -> (f64, f64) {
    let (mut t, mut m) = ([0.0; 2], 0.0);
    for i in 0..f.len() {
        for k in 0..2 {
            t[k] += f.mass[i] * v[i][k];
        }
        m += f.mass[i] * v[i][0].hypot(v[i][1]);
    }
    (t[0].hypot(t[1]), m)
}

const N: usize = 16;
const DX: f64 = 1.0 / N as f64;
const NU: f64 = 0.01;

fn evaluated(fluid: &mut ParticleSet<2>, domain: &Domain<2>) -> Wcsph<QuinticSpline, 2> {
    let prm = SchemeParameters::preset(SchemeKind::Wcsph, DX, 1.0, 10.0, NU, 1.0);
    let mut scheme = Wcsph::<QuinticSpline, 2>::new(prm);
    let mut boundary = Boundary::new();
    let mut context = Evaluation::new(prm.evaluation_settings());
    context.resize(fluid, &boundary.ghosts);
    scheme.resize(fluid.len(), &boundary).unwrap();
    scheme
        .evaluate(fluid, &mut boundary, domain, &mut context, 0.0)
        .unwrap();
    scheme
}

#[test]
fn pressure_viscosity_and_xsph_conserve_momentum() {
    let mut rng = Rng::new(21);
    let domain = Domain::periodic([0.0; 2], [1.0; 2]);
    let mut fluid = lattice(
        N,
        DX,
        DX,
        0.25,
        &mut rng,
        &domain,
        |r, _| [r.between(-1.0, 1.0), r.between(-1.0, 1.0)],
        |r, _| 1.0 + r.between(-0.01, 0.01),
    );
    let s = evaluated(&mut fluid, &domain);
    // m_i m_j (p_i/ρ_i² + p_j/ρ_j²) ∇_i W_ij and m_i m_j 4ν (r·∇W)/((ρ_i + ρ_j)(r² + η²)) u_ij
    // are antisymmetric in (i, j): N sums of ~28 terms, 1e-13 of Σ m|a| is ~500 ulps of it
    let (t, m) = total(&fluid, &s.au);
    assert!(m > 0.0 && t < 1e-13 * m, "Σ m a = {t:e} of {m:e}");
    // XSPH: −ε m_i m_j u_ij W_ij/ρ̄_ij, antisymmetric too
    let xsph: Vec<_> = (0..fluid.len())
        .map(|i| {
            [
                s.ax[i][0] - fluid.velocity[i][0],
                s.ax[i][1] - fluid.velocity[i][1],
            ]
        })
        .collect();
    let (t, m) = total(&fluid, &xsph);
    assert!(m > 0.0 && t < 1e-13 * m, "Σ m (ẋ − u) = {t:e} of {m:e}");
}

#[test]
fn a_uniform_translation_has_no_density_rate_and_no_viscous_force() {
    let mut rng = Rng::new(22);
    let domain = Domain::periodic([0.0; 2], [1.0; 2]);
    // ρ = ρ0, so p = 0 (Tait): the only pair terms are the differences of u, all zero
    let mut fluid = lattice(
        N,
        DX,
        DX,
        0.25,
        &mut rng,
        &domain,
        |_, _| [0.4, -0.3],
        |_, _| 1.0,
    );
    let s = evaluated(&mut fluid, &domain);
    for i in 0..fluid.len() {
        assert_eq!(s.arho[i], 0.0, "{i}");
        assert_eq!(s.au[i], [0.0, 0.0], "{i}");
        assert_eq!(s.ax[i], [0.4, -0.3], "{i}");
    }
}

#[test]
fn the_morris_term_of_a_quadratic_shear_is_nu_times_its_laplacian() {
    let mut rng = Rng::new(0);
    let domain = Domain {
        lower: [-1.0; 2],
        upper: [2.0; 2],
        periodic: [false; 2],
    };
    let (n, a) = (20, 2.0);
    // u = a (y², 0) at ρ = ρ0 (p = 0): 2ν Σ_j V_j (r·∇W)/(r² + 0.01h²) u_ij → ν ∇²u = 2aν e_x
    let mut fluid = lattice(
        n,
        DX,
        DX,
        0.0,
        &mut rng,
        &domain,
        |_, x| [a * x[1] * x[1], 0.0],
        |_, _| 1.0,
    );
    let s = evaluated(&mut fluid, &domain);
    let side = n as f64 * DX;
    let reach = 3.0 * DX;
    let mut count = 0;
    for i in 0..fluid.len() {
        let x = fluid.position[i];
        if x.iter().all(|&c| c > reach && c < side - reach) {
            count += 1;
            // lattice bias of the quintic spline at h = Δx with the 0.01h² regulariser:
            // measured −0.60 % (the same at every interior particle: ∇²u is uniform); 1.5 %
            let want = 2.0 * a * NU;
            assert!(
                (s.au[i][0] - want).abs() < 0.015 * want,
                "{:?} against {want}",
                s.au[i]
            );
            assert!(s.au[i][1].abs() < 1e-14, "{:?}", s.au[i]);
        }
    }
    assert!(count > 100);
}
