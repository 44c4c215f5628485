//! Holding the fluid's total volume (`fixed_volume`): for a fluid that fills a closed or
//! periodic domain, `Σ_i m_i/ρ_i` is the domain's volume less the bodies' (docs/theory.md §3.1, §8:
//! continuity `dρ_i/dt`), so its rate is zero. The difference-form SPH divergence does not
//! sum to zero where the particles are unevenly spaced: `d/dt Σ V = −2 Σ_i V_i u_i·g_i` plus
//! the wall pairs' flux, with `g_i = Σ_j ∇_i W_ij V_j` (docs/validation.md, "Consistent
//! shifting next to walls"), and the volume drifts by 1–3 % over a run (Taylor–Green vortex,
//! lid-driven cavity, towed cylinder), carrying the pressure level `c0² (ρ − ρ0)` with it.
//!
//! In every stage this removes the volume rate as a uniform relative rate:
//! `dρ_i/dt ← dρ_i/dt − κ ρ_i` with `κ = Σ_j (m_j/ρ_j²) dρ_j/dt / Σ_j m_j/ρ_j`, so that
//! `d/dt Σ m/ρ = −Σ (m/ρ²) dρ/dt = 0` for the stage's rates. A uniform relative rate leaves the
//! density gradients, and so the forces, as they are up to a change of the level `c0² κ ρ`.
//! This is a global constraint (one sum over the fluid, in index order, so the same for any
//! thread count), not a term of Sun et al.'s schemes; it does not apply to a free surface,
//! whose fluid may compress. The figures it gives are in docs/validation.md.

/// Removes the volume rate from the density rates `drho + part` (`part` the frozen diffusive
/// part, added by the stages) by subtracting `κ ρ_i` from `drho`; returns κ.
pub(super) fn hold_volume(density: &[f64], mass: &[f64], drho: &mut [f64], part: &[f64]) -> f64 {
    let (mut rate, mut total) = (0.0, 0.0);
    for i in 0..drho.len() {
        let (r, m) = (density[i], mass[i]);
        rate += m / (r * r) * (drho[i] + part[i]);
        total += m / r;
    }
    let kappa = if total > 0.0 { rate / total } else { 0.0 };
    for (d, &r) in drho.iter_mut().zip(density) {
        *d -= kappa * r;
    }
    kappa
}

#[cfg(test)]
mod tests {
    use super::hold_volume;

    fn volume_rate(density: &[f64], mass: &[f64], drho: &[f64], part: &[f64]) -> f64 {
        (0..drho.len())
            .map(|i| -mass[i] / (density[i] * density[i]) * (drho[i] + part[i]))
            .sum()
    }

    #[test]
    fn the_corrected_rates_keep_the_volume() {
        let density = [1.0, 1.02, 0.97, 1.01, 0.99];
        let mass = [0.01, 0.011, 0.009, 0.01, 0.0105];
        let mut drho = [0.3, -0.1, 0.25, 0.05, 0.4];
        let part = [0.01, -0.02, 0.0, 0.03, -0.01];
        let before = volume_rate(&density, &mass, &drho, &part);
        assert!(before.abs() > 1e-3);
        let kappa = hold_volume(&density, &mass, &mut drho, &part);
        assert!(kappa > 0.0);
        let after = volume_rate(&density, &mass, &drho, &part);
        assert!(after.abs() < 1e-16, "{after}");
    }

    #[test]
    fn rates_that_keep_the_volume_are_left_alone() {
        // equal and opposite volume rates of two equal particles
        let density = [1.0, 1.0, 1.0];
        let mass = [0.5, 0.5, 0.2];
        let mut drho = [0.2, -0.2, 0.0];
        let kappa = hold_volume(&density, &mass, &mut drho, &[0.0; 3]);
        assert_eq!(kappa, 0.0);
        assert_eq!(drho, [0.2, -0.2, 0.0]);
    }

    #[test]
    fn a_uniform_compression_is_removed_whole() {
        // every particle compressing at the same relative rate: all of it is removed
        let density = [1.0, 2.0, 4.0];
        let mass = [1.0, 2.0, 4.0];
        let mut drho = density.map(|r| 0.25 * r);
        let kappa = hold_volume(&density, &mass, &mut drho, &[0.0; 3]);
        assert!((kappa - 0.25).abs() < 1e-15);
        assert!(drho.iter().all(|d| d.abs() < 1e-15), "{drho:?}");
    }
}
