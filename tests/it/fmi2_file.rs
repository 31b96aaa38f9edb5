//! FMUs from mechanism files (SPEC §5, issue 10 item 4) through the C ABI of the rlib, which
//! reads the mechanism from the resource location at `fmi2Instantiate` as a packaged binary
//! does: the built-ins written by `describe` reproduce SPEC's check values and the built-in FMUs
//! output for output, in both drive modes; FMU states restore bit for bit; the GUID covers the
//! file's content, and a bad resource is refused with a clear message.

use crate::fmi2_support::*;
use screwfmu::fmi2::description;
use screwfmu::fmi2::exports::*;
use screwfmu::fmi2::ffi::*;
use screwfmu::fmi2::unit::{MECHANISM_FILE, Served};
use screwfmu::mechanisms::file;
use screwfmu::sim::{Mechanism, MechanismKind};
use screwfmu::variables::{Causality, VarType, VariableTable};
use std::ffi::CString;
use std::path::{Path, PathBuf};

fn example(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/mechanisms")
        .join(name)
}

/// The mechanism of an example file as the binary makes it from its resources.
fn file_mechanism(bytes: &[u8]) -> Mechanism {
    Mechanism::from_file_bytes(bytes, "resources/mechanism.toml").unwrap()
}

/// A resource directory holding `bytes` as its mechanism file; returns its `file:` URI.
fn resources(tag: &str, bytes: &[u8]) -> (PathBuf, String) {
    let dir = std::env::temp_dir().join(format!("screwfmu-file-fmu-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join(MECHANISM_FILE), bytes).unwrap();
    let uri = format!("file://{}", dir.display());
    (dir, uri)
}

/// An instance of a file FMU through the rlib with a capturing logger.
struct FileFmu {
    c: fmi2Component,
    t: VariableTable,
    log: Box<Captured>,
    _cb: Box<fmi2CallbackFunctions>,
}

impl FileFmu {
    fn new(table: VariableTable, guid: &str, uri: &str) -> Result<Self, String> {
        let log: Box<Captured> = Box::default();
        let cb = Box::new(callbacks(&log));
        let name = CString::new("file").unwrap();
        let g = CString::new(guid).unwrap();
        let r = CString::new(uri).unwrap();
        // SAFETY: valid strings and callbacks for the duration of the call.
        let c = unsafe {
            fmi2_instantiate(
                name.as_ptr(),
                fmi2CoSimulation,
                g.as_ptr(),
                r.as_ptr(),
                &*cb,
                fmi2False,
                fmi2True,
            )
        };
        if c.is_null() {
            let msgs: Vec<String> = log.lock().unwrap().iter().map(|l| l.2.clone()).collect();
            return Err(msgs.join(" | "));
        }
        Ok(Self {
            c,
            t: table,
            log,
            _cb: cb,
        })
    }

    fn vr(&self, name: &str) -> u32 {
        self.t.by_name(name).unwrap_or_else(|| panic!("{name}")).vr
    }

    fn set(&self, name: &str, x: f64) {
        let v = self.vr(name);
        // SAFETY: live instance, one-element arrays.
        let s = unsafe { fmi2_set_real(self.c, &v, 1, &x) };
        assert_eq!(s, fmi2OK, "{name}");
    }

    fn get(&self, names: &[&str]) -> Vec<f64> {
        let vrs: Vec<u32> = names.iter().map(|n| self.vr(n)).collect();
        let mut out = vec![f64::NAN; vrs.len()];
        // SAFETY: live instance, arrays of equal length.
        let s = unsafe { fmi2_get_real(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        assert_eq!(s, fmi2OK, "{:?}", self.log.lock().unwrap());
        out
    }
}

impl Drop for FileFmu {
    fn drop(&mut self) {
        // SAFETY: freed once.
        unsafe { fmi2_free_instance(self.c) };
    }
}

/// The FMU of an example file, instantiated from its resources as a host would.
fn open(name: &str) -> (FileFmu, PathBuf) {
    let bytes = std::fs::read(example(name)).unwrap();
    let table = VariableTable::new(file_mechanism(&bytes));
    let guid = description::guid(&table);
    let (dir, uri) = resources(name, &bytes);
    (FileFmu::new(table, &guid, &uri).unwrap(), dir)
}

/// SPEC's check values are given to 9–10 digits.
const SPEC_DIGITS: f64 = 1e-9;

#[test]
fn issue_10_files_of_the_built_ins_reproduce_the_spec_check_values_through_the_fmu() {
    let cases = [
        (
            "sle3.toml",
            MechanismKind::TripleSle,
            1.0,
            0.5596976941,
            -22.90293045,
            8.225255781,
        ),
        (
            "hoop12.toml",
            MechanismKind::DoubleHoop { n: 12 },
            30.0,
            19.81126615_f64.to_radians(),
            0.2992188985,
            0.04602580522,
        ),
    ];
    for (name, kind, t, angle, torque, kinetic) in cases {
        let (f, dir) = open(name);
        // The built-in's scenario state at t, set as the inputs of an experiment starting at t:
        // Initialization Mode evaluates the outputs at exactly that state.
        let (q, qd, qdd) = (kind.mechanism().scenario)(t);
        // SAFETY: live instance.
        unsafe {
            assert_eq!(fmi2_setup_experiment(f.c, 0, 0.0, t, 0, 0.0), fmi2OK);
            assert_eq!(fmi2_enter_initialization_mode(f.c), fmi2OK);
        }
        f.set("angle_in", q);
        f.set("speed_in", qd);
        f.set("accel_in", qdd);
        // SAFETY: live instance.
        assert_eq!(unsafe { fmi2_exit_initialization_mode(f.c) }, fmi2OK);
        let v = f.get(&["angle", "torque", "kineticEnergy"]);
        let rel = |a: f64, b: f64| (a - b).abs() <= SPEC_DIGITS * b.abs();
        assert!(rel(v[0], angle), "{name}: angle {}", v[0]);
        assert!(rel(v[1], torque), "{name}: torque {}", v[1]);
        assert!(rel(v[2], kinetic), "{name}: kinetic energy {}", v[2]);
        drop(f);
        let _ = std::fs::remove_dir_all(dir);
    }
}

/// The closure solver places to 1e-12 and the closed forms are exact: the outputs of the two
/// FMUs differ by rounding amplified by the solves (measured: see the test's message).
const PATH_AGREEMENT: f64 = 1e-9;

/// Runs the built-in's default experiment through the built-in FMU and the file FMU with the
/// same inputs; every output they share by name agrees to [`PATH_AGREEMENT`] relative to the
/// output's scale over the run.
fn agree_with_the_built_in(name: &str, kind: MechanismKind, drive_mode: i32) -> f64 {
    let mech = kind.mechanism();
    let built_in = VariableTable::new(mech.clone());
    let bytes = std::fs::read(example(name)).unwrap();
    let file_table = VariableTable::new(file_mechanism(&bytes));
    let shared: Vec<(u32, u32, String)> = built_in
        .vars
        .iter()
        .filter(|v| v.causality == Causality::Output && v.ty == VarType::Real)
        .filter_map(|v| {
            file_table
                .by_name(&v.name)
                .map(|w| (v.vr, w.vr, v.name.clone()))
        })
        .collect();
    assert!(shared.len() > 200, "{} shared outputs", shared.len());
    let (dir, uri) = resources(&format!("agree-{drive_mode}-{name}"), &bytes);
    let api = Api::rlib();
    let a = instantiate(&api, &description::guid(&built_in), None);
    let b = instantiate_at(&api, &description::guid(&file_table), Some(&uri));
    assert!(!a.is_null() && !b.is_null());
    let grid = grid(&mech);
    let mode_vr = |t: &VariableTable| t.by_name("driveMode").unwrap().vr;
    let mut rows: Vec<Vec<Vec<f64>>> = Vec::new();
    for (c, table, col) in [(a, &built_in, 0), (b, &file_table, 1)] {
        let columns: Vec<u32> = shared
            .iter()
            .map(|s| if col == 0 { s.0 } else { s.1 })
            .collect();
        if drive_mode == 1 {
            // Torque-driven: the same spring, start state and stop in both.
            let stop = match col {
                0 => "beta_max",
                _ => "angle_max",
            };
            for (n, x) in [
                ("spring_stiffness", 40.0),
                ("spring_preload", 60.0),
                ("damping", 2.0),
                (stop, 1.5),
            ] {
                if let Some(v) = table.by_name(n) {
                    // SAFETY: live instance, one-element arrays.
                    assert_eq!(unsafe { fmi2_set_real(c, &v.vr, 1, &x) }, fmi2OK, "{n}");
                }
            }
            // SAFETY: live instance, one-element arrays.
            let s = unsafe { fmi2_set_integer(c, &mode_vr(table), 1, &1) };
            assert_eq!(s, fmi2OK);
        }
        rows.push(run_abi(
            &api,
            c,
            table,
            &grid,
            mech.scenario.as_ref(),
            &[],
            &columns,
        ));
        // SAFETY: live instance, freed once.
        unsafe { fmi2_free_instance(c) };
    }
    let _ = std::fs::remove_dir_all(dir);
    // The scale of a quantity is its largest magnitude over the run and over its components
    // (and, for body outputs, over the bodies): a component that is zero in closed form (a hub
    // that never rotates) is compared with the rounding of its quantity, not with zero.
    let group = |n: &str| {
        let n = n.split('[').next().unwrap_or(n);
        match n.strip_prefix("body.") {
            Some(rest) => format!("body.{}", rest.split_once('.').map_or(rest, |r| r.1)),
            None => n.to_string(),
        }
    };
    let mut scales = std::collections::HashMap::<String, f64>::new();
    for (k, (_, _, n)) in shared.iter().enumerate() {
        let m = rows[0].iter().map(|r| r[k].abs()).fold(0.0, f64::max);
        let e = scales.entry(group(n)).or_insert(0.0);
        *e = e.max(m);
    }
    // A file's body frames have the world's axes in the described configuration, the
    // built-in's their own: the orientations differ by the built-in's orientation there,
    // R_file(t) = R(t) R(t0)ᵀ. Compare the built-in's orientations turned that way.
    let mut expected = rows[0].clone();
    for (k, (_, _, n)) in shared.iter().enumerate() {
        if n.ends_with(".orientation[1]") {
            let quat = |r: &Vec<f64>| {
                nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(
                    r[k],
                    r[k + 1],
                    r[k + 2],
                    r[k + 3],
                ))
            };
            let q0 = quat(&rows[0][0]);
            for (e, r) in expected.iter_mut().zip(&rows[0]) {
                let mut q = (quat(r) * q0.inverse()).into_inner();
                if q.w < 0.0 {
                    q = -q;
                }
                e[k..k + 4].copy_from_slice(&[q.w, q.i, q.j, q.k]);
            }
        }
    }
    rows[0] = expected;
    let mut worst = 0.0f64;
    for (k, (_, _, n)) in shared.iter().enumerate() {
        let scale = scales[&group(n)].max(1e-300);
        for (ra, rb) in rows[0].iter().zip(&rows[1]) {
            let d = (ra[k] - rb[k]).abs() / scale;
            assert!(
                d <= PATH_AGREEMENT,
                "{name} mode {drive_mode}: {n}: {} vs {} (scale {scale})",
                ra[k],
                rb[k]
            );
            worst = worst.max(d);
        }
    }
    worst
}

#[test]
fn issue_10_the_sle3_file_fmu_agrees_with_the_built_in_output_for_output_in_both_modes() {
    for mode in [0, 1] {
        let w = agree_with_the_built_in("sle3.toml", MechanismKind::TripleSle, mode);
        println!("sle3.toml, driveMode {mode}: worst relative difference {w:.2e}");
    }
}

#[test]
fn issue_10_the_hoop_file_fmu_agrees_with_the_built_in_output_for_output() {
    let w = agree_with_the_built_in("hoop12.toml", MechanismKind::DoubleHoop { n: 12 }, 0);
    println!("hoop12.toml: worst relative difference {w:.2e}");
}

#[test]
fn issue_10_a_file_fmu_state_restores_bit_for_bit() {
    let (f, dir) = open("bennett.toml");
    let m = &f.t.mechanism;
    let (t0, h) = (m.start_time, m.step_size);
    // SAFETY: live instance.
    unsafe {
        assert_eq!(fmi2_setup_experiment(f.c, 0, 0.0, t0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2_enter_initialization_mode(f.c), fmi2OK);
        assert_eq!(fmi2_exit_initialization_mode(f.c), fmi2OK);
    }
    let scenario = m.scenario.clone();
    let drive = |k: usize| {
        let (q, qd, qdd) = scenario(t0 + k as f64 * h);
        f.set("angle_in", q);
        f.set("speed_in", qd);
        f.set("accel_in", qdd);
        // SAFETY: live instance.
        let s = unsafe { fmi2_do_step(f.c, t0 + k as f64 * h, h, fmi2True) };
        assert_eq!(s, fmi2OK);
        f.get(&["angle", "torque", "kineticEnergy", "base.torque[2]"])
    };
    for k in 0..10 {
        drive(k);
    }
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    // SAFETY: live instance, a fresh state slot.
    assert_eq!(unsafe { fmi2_get_fmu_state(f.c, &mut state) }, fmi2OK);
    let first: Vec<Vec<f64>> = (10..40).map(drive).collect();
    // SAFETY: the state was made by this instance.
    assert_eq!(unsafe { fmi2_set_fmu_state(f.c, state) }, fmi2OK);
    let again: Vec<Vec<f64>> = (10..40).map(drive).collect();
    for (a, b) in first.iter().flatten().zip(again.iter().flatten()) {
        assert_eq!(a.to_bits(), b.to_bits(), "{a} vs {b}");
    }
    // SAFETY: freed once.
    assert_eq!(unsafe { fmi2_free_fmu_state(f.c, &mut state) }, fmi2OK);
    drop(f);
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn issue_10_the_guid_covers_the_file_and_bad_resources_are_refused_with_a_message() {
    let bytes = std::fs::read(example("bennett.toml")).unwrap();
    let table = VariableTable::new(file_mechanism(&bytes));
    let guid = description::guid(&table);
    // The same mechanism with one number changed in the resources: another GUID.
    let text = String::from_utf8(bytes.clone()).unwrap();
    let changed = text.replacen("mass = ", "mass = 1", 1);
    assert_ne!(changed, text);
    let (dir, uri) = resources("guid", changed.as_bytes());
    let e = FileFmu::new(table.clone(), &guid, &uri)
        .err()
        .expect("accepted");
    assert!(e.contains("does not match"), "{e}");
    // Not a mechanism file: the reader's one-line message, naming the resource file.
    std::fs::write(dir.join(MECHANISM_FILE), "name = \"x\"\nfixed = 3\n").unwrap();
    let e = FileFmu::new(table.clone(), &guid, &uri)
        .err()
        .expect("accepted");
    assert!(e.contains("resources/mechanism.toml:"), "{e}");
    // A valid file whose mechanism has DOF 2 (a planar five-bar): refused with its mobility.
    std::fs::write(dir.join(MECHANISM_FILE), FIVE_BAR).unwrap();
    let e = FileFmu::new(table.clone(), &guid, &uri)
        .err()
        .expect("accepted");
    assert!(e.contains("DOF") || e.contains("dof"), "{e}");
    // The original file: accepted, and the other built-in GUIDs are refused with it.
    std::fs::write(dir.join(MECHANISM_FILE), &bytes).unwrap();
    assert!(FileFmu::new(table.clone(), &guid, &uri).is_ok());
    let sle = description::guid(&VariableTable::new(MechanismKind::TripleSle.mechanism()));
    assert!(FileFmu::new(table, &sle, &uri).is_err());
    // The binary's own view of the resources gives the packager's table.
    let served = Served::from_resources(Some(&dir)).unwrap();
    assert_eq!(served.len(), 1);
    assert_eq!(served[0].clone().table().guid(), guid);
    let _ = std::fs::remove_dir_all(dir);
}

/// A planar five-bar linkage: 2 degrees of freedom.
const FIVE_BAR: &str = r#"
name = "FiveBar"
fixed = "ground"
[drive]
joint = "J1"
angle = 0.0
min = -1.0
max = 1.0
[[body]]
name = "ground"
[[body]]
name = "a"
mass = 1.0
com = [0.5, 0.0, 0.0]
inertia = [0.001, 0.1, 0.1, 0.0, 0.0, 0.0]
[[body]]
name = "b"
mass = 1.0
com = [1.5, 0.5, 0.0]
inertia = [0.1, 0.1, 0.1, 0.0, 0.0, 0.0]
[[body]]
name = "c"
mass = 1.0
com = [2.5, 0.5, 0.0]
inertia = [0.1, 0.1, 0.1, 0.0, 0.0, 0.0]
[[body]]
name = "d"
mass = 1.0
com = [3.5, 0.0, 0.0]
inertia = [0.001, 0.1, 0.1, 0.0, 0.0, 0.0]
[[joint]]
name = "J1"
bodies = ["ground", "a"]
point = [0.0, 0.0, 0.0]
axis = [0.0, 0.0, 1.0]
[[joint]]
name = "J2"
bodies = ["a", "b"]
point = [1.0, 0.0, 0.0]
axis = [0.0, 0.0, 1.0]
[[joint]]
name = "J3"
bodies = ["b", "c"]
point = [2.0, 1.0, 0.0]
axis = [0.0, 0.0, 1.0]
[[joint]]
name = "J4"
bodies = ["c", "d"]
point = [3.0, 0.0, 0.0]
axis = [0.0, 0.0, 1.0]
[[joint]]
name = "J5"
bodies = ["d", "ground"]
point = [4.0, 0.0, 0.0]
axis = [0.0, 0.0, 1.0]
"#;

/// A file mechanism's model is placed once, when the file is read: every build (one per
/// `fmi2ExitInitializationMode`) is that model with the parameters' gravity, bit for bit the
/// model `assembly::build` makes from the file with that gravity; a non-finite gravity is an
/// error.
#[test]
fn issue_10_a_file_mechanisms_builds_share_its_placement_and_take_the_gravity() {
    use screwfmu::kinematics;
    use screwfmu::mechanisms::assembly;
    use screwfmu::model::Data;
    let bytes = std::fs::read(example("bennett.toml")).unwrap();
    let f = file::parse_bytes(&bytes, "bennett.toml").unwrap();
    let mech = file_mechanism(&bytes);
    let mut values = mech.default_values();
    let g = [0.5, -1.25, -3.0];
    values[..3].copy_from_slice(&g);
    let built = mech.build_with_evaluator(&values).unwrap();
    let mut a = f.assembly().clone();
    a.gravity = g.into();
    let direct = assembly::build(&a).unwrap();
    assert_eq!(built.model.gravity, direct.gravity);
    let (mut d1, mut d2) = (Data::new(&built.model), Data::new(&direct));
    for q in [0.3, 0.7, 1.9, 2.85] {
        kinematics::update(&built.model, &mut d1, q).unwrap();
        kinematics::update(&direct, &mut d2, q).unwrap();
        let (qd, qdd) = (0.4, -1.1);
        let t1 = screwfmu::dynamics::inverse_dynamics(&built.model, &d1, qd, qdd);
        let t2 = screwfmu::dynamics::inverse_dynamics(&direct, &d2, qd, qdd);
        assert_eq!(t1.to_bits(), t2.to_bits(), "torque at q = {q}");
    }
    values[1] = f64::NAN;
    let e = mech
        .build_with_evaluator(&values)
        .err()
        .expect("NaN gravity refused");
    assert!(e.to_string().contains('g'), "{e}");
}

/// Every message about the drive angle gives the user's range, `[drive.min, drive.max]` of the
/// file (never the loop closure's continuation margin beyond it), and names the input or
/// parameter it is about.
#[test]
fn a_file_fmus_range_messages_give_the_users_range_and_name_the_value() {
    // The messages of the whole experiment, with `what` set to `q` (after initialization for
    // angle_in, before it for the others, torque-driven for angle_start and angle_min).
    let run = |what: &str, q: f64| -> Vec<String> {
        let (f, dir) = open("bennett.toml");
        let dm = f.vr("driveMode");
        // SAFETY: live instance, one-element arrays.
        unsafe {
            if what != "angle_in" {
                assert_eq!(fmi2_set_integer(f.c, &dm, 1, &1), fmi2OK);
                let v = f.vr(what);
                assert_eq!(fmi2_set_real(f.c, &v, 1, &q), fmi2OK);
            }
            assert_eq!(fmi2_setup_experiment(f.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
            assert_eq!(fmi2_enter_initialization_mode(f.c), fmi2OK);
            let s = fmi2_exit_initialization_mode(f.c);
            if what == "angle_in" {
                assert_eq!(s, fmi2OK);
                let v = f.vr("angle_in");
                assert_eq!(fmi2_set_real(f.c, &v, 1, &q), fmi2OK);
                let (w, mut x) = (f.vr("angle"), 0.0);
                assert_eq!(fmi2_get_real(f.c, &w, 1, &mut x), fmi2Error);
                assert_eq!(fmi2_do_step(f.c, 0.0, 0.01, fmi2True), fmi2Error);
            } else {
                assert_eq!(s, fmi2Error);
            }
        }
        let log: Vec<String> = f
            .log
            .lock()
            .unwrap()
            .iter()
            .filter(|l| l.0 == fmi2Error)
            .map(|l| l.2.clone())
            .collect();
        let _ = std::fs::remove_dir_all(&dir);
        log
    };
    // Beyond drive.max = 2.9 but inside the model's continuation margin (5 % of the range).
    let log = run("angle_in", 3.1);
    assert_eq!(log.len(), 2, "{log:?}");
    for m in &log {
        assert!(m.contains("3.1 rad") && m.contains("[0.2, 2.9] rad"), "{m}");
    }
    assert!(
        log[1].starts_with("fmi2DoStep: angle_in = 3.1 rad"),
        "{log:?}"
    );
    let log = run("angle_start", 2.95);
    assert_eq!(log.len(), 1, "{log:?}");
    assert!(log[0].contains("angle_start = 2.95 rad"), "{log:?}");
    assert!(log[0].contains("[0.2, 2.9] rad"), "{log:?}");
    // A folded stop above the start (drive.angle = 0.7): the start and the stops, by name.
    let log = run("angle_min", 0.8);
    assert_eq!(log.len(), 1, "{log:?}");
    assert!(
        log[0].contains(
            "angle_start = 0.7 rad is outside the end stops [angle_min, angle_max] = [0.8, 2.9] rad"
        ),
        "{log:?}"
    );
}

/// A constant torque into a rebounding stop on file FMUs (the case of Bennett.fmu under 5 N·m,
/// which missed the stop at t ≈ 2.45 s): the rebounds accumulate and the drive comes to rest
/// against `angle_max` with no error, at 10 ms and 1 ms steps; the energy is accounted for
/// (see `fmi2_torque::REST_ENERGY_TOL`).
#[test]
fn a_constant_torque_into_a_rebounding_stop_comes_to_rest_on_a_file_fmu() {
    use crate::fmi2_torque::{REST_ENERGY_TOL, event_energies};
    let (name, torque, t_end): (&str, f64, f64) = ("bennett.toml", 5.0, 5.0);
    for h in [1e-2, 1e-3] {
        let (f, dir) = open(name);
        // SAFETY: live instance, one-element arrays.
        unsafe {
            assert_eq!(
                fmi2_set_debug_logging(f.c, fmi2True, 0, std::ptr::null()),
                fmi2OK
            );
            for (n, x) in [("driveMode", 1), ("stopMode", 1)] {
                let v = f.vr(n);
                assert_eq!(fmi2_set_integer(f.c, &v, 1, &x), fmi2OK, "{n}");
            }
        }
        f.set("torque_in", torque);
        f.set("restitution", 0.5);
        // SAFETY: live instance.
        unsafe {
            assert_eq!(fmi2_setup_experiment(f.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
            assert_eq!(fmi2_enter_initialization_mode(f.c), fmi2OK);
            assert_eq!(fmi2_exit_initialization_mode(f.c), fmi2OK);
        }
        let [q0, v0, stop] = f.get(&["angle", "potentialEnergy", "angle_max"])[..] else {
            unreachable!()
        };
        let n = (t_end / h).round() as usize;
        for k in 0..n {
            // SAFETY: live instance.
            let s = unsafe { fmi2_do_step(f.c, k as f64 * h, h, fmi2True) };
            assert_eq!(
                s,
                fmi2OK,
                "{name} h = {h}, t = {}: {:?}",
                k as f64 * h,
                f.log
                    .lock()
                    .unwrap()
                    .iter()
                    .filter(|l| l.0 != fmi2OK)
                    .collect::<Vec<_>>()
            );
        }
        let log = std::mem::take(&mut *f.log.lock().unwrap());
        let (kinds, dk) = event_energies(&log);
        assert_eq!(
            kinds.last().map(String::as_str),
            Some("Rested"),
            "{name} h = {h}: {kinds:?}"
        );
        let [q, qd, k, v] = f.get(&["angle", "speed", "kineticEnergy", "potentialEnergy"])[..]
        else {
            unreachable!()
        };
        assert_eq!((q, qd, k), (stop, 0.0, 0.0), "{name} h = {h}");
        let work = torque * (stop - q0);
        assert!(
            (work - (v - v0 - dk)).abs() <= REST_ENERGY_TOL * work.abs(),
            "{name} h = {h}: work {work}, dV {}, event energies {dk}",
            v - v0
        );
        drop(f);
        let _ = std::fs::remove_dir_all(&dir);
    }
}
