//! Cases with walls and bodies: their set-up (fluid, ghosts, box, scheme), the run driver that
//! writes a run directory, and the presets (`hydrostatic`, `poiseuille`, `couette`, `cavity`,
//! `cylinder`).

pub mod cavity;
pub mod channel;
pub mod cylinder;
pub mod driver;
pub mod geometry;
pub mod hydrostatic;
pub mod presets;
pub mod validation;

use delfin_core::{Boundary, Domain, ParticleSet, SchemeParameters};

/// Everything a run needs, built by a preset from its parameters.
pub struct Setup {
    /// Case name.
    pub case: &'static str,
    /// Scheme parameters.
    pub parameters: SchemeParameters,
    /// Fluid particles.
    pub fluid: ParticleSet<2>,
    /// Walls and bodies.
    pub boundary: Boundary<2>,
    /// The box.
    pub domain: Domain<2>,
    /// End time.
    pub tf: f64,
    /// Time between outputs.
    pub output_interval: f64,
}

/// Scheme parameters for a case with walls: the preset, with the viscous time-step factor
/// halved for the no-slip ghosts (see [`SchemeParameters::viscous_dt_factor`]).
pub fn wall_parameters(
    kind: delfin_core::SchemeKind,
    dx: f64,
    rho0: f64,
    c0: f64,
    nu: f64,
    u_ref: f64,
) -> SchemeParameters {
    let mut p = SchemeParameters::preset(kind, dx, rho0, c0, nu, u_ref);
    p.viscous_dt_factor = 0.0625;
    p
}

/// Number of ghost layers for a scheme: the kernel support in lattice spacings, rounded up.
pub fn ghost_layers(parameters: &SchemeParameters) -> usize {
    (parameters.support() / parameters.dx - 1e-9).ceil() as usize
}

/// Parses a scheme name for a case with walls: the δ-SPH family, or WCSPH, TVF and EDAC with
/// PySPH's wall treatments (fixed and prescribed bodies only).
pub fn wall_scheme(name: &str) -> Result<delfin_core::SchemeKind, crate::ParameterError> {
    use delfin_core::SchemeKind;
    const ALLOWED: &str =
        "a scheme with walls: delta-plus, delta-sph, iteration1, iteration2, iteration3, wcsph, tvf, edac";
    let kind: SchemeKind = name.parse().map_err(|_| crate::ParameterError {
        field: "scheme",
        value: name.to_string(),
        allowed: ALLOWED,
    })?;
    if !(kind.is_delta_family()
        || matches!(kind, SchemeKind::Wcsph | SchemeKind::Tvf | SchemeKind::Edac))
    {
        return Err(crate::ParameterError {
            field: "scheme",
            value: name.to_string(),
            allowed: ALLOWED,
        });
    }
    Ok(kind)
}

/// Checks `lo ≤ value ≤ hi`.
pub(crate) fn check_range<T: PartialOrd + std::fmt::Display>(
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
            value: value.to_string(),
            allowed,
        })
    }
}

/// Checks that a float is finite and strictly positive.
pub(crate) fn check_positive(field: &'static str, value: f64) -> Result<(), crate::ParameterError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(crate::ParameterError {
            field,
            value: value.to_string(),
            allowed: "a finite number > 0",
        })
    }
}
