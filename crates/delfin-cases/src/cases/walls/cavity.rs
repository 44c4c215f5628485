//! Lid-driven cavity: fluid fills [0, 1]², the lid y = 1 slides in +x at U = 1, the other walls
//! are at rest, all no-slip (docs/cases.md §2). Checked against the centre-line profiles of Ghia,
//! Ghia & Shin 1982 (JCP 48:387, Tables I–II): u(y) on x = 0.5 and v(x) on y = 0.5.

use crate::case::checks::{check_fixed_volume, check_positive, check_range, viscous_term};
use crate::case::error::{CaseError, ParameterError};
use crate::case::file::CaseInput;
use crate::case::guard::Footprint;
use crate::case::{typed, Entry};
use crate::case::{Case, Figures, Monitor, Setup, Study, StudyRuns};
use crate::cases::walls::ghia::{ghia, GhiaProfile};
use crate::driver::Finished;
use crate::numerics::geometry::{fluid_lattice, wall_ghosts, Side};
use crate::numerics::geometry::{ghost_layers, wall_parameters};
use crate::numerics::plots::{plot, vorticity_picture};
use crate::numerics::sampling::{rms_difference, shepard_sample};
use delfin_core::SchemeKind;
use delfin_core::ViscousTerm;
use delfin_core::{BodyState, Boundary, Domain, RigidMotion, Simulation, Slip};
use delfin_plot::{Chart, LineStyle, Series};
use serde::{Deserialize, Serialize};
use serde_json::{json, Value};
use std::path::Path;

/// The registry entry.
pub const ENTRY: Entry = Entry {
    name: "cavity",
    description:
        "lid-driven cavity, Re = 100 or 1000, against Ghia et al. 1982's centre-line profiles",
    parse: typed::<Cavity>,
};

/// Parameters of the cavity (non-dimensional: L = U = ρ0 = 1).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Cavity {
    /// Reynolds number U L/ν.
    pub re: f64,
    /// Particles across the cavity.
    pub nx: usize,
    /// End time in L/U (≈ 30 reaches the steady state at Re = 100, docs/cases.md §2.2).
    pub tf: f64,
    /// Time between outputs.
    pub output_interval: f64,
    /// Sound speed in U (10: Mach 0.1, docs/theory.md §2.3).
    pub c0: f64,
    /// Scheme.
    #[serde(with = "crate::case::names::scheme")]
    pub scheme: SchemeKind,
    /// Hold the fluid's total volume Σ m/ρ (δ family only; off by default):
    /// `delfin_core::SchemeParameters::fixed_volume`, measured in docs/validation.md.
    pub fixed_volume: bool,
    /// The viscous term's pair form, `monaghan` or `morris` (δ family only; default
    /// `monaghan`): `delfin_core::ViscousTerm`, measured in docs/validation.md.
    #[serde(with = "crate::case::names::viscous_term")]
    pub viscous_term: ViscousTerm,
}

impl Default for Cavity {
    fn default() -> Self {
        Cavity {
            re: 100.0,
            nx: 50,
            tf: 30.0,
            output_interval: 1.0,
            c0: 10.0,
            scheme: SchemeKind::DeltaPlus,
            fixed_volume: false,
            viscous_term: ViscousTerm::Monaghan,
        }
    }
}

/// Centre-line comparison with Ghia et al.
#[derive(Debug, Clone, PartialEq)]
pub struct CavityProfiles {
    /// (y, Ghia's u, ours) on x = 0.5.
    pub u: Vec<(f64, f64, f64)>,
    /// (x, Ghia's v, ours) on y = 0.5.
    pub v: Vec<(f64, f64, f64)>,
    /// RMS of (ours − Ghia) for u, in U.
    pub u_rms: f64,
    /// RMS of (ours − Ghia) for v, in U.
    pub v_rms: f64,
}

impl Case for Cavity {
    fn name(&self) -> &'static str {
        ENTRY.name
    }

    fn validate(&self) -> Result<(), ParameterError> {
        check_range("re", self.re, 1.0, 1.0e4, "1 to 10000")?;
        check_range("nx", self.nx, 10, 1000, "10 to 1000")?;
        check_positive("tf", self.tf)?;
        check_positive("output_interval", self.output_interval)?;
        check_range(
            "c0",
            self.c0,
            5.0,
            100.0,
            "5 to 100 (in units of the lid speed)",
        )?;
        check_fixed_volume(self.scheme, self.fixed_volume)?;
        viscous_term(self.scheme, self.viscous_term)?;
        Ok(())
    }

    fn resolved(&self) -> String {
        CaseInput::resolved(ENTRY.name, self).expect("parameters serialise to TOML")
    }

    fn setup(&self) -> Result<Setup, ParameterError> {
        self.validate()?;
        let kind = self.scheme;
        let dx = 1.0 / self.nx as f64;
        let mut prm = wall_parameters(kind, dx, 1.0, self.c0, 1.0 / self.re, 1.0);
        prm.fixed_volume = self.fixed_volume;
        prm.viscosity.term = viscous_term(kind, self.viscous_term)?;
        let (lo, hi) = ([0.0, 0.0], [1.0, 1.0]);
        let fluid = fluid_lattice(lo, hi, dx, prm.h(), |_, _| 1.0, |_, _| true)?;
        let layers = ghost_layers(&prm);
        let mut walls = wall_ghosts(lo, hi, dx, prm.h(), layers, Side::Bottom, true);
        walls.extend(wall_ghosts(lo, hi, dx, prm.h(), layers, Side::Left, false));
        walls.extend(wall_ghosts(lo, hi, dx, prm.h(), layers, Side::Right, false));
        let lid = wall_ghosts(lo, hi, dx, prm.h(), layers, Side::Top, true);
        let mut boundary = Boundary::new();
        let id = fluid.len() as u64;
        boundary.add_body(
            "walls",
            RigidMotion::Fixed,
            Slip::NoSlip,
            BodyState::at_rest([0.5, 0.5]),
            &walls,
            id,
        );
        let l = boundary.add_body(
            "lid",
            RigidMotion::Fixed,
            Slip::NoSlip,
            BodyState::at_rest([0.5, 1.0]),
            &lid,
            id + walls.len() as u64,
        );
        boundary.bodies_mut()[l].surface_velocity = [1.0, 0.0];
        let domain = Domain {
            lower: [-1.0, -1.0],
            upper: [2.0, 2.0],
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
        Box::new(CavityMonitor(self.clone()))
    }

    fn footprint(&self) -> Footprint {
        let n = self.nx as f64 + 8.0;
        Footprint {
            particles: n * n,
            parameters: "nx",
        }
    }

    fn study(&self) -> Option<&dyn Study> {
        Some(self)
    }
}

impl Study for Cavity {
    fn with_resolution(&self, nx: usize) -> Box<dyn Study> {
        Box::new(Cavity { nx, ..self.clone() })
    }

    fn studied(&self) -> Box<dyn Study> {
        Box::new(self.clone())
    }

    fn resolutions(&self) -> Vec<usize> {
        vec![25, 50, 100]
    }

    fn measure(&self, finished: &Finished, _dir: &Path) -> Result<Figures, CaseError> {
        let mut f = Figures::new();
        if let Some(p) = self.profiles(&finished.sim) {
            f.push(("u_rms_ghia".into(), p.u_rms));
            f.push(("v_rms_ghia".into(), p.v_rms));
        }
        Ok(f)
    }

    fn references(&self) -> Value {
        let mut m = serde_json::Map::new();
        m.insert("case".into(), json!(ENTRY.name));
        m.insert("re".into(), json!(self.re));
        m.insert("velocity".into(), json!(1.0));
        m.insert("length".into(), json!(1.0));
        m.insert("density".into(), json!(1.0));
        m.extend(crate::numerics::references::of(ENTRY.name));
        Value::Object(m)
    }

    fn figures(&self, runs: &StudyRuns, out: &Path) -> Result<(), CaseError> {
        if let Some((n, fin, _)) = runs.iter().max_by_key(|f| f.0) {
            let sim = &fin.sim;
            vorticity_picture(
                &out.join("vorticity.png"),
                format!("Cavity Re = {}, nx = {n}, t = {:.1}", self.re, sim.time()),
                sim,
                ([0.0, 0.0], [1.0, 1.0]),
                vec![vec![
                    [0.0, 0.0],
                    [1.0, 0.0],
                    [1.0, 1.0],
                    [0.0, 1.0],
                    [0.0, 0.0],
                ]],
                "L/U",
            )?;
        }
        self.profile_figures(runs, out)
    }
}

impl Cavity {
    /// Samples the centre lines at Ghia's points (Shepard interpolation over the fluid and the
    /// lid, whose ghosts carry the lid speed on the wall) and compares. `None` when Ghia has no
    /// table for this Re.
    pub fn profiles(&self, sim: &Simulation<2>) -> Option<CavityProfiles> {
        let re = self.re.round() as u32;
        if (self.re - re as f64).abs() > 1e-9 {
            return None;
        }
        let gu = ghia(GhiaProfile::U, re).ok()?;
        let gv = ghia(GhiaProfile::V, re).ok()?;
        let f = &sim.fluid;
        let volume: Vec<f64> = f.mass.iter().zip(&f.density).map(|(m, r)| m / r).collect();
        let h = sim.scheme().parameters().h();
        let u: Vec<f64> = f.velocity.iter().map(|v| v[0]).collect();
        let v: Vec<f64> = f.velocity.iter().map(|v| v[1]).collect();
        // points on the walls themselves take the wall value exactly
        let sample =
            |points: &[[f64; 2]], values: &[f64], wall: &dyn Fn(&[f64; 2]) -> Option<f64>| {
                let inner = shepard_sample(points, &f.position, values, &volume, h);
                points
                    .iter()
                    .zip(inner)
                    .map(|(p, s)| wall(p).or(s))
                    .collect::<Vec<_>>()
            };
        let on_wall = |p: &[f64; 2], lid: f64| {
            if p[1] >= 1.0 - 1e-12 {
                Some(lid)
            } else if p[1] <= 1e-12 || p[0] <= 1e-12 || p[0] >= 1.0 - 1e-12 {
                Some(0.0)
            } else {
                None
            }
        };
        let pu: Vec<[f64; 2]> = gu.iter().map(|&(y, _)| [0.5, y]).collect();
        let pv: Vec<[f64; 2]> = gv.iter().map(|&(x, _)| [x, 0.5]).collect();
        let su = sample(&pu, &u, &|p| on_wall(p, 1.0));
        let sv = sample(&pv, &v, &|p| on_wall(p, 0.0));
        let ref_u: Vec<f64> = gu.iter().map(|p| p.1).collect();
        let ref_v: Vec<f64> = gv.iter().map(|p| p.1).collect();
        let u_rms = rms_difference(&su, &ref_u)?;
        let v_rms = rms_difference(&sv, &ref_v)?;
        Some(CavityProfiles {
            u: gu
                .iter()
                .zip(&su)
                .map(|(&(y, g), s)| (y, g, s.unwrap_or(f64::NAN)))
                .collect(),
            v: gv
                .iter()
                .zip(&sv)
                .map(|(&(x, g), s)| (x, g, s.unwrap_or(f64::NAN)))
                .collect(),
            u_rms,
            v_rms,
        })
    }
}

/// `series.csv` of the cavity: kinetic energy and, where Ghia has a table, the profile errors.
pub struct CavityMonitor(pub Cavity);

impl Monitor for CavityMonitor {
    fn header(&self) -> Vec<String> {
        ["t", "kinetic_energy", "u_rms_ghia", "v_rms_ghia"]
            .map(String::from)
            .to_vec()
    }
    fn row(&mut self, sim: &Simulation<2>) -> Vec<f64> {
        let (u, v) = match self.0.profiles(sim) {
            Some(p) => (p.u_rms, p.v_rms),
            None => (f64::NAN, f64::NAN),
        };
        vec![sim.time(), sim.fluid.kinetic_energy(), u, v]
    }
}

impl Cavity {
    /// The centre-line profiles of every resolution against Ghia's points.
    fn profile_figures(&self, runs: &StudyRuns, out: &Path) -> Result<(), CaseError> {
        let mut u = Vec::new();
        let mut v = Vec::new();
        let mut reference = None;
        for (n, fin, _) in runs {
            if let Some(p) = self.profiles(&fin.sim) {
                u.push(Series::new(
                    format!("nx = {n}"),
                    p.u.iter().map(|&(y, _, s)| (s, y)).collect(),
                    LineStyle::Solid,
                ));
                v.push(Series::new(
                    format!("nx = {n}"),
                    p.v.iter().map(|&(x, _, s)| (x, s)).collect(),
                    LineStyle::Solid,
                ));
                reference = Some(p);
            }
        }
        let Some(p) = reference else { return Ok(()) };
        u.push(Series::new(
            "Ghia et al. 1982",
            p.u.iter().map(|&(y, g, _)| (g, y)).collect(),
            LineStyle::Markers,
        ));
        v.push(Series::new(
            "Ghia et al. 1982",
            p.v.iter().map(|&(x, g, _)| (x, g)).collect(),
            LineStyle::Markers,
        ));
        let re = self.re;
        plot(
            &out.join("u_centreline.png"),
            &Chart {
                title: format!("Cavity Re = {re}: u on x = 0.5"),
                x_label: "u / U".into(),
                y_label: "y / L".into(),
                log_y: false,
            },
            &u,
        )?;
        plot(
            &out.join("v_centreline.png"),
            &Chart {
                title: format!("Cavity Re = {re}: v on y = 0.5"),
                x_label: "x / L".into(),
                y_label: "v / U".into(),
                log_y: false,
            },
            &v,
        )
    }
}
