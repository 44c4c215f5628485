//! Per-particle smoothing lengths (docs/theory.md §1.4, §16): with every length equal the
//! per-particle path gives the uniform path's bits for every scheme; a lattice with a region of
//! half spacing and half h stays at rest and carries a uniform translation unchanged; and the
//! renormalised gradient of a linear field is exact on both sides of the resolution change.

use crate::common;

use common::vortex;
use delfin_core::neighbours::NeighbourSearch;
use delfin_core::schemes::delta::renormalised_density_gradient;
use delfin_core::schemes::SchemeKind;
use delfin_core::smoothing::PerParticle;
use delfin_core::{Domain, ParticleSet, SchemeParameters, Simulation, WendlandC2};

fn bits(set: &ParticleSet<2>) -> Vec<u64> {
    let mut v = Vec::new();
    for i in 0..set.len() {
        v.extend(set.position[i].iter().map(|x| x.to_bits()));
        v.extend(set.velocity[i].iter().map(|x| x.to_bits()));
        v.push(set.density[i].to_bits());
        v.push(set.pressure[i].to_bits());
        v.push(set.id[i]);
    }
    v
}

fn run(kind: SchemeKind, per_particle: bool) -> ParticleSet<2> {
    let nx = 20;
    let dx = 1.0 / nx as f64;
    let prm = SchemeParameters::preset(kind, dx, 1.0, 10.0, 0.01, 1.0);
    let fluid = vortex(nx, prm.h());
    let domain = Domain::periodic([0.0, 0.0], [1.0, 1.0]);
    let mut sim = Simulation::new(prm, fluid, domain).unwrap();
    sim.store_lengths_per_particle(per_particle);
    assert_eq!(sim.lengths().is_uniform(), !per_particle);
    // re-sorts in between, which permute the stored lengths
    sim.resort_interval = 3;
    for _ in 0..8 {
        sim.step(f64::INFINITY).unwrap();
    }
    sim.fluid
}

#[test]
fn equal_lengths_stored_per_particle_give_the_uniform_bits_for_every_scheme() {
    for kind in SchemeKind::ALL {
        let uniform = run(kind, false);
        let per_particle = run(kind, true);
        assert!(
            bits(&uniform) == bits(&per_particle),
            "{}: the per-particle path differs",
            kind.name()
        );
        // and the run moved the particles
        let start = vortex(20, uniform.smoothing_length[0]);
        assert!(uniform.position != start.position, "{}", kind.name());
    }
}

/// Coarse particles (spacing Δx, h = hdx Δx) on x < 1/2 and fine ones (Δx/2, half the h) on
/// x > 1/2, periodic both ways, at density ρ0, moving at `velocity`.
fn two_resolutions(velocity: [f64; 2], hdx: f64) -> (ParticleSet<2>, f64) {
    let dx = 1.0 / 16.0;
    let mut set = ParticleSet::with_capacity(8 * 16 + 16 * 32);
    let mut id = 0;
    for (x0, spacing, columns, rows) in [(0.0, dx, 8, 16), (0.5, 0.5 * dx, 16, 32)] {
        for j in 0..rows {
            for i in 0..columns {
                let x = [x0 + (i as f64 + 0.5) * spacing, (j as f64 + 0.5) * spacing];
                set.push(x, velocity, 1.0, 0.0, spacing * spacing, hdx * spacing, id);
                id += 1;
            }
        }
    }
    (set, dx)
}

#[test]
fn two_resolutions_at_rest_stay_at_rest_and_a_translation_stays_uniform() {
    for kind in [
        SchemeKind::DeltaPlus,
        SchemeKind::DeltaSph,
        SchemeKind::Wcsph,
    ] {
        for velocity in [[0.0, 0.0], [0.3, -0.2]] {
            let dx = 1.0 / 16.0;
            let prm = SchemeParameters::preset(kind, dx, 1.0, 10.0, 0.01, 1.0);
            let (fluid, _) = two_resolutions(velocity, prm.hdx);
            let start = fluid.clone();
            let domain = Domain::periodic([0.0, 0.0], [1.0, 1.0]);
            let mut sim = Simulation::new(prm, fluid, domain).unwrap();
            assert!(!sim.lengths().is_uniform());
            assert_eq!(sim.lengths().smallest(), 0.5 * prm.h());
            let mut t = 0.0;
            for _ in 0..20 {
                t += sim.step(f64::INFINITY).unwrap();
            }
            let f = &sim.fluid;
            for i in 0..f.len() {
                let k = f.id[i] as usize;
                for a in 0..2 {
                    let du = (f.velocity[i][a] - velocity[a]).abs();
                    assert!(
                        du < 1e-13,
                        "{}: particle {k} velocity {:?}",
                        kind.name(),
                        f.velocity[i]
                    );
                    // carried with the flow (modulo the periodic box); δ⁺ also shifts the
                    // particles next to the resolution change while they move
                    let mut d = f.position[i][a] - (start.position[k][a] + velocity[a] * t);
                    d -= d.round();
                    if !prm.shifting.enabled {
                        assert!(
                            d.abs() < 1e-12,
                            "{}: particle {k} moved by {d}",
                            kind.name()
                        );
                    } else if velocity == [0.0, 0.0] {
                        // at rest the shifting velocity scale U_max is zero
                        assert_eq!(d, 0.0, "{}: particle {k}", kind.name());
                    }
                }
                assert!((f.density[i] - 1.0).abs() < 1e-13, "{}", kind.name());
            }
        }
    }
}

#[test]
fn the_renormalised_gradient_of_a_linear_field_is_exact_across_a_resolution_change() {
    let (fluid, _dx) = two_resolutions([0.0, 0.0], 2.0);
    // a non-periodic box, so that the field can be linear everywhere
    let domain = Domain {
        lower: [-1.0, -1.0],
        upper: [2.0, 2.0],
        periodic: [false, false],
    };
    let h = &fluid.smoothing_length;
    let largest = h.iter().copied().fold(0.0, f64::max);
    let mut search = NeighbourSearch::new(2.0 * largest, 0.0);
    search.update(&fluid.position, &domain).unwrap();
    let volume: Vec<f64> = fluid.mass.clone();
    let g = [0.7, -1.3];
    let rho: Vec<f64> = fluid
        .position
        .iter()
        .map(|x| 1.0 + g[0] * x[0] + g[1] * x[1])
        .collect();
    let mut grad = vec![[0.0; 2]; fluid.len()];
    let lengths = PerParticle {
        h,
        hdx: 2.0,
        largest,
    };
    renormalised_density_gradient::<WendlandC2, 2, PerParticle>(
        &domain,
        &search.list,
        lengths,
        &fluid.position,
        &volume,
        &rho,
        &mut grad,
        None,
    );
    let mut interface = 0;
    for (i, x) in fluid.position.iter().enumerate() {
        // particles whose support reaches the other resolution (the lattice's open edges
        // are fine too: the operator is exact for any neighbourhood with a full-rank tensor)
        if (x[0] - 0.5).abs() < 0.25 {
            interface += 1;
        }
        for a in 0..2 {
            assert!(
                (grad[i][a] - g[a]).abs() < 1e-10,
                "particle {i} at {x:?}: {:?}",
                grad[i]
            );
        }
    }
    assert!(interface > 100);
}
