//! `delfin validate <case>`: a preset run at several resolutions, measured against its
//! reference, with a table (`summary.csv`, `summary.md`), figures and `validation.json` (a flat
//! object of every measured figure beside its reference value and the inputs that define it).

use super::cavity::Cavity;
use super::channel::{Channel, ChannelFlow};
use super::cylinder::Cylinder;
use super::driver::{DriverOptions, Finished};
use super::presets::Preset;
use crate::error::CaseError;
use crate::run::{prepare_output, Progress};
use crate::signal::{amplitude, dominant_frequency, window_mean};
use delfin_io::plot::{line_chart, Chart, LineStyle, Series};
use serde_json::{json, Map, Value};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Default resolutions of each study.
pub fn default_resolutions(preset: &Preset) -> Vec<usize> {
    match preset {
        Preset::Cavity(_) => vec![25, 50, 100],
        Preset::Poiseuille(_) | Preset::Couette(_) => vec![10, 20, 40],
        Preset::Hydrostatic(_) => vec![20, 40, 80],
        Preset::Cylinder(_) => vec![10, 20],
    }
}

fn with_nx(preset: &Preset, nx: usize) -> Preset {
    let mut p = preset.clone();
    match &mut p {
        Preset::Cavity(c) => c.nx = nx,
        Preset::Poiseuille(c) | Preset::Couette(c) => c.nx = nx,
        Preset::Hydrostatic(c) => c.nx = nx,
        Preset::Cylinder(c) => c.nx = nx,
    }
    p
}

/// One resolution's measured figures, in order.
type Figures = Vec<(String, f64)>;

/// Runs the study; returns the summary table as Markdown.
pub fn validate(
    preset: &Preset,
    nx: Option<&[usize]>,
    out: &Path,
    threads: usize,
    progress: &mut (dyn Progress + Send),
) -> Result<String, CaseError> {
    let mut preset = preset.clone();
    if let Preset::Hydrostatic(h) = &mut preset {
        // the study includes the buoyancy of a submerged disc
        if h.disc_radius == 0.0 {
            h.disc_radius = 0.15 * h.depth.min(h.width);
        }
    }
    let resolutions = nx
        .map(<[usize]>::to_vec)
        .unwrap_or_else(|| default_resolutions(&preset));
    for &n in &resolutions {
        with_nx(&preset, n).validate()?;
    }
    prepare_output(out)?;
    let finest = *resolutions.iter().max().expect("at least one resolution");
    let mut rows: Vec<(usize, Figures, Option<String>)> = Vec::new();
    let mut finals: Vec<(usize, Finished, PathBuf)> = Vec::new();
    for &n in &resolutions {
        let p = with_nx(&preset, n);
        let dir = out.join(format!("nx{n}"));
        let options = DriverOptions {
            out: dir.clone(),
            threads,
            snapshots: n == finest,
            checkpoint_every: None,
            stop_at: None,
        };
        let finished = p.run(&options, false, progress)?;
        let figures = measure(&p, &finished, &dir)?;
        rows.push((n, figures, finished.failure.clone()));
        finals.push((n, finished, dir));
    }
    figures(&preset, &finals, out)?;
    write_summary(&preset, &rows, out)
}

/// Reads a numeric CSV written by the driver.
fn read_csv(path: &Path) -> Result<(Vec<String>, Vec<Vec<f64>>), CaseError> {
    let text = std::fs::read_to_string(path).map_err(CaseError::io(path))?;
    let mut lines = text.lines();
    let header: Vec<String> = lines
        .next()
        .unwrap_or("")
        .split(',')
        .map(str::to_string)
        .collect();
    let rows = lines
        .map(|l| {
            l.split(',')
                .map(|v| v.parse().unwrap_or(f64::NAN))
                .collect()
        })
        .collect();
    Ok((header, rows))
}

fn column(header: &[String], rows: &[Vec<f64>], name: &str) -> Vec<f64> {
    let k = header.iter().position(|h| h == name).expect("column");
    rows.iter().map(|r| r[k]).collect()
}

fn measure(preset: &Preset, finished: &Finished, dir: &Path) -> Result<Figures, CaseError> {
    let sim = &finished.sim;
    let mut f: Figures = Vec::new();
    match preset {
        Preset::Cavity(c) => {
            if let Some(p) = c.profiles(sim) {
                f.push(("u_rms_ghia".into(), p.u_rms));
                f.push(("v_rms_ghia".into(), p.v_rms));
            }
        }
        Preset::Poiseuille(_) | Preset::Couette(_) => {
            let (h, rows) = read_csv(&dir.join("series.csv"))?;
            let t = column(&h, &rows, "t");
            let e = column(&h, &rows, "u_rms_error");
            let targets = Channel::TIMES
                .iter()
                .map(|&t| (format!("u_rms_error_t{t}"), t))
                .chain([("u_rms_error_final".to_string(), sim.time())]);
            for (name, target) in targets {
                // the output nearest to the comparison time
                if let Some(k) = (0..t.len())
                    .min_by(|&a, &b| (t[a] - target).abs().total_cmp(&(t[b] - target).abs()))
                {
                    f.push((name, e[k]));
                }
            }
        }
        Preset::Hydrostatic(h) => {
            let (p, u) = h.errors(sim);
            f.push(("pressure_rms".into(), p));
            f.push(("speed_max".into(), u));
            if let Some(b) = h.buoyancy_ratio(sim) {
                f.push(("buoyancy_ratio".into(), b));
            }
        }
        Preset::Cylinder(c) => {
            let (h, rows) = read_csv(&dir.join("series.csv"))?;
            let t = column(&h, &rows, "t");
            let cd = column(&h, &rows, "cd");
            let cl = column(&h, &rows, "cl");
            let start = 0.5 * c.tf;
            f.push((
                "cd_mean".into(),
                window_mean(&t, &cd, start).unwrap_or(f64::NAN),
            ));
            f.push((
                "cl_amplitude".into(),
                amplitude(&t, &cl, start).unwrap_or(f64::NAN),
            ));
            let cdp = column(&h, &rows, "cd_pressure");
            f.push((
                "cd_pressure_mean".into(),
                window_mean(&t, &cdp, start).unwrap_or(f64::NAN),
            ));
            // the wake is steady below Re ≈ 47 (Williamson 1996): a wake length there, a
            // Strouhal number f D/U (D = U = 1) above
            if c.re < 47.0 {
                f.push(("wake_length".into(), Cylinder::wake_length(sim)));
            } else {
                f.push((
                    "strouhal".into(),
                    dominant_frequency(&t, &cl, start).unwrap_or(f64::NAN),
                ));
            }
            f.push(("blockage".into(), 1.0 / c.width));
        }
    }
    Ok(f)
}

/// Reference values (with their sources) and defining inputs for `validation.json`.
fn references(preset: &Preset) -> Value {
    match preset {
        Preset::Cavity(c) => json!({
            "case": "cavity", "re": c.re, "velocity": 1.0, "length": 1.0, "density": 1.0,
            "reference": "Ghia, Ghia & Shin 1982, JCP 48:387, Tables I-II",
            "u_rms_ghia_reference": 0.0, "v_rms_ghia_reference": 0.0,
            "rms_expected_at_nx100_re100": 0.02,
            "rms_expected_source": "cases.md §2 (≲ 0.02 U at Re = 100 with L/Δx = 100)",
        }),
        Preset::Poiseuille(c) | Preset::Couette(c) => json!({
            "case": preset.name(), "length": Channel::LENGTH, "nu": c.nu(),
            "u_max": Channel::U_MAX, "force": if matches!(preset, Preset::Poiseuille(_)) { c.force() } else { 0.0 },
            "density": Channel::RHO0,
            "reference": "series solutions of Morris, Fox & Zhu 1997, JCP 136:214, Eq. 21-22",
            "u_rms_error_reference": 0.0,
        }),
        Preset::Hydrostatic(h) => json!({
            "case": "hydrostatic", "depth": h.depth, "width": h.width, "gravity": h.gravity,
            "density": super::hydrostatic::Hydrostatic::RHO0, "disc_radius": h.disc_radius,
            "reference": "p = ρ0 g (H − y), u = 0; buoyancy ρ0 g π r²",
            "pressure_rms_reference": 0.0, "speed_max_reference": 0.0, "buoyancy_ratio_reference": 1.0,
        }),
        Preset::Cylinder(c) => {
            let (cd, cl, st, wake) = match c.re.round() as i64 {
                20 => (json!([2.0, 2.1]), Value::Null, Value::Null, json!(0.93)),
                40 => (
                    json!([1.5, 1.6]),
                    Value::Null,
                    Value::Null,
                    json!([2.2, 2.35]),
                ),
                100 => (
                    json!([1.32, 1.38]),
                    json!(0.3),
                    json!([0.164, 0.170]),
                    Value::Null,
                ),
                200 => (
                    json!([1.3, 1.4]),
                    Value::Null,
                    json!([0.19, 0.20]),
                    Value::Null,
                ),
                _ => (Value::Null, Value::Null, Value::Null, Value::Null),
            };
            json!({
                "case": "cylinder", "re": c.re, "density": 1.0, "velocity": 1.0, "diameter": 1.0,
                "tank_length": c.length, "tank_width": c.width, "blockage": 1.0 / c.width,
                "cd_mean_reference": cd, "cl_amplitude_reference": cl, "strouhal_reference": st,
                "wake_length_reference": wake,
                "reference": "cases.md §4: Tritton 1959; Dennis & Chang 1970; Williamson 1989; Braza et al. 1986; Liu et al. 1998; Coutanceau & Bouard 1977",
                "averaging_window": format!("t ≥ {} D/U", 0.5 * c.tf),
            })
        }
    }
}

fn write_summary(
    preset: &Preset,
    rows: &[(usize, Figures, Option<String>)],
    out: &Path,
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
    let mut flat = match references(preset) {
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
    flat.insert("resolved_case".into(), json!(preset.resolved()));
    let write = |name: &str, text: &str| {
        let path = out.join(name);
        delfin_io::atomic_write(&path, text.as_bytes()).map_err(CaseError::io(&path))
    };
    write("summary.md", &md)?;
    write("summary.csv", &csv)?;
    write(
        "validation.json",
        &serde_json::to_string_pretty(&Value::Object(flat)).expect("json"),
    )?;
    Ok(md)
}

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
    let volume: Vec<f64> = f.mass.iter().zip(&f.density).map(|(m, r)| m / r).collect();
    let w = crate::analysis::vorticity_2d(
        &sim.domain,
        &f.position,
        &f.velocity,
        &volume,
        prm.kernel,
        prm.h(),
    );
    let image = delfin_io::plot::FieldImage {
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
    delfin_io::plot::field_image(path, &image).map_err(|e| CaseError::Plot {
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

fn figures(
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
                let scale = super::hydrostatic::Hydrostatic::RHO0 * h.gravity * h.depth;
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
