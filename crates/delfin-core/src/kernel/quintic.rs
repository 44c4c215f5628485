//! Quintic spline (Morris, Fox & Zhu 1997; PySPH's `QuinticSpline`), support 3h.
//! W(q) = σ[(3−q)⁵₊ − 6(2−q)⁵₊ + 15(1−q)⁵₊]; σ = 7/(478π h²) in 2D, 1/(120π h³) in 3D.

use super::{norm_for, Kernel};
use crate::wide::Wide;
use std::f64::consts::PI;

/// Quintic spline kernel with support 3h.
#[derive(Debug, Clone, Copy, Default)]
pub struct QuinticSpline;

impl<const D: usize> Kernel<D> for QuinticSpline {
    const SUPPORT: f64 = 3.0;
    const NAME: &'static str = "quintic-spline";

    #[inline(always)]
    fn sigma(h: f64) -> f64 {
        norm_for::<D>(1.0 / 120.0, 7.0 / (478.0 * PI), 1.0 / (120.0 * PI), h)
    }

    #[inline(always)]
    fn value_and_derivative(r: f64, h: f64) -> (f64, f64) {
        let q = r / h;
        let a = (3.0 - q).max(0.0);
        let b = (2.0 - q).max(0.0);
        let c = (1.0 - q).max(0.0);
        let (a2, b2, c2) = (a * a, b * b, c * c);
        let (a4, b4, c4) = (a2 * a2, b2 * b2, c2 * c2);
        let s = <Self as Kernel<D>>::sigma(h);
        let w = s * (a4 * a - 6.0 * b4 * b + 15.0 * c4 * c);
        let dw = -5.0 * s * (a4 - 6.0 * b4 + 15.0 * c4) / h;
        (w, dw)
    }

    #[inline(always)]
    fn value_and_factor_wide<V: Wide>(r: V, h: f64) -> (V, V) {
        let zero = V::splat(0.0);
        let q = r / V::splat(h);
        let a = (V::splat(3.0) - q).max(zero);
        let b = (V::splat(2.0) - q).max(zero);
        let c = (V::splat(1.0) - q).max(zero);
        let (a2, b2, c2) = (a * a, b * b, c * c);
        let (a4, b4, c4) = (a2 * a2, b2 * b2, c2 * c2);
        let s = <Self as Kernel<D>>::sigma(h);
        let (six, fifteen) = (V::splat(6.0), V::splat(15.0));
        let w = V::splat(s) * (a4 * a - six * b4 * b + fifteen * c4 * c);
        let dw = V::splat(-5.0 * s) * (a4 - six * b4 + fifteen * c4) / V::splat(h);
        (w, dw / r.max(V::splat(f64::MIN_POSITIVE)))
    }
}
