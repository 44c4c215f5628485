//! The candidate scan of the list build: the candidates of one run of cells within the list
//! radius of a destination, appended to its list in candidate order; one by one, or in 2D
//! eight at a time on the AVX2 and AVX-512 paths, every way giving the same lists.

use crate::domain::Domain;
use crate::vector::Vector;

#[cfg(target_arch = "x86_64")]
#[path = "scan_avx2.rs"]
mod avx2;
#[cfg(target_arch = "x86_64")]
#[path = "scan_avx512.rs"]
mod avx512;
#[cfg(all(test, target_arch = "x86_64"))]
#[path = "scan_tests.rs"]
mod tests;

/// The box's periodic lengths, by value so that the candidate scan keeps them in registers
/// (calling [`Domain::displacement`] in the scan instead measured 10 % slower builds and 5 % more
/// instructions for a δ⁺ run).
#[derive(Debug, Clone, Copy)]
pub(super) struct Period<const D: usize> {
    pub(super) periodic: [bool; D],
    pub(super) length: [f64; D],
}

impl<const D: usize> Period<D> {
    pub(super) fn of(domain: &Domain<D>) -> Self {
        let mut length = [0.0; D];
        for k in 0..D {
            length[k] = domain.upper[k] - domain.lower[k];
        }
        Period {
            periodic: domain.periodic,
            length,
        }
    }
}

/// Appends to `slots` (from `c` on) the candidates of `run` within `r2` of `xi`, other than
/// `me`, and returns the new count. Branch-free: every candidate is written at the next free
/// slot and kept only if inside, so a list that reaches its last slot is an overflow (the
/// caller rebuilds with a larger stride). The minimum image is
/// [`Domain::displacement`]'s, operation for operation.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(super) fn scan<const D: usize>(
    run: &[u32],
    xi: Vector<D>,
    sources: &[Vector<D>],
    period: Period<D>,
    r2: f64,
    me: u32,
    slots: &mut [u32],
    mut c: usize,
) -> usize {
    let last = slots.len() - 1;
    for &j in run {
        let xj = &sources[j as usize];
        let mut d2 = 0.0;
        for k in 0..D {
            let mut v = xi[k] - xj[k];
            if period.periodic[k] {
                let l = period.length[k];
                let half = 0.5 * l;
                v -= if v > half { l } else { 0.0 };
                v += if v < -half { l } else { 0.0 };
            }
            d2 += v * v;
        }
        let inside = (d2 < r2) & (j != me);
        slots[c.min(last)] = j;
        c += inside as usize;
    }
    c
}

/// How the list build scans candidates in 2D: on the AVX-512 path (with VL) or the AVX2 path
/// eight at a time, else one by one; every way gives the same lists.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum WideScan {
    None,
    Avx2,
    Avx512,
}

pub(super) fn wide_scan() -> WideScan {
    #[cfg(target_arch = "x86_64")]
    {
        use crate::wide::Path;
        match Path::active() {
            Path::Avx512 if std::arch::is_x86_feature_detected!("avx512vl") => WideScan::Avx512,
            Path::Avx512 | Path::Avx2 if std::arch::is_x86_feature_detected!("avx2") => {
                WideScan::Avx2
            }
            _ => WideScan::None,
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    WideScan::None
}

/// [`scan`] in 2D, eight candidates at a time (only called with `D = 2`, and a `how` that
/// [`wide_scan`] found).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(super) fn scan_2d<const D: usize>(
    how: WideScan,
    run: &[u32],
    xi: &Vector<D>,
    sources: &[Vector<D>],
    period: &Period<D>,
    r2: f64,
    me: u32,
    slots: &mut [u32],
    c: usize,
) -> usize {
    #[cfg(target_arch = "x86_64")]
    {
        assert_eq!(D, 2);
        // SAFETY: with D = 2, `[f64; D]` is `[f64; 2]`
        let sources2 = unsafe {
            std::slice::from_raw_parts(sources.as_ptr().cast::<[f64; 2]>(), sources.len())
        };
        let period2 = Period {
            periodic: [period.periodic[0], period.periodic[1]],
            length: [period.length[0], period.length[1]],
        };
        let xi2 = [xi[0], xi[1]];
        let bound = u32::try_from(sources.len()).unwrap_or(u32::MAX);
        // branch-free, so that the compiler vectorises the check
        let past = run.iter().fold(false, |p, &j| p | (j >= bound));
        assert!(!past, "a candidate past the sources");
        // SAFETY: wide_scan found the features each needs, and every candidate is below
        // sources.len() (checked above)
        match how {
            WideScan::Avx512 => unsafe {
                avx512::scan(run, xi2, sources2, period2, r2, me, slots, c)
            },
            _ => unsafe { avx2::scan(run, xi2, sources2, period2, r2, me, slots, c) },
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        let _ = how;
        scan(run, *xi, sources, *period, r2, me, slots, c)
    }
}
