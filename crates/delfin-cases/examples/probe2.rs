use delfin_cases::taylor_green::TaylorGreen;
use delfin_core::schemes::SchemeKind;
use delfin_core::Simulation;
use std::f64::consts::PI;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let kind: SchemeKind = args[1].parse().unwrap();
    let nx: usize = args[2].parse().unwrap();
    let case = TaylorGreen {
        nx,
        ..Default::default()
    };
    let mut prm = case.scheme_parameters(kind);
    if args.len() > 3 {
        prm.nu = args[3].parse().unwrap();
    }
    prm.shifting = false;
    let fluid = case.build_fluid(&prm);
    let u0 = fluid.velocity.clone();
    let rho0 = fluid.density.clone();
    let mut sim = Simulation::new(prm, fluid, case.domain()).unwrap();
    let dt = 1e-7;
    sim.step(dt).unwrap();
    let b = case.decay_rate();
    let (mut e, mut n, mut erho) = (0.0f64, 0.0f64, 0.0f64);
    let mut ratio = 0.0;
    for k in 0..sim.fluid.len() {
        let x = sim.fluid.position[k];
        let a = [
            (sim.fluid.velocity[k][0] - u0[k][0]) / dt,
            (sim.fluid.velocity[k][1] - u0[k][1]) / dt,
        ];
        let visc = if prm.nu > 0.0 { b } else { 0.0 };
        let ex = [
            -PI * (4.0 * PI * x[0]).sin() + visc * u0[k][0],
            -PI * (4.0 * PI * x[1]).sin() + visc * u0[k][1],
        ];
        e = e.max(((a[0] - ex[0]).powi(2) + (a[1] - ex[1]).powi(2)).sqrt());
        n = n.max((ex[0].powi(2) + ex[1].powi(2)).sqrt());
        ratio += a[0] * ex[0] + a[1] * ex[1];
        erho = erho.max(((sim.fluid.density[k] - rho0[k]) / dt).abs());
    }
    println!(
        "max accel error {e:.4e} of max {n:.4e}; max |drho/dt| {erho:.3e}; <a,ex> {ratio:.4e}"
    );
}
