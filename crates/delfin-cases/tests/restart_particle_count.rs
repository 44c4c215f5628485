//! A checkpoint carries the particle count and the smoothing lengths as they are when it is
//! written: a run whose particles were removed and whose lengths were changed after the start
//! (as adaptive refinement will do) resumes from its checkpoint bitwise identical to the run
//! that went on.

use delfin_cases::walls::driver::DriverOptions;
use delfin_cases::walls::hydrostatic::Hydrostatic;
use delfin_cases::walls::presets::Preset;
use delfin_core::Simulation;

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

#[test]
fn a_checkpoint_after_particles_changed_resumes_bit_for_bit() {
    let preset = Preset::Hydrostatic(Hydrostatic {
        nx: 14,
        disc_radius: 0.15,
        disc_free: true,
        disc_density: 2.0,
        ..Default::default()
    });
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
    let path = dir.join(delfin_cases::checkpoint::FILE);
    let options = DriverOptions {
        out: dir.clone(),
        threads: 1,
        snapshots: false,
        checkpoint_every: Some(1.0),
        stop_at: None,
    };
    delfin_cases::checkpoint::write(&path, &mut sim, &preset.resolved(), &options).unwrap();
    for _ in 0..6 {
        sim.step(f64::INFINITY).unwrap();
    }
    let mut resumed = build();
    assert_eq!(resumed.fluid.len(), n0);
    delfin_cases::checkpoint::restore(&path, &mut resumed).unwrap();
    assert_eq!(resumed.fluid.len(), n0 - 3);
    assert!(!resumed.lengths().is_uniform());
    for _ in 0..6 {
        resumed.step(f64::INFINITY).unwrap();
    }
    assert!(bits(&sim) == bits(&resumed));
    let _ = std::fs::remove_dir_all(&dir);
}
