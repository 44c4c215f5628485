//! Input checks shared by the commands, each in one place: a failed check is a
//! [`Failure::Input`] naming the option and what it allows.

use crate::failure::Failure;
use delfin_core::schemes::SchemeKind;
use std::fmt::Display;
use std::ops::RangeInclusive;
use std::path::Path;

/// The Taylor–Green resolutions (particles along a side) the commands accept; the same range
/// as `TaylorGreen::validate`.
const NX_RANGE: RangeInclusive<i64> = 4..=20_000;

/// The most worker threads a command takes: far more than any machine's cores, few enough
/// that the system does not refuse them or spend a run switching between them.
pub const MAX_THREADS: usize = 1024;

/// The worker threads for `--threads K`: K (1 to [`MAX_THREADS`]), or all cores when not given.
pub fn threads(requested: Option<usize>) -> Result<usize, Failure> {
    match requested {
        Some(k) => {
            no_zero_threads(&[k], "an integer from 1 to 1024")?;
            Ok(k)
        }
        None => Ok(std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(1)),
    }
}

/// A list of thread counts (`bench --threads 1,2`): each at least 1.
pub fn thread_counts(counts: &[usize]) -> Result<(), Failure> {
    no_zero_threads(counts, "integers from 1 to 1024")
}

fn no_zero_threads(counts: &[usize], allowed: &str) -> Result<(), Failure> {
    if let Some(k) = counts.iter().find(|&&k| k == 0 || k > MAX_THREADS) {
        return Err(Failure::Input(format!(
            "invalid --threads = {k}: allowed {allowed}"
        )));
    }
    Ok(())
}

/// A list of Taylor–Green resolutions: each in [4, 20000]. With `name_value` the message names
/// the first value outside (`bench`); without, only the option (`validate taylor-green`, whose
/// list joins `--nx` and `--delta-plus-extra`).
pub fn nx_list<T>(values: &[T], name_value: bool) -> Result<(), Failure>
where
    T: Copy + Display + TryInto<i64>,
{
    let outside = values
        .iter()
        .find(|&&n| n.try_into().map_or(true, |n| !NX_RANGE.contains(&n)));
    match outside {
        None => Ok(()),
        Some(n) if name_value => Err(Failure::Input(format!(
            "invalid --nx = {n}: allowed integers in [4, 20000]"
        ))),
        Some(_) => Err(Failure::Input(
            "invalid --nx: allowed integers in [4, 20000]".into(),
        )),
    }
}

/// `--checkpoint-every T`: a finite time > 0.
pub fn checkpoint_every(every: Option<f64>) -> Result<Option<f64>, Failure> {
    if let Some(c) = every {
        if !(c.is_finite() && c > 0.0) {
            return Err(Failure::Input(format!(
                "invalid --checkpoint-every = {c}: allowed a time > 0"
            )));
        }
    }
    Ok(every)
}

/// A scheme name given as `option`.
pub fn scheme(name: &str, option: &str) -> Result<SchemeKind, Failure> {
    name.parse::<SchemeKind>()
        .map_err(|e| Failure::Input(format!("{option}: {e}")))
}

/// The schemes of `--schemes a,b,…`, or `default` when not given.
pub fn schemes(
    list: Option<&[String]>,
    default: &[SchemeKind],
) -> Result<Vec<SchemeKind>, Failure> {
    match list {
        None => Ok(default.to_vec()),
        Some(list) => list.iter().map(|s| scheme(s, "--schemes")).collect(),
    }
}

/// The directory that will hold the file `path` (its parent, or the current directory) can be
/// created and written to.
pub fn output_parent(path: &Path) -> Result<(), Failure> {
    let parent = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    delfin_cases::driver::prepare_output(parent).map_err(Failure::from)
}
