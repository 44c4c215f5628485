//! Runs that restart: thread independence with walls, a run stopped after a checkpoint and
//! resumed ends bitwise identical to one that ran through (every scheme, walls and bodies,
//! the Taylor–Green case too), and a checkpoint of another version is refused.

use crate::common;

use common::{fluid_bits, options, out_dir, run};
use delfin_cases::driver::{DriverOptions, Silent};
use delfin_cases::taylor_green::TaylorGreen;
use delfin_cases::walls::cavity::Cavity;
use delfin_cases::walls::hydrostatic::Hydrostatic;
use delfin_cases::Case;
use delfin_core::{SchemeKind, Simulation};

#[test]
fn wall_runs_do_not_depend_on_the_thread_count() {
    let h = Hydrostatic {
        nx: 16,
        tf: 0.1,
        disc_radius: 0.15,
        disc_free: true,
        disc_density: 1.5,
        ..Default::default()
    };
    let a = run(&h, &options("threads1", 1));
    let b = run(&h, &options("threads2", 2));
    assert_eq!(fluid_bits(&a.sim), fluid_bits(&b.sim));
}

/// A run stopped after a checkpoint and resumed ends bitwise identical to one that ran
/// through, fluid, bodies and time series alike: a fixed-wall case with every wall treatment,
/// a free body, and the Taylor–Green vortex with every scheme.
#[test]
fn resumed_runs_are_bitwise_identical() {
    let mut cases: Vec<(Box<dyn Case>, f64, f64)> = vec![
        (
            Box::new(Cavity {
                nx: 16,
                tf: 0.6,
                output_interval: 0.1,
                ..Default::default()
            }),
            0.2,
            0.45,
        ),
        (
            Box::new(Hydrostatic {
                nx: 16,
                tf: 0.2,
                output_interval: 0.02,
                disc_radius: 0.15,
                disc_free: true,
                disc_density: 2.0,
                ..Default::default()
            }),
            0.05,
            0.13,
        ),
    ];
    for scheme in ["wcsph", "tvf", "edac"] {
        let cavity = Cavity {
            nx: 12,
            tf: 0.3,
            output_interval: 0.05,
            scheme: scheme.parse().unwrap(),
            ..Default::default()
        };
        cases.push((Box::new(cavity), 0.1, 0.22));
    }
    for kind in SchemeKind::ALL {
        let vortex = TaylorGreen {
            nx: 16,
            perturb: 0.1,
            tf: 0.15,
            output_interval: 0.03,
            ..Default::default()
        }
        .with_scheme(kind);
        cases.push((Box::new(vortex), 0.05, 0.11));
    }
    for (preset, every, stop) in cases {
        let preset = preset.as_ref();
        let label = preset.resolved().replace('\n', "; ");
        // the run through writes no checkpoints: writing one changes nothing in a run
        let mut through = options("through", 2);
        through.checkpoint_every = None;
        through.snapshots = true;
        let a = run(preset, &through);
        let mut stopped = options("stopped", 2);
        stopped.checkpoint_every = Some(every);
        stopped.snapshots = true;
        stopped.stop_at = Some(stop);
        let s = run(preset, &stopped);
        assert!(s.sim.time() < preset.setup().unwrap().tf);
        let mut resumed = stopped.clone();
        resumed.stop_at = None;
        let b = delfin_cases::driver::run(preset, &resumed, true, &mut Silent).expect("resume");
        assert_eq!(fluid_bits(&a.sim), fluid_bits(&b.sim), "{label}");
        for file in [
            "bodies.csv",
            "series.csv",
            "metrics.csv",
            "shift.csv",
            "fluid.pvd",
        ] {
            let x = std::fs::read_to_string(through.out.join(file));
            let y = std::fs::read_to_string(stopped.out.join(file));
            assert_eq!(x.is_ok(), y.is_ok(), "{label} {file}");
            if let (Ok(x), Ok(y)) = (x, y) {
                assert_eq!(x, y, "{label} {file}");
            }
        }
    }
}

/// A checkpoint written by another version is refused, with both versions named.
#[test]
fn checkpoint_from_another_version_is_refused() {
    let dir = out_dir("version");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(delfin_cases::driver::checkpoint::FILE);
    let mut c = delfin_io::checkpoint::Checkpoint::new("delfin 0.0.1");
    c.put_f64("time", &[0.5]);
    c.write(&path).unwrap();
    let setup = Cavity {
        nx: 12,
        ..Default::default()
    }
    .setup()
    .unwrap();
    let mut sim =
        Simulation::with_boundary(setup.parameters, setup.fluid, setup.boundary, setup.domain)
            .unwrap();
    let e = delfin_cases::driver::checkpoint::restore(&path, &mut sim)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("delfin 0.0.1") && e.contains("incompatible"),
        "{e}"
    );
    assert!(
        e.contains(&delfin_cases::driver::checkpoint::program()),
        "{e}"
    );
}

fn bits(sim: &Simulation<2>) -> Vec<u64> {
    let f = &sim.fluid;
    let mut v: Vec<u64> = f.id.clone();
    for set in [&f.position, &f.velocity] {
        v.extend(set.iter().flatten().map(|x| x.to_bits()));
    }
    for set in [&f.density, &f.smoothing_length] {
        v.extend(set.iter().map(|x| x.to_bits()));
    }
    for b in sim.boundary.bodies() {
        v.extend(b.state.centre.iter().map(|x| x.to_bits()));
        v.extend(b.loads.force.iter().map(|x| x.to_bits()));
    }
    v
}

/// A checkpoint carries the particle count and the smoothing lengths as they are when it is
/// written: a run whose particles were removed and whose lengths were changed after the start
/// (as adaptive refinement will do) resumes from its checkpoint bitwise identical to the run
/// that went on.
#[test]
fn a_checkpoint_after_particles_changed_resumes_bit_for_bit() {
    let preset = Hydrostatic {
        nx: 14,
        disc_radius: 0.15,
        disc_free: true,
        disc_density: 2.0,
        ..Default::default()
    };
    let build = || {
        let s = preset.setup().unwrap();
        Simulation::with_boundary(s.parameters, s.fluid, s.boundary, s.domain).unwrap()
    };
    let mut sim = build();
    let n0 = sim.fluid.len();
    for _ in 0..5 {
        sim.step(f64::INFINITY).unwrap();
    }
    // remove a few particles and give others a smaller smoothing length
    for i in [3, 40, 77] {
        sim.fluid.swap_remove(i);
    }
    for i in 0..10 {
        sim.fluid.smoothing_length[i] *= 0.95;
    }
    sim.resize().unwrap();
    assert!(!sim.lengths().is_uniform());
    for _ in 0..3 {
        sim.step(f64::INFINITY).unwrap();
    }
    let dir = std::env::temp_dir().join(format!("delfin-restart-count-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(delfin_cases::driver::checkpoint::FILE);
    let options = DriverOptions {
        out: dir.clone(),
        threads: 1,
        snapshots: false,
        checkpoint_every: Some(1.0),
        stop_at: None,
    };
    delfin_cases::driver::checkpoint::write(&path, &sim, &preset.resolved(), &options).unwrap();
    for _ in 0..6 {
        sim.step(f64::INFINITY).unwrap();
    }
    let mut resumed = build();
    assert_eq!(resumed.fluid.len(), n0);
    delfin_cases::driver::checkpoint::restore(&path, &mut resumed).unwrap();
    assert_eq!(resumed.fluid.len(), n0 - 3);
    assert!(!resumed.lengths().is_uniform());
    for _ in 0..6 {
        resumed.step(f64::INFINITY).unwrap();
    }
    assert!(bits(&sim) == bits(&resumed));
    let _ = std::fs::remove_dir_all(&dir);
}
