//! `fmi2DoStep` plus reading every output, through the C ABI: TripleSLE (goal < 5 µs) and the
//! N = 12 DoubleHoopTruss (goal < 30 µs); and the torque-driven FMUs (issue 5): the hoop's
//! 120 s spring deployment at 10 ms steps (goal < 50 ms), a 33-minute one (goal < 0.5 s), and
//! the triple-SLE under 2 N·m for 1 s at 1 ms steps (goal < 4 ms, |β error| ≤ 2e-9 rad).
//!
//! SpacecraftBus.fmu (issue 6): one step with every output read, at h = 1 ms and 10 ms.
//!
//! Per-call cost of the FMI layer (issue 14: the handle table): a call that does no work, one
//! that reads one output, and the first from two threads on two instances at once.
//!
//! `cargo bench --bench fmi2_step`. Uses the packaged `target/fmu/<id>.fmu` binary (loaded with
//! libloading, as an importer does) when it exists, else the rlib's exports;
//! `SCREWFMU_BENCH_FMUS=<dir>` takes the FMUs from another folder (an A/B of two builds).

use criterion::{Criterion, criterion_group};
use screwfmu::fmi2::description;
use screwfmu::fmi2::ffi::*;
use screwfmu::sim::MechanismKind;
use screwfmu::variables::{Causality, VarType, VariableTable};
use std::ffi::CString;
use std::io::Read as _;
use std::ptr::null;

type Instantiate = unsafe extern "C" fn(
    fmi2String,
    fmi2Type,
    fmi2String,
    fmi2String,
    *const fmi2CallbackFunctions,
    fmi2Boolean,
    fmi2Boolean,
) -> fmi2Component;
type Simple = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
type Setup = unsafe extern "C" fn(
    fmi2Component,
    fmi2Boolean,
    fmi2Real,
    fmi2Real,
    fmi2Boolean,
    fmi2Real,
) -> fmi2Status;
type GetReal = unsafe extern "C" fn(fmi2Component, *const u32, usize, *mut f64) -> fmi2Status;
type SetReal = unsafe extern "C" fn(fmi2Component, *const u32, usize, *const f64) -> fmi2Status;
type GetInt = unsafe extern "C" fn(fmi2Component, *const u32, usize, *mut i32) -> fmi2Status;
type DoStep = unsafe extern "C" fn(fmi2Component, f64, f64, fmi2Boolean) -> fmi2Status;
type SetInt = unsafe extern "C" fn(fmi2Component, *const u32, usize, *const i32) -> fmi2Status;
type Free = unsafe extern "C" fn(fmi2Component);
type RealStatus = unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut f64) -> fmi2Status;
type GetState = unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status;
type StateSize = unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut usize) -> fmi2Status;
type Serialize =
    unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut fmi2Byte, usize) -> fmi2Status;
type Deserialize =
    unsafe extern "C" fn(fmi2Component, *const fmi2Byte, usize, *mut fmi2FMUstate) -> fmi2Status;

struct Fns {
    inst: Instantiate,
    setup: Setup,
    enter: Simple,
    exit: Simple,
    get: GetReal,
    set: SetReal,
    geti: GetInt,
    seti: SetInt,
    step: DoStep,
    free: Free,
    real_status: RealStatus,
    get_state: GetState,
    free_state: GetState,
    state_size: StateSize,
    serialize: Serialize,
    deserialize: Deserialize,
}

/// The packaged FMU `<id>.fmu`: in `SCREWFMU_BENCH_FMUS` (another folder of packaged FMUs, for
/// an A/B against an older build) or `target/fmu`.
fn fmu_path(id: &str) -> std::path::PathBuf {
    let dir = std::env::var_os("SCREWFMU_BENCH_FMUS").map_or_else(
        || std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/fmu"),
        std::path::PathBuf::from,
    );
    dir.join(format!("{id}.fmu"))
}

/// An FMU made from a mechanism file (`cargo xtask fmu --mechanism FILE`): its `resources/`
/// extracted to a temporary folder (the `file:` URI a host passes to `fmi2Instantiate`) and the
/// mechanism as its binary makes it from them. `None` if the FMU is not packaged.
fn file_fmu(id: &str) -> Option<(CString, screwfmu::sim::Mechanism)> {
    use screwfmu::fmi2::unit::MECHANISM_FILE;
    let mut z = zip::ZipArchive::new(std::fs::File::open(fmu_path(id)).ok()?).unwrap();
    let mut bytes = Vec::new();
    z.by_name(&format!("resources/{MECHANISM_FILE}"))
        .unwrap()
        .read_to_end(&mut bytes)
        .unwrap();
    let dir = std::env::temp_dir().join(format!("screwfmu-bench-{id}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join(MECHANISM_FILE), &bytes).unwrap();
    let mech =
        screwfmu::sim::Mechanism::from_file_bytes(&bytes, "resources/mechanism.toml").unwrap();
    let uri = CString::new(format!("file://{}", dir.display())).unwrap();
    Some((uri, mech))
}

/// A criterion group's function.
type Group = fn(&mut Criterion);

/// The GUID and the value references by name of the packaged FMU `<id>.fmu`, from its own
/// `modelDescription.xml` (for an A/B against a build whose variable table is not today's).
fn fmu_description(id: &str) -> Option<(CString, std::collections::HashMap<String, u32>)> {
    let mut z = zip::ZipArchive::new(std::fs::File::open(fmu_path(id)).ok()?).ok()?;
    let mut xml = String::new();
    z.by_name("modelDescription.xml")
        .ok()?
        .read_to_string(&mut xml)
        .ok()?;
    let attr = |s: &str, name: &str| -> Option<String> {
        let start = s.find(&format!(" {name}=\""))? + name.len() + 3;
        Some(s[start..start + s[start..].find('"')?].to_string())
    };
    let guid = CString::new(attr(&xml, "guid")?).ok()?;
    let vrs = xml
        .split("<ScalarVariable")
        .skip(1)
        .filter_map(|v| Some((attr(v, "name")?, attr(v, "valueReference")?.parse().ok()?)))
        .collect();
    Some((guid, vrs))
}

fn load(id: &str) -> (Option<libloading::Library>, Fns, &'static str) {
    let fmu = fmu_path(id);
    if let Ok(f) = std::fs::File::open(&fmu) {
        let mut z = zip::ZipArchive::new(f).unwrap();
        let mut bin = Vec::new();
        z.by_name(&format!("binaries/linux64/{id}.so"))
            .unwrap()
            .read_to_end(&mut bin)
            .unwrap();
        let so =
            std::env::temp_dir().join(format!("screwfmu-bench-{id}-{}.so", std::process::id()));
        std::fs::write(&so, bin).unwrap();
        // SAFETY: our own FMU binary; the symbols have these C types (checked by a test).
        unsafe {
            let lib = libloading::Library::new(&so).unwrap();
            let fns = Fns {
                inst: *lib.get(b"fmi2Instantiate\0").unwrap(),
                setup: *lib.get(b"fmi2SetupExperiment\0").unwrap(),
                enter: *lib.get(b"fmi2EnterInitializationMode\0").unwrap(),
                exit: *lib.get(b"fmi2ExitInitializationMode\0").unwrap(),
                get: *lib.get(b"fmi2GetReal\0").unwrap(),
                set: *lib.get(b"fmi2SetReal\0").unwrap(),
                geti: *lib.get(b"fmi2GetInteger\0").unwrap(),
                seti: *lib.get(b"fmi2SetInteger\0").unwrap(),
                step: *lib.get(b"fmi2DoStep\0").unwrap(),
                free: *lib.get(b"fmi2FreeInstance\0").unwrap(),
                real_status: *lib.get(b"fmi2GetRealStatus\0").unwrap(),
                get_state: *lib.get(b"fmi2GetFMUstate\0").unwrap(),
                free_state: *lib.get(b"fmi2FreeFMUstate\0").unwrap(),
                state_size: *lib.get(b"fmi2SerializedFMUstateSize\0").unwrap(),
                serialize: *lib.get(b"fmi2SerializeFMUstate\0").unwrap(),
                deserialize: *lib.get(b"fmi2DeSerializeFMUstate\0").unwrap(),
            };
            return (Some(lib), fns, "packaged binary");
        }
    }
    use screwfmu::fmi2::exports::*;
    let fns = Fns {
        inst: fmi2_instantiate,
        setup: fmi2_setup_experiment,
        enter: fmi2_enter_initialization_mode,
        exit: fmi2_exit_initialization_mode,
        get: fmi2_get_real,
        set: fmi2_set_real,
        geti: fmi2_get_integer,
        seti: fmi2_set_integer,
        step: fmi2_do_step,
        free: fmi2_free_instance,
        real_status: fmi2_get_real_status,
        get_state: fmi2_get_fmu_state,
        free_state: fmi2_free_fmu_state,
        state_size: fmi2_serialized_fmu_state_size,
        serialize: fmi2_serialize_fmu_state,
        deserialize: fmi2_de_serialize_fmu_state,
    };
    (None, fns, "rlib exports (FMU not packaged)")
}

fn bench(c: &mut Criterion) {
    // Periodic commands that stay inside the drive range for any t.
    let sle = |t: f64| [0.8 + 0.5 * t.sin(), 0.5 * t.cos(), -0.5 * t.sin()];
    let hoop = |t: f64| [1.0 + 0.5 * t.sin(), 0.5 * t.cos(), -0.5 * t.sin()];
    bench_fmu(c, "", MechanismKind::TripleSle.mechanism(), None, &sle);
    bench_fmu(
        c,
        "",
        MechanismKind::DoubleHoop { n: 12 }.mechanism(),
        None,
        &hoop,
    );
}

/// Issue 10: the FMU packaged from `examples/mechanisms/sle3.toml` (`cargo xtask fmu --mechanism
/// examples/mechanisms/sle3.toml`: `target/fmu/TripleSLE_file.fmu`) beside the built-in
/// TripleSLE, the same loop (set 3 inputs + `fmi2DoStep` + get every Real output and `dof`).
fn bench_file(c: &mut Criterion) {
    let sle = |t: f64| [0.8 + 0.5 * t.sin(), 0.5 * t.cos(), -0.5 * t.sin()];
    let Some((uri, mech)) = file_fmu(FILE_SLE3) else {
        eprintln!("fmi2_step: {FILE_SLE3}.fmu not packaged: skipping the FMU-from-a-file group");
        return;
    };
    let group = "FMU from a file: ";
    bench_fmu(c, group, MechanismKind::TripleSle.mechanism(), None, &sle);
    bench_fmu(c, group, mech, Some(&uri), &sle);
}

/// The model identifier of the FMU packaged from `examples/mechanisms/sle3.toml`.
const FILE_SLE3: &str = "TripleSLE_file";

/// An initialized motion-driven instance with `command(0)` as its start inputs.
fn motion_instance(
    f: &Fns,
    guid: &CString,
    resource: Option<&CString>,
    inputs: &[u32],
    command: &dyn Fn(f64) -> [f64; 3],
) -> fmi2Component {
    let name = CString::new("bench").unwrap();
    // SAFETY: the FMI calling sequence with valid arguments.
    unsafe {
        let comp = (f.inst)(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            resource.map_or(null(), |r| r.as_ptr()),
            null(),
            0,
            0,
        );
        assert!(!comp.is_null());
        assert_eq!((f.setup)(comp, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!((f.enter)(comp), fmi2OK);
        assert_eq!(
            (f.set)(comp, inputs.as_ptr(), 3, command(0.0).as_ptr()),
            fmi2OK
        );
        assert_eq!((f.exit)(comp), fmi2OK);
        comp
    }
}

/// One motion-driven step with every output read, named `{prefix}{id} …`.
fn bench_fmu(
    c: &mut Criterion,
    prefix: &str,
    mech: screwfmu::sim::Mechanism,
    resource: Option<&CString>,
    command: &dyn Fn(f64) -> [f64; 3],
) {
    let id = mech.model_identifier.clone();
    let (_lib, f, what) = load(&id);
    eprintln!("fmi2_step: {id}: using the {what}");
    let table = VariableTable::new(mech);
    let guid = CString::new(description::guid(&table)).unwrap();
    let reals: Vec<u32> = table
        .vars
        .iter()
        .filter(|v| v.causality == Causality::Output && v.ty == VarType::Real)
        .map(|v| v.vr)
        .collect();
    let dof = [table.by_name("dof").unwrap().vr];
    let inputs: Vec<u32> = ["angle_in", "speed_in", "accel_in"]
        .iter()
        .map(|n| table.by_name(n).unwrap().vr)
        .collect();
    let mut out = vec![0.0; reals.len()];
    let mut d = [0i32];
    let h = 1e-3;
    let comp = motion_instance(&f, &guid, resource, &inputs, command);
    // SAFETY: the FMI calling sequence with valid arguments on a live instance.
    unsafe {
        let mut k: u64 = 0;
        c.bench_function(
            &format!(
                "{prefix}{id} set 3 inputs + fmi2DoStep + get {} Real and 1 Integer outputs",
                reals.len()
            ),
            |b| {
                b.iter(|| {
                    let t = k as f64 * h;
                    let cmd = command(t);
                    (f.set)(comp, inputs.as_ptr(), 3, cmd.as_ptr());
                    let s = (f.step)(comp, t, (k + 1) as f64 * h - t, 1);
                    assert_eq!(s, fmi2OK);
                    (f.get)(comp, reals.as_ptr(), reals.len(), out.as_mut_ptr());
                    (f.geti)(comp, dof.as_ptr(), 1, d.as_mut_ptr());
                    k += 1;
                    std::hint::black_box(out[3])
                })
            },
        );
    }
}

/// The engine alone, for comparison: the kinematic update and a full output evaluation.
fn engine(c: &mut Criterion) {
    use screwfmu::sim::Simulation;
    let mech = MechanismKind::TripleSle.mechanism();
    let mut sim = Simulation::new(&mech, &mech.default_values(), 0.8).unwrap();
    let mut out = vec![0.0; sim.layout().len()];
    let mut k = 0u64;
    c.bench_function(
        "TripleSLE Simulation::evaluate (all outputs, new angle)",
        |b| {
            b.iter(|| {
                k += 1;
                let q = 0.8 + 1e-9 * (k % 1000) as f64;
                sim.evaluate(q, 0.5, 0.1, &mut out).unwrap();
                std::hint::black_box(out[3])
            })
        },
    );
    let model = screwfmu::mechanisms::sle3::build(&Default::default()).unwrap();
    let mut data = screwfmu::model::Data::new(&model);
    c.bench_function("TripleSLE kinematics::update", |b| {
        b.iter(|| {
            k += 1;
            let q = 0.8 + 1e-9 * (k % 1000) as f64;
            screwfmu::kinematics::update(&model, &mut data, q).unwrap();
            std::hint::black_box(data.kappa[3])
        })
    });
}

/// A torque-driven instance (driveMode = 1) initialized with `reals` start values and, if
/// given, the integrator tolerance.
fn torque_instance(
    f: &Fns,
    table: &VariableTable,
    guid: &CString,
    reals: &[(&str, f64)],
    tol: Option<f64>,
) -> fmi2Component {
    let name = CString::new("bench").unwrap();
    let vr = |n: &str| table.by_name(n).unwrap().vr;
    // SAFETY: the FMI calling sequence with valid arguments.
    unsafe {
        let comp = (f.inst)(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            null(),
            null(),
            0,
            0,
        );
        assert!(!comp.is_null());
        assert_eq!((f.seti)(comp, &vr("driveMode"), 1, &1), fmi2OK);
        for (n, x) in reals {
            assert_eq!((f.set)(comp, &vr(n), 1, x), fmi2OK);
        }
        let (defined, t) = (i32::from(tol.is_some()), tol.unwrap_or(0.0));
        assert_eq!((f.setup)(comp, defined, t, 0.0, 0, 0.0), fmi2OK);
        assert_eq!((f.enter)(comp), fmi2OK);
        let s = (f.exit)(comp);
        assert!(s == fmi2OK || s == fmi2Warning);
        comp
    }
}

/// `n` steps of `h` reading `angle` and `speed` after each; frees the instance; the last angle.
fn torque_run(f: &Fns, comp: fmi2Component, read: &[u32; 2], n: usize, h: f64) -> f64 {
    let mut out = [0.0; 2];
    // SAFETY: a live, initialized instance, freed once at the end.
    unsafe {
        for k in 0..n {
            let t = k as f64 * h;
            let s = (f.step)(comp, t, (k + 1) as f64 * h - t, 1);
            assert_eq!(s, fmi2OK);
            (f.get)(comp, read.as_ptr(), 2, out.as_mut_ptr());
        }
        (f.free)(comp);
    }
    out[0]
}

fn torque(c: &mut Criterion) {
    use criterion::BatchSize;
    // The hoop: a preloaded damped spring from 10° at rest (as benches/forward.rs), latching at φ.
    let mech = MechanismKind::DoubleHoop { n: 12 }.mechanism();
    let (_lib, f, what) = load(&mech.model_identifier);
    eprintln!("fmi2_step torque: DoubleHoopTruss: using the {what}");
    let table = VariableTable::new(mech);
    let guid = CString::new(description::guid(&table)).unwrap();
    let read = [
        table.by_name("angle").unwrap().vr,
        table.by_name("speed").unwrap().vr,
    ];
    let spring = [
        ("damping", 2.0),
        ("spring_stiffness", 0.05),
        ("spring_preload", 0.4),
        ("spring_reference", 10f64.to_radians()),
        ("angle_start", 10f64.to_radians()),
        ("speed_start", 0.0),
    ];
    let q = torque_run(
        &f,
        torque_instance(&f, &table, &guid, &spring, None),
        &read,
        12_000,
        0.01,
    );
    eprintln!(
        "hoop spring deployment through the FMU: theta(120 s) = {:.9} deg",
        q.to_degrees()
    );
    let mut g = c.benchmark_group("torque-driven FMU");
    g.sample_size(10);
    for (label, n) in [("120 s", 12_000), ("33 min", 198_000)] {
        g.bench_function(
            format!(
                "DoubleHoopTruss N = 12 spring deployment, {label} at 10 ms steps, read angle+speed"
            ),
            |b| {
                b.iter_batched(
                    || torque_instance(&f, &table, &guid, &spring, None),
                    |comp| std::hint::black_box(torque_run(&f, comp, &read, n, 0.01)),
                    BatchSize::PerIteration,
                )
            },
        );
    }
    // The triple-SLE of issue 5: β0 = 0.3 rad at rest, constant 2 N·m, gravity on (default).
    let mech = MechanismKind::TripleSle.mechanism();
    let (_lib2, f2, what) = load(&mech.model_identifier);
    eprintln!("fmi2_step torque: TripleSLE: using the {what}");
    let table = VariableTable::new(mech.clone());
    let guid = CString::new(description::guid(&table)).unwrap();
    let read = [
        table.by_name("angle").unwrap().vr,
        table.by_name("speed").unwrap().vr,
    ];
    let start = [
        ("angle_start", 0.3),
        ("speed_start", 0.0),
        ("torque_in", 2.0),
    ];
    let reference = torque_run(
        &f2,
        torque_instance(&f2, &table, &guid, &start, Some(1e-14)),
        &read,
        1000,
        1e-3,
    );
    eprintln!("TripleSLE 2 N.m through the FMU, tolerance 1e-14: beta(1 s) = {reference:?}");
    for tol in [None, Some(1e-9)] {
        let q = torque_run(
            &f2,
            torque_instance(&f2, &table, &guid, &start, tol),
            &read,
            1000,
            1e-3,
        );
        let label = tol.map_or("default 1e-10".to_string(), |t| format!("{t:e}"));
        eprintln!(
            "TripleSLE 2 N.m through the FMU, tolerance {label}: |beta(1 s) - reference(1e-14)| = {:.2e} rad",
            (q - reference).abs()
        );
        g.bench_function(
            format!("TripleSLE 2 N.m from 0.3 rad, 1 s at 1 ms steps, read angle+speed, tolerance {label}"),
            |b| {
                b.iter_batched(
                    || torque_instance(&f2, &table, &guid, &start, tol),
                    |comp| std::hint::black_box(torque_run(&f2, comp, &read, 1000, 1e-3)),
                    BatchSize::PerIteration,
                )
            },
        );
    }
    // The same run through the engine alone (the model, evaluator and forward configuration
    // the FMU builds), in the same criterion run.
    let eng = engine_setup(&mech);
    let q = engine_run(&eng, 1000, 1e-3);
    eprintln!(
        "TripleSLE 2 N.m, engine alone (dynamics::forward::advance): |beta(1 s) - reference(1e-14)| = {:.2e} rad",
        (q - reference).abs()
    );
    g.bench_function(
        "TripleSLE 2 N.m from 0.3 rad, 1 s at 1 ms steps, engine alone (dynamics::forward)",
        |b| b.iter(|| std::hint::black_box(engine_run(&eng, 1000, 1e-3))),
    );
    g.finish();
}

/// SpacecraftBus.fmu: `fmi2SetReal` of the 6 inputs + `fmi2DoStep` + `fmi2GetReal` of the 32
/// outputs, at h = 1 ms (one RK4 substep) and h = 10 ms (ten); then with a rigid load (the
/// 10 `load.*` inputs set too, nonzero: the 6×6 combined solve at every RK4 stage).
fn bus(c: &mut Criterion) {
    use screwfmu::variables::bus::BusTable;
    let id = screwfmu::variables::bus::MODEL_IDENTIFIER;
    let (_lib, f, what) = load(id);
    eprintln!("fmi2_step: {id}: using the {what}");
    let table = BusTable::new();
    let guid = CString::new(description::guid(&table)).unwrap();
    let name = CString::new("bench").unwrap();
    let outs: Vec<u32> = table
        .vars
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| v.vr)
        .collect();
    let inputs: Vec<u32> = [
        "force[1]",
        "force[2]",
        "force[3]",
        "torque[1]",
        "torque[2]",
        "torque[3]",
    ]
    .iter()
    .map(|n| table.by_name(n).unwrap().vr)
    .collect();
    // force, torque, load.mass, load.com[1..3], load.inertia[1..6]: the input vector's order.
    let all_inputs: Vec<u32> = table
        .vars
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .map(|v| v.vr)
        .collect();
    assert_eq!(all_inputs.len(), 16);
    assert_eq!(all_inputs[..6], inputs[..]);
    let omega0 = [
        table.by_name("omega_start[1]").unwrap().vr,
        table.by_name("omega_start[3]").unwrap().vr,
    ];
    let mut out = vec![0.0; outs.len()];
    let mut g = c.benchmark_group("SpacecraftBus");
    for (h, with_load) in [(1e-3, false), (1e-2, false), (1e-3, true), (1e-2, true)] {
        // SAFETY: the FMI calling sequence with valid arguments; the instance is freed.
        unsafe {
            let comp = (f.inst)(
                name.as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                null(),
                null(),
                0,
                0,
            );
            assert!(!comp.is_null());
            assert_eq!(
                (f.set)(comp, omega0.as_ptr(), 2, [0.1, -0.2].as_ptr()),
                fmi2OK
            );
            assert_eq!((f.setup)(comp, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
            assert_eq!((f.enter)(comp), fmi2OK);
            assert_eq!((f.exit)(comp), fmi2OK);
            let mut k: u64 = 0;
            let label = if with_load {
                format!(
                    "set 16 inputs (rigid load) + fmi2DoStep(h = {} ms) + get {} outputs",
                    h * 1e3,
                    outs.len()
                )
            } else {
                format!(
                    "set 6 inputs + fmi2DoStep(h = {} ms) + get {} outputs",
                    h * 1e3,
                    outs.len()
                )
            };
            g.bench_function(label, |b| {
                b.iter(|| {
                    let t = k as f64 * h;
                    let s = (0.3 * t).sin();
                    // A hoop-like rigid load: 60 kg, 1.5 m out, its mass properties
                    // changing a little every step (as a deploying mechanism's do).
                    let load = [
                        10.0 * s,
                        2.0,
                        -s,
                        0.5,
                        s,
                        0.1,
                        60.0,
                        0.1,
                        0.0,
                        1.5 + 0.01 * s,
                        200.0 + s,
                        210.0,
                        40.0,
                        0.0,
                        1.0,
                        -9.0,
                    ];
                    if with_load {
                        (f.set)(comp, all_inputs.as_ptr(), 16, load.as_ptr());
                    } else {
                        (f.set)(comp, inputs.as_ptr(), 6, load.as_ptr());
                    }
                    let st = (f.step)(comp, t, (k + 1) as f64 * h - t, 1);
                    assert_eq!(st, fmi2OK);
                    (f.get)(comp, outs.as_ptr(), outs.len(), out.as_mut_ptr());
                    k += 1;
                    std::hint::black_box(out[3])
                })
            });
            (f.free)(comp);
        }
    }
    g.finish();
}

criterion_group!(benches, bench, engine, torque, bus, call_cost, bench_file);

/// `SCREWFMU_COUNT_CALLS=N cargo bench --bench fmi2_step` makes N `fmi2GetRealStatus` calls on
/// one TripleSLE instance and exits, without criterion: run it under `valgrind --tool=callgrind`
/// with N = 0 and N = 100 000, and the difference of the two instruction counts over 100 000 is
/// the instructions per call (machine-load independent, unlike the timings).
///
/// `SCREWFMU_COUNT_STEPS=N` does the same with N TripleSLE steps of the first benchmark (set 3
/// inputs, `fmi2DoStep`, get every Real output and `dof`).
fn count_calls(n: u64, steps: bool) {
    if steps {
        return count_steps(n, MechanismKind::TripleSle.mechanism(), None, &SLE_COMMAND);
    }
    let mech = MechanismKind::TripleSle.mechanism();
    let (_lib, f, what) = load(&mech.model_identifier);
    let table = VariableTable::new(mech);
    let guid = CString::new(description::guid(&table)).unwrap();
    let a = torque_instance(&f, &table, &guid, &[], None);
    let mut t = 0.0;
    for _ in 0..n {
        // SAFETY: a live instance and a valid out pointer.
        let s = unsafe { (f.real_status)(a, fmi2LastSuccessfulTime, &mut t) };
        std::hint::black_box(s);
    }
    // SAFETY: freed once.
    unsafe { (f.free)(a) };
    eprintln!("fmi2_step: {n} calls of fmi2GetRealStatus through the {what}");
}

/// What the FMU builds from a mechanism's default values for the torque-driven run: the model
/// with its evaluator and the forward-dynamics configuration.
type Engine = (
    screwfmu::mechanisms::catalogue::Built,
    screwfmu::dynamics::forward::ForwardConfig,
);

fn engine_setup(mech: &screwfmu::sim::Mechanism) -> Engine {
    let built = mech.build_with_evaluator(&mech.default_values()).unwrap();
    let cfg = mech
        .forward_config(&mech.default_values(), &mech.forward_defaults())
        .unwrap();
    (built, cfg)
}

/// `n` motion-driven steps of the first benchmark (set 3 inputs, `fmi2DoStep`, get every Real
/// output and `dof`) through `mech`'s packaged FMU (`resource`: its resources' URI, for an FMU
/// from a file). `SCREWFMU_COUNT_FILE_STEPS=N`: the same through `TripleSLE_file.fmu`;
/// `SCREWFMU_COUNT_HOOP_STEPS=N`: through the N = 12 DoubleHoopTruss (the command of [`bench`]).
fn count_steps(
    n: u64,
    mech: screwfmu::sim::Mechanism,
    resource: Option<&CString>,
    command: &dyn Fn(f64) -> [f64; 3],
) {
    let (_lib, f, what) = load(&mech.model_identifier);
    let table = VariableTable::new(mech);
    let guid = CString::new(description::guid(&table)).unwrap();
    let reals: Vec<u32> = table
        .vars
        .iter()
        .filter(|v| v.causality == Causality::Output && v.ty == VarType::Real)
        .map(|v| v.vr)
        .collect();
    let dof = [table.by_name("dof").unwrap().vr];
    let inputs: Vec<u32> = ["angle_in", "speed_in", "accel_in"]
        .iter()
        .map(|n| table.by_name(n).unwrap().vr)
        .collect();
    let mut out = vec![0.0; reals.len()];
    let mut d = [0i32];
    let c = motion_instance(&f, &guid, resource, &inputs, command);
    // SAFETY: the FMI calling sequence with valid arguments; freed once.
    unsafe {
        for k in 0..n {
            let t = k as f64 * 1e-3;
            (f.set)(c, inputs.as_ptr(), 3, command(t).as_ptr());
            assert_eq!((f.step)(c, t, (k + 1) as f64 * 1e-3 - t, 1), fmi2OK);
            (f.get)(c, reals.as_ptr(), reals.len(), out.as_mut_ptr());
            (f.geti)(c, dof.as_ptr(), 1, d.as_mut_ptr());
        }
        (f.free)(c);
    }
    eprintln!(
        "fmi2_step: {n} {} steps through the {what}, {} Real outputs",
        table.mechanism.model_identifier,
        reals.len()
    );
}

/// The motion-driven commands of [`bench`] (periodic, inside the drive ranges for any t).
const SLE_COMMAND: fn(f64) -> [f64; 3] = |t| [0.8 + 0.5 * t.sin(), 0.5 * t.cos(), -0.5 * t.sin()];
const HOOP_COMMAND: fn(f64) -> [f64; 3] = |t| [1.0 + 0.5 * t.sin(), 0.5 * t.cos(), -0.5 * t.sin()];

/// `SCREWFMU_COUNT_STATE=N`: N round trips of an FMU state through its bytes
/// (`fmi2SerializedFMUstateSize`, `fmi2SerializeFMUstate`, `fmi2DeSerializeFMUstate`,
/// `fmi2FreeFMUstate` of the copy) of the TripleSLE torque-driven run ([`SLE_TORQUE_START`])
/// after 100 steps of 1 ms with every Real output read (so the state holds the integrator's
/// state, the outputs and the step means); `SCREWFMU_COUNT_HOOP_STATE=N`: the same for the
/// N = 12 DoubleHoopTruss from its default start (4 000-odd outputs).
fn count_state(n: u64, hoop: bool) {
    let mech = if hoop {
        MechanismKind::DoubleHoop { n: 12 }.mechanism()
    } else {
        MechanismKind::TripleSle.mechanism()
    };
    let (_lib, f, what) = load(&mech.model_identifier);
    let table = VariableTable::new(mech);
    let guid = CString::new(description::guid(&table)).unwrap();
    let start: &[(&str, f64)] = if hoop { &[] } else { &SLE_TORQUE_START };
    let comp = torque_instance(&f, &table, &guid, start, None);
    let reals: Vec<u32> = table
        .vars
        .iter()
        .filter(|v| v.causality == Causality::Output && v.ty == VarType::Real)
        .map(|v| v.vr)
        .collect();
    let mut out = vec![0.0; reals.len()];
    let mut bytes = 0;
    // SAFETY: the FMI calling sequence with valid arguments; every state and the instance freed
    // once.
    unsafe {
        for k in 0..100 {
            let t = k as f64 * 1e-3;
            assert_eq!((f.step)(comp, t, 1e-3, 1), fmi2OK);
            (f.get)(comp, reals.as_ptr(), reals.len(), out.as_mut_ptr());
        }
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!((f.get_state)(comp, &mut s), fmi2OK);
        let mut buf = Vec::new();
        for _ in 0..n {
            let mut size = 0;
            assert_eq!((f.state_size)(comp, s, &mut size), fmi2OK);
            buf.resize(size, 0);
            assert_eq!((f.serialize)(comp, s, buf.as_mut_ptr(), size), fmi2OK);
            let mut copy: fmi2FMUstate = std::ptr::null_mut();
            assert_eq!((f.deserialize)(comp, buf.as_ptr(), size, &mut copy), fmi2OK);
            assert_eq!((f.free_state)(comp, &mut copy), fmi2OK);
            bytes = size;
        }
        assert_eq!((f.free_state)(comp, &mut s), fmi2OK);
        (f.free)(comp);
    }
    eprintln!(
        "fmi2_step: {n} FMU-state round trips of {} ({bytes} bytes) through the {what}",
        table.mechanism.model_identifier
    );
}

/// The triple-SLE run of issue 12's performance goal: β0 = 0.3 rad at rest, `torque_in` 2 N·m,
/// gravity on, default tolerance.
const SLE_TORQUE_START: [(&str, f64); 3] = [
    ("angle_start", 0.3),
    ("speed_start", 0.0),
    ("torque_in", 2.0),
];

/// `SCREWFMU_COUNT_TORQUE=N`: N steps of 1 ms of the TripleSLE torque-driven run
/// ([`SLE_TORQUE_START`]) through the packaged binary, reading `angle` and `speed` after each
/// (instantiation and initialization included, the same for every N: the difference of two
/// counts is the steps'). `SCREWFMU_COUNT_ENGINE=N`: the same N steps through
/// `dynamics::forward::advance` alone (the model, evaluator and configuration the FMU builds).
fn count_torque(n: usize, engine: bool) {
    let mech = MechanismKind::TripleSle.mechanism();
    if engine {
        let q = engine_run(&engine_setup(&mech), n, 1e-3);
        eprintln!("fmi2_step: {n} TripleSLE torque-driven steps through the engine: q = {q}");
        return;
    }
    let (_lib, f, what) = load(&mech.model_identifier);
    let table = VariableTable::new(mech);
    let guid = CString::new(description::guid(&table)).unwrap();
    let read = [
        table.by_name("angle").unwrap().vr,
        table.by_name("speed").unwrap().vr,
    ];
    let comp = torque_instance(&f, &table, &guid, &SLE_TORQUE_START, None);
    let q = torque_run(&f, comp, &read, n, 1e-3);
    eprintln!("fmi2_step: {n} TripleSLE torque-driven steps through the {what}: q = {q}");
}

/// `n` communication steps of `h` of the TripleSLE run ([`SLE_TORQUE_START`]) through
/// `dynamics::forward::advance` alone, on the model, evaluator and forward configuration that
/// the FMU builds from its default values; the last angle.
fn engine_run(engine: &Engine, n: usize, h: f64) -> f64 {
    use screwfmu::dynamics::forward::{self, DriveInputs, ForwardState};
    let (built, cfg) = engine;
    let (model, kin) = (&built.model, built.evaluator.as_ref());
    let mut data = screwfmu::model::Data::new(model);
    let inputs = DriveInputs::torque(2.0);
    let mut s = ForwardState::new(model, &mut data, kin, cfg, 0.0, 0.3, 0.0, inputs).unwrap();
    let mut q = 0.0;
    for k in 1..=n {
        forward::advance(model, &mut data, kin, cfg, &mut s, &inputs, k as f64 * h).unwrap();
        q = std::hint::black_box(s.current().q);
    }
    q
}

fn main() {
    let count = |var: &str| std::env::var(var).ok().and_then(|s| s.parse().ok());
    if let Some(n) = count("SCREWFMU_COUNT_TORQUE") {
        return count_torque(n as usize, false);
    }
    if let Some(n) = count("SCREWFMU_COUNT_ENGINE") {
        return count_torque(n as usize, true);
    }
    if let Some(n) = count("SCREWFMU_COUNT_CALLS") {
        return count_calls(n, false);
    }
    if let Some(n) = count("SCREWFMU_COUNT_STEPS") {
        return count_calls(n, true);
    }
    if let Some(n) = count("SCREWFMU_COUNT_FILE_STEPS") {
        let (uri, mech) = file_fmu(FILE_SLE3).expect("TripleSLE_file.fmu packaged");
        return count_steps(n, mech, Some(&uri), &SLE_COMMAND);
    }
    if let Some(n) = count("SCREWFMU_COUNT_HOOP_STEPS") {
        let hoop = MechanismKind::DoubleHoop { n: 12 }.mechanism();
        return count_steps(n, hoop, None, &HOOP_COMMAND);
    }
    if let Some(n) = count("SCREWFMU_COUNT_STATE") {
        return count_state(n, false);
    }
    if let Some(n) = count("SCREWFMU_COUNT_HOOP_STATE") {
        return count_state(n, true);
    }
    // SCREWFMU_BENCH_GROUP=<name>: that group alone (the other groups' setup instantiates FMUs
    // with today's GUIDs, which an older build's FMUs refuse).
    let groups: [(&str, Group); 7] = [
        ("bench", bench),
        ("engine", engine),
        ("torque", torque),
        ("bus", bus),
        ("call_cost", call_cost),
        ("bench_file", bench_file),
        ("all", |_| benches()),
    ];
    let only = std::env::var("SCREWFMU_BENCH_GROUP").unwrap_or_else(|_| "all".into());
    match groups.iter().find(|(name, _)| *name == only) {
        Some((_, run)) => run(&mut Criterion::default().configure_from_args()),
        None => panic!("SCREWFMU_BENCH_GROUP: one of {:?}", groups.map(|g| g.0)),
    }
    Criterion::default().configure_from_args().final_summary();
}

/// What one FMI call costs the host when the FMU does almost nothing: `fmi2GetRealStatus`
/// (`fmi2LastSuccessfulTime`) and `fmi2GetReal` of one output on an initialized TripleSLE,
/// and the same `fmi2GetRealStatus` from two threads at once, each on its own instance (wall
/// time per call and thread: a global lock would show here).
///
/// The GUID and value references come from the FMU's own `modelDescription.xml`, so that the
/// group also runs on FMUs of an older build (`SCREWFMU_BENCH_FMUS`) whose variable table differs.
fn call_cost(c: &mut Criterion) {
    let mech = MechanismKind::TripleSle.mechanism();
    let (_lib, f, what) = load(&mech.model_identifier);
    eprintln!("fmi2_step calls: TripleSLE: using the {what}");
    let table = VariableTable::new(mech);
    let (guid, vrs) = fmu_description(&table.mechanism.model_identifier).unwrap_or_else(|| {
        let vrs = table.vars.iter().map(|v| (v.name.clone(), v.vr)).collect();
        (CString::new(description::guid(&table)).unwrap(), vrs)
    });
    let angle = [vrs["angle"]];
    let instance = || {
        let name = CString::new("bench").unwrap();
        // SAFETY: the FMI calling sequence with valid arguments.
        unsafe {
            let comp = (f.inst)(
                name.as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                null(),
                null(),
                0,
                0,
            );
            assert!(!comp.is_null());
            assert_eq!((f.seti)(comp, &vrs["driveMode"], 1, &1), fmi2OK);
            assert_eq!((f.setup)(comp, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
            assert_eq!((f.enter)(comp), fmi2OK);
            let s = (f.exit)(comp);
            assert!(s == fmi2OK || s == fmi2Warning);
            comp
        }
    };
    let (a, b) = (instance(), instance());
    let mut g = c.benchmark_group("FMI call");
    let mut t = 0.0;
    g.bench_function("fmi2GetRealStatus(fmi2LastSuccessfulTime)", |bch| {
        // SAFETY: a live, initialized instance and a valid out pointer.
        bch.iter(|| unsafe { (f.real_status)(a, fmi2LastSuccessfulTime, &mut t) })
    });
    g.bench_function("fmi2GetReal of 1 output", |bch| {
        // SAFETY: as above, one-element arrays.
        bch.iter(|| unsafe { (f.get)(a, angle.as_ptr(), 1, &mut t) })
    });
    // Components are plain integers or pointers to the host: send them as such.
    let (ua, ub) = (a as usize, b as usize);
    g.bench_function(
        "fmi2GetRealStatus, 2 threads at once on 2 instances (per call and thread)",
        |bch| {
            let rs = f.real_status;
            bch.iter_custom(|n| {
                let run = move |c: usize| {
                    let c = c as fmi2Component;
                    let mut x = 0.0;
                    let t0 = std::time::Instant::now();
                    for _ in 0..n {
                        // SAFETY: as above.
                        unsafe { rs(c, fmi2LastSuccessfulTime, &mut x) };
                    }
                    t0.elapsed()
                };
                let other = std::thread::spawn(move || run(ub));
                let mine = run(ua);
                mine.max(other.join().unwrap())
            })
        },
    );
    g.finish();
    // SAFETY: freed once.
    unsafe {
        (f.free)(a);
        (f.free)(b);
    }
}
