//! The sweep's table and figures: what each run's `run.json` and `summary.json` report, as
//! `sweep.md`, `sweep.csv`, `sweep.json` and one figure per numeric varied key and quantity,
//! each recorded in the sweep's study directory before it is written.

use super::Vary;
use crate::case::error::CaseError;
use crate::driver::StudyDir;
use crate::numerics::plots::plot;
use crate::numerics::tables::write_text;
use delfin_plot::{Chart, LineStyle, Series};
use serde_json::{json, Map, Value};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// One finished (or failed) run of a sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepRun {
    /// Its combination.
    pub combo: Vec<(String, String)>,
    /// Its directory.
    pub dir: PathBuf,
    /// What its process exited with (`None`: killed by a signal).
    pub exit_code: Option<i32>,
}

/// A run's reported figures: `status`, `t_end`, `wall_seconds` from `run.json`, then every
/// scalar of `summary.json` (numbers, booleans as 0/1, null; arrays and strings left out).
/// The status is `failed` where the run's process did not exit with 0 (`exit_code`) while
/// its record says it completed, or is still running, or is missing: a process that aborted
/// after writing its record.
pub fn figures_of(dir: &Path, exit_code: Option<i32>) -> Map<String, Value> {
    let read = |name: &str| -> Option<Value> {
        let text = std::fs::read_to_string(dir.join(name)).ok()?;
        serde_json::from_str(&text).ok()
    };
    let mut out = Map::new();
    let record = read("run.json").unwrap_or(Value::Null);
    let mut status = record.get("status").cloned().unwrap_or(json!("missing"));
    let claims = ["completed", "running", "missing"];
    if exit_code != Some(0) && status.as_str().is_some_and(|s| claims.contains(&s)) {
        status = json!("failed");
    }
    out.insert("status".into(), status);
    for key in ["t_end", "wall_seconds"] {
        out.insert(key.into(), record.get(key).cloned().unwrap_or(Value::Null));
    }
    if let Some(Value::Object(summary)) = read("summary.json") {
        for (k, v) in summary {
            match v {
                Value::Number(_) | Value::Null => {
                    out.insert(k, v);
                }
                Value::Bool(b) => {
                    out.insert(k, json!(u8::from(b)));
                }
                _ => {}
            }
        }
    }
    out
}

/// Writes the sweep's table and figures into its study directory and returns the table as
/// Markdown. `quantities` are the figures drawn against each numeric varied key (those the
/// runs report; empty: every numeric one).
pub fn write_sweep(
    case: &str,
    varies: &[Vary],
    runs: &[SweepRun],
    quantities: &[&str],
    study: &mut StudyDir,
) -> Result<String, CaseError> {
    let rows: Vec<Map<String, Value>> = runs
        .iter()
        .map(|r| figures_of(&r.dir, r.exit_code))
        .collect();
    let columns = columns(varies, &rows);
    let keys: Vec<&str> = varies.iter().map(|v| v.key.as_str()).collect();
    let mut md = format!(
        "# Sweep of `{case}`\n\n| {} | {} |\n|{}\n",
        keys.join(" | "),
        columns.join(" | "),
        "---|".repeat(keys.len() + columns.len())
    );
    let mut csv = format!("{},{}\n", keys.join(","), columns.join(","));
    let mut json_rows = Vec::new();
    for (run, row) in runs.iter().zip(&rows) {
        let values: Vec<&str> = run.combo.iter().map(|(_, v)| v.as_str()).collect();
        let cells: Vec<String> = columns.iter().map(|c| cell(row.get(c))).collect();
        let _ = writeln!(md, "| {} | {} |", values.join(" | "), cells.join(" | "));
        let _ = writeln!(csv, "{},{}", values.join(","), cells.join(","));
        let values: Map<String, Value> = run
            .combo
            .iter()
            .map(|(k, v)| (k.clone(), json!(v)))
            .collect();
        json_rows.push(json!({
            "values": values,
            "dir": run.dir.display().to_string(),
            "exit_code": run.exit_code,
            "figures": row,
        }));
    }
    let mut write = |name: &str, text: &str| {
        study.file(name)?;
        write_text(study.path(), name, text)
    };
    write("sweep.md", &md)?;
    write("sweep.csv", &csv)?;
    let record = json!({
        "program_version": env!("CARGO_PKG_VERSION"),
        "case": case,
        "vary": varies.iter().map(|v| json!({"key": v.key, "values": v.values})).collect::<Vec<_>>(),
        "runs": json_rows,
    });
    write(
        "sweep.json",
        &serde_json::to_string_pretty(&record).expect("json"),
    )?;
    draw(varies, runs, &rows, quantities, &columns, &mut |name| {
        study.file(name)
    })?;
    Ok(md)
}

fn cell(v: Option<&Value>) -> String {
    match v {
        Some(Value::Number(n)) => match n.as_f64() {
            Some(x) => significant(x),
            None => n.to_string(),
        },
        Some(Value::String(s)) => s.clone(),
        Some(Value::Null) | None => String::new(),
        Some(other) => other.to_string(),
    }
}

/// `x` with six significant digits, without trailing zeros; in exponent form outside
/// 1e-3 ≤ |x| < 1e6.
fn significant(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let magnitude = x.abs().log10().floor() as i32;
    if !(-3..6).contains(&magnitude) {
        return format!("{x:.5e}");
    }
    let text = format!("{x:.*}", (5 - magnitude).max(0) as usize);
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        text
    }
}

/// One figure per numeric varied key and quantity: the quantity against the key, one line per
/// combination of the other keys' values.
fn draw(
    varies: &[Vary],
    runs: &[SweepRun],
    rows: &[Map<String, Value>],
    quantities: &[&str],
    columns: &[String],
    file: &mut dyn FnMut(&str) -> Result<PathBuf, CaseError>,
) -> Result<Vec<PathBuf>, CaseError> {
    let mut drawn = Vec::new();
    let numeric_columns: Vec<&str> = columns
        .iter()
        .filter(|c| rows.iter().any(|r| r.get(*c).is_some_and(Value::is_number)))
        .map(String::as_str)
        .filter(|c| !["t_end", "wall_seconds"].contains(c))
        .collect();
    let wanted: Vec<&str> = if quantities.is_empty() {
        numeric_columns.clone()
    } else {
        quantities
            .iter()
            .copied()
            .filter(|q| numeric_columns.contains(q))
            .collect()
    };
    for (k, v) in varies.iter().enumerate() {
        let xs: Option<Vec<f64>> = v.values.iter().map(|s| s.parse::<f64>().ok()).collect();
        if xs.is_none() || v.values.len() < 2 {
            continue;
        }
        for q in &wanted {
            // the spread of a speed's plateau, where the run reports one
            let spread = SPEEDS.contains(q).then_some(SPREAD);
            let mut lines: Vec<(String, Vec<Point>)> = Vec::new();
            for (run, row) in runs.iter().zip(rows) {
                let others: Vec<String> = run
                    .combo
                    .iter()
                    .enumerate()
                    .filter(|(j, _)| *j != k)
                    .map(|(_, (key, value))| format!("{key} = {value}"))
                    .collect();
                let name = others.join(", ");
                let x: f64 = run.combo[k].1.parse().unwrap_or(f64::NAN);
                let y = row.get(*q).and_then(Value::as_f64).unwrap_or(f64::NAN);
                let e = spread
                    .and_then(|s| row.get(s))
                    .and_then(Value::as_f64)
                    .unwrap_or(f64::NAN);
                match lines.iter_mut().find(|(n, _)| *n == name) {
                    Some((_, pts)) => pts.push((x, y, e)),
                    None => lines.push((name, vec![(x, y, e)])),
                }
            }
            let bars = lines.iter().any(|(_, p)| p.iter().any(|p| p.2 > 0.0));
            let series: Vec<Series> = lines
                .into_iter()
                .map(|(name, mut pts)| {
                    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
                    let errors = pts.iter().map(|p| p.2).collect();
                    let pts = pts.iter().map(|p| (p.0, p.1)).collect();
                    Series::new(name, pts, LineStyle::SolidMarkers).with_errors(errors)
                })
                .collect();
            let chart = Chart {
                title: format!(
                    "{} against {}{}",
                    label(q),
                    label(&v.key),
                    if bars {
                        " (bars: ± s.d. of the plateau's cycle means)"
                    } else {
                        ""
                    }
                ),
                x_label: label(&v.key),
                y_label: label(q),
                log_y: false,
            };
            let path = file(&format!("sweep_{q}_vs_{}.png", v.key))?;
            plot(&path, &chart, &series)?;
            drawn.push(path);
        }
    }
    Ok(drawn)
}

/// A figure's point: the key's value, the quantity's, and its error bar's half-length.
type Point = (f64, f64, f64);

/// The speeds whose figures carry the spread of their plateau as error bars.
const SPEEDS: [&str; 3] = ["swimming_speed", "terminal_velocity", "plateau_speed"];
/// The summary's spread of the plateau: the standard deviation of its cycle-mean speeds.
const SPREAD: &str = "plateau_speed_sd";

/// How a figure names a summary's quantity or a case's key: in words, with its symbol and
/// unit where it has them (lengths in body lengths L, times in periods T); other names as
/// they are.
fn label(name: &str) -> String {
    match name {
        "swimming_speed" => "swimming speed U (L/T)",
        "terminal_velocity" => "terminal speed U∞ (L/T)",
        "plateau_speed" => "plateau speed (L/T)",
        "terminal_velocity_over_phase_speed" => "terminal speed over body-wave speed U∞/c_p",
        "phase_speed" => "body-wave speed c_p (L/T)",
        "strouhal" => "Strouhal number St = 2 h_max f / U",
        "slip_ratio" => "slip ratio U / c_p",
        "mean_power" => "mean power P̄",
        "cost_of_transport" => "cost of transport P̄ / (M U)",
        "mean_cx" => "stream-wise force coefficient c_x",
        "mean_fx" => "stream-wise force F_x",
        "settled_mean_fx" => "settled stream-wise force F_x",
        "mean_thrust" => "mean thrust",
        "mean_drag" => "mean drag",
        "re" => "Reynolds number Re",
        "h_max" => "tail amplitude h_max (L)",
        "lambda" => "body wavelength λ (L)",
        "speed" => "tow speed U (L/T)",
        "nx" => "resolution nx",
        other => other,
    }
    .to_string()
}

/// The columns of a sweep's table: every figure any run reports, status first, without the
/// varied keys (a summary's echo of a varied parameter, the towed swimmer's `speed`, is the
/// key's own column).
fn columns(varies: &[Vary], rows: &[Map<String, Value>]) -> Vec<String> {
    let mut columns: Vec<String> = Vec::new();
    for row in rows {
        for k in row.keys() {
            if !columns.contains(k) {
                columns.push(k.clone());
            }
        }
    }
    columns.retain(|c| !varies.iter().any(|v| v.key == *c));
    columns.sort_by_key(|c| c != "status");
    columns
}

/// Draws a finished sweep's figures again into `out` from its record `dir/sweep.json` (its
/// varied keys, and each run's values and figures), as the sweep drew them; `quantities` as
/// for [`write_sweep`]. Returns the figures drawn.
pub fn redraw(dir: &Path, out: &Path, quantities: &[&str]) -> Result<Vec<PathBuf>, CaseError> {
    let (path, record) = read_record(dir)?;
    let bad = |why: &str| CaseError::Refused(format!("{}: {why}", path.display()));
    let varies: Vec<Vary> = record["vary"]
        .as_array()
        .ok_or_else(|| bad("no `vary` list"))?
        .iter()
        .map(|v| {
            let values = v["values"].as_array()?.iter();
            Some(Vary {
                key: v["key"].as_str()?.to_string(),
                values: values
                    .map(|x| x.as_str().map(String::from))
                    .collect::<Option<_>>()?,
            })
        })
        .collect::<Option<_>>()
        .ok_or_else(|| bad("a `vary` entry without its key and values"))?;
    let mut runs = Vec::new();
    let mut rows = Vec::new();
    for run in record["runs"]
        .as_array()
        .ok_or_else(|| bad("no `runs` list"))?
    {
        let combo = varies
            .iter()
            .map(|v| {
                let value = run["values"][&v.key].as_str()?;
                Some((v.key.clone(), value.to_string()))
            })
            .collect::<Option<Vec<_>>>()
            .ok_or_else(|| bad("a run without a value of every varied key"))?;
        runs.push(SweepRun {
            combo,
            dir: PathBuf::from(run["dir"].as_str().unwrap_or("")),
            exit_code: run["exit_code"].as_i64().map(|c| c as i32),
        });
        rows.push(run["figures"].as_object().cloned().unwrap_or_default());
    }
    let columns = columns(&varies, &rows);
    draw(&varies, &runs, &rows, quantities, &columns, &mut |name| {
        Ok(out.join(name))
    })
}

/// The case a finished sweep in `dir` ran, as its `sweep.json` names it.
pub fn recorded_case(dir: &Path) -> Result<String, CaseError> {
    let (path, record) = read_record(dir)?;
    record["case"]
        .as_str()
        .map(String::from)
        .ok_or_else(|| CaseError::Refused(format!("{}: no `case` named", path.display())))
}

/// `dir/sweep.json`, read.
fn read_record(dir: &Path) -> Result<(PathBuf, Value), CaseError> {
    let path = dir.join("sweep.json");
    let text = std::fs::read_to_string(&path).map_err(CaseError::io(&path))?;
    let record = serde_json::from_str(&text)
        .map_err(|e| CaseError::Refused(format!("{}: {e}", path.display())))?;
    Ok((path, record))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_run_whose_process_failed_is_listed_as_failed_whatever_its_record_says() {
        let dir = tempfile::tempdir().unwrap();
        let member = dir.path().join("a=1");
        std::fs::create_dir_all(&member).unwrap();
        // run.json said "completed" before the process aborted
        std::fs::write(member.join("run.json"), r#"{"status": "completed"}"#).unwrap();
        let runs = [SweepRun {
            combo: vec![("a".into(), "1".into())],
            dir: member,
            exit_code: Some(134),
        }];
        let vary = super::super::parse_vary("a=1").unwrap();
        let mut study = StudyDir::open(dir.path(), "sweep x").unwrap();
        let md = write_sweep("x", &[vary], &runs, &[], &mut study).unwrap();
        let text = std::fs::read_to_string(dir.path().join("sweep.json")).unwrap();
        let record: Value = serde_json::from_str(&text).unwrap();
        assert_eq!(record["runs"][0]["figures"]["status"], "failed", "{record}");
        assert!(!md.contains("completed"), "{md}");
    }

    #[test]
    fn numbers_are_written_with_six_significant_digits() {
        assert_eq!(significant(1.04), "1.04");
        assert_eq!(significant(0.123456789), "0.123457");
        assert_eq!(significant(-2.5e-5), "-2.50000e-5");
        assert_eq!(significant(6.0), "6");
        assert_eq!(significant(123456.7), "123457");
        assert_eq!(significant(0.0), "0");
    }
}
