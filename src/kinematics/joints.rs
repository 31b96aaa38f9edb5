//! The motion each joint kind allows (SPEC §6), for loop closure: a joint's displacement as a
//! function of its coordinates, its screws at the current configuration, and the rotation
//! algebra of the spherical joint's coordinates.
//!
//! # Serial kinds
//! Revolute, prismatic, helical, cylindrical and universal joints displace their second body
//! relative to their first by the product of exponentials of their screws `S_k` in the
//! described configuration (Lynch & Park, *Modern Robotics*, Eq. 4.14):
//! `X(θ) = exp([S_1] θ_1) exp([S_2] θ_2)`. Coordinate `k`'s screw at the current configuration
//! is `Ad(D_parent · exp([S_1] θ_1) ⋯ exp([S_{k−1}] θ_{k−1})) S_k`, with `D_parent` the first
//! body's displacement; so its derivative is the bracket with the twist of that frame (what
//! [`super::joint_bracket`] sums).
//!
//! # The spherical joint: no gimbal lock
//! Its relative rotation `R` (about its point, in the described configuration's axes) is stored
//! as a rotation vector `φ` (`R = exp([φ])`, any representative), and its three rates are the
//! components `ω` of the relative angular velocity along the first body's axes (`Ṙ = [ω] R`):
//! the joint's screws are the three axes through its point, carried by the first body, which are
//! orthonormal at every orientation. Newton's step `δ` on them updates `R ← exp([δ]) R`.
//! The continuation's predictors work in the chart `R = exp([δ]) R_a` *re-based* at the anchor
//! `a` they start from, where `δ(q_a) = 0`, `δ' = ω` and `δ'' = ω'` exactly (the left
//! Jacobian is `I` at `δ = 0`); the far anchor `b` of a Hermite interval is brought into that
//! chart by `δ_b = log(R_b R_a⁻¹)`, `δ'_b = J_l(δ_b)⁻¹ ω_b`,
//! `δ''_b = J_l(δ_b)⁻¹ (ω'_b − J̇_l δ'_b)` with the left Jacobian of SO(3)
//! `J_l(δ) = I + (1 − cos t)/t² [δ]× + (t − sin t)/t³ [δ]×²`, `t = |δ|` (Chirikjian,
//! *Stochastic Models, Information Theory, and Lie Groups* II, Eq. 10.86). The chart is
//! regular while `|δ| < 2π`, far more than an anchor interval turns: any accumulated rotation
//! is reached.

use crate::graph::JointKind;
use crate::screw::{Twist, skew};
use nalgebra::{Isometry3, Matrix3, Point3, Translation3, Unit, UnitQuaternion, Vector3};

/// A joint's geometry in the described configuration (world frame).
#[derive(Clone, Copy, Debug)]
pub(crate) struct JointGeometry<'a> {
    pub kind: JointKind,
    pub axis: &'a Unit<Vector3<f64>>,
    pub axis2: &'a Unit<Vector3<f64>>,
    pub point: &'a Point3<f64>,
}

/// `exp([S] angle)` for the unit screw of a revolute joint with axis `axis` through `point`.
#[inline]
pub(crate) fn revolute_exp(
    axis: &Unit<Vector3<f64>>,
    point: &Point3<f64>,
    angle: f64,
) -> Isometry3<f64> {
    let rot = UnitQuaternion::from_axis_angle(axis, angle);
    let t = point.coords - rot * point.coords;
    Isometry3::from_parts(Translation3::from(t), rot)
}

/// The rotation vector (rad) of a unit quaternion, angle in [0, π].
pub(crate) fn rotation_vector(q: &UnitQuaternion<f64>) -> Vector3<f64> {
    let (w, v) = if q.w < 0.0 {
        (-q.w, -q.imag())
    } else {
        (q.w, q.imag())
    };
    let n = v.norm();
    if n > 0.0 {
        v * (2.0 * n.atan2(w) / n)
    } else {
        v * 2.0
    }
}

/// The three values starting at `c`.
pub(crate) fn vec3(x: &[f64], c: usize) -> Vector3<f64> {
    Vector3::new(x[c], x[c + 1], x[c + 2])
}

/// The joint's displacement `X(θ)` of its second body relative to its first (described world
/// frame) for its coordinates `theta`, or its inverse when `sign < 0`. A revolute joint's is
/// computed exactly as before the other kinds existed (bit for bit).
#[inline]
pub(crate) fn displacement(g: JointGeometry<'_>, theta: &[f64], sign: f64) -> Isometry3<f64> {
    let u = g.axis.into_inner();
    match g.kind {
        JointKind::Revolute => revolute_exp(g.axis, g.point, sign * theta[0]),
        JointKind::Prismatic => Isometry3::from_parts(
            Translation3::from(u * (sign * theta[0])),
            UnitQuaternion::identity(),
        ),
        JointKind::Helical { pitch } => {
            let mut x = revolute_exp(g.axis, g.point, sign * theta[0]);
            x.translation.vector += u * (pitch * sign * theta[0]);
            x
        }
        JointKind::Cylindrical => {
            let mut x = revolute_exp(g.axis, g.point, sign * theta[0]);
            x.translation.vector += u * (sign * theta[1]);
            x
        }
        JointKind::Universal => {
            let first = revolute_exp(g.axis, g.point, sign * theta[0]);
            let second = revolute_exp(g.axis2, g.point, sign * theta[1]);
            if sign > 0.0 {
                first * second
            } else {
                second * first
            }
        }
        JointKind::Spherical => {
            let r = UnitQuaternion::from_scaled_axis(vec3(theta, 0));
            let rot = if sign > 0.0 { r } else { r.inverse() };
            let t = g.point.coords - rot * g.point.coords;
            Isometry3::from_parts(Translation3::from(t), rot)
        }
    }
}

/// The joint's screws at the current configuration (world frame, about the origin) into `out`
/// (one per coordinate), with `d` its first body's displacement, and its first axis and point
/// there (for [`crate::model::JointPlacement`]).
#[inline]
pub(crate) fn screws(
    g: JointGeometry<'_>,
    d: &Isometry3<f64>,
    theta: &[f64],
    out: &mut [Twist],
) -> (Unit<Vector3<f64>>, Point3<f64>) {
    let axis = Unit::new_unchecked(d.rotation * g.axis.into_inner());
    let point = d * g.point;
    match g.kind {
        JointKind::Revolute => out[0] = Twist::revolute(&axis, &point),
        JointKind::Prismatic => out[0] = Twist::new(Vector3::zeros(), axis.into_inner()),
        JointKind::Helical { pitch } => {
            let s = axis.into_inner();
            out[0] = Twist::new(s, point.coords.cross(&s) + s * pitch);
        }
        JointKind::Cylindrical => {
            out[0] = Twist::revolute(&axis, &point);
            out[1] = Twist::new(Vector3::zeros(), axis.into_inner());
        }
        JointKind::Universal => {
            out[0] = Twist::revolute(&axis, &point);
            let turned = UnitQuaternion::from_axis_angle(g.axis, theta[0]);
            let axis2 = Unit::new_unchecked(d.rotation * (turned * g.axis2.into_inner()));
            out[1] = Twist::revolute(&axis2, &point);
        }
        JointKind::Spherical => {
            for (k, e) in [Vector3::x_axis(), Vector3::y_axis(), Vector3::z_axis()]
                .iter()
                .enumerate()
            {
                let a = Unit::new_unchecked(d.rotation * e.into_inner());
                out[k] = Twist::revolute(&a, &point);
            }
        }
    }
    (axis, point)
}

/// `exp([δ]) exp([φ])` as a rotation vector: the spherical joint's update and predictors.
pub(crate) fn compose(delta: &Vector3<f64>, phi: &Vector3<f64>) -> Vector3<f64> {
    rotation_vector(
        &(UnitQuaternion::from_scaled_axis(*delta) * UnitQuaternion::from_scaled_axis(*phi)),
    )
}

/// The angle (rad) between the rotations of rotation vectors `a` and `b`.
pub(crate) fn distance(a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    let ra = UnitQuaternion::from_scaled_axis(*a);
    let rb = UnitQuaternion::from_scaled_axis(*b);
    rotation_vector(&(ra * rb.inverse())).norm()
}

/// Below this angle (rad) the left Jacobian's coefficients are taken from their series (two
/// terms: the next is below 1e-14 relative), where the closed forms lose digits to cancellation.
const SERIES_ANGLE: f64 = 1e-3;

/// The coefficients `a = (1 − cos t)/t²`, `b = (t − sin t)/t³` of the left Jacobian and their
/// derivatives over `t`, `a'/t` and `b'/t`.
fn left_coefficients(t: f64) -> (f64, f64, f64, f64) {
    if t < SERIES_ANGLE {
        let t2 = t * t;
        (
            0.5 - t2 / 24.0,
            1.0 / 6.0 - t2 / 120.0,
            -1.0 / 12.0 + t2 / 180.0,
            -1.0 / 60.0 + t2 / 1260.0,
        )
    } else {
        let (s, c) = t.sin_cos();
        let (t2, t3) = (t * t, t * t * t);
        let a = (1.0 - c) / t2;
        let b = (t - s) / t3;
        let da = (t * s - 2.0 * (1.0 - c)) / (t3 * t);
        let db = ((1.0 - c) / t3 - 3.0 * (t - s) / (t3 * t)) / t;
        (a, b, da, db)
    }
}

/// The left Jacobian `J_l(δ)` of SO(3) (module docs).
pub(crate) fn left_jacobian(delta: &Vector3<f64>) -> Matrix3<f64> {
    let (a, b, _, _) = left_coefficients(delta.norm());
    let k = skew(delta);
    Matrix3::identity() + k * a + k * k * b
}

/// `J̇_l v` for `δ̇ = v` (the derivative of the left Jacobian along the motion, applied to
/// the same rate; module docs).
pub(crate) fn left_jacobian_rate(delta: &Vector3<f64>, v: &Vector3<f64>) -> Vector3<f64> {
    let (a, b, da, db) = left_coefficients(delta.norm());
    let tdot_over_t = delta.dot(v);
    let (k, kv) = (skew(delta), skew(v));
    (k * (da * tdot_over_t) + kv * a + k * k * (db * tdot_over_t) + (kv * k + k * kv) * b) * v
}

/// The far anchor's rotation, rate and second derivative in the chart re-based at the near
/// anchor's rotation `phi_a` (module docs): `(δ_b, δ'_b, δ''_b)`.
pub(crate) fn rebase(
    phi_a: &Vector3<f64>,
    phi_b: &Vector3<f64>,
    u_b: &Vector3<f64>,
    w_b: &Vector3<f64>,
) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>) {
    let ra = UnitQuaternion::from_scaled_axis(*phi_a);
    let rb = UnitQuaternion::from_scaled_axis(*phi_b);
    let d = rotation_vector(&(rb * ra.inverse()));
    let j = left_jacobian(&d);
    let Some(jinv) = j.try_inverse() else {
        return (d, *u_b, *w_b);
    };
    let d1 = jinv * u_b;
    let d2 = jinv * (w_b - left_jacobian_rate(&d, &d1));
    (d, d1, d2)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `J_l` is the derivative of the exponential: `exp([δ + h v]) exp([δ])⁻¹ ≈ exp([h J_l v])`,
    /// and `J̇_l v` its derivative along `v`, by central differences (h = 1e-5: truncation
    /// h² ≈ 1e-10, rounding 1e-16/h ≈ 1e-11).
    #[test]
    fn left_jacobian_and_its_rate_match_differences() {
        let h = 1e-5;
        for (d, v) in [
            (Vector3::new(0.3, -1.2, 2.0), Vector3::new(0.7, 0.2, -0.4)),
            (
                Vector3::new(1e-4, 2e-4, -1e-4),
                Vector3::new(-0.3, 1.0, 0.5),
            ),
            (Vector3::new(2.9, 0.5, 0.1), Vector3::new(0.1, 0.1, 1.0)),
        ] {
            let r = UnitQuaternion::from_scaled_axis(d);
            let rp = UnitQuaternion::from_scaled_axis(d + v * h);
            let rm = UnitQuaternion::from_scaled_axis(d - v * h);
            let omega = (rotation_vector(&(rp * r.inverse()))
                - rotation_vector(&(rm * r.inverse())))
                / (2.0 * h);
            assert!((omega - left_jacobian(&d) * v).norm() < 1e-9, "{d}");
            let jd = (left_jacobian(&(d + v * h)) - left_jacobian(&(d - v * h))) / (2.0 * h) * v;
            assert!((jd - left_jacobian_rate(&d, &v)).norm() < 1e-8, "{d}");
        }
    }
}
