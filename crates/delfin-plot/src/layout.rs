//! Axis ranges from data, and where to put the legend.

/// A corner of the plot area.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Corner {
    UpperRight,
    UpperLeft,
    LowerRight,
    LowerLeft,
}

impl Corner {
    /// Top-left pixel of a `w` × `h` box in this corner of a `pw` × `ph` area,
    /// `inset` pixels from its edges.
    pub(super) fn origin(self, (w, h): (i32, i32), (pw, ph): (i32, i32), inset: i32) -> (i32, i32) {
        let left = matches!(self, Corner::UpperLeft | Corner::LowerLeft);
        let top = matches!(self, Corner::UpperLeft | Corner::UpperRight);
        (
            if left { inset } else { pw - w - inset },
            if top { inset } else { ph - h - inset },
        )
    }
}

/// A padded linear range covering the finite `values` (`(0, 1)` if none).
pub(super) fn linear_range(values: impl Iterator<Item = f64>, pad: f64) -> (f64, f64) {
    let (lo, hi) = min_max(values.filter(|v| v.is_finite()));
    match (lo, hi) {
        (Some(lo), Some(hi)) if hi > lo => {
            let d = (hi - lo) * pad;
            (lo - d, hi + d)
        }
        (Some(v), Some(_)) if v != 0.0 => (v - 0.1 * v.abs(), v + 0.1 * v.abs()),
        (Some(_), Some(_)) => (-1.0, 1.0),
        _ => (0.0, 1.0),
    }
}

/// A logarithmic range covering the positive finite `values`, padded by `pad`
/// of its width in log space and widened to 1, 2 or 5 × 10ⁿ at both ends
/// (`(1, 10)` if there are no positive values).
pub(super) fn log_range(values: impl Iterator<Item = f64>, pad: f64) -> (f64, f64) {
    let (lo, hi) = min_max(values.filter(|v| v.is_finite() && *v > 0.0));
    let (Some(lo), Some(hi)) = (lo, hi) else {
        return (1.0, 10.0);
    };
    let (l0, l1) = (lo.log10(), hi.log10());
    let d = ((l1 - l0) * pad).max(0.02);
    (snap_down(10f64.powf(l0 - d)), snap_up(10f64.powf(l1 + d)))
}

fn min_max(values: impl Iterator<Item = f64>) -> (Option<f64>, Option<f64>) {
    values.fold((None, None), |(lo, hi), v| {
        (
            Some(lo.map_or(v, |l: f64| l.min(v))),
            Some(hi.map_or(v, |h: f64| h.max(v))),
        )
    })
}

/// The largest 1, 2 or 5 × 10ⁿ not above `v` (`v > 0`).
fn snap_down(v: f64) -> f64 {
    let base = 10f64.powf(v.log10().floor());
    let m = [5.0, 2.0, 1.0]
        .into_iter()
        .find(|m| m * base <= v * (1.0 + 1e-12))
        .unwrap_or(1.0);
    m * base
}

/// The smallest 1, 2 or 5 × 10ⁿ not below `v` (`v > 0`).
fn snap_up(v: f64) -> f64 {
    let base = 10f64.powf(v.log10().floor());
    let m = [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .find(|m| m * base >= v * (1.0 - 1e-12))
        .unwrap_or(10.0);
    m * base
}

/// Picks the plot corner whose legend box (`w` × `h` as fractions of the plot
/// area) would cover the fewest of the given points (fractions of the plot
/// area, y upwards). Ties prefer upper right, upper left, lower right, lower left.
pub(super) fn legend_corner(points: &[(f64, f64)], w: f64, h: f64) -> Corner {
    let corners = [
        (Corner::UpperRight, 1.0 - w, 1.0 - h),
        (Corner::UpperLeft, 0.0, 1.0 - h),
        (Corner::LowerRight, 1.0 - w, 0.0),
        (Corner::LowerLeft, 0.0, 0.0),
    ];
    let margin = 0.02;
    let mut best = (usize::MAX, Corner::UpperRight);
    for (pos, x0, y0) in corners {
        let covered = points
            .iter()
            .filter(|(x, y)| {
                *x >= x0 - margin
                    && *x <= x0 + w + margin
                    && *y >= y0 - margin
                    && *y <= y0 + h + margin
            })
            .count();
        if covered < best.0 {
            best = (covered, pos);
        }
    }
    best.1
}

/// Reduces a long polyline to at most four points per pixel column (first,
/// lowest, highest and last, in their original order), which draws the same
/// picture much faster. `column` maps a point to its pixel column.
pub(super) fn decimate(
    run: Vec<(f64, f64)>,
    columns: usize,
    column: impl Fn(f64) -> i64,
) -> Vec<(f64, f64)> {
    if run.len() <= 4 * columns {
        return run;
    }
    let mut out = Vec::with_capacity(4 * columns);
    let mut i = 0;
    while i < run.len() {
        let c = column(run[i].0);
        let mut j = i;
        let (mut lo, mut hi) = (i, i);
        while j + 1 < run.len() && column(run[j + 1].0) == c {
            j += 1;
            if run[j].1 < run[lo].1 {
                lo = j;
            }
            if run[j].1 > run[hi].1 {
                hi = j;
            }
        }
        let mut keep = [i, lo, hi, j];
        keep.sort_unstable();
        let mut last = None;
        for k in keep {
            if last != Some(k) {
                out.push(run[k]);
                last = Some(k);
            }
        }
        i = j + 1;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges() {
        assert_eq!(linear_range([0.0, 10.0].into_iter(), 0.05), (-0.5, 10.5));
        assert_eq!(linear_range([f64::NAN].into_iter(), 0.05), (0.0, 1.0));
        assert_eq!(linear_range([2.0, 2.0].into_iter(), 0.05), (1.8, 2.2));
        assert_eq!(linear_range([0.0].into_iter(), 0.05), (-1.0, 1.0));
        let (lo, hi) = log_range([-1.0, 0.0, 1e-6, 0.3].into_iter(), 0.03);
        assert_eq!((lo, hi), (5e-7, 0.5));
        assert_eq!(log_range([0.0].into_iter(), 0.03), (1.0, 10.0));
        let (lo, hi) = log_range([3.0, 3.0].into_iter(), 0.03);
        assert!(lo < 3.0 && hi > 3.0);
    }

    #[test]
    fn decimation_keeps_extremes_per_column() {
        let run: Vec<(f64, f64)> = (0..1000)
            .map(|i| (i as f64 / 1000.0, ((i * 37) % 101) as f64))
            .collect();
        let short = decimate(run.clone(), 10, |x| (x * 10.0).floor() as i64);
        assert!(short.len() <= 40);
        assert_eq!(short.first(), run.first());
        assert_eq!(short.last(), run.last());
        let max = |v: &[(f64, f64)]| v.iter().map(|p| p.1).fold(f64::MIN, f64::max);
        assert_eq!(max(&short), max(&run));
        assert!(short.windows(2).all(|w| w[0].0 <= w[1].0));
        assert_eq!(decimate(run[..30].to_vec(), 10, |x| x as i64).len(), 30);
    }

    #[test]
    fn legend_avoids_data() {
        // Data along the top edge: legend must go to a lower corner.
        let pts: Vec<_> = (0..=100).map(|i| (i as f64 / 100.0, 0.95)).collect();
        let pos = legend_corner(&pts, 0.3, 0.2);
        assert_eq!(pos, Corner::LowerRight);
        assert_eq!(Corner::LowerRight.origin((10, 5), (100, 50), 3), (87, 42));
    }
}
