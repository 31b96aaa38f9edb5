//! [`Simulation`]: a mechanism's model and workspace, evaluating every output at a motion
//! state (fixed or moving base) and advancing torque-driven motion through
//! [`crate::dynamics::forward`].

use super::SimError;
use super::outputs::{COUPLING_LEN, OutputLayout, PER_BODY, slot, step_mean_values};
use crate::dynamics;
use crate::dynamics::base::{self, BaseMotion, CouplingSums, MassProperties};
use crate::dynamics::forward::{self, DriveInputs, Event, ForwardConfig, ForwardState};
use crate::graph::BodyId;
use crate::kinematics::{self, KinematicsError, MobilityReport};
use crate::mechanisms::catalogue::{Built, Measure, Mechanism};
use crate::model::{Data, Model};
use crate::screw::Wrench;

/// A model and its workspace, evaluating outputs at motion states.
#[derive(Debug)]
pub struct Simulation {
    model: Model,
    data: Data,
    mobility: MobilityReport,
    evaluator: Box<dyn kinematics::Evaluator>,
    measures: Vec<Measure>,
    /// The mechanism's declared drive limits (closed) and their words: motion states outside
    /// them are refused whatever the engine could place.
    limits: (f64, f64),
    limits_doc: String,
}

impl Simulation {
    /// Builds the model from `values` and analyses its mobility at the initial drive angle
    /// `q0` (or, if `q0` is singular, at a regular configuration near it: see
    /// [`Simulation::mobility`]). Fails on invalid parameters or an inadmissible `q0`.
    pub fn new(mech: &Mechanism, values: &[f64], q0: f64) -> Result<Self, SimError> {
        let Built { model, evaluator } = mech.build_with_evaluator(values)?;
        let mut data = Data::new(&model);
        finite("angle", q0)?;
        let (lo, hi) = mech.drive_limits;
        if !(model.drive_range.contains(q0) && q0 >= lo && q0 <= hi) {
            let range = if model.drive_range.contains(q0) {
                mech.drive_range_doc.clone()
            } else {
                model.drive_range.describe()
            };
            return Err(KinematicsError::OutOfRange {
                symbol: model.drive_range.symbol,
                value: q0,
                range,
            }
            .into());
        }
        let mobility = kinematics::mobility(&model, &data, q0)?;
        data.q = f64::NAN;
        let mut sim = Self {
            model,
            data,
            mobility,
            evaluator,
            measures: mech.measures.clone(),
            limits: mech.drive_limits,
            limits_doc: mech.drive_range_doc.clone(),
        };
        // Leave the workspace at q0 when it is regular; a singular q0 is reported when a motion
        // state there is evaluated.
        let _ = sim.update(q0, 0.0);
        Ok(sim)
    }

    /// The engine's model.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The output layout of this simulation.
    pub fn layout(&self) -> OutputLayout {
        OutputLayout {
            bodies: self.model.nbodies(),
            measures: self.measures.len(),
        }
    }

    /// The mobility report at the initial configuration.
    pub fn mobility(&self) -> &MobilityReport {
        &self.mobility
    }

    /// The mechanism's DOF from the screw rank at the initial configuration, or at a regular
    /// configuration near it when that one is singular (`mobility().singular`).
    #[allow(clippy::misnamed_getters)] // NOTE: intentionally the regular DOF, not `dof`.
    pub fn dof(&self) -> usize {
        self.mobility.regular_dof
    }

    /// Evaluates every output at drive angle `q` (rad), rate `qd` (rad/s) and acceleration
    /// `qdd` (rad/s²) on a fixed base into `out` (length [`OutputLayout::len`]). On error `out`
    /// is unchanged.
    pub fn evaluate(&mut self, q: f64, qd: f64, qdd: f64, out: &mut [f64]) -> Result<(), SimError> {
        self.evaluate_moving(q, qd, qdd, &BaseMotion::default(), out)
            .map(|_| ())
    }

    /// As [`Simulation::evaluate`] on a base moving with `base` (SPEC §4): the torque and the
    /// base wrench include the inertial loads of the base's motion; the kinematic outputs and
    /// the kinetic energy are relative to the base frame B. A zero `base` gives the fixed-base
    /// outputs bit for bit. Returns the mass properties and momenta relative to B with their
    /// rates (what [`base::step_mean`] takes at the ends of a step).
    pub fn evaluate_moving(
        &mut self,
        q: f64,
        qd: f64,
        qdd: f64,
        base: &BaseMotion,
        out: &mut [f64],
    ) -> Result<MassProperties, SimError> {
        finite("angle", q)?;
        finite("speed", qd)?;
        finite("accel", qdd)?;
        if !(q >= self.limits.0 && q <= self.limits.1) {
            return Err(KinematicsError::OutOfRange {
                symbol: self.model.drive_range.symbol,
                value: q,
                range: self.limits_doc.clone(),
            }
            .into());
        }
        for v in base.omega.iter().chain(&base.alpha).chain(&base.accel) {
            finite("base motion", *v)?;
        }
        if out.len() != self.layout().len() {
            return Err(SimError::ParameterCount {
                expected: self.layout().len(),
                got: out.len(),
            });
        }
        self.update(q, qd)?;
        let (model, data) = (&self.model, &self.data);
        // The equation of motion T = m q̈ + c q̇² + g (the same torque as the Newton–Euler sum of
        // `dynamics::inverse_dynamics`, in one pass), and K = ½ m q̇².
        let eom = dynamics::eom_terms(model, data);
        let torque = if base.is_zero() {
            eom.torque(qd, qdd)
        } else {
            base::inverse_dynamics_moving(model, data, qd, qdd, base)
        };
        let kinetic = 0.5 * eom.m * qd * qd;
        let potential = dynamics::potential_energy(model, data);
        for (what, v) in [
            ("torque", torque),
            ("kineticEnergy", kinetic),
            ("potentialEnergy", potential),
        ] {
            finite(what, v)?;
        }
        let drive = [q, qd, qdd, torque, kinetic, potential];
        let (head, rest) = out.split_at_mut(slot::DRIVE_SLOTS);
        let (bodies, tail) = rest.split_at_mut(PER_BODY * model.nbodies());
        head.copy_from_slice(&drive);
        // The coupling sums visit the bodies with the motion computed for their outputs.
        let mut sums = CouplingSums::default();
        for (k, chunk) in bodies.chunks_exact_mut(PER_BODY).enumerate() {
            let b = BodyId(k as u32);
            let pose = &data.placement.poses[k];
            let p = pose.translation.vector;
            let mut quat = *pose.rotation.quaternion();
            if quat.w < 0.0 {
                quat = -quat;
            }
            let m = kinematics::body_motion(data, b, qd, qdd);
            if b != model.fixed {
                sums.add(model, &data.inertias[k], &m, base);
            }
            let (v, a) = (m.com_velocity, m.com_acceleration);
            let w = m.twist.angular();
            let al = m.twist_derivative.angular();
            let values: [f64; PER_BODY] = [
                p.x, p.y, p.z, quat.w, quat.i, quat.j, quat.k, v.x, v.y, v.z, w.x, w.y, w.z, a.x,
                a.y, a.z, al.x, al.y, al.z,
            ];
            chunk.copy_from_slice(&values);
        }
        let (coupling, measures) = tail.split_at_mut(COUPLING_LEN);
        coupling.copy_from_slice(&coupling_block(&sums, base));
        for (x, m) in measures.iter_mut().zip(&self.measures) {
            *x = (m.eval)(&data.placement);
        }
        Ok(sums.mass_properties())
    }

    /// A torque-driven state at time `t0`, angle `q0` (rad) and rate `qd0` (rad/s), under
    /// `inputs` (torque and base motion) held constant until the next change (see [`forward`]).
    pub fn forward_start(
        &mut self,
        cfg: &ForwardConfig,
        t0: f64,
        q0: f64,
        qd0: f64,
        inputs: DriveInputs,
    ) -> Result<ForwardState, SimError> {
        let kin = self.evaluator.as_ref();
        let r = ForwardState::new(&self.model, &mut self.data, kin, cfg, t0, q0, qd0, inputs);
        // NOTE: the integrator leaves the workspace at its last stage; drop the cache.
        self.data.q = f64::NAN;
        Ok(r?)
    }

    /// Advances `state` to `t1` under `inputs` held constant: the events passed. On error
    /// `state` is unchanged.
    pub fn forward_advance(
        &mut self,
        cfg: &ForwardConfig,
        state: &mut ForwardState,
        inputs: &DriveInputs,
        t1: f64,
    ) -> Result<Vec<Event>, SimError> {
        let kin = self.evaluator.as_ref();
        let r = forward::advance(&self.model, &mut self.data, kin, cfg, state, inputs, t1);
        self.data.q = f64::NAN;
        Ok(r?)
    }

    /// Brings the workspace to drive angle `q` (skipped when it is already there).
    fn update(&mut self, q: f64, qd: f64) -> Result<(), SimError> {
        if self.evaluator.caches() && self.data.q.to_bits() == q.to_bits() {
            return Ok(());
        }
        // NOTE: a failed update leaves `data.q` at the failed angle with stale rates; poison
        // the cache so that the next call recomputes.
        let r = self
            .evaluator
            .update_moving(&self.model, &mut self.data, q, qd);
        if r.is_err() {
            self.data.q = f64::NAN;
        }
        Ok(r?)
    }
}

/// The coupling block of the outputs (SPEC §4) in [`COUPLING_QUANTITIES`] order.
fn coupling_block(sums: &CouplingSums, base: &BaseMotion) -> [f64; COUPLING_LEN] {
    let w = sums.base_wrench();
    let mp = sums.mass_properties();
    let (f, n) = (w.force(), w.moment());
    // The base's accelerations enter the wrench as those of a rigid body with the mechanism's
    // mass properties: −[I_O α + m c × a_O; m (a_O + α × c)] (see `dynamics::base`).
    let (al, acc) = (base.alpha, base.accel);
    let mc = mp.com * mp.mass;
    let fb = f + acc * mp.mass + al.cross(&mc);
    let nb = n + mp.inertia * al + mc.cross(&acc);
    let (c, cr, p, h) = (mp.com, mp.com_rate, mp.momentum, mp.angular_momentum);
    let i6 = MassProperties::inertia6(&mp.inertia);
    let ir6 = MassProperties::inertia6(&mp.inertia_rate);
    let mut block = [0.0; COUPLING_LEN];
    let head = [
        f.x, f.y, f.z, n.x, n.y, n.z, fb.x, fb.y, fb.z, nb.x, nb.y, nb.z, mp.mass, c.x, c.y, c.z,
        cr.x, cr.y, cr.z, i6[0], i6[1], i6[2], i6[3], i6[4], i6[5], ir6[0], ir6[1], ir6[2], ir6[3],
        ir6[4], ir6[5], p.x, p.y, p.z, h.x, h.y, h.z,
    ];
    block[..head.len()].copy_from_slice(&head);
    // Before any step the step means are the instantaneous values.
    let mean = base::StepMean::instantaneous(&mp, &Wrench::new(n, f), &Wrench::new(nb, fb));
    block[head.len()..].copy_from_slice(&step_mean_values(&mean));
    block
}

fn finite(what: &'static str, value: f64) -> Result<(), SimError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(SimError::NonFinite { what, value })
    }
}
