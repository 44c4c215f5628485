//! Reading a checkpoint file: the framing, the checksums and the sections, checked in the
//! order [`Checkpoint::read`] documents.

use super::{fnv1a64, Checkpoint, Data, ErrorKind, FORMAT_VERSION, HEADER_LEN, MAGIC};

pub(super) fn le_u64(b: &[u8]) -> u64 {
    u64::from_le_bytes(b.try_into().expect("8 bytes"))
}

/// Decodes little-endian elements of `N` bytes each.
fn elements<const N: usize, T>(raw: &[u8], from: fn([u8; N]) -> T) -> Vec<T> {
    let chunks = raw.chunks_exact(N);
    chunks
        .map(|c| from(c.try_into().expect("N bytes")))
        .collect()
}

pub(super) fn parse(bytes: &[u8], expected: &str) -> Result<Checkpoint, ErrorKind> {
    let head = &bytes[..bytes.len().min(8)];
    if head != &MAGIC[..head.len()] {
        return Err(ErrorKind::BadMagic);
    }
    if bytes.len() < HEADER_LEN {
        return Err(ErrorKind::Truncated);
    }
    if fnv1a64(&bytes[..20]) != le_u64(&bytes[20..28]) {
        return Err(ErrorKind::Checksum);
    }
    let version = u32::from_le_bytes(bytes[8..12].try_into().expect("4 bytes"));
    if version != FORMAT_VERSION {
        return Err(ErrorKind::Version(version));
    }
    let payload_len = le_u64(&bytes[12..20]);
    if ((bytes.len() - HEADER_LEN) as u64) < payload_len.saturating_add(8) {
        return Err(ErrorKind::Truncated);
    }
    let end = HEADER_LEN + payload_len as usize;
    if fnv1a64(&bytes[..end]) != le_u64(&bytes[end..end + 8]) {
        return Err(ErrorKind::Checksum);
    }
    let bad = ErrorKind::Malformed;
    if bytes.len() > end + 8 {
        return Err(bad("bytes after the checksum".into()));
    }
    let mut r = Cursor(&bytes[HEADER_LEN..end]);
    let program = r.string().ok_or_else(|| bad("bad program string".into()))?;
    if program != expected {
        let expected = expected.to_owned();
        return Err(ErrorKind::Program {
            found: program,
            expected,
        });
    }
    let count = r.u64().ok_or_else(|| bad("no section count".into()))?;
    let mut ck = Checkpoint::new(&program);
    for _ in 0..count {
        let name = r.string().ok_or_else(|| bad("bad section name".into()))?;
        let short = || bad(format!("section `{name}` runs past the end"));
        let (tag, n) = r.take(1).zip(r.u64()).ok_or_else(short)?;
        let size = match tag[0] {
            1 | 2 => 8,
            3 => 4,
            4 | 5 => 1,
            t => return Err(bad(format!("section `{name}` has unknown type tag {t}"))),
        };
        let len = n.checked_mul(size).and_then(|l| usize::try_from(l).ok());
        let raw = len.and_then(|l| r.take(l)).ok_or_else(short)?;
        let data = match tag[0] {
            1 => Data::F64(elements(raw, f64::from_le_bytes)),
            2 => Data::U64(elements(raw, u64::from_le_bytes)),
            3 => Data::U32(elements(raw, u32::from_le_bytes)),
            5 => Data::Record(raw.to_vec()),
            _ => Data::Text(
                String::from_utf8(raw.to_vec())
                    .map_err(|_| bad(format!("section `{name}` is not UTF-8")))?,
            ),
        };
        if ck.names().any(|x| x == name) {
            return Err(bad(format!("section `{name}` appears twice")));
        }
        ck.sections.push((name, data));
    }
    if !r.0.is_empty() {
        return Err(bad("bytes after the last section".into()));
    }
    Ok(ck)
}

/// Reads from the front of a byte slice; `None` when too few bytes are left.
struct Cursor<'a>(&'a [u8]);

impl<'a> Cursor<'a> {
    fn take(&mut self, n: usize) -> Option<&'a [u8]> {
        let (a, b) = self.0.split_at_checked(n)?;
        self.0 = b;
        Some(a)
    }
    fn u64(&mut self) -> Option<u64> {
        self.take(8).map(le_u64)
    }
    fn string(&mut self) -> Option<String> {
        let len = u32::from_le_bytes(self.take(4)?.try_into().ok()?);
        String::from_utf8(self.take(len as usize)?.to_vec()).ok()
    }
}
