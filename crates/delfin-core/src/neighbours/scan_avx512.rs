//! The candidate scan of the list build in 2D with AVX-512: eight candidates at a time, their
//! distances computed lane by lane with the scalar scan's operations, the accepted ones
//! compressed into the list in candidate order. The lists are the scalar scan's, entry for
//! entry (`the_avx512_scan_gives_the_scalar_lists`).

use super::Period;
use std::arch::x86_64::*;

/// [`super::scan`] for `D = 2` on AVX-512 (F and VL): the same count, and the same list
/// entries wherever the list does not overflow (a list that overflows is built again with a
/// larger stride, as with the scalar scan).
///
/// # Safety
/// The CPU must have AVX-512F and AVX-512VL. Every candidate of `run` must be below `sources.len()`.
#[target_feature(enable = "avx512f,avx512vl")]
#[allow(clippy::too_many_arguments)]
pub(super) unsafe fn scan(
    run: &[u32],
    xi: [f64; 2],
    sources: &[[f64; 2]],
    period: Period<2>,
    r2: f64,
    me: u32,
    slots: &mut [u32],
    mut c: usize,
) -> usize {
    let last = slots.len() - 1;
    let zero = _mm512_set1_pd(0.0);
    let xv = [_mm512_set1_pd(xi[0]), _mm512_set1_pd(xi[1])];
    let (l0, l1) = (period.length[0], period.length[1]);
    let length = [_mm512_set1_pd(l0), _mm512_set1_pd(l1)];
    let half = [_mm512_set1_pd(0.5 * l0), _mm512_set1_pd(0.5 * l1)];
    let minus_half = [_mm512_set1_pd(-(0.5 * l0)), _mm512_set1_pd(-(0.5 * l1))];
    let r2v = _mm512_set1_pd(r2);
    let mev = _mm256_set1_epi32(me as i32);
    let mut s = 0;
    // a full chunk, and room for all eight below the last slot
    while s + 8 <= run.len() && c + 8 <= last {
        let j = &run[s..s + 8];
        // one 16-byte load per candidate (SAFETY: every candidate is below sources.len(),
        // the caller's contract)
        macro_rules! at {
            ($l:expr) => {
                unsafe { _mm_loadu_pd(sources.as_ptr().add(j[$l] as usize).cast()) }
            };
        }
        macro_rules! quad {
            ($a:expr, $b:expr, $c:expr, $d:expr) => {
                _mm512_insertf64x4::<1>(
                    _mm512_castpd256_pd512(_mm256_set_m128d(at!($b), at!($a))),
                    _mm256_set_m128d(at!($d), at!($c)),
                )
            };
        }
        let (even, odd) = (quad!(0, 2, 4, 6), quad!(1, 3, 5, 7));
        let xj = [_mm512_unpacklo_pd(even, odd), _mm512_unpackhi_pd(even, odd)];
        let mut d2 = zero;
        for k in 0..2 {
            let mut v = _mm512_sub_pd(xv[k], xj[k]);
            if period.periodic[k] {
                // v -= if v > half { l } else { 0 }; v += if v < −half { l } else { 0 }
                let g = _mm512_cmp_pd_mask::<_CMP_GT_OQ>(v, half[k]);
                v = _mm512_sub_pd(v, _mm512_maskz_mov_pd(g, length[k]));
                let l = _mm512_cmp_pd_mask::<_CMP_LT_OQ>(v, minus_half[k]);
                v = _mm512_add_pd(v, _mm512_maskz_mov_pd(l, length[k]));
            }
            d2 = _mm512_add_pd(d2, _mm512_mul_pd(v, v));
        }
        let idx = _mm256_loadu_si256(j.as_ptr().cast());
        let inside = _mm512_cmp_pd_mask::<_CMP_LT_OQ>(d2, r2v) & _mm256_cmpneq_epi32_mask(idx, mev);
        let kept = _mm256_maskz_compress_epi32(inside, idx);
        // SAFETY: c + 8 ≤ last < slots.len()
        unsafe { _mm256_storeu_si256(slots.as_mut_ptr().add(c).cast(), kept) };
        c += inside.count_ones() as usize;
        s += 8;
    }
    // the rest (fewer than eight, or near the last slot) one by one
    super::scan(&run[s..], xi, sources, period, r2, me, slots, c)
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_avx512_scan_gives_the_scalar_lists() {
        if !(std::arch::is_x86_feature_detected!("avx512f")
            && std::arch::is_x86_feature_detected!("avx512vl"))
        {
            return;
        }
        super::super::tests::compare(|run, xi, sources, period, r2, me, slots, c| {
            // SAFETY: AVX-512F and VL are present (checked above)
            unsafe { super::scan(run, xi, sources, period, r2, me, slots, c) }
        });
    }
}
