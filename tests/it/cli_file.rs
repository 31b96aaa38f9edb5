//! `screwfmu describe`, `screwfmu mobility FILE` and `screwfmu deploy FILE` (SPEC §5), run as a
//! user runs them: the files `describe` writes, the reports, and a one-line error with its exit
//! status for every kind of mistake.

use super::cli::{assert_usage_error, field, scratch, screwfmu, stderr, stdout};
use std::path::{Path, PathBuf};

fn example(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/mechanisms")
        .join(name)
}

fn example_str(name: &str) -> String {
    example(name).display().to_string()
}

/// Every example file's name.
const EXAMPLES: [&str; 5] = [
    "bennett.toml",
    "hoberman_ring6.toml",
    "hoop12.toml",
    "lazy_tongs4.toml",
    "sle3.toml",
];

#[test]
fn describe_writes_the_committed_example_files() {
    for (args, name) in [
        (&["describe", "sle3"][..], "sle3.toml"),
        (&["describe", "hoop"][..], "hoop12.toml"),
        (
            &["describe", "hoop", "--n", "12", "--out", "-"][..],
            "hoop12.toml",
        ),
    ] {
        let o = screwfmu(args);
        assert!(o.status.success(), "{}", stderr(&o));
        let committed = std::fs::read_to_string(example(name)).unwrap();
        assert!(stdout(&o) == committed, "{args:?} differs from {name}");
    }
    let dir = scratch("describe");
    let out = dir.join("six.toml");
    let o = screwfmu(&[
        "describe",
        "hoop",
        "--n",
        "6",
        "--part",
        "two-sectors",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        stdout(&o),
        format!(
            "wrote {} (DoubleHoop6_two_sectors_file: 42 bodies, 59 joints)\n",
            out.display()
        )
    );
    let o = screwfmu(&["mobility", out.to_str().unwrap()]);
    let r = stdout(&o);
    assert_eq!((field(&r, "rank"), field(&r, "DOF")), ("58", "1"), "{r}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn mobility_of_every_example_file_is_dof_1() {
    for name in EXAMPLES {
        let o = screwfmu(&["mobility", &example_str(name)]);
        assert!(o.status.success(), "{name}: {}", stderr(&o));
        let r = stdout(&o);
        assert_eq!(field(&r, "DOF"), "1", "{name}:\n{r}");
        assert_eq!(field(&r, "configuration"), "regular", "{name}");
        assert!(
            field(&r, "motion and packaging").starts_with("possible"),
            "{name}"
        );
    }
    // The built-ins' figures (SPEC §1, §2) from their files.
    let r = stdout(&screwfmu(&["mobility", &example_str("sle3.toml")]));
    for (label, value) in [
        ("bodies", "12"),
        ("joints", "15"),
        ("independent loops", "4"),
        ("rank", "14"),
        ("redundant constraints", "10"),
        ("Grübler–Kutzbach", "-9"),
        ("drive angle", "0.100000000 rad"),
    ] {
        assert_eq!(field(&r, label), value, "{label} in\n{r}");
    }
    assert!(r.starts_with(&format!(
        "mechanism file '{}': fixed body hub0, drive joint A",
        example_str("sle3.toml")
    )));
    let r = stdout(&screwfmu(&["mobility", &example_str("hoop12.toml")]));
    assert_eq!(
        (field(&r, "bodies"), field(&r, "joints"), field(&r, "rank")),
        ("216", "324", "323")
    );
    // --angle at the described angle is the default's report.
    let o = screwfmu(&["mobility", &example_str("sle3.toml"), "--angle", "0.1"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(field(&stdout(&o), "rank"), "14");
}

/// A planar five-bar (DOF 2).
const FIVE_BAR: &str = r#"name = "FiveBar"
fixed = "b0"
[drive]
joint = "J0"
angle = 0.0
min = -1.0
max = 1.0
[[body]]
name = "b0"
[[body]]
name = "b1"
mass = 1.0
com = [0.1, 0.4, 0.0]
inertia = [0.1, 0.1, 0.1, 0.0, 0.0, 0.0]
[[body]]
name = "b2"
mass = 1.0
com = [0.6, 1.1, 0.0]
inertia = [0.1, 0.1, 0.1, 0.0, 0.0, 0.0]
[[body]]
name = "b3"
mass = 1.0
com = [1.6, 1.1, 0.0]
inertia = [0.1, 0.1, 0.1, 0.0, 0.0, 0.0]
[[body]]
name = "b4"
mass = 1.0
com = [2.0, 0.4, 0.0]
inertia = [0.1, 0.1, 0.1, 0.0, 0.0, 0.0]
[[joint]]
name = "J0"
bodies = ["b0", "b1"]
point = [0.0, 0.0, 0.0]
axis = [0.0, 0.0, 1.0]
[[joint]]
name = "J1"
bodies = ["b1", "b2"]
point = [0.2, 0.9, 0.0]
axis = [0.0, 0.0, 1.0]
[[joint]]
name = "J2"
bodies = ["b2", "b3"]
point = [1.1, 1.4, 0.0]
axis = [0.0, 0.0, 1.0]
[[joint]]
name = "J3"
bodies = ["b3", "b4"]
point = [2.1, 0.8, 0.0]
axis = [0.0, 0.0, 1.0]
[[joint]]
name = "J4"
bodies = ["b4", "b0"]
point = [2.0, 0.0, 0.0]
axis = [0.0, 0.0, 1.0]
"#;

#[test]
fn a_dof_2_file_is_reported_by_mobility_and_refused_by_deploy() {
    let dir = scratch("fivebar");
    let path = dir.join("fivebar.toml");
    std::fs::write(&path, FIVE_BAR).unwrap();
    let p = path.to_str().unwrap();
    let o = screwfmu(&["mobility", p]);
    assert!(
        o.status.success(),
        "exit 0 whatever the DOF: {}",
        stderr(&o)
    );
    let r = stdout(&o);
    assert_eq!((field(&r, "rank"), field(&r, "DOF")), ("3", "2"), "{r}");
    assert!(field(&r, "motion and packaging").starts_with("not possible"));
    assert_usage_error(
        &["deploy", p, "--out", dir.join("out").to_str().unwrap()],
        &[
            &format!("{p}: the mechanism has DOF 2 at the described configuration"),
            "rank 3 of 5 joints",
            "3 redundant constraints",
        ],
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn every_kind_of_bad_file_is_one_line_with_exit_2() {
    let dir = scratch("badfiles");
    let good = std::fs::read_to_string(example("bennett.toml")).unwrap();
    let cases: Vec<(&str, String, Vec<&str>)> = vec![
        ("syntax", good.replace("angle = 0.7", "angle = = 0.7"), vec![":19:9: not valid TOML"]),
        (
            "unknown_key",
            good.replace("duration = 5.0", "duration = 5.0\nspeed = 1.0"),
            vec![":26:1: unknown field `speed`"],
        ),
        (
            "missing_key",
            good.replace("max = 2.9\n", ""),
            vec![":17:1: missing key 'drive.max'"],
        ),
        (
            "wrong_type",
            good.replace("mass = 0.5\n", "mass = \"light\"\n"),
            vec!["'mass': invalid type", "(in body 'crank')"],
        ),
        (
            "bad_name",
            good.replace("name = \"Bennett\"", "name = \"Ben nett\""),
            vec![":13:8: invalid mechanism name \"Ben nett\""],
        ),
        (
            "duplicate",
            good.replace("name = \"rocker\"", "name = \"crank\"").replace("\"rocker\"", "\"crank\""),
            vec!["body name 'crank' is used twice"],
        ),
        (
            "unknown_body",
            good.replace("bodies = [\"rocker\", \"ground\"]", "bodies = [\"rocker\", \"base\"]"),
            vec!["bodies of joint 'D' names body 'base'"],
        ),
        (
            "same_body",
            good.replace("bodies = [\"rocker\", \"ground\"]", "bodies = [\"rocker\", \"rocker\"]"),
            vec!["joint 'D' joins body 'rocker' to itself"],
        ),
        (
            "zero_axis",
            good.replace("axis = [0.0, 0.0, 1.0]", "axis = [0.0, 0.0, 0.0]"),
            vec!["the axis of joint 'A' is zero"],
        ),
        (
            "non_finite",
            good.replace("gravity = [0.0, 0.0, -9.8]", "gravity = [0.0, 0.0, -inf]"),
            vec![":15:22: gravity[2] is -inf"],
        ),
        (
            "mass",
            good.replace("mass = 0.5\n", "mass = 0.0\n"),
            vec!["body 'crank' has mass 0 kg; expected > 0"],
        ),
        (
            "length",
            good.replacen("\ninertia = [", "\ninertia = [-1.0, ", 1),
            vec!["'inertia' of body 'crank' has 7 numbers"],
        ),
        (
            "inertia",
            good.replacen(
                good.lines().find(|l| l.starts_with("inertia")).unwrap(),
                "inertia = [0.1, 0.1, 0.1, 0.2, 0.0, 0.0]",
                1,
            ),
            vec!["the inertia of body 'crank' is not positive semi-definite"],
        ),
        (
            "range",
            good.replace("angle = 0.7", "angle = 3.0"),
            vec!["drive.min < drive.angle < drive.max does not hold"],
        ),
        (
            "scenario",
            good.replace("to = 2.2", "to = 3.5"),
            vec!["scenario.to = 3.5"],
        ),
        (
            "disconnected",
            good.replace(
                "[[joint]] # 0",
                "[[body]]\nname = \"spare\"\nmass = 1.0\ncom = [0.0, 0.0, 0.0]\ninertia = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]\n\n[[joint]] # 0",
            ),
            vec!["body 'spare' is not connected to the fixed body 'ground'"],
        ),
    ];
    for (name, text, expected) in &cases {
        assert_ne!(text, &good, "{name}: the edit did nothing");
        let path = dir.join(format!("{name}.toml"));
        std::fs::write(&path, text).unwrap();
        let p = path.display().to_string();
        let mut want: Vec<String> = vec![format!("screwfmu: error: {p}")];
        want.extend(expected.iter().map(|e| e.to_string()));
        let want: Vec<&str> = want.iter().map(String::as_str).collect();
        for command in ["mobility", "deploy"] {
            assert_usage_error(&[command, &p], &want);
        }
    }
    // Not text, too large, not a file.
    let path = dir.join("binary.toml");
    std::fs::write(&path, b"name = \"\xff\"").unwrap();
    assert_usage_error(
        &["mobility", path.to_str().unwrap()],
        &[":1:9: the file is not UTF-8 text"],
    );
    let path = dir.join("huge.toml");
    let mut text = good.clone();
    text.push_str(&"#".repeat(screwfmu::mechanisms::file::MAX_FILE_BYTES));
    std::fs::write(&path, &text).unwrap();
    assert_usage_error(
        &["mobility", path.to_str().unwrap()],
        &["the file has 4194305 bytes", "at most 4194304 bytes"],
    );
    assert_usage_error(
        &["mobility", dir.to_str().unwrap()],
        &[&format!("cannot read mechanism file '{}'", dir.display())],
    );
    let missing = dir.join("missing.toml");
    assert_usage_error(
        &["deploy", missing.to_str().unwrap()],
        &[&format!(
            "cannot read mechanism file '{}': no such file",
            missing.display()
        )],
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_arguments_of_the_file_commands_exit_2() {
    let sle3 = example_str("sle3.toml");
    let cases: Vec<(Vec<&str>, Vec<&str>)> = vec![
        (
            vec!["describe"],
            vec!["'describe' needs a mechanism", "'screwfmu describe sle3'"],
        ),
        (
            vec!["describe", "sle3.toml"],
            vec!["unknown mechanism 'sle3.toml' for 'describe'"],
        ),
        (
            vec!["describe", "hoop", "--n", "2"],
            vec!["at least 3 sides"],
        ),
        (
            vec!["describe", "hoop", "--n", "300"],
            vec!["5400 bodies", "at most 4096"],
        ),
        (
            vec!["describe", "hoop", "--part", "x"],
            vec!["'x'", "--part"],
        ),
        (
            vec!["describe", "sle3", "--n", "6"],
            vec!["option --n does not apply to 'screwfmu describe sle3'"],
        ),
        (
            vec!["describe", "sle3", "--out", ""],
            vec!["--out needs a file name"],
        ),
        (
            vec!["mobility", "nosuch"],
            vec!["unknown mechanism 'nosuch'", "a mechanism file"],
        ),
        (
            vec!["mobility", &sle3, "--angle", "x"],
            vec!["'x'", "--angle"],
        ),
        (
            vec!["mobility", &sle3, "--angle", "2"],
            vec![
                "--angle 2: outside the file's admissible drive angles",
                "(0, 1.5707963267948966)",
            ],
        ),
        (
            vec!["mobility", &sle3, "--beta", "0.2"],
            vec![
                "option --beta does not apply to 'screwfmu mobility FILE'",
                "--angle",
            ],
        ),
        (
            vec!["deploy", &sle3, "--dt", "0.1"],
            vec!["option --dt does not apply"],
        ),
        (
            vec!["deploy", &sle3, "extra"],
            vec!["unexpected argument 'extra'"],
        ),
    ];
    for (args, expected) in &cases {
        assert_usage_error(args, expected);
    }
    // Unwritable outputs.
    let dir = scratch("unwritable-file");
    let file = dir.join("file");
    std::fs::write(&file, "x").unwrap();
    let below = file.join("sub.toml");
    assert_usage_error(
        &["describe", "sle3", "--out", below.to_str().unwrap()],
        &["cannot write", &below.display().to_string()],
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// The CSV a `deploy` wrote: header and rows.
fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|v| v.parse::<f64>().unwrap()).collect())
        .collect();
    (header, rows)
}

fn column(header: &[String], rows: &[Vec<f64>], name: &str) -> Vec<f64> {
    let k = header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name}"));
    rows.iter().map(|r| r[k]).collect()
}

/// The power balance `T q̇ = d(K + V)/dt` on the CSV's output grid, by central differences
/// (O(dt²)): the largest mismatch relative to the largest `|T q̇|`.
fn power_balance(header: &[String], rows: &[Vec<f64>]) -> f64 {
    let t = column(header, rows, "time [s]");
    let torque = column(header, rows, "torque [N*m]");
    let speed = column(header, rows, "speed [rad/s]");
    let k = column(header, rows, "kinetic_energy [J]");
    let v = column(header, rows, "potential_energy [J]");
    let (mut worst, mut max_power) = (0.0f64, 0.0f64);
    for i in 1..t.len() - 1 {
        let rate = (k[i + 1] + v[i + 1] - k[i - 1] - v[i - 1]) / (t[i + 1] - t[i - 1]);
        let power = torque[i] * speed[i];
        worst = worst.max((power - rate).abs());
        max_power = max_power.max(power.abs());
    }
    worst / max_power
}

/// Central differences over 200 output intervals of a smooth deployment: the O(dt²) error of
/// d(K+V)/dt is about (2π/200)²/6 ≈ 2e-4 of the peak power for a cycloid; a torque wrong by a
/// part in a thousand would show.
const POWER_BALANCE: f64 = 1e-3;

#[test]
fn deploy_every_example_file_writes_csv_and_plots_with_power_balance() {
    let dir = scratch("deploy-files");
    for name in EXAMPLES {
        let out = dir.join(name.trim_end_matches(".toml"));
        let o = screwfmu(&["deploy", &example_str(name), "--out", out.to_str().unwrap()]);
        assert!(o.status.success(), "{name}: {}", stderr(&o));
        let summary = stdout(&o);
        let f = screwfmu::mechanisms::file::parse(
            &std::fs::read_to_string(example(name)).unwrap(),
            name,
        )
        .unwrap();
        let a = f.assembly();
        let (header, rows) = read_csv(&out.join(format!("{}_trajectory.csv", a.name)));
        let nrows = if f.ends_at_stop() { 200 } else { 201 };
        assert_eq!(rows.len(), nrows, "{name}");
        assert_eq!(header.len(), 7 + 15 * a.bodies.len(), "{name}");
        assert!(rows.iter().all(|r| r.len() == header.len()));
        let b = &a.bodies[1].name;
        for col in [
            "time [s]".to_string(),
            "angle [rad]".into(),
            "accel [rad/s^2]".into(),
            format!("{b}.pos_x [m]"),
            format!("{b}.omega_z [rad/s]"),
            format!("{b}.acc_y [m/s^2]"),
        ] {
            assert!(header.contains(&col), "{name}: no {col}");
        }
        // The motion is the file's cycloid, from drive.angle to scenario.to at rest.
        let q = column(&header, &rows, "angle [rad]");
        let t = column(&header, &rows, "time [s]");
        assert_eq!(q[0], a.drive_angle);
        assert_eq!(q[100], f.motion(t[100]).0);
        assert_eq!(*t.last().unwrap(), f.scenario().duration);
        let balance = power_balance(&header, &rows);
        assert!(balance < POWER_BALANCE, "{name}: power balance {balance:e}");
        assert!(summary.contains("power balance:"), "{summary}");
        for plot in ["drive", "torque", "energy", "body_speeds"] {
            let svg = std::fs::read_to_string(out.join(format!("{}_{plot}.svg", a.name))).unwrap();
            assert!(
                svg.starts_with("<svg") && svg.contains("</svg>"),
                "{name} {plot}"
            );
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The file path reproduces the closed-form built-ins to rounding, far below 1e-9 (SPEC §5).
const FILE_VS_BUILT_IN: f64 = 1e-9;

#[test]
fn deploy_of_the_described_built_ins_agrees_with_their_closed_forms() {
    use screwfmu::mechanisms::{double_hoop as dh, sle3};
    use screwfmu::model::{Data, Model};
    use screwfmu::{dynamics, kinematics};
    let dir = scratch("deploy-builtins");
    let cases: [(&str, &str, Model); 2] = [
        (
            "sle3.toml",
            "TripleSLE_file",
            sle3::build(&sle3::TripleSleParams::default()).unwrap(),
        ),
        (
            "hoop12.toml",
            "DoubleHoop12_file",
            dh::build(&dh::DoubleHoopParams::default()).unwrap(),
        ),
    ];
    for (file, name, model) in cases {
        let out = dir.join(name);
        let o = screwfmu(&["deploy", &example_str(file), "--out", out.to_str().unwrap()]);
        assert!(o.status.success(), "{file}: {}", stderr(&o));
        let (header, rows) = read_csv(&out.join(format!("{name}_trajectory.csv")));
        let col = |c: &str| column(&header, &rows, c);
        let (q, qd, qdd) = (
            col("angle [rad]"),
            col("speed [rad/s]"),
            col("accel [rad/s^2]"),
        );
        let (torque, kinetic) = (col("torque [N*m]"), col("kinetic_energy [J]"));
        let mut data = Data::new(&model);
        for k in (10..rows.len()).step_by(40) {
            kinematics::update(&model, &mut data, q[k]).unwrap();
            let t = dynamics::inverse_dynamics(&model, &data, qd[k], qdd[k]);
            let e = dynamics::kinetic_energy(&model, &data, qd[k]);
            assert!(
                (torque[k] - t).abs() <= FILE_VS_BUILT_IN * t.abs().max(1e-3),
                "{file} row {k}: torque {} from the file, {t} closed form",
                torque[k]
            );
            assert!(
                (kinetic[k] - e).abs() <= FILE_VS_BUILT_IN * e,
                "{file} row {k}: K {} from the file, {e} closed form",
                kinetic[k]
            );
            // A moving body's centre of mass, world frame (the file's frame is the built-in's).
            let b = model.bodies.len() - 1;
            let x = col(&format!("{}.pos_x [m]", model.bodies[b].name))[k];
            let want = data.placement.poses[b].translation.vector.x;
            assert!(
                (x - want).abs() <= FILE_VS_BUILT_IN,
                "{file} row {k}: x {x} vs {want}"
            );
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_scenario_through_a_singular_configuration_stops_naming_q_the_loop_and_the_residual() {
    // The triple-SLE's file with its range widened past the flat position (β = π/2).
    let dir = scratch("through-flat");
    let text = std::fs::read_to_string(example("sle3.toml"))
        .unwrap()
        .replace("max = 1.5707963267948966", "max = 2.0")
        .replace("to = 1.5161468365471424", "to = 1.9");
    let path = dir.join("sle3_past_flat.toml");
    std::fs::write(&path, text).unwrap();
    let out = dir.join("out");
    let o = screwfmu(&[
        "deploy",
        path.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let err = stderr(&o);
    assert_eq!(err.lines().count(), 1, "{err}");
    for e in [
        &format!(
            "screwfmu: error: {}: the default scenario stops at t = ",
            path.display()
        ),
        "singular configuration at q = ",
        "cut joint",
        "residual",
    ] {
        assert!(err.contains(e), "'{e}' in: {err}");
    }
    // The flat position β = π/2, found where the corrector's condition number gives up
    // (1.5e-8 rad before it measured; the figure depends on the continuation's steps, which
    // scale with the range's width).
    let q: f64 = err
        .split("singular configuration at q = ")
        .nth(1)
        .and_then(|s| s.split(' ').next())
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| panic!("no q in: {err}"));
    assert!(
        (q - std::f64::consts::FRAC_PI_2).abs() < 1e-7,
        "singular q {q} in: {err}"
    );
    assert!(
        !out.join("TripleSLE_file_trajectory.csv").exists(),
        "no half-written CSV"
    );
    // The mobility report at another angle: the mechanism is placed there by loop closure.
    let o = screwfmu(&["mobility", path.to_str().unwrap(), "--angle", "1.2"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let r = stdout(&o);
    assert_eq!(field(&r, "drive angle"), "1.200000000 rad");
    assert_eq!((field(&r, "rank"), field(&r, "DOF")), ("14", "1"));
    let o = screwfmu(&["mobility", path.to_str().unwrap(), "--angle", "1.8"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("cannot place the mechanism at drive angle q = 1.8 rad"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn help_lists_the_file_commands() {
    let h = stdout(&screwfmu(&["--help"]));
    for s in [
        "screwfmu mobility FILE [--angle RAD]",
        "screwfmu deploy FILE [--out DIR]",
        "screwfmu describe sle3 [--out FILE]",
        "screwfmu describe hoop [--n N] [--part PART] [--out FILE]",
        "screwfmu view FILE [--out X.html] [--csv FILE]",
        "docs/mechanism-files.md",
        "OUTPUT of deploy FILE",
    ] {
        assert!(h.contains(s), "'{s}' missing from --help:\n{h}");
    }
}

#[test]
fn view_of_every_example_file_writes_its_3d_page_and_a_bad_file_is_one_line_with_exit_2() {
    let dir = scratch("view-files");
    for name in EXAMPLES {
        let f = screwfmu::mechanisms::file::parse(
            &std::fs::read_to_string(example(name)).unwrap(),
            name,
        )
        .unwrap();
        let a = f.assembly();
        let out = dir.join(format!("sub/{name}.html"));
        let o = screwfmu(&["view", &example_str(name), "--out", out.to_str().unwrap()]);
        assert!(o.status.success(), "{name}: {}", stderr(&o));
        // The frames are deploy's output times of the file's default scenario.
        let frames = f.output_times(200).len();
        let said = stdout(&o);
        assert!(
            said.starts_with(&format!(
                "wrote {}: the 3D view of {} ({} bodies), {frames} frames from t = 0 s to ",
                out.display(),
                a.name,
                a.bodies.len()
            )),
            "{name}: {said}"
        );
        let html = std::fs::read_to_string(&out).unwrap();
        assert!(html.contains("<canvas id=\"v3d-canvas\""), "{name}");
        assert!(
            html.contains(&format!(
                "{} bodies, {} revolute joints, drive joint {}, DOF 1",
                a.bodies.len(),
                a.joints.len(),
                a.joints[a.drive.index()].name
            )),
            "{name}"
        );
    }
    // The drive angles of a CSV that `deploy FILE` writes (its `angle` column).
    let bennett = example_str("bennett.toml");
    let csv = dir.join("m.csv");
    let page = dir.join("m.html");
    std::fs::write(&csv, "time [s],angle [rad]\n0,0.7\n1,1.0\n2,1.3\n").unwrap();
    let o = screwfmu(&[
        "view",
        &bennett,
        "--csv",
        csv.to_str().unwrap(),
        "--out",
        page.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("3 frames from t = 0 s to 2 s"));
    std::fs::write(&csv, "time,angle\n0,0.7\n1,3.5\n").unwrap();
    assert_usage_error(
        &[
            "view",
            &bennett,
            "--csv",
            csv.to_str().unwrap(),
            "--out",
            page.to_str().unwrap(),
        ],
        &["--csv", "outside the admissible range"],
    );
    // Bad files: a DOF-2 mechanism, a syntax error, no such file; an option of another command.
    let five = dir.join("fivebar.toml");
    std::fs::write(&five, FIVE_BAR).unwrap();
    let broken = dir.join("broken.toml");
    std::fs::write(
        &broken,
        std::fs::read_to_string(example("bennett.toml"))
            .unwrap()
            .replace("angle = 0.7", "angle = = 0.7"),
    )
    .unwrap();
    let missing = dir.join("nosuch.toml");
    let out = dir.join("bad.html");
    let out = out.to_str().unwrap();
    for (file, says) in [
        (five.to_str().unwrap(), "the mechanism has DOF 2"),
        (broken.to_str().unwrap(), ":19:9: not valid TOML"),
        (missing.to_str().unwrap(), "cannot read mechanism file"),
    ] {
        assert_usage_error(&["view", file, "--out", out], &[says]);
    }
    assert_usage_error(
        &["view", &bennett, "--n", "6"],
        &["option --n does not apply to 'screwfmu view FILE'"],
    );
    assert!(!Path::new(out).exists(), "no page for a bad file");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Bennett's linkage (the example file) with a tip body on one more hinge `E` off the crank: a
/// tree branch outside the loop, so DOF 2.
fn bennett_with_a_tip_hinge() -> String {
    std::fs::read_to_string(example("bennett.toml")).unwrap()
        + r#"
[[body]]
name = "tip"
mass = 0.1
com = [0.9, 0.8, 0.1]
inertia = [0.001, 0.001, 0.001, 0.0, 0.0, 0.0]

[[joint]]
name = "E"
bodies = ["crank", "tip"]
point = [0.76, 0.64, 0.0]
axis = [1.0, 0.0, 0.0]
"#
}

/// The joint rates of a report line `... joint rates A 1.0000, B -0.4565 ...` (up to a
/// parenthesis).
fn rates(line: &str) -> Vec<(String, f64)> {
    let list = line.split("joint rates ").nth(1).unwrap();
    let list = list.split(" (").next().unwrap();
    list.split(", ")
        .map(|p| {
            let (n, x) = p.rsplit_once(' ').unwrap();
            (n.to_string(), x.parse().unwrap())
        })
        .collect()
}

/// Rates are printed with 4 decimals: half a unit of the last digit.
const PRINTED_RATE: f64 = 5e-5;

#[test]
fn a_dof_2_file_names_its_free_motions_as_joint_rates() {
    let dir = scratch("tiphinge");
    let path = dir.join("tip.toml");
    std::fs::write(&path, bennett_with_a_tip_hinge()).unwrap();
    let o = screwfmu(&["mobility", path.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let r = stdout(&o);
    assert_eq!(field(&r, "DOF"), "2", "{r}");
    assert!(r.contains("rank threshold:"), "{r}");
    let mut m = [
        rates(field(&r, "free motion 1")),
        rates(field(&r, "free motion 2")),
    ];
    m.sort_by_key(|v| v.len());
    // The tip's hinge alone, and the Bennett motion without it.
    assert_eq!(m[0], vec![("E".to_string(), 1.0)], "{r}");
    let names: Vec<&str> = m[1].iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(names, ["A", "B", "C", "D"], "{r}");
    // Bennett (1903): θ3 = −θ1 and θ4 = −θ2, so the rates of C and D are −A's and −B's.
    let x: Vec<f64> = m[1].iter().map(|(_, x)| *x).collect();
    assert!(
        (x[0] - 1.0).abs() <= PRINTED_RATE && (x[2] + 1.0).abs() <= PRINTED_RATE,
        "{r}"
    );
    assert!((x[1] + x[3]).abs() <= 2.0 * PRINTED_RATE, "{r}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The Bennett example with joint B's axis turned by `deg` degrees about `B × z`.
fn bennett_with_b_tilted(deg: f64) -> String {
    let a = nalgebra::Vector3::new(0.308854411682284, -0.3666848775860826, 0.8775825618903728);
    let n = a.cross(&nalgebra::Vector3::z()).normalize();
    let b = nalgebra::Rotation3::new(n * deg.to_radians()) * a;
    let text = std::fs::read_to_string(example("bennett.toml")).unwrap();
    let old = "axis = [0.308854411682284, -0.3666848775860826, 0.8775825618903728]";
    assert!(text.contains(old));
    text.replace(old, &format!("axis = [{}, {}, {}]", b.x, b.y, b.z))
}

#[test]
fn a_dof_0_file_names_the_joints_that_lock_it() {
    let dir = scratch("tilted");
    let mut sigma = Vec::new();
    for deg in [2.9, 1.45] {
        let path = dir.join(format!("tilt{deg}.toml"));
        std::fs::write(&path, bennett_with_b_tilted(deg)).unwrap();
        let o = screwfmu(&["mobility", path.to_str().unwrap()]);
        assert!(o.status.success(), "{}", stderr(&o));
        let r = stdout(&o);
        assert_eq!(field(&r, "DOF"), "0", "{r}");
        assert_eq!(field(&r, "configuration"), "regular", "{r}");
        let locked = field(&r, "locked by");
        let v = rates(locked);
        let names: Vec<&str> = v.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(names, ["A", "B", "C", "D"], "{r}");
        // Near the Bennett motion it would have untilted (A 1, C −1, B = −D).
        assert!(
            (v[0].1 - 1.0).abs() <= PRINTED_RATE && (v[2].1 + 1.0).abs() < 0.05,
            "{r}"
        );
        let s: f64 = locked
            .split("singular value is ")
            .nth(1)
            .and_then(|t| t.split(' ').next())
            .unwrap()
            .parse()
            .unwrap();
        sigma.push(s);
    }
    // The blocking singular value is first-order in the tilt: half the tilt, half the value
    // (the second-order term is of relative size δ ≈ 0.05 rad; 3 printed digits).
    let ratio = sigma[0] / sigma[1];
    assert!((ratio - 2.0).abs() < 0.1, "{sigma:?}");
    let _ = std::fs::remove_dir_all(&dir);
}
