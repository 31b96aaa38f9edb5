//! The immutable data of a mechanism placed by loop closure ([`LoopClosure`]) and the failures of
//! that placement ([`ClosureError`]). The solver itself is [`crate::kinematics::closure`].

use nalgebra::{Point3, Unit, Vector3};

/// A mechanism's described configuration and the anchors of its continuation: what
/// [`crate::kinematics::closure`] needs to place it at any drive angle, deterministically.
///
/// Every joint coordinate `θ_j` is measured from the described configuration (where all are
/// zero but the drive's, which is `q − drive_angle`). An anchor is a drive angle `q_k` at which
/// the configuration was found by continuation from the described one when the model was built,
/// with its joint coordinates `θ(q_k)`, rates `u = dθ/dq` and second derivatives `w = d²θ/dq²`
/// (for a spherical joint: its rotation vector, and its angular velocity along its first body's
/// axes per unit drive rate and that one's derivative, [`crate::kinematics::closure`]).
#[derive(Clone, PartialEq)]
pub struct LoopClosure {
    /// Unit direction of every joint axis in the described configuration (world frame).
    pub(crate) axes: Vec<Unit<Vector3<f64>>>,
    /// Every joint's second axis in the described configuration (world frame): a universal
    /// joint's `axis2`; the first axis for the other kinds.
    pub(crate) axes2: Vec<Unit<Vector3<f64>>>,
    /// A point on every joint axis in the described configuration (m, world frame).
    pub(crate) points: Vec<Point3<f64>>,
    /// Every body's centre of mass in the described configuration (m, world frame).
    pub(crate) coms: Vec<Point3<f64>>,
    /// The drive angle of the described configuration (rad).
    pub(crate) drive_angle: f64,
    /// Anchors sorted by drive angle (the described configuration is one of them).
    pub(crate) anchors: Anchors,
    /// Why the continuation stopped below the lowest anchor, if it did before the range's end.
    pub(crate) below: Option<Stop>,
    /// Why the continuation stopped above the highest anchor, if it did before the range's end.
    pub(crate) above: Option<Stop>,
}

impl std::fmt::Debug for LoopClosure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let q = &self.anchors.q;
        f.debug_struct("LoopClosure")
            .field("joints", &self.axes.len())
            .field("drive_angle", &self.drive_angle)
            .field("anchors", &q.len())
            .field("anchored", &(q.first(), q.last()))
            .field("below", &self.below)
            .field("above", &self.above)
            .finish()
    }
}

/// Where and why the continuation stopped.
#[derive(Clone, Debug, PartialEq)]
pub struct Stop {
    /// The drive angle it could not reach or pass (rad).
    pub q: f64,
    /// The failure there.
    pub error: ClosureError,
}

/// Anchors of a continuation, flat: anchor `k` has drive angle `q[k]` and joint values
/// `theta[k * n..(k + 1) * n]` (likewise `rate`, `accel`) for `n` joints.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Anchors {
    pub q: Vec<f64>,
    pub theta: Vec<f64>,
    pub rate: Vec<f64>,
    pub accel: Vec<f64>,
}

/// One anchor, borrowed.
#[derive(Clone, Copy, Debug)]
pub(crate) struct AnchorRef<'a> {
    pub q: f64,
    pub theta: &'a [f64],
    pub rate: &'a [f64],
    pub accel: &'a [f64],
}

impl Anchors {
    pub fn get(&self, k: usize, n: usize) -> AnchorRef<'_> {
        AnchorRef {
            q: self.q[k],
            theta: &self.theta[k * n..(k + 1) * n],
            rate: &self.rate[k * n..(k + 1) * n],
            accel: &self.accel[k * n..(k + 1) * n],
        }
    }

    pub fn push(&mut self, q: f64, theta: &[f64], rate: &[f64], accel: &[f64]) {
        self.q.push(q);
        self.theta.extend_from_slice(theta);
        self.rate.extend_from_slice(rate);
        self.accel.extend_from_slice(accel);
    }

    /// The anchor nearest to `q` (the lower one on a tie): a function of `q` alone.
    pub fn nearest(&self, q: f64) -> usize {
        let above = self.q.partition_point(|&a| a < q);
        match (above.checked_sub(1), self.q.get(above)) {
            (None, _) => 0,
            (Some(below), Some(&next)) if next - q < q - self.q[below] => above,
            (Some(below), _) => below,
        }
    }
}

impl LoopClosure {
    /// A closure from the described configuration whose only anchor is that configuration
    /// (joint angles zero, rates not known yet: zero). The continuation
    /// ([`crate::kinematics::closure::follow`]) replaces the anchors.
    pub(crate) fn new(
        axes: Vec<Unit<Vector3<f64>>>,
        axes2: Vec<Unit<Vector3<f64>>>,
        points: Vec<Point3<f64>>,
        coms: Vec<Point3<f64>>,
        drive_angle: f64,
        ncoords: usize,
    ) -> Self {
        let zeros = vec![0.0; ncoords];
        let mut anchors = Anchors::default();
        anchors.push(drive_angle, &zeros, &zeros, &zeros);
        Self {
            axes,
            axes2,
            points,
            coms,
            drive_angle,
            anchors,
            below: None,
            above: None,
        }
    }

    /// The drive angle of the described configuration (rad).
    pub fn drive_angle(&self) -> f64 {
        self.drive_angle
    }

    /// The drive angles of the anchors, ascending.
    pub fn anchor_angles(&self) -> &[f64] {
        &self.anchors.q
    }

    /// Where the continuation stopped short of the drive range's lower and upper ends, and why.
    pub fn stops(&self) -> (Option<&Stop>, Option<&Stop>) {
        (self.below.as_ref(), self.above.as_ref())
    }
}

/// A failure of the loop-closure placement. Every variant names the drive angle, the loop (by its
/// cut joint, the joint left out of the spanning tree that closes it) and the closure residual
/// there (the largest over all loops of the cut joints' rotation mismatch in rad and position
/// mismatch in m).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ClosureError {
    /// Newton's iteration did not reach the closure tolerance within its iteration limit.
    #[error(
        "loop closure did not converge at q = {q} rad: the loop of cut joint {cut} keeps a residual of {residual:.3e} after {iterations} Newton iterations"
    )]
    NoConvergence {
        /// Drive angle (rad).
        q: f64,
        /// Cut joint of the loop with the largest residual.
        cut: String,
        /// Its residual (m and rad).
        residual: f64,
        /// Newton iterations done.
        iterations: usize,
    },
    /// The loop equations are singular or too ill-conditioned there to place the mechanism.
    #[error(
        "singular configuration at q = {q} rad: joint {joint} (in the loop of cut joint {cut}) is not determined by the loop equations (rank {rank} of {needed} needed, condition {condition:.1e}); closure residual {residual:.3e}"
    )]
    Singular {
        /// Drive angle (rad).
        q: f64,
        /// Cut joint of a loop holding the undetermined joint.
        cut: String,
        /// The first joint the factorization found undetermined (or the worst conditioned).
        joint: String,
        /// Closure residual there (m and rad).
        residual: f64,
        /// Numerical rank found.
        rank: usize,
        /// Rank needed (joints − 1).
        needed: usize,
        /// Smallest relative pivot of the factorization (0 when rank deficient).
        condition: f64,
    },
    /// The corrector moved far from the predictor: it landed on another assembly mode, or the
    /// rates turned round (a branch change).
    #[error(
        "branch change at q = {q} rad: {what} (loop of cut joint {cut}, residual {residual:.3e})"
    )]
    BranchChange {
        /// Drive angle (rad).
        q: f64,
        /// Cut joint of the loop with the largest residual at the predictor.
        cut: String,
        /// That residual (m and rad).
        residual: f64,
        /// What was seen, in words with the figures.
        what: String,
    },
    /// A work limit of the continuation was reached (the limits of
    /// [`crate::kinematics::closure`]).
    #[error("the continuation from the described configuration stops at q = {q} rad: {what}")]
    Limit {
        /// Drive angle (rad) it would have gone to next.
        q: f64,
        /// Which limit, with its value.
        what: String,
    },
    /// The drive angle lies beyond a point where the continuation from the described
    /// configuration stopped.
    #[error(
        "q = {q} rad cannot be reached from the described configuration: the motion stops at q = {} rad ({stop})",
        stop_q
    )]
    Unreachable {
        /// Drive angle asked for (rad).
        q: f64,
        /// Where the continuation stopped (rad).
        stop_q: f64,
        /// Why (names that loop and its residual).
        stop: Box<ClosureError>,
    },
}
