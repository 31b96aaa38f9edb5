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

    /// The motion `dt` (s) later with the angular velocity carried by the angular acceleration,
    /// `ω + α dt`, and both accelerations held.
    pub fn carried(&self, dt: f64) -> Self {
        Self {
            omega: self.omega + self.alpha * dt,
            ..*self
        }
    }
}

/// Mass properties and momenta of the mechanism (every body but the base), in B about its origin,
/// relative to B.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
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
    /// Rate of the relative linear momentum, `Σ m a_c` (N).
    pub momentum_rate: Vector3<f64>,
    /// Rate of the relative angular momentum about B's origin,
    /// `Σ c × m a_c + I_c α_r + ω_r × I_c ω_r` (N·m).
    pub angular_momentum_rate: Vector3<f64>,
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
///
/// The symmetric tensors are accumulated by parts and assembled once: the inertia as
/// `(Σ m|c|²) E − Σ m c cᵀ + Σ I_c`, its rate as `(Σ 2m c·v) E + H + Hᵀ` with
/// `H = Σ ([ω]× I_c − m v cᵀ)` (since `I_c` is symmetric, `−I_c [ω]× = ([ω]× I_c)ᵀ`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CouplingSums {
    mass: f64,
    first: Vector3<f64>,
    first_rate: Vector3<f64>,
    second: f64,
    outer: Matrix3<f64>,
    central: Matrix3<f64>,
    second_rate: f64,
    rate_half: Matrix3<f64>,
    angular_momentum: Vector3<f64>,
    momentum_rate: Vector3<f64>,
    angular_momentum_rate: Vector3<f64>,
    /// Σ of the wrenches `[n; f]` the bodies need (about B's origin).
    moment: Vector3<f64>,
    force: Vector3<f64>,
}

impl Default for CouplingSums {
    fn default() -> Self {
        Self {
            mass: 0.0,
            first: Vector3::zeros(),
            first_rate: Vector3::zeros(),
            second: 0.0,
            outer: Matrix3::zeros(),
            central: Matrix3::zeros(),
            second_rate: 0.0,
            rate_half: Matrix3::zeros(),
            angular_momentum: Vector3::zeros(),
            momentum_rate: Vector3::zeros(),
            angular_momentum_rate: Vector3::zeros(),
            moment: Vector3::zeros(),
            force: Vector3::zeros(),
        }
    }
}

impl CouplingSums {
    /// Adds one body of the mechanism (not the base): its spatial inertia in B and its motion
    /// relative to B.
    pub fn add(&mut self, model: &Model, si: &SpatialInertia, m: &BodyMotion, base: &BaseMotion) {
        let mass = si.mass;
        let ic = &si.inertia_c;
        let c = si.com.coords;
        let v = m.com_velocity;
        let w = m.twist.angular();
        let (mc, mv) = (c * mass, v * mass);
        let icw = ic * w;
        self.mass += mass;
        self.first += mc;
        self.first_rate += mv;
        self.second += mc.dot(&c);
        self.outer += mc * c.transpose();
        self.central += ic;
        self.second_rate += 2.0 * mc.dot(&v);
        let wx_ic = Matrix3::from_columns(&[
            w.cross(&ic.column(0)),
            w.cross(&ic.column(1)),
            w.cross(&ic.column(2)),
        ]);
        self.rate_half += wx_ic - mv * c.transpose();
        self.angular_momentum += c.cross(&mv) + icw;
        let ma = m.com_acceleration * mass;
        let alpha = m.twist_derivative.angular();
        let (ic_alpha, gyro) = (ic * alpha, w.cross(&icw));
        self.momentum_rate += ma;
        self.angular_momentum_rate += c.cross(&ma) + ic_alpha + gyro;
        let (n, f) = if base.is_zero() {
            // `moving_wrench` with the base terms (all exactly zero) left out.
            let f = (m.com_acceleration - model.gravity) * mass;
            (c.cross(&f) + ic_alpha + gyro, f)
        } else {
            let wr = moving_wrench(model, si, m, base);
            (wr.moment(), wr.force())
        };
        self.moment += n;
        self.force += f;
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
            inertia: Matrix3::identity() * self.second - self.outer + self.central,
            com_rate,
            inertia_rate: Matrix3::identity() * self.second_rate
                + self.rate_half
                + self.rate_half.transpose(),
            momentum: self.first_rate,
            angular_momentum: self.angular_momentum,
            momentum_rate: self.momentum_rate,
            angular_momentum_rate: self.angular_momentum_rate,
        }
    }

    /// The wrench `[torque about B's origin; force]` the bodies added exert on the base.
    pub fn base_wrench(&self) -> Wrench {
        Wrench::new(-self.moment, -self.force)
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

/// The means over one communication step of the interface wrenches and of the mass
/// properties (SPEC §4's step means): what the mechanism delivered to the base over the step,
/// divided by its length, end-stop impulses included; in B, about its origin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepMean {
    /// Mean force on the base (N): the mean of `base.force`.
    pub force: Vector3<f64>,
    /// Mean torque about B's origin (N·m): the mean of `base.torque`.
    pub torque: Vector3<f64>,
    /// Mean bias force (N): the mean of `base.biasForce`.
    pub bias_force: Vector3<f64>,
    /// Mean bias torque (N·m): the mean of `base.biasTorque`.
    pub bias_torque: Vector3<f64>,
    /// Mean centre of mass (m).
    pub com: Vector3<f64>,
    /// Mean inertia tensor about B's origin (kg·m²).
    pub inertia: Matrix3<f64>,
}

impl StepMean {
    /// The "means" over an empty step: the instantaneous values at one state, with the
    /// instantaneous wrench `wrench` and bias wrench `bias` (`[torque; force]`).
    pub fn instantaneous(mp: &MassProperties, wrench: &Wrench, bias: &Wrench) -> Self {
        Self {
            force: wrench.force(),
            torque: wrench.moment(),
            bias_force: bias.force(),
            bias_torque: bias.moment(),
            com: mp.com,
            inertia: mp.inertia,
        }
    }
}

/// `∫₀ʰ f dt` from the values and rates of `f` at both ends (the two-point Hermite rule,
/// exact for cubics; error `h⁵ f⁗ / 720`).
fn hermite<T>(h: f64, fa: T, fb: T, da: T, db: T) -> T
where
    T: Copy
        + std::ops::Add<Output = T>
        + std::ops::Sub<Output = T>
        + std::ops::Mul<f64, Output = T>,
{
    (fa + fb) * (0.5 * h) + (da - db) * (h * h / 12.0)
}

/// The step means ([`StepMean`]) over a step of length `h` (s) from the state `a` to the state
/// `b` (the mass properties and momenta relative to B at the step's ends, [`MassProperties`],
/// with the rates of the momenta), on a base whose angular velocity is
/// `ω(τ) = base.omega + base.alpha τ` and whose accelerations `base.alpha`, `base.accel` are
/// held over the step, under gravity `g` (in B).
///
/// From the momentum balance of the mechanism rather than a quadrature of the wrench: with
/// `L = I_O ω + h` (the angular momentum about B's origin but for the part `m c × v_O`, which
/// cancels) the bias wrench is `[−(L̇ − I_O α + ω × L) + m c × g; −(ṗ + 2 ω × p + ω × (ω × m c)) + m g]`
/// ([`CouplingSums`]; `p = m ċ`), so its integral over the step is
///
/// - torque: `−[ΔL − (∫I_O) α + ∫ω × L] + (∫m c) × g`,
/// - force: `−[Δp + 2 Δ(ω × m c) − 2 α × ∫m c + ∫ω × (ω × m c)] + m g h`,
///
/// and the full wrench's subtracts the rigid-body part `[(∫I_O) α + (∫m c) × a_O; m a_O h + α × ∫m c]`.
/// The differences `Δ` are exact, so any impulse inside the step (an end stop: a jump of the
/// relative momenta `p`, `h`) is in the means in full; the integrals of the smooth terms
/// (`∫m c`, `∫I_O`, `∫ω × L`, `∫ω × (ω × m c)`) are the two-point Hermite rule on the values and
/// rates at the ends, fourth order (exact for cubics). They vanish on a fixed base without
/// gravity, where the means are exactly `−Δ[h; p] / h`.
pub fn step_mean(
    a: &MassProperties,
    b: &MassProperties,
    h: f64,
    base: &BaseMotion,
    g: &Vector3<f64>,
) -> StepMean {
    let m = b.mass;
    let (w0, al, acc) = (base.omega, base.alpha, base.accel);
    let w1 = w0 + al * h;
    let (mc_a, mc_b) = (a.com * m, b.com * m);
    // ∫ m c dt (its rate is the relative momentum p) and ∫ I_O dt.
    let mc_int = hermite(h, mc_a, mc_b, a.momentum, b.momentum);
    let i_int = hermite(h, a.inertia, b.inertia, a.inertia_rate, b.inertia_rate);
    // L = I_O ω + h, f = ω × L, ḟ = α × L + ω × (İ_O ω + I_O α + ḣ).
    let ang = |s: &MassProperties, w: &Vector3<f64>| {
        let l = s.inertia * w + s.angular_momentum;
        let l_rate = s.inertia_rate * w + s.inertia * al + s.angular_momentum_rate;
        (l, w.cross(&l), al.cross(&l) + w.cross(&l_rate))
    };
    let (l_a, f_a, fd_a) = ang(a, &w0);
    let (l_b, f_b, fd_b) = ang(b, &w1);
    // u = ω × (ω × m c), u̇ = α × (ω × m c) + ω × (α × m c) + ω × (ω × p).
    let lin = |mc: &Vector3<f64>, p: &Vector3<f64>, w: &Vector3<f64>| {
        let wmc = w.cross(mc);
        (
            w.cross(&wmc),
            al.cross(&wmc) + w.cross(&al.cross(mc)) + w.cross(&w.cross(p)),
        )
    };
    let (u_a, ud_a) = lin(&mc_a, &a.momentum, &w0);
    let (u_b, ud_b) = lin(&mc_b, &b.momentum, &w1);
    let bias_torque_int =
        -((l_b - l_a) - i_int * al + hermite(h, f_a, f_b, fd_a, fd_b)) + mc_int.cross(g);
    let bias_force_int = -((b.momentum - a.momentum) + (w1.cross(&mc_b) - w0.cross(&mc_a)) * 2.0
        - al.cross(&mc_int) * 2.0
        + hermite(h, u_a, u_b, ud_a, ud_b))
        + g * (m * h);
    let (bias_force, bias_torque) = (bias_force_int / h, bias_torque_int / h);
    let mc_mean = mc_int / h;
    let i_mean = i_int / h;
    StepMean {
        force: bias_force - (acc * m + al.cross(&mc_mean)),
        torque: bias_torque - (i_mean * al + mc_mean.cross(&acc)),
        bias_force,
        bias_torque,
        com: if m > 0.0 {
            mc_mean / m
        } else {
            Vector3::zeros()
        },
        inertia: i_mean,
    }
}
