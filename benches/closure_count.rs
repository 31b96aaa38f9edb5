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
//! `hoop<N>-build` (the build alone, count ignored: compare with `-closed` and a count of 0). Prints the case and the sum of the torques (so that
//! nothing is optimized away). Figures in BENCHMARKS.md ("Loop closure").

use screwfmu::graph::BodyId;
use screwfmu::kinematics::{self, body_twist, body_twist_derivative};
use screwfmu::mechanisms::assembly::{self, Assembly};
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
    println!("{case} x {count}: {sum}");
}
