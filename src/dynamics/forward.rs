//! Forward dynamics: a torque comes in, the mechanism moves.
//!
//! The 1-DOF equation of motion `m(q) q̈ + c(q) q̇² + g(q) = T` ([`super::eom_terms`]) is
//! integrated by Dormand–Prince 5(4) ([`super::integrate`]), with
//! `T = torque_in + T_drive(q, q̇)` (and, on a moving base, its inertial loads) where the drive model adds viscous damping, Coulomb friction
//! and a preloaded torsion spring ([`DriveModel`]). End stops at both ends of the travel are
//! located inside the step on the dense output and either latch (full deployment) or rebound
//! with a coefficient of restitution ([`EndStops`]).
//!
//! The whole integrator state is [`ForwardState`] (plain data, serializable): the accepted step
//! that contains the current time, the proposed next step size, and the latch and stick flags.
//! Internal steps are chosen by the error controller alone, independent of the host's
//! communication points: while `torque_in` is unchanged, a communication point is read off the
//! dense output and the integration runs on, so the motion does not depend on how the host
//! divides time. A changed input restarts the integrator at the current time.

use super::base::{BaseMotion, inverse_dynamics_moving};
use super::eom_terms;
use super::integrate::{Point, Segment, Tolerances, dopri5_step, initial_step, next_step};
use crate::kinematics::{Evaluator, KinematicsError};
use crate::model::{Data, Model};
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// Torques added at the drive joint by its actuator and bearing, as functions of `(q, q̇)`.
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct DriveModel {
    /// Viscous damping coefficient (N·m·s/rad): torque `−d q̇`.
    pub damping: f64,
    /// Coulomb friction torque (N·m): `−F sign(q̇)` while moving; sticks when the other torques
    /// at rest are within `±F`.
    pub coulomb: f64,
    /// Torsion spring stiffness (N·m/rad).
    pub spring_stiffness: f64,
    /// Spring torque (N·m) at `spring_reference`: the preload.
    pub spring_preload: f64,
    /// Angle (rad) at which the spring torque equals its preload.
    pub spring_reference: f64,
}

impl DriveModel {
    /// Spring torque (N·m): `preload − k (q − q_ref)`.
    pub fn spring_torque(&self, q: f64) -> f64 {
        self.spring_preload - self.spring_stiffness * (q - self.spring_reference)
    }

    /// Potential energy of the spring (J), zero at the reference angle:
    /// `−preload (q − q_ref) + ½ k (q − q_ref)²`.
    pub fn spring_energy(&self, q: f64) -> f64 {
        let x = q - self.spring_reference;
        -self.spring_preload * x + 0.5 * self.spring_stiffness * x * x
    }

    /// The drive model's torque (N·m) at `(q, q̇)` with friction acting against `friction_sign`
    /// (the sign of the motion: +1, −1, or 0 for none).
    pub fn torque(&self, q: f64, qd: f64, friction_sign: f64) -> f64 {
        self.spring_torque(q) - self.damping * qd - self.coulomb * friction_sign
    }
}

/// What an end stop does when the drive reaches it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum StopMode {
    /// The mechanism stays at the stop (a deployment latch).
    Latch,
    /// The rate reverses, scaled by the coefficient of restitution `e ∈ [0, 1]`.
    Rebound(f64),
}

/// The travel limits of the drive.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct EndStops {
    /// Folded limit (rad): always a rebound with the restitution of `deployed` (or 0.5 if it
    /// latches), since a folded latch is not a thing.
    pub folded: f64,
    /// Full-deployment limit (rad).
    pub deployed: f64,
    /// What happens at the deployment limit.
    pub mode: StopMode,
}

/// The forward-dynamics settings of one simulation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ForwardConfig {
    /// Actuator and bearing torques.
    pub drive: DriveModel,
    /// Travel limits.
    pub stops: EndStops,
    /// Integrator tolerances.
    pub tol: Tolerances,
    /// Most internal steps one [`advance`] may take (bounds the work of a call).
    pub max_steps: u32,
    /// The coordinate the integrator advances.
    pub coordinate: Coordinate,
}

/// The coordinate the integrator advances (the "independent coordinate" of the 1-DOF motion).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Coordinate {
    /// The drive angle `q` itself.
    Angle,
    /// `σ = √(q_d − q)`, with `q_d` the deployment stop: for mechanisms whose generalized inertia
    /// diverges like `1/(q_d − q)` at a singular fully deployed position (the double hoop at
    /// θ = φ, where the chord rates grow like `1/√(φ − θ)`). In σ the generalized inertia
    /// `m_σ = 4σ² m` is finite, the singular position `σ = 0` is reached in finite time with a
    /// finite σ̇ (and `q̇ = −2σσ̇ = 0`), and the equation of motion
    /// `σ̈ = (R − T − 2 m σ̇²) / (2 m σ)` (R: the velocity-product, gravity and base terms at
    /// `q̈ = 0`) is regular; it is odd in σ (the map σ ↦ q is even), so `σ̈ = 0` at `σ = 0`.
    SqrtToDeployed,
}

/// An event passed during [`advance`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum EventKind {
    /// Latched at the deployment limit.
    Latched,
    /// Rebounded at the deployment limit.
    ReboundDeployed,
    /// Rebounded at the folded limit.
    ReboundFolded,
    /// The drive stopped and stuck by Coulomb friction.
    Stuck,
    /// The drive broke loose from sticking, or left the stop it rested against.
    Released,
    /// Came to rest against an end stop: the rebounds accumulated (the next one would have
    /// been shorter or slower than the integrator resolves, see [`REST_FLIGHT_STEPS`]); the
    /// stop holds the drive while the load pushes into it.
    Rested,
}

/// A rebound comes to rest against its stop (the end of the Zeno sequence of rebounds under a
/// load pushing into the stop: infinitely many in a finite time) when the integrator could
/// neither follow nor locate it: its height `ẋ⁺² / (2 |ẍ|)` (under the acceleration at the
/// stop) is within the position tolerance `atol + rtol |x|`, its rate below `atol`, or its
/// flight `2 |ẋ⁺| / |ẍ|` shorter than this many minimum steps `h_min`. (Followed further, the
/// rebounds' heights reach the rounding of the landing position and one is missed: the drive
/// then passes the stop.) The rebounds before it shrink geometrically (by the restitution each), so
/// the energy the rest event dissipates, `½ m ẋ⁻²`, is at most `1/e²` times the last rebound's.
pub const REST_FLIGHT_STEPS: f64 = 16.0;

/// One event: when, what, and the generalized impulse (N·m·s) the stop applied.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Event {
    /// Time (s).
    pub t: f64,
    /// What happened.
    pub kind: EventKind,
    /// Generalized impulse the stop applied, in the integration coordinate x:
    /// `m_x (ẋ⁺ − ẋ⁻)`; in N·m·s for [`Coordinate::Angle`] (for `SqrtToDeployed`, in N·m·s/√rad).
    pub impulse: f64,
    /// Change of kinetic energy at the event (J): `½ m_x (ẋ⁺² − ẋ⁻²)`, ≤ 0.
    pub energy: f64,
}

/// The complete integrator state (plain data: save, restore and serialize it freely).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ForwardState {
    /// The integration coordinate and the deployment stop it refers to.
    pub coordinate: Coordinate,
    /// The deployment stop `q_d` (rad) of `SqrtToDeployed`.
    pub q_end: f64,
    /// The accepted step containing `t` (its end may lie beyond `t`), in the integration
    /// coordinate.
    pub seg: Segment,
    /// A state change due at `seg.b.t` (an end-stop or stick event not yet passed).
    pub pending: Option<(Point, Event)>,
    /// Current time (s).
    pub t: f64,
    /// Proposed next step size (s).
    pub h_next: f64,
    /// The inputs the current segment was computed with.
    pub inputs: DriveInputs,
    /// Latched at the deployment limit.
    pub latched: bool,
    /// Held at rest: stuck by Coulomb friction, or resting against an end stop while the load
    /// pushes into it ([`EventKind::Rested`]).
    pub stuck: bool,
    /// Sign of the friction torque in the current segment (sign of motion; 0 at rest).
    pub friction_sign: f64,
    /// Sum of impulses of all end-stop events so far (see [`Event::impulse`]).
    pub impulse_total: f64,
}

/// Errors of forward dynamics.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ForwardError {
    /// The kinematics failed at a state the integrator needed.
    #[error(transparent)]
    Kinematics(#[from] KinematicsError),
    /// The generalized inertia is not positive and finite.
    #[error("the generalized inertia is {0} at q = {1} rad")]
    Inertia(f64, f64),
    /// The start angle is not between the end stops.
    #[error("start angle {q0} rad is outside the end stops [{folded}, {deployed}] rad")]
    StartOutsideStops {
        /// The start angle (rad).
        q0: f64,
        /// The folded stop (rad).
        folded: f64,
        /// The deployed stop (rad).
        deployed: f64,
    },
    /// The step size fell below the minimum.
    #[error("step size {h:e} s below the minimum at t = {t} s")]
    StepTooSmall {
        /// Time (s).
        t: f64,
        /// The step size (s).
        h: f64,
    },
    /// Every stage evaluation of the step failed in the kinematics until the step reached the
    /// minimum: the motion leads where the mechanism cannot be evaluated (a singular
    /// configuration, the end of a loop closure's reach). `source` is the kinematic error of the
    /// last attempt, with its drive angle (and, for loop closure, the loop and residual).
    #[error(
        "the motion from t = {t} s leads where the kinematics fails (step shrunk to {h:e} s): {source}"
    )]
    KinematicsFailed {
        /// Time (s) of the step's start.
        t: f64,
        /// The last step size tried (s).
        h: f64,
        /// The kinematic error of the last attempt.
        source: KinematicsError,
    },
    /// More internal steps than allowed in one call.
    #[error("more than {0} internal steps in one call")]
    TooManySteps(u32),
    /// A non-finite or out-of-range value.
    #[error("invalid {what}: {value}")]
    Invalid {
        /// What was invalid.
        what: &'static str,
        /// The value.
        value: f64,
    },
}

/// The inputs of forward dynamics between communication points: the torque and the base's
/// angular and linear accelerations are held; the base's angular velocity is carried with its
/// acceleration, `ω(t) = base.omega + base.alpha (t − base_time)` (so that the base motion the
/// mechanism sees over a step is consistent to second order: see [`super::base`]).
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct DriveInputs {
    /// Applied drive torque (N·m), added to the drive model's.
    pub torque: f64,
    /// Motion of the base at `base_time` (zero: fixed base).
    pub base: BaseMotion,
    /// The time (s) at which `base.omega` holds; 0 when `base.alpha` is zero (then it does not
    /// matter, and equal inputs compare equal at any time).
    pub base_time: f64,
}

impl DriveInputs {
    /// A torque on a fixed base.
    pub fn torque(torque: f64) -> Self {
        Self {
            torque,
            base: BaseMotion::default(),
            base_time: 0.0,
        }
    }

    /// `torque` and the base motion `base` given at time `t` (s), carried from there.
    pub fn new(torque: f64, base: BaseMotion, t: f64) -> Self {
        let base_time = if base.alpha == Vector3::zeros() {
            0.0
        } else {
            t
        };
        Self {
            torque,
            base,
            base_time,
        }
    }

    /// The inputs with the base motion at time `t`: `ω = base.omega + base.alpha (t −
    /// base_time)`, the rest unchanged (exactly `self` when `base.alpha` is zero).
    pub fn at(&self, t: f64) -> Self {
        if self.base.alpha == Vector3::zeros() {
            return *self;
        }
        Self {
            base: self.base.carried(t - self.base_time),
            ..*self
        }
    }

    fn check(&self) -> Result<(), ForwardError> {
        let b = &self.base;
        let all = [self.torque, self.base_time];
        let vectors = [&b.omega, &b.alpha, &b.accel];
        match all
            .iter()
            .chain(vectors.iter().flat_map(|v| v.as_slice()))
            .find(|v| !v.is_finite())
        {
            Some(&value) => Err(ForwardError::Invalid {
                what: "input",
                value,
            }),
            None => Ok(()),
        }
    }
}

/// Drive acceleration (rad/s²) at `(q, q̇)` under `inputs` (in the angle coordinate).
#[allow(clippy::too_many_arguments)] // NOTE: the engine's free-function convention (model, data, evaluator, settings, state…).
pub fn acceleration(
    model: &Model,
    data: &mut Data,
    kin: &dyn Evaluator,
    cfg: &ForwardConfig,
    inputs: &DriveInputs,
    q: f64,
    qd: f64,
    friction_sign: f64,
) -> Result<f64, ForwardError> {
    let (m, rest, t) = balance(model, data, kin, cfg, inputs, q, qd, friction_sign)?;
    Ok((t - rest) / m)
}

/// At `(q, q̇)`: the generalized inertia `m`, the torque `R` needed at `q̈ = 0` (velocity
/// products, gravity, base motion), and the applied torque `T` (input plus drive model).
#[allow(clippy::too_many_arguments)] // NOTE: the engine's free-function convention (model, data, evaluator, settings, state…).
fn balance(
    model: &Model,
    data: &mut Data,
    kin: &dyn Evaluator,
    cfg: &ForwardConfig,
    inputs: &DriveInputs,
    q: f64,
    qd: f64,
    friction_sign: f64,
) -> Result<(f64, f64, f64), ForwardError> {
    kin.update(model, data, q)?;
    let eom = eom_terms(model, data);
    if !(eom.m.is_finite() && eom.m > 0.0) {
        return Err(ForwardError::Inertia(eom.m, q));
    }
    let rest = if inputs.base.is_zero() {
        eom.c * qd * qd + eom.g
    } else {
        inverse_dynamics_moving(model, data, qd, 0.0, &inputs.base)
    };
    let t = applied_torque(cfg, inputs.torque, q, qd, friction_sign);
    Ok((eom.m, rest, t))
}

/// The torque applied at the drive joint (N·m): `torque_in` plus the drive model's
/// ([`DriveModel::torque`]: spring, damping, Coulomb friction with `friction_sign`); not the
/// stops' reactions, nor the friction that holds a stuck drive. The one place this sum is made:
/// the equation of motion and the outputs ([`ForwardState::applied_torque`]) both use it.
pub fn applied_torque(
    cfg: &ForwardConfig,
    torque_in: f64,
    q: f64,
    qd: f64,
    friction_sign: f64,
) -> f64 {
    torque_in + cfg.drive.torque(q, qd, friction_sign)
}

/// The torque balance at rest other than friction (N·m): what friction must hold to stick.
fn static_torque(
    model: &Model,
    data: &mut Data,
    kin: &dyn Evaluator,
    cfg: &ForwardConfig,
    inputs: &DriveInputs,
    q: f64,
) -> Result<f64, ForwardError> {
    let (_, rest, t) = balance(model, data, kin, cfg, inputs, q, 0.0, 0.0)?;
    Ok(t - rest)
}

/// Relative distance (of the travel in σ) from the singular point below which the equation of
/// motion in σ is extrapolated rather than evaluated. Near the singular point the loop
/// equations' condition grows like 1/σ, and the O(1/σ²) velocity-product terms of the σ
/// equation cancel to O(1), so evaluating it costs about ε/σ² of accuracy; the quadratic
/// extrapolation from ε, 2ε, 3ε errs by about ε³. At 1e-3 both are ~1e-10 of the terms.
const SQRT_EPS: f64 = 1e-3;

/// The quadratic through `f[k]` at `s = 1, 2, 3`, evaluated at `s`.
fn extrapolate(s: f64, f: [f64; 3]) -> f64 {
    f[0] * (s - 2.0) * (s - 3.0) / 2.0 - f[1] * (s - 1.0) * (s - 3.0)
        + f[2] * (s - 1.0) * (s - 2.0) / 2.0
}

/// The map between the integration coordinate x and the drive angle q.
#[derive(Clone, Copy, Debug)]
struct CoordMap {
    coordinate: Coordinate,
    q_end: f64,
}

impl CoordMap {
    fn of(s: &ForwardState) -> Self {
        Self {
            coordinate: s.coordinate,
            q_end: s.q_end,
        }
    }

    /// `(q, q̇, q̈)` of an x-space point.
    fn angle_of(&self, p: &Point) -> Point {
        match self.coordinate {
            Coordinate::Angle => *p,
            Coordinate::SqrtToDeployed => Point {
                t: p.t,
                q: self.q_end - p.q * p.q,
                qd: -2.0 * p.q * p.qd,
                qdd: -2.0 * p.q * p.qdd - 2.0 * p.qd * p.qd,
            },
        }
    }

    /// `(x, ẋ)` of an angle-space state.
    fn internal_of(&self, q: f64, qd: f64) -> Result<(f64, f64), ForwardError> {
        match self.coordinate {
            Coordinate::Angle => Ok((q, qd)),
            Coordinate::SqrtToDeployed => {
                let x = (self.q_end - q).max(0.0).sqrt();
                if x == 0.0 {
                    if qd != 0.0 {
                        return Err(ForwardError::Invalid {
                            what: "speed at the singular deployed position (only 0 is admissible)",
                            value: qd,
                        });
                    }
                    Ok((0.0, 0.0))
                } else {
                    Ok((x, -qd / (2.0 * x)))
                }
            }
        }
    }

    /// x at the deployment and at the folded stop.
    fn stops(&self, stops: &EndStops) -> (f64, f64) {
        match self.coordinate {
            Coordinate::Angle => (stops.deployed, stops.folded),
            Coordinate::SqrtToDeployed => (0.0, (self.q_end - stops.folded).max(0.0).sqrt()),
        }
    }

    /// +1 if q grows with x, −1 if it falls.
    fn direction(&self) -> f64 {
        match self.coordinate {
            Coordinate::Angle => 1.0,
            Coordinate::SqrtToDeployed => -1.0,
        }
    }

    /// ẍ at `(x, ẋ)`. In `SqrtToDeployed`, within `SQRT_EPS` of the singular point (and beyond
    /// it, where a stage of the step that crosses it may land) ẍ is the quadratic extrapolation of
    /// its values at 1, 2 and 3 `SQRT_EPS` (times the travel in σ): the closed-form geometry
    /// knows one branch only, and ẍ is smooth through `σ = 0` (where the mechanism would go over
    /// to the other branch). Only the step that is cut at the deployment stop uses those values.
    #[allow(clippy::too_many_arguments)]
    fn accel(
        &self,
        model: &Model,
        data: &mut Data,
        kin: &dyn Evaluator,
        cfg: &ForwardConfig,
        inputs: &DriveInputs,
        x: f64,
        xd: f64,
        friction_sign: f64,
    ) -> Result<f64, ForwardError> {
        match self.coordinate {
            Coordinate::Angle => acceleration(model, data, kin, cfg, inputs, x, xd, friction_sign),
            Coordinate::SqrtToDeployed => {
                let eps = SQRT_EPS * self.stops(&cfg.stops).1.max(f64::MIN_POSITIVE);
                let mut at = |x: f64| -> Result<f64, ForwardError> {
                    let q = self.q_end - x * x;
                    let qd = -2.0 * x * xd;
                    let (m, rest, t) =
                        balance(model, data, kin, cfg, inputs, q, qd, friction_sign)?;
                    Ok((rest - t - 2.0 * m * xd * xd) / (2.0 * m * x))
                };
                if x >= eps {
                    at(x)
                } else {
                    Ok(extrapolate(
                        x / eps,
                        [at(eps)?, at(2.0 * eps)?, at(3.0 * eps)?],
                    ))
                }
            }
        }
    }

    /// The generalized inertia in x, `m_x = m (dq/dx)²`; near the singular point, its quadratic
    /// extrapolation as for [`CoordMap::accel`].
    fn inertia(
        &self,
        model: &Model,
        data: &mut Data,
        kin: &dyn Evaluator,
        stops: &EndStops,
        x: f64,
    ) -> Result<f64, ForwardError> {
        match self.coordinate {
            Coordinate::Angle => {
                kin.update(model, data, x)?;
                Ok(eom_terms(model, data).m)
            }
            Coordinate::SqrtToDeployed => {
                let eps = SQRT_EPS * self.stops(stops).1.max(f64::MIN_POSITIVE);
                let mut at = |x: f64| -> Result<f64, ForwardError> {
                    kin.update(model, data, self.q_end - x * x)?;
                    Ok(4.0 * x * x * eom_terms(model, data).m)
                };
                if x >= eps {
                    at(x)
                } else {
                    Ok(extrapolate(
                        x / eps,
                        [at(eps)?, at(2.0 * eps)?, at(3.0 * eps)?],
                    ))
                }
            }
        }
    }
}

impl ForwardState {
    /// A state at time `t0`, angle `q0` (rad), rate `qd0` (rad/s), under `inputs`.
    #[allow(clippy::too_many_arguments)] // NOTE: the engine's free-function convention (model, data, evaluator, settings, state…).
    pub fn new(
        model: &Model,
        data: &mut Data,
        kin: &dyn Evaluator,
        cfg: &ForwardConfig,
        t0: f64,
        q0: f64,
        qd0: f64,
        inputs: DriveInputs,
    ) -> Result<Self, ForwardError> {
        inputs.check()?;
        for (what, value) in [("time", t0), ("angle", q0), ("speed", qd0)] {
            if !value.is_finite() {
                return Err(ForwardError::Invalid { what, value });
            }
        }
        if !(q0 >= cfg.stops.folded && q0 <= cfg.stops.deployed) {
            return Err(ForwardError::StartOutsideStops {
                q0,
                folded: cfg.stops.folded,
                deployed: cfg.stops.deployed,
            });
        }
        let mut s = Self {
            coordinate: cfg.coordinate,
            q_end: cfg.stops.deployed,
            seg: Segment::default(),
            pending: None,
            t: t0,
            h_next: 0.0,
            inputs,
            latched: false,
            stuck: false,
            friction_sign: 0.0,
            impulse_total: 0.0,
        };
        let (x, xd) = CoordMap::of(&s).internal_of(q0, qd0)?;
        s.latched = q0 == cfg.stops.deployed && qd0 >= 0.0 && cfg.stops.mode == StopMode::Latch;
        s.restart(
            model,
            data,
            kin,
            cfg,
            Point {
                t: t0,
                q: x,
                qd: xd,
                qdd: 0.0,
            },
        )?;
        Ok(s)
    }

    /// The torque applied at the drive at the current time (N·m) under `torque_in`
    /// ([`applied_torque`]).
    pub fn applied_torque(&self, cfg: &ForwardConfig, torque_in: f64) -> f64 {
        let p = self.current();
        applied_torque(cfg, torque_in, p.q, p.qd, self.friction_sign)
    }

    /// The drive's `(q, q̇, q̈)` at the current time.
    pub fn current(&self) -> Point {
        CoordMap::of(self).angle_of(&self.current_internal())
    }

    /// The state at the current time in the integration coordinate.
    pub fn current_internal(&self) -> Point {
        if self.seg.b.t <= self.t {
            Point {
                t: self.t,
                ..self.seg.b
            }
        } else {
            self.seg.eval(self.t)
        }
    }

    /// Restarts the integration at x-space point `p` (its `qdd` is recomputed).
    fn restart(
        &mut self,
        model: &Model,
        data: &mut Data,
        kin: &dyn Evaluator,
        cfg: &ForwardConfig,
        mut p: Point,
    ) -> Result<(), ForwardError> {
        let map = CoordMap::of(self);
        self.pending = None;
        let qd_angle = map.angle_of(&p).qd;
        let q_angle = map.angle_of(&p).q;
        if self.latched {
            p.q = map.stops(&cfg.stops).0;
            p.qd = 0.0;
        } else if qd_angle == 0.0
            && p.qd == 0.0
            && let Some(into) = at_stop(cfg, q_angle)
            && !(map.direction() < 0.0 && into > 0.0)
        {
            // At rest against a stop: held while the load pushes into it (or friction holds it).
            // Not at the double hoop's singular deployed stop (see `apply_event`).
            let ts = static_torque(model, data, kin, cfg, &self.inputs.at(p.t), q_angle)?;
            self.stuck = into * ts >= -cfg.drive.coulomb;
            self.friction_sign = if self.stuck || cfg.drive.coulomb == 0.0 {
                0.0
            } else {
                ts.signum()
            };
        } else if qd_angle == 0.0 && cfg.drive.coulomb > 0.0 {
            let ts = static_torque(
                model,
                data,
                kin,
                cfg,
                &self.inputs.at(p.t),
                map.angle_of(&p).q,
            )?;
            self.stuck = ts.abs() <= cfg.drive.coulomb;
            self.friction_sign = if self.stuck { 0.0 } else { ts.signum() };
        } else {
            self.stuck = false;
            self.friction_sign = if cfg.drive.coulomb > 0.0 {
                qd_angle.signum()
            } else {
                0.0
            };
        }
        if self.stuck || self.latched {
            p.qd = 0.0;
            p.qdd = 0.0;
        } else {
            p.qdd = map.accel(
                model,
                data,
                kin,
                cfg,
                &self.inputs.at(p.t),
                p.q,
                p.qd,
                self.friction_sign,
            )?;
        }
        self.seg = Segment { a: p, b: p };
        self.h_next = initial_step(&p, &cfg.tol);
        Ok(())
    }
}

/// Advances `state` to time `t1` under `inputs` (held constant on `[state.t, t1]`),
/// returning the events passed. On error the state is unchanged.
pub fn advance(
    model: &Model,
    data: &mut Data,
    kin: &dyn Evaluator,
    cfg: &ForwardConfig,
    state: &mut ForwardState,
    inputs: &DriveInputs,
    t1: f64,
) -> Result<Vec<Event>, ForwardError> {
    inputs.check()?;
    if !(t1.is_finite() && t1 >= state.t) {
        return Err(ForwardError::Invalid {
            what: "target time",
            value: t1,
        });
    }
    let mut s = *state;
    let map = CoordMap::of(&s);
    let mut events = Vec::new();
    if *inputs != s.inputs {
        let p = s.current_internal();
        s.inputs = *inputs;
        s.restart(model, data, kin, cfg, p)?;
    }
    let mut steps = 0u32;
    loop {
        if s.seg.b.t <= t1
            && let Some((post, ev)) = s.pending.take()
        {
            match ev.kind {
                EventKind::Latched => s.latched = true,
                EventKind::Stuck => s.stuck = true,
                _ => {}
            }
            s.impulse_total += ev.impulse;
            events.push(ev);
            s.restart(model, data, kin, cfg, post)?;
            // NOTE: a rebound's first step ends before the apex (|ẋ/ẍ|): a step that held the
            // whole flight, out and back, would start and end on the stop's side and miss it.
            let a = s.seg.a;
            if matches!(
                ev.kind,
                EventKind::ReboundDeployed | EventKind::ReboundFolded
            ) && a.qd * a.qdd < 0.0
            {
                s.h_next = s.h_next.min((a.qd / a.qdd).abs()).max(cfg.tol.h_min);
            }
            continue;
        }
        if s.seg.b.t >= t1 {
            break;
        }
        if s.latched || s.stuck {
            if s.stuck {
                // Break loose when the torques at rest exceed the friction (inputs change only at
                // restarts, and q is constant while stuck, so checking here suffices).
                // Against a stop: when the load pulls away from it by more than the friction.
                let q = map.angle_of(&s.seg.b).q;
                let ts = static_torque(model, data, kin, cfg, &s.inputs.at(s.seg.b.t), q)?;
                let release = match at_stop(cfg, q) {
                    Some(into) => into * ts < -cfg.drive.coulomb,
                    None => ts.abs() > cfg.drive.coulomb,
                };
                if release {
                    let p = s.seg.b;
                    s.stuck = false;
                    events.push(Event {
                        t: p.t,
                        kind: EventKind::Released,
                        impulse: 0.0,
                        energy: 0.0,
                    });
                    s.restart(model, data, kin, cfg, p)?;
                    continue;
                }
            }
            let rest = Point {
                qd: 0.0,
                qdd: 0.0,
                ..s.seg.b
            };
            s.seg = Segment {
                a: rest,
                b: Point { t: t1, ..rest },
            };
            break;
        }
        steps += 1;
        if steps > cfg.max_steps {
            return Err(ForwardError::TooManySteps(cfg.max_steps));
        }
        let a = s.seg.b;
        let mut h = s.h_next.min(cfg.tol.h_max);
        let sign = s.friction_sign;
        let inputs = s.inputs;
        let mut f =
            |t: f64, x: f64, xd: f64| map.accel(model, data, kin, cfg, &inputs.at(t), x, xd, sign);
        // The kinematic error of the last attempt, if it failed there: the cause to report if
        // the step shrinks to the minimum.
        let mut kin_error = None;
        let (b, err) = loop {
            if h < cfg.tol.h_min {
                return Err(match kin_error {
                    Some(source) => ForwardError::KinematicsFailed { t: a.t, h, source },
                    None => ForwardError::StepTooSmall { t: a.t, h },
                });
            }
            match dopri5_step(&mut f, &a, h, &cfg.tol) {
                Ok((b, err)) if err <= 1.0 => break (b, err),
                Ok((_, err)) => {
                    kin_error = None;
                    h = next_step(h, err);
                }
                // A stage left the kinematic range or hit the singular point: retry shorter.
                Err(ForwardError::Kinematics(e)) => {
                    kin_error = Some(e);
                    h *= 0.25;
                }
                Err(e) => return Err(e),
            }
            steps += 1;
            if steps > cfg.max_steps {
                return Err(ForwardError::TooManySteps(cfg.max_steps));
            }
        };
        s.h_next = next_step(h, err);
        let seg = Segment { a, b };
        match find_event(cfg, &map, &s, &seg) {
            None => s.seg = seg,
            Some((mut te, g)) => {
                // Redo the step to land on the event exactly (a few Newton corrections of the
                // landing time on the event function), then queue the state change.
                let mut end = a;
                for _ in 0..4 {
                    let he = te - a.t;
                    end = if he > 0.0 {
                        dopri5_step(&mut f, &a, he, &cfg.tol)?.0
                    } else {
                        a
                    };
                    let (value, rate) = g.eval(&map, &end);
                    if value.abs() <= 1e-15 * (1.0 + end.q.abs()) || rate == 0.0 {
                        break;
                    }
                    let next = (te - value / rate).clamp(a.t, seg.b.t);
                    if next == te {
                        break;
                    }
                    te = next;
                }
                let end = Point { t: te, ..end };
                s.seg = Segment { a, b: end };
                s.pending = Some(apply_event(model, data, kin, cfg, &map, &s, end)?);
            }
        }
    }
    s.t = t1;
    *state = s;
    Ok(events)
}

/// `Some(+1)` if drive angle `q` is exactly at the deployment stop, `Some(−1)` at the folded
/// one (the sign of a torque pushing into it), else `None`. Exact: a state is put on a stop
/// by an event, at the stop's value.
fn at_stop(cfg: &ForwardConfig, q: f64) -> Option<f64> {
    if q == cfg.stops.deployed {
        Some(1.0)
    } else if q == cfg.stops.folded {
        Some(-1.0)
    } else {
        None
    }
}

/// An event function of the state: crossing from negative to non-negative is the event.
#[derive(Clone, Copy, Debug)]
enum EventFn {
    /// `dir (x − x_stop)`, or its mirror: `sign (x − x_stop)`.
    Position { sign: f64, stop: f64 },
    /// `−friction_sign · q̇` (the motion's rate reaching zero).
    Rate { sign: f64 },
}

impl EventFn {
    /// The value and its time derivative at x-space point `p`.
    fn eval(&self, map: &CoordMap, p: &Point) -> (f64, f64) {
        match *self {
            EventFn::Position { sign, stop } => (sign * (p.q - stop), sign * p.qd),
            EventFn::Rate { sign } => {
                let a = map.angle_of(p);
                (-sign * a.qd, -sign * a.qdd)
            }
        }
    }
}

/// The first event inside `seg`, if any: an end stop crossed, or (with Coulomb friction) the
/// rate passing through zero; with its time on the dense output.
fn find_event(
    cfg: &ForwardConfig,
    map: &CoordMap,
    s: &ForwardState,
    seg: &Segment,
) -> Option<(f64, EventFn)> {
    let (x_dep, x_fold) = map.stops(&cfg.stops);
    let dir = map.direction();
    let mut candidates = vec![
        // Beyond the deployment stop: dir·(x − x_dep) ≥ 0; beyond the folded one: dir·(x_fold − x) ≥ 0.
        EventFn::Position {
            sign: dir,
            stop: x_dep,
        },
        EventFn::Position {
            sign: -dir,
            stop: x_fold,
        },
    ];
    if cfg.drive.coulomb > 0.0 && s.friction_sign != 0.0 {
        candidates.push(EventFn::Rate {
            sign: s.friction_sign,
        });
    }
    let mut first: Option<(f64, EventFn)> = None;
    for g in candidates {
        let value = |p: &Point| g.eval(map, p).0;
        if value(&seg.a) < 0.0 && value(&seg.b) >= 0.0 {
            let t = bisect(seg, &value);
            if first.is_none_or(|(f, _)| t < f) {
                first = Some((t, g));
            }
        }
    }
    first
}

/// The crossing time of `g` (negative at `seg.a`, non-negative at `seg.b`) on the dense output.
fn bisect(seg: &Segment, g: &dyn Fn(&Point) -> f64) -> f64 {
    let (mut lo, mut hi) = (seg.a.t, seg.b.t);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if g(&seg.eval(mid)) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    hi
}

/// The state right after the event at x-space point `end`, and the event.
fn apply_event(
    model: &Model,
    data: &mut Data,
    kin: &dyn Evaluator,
    cfg: &ForwardConfig,
    map: &CoordMap,
    s: &ForwardState,
    end: Point,
) -> Result<(Point, Event), ForwardError> {
    let stops = &cfg.stops;
    let (x_dep, x_fold) = map.stops(stops);
    let dir = map.direction();
    let near = |x: f64, target: f64| (x - target).abs() <= 1e-9 * target.abs().max(1.0);
    let restitution = match stops.mode {
        StopMode::Rebound(e) => e,
        StopMode::Latch => 0.5,
    };
    let stop_event = |x: f64, xd_after: f64, kind: EventKind, data: &mut Data| {
        let m = map.inertia(model, data, kin, stops, x)?;
        let post = Point {
            t: end.t,
            q: x,
            qd: xd_after,
            qdd: 0.0,
        };
        let ev = Event {
            t: end.t,
            kind,
            impulse: m * (xd_after - end.qd),
            energy: 0.5 * m * (xd_after * xd_after - end.qd * end.qd),
        };
        Ok::<_, ForwardError>((post, ev))
    };
    // A rebound at `x` with rate `xd_after` away from the stop, or the rest against it when
    // that rebound is below the integrator's resolution (REST_FLIGHT_STEPS).
    let rebound = |x: f64, xd_after: f64, kind: EventKind, data: &mut Data| {
        let away = Point {
            t: end.t,
            q: x,
            qd: xd_after,
            qdd: 0.0,
        };
        let qd_away = map.angle_of(&away).qd;
        let sign = if cfg.drive.coulomb > 0.0 {
            qd_away.signum()
        } else {
            0.0
        };
        let a = map.accel(
            model,
            data,
            kin,
            cfg,
            &s.inputs.at(end.t),
            x,
            xd_after,
            sign,
        )?;
        let returns = a * xd_after < 0.0;
        let flight = 2.0 * (xd_after / a).abs();
        let height = 0.5 * xd_after * xd_after / a.abs();
        let resolution = cfg.tol.atol + cfg.tol.rtol * x.abs();
        // NOTE: not at the double hoop's singular deployed stop (`SqrtToDeployed`), where the
        // generalized inertia vanishes and no load at rest can be evaluated.
        let singular_stop = map.direction() < 0.0 && kind == EventKind::ReboundDeployed;
        if returns
            && !singular_stop
            && (height <= resolution
                || xd_after.abs() <= cfg.tol.atol
                || flight <= REST_FLIGHT_STEPS * cfg.tol.h_min)
        {
            stop_event(x, 0.0, EventKind::Rested, data)
        } else {
            stop_event(x, xd_after, kind, data)
        }
    };
    if near(end.q, x_dep) && dir * end.qd > 0.0 {
        return match stops.mode {
            StopMode::Latch => stop_event(x_dep, 0.0, EventKind::Latched, data),
            StopMode::Rebound(e) => rebound(x_dep, -e * end.qd, EventKind::ReboundDeployed, data),
        };
    }
    if near(end.q, x_fold) && dir * end.qd < 0.0 {
        return rebound(
            x_fold,
            -restitution * end.qd,
            EventKind::ReboundFolded,
            data,
        );
    }
    // The rate passed through zero under Coulomb friction: stop there; `restart` decides
    // between sticking and moving off the other way.
    let post = Point {
        t: end.t,
        q: end.q,
        qd: 0.0,
        qdd: 0.0,
    };
    let ts = static_torque(
        model,
        data,
        kin,
        cfg,
        &s.inputs.at(end.t),
        map.angle_of(&end).q,
    )?;
    let kind = if ts.abs() <= cfg.drive.coulomb {
        EventKind::Stuck
    } else {
        EventKind::Released
    };
    Ok((
        post,
        Event {
            t: end.t,
            kind,
            impulse: 0.0,
            energy: 0.0,
        },
    ))
}
