//! Time-series analysis of a force history (e.g. the lift and drag on a cylinder): windowed
//! mean, amplitude (half the range, or from the RMS) and dominant frequency.
//!
//! The mean is the trapezoidal time average over the window, valid for non-uniform sampling.
//! The dominant frequency is the peak of the Hann-windowed power spectrum (Hann window
//! `w_i = ½(1 − cos(2π i/(n−1)))`, Harris 1978, Proc. IEEE 66:51) of the signal resampled
//! uniformly and with its least-squares linear trend removed, computed by a radix-2 FFT
//! (Cooley & Tukey 1965, Math. Comp. 19:297) after zero padding to at least four times the
//! length, and refined by fitting a parabola through the logarithm of the power at the three
//! bins around the peak (quadratic peak interpolation, Smith & Serra 1987, "PARSHL", Proc.
//! ICMC): `δ = ½ (a − c)/(a − 2b + c)` bins, with a, b, c the log powers at bins k−1, k, k+1.
//!
//! Removing the linear trend rather than only the mean keeps a slow drift of the force (a
//! transient not yet decayed) from leaking into the lowest frequencies.

use std::f64::consts::PI;

/// Fewest samples in a window for [`dominant_frequency`].
pub const MIN_SAMPLES: usize = 8;

/// Fewest periods of the detected frequency that the window must span for
/// [`dominant_frequency`] to report it.
pub const MIN_PERIODS: f64 = 1.5;

/// The samples with `t ≥ t_start`, if `t` and `y` have equal lengths, the window has at least
/// `min_len` samples, and its times are finite and strictly increasing.
fn window<'a>(
    t: &'a [f64],
    y: &'a [f64],
    t_start: f64,
    min_len: usize,
) -> Option<(&'a [f64], &'a [f64])> {
    if t.len() != y.len() {
        return None;
    }
    let first = t.iter().position(|&ti| ti >= t_start)?;
    let (t, y) = (&t[first..], &y[first..]);
    let increasing = t.windows(2).all(|w| w[1] > w[0]) && t.iter().all(|ti| ti.is_finite());
    (t.len() >= min_len.max(2) && increasing).then_some((t, y))
}

/// Trapezoidal time average of `y` over the samples with `t ≥ t_start`.
///
/// `None` if `t` and `y` differ in length, fewer than two samples lie in the window, or the
/// window's times are not finite and strictly increasing.
pub fn window_mean(t: &[f64], y: &[f64], t_start: f64) -> Option<f64> {
    let (t, y) = window(t, y, t_start, 2)?;
    let integral: f64 = (1..t.len())
        .map(|i| 0.5 * (y[i] + y[i - 1]) * (t[i] - t[i - 1]))
        .sum();
    Some(integral / (t[t.len() - 1] - t[0]))
}

/// How far the window has settled: the mean of `y` over the second half (in time) of the
/// window `t ≥ t_start` minus its mean over the first half. Near zero where the signal is
/// steady or periodic about a constant mean; of the order of the drift where a transient is
/// still decaying.
///
/// `None` if either half has fewer than two samples, or under the conditions of
/// [`window_mean`].
pub fn half_window_change(t: &[f64], y: &[f64], t_start: f64) -> Option<f64> {
    let (tw, _) = window(t, y, t_start, 4)?;
    let middle = 0.5 * (tw[0] + tw[tw.len() - 1]);
    let end = t.iter().position(|&ti| ti > middle).unwrap_or(t.len());
    let first = window_mean(&t[..end], &y[..end], t_start)?;
    let second = window_mean(t, y, middle)?;
    Some(second - first)
}

/// Half the range, (max − min)/2, of `y` over the samples with `t ≥ t_start`.
///
/// `None` under the same conditions as [`window_mean`].
pub fn amplitude(t: &[f64], y: &[f64], t_start: f64) -> Option<f64> {
    let (_, y) = window(t, y, t_start, 2)?;
    let max = y.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let min = y.iter().copied().fold(f64::INFINITY, f64::min);
    Some(0.5 * (max - min))
}

/// √2 times the trapezoidal time RMS of `y` about its window mean, over the samples with
/// `t ≥ t_start`: the amplitude of the sinusoid with the same mean square. A noise burst moves
/// it by its share of the window's energy, where it moves [`amplitude`] by its peak.
///
/// `None` under the same conditions as [`window_mean`].
pub fn rms_amplitude(t: &[f64], y: &[f64], t_start: f64) -> Option<f64> {
    let mean = window_mean(t, y, t_start)?;
    let (t, y) = window(t, y, t_start, 2)?;
    let square: Vec<f64> = y.iter().map(|v| (v - mean) * (v - mean)).collect();
    let mean_square = window_mean(t, &square, t[0])?;
    Some((2.0 * mean_square).sqrt())
}

/// Dominant frequency (in inverse units of `t`) of `y` over the samples with `t ≥ t_start`.
///
/// The window is resampled by linear interpolation on as many uniformly spaced times as it
/// has samples, its least-squares linear trend (mean and drift) is removed, a Hann window is
/// applied, and the largest power above zero frequency is located and refined by parabolic
/// interpolation of the log power.
///
/// `None` if `t` and `y` differ in length, fewer than [`MIN_SAMPLES`] samples lie in the
/// window, its times are not finite and strictly increasing, the signal is linear in time to
/// rounding, the largest power above zero frequency lies on the flank of the zero-frequency
/// lobe rather than on a peak of its own, or the window spans fewer than
/// [`MIN_PERIODS`] periods of the peak frequency.
pub fn dominant_frequency(t: &[f64], y: &[f64], t_start: f64) -> Option<f64> {
    dominant_frequency_below(t, y, t_start, f64::INFINITY)
}

/// As [`dominant_frequency`], with the peak searched only at frequencies up to `f_max` (to
/// leave out a known band of noise, such as a tank's acoustic modes).
pub fn dominant_frequency_below(t: &[f64], y: &[f64], t_start: f64, f_max: f64) -> Option<f64> {
    let (t, y) = window(t, y, t_start, MIN_SAMPLES)?;
    let n = t.len();
    let (t0, duration) = (t[0], t[n - 1] - t[0]);
    let dt = duration / (n - 1) as f64;

    // Uniform resampling by linear interpolation.
    let mut s = Vec::with_capacity(n);
    let mut j = 0;
    for i in 0..n {
        let ti = if i == n - 1 {
            t[n - 1]
        } else {
            t0 + i as f64 * dt
        };
        while j + 2 < n && t[j + 1] < ti {
            j += 1;
        }
        let a = ((ti - t[j]) / (t[j + 1] - t[j])).clamp(0.0, 1.0);
        s.push(y[j] + a * (y[j + 1] - y[j]));
    }

    // Remove the least-squares line in the sample index x_i = i − (n−1)/2.
    let mid = 0.5 * (n - 1) as f64;
    let mean = s.iter().sum::<f64>() / n as f64;
    let sxx: f64 = (0..n).map(|i| (i as f64 - mid).powi(2)).sum();
    let slope = s
        .iter()
        .enumerate()
        .map(|(i, v)| (i as f64 - mid) * v)
        .sum::<f64>()
        / sxx;
    let scale = s.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    for (i, v) in s.iter_mut().enumerate() {
        *v -= mean + slope * (i as f64 - mid);
    }
    let residual = s.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    if residual.is_nan() || residual <= 1e-12 * scale {
        return None;
    }

    // Hann window, zero padding and FFT.
    let nfft = (4 * n).next_power_of_two();
    let mut re = vec![0.0; nfft];
    let mut im = vec![0.0; nfft];
    for (i, v) in s.iter().enumerate() {
        re[i] = v * 0.5 * (1.0 - (2.0 * PI * i as f64 / (n - 1) as f64).cos());
    }
    fft(&mut re, &mut im);
    let power: Vec<f64> = (0..=nfft / 2)
        .map(|k| re[k] * re[k] + im[k] * im[k])
        .collect();

    // The largest power above zero frequency, which must be a peak of its own rather than
    // the flank of the zero-frequency lobe.
    let df = 1.0 / (nfft as f64 * dt);
    let last = if f_max.is_finite() {
        ((f_max / df).floor() as usize).clamp(1, nfft / 2)
    } else {
        nfft / 2
    };
    let k = (1..=last).max_by(|&a, &b| power[a].total_cmp(&power[b]))?;
    // a peak of its own on both sides, not the edge of the searched band
    if power[k] <= power[k - 1] || (k < nfft / 2 && power[k] <= power[k + 1]) {
        return None;
    }
    let mut bin = k as f64;
    if k < nfft / 2 && power[k - 1] > 0.0 && power[k + 1] > 0.0 {
        let (a, b, c) = (power[k - 1].ln(), power[k].ln(), power[k + 1].ln());
        let denom = a - 2.0 * b + c;
        if denom < 0.0 {
            bin += (0.5 * (a - c) / denom).clamp(-0.5, 0.5);
        }
    }
    let frequency = bin / (nfft as f64 * dt);
    (frequency * duration >= MIN_PERIODS).then_some(frequency)
}

/// In-place iterative radix-2 decimation-in-time FFT, `X_k = Σ_j x_j e^{−2πi jk/n}`, of the
/// complex sequence `re + i·im`; the length must be a power of two.
fn fft(re: &mut [f64], im: &mut [f64]) {
    let n = re.len();
    debug_assert!(n.is_power_of_two() && im.len() == n);
    let bits = n.trailing_zeros();
    if bits == 0 {
        return;
    }
    for i in 0..n {
        let r = i.reverse_bits() >> (usize::BITS - bits);
        if r > i {
            re.swap(i, r);
            im.swap(i, r);
        }
    }
    // Twiddle factors e^{−2πi j/n}, j < n/2, each from its own angle (no accumulated rounding).
    let (cos, sin): (Vec<f64>, Vec<f64>) = (0..n / 2)
        .map(|j| {
            let a = -2.0 * PI * j as f64 / n as f64;
            (a.cos(), a.sin())
        })
        .unzip();
    let mut len = 2;
    while len <= n {
        let stride = n / len;
        for start in (0..n).step_by(len) {
            for j in 0..len / 2 {
                let (wr, wi) = (cos[j * stride], sin[j * stride]);
                let (p, q) = (start + j, start + j + len / 2);
                let xr = re[q] * wr - im[q] * wi;
                let xi = re[q] * wi + im[q] * wr;
                re[q] = re[p] - xr;
                im[q] = im[p] - xi;
                re[p] += xr;
                im[p] += xi;
            }
        }
        len *= 2;
    }
}

#[cfg(test)]
mod tests;
