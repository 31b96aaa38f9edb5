//! Issue 20 item 1: every joint kind of SPEC §6 through the engine (loop closure, mobility,
//! velocities, accelerations, inverse dynamics), on textbook linkages assembled at one
//! configuration:
//! - a planar slider-crank (R R R P) against its closed-form piston position, speed and
//!   acceleration;
//! - a lead screw (R H P) and a helical drive, translation = pitch · angle;
//! - spatial single loops with Σf = 7 (DOF 1): R S U R, H S U P, R C C C; and R S S R, whose
//!   DOF 2 is the classical one plus the coupler's idle rotation;
//! - an R S U R crank-rocker whose crank turns almost a full turn, so that its spherical joint
//!   passes through relative rotations near 180° (no gimbal lock);
//! - the file reader's `kind`, `pitch`, `axis2` and their errors.
//!
//! Every velocity and acceleration is checked against central differences of the placements,
//! inverse dynamics against the power balance.

use nalgebra::{Matrix3, Point3, Unit, UnitQuaternion, Vector3};
use screwfmu::dynamics;
use screwfmu::graph::{BodyId, JointId, JointKind};
use screwfmu::kinematics;
use screwfmu::mechanisms::assembly::{self, Assembly, AssemblyBody, AssemblyJoint};
use screwfmu::mechanisms::file;
use screwfmu::model::{Data, Model};

/// Central differences with step 1e-5 (rad): truncation (h²/6)·(third derivative) ≈ 2e-11 and
/// rounding (1e-16 · value / h ≈ 1e-11) for these unit-sized linkages, both below the tolerance.
const FD_H: f64 = 1e-5;
/// Accepted finite-difference error relative to the derivative's scale (a hundred times the
/// error estimate above, for the larger third derivatives near the crank-rocker's extremes).
const FD_TOL: f64 = 1e-7;
/// Closed forms against the engine: the closure tolerance (1e-12 m and rad) propagated through
/// rates of order one, with margin.
const CLOSED_FORM_TOL: f64 = 1e-10;

fn body(name: &str, com: [f64; 3]) -> AssemblyBody {
    AssemblyBody {
        name: name.into(),
        mass: 1.0,
        com: Point3::from(com),
        inertia: Matrix3::new(0.02, 0.001, 0.0, 0.001, 0.03, 0.002, 0.0, 0.002, 0.025),
    }
}

fn ground() -> AssemblyBody {
    AssemblyBody {
        name: "ground".into(),
        mass: 0.0,
        com: Point3::origin(),
        inertia: Matrix3::zeros(),
    }
}

fn joint(
    name: &str,
    bodies: (u32, u32),
    kind: JointKind,
    point: [f64; 3],
    axis: [f64; 3],
) -> AssemblyJoint {
    AssemblyJoint {
        name: name.into(),
        parent: BodyId(bodies.0),
        child: BodyId(bodies.1),
        point: Point3::from(point),
        axis: Unit::new_normalize(Vector3::from(axis)),
        kind,
        axis2: None,
    }
}

fn universal(name: &str, bodies: (u32, u32), point: [f64; 3], axis: [f64; 3]) -> AssemblyJoint {
    let u = Vector3::from(axis).normalize();
    // A second axis perpendicular to the first, in no special direction.
    let v = u.cross(&Vector3::new(0.3, -0.7, 0.5)).normalize();
    AssemblyJoint {
        axis2: Some(Unit::new_unchecked(v)),
        ..joint(name, bodies, JointKind::Universal, point, axis)
    }
}

#[allow(clippy::too_many_arguments)]
fn assembly(
    name: &str,
    bodies: Vec<AssemblyBody>,
    joints: Vec<AssemblyJoint>,
    drive: u32,
    angle: f64,
    min: f64,
    max: f64,
) -> Assembly {
    Assembly {
        name: name.into(),
        bodies,
        joints,
        fixed: BodyId(0),
        drive: JointId(drive),
        drive_angle: angle,
        min,
        max,
        gravity: Vector3::new(0.0, -9.81, -3.0),
    }
}

/// Crank r, rod l, slider on the x axis; crank angle θ0.
const R: f64 = 0.3;
const L: f64 = 1.0;

/// Piston position x(θ) of the slider-crank and its first two derivatives (Norton, *Design of
/// Machinery*, §13.2, the exact expressions): `x = r cos θ + √(l² − r² sin² θ)`.
fn piston(theta: f64) -> (f64, f64, f64) {
    let (s, c) = theta.sin_cos();
    let root = (L * L - R * R * s * s).sqrt();
    let x = R * c + root;
    let v = -R * s - R * R * s * c / root;
    let a = -R * c - R * R * ((2.0 * theta).cos() / root + R * R * s * s * c * c / root.powi(3));
    (x, v, a)
}

/// The slider-crank (R R R P) in the x–y plane at crank angle θ0: ground 0, crank 1, rod 2,
/// slider 3; joints A (drive), B, C revolute about z, P prismatic along x.
fn slider_crank() -> Model {
    let th = 0.7f64;
    let b = [R * th.cos(), R * th.sin(), 0.0];
    let x = piston(th).0;
    let a = assembly(
        "SliderCrank",
        vec![
            ground(),
            body("crank", [b[0] / 2.0, b[1] / 2.0, 0.0]),
            body("rod", [(b[0] + x) / 2.0, b[1] / 2.0, 0.0]),
            body("slider", [x, 0.0, 0.0]),
        ],
        vec![
            joint("A", (0, 1), JointKind::Revolute, [0.0; 3], [0.0, 0.0, 1.0]),
            joint("B", (1, 2), JointKind::Revolute, b, [0.0, 0.0, 1.0]),
            joint(
                "C",
                (2, 3),
                JointKind::Revolute,
                [x, 0.0, 0.0],
                [0.0, 0.0, 1.0],
            ),
            joint(
                "P",
                (0, 3),
                JointKind::Prismatic,
                [x, 0.0, 0.0],
                [1.0, 0.0, 0.0],
            ),
        ],
        0,
        th,
        0.2,
        2.8,
    );
    assembly::build(&a).unwrap()
}

/// The coordinate of joint `name`'s first coordinate (rad or m from the described configuration).
fn coordinate(m: &Model, d: &Data, name: &str) -> f64 {
    let j = m.joint_id(name).unwrap();
    d.joint_angles()[m.topology.offsets[j.index()]]
}

fn rate(m: &Model, d: &Data, name: &str) -> (f64, f64) {
    let c = m.topology.offsets[m.joint_id(name).unwrap().index()];
    (d.rate_ratios[c], d.accel_bias[c])
}

#[test]
fn the_slider_crank_follows_its_closed_form_piston_motion() {
    let m = slider_crank();
    let mut d = Data::new(&m);
    let x0 = piston(0.7).0;
    let slider = m.body_id("slider").unwrap();
    for k in 0..=24 {
        let th = 0.25 + 2.5 * k as f64 / 24.0;
        kinematics::update(&m, &mut d, th).unwrap();
        let (x, v, a) = piston(th);
        let (u, w) = rate(&m, &d, "P");
        assert!(
            (coordinate(&m, &d, "P") - (x - x0)).abs() <= CLOSED_FORM_TOL,
            "x at {th}"
        );
        assert!(
            (u - v).abs() <= CLOSED_FORM_TOL,
            "speed at {th}: {u} vs {v}"
        );
        assert!(
            (w - a).abs() <= CLOSED_FORM_TOL,
            "acceleration at {th}: {w} vs {a}"
        );
        // The slider body itself: position, velocity and acceleration of its centre of mass.
        let p = d.placement.poses[slider.index()].translation.vector;
        assert!((p - Vector3::new(x, 0.0, 0.0)).amax() <= CLOSED_FORM_TOL);
        let vb = kinematics::com_velocity(&d, slider, 1.0);
        let ab = kinematics::com_acceleration(&d, slider, 1.0, 0.0);
        assert!((vb - Vector3::new(v, 0.0, 0.0)).amax() <= CLOSED_FORM_TOL);
        assert!((ab - Vector3::new(a, 0.0, 0.0)).amax() <= CLOSED_FORM_TOL);
    }
}

/// Mobility figures (rank, DOF, Grübler–Kutzbach) at the described configuration.
fn mobility(m: &Model, q: f64) -> (usize, usize, i64) {
    let d = Data::new(m);
    let r = kinematics::mobility(m, &d, q).unwrap();
    (r.rank, r.dof, r.gruebler_kutzbach)
}

/// The slider-crank is planar: spatial Grübler–Kutzbach gives 6(4 − 4 − 1) + 4 = −2, the screw
/// rank 3 (of 6 rows: 3 redundant) gives DOF 1, as the planar count 3(4 − 1 − 4) + 4 = 1 does
/// (Lynch & Park, *Modern Robotics*, §2.2, the slider-crank among the planar examples).
#[test]
fn the_slider_crank_has_dof_one_by_the_screw_rank() {
    let m = slider_crank();
    assert_eq!(mobility(&m, 0.7), (3, 1, -2));
    assert_eq!(m.ncoords(), 4);
}

/// The R S x R linkage's rocker pivot D and its axis (tilted out of the plane).
fn rsxr_rocker() -> (Vector3<f64>, Vector3<f64>) {
    (
        Vector3::new(1.0, 0.0, 0.1),
        Vector3::new(0.1, -0.15, 1.0).normalize(),
    )
}

/// The R S x R linkage's spherical joint B and third joint C at crank angle θ0: C on the
/// rocker's circle about D (radius 0.8, in the plane ⊥ its axis) at distance 1 from B, in the
/// upper assembly mode.
fn rsxr_points(theta0: f64) -> (Vector3<f64>, Vector3<f64>) {
    let (dpt, daxis) = rsxr_rocker();
    let b = Vector3::new(0.25 * theta0.cos(), 0.25 * theta0.sin(), 0.0);
    let e1 = daxis.cross(&Vector3::z()).normalize();
    let e1 = if e1.x > 0.0 { e1 } else { -e1 };
    let e2 = daxis.cross(&e1);
    let on_circle = |psi: f64| dpt + (e1 * psi.cos() + e2 * psi.sin()) * 0.8;
    let f = |psi: f64| (on_circle(psi) - b).norm() - 1.0;
    // Bisection for ψ in (0, π).
    let (mut lo, mut hi) = (0.0f64, std::f64::consts::PI);
    if f(lo) > 0.0 {
        std::mem::swap(&mut lo, &mut hi);
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(mid) > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    (b, on_circle(0.5 * (lo + hi)))
}

/// An R S U R (or R S S R) spatial four-bar: ground 0, crank 1, coupler 2, rocker 3; ground
/// pivots A at the origin (axis z) and D at (1, 0, 0.1) (axis tilted out of the plane), crank
/// 0.25, coupler about 1, rocker about 0.8: a crank-rocker (Grashof: 0.25 + 1.0 < 0.8 + 1.0),
/// assembled at crank angle θ0.
fn rsxr(third: JointKind, first: JointKind, theta0: f64, min: f64, max: f64) -> Assembly {
    let a = [0.0, 0.0, 0.0];
    let (dpt, daxis) = rsxr_rocker();
    let (b, c) = rsxr_points(theta0);
    let (b, c) = ([b.x, b.y, b.z], [c.x, c.y, c.z]);
    let mid = |p: [f64; 3], q: [f64; 3]| {
        [
            (p[0] + q[0]) / 2.0,
            (p[1] + q[1]) / 2.0,
            (p[2] + q[2]) / 2.0,
        ]
    };
    let bc = [c[0] - b[0], c[1] - b[1], c[2] - b[2]];
    let third_joint = match third {
        JointKind::Universal => universal("C", (2, 3), c, [bc[1], -bc[0], 0.4]),
        kind => joint("C", (2, 3), kind, c, [0.0, 0.0, 1.0]),
    };
    let dp = [dpt.x, dpt.y, dpt.z];
    let first_axis = if matches!(first, JointKind::Prismatic) {
        [0.2, 1.0, 0.1]
    } else {
        [0.0, 0.0, 1.0]
    };
    assembly(
        "Rsxr",
        vec![
            ground(),
            body("crank", mid(a, b)),
            body("coupler", mid(b, c)),
            body("rocker", mid(c, dp)),
        ],
        vec![
            joint("A", (0, 1), first, a, first_axis),
            joint("B", (1, 2), JointKind::Spherical, b, [0.0, 0.0, 1.0]),
            third_joint,
            joint(
                "D",
                (3, 0),
                JointKind::Revolute,
                dp,
                [daxis.x, daxis.y, daxis.z],
            ),
        ],
        0,
        theta0,
        min,
        max,
    )
}

/// R S S R: DOF 2 = the crank's and the coupler's idle spin about its S–S line; the screw rank
/// sees both (6 of 8 coordinates), as Grübler–Kutzbach 6(4 − 4 − 1) + 1 + 3 + 3 + 1 = 2 does
/// (Waldron & Kinzel, *Kinematics, Dynamics, and Design of Machinery*, §1.8: the RSSR's
/// passive degree of freedom). With a universal joint for one S (R S U R) the spin is gone:
/// DOF 1 = 6(4 − 4 − 1) + 7.
#[test]
fn spatial_four_bars_have_their_textbook_mobility() {
    let rssr = assembly::build(&rsxr(
        JointKind::Spherical,
        JointKind::Revolute,
        0.9,
        0.1,
        2.0,
    ))
    .unwrap();
    assert_eq!(mobility(&rssr, 0.9), (6, 2, 2));
    // The idle spin is one of the free motions: the coupler turning about its S–S line with
    // crank and rocker still, rates d at B (coupler relative to crank) and −d at C (rocker
    // relative to coupler) along the line's direction d, is in the null space of the screw
    // constraint matrix (the described configuration: every frame has the world's axes).
    let screws = kinematics::screws_at(&rssr, 0.9).unwrap();
    let a = kinematics::constraint_matrix(&rssr, &screws, false);
    let (pb, pc) = rsxr_points(0.9);
    let dir = (pc - pb).normalize();
    let spin =
        nalgebra::DVector::from_vec(vec![0.0, dir.x, dir.y, dir.z, -dir.x, -dir.y, -dir.z, 0.0]);
    // Sums of a few products of unit-sized numbers: rounding below 1e-15.
    assert!((&a * &spin).amax() <= 1e-15, "{}", (&a * &spin).amax());
    let rsur = assembly::build(&rsxr(
        JointKind::Universal,
        JointKind::Revolute,
        0.9,
        0.1,
        2.0,
    ))
    .unwrap();
    assert_eq!(mobility(&rsur, 0.9), (6, 1, 1));
    assert_eq!(rsur.ncoords(), 7);
}

/// Poses against twists and twists against accelerations, by central differences, for every
/// body; every coordinate's rate against the difference of its values (a spherical joint's
/// angular velocity against the rotation between its neighbouring rotations) and its second
/// derivative against the difference of the rates.
fn finite_differences(m: &Model, qs: &[f64]) {
    let (mut d, mut lo, mut hi) = (Data::new(m), Data::new(m), Data::new(m));
    for &q in qs {
        kinematics::update(m, &mut d, q).unwrap();
        kinematics::update(m, &mut lo, q - FD_H).unwrap();
        kinematics::update(m, &mut hi, q + FD_H).unwrap();
        let scale = |v: &[screwfmu::screw::Twist]| {
            v.iter().map(|j| j.as_vector().amax()).fold(0.0, f64::max)
        };
        let (jscale, kscale) = (
            scale(&d.jacobians),
            scale(&d.kappa).max(scale(&d.jacobians)),
        );
        for k in 0..m.nbodies() {
            let b = BodyId(k as u32);
            let name = &m.bodies[k].name;
            let (pl, ph) = (&lo.placement.poses[k], &hi.placement.poses[k]);
            let v_fd = (ph.translation.vector - pl.translation.vector) / (2.0 * FD_H);
            let v = kinematics::com_velocity(&d, b, 1.0);
            assert!(
                (v - v_fd).amax() <= FD_TOL * jscale.max(1.0),
                "{name} q={q}: v {v} fd {v_fd}"
            );
            let w_fd = (ph.rotation * pl.rotation.inverse()).scaled_axis() / (2.0 * FD_H);
            let w = d.jacobians[k].angular();
            assert!(
                (w - w_fd).amax() <= FD_TOL * jscale,
                "{name} q={q}: ω {w} fd {w_fd}"
            );
            let k_fd = (hi.jacobians[k] - lo.jacobians[k]) * (0.5 / FD_H);
            assert!(
                (d.kappa[k].as_vector() - k_fd.as_vector()).amax() <= FD_TOL * kscale,
                "{name} q={q}: κ {:?} fd {:?}",
                d.kappa[k],
                k_fd
            );
        }
        let us = d.rate_ratios.iter().fold(1.0f64, |s, x| s.max(x.abs()));
        let ws = d.accel_bias.iter().fold(us, |s, x| s.max(x.abs()));
        for (j, joint) in m.joints.iter().enumerate() {
            let cs = m.topology.offsets[j]..m.topology.offsets[j + 1];
            let du: Vec<f64> = if joint.kind == JointKind::Spherical {
                let r = |x: &Data| {
                    let t = &x.joint_angles()[cs.clone()];
                    UnitQuaternion::from_scaled_axis(Vector3::new(t[0], t[1], t[2]))
                };
                let omega = (r(&hi) * r(&lo).inverse()).scaled_axis() / (2.0 * FD_H);
                omega.iter().copied().collect()
            } else {
                cs.clone()
                    .map(|c| (hi.joint_angles()[c] - lo.joint_angles()[c]) / (2.0 * FD_H))
                    .collect()
            };
            for (c, u_fd) in cs.clone().zip(du) {
                let w_fd = (hi.rate_ratios[c] - lo.rate_ratios[c]) / (2.0 * FD_H);
                assert!(
                    (d.rate_ratios[c] - u_fd).abs() <= FD_TOL * us,
                    "{} u[{c}] q={q}: {} fd {u_fd}",
                    joint.name,
                    d.rate_ratios[c]
                );
                assert!(
                    (d.accel_bias[c] - w_fd).abs() <= FD_TOL * ws,
                    "{} w[{c}] q={q}: {} fd {w_fd}",
                    joint.name,
                    d.accel_bias[c]
                );
            }
        }
    }
}

/// Power balance on a motion q(t) = q0 + a sin(ω t): the drive torque times the speed equals
/// d(K + V)/dt (central difference in time, step 1e-4 s: truncation 1e-8 of the power), to 1e-7
/// of the largest power.
fn power_balance(m: &Model, q0: f64, amplitude: f64) {
    let motion = |t: f64| {
        let (s, c) = (2.0 * t).sin_cos();
        (
            q0 + amplitude * s,
            2.0 * amplitude * c,
            -4.0 * amplitude * s,
        )
    };
    let mut d = Data::new(m);
    let mut energy = |t: f64| {
        let (q, qd, _) = motion(t);
        kinematics::update(m, &mut d, q).unwrap();
        dynamics::kinetic_energy(m, &d, qd) + dynamics::potential_energy(m, &d)
    };
    let h = 1e-4;
    let mut rows = Vec::new();
    for k in 1..30 {
        let t = 3.0 * k as f64 / 30.0;
        let rate = (energy(t + h) - energy(t - h)) / (2.0 * h);
        let (q, qd, qdd) = motion(t);
        let mut dd = Data::new(m);
        kinematics::update(m, &mut dd, q).unwrap();
        let torque = dynamics::inverse_dynamics(m, &dd, qd, qdd);
        rows.push((torque * qd, rate));
    }
    let scale = rows.iter().map(|r| r.0.abs()).fold(0.0, f64::max);
    assert!(scale > 1e-3, "the motion must do work: {scale}");
    let worst = rows.iter().map(|r| (r.0 - r.1).abs()).fold(0.0, f64::max) / scale;
    assert!(
        worst <= 1e-7,
        "{}: power balance off by {worst:e} of {scale} W",
        m.name
    );
}

#[test]
fn the_slider_crank_passes_finite_differences_and_power_balance() {
    let m = slider_crank();
    finite_differences(&m, &[0.3, 0.7, 1.4, 2.2, 2.7]);
    power_balance(&m, 1.4, 1.0);
}

#[test]
fn an_rsur_passes_finite_differences_and_power_balance() {
    let m = assembly::build(&rsxr(
        JointKind::Universal,
        JointKind::Revolute,
        0.9,
        0.1,
        2.0,
    ))
    .unwrap();
    finite_differences(&m, &[0.2, 0.9, 1.5, 1.9]);
    power_balance(&m, 1.0, 0.7);
}

/// H S U P: a helical drive at the ground, a prismatic joint at the other end (its axis not in
/// the plane of the linkage): Σf = 1 + 3 + 2 + 1 = 7, DOF 1.
#[test]
fn an_hsup_passes_finite_differences_and_power_balance() {
    let mut a = rsxr(
        JointKind::Universal,
        JointKind::Helical { pitch: 0.05 },
        0.9,
        0.1,
        2.0,
    );
    a.joints[3] = joint(
        "D",
        (3, 0),
        JointKind::Prismatic,
        [1.0, 0.0, 0.1],
        [0.3, 0.8, 0.5],
    );
    let m = assembly::build(&a).unwrap();
    assert_eq!(mobility(&m, 0.9), (6, 1, 1));
    finite_differences(&m, &[0.3, 0.9, 1.6]);
    power_balance(&m, 0.9, 0.6);
}

/// R C C C: the spatial four-bar of one revolute and three cylindrical joints, Σf = 7, DOF 1
/// (Hartenberg & Denavit, *Kinematic Synthesis of Linkages*, §12: the RCCC linkage), with
/// skew axes so that every cylindrical joint turns and slides.
#[test]
fn an_rccc_has_dof_one_and_passes_finite_differences() {
    let a = assembly(
        "Rccc",
        vec![
            ground(),
            body("l1", [0.2, 0.1, 0.0]),
            body("l2", [0.6, 0.5, 0.2]),
            body("l3", [0.9, 0.2, 0.1]),
        ],
        vec![
            joint("A", (0, 1), JointKind::Revolute, [0.0; 3], [0.0, 0.0, 1.0]),
            joint(
                "B",
                (1, 2),
                JointKind::Cylindrical,
                [0.4, 0.2, 0.0],
                [0.3, 0.1, 1.0],
            ),
            joint(
                "C",
                (2, 3),
                JointKind::Cylindrical,
                [0.9, 0.6, 0.3],
                [1.0, 0.2, 0.4],
            ),
            joint(
                "D",
                (3, 0),
                JointKind::Cylindrical,
                [1.0, 0.0, 0.0],
                [0.2, 1.0, 0.3],
            ),
        ],
        0,
        0.5,
        0.3,
        0.7,
    );
    let m = assembly::build(&a).unwrap();
    assert_eq!(mobility(&m, 0.5), (6, 1, 1));
    finite_differences(&m, &[0.4, 0.5, 0.6]);
    power_balance(&m, 0.5, 0.15);
}

/// A lead screw: the screw turns in the ground (R, the drive), the nut slides in the ground (P)
/// and rides the screw (H, pitch p): the nut's translation is p times the helical joint's angle,
/// which is minus the screw's turn (the nut does not turn). The rank is 2 of 3 coordinates (4
/// redundant rows: the joints are coaxial), so DOF 1 where Grübler–Kutzbach's count,
/// 6(3 − 3 − 1) + 3 = −3, blind to the redundancy, says the screw cannot turn.
#[test]
fn a_lead_screw_translates_by_pitch_times_angle() {
    let p = 0.004 / std::f64::consts::TAU; // 4 mm per turn
    let a = assembly(
        "LeadScrew",
        vec![
            ground(),
            body("screw", [0.0, 0.0, 0.3]),
            body("nut", [0.0, 0.0, 0.2]),
        ],
        vec![
            joint("R", (0, 1), JointKind::Revolute, [0.0; 3], [0.0, 0.0, 1.0]),
            joint(
                "H",
                (1, 2),
                JointKind::Helical { pitch: p },
                [0.0; 3],
                [0.0, 0.0, 1.0],
            ),
            joint(
                "P",
                (0, 2),
                JointKind::Prismatic,
                [0.0, 0.0, 0.2],
                [0.0, 0.0, 1.0],
            ),
        ],
        0,
        0.0,
        -20.0,
        20.0,
    );
    let m = assembly::build(&a).unwrap();
    assert_eq!(mobility(&m, 0.0), (2, 1, -3));
    let mut d = Data::new(&m);
    for q in [-15.0, -3.0, 0.5, 12.0] {
        kinematics::update(&m, &mut d, q).unwrap();
        let (h, x) = (coordinate(&m, &d, "H"), coordinate(&m, &d, "P"));
        assert!((h + q).abs() <= CLOSED_FORM_TOL * 20.0, "H {h} at {q}");
        assert!((x - p * h).abs() <= CLOSED_FORM_TOL, "x {x} at {q}");
        assert!(rate(&m, &d, "P").1.abs() <= CLOSED_FORM_TOL);
        assert!((rate(&m, &d, "P").0 + p).abs() <= CLOSED_FORM_TOL);
    }
    power_balance(&m, 0.0, 10.0);
}

/// A helical drive on an open chain: the body's displacement along the axis is pitch times the
/// drive angle, its twist `(u; r × u + p u)`.
#[test]
fn a_helical_drive_moves_its_body_by_pitch_times_angle() {
    let p = -0.02;
    let a = assembly(
        "Helix",
        vec![ground(), body("nut", [0.1, 0.0, 0.0])],
        vec![joint(
            "H",
            (0, 1),
            JointKind::Helical { pitch: p },
            [0.0, 0.0, 0.0],
            [0.0, 0.0, 2.0],
        )],
        0,
        0.3,
        -10.0,
        10.0,
    );
    let m = assembly::build(&a).unwrap();
    let mut d = Data::new(&m);
    for q in [-8.0, 0.3, 5.0] {
        kinematics::update(&m, &mut d, q).unwrap();
        let pose = &d.placement.poses[1];
        let turn = q - 0.3;
        let want = Vector3::new(0.1 * turn.cos(), 0.1 * turn.sin(), p * turn);
        assert!((pose.translation.vector - want).amax() <= 1e-14 * (1.0 + turn.abs()));
        let j = d.jacobians[1].as_vector();
        assert_eq!((j[0], j[1], j[2]), (0.0, 0.0, 1.0));
        assert!((j[5] - p).abs() <= 1e-16);
    }
}

/// The R S U R crank-rocker driven almost a full crank turn: the coupler's rotation relative to
/// the crank, held by the spherical joint, passes near 180° and through it (where a rotation
/// vector flips and Euler angles would lock); its rotation vector stays that of the bodies'
/// relative rotation and its rates pass finite differences all along.
#[test]
fn a_spherical_joint_turns_through_half_a_turn_without_gimbal_lock() {
    let m = assembly::build(&rsxr(
        JointKind::Universal,
        JointKind::Revolute,
        0.9,
        0.05,
        6.2,
    ))
    .unwrap();
    let lc = m.loop_closure().unwrap();
    assert_eq!(
        lc.stops(),
        (None, None),
        "the crank turns through its whole range"
    );
    let mut d = Data::new(&m);
    let b = m.topology.offsets[m.joint_id("B").unwrap().index()];
    let mut largest = 0.0f64;
    let mut qs = Vec::new();
    for k in 0..=60 {
        let q = 0.1 + 6.05 * k as f64 / 60.0;
        kinematics::update(&m, &mut d, q).unwrap();
        let t = &d.joint_angles()[b..b + 3];
        let phi = Vector3::new(t[0], t[1], t[2]);
        let (crank, coupler) = (&d.placement.poses[1], &d.placement.poses[2]);
        // Both bodies' frames had the world's axes in the described configuration.
        let rel = crank.rotation.inverse() * coupler.rotation;
        let joint = UnitQuaternion::from_scaled_axis(phi);
        assert!(
            rel.angle_to(&joint) <= 1e-11,
            "q={q}: {}",
            rel.angle_to(&joint)
        );
        if phi.norm() > largest {
            largest = phi.norm();
        }
        if phi.norm() > 2.9 {
            qs.push(q);
        }
    }
    assert!(largest > 3.0, "the relative rotation reaches {largest} rad");
    qs.push(3.0);
    finite_differences(&m, &qs);
}

const SLIDER_CRANK_FILE: &str = r#"
name = "SliderCrankFile"
fixed = "ground"

[drive]
joint = "A"
angle = 0.7
min = 0.2
max = 2.8

[[body]]
name = "ground"
[[body]]
name = "crank"
mass = 1.0
com = [0.11, 0.1, 0.0]
inertia = [0.01, 0.01, 0.01, 0.0, 0.0, 0.0]
[[body]]
name = "rod"
mass = 1.0
com = [0.6, 0.1, 0.0]
inertia = [0.01, 0.01, 0.01, 0.0, 0.0, 0.0]
[[body]]
name = "slider"
mass = 1.0
com = [1.2, 0.0, 0.0]
inertia = [0.01, 0.01, 0.01, 0.0, 0.0, 0.0]

[[joint]]
name = "A"
bodies = ["ground", "crank"]
point = [0.0, 0.0, 0.0]
axis = [0.0, 0.0, 1.0]
[[joint]]
name = "B"
bodies = ["crank", "rod"]
point = [0.22945265618534655, 0.1932653061713073, 0.0]
axis = [0.0, 0.0, 1.0]
[[joint]]
name = "C"
bodies = ["rod", "slider"]
point = [1.2105991903129003, 0.0, 0.0]
axis = [0.0, 0.0, 1.0]
[[joint]]
name = "P"
bodies = ["ground", "slider"]
kind = "prismatic"
axis = [2.0, 0.0, 0.0]
"#;

#[test]
fn a_file_with_joint_kinds_reads_writes_back_and_moves() {
    let f = file::parse(SLIDER_CRANK_FILE, "slider.toml").unwrap();
    let a = f.assembly();
    assert_eq!(a.joints[3].kind, JointKind::Prismatic);
    assert_eq!(a.joints[3].point, Point3::origin());
    let again = file::parse(&f.to_toml(), "again.toml").unwrap();
    assert_eq!(again.assembly(), a);
    let m = assembly::build(a).unwrap();
    let mut d = Data::new(&m);
    kinematics::update(&m, &mut d, 1.2).unwrap();
    let x0 = 1.2105991903129003;
    let (x, _, _) = piston(1.2);
    // The file's B and C are the closed form's at θ = 0.7 written to 17 digits.
    assert!((coordinate(&m, &d, "P") - (x - x0)).abs() <= 1e-12);
    // Every other kind round-trips too.
    let text = SLIDER_CRANK_FILE.replace(
        "name = \"C\"\nbodies = [\"rod\", \"slider\"]\npoint = [1.2105991903129003, 0.0, 0.0]\naxis = [0.0, 0.0, 1.0]",
        "name = \"C\"\nbodies = [\"rod\", \"slider\"]\nkind = \"universal\"\npoint = [1.2105991903129003, 0.0, 0.0]\naxis = [0.0, 0.0, 1.0]\naxis2 = [0.0, 1.0, 0.0]",
    ).replace(
        "name = \"B\"\nbodies = [\"crank\", \"rod\"]\n",
        "name = \"B\"\nbodies = [\"crank\", \"rod\"]\nkind = \"helical\"\npitch = 0.01\n",
    );
    let f = file::parse(&text, "kinds.toml").unwrap();
    assert_eq!(
        f.assembly().joints[1].kind,
        JointKind::Helical { pitch: 0.01 }
    );
    assert!(f.assembly().joints[2].axis2.is_some());
    let again = file::parse(&f.to_toml(), "again.toml").unwrap();
    assert_eq!(again.assembly(), f.assembly());
}

/// One error per mistake, on one line naming the file, the line and the key.
#[test]
fn joint_kind_mistakes_are_one_line_errors_naming_file_line_and_key() {
    let joint_p = "name = \"P\"\nbodies = [\"ground\", \"slider\"]\nkind = \"prismatic\"\naxis = [2.0, 0.0, 0.0]";
    let cases: [(&str, String, &str, &str); 6] = [
        (
            "unknown kind",
            SLIDER_CRANK_FILE.replace("kind = \"prismatic\"", "kind = \"ball\""),
            "'kind' of joint 'P' is 'ball'",
            "bad.toml:47:",
        ),
        (
            "pitch 0",
            SLIDER_CRANK_FILE.replace("kind = \"prismatic\"", "kind = \"helical\"\npitch = 0.0\npoint = [0.0, 0.0, 0.0]"),
            "'pitch' of joint 'P' is 0",
            "bad.toml:48:",
        ),
        (
            "helical without pitch",
            SLIDER_CRANK_FILE.replace("kind = \"prismatic\"", "kind = \"helical\"\npoint = [0.0, 0.0, 0.0]"),
            "missing key 'pitch' in joint 'P'",
            "bad.toml:44:",
        ),
        (
            "axis2 not perpendicular",
            SLIDER_CRANK_FILE.replace(joint_p, "name = \"P\"\nbodies = [\"ground\", \"slider\"]\nkind = \"universal\"\npoint = [1.0, 0.0, 0.0]\naxis = [2.0, 0.0, 0.0]\naxis2 = [1.0, 1.0, 0.0]"),
            "'axis2' of joint 'P' is not perpendicular to its axis",
            "bad.toml:50:",
        ),
        (
            "pitch on a prismatic joint",
            SLIDER_CRANK_FILE.replace("kind = \"prismatic\"", "kind = \"prismatic\"\npitch = 0.1"),
            "only a helical joint has a pitch",
            "bad.toml:48:",
        ),
        (
            "a drive on a spherical joint",
            SLIDER_CRANK_FILE.replace(
                "name = \"A\"\nbodies = [\"ground\", \"crank\"]\n",
                "name = \"A\"\nbodies = [\"ground\", \"crank\"]\nkind = \"spherical\"\n",
            ).replace("point = [0.0, 0.0, 0.0]\naxis = [0.0, 0.0, 1.0]\n[[joint]]\nname = \"B\"", "point = [0.0, 0.0, 0.0]\n[[joint]]\nname = \"B\""),
            "drive.joint 'A' is a spherical joint",
            "bad.toml:6:",
        ),
    ];
    for (what, text, message, at) in cases {
        let e = file::parse(&text, "bad.toml").unwrap_err().to_string();
        assert!(!e.contains('\n'), "{what}: {e}");
        assert!(e.contains(message), "{what}: {e}");
        assert!(e.starts_with(at), "{what}: {e}");
    }
}
