//! Two f64 lanes evaluated together: the pair loops take their neighbours two at a time.
//!
//! On x86-64 the lanes are one SSE2 register (SSE2 is part of the x86-64 baseline, so the
//! default generic build uses it: `sse2`); elsewhere (or with the `portable-lanes` feature)
//! they are a plain pair evaluated lane by lane (`portable`). Both are compiled on x86-64,
//! and a test compares every operation of the two, bit for bit, on ordinary and special
//! values (`the_sse2_and_portable_lanes_give_the_same_bits`).
//! Every operation is a correctly rounded IEEE operation applied to each lane, so both
//! implementations give the same bits, and a lane gives the same bits as the scalar
//! expression it mirrors. What changes with lanes is only the order of summation: each lane
//! accumulates every other neighbour and the two lanes are added at the end, in a fixed order
//! that depends neither on the thread count nor on the machine.

use std::ops::{Add, Div, Mul, Neg, Sub};

#[cfg(target_arch = "x86_64")]
#[cfg_attr(feature = "portable-lanes", allow(dead_code))]
mod sse2 {
    use std::arch::x86_64::*;

    /// Two f64 lanes.
    #[derive(Debug, Clone, Copy)]
    pub struct F64x2(pub(super) __m128d);

    // SAFETY (every block below): SSE2 is always available on x86-64, and the intrinsics
    // only read and write registers or the local arrays they are given.
    impl F64x2 {
        /// Both lanes `a`.
        #[inline(always)]
        pub fn splat(a: f64) -> Self {
            unsafe { F64x2(_mm_set1_pd(a)) }
        }

        /// Lanes `[a, b]`.
        #[inline(always)]
        pub fn new(a: f64, b: f64) -> Self {
            unsafe { F64x2(_mm_set_pd(b, a)) }
        }

        /// The lanes as an array.
        #[inline(always)]
        pub fn to_array(self) -> [f64; 2] {
            let mut a = [0.0; 2];
            unsafe { _mm_storeu_pd(a.as_mut_ptr(), self.0) };
            a
        }

        /// Lane-wise square root.
        #[inline(always)]
        pub fn sqrt(self) -> Self {
            unsafe { F64x2(_mm_sqrt_pd(self.0)) }
        }

        /// Lane-wise `max(self, floor)` with the scalar `f64::max` result for every non-NaN
        /// `floor` (a NaN in `self` gives `floor`, as `f64::max` does).
        #[inline(always)]
        pub fn max(self, floor: Self) -> Self {
            // maxpd returns its second operand when either is NaN
            unsafe { F64x2(_mm_max_pd(self.0, floor.0)) }
        }

        /// `b` in the lanes where `self > a`, else `+0.0`.
        #[inline(always)]
        pub fn where_greater(self, a: Self, b: Self) -> Self {
            unsafe { F64x2(_mm_and_pd(_mm_cmpgt_pd(self.0, a.0), b.0)) }
        }

        /// `b` in the lanes where `self < a`, else `+0.0`.
        #[inline(always)]
        pub fn where_less(self, a: Self, b: Self) -> Self {
            unsafe { F64x2(_mm_and_pd(_mm_cmplt_pd(self.0, a.0), b.0)) }
        }

        #[inline(always)]
        pub(super) fn quotient(self, o: Self) -> Self {
            unsafe { F64x2(_mm_div_pd(self.0, o.0)) }
        }

        /// `([a[0], b[0]], [a[1], b[1]])`: the components of two 2D vectors, one load each.
        #[inline(always)]
        pub fn transposed(a: &[f64; 2], b: &[f64; 2]) -> (Self, Self) {
            unsafe {
                let (a, b) = (_mm_loadu_pd(a.as_ptr()), _mm_loadu_pd(b.as_ptr()));
                (F64x2(_mm_unpacklo_pd(a, b)), F64x2(_mm_unpackhi_pd(a, b)))
            }
        }

        #[inline(always)]
        pub(super) fn add(self, o: Self) -> Self {
            unsafe { F64x2(_mm_add_pd(self.0, o.0)) }
        }

        #[inline(always)]
        pub(super) fn sub(self, o: Self) -> Self {
            unsafe { F64x2(_mm_sub_pd(self.0, o.0)) }
        }

        #[inline(always)]
        pub(super) fn mul(self, o: Self) -> Self {
            unsafe { F64x2(_mm_mul_pd(self.0, o.0)) }
        }

        #[inline(always)]
        pub(super) fn neg(self) -> Self {
            unsafe { F64x2(_mm_xor_pd(self.0, _mm_set1_pd(-0.0))) }
        }
    }
}

#[cfg_attr(
    all(target_arch = "x86_64", not(feature = "portable-lanes")),
    allow(dead_code)
)]
mod portable {
    /// Two f64 lanes.
    #[derive(Debug, Clone, Copy)]
    pub struct F64x2(pub(super) [f64; 2]);

    impl F64x2 {
        /// Both lanes `a`.
        #[inline(always)]
        pub fn splat(a: f64) -> Self {
            F64x2([a, a])
        }

        /// Lanes `[a, b]`.
        #[inline(always)]
        pub fn new(a: f64, b: f64) -> Self {
            F64x2([a, b])
        }

        /// The lanes as an array.
        #[inline(always)]
        pub fn to_array(self) -> [f64; 2] {
            self.0
        }

        #[inline(always)]
        fn map2(self, o: Self, f: impl Fn(f64, f64) -> f64) -> Self {
            F64x2([f(self.0[0], o.0[0]), f(self.0[1], o.0[1])])
        }

        /// Lane-wise square root.
        #[inline(always)]
        pub fn sqrt(self) -> Self {
            F64x2([self.0[0].sqrt(), self.0[1].sqrt()])
        }

        /// Lane-wise `max(self, floor)`, NaN in `self` giving `floor`.
        #[inline(always)]
        pub fn max(self, floor: Self) -> Self {
            self.map2(floor, |a, b| if a > b { a } else { b })
        }

        /// `b` in the lanes where `self > a`, else `+0.0`.
        #[inline(always)]
        pub fn where_greater(self, a: Self, b: Self) -> Self {
            F64x2([
                if self.0[0] > a.0[0] { b.0[0] } else { 0.0 },
                if self.0[1] > a.0[1] { b.0[1] } else { 0.0 },
            ])
        }

        /// `b` in the lanes where `self < a`, else `+0.0`.
        #[inline(always)]
        pub fn where_less(self, a: Self, b: Self) -> Self {
            F64x2([
                if self.0[0] < a.0[0] { b.0[0] } else { 0.0 },
                if self.0[1] < a.0[1] { b.0[1] } else { 0.0 },
            ])
        }

        #[inline(always)]
        pub(super) fn quotient(self, o: Self) -> Self {
            self.map2(o, |a, b| a / b)
        }

        /// `([a[0], b[0]], [a[1], b[1]])`: the components of two 2D vectors.
        #[inline(always)]
        pub fn transposed(a: &[f64; 2], b: &[f64; 2]) -> (Self, Self) {
            (F64x2([a[0], b[0]]), F64x2([a[1], b[1]]))
        }

        #[inline(always)]
        pub(super) fn add(self, o: Self) -> Self {
            self.map2(o, |a, b| a + b)
        }

        #[inline(always)]
        pub(super) fn sub(self, o: Self) -> Self {
            self.map2(o, |a, b| a - b)
        }

        #[inline(always)]
        pub(super) fn mul(self, o: Self) -> Self {
            self.map2(o, |a, b| a * b)
        }

        #[inline(always)]
        pub(super) fn neg(self) -> Self {
            F64x2([-self.0[0], -self.0[1]])
        }
    }
}

#[cfg(all(target_arch = "x86_64", not(feature = "portable-lanes")))]
pub use sse2::F64x2;

#[cfg(any(not(target_arch = "x86_64"), feature = "portable-lanes"))]
pub use portable::F64x2;

impl F64x2 {
    /// Lane 0 plus lane 1.
    #[inline(always)]
    pub fn sum(self) -> f64 {
        let [a, b] = self.to_array();
        a + b
    }
}

impl Add for F64x2 {
    type Output = F64x2;
    #[inline(always)]
    fn add(self, o: F64x2) -> F64x2 {
        F64x2::add(self, o)
    }
}

impl Sub for F64x2 {
    type Output = F64x2;
    #[inline(always)]
    fn sub(self, o: F64x2) -> F64x2 {
        F64x2::sub(self, o)
    }
}

impl Mul for F64x2 {
    type Output = F64x2;
    #[inline(always)]
    fn mul(self, o: F64x2) -> F64x2 {
        F64x2::mul(self, o)
    }
}

impl Div for F64x2 {
    type Output = F64x2;
    #[inline(always)]
    fn div(self, o: F64x2) -> F64x2 {
        F64x2::quotient(self, o)
    }
}

impl Neg for F64x2 {
    type Output = F64x2;
    #[inline(always)]
    fn neg(self) -> F64x2 {
        F64x2::neg(self)
    }
}

/// Ordinary values, signed zeros, subnormals, infinities and NaN: the operands on which the
/// lanes' tests (here and in `wide`) compare every operation with the scalar one.
#[cfg(test)]
pub(crate) const SPECIAL_VALUES: [f64; 13] = [
    0.3,
    -1.7,
    2.5e-300,
    -1e300,
    -0.0,
    0.0,
    7.25,
    f64::MIN_POSITIVE,
    f64::MIN_POSITIVE / 4.0,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::NAN,
    1.0 / 3.0,
];

#[cfg(test)]
mod tests {
    use super::F64x2;
    use super::SPECIAL_VALUES;

    #[test]
    fn lanes_match_scalar_bits() {
        let xs = [
            0.3,
            -1.7,
            2.5e-300,
            1e300,
            -0.0,
            0.0,
            7.25,
            f64::MIN_POSITIVE,
        ];
        for &a in &xs {
            for &b in &xs {
                let (l, r) = (F64x2::new(a, b), F64x2::new(b, a));
                let check = |v: F64x2, e: [f64; 2], what: &str| {
                    let g = v.to_array();
                    assert_eq!(g[0].to_bits(), e[0].to_bits(), "{what} lane 0 for {a}, {b}");
                    assert_eq!(g[1].to_bits(), e[1].to_bits(), "{what} lane 1 for {a}, {b}");
                };
                check(l + r, [a + b, b + a], "add");
                check(l - r, [a - b, b - a], "sub");
                check(l * r, [a * b, b * a], "mul");
                check(l / r, [a / b, b / a], "div");
                check(-l, [-a, -b], "neg");
                check(l.max(F64x2::splat(0.0)), [a.max(0.0), b.max(0.0)], "max");
                let s = F64x2::new(a.abs(), b.abs()).sqrt();
                check(s, [a.abs().sqrt(), b.abs().sqrt()], "sqrt");
                check(
                    l.where_greater(r, F64x2::splat(2.0)),
                    [if a > b { 2.0 } else { 0.0 }, if b > a { 2.0 } else { 0.0 }],
                    "where_greater",
                );
                check(
                    l.where_less(r, F64x2::splat(2.0)),
                    [if a < b { 2.0 } else { 0.0 }, if b < a { 2.0 } else { 0.0 }],
                    "where_less",
                );
                assert_eq!(l.sum().to_bits(), (a + b).to_bits());
            }
        }
        assert_eq!(
            F64x2::new(f64::NAN, 1.0).max(F64x2::splat(0.0)).to_array(),
            [0.0, 1.0]
        );
    }

    /// Every operation of the SSE2 lanes against the lane-by-lane ones, on ordinary values,
    /// signed zeros, subnormals, infinities and NaN: the two give the same bits, so a build
    /// with either runs the same pair loops to the same bits.
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn the_sse2_and_portable_lanes_give_the_same_bits() {
        use super::{portable::F64x2 as P, sse2::F64x2 as S};
        let xs = SPECIAL_VALUES;
        let same = |s: S, p: P, what: &str, a: f64, b: f64| {
            let (s, p) = (s.to_array(), p.to_array());
            for k in 0..2 {
                // NaNs may differ in payload only where both are NaN
                let equal = s[k].to_bits() == p[k].to_bits() || (s[k].is_nan() && p[k].is_nan());
                assert!(
                    equal,
                    "{what} lane {k} for {a:e}, {b:e}: {} vs {}",
                    s[k], p[k]
                );
            }
        };
        for &a in &xs {
            for &b in &xs {
                let (sl, sr, pl, pr) = (S::new(a, b), S::new(b, a), P::new(a, b), P::new(b, a));
                same(sl.add(sr), pl.add(pr), "add", a, b);
                same(sl.sub(sr), pl.sub(pr), "sub", a, b);
                same(sl.mul(sr), pl.mul(pr), "mul", a, b);
                same(sl.quotient(sr), pl.quotient(pr), "div", a, b);
                same(sl.neg(), pl.neg(), "neg", a, b);
                same(sl.sqrt(), pl.sqrt(), "sqrt", a, b);
                same(sl.max(sr), pl.max(pr), "max", a, b);
                same(sl.max(S::splat(0.0)), pl.max(P::splat(0.0)), "max 0", a, b);
                let (s2, p2) = (S::splat(2.0), P::splat(2.0));
                same(
                    sl.where_greater(sr, s2),
                    pl.where_greater(pr, p2),
                    ">",
                    a,
                    b,
                );
                same(sl.where_less(sr, s2), pl.where_less(pr, p2), "<", a, b);
                same(S::splat(a), P::splat(a), "splat", a, b);
            }
        }
    }
}
