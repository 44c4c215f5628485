//! The two implementations of the pair loops' lanes (`delfin_core::lanes`: one SSE2 register
//! on x86-64, a plain pair elsewhere or with the `portable-lanes` feature) give the same bits
//! on whole time steps. Only one of them is compiled into a build, so each build records the
//! bits of the same short runs (every scheme on a perturbed Taylor–Green vortex, and δ⁺ on a
//! perturbed 3D lattice) under the target directory, and compares them with the other
//! build's record when that was made from the same sources. `.ci/run` runs the test in both
//! builds, the second with `DELFIN_LANES_COMPARE=1`, which makes a missing or stale record of
//! the other build a failure.

use crate::common;

use common::{lattice, unit_periodic, vortex, Rng};
use delfin_core::schemes::SchemeKind;
use delfin_core::{Domain, ParticleSet, SchemeParameters, Simulation};
use std::path::{Path, PathBuf};

/// The lane implementation compiled into this build.
const THIS: &str = if cfg!(all(target_arch = "x86_64", not(feature = "portable-lanes"))) {
    "sse2"
} else {
    "portable"
};

/// 64-bit FNV-1a, a fixed hash (std's `DefaultHasher` may change between releases).
#[derive(Clone, Copy)]
struct Fnv(u64);

impl Fnv {
    fn new() -> Self {
        Fnv(0xcbf2_9ce4_8422_2325)
    }

    fn bytes(mut self, b: &[u8]) -> Self {
        for &x in b {
            self.0 ^= x as u64;
            self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
        }
        self
    }

    fn values(self, v: impl IntoIterator<Item = f64>) -> Self {
        v.into_iter()
            .fold(self, |h, x| h.bytes(&x.to_bits().to_le_bytes()))
    }
}

/// One line per field of the final state: `run field hash`.
fn fields<const D: usize>(run: &str, set: &ParticleSet<D>) -> Vec<String> {
    let h = |v: Vec<f64>| format!("{:016x}", Fnv::new().values(v).0);
    let flat = |a: &[[f64; D]]| a.iter().flatten().copied().collect::<Vec<_>>();
    vec![
        format!("{run} position {}", h(flat(&set.position))),
        format!("{run} velocity {}", h(flat(&set.velocity))),
        format!("{run} density {}", h(set.density.clone())),
        format!("{run} pressure {}", h(set.pressure.clone())),
    ]
}

/// The runs: ten steps of every scheme on the 20 × 20 vortex (re-sorted every third step),
/// and five of δ⁺ on a 10³ lattice perturbed by a fifth of the spacing, moving along a
/// diagonal with a shear.
fn record() -> Vec<String> {
    let mut lines = Vec::new();
    for kind in SchemeKind::ALL {
        let prm = SchemeParameters::preset(kind, 0.05, 1.0, 10.0, 0.01, 1.0);
        let fluid = vortex(20, prm.h());
        let mut sim = Simulation::new(prm, fluid, unit_periodic()).expect("set-up");
        sim.resort_interval = 3;
        for _ in 0..10 {
            sim.step(f64::INFINITY).expect("step");
        }
        lines.extend(fields(kind.name(), &sim.fluid));
    }
    let n = 10;
    let dx = 1.0 / n as f64;
    let prm = SchemeParameters::preset(SchemeKind::DeltaPlus, dx, 1.0, 10.0, 0.01, 1.0);
    let domain: Domain<3> = unit_periodic();
    let x = lattice::<3>(n, dx, 0.0, 0.2, &mut Rng::new(3), &domain);
    let mut fluid = ParticleSet::with_capacity(x.len());
    for (i, p) in x.iter().enumerate() {
        let u = [0.3 + 0.2 * (6.3 * p[2]).sin(), -0.2, 0.1];
        fluid.push(*p, u, 1.0, 0.0, dx * dx * dx, prm.h(), i as u64);
    }
    let mut sim = Simulation::new(prm, fluid, domain).expect("set-up");
    for _ in 0..5 {
        sim.step(f64::INFINITY).expect("step");
    }
    lines.extend(fields("3d-delta-plus", &sim.fluid));
    lines
}

/// A hash of what the record depends on: delfin-core's sources and this test's.
fn sources() -> String {
    fn walk(dir: &Path, files: &mut Vec<PathBuf>) {
        for e in std::fs::read_dir(dir).expect("read the sources") {
            let p = e.expect("directory entry").path();
            if p.is_dir() {
                walk(&p, files);
            } else {
                files.push(p);
            }
        }
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    walk(&root.join("src"), &mut files);
    files.push(root.join("tests/suite/lanes.rs"));
    files.push(root.join("tests/suite/common/mod.rs"));
    files.sort();
    let h = files.iter().fold(Fnv::new(), |h, f| {
        let rel = f.strip_prefix(root).unwrap().to_string_lossy().into_owned();
        h.bytes(rel.as_bytes())
            .bytes(&std::fs::read(f).expect("read a source"))
    });
    format!("sources {:016x}", h.0)
}

#[test]
fn both_lane_implementations_give_the_same_bits() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("lanes");
    std::fs::create_dir_all(&dir).unwrap();
    let sources = sources();
    let mine = record();
    let text = format!("{sources}\n{}\n", mine.join("\n"));
    // written whole, then renamed, so that a concurrent run reads a complete record
    let part = dir.join(format!("{THIS}.txt.{}", std::process::id()));
    std::fs::write(&part, &text).unwrap();
    std::fs::rename(&part, dir.join(format!("{THIS}.txt"))).unwrap();

    let other = if THIS == "sse2" { "portable" } else { "sse2" };
    let theirs = std::fs::read_to_string(dir.join(format!("{other}.txt"))).unwrap_or_default();
    let mut lines = theirs.lines();
    if lines.next() != Some(sources.as_str()) || !cfg!(target_arch = "x86_64") {
        assert!(
            std::env::var_os("DELFIN_LANES_COMPARE").is_none(),
            "DELFIN_LANES_COMPARE is set but {} holds no record of the {other} lanes for these \
             sources: run the test without and with `--features portable-lanes`",
            dir.display()
        );
        eprintln!("no record of the {other} lanes for these sources: nothing to compare");
        return;
    }
    let theirs: Vec<&str> = lines.collect();
    assert_eq!(theirs.len(), mine.len(), "records of different runs");
    for (a, b) in mine.iter().zip(&theirs) {
        assert_eq!(a, b, "{THIS} lanes against {other} lanes");
    }
}
