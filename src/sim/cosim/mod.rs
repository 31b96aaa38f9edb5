//! [`CoSim`]: the co-simulation of one mechanism, independent of any FMI version: its values
//! (parameters, start state, inputs, settings), motion- and torque-driven stepping, the lazy
//! outputs, the step means, the event log and its state as a serde value ([`CoSimState`]).
//!
//! An FMI layer keeps the state machine, maps value references to the typed accessors here
//! ([`Real`], [`Input`]) and maps a [`CoSimError`] to its status; it passes the [`Phase`] its
//! state machine is in. [`crate::fmi2`] is one such layer; an FMI 3.0 one sits beside it on the
//! same `CoSim`.
//!
//! # Semantics
//! - **Outputs at a communication point are direct feedthrough of the inputs set there**: after
//!   a step the outputs are those at the step's end; an input set then (the next step's) is
//!   reflected by the outputs read next (motion-driven: the motion the inputs command;
//!   torque-driven: the acceleration level under the new `torque_in` and base inputs). The step
//!   means describe the step just completed and never change with an input.
//! - **Motion-driven stepping (driveMode = 0).** Importers set the inputs at the start of a step
//!   (`tc`) and read the outputs at its end (`tc + h`). [`CoSim::step`] carries the commanded
//!   motion to `tc + h` as the Taylor polynomial of the inputs with a jerk ([`super::stepping`]:
//!   given by [`CoSim::set_jerk`], else estimated from the previous step's inputs) and evaluates
//!   every output there (one closed-form evaluation: the work of a step does not depend on `h`).
//!   For a smooth commanded motion the output angle at `t` then matches the commanded angle to
//!   `O(h⁴)`, its acceleration (and so the torque) to `O(h²)`; with the jerk given, exactly for
//!   inputs of degree ≤ 3.
//! - **Step means.** `base.meanForce` … `meanInertia` are the means over the step just
//!   completed, from the mass properties and momenta at its two ends
//!   ([`crate::dynamics::base::step_mean`]: end-stop impulses included); the base's angular
//!   velocity is carried over the step by `base.alpha`.
//! - **A rejected call has no effect**: a step or an evaluation that fails leaves the values
//!   exactly as they were.
//! - **Torque-driven stepping (driveMode = 1).** The state `(angle_start, speed_start)` at the
//!   start time is integrated by the engine's forward dynamics ([`crate::dynamics::forward`]:
//!   Dormand–Prince 5(4) with dense output, end stops located inside the step) under
//!   `torque_in`, held constant over each communication step, plus the drive model (`damping`,
//!   `coulomb`, `spring_*`). Internal steps do not depend on the communication points while
//!   `torque_in` is unchanged; a changed `torque_in` restarts the integrator at `tc`. The
//!   integrator's tolerances are the experiment's tolerance when it is defined (clamped to
//!   [`super::TOLERANCE_RANGE`]), else 1e-10. Outputs at `tc + h`: `angle`, `speed`, `accel`
//!   the actual motion; `torque` the applied torque
//!   ([`crate::dynamics::forward::ForwardState::applied_torque`]); energies and body outputs at
//!   the new state. `deployed`, `latchImpulse`, `latchEnergy` and `events` report the end-stop
//!   events, each also a [`Note`].
//! - **Base motion (SPEC §4).** The `base.*` inputs are held over a step, but for the angular
//!   velocity, carried by `base.alpha` (`ω + α τ`). At zero every output is the fixed-base one
//!   bit for bit.
//! - **Lazy outputs in torque-driven mode.** A step stores the new motion state and the drive
//!   outputs; the kinematics at the new angle (energies, body outputs, step means) is evaluated
//!   by [`CoSim::prepare_outputs`] when such an output is first read after the step, from the
//!   same state, so the values are the same as if they were computed in the step.

mod motion;
mod state;
mod torque;

pub use state::{CoSimState, Inputs, STATE_FORMAT_VERSION};

use super::{ForwardParam, Mechanism, OutputLayout, SimError, Simulation};
use crate::dynamics::base::{self, BaseMotion};
use crate::dynamics::forward::{DriveInputs, ForwardConfig};

/// Where the FMI layer's state machine is, as far as the co-simulation cares.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    /// Before initialization (FMI 2: Instantiated).
    Setup,
    /// Initialization mode: outputs are computed from the values when read.
    Initializing,
    /// Between steps (FMI 2: StepComplete): inputs set now are direct feedthrough.
    Running,
    /// After a failed step, terminated, or in error.
    Stopped,
}

/// A real-valued quantity of the co-simulation, by kind (the FMI layer maps its value
/// references to these).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Real {
    /// Mechanism parameter k (index into `Mechanism::params`).
    Param(usize),
    /// `angle_start`.
    AngleStart,
    /// `speed_start`.
    SpeedStart,
    /// An input.
    Input(Input),
    /// A torque-driven setting.
    Forward(ForwardParam),
    /// Output slot k of the [`OutputLayout`].
    Output(usize),
    /// `latchImpulse`.
    LatchImpulse,
    /// `latchEnergy`.
    LatchEnergy,
}

/// An input of the co-simulation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Input {
    /// `angle_in` (rad).
    Angle,
    /// `speed_in` (rad/s).
    Speed,
    /// `accel_in` (rad/s²).
    Accel,
    /// `torque_in` (N·m).
    Torque,
    /// Component k of `[base.omega; base.alpha; base.accel]` (SPEC §4).
    Base(usize),
}

/// A message for the host's log, in the co-simulation's words.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Note {
    /// Whether it is a warning (else an event).
    pub warning: bool,
    /// The message.
    pub text: String,
}

/// Why a co-simulation call was refused: one line for the host's log. Nothing changed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct CoSimError(pub String);

fn fail(what: impl std::fmt::Display) -> CoSimError {
    CoSimError(what.to_string())
}

/// The co-simulation of one mechanism: the values of [`CoSimState`] and the caches rebuilt from
/// them (the model with its workspace, the forward-dynamics configuration).
#[derive(Debug)]
pub struct CoSim {
    v: CoSimState,
    layout: OutputLayout,
    sim: Option<Simulation>,
    sim_params: Vec<f64>,
    /// The forward-dynamics configuration of `v.fwd` (a cache, rebuilt from the values).
    cfg: Option<ForwardConfig>,
    notes: Vec<Note>,
}

/// What a [`CoSim`] starts from (and returns to on [`CoSim::reset`]): the values the variable
/// table declares as start values.
#[derive(Clone, Debug, PartialEq)]
pub struct Start {
    /// `driveMode` (0 motion-driven, 1 torque-driven).
    pub drive_mode: i32,
    /// `angle_start` (rad).
    pub angle_start: f64,
    /// `speed_start` (rad/s).
    pub speed_start: f64,
    /// The inputs.
    pub inputs: Inputs,
}

impl CoSim {
    /// A co-simulation of `mech` at `start`, the parameters and settings at their defaults.
    pub fn new(mech: &Mechanism, start: &Start) -> Self {
        let layout = OutputLayout::of(mech);
        Self {
            v: CoSimState::new(mech, layout, start),
            layout,
            sim: None,
            sim_params: Vec::new(),
            cfg: None,
            notes: Vec::new(),
        }
    }

    /// Back to `start` (the model built so far is kept: it is rebuilt only if the parameters
    /// differ).
    pub fn reset(&mut self, mech: &Mechanism, start: &Start) {
        self.v = CoSimState::new(mech, self.layout, start);
        self.cfg = None;
    }

    /// Drops the model (after a caught panic: nothing of it is trusted).
    pub fn drop_model(&mut self) {
        self.sim = None;
    }

    /// Takes the messages queued for the host's log.
    pub fn drain_notes(&mut self) -> impl Iterator<Item = Note> + '_ {
        self.notes.drain(..)
    }

    /// The time (s).
    pub fn time(&self) -> f64 {
        self.v.time
    }

    /// The experiment: integrator tolerance (torque-driven), start and stop time.
    pub fn setup(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) {
        self.v.fwd.tolerance = tolerance;
        self.v.start_time = start;
        self.v.stop_time = stop;
        self.v.time = start;
    }

    /// The stop time, if defined.
    pub fn stop_time(&self) -> Option<f64> {
        self.v.stop_time
    }

    /// Entering initialization: the time is the start time, the outputs are to be computed.
    pub fn enter_initialization(&mut self) {
        self.v.time = self.v.start_time;
        self.v.outputs_valid = false;
    }

    /// Leaving initialization: builds the model, evaluates the outputs at the values, finds the
    /// mobility (noted). `Ok(true)` when the initial configuration is singular (a warning).
    pub fn initialize(&mut self, mech: &Mechanism) -> Result<bool, CoSimError> {
        self.compute_initial(mech)?;
        let rep = self.sim.as_ref().map(|s| s.mobility().clone());
        if let Some(r) = &rep {
            let sym = &mech.drive_symbol;
            if r.singular {
                self.notes.push(Note {
                    warning: true,
                    text: format!(
                        "the initial configuration {sym} = {} rad is singular (screw rank {}, \
                         instantaneous mobility {}); dof = {} is the mobility at the regular \
                         configuration {sym} = {} rad nearby",
                        r.q, r.rank, r.dof, r.regular_dof, r.regular_q
                    ),
                });
            }
            self.notes.push(Note {
                warning: false,
                text: format!(
                    "initialized at {sym} = {} rad: {} bodies, {} joints, {} loops, screw rank {}, \
                     dof {}, Grübler–Kutzbach {}",
                    r.q, r.bodies, r.joints, r.loops, r.rank, r.regular_dof, r.gruebler_kutzbach
                ),
            });
        }
        self.v.time = self.v.start_time;
        Ok(rep.is_some_and(|r| r.singular))
    }

    /// In initialization, computes the outputs from the values (once, until a value changes).
    pub fn initial_outputs(&mut self, mech: &Mechanism) -> Result<(), CoSimError> {
        self.compute_initial(mech)
    }

    /// Builds the simulation if needed and computes the outputs from the values (the
    /// initialization values). Leaves the values unchanged on error.
    fn compute_initial(&mut self, mech: &Mechanism) -> Result<(), CoSimError> {
        if self.v.outputs_valid && self.sim.is_some() {
            return Ok(());
        }
        if self.v.drive_mode == 1 {
            return self.start_torque_driven(mech);
        }
        self.start_motion_driven(mech)
    }

    /// One communication step from `tc` (the co-simulation's time, checked by the caller) to
    /// `t_end = tc + h`.
    pub fn step(
        &mut self,
        mech: &Mechanism,
        tc: f64,
        h: f64,
        t_end: f64,
    ) -> Result<(), CoSimError> {
        if self.v.drive_mode == 1 {
            self.step_torque_driven(mech, tc, t_end)
        } else {
            self.step_motion_driven(mech, tc, h, t_end)
        }
    }

    /// Makes the outputs in `slots` current before they are read: in initialization, computes
    /// them (`outputs`: any output variable is read); between steps, re-evaluates them under
    /// the inputs set since the step (direct feedthrough), and evaluates what a torque-driven
    /// step left pending. On error nothing changes.
    pub fn prepare_outputs(
        &mut self,
        mech: &Mechanism,
        phase: Phase,
        outputs: bool,
        slots: impl Iterator<Item = usize> + Clone,
    ) -> Result<(), CoSimError> {
        if phase == Phase::Initializing && outputs {
            self.compute_initial(mech)?;
        }
        if self.v.inputs_dirty && phase == Phase::Running {
            let means = self.layout.step_mean_slots();
            if slots.clone().any(|s| !means.contains(&s)) {
                self.refresh_feedthrough()?;
            }
        }
        if self.v.outputs_pending && slots.into_iter().any(|s| s > super::slot::TORQUE) {
            self.evaluate_pending()?;
        }
        Ok(())
    }

    /// The value of `q` (outputs as last prepared: [`CoSim::prepare_outputs`]).
    pub fn real(&self, q: Real) -> f64 {
        let v = &self.v;
        match q {
            Real::Param(k) => v.params.get(k).copied().unwrap_or(f64::NAN),
            Real::AngleStart => v.angle_start,
            Real::SpeedStart => v.speed_start,
            Real::Input(i) => v.inputs.get(i),
            Real::Forward(f) => v.fwd.get(f),
            Real::Output(s) => v.outputs.get(s).copied().unwrap_or(f64::NAN),
            Real::LatchImpulse => v.latch_impulse,
            Real::LatchEnergy => v.latch_energy,
        }
    }

    /// Sets `q` to `x` (finite, checked by the caller; outputs and latch values are not set).
    /// Before the first step this invalidates the outputs; between steps a changed input makes
    /// the outputs that depend on it stale until they are read (direct feedthrough).
    pub fn set_real(&mut self, q: Real, x: f64, phase: Phase) {
        let v = &mut self.v;
        match q {
            Real::Param(k) => {
                if let Some(p) = v.params.get_mut(k) {
                    *p = x;
                }
            }
            Real::AngleStart => v.angle_start = x,
            Real::SpeedStart => v.speed_start = x,
            Real::Input(i) => {
                if let Some(old) = v.inputs.get_mut(i) {
                    if old.to_bits() != x.to_bits() && phase == Phase::Running {
                        v.inputs_dirty = true;
                    }
                    *old = x;
                }
            }
            Real::Forward(f) => {
                if let Some(p) = v.fwd.values.get_mut(f as usize) {
                    *p = x;
                }
            }
            Real::Output(_) | Real::LatchImpulse | Real::LatchEnergy => {}
        }
        if phase != Phase::Running {
            v.outputs_valid = false;
        }
    }

    /// `driveMode`: 0 motion-driven, 1 torque-driven.
    pub fn drive_mode(&self) -> i32 {
        self.v.drive_mode
    }

    /// Sets `driveMode` (0 or 1, checked by the caller).
    pub fn set_drive_mode(&mut self, x: i32) {
        self.v.drive_mode = x;
        self.v.outputs_valid = false;
    }

    /// `stopMode`.
    pub fn stop_mode(&self) -> i32 {
        self.v.fwd.stop_mode
    }

    /// Sets `stopMode` (0 or 1, checked by the caller).
    pub fn set_stop_mode(&mut self, x: i32) {
        self.v.fwd.stop_mode = x;
        self.v.outputs_valid = false;
    }

    /// The number of end-stop events so far.
    pub fn events(&self) -> i32 {
        self.v.events
    }

    /// The mechanism's DOF (found at initialization).
    pub fn dof(&self) -> i32 {
        self.v.dof
    }

    /// Whether the mechanism rests at its deployed stop.
    pub fn deployed(&self) -> bool {
        self.v.deployed
    }

    /// The drive motion `(q, q̇, q̈)` at the current time.
    pub fn motion(&self) -> [f64; 3] {
        self.v.motion
    }

    /// The jerk (rad/s³) of the commanded motion over the next motion-driven step.
    pub fn set_jerk(&mut self, x: f64) {
        self.v.jerk_in = Some(x);
    }

    /// The snap (rad/s⁴) of the commanded motion over the next motion-driven step.
    pub fn set_snap(&mut self, x: f64) {
        self.v.snap_in = Some(x);
    }

    /// A copy of the values (an FMU state).
    pub fn state(&self) -> CoSimState {
        self.v.clone()
    }

    /// Restores `s` (from [`CoSim::state`] or [`CoSimState::decode`] of this mechanism);
    /// `rebuild`: the model is built for it now (it was saved after initialization). On error
    /// nothing changes.
    pub fn restore(
        &mut self,
        mech: &Mechanism,
        s: &CoSimState,
        rebuild: bool,
    ) -> Result<(), CoSimError> {
        s.check(mech, self.layout)?;
        let cfg = match s.forward {
            Some(_) => Some(
                mech.forward_config(&s.params, &s.fwd)
                    .map_err(|e| fail(format!("the FMU state is invalid: {e}")))?,
            ),
            None => None,
        };
        let old = std::mem::replace(&mut self.v, s.clone());
        if rebuild {
            let q0 = self.v.motion[0];
            if let Err(e) = self.ensure_sim(mech, q0, "the state's angle") {
                self.v = old;
                return Err(e);
            }
        }
        self.cfg = cfg;
        Ok(())
    }

    /// The base motion set by the `base.*` inputs (a zero of either sign is +0: the fixed
    /// base's arithmetic, bit for bit).
    fn base_motion(&self) -> BaseMotion {
        self.v.inputs.base_motion()
    }

    /// The inputs of the forward dynamics at time `t`: `torque_in` and the base motion (its
    /// angular velocity carried by `base.alpha` from `t`).
    fn drive_inputs(&self, t: f64) -> DriveInputs {
        DriveInputs::new(self.v.inputs.torque, self.base_motion(), t)
    }

    /// Makes sure the simulation exists for the current parameters (mobility at `q0`, the value
    /// of `what`, which a failure names).
    fn ensure_sim(&mut self, mech: &Mechanism, q0: f64, what: &str) -> Result<(), CoSimError> {
        if self.sim.is_some() && self.sim_params == self.v.params {
            return Ok(());
        }
        let sim = Simulation::new(mech, &self.v.params, q0)
            .map_err(|e| fail(format!("cannot build the model at {what} = {q0} rad: {e}")))?;
        self.sim = Some(sim);
        self.sim_params = self.v.params.clone();
        Ok(())
    }

    /// The simulation, built.
    fn built(&mut self) -> Result<&mut Simulation, CoSimError> {
        self.sim
            .as_mut()
            .ok_or_else(|| fail("the model was not built"))
    }
}

/// Writes the step means into their output slots of `out`.
fn write_step_mean(layout: OutputLayout, out: &mut [f64], m: &base::StepMean) {
    if let Some(dst) = out.get_mut(layout.step_mean_slots()) {
        dst.copy_from_slice(&super::step_mean_values(m));
    }
}

/// The error of an evaluation that found no model.
fn no_model() -> SimError {
    SimError::NonFinite {
        what: "model",
        value: f64::NAN,
    }
}
