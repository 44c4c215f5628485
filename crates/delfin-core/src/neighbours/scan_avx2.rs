//! The candidate scan of the list build in 2D with AVX2: four candidates' distances per
//! register, lane by lane the scalar scan's operations, and eight accepted-or-not candidates
//! packed into the list in order through a table of permutations (AVX2 has no compress). The
//! lists are the scalar scan's, entry for entry (`the_avx2_scan_gives_the_scalar_lists`).

use super::Period;
use std::arch::x86_64::*;

/// For each 8-bit mask, the lanes whose bit is set, in order, then zeros: the `vpermd`
/// indices that pack the accepted candidates to the front.
static PACK: [[u32; 8]; 256] = pack_table();

const fn pack_table() -> [[u32; 8]; 256] {
    let mut t = [[0u32; 8]; 256];
    let mut m = 0;
    while m < 256 {
        let mut n = 0;
        let mut l = 0;
        while l < 8 {
            if m & (1 << l) != 0 {
                t[m][n] = l as u32;
                n += 1;
            }
            l += 1;
        }
        m += 1;
    }
    t
}

/// [`super::scan`] for `D = 2` on AVX2: the same count, and the same list entries wherever the
/// list does not overflow.
///
/// # Safety
/// The CPU must have AVX2. Every candidate of `run` must be below `sources.len()`.
#[target_feature(enable = "avx2")]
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
    let zero = _mm256_set1_pd(0.0);
    let xv = [_mm256_set1_pd(xi[0]), _mm256_set1_pd(xi[1])];
    let (l0, l1) = (period.length[0], period.length[1]);
    let length = [_mm256_set1_pd(l0), _mm256_set1_pd(l1)];
    let half = [_mm256_set1_pd(0.5 * l0), _mm256_set1_pd(0.5 * l1)];
    let minus_half = [_mm256_set1_pd(-(0.5 * l0)), _mm256_set1_pd(-(0.5 * l1))];
    let r2v = _mm256_set1_pd(r2);
    let mut s = 0;
    while s + 8 <= run.len() && c + 8 <= last {
        let j = &run[s..s + 8];
        // one 16-byte load per candidate (SAFETY: every candidate is below sources.len(),
        // the caller's contract)
        macro_rules! at {
            ($l:expr) => {
                unsafe { _mm_loadu_pd(sources.as_ptr().add(j[$l] as usize).cast()) }
            };
        }
        let mut inside = 0u32;
        for q in 0..2 {
            let b = 4 * q;
            // [v0 v2] and [v1 v3] of this quarter, then the x and the y halves
            let even = _mm256_set_m128d(at!(b + 2), at!(b));
            let odd = _mm256_set_m128d(at!(b + 3), at!(b + 1));
            let xj = [_mm256_unpacklo_pd(even, odd), _mm256_unpackhi_pd(even, odd)];
            let mut d2 = zero;
            for k in 0..2 {
                let mut v = _mm256_sub_pd(xv[k], xj[k]);
                if period.periodic[k] {
                    // v -= if v > half { l } else { 0 }; v += if v < −half { l } else { 0 }
                    let g = _mm256_cmp_pd::<_CMP_GT_OQ>(v, half[k]);
                    v = _mm256_sub_pd(v, _mm256_and_pd(g, length[k]));
                    let l = _mm256_cmp_pd::<_CMP_LT_OQ>(v, minus_half[k]);
                    v = _mm256_add_pd(v, _mm256_and_pd(l, length[k]));
                }
                d2 = _mm256_add_pd(d2, _mm256_mul_pd(v, v));
            }
            let m = _mm256_movemask_pd(_mm256_cmp_pd::<_CMP_LT_OQ>(d2, r2v)) as u32;
            inside |= m << b;
        }
        let idx = _mm256_loadu_si256(j.as_ptr().cast());
        let is_me = _mm256_cmpeq_epi32(idx, _mm256_set1_epi32(me as i32));
        inside &= !(_mm256_movemask_ps(_mm256_castsi256_ps(is_me)) as u32);
        let order = _mm256_loadu_si256(PACK[inside as usize].as_ptr().cast());
        let kept = _mm256_permutevar8x32_epi32(idx, order);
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
    fn the_avx2_scan_gives_the_scalar_lists() {
        if !std::arch::is_x86_feature_detected!("avx2") {
            return;
        }
        super::super::tests::compare(|run, xi, sources, period, r2, me, slots, c| {
            // SAFETY: AVX2 is present (checked above)
            unsafe { super::scan(run, xi, sources, period, r2, me, slots, c) }
        });
    }
}
