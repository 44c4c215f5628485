//! CSV tables of numbers.
//!
//! Numbers are written so that they parse back to exactly the same `f64`:
//! `{}` formatting (shortest round-trip decimal), switching to `{:e}` for
//! magnitudes below 1e-5 or from 1e16 on, where `{}` would print very long
//! digit strings. Non-finite values are written as `NaN`, `inf`, `-inf`
//! (understood by Python, NumPy and pandas). Lines end with `\n`; header
//! fields containing `,`, `"` or line breaks are quoted as in RFC 4180.

use crate::atomic_write;
use crate::num::fmt_roundtrip;
use std::fs::{File, OpenOptions};
use std::io::{self, Write};
use std::path::{Path, PathBuf};

/// Writes a whole CSV table atomically (see [`atomic_write`]).
///
/// # Errors
/// `InvalidInput` if a row's length differs from the header's (nothing is
/// written then); I/O errors from writing.
pub fn write_csv(
    path: &Path,
    header: &[&str],
    rows: impl IntoIterator<Item = Vec<f64>>,
) -> io::Result<()> {
    let mut text = header_line(header);
    for (i, row) in rows.into_iter().enumerate() {
        check_row(header.len(), &row, i)?;
        push_row(&mut text, &row);
    }
    atomic_write(path, text.as_bytes())
}

/// A CSV file that grows by one row at a time, e.g. a time series written during
/// a run. Each row is written with a single `write` call and flushed to the
/// operating system immediately, so other programs can follow the file while
/// the run goes on and a crash loses at most the row being written.
#[derive(Debug)]
pub struct CsvAppender {
    file: File,
    path: PathBuf,
    columns: usize,
    rows: usize,
}

impl CsvAppender {
    /// Creates (or truncates) the file at `path` and writes the header line.
    pub fn create(path: &Path, header: &[&str]) -> io::Result<Self> {
        atomic_write(path, header_line(header).as_bytes())?;
        Self::open_append(path, header.len(), 0)
    }

    /// Continues an existing table after a restart: keeps the rows whose first
    /// column is `<= t_max` (the time of the checkpoint restarted from), drops
    /// later rows and any incomplete last line, and appends after them. Creates
    /// the file when it does not exist.
    ///
    /// # Errors
    /// `InvalidData` if the existing header differs from `header`; I/O errors.
    pub fn resume(path: &Path, header: &[&str], t_max: f64) -> io::Result<Self> {
        match Self::kept_rows(path, header, t_max) {
            Ok(kept) => Self::resume_with(path, header, kept),
            Err(e) if e.kind() == io::ErrorKind::NotFound => Self::create(path, header),
            Err(e) => Err(e),
        }
    }

    /// What [`resume`](Self::resume) would keep of the table at `path`, worked out
    /// without writing anything, so that a caller can check every file of a run
    /// before it changes any.
    ///
    /// # Errors
    /// `NotFound` when there is no file; `InvalidData` if its header differs
    /// from `header`; other I/O errors.
    pub fn kept_rows(path: &Path, header: &[&str], t_max: f64) -> io::Result<KeptRows> {
        let text = std::fs::read_to_string(path)?;
        let want = header_line(header);
        let mut lines = text.split_inclusive('\n');
        if lines.next() != Some(want.as_str()) {
            return Err(io::Error::new(
                io::ErrorKind::InvalidData,
                format!(
                    "{}: header differs from {:?}",
                    path.display(),
                    want.trim_end()
                ),
            ));
        }
        let mut kept = want.clone();
        let mut times = Vec::new();
        for line in lines.filter(|l| l.ends_with('\n')) {
            let first = line.split(',').next().unwrap_or("").trim();
            match first.parse::<f64>() {
                Ok(t) if t <= t_max => {
                    kept.push_str(line);
                    times.push(t);
                }
                _ => {}
            }
        }
        let changed = kept.len() != text.len();
        Ok(KeptRows {
            text: kept,
            times,
            changed,
        })
    }

    /// Continues the table at `path` with the rows `kept` (from
    /// [`kept_rows`](Self::kept_rows)): rewrites the file (atomically) if rows are
    /// dropped, and appends after them.
    pub fn resume_with(path: &Path, header: &[&str], kept: KeptRows) -> io::Result<Self> {
        if kept.changed {
            atomic_write(path, kept.text.as_bytes())?;
        }
        Self::open_append(path, header.len(), kept.times.len())
    }

    fn open_append(path: &Path, columns: usize, rows: usize) -> io::Result<Self> {
        let file = OpenOptions::new().append(true).open(path)?;
        Ok(Self {
            file,
            path: path.to_owned(),
            columns,
            rows,
        })
    }

    /// Appends one row and flushes it.
    ///
    /// # Errors
    /// `InvalidInput` if `row.len()` differs from the number of header columns;
    /// I/O errors.
    pub fn append_row(&mut self, row: &[f64]) -> io::Result<()> {
        check_row(self.columns, row, self.rows)?;
        let mut line = String::new();
        push_row(&mut line, row);
        self.file.write_all(line.as_bytes())?;
        self.file.flush()?;
        self.rows += 1;
        Ok(())
    }

    /// Number of data rows in the file (including rows kept by
    /// [`resume`](Self::resume)).
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// The path of the CSV file.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

/// The rows of a table that a resume keeps ([`CsvAppender::kept_rows`]).
#[derive(Debug, Clone)]
pub struct KeptRows {
    text: String,
    /// The first column (the time) of each kept row, in order.
    pub times: Vec<f64>,
    changed: bool,
}

fn check_row(columns: usize, row: &[f64], index: usize) -> io::Result<()> {
    if row.len() == columns {
        Ok(())
    } else {
        Err(io::Error::new(
            io::ErrorKind::InvalidInput,
            format!(
                "row {index} has {} values, header has {columns} columns",
                row.len()
            ),
        ))
    }
}

fn header_line(header: &[&str]) -> String {
    let fields: Vec<String> = header.iter().map(|h| quote(h)).collect();
    let mut s = fields.join(",");
    s.push('\n');
    s
}

fn quote(field: &str) -> String {
    if field.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", field.replace('"', "\"\""))
    } else {
        field.to_owned()
    }
}

fn push_row(out: &mut String, row: &[f64]) {
    for (i, v) in row.iter().enumerate() {
        if i > 0 {
            out.push(',');
        }
        out.push_str(&fmt_roundtrip(*v));
    }
    out.push('\n');
}
