//! A plotters axis (linear or logarithmic) with our own tick placement and
//! labels: "nice" 1-2-5 steps on linear axes, powers of ten on log axes.

use crate::format::{log_tick, LinearTicks};
use plotters::coord::ranged1d::{KeyPointHint, NoDefaultFormatting, Ranged, ValueFormatter};
use std::ops::Range;

/// Maximum number of labelled ticks on an axis.
const MAX_TICKS: usize = 8;

/// One axis: its range, scale and ticks.
#[derive(Debug, Clone)]
pub(super) struct Axis {
    lo: f64,
    hi: f64,
    log: bool,
    major: Vec<f64>,
    minor: Vec<f64>,
    labels: LinearTicks,
    /// Draw no tick labels (e.g. the category axis of a bar chart).
    pub(super) hide_labels: bool,
}

impl Axis {
    /// A linear axis over `lo..hi` (`lo < hi`).
    pub(super) fn linear(lo: f64, hi: f64) -> Self {
        // The finest 1-2-5 step that gives at most MAX_TICKS ticks.
        let count = |step: f64| (hi / step).floor() - (lo / step).ceil() + 1.0;
        let major = if (hi - lo).is_finite() && hi > lo {
            let mut step = nice_step((hi - lo) / MAX_TICKS as f64);
            while count(step) > MAX_TICKS as f64 {
                step = nice_step(step * 1.5);
            }
            multiples(lo, hi, step)
        } else {
            Vec::new() // degenerate range: no ticks rather than a runaway loop
        };
        let labels = LinearTicks::new(&major);
        Self {
            lo,
            hi,
            log: false,
            major,
            minor: Vec::new(),
            labels,
            hide_labels: false,
        }
    }

    /// The axis of `n` categories centred on 0, 1, …, n − 1, without ticks.
    pub(super) fn categories(n: usize) -> Self {
        let mut a = Self::linear(-0.5, n.max(1) as f64 - 0.5);
        a.major.clear();
        a.minor.clear();
        a.hide_labels = true;
        a
    }

    /// A logarithmic axis over `lo..hi` (`0 < lo < hi`).
    pub(super) fn log(lo: f64, hi: f64) -> Self {
        let decades = (hi / lo).log10();
        let (e0, e1) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
        let sets: [&[f64]; 3] = [
            &[1.0],
            &[1.0, 2.0, 5.0],
            &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0],
        ];
        let stride = ((decades / MAX_TICKS as f64).ceil() as i32).max(1);
        let inside = |v: &f64| *v >= lo * (1.0 - 1e-9) && *v <= hi * (1.0 + 1e-9);
        // Decades only, unless that labels fewer than three ticks.
        let (mut major, mut minor) = (Vec::new(), Vec::new());
        for mantissas in sets {
            major.clear();
            minor.clear();
            for e in e0..=e1 {
                let base = 10f64.powi(e);
                if e.rem_euclid(stride) == 0 {
                    major.extend(mantissas.iter().map(|m| m * base).filter(inside));
                } else {
                    minor.push(base);
                }
                if stride == 1 {
                    minor.extend((2..10).map(|m| f64::from(m) * base).filter(inside));
                }
            }
            if major.len() >= 3 || stride > 1 {
                break;
            }
        }
        minor.retain(|v| inside(v) && !major.iter().any(|m| (m - v).abs() <= 1e-9 * v));
        let labels = LinearTicks::new(&[]);
        Self {
            lo,
            hi,
            log: true,
            major,
            minor,
            labels,
            hide_labels: false,
        }
    }

    /// Position of `v` along the axis as a fraction of its length (0 at `lo`).
    pub(super) fn fraction(&self, v: f64) -> f64 {
        if self.log {
            (v.log10() - self.lo.log10()) / (self.hi.log10() - self.lo.log10())
        } else {
            (v - self.lo) / (self.hi - self.lo)
        }
    }

    /// Whether `v` can be drawn on this axis at all.
    pub(super) fn accepts(&self, v: f64) -> bool {
        v.is_finite() && (!self.log || v > 0.0)
    }

    /// The lower end of the axis.
    pub(super) fn lo(&self) -> f64 {
        self.lo
    }

    /// The text of the tick label at `v`.
    pub(super) fn label(&self, v: f64) -> String {
        if self.hide_labels {
            String::new()
        } else if self.log {
            log_tick(v)
        } else {
            self.labels.label(v)
        }
    }
}

/// The smallest 1, 2 or 5 × 10ⁿ at least `raw`.
fn nice_step(raw: f64) -> f64 {
    if !(raw.is_finite() && raw > 0.0) {
        return 1.0;
    }
    let mag = 10f64.powf(raw.log10().floor());
    let norm = raw / mag;
    let m = [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .find(|m| norm <= m * (1.0 + 1e-9))
        .unwrap_or(10.0);
    m * mag
}

/// The multiples of `step` within `lo..=hi`.
fn multiples(lo: f64, hi: f64, step: f64) -> Vec<f64> {
    let first = (lo / step - 1e-9).ceil() as i64;
    let last = (hi / step + 1e-9).floor() as i64;
    (first..=last).map(|k| k as f64 * step).collect()
}

impl Ranged for Axis {
    type FormatOption = NoDefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        let f = self.fraction(*value);
        let f = if f.is_nan() {
            -10.0
        } else {
            f.clamp(-10.0, 11.0)
        };
        limit.0 + (f64::from(limit.1 - limit.0) * f + 1e-3).floor() as i32
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            let mut all = self.minor.clone();
            all.extend_from_slice(&self.major);
            all
        } else {
            self.major.clone()
        }
    }

    fn range(&self) -> Range<f64> {
        self.lo..self.hi
    }
}

impl ValueFormatter<f64> for Axis {
    fn format_ext(&self, value: &f64) -> String {
        self.label(*value)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_ticks_are_nice() {
        let a = Axis::linear(-0.04, 1.04);
        assert_eq!(a.major, vec![0.0, 0.2, 0.4, 0.6000000000000001, 0.8, 1.0]);
        assert_eq!(a.label(0.6000000000000001), "0.6");
        let b = Axis::linear(0.0, 3.3);
        assert_eq!(b.major.len(), 7, "{:?}", b.major);
        assert!(Axis::linear(-1e308, 1e308).major.is_empty());
        for (lo, hi) in [
            (0.0, 1e-9),
            (-7.0, 7.0),
            (1e6, 1e6 + 1.0),
            (0.0, 9.9),
            (-1e300, 1e300),
        ] {
            let n = Axis::linear(lo, hi).major.len();
            assert!((4..=MAX_TICKS).contains(&n), "{lo}..{hi}: {n} ticks");
        }
        assert_eq!(nice_step(0.3), 0.5);
        assert_eq!(nice_step(1.0), 1.0);
    }

    #[test]
    fn log_ticks_are_decades() {
        let a = Axis::log(3e-7, 2.0);
        assert_eq!(a.major.len(), 7);
        assert_eq!(a.label(1e-3), "10⁻³");
        let wide = Axis::log(1e-20, 1.0);
        assert!(wide.major.len() <= MAX_TICKS);
        let mid = Axis::log(2e-4, 0.08);
        assert_eq!(mid.major.len(), 8, "{:?}", mid.major);
        let narrow = Axis::log(2.0, 8.0);
        assert!(narrow.major.len() >= 3, "{:?}", narrow.major);
        assert!((a.fraction(2.0) - 1.0).abs() < 1e-12);
    }
}
