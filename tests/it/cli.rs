//! The `screwfmu` program, run as a user runs it: report numbers, CSV columns and rows, SVG
//! files, and one-line errors with exit status 2.

use screwfmu::graph::BodyId;
use screwfmu::{dynamics, kinematics, mechanisms::sle3, model::Data};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

pub(crate) fn screwfmu(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_screwfmu"))
        .args(args)
        // A panic would print a backtrace with this set: the program must not panic.
        .env("RUST_BACKTRACE", "1")
        .output()
        .expect("the screwfmu binary runs")
}

pub(crate) fn stdout(o: &Output) -> String {
    String::from_utf8(o.stdout.clone()).expect("UTF-8 stdout")
}

pub(crate) fn stderr(o: &Output) -> String {
    String::from_utf8(o.stderr.clone()).expect("UTF-8 stderr")
}

/// A fresh scratch directory for one test.
pub(crate) fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("screwfmu-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The value after `label:` in a report.
pub(crate) fn field<'a>(report: &'a str, label: &str) -> &'a str {
    report
        .lines()
        .find_map(|l| l.strip_prefix(label).and_then(|r| r.strip_prefix(':')))
        .unwrap_or_else(|| panic!("no '{label}:' line in\n{report}"))
        .trim()
}

#[test]
fn mobility_sle3_prints_the_spec_figures() {
    let o = screwfmu(&["mobility", "sle3"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let r = stdout(&o);
    for (label, value) in [
        ("bodies", "12"),
        ("joints", "15"),
        ("independent loops", "4"),
        ("constraint rows", "24"),
        ("rank", "14"),
        ("DOF", "1"),
        ("redundant constraints", "10"),
        ("Grübler–Kutzbach", "-9"),
        ("configuration", "regular"),
        ("drive angle", "0.100000000 rad"),
    ] {
        assert_eq!(field(&r, label), value, "{label} in\n{r}");
    }
}

#[test]
fn mobility_sle3_flat_is_reported_singular() {
    let o = screwfmu(&["mobility", "sle3", "--beta", "pi/2"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let r = stdout(&o);
    assert_eq!(field(&r, "rank"), "11");
    assert!(field(&r, "DOF").starts_with("1 (SINGULAR"), "{r}");
    assert!(field(&r, "DOF").contains("instantaneous mobility 4"), "{r}");
    assert!(field(&r, "configuration").starts_with("singular"), "{r}");
    // Next to the flat end the rank is full but barely: the report says so.
    let o = screwfmu(&["mobility", "sle3", "--beta=1.570796326"]);
    let r = stdout(&o);
    assert_eq!(field(&r, "rank"), "14");
    assert_eq!(field(&r, "configuration"), "regular");
    assert!(r.contains("close to a singular one"), "{r}");
}

/// Central differences of a column of the CSV, at interior rows.
fn central_difference(t: &[f64], x: &[f64], k: usize) -> f64 {
    (x[k + 1] - x[k - 1]) / (t[k + 1] - t[k - 1])
}

#[test]
fn deploy_sle3_writes_the_csv_and_the_plots() {
    let dir = scratch("deploy");
    let out = dir.join("run");
    let o = screwfmu(&[
        "deploy",
        "sle3",
        "--out",
        out.to_str().unwrap(),
        "--dt",
        "0.001",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let summary = stdout(&o);
    assert!(
        summary.contains("at t = 1 s: β = 0.5596976941 rad, drive torque T = -22.90293045"),
        "{summary}"
    );
    assert!(summary.contains("(2001 rows, 215 columns)"), "{summary}");

    let csv = std::fs::read_to_string(out.join("sle3_trajectory.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|v| v.parse::<f64>().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 2001);
    assert_eq!(header.len(), 2 + 2 * 15 + 12 * 5 * 3 + 3);
    assert!(rows.iter().all(|r| r.len() == header.len()));
    let col = |name: &str| -> Vec<f64> {
        let k = header
            .iter()
            .position(|h| *h == name)
            .unwrap_or_else(|| panic!("no column {name}"));
        rows.iter().map(|r| r[k]).collect()
    };
    for name in [
        "time [s]",
        "beta [rad]",
        "rate_A [rad/s]",
        "accel_W [rad/s^2]",
        "hub0.pos_x [m]",
        "link11.omega_z [rad/s]",
        "hub4.vel_y [m/s]",
        "link6.alpha_x [rad/s^2]",
        "link10.acc_z [m/s^2]",
        "kinetic_energy [J]",
        "potential_energy [J]",
        "torque [N*m]",
    ] {
        assert!(header.contains(&name), "missing {name}");
    }
    let t = col("time [s]");
    assert_eq!((t[0], t[1000], t[2000]), (0.0, 1.0, 2.0));

    // The row at t = 1 s holds exactly the engine's values (the CSV round-trips every f64).
    let model = sle3::build(&sle3::TripleSleParams::default()).unwrap();
    let mut data = Data::new(&model);
    let (q, qd, qdd) = sle3::default_scenario(1.0);
    kinematics::update(&model, &mut data, q).unwrap();
    let k = 1000;
    assert_eq!(col("beta [rad]")[k], q);
    assert_eq!(
        col("torque [N*m]")[k],
        dynamics::inverse_dynamics(&model, &data, qd, qdd)
    );
    assert_eq!(
        col("kinetic_energy [J]")[k],
        dynamics::kinetic_energy(&model, &data, qd)
    );
    assert_eq!(col("rate_B [rad/s]")[k], data.rate_ratios[1] * qd);
    let link8 = BodyId(8);
    let v = kinematics::com_velocity(&data, link8, qd);
    assert_eq!(col("link8.vel_y [m/s]")[k], v.y);

    // Each rate column is the derivative of the column it says it is the rate of.
    // Central differences at dt = 1 ms err by dt²/6 · |x'''| ≲ 1e-6 here; 1e-5 (1 + |x'|) is
    // far below any mix-up of columns, axes or bodies.
    const FD_TOL: f64 = 1e-5;
    let mut pairs: Vec<(String, String)> = vec![("beta [rad]".into(), "rate_A [rad/s]".into())];
    for b in sle3::BODY_NAMES {
        for a in ["x", "y", "z"] {
            pairs.push((format!("{b}.pos_{a} [m]"), format!("{b}.vel_{a} [m/s]")));
            pairs.push((format!("{b}.vel_{a} [m/s]"), format!("{b}.acc_{a} [m/s^2]")));
            pairs.push((
                format!("{b}.omega_{a} [rad/s]"),
                format!("{b}.alpha_{a} [rad/s^2]"),
            ));
        }
    }
    for j in sle3::JOINT_NAMES {
        pairs.push((format!("rate_{j} [rad/s]"), format!("accel_{j} [rad/s^2]")));
    }
    for (x, dx) in &pairs {
        let (xs, dxs) = (col(x), col(dx));
        for k in (1..2000).step_by(37) {
            let fd = central_difference(&t, &xs, k);
            assert!(
                (fd - dxs[k]).abs() <= FD_TOL * (1.0 + dxs[k].abs()),
                "d/dt {x} = {fd} but {dx} = {} at t = {}",
                dxs[k],
                t[k]
            );
        }
    }

    for (file, y_label) in [
        ("sle3_angular_velocity.svg", "angular velocity ω (rad/s)"),
        ("sle3_linear_velocity.svg", "linear velocity v (m/s)"),
        (
            "sle3_angular_acceleration.svg",
            "angular acceleration α (rad/s²)",
        ),
        (
            "sle3_linear_acceleration.svg",
            "linear acceleration a (m/s²)",
        ),
        ("sle3_input_torque.svg", "torque T (N·m)"),
        ("sle3_energy.svg", "energy (J)"),
    ] {
        let svg = std::fs::read_to_string(out.join(file)).unwrap();
        assert!(svg.starts_with("<svg"), "{file}");
        assert!(svg.trim_end().ends_with("</svg>"), "{file}");
        assert!(svg.contains("time t (s)"), "{file}");
        assert!(svg.contains(y_label), "{file}");
        assert!(
            svg.contains("baseline-shift=\"sub\""),
            "{file}: no subscripted legend"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Runs `args` and checks: exit status 2, one line on stderr naming the problem, nothing on
/// stdout, no panic.
pub(crate) fn assert_usage_error(args: &[&str], expected: &[&str]) {
    let o = screwfmu(args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
    assert!(err.starts_with("screwfmu: error: "), "{args:?}: {err}");
    assert!(
        !err.contains("panicked") && !err.contains("backtrace"),
        "{err}"
    );
    assert!(o.stdout.is_empty(), "{args:?}");
    for e in expected {
        assert!(err.contains(e), "{args:?}: expected '{e}' in: {err}");
    }
}

#[test]
fn bad_arguments_exit_2_with_one_line() {
    let range = "outside the admissible range (0, π/2] = (0, 1.5707963267948966] rad";
    let cases: &[(&[&str], &[&str])] = &[
        (&[], &["missing command"]),
        (&["frob"], &["unknown command 'frob'"]),
        (&["mobility"], &["needs a mechanism"]),
        (&["deploy", "sle4"], &["unknown mechanism 'sle4'"]),
        (
            &["mobility", "sle3", "--beta", "abc"],
            &["'abc'", "--beta", "not a number"],
        ),
        (&["mobility", "sle3", "--beta", "2"], &["β = 2 rad", range]),
        (&["mobility", "sle3", "--beta", "0"], &["β = 0 rad", range]),
        (
            &["mobility", "sle3", "--beta", "-0.1"],
            &["β = -0.1 rad", range],
        ),
        (&["mobility", "sle3", "--beta", "0.6*pi"], &[range]),
        (
            &["mobility", "sle3", "--beta", "nan"],
            &["not a finite number"],
        ),
        (
            &["mobility", "sle3", "--beta", "inf"],
            &["not a finite number"],
        ),
        (&["mobility", "sle3", "--beta"], &["--beta needs a value"]),
        (
            &["mobility", "sle3", "--beta", "1", "--beta", "1"],
            &["given twice"],
        ),
        (
            &["mobility", "sle3", "--frob", "1"],
            &["unknown option '--frob'"],
        ),
        (
            &["mobility", "sle3", "--out", "x"],
            &["--out does not apply"],
        ),
        (&["mobility", "sle3", "0.5"], &["unexpected argument '0.5'"]),
        (&["deploy", "sle3", "--dt", "0.3"], &["not a whole number"]),
        (&["deploy", "sle3", "--dt", "0"], &["must be in"]),
        (&["deploy", "sle3", "--dt", "x"], &["'x'", "--dt"]),
        (
            &["deploy", "sle3", "--out", ""],
            &["--out needs a directory"],
        ),
        (&["mobility", "hoop", "--n", "2"], &["at least 3 sides"]),
        (&["mobility", "hoop", "--n", "twelve"], &["'twelve'", "--n"]),
        (
            &["mobility", "hoop", "--part", "half"],
            &["'half'", "--part"],
        ),
        (&["mobility", "hoop", "--theta", "nan"], &["--theta"]),
    ];
    for (args, expected) in cases {
        assert_usage_error(args, expected);
    }
}

#[test]
fn unwritable_output_directory_exits_2() {
    let dir = scratch("unwritable");
    // A regular file where a directory should be: fails for every user, root included.
    let file = dir.join("file");
    std::fs::write(&file, "x").unwrap();
    let out = file.join("sub");
    assert_usage_error(
        &["deploy", "sle3", "--out", out.to_str().unwrap()],
        &["cannot create directory", &out.display().to_string()],
    );
    assert!(!Path::new(&out).exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn hoop_commands_are_wired_to_the_double_hoop() {
    let o = screwfmu(&["mobility", "hoop", "--n", "3", "--part", "one-sector"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let r = stdout(&o);
    assert_eq!(field(&r, "joints"), "32", "{r}");
    assert_eq!(field(&r, "rank"), "31", "{r}");
    assert_eq!(field(&r, "DOF"), "1", "{r}");
    // The range of θ belongs to the mechanism (φ): the hoop module checks it, still exit 2.
    assert_usage_error(
        &["mobility", "hoop", "--theta", "200"],
        &["--theta 200", "(0, 120]"],
    );
}

#[test]
fn help_describes_every_command_and_option() {
    for args in [
        &["--help"][..],
        &["-h"],
        &["help"],
        &["mobility", "sle3", "--help"],
    ] {
        let o = screwfmu(args);
        assert!(o.status.success());
        let h = stdout(&o);
        for s in [
            "screwfmu mobility sle3 [--beta RAD]",
            "screwfmu mobility hoop [--n N] [--theta DEG] [--part PART]",
            "screwfmu deploy sle3 [--out DIR] [--dt S]",
            "screwfmu deploy hoop [--n N] [--out DIR]",
            "(0, π/2]",
            "sle3_trajectory.csv",
            "EXIT STATUS",
        ] {
            assert!(h.contains(s), "'{s}' missing from --help:\n{h}");
        }
    }
    let o = screwfmu(&["--version"]);
    assert!(stdout(&o).starts_with("screwfmu "));
}
