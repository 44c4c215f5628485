//! The vector candidate scans against the scalar one, on random runs.

use super::{scan as scalar, Period};

/// Pseudo-random numbers in [0, 1), reproducible.
fn uniform(seed: &mut u64) -> f64 {
    *seed = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    (*seed >> 11) as f64 / (1u64 << 53) as f64
}

/// A scan with the scalar one's signature, in 2D.
pub(super) type Scan2 =
    fn(&[u32], [f64; 2], &[[f64; 2]], Period<2>, f64, u32, &mut [u32], usize) -> usize;

/// Runs `scan` and the scalar scan on runs of every length up to 50 (the destination among the
/// candidates, repeats allowed), periodic or not, with lists of 4, 9 and 64 slots: the counts
/// agree and so do the entries below the last slot.
pub(super) fn compare(scan: Scan2) {
    let mut seed = 7;
    let sources: Vec<[f64; 2]> = (0..400)
        .map(|_| [uniform(&mut seed), uniform(&mut seed)])
        .collect();
    for (periodic, trial) in [([true, true], 0), ([false, true], 1), ([false, false], 2)]
        .into_iter()
        .flat_map(|(p, t)| (0..40).map(move |k| (p, t * 100 + k)))
    {
        let period = Period {
            periodic,
            length: [1.0, 1.0],
        };
        let n = 1 + trial % 50;
        let run: Vec<u32> = (0..n)
            .map(|_| (uniform(&mut seed) * 400.0) as u32)
            .collect();
        let me = run[n / 2];
        let xi = sources[me as usize];
        let r2 = (0.05 + 0.5 * uniform(&mut seed)).powi(2);
        for room in [4usize, 9, 64] {
            let (mut a, mut b) = (vec![u32::MAX; room], vec![u32::MAX; room]);
            let start = room.min(3) - 1;
            let ca = scalar(&run, xi, &sources, period, r2, me, &mut a, start);
            let cb = scan(&run, xi, &sources, period, r2, me, &mut b, start);
            assert_eq!(ca, cb, "counts, trial {trial}, room {room}");
            let kept = ca.min(room - 1);
            assert_eq!(a[..kept], b[..kept], "lists, trial {trial}, room {room}");
        }
    }
}
