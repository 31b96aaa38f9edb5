//! [`CoSimState`]: everything a co-simulation is at one instant, as a serde value, and its
//! encoding (`postcard`: compact, every float as its 8 little-endian bytes, so a restored state
//! continues bit for bit). The FMI layer wraps the bytes in its envelope (magic, version, GUID,
//! checksum).

use super::{CoSimError, Input, Start, fail};
use crate::dynamics::base::{BaseMotion, MassProperties};
use crate::dynamics::forward::ForwardState;
use crate::sim::{ForwardSettings, Mechanism, OutputLayout};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// Serialized-state format version; bump it on any change of [`CoSimState`] (or of the types it
/// holds).
pub const STATE_FORMAT_VERSION: u32 = 5;

/// The inputs of a co-simulation.
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct Inputs {
    /// `angle_in`, `speed_in`, `accel_in`: the commanded motion (motion-driven).
    pub motion: [f64; 3],
    /// `torque_in` (N·m, torque-driven).
    pub torque: f64,
    /// `[base.omega; base.alpha; base.accel]` (SPEC §4).
    pub base: [f64; 9],
}

impl Inputs {
    /// The value of input `i` (NaN for a base component out of range).
    pub fn get(&self, i: Input) -> f64 {
        match i {
            Input::Angle => self.motion[0],
            Input::Speed => self.motion[1],
            Input::Accel => self.motion[2],
            Input::Torque => self.torque,
            Input::Base(k) => self.base.get(k).copied().unwrap_or(f64::NAN),
        }
    }

    /// The place of input `i` (`None` for a base component out of range).
    pub(super) fn get_mut(&mut self, i: Input) -> Option<&mut f64> {
        match i {
            Input::Angle => Some(&mut self.motion[0]),
            Input::Speed => Some(&mut self.motion[1]),
            Input::Accel => Some(&mut self.motion[2]),
            Input::Torque => Some(&mut self.torque),
            Input::Base(k) => self.base.get_mut(k),
        }
    }

    /// The base motion the inputs set (a zero of either sign is +0: the fixed base's
    /// arithmetic, bit for bit).
    pub fn base_motion(&self) -> BaseMotion {
        let x = self.base.map(|v| v + 0.0);
        BaseMotion {
            omega: Vector3::new(x[0], x[1], x[2]),
            alpha: Vector3::new(x[3], x[4], x[5]),
            accel: Vector3::new(x[6], x[7], x[8]),
        }
    }
}

/// What a torque-driven step leaves to compute its means from when they are read.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub(super) struct PendingMean {
    /// The motion `(q, q̇, q̈)` at the step's start.
    pub start: [f64; 3],
    /// Its mass properties, if they were computed.
    pub start_snap: Option<MassProperties>,
    /// The step's length (s).
    pub h: f64,
    /// The base motion at the step's start (ω carried by α over the step).
    pub base: BaseMotion,
}

/// The values that make up a co-simulation's state (everything but the caches).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CoSimState {
    pub(super) params: Vec<f64>,
    pub(super) drive_mode: i32,
    pub(super) angle_start: f64,
    pub(super) speed_start: f64,
    pub(super) inputs: Inputs,
    pub(super) start_time: f64,
    pub(super) stop_time: Option<f64>,
    pub(super) time: f64,
    pub(super) motion: [f64; 3],
    pub(super) outputs_valid: bool,
    pub(super) outputs: Vec<f64>,
    pub(super) dof: i32,
    pub(super) fwd: ForwardSettings,
    pub(super) forward: Option<ForwardState>,
    pub(super) deployed: bool,
    pub(super) latch_impulse: f64,
    pub(super) latch_energy: f64,
    pub(super) events: i32,
    pub(super) outputs_pending: bool,
    /// The motion inputs `(t, q, q̇, q̈)` of the last motion-driven step (for the jerk estimate).
    pub(super) prev_motion: Option<[f64; 4]>,
    /// The jerk and snap given for the next step.
    pub(super) jerk_in: Option<f64>,
    pub(super) snap_in: Option<f64>,
    /// The mass properties and momenta (with rates) at the end of the last step (or at
    /// initialization): the start of the next step's means. `None` while a torque-driven step's
    /// outputs are pending.
    pub(super) snap: Option<MassProperties>,
    /// A torque-driven step's means not computed yet (they are, with the other lazy outputs).
    pub(super) mean_pending: Option<PendingMean>,
    /// An input changed since the outputs were computed (direct feedthrough).
    pub(super) inputs_dirty: bool,
}

impl CoSimState {
    /// The state at `start`, the parameters and settings at `mech`'s defaults.
    pub(super) fn new(mech: &Mechanism, layout: OutputLayout, start: &Start) -> Self {
        Self {
            params: mech.default_values(),
            drive_mode: start.drive_mode,
            angle_start: start.angle_start,
            speed_start: start.speed_start,
            inputs: start.inputs,
            start_time: 0.0,
            stop_time: None,
            time: 0.0,
            motion: [f64::NAN; 3],
            outputs_valid: false,
            outputs: vec![f64::NAN; layout.len()],
            dof: 0,
            fwd: mech.forward_defaults(),
            forward: None,
            deployed: false,
            latch_impulse: 0.0,
            latch_energy: 0.0,
            events: 0,
            outputs_pending: false,
            prev_motion: None,
            jerk_in: None,
            snap_in: None,
            snap: None,
            mean_pending: None,
            inputs_dirty: false,
        }
    }

    /// Appends the encoding of the state to `out`.
    pub fn encode(&self, out: &mut Vec<u8>) {
        // NOTE: writing into a `Vec` cannot fail, and every field is a plain value.
        if let Ok(b) = postcard::to_extend(self, std::mem::take(out)) {
            *out = b;
        }
    }

    /// The state encoded in `bytes` (all of them) by [`CoSimState::encode`] for `mech`: the
    /// sizes and values checked.
    pub fn decode(mech: &Mechanism, bytes: &[u8]) -> Result<Self, CoSimError> {
        let (s, rest): (Self, _) =
            postcard::take_from_bytes(bytes).map_err(|e| fail(format!("malformed ({e})")))?;
        if !rest.is_empty() {
            return Err(fail("trailing bytes"));
        }
        s.check(mech, OutputLayout::of(mech))?;
        Ok(s)
    }

    /// Whether the state can belong to `mech`: its sizes, finite values, a drive mode.
    pub(super) fn check(&self, mech: &Mechanism, layout: OutputLayout) -> Result<(), CoSimError> {
        if self.params.len() != mech.params.len() || self.outputs.len() != layout.len() {
            return Err(fail("the FMU state belongs to another model"));
        }
        let finite = self
            .params
            .iter()
            .chain(&self.inputs.motion)
            .chain(&self.inputs.base)
            .chain([
                &self.inputs.torque,
                &self.angle_start,
                &self.speed_start,
                &self.start_time,
                &self.time,
            ])
            .chain(&self.stop_time)
            .all(|x| x.is_finite());
        if !finite || !(0..=1).contains(&self.drive_mode) {
            return Err(fail("invalid values"));
        }
        Ok(())
    }
}
