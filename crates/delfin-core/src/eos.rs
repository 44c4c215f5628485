//! Equations of state.
//!
//! Linear (Sun et al. 2017, Eq. 2; docs/theory.md §2.1): `p = c0² (ρ − ρ0)`, with the inverse
//! `ρ = ρ0 + p / c0²`. Tait (PySPH's `TaitEOS`, Monaghan 1994): `p = (ρ0 c0²/γ)[(ρ/ρ0)^γ − 1]`.
//! Linear with background factor (Adami et al. 2013, PySPH's `StateEquation`):
//! `p = p0 (ρ/ρ0 − b)`.

/// An equation of state p(ρ).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum EquationOfState {
    /// `p = c0² (ρ − ρ0)`.
    Linear {
        /// Reference density ρ0.
        rho0: f64,
        /// Artificial speed of sound c0.
        c0: f64,
    },
    /// `p = (ρ0 c0²/γ)[(ρ/ρ0)^γ − 1]`.
    Tait {
        /// Reference density ρ0.
        rho0: f64,
        /// Artificial speed of sound c0.
        c0: f64,
        /// Exponent γ.
        gamma: f64,
    },
    /// `p = p0 (ρ/ρ0 − b)`.
    Background {
        /// Reference density ρ0.
        rho0: f64,
        /// Reference pressure p0.
        p0: f64,
        /// Offset b (1 for Adami's TVF).
        b: f64,
    },
}

impl EquationOfState {
    /// Pressure from density.
    #[inline(always)]
    pub fn pressure(&self, rho: f64) -> f64 {
        match *self {
            EquationOfState::Linear { rho0, c0 } => c0 * c0 * (rho - rho0),
            EquationOfState::Tait { rho0, c0, gamma } => {
                rho0 * c0 * c0 / gamma * ((rho / rho0).powf(gamma) - 1.0)
            }
            EquationOfState::Background { rho0, p0, b } => p0 * (rho / rho0 - b),
        }
    }

    /// Density from pressure (the inverse).
    #[inline(always)]
    pub fn density(&self, p: f64) -> f64 {
        match *self {
            EquationOfState::Linear { rho0, c0 } => rho0 + p / (c0 * c0),
            EquationOfState::Tait { rho0, c0, gamma } => {
                rho0 * (1.0 + gamma * p / (rho0 * c0 * c0)).powf(1.0 / gamma)
            }
            EquationOfState::Background { rho0, p0, b } => rho0 * (p / p0 + b),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse_round_trips() {
        for eos in [
            EquationOfState::Linear {
                rho0: 1000.0,
                c0: 15.0,
            },
            EquationOfState::Tait {
                rho0: 1.0,
                c0: 10.0,
                gamma: 7.0,
            },
            EquationOfState::Background {
                rho0: 1.0,
                p0: 100.0,
                b: 1.0,
            },
        ] {
            for rho in [0.98, 1.0, 1.03] {
                let r = eos.density(eos.pressure(rho));
                assert!((r - rho).abs() < 1e-12, "{eos:?} {rho} -> {r}");
            }
        }
    }
}
