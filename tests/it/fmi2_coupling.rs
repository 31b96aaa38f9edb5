//! The SPEC §4 coupling ports of both mechanism FMUs (issue 6): the base-motion inputs reach the
//! dynamics in both drive modes, zero base motion is the fixed base bit for bit, and the
//! coupling outputs (mass properties, momenta, deployment measures) equal direct sums over the
//! body outputs and the SPEC's closed forms.

use crate::fmi2_support::*;
use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};
use screwfmu::dynamics::base::{self, BaseMotion};
use screwfmu::dynamics::forward::DriveInputs;
use screwfmu::fmi2::ffi::*;
use screwfmu::kinematics;
use screwfmu::model::Data;
use screwfmu::sim::{MechanismKind, Simulation};
use screwfmu::variables::{Causality, Role, VarType, VariableTable};

const SLE: MechanismKind = MechanismKind::TripleSle;
const HOOP: MechanismKind = MechanismKind::DoubleHoop { n: 12 };

/// Sums of a few hundred terms of size ≤ 10 (kg·m², N): rounding stays below 1e-12 relative.
const SUM_TOL: f64 = 1e-12;

/// The names of the nine base-motion inputs, in `[omega; alpha; accel]` order.
fn base_names() -> Vec<String> {
    ["base.omega", "base.alpha", "base.accel"]
        .iter()
        .flat_map(|n| (1..=3).map(move |i| format!("{n}[{i}]")))
        .collect()
}

fn set_base(f: &Fmu, b: &BaseMotion) {
    let x: Vec<f64> = b
        .omega
        .iter()
        .chain(&b.alpha)
        .chain(&b.accel)
        .copied()
        .collect();
    for (n, v) in base_names().iter().zip(x) {
        assert_eq!(f.set(n, v), fmi2OK, "{n}");
    }
}

fn vec3(f: &Fmu, name: &str) -> Vector3<f64> {
    Vector3::new(
        f.get(&format!("{name}[1]")),
        f.get(&format!("{name}[2]")),
        f.get(&format!("{name}[3]")),
    )
}

/// Motion-driven run of the default scenario at 10 ms for `steps` steps; `base` (if any) is set
/// before initialization and before every step. All Real outputs after every step.
fn motion_run(kind: MechanismKind, base: Option<&BaseMotion>, steps: usize) -> Vec<Vec<f64>> {
    let mech = kind.mechanism();
    let f = Fmu::with_mode(kind, 0, &[], &[], None);
    let h = 0.01;
    let mut rows = vec![f.all_real_outputs()];
    for k in 0..steps {
        let t = k as f64 * h;
        let (q, qd, qdd) = (mech.scenario)(t);
        for (n, x) in [("angle_in", q), ("speed_in", qd), ("accel_in", qdd)] {
            assert_eq!(f.set(n, x), fmi2OK);
        }
        if let Some(b) = base {
            set_base(&f, b);
        }
        // Steps between the grid points k h (as `fmi2_support::reference` takes them).
        f.step_ok(t, (k + 1) as f64 * h - t);
        rows.push(f.all_real_outputs());
    }
    rows
}

/// Torque-driven run under a constant torque_in for `steps` steps of `h`.
fn torque_run(
    kind: MechanismKind,
    torque: f64,
    reals: &[(&str, f64)],
    base: Option<&BaseMotion>,
    steps: usize,
    h: f64,
) -> Vec<Vec<f64>> {
    let mut reals = reals.to_vec();
    reals.push(("torque_in", torque));
    let f = Fmu::torque(kind, &[], &reals, None);
    let mut rows = vec![f.all_real_outputs()];
    for k in 0..steps {
        if let Some(b) = base {
            set_base(&f, b);
        }
        f.step_ok(k as f64 * h, h);
        rows.push(f.all_real_outputs());
    }
    rows
}

fn bits(rows: &[Vec<f64>]) -> Vec<Vec<u64>> {
    rows.iter()
        .map(|r| r.iter().map(|x| x.to_bits()).collect())
        .collect()
}

#[test]
fn zero_base_motion_is_the_fixed_base_bit_for_bit() {
    // Zeros of both signs: -0.0 is a fixed base too.
    let zero = BaseMotion {
        omega: Vector3::new(0.0, -0.0, 0.0),
        ..BaseMotion::default()
    };
    for kind in [SLE, HOOP] {
        let mech = kind.mechanism();
        let table = VariableTable::new(mech.clone());
        let plain = motion_run(kind, None, 30);
        assert_eq!(bits(&plain), bits(&motion_run(kind, Some(&zero), 30)));
        // The motion-driven rows are the fixed-base engine's outputs at the commanded motion
        // (the FMU's stepping scheme, `fmi2_support::reference`).
        let grid: Vec<f64> = (0..=30).map(|k| k as f64 * 0.01).collect();
        let reference = reference(&mech, &mech.default_values(), &grid);
        // `Fmu::all_real_outputs` order: every Real output; those with a layout slot compare.
        let slots: Vec<Option<usize>> = table
            .vars
            .iter()
            .filter(|v| v.causality == Causality::Output && v.ty == VarType::Real)
            .map(|v| match v.role {
                Role::Output(s) => Some(s),
                _ => None,
            })
            .collect();
        assert_eq!(slots.iter().flatten().count(), real_outputs(&table).len());
        for (row, r) in plain.iter().zip(&reference) {
            for (x, s) in row.iter().zip(&slots) {
                if let Some(s) = s {
                    assert_eq!(x.to_bits(), r[*s].to_bits(), "slot {s}");
                }
            }
        }
        // Torque-driven: the same with and without explicit zeros.
        let a = torque_run(kind, 0.3, &[], None, 20, 0.05);
        let b = torque_run(kind, 0.3, &[], Some(&zero), 20, 0.05);
        assert_eq!(bits(&a), bits(&b));
    }
}

#[test]
fn torque_driven_fixed_base_matches_the_engine_bit_for_bit() {
    // The FMU's torque-driven step is `Simulation::forward_advance` with the fixed-base inputs.
    let mech = SLE.mechanism();
    let mut sim = Simulation::new(&mech, &mech.default_values(), 0.1).unwrap();
    let cfg = mech
        .forward_config(&mech.default_values(), &mech.forward_defaults())
        .unwrap();
    let inputs = DriveInputs::torque(2.0);
    let mut st = sim.forward_start(&cfg, 0.0, 0.1, 0.0, inputs).unwrap();
    let f = Fmu::torque(
        SLE,
        &[],
        &[
            ("angle_start", 0.1),
            ("speed_start", 0.0),
            ("torque_in", 2.0),
        ],
        None,
    );
    for k in 0..20 {
        // The FMU's end of step: tc + h.
        let t1 = k as f64 * 0.05 + 0.05;
        sim.forward_advance(&cfg, &mut st, &inputs, t1).unwrap();
        f.step_ok(k as f64 * 0.05, 0.05);
        let p = st.current();
        assert_eq!(f.get("angle").to_bits(), p.q.to_bits());
        assert_eq!(f.get("speed").to_bits(), p.qd.to_bits());
    }
}

/// Base acceleration `a_O` with gravity `g` acts as gravity `g − a_O` (SPEC §4: `a_abs − g`).
/// Through the FMU, in both modes, for tilted vectors (every component is wired).
#[test]
fn base_acceleration_acts_as_gravity_through_the_fmu() {
    let g = [("g[1]", 1.0), ("g[2]", -2.0), ("g[3]", -9.8)];
    let no_g = [("g[1]", 0.0), ("g[2]", 0.0), ("g[3]", 0.0)];
    let shift = BaseMotion {
        accel: Vector3::new(-1.0, 2.0, 9.8),
        ..BaseMotion::default()
    };
    // Motion-driven at β = 0.7 with a rate and an acceleration.
    let at = |reals: &[(&str, f64)], base: Option<&BaseMotion>| {
        let f = Fmu::with_mode(SLE, 0, &[], reals, None);
        for (n, x) in [("angle_in", 0.7), ("speed_in", 0.4), ("accel_in", -0.3)] {
            assert_eq!(f.set(n, x), fmi2OK);
        }
        if let Some(b) = base {
            set_base(&f, b);
        }
        f.step_ok(0.0, 0.01);
        (
            f.get("torque"),
            vec3(&f, "base.force"),
            vec3(&f, "base.torque"),
        )
    };
    let (t1, f1, n1) = at(&g, None);
    let (t2, f2, n2) = at(&no_g, Some(&shift));
    // Same sums in a different order of the same terms: a few ulps of |T| ≈ 20 N·m.
    assert!((t1 - t2).abs() <= SUM_TOL * t1.abs(), "{t1} vs {t2}");
    assert!((f1 - f2).norm() <= SUM_TOL * f1.norm(), "{f1} vs {f2}");
    assert!((n1 - n2).norm() <= SUM_TOL * n1.norm(), "{n1} vs {n2}");
    assert!(f1.norm() > 10.0, "gravity loads the base");
    // Torque-driven: the same motion under the shifted gravity (the integrator sees equations
    // equal to rounding, so its steps and results agree to near the tolerance 1e-10).
    fn with(extra: &[(&'static str, f64)]) -> Vec<(&'static str, f64)> {
        [("angle_start", 0.3), ("speed_start", 0.0)]
            .into_iter()
            .chain(extra.iter().copied())
            .collect()
    }
    let a = torque_run(SLE, 5.0, &with(&g), None, 10, 0.05);
    let b = torque_run(SLE, 5.0, &with(&no_g), Some(&shift), 10, 0.05);
    // `angle` is the first Real output.
    let angle = 0;
    let (qa, qb) = (a[10][angle], b[10][angle]);
    assert!((qa - 0.3).abs() > 1e-2, "the unit moved: {qa}");
    assert!((qa - qb).abs() < 1e-9, "{qa} vs {qb}");
}

/// A rotating base: the FMU's torque and base wrench are the engine's moving-base inverse
/// dynamics at the commanded motion (every input component reaches the right place).
#[test]
fn base_rotation_reaches_the_inverse_dynamics() {
    let base = BaseMotion {
        omega: Vector3::new(0.05, -0.02, 0.1),
        alpha: Vector3::new(-0.01, 0.03, 0.02),
        accel: Vector3::new(0.2, 0.1, -0.3),
    };
    for (kind, q0) in [(SLE, 0.7), (HOOP, 1.2)] {
        let mech = kind.mechanism();
        let f = Fmu::with_mode(kind, 0, &[], &[], None);
        let (q, qd, qdd, h) = (q0, 0.02, 0.001, 0.01);
        for (n, x) in [("angle_in", q), ("speed_in", qd), ("accel_in", qdd)] {
            assert_eq!(f.set(n, x), fmi2OK);
        }
        set_base(&f, &base);
        f.step_ok(0.0, h);
        let (q1, qd1) = (q + qd * h + 0.5 * qdd * h * h, qd + qdd * h);
        let model = mech.build(&mech.default_values()).unwrap();
        let mut data = Data::new(&model);
        kinematics::update(&model, &mut data, q1).unwrap();
        // The base's angular velocity is carried over the step by its acceleration.
        let base = base.carried(h);
        let torque = base::inverse_dynamics_moving(&model, &data, qd1, qdd, &base);
        let w = base::base_wrench(&model, &data, qd1, qdd, &base);
        let fixed = base::inverse_dynamics_moving(&model, &data, qd1, qdd, &BaseMotion::default());
        // The hoop's FMU uses its fast path, the reference the general screw solve: they agree
        // to 5e-14 relative (double_hoop tests); allow 1e-10 of the loads.
        let tol = 1e-10;
        let t = f.get("torque");
        assert!(
            (t - torque).abs() <= tol * (1.0 + torque.abs()),
            "{t} vs {torque}"
        );
        assert!(
            (t - fixed).abs() > 1e3 * tol * (1.0 + torque.abs()),
            "the base matters"
        );
        let (bf, bn) = (vec3(&f, "base.force"), vec3(&f, "base.torque"));
        assert!((bf - w.force()).norm() <= tol * (1.0 + bf.norm()));
        assert!((bn - w.moment()).norm() <= tol * (1.0 + bn.norm()));
        // The bias wrench: the engine's wrench with the base's accelerations set to zero.
        let spin = BaseMotion {
            omega: base.omega,
            ..BaseMotion::default()
        };
        let w0 = base::base_wrench(&model, &data, qd1, qdd, &spin);
        let (cf, cn) = (vec3(&f, "base.biasForce"), vec3(&f, "base.biasTorque"));
        assert!(
            (cf - w0.force()).norm() <= tol * (1.0 + bf.norm()),
            "{cf} vs {}",
            w0.force()
        );
        assert!(
            (cn - w0.moment()).norm() <= tol * (1.0 + bn.norm()),
            "{cn} vs {}",
            w0.moment()
        );
        assert!(
            (cf - bf).norm() > 1e3 * tol * (1.0 + bf.norm()),
            "the accelerations matter"
        );
    }
}

fn inertia_of(v: [f64; 6]) -> Matrix3<f64> {
    Matrix3::new(v[0], v[3], v[5], v[3], v[1], v[4], v[5], v[4], v[2])
}

/// Mass, centre of mass, inertia and momenta against direct sums over the bodies of the FMU's
/// own body outputs (positions, orientations, velocities, angular velocities) with the bodies'
/// masses and central inertias from the model; the measures against SPEC's closed forms.
#[test]
fn coupling_outputs_are_direct_sums_over_the_body_outputs() {
    for (kind, q, qd) in [(SLE, 0.9, 0.3), (HOOP, 1.4, 0.01)] {
        let mech = kind.mechanism();
        let model = mech.build(&mech.default_values()).unwrap();
        let f = Fmu::with_mode(kind, 0, &[], &[], None);
        for (n, x) in [("angle_in", q), ("speed_in", qd), ("accel_in", 0.0)] {
            assert_eq!(f.set(n, x), fmi2OK);
        }
        f.step_ok(0.0, 0.001);
        let q = f.get("angle");
        let (mut mass, mut first, mut momentum) = (0.0, Vector3::zeros(), Vector3::zeros());
        let (mut inertia, mut h) = (Matrix3::zeros(), Vector3::zeros());
        for (b, body) in model.bodies.iter().enumerate() {
            if b == mech.fixed_body {
                continue;
            }
            let name = &mech.body_names[b];
            let r = vec3(&f, &format!("body.{name}.position"));
            let v = vec3(&f, &format!("body.{name}.velocity"));
            let w = vec3(&f, &format!("body.{name}.omega"));
            let o = |i| f.get(&format!("body.{name}.orientation[{i}]"));
            let rot = UnitQuaternion::from_quaternion(Quaternion::new(o(1), o(2), o(3), o(4)));
            let ic =
                rot.to_rotation_matrix() * body.inertia_b * rot.to_rotation_matrix().transpose();
            let m = body.mass;
            mass += m;
            first += r * m;
            momentum += v * m;
            inertia += (Matrix3::identity() * r.norm_squared() - r * r.transpose()) * m + ic;
            h += r.cross(&(v * m)) + ic * w;
        }
        let i6 = [1, 2, 3, 4, 5, 6].map(|i| f.get(&format!("inertia[{i}]")));
        let scale = inertia.amax();
        assert!((f.get("mass") - mass).abs() <= SUM_TOL * mass, "{kind:?}");
        assert!((vec3(&f, "com") * mass - first).norm() <= SUM_TOL * (1.0 + first.norm()));
        assert!(
            (vec3(&f, "comRate") * mass - momentum).norm() <= SUM_TOL * (1.0 + momentum.norm())
        );
        assert!((vec3(&f, "momentum") - momentum).norm() <= SUM_TOL * (1.0 + momentum.norm()));
        assert!(
            (inertia_of(i6) - inertia).amax() <= SUM_TOL * scale,
            "{kind:?}"
        );
        assert!(
            inertia[(0, 1)].abs() + inertia[(2, 0)].abs() > 1e-6 * scale,
            "products"
        );
        assert!((vec3(&f, "angularMomentum") - h).norm() <= SUM_TOL * (1.0 + h.norm()));
        // Deployment measures: SPEC §1 and §2.
        let v = mech.default_values();
        let (want, names) = match kind {
            MechanismKind::TripleSle => {
                let (l, l1) = (v[0], v[1]);
                (
                    [2.0 * l1 + 2.0 * l * q.sin(), 2.0 * l * q.cos()],
                    ["triangle.side", "triangle.height"],
                )
            }
            _ => {
                let (big_l, n) = (v[0], v[1]);
                let alpha = std::f64::consts::PI / 12.0;
                let s_out = 2.0 * big_l * (q / 2.0).sin() + 2.0 * n;
                (
                    [s_out / alpha.sin(), 2.0 * big_l * (q / 2.0).cos()],
                    ["aperture.diameter", "aperture.height"],
                )
            }
        };
        for (n, w) in names.iter().zip(want) {
            let got = f.get(n);
            assert!((got - w).abs() <= SUM_TOL * w, "{n}: {got} vs {w}");
        }
    }
}

/// The rates against central differences of the FMU outputs over the default scenario: a
/// motion-driven run at 1 ms evaluates the engine at the commanded motion, so the outputs at
/// `t ± δ` are the engine's at `q(t) ± …` up to the O(h³) stepping error of the angle.
#[test]
fn coupling_rates_match_differences_of_the_outputs() {
    for kind in [SLE, HOOP] {
        let mech = kind.mechanism();
        let mut sim =
            Simulation::new(&mech, &mech.default_values(), (mech.scenario)(0.0).0).unwrap();
        let table = VariableTable::new(mech.clone());
        let slot_of = |n: &str| match table.by_name(n).unwrap().role {
            Role::Output(s) => s,
            _ => unreachable!(),
        };
        let mut out = vec![0.0; sim.layout().len()];
        let t = 0.37 * mech.stop_time;
        let mut at = |t: f64| {
            let (q, qd, qdd) = (mech.scenario)(t);
            sim.evaluate(q, qd, qdd, &mut out).unwrap();
            out.clone()
        };
        // Richardson central differences, step δ = 1e-3 of the scenario's duration.
        let d = 1e-3 * mech.stop_time;
        let (p1, m1, p2, m2) = (at(t + d), at(t - d), at(t + 2.0 * d), at(t - 2.0 * d));
        let now = at(t);
        for (x, rate) in [
            ("com[1]", "comRate[1]"),
            ("com[3]", "comRate[3]"),
            ("inertia[1]", "inertiaRate[1]"),
            ("inertia[3]", "inertiaRate[3]"),
            ("inertia[4]", "inertiaRate[4]"),
            ("inertia[6]", "inertiaRate[6]"),
        ] {
            let s = slot_of(x);
            let fd = (8.0 * (p1[s] - m1[s]) - (p2[s] - m2[s])) / (12.0 * d);
            let r = now[slot_of(rate)];
            let scale = now[s].abs().max(1e-3) / mech.stop_time;
            assert!(
                (fd - r).abs() <= 1e-8 * (scale + r.abs()),
                "{kind:?} {rate}: {r} vs {fd}"
            );
        }
    }
}

/// Issue 5's round-trip bound: the midpoint-held torque is a second-order approximation.
const ROUND_TRIP_TOL: f64 = 1e-6;

/// On a spinning, accelerating base the torque-driven FMU, fed the motion-driven inverse
/// dynamics on that base (at each step's midpoint, held over the step), reproduces the
/// commanded motion: the base terms of the forward and the inverse dynamics agree.
#[test]
fn moving_base_round_trip_between_the_drive_modes() {
    // A feed-forward torque does not correct errors: keep the base's spin slow against the
    // scenario's duration (errors grow at most like e^{|ω| T}: e^1 for the SLE, e^1.2 for the
    // hoop).
    let base_of = |scale: f64| BaseMotion {
        omega: Vector3::new(0.3, -0.2, 0.4) * scale,
        alpha: Vector3::zeros(),
        accel: Vector3::new(0.5, 0.0, -1.0) * scale,
    };
    for (kind, h, base) in [(SLE, 5e-4, base_of(1.0)), (HOOP, 0.05, base_of(0.02))] {
        let mech = kind.mechanism();
        let (q0, qd0, _) = (mech.scenario)(0.0);
        let mut sim = Simulation::new(&mech, &mech.default_values(), q0).unwrap();
        let mut out = vec![0.0; sim.layout().len()];
        let mut torque_at = |t: f64, b: &BaseMotion| {
            let (q, qd, qdd) = (mech.scenario)(t);
            sim.evaluate_moving(q, qd, qdd, b, &mut out).unwrap();
            out[screwfmu::sim::slot::TORQUE]
        };
        // The base matters for this motion (else the test proves nothing).
        let tm = 0.5 * mech.stop_time;
        let (moving, fixed) = (torque_at(tm, &base), torque_at(tm, &BaseMotion::default()));
        assert!(
            (moving - fixed).abs() > 0.05 * fixed.abs(),
            "{moving} vs {fixed}"
        );
        let f = Fmu::torque(
            kind,
            &[],
            &[("angle_start", q0), ("speed_start", qd0)],
            None,
        );
        set_base(&f, &base);
        let n = (mech.stop_time / h).round() as usize;
        let mut worst = 0.0f64;
        for k in 0..n {
            let tc = k as f64 * h;
            assert_eq!(f.set("torque_in", torque_at(tc + 0.5 * h, &base)), fmi2OK);
            f.step_ok(tc, h);
            worst = worst.max((f.get("angle") - (mech.scenario)(tc + h).0).abs());
        }
        println!("{kind:?} on a moving base, h = {h}: worst angle error {worst:.2e} rad");
        assert!(worst <= ROUND_TRIP_TOL, "{kind:?}: {worst:e} rad");
    }
}

/// SPEC §4 on a fixed base, from the outputs alone: `base.force = mass·g − d(momentum)/dt`,
/// `base.torque = m c × g − d(angularMomentum)/dt`, the rates by Richardson differences of
/// the outputs along the default scenario (both mechanisms, the hoop under a tilted gravity
/// so that every term is there).
#[test]
fn interface_wrench_is_gravity_minus_the_rate_of_momentum() {
    for (kind, g) in [(SLE, None), (HOOP, Some([0.3, -0.2, -1.0]))] {
        let mech = kind.mechanism();
        let mut values = mech.default_values();
        if let Some(g) = g {
            for (i, gi) in g.iter().enumerate() {
                let k = mech
                    .params
                    .iter()
                    .position(|p| p.name == format!("g[{}]", i + 1));
                values[k.unwrap()] = *gi;
            }
        }
        let gv = Vector3::new(values[6], values[7], values[8]);
        assert_eq!(mech.params[6].name, "g[1]");
        let table = VariableTable::new(mech.clone());
        let mut sim = Simulation::new(&mech, &values, (mech.scenario)(0.0).0).unwrap();
        let mut out = vec![0.0; sim.layout().len()];
        let names = [
            "momentum",
            "angularMomentum",
            "base.force",
            "base.torque",
            "com",
        ];
        let slots: Vec<[usize; 3]> = names
            .iter()
            .map(|n| {
                [1, 2, 3].map(
                    |i| match table.by_name(&format!("{n}[{i}]")).unwrap().role {
                        Role::Output(s) => s,
                        _ => unreachable!(),
                    },
                )
            })
            .collect();
        let mass_slot = match table.by_name("mass").unwrap().role {
            Role::Output(s) => s,
            _ => unreachable!(),
        };
        let mut at = |t: f64| -> (Vec<Vector3<f64>>, f64) {
            let (q, qd, qdd) = (mech.scenario)(t);
            sim.evaluate(q, qd, qdd, &mut out).unwrap();
            let v = slots
                .iter()
                .map(|s| Vector3::new(out[s[0]], out[s[1]], out[s[2]]))
                .collect();
            (v, out[mass_slot])
        };
        let d = 1e-3 * mech.stop_time;
        for frac in [0.2, 0.45, 0.7] {
            let t = frac * mech.stop_time;
            let (now, m) = at(t);
            let (p1, m1, p2, m2) = (
                at(t + d).0,
                at(t - d).0,
                at(t + 2.0 * d).0,
                at(t - 2.0 * d).0,
            );
            let rate = |k: usize| (8.0 * (p1[k] - m1[k]) - (p2[k] - m2[k])) / (12.0 * d);
            let force = gv * m - rate(0);
            let torque = (now[4] * m).cross(&gv) - rate(1);
            // Fourth-order differences at δ = 1e-3 T: truncation ~ (δ/T)^4, rounding ~ ε/δ.
            let tol = 1e-8;
            let fs = now[2].norm().max(m * gv.norm());
            assert!(
                (now[2] - force).norm() <= tol * fs,
                "{kind:?} t = {t}: {} vs {force}",
                now[2]
            );
            let ts = now[3].norm().max(1e-3);
            assert!(
                (now[3] - torque).norm() <= tol * ts,
                "{kind:?} t = {t}: {} vs {torque}",
                now[3]
            );
        }
    }
}

/// The step means of the step just completed.
struct MeanStep {
    mean: [Vector3<f64>; 4],
    p: [Vector3<f64>; 2],
    h: [Vector3<f64>; 2],
}

fn means(f: &Fmu) -> [Vector3<f64>; 4] {
    [
        "base.meanForce",
        "base.meanTorque",
        "base.meanBiasForce",
        "base.meanBiasTorque",
    ]
    .map(|n| vec3(f, n))
}

/// One step of `h` from `t` on `f`, with the momenta read at the end of the previous step
/// (`prev`, before any input was set at `t`): the step means and the momenta at both ends.
fn mean_step(f: &Fmu, t: f64, h: f64, prev: (Vector3<f64>, Vector3<f64>)) -> MeanStep {
    f.step_ok(t, h);
    MeanStep {
        mean: means(f),
        p: [prev.0, vec3(f, "momentum")],
        h: [prev.1, vec3(f, "angularMomentum")],
    }
}

fn momenta(f: &Fmu) -> (Vector3<f64>, Vector3<f64>) {
    (vec3(f, "momentum"), vec3(f, "angularMomentum"))
}

/// Issue 12: on a fixed base the step means are the momentum balance exactly,
/// `base.meanForce = m g − Δp/h` and (without gravity) `base.meanTorque = −Δh/h`, in both drive
/// modes; the latch's impulse is in the mean of the step that holds it; at t = 0 the means are
/// the instantaneous wrenches.
#[test]
fn step_means_are_the_momentum_delivered_impulses_included() {
    // Differences of momenta of size ~10 over a step: rounding of a few ε of the momentum / h.
    let tol = |scale: f64, h: f64| 1e-13 * (1.0 + scale) / h;
    // At t = 0: the instantaneous values.
    for kind in [SLE, HOOP] {
        let f = Fmu::with_mode(kind, 0, &[], &[], None);
        let inst = [
            "base.force",
            "base.torque",
            "base.biasForce",
            "base.biasTorque",
        ];
        for (m, n) in means(&f).iter().zip(inst) {
            assert_eq!(*m, vec3(&f, n), "{kind:?} {n}");
        }
        assert_eq!(vec3(&f, "meanCom"), vec3(&f, "com"));
    }
    // The SLE in gravity, motion-driven (default scenario): the force balance.
    let f = Fmu::with_mode(SLE, 0, &[], &[], None);
    let mech = SLE.mechanism();
    let (m, g) = (f.get("mass"), Vector3::new(0.0, 0.0, -9.8));
    let h = 0.01;
    for k in 0..50 {
        let t = k as f64 * h;
        let (q, qd, qdd) = (mech.scenario)(t);
        let prev = momenta(&f);
        for (n, x) in [("angle_in", q), ("speed_in", qd), ("accel_in", qdd)] {
            assert_eq!(f.set(n, x), fmi2OK);
        }
        let s = mean_step(&f, t, h, prev);
        let want = g * m - (s.p[1] - s.p[0]) / h;
        assert!(
            (s.mean[0] - want).norm() <= tol(s.p[1].norm(), h),
            "t = {t}: {} vs {want}",
            s.mean[0]
        );
        // The bias equals the full wrench on a fixed base.
        assert_eq!(s.mean[0], s.mean[2]);
    }
    // The hoop in orbit, torque-driven by the spring to its latch: the torque balance,
    // `−Δh/h`, through the latch (its impulse stops the relative motion within one step).
    let f = Fmu::torque(
        HOOP,
        &[],
        &[
            ("angle_start", 10f64.to_radians()),
            ("spring_stiffness", 0.05),
            ("spring_preload", 0.4),
            ("spring_reference", 10f64.to_radians()),
            ("damping", 2.0),
        ],
        None,
    );
    let h = 0.05;
    let mut latch_mean = None;
    for k in 0..1400 {
        let t = k as f64 * h;
        let was = f.deployed();
        let s = mean_step(&f, t, h, momenta(&f));
        let want = -(s.h[1] - s.h[0]) / h;
        let scale = s.h[0].norm().max(s.h[1].norm());
        assert!(
            (s.mean[1] - want).norm() <= tol(scale, h),
            "t = {t}: {} vs {want}",
            s.mean[1]
        );
        assert!((s.mean[0] + (s.p[1] - s.p[0]) / h).norm() <= tol(s.p[0].norm(), h));
        if !was && f.deployed() {
            latch_mean = Some((s.mean[3], s.h[0]));
            break;
        }
    }
    let (mean, h0) = latch_mean.expect("latched within 70 s");
    // Latched: at rest, h = 0 after the step; the mean carries the whole relative angular
    // momentum (the latch's share of it dwarfs the wrench sampled before).
    assert!(vec3(&f, "angularMomentum").norm() == 0.0);
    assert!(
        (mean * h - h0).norm() <= 1e-12 * (1.0 + h0.norm()),
        "{mean} vs {h0}"
    );
    // What the sampled bias wrench hands over instead: the latched hoop's, nothing.
    let sampled = vec3(&f, "base.biasTorque");
    assert!(
        h0.norm() > 0.05 && sampled.norm() * h <= 1e-9 * h0.norm(),
        "{h0}, {sampled}"
    );
}

/// Issue 12: on a rotating, accelerating base in gravity the step means equal a fine quadrature
/// (composite Simpson) of the engine's instantaneous wrenches along the step's motion (the
/// commanded polynomial, the base's angular velocity carried by its acceleration), to the
/// Hermite rule's fourth order.
#[test]
fn step_means_match_a_fine_quadrature_on_a_moving_base() {
    let base = BaseMotion {
        omega: Vector3::new(0.05, -0.02, 0.1),
        alpha: Vector3::new(-0.01, 0.03, 0.02),
        accel: Vector3::new(0.2, 0.1, -0.3),
    };
    for (kind, q0, h) in [(SLE, 0.7, 0.01), (HOOP, 1.2, 0.05)] {
        let mech = kind.mechanism();
        let (q, qd, qdd) = (q0, 0.3, -0.2);
        // From the initial state at the inputs: no jump at the step's start.
        let fi = Fmu::with_mode(
            kind,
            0,
            &[],
            &[("angle_in", q), ("speed_in", qd), ("accel_in", qdd)],
            None,
        );
        set_base(&fi, &base);
        fi.step_ok(0.0, h);
        let got = means(&fi);
        let model = mech.build(&mech.default_values()).unwrap();
        let mut data = Data::new(&model);
        let n = 200;
        let mut sum = [Vector3::zeros(); 4];
        for i in 0..=n {
            let tau = h * i as f64 / n as f64;
            let w = if i == 0 || i == n {
                1.0
            } else if i % 2 == 1 {
                4.0
            } else {
                2.0
            };
            let (qt, qdt, qddt) = (q + qd * tau + 0.5 * qdd * tau * tau, qd + qdd * tau, qdd);
            kinematics::update(&model, &mut data, qt).unwrap();
            let b = base.carried(tau);
            let full = base::base_wrench(&model, &data, qdt, qddt, &b);
            let spin = BaseMotion {
                omega: b.omega,
                ..BaseMotion::default()
            };
            let bias = base::base_wrench(&model, &data, qdt, qddt, &spin);
            for (s, v) in
                sum.iter_mut()
                    .zip([full.force(), full.moment(), bias.force(), bias.moment()])
            {
                *s += v * w;
            }
        }
        let want = sum.map(|s| s / (3.0 * n as f64));
        for (k, (g, w)) in got.iter().zip(&want).enumerate() {
            // The Hermite rule's h⁵ term and the general solve vs the fast path (hoop).
            let tol = 1e-8 * (1.0 + w.norm());
            assert!((g - w).norm() <= tol, "{kind:?} mean {k}: {g} vs {w}");
        }
    }
}
