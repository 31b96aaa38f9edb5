//! Every packaged FMU (`target/fmu/*.fmu`, built by `cargo xtask fmu`) loaded by the `fmi` crate
//! and run through its golden trajectories of `tests/golden/` (the default experiment, and the
//! variant with other start values) as fmpy runs them: the inputs of row n−1 set at the start of
//! the step to t_n, the outputs read at its end; compared with the engine's values to 1e-9.

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiImport;
use fmi_crate_import::{Golden, root};
use std::path::PathBuf;

/// SPEC's check values support 1e-9, the tolerance of the Rust and Python golden tests: the FMU
/// does the engine's arithmetic, so a larger difference is a bug in an importer or the FMI layer.
const TOL: f64 = 1e-9;

/// The inputs a golden trajectory drives (the motion-driven default scenario).
const INPUTS: [&str; 3] = ["angle_in", "speed_in", "accel_in"];

fn packaged() -> Vec<PathBuf> {
    let dir = root().join("target/fmu");
    let mut fmus: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e} (run `cargo xtask fmu`)", dir.display()))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "fmu"))
        .collect();
    fmus.sort();
    fmus
}

/// The worst relative difference |got − want| / (1 + |want|) over the run, after asserting
/// that every output is within TOL.
fn run_golden(import: &Fmi2Import, g: &Golden, what: &str) -> f64 {
    let md = import.model_description();
    let vr = |name: &str| {
        md.model_variable_by_name(name)
            .unwrap_or_else(|_| panic!("{what}: no variable {name}"))
            .value_reference
    };
    let mut inst = import.instantiate_cs("fmi-crate", false, false).unwrap();
    inst.setup_experiment(None, g.rows[0][0], None).unwrap();
    for (name, value) in &g.start_values {
        inst.set_real(&[vr(name)], &[*value]).unwrap();
    }
    inst.enter_initialization_mode().unwrap();
    let input_cols: Vec<usize> = INPUTS.iter().map(|n| g.column(n).unwrap()).collect();
    let input_vrs: Vec<u32> = INPUTS.iter().map(|n| vr(n)).collect();
    let inputs = |row: &[f64]| -> Vec<f64> { input_cols.iter().map(|&j| row[j]).collect() };
    inst.set_real(&input_vrs, &inputs(&g.rows[0])).unwrap();
    inst.exit_initialization_mode().unwrap();
    let (out_cols, out_vrs): (Vec<usize>, Vec<u32>) = g
        .header
        .iter()
        .enumerate()
        .filter(|(_, h)| *h != "time" && !INPUTS.contains(&h.as_str()))
        .map(|(j, h)| (j, vr(h)))
        .unzip();
    let mut got = vec![0.0; out_vrs.len()];
    let mut worst = 0.0f64;
    for (n, row) in g.rows.iter().enumerate() {
        if n > 0 {
            let prev = &g.rows[n - 1];
            inst.set_real(&input_vrs, &inputs(prev)).unwrap();
            inst.do_step(prev[0], row[0] - prev[0], true).unwrap();
        }
        inst.get_real(&out_vrs, &mut got).unwrap();
        for (&j, x) in out_cols.iter().zip(&got) {
            let err = (x - row[j]).abs() / (1.0 + row[j].abs());
            assert!(
                err <= TOL,
                "{what}: {} at t = {}: {x} vs {}",
                g.header[j],
                row[0],
                row[j]
            );
            worst = worst.max(err);
        }
    }
    inst.terminate().unwrap();
    worst
}

#[test]
fn every_packaged_fmu_with_a_golden_trajectory_reproduces_it_through_the_fmi_crate() {
    let fmus = packaged();
    assert!(
        !fmus.is_empty(),
        "no target/fmu/*.fmu: run `cargo xtask fmu`"
    );
    let mut checked = Vec::new();
    for fmu in &fmus {
        let id = fmu.file_stem().unwrap().to_string_lossy().into_owned();
        let import: Fmi2Import = fmi::import::from_path(fmu).unwrap();
        let cs = import.model_description().co_simulation.as_ref().unwrap();
        assert_eq!(cs.model_identifier, id);
        for kind in ["default", "variant"] {
            let name = format!("{id}_{kind}.csv");
            if !root().join("tests/golden").join(&name).exists() {
                continue;
            }
            let g = Golden::read(&name).unwrap();
            let worst = run_golden(&import, &g, &name);
            println!(
                "{name}: {} rows, worst relative difference {worst:.2e}",
                g.rows.len()
            );
            checked.push(name);
        }
    }
    // The mechanisms have golden trajectories (tests/golden/README.md); every one is run.
    for id in ["TripleSLE", "DoubleHoopTruss"] {
        for kind in ["default", "variant"] {
            let name = format!("{id}_{kind}.csv");
            assert!(
                checked.contains(&name),
                "{name} was not run: is {id}.fmu packaged?"
            );
        }
    }
}

/// The bus has no golden file: its default experiment (at rest) is run with a constant torque
/// about its principal axis x, whose motion is known in closed form: ω_x = τ t / I_xx,
/// attitude q = (cos(φ/2), sin(φ/2), 0, 0) with φ = τ t² / (2 I_xx), the centre of mass at rest.
#[test]
fn the_bus_through_the_fmi_crate_turns_as_a_rigid_body_under_a_constant_torque() {
    use fmi::schema::fmi2::ScalarVariableElement;
    let fmu = root().join("target/fmu/SpacecraftBus.fmu");
    let import: Fmi2Import = fmi::import::from_path(&fmu)
        .unwrap_or_else(|e| panic!("{}: {e} (run `cargo xtask fmu`)", fmu.display()));
    let md = import.model_description();
    let var = |name: &str| {
        md.model_variable_by_name(name)
            .unwrap_or_else(|_| panic!("SpacecraftBus: no variable {name}"))
    };
    let start = |name: &str| match &var(name).elem {
        ScalarVariableElement::Real(r) => r.start.unwrap(),
        other => panic!("{name}: {other:?}"),
    };
    let (i_xx, i_xy, i_zx) = (
        start("inertia[1]"),
        start("inertia[4]"),
        start("inertia[6]"),
    );
    assert!(
        i_xx > 0.0 && i_xy == 0.0 && i_zx == 0.0,
        "x is not a principal axis"
    );
    let exp = md.default_experiment.as_ref().unwrap();
    let (t0, t1, h) = (exp.start_time(), exp.stop_time(), exp.step_size().unwrap());
    let tau = 10.0; // N·m about x
    let mut inst = import.instantiate_cs("fmi-crate", false, false).unwrap();
    inst.setup_experiment(None, t0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.set_real(&[var("torque[1]").value_reference], &[tau])
        .unwrap();
    inst.exit_initialization_mode().unwrap();
    let names = [
        "omega[1]",
        "omega[2]",
        "omega[3]",
        "quaternion[1]",
        "quaternion[2]",
        "quaternion[3]",
        "quaternion[4]",
        "position[1]",
        "position[2]",
        "position[3]",
    ];
    let vrs: Vec<u32> = names.iter().map(|n| var(n).value_reference).collect();
    let mut got = vec![0.0; vrs.len()];
    let n = ((t1 - t0) / h).round() as usize;
    for k in 0..=n {
        let t = t0 + k as f64 * h;
        if k > 0 {
            inst.do_step(t0 + (k - 1) as f64 * h, h, true).unwrap();
        }
        inst.get_real(&vrs, &mut got).unwrap();
        let phi = tau * t * t / (2.0 * i_xx);
        let want = [
            tau * t / i_xx,
            0.0,
            0.0,
            (phi / 2.0).cos(),
            (phi / 2.0).sin(),
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
        ];
        for ((name, x), w) in names.iter().zip(&got).zip(want) {
            assert!(
                (x - w).abs() <= TOL * (1.0 + w.abs()),
                "SpacecraftBus t = {t}: {name} {x} vs {w}"
            );
        }
    }
    inst.terminate().unwrap();
}
