//! Parameter checks every case shares: ranges, positive numbers, and the names a user types
//! (scheme, viscous term) parsed into typed values once, with every "allowed" list generated
//! from the one list of names.

use super::error::{short_value, ParameterError};

/// Refuses a viscous term's pair form the scheme `kind` does not take: Morris's form and the
/// corrected one are for the δ family only (WCSPH, TVF and EDAC have their own viscous terms).
pub fn viscous_term(
    kind: delfin_core::SchemeKind,
    term: delfin_core::ViscousTerm,
) -> Result<delfin_core::ViscousTerm, ParameterError> {
    if term != delfin_core::ViscousTerm::Monaghan && !kind.is_delta_family() {
        return Err(ParameterError {
            field: "viscous_term",
            value: term.name().into(),
            allowed: "monaghan with wcsph, tvf and edac (their own viscous terms)",
        });
    }
    Ok(term)
}

/// Refuses `fixed_volume` for the schemes that do not implement it (WCSPH, TVF, EDAC).
pub fn check_fixed_volume(kind: delfin_core::SchemeKind, on: bool) -> Result<(), ParameterError> {
    if on && !kind.is_delta_family() {
        return Err(ParameterError {
            field: "fixed_volume",
            value: "true".into(),
            allowed: "false with wcsph, tvf and edac (the δ family's schemes hold the volume)",
        });
    }
    Ok(())
}

/// Parses the `scheme` parameter: the δ-SPH family, or WCSPH, TVF and EDAC with PySPH's wall
/// treatments (fixed and prescribed bodies only). A bad name lists every scheme.
pub fn scheme(name: &str) -> Result<delfin_core::SchemeKind, ParameterError> {
    name.parse().map_err(|_| ParameterError {
        field: "scheme",
        value: short_value(name.to_string()),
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
) -> Result<(), ParameterError> {
    if value >= lo && value <= hi {
        Ok(())
    } else {
        Err(ParameterError {
            field,
            value: short_value(value.to_string()),
            allowed,
        })
    }
}

/// Checks that a float is finite and strictly positive.
pub fn check_positive(field: &'static str, value: f64) -> Result<(), ParameterError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(ParameterError {
            field,
            value: short_value(value.to_string()),
            allowed: "a finite number > 0",
        })
    }
}

#[cfg(test)]
mod tests {
    use super::viscous_term;
    use delfin_core::{SchemeKind, ViscousTerm};

    #[test]
    fn morris_and_corrected_are_refused_outside_the_delta_family() {
        let morris = ViscousTerm::Morris;
        assert_eq!(viscous_term(SchemeKind::DeltaPlus, morris), Ok(morris));
        let monaghan = ViscousTerm::Monaghan;
        assert_eq!(viscous_term(SchemeKind::Edac, monaghan), Ok(monaghan));
        for kind in [SchemeKind::Wcsph, SchemeKind::Tvf, SchemeKind::Edac] {
            let e = viscous_term(kind, morris).unwrap_err();
            assert_eq!((e.field, e.value.as_str()), ("viscous_term", "morris"));
            let e = viscous_term(kind, ViscousTerm::Corrected).unwrap_err();
            assert_eq!((e.field, e.value.as_str()), ("viscous_term", "corrected"));
        }
        let corrected = ViscousTerm::Corrected;
        assert_eq!(
            viscous_term(SchemeKind::DeltaPlus, corrected),
            Ok(corrected)
        );
    }

    #[test]
    fn an_unknown_name_is_refused_where_the_case_file_gives_it() {
        #[derive(serde::Deserialize)]
        #[allow(dead_code)]
        struct Parameters {
            #[serde(with = "crate::case::names::viscous_term")]
            viscous_term: ViscousTerm,
        }
        let mut input = crate::case::file::CaseInput::from_preset("any");
        input
            .apply_sets(&["viscous_term=laplacian".into()])
            .unwrap();
        let e = input
            .typed::<Parameters>()
            .err()
            .expect("refused")
            .to_string();
        for word in ["--set viscous_term", "laplacian", ViscousTerm::allowed()] {
            assert!(e.contains(word), "{word}: {e}");
        }
    }
}
