//! Convergence study of the Taylor–Green vortex: each scheme at several resolutions, the L1
//! and L∞ errors at the final time, the observed order between successive resolutions, mass
//! and momentum balances, and a log–log figure. Writes `convergence.csv`, `convergence.md`,
//! `convergence.png` and `validation.json` into the output directory.

use crate::case::error::CaseError;
use crate::cases::taylor_green::TaylorGreen;
use crate::driver::{DriverOptions, Progress, StudyDir};
use crate::studies::taylor_green_runs::{run_taylor_green, RunSummary};
use delfin_core::schemes::SchemeKind;
use delfin_plot::{line_chart, Chart, LineStyle, Series};
use serde_json::json;
use std::fmt::Write as _;
use std::path::Path;

/// One run of the study.
#[derive(Debug, Clone)]
pub struct ConvergenceRow {
    /// Scheme.
    pub scheme: SchemeKind,
    /// Resolution.
    pub nx: usize,
    /// The run.
    pub run: RunSummary,
}

pub use crate::numerics::analysis::observed_order;

/// Runs `schemes` × `resolutions` (each scheme may have its own list) and writes the study.
pub fn convergence_study(
    base: &TaylorGreen,
    plan: &[(SchemeKind, Vec<usize>)],
    out: &Path,
    threads: usize,
    progress: &mut (dyn Progress + Send),
) -> Result<Vec<ConvergenceRow>, CaseError> {
    base.validate()?;
    let mut study = StudyDir::open(out, "validate taylor-green")?;
    let mut rows = Vec::new();
    for (scheme, resolutions) in plan {
        for &nx in resolutions {
            let case = TaylorGreen { nx, ..base.clone() };
            let dir = study.member(&format!("{}-nx{nx}", scheme.name()))?;
            let options = DriverOptions {
                out: dir,
                snapshots: false,
                threads,
                checkpoint_every: None,
                stop_at: None,
            };
            let run = run_taylor_green(&case.with_scheme(*scheme), &options, progress)?;
            rows.push(ConvergenceRow {
                scheme: *scheme,
                nx,
                run,
            });
        }
    }
    let before = study.listing();
    write_study(base, &rows, out)?;
    study.record_new(&before)?;
    study.finish("completed")?;
    Ok(rows)
}

fn write_study(base: &TaylorGreen, rows: &[ConvergenceRow], out: &Path) -> Result<(), CaseError> {
    let mut csv = String::from("scheme,nx,particles,steps,status,t_end,l1,linf,p_l1_global,order_l1,order_linf,mass_change,momentum_change,wall_seconds\n");
    let mut md = format!(
        "# Taylor–Green convergence: perturb = {}, Re = {}, errors at t = {}\n\n\
         | scheme | nx | steps | L1 | order | L∞ | order | p L1 (global) | \\|ΔΣ m u\\| | wall s |\n\
         |---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n",
        base.perturb, base.re, base.tf
    );
    let mut json_rows = Vec::new();
    let mut series_l1 = Vec::new();
    for (k, row) in rows.iter().enumerate() {
        let m = row.run.metrics.last().copied().unwrap_or_default();
        let previous = (k > 0 && rows[k - 1].scheme == row.scheme).then(|| &rows[k - 1]);
        let (o1, oinf) = match previous {
            Some(p) => {
                let pm = p.run.metrics.last().copied().unwrap_or_default();
                (
                    observed_order(pm.l1, m.l1, p.nx, row.nx),
                    observed_order(pm.linf, m.linf, p.nx, row.nx),
                )
            }
            None => (f64::NAN, f64::NAN),
        };
        let status = if row.run.failure.is_some() {
            "unstable"
        } else {
            "completed"
        };
        let component = |key: &str, k: usize| row.run.record[key][k].as_f64().unwrap_or(f64::NAN);
        let momentum = ((component("momentum", 0) - component("momentum_initial", 0)).powi(2)
            + (component("momentum", 1) - component("momentum_initial", 1)).powi(2))
        .sqrt();
        let mass = row.run.record["mass_total"].as_f64().unwrap_or(f64::NAN);
        let case = TaylorGreen {
            nx: row.nx,
            ..base.clone()
        };
        let mass0 = case
            .build_fluid(&case.scheme_parameters(row.scheme))
            .total_mass();
        writeln!(
            csv,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            row.scheme.name(),
            row.nx,
            row.run.particles,
            row.run.steps,
            status,
            m.t,
            m.l1,
            m.linf,
            m.p_l1_global,
            o1,
            oinf,
            mass - mass0,
            momentum,
            row.run.wall_seconds
        )
        .expect("string");
        let fmt_order = |o: f64| {
            if o.is_nan() {
                "–".to_string()
            } else {
                format!("{o:.2}")
            }
        };
        writeln!(
            md,
            "| {} | {} | {} | {:.3e} | {} | {:.3e} | {} | {:.3e} | {:.1e} | {:.1} |",
            row.scheme.name(),
            row.nx,
            row.run.steps,
            m.l1,
            fmt_order(o1),
            m.linf,
            fmt_order(oinf),
            m.p_l1_global,
            momentum,
            row.run.wall_seconds
        )
        .expect("string");
        json_rows.push(json!({
            "scheme": row.scheme.name(), "nx": row.nx, "status": status, "t": m.t, "l1": m.l1, "linf": m.linf,
            "p_l1_global": m.p_l1_global, "order_l1": (!o1.is_nan()).then_some(o1),
            "order_linf": (!oinf.is_nan()).then_some(oinf), "mass_change": mass - mass0, "momentum_change": momentum,
            "wall_seconds": row.run.wall_seconds,
        }));
        if previous.is_none() {
            series_l1.push(Series {
                name: row.scheme.name().to_string(),
                points: Vec::new(),
                style: LineStyle::Markers,
                errors: Vec::new(),
            });
        }
        if let Some(s) = series_l1.last_mut() {
            s.points.push((row.nx as f64, m.l1));
        }
    }
    md.push_str("\nOrder: log(e_coarse/e_fine)/log(nx_fine/nx_coarse) between successive rows of a scheme.\n");
    let p = out.join("convergence.csv");
    delfin_io::atomic_write(&p, csv.as_bytes()).map_err(CaseError::io(&p))?;
    let p = out.join("convergence.md");
    delfin_io::atomic_write(&p, md.as_bytes()).map_err(CaseError::io(&p))?;
    let p = out.join("validation.json");
    let doc = json!({
        "case": "taylor-green", "perturb": base.perturb, "re": base.re, "tf": base.tf,
        "version": env!("CARGO_PKG_VERSION"), "runs": json_rows,
    });
    delfin_io::atomic_write(
        &p,
        serde_json::to_string_pretty(&doc).expect("json").as_bytes(),
    )
    .map_err(CaseError::io(&p))?;
    let p = out.join("convergence.png");
    let chart = Chart {
        title: format!(
            "Taylor–Green L1 error at t = {} against nx (perturb = {})",
            base.tf, base.perturb
        ),
        x_label: "nx".into(),
        y_label: "L1".into(),
        log_y: true,
    };
    line_chart(&p, &chart, &series_l1).map_err(|e| CaseError::Plot {
        path: p.clone(),
        message: e.to_string(),
    })?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::observed_order;

    #[test]
    fn order_of_a_second_order_sequence() {
        assert!((observed_order(4e-2, 1e-2, 25, 50) - 2.0).abs() < 1e-12);
    }
}
