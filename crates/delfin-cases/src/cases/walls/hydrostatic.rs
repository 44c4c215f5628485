//! Hydrostatic tank: fluid at rest under gravity in a tank with no-slip walls and a free
//! surface, optionally with a fixed submerged disc that feels the buoyancy `ρ0 g A`.
//!
//! Exact solution: `u = 0`, `p = ρ0 g (H − y)`; the pressure at the walls comes from the ghost
//! extrapolation with the body force (Adami, Hu & Adams 2012, JCP 231:7057, §4.1 runs the same
//! test). The preset scheme is δ-SPH without particle shifting (`delta-sph`): fluid at rest
//! needs none. δ⁺-SPH (`--set scheme=delta-plus`) runs it with the free-surface form of the
//! shifting (shifts along the surface only, `delfin_core::schemes::delta::surface`).

use crate::case::checks::{check_positive, check_range};
use crate::case::error::{CaseError, ParameterError};
use crate::case::file::CaseInput;
use crate::case::guard::Footprint;
use crate::case::{typed, Entry};
use crate::case::{Case, Figures, Monitor, Setup, Study, StudyRuns};
use crate::driver::Finished;
use crate::numerics::geometry::{disc_ghosts, fluid_lattice, wall_ghosts, Side};
use crate::numerics::geometry::{ghost_layers, wall_parameters};
use crate::numerics::plots::plot;
use delfin_core::boundary::FreeDofs;
use delfin_core::SchemeKind;
use delfin_core::{BodyState, Boundary, Domain, RigidMotion, Simulation, Slip};
use delfin_plot::{Chart, LineStyle, Series};
use serde::{Deserialize, Serialize};
use serde_json::{json, Value};
use std::path::Path;

/// The registry entry.
pub const ENTRY: Entry = Entry {
    name: "hydrostatic",
    description:
        "fluid at rest in a tank under gravity, optionally with a submerged disc (buoyancy)",
    parse: typed::<Hydrostatic>,
};

/// Parameters of the hydrostatic tank (SI units).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Hydrostatic {
    /// Particles across the depth H.
    pub nx: usize,
    /// Depth H of the fluid, m.
    pub depth: f64,
    /// Width of the tank, m.
    pub width: f64,
    /// Gravity g, m/s².
    pub gravity: f64,
    /// Reynolds number √(gH) H/ν of the viscosity that damps the start-up transient.
    pub re: f64,
    /// End time, s.
    pub tf: f64,
    /// Time between outputs, s.
    pub output_interval: f64,
    /// Radius of a submerged disc at the tank's centre (0: none), m.
    pub disc_radius: f64,
    /// The disc is free to move vertically (heave) under gravity and the fluid's loads,
    /// instead of fixed.
    pub disc_free: bool,
    /// Density of a free disc, in units of the fluid's.
    pub disc_density: f64,
    /// Scheme.
    #[serde(with = "crate::case::names::scheme")]
    pub scheme: SchemeKind,
}

impl Default for Hydrostatic {
    fn default() -> Self {
        Hydrostatic {
            nx: 40,
            depth: 1.0,
            width: 1.0,
            gravity: 9.81,
            re: 50.0,
            tf: 4.0,
            output_interval: 0.1,
            disc_radius: 0.0,
            disc_free: false,
            disc_density: 1.0,
            scheme: SchemeKind::DeltaSph,
        }
    }
}

impl Case for Hydrostatic {
    fn name(&self) -> &'static str {
        ENTRY.name
    }

    fn validate(&self) -> Result<(), ParameterError> {
        check_range("nx", self.nx, 8, 1000, "8 to 1000")?;
        check_range("depth", self.depth, 1e-3, 1e4, "1e-3 to 1e4 m")?;
        check_range("width", self.width, 1e-3, 1e4, "1e-3 to 1e4 m")?;
        let columns = self.nx as f64 * self.width / self.depth;
        if !(8.0..=1e5).contains(&columns) {
            return Err(ParameterError {
                field: "width",
                value: self.width.to_string(),
                allowed: "8 to 100000 particles across (nx × width / depth)",
            });
        }
        check_range("gravity", self.gravity, 1e-2, 1e3, "1e-2 to 1e3 m/s²")?;
        check_positive("re", self.re)?;
        check_positive("tf", self.tf)?;
        check_positive("output_interval", self.output_interval)?;
        if !(self.disc_radius >= 0.0 && self.disc_radius < 0.3 * self.depth.min(self.width)) {
            return Err(ParameterError {
                field: "disc_radius",
                value: self.disc_radius.to_string(),
                allowed: "0 (none) up to 0.3 × min(depth, width)",
            });
        }
        check_range("disc_density", self.disc_density, 0.1, 10.0, "0.1 to 10")?;
        if !free_surface_scheme(self.scheme) {
            static ALLOWED: std::sync::OnceLock<String> = std::sync::OnceLock::new();
            let allowed = ALLOWED.get_or_init(|| {
                let names: Vec<&str> = SchemeKind::ALL
                    .into_iter()
                    .filter(|k| free_surface_scheme(*k))
                    .map(SchemeKind::name)
                    .collect();
                format!(
                    "a scheme with a free surface (the tank has one; TVF and EDAC's background pressure does not allow it): {}",
                    names.join(", ")
                )
            });
            return Err(ParameterError {
                field: "scheme",
                value: self.scheme.name().into(),
                allowed,
            });
        }
        Ok(())
    }

    fn resolved(&self) -> String {
        CaseInput::resolved(ENTRY.name, self).expect("parameters serialise to TOML")
    }

    fn setup(&self) -> Result<Setup, ParameterError> {
        self.validate()?;
        let kind = self.scheme;
        let dx = self.depth / self.nx as f64;
        // c0 = 10 max(U, √(p_max/ρ0)) = 10 √(gH) (docs/theory.md §2.3)
        let c0 = 10.0 * self.u_ref();
        let nu = self.u_ref() * self.depth / self.re;
        let mut prm = wall_parameters(kind, dx, Self::RHO0, c0, nu, self.u_ref());
        prm.body_force = [0.0, -self.gravity, 0.0];
        // the tank's top is a free surface (the δ family shifts along it and turns TIC off
        // next to it)
        prm.free_surface = true;
        let (lo, hi) = ([0.0, 0.0], [self.width, self.depth]);
        let centre = [0.5 * self.width, 0.5 * self.depth];
        let r = self.disc_radius;
        let (g, h0, rho0) = (self.gravity, self.depth, Self::RHO0);
        let hydrostatic = move |_x: f64, y: f64| rho0 + rho0 * g * (h0 - y) / (c0 * c0);
        let outside = move |x: f64, y: f64| r == 0.0 || (x - centre[0]).hypot(y - centre[1]) >= r;
        let mut fluid = fluid_lattice(lo, hi, dx, prm.h(), hydrostatic, outside)?;
        let eos = prm
            .equation_of_state()
            .expect("the free-surface schemes have an equation of state");
        for (p, &rho) in fluid.pressure.iter_mut().zip(&fluid.density) {
            *p = eos.pressure(rho);
        }
        let layers = ghost_layers(&prm);
        let mut walls = wall_ghosts(lo, hi, dx, prm.h(), layers, Side::Bottom, true);
        // side walls rise a support above the surface
        let tall = [hi[0], hi[1] + layers as f64 * dx];
        walls.extend(wall_ghosts(
            lo,
            tall,
            dx,
            prm.h(),
            layers,
            Side::Left,
            false,
        ));
        walls.extend(wall_ghosts(
            lo,
            tall,
            dx,
            prm.h(),
            layers,
            Side::Right,
            false,
        ));
        let mut boundary = Boundary::new();
        let mut next_id = fluid.len() as u64;
        boundary.add_body(
            "tank",
            RigidMotion::Fixed,
            Slip::NoSlip,
            BodyState::at_rest([0.0, 0.0]),
            &walls,
            next_id,
        );
        next_id += walls.len() as u64;
        if r > 0.0 {
            let disc = disc_ghosts(centre, r, dx, prm.h(), usize::MAX);
            let area = std::f64::consts::PI * r * r;
            let mass = self.disc_density * Self::RHO0 * area;
            let motion = if self.disc_free {
                RigidMotion::Free {
                    mass,
                    inertia: 0.5 * mass * r * r,
                    dofs: FreeDofs {
                        translation: [false, true],
                        rotation: false,
                    },
                }
            } else {
                RigidMotion::Fixed
            };
            let disc = boundary.add_body(
                "disc",
                motion,
                Slip::NoSlip,
                BodyState::at_rest(centre),
                &disc,
                next_id,
            );
            boundary.set_closed(disc, true);
        }
        let domain = Domain {
            lower: [-1.0, -1.0],
            upper: [self.width + 1.0, self.depth + 1.0],
            periodic: [false, false],
        };
        Ok(Setup {
            parameters: prm,
            fluid,
            boundary,
            domain,
            tf: self.tf,
            output_interval: self.output_interval,
        })
    }

    fn monitor(&self) -> Box<dyn Monitor + Send> {
        Box::new(HydrostaticMonitor(self.clone()))
    }

    fn footprint(&self) -> Footprint {
        let (rows, columns) = (self.nx as f64, self.nx as f64 * self.width / self.depth);
        Footprint {
            particles: (rows + 8.0) * (columns + 8.0),
            parameters: "nx, width and depth",
        }
    }

    fn study(&self) -> Option<&dyn Study> {
        Some(self)
    }
}

impl Study for Hydrostatic {
    fn with_resolution(&self, nx: usize) -> Box<dyn Study> {
        Box::new(Hydrostatic { nx, ..self.clone() })
    }

    /// The study includes the buoyancy of a submerged disc.
    fn studied(&self) -> Box<dyn Study> {
        let mut h = self.clone();
        if h.disc_radius == 0.0 {
            h.disc_radius = 0.15 * h.depth.min(h.width);
        }
        Box::new(h)
    }

    fn resolutions(&self) -> Vec<usize> {
        vec![20, 40, 80]
    }

    fn measure(&self, finished: &Finished, _dir: &Path) -> Result<Figures, CaseError> {
        let sim = &finished.sim;
        let (p, u) = self.errors(sim);
        let mut f = vec![("pressure_rms".into(), p), ("speed_max".into(), u)];
        if let Some(b) = self.buoyancy_ratio(sim) {
            f.push(("buoyancy_ratio".into(), b));
        }
        Ok(f)
    }

    fn references(&self) -> Value {
        let mut m = serde_json::Map::new();
        m.insert("case".into(), json!(ENTRY.name));
        m.insert("depth".into(), json!(self.depth));
        m.insert("width".into(), json!(self.width));
        m.insert("gravity".into(), json!(self.gravity));
        m.insert("density".into(), json!(Self::RHO0));
        m.insert("disc_radius".into(), json!(self.disc_radius));
        m.extend(crate::numerics::references::of(ENTRY.name));
        Value::Object(m)
    }

    fn figures(&self, runs: &StudyRuns, out: &Path) -> Result<(), CaseError> {
        let mut series = Vec::new();
        for (n, fin, _) in runs {
            let f = &fin.sim.fluid;
            let scale = Self::RHO0 * self.gravity * self.depth;
            let pts = f
                .position
                .iter()
                .zip(&f.pressure)
                .map(|(x, p)| (p / scale, x[1] / self.depth))
                .collect();
            series.push(Series::new(format!("nx = {n}"), pts, LineStyle::Markers));
        }
        series.push(Series::new(
            "exact ρ0 g (H − y)",
            vec![(1.0, 0.0), (0.0, 1.0)],
            LineStyle::Dashed,
        ));
        let chart = Chart {
            title: "Hydrostatic tank: pressure against height".into(),
            x_label: "p / (ρ0 g H)".into(),
            y_label: "y / H".into(),
            log_y: false,
        };
        plot(&out.join("pressure.png"), &chart, &series)
    }
}

impl Hydrostatic {
    /// Density ρ0 (water), kg/m³.
    pub const RHO0: f64 = 1000.0;

    /// Initial vertical acceleration of a free disc released from rest, with the added mass of a
    /// circle in unbounded fluid (C_a = 1, Lamb 1932 §92): `a = −g (ρ_b − ρ)/(ρ_b + ρ)`.
    pub fn release_acceleration(&self) -> f64 {
        let r = self.disc_density;
        -self.gravity * (r - 1.0) / (r + 1.0)
    }

    /// Reference velocity √(gH).
    pub fn u_ref(&self) -> f64 {
        (self.gravity * self.depth).sqrt()
    }

    /// Errors against the exact state: (pressure RMS / ρ0 g H over the particles below the
    /// top two smoothing lengths, max |u| / √(gH)).
    pub fn errors(&self, sim: &Simulation<2>) -> (f64, f64) {
        let f = &sim.fluid;
        let scale = Self::RHO0 * self.gravity * self.depth;
        let h = sim.scheme().parameters().h();
        let mut sum = 0.0;
        let mut n = 0usize;
        let mut u_max = 0.0f64;
        for i in 0..f.len() {
            let y = f.position[i][1];
            u_max = u_max.max(f.velocity[i][0].hypot(f.velocity[i][1]));
            if y < self.depth - 2.0 * h {
                let exact = Self::RHO0 * self.gravity * (self.depth - y);
                sum += ((f.pressure[i] - exact) / scale).powi(2);
                n += 1;
            }
        }
        ((sum / n.max(1) as f64).sqrt(), u_max / self.u_ref())
    }

    /// Buoyancy ratio F_y / (ρ0 g A) of the disc, from its loads averaged since the last
    /// output ([`delfin_core::Boundary::interval_loads`]).
    pub fn buoyancy_ratio(&self, sim: &Simulation<2>) -> Option<f64> {
        let disc = sim
            .boundary
            .bodies()
            .iter()
            .position(|b| b.name == "disc")?;
        let area = std::f64::consts::PI * self.disc_radius * self.disc_radius;
        let loads = sim.boundary.interval_loads(disc);
        Some(loads.force[1] / (Self::RHO0 * self.gravity * area))
    }
}

/// `series.csv` of the hydrostatic tank: pressure error, largest speed, buoyancy ratio.
pub struct HydrostaticMonitor(pub Hydrostatic);

impl Monitor for HydrostaticMonitor {
    fn header(&self) -> Vec<String> {
        ["t", "pressure_rms", "speed_max", "buoyancy_ratio"]
            .map(String::from)
            .to_vec()
    }
    fn row(&mut self, sim: &Simulation<2>) -> Vec<f64> {
        let (p, u) = self.0.errors(sim);
        let b = self.0.buoyancy_ratio(sim).unwrap_or(f64::NAN);
        vec![sim.time(), p, u, b]
    }
}

/// Whether a scheme runs with a free surface: all but TVF and EDAC, whose background pressure
/// does not allow one.
fn free_surface_scheme(kind: SchemeKind) -> bool {
    !matches!(kind, SchemeKind::Tvf | SchemeKind::Edac)
}
