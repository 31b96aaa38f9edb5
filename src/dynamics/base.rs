//! The mechanism seen from its base: interface wrench, mass properties and momenta, and the
//! inertial loads of a moving base (SPEC §4).
//!
//! The **base** is the model's fixed body; the **mechanism** is every other body. The **base
//! frame** B has the world axes and its origin at the base's reference point, the world origin
//! of our models; when the base moves, B moves with it. Every quantity here is expressed in B,
//! about B's origin, in SI units. The base's motion relative to an inertial frame is
//! [`BaseMotion`]: angular velocity `ω_B`, angular acceleration `α_B`, and the linear
//! acceleration `a_O` of B's origin, all expressed in B. Gravity `g` is taken as expressed in B.
//!
//! For body b with relative (to B) angular velocity `ω_r`, angular acceleration `α_r`, centre of
//! mass `c`, its velocity `v_c` and acceleration `a_c` relative to B:
//!
//! - `Ω = ω_B + ω_r`, `Ω̇ = α_B + α_r + ω_B × ω_r`,
//! - `a_abs = a_O + α_B × c + ω_B × (ω_B × c) + 2 ω_B × v_c + a_c`,
//! - the wrench the body needs, about O: `f = m (a_abs − g)`, `n = c × f + I_c Ω̇ + Ω × I_c Ω`.
//!
//! The drive torque is `T = Σ J_bᵀ [n; f]` (virtual work with the relative Jacobians), and the
//! wrench the mechanism exerts on the base is `−Σ_{b ≠ base} [n; f]`, which includes the
//! reaction of a drive on a joint that touches the base. With a zero base motion every function
//! here takes the fixed-base path, so its results are those of the fixed-base model bit for bit.

use crate::graph::BodyId;
use crate::kinematics::{BodyMotion, body_motion};
use crate::model::{Data, Model};
use crate::screw::{SpatialInertia, Wrench};
use nalgebra::{Matrix3, Vector3};

/// Motion of the base frame B relative to an inertial frame, expressed in B.
#[derive(Clone, Copy, Debug, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct BaseMotion {
    /// Angular velocity of B (rad/s).
    pub omega: Vector3<f64>,
    /// Angular acceleration of B (rad/s²).
    pub alpha: Vector3<f64>,
    /// Linear acceleration of B's origin (m/s²).
    pub accel: Vector3<f64>,
}

impl BaseMotion {
    /// Whether this is a fixed base (all components exactly zero).
    pub fn is_zero(&self) -> bool {
        self.omega == Vector3::zeros()
            && self.alpha == Vector3::zeros()
            && self.accel == Vector3::zeros()
    }
}

/// Mass properties and momenta of the mechanism (every body but the base), in B about its origin,
/// relative to B.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MassProperties {
    /// Mass (kg).
    pub mass: f64,
    /// Centre of mass (m).
    pub com: Vector3<f64>,
    /// Inertia tensor about B's origin (kg·m²): `Σ m(|r|²E − r rᵀ) + R I_c Rᵀ`.
    pub inertia: Matrix3<f64>,
    /// Rate of the centre of mass (m/s).
    pub com_rate: Vector3<f64>,
    /// Rate of the inertia tensor (kg·m²/s).
    pub inertia_rate: Matrix3<f64>,
    /// Linear momentum relative to B (kg·m/s).
    pub momentum: Vector3<f64>,
    /// Angular momentum about B's origin relative to B (N·m·s).
    pub angular_momentum: Vector3<f64>,
}

impl MassProperties {
    /// The inertia tensor as SPEC §4's six numbers `[I_xx, I_yy, I_zz, I_xy, I_yz, I_zx]`
    /// (tensor elements: products of inertia carry the minus sign).
    pub fn inertia6(m: &Matrix3<f64>) -> [f64; 6] {
        [
            m[(0, 0)],
            m[(1, 1)],
            m[(2, 2)],
            m[(0, 1)],
            m[(1, 2)],
            m[(2, 0)],
        ]
    }
}

fn mechanism_bodies(model: &Model) -> impl Iterator<Item = BodyId> + '_ {
    (0..model.nbodies() as u32)
        .map(BodyId)
        .filter(move |&b| b != model.fixed)
}

/// The mass properties, momenta and the load on the base, summed body by body: what
/// [`mass_properties`] and [`base_wrench`] return, for a caller that visits every body anyway
/// (the FMU's evaluation of the body outputs) and so computes each [`BodyMotion`] once.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CouplingSums {
    mass: f64,
    first: Vector3<f64>,
    first_rate: Vector3<f64>,
    inertia: Matrix3<f64>,
    inertia_rate: Matrix3<f64>,
    angular_momentum: Vector3<f64>,
    /// Σ of the wrenches the bodies need (about B's origin).
    load: Wrench,
}

impl Default for CouplingSums {
    fn default() -> Self {
        Self {
            mass: 0.0,
            first: Vector3::zeros(),
            first_rate: Vector3::zeros(),
            inertia: Matrix3::zeros(),
            inertia_rate: Matrix3::zeros(),
            angular_momentum: Vector3::zeros(),
            load: Wrench::zero(),
        }
    }
}

impl CouplingSums {
    /// Adds one body of the mechanism (not the base): its spatial inertia in B and its motion
    /// relative to B.
    pub fn add(&mut self, model: &Model, si: &SpatialInertia, m: &BodyMotion, base: &BaseMotion) {
        let mass = si.mass;
        let c = si.com.coords;
        let v = m.com_velocity;
        let w = m.twist.angular();
        self.mass += mass;
        self.first += c * mass;
        self.first_rate += v * mass;
        self.inertia +=
            (Matrix3::identity() * c.norm_squared() - c * c.transpose()) * mass + si.inertia_c;
        let wx = crate::screw::skew(&w);
        self.inertia_rate +=
            (Matrix3::identity() * (2.0 * c.dot(&v)) - v * c.transpose() - c * v.transpose())
                * mass
                + wx * si.inertia_c
                - si.inertia_c * wx;
        self.angular_momentum += c.cross(&(v * mass)) + si.inertia_c * w;
        self.load += if base.is_zero() {
            // The fixed-base Newton–Euler wrench, as `dynamics::body_wrench` computes it.
            si.newton_euler(&m.twist, &m.twist_derivative) - si.gravity_wrench(&model.gravity)
        } else {
            moving_wrench(model, si, m, base)
        };
    }

    /// The mass properties and momenta of the bodies added.
    pub fn mass_properties(&self) -> MassProperties {
        let (com, com_rate) = if self.mass > 0.0 {
            (self.first / self.mass, self.first_rate / self.mass)
        } else {
            (Vector3::zeros(), Vector3::zeros())
        };
        MassProperties {
            mass: self.mass,
            com,
            inertia: self.inertia,
            com_rate,
            inertia_rate: self.inertia_rate,
            momentum: self.first_rate,
            angular_momentum: self.angular_momentum,
        }
    }

    /// The wrench `[torque about B's origin; force]` the bodies added exert on the base.
    pub fn base_wrench(&self) -> Wrench {
        -self.load
    }
}

/// [`CouplingSums`] over every body of the mechanism at `(q̇, q̈)` on a base moving with `base`.
pub fn coupling_sums(
    model: &Model,
    data: &Data,
    qd: f64,
    qdd: f64,
    base: &BaseMotion,
) -> CouplingSums {
    let mut sums = CouplingSums::default();
    for b in mechanism_bodies(model) {
        sums.add(
            model,
            &data.inertias[b.index()],
            &body_motion(data, b, qd, qdd),
            base,
        );
    }
    sums
}

/// Mass properties and momenta of the mechanism at drive rate `qd` (rad/s).
pub fn mass_properties(model: &Model, data: &Data, qd: f64) -> MassProperties {
    coupling_sums(model, data, qd, 0.0, &BaseMotion::default()).mass_properties()
}

/// The wrench `[n; f]` about B's origin that body `b` needs for its motion, gravity subtracted,
/// on a moving base (see the module docs).
pub fn body_wrench_moving(
    model: &Model,
    data: &Data,
    b: BodyId,
    qd: f64,
    qdd: f64,
    base: &BaseMotion,
) -> Wrench {
    moving_wrench(
        model,
        &data.inertias[b.index()],
        &body_motion(data, b, qd, qdd),
        base,
    )
}

fn moving_wrench(model: &Model, si: &SpatialInertia, m: &BodyMotion, base: &BaseMotion) -> Wrench {
    let c = si.com.coords;
    let w_r = m.twist.angular();
    let a_r = m.twist_derivative.angular();
    let (v_c, a_c) = (m.com_velocity, m.com_acceleration);
    let (wb, ab) = (base.omega, base.alpha);
    let omega = wb + w_r;
    let omega_dot = ab + a_r + wb.cross(&w_r);
    let a_abs = base.accel + ab.cross(&c) + wb.cross(&wb.cross(&c)) + wb.cross(&v_c) * 2.0 + a_c;
    let f = (a_abs - model.gravity) * si.mass;
    let n = c.cross(&f) + si.inertia_c * omega_dot + omega.cross(&(si.inertia_c * omega));
    Wrench::new(n, f)
}

/// The drive torque (N·m) for `(q̇, q̈)` on a base moving with `base`. Equals
/// [`super::inverse_dynamics`] exactly when `base` is zero.
pub fn inverse_dynamics_moving(
    model: &Model,
    data: &Data,
    qd: f64,
    qdd: f64,
    base: &BaseMotion,
) -> f64 {
    if base.is_zero() {
        return super::inverse_dynamics(model, data, qd, qdd);
    }
    (0..model.nbodies() as u32)
        .map(BodyId)
        .map(|b| {
            data.jacobians[b.index()].power(&body_wrench_moving(model, data, b, qd, qdd, base))
        })
        .sum()
}

/// The wrench `[torque about B's origin; force]` the mechanism exerts on the base, through every
/// joint that touches it (a drive on such a joint included).
pub fn base_wrench(model: &Model, data: &Data, qd: f64, qdd: f64, base: &BaseMotion) -> Wrench {
    coupling_sums(model, data, qd, qdd, base).base_wrench()
}
