//! The files a run writes at each output: `bodies.csv`, the case's series, `shift.csv` and
//! the ParaView frames of every particle set, opened fresh or, on resume, cut back to the
//! checkpoint's time.

use super::resume::Plan;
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
/// runs: the fixed names a run writes, the frames `fluid_NNNNN.vtu`, `<body>.pvd` and
/// `<body>_NNNNN.vtu` of the bodies of this run and of the previous one (as its `run.json`
/// names them), and the temporary files `.<name>.<pid>.<n>.tmp` that a killed atomic write of
/// one of them leaves. Files delfin does not write are left alone.
pub(super) fn clear_previous_run(out: &Path, bodies: &[String]) -> Result<(), CaseError> {
    let mut bodies = bodies.to_vec();
    bodies.extend(previous_bodies(out));
    remove_matching(out, |name| {
        owned(name, &bodies) || stale_temporary(name, &bodies)
    })?;
    // a case's picture sequence (`frames/vorticity_NNNN.png`), the summary and figures
    // a case writes at the end and the swimmer's FTLE fields
    let frames = out.join("frames");
    if frames.is_dir() {
        remove_matching(&frames, |name| {
            name.strip_prefix("vorticity_")
                .and_then(|r| r.strip_suffix(".png"))
                .is_some_and(|n| !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit()))
        })?;
    }
    remove_matching(out, |name| {
        matches!(name, "summary.json" | "velocity.png" | "vorticity.png")
            || crate::swimmer::ftle::FILES.contains(&name)
    })
}

/// Removes the temporary files killed atomic writes left in `out` (see
/// [`clear_previous_run`]).
pub(super) fn clear_temporaries(out: &Path, bodies: &[String]) -> Result<(), CaseError> {
    remove_matching(out, |name| stale_temporary(name, bodies))
}

fn remove_matching(out: &Path, remove: impl Fn(&str) -> bool) -> Result<(), CaseError> {
    let entries = std::fs::read_dir(out).map_err(CaseError::io(out))?;
    for entry in entries.flatten() {
        let name = entry.file_name();
        let is_file = entry.file_type().map(|t| t.is_file()).unwrap_or(false);
        if is_file && remove(&name.to_string_lossy()) {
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

/// The bodies the previous run in `out` recorded in its `run.json` (none when it has none).
fn previous_bodies(out: &Path) -> Vec<String> {
    let Ok(text) = std::fs::read_to_string(out.join("run.json")) else {
        return Vec::new();
    };
    let Ok(record) = serde_json::from_str::<serde_json::Value>(&text) else {
        return Vec::new();
    };
    record["bodies"]
        .as_array()
        .map(|a| {
            a.iter()
                .filter_map(|b| b.as_str())
                .filter(|b| !b.is_empty() && !b.contains(['/', '\\']))
                .map(String::from)
                .collect()
        })
        .unwrap_or_default()
}

/// A file a run with these bodies writes.
fn owned(name: &str, bodies: &[String]) -> bool {
    let frame = |prefix: &str| {
        name.strip_prefix(prefix)
            .and_then(|r| r.strip_prefix('_'))
            .and_then(|r| r.strip_suffix(".vtu"))
            .is_some_and(|n| !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit()))
    };
    matches!(
        name,
        "case.toml"
            | "run.json"
            | "bodies.csv"
            | "series.csv"
            | "metrics.csv"
            | "shift.csv"
            | "fluid.csv"
            | "fluid.pvd"
            | "checkpoint.bin"
            | ".delfin-write-test"
    ) || frame("fluid")
        || bodies
            .iter()
            .any(|b| name.strip_suffix(".pvd") == Some(b.as_str()) || frame(b))
}

/// `.<name>.<pid>.<n>.tmp` of a file `name` a run writes: what a killed atomic write leaves.
fn stale_temporary(name: &str, bodies: &[String]) -> bool {
    let Some(rest) = name.strip_prefix('.').and_then(|r| r.strip_suffix(".tmp")) else {
        return false;
    };
    let mut parts = rest.rsplitn(3, '.');
    let (Some(n), Some(pid), Some(file)) = (parts.next(), parts.next(), parts.next()) else {
        return false;
    };
    let digits = |s: &str| !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit());
    digits(n) && digits(pid) && owned(file, bodies)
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_what_a_run_writes_is_recognised() {
        let bodies = vec!["lid".to_string()];
        for name in ["run.json", "fluid_00012.vtu", "lid.pvd", "lid_00003.vtu"] {
            assert!(owned(name, &bodies), "{name}");
        }
        for name in [
            "notes.txt",
            "fluid_mine.vtu",
            "fluid_.vtu",
            "lid2.pvd",
            "walls.pvd",
        ] {
            assert!(!owned(name, &bodies), "{name}");
        }
        assert!(stale_temporary(".fluid_00001.vtu.4242.7.tmp", &bodies));
        assert!(stale_temporary(".run.json.1.0.tmp", &bodies));
        assert!(!stale_temporary(".notes.txt.1.0.tmp", &bodies));
        assert!(!stale_temporary(".run.json.x.0.tmp", &bodies));
        assert!(!stale_temporary("run.json.1.0.tmp", &bodies));
    }
}
