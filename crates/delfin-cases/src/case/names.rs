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
