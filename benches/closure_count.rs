//! A fixed amount of work for instruction counts (valgrind's callgrind), which the machine's
//! load does not disturb: `count` full evaluations of one case, stepping through points of its
//! default scenario (the same evaluations as `benches/closure.rs`). The instructions of one
//! evaluation are the difference between a run of 2·count and one of count, over count (the
//! model's build cancels out):
//!
//! ```text
//! cargo bench --bench closure_count --no-run
//! valgrind --tool=callgrind --callgrind-out-file=/dev/null target/release/deps/closure_count-* sle3-closure 1000
//! ```
//!
//! Cases: `sle3-closed`, `sle3-closure`, `sle3-build`, `hoop<N>-closed`, `hoop<N>-closure`,
//! `hoop<N>-build` (the build alone, count ignored: compare with `-closed` and a count of 0),
//! and the joint kinds (issue 20): `kinds-rsur` (an R S U R spatial four-bar, 4 joints, 7
//! coordinates) against `kinds-7r`, the same linkage with its spherical joint written as three
//! concurrent revolute joints and its universal joint as two (with massless bodies between):
//! the same motion, one screw per revolute joint; `kinds-rrrp` (a slider-crank) against
//! `kinds-rrrr` (the same with its slider replaced by a rocker 100 m long). Prints the case and the sum of the torques (so that
//! nothing is optimized away). Figures in BENCHMARKS.md ("Loop closure").

use nalgebra::{Matrix3, Point3, Unit, Vector3};
use screwfmu::graph::{BodyId, JointId, JointKind};
use screwfmu::kinematics::{self, body_twist, body_twist_derivative};
use screwfmu::mechanisms::assembly::{self, Assembly};
use screwfmu::mechanisms::assembly::{AssemblyBody, AssemblyJoint};
use screwfmu::mechanisms::double_hoop::{self as dh, DoubleHoopParams};
use screwfmu::mechanisms::sle3;
use screwfmu::model::{Data, Model};
use screwfmu::screw::Twist;
use std::hint::black_box;

fn from_closed(closed: &Model, q0: f64, min: f64, max: f64) -> Model {
    let mut d = Data::new(closed);
    kinematics::update(closed, &mut d, q0).expect("regular configuration");
    assembly::build(&Assembly::from_model(closed, &d, min, max)).expect("assembly")
}

fn main() {
    let args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with("--"))
        .collect();
    let case = args.first().map_or("sle3-closure", String::as_str);
    let count: usize = args.get(1).and_then(|c| c.parse().ok()).unwrap_or(100);
    let mut sum = 0.0;
    if let Some(kind) = case.strip_prefix("sle3-") {
        let closed = sle3::build(&sle3::TripleSleParams::default()).expect("model");
        let model = match kind {
            "closed" => closed,
            "build" => {
                let m = from_closed(&closed, 0.1, 0.0, std::f64::consts::FRAC_PI_2);
                let anchors = m.loop_closure().map_or(0, |c| c.anchor_angles().len());
                println!("{case}: {anchors} anchors");
                return;
            }
            _ => from_closed(&closed, 0.1, 0.0, std::f64::consts::FRAC_PI_2),
        };
        let mut data = Data::new(&model);
        let mut twists = [Twist::zero(); 24];
        for k in 0..count {
            let t = 2.0 * ((k % 64) as f64 + 0.5) / 64.0;
            let (q, qd, qdd) = sle3::default_scenario(t);
            kinematics::update(&model, &mut data, q).expect("regular configuration");
            for j in 0..model.njoints() {
                sum += data.rate_ratios[j] * qd + data.accel_bias[j] * qd * qd;
            }
            for b in 0..model.nbodies() {
                twists[b] = body_twist(&data, BodyId(b as u32), qd);
                twists[12 + b] = body_twist_derivative(&data, BodyId(b as u32), qd, qdd);
            }
            black_box(&twists);
            sum += screwfmu::dynamics::inverse_dynamics(&model, &data, qd, qdd);
        }
    } else if let Some(rest) = case.strip_prefix("hoop") {
        let (n, kind) = rest.split_once('-').expect("hoop<N>-<kind>");
        let p = DoubleHoopParams {
            sides: n.parse().expect("N"),
            ..DoubleHoopParams::default()
        };
        let closed = dh::build(&p).expect("model");
        let model = match kind {
            "closed" => closed,
            "build" => {
                let m = from_closed(&closed, 10f64.to_radians(), 0.0, p.phi);
                let anchors = m.loop_closure().map_or(0, |c| c.anchor_angles().len());
                println!("{case}: {anchors} anchors");
                return;
            }
            _ => from_closed(&closed, 10f64.to_radians(), 0.0, p.phi),
        };
        let mut data = Data::new(&model);
        for k in 0..count {
            let t = 120.0 * ((k % 16) as f64 + 0.5) / 16.0;
            let (q, qd, qdd) = dh::default_scenario(t);
            kinematics::update(&model, &mut data, q).expect("regular configuration");
            for b in 0..model.nbodies() {
                black_box(kinematics::body_motion(&data, BodyId(b as u32), qd, qdd));
            }
            sum += screwfmu::dynamics::eom_terms(&model, &data).torque(qd, qdd);
        }
    }
    if let Some(kind) = case.strip_prefix("kinds-") {
        let (model, min, max) = kinds(kind);
        let mut data = Data::new(&model);
        for k in 0..count {
            let s = ((k % 64) as f64 + 0.5) / 64.0;
            let (q, qd, qdd) = (min + (max - min) * s, 1.0, 0.5);
            kinematics::update(&model, &mut data, q).expect("regular configuration");
            for b in 0..model.nbodies() {
                black_box(kinematics::body_motion(&data, BodyId(b as u32), qd, qdd));
            }
            sum += screwfmu::dynamics::inverse_dynamics(&model, &data, qd, qdd);
        }
    }
    println!("{case} x {count}: {sum}");
}

/// The joint-kind cases' models and the drive range they are evaluated over.
fn kinds(kind: &str) -> (Model, f64, f64) {
    let body = |name: &str, mass: f64, com: Vector3<f64>| AssemblyBody {
        name: name.into(),
        mass,
        com: Point3::from(com),
        inertia: Matrix3::identity() * (0.01 * mass),
    };
    let joint =
        |name: &str, p: u32, c: u32, kind: JointKind, at: Vector3<f64>, axis: Vector3<f64>| {
            AssemblyJoint {
                name: name.into(),
                parent: BodyId(p),
                child: BodyId(c),
                point: Point3::from(at),
                axis: Unit::new_normalize(axis),
                kind,
                axis2: None,
            }
        };
    let (bodies, joints, q0, min, max) = match kind {
        "rrrp" | "rrrr" => {
            // Crank 0.3, rod 1 at crank angle 0.7; the slider on the x axis.
            let th = 0.7f64;
            let b = Vector3::new(0.3 * th.cos(), 0.3 * th.sin(), 0.0);
            let x = b.x + (1.0 - b.y * b.y).sqrt();
            let c = Vector3::new(x, 0.0, 0.0);
            let z = Vector3::z();
            let last = if kind == "rrrp" {
                joint("P", 0, 3, JointKind::Prismatic, c, Vector3::x())
            } else {
                joint("D", 0, 3, JointKind::Revolute, c - Vector3::y() * 100.0, z)
            };
            (
                vec![
                    body("ground", 0.0, Vector3::zeros()),
                    body("crank", 1.0, b / 2.0),
                    body("rod", 1.0, (b + c) / 2.0),
                    body("slider", 1.0, c),
                ],
                vec![
                    joint("A", 0, 1, JointKind::Revolute, Vector3::zeros(), z),
                    joint("B", 1, 2, JointKind::Revolute, b, z),
                    joint("C", 2, 3, JointKind::Revolute, c, z),
                    last,
                ],
                th,
                0.3,
                2.5,
            )
        }
        _ => {
            // R S U R: crank 0.25 about z at the origin, coupler 1, rocker 0.8 about a tilted
            // axis at D = (1, 0, 0.1), at crank angle 0.9.
            let th = 0.9f64;
            let dpt = Vector3::new(1.0, 0.0, 0.1);
            let daxis = Vector3::new(0.1, -0.15, 1.0).normalize();
            let b = Vector3::new(0.25 * th.cos(), 0.25 * th.sin(), 0.0);
            let e1 = daxis.cross(&Vector3::z()).normalize();
            let e2 = daxis.cross(&e1);
            let on_circle = |psi: f64| dpt + (e1 * psi.cos() + e2 * psi.sin()) * 0.8;
            let f = |psi: f64| (on_circle(psi) - b).norm() - 1.0;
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
            let c = on_circle(0.5 * (lo + hi));
            let bc = c - b;
            let u1 = Vector3::new(bc.y, -bc.x, 0.4).normalize();
            let u2 = u1.cross(&Vector3::new(0.3, -0.7, 0.5)).normalize();
            let mut bodies = vec![
                body("ground", 0.0, Vector3::zeros()),
                body("crank", 1.0, b / 2.0),
                body("coupler", 1.0, (b + c) / 2.0),
                body("rocker", 1.0, (c + dpt) / 2.0),
            ];
            let z = Vector3::z();
            let mut joints = vec![
                joint("A", 0, 1, JointKind::Revolute, Vector3::zeros(), z),
                joint("D", 3, 0, JointKind::Revolute, dpt, daxis),
            ];
            if kind == "rsur" {
                joints.push(joint("B", 1, 2, JointKind::Spherical, b, z));
                let mut u = joint("C", 2, 3, JointKind::Universal, c, u1);
                u.axis2 = Some(Unit::new_normalize(u2));
                joints.push(u);
            } else {
                // B as three revolute joints about x, y, z (bodies 4, 5 between), C as two
                // (body 6 between): the serial chains of the same screws.
                bodies.push(body("b1", 0.0, b));
                bodies.push(body("b2", 0.0, b));
                bodies.push(body("c1", 0.0, c));
                joints.push(joint("Bx", 1, 4, JointKind::Revolute, b, Vector3::x()));
                joints.push(joint("By", 4, 5, JointKind::Revolute, b, Vector3::y()));
                joints.push(joint("Bz", 5, 2, JointKind::Revolute, b, Vector3::z()));
                joints.push(joint("C1", 2, 6, JointKind::Revolute, c, u1));
                joints.push(joint("C2", 6, 3, JointKind::Revolute, c, u2));
            }
            (bodies, joints, th, 0.3, 1.6)
        }
    };
    let a = Assembly {
        name: kind.into(),
        bodies,
        joints,
        fixed: BodyId(0),
        drive: JointId(0),
        drive_angle: q0,
        min,
        max,
        gravity: Vector3::new(0.0, 0.0, -9.81),
    };
    (assembly::build(&a).expect("assembly"), min, max)
}
