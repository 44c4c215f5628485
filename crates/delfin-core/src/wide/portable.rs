//! The portable path: two lanes of plain scalar f64 code, one destination at a time.

use super::{Wide, MAX_GROUP, MAX_LANES};
use std::ops::{Add, Div, Mul, Neg, Sub};

/// Two f64 lanes evaluated one by one.
#[derive(Debug, Clone, Copy)]
pub struct Portable([f64; 2]);

impl Portable {
    #[inline(always)]
    fn map2(self, o: Self, f: impl Fn(f64, f64) -> f64) -> Self {
        Portable([f(self.0[0], o.0[0]), f(self.0[1], o.0[1])])
    }
}

impl Wide for Portable {
    const GROUP: usize = 1;
    const NAME: &'static str = "portable";
    type Index = [usize; 2];

    #[inline(always)]
    fn index(idx: &[usize; MAX_LANES], stride: usize) -> [usize; 2] {
        [idx[0] * stride, idx[1] * stride]
    }

    #[inline(always)]
    unsafe fn gather(base: *const f64, ix: [usize; 2]) -> Self {
        unsafe { Portable([*base.add(ix[0]), *base.add(ix[1])]) }
    }

    #[inline(always)]
    fn splat(a: f64) -> Self {
        Portable([a, a])
    }

    #[inline(always)]
    fn from_fn(mut f: impl FnMut(usize) -> f64) -> Self {
        let a = f(0);
        Portable([a, f(1)])
    }

    #[inline(always)]
    fn to_array(self) -> [f64; MAX_LANES] {
        [self.0[0], self.0[1], 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    }

    #[inline(always)]
    fn sqrt(self) -> Self {
        Portable([self.0[0].sqrt(), self.0[1].sqrt()])
    }

    #[inline(always)]
    fn max(self, floor: Self) -> Self {
        self.map2(floor, |a, b| if a > b { a } else { b })
    }

    #[inline(always)]
    fn where_greater(self, a: Self, b: Self) -> Self {
        Portable([
            if self.0[0] > a.0[0] { b.0[0] } else { 0.0 },
            if self.0[1] > a.0[1] { b.0[1] } else { 0.0 },
        ])
    }

    #[inline(always)]
    fn where_less(self, a: Self, b: Self) -> Self {
        Portable([
            if self.0[0] < a.0[0] { b.0[0] } else { 0.0 },
            if self.0[1] < a.0[1] { b.0[1] } else { 0.0 },
        ])
    }

    #[inline(always)]
    fn sums(self) -> [f64; MAX_GROUP] {
        [self.0[0] + self.0[1], 0.0, 0.0, 0.0]
    }
}

impl Add for Portable {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        self.map2(o, |a, b| a + b)
    }
}

impl Sub for Portable {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        self.map2(o, |a, b| a - b)
    }
}

impl Mul for Portable {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        self.map2(o, |a, b| a * b)
    }
}

impl Div for Portable {
    type Output = Self;
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        self.map2(o, |a, b| a / b)
    }
}

impl Neg for Portable {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Portable([-self.0[0], -self.0[1]])
    }
}
