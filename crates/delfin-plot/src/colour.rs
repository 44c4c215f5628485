//! The colour maps of field pictures: a diverging map (blue, near white, red) for signed
//! fields such as vorticity, and a sequential one (dark violet through teal to yellow, after
//! matplotlib's viridis, van der Walt & Smith 2015) for fields of one sign such as FTLE.

use plotters::style::RGBColor;

/// Which colour map a field picture uses.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum ColourMap {
    /// Blue (low) through near white to red (high); the default range is symmetric about 0.
    #[default]
    Diverging,
    /// Dark violet (low) through teal to yellow (high); the default range runs from the 1st
    /// to the 99th percentile.
    Sequential,
}

/// Ends and middle of the diverging map.
const DIVERGING: [(f64, f64, f64); 3] = [
    (59.0, 76.0, 192.0),
    (247.0, 247.0, 247.0),
    (180.0, 4.0, 38.0),
];

/// Five evenly spaced colours of viridis.
const SEQUENTIAL: [(f64, f64, f64); 5] = [
    (68.0, 1.0, 84.0),
    (59.0, 82.0, 139.0),
    (33.0, 145.0, 140.0),
    (94.0, 201.0, 98.0),
    (253.0, 231.0, 37.0),
];

impl ColourMap {
    /// The colour of `v` on the map over `lo..hi` (clamped).
    pub(crate) fn colour(self, v: f64, (lo, hi): (f64, f64)) -> RGBColor {
        let stops: &[(f64, f64, f64)] = match self {
            ColourMap::Diverging => &DIVERGING,
            ColourMap::Sequential => &SEQUENTIAL,
        };
        let segments = (stops.len() - 1) as f64;
        let t = ((v - lo) / (hi - lo)).clamp(0.0, 1.0) * segments;
        let k = (t.floor() as usize).min(stops.len() - 2);
        let (a, b, s) = (stops[k], stops[k + 1], t - k as f64);
        let mix = |x: f64, y: f64| (x + (y - x) * s).round() as u8;
        RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
    }

    /// The default range of the finite `values`: ±(99th percentile of |value|) for the
    /// diverging map, the 1st to the 99th percentile for the sequential one; (−1, 1) or
    /// (0, 1) when that range is empty.
    pub(crate) fn range(self, mut values: Vec<f64>) -> (f64, f64) {
        values.retain(|v| v.is_finite());
        let percentile = |v: &mut Vec<f64>, p: f64| {
            let k = ((p * v.len() as f64).ceil() as usize).clamp(1, v.len()) - 1;
            *v.select_nth_unstable_by(k, f64::total_cmp).1
        };
        match self {
            ColourMap::Diverging => {
                let mut mags: Vec<f64> = values.iter().map(|v| v.abs()).collect();
                if mags.is_empty() {
                    return (-1.0, 1.0);
                }
                let mut m = percentile(&mut mags, 0.99);
                if m == 0.0 {
                    m = mags.iter().copied().fold(0.0, f64::max);
                }
                if m > 0.0 && m.is_finite() {
                    (-m, m)
                } else {
                    (-1.0, 1.0)
                }
            }
            ColourMap::Sequential => {
                if values.is_empty() {
                    return (0.0, 1.0);
                }
                let lo = percentile(&mut values, 0.01);
                let hi = percentile(&mut values, 0.99);
                if hi > lo {
                    (lo, hi)
                } else {
                    (lo, lo + 1.0)
                }
            }
        }
    }
}
