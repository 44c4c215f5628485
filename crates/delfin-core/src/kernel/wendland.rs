//! Wendland C2 kernel (Wendland 1995; the δ⁺-SPH default with h = 2Δx, Sun et al. 2017 §2).
//! W(q) = σ (1 − q/2)⁴ (2q + 1) on q = r/h ∈ [0, 2]; σ = 7/(4π h²) in 2D, 21/(16π h³) in 3D.

use super::{norm_for, Kernel};
use crate::wide::Wide;
use std::f64::consts::PI;

/// Wendland C2 kernel with support 2h.
#[derive(Debug, Clone, Copy, Default)]
pub struct WendlandC2;

impl<const D: usize> Kernel<D> for WendlandC2 {
    const SUPPORT: f64 = 2.0;
    const NAME: &'static str = "wendland-c2";

    #[inline(always)]
    fn sigma(h: f64) -> f64 {
        norm_for::<D>(3.0 / 4.0, 7.0 / (4.0 * PI), 21.0 / (16.0 * PI), h)
    }

    #[inline(always)]
    fn value_and_derivative(r: f64, h: f64) -> (f64, f64) {
        let q = r / h;
        let t = (1.0 - 0.5 * q).max(0.0);
        let t3 = t * t * t;
        let s = <Self as Kernel<D>>::sigma(h);
        // dW/dq = −5 q σ (1 − q/2)³
        (s * t3 * t * (2.0 * q + 1.0), -5.0 * q * s * t3 / h)
    }

    /// F = (dW/dr)/r = −5 σ (1 − q/2)³ / h², with no division in the pair loop: 1/h and the
    /// constant −5σ/h² are loop invariants the compiler hoists.
    #[inline(always)]
    fn value_and_factor(r: f64, h: f64) -> (f64, f64) {
        let inv_h = 1.0 / h;
        let q = r * inv_h;
        let t = (1.0 - 0.5 * q).max(0.0);
        let t3 = t * t * t;
        let s = <Self as Kernel<D>>::sigma(h);
        let c = -5.0 * s * inv_h * inv_h;
        (s * t3 * t * (2.0 * q + 1.0), c * t3)
    }

    #[inline(always)]
    fn value_and_factor_wide<V: Wide>(r: V, h: f64) -> (V, V) {
        let inv_h = 1.0 / h;
        let q = r * V::splat(inv_h);
        let t = (V::splat(1.0) - V::splat(0.5) * q).max(V::splat(0.0));
        let t3 = t * t * t;
        let s = <Self as Kernel<D>>::sigma(h);
        let c = -5.0 * s * inv_h * inv_h;
        (
            V::splat(s) * t3 * t * (V::splat(2.0) * q + V::splat(1.0)),
            V::splat(c) * t3,
        )
    }
}
