//! The safe FMI 2.0 co-simulation instance: the state machine, the variable values, stepping,
//! FMU states. Rust types only: the guard converts the C arguments and sends the queued log
//! records to the importer's logger.
//!
//! # Semantics
//! - **Outputs at a communication point are direct feedthrough of the inputs set there**: after
//!   `fmi2DoStep` the outputs are those at the step's end; an input set then (the next step's)
//!   is reflected by the outputs read next (motion-driven: the motion the inputs command;
//!   torque-driven: the acceleration level under the new `torque_in` and base inputs), as
//!   `<Outputs>` declares (`VariableTable::output_dependencies`). The step means describe the
//!   step just completed and never change with an input.
//! - **Motion-driven stepping (driveMode = 0).** Importers set the inputs at the start of a step
//!   (`tc`) and read the outputs at its end (`tc + h`). `fmi2DoStep` carries the commanded motion
//!   to `tc + h` as the Taylor polynomial of the inputs with a jerk (`fmi2::stepping`: given by
//!   `fmi2SetRealInputDerivatives`, else estimated from the previous step's inputs) and
//!   evaluates every output there (one closed-form evaluation: the work of a step does not
//!   depend on `h`). For a smooth commanded motion the output angle at `t` then matches the
//!   commanded angle to `O(h⁴)`, its acceleration (and so the torque) to `O(h²)`; with the jerk
//!   given, exactly for inputs of degree ≤ 3.
//! - **Step means (issue 12).** `base.meanForce` … `meanInertia` are the means over the step
//!   just completed, from the mass properties and momenta at its two ends
//!   (`dynamics::base::step_mean`: end-stop impulses included); the base's angular velocity is
//!   carried over the step by `base.alpha`.
//! - **A rejected call has no effect**: bad arguments (non-finite or non-positive `h`, a
//!   `currentCommunicationPoint` that is not the FMU's time, non-finite values, an inadmissible
//!   drive angle, a variable that cannot be set now) return `fmi2Error` with a log line and leave
//!   the instance exactly as it was, so the importer may correct the input, restore a saved FMU
//!   state, reset or free.
//! - **Torque-driven stepping (driveMode = 1).** The state `(angle_start, speed_start)` at the
//!   start time is integrated by the engine's forward dynamics (`dynamics::forward`:
//!   Dormand–Prince 5(4) with dense output, end stops located inside the step) under
//!   `torque_in`, held constant over each communication step, plus the drive model (`damping`,
//!   `coulomb`, `spring_*`). Internal steps do not depend on the communication points while
//!   `torque_in` is unchanged; a changed `torque_in` restarts the integrator at `tc`. The
//!   integrator's relative and absolute tolerances are `fmi2SetupExperiment`'s tolerance when it
//!   is defined (clamped to `sim::TOLERANCE_RANGE`), else 1e-10. Outputs at `tc + h`: `angle`,
//!   `speed`, `accel` the actual motion; `torque` the applied torque (`torque_in` plus the drive
//!   model's torque: damping, Coulomb friction while moving, spring; not the stops' reactions,
//!   nor the friction that holds a stuck drive); energies and body outputs at the new state.
//!   `deployed`, `latchImpulse`, `latchEnergy` and `events` report the end-stop events.
//! - **Base motion (SPEC §4).** The `base.*` inputs are held over a step, but for the angular
//!   velocity, carried by `base.alpha` (`ω + α τ`): in motion-driven mode the outputs at
//!   `tc + h` are evaluated on the base moving with them; in torque-driven mode they are part of
//!   the forward-dynamics inputs (a change restarts the integrator at `tc`). At zero every output
//!   is the fixed-base one bit for bit.
//! - **Lazy outputs in torque-driven mode.** `fmi2DoStep` stores the new motion state and the
//!   drive outputs; the kinematics at the new angle (energies, body outputs) is evaluated on the
//!   first `fmi2GetReal` of such an output after the step, from the same state, so the values
//!   are the same as if they were computed in the step, and a host that reads only `angle` and
//!   `speed` does not pay for them.

pub use super::common::{Category, LogRecord, State, TIME_TOLERANCE, parse_file_uri};
use super::common::{
    Core, Reader, check_experiment, check_settable, check_step, lookup, open_state, seal_state,
    state_header, state_rejected,
};
use super::description;
use super::status::{Fmi2Error, Fmi2Res};
use super::stepping;
use crate::dynamics::base::{self, BaseMotion, MassProperties};
use crate::dynamics::forward::{
    Coordinate, DriveInputs, Event, EventKind, ForwardConfig, ForwardState,
};
use crate::dynamics::integrate::{Point, Segment};
use crate::sim::{ForwardSettings, Mechanism, Simulation, slot, step_mean_values};
use crate::variables::{Causality, InputSlot, Role, VarType, Variable, VariableTable};
use nalgebra::{Matrix3, Vector3};

/// The values that make up an FMU state (everything but identity, logging and caches).
#[derive(Clone, Debug, PartialEq)]
pub struct SavedState {
    state: State,
    params: Vec<f64>,
    drive_mode: i32,
    angle_start: f64,
    speed_start: f64,
    /// The drive inputs ([`InputSlot`] order), then the nine base-motion inputs.
    inputs: [f64; INPUTS],
    start_time: f64,
    stop_time: Option<f64>,
    time: f64,
    motion: [f64; 3],
    outputs_valid: bool,
    outputs: Vec<f64>,
    dof: i32,
    fwd: ForwardSettings,
    forward: Option<ForwardState>,
    deployed: bool,
    latch_impulse: f64,
    latch_energy: f64,
    events: i32,
    outputs_pending: bool,
    /// The motion inputs `(t, q, q̇, q̈)` of the last motion-driven step (for the jerk estimate).
    prev_motion: Option<[f64; 4]>,
    /// The jerk and snap given by `fmi2SetRealInputDerivatives` for the next step.
    jerk_in: Option<f64>,
    snap_in: Option<f64>,
    /// The mass properties and momenta (with rates) at the end of the last step (or at
    /// initialization): the start of the next step's means. `None` while a torque-driven step's
    /// outputs are pending.
    snap: Option<MassProperties>,
    /// A torque-driven step's means not computed yet (they are, with the other lazy outputs).
    mean_pending: Option<PendingMean>,
    /// An input changed since the outputs were computed (direct feedthrough, module docs).
    inputs_dirty: bool,
}

/// What a torque-driven step leaves to compute its means from when they are read.
#[derive(Clone, Copy, Debug, PartialEq)]
struct PendingMean {
    /// The motion `(q, q̇, q̈)` at the step's start.
    start: [f64; 3],
    /// Its mass properties, if they were computed.
    start_snap: Option<MassProperties>,
    /// The step's length (s).
    h: f64,
    /// The base motion at the step's start (ω carried by α over the step).
    base: BaseMotion,
}

/// Serialized-state format version; bump it on any layout change.
pub const STATE_FORMAT_VERSION: u32 = 4;

/// Real inputs stored: the four drive inputs ([`InputSlot`]) and the nine base-motion inputs
/// (`base.omega`, `base.alpha`, `base.accel`) from [`BASE_INPUT0`].
const INPUTS: usize = 13;
/// Index of `base.omega[1]` in the stored inputs.
const BASE_INPUT0: usize = 4;

/// One FMU instance.
#[derive(Debug)]
pub struct Instance {
    pub(super) core: Core,
    table: VariableTable,
    v: SavedState,
    sim: Option<Simulation>,
    sim_params: Vec<f64>,
    /// The forward-dynamics configuration of `v.fwd` (a cache, rebuilt from the values).
    cfg: Option<ForwardConfig>,
}

impl Instance {
    /// A new instance of `mechanism` in state Instantiated, with every variable at its start
    /// value. `resource_location` is the importer's `fmuResourceLocation`, if any.
    pub fn new(
        name: &str,
        mechanism: Mechanism,
        resource_location: Option<&str>,
        logging_on: bool,
    ) -> Self {
        let table = VariableTable::new(mechanism);
        let guid = description::guid(&table);
        Self::with_table(name, table, guid, resource_location, logging_on)
    }

    /// As [`Instance::new`], with the table and its GUID already made.
    pub fn with_table(
        name: &str,
        table: VariableTable,
        guid: String,
        resource_location: Option<&str>,
        logging_on: bool,
    ) -> Self {
        Self {
            core: Core::new(name, guid, resource_location, logging_on),
            v: Self::start_values(&table),
            table,
            sim: None,
            sim_params: Vec::new(),
            cfg: None,
        }
    }

    fn start_values(table: &VariableTable) -> SavedState {
        let start = |r: Role| {
            table
                .vr_of(r)
                .and_then(|vr| table.get(vr))
                .and_then(|v| v.start)
                .unwrap_or(0.0)
        };
        let m = &table.mechanism;
        SavedState {
            state: State::Instantiated,
            params: m.default_values(),
            drive_mode: start(Role::DriveMode) as i32,
            angle_start: start(Role::AngleStart),
            speed_start: start(Role::SpeedStart),
            inputs: {
                let mut x = [0.0; INPUTS];
                for (k, s) in [
                    InputSlot::Angle,
                    InputSlot::Speed,
                    InputSlot::Accel,
                    InputSlot::Torque,
                ]
                .into_iter()
                .enumerate()
                {
                    x[k] = start(Role::Input(s));
                }
                for (k, v) in x[BASE_INPUT0..].iter_mut().enumerate() {
                    *v = start(Role::BaseInput(k));
                }
                x
            },
            start_time: 0.0,
            stop_time: None,
            time: 0.0,
            motion: [f64::NAN; 3],
            outputs_valid: false,
            outputs: vec![f64::NAN; table.layout.len()],
            dof: 0,
            fwd: m.forward_defaults(),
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

    /// The instance name given at instantiation.
    pub fn name(&self) -> &str {
        self.core.name()
    }

    /// The GUID of this instance's model description.
    pub fn guid(&self) -> &str {
        self.core.guid()
    }

    /// The variable table.
    pub fn table(&self) -> &VariableTable {
        &self.table
    }

    /// The decoded resource directory, if a `file:` URI was given.
    pub fn resource_dir(&self) -> Option<&std::path::Path> {
        self.core.resource_dir()
    }

    /// The current state.
    pub fn state(&self) -> State {
        self.v.state
    }

    /// The FMU's current time (s).
    pub fn time(&self) -> f64 {
        self.v.time
    }

    /// Marks the instance poisoned (after a caught panic).
    pub fn poison(&mut self) {
        self.v.state = State::Fatal;
        self.sim = None;
    }

    /// Queues a message if its category is on.
    pub fn push_log(&mut self, category: Category, message: String) {
        self.core.push_log(category, message);
    }

    /// Takes the queued messages.
    pub fn drain_log(&mut self) -> Vec<LogRecord> {
        self.core.drain_log()
    }

    /// `fmi2SetDebugLogging`: no categories switches all of them.
    pub fn set_debug_logging(
        &mut self,
        on: bool,
        categories: &[String],
    ) -> Result<Fmi2Res, Fmi2Error> {
        self.core.set_debug_logging(on, categories)
    }

    /// `fmi2SetupExperiment`: the tolerance, when defined, sets the integrator's tolerance in
    /// torque-driven mode (see the module docs).
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<Fmi2Res, Fmi2Error> {
        check_experiment(tolerance, start, stop)?;
        self.v.fwd.tolerance = tolerance;
        self.v.start_time = start;
        self.v.stop_time = stop;
        self.v.time = start;
        Ok(Fmi2Res::Ok)
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Result<Fmi2Res, Fmi2Error> {
        self.v.state = State::InitializationMode;
        self.v.time = self.v.start_time;
        self.v.outputs_valid = false;
        Ok(Fmi2Res::Ok)
    }

    /// `fmi2ExitInitializationMode`: builds the model, evaluates the outputs at the inputs,
    /// finds the mobility.
    pub fn exit_initialization_mode(&mut self) -> Result<Fmi2Res, Fmi2Error> {
        self.compute_initial()?;
        let rep = self.sim.as_ref().map(|s| s.mobility().clone());
        if let Some(r) = rep {
            let sym = self.table.mechanism.drive_symbol.clone();
            if r.singular {
                self.push_log(
                    Category::Warning,
                    format!(
                        "the initial configuration {sym} = {} rad is singular (screw rank {}, \
                         instantaneous mobility {}); dof = {} is the mobility at the regular \
                         configuration {sym} = {} rad nearby",
                        r.q, r.rank, r.dof, r.regular_dof, r.regular_q
                    ),
                );
            }
            self.push_log(
                Category::Events,
                format!(
                    "initialized at {sym} = {} rad: {} bodies, {} joints, {} loops, screw rank {}, \
                     dof {}, Grübler–Kutzbach {}",
                    r.q, r.bodies, r.joints, r.loops, r.rank, r.regular_dof, r.gruebler_kutzbach
                ),
            );
        }
        self.v.time = self.v.start_time;
        self.v.state = State::StepComplete;
        Ok(if rep_singular(self) {
            Fmi2Res::Warning
        } else {
            Fmi2Res::Ok
        })
    }

    /// Builds the simulation if needed and computes the outputs from the inputs (the
    /// initialization values). Leaves the values unchanged on error.
    fn compute_initial(&mut self) -> Result<(), Fmi2Error> {
        if self.v.outputs_valid && self.sim.is_some() {
            return Ok(());
        }
        if self.v.drive_mode == 1 {
            return self.compute_initial_torque_driven();
        }
        let [q, qd, qdd] = [0, 1, 2].map(|k| self.v.inputs[k]);
        let base = self.base_motion();
        self.ensure_sim(q, "angle_in")?;
        let mut out = std::mem::take(&mut self.v.outputs);
        let r = match self.sim.as_mut() {
            Some(sim) => sim.evaluate_moving(q, qd, qdd, &base, &mut out).map(Some),
            None => Ok(None),
        };
        self.v.outputs = out;
        let snap =
            r.map_err(|e| Fmi2Error::error(format!("cannot evaluate the initial state: {e}")))?;
        self.v.motion = [q, qd, qdd];
        self.v.snap = snap;
        self.v.prev_motion = None;
        self.v.mean_pending = None;
        self.v.inputs_dirty = false;
        self.v.dof = self.sim.as_ref().map_or(0, |s| s.dof() as i32);
        self.v.forward = None;
        self.v.deployed = false;
        self.v.latch_impulse = 0.0;
        self.v.latch_energy = 0.0;
        self.v.events = 0;
        self.v.outputs_pending = false;
        self.v.outputs_valid = true;
        Ok(())
    }

    /// Torque-driven initialization: the forward-dynamics state at `(angle_start,
    /// speed_start)` and the outputs there. Leaves the values unchanged on error.
    fn compute_initial_torque_driven(&mut self) -> Result<(), Fmi2Error> {
        let (q0, qd0) = (self.v.angle_start, self.v.speed_start);
        self.ensure_sim(q0, "angle_start")?;
        let cfg = self
            .table
            .mechanism
            .forward_config(&self.v.params, &self.v.fwd)
            .map_err(|e| Fmi2Error::error(format!("torque-driven settings: {e}")))?;
        // The start inside the end stops, said with the parameters' names (the engine's check
        // below knows no names).
        if !(q0 >= cfg.stops.folded && q0 <= cfg.stops.deployed) {
            use crate::mechanisms::catalogue::DeployedStop;
            let deployed = match &self.table.mechanism.stops.deployed {
                DeployedStop::Setting { name, .. } | DeployedStop::Parameter { name } => name,
            };
            return Err(Fmi2Error::error(format!(
                "angle_start = {q0} rad is outside the end stops [angle_min, {deployed}] = [{}, {}] \
                 rad: move angle_start or the stop",
                cfg.stops.folded, cfg.stops.deployed
            )));
        }
        let t0 = self.v.start_time;
        let inputs = self.drive_inputs(t0);
        let torque = inputs.torque;
        let sim = self
            .sim
            .as_mut()
            .ok_or_else(|| Fmi2Error::error("the model was not built"))?;
        let st = sim
            .forward_start(&cfg, t0, q0, qd0, inputs)
            .map_err(|e| Fmi2Error::error(format!("cannot start the torque-driven motion: {e}")))?;
        let mut out = self.v.outputs.clone();
        let p = st.current();
        let snap = sim
            .evaluate_moving(p.q, p.qd, p.qdd, &inputs.base, &mut out)
            .map_err(|e| Fmi2Error::error(format!("cannot evaluate the initial state: {e}")))?;
        if let Some(x) = out.get_mut(slot::TORQUE) {
            *x = torque + cfg.drive.torque(p.q, p.qd, st.friction_sign);
        }
        self.v.outputs = out;
        self.v.motion = [p.q, p.qd, p.qdd];
        self.v.dof = sim.dof() as i32;
        self.v.forward = Some(st);
        self.v.deployed = st.latched;
        self.v.latch_impulse = 0.0;
        self.v.latch_energy = 0.0;
        self.v.events = 0;
        self.v.outputs_pending = false;
        self.v.outputs_valid = true;
        self.v.snap = Some(snap);
        self.v.prev_motion = None;
        self.v.mean_pending = None;
        self.v.inputs_dirty = false;
        self.cfg = Some(cfg);
        Ok(())
    }

    /// Torque-driven `fmi2DoStep` to `t_end` (arguments checked by the caller).
    fn do_step_torque_driven(&mut self, tc: f64, t_end: f64) -> Result<Fmi2Res, Fmi2Error> {
        let cfg = self
            .cfg
            .ok_or_else(|| Fmi2Error::error("the torque-driven motion was not initialized"))?;
        let mut st = self
            .v
            .forward
            .ok_or_else(|| Fmi2Error::error("the torque-driven motion was not initialized"))?;
        let inputs = self.drive_inputs(tc);
        let torque = inputs.torque;
        let sim = self
            .sim
            .as_mut()
            .ok_or_else(|| Fmi2Error::error("the model was not built"))?;
        let events = sim
            .forward_advance(&cfg, &mut st, &inputs, t_end)
            .map_err(|e| {
                Fmi2Error::error(format!(
                    "torque-driven step from t = {tc} to {t_end} under torque_in = {torque} N.m: {e}"
                ))
            })?;
        let p = st.current();
        for ev in &events {
            self.v.events = self.v.events.saturating_add(1);
            if matches!(
                ev.kind,
                EventKind::Latched
                    | EventKind::ReboundDeployed
                    | EventKind::ReboundFolded
                    | EventKind::Rested
            ) {
                self.v.latch_impulse = ev.impulse;
                self.v.latch_energy = -ev.energy;
            }
            let msg = format!(
                "{:?} at t = {} s ({} stop), impulse {:e}, kinetic energy change {:e} J",
                ev.kind, ev.t, self.table.mechanism.drive_symbol, ev.impulse, ev.energy
            );
            self.push_log(Category::Events, msg);
        }
        let applied = torque + cfg.drive.torque(p.q, p.qd, st.friction_sign);
        for (k, x) in [
            (slot::ANGLE, p.q),
            (slot::SPEED, p.qd),
            (slot::ACCEL, p.qdd),
            (slot::TORQUE, applied),
        ] {
            if let Some(o) = self.v.outputs.get_mut(k) {
                *o = x;
            }
        }
        // The means of this step are computed with the other lazy outputs, from the start
        // state (the previous step's end) and the end state.
        self.v.mean_pending = Some(PendingMean {
            start: self.v.motion,
            start_snap: self.v.snap,
            h: t_end - tc,
            base: inputs.base,
        });
        self.v.snap = None;
        self.v.forward = Some(st);
        self.v.deployed = st.latched;
        self.v.motion = [p.q, p.qd, p.qdd];
        self.v.outputs_pending = true;
        self.v.inputs_dirty = false;
        self.v.time = t_end;
        Ok(Fmi2Res::Ok)
    }

    /// Evaluates the outputs a torque-driven step left pending (see the module docs).
    fn evaluate_pending(&mut self) -> Result<(), Fmi2Error> {
        if !self.v.outputs_pending {
            return Ok(());
        }
        let [q, qd, qdd] = self.v.motion;
        let t = self.v.time;
        // The base motion the step was taken under at its end (the inputs may have been set
        // since).
        let base = self
            .v
            .forward
            .map(|f| f.inputs.at(t).base)
            .unwrap_or_default();
        let mut out = std::mem::take(&mut self.v.outputs);
        let torque = out.get(slot::TORQUE).copied().unwrap_or(f64::NAN);
        let pending = self.v.mean_pending;
        let r = match self.sim.as_mut() {
            Some(sim) => sim
                .evaluate_moving(q, qd, qdd, &base, &mut out)
                .and_then(|end| {
                    let mean = match pending {
                        Some(pm) => {
                            let start = match pm.start_snap {
                                Some(s) => s,
                                None => {
                                    // The start's outputs were never read: its mass properties
                                    // (relative to B, so independent of the base motion).
                                    let [q0, qd0, qdd0] = pm.start;
                                    let mut scratch = vec![0.0; out.len()];
                                    sim.evaluate_moving(
                                        q0,
                                        qd0,
                                        qdd0,
                                        &BaseMotion::default(),
                                        &mut scratch,
                                    )?
                                }
                            };
                            let g = sim.model().gravity;
                            Some(base::step_mean(&start, &end, pm.h, &pm.base, &g))
                        }
                        None => None,
                    };
                    Ok((end, mean))
                }),
            None => Err(crate::sim::SimError::NonFinite {
                what: "model",
                value: f64::NAN,
            }),
        };
        if let Some(x) = out.get_mut(slot::TORQUE) {
            *x = torque;
        }
        let (end, mean) = match r {
            Ok(x) => x,
            Err(e) => {
                self.v.outputs = out;
                return Err(Fmi2Error::error(format!(
                    "cannot evaluate the outputs at t = {}: {e}",
                    self.v.time
                )));
            }
        };
        if let Some(m) = mean {
            write_step_mean(&self.table, &mut out, &m);
        }
        self.v.outputs = out;
        self.v.snap = Some(end);
        self.v.mean_pending = None;
        self.v.outputs_pending = false;
        Ok(())
    }

    /// The base motion set by the `base.*` inputs (a zero of either sign is +0: the fixed
    /// base's arithmetic, bit for bit).
    fn base_motion(&self) -> BaseMotion {
        let x: [f64; INPUTS - BASE_INPUT0] =
            std::array::from_fn(|k| self.v.inputs[BASE_INPUT0 + k] + 0.0);
        BaseMotion {
            omega: Vector3::new(x[0], x[1], x[2]),
            alpha: Vector3::new(x[3], x[4], x[5]),
            accel: Vector3::new(x[6], x[7], x[8]),
        }
    }

    /// The inputs of the forward dynamics at time `t`: `torque_in` and the base motion (its
    /// angular velocity carried by `base.alpha` from `t`).
    fn drive_inputs(&self, t: f64) -> DriveInputs {
        DriveInputs::new(
            self.v.inputs[InputSlot::Torque as usize],
            self.base_motion(),
            t,
        )
    }

    /// Makes sure the simulation exists for the current parameters (mobility at `q0`, the value
    /// of `what`, which a failure names).
    fn ensure_sim(&mut self, q0: f64, what: &str) -> Result<(), Fmi2Error> {
        if self.sim.is_some() && self.sim_params == self.v.params {
            return Ok(());
        }
        let sim = Simulation::new(&self.table.mechanism, &self.v.params, q0).map_err(|e| {
            Fmi2Error::error(format!("cannot build the model at {what} = {q0} rad: {e}"))
        })?;
        self.sim = Some(sim);
        self.sim_params = self.v.params.clone();
        Ok(())
    }

    /// `fmi2DoStep(tc, h)`: see the module docs.
    pub fn do_step(&mut self, tc: f64, h: f64) -> Result<Fmi2Res, Fmi2Error> {
        // Test-only: a way to raise a panic inside an FMI call (see tests/it/fmi2_abi.rs).
        #[cfg(feature = "panic-injection")]
        if self.core.name() == "panic-injection" {
            panic!("panic injected for testing");
        }
        let t_end = check_step(self.v.time, self.v.stop_time, tc, h)?;
        if self.v.drive_mode == 1 {
            return self.do_step_torque_driven(tc, t_end);
        }
        let [qa, qv, qacc] = [0, 1, 2].map(|k| self.v.inputs[k]);
        let base = self.base_motion();
        let sim = self
            .sim
            .as_ref()
            .map(|s| s.model().drive_range)
            .ok_or_else(|| Fmi2Error::error("the model was not built"))?;
        // NOTE: a file mechanism's model range carries the loop closure's continuation margin
        // beyond the user's [min, max]; the check and the message use the user's range.
        let mech = &self.table.mechanism;
        let range_doc = match mech.source {
            crate::mechanisms::catalogue::Source::File { .. } => mech.drive_range_doc.clone(),
            _ => sim.describe(),
        };
        let admissible =
            |q: f64| sim.contains(q) && q >= mech.drive_limits.0 && q <= mech.drive_limits.1;
        if !admissible(qa) {
            return Err(Fmi2Error::error(format!(
                "angle_in = {qa} rad at t = {tc} is outside the admissible range {range_doc} of {}",
                mech.drive_symbol
            )));
        }
        let jerk = self
            .v
            .jerk_in
            .or_else(|| stepping::estimate_jerk(self.v.prev_motion, tc, qv, qacc))
            .unwrap_or(0.0);
        let snap_d = self.v.snap_in.unwrap_or(0.0);
        let (q, qd, qdd) = stepping::carry(qa, qv, qacc, jerk, snap_d, h);
        if !admissible(q) {
            return Err(Fmi2Error::error(format!(
                "the commanded motion reaches {} = {q} rad at t = {t_end} (angle_in + speed_in*h \
                 + accel_in*h^2/2 + jerk*h^3/6), outside the admissible range {range_doc}",
                mech.drive_symbol,
            )));
        }
        let start = self
            .v
            .snap
            .ok_or_else(|| Fmi2Error::error("the motion-driven state was not initialized"))?;
        let base_end = base.carried(h);
        let mut out = std::mem::take(&mut self.v.outputs);
        let r = match self.sim.as_mut() {
            Some(s) => s
                .evaluate_moving(q, qd, qdd, &base_end, &mut out)
                .map(|end| (end, s.model().gravity)),
            None => Err(crate::sim::SimError::NonFinite {
                what: "model",
                value: f64::NAN,
            }),
        };
        let (end, g) = match r {
            Ok(x) => x,
            Err(e) => {
                self.v.outputs = out;
                return Err(Fmi2Error::error(format!("step to t = {t_end}: {e}")));
            }
        };
        let mean = base::step_mean(&start, &end, h, &base, &g);
        write_step_mean(&self.table, &mut out, &mean);
        self.v.outputs = out;
        self.v.snap = Some(end);
        self.v.prev_motion = Some([tc, qa, qv, qacc]);
        self.v.jerk_in = None;
        self.v.snap_in = None;
        self.v.inputs_dirty = false;
        self.v.motion = [q, qd, qdd];
        self.v.time = t_end;
        Ok(Fmi2Res::Ok)
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Result<Fmi2Res, Fmi2Error> {
        self.v.state = State::Terminated;
        Ok(Fmi2Res::Ok)
    }

    /// `fmi2Reset`: back to Instantiated with every variable at its start value.
    pub fn reset(&mut self) -> Result<Fmi2Res, Fmi2Error> {
        self.v = Self::start_values(&self.table);
        self.cfg = None;
        Ok(Fmi2Res::Ok)
    }

    fn var(&self, vr: u32, ty: VarType, what: &str) -> Result<&Variable, Fmi2Error> {
        lookup(&self.table.vars, vr, ty, what)
    }

    /// Whether `v` may be set in the current state (FMI 2.0 co-simulation table).
    fn check_settable(&self, v: &Variable) -> Result<(), Fmi2Error> {
        check_settable(v, self.v.state)
    }

    /// `fmi2SetReal`: all or nothing.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<Fmi2Res, Fmi2Error> {
        let mut roles = Vec::with_capacity(vrs.len());
        for (&vr, &x) in vrs.iter().zip(values) {
            let v = self.var(vr, VarType::Real, "Real")?;
            self.check_settable(v)?;
            if !x.is_finite() {
                return Err(Fmi2Error::error(format!("{} = {x} is not finite", v.name)));
            }
            roles.push((v.role, x));
        }
        for (role, x) in roles {
            match role {
                Role::Param(k) => {
                    if let Some(p) = self.v.params.get_mut(k) {
                        *p = x;
                    }
                }
                Role::AngleStart => self.v.angle_start = x,
                Role::SpeedStart => self.v.speed_start = x,
                Role::Input(s) => self.set_input(s as usize, x),
                Role::BaseInput(k) => self.set_input(BASE_INPUT0 + k, x),
                Role::Forward(f) => {
                    if let Some(p) = self.v.fwd.values.get_mut(f as usize) {
                        *p = x;
                    }
                }
                _ => {}
            }
            if self.v.state != State::StepComplete {
                self.v.outputs_valid = false;
            }
        }
        Ok(Fmi2Res::Ok)
    }

    /// Sets stored input `k`; after a step, a changed value makes the outputs that depend on it
    /// stale until they are read (direct feedthrough, module docs).
    fn set_input(&mut self, k: usize, x: f64) {
        if let Some(v) = self.v.inputs.get_mut(k) {
            if v.to_bits() != x.to_bits() && self.v.state == State::StepComplete {
                self.v.inputs_dirty = true;
            }
            *v = x;
        }
    }

    /// Re-evaluates the outputs at the current communication point under the inputs set since
    /// the step (direct feedthrough): motion-driven, at the motion the inputs command;
    /// torque-driven, at the step's end state with the acceleration under the new `torque_in`
    /// and base motion. The step means (of the step just completed) are kept. On error nothing
    /// changes.
    fn refresh_feedthrough(&mut self) -> Result<(), Fmi2Error> {
        self.evaluate_pending()?;
        let t = self.v.time;
        let means = self.table.layout.step_mean_slots();
        let kept: Vec<f64> = self.v.outputs.get(means.clone()).unwrap_or(&[]).to_vec();
        let mut out = std::mem::take(&mut self.v.outputs);
        let r = if self.v.drive_mode == 1 {
            let (cfg, st) = (self.cfg, self.v.forward);
            let inputs = self.drive_inputs(t);
            match (self.sim.as_mut(), cfg, st) {
                (Some(sim), Some(cfg), Some(mut st)) => sim
                    .forward_advance(&cfg, &mut st, &inputs, t)
                    .and_then(|_| {
                        let p = st.current();
                        sim.evaluate_moving(p.q, p.qd, p.qdd, &inputs.base, &mut out)?;
                        if let Some(x) = out.get_mut(slot::TORQUE) {
                            *x = inputs.torque + cfg.drive.torque(p.q, p.qd, st.friction_sign);
                        }
                        Ok(())
                    }),
                _ => Ok(()),
            }
        } else {
            let [q, qd, qdd] = [0, 1, 2].map(|k| self.v.inputs[k]);
            let base = self.base_motion();
            match self.sim.as_mut() {
                Some(sim) => sim.evaluate_moving(q, qd, qdd, &base, &mut out).map(|_| ()),
                None => Ok(()),
            }
        };
        if let Some(dst) = out.get_mut(means) {
            dst.copy_from_slice(&kept);
        }
        self.v.outputs = out;
        r.map_err(|e| {
            Fmi2Error::error(format!(
                "cannot evaluate the outputs at t = {t} under the inputs set since the step: {e}"
            ))
        })?;
        self.v.inputs_dirty = false;
        Ok(())
    }

    /// `fmi2SetRealInputDerivatives` (see [`stepping`]): the jerk and snap of the commanded
    /// motion for the next `fmi2DoStep`, as derivatives of `accel_in` (orders 1, 2), `speed_in`
    /// (2, 3) or `angle_in` (3, 4). The lower orders of `angle_in` and `speed_in` are the other
    /// motion inputs themselves and are accepted and not used; a derivative of `torque_in` or of a
    /// base input is not used either (those are held over a step, the base's angular velocity
    /// carried by `base.alpha`): `fmi2Warning`. All or nothing.
    pub fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<Fmi2Res, Fmi2Error> {
        let mut set = Vec::new();
        let mut ignored = Vec::new();
        for ((&vr, &order), &x) in vrs.iter().zip(orders).zip(values) {
            let v = self.var(vr, VarType::Real, "Real")?;
            if v.causality != Causality::Input {
                return Err(Fmi2Error::error(format!(
                    "{} is not an input: no derivative can be set",
                    v.name
                )));
            }
            if !x.is_finite() {
                return Err(Fmi2Error::error(format!(
                    "the derivative of order {order} of {} = {x} is not finite",
                    v.name
                )));
            }
            // The order of the derivative of q: accel_in is q̈, speed_in q̇, angle_in q.
            let base = match v.role {
                Role::Input(InputSlot::Angle) => Some(0),
                Role::Input(InputSlot::Speed) => Some(1),
                Role::Input(InputSlot::Accel) => Some(2),
                _ => None,
            };
            match (base, order) {
                (_, o) if o < 1 => {
                    return Err(Fmi2Error::error(format!(
                        "order {o} of {}: derivative orders start at 1",
                        v.name
                    )));
                }
                (Some(b), o) => match b + o {
                    1 | 2 => {}
                    3 => set.push((3, x)),
                    4 => set.push((4, x)),
                    _ => {
                        return Err(Fmi2Error::error(format!(
                            "the derivative of order {o} of {} is not used: the motion over a \
                             step is at most a quartic (jerk and snap: orders 1 and 2 of \
                             accel_in)",
                            v.name
                        )));
                    }
                },
                (None, _) => ignored.push(v.name.clone()),
            }
        }
        for (k, x) in set {
            if k == 3 {
                self.v.jerk_in = Some(x);
            } else {
                self.v.snap_in = Some(x);
            }
        }
        if ignored.is_empty() {
            Ok(Fmi2Res::Ok)
        } else {
            self.push_log(
                Category::Warning,
                format!(
                    "fmi2SetRealInputDerivatives: the derivatives of {} are not used (held over a \
                     step; the base's angular velocity is carried by base.alpha)",
                    ignored.join(", ")
                ),
            );
            Ok(Fmi2Res::Warning)
        }
    }

    /// `fmi2GetReal`.
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<Fmi2Res, Fmi2Error> {
        self.outputs_for_init(vrs)?;
        if self.v.inputs_dirty && self.v.state == State::StepComplete {
            let means = self.table.layout.step_mean_slots();
            let needs = vrs.iter().any(|&vr| {
                self.table
                    .get(vr)
                    .is_some_and(|v| matches!(v.role, Role::Output(s) if !means.contains(&s)))
            });
            if needs {
                self.refresh_feedthrough()?;
            }
        }
        if self.v.outputs_pending {
            let needs = vrs.iter().any(|&vr| {
                self.table
                    .get(vr)
                    .is_some_and(|v| matches!(v.role, Role::Output(s) if s > slot::TORQUE))
            });
            if needs {
                self.evaluate_pending()?;
            }
        }
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            let v = self.var(vr, VarType::Real, "Real")?;
            *o = match v.role {
                Role::Param(k) => self.v.params.get(k).copied().unwrap_or(f64::NAN),
                Role::AngleStart => self.v.angle_start,
                Role::SpeedStart => self.v.speed_start,
                Role::Input(s) => self.v.inputs[s as usize],
                Role::BaseInput(k) => self.v.inputs[BASE_INPUT0 + k],
                Role::Output(s) => self.v.outputs.get(s).copied().unwrap_or(f64::NAN),
                Role::Forward(f) => self.v.fwd.get(f),
                Role::LatchImpulse => self.v.latch_impulse,
                Role::LatchEnergy => self.v.latch_energy,
                Role::DriveMode | Role::Dof | Role::StopMode | Role::Deployed | Role::Events => {
                    f64::NAN
                }
            };
        }
        Ok(Fmi2Res::Ok)
    }

    /// In Initialization Mode, computes the outputs from the inputs when an output is asked for.
    fn outputs_for_init(&mut self, vrs: &[u32]) -> Result<(), Fmi2Error> {
        let wants_output = vrs.iter().any(|&vr| {
            self.table
                .get(vr)
                .is_some_and(|v| v.causality == Causality::Output)
        });
        if self.v.state == State::InitializationMode && wants_output {
            self.compute_initial()?;
        }
        Ok(())
    }

    /// `fmi2SetInteger` (only `driveMode`).
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<Fmi2Res, Fmi2Error> {
        let mut new = Vec::with_capacity(vrs.len());
        for (&vr, &x) in vrs.iter().zip(values) {
            let v = self.var(vr, VarType::Integer, "Integer")?;
            self.check_settable(v)?;
            if !(0..=1).contains(&x) {
                return Err(Fmi2Error::error(format!("{} = {x} must be 0 or 1", v.name)));
            }
            new.push((v.role, x));
        }
        for (role, x) in new {
            match role {
                Role::DriveMode => self.v.drive_mode = x,
                Role::StopMode => self.v.fwd.stop_mode = x,
                _ => {}
            }
            self.v.outputs_valid = false;
        }
        Ok(Fmi2Res::Ok)
    }

    /// `fmi2GetInteger`.
    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<Fmi2Res, Fmi2Error> {
        self.outputs_for_init(vrs)?;
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            let v = self.var(vr, VarType::Integer, "Integer")?;
            *o = match v.role {
                Role::DriveMode => self.v.drive_mode,
                Role::StopMode => self.v.fwd.stop_mode,
                Role::Events => self.v.events,
                _ => self.v.dof,
            };
        }
        Ok(Fmi2Res::Ok)
    }

    /// `fmi2GetBoolean` (only `deployed`).
    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<Fmi2Res, Fmi2Error> {
        self.outputs_for_init(vrs)?;
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            self.var(vr, VarType::Boolean, "Boolean")?;
            *o = i32::from(self.v.deployed);
        }
        Ok(Fmi2Res::Ok)
    }

    /// `fmi2SetBoolean`: the only Boolean variable, `deployed`, is an output.
    pub fn set_boolean(&mut self, vrs: &[u32]) -> Result<Fmi2Res, Fmi2Error> {
        for &vr in vrs {
            let v = self.var(vr, VarType::Boolean, "Boolean")?;
            self.check_settable(v)?;
        }
        Ok(Fmi2Res::Ok)
    }

    /// `fmi2GetRealOutputDerivatives`: derivatives of order 1 and 2 of `angle` and `speed`, exact
    /// for the motion over the last step (a quadratic in time).
    pub fn get_output_derivatives(
        &self,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> Result<Fmi2Res, Fmi2Error> {
        let [_, qd, qdd] = self.v.motion;
        let mut vals = Vec::with_capacity(vrs.len());
        for (&vr, &ord) in vrs.iter().zip(orders) {
            let v = self.var(vr, VarType::Real, "Real")?;
            let x = match (v.role, ord) {
                (Role::Output(slot::ANGLE), 1) => qd,
                (Role::Output(slot::ANGLE), 2) => qdd,
                (Role::Output(slot::SPEED), 1) => qdd,
                (Role::Output(slot::SPEED), 2) if self.v.drive_mode == 0 => 0.0,
                _ => {
                    return Err(Fmi2Error::error(format!(
                        "the derivative of order {ord} of {} is not available (only orders 1 and \
                         2 of angle, and of speed order 1, and 2 in driveMode = 0)",
                        v.name
                    )));
                }
            };
            vals.push(x);
        }
        for (o, x) in out.iter_mut().zip(vals) {
            *o = x;
        }
        Ok(Fmi2Res::Ok)
    }

    /// `fmi2GetRealStatus`.
    pub fn last_successful_time(&self) -> f64 {
        self.v.time
    }

    /// `fmi2GetFMUstate`.
    pub fn get_state(&self) -> SavedState {
        self.v.clone()
    }

    /// `fmi2SetFMUstate`: every value and the state of the state machine as saved.
    pub fn set_state(&mut self, s: &SavedState) -> Result<Fmi2Res, Fmi2Error> {
        if s.params.len() != self.v.params.len() || s.outputs.len() != self.v.outputs.len() {
            return Err(Fmi2Error::error("the FMU state belongs to another model"));
        }
        let cfg = match s.forward {
            Some(_) => Some(
                self.table
                    .mechanism
                    .forward_config(&s.params, &s.fwd)
                    .map_err(|e| Fmi2Error::error(format!("the FMU state is invalid: {e}")))?,
            ),
            None => None,
        };
        let old = std::mem::replace(&mut self.v, s.clone());
        if matches!(
            self.v.state,
            State::StepComplete | State::StepFailed | State::Terminated
        ) {
            let q0 = self.v.motion[0];
            if let Err(e) = self.ensure_sim(q0, "the state's angle") {
                self.v = old;
                return Err(e);
            }
        }
        self.cfg = cfg;
        Ok(Fmi2Res::Ok)
    }

    /// `fmi2SerializeFMUstate`: a versioned, GUID-tagged, checksummed byte string.
    pub fn serialize_state(&self, s: &SavedState) -> Vec<u8> {
        let mut b = state_header(STATE_FORMAT_VERSION, self.core.guid());
        b.push(s.state.code());
        b.extend_from_slice(&s.drive_mode.to_le_bytes());
        let f = |b: &mut Vec<u8>, x: f64| b.extend_from_slice(&x.to_bits().to_le_bytes());
        b.extend_from_slice(&(s.params.len() as u32).to_le_bytes());
        for &x in &s.params {
            f(&mut b, x);
        }
        f(&mut b, s.angle_start);
        f(&mut b, s.speed_start);
        for &x in &s.inputs {
            f(&mut b, x);
        }
        f(&mut b, s.start_time);
        b.push(u8::from(s.stop_time.is_some()));
        f(&mut b, s.stop_time.unwrap_or(0.0));
        f(&mut b, s.time);
        for &x in &s.motion {
            f(&mut b, x);
        }
        b.push(u8::from(s.outputs_valid));
        b.extend_from_slice(&(s.outputs.len() as u32).to_le_bytes());
        for &x in &s.outputs {
            f(&mut b, x);
        }
        b.extend_from_slice(&s.dof.to_le_bytes());
        for &x in &s.fwd.values {
            f(&mut b, x);
        }
        b.extend_from_slice(&s.fwd.stop_mode.to_le_bytes());
        b.push(u8::from(s.fwd.tolerance.is_some()));
        f(&mut b, s.fwd.tolerance.unwrap_or(0.0));
        b.push(u8::from(s.forward.is_some()));
        if let Some(st) = &s.forward {
            encode_forward(&mut b, st);
        }
        b.push(u8::from(s.deployed));
        f(&mut b, s.latch_impulse);
        f(&mut b, s.latch_energy);
        b.extend_from_slice(&s.events.to_le_bytes());
        b.push(u8::from(s.outputs_pending));
        put_opt(&mut b, s.prev_motion.as_ref().map(|x| &x[..]));
        put_opt(&mut b, s.jerk_in.as_ref().map(std::slice::from_ref));
        put_opt(&mut b, s.snap_in.as_ref().map(std::slice::from_ref));
        put_opt(&mut b, s.snap.map(snap_values).as_ref().map(|x| &x[..]));
        b.push(u8::from(s.mean_pending.is_some()));
        if let Some(pm) = &s.mean_pending {
            for &x in &pm.start {
                put(&mut b, x);
            }
            put_opt(
                &mut b,
                pm.start_snap.map(snap_values).as_ref().map(|x| &x[..]),
            );
            put(&mut b, pm.h);
            for v in [pm.base.omega, pm.base.alpha, pm.base.accel] {
                for x in v.iter() {
                    put(&mut b, *x);
                }
            }
        }
        b.push(u8::from(s.inputs_dirty));
        seal_state(&mut b);
        b
    }

    /// `fmi2DeSerializeFMUstate`: rejects anything not written by [`Instance::serialize_state`]
    /// of this model (magic, version, GUID, sizes, checksum, values).
    pub fn deserialize_state(&self, bytes: &[u8]) -> Result<SavedState, Fmi2Error> {
        let bad = state_rejected;
        let mut r = open_state(bytes, STATE_FORMAT_VERSION, self.core.guid())?;
        let t = || bad("truncated");
        let state = State::from_code(r.u8().ok_or_else(t)?).ok_or_else(|| bad("bad state"))?;
        let drive_mode = r.i32().ok_or_else(t)?;
        let np = r.u32().ok_or_else(t)? as usize;
        if np != self.v.params.len() {
            return Err(bad("wrong number of parameters"));
        }
        let mut params = Vec::with_capacity(np);
        for _ in 0..np {
            params.push(r.f64().ok_or_else(t)?);
        }
        let angle_start = r.f64().ok_or_else(t)?;
        let speed_start = r.f64().ok_or_else(t)?;
        let mut inputs = [0.0; INPUTS];
        for x in &mut inputs {
            *x = r.f64().ok_or_else(t)?;
        }
        let start_time = r.f64().ok_or_else(t)?;
        let has_stop = r.u8().ok_or_else(t)? != 0;
        let stop = r.f64().ok_or_else(t)?;
        let time = r.f64().ok_or_else(t)?;
        let mut motion = [0.0; 3];
        for x in &mut motion {
            *x = r.f64().ok_or_else(t)?;
        }
        let outputs_valid = r.u8().ok_or_else(t)? != 0;
        let no = r.u32().ok_or_else(t)? as usize;
        if no != self.v.outputs.len() {
            return Err(bad("wrong number of outputs"));
        }
        let mut outputs = Vec::with_capacity(no);
        for _ in 0..no {
            outputs.push(r.f64().ok_or_else(t)?);
        }
        let dof = r.i32().ok_or_else(t)?;
        let mut fwd = self.v.fwd;
        for x in &mut fwd.values {
            *x = r.f64().ok_or_else(t)?;
        }
        fwd.stop_mode = r.i32().ok_or_else(t)?;
        let has_tol = r.u8().ok_or_else(t)? != 0;
        let tol = r.f64().ok_or_else(t)?;
        fwd.tolerance = has_tol.then_some(tol);
        let forward = if r.u8().ok_or_else(t)? != 0 {
            Some(decode_forward(&mut r).ok_or_else(|| bad("bad torque-driven state"))?)
        } else {
            None
        };
        let deployed = r.u8().ok_or_else(t)? != 0;
        let latch_impulse = r.f64().ok_or_else(t)?;
        let latch_energy = r.f64().ok_or_else(t)?;
        let events = r.i32().ok_or_else(t)?;
        let outputs_pending = r.u8().ok_or_else(t)? != 0;
        let prev_motion = get_opt::<4>(&mut r).ok_or_else(t)?;
        let jerk_in = get_opt::<1>(&mut r).ok_or_else(t)?.map(|x| x[0]);
        let snap_in = get_opt::<1>(&mut r).ok_or_else(t)?.map(|x| x[0]);
        let snap = get_opt::<SNAP_LEN>(&mut r).ok_or_else(t)?.map(snap_of);
        let mean_pending = match r.u8().ok_or_else(t)? {
            0 => None,
            1 => {
                let start = [r.f64(), r.f64(), r.f64()];
                let [Some(a), Some(b), Some(c)] = start else {
                    return Err(t());
                };
                let start_snap = get_opt::<SNAP_LEN>(&mut r).ok_or_else(t)?.map(snap_of);
                let h = r.f64().ok_or_else(t)?;
                let base = BaseMotion {
                    omega: get_vector3(&mut r).ok_or_else(t)?,
                    alpha: get_vector3(&mut r).ok_or_else(t)?,
                    accel: get_vector3(&mut r).ok_or_else(t)?,
                };
                Some(PendingMean {
                    start: [a, b, c],
                    start_snap,
                    h,
                    base,
                })
            }
            _ => return Err(bad("bad pending step means")),
        };
        let inputs_dirty = r.u8().ok_or_else(t)? != 0;
        if !r.is_done() {
            return Err(bad("trailing bytes"));
        }
        let finite = params
            .iter()
            .chain(&inputs)
            .chain([&angle_start, &speed_start, &start_time, &time, &stop])
            .all(|x| x.is_finite());
        if !finite || !(0..=1).contains(&drive_mode) {
            return Err(bad("invalid values"));
        }
        Ok(SavedState {
            state,
            params,
            drive_mode,
            angle_start,
            speed_start,
            inputs,
            start_time,
            stop_time: has_stop.then_some(stop),
            time,
            motion,
            outputs_valid,
            outputs,
            dof,
            fwd,
            forward,
            deployed,
            latch_impulse,
            latch_energy,
            events,
            outputs_pending,
            prev_motion,
            jerk_in,
            snap_in,
            snap,
            mean_pending,
            inputs_dirty,
        })
    }
}

/// Values of a [`MassProperties`] in the serialized state.
const SNAP_LEN: usize = 37;

fn snap_values(m: MassProperties) -> [f64; SNAP_LEN] {
    let mut x = [0.0; SNAP_LEN];
    let parts = std::iter::once(m.mass)
        .chain(m.com.iter().copied())
        .chain(m.inertia.iter().copied())
        .chain(m.com_rate.iter().copied())
        .chain(m.inertia_rate.iter().copied())
        .chain(m.momentum.iter().copied())
        .chain(m.angular_momentum.iter().copied())
        .chain(m.momentum_rate.iter().copied())
        .chain(m.angular_momentum_rate.iter().copied());
    for (d, v) in x.iter_mut().zip(parts) {
        *d = v;
    }
    x
}

fn snap_of(x: [f64; SNAP_LEN]) -> MassProperties {
    let v3 = |k: usize| Vector3::new(x[k], x[k + 1], x[k + 2]);
    let m3 = |k: usize| Matrix3::from_column_slice(&x[k..k + 9]);
    MassProperties {
        mass: x[0],
        com: v3(1),
        inertia: m3(4),
        com_rate: v3(13),
        inertia_rate: m3(16),
        momentum: v3(25),
        angular_momentum: v3(28),
        momentum_rate: v3(31),
        angular_momentum_rate: v3(34),
    }
}

/// An optional run of floats: a presence byte, then the values.
fn put_opt(b: &mut Vec<u8>, x: Option<&[f64]>) {
    b.push(u8::from(x.is_some()));
    for &v in x.unwrap_or(&[]) {
        put(b, v);
    }
}

/// The inverse of [`put_opt`] for `N` values: `None` if truncated or malformed.
fn get_opt<const N: usize>(r: &mut Reader) -> Option<Option<[f64; N]>> {
    match r.u8()? {
        0 => Some(None),
        1 => {
            let mut x = [0.0; N];
            for v in &mut x {
                *v = r.f64()?;
            }
            Some(Some(x))
        }
        _ => None,
    }
}

fn put(b: &mut Vec<u8>, x: f64) {
    b.extend_from_slice(&x.to_bits().to_le_bytes());
}

fn put_point(b: &mut Vec<u8>, p: &Point) {
    let Point { t, q, qd, qdd } = *p;
    for x in [t, q, qd, qdd] {
        put(b, x);
    }
}

fn put_event(b: &mut Vec<u8>, e: &Event) {
    let Event {
        t,
        kind,
        impulse,
        energy,
    } = *e;
    put(b, t);
    b.push(match kind {
        EventKind::Latched => 0,
        EventKind::ReboundDeployed => 1,
        EventKind::ReboundFolded => 2,
        EventKind::Stuck => 3,
        EventKind::Released => 4,
        EventKind::Rested => 5,
    });
    put(b, impulse);
    put(b, energy);
}

/// Appends every field of the integrator state, bit-exact (the exhaustive destructuring makes
/// a new field a compile error here).
fn encode_forward(b: &mut Vec<u8>, s: &ForwardState) {
    let ForwardState {
        coordinate,
        q_end,
        seg,
        pending,
        t,
        h_next,
        inputs,
        latched,
        stuck,
        friction_sign,
        impulse_total,
    } = *s;
    b.push(match coordinate {
        Coordinate::Angle => 0,
        Coordinate::SqrtToDeployed => 1,
    });
    put(b, q_end);
    put_point(b, &seg.a);
    put_point(b, &seg.b);
    b.push(u8::from(pending.is_some()));
    if let Some((p, e)) = pending {
        put_point(b, &p);
        put_event(b, &e);
    }
    put(b, t);
    put(b, h_next);
    let DriveInputs {
        torque,
        base,
        base_time,
    } = inputs;
    let BaseMotion {
        omega,
        alpha,
        accel,
    } = base;
    put(b, torque);
    put(b, base_time);
    for v in [omega, alpha, accel] {
        for x in v.iter() {
            put(b, *x);
        }
    }
    b.push(u8::from(latched));
    b.push(u8::from(stuck));
    put(b, friction_sign);
    put(b, impulse_total);
}

fn get_point(r: &mut Reader) -> Option<Point> {
    Some(Point {
        t: r.f64()?,
        q: r.f64()?,
        qd: r.f64()?,
        qdd: r.f64()?,
    })
}

fn get_event(r: &mut Reader) -> Option<Event> {
    let t = r.f64()?;
    let kind = match r.u8()? {
        0 => EventKind::Latched,
        1 => EventKind::ReboundDeployed,
        2 => EventKind::ReboundFolded,
        3 => EventKind::Stuck,
        4 => EventKind::Released,
        5 => EventKind::Rested,
        _ => return None,
    };
    Some(Event {
        t,
        kind,
        impulse: r.f64()?,
        energy: r.f64()?,
    })
}

fn get_vector3(r: &mut Reader) -> Option<Vector3<f64>> {
    Some(Vector3::new(r.f64()?, r.f64()?, r.f64()?))
}

/// The inverse of [`encode_forward`].
fn decode_forward(r: &mut Reader) -> Option<ForwardState> {
    let coordinate = match r.u8()? {
        0 => Coordinate::Angle,
        1 => Coordinate::SqrtToDeployed,
        _ => return None,
    };
    let q_end = r.f64()?;
    let seg = Segment {
        a: get_point(r)?,
        b: get_point(r)?,
    };
    let pending = match r.u8()? {
        0 => None,
        1 => Some((get_point(r)?, get_event(r)?)),
        _ => return None,
    };
    let t = r.f64()?;
    let h_next = r.f64()?;
    let torque = r.f64()?;
    let base_time = r.f64()?;
    let base = BaseMotion {
        omega: get_vector3(r)?,
        alpha: get_vector3(r)?,
        accel: get_vector3(r)?,
    };
    let latched = r.u8()? != 0;
    let stuck = r.u8()? != 0;
    let friction_sign = r.f64()?;
    let impulse_total = r.f64()?;
    Some(ForwardState {
        coordinate,
        q_end,
        seg,
        pending,
        t,
        h_next,
        inputs: DriveInputs {
            torque,
            base,
            base_time,
        },
        latched,
        stuck,
        friction_sign,
        impulse_total,
    })
}

fn rep_singular(inst: &Instance) -> bool {
    inst.sim.as_ref().is_some_and(|s| s.mobility().singular)
}

/// Writes the step means into their output slots.
fn write_step_mean(table: &VariableTable, out: &mut [f64], m: &base::StepMean) {
    if let Some(dst) = out.get_mut(table.layout.step_mean_slots()) {
        dst.copy_from_slice(&step_mean_values(m));
    }
}
