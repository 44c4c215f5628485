//! What the wall and body tests share: run directories, driver options, a lattice around a
//! disc, a run that must complete, and the bits of a run's state.

#![allow(dead_code)]

use delfin_cases::driver::{DriverOptions, Finished, Silent};
use delfin_cases::numerics::geometry::fluid_lattice;
use delfin_cases::Case;
use delfin_core::Simulation;
use std::path::PathBuf;

pub fn out_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("delfin-walls-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

pub fn options(name: &str, threads: usize) -> DriverOptions {
    DriverOptions {
        out: out_dir(name),
        threads,
        snapshots: false,
        checkpoint_every: None,
        stop_at: None,
    }
}

/// Fluid at rest on the lattice filling the unit box, outside the disc of centre `c`, radius `r`.
pub fn unit_box_around_disc(dx: f64, h: f64, c: [f64; 2], r: f64) -> delfin_core::ParticleSet<2> {
    fluid_lattice(
        [0.0, 0.0],
        [1.0, 1.0],
        dx,
        h,
        |_, _| 1.0,
        |x, y| (x - c[0]).hypot(y - c[1]) >= r,
    )
    .expect("lattice")
}

pub fn run(case: &dyn Case, o: &DriverOptions) -> Finished {
    let f = delfin_cases::driver::run(case, o, false, &mut Silent).expect("run");
    assert!(f.failure.is_none(), "{:?}", f.failure);
    f
}

pub fn fluid_bits(sim: &Simulation<2>) -> Vec<u64> {
    let f = &sim.fluid;
    let mut v: Vec<u64> = Vec::new();
    for i in 0..f.len() {
        v.extend(f.position[i].iter().map(|x| x.to_bits()));
        v.extend(f.velocity[i].iter().map(|x| x.to_bits()));
        v.push(f.density[i].to_bits());
        v.push(f.id[i]);
    }
    for b in sim.boundary.bodies() {
        v.extend(b.state.centre.iter().map(|x| x.to_bits()));
        v.extend(b.state.velocity.iter().map(|x| x.to_bits()));
        v.extend(b.loads.force.iter().map(|x| x.to_bits()));
        v.extend(b.impulse.force.iter().map(|x| x.to_bits()));
        v.push(b.impulse_duration.to_bits());
    }
    v
}
