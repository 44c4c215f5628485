//! CSV writer tests: exact round-trip, appending, restarts.

use delfin_io::table::{write_csv, CsvAppender};
use proptest::prelude::*;
use std::fs;

fn parse(text: &str) -> (String, Vec<Vec<f64>>) {
    let mut lines = text.lines();
    let header = lines.next().unwrap().to_owned();
    let rows = lines
        .map(|l| l.split(',').map(|v| v.parse::<f64>().unwrap()).collect())
        .collect();
    (header, rows)
}

#[test]
fn write_csv_round_trips_and_quotes_header() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("t.csv");
    let rows = vec![
        vec![0.0, 0.1, -1e-300],
        vec![1.0 / 3.0, 6.02e23, f64::INFINITY],
    ];
    write_csv(&p, &["t", "E, kin", "say \"hi\""], rows.clone()).unwrap();
    let text = fs::read_to_string(&p).unwrap();
    let (header, back) = parse(&text);
    assert_eq!(header, r#"t,"E, kin","say ""hi""""#);
    assert_eq!(back, rows);
    assert!(text.contains("0.1,"), "plain decimals expected: {text}");
}

#[test]
fn write_csv_rejects_ragged_rows_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("t.csv");
    let err = write_csv(&p, &["a", "b"], vec![vec![1.0, 2.0], vec![3.0]]).unwrap_err();
    assert_eq!(err.kind(), std::io::ErrorKind::InvalidInput);
    assert!(!p.exists());
}

#[test]
fn appender_grows_and_resumes() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("series.csv");
    let mut a = CsvAppender::create(&p, &["t", "e"]).unwrap();
    for i in 0..5 {
        a.append_row(&[i as f64 * 0.1, i as f64]).unwrap();
        // Visible to readers after every row.
        assert_eq!(parse(&fs::read_to_string(&p).unwrap()).1.len(), i + 1);
    }
    assert!(a.append_row(&[1.0]).is_err());
    drop(a);
    // Simulate a crash in the middle of a row.
    let mut text = fs::read_to_string(&p).unwrap();
    text.push_str("0.5,4");
    fs::write(&p, &text).unwrap();

    let mut b = CsvAppender::resume(&p, &["t", "e"], 0.2).unwrap();
    assert_eq!(b.rows(), 3);
    b.append_row(&[0.25, 9.0]).unwrap();
    let (_, rows) = parse(&fs::read_to_string(&p).unwrap());
    assert_eq!(
        rows,
        vec![
            vec![0.0, 0.0],
            vec![0.1, 1.0],
            vec![0.2, 2.0],
            vec![0.25, 9.0]
        ]
    );

    let err = CsvAppender::resume(&p, &["t", "x"], 1.0).unwrap_err();
    assert_eq!(err.kind(), std::io::ErrorKind::InvalidData);
    let fresh = dir.path().join("new.csv");
    assert_eq!(CsvAppender::resume(&fresh, &["t"], 1.0).unwrap().rows(), 0);
    assert_eq!(fs::read_to_string(&fresh).unwrap(), "t\n");
}

proptest! {
    #[test]
    fn any_f64_round_trips(values in prop::collection::vec(any::<f64>(), 1..20)) {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("p.csv");
        write_csv(&p, &["v"], values.iter().map(|v| vec![*v])).unwrap();
        let (_, back) = parse(&fs::read_to_string(&p).unwrap());
        for (a, b) in values.iter().zip(back.iter().map(|r| r[0])) {
            prop_assert!(a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()));
        }
    }
}
