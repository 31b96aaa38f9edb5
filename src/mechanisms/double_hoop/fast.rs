//! The symmetric fast path of paper 2 §IV.B: solve one sector, rotate (Eqs. 41–44 and 54).
//!
//! The double hoop is N-fold symmetric about its axis, so in the hoop frame H (origin at the hoop
//! centre, non-rotating) every body of sector j moves like its counterpart in sector 0 turned by
//! `Rz(2πj/N)`, and every sector's joint rates equal sector 0's. The world frame W (origin at the
//! fixed node OB0) translates relative to H with minus OB0's velocity in H — the frame terms of
//! paper 2's Eqs. 43 and 54. So:
//!
//! 1. Sector 0 is solved in closed form: its positions are the closed form of SPEC §2 as linear
//!    combinations of `1, sin(θ/2), cos(θ/2), D(θ)` (see `geometry`), whose θ-derivatives are
//!    exact; each rod turns in a fixed plane by a tilt γ(θ) with exact derivatives. (Paper 2
//!    solves the same unit from its screw loop equations, Eqs. 14 and 37–38, 50–52; the unit has
//!    one DOF, so the solution is the same. The general path of [`crate::kinematics::update`]
//!    does the screw solve on the whole hoop, and the tests check the two agree to 1e-9.)
//! 2. Every other sector is sector 0 rotated; W's frame velocity is added.
//!
//! The result fills the same [`Data`] fields as the general path (placement, joint screws,
//! inertias, rate ratios, acceleration bias, Jacobians, κ, closure residual), so every function
//! of [`crate::dynamics`] and [`crate::kinematics`] (`body_twist`, `com_velocity`, …) works on it.
//!
//! Per unit drive rate, with `c(θ)` a centre of mass in W and `ω' = γ' n_p` (n_p the plane's
//! normal): `J = (ω'; c' − ω' × c)` and `κ = dJ/dθ = (ω''; c'' − ω'' × c − ω' × c')`.

use super::geometry::{BODIES_PER_SECTOR, BODIES_PER_VERTEX, Frames, JOINTS_PER_SECTOR, Kind};
use super::{DoubleHoopParams, HoopGeometry, Part, validate};
use crate::kinematics::KinematicsError;
use crate::model::{BuildError, Data, Model};
use crate::screw::{SpatialInertia, Twist};
use nalgebra::{Matrix3, Point3, Quaternion, Translation3, Unit, UnitQuaternion, Vector3};

/// Errors of a motion evaluation of the double hoop.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum MotionError {
    /// The drive angle is outside (0, φ], or the general solve failed.
    #[error(transparent)]
    Kinematics(#[from] KinematicsError),
    /// At full deployment only rest is admissible.
    #[error(
        "at full deployment θ = φ = {phi} rad the mechanism is locked: only zero speed is admissible, got dθ/dt = {speed} rad/s"
    )]
    SpeedAtFullDeployment {
        /// φ (rad).
        phi: f64,
        /// The speed given (rad/s).
        speed: f64,
    },
    /// The speed is not finite.
    #[error("drive speed dθ/dt = {speed} rad/s is not finite")]
    BadSpeed {
        /// The speed given (rad/s).
        speed: f64,
    },
    /// The model or data is not the one this fast path was built for.
    #[error("model/data mismatch: this fast path is for {expected}, got {got}")]
    Mismatch {
        /// The model expected (name, bodies).
        expected: String,
        /// The model or data found.
        got: String,
    },
}

/// Precomputed sector-0 data of the fast path for one design and part.
#[derive(Debug, Clone)]
pub struct FastPath {
    geo: HoopGeometry,
    /// Per body slot: plane normal n_p and in-plane direction u_p (zero for nodes), base
    /// orientation `[u_p, n_p, z]` of rods.
    normal: [Vector3<f64>; BODIES_PER_SECTOR],
    in_plane: [Vector3<f64>; BODIES_PER_SECTOR],
    base: [UnitQuaternion<f64>; BODIES_PER_SECTOR],
    rots: Vec<Matrix3<f64>>,
    /// Joint axes of sector 0 (constant).
    jaxis: [Vector3<f64>; JOINTS_PER_SECTOR],
    nbodies: usize,
    njoints: usize,
    /// Name and length scale of the model `build_part` makes for the same design (a check that
    /// `update` is given that model).
    model_name: String,
    length_scale: f64,
}

/// Sector 0 at one θ: per body slot, centre of mass in H and its first two θ-derivatives, tilt
/// derivatives, orientation, central inertia; per joint slot, point in H and axis, and the rate
/// ratio and acceleration bias.
#[derive(Clone, Copy, Debug)]
struct Sector0 {
    c: [[Vector3<f64>; 3]; BODIES_PER_SECTOR],
    dgamma: [[f64; 2]; BODIES_PER_SECTOR],
    rot: [UnitQuaternion<f64>; BODIES_PER_SECTOR],
    /// Rod axis (hoop frame) and transverse inertia m len²/12 (zero for nodes).
    axis: [Vector3<f64>; BODIES_PER_SECTOR],
    transverse: [f64; BODIES_PER_SECTOR],
    jpoint: [Vector3<f64>; JOINTS_PER_SECTOR],
    jaxis: [Vector3<f64>; JOINTS_PER_SECTOR],
    u: [f64; JOINTS_PER_SECTOR],
    w: [f64; JOINTS_PER_SECTOR],
}

impl FastPath {
    /// The fast path for the model `build_part(p, part)` builds.
    pub fn new(p: &DoubleHoopParams, part: Part) -> Result<Self, BuildError> {
        let sz = validate(p)?;
        let (model_name, length_scale) =
            (super::model_name(p.sides, part), super::length_scale(&sz));
        let geo = HoopGeometry::new(sz, part);
        let frames = Frames::new(sz.alpha);
        let mut normal = [Vector3::zeros(); BODIES_PER_SECTOR];
        let mut in_plane = [Vector3::zeros(); BODIES_PER_SECTOR];
        let mut base = [UnitQuaternion::identity(); BODIES_PER_SECTOR];
        for (k, b) in geo.bodies.iter().enumerate() {
            if let Kind::Rod { plane, .. } = b.kind {
                let (up, np) = frames.plane(plane);
                normal[k] = np;
                in_plane[k] = up;
                base[k] = frames.rod_rotation(plane, 0.0);
            }
        }
        let rots = geo.rotations.iter().map(|r| *r.matrix()).collect();
        let jaxis = std::array::from_fn(|k| frames.plane(geo.joints[k].plane).1);
        let nbodies = geo.full * BODIES_PER_SECTOR + usize::from(geo.extra) * BODIES_PER_VERTEX;
        let njoints = geo.full * JOINTS_PER_SECTOR + usize::from(geo.extra) * 5;
        Ok(Self {
            geo,
            normal,
            in_plane,
            base,
            rots,
            jaxis,
            nbodies,
            njoints,
            model_name,
            length_scale,
        })
    }

    fn sector0(&self, model: &Model, theta: f64, locked: bool) -> Sector0 {
        let sz = &self.geo.sz;
        let basis = sz.basis(theta);
        let mut out = Sector0 {
            c: [[Vector3::zeros(); 3]; BODIES_PER_SECTOR],
            dgamma: [[0.0; 2]; BODIES_PER_SECTOR],
            rot: [UnitQuaternion::identity(); BODIES_PER_SECTOR],
            axis: [Vector3::zeros(); BODIES_PER_SECTOR],
            transverse: [0.0; BODIES_PER_SECTOR],
            jpoint: [Vector3::zeros(); JOINTS_PER_SECTOR],
            jaxis: [Vector3::zeros(); JOINTS_PER_SECTOR],
            u: [0.0; JOINTS_PER_SECTOR],
            w: [0.0; JOINTS_PER_SECTOR],
        };
        // The two kinds of tilt, γ = ±θ/2 and γ = ±g with g = asin(s/S): their sines and cosines
        // and half-angle ones without further transcendental calls (sin g = s/S, cos g = D/S).
        let (sh, ch) = (0.5 * theta).sin_cos();
        let (sq, cq) = (0.25 * theta).sin_cos();
        let gk = sz.tilt(&super::geometry::Tilt { a: 0.0, b: 1.0 }, theta);
        let (sg, cg) = (sh / sz.big_s, basis[0][3] / sz.big_s);
        let (sgh, cgh) = (
            (0.5 * (1.0 - cg)).max(0.0).sqrt(),
            (0.5 * (1.0 + cg)).sqrt(),
        );
        for (k, b) in self.geo.bodies.iter().enumerate() {
            out.c[k][0] = b.com.eval(&basis[0]);
            if !locked {
                out.c[k][1] = b.com.eval(&basis[1]);
                out.c[k][2] = b.com.eval(&basis[2]);
            }
            if let Kind::Rod { tilt, .. } = b.kind {
                let sign = tilt.a + tilt.b;
                let (sin, cos, sin_h, cos_h, d1, d2) = if tilt.a != 0.0 {
                    (sign * sh, ch, sign * sq, cq, 0.5 * sign, 0.0)
                } else {
                    (sign * sg, cg, sign * sgh, cgh, sign * gk[1], sign * gk[2])
                };
                if !locked {
                    out.dgamma[k] = [d1, d2];
                }
                let n = self.normal[k] * sin_h;
                let tilt_q = UnitQuaternion::new_unchecked(Quaternion::new(cos_h, n.x, n.y, n.z));
                out.rot[k] = tilt_q * self.base[k];
                // Slender rod: m len²/12 (E − d dᵀ) about its centre, d its axis.
                out.axis[k] = Vector3::z() * cos + self.in_plane[k] * sin;
                out.transverse[k] = model.bodies[k].inertia_b[(0, 0)];
            }
        }
        for (k, j) in self.geo.joints.iter().enumerate() {
            out.jpoint[k] = j.point.eval(&basis[0]);
            out.jaxis[k] = self.jaxis[k];
            let (pc, cc) = (j.parent.0, j.child.0);
            out.u[k] = out.dgamma[cc][0] - out.dgamma[pc][0];
            out.w[k] = out.dgamma[cc][1] - out.dgamma[pc][1];
        }
        out
    }

    /// Brings `data` to drive angle `theta` (rad) with drive rate `theta_dot` (rad/s) by the
    /// symmetric fast path. Rejects θ outside (0, φ] and, at θ = φ (the locked, fully deployed
    /// configuration, where the chords are straight and the Jacobians diverge), any non-zero
    /// speed. At θ = φ the structure is locked: the rate fields are set to zero (no joint can
    /// move), so velocities, accelerations and the drive torque are zero there.
    pub fn update(
        &self,
        model: &Model,
        data: &mut Data,
        theta: f64,
        theta_dot: f64,
    ) -> Result<(), MotionError> {
        if model.nbodies() != self.nbodies
            || data.jacobians.len() != self.nbodies
            || model.name != self.model_name
            || model.length_scale != self.length_scale
        {
            return Err(MotionError::Mismatch {
                expected: format!("{} ({} bodies)", self.model_name, self.nbodies),
                got: format!(
                    "{} ({} bodies, data for {})",
                    model.name,
                    model.nbodies(),
                    data.jacobians.len()
                ),
            });
        }
        let locked = check_motion(model, theta, theta_dot)?;
        let s0 = self.sector0(model, theta, locked);
        // W's origin (OB0's centre) and its θ-derivatives, in H.
        let o = s0.c[3];
        let mut b = 0;
        let mut jn = 0;
        for (s, (r, quat)) in self.rots.iter().zip(&self.geo.quats).enumerate() {
            let full = s < self.geo.full;
            let nb = if full {
                BODIES_PER_SECTOR
            } else {
                BODIES_PER_VERTEX
            };
            for k in 0..nb {
                let c = r * s0.c[k][0] - o[0];
                let c1 = r * s0.c[k][1] - o[1];
                let c2 = r * s0.c[k][2] - o[2];
                let n = r * self.normal[k];
                let w1 = n * s0.dgamma[k][0];
                let w2 = n * s0.dgamma[k][1];
                let pose = &mut data.placement.poses[b];
                pose.translation = Translation3::from(c);
                pose.rotation = quat * s0.rot[k];
                let d = r * s0.axis[k];
                data.inertias[b] = SpatialInertia {
                    mass: model.bodies[b].mass,
                    com: Point3::from(c),
                    inertia_c: (Matrix3::identity() - d * d.transpose()) * s0.transverse[k],
                };
                data.jacobians[b] = Twist::new(w1, c1 - w1.cross(&c));
                data.kappa[b] = Twist::new(w2, c2 - w2.cross(&c) - w1.cross(&c1));
                b += 1;
            }
            let nj = if full { JOINTS_PER_SECTOR } else { 5 };
            for k in 0..nj {
                let axis = Unit::new_unchecked(r * s0.jaxis[k]);
                let point = Point3::from(r * s0.jpoint[k] - o[0]);
                data.placement.joints[jn].axis = axis;
                data.placement.joints[jn].point = point;
                data.screws[jn] = Twist::revolute(&axis, &point);
                data.rate_ratios[jn] = s0.u[k];
                data.accel_bias[jn] = s0.w[k];
                jn += 1;
            }
        }
        debug_assert_eq!(jn, self.njoints);
        data.q = theta;
        // NOTE: every sector's joint constraints are sector 0's turned about the hoop axis (plus
        // the same frame translation on both bodies, which cancels), so their residuals are
        // sector 0's up to rounding; checking sector 0 keeps the fast path fast, and
        // `joint_residual` checks every joint (the tests use it).
        data.closure_residual = joint_residual_range(model, data, 0..JOINTS_PER_SECTOR);
        Ok(())
    }
}

/// Checks a motion input of the double hoop: θ in (0, φ], and zero speed at θ = φ. Returns
/// whether θ = φ (the locked configuration).
pub fn check_motion(model: &Model, theta: f64, theta_dot: f64) -> Result<bool, MotionError> {
    let range = &model.drive_range;
    if !range.contains(theta) {
        return Err(KinematicsError::OutOfRange {
            symbol: range.symbol,
            value: theta,
            range: range.describe(),
        }
        .into());
    }
    let locked = range.max_included && theta == range.max;
    if locked && theta_dot != 0.0 {
        return Err(MotionError::SpeedAtFullDeployment {
            phi: range.max,
            speed: theta_dot,
        });
    }
    if !theta_dot.is_finite() {
        return Err(MotionError::BadSpeed { speed: theta_dot });
    }
    Ok(locked)
}

/// The general path with the same contract as [`FastPath::update`]: the screw solve of the whole
/// constraint system ([`crate::kinematics::update`]) for θ < φ; at θ = φ (rest only) the placement
/// with all rate fields zero.
pub fn general_update(
    model: &Model,
    data: &mut Data,
    theta: f64,
    theta_dot: f64,
) -> Result<(), MotionError> {
    if check_motion(model, theta, theta_dot)? {
        crate::kinematics::place_at_rest(model, data, theta)?;
        return Ok(());
    }
    crate::kinematics::update(model, data, theta)?;
    Ok(())
}

/// Largest residual of the joint constraints `J_child − J_parent − u_j $_j = 0` over all joints
/// (per unit drive rate; linear rows divided by the model's length scale). Every loop-closure
/// equation is a signed sum of these, so this bounds the loop-closure residual of the velocity
/// solution.
pub fn joint_residual(model: &Model, data: &Data) -> f64 {
    joint_residual_range(model, data, 0..model.njoints())
}

fn joint_residual_range(model: &Model, data: &Data, joints: std::ops::Range<usize>) -> f64 {
    let inv_len = 1.0 / model.length_scale;
    let mut worst = 0.0f64;
    for k in joints {
        let j = &model.joints[k];
        let r = data.jacobians[j.child.index()]
            - data.jacobians[j.parent.index()]
            - data.screws[k] * data.rate_ratios[k];
        let v = r.as_vector();
        for i in 0..3 {
            worst = worst.max(v[i].abs()).max((v[i + 3] * inv_len).abs());
        }
    }
    worst
}

impl crate::kinematics::Evaluator for FastPath {
    /// The fast path at rest-or-moving drive angle `q`: at θ = φ, the locked state.
    fn update(&self, model: &Model, data: &mut Data, q: f64) -> Result<(), KinematicsError> {
        self.update_moving(model, data, q, 0.0)
    }

    /// The fast path at `(θ, θ̇)`: at θ = φ only rest is admissible.
    fn update_moving(
        &self,
        model: &Model,
        data: &mut Data,
        q: f64,
        qd: f64,
    ) -> Result<(), KinematicsError> {
        FastPath::update(self, model, data, q, qd).map_err(|e| match e {
            MotionError::Kinematics(k) => k,
            other => KinematicsError::Evaluator(other.to_string()),
        })
    }

    /// The speed is checked at every call (θ = φ): never reuse.
    fn caches(&self) -> bool {
        false
    }
}
