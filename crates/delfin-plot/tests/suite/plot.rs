//! Chart tests: valid PNGs of the right size that are not blank.
//!
//! Set `DELFIN_IO_PREVIEW_DIR` to also keep the figures there for viewing.

use delfin_plot::{bar_chart, line_chart, Chart, LineStyle, Series, HEIGHT, WIDTH};
use std::collections::HashSet;
use std::f64::consts::PI;
use std::path::{Path, PathBuf};

/// Decodes a PNG, checks its size and returns the number of distinct colours.
fn check_png(path: &Path) -> usize {
    let bytes = std::fs::read(path).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "PNG signature");
    let decoder = png::Decoder::new(bytes.as_slice());
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!((info.width, info.height), (WIDTH, HEIGHT));
    assert_eq!((WIDTH, HEIGHT), (1200, 800));
    let channels = info.color_type.samples();
    let colours: HashSet<&[u8]> = buf[..info.buffer_size()].chunks(channels).collect();
    colours.len()
}

/// Where to write a figure: the preview directory if asked for, else `tmp`.
fn out(tmp: &Path, name: &str) -> PathBuf {
    match std::env::var_os("DELFIN_IO_PREVIEW_DIR") {
        Some(dir) => {
            std::fs::create_dir_all(&dir).unwrap();
            PathBuf::from(dir).join(name)
        }
        None => tmp.join(name),
    }
}

fn curve(f: impl Fn(f64) -> f64, x0: f64, x1: f64, n: usize) -> Vec<(f64, f64)> {
    (0..=n)
        .map(|i| {
            let x = x0 + (x1 - x0) * i as f64 / n as f64;
            (x, f(x))
        })
        .collect()
}

#[test]
fn linear_line_chart() {
    let dir = tempfile::tempdir().unwrap();
    let p = out(dir.path(), "line_linear.png");
    let chart = Chart {
        title: "Dam break: surge front position".into(),
        x_label: "t √(2g/H)".into(),
        y_label: "x_front / H".into(),
        log_y: false,
    };
    let series = vec![
        Series::new(
            "δ⁺-SPH",
            curve(|t| 1.0 + 0.9 * t - 0.02 * t * t, 0.0, 3.2, 160),
            LineStyle::Solid,
        ),
        Series::new(
            "standard WCSPH",
            curve(|t| 1.0 + 0.85 * t - 0.025 * t * t, 0.0, 3.2, 160),
            LineStyle::Solid,
        ),
        Series::new(
            "shallow water (Ritter)",
            curve(|t| 1.0 + t, 0.0, 3.2, 2),
            LineStyle::Dashed,
        ),
        Series::new(
            "Martin & Moyce (1952)",
            curve(|t| 1.0 + 0.8 * t + 0.03 * (5.0 * t).sin(), 0.2, 3.0, 12),
            LineStyle::Markers,
        ),
    ];
    line_chart(&p, &chart, &series).unwrap();
    assert!(check_png(&p) > 100);
}

/// The pixels of a PNG that are not white.
fn inked_pixels(path: &Path) -> usize {
    let bytes = std::fs::read(path).unwrap();
    let mut reader = png::Decoder::new(bytes.as_slice()).read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    let channels = info.color_type.samples();
    buf[..info.buffer_size()]
        .chunks(channels)
        .filter(|p| p[..3] != [255, 255, 255])
        .count()
}

#[test]
fn a_line_with_markers_marks_each_point() {
    // The same three points as a plain line and as a line with markers. Each marker is a disc
    // of radius 4.75 px (71 px), of which the 2.5 px line already inks about 24 and the white
    // rim may clear some grid, so at least 3 × 40 more pixels are inked.
    let dir = tempfile::tempdir().unwrap();
    let pts = vec![(0.04, 0.05), (0.12, 0.36), (0.2, 0.57)];
    let chart = Chart {
        title: "speed against h_max".into(),
        x_label: "h_max".into(),
        y_label: "speed".into(),
        log_y: false,
    };
    let plain = out(dir.path(), "line_plain.png");
    let marked = out(dir.path(), "line_marked.png");
    line_chart(
        &plain,
        &chart,
        &[Series::new("", pts.clone(), LineStyle::Solid)],
    )
    .unwrap();
    line_chart(
        &marked,
        &chart,
        &[Series::new("", pts, LineStyle::SolidMarkers)],
    )
    .unwrap();
    assert!(check_png(&marked) > 2);
    let (a, b) = (inked_pixels(&plain), inked_pixels(&marked));
    assert!(b >= a + 120, "plain {a}, marked {b}");
}

#[test]
fn log_line_chart_ignores_non_positive_values() {
    let dir = tempfile::tempdir().unwrap();
    let p = out(dir.path(), "line_log.png");
    let chart = Chart {
        title: "Taylor–Green vortex: kinetic energy decay (Re = 100)".into(),
        x_label: "t U / L".into(),
        y_label: "E_k / E_k(0)".into(),
        log_y: true,
    };
    let decay = |t: f64| (-8.0 * PI * PI * t / 100.0).exp();
    let mut series = vec![Series::new(
        "exact",
        curve(decay, 0.0, 5.0, 100),
        LineStyle::Dashed,
    )];
    for (k, n) in [50, 100, 200].into_iter().enumerate() {
        let damp = 0.5 / (k + 1) as f64;
        let mut pts = curve(|t| decay(t) * (-damp * t).exp(), 0.0, 5.0, 100);
        pts[40].1 = 0.0; // must be ignored on a log axis
        pts[41].1 = -1.0;
        pts[42].1 = f64::NAN;
        series.push(Series::new(
            format!("δ⁺-SPH, {n}×{n}"),
            pts,
            LineStyle::Solid,
        ));
    }
    line_chart(&p, &chart, &series).unwrap();
    assert!(check_png(&p) > 100);
}

#[test]
fn ten_series_and_edge_cases() {
    let dir = tempfile::tempdir().unwrap();
    let p = out(dir.path(), "line_many.png");
    let chart = Chart {
        title: "Ten series".into(),
        x_label: "x".into(),
        y_label: "sin(x + k)".into(),
        log_y: false,
    };
    let mut series: Vec<Series> = (0..10)
        .map(|k| {
            Series::new(
                format!("k = {k}"),
                curve(|x| (x + k as f64 * 0.3).sin(), 0.0, 6.0, 200),
                LineStyle::Solid,
            )
        })
        .collect();
    series.push(Series::new("empty", vec![], LineStyle::Dashed));
    series.push(Series::new("", vec![(1.0, 0.0)], LineStyle::Markers));
    line_chart(&p, &chart, &series).unwrap();
    assert!(check_png(&p) > 100);

    // No data at all still gives a valid (framed) figure.
    let p = dir.path().join("empty.png");
    line_chart(&p, &Chart::default(), &[]).unwrap();
    assert!(check_png(&p) > 2);
    let p = dir.path().join("empty_log.png");
    let log = Chart {
        log_y: true,
        ..Chart::default()
    };
    line_chart(
        &p,
        &log,
        &[Series::new("zero", vec![(0.0, 0.0)], LineStyle::Solid)],
    )
    .unwrap();
    assert!(check_png(&p) > 2);
}

#[test]
fn bar_charts() {
    let dir = tempfile::tempdir().unwrap();
    let p = out(dir.path(), "bar.png");
    let chart = Chart {
        title: "Time per step by phase (dam break, 250 k particles)".into(),
        x_label: "phase".into(),
        y_label: "ms per step".into(),
        log_y: false,
    };
    let bars: Vec<(String, f64)> = [
        ("neighbour search", 4.21),
        ("density & δ-term", 6.87),
        ("momentum", 9.34),
        ("particle shifting", 3.02),
        ("time integration", 0.81),
        ("output", 0.35),
    ]
    .into_iter()
    .map(|(k, v)| (k.to_string(), v))
    .collect();
    bar_chart(&p, &chart, &bars).unwrap();
    assert!(check_png(&p) > 100);

    let p = out(dir.path(), "bar_log_negative.png");
    let chart = Chart {
        title: "Relative L2 error of pressure".into(),
        x_label: "scheme".into(),
        y_label: "error".into(),
        log_y: true,
    };
    let bars: Vec<(String, f64)> = [
        ("delta_plus_sph_with_shifting", 3.1e-4),
        ("delta_sph", 1.2e-3),
        ("wcsph_artificial_viscosity", 2.4e-2),
        ("riemann_sph", 8.0e-4),
        ("broken", -1.0),
    ]
    .into_iter()
    .map(|(k, v)| (k.to_string(), v))
    .collect();
    bar_chart(&p, &chart, &bars).unwrap();
    assert!(check_png(&p) > 100);

    let p = out(dir.path(), "bar_signed.png");
    let chart = Chart {
        title: "Energy budget drift after 10 s".into(),
        x_label: "".into(),
        y_label: "ΔE / E₀ (%)".into(),
        log_y: false,
    };
    let bars: Vec<(String, f64)> = [
        ("kinetic", -2.5),
        ("potential", 1.75),
        ("internal", 0.6),
        ("total", -0.15),
    ]
    .into_iter()
    .map(|(k, v)| (k.to_string(), v))
    .collect();
    bar_chart(&p, &chart, &bars).unwrap();
    assert!(check_png(&p) > 50);
    bar_chart(&dir.path().join("none.png"), &Chart::default(), &[]).unwrap();
}

#[test]
fn zigzag_lines_stay_inside_the_plot() {
    // Sharp reversals used to produce long mitre spikes across the figure.
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("zigzag.png");
    let zigzag: Vec<(f64, f64)> = (0..2000)
        .map(|i| (i as f64, if i % 2 == 0 { 0.0 } else { 1.0 }))
        .collect();
    let s = [Series::new("", zigzag, LineStyle::Solid)];
    line_chart(&p, &Chart::default(), &s).unwrap();
    let bytes = std::fs::read(&p).unwrap();
    let mut reader = png::Decoder::new(bytes.as_slice()).read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    reader.next_frame(&mut buf).unwrap();
    // The top margin (no title) must stay white.
    let top = &buf[..(WIDTH * 3 * 8) as usize];
    assert!(top.iter().all(|&b| b == 255), "line drawn outside the plot");
}

#[test]
fn unwritable_path_is_an_error_not_a_panic() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("missing").join("x.png");
    assert!(line_chart(&p, &Chart::default(), &[]).is_err());
}

#[test]
fn error_bars_ink_above_and_below_their_points_and_widen_the_axis() {
    // Markers alone against markers with bars: a bar of half-length 0.2 on a y range of
    // about 0.05–0.57 spans a fifth of the plot's height at each point, so each inks at least
    // a few dozen pixels more (the stroke is 1.75 px wide), and the axis grows to hold them.
    let dir = tempfile::tempdir().unwrap();
    let pts = vec![(0.04, 0.05), (0.12, 0.36), (0.2, 0.57)];
    let chart = Chart {
        title: "speed against h_max".into(),
        x_label: "h_max".into(),
        y_label: "speed".into(),
        log_y: false,
    };
    let plain = out(dir.path(), "bars_none.png");
    let barred = out(dir.path(), "bars.png");
    line_chart(
        &plain,
        &chart,
        &[Series::new("", pts.clone(), LineStyle::Markers)],
    )
    .unwrap();
    // the last point has none (NaN): no bar, no error
    let errors = vec![0.2, 0.2, f64::NAN];
    line_chart(
        &barred,
        &chart,
        &[Series::new("", pts, LineStyle::Markers).with_errors(errors)],
    )
    .unwrap();
    let (a, b) = (inked_pixels(&plain), inked_pixels(&barred));
    assert!(b >= a + 2 * 40, "markers {a}, with bars {b}");
}
