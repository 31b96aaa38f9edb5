//! Velocity and acceleration analysis from the screw constraint matrix of the loops.
//!
//! [`update`] brings a [`Data`] to a drive angle `q`: it places the mechanism (the mechanism's
//! closed form, or loop closure by [`closure`] for a mechanism described at one configuration),
//! forms every joint's unit twist, assembles the screw constraint matrix `A` of the
//! independent loops (`Σ sign_j q̇_j $_j = 0` per loop, paper 2 Eqs. 14–18, paper 1 Eqs. 3, 7,
//! 10), and solves it for the joint rates per unit drive rate, the body Jacobians (paper 1,
//! Eq. 31), and the velocity-product (Lie bracket) terms of the accelerations (paper 1
//! Eqs. 18–26, paper 2 Eq. 49):
//!
//! `Σ sign_j (q̈_j $_j + q̇_j [V_parent(j), $_j]) = 0` around each loop.
//!
//! Everything is stored per unit drive rate, so that for any `q̇`, `q̈`:
//! `q̇_j = u_j q̇`, `q̈_j = u_j q̈ + w_j q̇²`, `V_b = J_b q̇`, `V̇_b = J_b q̈ + κ_b q̇²`.
//! Here `V̇_b` is the derivative of the body's spatial twist (the papers' screw acceleration ε);
//! [`com_acceleration`] turns it into the linear acceleration of a point (paper 1, Eq. 27).

pub mod closure;
mod constraints;
mod joints;
mod mobility;
mod solve;
pub mod sparse;

pub use constraints::constraint_matrix;
pub use mobility::{
    AUTO_SVD_MAX_JOINTS, Explanation, JointRates, MobilityReport, RATE_ZERO, RankMethod, mobility,
    mobility_at, mobility_at_with, mobility_with,
};
pub use solve::SolveError;

/// Which linear solver [`update`] uses for the loop equations. Both give the same rates (the
/// system is consistent and, at regular configurations, has a unique solution); they differ in
/// cost.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Solver {
    /// Dense pivoted QR for small mechanisms (at most [`AUTO_DENSE_MAX_JOINTS`] joints), sparse
    /// otherwise.
    #[default]
    Auto,
    /// Dense Householder QR with column pivoting of the fundamental-loop matrix (`O(J³)`).
    DenseQr,
    /// Sparse QR on a short cycle basis ([`sparse`]); about linear in the size of ring-like
    /// mechanisms such as the double hoop.
    SparseQr,
}

/// Up to this many joints [`Solver::Auto`] picks the dense solver (the triple-SLE has 15).
pub const AUTO_DENSE_MAX_JOINTS: usize = 64;

/// The solver workspace stored in [`Data`].
#[derive(Clone, Debug)]
pub(crate) enum Workspace {
    Dense(solve::Workspace),
    Sparse(Box<sparse::SparseQr>),
}

impl Default for Workspace {
    fn default() -> Self {
        Workspace::Dense(solve::Workspace::default())
    }
}

impl Workspace {
    pub(crate) fn new(model: &Model, solver: Solver) -> Self {
        // NOTE: the sparse solver's columns are joints: a model with multi-coordinate joints
        // (cylindrical, universal, spherical) is solved densely.
        let dense = !model.one_coordinate_joints()
            || match solver {
                Solver::Auto => model.njoints() <= AUTO_DENSE_MAX_JOINTS,
                Solver::DenseQr => true,
                Solver::SparseQr => false,
            };
        if dense {
            Workspace::Dense(solve::Workspace::new(model))
        } else {
            Workspace::Sparse(Box::new(sparse::SparseQr::new(model, false)))
        }
    }

    pub(crate) fn kind(&self) -> Solver {
        match self {
            Workspace::Dense(_) => Solver::DenseQr,
            Workspace::Sparse(_) => Solver::SparseQr,
        }
    }

    /// The reciprocal condition estimate of the last successful factorization: its smallest
    /// pivot relative to the largest (dense) or to the largest column norm (sparse).
    pub(crate) fn condition(&self) -> f64 {
        match self {
            Workspace::Dense(w) => w.condition(),
            Workspace::Sparse(w) => w.gap.0,
        }
    }

    /// The joint the last factorization found undetermined, or else the worst determined one.
    pub(crate) fn weakest_joint(&self) -> Option<usize> {
        match self {
            Workspace::Dense(w) => w.weakest_joint(),
            Workspace::Sparse(w) => w.weakest_joint(),
        }
    }
}

use crate::graph::BodyId;
use crate::model::{ClosureError, Data, Geometry, JointPlacement, Model, Placement, Placer};
use crate::screw::{SpatialInertia, Twist};
use nalgebra::Vector3;

/// Errors of the kinematic analysis.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum KinematicsError {
    /// The drive angle is outside the admissible range.
    #[error("drive angle {symbol} = {value} rad is outside the admissible range {range}")]
    OutOfRange {
        /// Symbol of the drive angle.
        symbol: &'static str,
        /// The value given.
        value: f64,
        /// The admissible range, in words.
        range: String,
    },
    /// The constraint system is singular here (the mechanism is at a singular configuration).
    #[error(
        "the constraint system is singular at {symbol} = {q} rad (rank {rank} of {needed} needed)"
    )]
    Singular {
        /// Symbol of the drive angle.
        symbol: &'static str,
        /// Drive angle (rad).
        q: f64,
        /// Numerical rank of the reduced constraint matrix.
        rank: usize,
        /// Rank needed for a unique solution (joints − 1).
        needed: usize,
    },
    /// A mechanism-specific evaluator (a fast path) refused the request.
    #[error("{0}")]
    Evaluator(String),
    /// The loop-closure placement failed ([`closure`]).
    #[error(transparent)]
    Closure(#[from] ClosureError),
}

/// A way to bring a [`Data`] to a drive angle: the general screw solve ([`GeneralPath`]) or a
/// mechanism's own fast path, which must fill the same fields with the same values.
pub trait Evaluator: Send + Sync + std::fmt::Debug {
    /// Brings `data` to drive angle `q` (rad), for a mechanism at rest or moving.
    fn update(&self, model: &Model, data: &mut Data, q: f64) -> Result<(), KinematicsError>;

    /// As [`Evaluator::update`] for a mechanism moving at drive rate `qd` (rad/s), which an
    /// evaluator may check (the double hoop is locked at θ = φ: only rest is admissible there).
    fn update_moving(
        &self,
        model: &Model,
        data: &mut Data,
        q: f64,
        qd: f64,
    ) -> Result<(), KinematicsError> {
        let _ = qd;
        self.update(model, data, q)
    }

    /// Whether a workspace already at `q` may be reused for another motion state at `q` (false
    /// when [`Evaluator::update_moving`] checks the rate).
    fn caches(&self) -> bool {
        true
    }
}

/// The evaluator of a mechanism whose joint rates are constant multiples of the drive rate on
/// its whole range (`q̇_j = u_j q̇`, `w_j = 0`: its joint angles are linear in `q`, as the
/// triple-SLE's, paper 1 §2), found from the data rather than declared: a model placed by loop
/// closure gets it when every anchor of its continuation has the same rates and zero second
/// derivatives ([`closure::constant_rates`]). [`update_with_constant_rates`] with those ratios:
/// the placement as before, no loop equations solved for the rates; wherever their residual in
/// the loop equations exceeds [`ConstantRates::RESIDUAL`], the general [`update`] instead.
#[derive(Clone, Debug, PartialEq)]
pub struct ConstantRates {
    ratios: Vec<f64>,
}

impl ConstantRates {
    /// The largest residual of the ratios in the loop equations (rad/s and m/s per unit drive
    /// rate, lengths scaled) accepted: rounding of rates of order one, with margin.
    pub const RESIDUAL: f64 = 1e-10;

    /// The evaluator for joint-rate ratios `ratios` (arena order, the drive's 1).
    pub fn new(ratios: Vec<f64>) -> Self {
        Self { ratios }
    }

    /// The ratios.
    pub fn ratios(&self) -> &[f64] {
        &self.ratios
    }
}

impl Evaluator for ConstantRates {
    fn update(&self, model: &Model, data: &mut Data, q: f64) -> Result<(), KinematicsError> {
        update_with_constant_rates(model, data, q, &self.ratios)?;
        let closes = data.closure_residual <= Self::RESIDUAL;
        if !closes {
            return update(model, data, q);
        }
        Ok(())
    }
}

/// The general path: [`update`] on the whole constraint system.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct GeneralPath;

impl Evaluator for GeneralPath {
    fn update(&self, model: &Model, data: &mut Data, q: f64) -> Result<(), KinematicsError> {
        update(model, data, q)
    }
}

/// Brings `data` to drive angle `q` (rad): placement, joint twists, rate ratios, Jacobians and
/// velocity-product terms. Rejects a `q` outside the model's drive range, and, for a model
/// placed by loop closure, a drive angle where the closure fails ([`closure`]). Allocates
/// nothing when it succeeds with the dense solver.
pub fn update(model: &Model, data: &mut Data, q: f64) -> Result<(), KinematicsError> {
    let range = &model.drive_range;
    if !range.contains(q) {
        return Err(KinematicsError::OutOfRange {
            symbol: range.symbol,
            value: q,
            range: range.describe(),
        });
    }
    match model.placer() {
        Placer::ClosedForm(geometry) => {
            place_closed_form(model, geometry.as_ref(), data, q);
            solve_rates(model, data)
        }
        Placer::Closure(lc) => closure::update(model, lc, data, q),
    }
}

/// Places the mechanism at drive angle `q` (rad) into `out`: the closed form, or loop closure
/// (with a temporary workspace; prefer [`update`] in a loop). A closed form is not range
/// checked; loop closure accepts `[min, max]` and fails as [`update`] does.
pub fn place(model: &Model, q: f64, out: &mut Placement) -> Result<(), KinematicsError> {
    match model.placer() {
        Placer::ClosedForm(geometry) => {
            out.poses
                .resize(model.nbodies(), nalgebra::Isometry3::identity());
            out.joints
                .resize(model.njoints(), JointPlacement::default());
            geometry.place(q, out);
            Ok(())
        }
        Placer::Closure(lc) => {
            let mut data = Data::new(model);
            closure::place(model, lc, &mut data, q)?;
            out.clone_from(&data.placement);
            Ok(())
        }
    }
}

/// Every joint coordinate's unit twist at drive angle `q` (rad), world frame: the columns of the
/// screw constraint matrix there ([`constraint_matrix`]). Fails as [`place`] does.
pub fn screws_at(model: &Model, q: f64) -> Result<Vec<Twist>, KinematicsError> {
    match model.placer() {
        Placer::ClosedForm(_) => {
            let mut placement = Placement::default();
            place(model, q, &mut placement)?;
            Ok(placement
                .joints
                .iter()
                .map(|jp| Twist::revolute(&jp.axis, &jp.point))
                .collect())
        }
        Placer::Closure(lc) => {
            let mut data = Data::new(model);
            closure::place(model, lc, &mut data, q)?;
            Ok(data.screws)
        }
    }
}

/// Places the mechanism at `q` and sets the joint twists and inertias, with every rate field
/// zero: the state of a mechanism locked at rest at `q` (the double hoop's θ = φ). No range check
/// for a closed form.
pub fn place_at_rest(model: &Model, data: &mut Data, q: f64) -> Result<(), KinematicsError> {
    match model.placer() {
        Placer::ClosedForm(geometry) => place_closed_form(model, geometry.as_ref(), data, q),
        Placer::Closure(lc) => {
            closure::place(model, lc, data, q)?;
        }
    }
    data.rate_ratios.fill(0.0);
    data.accel_bias.fill(0.0);
    data.jacobians.fill(Twist::zero());
    data.kappa.fill(Twist::zero());
    data.closure_residual = 0.0;
    Ok(())
}

fn place_closed_form(model: &Model, geometry: &dyn Geometry, data: &mut Data, q: f64) {
    data.q = q;
    geometry.place(q, &mut data.placement);
    for (k, jp) in data.placement.joints.iter().enumerate() {
        data.screws[k] = Twist::revolute(&jp.axis, &jp.point);
    }
    set_inertias(model, data);
}

/// Every body's spatial inertia in the world frame from its pose.
fn set_inertias(model: &Model, data: &mut Data) {
    for (k, body) in model.bodies.iter().enumerate() {
        let pose = &data.placement.poses[k];
        let r = pose.rotation.to_rotation_matrix().into_inner();
        data.inertias[k] = SpatialInertia {
            mass: body.mass,
            com: pose.translation.vector.into(),
            inertia_c: r * body.inertia_b * r.transpose(),
        };
    }
}

/// Solves the loop equations for the rate ratios `u`, then the body Jacobians, then the
/// velocity-product terms `w` and `κ`.
fn solve_rates(model: &Model, data: &mut Data) -> Result<(), KinematicsError> {
    let Data {
        screws,
        rate_ratios,
        accel_bias,
        jacobians,
        kappa,
        work,
        closure_residual,
        ..
    } = data;
    let singular = |rank: usize, needed: usize| KinematicsError::Singular {
        symbol: model.drive_range.symbol,
        q: data.q,
        rank,
        needed,
    };
    let topo = &model.topology;
    match work {
        Workspace::Dense(work) => {
            work.factor(model, screws)
                .map_err(|e| singular(e.rank, e.needed))?;
            // Velocity: A_r u_r = −A_drive · 1.
            work.rhs_drive_column(model, screws);
            work.solve_into(model, rate_ratios, 1.0);
            *closure_residual = work.residual(model, screws, rate_ratios);
            tree_jacobians(model, screws, rate_ratios, jacobians);
            // Velocity-product part of each body's twist derivative at zero joint
            // accelerations: β_b = β_p + sign · u_j [J_p, $_j]; kept in `kappa` until the joint
            // accelerations are known.
            kappa[topo.root.index()] = Twist::zero();
            for &b in topo.order.iter().skip(1) {
                if let Some(e) = topo.edges[b.index()] {
                    let j = e.joint.index();
                    kappa[b.index()] = if model.joints[j].kind.coordinates() == 1 {
                        let c = topo.offsets[j];
                        let bracket = jacobians[e.parent.index()].cross(&screws[c]);
                        kappa[e.parent.index()] + bracket * (e.sign * rate_ratios[c])
                    } else {
                        kappa[e.parent.index()]
                            + joint_bracket(model, j, screws, rate_ratios, jacobians) * e.sign
                    };
                }
            }
            // Loop acceleration equations: A w = −(β_child − β_parent − u_c [J_parent, $_c]).
            work.rhs_bias(model, screws, rate_ratios, jacobians, kappa);
            work.solve_into(model, accel_bias, 0.0);
        }
        Workspace::Sparse(work) => {
            let n = work.factor(model, screws);
            if n.rank < n.cols {
                return Err(singular(n.rank, n.cols));
            }
            let inv_len = 1.0 / model.length_scale;
            let drive = model.drive.index();
            let scale = |r: usize| if r < 3 { 1.0 } else { inv_len };
            // Velocity: A_r u_r = −A_drive · 1, per loop of the solver's basis.
            let drive_coef: Vec<f64> = work
                .loops()
                .iter()
                .map(|lp| lp.iter().find(|t| t.0 == drive).map_or(0.0, |t| t.1))
                .collect();
            let sd = *screws[drive].as_vector();
            work.solve_with(
                model,
                screws,
                &|l, r| -drive_coef[l] * sd[r] * scale(r),
                rate_ratios,
                1.0,
            )
            .map_err(|(rank, needed)| singular(rank, needed))?;
            *closure_residual = work.residual(model, screws, rate_ratios);
            tree_jacobians(model, screws, rate_ratios, jacobians);
            // Acceleration: Σ sign_j (w_j $_j + u_j [J_parent(j), $_j]) = 0 around each loop.
            let bracket: Vec<Twist> = model
                .joints
                .iter()
                .enumerate()
                .map(|(k, j)| jacobians[j.parent.index()].cross(&screws[k]) * rate_ratios[k])
                .collect();
            let bias: Vec<[f64; 6]> = work
                .loops()
                .iter()
                .map(|lp| {
                    let mut sum = Twist::zero();
                    for &(j, sign) in lp {
                        sum += bracket[j] * sign;
                    }
                    (*sum.as_vector()).into()
                })
                .collect();
            work.solve_with(
                model,
                screws,
                &|l, r| -bias[l][r] * scale(r),
                accel_bias,
                0.0,
            )
            .map_err(|(rank, needed)| singular(rank, needed))?;
        }
    }
    tree_kappa(model, screws, rate_ratios, accel_bias, jacobians, kappa);
    Ok(())
}

/// `κ_b = β_b + Σ_path sign · w_j $_j`, down the tree (with `β_b` the velocity-product part).
fn tree_kappa(
    model: &Model,
    screws: &[Twist],
    rate_ratios: &[f64],
    accel_bias: &[f64],
    jacobians: &[Twist],
    kappa: &mut [Twist],
) {
    let topo = &model.topology;
    kappa[topo.root.index()] = Twist::zero();
    for &b in topo.order.iter().skip(1) {
        if let Some(e) = topo.edges[b.index()] {
            let j = e.joint.index();
            let step = if model.joints[j].kind.coordinates() == 1 {
                let c = topo.offsets[j];
                let bracket = jacobians[e.parent.index()].cross(&screws[c]);
                bracket * rate_ratios[c] + screws[c] * accel_bias[c]
            } else {
                let mut sum = joint_bracket(model, j, screws, rate_ratios, jacobians);
                for c in topo.coords_of(e.joint) {
                    sum += screws[c] * accel_bias[c];
                }
                sum
            };
            kappa[b.index()] = kappa[e.parent.index()] + step * e.sign;
        }
    }
}

/// The velocity-product part of the derivative of joint `j`'s relative twist per unit drive
/// rate squared: `Σ_k u_k [V_k, $_k]` over its coordinates, where `V_k` is the twist of the frame
/// that carries screw `k`: the first body's plus the coordinates before `k` for the serial
/// kinds (the brackets within one joint), the first body's alone for a spherical joint's
/// quasi-velocities ([`joints`] module docs; paper 2, Eq. 49).
pub(crate) fn joint_bracket(
    model: &Model,
    j: usize,
    screws: &[Twist],
    rates: &[f64],
    jacobians: &[Twist],
) -> Twist {
    let joint = &model.joints[j];
    let serial = joint.kind != crate::graph::JointKind::Spherical;
    let mut carrier = jacobians[joint.parent.index()];
    let mut sum = Twist::zero();
    for c in model.topology.coords_of(crate::graph::JointId(j as u32)) {
        sum += carrier.cross(&screws[c]) * rates[c];
        if serial {
            carrier += screws[c] * rates[c];
        }
    }
    sum
}

/// As [`update`], for a closed-form mechanism whose joint rates are constant multiples of the
/// drive rate, `q̇_j = u_j q̇` with `u_j = ratios[j]` at every configuration (so `w_j = 0`: the
/// joint angles are linear in `q`, as in the triple-SLE, paper 1 §2): the loop equations are not
/// solved, the Jacobians and velocity-product terms follow down the tree from the given ratios,
/// and `closure_residual` is their residual in the loop equations (how well the ratios close the
/// loops at `q`). The placement is the model's: closed form, or loop closure (whose failures
/// are errors as in [`update`]). Falls back to [`update`] for ratios of the wrong length.
/// Unlike [`update`], a singular configuration inside the reach of the placement is not
/// detected: only for mechanisms regular on their whole drive range.
pub fn update_with_constant_rates(
    model: &Model,
    data: &mut Data,
    q: f64,
    ratios: &[f64],
) -> Result<(), KinematicsError> {
    if ratios.len() != model.ncoords() {
        return update(model, data, q);
    }
    match model.placer() {
        Placer::ClosedForm(geometry) => {
            let range = &model.drive_range;
            if !range.contains(q) {
                return Err(KinematicsError::OutOfRange {
                    symbol: range.symbol,
                    value: q,
                    range: range.describe(),
                });
            }
            place_closed_form(model, geometry.as_ref(), data, q);
        }
        Placer::Closure(lc) => {
            closure::place(model, lc, data, q)?;
        }
    }
    let Data {
        screws,
        rate_ratios,
        accel_bias,
        jacobians,
        kappa,
        closure_residual,
        ..
    } = data;
    rate_ratios.copy_from_slice(ratios);
    accel_bias.fill(0.0);
    *closure_residual = solve::loop_residual(model, screws, rate_ratios);
    tree_jacobians(model, screws, rate_ratios, jacobians);
    tree_kappa(model, screws, rate_ratios, accel_bias, jacobians, kappa);
    Ok(())
}

/// Jacobians down the tree: `J_b = J_p + sign · u_j $_j`.
fn tree_jacobians(model: &Model, screws: &[Twist], rates: &[f64], jacobians: &mut [Twist]) {
    let topo = &model.topology;
    jacobians[topo.root.index()] = Twist::zero();
    for &b in topo.order.iter().skip(1) {
        if let Some(e) = topo.edges[b.index()] {
            let cs = topo.coords_of(e.joint);
            let mut jb = jacobians[e.parent.index()];
            for c in cs {
                jb += screws[c] * (e.sign * rates[c]);
            }
            jacobians[b.index()] = jb;
        }
    }
}

/// Velocities and accelerations of one body at a drive rate and acceleration, world frame.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct BodyMotion {
    /// Twist `[ω; v]` about the world origin (rad/s, m/s).
    pub twist: Twist,
    /// Its derivative, the screw acceleration `[α; ε_v]` (rad/s², m/s²).
    pub twist_derivative: Twist,
    /// Velocity of the centre of mass (m/s).
    pub com_velocity: Vector3<f64>,
    /// Acceleration of the centre of mass (m/s²).
    pub com_acceleration: Vector3<f64>,
}

/// All of [`body_twist`], [`body_twist_derivative`], [`com_velocity`] and [`com_acceleration`]
/// of body `b` in one pass.
pub fn body_motion(data: &Data, b: BodyId, qd: f64, qdd: f64) -> BodyMotion {
    let k = b.index();
    let p = &data.placement.poses[k].translation.vector;
    let j = data.jacobians[k].as_vector();
    let kap = data.kappa[k].as_vector();
    // NOTE: written out on components (same arithmetic as the four separate functions, in the
    // same order) so that the compiler keeps everything in registers.
    let qd2 = qd * qd;
    let w = Vector3::new(j[0], j[1], j[2]);
    let v = Vector3::new(j[3], j[4], j[5]);
    let twist = Twist::new(w * qd, v * qd);
    let twist_derivative = Twist::new(
        w * qdd + Vector3::new(kap[0], kap[1], kap[2]) * qd2,
        v * qdd + Vector3::new(kap[3], kap[4], kap[5]) * qd2,
    );
    let (wt, vt) = (twist.angular(), twist.linear());
    let com_velocity = vt + wt.cross(p);
    let (at, et) = (twist_derivative.angular(), twist_derivative.linear());
    BodyMotion {
        twist,
        twist_derivative,
        com_velocity,
        com_acceleration: et + at.cross(p) + wt.cross(&com_velocity),
    }
}

/// Twist of body `b` (world frame, about the origin) at drive rate `qd` (rad/s).
pub fn body_twist(data: &Data, b: BodyId, qd: f64) -> Twist {
    data.jacobians[b.index()] * qd
}

/// Derivative of the twist of body `b` (the screw acceleration ε, world frame, about the origin)
/// at drive rate `qd` and drive acceleration `qdd`.
pub fn body_twist_derivative(data: &Data, b: BodyId, qd: f64, qdd: f64) -> Twist {
    data.jacobians[b.index()] * qdd + data.kappa[b.index()] * (qd * qd)
}

/// Velocity (m/s, world frame) of the centre of mass of body `b`.
pub fn com_velocity(data: &Data, b: BodyId, qd: f64) -> Vector3<f64> {
    let p = data.placement.poses[b.index()].translation.vector.into();
    body_twist(data, b, qd).velocity_at(&p)
}

/// Linear acceleration (m/s², world frame) of the centre of mass of body `b`:
/// `a = ε_v + α × p + ω × v_p` (paper 1, Eq. 27).
pub fn com_acceleration(data: &Data, b: BodyId, qd: f64, qdd: f64) -> Vector3<f64> {
    let p: nalgebra::Point3<f64> = data.placement.poses[b.index()].translation.vector.into();
    let v = body_twist(data, b, qd);
    let a = body_twist_derivative(data, b, qd, qdd);
    a.velocity_at(&p) + v.angular().cross(&v.velocity_at(&p))
}
