//! Joints: the kind of relative motion they allow, one screw per coordinate (SPEC §6).

use super::BodyId;

/// Handle of a joint in a [`crate::model::Model`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct JointId(pub u32);

impl JointId {
    /// The arena index.
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// What relative motion a joint allows (SPEC §6, "Joint kinds"): a list of screws, one per
/// coordinate, in the order of the coordinates. With unit axis `u` through point `r` (and `u2`
/// the universal joint's second axis), in the described configuration:
///
/// | kind | coordinates | twists |
/// |---|---|---|
/// | revolute | angle (rad) | `(u; r × u)` |
/// | prismatic | displacement (m) | `(0; u)` |
/// | helical | angle (rad), translation `pitch`·angle | `(u; r × u + pitch·u)` |
/// | cylindrical | angle (rad), displacement (m) | `(u; r × u)`, `(0; u)` |
/// | universal | angle about `u` (first body), about `u2` (second body) | `(u; r × u)`, `(u2; r × u2)` |
/// | spherical | rotation (rad, three components) | `(e_k; r × e_k)`, `k = x, y, z` |
///
/// The serial kinds (all but spherical) displace the second body by the product of
/// exponentials of their screws in this order (Lynch & Park, *Modern Robotics*, Eq. 4.14), so
/// coordinate `k`'s screw is carried by the first body and the motion of the coordinates before
/// it. The spherical joint's three rates are the components of the relative angular velocity
/// along the first body's axes (quasi-velocities): its screws are carried by the first body
/// alone, and never lose rank (no gimbal lock; the placement is in
/// [`crate::kinematics::closure`]).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[non_exhaustive]
pub enum JointKind {
    /// One rotation about the axis.
    #[default]
    Revolute,
    /// One translation along the axis.
    Prismatic,
    /// A screw motion: rotation about the axis with translation `pitch` (m/rad) per radian
    /// along it (> 0 right-handed); `pitch ≠ 0`.
    Helical {
        /// Translation per rotation (m/rad).
        pitch: f64,
    },
    /// Rotation about the axis, then translation along it (they commute).
    Cylindrical,
    /// Rotation about the axis (fixed in the first body), then about a second axis
    /// perpendicular to it through the same point (fixed in the second body).
    Universal,
    /// Any rotation about a point.
    Spherical,
}

impl JointKind {
    /// Number of coordinates (and screws), which is also the joint's freedom `f` in the
    /// Grübler–Kutzbach count.
    pub fn coordinates(self) -> usize {
        match self {
            JointKind::Revolute | JointKind::Prismatic | JointKind::Helical { .. } => 1,
            JointKind::Cylindrical | JointKind::Universal => 2,
            JointKind::Spherical => 3,
        }
    }

    /// The kind's name in a mechanism file (SPEC §6).
    pub fn name(self) -> &'static str {
        match self {
            JointKind::Revolute => "revolute",
            JointKind::Prismatic => "prismatic",
            JointKind::Helical { .. } => "helical",
            JointKind::Cylindrical => "cylindrical",
            JointKind::Universal => "universal",
            JointKind::Spherical => "spherical",
        }
    }

    /// Whether coordinate `k` (0-based) is a translation (m) rather than a rotation (rad).
    pub fn is_translation(self, k: usize) -> bool {
        matches!(
            (self, k),
            (JointKind::Prismatic, 0) | (JointKind::Cylindrical, 1)
        )
    }
}

/// A joint between two bodies. Its coordinates measure `child` relative to `parent` (SPEC §6);
/// the mechanism's geometry gives its axes at each configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// Name, as in the papers (e.g. "A", "W").
    pub name: String,
    /// The body the joint's coordinates are measured from.
    pub parent: BodyId,
    /// The body that moves relative to `parent`.
    pub child: BodyId,
    /// What relative motion it allows.
    pub kind: JointKind,
}
