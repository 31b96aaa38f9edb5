//! Shared helpers of the FMI tests: a table of the FMI functions (from the rlib or from a
//! loaded binary), a capturing logger, and the Rust reference run of a default experiment.

#![allow(dead_code)]

use screwfmu::dynamics::base::{self, BaseMotion};
use screwfmu::fmi2::description;
use screwfmu::fmi2::exports::*;
use screwfmu::fmi2::ffi::*;
use screwfmu::sim::stepping;
use screwfmu::sim::{Mechanism, MechanismKind, Simulation, step_mean_values};
use screwfmu::variables::{Causality, VarType, VariableTable};
use std::ffi::{CStr, CString, c_char, c_void};
use std::sync::Mutex;

/// The FMI functions the tests call.
#[derive(Clone, Copy)]
pub struct Api {
    pub instantiate: unsafe extern "C" fn(
        fmi2String,
        fmi2Type,
        fmi2String,
        fmi2String,
        *const fmi2CallbackFunctions,
        fmi2Boolean,
        fmi2Boolean,
    ) -> fmi2Component,
    pub free_instance: unsafe extern "C" fn(fmi2Component),
    pub setup_experiment: unsafe extern "C" fn(
        fmi2Component,
        fmi2Boolean,
        fmi2Real,
        fmi2Real,
        fmi2Boolean,
        fmi2Real,
    ) -> fmi2Status,
    pub enter_init: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    pub exit_init: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    pub terminate: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    pub reset: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    pub get_real: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *mut fmi2Real,
    ) -> fmi2Status,
    pub set_real: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *const fmi2Real,
    ) -> fmi2Status,
    pub get_integer: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *mut fmi2Integer,
    ) -> fmi2Status,
    pub set_integer: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *const fmi2Integer,
    ) -> fmi2Status,
    pub do_step: unsafe extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status,
}

impl Api {
    /// The exports of the rlib under test.
    pub fn rlib() -> Self {
        use screwfmu::fmi2::exports::*;
        Self {
            instantiate: fmi2_instantiate,
            free_instance: fmi2_free_instance,
            setup_experiment: fmi2_setup_experiment,
            enter_init: fmi2_enter_initialization_mode,
            exit_init: fmi2_exit_initialization_mode,
            terminate: fmi2_terminate,
            reset: fmi2_reset,
            get_real: fmi2_get_real,
            set_real: fmi2_set_real,
            get_integer: fmi2_get_integer,
            set_integer: fmi2_set_integer,
            do_step: fmi2_do_step,
        }
    }

    /// The same functions looked up in a loaded FMU binary.
    pub fn load(lib: &libloading::Library) -> Result<Self, libloading::Error> {
        // SAFETY: the symbols are the FMI 2.0 functions, whose C types are these (checked by
        // fmi2_signatures against the standard's typedefs).
        unsafe {
            Ok(Self {
                instantiate: *lib.get(b"fmi2Instantiate\0")?,
                free_instance: *lib.get(b"fmi2FreeInstance\0")?,
                setup_experiment: *lib.get(b"fmi2SetupExperiment\0")?,
                enter_init: *lib.get(b"fmi2EnterInitializationMode\0")?,
                exit_init: *lib.get(b"fmi2ExitInitializationMode\0")?,
                terminate: *lib.get(b"fmi2Terminate\0")?,
                reset: *lib.get(b"fmi2Reset\0")?,
                get_real: *lib.get(b"fmi2GetReal\0")?,
                set_real: *lib.get(b"fmi2SetReal\0")?,
                get_integer: *lib.get(b"fmi2GetInteger\0")?,
                set_integer: *lib.get(b"fmi2SetInteger\0")?,
                do_step: *lib.get(b"fmi2DoStep\0")?,
            })
        }
    }
}

/// Log lines captured by [`capturing_logger`]: (status, category, message).
pub type Captured = Mutex<Vec<(i32, String, String)>>;

unsafe extern "C" fn capture(
    env: fmi2ComponentEnvironment,
    _name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    arg: *const c_char,
) {
    // SAFETY: `env` is the `&Captured` given in `callbacks`; the strings are NUL-terminated,
    // and the FMU always logs with format "%s" and one string argument.
    unsafe {
        let sink = &*(env as *const Captured);
        let fmt = CStr::from_ptr(format).to_string_lossy();
        assert_eq!(fmt, "%s", "the FMU must log with format %s");
        let msg = CStr::from_ptr(arg).to_string_lossy().into_owned();
        let cat = CStr::from_ptr(category).to_string_lossy().into_owned();
        sink.lock().unwrap().push((status, cat, msg));
    }
}

/// Callbacks whose logger appends to `sink`.
///
/// NOTE: stable Rust cannot define a C-variadic function, so the logger is a function with the
/// fixed arguments of a "%s" call; on x86-64 System V a variadic call passes them in the same
/// registers (the extra `al` count is ignored), which is what makes this sound here.
#[cfg(all(target_arch = "x86_64", target_os = "linux"))]
pub fn callbacks(sink: &Captured) -> fmi2CallbackFunctions {
    type Fixed = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        *const c_char,
    );
    let f: Fixed = capture;
    fmi2CallbackFunctions {
        // SAFETY: see the NOTE above: identical register assignment for these arguments.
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
        componentEnvironment: sink as *const Captured as *mut c_void,
    }
}

/// Instantiates `guid` through `api`.
pub fn instantiate(api: &Api, guid: &str, cb: Option<&fmi2CallbackFunctions>) -> fmi2Component {
    let name = CString::new("test").unwrap();
    let g = CString::new(guid).unwrap();
    let cbp = cb.map_or(std::ptr::null(), |c| c as *const _);
    // SAFETY: valid strings and callbacks for the duration of the call.
    unsafe {
        (api.instantiate)(
            name.as_ptr(),
            fmi2CoSimulation,
            g.as_ptr(),
            std::ptr::null(),
            cbp,
            fmi2False,
            fmi2False,
        )
    }
}

/// A whole default-experiment-style run through the C ABI: inputs from `inputs(t_n)` at the
/// start of each step (as fmpy does), outputs read at the step's end; returns one row per output
/// point with `columns` values.
pub fn run_abi(
    api: &Api,
    c: fmi2Component,
    table: &VariableTable,
    grid: &[f64],
    inputs: &dyn Fn(f64) -> (f64, f64, f64),
    start_values: &[(u32, f64)],
    columns: &[u32],
) -> Vec<Vec<f64>> {
    let in_vr: Vec<u32> = ["angle_in", "speed_in", "accel_in"]
        .iter()
        .map(|n| table.by_name(n).unwrap().vr)
        .collect();
    let mut rows = Vec::new();
    // SAFETY: `c` is a live instance; arrays are sized as passed.
    unsafe {
        assert_eq!(
            (api.setup_experiment)(c, fmi2False, 0.0, grid[0], fmi2True, *grid.last().unwrap()),
            fmi2OK
        );
        for &(vr, x) in start_values {
            assert_eq!((api.set_real)(c, &vr, 1, &x), fmi2OK);
        }
        assert_eq!((api.enter_init)(c), fmi2OK);
        let set_inputs = |t: f64| {
            let (a, b, d) = inputs(t);
            assert_eq!(
                (api.set_real)(c, in_vr.as_ptr(), 3, [a, b, d].as_ptr()),
                fmi2OK
            );
        };
        set_inputs(grid[0]);
        assert_eq!((api.exit_init)(c), fmi2OK);
        let read = |rows: &mut Vec<Vec<f64>>| {
            let mut v = vec![0.0; columns.len()];
            assert_eq!(
                (api.get_real)(c, columns.as_ptr(), columns.len(), v.as_mut_ptr()),
                fmi2OK
            );
            rows.push(v);
        };
        read(&mut rows);
        for w in grid.windows(2) {
            set_inputs(w[0]);
            assert_eq!(
                (api.do_step)(c, w[0], w[1] - w[0], fmi2True),
                fmi2OK,
                "step at {}",
                w[0]
            );
            read(&mut rows);
        }
    }
    rows
}

/// fmpy's output grid: `t_n = start + n·dt` up to stop.
pub fn grid(mech: &Mechanism) -> Vec<f64> {
    let n = ((mech.stop_time - mech.start_time) / mech.step_size).round() as usize;
    (0..=n)
        .map(|k| mech.start_time + k as f64 * mech.step_size)
        .collect()
}

/// The Rust reference of a run (no FMI): the engine evaluated at the motion the FMU's stepping
/// scheme produces (`sim::stepping`: the inputs sampled at each step's start carried to its end
/// with the jerk estimated from the previous step's inputs), with the step means from the
/// mass properties at both ends. One row per output point, one column per output slot.
pub fn reference(mech: &Mechanism, values: &[f64], grid: &[f64]) -> Vec<Vec<f64>> {
    let (q0, qd0, qdd0) = (mech.scenario)(grid[0]);
    let mut sim = Simulation::new(mech, values, q0).unwrap();
    let layout = sim.layout();
    let mut out = vec![0.0; layout.len()];
    let mut rows = Vec::new();
    let zero = BaseMotion::default();
    let mut snap = sim.evaluate_moving(q0, qd0, qdd0, &zero, &mut out).unwrap();
    rows.push(out.clone());
    let mut prev = None;
    for w in grid.windows(2) {
        let h = w[1] - w[0];
        let (a, b, d) = (mech.scenario)(w[0]);
        let jerk = stepping::estimate_jerk(prev, w[0], b, d).unwrap_or(0.0);
        let (q, qd, qdd) = stepping::carry(a, b, d, jerk, 0.0, h);
        let end = sim.evaluate_moving(q, qd, qdd, &zero, &mut out).unwrap();
        let mean = base::step_mean(&snap, &end, h, &zero, &sim.model().gravity);
        out[layout.step_mean_slots()].copy_from_slice(&step_mean_values(&mean));
        snap = end;
        prev = Some([w[0], a, b, d]);
        rows.push(out.clone());
    }
    rows
}

/// Value references of the Real outputs of the motion layout (not the torque-driven event
/// outputs `latchImpulse`, `latchEnergy`), in table order, with their output slots.
pub fn real_outputs(table: &VariableTable) -> Vec<(u32, usize, String)> {
    table
        .vars
        .iter()
        .filter(|v| v.causality == Causality::Output && v.ty == VarType::Real)
        .filter_map(|v| match v.role {
            screwfmu::variables::Role::Output(s) => Some((v.vr, s, v.name.clone())),
            _ => None,
        })
        .collect()
}

/// `|a − b| ≤ tol·(1 + |b|)`.
pub fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + b.abs())
}

/// An instance through the rlib's C ABI, in StepComplete at t = 0, freed on drop.
pub struct Fmu {
    /// The instance.
    pub c: fmi2Component,
    /// Its variable table.
    pub t: VariableTable,
    log: Box<Captured>,
    _cb: Box<fmi2CallbackFunctions>,
}

impl Fmu {
    /// Instantiates `kind` in torque-driven mode (driveMode = 1), sets the given start values
    /// and the tolerance, and initializes.
    pub fn torque(
        kind: MechanismKind,
        ints: &[(&str, i32)],
        reals: &[(&str, f64)],
        tol: Option<f64>,
    ) -> Self {
        Self::with_mode(kind, 1, ints, reals, tol)
    }

    /// Instantiates `kind`, sets `driveMode`, the given start values and the tolerance, and
    /// initializes.
    pub fn with_mode(
        kind: MechanismKind,
        drive_mode: i32,
        ints: &[(&str, i32)],
        reals: &[(&str, f64)],
        tol: Option<f64>,
    ) -> Self {
        let log: Box<Captured> = Box::default();
        let cb = Box::new(callbacks(&log));
        let t = VariableTable::new(kind.mechanism());
        let c = instantiate(&Api::rlib(), &description::guid(&t), Some(&cb));
        assert!(!c.is_null());
        let f = Self { c, t, log, _cb: cb };
        // SAFETY: live instance; no categories: all of them.
        let s = unsafe { fmi2_set_debug_logging(c, fmi2True, 0, std::ptr::null()) };
        assert_eq!(s, fmi2OK);
        assert_eq!(f.set_int("driveMode", drive_mode), fmi2OK);
        for (n, x) in ints {
            assert_eq!(f.set_int(n, *x), fmi2OK, "{n}");
        }
        for (n, x) in reals {
            assert_eq!(f.set(n, *x), fmi2OK, "{n}");
        }
        // SAFETY: live instance.
        unsafe {
            let s =
                fmi2_setup_experiment(c, i32::from(tol.is_some()), tol.unwrap_or(0.0), 0.0, 0, 0.0);
            assert_eq!(s, fmi2OK);
            assert_eq!(fmi2_enter_initialization_mode(c), fmi2OK);
            let s = fmi2_exit_initialization_mode(c);
            assert!(s == fmi2OK || s == fmi2Warning, "{:?}", f.take_log());
        }
        f
    }
    pub fn vr(&self, name: &str) -> u32 {
        self.t.by_name(name).unwrap_or_else(|| panic!("{name}")).vr
    }
    pub fn set(&self, name: &str, x: f64) -> fmi2Status {
        let v = self.vr(name);
        // SAFETY: live instance, one-element arrays.
        unsafe { fmi2_set_real(self.c, &v, 1, &x) }
    }
    pub fn set_int(&self, name: &str, x: i32) -> fmi2Status {
        let v = self.vr(name);
        // SAFETY: live instance, one-element arrays.
        unsafe { fmi2_set_integer(self.c, &v, 1, &x) }
    }
    pub fn get(&self, name: &str) -> f64 {
        let v = self.vr(name);
        let mut x = f64::NAN;
        // SAFETY: live instance, one-element arrays.
        let s = unsafe { fmi2_get_real(self.c, &v, 1, &mut x) };
        assert_eq!(s, fmi2OK, "{:?}", self.take_log());
        x
    }
    pub fn get_int(&self, name: &str) -> i32 {
        let v = self.vr(name);
        let mut x = -1;
        // SAFETY: live instance, one-element arrays.
        assert_eq!(unsafe { fmi2_get_integer(self.c, &v, 1, &mut x) }, fmi2OK);
        x
    }
    pub fn deployed(&self) -> bool {
        let v = self.vr("deployed");
        let mut x = -1;
        // SAFETY: live instance, one-element arrays.
        assert_eq!(unsafe { fmi2_get_boolean(self.c, &v, 1, &mut x) }, fmi2OK);
        assert!(x == fmi2True || x == fmi2False);
        x == fmi2True
    }
    pub fn step(&self, tc: f64, h: f64) -> fmi2Status {
        // SAFETY: live instance.
        unsafe { fmi2_do_step(self.c, tc, h, fmi2True) }
    }
    pub fn step_ok(&self, tc: f64, h: f64) {
        assert_eq!(self.step(tc, h), fmi2OK, "t = {tc}: {:?}", self.take_log());
    }
    /// Every Real output, in table order.
    pub fn all_real_outputs(&self) -> Vec<f64> {
        let vrs: Vec<u32> = self
            .t
            .vars
            .iter()
            .filter(|v| {
                v.causality == screwfmu::variables::Causality::Output
                    && v.ty == screwfmu::variables::VarType::Real
            })
            .map(|v| v.vr)
            .collect();
        let mut out = vec![f64::NAN; vrs.len()];
        // SAFETY: live instance, arrays of equal length.
        let s = unsafe { fmi2_get_real(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        assert_eq!(s, fmi2OK, "{:?}", self.take_log());
        out
    }
    pub fn take_log(&self) -> Vec<(i32, String, String)> {
        std::mem::take(&mut *self.log.lock().unwrap())
    }
    pub fn last_error(&self) -> String {
        let log = self.take_log();
        log.iter()
            .rev()
            .find(|l| l.0 == fmi2Error)
            .map(|l| l.2.clone())
            .unwrap_or_else(|| panic!("no error logged: {log:?}"))
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        // SAFETY: freed once.
        unsafe { fmi2_free_instance(self.c) };
    }
}

/// `fmi2Instantiate` with a resource location (a `file:` URI), no callbacks.
pub fn instantiate_at(api: &Api, guid: &str, resources: Option<&str>) -> fmi2Component {
    let name = std::ffi::CString::new("packaged").unwrap();
    let g = std::ffi::CString::new(guid).unwrap();
    let r = resources.map(|r| std::ffi::CString::new(r).unwrap());
    // SAFETY: valid strings for the duration of the call, NULL callbacks are allowed.
    unsafe {
        (api.instantiate)(
            name.as_ptr(),
            fmi2CoSimulation,
            g.as_ptr(),
            r.as_ref().map_or(std::ptr::null(), |r| r.as_ptr()),
            std::ptr::null(),
            fmi2False,
            fmi2False,
        )
    }
}

/// Extracts the `resources/` of a packaged FMU into `dir/resources` and returns its `file:` URI
/// (the resource location an importer passes).
pub fn packaged_resources(
    zip: &mut zip::ZipArchive<std::fs::File>,
    dir: &std::path::Path,
) -> String {
    use std::io::Read as _;
    let resources = dir.join("resources");
    std::fs::create_dir_all(&resources).unwrap();
    let names: Vec<String> = zip
        .file_names()
        .filter_map(|n| n.ok().map(|n| n.into_owned()))
        .filter(|n| n.starts_with("resources/") && !n.ends_with('/'))
        .collect();
    for n in names {
        let mut bytes = Vec::new();
        zip.by_name(&n).unwrap().read_to_end(&mut bytes).unwrap();
        std::fs::write(dir.join(&n), bytes).unwrap();
    }
    format!("file://{}", resources.display())
}
