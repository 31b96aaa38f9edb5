//! Loop closure: places any mechanism of rigid bodies and revolute joints, described assembled at
//! one drive angle (SPEC §5, [`crate::mechanisms::assembly`]), at every other drive angle.
//!
//! # Formulation: product of exponentials, Newton on closure
//! The unknowns are the joint angles `θ_j`, measured from the described configuration (where all
//! are zero; the drive's is fixed at `q − drive_angle`). A body's displacement from its described
//! pose is the product of exponentials down its spanning-tree path (Lynch & Park, *Modern
//! Robotics*, Eq. 4.14, world-frame screws):
//!
//! `D_b = D_p · exp([S_j] σ_j θ_j)`, `D_root = I`,
//!
//! with `S_j` the joint's unit screw in the described configuration and `σ_j` the tree edge's
//! sign of [`crate::graph::Topology`] (+1 when the tree parent is the joint's parent). A body's
//! pose is `D_b` applied to its described frame (the centre of mass with the world's axes), a
//! joint's axis is carried by its parent body. Each cut joint `c` (parent `p`, child `ch`)
//! closes a loop when `D_ch = D_p exp([S_c] θ_c)`; its residual is the twist `ξ_c` of
//! `D_p exp([S_c] θ_c) D_ch⁻¹` about the world origin, formed from the rotation mismatch `φ`
//! (rad) and the mismatch `Δp` (m) of the joint's point carried by both bodies:
//! `ξ_c = (φ; Δp − φ × p_c)`. To first order `dξ_c = −Σ_loop sign_j $_j dθ_j` with the current
//! joint twists `$_j`: the Jacobian of the residuals is the signed screw constraint matrix of
//! [`super::update`] (paper 2, Eqs. 14–18; paper 1, Eq. 3). Newton's step solves
//!
//! `A_r δθ_r = ξ`
//!
//! (the drive's column removed, linear rows divided by the length scale) by least squares on the
//! overconstrained but consistent system, with the same dense pivoted QR or sparse Givens QR as
//! the rates. The sparse solver's loops are its own short cycle basis: a cycle's right-hand side
//! is the signed combination `−Σ s_c ξ_c` of the residuals of the cut joints `c` it contains
//! (with signs `s_c`), the cycle being that combination of fundamental loops.
//! The iteration stops when every cut joint's rotation and position mismatch is at most
//! [`CLOSURE_TOLERANCE`] (rad and m).
//!
//! # Determinism: anchors
//! When the model is built, the continuation walks the drive range from the described configuration in
//! both directions by predictor–corrector continuation with adaptive steps (predictor: Taylor
//! from the latest anchor to third order; corrector: the Newton iteration above), and stores
//! *anchors*: drive angles `q_k` with `θ(q_k)`, the rates per unit drive `u = dθ/dq` and
//! `w = d²θ/dq²` (the engine's `rate_ratios` and `accel_bias`, solved at each anchor).
//! Every placement at `q` then starts from the quintic Hermite interpolant of `θ, u, w` at the
//! two anchors around `q` (the second-order Taylor predictor `θ_k + u_k Δ + ½ w_k Δ²` of the
//! outermost anchor beyond them) and corrects it by Newton. The start depends on `q` alone and
//! the anchors are immutable, so the same `q` gives the same configuration bit for bit whatever
//! was evaluated before (an FMU's state restore, step-size independence). A step is accepted
//! when the interpolant's error at its midpoint, where it is largest, is at most
//! [`STEP_TOLERANCE`]: every placement then starts that close, and one Newton step (quadratic
//! convergence) reaches the tolerance, or none.
//!
//! # Failures are values
//! [`ClosureError`], each naming `q`, the loop (its cut joint) and the residual:
//! - no convergence within [`MAX_NEWTON_ITERATIONS`], or a step that does not shrink the
//!   residual by [`STAGNATION_RATIO`] (no solution nearby, or a rounding floor);
//! - a singular configuration: the factorization's rank drops, or its reciprocal condition
//!   estimate is below [`MIN_CONDITION`];
//! - a branch change: the corrector moves the joints by more than [`BRANCH_RATIO`] times the
//!   predictor's step (plus [`BRANCH_FLOOR`]), or the rates per unit drive turn round against the
//!   anchor's (negative dot product);
//! - a drive angle beyond a point where the continuation stopped (a singular configuration it
//!   ran into, a fold of the path such as a four-bar's toggle, a limit): `Unreachable`, with the
//!   failure there. A singular configuration the path passes *through* (the triple-SLE flat) is
//!   found as a local minimum of the condition estimate along the anchors, located by a
//!   golden-section search.
//!
//! # Limits (bounded work on any input)
//! At most [`MAX_NEWTON_ITERATIONS`] Newton steps per placement; per direction of the
//! continuation at most half of [`MAX_ANCHORS`] anchors (fewer for large mechanisms: all anchors
//! together hold at most [`ANCHOR_VALUE_BUDGET`] numbers), steps between
//! [`MIN_STEP_FRACTION`] and [`MAX_STEP_FRACTION`] of the drive range, at most
//! [`MAX_SEARCHES`] singularity searches of [`SEARCH_ITERATIONS`] evaluations each.

use super::joints::{self, JointGeometry, rotation_vector, vec3};
use super::{KinematicsError, Workspace as Solver, set_inertias, solve_rates};
use crate::graph::JointKind;
use crate::model::{
    AnchorRef, Anchors, ClosureError, Data, JointPlacement, LoopClosure, Model, Stop,
};
use crate::screw::Twist;
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

/// Largest closure residual accepted (rad and m): each cut joint's rotation mismatch and the
/// mismatch of its point carried by its two bodies (SPEC §5).
pub const CLOSURE_TOLERANCE: f64 = 1e-12;

/// Newton steps allowed per placement. From an anchor's predictor one step suffices (see the
/// module docs); the margin covers the continuation's longer steps and near-singular places.
pub const MAX_NEWTON_ITERATIONS: usize = 10;

/// After its first two steps, a Newton step must shrink the largest residual at least by this
/// factor: near a solution the convergence is quadratic (orders of magnitude per step), so a
/// step that does not halve the residual means no solution nearby or a rounding floor above
/// the tolerance, and iterating further would be wasted work.
pub const STAGNATION_RATIO: f64 = 0.5;

/// Smallest reciprocal condition estimate (relative pivot) accepted. Below it the residual
/// tolerance no longer pins the joint angles (their error is about the residual over this), and
/// the rates lose as many digits: the configuration counts as singular.
pub const MIN_CONDITION: f64 = 1e-8;

/// The corrector may move the joints by at most this fraction of the predictor's step (plus
/// [`BRANCH_FLOOR`]): with the predictor's error bounded by the step control it is about 1e-5 of
/// the step or less, while another assembly mode is a finite distance away.
pub const BRANCH_RATIO: f64 = 0.25;

/// Absolute allowance (rad) of the corrector's move over [`BRANCH_RATIO`] times the step: covers
/// rounding when the predictor step is zero, far below any distance between assembly modes.
pub const BRANCH_FLOOR: f64 = 1e-9;

/// Largest error (rad, any joint) of the Hermite interpolant between two neighbouring anchors,
/// measured at their midpoint (where it is largest). Every placement between them starts at
/// most this far from the solution, so that one Newton step (quadratic convergence: about the
/// square of this, relative to the mechanism's size) reaches [`CLOSURE_TOLERANCE`].
pub const STEP_TOLERANCE: f64 = 1e-7;

/// Longest continuation step, as a fraction of the drive range: enough anchors along the path to
/// see the condition estimate dip where the path crosses a singular configuration.
pub const MAX_STEP_FRACTION: f64 = 1.0 / 32.0;

/// Shortest continuation step, as a fraction of the drive range: a failure persisting down to it
/// stops the continuation there.
pub const MIN_STEP_FRACTION: f64 = 1e-10;

/// The continuation ends this fraction of the drive range before each (excluded) end; it
/// approaches an end by halving the remaining distance.
pub const END_FRACTION: f64 = 1e-6;

/// Most anchors of one model (both directions together).
pub const MAX_ANCHORS: usize = 1024;

/// Most numbers the anchors of one model hold (three per joint per anchor): 64 MiB.
pub const ANCHOR_VALUE_BUDGET: usize = 1 << 23;

/// An anchor whose condition estimate is a local minimum along the path and below this is
/// searched for a singular configuration nearby: a path that crosses one has anchors within a
/// step of it, where the estimate (about linear in the distance) is below a step's fraction of
/// its scale.
pub const WATCH_CONDITION: f64 = 0.05;

/// Most singularity searches per direction of the continuation.
pub const MAX_SEARCHES: usize = 8;

/// Evaluations of one golden-section search: the bracket shrinks by 0.618 per evaluation, to
/// about 1e-13 of its width.
pub const SEARCH_ITERATIONS: usize = 60;

const NONE: usize = usize::MAX;

/// The loop-closure workspace of a [`Data`] (empty for a closed-form model).
#[derive(Clone, Debug, Default)]
pub(crate) struct Work {
    /// Joint coordinates of the current iterate (a spherical joint's: its rotation vector).
    theta: Vec<f64>,
    /// The predictor.
    pred: Vec<f64>,
    /// Newton's step, per coordinate (a spherical joint's: a rotation vector to compose).
    delta: Vec<f64>,
    /// `D_b` per body.
    disp: Vec<Isometry3<f64>>,
    /// Residual twist `[ω; v]` per fundamental loop.
    resid: Vec<[f64; 6]>,
    /// A fundamental loop holding each joint (`NONE` when none does).
    loop_of_joint: Vec<usize>,
    /// Sparse solver: per cycle of its basis, (fundamental loop, coefficient).
    combos: Vec<Vec<(usize, f64)>>,
    /// Sparse solver: the right-hand side per cycle.
    cycle_rhs: Vec<[f64; 6]>,
}

impl Work {
    /// A workspace for `model` with the linear solver workspace `solver`.
    pub(crate) fn new(model: &Model, solver: &Solver) -> Self {
        if model.loop_closure().is_none() {
            return Self::default();
        }
        let (nb, nj, nc) = (model.nbodies(), model.njoints(), model.ncoords());
        let loops = &model.topology.loops;
        let mut loop_of_joint = vec![NONE; nj];
        let mut loop_of_cut = vec![NONE; nj];
        for (l, lp) in loops.iter().enumerate() {
            loop_of_cut[lp.cut.index()] = l;
            for &(j, _) in &lp.joints {
                if loop_of_joint[j.index()] == NONE {
                    loop_of_joint[j.index()] = l;
                }
            }
        }
        let combos: Vec<Vec<(usize, f64)>> = match solver {
            Solver::Sparse(qr) => qr
                .loops()
                .iter()
                .map(|cycle| {
                    cycle
                        .iter()
                        .filter(|&&(j, _)| loop_of_cut[j] != NONE)
                        .map(|&(j, sign)| (loop_of_cut[j], -sign))
                        .collect()
                })
                .collect(),
            Solver::Dense(_) => Vec::new(),
        };
        Self {
            theta: vec![0.0; nc],
            pred: vec![0.0; nc],
            delta: vec![0.0; nc],
            disp: vec![Isometry3::identity(); nb],
            resid: vec![[0.0; 6]; loops.len()],
            loop_of_joint,
            cycle_rhs: vec![[0.0; 6]; combos.len()],
            combos,
        }
    }

    /// The current joint angles (from the described configuration).
    pub(crate) fn theta(&self) -> &[f64] {
        &self.theta
    }
}

/// Joint `k`'s described geometry.
#[inline]
fn geometry<'a>(model: &Model, lc: &'a LoopClosure, k: usize) -> JointGeometry<'a> {
    JointGeometry {
        kind: model.joints[k].kind,
        axis: &lc.axes[k],
        axis2: &lc.axes2[k],
        point: &lc.points[k],
    }
}

/// Places every body (`D_b`) and joint for the joint coordinates in `work.theta`, sets the
/// joint twists and every loop's residual; returns the largest residual and its loop.
fn place_joints(
    model: &Model,
    lc: &LoopClosure,
    work: &mut Work,
    joints: &mut [JointPlacement],
    screws: &mut [Twist],
) -> (f64, usize) {
    let topo = &model.topology;
    work.disp[topo.root.index()] = Isometry3::identity();
    for &b in topo.order.iter().skip(1) {
        if let Some(e) = topo.edges[b.index()] {
            let j = e.joint.index();
            let theta = &work.theta[topo.coords_of(e.joint)];
            let x = joints::displacement(geometry(model, lc, j), theta, e.sign);
            let mut d = work.disp[e.parent.index()] * x;
            d.rotation = UnitQuaternion::new_normalize(d.rotation.into_inner());
            work.disp[b.index()] = d;
        }
    }
    for (k, joint) in model.joints.iter().enumerate() {
        let d = &work.disp[joint.parent.index()];
        let cs = topo.offsets[k]..topo.offsets[k + 1];
        let (axis, point) = joints::screws(
            geometry(model, lc, k),
            d,
            &work.theta[cs.clone()],
            &mut screws[cs],
        );
        joints[k] = JointPlacement { axis, point };
    }
    let mut worst = 0.0f64;
    let mut worst_loop = 0;
    for (l, lp) in topo.loops.iter().enumerate() {
        let c = lp.cut.index();
        let joint = &model.joints[c];
        let dp = &work.disp[joint.parent.index()];
        let dc = &work.disp[joint.child.index()];
        let pc = dc * lc.points[c];
        let (phi, dpos) = if joint.kind == JointKind::Revolute {
            // NOTE: a revolute joint's point is on its axis, which its motion does not move:
            // the residual as it was before the other kinds (bit for bit).
            let th = work.theta[topo.offsets[c]];
            let qx = UnitQuaternion::from_axis_angle(&lc.axes[c], th);
            let phi = rotation_vector(&(dp.rotation * qx * dc.rotation.inverse()));
            (phi, dp * lc.points[c] - pc)
        } else {
            let x = joints::displacement(
                geometry(model, lc, c),
                &work.theta[topo.coords_of(lp.cut)],
                1.0,
            );
            let m = dp * x;
            let phi = rotation_vector(&(m.rotation * dc.rotation.inverse()));
            (phi, m * lc.points[c] - pc)
        };
        let v = dpos - phi.cross(&pc.coords);
        work.resid[l] = [phi.x, phi.y, phi.z, v.x, v.y, v.z];
        let r = phi.iter().chain(dpos.iter()).fold(0.0f64, |m, x| {
            if m.is_nan() || x.is_nan() {
                f64::NAN
            } else {
                m.max(x.abs())
            }
        });
        if !worst.is_nan() && (r.is_nan() || r > worst) {
            worst = r;
            worst_loop = l;
        }
    }
    (worst, worst_loop)
}

/// What one placement did.
#[derive(Clone, Copy, Debug)]
struct Solved {
    iterations: usize,
    residual: f64,
    /// Largest joint move of the corrector (rad): the predictor's error.
    correction: f64,
}

/// The name of the cut joint of fundamental loop `l` (for messages).
fn cut_name(model: &Model, l: usize) -> String {
    model.topology.loops.get(l).map_or_else(
        || "(none)".to_string(),
        |lp| model.joints[lp.cut.index()].name.clone(),
    )
}

/// What a factorization found: rank, rank needed, reciprocal condition estimate.
#[derive(Clone, Copy, Debug)]
struct Rank {
    rank: usize,
    needed: usize,
    condition: f64,
}

impl Rank {
    /// Rank deficient.
    fn deficient(rank: usize, needed: usize) -> Self {
        Self {
            rank,
            needed,
            condition: 0.0,
        }
    }

    /// Full rank for `model`, but ill-conditioned.
    fn ill(model: &Model, condition: f64) -> Self {
        let needed = model.ncoords().saturating_sub(1);
        Self {
            rank: needed,
            needed,
            condition,
        }
    }
}

/// The singular-configuration error at `q`, naming the joint the factorization found weakest.
fn singular(
    model: &Model,
    work: &Work,
    solver: &Solver,
    q: f64,
    residual: f64,
    found: Rank,
) -> ClosureError {
    let Rank {
        rank,
        needed,
        condition,
    } = found;
    let coord = solver.weakest_joint().unwrap_or(model.drive_coord());
    let joint = model.topology.joint_of_coord(coord).index();
    let cut = match work.loop_of_joint.get(joint) {
        Some(&l) if l != NONE => cut_name(model, l),
        _ => "(none: the joint is in no loop)".to_string(),
    };
    ClosureError::Singular {
        q,
        cut,
        joint: model.joints[joint].name.clone(),
        residual,
        rank,
        needed,
        condition,
    }
}

/// Where Newton starts: from anchors' joint angles `θ`, rates `u` and second derivatives `w`.
#[derive(Clone, Copy, Debug)]
enum Predictor<'a> {
    /// `θ + u Δ + ½ w Δ²` from one anchor (beyond the outermost anchors).
    Taylor(AnchorRef<'a>),
    /// The quintic Hermite interpolant of `θ, u, w` at two anchors (between them).
    Hermite(AnchorRef<'a>, AnchorRef<'a>),
    /// The continuation's step beyond its latest anchor (the second): Taylor to third order,
    /// the third derivative from the change of `w` since the anchor before (the first).
    Extrapolate(AnchorRef<'a>, AnchorRef<'a>),
}

impl Predictor<'_> {
    /// The predictor's joint `j` at `q`, and the anchor nearest to `q` (the reference of the
    /// predictor's step).
    fn at(&self, j: usize, q: f64) -> f64 {
        match *self {
            Predictor::Taylor(a) => {
                let dq = q - a.q;
                a.theta[j] + a.rate[j] * dq + 0.5 * a.accel[j] * dq * dq
            }
            Predictor::Extrapolate(p, a) => {
                let dq = q - a.q;
                let jerk = (a.accel[j] - p.accel[j]) / (a.q - p.q);
                a.theta[j] + dq * (a.rate[j] + dq * (0.5 * a.accel[j] + dq * jerk / 6.0))
            }
            Predictor::Hermite(a, b) => {
                let h = b.q - a.q;
                let s = (q - a.q) / h;
                let (s2, s3) = (s * s, s * s * s);
                let (s4, s5) = (s3 * s, s3 * s2);
                let h0 = 1.0 - 10.0 * s3 + 15.0 * s4 - 6.0 * s5;
                let h1 = s - 6.0 * s3 + 8.0 * s4 - 3.0 * s5;
                let h2 = 0.5 * s2 - 1.5 * s3 + 1.5 * s4 - 0.5 * s5;
                let h3 = 10.0 * s3 - 15.0 * s4 + 6.0 * s5;
                let h4 = -4.0 * s3 + 7.0 * s4 - 3.0 * s5;
                let h5 = 0.5 * s3 - s4 + 0.5 * s5;
                h0 * a.theta[j]
                    + h1 * h * a.rate[j]
                    + h2 * h * h * a.accel[j]
                    + h3 * b.theta[j]
                    + h4 * h * b.rate[j]
                    + h5 * h * h * b.accel[j]
            }
        }
    }

    /// The predicted rotation vector of the spherical joint whose coordinates start at `c`, at
    /// `q`: the same three predictors in the chart re-based at the anchor they start from
    /// ([`joints`] module docs).
    fn rotation_at(&self, c: usize, q: f64) -> Vector3<f64> {
        match *self {
            Predictor::Taylor(a) => {
                let dq = q - a.q;
                let (u, w) = (vec3(a.rate, c), vec3(a.accel, c));
                joints::compose(&(u * dq + w * (0.5 * dq * dq)), &vec3(a.theta, c))
            }
            Predictor::Extrapolate(p, a) => {
                let dq = q - a.q;
                let (u, w) = (vec3(a.rate, c), vec3(a.accel, c));
                // δ''' = ω'' − ½ ω × ω' at δ = 0 (the chart's third derivative).
                let jerk = (w - vec3(p.accel, c)) / (a.q - p.q) - u.cross(&w) * 0.5;
                let d = (u + (w * 0.5 + jerk * (dq / 6.0)) * dq) * dq;
                joints::compose(&d, &vec3(a.theta, c))
            }
            Predictor::Hermite(a, b) => {
                let phi_a = vec3(a.theta, c);
                let (db, db1, db2) = joints::rebase(
                    &phi_a,
                    &vec3(b.theta, c),
                    &vec3(b.rate, c),
                    &vec3(b.accel, c),
                );
                let (ua, wa) = (vec3(a.rate, c), vec3(a.accel, c));
                let h = b.q - a.q;
                let s = (q - a.q) / h;
                let (s2, s3) = (s * s, s * s * s);
                let (s4, s5) = (s3 * s, s3 * s2);
                let h1 = s - 6.0 * s3 + 8.0 * s4 - 3.0 * s5;
                let h2 = 0.5 * s2 - 1.5 * s3 + 1.5 * s4 - 0.5 * s5;
                let h3 = 10.0 * s3 - 15.0 * s4 + 6.0 * s5;
                let h4 = -4.0 * s3 + 7.0 * s4 - 3.0 * s5;
                let h5 = 0.5 * s3 - s4 + 0.5 * s5;
                let d = ua * (h1 * h)
                    + wa * (h2 * h * h)
                    + db * h3
                    + db1 * (h4 * h)
                    + db2 * (h5 * h * h);
                joints::compose(&d, &phi_a)
            }
        }
    }

    fn nearest(&self, q: f64) -> AnchorRef<'_> {
        match *self {
            Predictor::Taylor(a) | Predictor::Extrapolate(_, a) => a,
            Predictor::Hermite(a, b) => {
                if q - a.q <= b.q - q {
                    a
                } else {
                    b
                }
            }
        }
    }
}

/// Newton from the predictor at drive angle `q`: on success `data.closure.theta`, the joint
/// placements and the joint twists are at the closed configuration.
fn newton(
    model: &Model,
    lc: &LoopClosure,
    data: &mut Data,
    pred: Predictor<'_>,
    q: f64,
) -> Result<Solved, ClosureError> {
    newton_capped(model, lc, data, pred, q, MAX_NEWTON_ITERATIONS)
}

/// [`newton`] with at most `cap` iterations.
fn newton_capped(
    model: &Model,
    lc: &LoopClosure,
    data: &mut Data,
    pred: Predictor<'_>,
    q: f64,
    cap: usize,
) -> Result<Solved, ClosureError> {
    let Data {
        placement,
        screws,
        work: solver,
        closure: cw,
        ..
    } = data;
    let drive = model.drive_coord();
    let near = pred.nearest(q);
    let mut step = 0.0f64;
    let offsets = &model.topology.offsets;
    for (k, joint) in model.joints.iter().enumerate() {
        let c0 = offsets[k];
        if joint.kind == JointKind::Spherical {
            let r = pred.rotation_at(c0, q);
            cw.pred[c0..c0 + 3].copy_from_slice(r.as_slice());
            cw.theta[c0..c0 + 3].copy_from_slice(r.as_slice());
            step = step.max(joints::distance(&r, &vec3(near.theta, c0)));
            continue;
        }
        for j in c0..offsets[k + 1] {
            let p = if j == drive {
                q - lc.drive_angle
            } else {
                pred.at(j, q)
            };
            cw.pred[j] = p;
            cw.theta[j] = p;
            step = step.max((p - near.theta[j]).abs());
        }
    }
    let allowed = BRANCH_RATIO * step + BRANCH_FLOOR;
    let inv_len = 1.0 / model.length_scale;
    let mut first = (0.0, 0);
    let mut correction = 0.0f64;
    let mut it = 0;
    let mut previous = f64::INFINITY;
    loop {
        let (worst, wl) = place_joints(model, lc, cw, &mut placement.joints, screws);
        if it == 0 {
            first = (worst, wl);
        }
        if worst <= CLOSURE_TOLERANCE {
            return Ok(Solved {
                iterations: it,
                residual: worst,
                correction,
            });
        }
        let stagnates = it >= 2 && worst > STAGNATION_RATIO * previous;
        previous = worst;
        if it >= cap || stagnates || !worst.is_finite() {
            return Err(ClosureError::NoConvergence {
                q,
                cut: cut_name(model, wl),
                residual: worst,
                iterations: it,
            });
        }
        let condition = match solver {
            Solver::Dense(w) => {
                if let Err(e) = w.factor(model, screws) {
                    return Err(singular(
                        model,
                        cw,
                        solver,
                        q,
                        worst,
                        Rank::deficient(e.rank, e.needed),
                    ));
                }
                let c = w.condition();
                if c >= MIN_CONDITION {
                    w.rhs_loops(model, &cw.resid);
                    w.solve_into(model, &mut cw.delta, 0.0);
                }
                c
            }
            Solver::Sparse(w) => {
                let r = w.factor(model, screws);
                if r.rank < r.cols {
                    return Err(singular(
                        model,
                        cw,
                        solver,
                        q,
                        worst,
                        Rank::deficient(r.rank, r.cols),
                    ));
                }
                let c = w.gap.0;
                if c >= MIN_CONDITION {
                    for (rhs, combo) in cw.cycle_rhs.iter_mut().zip(&cw.combos) {
                        *rhs = [0.0; 6];
                        for &(l, coef) in combo {
                            for (x, y) in rhs.iter_mut().zip(&cw.resid[l]) {
                                *x += coef * y;
                            }
                        }
                    }
                    let rhs = &cw.cycle_rhs;
                    let scaled = |l: usize, r: usize| rhs[l][r] * if r < 3 { 1.0 } else { inv_len };
                    if let Err((rank, needed)) =
                        w.solve_with(model, screws, &scaled, &mut cw.delta, 0.0)
                    {
                        return Err(singular(
                            model,
                            cw,
                            solver,
                            q,
                            worst,
                            Rank::deficient(rank, needed),
                        ));
                    }
                }
                c
            }
        };
        if condition < MIN_CONDITION {
            return Err(singular(
                model,
                cw,
                solver,
                q,
                worst,
                Rank::ill(model, condition),
            ));
        }
        correction = 0.0;
        for (k, joint) in model.joints.iter().enumerate() {
            let c0 = offsets[k];
            if joint.kind == JointKind::Spherical {
                let phi = joints::compose(&vec3(&cw.delta, c0), &vec3(&cw.theta, c0));
                cw.theta[c0..c0 + 3].copy_from_slice(phi.as_slice());
                correction = correction.max(joints::distance(&phi, &vec3(&cw.pred, c0)));
                continue;
            }
            for j in c0..offsets[k + 1] {
                cw.theta[j] += cw.delta[j];
                correction = correction.max((cw.theta[j] - cw.pred[j]).abs());
            }
        }
        if !correction.is_finite() {
            return Err(ClosureError::NoConvergence {
                q,
                cut: cut_name(model, wl),
                residual: worst,
                iterations: it + 1,
            });
        }
        if correction > allowed {
            return Err(ClosureError::BranchChange {
                q,
                cut: cut_name(model, first.1),
                residual: first.0,
                what: format!(
                    "the corrector moved the joints by {correction:.3e} rad from the predictor, \
                     whose step from the anchor at q = {} rad was {step:.3e} rad",
                    near.q
                ),
            });
        }
        it += 1;
    }
}

/// Sets the body poses and inertias from the displacements of the last placement.
fn finish(model: &Model, lc: &LoopClosure, data: &mut Data, q: f64, solved: &Solved) {
    for (k, d) in data.closure.disp.iter().enumerate() {
        data.placement.poses[k] =
            Isometry3::from_parts(Translation3::from((d * lc.coms[k]).coords), d.rotation);
    }
    set_inertias(model, data);
    data.q = q;
    data.position_residual = solved.residual;
    data.closure_iterations = solved.iterations;
}

/// The rates' singular error as a closure error naming the loop.
fn rates_error(model: &Model, data: &Data, q: f64, e: KinematicsError) -> ClosureError {
    match e {
        KinematicsError::Singular { rank, needed, .. } => singular(
            model,
            &data.closure,
            &data.work,
            q,
            data.position_residual,
            Rank::deficient(rank, needed),
        ),
        KinematicsError::Closure(c) => c,
        other => ClosureError::Limit {
            q,
            what: other.to_string(),
        },
    }
}

/// The relative tolerance on the anchors' rates under which a model's joint rates count as
/// constant ([`constant_rates`]): the rounding of the rate solves, which grows with their
/// condition towards a singular end (the triple-SLE's file: 4.9e-13 over 46 anchors up to its
/// flat position), with margin. A varying rate differs by orders of magnitude more.
pub const CONSTANT_RATE_TOLERANCE: f64 = 1e-10;

/// The tolerance on the anchors' second derivatives `w = d²θ/dq²` (rad/rad²) under which they
/// count as zero ([`constant_rates`]): their solve's rounding (the triple-SLE's file: 7.6e-11
/// near its flat position), with margin; a linkage whose rates vary has `w` of order one.
pub const CONSTANT_RATE_ACCEL_TOLERANCE: f64 = 1e-8;

/// The joint-rate ratios `u_j = dθ_j/dq` of a model placed by loop closure when they are the
/// same at every anchor of its continuation (within [`CONSTANT_RATE_TOLERANCE`]) and every
/// second derivative `w_j` vanishes there (within [`CONSTANT_RATE_ACCEL_TOLERANCE`]), i.e. the joint angles are linear in the drive angle
/// over the continuation's reach (the triple-SLE, a planar lazy-tongs mast); those of the first
/// anchor. `None` for a closed-form model, fewer than two anchors, or rates that vary.
/// [`super::ConstantRates`] then evaluates the model without solving the loop equations for
/// the rates (and checks their residual there at every evaluation).
pub fn constant_rates(model: &Model) -> Option<Vec<f64>> {
    let lc = model.loop_closure()?;
    let (nj, anchors) = (model.ncoords(), &lc.anchors);
    if anchors.q.len() < 2 {
        return None;
    }
    let first = anchors.get(0, nj).rate;
    let tol = CONSTANT_RATE_TOLERANCE;
    let constant = (0..anchors.q.len()).all(|k| {
        let a = anchors.get(k, nj);
        a.rate
            .iter()
            .zip(first)
            .all(|(u, u0)| (u - u0).abs() <= tol * (1.0 + u0.abs()))
            && a.accel
                .iter()
                .all(|w| w.abs() <= CONSTANT_RATE_ACCEL_TOLERANCE)
    });
    constant.then(|| first.to_vec())
}

/// Places the mechanism at `q` (`[min, max]`) from the anchor nearest to it; returns that
/// anchor's index. Sets the placement, joint twists and inertias of `data`.
pub(crate) fn place(
    model: &Model,
    lc: &LoopClosure,
    data: &mut Data,
    q: f64,
) -> Result<usize, KinematicsError> {
    let range = &model.drive_range;
    if !(q >= range.min && q <= range.max) {
        return Err(KinematicsError::OutOfRange {
            symbol: range.symbol,
            value: q,
            range: range.describe(),
        });
    }
    for (stop, beyond) in [(&lc.above, 1.0), (&lc.below, -1.0)] {
        if let Some(s) = stop
            && (q - s.q) * beyond > 0.0
        {
            return Err(ClosureError::Unreachable {
                q,
                stop_q: s.q,
                stop: Box::new(s.error.clone()),
            }
            .into());
        }
    }
    let nj = model.ncoords();
    let anchors = &lc.anchors;
    let above = anchors.q.partition_point(|&a| a < q);
    let pred = if above == 0 {
        Predictor::Taylor(anchors.get(0, nj))
    } else if above == anchors.q.len() {
        Predictor::Taylor(anchors.get(above - 1, nj))
    } else {
        Predictor::Hermite(anchors.get(above - 1, nj), anchors.get(above, nj))
    };
    let solved = newton(model, lc, data, pred, q)?;
    finish(model, lc, data, q, &solved);
    Ok(anchors.nearest(q))
}

/// [`super::update`] for a model placed by loop closure: placement, rates, and the checks on
/// them (condition, rates turning round against the anchor's).
pub(crate) fn update(
    model: &Model,
    lc: &LoopClosure,
    data: &mut Data,
    q: f64,
) -> Result<(), KinematicsError> {
    let k = place(model, lc, data, q)?;
    solve_rates(model, data).map_err(|e| rates_error(model, data, q, e))?;
    check_rates(model, data, lc.anchors.get(k, model.ncoords()).rate, q)?;
    Ok(())
}

/// The checks after the rates: the condition of their factorization and their direction
/// against the anchor's.
fn check_rates(
    model: &Model,
    data: &Data,
    anchor_rate: &[f64],
    q: f64,
) -> Result<f64, ClosureError> {
    let condition = data.work.condition();
    if condition < MIN_CONDITION {
        return Err(singular(
            model,
            &data.closure,
            &data.work,
            q,
            data.position_residual,
            Rank::ill(model, condition),
        ));
    }
    let dot: f64 = anchor_rate
        .iter()
        .zip(&data.rate_ratios)
        .map(|(a, b)| a * b)
        .sum();
    if dot.is_nan() || dot <= 0.0 {
        return Err(ClosureError::BranchChange {
            q,
            cut: cut_name(model, 0),
            residual: data.position_residual,
            what: format!(
                "the rates per unit drive turned round against the anchor's (dot product {dot:.3e})"
            ),
        });
    }
    Ok(condition)
}

/// An anchor being computed: its configuration, rates and condition estimate.
#[derive(Clone, Debug)]
struct Owned {
    q: f64,
    theta: Vec<f64>,
    rate: Vec<f64>,
    accel: Vec<f64>,
    condition: f64,
}

impl Owned {
    fn as_ref(&self) -> AnchorRef<'_> {
        AnchorRef {
            q: self.q,
            theta: &self.theta,
            rate: &self.rate,
            accel: &self.accel,
        }
    }
}

/// Solves at `t` from `from` (Taylor predictor) and computes the rates there, then solves at the
/// midpoint from the Hermite interpolant of the two. Returns the new anchor and the
/// interpolant's error at the midpoint (rad, largest joint), which bounds the predictor error of
/// every evaluation between the two anchors.
fn attempt(
    model: &Model,
    lc: &LoopClosure,
    data: &mut Data,
    before: Option<&Owned>,
    from: &Owned,
    t: f64,
) -> Result<(Owned, f64), ClosureError> {
    let pred = match before {
        Some(p) => Predictor::Extrapolate(p.as_ref(), from.as_ref()),
        None => Predictor::Taylor(from.as_ref()),
    };
    let solved = newton(model, lc, data, pred, t)?;
    finish(model, lc, data, t, &solved);
    solve_rates(model, data).map_err(|e| rates_error(model, data, t, e))?;
    let condition = check_rates(model, data, &from.rate, t)?;
    let b = Owned {
        q: t,
        theta: data.closure.theta().to_vec(),
        rate: data.rate_ratios.clone(),
        accel: data.accel_bias.clone(),
        condition,
    };
    let (lo, hi) = if from.q < t { (from, &b) } else { (&b, from) };
    let mid = 0.5 * (from.q + t);
    let at_mid = newton(
        model,
        lc,
        data,
        Predictor::Hermite(lo.as_ref(), hi.as_ref()),
        mid,
    )?;
    Ok((b, at_mid.correction))
}

/// The condition estimate at `q` from the anchors around it in `near` (ascending or
/// descending), or the failure there.
fn condition_at(
    model: &Model,
    lc: &LoopClosure,
    data: &mut Data,
    near: &[&Owned; 3],
    q: f64,
) -> Result<f64, ClosureError> {
    let mut sorted = *near;
    sorted.sort_by(|x, y| x.q.total_cmp(&y.q));
    let pair = if q <= sorted[1].q {
        (sorted[0], sorted[1])
    } else {
        (sorted[1], sorted[2])
    };
    let pred = Predictor::Hermite(pair.0.as_ref(), pair.1.as_ref());
    let solved = newton(model, lc, data, pred, q)?;
    finish(model, lc, data, q, &solved);
    solve_rates(model, data).map_err(|e| rates_error(model, data, q, e))?;
    check_rates(model, data, pred.nearest(q).rate, q)
}

/// Whether the middle anchor's condition estimate is a local minimum below [`WATCH_CONDITION`].
fn is_dip(trio: &[&Owned; 3]) -> bool {
    let [prev, mid, last] = trio;
    mid.condition < prev.condition
        && mid.condition <= last.condition
        && mid.condition < WATCH_CONDITION
}

/// Looks for a singular configuration the path crosses near the middle one of the three latest
/// anchors when its condition estimate is a local minimum (see [`WATCH_CONDITION`]): a
/// golden-section search of the estimate over the bracket of its neighbours. Returns where the
/// path must stop and why.
fn crossing(model: &Model, lc: &LoopClosure, data: &mut Data, trio: [&Owned; 3]) -> Option<Stop> {
    let [prev, _, last] = trio;
    let (mut lo, mut hi) = (prev.q.min(last.q), prev.q.max(last.q));
    let mut f = |x: f64| match condition_at(model, lc, data, &trio, x) {
        Ok(c) => (c, None),
        Err(e) => (0.0, Some(e)),
    };
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let mut x1 = hi - g * (hi - lo);
    let mut x2 = lo + g * (hi - lo);
    let (mut f1, mut e1) = f(x1);
    let (mut f2, mut e2) = f(x2);
    for _ in 0..SEARCH_ITERATIONS {
        if f1 < MIN_CONDITION || f2 < MIN_CONDITION {
            break;
        }
        if f1 <= f2 {
            hi = x2;
            (x2, f2, e2) = (x1, f1, e1);
            x1 = hi - g * (hi - lo);
            (f1, e1) = f(x1);
        } else {
            lo = x1;
            (x1, f1, e1) = (x2, f2, e2);
            x2 = lo + g * (hi - lo);
            (f2, e2) = f(x2);
        }
    }
    let (x, fx, ex) = if f1 <= f2 { (x1, f1, e1) } else { (x2, f2, e2) };
    if fx >= MIN_CONDITION {
        return None;
    }
    let error = ex.unwrap_or_else(|| {
        singular(
            model,
            &data.closure,
            &data.work,
            x,
            data.position_residual,
            Rank::ill(model, fx),
        )
    });
    Some(Stop { q: x, error })
}

/// Continuation from `start` in direction `dir` (±1) to the end of the drive range: the anchors
/// in order of distance from the start, and where and why it stopped short, if it did.
fn follow_one(
    model: &Model,
    lc: &LoopClosure,
    data: &mut Data,
    start: &Owned,
    dir: f64,
    budget: usize,
) -> (Vec<Owned>, Option<Stop>) {
    let range = model.drive_range;
    let width = range.max - range.min;
    let (max_step, min_step) = (width * MAX_STEP_FRACTION, width * MIN_STEP_FRACTION);
    let mut h = max_step;
    let mut out: Vec<Owned> = Vec::new();
    let mut searches = 0;
    // A step right after a shortened one is not lengthened (no oscillation at a hard place).
    let mut shortened = false;
    loop {
        let a = out.last().unwrap_or(start);
        let remaining = if dir > 0.0 {
            range.max - a.q
        } else {
            a.q - range.min
        };
        if remaining <= width * END_FRACTION {
            return (out, None);
        }
        let step = h.min(0.5 * remaining);
        let t = a.q + dir * step;
        if out.len() >= budget {
            let what = format!("{budget} anchors in this direction (the limit for this size)");
            return (
                out,
                Some(Stop {
                    q: t,
                    error: ClosureError::Limit { q: t, what },
                }),
            );
        }
        let can_halve = 0.5 * step >= min_step;
        // The interpolation error grows like the sixth power of the step: the next step aims at
        // 0.9 of the tolerance, between a quarter and twice this one.
        let resize = |err: f64| (0.9 * (STEP_TOLERANCE / err).powf(1.0 / 6.0)).clamp(0.25, 2.0);
        let before = match out.len() {
            0 => None,
            1 => Some(start),
            n => Some(&out[n - 2]),
        };
        let r = attempt(model, lc, data, before, a, t);
        match r {
            Ok((_, err)) if err > STEP_TOLERANCE && can_halve => {
                h = step * resize(err).min(0.5);
                shortened = true;
            }
            Ok((b, err)) => {
                out.push(b);
                let factor = resize(err);
                h = (step * if shortened { factor.min(1.0) } else { factor }).min(max_step);
                shortened = false;
                let n = out.len();
                let trio = match n {
                    0 | 1 => None,
                    2 => Some([start, &out[0], &out[1]]),
                    _ => Some([&out[n - 3], &out[n - 2], &out[n - 1]]),
                };
                if let Some(trio) = trio
                    && searches < MAX_SEARCHES
                    && is_dip(&trio)
                {
                    searches += 1;
                    let trio = trio.map(Owned::clone);
                    if let Some(stop) = crossing(model, lc, data, [&trio[0], &trio[1], &trio[2]]) {
                        out.retain(|b| (b.q - stop.q) * dir < 0.0);
                        return (out, Some(stop));
                    }
                }
            }
            Err(_) if can_halve => {
                h = 0.5 * step;
                shortened = true;
            }
            Err(error) => return (out, Some(Stop { q: t, error })),
        }
    }
}

/// Computes the anchors of a model placed by loop closure (its continuation, see the module
/// docs) and stores them in the model. Never fails: where the continuation stops is recorded
/// and reported by every placement beyond it. Called once by the model's builder.
pub(crate) fn follow(model: &mut Model) {
    let Some(base) = model.loop_closure().cloned() else {
        return;
    };
    let nj = model.ncoords();
    let q0 = base.drive_angle;
    let mut data = Data::new(model);
    let zero = Owned {
        q: q0,
        theta: vec![0.0; nj],
        rate: vec![0.0; nj],
        accel: vec![0.0; nj],
        condition: 1.0,
    };
    let mut lc = base.clone();
    let described = newton(
        model,
        &base,
        &mut data,
        Predictor::Taylor(zero.as_ref()),
        q0,
    )
    .and_then(|solved| {
        finish(model, &base, &mut data, q0, &solved);
        solve_rates(model, &mut data).map_err(|e| rates_error(model, &data, q0, e))?;
        // The described configuration's rates are compared with themselves: only the
        // condition is checked.
        let rate = data.rate_ratios.clone();
        let condition = check_rates(model, &data, &rate, q0)?;
        Ok(Owned {
            q: q0,
            theta: vec![0.0; nj],
            rate,
            accel: data.accel_bias.clone(),
            condition,
        })
    });
    let start = match described {
        Ok(s) => s,
        Err(error) => {
            let stop = Stop { q: q0, error };
            lc.below = Some(stop.clone());
            lc.above = Some(stop);
            model.set_loop_closure(lc);
            return;
        }
    };
    let budget = (MAX_ANCHORS.min(ANCHOR_VALUE_BUDGET / (3 * nj.max(1))) / 2).max(1);
    let (down, below) = follow_one(model, &base, &mut data, &start, -1.0, budget);
    let (up, above) = follow_one(model, &base, &mut data, &start, 1.0, budget);
    let mut anchors = Anchors::default();
    for a in down.iter().rev().chain(std::iter::once(&start)).chain(&up) {
        anchors.push(a.q, &a.theta, &a.rate, &a.accel);
    }
    lc.anchors = anchors;
    lc.below = below;
    lc.above = above;
    model.set_loop_closure(lc);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::graph::{BodyId, JointId};
    use crate::mechanisms::assembly::{self, Assembly, AssemblyBody, AssemblyJoint};
    use crate::model::Placer;
    use nalgebra::{Matrix3, Point3};

    /// A planar four-bar (ground pivots (0, 0) and (1, 0), crank 0.3, coupler 1, rocker 0.8)
    /// driven at its rocker, assembled at rocker angle 1.9 rad.
    fn four_bar() -> Model {
        let psi = 1.9f64;
        let (a, b, c) = (0.3, 1.0, 0.8);
        let pd = Vector3::new(1.0, 0.0, 0.0);
        let pc = pd + Vector3::new(psi.cos(), psi.sin(), 0.0) * c;
        let r = pc.norm();
        let x = (a * a - b * b + r * r) / (2.0 * r);
        let e = pc / r;
        let pb = e * x + Vector3::z().cross(&e) * (a * a - x * x).sqrt();
        let body = |name: &str, com: Vector3<f64>| AssemblyBody {
            name: name.into(),
            mass: 1.0,
            com: Point3::from(com),
            inertia: Matrix3::identity() * 0.01,
        };
        let joint = |name: &str, p: u32, ch: u32, at: Vector3<f64>| AssemblyJoint {
            name: name.into(),
            parent: BodyId(p),
            child: BodyId(ch),
            point: Point3::from(at),
            axis: Vector3::z_axis(),
            kind: crate::graph::JointKind::Revolute,
            axis2: None,
        };
        assembly::build(&Assembly {
            name: "FourBar".into(),
            bodies: vec![
                body("ground", Vector3::zeros()),
                body("crank", pb / 2.0),
                body("coupler", (pb + pc) / 2.0),
                body("rocker", (pc + pd) / 2.0),
            ],
            joints: vec![
                joint("D", 0, 3, pd),
                joint("A", 0, 1, Vector3::zeros()),
                joint("B", 1, 2, pb),
                joint("C", 2, 3, pc),
            ],
            fixed: BodyId(0),
            drive: JointId(0),
            drive_angle: psi,
            min: 1.6,
            max: 2.3,
            gravity: Vector3::zeros(),
        })
        .unwrap()
    }

    fn closure_of(m: &Model) -> &LoopClosure {
        match m.placer() {
            Placer::Closure(lc) => lc,
            Placer::ClosedForm(_) => panic!("a loop-closure model"),
        }
    }

    /// The anchor at the described configuration, with its rates and accelerations negated.
    fn reversed(m: &Model, d: &mut Data) -> Owned {
        let lc = closure_of(m);
        update(m, lc, d, lc.drive_angle).unwrap();
        Owned {
            q: lc.drive_angle,
            theta: d.joint_angles().to_vec(),
            rate: d.rate_ratios.iter().map(|x| -x).collect(),
            accel: d.accel_bias.iter().map(|x| -x).collect(),
            condition: 1.0,
        }
    }

    #[test]
    fn a_corrector_far_from_its_predictor_is_a_branch_change() {
        let m = four_bar();
        let lc = closure_of(&m);
        let mut d = Data::new(&m);
        let wrong = reversed(&m, &mut d);
        let e = newton(&m, lc, &mut d, Predictor::Taylor(wrong.as_ref()), 1.95).unwrap_err();
        let ClosureError::BranchChange { q, cut, what, .. } = &e else {
            panic!("{e:?}");
        };
        assert_eq!(*q, 1.95);
        assert!(
            m.joint_id(cut).is_some() && what.contains("corrector"),
            "{e}"
        );
    }

    #[test]
    fn rates_turning_round_are_a_branch_change() {
        let m = four_bar();
        let lc = closure_of(&m);
        let mut d = Data::new(&m);
        let wrong = reversed(&m, &mut d);
        let q = wrong.q;
        let solved = newton(&m, lc, &mut d, Predictor::Taylor(wrong.as_ref()), q).unwrap();
        assert_eq!(solved.iterations, 0);
        finish(&m, lc, &mut d, q, &solved);
        solve_rates(&m, &mut d).unwrap();
        let e = check_rates(&m, &d, &wrong.rate, q).unwrap_err();
        assert!(
            matches!(&e, ClosureError::BranchChange { what, .. } if what.contains("turned round")),
            "{e:?}"
        );
    }

    #[test]
    fn the_iteration_cap_is_an_error_naming_the_loop() {
        let m = four_bar();
        let lc = closure_of(&m);
        let mut d = Data::new(&m);
        // Taylor from the described configuration 0.15 rad away needs more than one step.
        let a = lc
            .anchors
            .get(lc.anchors.nearest(lc.drive_angle), m.njoints());
        let e = newton_capped(&m, lc, &mut d, Predictor::Taylor(a), 2.05, 1).unwrap_err();
        let ClosureError::NoConvergence {
            iterations,
            residual,
            cut,
            ..
        } = &e
        else {
            panic!("{e:?}");
        };
        assert_eq!(*iterations, 1);
        assert!(*residual > CLOSURE_TOLERANCE && m.joint_id(cut).is_some());
        // With the cap of the engine the same start converges.
        let solved = newton(&m, lc, &mut d, Predictor::Taylor(a), 2.05).unwrap();
        assert!(solved.iterations > 1);
        assert!(solved.residual <= CLOSURE_TOLERANCE);
    }

    #[test]
    fn hermite_predictor_reproduces_its_anchors() {
        let m = four_bar();
        let lc = closure_of(&m);
        let n = m.njoints();
        let (a, b) = (lc.anchors.get(3, n), lc.anchors.get(4, n));
        let p = Predictor::Hermite(a, b);
        for j in 0..n {
            assert_eq!(p.at(j, a.q), a.theta[j]);
            assert_eq!(p.at(j, b.q), b.theta[j]);
        }
    }

    /// The sparse solver's cycles are combinations of the fundamental loops: Newton's step with
    /// either solver is the same (the double hoop's one sector, forced sparse).
    #[test]
    fn sparse_and_dense_closure_steps_agree() {
        use crate::kinematics::{self, Solver};
        use crate::mechanisms::double_hoop::{self, DoubleHoopParams, Part};
        let p = DoubleHoopParams::default();
        let closed = double_hoop::build_part(&p, Part::TwoSectors).unwrap();
        let mut d = Data::new(&closed);
        kinematics::update(&closed, &mut d, 0.5).unwrap();
        let m = assembly::build(&Assembly::from_model(&closed, &d, 0.0, p.phi)).unwrap();
        let lc = closure_of(&m);
        let a = lc.anchors.get(lc.anchors.nearest(0.5), m.njoints());
        let mut dense = Data::with_solver(&m, Solver::DenseQr);
        let mut sparse = Data::with_solver(&m, Solver::SparseQr);
        for q in [0.52, 0.6] {
            let sd = newton(&m, lc, &mut dense, Predictor::Taylor(a), q).unwrap();
            let ss = newton(&m, lc, &mut sparse, Predictor::Taylor(a), q).unwrap();
            assert_eq!(sd.iterations, ss.iterations);
            for (x, y) in dense.joint_angles().iter().zip(sparse.joint_angles()) {
                assert!((x - y).abs() <= 1e-12, "{x} {y}");
            }
        }
    }
}
