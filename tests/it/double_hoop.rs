//! Issue 3: the double-hoop truss (SPEC §2) — check values, mobility, both solution paths.

use nalgebra::Vector3;
use screwfmu::graph::BodyId;
use screwfmu::kinematics::{self, RankMethod, Solver};
use screwfmu::mechanisms::double_hoop::{
    self as dh, DoubleHoopParams, Part,
    fast::{FastPath, MotionError},
};
use screwfmu::mechanisms::sle3;
use screwfmu::model::{BuildError, Data, Model};
use screwfmu::{dynamics, screw::Twist};

/// SPEC gives 10 significant digits; 1e-9 relative is what they support.
const SPEC_DIGITS: f64 = 1e-9;
/// The two solution paths compute the same quantities by different arithmetic (closed-form
/// derivatives vs. a least-squares screw solve); the issue asks for agreement to 1e-9.
const PATHS_AGREE: f64 = 1e-9;
/// Loop-closure residual bound of the velocity solution (per unit rate, scaled rows): rounding
/// of a well-conditioned solve of a few hundred unknowns.
const CLOSURE: f64 = 1e-12;

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-300)
}

fn params(n: usize) -> DoubleHoopParams {
    DoubleHoopParams {
        sides: n,
        ..DoubleHoopParams::default()
    }
}

fn twist_close(a: &Twist, b: &Twist, tol: f64) -> bool {
    (a.as_vector() - b.as_vector()).amax() <= tol * (1.0 + b.as_vector().amax())
}

#[test]
fn check_values_n12_at_30_s_both_paths() {
    let p = DoubleHoopParams::default();
    let model = dh::build(&p).unwrap();
    let (q, qd, qdd) = dh::default_scenario(30.0);
    assert!(close(q.to_degrees(), 19.81126615, SPEC_DIGITS), "theta {q}");
    let fast = FastPath::new(&p, Part::Hoop).unwrap();
    let mut fdata = Data::new(&model);
    fast.update(&model, &mut fdata, q, qd).unwrap();
    let mut gdata = Data::new(&model);
    assert_eq!(gdata.solver(), Solver::SparseQr);
    kinematics::update(&model, &mut gdata, q).unwrap();
    for data in [&fdata, &gdata] {
        let t = dynamics::inverse_dynamics(&model, data, qd, qdd);
        let k = dynamics::kinetic_energy(&model, data, qd);
        assert!(close(t, 0.2992188985, SPEC_DIGITS), "torque {t}");
        assert!(close(k, 0.04602580522, SPEC_DIGITS), "kinetic {k}");
        let eom = dynamics::eom_terms(&model, data);
        assert!(close(eom.torque(qd, qdd), t, 1e-12));
    }
}

fn mobility_figures(model: &Model, q: f64) -> (usize, usize, usize, usize, usize, i64, bool) {
    let data = Data::new(model);
    let r = kinematics::mobility(model, &data, q).unwrap();
    (
        r.bodies,
        r.joints,
        r.loops,
        r.rank,
        r.dof,
        r.gruebler_kutzbach,
        r.singular,
    )
}

#[test]
fn mobility_closed_hoop_every_n() {
    let q = 60f64.to_radians();
    for n in [3usize, 4, 6, 12, 24, 60] {
        let model = dh::build(&params(n)).unwrap();
        let (b, j, l, rank, dof, gk, singular) = mobility_figures(&model, q);
        assert_eq!((b, j, l), (18 * n, 27 * n, 9 * n + 1), "N = {n}");
        assert_eq!((rank, dof, singular), (27 * n - 1, 1, false), "N = {n}");
        assert_eq!(gk, 6 * (18 * n as i64 - 27 * n as i64 - 1) + 27 * n as i64);
        if n == 12 {
            assert_eq!((l, rank, gk), (109, 323, -330));
        }
    }
}

#[test]
fn mobility_sub_assemblies() {
    let p = DoubleHoopParams::default();
    for theta in [20f64, 60.0, 110.0] {
        let q = theta.to_radians();
        let one = dh::build_part(&p, Part::OneSector).unwrap();
        assert_eq!(mobility_figures(&one, q), (24, 32, 9, 31, 1, -22, false));
        let two = dh::build_part(&p, Part::TwoSectors).unwrap();
        assert_eq!(mobility_figures(&two, q), (42, 59, 18, 58, 1, -49, false));
    }
}

#[test]
fn singular_at_full_deployment() {
    let p = DoubleHoopParams::default();
    let model = dh::build(&p).unwrap();
    let data = Data::new(&model);
    for method in [RankMethod::Svd, RankMethod::SparseQr] {
        let r = kinematics::mobility_with(&model, &data, p.phi, method).unwrap();
        assert_eq!((r.rank, r.dof), (276, 48), "{method:?}");
        assert!(r.singular, "{method:?}");
        assert_eq!(r.regular_dof, 1);
        let text = r.to_string();
        assert!(text.contains("SINGULAR"), "{text}");
    }
}

/// The scalable rank (sparse QR on a short cycle basis) against the SVD reference.
#[test]
fn sparse_rank_agrees_with_svd() {
    for n in [3usize, 4, 6, 12] {
        let p = params(n);
        for part in [Part::Hoop, Part::OneSector, Part::TwoSectors] {
            let model = dh::build_part(&p, part).unwrap();
            for theta in [
                5f64.to_radians(),
                45f64.to_radians(),
                100f64.to_radians(),
                p.phi,
            ] {
                let a = kinematics::mobility_at_with(&model, theta, RankMethod::Svd).unwrap();
                let b = kinematics::mobility_at_with(&model, theta, RankMethod::SparseQr).unwrap();
                assert_eq!(a.rank, b.rank, "N = {n} {part:?} θ = {theta}");
                assert_eq!(b.method, RankMethod::SparseQr);
            }
        }
    }
    let sle = sle3::build(&sle3::TripleSleParams::default()).unwrap();
    for beta in [0.3, 1.0, std::f64::consts::FRAC_PI_2] {
        let a = kinematics::mobility_at_with(&sle, beta, RankMethod::Svd).unwrap();
        let b = kinematics::mobility_at_with(&sle, beta, RankMethod::SparseQr).unwrap();
        assert_eq!(a.rank, b.rank, "SLE β = {beta}");
    }
    let flat =
        kinematics::mobility_at_with(&sle, std::f64::consts::FRAC_PI_2, RankMethod::SparseQr)
            .unwrap();
    assert_eq!(flat.rank, 11);
}

fn assert_data_close(model: &Model, a: &Data, b: &Data, tol: f64, what: &str) {
    for k in 0..model.njoints() {
        let (ua, ub) = (a.rate_ratios[k], b.rate_ratios[k]);
        assert!(
            (ua - ub).abs() <= tol * (1.0 + ub.abs()),
            "{what}: u[{k}] {ua} {ub}"
        );
        let (wa, wb) = (a.accel_bias[k], b.accel_bias[k]);
        assert!(
            (wa - wb).abs() <= tol * (1.0 + wb.abs()),
            "{what}: w[{k}] {wa} {wb}"
        );
        assert!(
            twist_close(&a.screws[k], &b.screws[k], tol),
            "{what}: screw {k}"
        );
    }
    for k in 0..model.nbodies() {
        let name = &model.bodies[k].name;
        assert!(
            twist_close(&a.jacobians[k], &b.jacobians[k], tol),
            "{what}: J {name}: {:?} vs {:?}",
            a.jacobians[k],
            b.jacobians[k]
        );
        assert!(
            twist_close(&a.kappa[k], &b.kappa[k], tol),
            "{what}: kappa {name}: {:?} vs {:?}",
            a.kappa[k],
            b.kappa[k]
        );
        let (pa, pb) = (&a.placement.poses[k], &b.placement.poses[k]);
        assert!(
            (pa.translation.vector - pb.translation.vector).amax() <= tol,
            "{what}: pose {name}"
        );
        assert!(
            pa.rotation.angle_to(&pb.rotation) <= tol,
            "{what}: rot {name}"
        );
        let (ia, ib) = (&a.inertias[k], &b.inertias[k]);
        assert!((ia.inertia_c - ib.inertia_c).amax() <= tol * (1.0 + ib.inertia_c.amax()));
    }
}

#[test]
fn fast_path_equals_general_path() {
    for (n, part) in [
        (12, Part::Hoop),
        (3, Part::Hoop),
        (7, Part::Hoop),
        (12, Part::OneSector),
        (12, Part::TwoSectors),
    ] {
        let p = params(n);
        let model = dh::build_part(&p, part).unwrap();
        let fast = FastPath::new(&p, part).unwrap();
        let mut f = Data::new(&model);
        let mut g = Data::new(&model);
        for theta in [1.0f64, 19.81, 60.0, 110.0, 119.9] {
            let q = theta.to_radians();
            fast.update(&model, &mut f, q, 0.0).unwrap();
            kinematics::update(&model, &mut g, q).unwrap();
            assert_data_close(
                &model,
                &f,
                &g,
                PATHS_AGREE,
                &format!("N={n} {part:?} θ={theta}°"),
            );
            for data in [&f, &g] {
                assert!(
                    data.closure_residual <= CLOSURE,
                    "{}",
                    data.closure_residual
                );
            }
            let tf = dynamics::inverse_dynamics(&model, &f, 0.01, 0.002);
            let tg = dynamics::inverse_dynamics(&model, &g, 0.01, 0.002);
            assert!(
                (tf - tg).abs() <= PATHS_AGREE * (1e-3 + tg.abs()),
                "{tf} {tg}"
            );
        }
    }
}

/// The sparse general solver gives the dense pivoted QR's results (both are exact solutions of
/// the same consistent system), on the hoop and on the SLE.
#[test]
fn sparse_solver_equals_dense_solver() {
    let model = dh::build(&DoubleHoopParams::default()).unwrap();
    let mut d = Data::with_solver(&model, Solver::DenseQr);
    let mut s = Data::with_solver(&model, Solver::SparseQr);
    for q in [0.2, 1.0, 2.0] {
        kinematics::update(&model, &mut d, q).unwrap();
        kinematics::update(&model, &mut s, q).unwrap();
        assert_data_close(&model, &d, &s, PATHS_AGREE, "hoop dense/sparse");
    }
    let sle = sle3::build(&sle3::TripleSleParams::default()).unwrap();
    assert_eq!(Data::new(&sle).solver(), Solver::DenseQr);
    let mut d = Data::with_solver(&sle, Solver::DenseQr);
    let mut s = Data::with_solver(&sle, Solver::SparseQr);
    for q in [0.2, 0.8, 1.4] {
        kinematics::update(&sle, &mut d, q).unwrap();
        kinematics::update(&sle, &mut s, q).unwrap();
        assert_data_close(&sle, &d, &s, PATHS_AGREE, "sle dense/sparse");
    }
}

#[test]
fn symmetry_every_sector_rates_equal_sector_0() {
    let n = 12;
    let model = dh::build(&params(n)).unwrap();
    let mut data = Data::new(&model);
    for q in [0.3, 1.2, 2.0] {
        kinematics::update(&model, &mut data, q).unwrap();
        for s in 1..n {
            for k in 0..27 {
                let (u0, us) = (data.rate_ratios[k], data.rate_ratios[27 * s + k]);
                let (w0, ws) = (data.accel_bias[k], data.accel_bias[27 * s + k]);
                assert!(
                    (u0 - us).abs() <= PATHS_AGREE * (1.0 + u0.abs()),
                    "u s={s} k={k}"
                );
                assert!(
                    (w0 - ws).abs() <= PATHS_AGREE * (1.0 + w0.abs()),
                    "w s={s} k={k}"
                );
            }
        }
        // Every hinge turns at dθ/dt; the rod–node joints at ±dθ/dt / 2.
        for s in 0..n {
            for name in [format!("CH{s}"), format!("IH{s}"), format!("OH{s}")] {
                let j = model.joint_id(&name).unwrap();
                assert!((data.rate_ratios[j.index()] - 1.0).abs() < 1e-12, "{name}");
            }
        }
    }
}

#[test]
fn nodes_never_rotate() {
    let p = DoubleHoopParams::default();
    let model = dh::build(&p).unwrap();
    let fast = FastPath::new(&p, Part::Hoop).unwrap();
    let mut g = Data::new(&model);
    let mut f = Data::new(&model);
    let mut first = Vec::new();
    for (i, q) in [0.1, 0.9, 1.7, 2.09].into_iter().enumerate() {
        kinematics::update(&model, &mut g, q).unwrap();
        fast.update(&model, &mut f, q, 0.0).unwrap();
        for s in 0..p.sides {
            for slot in 0..4 {
                let b = dh::body_index(p.sides, Part::Hoop, s, slot);
                for data in [&g, &f] {
                    assert!(data.jacobians[b].angular().norm() < 1e-12);
                    assert!(data.kappa[b].angular().norm() < 1e-12);
                }
                if i == 0 {
                    first.push(g.placement.poses[b].rotation);
                } else {
                    let r0 = first[4 * s + slot];
                    assert!(g.placement.poses[b].rotation.angle_to(&r0) < 1e-15);
                }
            }
        }
    }
}

/// Central differences, h = 1e-6, tolerance 1e-6 (1 + |x|) (STYLE §7).
const FD_H: f64 = 1e-6;
const FD_TOL: f64 = 1e-6;

#[test]
fn finite_differences_every_body() {
    for part in [Part::Hoop, Part::TwoSectors] {
        let p = params(6);
        let model = dh::build_part(&p, part).unwrap();
        let mut data = Data::new(&model);
        let mut lo = Data::new(&model);
        let mut hi = Data::new(&model);
        for q in [0.2, 1.0, 1.9] {
            kinematics::update(&model, &mut data, q).unwrap();
            kinematics::update(&model, &mut lo, q - FD_H).unwrap();
            kinematics::update(&model, &mut hi, q + FD_H).unwrap();
            for k in 0..model.nbodies() {
                let b = BodyId(k as u32);
                let name = &model.bodies[k].name;
                // Positions (closed form) vs screw velocities.
                let (pl, ph) = (&lo.placement.poses[k], &hi.placement.poses[k]);
                let v_fd = (ph.translation.vector - pl.translation.vector) / (2.0 * FD_H);
                let v = kinematics::com_velocity(&data, b, 1.0);
                assert!(
                    (v - v_fd).amax() <= FD_TOL * (1.0 + v.amax()),
                    "{name} q={q}: v {v:?} fd {v_fd:?}"
                );
                let dr = ph.rotation * pl.rotation.inverse();
                let w_fd = dr.scaled_axis() / (2.0 * FD_H);
                let w = data.jacobians[k].angular();
                assert!((w - w_fd).amax() <= FD_TOL * (1.0 + w.amax()), "{name}: ω");
                // Velocities vs screw accelerations (θ̇ = 1, θ̈ = 0: a = d²c/dθ², α = dω/dθ).
                let a_fd = (kinematics::com_velocity(&hi, b, 1.0)
                    - kinematics::com_velocity(&lo, b, 1.0))
                    / (2.0 * FD_H);
                let a = kinematics::com_acceleration(&data, b, 1.0, 0.0);
                assert!(
                    (a - a_fd).amax() <= FD_TOL * (1.0 + a.amax()),
                    "{name} q={q}: a {a:?} fd {a_fd:?}"
                );
                let al_fd = (hi.jacobians[k].angular() - lo.jacobians[k].angular()) / (2.0 * FD_H);
                let al = kinematics::body_twist_derivative(&data, b, 1.0, 0.0).angular();
                assert!(
                    (al - al_fd).amax() <= FD_TOL * (1.0 + al.amax()),
                    "{name}: α"
                );
                // The twist derivative itself: κ = dJ/dθ.
                let k_fd = (hi.jacobians[k] - lo.jacobians[k]) * (0.5 / FD_H);
                assert!(twist_close(&data.kappa[k], &k_fd, FD_TOL), "{name}: κ");
            }
        }
    }
}

/// Each joint's axis and point are fixed in both its parent's and its child's body frame.
#[test]
fn joint_consistency() {
    for (n, part) in [(12, Part::Hoop), (5, Part::TwoSectors)] {
        let model = dh::build_part(&params(n), part).unwrap();
        let mut a = Data::new(&model);
        let mut b = Data::new(&model);
        kinematics::update(&model, &mut a, 0.4).unwrap();
        for q in [0.05, 1.3, 2.0] {
            kinematics::update(&model, &mut b, q).unwrap();
            for (k, j) in model.joints.iter().enumerate() {
                for body in [j.parent.index(), j.child.index()] {
                    let local = |d: &Data| {
                        let pose = d.placement.poses[body];
                        let jp = d.placement.joints[k];
                        (
                            pose.inverse_transform_point(&jp.point),
                            pose.inverse_transform_vector(&jp.axis),
                        )
                    };
                    let ((pa, xa), (pb, xb)) = (local(&a), local(&b));
                    assert!(
                        (pa - pb).amax() < 1e-12 && (xa - xb).amax() < 1e-12,
                        "joint {} in body {}",
                        j.name,
                        model.bodies[body].name
                    );
                }
            }
        }
    }
}

#[test]
fn power_balance_with_gravity() {
    let p = DoubleHoopParams {
        g: Vector3::new(0.0, -3.0, -9.81),
        ..DoubleHoopParams::default()
    };
    let model = dh::build(&p).unwrap();
    let fast = FastPath::new(&p, Part::Hoop).unwrap();
    let mut data = Data::new(&model);
    let energy = |data: &mut Data, t: f64| {
        let (q, qd, _) = dh::default_scenario(t);
        fast.update(&model, data, q, qd).unwrap();
        dynamics::kinetic_energy(&model, data, qd) + dynamics::potential_energy(&model, data)
    };
    // Central difference in time, step 1e-3 s: truncation (h²/6) d³E/dt³ and rounding ε E/h are
    // both far below 1e-8 of the largest power here (4e-10 is seen).
    let h = 1e-3;
    let mut general = Data::new(&model);
    let mut rows = Vec::new();
    for k in 1..40 {
        let t = 3.0 * k as f64;
        let rate = (energy(&mut data, t + h) - energy(&mut data, t - h)) / (2.0 * h);
        let (q, qd, qdd) = dh::default_scenario(t);
        fast.update(&model, &mut data, q, qd).unwrap();
        let power = dynamics::inverse_dynamics(&model, &data, qd, qdd) * qd;
        rows.push((t, power, rate));
        if k % 10 == 0 {
            kinematics::update(&model, &mut general, q).unwrap();
            let pg = dynamics::inverse_dynamics(&model, &general, qd, qdd) * qd;
            assert!((pg - power).abs() <= PATHS_AGREE * (1.0 + power.abs()));
        }
    }
    let scale = rows.iter().map(|r| r.1.abs()).fold(0.0, f64::max);
    assert!(scale > 1e-3, "gravity must matter: {scale}");
    let worst = rows.iter().map(|r| (r.1 - r.2).abs()).fold(0.0, f64::max) / scale;
    eprintln!("power balance: worst relative error {worst:e}, power scale {scale} W");
    assert!(
        worst <= 1e-8,
        "power balance: worst relative error {worst:e} ({rows:?})"
    );
}

#[test]
fn motion_inputs_checked() {
    let p = DoubleHoopParams::default();
    let model = dh::build(&p).unwrap();
    let fast = FastPath::new(&p, Part::Hoop).unwrap();
    let mut data = Data::new(&model);
    for bad in [0.0, -0.1, p.phi + 1e-9, 3.0, f64::NAN] {
        let e = fast.update(&model, &mut data, bad, 0.0).unwrap_err();
        assert!(matches!(e, MotionError::Kinematics(_)), "{e}");
        let msg = e.to_string();
        assert!(msg.contains("θ") && msg.contains("outside"), "{msg}");
        assert!(dh::fast::general_update(&model, &mut data, bad, 0.0).is_err());
        assert!(kinematics::update(&model, &mut data, bad).is_err());
    }
    let e = fast.update(&model, &mut data, 1.0, f64::NAN).unwrap_err();
    assert!(matches!(e, MotionError::BadSpeed { .. }), "{e}");
    // A fast path for another design refuses this model.
    let other = FastPath::new(&DoubleHoopParams { big_l: 2.0, ..p }, Part::Hoop).unwrap();
    let e = other.update(&model, &mut data, 1.0, 0.0).unwrap_err();
    assert!(matches!(e, MotionError::Mismatch { .. }), "{e}");
    let e = fast.update(&model, &mut data, p.phi, 0.1).unwrap_err();
    assert!(
        matches!(e, MotionError::SpeedAtFullDeployment { .. }),
        "{e}"
    );
    assert!(e.to_string().contains("only zero speed"), "{e}");
    assert!(dh::fast::general_update(&model, &mut data, p.phi, 0.1).is_err());
    // At rest at θ = φ: locked, nothing moves and the structure carries the load.
    for path in 0..2 {
        if path == 0 {
            fast.update(&model, &mut data, p.phi, 0.0).unwrap();
        } else {
            dh::fast::general_update(&model, &mut data, p.phi, 0.0).unwrap();
        }
        assert_eq!(dynamics::kinetic_energy(&model, &data, 0.0), 0.0);
        assert_eq!(dynamics::inverse_dynamics(&model, &data, 0.0, 0.0), 0.0);
        let chord = model.body_id("ITC1_0").unwrap();
        let rot = data.placement.poses[chord.index()].rotation;
        // A straight chord: its rods are horizontal.
        let axis = rot * Vector3::z();
        assert!(axis.z.abs() < 1e-7, "{axis:?}");
    }
    // The general solve reports the singularity itself.
    let e = kinematics::update(&model, &mut data, p.phi).unwrap_err();
    assert!(e.to_string().contains("singular"), "{e}");
    // Finite just below φ, with rates growing like 1/sqrt(φ − θ).
    let mut prev = 0.0;
    for d in [1e-4, 1e-6, 1e-8] {
        fast.update(&model, &mut data, p.phi - d, 0.0).unwrap();
        let eom = dynamics::eom_terms(&model, &data);
        assert!(eom.m.is_finite() && eom.m > prev, "m = {}", eom.m);
        prev = eom.m;
        let j = model.joint_id("ITCm0").unwrap();
        let u = data.rate_ratios[j.index()];
        assert!(u.is_finite() && u.abs() * d.sqrt() > 0.1, "u = {u}");
    }
}

#[test]
fn invalid_designs_rejected() {
    let base = DoubleHoopParams::default();
    let cases: [(DoubleHoopParams, &str); 8] = [
        (DoubleHoopParams { sides: 2, ..base }, "N"),
        (DoubleHoopParams { phi: 0.0, ..base }, "phi"),
        (
            DoubleHoopParams {
                phi: std::f64::consts::PI,
                ..base
            },
            "phi",
        ),
        (DoubleHoopParams { big_l: 0.0, ..base }, "L"),
        (
            DoubleHoopParams {
                node_n: -0.1,
                ..base
            },
            "n",
        ),
        (
            DoubleHoopParams {
                lambda: 0.0,
                ..base
            },
            "lambda",
        ),
        (
            DoubleHoopParams {
                m_outer_node: -1.0,
                ..base
            },
            "m_outer_node",
        ),
        (
            DoubleHoopParams {
                g: Vector3::new(0.0, f64::NAN, 0.0),
                ..base
            },
            "g[2]",
        ),
    ];
    for (p, name) in cases {
        match dh::build(&p) {
            Err(BuildError::Parameter { name: got, .. }) => assert_eq!(got, name),
            other => panic!("{name}: expected a parameter error, got {other:?}"),
        }
        assert!(FastPath::new(&p, Part::Hoop).is_err());
    }
    let msg = dh::build(&DoubleHoopParams { sides: 2, ..base })
        .unwrap_err()
        .to_string();
    assert!(msg.contains("N = 2"), "{msg}");
}

#[test]
fn design_relations_and_names() {
    let p = DoubleHoopParams::default();
    let model = dh::build(&p).unwrap();
    let mut data = Data::new(&model);
    let q = 1.0;
    kinematics::update(&model, &mut data, q).unwrap();
    let rho =
        (1.0 - (std::f64::consts::PI / 12.0).sin()) / (1.0 + (std::f64::consts::PI / 12.0).sin());
    let mass = |name: &str| model.bodies[model.body_id(name).unwrap().index()].mass;
    // Rod masses λ · length: 2l, 2L, h, k, l + L (paper 2, Eqs. 8–10).
    let s = (p.phi / 2.0).sin();
    assert!(close(mass("ISa3"), 0.3 * 2.0 * rho, 1e-15));
    assert!(close(mass("OSb3"), 0.3 * 2.0, 1e-15));
    assert!(close(mass("ITC1_3"), 0.3 * rho * s, 1e-15));
    assert!(close(mass("OBC2_3"), 0.3 * s, 1e-15));
    assert!(close(mass("CSa3"), 0.3 * (1.0 + rho), 1e-15));
    assert_eq!(mass("IT3"), 0.10);
    assert_eq!(mass("OB3"), 0.15);
    // Paper 2's selected components exist.
    for (_, ours) in dh::SELECTED_COMPONENTS {
        assert!(model.body_id(ours).is_some(), "{ours}");
    }
    // W's origin is OB0's centre; the hoop's outer radius is (L sin(θ/2) + n)/sin(π/N).
    let ob0 = data.placement.poses[3].translation.vector;
    assert!(ob0.norm() < 1e-15);
    let ob6 = data.placement.poses[model.body_id("OB6").unwrap().index()]
        .translation
        .vector;
    let r_out = ((q / 2.0).sin() + 0.05) / (std::f64::consts::PI / 12.0).sin();
    assert!(close(ob6.norm(), 2.0 * r_out, 1e-14));
    // Joint names.
    for name in [
        "CH0",
        "ISa11|IT0",
        "OTC2_5|OSa5",
        "IBCm7",
        "CSb0|OB0",
        "OSa0|OB0",
        "OH0",
    ] {
        assert!(model.joint_id(name).is_some(), "{name}");
    }
    assert_eq!(model.joints[model.drive.index()].name, "CH0");
    assert_eq!(model.bodies[model.fixed.index()].name, "OB0");
}

#[test]
fn default_scenario() {
    let (q0, v0, a0) = dh::default_scenario(0.0);
    assert!(close(q0, 10f64.to_radians(), 1e-15) && v0 == 0.0 && a0 == 0.0);
    let (q1, v1, _) = dh::default_scenario(dh::DEFAULT_STOP_TIME);
    assert!(close(q1, 118f64.to_radians(), 1e-15) && v1 == 0.0);
    for t in [1.0, 30.0, 77.0, 119.0] {
        let h = 1e-4;
        let (q, v, a) = dh::default_scenario(t);
        let (qm, vm, _) = dh::default_scenario(t - h);
        let (qp, vp, _) = dh::default_scenario(t + h);
        assert!(
            (v - (qp - qm) / (2.0 * h)).abs() < 1e-9 && (a - (vp - vm) / (2.0 * h)).abs() < 1e-9
        );
        assert!(q > 0.0);
    }
}

/// `body_motion` is the four per-body functions in one pass.
#[test]
fn body_motion_equals_the_separate_functions() {
    let p = DoubleHoopParams::default();
    let model = dh::build(&p).unwrap();
    let mut data = Data::new(&model);
    kinematics::update(&model, &mut data, 0.7).unwrap();
    let (qd, qdd) = (0.3, -0.2);
    for k in 0..model.nbodies() {
        let b = BodyId(k as u32);
        let m = kinematics::body_motion(&data, b, qd, qdd);
        assert_eq!(m.twist, kinematics::body_twist(&data, b, qd));
        assert_eq!(
            m.twist_derivative,
            kinematics::body_twist_derivative(&data, b, qd, qdd)
        );
        assert_eq!(m.com_velocity, kinematics::com_velocity(&data, b, qd));
        assert_eq!(
            m.com_acceleration,
            kinematics::com_acceleration(&data, b, qd, qdd)
        );
    }
}
