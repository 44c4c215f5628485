//! A case needs only the six required methods of `Case` to run: this one, defined outside the
//! crate as a newcomer would write it (a periodic shear wave u = U sin(2πy) decaying under
//! viscosity), has no study, runs through the one driver and writes its own series.

use delfin_cases::case::guard::Footprint;
use delfin_cases::case::{Case, Monitor, Setup};
use delfin_cases::driver::{run, DriverOptions, Silent};
use delfin_cases::ParameterError;
use delfin_core::{Boundary, Domain, ParticleSet, SchemeKind, SchemeParameters, Simulation};

struct ShearWave {
    nx: usize,
}

impl ShearWave {
    const RE: f64 = 100.0;
}

impl Case for ShearWave {
    fn name(&self) -> &'static str {
        "shear-wave"
    }
    fn validate(&self) -> Result<(), ParameterError> {
        delfin_cases::case::checks::check_range("nx", self.nx, 8, 200, "8 to 200")
    }
    fn resolved(&self) -> String {
        format!("case = \"shear-wave\"\nnx = {}\n", self.nx)
    }
    fn footprint(&self) -> Footprint {
        Footprint {
            particles: (self.nx * self.nx) as f64,
            parameters: "nx",
        }
    }
    fn setup(&self) -> Result<Setup, ParameterError> {
        let dx = 1.0 / self.nx as f64;
        let parameters =
            SchemeParameters::preset(SchemeKind::DeltaPlus, dx, 1.0, 10.0, 1.0 / Self::RE, 1.0);
        let mut fluid = ParticleSet::with_capacity(self.nx * self.nx);
        for j in 0..self.nx {
            for i in 0..self.nx {
                let x = [(i as f64 + 0.5) * dx, (j as f64 + 0.5) * dx];
                let u = [(2.0 * std::f64::consts::PI * x[1]).sin(), 0.0];
                let id = (j * self.nx + i) as u64;
                fluid.push(x, u, 1.0, 0.0, dx * dx, parameters.h(), id);
            }
        }
        Ok(Setup {
            parameters,
            fluid,
            boundary: Boundary::new(),
            domain: Domain::periodic([0.0, 0.0], [1.0, 1.0]),
            tf: 0.2,
            output_interval: 0.05,
        })
    }
    fn monitor(&self) -> Box<dyn Monitor + Send> {
        Box::new(Energy)
    }
}

/// The kinetic energy per unit mass, Σ m |u|² / (2 Σ m).
struct Energy;

impl Monitor for Energy {
    fn header(&self) -> Vec<String> {
        vec!["t".into(), "ke".into()]
    }
    fn row(&mut self, sim: &Simulation<2>) -> Vec<f64> {
        let f = &sim.fluid;
        let (mut ke, mut m) = (0.0, 0.0);
        for i in 0..f.len() {
            let u = f.velocity[i];
            ke += 0.5 * f.mass[i] * (u[0] * u[0] + u[1] * u[1]);
            m += f.mass[i];
        }
        vec![sim.time(), ke / m]
    }
}

#[test]
fn a_case_with_only_the_required_methods_runs() {
    let case = ShearWave { nx: 20 };
    assert!(case.study().is_none() && case.files().is_empty());
    let dir = tempfile::tempdir().unwrap();
    let options = DriverOptions {
        out: dir.path().join("run"),
        threads: 2,
        snapshots: false,
        checkpoint_every: None,
        stop_at: None,
    };
    let finished = run(&case, &options, false, &mut Silent).unwrap();
    assert!(finished.failure.is_none(), "{:?}", finished.failure);
    assert_eq!(finished.record["status"], "completed");
    let files: Vec<&str> = finished.record["files"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f.as_str().unwrap())
        .collect();
    assert!(files.contains(&"series.csv"), "{files:?}");
    let text = std::fs::read_to_string(options.out.join("series.csv")).unwrap();
    let ke: Vec<f64> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(1).unwrap().parse().unwrap())
        .collect();
    assert_eq!(ke.len(), 5, "{text}");
    // the wave decays as exp(−2ν(2π)²t): a quarter of its energy goes by t = 0.2 at Re = 100;
    // the resolution of 20 particles a wavelength is coarse, so only within 10 % of that drop
    let exact = (-2.0 / ShearWave::RE * (2.0 * std::f64::consts::PI).powi(2) * 0.2).exp();
    let measured = ke[4] / ke[0];
    assert!(
        (1.0 - measured) > 0.9 * (1.0 - exact) && (1.0 - measured) < 1.1 * (1.0 - exact),
        "energy ratio {measured}, exact {exact}"
    );
}
