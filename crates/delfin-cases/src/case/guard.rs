//! Resource guards, checked before anything is allocated or written: the particles and memory
//! a case's parameters ask for (estimated from the parameters alone, so that `delfin check`
//! never builds a lattice that cannot fit), and the steps and outputs a run would take
//! (from the first time step). Above the bounds a run is refused (exit 2) unless the user
//! overrides them ([`Limits`]).

use crate::case::error::CaseError;
use crate::case::Case;

/// The size of a case, estimated from its parameters before anything is built.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Footprint {
    /// Fluid particles and ghosts, about.
    pub particles: f64,
    /// The parameters that set it, as named in case files (`"nx, width, depth"`).
    pub parameters: &'static str,
}

/// Memory a run needs per particle or ghost, estimated generously: the solver's arrays measure
/// 407–581 B per particle (docs/performance.md), and the neighbour lists and the set-up's
/// temporaries come on top.
pub const BYTES_PER_PARTICLE: f64 = 1024.0;

/// The most particles and ghosts a run can hold (the neighbour search indexes them with 32-bit
/// integers); not overridable.
pub const MAX_PARTICLES: f64 = 2_147_483_647.0;

/// The most time steps a run may take without [`Limits::allow_long`].
pub const MAX_STEPS: f64 = 1.0e9;

/// The most outputs a run may write without [`Limits::allow_long`].
pub const MAX_OUTPUTS: f64 = 1.0e5;

/// Which guards a run skips.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Limits {
    /// Run even where the memory estimate exceeds the machine's memory (`--allow-large`).
    pub allow_large: bool,
    /// Run even above [`MAX_STEPS`] steps or [`MAX_OUTPUTS`] outputs (`--allow-long`).
    pub allow_long: bool,
}

impl Limits {
    /// No guard but the hard particle bound (for a resume, whose run was accepted already).
    pub const NONE: Limits = Limits {
        allow_large: true,
        allow_long: true,
    };
}

/// The machine's memory in bytes (Linux: `MemTotal` of `/proc/meminfo`; None elsewhere).
pub fn machine_memory() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = text.lines().find(|l| l.starts_with("MemTotal:"))?;
    let kib: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib * 1024.0)
}

/// Bytes as "3.2 GB".
fn bytes(b: f64) -> String {
    let (value, unit) = [(1e12, "TB"), (1e9, "GB"), (1e6, "MB")]
        .into_iter()
        .find(|(scale, _)| b >= *scale)
        .map(|(scale, unit)| (b / scale, unit))
        .unwrap_or((b / 1e3, "kB"));
    format!("{value:.1} {unit}")
}

/// Refuses a case whose estimated particles exceed [`MAX_PARTICLES`], or whose memory
/// estimate exceeds the machine's memory (unless `limits.allow_large`).
pub fn check_size(case: &dyn Case, limits: Limits) -> Result<(), CaseError> {
    let f = case.footprint();
    if f.particles.is_nan() || f.particles > MAX_PARTICLES {
        return Err(CaseError::Refused(format!(
            "{} of the {} case ask for about {:.1e} particles, more than delfin can hold ({MAX_PARTICLES:.1e})",
            f.parameters,
            case.name(),
            f.particles
        )));
    }
    let need = f.particles * BYTES_PER_PARTICLE;
    if let (false, Some(have)) = (limits.allow_large, machine_memory()) {
        if need > have {
            return Err(CaseError::Refused(format!(
                "{} of the {} case ask for about {:.1e} particles, about {} of memory, more than this machine's {} (pass --allow-large to run anyway)",
                f.parameters,
                case.name(),
                f.particles,
                bytes(need),
                bytes(have)
            )));
        }
    }
    Ok(())
}

/// Refuses a run from `t0` to `tf` whose first time step `dt` makes it longer than
/// [`MAX_STEPS`], or whose `output_interval` gives more than [`MAX_OUTPUTS`] outputs (unless
/// `limits.allow_long`).
pub fn check_length(
    t0: f64,
    tf: f64,
    dt: f64,
    output_interval: f64,
    limits: Limits,
) -> Result<(), CaseError> {
    if limits.allow_long {
        return Ok(());
    }
    let steps = (tf - t0) / dt;
    if steps.is_nan() || steps > MAX_STEPS {
        return Err(CaseError::Refused(format!(
            "the run would take about {steps:.1e} steps (tf = {} over a first time step of {dt:.3e}; a small Reynolds number or a fine resolution shortens the step), more than {MAX_STEPS:.0e} (pass --allow-long to run anyway)",
            crate::number(tf)
        )));
    }
    let outputs = (tf - t0) / output_interval;
    if outputs.is_nan() || outputs > MAX_OUTPUTS {
        return Err(CaseError::Refused(format!(
            "the run would write about {outputs:.1e} outputs (tf = {}, output_interval = {}), more than {MAX_OUTPUTS:.0e} (pass --allow-long to run anyway)",
            crate::number(tf),
            crate::number(output_interval)
        )));
    }
    Ok(())
}

/// Refuses `jobs` runs at once whose memory estimates (their [`Footprint`]s' particles), for
/// the `jobs` largest together, exceed the machine's memory (unless `limits.allow_large`):
/// `delfin sweep --jobs`.
pub fn check_concurrent(particles: &[f64], jobs: usize, limits: Limits) -> Result<(), CaseError> {
    if limits.allow_large {
        return Ok(());
    }
    concurrent(particles, jobs, machine_memory())
}

/// [`check_concurrent`] against a memory of `have` bytes (None: unknown, accepted).
fn concurrent(particles: &[f64], jobs: usize, have: Option<f64>) -> Result<(), CaseError> {
    let Some(have) = have else {
        return Ok(());
    };
    let mut sizes = particles.to_vec();
    sizes.sort_by(|a, b| b.total_cmp(a));
    let at_once = jobs.min(sizes.len());
    let need: f64 = sizes[..at_once].iter().sum::<f64>() * BYTES_PER_PARTICLE;
    if at_once > 1 && (need.is_nan() || need > have) {
        return Err(CaseError::Refused(format!(
            "--jobs {jobs}: {at_once} runs at once ask for about {}, more than this machine's {} (give fewer --jobs, or pass --allow-large to run anyway)",
            bytes(need),
            bytes(have)
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_runs_are_refused_unless_allowed() {
        let l = Limits::default();
        assert!(check_length(0.0, 2.0, 1e-4, 0.04, l).is_ok());
        assert!(check_length(0.0, 1e308, 1e-4, 0.04, l).is_err());
        assert!(check_length(0.0, 2.0, 0.0, 0.04, l).is_err());
        assert!(check_length(0.0, 2.0, 1e-4, 1e-300, l).is_err());
        assert!(check_length(0.0, 2.0, 1e-4, 1e-300, Limits::NONE).is_ok());
        assert_eq!(bytes(3.2e9), "3.2 GB");
    }

    #[test]
    fn runs_at_once_are_refused_above_the_memory_together() {
        // two runs of 1e6 particles (about 1 GB each) against 1.5 GB
        let two = [1e6, 1e6, 1e3];
        assert!(concurrent(&two, 1, Some(1.5e9)).is_ok());
        let e = concurrent(&two, 2, Some(1.5e9)).unwrap_err().to_string();
        assert!(
            e.contains("--jobs 2") && e.contains("2 runs at once"),
            "{e}"
        );
        // --jobs beyond the runs counts the runs
        assert!(concurrent(&[1e6], 64, Some(1.5e9)).is_ok());
        assert!(concurrent(&two, 64, None).is_ok());
        assert!(check_concurrent(
            &[1e30, 1e30],
            2,
            Limits {
                allow_large: true,
                ..Limits::default()
            }
        )
        .is_ok());
    }
}
