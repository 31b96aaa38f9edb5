//! The committed model description and golden trajectories of the FMUs are current, and the FMU
//! run through its C ABI reproduces the engine.
//!
//! Regenerate with `UPDATE_EXPECT=1 cargo test --test it fmi2_golden`.

use crate::fmi2_support::*;
use screwfmu::fmi2::description;
use screwfmu::sim::{Mechanism, MechanismKind};
use screwfmu::variables::VariableTable;
use std::fmt::Write as _;
use std::path::PathBuf;

/// The golden files are written with round-trip precision on this machine kind; another libm
/// may differ in the last bits of sin/cos, amplified by the kinematic solve to ~1e-13. 1e-9 is
/// the tolerance SPEC's check values support and the one the Python side uses.
const GOLDEN_TOL: f64 = 1e-9;
/// The C ABI run and the reference do the same arithmetic on the same inputs; only the order of
/// the additions in the time grid could differ, which changes nothing here: 1e-12 is rounding.
const ABI_TOL: f64 = 1e-12;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn update() -> bool {
    std::env::var_os("UPDATE_EXPECT").is_some()
}

#[test]
fn model_description_is_current() {
    for kind in MechanismKind::ALL {
        let table = VariableTable::new(kind.mechanism());
        let xml = description::render(&table);
        let path = root()
            .join("modelDescription")
            .join(format!("{}.xml", table.mechanism.model_identifier));
        if update() {
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            std::fs::write(&path, &xml).unwrap();
        }
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            committed == xml,
            "{} is stale: run UPDATE_EXPECT=1 cargo test --test it fmi2_golden",
            path.display()
        );
        assert!(xml.contains(&format!("guid=\"{}\"", description::guid(&table))));
    }
}

/// A golden trajectory: which mechanism, which columns, with which parameter changes.
struct Golden {
    kind: MechanismKind,
    file: &'static str,
    start_values: &'static [(&'static str, f64)],
    /// Column names after `time` (inputs and outputs); `None` = every output.
    columns: Option<&'static [&'static str]>,
}

const VARIANT_COLUMNS: &[&str] = &[
    "angle",
    "speed",
    "accel",
    "torque",
    "kineticEnergy",
    "potentialEnergy",
    "body.link6.position[1]",
    "body.link6.position[3]",
    "body.link6.velocity[3]",
    "body.link6.omega[1]",
    "body.link6.acceleration[3]",
    "body.link6.alpha[2]",
    "body.hub2.position[2]",
    "body.hub2.acceleration[3]",
    "base.force[1]",
    "base.torque[2]",
    "inertia[4]",
    "triangle.side",
    "triangle.height",
];

/// The double hoop has 216 bodies: its golden file keeps the drive outputs and paper 2's
/// selected components (Figs. 18–21).
const HOOP_COLUMNS: &[&str] = &[
    "angle",
    "speed",
    "accel",
    "torque",
    "kineticEnergy",
    "potentialEnergy",
    "body.IT1.position[1]",
    "body.IT1.position[2]",
    "body.IT1.position[3]",
    "body.IT1.velocity[1]",
    "body.IT1.acceleration[1]",
    "body.ISa0.omega[1]",
    "body.ISa0.omega[2]",
    "body.ISa0.alpha[3]",
    "body.ISa0.velocity[3]",
    "body.CSb0.position[1]",
    "body.CSb0.omega[2]",
    "body.CSb0.acceleration[3]",
    "body.OSa0.orientation[1]",
    "body.OSa0.omega[3]",
    "body.OSa0.alpha[1]",
    "body.OT1.position[3]",
    "body.OT1.velocity[2]",
    "body.OT1.acceleration[2]",
    "base.force[1]",
    "base.force[3]",
    "base.torque[2]",
    "mass",
    "com[1]",
    "com[3]",
    "comRate[1]",
    "inertia[1]",
    "inertia[3]",
    "inertia[6]",
    "inertiaRate[2]",
    "momentum[1]",
    "angularMomentum[2]",
    "aperture.diameter",
    "aperture.height",
];

const GOLDENS: [Golden; 4] = [
    Golden {
        kind: MechanismKind::DoubleHoop { n: 12 },
        file: "DoubleHoopTruss_default.csv",
        start_values: &[],
        columns: Some(HOOP_COLUMNS),
    },
    Golden {
        kind: MechanismKind::DoubleHoop { n: 12 },
        file: "DoubleHoopTruss_variant.csv",
        // phi = 125° (the Python side sets it in degrees, as a display unit).
        start_values: &[
            ("phi", 2.181661564992912),
            ("lambda", 0.4),
            ("m_outer_node", 0.2),
        ],
        columns: Some(HOOP_COLUMNS),
    },
    Golden {
        kind: MechanismKind::TripleSle,
        file: "TripleSLE_default.csv",
        start_values: &[],
        columns: None,
    },
    Golden {
        kind: MechanismKind::TripleSle,
        file: "TripleSLE_variant.csv",
        start_values: &[("l", 1.5), ("l1", 0.2), ("m_link", 0.7), ("g[3]", -1.62)],
        columns: Some(VARIANT_COLUMNS),
    },
];

fn values_with(mech: &Mechanism, changes: &[(&str, f64)]) -> Vec<f64> {
    let mut v = mech.default_values();
    for (name, x) in changes {
        let k = mech.params.iter().position(|p| p.name == *name).unwrap();
        v[k] = *x;
    }
    v
}

/// Renders a golden CSV: a `#` line with the start values, the header, one row per point.
fn render_golden(mech: &Mechanism, g: &Golden) -> String {
    let table = VariableTable::new(mech.clone());
    let outs = real_outputs(&table);
    let cols: Vec<(String, usize)> = outs
        .iter()
        .filter(|(_, _, n)| g.columns.is_none_or(|c| c.contains(&n.as_str())))
        .map(|(_, s, n)| (n.clone(), *s))
        .collect();
    let grid = grid(mech);
    let rows = reference(mech, &values_with(mech, g.start_values), &grid);
    let mut s = String::new();
    let sv: Vec<String> = g
        .start_values
        .iter()
        .map(|(n, x)| format!("{n}={x:?}"))
        .collect();
    let _ = writeln!(s, "# start_values: {}", sv.join(" "));
    let mut header = vec![
        "time".to_string(),
        "angle_in".into(),
        "speed_in".into(),
        "accel_in".into(),
    ];
    header.extend(cols.iter().map(|c| c.0.clone()));
    let _ = writeln!(s, "{}", header.join(","));
    for (k, (t, row)) in grid.iter().zip(&rows).enumerate() {
        let (a, b, d) = (mech.scenario)(*t);
        let _ = k;
        let mut line = vec![
            format!("{t:?}"),
            format!("{a:?}"),
            format!("{b:?}"),
            format!("{d:?}"),
        ];
        line.extend(cols.iter().map(|(_, slot)| format!("{:?}", row[*slot])));
        let _ = writeln!(s, "{}", line.join(","));
    }
    s
}

fn parse(csv: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut lines = csv.lines().filter(|l| !l.starts_with('#'));
    let header = lines
        .next()
        .unwrap_or_default()
        .split(',')
        .map(String::from)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(|x| x.parse::<f64>().unwrap()).collect())
        .collect();
    (header, rows)
}

#[test]
fn golden_trajectories_are_current() {
    for g in &GOLDENS {
        let mech = g.kind.mechanism();
        let path = root().join("tests/golden").join(g.file);
        let fresh = render_golden(&mech, g);
        if update() {
            std::fs::write(&path, &fresh).unwrap();
        }
        let committed = std::fs::read_to_string(&path)
            .unwrap_or_else(|_| panic!("{} missing: run with UPDATE_EXPECT=1", path.display()));
        let (h1, r1) = parse(&committed);
        let (h2, r2) = parse(&fresh);
        assert_eq!(h1, h2, "{}: columns changed", g.file);
        assert_eq!(r1.len(), r2.len());
        for (a, b) in r1.iter().zip(&r2) {
            for ((x, y), name) in a.iter().zip(b).zip(&h1) {
                assert!(
                    close(*y, *x, GOLDEN_TOL),
                    "{}: {name} {y} vs committed {x}",
                    g.file
                );
            }
        }
    }
}

#[test]
fn abi_run_of_the_default_experiment_matches_the_engine() {
    let api = Api::rlib();
    for g in &GOLDENS {
        let mech = g.kind.mechanism();
        let table = VariableTable::new(mech.clone());
        let outs = real_outputs(&table);
        let vrs: Vec<u32> = outs.iter().map(|o| o.0).collect();
        let grid = grid(&mech);
        let values = values_with(&mech, g.start_values);
        let reference = reference(&mech, &values, &grid);
        let starts: Vec<(u32, f64)> = g
            .start_values
            .iter()
            .map(|(n, x)| (table.by_name(n).unwrap().vr, *x))
            .collect();
        let c = instantiate(&api, &description::guid(&table), None);
        assert!(!c.is_null());
        let rows = run_abi(
            &api,
            c,
            &table,
            &grid,
            mech.scenario.as_ref(),
            &starts,
            &vrs,
        );
        // SAFETY: `c` is live and freed once.
        unsafe { (api.free_instance)(c) };
        for (t, (row, reference)) in grid.iter().zip(rows.iter().zip(&reference)) {
            for (x, (_, slot, name)) in row.iter().zip(&outs) {
                let y = reference[*slot];
                assert!(close(*x, y, ABI_TOL), "t = {t}: {name} {x} vs engine {y}");
            }
        }
    }
}

#[test]
fn issue_12_output_motion_tracks_the_command_to_fourth_order() {
    // β(t) = 1.1 − cos t, so every derivative is bounded by 1. With the jerk estimated from the
    // previous step's inputs (exact for quartics, `sim::stepping`) the step's angle errs by
    // about h⁴/24 |β⁽⁴⁾|, its rate by h³/6, its acceleration by h² (the first step, with no
    // estimate, by the same: the jerk is 0 at t = 0).
    let mech = MechanismKind::TripleSle.mechanism();
    let grid = grid(&mech);
    let rows = reference(&mech, &mech.default_values(), &grid);
    let h = mech.step_size;
    let mut worst = [0.0f64; 3];
    for (t, row) in grid.iter().zip(&rows) {
        let (q, qd, qdd) = (mech.scenario)(*t);
        for (w, e) in worst
            .iter_mut()
            .zip([row[0] - q, row[1] - qd, row[2] - qdd])
        {
            *w = w.max(e.abs());
        }
    }
    println!("worst errors of angle, speed, accel: {worst:?}");
    let bounds = [h.powi(4) / 24.0, h.powi(3) / 6.0, h * h];
    for (w, b) in worst.iter().zip(bounds) {
        assert!(*w <= b * (1.0 + 1e-6) + 1e-15, "{worst:?} vs {bounds:?}");
    }
    // And the bound is not vacuous: a plain Taylor step without the jerk errs by h³/6.
    assert!(worst[0] > h.powi(4) / 240.0, "worst {worst:?}");
}

#[test]
fn issue_4_simulation_reproduces_the_spec_check_values() {
    // SPEC's check values (9 digits) at the exact default-scenario state, through the
    // parameter table and the evaluator each FMU uses (the hoop's fast path).
    use screwfmu::sim::{Simulation, slot};
    const SPEC_DIGITS: f64 = 1e-9;
    let cases = [
        (
            MechanismKind::TripleSle,
            1.0,
            0.5596976941,
            -22.90293045,
            8.225255781,
        ),
        (
            MechanismKind::DoubleHoop { n: 12 },
            30.0,
            19.81126615_f64.to_radians(),
            0.2992188985,
            0.04602580522,
        ),
    ];
    for (kind, t, angle, torque, kinetic) in cases {
        let mech = kind.mechanism();
        let (q, qd, qdd) = (mech.scenario)(t);
        let mut sim = Simulation::new(&mech, &mech.default_values(), q).unwrap();
        assert_eq!(sim.dof(), 1, "{}", mech.model_identifier);
        let mut out = vec![0.0; sim.layout().len()];
        sim.evaluate(q, qd, qdd, &mut out).unwrap();
        let rel = |a: f64, b: f64| (a - b).abs() <= SPEC_DIGITS * b.abs();
        assert!(
            rel(out[slot::ANGLE], angle),
            "{} angle",
            mech.model_identifier
        );
        assert!(
            rel(out[slot::TORQUE], torque),
            "{} torque {}",
            mech.model_identifier,
            out[slot::TORQUE]
        );
        assert!(
            rel(out[slot::KINETIC], kinetic),
            "{} K {}",
            mech.model_identifier,
            out[slot::KINETIC]
        );
    }
}

#[test]
fn bus_model_description_is_current() {
    let table = screwfmu::variables::bus::BusTable::new();
    let xml = description::render(&table);
    let path = root().join("modelDescription").join(format!(
        "{}.xml",
        screwfmu::variables::bus::MODEL_IDENTIFIER
    ));
    if update() {
        std::fs::write(&path, &xml).unwrap();
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        committed == xml,
        "{} is stale: run UPDATE_EXPECT=1 cargo test --test it fmi2_golden",
        path.display()
    );
    assert!(xml.contains(&format!("guid=\"{}\"", description::guid(&table))));
}
