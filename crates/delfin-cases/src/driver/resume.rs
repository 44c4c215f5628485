//! What a resume keeps of a run directory, worked out and checked before anything is written:
//! the checkpoint's content, `case.toml` against the checkpoint's copy, every table's header
//! and rows up to the checkpoint's time, the same number of outputs in every table, every
//! ParaView index (or, where one is missing, its reconstruction from the frames on disk)
//! listing one existing frame per output, and the case's own files that carry over the
//! checkpoint ([`crate::case::Monitor::resume`]). Only when all of it holds does the resume cut
//! the files back — the tables, the indexes, the frames after the checkpoint and the case's
//! numbered files past the new end ([`remove_tail`]) — and append.

use super::output::Outputs;
use crate::case::error::CaseError;
use crate::case::{Case, Monitor};
use delfin_core::Simulation;
use delfin_io::table::{CsvAppender, KeptRows};
use delfin_io::vtk::Collection;
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// The files of a run directory as a resume at time `t` continues them.
pub(super) struct Plan {
    /// The outputs written up to `t`.
    pub(super) outputs: usize,
    /// Each table (file name) with the rows it keeps.
    pub(super) tables: Vec<(&'static str, KeptRows)>,
    /// Each ParaView index with the frames it keeps (snapshots only).
    pub(super) collections: Vec<Collection>,
    /// `case.toml` was missing: it is written again from the checkpoint's copy.
    pub(super) restore_case: bool,
}

/// A table a run writes: name, header, rows per output.
pub(super) type Table = (&'static str, Vec<String>, usize);

fn refused(message: String) -> CaseError {
    CaseError::Refused(format!("cannot resume: {message}"))
}

/// What a resume checks its directory against.
pub(super) struct Check<'a> {
    /// The resolved case file the checkpoint and `case.toml` were written with.
    pub(super) saved: &'a str,
    /// The end time of the resumed run.
    pub(super) tf: f64,
    /// The bodies' names.
    pub(super) names: &'a [String],
    /// The scheme shifts (the run writes `shift.csv`).
    pub(super) shifting: bool,
    /// The run writes ParaView frames.
    pub(super) snapshots: bool,
}

impl Check<'_> {
    /// Restores `sim` from the checkpoint in `out` and checks every file the resume continues,
    /// the monitor's own included; writes nothing. A checkpoint or directory that does not fit
    /// is refused.
    pub(super) fn run(
        &self,
        out: &Path,
        sim: &mut Simulation<2>,
        monitor: &mut dyn Monitor,
    ) -> Result<Plan, CaseError> {
        let cannot = |e: CaseError| match e {
            CaseError::Checkpoint(m) => refused(m),
            other => other,
        };
        let path = out.join(super::checkpoint::FILE);
        let t = super::checkpoint::restore(&path, sim).map_err(cannot)?;
        let tf = self.tf;
        if !(t >= 0.0 && t < tf) {
            return Err(refused(format!(
                "{}: its time {t} is not within the run (0 to tf = {tf})",
                path.display()
            )));
        }
        let tables = Outputs::tables(monitor, self.names.len(), self.shifting);
        let plan = plan(
            out,
            self.saved,
            t,
            &tables,
            &prefixes(self.names),
            self.snapshots,
        )?;
        monitor.resume(out, t).map_err(cannot)?;
        Ok(plan)
    }
}

/// The particle sets' names: `fluid` and the bodies'.
fn prefixes(names: &[String]) -> Vec<String> {
    let mut prefixes = vec!["fluid".to_string()];
    prefixes.extend(names.iter().cloned());
    prefixes
}

/// Removes the old run's files past what the resumed run keeps and writes: every particle
/// set's frames from the checkpoint's output on (the resumed run writes them again up to its
/// end), and the case's numbered files past its end `tf` ([`Case::numbered_past`]), so that a
/// resume to an earlier end leaves no tail of the old run. Called once everything is checked.
pub(super) fn remove_tail(
    out: &Path,
    plan: &Plan,
    names: &[String],
    case: &dyn Case,
    tf: f64,
) -> Result<(), CaseError> {
    for prefix in prefixes(names) {
        let pattern = format!("{prefix}_{{n}}.vtu");
        super::manifest::remove_numbered(out, &pattern, plan.outputs as u64)?;
    }
    for (pattern, from) in case.numbered_past(tf) {
        super::manifest::remove_numbered(out, pattern, from)?;
    }
    Ok(())
}

/// Checks `out` for a resume at time `t` of the case whose resolved file is `resolved`, with
/// these tables and (with `snapshots`) one ParaView index per particle set (`prefixes`:
/// `fluid` and the bodies). Writes nothing.
pub(super) fn plan(
    out: &Path,
    resolved: &str,
    t: f64,
    tables: &[Table],
    prefixes: &[String],
    snapshots: bool,
) -> Result<Plan, CaseError> {
    let restore_case = check_case(out, resolved)?;
    let mut kept = Vec::new();
    let mut outputs = None;
    let (mut counts, mut consistent) = (Vec::new(), true);
    for (name, header, per_output) in tables {
        let (name, per_output) = (*name, *per_output);
        let path = out.join(name);
        let header: Vec<&str> = header.iter().map(|s| s.as_str()).collect();
        let rows = CsvAppender::kept_rows(&path, &header, t).map_err(|e| match e.kind() {
            std::io::ErrorKind::NotFound => refused(format!(
                "{} is missing (its rows up to t = {t} would be lost)",
                path.display()
            )),
            _ => refused(e.to_string()),
        })?;
        if rows.times.windows(2).any(|w| w[1] < w[0]) {
            return Err(refused(format!(
                "{}: the times are not in order",
                path.display()
            )));
        }
        let per = per_output.max(1);
        counts.push(format!("{name} {}", rows.times.len() as f64 / per as f64));
        let n = rows.times.len() / per;
        if rows.times.len() % per != 0 || outputs.is_some_and(|o| o != n) {
            consistent = false;
        }
        outputs.get_or_insert(n);
        kept.push((name, rows));
    }
    if !consistent {
        return Err(refused(format!(
            "the tables hold different numbers of outputs up to t = {t} ({}): one was cut or edited",
            counts.join(", ")
        )));
    }
    let outputs = outputs.unwrap_or(0);
    // the output times: the first table's rows (one per output)
    let times: Vec<f64> = kept
        .iter()
        .zip(tables)
        .find(|(_, t)| t.2 == 1)
        .map(|((_, rows), _)| rows.times.clone())
        .unwrap_or_default();
    let mut collections = Vec::new();
    if snapshots {
        for prefix in prefixes {
            collections.push(collection(out, prefix, t, outputs, &times)?);
        }
    }
    Ok(Plan {
        outputs,
        tables: kept,
        collections,
        restore_case,
    })
}

/// `extended` may replace `saved`, the case a checkpoint was written with, on resume: the two
/// resolved files differ only in `saved`'s [`Case::end_keys`], and the set-ups built from
/// them (scheme parameters, fluid particles, walls and bodies, domain, output interval) are
/// the same to the bit. A key such as the towed foil's tank length that follows the end time
/// by default is written out in the resolved file, so it does not change with it.
pub fn check_extension(saved: &dyn Case, extended: &dyn Case) -> Result<(), CaseError> {
    let table = |c: &dyn Case| -> toml::Table {
        toml::from_str(&c.resolved()).expect("a resolved case parses")
    };
    let (before, after) = (table(saved), table(extended));
    let keys: BTreeSet<&String> = before.keys().chain(after.keys()).collect();
    let ends = saved.end_keys();
    let others: Vec<String> = keys
        .into_iter()
        .filter(|k| before.get(*k) != after.get(*k) && !ends.contains(&k.as_str()))
        .map(|k| format!("`{k}`"))
        .collect();
    let allowed = ends
        .iter()
        .map(|k| format!("`{k}`"))
        .collect::<Vec<_>>()
        .join(", ");
    if !others.is_empty() {
        return Err(refused(format!(
            "{} cannot change on resume (allowed: {allowed}, how long the run lasts); start a fresh run",
            others.join(", ")
        )));
    }
    let (a, b) = (saved.setup()?, extended.setup()?);
    let differs = [
        (a.parameters != b.parameters, "scheme parameters"),
        (a.fluid != b.fluid, "fluid particles"),
        (a.domain != b.domain, "domain"),
        (
            a.output_interval.to_bits() != b.output_interval.to_bits(),
            "output interval",
        ),
        (
            format!("{:?}", a.boundary) != format!("{:?}", b.boundary),
            "walls and bodies",
        ),
    ];
    if let Some((_, what)) = differs.iter().find(|(d, _)| *d) {
        return Err(refused(format!(
            "the new {allowed} changes the run's {what}, not only its end time; start a fresh run"
        )));
    }
    Ok(())
}

/// `case.toml` agrees with the checkpoint's copy (true: it is missing and will be restored).
fn check_case(out: &Path, resolved: &str) -> Result<bool, CaseError> {
    let path = out.join("case.toml");
    let text = match std::fs::read_to_string(&path) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(true),
        Err(e) => return Err(refused(format!("reading {}: {e}", path.display()))),
    };
    let on_disk: toml::Table = toml::from_str(&text).map_err(|_| {
        refused(format!(
            "{} is not the case file the checkpoint was written with (it is not valid TOML)",
            path.display()
        ))
    })?;
    let saved: toml::Table = toml::from_str(resolved).expect("a resolved case parses");
    let keys: BTreeSet<&String> = on_disk.keys().chain(saved.keys()).collect();
    let differing: Vec<String> = keys
        .into_iter()
        .filter(|k| on_disk.get(*k) != saved.get(*k))
        .map(|k| format!("`{}`", crate::case::file::shorten(k)))
        .collect();
    if differing.is_empty() {
        return Ok(false);
    }
    Err(refused(format!(
        "{} differs from the case the checkpoint was written with in {} (restore it, or start a fresh run)",
        path.display(),
        differing.join(", ")
    )))
}

/// The ParaView index `<prefix>.pvd` cut back to `outputs` frames at time `t`: read from its
/// file, or rebuilt from the frames `<prefix>_NNNNN.vtu` on disk (at the output `times`) when
/// the file is missing. Every kept frame must exist.
fn collection(
    out: &Path,
    prefix: &str,
    t: f64,
    outputs: usize,
    times: &[f64],
) -> Result<Collection, CaseError> {
    let path: PathBuf = out.join(format!("{prefix}.pvd"));
    let entries: Vec<(f64, String)> = if path.exists() {
        let c = Collection::resume(&path)
            .map_err(|e| refused(format!("{} is not readable: {e}", path.display())))?;
        c.entries()
            .iter()
            .filter(|(time, _)| *time <= t)
            .cloned()
            .collect()
    } else {
        times
            .iter()
            .enumerate()
            .map(|(k, &time)| (time, format!("{prefix}_{k:05}.vtu")))
            .collect()
    };
    if entries.len() != outputs {
        return Err(refused(format!(
            "{} lists {} frames up to t = {t}, the run's tables {outputs} outputs",
            path.display(),
            entries.len()
        )));
    }
    if let Some((_, missing)) = entries.iter().find(|(_, f)| !out.join(f).is_file()) {
        return Err(refused(format!(
            "frame {} of {} is missing",
            out.join(missing).display(),
            path.display()
        )));
    }
    Ok(Collection::with_entries(path, entries))
}
