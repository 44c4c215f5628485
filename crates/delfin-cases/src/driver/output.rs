//! The files a run writes at each output: `bodies.csv`, the case's series, `shift.csv` and
//! the ParaView frames of every particle set, opened fresh or, on resume, cut back to the
//! checkpoint's time.

use super::resume::Plan;
use crate::case::error::CaseError;
use crate::case::Monitor;
use delfin_core::Simulation;
use delfin_io::table::CsvAppender;
use delfin_io::vtk::{Collection, PointData};
use std::path::{Path, PathBuf};

/// Header of `bodies.csv`.
pub const BODIES_HEADER: [&str; 11] = [
    "t", "body", "x", "y", "angle", "u", "v", "omega", "fx", "fy", "torque",
];

/// Header of `shift.csv`.
pub const SHIFT_HEADER: [&str; 3] = ["t", "max", "mean"];

/// Header of `fluid.csv`: the fluid volume Σ m/ρ and its volume-weighted mean pressure.
pub const FLUID_HEADER: [&str; 3] = ["t", "volume", "p_mean"];

/// The open output files of a run.
pub(super) struct Outputs {
    out: PathBuf,
    bodies: Option<CsvAppender>,
    series: CsvAppender,
    series_file: &'static str,
    shift: Option<CsvAppender>,
    fluid: CsvAppender,
    fluid_pvd: Collection,
    body_pvds: Vec<Collection>,
    snapshots: bool,
    /// Index of the next frame.
    pub(super) index: usize,
    /// The monitor's row at the last output.
    pub(super) last_row: Vec<f64>,
}

impl Outputs {
    /// The tables a run writes (name, header, rows per output): `bodies.csv` where there are
    /// bodies, the case's series, `fluid.csv`, `shift.csv` for shifting schemes.
    pub(super) fn tables(
        monitor: &dyn Monitor,
        bodies: usize,
        shifting: bool,
    ) -> Vec<(&'static str, Vec<String>, usize)> {
        let mut tables = Vec::new();
        let strings = |h: &[&str]| h.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        if bodies > 0 {
            tables.push(("bodies.csv", strings(&BODIES_HEADER), bodies));
        }
        tables.push((monitor.file(), monitor.header(), 1));
        tables.push(("fluid.csv", strings(&FLUID_HEADER), 1));
        if shifting {
            tables.push(("shift.csv", strings(&SHIFT_HEADER), 1));
        }
        tables
    }

    /// Opens the files: fresh, or (with a resume's `plan`, already checked) cut back to the
    /// checkpoint's time. `names` are the bodies'.
    pub(super) fn open(
        out: &Path,
        monitor: &dyn Monitor,
        names: &[String],
        shifting: bool,
        snapshots: bool,
        plan: Option<Plan>,
    ) -> Result<Outputs, CaseError> {
        let series_file = monitor.file();
        let tables = Self::tables(monitor, names.len(), shifting);
        let mut appenders = Vec::new();
        let (collections, index) = match plan {
            Some(plan) => {
                for ((name, header, _), (_, kept)) in tables.iter().zip(plan.tables) {
                    let path = out.join(name);
                    let header: Vec<&str> = header.iter().map(|s| s.as_str()).collect();
                    appenders.push(
                        CsvAppender::resume_with(&path, &header, kept)
                            .map_err(CaseError::io(&path))?,
                    );
                }
                for c in &plan.collections {
                    c.write().map_err(CaseError::io(c.path()))?;
                }
                (plan.collections, plan.outputs)
            }
            None => {
                for (name, header, _) in &tables {
                    let path = out.join(name);
                    let header: Vec<&str> = header.iter().map(|s| s.as_str()).collect();
                    appenders
                        .push(CsvAppender::create(&path, &header).map_err(CaseError::io(&path))?);
                }
                let mut collections = vec![Collection::new(out.join("fluid.pvd"))];
                collections.extend(
                    names
                        .iter()
                        .map(|n| Collection::new(out.join(format!("{n}.pvd")))),
                );
                (collections, 0)
            }
        };
        let mut appenders = appenders.into_iter();
        let bodies = if names.is_empty() {
            None
        } else {
            appenders.next()
        };
        let series = appenders.next().expect("the series table");
        let fluid = appenders.next().expect("the fluid table");
        let shift = appenders.next();
        let (fluid_pvd, body_pvds) = if collections.is_empty() {
            (
                Collection::new(out.join("fluid.pvd")),
                names
                    .iter()
                    .map(|n| Collection::new(out.join(format!("{n}.pvd"))))
                    .collect(),
            )
        } else {
            let mut c = collections.into_iter();
            (c.next().expect("fluid.pvd"), c.collect())
        };
        Ok(Outputs {
            out: out.to_path_buf(),
            bodies,
            series,
            series_file,
            shift,
            fluid,
            fluid_pvd,
            body_pvds,
            snapshots,
            index,
            last_row: Vec::new(),
        })
    }

    /// Writes one output of `sim`: a row per body, the case's row, the shift statistics and
    /// (with snapshots) a frame of every particle set; then starts the next load interval.
    pub(super) fn write(
        &mut self,
        sim: &mut Simulation<2>,
        monitor: &mut dyn Monitor,
    ) -> Result<(), CaseError> {
        sim.refresh_pressure();
        let out = &self.out;
        if let Some(csv) = self.bodies.as_mut() {
            for (b, body) in sim.boundary.bodies().iter().enumerate() {
                let s = &body.state;
                let l = &sim.boundary.interval_loads(b);
                let row = [
                    sim.time(),
                    b as f64,
                    s.centre[0],
                    s.centre[1],
                    s.orientation,
                    s.velocity[0],
                    s.velocity[1],
                    s.angular_velocity,
                    l.force[0],
                    l.force[1],
                    l.torque,
                ];
                csv.append_row(&row)
                    .map_err(CaseError::io(out.join("bodies.csv")))?;
            }
        }
        self.last_row = monitor.row(sim);
        monitor.after_output(out, sim)?;
        self.series
            .append_row(&self.last_row)
            .map_err(CaseError::io(out.join(self.series_file)))?;
        if let (Some(csv), Some(stats)) = (self.shift.as_mut(), sim.scheme().shift_statistics()) {
            csv.append_row(&[sim.time(), stats.last_max, stats.last_mean])
                .map_err(CaseError::io(out.join("shift.csv")))?;
        }
        let (volume, p_mean) = volume_and_mean_pressure(sim);
        self.fluid
            .append_row(&[sim.time(), volume, p_mean])
            .map_err(CaseError::io(out.join("fluid.csv")))?;
        sim.boundary.reset_impulses();
        if self.snapshots {
            let name = format!("fluid_{:05}.vtu", self.index);
            crate::numerics::snapshot::write_fluid(&out.join(&name), sim)?;
            self.fluid_pvd
                .add(sim.time(), &name)
                .map_err(CaseError::io(out.join("fluid.pvd")))?;
            for (b, body) in sim.boundary.bodies().iter().enumerate() {
                let name = format!("{}_{:05}.vtu", body.name, self.index);
                write_ghosts(&out.join(&name), sim, b)?;
                self.body_pvds[b]
                    .add(sim.time(), &name)
                    .map_err(CaseError::io(out.join(format!("{}.pvd", body.name))))?;
            }
        }
        self.index += 1;
        Ok(())
    }
}

/// The fluid volume Σ m/ρ and the volume-weighted mean pressure Σ V p / Σ V (after
/// `refresh_pressure`), summed in particle order.
fn volume_and_mean_pressure(sim: &Simulation<2>) -> (f64, f64) {
    let f = &sim.fluid;
    let (mut volume, mut pv) = (0.0, 0.0);
    for i in 0..f.len() {
        let v = f.mass[i] / f.density[i];
        volume += v;
        pv += v * f.pressure[i];
    }
    (volume, if volume > 0.0 { pv / volume } else { 0.0 })
}

fn write_ghosts(path: &Path, sim: &Simulation<2>, body: usize) -> Result<(), CaseError> {
    let g = &sim.boundary.ghosts;
    let r = sim.boundary.bodies()[body].ghost_range();
    let mut data = PointData::new()
        .vector("velocity", &g.velocity[r.clone()])
        .vector("wall_velocity", &g.wall_velocity[r.clone()])
        .scalar("pressure", &g.pressure[r.clone()])
        .scalar("density", &g.density[r.clone()]);
    data.ids = Some(("id", &g.id[r.clone()]));
    data.time = Some(sim.time());
    delfin_io::vtk::write_points(path, &g.position[r], &data).map_err(CaseError::io(path))
}
