//! FTLE fields of the free swimmer (`delfin_cases::swimmer::ftle`): a small run writes both
//! fields, finite and non-negative, the backward field differs from the forward one, the
//! bookkeeping changes no bit of the flow, and a run stopped and resumed before or inside the
//! window (on another thread count) writes the same fields to the bit.

use crate::common;

use delfin_cases::swimmer::free::Swimmer;
use std::path::Path;

fn case(ftle_interval: f64) -> Swimmer {
    Swimmer {
        nx: 30,
        cycles: 0.06,
        length: 2.5,
        width: 1.0,
        start: 1.3,
        output_interval: 0.01,
        picture_interval: 0.0,
        ftle_start: 0.02,
        ftle_interval,
        ..Default::default()
    }
}

/// The `Float64` point array `name` of a `.vtu` file written by `delfin_io::vtk` (raw
/// appended data: each array an 8-byte byte count, then its values).
fn vtu_array(path: &Path, name: &str) -> Vec<f64> {
    let bytes = std::fs::read(path).expect("vtu");
    let marker = b"<AppendedData encoding=\"raw\">";
    let start = bytes
        .windows(marker.len())
        .position(|w| w == marker)
        .expect("appended data");
    let header = String::from_utf8_lossy(&bytes[..start]);
    let tag = &header[header.find(&format!("Name=\"{name}\"")).expect("array")..];
    let offset: usize = tag[tag.find("offset=\"").expect("offset") + 8..]
        .split('"')
        .next()
        .and_then(|s| s.parse().ok())
        .expect("offset value");
    let blob = start
        + marker.len()
        + bytes[start + marker.len()..]
            .iter()
            .position(|&b| b == b'_')
            .expect("blob marker")
        + 1;
    let at = blob + offset;
    let count = u64::from_le_bytes(bytes[at..at + 8].try_into().unwrap()) as usize;
    bytes[at + 8..at + 8 + count]
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
        .collect()
}

#[test]
fn both_fields_are_written_finite_and_apart() {
    let o = common::options("ftle-fields", 2);
    common::run(&case(0.04), &o);
    for file in delfin_cases::swimmer::ftle::FILES {
        assert!(o.out.join(file).is_file(), "{file} is missing");
    }
    let forward = vtu_array(&o.out.join("ftle_forward.vtu"), "ftle_forward");
    let backward = vtu_array(&o.out.join("ftle_backward.vtu"), "ftle_backward");
    assert_eq!(forward.len(), backward.len());
    for (name, field) in [("forward", &forward), ("backward", &backward)] {
        assert!(field.iter().all(|v| v.is_finite()), "{name}: not finite");
        let lowest = field.iter().copied().fold(f64::INFINITY, f64::min);
        let highest = field.iter().copied().fold(0.0, f64::max);
        // an incompressible flow map stretches some direction: σ ≥ 0 up to the error of
        // the discrete gradient; and the foil's start makes some of it well above that
        assert!(lowest > -1e-3, "{name}: lowest σ {lowest}");
        assert!(highest > 0.01, "{name}: highest σ {highest}");
    }
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    assert!(
        forward != backward && (mean(&forward) - mean(&backward)).abs() > 1e-6,
        "forward and backward agree"
    );
}

#[test]
fn the_bookkeeping_changes_no_bit_of_the_flow() {
    let off = common::options("ftle-off", 2);
    let a = common::run(&case(0.0), &off);
    let on = common::options("ftle-on", 2);
    let b = common::run(&case(0.04), &on);
    assert!(common::fluid_bits(&a.sim) == common::fluid_bits(&b.sim));
    for file in ["series.csv", "bodies.csv", "fluid.csv", "shift.csv"] {
        let read = |o: &delfin_cases::driver::DriverOptions| std::fs::read(o.out.join(file));
        assert!(read(&off).expect(file) == read(&on).expect(file), "{file}");
    }
    assert!(!off.out.join("ftle_forward.vtu").exists());
}

#[test]
fn a_resumed_run_writes_the_same_fields() {
    let c = case(0.04);
    // the run through writes no checkpoints
    let through = common::options("ftle-through", 2);
    common::run(&c, &through);
    // stopped before the window opens (t0 = 0.02), and inside it: the second resume reads
    // the reference configuration saved when the window opened
    for (name, stop) in [
        ("ftle-stopped-before", 0.015),
        ("ftle-stopped-inside", 0.035),
    ] {
        let mut stopped = common::options(name, 1);
        stopped.checkpoint_every = Some(0.01);
        stopped.stop_at = Some(stop);
        common::run(&c, &stopped);
        let saved = stopped
            .out
            .join(delfin_cases::swimmer::ftle::REFERENCE_FILE);
        assert_eq!(saved.is_file(), stop > 0.02, "{name}: the saved reference");
        assert!(!stopped.out.join("ftle_forward.vtu").exists(), "{name}");
        let mut resumed = stopped.clone();
        resumed.stop_at = None;
        let r = delfin_cases::driver::run(&c, &resumed, true, &mut delfin_cases::driver::Silent)
            .expect("resume");
        assert!(r.failure.is_none());
        for file in ["ftle_forward.vtu", "ftle_backward.vtu"] {
            let a = std::fs::read(through.out.join(file)).expect(file);
            let b = std::fs::read(resumed.out.join(file)).expect(file);
            assert!(a == b, "{name}: {file} differs after the resume");
        }
    }
}
