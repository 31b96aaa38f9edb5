//! Issue 10 item 3, the engine's half: the built-in mechanisms written as assemblies
//! (`Assembly::from_model`) and placed by loop closure (`assembly::build`) give SPEC's check
//! values, ranks and DOF, and agree with the closed-form paths along both default scenarios.

use nalgebra::UnitQuaternion;
use screwfmu::dynamics::forward::{
    self, Coordinate, DriveInputs, DriveModel, EndStops, ForwardConfig, ForwardError, ForwardState,
    StopMode,
};
use screwfmu::dynamics::integrate::Tolerances;
use screwfmu::dynamics::{self, base};
use screwfmu::kinematics::{self, GeneralPath, KinematicsError, Solver};
use screwfmu::mechanisms::assembly::{self, Assembly};
use screwfmu::mechanisms::double_hoop::{self as dh, DoubleHoopParams, Part};
use screwfmu::mechanisms::file;
use screwfmu::mechanisms::sle3;
use screwfmu::model::{Data, Model};
use screwfmu::screw::Twist;

/// SPEC gives 10 significant digits; 1e-9 relative is what they support.
const SPEC_DIGITS: f64 = 1e-9;
/// The closed form and loop closure place the mechanism by different arithmetic (both to
/// rounding, the closure to a residual of 1e-12 m and rad); the issue asks for 1e-9 relative.
const PATHS_AGREE: f64 = 1e-9;

/// A built-in model and the same mechanism built from its assembly at `q0`.
struct Pair {
    closed: Model,
    general: Model,
    /// Each body's orientation in the described configuration (the assembly's body frames have
    /// the world's axes there).
    reference: Vec<UnitQuaternion<f64>>,
}

fn pair(closed: Model, q0: f64, min: f64, max: f64) -> Pair {
    let mut d = Data::new(&closed);
    kinematics::update(&closed, &mut d, q0).unwrap();
    let a = Assembly::from_model(&closed, &d, min, max);
    let general = assembly::build(&a).unwrap();
    let reference = d.placement.poses.iter().map(|p| p.rotation).collect();
    Pair {
        closed,
        general,
        reference,
    }
}

fn sle_pair() -> Pair {
    let m = sle3::build(&sle3::TripleSleParams::default()).unwrap();
    pair(m, 0.1, 0.0, std::f64::consts::FRAC_PI_2)
}

fn hoop_pair(part: Part) -> Pair {
    let p = DoubleHoopParams::default();
    let m = dh::build_part(&p, part).unwrap();
    pair(m, 10f64.to_radians(), 0.0, p.phi)
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-300)
}

/// `a` is `b` to `tol` relative to `scale` (the size of the quantity it belongs to).
fn near(a: f64, b: f64, tol: f64, scale: f64) -> bool {
    (a - b).abs() <= tol * scale.max(b.abs())
}

fn twist_near(a: &Twist, b: &Twist, tol: f64, scale: f64) -> bool {
    (a.as_vector() - b.as_vector()).amax() <= tol * scale.max(b.as_vector().amax())
}

/// Every quantity of the two workspaces at the same state: placement, joint twists, rate
/// ratios, acceleration terms, Jacobians, κ, inertias, equation-of-motion terms, torque,
/// energies and the coupling sums of SPEC §4.
fn assert_agree(p: &Pair, cd: &Data, gd: &Data, qd: f64, qdd: f64, what: &str) {
    let (c, g) = (&p.closed, &p.general);
    let tol = PATHS_AGREE;
    let amax = |v: &[f64]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    // w = du/dq is compared at the scale of the larger of the rates and itself (the triple-SLE's
    // w are all zero, its rates ±1 and ±2).
    let su = amax(&cd.rate_ratios);
    let sw = amax(&cd.accel_bias).max(su);
    for k in 0..c.njoints() {
        let name = &c.joints[k].name;
        assert!(
            near(gd.rate_ratios[k], cd.rate_ratios[k], tol, su),
            "{what}: u {name}: {} vs {}",
            gd.rate_ratios[k],
            cd.rate_ratios[k]
        );
        assert!(
            near(gd.accel_bias[k], cd.accel_bias[k], tol, sw),
            "{what}: w {name}: {} vs {}",
            gd.accel_bias[k],
            cd.accel_bias[k]
        );
        assert!(
            twist_near(&gd.screws[k], &cd.screws[k], tol, 1.0),
            "{what}: screw {name}"
        );
    }
    let scale_j = cd
        .jacobians
        .iter()
        .map(|t| t.as_vector().amax())
        .fold(0.0, f64::max);
    let scale_k = cd
        .kappa
        .iter()
        .map(|t| t.as_vector().amax())
        .fold(0.0, f64::max);
    for k in 0..c.nbodies() {
        let name = &c.bodies[k].name;
        assert!(
            twist_near(&gd.jacobians[k], &cd.jacobians[k], tol, scale_j),
            "{what}: J {name}: {:?} vs {:?}",
            gd.jacobians[k],
            cd.jacobians[k]
        );
        assert!(
            twist_near(&gd.kappa[k], &cd.kappa[k], tol, scale_k),
            "{what}: κ {name}: {:?} vs {:?}",
            gd.kappa[k],
            cd.kappa[k]
        );
        let (pg, pc) = (&gd.placement.poses[k], &cd.placement.poses[k]);
        assert!(
            (pg.translation.vector - pc.translation.vector).amax() <= tol * c.length_scale,
            "{what}: com {name}"
        );
        let expected = pc.rotation * p.reference[k].inverse();
        assert!(
            pg.rotation.angle_to(&expected) <= tol,
            "{what}: orientation {name}"
        );
        let (ig, ic) = (&gd.inertias[k].inertia_c, &cd.inertias[k].inertia_c);
        assert!(
            (ig - ic).amax() <= tol * (1e-300f64).max(ic.amax()).max(1e-12),
            "{what}: inertia {name}"
        );
    }
    let (ec, eg) = (dynamics::eom_terms(c, cd), dynamics::eom_terms(g, gd));
    let torque_scale = ec.m * qdd.abs() + ec.c.abs() * qd * qd + ec.g.abs();
    assert!(near(eg.m, ec.m, tol, 0.0), "{what}: m {} vs {}", eg.m, ec.m);
    assert!(
        near(eg.c, ec.c, tol, ec.m),
        "{what}: c {} vs {}",
        eg.c,
        ec.c
    );
    assert!(
        near(eg.g, ec.g, tol, torque_scale),
        "{what}: g {} vs {}",
        eg.g,
        ec.g
    );
    let (tc, tg) = (
        dynamics::inverse_dynamics(c, cd, qd, qdd),
        dynamics::inverse_dynamics(g, gd, qd, qdd),
    );
    assert!(
        near(tg, tc, tol, torque_scale),
        "{what}: torque {tg} vs {tc}"
    );
    let (kc, kg) = (
        dynamics::kinetic_energy(c, cd, qd),
        dynamics::kinetic_energy(g, gd, qd),
    );
    assert!(near(kg, kc, tol, 0.0), "{what}: kinetic {kg} vs {kc}");
    let (vc, vg) = (
        dynamics::potential_energy(c, cd),
        dynamics::potential_energy(g, gd),
    );
    let v_scale: f64 =
        cd.inertias.iter().map(|i| i.mass).sum::<f64>() * c.gravity.norm() * c.length_scale;
    assert!(near(vg, vc, tol, v_scale), "{what}: potential {vg} vs {vc}");
    let motion = base::BaseMotion::default();
    let (sc, sg) = (
        base::coupling_sums(c, cd, qd, qdd, &motion),
        base::coupling_sums(g, gd, qd, qdd, &motion),
    );
    let (wc, wg) = (sc.base_wrench(), sg.base_wrench());
    let ws = wc.as_vector().amax();
    assert!(
        (wg.as_vector() - wc.as_vector()).amax() <= tol * ws.max(1e-12),
        "{what}: base wrench {wg:?} vs {wc:?}"
    );
    let (mc, mg) = (sc.mass_properties(), sg.mass_properties());
    assert!(near(mg.mass, mc.mass, 1e-15, 0.0), "{what}: mass");
    assert!(
        (mg.com - mc.com).amax() <= tol * c.length_scale,
        "{what}: com"
    );
    assert!(
        (mg.inertia - mc.inertia).amax() <= tol * mc.inertia.amax(),
        "{what}: inertia about B"
    );
}

#[test]
fn sle3_from_its_assembly_gives_the_check_values() {
    let p = sle_pair();
    assert!(p.general.loop_closure().is_some());
    let mut data = Data::new(&p.general);
    assert_eq!(data.solver(), Solver::DenseQr);
    let (q, qd, qdd) = sle3::default_scenario(1.0);
    kinematics::update(&p.general, &mut data, q).unwrap();
    assert!(data.position_residual <= kinematics::closure::CLOSURE_TOLERANCE);
    let t = dynamics::inverse_dynamics(&p.general, &data, qd, qdd);
    let k = dynamics::kinetic_energy(&p.general, &data, qd);
    assert!(close(q, 0.5596976941, SPEC_DIGITS), "beta {q}");
    assert!(close(t, -22.90293045, SPEC_DIGITS), "torque {t}");
    assert!(close(k, 8.225255781, SPEC_DIGITS), "kinetic {k}");
    let eom = dynamics::eom_terms(&p.general, &data);
    assert!(close(eom.torque(qd, qdd), t, 1e-12));
}

#[test]
fn hoop_from_its_assembly_gives_the_check_values() {
    let p = hoop_pair(Part::Hoop);
    let mut data = Data::new(&p.general);
    assert_eq!(data.solver(), Solver::SparseQr);
    let (q, qd, qdd) = dh::default_scenario(30.0);
    kinematics::update(&p.general, &mut data, q).unwrap();
    assert!(data.position_residual <= kinematics::closure::CLOSURE_TOLERANCE);
    let t = dynamics::inverse_dynamics(&p.general, &data, qd, qdd);
    let k = dynamics::kinetic_energy(&p.general, &data, qd);
    assert!(close(q.to_degrees(), 19.81126615, SPEC_DIGITS), "theta {q}");
    assert!(close(t, 0.2992188985, SPEC_DIGITS), "torque {t}");
    assert!(close(k, 0.04602580522, SPEC_DIGITS), "kinetic {k}");
}

/// SPEC §5: the built-ins written by `describe` (the committed example files, which the
/// mechanism-file tests keep equal to what `describe` writes now), read and run from the files.
#[test]
fn the_check_values_from_the_example_files() {
    let load = |name: &str| {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("examples/mechanisms")
            .join(name);
        let text = std::fs::read_to_string(&path).unwrap();
        let f = file::parse(&text, name).unwrap_or_else(|e| panic!("{e}"));
        f.build_for_motion().unwrap_or_else(|e| panic!("{e}"))
    };
    let sle = load("sle3.toml");
    let mut d = Data::new(&sle);
    let (q, qd, qdd) = sle3::default_scenario(1.0);
    kinematics::update(&sle, &mut d, q).unwrap();
    let t = dynamics::inverse_dynamics(&sle, &d, qd, qdd);
    let k = dynamics::kinetic_energy(&sle, &d, qd);
    assert!(close(t, -22.90293045, SPEC_DIGITS), "torque {t}");
    assert!(close(k, 8.225255781, SPEC_DIGITS), "kinetic {k}");
    assert_eq!(figures(&sle, q), (12, 15, 4, 14, 1, -9));
    let hoop = load("hoop12.toml");
    let mut d = Data::new(&hoop);
    let (q, qd, qdd) = dh::default_scenario(30.0);
    kinematics::update(&hoop, &mut d, q).unwrap();
    let t = dynamics::inverse_dynamics(&hoop, &d, qd, qdd);
    let k = dynamics::kinetic_energy(&hoop, &d, qd);
    assert!(close(t, 0.2992188985, SPEC_DIGITS), "torque {t}");
    assert!(close(k, 0.04602580522, SPEC_DIGITS), "kinetic {k}");
    assert_eq!(figures(&hoop, q), (216, 324, 109, 323, 1, -330));
}

/// (bodies, joints, loops, rank, DOF, Grübler–Kutzbach) of the assembly's model at `q`.
fn figures(m: &Model, q: f64) -> (usize, usize, usize, usize, usize, i64) {
    let d = Data::new(m);
    let r = kinematics::mobility(m, &d, q).unwrap();
    assert!(!r.singular, "{} at {q}", m.name);
    (
        r.bodies,
        r.joints,
        r.loops,
        r.rank,
        r.dof,
        r.gruebler_kutzbach,
    )
}

#[test]
fn the_assemblies_have_the_ranks_and_dof_of_spec() {
    let sle = sle_pair();
    for q in [0.1, 0.5596976941, 1.0, 1.4] {
        assert_eq!(
            figures(&sle.general, q),
            (12, 15, 4, 14, 1, -9),
            "SLE at {q}"
        );
    }
    let hoop = hoop_pair(Part::Hoop);
    let (q30, _, _) = dh::default_scenario(30.0);
    for q in [10f64.to_radians(), q30] {
        assert_eq!(
            figures(&hoop.general, q),
            (216, 324, 109, 323, 1, -330),
            "hoop at {q}"
        );
    }
    // Paper 2's strips (SPEC §2: 9 loops where the paper writes 8).
    let one = hoop_pair(Part::OneSector);
    let two = hoop_pair(Part::TwoSectors);
    for q in [10f64.to_radians(), 1.2] {
        let (b, j, l, rank, dof, _) = figures(&one.general, q);
        assert_eq!(
            (b, j, l, rank, dof),
            (24, 32, 9, 31, 1),
            "one sector at {q}"
        );
        let (b, j, l, rank, dof, _) = figures(&two.general, q);
        assert_eq!(
            (b, j, l, rank, dof),
            (42, 59, 18, 58, 1),
            "two sectors at {q}"
        );
    }
}

#[test]
fn sle3_assembly_agrees_with_the_closed_form_along_the_default_scenario() {
    let p = sle_pair();
    let mut cd = Data::new(&p.closed);
    let mut gd = Data::new(&p.general);
    let points = 200;
    for k in 1..points {
        let t = sle3::DEFAULT_STOP_TIME * k as f64 / points as f64;
        let (q, qd, qdd) = sle3::default_scenario(t);
        kinematics::update(&p.closed, &mut cd, q).unwrap();
        kinematics::update(&p.general, &mut gd, q).unwrap();
        assert!(gd.position_residual <= kinematics::closure::CLOSURE_TOLERANCE);
        assert_agree(&p, &cd, &gd, qd, qdd, &format!("SLE t = {t}"));
    }
}

#[test]
fn hoop_assembly_agrees_with_the_closed_form_along_the_default_scenario() {
    let p = hoop_pair(Part::Hoop);
    let mut cd = Data::new(&p.closed);
    let mut gd = Data::new(&p.general);
    let points = 40;
    for k in 1..points {
        let t = dh::DEFAULT_STOP_TIME * k as f64 / points as f64;
        let (q, qd, qdd) = dh::default_scenario(t);
        kinematics::update(&p.closed, &mut cd, q).unwrap();
        kinematics::update(&p.general, &mut gd, q).unwrap();
        assert!(gd.position_residual <= kinematics::closure::CLOSURE_TOLERANCE);
        assert_agree(&p, &cd, &gd, qd, qdd, &format!("hoop t = {t}"));
    }
}

#[test]
fn strip_assemblies_agree_with_the_closed_form() {
    for part in [Part::OneSector, Part::TwoSectors] {
        let p = hoop_pair(part);
        let mut cd = Data::new(&p.closed);
        let mut gd = Data::new(&p.general);
        for q in [0.05, 0.4, 1.0, 1.7, 2.0] {
            kinematics::update(&p.closed, &mut cd, q).unwrap();
            kinematics::update(&p.general, &mut gd, q).unwrap();
            assert_agree(&p, &cd, &gd, 0.3, -0.2, &format!("{part:?} at {q}"));
        }
    }
}

/// Forward dynamics runs on the assembly unchanged and follows the closed form's trajectory.
#[test]
fn sle3_assembly_forward_dynamics_follows_the_closed_form() {
    let p = sle_pair();
    let cfg = ForwardConfig {
        drive: DriveModel::default(),
        stops: EndStops {
            folded: 0.05,
            deployed: 1.5,
            mode: StopMode::Latch,
        },
        tol: Tolerances::default(),
        max_steps: 1_000_000,
        coordinate: Coordinate::Angle,
    };
    let inputs = DriveInputs::torque(2.0);
    let run = |m: &Model| {
        let mut d = Data::new(m);
        let mut s =
            ForwardState::new(m, &mut d, &GeneralPath, &cfg, 0.0, 0.3, 0.0, inputs).unwrap();
        let mut out = Vec::new();
        for k in 1..=20 {
            forward::advance(
                m,
                &mut d,
                &GeneralPath,
                &cfg,
                &mut s,
                &inputs,
                0.05 * k as f64,
            )
            .unwrap();
            let c = s.current();
            out.push((c.q, c.qd));
        }
        out
    };
    let (a, b) = (run(&p.closed), run(&p.general));
    for ((qa, va), (qb, vb)) in a.iter().zip(&b) {
        // The integrator's tolerance is 1e-10; both runs see the same equation of motion to
        // 1e-9 relative, which moves the adaptive steps by rounding only.
        assert!(
            (qa - qb).abs() <= 1e-9 && (va - vb).abs() <= 1e-9,
            "{qa} {qb} {va} {vb}"
        );
    }
    assert!(a.last().unwrap().0 > 0.35, "the torque must move the unit");
}

/// Issue 10 / forward dynamics: a file mechanism driven freely past the end of its range (the
/// triple-SLE from its assembly, its deployment stop beyond the flat singular position β = π/2)
/// fails with the kinematic cause (where, which drive angle, what the kinematics said), not a
/// bare "step size below the minimum".
#[test]
fn driven_into_its_singular_end_the_motion_reports_the_kinematic_cause() {
    let p = sle_pair();
    let cfg = ForwardConfig {
        drive: DriveModel::default(),
        stops: EndStops {
            folded: 0.05,
            deployed: 1.7,
            mode: StopMode::Latch,
        },
        tol: Tolerances::default(),
        max_steps: 1_000_000,
        coordinate: Coordinate::Angle,
    };
    let inputs = DriveInputs::torque(20.0);
    let m = &p.general;
    let mut d = Data::new(m);
    let mut s = ForwardState::new(m, &mut d, &GeneralPath, &cfg, 0.0, 0.3, 0.0, inputs).unwrap();
    let err = (1..=400)
        .find_map(|k| {
            forward::advance(
                m,
                &mut d,
                &GeneralPath,
                &cfg,
                &mut s,
                &inputs,
                0.05 * k as f64,
            )
            .err()
        })
        .expect("the drive reaches the flat position β = π/2 under 20 N·m within 20 s");
    let before = s.current().q;
    let ForwardError::KinematicsFailed { t, source, .. } = &err else {
        panic!("expected the kinematic cause, got {err:?}");
    };
    // The loop closure's own report: the drive angle (at π/2 to the step's rounding), the loop,
    // the residual.
    assert!(matches!(source, KinematicsError::Closure(_)), "{err:?}");
    let msg = err.to_string();
    for part in [
        format!("t = {t} s"),
        "q = 1.5707".to_string(),
        "loop of cut joint".to_string(),
        "residual".to_string(),
    ] {
        assert!(msg.contains(&part), "{part:?} not in {msg}");
    }
    // The state stays at the last communication point reached, before π/2.
    assert!(
        before < std::f64::consts::FRAC_PI_2 && before > 1.4,
        "{before}"
    );
}
