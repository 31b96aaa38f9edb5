//! Torque-driven FMUs (driveMode = 1, issue 5) through the C ABI of the rlib: the round trip
//! with the motion-driven mode, independence of the communication step, latch and rebound
//! events, free-motion energy, bad inputs, FMU states and lazy outputs.

use crate::fmi2_support::*;
use screwfmu::fmi2::description;
use screwfmu::fmi2::exports::*;
use screwfmu::fmi2::ffi::*;
use screwfmu::sim::{MechanismKind, Simulation, slot};
use screwfmu::variables::VariableTable;
use std::ptr::null_mut;

const SLE: MechanismKind = MechanismKind::TripleSle;
const HOOP: MechanismKind = MechanismKind::DoubleHoop { n: 12 };

/// The torque the motion-driven mode computes for the default scenario at time `t`: the
/// motion-driven `fmi2DoStep` evaluates `sim::Simulation::evaluate` at the commanded motion
/// (fmi2_golden checks that the ABI run equals it).
fn scenario_torque(sim: &mut Simulation, kind: MechanismKind, t: f64) -> f64 {
    let mech = kind.mechanism();
    let (q, qd, qdd) = (mech.scenario)(t);
    let mut out = vec![0.0; sim.layout().len()];
    sim.evaluate(q, qd, qdd, &mut out).unwrap();
    out[slot::TORQUE]
}

/// Issue 5's round-trip bound.
const ROUND_TRIP_TOL: f64 = 1e-6;

/// Replays the default scenario's inverse-dynamics torque in torque-driven mode at steps `h`,
/// `torque_in` held over each step at the torque of the step's midpoint; the worst angle error
/// against the scenario at the communication points.
fn round_trip(kind: MechanismKind, h: f64) -> f64 {
    let mech = kind.mechanism();
    let mut sim = Simulation::new(&mech, &mech.default_values(), (mech.scenario)(0.0).0).unwrap();
    // The defaults of angle_start and speed_start are the scenario's start.
    let f = Fmu::torque(kind, &[], &[], None);
    let n = (mech.stop_time / h).round() as usize;
    let mut worst = 0.0f64;
    for k in 0..n {
        let tc = k as f64 * h;
        let tm = (k as f64 + 0.5) * h;
        assert_eq!(
            f.set("torque_in", scenario_torque(&mut sim, kind, tm)),
            fmi2OK
        );
        f.step_ok(tc, (k + 1) as f64 * h - tc);
        let q = (mech.scenario)((k + 1) as f64 * h).0;
        worst = worst.max((f.get("angle") - q).abs());
    }
    assert_eq!(f.get_int("events"), 0);
    worst
}

#[test]
fn sle3_round_trip_through_the_motion_driven_torque_reproduces_the_motion() {
    // Holding the midpoint torque over a step of h errs in the acceleration by O(h²) (its
    // linear part integrates to zero over the step), so the angle error grows like h²: measured
    // 4.4e-7 rad at 1 ms, 1.1e-7 rad at 0.5 ms (the integrator's own error, tolerance 1e-10,
    // is far below). 0.5 ms keeps a 9x margin to issue 5's 1e-6 rad.
    let e = round_trip(SLE, 5e-4);
    println!("triple-SLE round trip at 0.5 ms steps: worst angle error {e:.2e} rad");
    assert!(e <= ROUND_TRIP_TOL, "worst angle error {e:e} rad");
}

#[test]
fn hoop_round_trip_through_the_motion_driven_torque_reproduces_the_motion() {
    // As for the triple-SLE: measured 7.9e-7 rad at 50 ms, 2.0e-7 rad at 25 ms (h²); 20 ms
    // keeps a margin of about 8 to 1e-6 rad over the 120 s deployment.
    let e = round_trip(HOOP, 0.02);
    println!("hoop round trip at 20 ms steps: worst angle error {e:.2e} rad");
    assert!(e <= ROUND_TRIP_TOL, "worst angle error {e:e} rad");
}

/// The triple-SLE of issue 5's benchmark: β0 = 0.3 rad at rest, constant 2 N·m, gravity on;
/// the angle at the times of `grid` (cumulative step sizes, ending at 1 s).
fn sle3_constant_torque(steps: &[f64]) -> Vec<(f64, f64)> {
    let f = Fmu::torque(
        SLE,
        &[],
        &[
            ("angle_start", 0.3),
            ("speed_start", 0.0),
            ("torque_in", 2.0),
        ],
        None,
    );
    let mut t = 0.0;
    let mut out = Vec::new();
    for &h in steps {
        f.step_ok(t, h);
        t += h;
        out.push((t, f.get("angle")));
    }
    out
}

#[test]
fn results_do_not_depend_on_the_communication_step() {
    let grid = |h: f64, n: usize| vec![h; n];
    // 1 s in steps of 1 ms, 10 ms, 100 ms, and a variable sequence.
    let mut variable = Vec::new();
    let mut t = 0.0;
    let mut k = 0;
    while t < 1.0 - 1e-12 {
        let h: f64 = [0.0007f64, 0.013, 0.05, 0.0031, 0.1][k % 5];
        let h = h.min(1.0 - t);
        variable.push(h);
        t += h;
        k += 1;
    }
    let runs = [grid(1e-3, 1000), grid(1e-2, 100), grid(0.1, 10), variable];
    let finals: Vec<f64> = runs
        .iter()
        .map(|g| sle3_constant_torque(g).last().unwrap().1)
        .collect();
    // Internal steps are chosen by the error controller alone while torque_in is unchanged,
    // so the grids see the same internal steps; communication points are read off the dense
    // output. What remains is the rounding of the host's time sums (the grids end at 1 s
    // up to a few ulps): far below the integrator's tolerance 1e-10.
    const STEP_INDEPENDENCE_TOL: f64 = 1e-12;
    for q in &finals {
        assert!((q - finals[0]).abs() <= STEP_INDEPENDENCE_TOL, "{finals:?}");
    }
    // It moved (gravity and 2 N·m): a test that cannot fail otherwise.
    assert!(finals[0] > 0.31, "{finals:?}");
}

#[test]
fn hoop_spring_deployment_latches_at_phi_and_keeps_running() {
    // The benchmark's actuator: a preloaded damped spring from 10° at rest.
    let f = Fmu::torque(
        HOOP,
        &[],
        &[
            ("damping", 2.0),
            ("spring_stiffness", 0.05),
            ("spring_preload", 0.4),
            ("spring_reference", 10f64.to_radians()),
        ],
        None,
    );
    let phi = f.get("phi");
    assert!(!f.deployed());
    let mut t_latch = None;
    for k in 0..1200 {
        let t = k as f64 * 0.1;
        f.step_ok(t, 0.1);
        let q = f.get("angle");
        assert!(q.is_finite() && q <= phi, "{q}");
        if f.deployed() && t_latch.is_none() {
            t_latch = Some(t + 0.1);
            assert_eq!(q, phi);
            assert_eq!(f.get("speed"), 0.0);
            assert_eq!(f.get_int("events"), 1);
            assert!(f.get("latchEnergy") > 0.0);
            // K is 0 once latched; the outputs of every body are evaluated at θ = φ.
            assert_eq!(f.get("kineticEnergy"), 0.0);
            assert!(f.all_real_outputs().iter().all(|x| x.is_finite()));
            let log = f.take_log();
            assert!(
                log.iter().any(|l| l.2.contains("Latched at t = ")),
                "{log:?}"
            );
        }
    }
    let t_latch = t_latch.expect("latched within 120 s");
    assert!(t_latch < 119.0, "{t_latch}");
    assert!(f.deployed());
    assert_eq!(f.get("angle"), phi);
    assert_eq!(f.get_int("events"), 1);
    // The applied torque at the latch is the spring's (speed 0).
    let spring = 0.4 - 0.05 * (phi - 10f64.to_radians());
    assert!(
        (f.get("torque") - spring).abs() <= 1e-12,
        "{}",
        f.get("torque")
    );
}

#[test]
fn sle3_rebound_at_beta_max_reverses_the_rate_and_dissipates_one_minus_e_squared() {
    let e = 0.5;
    let f = Fmu::torque(
        SLE,
        &[("stopMode", 1)],
        &[
            ("angle_start", 1.3),
            ("speed_start", 0.0),
            ("torque_in", 30.0),
            ("restitution", e),
            ("beta_max", 1.45),
        ],
        None,
    );
    let mut k_before = 0.0;
    let mut rebound_at = None;
    for k in 0..400 {
        let t = k as f64 * 1e-3;
        let k_prev = f.get("kineticEnergy");
        f.step_ok(t, 1e-3);
        if f.get_int("events") == 1 && rebound_at.is_none() {
            rebound_at = Some(k);
            k_before = k_prev;
            assert!(f.get("speed") < 0.0, "{}", f.get("speed"));
            assert!(!f.deployed());
            let log = f.take_log();
            assert!(
                log.iter().any(|l| l.2.contains("ReboundDeployed at t = ")),
                "{log:?}"
            );
        }
        assert!(f.get("angle") <= 1.45);
    }
    assert!(rebound_at.is_some(), "no rebound");
    // The kinetic energy just before the impact is within a 1 ms step of the one the stop
    // absorbs: (1 − e²) of it, to the change of K over one step before the impact (~1%).
    let lost = f.get("latchEnergy");
    assert!(lost > 0.0);
    assert!(
        (lost - (1.0 - e * e) * k_before).abs() <= 0.05 * lost,
        "{lost} vs {k_before}"
    );
    assert!(f.get("latchImpulse") < 0.0);
}

#[test]
fn free_motion_conserves_energy_through_the_fmu() {
    // Issue 5: K + V constant to 1e-8 relative. The integrator tolerance comes from
    // fmi2SetupExperiment: the hoop's rates are ~0.02 rad/s, so 1e-11 (not the default 1e-10)
    // keeps the local errors at the 1e-9 level of them (tests/it/double_hoop_forward.rs).
    const ENERGY_TOL: f64 = 1e-8;
    // The hoop: gravity off, coasting from 90° towards φ.
    let f = Fmu::torque(
        HOOP,
        &[],
        &[("angle_start", 90f64.to_radians()), ("speed_start", 0.02)],
        Some(1e-11),
    );
    let e0 = f.get("kineticEnergy") + f.get("potentialEnergy");
    assert!(e0 > 0.0);
    for k in 0..100 {
        f.step_ok(k as f64 * 0.1, 0.1);
        let e = f.get("kineticEnergy") + f.get("potentialEnergy");
        assert!(
            (e - e0).abs() <= ENERGY_TOL * e0,
            "t = {}: {e} vs {e0}",
            (k + 1) as f64 * 0.1
        );
    }
    assert_eq!(f.get_int("events"), 0);
    // The triple-SLE with gravity on, swinging from rest at 0.8 rad (no stop reached).
    let f = Fmu::torque(
        SLE,
        &[],
        &[("angle_start", 0.8), ("speed_start", 0.0)],
        Some(1e-11),
    );
    let e0 = f.get("kineticEnergy") + f.get("potentialEnergy");
    let scale = f.get("potentialEnergy").abs();
    let q0 = f.get("angle");
    for k in 0..300 {
        f.step_ok(k as f64 * 1e-3, 1e-3);
        let e = f.get("kineticEnergy") + f.get("potentialEnergy");
        assert!((e - e0).abs() <= ENERGY_TOL * scale, "{e} vs {e0}");
    }
    assert_eq!(f.get_int("events"), 0);
    assert!((f.get("angle") - q0).abs() > 1e-3, "it moved");
}

#[test]
fn bad_torque_is_an_error_and_the_instance_stays_usable() {
    let f = Fmu::torque(SLE, &[], &[("torque_in", 2.0)], None);
    f.step_ok(0.0, 0.01);
    let before = (f.get("angle"), f.get("speed"));
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(f.set("torque_in", bad), fmi2Error);
        assert!(f.last_error().contains("torque_in"));
    }
    assert_eq!(f.get("torque_in"), 2.0);
    assert_eq!((f.get("angle"), f.get("speed")), before);
    f.step_ok(0.01, 0.01);
    // The reference continues with the same torque.
    let g = Fmu::torque(SLE, &[], &[("torque_in", 2.0)], None);
    g.step_ok(0.0, 0.01);
    g.step_ok(0.01, 0.01);
    assert_eq!(f.get("angle").to_bits(), g.get("angle").to_bits());
    // A tolerance that is not positive is refused at fmi2SetupExperiment.
    let t = VariableTable::new(SLE.mechanism());
    let c = instantiate(&Api::rlib(), &description::guid(&t), None);
    // SAFETY: live instance, freed once.
    unsafe {
        assert_eq!(fmi2_setup_experiment(c, 1, -1.0, 0.0, 0, 0.0), fmi2Error);
        assert_eq!(fmi2_setup_experiment(c, 1, 1e-8, 0.0, 0, 0.0), fmi2OK);
        fmi2_free_instance(c);
    }
}

/// Runs the hoop spring deployment on `f` from step `from` for `n` steps of 0.1 s (torque_in
/// changes every 10 steps, so that restarts are part of the continuation), recording bits.
fn hoop_steps(f: &Fmu, from: usize, n: usize) -> Vec<u64> {
    let mut bits = Vec::new();
    for k in from..from + n {
        let t = k as f64 * 0.1;
        assert_eq!(f.set("torque_in", 0.01 * ((k / 10) % 3) as f64), fmi2OK);
        f.step_ok(t, (k + 1) as f64 * 0.1 - t);
        for name in [
            "angle",
            "speed",
            "accel",
            "torque",
            "kineticEnergy",
            "latchEnergy",
            "body.IT1.velocity[1]",
        ] {
            bits.push(f.get(name).to_bits());
        }
        bits.push(u64::from(f.deployed()));
        bits.push(f.get_int("events") as u64);
    }
    bits
}

fn spring_hoop() -> Fmu {
    Fmu::torque(
        HOOP,
        &[],
        &[
            ("damping", 2.0),
            ("spring_stiffness", 0.05),
            ("spring_preload", 0.4),
            ("spring_reference", 10f64.to_radians()),
        ],
        None,
    )
}

#[test]
fn fmu_state_save_restore_and_serialize_give_bit_identical_continuations() {
    let a = spring_hoop();
    hoop_steps(&a, 0, 505);
    let mut st: fmi2FMUstate = null_mut();
    // SAFETY: live instance; the state is freed below.
    unsafe { assert_eq!(fmi2_get_fmu_state(a.c, &mut st), fmi2OK) };
    // Past the latch (at 58.4 s with these settings, examples/torque_deployment.py prints it).
    let first = hoop_steps(&a, 505, 700);
    let deployed_at_end = a.deployed();
    // SAFETY: as above.
    unsafe { assert_eq!(fmi2_set_fmu_state(a.c, st), fmi2OK) };
    let again = hoop_steps(&a, 505, 700);
    assert_eq!(first, again);
    assert!(deployed_at_end, "the continuation passes the latch");
    // Serialize, deserialize into a fresh instance, continue there.
    let mut size = 0usize;
    // SAFETY: as above; `bytes` has `size` elements.
    let bytes = unsafe {
        assert_eq!(fmi2_serialized_fmu_state_size(a.c, st, &mut size), fmi2OK);
        let mut bytes = vec![0u8; size];
        assert_eq!(
            fmi2_serialize_fmu_state(a.c, st, bytes.as_mut_ptr().cast(), size),
            fmi2OK
        );
        bytes
    };
    let b = spring_hoop();
    let mut st2: fmi2FMUstate = null_mut();
    // SAFETY: `bytes` has `size` elements; states freed once.
    unsafe {
        assert_eq!(
            fmi2_de_serialize_fmu_state(b.c, bytes.as_ptr().cast(), size, &mut st2),
            fmi2OK
        );
        assert_eq!(fmi2_set_fmu_state(b.c, st2), fmi2OK);
    }
    let third = hoop_steps(&b, 505, 700);
    assert_eq!(first, third);
    // A corrupted byte is rejected.
    let mut bad = bytes.clone();
    let k = bad.len() / 2;
    bad[k] ^= 0x40;
    let mut st3: fmi2FMUstate = null_mut();
    // SAFETY: as above.
    unsafe {
        assert_eq!(
            fmi2_de_serialize_fmu_state(b.c, bad.as_ptr().cast(), size, &mut st3),
            fmi2Error
        );
        assert_eq!(fmi2_free_fmu_state(a.c, &mut st), fmi2OK);
        assert_eq!(fmi2_free_fmu_state(b.c, &mut st2), fmi2OK);
    }
}

#[test]
fn lazy_outputs_equal_outputs_read_every_step() {
    let eager = spring_hoop();
    let lazy = spring_hoop();
    for k in 0..200 {
        let t = k as f64 * 0.1;
        eager.step_ok(t, 0.1);
        let _ = eager.all_real_outputs();
        lazy.step_ok(t, 0.1);
        let _ = (lazy.get("angle"), lazy.get("speed"));
    }
    let a: Vec<u64> = eager
        .all_real_outputs()
        .iter()
        .map(|x| x.to_bits())
        .collect();
    let b: Vec<u64> = lazy
        .all_real_outputs()
        .iter()
        .map(|x| x.to_bits())
        .collect();
    assert_eq!(a, b);
}

#[test]
fn work_of_the_applied_torque_equals_the_change_of_mechanical_energy() {
    // Issue 5's work–energy balance through the FMU: with torque_in and damping (no stop
    // reached), ∫ torque·speed dt = ΔK + ΔV, the `torque` output being the applied torque
    // (torque_in − damping·speed). The integral is Simpson's rule on the 1 ms outputs: its error
    // is ~h⁴/180 of the fourth derivative of the power over 0.5 s, below 1e-12 J here; the
    // integrator's (tolerance 1e-11) is of the same order.
    const WORK_TOL: f64 = 1e-9;
    let f = Fmu::torque(
        SLE,
        &[],
        &[
            ("angle_start", 0.4),
            ("speed_start", 0.2),
            ("torque_in", 5.0),
            ("damping", 3.0),
        ],
        Some(1e-11),
    );
    let energy = |f: &Fmu| f.get("kineticEnergy") + f.get("potentialEnergy");
    let e0 = energy(&f);
    let mut power = vec![f.get("torque") * f.get("speed")];
    let h = 1e-3;
    for k in 0..500 {
        f.step_ok(k as f64 * h, h);
        power.push(f.get("torque") * f.get("speed"));
    }
    let work: f64 = power
        .windows(3)
        .step_by(2)
        .map(|w| h / 3.0 * (w[0] + 4.0 * w[1] + w[2]))
        .sum();
    let de = energy(&f) - e0;
    assert_eq!(f.get_int("events"), 0);
    assert!(de.abs() > 0.1, "the energy changed: {de}");
    assert!(
        (work - de).abs() <= WORK_TOL * (1.0 + de.abs()),
        "work {work} vs ΔE {de}"
    );
    // The damping's share is visible: the same run without damping ends with more energy.
    let g = Fmu::torque(
        SLE,
        &[],
        &[
            ("angle_start", 0.4),
            ("speed_start", 0.2),
            ("torque_in", 5.0),
        ],
        Some(1e-11),
    );
    for k in 0..500 {
        g.step_ok(k as f64 * h, h);
    }
    assert!(energy(&g) - e0 > de + 1e-3);
}

#[test]
fn coulomb_friction_holds_the_drive_until_the_torque_exceeds_it() {
    // The triple-SLE at rest at 0.8 rad under gravity, with friction larger than the torque of
    // gravity there: it sticks; raising torque_in past the friction releases it.
    let f = Fmu::torque(
        SLE,
        &[],
        &[
            ("angle_start", 0.8),
            ("speed_start", 0.0),
            ("coulomb", 50.0),
        ],
        None,
    );
    for k in 0..100 {
        f.step_ok(k as f64 * 1e-2, 1e-2);
    }
    assert_eq!(f.get("angle"), 0.8);
    assert_eq!(f.get("speed"), 0.0);
    assert_eq!(f.set("torque_in", 200.0), fmi2OK);
    for k in 100..110 {
        f.step_ok(k as f64 * 1e-2, 1e-2);
    }
    assert!(f.get("angle") > 0.8 + 1e-4, "{}", f.get("angle"));
    assert!(f.get("speed") > 0.0);
    // Moving: the applied torque is torque_in minus the friction.
    assert!(
        (f.get("torque") - 150.0).abs() <= 1e-12,
        "{}",
        f.get("torque")
    );
    // Sticking from the start and breaking loose at a changed torque_in are decided when the
    // integrator (re)starts, so they are not events (see the `events` description).
    assert_eq!(f.get_int("events"), 0);
}

#[test]
fn the_setup_experiment_tolerance_sets_the_integrator_tolerance() {
    // Issue 5's triple-SLE case: the angle after 1 s with several fmi2SetupExperiment
    // tolerances (rtol = atol = tolerance, clamped to sim::TOLERANCE_RANGE).
    let run = |tol: Option<f64>| {
        let f = Fmu::torque(
            SLE,
            &[],
            &[
                ("angle_start", 0.3),
                ("speed_start", 0.0),
                ("torque_in", 2.0),
            ],
            tol,
        );
        for k in 0..100 {
            f.step_ok(k as f64 * 1e-2, 1e-2);
        }
        f.get("angle")
    };
    let reference = run(Some(1e-14));
    let default = run(None);
    let loose = run(Some(1e-5));
    // The default is 1e-10 (BENCHMARKS: 7.4e-11 rad from the reference); 1e-5 is visibly worse
    // but still close.
    assert_eq!(default.to_bits(), run(Some(1e-10)).to_bits());
    assert!(
        (default - reference).abs() <= 1e-9,
        "{default} vs {reference}"
    );
    let e = (loose - reference).abs();
    assert!(e > 1e-9 && e < 1e-3, "{e:e}");
    // Below 1e-14 the tolerance is clamped: the same run as 1e-14.
    assert_eq!(run(Some(1e-30)).to_bits(), reference.to_bits());
}

/// The kinetic energy changes of the end-stop events in `logEvents` messages.
pub(crate) fn event_energies(log: &[(i32, String, String)]) -> (Vec<String>, f64) {
    let mut kinds = Vec::new();
    let mut sum = 0.0;
    for (_, cat, m) in log {
        if cat != "logEvents" || !m.contains(" at t = ") {
            continue;
        }
        kinds.push(m.split(' ').next().unwrap().to_string());
        if let Some(x) = m.split("kinetic energy change ").nth(1) {
            sum += x.trim_end_matches(" J").parse::<f64>().unwrap();
        }
    }
    (kinds, sum)
}

/// Energy balance of a run from rest to rest under a constant drive torque with no drive
/// spring or damper: T (q_end − q_0) = ΔV − Σ ΔK_events. The integrator's local errors
/// (rtol = atol = 1e-10) over the ~1e4 steps and the event landings make the balance good to
/// about 1e-8 of the work; 1e-6 leaves a margin and still catches any rebound's energy
/// (1e-4 of the work and more) or a missed event.
pub(crate) const REST_ENERGY_TOL: f64 = 1e-6;

/// A constant torque into a rebounding stop (stopMode = 1, restitution 0.5) from rest at
/// `q0`: the rebounds accumulate and the drive comes to rest against the stop (a "Rested"
/// event), held there with no error at 10 ms and 1 ms communication steps alike; the energy
/// is accounted for. Then a smaller load still pushing in holds it, and one pulling away
/// releases it.
fn comes_to_rest_against_the_stop(
    kind: MechanismKind,
    stop: &str,
    q0: f64,
    torque: f64,
    [hold, pull]: [f64; 2],
    t_end: f64,
) {
    for h in [1e-2, 1e-3] {
        let f = Fmu::torque(
            kind,
            &[("stopMode", 1)],
            &[
                ("torque_in", torque),
                ("restitution", 0.5),
                ("angle_start", q0),
                ("speed_start", 0.0),
            ],
            None,
        );
        let stop_q = f.get(stop);
        let v0 = f.get("potentialEnergy");
        let mut log = f.take_log();
        let n = (t_end / h).round() as usize;
        for k in 0..n {
            f.step_ok(k as f64 * h, h);
            log.extend(f.take_log());
        }
        let (kinds, dk) = event_energies(&log);
        assert_eq!(
            kinds.last().map(String::as_str),
            Some("Rested"),
            "{kind:?} h = {h}: {kinds:?}"
        );
        assert!(kinds.len() > 3, "{kinds:?}");
        assert_eq!(
            (f.get("angle"), f.get("speed")),
            (stop_q, 0.0),
            "{kind:?} h = {h}"
        );
        assert_eq!(f.get("kineticEnergy"), 0.0);
        let work = torque * (stop_q - q0);
        let dv = f.get("potentialEnergy") - v0;
        assert!(
            (work - (dv - dk)).abs() <= REST_ENERGY_TOL * work.abs(),
            "{kind:?} h = {h}: work {work}, dV {dv}, event energies {dk}"
        );
        // Held while the load pushes in (`hold` against gravity, which pushes the unit open:
        // the net load still points into the stop), nothing changes.
        assert_eq!(f.set("torque_in", hold), fmi2OK);
        for k in n..n + 10 {
            f.step_ok(k as f64 * h, h);
        }
        assert_eq!(
            (f.get("angle"), f.get("speed")),
            (stop_q, 0.0),
            "{kind:?}: held"
        );
        // Released when the load pulls away (at the change of torque_in, where the integrator
        // restarts in the right state: no event, as for friction).
        assert_eq!(f.set("torque_in", pull), fmi2OK);
        for k in n + 10..n + 20 {
            f.step_ok(k as f64 * h, h);
        }
        assert!(
            f.get("angle") < stop_q && f.get("speed") < 0.0,
            "{kind:?}: released"
        );
    }
}

#[test]
fn a_constant_torque_into_a_rebounding_stop_comes_to_rest_on_the_built_ins() {
    comes_to_rest_against_the_stop(SLE, "beta_max", 1.3, 2.0, [-60.0, -100.0], 4.0);
}
