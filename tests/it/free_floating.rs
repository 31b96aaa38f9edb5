//! A free-floating spacecraft (issue 6): the triple-SLE, torque-driven by a spring in zero
//! gravity, on the rigid bus, coupled as an FMI master couples the two FMUs (explicit,
//! Jacobi: both units advance over a communication step with the other's outputs at its start
//! held). The total angular momentum of bus + mechanism about the inertial origin must stay
//! zero to O(h), and its error must fall at first order as the communication step shrinks.
//!
//! The momentum-exact coupling of issue 12 (effector wiring with the step means, Gauss–Seidel:
//! the mechanism steps first from the bus's motion at t, the bus then with the mechanism's mean
//! bias wrench and mean mass properties over the step) is second order, and delivers the
//! latch's impulse to the bus in the step that holds it.
//!
//! The same runs through fmpy with the packaged FMUs are `tests/python/test_coupling.py`.

use nalgebra::{Matrix3, Vector3};
use screwfmu::bus::{Bus, BusLoad, BusParams, BusState, LoadInertia};
use screwfmu::dynamics::base::{BaseMotion, step_mean};
use screwfmu::dynamics::forward::DriveInputs;
use screwfmu::sim::{ForwardParam, MechanismKind, Simulation};
use screwfmu::variables::VariableTable;

/// What the master reads from the mechanism at a communication point.
struct MechOut {
    force: Vector3<f64>,
    torque: Vector3<f64>,
    mass: f64,
    com: Vector3<f64>,
    inertia: Matrix3<f64>,
    momentum: Vector3<f64>,
    angular_momentum: Vector3<f64>,
}

fn read(table: &VariableTable, out: &[f64]) -> MechOut {
    let at = |n: &str| match table.by_name(n).unwrap().role {
        screwfmu::variables::Role::Output(s) => out[s],
        _ => unreachable!(),
    };
    let v3 = |n: &str| {
        Vector3::new(
            at(&format!("{n}[1]")),
            at(&format!("{n}[2]")),
            at(&format!("{n}[3]")),
        )
    };
    let i = [1, 2, 3, 4, 5, 6].map(|k| at(&format!("inertia[{k}]")));
    MechOut {
        force: v3("base.force"),
        torque: v3("base.torque"),
        mass: at("mass"),
        com: v3("com"),
        inertia: Matrix3::new(i[0], i[3], i[5], i[3], i[1], i[4], i[5], i[4], i[2]),
        momentum: v3("momentum"),
        angular_momentum: v3("angularMomentum"),
    }
}

/// Total angular momentum (N·m·s) about the inertial origin, in the inertial frame: the bus's
/// own plus the mechanism's, from its SPEC §4 outputs (relative to B, about B's origin O) and
/// the bus's motion (rotation R, angular velocity ω in B, the attachment point's position r_O
/// and velocity v_O in I):
/// `P = R (m (Rᵀ v_O + ω × c) + p)`, `H = R (h + I_O ω + m c × Rᵀ v_O) + r_O × P`.
fn total_angular_momentum(bus: &Bus, s: &BusState, m: &MechOut) -> Vector3<f64> {
    let rot = s.attitude;
    let w = s.omega;
    let (r_o, v_o) = bus.attach_motion(s);
    let v_o_b = rot.inverse() * v_o;
    let p = rot * ((v_o_b + w.cross(&m.com)) * m.mass + m.momentum);
    let h =
        rot * (m.angular_momentum + m.inertia * w + (m.com * m.mass).cross(&v_o_b)) + r_o.cross(&p);
    let h_bus = bus.angular_momentum(s) + s.position.cross(&(s.velocity * bus.params.mass));
    h_bus + h
}

/// Runs the coupled system for `t_end` at communication step `h`: the largest |H_total| seen,
/// the largest |H| of the bus alone (the scale the total is a cancellation of), and the bus's
/// final rotation angle (rad).
fn run(h: f64, t_end: f64) -> (f64, f64, f64) {
    let kind = MechanismKind::TripleSle;
    let mech = kind.mechanism();
    let table = VariableTable::new(mech.clone());
    let mut values = mech.default_values();
    for (k, p) in mech.params.iter().enumerate() {
        if p.name.starts_with("g[") {
            values[k] = 0.0;
        }
    }
    let mut fwd = mech.forward_defaults();
    fwd.values[ForwardParam::SpringStiffness as usize] = 20.0;
    fwd.values[ForwardParam::SpringReference as usize] = 1.4;
    let cfg = mech.forward_config(&values, &fwd).unwrap();
    let q0 = 0.3;
    let mut sim = Simulation::new(&mech, &values, q0).unwrap();
    // A small bus, so that the mechanism turns it visibly; the explicit coupling is stable while
    // the mechanism's inertia about the attachment point (about 10 kg·m² here) stays well below
    // the bus's (its loads feed back through the held base motion with that ratio as gain).
    let bus = Bus::new(BusParams {
        mass: 200.0,
        inertia: Matrix3::from_diagonal(&Vector3::new(100.0, 120.0, 80.0)),
        attach: Vector3::new(0.1, -0.2, 0.5),
    })
    .unwrap();
    let mut s = BusState::default();
    let mut out = vec![0.0; sim.layout().len()];
    let mut inputs = DriveInputs::torque(0.0);
    let mut st = sim.forward_start(&cfg, 0.0, q0, 0.0, inputs).unwrap();
    let p = st.current();
    sim.evaluate_moving(p.q, p.qd, p.qdd, &inputs.base, &mut out)
        .unwrap();
    let mut load = BusLoad::default();
    let n = (t_end / h).round() as usize;
    let (mut worst, mut scale) = (0.0f64, 0.0f64);
    for k in 0..n {
        let m = read(&table, &out);
        worst = worst.max(total_angular_momentum(&bus, &s, &m).norm());
        scale = scale.max(bus.angular_momentum(&s).norm());
        // Jacobi: each unit gets the other's outputs at t_k, held over the step.
        let base = BaseMotion {
            omega: s.omega,
            alpha: bus.alpha(&s.omega, &load),
            accel: bus.attach_accel(&s, &load),
        };
        load = BusLoad {
            force: m.force,
            torque: m.torque,
        };
        inputs = DriveInputs::new(0.0, base, k as f64 * h);
        sim.forward_advance(&cfg, &mut st, &inputs, (k + 1) as f64 * h)
            .unwrap();
        bus.step(&mut s, &load, h).unwrap();
        let p = st.current();
        sim.evaluate_moving(p.q, p.qd, p.qdd, &base, &mut out)
            .unwrap();
    }
    let m = read(&table, &out);
    worst = worst.max(total_angular_momentum(&bus, &s, &m).norm());
    (worst, scale, s.attitude.angle())
}

#[test]
fn free_floating_angular_momentum_stays_zero_to_first_order() {
    let t_end = 1.0;
    let steps = [4e-3, 2e-3, 1e-3, 5e-4];
    let runs: Vec<(f64, f64, f64)> = steps.iter().map(|&h| run(h, t_end)).collect();
    let rows: Vec<(f64, f64, f64)> = steps
        .iter()
        .zip(&runs)
        .map(|(&h, r)| (h, r.0, r.2))
        .collect();
    println!("free-floating triple-SLE on a 200 kg bus, spring-driven, 1 s (Jacobi coupling):");
    println!(
        "  (the bus's own angular momentum peaks at {:.3} N·m·s; the total is its cancellation)",
        runs[3].1
    );
    println!("  h (s)     max |H_total| (N·m·s)   order   bus rotation (deg)");
    for (k, (h, e, angle)) in rows.iter().enumerate() {
        let order = if k == 0 {
            String::from("  -  ")
        } else {
            format!("{:5.2}", (rows[k - 1].1 / e).log2())
        };
        println!(
            "  {h:<8.0e}  {e:<22.3e}  {order}   {:.4}",
            angle.to_degrees()
        );
    }
    // The mechanism really turns the bus (else the momentum test proves nothing).
    assert!(
        rows[3].2.to_degrees() > 1.0,
        "bus rotation {} rad",
        rows[3].2
    );
    // The explicit coupling is first order: each halving of h halves the error (observed
    // orders near 1; 0.8 leaves room for the higher-order terms at the coarsest step).
    for w in rows.windows(2) {
        let order = (w[0].1 / w[1].1).log2();
        assert!(
            order > 0.8 && order < 1.5,
            "order {order} between h = {} and {}",
            w[0].0,
            w[1].0
        );
    }
}

/// The coupled system of [`run`] under the momentum-exact effector coupling (module docs):
/// `(largest |H_total|, largest |P_total|, the latch time if it latched, |H_total| at the end,
/// the bus's rotation angle)`. `mean = false` is the same Gauss–Seidel effector scheme with the
/// bias wrench and mass properties sampled at the step's end and the base's angular velocity
/// held (issue 6's wiring), for comparison.
fn run_effector(h: f64, t_end: f64, mean: bool) -> (f64, f64, Option<f64>, f64, f64) {
    let mech = MechanismKind::TripleSle.mechanism();
    let table = VariableTable::new(mech.clone());
    let mut values = mech.default_values();
    for (k, p) in mech.params.iter().enumerate() {
        if p.name.starts_with("g[") {
            values[k] = 0.0;
        }
    }
    let mut fwd = mech.forward_defaults();
    fwd.values[ForwardParam::SpringStiffness as usize] = 20.0;
    // Towards a reference beyond the deployment stop (1.55 rad): it latches after about 0.5 s.
    fwd.values[ForwardParam::SpringReference as usize] = 1.8;
    let cfg = mech.forward_config(&values, &fwd).unwrap();
    let q0 = 0.3;
    let mut sim = Simulation::new(&mech, &values, q0).unwrap();
    let bus = Bus::new(BusParams {
        mass: 200.0,
        inertia: Matrix3::from_diagonal(&Vector3::new(100.0, 120.0, 80.0)),
        attach: Vector3::new(0.1, -0.2, 0.5),
    })
    .unwrap();
    let g = Vector3::zeros();
    let mut s = BusState::default();
    let mut out = vec![0.0; sim.layout().len()];
    let mut st = sim
        .forward_start(&cfg, 0.0, q0, 0.0, DriveInputs::torque(0.0))
        .unwrap();
    let p = st.current();
    let mut snap = sim
        .evaluate_moving(p.q, p.qd, p.qdd, &BaseMotion::default(), &mut out)
        .unwrap();
    let m0 = read(&table, &out);
    // What the bus holds over a step: the load (bias wrench) and the rigid mass properties.
    let bias = |table: &VariableTable, out: &[f64]| {
        let at = |n: &str| match table.by_name(n).unwrap().role {
            screwfmu::variables::Role::Output(s) => out[s],
            _ => unreachable!(),
        };
        let v3 = |n: &str| {
            Vector3::new(
                at(&format!("{n}[1]")),
                at(&format!("{n}[2]")),
                at(&format!("{n}[3]")),
            )
        };
        BusLoad {
            force: v3("base.biasForce"),
            torque: v3("base.biasTorque"),
        }
    };
    let mut load = bias(&table, &out);
    let mut rigid = LoadInertia {
        mass: m0.mass,
        com: m0.com,
        inertia: m0.inertia,
    };
    let n = (t_end / h).round() as usize;
    let (mut worst_h, mut worst_p, mut h_end) = (0.0f64, 0.0f64, 0.0);
    let mut latched = None;
    for k in 0..n {
        let t = k as f64 * h;
        let o = bus.outputs_with(&s, &load, &rigid).unwrap();
        let base = BaseMotion {
            omega: o.omega,
            alpha: o.alpha,
            accel: o.accel,
        };
        // Issue 12 carries the base's angular velocity with its acceleration over the step;
        // issue 6's wiring held it (α and a_O entered the inertial loads only).
        let inputs = if mean {
            DriveInputs::new(0.0, base, t)
        } else {
            DriveInputs {
                base,
                ..DriveInputs::torque(0.0)
            }
        };
        let events = sim
            .forward_advance(&cfg, &mut st, &inputs, (k + 1) as f64 * h)
            .unwrap();
        if latched.is_none() && !events.is_empty() {
            latched = Some(events[0].t);
        }
        let p = st.current();
        let end_base = if mean { base.carried(h) } else { base };
        let end = sim
            .evaluate_moving(p.q, p.qd, p.qdd, &end_base, &mut out)
            .unwrap();
        let m = read(&table, &out);
        if mean {
            let sm = step_mean(&snap, &end, h, &base, &g);
            load = BusLoad {
                force: sm.bias_force,
                torque: sm.bias_torque,
            };
            rigid = LoadInertia {
                mass: m.mass,
                com: sm.com,
                inertia: sm.inertia,
            };
        } else {
            load = bias(&table, &out);
            rigid = LoadInertia {
                mass: m.mass,
                com: m.com,
                inertia: m.inertia,
            };
        }
        snap = end;
        bus.step_with(&mut s, &load, &rigid, h).unwrap();
        let ht = total_angular_momentum(&bus, &s, &m);
        let pt = total_momentum(&bus, &s, &m);
        worst_h = worst_h.max(ht.norm());
        worst_p = worst_p.max(pt.norm());
        h_end = ht.norm();
    }
    (worst_h, worst_p, latched, h_end, s.attitude.angle())
}

/// Total linear momentum (kg·m/s) of bus + mechanism, in I (see [`total_angular_momentum`]).
fn total_momentum(bus: &Bus, s: &BusState, m: &MechOut) -> Vector3<f64> {
    let rot = s.attitude;
    let (_, v_o) = bus.attach_motion(s);
    let v_o_b = rot.inverse() * v_o;
    rot * ((v_o_b + s.omega.cross(&m.com)) * m.mass + m.momentum) + s.velocity * bus.params.mass
}

/// Orders of convergence of successive halvings.
fn orders(v: &[f64]) -> Vec<f64> {
    v.windows(2).map(|w| (w[0] / w[1]).log2()).collect()
}

#[test]
fn the_mean_effector_coupling_is_second_order_and_delivers_the_latch() {
    let steps = [4e-3, 2e-3, 1e-3, 5e-4];
    // Up to 1.3 s the mechanism moves freely (it latches at 1.378 s); to 1.6 s the latch is in.
    let free: Vec<_> = steps.iter().map(|&h| run_effector(h, 1.3, true)).collect();
    let sampled: Vec<_> = steps.iter().map(|&h| run_effector(h, 1.3, false)).collect();
    let latch: Vec<_> = steps.iter().map(|&h| run_effector(h, 1.6, true)).collect();
    let latch_sampled = run_effector(steps[3], 1.6, false);
    println!(
        "free-floating triple-SLE, spring-driven to its latch (1.378 s), 200 kg bus, Gauss–Seidel effector:"
    );
    println!(
        "  h (s)    to 1.3 s: max|H| (N·m·s)  max|P| (N·s)   sampled max|H|   to 1.6 s: |H| end   rotation (deg)"
    );
    for k in 0..steps.len() {
        println!(
            "  {:<7.0e}  {:<24.3e}  {:<13.3e}  {:<15.3e}  {:<18.3e}  {:.4}",
            steps[k],
            free[k].0,
            free[k].1,
            sampled[k].0,
            latch[k].3,
            latch[k].4.to_degrees()
        );
    }
    let col = |v: &[(f64, f64, Option<f64>, f64, f64)], i: usize| -> Vec<f64> {
        v.iter().map(|r| if i == 0 { r.0 } else { r.1 }).collect()
    };
    let (oh, op, os) = (
        orders(&col(&free, 0)),
        orders(&col(&free, 1)),
        orders(&col(&sampled, 0)),
    );
    println!(
        "  orders: |H| {oh:.2?}, |P| {op:.2?}, sampled |H| {os:.2?}; sampled |H| end at 0.5 ms {:.3e}",
        latch_sampled.3
    );
    // Measured orders 2.00 (mean) and 1.00 (sampled); the margins leave room for the higher
    // terms at the coarsest step.
    for o in oh.iter().chain(&op) {
        assert!((1.8..2.3).contains(o), "mean coupling order {o}");
    }
    for o in &os {
        assert!((0.8..1.3).contains(o), "sampled coupling order {o}");
    }
    let when: Vec<_> = free.iter().chain(&latch).map(|r| r.2).collect();
    assert!(
        free.iter().all(|r| r.2.is_none()) && latch.iter().all(|r| r.2.is_some()),
        "{when:?}"
    );
    // The latch's impulse reaches the bus: after it the total stays within what the step's
    // one-time error leaves (measured 7.9e-4 … 1.3e-4 N·m·s), where the sampled wiring loses
    // the mechanism's relative angular momentum (measured 24.5 N·m·s).
    // It falls with h but not at a clean order: the step that holds the latch spreads the
    // impulse over the step for the bus, and where the latch falls within it varies with h.
    for (r, &h) in latch.iter().zip(&steps) {
        assert!(r.3 <= 1e-3, "|H| after the latch {} at h = {h}", r.3);
    }
    assert!(latch[3].3 < 0.25 * latch[0].3);
    assert!(
        latch_sampled.3 > 10.0,
        "the sampled wiring loses the impulse"
    );
}
