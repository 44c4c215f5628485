//! Start-up channel flows between plates at y = 0 and y = L, fluid at rest at t = 0
//! (Morris, Fox & Zhu 1997, J. Comput. Phys. 136:214, Eqs. 21–22).
//!
//! Poiseuille flow driven by a body force F per unit mass, both plates fixed (Eq. 21):
//! `u(y,t) = F/(2ν) y(L−y) − Σ_{n≥0} 4FL²/(νπ³(2n+1)³) sin((2n+1)πy/L) exp(−(2n+1)²π²νt/L²)`.
//!
//! Couette flow with the upper plate y = L moving at U₀ and the lower one fixed (Eq. 22):
//! `u(y,t) = U₀ y/L + Σ_{n≥1} 2U₀/(nπ) (−1)ⁿ sin(nπy/L) exp(−νn²π²t/L²)`.
//!
//! Both series are sine series of the steady profile with the sign reversed, so that u = 0 at
//! t = 0; at t = 0 they converge slowly (as 1/n³ and 1/n, with Gibbs oscillations next to the
//! moving plate for Couette), for t > 0 the exponentials make them converge very fast.

use std::f64::consts::PI;

/// Default number of series terms, [`DEFAULT_TERMS`] = 1000.
///
/// With it both series are converged to 1e-12 relative to the steady peak velocity
/// (F L²/(8ν) for Poiseuille, U₀ for Couette) for every dimensionless time ν t / L² ≥ 1e-5:
/// the first omitted term is then below exp(−1000² π² · 1e-5) ≈ 4e-43. At t = 0 the truncated
/// Poiseuille series leaves |u| below 1e-6 F L²/(8ν) and the Couette series |u| below 3e-3 U₀
/// in the interior 0.1 L ≤ y ≤ 0.9 L (tested).
pub const DEFAULT_TERMS: usize = 1000;

/// Below this value of the exponential factor the remaining terms of a series are negligible
/// (each is bounded by the steady peak velocity times the factor, and the factors decrease
/// faster than geometrically), so the summation stops early.
const NEGLIGIBLE: f64 = 1e-20;

/// Start-up Poiseuille velocity u(y, t) between fixed plates y = 0 and y = `length` under the
/// body force `force` (per unit mass) with kinematic viscosity `nu`, summing `terms` terms
/// n = 0 … terms−1 of the series of Morris et al. (1997) Eq. 21.
///
/// The summation stops early once the exponential factor is below 1e-20, which changes the
/// result by less than rounding.
pub fn poiseuille_velocity(y: f64, t: f64, length: f64, nu: f64, force: f64, terms: usize) -> f64 {
    let steady = force / (2.0 * nu) * y * (length - y);
    let decay = PI * PI * nu * t / (length * length);
    let mut sum = 0.0;
    for n in 0..terms {
        let m = (2 * n + 1) as f64;
        let e = (-m * m * decay).exp();
        if e < NEGLIGIBLE {
            break;
        }
        let coeff = 4.0 * force * length * length / (nu * PI.powi(3) * m.powi(3));
        sum += coeff * (m * PI * y / length).sin() * e;
    }
    steady - sum
}

/// Start-up Couette velocity u(y, t) between the fixed plate y = 0 and the plate
/// y = `length` moving at `wall_speed`, with kinematic viscosity `nu`, summing `terms` terms
/// n = 1 … terms of the series of Morris et al. (1997) Eq. 22.
///
/// The summation stops early once the exponential factor is below 1e-20, which changes the
/// result by less than rounding.
pub fn couette_velocity(
    y: f64,
    t: f64,
    length: f64,
    nu: f64,
    wall_speed: f64,
    terms: usize,
) -> f64 {
    let steady = wall_speed * y / length;
    let decay = PI * PI * nu * t / (length * length);
    let mut sum = 0.0;
    for n in 1..=terms {
        let k = n as f64;
        let e = (-k * k * decay).exp();
        if e < NEGLIGIBLE {
            break;
        }
        let sign = if n % 2 == 0 { 1.0 } else { -1.0 };
        sum += 2.0 * wall_speed / (k * PI) * sign * (k * PI * y / length).sin() * e;
    }
    steady + sum
}

/// RMS and maximum of the scaled error `(u_i − exact(y_i)) / scale` over a profile, returned
/// as `(rms, max)`, the maximum taken over absolute values.
///
/// A NaN in the data propagates to both results; empty slices give `(NaN, NaN)`.
///
/// # Panics
/// If `y` and `u` have different lengths.
pub fn profile_error(y: &[f64], u: &[f64], exact: impl Fn(f64) -> f64, scale: f64) -> (f64, f64) {
    assert_eq!(y.len(), u.len(), "profile_error: y and u differ in length");
    if y.is_empty() {
        return (f64::NAN, f64::NAN);
    }
    let mut sum_sq = 0.0;
    let mut max = 0.0_f64;
    for (&yi, &ui) in y.iter().zip(u) {
        let e = ((ui - exact(yi)) / scale).abs();
        sum_sq += e * e;
        if e.is_nan() || e > max {
            max = e;
        }
        if max.is_nan() {
            break;
        }
    }
    if max.is_nan() {
        return (f64::NAN, f64::NAN);
    }
    ((sum_sq / y.len() as f64).sqrt(), max)
}

#[cfg(test)]
mod tests {
    use super::*;

    // Morris et al. (1997) §4.1 parameters: L = 1e-3 m, ν = 1e-6 m²/s, F = 1e-4 m/s², U₀ = 1.25e-5 m/s.
    const L: f64 = 1e-3;
    const NU: f64 = 1e-6;
    const F: f64 = 1e-4;
    const U0: f64 = 1.25e-5;
    const UMAX: f64 = F * L * L / (8.0 * NU);

    fn p(y: f64, t: f64, terms: usize) -> f64 {
        poiseuille_velocity(y, t, L, NU, F, terms)
    }

    fn c(y: f64, t: f64, terms: usize) -> f64 {
        couette_velocity(y, t, L, NU, U0, terms)
    }

    /// Dimensional time for the dimensionless time τ = ν t / L².
    fn time(tau: f64) -> f64 {
        tau * L * L / NU
    }

    fn heights(n: usize) -> impl Iterator<Item = f64> {
        (0..=n).map(move |i| L * i as f64 / n as f64)
    }

    #[test]
    fn default_terms_converged_for_positive_times() {
        for tau in [1e-5, 1e-4, 1e-2, 0.1, 1.0] {
            let t = time(tau);
            for y in heights(50) {
                let dp = (p(y, t, DEFAULT_TERMS) - p(y, t, 2 * DEFAULT_TERMS)).abs();
                let dc = (c(y, t, DEFAULT_TERMS) - c(y, t, 2 * DEFAULT_TERMS)).abs();
                assert!(dp <= 1e-12 * UMAX, "Poiseuille τ={tau} y={y}: {dp}");
                assert!(dc <= 1e-12 * U0, "Couette τ={tau} y={y}: {dc}");
            }
        }
    }

    #[test]
    fn at_rest_at_time_zero_in_the_interior() {
        for y in heights(100).filter(|&y| (0.1 * L..=0.9 * L).contains(&y)) {
            let up = p(y, 0.0, DEFAULT_TERMS) / UMAX;
            let uc = c(y, 0.0, DEFAULT_TERMS) / U0;
            assert!(up.abs() < 1e-6, "Poiseuille y={y}: {up}");
            assert!(uc.abs() < 3e-3, "Couette y={y}: {uc}");
        }
    }

    #[test]
    fn wall_values() {
        for t in [0.0, time(1e-3), time(0.1)] {
            assert!(p(0.0, t, DEFAULT_TERMS).abs() < 1e-15);
            assert!(p(L, t, DEFAULT_TERMS).abs() < 1e-15);
            assert!(c(0.0, t, DEFAULT_TERMS).abs() < 1e-18);
            assert!((c(L, t, DEFAULT_TERMS) - U0).abs() < 1e-15);
        }
    }

    #[test]
    fn steady_limit_at_large_time() {
        let t = time(10.0);
        for y in heights(40) {
            let sp = F / (2.0 * NU) * y * (L - y);
            let sc = U0 * y / L;
            assert!((p(y, t, DEFAULT_TERMS) - sp).abs() < 1e-14 * UMAX);
            assert!((c(y, t, DEFAULT_TERMS) - sc).abs() < 1e-14 * U0);
        }
        // Centre-line value of the steady Poiseuille profile.
        assert!((p(0.5 * L, t, DEFAULT_TERMS) - UMAX).abs() < 1e-14 * UMAX);
    }

    #[test]
    fn poiseuille_symmetric_about_the_centre_line() {
        for tau in [0.0, 1e-3, 0.02, 0.2] {
            let t = time(tau);
            for y in heights(32) {
                let (a, b) = (p(y, t, DEFAULT_TERMS), p(L - y, t, DEFAULT_TERMS));
                assert!((a - b).abs() < 1e-12 * UMAX, "τ={tau} y={y}");
            }
        }
    }

    #[test]
    fn couette_grows_monotonically_towards_the_steady_profile() {
        // The start-up profile rises at every height from 0 towards U₀ y/L, and within a
        // profile it increases from the fixed plate to the moving one.
        let taus = [1e-3, 1e-2, 0.03, 0.1, 0.3, 1.0];
        for y in heights(20).filter(|&y| y > 0.0 && y < L) {
            let mut last = 0.0;
            for tau in taus {
                let u = c(y, time(tau), DEFAULT_TERMS);
                assert!(
                    u >= last - 1e-15 * U0 && u <= U0 * y / L + 1e-15 * U0,
                    "y={y} τ={tau}"
                );
                last = u;
            }
        }
        for tau in taus {
            let profile: Vec<f64> = heights(20)
                .map(|y| c(y, time(tau), DEFAULT_TERMS))
                .collect();
            assert!(
                profile.windows(2).all(|w| w[1] >= w[0] - 1e-15 * U0),
                "τ={tau}"
            );
        }
    }

    #[test]
    fn satisfies_the_diffusion_equation() {
        // u_t = ν u_yy + F (Poiseuille), u_t = ν u_yy (Couette), by central differences.
        let (dt, dy) = (time(1e-6), L * 1e-3);
        for tau in [0.01, 0.05, 0.3] {
            let t = time(tau);
            for y in [0.13 * L, 0.5 * L, 0.77 * L] {
                for (f, g, scale) in [
                    (&p as &dyn Fn(f64, f64, usize) -> f64, F, UMAX),
                    (&c as &dyn Fn(f64, f64, usize) -> f64, 0.0, U0),
                ] {
                    let u = |y, t| f(y, t, DEFAULT_TERMS);
                    let ut = (u(y, t + dt) - u(y, t - dt)) / (2.0 * dt);
                    let uyy = (u(y + dy, t) - 2.0 * u(y, t) + u(y - dy, t)) / (dy * dy);
                    let residual = (ut - NU * uyy - g) * L * L / (NU * scale);
                    assert!(residual.abs() < 1e-4, "τ={tau} y={y}: {residual}");
                }
            }
        }
    }

    #[test]
    fn profile_error_rms_and_max() {
        let y = [0.0, 1.0, 2.0, 3.0];
        let u = [1.0, 1.0, 3.0, 3.0];
        let (rms, max) = profile_error(&y, &u, |y| y, 2.0);
        // Scaled errors 0.5, 0, 0.5, 0.
        assert!((rms - (0.125_f64).sqrt()).abs() < 1e-15);
        assert_eq!(max, 0.5);
        let (rms, max) = profile_error(&y, &y, |y| y, 1.0);
        assert_eq!((rms, max), (0.0, 0.0));
        let (rms, max) = profile_error(&[0.0, 1.0], &[f64::NAN, 0.0], |_| 0.0, 1.0);
        assert!(rms.is_nan() && max.is_nan());
        assert!(profile_error(&[], &[], |_| 0.0, 1.0).0.is_nan());
    }
}
