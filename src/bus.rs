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
//!
//! # A rigid load integrated with the bus (state-effector coupling)
//! A mechanism whose wrench on the bus depends at once on the bus's accelerations (its
//! inertia rides on the bus) can hand the bus its mass properties as a [`LoadInertia`]
//! (mass `m_L`, centre of mass `c_L` from the attachment point O, inertia `I_L` about O, all
//! in B, held over the step) and, as the [`BusLoad`], only the rest of its wrench: the wrench
//! at zero base acceleration (the "bias" wrench, which holds the load's velocity terms).
//! The bus then solves, at every RK4 stage, for α and `a_O` (O's inertial acceleration, B):
//!
//! `(M_bus,O + M_L,O) [α; a_O] = [τ; F] − b_bus(ω)`,
//!
//! with the spatial inertia about O of a body of mass m, centre of mass c (from O) and
//! inertia I_O about O, `M_O = [[I_O, m [c]×], [−m [c]×, m E]]` (so
//! `M_O [α; a] = [I_O α + m c × a; m (a + α × c)]`, the Newton–Euler equations about O
//! without the velocity terms); for the bus `c = r = −attach`,
//! `I_O = I_c + m (|r|² E − r rᵀ)` and the velocity terms
//! `b_bus = [r × m (ω × (ω × r)) + ω × I_c ω; m ω × (ω × r)]` (the first is `ω × I_O ω`).
//! The centre of mass then accelerates at `a_c = a_O − α × attach − ω × (ω × attach)` (B),
//! `R a_c` in I. The 6×6 matrix is symmetric positive definite for any physical load; it is
//! factored once per step (Cholesky). A zero load (`m_L = 0`, `c_L = 0`, `I_L = 0`) takes the
//! plain equations above, bit for bit.

use nalgebra::{Cholesky, Matrix3, Matrix6, Quaternion, U6, UnitQuaternion, Vector3, Vector6};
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

/// The mass properties of a rigid load mounted on the bus (a mechanism's rigid-body inertia),
/// held over a step, in B: see the module docs. All zero (the default) is no load.
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct LoadInertia {
    /// Mass `m_L` (kg), ≥ 0.
    pub mass: f64,
    /// Centre of mass `c_L` relative to the attachment point, in B (m).
    pub com: Vector3<f64>,
    /// Inertia tensor `I_L` about the attachment point, in B (kg·m²), symmetric.
    pub inertia: Matrix3<f64>,
}

impl LoadInertia {
    /// Whether every value is zero (no load: the bus's plain equations).
    pub fn is_zero(&self) -> bool {
        self.mass == 0.0
            && self.com.iter().all(|x| *x == 0.0)
            && self.inertia.iter().all(|x| *x == 0.0)
    }

    /// The spatial inertia about the attachment point, `[[I_L, m [c]×], [−m [c]×, m E]]`.
    pub fn spatial_inertia(&self) -> Matrix6<f64> {
        spatial_inertia(self.mass, &self.com, &self.inertia)
    }
}

/// `[[i_o, m [c]×], [−m [c]×, m E]]`: the spatial inertia about O of a body of mass `m`,
/// centre of mass `c` (from O) and inertia `i_o` about O (angular rows first).
fn spatial_inertia(m: f64, c: &Vector3<f64>, i_o: &Matrix3<f64>) -> Matrix6<f64> {
    let mc = (c * m).cross_matrix();
    let mut x = Matrix6::zeros();
    x.fixed_view_mut::<3, 3>(0, 0).copy_from(i_o);
    x.fixed_view_mut::<3, 3>(0, 3).copy_from(&mc);
    x.fixed_view_mut::<3, 3>(3, 0).copy_from(&(-mc));
    x.fixed_view_mut::<3, 3>(3, 3)
        .copy_from(&Matrix3::from_diagonal_element(m));
    x
}

/// The bus's equations of motion for a step under a [`LoadInertia`]: the plain ones for a
/// zero load, else the combined spatial inertia about O, factored.
#[derive(Clone, Debug)]
// One per step, on the stack: boxing the factor would allocate in every step.
#[allow(clippy::large_enum_variant)]
enum Dynamics {
    Plain,
    Combined(Cholesky<f64, U6>),
}

/// Largest ratio of the combined spatial inertia's diagonal to its smallest Cholesky pivot
/// squared: past it the matrix is numerically singular (a condition number of ~1e12 loses
/// all but 4 digits of α and a_O), and the load is refused like a non-positive-definite one.
const MAX_PIVOT_RATIO: f64 = 1e12;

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
    /// Invalid load mass properties ([`LoadInertia`]).
    #[error("invalid load mass properties: {0}")]
    LoadInertia(String),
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

    /// The equations of motion under `rigid`: checked (finite, `m_L ≥ 0`, `I_L` symmetric,
    /// the combined spatial inertia about O positive definite) and factored.
    fn dynamics(&self, rigid: &LoadInertia) -> Result<Dynamics, BusError> {
        if rigid.is_zero() {
            return Ok(Dynamics::Plain);
        }
        let bad = |m: String| Err(BusError::LoadInertia(m));
        let mut all = std::iter::once(&rigid.mass)
            .chain(rigid.com.iter())
            .chain(rigid.inertia.iter());
        if all.any(|x| !x.is_finite()) {
            return bad("mass, centre of mass and inertia must be finite".into());
        }
        if rigid.mass < 0.0 {
            return bad(format!("mass {} kg must be >= 0", rigid.mass));
        }
        let i = rigid.inertia;
        if (i - i.transpose()).amax() > 1e-12 * i.amax() {
            return bad("the inertia tensor must be symmetric".into());
        }
        let p = &self.params;
        let r = -p.attach;
        let i_o = p.inertia + (Matrix3::identity() * r.norm_squared() - r * r.transpose()) * p.mass;
        let m = spatial_inertia(p.mass, &r, &i_o) + rigid.spatial_inertia();
        let not_pd = || {
            BusError::LoadInertia(format!(
                "the spatial inertia of bus + load about the attachment point is not \
                 positive definite (load mass {} kg, centre of mass [{}, {}, {}] m, inertia \
                 I_xx, I_yy, I_zz, I_xy, I_yz, I_zx = [{}, {}, {}, {}, {}, {}] kg.m2)",
                rigid.mass,
                rigid.com.x,
                rigid.com.y,
                rigid.com.z,
                i.m11,
                i.m22,
                i.m33,
                i.m12,
                i.m23,
                i.m31
            ))
        };
        if m.iter().any(|x| !x.is_finite()) {
            return bad("the spatial inertia of bus + load overflows".into());
        }
        let chol = m.cholesky().ok_or_else(not_pd)?;
        let pivots = chol.l_dirty().diagonal();
        let pivot = pivots.iter().fold(f64::INFINITY, |a, &b| a.min(b));
        let diag = m.diagonal().amax();
        // A factor that succeeded has positive pivots; refuse non-finite or tiny ones.
        if pivots.iter().any(|x| !x.is_finite()) || pivot * pivot * MAX_PIVOT_RATIO <= diag {
            return Err(not_pd());
        }
        Ok(Dynamics::Combined(chol))
    }

    /// `(α, a_c)`: angular acceleration and the centre of mass's acceleration, in B, at
    /// angular velocity `w` under `load` and `dynamics`.
    fn accelerations(
        &self,
        w: &Vector3<f64>,
        load: &BusLoad,
        dynamics: &Dynamics,
    ) -> (Vector3<f64>, Vector3<f64>) {
        match dynamics {
            Dynamics::Plain => (self.alpha(w, load), load.force / self.params.mass),
            Dynamics::Combined(chol) => self.combined_accelerations(w, load, chol),
        }
    }

    /// `(α, a_c)` from the combined equations about O (module docs), `chol` the factor of
    /// bus + load's spatial inertia about O.
    #[inline(always)]
    fn combined_accelerations(
        &self,
        w: &Vector3<f64>,
        load: &BusLoad,
        chol: &Cholesky<f64, U6>,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let p = &self.params;
        let r = -p.attach;
        let wwr = w.cross(&w.cross(&r));
        let b_rot = r.cross(&(wwr * p.mass)) + w.cross(&(p.inertia * w));
        let b_lin = wwr * p.mass;
        let t = load.torque - b_rot;
        let f = load.force - b_lin;
        let x = chol.solve(&Vector6::new(t.x, t.y, t.z, f.x, f.y, f.z));
        let alpha = Vector3::new(x[0], x[1], x[2]);
        let a_o = Vector3::new(x[3], x[4], x[5]);
        (alpha, a_o + alpha.cross(&r) + wwr)
    }

    /// Angular acceleration α (rad/s², B) and the attachment point's acceleration `a_O`
    /// (m/s², B) at angular velocity `omega` under `load` with the rigid load `rigid`
    /// integrated with the bus (module docs). With a zero `rigid` these are
    /// [`Bus::alpha`] and [`Bus::attach_accel`] bit for bit.
    pub fn accelerations_with(
        &self,
        omega: &Vector3<f64>,
        load: &BusLoad,
        rigid: &LoadInertia,
    ) -> Result<(Vector3<f64>, Vector3<f64>), BusError> {
        let d = self.dynamics(rigid)?;
        Ok(self.motion_of_o(omega, load, &d))
    }

    /// `(α, a_O)` at angular velocity `omega` (B).
    fn motion_of_o(
        &self,
        omega: &Vector3<f64>,
        load: &BusLoad,
        d: &Dynamics,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let attach = self.params.attach;
        match d {
            Dynamics::Plain => {
                let s = BusState {
                    omega: *omega,
                    ..BusState::default()
                };
                (self.alpha(omega, load), self.attach_accel(&s, load))
            }
            Dynamics::Combined(_) => {
                let (alpha, a_c) = self.accelerations(omega, load, d);
                (
                    alpha,
                    a_c + alpha.cross(&attach) + omega.cross(&omega.cross(&attach)),
                )
            }
        }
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

    /// Every output at state `s` under `load` with the rigid load `rigid` integrated with the
    /// bus: `alpha` and `accel` from the combined equations (module docs), the rest the bus's
    /// own. With a zero `rigid` it is [`Bus::outputs`].
    pub fn outputs_with(
        &self,
        s: &BusState,
        load: &BusLoad,
        rigid: &LoadInertia,
    ) -> Result<BusOutputs, BusError> {
        let d = self.dynamics(rigid)?;
        let mut o = self.outputs(s, load);
        if let Dynamics::Combined(_) = d {
            (o.alpha, o.accel) = self.motion_of_o(&s.omega, load, &d);
        }
        Ok(o)
    }

    /// Advances `s` by `h` (s) under `load` held constant.
    pub fn step(&self, s: &mut BusState, load: &BusLoad, h: f64) -> Result<(), BusError> {
        self.step_with(s, load, &LoadInertia::default(), h)
    }

    /// Advances `s` by `h` (s) under `load` and with the rigid load `rigid` integrated with
    /// the bus, both held constant (module docs). On error `s` is unchanged.
    pub fn step_with(
        &self,
        s: &mut BusState,
        load: &BusLoad,
        rigid: &LoadInertia,
        h: f64,
    ) -> Result<(), BusError> {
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
        let d = self.dynamics(rigid)?;
        let n = (n as u64).max(1);
        let dt = h / n as f64;
        // One loop per kind of equations, each with its own (inlined) right-hand side.
        let x = match &d {
            Dynamics::Plain => Self::substeps(s, n, dt, h, |w| {
                self.accelerations(w, load, &Dynamics::Plain)
            }),
            Dynamics::Combined(chol) => {
                Self::substeps(s, n, dt, h, |w| self.combined_accelerations(w, load, chol))
            }
        };
        *s = x;
        Ok(())
    }

    /// `n` RK4 substeps of `dt` from `s`, ending at `s.t + h`, with `(α, a_c)` from `acc`.
    fn substeps(
        s: &BusState,
        n: u64,
        dt: f64,
        h: f64,
        acc: impl Fn(&Vector3<f64>) -> (Vector3<f64>, Vector3<f64>),
    ) -> BusState {
        let t0 = s.t;
        let mut x = *s;
        for k in 0..n {
            x = Self::rk4(&x, &acc, dt);
            x.t = t0 + (k + 1) as f64 * dt;
        }
        x.t = t0 + h;
        x
    }

    /// Time derivative of (position, velocity, quaternion, omega).
    #[inline(always)]
    fn deriv(
        q: &Quaternion<f64>,
        v: &Vector3<f64>,
        w: &Vector3<f64>,
        acc: &impl Fn(&Vector3<f64>) -> (Vector3<f64>, Vector3<f64>),
    ) -> (Vector3<f64>, Vector3<f64>, Quaternion<f64>, Vector3<f64>) {
        let rot = UnitQuaternion::new_normalize(*q);
        // Plain: (I⁻¹ (τ_c − ω × I ω), F / m), the arithmetic of the bus without a load.
        let (alpha, a_c) = acc(w);
        let acc = rot * a_c;
        let qdot = q * Quaternion::from_parts(0.0, *w) * 0.5;
        (*v, acc, qdot, alpha)
    }

    fn rk4(
        s: &BusState,
        acc: &impl Fn(&Vector3<f64>) -> (Vector3<f64>, Vector3<f64>),
        h: f64,
    ) -> BusState {
        let q0 = *s.attitude.quaternion();
        let (r0, v0, w0) = (s.position, s.velocity, s.omega);
        let k1 = Self::deriv(&q0, &v0, &w0, acc);
        let k2 = Self::deriv(
            &(q0 + k1.2 * (h / 2.0)),
            &(v0 + k1.1 * (h / 2.0)),
            &(w0 + k1.3 * (h / 2.0)),
            acc,
        );
        let k3 = Self::deriv(
            &(q0 + k2.2 * (h / 2.0)),
            &(v0 + k2.1 * (h / 2.0)),
            &(w0 + k2.3 * (h / 2.0)),
            acc,
        );
        let k4 = Self::deriv(&(q0 + k3.2 * h), &(v0 + k3.1 * h), &(w0 + k3.3 * h), acc);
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
