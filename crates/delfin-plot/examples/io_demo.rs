//! Writes a small demo of every output kind into a directory:
//! `cargo run -p delfin-plot --example io_demo -- OUT_DIR`.
//!
//! OUT_DIR gets a 2-D particle series (`particles2d.pvd` + `.vtu`s), a 3-D
//! snapshot (`cube.vtu`), an energy time series (`energy.csv`) and a chart
//! of it (`energy.png`).

use delfin_io::table::CsvAppender;
use delfin_io::vtk::{write_points, Collection, PointData};
use delfin_plot::{line_chart, Chart, LineStyle, Series};
use std::path::PathBuf;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = PathBuf::from(std::env::args().nth(1).unwrap_or_else(|| "io_demo".into()));
    std::fs::create_dir_all(&out)?;

    // A 2-D block of particles collapsing under gravity (kinematics only).
    let n = 40;
    let ids: Vec<u64> = (0..(n * n) as u64).collect();
    let kind: Vec<i64> = ids.iter().map(|i| i64::from(i % n as u64 == 0)).collect();
    let mut series = Collection::new(out.join("particles2d.pvd"));
    let mut energy = CsvAppender::create(&out.join("energy.csv"), &["t", "kinetic", "potential"])?;
    for step in 0..=10 {
        let t = step as f64 * 0.05;
        let pos: Vec<[f64; 2]> = ids
            .iter()
            .map(|&i| {
                let (x, y) = ((i % n as u64) as f64 * 0.025, (i / n as u64) as f64 * 0.025);
                [x + 0.5 * t * t * y, y * (1.0 - 0.8 * t * t)]
            })
            .collect();
        let vel: Vec<[f64; 2]> = pos.iter().map(|p| [t * p[1], -1.6 * t * p[1]]).collect();
        let rho: Vec<f64> = pos
            .iter()
            .map(|p| 1000.0 + 9.81 * 1000.0 * (1.0 - p[1]) / 1e3)
            .collect();
        let name = format!("particles2d_{step:04}.vtu");
        let data = PointData::new()
            .scalar("density", &rho)
            .vector("velocity", &vel)
            .int("kind", &kind)
            .ids("id", &ids)
            .time(t);
        write_points(&out.join(&name), &pos, &data)?;
        series.add(t, &name)?;
        let ek: f64 = vel.iter().map(|v| 0.5 * (v[0] * v[0] + v[1] * v[1])).sum();
        let ep: f64 = pos.iter().map(|p| 9.81 * p[1]).sum();
        energy.append_row(&[t, ek, ep])?;
    }

    let cube: Vec<[f64; 3]> = (0..1000)
        .map(|i| [(i % 10) as f64, ((i / 10) % 10) as f64, (i / 100) as f64])
        .collect();
    let r: Vec<f64> = cube
        .iter()
        .map(|p| (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt())
        .collect();
    write_points(
        &out.join("cube.vtu"),
        &cube,
        &PointData::new().scalar("radius", &r),
    )?;

    let csv = std::fs::read_to_string(out.join("energy.csv"))?;
    let rows: Vec<Vec<f64>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    let col = |k: usize| rows.iter().map(|r| (r[0], r[k])).collect::<Vec<_>>();
    let chart = Chart {
        title: "Demo energies".into(),
        x_label: "t".into(),
        y_label: "E".into(),
        log_y: false,
    };
    line_chart(
        &out.join("energy.png"),
        &chart,
        &[
            Series::new("kinetic", col(1), LineStyle::Solid),
            Series::new("potential", col(2), LineStyle::Dashed),
        ],
    )?;
    println!("wrote demo output to {}", out.display());
    Ok(())
}
