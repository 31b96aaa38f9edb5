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

#[test]
fn deploy_and_other_angles_wait_for_the_loop_closure_solver() {
    // NOTE: until the position solver is in, the engine places a file's mechanism only at its
    // described angle; the commands say so (exit 1) instead of printing numbers of that one
    // configuration for every angle.
    for name in EXAMPLES {
        let o = screwfmu(&["deploy", &example_str(name), "--out", "/nonexistent/never"]);
        assert_eq!(o.status.code(), Some(1), "{name}: {}", stderr(&o));
        let err = stderr(&o);
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(
            err.contains("needs the loop-closure position solver"),
            "{err}"
        );
    }
    let o = screwfmu(&["mobility", &example_str("sle3.toml"), "--angle", "0.5"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("needs the loop-closure position solver"));
}

#[test]
fn help_lists_the_file_commands() {
    let h = stdout(&screwfmu(&["--help"]));
    for s in [
        "screwfmu mobility FILE [--angle RAD]",
        "screwfmu deploy FILE [--out DIR]",
        "screwfmu describe sle3 [--out FILE]",
        "screwfmu describe hoop [--n N] [--part PART] [--out FILE]",
        "docs/mechanism-files.md",
        "OUTPUT of deploy FILE",
    ] {
        assert!(h.contains(s), "'{s}' missing from --help:\n{h}");
    }
}
