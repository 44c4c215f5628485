//! The study of `delfin validate swimmer-fixed`: the tow speed at which the undulating foil's
//! cycle-mean stream-wise force crosses zero (thrust below it, drag above), the speed the foil
//! would swim at (Sun, Colagrossi & Zhang 2018, TAML 8:115, Approach 1; docs/cases.md §7.3). The force at
//! a speed is the mean of `fx` over the second half of the run's complete cycles
//! (`summary.json`'s `settled_mean_fx`, thrust > 0): near the zero the last cycle alone
//! scatters by about ±0.001 ρL³/T², which moves the root by about ±0.01 L/T (docs/swimmer.md).
//! The root is bracketed by `search_low` and `search_high` and found by the Illinois variant of
//! regula falsi (Dowell & Jarratt 1971, BIT 11:168), which keeps a bracket (so a noisy force
//! cannot send it outside the range) and converges superlinearly on a smooth one.

use super::fixed::SwimmerFixed;
use super::summary::finite;
use crate::case::error::CaseError;
use crate::case::Case;
use crate::driver::{DriverOptions, Progress, StudyDir};
use crate::numerics::tables::write_text;
use serde_json::{json, Map, Value};
use std::fmt::Write as _;
use std::path::Path;

/// The force the search is driven by, as `validation.json`'s `force_basis` states it.
pub const FORCE_BASIS: &str = "each run's mean of the cycle-mean F_x over the second half of its \
    complete cycles (settled_mean_fx)";

/// One evaluation of the force at a speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Tow speed U.
    pub speed: f64,
    /// Its cycle-mean stream-wise force (thrust > 0).
    pub force: f64,
}

/// How a search ended.
#[derive(Debug, Clone, PartialEq)]
pub struct Search {
    /// The speed of zero force: the bracket's linear interpolation at the end; `None` when the
    /// range holds no sign change (or a force could not be measured).
    pub zero: Option<f64>,
    /// The final bracket `[a, b]` when there was one.
    pub bracket: Option<(f64, f64)>,
    /// Every evaluation, in order.
    pub samples: Vec<Sample>,
}

/// Finds a zero of `force` in `[low, high]` with at most `runs` evaluations (at least 2),
/// stopping once the bracket is narrower than `tolerance`; the estimate is the linear
/// interpolation of the forces measured at the final bracket's ends. A non-finite force ends
/// the search without a zero.
pub fn zero_force<E>(
    mut force: impl FnMut(f64) -> Result<f64, E>,
    low: f64,
    high: f64,
    tolerance: f64,
    runs: usize,
) -> Result<Search, E> {
    let mut samples = Vec::new();
    let mut eval = |u: f64, samples: &mut Vec<Sample>| -> Result<f64, E> {
        let f = force(u)?;
        samples.push(Sample { speed: u, force: f });
        Ok(f)
    };
    let (mut a, mut b) = (low, high);
    let fa0 = eval(a, &mut samples)?;
    let fb0 = eval(b, &mut samples)?;
    // (fa, fb) choose the next speed and are halved by the Illinois step; (ma, mb) are the
    // forces measured at a and b, from which the final estimate is interpolated
    let (mut fa, mut fb) = (fa0, fb0);
    let (mut ma, mut mb) = (fa0, fb0);
    if !(fa.is_finite() && fb.is_finite()) || fa * fb > 0.0 {
        return Ok(Search {
            zero: None,
            bracket: None,
            samples,
        });
    }
    let interpolate = |a: f64, fa: f64, b: f64, fb: f64| {
        if fa == fb {
            0.5 * (a + b)
        } else {
            b - fb * (b - a) / (fb - fa)
        }
    };
    while samples.len() < runs.max(2) && (b - a).abs() > tolerance && fa != 0.0 && fb != 0.0 {
        let c = interpolate(a, fa, b, fb);
        let fc = eval(c, &mut samples)?;
        if !fc.is_finite() {
            return Ok(Search {
                zero: None,
                bracket: Some((a, b)),
                samples,
            });
        }
        if fc == 0.0 {
            (a, b, ma, mb) = (c, c, fc, fc);
            break;
        }
        if fc * fb < 0.0 {
            (a, fa, ma) = (b, fb, mb);
            (b, fb, mb) = (c, fc, fc);
        } else {
            // Illinois: the end kept again counts half, so that it is not kept for ever
            (b, fb, mb) = (c, fc, fc);
            fa *= 0.5;
        }
    }
    let zero = if ma == 0.0 {
        a
    } else if mb == 0.0 {
        b
    } else {
        interpolate(a, ma, b, mb)
    };
    Ok(Search {
        zero: Some(zero),
        bracket: Some((a.min(b), a.max(b))),
        samples,
    })
}

/// The tow at speed `u`, in a tank long enough for its travel.
pub fn towed_at(case: &SwimmerFixed, u: f64) -> SwimmerFixed {
    let mut c = SwimmerFixed {
        speed: u,
        ..case.clone()
    };
    c.length = Some(c.length().max(c.start + c.travel() + 0.75));
    c
}

/// The speed where the samples' forces change sign, by linear interpolation between the two
/// neighbouring speeds that bracket it; `None` unless the samples, taken in order of speed,
/// change sign exactly once (noise can make them change more often near the zero).
pub fn single_crossing(samples: &[Sample]) -> Option<f64> {
    let mut s: Vec<Sample> = samples
        .iter()
        .copied()
        .filter(|s| s.force.is_finite())
        .collect();
    s.sort_by(|a, b| a.speed.total_cmp(&b.speed));
    let mut changes = s
        .windows(2)
        .filter(|w| (w[0].force > 0.0) != (w[1].force > 0.0));
    let w = changes.next()?;
    if changes.next().is_some() {
        return None;
    }
    let (a, b) = (w[0], w[1]);
    Some(a.speed + a.force / (a.force - b.force) * (b.speed - a.speed))
}

/// Runs the search at each resolution of `nx` (default: the case's) into `out/nxN/U=…`, writes
/// `search.csv` and `validation.json` and returns the report as Markdown.
pub fn study(
    case: &SwimmerFixed,
    nx: Option<&[usize]>,
    out: &Path,
    threads: usize,
    progress: &mut (dyn Progress + Send),
) -> Result<String, CaseError> {
    if case.cycles < 2.0 {
        return Err(crate::ParameterError {
            field: "cycles",
            value: case.cycles.to_string(),
            allowed: "at least 2 periods for `validate swimmer-fixed` (it averages the force \
                      over the second half of each run's complete cycles)",
        }
        .into());
    }
    let resolutions = nx.map(<[usize]>::to_vec).unwrap_or_else(|| vec![case.nx]);
    for &n in &resolutions {
        for u in [case.search_low, case.search_high] {
            towed_at(
                &SwimmerFixed {
                    nx: n,
                    ..case.clone()
                },
                u,
            )
            .validate()?;
        }
    }
    let mut study = StudyDir::open(out, "validate swimmer-fixed")?;
    let mut md = String::from(
        "| nx | U | F_x, second half's cycle mean (searched) | F_x, last cycle | c_x, last cycle |\n\
         |---:|---:|---:|---:|---:|\n",
    );
    let mut csv = String::from("nx,speed,mean_fx,mean_cx,dir,settled_mean_fx\n");
    let (mut zero_settled, mut zero_last) = (None, None);
    let mut flat: Map<String, Value> = crate::numerics::references::of("swimmer-fixed");
    let mut runs_json = Vec::new();
    let mut finest = None;
    for &n in &resolutions {
        let at_n = SwimmerFixed {
            nx: n,
            ..case.clone()
        };
        let (mut settled, mut last) = (Vec::new(), Vec::new());
        let mut force = |u: f64| -> Result<f64, CaseError> {
            let c = towed_at(&at_n, u);
            let dir = study.member(&format!("nx{n}/U={u:.6}"))?;
            let options = DriverOptions {
                out: dir.clone(),
                threads,
                snapshots: false,
                checkpoint_every: None,
                stop_at: None,
            };
            let finished = crate::driver::run(&c, &options, false, progress)?;
            let s = read_summary(&dir)?;
            let get = |k: &str| s.get(k).and_then(Value::as_f64).unwrap_or(f64::NAN);
            let (fx, cx, fs) = if finished.failure.is_some() {
                (f64::NAN, f64::NAN, f64::NAN)
            } else {
                (get("mean_fx"), get("mean_cx"), get("settled_mean_fx"))
            };
            settled.push(Sample {
                speed: u,
                force: fs,
            });
            last.push(Sample {
                speed: u,
                force: fx,
            });
            let _ = writeln!(md, "| {n} | {u:.5} | {fs:.5e} | {fx:.5e} | {cx:.4} |");
            let _ = writeln!(csv, "{n},{u:e},{fx:e},{cx:e},{},{fs:e}", dir.display());
            runs_json.push(json!({
                "nx": n, "speed": u, "mean_fx": finite(fx), "mean_cx": finite(cx),
                "settled_mean_fx": finite(fs),
                "length": c.length(), "status": finished.failure.clone().unwrap_or_else(|| "completed".into()),
            }));
            Ok(fs)
        };
        let search = zero_force(
            &mut force,
            case.search_low,
            case.search_high,
            case.search_tolerance,
            case.search_runs,
        )?;
        zero_settled = single_crossing(&settled);
        zero_last = single_crossing(&last);
        flat.insert(format!("zero_force_speed_nx{n}"), json!(search.zero));
        flat.insert(
            format!("zero_force_speed_settled_nx{n}"),
            json!(zero_settled),
        );
        flat.insert(
            format!("zero_force_speed_last_cycle_nx{n}"),
            json!(zero_last),
        );
        if let Some((a, b)) = search.bracket {
            flat.insert(format!("bracket_nx{n}"), json!([a, b]));
        }
        finest = Some((n, search));
    }
    let (n, search) = finest.expect("at least one resolution");
    flat.insert("zero_force_speed".into(), json!(search.zero));
    flat.insert("zero_force_speed_settled".into(), json!(zero_settled));
    flat.insert("zero_force_speed_last_cycle".into(), json!(zero_last));
    flat.insert("force_basis".into(), json!(FORCE_BASIS));
    flat.insert(
        "zero_force_speed_over_phase_speed".into(),
        json!(search.zero.map(|z| z * case.period / case.lambda)),
    );
    flat.insert("nx".into(), json!(n));
    flat.insert("resolutions".into(), json!(resolutions));
    flat.insert("runs".into(), json!(runs_json));
    flat.insert("program_version".into(), json!(env!("CARGO_PKG_VERSION")));
    flat.insert("resolved_case".into(), json!(case.resolved()));
    let _ = writeln!(
        md,
        "\nzero-force speed (nx = {n}): {}",
        match search.zero {
            Some(z) => format!("{z:.5} L/T = {:.4} c_p", z * case.period / case.lambda),
            None => format!(
                "none: no sign change of the force between U = {} and {}",
                case.search_low, case.search_high
            ),
        }
    );
    for (what, zero) in [
        ("second-half mean forces", zero_settled),
        ("last-cycle forces", zero_last),
    ] {
        let _ = writeln!(
            md,
            "interpolated zero of the runs' {what} (nx = {n}): {}",
            match zero {
                Some(z) => format!("{z:.5} L/T = {:.4} c_p", z * case.period / case.lambda),
                None => "none: they do not change sign exactly once".into(),
            }
        );
    }
    let mut write = |name: &str, text: &str| {
        study.file(name)?;
        write_text(out, name, text)
    };
    write("search.md", &md)?;
    write("search.csv", &csv)?;
    write(
        "validation.json",
        &serde_json::to_string_pretty(&Value::Object(flat)).expect("json"),
    )?;
    study.finish("completed")?;
    Ok(md)
}

fn read_summary(dir: &Path) -> Result<Map<String, Value>, CaseError> {
    let path = dir.join("summary.json");
    let text = std::fs::read_to_string(&path).map_err(CaseError::io(&path))?;
    Ok(serde_json::from_str(&text).unwrap_or_default())
}

#[cfg(test)]
#[path = "search_tests.rs"]
mod tests;
