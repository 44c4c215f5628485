//! The two forms of tensile-instability control (TIC) of the δ family's pressure term
//! (docs/theory.md §4.1 and §4.5).
//!
//! - `difference` (Sun, Zhang, Marrone & Ming 2018, AOR 72:60, Eq. 9 as cited): the pair takes
//!   `F_ij = p_j − p_i` where `p_i < 0` (outside a free-surface region) and `p_j + p_i`
//!   elsewhere. A uniform tension then exerts no force on a particle whatever its neighbours'
//!   spacing, but the pair forces are no longer equal and opposite: the fluid's momentum
//!   changes by itself, and a body's load is not the reaction of what its ghosts do to the
//!   fluid (§12.2).
//! - `conservative` (delfin's; not in the papers): every pair takes
//!   `F_ij = (p_i − p_f) + (p_j − p_f)`, with the floor `p_f = min(0, min_k p_k)` over the
//!   fluid and the ghosts at that stage. Every pair factor is then non-negative, so no pair
//!   attracts (the pairwise attraction of the symmetric form under tension is what the tensile
//!   instability feeds on, Swegle, Hicks & Attaway 1995), and the form stays symmetric, so the
//!   pair forces are equal and opposite: linear and angular momentum are conserved pair by
//!   pair, and the loads on a body are exactly minus the momentum its ghosts give the fluid.
//!   A constant added to the pressure changes no pressure gradient; it enters only through the
//!   zero-order error `Σ_j ∇W_ij V_j`, as a positive pressure does in the symmetric form
//!   everywhere. It needs a flow without a free surface: a free surface at a raised pressure
//!   would be pushed apart.
//!
//! A form of the pair factor `A(p_i, p_j)` that is symmetric, exact for a linear pressure field
//! and zero for any uniform tension cannot exist (symmetry forces `∂A/∂p_j = ½ ∂A(p, p)/∂p` on
//! the diagonal, so `A(p, p) = 0` for all `p < 0` would make the gradient vanish too): a
//! conservative TIC needs a reference that does not vary from pair to pair, hence one floor for
//! the whole fluid.

use std::sync::OnceLock;

/// Which form tensile-instability control takes where it is on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TicForm {
    /// `p_j − p_i` where `p_i < 0` (Sun et al. 2018; the δ⁺-SPH preset's).
    #[default]
    Difference,
    /// `(p_i − p_f) + (p_j − p_f)` with one floor `p_f ≤ 0` for the whole fluid.
    Conservative,
}

impl TicForm {
    /// Every form.
    pub const ALL: [TicForm; 2] = [TicForm::Difference, TicForm::Conservative];

    /// The case-file name.
    pub fn name(self) -> &'static str {
        match self {
            TicForm::Difference => "difference",
            TicForm::Conservative => "conservative",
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
    pub fn parse(name: &str) -> Option<TicForm> {
        Self::ALL.into_iter().find(|v| v.name() == name)
    }
}

/// The conservative form's floor `p_f = min(0, min_k p_k)` over `pressures` (fluid then
/// ghosts). A minimum does not depend on the order it is taken in, so the floor is the same for
/// any thread count.
pub fn pressure_floor(pressures: &[f64]) -> f64 {
    pressures.iter().fold(0.0, |f, &p| f.min(p))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_unknown_names_are_refused() {
        for v in TicForm::ALL {
            assert_eq!(TicForm::parse(v.name()), Some(v));
        }
        assert_eq!(TicForm::parse("symmetric"), None);
        assert_eq!(TicForm::default(), TicForm::Difference);
        assert_eq!(TicForm::allowed(), "difference, conservative");
    }

    #[test]
    fn the_floor_is_the_lowest_pressure_or_zero() {
        assert_eq!(pressure_floor(&[1.0, 2.0]), 0.0);
        assert_eq!(pressure_floor(&[1.0, -2.0, -0.5]), -2.0);
        assert_eq!(pressure_floor(&[]), 0.0);
    }
}
