//! The accumulated shift `S` of `ParticleSet::accumulated_shift` (the FTLE trajectories'
//! bookkeeping): tracking it changes no bit of the flow, through re-sorts, for the classic
//! and the consistent shift; and `r − S` is the position the fluid velocity alone gives.

use crate::common;

use common::vortex;
use delfin_core::schemes::{IntegratorKind, SchemeKind};
use delfin_core::{Domain, ParticleSet, SchemeParameters, Simulation};

/// The positions the fluid velocity alone gives, `r − S`.
fn material(sim: &Simulation<2>) -> Vec<[f64; 2]> {
    let s = sim.fluid.accumulated_shift.as_ref().expect("tracked");
    let r = &sim.fluid.position;
    r.iter()
        .zip(s)
        .map(|(r, s)| [r[0] - s[0], r[1] - s[1]])
        .collect()
}

fn simulation(prm: SchemeParameters, track: bool) -> Simulation<2> {
    let mut fluid = vortex(20, prm.h());
    if track {
        fluid.track_shifts();
    }
    let domain = Domain::periodic([0.0, 0.0], [1.0, 1.0]);
    let mut sim = Simulation::new(prm, fluid, domain).expect("set-up");
    sim.resort_interval = 3;
    sim
}

fn parameters(kind: SchemeKind) -> SchemeParameters {
    SchemeParameters::preset(kind, 0.05, 1.0, 10.0, 0.01, 1.0)
}

fn bits(set: &ParticleSet<2>) -> Vec<u64> {
    let mut v = Vec::new();
    for i in 0..set.len() {
        v.extend(set.position[i].iter().map(|x| x.to_bits()));
        v.extend(set.velocity[i].iter().map(|x| x.to_bits()));
        v.push(set.density[i].to_bits());
        v.push(set.id[i]);
    }
    v
}

/// The largest |a − b| over every particle (matched by index) and component.
fn largest_difference(a: &[[f64; 2]], b: &[[f64; 2]]) -> f64 {
    a.iter()
        .zip(b)
        .flat_map(|(p, q)| [(p[0] - q[0]).abs(), (p[1] - q[1]).abs()])
        .fold(0.0, f64::max)
}

#[test]
fn tracking_the_shifts_changes_no_bit_of_the_flow() {
    for kind in [SchemeKind::DeltaPlus, SchemeKind::DeltaPlusConsistent] {
        let mut off = simulation(parameters(kind), false);
        let mut on = simulation(parameters(kind), true);
        for _ in 0..8 {
            off.step(f64::INFINITY).unwrap();
            on.step(f64::INFINITY).unwrap();
        }
        assert!(bits(&off.fluid) == bits(&on.fluid), "{}", kind.name());
        assert!(off.fluid.accumulated_shift.is_none());
        let s = on.fluid.accumulated_shift.as_ref().expect("tracked");
        let largest = s.iter().map(|v| v[0].hypot(v[1])).fold(0.0, f64::max);
        assert!(
            largest > 0.0 && largest < 0.05,
            "{}: |S| {largest}",
            kind.name()
        );
    }
}

#[test]
fn classic_shifts_come_off_an_unshifted_step() {
    // the classic shift moves the particles after the step: r − S is the step without it
    let mut prm = parameters(SchemeKind::DeltaPlus);
    let mut on = simulation(prm, true);
    prm.shifting.enabled = false;
    let mut plain = simulation(prm, false);
    let dt = 0.5 * on.time_step().min(plain.time_step());
    on.step(dt).unwrap();
    plain.step(dt).unwrap();
    let material = material(&on);
    let largest = largest_difference(&material, &plain.fluid.position);
    assert!(largest < 1e-15, "largest |r − S − r_unshifted| {largest}");
    assert!(largest_difference(&on.fluid.position, &plain.fluid.position) > 1e-6);
}

#[test]
fn consistent_shifts_leave_the_velocity_update() {
    // forward Euler moves r by Δt (u + δu): r − S moves by Δt u
    let mut prm = parameters(SchemeKind::DeltaPlusConsistent);
    prm.integrator = IntegratorKind::Euler;
    let mut sim = simulation(prm, true);
    let (x0, u0) = (sim.fluid.position.clone(), sim.fluid.velocity.clone());
    let dt = 0.5 * sim.time_step();
    sim.step(dt).unwrap();
    let material = material(&sim);
    let advected: Vec<[f64; 2]> = x0
        .iter()
        .zip(&u0)
        .map(|(x, u)| [x[0] + dt * u[0], x[1] + dt * u[1]])
        .collect();
    let largest = largest_difference(&material, &advected);
    assert!(largest < 1e-15, "largest |r − S − (x0 + Δt u0)| {largest}");
    assert!(largest_difference(&sim.fluid.position, &advected) > 1e-7);
}
