//! `.vtu`/`.pvd` round trips through the independent reader in `support/`
//! (quick-xml for the XML part, its own decoding of the raw appended block).

use crate::support;

use delfin_io::vtk::{write_points, Collection, PointData};
use support::{read_pvd, read_vtu, Values, Vtu};

fn same_f64(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

fn check_common(vtu: &Vtu, n: usize) {
    assert_eq!(vtu.root["type"], "UnstructuredGrid");
    assert_eq!(vtu.root["byte_order"], "LittleEndian");
    assert_eq!(vtu.root["header_type"], "UInt64");
    assert_eq!(vtu.piece["NumberOfPoints"], n.to_string());
    assert_eq!(vtu.piece["NumberOfCells"], n.to_string());
    let conn = &vtu.array("Cells", "connectivity").values;
    assert_eq!(conn, &Values::I64((0..n as i64).collect()));
    let offs = &vtu.array("Cells", "offsets").values;
    assert_eq!(offs, &Values::I64((1..=n as i64).collect()));
    assert_eq!(vtu.array("Cells", "types").values, Values::U8(vec![1; n]));
}

#[test]
fn round_trip_2d() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("snap.vtu");
    let pos: Vec<[f64; 2]> = (0..37)
        .map(|i| [i as f64 * 0.1, -(i as f64).sqrt()])
        .collect();
    let rho: Vec<f64> = (0..37).map(|i| 1000.0 + i as f64 / 3.0).collect();
    let mut p: Vec<f64> = (0..37).map(|i| (i as f64).sin() * 1e5).collect();
    p[3] = f64::NAN;
    p[4] = -0.0;
    p[5] = f64::INFINITY;
    p[6] = 5e-324;
    let vel: Vec<[f64; 2]> = (0..37)
        .map(|i| [i as f64, 1.0 / (i as f64 + 1.0)])
        .collect();
    let kind: Vec<i64> = (0..37).map(|i| i % 3 - 1).collect();
    let ids: Vec<u64> = (0..37).map(|i| u64::MAX - i).collect();
    let data = PointData::new()
        .scalar("density", &rho)
        .scalar("pressure <Pa>", &p)
        .vector("velocity", &vel)
        .int("kind", &kind)
        .ids("id", &ids)
        .time(1.25);
    write_points(&path, &pos, &data).unwrap();

    let vtu = read_vtu(&path);
    check_common(&vtu, 37);
    let pts = vtu.array("Points", "Points");
    assert_eq!(pts.components, 3);
    let want: Vec<f64> = pos.iter().flat_map(|q| [q[0], q[1], 0.0]).collect();
    assert_eq!(pts.values, Values::F64(want));
    assert_eq!(vtu.point_data["Scalars"], "density");
    assert_eq!(vtu.point_data["Vectors"], "velocity");
    assert_eq!(
        vtu.array("PointData", "density").values,
        Values::F64(rho.clone())
    );
    match &vtu.array("PointData", "pressure <Pa>").values {
        Values::F64(v) => assert!(same_f64(v, &p)),
        other => panic!("{other:?}"),
    }
    let v = vtu.array("PointData", "velocity");
    assert_eq!(v.components, 3);
    let want: Vec<f64> = vel.iter().flat_map(|q| [q[0], q[1], 0.0]).collect();
    assert_eq!(v.values, Values::F64(want));
    assert_eq!(vtu.array("PointData", "kind").values, Values::I64(kind));
    assert_eq!(vtu.array("PointData", "id").values, Values::U64(ids));
    assert_eq!(
        vtu.array("FieldData", "TimeValue").values,
        Values::F64(vec![1.25])
    );
}

#[test]
fn round_trip_3d_struct_literal() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("snap3.vtu");
    let pos: Vec<[f64; 3]> = (0..100)
        .map(|i| [i as f64, (i * i) as f64 * 1e-3, -1.0 / (1.0 + i as f64)])
        .collect();
    let e: Vec<f64> = (0..100).map(|i| i as f64 * 0.7).collect();
    let acc: Vec<[f64; 3]> = pos.iter().map(|q| [q[2], q[1], q[0]]).collect();
    let data = PointData {
        scalars: vec![("energy", &e)],
        vectors: vec![("acceleration", acc.clone())],
        ..Default::default()
    };
    write_points(&path, &pos, &data).unwrap();
    let vtu = read_vtu(&path);
    check_common(&vtu, 100);
    let want: Vec<f64> = pos.iter().flatten().copied().collect();
    assert_eq!(vtu.array("Points", "Points").values, Values::F64(want));
    assert_eq!(vtu.array("PointData", "energy").values, Values::F64(e));
    let want: Vec<f64> = acc.iter().flatten().copied().collect();
    assert_eq!(
        vtu.array("PointData", "acceleration").values,
        Values::F64(want)
    );
    assert!(vtu.arrays.iter().all(|a| a.section != "FieldData"));
    assert_eq!(vtu.arrays.len(), 6);
}

#[test]
fn empty_snapshot_round_trips() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("empty.vtu");
    let pos: Vec<[f64; 2]> = Vec::new();
    write_points(&path, &pos, &PointData::new().scalar("rho", &[])).unwrap();
    let vtu = read_vtu(&path);
    check_common(&vtu, 0);
    assert_eq!(vtu.array("PointData", "rho").values, Values::F64(vec![]));
}

#[test]
fn pvd_lists_snapshots_with_times_after_every_add() {
    let dir = tempfile::tempdir().unwrap();
    let pvd = dir.path().join("run.pvd");
    let mut c = Collection::new(&pvd);
    let mut want = Vec::new();
    for step in 0..5 {
        let t = step as f64 * 0.1;
        let name = format!("snap_{step:06}.vtu");
        let pos = vec![[t, 0.0]; 3];
        write_points(&dir.path().join(&name), &pos, &PointData::new().time(t)).unwrap();
        c.add(t, &name).unwrap();
        want.push((t, name));
        let listed = read_pvd(&pvd);
        assert_eq!(listed, want);
        for (_, f) in &listed {
            assert!(dir.path().join(f).exists(), "{f} listed but missing");
        }
    }
    // A restart continues the same file.
    let mut resumed = Collection::resume(&pvd).unwrap();
    assert_eq!(resumed.entries(), want.as_slice());
    resumed.truncate_after(0.2).unwrap();
    resumed.add(0.25, "snap_restart.vtu").unwrap();
    let times: Vec<f64> = read_pvd(&pvd).into_iter().map(|e| e.0).collect();
    assert_eq!(times, vec![0.0, 0.1, 0.2, 0.25]);
}
