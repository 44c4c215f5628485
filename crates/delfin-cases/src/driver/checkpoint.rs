//! Checkpoints of a run with walls and bodies, for an exact restart: the fluid's arrays in
//! their current order, the clock, every body's state, step loads and impulse since the last
//! output, the scheme's carried state (time-step bound, shift statistics) and the resolved
//! case file. The file format (`delfin_io::checkpoint`) is versioned and checksummed, and
//! written atomically; the run's settings, clock and bodies are typed sections
//! ([`records`]), the per-particle arrays typed arrays.
//!
//! At every checkpoint the neighbour lists are invalidated, in the running simulation as in a
//! resumed one, so both visit neighbours in the same order from there on: a resumed run ends
//! bitwise identical to an uninterrupted one.

pub mod records;

use crate::case::error::CaseError;
use crate::driver::DriverOptions;
use delfin_core::Simulation;
use delfin_io::checkpoint::{Checkpoint, CheckpointError};
use records::{BodyRecord, Clock, RunSettings};
use std::path::Path;

/// Name of the checkpoint file in a run directory.
pub const FILE: &str = "checkpoint.bin";

/// The section of the resolved case file.
const CASE: &str = "case";
/// The typed section of [`RunSettings`].
const RUN: &str = "run";
/// The typed section of the [`Clock`].
const CLOCK: &str = "clock";
/// The typed section of the [`BodyRecord`]s, in the case's order.
const BODIES: &str = "bodies";
/// The scheme's carried state (its own layout, `Scheme::restart_state`).
const SCHEME: &str = "scheme";
/// The positions the neighbour lists were built from (absent where the lists were due to be
/// rebuilt: the resume builds fresh ones).
const NEIGHBOUR_REFERENCE: &str = "neighbour_reference";

/// The program string a checkpoint records and requires.
pub fn program() -> String {
    format!("delfin {}", env!("CARGO_PKG_VERSION"))
}

pub(crate) fn flat<const D: usize>(v: &[[f64; D]]) -> Vec<f64> {
    v.iter().flat_map(|x| x.iter().copied()).collect()
}

pub(crate) fn unflat<const D: usize>(v: &[f64], name: &str) -> Result<Vec<[f64; D]>, CaseError> {
    if !v.len().is_multiple_of(D) {
        return Err(CaseError::Checkpoint(format!(
            "section `{name}` has {} values, not a multiple of {D}",
            v.len()
        )));
    }
    Ok(v.chunks_exact(D)
        .map(|c| {
            let mut x = [0.0; D];
            x.copy_from_slice(c);
            x
        })
        .collect())
}

/// Writes the state of `sim` to `path` (atomically) and invalidates its neighbour lists. The
/// run's checkpoint interval and snapshot switch are stored too, so that a resumed run keeps
/// them (the interval decides where the neighbour lists are rebuilt).
pub fn write(
    path: &Path,
    sim: &Simulation<2>,
    resolved: &str,
    options: &DriverOptions,
) -> Result<(), CaseError> {
    let mut c = Checkpoint::new(&program());
    c.put_text(CASE, resolved);
    let settings = RunSettings {
        checkpoint_every: options.checkpoint_every,
        snapshots: options.snapshots,
    };
    let clock = Clock {
        time: sim.time(),
        steps: sim.steps(),
    };
    c.put_typed(RUN, &settings);
    c.put_typed(CLOCK, &clock);
    let f = &sim.fluid;
    c.put_f64("position", &flat(&f.position));
    c.put_f64("velocity", &flat(&f.velocity));
    c.put_f64("density", &f.density);
    c.put_f64("pressure", &f.pressure);
    c.put_f64("mass", &f.mass);
    c.put_f64("smoothing_length", &f.smoothing_length);
    c.put_u64("id", &f.id);
    if let Some(shift) = &f.accumulated_shift {
        c.put_f64("accumulated_shift", &flat(shift));
    }
    let bodies: Vec<BodyRecord> = sim
        .boundary
        .bodies()
        .iter()
        .map(|b| {
            BodyRecord::new(
                &b.name,
                &b.state,
                &b.loads,
                (&b.impulse, b.impulse_duration),
            )
        })
        .collect();
    c.put_typed(BODIES, &bodies);
    c.put_f64(SCHEME, &sim.scheme().restart_state());
    // the positions the neighbour lists were built from: a resume rebuilds the same lists,
    // so writing a checkpoint leaves the run as it is
    if let Some(reference) = sim.neighbour_reference() {
        c.put_f64(NEIGHBOUR_REFERENCE, &flat(reference));
    }
    c.write(path)
        .map_err(|e| CaseError::Checkpoint(e.to_string()))?;
    Ok(())
}

fn io(e: CheckpointError) -> CaseError {
    CaseError::Checkpoint(e.to_string())
}

fn bad(path: &Path, what: String) -> CaseError {
    CaseError::Checkpoint(format!("{}: {what}", path.display()))
}

/// The resolved case file, checkpoint interval and snapshot switch stored in a checkpoint.
pub fn run_settings(path: &Path) -> Result<(String, Option<f64>, bool), CaseError> {
    let c = Checkpoint::read(path, &program()).map_err(io)?;
    let text = c.text(CASE).map_err(io)?.to_string();
    let s: RunSettings = c.typed(RUN).map_err(io)?;
    s.check().map_err(|e| bad(path, e))?;
    Ok((text, s.checkpoint_every, s.snapshots))
}

/// Rewrites the resolved case file the checkpoint at `path` holds (atomically), leaving the
/// rest as it is: a resume to another end time makes the checkpoint the new end's, as
/// `case.toml` is, so that the directory resumes again.
pub fn set_case(path: &Path, resolved: &str) -> Result<(), CaseError> {
    let mut c = Checkpoint::read(path, &program()).map_err(io)?;
    c.put_text(CASE, resolved);
    c.write(path).map_err(io)
}

/// Checks that every value of section `name` satisfies `ok` (described by `what`).
fn all(
    path: &Path,
    values: &[f64],
    name: &str,
    what: &str,
    ok: impl Fn(f64) -> bool,
) -> Result<(), CaseError> {
    match values.iter().position(|&v| !ok(v)) {
        None => Ok(()),
        Some(i) => Err(bad(
            path,
            format!("section `{name}` value {i} is {}, not {what}", values[i]),
        )),
    }
}

/// Restores `sim` (built from the same case) from the checkpoint at `path`; returns its time.
/// Every section is checked first: the run settings and clock (a finite time ≥ 0, at most
/// [`records::MAX_STEPS`] steps), fluid arrays of one length with finite values (positive
/// densities, masses and smoothing lengths, positions within three times the case's box,
/// distinct ids), one finite record per body of the case, by name.
pub fn restore(path: &Path, sim: &mut Simulation<2>) -> Result<f64, CaseError> {
    let c = Checkpoint::read(path, &program()).map_err(io)?;
    let settings: RunSettings = c.typed(RUN).map_err(io)?;
    settings.check().map_err(|e| bad(path, e))?;
    let clock: Clock = c.typed(CLOCK).map_err(io)?;
    clock.check().map_err(|e| bad(path, e))?;
    let finite = |v: f64| v.is_finite();
    let positive = |v: f64| v.is_finite() && v > 0.0;
    let (lo, hi) = (sim.domain.lower, sim.domain.upper);
    let inside = |v: &[f64]| {
        v.chunks(2).all(|x| {
            (0..2).all(|k| {
                let l = hi[k] - lo[k];
                x[k].is_finite() && x[k] >= lo[k] - l && x[k] <= hi[k] + l
            })
        })
    };
    let raw = c.f64s("position").map_err(io)?;
    if raw.is_empty() || !inside(raw) {
        return Err(bad(
            path,
            "section `position` is empty or has a position outside the case's box".into(),
        ));
    }
    for (name, what, ok) in [
        ("velocity", "finite", &finite as &dyn Fn(f64) -> bool),
        ("density", "a finite number > 0", &positive),
        ("pressure", "finite", &finite),
        ("mass", "a finite number > 0", &positive),
        ("smoothing_length", "a finite number > 0", &positive),
    ] {
        all(path, c.f64s(name).map_err(io)?, name, what, ok)?;
    }
    let ids = c.u64s("id").map_err(io)?;
    let mut sorted = ids.to_vec();
    sorted.sort_unstable();
    if let Some(w) = sorted.windows(2).find(|w| w[0] == w[1]) {
        return Err(bad(
            path,
            format!("section `id` holds the particle id {} twice", w[0]),
        ));
    }
    let bodies: Vec<BodyRecord> = c.typed(BODIES).map_err(io)?;
    let names: Vec<String> = sim
        .boundary
        .bodies()
        .iter()
        .map(|b| b.name.clone())
        .collect();
    if bodies.len() != names.len() {
        return Err(bad(
            path,
            format!(
                "section `{BODIES}` holds {} bodies, the case has {}",
                bodies.len(),
                names.len()
            ),
        ));
    }
    for (record, name) in bodies.iter().zip(&names) {
        record
            .check(name)
            .map_err(|e| bad(path, format!("section `{BODIES}`: {e}")))?;
    }
    let position = unflat::<2>(raw, "position")?;
    let n = position.len();
    // the count may differ from the one the case builds (particles inserted or removed)
    let f = &mut sim.fluid;
    f.position = position;
    f.velocity = unflat::<2>(c.f64s("velocity").map_err(io)?, "velocity")?;
    f.density = c.f64s("density").map_err(io)?.to_vec();
    f.pressure = c.f64s("pressure").map_err(io)?.to_vec();
    f.mass = c.f64s("mass").map_err(io)?.to_vec();
    f.smoothing_length = c.f64s("smoothing_length").map_err(io)?.to_vec();
    f.id = ids.to_vec();
    let lengths = [
        f.velocity.len(),
        f.density.len(),
        f.pressure.len(),
        f.mass.len(),
        f.smoothing_length.len(),
        f.id.len(),
    ];
    if lengths.iter().any(|&l| l != n) {
        return Err(bad(path, "fluid arrays of unequal length".into()));
    }
    // the shifts are tracked where the case asks for them (the same case file)
    let stored = c.has("accumulated_shift");
    match (f.accumulated_shift.is_some(), stored) {
        (true, true) => {
            let raw = c.f64s("accumulated_shift").map_err(io)?;
            all(path, raw, "accumulated_shift", "finite", finite)?;
            let shift = unflat::<2>(raw, "accumulated_shift")?;
            if shift.len() != n {
                return Err(bad(path, "fluid arrays of unequal length".into()));
            }
            f.accumulated_shift = Some(shift);
        }
        (false, false) => {}
        (tracked, _) => {
            return Err(bad(
                path,
                format!(
                    "the case {} the fluid's shifts but the checkpoint {} them",
                    if tracked { "tracks" } else { "does not track" },
                    if tracked { "lacks" } else { "holds" },
                ),
            ));
        }
    }
    // size the work arrays for the checkpoint's particles and their smoothing lengths
    sim.resize().map_err(|e| bad(path, e.to_string()))?;
    for (k, b) in bodies.iter().enumerate() {
        sim.boundary.restore_state(k, b.state(), b.loads.into());
        sim.boundary
            .restore_impulse(k, b.impulse.into(), b.impulse_duration);
    }
    let state = c.f64s(SCHEME).map_err(io)?;
    if !sim.scheme_mut().restore_restart_state(state) {
        return Err(bad(
            path,
            "the scheme state does not fit this scheme".into(),
        ));
    }
    sim.set_clock(clock.time, clock.steps);
    if c.has(NEIGHBOUR_REFERENCE) {
        let raw = c.f64s(NEIGHBOUR_REFERENCE).map_err(io)?;
        all(path, raw, NEIGHBOUR_REFERENCE, "finite", finite)?;
        let reference = unflat::<2>(raw, NEIGHBOUR_REFERENCE)?;
        sim.restore_neighbours(&reference)
            .map_err(|e| bad(path, e.to_string()))?;
    } else {
        sim.invalidate_neighbours();
    }
    let domain = sim.domain;
    sim.boundary.place(&domain, clock.time);
    Ok(clock.time)
}
