//! The typed sections of a run's checkpoint (`delfin_io::checkpoint` typed sections, format
//! 2): how the run was started, its clock, and each body's state, loads and the impulse summed
//! since the last output, as named fields rather than positions in a flat array. Each is
//! checked on reading ([`RunSettings::check`], [`Clock::check`], [`BodyRecord::check`]).

use delfin_core::{BodyState, Loads};
use serde::{Deserialize, Serialize};

/// The most steps a checkpoint's clock may hold: far more than any run takes (2⁵³, about
/// 9 × 10¹⁵), and few enough that the count can neither wrap nor lose its exactness in
/// `run.json`.
pub const MAX_STEPS: u64 = 1 << 53;

/// How the run was started, so that a resume continues it the same way (the checkpoint
/// interval decides where the neighbour lists are rebuilt).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunSettings {
    /// Simulated time between checkpoints (`None`: no checkpoints).
    pub checkpoint_every: Option<f64>,
    /// Whether the run writes ParaView snapshots.
    pub snapshots: bool,
}

impl RunSettings {
    /// Why the settings cannot be a run's, if they cannot.
    pub fn check(&self) -> Result<(), String> {
        match self.checkpoint_every {
            Some(e) if !(e.is_finite() && e > 0.0) => Err(format!(
                "its checkpoint interval {e} is not a finite time > 0"
            )),
            _ => Ok(()),
        }
    }
}

/// The simulated time and the steps taken to it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Clock {
    /// Simulated time.
    pub time: f64,
    /// Steps taken.
    pub steps: u64,
}

impl Clock {
    /// Why the clock cannot be a run's, if it cannot.
    pub fn check(&self) -> Result<(), String> {
        if !(self.time.is_finite() && self.time >= 0.0) {
            return Err(format!("its time {} is not a finite time ≥ 0", self.time));
        }
        if self.steps > MAX_STEPS {
            return Err(format!(
                "its step count {} is more than a run can take ({MAX_STEPS})",
                self.steps
            ));
        }
        Ok(())
    }
}

/// A force, torque and power (the step's loads, or an impulse summed over an interval).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LoadsRecord {
    /// Force.
    pub force: [f64; 2],
    /// The pressure part of the force.
    pub pressure: [f64; 2],
    /// Torque.
    pub torque: f64,
    /// Power the body spends on the fluid.
    pub power: f64,
}

impl From<&Loads<2>> for LoadsRecord {
    fn from(l: &Loads<2>) -> Self {
        LoadsRecord {
            force: l.force,
            pressure: l.pressure,
            torque: l.torque,
            power: l.power,
        }
    }
}

impl From<LoadsRecord> for Loads<2> {
    fn from(l: LoadsRecord) -> Self {
        Loads {
            force: l.force,
            pressure: l.pressure,
            torque: l.torque,
            power: l.power,
        }
    }
}

/// One body: its name (the case's, in the case's order), rigid state, the last step's loads
/// and the impulse summed since the last output with the time it was summed over.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodyRecord {
    /// The body's name.
    pub name: String,
    /// Centre.
    pub centre: [f64; 2],
    /// Orientation angle.
    pub orientation: f64,
    /// Velocity.
    pub velocity: [f64; 2],
    /// Angular velocity.
    pub angular_velocity: f64,
    /// Acceleration.
    pub acceleration: [f64; 2],
    /// Angular acceleration.
    pub angular_acceleration: f64,
    /// The last step's loads.
    pub loads: LoadsRecord,
    /// The loads summed over the steps since the last output, times their steps.
    pub impulse: LoadsRecord,
    /// The time the impulse was summed over.
    pub impulse_duration: f64,
}

impl BodyRecord {
    /// The record of body `name` with these values.
    pub fn new(name: &str, s: &BodyState<2>, loads: &Loads<2>, impulse: (&Loads<2>, f64)) -> Self {
        BodyRecord {
            name: name.to_string(),
            centre: s.centre,
            orientation: s.orientation,
            velocity: s.velocity,
            angular_velocity: s.angular_velocity,
            acceleration: s.acceleration,
            angular_acceleration: s.angular_acceleration,
            loads: loads.into(),
            impulse: impulse.0.into(),
            impulse_duration: impulse.1,
        }
    }

    /// The rigid state.
    pub fn state(&self) -> BodyState<2> {
        BodyState {
            centre: self.centre,
            orientation: self.orientation,
            velocity: self.velocity,
            angular_velocity: self.angular_velocity,
            acceleration: self.acceleration,
            angular_acceleration: self.angular_acceleration,
        }
    }

    /// Why the record cannot be the body `name`'s, if it cannot: another name, or a value
    /// that is not finite (a duration below 0).
    pub fn check(&self, name: &str) -> Result<(), String> {
        if self.name != name {
            return Err(format!(
                "it holds the body `{}` where the case has `{name}`",
                crate::case::file::shorten(&self.name)
            ));
        }
        let l = |r: &LoadsRecord| [r.force[0], r.force[1], r.torque, r.power];
        let values = [
            self.centre[0],
            self.centre[1],
            self.orientation,
            self.velocity[0],
            self.velocity[1],
            self.angular_velocity,
            self.acceleration[0],
            self.acceleration[1],
            self.angular_acceleration,
            self.impulse_duration,
        ];
        let finite = values
            .iter()
            .chain(&l(&self.loads))
            .chain(&l(&self.impulse))
            .all(|v| v.is_finite());
        if !finite || self.impulse_duration < 0.0 {
            return Err(format!("the body `{name}` has a value that is not finite"));
        }
        Ok(())
    }
}
