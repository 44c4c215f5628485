//! The pair loops' vector paths: one to four destination particles per register, each with
//! the two lanes of [`crate::lanes`], so that every path sums in the same order.
//!
//! The logical order of a pair loop is fixed by [`crate::lanes`]: a destination's lane 0 sums
//! its neighbours 0, 2, 4, …, lane 1 its neighbours 1, 3, 5, …, and the two are added at the
//! end. A wider register holds more destinations, not more lanes of one: AVX2's four f64 lanes
//! are two destinations, AVX-512's eight are four. Each lane runs the same correctly rounded
//! IEEE operations in the same order on every path, so every path gives the same bits
//! (`Path::Portable` is plain scalar code lane by lane, `Path::Sse2` the x86-64 baseline).
//! A destination with fewer neighbours than the others of its register takes padding lanes,
//! placed beyond the support, whose every term is an exact zero; a sum that starts at `+0.0`
//! is left unchanged by adding `±0.0`, so the padding changes no bit.
//!
//! The path is chosen once, at start-up, by CPU feature detection ([`Path::detected`]); the
//! environment variable `DELFIN_LANES` (`avx512`, `avx2`, `sse2` or `portable`) forces one
//! (refused if the CPU lacks it). No FMA is used on any path: a fused multiply-add rounds once
//! where the scalar code rounds twice.

use crate::lanes::F64x2;
use std::ops::{Add, Div, Mul, Neg, Sub};
use std::sync::OnceLock;

mod portable;
mod steps;
#[cfg(target_arch = "x86_64")]
mod x86;

pub use portable::Portable;
pub(crate) use steps::{Lanes, Source, Steps};
#[cfg(target_arch = "x86_64")]
pub use x86::{Avx2, Avx512};

#[cfg(test)]
mod tests;

/// The most lanes of any path (AVX-512: four destinations of two lanes).
pub const MAX_LANES: usize = 8;

/// The most destinations per register of any path.
pub const MAX_GROUP: usize = MAX_LANES / 2;

/// Lanes of f64 for `GROUP` destinations, two lanes each (lane `2d + e` is destination `d`'s
/// lane `e`). Every operation is the correctly rounded IEEE operation lane by lane.
pub trait Wide:
    Copy
    + Send
    + Sync
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// Destinations per register.
    const GROUP: usize;
    /// The path's name, as `run.json` and `delfin bench` give it.
    const NAME: &'static str;

    /// Every lane `a`.
    fn splat(a: f64) -> Self;

    /// Lane `l` is `f(l)`, for `l < 2 GROUP`.
    fn from_fn(f: impl FnMut(usize) -> f64) -> Self;

    /// The lanes, in the first `2 GROUP` entries (the rest zero).
    fn to_array(self) -> [f64; MAX_LANES];

    /// Lane-wise square root.
    fn sqrt(self) -> Self;

    /// Lane-wise `max(self, floor)`, a NaN in `self` giving `floor` (as `f64::max`).
    fn max(self, floor: Self) -> Self;

    /// `b` in the lanes where `self > a`, else `+0.0`.
    fn where_greater(self, a: Self, b: Self) -> Self;

    /// `b` in the lanes where `self < a`, else `+0.0`.
    fn where_less(self, a: Self, b: Self) -> Self;

    /// `b` in the lanes whose bit is set in `mask`, `self` elsewhere.
    #[inline(always)]
    fn replaced(self, mask: u8, b: f64) -> Self {
        let a = self.to_array();
        Self::from_fn(|l| if mask & (1 << l) != 0 { b } else { a[l] })
    }

    /// Source indices in the form [`gather`](Self::gather) reads.
    type Index: Copy;

    /// The indices `idx[l] · stride` of every lane.
    fn index(idx: &[usize; MAX_LANES], stride: usize) -> Self::Index;

    /// Lane `l` is `*base.add(ix[l])`.
    ///
    /// # Safety
    /// Every lane's address must be in bounds of one allocation and aligned for f64.
    unsafe fn gather(base: *const f64, ix: Self::Index) -> Self;

    /// Lanes `l` of the two results are `*base.add(ix[l])` and `*base.add(ix[l] + 1)`: both
    /// components of a 2D vector, one load per lane where the path can.
    ///
    /// # Safety
    /// As [`gather`](Self::gather), for both addresses of every lane.
    #[inline(always)]
    unsafe fn gather2(base: *const f64, ix: Self::Index) -> (Self, Self) {
        unsafe { (Self::gather(base, ix), Self::gather(base.add(1), ix)) }
    }

    /// Destination `d`'s lanes both `f(d)`.
    #[inline(always)]
    fn per_destination(mut f: impl FnMut(usize) -> f64) -> Self {
        let mut v = [0.0; MAX_GROUP];
        for (d, v) in v.iter_mut().enumerate().take(Self::GROUP) {
            *v = f(d);
        }
        Self::from_fn(|l| v[l / 2])
    }

    /// Each destination's lane 0 plus lane 1 ([`F64x2::sum`]'s order).
    #[inline(always)]
    fn sums(self) -> [f64; MAX_GROUP] {
        let a = self.to_array();
        let mut s = [0.0; MAX_GROUP];
        for d in 0..Self::GROUP {
            s[d] = a[2 * d] + a[2 * d + 1];
        }
        s
    }
}

impl Wide for F64x2 {
    const GROUP: usize = 1;
    type Index = [usize; 2];

    #[inline(always)]
    fn index(idx: &[usize; MAX_LANES], stride: usize) -> [usize; 2] {
        [idx[0] * stride, idx[1] * stride]
    }

    #[inline(always)]
    unsafe fn gather(base: *const f64, ix: [usize; 2]) -> Self {
        unsafe { F64x2::new(*base.add(ix[0]), *base.add(ix[1])) }
    }

    #[inline(always)]
    unsafe fn gather2(base: *const f64, ix: [usize; 2]) -> (Self, Self) {
        unsafe {
            F64x2::transposed(
                &*base.add(ix[0]).cast::<[f64; 2]>(),
                &*base.add(ix[1]).cast::<[f64; 2]>(),
            )
        }
    }

    #[cfg(all(target_arch = "x86_64", not(feature = "portable-lanes")))]
    const NAME: &'static str = "sse2";
    #[cfg(any(not(target_arch = "x86_64"), feature = "portable-lanes"))]
    const NAME: &'static str = "portable";

    #[inline(always)]
    fn splat(a: f64) -> Self {
        F64x2::splat(a)
    }

    #[inline(always)]
    fn from_fn(mut f: impl FnMut(usize) -> f64) -> Self {
        let a = f(0);
        F64x2::new(a, f(1))
    }

    #[inline(always)]
    fn to_array(self) -> [f64; MAX_LANES] {
        let [a, b] = F64x2::to_array(self);
        [a, b, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    }

    #[inline(always)]
    fn sqrt(self) -> Self {
        F64x2::sqrt(self)
    }

    #[inline(always)]
    fn max(self, floor: Self) -> Self {
        F64x2::max(self, floor)
    }

    #[inline(always)]
    fn where_greater(self, a: Self, b: Self) -> Self {
        F64x2::where_greater(self, a, b)
    }

    #[inline(always)]
    fn where_less(self, a: Self, b: Self) -> Self {
        F64x2::where_less(self, a, b)
    }

    #[inline(always)]
    fn sums(self) -> [f64; MAX_GROUP] {
        [self.sum(), 0.0, 0.0, 0.0]
    }
}

/// A vector path of the pair loops.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Path {
    /// Plain scalar code, lane by lane (one destination at a time).
    Portable,
    /// SSE2, the x86-64 baseline: one destination per 128-bit register.
    Sse2,
    /// AVX2 (AVX's 256-bit registers): two destinations per register.
    Avx2,
    /// AVX-512F: four destinations per 512-bit register.
    Avx512,
}

impl Path {
    /// Every path, narrowest first.
    pub const ALL: [Path; 4] = [Path::Portable, Path::Sse2, Path::Avx2, Path::Avx512];

    /// The path's name.
    pub fn name(self) -> &'static str {
        match self {
            Path::Portable => "portable",
            Path::Sse2 => "sse2",
            Path::Avx2 => "avx2",
            Path::Avx512 => "avx512",
        }
    }

    /// The path named `name`.
    pub fn from_name(name: &str) -> Option<Path> {
        Path::ALL.into_iter().find(|p| p.name() == name)
    }

    /// Whether this CPU (and this build) can run the path.
    pub fn available(self) -> bool {
        match self {
            Path::Portable => true,
            #[cfg(all(target_arch = "x86_64", not(feature = "portable-lanes")))]
            Path::Sse2 => true,
            #[cfg(all(target_arch = "x86_64", not(feature = "portable-lanes")))]
            Path::Avx2 => std::arch::is_x86_feature_detected!("avx2"),
            #[cfg(all(target_arch = "x86_64", not(feature = "portable-lanes")))]
            Path::Avx512 => std::arch::is_x86_feature_detected!("avx512f"),
            #[allow(unreachable_patterns)]
            _ => false,
        }
    }

    /// The widest path this CPU runs.
    pub fn detected() -> Path {
        Path::ALL
            .into_iter()
            .rev()
            .find(|p| p.available())
            .unwrap_or(Path::Portable)
    }

    /// The path the pair loops take: `DELFIN_LANES` if set (an error if unknown or not
    /// available here), else [`Path::detected`]. Chosen once per process.
    pub fn active() -> Path {
        *ACTIVE.get_or_init(|| match Path::from_environment() {
            Ok(p) => p,
            Err(e) => {
                eprintln!("delfin: {e}; using {}", Path::detected().name());
                Path::detected()
            }
        })
    }

    /// `DELFIN_LANES` read and checked, or the detected path when it is unset.
    pub fn from_environment() -> Result<Path, String> {
        match std::env::var("DELFIN_LANES") {
            Err(_) => Ok(Path::detected()),
            Ok(name) => {
                let all = Path::ALL.map(Path::name).join(", ");
                let p = Path::from_name(name.trim()).ok_or_else(|| {
                    format!("DELFIN_LANES = {name:?} is not a vector path (allowed: {all})")
                })?;
                if p.available() {
                    Ok(p)
                } else {
                    Err(format!(
                        "DELFIN_LANES = {name:?}: this CPU or build cannot run it (it runs: {})",
                        Path::ALL
                            .into_iter()
                            .filter(|p| p.available())
                            .map(Path::name)
                            .collect::<Vec<_>>()
                            .join(", ")
                    ))
                }
            }
        }
    }
}

static ACTIVE: OnceLock<Path> = OnceLock::new();

impl Path {
    /// Destinations per register.
    pub fn group(self) -> usize {
        match self {
            Path::Portable | Path::Sse2 => 1,
            Path::Avx2 => 2,
            Path::Avx512 => 4,
        }
    }
}

/// A pair pass evaluated a group of destinations at a time, on any vector path.
pub(crate) trait GroupPass: Sync {
    /// What the pass gives per destination.
    type Out: Copy;

    /// The results of destinations `first..first + V::GROUP` (those past the last destination
    /// are ignored). Written `#[inline(always)]`, so that it is compiled into each path's
    /// function with that path's instructions.
    fn group<V: Wide>(&self, first: usize) -> [Self::Out; MAX_GROUP];
}

/// Runs `pass` over `chunks`, the pass's outputs split into chunks of [`Path::group`]
/// destinations of the [`Path::active`] path (chunk `c` holds destinations `c g..`), and hands
/// each chunk and its results to `write`, in parallel.
pub(crate) fn by_groups<P, I>(pass: &P, chunks: I, write: impl Fn(I::Item, &[P::Out]) + Sync + Send)
where
    P: GroupPass,
    I: rayon::iter::IndexedParallelIterator,
{
    use rayon::iter::ParallelIterator;
    let path = Path::active();
    let g = path.group();
    chunks.enumerate().for_each(|(c, item)| {
        let first = c * g;
        // SAFETY: Path::active only gives a path this CPU runs
        let r = match path {
            #[cfg(target_arch = "x86_64")]
            Path::Avx512 => unsafe { on_avx512(pass, first) },
            #[cfg(target_arch = "x86_64")]
            Path::Avx2 => unsafe { on_avx2(pass, first) },
            Path::Portable => pass.group::<Portable>(first),
            _ => pass.group::<F64x2>(first),
        };
        write(item, &r[..g]);
    });
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn on_avx2<P: GroupPass>(pass: &P, first: usize) -> [P::Out; MAX_GROUP] {
    pass.group::<Avx2>(first)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
unsafe fn on_avx512<P: GroupPass>(pass: &P, first: usize) -> [P::Out; MAX_GROUP] {
    pass.group::<Avx512>(first)
}
