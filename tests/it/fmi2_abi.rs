//! The FMI 2.0 C ABI of the rlib: state machine, bad input, logging, FMU states, threads.
//! Everything goes through the exported `extern "C"` functions, as an importer calls them.

use crate::fmi2_support::*;
use screwfmu::fmi2::description;
use screwfmu::fmi2::exports::*;
use screwfmu::fmi2::ffi::*;
use screwfmu::sim::MechanismKind;
use screwfmu::variables::VariableTable;
use std::ffi::CString;
use std::ptr::{null, null_mut};

fn table() -> VariableTable {
    VariableTable::new(MechanismKind::TripleSle.mechanism())
}

fn vr(t: &VariableTable, name: &str) -> u32 {
    t.by_name(name).unwrap().vr
}

/// An instance with a capturing logger, in StepComplete at t = 0 with the default inputs.
struct Fixture {
    c: fmi2Component,
    log: Box<Captured>,
    _cb: Box<fmi2CallbackFunctions>,
    t: VariableTable,
}

impl Fixture {
    fn new(init: bool) -> Self {
        let log: Box<Captured> = Box::default();
        let cb = Box::new(callbacks(&log));
        let t = table();
        let c = instantiate(&Api::rlib(), &description::guid(&t), Some(&cb));
        assert!(!c.is_null());
        let f = Self { c, log, _cb: cb, t };
        if init {
            // SAFETY: live instance.
            unsafe {
                assert_eq!(fmi2_setup_experiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
                assert_eq!(fmi2_enter_initialization_mode(c), fmi2OK);
                assert_eq!(fmi2_exit_initialization_mode(c), fmi2OK);
            }
        }
        f
    }
    fn set(&self, name: &str, x: f64) -> fmi2Status {
        let v = vr(&self.t, name);
        // SAFETY: live instance, one-element arrays.
        unsafe { fmi2_set_real(self.c, &v, 1, &x) }
    }
    fn get(&self, name: &str) -> f64 {
        let v = vr(&self.t, name);
        let mut x = f64::NAN;
        // SAFETY: live instance, one-element arrays.
        assert_eq!(unsafe { fmi2_get_real(self.c, &v, 1, &mut x) }, fmi2OK);
        x
    }
    fn step(&self, tc: f64, h: f64) -> fmi2Status {
        // SAFETY: live instance.
        unsafe { fmi2_do_step(self.c, tc, h, fmi2True) }
    }
    /// The messages logged since the last call, and clears them.
    fn take_log(&self) -> Vec<(i32, String, String)> {
        std::mem::take(&mut *self.log.lock().unwrap())
    }
    fn last_error(&self) -> String {
        let log = self.take_log();
        let e = log
            .iter()
            .rev()
            .find(|l| l.0 == fmi2Error || l.0 == fmi2Fatal);
        e.map(|l| l.2.clone())
            .unwrap_or_else(|| panic!("no error logged: {log:?}"))
    }
}

impl Drop for Fixture {
    fn drop(&mut self) {
        // SAFETY: freed once.
        unsafe { fmi2_free_instance(self.c) };
    }
}

#[test]
fn steps_land_exactly_on_tc_plus_h_and_report_the_time() {
    let f = Fixture::new(true);
    let mut t = 0.0;
    for h in [0.01, 0.003, 0.1, 1e-9] {
        assert_eq!(f.step(t, h), fmi2OK);
        t += h;
        let mut last = f64::NAN;
        // SAFETY: live instance, valid out pointer.
        let s = unsafe { fmi2_get_real_status(f.c, fmi2LastSuccessfulTime, &mut last) };
        assert_eq!(s, fmi2OK);
        assert_eq!(last.to_bits(), t.to_bits());
    }
    let mut term = 7;
    // SAFETY: as above.
    let s = unsafe { fmi2_get_boolean_status(f.c, fmi2Terminated, &mut term) };
    assert_eq!(s, fmi2OK);
    assert_eq!(term, fmi2False);
    // SAFETY: as above.
    let s = unsafe { fmi2_get_status(f.c, fmi2DoStepStatus, &mut term) };
    assert_eq!(s, fmi2Discard);
}

#[test]
fn bad_steps_are_errors_with_a_message_and_change_nothing() {
    let f = Fixture::new(true);
    assert_eq!(f.step(0.0, 0.01), fmi2OK);
    let angle = f.get("angle");
    for (tc, h, what) in [
        (0.02, 0.01, "not the FMU's time"),
        (f64::NAN, 0.01, "not the FMU's time"),
        (f64::INFINITY, 0.01, "not the FMU's time"),
        (0.01, 0.0, "must be finite and > 0"),
        (0.01, -0.01, "must be finite and > 0"),
        (0.01, f64::NAN, "must be finite and > 0"),
        (0.01, f64::INFINITY, "must be finite and > 0"),
        (0.01, 1e300, "outside the admissible range"),
        (0.01, 1e-300, "does not advance"),
    ] {
        assert_eq!(f.step(tc, h), fmi2Error, "tc {tc} h {h}");
        let msg = f.last_error();
        assert!(
            msg.starts_with("fmi2DoStep: ") && msg.contains(what),
            "{msg}"
        );
    }
    assert_eq!(f.get("angle").to_bits(), angle.to_bits());
    assert_eq!(f.step(0.01, 0.01), fmi2OK, "the instance stays usable");
}

#[test]
fn non_finite_and_out_of_range_inputs_are_rejected() {
    let f = Fixture::new(true);
    for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(f.set("angle_in", x), fmi2Error);
        assert!(f.last_error().contains("is not finite"));
        assert_eq!(f.set("speed_in", x), fmi2Error);
        f.take_log();
    }
    for bad in [2.0, -0.1, 0.0, std::f64::consts::FRAC_PI_2] {
        assert_eq!(f.set("angle_in", bad), fmi2OK);
        assert_eq!(f.step(0.0, 0.01), fmi2Error);
        let msg = f.last_error();
        assert!(
            msg.contains(&format!("angle_in = {bad}")) && msg.contains("(0, 1.5707963267948966)"),
            "{msg}"
        );
    }
    // A command that leaves the range within the step.
    assert_eq!(f.set("angle_in", 1.5), fmi2OK);
    assert_eq!(f.set("speed_in", 10.0), fmi2OK);
    assert_eq!(f.step(0.0, 0.01), fmi2Error);
    assert!(f.last_error().contains("outside the admissible range"));
    assert_eq!(f.set("angle_in", 0.5), fmi2OK);
    assert_eq!(f.step(0.0, 0.01), fmi2OK);
}

#[test]
fn illegal_calls_name_the_function_and_the_state() {
    let f = Fixture::new(false);
    assert_eq!(f.step(0.0, 0.01), fmi2Error);
    assert_eq!(
        f.last_error(),
        "fmi2DoStep: not allowed in state Instantiated"
    );
    let mut x = 0.0;
    let v = vr(&f.t, "angle");
    // SAFETY: live instance.
    unsafe {
        assert_eq!(fmi2_get_real(f.c, &v, 1, &mut x), fmi2Error);
        assert!(
            f.last_error()
                .contains("fmi2GetReal: not allowed in state Instantiated")
        );
        assert_eq!(fmi2_exit_initialization_mode(f.c), fmi2Error);
        assert_eq!(fmi2_cancel_step(f.c), fmi2Error);
        assert_eq!(fmi2_setup_experiment(f.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2_enter_initialization_mode(f.c), fmi2OK);
        assert_eq!(fmi2_exit_initialization_mode(f.c), fmi2OK);
        assert_eq!(fmi2_terminate(f.c), fmi2OK);
        assert_eq!(fmi2_do_step(f.c, 0.0, 0.01, 1), fmi2Error);
        assert!(f.last_error().contains("state Terminated"));
        assert_eq!(fmi2_reset(f.c), fmi2OK);
        assert_eq!(fmi2_setup_experiment(f.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
    }
}

#[test]
fn fixed_parameters_only_before_initialization_and_outputs_never() {
    let f = Fixture::new(true);
    assert_eq!(f.set("l", 1.0), fmi2Error);
    assert!(f.last_error().contains("l is a fixed parameter"));
    assert_eq!(f.set("angle", 0.3), fmi2Error);
    assert!(f.last_error().contains("cannot be set"));
    let dm = vr(&f.t, "driveMode");
    // SAFETY: live instance.
    assert_eq!(unsafe { fmi2_set_integer(f.c, &dm, 1, &1) }, fmi2Error);
    assert_eq!(f.get("l"), 2.0);
}

#[test]
fn unknown_value_references_and_types_are_errors() {
    let f = Fixture::new(true);
    let mut x = 0.0;
    let mut i = 0;
    let n = f.t.vars.len() as u32;
    let dof = vr(&f.t, "dof");
    // SAFETY: live instance.
    unsafe {
        assert_eq!(fmi2_get_real(f.c, &n, 1, &mut x), fmi2Error);
        assert!(
            f.last_error()
                .contains(&format!("no variable has value reference {n}"))
        );
        assert_eq!(fmi2_get_real(f.c, &dof, 1, &mut x), fmi2Error);
        assert!(f.last_error().contains("dof"));
        assert_eq!(fmi2_get_boolean(f.c, &0, 1, &mut i), fmi2Error);
        assert!(
            f.last_error()
                .contains("driveMode of type Integer, not Boolean")
        );
        assert_eq!(fmi2_get_real(f.c, null(), 1, &mut x), fmi2Error);
        assert!(f.last_error().contains("vr[] is NULL"));
        assert_eq!(fmi2_get_real(f.c, null(), 0, null_mut()), fmi2OK);
        assert_eq!(fmi2_get_integer(f.c, &dof, 1, &mut i), fmi2OK);
    }
    assert_eq!(i, 1, "dof of the triple-SLE");
}

#[test]
fn instantiate_checks_guid_and_type_and_tolerates_null_callbacks_and_uris() {
    let t = table();
    let guid = CString::new(description::guid(&t)).unwrap();
    let name = CString::new("x").unwrap();
    let log: Box<Captured> = Box::default();
    let cb = callbacks(&log);
    // SAFETY: valid strings and callbacks; returned instances are freed.
    unsafe {
        let bad = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
        assert!(
            fmi2_instantiate(
                name.as_ptr(),
                fmi2CoSimulation,
                bad.as_ptr(),
                null(),
                &cb,
                0,
                0
            )
            .is_null()
        );
        let msg = log.lock().unwrap().pop().unwrap().2;
        assert!(
            msg.contains("does not match") && msg.contains(guid.to_str().unwrap()),
            "{msg}"
        );
        assert!(
            fmi2_instantiate(
                name.as_ptr(),
                fmi2ModelExchange,
                guid.as_ptr(),
                null(),
                &cb,
                0,
                0
            )
            .is_null()
        );
        assert!(
            log.lock()
                .unwrap()
                .pop()
                .unwrap()
                .2
                .contains("co-simulation")
        );
        assert!(
            fmi2_instantiate(
                name.as_ptr(),
                fmi2CoSimulation,
                null(),
                null(),
                null(),
                0,
                0
            )
            .is_null()
        );
        for uri in [
            "file:///tmp/r%C3%A9s%20x/",
            "file:/tmp/r",
            "file://localhost/tmp/r",
            "http://x",
            "",
        ] {
            let u = CString::new(uri).unwrap();
            let c = fmi2_instantiate(
                name.as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                u.as_ptr(),
                null(),
                0,
                1,
            );
            assert!(!c.is_null(), "{uri}");
            assert_eq!(fmi2_setup_experiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
            fmi2_free_instance(c);
        }
        // The instance keeps copies: the caller's strings may go away.
        let c = {
            let n2 = CString::new("temporary").unwrap();
            let g2 = guid.clone();
            fmi2_instantiate(
                n2.as_ptr(),
                fmi2CoSimulation,
                g2.as_ptr(),
                null(),
                &cb,
                0,
                1,
            )
        };
        assert_eq!(fmi2_do_step(c, 0.0, 1.0, 1), fmi2Error);
        let (_, _, msg) = log.lock().unwrap().pop().unwrap();
        assert!(msg.contains("fmi2DoStep"));
        fmi2_free_instance(c);
        fmi2_free_instance(null_mut());
    }
}

#[test]
fn debug_logging_switches_categories() {
    let f = Fixture::new(false);
    let events = CString::new("logEvents").unwrap();
    let unknown = CString::new("logNothing").unwrap();
    // SAFETY: live instance, valid category arrays.
    unsafe {
        // All on, then logEvents off: initialization's mobility event is not logged.
        assert_eq!(fmi2_set_debug_logging(f.c, 1, 0, null()), fmi2OK);
        assert_eq!(fmi2_set_debug_logging(f.c, 0, 1, &events.as_ptr()), fmi2OK);
        assert_eq!(fmi2_setup_experiment(f.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2_enter_initialization_mode(f.c), fmi2OK);
        assert_eq!(fmi2_exit_initialization_mode(f.c), fmi2OK);
        assert!(
            !f.take_log().iter().any(|l| l.1 == "logEvents"),
            "logEvents was switched off"
        );
        assert_eq!(fmi2_reset(f.c), fmi2OK);
        assert_eq!(fmi2_set_debug_logging(f.c, 1, 0, null()), fmi2OK);
        assert_eq!(
            fmi2_set_debug_logging(f.c, 1, 1, &unknown.as_ptr()),
            fmi2Error
        );
        assert!(
            f.last_error()
                .contains("unknown log category \"logNothing\"")
        );
        assert_eq!(fmi2_setup_experiment(f.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2_enter_initialization_mode(f.c), fmi2OK);
        assert_eq!(fmi2_exit_initialization_mode(f.c), fmi2OK);
    }
    let log = f.take_log();
    assert!(
        log.iter()
            .any(|l| l.1 == "logEvents" && l.2.contains("screw rank 14, dof 1")),
        "{log:?}"
    );
    // Text with % is passed as an argument, never as the format (the logger asserts "%s").
    let bad = CString::new("%s%n%d").unwrap();
    // SAFETY: as above.
    let s = unsafe { fmi2_set_debug_logging(f.c, 1, 1, &bad.as_ptr()) };
    assert_eq!(s, fmi2Error);
    assert!(f.last_error().contains("\"%s%n%d\""));
}

/// Errors and fatal errors reach the logger whatever `fmi2SetDebugLogging` says: fmpy (without
/// `debug_logging`) and FMI++ call `fmi2SetDebugLogging(c, fmi2False, 0, NULL)` right after
/// instantiating, and a user must still see why a call failed. Switching the error category
/// off by name does not silence it either; the debug category does go quiet.
#[test]
fn errors_are_logged_with_debug_logging_off() {
    let f = Fixture::new(false);
    let errors = CString::new("logStatusError").unwrap();
    let dm = vr(&f.t, "driveMode");
    // SAFETY: live instance, valid category arrays and one-element value arrays.
    unsafe {
        // As a host with logging on at instantiation and fmpy's call after it.
        assert_eq!(fmi2_set_debug_logging(f.c, fmi2True, 0, null()), fmi2OK);
        assert_eq!(fmi2_set_debug_logging(f.c, fmi2False, 0, null()), fmi2OK);
        assert_eq!(fmi2_set_integer(f.c, &dm, 1, &2), fmi2Error);
        let log = f.take_log();
        assert_eq!(log.len(), 1, "{log:?}");
        assert_eq!(log[0].0, fmi2Error);
        assert_eq!(log[0].1, "logStatusError");
        assert!(log[0].2.contains("driveMode = 2 must be 0 or 1"), "{log:?}");
        assert_eq!(
            fmi2_set_debug_logging(f.c, fmi2False, 1, &errors.as_ptr()),
            fmi2OK
        );
        // A step before initialization: refused by the state mask, and said so.
        assert_eq!(f.step(0.0, 1.0), fmi2Error);
        assert!(f.last_error().contains("fmi2DoStep"));
        // Debug output stays off: initialization's mobility event is not logged.
        assert_eq!(fmi2_setup_experiment(f.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2_enter_initialization_mode(f.c), fmi2OK);
        assert_eq!(fmi2_exit_initialization_mode(f.c), fmi2OK);
    }
    assert!(f.take_log().is_empty());
}

#[test]
fn torque_driven_mode_with_bad_settings_is_refused_at_initialization() {
    let f = Fixture::new(false);
    let dm = vr(&f.t, "driveMode");
    let sm = vr(&f.t, "stopMode");
    // SAFETY: live instance.
    unsafe {
        assert_eq!(fmi2_set_integer(f.c, &dm, 1, &2), fmi2Error);
        assert_eq!(fmi2_set_integer(f.c, &sm, 1, &2), fmi2Error);
        assert_eq!(fmi2_set_integer(f.c, &dm, 1, &1), fmi2OK);
        assert_eq!(f.set("beta_max", 1.6), fmi2OK);
        assert_eq!(fmi2_enter_initialization_mode(f.c), fmi2OK);
        assert_eq!(fmi2_exit_initialization_mode(f.c), fmi2Error);
        assert!(
            f.last_error()
                .contains("beta_max = 1.6: must be in (0, pi/2)")
        );
        assert_eq!(f.set("beta_max", 1.5), fmi2OK);
        assert_eq!(f.set("angle_start", 1.52), fmi2OK);
        assert_eq!(fmi2_exit_initialization_mode(f.c), fmi2Error);
        assert!(f.last_error().contains("outside the end stops"));
        assert_eq!(f.set("angle_start", 0.3), fmi2OK);
        assert_eq!(fmi2_exit_initialization_mode(f.c), fmi2OK);
    }
}

#[test]
fn output_derivatives_of_angle_and_speed() {
    let f = Fixture::new(true);
    assert_eq!(f.set("speed_in", 0.3), fmi2OK);
    assert_eq!(f.set("accel_in", 2.0), fmi2OK);
    assert_eq!(f.step(0.0, 0.1), fmi2OK);
    let (a, s, tq) = (vr(&f.t, "angle"), vr(&f.t, "speed"), vr(&f.t, "torque"));
    let mut out = [0.0; 4];
    // SAFETY: live instance, 4-element arrays.
    unsafe {
        assert_eq!(
            fmi2_get_real_output_derivatives(
                f.c,
                [a, a, s, s].as_ptr(),
                4,
                [1, 2, 1, 2].as_ptr(),
                out.as_mut_ptr()
            ),
            fmi2OK
        );
        assert_eq!(out, [0.3 + 2.0 * 0.1, 2.0, 2.0, 0.0]);
        assert_eq!(out[0], f.get("speed"));
        assert_eq!(
            fmi2_get_real_output_derivatives(f.c, &tq, 1, &1, out.as_mut_ptr()),
            fmi2Error
        );
        assert_eq!(
            fmi2_get_real_output_derivatives(f.c, &a, 1, &3, out.as_mut_ptr()),
            fmi2Error
        );
    }
}

fn run_steps(f: &Fixture, from: usize, n: usize) -> Vec<u64> {
    let mech = MechanismKind::TripleSle.mechanism();
    let mut bits = Vec::new();
    for k in from..from + n {
        let t = k as f64 * 0.01;
        let (q, qd, qdd) = (mech.scenario)(t);
        assert_eq!(f.set("angle_in", q), fmi2OK);
        assert_eq!(f.set("speed_in", qd), fmi2OK);
        assert_eq!(f.set("accel_in", qdd), fmi2OK);
        assert_eq!(f.step(t, (k + 1) as f64 * 0.01 - t), fmi2OK);
        bits.push(f.get("torque").to_bits());
        bits.push(f.get("body.link9.acceleration[2]").to_bits());
    }
    bits
}

#[test]
fn fmu_state_round_trips_bit_identically_through_serialization() {
    let a = Fixture::new(true);
    run_steps(&a, 0, 20);
    let mut st: fmi2FMUstate = null_mut();
    let mut size = 0usize;
    // SAFETY: live instances; buffers sized as reported.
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
        let expected = run_steps(&a, 20, 30);
        // Back in the same instance, after terminate.
        assert_eq!(fmi2_terminate(a.c), fmi2OK);
        assert_eq!(fmi2_set_fmu_state(a.c, st), fmi2OK);
        assert_eq!(run_steps(&a, 20, 30), expected);
        assert_eq!(fmi2_free_fmu_state(a.c, &mut st), fmi2OK);
        assert!(st.is_null());
        // In a fresh (never initialized) instance, from the bytes.
        let b = Fixture::new(false);
        let mut st2: fmi2FMUstate = null_mut();
        assert_eq!(
            fmi2_de_serialize_fmu_state(b.c, buf.as_ptr(), size, &mut st2),
            fmi2OK
        );
        assert_eq!(fmi2_set_fmu_state(b.c, st2), fmi2OK);
        assert_eq!(run_steps(&b, 20, 30), expected);
        // Rejected: truncated, garbage, a flipped bit, another GUID or version.
        let mut bad_cases: Vec<Vec<fmi2Byte>> =
            vec![buf[..size - 1].to_vec(), vec![7; size], buf[..10].to_vec()];
        let mut flipped = buf.clone();
        flipped[size / 2] ^= 1;
        bad_cases.push(flipped);
        let mut other_guid = buf.clone();
        other_guid[17] = if other_guid[17] == b'0' as fmi2Byte {
            b'1' as fmi2Byte
        } else {
            b'0' as fmi2Byte
        };
        bad_cases.push(other_guid);
        let mut other_version = buf.clone();
        other_version[8] = 9;
        bad_cases.push(other_version);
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
        assert_eq!(fmi2_free_fmu_state(b.c, &mut st2), fmi2OK);
        // A state saved in a fresh instance restores a fresh instance.
        let c = Fixture::new(false);
        let mut fresh: fmi2FMUstate = null_mut();
        assert_eq!(fmi2_get_fmu_state(c.c, &mut fresh), fmi2OK);
        assert_eq!(fmi2_setup_experiment(c.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2_enter_initialization_mode(c.c), fmi2OK);
        assert_eq!(fmi2_set_fmu_state(c.c, fresh), fmi2OK);
        assert_eq!(
            fmi2_enter_initialization_mode(c.c),
            fmi2OK,
            "back in Instantiated"
        );
        assert_eq!(fmi2_free_fmu_state(c.c, &mut fresh), fmi2OK);
    }
}

#[test]
fn eight_instances_on_eight_threads_match_one_by_one() {
    let sequential: Vec<Vec<u64>> = (0..8)
        .map(|_| run_steps(&Fixture::new(true), 0, 50))
        .collect();
    let threads: Vec<_> = (0..8)
        .map(|_| std::thread::spawn(|| run_steps(&Fixture::new(true), 0, 50)))
        .collect();
    for (h, s) in threads.into_iter().zip(&sequential) {
        assert_eq!(&h.join().unwrap(), s);
    }
}

#[cfg(feature = "panic-injection")]
#[test]
fn an_injected_panic_is_fatal_for_that_instance_only() {
    let t = table();
    let guid = CString::new(description::guid(&t)).unwrap();
    let name = CString::new("panic-injection").unwrap();
    let log: Box<Captured> = Box::default();
    let cb = callbacks(&log);
    let other = Fixture::new(true);
    // SAFETY: valid arguments; the instance is freed once.
    unsafe {
        let c = fmi2_instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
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
        assert_eq!(fmi2_do_step(c, 0.0, 0.01, 1), fmi2Error);
        fmi2_free_instance(c);
    }
    assert_eq!(other.step(0.0, 0.01), fmi2OK);
}

#[test]
fn hoop_at_full_deployment_is_singular_at_rest_and_refuses_to_go_beyond() {
    let t = VariableTable::new(MechanismKind::DoubleHoop { n: 12 }.mechanism());
    let log: Box<Captured> = Box::default();
    let cb = callbacks(&log);
    let c = instantiate(
        &crate::fmi2_support::Api::rlib(),
        &description::guid(&t),
        Some(&cb),
    );
    assert!(!c.is_null());
    let phi = 120f64.to_radians();
    let (a, s, d) = (vr(&t, "angle_in"), vr(&t, "speed_in"), vr(&t, "accel_in"));
    let mut dof = 0;
    // SAFETY: live instance, valid arrays; freed once.
    unsafe {
        assert_eq!(fmi2_set_debug_logging(c, 1, 0, null()), fmi2OK);
        assert_eq!(
            fmi2_set_real(c, [a, s, d].as_ptr(), 3, [phi, 0.0, 0.0].as_ptr()),
            fmi2OK
        );
        assert_eq!(fmi2_setup_experiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2_enter_initialization_mode(c), fmi2OK);
        assert_eq!(fmi2_exit_initialization_mode(c), fmi2Warning);
        let msgs = std::mem::take(&mut *log.lock().unwrap());
        assert!(
            msgs.iter()
                .any(|m| m.0 == fmi2Warning && m.2.contains("is singular")),
            "{msgs:?}"
        );
        let dv = vr(&t, "dof");
        assert_eq!(fmi2_get_integer(c, &dv, 1, &mut dof), fmi2OK);
        assert_eq!(dof, 1, "the regular DOF near the singular end");
        assert_eq!(
            fmi2_do_step(c, 0.0, 1.0, 1),
            fmi2OK,
            "at rest at theta = phi"
        );
        assert_eq!(fmi2_set_real(c, &s, 1, &0.01), fmi2OK);
        assert_eq!(fmi2_do_step(c, 1.0, 1.0, 1), fmi2Error);
        let msg = log.lock().unwrap().pop().unwrap().2;
        assert!(
            msg.contains("outside the admissible range (0, 2.0943951023931953] rad"),
            "{msg}"
        );
        assert_eq!(fmi2_set_real(c, &s, 1, &-0.01), fmi2OK);
        assert_eq!(
            fmi2_do_step(c, 1.0, 1.0, 1),
            fmi2OK,
            "folding from the locked end"
        );
        fmi2_free_instance(c);
    }
}

/// A value that is not a live instance of this FMU, as a buggy host passes it.
fn made_up_components(live: fmi2Component) -> Vec<(&'static str, fmi2Component)> {
    let local = 0u64;
    let word = live.addr();
    vec![
        ("NULL", null_mut()),
        ("a small integer", std::ptr::without_provenance_mut(42)),
        (
            "a pointer to host memory",
            (&raw const local).cast_mut().cast(),
        ),
        (
            "a random value",
            std::ptr::without_provenance_mut(0x9e37_79b9_7f4a_7c15),
        ),
        // (Not the index bits: the neighbouring slot may hold another test's live instance
        // with the same generation, and a forged handle equal to a live one is that one.)
        (
            "a bit flipped (generation)",
            std::ptr::without_provenance_mut(word ^ (1 << 44)),
        ),
        (
            "a bit flipped (tag)",
            std::ptr::without_provenance_mut(word ^ (1 << 50)),
        ),
    ]
}

#[test]
fn calls_after_free_double_free_and_made_up_instances_are_errors() {
    let other = Fixture::new(true);
    let log: Box<Captured> = Box::default();
    let cb = callbacks(&log);
    let t = table();
    let c = instantiate(&Api::rlib(), &description::guid(&t), Some(&cb));
    assert!(!c.is_null());
    let v = vr(&t, "angle");
    let mut x = [f64::NAN; 3];
    // SAFETY: the arrays are valid; the handles are anything (that is the point).
    unsafe {
        assert_eq!(fmi2_setup_experiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        for (what, bad) in made_up_components(c) {
            assert_eq!(fmi2_do_step(bad, 0.0, 0.01, 1), fmi2Error, "{what}");
            assert_eq!(
                fmi2_get_real(bad, &v, 1, x.as_mut_ptr()),
                fmi2Error,
                "{what}"
            );
            assert_eq!(fmi2_reset(bad), fmi2Error, "{what}");
            fmi2_free_instance(bad);
        }
        assert_eq!(
            fmi2_enter_initialization_mode(c),
            fmi2OK,
            "made-up handles changed nothing"
        );
        fmi2_free_instance(c);
        let before = log.lock().unwrap().len();
        for _ in 0..2 {
            assert_eq!(fmi2_exit_initialization_mode(c), fmi2Error);
            assert_eq!(fmi2_get_real(c, &v, 1, x.as_mut_ptr()), fmi2Error);
            fmi2_free_instance(c);
        }
        assert_eq!(
            log.lock().unwrap().len(),
            before,
            "the freed instance's logger is not called"
        );
        // A new instance may reuse the slot: the old handle still names nothing.
        let d = instantiate(&Api::rlib(), &description::guid(&t), Some(&cb));
        assert_ne!(d, c);
        assert_eq!(fmi2_setup_experiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2Error);
        assert_eq!(fmi2_setup_experiment(d, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        fmi2_free_instance(d);
    }
    assert_eq!(x[0].to_bits(), f64::NAN.to_bits(), "nothing was written");
    assert_eq!(
        other.step(0.0, 0.01),
        fmi2OK,
        "the other instance is untouched"
    );
}

#[test]
fn foreign_freed_and_made_up_fmu_states_are_errors_with_a_message() {
    let a = Fixture::new(true);
    let b = Fixture::new(true);
    let expect_error = |f: &Fixture, s: fmi2Status, what: &str| {
        assert_eq!(s, fmi2Error, "{what}");
        let msg = f.last_error();
        assert!(msg.contains(what), "{msg}");
    };
    let mut sa: fmi2FMUstate = null_mut();
    let mut size = 0usize;
    // SAFETY: every out pointer is valid; the FMU states are anything (that is the point).
    unsafe {
        assert_eq!(fmi2_get_fmu_state(a.c, &mut sa), fmi2OK);
        assert_eq!(fmi2_set_fmu_state(a.c, sa), fmi2OK);
        let s = fmi2_set_fmu_state(b.c, sa);
        expect_error(&b, s, "belongs to another instance");
        let s = fmi2_serialized_fmu_state_size(b.c, sa, &mut size);
        expect_error(&b, s, "belongs to another instance");
        let mut copy = sa;
        let s = fmi2_free_fmu_state(b.c, &mut copy);
        expect_error(&b, s, "belongs to another instance");
        assert_eq!(copy, sa, "not cleared");
        expect_error(&a, fmi2_set_fmu_state(a.c, null_mut()), "is NULL");
        expect_error(&a, fmi2_set_fmu_state(a.c, a.c), "is an fmi2Component");
        let s = fmi2_get_real(sa, &vr(&a.t, "angle"), 1, &mut 0.0);
        expect_error(&a, s, "is an FMU state of this instance");
        let local = 0u8;
        let s = fmi2_set_fmu_state(a.c, (&raw const local).cast_mut().cast());
        expect_error(&a, s, "not one of this FMU's");
        let flipped = std::ptr::without_provenance_mut(sa.addr() ^ (1 << 44));
        expect_error(&a, fmi2_set_fmu_state(a.c, flipped), "never handed out");
        // A garbage *state on entry of fmi2GetFMUstate (an uninitialized host variable).
        let mut garbage: fmi2FMUstate = std::ptr::without_provenance_mut(0xdead_beef);
        let s = fmi2_get_fmu_state(a.c, &mut garbage);
        expect_error(&a, s, "not one of this FMU's");
        // Freed: once through FreeFMUstate, then a copy of the old value everywhere.
        let old = sa;
        assert_eq!(fmi2_free_fmu_state(a.c, &mut sa), fmi2OK);
        assert!(sa.is_null());
        expect_error(&a, fmi2_set_fmu_state(a.c, old), "was freed");
        let mut again = old;
        expect_error(&a, fmi2_free_fmu_state(a.c, &mut again), "was freed");
        let s = fmi2_serialize_fmu_state(a.c, old, [0; 8].as_mut_ptr(), 8);
        expect_error(&a, s, "was freed");
        assert_eq!(fmi2_free_fmu_state(a.c, &mut sa), fmi2OK, "NULL: nothing");
        assert_eq!(
            fmi2_free_fmu_state(a.c, null_mut()),
            fmi2OK,
            "NULL: nothing"
        );
    }
    // A state outlives nothing: freeing the instance frees its states.
    let c = Fixture::new(true);
    let mut sc: fmi2FMUstate = null_mut();
    // SAFETY: as above.
    unsafe {
        assert_eq!(fmi2_get_fmu_state(c.c, &mut sc), fmi2OK);
        drop(c);
        let s = fmi2_set_fmu_state(a.c, sc);
        expect_error(&a, s, "was freed");
    }
    assert_eq!(a.step(0.0, 0.01), fmi2OK);
    assert_eq!(b.step(0.0, 0.01), fmi2OK);
}

/// The child half of the panic-hook test below: does nothing unless that test started this
/// process with `SCREWFMU_PANIC_CHILD` (`logger` or `none`).
#[cfg(feature = "panic-injection")]
#[test]
fn panic_child() {
    let Ok(mode) = std::env::var("SCREWFMU_PANIC_CHILD") else {
        return;
    };
    let t = table();
    let guid = CString::new(description::guid(&t)).unwrap();
    let name = CString::new("panic-injection").unwrap();
    let log: Box<Captured> = Box::default();
    let cb = callbacks(&log);
    let cbp = if mode == "logger" {
        &raw const cb
    } else {
        null()
    };
    // SAFETY: valid arguments; the instance is freed once.
    unsafe {
        let c = fmi2_instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            null(),
            cbp,
            0,
            0,
        );
        assert_eq!(fmi2_setup_experiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2_enter_initialization_mode(c), fmi2OK);
        assert_eq!(fmi2_exit_initialization_mode(c), fmi2OK);
        assert_eq!(fmi2_do_step(c, 0.0, 0.01, 1), fmi2Fatal);
        fmi2_free_instance(c);
    }
    for (status, _, msg) in log.lock().unwrap().iter() {
        println!("LOGGED {status}: {msg}");
    }
}

#[cfg(feature = "panic-injection")]
#[test]
fn a_panic_message_goes_to_the_logger_and_to_stderr_only_without_one() {
    let run = |mode: &str| {
        let out = std::process::Command::new(std::env::current_exe().unwrap())
            .args(["--exact", "fmi2_abi::panic_child", "--nocapture"])
            .args(["--test-threads", "1"])
            .env("SCREWFMU_PANIC_CHILD", mode)
            .output()
            .unwrap();
        assert!(out.status.success(), "{out:?}");
        let text = |b: &[u8]| String::from_utf8_lossy(b).into_owned();
        (text(&out.stdout), text(&out.stderr))
    };
    let (stdout, stderr) = run("logger");
    // (The child's output follows the test's name on the same line.)
    let logged: Vec<&str> = stdout.split("LOGGED ").skip(1).collect();
    assert_eq!(logged.len(), 1, "{stdout}");
    assert!(
        logged[0].starts_with(&format!("{fmi2Fatal}: fmi2DoStep: internal error"))
            && logged[0].contains("panic injected for testing (at src/fmi2/instance.rs:"),
        "{}",
        logged[0]
    );
    assert!(
        !stderr.contains("panic") && !stdout.contains("panicked"),
        "the message also went elsewhere: {stderr}"
    );
    let (stdout, stderr) = run("none");
    assert!(!stdout.contains("LOGGED"), "{stdout}");
    assert!(
        stderr.contains("panic-injection: internal error (panic): panic injected for testing"),
        "{stderr}"
    );
    assert!(
        !stderr.contains("panicked at"),
        "the default hook ran too: {stderr}"
    );
}
