//! A spacecraft bus to couple the mechanisms with: one rigid body with quaternion attitude.
//!
//! Frames: the inertial frame I, and the bus body frame B, whose origin is the **attachment
//! point** (where the mechanism's base is mounted; SPEC §4's base frame). At `t = 0` the axes
//! of B are those of I. The bus's centre of mass sits at `−attach` in B (i.e. `attach` is the
//! attachment point relative to the centre of mass, in B).
//!
//! Equations (Euler, about the centre of mass, body frame):
//! `m a_c = R F`, `I ω̇ + ω × I ω = τ + attach × F`, `q̇ = ½ q ⊗ (0, ω)`,
//! with `F`, `τ` the force and the torque about the attachment point applied to the bus, in B.
//! The motion it hands to the mechanism (SPEC §4 inputs) is, in B: `ω`, `α = ω̇`, and the
//! attachment point's acceleration `a_O = Rᵀ a_c + α × attach + ω × (ω × attach)`.
//!
//! Integration: classical Runge–Kutta 4 with the inputs held over the step, substeps of at
//! most `h_max`, the quaternion renormalized after each substep.

use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

/// Physical parameters of the bus.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct BusParams {
    /// Mass (kg).
    pub mass: f64,
    /// Inertia tensor about the centre of mass, in B (kg·m²).
    pub inertia: Matrix3<f64>,
    /// The attachment point relative to the centre of mass, in B (m).
    pub attach: Vector3<f64>,
}

impl Default for BusParams {
    /// A 1000 kg bus, inertia diag(800, 900, 600) kg·m², mechanism mounted 1 m above its centre.
    fn default() -> Self {
        Self {
            mass: 1000.0,
            inertia: Matrix3::from_diagonal(&Vector3::new(800.0, 900.0, 600.0)),
            attach: Vector3::new(0.0, 0.0, 1.0),
        }
    }
}

/// The bus's state.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct BusState {
    /// Time (s).
    pub t: f64,
    /// Position of the centre of mass in I (m).
    pub position: Vector3<f64>,
    /// Velocity of the centre of mass in I (m/s).
    pub velocity: Vector3<f64>,
    /// Attitude: rotation from B to I.
    pub attitude: UnitQuaternion<f64>,
    /// Angular velocity in B (rad/s).
    pub omega: Vector3<f64>,
}

impl Default for BusState {
    fn default() -> Self {
        Self {
            t: 0.0,
            position: Vector3::zeros(),
            velocity: Vector3::zeros(),
            attitude: UnitQuaternion::identity(),
            omega: Vector3::zeros(),
        }
    }
}

/// The load on the bus from what is mounted on it, in B: a force and a torque about the
/// attachment point.
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct BusLoad {
    /// Force (N), in B.
    pub force: Vector3<f64>,
    /// Torque about the attachment point (N·m), in B.
    pub torque: Vector3<f64>,
}

/// Everything the bus reports at a state under a load (what a coupled mechanism and a host
/// read). Frames as in the module docs: B the body frame (origin at the attachment point), I
/// inertial.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BusOutputs {
    /// Angular velocity of B relative to I, in B (rad/s).
    pub omega: Vector3<f64>,
    /// Angular acceleration of B relative to I, in B (rad/s²), under the load.
    pub alpha: Vector3<f64>,
    /// Inertial acceleration of the attachment point, in B (m/s²), under the load.
    pub accel: Vector3<f64>,
    /// Attitude: rotation from B to I.
    pub attitude: UnitQuaternion<f64>,
    /// Position of the centre of mass, in I (m).
    pub position: Vector3<f64>,
    /// Velocity of the centre of mass, in I (m/s).
    pub velocity: Vector3<f64>,
    /// Position of the attachment point, in I (m).
    pub attach_position: Vector3<f64>,
    /// Velocity of the attachment point, in I (m/s).
    pub attach_velocity: Vector3<f64>,
    /// Linear momentum `m v_c`, in I (kg·m/s).
    pub momentum: Vector3<f64>,
    /// Angular momentum about I's origin, in I (N·m·s): `r_c × m v_c + R I_c ω`.
    pub angular_momentum: Vector3<f64>,
    /// Kinetic energy `½ m |v_c|² + ½ ωᵀ I_c ω` (J).
    pub kinetic_energy: f64,
}

/// Errors of the bus model.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum BusError {
    /// Invalid parameters.
    #[error("invalid bus parameter {0}: {1}")]
    Parameter(&'static str, String),
    /// A non-finite input or step.
    #[error("invalid {0}: {1}")]
    Invalid(&'static str, f64),
    /// The step would take more substeps than allowed.
    #[error("a step of {h} s needs more than {max} substeps")]
    TooManySubsteps {
        /// Step (s).
        h: f64,
        /// Allowed substeps.
        max: u64,
    },
}

/// The bus model: parameters with the inverse inertia precomputed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bus {
    /// Parameters.
    pub params: BusParams,
    inv_inertia: Matrix3<f64>,
    /// Largest RK4 substep (s).
    pub h_max: f64,
    /// Most substeps in one [`Bus::step`].
    pub max_substeps: u64,
}

impl Bus {
    /// Checks the parameters (positive mass, symmetric positive definite inertia, finite).
    pub fn new(params: BusParams) -> Result<Self, BusError> {
        if !(params.mass.is_finite() && params.mass > 0.0) {
            return Err(BusError::Parameter(
                "mass",
                format!("{} must be finite and > 0", params.mass),
            ));
        }
        let i = params.inertia;
        if i.iter().any(|x| !x.is_finite()) || (i - i.transpose()).amax() > 1e-12 * i.amax() {
            return Err(BusError::Parameter(
                "inertia",
                "must be finite and symmetric".into(),
            ));
        }
        if i.cholesky().is_none() {
            return Err(BusError::Parameter(
                "inertia",
                "must be positive definite".into(),
            ));
        }
        if params.attach.iter().any(|x| !x.is_finite()) {
            return Err(BusError::Parameter("attach", "must be finite".into()));
        }
        let inv_inertia = i
            .try_inverse()
            .ok_or(BusError::Parameter("inertia", "singular".into()))?;
        Ok(Self {
            params,
            inv_inertia,
            h_max: 1e-3,
            max_substeps: 10_000_000,
        })
    }

    /// Angular acceleration (rad/s², B) at angular velocity `omega` under `load`.
    pub fn alpha(&self, omega: &Vector3<f64>, load: &BusLoad) -> Vector3<f64> {
        let p = &self.params;
        let tau_c = load.torque + p.attach.cross(&load.force);
        self.inv_inertia * (tau_c - omega.cross(&(p.inertia * omega)))
    }

    /// Acceleration of the attachment point (m/s², in B) under `load` at state `s`.
    pub fn attach_accel(&self, s: &BusState, load: &BusLoad) -> Vector3<f64> {
        let p = &self.params;
        let alpha = self.alpha(&s.omega, load);
        load.force / p.mass + alpha.cross(&p.attach) + s.omega.cross(&s.omega.cross(&p.attach))
    }

    /// Angular momentum about the centre of mass, in I (N·m·s).
    pub fn angular_momentum(&self, s: &BusState) -> Vector3<f64> {
        s.attitude * (self.params.inertia * s.omega)
    }

    /// Position (m, I) and velocity (m/s, I) of the attachment point.
    pub fn attach_motion(&self, s: &BusState) -> (Vector3<f64>, Vector3<f64>) {
        let r = s.attitude * self.params.attach;
        let v = s.attitude * s.omega.cross(&self.params.attach);
        (s.position + r, s.velocity + v)
    }

    /// Angular momentum about I's origin, in I (N·m·s).
    pub fn angular_momentum_about_origin(&self, s: &BusState) -> Vector3<f64> {
        s.position.cross(&(s.velocity * self.params.mass)) + self.angular_momentum(s)
    }

    /// Kinetic energy (J).
    pub fn kinetic_energy(&self, s: &BusState) -> f64 {
        0.5 * self.params.mass * s.velocity.norm_squared()
            + 0.5 * s.omega.dot(&(self.params.inertia * s.omega))
    }

    /// Every output at state `s` under `load` (the load enters only `alpha` and `accel`).
    pub fn outputs(&self, s: &BusState, load: &BusLoad) -> BusOutputs {
        let (attach_position, attach_velocity) = self.attach_motion(s);
        BusOutputs {
            omega: s.omega,
            alpha: self.alpha(&s.omega, load),
            accel: self.attach_accel(s, load),
            attitude: s.attitude,
            position: s.position,
            velocity: s.velocity,
            attach_position,
            attach_velocity,
            momentum: s.velocity * self.params.mass,
            angular_momentum: self.angular_momentum_about_origin(s),
            kinetic_energy: self.kinetic_energy(s),
        }
    }

    /// Advances `s` by `h` (s) under `load` held constant.
    pub fn step(&self, s: &mut BusState, load: &BusLoad, h: f64) -> Result<(), BusError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(BusError::Invalid("step size", h));
        }
        for v in load.force.iter().chain(load.torque.iter()) {
            if !v.is_finite() {
                return Err(BusError::Invalid("load", *v));
            }
        }
        let n = (h / self.h_max).ceil();
        if n > self.max_substeps as f64 {
            return Err(BusError::TooManySubsteps {
                h,
                max: self.max_substeps,
            });
        }
        let n = (n as u64).max(1);
        let dt = h / n as f64;
        let t0 = s.t;
        let mut x = *s;
        for k in 0..n {
            x = self.rk4(&x, load, dt);
            x.t = t0 + (k + 1) as f64 * dt;
        }
        x.t = t0 + h;
        *s = x;
        Ok(())
    }

    /// Time derivative of (position, velocity, quaternion, omega).
    fn deriv(
        &self,
        q: &Quaternion<f64>,
        v: &Vector3<f64>,
        w: &Vector3<f64>,
        load: &BusLoad,
    ) -> (Vector3<f64>, Vector3<f64>, Quaternion<f64>, Vector3<f64>) {
        let rot = UnitQuaternion::new_normalize(*q);
        let acc = rot * (load.force / self.params.mass);
        let qdot = q * Quaternion::from_parts(0.0, *w) * 0.5;
        (*v, acc, qdot, self.alpha(w, load))
    }

    fn rk4(&self, s: &BusState, load: &BusLoad, h: f64) -> BusState {
        let q0 = *s.attitude.quaternion();
        let (r0, v0, w0) = (s.position, s.velocity, s.omega);
        let k1 = self.deriv(&q0, &v0, &w0, load);
        let k2 = self.deriv(
            &(q0 + k1.2 * (h / 2.0)),
            &(v0 + k1.1 * (h / 2.0)),
            &(w0 + k1.3 * (h / 2.0)),
            load,
        );
        let k3 = self.deriv(
            &(q0 + k2.2 * (h / 2.0)),
            &(v0 + k2.1 * (h / 2.0)),
            &(w0 + k2.3 * (h / 2.0)),
            load,
        );
        let k4 = self.deriv(&(q0 + k3.2 * h), &(v0 + k3.1 * h), &(w0 + k3.3 * h), load);
        let c = h / 6.0;
        BusState {
            t: s.t + h,
            position: r0 + (k1.0 + k2.0 * 2.0 + k3.0 * 2.0 + k4.0) * c,
            velocity: v0 + (k1.1 + k2.1 * 2.0 + k3.1 * 2.0 + k4.1) * c,
            attitude: UnitQuaternion::new_normalize(
                q0 + (k1.2 + k2.2 * 2.0 + k3.2 * 2.0 + k4.2) * c,
            ),
            omega: w0 + (k1.3 + k2.3 * 2.0 + k3.3 * 2.0 + k4.3) * c,
        }
    }
}
