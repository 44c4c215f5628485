//! With walls and bodies, equal smoothing lengths stored per particle give the bits of the
//! uniform path (the fluid, the ghosts' values and the bodies' loads), for every wall
//! treatment: the δ family's ghosts with a sliding lid, a free body and a free surface, and
//! PySPH's treatments of WCSPH, TVF and EDAC.

use delfin_cases::walls::cavity::Cavity;
use delfin_cases::walls::cylinder::Cylinder;
use delfin_cases::walls::hydrostatic::Hydrostatic;
use delfin_cases::Case;
use delfin_core::Simulation;

fn bits(sim: &Simulation<2>) -> Vec<u64> {
    let f = &sim.fluid;
    let g = &sim.boundary.ghosts;
    let mut v: Vec<u64> = Vec::new();
    for set in [&f.position, &f.velocity, &g.velocity] {
        v.extend(set.iter().flatten().map(|x| x.to_bits()));
    }
    for set in [&f.density, &f.pressure, &g.pressure] {
        v.extend(set.iter().map(|x| x.to_bits()));
    }
    for body in sim.boundary.bodies() {
        v.extend(body.loads.force.iter().map(|x| x.to_bits()));
        v.extend(body.state.centre.iter().map(|x| x.to_bits()));
    }
    v
}

fn run(preset: &dyn Case, per_particle: bool) -> Vec<u64> {
    let s = preset.setup().unwrap();
    let mut sim = Simulation::with_boundary(s.parameters, s.fluid, s.boundary, s.domain).unwrap();
    sim.store_lengths_per_particle(per_particle);
    sim.resort_interval = 4;
    for _ in 0..10 {
        sim.step(f64::INFINITY).unwrap();
    }
    bits(&sim)
}

#[test]
fn equal_lengths_stored_per_particle_give_the_uniform_bits_with_walls_and_bodies() {
    let mut presets: Vec<Box<dyn Case>> = Vec::new();
    for scheme in ["delta-plus", "wcsph", "tvf", "edac"] {
        presets.push(Box::new(Cavity {
            nx: 12,
            scheme: scheme.parse().unwrap(),
            ..Default::default()
        }));
    }
    presets.push(Box::new(Hydrostatic {
        nx: 12,
        disc_radius: 0.15,
        disc_free: true,
        disc_density: 2.0,
        ..Default::default()
    }));
    presets.push(Box::new(Hydrostatic {
        nx: 12,
        scheme: delfin_core::SchemeKind::DeltaPlus,
        ..Default::default()
    }));
    presets.push(Box::new(Cylinder {
        nx: 6,
        tf: Some(4.0),
        length: Some(14.0),
        width: 6.0,
        ..Default::default()
    }));
    for preset in &presets {
        let preset = preset.as_ref();
        assert!(
            run(preset, false) == run(preset, true),
            "{}: the per-particle path differs",
            preset.resolved().lines().collect::<Vec<_>>().join("; ")
        );
    }
}
