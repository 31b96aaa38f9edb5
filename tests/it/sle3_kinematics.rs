//! The triple-SLE unit: screw velocities and accelerations against finite differences of the
//! closed-form positions, paper 1's observations, loop closure, power balance and the terms of
//! the equation of motion.

use nalgebra::{Isometry3, Vector3};
use screwfmu::dynamics::{self, eom_terms};
use screwfmu::graph::BodyId;
use screwfmu::kinematics::{self, KinematicsError};
use screwfmu::mechanisms::sle3::{self, TripleSleParams};
use screwfmu::model::{Data, Model, Placement};

/// Richardson-extrapolated central differences with step 1e-3 have truncation error
/// O(h⁴ f⁽⁵⁾) ≈ 1e-12 and rounding error ≈ ε |f| / h ≈ 1e-12 for the O(1–10) quantities here;
/// 1e-9 relative to (1 + |x|) leaves a factor of ~100 for the fifth derivatives.
const FD_TOL: f64 = 1e-9;
const FD_STEP: f64 = 1e-3;

/// Loop equations are solved by a backward-stable QR: residuals at rounding level.
const CLOSURE_TOL: f64 = 1e-12;

fn richardson<F: Fn(f64) -> nalgebra::DVector<f64>>(f: F, x: f64) -> nalgebra::DVector<f64> {
    let d = |h: f64| (f(x + h) - f(x - h)) / (2.0 * h);
    (d(FD_STEP / 2.0) * 4.0 - d(FD_STEP)) / 3.0
}

fn model() -> Model {
    sle3::build(&TripleSleParams::default()).unwrap()
}

fn place(m: &Model, q: f64) -> Placement {
    let mut p = Placement::default();
    screwfmu::kinematics::place(m, q, &mut p).unwrap();
    p
}

fn betas() -> impl Iterator<Item = f64> {
    (1..=24).map(|k| k as f64 * (std::f64::consts::FRAC_PI_2 / 25.0))
}

fn assert_close(what: &str, a: &nalgebra::DVector<f64>, b: &nalgebra::DVector<f64>, q: f64) {
    let err = (a - b).amax();
    assert!(
        err <= FD_TOL * (1.0 + b.amax()),
        "{what} at β = {q}: screw {a:?} vs finite difference {b:?} (error {err:e})"
    );
}

/// All body centres of mass and orientations (scaled axis of R relative to R(q0)) as one vector.
fn pose_vector(m: &Model, q: f64, q0: &Placement) -> nalgebra::DVector<f64> {
    let p = place(m, q);
    let mut out = Vec::new();
    for (k, pose) in p.poses.iter().enumerate() {
        out.extend(pose.translation.vector.iter());
        let rel = pose.rotation * q0.poses[k].rotation.inverse();
        out.extend(rel.scaled_axis().iter());
    }
    nalgebra::DVector::from_vec(out)
}

#[test]
fn screw_velocities_match_finite_differences_of_positions() {
    let m = model();
    let mut d = Data::new(&m);
    for q in betas() {
        kinematics::update(&m, &mut d, q).unwrap();
        let p0 = place(&m, q);
        let fd = richardson(|x| pose_vector(&m, x, &p0), q);
        let mut screw = Vec::new();
        for b in 0..m.nbodies() {
            screw.extend(kinematics::com_velocity(&d, BodyId(b as u32), 1.0).iter());
            screw.extend(d.jacobians[b].angular().iter());
        }
        assert_close(
            "COM velocities and angular velocities",
            &nalgebra::DVector::from_vec(screw),
            &fd,
            q,
        );
    }
}

#[test]
fn screw_accelerations_match_finite_differences_of_velocities() {
    let m = model();
    let mut d = Data::new(&m);
    let unit_velocities = |q: f64| {
        let mut d = Data::new(&m);
        kinematics::update(&m, &mut d, q).unwrap();
        let mut v = Vec::new();
        for b in 0..m.nbodies() {
            v.extend(d.jacobians[b].as_vector().iter());
            v.extend(kinematics::com_velocity(&d, BodyId(b as u32), 1.0).iter());
        }
        v.extend(d.rate_ratios.iter());
        nalgebra::DVector::from_vec(v)
    };
    for q in betas() {
        kinematics::update(&m, &mut d, q).unwrap();
        // At q̇ = 1, q̈ = 0 the time derivative is the derivative along β.
        let fd = richardson(unit_velocities, q);
        let mut screw = Vec::new();
        for b in 0..m.nbodies() {
            let id = BodyId(b as u32);
            screw.extend(
                kinematics::body_twist_derivative(&d, id, 1.0, 0.0)
                    .as_vector()
                    .iter(),
            );
            screw.extend(kinematics::com_acceleration(&d, id, 1.0, 0.0).iter());
        }
        screw.extend(d.accel_bias.iter());
        assert_close(
            "twist derivatives, COM accelerations and joint accelerations",
            &nalgebra::DVector::from_vec(screw),
            &fd,
            q,
        );
    }
}

#[test]
fn joint_axes_are_fixed_in_both_bodies_they_join() {
    let m = model();
    let p0 = place(&m, 0.4);
    for q in betas() {
        let p = place(&m, q);
        for (k, j) in m.joints.iter().enumerate() {
            for body in [j.parent, j.child] {
                let local = |pl: &Placement| {
                    let pose: &Isometry3<f64> = &pl.poses[body.index()];
                    let jp = &pl.joints[k];
                    (
                        pose.inverse_transform_vector(&jp.axis),
                        pose.inverse_transform_point(&jp.point),
                    )
                };
                let (a0, x0) = local(&p0);
                let (a, x) = local(&p);
                assert!(
                    (a - a0).norm() < 1e-13,
                    "axis of {} drifts in {}",
                    j.name,
                    m.bodies[body.index()].name
                );
                assert!(
                    ((x - x0).cross(&a0)).norm() < 1e-12,
                    "joint {} leaves its axis in {}",
                    j.name,
                    m.bodies[body.index()].name
                );
            }
        }
    }
}

#[test]
fn paper1_observations_hold() {
    let m = model();
    let mut d = Data::new(&m);
    let id = |name: &str| m.joint_id(name).unwrap().index();
    for q in betas() {
        kinematics::update(&m, &mut d, q).unwrap();
        // The SLE hinge rate is twice the drive rate (paper 1, conclusion 2).
        for hinge in ["B", "P", "W"] {
            assert!(
                (d.rate_ratios[id(hinge)] - 2.0).abs() < 1e-12,
                "{hinge} at β = {q}"
            );
            assert!(d.accel_bias[id(hinge)].abs() < 1e-12);
        }
        assert_eq!(d.rate_ratios[id("A")], 1.0);
        // Rounding in κ grows with its size (like 1/cos³β towards the flat position) and with
        // the condition number of the loop equations (like 1/cos β, ≈ 16 at the largest β here):
        // 1e-13 of the largest κ is ≈ 450 ε.
        let scale = 1.0
            + d.kappa
                .iter()
                .map(|k| k.as_vector().amax())
                .fold(0.0, f64::max);
        let tol = 1e-13 * scale;
        for b in 0..m.nbodies() {
            let w = d.jacobians[b].angular();
            let dw = d.kappa[b].angular();
            if b < 6 {
                // Hubs never rotate.
                assert!(
                    w.norm() < tol && dw.norm() < tol,
                    "hub {b} rotates at β = {q}: {:e} {:e}",
                    w.norm(),
                    dw.norm()
                );
            } else {
                // No link has a z component of angular velocity or acceleration.
                assert!(w.z.abs() < tol && dw.z.abs() < tol, "link {b} at β = {q}");
                assert!((w.norm() - 1.0).abs() < 1e-12);
            }
        }
    }
}

#[test]
fn loop_closure_holds_along_the_default_scenario() {
    let m = model();
    let mut d = Data::new(&m);
    for k in 0..=200 {
        let t = k as f64 * 0.01;
        let (q, _, _) = sle3::default_scenario(t);
        kinematics::update(&m, &mut d, q).unwrap();
        assert!(
            d.closure_residual <= CLOSURE_TOL,
            "t = {t}: residual {:e}",
            d.closure_residual
        );
        // Every loop's signed joint twists (at the actual rates) sum to zero.
        for lp in &m.topology.loops {
            let mut sum = screwfmu::screw::Twist::zero();
            for &(j, s) in &lp.joints {
                sum += d.screws[j.index()] * (s * d.rate_ratios[j.index()]);
            }
            assert!(sum.as_vector().amax() <= CLOSURE_TOL * m.length_scale);
        }
    }
}

#[test]
fn power_balance_along_the_default_scenario() {
    let m = model();
    let energy = |t: f64| {
        let mut d = Data::new(&m);
        let (q, qd, _) = sle3::default_scenario(t);
        kinematics::update(&m, &mut d, q).unwrap();
        nalgebra::DVector::from_element(
            1,
            dynamics::kinetic_energy(&m, &d, qd) + dynamics::potential_energy(&m, &d),
        )
    };
    let mut d = Data::new(&m);
    for k in 1..40 {
        let t = k as f64 * 0.05;
        let (q, qd, qdd) = sle3::default_scenario(t);
        kinematics::update(&m, &mut d, q).unwrap();
        let power = dynamics::inverse_dynamics(&m, &d, qd, qdd) * qd;
        let rate = richardson(energy, t)[0];
        assert!(
            (power - rate).abs() <= FD_TOL * (1.0 + power.abs()) * 10.0,
            "t = {t}: T·ω = {power}, d(K+V)/dt = {rate}"
        );
    }
}

#[test]
fn equation_of_motion_terms_are_consistent() {
    let m = model();
    let terms = |q: f64| {
        let mut d = Data::new(&m);
        kinematics::update(&m, &mut d, q).unwrap();
        let e = eom_terms(&m, &d);
        nalgebra::DVector::from_vec(vec![e.m, dynamics::potential_energy(&m, &d)])
    };
    let mut d = Data::new(&m);
    for q in betas() {
        kinematics::update(&m, &mut d, q).unwrap();
        let e = eom_terms(&m, &d);
        let fd = richardson(terms, q);
        // c = ½ dm/dq and g = dV/dq (1-DOF Lagrangian structure).
        assert!(
            (e.c - 0.5 * fd[0]).abs() <= FD_TOL * (1.0 + e.c.abs()) * 10.0,
            "c at β = {q}"
        );
        assert!(
            (e.g - fd[1]).abs() <= FD_TOL * (1.0 + e.g.abs()) * 10.0,
            "g at β = {q}"
        );
        assert!(e.m > 0.0);
        // Inverse dynamics by Newton–Euler + virtual work equals m q̈ + c q̇² + g.
        for (qd, qdd) in [(0.3, -1.2), (-2.0, 0.5), (0.0, 0.0)] {
            let t = dynamics::inverse_dynamics(&m, &d, qd, qdd);
            assert!((t - e.torque(qd, qdd)).abs() <= 1e-12 * (1.0 + t.abs()));
        }
        // Kinetic energy is ½ m q̇².
        let k = dynamics::kinetic_energy(&m, &d, 0.7);
        assert!((k - 0.5 * e.m * 0.49).abs() <= 1e-13 * (1.0 + k));
    }
}

#[test]
fn drive_angles_outside_the_open_range_are_rejected_with_the_value_and_range() {
    let m = model();
    let mut d = Data::new(&m);
    for bad in [
        0.0,
        -0.1,
        std::f64::consts::FRAC_PI_2,
        2.0,
        f64::NAN,
        f64::INFINITY,
    ] {
        let err = kinematics::update(&m, &mut d, bad).unwrap_err();
        assert!(matches!(err, KinematicsError::OutOfRange { .. }));
        let msg = err.to_string();
        assert!(
            msg.contains(&format!("{bad}")) && msg.contains("(0, 1.5707963267948966)"),
            "{msg}"
        );
    }
}

#[test]
fn invalid_parameters_are_rejected() {
    for (p, name) in [
        (
            TripleSleParams {
                l: 0.0,
                ..Default::default()
            },
            "l",
        ),
        (
            TripleSleParams {
                m_link: -1.0,
                ..Default::default()
            },
            "m_link",
        ),
        (
            TripleSleParams {
                l1: f64::NAN,
                ..Default::default()
            },
            "l1",
        ),
        (
            TripleSleParams {
                g: Vector3::new(0.0, f64::INFINITY, 0.0),
                ..Default::default()
            },
            "g[2]",
        ),
    ] {
        let err = sle3::build(&p).unwrap_err();
        assert!(err.to_string().contains(name), "{err}");
    }
}

/// The closed-form rates (`sle3::evaluator` (`ConstantRates`): hub joints `±1`, hinges `2` per unit `β̇`) against the
/// general screw solve: the same rate ratios, zero acceleration terms, Jacobians,
/// velocity-product terms and equation-of-motion terms at every test angle, and they close the
/// loops. Both are backward-stable evaluations of the same quantities: they differ by rounding
/// only (`CLOSURE_TOL` relative to the O(1–10) entries). Within 1e-6 of the open range's ends
/// the general solve loses digits (its matrix's condition grows like 1/β and 1/cos β: 4e-10 in
/// u at π/2 − 1e-6) while the constant rates still close the loops to rounding.
#[test]
fn closed_form_rates_match_the_general_screw_solve() {
    use screwfmu::kinematics::Evaluator;
    let m = model();
    let fast = sle3::evaluator();
    let (mut dg, mut df) = (Data::new(&m), Data::new(&m));
    let close = |a: f64, b: f64| (a - b).abs() <= CLOSURE_TOL * (1.0 + a.abs());
    for q in [1e-6, std::f64::consts::FRAC_PI_2 - 1e-6] {
        fast.update(&m, &mut df, q).unwrap();
        assert!(
            df.closure_residual <= CLOSURE_TOL,
            "q = {q}: {}",
            df.closure_residual
        );
    }
    for q in betas() {
        kinematics::update(&m, &mut dg, q).unwrap();
        fast.update(&m, &mut df, q).unwrap();
        assert!(
            df.closure_residual <= CLOSURE_TOL,
            "q = {q}: {}",
            df.closure_residual
        );
        for (j, (a, b)) in dg.rate_ratios.iter().zip(&df.rate_ratios).enumerate() {
            assert!(close(*a, *b), "u[{j}] at q = {q}: {a} vs {b}");
            assert!(b.abs() == 1.0 || *b == 2.0, "u[{j}] = {b}");
        }
        for (j, w) in dg.accel_bias.iter().enumerate() {
            assert!(w.abs() <= CLOSURE_TOL, "w[{j}] at q = {q}: {w}");
            assert_eq!(df.accel_bias[j], 0.0);
        }
        for k in 0..m.nbodies() {
            for (what, a, b) in [
                ("J", &dg.jacobians[k], &df.jacobians[k]),
                ("kappa", &dg.kappa[k], &df.kappa[k]),
            ] {
                for (x, y) in a.as_vector().iter().zip(b.as_vector().iter()) {
                    assert!(close(*x, *y), "{what}[{k}] at q = {q}: {a:?} vs {b:?}");
                }
            }
        }
        let (eg, ef) = (eom_terms(&m, &dg), eom_terms(&m, &df));
        for (what, a, b) in [("m", eg.m, ef.m), ("c", eg.c, ef.c), ("g", eg.g, ef.g)] {
            assert!(close(a, b), "{what} at q = {q}: {a} vs {b}");
        }
    }
    // Outside the open range it refuses as the general path does.
    for q in [0.0, std::f64::consts::FRAC_PI_2, -0.1, f64::NAN] {
        assert!(matches!(
            fast.update(&m, &mut df, q),
            Err(KinematicsError::OutOfRange { .. })
        ));
    }
}
