//! The names a user types in a case file, read into typed values once, when the case is read
//! (`#[serde(with = "crate::case::names::scheme")]` on a `SchemeKind` field): a case's code
//! never parses a name again, and a bad name is refused, with every allowed name listed from
//! the one list, where the case file gives it.

/// `scheme = "delta-plus"`: a [`delfin_core::SchemeKind`] by its name.
pub mod scheme {
    use delfin_core::SchemeKind;
    use serde::{Deserialize, Deserializer, Serializer};

    /// Writes the scheme's name.
    pub fn serialize<S: Serializer>(kind: &SchemeKind, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(kind.name())
    }

    /// Reads a scheme's name; refuses any other, listing the schemes.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<SchemeKind, D::Error> {
        let name = String::deserialize(d)?;
        name.parse().map_err(|_| {
            serde::de::Error::custom(format!(
                "unknown scheme `{}` (allowed: {})",
                crate::case::file::shorten(&name),
                SchemeKind::allowed()
            ))
        })
    }
}

/// `viscous_term = "morris"`: a [`delfin_core::ViscousTerm`] by its name.
pub mod viscous_term {
    use delfin_core::ViscousTerm;
    use serde::{Deserialize, Deserializer, Serializer};

    /// Writes the pair form's name.
    pub fn serialize<S: Serializer>(term: &ViscousTerm, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(term.name())
    }

    /// Reads a pair form's name; refuses any other, listing the forms.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<ViscousTerm, D::Error> {
        parse(&String::deserialize(d)?)
    }

    /// The form named `name`, or the error that lists the forms.
    pub(super) fn parse<E: serde::de::Error>(name: &str) -> Result<ViscousTerm, E> {
        ViscousTerm::parse(name).ok_or_else(|| {
            E::custom(format!(
                "unknown viscous term `{}` (allowed: {})",
                crate::case::file::shorten(name),
                ViscousTerm::allowed()
            ))
        })
    }
}

/// An optional `viscous_term` (absent: the scheme's own), by its name.
pub mod optional_viscous_term {
    use delfin_core::ViscousTerm;
    use serde::{Deserialize, Deserializer, Serializer};

    /// Writes the pair form's name (a field that skips `None`).
    pub fn serialize<S: Serializer>(term: &Option<ViscousTerm>, s: S) -> Result<S::Ok, S::Error> {
        match term {
            Some(t) => s.serialize_str(t.name()),
            None => s.serialize_none(),
        }
    }

    /// Reads a pair form's name.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Option<ViscousTerm>, D::Error> {
        super::viscous_term::parse(&String::deserialize(d)?).map(Some)
    }
}

/// `naca = "0012"`: a symmetric NACA four-digit section by its name, kept as the name; a bare
/// number (`naca = 12`, or `--set naca=2412`, which TOML reads as an integer) is read as the
/// four digits it stands for, so that the range check names the section the user meant.
pub mod naca {
    use serde::{Deserialize, Deserializer};

    /// A name or a number of up to four digits.
    #[derive(Deserialize)]
    #[serde(untagged)]
    enum Given {
        Name(String),
        Number(i64),
    }

    /// Reads the section's name (a string, or a number written as four digits).
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<String, D::Error> {
        match Given::deserialize(d)? {
            Given::Name(s) => Ok(s),
            Given::Number(n) if (0..=9999).contains(&n) => Ok(format!("{n:04}")),
            Given::Number(n) => Err(serde::de::Error::custom(format!(
                "`{n}` is not a NACA four-digit name (allowed: \"00TT\", TT from 04 to 30)"
            ))),
        }
    }
}
