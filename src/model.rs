//! The immutable [`Model`] of a mechanism and its [`Data`] workspace (the Pinocchio split).
//!
//! A model is the graph (bodies, joints, fixed body, drive joint, loops), the mass properties,
//! gravity, and how the mechanism is placed at a drive angle `q` (every body's centre-of-mass
//! frame and every joint axis, in the world frame), its [`Placer`]: either a closed-form
//! [`Geometry`] (the built-in mechanisms) or a [`LoopClosure`], the described configuration and
//! the continuation anchors that [`crate::kinematics::closure`] solves the loop-closure equations
//! from (any mechanism, e.g. from a mechanism file).
//! Everything that changes with the configuration lives in [`Data`].

use crate::graph::{Body, BodyId, GraphError, Joint, JointId, Topology};
use crate::screw::{SpatialInertia, Twist};
use nalgebra::{Isometry3, Point3, Unit, Vector3};
use std::fmt;
use std::sync::Arc;

mod closure;

pub(crate) use closure::{AnchorRef, Anchors};
pub use closure::{ClosureError, LoopClosure, Stop};

/// A joint axis at the current configuration, world frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointPlacement {
    /// Unit direction of the axis; positive rotation of the child relative to the parent about it.
    pub axis: Unit<Vector3<f64>>,
    /// A point on the axis (m).
    pub point: Point3<f64>,
}

impl Default for JointPlacement {
    fn default() -> Self {
        Self {
            axis: Vector3::z_axis(),
            point: Point3::origin(),
        }
    }
}

/// The configuration of every body and joint at one drive angle, world frame.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Placement {
    /// `pose_w_b` of each body's centre-of-mass frame, by body index.
    pub poses: Vec<Isometry3<f64>>,
    /// Each joint's axis, by joint index.
    pub joints: Vec<JointPlacement>,
}

/// The closed-form position analysis of a mechanism: places every body and joint for a drive
/// angle inside [`Model::drive_range`].
pub trait Geometry: Send + Sync + fmt::Debug {
    /// Fills `out` (already sized to the model) for drive angle `q` (rad).
    fn place(&self, q: f64, out: &mut Placement);
}

/// How a model is placed at a drive angle: see [`crate::kinematics::place`].
/// Both are immutable and shared by the clones of a model.
#[derive(Clone, Debug)]
pub enum Placer {
    /// A closed-form position analysis: infallible, stateless.
    ClosedForm(Arc<dyn Geometry>),
    /// Loop closure from the described configuration ([`crate::kinematics::closure`]):
    /// fallible, deterministic.
    Closure(Arc<LoopClosure>),
}

/// The admissible drive angles: the open interval `(min, max)`, or `(min, max]` when `max` is a
/// reachable singular end (the double hoop's θ = φ), where only zero speed is admissible.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DriveRange {
    /// Lower limit (rad).
    pub min: f64,
    /// Upper limit (rad).
    pub max: f64,
    /// Whether `min` itself is admissible (a mechanism file's end stop, reached in torque-driven
    /// mode, where the closure solver places the mechanism or says why it cannot).
    pub min_included: bool,
    /// Whether `max` itself is admissible (a mechanism file's end stop; the double hoop's
    /// singular θ = φ, at rest only, which its fast path checks).
    pub max_included: bool,
    /// Name of the drive angle for messages ("β", "θ").
    pub symbol: &'static str,
}

impl DriveRange {
    /// Whether `q` is an admissible drive angle.
    pub fn contains(&self, q: f64) -> bool {
        q.is_finite()
            && (q > self.min || (self.min_included && q == self.min))
            && (q < self.max || (self.max_included && q == self.max))
    }

    /// The interval in words, e.g. "(0, 1.5707963267948966)".
    pub fn describe(&self) -> String {
        let open = if self.min_included { '[' } else { '(' };
        let close = if self.max_included { ']' } else { ')' };
        format!("{open}{}, {}{close} rad", self.min, self.max)
    }
}

/// Errors found while building a model.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum BuildError {
    /// A design parameter is out of its admissible range.
    #[error("invalid parameter {name} = {value}: {reason}")]
    Parameter {
        /// Parameter name (SPEC naming).
        name: &'static str,
        /// The value given.
        value: f64,
        /// What is admissible.
        reason: String,
    },
    /// The graph is malformed.
    #[error(transparent)]
    Graph(#[from] GraphError),
}

/// An immutable mechanism model. Build it with a mechanism's builder (e.g.
/// [`crate::mechanisms::sle3::build`]) or [`Model::new`]. A clone shares the placement data
/// (the closed form, or the loop closure's anchors).
#[derive(Clone, Debug)]
pub struct Model {
    /// Mechanism name.
    pub name: String,
    /// Bodies, by [`BodyId`].
    pub bodies: Vec<Body>,
    /// Joints, by [`JointId`]; their coordinates are numbered joint after joint
    /// ([`crate::graph::Topology::offsets`]).
    pub joints: Vec<Joint>,
    /// The fixed body (the base).
    pub fixed: BodyId,
    /// The drive joint; the rate of its first coordinate is the generalized speed `q̇`.
    pub drive: JointId,
    /// Gravity (m/s², world frame).
    pub gravity: Vector3<f64>,
    /// Spanning tree and independent loops.
    pub topology: Topology,
    /// Admissible drive angles.
    pub drive_range: DriveRange,
    /// A characteristic length (m) used to scale the linear rows of the constraint matrix so
    /// that they weigh like the angular rows.
    pub length_scale: f64,
    placer: Placer,
}

impl Model {
    /// Assembles a model and finds its loops.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        name: impl Into<String>,
        bodies: Vec<Body>,
        joints: Vec<Joint>,
        fixed: BodyId,
        drive: JointId,
        gravity: Vector3<f64>,
        drive_range: DriveRange,
        length_scale: f64,
        geometry: Box<dyn Geometry>,
    ) -> Result<Self, BuildError> {
        Self::with_placer(
            name,
            bodies,
            joints,
            fixed,
            drive,
            gravity,
            drive_range,
            length_scale,
            Placer::ClosedForm(Arc::from(geometry)),
        )
    }

    /// [`Model::new`] with any [`Placer`]. Rejects a fixed body or drive joint that does not
    /// exist and a malformed graph.
    #[allow(clippy::too_many_arguments)]
    pub fn with_placer(
        name: impl Into<String>,
        bodies: Vec<Body>,
        joints: Vec<Joint>,
        fixed: BodyId,
        drive: JointId,
        gravity: Vector3<f64>,
        drive_range: DriveRange,
        length_scale: f64,
        placer: Placer,
    ) -> Result<Self, BuildError> {
        let names: Vec<String> = bodies.iter().map(|b| b.name.clone()).collect();
        if fixed.index() >= bodies.len() {
            return Err(BuildError::Parameter {
                name: "fixed",
                value: fixed.0 as f64,
                reason: format!("there are only {} bodies", bodies.len()),
            });
        }
        if drive.index() >= joints.len() {
            return Err(BuildError::Parameter {
                name: "drive",
                value: drive.0 as f64,
                reason: format!("there are only {} joints", joints.len()),
            });
        }
        if joints[drive.index()].kind.coordinates() != 1 {
            return Err(BuildError::Parameter {
                name: "drive",
                value: drive.0 as f64,
                reason: format!(
                    "the drive joint {} is {}: a drive is one coordinate of a revolute, prismatic \
                     or helical joint",
                    joints[drive.index()].name,
                    joints[drive.index()].kind.name()
                ),
            });
        }
        if let Placer::ClosedForm(_) = placer
            && let Some(j) = joints
                .iter()
                .find(|j| j.kind != crate::graph::JointKind::Revolute)
        {
            return Err(BuildError::Parameter {
                name: "joint",
                value: 0.0,
                reason: format!(
                    "joint {} is {}: a closed-form geometry places revolute joints only",
                    j.name,
                    j.kind.name()
                ),
            });
        }
        let topology = Topology::new(&names, &joints, fixed)?;
        Ok(Self {
            name: name.into(),
            bodies,
            joints,
            fixed,
            drive,
            gravity,
            topology,
            drive_range,
            length_scale,
            placer,
        })
    }

    /// How the model is placed.
    pub fn placer(&self) -> &Placer {
        &self.placer
    }

    /// The loop-closure data, if the model is placed by loop closure.
    pub fn loop_closure(&self) -> Option<&LoopClosure> {
        match &self.placer {
            Placer::Closure(c) => Some(c),
            Placer::ClosedForm(_) => None,
        }
    }

    /// Replaces the loop-closure data while the model is being built (the continuation needs
    /// the model to compute its anchors).
    pub(crate) fn set_loop_closure(&mut self, closure: LoopClosure) {
        self.placer = Placer::Closure(Arc::new(closure));
    }

    /// Number of bodies, the fixed one included.
    pub fn nbodies(&self) -> usize {
        self.bodies.len()
    }

    /// Number of joints.
    pub fn njoints(&self) -> usize {
        self.joints.len()
    }

    /// Number of joint coordinates: one per revolute, prismatic or helical joint, two per
    /// cylindrical or universal joint, three per spherical one (SPEC §6).
    pub fn ncoords(&self) -> usize {
        self.topology.ncoords()
    }

    /// The drive's coordinate (the first of the drive joint's).
    pub fn drive_coord(&self) -> usize {
        self.topology.offsets[self.drive.index()]
    }

    /// The name of coordinate `c`: its joint's, with the coordinate's 1-based number in brackets
    /// for a joint of several (`"U[2]"`).
    pub fn coord_name(&self, c: usize) -> String {
        let j = self.topology.joint_of_coord(c);
        let joint = &self.joints[j.index()];
        if joint.kind.coordinates() == 1 {
            joint.name.clone()
        } else {
            format!(
                "{}[{}]",
                joint.name,
                c - self.topology.offsets[j.index()] + 1
            )
        }
    }

    /// Whether every joint has one coordinate (revolute, prismatic, helical): coordinate and
    /// joint indices are then the same.
    pub fn one_coordinate_joints(&self) -> bool {
        self.ncoords() == self.njoints()
    }

    /// Finds a body by name.
    pub fn body_id(&self, name: &str) -> Option<BodyId> {
        self.bodies
            .iter()
            .position(|b| b.name == name)
            .map(|k| BodyId(k as u32))
    }

    /// Finds a joint by name.
    pub fn joint_id(&self, name: &str) -> Option<JointId> {
        self.joints
            .iter()
            .position(|j| j.name == name)
            .map(|k| JointId(k as u32))
    }

    /// The Grübler–Kutzbach mobility `6(n − g − 1) + Σ f_i` for n bodies and g joints of
    /// freedoms `f_i` (each kind's number of coordinates).
    pub fn gruebler_kutzbach(&self) -> i64 {
        let n = self.nbodies() as i64;
        let g = self.njoints() as i64;
        6 * (n - g - 1) + self.ncoords() as i64
    }
}

/// The configuration-dependent workspace of a [`Model`]. Every vector is indexed by body, joint
/// or joint coordinate ([`Model::ncoords`]; for revolute joints alone the same as the joint). Quantities "per unit drive rate" are the columns of the 1-DOF Jacobians: the
/// actual value is that times `q̇` (velocities) or `q̇²` (velocity-product terms).
#[derive(Clone, Debug, Default)]
pub struct Data {
    /// Drive angle (rad) the workspace was last updated at.
    pub q: f64,
    /// Body poses and joint axes, world frame.
    pub placement: Placement,
    /// Unit twist of every joint coordinate (`(s; r × s)` for a revolute joint; SPEC §6's for
    /// the other kinds, carried to the current configuration), world frame about the origin.
    pub screws: Vec<Twist>,
    /// Spatial inertia of every body, world frame about the origin.
    pub inertias: Vec<SpatialInertia>,
    /// Joint coordinate rates per unit drive rate, `u_j = q̇_j / q̇` (for a spherical joint the
    /// components of its relative angular velocity along its first body's axes).
    pub rate_ratios: Vec<f64>,
    /// Joint accelerations per unit drive rate squared at zero drive acceleration, `w_j`, so that
    /// `q̈_j = u_j q̈ + w_j q̇²`.
    pub accel_bias: Vec<f64>,
    /// Twist of every body per unit drive rate: the body Jacobian `J_b` (paper 1, Eq. 31), world
    /// frame about the origin.
    pub jacobians: Vec<Twist>,
    /// Twist derivative of every body per unit drive rate squared at zero drive acceleration:
    /// `κ_b = J̇_b / q̇`, so that `V̇_b = J_b q̈ + κ_b q̇²`.
    pub kappa: Vec<Twist>,
    /// Largest loop-closure residual of the velocity solution (rad/s and m/s per unit rate,
    /// linear rows scaled by the model's length scale).
    pub closure_residual: f64,
    /// Largest loop-closure residual of the placement (rad and m: each cut joint's rotation and
    /// position mismatch) for a model placed by loop closure; 0 for a closed-form one.
    pub position_residual: f64,
    /// Newton iterations the last loop-closure placement took (0 for a closed-form model).
    pub closure_iterations: usize,
    pub(crate) work: crate::kinematics::Workspace,
    pub(crate) closure: crate::kinematics::closure::Work,
}

impl Data {
    /// The solver this workspace's [`crate::kinematics::update`] uses (never `Auto`).
    pub fn solver(&self) -> crate::kinematics::Solver {
        self.work.kind()
    }

    /// For a model placed by loop closure, every joint coordinate (rad or m) from the described
    /// configuration at the last placement (the drive's is `q − drive_angle`; a spherical
    /// joint's three are its rotation vector, rad); empty for a closed-form model.
    pub fn joint_angles(&self) -> &[f64] {
        self.closure.theta()
    }
}

impl Data {
    /// A workspace sized for `model`.
    pub fn new(model: &Model) -> Self {
        Self::with_solver(model, crate::kinematics::Solver::Auto)
    }

    /// A workspace sized for `model` whose velocity and acceleration solves use `solver`.
    pub fn with_solver(model: &Model, solver: crate::kinematics::Solver) -> Self {
        let nb = model.nbodies();
        let nj = model.njoints();
        let nc = model.ncoords();
        let work = crate::kinematics::Workspace::new(model, solver);
        let closure = crate::kinematics::closure::Work::new(model, &work);
        Self {
            q: f64::NAN,
            placement: Placement {
                poses: vec![Isometry3::identity(); nb],
                joints: vec![JointPlacement::default(); nj],
            },
            screws: vec![Twist::zero(); nc],
            inertias: vec![
                SpatialInertia {
                    mass: 0.0,
                    com: Point3::origin(),
                    inertia_c: nalgebra::Matrix3::zeros(),
                };
                nb
            ],
            rate_ratios: vec![0.0; nc],
            accel_bias: vec![0.0; nc],
            jacobians: vec![Twist::zero(); nb],
            kappa: vec![Twist::zero(); nb],
            closure_residual: 0.0,
            position_residual: 0.0,
            closure_iterations: 0,
            work,
            closure,
        }
    }
}
