//! `delfin sweep CASE --vary KEY=V1,V2,…`: a case run over the Cartesian product of parameter
//! values, one run directory per combination, and the table and figures of what each run's
//! `summary.json` (or `run.json`) reports against each varied parameter. The runs themselves
//! are the driver's, started by the command line as separate processes; this module plans the
//! combinations, names their directories and writes the sweep's table (`sweep.csv`,
//! `sweep.md`, and `sweep.json` with each run's `values`, `dir`, `exit_code` and `figures`)
//! and figures (`sweep_<quantity>_vs_<key>.png`).

use crate::case::error::CaseError;
use crate::numerics::plots::plot;
use crate::numerics::tables::write_text;
use delfin_plot::{Chart, LineStyle, Series};
use serde_json::{json, Map, Value};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// One `--vary KEY=V1,V2,…`: a parameter and its values, in the order given.
#[derive(Debug, Clone, PartialEq)]
pub struct Vary {
    /// The parameter.
    pub key: String,
    /// Its values, as written.
    pub values: Vec<String>,
}

/// The most runs one sweep may plan.
pub const MAX_RUNS: usize = 10_000;

/// Reads `KEY=V1,V2,…`; the error names the malformed part.
pub fn parse_vary(spec: &str) -> Result<Vary, String> {
    let (key, values) = spec.split_once('=').ok_or_else(|| {
        format!("--vary `{spec}`: expected KEY=V1,V2,… (e.g. --vary lambda=0.8,1.04,1.3)")
    })?;
    let key = key.trim();
    let bare = |c: char| c.is_ascii_alphanumeric() || c == '_' || c == '-';
    if key.is_empty() || !key.chars().all(bare) {
        return Err(format!(
            "--vary `{spec}`: the key must be a parameter name (letters, digits, _ and -)"
        ));
    }
    let values: Vec<String> = values.split(',').map(|v| v.trim().to_string()).collect();
    if values.iter().any(String::is_empty) {
        return Err(format!(
            "--vary `{spec}`: an empty value (allowed: a comma-separated list of values)"
        ));
    }
    let mut seen = std::collections::BTreeSet::new();
    for v in &values {
        if !seen.insert(v) {
            return Err(format!("--vary `{spec}`: the value `{v}` is given twice"));
        }
    }
    Ok(Vary {
        key: key.to_string(),
        values,
    })
}

/// Checks a sweep's `--vary` list against itself and the `--set` keys: each key once, none
/// also set, at most [`MAX_RUNS`] combinations.
pub fn check_plan(varies: &[Vary], set_keys: &[String]) -> Result<(), String> {
    if varies.is_empty() {
        return Err("sweep: give at least one --vary KEY=V1,V2,…".into());
    }
    for (k, v) in varies.iter().enumerate() {
        if varies[..k].iter().any(|w| w.key == v.key) {
            return Err(format!(
                "--vary {}: the key is varied twice (allowed: each key once)",
                v.key
            ));
        }
        if set_keys.contains(&v.key) {
            return Err(format!(
                "--vary {}: the key is also given to --set (allowed: one of the two)",
                v.key
            ));
        }
    }
    let runs = varies
        .iter()
        .try_fold(1usize, |n, v| n.checked_mul(v.values.len()));
    match runs {
        Some(n) if n <= MAX_RUNS => Ok(()),
        _ => Err(format!(
            "sweep: more than {MAX_RUNS} combinations (allowed: at most {MAX_RUNS} runs)"
        )),
    }
}

/// Every combination of the varied values, the first key varying slowest; each is a list of
/// `(key, value)` in the order of `varies`.
pub fn combinations(varies: &[Vary]) -> Vec<Vec<(String, String)>> {
    let mut combos: Vec<Vec<(String, String)>> = vec![Vec::new()];
    for v in varies {
        combos = combos
            .into_iter()
            .flat_map(|c| {
                v.values.iter().map(move |value| {
                    let mut next = c.clone();
                    next.push((v.key.clone(), value.clone()));
                    next
                })
            })
            .collect();
    }
    combos
}

/// The `--set` arguments of a combination.
pub fn sets(combo: &[(String, String)]) -> Vec<String> {
    combo.iter().map(|(k, v)| format!("{k}={v}")).collect()
}

/// The run directory's name of a combination: `key=value` joined by `_`, characters other
/// than letters, digits, `.`, `-`, `+`, `=` and `_` written as `~`.
pub fn run_name(combo: &[(String, String)]) -> String {
    let clean = |s: &str| -> String {
        s.chars()
            .map(|c| {
                if c.is_ascii_alphanumeric() || "._-+=".contains(c) {
                    c
                } else {
                    '~'
                }
            })
            .collect()
    };
    combo
        .iter()
        .map(|(k, v)| format!("{}={}", clean(k), clean(v)))
        .collect::<Vec<_>>()
        .join("_")
}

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
pub fn figures_of(dir: &Path) -> Map<String, Value> {
    let read = |name: &str| -> Option<Value> {
        let text = std::fs::read_to_string(dir.join(name)).ok()?;
        serde_json::from_str(&text).ok()
    };
    let mut out = Map::new();
    let record = read("run.json").unwrap_or(Value::Null);
    out.insert(
        "status".into(),
        record.get("status").cloned().unwrap_or(json!("missing")),
    );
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

/// Writes the sweep's table and figures into `out` and returns the table as Markdown.
/// `quantities` are the figures drawn against each numeric varied key (those the runs
/// report; empty: every numeric one).
pub fn write_sweep(
    case: &str,
    varies: &[Vary],
    runs: &[SweepRun],
    quantities: &[&str],
    out: &Path,
) -> Result<String, CaseError> {
    let rows: Vec<Map<String, Value>> = runs.iter().map(|r| figures_of(&r.dir)).collect();
    let mut columns: Vec<String> = Vec::new();
    for row in &rows {
        for k in row.keys() {
            if !columns.contains(k) {
                columns.push(k.clone());
            }
        }
    }
    let keys: Vec<&str> = varies.iter().map(|v| v.key.as_str()).collect();
    // a summary's echo of a varied parameter (the towed swimmer's `speed`) is its own column
    columns.retain(|c| !keys.contains(&c.as_str()));
    // status first, then the figures in the order the runs report them
    columns.sort_by_key(|c| c != "status");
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
    let write = |name: &str, text: &str| write_text(out, name, text);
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
    draw(varies, runs, &rows, quantities, &columns, out)?;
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
    out: &Path,
) -> Result<(), CaseError> {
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
            let mut lines: Vec<(String, Vec<(f64, f64)>)> = Vec::new();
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
                match lines.iter_mut().find(|(n, _)| *n == name) {
                    Some((_, pts)) => pts.push((x, y)),
                    None => lines.push((name, vec![(x, y)])),
                }
            }
            let series: Vec<Series> = lines
                .into_iter()
                .map(|(name, mut pts)| {
                    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
                    Series::new(name, pts, LineStyle::SolidMarkers)
                })
                .collect();
            let chart = Chart {
                title: format!("{q} against {}", v.key),
                x_label: v.key.clone(),
                y_label: (*q).to_string(),
                log_y: false,
            };
            plot(
                &out.join(format!("sweep_{q}_vs_{}.png", v.key)),
                &chart,
                &series,
            )?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn vary_specs_parse_and_malformed_ones_are_named() {
        let v = parse_vary("lambda=0.8, 1.04,1.3").unwrap();
        assert_eq!(v.key, "lambda");
        assert_eq!(v.values, ["0.8", "1.04", "1.3"]);
        assert!(parse_vary("lambda").unwrap_err().contains("KEY=V1,V2"));
        assert!(parse_vary("=1,2").unwrap_err().contains("key"));
        assert!(parse_vary("a=1,,2").unwrap_err().contains("empty"));
        assert!(parse_vary("a=1,1").unwrap_err().contains("twice"));
    }

    #[test]
    fn plans_are_checked() {
        let a = parse_vary("a=1,2").unwrap();
        let b = parse_vary("b=x,y,z").unwrap();
        assert!(check_plan(&[a.clone(), b.clone()], &[]).is_ok());
        assert!(check_plan(&[], &[]).is_err());
        assert!(check_plan(&[a.clone(), a.clone()], &[])
            .unwrap_err()
            .contains("twice"));
        assert!(check_plan(std::slice::from_ref(&a), &["a".into()])
            .unwrap_err()
            .contains("--set"));
        let many = Vary {
            key: "c".into(),
            values: (0..101).map(|k| k.to_string()).collect(),
        };
        let d = Vary {
            key: "d".into(),
            ..many.clone()
        };
        assert!(check_plan(&[many, d], &[]).unwrap_err().contains("10000"));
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

    #[test]
    fn combinations_are_the_product_with_the_first_key_slowest() {
        let a = parse_vary("a=1,2").unwrap();
        let b = parse_vary("b=x,y,z").unwrap();
        let c = combinations(&[a, b]);
        assert_eq!(c.len(), 6);
        assert_eq!(sets(&c[0]), ["a=1", "b=x"]);
        assert_eq!(sets(&c[2]), ["a=1", "b=z"]);
        assert_eq!(sets(&c[3]), ["a=2", "b=x"]);
        assert_eq!(run_name(&c[4]), "a=2_b=y");
        assert_eq!(
            run_name(&[("s".into(), "a/b c".into())]),
            "s=a~b~c",
            "no path separators in a run's name"
        );
    }
}
