//! The towed cylinder's validation study: drag, lift and Strouhal number over the second half
//! of the run (or the wake length of a steady wake), their references by Reynolds number from
//! `data/references.toml`, and the figures (Cd and Cl histories, the vorticity picture).

use super::Cylinder;
use crate::case::{Figures, StudyRuns};
use crate::driver::Finished;
use crate::numerics::plots::{circle, plot, vorticity_picture};
use crate::numerics::signal::{
    amplitude, dominant_frequency, dominant_frequency_below, half_window_change, rms_amplitude,
    window_mean,
};
use crate::numerics::tables::{column, read_csv};
use crate::CaseError;
use delfin_plot::{Chart, LineStyle, Series};
use serde_json::{json, Value};
use std::path::Path;

/// The figures of one run: means over the window `t ≥ tf/2`.
pub(super) fn measure(c: &Cylinder, finished: &Finished, dir: &Path) -> Result<Figures, CaseError> {
    let sim = &finished.sim;
    let (h, rows) = read_csv(&dir.join("series.csv"))?;
    let t = column(&h, &rows, "t");
    let cd = column(&h, &rows, "cd");
    let cl = column(&h, &rows, "cl");
    let start = 0.5 * c.tf();
    let mut f = Figures::new();
    let or_nan = |v: Option<f64>| v.unwrap_or(f64::NAN);
    f.push(("cd_mean".into(), or_nan(window_mean(&t, &cd, start))));
    // whether the window had settled: the drift of Cd between its halves
    f.push((
        "cd_half_window_change".into(),
        or_nan(half_window_change(&t, &cd, start)),
    ));
    f.push(("cl_amplitude".into(), or_nan(amplitude(&t, &cl, start))));
    f.push((
        "cl_rms_amplitude".into(),
        or_nan(rms_amplitude(&t, &cl, start)),
    ));
    let cdp = column(&h, &rows, "cd_pressure");
    f.push((
        "cd_pressure_mean".into(),
        or_nan(window_mean(&t, &cdp, start)),
    ));
    // the pressure level the fluid settles at next to the body (ρU² with ρ = U = 1)
    let ps = column(&h, &rows, "surface_pressure");
    f.push((
        "surface_pressure_mean".into(),
        or_nan(window_mean(&t, &ps, start)),
    ));
    // the wake is steady below Re ≈ 47 (Williamson 1996): a wake length there, a Strouhal
    // number f D/U (D = U = 1) above
    if c.re < 47.0 {
        f.push(("wake_length".into(), Cylinder::wake_length(sim)));
    } else {
        // the spectrum's peak below the tank's first transverse acoustic mode c0/(2W) (the
        // closed tank rings there; 0.9 of it as the cut-off), and the global peak for comparison
        let acoustic = c.c0 / (2.0 * c.width);
        f.push((
            "strouhal".into(),
            or_nan(dominant_frequency_below(&t, &cl, start, 0.9 * acoustic)),
        ));
        f.push((
            "cl_peak_frequency_all".into(),
            or_nan(dominant_frequency(&t, &cl, start)),
        ));
    }
    f.push(("blockage".into(), 1.0 / c.width));
    Ok(f)
}

/// The published values for the case's Reynolds number (null where none is published).
pub(super) fn references(c: &Cylinder) -> Value {
    let mut m = serde_json::Map::new();
    m.insert("case".into(), json!("cylinder"));
    m.insert("re".into(), json!(c.re));
    m.insert("density".into(), json!(1.0));
    m.insert("velocity".into(), json!(1.0));
    m.insert("diameter".into(), json!(1.0));
    m.insert("tank_length".into(), json!(c.length()));
    m.insert("tank_width".into(), json!(c.width));
    m.insert("blockage".into(), json!(1.0 / c.width));
    for key in [
        "cd_mean_reference",
        "cl_amplitude_reference",
        "strouhal_reference",
        "wake_length_reference",
    ] {
        m.insert(key.into(), Value::Null);
    }
    m.extend(crate::numerics::references::of("cylinder"));
    if c.re.fract() == 0.0 {
        m.extend(crate::numerics::references::of_sub(
            "cylinder",
            &format!("re{}", c.re as i64),
        ));
    }
    m.insert(
        "averaging_window".into(),
        json!(format!("t ≥ {} D/U", 0.5 * c.tf())),
    );
    let loads = if c.closed {
        "mean over each output interval (impulse / interval), from program version 0.2.0; with a negative surface pressure of the cylinder removed from every pair (closed body under TIC, boundary/loads.rs), from commit 8712c35"
    } else {
        "mean over each output interval (impulse / interval), from program version 0.2.0; the plain pair loads (closed = false: no surface pressure removed)"
    };
    m.insert("loads".into(), json!(loads));
    Value::Object(m)
}

/// Cd and Cl against time at every resolution, and the finest run's vorticity.
pub(super) fn figures(runs: &StudyRuns, out: &Path, c: &Cylinder) -> Result<(), CaseError> {
    if let Some((n, fin, _)) = runs.iter().max_by_key(|f| f.0) {
        let sim = &fin.sim;
        if let Some(b) = sim.boundary.bodies().iter().find(|b| b.name == "cylinder") {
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
            )?;
        }
    }
    let mut cd = Vec::new();
    let mut cl = Vec::new();
    for (n, _, dir) in runs {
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
