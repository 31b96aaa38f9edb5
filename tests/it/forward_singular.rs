//! Forward dynamics into a singular end position where the generalized inertia diverges like
//! `1/(q_end − q)`, on a mechanism with a known such point: a planar four-bar driven at its rocker,
//! whose crank and coupler become collinear (toggle) at the rocker's extreme angle. This is the
//! double hoop's situation at θ = φ, in the smallest mechanism that has it.

use nalgebra::{Isometry3, Matrix3, Point3, Translation3, Unit, UnitQuaternion, Vector3};
use screwfmu::dynamics::forward::{
    self, Coordinate, DriveInputs, DriveModel, EndStops, EventKind, ForwardConfig, ForwardState,
    StopMode,
};
use screwfmu::dynamics::{self, integrate::Tolerances};
use screwfmu::graph::{Body, BodyId, Joint, JointId};
use screwfmu::kinematics::{self, GeneralPath};
use screwfmu::model::{Data, DriveRange, Geometry, JointPlacement, Model, Placement};

const A: f64 = 1.0; // crank
const B: f64 = 2.0; // coupler
const C: f64 = 1.5; // rocker
const D: f64 = 2.0; // ground

/// Rocker angle ψ at the toggle (crank and coupler extended in line): |O_A B| = a + b.
fn psi_toggle() -> f64 {
    ((((A + B) * (A + B)) - D * D - C * C) / (2.0 * D * C)).acos()
}

#[derive(Debug)]
struct ToggleFourBar;

impl Geometry for ToggleFourBar {
    /// q = −ψ (ψ the rocker angle), so q grows towards the toggle.
    fn place(&self, q: f64, out: &mut Placement) {
        let psi = -q;
        let bpt = Vector3::new(D + C * psi.cos(), C * psi.sin(), 0.0);
        let r = bpt.norm();
        let gamma = ((A * A + r * r - B * B) / (2.0 * A * r))
            .clamp(-1.0, 1.0)
            .acos();
        let phi1 = bpt.y.atan2(bpt.x) + gamma;
        let apt = Vector3::new(A * phi1.cos(), A * phi1.sin(), 0.0);
        let rod = |from: Vector3<f64>, to: Vector3<f64>| {
            let d = to - from;
            Isometry3::from_parts(
                Translation3::from((from + to) * 0.5),
                UnitQuaternion::from_axis_angle(&Vector3::z_axis(), d.y.atan2(d.x)),
            )
        };
        out.poses[0] = Isometry3::identity();
        out.poses[1] = rod(Vector3::zeros(), apt);
        out.poses[2] = rod(apt, bpt);
        out.poses[3] = rod(Vector3::new(D, 0.0, 0.0), bpt);
        let z = Vector3::z_axis();
        let joint = |p: Vector3<f64>, axis: Unit<Vector3<f64>>| JointPlacement {
            axis,
            point: Point3::from(p),
        };
        out.joints[0] = joint(Vector3::zeros(), z);
        out.joints[1] = joint(apt, z);
        out.joints[2] = joint(bpt, z);
        out.joints[3] = joint(Vector3::new(D, 0.0, 0.0), -z);
    }
}

fn model() -> Model {
    let rod = |name: &str, len: f64| Body {
        name: name.into(),
        mass: 1.0,
        inertia_b: Matrix3::from_diagonal(&Vector3::new(0.0, len * len / 12.0, len * len / 12.0)),
    };
    let bodies = vec![
        Body {
            name: "ground".into(),
            mass: 0.0,
            inertia_b: Matrix3::zeros(),
        },
        rod("crank", A),
        rod("coupler", B),
        rod("rocker", C),
    ];
    let j = |name: &str, p: u32, c: u32| Joint {
        name: name.into(),
        parent: BodyId(p),
        child: BodyId(c),
        kind: screwfmu::graph::JointKind::Revolute,
    };
    let joints = vec![j("OA", 0, 1), j("A", 1, 2), j("B", 2, 3), j("OB", 0, 3)];
    let psi_far = ((((B - A) * (B - A)) - D * D - C * C) / (2.0 * D * C)).acos();
    Model::new(
        "toggle four-bar",
        bodies,
        joints,
        BodyId(0),
        JointId(3),
        Vector3::zeros(),
        DriveRange {
            min: -psi_far,
            max: -psi_toggle(),
            min_included: false,
            max_included: true,
            symbol: "q",
        },
        2.0,
        Box::new(ToggleFourBar),
    )
    .unwrap()
}

fn config(mode: StopMode, coordinate: Coordinate) -> ForwardConfig {
    ForwardConfig {
        drive: DriveModel::default(),
        stops: EndStops {
            folded: -2.4,
            deployed: -psi_toggle(),
            mode,
        },
        tol: Tolerances::default(),
        max_steps: 1_000_000,
        coordinate,
    }
}

fn kinetic(m: &Model, d: &mut Data, q: f64, qd: f64) -> f64 {
    kinematics::update(m, d, q).unwrap();
    dynamics::kinetic_energy(m, d, qd)
}

#[test]
fn the_generalized_inertia_diverges_like_the_inverse_distance_to_the_toggle() {
    let m = model();
    let mut d = Data::new(&m);
    let q_end = m.drive_range.max;
    let mut products = Vec::new();
    for e in [1e-4, 1e-6, 1e-8] {
        kinematics::update(&m, &mut d, q_end - e).unwrap();
        products.push(dynamics::eom_terms(&m, &d).m * e);
    }
    // m (q_end − q) = A + B √(q_end − q) + …: it tends to a finite limit, at the rate √e.
    let (d1, d2) = (products[1] - products[0], products[2] - products[1]);
    assert!(d2.abs() < 0.15 * d1.abs(), "{products:?}");
    assert!(
        kinematics::update(&m, &mut d, q_end).is_err(),
        "the toggle is singular"
    );
}

#[test]
fn sqrt_coordinate_equals_angle_coordinate_away_from_the_toggle() {
    let m = model();
    let run = |coordinate| {
        let cfg = config(StopMode::Latch, coordinate);
        let mut d = Data::new(&m);
        let mut s = ForwardState::new(
            &m,
            &mut d,
            &GeneralPath,
            &cfg,
            0.0,
            -1.8,
            0.4,
            DriveInputs::torque(0.3),
        )
        .unwrap();
        let mut out = Vec::new();
        for k in 1..=20 {
            forward::advance(
                &m,
                &mut d,
                &GeneralPath,
                &cfg,
                &mut s,
                &DriveInputs::torque(0.3),
                k as f64 * 0.05,
            )
            .unwrap();
            out.push(s.current());
        }
        out
    };
    let a = run(Coordinate::Angle);
    let b = run(Coordinate::SqrtToDeployed);
    for (p, r) in a.iter().zip(&b) {
        // Both within the integrator tolerance (1e-10) of the same motion.
        assert!(
            (p.q - r.q).abs() < 1e-8 && (p.qd - r.qd).abs() < 1e-8,
            "{p:?} vs {r:?}"
        );
    }
}

#[test]
fn the_singular_position_is_reached_in_finite_time_without_nan_and_latches() {
    let m = model();
    let mut d = Data::new(&m);
    let cfg = config(StopMode::Latch, Coordinate::SqrtToDeployed);
    let (q0, qd0) = (-1.5, 0.5);
    let k0 = kinetic(&m, &mut d, q0, qd0);
    let inputs = DriveInputs::torque(0.0);
    let mut s = ForwardState::new(&m, &mut d, &GeneralPath, &cfg, 0.0, q0, qd0, inputs).unwrap();
    let mut events = Vec::new();
    let mut worst = 0.0f64;
    for k in 1..=400 {
        events.extend(
            forward::advance(
                &m,
                &mut d,
                &GeneralPath,
                &cfg,
                &mut s,
                &inputs,
                k as f64 * 0.01,
            )
            .unwrap(),
        );
        let p = s.current();
        assert!(
            p.q.is_finite() && p.qd.is_finite() && p.qdd.is_finite(),
            "{p:?}"
        );
        if !s.latched {
            worst = worst.max((kinetic(&m, &mut d, p.q, p.qd) - k0).abs());
        }
    }
    assert!(
        worst <= 1e-8 * k0,
        "free motion energy drift {worst:e} of {k0}"
    );
    assert_eq!(events.len(), 1, "{events:?}");
    let ev = events[0];
    assert_eq!(ev.kind, EventKind::Latched);
    // The latch takes all the kinetic energy, which is finite at the toggle although q̇ = 0 there.
    assert!((ev.energy + k0).abs() <= 1e-7 * k0, "{} vs {k0}", ev.energy);
    let p = s.current();
    assert_eq!((p.q, p.qd), (cfg.stops.deployed, 0.0));
}

#[test]
fn an_elastic_rebound_at_the_toggle_keeps_the_energy() {
    let m = model();
    let mut d = Data::new(&m);
    let cfg = config(StopMode::Rebound(1.0), Coordinate::SqrtToDeployed);
    let (q0, qd0) = (-1.5, 0.5);
    let k0 = kinetic(&m, &mut d, q0, qd0);
    let inputs = DriveInputs::torque(0.0);
    let mut s = ForwardState::new(&m, &mut d, &GeneralPath, &cfg, 0.0, q0, qd0, inputs).unwrap();
    let mut events = Vec::new();
    for k in 1..=300 {
        events.extend(
            forward::advance(
                &m,
                &mut d,
                &GeneralPath,
                &cfg,
                &mut s,
                &inputs,
                k as f64 * 0.01,
            )
            .unwrap(),
        );
    }
    assert!(
        events.iter().any(|e| e.kind == EventKind::ReboundDeployed),
        "{events:?}"
    );
    let p = s.current();
    let k = kinetic(&m, &mut d, p.q, p.qd);
    assert!((k - k0).abs() <= 1e-8 * k0, "{k} vs {k0} at {p:?}");
    // Starting exactly at the singular position is allowed at rest only.
    assert!(
        ForwardState::new(
            &m,
            &mut d,
            &GeneralPath,
            &cfg,
            0.0,
            cfg.stops.deployed,
            0.1,
            inputs
        )
        .is_err()
    );
    assert!(
        ForwardState::new(
            &m,
            &mut d,
            &GeneralPath,
            &cfg,
            0.0,
            cfg.stops.deployed,
            0.0,
            inputs
        )
        .is_ok()
    );
}
