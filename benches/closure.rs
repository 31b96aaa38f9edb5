//! Loop closure (issue 10): the built-ins built from their assemblies (`Assembly::from_model` +
//! `assembly::build`) against their closed forms, measured in the same run.
//!
//! - Triple-SLE: one full evaluation (placement, the rates and accelerations of all 15 joints,
//!   the twists and twist derivatives of all 12 bodies, the torque by `inverse_dynamics`) per
//!   point, stepping through 64 points of the default scenario; closed form and loop closure.
//! - Double hoop N = 12, 24, 48: one full evaluation (placement, every body's motion, the torque
//!   from the equation-of-motion terms) at the default scenario's t = 30 s, and per point over
//!   16 points of the scenario; general closed-form path and loop closure.
//! - The build of each assembly model (its continuation), timed once and printed.
//!
//! Run with `cargo bench --bench closure`; figures in BENCHMARKS.md ("Loop closure").

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use screwfmu::graph::BodyId;
use screwfmu::kinematics::{self, BodyMotion, body_twist, body_twist_derivative};
use screwfmu::mechanisms::assembly::{self, Assembly};
use screwfmu::mechanisms::double_hoop::{self as dh, DoubleHoopParams};
use screwfmu::mechanisms::sle3;
use screwfmu::model::{Data, Model};
use screwfmu::{dynamics, screw::Twist};
use std::hint::black_box;
use std::time::Instant;

/// The assembly model of `closed` described at `q0`, admissible in `(min, max)`.
fn from_closed(closed: &Model, q0: f64, min: f64, max: f64) -> Model {
    let mut d = Data::new(closed);
    kinematics::update(closed, &mut d, q0).expect("regular configuration");
    let t = Instant::now();
    let m = assembly::build(&Assembly::from_model(closed, &d, min, max)).expect("assembly");
    let anchors = m.loop_closure().map_or(0, |c| c.anchor_angles().len());
    eprintln!(
        "build of {} from its assembly: {:.1} ms, {anchors} anchors",
        closed.name,
        t.elapsed().as_secs_f64() * 1e3
    );
    m
}

/// What one SLE evaluation returns (kept so that nothing is optimized away).
struct SleOut {
    rates: [f64; 15],
    accels: [f64; 15],
    twists: [Twist; 12],
    twist_derivatives: [Twist; 12],
    torque: f64,
}

fn sle_eval(model: &Model, data: &mut Data, t: f64, out: &mut SleOut) {
    let (q, qd, qdd) = sle3::default_scenario(t);
    kinematics::update(model, data, q).expect("regular configuration");
    for j in 0..model.njoints() {
        out.rates[j] = data.rate_ratios[j] * qd;
        out.accels[j] = data.rate_ratios[j] * qdd + data.accel_bias[j] * qd * qd;
    }
    for b in 0..model.nbodies() {
        let id = BodyId(b as u32);
        out.twists[b] = body_twist(data, id, qd);
        out.twist_derivatives[b] = body_twist_derivative(data, id, qd, qdd);
    }
    out.torque = dynamics::inverse_dynamics(model, data, qd, qdd);
}

fn hoop_eval(model: &Model, data: &mut Data, t: f64, out: &mut [BodyMotion]) -> f64 {
    let (q, qd, qdd) = dh::default_scenario(t);
    kinematics::update(model, data, q).expect("regular configuration");
    for (k, o) in out.iter_mut().enumerate() {
        *o = kinematics::body_motion(data, BodyId(k as u32), qd, qdd);
    }
    dynamics::eom_terms(model, data).torque(qd, qdd)
}

fn bench(c: &mut Criterion) {
    let closed = sle3::build(&sle3::TripleSleParams::default()).expect("model");
    let general = from_closed(&closed, 0.1, 0.0, std::f64::consts::FRAC_PI_2);
    let times: Vec<f64> = (0..64).map(|k| 2.0 * (k as f64 + 0.5) / 64.0).collect();
    let mut group = c.benchmark_group("sle3 full evaluation, 64 points stepping, per point");
    for (name, model) in [("closed form", &closed), ("loop closure", &general)] {
        let mut data = Data::new(model);
        let mut out = SleOut {
            rates: [0.0; 15],
            accels: [0.0; 15],
            twists: [Twist::zero(); 12],
            twist_derivatives: [Twist::zero(); 12],
            torque: 0.0,
        };
        group.bench_function(name, |b| {
            b.iter_custom(|iters| {
                let start = Instant::now();
                for _ in 0..iters {
                    for &t in &times {
                        sle_eval(model, &mut data, black_box(t), &mut out);
                        black_box(&out);
                    }
                }
                start.elapsed() / times.len() as u32
            })
        });
        black_box(out.rates[0] + out.accels[0] + out.torque);
        black_box((&out.twists, &out.twist_derivatives));
    }
    group.finish();

    let mut at30 = c.benchmark_group("hoop full evaluation at t = 30 s");
    at30.sample_size(20);
    let hoop_times: Vec<f64> = (0..16).map(|k| 120.0 * (k as f64 + 0.5) / 16.0).collect();
    let mut models = Vec::new();
    for n in [12usize, 24, 48] {
        let p = DoubleHoopParams {
            sides: n,
            ..DoubleHoopParams::default()
        };
        let closed = dh::build(&p).expect("model");
        let general = from_closed(&closed, 10f64.to_radians(), 0.0, p.phi);
        models.push((n, closed, general));
    }
    for (n, closed, general) in &models {
        for (name, model) in [("closed form", closed), ("loop closure", general)] {
            let mut data = Data::new(model);
            let mut out = vec![BodyMotion::default(); model.nbodies()];
            at30.bench_with_input(BenchmarkId::new(name, n), n, |b, _| {
                b.iter(|| black_box(hoop_eval(model, &mut data, black_box(30.0), &mut out)))
            });
        }
    }
    at30.finish();
    let mut sweep = c.benchmark_group("hoop full evaluation, 16 points stepping, per point");
    sweep.sample_size(10);
    for (n, closed, general) in &models {
        for (name, model) in [("closed form", closed), ("loop closure", general)] {
            let mut data = Data::new(model);
            let mut out = vec![BodyMotion::default(); model.nbodies()];
            sweep.bench_with_input(BenchmarkId::new(name, n), n, |b, _| {
                b.iter_custom(|iters| {
                    let start = Instant::now();
                    for _ in 0..iters {
                        for &t in &hoop_times {
                            black_box(hoop_eval(model, &mut data, black_box(t), &mut out));
                        }
                    }
                    start.elapsed() / hoop_times.len() as u32
                })
            });
        }
    }
    sweep.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
