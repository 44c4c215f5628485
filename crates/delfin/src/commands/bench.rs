//! `delfin bench`: particle-steps per second and nanoseconds per neighbour pair, per scheme,
//! resolution and thread count.

use crate::args::BenchArgs;
use crate::checks;
use crate::failure::Failure;
use delfin_cases::studies::bench::{run_bench, BenchConfig};
use delfin_core::schemes::SchemeKind;

/// The schemes measured when `--schemes` is not given.
const DEFAULT_SCHEMES: [SchemeKind; 4] = [
    SchemeKind::DeltaPlus,
    SchemeKind::Wcsph,
    SchemeKind::Tvf,
    SchemeKind::Edac,
];

/// Checks every option (and that the results can be written) before measuring.
pub fn run(b: &BenchArgs, quiet: bool) -> Result<(), Failure> {
    let schemes = checks::schemes(b.schemes.as_deref(), &DEFAULT_SCHEMES)?;
    checks::nx_list(&b.nx, true)?;
    checks::thread_counts(&b.threads)?;
    if !(b.work > 0.0 && b.work <= 1e12) {
        return Err(Failure::Input(format!(
            "invalid --work = {}: allowed a positive number up to 1e12 particle-steps",
            b.work
        )));
    }
    checks::output_parent(&b.out)?;
    let config = BenchConfig {
        schemes,
        nx: b.nx.clone(),
        threads: b.threads.clone(),
        work: b.work,
        out: Some(b.out.clone()),
    };
    run_bench(&config, quiet).map(|_| ()).map_err(Failure::from)
}
