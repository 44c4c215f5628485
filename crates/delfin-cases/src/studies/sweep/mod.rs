//! `delfin sweep CASE --vary KEY=V1,V2,…`: a case run over the Cartesian product of parameter
//! values, one run directory per combination, and the table and figures of what each run's
//! `summary.json` (or `run.json`) reports against each varied parameter. The runs themselves
//! are the driver's, started by the command line as separate processes; this module plans the
//! combinations, names their directories and writes the sweep's table (`sweep.csv`,
//! `sweep.md`, and `sweep.json` with each run's `values`, `dir`, `exit_code` and `figures`)
//! and figures (`sweep_<quantity>_vs_<key>.png`).

mod table;

pub use table::{figures_of, recorded_case, redraw, write_sweep, SweepRun};

use crate::case::guard::{check_concurrent, check_size, Limits};
use crate::case::Case;
use std::collections::BTreeMap;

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

/// The longest name a directory may have (bytes, as most file systems take).
pub const MAX_NAME: usize = 255;

/// One run of a planned sweep.
pub struct Planned {
    /// Its combination.
    pub combo: Vec<(String, String)>,
    /// Its directory's name ([`run_name`]).
    pub name: String,
    /// Its case, resolved and checked.
    pub case: Box<dyn Case>,
}

/// What resolves a list of `--set`s into a checked case (the command line's reading of a
/// preset or case file), or says why not.
pub type Resolve<'a> = dyn Fn(&[String]) -> Result<Box<dyn Case>, String> + 'a;

/// Plans `delfin sweep`, checking everything before anything runs: the `--vary` specs against
/// themselves and the `--set`s (`fixed`), and every combination — its parameters (`resolve`),
/// its directory's name (at most [`MAX_NAME`] bytes, and no other combination's), its memory
/// and the steps and outputs its run would take ([`crate::driver::check_start`]) — and `jobs`
/// of the largest runs at once against the machine's memory
/// ([`crate::case::guard::check_concurrent`]). The error names the run it is about.
pub fn plan(
    specs: &[String],
    fixed: &[String],
    jobs: usize,
    limits: Limits,
    resolve: &Resolve,
) -> Result<(Vec<Vary>, Vec<Planned>), String> {
    let varies: Vec<Vary> = specs
        .iter()
        .map(|s| parse_vary(s))
        .collect::<Result<_, _>>()?;
    let set_keys: Vec<String> = fixed
        .iter()
        .filter_map(|s| s.split_once('=').map(|(k, _)| k.trim().to_string()))
        .collect();
    check_plan(&varies, &set_keys)?;
    let mut planned = Vec::new();
    let mut names: BTreeMap<String, String> = BTreeMap::new();
    for combo in combinations(&varies) {
        let name = run_name(&combo);
        let short = crate::case::file::shorten(&name);
        if name.len() > MAX_NAME {
            return Err(format!(
                "the run {short} would need a directory name of {} bytes, more than {MAX_NAME}: give shorter values to --vary",
                name.len()
            ));
        }
        let given = sets(&combo).join(" ");
        if let Some(other) = names.insert(name.clone(), given.clone()) {
            return Err(format!(
                "the runs `{}` and `{}` would share the directory {short}: give values that differ in letters, digits or ._-+=",
                crate::case::file::shorten(&other),
                crate::case::file::shorten(&given)
            ));
        }
        let mut all = fixed.to_vec();
        all.extend(sets(&combo));
        let within = |e: String| format!("{e} (in the run {short})");
        let case = resolve(&all).map_err(within)?;
        check_size(case.as_ref(), limits).map_err(|e| within(e.to_string()))?;
        planned.push(Planned { combo, name, case });
    }
    let sizes: Vec<f64> = planned
        .iter()
        .map(|p| p.case.footprint().particles)
        .collect();
    check_concurrent(&sizes, jobs, limits).map_err(|e| e.to_string())?;
    for p in &planned {
        crate::driver::check_start(p.case.as_ref(), limits)
            .map_err(|e| format!("{e} (in the run {})", crate::case::file::shorten(&p.name)))?;
    }
    Ok((varies, planned))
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
