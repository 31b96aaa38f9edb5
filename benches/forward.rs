//! Torque-driven deployment of the triple-SLE unit (issue 5's reference case): β0 = 0.3 rad at
//! rest, constant 2 N·m, gravity on, 1 s simulated at 1 ms communication steps, through the
//! engine's forward dynamics (no FMI layer). Run with `cargo bench --bench forward`; figures and
//! the accuracy against a 1e-14-tolerance reference in BENCHMARKS.md ("Forward dynamics").

use criterion::{Criterion, criterion_group, criterion_main};
use screwfmu::dynamics::forward::{
    Coordinate, DriveInputs, DriveModel, EndStops, ForwardConfig, ForwardState, StopMode, advance,
};
use screwfmu::dynamics::integrate::Tolerances;
use screwfmu::kinematics::Evaluator;
use screwfmu::kinematics::GeneralPath;
use screwfmu::mechanisms::double_hoop::{self, DoubleHoopParams, Part, fast::FastPath};
use screwfmu::mechanisms::sle3;
use screwfmu::model::{Data, Model};
use std::hint::black_box;

fn config(tol: f64) -> ForwardConfig {
    ForwardConfig {
        drive: DriveModel::default(),
        stops: EndStops {
            folded: 0.05,
            deployed: 1.5,
            mode: StopMode::Latch,
        },
        tol: Tolerances {
            rtol: tol,
            atol: tol,
            ..Tolerances::default()
        },
        max_steps: 1_000_000,
        coordinate: Coordinate::Angle,
    }
}

/// The final angle after 1 s at 1 ms communication steps.
fn deploy(model: &Model, data: &mut Data, kin: &dyn Evaluator, cfg: &ForwardConfig) -> f64 {
    let inputs = DriveInputs::torque(2.0);
    let mut s = ForwardState::new(model, data, kin, cfg, 0.0, 0.3, 0.0, inputs).expect("start");
    for k in 1..=1000 {
        advance(model, data, kin, cfg, &mut s, &inputs, k as f64 * 1e-3).expect("step");
    }
    s.current().q
}

/// The triple-SLE run with the general screw solve ([`GeneralPath`]) and with the closed-form
/// rates the FMU uses ([`sle3::evaluator`]), against the general path at tolerance 1e-14.
fn bench(c: &mut Criterion) {
    let model = sle3::build(&sle3::TripleSleParams::default()).expect("model");
    let mut data = Data::new(&model);
    let fast = sle3::evaluator();
    let reference = deploy(&model, &mut data, &GeneralPath, &config(1e-14));
    let fast_reference = deploy(&model, &mut data, &fast, &config(1e-14));
    println!(
        "reference (general path, tolerance 1e-14): β(1 s) = {reference:?}; closed-form rates: \
         {fast_reference:?} ({:.1e} apart)",
        (fast_reference - reference).abs()
    );
    for (path, kin) in [
        ("general screw solve", &GeneralPath as &dyn Evaluator),
        ("closed-form rates", &fast),
    ] {
        for tol in [1e-9, 1e-10] {
            let cfg = config(tol);
            let q = deploy(&model, &mut data, kin, &cfg);
            println!(
                "{path}, tolerance {tol:e}: |β(1 s) − reference| = {:.2e} rad",
                (q - reference).abs()
            );
            c.bench_function(
                &format!("sle3 torque-driven 1 s at 1 ms steps, {path}, tol {tol:e}"),
                |b| b.iter(|| black_box(deploy(&model, &mut data, kin, &cfg))),
            );
        }
    }
}

/// The double hoop (N = 12) deployed by a preloaded, damped torsion spring from 10° at rest,
/// 120 s at 10 ms communication steps, through the fast path, latching at φ before the end.
fn hoop_deploy(
    model: &Model,
    fast: &FastPath,
    data: &mut Data,
    cfg: &ForwardConfig,
    t_end: f64,
) -> f64 {
    let inputs = DriveInputs::torque(0.0);
    let q0 = 10f64.to_radians();
    let kin: &dyn Evaluator = fast;
    let mut s = ForwardState::new(model, data, kin, cfg, 0.0, q0, 0.0, inputs).expect("start");
    let n = (t_end / 0.01).round() as usize;
    for k in 1..=n {
        advance(model, data, kin, cfg, &mut s, &inputs, k as f64 * 0.01).expect("step");
    }
    s.current().q
}

fn bench_hoop(c: &mut Criterion) {
    let p = DoubleHoopParams::default();
    let model = double_hoop::build(&p).expect("model");
    let fast = FastPath::new(&p, Part::Hoop).expect("fast path");
    let mut data = Data::new(&model);
    let cfg = ForwardConfig {
        drive: DriveModel {
            damping: 2.0,
            coulomb: 0.0,
            spring_stiffness: 0.05,
            spring_preload: 0.4,
            spring_reference: 10f64.to_radians(),
        },
        stops: EndStops {
            folded: 1f64.to_radians(),
            deployed: p.phi,
            mode: StopMode::Latch,
        },
        tol: Tolerances::default(),
        max_steps: 10_000_000,
        coordinate: Coordinate::SqrtToDeployed,
    };
    let q = hoop_deploy(&model, &fast, &mut data, &cfg, 120.0);
    println!("hoop spring deployment: θ(120 s) = {:.6}°", q.to_degrees());
    let mut group = c.benchmark_group("hoop torque-driven");
    group.sample_size(10);
    group.bench_function("N = 12, spring, 120 s at 10 ms steps", |b| {
        b.iter(|| black_box(hoop_deploy(&model, &fast, &mut data, &cfg, 120.0)))
    });
    group.bench_function("N = 12, spring, 33 min at 10 ms steps", |b| {
        b.iter(|| black_box(hoop_deploy(&model, &fast, &mut data, &cfg, 1980.0)))
    });
    group.finish();
}

criterion_group!(benches, bench, bench_hoop);
criterion_main!(benches);
