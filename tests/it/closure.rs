//! Issue 10 item 2: loop closure on mechanisms nobody derived by hand (a Bennett linkage, a
//! planar lazy-tongs mast of 4 SLEs), checked against their closed-form relations, by finite
//! differences and power balance; its failures (a singular configuration in the way, a
//! four-bar's toggle, DOF 2), determinism, limits, and no panic on random assemblies.
//!
//! The two mechanisms are the example files `examples/mechanisms/bennett.toml` and
//! `lazy_tongs4.toml` (written by `examples/mechanisms/generate.py`), read by
//! `mechanisms::file`; the closed-form relations below use the generator's parameters.

use nalgebra::{Matrix3, Point3, Unit, Vector3};
use proptest::prelude::*;
use screwfmu::dynamics;
use screwfmu::graph::{BodyId, JointId};
use screwfmu::kinematics::{self, KinematicsError, closure};
use screwfmu::mechanisms::assembly::{self, Assembly, AssemblyBody, AssemblyJoint};
use screwfmu::mechanisms::file::{self, MechanismFile};
use screwfmu::mechanisms::sle3;
use screwfmu::model::{ClosureError, Data, Model};

/// Central differences with step 1e-5 rad: truncation (h²/6)·(third derivative) and rounding
/// (1e-16 · value / h ≈ 1e-11) are both below 1e-8 of the derivatives of these mechanisms.
const FD_H: f64 = 1e-5;
/// Accepted finite-difference error relative to the derivative's scale.
const FD_TOL: f64 = 1e-7;

/// Central inertia of a slender uniform rod along `d` (unit), world axes: `m L²/12 (E − d dᵀ)`.
fn rod_inertia(mass: f64, length: f64, d: &Vector3<f64>) -> Matrix3<f64> {
    (Matrix3::identity() - d * d.transpose()) * (mass * length * length / 12.0)
}

fn body(name: &str, mass: f64, com: Point3<f64>, inertia: Matrix3<f64>) -> AssemblyBody {
    AssemblyBody {
        name: name.into(),
        mass,
        com,
        inertia,
    }
}

fn ground(name: &str) -> AssemblyBody {
    body(name, 0.0, Point3::origin(), Matrix3::zeros())
}

fn joint(
    name: &str,
    parent: u32,
    child: u32,
    point: Point3<f64>,
    axis: Vector3<f64>,
) -> AssemblyJoint {
    AssemblyJoint {
        name: name.into(),
        parent: BodyId(parent),
        child: BodyId(child),
        point,
        axis: Unit::new_normalize(axis),
        kind: screwfmu::graph::JointKind::Revolute,
        axis2: None,
    }
}

// ---------------------------------------------------------------------------------------------
// Bennett's linkage (generate.py bennett: a = 1, α = 0.5, β = 1.1, 0.5 kg/m, θ1 = 0.7 in (0.2, 2.9))

const BENNETT_ALPHA: f64 = 0.5;
const BENNETT_BETA: f64 = 1.1;

/// Bennett's closed form: `tan(θ1/2) tan(θ2/2) = sin((β+α)/2) / sin((β−α)/2)`.
fn bennett_theta2(theta1: f64) -> f64 {
    let k =
        ((BENNETT_BETA + BENNETT_ALPHA) / 2.0).sin() / ((BENNETT_BETA - BENNETT_ALPHA) / 2.0).sin();
    2.0 * (k / (theta1 / 2.0).tan()).atan()
}

/// An example mechanism file, read and built.
fn example(name: &str) -> (MechanismFile, Model) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/mechanisms")
        .join(name);
    let text = std::fs::read_to_string(&path).unwrap();
    let f = file::parse(&text, &path.display().to_string()).unwrap_or_else(|e| panic!("{e}"));
    let m = f.build_for_motion().unwrap_or_else(|e| panic!("{e}"));
    (f, m)
}

/// `bennett.toml`: generate.py's defaults (a = 1, α = 0.5, β = 1.1, 0.5 kg/m), crank angle
/// 0.7 rad in (0.2, 2.9), scenario to 2.2 rad in 5 s.
fn bennett() -> (MechanismFile, Model) {
    let (f, m) = example("bennett.toml");
    let a = f.assembly();
    assert_eq!((a.drive_angle, a.min, a.max), (0.7, 0.2, 2.9));
    assert_eq!((f.scenario().to, f.scenario().duration), (2.2, 5.0));
    assert_eq!(m.joints[0].name, "A");
    (f, m)
}

// ---------------------------------------------------------------------------------------------
// Lazy tongs (generate.py mast: 4 SLEs, l = 0.5, 0.5 kg bars, q0 = 30° in (0, π), a1 fixed)

const TONGS_L: f64 = 0.5;
const TONGS_SLES: usize = 4;
/// The drive angle the tongs are assembled at: 30°, as generate.py writes it
/// (`math.radians(30)`, one ulp below `π/6`).
const TONGS_Q0: f64 = 30.0 * (std::f64::consts::PI / 180.0);

/// `lazy_tongs4.toml`: generate.py's defaults (4 SLEs, bars 1 m, 0.5 kg, a1 fixed, drive P1),
/// assembled at 30° in (0, π), scenario to 150° in 10 s.
fn lazy_tongs() -> (MechanismFile, Model) {
    let (f, m) = example("lazy_tongs4.toml");
    let a = f.assembly();
    assert_eq!(
        (a.drive_angle, a.min, a.max),
        (TONGS_Q0, 0.0, std::f64::consts::PI)
    );
    assert_eq!(m.bodies[0].name, "a1");
    assert_eq!(m.joints[m.drive.index()].name, "P1");
    (f, m)
}

/// The lazy tongs' pivots in closed form: `P_{i+1} = i · 2l sin(q/2) · e(φ)`, with `e(φ)` the
/// mast's axis, at `φ = q0/2 + π/2 − q/2` from +x in the x–z plane (a1 is fixed, so the axis
/// turns by half the drive angle).
fn tongs_pivot(i: usize, q: f64) -> Vector3<f64> {
    let phi = TONGS_Q0 / 2.0 + std::f64::consts::FRAC_PI_2 - q / 2.0;
    Vector3::new(phi.cos(), 0.0, phi.sin()) * ((i - 1) as f64 * 2.0 * TONGS_L * (q / 2.0).sin())
}

// ---------------------------------------------------------------------------------------------
// Shared checks

/// Poses against twists and twists against accelerations, by central differences, for every
/// body at every `q` in `qs`.
fn finite_differences(m: &Model, qs: &[f64]) {
    let (mut d, mut lo, mut hi) = (Data::new(m), Data::new(m), Data::new(m));
    for &q in qs {
        kinematics::update(m, &mut d, q).unwrap();
        kinematics::update(m, &mut lo, q - FD_H).unwrap();
        kinematics::update(m, &mut hi, q + FD_H).unwrap();
        let vscale = (0..m.nbodies())
            .map(|k| kinematics::com_velocity(&d, BodyId(k as u32), 1.0).amax())
            .fold(0.0, f64::max);
        let ascale = (0..m.nbodies())
            .map(|k| kinematics::com_acceleration(&d, BodyId(k as u32), 1.0, 0.0).amax())
            .fold(0.0, f64::max);
        let jscale = d
            .jacobians
            .iter()
            .map(|j| j.as_vector().amax())
            .fold(0.0, f64::max);
        let kscale = d
            .kappa
            .iter()
            .map(|j| j.as_vector().amax())
            .fold(0.0, f64::max);
        for k in 0..m.nbodies() {
            let b = BodyId(k as u32);
            let name = &m.bodies[k].name;
            let (pl, ph) = (&lo.placement.poses[k], &hi.placement.poses[k]);
            let v_fd = (ph.translation.vector - pl.translation.vector) / (2.0 * FD_H);
            let v = kinematics::com_velocity(&d, b, 1.0);
            assert!(
                (v - v_fd).amax() <= FD_TOL * vscale,
                "{name} q={q}: v {v:?} fd {v_fd:?}"
            );
            let w_fd = (ph.rotation * pl.rotation.inverse()).scaled_axis() / (2.0 * FD_H);
            let w = d.jacobians[k].angular();
            assert!(
                (w - w_fd).amax() <= FD_TOL * jscale,
                "{name} q={q}: ω {w:?} fd {w_fd:?}"
            );
            let a_fd = (kinematics::com_velocity(&hi, b, 1.0)
                - kinematics::com_velocity(&lo, b, 1.0))
                / (2.0 * FD_H);
            let a = kinematics::com_acceleration(&d, b, 1.0, 0.0);
            assert!(
                (a - a_fd).amax() <= FD_TOL * ascale,
                "{name} q={q}: a {a:?} fd {a_fd:?}"
            );
            let k_fd = (hi.jacobians[k] - lo.jacobians[k]) * (0.5 / FD_H);
            assert!(
                (d.kappa[k].as_vector() - k_fd.as_vector()).amax() <= FD_TOL * kscale.max(jscale),
                "{name} q={q}: κ {:?} fd {:?}",
                d.kappa[k],
                k_fd
            );
            // Joint angles against rate ratios.
        }
        for j in 0..m.njoints() {
            let u_fd = (hi.joint_angles()[j] - lo.joint_angles()[j]) / (2.0 * FD_H);
            let w_fd = (hi.rate_ratios[j] - lo.rate_ratios[j]) / (2.0 * FD_H);
            let us = d.rate_ratios.iter().fold(0.0f64, |s, x| s.max(x.abs()));
            let ws = d
                .accel_bias
                .iter()
                .fold(0.0f64, |s, x| s.max(x.abs()))
                .max(us);
            assert!(
                (d.rate_ratios[j] - u_fd).abs() <= FD_TOL * us,
                "u[{j}] q={q}"
            );
            assert!(
                (d.accel_bias[j] - w_fd).abs() <= FD_TOL * ws,
                "w[{j}] q={q}"
            );
        }
    }
}

/// Power balance along a motion: the drive torque times the speed equals d(K + V)/dt (central
/// difference in time, step 1e-4 s), to 1e-7 of the largest power.
fn power_balance(m: &Model, motion: impl Fn(f64) -> (f64, f64, f64), big_t: f64) {
    let mut d = Data::new(m);
    let mut energy = |t: f64| {
        let (q, qd, _) = motion(t);
        kinematics::update(m, &mut d, q).unwrap();
        dynamics::kinetic_energy(m, &d, qd) + dynamics::potential_energy(m, &d)
    };
    let h = 1e-4;
    let mut rows = Vec::new();
    for k in 1..40 {
        let t = big_t * k as f64 / 40.0;
        let rate = (energy(t + h) - energy(t - h)) / (2.0 * h);
        let (q, qd, qdd) = motion(t);
        let mut dd = Data::new(m);
        kinematics::update(m, &mut dd, q).unwrap();
        let torque = dynamics::inverse_dynamics(m, &dd, qd, qdd);
        let eom = dynamics::eom_terms(m, &dd).torque(qd, qdd);
        assert!((eom - torque).abs() <= 1e-10 * (1.0 + torque.abs()));
        rows.push((t, torque * qd, rate));
    }
    let scale = rows.iter().map(|r| r.1.abs()).fold(0.0, f64::max);
    assert!(scale > 1e-3, "the motion must do work: {scale}");
    let worst = rows.iter().map(|r| (r.1 - r.2).abs()).fold(0.0, f64::max) / scale;
    assert!(
        worst <= 1e-7,
        "{}: power balance off by {worst:e} of {scale} W",
        m.name
    );
}

fn mobility_figures(m: &Model, q: f64) -> (usize, usize, usize, usize, usize) {
    let r = kinematics::mobility(m, &Data::new(m), q).unwrap();
    (r.bodies, r.joints, r.loops, r.rank, r.dof)
}

// ---------------------------------------------------------------------------------------------
// Bennett

#[test]
fn bennett_follows_its_closed_form_input_output_relation() {
    let (_, m) = bennett();
    assert_eq!(mobility_figures(&m, 0.7), (4, 4, 1, 3, 1));
    let mut d = Data::new(&m);
    let t2_0 = bennett_theta2(0.7);
    let mut worst = 0.0f64;
    for k in 1..100 {
        let q = 0.2 + 2.7 * k as f64 / 100.0;
        kinematics::update(&m, &mut d, q).unwrap();
        assert!(d.position_residual <= closure::CLOSURE_TOLERANCE);
        let th = d.joint_angles();
        let dt2 = bennett_theta2(q) - t2_0;
        // θ1 = q, θ2 from the closed form, θ3 = −θ1, θ4 = −θ2 (from the described angles).
        let expect = [q - 0.7, dt2, -(q - 0.7), -dt2];
        for j in 0..4 {
            worst = worst.max((th[j] - expect[j]).abs());
        }
        // The rates: dθ2/dθ1 from the closed form, by a central difference of it.
        let u2 = (bennett_theta2(q + 1e-6) - bennett_theta2(q - 1e-6)) / 2e-6;
        assert!(
            (d.rate_ratios[1] - u2).abs() <= 1e-8 * (1.0 + u2.abs()),
            "u2 at {q}"
        );
        assert!(
            (d.rate_ratios[3] + u2).abs() <= 1e-8 * (1.0 + u2.abs()),
            "u4 at {q}"
        );
    }
    assert!(worst <= 1e-11, "Bennett relation off by {worst:e} rad");
}

#[test]
fn bennett_finite_differences_and_power_balance() {
    let (f, m) = bennett();
    finite_differences(&m, &[0.3, 0.7, 1.5, 2.5, 2.85]);
    let s = *f.scenario();
    power_balance(&m, |t| file::cycloid(0.7, s.to, s.duration, t), s.duration);
}

// ---------------------------------------------------------------------------------------------
// Lazy tongs

#[test]
fn lazy_tongs_pivots_follow_the_closed_form() {
    let (_, m) = lazy_tongs();
    assert_eq!(mobility_figures(&m, TONGS_Q0), (8, 10, 3, 9, 1));
    assert_eq!(mobility_figures(&m, 2.0), (8, 10, 3, 9, 1));
    let pivots: Vec<usize> = (1..=TONGS_SLES)
        .map(|i| m.joint_id(&format!("P{i}")).unwrap().index())
        .collect();
    let mut d = Data::new(&m);
    for k in 1..60 {
        let q = std::f64::consts::PI * k as f64 / 60.0;
        kinematics::update(&m, &mut d, q).unwrap();
        for (i, &j) in pivots.iter().enumerate() {
            let p = d.placement.joints[j].point.coords;
            let e = tongs_pivot(i + 1, q);
            assert!((p - e).amax() <= 1e-11, "P{} at {q}: {p:?} vs {e:?}", i + 1);
        }
        // Every bar turns at ±1/2 of the drive rate about y (planar, a1 fixed: b bars at +1,
        // a bars at 0 for SLE 1; the mast turns as a whole by −1/2 and each bar by ±1/2).
        for b in 1..m.nbodies() {
            let w = d.jacobians[b].angular();
            assert!(w.x.abs() < 1e-12 && w.z.abs() < 1e-12, "planar");
        }
    }
}

#[test]
fn lazy_tongs_finite_differences_and_power_balance() {
    let (f, m) = lazy_tongs();
    finite_differences(&m, &[0.2, TONGS_Q0, 1.3, 2.4, 2.9]);
    let s = *f.scenario();
    assert!((s.to - 150f64.to_radians()).abs() < 1e-15 && s.duration == 10.0);
    power_balance(
        &m,
        |t| file::cycloid(TONGS_Q0, s.to, s.duration, t),
        s.duration,
    );
}

// ---------------------------------------------------------------------------------------------
// Failures

fn closure_error(r: Result<(), KinematicsError>) -> ClosureError {
    match r {
        Err(KinematicsError::Closure(e)) => e,
        other => panic!("expected a closure error, got {other:?}"),
    }
}

/// The SLE driven past β = π/2 (flat: SPEC's singular configuration): the continuation finds
/// the singular point it would cross and stops there; beyond it, every placement is refused
/// with that point, its loop and residual.
#[test]
fn the_sle_driven_through_flat_stops_at_the_singular_configuration() {
    let m = sle3::build(&sle3::TripleSleParams::default()).unwrap();
    let mut d = Data::new(&m);
    kinematics::update(&m, &mut d, 0.4).unwrap();
    let a = Assembly::from_model(&m, &d, 0.0, 2.5);
    let am = assembly::build(&a).unwrap();
    let lc = am.loop_closure().unwrap();
    let (below, above) = lc.stops();
    assert!(below.is_none());
    let stop = above.expect("a stop at flat");
    assert!(
        (stop.q - std::f64::consts::FRAC_PI_2).abs() < 1e-6,
        "{stop:?}"
    );
    assert!(
        matches!(stop.error, ClosureError::Singular { .. }),
        "{stop:?}"
    );
    let mut ad = Data::new(&am);
    kinematics::update(&am, &mut ad, 1.5).unwrap();
    for q in [1.6, 2.0, 2.4] {
        let e = closure_error(kinematics::update(&am, &mut ad, q));
        let ClosureError::Unreachable {
            q: at,
            stop_q,
            stop,
        } = &e
        else {
            panic!("{e:?}");
        };
        assert_eq!(*at, q);
        assert!((stop_q - std::f64::consts::FRAC_PI_2).abs() < 1e-6);
        let ClosureError::Singular { cut, residual, .. } = stop.as_ref() else {
            panic!("{stop:?}");
        };
        assert!(am.joint_id(cut).is_some(), "the loop's cut joint {cut}");
        assert!(*residual <= closure::CLOSURE_TOLERANCE);
        let text = e.to_string();
        assert!(
            text.contains(&format!("q = {q} rad")) && text.contains(cut.as_str()),
            "{text}"
        );
    }
}

/// A planar crank–rocker four-bar driven at its rocker: the rocker's travel ends at the two
/// toggle positions (crank and coupler aligned). Its geometry: ground pivots A = 0 and
/// D = (d, 0), crank a, coupler b, rocker c.
fn four_bar(psi0: f64) -> (Assembly, f64, f64) {
    let (a, b, c, dd) = (0.3, 1.0, 0.8, 1.0);
    let z = Vector3::z();
    let pd = Vector3::new(dd, 0.0, 0.0);
    let pc = pd + Vector3::new(psi0.cos(), psi0.sin(), 0.0) * c;
    // B: |B| = a, |B − C| = b; the solution left of A→C.
    let r = pc.norm();
    let x = (a * a - b * b + r * r) / (2.0 * r);
    let h = (a * a - x * x).sqrt();
    let e = pc / r;
    let pb = e * x + z.cross(&e) * h;
    let toggle = |len: f64| ((len * len - dd * dd - c * c) / (2.0 * dd * c)).acos();
    let rod = |name: &str, p: Vector3<f64>, q: Vector3<f64>| {
        let len = (q - p).norm();
        body(
            name,
            len,
            Point3::from((p + q) / 2.0),
            rod_inertia(len, len, &((q - p) / len)),
        )
    };
    let bodies = vec![
        ground("ground"),
        rod("crank", Vector3::zeros(), pb),
        rod("coupler", pb, pc),
        rod("rocker", pc, pd),
    ];
    let joints = vec![
        joint("D", 0, 3, Point3::from(pd), z),
        joint("A", 0, 1, Point3::origin(), z),
        joint("B", 1, 2, Point3::from(pb), z),
        joint("C", 2, 3, Point3::from(pc), z),
    ];
    let asm = Assembly {
        name: "FourBar".into(),
        bodies,
        joints,
        fixed: BodyId(0),
        drive: JointId(0),
        drive_angle: psi0,
        min: 1.2,
        max: 2.6,
        gravity: Vector3::zeros(),
    };
    (asm, toggle(a + b), toggle(b - a))
}

#[test]
fn a_four_bar_driven_into_its_toggles_stops_there() {
    let (a, lo, hi) = four_bar(1.9);
    let m = assembly::build(&a).unwrap();
    let (below, above) = m.loop_closure().unwrap().stops();
    let (below, above) = (below.expect("lower toggle"), above.expect("upper toggle"));
    // The stop is the first angle the continuation could not reach: within its shortest step
    // of the toggle.
    assert!((below.q - lo).abs() < 1e-6, "{below:?} vs toggle {lo}");
    assert!((above.q - hi).abs() < 1e-6, "{above:?} vs toggle {hi}");
    let mut d = Data::new(&m);
    for q in [lo + 1e-3, 1.9, hi - 1e-3] {
        kinematics::update(&m, &mut d, q).unwrap();
        assert!(d.position_residual <= closure::CLOSURE_TOLERANCE);
    }
    for q in [1.25, lo - 1e-3, hi + 1e-3, 2.55] {
        let e = closure_error(kinematics::update(&m, &mut d, q));
        assert!(matches!(e, ClosureError::Unreachable { .. }), "{e:?}");
        assert!(e.to_string().contains(&format!("q = {q} rad")), "{e}");
    }
    // Near the toggles the crank's rate per unit drive grows without bound.
    kinematics::update(&m, &mut d, hi - 1e-5).unwrap();
    assert!(d.rate_ratios[1].abs() > 30.0, "{}", d.rate_ratios[1]);
}

/// A planar five-bar (four moving links, five joints) has DOF 2: mobility says so, and the
/// engine refuses to move it.
#[test]
fn a_dof_2_assembly_is_reported_and_refused() {
    let z = Vector3::z();
    let pts = [
        Vector3::new(0.0, 0.0, 0.0),
        Vector3::new(0.2, 0.9, 0.0),
        Vector3::new(1.0, 1.3, 0.0),
        Vector3::new(1.8, 0.8, 0.0),
        Vector3::new(2.0, 0.0, 0.0),
    ];
    let mut bodies = vec![ground("ground")];
    for k in 0..4 {
        let (p, q) = (pts[k], pts[k + 1]);
        let len = (q - p).norm();
        bodies.push(body(
            &format!("l{k}"),
            1.0,
            Point3::from((p + q) / 2.0),
            rod_inertia(1.0, len, &((q - p) / len)),
        ));
    }
    let joints = (0..5)
        .map(|k| {
            joint(
                &format!("J{k}"),
                k as u32,
                ((k + 1) % 5) as u32,
                Point3::from(pts[k]),
                z,
            )
        })
        .collect();
    let a = Assembly {
        name: "FiveBar".into(),
        bodies,
        joints,
        fixed: BodyId(0),
        drive: JointId(0),
        drive_angle: 0.5,
        min: 0.0,
        max: 1.0,
        gravity: Vector3::zeros(),
    };
    let m = assembly::build(&a).unwrap();
    let r = kinematics::mobility(&m, &Data::new(&m), 0.5).unwrap();
    assert_eq!((r.joints, r.rank, r.dof), (5, 3, 2));
    let mut d = Data::new(&m);
    let e = closure_error(kinematics::update(&m, &mut d, 0.5));
    assert!(matches!(e, ClosureError::Singular { .. }), "{e:?}");
    let e = closure_error(kinematics::update(&m, &mut d, 0.6));
    assert!(matches!(e, ClosureError::Unreachable { .. }), "{e:?}");
}

// ---------------------------------------------------------------------------------------------
// Determinism

fn bits(d: &Data) -> Vec<u64> {
    let mut v = Vec::new();
    for p in &d.placement.poses {
        v.extend(p.translation.vector.iter().map(|x| x.to_bits()));
        v.extend(p.rotation.coords.iter().map(|x| x.to_bits()));
    }
    for s in d.screws.iter().chain(&d.jacobians).chain(&d.kappa) {
        v.extend(s.as_vector().iter().map(|x| x.to_bits()));
    }
    v.extend(
        d.rate_ratios
            .iter()
            .chain(&d.accel_bias)
            .chain(d.joint_angles())
            .map(|x| x.to_bits()),
    );
    v
}

/// The same q gives the same bits whatever was evaluated before: a fresh workspace, one that
/// stepped there along a path, one that jumped around, one after a failed evaluation, and a
/// model built again from the same assembly.
#[test]
fn placement_is_deterministic_whatever_the_history() {
    let sle = sle3::build(&sle3::TripleSleParams::default()).unwrap();
    let mut d = Data::new(&sle);
    kinematics::update(&sle, &mut d, 0.1).unwrap();
    let mut far = Assembly::from_model(&sle, &d, 0.0, 2.0);
    far.name = "far".into();
    let cases = [
        (bennett().1, bennett().1, vec![0.33, 1.234567, 2.8]),
        (lazy_tongs().1, lazy_tongs().1, vec![0.05, 1.0, 3.0]),
        (
            assembly::build(&far).unwrap(),
            assembly::build(&far).unwrap(),
            vec![0.3, 1.2],
        ),
    ];
    for (m, again, qs) in &cases {
        for &q in qs {
            let mut fresh = Data::new(m);
            kinematics::update(m, &mut fresh, q).unwrap();
            let expect = bits(&fresh);
            // Walked from the low end of the declared range (the engine's range reaches 5 %
            // past it, beyond the lazy tongs' folded singular configuration at 0).
            let mut walked = Data::new(m);
            let low = m.drive_range.min.max(0.0);
            for k in 0..=50 {
                let p = low + (q - low) * k as f64 / 50.0;
                if p > low {
                    kinematics::update(m, &mut walked, p).unwrap();
                }
            }
            kinematics::update(m, &mut walked, q).unwrap();
            assert_eq!(bits(&walked), expect, "{} walked to {q}", m.name);
            let mut jumped = Data::new(m);
            for p in [q + 0.1, 0.7, q - 1e-9, q + 1e-7] {
                let _ = kinematics::update(m, &mut jumped, p);
            }
            // A failure in between (outside the range, or past the SLE's flat).
            let _ = kinematics::update(m, &mut jumped, m.drive_range.max + 1.0);
            let _ = kinematics::update(m, &mut jumped, 1.9);
            kinematics::update(m, &mut jumped, q).unwrap();
            assert_eq!(bits(&jumped), expect, "{} jumped to {q}", m.name);
            let mut other = Data::new(again);
            kinematics::update(again, &mut other, q).unwrap();
            assert_eq!(bits(&other), expect, "{} rebuilt at {q}", m.name);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Limits and random input

#[test]
fn assemblies_beyond_the_size_limits_are_refused() {
    let tongs = || lazy_tongs().0.assembly().clone();
    let mut a = tongs();
    let extra = a.bodies[1].clone();
    a.bodies.resize(assembly::MAX_BODIES + 1, extra);
    assert!(assembly::build(&a).is_err());
    let mut a = tongs();
    let extra = a.joints[1].clone();
    a.joints.resize(assembly::MAX_JOINTS + 1, extra);
    assert!(assembly::build(&a).is_err());
    let mut a = tongs();
    a.drive_angle = 4.0;
    assert!(assembly::build(&a).is_err());
    let mut a = tongs();
    a.bodies[2].com.x = f64::NAN;
    assert!(assembly::build(&a).is_err());
    let mut a = tongs();
    a.joints[3].axis = Unit::new_unchecked(Vector3::zeros());
    assert!(assembly::build(&a).is_err());
    let mut a = tongs();
    a.drive = JointId(99);
    assert!(assembly::build(&a).is_err());
    let mut a = tongs();
    a.fixed = BodyId(99);
    assert!(assembly::build(&a).is_err());
}

/// Any assembly of a few bodies and joints (random graph, random axes and points, random range
/// and drive angle): building it, its mobility and placing it anywhere return values, never
/// panic, and respect the anchor limit.
fn random_assembly() -> impl Strategy<Value = Assembly> {
    let v =
        || (-2.0f64..2.0, -2.0f64..2.0, -2.0f64..2.0).prop_map(|(x, y, z)| Vector3::new(x, y, z));
    (2usize..7, 1usize..10)
        .prop_flat_map(move |(nb, nj)| {
            (
                Just(nb),
                proptest::collection::vec(
                    (0..nb as u32, 0..nb as u32, v(), v(), prop::bool::ANY),
                    nj,
                ),
                proptest::collection::vec(v(), nb),
                0..nj as u32,
                (-3.0f64..3.0, 0.01f64..3.0, 0.01f64..3.0),
            )
        })
        .prop_map(|(nb, js, coms, drive, (q0, below, above))| {
            let bodies = (0..nb)
                .map(|k| {
                    body(
                        &format!("b{k}"),
                        k as f64,
                        Point3::from(coms[k]),
                        Matrix3::identity() * 0.1,
                    )
                })
                .collect();
            let joints = js
                .iter()
                .enumerate()
                .map(|(k, &(p, c, point, axis, planar))| {
                    let axis = if planar || axis.norm() < 1e-3 {
                        Vector3::z()
                    } else {
                        axis
                    };
                    AssemblyJoint {
                        name: format!("j{k}"),
                        parent: BodyId(p),
                        child: BodyId(if c == p { (c + 1) % nb as u32 } else { c }),
                        point: Point3::from(point),
                        axis: Unit::new_normalize(axis),
                        kind: screwfmu::graph::JointKind::Revolute,
                        axis2: None,
                    }
                })
                .collect();
            Assembly {
                name: "random".into(),
                bodies,
                joints,
                fixed: BodyId(0),
                drive: JointId(drive),
                drive_angle: q0,
                min: q0 - below,
                max: q0 + above,
                gravity: Vector3::new(0.0, 0.0, -9.8),
            }
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn random_assemblies_never_panic(a in random_assembly(), fractions in proptest::collection::vec(0.0f64..1.0, 4)) {
        if let Ok(m) = assembly::build(&a) {
            let lc = m.loop_closure().unwrap();
            prop_assert!(lc.anchor_angles().len() <= closure::MAX_ANCHORS + 1);
            let mut d = Data::new(&m);
            let _ = kinematics::mobility(&m, &d, a.drive_angle);
            for f in fractions {
                let q = a.min + f * (a.max - a.min);
                match kinematics::update(&m, &mut d, q) {
                    Ok(()) => prop_assert!(d.position_residual <= closure::CLOSURE_TOLERANCE),
                    Err(e) => prop_assert!(!e.to_string().is_empty()),
                }
                let _ = kinematics::mobility(&m, &d, q);
                let _ = dynamics::inverse_dynamics(&m, &d, 1.0, 0.5);
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Constant joint-rate ratios, found from the data

/// The triple-SLE's joint angles are linear in β (paper 1 §2): read from its file, the
/// continuation's anchors say so and give the ratios (hub joints ±1, hinges ±2, as the
/// built-in's closed form), and so are the Hoberman ring's (its angulated elements turn at ±q̇
/// relative to each other); Bennett's are not linear (its closed-form relation).
#[test]
fn constant_rate_ratios_are_found_from_the_anchors() {
    let (_, sle) = example("sle3.toml");
    let r = closure::constant_rates(&sle).expect("the triple-SLE's rates are constant");
    assert_eq!(r.len(), 15);
    for (j, u) in r.iter().enumerate() {
        let nearest = u.round();
        assert!(
            (u - nearest).abs() < 1e-12 && [1.0, 2.0].contains(&nearest.abs()),
            "joint {} ratio {u}",
            sle.joints[j].name
        );
    }
    assert_eq!(r[sle.drive.index()], 1.0);
    assert_eq!(closure::constant_rates(&bennett().1), None);
    let (_, ring) = example("hoberman_ring6.toml");
    let r = closure::constant_rates(&ring).expect("the Hoberman ring's rates are constant");
    assert!(r.iter().all(|u| (u.abs() - 1.0).abs() < 1e-12), "{r:?}");
    let closed = sle3::build(&sle3::TripleSleParams::default()).unwrap();
    assert_eq!(
        closure::constant_rates(&closed),
        None,
        "closed-form models: not asked"
    );
}

/// With constant ratios, `ConstantRates` evaluates the triple-SLE's file without solving the
/// loop equations for the rates: the same placement bit for bit (the same loop closure), and
/// rates, Jacobians, velocity-product terms and torque as the general screw solve to rounding
/// (1e-10 on quantities of order one: the general solve's own rounding grows with its condition
/// towards the flat position, 1.7e-12 measured at β = 1.5); beyond the singular flat position it refuses as the
/// general path does.
#[test]
fn the_constant_rates_evaluator_agrees_with_the_general_solve() {
    use screwfmu::kinematics::{ConstantRates, Evaluator, GeneralPath};
    let (_, m) = example("sle3.toml");
    let fast = ConstantRates::new(closure::constant_rates(&m).unwrap());
    let (mut a, mut b) = (Data::new(&m), Data::new(&m));
    for q in [0.02, 0.1, 0.4, 0.9, 1.2, 1.5] {
        fast.update(&m, &mut a, q).unwrap();
        GeneralPath.update(&m, &mut b, q).unwrap();
        assert_eq!(a.placement, b.placement, "placement at {q}");
        for j in 0..m.njoints() {
            assert!(
                (a.rate_ratios[j] - b.rate_ratios[j]).abs() < 1e-10,
                "rate {j} at {q}"
            );
        }
        for k in 0..m.nbodies() {
            let dj = (a.jacobians[k].as_vector() - b.jacobians[k].as_vector()).amax();
            let dk = (a.kappa[k].as_vector() - b.kappa[k].as_vector()).amax();
            assert!(dj < 1e-10 && dk < 1e-10, "body {k} at {q}: {dj:e} {dk:e}");
        }
        assert!(a.closure_residual <= ConstantRates::RESIDUAL);
        let (qd, qdd) = (0.7, -0.3);
        let (ta, tb) = (
            dynamics::inverse_dynamics(&m, &a, qd, qdd),
            dynamics::inverse_dynamics(&m, &b, qd, qdd),
        );
        assert!(
            (ta - tb).abs() <= 1e-10 * tb.abs().max(1.0),
            "torque at {q}: {ta} {tb}"
        );
    }
    for q in [1.58, 1.6] {
        assert!(
            fast.update(&m, &mut a, q).is_err(),
            "past the flat position at {q}"
        );
        assert!(GeneralPath.update(&m, &mut b, q).is_err());
    }
}
