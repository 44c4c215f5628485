//! `.vtu` (UnstructuredGrid) writer with raw appended binary data.

use super::xml::escape_attr;
use super::PointData;
use crate::atomic_write;
use std::fmt::Write as _;
use std::io;
use std::path::Path;

/// VTK cell type id of a single vertex.
const VTK_VERTEX: u8 = 1;

/// Writes a point cloud as a ParaView `.vtu` file (atomically, via
/// [`atomic_write`]).
///
/// * `positions` — one `D`-dimensional position per point, `D` ∈ {1, 2, 3};
///   missing components are written as 0 (so 2-D data lie in the z = 0 plane).
/// * `data` — per-point arrays; each must have `positions.len()` entries.
///
/// The file is an `UnstructuredGrid` (VTK XML format version 1.0, little-endian,
/// `header_type="UInt64"`) with one `VTK_VERTEX` cell per point, so ParaView
/// shows the points with any representation (Points, Point Gaussian, …).
/// All arrays are stored in one `<AppendedData encoding="raw">` block: each
/// array is an 8-byte little-endian byte count followed by its values
/// (`Float64` for positions, scalars and vectors; `Int64` for integer fields and
/// cell connectivity/offsets; `UInt64` for ids; `UInt8` for cell types).
///
/// # Errors
/// `InvalidInput` if `D` is not 1–3 or an array has the wrong length; any I/O
/// error from writing the file.
pub fn write_points<const D: usize>(
    path: &Path,
    positions: &[[f64; D]],
    data: &PointData,
) -> io::Result<()> {
    let bytes = encode_vtu(positions, data)?;
    atomic_write(path, &bytes)
}

/// Builds the complete `.vtu` file in memory.
pub(crate) fn encode_vtu<const D: usize>(
    positions: &[[f64; D]],
    data: &PointData,
) -> io::Result<Vec<u8>> {
    if !(1..=3).contains(&D) {
        return Err(invalid(format!(
            "positions must have 1 to 3 components, got {D}"
        )));
    }
    let n = positions.len();
    check_lengths(n, data)?;

    let mut blob = Blob::default();
    let mut xml = String::new();
    xml.push_str("<?xml version=\"1.0\"?>\n");
    xml.push_str(
        "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" \
         byte_order=\"LittleEndian\" header_type=\"UInt64\">\n",
    );
    xml.push_str("  <UnstructuredGrid>\n");
    if let Some(t) = data.time {
        let off = blob.push_f64(std::iter::once(t), 1);
        xml.push_str("    <FieldData>\n");
        array_tag(&mut xml, "Float64", "TimeValue", 1, off, Some(1));
        xml.push_str("    </FieldData>\n");
    }
    let _ = writeln!(
        xml,
        "    <Piece NumberOfPoints=\"{n}\" NumberOfCells=\"{n}\">"
    );

    xml.push_str("      <PointData");
    if let Some((name, _)) = data.scalars.first() {
        let _ = write!(xml, " Scalars=\"{}\"", escape_attr(name));
    }
    if let Some((name, _)) = data.vectors.first() {
        let _ = write!(xml, " Vectors=\"{}\"", escape_attr(name));
    }
    xml.push_str(">\n");
    for (name, values) in &data.scalars {
        let off = blob.push_f64(values.iter().copied(), n);
        array_tag(&mut xml, "Float64", name, 1, off, None);
    }
    for (name, values) in &data.vectors {
        let off = blob.push_f64(values.iter().flatten().copied(), 3 * n);
        array_tag(&mut xml, "Float64", name, 3, off, None);
    }
    for (name, values) in &data.ints {
        let off = blob.push_le(values.iter().map(|v| v.to_le_bytes()), n);
        array_tag(&mut xml, "Int64", name, 1, off, None);
    }
    if let Some((name, values)) = data.ids {
        let off = blob.push_le(values.iter().map(|v| v.to_le_bytes()), n);
        array_tag(&mut xml, "UInt64", name, 1, off, None);
    }
    xml.push_str("      </PointData>\n");

    xml.push_str("      <Points>\n");
    let coords = positions
        .iter()
        .flat_map(|p| (0..3).map(move |k| if k < D { p[k] } else { 0.0 }));
    let off = blob.push_f64(coords, 3 * n);
    array_tag(&mut xml, "Float64", "Points", 3, off, None);
    xml.push_str("      </Points>\n");

    xml.push_str("      <Cells>\n");
    let off = blob.push_le((0..n as i64).map(i64::to_le_bytes), n);
    array_tag(&mut xml, "Int64", "connectivity", 1, off, None);
    let off = blob.push_le((1..=n as i64).map(i64::to_le_bytes), n);
    array_tag(&mut xml, "Int64", "offsets", 1, off, None);
    let off = blob.push_le((0..n).map(|_| [VTK_VERTEX]), n);
    array_tag(&mut xml, "UInt8", "types", 1, off, None);
    xml.push_str("      </Cells>\n");
    xml.push_str("    </Piece>\n");
    xml.push_str("  </UnstructuredGrid>\n");
    xml.push_str("  <AppendedData encoding=\"raw\">\n   _");

    let footer = "\n  </AppendedData>\n</VTKFile>\n";
    let mut out = Vec::with_capacity(xml.len() + blob.bytes.len() + footer.len());
    out.extend_from_slice(xml.as_bytes());
    out.extend_from_slice(&blob.bytes);
    out.extend_from_slice(footer.as_bytes());
    Ok(out)
}

/// Checks that every array has one entry per point.
fn check_lengths(n: usize, data: &PointData) -> io::Result<()> {
    let scalars = data.scalars.iter().map(|(k, v)| (*k, v.len()));
    let vectors = data.vectors.iter().map(|(k, v)| (*k, v.len()));
    let ints = data.ints.iter().map(|(k, v)| (*k, v.len()));
    let ids = data.ids.iter().map(|(k, v)| (*k, v.len()));
    for (name, len) in scalars.chain(vectors).chain(ints).chain(ids) {
        if len != n {
            return Err(invalid(format!(
                "array {name:?} has {len} entries but there are {n} points"
            )));
        }
    }
    Ok(())
}

fn invalid(msg: String) -> io::Error {
    io::Error::new(io::ErrorKind::InvalidInput, msg)
}

/// Writes one `<DataArray …/>` element referring to the appended block at `offset`.
fn array_tag(
    xml: &mut String,
    ty: &str,
    name: &str,
    components: usize,
    offset: u64,
    tuples: Option<usize>,
) {
    let indent = if tuples.is_some() {
        "      "
    } else {
        "        "
    };
    let _ = write!(
        xml,
        "{indent}<DataArray type=\"{ty}\" Name=\"{}\"",
        escape_attr(name)
    );
    if components != 1 {
        let _ = write!(xml, " NumberOfComponents=\"{components}\"");
    }
    if let Some(t) = tuples {
        let _ = write!(xml, " NumberOfTuples=\"{t}\"");
    }
    let _ = writeln!(xml, " format=\"appended\" offset=\"{offset}\"/>");
}

/// The raw appended-data block under construction.
#[derive(Default)]
struct Blob {
    bytes: Vec<u8>,
}

impl Blob {
    /// Appends `count` little-endian values (given as byte arrays) preceded by
    /// the UInt64 byte-count header; returns the block's offset.
    fn push_le<const B: usize>(
        &mut self,
        values: impl Iterator<Item = [u8; B]>,
        count: usize,
    ) -> u64 {
        let offset = self.bytes.len() as u64;
        let nbytes = (count * B) as u64;
        self.bytes.reserve(8 + count * B);
        self.bytes.extend_from_slice(&nbytes.to_le_bytes());
        let start = self.bytes.len();
        for v in values {
            self.bytes.extend_from_slice(&v);
        }
        debug_assert_eq!(self.bytes.len() - start, count * B);
        offset
    }

    /// Appends `count` `Float64` values.
    fn push_f64(&mut self, values: impl Iterator<Item = f64>, count: usize) -> u64 {
        self.push_le(values.map(f64::to_le_bytes), count)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_wrong_lengths_and_dimensions() {
        let pos = [[0.0, 1.0], [2.0, 3.0]];
        let rho = [1.0];
        let err = encode_vtu(&pos, &PointData::new().scalar("rho", &rho)).unwrap_err();
        assert_eq!(err.kind(), io::ErrorKind::InvalidInput);
        assert!(err.to_string().contains("rho"));
        let pos4 = [[0.0; 4]];
        assert!(encode_vtu(&pos4, &PointData::new()).is_err());
    }

    #[test]
    fn empty_cloud_is_valid() {
        let pos: [[f64; 3]; 0] = [];
        let bytes = encode_vtu(&pos, &PointData::new()).unwrap();
        let text = String::from_utf8_lossy(&bytes);
        assert!(text.contains("NumberOfPoints=\"0\""));
        assert!(text.ends_with("</VTKFile>\n"));
    }
}
