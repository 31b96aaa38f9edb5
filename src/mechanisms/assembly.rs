//! A mechanism described **assembled at one drive angle** (SPEC §5, §6): bodies with their mass
//! properties and joints of any kind with their axes, all in the world frame of that one
//! configuration. This is the engine's side of a mechanism file (`crate::mechanisms::file`
//! reads one into an [`Assembly`]) and what `screwfmu describe` writes a built-in mechanism as
//! ([`Assembly::from_model`]).
//!
//! # Conventions (SPEC §5)
//! - The world frame W is fixed to the fixed body; it is the base frame B of SPEC §4.
//! - Every body's frame in the described configuration has its origin at the body's centre of
//!   mass and the world's axes; `inertia` is about the centre of mass, world axes, with the tensor
//!   elements' own signs (a 3×3 symmetric positive semi-definite matrix).
//! - A joint's second body (`child`) moves relative to its first (`parent`) as its kind says
//!   (SPEC §6, [`JointKind`]): positively about and along `axis` (a unit vector); `point` is any
//!   point on the axis (a spherical joint's centre; for a prismatic joint only for drawing).
//! - The drive angle is `drive_angle` plus the rotation of the drive joint from the described
//!   configuration; `(min, max)` is the open interval of admissible drive angles.
//!
//! [`build`] turns an assembly into the engine's [`Model`], placed at other drive angles by
//! loop closure.

use crate::graph::{Body, BodyId, Joint, JointId, JointKind};
use crate::model::{BuildError, Data, DriveRange, LoopClosure, Model, Placement, Placer};
use nalgebra::{Isometry3, Matrix3, Point3, Translation3, Unit, UnitQuaternion, Vector3};

/// One body of an [`Assembly`].
#[derive(Clone, Debug, PartialEq)]
pub struct AssemblyBody {
    /// Name, unique in the assembly.
    pub name: String,
    /// Mass (kg); 0 for the fixed body.
    pub mass: f64,
    /// Centre of mass (m), world frame, described configuration.
    pub com: Point3<f64>,
    /// Inertia tensor (kg·m²) about the centre of mass, world axes, described configuration.
    pub inertia: Matrix3<f64>,
}

/// One joint of an [`Assembly`].
#[derive(Clone, Debug, PartialEq)]
pub struct AssemblyJoint {
    /// Name, unique in the assembly.
    pub name: String,
    /// The body the joint's rotation is measured from.
    pub parent: BodyId,
    /// The body that turns, positively about `axis`, relative to `parent`.
    pub child: BodyId,
    /// A point on the axis (m), world frame, described configuration.
    pub point: Point3<f64>,
    /// Unit direction of the axis, world frame, described configuration.
    pub axis: Unit<Vector3<f64>>,
    /// What relative motion the joint allows.
    pub kind: JointKind,
    /// A universal joint's second axis (perpendicular to `axis`, fixed in `child`), world frame,
    /// described configuration; `None` for the other kinds.
    pub axis2: Option<Unit<Vector3<f64>>>,
}

/// A mechanism assembled at one drive angle (see the module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct Assembly {
    /// Name (an FMU's `modelIdentifier`).
    pub name: String,
    /// Bodies, by [`BodyId`].
    pub bodies: Vec<AssemblyBody>,
    /// Joints, by [`JointId`].
    pub joints: Vec<AssemblyJoint>,
    /// The fixed body (the base of SPEC §4).
    pub fixed: BodyId,
    /// The driven joint.
    pub drive: JointId,
    /// Drive angle (rad) of the described configuration.
    pub drive_angle: f64,
    /// Admissible drive angles (rad): the open interval `(min, max)`.
    pub min: f64,
    /// See `min`.
    pub max: f64,
    /// Gravity (m/s²), world frame.
    pub gravity: Vector3<f64>,
}

impl Assembly {
    /// A model's configuration at drive angle `q` written as an assembly: the body poses, mass
    /// properties and joint axes of `data` (which must be at `q`: see
    /// [`crate::kinematics::update`]), with the admissible range `(min, max)`.
    pub fn from_model(model: &Model, data: &Data, min: f64, max: f64) -> Self {
        let bodies = model
            .bodies
            .iter()
            .enumerate()
            .map(|(k, b)| {
                let pose = &data.placement.poses[k];
                let r = pose.rotation.to_rotation_matrix().into_inner();
                AssemblyBody {
                    name: b.name.clone(),
                    mass: b.mass,
                    com: pose.translation.vector.into(),
                    inertia: r * b.inertia_b * r.transpose(),
                }
            })
            .collect();
        let joints = model
            .joints
            .iter()
            .enumerate()
            .map(|(k, j)| {
                let jp = &data.placement.joints[k];
                AssemblyJoint {
                    name: j.name.clone(),
                    parent: j.parent,
                    child: j.child,
                    point: jp.point,
                    axis: jp.axis,
                    kind: j.kind,
                    axis2: (j.kind == JointKind::Universal).then(|| {
                        let c = model.topology.offsets[k] + 1;
                        Unit::new_normalize(data.screws[c].angular())
                    }),
                }
            })
            .collect();
        Self {
            name: model.name.clone(),
            bodies,
            joints,
            fixed: model.fixed,
            drive: model.drive,
            drive_angle: data.q,
            min,
            max,
            gravity: model.gravity,
        }
    }

    /// A characteristic length (m) of the assembly: the largest distance of a joint point or a
    /// centre of mass from the origin (1 m if everything is at the origin). The engine scales
    /// the linear rows of the constraint matrix by it.
    pub fn length_scale(&self) -> f64 {
        let d = self
            .joints
            .iter()
            .map(|j| j.point.coords.norm())
            .chain(self.bodies.iter().map(|b| b.com.coords.norm()))
            .fold(0.0, f64::max);
        if d > 0.0 && d.is_finite() { d } else { 1.0 }
    }
}

/// How far beyond the ends of an assembly's `[min, max]` the engine places it, as a fraction of
/// the range: room for the integrator's stages around an end stop at `min` or `max`.
pub const END_STOP_MARGIN: f64 = 0.05;

/// The placement of an assembly in its described configuration: every body frame at its centre
/// of mass with the world's axes, every joint axis as described.
pub fn reference_placement(a: &Assembly) -> Placement {
    Placement {
        poses: a
            .bodies
            .iter()
            .map(|b| {
                Isometry3::from_parts(Translation3::from(b.com.coords), UnitQuaternion::identity())
            })
            .collect(),
        joints: a
            .joints
            .iter()
            .map(|j| crate::model::JointPlacement {
                axis: j.axis,
                point: j.point,
            })
            .collect(),
    }
}

/// Most bodies an assembly may have (bounded work on any input, issue 14).
pub const MAX_BODIES: usize = 4096;

/// Most joints an assembly may have: the double hoop with N = 96 has 2592.
pub const MAX_JOINTS: usize = 8192;

/// Builds the engine's model of an assembly, placed at every drive angle by loop closure
/// ([`crate::kinematics::closure`]): the continuation from the described configuration runs
/// here, once. The body frames are those of [`reference_placement`], so each `Body::inertia_b`
/// is the given world-axes inertia.
///
/// Rejects what no mechanism can be: sizes above [`MAX_BODIES`] or [`MAX_JOINTS`], a
/// non-finite number, a negative mass, a zero axis, `min < drive_angle < max` violated, a fixed
/// body or drive joint that does not exist, a malformed graph. A mechanism that cannot move as
/// described (DOF ≠ 1, a singular configuration) is built all the same, so that its mobility can
/// be reported; [`crate::kinematics::update`] then refuses it with the reason.
pub fn build(a: &Assembly) -> Result<Model, BuildError> {
    validate(a)?;
    let bodies = a
        .bodies
        .iter()
        .map(|b| Body {
            name: b.name.clone(),
            mass: b.mass,
            inertia_b: b.inertia,
        })
        .collect();
    let joints = a
        .joints
        .iter()
        .map(|j| Joint {
            name: j.name.clone(),
            parent: j.parent,
            child: j.child,
            kind: j.kind,
        })
        .collect();
    let axes: Vec<Unit<Vector3<f64>>> = a
        .joints
        .iter()
        .map(|j| Unit::new_normalize(j.axis.into_inner()))
        .collect();
    let axes2 = a
        .joints
        .iter()
        .zip(&axes)
        .map(|(j, u)| j.axis2.map_or(*u, |v| Unit::new_normalize(v.into_inner())))
        .collect();
    let ncoords = a.joints.iter().map(|j| j.kind.coordinates()).sum();
    let closure = LoopClosure::new(
        axes,
        axes2,
        a.joints.iter().map(|j| j.point).collect(),
        a.bodies.iter().map(|b| b.com).collect(),
        a.drive_angle,
        ncoords,
    );
    let mut model = Model::with_placer(
        a.name.clone(),
        bodies,
        joints,
        a.fixed,
        a.drive,
        a.gravity,
        DriveRange {
            // NOTE: the ends of a file's range are its end stops in torque-driven mode, and the
            // integrator's stages may step a little beyond a stop before it locates it: the
            // engine places the mechanism a margin beyond the ends, where the closure solver
            // reaches (a singular end stops it with a named error). Motion inputs are held to
            // [min, max] above the engine (`sim::Simulation`).
            min: a.min - END_STOP_MARGIN * (a.max - a.min),
            max: a.max + END_STOP_MARGIN * (a.max - a.min),
            min_included: true,
            max_included: true,
            symbol: "q",
        },
        a.length_scale(),
        Placer::Closure(std::sync::Arc::new(closure)),
    )?;
    crate::kinematics::closure::follow(&mut model);
    Ok(model)
}

/// Largest cosine between a universal joint's two axes accepted as perpendicular: an axis
/// written with 12 significant digits is perpendicular to about 1e-12; a cross that is not
/// would make the joint something else.
pub const PERPENDICULAR_TOLERANCE: f64 = 1e-9;

/// The checks of [`build`] before the graph's.
fn validate(a: &Assembly) -> Result<(), BuildError> {
    let bad = |name: &'static str, value: f64, reason: String| BuildError::Parameter {
        name,
        value,
        reason,
    };
    if a.bodies.len() > MAX_BODIES {
        return Err(bad(
            "bodies",
            a.bodies.len() as f64,
            format!("at most {MAX_BODIES} bodies"),
        ));
    }
    if a.joints.len() > MAX_JOINTS {
        return Err(bad(
            "joints",
            a.joints.len() as f64,
            format!("at most {MAX_JOINTS} joints"),
        ));
    }
    for (what, v) in [
        ("drive.angle", a.drive_angle),
        ("drive.min", a.min),
        ("drive.max", a.max),
    ] {
        if !v.is_finite() {
            return Err(bad(what, v, "must be finite".into()));
        }
    }
    if !(a.min < a.drive_angle && a.drive_angle < a.max) {
        return Err(bad(
            "drive.angle",
            a.drive_angle,
            format!(
                "must lie strictly between min = {} and max = {}",
                a.min, a.max
            ),
        ));
    }
    if let Some(g) = a.gravity.iter().find(|g| !g.is_finite()) {
        return Err(bad("gravity", *g, "must be finite".into()));
    }
    for b in &a.bodies {
        let numbers = std::iter::once(b.mass)
            .chain(b.com.iter().copied())
            .chain(b.inertia.iter().copied());
        if let Some(x) = numbers.clone().find(|x| !x.is_finite()) {
            return Err(bad(
                "body",
                x,
                format!("body {}: every number must be finite", b.name),
            ));
        }
        if b.mass < 0.0 {
            return Err(bad(
                "mass",
                b.mass,
                format!("body {}: must not be negative", b.name),
            ));
        }
    }
    for j in &a.joints {
        let numbers = j.point.iter().chain(j.axis.iter());
        if let Some(x) = numbers.copied().find(|x| !x.is_finite()) {
            return Err(bad(
                "joint",
                x,
                format!("joint {}: every number must be finite", j.name),
            ));
        }
        let n = j.axis.norm();
        if n.is_nan() || n <= 0.0 {
            return Err(bad(
                "axis",
                n,
                format!("joint {}: the axis must not be zero", j.name),
            ));
        }
        if let JointKind::Helical { pitch } = j.kind
            && !(pitch.is_finite() && pitch != 0.0)
        {
            return Err(bad(
                "pitch",
                pitch,
                format!(
                    "joint {}: a helical joint's pitch must be finite and not 0",
                    j.name
                ),
            ));
        }
        match (j.kind, j.axis2) {
            (JointKind::Universal, Some(u2)) => {
                let (u, v) = (j.axis.into_inner(), u2.into_inner());
                let (nu, nv) = (u.norm(), v.norm());
                if !(nv.is_finite() && nv > 0.0) {
                    return Err(bad(
                        "axis2",
                        nv,
                        format!("joint {}: axis2 must be finite and not zero", j.name),
                    ));
                }
                let cos = u.dot(&v) / (nu * nv);
                if cos.abs() > PERPENDICULAR_TOLERANCE {
                    return Err(bad(
                        "axis2",
                        cos,
                        format!(
                            "joint {}: axis2 must be perpendicular to axis (cosine {cos:.3e})",
                            j.name
                        ),
                    ));
                }
            }
            (JointKind::Universal, None) => {
                return Err(bad(
                    "axis2",
                    f64::NAN,
                    format!("joint {}: a universal joint needs axis2", j.name),
                ));
            }
            (_, Some(_)) => {
                return Err(bad(
                    "axis2",
                    f64::NAN,
                    format!("joint {}: only a universal joint has axis2", j.name),
                ));
            }
            (_, None) => {}
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics;
    use crate::mechanisms::sle3;

    #[test]
    fn the_triple_sle_as_an_assembly_has_the_built_in_mobility_at_its_configuration() {
        let m = sle3::build(&sle3::TripleSleParams::default()).unwrap();
        let mut d = Data::new(&m);
        kinematics::update(&m, &mut d, 0.4).unwrap();
        let a = Assembly::from_model(&m, &d, 0.0, std::f64::consts::FRAC_PI_2);
        let fm = build(&a).unwrap();
        let fd = Data::new(&fm);
        let r = kinematics::mobility(&fm, &fd, 0.4).unwrap();
        assert_eq!((r.rank, r.dof), (14, 1));
    }
}
