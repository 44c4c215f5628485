//! `delfin validate <case>`: a case run at several resolutions, measured against its
//! reference, with a table (`summary.csv`, `summary.md`), figures and `validation.json` (a flat
//! object of every measured figure beside its reference value and the inputs that define it).
//! What a study measures, its references and its figures belong to each case ([`Study`]).

use crate::case::error::CaseError;
use crate::case::{Figures, Study};
use crate::driver::{DriverOptions, Finished, Progress, StudyDir};
use crate::numerics::tables::write_text;
use serde_json::{json, Map, Value};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Runs the study of `case` (as [`Study::studied`] sets it up) at the resolutions `nx` (default
/// [`Study::resolutions`]); returns the summary table as Markdown.
pub fn validate(
    case: &dyn Study,
    nx: Option<&[usize]>,
    out: &Path,
    threads: usize,
    progress: &mut (dyn Progress + Send),
) -> Result<String, CaseError> {
    if let Some(report) = case.own_study(nx, out, threads, progress) {
        return report;
    }
    let case = case.studied();
    let resolutions = nx
        .map(<[usize]>::to_vec)
        .unwrap_or_else(|| case.resolutions());
    for &n in &resolutions {
        case.with_resolution(n).validate()?;
    }
    let mut study = StudyDir::open(out, &format!("validate {}", case.name()))?;
    let finest = *resolutions.iter().max().expect("at least one resolution");
    let mut rows: Vec<(usize, Figures, Option<String>)> = Vec::new();
    let mut finals: Vec<(usize, Finished, PathBuf)> = Vec::new();
    for &n in &resolutions {
        let c = case.with_resolution(n);
        let dir = study.member(&format!("nx{n}"))?;
        let options = DriverOptions {
            out: dir.clone(),
            threads,
            snapshots: n == finest,
            checkpoint_every: None,
            stop_at: None,
        };
        let finished = crate::driver::run(c.as_ref(), &options, false, progress)?;
        let figures = c.measure(&finished, &dir)?;
        rows.push((n, figures, finished.failure.clone()));
        finals.push((n, finished, dir));
    }
    let before = study.listing();
    case.figures(&finals, out)?;
    study.record_new(&before)?;
    let md = write_summary(case.as_ref(), &rows, &mut study)?;
    study.finish("completed")?;
    Ok(md)
}

fn write_summary(
    case: &dyn Study,
    rows: &[(usize, Figures, Option<String>)],
    study: &mut StudyDir,
) -> Result<String, CaseError> {
    let names: Vec<String> = rows
        .first()
        .map(|r| r.1.iter().map(|(n, _)| n.clone()).collect())
        .unwrap_or_default();
    let mut md = format!("| nx | {} | status |\n|---|", names.join(" | "));
    for _ in &names {
        md.push_str("---|");
    }
    md.push_str("---|\n");
    let mut csv = format!("nx,{}\n", names.join(","));
    let mut flat = match case.references() {
        Value::Object(m) => m,
        _ => Map::new(),
    };
    for (n, figures, failure) in rows {
        let _ = write!(md, "| {n} |");
        let _ = write!(csv, "{n}");
        for (name, v) in figures {
            let _ = write!(md, " {v:.4e} |");
            let _ = write!(csv, ",{v:e}");
            flat.insert(format!("{name}_nx{n}"), json!(v));
        }
        let status = failure.as_deref().unwrap_or("completed");
        let _ = writeln!(md, " {} |", status.replace('|', "\\|"));
        csv.push('\n');
    }
    // the finest resolution's figures also under their plain names (e.g. `cd_mean`)
    if let Some((n, figures, _)) = rows.iter().max_by_key(|r| r.0) {
        for (name, v) in figures {
            flat.insert(name.clone(), json!(v));
        }
        flat.insert("nx".into(), json!(n));
    }
    flat.insert(
        "resolutions".into(),
        json!(rows.iter().map(|r| r.0).collect::<Vec<_>>()),
    );
    flat.insert("program_version".into(), json!(env!("CARGO_PKG_VERSION")));
    flat.insert("resolved_case".into(), json!(case.resolved()));
    let mut write = |name: &str, text: &str| {
        study.file(name)?;
        write_text(study.path(), name, text)
    };
    write("summary.md", &md)?;
    write("summary.csv", &csv)?;
    write(
        "validation.json",
        &serde_json::to_string_pretty(&Value::Object(flat)).expect("json"),
    )?;
    Ok(md)
}
