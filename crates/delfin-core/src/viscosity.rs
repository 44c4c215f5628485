//! Viscosity, below both the schemes and the walls: the pair form of the δ family's physical
//! viscous term, selectable by name ([`ViscousTerm`]), and the coefficient the rates pass and
//! the loads on the bodies (`boundary/loads.rs`) multiply it by ([`Viscosity`]).
//!
//! - Monaghan (Monaghan & Gingold 1983; Sun et al. 2017, CMAME 315:25, Eq. 3):
//!   `K ν (ρ0/ρ_i) Σ_j π_ij ∇_i W_ij V_j`, `π_ij = u_ji·r_ji/|r_ji|²`, `K = 2(d + 2)`. The force of
//!   each pair lies along r_ij, so angular momentum is conserved; its response to a shear is
//!   set by the fourth moment of the particle arrangement, which on the unturned square lattice
//!   is 4 % low (docs/validation.md, finding 2).
//! - Morris (Morris, Fox & Zhu 1997, JCP 136:214, Eq. 8): `2ν (ρ0/ρ_i) Σ_j u_ij
//!   (r_ij·∇_i W_ij)/|r_ij|² V_j`, the Brookshaw Laplacian of each velocity component. Its
//!   response to any quadratic field is set by the second moment `−Σ_j V_j (W'/r) s ⊗ s`, which
//!   the lattice gives to 8e-4 in any orientation; the pair force lies along u_ij, so linear
//!   momentum is conserved and angular momentum is not exactly.
//!
//! Both are antisymmetric pair by pair, so the loads on a body stay minus the pair forces of
//! its ghosts (`boundary/loads.rs`). An inviscid run (ν = 0) takes the artificial viscosity
//! `α h c0 ρ0` (Sun et al. 2017 §2.2) in Monaghan's form whichever is chosen.

use std::sync::OnceLock;

/// Which pair form the physical viscous term takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ViscousTerm {
    /// `K ν Σ π_ij ∇W V`, Sun et al. 2017's form (the default).
    #[default]
    Monaghan,
    /// `2ν Σ u_ij (r_ij·∇W)/r² V`, Morris et al. 1997's form.
    Morris,
}

impl ViscousTerm {
    /// Every form.
    pub const ALL: [ViscousTerm; 2] = [ViscousTerm::Monaghan, ViscousTerm::Morris];

    /// The case-file name.
    pub fn name(self) -> &'static str {
        match self {
            ViscousTerm::Monaghan => "monaghan",
            ViscousTerm::Morris => "morris",
        }
    }

    /// Every form's name, joined by commas (for "allowed: …" messages).
    pub fn allowed() -> &'static str {
        static ALLOWED: OnceLock<String> = OnceLock::new();
        ALLOWED.get_or_init(|| {
            let names: Vec<&str> = Self::ALL.iter().map(|v| v.name()).collect();
            names.join(", ")
        })
    }

    /// The form of a name, `None` for an unknown one.
    pub fn parse(name: &str) -> Option<ViscousTerm> {
        Self::ALL.into_iter().find(|v| v.name() == name)
    }

    /// The pair sum's coefficient of ν: `K = 2(d + 2)` for Monaghan's form, 2 for Morris's.
    pub fn factor(self, d: usize) -> f64 {
        match self {
            ViscousTerm::Monaghan => 2.0 * (d as f64 + 2.0),
            ViscousTerm::Morris => 2.0,
        }
    }
}

/// The viscous term's coefficient `K ν ρ0`, or for inviscid runs the artificial viscosity's
/// `α h c0 ρ0` (Sun et al. 2017 §2.2), at a particle's smoothing length.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Viscosity {
    /// `K ν ρ0` with `K = 2(d + 2)`.
    Physical {
        /// `K ν`.
        k_nu: f64,
        /// ρ0.
        rho0: f64,
    },
    /// `2ν ρ0`, with the pair term in Morris et al. (1997)'s form `u_ij (r_ij·∇_i W_ij)/r²`.
    Morris {
        /// 2ν.
        two_nu: f64,
        /// ρ0.
        rho0: f64,
    },
    /// `α h c0 ρ0`.
    Artificial {
        /// α.
        alpha: f64,
        /// c0.
        c0: f64,
        /// ρ0.
        rho0: f64,
    },
}

impl Viscosity {
    /// The coefficient and pair form in `d` dimensions of `term` at viscosity `nu` (physical
    /// where `nu > 0`, otherwise the artificial one with coefficient `alpha`), reference
    /// density `rho0` and sound speed `c0` (docs/theory.md §4.2–4.4).
    pub fn new(term: ViscousTerm, d: usize, nu: f64, rho0: f64, alpha: f64, c0: f64) -> Self {
        if nu > 0.0 {
            let k_nu = term.factor(d) * nu;
            match term {
                ViscousTerm::Monaghan => Viscosity::Physical { k_nu, rho0 },
                ViscousTerm::Morris => Viscosity::Morris { two_nu: k_nu, rho0 },
            }
        } else {
            Viscosity::Artificial { alpha, c0, rho0 }
        }
    }

    /// True for Morris et al.'s pair form.
    #[inline(always)]
    pub fn is_morris(&self) -> bool {
        matches!(self, Viscosity::Morris { .. })
    }

    /// The coefficient at smoothing length `h`.
    #[inline(always)]
    pub fn coefficient(&self, h: f64) -> f64 {
        match *self {
            Viscosity::Physical { k_nu, rho0 } => k_nu * rho0,
            Viscosity::Morris { two_nu, rho0 } => two_nu * rho0,
            Viscosity::Artificial { alpha, c0, rho0 } => alpha * h * c0 * rho0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_unknown_names_are_refused() {
        for v in ViscousTerm::ALL {
            assert_eq!(ViscousTerm::parse(v.name()), Some(v));
        }
        assert_eq!(ViscousTerm::parse("fatehi"), None);
        assert_eq!(ViscousTerm::default(), ViscousTerm::Monaghan);
        assert_eq!(ViscousTerm::allowed(), "monaghan, morris");
    }
}
