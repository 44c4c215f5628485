//! Start-up channel flows between two no-slip plates, periodic along x (Morris, Fox & Zhu 1997,
//! JCP 136:214, §5.1–5.2; docs/cases.md §3–4): Poiseuille flow driven by a body force F and Couette
//! flow driven by the upper plate sliding at U0. L = 1e-3 m, ν = 1e-6 m²/s, F = 1e-4 m/s² so that
//! u_max = F L²/(8ν) = 1.25e-5 m/s; Couette U0 = 1.25e-5 m/s. Exact solutions: the series of
//! Morris et al. Eq. 21–22, evaluated by `channel_flow`.

use crate::case::checks::{check_positive, check_range, viscous_term};
use crate::case::error::{CaseError, ParameterError};
use crate::case::file::{CaseFileError, CaseInput};
use crate::case::guard::Footprint;
use crate::case::{located, Entry};
use crate::case::{Case, Figures, Monitor, Setup, Study, StudyRuns};
use crate::cases::walls::channel_flow::{couette_velocity, poiseuille_velocity, DEFAULT_TERMS};
use crate::driver::Finished;
use crate::numerics::geometry::{fluid_lattice, wall_ghosts, Side};
use crate::numerics::geometry::{ghost_layers, wall_parameters};
use crate::numerics::plots::plot;
use crate::numerics::tables::{column, read_csv};
use delfin_core::SchemeKind;
use delfin_core::ViscousTerm;
use delfin_core::{BodyState, Boundary, Domain, RigidMotion, Simulation, Slip};
use delfin_plot::{Chart, LineStyle, Series};
use serde::{Deserialize, Serialize};
use serde_json::{json, Value};
use std::path::Path;

/// The registry entry of the Poiseuille flow.
pub const POISEUILLE: Entry = Entry {
    name: "poiseuille",
    description:
        "body-force driven start-up flow between plates, against Morris et al. 1997's series",
    parse: |input| parse(input, ChannelFlow::Poiseuille),
};

/// The registry entry of the Couette flow.
pub const COUETTE: Entry = Entry {
    name: "couette",
    description: "shear-driven start-up flow between plates, against Morris et al. 1997's series",
    parse: |input| parse(input, ChannelFlow::Couette),
};

fn parse(input: &CaseInput, flow: ChannelFlow) -> Result<Box<dyn Case>, CaseFileError> {
    let channel: Channel = input.typed()?;
    channel.validate().map_err(|e| located(input, e))?;
    Ok(Box::new(ChannelCase { flow, channel }))
}

/// A channel flow as a case: which flow, and its parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct ChannelCase {
    /// Which flow.
    pub flow: ChannelFlow,
    /// Its parameters.
    pub channel: Channel,
}

/// Which channel flow.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ChannelFlow {
    /// Body-force driven.
    Poiseuille,
    /// Driven by the upper plate.
    Couette,
}

/// Parameters of a channel flow (SI units; defaults from Morris et al. 1997).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Channel {
    /// Particles across the gap L.
    pub nx: usize,
    /// End time, s (the flow is steady to 1e-4 by t ≈ 1 s).
    pub tf: f64,
    /// Time between outputs, s.
    pub output_interval: f64,
    /// Reynolds number u_max L/ν (sets ν; the default 0.0125 is Morris et al.'s).
    pub re: f64,
    /// Scheme.
    #[serde(with = "crate::case::names::scheme")]
    pub scheme: SchemeKind,
    /// The viscous term's pair form, `monaghan` or `morris` (δ family only; default
    /// `monaghan`): `delfin_core::ViscousTerm`, measured in docs/validation.md.
    #[serde(with = "crate::case::names::viscous_term")]
    pub viscous_term: ViscousTerm,
}

impl Default for Channel {
    fn default() -> Self {
        Channel {
            nx: 40,
            tf: 1.0,
            output_interval: 0.0225,
            re: 0.0125,
            scheme: SchemeKind::DeltaPlus,
            viscous_term: ViscousTerm::Monaghan,
        }
    }
}

impl Channel {
    /// Gap L, m.
    pub const LENGTH: f64 = 1e-3;
    /// Peak velocity u_max (Poiseuille) and plate speed U0 (Couette), m/s.
    pub const U_MAX: f64 = 1.25e-5;
    /// Density, kg/m³.
    pub const RHO0: f64 = 1000.0;
    /// The times Morris et al. compare at, s.
    pub const TIMES: [f64; 4] = [0.0225, 0.045, 0.1125, 0.225];

    /// Checks every parameter's range.
    pub fn validate(&self) -> Result<(), ParameterError> {
        check_range("nx", self.nx, 10, 400, "10 to 400")?;
        check_positive("tf", self.tf)?;
        check_positive("output_interval", self.output_interval)?;
        check_positive("re", self.re)?;
        viscous_term(self.scheme, self.viscous_term)?;
        Ok(())
    }

    /// Kinematic viscosity u_max L / Re.
    pub fn nu(&self) -> f64 {
        Self::U_MAX * Self::LENGTH / self.re
    }

    /// The body force (Poiseuille) giving u_max = F L²/(8ν).
    pub fn force(&self) -> f64 {
        8.0 * self.nu() * Self::U_MAX / (Self::LENGTH * Self::LENGTH)
    }

    /// The artificial sound speed: the largest of Morris et al.'s (1997, §2.3) three bounds
    /// for a density variation of 1 %, `c² ≥ max(U²/δ, ν U/(L δ), F L/δ)` with δ = 0.01. Viscous
    /// stresses dominate this flow (ν/L ≫ U), so the second and third bounds set c0, not the
    /// `10 U` of docs/theory.md §2.3; with `10 U` alone the walls excite an acoustic oscillation.
    pub fn sound_speed(&self, flow: ChannelFlow) -> f64 {
        let delta = 0.01;
        let (u, l) = (Self::U_MAX, Self::LENGTH);
        let force = match flow {
            ChannelFlow::Poiseuille => self.force(),
            ChannelFlow::Couette => 0.0,
        };
        let c2 = (u * u / delta)
            .max(self.nu() * u / (l * delta))
            .max(force * l / delta);
        c2.sqrt().max(10.0 * u)
    }

    /// Builds the channel.
    pub fn setup(&self, flow: ChannelFlow) -> Result<Setup, ParameterError> {
        self.validate()?;
        let kind = self.scheme;
        let l = Self::LENGTH;
        let dx = l / self.nx as f64;
        let c0 = self.sound_speed(flow);
        let mut prm = wall_parameters(kind, dx, Self::RHO0, c0, self.nu(), Self::U_MAX);
        prm.viscosity.term = viscous_term(kind, self.viscous_term)?;
        if flow == ChannelFlow::Poiseuille {
            prm.body_force = [self.force(), 0.0, 0.0];
        }
        let layers = ghost_layers(&prm);
        // periodic length: at least two neighbour radii
        let cells =
            ((2.2 * prm.support() * (1.0 + prm.skin) / dx).ceil() as usize).max(self.nx / 2);
        let lx = cells as f64 * dx;
        let (lo, hi) = ([0.0, 0.0], [lx, l]);
        let fluid = fluid_lattice(lo, hi, dx, prm.h(), |_, _| Self::RHO0, |_, _| true)?;
        let mut boundary = Boundary::new();
        let mut id = fluid.len() as u64;
        let bottom = wall_ghosts(lo, hi, dx, prm.h(), layers, Side::Bottom, false);
        let top = wall_ghosts(lo, hi, dx, prm.h(), layers, Side::Top, false);
        boundary.add_body(
            "bottom",
            RigidMotion::Fixed,
            Slip::NoSlip,
            BodyState::at_rest([0.0, 0.0]),
            &bottom,
            id,
        );
        id += bottom.len() as u64;
        let t = boundary.add_body(
            "top",
            RigidMotion::Fixed,
            Slip::NoSlip,
            BodyState::at_rest([0.0, l]),
            &top,
            id,
        );
        if flow == ChannelFlow::Couette {
            boundary.bodies_mut()[t].surface_velocity = [Self::U_MAX, 0.0];
        }
        let margin = (layers + 2) as f64 * dx;
        let domain = Domain {
            lower: [0.0, -margin],
            upper: [lx, l + margin],
            periodic: [true, false],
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

    /// The exact velocity at height y and time t.
    pub fn exact(&self, flow: ChannelFlow, y: f64, t: f64) -> f64 {
        match flow {
            ChannelFlow::Poiseuille => {
                poiseuille_velocity(y, t, Self::LENGTH, self.nu(), self.force(), DEFAULT_TERMS)
            }
            ChannelFlow::Couette => {
                couette_velocity(y, t, Self::LENGTH, self.nu(), Self::U_MAX, DEFAULT_TERMS)
            }
        }
    }

    /// RMS and largest error of u over all particles, relative to u_max.
    pub fn errors(&self, flow: ChannelFlow, sim: &Simulation<2>) -> (f64, f64) {
        let f = &sim.fluid;
        let t = sim.time();
        let mut sum = 0.0;
        let mut max = 0.0f64;
        for i in 0..f.len() {
            let e = (f.velocity[i][0] - self.exact(flow, f.position[i][1], t)) / Self::U_MAX;
            sum += e * e;
            max = max.max(e.abs());
        }
        ((sum / f.len() as f64).sqrt(), max)
    }
}

/// `series.csv` of a channel flow: RMS and largest velocity error relative to u_max.
pub struct ChannelMonitor(pub Channel, pub ChannelFlow);

impl Monitor for ChannelMonitor {
    fn header(&self) -> Vec<String> {
        [
            "t",
            "u_rms_error",
            "u_max_error",
            "u_centre",
            "u_centre_exact",
        ]
        .map(String::from)
        .to_vec()
    }
    fn row(&mut self, sim: &Simulation<2>) -> Vec<f64> {
        let (rms, max) = self.0.errors(self.1, sim);
        // mean u, and mean exact u, of the particles within Δx of the centre line
        let f = &sim.fluid;
        let half = 0.5 * Channel::LENGTH;
        let dx = sim.scheme().parameters().dx;
        let (mut s, mut e, mut n) = (0.0, 0.0, 0usize);
        for i in 0..f.len() {
            let y = f.position[i][1];
            if (y - half).abs() < dx {
                s += f.velocity[i][0];
                e += self.0.exact(self.1, y, sim.time());
                n += 1;
            }
        }
        let n = n.max(1) as f64;
        vec![sim.time(), rms, max, s / n, e / n]
    }
}

impl ChannelCase {
    fn entry(&self) -> &'static Entry {
        match self.flow {
            ChannelFlow::Poiseuille => &POISEUILLE,
            ChannelFlow::Couette => &COUETTE,
        }
    }
}

impl Case for ChannelCase {
    fn name(&self) -> &'static str {
        self.entry().name
    }

    fn validate(&self) -> Result<(), ParameterError> {
        self.channel.validate()
    }

    fn resolved(&self) -> String {
        CaseInput::resolved(self.name(), &self.channel).expect("parameters serialise to TOML")
    }

    fn setup(&self) -> Result<Setup, ParameterError> {
        self.channel.setup(self.flow)
    }

    fn monitor(&self) -> Box<dyn Monitor + Send> {
        Box::new(ChannelMonitor(self.channel.clone(), self.flow))
    }

    fn footprint(&self) -> Footprint {
        // nx across the channel (and its wall layers), a periodic length of nx/2 cells (at
        // least a few neighbour radii)
        let n = self.channel.nx as f64;
        Footprint {
            particles: (n + 8.0) * (0.5 * n).max(8.0),
            parameters: "nx",
        }
    }

    fn study(&self) -> Option<&dyn Study> {
        Some(self)
    }
}

impl Study for ChannelCase {
    fn with_resolution(&self, nx: usize) -> Box<dyn Study> {
        let channel = Channel {
            nx,
            ..self.channel.clone()
        };
        Box::new(ChannelCase { channel, ..*self })
    }

    fn studied(&self) -> Box<dyn Study> {
        Box::new(self.clone())
    }

    fn resolutions(&self) -> Vec<usize> {
        vec![10, 20, 40]
    }

    fn measure(&self, finished: &Finished, dir: &Path) -> Result<Figures, CaseError> {
        let (h, rows) = read_csv(&dir.join("series.csv"))?;
        let t = column(&h, &rows, "t");
        let e = column(&h, &rows, "u_rms_error");
        let targets = Channel::TIMES
            .iter()
            .map(|&t| (format!("u_rms_error_t{t}"), t))
            .chain([("u_rms_error_final".to_string(), finished.sim.time())]);
        let mut f = Figures::new();
        for (name, target) in targets {
            // the output nearest to the comparison time
            if let Some(k) = (0..t.len())
                .min_by(|&a, &b| (t[a] - target).abs().total_cmp(&(t[b] - target).abs()))
            {
                f.push((name, e[k]));
            }
        }
        Ok(f)
    }

    fn references(&self) -> Value {
        let c = &self.channel;
        let force = match self.flow {
            ChannelFlow::Poiseuille => c.force(),
            ChannelFlow::Couette => 0.0,
        };
        let mut m = serde_json::Map::new();
        m.insert("case".into(), json!(self.name()));
        m.insert("length".into(), json!(Channel::LENGTH));
        m.insert("nu".into(), json!(c.nu()));
        m.insert("u_max".into(), json!(Channel::U_MAX));
        m.insert("force".into(), json!(force));
        m.insert("density".into(), json!(Channel::RHO0));
        m.extend(crate::numerics::references::of(self.name()));
        Value::Object(m)
    }

    fn figures(&self, runs: &StudyRuns, out: &Path) -> Result<(), CaseError> {
        let (c, flow) = (&self.channel, self.flow);
        let name = match flow {
            ChannelFlow::Poiseuille => "Poiseuille",
            ChannelFlow::Couette => "Couette",
        };
        let mut errors = Vec::new();
        for (n, _, dir) in runs {
            let (h, rows) = read_csv(&dir.join("series.csv"))?;
            let t = column(&h, &rows, "t");
            let e = column(&h, &rows, "u_rms_error");
            errors.push(Series::new(
                format!("nx = {n}"),
                t.into_iter().zip(e).skip(1).collect(),
                LineStyle::Solid,
            ));
        }
        plot(
            &out.join("error.png"),
            &Chart {
                title: format!("{name} flow: RMS velocity error"),
                x_label: "t (s)".into(),
                y_label: "RMS(u − u_exact) / u_max".into(),
                log_y: true,
            },
            &errors,
        )?;
        // the finest run's final profile against the series solution
        if let Some((n, fin, _)) = runs.iter().max_by_key(|f| f.0) {
            let f = &fin.sim.fluid;
            let l = Channel::LENGTH;
            let pts = f
                .position
                .iter()
                .zip(&f.velocity)
                .map(|(x, u)| (u[0] / Channel::U_MAX, x[1] / l))
                .collect();
            let t = fin.sim.time();
            let exact = (0..=100)
                .map(|k| {
                    let y = k as f64 / 100.0 * l;
                    (c.exact(flow, y, t) / Channel::U_MAX, y / l)
                })
                .collect();
            plot(
                &out.join("profile.png"),
                &Chart {
                    title: format!("{name} flow at t = {t:.3} s, nx = {n}"),
                    x_label: "u / u_max".into(),
                    y_label: "y / L".into(),
                    log_y: false,
                },
                &[
                    Series::new("delfin", pts, LineStyle::Markers),
                    Series::new("series solution", exact, LineStyle::Dashed),
                ],
            )?;
        }
        Ok(())
    }
}
