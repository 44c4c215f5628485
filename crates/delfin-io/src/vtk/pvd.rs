//! `.pvd` collection files: a list of snapshot files with their times.

use super::xml::escape_attr;
use crate::atomic_write;
use crate::num::fmt_roundtrip;
use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;
use std::fmt::Write as _;
use std::io;
use std::path::{Path, PathBuf};

/// A ParaView `.pvd` collection that grows one snapshot at a time.
///
/// Each [`Collection::add`] rewrites the whole `.pvd` atomically, so after a
/// crash the file is still valid and lists exactly the snapshots added before
/// it. Add a snapshot only after its `.vtu` has been written (which
/// [`write_points`](super::write_points) does atomically), and the `.pvd` never
/// refers to a missing or partial file.
///
/// File names are stored as given and are resolved by ParaView relative to the
/// directory of the `.pvd` file.
#[derive(Debug, Clone)]
pub struct Collection {
    path: PathBuf,
    entries: Vec<(f64, String)>,
}

impl Collection {
    /// Starts a new, empty collection at `path`. Nothing is written until the
    /// first [`add`](Self::add); an existing file there is then replaced.
    pub fn new(path: impl Into<PathBuf>) -> Self {
        Self {
            path: path.into(),
            entries: Vec::new(),
        }
    }

    /// A collection at `path` listing `entries` (time, file name relative to the
    /// `.pvd`'s directory); nothing is written until [`write`](Self::write) or the
    /// next [`add`](Self::add).
    pub fn with_entries(path: impl Into<PathBuf>, entries: Vec<(f64, String)>) -> Self {
        Self {
            path: path.into(),
            entries,
        }
    }

    /// Continues the collection at `path` (for restarts): re-reads the
    /// snapshots an existing `.pvd` lists, or starts empty when there is no
    /// file. Combine with [`truncate_after`](Self::truncate_after) to forget
    /// snapshots later than the checkpoint the run restarts from.
    ///
    /// # Errors
    /// I/O errors other than "not found"; `InvalidData` if the file is not a
    /// readable `.pvd`.
    pub fn resume(path: impl Into<PathBuf>) -> io::Result<Self> {
        let path = path.into();
        let entries = match std::fs::read_to_string(&path) {
            Ok(text) => parse_pvd(&text)?,
            Err(e) if e.kind() == io::ErrorKind::NotFound => Vec::new(),
            Err(e) => return Err(e),
        };
        Ok(Self { path, entries })
    }

    /// Appends a snapshot (`file_name_relative` is relative to the `.pvd`'s
    /// directory) at `time` and rewrites the `.pvd` atomically.
    ///
    /// # Errors
    /// `InvalidInput` if `time` is not finite; I/O errors from writing (the
    /// snapshot is then not kept in the collection either).
    pub fn add(&mut self, time: f64, file_name_relative: &str) -> io::Result<()> {
        if !time.is_finite() {
            return Err(io::Error::new(
                io::ErrorKind::InvalidInput,
                format!("snapshot time must be finite, got {time}"),
            ));
        }
        self.entries.push((time, file_name_relative.to_owned()));
        let result = self.write();
        if result.is_err() {
            self.entries.pop();
        }
        result
    }

    /// Drops all snapshots with a time greater than `time` and rewrites the
    /// `.pvd` (if anything was dropped).
    pub fn truncate_after(&mut self, time: f64) -> io::Result<()> {
        let before = self.entries.len();
        self.entries.retain(|(t, _)| *t <= time);
        if self.entries.len() != before {
            self.write()?;
        }
        Ok(())
    }

    /// The snapshots listed so far, as `(time, file name)` in insertion order.
    pub fn entries(&self) -> &[(f64, String)] {
        &self.entries
    }

    /// The path of the `.pvd` file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Writes the current list to the `.pvd` file atomically.
    pub fn write(&self) -> io::Result<()> {
        atomic_write(&self.path, render_pvd(&self.entries).as_bytes())
    }
}

/// Renders the `.pvd` XML text for the given entries.
fn render_pvd(entries: &[(f64, String)]) -> String {
    let mut s = String::from("<?xml version=\"1.0\"?>\n");
    s.push_str("<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n");
    s.push_str("  <Collection>\n");
    for (t, file) in entries {
        let _ = writeln!(
            s,
            "    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>",
            fmt_roundtrip(*t),
            escape_attr(file)
        );
    }
    s.push_str("  </Collection>\n</VTKFile>\n");
    s
}

/// Parses the `DataSet` entries of a `.pvd` file.
fn parse_pvd(text: &str) -> io::Result<Vec<(f64, String)>> {
    let mut reader = Reader::from_str(text);
    let mut entries = Vec::new();
    let mut saw_collection = false;
    loop {
        match reader.read_event().map_err(bad)? {
            Event::Start(e) | Event::Empty(e) => match e.name().as_ref() {
                b"VTKFile" => {
                    let ty = attr(&e, "type")?;
                    if ty.as_deref() != Some("Collection") {
                        return Err(bad(format!("VTKFile type is {ty:?}, not \"Collection\"")));
                    }
                    saw_collection = true;
                }
                b"DataSet" => {
                    let t = attr(&e, "timestep")?.unwrap_or_else(|| "0".into());
                    let t: f64 = t
                        .trim()
                        .parse()
                        .map_err(|_| bad(format!("bad timestep {t:?}")))?;
                    let file = attr(&e, "file")?.ok_or_else(|| bad("DataSet without file"))?;
                    entries.push((t, file));
                }
                _ => {}
            },
            Event::Eof => break,
            _ => {}
        }
    }
    if !saw_collection {
        return Err(bad("no <VTKFile type=\"Collection\"> element"));
    }
    Ok(entries)
}

/// The unescaped value of attribute `key`, if present.
fn attr(e: &BytesStart, key: &str) -> io::Result<Option<String>> {
    for a in e.attributes() {
        let a = a.map_err(bad)?;
        if a.key.as_ref() == key.as_bytes() {
            return Ok(Some(a.unescape_value().map_err(bad)?.into_owned()));
        }
    }
    Ok(None)
}

fn bad(e: impl ToString) -> io::Error {
    io::Error::new(io::ErrorKind::InvalidData, e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn render_and_parse_round_trip() {
        let entries = vec![
            (0.0, "a.vtu".to_string()),
            (0.1, "dir/b&c.vtu".to_string()),
            (1e-9, "c.vtu".to_string()),
        ];
        let text = render_pvd(&entries);
        assert_eq!(parse_pvd(&text).unwrap(), entries);
    }

    #[test]
    fn rejects_non_collections() {
        assert!(parse_pvd("<VTKFile type=\"UnstructuredGrid\"/>").is_err());
        assert!(parse_pvd("hello").is_err());
        assert!(parse_pvd(
            "<VTKFile type=\"Collection\"><DataSet timestep=\"x\" file=\"a\"/></VTKFile>"
        )
        .is_err());
    }

    #[test]
    fn resume_and_truncate() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("run.pvd");
        assert!(Collection::resume(&p).unwrap().entries().is_empty());
        let mut c = Collection::new(&p);
        for i in 0..4 {
            c.add(i as f64 * 0.5, &format!("s{i}.vtu")).unwrap();
        }
        assert!(c.add(f64::NAN, "bad.vtu").is_err());
        let mut c2 = Collection::resume(&p).unwrap();
        assert_eq!(c2.entries(), c.entries());
        c2.truncate_after(0.5).unwrap();
        c2.add(0.75, "s_restart.vtu").unwrap();
        let times: Vec<f64> = Collection::resume(&p)
            .unwrap()
            .entries()
            .iter()
            .map(|e| e.0)
            .collect();
        assert_eq!(times, vec![0.0, 0.5, 0.75]);
    }
}
