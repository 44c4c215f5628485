//! The towed cylinder's fluid volume and pressure level over time, with tensile-instability
//! control (TIC) or particle shifting (PST) switched off, to show where the pressure level's
//! drift comes from (docs/validation.md, "The pressure level drifts").
//!
//! `cargo run --release -p delfin-cases --example cylinder_drift -- VARIANT [NX] [TF] [RE]`
//! with VARIANT one of `base`, `no-tic`, `no-shifting`. Prints, once per D/U, the change of the
//! fluid volume Σ m/ρ, the mean pressure, and the cylinder's Cd and Cl averaged over that unit.

use delfin_cases::walls::cylinder::Cylinder;
use delfin_cases::Case;
use delfin_core::Simulation;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let usage = "usage: cylinder_drift base|no-tic|no-shifting [NX] [TF] [RE]";
    let variant = args.get(1).map(String::as_str).unwrap_or("base");
    let number = |k: usize, default: f64| -> f64 {
        args.get(k)
            .map(|s| {
                s.parse()
                    .unwrap_or_else(|_| panic!("{usage}: `{s}` is not a number"))
            })
            .unwrap_or(default)
    };
    let (nx, tf, re) = (number(2, 10.0) as usize, number(3, 15.0), number(4, 100.0));
    let case = Cylinder {
        re,
        nx,
        tf: Some(tf),
        length: Some(tf + 2.0 * Cylinder::START),
        ..Default::default()
    };
    let mut setup = case.setup().expect("parameters");
    match variant {
        "base" => {}
        "no-tic" => setup.parameters.tic = false,
        "no-shifting" => setup.parameters.shifting.enabled = false,
        other => panic!("{usage}: unknown variant `{other}`"),
    }
    let mut sim =
        Simulation::with_boundary(setup.parameters, setup.fluid, setup.boundary, setup.domain)
            .expect("simulation");
    let volume = |sim: &Simulation<2>| -> f64 {
        let f = &sim.fluid;
        f.mass.iter().zip(&f.density).map(|(m, r)| m / r).sum()
    };
    let v0 = volume(&sim);
    println!("# {variant}, D/Δx = {nx}, Re = {re}: fluid volume at t = 0 {v0:.4} D²");
    println!("t,volume_change,mean_pressure,surface_pressure,cd,cl");
    let mut next = 1.0;
    while sim.time() < tf - 1e-9 {
        sim.step(next - sim.time()).expect("step");
        if sim.time() >= next - 1e-9 {
            sim.refresh_pressure();
            let f = &sim.fluid;
            let p_mean = f.pressure.iter().sum::<f64>() / f.len() as f64;
            let (cd, cl) = Cylinder::coefficients(&sim);
            sim.boundary.reset_impulses();
            let body = sim.boundary.bodies().iter().find(|b| b.name == "cylinder");
            println!(
                "{:.2},{:+.4},{:+.4},{:+.4},{:.4},{:+.4}",
                sim.time(),
                volume(&sim) - v0,
                p_mean,
                body.expect("cylinder").surface_pressure,
                cd,
                cl
            );
            next += 1.0;
        }
    }
}
