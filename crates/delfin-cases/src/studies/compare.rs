//! The 2020 report's Taylor–Green comparison (docs/cases.md §9.4): several schemes' runs of one
//! case (a sweep over `scheme`, run by the command line) read back and drawn as the figure set — `decay.png` (log scale, with the exact curve), `l1.png`, `linf.png`,
//! `p_l1.png`, `runtime.png` — and `summary.csv` / `summary.md`.

use crate::case::error::CaseError;
use crate::cases::taylor_green::{Metrics, TaylorGreen};
use crate::driver::StudyDir;
use crate::studies::taylor_green_runs::RunSummary;
use delfin_plot::{bar_chart, line_chart, Chart, LineStyle, Series};
use std::fmt::Write as _;
use std::path::Path;

/// Per-scheme summary of a comparison.
#[derive(Debug, Clone)]
pub struct SchemeSummary {
    /// The run.
    pub run: RunSummary,
    /// Final (last output) metrics.
    pub last: Metrics,
    /// Maximum over time of each error.
    pub max: Metrics,
}

impl SchemeSummary {
    /// The summary of one scheme's finished run in `dir` (a member of the comparison).
    pub fn read(dir: &Path) -> Result<SchemeSummary, CaseError> {
        let run = RunSummary::read(dir)?;
        let last = run.metrics.last().copied().unwrap_or_default();
        let mut max = Metrics::default();
        for m in &run.metrics {
            max.l1 = max.l1.max(m.l1);
            max.linf = max.linf.max(m.linf);
            max.p_l1 = max.p_l1.max(m.p_l1);
            max.p_l1_global = max.p_l1_global.max(m.p_l1_global);
            max.t = max.t.max(m.t);
        }
        Ok(SchemeSummary { run, last, max })
    }
}

/// Writes the comparison's figures and summaries of `results` (the schemes' runs of `case`,
/// in their order) into `study`.
pub fn write_comparison(
    case: &TaylorGreen,
    results: &[SchemeSummary],
    study: &mut StudyDir,
) -> Result<(), CaseError> {
    let before = study.listing();
    let out = study.path().to_path_buf();
    write_figures(case, results, &out)?;
    write_summaries(case, results, &out)?;
    study.record_new(&before)
}

fn series(results: &[SchemeSummary], pick: impl Fn(&Metrics) -> f64) -> Vec<Series> {
    results
        .iter()
        .map(|r| Series {
            name: r.run.scheme.clone(),
            points: r.run.metrics.iter().map(|m| (m.t, pick(m))).collect(),
            style: LineStyle::Solid,
            errors: Vec::new(),
        })
        .collect()
}

fn title(case: &TaylorGreen, what: &str) -> String {
    format!(
        "Taylor–Green vortex, {what} | nx = {} | perturb = {} | Re = {}",
        case.nx, case.perturb, case.re
    )
}

fn plot_error(path: &Path, e: delfin_plot::PlotError) -> CaseError {
    CaseError::Plot {
        path: path.to_path_buf(),
        message: e.to_string(),
    }
}

fn write_figures(
    case: &TaylorGreen,
    results: &[SchemeSummary],
    out: &Path,
) -> Result<(), CaseError> {
    let mut decay = series(results, |m| m.decay);
    if let Some(first) = results.first() {
        decay.push(Series {
            name: "exact".into(),
            points: first
                .run
                .metrics
                .iter()
                .map(|m| (m.t, m.decay_exact))
                .collect(),
            style: LineStyle::Dashed,
            errors: Vec::new(),
        });
    }
    // Errors span three decades between schemes, so they are drawn on log axes (the first
    // output, where every error is zero, is left out by the log axis).
    let figures: [(&str, &str, &str, Vec<Series>, bool); 4] = [
        ("decay.png", "decay of max |u|", "max |u|", decay, true),
        (
            "l1.png",
            "L1 error of |u|",
            "L1",
            series(results, |m| m.l1),
            true,
        ),
        (
            "linf.png",
            "L∞ error of max |u|",
            "L∞",
            series(results, |m| m.linf),
            true,
        ),
        (
            "p_l1.png",
            "L1 error of p − p̄ (local mean, PySPH form)",
            "pressure L1",
            series(results, |m| m.p_l1),
            false,
        ),
    ];
    for (file, what, y, s, log_y) in figures {
        let path = out.join(file);
        let chart = Chart {
            title: title(case, what),
            x_label: "t".into(),
            y_label: y.into(),
            log_y,
        };
        line_chart(&path, &chart, &s).map_err(|e| plot_error(&path, e))?;
    }
    let path = out.join("p_l1_global.png");
    let chart = Chart {
        title: title(case, "L1 error of p − mean(p) (global mean)"),
        x_label: "t".into(),
        y_label: "pressure L1".into(),
        log_y: true,
    };
    line_chart(&path, &chart, &series(results, |m| m.p_l1_global))
        .map_err(|e| plot_error(&path, e))?;
    let path = out.join("runtime.png");
    let bars: Vec<(String, f64)> = results
        .iter()
        .map(|r| (r.run.scheme.clone(), r.run.wall_seconds))
        .collect();
    let chart = Chart {
        title: title(case, "wall time"),
        x_label: "scheme".into(),
        y_label: "seconds".into(),
        log_y: false,
    };
    bar_chart(&path, &chart, &bars).map_err(|e| plot_error(&path, e))?;
    Ok(())
}

fn write_summaries(
    case: &TaylorGreen,
    results: &[SchemeSummary],
    out: &Path,
) -> Result<(), CaseError> {
    let mut csv = String::from(
        "scheme,status,particles,steps,t_end,final_l1,max_l1,final_linf,max_linf,final_p_l1,max_p_l1,final_p_l1_global,max_p_l1_global,wall_seconds\n",
    );
    let mut md = format!(
        "# Taylor–Green comparison: nx = {}, perturb = {}, Re = {}, tf = {}\n\n\
         | scheme | status | steps | L1 final | L1 max | L∞ final | L∞ max | p L1 (local) final | p L1 (global) final | wall s |\n\
         |---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n",
        case.nx, case.perturb, case.re, case.tf
    );
    for r in results {
        let status = if r.run.failure.is_some() {
            "unstable"
        } else {
            "completed"
        };
        let (l, m) = (&r.last, &r.max);
        writeln!(
            csv,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            r.run.scheme,
            status,
            r.run.particles,
            r.run.steps,
            l.t,
            l.l1,
            m.l1,
            l.linf,
            m.linf,
            l.p_l1,
            m.p_l1,
            l.p_l1_global,
            m.p_l1_global,
            r.run.wall_seconds
        )
        .expect("string");
        writeln!(
            md,
            "| {} | {} | {} | {:.3e} | {:.3e} | {:.3e} | {:.3e} | {:.3e} | {:.3e} | {:.2} |",
            r.run.scheme,
            status,
            r.run.steps,
            l.l1,
            m.l1,
            l.linf,
            m.linf,
            l.p_l1,
            l.p_l1_global,
            r.run.wall_seconds
        )
        .expect("string");
    }
    md.push_str(
        "\nFinal values are at the last output time (t_end; earlier if a run went unstable). \
         p L1 (local) subtracts each particle's neighbourhood mean over r < 3Δx, as PySPH's \
         example does; p L1 (global) subtracts the global mean.\n",
    );
    let p = out.join("summary.csv");
    delfin_io::atomic_write(&p, csv.as_bytes()).map_err(CaseError::io(&p))?;
    let p = out.join("summary.md");
    delfin_io::atomic_write(&p, md.as_bytes()).map_err(CaseError::io(&p))?;
    Ok(())
}
