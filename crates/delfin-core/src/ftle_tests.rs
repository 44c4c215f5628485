use super::*;
use crate::kernel::WendlandC2;

const DX: f64 = 0.05;
const H: f64 = 2.0 * DX;

/// A closed box (no periodicity) around a jittered 20 × 20 lattice: the particles near its
/// edges have a truncated support, where only the renormalisation keeps the gradient exact.
fn lattice() -> (Domain<2>, Vec<Vector<2>>) {
    let domain = Domain {
        lower: [-2.0, -2.0],
        upper: [3.0, 3.0],
        periodic: [false, false],
    };
    let mut x = Vec::new();
    let mut seed = 12345u64;
    let mut jitter = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 0.2 * DX
    };
    for j in 0..20 {
        for i in 0..20 {
            x.push([
                (i as f64 + 0.5) * DX + jitter(),
                (j as f64 + 0.5) * DX + jitter(),
            ]);
        }
    }
    (domain, x)
}

/// σ of every particle for the map `map` of the configuration `x`, over `tau`.
fn field(
    domain: &Domain<2>,
    x: &[Vector<2>],
    map: impl Fn(&Vector<2>) -> Vector<2>,
    tau: f64,
) -> Vec<f64> {
    let radius = <WendlandC2 as crate::kernel::Kernel<2>>::SUPPORT * H;
    let list = material_neighbours(x, &Boundary::new(), domain, radius, 0.0).expect("grid");
    let volume = vec![DX * DX; x.len()];
    let h = vec![H; x.len()];
    let c = Configuration {
        domain,
        list: &list,
        position: x,
        volume: &volume,
        smoothing_length: &h,
    };
    let d: Vec<Vector<2>> = x
        .iter()
        .map(|p| {
            let q = map(p);
            [q[0] - p[0], q[1] - p[1]]
        })
        .collect();
    let mut out = vec![f64::NAN; x.len()];
    ftle_field_with(KernelKind::WendlandC2, &c, &d, tau, &mut out);
    out
}

#[test]
fn the_identity_map_has_no_stretch() {
    let (domain, x) = lattice();
    let s = field(&domain, &x, |p| *p, 1.0);
    assert!(s.iter().all(|&v| v == 0.0), "σ = 0 to the bit: {s:?}");
}

#[test]
fn a_rigid_motion_has_no_stretch() {
    let (domain, x) = lattice();
    let (sin, cos) = 0.7f64.sin_cos();
    let s = field(
        &domain,
        &x,
        |p| {
            let (a, b) = (p[0] - 0.4, p[1] - 0.6);
            [0.3 + cos * a - sin * b, -0.2 + sin * a + cos * b]
        },
        2.0,
    );
    let worst = s.iter().map(|v| v.abs()).fold(0.0, f64::max);
    assert!(worst < 1e-12, "largest |σ| {worst}");
}

#[test]
fn a_linear_saddle_stretches_at_its_rate_forward_and_backward() {
    let (domain, x) = lattice();
    let (a, tau) = (0.8f64, 0.75f64);
    let (grow, shrink) = ((a * tau).exp(), (-a * tau).exp());
    let forward = field(&domain, &x, |p| [grow * p[0], shrink * p[1]], tau);
    let worst = forward.iter().map(|v| (v - a).abs()).fold(0.0, f64::max);
    assert!(worst < 1e-12, "forward: largest |σ − a| {worst}");
    // backward: the reference configuration is the mapped one, mapped back
    let mapped: Vec<Vector<2>> = x.iter().map(|p| [grow * p[0], shrink * p[1]]).collect();
    let backward = field(&domain, &mapped, |p| [p[0] / grow, p[1] / shrink], -tau);
    let worst = backward.iter().map(|v| (v - a).abs()).fold(0.0, f64::max);
    assert!(worst < 1e-12, "backward: largest |σ − a| {worst}");
}

#[test]
fn a_shear_gives_the_exponent_of_its_singular_value() {
    // X = (x + γ y, y): λ_max(FᵀF) = (2 + γ² + γ √(γ² + 4)) / 2
    let (domain, x) = lattice();
    let (g, tau) = (1.5, 2.0);
    let s = field(&domain, &x, |p| [p[0] + g * p[1], p[1]], tau);
    let exact = 0.5 * (0.5 * (2.0 + g * g + g * (g * g + 4.0f64).sqrt())).ln() / tau;
    let worst = s.iter().map(|v| (v - exact).abs()).fold(0.0, f64::max);
    assert!(worst < 1e-12, "largest |σ − σ_exact| {worst}");
}

#[test]
fn a_nonlinear_map_is_not_exact() {
    // the gradient of a quadratic map is exact only to the truncation error: the test can fail
    let (domain, x) = lattice();
    let s = field(&domain, &x, |p| [p[0] + 2.0 * p[1] * p[1], p[1]], 1.0);
    // F = [[1, 4y], [0, 1]]: σ depends on y, so the field is not uniform
    let (lo, hi) = s
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(l, h), &v| (l.min(v), h.max(v)));
    assert!(hi - lo > 0.5, "range {lo} to {hi}");
}
