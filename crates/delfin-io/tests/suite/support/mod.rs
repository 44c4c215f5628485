//! An independent reader for the files under test: quick-xml for the XML
//! part, and our own decoding of the raw appended block from the offsets and
//! UInt64 size headers. Shares no code with the writer.

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;
use std::collections::HashMap;
use std::path::Path;

/// The decoded values of one data array.
#[derive(Debug, Clone, PartialEq)]
pub enum Values {
    F64(Vec<f64>),
    I64(Vec<i64>),
    U64(Vec<u64>),
    U8(Vec<u8>),
}

/// One `<DataArray>` with its decoded values.
#[derive(Debug)]
pub struct Array {
    pub section: String,
    pub name: String,
    pub components: usize,
    pub values: Values,
}

/// What a `.vtu` file contains.
#[derive(Debug, Default)]
pub struct Vtu {
    pub root: HashMap<String, String>,
    pub piece: HashMap<String, String>,
    pub point_data: HashMap<String, String>,
    pub arrays: Vec<Array>,
}

impl Vtu {
    pub fn array(&self, section: &str, name: &str) -> &Array {
        self.arrays
            .iter()
            .find(|a| a.section == section && a.name == name)
            .unwrap_or_else(|| panic!("no array {section}/{name}"))
    }
}

fn attrs(e: &BytesStart) -> HashMap<String, String> {
    e.attributes()
        .map(|a| {
            let a = a.unwrap();
            let key = String::from_utf8(a.key.as_ref().to_vec()).unwrap();
            (key, a.unescape_value().unwrap().into_owned())
        })
        .collect()
}

fn find(hay: &[u8], needle: &[u8]) -> usize {
    hay.windows(needle.len())
        .position(|w| w == needle)
        .expect("marker present")
}

pub fn read_vtu(path: &Path) -> Vtu {
    let bytes = std::fs::read(path).unwrap();
    let marker = b"<AppendedData encoding=\"raw\">";
    let at = find(&bytes, marker);
    let base = at + marker.len() + find(&bytes[at + marker.len()..], b"_") + 1;
    let xml = std::str::from_utf8(&bytes[..at]).unwrap();

    let mut vtu = Vtu::default();
    let mut section = String::new();
    let mut ends = Vec::new();
    let mut reader = Reader::from_str(xml);
    loop {
        match reader.read_event().unwrap() {
            Event::Start(e) | Event::Empty(e) => {
                let name = String::from_utf8(e.name().as_ref().to_vec()).unwrap();
                let a = attrs(&e);
                match name.as_str() {
                    "VTKFile" => vtu.root = a,
                    "Piece" => vtu.piece = a,
                    "PointData" => {
                        vtu.point_data = a;
                        section = name;
                    }
                    "Points" | "Cells" | "FieldData" => section = name,
                    "DataArray" => {
                        assert_eq!(a["format"], "appended");
                        let off = base + a["offset"].parse::<usize>().unwrap();
                        let n =
                            u64::from_le_bytes(bytes[off..off + 8].try_into().unwrap()) as usize;
                        let data = &bytes[off + 8..off + 8 + n];
                        ends.push(off + 8 + n);
                        let values = match a["type"].as_str() {
                            "Float64" => Values::F64(
                                data.chunks(8)
                                    .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
                                    .collect(),
                            ),
                            "Int64" => Values::I64(
                                data.chunks(8)
                                    .map(|c| i64::from_le_bytes(c.try_into().unwrap()))
                                    .collect(),
                            ),
                            "UInt64" => Values::U64(
                                data.chunks(8)
                                    .map(|c| u64::from_le_bytes(c.try_into().unwrap()))
                                    .collect(),
                            ),
                            "UInt8" => Values::U8(data.to_vec()),
                            t => panic!("unexpected type {t}"),
                        };
                        vtu.arrays.push(Array {
                            section: section.clone(),
                            name: a["Name"].clone(),
                            components: a
                                .get("NumberOfComponents")
                                .map_or(1, |c| c.parse().unwrap()),
                            values,
                        });
                    }
                    _ => {}
                }
            }
            Event::Eof => break,
            _ => {}
        }
    }
    // The file closes properly right after the last block.
    let end = *ends.iter().max().unwrap();
    let tail = std::str::from_utf8(&bytes[end..]).unwrap();
    assert_eq!(
        tail.split_whitespace().collect::<Vec<_>>(),
        ["</AppendedData>", "</VTKFile>"]
    );
    vtu
}

pub fn read_pvd(path: &Path) -> Vec<(f64, String)> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut reader = Reader::from_str(&text);
    let mut out = Vec::new();
    let mut root_ok = false;
    let mut depth = 0i32;
    loop {
        match reader.read_event().unwrap() {
            Event::Start(e) => {
                depth += 1;
                if e.name().as_ref() == b"VTKFile" {
                    root_ok = attrs(&e)["type"] == "Collection";
                }
            }
            Event::End(_) => depth -= 1,
            Event::Empty(e) if e.name().as_ref() == b"DataSet" => {
                let a = attrs(&e);
                out.push((a["timestep"].parse().unwrap(), a["file"].clone()));
            }
            Event::Eof => break,
            _ => {}
        }
    }
    assert!(root_ok, "root must be a Collection");
    assert_eq!(depth, 0, "all elements closed");
    out
}
