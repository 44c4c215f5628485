//! Results are bitwise identical for 1 and 2 threads, for every scheme.

use delfin_cases::taylor_green::TaylorGreen;
use delfin_core::schemes::SchemeKind;
use delfin_core::{ParticleSet, Simulation};

fn run(kind: SchemeKind, threads: usize, steps: usize) -> ParticleSet<2> {
    let case = TaylorGreen {
        nx: 24,
        perturb: 0.2,
        ..Default::default()
    };
    let prm = case.scheme_parameters(kind);
    let fluid = case.build_fluid(&prm);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| {
        let mut sim = Simulation::new(prm, fluid, case.domain()).unwrap();
        sim.resort_interval = 4;
        for _ in 0..steps {
            sim.step(f64::INFINITY).unwrap();
        }
        sim.fluid
    })
}

#[test]
fn bitwise_identical_for_one_and_two_threads() {
    for kind in SchemeKind::ALL {
        let a = run(kind, 1, 9);
        let b = run(kind, 2, 9);
        assert!(a == b, "{} differs between 1 and 2 threads", kind.name());
        // and the run did move the particles
        let c = run(kind, 1, 0);
        assert!(a.position != c.position, "{} did not move", kind.name());
    }
}
