//! Cases with walls and bodies (`cavity`, `poiseuille`, `couette`, `hydrostatic`,
//! `cylinder`): one file each, with its parameters, set-up (fluid, ghosts, box, scheme),
//! monitor and validation study; the lattices and wall layers they share (`geometry.rs`).

pub mod cavity;
pub mod channel;
pub mod cylinder;
pub mod geometry;
pub mod hydrostatic;

use delfin_core::SchemeParameters;
/// Scheme parameters for a case with walls: the preset, with the viscous time-step factor
/// halved for the no-slip ghosts (see
/// [`TimeStep::viscous_factor`](delfin_core::schemes::TimeStep::viscous_factor)).
pub fn wall_parameters(
    kind: delfin_core::SchemeKind,
    dx: f64,
    rho0: f64,
    c0: f64,
    nu: f64,
    u_ref: f64,
) -> SchemeParameters {
    let mut p = SchemeParameters::preset(kind, dx, rho0, c0, nu, u_ref);
    p.time_step.viscous_factor = 0.0625;
    p
}

/// The viscous term's pair form named `name` (`delfin_core::ViscousTerm`: `monaghan`, the
/// default, or `morris`); Morris's form is refused for WCSPH, TVF and EDAC, which have their
/// own viscous terms.
pub fn viscous_term(
    kind: delfin_core::SchemeKind,
    name: &str,
) -> Result<delfin_core::ViscousTerm, crate::ParameterError> {
    use delfin_core::ViscousTerm;
    let term = ViscousTerm::parse(name).ok_or_else(|| crate::ParameterError {
        field: "viscous_term",
        value: name.into(),
        allowed: ViscousTerm::allowed(),
    })?;
    if term != ViscousTerm::Monaghan && !kind.is_delta_family() {
        return Err(crate::ParameterError {
            field: "viscous_term",
            value: name.into(),
            allowed: "monaghan with wcsph, tvf and edac (their own viscous terms)",
        });
    }
    Ok(term)
}

/// Refuses `fixed_volume` for the schemes that do not implement it (WCSPH, TVF, EDAC).
pub fn check_fixed_volume(
    kind: delfin_core::SchemeKind,
    on: bool,
) -> Result<(), crate::ParameterError> {
    if on && !kind.is_delta_family() {
        return Err(crate::ParameterError {
            field: "fixed_volume",
            value: "true".into(),
            allowed: "false with wcsph, tvf and edac (the δ family's schemes hold the volume)",
        });
    }
    Ok(())
}

/// Number of ghost layers for a scheme: the kernel support in lattice spacings, rounded up.
pub fn ghost_layers(parameters: &SchemeParameters) -> usize {
    (parameters.support() / parameters.dx - 1e-9).ceil() as usize
}

/// Parses the `scheme` parameter: the δ-SPH family, or WCSPH, TVF and EDAC with PySPH's wall
/// treatments (fixed and prescribed bodies only).
pub fn scheme(name: &str) -> Result<delfin_core::SchemeKind, crate::ParameterError> {
    name.parse().map_err(|_| crate::ParameterError {
        field: "scheme",
        value: name.to_string(),
        allowed: delfin_core::SchemeKind::allowed(),
    })
}

/// Checks `lo ≤ value ≤ hi`.
pub fn check_range<T: PartialOrd + std::fmt::Display>(
    field: &'static str,
    value: T,
    lo: T,
    hi: T,
    allowed: &'static str,
) -> Result<(), crate::ParameterError> {
    if value >= lo && value <= hi {
        Ok(())
    } else {
        Err(crate::ParameterError {
            field,
            value: crate::error::short_value(value.to_string()),
            allowed,
        })
    }
}

/// Checks that a float is finite and strictly positive.
pub fn check_positive(field: &'static str, value: f64) -> Result<(), crate::ParameterError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(crate::ParameterError {
            field,
            value: crate::error::short_value(value.to_string()),
            allowed: "a finite number > 0",
        })
    }
}

#[cfg(test)]
mod tests {
    use super::viscous_term;
    use delfin_core::{SchemeKind, ViscousTerm};

    #[test]
    fn viscous_term_names_and_refusals() {
        assert_eq!(
            viscous_term(SchemeKind::DeltaPlus, "morris"),
            Ok(ViscousTerm::Morris)
        );
        assert_eq!(
            viscous_term(SchemeKind::Edac, "monaghan"),
            Ok(ViscousTerm::Monaghan)
        );
        for (kind, name) in [
            (SchemeKind::DeltaPlus, "laplacian"),
            (SchemeKind::Wcsph, "morris"),
            (SchemeKind::Tvf, "morris"),
        ] {
            let e = viscous_term(kind, name).unwrap_err();
            assert_eq!((e.field, e.value.as_str()), ("viscous_term", name));
        }
    }
}
