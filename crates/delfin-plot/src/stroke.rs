//! Thick (and dashed) polylines drawn segment by segment with round joins.
//!
//! plotters turns a thick path into one polygon with mitred corners, which
//! sprouts long spikes where a noisy line turns sharply back on itself. Drawing
//! each segment as its own quadrilateral with a round cap at every vertex has
//! no such problem.

use crate::render::Area;
use crate::PlotError;
use plotters::prelude::*;

/// Draws the polyline through the pixel points `pts` with stroke `width`
/// (pixels) in `colour`, dashed as `(on, off)` pixel lengths if given.
pub(super) fn stroke(
    root: &Area,
    pts: &[(i32, i32)],
    width: f64,
    colour: RGBColor,
    dash: Option<(f64, f64)>,
) -> Result<(), PlotError> {
    let pts: Vec<(f64, f64)> = pts
        .iter()
        .map(|&(x, y)| (f64::from(x), f64::from(y)))
        .collect();
    match dash {
        None => solid(root, &pts, width, colour),
        Some((on, off)) => {
            for piece in dashes(&pts, on, off) {
                solid(root, &piece, width, colour)?;
            }
            Ok(())
        }
    }
}

/// Draws a solid polyline.
fn solid(root: &Area, pts: &[(f64, f64)], width: f64, colour: RGBColor) -> Result<(), PlotError> {
    let h = width / 2.0;
    let style = colour.filled();
    let round = |p: (f64, f64)| (p.0.round() as i32, p.1.round() as i32);
    for w in pts.windows(2) {
        let (a, b) = (w[0], w[1]);
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let len = dx.hypot(dy);
        if len < 1e-9 {
            continue;
        }
        let (nx, ny) = (-dy / len * h, dx / len * h);
        let quad = vec![
            round((a.0 + nx, a.1 + ny)),
            round((b.0 + nx, b.1 + ny)),
            round((b.0 - nx, b.1 - ny)),
            round((a.0 - nx, a.1 - ny)),
        ];
        root.draw(&Polygon::new(quad, style))?;
    }
    let r = h.round().max(1.0) as i32;
    for &p in pts {
        root.draw(&Circle::new(round(p), r, style))?;
    }
    Ok(())
}

/// Splits a polyline into its dashes: `on` pixels drawn, `off` pixels left out,
/// continuing across vertices.
fn dashes(pts: &[(f64, f64)], on: f64, off: f64) -> Vec<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    let mut current = Vec::new();
    let (mut drawing, mut left) = (true, on);
    if let Some(&first) = pts.first() {
        current.push(first);
    }
    for w in pts.windows(2) {
        let (mut a, b) = (w[0], w[1]);
        let mut len = (b.0 - a.0).hypot(b.1 - a.1);
        while len > left {
            let t = left / len;
            a = (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1));
            len -= left;
            if drawing {
                current.push(a);
                out.push(std::mem::take(&mut current));
            } else {
                current = vec![a];
            }
            drawing = !drawing;
            left = if drawing { on } else { off };
        }
        left -= len;
        if drawing {
            current.push(b);
        }
    }
    if drawing && current.len() > 1 {
        out.push(current);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::dashes;

    #[test]
    fn dashes_follow_the_line() {
        let d = dashes(&[(0.0, 0.0), (25.0, 0.0)], 5.0, 5.0);
        let spans: Vec<(f64, f64)> = d.iter().map(|p| (p[0].0, p[p.len() - 1].0)).collect();
        assert_eq!(spans, vec![(0.0, 5.0), (10.0, 15.0), (20.0, 25.0)]);
        // A dash continues around a corner.
        let d = dashes(&[(0.0, 0.0), (3.0, 0.0), (3.0, 10.0)], 5.0, 5.0);
        assert_eq!(d[0], vec![(0.0, 0.0), (3.0, 0.0), (3.0, 2.0)]);
        assert!(dashes(&[], 5.0, 5.0).is_empty());
    }
}
