//! Figures of the validation studies: profiles against the references, error histories,
//! force coefficients, and vorticity pictures with the body outlines.

use super::super::cavity::Cavity;
use super::super::channel::{Channel, ChannelFlow};
use super::super::driver::Finished;
use super::super::presets::Preset;
use super::{column, read_csv};
use crate::error::CaseError;
use delfin_plot::{line_chart, Chart, LineStyle, Series};
use std::path::{Path, PathBuf};

fn plot(path: &Path, chart: &Chart, series: &[Series]) -> Result<(), CaseError> {
    line_chart(path, chart, series).map_err(|e| CaseError::Plot {
        path: path.to_path_buf(),
        message: e.to_string(),
    })
}

/// A picture of the vorticity of `sim` in `window`, with closed `outlines` drawn on top.
fn vorticity_picture(
    path: &Path,
    title: String,
    sim: &delfin_core::Simulation<2>,
    window: ([f64; 2], [f64; 2]),
    outlines: Vec<Vec<[f64; 2]>>,
    scale: &str,
) -> Result<(), CaseError> {
    let f = &sim.fluid;
    let prm = sim.scheme().parameters();
    let w = crate::snapshot::fluid_vorticity(sim);
    let image = delfin_plot::FieldImage {
        title,
        x_label: "x".into(),
        y_label: "y".into(),
        label: format!("vorticity ω {scale}"),
        positions: &f.position,
        values: &w,
        spacing: prm.dx,
        window,
        range: None,
        outlines,
    };
    delfin_plot::field_image(path, &image).map_err(|e| CaseError::Plot {
        path: path.to_path_buf(),
        message: e.to_string(),
    })
}

fn circle(c: [f64; 2], r: f64) -> Vec<[f64; 2]> {
    (0..=96)
        .map(|k| {
            let a = 2.0 * std::f64::consts::PI * k as f64 / 96.0;
            [c[0] + r * a.cos(), c[1] + r * a.sin()]
        })
        .collect()
}

fn pictures(
    preset: &Preset,
    finals: &[(usize, Finished, PathBuf)],
    out: &Path,
) -> Result<(), CaseError> {
    let Some((n, fin, _)) = finals.iter().max_by_key(|f| f.0) else {
        return Ok(());
    };
    let sim = &fin.sim;
    match preset {
        Preset::Cavity(c) => vorticity_picture(
            &out.join("vorticity.png"),
            format!("Cavity Re = {}, nx = {n}, t = {:.1}", c.re, sim.time()),
            sim,
            ([0.0, 0.0], [1.0, 1.0]),
            vec![vec![
                [0.0, 0.0],
                [1.0, 0.0],
                [1.0, 1.0],
                [0.0, 1.0],
                [0.0, 0.0],
            ]],
            "L/U",
        ),
        Preset::Cylinder(c) => {
            let Some(b) = sim.boundary.bodies().iter().find(|b| b.name == "cylinder") else {
                return Ok(());
            };
            let x = b.state.centre;
            let half = (0.5 * c.width).min(4.0);
            vorticity_picture(
                &out.join("vorticity.png"),
                format!(
                    "Towed cylinder Re = {}, D/Δx = {n}, t U/D = {:.1}",
                    c.re,
                    sim.time()
                ),
                sim,
                (
                    [(x[0] - 14.0).max(0.0), x[1] - half],
                    [x[0] + 3.0, x[1] + half],
                ),
                vec![circle(x, 0.5)],
                "D/U",
            )
        }
        _ => Ok(()),
    }
}

pub(super) fn figures(
    preset: &Preset,
    finals: &[(usize, Finished, PathBuf)],
    out: &Path,
) -> Result<(), CaseError> {
    pictures(preset, finals, out)?;
    match preset {
        Preset::Cavity(c) => cavity_figures(c, finals, out),
        Preset::Poiseuille(c) => channel_figures(c, ChannelFlow::Poiseuille, finals, out),
        Preset::Couette(c) => channel_figures(c, ChannelFlow::Couette, finals, out),
        Preset::Hydrostatic(h) => {
            let mut series = Vec::new();
            for (n, fin, _) in finals {
                let f = &fin.sim.fluid;
                let scale = crate::walls::hydrostatic::Hydrostatic::RHO0 * h.gravity * h.depth;
                let pts = f
                    .position
                    .iter()
                    .zip(&f.pressure)
                    .map(|(x, p)| (p / scale, x[1] / h.depth))
                    .collect();
                series.push(Series::new(format!("nx = {n}"), pts, LineStyle::Markers));
            }
            series.push(Series::new(
                "exact ρ0 g (H − y)",
                vec![(1.0, 0.0), (0.0, 1.0)],
                LineStyle::Dashed,
            ));
            let chart = Chart {
                title: "Hydrostatic tank: pressure against height".into(),
                x_label: "p / (ρ0 g H)".into(),
                y_label: "y / H".into(),
                log_y: false,
            };
            plot(&out.join("pressure.png"), &chart, &series)
        }
        Preset::Cylinder(_) => {
            let mut cd = Vec::new();
            let mut cl = Vec::new();
            for (n, _, dir) in finals {
                let (h, rows) = read_csv(&dir.join("series.csv"))?;
                let t = column(&h, &rows, "t");
                let d = column(&h, &rows, "cd");
                let l = column(&h, &rows, "cl");
                cd.push(Series::new(
                    format!("Cd, nx = {n}"),
                    t.iter().copied().zip(d).collect(),
                    LineStyle::Solid,
                ));
                cl.push(Series::new(
                    format!("Cl, nx = {n}"),
                    t.iter().copied().zip(l).collect(),
                    LineStyle::Solid,
                ));
            }
            let chart = |title: &str, y: &str| Chart {
                title: title.into(),
                x_label: "t U / D".into(),
                y_label: y.into(),
                log_y: false,
            };
            plot(
                &out.join("cd.png"),
                &chart("Towed cylinder: drag coefficient", "Cd"),
                &cd,
            )?;
            plot(
                &out.join("cl.png"),
                &chart("Towed cylinder: lift coefficient", "Cl"),
                &cl,
            )
        }
    }
}

fn cavity_figures(
    c: &Cavity,
    finals: &[(usize, Finished, PathBuf)],
    out: &Path,
) -> Result<(), CaseError> {
    let mut u = Vec::new();
    let mut v = Vec::new();
    let mut reference = None;
    for (n, fin, _) in finals {
        if let Some(p) = c.profiles(&fin.sim) {
            u.push(Series::new(
                format!("nx = {n}"),
                p.u.iter().map(|&(y, _, s)| (s, y)).collect(),
                LineStyle::Solid,
            ));
            v.push(Series::new(
                format!("nx = {n}"),
                p.v.iter().map(|&(x, _, s)| (x, s)).collect(),
                LineStyle::Solid,
            ));
            reference = Some(p);
        }
    }
    let Some(p) = reference else { return Ok(()) };
    u.push(Series::new(
        "Ghia et al. 1982",
        p.u.iter().map(|&(y, g, _)| (g, y)).collect(),
        LineStyle::Markers,
    ));
    v.push(Series::new(
        "Ghia et al. 1982",
        p.v.iter().map(|&(x, g, _)| (x, g)).collect(),
        LineStyle::Markers,
    ));
    let re = c.re;
    plot(
        &out.join("u_centreline.png"),
        &Chart {
            title: format!("Cavity Re = {re}: u on x = 0.5"),
            x_label: "u / U".into(),
            y_label: "y / L".into(),
            log_y: false,
        },
        &u,
    )?;
    plot(
        &out.join("v_centreline.png"),
        &Chart {
            title: format!("Cavity Re = {re}: v on y = 0.5"),
            x_label: "x / L".into(),
            y_label: "v / U".into(),
            log_y: false,
        },
        &v,
    )
}

fn channel_figures(
    c: &Channel,
    flow: ChannelFlow,
    finals: &[(usize, Finished, PathBuf)],
    out: &Path,
) -> Result<(), CaseError> {
    let name = match flow {
        ChannelFlow::Poiseuille => "Poiseuille",
        ChannelFlow::Couette => "Couette",
    };
    let mut errors = Vec::new();
    for (n, _, dir) in finals {
        let (h, rows) = read_csv(&dir.join("series.csv"))?;
        let t = column(&h, &rows, "t");
        let e = column(&h, &rows, "u_rms_error");
        errors.push(Series::new(
            format!("nx = {n}"),
            t.into_iter().zip(e).skip(1).collect(),
            LineStyle::Solid,
        ));
    }
    plot(
        &out.join("error.png"),
        &Chart {
            title: format!("{name} flow: RMS velocity error"),
            x_label: "t (s)".into(),
            y_label: "RMS(u − u_exact) / u_max".into(),
            log_y: true,
        },
        &errors,
    )?;
    // the finest run's final profile against the series solution
    if let Some((n, fin, _)) = finals.iter().max_by_key(|f| f.0) {
        let f = &fin.sim.fluid;
        let l = Channel::LENGTH;
        let pts = f
            .position
            .iter()
            .zip(&f.velocity)
            .map(|(x, u)| (u[0] / Channel::U_MAX, x[1] / l))
            .collect();
        let t = fin.sim.time();
        let exact = (0..=100)
            .map(|k| {
                let y = k as f64 / 100.0 * l;
                (c.exact(flow, y, t) / Channel::U_MAX, y / l)
            })
            .collect();
        plot(
            &out.join("profile.png"),
            &Chart {
                title: format!("{name} flow at t = {t:.3} s, nx = {n}"),
                x_label: "u / u_max".into(),
                y_label: "y / L".into(),
                log_y: false,
            },
            &[
                Series::new("delfin", pts, LineStyle::Markers),
                Series::new("series solution", exact, LineStyle::Dashed),
            ],
        )?;
    }
    Ok(())
}
