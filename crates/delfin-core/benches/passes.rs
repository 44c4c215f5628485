//! Cost of the δ⁺-SPH pair passes and of the neighbour-list build on a perturbed periodic
//! lattice of 100 × 100 particles (h = 2Δx, Wendland C2, about 50 neighbours in the support),
//! one thread. Criterion reports the time per pass; divide by the printed pair count for the
//! cost per pair. The rates pass runs twice: with uniform smoothing lengths and with the same
//! lengths stored per particle (the path adaptive refinement takes; same bits, other cost).
use criterion::{criterion_group, criterion_main, Criterion};
use delfin_core::neighbours::NeighbourSearch;
use delfin_core::schemes::delta::{
    rates, renormalised_density_gradient, shifts, RateInputs, RateOutputs, ShiftInputs, Viscosity,
};
use delfin_core::smoothing::{PerParticle, Uniform};
use delfin_core::{Domain, WendlandC2};

struct Lattice {
    domain: Domain<2>,
    search: NeighbourSearch<2>,
    h: f64,
    dx: f64,
    x: Vec<[f64; 2]>,
    u: Vec<[f64; 2]>,
    rho: Vec<f64>,
    p: Vec<f64>,
    mass: Vec<f64>,
    volume: Vec<f64>,
    grad: Vec<[f64; 2]>,
}

fn lattice(nx: usize) -> Lattice {
    let dx = 1.0 / nx as f64;
    let h = 2.0 * dx;
    let mut x = Vec::new();
    for j in 0..nx {
        for i in 0..nx {
            // a fixed, irregular perturbation of a fifth of the spacing
            let e = ((i * 7 + j * 13) % 11) as f64 / 11.0 - 0.5;
            x.push([
                (i as f64 + 0.5 + 0.2 * e) * dx,
                (j as f64 + 0.5 - 0.2 * e) * dx,
            ]);
        }
    }
    let u: Vec<_> = x.iter().map(|p| [p[0].sin(), -p[1].cos()]).collect();
    let rho: Vec<_> = x.iter().map(|p| 1.0 + 1e-3 * (p[0] * p[1]).sin()).collect();
    let p: Vec<_> = rho.iter().map(|r| 100.0 * (r - 1.0)).collect();
    let mass = vec![dx * dx; x.len()];
    let volume: Vec<_> = mass.iter().zip(&rho).map(|(m, r)| m / r).collect();
    let domain = Domain::periodic([0.0, 0.0], [1.0, 1.0]);
    let mut search = NeighbourSearch::new(2.0 * h, 0.15 * 2.0 * h);
    search.update(&x, &domain).expect("box");
    let grad = vec![[0.0; 2]; x.len()];
    Lattice {
        domain,
        search,
        h,
        dx,
        x,
        u,
        rho,
        p,
        mass,
        volume,
        grad,
    }
}

fn passes(c: &mut Criterion) {
    // one thread: the figures are per core (a second call in the process leaves it as is)
    let _ = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build_global();
    let mut l = lattice(100);
    let n = l.x.len();
    let uniform = Uniform { h: l.h, dx: l.dx };
    let every_h = vec![l.h; n];
    let per_particle = PerParticle {
        h: &every_h,
        hdx: 2.0,
        largest: l.h,
    };
    println!("{} particles, {} listed pairs", n, l.search.list.pairs());
    {
        c.bench_function("neighbour_list_build_nx100", |b| {
            b.iter(|| {
                l.search.invalidate();
                l.search.update(&l.x, &l.domain).expect("box");
            })
        });
        let mut grad = l.grad.clone();
        c.bench_function("renormalised_density_gradient_nx100", |b| {
            b.iter(|| {
                renormalised_density_gradient::<WendlandC2, 2, Uniform>(
                    &l.domain,
                    &l.search.list,
                    uniform,
                    &l.x,
                    &l.volume,
                    &l.rho,
                    &mut grad,
                    None,
                )
            })
        });
        l.grad = grad;
        let inputs = RateInputs {
            domain: &l.domain,
            list: &l.search.list,
            lengths: uniform,
            x: &l.x,
            u: &l.u,
            rho: &l.rho,
            p: &l.p,
            volume: &l.volume,
            grad_rho: &l.grad,
            rdgc: true,
            tic: true,
            lambda: None,
            delta: 0.1,
            c0: 10.0,
            viscosity: Viscosity::Physical {
                k_nu: 8.0 * 0.01,
                rho0: 1.0,
            },
            viscous_correction: &[],
            shift_velocity: None,
            body_force: [0.0; 2],
        };
        let per_particle_inputs = RateInputs {
            domain: inputs.domain,
            list: inputs.list,
            lengths: per_particle,
            x: inputs.x,
            u: inputs.u,
            rho: inputs.rho,
            p: inputs.p,
            volume: inputs.volume,
            grad_rho: inputs.grad_rho,
            rdgc: inputs.rdgc,
            tic: inputs.tic,
            lambda: inputs.lambda,
            delta: inputs.delta,
            c0: inputs.c0,
            viscosity: inputs.viscosity,
            viscous_correction: &[],
            shift_velocity: None,
            body_force: inputs.body_force,
        };
        // consistent shifting: the same pairs with a small shifting velocity
        let shift_velocity: Vec<[f64; 2]> =
            l.u.iter().map(|u| [0.01 * u[1], -0.01 * u[0]]).collect();
        let consistent_inputs = RateInputs {
            shift_velocity: Some(&shift_velocity),
            ..inputs
        };
        let (mut du, mut drho) = (vec![[0.0; 2]; n], vec![0.0; n]);
        let (mut ddu, mut ddrho) = (vec![[0.0; 2]; n], vec![0.0; n]);
        c.bench_function("rates_diffusive_nx100", |b| {
            b.iter(|| {
                let out = RateOutputs {
                    du: &mut du,
                    drho: &mut drho,
                    diffusive_du: &mut ddu,
                    diffusive_drho: &mut ddrho,
                };
                rates::<WendlandC2, 2, true, Uniform>(&inputs, out)
            })
        });
        c.bench_function("rates_diffusive_per_particle_h_nx100", |b| {
            b.iter(|| {
                let out = RateOutputs {
                    du: &mut du,
                    drho: &mut drho,
                    diffusive_du: &mut ddu,
                    diffusive_drho: &mut ddrho,
                };
                rates::<WendlandC2, 2, true, PerParticle>(&per_particle_inputs, out)
            })
        });
        c.bench_function("rates_frozen_nx100", |b| {
            b.iter(|| {
                let out = RateOutputs {
                    du: &mut du,
                    drho: &mut drho,
                    diffusive_du: &mut ddu,
                    diffusive_drho: &mut ddrho,
                };
                rates::<WendlandC2, 2, false, Uniform>(&inputs, out)
            })
        });
        c.bench_function("rates_diffusive_consistent_nx100", |b| {
            b.iter(|| {
                let out = RateOutputs {
                    du: &mut du,
                    drho: &mut drho,
                    diffusive_du: &mut ddu,
                    diffusive_drho: &mut ddrho,
                };
                rates::<WendlandC2, 2, true, Uniform>(&consistent_inputs, out)
            })
        });
        let shift_inputs = ShiftInputs {
            domain: &l.domain,
            list: &l.search.list,
            lengths: uniform,
            x: &l.x,
            rho: &l.rho,
            mass: &l.mass,
            volume: &l.volume,
            dt_u_max: 1e-4,
            factor: 2.0,
            r: 0.2,
            n: 4,
        };
        let mut shift = vec![[0.0; 2]; n];
        c.bench_function("shifting_nx100", |b| {
            b.iter(|| shifts::<WendlandC2, 2, Uniform>(&shift_inputs, &mut shift))
        });
    }
}

criterion_group!(benches, passes);
criterion_main!(benches);
