//! Checkpoint files for exact restart.
//!
//! A [`Checkpoint`] is a list of named sections, each a typed array (`f64`,
//! `u64`, `u32`), a UTF-8 text (e.g. the resolved case file) or a typed record
//! (any serde value with named fields, stored as CBOR: [`Checkpoint::put_typed`]),
//! plus the name and version of the program that wrote it. Numbers are stored as raw
//! little-endian bytes, so every `f64` comes back bit for bit (NaN payloads,
//! `-0.0` and subnormals included). Files are written with [`atomic_write`],
//! so a killed process never leaves a partial checkpoint under the final name.
//!
//! # File layout
//! All integers are little-endian.
//!
//! | bytes | content |
//! |---|---|
//! | 8 | magic `DELFINCK` |
//! | 4 | format version (`u32`, [`FORMAT_VERSION`]) |
//! | 8 | payload length in bytes (`u64`) |
//! | 8 | header checksum: [`fnv1a64`] of the 20 bytes above |
//! | payload | program (`u32` length + UTF-8), section count (`u64`), then per section: name (`u32` length + UTF-8), type tag (`u8`: 1 `f64`, 2 `u64`, 3 `u32`, 4 text, 5 record), element count (`u64`; bytes for text and records), data |
//! | 8 | checksum: [`fnv1a64`] of everything before it |
//!
//! The first four fields (the framing) stay the same in every format version.
//! Version 2 added the record sections (tag 5); version 3 the pressure part of each body's
//! loads to the run's body records. A file of another version is refused, saying which
//! version it is and which this program reads.
//! The header checksum tells a truncated file (the header says more bytes
//! follow than there are) from one whose length field is corrupt.

mod decode;

use crate::atomic_write;
use decode::parse;
use serde::de::DeserializeOwned;
use serde::Serialize;
use std::path::{Path, PathBuf};

/// The file format version this code writes and reads.
pub const FORMAT_VERSION: u32 = 3;

const MAGIC: &[u8; 8] = b"DELFINCK";
/// Magic, version, payload length, header checksum.
const HEADER_LEN: usize = 8 + 4 + 8 + 8;

/// FNV-1a, 64-bit: the checksum used in checkpoint files.
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// Why a checkpoint could not be written or read, or a section fetched. Its
/// one-line `Display` is `<file>: <what>`, e.g. `out/run.ck: truncated checkpoint`.
#[derive(Debug, thiserror::Error)]
#[error("{file}: {kind}")]
pub struct CheckpointError {
    /// The file concerned, or `unsaved checkpoint` for one not read from a file.
    pub file: String,
    /// What went wrong.
    pub kind: ErrorKind,
}

/// What went wrong with a checkpoint.
#[derive(Debug, thiserror::Error)]
pub enum ErrorKind {
    /// The file could not be read (missing, permissions, ...).
    #[error("cannot read checkpoint: {0}")]
    Read(std::io::Error),
    /// The file could not be written.
    #[error("cannot write checkpoint: {0}")]
    Write(std::io::Error),
    /// The file does not start with the checkpoint magic bytes.
    #[error("not a delfin checkpoint (bad magic)")]
    BadMagic,
    /// The file uses another format version (the one given).
    #[error(
        "unsupported checkpoint format version {0} (this program reads version {FORMAT_VERSION}; a checkpoint of another format cannot be resumed: start the run again)"
    )]
    Version(u32),
    /// The file was written by another program or program version.
    #[error("written by \"{found}\" but this is \"{expected}\": refused, incompatible version")]
    Program {
        /// The program string in the file.
        found: String,
        /// The program string of the reader.
        expected: String,
    },
    /// The file ends before its header says it should.
    #[error("truncated checkpoint")]
    Truncated,
    /// A checksum does not match: the file is corrupt.
    #[error("checksum mismatch (corrupt checkpoint)")]
    Checksum,
    /// Checksums match but the content is invalid (a faulty writer), or bytes
    /// follow the checksum.
    #[error("malformed checkpoint: {0}")]
    Malformed(String),
    /// No section has the name given.
    #[error("missing section `{0}`")]
    Missing(String),
    /// A record section does not hold the fields its type has (one missing, or
    /// of another kind).
    #[error("section `{name}` is not what this program wrote: {message}")]
    Record {
        /// The section name.
        name: String,
        /// What does not fit.
        message: String,
    },
    /// The section exists but holds another type.
    #[error("section `{name}` holds {found}, not {wanted}")]
    WrongType {
        /// The section name.
        name: String,
        /// The type stored (`f64`, `u64`, `u32` or `text`).
        found: &'static str,
        /// The type asked for.
        wanted: &'static str,
    },
}

fn err(file: &Path, kind: ErrorKind) -> CheckpointError {
    CheckpointError {
        file: file.display().to_string(),
        kind,
    }
}

#[derive(Debug, Clone, PartialEq)]
enum Data {
    F64(Vec<f64>),
    U64(Vec<u64>),
    U32(Vec<u32>),
    Text(String),
    Record(Vec<u8>),
}

impl Data {
    /// Type tag, type name, and element count (bytes for text) in the file.
    fn kind(&self) -> (u8, &'static str, usize) {
        match self {
            Data::F64(v) => (1, "f64", v.len()),
            Data::U64(v) => (2, "u64", v.len()),
            Data::U32(v) => (3, "u32", v.len()),
            Data::Text(s) => (4, "text", s.len()),
            Data::Record(b) => (5, "record", b.len()),
        }
    }
}

/// Named typed sections plus the program string, in insertion order.
///
/// `PartialEq` compares the program string and the sections (names, order,
/// contents; `f64` by value, so NaN ≠ NaN: compare `to_bits` for
/// bit-exactness), not where a checkpoint was read from.
#[derive(Debug, Clone)]
pub struct Checkpoint {
    program: String,
    sections: Vec<(String, Data)>,
    origin: Option<PathBuf>,
}

impl PartialEq for Checkpoint {
    fn eq(&self, other: &Self) -> bool {
        self.program == other.program && self.sections == other.sections
    }
}

macro_rules! getter {
    ($(#[$doc:meta])* $fn:ident, $variant:ident, $ty:ty, $wanted:literal) => {
        $(#[$doc])*
        ///
        /// # Errors
        /// [`ErrorKind::Missing`] or [`ErrorKind::WrongType`].
        pub fn $fn(&self, name: &str) -> Result<$ty, CheckpointError> {
            match self.sections.iter().find(|(n, _)| n == name) {
                Some((_, Data::$variant(v))) => Ok(v),
                Some((_, other)) => Err(self.error(ErrorKind::WrongType {
                    name: name.to_owned(),
                    found: other.kind().1,
                    wanted: $wanted,
                })),
                None => Err(self.error(ErrorKind::Missing(name.to_owned()))),
            }
        }
    };
}

impl Checkpoint {
    /// An empty checkpoint written by `program` (e.g. `"delfin 0.1.0"`).
    pub fn new(program: &str) -> Self {
        Checkpoint {
            program: program.to_owned(),
            sections: Vec::new(),
            origin: None,
        }
    }

    /// The program string stored in the checkpoint.
    pub fn program(&self) -> &str {
        &self.program
    }

    /// Section names in insertion order.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.sections.iter().map(|(n, _)| n.as_str())
    }

    /// Whether a section `name` is stored (for sections a later format added).
    pub fn has(&self, name: &str) -> bool {
        self.names().any(|n| n == name)
    }

    fn put(&mut self, name: &str, data: Data) {
        match self.sections.iter_mut().find(|(n, _)| n == name) {
            Some((_, d)) => *d = data,
            None => self.sections.push((name.to_owned(), data)),
        }
    }

    /// Stores an `f64` section. A section of the same name is replaced, keeping
    /// its place in the order.
    pub fn put_f64(&mut self, name: &str, data: &[f64]) {
        self.put(name, Data::F64(data.to_vec()));
    }

    /// Stores a `u64` section (replacing one of the same name, as [`Self::put_f64`]).
    pub fn put_u64(&mut self, name: &str, data: &[u64]) {
        self.put(name, Data::U64(data.to_vec()));
    }

    /// Stores a `u32` section (replacing one of the same name, as [`Self::put_f64`]).
    pub fn put_u32(&mut self, name: &str, data: &[u32]) {
        self.put(name, Data::U32(data.to_vec()));
    }

    /// Stores a text section (replacing one of the same name, as [`Self::put_f64`]).
    pub fn put_text(&mut self, name: &str, text: &str) {
        self.put(name, Data::Text(text.to_owned()));
    }

    /// Stores `value` as a record section (its serde form, as CBOR: every `f64` to
    /// the bit), replacing one of the same name as [`Self::put_f64`].
    ///
    /// # Panics
    /// If `value` cannot be serialised (a map with keys that are not strings).
    pub fn put_typed<T: Serialize>(&mut self, name: &str, value: &T) {
        let mut bytes = Vec::new();
        ciborium::into_writer(value, &mut bytes).expect("a record serialises");
        self.put(name, Data::Record(bytes));
    }

    /// The record section `name` as a `T`.
    ///
    /// # Errors
    /// [`ErrorKind::Missing`], [`ErrorKind::WrongType`], or [`ErrorKind::Record`]
    /// where the section does not hold a `T` (a field missing, unknown or of
    /// another type).
    pub fn typed<T: DeserializeOwned>(&self, name: &str) -> Result<T, CheckpointError> {
        let bytes = match self.sections.iter().find(|(n, _)| n == name) {
            Some((_, Data::Record(b))) => b,
            Some((_, other)) => {
                return Err(self.error(ErrorKind::WrongType {
                    name: name.to_owned(),
                    found: other.kind().1,
                    wanted: "record",
                }))
            }
            None => return Err(self.error(ErrorKind::Missing(name.to_owned()))),
        };
        ciborium::from_reader(bytes.as_slice()).map_err(|e| {
            let message = match e {
                ciborium::de::Error::Semantic(_, m) => m,
                other => format!("{other:?}"),
            };
            self.error(ErrorKind::Record {
                name: name.to_owned(),
                message,
            })
        })
    }

    fn error(&self, kind: ErrorKind) -> CheckpointError {
        match &self.origin {
            Some(p) => err(p, kind),
            None => CheckpointError {
                file: "unsaved checkpoint".to_owned(),
                kind,
            },
        }
    }

    getter!(
        /// The `f64` section `name`.
        f64s, F64, &[f64], "f64"
    );
    getter!(
        /// The `u64` section `name`.
        u64s, U64, &[u64], "u64"
    );
    getter!(
        /// The `u32` section `name`.
        u32s, U32, &[u32], "u32"
    );
    getter!(
        /// The text section `name`.
        text, Text, &str, "text"
    );

    /// The complete file content.
    ///
    /// # Panics
    /// If the program string or a section name is 4 GiB or longer.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut out = Vec::new();
        out.extend_from_slice(MAGIC);
        out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        out.extend_from_slice(&[0; 16]); // payload length and header checksum, below
        push_str(&mut out, &self.program);
        out.extend_from_slice(&(self.sections.len() as u64).to_le_bytes());
        for (name, data) in &self.sections {
            push_str(&mut out, name);
            let (tag, _, count) = data.kind();
            out.push(tag);
            out.extend_from_slice(&(count as u64).to_le_bytes());
            out.reserve(8 * count + 8);
            match data {
                Data::F64(v) => v.iter().for_each(|x| out.extend(x.to_le_bytes())),
                Data::U64(v) => v.iter().for_each(|x| out.extend(x.to_le_bytes())),
                Data::U32(v) => v.iter().for_each(|x| out.extend(x.to_le_bytes())),
                Data::Text(s) => out.extend_from_slice(s.as_bytes()),
                Data::Record(b) => out.extend_from_slice(b),
            }
        }
        let payload_len = (out.len() - HEADER_LEN) as u64;
        out[12..20].copy_from_slice(&payload_len.to_le_bytes());
        let header_sum = fnv1a64(&out[..20]);
        out[20..28].copy_from_slice(&header_sum.to_le_bytes());
        let sum = fnv1a64(&out);
        out.extend_from_slice(&sum.to_le_bytes());
        out
    }

    /// Writes the checkpoint to `path` atomically (see [`atomic_write`]): an
    /// existing file is replaced only once the new one is complete on disk.
    ///
    /// # Errors
    /// [`ErrorKind::Write`].
    pub fn write(&self, path: &Path) -> Result<(), CheckpointError> {
        atomic_write(path, &self.to_bytes()).map_err(|e| err(path, ErrorKind::Write(e)))
    }

    /// Reads the checkpoint at `path`, refusing it unless its program string
    /// equals `expected_program` exactly.
    ///
    /// Checks, in order: magic, header checksum, format version, length
    /// (truncation), checksum, program string, then the sections. FNV-1a
    /// detects every change of a single byte, so a flipped byte gives
    /// [`ErrorKind::BadMagic`] or [`ErrorKind::Checksum`], never a wrong value.
    ///
    /// # Errors
    /// Every [`ErrorKind`] except `Write`, `Missing`, `WrongType` and `Record`.
    pub fn read(path: &Path, expected_program: &str) -> Result<Checkpoint, CheckpointError> {
        let bytes = std::fs::read(path).map_err(|e| err(path, ErrorKind::Read(e)))?;
        let mut ck = parse(&bytes, expected_program).map_err(|k| err(path, k))?;
        ck.origin = Some(path.to_owned());
        Ok(ck)
    }
}

fn push_str(out: &mut Vec<u8>, s: &str) {
    let len = u32::try_from(s.len()).expect("checkpoint string longer than 4 GiB");
    out.extend_from_slice(&len.to_le_bytes());
    out.extend_from_slice(s.as_bytes());
}
