//! The safe instance of `SpacecraftBus.fmu`: the rigid bus of [`crate::bus`] behind the FMI
//! state machine shared with the mechanisms ([`super::common`], [`super::unit::Unit`]).
//!
//! # Semantics
//! - Parameters (`mass`, `inertia`, `attach`, `omega_start`, `quaternion_start`) are fixed:
//!   checked when the model is built at `fmi2ExitInitializationMode` (or the first output read
//!   in Initialization Mode); an invalid one is an `fmi2Error` that names it.
//! - `fmi2DoStep(tc, h)` integrates the bus from `tc` to `tc + h` under `force` and `torque`
//!   as set at `tc`, held over the step (RK4, substeps of at most 1 ms: `ceil(h / 1 ms)`
//!   equal ones), with the rigid load of `load.mass`, `load.com`, `load.inertia` (as set at
//!   `tc`, held) integrated with the bus ([`crate::bus::LoadInertia`]); all zero (the default)
//!   is no load. A load that is not finite, has a negative mass, or makes bus + load not
//!   positive definite is an `fmi2Error` of the step (or of `fmi2ExitInitializationMode`)
//!   that changes nothing; a negative `load.mass` is refused already by `fmi2SetReal`. `fmi2SetupExperiment`'s tolerance is accepted and not used: the integrator
//!   has a fixed step.
//! - **Outputs change only in `fmi2DoStep`** (in Initialization Mode they are computed from
//!   the start values and inputs): `alpha` and `accel` at `t` are the bus's at `t` under the
//!   inputs held over the step that ended at `t` (at initialization: the start inputs), so a
//!   master can forward them to a mechanism's `base.alpha`, `base.accel` for its next step.
//! - A rejected call (non-finite value, a value that cannot be set now, bad step arguments, a
//!   foreign or corrupted FMU state) returns `fmi2Error` with a log message and changes
//!   nothing.

use super::common::{
    Core, State, check_experiment, check_settable, check_step, lookup, open_state, put_f64,
    seal_state, state_header, state_rejected,
};
use super::status::{Fmi2Error, Fmi2Res};
use super::unit::{FmuState, Unit, foreign_state};
use crate::sim::bus::{Bus, BusLoad, BusOutputs, BusState, LoadInertia};
use crate::variables::bus::{self as busvars, BusRole, BusTable, INPUT_COUNT, Quantity};
use crate::variables::{Causality, VarType};
use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};

/// Serialized-state format version of the bus; bump it on any layout change.
pub const BUS_STATE_FORMAT_VERSION: u32 = 2;

/// The values that make up an FMU state of the bus (everything but identity, logging and
/// the model cache).
#[derive(Clone, Debug, PartialEq)]
pub struct BusSaved {
    state: State,
    params: Vec<f64>,
    inputs: [f64; INPUT_COUNT],
    start_time: f64,
    stop_time: Option<f64>,
    time: f64,
    /// Whether `motion` and `held` are the initial values of the current parameters and
    /// inputs (Initialization Mode), or the result of the steps so far (Step Mode).
    initialized: bool,
    motion: BusState,
    /// The load held over the last step (at initialization: the start inputs).
    held: BusLoad,
    /// The rigid load's mass properties held over the last step (idem).
    held_inertia: LoadInertia,
}

/// One instance of the bus FMU.
#[derive(Debug)]
pub struct BusInstance {
    core: Core,
    table: BusTable,
    v: BusSaved,
    /// The model of `v.params` (a cache, rebuilt from the values).
    bus: Option<Bus>,
}

impl BusInstance {
    /// A new instance in state Instantiated with every variable at its start value.
    pub fn with_table(
        name: &str,
        table: BusTable,
        guid: String,
        resource_location: Option<&str>,
        logging_on: bool,
    ) -> Self {
        Self {
            core: Core::new(name, guid, resource_location, logging_on),
            v: Self::start_values(&table),
            table,
            bus: None,
        }
    }

    fn start_values(table: &BusTable) -> BusSaved {
        let mut inputs = [0.0; INPUT_COUNT];
        for v in &table.vars {
            if let (BusRole::Input(k), Some(s)) = (v.role, v.start)
                && let Some(x) = inputs.get_mut(k)
            {
                *x = s;
            }
        }
        BusSaved {
            state: State::Instantiated,
            params: table.default_params(),
            inputs,
            start_time: 0.0,
            stop_time: None,
            time: 0.0,
            initialized: false,
            motion: BusState::default(),
            held: BusLoad::default(),
            held_inertia: LoadInertia::default(),
        }
    }

    /// The model of the current parameters, built if needed. Leaves the values unchanged on
    /// error.
    fn model(&mut self) -> Result<Bus, Fmi2Error> {
        if let Some(b) = self.bus
            && busvars::bus_params(&self.v.params) == b.params
        {
            return Ok(b);
        }
        let bus = Bus::new(busvars::bus_params(&self.v.params))
            .map_err(|e| Fmi2Error::error(format!("cannot build the bus: {e}")))?;
        self.bus = Some(bus);
        Ok(bus)
    }

    /// The initial state and held load from the parameters and inputs (Initialization Mode).
    fn compute_initial(&mut self) -> Result<(), Fmi2Error> {
        if self.v.initialized && self.bus.is_some() {
            return Ok(());
        }
        let bus = self.model()?;
        let s = busvars::initial_state(&self.v.params, self.v.start_time)
            .map_err(|e| Fmi2Error::error(format!("cannot build the bus: {e}")))?;
        let held = busvars::load(&self.v.inputs);
        let held_inertia = busvars::load_inertia(&self.v.inputs);
        bus.outputs_with(&s, &held, &held_inertia)
            .map_err(|e| Fmi2Error::error(format!("the inputs load.*: {e}")))?;
        self.v.motion = s;
        self.v.held = held;
        self.v.held_inertia = held_inertia;
        self.v.initialized = true;
        Ok(())
    }

    fn outputs(&self) -> Result<BusOutputs, Fmi2Error> {
        let bus = self
            .bus
            .as_ref()
            .ok_or_else(|| Fmi2Error::error("the bus was not built"))?;
        bus.outputs_with(&self.v.motion, &self.v.held, &self.v.held_inertia)
            .map_err(|e| Fmi2Error::error(format!("the held inputs load.*: {e}")))
    }
}

/// Component `i` of output `q`.
fn component(o: &BusOutputs, q: Quantity, i: usize) -> f64 {
    let v = |x: &Vector3<f64>| x.get(i).copied().unwrap_or(f64::NAN);
    match q {
        Quantity::Omega => v(&o.omega),
        Quantity::Alpha => v(&o.alpha),
        Quantity::Accel => v(&o.accel),
        Quantity::Quaternion => {
            let q = o.attitude.quaternion();
            [q.w, q.i, q.j, q.k].get(i).copied().unwrap_or(f64::NAN)
        }
        Quantity::Position => v(&o.position),
        Quantity::Velocity => v(&o.velocity),
        Quantity::AttachPosition => v(&o.attach_position),
        Quantity::AttachVelocity => v(&o.attach_velocity),
        Quantity::Momentum => v(&o.momentum),
        Quantity::AngularMomentum => v(&o.angular_momentum),
        Quantity::KineticEnergy => o.kinetic_energy,
    }
}

fn put_vector(b: &mut Vec<u8>, x: &Vector3<f64>) {
    for c in x.iter() {
        put_f64(b, *c);
    }
}

impl Unit for BusInstance {
    fn core(&self) -> &Core {
        &self.core
    }
    fn core_mut(&mut self) -> &mut Core {
        &mut self.core
    }
    fn state(&self) -> State {
        self.v.state
    }
    fn poison(&mut self) {
        self.v.state = State::Fatal;
        self.bus = None;
    }

    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<Fmi2Res, Fmi2Error> {
        check_experiment(tolerance, start, stop)?;
        self.v.start_time = start;
        self.v.stop_time = stop;
        self.v.time = start;
        self.v.initialized = false;
        Ok(Fmi2Res::Ok)
    }

    fn enter_initialization_mode(&mut self) -> Result<Fmi2Res, Fmi2Error> {
        self.v.state = State::InitializationMode;
        self.v.time = self.v.start_time;
        self.v.initialized = false;
        Ok(Fmi2Res::Ok)
    }

    fn exit_initialization_mode(&mut self) -> Result<Fmi2Res, Fmi2Error> {
        self.compute_initial()?;
        self.v.time = self.v.start_time;
        self.v.state = State::StepComplete;
        let p = busvars::bus_params(&self.v.params);
        let msg = format!(
            "initialized at t = {} s: mass {} kg, principal inertia diag {:?} kg.m2, attach \
             {:?} m, omega {:?} rad/s, load mass {} kg",
            self.v.start_time,
            p.mass,
            [p.inertia.m11, p.inertia.m22, p.inertia.m33],
            [p.attach.x, p.attach.y, p.attach.z],
            [
                self.v.motion.omega.x,
                self.v.motion.omega.y,
                self.v.motion.omega.z
            ],
            self.v.held_inertia.mass,
        );
        self.push_log(super::common::Category::Events, msg);
        Ok(Fmi2Res::Ok)
    }

    fn terminate(&mut self) -> Result<Fmi2Res, Fmi2Error> {
        self.v.state = State::Terminated;
        Ok(Fmi2Res::Ok)
    }

    fn reset(&mut self) -> Result<Fmi2Res, Fmi2Error> {
        self.v = Self::start_values(&self.table);
        self.bus = None;
        Ok(Fmi2Res::Ok)
    }

    fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<Fmi2Res, Fmi2Error> {
        let mut wants_output = false;
        for &vr in vrs {
            let v = lookup(&self.table.vars, vr, VarType::Real, "Real")?;
            wants_output |= v.causality == Causality::Output;
        }
        if wants_output && self.v.state == State::InitializationMode {
            self.compute_initial()?;
        }
        let o = if wants_output {
            Some(self.outputs()?)
        } else {
            None
        };
        for (&vr, x) in vrs.iter().zip(out.iter_mut()) {
            let v = lookup(&self.table.vars, vr, VarType::Real, "Real")?;
            *x = match (v.role, &o) {
                (BusRole::Param(k), _) => self.v.params.get(k).copied().unwrap_or(f64::NAN),
                (BusRole::Input(k), _) => self.v.inputs.get(k).copied().unwrap_or(f64::NAN),
                (BusRole::Output(q, i), Some(o)) => component(o, q, i),
                (BusRole::Output(..), None) => f64::NAN,
            };
        }
        Ok(Fmi2Res::Ok)
    }

    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<Fmi2Res, Fmi2Error> {
        let mut new = Vec::with_capacity(vrs.len());
        for (&vr, &x) in vrs.iter().zip(values) {
            let v = lookup(&self.table.vars, vr, VarType::Real, "Real")?;
            check_settable(v, self.v.state)?;
            if !x.is_finite() {
                return Err(Fmi2Error::error(format!("{} = {x} is not finite", v.name)));
            }
            if let Some(lo) = v.min
                && x < lo
            {
                return Err(Fmi2Error::error(format!(
                    "{} = {x} is below its minimum {lo}",
                    v.name
                )));
            }
            new.push((v.role, x));
        }
        for (role, x) in new {
            let slot = match role {
                BusRole::Param(k) => self.v.params.get_mut(k),
                BusRole::Input(k) => self.v.inputs.get_mut(k),
                BusRole::Output(..) => None,
            };
            if let Some(s) = slot {
                *s = x;
            }
        }
        // In Step Mode a new input acts from the next step on; before, it changes the
        // initial values.
        if self.v.state != State::StepComplete {
            self.v.initialized = false;
        }
        Ok(Fmi2Res::Ok)
    }

    fn get_integer(&mut self, vrs: &[u32], _out: &mut [i32]) -> Result<Fmi2Res, Fmi2Error> {
        self.no_such_type(vrs, "Integer")
    }

    fn set_integer(&mut self, vrs: &[u32], _values: &[i32]) -> Result<Fmi2Res, Fmi2Error> {
        self.no_such_type(vrs, "Integer")
    }

    fn get_boolean(&mut self, vrs: &[u32], _out: &mut [i32]) -> Result<Fmi2Res, Fmi2Error> {
        self.no_such_type(vrs, "Boolean")
    }

    fn set_boolean(&mut self, vrs: &[u32]) -> Result<Fmi2Res, Fmi2Error> {
        self.no_such_type(vrs, "Boolean")
    }

    fn get_output_derivatives(
        &self,
        vrs: &[u32],
        _orders: &[i32],
        _out: &mut [f64],
    ) -> Result<Fmi2Res, Fmi2Error> {
        if vrs.is_empty() {
            return Ok(Fmi2Res::Ok);
        }
        Err(Fmi2Error::error(
            "not provided (maxOutputDerivativeOrder=\"0\"): alpha and accel are outputs",
        ))
    }

    fn do_step(&mut self, tc: f64, h: f64) -> Result<Fmi2Res, Fmi2Error> {
        // Test-only: a way to raise a panic inside an FMI call (see tests/it/fmi2_bus.rs).
        #[cfg(feature = "panic-injection")]
        if self.core.name() == "panic-injection" {
            panic!("panic injected for testing");
        }
        let t_end = check_step(self.v.time, self.v.stop_time, tc, h)?;
        let bus = self.model()?;
        let load = busvars::load(&self.v.inputs);
        let inertia = busvars::load_inertia(&self.v.inputs);
        let mut s = self.v.motion;
        s.t = tc;
        bus.step_with(&mut s, &load, &inertia, t_end - tc)
            .map_err(|e| Fmi2Error::error(format!("step from t = {tc} to {t_end}: {e}")))?;
        s.t = t_end;
        self.v.motion = s;
        self.v.held = load;
        self.v.held_inertia = inertia;
        self.v.time = t_end;
        Ok(Fmi2Res::Ok)
    }

    fn last_successful_time(&self) -> f64 {
        self.v.time
    }

    fn get_state(&self) -> FmuState {
        FmuState::Bus(Box::new(self.v.clone()))
    }

    fn set_state(&mut self, s: &FmuState) -> Result<Fmi2Res, Fmi2Error> {
        let FmuState::Bus(s) = s else {
            return Err(foreign_state());
        };
        if s.params.len() != self.v.params.len() {
            return Err(foreign_state());
        }
        let old = std::mem::replace(&mut self.v, (**s).clone());
        if self.v.initialized
            && let Err(e) = self.model().and_then(|_| self.outputs())
        {
            self.v = old;
            return Err(e);
        }
        Ok(Fmi2Res::Ok)
    }

    fn serialize_state(&self, s: &FmuState) -> Result<Vec<u8>, Fmi2Error> {
        let FmuState::Bus(s) = s else {
            return Err(foreign_state());
        };
        // Exhaustive destructuring: a new field is a compile error here.
        let BusSaved {
            state,
            params,
            inputs,
            start_time,
            stop_time,
            time,
            initialized,
            motion,
            held,
            held_inertia,
        } = s.as_ref();
        let mut b = state_header(BUS_STATE_FORMAT_VERSION, self.core.guid());
        b.push(state.code());
        b.extend_from_slice(&(params.len() as u32).to_le_bytes());
        for &x in params {
            put_f64(&mut b, x);
        }
        for &x in inputs {
            put_f64(&mut b, x);
        }
        put_f64(&mut b, *start_time);
        b.push(u8::from(stop_time.is_some()));
        put_f64(&mut b, stop_time.unwrap_or(0.0));
        put_f64(&mut b, *time);
        b.push(u8::from(*initialized));
        let BusState {
            t,
            position,
            velocity,
            attitude,
            omega,
        } = motion;
        put_f64(&mut b, *t);
        put_vector(&mut b, position);
        put_vector(&mut b, velocity);
        let q = attitude.quaternion();
        for x in [q.w, q.i, q.j, q.k] {
            put_f64(&mut b, x);
        }
        put_vector(&mut b, omega);
        let BusLoad { force, torque } = held;
        put_vector(&mut b, force);
        put_vector(&mut b, torque);
        let LoadInertia { mass, com, inertia } = held_inertia;
        put_f64(&mut b, *mass);
        put_vector(&mut b, com);
        for x in inertia.iter() {
            put_f64(&mut b, *x);
        }
        seal_state(&mut b);
        Ok(b)
    }

    fn deserialize_state(&self, bytes: &[u8]) -> Result<FmuState, Fmi2Error> {
        let bad = state_rejected;
        let mut r = open_state(bytes, BUS_STATE_FORMAT_VERSION, self.core.guid())?;
        let t = || bad("truncated");
        let state = State::from_code(r.u8().ok_or_else(t)?).ok_or_else(|| bad("bad state"))?;
        let np = r.u32().ok_or_else(t)? as usize;
        if np != self.v.params.len() {
            return Err(bad("wrong number of parameters"));
        }
        let mut params = Vec::with_capacity(np);
        for _ in 0..np {
            params.push(r.f64().ok_or_else(t)?);
        }
        let mut inputs = [0.0; INPUT_COUNT];
        for x in &mut inputs {
            *x = r.f64().ok_or_else(t)?;
        }
        let start_time = r.f64().ok_or_else(t)?;
        let has_stop = r.u8().ok_or_else(t)? != 0;
        let stop = r.f64().ok_or_else(t)?;
        let time = r.f64().ok_or_else(t)?;
        let initialized = r.u8().ok_or_else(t)? != 0;
        let mut vals = [0.0; 1 + 3 + 3 + 4 + 3 + 3 + 3];
        let mut held_inertia = [0.0; 1 + 3 + 9];
        for x in vals.iter_mut().chain(held_inertia.iter_mut()) {
            *x = r.f64().ok_or_else(t)?;
        }
        if !r.is_done() {
            return Err(bad("trailing bytes"));
        }
        let finite = params
            .iter()
            .chain(&inputs)
            .chain(&vals)
            .chain(&held_inertia)
            .chain([&start_time, &stop, &time])
            .all(|x| x.is_finite());
        if !finite {
            return Err(bad("invalid values"));
        }
        let [
            mt,
            px,
            py,
            pz,
            vx,
            vy,
            vz,
            qw,
            qx,
            qy,
            qz,
            wx,
            wy,
            wz,
            fx,
            fy,
            fz,
            tx,
            ty,
            tz,
        ] = vals;
        let q = Quaternion::new(qw, qx, qy, qz);
        // NOTE: the attitude was saved normalized; `new_unchecked` keeps its bits (a
        // renormalization could change the last ulp and break the bit-exact continuation).
        if (q.norm() - 1.0).abs() > 1e-12 {
            return Err(bad("attitude is not a unit quaternion"));
        }
        let motion = BusState {
            t: mt,
            position: Vector3::new(px, py, pz),
            velocity: Vector3::new(vx, vy, vz),
            attitude: UnitQuaternion::new_unchecked(q),
            omega: Vector3::new(wx, wy, wz),
        };
        Ok(FmuState::Bus(Box::new(BusSaved {
            state,
            params,
            inputs,
            start_time,
            stop_time: has_stop.then_some(stop),
            time,
            initialized,
            motion,
            held: BusLoad {
                force: Vector3::new(fx, fy, fz),
                torque: Vector3::new(tx, ty, tz),
            },
            held_inertia: LoadInertia {
                mass: held_inertia[0],
                com: Vector3::new(held_inertia[1], held_inertia[2], held_inertia[3]),
                // Column-major, as serialized.
                inertia: Matrix3::from_column_slice(&held_inertia[4..]),
            },
        })))
    }
}
