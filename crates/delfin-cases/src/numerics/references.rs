//! The published reference values of the validation studies, read from the data file
//! `data/references.toml` (compiled in), so that the numbers and their sources live in one
//! file, not in code.

use serde_json::{Map, Value};

const TEXT: &str = include_str!("../../data/references.toml");

fn table() -> toml::Table {
    toml::from_str(TEXT).expect("data/references.toml parses (checked by a test)")
}

fn json(t: &toml::Table) -> Map<String, Value> {
    t.iter()
        .filter(|(_, v)| !v.is_table())
        .map(|(k, v)| {
            (
                k.clone(),
                serde_json::to_value(v).expect("TOML values are JSON values"),
            )
        })
        .collect()
}

/// The entries of case `case`'s table (sub-tables left out).
pub fn of(case: &str) -> Map<String, Value> {
    table()
        .get(case)
        .and_then(|v| v.as_table())
        .map(json)
        .unwrap_or_default()
}

/// The entries of the sub-table `key` of case `case`'s table (e.g. `cylinder`, `re100`).
pub fn of_sub(case: &str, key: &str) -> Map<String, Value> {
    table()
        .get(case)
        .and_then(|v| v.get(key))
        .and_then(|v| v.as_table())
        .map(json)
        .unwrap_or_default()
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_data_file_parses() {
        let re100 = super::of_sub("cylinder", "re100");
        assert_eq!(
            re100["strouhal_reference"],
            serde_json::json!([0.164, 0.170])
        );
    }
}
