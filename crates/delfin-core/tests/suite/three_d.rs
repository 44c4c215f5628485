//! The schemes compile and behave in 3D: a periodic lattice of fluid at rest stays at rest
//! (every pair force cancels by symmetry), and a uniform translation is carried unchanged
//! (Galilean invariance of the pair terms), for every scheme.

use delfin_core::schemes::SchemeKind;
use delfin_core::{Domain, ParticleSet, SchemeParameters, Simulation};

fn lattice(n: usize, velocity: [f64; 3], h: f64) -> ParticleSet<3> {
    let dx = 1.0 / n as f64;
    let mut set = ParticleSet::with_capacity(n * n * n);
    for k in 0..n {
        for j in 0..n {
            for i in 0..n {
                let x = [
                    (i as f64 + 0.5) * dx,
                    (j as f64 + 0.5) * dx,
                    (k as f64 + 0.5) * dx,
                ];
                set.push(
                    x,
                    velocity,
                    1.0,
                    0.0,
                    dx * dx * dx,
                    h,
                    (k * n * n + j * n + i) as u64,
                );
            }
        }
    }
    set
}

#[test]
fn lattice_at_rest_and_in_translation_stays_so_in_3d() {
    let n = 10;
    let dx = 1.0 / n as f64;
    for kind in SchemeKind::ALL {
        for velocity in [[0.0; 3], [0.3, -0.2, 0.1]] {
            let prm = SchemeParameters::preset(kind, dx, 1.0, 10.0, 0.01, 1.0);
            let fluid = lattice(n, velocity, prm.h());
            let mut sim =
                Simulation::new(prm, fluid, Domain::periodic([0.0; 3], [1.0; 3])).unwrap();
            for _ in 0..3 {
                sim.step(f64::INFINITY).unwrap();
            }
            let t = sim.time();
            for (i, (x, u)) in sim
                .fluid
                .position
                .iter()
                .zip(&sim.fluid.velocity)
                .enumerate()
            {
                for c in 0..3 {
                    assert!(
                        (u[c] - velocity[c]).abs() < 1e-9,
                        "{} u {:?} at {i}",
                        kind.name(),
                        u
                    );
                }
                // the particle moved with the translation (modulo the periodic box)
                let k = i;
                let start = [
                    (k % n) as f64 + 0.5,
                    ((k / n) % n) as f64 + 0.5,
                    (k / (n * n)) as f64 + 0.5,
                ];
                for c in 0..3 {
                    let expected = start[c] * dx + velocity[c] * t;
                    let d = (x[c] - expected) - (x[c] - expected).round();
                    assert!(d.abs() < 1e-9, "{} x {:?} at {i}", kind.name(), x);
                }
            }
        }
    }
}
