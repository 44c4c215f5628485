//! Checkpoints of a run with walls and bodies, for an exact restart: the fluid's arrays in
//! their current order, the clock, every body's state, step loads and impulse since the last
//! output, the scheme's carried state (time-step bound, shift statistics) and the resolved
//! case file. The file format
//! (`delfin_io::checkpoint`) is versioned and checksummed, and written atomically.
//!
//! At every checkpoint the neighbour lists are invalidated, in the running simulation as in a
//! resumed one, so both visit neighbours in the same order from there on: a resumed run ends
//! bitwise identical to an uninterrupted one.

use crate::case::error::CaseError;
use crate::driver::DriverOptions;
use delfin_core::{BodyState, Loads, Simulation};
use delfin_io::checkpoint::Checkpoint;
use std::path::Path;

/// Name of the checkpoint file in a run directory.
pub const FILE: &str = "checkpoint.bin";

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
    let state = sim.scheme().restart_state();
    let mut c = Checkpoint::new(&program());
    c.put_text("case", resolved);
    c.put_f64(
        "run_settings",
        &[
            options.checkpoint_every.unwrap_or(f64::NAN),
            if options.snapshots { 1.0 } else { 0.0 },
        ],
    );
    c.put_f64("time", &[sim.time()]);
    c.put_u64("steps", &[sim.steps()]);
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
    let mut bodies = Vec::new();
    for b in sim.boundary.bodies() {
        let s = &b.state;
        bodies.extend_from_slice(&s.centre);
        bodies.push(s.orientation);
        bodies.extend_from_slice(&s.velocity);
        bodies.push(s.angular_velocity);
        bodies.extend_from_slice(&s.acceleration);
        bodies.push(s.angular_acceleration);
        bodies.extend_from_slice(&b.loads.force);
        bodies.push(b.loads.torque);
    }
    c.put_f64("bodies", &bodies);
    let mut impulses = Vec::new();
    for b in sim.boundary.bodies() {
        impulses.extend_from_slice(&b.impulse.force);
        impulses.push(b.impulse.torque);
        impulses.push(b.impulse_duration);
    }
    c.put_f64("impulses", &impulses);
    let powers: Vec<f64> = sim
        .boundary
        .bodies()
        .iter()
        .flat_map(|b| [b.loads.power, b.impulse.power])
        .collect();
    c.put_f64(POWERS, &powers);
    c.put_f64("scheme", &state);
    // the positions the neighbour lists were built from: a resume rebuilds the same lists,
    // so writing a checkpoint leaves the run as it is
    if let Some(reference) = sim.neighbour_reference() {
        c.put_f64(NEIGHBOUR_REFERENCE, &flat(reference));
    }
    c.write(path)
        .map_err(|e| CaseError::Checkpoint(e.to_string()))?;
    Ok(())
}

/// The section holding the positions the neighbour lists were built from (absent where the
/// lists were due to be rebuilt, and in checkpoints of earlier builds, which forced a rebuild
/// after writing: both resume with fresh lists).
const NEIGHBOUR_REFERENCE: &str = "neighbour_reference";

/// Per body: the step power and the work summed since the last output (absent in
/// checkpoints of earlier builds, whose runs resume with both zero).
const POWERS: &str = "powers";

const BODY_VALUES: usize = 12;
/// Per body: impulse (force, torque) and the time it was summed over.
const IMPULSE_VALUES: usize = 4;

/// The resolved case file, checkpoint interval and snapshot switch stored in a checkpoint.
pub fn run_settings(path: &Path) -> Result<(String, Option<f64>, bool), CaseError> {
    let err = |e: delfin_io::checkpoint::CheckpointError| CaseError::Checkpoint(e.to_string());
    let c = Checkpoint::read(path, &program()).map_err(err)?;
    let text = c.text("case").map_err(err)?.to_string();
    let s = c.f64s("run_settings").map_err(err)?;
    if s.len() != 2 {
        return Err(CaseError::Checkpoint(format!(
            "{}: malformed run settings",
            path.display()
        )));
    }
    let every = (!s[0].is_nan()).then_some(s[0]);
    if every.is_some_and(|e| !(e.is_finite() && e > 0.0)) || !(s[1] == 0.0 || s[1] == 1.0) {
        return Err(CaseError::Checkpoint(format!(
            "{}: malformed run settings",
            path.display()
        )));
    }
    Ok((text, every, s[1] != 0.0))
}

/// Section `name` of `c`, checked to hold `width` values for each of `count` bodies.
fn per_body<'a>(
    path: &Path,
    c: &'a Checkpoint,
    name: &str,
    width: usize,
    count: usize,
) -> Result<&'a [f64], CaseError> {
    let values = c
        .f64s(name)
        .map_err(|e| CaseError::Checkpoint(e.to_string()))?;
    if values.len() != width * count {
        return Err(CaseError::Checkpoint(format!(
            "{}: section `{name}` holds {} values, the case's {count} bodies need {}",
            path.display(),
            values.len(),
            width * count
        )));
    }
    Ok(values)
}

/// The one value of section `name`.
fn single<T: Copy>(path: &Path, values: &[T], name: &str) -> Result<T, CaseError> {
    match values {
        [v] => Ok(*v),
        _ => Err(CaseError::Checkpoint(format!(
            "{}: section `{name}` holds {} values, not 1",
            path.display(),
            values.len()
        ))),
    }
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
        Some(i) => Err(CaseError::Checkpoint(format!(
            "{}: section `{name}` value {i} is {}, not {what}",
            path.display(),
            values[i]
        ))),
    }
}

/// Restores `sim` (built from the same case) from the checkpoint at `path`; returns its time.
/// Every section is checked first: one time (finite, ≥ 0) and step count, fluid arrays of one
/// length with finite values (positive densities, masses and smoothing lengths, positions
/// within three times the case's box), finite body states.
pub fn restore(path: &Path, sim: &mut Simulation<2>) -> Result<f64, CaseError> {
    let err = |e: delfin_io::checkpoint::CheckpointError| CaseError::Checkpoint(e.to_string());
    let c = Checkpoint::read(path, &program()).map_err(err)?;
    let time = single(path, c.f64s("time").map_err(err)?, "time")?;
    if !(time.is_finite() && time >= 0.0) {
        return Err(CaseError::Checkpoint(format!(
            "{}: its time {time} is not a finite time ≥ 0",
            path.display()
        )));
    }
    let steps = single(path, c.u64s("steps").map_err(err)?, "steps")?;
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
    let raw = c.f64s("position").map_err(err)?;
    if raw.is_empty() || !inside(raw) {
        return Err(CaseError::Checkpoint(format!(
            "{}: section `position` is empty or has a position outside the case's box",
            path.display()
        )));
    }
    for (name, what, ok) in [
        ("velocity", "finite", &finite as &dyn Fn(f64) -> bool),
        ("density", "a finite number > 0", &positive),
        ("pressure", "finite", &finite),
        ("mass", "a finite number > 0", &positive),
        ("smoothing_length", "a finite number > 0", &positive),
        ("bodies", "finite", &finite),
        ("impulses", "finite", &finite),
    ] {
        all(path, c.f64s(name).map_err(err)?, name, what, ok)?;
    }
    let position = unflat::<2>(raw, "position")?;
    let n = position.len();
    // the count may differ from the one the case builds (particles inserted or removed)
    let f = &mut sim.fluid;
    f.position = position;
    f.velocity = unflat::<2>(c.f64s("velocity").map_err(err)?, "velocity")?;
    f.density = c.f64s("density").map_err(err)?.to_vec();
    f.pressure = c.f64s("pressure").map_err(err)?.to_vec();
    f.mass = c.f64s("mass").map_err(err)?.to_vec();
    f.smoothing_length = c.f64s("smoothing_length").map_err(err)?.to_vec();
    f.id = c.u64s("id").map_err(err)?.to_vec();
    let lengths = [
        f.velocity.len(),
        f.density.len(),
        f.pressure.len(),
        f.mass.len(),
        f.smoothing_length.len(),
        f.id.len(),
    ];
    if lengths.iter().any(|&l| l != n) {
        return Err(CaseError::Checkpoint(format!(
            "{}: fluid arrays of unequal length",
            path.display()
        )));
    }
    // the shifts are tracked where the case asks for them (the same case file)
    let stored = c.has("accumulated_shift");
    match (f.accumulated_shift.is_some(), stored) {
        (true, true) => {
            let raw = c.f64s("accumulated_shift").map_err(err)?;
            all(path, raw, "accumulated_shift", "finite", finite)?;
            let shift = unflat::<2>(raw, "accumulated_shift")?;
            if shift.len() != n {
                return Err(CaseError::Checkpoint(format!(
                    "{}: fluid arrays of unequal length",
                    path.display()
                )));
            }
            f.accumulated_shift = Some(shift);
        }
        (false, false) => {}
        (tracked, _) => {
            return Err(CaseError::Checkpoint(format!(
                "{}: the case {} the fluid's shifts but the checkpoint {} them",
                path.display(),
                if tracked { "tracks" } else { "does not track" },
                if tracked { "lacks" } else { "holds" },
            )));
        }
    }
    // size the work arrays for the checkpoint's particles and their smoothing lengths
    sim.resize()
        .map_err(|e| CaseError::Checkpoint(format!("{}: {e}", path.display())))?;
    let count = sim.boundary.bodies().len();
    let bodies = per_body(path, &c, "bodies", BODY_VALUES, count)?;
    let powers = if c.has(POWERS) {
        let p = per_body(path, &c, POWERS, 2, count)?;
        all(path, p, POWERS, "finite", finite)?;
        p.to_vec()
    } else {
        vec![0.0; 2 * count]
    };
    for (k, v) in bodies.chunks_exact(BODY_VALUES).enumerate() {
        let state = BodyState {
            centre: [v[0], v[1]],
            orientation: v[2],
            velocity: [v[3], v[4]],
            angular_velocity: v[5],
            acceleration: [v[6], v[7]],
            angular_acceleration: v[8],
        };
        let loads = Loads {
            force: [v[9], v[10]],
            torque: v[11],
            power: powers[2 * k],
        };
        sim.boundary.restore_state(k, state, loads);
    }
    let impulses = per_body(path, &c, "impulses", IMPULSE_VALUES, count)?;
    for (k, v) in impulses.chunks_exact(IMPULSE_VALUES).enumerate() {
        let impulse = Loads {
            force: [v[0], v[1]],
            torque: v[2],
            power: powers[2 * k + 1],
        };
        sim.boundary.restore_impulse(k, impulse, v[3]);
    }
    let state = c.f64s("scheme").map_err(err)?;
    if !sim.scheme_mut().restore_restart_state(state) {
        return Err(CaseError::Checkpoint(format!(
            "{}: the scheme state does not fit this scheme",
            path.display()
        )));
    }
    sim.set_clock(time, steps);
    if c.has(NEIGHBOUR_REFERENCE) {
        let raw = c.f64s(NEIGHBOUR_REFERENCE).map_err(err)?;
        all(path, raw, NEIGHBOUR_REFERENCE, "finite", finite)?;
        let reference = unflat::<2>(raw, NEIGHBOUR_REFERENCE)?;
        sim.restore_neighbours(&reference)
            .map_err(|e| CaseError::Checkpoint(format!("{}: {e}", path.display())))?;
    } else {
        sim.invalidate_neighbours();
    }
    let domain = sim.domain;
    sim.boundary.place(&domain, time);
    Ok(time)
}
