//! Field picture tests: valid PNGs, colours on the right side, outlines drawn,
//! bad input refused.
//!
//! Set `DELFIN_IO_PREVIEW_DIR` to also keep the figures there for viewing.

use delfin_plot::{field_image, FieldImage, PlotError, HEIGHT, WIDTH};
use std::path::{Path, PathBuf};

/// Decodes a PNG, checks its size and returns its RGB pixels.
fn decode(path: &Path) -> Vec<[u8; 3]> {
    let bytes = std::fs::read(path).unwrap();
    let decoder = png::Decoder::new(bytes.as_slice());
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!((info.width, info.height), (WIDTH, HEIGHT));
    assert_eq!(info.color_type, png::ColorType::Rgb);
    buf[..info.buffer_size()]
        .chunks(3)
        .map(|c| [c[0], c[1], c[2]])
        .collect()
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

/// A square lattice of spacing `dx` over the box `lo..hi`, without the points
/// for which `skip` holds.
fn lattice(lo: [f64; 2], hi: [f64; 2], dx: f64, skip: impl Fn([f64; 2]) -> bool) -> Vec<[f64; 2]> {
    let nx = ((hi[0] - lo[0]) / dx).round() as usize;
    let ny = ((hi[1] - lo[1]) / dx).round() as usize;
    let mut pts = Vec::with_capacity(nx * ny);
    for j in 0..ny {
        for i in 0..nx {
            let p = [lo[0] + (i as f64 + 0.5) * dx, lo[1] + (j as f64 + 0.5) * dx];
            if !skip(p) {
                pts.push(p);
            }
        }
    }
    pts
}

fn reddish(c: [u8; 3]) -> bool {
    c[0] as i32 > c[1] as i32 + 80 && c[0] as i32 > c[2] as i32 + 80
}

fn bluish(c: [u8; 3]) -> bool {
    c[2] as i32 > c[0] as i32 + 60 && c[2] as i32 > c[1] as i32 + 40
}

/// The longest run of consecutive pixels in `row` for which `f` holds, as
/// `(start, length)`.
fn longest_run(row: &[[u8; 3]], f: impl Fn([u8; 3]) -> bool) -> (usize, usize) {
    let (mut best, mut start) = ((0, 0), None);
    for (i, &c) in row.iter().chain(std::iter::once(&[0, 0, 0])).enumerate() {
        match (f(c) && i < row.len(), start) {
            (true, None) => start = Some(i),
            (false, Some(s)) => {
                if i - s > best.1 {
                    best = (s, i - s);
                }
                start = None;
            }
            _ => {}
        }
    }
    best
}

#[test]
fn red_left_blue_right() {
    let dir = tempfile::tempdir().unwrap();
    let p = out(dir.path(), "field_halves.png");
    let pos = lattice([0.0, 0.0], [4.0, 2.0], 0.02, |_| false);
    let vals: Vec<f64> = pos
        .iter()
        .map(|p| if p[0] < 2.0 { 1.0 } else { -1.0 })
        .collect();
    let image = FieldImage {
        title: "Two halves".into(),
        x_label: "x / D".into(),
        y_label: "y / D".into(),
        label: "value".into(),
        positions: &pos,
        values: &vals,
        spacing: 0.02,
        window: ([0.0, 0.0], [4.0, 2.0]),
        ..Default::default()
    };
    field_image(&p, &image).unwrap();
    let px = decode(&p);
    let w = WIDTH as usize;
    for frac in [0.35, 0.5, 0.65] {
        let y = (frac * f64::from(HEIGHT)) as usize;
        let row = &px[y * w..(y + 1) * w];
        let (r0, rn) = longest_run(row, reddish);
        let (b0, bn) = longest_run(row, bluish);
        assert!(rn > 200 && bn > 200, "row {y}: red {rn} px, blue {bn} px");
        assert!(
            r0 + rn <= b0 + 3,
            "row {y}: red {r0}+{rn} not left of blue {b0}"
        );
        // The two halves are equally wide (equal scaling, no gap between).
        assert!(rn.abs_diff(bn) <= 4, "row {y}: red {rn} px, blue {bn} px");
        assert!(b0 - (r0 + rn) <= 3);
    }
    if std::env::var_os("DELFIN_IO_PREVIEW_DIR").is_none() {
        let names: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
        assert_eq!(names.len(), 1, "temporary files left behind");
    }
}

/// A cylinder of diameter 1 at the origin with a wake of alternating vortices.
fn cylinder(outlines: bool) -> (Vec<[f64; 2]>, Vec<f64>, FieldImage<'static>) {
    let dx = 0.02;
    let pos = lattice([-2.0, -2.0], [8.0, 2.0], dx, |p| p[0].hypot(p[1]) < 0.5);
    let vals = pos
        .iter()
        .map(|p| {
            let shear = 4.0 * p[1] * (-(p[0].hypot(p[1]) - 0.5).powi(2) * 20.0).exp();
            let wake: f64 = (0..6)
                .map(|k| {
                    let (cx, cy) = (1.2 + 1.1 * k as f64, if k % 2 == 0 { 0.35 } else { -0.35 });
                    let s = if k % 2 == 0 { -3.0 } else { 3.0 };
                    s * (-((p[0] - cx).powi(2) + (p[1] - cy).powi(2)) * 8.0).exp()
                })
                .sum();
            -shear + wake
        })
        .collect();
    let circle: Vec<[f64; 2]> = (0..256)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / 256.0;
            [0.5 * a.cos(), 0.5 * a.sin()]
        })
        .collect();
    let image = FieldImage {
        title: "Towed cylinder, Re = 100".into(),
        x_label: "x / D".into(),
        y_label: "y / D".into(),
        label: "vorticity ω D/U".into(),
        spacing: dx,
        window: ([-1.5, -1.5], [6.0, 1.5]),
        outlines: if outlines { vec![circle] } else { Vec::new() },
        ..Default::default()
    };
    (pos, vals, image)
}

#[test]
fn outline_is_drawn() {
    let dir = tempfile::tempdir().unwrap();
    let (pos, vals, image) = cylinder(true);
    let with = FieldImage {
        positions: &pos,
        values: &vals,
        ..image
    };
    let without = FieldImage {
        outlines: Vec::new(),
        ..with.clone()
    };
    let (a, b) = (
        out(dir.path(), "field_cylinder.png"),
        dir.path().join("plain.png"),
    );
    field_image(&a, &with).unwrap();
    field_image(&b, &without).unwrap();
    let (pa, pb) = (decode(&a), decode(&b));
    let w = WIDTH as usize;
    let dark: Vec<(usize, usize)> = (0..pa.len())
        .filter(|&k| pa[k] != pb[k] && pa[k].iter().map(|&c| u32::from(c)).sum::<u32>() < 200)
        .map(|k| (k % w, k / w))
        .collect();
    assert!(dark.len() > 300, "{} dark pixels", dark.len());
    let (x0, x1) = (
        dark.iter().map(|d| d.0).min().unwrap(),
        dark.iter().map(|d| d.0).max().unwrap(),
    );
    let (y0, y1) = (
        dark.iter().map(|d| d.1).min().unwrap(),
        dark.iter().map(|d| d.1).max().unwrap(),
    );
    // A circle stays a circle: equal scaling in x and y.
    let (bw, bh) = (x1 - x0, y1 - y0);
    assert!(bw > 60 && bw.abs_diff(bh) <= 3, "outline box {bw} × {bh}");
    // A ring: the middle of the circle is not dark, and is background (no particles).
    let (cx, cy) = ((x0 + x1) / 2, (y0 + y1) / 2);
    assert!(!dark.contains(&(cx, cy)));
    let centre = pa[cy * w + cx];
    assert!(
        centre[0] == centre[1] && centre[1] == centre[2] && centre[0] > 150,
        "{centre:?}"
    );
    // Points all around the ring are dark.
    let r = (bw + bh) as f64 / 4.0;
    for k in 0..16 {
        let t = std::f64::consts::TAU * k as f64 / 16.0;
        let (x, y) = (cx as f64 + r * t.cos(), cy as f64 + r * t.sin());
        let near = dark
            .iter()
            .any(|d| (d.0 as f64 - x).abs() <= 2.0 && (d.1 as f64 - y).abs() <= 2.0);
        assert!(near, "no outline near ({x:.0}, {y:.0})");
    }
}

#[test]
fn bad_input_is_an_error() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("bad.png");
    let pos = [[0.0, 0.0], [1.0, 1.0]];
    let vals = [1.0, 2.0];
    let good = FieldImage {
        positions: &pos,
        values: &vals,
        spacing: 0.1,
        window: ([0.0, 0.0], [1.0, 1.0]),
        ..Default::default()
    };
    let cases = [
        FieldImage {
            positions: &[],
            values: &[],
            ..good.clone()
        },
        FieldImage {
            values: &vals[..1],
            ..good.clone()
        },
        FieldImage {
            window: ([0.0, 0.0], [1.0, 0.0]),
            ..good.clone()
        },
        FieldImage {
            window: ([0.0, 0.0], [0.0, 0.0]),
            ..good.clone()
        },
        FieldImage {
            window: ([0.0, 0.0], [f64::NAN, 1.0]),
            ..good.clone()
        },
        FieldImage {
            spacing: 0.0,
            ..good.clone()
        },
        FieldImage {
            range: Some((1.0, -1.0)),
            ..good.clone()
        },
        FieldImage::default(),
    ];
    for (i, c) in cases.iter().enumerate() {
        match field_image(&p, c) {
            Err(PlotError::Input(_)) => {}
            other => panic!("case {i}: {other:?}"),
        }
    }
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
    // Non-finite values and a window without particles still draw.
    let odd = [f64::NAN, f64::INFINITY];
    field_image(
        &p,
        &FieldImage {
            values: &odd,
            ..good.clone()
        },
    )
    .unwrap();
    let far = FieldImage {
        window: ([5.0, 5.0], [6.0, 7.0]),
        ..good
    };
    field_image(&p, &far).unwrap();
    decode(&p);
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
}

#[test]
fn a_million_particles_render_quickly() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("million.png");
    let pos = lattice([0.0, 0.0], [2.0, 2.0], 0.002, |_| false);
    assert_eq!(pos.len(), 1_000_000);
    let vals: Vec<f64> = pos
        .iter()
        .map(|p| (5.0 * p[0]).sin() * (3.0 * p[1]).cos())
        .collect();
    let image = FieldImage {
        positions: &pos,
        values: &vals,
        spacing: 0.002,
        window: ([0.0, 0.0], [2.0, 2.0]),
        ..Default::default()
    };
    let t = std::time::Instant::now();
    field_image(&p, &image).unwrap();
    let secs = t.elapsed().as_secs_f64();
    eprintln!("10⁶ particles: {secs:.3} s");
    // Generous: shared test machines; a per-pixel search would take minutes.
    assert!(secs < 10.0, "{secs} s");
    decode(&p);
}

#[test]
fn a_masked_outline_leaves_its_inside_as_background_and_nothing_else_changes() {
    let dir = tempfile::tempdir().unwrap();
    // particles everywhere, inside the circle too (a body's own particles)
    let (_, _, image) = cylinder(true);
    let pos = lattice([-2.0, -2.0], [8.0, 2.0], 0.02, |_| false);
    let vals: Vec<f64> = pos.iter().map(|p| 1.0 + p[1]).collect();
    let plain = FieldImage {
        positions: &pos,
        values: &vals,
        range: Some((0.0, 2.0)),
        ..image
    };
    let masked = FieldImage {
        masked: true,
        ..plain.clone()
    };
    let (a, b) = (
        out(dir.path(), "field_masked.png"),
        dir.path().join("plain.png"),
    );
    field_image(&a, &masked).unwrap();
    field_image(&b, &plain).unwrap();
    let (pa, pb) = (decode(&a), decode(&b));
    let w = WIDTH as usize;
    let changed: Vec<(usize, usize)> = (0..pa.len())
        .filter(|&k| pa[k] != pb[k])
        .map(|k| (k % w, k / w))
        .collect();
    // the disc's inside (diameter 1 of the window's 3 in y: about a third of the plot's
    // height across) turned background, and nothing else changed
    assert!(changed.len() > 5000, "{} pixels changed", changed.len());
    // every changed pixel is background, or the outline's anti-aliased stroke over it
    // (a grey between black and background); most are background
    let background = [215, 215, 215];
    let mut plain_background = 0;
    for &(x, y) in &changed {
        let c = pa[y * w + x];
        assert!(
            c[0] == c[1] && c[1] == c[2] && c[0] <= 215,
            "pixel ({x}, {y}): {c:?}"
        );
        plain_background += usize::from(c == background);
    }
    assert!(
        10 * plain_background > 9 * changed.len(),
        "{plain_background} of {}",
        changed.len()
    );
    let (x0, x1) = (
        changed.iter().map(|c| c.0).min().unwrap(),
        changed.iter().map(|c| c.0).max().unwrap(),
    );
    let (y0, y1) = (
        changed.iter().map(|c| c.1).min().unwrap(),
        changed.iter().map(|c| c.1).max().unwrap(),
    );
    // a disc: as wide as high
    assert!((x1 - x0).abs_diff(y1 - y0) <= 3, "{}×{}", x1 - x0, y1 - y0);
}
