//! Cubic (M4) spline (Monaghan & Lattanzio 1985), support 2h.
//! W(q) = σ/4 [(2−q)³₊ − 4(1−q)³₊]; σ = 10/(7π h²) in 2D, 1/(π h³) in 3D.

use super::{norm_for, Kernel};
use std::f64::consts::PI;

/// Cubic spline kernel with support 2h.
#[derive(Debug, Clone, Copy, Default)]
pub struct CubicSpline;

impl<const D: usize> Kernel<D> for CubicSpline {
    const SUPPORT: f64 = 2.0;
    const NAME: &'static str = "cubic-spline";

    #[inline(always)]
    fn sigma(h: f64) -> f64 {
        norm_for::<D>(2.0 / 3.0, 10.0 / (7.0 * PI), 1.0 / PI, h)
    }

    #[inline(always)]
    fn value_and_derivative(r: f64, h: f64) -> (f64, f64) {
        let q = r / h;
        let a = (2.0 - q).max(0.0);
        let b = (1.0 - q).max(0.0);
        let s = <Self as Kernel<D>>::sigma(h);
        let w = 0.25 * s * (a * a * a - 4.0 * b * b * b);
        let dw = -0.75 * s * (a * a - 4.0 * b * b) / h;
        (w, dw)
    }
}
