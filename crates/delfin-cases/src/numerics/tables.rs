//! Tables and text files a study or a case's summary reads and writes: the numeric CSV
//! series the driver writes, read back by column, and text written atomically.

use crate::case::error::CaseError;
use std::path::Path;

/// Writes `text` to `dir/name` atomically (a study's tables and records).
pub fn write_text(dir: &Path, name: &str, text: &str) -> Result<(), CaseError> {
    let path = dir.join(name);
    delfin_io::atomic_write(&path, text.as_bytes()).map_err(CaseError::io(&path))
}

/// Reads a numeric CSV written by the driver.
pub fn read_csv(path: &Path) -> Result<(Vec<String>, Vec<Vec<f64>>), CaseError> {
    let text = std::fs::read_to_string(path).map_err(CaseError::io(path))?;
    let mut lines = text.lines();
    let header: Vec<String> = lines
        .next()
        .unwrap_or("")
        .split(',')
        .map(str::to_string)
        .collect();
    let rows = lines
        .map(|l| {
            l.split(',')
                .map(|v| v.parse().unwrap_or(f64::NAN))
                .collect()
        })
        .collect();
    Ok((header, rows))
}

/// The column `name` of a table read by [`read_csv`].
pub fn column(header: &[String], rows: &[Vec<f64>], name: &str) -> Vec<f64> {
    let k = header.iter().position(|h| h == name).expect("column");
    rows.iter().map(|r| r[k]).collect()
}
