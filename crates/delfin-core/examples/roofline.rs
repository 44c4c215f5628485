//! The machine's roofs for docs/performance.md's roofline: the f64 arithmetic peak of one core
//! (multiplications and additions, no FMA, as the pair loops use) on the widest vector path
//! this CPU has, and the memory bandwidth of a stream triad on one and on all cores.
//!
//! `cargo run --release -p delfin-core --example roofline`

use std::hint::black_box;
use std::time::Instant;

fn main() {
    let path = delfin_core::wide::Path::detected();
    println!("vector path: {}", path.name());
    let (flops, seconds) = peak(path);
    println!(
        "arithmetic peak, one core: {:.1} GFLOP/s (mul + add, {} f64 lanes)",
        flops / seconds / 1e9,
        lanes(path)
    );
    for threads in [
        1,
        std::thread::available_parallelism().map_or(1, |n| n.get()),
    ] {
        let gbs = triad(threads);
        println!("stream triad, {threads} thread(s): {gbs:.1} GB/s");
    }
}

fn lanes(path: delfin_core::wide::Path) -> usize {
    2 * path.group()
}

/// Flops done and seconds taken by independent chains of multiplications and additions.
fn peak(path: delfin_core::wide::Path) -> (f64, f64) {
    let iterations = black_box(2_000_000_000u64 / lanes(path) as u64);
    let start = Instant::now();
    #[cfg(target_arch = "x86_64")]
    let chains = match path {
        // SAFETY: the path was detected on this CPU
        delfin_core::wide::Path::Avx512 => unsafe { x86::peak_avx512(iterations) },
        delfin_core::wide::Path::Avx2 => unsafe { x86::peak_avx(iterations) },
        _ => x86::peak_sse2(iterations),
    };
    #[cfg(not(target_arch = "x86_64"))]
    let chains = peak_scalar(iterations);
    let seconds = start.elapsed().as_secs_f64();
    black_box(chains.1);
    (chains.0 as f64 * iterations as f64, seconds)
}

#[cfg(not(target_arch = "x86_64"))]
fn peak_scalar(iterations: u64) -> (u64, f64) {
    let (m, a) = (black_box(1.0), black_box(0.0));
    let mut v = [1.0f64; 16];
    for _ in 0..iterations {
        for k in 0..8 {
            v[k] *= m;
            v[8 + k] += a;
        }
    }
    (16, v.iter().sum())
}

#[cfg(target_arch = "x86_64")]
mod x86 {
    use std::arch::x86_64::*;
    use std::hint::black_box;

    /// 24 independent chains (12 multiplying, 12 adding): enough to cover the latencies.
    macro_rules! chains {
        ($t:ty, $set:ident, $mul:ident, $add:ident, $lanes:expr, $iterations:expr) => {{
            let m = $set(black_box(1.0));
            let a = $set(black_box(0.0));
            let mut v: [$t; 24] = [$set(1.0); 24];
            for _ in 0..$iterations {
                for k in 0..12 {
                    v[k] = $mul(v[k], m);
                    v[12 + k] = $add(v[12 + k], a);
                }
            }
            let mut s = 0.0;
            for x in v {
                let x: [f64; $lanes] = std::mem::transmute(x);
                s += x.iter().sum::<f64>();
            }
            (24 * $lanes, s)
        }};
    }

    /// # Safety
    /// Needs AVX-512F.
    #[target_feature(enable = "avx512f")]
    pub unsafe fn peak_avx512(iterations: u64) -> (u64, f64) {
        unsafe {
            chains!(
                __m512d,
                _mm512_set1_pd,
                _mm512_mul_pd,
                _mm512_add_pd,
                8,
                iterations
            )
        }
    }

    /// # Safety
    /// Needs AVX.
    #[target_feature(enable = "avx")]
    pub unsafe fn peak_avx(iterations: u64) -> (u64, f64) {
        unsafe {
            chains!(
                __m256d,
                _mm256_set1_pd,
                _mm256_mul_pd,
                _mm256_add_pd,
                4,
                iterations
            )
        }
    }

    pub fn peak_sse2(iterations: u64) -> (u64, f64) {
        // SAFETY: SSE2 is part of x86-64
        unsafe { chains!(__m128d, _mm_set1_pd, _mm_mul_pd, _mm_add_pd, 2, iterations) }
    }
}

/// GB/s of `a = b + s c` over arrays far larger than the caches (24 bytes per element moved;
/// the write-allocate read of `a` not counted), split over `threads`.
fn triad(threads: usize) -> f64 {
    let n = 1 << 24; // 16 Mi elements: 128 MiB per array
    let (mut a, b, c) = (vec![0.0f64; n], vec![1.0f64; n], vec![2.0f64; n]);
    let s = black_box(0.5);
    let chunk = n.div_ceil(threads);
    let mut best = f64::INFINITY;
    for _ in 0..5 {
        let start = Instant::now();
        std::thread::scope(|scope| {
            for ((a, b), c) in a
                .chunks_mut(chunk)
                .zip(b.chunks(chunk))
                .zip(c.chunks(chunk))
            {
                scope.spawn(move || {
                    for ((a, b), c) in a.iter_mut().zip(b).zip(c) {
                        *a = b + s * c;
                    }
                });
            }
        });
        best = best.min(start.elapsed().as_secs_f64());
        black_box(&a);
    }
    24.0 * n as f64 / best / 1e9
}
