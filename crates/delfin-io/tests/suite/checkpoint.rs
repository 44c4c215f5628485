//! Checkpoint files: bit-exact round trip, order, atomic writes, every error.

use delfin_io::checkpoint::{fnv1a64, Checkpoint, CheckpointError, ErrorKind, FORMAT_VERSION};
use proptest::prelude::*;
use std::fs;
use std::path::Path;

const PROG: &str = "delfin 0.1.0";

fn sample() -> Checkpoint {
    let mut ck = Checkpoint::new(PROG);
    ck.put_f64(
        "x",
        &[0.0, -0.0, 1.5, f64::MIN_POSITIVE / 4.0, f64::INFINITY],
    );
    ck.put_u64("step", &[12345, u64::MAX]);
    ck.put_u32("flags", &[0, 7, u32::MAX]);
    ck.put_text("case", "name = \"dam break\"\nh = 0.01\n");
    ck.put_f64("empty", &[]);
    ck
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

fn written(ck: &Checkpoint) -> (tempfile::TempDir, std::path::PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("run.ck");
    ck.write(&p).unwrap();
    (dir, p)
}

fn kind(r: Result<Checkpoint, CheckpointError>) -> Option<ErrorKind> {
    r.err().map(|e| e.kind)
}

fn read_bytes(bytes: &[u8]) -> Result<Checkpoint, CheckpointError> {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("c.ck");
    fs::write(&p, bytes).unwrap();
    Checkpoint::read(&p, PROG)
}

#[test]
fn fnv1a64_matches_published_check_values() {
    assert_eq!(fnv1a64(b""), 0xcbf29ce484222325);
    assert_eq!(fnv1a64(b"a"), 0xaf63dc4c8601ec8c);
    assert_eq!(fnv1a64(b"foobar"), 0x85944171f73967e8);
}

#[test]
fn every_type_round_trips_exactly_in_order() {
    let ck = sample();
    let (_dir, p) = written(&ck);
    let back = Checkpoint::read(&p, PROG).unwrap();
    assert_eq!(back, ck);
    assert_eq!(back.program(), PROG);
    assert_eq!(
        back.names().collect::<Vec<_>>(),
        ["x", "step", "flags", "case", "empty"]
    );
    assert_eq!(bits(back.f64s("x").unwrap()), bits(ck.f64s("x").unwrap()));
    assert_eq!(back.u64s("step").unwrap(), &[12345, u64::MAX]);
    assert_eq!(back.u32s("flags").unwrap(), &[0, 7, u32::MAX]);
    assert_eq!(back.text("case").unwrap(), ck.text("case").unwrap());
    assert!(back.f64s("empty").unwrap().is_empty());
}

#[test]
fn put_replaces_in_place() {
    let mut ck = sample();
    ck.put_text("step", "now text");
    assert_eq!(ck.names().collect::<Vec<_>>()[1], "step");
    assert_eq!(ck.names().count(), 5);
    assert_eq!(ck.text("step").unwrap(), "now text");
}

#[test]
fn nan_payloads_survive() {
    let nans = [
        f64::from_bits(0x7ff8_0000_0000_0001),
        f64::from_bits(0xfff0_0000_dead_beef),
        f64::from_bits(0x7ff0_0000_0000_0001),
        f64::from_bits(1), // smallest subnormal
    ];
    let mut ck = Checkpoint::new(PROG);
    ck.put_f64("nans", &nans);
    let (_dir, p) = written(&ck);
    let back = Checkpoint::read(&p, PROG).unwrap();
    assert_eq!(bits(back.f64s("nans").unwrap()), bits(&nans));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    #[test]
    fn random_bit_patterns_round_trip(
        f in prop::collection::vec(any::<u64>(), 0..200),
        u in prop::collection::vec(any::<u64>(), 0..50),
        w in prop::collection::vec(any::<u32>(), 0..50),
        t in ".*",
    ) {
        let xs: Vec<f64> = f.iter().map(|&b| f64::from_bits(b)).collect();
        let mut ck = Checkpoint::new(PROG);
        ck.put_f64("f", &xs);
        ck.put_u64("u", &u);
        ck.put_u32("w", &w);
        ck.put_text("t", &t);
        let (_dir, p) = written(&ck);
        let back = Checkpoint::read(&p, PROG).unwrap();
        prop_assert_eq!(bits(back.f64s("f").unwrap()), f);
        prop_assert_eq!(back.u64s("u").unwrap(), &u[..]);
        prop_assert_eq!(back.u32s("w").unwrap(), &w[..]);
        prop_assert_eq!(back.text("t").unwrap(), &t[..]);
    }
}

#[test]
fn missing_and_wrong_type_name_the_section_and_file() {
    let (_dir, p) = written(&sample());
    let back = Checkpoint::read(&p, PROG).unwrap();
    let e = back.f64s("rho").unwrap_err();
    assert!(matches!(e.kind, ErrorKind::Missing(_)));
    let msg = e.to_string();
    assert!(msg.ends_with("missing section `rho`"), "{msg}");
    assert!(msg.contains("run.ck"), "{msg}");
    let msg = back.f64s("step").unwrap_err().to_string();
    assert!(msg.ends_with("section `step` holds u64, not f64"), "{msg}");
    let msg = back.u32s("case").unwrap_err().to_string();
    assert!(msg.ends_with("section `case` holds text, not u32"), "{msg}");
    let e = sample().text("x").unwrap_err().to_string();
    assert_eq!(e, "unsaved checkpoint: section `x` holds f64, not text");
}

#[test]
fn missing_file_cannot_be_read() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("none.ck");
    let e = Checkpoint::read(&p, PROG).unwrap_err();
    assert!(matches!(e.kind, ErrorKind::Read(_)));
    let msg = e.to_string();
    assert!(
        msg.starts_with(&format!("{}: cannot read checkpoint: ", p.display())),
        "{msg}"
    );
    assert!(!msg.contains('\n'));
}

#[test]
fn wrong_program_is_refused() {
    let (_dir, p) = written(&sample());
    let e = Checkpoint::read(&p, "delfin 0.2.0").unwrap_err();
    assert!(matches!(e.kind, ErrorKind::Program { .. }));
    let msg = e.to_string();
    assert!(
        msg.ends_with(
            "written by \"delfin 0.1.0\" but this is \"delfin 0.2.0\": refused, incompatible version"
        ),
        "{msg}"
    );
}

#[test]
fn other_format_version_is_refused() {
    let bytes = sample().to_bytes();
    assert_eq!(&bytes[..8], b"DELFINCK");
    assert_eq!(bytes[8..12], FORMAT_VERSION.to_le_bytes());
    let mut b = bytes.clone();
    b[8..12].copy_from_slice(&1u32.to_le_bytes());
    // Unpatched header checksum: reported as corruption.
    assert!(matches!(kind(read_bytes(&b)), Some(ErrorKind::Checksum)));
    let sum = fnv1a64(&b[..20]);
    b[20..28].copy_from_slice(&sum.to_le_bytes());
    let e = read_bytes(&b).unwrap_err();
    assert!(matches!(e.kind, ErrorKind::Version(1)), "{e}");
    let msg = e.to_string();
    assert!(
        msg.contains(&format!(
            "unsupported checkpoint format version 1 (this program reads version {FORMAT_VERSION};"
        )),
        "{msg}"
    );
    assert!(
        msg.contains("start the run again") && !msg.contains('\n'),
        "{msg}"
    );
}

/// A record section of the kind the run's checkpoints hold.
#[derive(Debug, PartialEq, serde::Serialize, serde::Deserialize)]
struct Body {
    name: String,
    centre: [f64; 2],
    power: f64,
    every: Option<f64>,
    steps: u64,
}

#[test]
fn record_sections_round_trip_every_bit_and_refuse_what_does_not_fit() {
    let nan = f64::from_bits(0x7ff8_0000_dead_beef);
    let bodies = vec![
        Body {
            name: "foil".into(),
            centre: [-0.0, f64::MIN_POSITIVE / 8.0],
            power: nan,
            every: None,
            steps: u64::MAX,
        },
        Body {
            name: "tank".into(),
            centre: [0.1, 1.0 / 3.0],
            power: 1e300,
            every: Some(0.25),
            steps: 0,
        },
    ];
    let mut ck = sample();
    ck.put_typed("bodies", &bodies);
    let (_d, p) = written(&ck);
    let back = Checkpoint::read(&p, PROG).unwrap();
    let read: Vec<Body> = back.typed("bodies").unwrap();
    for (a, b) in read.iter().zip(&bodies) {
        assert_eq!(bits(&a.centre), bits(&b.centre));
        assert_eq!(a.power.to_bits(), b.power.to_bits());
        assert_eq!((&a.name, a.every, a.steps), (&b.name, b.every, b.steps));
    }
    // a field missing, another type, another kind of section, no section
    #[derive(serde::Serialize)]
    struct Short {
        name: String,
    }
    ck.put_typed(
        "bodies",
        &vec![Short {
            name: "foil".into(),
        }],
    );
    let e = ck.typed::<Vec<Body>>("bodies").unwrap_err();
    assert!(matches!(e.kind, ErrorKind::Record { .. }), "{e}");
    assert!(e.to_string().contains("`centre`"), "{e}");
    ck.put_typed("bodies", &"text");
    assert!(ck.typed::<Vec<Body>>("bodies").is_err());
    assert!(matches!(
        ck.typed::<Vec<Body>>("x").unwrap_err().kind,
        ErrorKind::WrongType { .. }
    ));
    assert!(matches!(
        ck.typed::<Vec<Body>>("none").unwrap_err().kind,
        ErrorKind::Missing(_)
    ));
    assert!(matches!(
        ck.f64s("bodies").unwrap_err().kind,
        ErrorKind::WrongType { .. }
    ));
}

#[test]
fn bad_magic_is_not_a_checkpoint() {
    let e = read_bytes(b"x,y\n1,2\n").unwrap_err();
    assert!(matches!(e.kind, ErrorKind::BadMagic));
    assert!(e
        .to_string()
        .ends_with("not a delfin checkpoint (bad magic)"));
    assert!(matches!(
        kind(read_bytes(b"DEL")),
        Some(ErrorKind::Truncated)
    ));
    assert!(matches!(
        kind(read_bytes(b"DEX")),
        Some(ErrorKind::BadMagic)
    ));
}

#[test]
fn truncation_at_every_length_is_detected() {
    let bytes = sample().to_bytes();
    for len in 0..bytes.len() {
        let e = read_bytes(&bytes[..len]).unwrap_err();
        assert!(matches!(e.kind, ErrorKind::Truncated), "length {len}: {e}");
        assert!(e.to_string().ends_with("truncated checkpoint"));
    }
}

#[test]
fn one_flipped_byte_anywhere_is_detected() {
    let bytes = sample().to_bytes();
    for i in 0..bytes.len() {
        for mask in [0x01u8, 0x80, 0xff] {
            let mut b = bytes.clone();
            b[i] ^= mask;
            match read_bytes(&b) {
                Err(e) if matches!(e.kind, ErrorKind::BadMagic) => assert!(i < 8),
                Err(e) if matches!(e.kind, ErrorKind::Checksum) => {
                    assert!(i >= 8);
                    assert!(e
                        .to_string()
                        .ends_with("checksum mismatch (corrupt checkpoint)"));
                }
                other => panic!("byte {i} ^ {mask:#x}: {other:?}"),
            }
        }
    }
}

#[test]
fn trailing_bytes_are_rejected() {
    let mut b = sample().to_bytes();
    b.push(0);
    assert!(matches!(
        kind(read_bytes(&b)),
        Some(ErrorKind::Malformed(_))
    ));
}

fn dir_names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

#[test]
fn write_is_atomic_overwrites_and_leaves_no_temporaries() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("run.ck");
    sample().write(&p).unwrap();
    let mut second = Checkpoint::new(PROG);
    second.put_u64("step", &[99]);
    second.write(&p).unwrap();
    assert_eq!(dir_names(dir.path()), ["run.ck"]);
    let back = Checkpoint::read(&p, PROG).unwrap();
    assert_eq!(back, second);
    assert_eq!(back.names().collect::<Vec<_>>(), ["step"]);

    let e = sample()
        .write(&dir.path().join("no/such/dir.ck"))
        .unwrap_err();
    assert!(matches!(e.kind, ErrorKind::Write(_)));
    assert!(
        e.to_string().contains("dir.ck: cannot write checkpoint: "),
        "{e}"
    );
    assert_eq!(dir_names(dir.path()), ["run.ck"]);
}

#[test]
fn a_million_f64_round_trip() {
    let xs: Vec<f64> = (0..1_000_000)
        .map(|i| (i as f64).sin() * 1e-3 + i as f64)
        .collect();
    let mut ck = Checkpoint::new(PROG);
    ck.put_f64("pos", &xs);
    ck.put_u32("id", &(0..1_000_000).collect::<Vec<u32>>());
    let (_dir, p) = written(&ck);
    assert_eq!(
        fs::metadata(&p).unwrap().len() as usize,
        ck.to_bytes().len()
    );
    let back = Checkpoint::read(&p, PROG).unwrap();
    assert_eq!(bits(back.f64s("pos").unwrap()), bits(&xs));
    assert_eq!(back.u32s("id").unwrap().len(), 1_000_000);
}

/// Recomputes both checksums after patching, as a faulty writer would produce.
fn reseal(b: &mut [u8]) {
    let h = fnv1a64(&b[..20]);
    b[20..28].copy_from_slice(&h.to_le_bytes());
    let end = b.len() - 8;
    let s = fnv1a64(&b[..end]);
    b[end..].copy_from_slice(&s.to_le_bytes());
}

#[test]
fn sealed_but_malformed_content_is_an_error_not_a_panic() {
    let mut ck = Checkpoint::new(PROG);
    ck.put_u32("a", &[1, 2]);
    let good = ck.to_bytes();
    // Layout: header 28, program 4 + 12, section count 8, name 4 + 1, tag.
    let tag = 28 + 4 + PROG.len() + 8 + 4 + 1;
    assert_eq!(good[tag], 3);
    let mut b = good.clone();
    b[tag] = 9;
    reseal(&mut b);
    let e = read_bytes(&b).unwrap_err();
    assert!(
        e.to_string()
            .ends_with("section `a` has unknown type tag 9"),
        "{e}"
    );
    let mut b = good.clone();
    b[tag + 1] = 200; // element count far beyond the data
    reseal(&mut b);
    let e = read_bytes(&b).unwrap_err();
    assert!(matches!(e.kind, ErrorKind::Malformed(_)), "{e}");
    let mut b = good;
    b[tag + 1..tag + 9].copy_from_slice(&u64::MAX.to_le_bytes()); // overflowing size
    reseal(&mut b);
    assert!(matches!(
        kind(read_bytes(&b)),
        Some(ErrorKind::Malformed(_))
    ));
}
