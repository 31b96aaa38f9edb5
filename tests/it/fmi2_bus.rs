//! `SpacecraftBus.fmu` through the C ABI (the rlib's exports, and the packaged binary when it
//! exists): conservation in free rotation, exact answers where RK4 is exact, alpha and accel
//! against finite differences, step-size independence, FMU states, bad input, the state
//! machine, GUIDs, threads.

use crate::fmi2_support::*;
use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};
use screwfmu::fmi2::description;
use screwfmu::fmi2::exports::*;
use screwfmu::fmi2::ffi::*;
use screwfmu::sim::MechanismKind;
use screwfmu::variables::VariableTable;
use screwfmu::variables::bus::BusTable;
use std::ffi::CString;
use std::io::Read as _;
use std::path::PathBuf;
use std::ptr::{null, null_mut};

/// Conserved quantities over 10 s of free tumbling (10⁴ RK4 substeps of 1 ms at |ω| ≈ 0.6
/// rad/s): RK4's local error (|ω| h)⁵ ≈ 8e-17 is below rounding, so only rounding drifts; 1e4
/// substeps' rounding of ~1e-16 each stays under 1e-13 (measured 2.1e-14).
const CONSERVATION_TOL: f64 = 1e-13;
/// Where RK4 is exact (a constant or linear right-hand side), only the rounding of summing
/// up to 3000 substeps of h/n remains (measured 5e-14 for the velocity after 3 s): 1e-13
/// relative.
const EXACT_TOL: f64 = 1e-13;
/// Central differences over ±δ = 1e-4 s: truncation δ²/6·|x⃛| ≤ 2e-9·|x⃛| with |x⃛| ≲ 1 here,
/// rounding ε|x|/δ ≈ 1e-12; 1e-8 (1 + |x|) bounds both.
const FD_DELTA: f64 = 1e-4;
const FD_TOL: f64 = 1e-8;
/// Different communication grids give different RK4 substeps (≤ 1 ms), each with local error
/// ~ (|ω| h)⁵ ≈ 1e-16 at these rates: the results agree to rounding, 1e-12 relative.
const STEP_INDEPENDENCE_TOL: f64 = 1e-12;

fn table() -> BusTable {
    BusTable::new()
}

fn guid() -> String {
    description::guid(&table())
}

/// A bus instance with a capturing logger.
struct Bus {
    c: fmi2Component,
    log: Box<Captured>,
    _cb: Box<fmi2CallbackFunctions>,
    t: BusTable,
}

impl Bus {
    /// Instantiated, with `params` set; then initialized (at t = 0) when `init`.
    fn new(params: &[(&str, f64)], init: bool) -> Self {
        let log: Box<Captured> = Box::default();
        let cb = Box::new(callbacks(&log));
        let c = instantiate(&Api::rlib(), &guid(), Some(&cb));
        assert!(!c.is_null());
        let b = Self {
            c,
            log,
            _cb: cb,
            t: table(),
        };
        for (n, x) in params {
            assert_eq!(b.set(n, *x), fmi2OK, "{n}");
        }
        if init {
            b.init();
        }
        b
    }
    fn init(&self) {
        // SAFETY: live instance.
        unsafe {
            assert_eq!(fmi2_setup_experiment(self.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
            assert_eq!(fmi2_enter_initialization_mode(self.c), fmi2OK);
            assert_eq!(fmi2_exit_initialization_mode(self.c), fmi2OK);
        }
    }
    fn vr(&self, name: &str) -> u32 {
        self.t
            .by_name(name)
            .unwrap_or_else(|| panic!("no {name}"))
            .vr
    }
    fn set(&self, name: &str, x: f64) -> fmi2Status {
        let v = self.vr(name);
        // SAFETY: live instance, one-element arrays.
        unsafe { fmi2_set_real(self.c, &v, 1, &x) }
    }
    fn set3(&self, name: &str, x: [f64; 3]) {
        for (i, xi) in x.iter().enumerate() {
            assert_eq!(self.set(&format!("{name}[{}]", i + 1), *xi), fmi2OK);
        }
    }
    fn get(&self, name: &str) -> f64 {
        let v = self.vr(name);
        let mut x = f64::NAN;
        // SAFETY: live instance, one-element arrays.
        assert_eq!(unsafe { fmi2_get_real(self.c, &v, 1, &mut x) }, fmi2OK);
        x
    }
    fn vec3(&self, name: &str) -> Vector3<f64> {
        Vector3::new(
            self.get(&format!("{name}[1]")),
            self.get(&format!("{name}[2]")),
            self.get(&format!("{name}[3]")),
        )
    }
    fn attitude(&self) -> UnitQuaternion<f64> {
        let q = |i: usize| self.get(&format!("quaternion[{i}]"));
        UnitQuaternion::new_unchecked(Quaternion::new(q(1), q(2), q(3), q(4)))
    }
    /// Every Real variable's bits, in table order.
    fn all_bits(&self) -> Vec<u64> {
        let vrs: Vec<u32> = self.t.vars.iter().map(|v| v.vr).collect();
        let mut out = vec![0.0; vrs.len()];
        // SAFETY: live instance, arrays of vrs.len().
        let s = unsafe { fmi2_get_real(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        assert_eq!(s, fmi2OK);
        out.iter().map(|x| x.to_bits()).collect()
    }
    fn step(&self, tc: f64, h: f64) -> fmi2Status {
        // SAFETY: live instance.
        unsafe { fmi2_do_step(self.c, tc, h, fmi2True) }
    }
    /// Steps of `h` from `t0` to `t1` (the last one shorter if `h` does not divide); returns
    /// the end time as the FMU has it.
    fn run(&self, t0: f64, t1: f64, h: f64) -> f64 {
        let n = ((t1 - t0) / h - 1e-9).ceil() as usize;
        let mut t = t0;
        for k in 1..=n {
            let next = if k == n { t1 } else { t0 + k as f64 * h };
            assert_eq!(self.step(t, next - t), fmi2OK, "step at {t}");
            t = next;
        }
        t
    }
    fn take_log(&self) -> Vec<(i32, String, String)> {
        std::mem::take(&mut *self.log.lock().unwrap())
    }
    fn last_error(&self) -> String {
        let log = self.take_log();
        log.iter()
            .rev()
            .find(|l| l.0 == fmi2Error || l.0 == fmi2Fatal)
            .map(|l| l.2.clone())
            .unwrap_or_else(|| panic!("no error logged: {log:?}"))
    }
}

impl Drop for Bus {
    fn drop(&mut self) {
        // SAFETY: freed once.
        unsafe { fmi2_free_instance(self.c) };
    }
}

fn default_inertia() -> Matrix3<f64> {
    Matrix3::from_diagonal(&Vector3::new(800.0, 900.0, 600.0))
}

fn rel(a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    (a - b).norm() / (1.0 + b.norm())
}

#[test]
fn torque_free_rotation_conserves_kinetic_energy_and_angular_momentum() {
    let b = Bus::new(
        &[
            ("omega_start[1]", 0.3),
            ("omega_start[2]", -0.5),
            ("omega_start[3]", 0.2),
        ],
        true,
    );
    let k0 = b.get("kineticEnergy");
    let h0 = b.vec3("angularMomentum");
    let w0 = Vector3::new(0.3, -0.5, 0.2);
    // The outputs at t = 0 are the analytic ones.
    assert_eq!(k0, 0.5 * w0.dot(&(default_inertia() * w0)));
    assert_eq!(h0, default_inertia() * w0);
    let mut worst: f64 = 0.0;
    let mut t = 0.0;
    for _ in 0..100 {
        t = b.run(t, t + 0.1, 0.1);
        let k = b.get("kineticEnergy");
        let h = b.vec3("angularMomentum");
        worst = worst
            .max((k - k0).abs() / k0)
            .max((h - h0).norm() / h0.norm());
    }
    assert!(worst <= CONSERVATION_TOL, "worst relative drift {worst:e}");
    // It did tumble: ω turned far from its start (an intermediate-axis spin is unstable).
    let w = b.vec3("omega");
    assert!((w - w0).norm() > 0.1, "{w}");
    // No force: the centre of mass stays at rest at the origin.
    assert_eq!(b.vec3("position"), Vector3::zeros());
    assert_eq!(b.vec3("momentum"), Vector3::zeros());
    // The attitude stays a unit quaternion, and the attachment point turns with it.
    let q = b.attitude();
    assert!((q.quaternion().norm() - 1.0).abs() < 1e-15);
    let r = q * Vector3::new(0.0, 0.0, 1.0);
    assert!(rel(&b.vec3("attach.position"), &r) < 1e-15);
}

#[test]
fn a_constant_torque_about_a_principal_axis_gives_omega_tau_over_i_times_t() {
    let tau = 4.0;
    let ixx = 800.0;
    let b = Bus::new(&[("torque[1]", tau)], true);
    let a = tau / ixx;
    // At initialization, under the start inputs.
    assert_eq!(b.vec3("alpha"), Vector3::new(a, 0.0, 0.0));
    assert_eq!(b.vec3("accel"), Vector3::new(0.0, -a, 0.0));
    let mut t = 0.0;
    for k in 1..=20 {
        t = b.run(t, k as f64 * 0.1, 0.01);
        let w = a * t;
        assert!(rel(&b.vec3("omega"), &Vector3::new(w, 0.0, 0.0)) <= EXACT_TOL);
        assert!(rel(&b.vec3("alpha"), &Vector3::new(a, 0.0, 0.0)) <= EXACT_TOL);
        // attach = (0, 0, 1): a_O = α × attach + ω × (ω × attach) = (0, −α, −ω²).
        let acc = Vector3::new(0.0, -a, -w * w);
        assert!(
            rel(&b.vec3("accel"), &acc) <= EXACT_TOL,
            "{}",
            b.vec3("accel")
        );
        // θ = ½ α t² about x: RK4 on q̇ = ½ q ⊗ ω(t) with ω linear in t has local error
        // ~ (α t h)⁵, far below rounding.
        let th = 0.5 * a * t * t;
        let q = b.attitude();
        let want = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), th);
        assert!(q.angle_to(&want) <= 1e-14, "t {t}: {q} vs {want}");
        // Angular momentum about I's origin: R I ω (the centre of mass stays at the origin).
        let h = q * (default_inertia() * Vector3::new(w, 0.0, 0.0));
        assert!(rel(&b.vec3("angularMomentum"), &h) <= EXACT_TOL);
    }
    assert!((t - 2.0).abs() < 1e-15);
}

#[test]
fn a_constant_force_through_the_centre_of_mass_gives_half_f_over_m_t_squared() {
    // Along attach (0, 0, 1): no moment about the centre of mass, the bus does not turn.
    let (f, m) = (50.0, 1000.0);
    let b = Bus::new(&[("force[3]", f)], true);
    let mut t = 0.0;
    for k in 1..=10 {
        t = b.run(t, k as f64 * 0.3, 0.01);
        let z = 0.5 * f / m * t * t;
        assert!(rel(&b.vec3("position"), &Vector3::new(0.0, 0.0, z)) <= EXACT_TOL);
        assert!(rel(&b.vec3("attach.position"), &Vector3::new(0.0, 0.0, 1.0 + z)) <= EXACT_TOL);
        let v = Vector3::new(0.0, 0.0, f / m * t);
        assert!(rel(&b.vec3("velocity"), &v) <= EXACT_TOL);
        assert!(rel(&b.vec3("attach.velocity"), &v) <= EXACT_TOL);
        assert!(rel(&b.vec3("momentum"), &(v * m)) <= EXACT_TOL);
        assert_eq!(b.vec3("accel"), Vector3::new(0.0, 0.0, f / m));
        assert_eq!(b.vec3("omega"), Vector3::zeros());
        let k = 0.5 * m * v.norm_squared();
        let kk = b.get("kineticEnergy");
        // K ∝ |v|²: twice the relative error of v.
        assert!((kk - k).abs() <= 2.0 * EXACT_TOL * k, "{kk} vs {k}");
    }
}

/// A general case: products of inertia, an off-axis attachment, a spin, a tilted start, a
/// force and a torque.
const GENERAL: &[(&str, f64)] = &[
    ("mass", 750.0),
    ("inertia[1]", 700.0),
    ("inertia[2]", 950.0),
    ("inertia[3]", 620.0),
    ("inertia[4]", 15.0),
    ("inertia[5]", -9.0),
    ("inertia[6]", 6.0),
    ("attach[1]", 0.2),
    ("attach[2]", -0.1),
    ("attach[3]", 1.1),
    ("omega_start[1]", 0.2),
    ("omega_start[2]", -0.1),
    ("omega_start[3]", 0.3),
    ("quaternion_start[1]", 0.9),
    ("quaternion_start[2]", 0.1),
    ("quaternion_start[3]", -0.3),
    ("quaternion_start[4]", 0.2),
    ("force[1]", 10.0),
    ("force[2]", -20.0),
    ("force[3]", 5.0),
    ("torque[1]", 1.0),
    ("torque[2]", 2.0),
    ("torque[3]", -3.0),
];

#[test]
fn alpha_and_accel_match_finite_differences_of_omega_and_attach_velocity() {
    let b = Bus::new(GENERAL, true);
    let t1 = 1.0;
    let t = b.run(0.0, t1 - FD_DELTA, 0.01);
    let (w_m, v_m) = (b.vec3("omega"), b.vec3("attach.velocity"));
    let t = b.run(t, t1, FD_DELTA);
    let (alpha, accel, q) = (b.vec3("alpha"), b.vec3("accel"), b.attitude());
    let t = b.run(t, t1 + FD_DELTA, FD_DELTA);
    assert!((t - (t1 + FD_DELTA)).abs() < 1e-15);
    let (w_p, v_p) = (b.vec3("omega"), b.vec3("attach.velocity"));
    let fd_alpha = (w_p - w_m) / (2.0 * FD_DELTA);
    // attach.velocity is in I, accel in B: d/dt v_O = R a_O.
    let fd_accel = (v_p - v_m) / (2.0 * FD_DELTA);
    for i in 0..3 {
        assert!(
            close(alpha[i], fd_alpha[i], FD_TOL),
            "{alpha} vs {fd_alpha}"
        );
        assert!(
            close((q * accel)[i], fd_accel[i], FD_TOL),
            "{} vs {fd_accel}",
            q * accel
        );
    }
    // Not vacuous: the acceleration is not small compared with what the test resolves.
    assert!(
        alpha.norm() > 1e-3 && accel.norm() > 1e-2,
        "{alpha} {accel}"
    );
    // Outputs change only in fmi2DoStep: a new torque shows in alpha after the next step.
    let before = b.vec3("alpha");
    b.set3("torque", [0.0, 0.0, 0.0]);
    assert_eq!(b.vec3("alpha"), before);
    b.run(t, t + 0.01, 0.01);
    let w = b.vec3("omega");
    let p = screwfmu::variables::bus::bus_params(
        &GENERAL[..17].iter().map(|(_, x)| *x).collect::<Vec<_>>(),
    );
    let f = Vector3::new(10.0, -20.0, 5.0);
    let want = p.inertia.try_inverse().unwrap() * (p.attach.cross(&f) - w.cross(&(p.inertia * w)));
    assert!(rel(&b.vec3("alpha"), &want) < 1e-14);
}

#[test]
fn the_start_inputs_give_alpha_and_accel_at_initialization() {
    let b = Bus::new(&[], false);
    b.set3("force", [100.0, 0.0, 0.0]);
    b.set3("torque", [0.0, 9.0, 0.0]);
    // SAFETY: live instance.
    unsafe {
        assert_eq!(fmi2_setup_experiment(b.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2_enter_initialization_mode(b.c), fmi2OK);
    }
    // In Initialization Mode: τ_c = τ + attach × F = (0, 9 + 100, 0), α = τ_c / 900;
    // a_O = F/m + α × attach.
    let a = 109.0 / 900.0;
    assert_eq!(b.vec3("alpha"), Vector3::new(0.0, a, 0.0));
    assert_eq!(b.vec3("accel"), Vector3::new(0.1 + a, 0.0, 0.0));
    // A changed input in Initialization Mode changes them.
    assert_eq!(b.set("force[1]", 0.0), fmi2OK);
    assert_eq!(b.vec3("alpha"), Vector3::new(0.0, 0.01, 0.0));
    // SAFETY: live instance.
    assert_eq!(unsafe { fmi2_exit_initialization_mode(b.c) }, fmi2OK);
    assert_eq!(b.vec3("accel"), Vector3::new(0.01, 0.0, 0.0));
    assert_eq!(b.vec3("omega"), Vector3::zeros());
}

#[test]
fn products_of_inertia_are_the_tensor_elements_xy_yz_zx() {
    let w = Vector3::new(0.1, -0.2, 0.3);
    let b = Bus::new(
        &[
            ("inertia[4]", 30.0),
            ("inertia[5]", -20.0),
            ("inertia[6]", 10.0),
            ("omega_start[1]", w.x),
            ("omega_start[2]", w.y),
            ("omega_start[3]", w.z),
            ("torque[1]", 1.0),
            ("torque[2]", 2.0),
            ("torque[3]", 3.0),
        ],
        true,
    );
    #[rustfmt::skip]
    let i = Matrix3::new(
        800.0, 30.0, 10.0,
        30.0, 900.0, -20.0,
        10.0, -20.0, 600.0,
    );
    let tau = Vector3::new(1.0, 2.0, 3.0);
    let alpha = i.try_inverse().unwrap() * (tau - w.cross(&(i * w)));
    // One matrix inversion and a few products apart: rounding, 1e-14.
    assert!(
        rel(&b.vec3("alpha"), &alpha) <= 1e-14,
        "{}",
        b.vec3("alpha")
    );
    let k = 0.5 * w.dot(&(i * w));
    assert!((b.get("kineticEnergy") - k).abs() <= 1e-15 * k);
    assert!(rel(&b.vec3("angularMomentum"), &(i * w)) <= 1e-15);
}

#[test]
fn results_do_not_depend_on_the_communication_step() {
    let run = |h: f64| {
        let b = Bus::new(GENERAL, true);
        b.run(0.0, 2.0, h);
        b.all_bits()
            .into_iter()
            .map(f64::from_bits)
            .collect::<Vec<f64>>()
    };
    let reference = run(0.01);
    for h in [1e-3, 0.0037, 0.25, 2.0] {
        let r = run(h);
        for (k, (x, y)) in r.iter().zip(&reference).enumerate() {
            assert!(
                close(*x, *y, STEP_INDEPENDENCE_TOL),
                "h {h}: {} {x} vs {y}",
                table().vars[k].name
            );
        }
    }
}

fn run_bits(b: &Bus, from: usize, n: usize) -> Vec<u64> {
    let mut bits = Vec::new();
    for k in from..from + n {
        let t = k as f64 * 0.01;
        // A load that changes every step, so the held inputs matter.
        let s = (k as f64 * 0.3).sin();
        b.set3("force", [10.0 * s, -3.0, 2.0 * s]);
        b.set3("torque", [0.5, s, -0.2]);
        assert_eq!(b.step(t, (k + 1) as f64 * 0.01 - t), fmi2OK);
        bits.extend(b.all_bits());
    }
    bits
}

#[test]
fn fmu_state_round_trips_bit_identically_and_rejects_foreign_or_corrupted_states() {
    let a = Bus::new(GENERAL, true);
    run_bits(&a, 0, 20);
    let mut st: fmi2FMUstate = null_mut();
    let mut size = 0usize;
    // SAFETY: live instances; buffers sized as reported; states freed once.
    unsafe {
        assert_eq!(fmi2_get_fmu_state(a.c, &mut st), fmi2OK);
        assert_eq!(fmi2_serialized_fmu_state_size(a.c, st, &mut size), fmi2OK);
        let mut buf = vec![0 as fmi2Byte; size];
        assert_eq!(
            fmi2_serialize_fmu_state(a.c, st, buf.as_mut_ptr(), size - 1),
            fmi2Error
        );
        assert_eq!(
            fmi2_serialize_fmu_state(a.c, st, buf.as_mut_ptr(), size),
            fmi2OK
        );
        let expected = run_bits(&a, 20, 30);
        assert_eq!(fmi2_terminate(a.c), fmi2OK);
        assert_eq!(fmi2_set_fmu_state(a.c, st), fmi2OK);
        assert_eq!(run_bits(&a, 20, 30), expected);
        // Overwriting an existing state in place.
        assert_eq!(fmi2_get_fmu_state(a.c, &mut st), fmi2OK);
        assert_eq!(fmi2_free_fmu_state(a.c, &mut st), fmi2OK);
        assert!(st.is_null());
        // In a fresh, never initialized instance (default parameters), from the bytes: the
        // state carries the parameters.
        let b = Bus::new(&[], false);
        let mut st2: fmi2FMUstate = null_mut();
        assert_eq!(
            fmi2_de_serialize_fmu_state(b.c, buf.as_ptr(), size, &mut st2),
            fmi2OK
        );
        assert_eq!(fmi2_set_fmu_state(b.c, st2), fmi2OK);
        assert_eq!(b.get("mass"), 750.0);
        assert_eq!(run_bits(&b, 20, 30), expected);
        let mut bad_cases: Vec<Vec<fmi2Byte>> =
            vec![buf[..size - 1].to_vec(), vec![7; size], buf[..10].to_vec()];
        let mut flipped = buf.clone();
        flipped[size / 2] ^= 1;
        bad_cases.push(flipped);
        let mut other_version = buf.clone();
        other_version[8] = 9;
        bad_cases.push(other_version);
        // A mechanism's serialized state: the GUID is another model's.
        let m = VariableTable::new(MechanismKind::TripleSle.mechanism());
        let mc = instantiate(&Api::rlib(), &description::guid(&m), None);
        let mut ms: fmi2FMUstate = null_mut();
        assert_eq!(fmi2_get_fmu_state(mc, &mut ms), fmi2OK);
        let mut msize = 0;
        assert_eq!(fmi2_serialized_fmu_state_size(mc, ms, &mut msize), fmi2OK);
        let mut mbuf = vec![0 as fmi2Byte; msize];
        assert_eq!(
            fmi2_serialize_fmu_state(mc, ms, mbuf.as_mut_ptr(), msize),
            fmi2OK
        );
        bad_cases.push(mbuf);
        for (k, bad) in bad_cases.iter().enumerate() {
            assert_eq!(
                fmi2_de_serialize_fmu_state(b.c, bad.as_ptr(), bad.len(), &mut st2),
                fmi2Error,
                "case {k}"
            );
            assert!(
                b.last_error().contains("serialized FMU state rejected"),
                "case {k}"
            );
        }
        // A mechanism's in-memory state given to the bus, and the bus's to the mechanism.
        let before = b.all_bits();
        assert_eq!(fmi2_set_fmu_state(b.c, ms), fmi2Error);
        assert!(b.last_error().contains("belongs to another instance"));
        assert_eq!(b.all_bits(), before);
        assert_eq!(fmi2_set_fmu_state(mc, st2), fmi2Error);
        assert_eq!(
            fmi2_serialized_fmu_state_size(mc, st2, &mut msize),
            fmi2Error
        );
        assert_eq!(fmi2_free_fmu_state(mc, &mut ms), fmi2OK);
        fmi2_free_instance(mc);
        assert_eq!(fmi2_free_fmu_state(b.c, &mut st2), fmi2OK);
        // A state saved before initialization restores an Instantiated instance.
        let c = Bus::new(&[], false);
        let mut fresh: fmi2FMUstate = null_mut();
        assert_eq!(fmi2_get_fmu_state(c.c, &mut fresh), fmi2OK);
        c.init();
        assert_eq!(fmi2_set_fmu_state(c.c, fresh), fmi2OK);
        assert_eq!(fmi2_enter_initialization_mode(c.c), fmi2OK);
        assert_eq!(fmi2_free_fmu_state(c.c, &mut fresh), fmi2OK);
    }
}

#[test]
fn non_finite_inputs_and_bad_steps_are_errors_that_change_nothing() {
    let b = Bus::new(GENERAL, true);
    b.run(0.0, 0.05, 0.01);
    let before = b.all_bits();
    for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for name in ["force[1]", "torque[3]"] {
            assert_eq!(b.set(name, x), fmi2Error);
            let msg = b.last_error();
            assert!(
                msg.starts_with("fmi2SetReal: ") && msg.contains(&format!("{name} = {x}")),
                "{msg}"
            );
        }
        // All or nothing: a good value next to a bad one is not taken either.
        let vrs = [b.vr("force[2]"), b.vr("torque[1]")];
        // SAFETY: live instance, two-element arrays.
        let s = unsafe { fmi2_set_real(b.c, vrs.as_ptr(), 2, [1.0, x].as_ptr()) };
        assert_eq!(s, fmi2Error);
        b.take_log();
    }
    assert_eq!(b.all_bits(), before);
    for (tc, h, what) in [
        (0.04, 0.01, "not the FMU's time"),
        (f64::NAN, 0.01, "not the FMU's time"),
        (0.05, 0.0, "must be finite and > 0"),
        (0.05, -1.0, "must be finite and > 0"),
        (0.05, f64::INFINITY, "must be finite and > 0"),
        (0.05, 1e300, "substeps"),
        (0.05, 1e-300, "does not advance"),
    ] {
        assert_eq!(b.step(tc, h), fmi2Error, "tc {tc} h {h}");
        let msg = b.last_error();
        assert!(
            msg.starts_with("fmi2DoStep: ") && msg.contains(what),
            "{msg}"
        );
    }
    assert_eq!(b.all_bits(), before);
    assert_eq!(b.step(0.05, 0.01), fmi2OK, "still usable");
}

#[test]
fn invalid_parameters_are_refused_at_initialization_by_name() {
    for (name, x, what) in [
        ("mass", -1.0, "mass"),
        ("inertia[2]", -900.0, "positive definite"),
        ("inertia[4]", 5000.0, "positive definite"),
        ("quaternion_start[1]", 0.0, "quaternion_start"),
    ] {
        let b = Bus::new(&[], false);
        if name == "quaternion_start[1]" {
            for i in 1..=4 {
                assert_eq!(b.set(&format!("quaternion_start[{i}]"), 0.0), fmi2OK);
            }
        }
        assert_eq!(b.set(name, x), fmi2OK);
        // SAFETY: live instance.
        unsafe {
            assert_eq!(fmi2_setup_experiment(b.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
            assert_eq!(fmi2_enter_initialization_mode(b.c), fmi2OK);
            assert_eq!(fmi2_exit_initialization_mode(b.c), fmi2Error);
        }
        let msg = b.last_error();
        assert!(
            msg.starts_with("fmi2ExitInitializationMode: ") && msg.contains(what),
            "{name}: {msg}"
        );
        // Corrected, the same instance initializes.
        let good = table().by_name(name).unwrap().start.unwrap();
        assert_eq!(b.set(name, good), fmi2OK);
        if name == "quaternion_start[1]" {
            assert_eq!(b.set("quaternion_start[1]", 2.0), fmi2OK);
        }
        // SAFETY: live instance.
        assert_eq!(unsafe { fmi2_exit_initialization_mode(b.c) }, fmi2OK);
        // A non-unit start attitude is normalized.
        assert!((b.attitude().quaternion().norm() - 1.0).abs() < 1e-15);
    }
}

#[test]
fn the_state_machine_and_the_variables_kinds_are_enforced() {
    let b = Bus::new(&[], false);
    assert_eq!(b.step(0.0, 0.01), fmi2Error);
    assert_eq!(
        b.last_error(),
        "fmi2DoStep: not allowed in state Instantiated"
    );
    let w = b.vr("omega[1]");
    let mut x = 0.0;
    let mut i = 0;
    // SAFETY: live instance, valid arrays.
    unsafe {
        assert_eq!(fmi2_get_real(b.c, &w, 1, &mut x), fmi2Error);
        assert!(b.last_error().contains("not allowed in state Instantiated"));
    }
    b.init();
    assert_eq!(b.set("mass", 10.0), fmi2Error);
    assert!(b.last_error().contains("mass is a fixed parameter"));
    assert_eq!(b.set("omega[1]", 1.0), fmi2Error);
    assert!(b.last_error().contains("cannot be set"));
    assert_eq!(b.get("mass"), 1000.0);
    let n = b.t.vars.len() as u32;
    // SAFETY: live instance, valid arrays.
    unsafe {
        assert_eq!(fmi2_get_real(b.c, &n, 1, &mut x), fmi2Error);
        assert!(
            b.last_error()
                .contains(&format!("no variable has value reference {n}"))
        );
        assert_eq!(fmi2_get_integer(b.c, &0, 1, &mut i), fmi2Error);
        assert!(b.last_error().contains("no Integer variable"));
        assert_eq!(fmi2_get_boolean(b.c, &0, 1, &mut i), fmi2Error);
        assert_eq!(fmi2_set_integer(b.c, &0, 1, &1), fmi2Error);
        assert_eq!(fmi2_get_integer(b.c, null(), 0, null_mut()), fmi2OK);
        assert_eq!(
            fmi2_get_real_output_derivatives(b.c, &w, 1, &1, &mut x),
            fmi2Error
        );
        assert_eq!(fmi2_terminate(b.c), fmi2OK);
        assert_eq!(fmi2_do_step(b.c, 0.0, 0.01, 1), fmi2Error);
        assert!(b.last_error().contains("state Terminated"));
        // Reset: back to Instantiated with the start values.
        assert_eq!(fmi2_reset(b.c), fmi2OK);
    }
    assert_eq!(b.set("mass", 10.0), fmi2OK);
    b.set3("torque", [1.0, 0.0, 0.0]);
    b.init();
    assert_eq!(b.vec3("alpha"), Vector3::new(1.0 / 800.0, 0.0, 0.0));
    // SAFETY: live instance.
    unsafe { assert_eq!(fmi2_reset(b.c), fmi2OK) };
    b.init();
    assert_eq!(b.get("mass"), 1000.0);
    assert_eq!(b.vec3("alpha"), Vector3::zeros());
}

#[test]
fn instantiate_checks_the_guid_and_the_binary_serves_the_bus_next_to_the_mechanisms() {
    let log: Box<Captured> = Box::default();
    let cb = callbacks(&log);
    let c = instantiate(
        &Api::rlib(),
        "{00000000-0000-0000-0000-000000000000}",
        Some(&cb),
    );
    assert!(c.is_null());
    let msg = log.lock().unwrap().pop().unwrap().2;
    assert!(
        msg.contains("does not match") && msg.contains(&guid()),
        "{msg}"
    );
    // Its GUID is none of the mechanisms'.
    for k in MechanismKind::ALL {
        assert_ne!(
            description::guid(&VariableTable::new(k.mechanism())),
            guid()
        );
    }
    let name = CString::new("x").unwrap();
    let g = CString::new(guid()).unwrap();
    // SAFETY: valid strings; the instance is freed.
    unsafe {
        let c = fmi2_instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            g.as_ptr(),
            c"file:///tmp/bus".as_ptr(),
            null(),
            0,
            0,
        );
        assert!(!c.is_null());
        fmi2_free_instance(c);
    }
}

#[test]
fn eight_instances_on_eight_threads_match_one_by_one() {
    let one = || {
        let b = Bus::new(GENERAL, true);
        run_bits(&b, 0, 50)
    };
    let sequential: Vec<Vec<u64>> = (0..8).map(|_| one()).collect();
    let threads: Vec<_> = (0..8).map(|_| std::thread::spawn(one)).collect();
    for (h, s) in threads.into_iter().zip(&sequential) {
        assert_eq!(&h.join().unwrap(), s);
    }
}

#[cfg(feature = "panic-injection")]
#[test]
fn an_injected_panic_is_fatal_for_that_bus_instance_only() {
    let g = CString::new(guid()).unwrap();
    let name = CString::new("panic-injection").unwrap();
    let log: Box<Captured> = Box::default();
    let cb = callbacks(&log);
    let other = Bus::new(&[], true);
    // SAFETY: valid arguments; the instance is freed once.
    unsafe {
        let c = fmi2_instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            g.as_ptr(),
            null(),
            &cb,
            0,
            0,
        );
        assert_eq!(fmi2_setup_experiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2_enter_initialization_mode(c), fmi2OK);
        assert_eq!(fmi2_exit_initialization_mode(c), fmi2OK);
        assert_eq!(fmi2_do_step(c, 0.0, 0.01, 1), fmi2Fatal);
        let msg = log.lock().unwrap().pop().unwrap();
        assert_eq!(msg.0, fmi2Fatal);
        assert!(msg.2.contains("panic injected for testing"));
        assert_eq!(fmi2_reset(c), fmi2Error);
        fmi2_free_instance(c);
    }
    assert_eq!(other.step(0.0, 0.01), fmi2OK);
}

/// The packaged binary: same results as the rlib, and with its resources it serves only the bus.
#[test]
fn packaged_bus_fmu_matches_the_rlib_and_serves_only_the_bus() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let fmu = root.join("target/fmu/SpacecraftBus.fmu");
    if !fmu.exists() {
        println!(
            "note: {} not packaged (run `cargo xtask fmu`); skipping",
            fmu.display()
        );
        return;
    }
    let mut zip = zip::ZipArchive::new(std::fs::File::open(&fmu).unwrap()).unwrap();
    let mut xml = String::new();
    zip.by_name("modelDescription.xml")
        .unwrap()
        .read_to_string(&mut xml)
        .unwrap();
    assert_eq!(
        xml,
        description::render(&table()),
        "stale: re-run cargo xtask fmu"
    );
    let dir = std::env::temp_dir().join(format!("screwfmu-packaged-bus-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let so = dir.join("SpacecraftBus.so");
    let mut bin = Vec::new();
    zip.by_name("binaries/linux64/SpacecraftBus.so")
        .unwrap()
        .read_to_end(&mut bin)
        .unwrap();
    std::fs::write(&so, bin).unwrap();
    // SAFETY: loading our own FMU binary, whose initializers are Rust's (no side effects).
    let lib = unsafe { libloading::Library::new(&so) }.unwrap();
    let api = Api::load(&lib).unwrap();
    let t = table();
    let outputs: Vec<u32> = t
        .vars
        .iter()
        .filter(|v| v.causality == screwfmu::variables::Causality::Output)
        .map(|v| v.vr)
        .collect();
    let run = |api: &Api| {
        let c = instantiate(api, &guid(), None);
        assert!(!c.is_null());
        let mut rows = Vec::new();
        // SAFETY: live instance, arrays sized as passed; freed once.
        unsafe {
            for (n, x) in GENERAL {
                let vr = t.by_name(n).unwrap().vr;
                assert_eq!((api.set_real)(c, &vr, 1, x), fmi2OK);
            }
            assert_eq!((api.setup_experiment)(c, 0, 0.0, 0.0, 1, 1.0), fmi2OK);
            assert_eq!((api.enter_init)(c), fmi2OK);
            assert_eq!((api.exit_init)(c), fmi2OK);
            for k in 0..100 {
                let tc = k as f64 * 0.01;
                let mut v = vec![0.0; outputs.len()];
                assert_eq!((api.do_step)(c, tc, 0.01, 1), fmi2OK);
                assert_eq!(
                    (api.get_real)(c, outputs.as_ptr(), outputs.len(), v.as_mut_ptr()),
                    fmi2OK
                );
                rows.push(v);
            }
            (api.free_instance)(c);
        }
        rows
    };
    let packaged = run(&api);
    let rlib = run(&Api::rlib());
    for (a, b) in packaged.iter().flatten().zip(rlib.iter().flatten()) {
        // Same arithmetic compiled in release instead of the test profile: only rounding.
        assert!(close(*a, *b, 1e-12), "{a} vs {b}");
    }
    // With its resources (resources/model.toml names the bus) it refuses the mechanisms.
    let uri = packaged_resources(&mut zip, &dir);
    for k in MechanismKind::ALL {
        let g = description::guid(&VariableTable::new(k.mechanism()));
        assert!(
            instantiate_at(&api, &g, Some(&uri)).is_null(),
            "accepted {g}"
        );
    }
    drop(lib);
    // The mechanism FMUs, with their resources, refuse the bus's GUID.
    for k in MechanismKind::ALL {
        let id = k.mechanism().model_identifier.clone();
        let path = root.join(format!("target/fmu/{id}.fmu"));
        let Ok(f) = std::fs::File::open(&path) else {
            continue;
        };
        let mut z = zip::ZipArchive::new(f).unwrap();
        let mut bin = Vec::new();
        z.by_name(&format!("binaries/linux64/{id}.so"))
            .unwrap()
            .read_to_end(&mut bin)
            .unwrap();
        let so = dir.join(format!("{id}.so"));
        std::fs::write(&so, bin).unwrap();
        // SAFETY: as above.
        let lib = unsafe { libloading::Library::new(&so) }.unwrap();
        let api = Api::load(&lib).unwrap();
        let mdir = dir.join(&id);
        let uri = packaged_resources(&mut z, &mdir);
        assert!(instantiate_at(&api, &guid(), Some(&uri)).is_null(), "{id}");
    }
    let _ = std::fs::remove_dir_all(dir);
}

// ---------------------------------------------------------------------------------------
// The rigid load of `load.mass`, `load.com`, `load.inertia` (state-effector coupling).

/// One 6×6 Cholesky solve against the single body's 3×3 inverse, both backward stable: they
/// agree to ~κ ε, κ ≈ 4.5 the condition number of bus + load about O (tests/it/bus.rs
/// prints it), so ~1e-15 (measured there ≤ 8.4e-16); 1e-14 leaves a factor of ten for the
/// sums that build the right-hand sides and the element-wise input of the tensors.
const LOAD_ROUNDING_TOL: f64 = 1e-14;

/// A rigid load: 300 kg, centre of mass (0.4, 0.3, 2.5) m from the attachment point, an
/// inertia about its centre of mass with products of inertia. Returns (m, c, I about O).
fn rigid_load() -> (f64, Vector3<f64>, Matrix3<f64>) {
    let (m, c) = (300.0, Vector3::new(0.4, 0.3, 2.5));
    let i_c = Matrix3::new(400.0, -20.0, 10.0, -20.0, 350.0, 30.0, 10.0, 30.0, 500.0);
    (m, c, i_c + shift(m, &c))
}

fn shift(m: f64, c: &Vector3<f64>) -> Matrix3<f64> {
    (Matrix3::identity() * c.norm_squared() - c * c.transpose()) * m
}

/// Tensor elements I_xx, I_yy, I_zz, I_xy, I_yz, I_zx.
fn elements(i: &Matrix3<f64>) -> [f64; 6] {
    [i.m11, i.m22, i.m33, i.m12, i.m23, i.m31]
}

/// `params` with `name[1..]` replaced by `values` (appended: the last set wins).
fn with(params: &[(&str, f64)], name: &str, values: &[f64]) -> Vec<(String, f64)> {
    let mut p: Vec<(String, f64)> = params.iter().map(|(n, x)| (n.to_string(), *x)).collect();
    for (i, x) in values.iter().enumerate() {
        let n = if values.len() == 1 {
            name.to_string()
        } else {
            format!("{name}[{}]", i + 1)
        };
        p.push((n, *x));
    }
    p
}

fn borrow(p: &[(String, f64)]) -> Vec<(&str, f64)> {
    p.iter().map(|(n, x)| (n.as_str(), *x)).collect()
}

/// GENERAL's bus with the rigid load's `load.*` inputs set.
fn loaded(params: &[(&str, f64)]) -> Vec<(String, f64)> {
    let (m, c, i) = rigid_load();
    let p = with(params, "load.mass", &[m]);
    let p = with(&borrow(&p), "load.com", c.as_slice());
    with(&borrow(&p), "load.inertia", &elements(&i))
}

/// GENERAL's bus and the rigid load as one bus: combined mass, inertia about the combined
/// centre of mass, attachment point relative to it (parallel axes), the same start motion
/// and inputs (without `load.*`).
fn combined(params: &[(&str, f64)]) -> Vec<(String, f64)> {
    let p = screwfmu::variables::bus::bus_params(&{
        let t = table();
        let mut v = t.default_params();
        for (n, x) in params {
            if let Some(screwfmu::variables::bus::BusRole::Param(k)) = t.by_name(n).map(|v| v.role)
            {
                v[k] = *x;
            }
        }
        v
    });
    let (ml, cl, il) = rigid_load();
    let m = p.mass + ml;
    let r = -p.attach;
    let c = (r * p.mass + cl * ml) / m;
    let i = p.inertia + shift(p.mass, &(r - c)) + (il - shift(ml, &cl)) + shift(ml, &(cl - c));
    let q = with(params, "mass", &[m]);
    let q = with(&borrow(&q), "inertia", &elements(&i));
    with(&borrow(&q), "attach", (-c).as_slice())
}

/// The rigid load's bias wrench on the bus at angular velocity `w` (B): its wrench at zero
/// bus acceleration, `(−m ω × (ω × c), −ω × I_O ω)`.
fn load_bias(w: &Vector3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let (m, c, i) = rigid_load();
    (-(w.cross(&w.cross(&c)) * m), -w.cross(&(i * w)))
}

fn ext_wrench() -> (Vector3<f64>, Vector3<f64>) {
    let g = |n: &str| GENERAL.iter().find(|x| x.0 == n).unwrap().1;
    (
        Vector3::new(g("force[1]"), g("force[2]"), g("force[3]")),
        Vector3::new(g("torque[1]"), g("torque[2]"), g("torque[3]")),
    )
}

#[test]
fn at_rest_a_rigid_load_gives_the_alpha_and_accel_of_one_bus_with_the_combined_mass_properties() {
    let rest = with(GENERAL, "omega_start", &[0.0, 0.0, 0.0]);
    let b = Bus::new(&borrow(&loaded(&borrow(&rest))), true);
    let one = Bus::new(&borrow(&combined(&borrow(&rest))), true);
    // At initialization (the start inputs: GENERAL's force and torque, the load).
    let (a, a1) = (b.vec3("alpha"), one.vec3("alpha"));
    let (o, o1) = (b.vec3("accel"), one.vec3("accel"));
    let (ea, eo) = ((a - a1).norm() / a1.norm(), (o - o1).norm() / o1.norm());
    assert!(
        ea <= LOAD_ROUNDING_TOL && eo <= LOAD_ROUNDING_TOL,
        "{ea:e} {eo:e}"
    );
    // Not vacuous: the bus without the load is far off.
    let bare = Bus::new(&borrow(&rest), true);
    assert!((bare.vec3("alpha") - a1).norm() > 0.1 * a1.norm());
    // The step's force and torque; and a new load shows after the next step only.
    b.set3("torque", [0.0, 3.0, 0.0]);
    b.set3("force", [0.0, 0.0, 0.0]);
    one.set3("torque", [0.0, 3.0, 0.0]);
    one.set3("force", [0.0, 0.0, 0.0]);
    assert_eq!(b.vec3("alpha"), a);
    // SAFETY: live instances.
    unsafe {
        assert_eq!(fmi2_reset(b.c), fmi2OK);
        assert_eq!(fmi2_reset(one.c), fmi2OK);
    }
    for (x, p) in [
        (&b, loaded(&borrow(&rest))),
        (&one, combined(&borrow(&rest))),
    ] {
        for (n, v) in &p {
            assert_eq!(x.set(n, *v), fmi2OK);
        }
        x.set3("force", [0.0, 0.0, 0.0]);
        x.set3("torque", [0.0, 3.0, 0.0]);
        x.init();
    }
    let (a, a1) = (b.vec3("alpha"), one.vec3("alpha"));
    let (o, o1) = (b.vec3("accel"), one.vec3("accel"));
    assert!((a - a1).norm() <= LOAD_ROUNDING_TOL * a1.norm(), "{a} {a1}");
    assert!((o - o1).norm() <= LOAD_ROUNDING_TOL * o1.norm(), "{o} {o1}");
}

#[test]
fn a_tumbling_bus_fed_the_loads_bias_wrench_each_step_converges_to_the_one_body_at_first_order() {
    // GENERAL (tumbling, tilted, force and torque) with the rigid load's mass properties in
    // load.*, force/torque = GENERAL's + the load's bias wrench at the bus's ω, computed
    // here at each communication point and held over the step; against one bus with the
    // combined mass properties and GENERAL's force and torque. The held bias lags ω by up to
    // h: the error at T is O(h).
    let t_end = 2.0;
    let (fe, te) = ext_wrench();
    let mut rows = Vec::new();
    for n in [50usize, 100, 200, 400] {
        let h = t_end / n as f64;
        let b = Bus::new(&borrow(&loaded(GENERAL)), true);
        let one = Bus::new(&borrow(&combined(GENERAL)), true);
        // The combined centre of mass starts at rest in `one`, while in `b` the bus's does:
        // the attachment point's velocities differ by the constant velocity of the combined
        // centre of mass in `b`, its positions by that times t plus the start offset.
        let dv = b.vec3("attach.velocity") - one.vec3("attach.velocity");
        let dp = b.vec3("attach.position") - one.vec3("attach.position");
        for k in 0..n {
            let (fb, tb) = load_bias(&b.vec3("omega"));
            b.set3("force", (fe + fb).into());
            b.set3("torque", (te + tb).into());
            let tc = k as f64 * h;
            let next = if k + 1 == n {
                t_end
            } else {
                (k + 1) as f64 * h
            };
            assert_eq!(b.step(tc, next - tc), fmi2OK);
            assert_eq!(one.step(tc, next - tc), fmi2OK);
        }
        let w1 = one.vec3("omega");
        let e_w = (b.vec3("omega") - w1).norm() / w1.norm();
        let e_q = b.attitude().angle_to(&one.attitude());
        let v1 = one.vec3("attach.velocity");
        let e_v = (b.vec3("attach.velocity") - dv - v1).norm() / v1.norm();
        let p1 = one.vec3("attach.position");
        let e_p = (b.vec3("attach.position") - dp - dv * t_end - p1).norm() / p1.norm();
        rows.push([h, e_w, e_q, e_v, e_p]);
    }
    println!(
        "h [s]     |Δω|/|ω|   attitude [rad]  |Δv_O|/|v_O|  |Δr_O|/|r_O|   (at t = {t_end} s)"
    );
    for r in &rows {
        println!(
            "{:.4}   {:.3e}   {:.3e}       {:.3e}     {:.3e}",
            r[0], r[1], r[2], r[3], r[4]
        );
    }
    for k in 1..rows.len() {
        for j in 1..5 {
            // First order: halving h halves each error (2 within ±15 %: the O(h²) remainder
            // at these steps).
            let ratio = rows[k - 1][j] / rows[k][j];
            assert!(
                (1.7..=2.3).contains(&ratio),
                "column {j} ratio {ratio}: {rows:?}"
            );
        }
    }
    // Small at 5 ms: ω to 2e-4 relative.
    assert!(rows[3][1] < 2e-4, "{rows:?}");
}

#[test]
fn with_the_load_inputs_at_zero_the_bus_is_bit_for_bit_the_one_without_them() {
    let names: Vec<String> = std::iter::once("load.mass".to_string())
        .chain((1..=3).map(|i| format!("load.com[{i}]")))
        .chain((1..=6).map(|i| format!("load.inertia[{i}]")))
        .collect();
    let never = Bus::new(GENERAL, true);
    let zero = Bus::new(GENERAL, true);
    for n in &names {
        assert_eq!(zero.set(n, 0.0), fmi2OK);
    }
    assert_eq!(never.all_bits(), zero.all_bits());
    let a = run_bits(&never, 0, 60);
    let mut b = Vec::new();
    for k in 0..60 {
        for n in &names {
            assert_eq!(zero.set(n, 0.0), fmi2OK);
        }
        b.extend(run_bits(&zero, k, 1));
    }
    assert_eq!(a, b);
    // Not vacuous: a load changes the run.
    let l = Bus::new(&borrow(&loaded(GENERAL)), true);
    assert_ne!(run_bits(&l, 0, 60), a);
}

#[test]
fn bad_load_inputs_are_errors_that_change_nothing() {
    let b = Bus::new(&borrow(&loaded(GENERAL)), true);
    b.run(0.0, 0.05, 0.01);
    let before = b.all_bits();
    for (name, x, what) in [
        ("load.mass", -1.0, "load.mass = -1 is below its minimum 0"),
        ("load.mass", f64::NAN, "load.mass = NaN is not finite"),
        (
            "load.com[2]",
            f64::INFINITY,
            "load.com[2] = inf is not finite",
        ),
        (
            "load.inertia[5]",
            f64::NAN,
            "load.inertia[5] = NaN is not finite",
        ),
    ] {
        assert_eq!(b.set(name, x), fmi2Error, "{name}");
        let msg = b.last_error();
        assert!(
            msg.starts_with("fmi2SetReal: ") && msg.contains(what),
            "{msg}"
        );
    }
    assert_eq!(b.all_bits(), before);
    // Bus + load not positive definite: the step refuses, with the reason, and changes
    // nothing (the input stays set: it can be corrected).
    for (name, x) in [("load.inertia[1]", -5000.0), ("load.inertia[4]", 6000.0)] {
        let good = b.get(name);
        assert_eq!(b.set(name, x), fmi2OK);
        let set = b.all_bits();
        assert_eq!(b.step(0.05, 0.01), fmi2Error, "{name}");
        let msg = b.last_error();
        assert!(
            msg.starts_with("fmi2DoStep: ")
                && msg.contains("not positive definite")
                && msg.contains("load mass 300 kg"),
            "{msg}"
        );
        assert_eq!(b.all_bits(), set, "{name}");
        assert_eq!(b.set(name, good), fmi2OK);
        assert_eq!(b.all_bits(), before);
    }
    assert_eq!(b.step(0.05, 0.01), fmi2OK, "still usable");
    // At initialization: refused by fmi2ExitInitializationMode (and an output read).
    let c = Bus::new(&[("load.inertia[2]", -2e4)], false);
    // SAFETY: live instance.
    unsafe {
        assert_eq!(fmi2_setup_experiment(c.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2_enter_initialization_mode(c.c), fmi2OK);
        let vr = c.vr("alpha[1]");
        let mut x = 0.0;
        assert_eq!(fmi2_get_real(c.c, &vr, 1, &mut x), fmi2Error);
        assert!(c.last_error().contains("not positive definite"));
        assert_eq!(fmi2_exit_initialization_mode(c.c), fmi2Error);
        let msg = c.last_error();
        assert!(
            msg.starts_with("fmi2ExitInitializationMode: ") && msg.contains("load"),
            "{msg}"
        );
        assert_eq!(c.set("load.inertia[2]", 0.0), fmi2OK);
        assert_eq!(fmi2_exit_initialization_mode(c.c), fmi2OK);
    }
}

#[test]
fn fmu_states_carry_the_load_inputs_and_the_held_load() {
    let a = Bus::new(&borrow(&loaded(GENERAL)), true);
    let drive = |b: &Bus, from: usize, n: usize| {
        let mut bits = Vec::new();
        for k in from..from + n {
            let s = (k as f64 * 0.3).sin();
            b.set3("load.com", [0.4, 0.3 + 0.1 * s, 2.5]);
            assert_eq!(b.set("load.mass", 300.0 + 50.0 * s), fmi2OK);
            let (fb, tb) = load_bias(&b.vec3("omega"));
            b.set3("force", fb.into());
            b.set3("torque", tb.into());
            let t = k as f64 * 0.01;
            assert_eq!(b.step(t, (k + 1) as f64 * 0.01 - t), fmi2OK);
            bits.extend(b.all_bits());
        }
        bits
    };
    drive(&a, 0, 10);
    let mut st: fmi2FMUstate = null_mut();
    let mut size = 0usize;
    // SAFETY: live instances; buffers sized as reported; states freed once.
    unsafe {
        assert_eq!(fmi2_get_fmu_state(a.c, &mut st), fmi2OK);
        // The held load shows in alpha: a restored state must bring it back.
        let saved = a.all_bits();
        assert_eq!(fmi2_serialized_fmu_state_size(a.c, st, &mut size), fmi2OK);
        let mut buf = vec![0 as fmi2Byte; size];
        assert_eq!(
            fmi2_serialize_fmu_state(a.c, st, buf.as_mut_ptr(), size),
            fmi2OK
        );
        let expected = drive(&a, 10, 20);
        assert_eq!(fmi2_set_fmu_state(a.c, st), fmi2OK);
        assert_eq!(a.all_bits(), saved);
        assert_eq!(drive(&a, 10, 20), expected);
        let fresh = Bus::new(&[], false);
        let mut st2: fmi2FMUstate = null_mut();
        assert_eq!(
            fmi2_de_serialize_fmu_state(fresh.c, buf.as_ptr(), size, &mut st2),
            fmi2OK
        );
        assert_eq!(fmi2_set_fmu_state(fresh.c, st2), fmi2OK);
        assert_eq!(fresh.all_bits(), saved);
        assert_eq!(drive(&fresh, 10, 20), expected);
        assert_eq!(fmi2_free_fmu_state(fresh.c, &mut st2), fmi2OK);
        assert_eq!(fmi2_free_fmu_state(a.c, &mut st), fmi2OK);
    }
}
