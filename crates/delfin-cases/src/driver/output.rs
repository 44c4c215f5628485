//! The files a run writes at each output: `bodies.csv`, the case's series, `shift.csv` and
//! the ParaView frames of every particle set, opened fresh or, on resume, cut back to the
//! checkpoint's time.

use crate::case::Monitor;
use crate::error::CaseError;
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
    /// Opens the files: fresh, or cut back to time `resume_at`. `names` are the bodies'.
    pub(super) fn open(
        out: &Path,
        monitor: &dyn Monitor,
        names: &[String],
        shifting: bool,
        snapshots: bool,
        resume_at: Option<f64>,
    ) -> Result<Outputs, CaseError> {
        let series_file = monitor.file();
        let header = monitor.header();
        let header: Vec<&str> = header.iter().map(|s| s.as_str()).collect();
        let csv = |name: &str, header: &[&str]| -> Result<CsvAppender, CaseError> {
            let path = out.join(name);
            match resume_at {
                Some(t) => CsvAppender::resume(&path, header, t),
                None => CsvAppender::create(&path, header),
            }
            .map_err(CaseError::io(&path))
        };
        let pvd = |name: String| -> Result<Collection, CaseError> {
            let path = out.join(name);
            match resume_at {
                Some(t) => {
                    let mut c = Collection::resume(&path).map_err(CaseError::io(&path))?;
                    c.truncate_after(t).map_err(CaseError::io(&path))?;
                    Ok(c)
                }
                None => Ok(Collection::new(path)),
            }
        };
        let bodies = if names.is_empty() {
            None
        } else {
            Some(csv("bodies.csv", &BODIES_HEADER)?)
        };
        let series = csv(series_file, &header)?;
        let shift = if shifting {
            Some(csv("shift.csv", &SHIFT_HEADER)?)
        } else {
            None
        };
        let fluid = csv("fluid.csv", &FLUID_HEADER)?;
        let fluid_pvd = pvd("fluid.pvd".into())?;
        let body_pvds = names
            .iter()
            .map(|n| pvd(format!("{n}.pvd")))
            .collect::<Result<Vec<_>, _>>()?;
        let index = fluid_pvd.entries().len();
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
            crate::snapshot::write_fluid(&out.join(&name), sim)?;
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

/// Removes the files a previous run wrote into `out`, so that a directory never mixes two
/// runs. Files delfin does not write are left alone.
pub(super) fn clear_previous_run(out: &Path, bodies: &[String]) -> Result<(), CaseError> {
    let entries = std::fs::read_dir(out).map_err(CaseError::io(out))?;
    for entry in entries.flatten() {
        let name = entry.file_name();
        let name = name.to_string_lossy();
        let owned = matches!(
            name.as_ref(),
            "case.toml"
                | "run.json"
                | "bodies.csv"
                | "series.csv"
                | "metrics.csv"
                | "shift.csv"
                | "fluid.csv"
                | "fluid.pvd"
                | "checkpoint.bin"
        ) || (name.starts_with("fluid_") && name.ends_with(".vtu"))
            || bodies.iter().any(|b| {
                name == format!("{b}.pvd").as_str()
                    || (name.starts_with(&format!("{b}_")) && name.ends_with(".vtu"))
            });
        if owned {
            std::fs::remove_file(entry.path()).map_err(CaseError::io(entry.path()))?;
        }
    }
    Ok(())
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
