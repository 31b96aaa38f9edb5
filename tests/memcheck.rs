//! The memory harness of issue 14: the packaged FMUs (`target/fmu/*.fmu`, their own binaries
//! and resources) driven through their C ABI as a host drives them — instantiate, both drive
//! modes of both mechanisms and the spacecraft bus, FMU states saved, restored, overwritten,
//! serialized, deserialized and freed (some left for `fmi2FreeInstance` to free), bad calls
//! that log errors, and free — about 10 000 steps in all.
//!
//! `cargo test --test memcheck` runs it natively (a smoke test); `cargo xtask test` runs the
//! same binary under `valgrind --tool=memcheck --leak-check=full` and fails on any invalid read
//! or write, use of uninitialized memory, or definite or indirect leak.
//! `SCREWFMU_MEMCHECK_SCALE` (default 1) multiplies the step counts.

use screwfmu::fmi2::description;
use screwfmu::fmi2::ffi::*;
use screwfmu::sim::MechanismKind;
use screwfmu::variables::bus::BusTable;
use screwfmu::variables::{Causality, VarType, VariableTable};
use std::ffi::{CString, c_char, c_void};
use std::io::Read as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::ptr::{null, null_mut};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

type Simple = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
type Values<T> = unsafe extern "C" fn(fmi2Component, *const u32, usize, T) -> fmi2Status;

/// The FMI functions the harness calls, from one loaded binary.
struct Fmi {
    _lib: libloading::Library,
    instantiate: unsafe extern "C" fn(
        fmi2String,
        fmi2Type,
        fmi2String,
        fmi2String,
        *const fmi2CallbackFunctions,
        fmi2Boolean,
        fmi2Boolean,
    ) -> fmi2Component,
    free: unsafe extern "C" fn(fmi2Component),
    debug: unsafe extern "C" fn(fmi2Component, fmi2Boolean, usize, *const fmi2String) -> fmi2Status,
    setup: unsafe extern "C" fn(
        fmi2Component,
        fmi2Boolean,
        fmi2Real,
        fmi2Real,
        fmi2Boolean,
        fmi2Real,
    ) -> fmi2Status,
    enter: Simple,
    exit: Simple,
    terminate: Simple,
    reset: Simple,
    get_real: Values<*mut f64>,
    set_real: Values<*const f64>,
    set_integer: Values<*const i32>,
    get_integer: Values<*mut i32>,
    step: unsafe extern "C" fn(fmi2Component, f64, f64, fmi2Boolean) -> fmi2Status,
    get_state: unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status,
    set_state: unsafe extern "C" fn(fmi2Component, fmi2FMUstate) -> fmi2Status,
    free_state: unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status,
    state_size: unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut usize) -> fmi2Status,
    serialize:
        unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut fmi2Byte, usize) -> fmi2Status,
    deserialize: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2Byte,
        usize,
        *mut fmi2FMUstate,
    ) -> fmi2Status,
}

/// One packaged FMU: its binary loaded, its resources' URI, its GUID.
struct Packaged {
    fmi: Fmi,
    resources: CString,
    guid: CString,
}

fn open(fmu: &Path, guid: String, dir: &Path) -> Packaged {
    let mut zip = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    let names: Vec<String> = zip
        .file_names()
        .filter_map(|n| n.ok().map(|n| n.into_owned()))
        .collect();
    let mut so = None;
    for n in names.iter().filter(|n| !n.ends_with('/')) {
        let path = dir.join(n);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        let mut bytes = Vec::new();
        zip.by_name(n).unwrap().read_to_end(&mut bytes).unwrap();
        std::fs::write(&path, bytes).unwrap();
        if n.starts_with("binaries/linux64/") {
            so = Some(path);
        }
    }
    let so = so.expect("no binaries/linux64/*.so in the FMU");
    // SAFETY: our own FMU binary; the symbols have these C types (tests/it/fmi2_signatures.rs).
    let fmi = unsafe {
        let lib = libloading::Library::new(&so).unwrap();
        Fmi {
            instantiate: *lib.get(b"fmi2Instantiate\0").unwrap(),
            free: *lib.get(b"fmi2FreeInstance\0").unwrap(),
            debug: *lib.get(b"fmi2SetDebugLogging\0").unwrap(),
            setup: *lib.get(b"fmi2SetupExperiment\0").unwrap(),
            enter: *lib.get(b"fmi2EnterInitializationMode\0").unwrap(),
            exit: *lib.get(b"fmi2ExitInitializationMode\0").unwrap(),
            terminate: *lib.get(b"fmi2Terminate\0").unwrap(),
            reset: *lib.get(b"fmi2Reset\0").unwrap(),
            get_real: *lib.get(b"fmi2GetReal\0").unwrap(),
            set_real: *lib.get(b"fmi2SetReal\0").unwrap(),
            set_integer: *lib.get(b"fmi2SetInteger\0").unwrap(),
            get_integer: *lib.get(b"fmi2GetInteger\0").unwrap(),
            step: *lib.get(b"fmi2DoStep\0").unwrap(),
            get_state: *lib.get(b"fmi2GetFMUstate\0").unwrap(),
            set_state: *lib.get(b"fmi2SetFMUstate\0").unwrap(),
            free_state: *lib.get(b"fmi2FreeFMUstate\0").unwrap(),
            state_size: *lib.get(b"fmi2SerializedFMUstateSize\0").unwrap(),
            serialize: *lib.get(b"fmi2SerializeFMUstate\0").unwrap(),
            deserialize: *lib.get(b"fmi2DeSerializeFMUstate\0").unwrap(),
            _lib: lib,
        }
    };
    let uri = format!("file://{}", dir.join("resources").display());
    Packaged {
        fmi,
        resources: CString::new(uri).unwrap(),
        guid: CString::new(guid).unwrap(),
    }
}

/// Log records seen (each formatted as "%s" with one argument), and the last one.
static LOGGED: AtomicUsize = AtomicUsize::new(0);
static LAST: Mutex<String> = Mutex::new(String::new());

unsafe extern "C" fn count(
    _env: fmi2ComponentEnvironment,
    _name: fmi2String,
    _status: fmi2Status,
    _category: fmi2String,
    format: fmi2String,
    message: *const c_char,
) {
    // SAFETY: the FMU passes NUL-terminated strings.
    unsafe {
        assert_eq!(std::ffi::CStr::from_ptr(format), c"%s");
        let m = std::ffi::CStr::from_ptr(message);
        assert!(!m.is_empty());
        *LAST.lock().unwrap() = m.to_string_lossy().into_owned();
    }
    LOGGED.fetch_add(1, Ordering::Relaxed);
}

/// Callbacks with the counting logger. NOTE: a C-variadic logger with fixed arguments, as in
/// tests/it/fmi2_support.rs: on x86-64 System V the "%s" call passes them in the same registers.
#[cfg(all(target_arch = "x86_64", target_os = "linux"))]
fn callbacks() -> fmi2CallbackFunctions {
    type Fixed = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        *const c_char,
    );
    let f: Fixed = count;
    fmi2CallbackFunctions {
        // SAFETY: see the NOTE above.
        logger: Some(unsafe {
            std::mem::transmute::<
                Fixed,
                unsafe extern "C" fn(
                    fmi2ComponentEnvironment,
                    fmi2String,
                    fmi2Status,
                    fmi2String,
                    fmi2String,
                    ...
                ),
            >(f)
        }),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    }
}

/// A driven instance: the FMU, its handle, value references by name.
struct Run<'a> {
    p: &'a Packaged,
    c: fmi2Component,
    vr: &'a dyn Fn(&str) -> u32,
    states: Vec<fmi2FMUstate>,
    bytes: Vec<Vec<fmi2Byte>>,
    steps: usize,
}

impl<'a> Run<'a> {
    fn new(p: &'a Packaged, cb: &fmi2CallbackFunctions, vr: &'a dyn Fn(&str) -> u32) -> Self {
        let name = CString::new("memcheck").unwrap();
        // SAFETY: valid strings and callbacks for the call (the FMU copies them).
        let c = unsafe {
            (p.fmi.instantiate)(
                name.as_ptr(),
                fmi2CoSimulation,
                p.guid.as_ptr(),
                p.resources.as_ptr(),
                cb,
                0,
                1,
            )
        };
        assert!(!c.is_null());
        Self {
            p,
            c,
            vr,
            states: Vec::new(),
            bytes: Vec::new(),
            steps: 0,
        }
    }

    fn ok(&self, s: fmi2Status, what: &str) {
        assert!(
            s == fmi2OK || s == fmi2Warning,
            "{what}: status {s}: {}",
            LAST.lock().unwrap()
        );
    }

    fn set(&self, names: &[&str], x: &[f64]) -> fmi2Status {
        let vrs: Vec<u32> = names.iter().map(|n| (self.vr)(n)).collect();
        // SAFETY: live instance, arrays of equal length.
        unsafe { (self.p.fmi.set_real)(self.c, vrs.as_ptr(), vrs.len(), x.as_ptr()) }
    }

    fn init(&self, ints: &[(&str, i32)], reals: &[(&str, f64)]) {
        let f = &self.p.fmi;
        // SAFETY: live instance, valid arrays.
        unsafe {
            self.ok((f.debug)(self.c, 1, 0, null()), "fmi2SetDebugLogging");
            for (n, x) in ints {
                self.ok((f.set_integer)(self.c, &(self.vr)(n), 1, x), n);
            }
            for (n, x) in reals {
                self.ok(self.set(&[n], &[*x]), n);
            }
            self.ok(
                (f.setup)(self.c, 0, 0.0, 0.0, 0, 0.0),
                "fmi2SetupExperiment",
            );
            self.ok((f.enter)(self.c), "fmi2EnterInitializationMode");
            self.ok((f.exit)(self.c), "fmi2ExitInitializationMode");
        }
    }

    /// `n` steps of `h` from `t0`; `inputs(t)` before each, every output in `read` after each
    /// (`read_all_every`: all of `all` every so many steps); FMU states every 97 steps.
    #[allow(clippy::too_many_arguments)]
    fn steps(
        &mut self,
        t0: f64,
        h: f64,
        n: usize,
        inputs: &dyn Fn(f64) -> Vec<(&'static str, f64)>,
        read: &[u32],
        all: &[u32],
        read_all_every: usize,
    ) -> f64 {
        let f = &self.p.fmi;
        let mut out = vec![0.0; all.len().max(read.len())];
        let mut t = t0;
        for k in 0..n {
            let u = inputs(t);
            if !u.is_empty() {
                let (names, x): (Vec<&str>, Vec<f64>) = u.into_iter().unzip();
                self.ok(self.set(&names, &x), "fmi2SetReal");
            }
            // SAFETY: live instance, arrays sized as passed.
            unsafe {
                self.ok((f.step)(self.c, t, h, 1), "fmi2DoStep");
                let r = if k % read_all_every == 0 { all } else { read };
                self.ok(
                    (f.get_real)(self.c, r.as_ptr(), r.len(), out.as_mut_ptr()),
                    "fmi2GetReal",
                );
            }
            t += h;
            self.steps += 1;
            if k % 97 == 0 {
                self.states_round(k);
            }
        }
        t
    }

    /// Saves a state (new, or over an old one), restores one, serializes, deserializes, frees.
    fn states_round(&mut self, k: usize) {
        let f = &self.p.fmi;
        // SAFETY: live instance; FMU states are this instance's; buffers sized as reported.
        unsafe {
            let mut s: fmi2FMUstate = if k % 3 == 0 {
                self.states.pop().unwrap_or(null_mut())
            } else {
                null_mut()
            };
            self.ok((f.get_state)(self.c, &mut s), "fmi2GetFMUstate");
            let mut size = 0;
            self.ok(
                (f.state_size)(self.c, s, &mut size),
                "fmi2SerializedFMUstateSize",
            );
            let mut buf = vec![0 as fmi2Byte; size];
            self.ok(
                (f.serialize)(self.c, s, buf.as_mut_ptr(), size),
                "fmi2SerializeFMUstate",
            );
            let mut d: fmi2FMUstate = null_mut();
            self.ok(
                (f.deserialize)(self.c, buf.as_ptr(), size, &mut d),
                "fmi2DeSerializeFMUstate",
            );
            self.ok((f.set_state)(self.c, d), "fmi2SetFMUstate");
            self.ok((f.free_state)(self.c, &mut d), "fmi2FreeFMUstate");
            // A corrupted copy is refused (an error logged), nothing allocated for it.
            let mut bad = buf.clone();
            if let Some(b) = bad.get_mut(size / 2) {
                *b ^= 1;
            }
            let mut e: fmi2FMUstate = null_mut();
            let st = (f.deserialize)(self.c, bad.as_ptr(), size, &mut e);
            assert_eq!(st, fmi2Error);
            assert!(e.is_null());
            self.states.push(s);
            self.bytes.push(buf);
            if self.bytes.len() > 3 {
                self.bytes.remove(0);
            }
        }
    }

    /// The contract violations the handle table answers, and bad values: errors, logged.
    fn abuse(&mut self) {
        let f = &self.p.fmi;
        // SAFETY: valid arrays; the handles are anything (that is the point).
        unsafe {
            let mut x = 0.0;
            let v = (self.vr)("angle_in");
            assert_eq!((f.set_real)(self.c, &v, 1, &f64::NAN), fmi2Error);
            assert_eq!((f.get_real)(self.c, &u32::MAX, 1, &mut x), fmi2Error);
            let made_up = std::ptr::without_provenance_mut::<c_void>(0x1234_5678);
            assert_eq!((f.step)(made_up, 0.0, 1.0, 1), fmi2Error);
            assert_eq!((f.set_state)(self.c, made_up), fmi2Error);
            let mut s: fmi2FMUstate = null_mut();
            self.ok((f.get_state)(self.c, &mut s), "fmi2GetFMUstate");
            let mut copy = s;
            self.ok((f.free_state)(self.c, &mut s), "fmi2FreeFMUstate");
            assert_eq!((f.free_state)(self.c, &mut copy), fmi2Error, "double free");
            assert_eq!((f.set_state)(self.c, copy), fmi2Error, "freed");
        }
    }

    /// Terminates, resets, and frees with the states still held (FreeInstance frees them).
    fn finish(self) -> usize {
        let f = &self.p.fmi;
        // SAFETY: live instance, freed once; afterwards its handle is only used to check that
        // it is refused.
        unsafe {
            self.ok((f.terminate)(self.c), "fmi2Terminate");
            self.ok((f.reset)(self.c), "fmi2Reset");
            (f.free)(self.c);
            assert_eq!((f.enter)(self.c), fmi2Error, "after fmi2FreeInstance");
            (f.free)(self.c);
            let mut n = 0;
            assert_eq!((f.get_integer)(self.c, &0, 1, &mut n), fmi2Error);
        }
        self.steps
    }
}

fn main() -> ExitCode {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let scale: usize = std::env::var("SCREWFMU_MEMCHECK_SCALE")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1);
    let dir = std::env::temp_dir().join(format!("screwfmu-memcheck-{}", std::process::id()));
    let cb = callbacks();
    let mut total = 0;
    for kind in MechanismKind::ALL {
        let mech = kind.mechanism();
        let id = mech.model_identifier.clone();
        let fmu = root.join(format!("target/fmu/{id}.fmu"));
        if !fmu.exists() {
            println!(
                "memcheck: {} not packaged (cargo xtask fmu); skipped",
                fmu.display()
            );
            continue;
        }
        let table = VariableTable::new(mech.clone());
        let p = open(&fmu, description::guid(&table), &dir.join(&id));
        let vr = |n: &str| table.by_name(n).unwrap_or_else(|| panic!("{id}: {n}")).vr;
        let outputs: Vec<u32> = table
            .vars
            .iter()
            .filter(|v| v.causality == Causality::Output && v.ty == VarType::Real)
            .map(|v| v.vr)
            .collect();
        let read = [vr("angle"), vr("speed"), vr("torque")];
        let hoop = matches!(kind, MechanismKind::DoubleHoop { .. });
        // Motion-driven: a periodic command inside the drive range for any t (as
        // benches/fmi2_step.rs), every output read every 10th step.
        let (motion, torque_steps) = if hoop { (400, 1600) } else { (2500, 2500) };
        let (mid, amp) = if hoop { (1.0, 0.5) } else { (0.8, 0.5) };
        let inputs = move |t: f64| {
            let (q, qd, qdd) = (mid + amp * t.sin(), amp * t.cos(), -amp * t.sin());
            vec![("angle_in", q), ("speed_in", qd), ("accel_in", qdd)]
        };
        let mut r = Run::new(&p, &cb, &vr);
        r.init(&[], &inputs(0.0));
        r.steps(
            0.0,
            mech.step_size,
            motion * scale,
            &inputs,
            &read,
            &outputs,
            10,
        );
        r.abuse();
        total += r.finish();
        // Torque-driven (driveMode = 1): a spring for the hoop, 2 N·m for the triple-SLE.
        let start: Vec<(&str, f64)> = if hoop {
            vec![
                ("damping", 2.0),
                ("spring_stiffness", 0.05),
                ("spring_preload", 0.4),
                ("spring_reference", 10f64.to_radians()),
                ("angle_start", 10f64.to_radians()),
            ]
        } else {
            vec![("angle_start", 0.3), ("torque_in", 2.0)]
        };
        let mut r = Run::new(&p, &cb, &vr);
        r.init(&[("driveMode", 1)], &start);
        let h = if hoop { 0.01 } else { 1e-3 };
        r.steps(
            0.0,
            h,
            torque_steps * scale,
            &|_| Vec::new(),
            &read[..2],
            &outputs,
            50,
        );
        total += r.finish();
    }
    let bus_fmu = root.join("target/fmu/SpacecraftBus.fmu");
    if bus_fmu.exists() {
        let table = BusTable::new();
        let p = open(
            &bus_fmu,
            description::guid(&table),
            &dir.join("SpacecraftBus"),
        );
        let vr = |n: &str| table.by_name(n).unwrap_or_else(|| panic!("bus: {n}")).vr;
        let outputs: Vec<u32> = table
            .vars
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .map(|v| v.vr)
            .collect();
        let mut r = Run::new(&p, &cb, &vr);
        r.init(&[], &[("omega_start[1]", 0.1), ("omega_start[3]", -0.2)]);
        let load = |t: f64| {
            let s = (0.3 * t).sin();
            vec![
                ("torque[1]", s),
                ("force[2]", 2.0),
                ("load.mass", 60.0),
                ("load.com[3]", 1.5 + 0.01 * s),
                ("load.inertia[1]", 200.0 + s),
                ("load.inertia[2]", 210.0),
                ("load.inertia[3]", 40.0),
            ]
        };
        r.steps(0.0, 1e-2, 3000 * scale, &load, &outputs[..4], &outputs, 10);
        total += r.finish();
    } else {
        println!("memcheck: {} not packaged; skipped", bus_fmu.display());
    }
    let _ = std::fs::remove_dir_all(&dir);
    let logged = LOGGED.load(Ordering::Relaxed);
    println!("memcheck: {total} steps through the packaged FMUs, {logged} log records");
    if total > 0 && logged == 0 {
        println!("memcheck: the bad calls logged nothing");
        return ExitCode::FAILURE;
    }
    ExitCode::SUCCESS
}
