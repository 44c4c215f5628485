//! Smoothing kernels (docs/theory.md §1): Wendland C2, quintic spline and cubic spline, each with
//! its 2D and 3D normalisation.
//!
//! Kernels are zero-sized types implementing [`Kernel`], so that the pair loops are
//! monomorphised over the kernel and the evaluation inlines to a few multiplications. All
//! three are written branch-free with clamped polynomial pieces, so a pair beyond the support
//! contributes exactly `0.0`.
//!
//! References: Wendland (1995), Adv. Comput. Math. 4:389; Morris, Fox & Zhu (1997) for the
//! quintic spline; Monaghan & Lattanzio (1985) for the cubic (M4) spline.

mod cubic;
mod quintic;
mod wendland;

pub use cubic::CubicSpline;
pub use quintic::QuinticSpline;
pub use wendland::WendlandC2;

use crate::vector::Vector;
use crate::wide::{Wide, MAX_LANES};

/// A radially symmetric smoothing kernel W(r, h) in `D` dimensions.
pub trait Kernel<const D: usize>: Copy + Default + Send + Sync + 'static {
    /// Support radius as a multiple of the smoothing length h.
    const SUPPORT: f64;
    /// Name used in configuration files and output.
    const NAME: &'static str;

    /// Normalisation constant σ_D / h^D.
    fn sigma(h: f64) -> f64;

    /// Kernel value W(r, h) and radial derivative dW/dr, for r ≥ 0.
    fn value_and_derivative(r: f64, h: f64) -> (f64, f64);

    /// Kernel value W(r, h) and gradient factor F = (dW/dr)/r, so that ∇_i W_ij = F r_ij; for
    /// r > 0 (at r = 0 the default returns F = 0, a kernel may return its limit instead).
    /// The pair loops call this; the default divides by r, a kernel whose derivative carries a
    /// factor r (Wendland C2) overrides it without the division.
    #[inline(always)]
    fn value_and_factor(r: f64, h: f64) -> (f64, f64) {
        let (w, dw) = Self::value_and_derivative(r, h);
        (w, dw / r.max(f64::MIN_POSITIVE))
    }

    /// [`value_and_factor`](Self::value_and_factor) for every lane of a vector path, lane for
    /// lane the same bits. The default evaluates the lanes one by one.
    #[inline(always)]
    fn value_and_factor_wide<V: Wide>(r: V, h: f64) -> (V, V) {
        let r = r.to_array();
        let (mut w, mut f) = ([0.0; MAX_LANES], [0.0; MAX_LANES]);
        for l in 0..2 * V::GROUP {
            (w[l], f[l]) = Self::value_and_factor(r[l], h);
        }
        (V::from_fn(|l| w[l]), V::from_fn(|l| f[l]))
    }

    /// Kernel value W(r, h).
    #[inline(always)]
    fn value(r: f64, h: f64) -> f64 {
        Self::value_and_derivative(r, h).0
    }

    /// Radial derivative dW/dr.
    #[inline(always)]
    fn derivative(r: f64, h: f64) -> f64 {
        Self::value_and_derivative(r, h).1
    }

    /// Gradient ∇_i W_ij = W'(r) r_ij / r, with `r_ij = r_i − r_j`; zero at r = 0.
    #[inline(always)]
    fn gradient(r_ij: &Vector<D>, r: f64, h: f64) -> Vector<D> {
        let d = Self::derivative(r, h);
        let f = if r > 0.0 { d / r } else { 0.0 };
        let mut g = *r_ij;
        for v in g.iter_mut() {
            *v *= f;
        }
        g
    }
}

/// Run-time choice of kernel, matched once outside the hot loops.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum KernelKind {
    /// Wendland C2, support 2h.
    WendlandC2,
    /// Quintic spline, support 3h.
    QuinticSpline,
    /// Cubic (M4) spline, support 2h.
    CubicSpline,
}

impl KernelKind {
    /// Support radius as a multiple of h.
    pub fn support(self) -> f64 {
        match self {
            KernelKind::WendlandC2 => 2.0,
            KernelKind::QuinticSpline => 3.0,
            KernelKind::CubicSpline => 2.0,
        }
    }

    /// The kernel's name.
    pub fn name(self) -> &'static str {
        match self {
            KernelKind::WendlandC2 => "wendland-c2",
            KernelKind::QuinticSpline => "quintic-spline",
            KernelKind::CubicSpline => "cubic-spline",
        }
    }
}

/// Normalisation factor with π for dimension `D`; `c2` and `c3` are σ·h^D in 2D and 3D.
#[inline(always)]
pub(crate) fn norm_for<const D: usize>(c1: f64, c2: f64, c3: f64, h: f64) -> f64 {
    match D {
        1 => c1 / h,
        2 => c2 / (h * h),
        _ => c3 / (h * h * h),
    }
}

#[cfg(test)]
mod tests;
