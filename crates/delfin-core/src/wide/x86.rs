//! The AVX2 and AVX-512 paths: two and four destinations per register.
//!
//! SAFETY (every `unsafe` block below): the intrinsics only read and write registers or the
//! local arrays they are given. They need AVX (for `Avx2`) or AVX-512F (for `Avx512`): values
//! of these types are only made inside the pair loops' `#[target_feature]` functions, which
//! are called only where [`super::Path::available`] found the feature.

use super::{Wide, MAX_LANES};
use std::arch::x86_64::*;
use std::ops::{Add, Div, Mul, Neg, Sub};

/// Four f64 lanes in one AVX register: two destinations.
#[derive(Debug, Clone, Copy)]
pub struct Avx2(__m256d);

/// Eight f64 lanes in one AVX-512 register: four destinations.
#[derive(Debug, Clone, Copy)]
pub struct Avx512(__m512d);

// SAFETY: plain f64 lanes.
unsafe impl Send for Avx2 {}
unsafe impl Sync for Avx2 {}
unsafe impl Send for Avx512 {}
unsafe impl Sync for Avx512 {}

impl Wide for Avx2 {
    const GROUP: usize = 2;
    const NAME: &'static str = "avx2";
    type Index = [usize; 4];

    #[inline(always)]
    fn index(idx: &[usize; MAX_LANES], stride: usize) -> [usize; 4] {
        std::array::from_fn(|l| idx[l] * stride)
    }

    #[inline(always)]
    unsafe fn gather(base: *const f64, ix: [usize; 4]) -> Self {
        // scalar loads and inserts: faster here than vgatherqpd (measured, docs/performance.md)
        unsafe { Self::from_fn(|l| *base.add(ix[l])) }
    }

    #[inline(always)]
    unsafe fn gather2(base: *const f64, ix: [usize; 4]) -> (Self, Self) {
        // one 16-byte load per lane: [v0 v2] and [v1 v3], then the x and the y halves
        unsafe {
            let v = |l: usize| _mm_loadu_pd(base.add(ix[l]));
            let even = _mm256_set_m128d(v(2), v(0));
            let odd = _mm256_set_m128d(v(3), v(1));
            (
                Avx2(_mm256_unpacklo_pd(even, odd)),
                Avx2(_mm256_unpackhi_pd(even, odd)),
            )
        }
    }

    #[inline(always)]
    fn splat(a: f64) -> Self {
        unsafe { Avx2(_mm256_set1_pd(a)) }
    }

    #[inline(always)]
    fn from_fn(mut f: impl FnMut(usize) -> f64) -> Self {
        let (a, b, c, d) = (f(0), f(1), f(2), f(3));
        unsafe { Avx2(_mm256_setr_pd(a, b, c, d)) }
    }

    #[inline(always)]
    fn to_array(self) -> [f64; MAX_LANES] {
        let mut a = [0.0; MAX_LANES];
        unsafe { _mm256_storeu_pd(a.as_mut_ptr(), self.0) };
        a
    }

    #[inline(always)]
    fn sqrt(self) -> Self {
        unsafe { Avx2(_mm256_sqrt_pd(self.0)) }
    }

    #[inline(always)]
    fn max(self, floor: Self) -> Self {
        // vmaxpd returns its second operand when either is NaN, as maxpd does
        unsafe { Avx2(_mm256_max_pd(self.0, floor.0)) }
    }

    #[inline(always)]
    fn where_greater(self, a: Self, b: Self) -> Self {
        unsafe { Avx2(_mm256_and_pd(_mm256_cmp_pd::<_CMP_GT_OQ>(self.0, a.0), b.0)) }
    }

    #[inline(always)]
    fn where_less(self, a: Self, b: Self) -> Self {
        unsafe { Avx2(_mm256_and_pd(_mm256_cmp_pd::<_CMP_LT_OQ>(self.0, a.0), b.0)) }
    }
}

impl Add for Avx2 {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        unsafe { Avx2(_mm256_add_pd(self.0, o.0)) }
    }
}

impl Sub for Avx2 {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        unsafe { Avx2(_mm256_sub_pd(self.0, o.0)) }
    }
}

impl Mul for Avx2 {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        unsafe { Avx2(_mm256_mul_pd(self.0, o.0)) }
    }
}

impl Div for Avx2 {
    type Output = Self;
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        unsafe { Avx2(_mm256_div_pd(self.0, o.0)) }
    }
}

impl Neg for Avx2 {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        unsafe { Avx2(_mm256_xor_pd(self.0, _mm256_set1_pd(-0.0))) }
    }
}

impl Wide for Avx512 {
    const GROUP: usize = 4;
    const NAME: &'static str = "avx512";
    type Index = [usize; 8];

    #[inline(always)]
    fn index(idx: &[usize; MAX_LANES], stride: usize) -> [usize; 8] {
        std::array::from_fn(|l| idx[l] * stride)
    }

    #[inline(always)]
    unsafe fn gather(base: *const f64, ix: [usize; 8]) -> Self {
        // scalar loads and inserts: faster here than vgatherqpd (measured, docs/performance.md)
        unsafe { Self::from_fn(|l| *base.add(ix[l])) }
    }

    #[inline(always)]
    unsafe fn gather2(base: *const f64, ix: [usize; 8]) -> (Self, Self) {
        // one 16-byte load per lane: [v0 v2 v4 v6] and [v1 v3 v5 v7], then the halves
        unsafe {
            let v = |l: usize| _mm_loadu_pd(base.add(ix[l]));
            let quad = |a: usize, b: usize, c: usize, d: usize| {
                let lo = _mm256_set_m128d(v(b), v(a));
                let hi = _mm256_set_m128d(v(d), v(c));
                _mm512_insertf64x4::<1>(_mm512_castpd256_pd512(lo), hi)
            };
            let even = quad(0, 2, 4, 6);
            let odd = quad(1, 3, 5, 7);
            (
                Avx512(_mm512_unpacklo_pd(even, odd)),
                Avx512(_mm512_unpackhi_pd(even, odd)),
            )
        }
    }

    #[inline(always)]
    fn splat(a: f64) -> Self {
        unsafe { Avx512(_mm512_set1_pd(a)) }
    }

    #[inline(always)]
    fn from_fn(mut f: impl FnMut(usize) -> f64) -> Self {
        let v = [f(0), f(1), f(2), f(3), f(4), f(5), f(6), f(7)];
        unsafe {
            Avx512(_mm512_setr_pd(
                v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7],
            ))
        }
    }

    #[inline(always)]
    fn to_array(self) -> [f64; MAX_LANES] {
        let mut a = [0.0; MAX_LANES];
        unsafe { _mm512_storeu_pd(a.as_mut_ptr(), self.0) };
        a
    }

    #[inline(always)]
    fn sqrt(self) -> Self {
        unsafe { Avx512(_mm512_sqrt_pd(self.0)) }
    }

    #[inline(always)]
    fn max(self, floor: Self) -> Self {
        unsafe { Avx512(_mm512_max_pd(self.0, floor.0)) }
    }

    #[inline(always)]
    fn where_greater(self, a: Self, b: Self) -> Self {
        unsafe {
            let k = _mm512_cmp_pd_mask::<_CMP_GT_OQ>(self.0, a.0);
            Avx512(_mm512_maskz_mov_pd(k, b.0))
        }
    }

    #[inline(always)]
    fn where_less(self, a: Self, b: Self) -> Self {
        unsafe {
            let k = _mm512_cmp_pd_mask::<_CMP_LT_OQ>(self.0, a.0);
            Avx512(_mm512_maskz_mov_pd(k, b.0))
        }
    }

    #[inline(always)]
    fn replaced(self, mask: u8, b: f64) -> Self {
        unsafe { Avx512(_mm512_mask_mov_pd(self.0, mask, _mm512_set1_pd(b))) }
    }
}

impl Add for Avx512 {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        unsafe { Avx512(_mm512_add_pd(self.0, o.0)) }
    }
}

impl Sub for Avx512 {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        unsafe { Avx512(_mm512_sub_pd(self.0, o.0)) }
    }
}

impl Mul for Avx512 {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        unsafe { Avx512(_mm512_mul_pd(self.0, o.0)) }
    }
}

impl Div for Avx512 {
    type Output = Self;
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        unsafe { Avx512(_mm512_div_pd(self.0, o.0)) }
    }
}

impl Neg for Avx512 {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        unsafe {
            let bits = _mm512_xor_si512(_mm512_castpd_si512(self.0), _mm512_set1_epi64(i64::MIN));
            Avx512(_mm512_castsi512_pd(bits))
        }
    }
}
