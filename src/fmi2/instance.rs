//! The safe FMI 2.0 co-simulation instance of a mechanism: the FMI state machine, the
//! value-reference dispatch onto [`crate::sim::CoSim`] (which holds the values, steps and owns
//! the semantics: its module docs) and the status mapping. Rust types only: the guard converts
//! the C arguments and sends the queued log records to the importer's logger.
//!
//! What is FMI 2 here: the states (`fmi2SetReal` of a parameter only before
//! `fmi2ExitInitializationMode`, of an input also after), the checks of `fmi2SetupExperiment`
//! and `fmi2DoStep`'s arguments (`common`), `fmi2SetRealInputDerivatives` and
//! `fmi2GetRealOutputDerivatives` in terms of the variables, and the FMU state's envelope
//! (magic, version, GUID, checksum) around [`CoSimState::encode`]. A rejected call has no
//! effect: the instance stays exactly as it was, so the importer may correct the input, restore
//! a saved FMU state, reset or free.

pub use super::common::{Category, LogRecord, State, TIME_TOLERANCE, parse_file_uri};
use super::common::{
    Core, check_experiment, check_settable, check_step, lookup, open_state, seal_state,
    state_header, state_rejected,
};
use super::description;
use super::status::{Fmi2Error, Fmi2Res};
use crate::sim::cosim::{Input, Inputs, Phase, Real, STATE_FORMAT_VERSION, Start};
use crate::sim::{CoSim, CoSimError, CoSimState, Mechanism, slot};
use crate::variables::{Causality, InputSlot, Role, VarType, Variable, VariableTable};

/// An FMU state: the state machine's state and the co-simulation's values.
#[derive(Clone, Debug, PartialEq)]
pub struct SavedState {
    state: State,
    sim: CoSimState,
}

/// One FMU instance.
#[derive(Debug)]
pub struct Instance {
    pub(super) core: Core,
    table: VariableTable,
    state: State,
    cosim: CoSim,
}

/// The co-simulation quantity a Real variable is.
fn real_of(role: Role) -> Option<Real> {
    Some(match role {
        Role::Param(k) => Real::Param(k),
        Role::AngleStart => Real::AngleStart,
        Role::SpeedStart => Real::SpeedStart,
        Role::Input(s) => Real::Input(input_of(s)),
        Role::BaseInput(k) => Real::Input(Input::Base(k)),
        Role::Output(s) => Real::Output(s),
        Role::Forward(f) => Real::Forward(f),
        Role::LatchImpulse => Real::LatchImpulse,
        Role::LatchEnergy => Real::LatchEnergy,
        Role::DriveMode | Role::Dof | Role::StopMode | Role::Deployed | Role::Events => {
            return None;
        }
    })
}

fn input_of(s: InputSlot) -> Input {
    match s {
        InputSlot::Angle => Input::Angle,
        InputSlot::Speed => Input::Speed,
        InputSlot::Accel => Input::Accel,
        InputSlot::Torque => Input::Torque,
    }
}

/// The co-simulation's phase in FMI 2 state `s`.
fn phase(s: State) -> Phase {
    match s {
        State::Instantiated => Phase::Setup,
        State::InitializationMode => Phase::Initializing,
        State::StepComplete => Phase::Running,
        State::StepFailed | State::Terminated | State::Error | State::Fatal => Phase::Stopped,
    }
}

fn error(e: CoSimError) -> Fmi2Error {
    Fmi2Error::error(e.0)
}

/// The start values the table declares.
fn start_values(table: &VariableTable) -> Start {
    let start = |r: Role| {
        table
            .vr_of(r)
            .and_then(|vr| table.get(vr))
            .and_then(|v| v.start)
            .unwrap_or(0.0)
    };
    Start {
        drive_mode: start(Role::DriveMode) as i32,
        angle_start: start(Role::AngleStart),
        speed_start: start(Role::SpeedStart),
        inputs: Inputs {
            motion: [InputSlot::Angle, InputSlot::Speed, InputSlot::Accel]
                .map(|s| start(Role::Input(s))),
            torque: start(Role::Input(InputSlot::Torque)),
            base: std::array::from_fn(|k| start(Role::BaseInput(k))),
        },
    }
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
            cosim: CoSim::new(&table.mechanism, &start_values(&table)),
            state: State::Instantiated,
            table,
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
        self.state
    }

    /// The FMU's current time (s).
    pub fn time(&self) -> f64 {
        self.cosim.time()
    }

    /// Marks the instance poisoned (after a caught panic).
    pub fn poison(&mut self) {
        self.state = State::Fatal;
        self.cosim.drop_model();
    }

    /// Queues a message if its category is on.
    pub fn push_log(&mut self, category: Category, message: String) {
        self.core.push_log(category, message);
    }

    /// Takes the queued messages.
    pub fn drain_log(&mut self) -> Vec<LogRecord> {
        self.take_notes();
        self.core.drain_log()
    }

    /// Moves the co-simulation's notes to the log.
    fn take_notes(&mut self) {
        for n in self.cosim.drain_notes() {
            let c = if n.warning {
                Category::Warning
            } else {
                Category::Events
            };
            self.core.push_log(c, n.text);
        }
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
    /// torque-driven mode.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<Fmi2Res, Fmi2Error> {
        check_experiment(tolerance, start, stop)?;
        self.cosim.setup(tolerance, start, stop);
        Ok(Fmi2Res::Ok)
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Result<Fmi2Res, Fmi2Error> {
        self.state = State::InitializationMode;
        self.cosim.enter_initialization();
        Ok(Fmi2Res::Ok)
    }

    /// `fmi2ExitInitializationMode`: builds the model, evaluates the outputs at the inputs,
    /// finds the mobility (`fmi2Warning` at a singular configuration).
    pub fn exit_initialization_mode(&mut self) -> Result<Fmi2Res, Fmi2Error> {
        let r = self.cosim.initialize(&self.table.mechanism);
        self.take_notes();
        let singular = r.map_err(error)?;
        self.state = State::StepComplete;
        Ok(if singular {
            Fmi2Res::Warning
        } else {
            Fmi2Res::Ok
        })
    }

    /// `fmi2DoStep(tc, h)`: see [`crate::sim::cosim`].
    pub fn do_step(&mut self, tc: f64, h: f64) -> Result<Fmi2Res, Fmi2Error> {
        // Test-only: a way to raise a panic inside an FMI call (see tests/it/fmi2_abi.rs).
        #[cfg(feature = "panic-injection")]
        if self.core.name() == "panic-injection" {
            panic!("panic injected for testing");
        }
        let t_end = check_step(self.cosim.time(), self.cosim.stop_time(), tc, h)?;
        let r = self.cosim.step(&self.table.mechanism, tc, h, t_end);
        self.take_notes();
        r.map_err(error)?;
        Ok(Fmi2Res::Ok)
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Result<Fmi2Res, Fmi2Error> {
        self.state = State::Terminated;
        Ok(Fmi2Res::Ok)
    }

    /// `fmi2Reset`: back to Instantiated with every variable at its start value.
    pub fn reset(&mut self) -> Result<Fmi2Res, Fmi2Error> {
        self.state = State::Instantiated;
        self.cosim
            .reset(&self.table.mechanism, &start_values(&self.table));
        Ok(Fmi2Res::Ok)
    }

    fn var(&self, vr: u32, ty: VarType, what: &str) -> Result<&Variable, Fmi2Error> {
        lookup(&self.table.vars, vr, ty, what)
    }

    /// Whether `v` may be set in the current state (FMI 2.0 co-simulation table).
    fn check_settable(&self, v: &Variable) -> Result<(), Fmi2Error> {
        check_settable(v, self.state)
    }

    /// `fmi2SetReal`: all or nothing.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<Fmi2Res, Fmi2Error> {
        let mut set = Vec::with_capacity(vrs.len());
        for (&vr, &x) in vrs.iter().zip(values) {
            let v = self.var(vr, VarType::Real, "Real")?;
            self.check_settable(v)?;
            if !x.is_finite() {
                return Err(Fmi2Error::error(format!("{} = {x} is not finite", v.name)));
            }
            set.push((real_of(v.role), x));
        }
        let phase = phase(self.state);
        for (q, x) in set {
            if let Some(q) = q {
                self.cosim.set_real(q, x, phase);
            }
        }
        Ok(Fmi2Res::Ok)
    }

    /// `fmi2SetRealInputDerivatives` (see [`crate::sim::stepping`]): the jerk and snap of the commanded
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
                self.cosim.set_jerk(x);
            } else {
                self.cosim.set_snap(x);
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
        self.prepare_outputs(vrs)?;
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            let v = self.var(vr, VarType::Real, "Real")?;
            *o = real_of(v.role).map_or(f64::NAN, |q| self.cosim.real(q));
        }
        Ok(Fmi2Res::Ok)
    }

    /// Makes the outputs among `vrs` current (initialization, direct feedthrough, lazy outputs:
    /// [`CoSim::prepare_outputs`]).
    fn prepare_outputs(&mut self, vrs: &[u32]) -> Result<(), Fmi2Error> {
        let Self { table, cosim, .. } = self;
        let phase = phase(self.state);
        let outputs = phase == Phase::Initializing
            && vrs.iter().any(|&vr| {
                table
                    .get(vr)
                    .is_some_and(|v| v.causality == Causality::Output)
            });
        let slots = vrs.iter().filter_map(|&vr| match table.get(vr)?.role {
            Role::Output(s) => Some(s),
            _ => None,
        });
        cosim
            .prepare_outputs(&table.mechanism, phase, outputs, slots)
            .map_err(error)
    }

    /// `fmi2SetInteger` (`driveMode`, `stopMode`).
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
                Role::DriveMode => self.cosim.set_drive_mode(x),
                Role::StopMode => self.cosim.set_stop_mode(x),
                _ => {}
            }
        }
        Ok(Fmi2Res::Ok)
    }

    /// `fmi2GetInteger`.
    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<Fmi2Res, Fmi2Error> {
        self.prepare_outputs(vrs)?;
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            let v = self.var(vr, VarType::Integer, "Integer")?;
            *o = match v.role {
                Role::DriveMode => self.cosim.drive_mode(),
                Role::StopMode => self.cosim.stop_mode(),
                Role::Events => self.cosim.events(),
                _ => self.cosim.dof(),
            };
        }
        Ok(Fmi2Res::Ok)
    }

    /// `fmi2GetBoolean` (only `deployed`).
    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<Fmi2Res, Fmi2Error> {
        self.prepare_outputs(vrs)?;
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            self.var(vr, VarType::Boolean, "Boolean")?;
            *o = i32::from(self.cosim.deployed());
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
        let [_, qd, qdd] = self.cosim.motion();
        let mut vals = Vec::with_capacity(vrs.len());
        for (&vr, &ord) in vrs.iter().zip(orders) {
            let v = self.var(vr, VarType::Real, "Real")?;
            let x = match (v.role, ord) {
                (Role::Output(slot::ANGLE), 1) => qd,
                (Role::Output(slot::ANGLE), 2) => qdd,
                (Role::Output(slot::SPEED), 1) => qdd,
                (Role::Output(slot::SPEED), 2) if self.cosim.drive_mode() == 0 => 0.0,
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
        self.cosim.time()
    }

    /// `fmi2GetFMUstate`.
    pub fn get_state(&self) -> SavedState {
        SavedState {
            state: self.state,
            sim: self.cosim.state(),
        }
    }

    /// `fmi2SetFMUstate`: every value and the state of the state machine as saved.
    pub fn set_state(&mut self, s: &SavedState) -> Result<Fmi2Res, Fmi2Error> {
        let rebuild = matches!(
            s.state,
            State::StepComplete | State::StepFailed | State::Terminated
        );
        self.cosim
            .restore(&self.table.mechanism, &s.sim, rebuild)
            .map_err(error)?;
        self.state = s.state;
        Ok(Fmi2Res::Ok)
    }

    /// `fmi2SerializeFMUstate`: a versioned, GUID-tagged, checksummed byte string around the
    /// co-simulation's encoding.
    pub fn serialize_state(&self, s: &SavedState) -> Vec<u8> {
        let mut b = state_header(STATE_FORMAT_VERSION, self.core.guid());
        b.push(s.state.code());
        s.sim.encode(&mut b);
        seal_state(&mut b);
        b
    }

    /// `fmi2DeSerializeFMUstate`: rejects anything not written by [`Instance::serialize_state`]
    /// of this model (magic, version, GUID, checksum, sizes, values).
    pub fn deserialize_state(&self, bytes: &[u8]) -> Result<SavedState, Fmi2Error> {
        let mut r = open_state(bytes, STATE_FORMAT_VERSION, self.core.guid())?;
        let code = r.u8().ok_or_else(|| state_rejected("truncated"))?;
        let state = State::from_code(code).ok_or_else(|| state_rejected("bad state"))?;
        let sim = CoSimState::decode(&self.table.mechanism, r.rest())
            .map_err(|e| state_rejected(&e.0))?;
        Ok(SavedState { state, sim })
    }
}
