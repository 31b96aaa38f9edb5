//! Loads the probe's cdylib as a host would (dlopen), instantiates it for co-simulation, steps
//! it once, then calls `fmi3GetFMUState` (a `todo!()` in fmi-export 0.3.0) in a child process,
//! and reports how that child ended.

use std::ffi::{CString, c_char, c_void};
use std::os::unix::process::ExitStatusExt as _;
use std::process::Command;

type Instantiate = unsafe extern "C" fn(
    *const c_char,
    *const c_char,
    *const c_char,
    bool,
    bool,
    bool,
    bool,
    *const u32,
    usize,
    *mut c_void,
    Option<unsafe extern "C" fn(*mut c_void, i32, *const c_char, *const c_char)>,
    *mut c_void,
) -> *mut c_void;
type InitMode = unsafe extern "C" fn(*mut c_void, bool, f64, f64, bool, f64) -> i32;
type Plain = unsafe extern "C" fn(*mut c_void) -> i32;
type DoStep = unsafe extern "C" fn(
    *mut c_void,
    f64,
    f64,
    bool,
    *mut bool,
    *mut bool,
    *mut bool,
    *mut f64,
) -> i32;
type GetState = unsafe extern "C" fn(*mut c_void, *mut *mut c_void) -> i32;

unsafe extern "C" fn log(
    _env: *mut c_void,
    status: i32,
    _category: *const c_char,
    msg: *const c_char,
) {
    // SAFETY: the FMU passes a NUL-terminated message.
    let m = unsafe { std::ffi::CStr::from_ptr(msg) }.to_string_lossy();
    eprintln!("[FMU log, status {status}] {m}");
}

fn host(lib_path: &std::path::Path) {
    // SAFETY: the probe's own cdylib; symbol types as fmi3Functions.h declares them.
    unsafe {
        let lib = libloading::Library::new(lib_path).expect("load the probe FMU");
        let token: libloading::Symbol<*const &'static str> =
            lib.get(b"FMI3_INSTANTIATION_TOKEN").unwrap();
        let token = CString::new(**token).unwrap();
        let instantiate: libloading::Symbol<Instantiate> =
            lib.get(b"fmi3InstantiateCoSimulation").unwrap();
        let name = CString::new("probe").unwrap();
        let resources = CString::new("/tmp").unwrap();
        let c = instantiate(
            name.as_ptr(),
            token.as_ptr(),
            resources.as_ptr(),
            false,
            true,
            false,
            false,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            Some(log),
            std::ptr::null_mut(),
        );
        assert!(!c.is_null(), "fmi3InstantiateCoSimulation returned NULL");
        let enter: libloading::Symbol<InitMode> = lib.get(b"fmi3EnterInitializationMode").unwrap();
        let exit: libloading::Symbol<Plain> = lib.get(b"fmi3ExitInitializationMode").unwrap();
        let step: libloading::Symbol<DoStep> = lib.get(b"fmi3DoStep").unwrap();
        println!(
            "fmi3EnterInitializationMode -> {}",
            enter(c, false, 0.0, 0.0, false, 0.0)
        );
        println!("fmi3ExitInitializationMode -> {}", exit(c));
        let (mut a, mut b, mut d, mut t) = (false, false, false, 0.0);
        println!(
            "fmi3DoStep(0, 0.1) -> {}",
            step(c, 0.0, 0.1, true, &mut a, &mut b, &mut d, &mut t)
        );
        let get: libloading::Symbol<GetState> = lib.get(b"fmi3GetFMUState").unwrap();
        let mut state = std::ptr::null_mut();
        println!("calling fmi3GetFMUState …");
        let s = get(c, &mut state);
        println!("fmi3GetFMUState -> {s} (the host lives on)");
    }
}

fn main() {
    let exe = std::env::current_exe().unwrap();
    let lib = exe.with_file_name("libfmi_export_probe.so");
    if std::env::args().nth(1).as_deref() == Some("host") {
        host(&lib);
        return;
    }
    let out = Command::new(&exe)
        .arg("host")
        .output()
        .expect("run the host");
    print!("{}", String::from_utf8_lossy(&out.stdout));
    eprint!("{}", String::from_utf8_lossy(&out.stderr));
    match (out.status.code(), out.status.signal()) {
        (_, Some(sig)) => println!("host process killed by signal {sig} (6 = SIGABRT)"),
        (Some(code), None) => println!("host process exited with status {code}"),
        _ => println!("host process: {}", out.status),
    }
}
