//! Mobility of textbook mechanisms with known answers, and of the triple-SLE unit (SPEC §1).

use nalgebra::{Isometry3, Matrix3, Point3, Translation3, Unit, UnitQuaternion, Vector3};
use screwfmu::graph::{Body, BodyId, Joint, JointId};
use screwfmu::kinematics::{self, KinematicsError, mobility_at};
use screwfmu::mechanisms::sle3;
use screwfmu::model::{Data, DriveRange, Geometry, JointPlacement, Model, Placement};

/// A single closed loop of revolute joints `0 → 1 → … → n−1 → 0` frozen at one configuration:
/// joint k joins body k to body k+1 (mod n). Enough for the rank of the constraint matrix.
/// Joint axes (direction, point) of a loop.
type Axes = Vec<(Vector3<f64>, Point3<f64>)>;

#[derive(Debug, Clone)]
struct FrozenLoop {
    axes: Axes,
}

impl Geometry for FrozenLoop {
    fn place(&self, _q: f64, out: &mut Placement) {
        for (k, (a, p)) in self.axes.iter().enumerate() {
            out.joints[k] = JointPlacement {
                axis: Unit::new_normalize(*a),
                point: *p,
            };
            out.poses[k] =
                Isometry3::from_parts(Translation3::from(p.coords), UnitQuaternion::identity());
        }
    }
}

fn single_loop(name: &str, axes: Axes) -> Model {
    let n = axes.len();
    let bodies = (0..n)
        .map(|k| Body {
            name: format!("b{k}"),
            mass: 1.0,
            inertia_b: Matrix3::identity(),
        })
        .collect();
    let joints = (0..n)
        .map(|k| Joint {
            name: format!("J{k}"),
            parent: BodyId(k as u32),
            child: BodyId(((k + 1) % n) as u32),
            kind: screwfmu::graph::JointKind::Revolute,
        })
        .collect();
    Model::new(
        name,
        bodies,
        joints,
        BodyId(0),
        JointId(0),
        Vector3::zeros(),
        DriveRange {
            min: -10.0,
            max: 10.0,
            min_included: false,
            max_included: false,
            symbol: "q",
        },
        1.0,
        Box::new(FrozenLoop { axes }),
    )
    .unwrap()
}

fn planar(points: &[(f64, f64)]) -> Axes {
    points
        .iter()
        .map(|&(x, y)| (Vector3::z(), Point3::new(x, y, 0.0)))
        .collect()
}

#[test]
fn planar_four_bar_has_one_dof() {
    let m = single_loop(
        "four-bar",
        planar(&[(0.0, 0.0), (0.3, 0.8), (1.9, 1.1), (2.0, 0.0)]),
    );
    let r = mobility_at(&m, 0.0).unwrap();
    assert_eq!(
        (r.loops, r.rows, r.rank, r.dof, r.redundant),
        (1, 6, 3, 1, 3)
    );
    assert_eq!(r.gruebler_kutzbach, -2);
    // A 1-DOF mechanism is solved: the coupler-rocker rates follow from the crank's.
    let mut d = Data::new(&m);
    kinematics::update(&m, &mut d, 0.0).unwrap();
    assert!(d.closure_residual < 1e-14);
}

#[test]
fn planar_five_bar_has_two_dof_and_is_not_silently_solved() {
    let m = single_loop(
        "five-bar",
        planar(&[(0.0, 0.0), (0.2, 0.9), (1.1, 1.4), (2.1, 0.8), (2.0, 0.0)]),
    );
    let r = mobility_at(&m, 0.0).unwrap();
    assert_eq!((r.rank, r.dof), (3, 2));
    let mut d = Data::new(&m);
    let err = kinematics::update(&m, &mut d, 0.0).unwrap_err();
    assert!(
        matches!(
            err,
            KinematicsError::Singular {
                rank: 3,
                needed: 4,
                ..
            }
        ),
        "{err}"
    );
}

/// Standard Denavit–Hartenberg transform Rot_z(θ) Trans_x(a) Rot_x(α) (d = 0).
fn dh(theta: f64, a: f64, alpha: f64) -> Isometry3<f64> {
    Isometry3::rotation(Vector3::z() * theta)
        * Isometry3::translation(a, 0.0, 0.0)
        * Isometry3::rotation(Vector3::x() * alpha)
}

/// The four joint axes of a Bennett linkage (a/sin α = b/sin β) at crank angle θ1, and the
/// closure error of the chain.
fn bennett(theta1: f64) -> (Axes, f64) {
    let (a, alpha) = (1.0, 0.5f64);
    let beta = 1.1f64;
    let b = a * beta.sin() / alpha.sin();
    // tan(θ1/2) tan(θ2/2) = sin((β + α)/2) / sin((β − α)/2); θ3 = −θ1, θ4 = −θ2.
    let k = ((beta + alpha) / 2.0).sin() / ((beta - alpha) / 2.0).sin();
    let theta2 = 2.0 * (k / (theta1 / 2.0).tan()).atan();
    let links = [
        (theta1, a, alpha),
        (theta2, b, beta),
        (-theta1, a, alpha),
        (-theta2, b, beta),
    ];
    let mut frame = Isometry3::identity();
    let mut axes = Vec::new();
    for &(th, len, tw) in &links {
        axes.push((
            frame.rotation * Vector3::z(),
            Point3::from(frame.translation.vector),
        ));
        frame *= dh(th, len, tw);
    }
    let closure = frame.translation.vector.norm() + frame.rotation.angle();
    (axes, closure)
}

#[test]
fn bennett_linkage_has_one_dof_where_gruebler_says_minus_two() {
    for theta1 in [0.7, 1.3, 2.2] {
        let (axes, closure) = bennett(theta1);
        assert!(
            closure < 1e-12,
            "the Bennett chain does not close: {closure}"
        );
        let m = single_loop("Bennett", axes);
        let r = mobility_at(&m, 0.0).unwrap();
        assert_eq!(
            (r.rank, r.dof, r.gruebler_kutzbach),
            (3, 1, -2),
            "at θ1 = {theta1}"
        );
    }
    // Changing one twist angle breaks Bennett's condition: the 4R loop is then rigid.
    let (mut axes, _) = bennett(0.7);
    axes[1].0 = (axes[1].0 + Vector3::new(0.0, 0.05, 0.02)).normalize();
    let r = mobility_at(&single_loop("perturbed Bennett", axes), 0.0).unwrap();
    assert_eq!(r.dof, 0);
}

#[test]
fn general_spatial_6r_is_rigid() {
    let axes = vec![
        (Vector3::new(0.3, -0.2, 1.0), Point3::new(0.0, 0.0, 0.0)),
        (Vector3::new(1.0, 0.4, 0.1), Point3::new(0.9, 0.1, 0.3)),
        (Vector3::new(-0.2, 1.0, 0.5), Point3::new(1.4, 1.0, -0.2)),
        (Vector3::new(0.6, 0.1, -1.0), Point3::new(0.7, 1.8, 0.4)),
        (Vector3::new(0.1, -0.9, 0.3), Point3::new(-0.3, 1.2, 0.9)),
        (Vector3::new(-1.0, 0.3, 0.4), Point3::new(-0.6, 0.4, 0.2)),
    ];
    let r = mobility_at(&single_loop("6R", axes), 0.0).unwrap();
    assert_eq!(
        (r.rank, r.dof, r.redundant, r.gruebler_kutzbach),
        (6, 0, 0, 0)
    );
}

#[test]
fn triple_sle_mobility_matches_spec() {
    let m = sle3::build(&sle3::TripleSleParams::default()).unwrap();
    let d = Data::new(&m);
    for beta in [0.05, 0.3, 0.7, 1.0, 1.3, 1.55] {
        let r = kinematics::mobility(&m, &d, beta).unwrap();
        assert_eq!(
            (
                r.bodies,
                r.joints,
                r.loops,
                r.rows,
                r.rank,
                r.dof,
                r.redundant,
                r.gruebler_kutzbach
            ),
            (12, 15, 4, 24, 14, 1, 10, -9),
            "at β = {beta}"
        );
        assert!(!r.singular);
    }
}

#[test]
fn triple_sle_flat_position_is_flagged_singular() {
    // SPEC §1/§2: at β = π/2 the rank drops to 11 (instantaneous mobility 4).
    let m = sle3::build(&sle3::TripleSleParams::default()).unwrap();
    let d = Data::new(&m);
    let r = kinematics::mobility(&m, &d, std::f64::consts::FRAC_PI_2).unwrap();
    assert_eq!((r.rank, r.dof), (11, 4));
    assert!(r.singular);
    assert_eq!(r.regular_dof, 1);
    assert!(r.to_string().contains("SINGULAR"));
}
