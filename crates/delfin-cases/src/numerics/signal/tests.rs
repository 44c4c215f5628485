//! Tests of the time-series analysis.

use super::*;
use crate::numerics::mersenne::Mt19937;

/// `n` sample times on [0, duration], each jittered by up to ±0.3 of the mean spacing, so the
/// spacing is non-uniform (the end points stay fixed).
fn jittered_times(n: usize, duration: f64, seed: u32) -> Vec<f64> {
    let mut rng = Mt19937::new(seed);
    let dt = duration / (n - 1) as f64;
    (0..n)
        .map(|i| {
            let jitter = if i == 0 || i == n - 1 {
                0.0
            } else {
                0.6 * (rng.next_f64() - 0.5)
            };
            (i as f64 + jitter) * dt
        })
        .collect()
}

#[test]
fn fft_matches_a_direct_dft() {
    let n = 64;
    let mut rng = Mt19937::new(5);
    let x: Vec<(f64, f64)> = (0..n)
        .map(|_| (rng.next_f64() - 0.5, rng.next_f64() - 0.5))
        .collect();
    let (mut re, mut im): (Vec<f64>, Vec<f64>) = x.iter().copied().unzip();
    fft(&mut re, &mut im);
    for k in 0..n {
        let (mut sr, mut si) = (0.0, 0.0);
        for (j, &(xr, xi)) in x.iter().enumerate() {
            let a = -2.0 * PI * (j * k) as f64 / n as f64;
            sr += xr * a.cos() - xi * a.sin();
            si += xr * a.sin() + xi * a.cos();
        }
        assert!(
            (re[k] - sr).abs() < 1e-12 && (im[k] - si).abs() < 1e-12,
            "k={k}"
        );
    }
}

#[test]
fn frequency_of_a_sine_with_non_uniform_sampling() {
    let f = 0.165;
    let duration = 8.0 / f;
    let t = jittered_times(800, duration, 1);
    let y: Vec<f64> = t.iter().map(|&t| (2.0 * PI * f * t + 0.4).sin()).collect();
    let got = dominant_frequency(&t, &y, 0.0).unwrap();
    assert!((got / f - 1.0).abs() < 5e-3, "{got}");
    // A window that is not a whole number of periods.
    let got = dominant_frequency(&t, &y, 0.37 * duration).unwrap();
    assert!((got / f - 1.0).abs() < 5e-3, "{got}");
}

#[test]
fn frequency_of_a_sine_with_offset_and_drift() {
    let f = 0.2;
    let t = jittered_times(2000, 60.0, 2);
    let y: Vec<f64> = t
        .iter()
        .map(|&t| 3.0 + 0.2 * t + 0.5 * (2.0 * PI * f * t).sin())
        .collect();
    for t_start in [0.0, 20.0] {
        let got = dominant_frequency(&t, &y, t_start).unwrap();
        assert!((got / f - 1.0).abs() < 5e-3, "t_start={t_start}: {got}");
    }
}

#[test]
fn frequency_of_the_stronger_of_two_sines() {
    let t = jittered_times(4000, 100.0, 3);
    let y: Vec<f64> = t
        .iter()
        .map(|&t| (2.0 * PI * 0.3 * t).sin() + 0.3 * (2.0 * PI * 0.9 * t).sin())
        .collect();
    let got = dominant_frequency(&t, &y, 0.0).unwrap();
    assert!((got / 0.3 - 1.0).abs() < 5e-3, "{got}");
}

#[test]
fn no_frequency_for_short_or_degenerate_windows() {
    let t: Vec<f64> = (0..100).map(|i| i as f64 * 0.1).collect();
    let y: Vec<f64> = t.iter().map(|&t| (2.0 * PI * t).sin()).collect();
    // Fewer than MIN_SAMPLES samples in the window.
    assert!(dominant_frequency(&t, &y, t[100 - MIN_SAMPLES + 1]).is_none());
    assert!(dominant_frequency(&t[..7], &y[..7], 0.0).is_none());
    // Window beyond the data, unequal lengths, non-increasing times.
    assert!(dominant_frequency(&t, &y, 20.0).is_none());
    assert!(dominant_frequency(&t, &y[..99], 0.0).is_none());
    let mut bad = t.clone();
    bad[50] = bad[49];
    assert!(dominant_frequency(&bad, &y, 0.0).is_none());
    // Constant and linear signals have no frequency.
    assert!(dominant_frequency(&t, &vec![2.0; 100], 0.0).is_none());
    let line: Vec<f64> = t.iter().map(|&t| 1.0 - 3.0 * t).collect();
    assert!(dominant_frequency(&line, &line, 0.0).is_none());
    // Half a period is not enough.
    let slow: Vec<f64> = t.iter().map(|&t| (2.0 * PI * 0.05 * t).sin()).collect();
    assert!(dominant_frequency(&t, &slow, 0.0).is_none());
    // Eight samples over two periods are.
    let t8: Vec<f64> = (0..8).map(|i| i as f64 * 2.0 / 7.0).collect();
    let y8: Vec<f64> = t8.iter().map(|&t| (2.0 * PI * t + 1.0).sin()).collect();
    assert!(dominant_frequency(&t8, &y8, 0.0).is_some());
}

#[test]
fn mean_and_amplitude_of_a_sine_plus_constant() {
    let f = 0.165;
    let t = jittered_times(4001, 5.0 / f, 4);
    let y: Vec<f64> = t
        .iter()
        .map(|&t| 1.5 + 0.8 * (2.0 * PI * f * t).sin())
        .collect();
    let mean = window_mean(&t, &y, 0.0).unwrap();
    assert!((mean - 1.5).abs() < 1e-4, "{mean}");
    let amp = amplitude(&t, &y, 0.0).unwrap();
    assert!((amp - 0.8).abs() < 1e-4, "{amp}");
    let amp = rms_amplitude(&t, &y, 0.0).unwrap();
    assert!((amp - 0.8).abs() < 1e-3, "{amp}");
    // The window [1/f, 5/f] is four whole periods too.
    let mean = window_mean(&t, &y, 1.0 / f).unwrap();
    assert!((mean - 1.5).abs() < 1e-3, "{mean}");
}

/// One spike of 10× the amplitude doubles the half-range but moves the RMS amplitude by its
/// share of the energy only. Expected: mean square 0.3²/2 = 0.045 plus the spike's
/// 3² × 0.05/100 ≈ 0.0045, so √(2 × 0.0495) ≈ 0.315; the bound 0.02 allows that 0.015 with
/// room for the trapezoidal weights. The half-range is (3 + 0.3)/2 = 1.65.
#[test]
fn rms_amplitude_shrugs_off_a_spike() {
    let f = 0.2;
    let t: Vec<f64> = (0..2001).map(|i| i as f64 * 0.05).collect();
    let mut y: Vec<f64> = t.iter().map(|&t| 0.3 * (2.0 * PI * f * t).sin()).collect();
    y[1000] = 3.0;
    let half_range = amplitude(&t, &y, 0.0).unwrap();
    let rms = rms_amplitude(&t, &y, 0.0).unwrap();
    assert!(half_range > 1.5, "{half_range}");
    assert!((rms - 0.3).abs() < 0.02, "{rms}");
}

#[test]
fn trapezoidal_mean_is_exact_for_a_linear_signal() {
    let t = jittered_times(37, 9.0, 6);
    let y: Vec<f64> = t.iter().map(|&t| 2.0 - 0.5 * t).collect();
    let t_start = 3.1;
    let first = *t.iter().find(|&&ti| ti >= t_start).unwrap();
    let want = 2.0 - 0.25 * (first + 9.0);
    assert!((window_mean(&t, &y, t_start).unwrap() - want).abs() < 1e-13);
}

#[test]
fn mean_and_amplitude_need_two_samples() {
    let t = [0.0, 1.0, 2.0];
    let y = [1.0, 3.0, 2.0];
    assert_eq!(window_mean(&t, &y, 0.0), Some(2.25));
    assert_eq!(amplitude(&t, &y, 0.0), Some(1.0));
    assert_eq!(window_mean(&t, &y, 1.5), None);
    assert_eq!(amplitude(&t, &y, 2.5), None);
    assert_eq!(amplitude(&t, &y[..2], 0.0), None);
}

#[test]
fn a_band_below_leaves_out_stronger_noise_above_it() {
    let t: Vec<f64> = (0..4000).map(|i| i as f64 * 0.02).collect();
    let y: Vec<f64> = t
        .iter()
        .map(|&t| 0.3 * (2.0 * PI * 0.2 * t).sin() + (2.0 * PI * 1.9 * t).sin())
        .collect();
    let all = dominant_frequency(&t, &y, 0.0).unwrap();
    assert!((all - 1.9).abs() < 0.01, "{all}");
    let low = dominant_frequency_below(&t, &y, 0.0, 0.5).unwrap();
    assert!((low - 0.2).abs() < 0.002, "{low}");
}

#[test]
fn half_window_change_is_the_drift_of_a_ramp_and_zero_for_a_sine() {
    let t: Vec<f64> = (0..=120).map(|i| 0.25 * i as f64).collect();
    // y = 1 + 0.1 t over [10, 30]: the halves' means are 2.5 and 3.5
    let ramp: Vec<f64> = t.iter().map(|t| 1.0 + 0.1 * t).collect();
    let change = half_window_change(&t, &ramp, 10.0).unwrap();
    assert!((change - 1.0).abs() < 1e-12, "{change}");
    // five whole periods in each half: the two means agree to the trapezoid's error
    let sine: Vec<f64> = t.iter().map(|t| 1.3 + (2.0 * PI * t / 2.0).sin()).collect();
    let change = half_window_change(&t, &sine, 10.0).unwrap();
    assert!(change.abs() < 1e-3, "{change}");
    assert!(half_window_change(&t[..3], &sine[..3], 0.0).is_none());
}
