use delfin_cases::taylor_green::TaylorGreen;
use delfin_core::schemes::SchemeKind;
use delfin_core::Simulation;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let kind: SchemeKind = args[1].parse().unwrap();
    let resort: u64 = args[2].parse().unwrap();
    let skin: f64 = args[3].parse().unwrap();
    let tf: f64 = args[4].parse().unwrap();
    let case = TaylorGreen {
        nx: 50,
        tf,
        ..Default::default()
    };
    let mut prm = case.scheme_parameters(kind);
    prm.skin = skin;
    for kv in &args[5..] {
        let (k, v) = kv.split_once('=').unwrap();
        match k {
            "cfl" => prm.cfl = v.parse().unwrap(),
            "frozen" => prm.frozen_diffusion = v.parse().unwrap(),
            "shift" => prm.shifting = v.parse().unwrap(),
            "tic" => prm.tic = v.parse().unwrap(),
            "rdgc" => prm.rdgc = v.parse().unwrap(),
            "delta" => prm.delta = v.parse().unwrap(),
            "factor" => prm.shift_factor = v.parse().unwrap(),
            "hdx" => prm.hdx = v.parse().unwrap(),
            _ => panic!("{k}"),
        }
    }
    let fluid = case.build_fluid(&prm);
    let mut sim = Simulation::new(prm, fluid, case.domain()).unwrap();
    sim.resort_interval = resort;
    sim.density_band = (0.0, f64::INFINITY);
    let mut next = tf / 4.0;
    while sim.time() < tf - 1e-12 {
        sim.step(tf - sim.time()).unwrap();
        if sim.time() >= next - 1e-12 {
            sim.refresh_pressure();
            let m = case.metrics(&sim);
            println!(
                "{:.3} l1 {:.4e} linf {:.4e} builds {}",
                m.t,
                m.l1,
                m.linf,
                sim.scheme().counters().neighbour_builds
            );
            next += tf / 4.0;
            let mut worst = (0.0, [0.0, 0.0], 0usize);
            for (k, (x, u)) in sim
                .fluid
                .position
                .iter()
                .zip(&sim.fluid.velocity)
                .enumerate()
            {
                let ue = case.exact_velocity(x, sim.time());
                let e = ((u[0] - ue[0]).powi(2) + (u[1] - ue[1]).powi(2)).sqrt();
                if e > worst.0 {
                    worst = (e, *x, k);
                }
            }
            if false {
                println!(
                    "   worst {:.3e} at {:?} id {} rho {}",
                    worst.0, worst.1, sim.fluid.id[worst.2], sim.fluid.density[worst.2]
                );
            }
        }
    }
}
