//! Mechanism files (SPEC §5, issue 10 item 1): every error class with its location, the limits
//! (issue 14 item 6), the writer's bit-for-bit round trip, the built-ins as files, the example
//! files, and fuzzing of the reader.

use nalgebra::{Matrix3, Point3, Vector3};
use proptest::prelude::*;
use screwfmu::kinematics;
use screwfmu::mechanisms::assembly::Assembly;
use screwfmu::mechanisms::double_hoop::{self as dh, DoubleHoopParams, Part};
use screwfmu::mechanisms::file::{
    self, FileError, MAX_BODIES, MAX_FILE_BYTES, MAX_JOINTS, MechanismFile, Scenario, builtin,
};
use screwfmu::mechanisms::sle3;
use screwfmu::model::Data;
use std::path::{Path, PathBuf};

/// A planar four-bar (ground, crank, coupler, rocker; axes z), DOF 1. The tests below change
/// one thing in it; the line numbers in their expectations are this text's.
const FOUR_BAR: &str = r#"# A planar four-bar.
name = "FourBar"
fixed = "ground"
gravity = [0.0, -9.8, 0.0]

[drive]
joint = "A"
angle = 1.2
min = 0.5
max = 2.5

[scenario]
to = 2.0
duration = 4.0

[[body]]
name = "ground"

[[body]]
name = "crank"
mass = 0.5
com = [0.15, 0.4, 0.0]
inertia = [0.01, 0.002, 0.012, -0.003, 0.0, 0.0]

[[body]]
name = "coupler"
mass = 1.0
com = [1.1, 0.95, 0.0]
inertia = [0.001, 0.2, 0.2, 0.0, 0.0, 0.0]

[[body]]
name = "rocker"
mass = 0.7
com = [1.95, 0.55, 0.0]
inertia = [0.03, 0.001, 0.03, 0.0, 0.0, 0.0]

[[joint]]
name = "A"
bodies = ["ground", "crank"]
point = [0.0, 0.0, 0.0]
axis = [0.0, 0.0, 1.0]

[[joint]]
name = "B"
bodies = ["crank", "coupler"]
point = [0.3, 0.8, 0.0]
axis = [0.0, 0.0, 2.0]

[[joint]]
name = "C"
bodies = ["coupler", "rocker"]
point = [1.9, 1.1, 0.0]
axis = [0.0, 0.0, 1.0]

[[joint]]
name = "D"
bodies = ["rocker", "ground"]
point = [2.0, 0.0, 0.0]
axis = [0.0, 0.0, 1.0]

[extra]
vendor = { part = "FB-1", revision = 3 }
"#;

const ORIGIN: &str = "fourbar.toml";

/// The text with the first occurrence of `from` replaced by `to` (which must exist).
fn edit(from: &str, to: &str) -> String {
    assert!(FOUR_BAR.contains(from), "no '{from}' in the base file");
    FOUR_BAR.replacen(from, to, 1)
}

/// Parses `text` and expects an error whose message starts with `at` and contains every
/// `expected`, on one line.
fn expect_error(text: &str, at: &str, expected: &[&str]) -> FileError {
    let err = match file::parse(text, ORIGIN) {
        Ok(_) => panic!("accepted; expected an error at {at} with {expected:?}"),
        Err(e) => e,
    };
    let msg = err.to_string();
    assert_eq!(msg.lines().count(), 1, "{msg}");
    assert!(
        msg.starts_with(&format!("{at}: ")),
        "expected '{at}: ...', got: {msg}"
    );
    for e in expected {
        assert!(msg.contains(e), "expected '{e}' in: {msg}");
    }
    err
}

#[test]
fn the_four_bar_reads_with_its_values_and_defaults() {
    let f = file::parse(FOUR_BAR, ORIGIN).unwrap();
    let a = f.assembly();
    assert_eq!(a.name, "FourBar");
    assert_eq!((a.bodies.len(), a.joints.len()), (4, 4));
    assert_eq!((a.fixed.0, a.drive.0), (0, 0));
    assert_eq!((a.drive_angle, a.min, a.max), (1.2, 0.5, 2.5));
    assert_eq!(a.gravity, Vector3::new(0.0, -9.8, 0.0));
    // The fixed body without mass properties: mass 0 at the origin.
    assert_eq!(a.bodies[0].mass, 0.0);
    assert_eq!(a.bodies[0].inertia, Matrix3::zeros());
    // The inertia's six numbers are the tensor's elements.
    let i = &a.bodies[1].inertia;
    assert_eq!((i[(0, 0)], i[(1, 1)], i[(2, 2)]), (0.01, 0.002, 0.012));
    assert_eq!((i[(0, 1)], i[(1, 0)]), (-0.003, -0.003));
    // Joint B's axis [0, 0, 2] is normalized; the others are kept as written.
    assert_eq!(a.joints[1].axis.into_inner(), Vector3::z());
    assert_eq!(a.joints[3].point, Point3::new(2.0, 0.0, 0.0));
    assert_eq!(
        (a.joints[3].parent.0, a.joints[3].child.0),
        (3, 0),
        "the second body turns relative to the first"
    );
    assert_eq!(
        *f.scenario(),
        Scenario {
            to: 2.0,
            duration: 4.0
        }
    );
    assert_eq!(f.extra()["vendor"]["revision"].as_integer(), Some(3));
    // DOF 1: usable for motion.
    let model = f.build_for_motion().unwrap();
    let r = f.mobility(&model).unwrap();
    assert_eq!((r.rank, r.dof, r.loops), (3, 1, 1));
}

#[test]
fn the_scenario_defaults_to_the_range_end_in_ten_seconds_and_stops_short_of_it() {
    let text = edit("[scenario]\nto = 2.0\nduration = 4.0\n", "");
    let f = file::parse(&text, ORIGIN).unwrap();
    assert_eq!(
        *f.scenario(),
        Scenario {
            to: 2.5,
            duration: file::DEFAULT_DURATION
        }
    );
    assert_eq!(file::DEFAULT_DURATION, 10.0);
    assert!(f.ends_at_stop());
    // The end stop (q = max) is not admissible: the output times stop one interval short.
    assert_eq!(f.output_times(4), vec![0.0, 2.5, 5.0, 7.5]);
    assert_eq!(f.motion(10.0), (2.5, 0.0, 0.0));
    // Only `duration`: `to` stays the default.
    let text = edit("to = 2.0\n", "");
    let f = file::parse(&text, ORIGIN).unwrap();
    assert_eq!(f.scenario().to, 2.5);
    assert_eq!(f.scenario().duration, 4.0);
    // An interior `to` includes the end time; the motion is the cycloid, at rest at both ends.
    let f = file::parse(FOUR_BAR, ORIGIN).unwrap();
    assert!(!f.ends_at_stop());
    assert_eq!(f.output_times(4), vec![0.0, 1.0, 2.0, 3.0, 4.0]);
    assert_eq!(f.motion(0.0), (1.2, 0.0, 0.0));
    assert_eq!(f.motion(4.0), (2.0, 0.0, 0.0));
    let (q, qd, qdd) = f.motion(2.0);
    assert!((q - 1.6).abs() < 1e-15, "half way: {q}");
    assert!(
        (qd - 2.0 * 0.8 / 4.0).abs() < 1e-15,
        "peak rate 2 Δq / T: {qd}"
    );
    assert!(qdd.abs() < 1e-15);
    // Folding (to below the start) is a scenario too.
    let f = file::parse(&edit("to = 2.0", "to = 0.5"), ORIGIN).unwrap();
    assert!(f.ends_at_stop());
    assert_eq!(f.motion(5.0).0, 0.5);
}

#[test]
fn integers_read_as_numbers() {
    let f = file::parse(&edit("mass = 1.0", "mass = 2"), ORIGIN).unwrap();
    assert_eq!(f.assembly().bodies[2].mass, 2.0);
}

#[test]
fn syntax_and_schema_errors_name_line_column_and_key() {
    // Unparsable TOML.
    expect_error(
        &edit("name = \"FourBar\"", "name = \"FourBar"),
        "fourbar.toml:2:16",
        &["not valid TOML"],
    );
    expect_error(
        &edit("mass = 0.5", "mass = 0.5\nmass = 0.6"),
        "fourbar.toml:22:1",
        &["not valid TOML", "duplicate key"],
    );
    // Unknown keys, at the top level and in tables, with the body or joint they are in.
    expect_error(
        &edit("fixed = \"ground\"", "fixed = \"ground\"\ncolour = \"red\""),
        "fourbar.toml:4:1",
        &["unknown field `colour`", "expected one of"],
    );
    expect_error(
        &edit("mass = 1.0", "masse = 1.0"),
        "fourbar.toml:27:1",
        &["unknown field `masse`", "(in body 'coupler')"],
    );
    expect_error(
        &edit(
            "axis = [0.0, 0.0, 2.0]",
            "axis = [0.0, 0.0, 2.0]\nlimit = 1.0",
        ),
        "fourbar.toml:48:1",
        &["unknown field `limit`", "(in joint 'B')"],
    );
    expect_error(
        &edit("max = 2.5", "max = 2.5\nspeed = 1.0"),
        "fourbar.toml:11:1",
        &["unknown field `speed`"],
    );
    expect_error(
        &edit("duration = 4.0", "duration = 4.0\nfrom = 1.0"),
        "fourbar.toml:15:1",
        &["unknown field `from`"],
    );
    // Values of the wrong type.
    expect_error(
        &edit("mass = 1.0", "mass = \"heavy\""),
        "fourbar.toml:27:8",
        &[
            "'mass': invalid type: string \"heavy\", expected a number",
            "(in body 'coupler')",
        ],
    );
    expect_error(
        &edit("joint = \"A\"", "joint = 1"),
        "fourbar.toml:7:9",
        &["invalid type"],
    );
    expect_error(
        &edit("[drive]", "drive = 3\n[drive0]"),
        "fourbar.toml:6:9",
        &["'drive': invalid type: integer `3`, expected a [drive] table"],
    );
    expect_error(
        &edit("com = [1.1, 0.95, 0.0]", "com = 3"),
        "fourbar.toml:28:7",
        &[
            "'com': invalid type: integer `3`, expected an array",
            "(in body 'coupler')",
        ],
    );
}

#[test]
fn missing_keys_are_named_with_their_table() {
    let cases: &[(&str, &str, &str, &[&str])] = &[
        (
            "name = \"FourBar\"\n",
            "",
            "fourbar.toml",
            &["missing key 'name'"],
        ),
        (
            "fixed = \"ground\"\n",
            "",
            "fourbar.toml",
            &["missing key 'fixed'"],
        ),
        (
            "angle = 1.2\n",
            "",
            "fourbar.toml:6:1",
            &["missing key 'drive.angle'"],
        ),
        (
            "min = 0.5\n",
            "",
            "fourbar.toml:6:1",
            &["missing key 'drive.min'"],
        ),
        (
            "joint = \"A\"\n",
            "",
            "fourbar.toml:6:1",
            &["missing key 'drive.joint'"],
        ),
        (
            "mass = 1.0\n",
            "",
            "fourbar.toml:25:1",
            &["missing key 'mass' in body 'coupler'", "kg"],
        ),
        (
            "com = [1.1, 0.95, 0.0]\n",
            "",
            "fourbar.toml:25:1",
            &["missing key 'com' in body 'coupler'"],
        ),
        (
            "inertia = [0.001, 0.2, 0.2, 0.0, 0.0, 0.0]\n",
            "",
            "fourbar.toml:25:1",
            &["missing key 'inertia' in body 'coupler'"],
        ),
        (
            "name = \"rocker\"\n",
            "",
            "fourbar.toml:31:1",
            &["missing key 'name' in [[body]] #3"],
        ),
        (
            "bodies = [\"crank\", \"coupler\"]\n",
            "",
            "fourbar.toml:43:1",
            &["missing key 'bodies' in joint 'B'"],
        ),
        (
            "point = [1.9, 1.1, 0.0]\n",
            "",
            "fourbar.toml:49:1",
            &["missing key 'point' in joint 'C'"],
        ),
        (
            "axis = [0.0, 0.0, 2.0]\n",
            "",
            "fourbar.toml:43:1",
            &["missing key 'axis' in joint 'B'"],
        ),
    ];
    for (from, to, at, expected) in cases {
        expect_error(&edit(from, to), at, expected);
    }
    // Whole tables.
    let no_drive = FOUR_BAR.replace(
        "[drive]\njoint = \"A\"\nangle = 1.2\nmin = 0.5\nmax = 2.5\n",
        "",
    );
    expect_error(&no_drive, "fourbar.toml", &["missing key 'drive'"]);
    let no_joints: String = FOUR_BAR.split("[[joint]]").next().unwrap().to_string();
    expect_error(&no_joints, "fourbar.toml", &["missing key 'joint'"]);
}

#[test]
fn lengths_names_and_references_are_checked() {
    expect_error(
        &edit("com = [1.1, 0.95, 0.0]", "com = [1.1, 0.95]"),
        "fourbar.toml:28:7",
        &[
            "'com' of body 'coupler' has 2 numbers",
            "expected 3 numbers",
        ],
    );
    expect_error(
        &edit(
            "inertia = [0.001, 0.2, 0.2, 0.0, 0.0, 0.0]",
            "inertia = [0.001, 0.2, 0.2]",
        ),
        "fourbar.toml:29:11",
        &["'inertia' of body 'coupler' has 3 numbers", "I_xy"],
    );
    expect_error(
        &edit(
            "gravity = [0.0, -9.8, 0.0]",
            "gravity = [0.0, -9.8, 0.0, 1.0]",
        ),
        "fourbar.toml:4:11",
        &["'gravity' has 4 numbers"],
    );
    expect_error(
        &edit("bodies = [\"crank\", \"coupler\"]", "bodies = [\"crank\"]"),
        "fourbar.toml:45:10",
        &["'bodies' of joint 'B' has 1 names", "expected 2 body names"],
    );
    // Names: valid, unique across bodies and joints.
    expect_error(
        &edit("name = \"FourBar\"", "name = \"Four Bar\""),
        "fourbar.toml:2:8",
        &["invalid mechanism name \"Four Bar\""],
    );
    expect_error(
        &FOUR_BAR.replace("\"coupler\"", "\"2coupler\""),
        "fourbar.toml:26:8",
        &["invalid body name \"2coupler\"", "letter or '_'"],
    );
    expect_error(
        &FOUR_BAR.replace("name = \"C\"", "name = \"C-1\""),
        "fourbar.toml:50:8",
        &["invalid joint name \"C-1\""],
    );
    expect_error(
        &FOUR_BAR.replace("\"rocker\"", "\"crank\""),
        "fourbar.toml:32:8",
        &[
            "body name 'crank' is used twice",
            "first by the body at line 20, column 8",
        ],
    );
    expect_error(
        &FOUR_BAR.replace("name = \"D\"", "name = \"rocker\""),
        "fourbar.toml:56:8",
        &[
            "joint name 'rocker' is used twice",
            "first by the body at line 32, column 8",
        ],
    );
    // References.
    expect_error(
        &edit("fixed = \"ground\"", "fixed = \"earth\""),
        "fourbar.toml:3:9",
        &["fixed names body 'earth'", "no body of that name"],
    );
    expect_error(
        &edit("joint = \"A\"", "joint = \"Z\""),
        "fourbar.toml:7:9",
        &["drive.joint names joint 'Z'"],
    );
    expect_error(
        &edit(
            "bodies = [\"crank\", \"coupler\"]",
            "bodies = [\"crank\", \"cupler\"]",
        ),
        "fourbar.toml:45:20",
        &["bodies of joint 'B' names body 'cupler'"],
    );
    expect_error(
        &edit(
            "bodies = [\"crank\", \"coupler\"]",
            "bodies = [\"crank\", \"crank\"]",
        ),
        "fourbar.toml:45:10",
        &["joint 'B' joins body 'crank' to itself"],
    );
    expect_error(
        &edit("axis = [0.0, 0.0, 2.0]", "axis = [0.0, 0.0, 0.0]"),
        "fourbar.toml:47:9",
        &["the axis of joint 'B' is zero"],
    );
    expect_error(
        &edit(
            "[[body]]\nname = \"ground\"",
            "[[body]]\nname = \"ground\"\n\n[[body]]\nname = \"loose\"\nmass = 1.0\ncom = [0.0, 0.0, 0.0]\ninertia = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]",
        ),
        "fourbar.toml:19:1",
        &["body 'loose' is not connected to the fixed body 'ground'"],
    );
}

#[test]
fn numbers_are_finite_in_range_and_physical() {
    let cases: &[(&str, &str, &str, &[&str])] = &[
        (
            "mass = 1.0",
            "mass = nan",
            "fourbar.toml:27:8",
            &["mass of body 'coupler' is NaN", "finite"],
        ),
        (
            "mass = 1.0",
            "mass = inf",
            "fourbar.toml:27:8",
            &["mass of body 'coupler' is inf"],
        ),
        (
            "com = [1.1, 0.95, 0.0]",
            "com = [1.1, -inf, 0.0]",
            "fourbar.toml:28:13",
            &["com[1] of body 'coupler' is -inf"],
        ),
        (
            "inertia = [0.001, 0.2, 0.2, 0.0, 0.0, 0.0]",
            "inertia = [0.001, 0.2, 0.2, nan, 0.0, 0.0]",
            "fourbar.toml:29:29",
            &["inertia[3] of body 'coupler' is NaN"],
        ),
        (
            "gravity = [0.0, -9.8, 0.0]",
            "gravity = [0.0, -9.8, -inf]",
            "fourbar.toml:4:23",
            &["gravity[2] is -inf"],
        ),
        (
            "angle = 1.2",
            "angle = nan",
            "fourbar.toml:8:9",
            &["drive.angle is NaN"],
        ),
        (
            "max = 2.5",
            "max = inf",
            "fourbar.toml:10:7",
            &["drive.max is inf"],
        ),
        (
            "point = [0.3, 0.8, 0.0]",
            "point = [0.3, nan, 0.0]",
            "fourbar.toml:46:15",
            &["point[1] of joint 'B' is NaN"],
        ),
        (
            "axis = [0.0, 0.0, 2.0]",
            "axis = [0.0, inf, 2.0]",
            "fourbar.toml:47:14",
            &["axis[1] of joint 'B' is inf"],
        ),
        (
            "duration = 4.0",
            "duration = inf",
            "fourbar.toml:14:12",
            &["scenario.duration is inf"],
        ),
        (
            "com = [1.1, 0.95, 0.0]",
            "com = [1.1e16, 0.95, 0.0]",
            "fourbar.toml:28:8",
            &["com[0] of body 'coupler' = 1.1e16 is out of range", "1e15"],
        ),
        (
            "mass = 1.0",
            "mass = 0.0",
            "fourbar.toml:27:8",
            &["body 'coupler' has mass 0 kg; expected > 0"],
        ),
        (
            "mass = 1.0",
            "mass = -2.0",
            "fourbar.toml:27:8",
            &["body 'coupler' has mass -2 kg"],
        ),
        (
            "inertia = [0.001, 0.2, 0.2, 0.0, 0.0, 0.0]",
            "inertia = [0.1, 0.1, 0.1, 0.2, 0.0, 0.0]",
            "fourbar.toml:29:12",
            &[
                "the inertia of body 'coupler' is not positive semi-definite",
                "eigenvalue -1",
            ],
        ),
        (
            "inertia = [0.001, 0.2, 0.2, 0.0, 0.0, 0.0]",
            "inertia = [-0.001, 0.2, 0.2, 0.0, 0.0, 0.0]",
            "fourbar.toml:29:12",
            &["not positive semi-definite"],
        ),
        // Positive definite but no rigid body: 0.001 + 0.001 < 0.025.
        (
            "inertia = [0.001, 0.2, 0.2, 0.0, 0.0, 0.0]",
            "inertia = [0.001, 0.001, 0.025, 0.0, 0.0, 0.0]",
            "fourbar.toml:29:12",
            &[
                "the inertia of body 'coupler' has principal moments [0.001, 0.001, 0.025] kg·m²",
                "violate the triangle inequality (0.001 + 0.001 < 0.025)",
            ],
        ),
        // The same violation in a rotated frame: found from the principal moments.
        (
            "inertia = [0.001, 0.2, 0.2, 0.0, 0.0, 0.0]",
            "inertia = [0.013, 0.013, 0.001, 0.012, 0.0, 0.0]",
            "fourbar.toml:29:12",
            &["violate the triangle inequality"],
        ),
    ];
    for (from, to, at, expected) in cases {
        expect_error(&edit(from, to), at, expected);
    }
    // A positive semi-definite tensor with a zero eigenvalue (a slender rod) is accepted.
    let rod = "inertia = [0.0, 0.2, 0.2, 0.0, 0.0, 0.0]";
    assert!(
        file::parse(
            &edit("inertia = [0.001, 0.2, 0.2, 0.0, 0.0, 0.0]", rod),
            ORIGIN
        )
        .is_ok()
    );
    // The fixed body may give mass properties; its mass may be 0, not negative.
    let fixed = "[[body]]\nname = \"ground\"\nmass = 0.0\ncom = [0.0, 0.0, 0.0]\ninertia = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]";
    assert!(file::parse(&edit("[[body]]\nname = \"ground\"", fixed), ORIGIN).is_ok());
    expect_error(
        &edit(
            "[[body]]\nname = \"ground\"",
            &fixed.replace("mass = 0.0", "mass = -1.0"),
        ),
        "fourbar.toml:18:8",
        &["body 'ground' has mass -1 kg; expected >= 0 (the fixed body)"],
    );
}

#[test]
fn the_drive_range_and_the_scenario_are_checked() {
    expect_error(
        &edit("angle = 1.2", "angle = 2.5"),
        "fourbar.toml:8:9",
        &[
            "drive.min < drive.angle < drive.max does not hold",
            "angle = 2.5",
        ],
    );
    expect_error(
        &edit("min = 0.5", "min = 1.2"),
        "fourbar.toml:8:9",
        &["min = 1.2, angle = 1.2"],
    );
    expect_error(
        &edit("to = 2.0", "to = 2.6"),
        "fourbar.toml:13:6",
        &["scenario.to = 2.6", "[drive.min, drive.max] = [0.5, 2.5]"],
    );
    expect_error(
        &edit("duration = 4.0", "duration = 0.0"),
        "fourbar.toml:14:12",
        &["scenario.duration = 0", "> 0"],
    );
    expect_error(
        &edit("duration = 4.0", "duration = -1"),
        "fourbar.toml:14:12",
        &["scenario.duration = -1"],
    );
}

/// A planar five-bar (DOF 2) written as a file.
fn five_bar() -> String {
    let pts = [(0.0, 0.0), (0.2, 0.9), (1.1, 1.4), (2.1, 0.8), (2.0, 0.0)];
    let mut s = String::from(
        "name = \"FiveBar\"\nfixed = \"b0\"\n[drive]\njoint = \"J0\"\nangle = 0.0\nmin = -1.0\nmax = 1.0\n",
    );
    for k in 0..5 {
        s.push_str(&format!("[[body]]\nname = \"b{k}\"\n"));
        if k > 0 {
            s.push_str(
                "mass = 1.0\ncom = [1.0, 0.5, 0.0]\ninertia = [0.1, 0.1, 0.1, 0.0, 0.0, 0.0]\n",
            );
        }
    }
    for (k, (x, y)) in pts.iter().enumerate() {
        s.push_str(&format!(
            "[[joint]]\nname = \"J{k}\"\nbodies = [\"b{k}\", \"b{}\"]\npoint = [{x:?}, {y:?}, 0.0]\naxis = [0.0, 0.0, 1.0]\n",
            (k + 1) % 5
        ));
    }
    s
}

#[test]
fn a_file_with_dof_2_is_read_but_refused_for_motion_with_its_mobility_report() {
    let f = file::parse(&five_bar(), "fivebar.toml").unwrap();
    let model = f.build().unwrap();
    let r = f.mobility(&model).unwrap();
    assert_eq!((r.rank, r.dof, r.redundant), (3, 2, 3));
    let err = f.build_for_motion().unwrap_err();
    let msg = err.to_string();
    assert!(matches!(err, FileError::Dof { .. }), "{msg}");
    assert_eq!(msg.lines().count(), 1);
    for e in [
        "fivebar.toml: the mechanism has DOF 2 at the described configuration (drive.angle = 0 rad)",
        "rank 3 of 5 joints",
        "3 redundant constraints of 6",
        "need DOF 1",
    ] {
        assert!(msg.contains(e), "'{e}' in: {msg}");
    }
}

/// A chain of `n` moving bodies hanging from `ground`, one joint each: the smallest file of
/// `n + 1` bodies and `n` joints.
fn chain(n: usize) -> String {
    let mut s = String::from(
        "name = \"Chain\"\nfixed = \"ground\"\n[drive]\njoint = \"j0\"\nangle = 0.0\nmin = -1.0\nmax = 1.0\n[[body]]\nname = \"ground\"\n",
    );
    for k in 0..n {
        s.push_str(&format!(
            "[[body]]\nname = \"b{k}\"\nmass = 1.0\ncom = [{k}.5, 0.0, 0.0]\ninertia = [0.0, 0.1, 0.1, 0.0, 0.0, 0.0]\n"
        ));
    }
    for k in 0..n {
        let parent = if k == 0 {
            "ground".to_string()
        } else {
            format!("b{}", k - 1)
        };
        s.push_str(&format!(
            "[[joint]]\nname = \"j{k}\"\nbodies = [\"{parent}\", \"b{k}\"]\npoint = [{k}.0, 0.0, 0.0]\naxis = [0.0, 0.0, 1.0]\n"
        ));
    }
    s
}

#[test]
fn limits_on_size_bodies_and_joints() {
    // The limits leave room for the double hoop with N = 48 (864 bodies, 1296 joints).
    const { assert!(MAX_BODIES >= 4 * 864 && MAX_JOINTS >= 6 * 1296) };
    let p = DoubleHoopParams {
        sides: 48,
        ..DoubleHoopParams::default()
    };
    let hoop48 = builtin::double_hoop(&p, Part::Hoop).unwrap().to_toml();
    assert!(hoop48.len() * 8 < MAX_FILE_BYTES, "{} bytes", hoop48.len());
    let f = file::parse(&hoop48, "hoop48.toml").unwrap();
    assert_eq!(
        (f.assembly().bodies.len(), f.assembly().joints.len()),
        (864, 1296)
    );
    // Past the limits: a clear error before any work on the content.
    let ok = chain(MAX_BODIES - 1);
    assert!(file::parse(&ok, "chain.toml").is_ok());
    expect_error_in(
        &chain(MAX_BODIES),
        "chain.toml",
        &["the file has 4097 bodies", "at most 4096"],
    );
    let mut big = FOUR_BAR.to_string();
    big.push_str(&"#".repeat(MAX_FILE_BYTES + 1 - big.len()));
    expect_error_in(&big, "fourbar.toml", &["bytes", "at most 4194304 bytes"]);
    assert!(matches!(
        file::parse_bytes(big.as_bytes(), ORIGIN),
        Err(FileError::TooLarge { .. })
    ));
    // Joints: two bodies joined by one joint more than the limit.
    let mut many = chain(1);
    for k in 1..=MAX_JOINTS {
        many.push_str(&format!(
            "[[joint]]\nname = \"extra{k}\"\nbodies = [\"ground\", \"b0\"]\npoint = [0.0, 0.0, 0.0]\naxis = [0.0, 0.0, 1.0]\n"
        ));
    }
    expect_error_in(
        &many,
        "chain.toml",
        &["the file has 8193 joints", "at most 8192"],
    );
    // Too few: a mechanism needs a moving body and a joint.
    let lone = "name = \"X\"\nfixed = \"g\"\n[drive]\njoint = \"A\"\nangle = 0.0\nmin = -1.0\nmax = 1.0\n[[body]]\nname = \"g\"\n[[joint]]\nname = \"A\"\nbodies = [\"g\", \"g\"]\npoint = [0.0, 0.0, 0.0]\naxis = [0.0, 0.0, 1.0]\n";
    expect_error_in(
        lone,
        "fourbar.toml",
        &["the file has 1 bodies", "at least 2"],
    );
}

/// [`expect_error`] where only the start of the location matters.
fn expect_error_in(text: &str, at: &str, expected: &[&str]) {
    let origin = at.split(':').next().unwrap();
    let err = file::parse(text, origin).expect_err("accepted");
    let msg = err.to_string();
    assert_eq!(msg.lines().count(), 1, "{msg}");
    assert!(msg.starts_with(at), "{msg}");
    for e in expected {
        assert!(msg.contains(e), "'{e}' in: {msg}");
    }
}

#[test]
fn bytes_that_are_not_utf8_are_located() {
    let mut bytes = FOUR_BAR.as_bytes().to_vec();
    let at = FOUR_BAR.find("crank\"").unwrap();
    bytes[at] = 0xff;
    let err = file::parse_bytes(&bytes, ORIGIN).unwrap_err();
    assert_eq!(
        err.to_string(),
        "fourbar.toml:20:9: the file is not UTF-8 text (invalid byte sequence here)"
    );
}

/// Every `f64` of an assembly, in a fixed order, as bits.
fn bits(a: &Assembly) -> Vec<u64> {
    let mut v: Vec<f64> = vec![a.drive_angle, a.min, a.max];
    v.extend(a.gravity.iter());
    for b in &a.bodies {
        v.push(b.mass);
        v.extend(b.com.coords.iter());
        v.extend(b.inertia.iter());
    }
    for j in &a.joints {
        v.extend(j.point.coords.iter());
        v.extend(j.axis.iter());
    }
    v.iter().map(|x| x.to_bits()).collect()
}

fn assert_round_trip(f: &MechanismFile) {
    let text = f.to_toml();
    let back = file::parse(&text, "written.toml").unwrap_or_else(|e| panic!("{e}\n{text}"));
    assert_eq!(back.assembly(), f.assembly());
    assert_eq!(bits(back.assembly()), bits(f.assembly()), "bit for bit");
    assert_eq!(back.scenario().to.to_bits(), f.scenario().to.to_bits());
    assert_eq!(
        back.scenario().duration.to_bits(),
        f.scenario().duration.to_bits()
    );
    // NOTE: compared as text: a `nan` the file keeps in an extra table is not equal to itself.
    assert_eq!(format!("{:?}", back.extra()), format!("{:?}", f.extra()));
}

#[test]
fn the_writer_round_trips_bit_for_bit() {
    let f = file::parse(FOUR_BAR, ORIGIN).unwrap();
    assert_round_trip(&f);
    let text = f.to_toml();
    assert!(
        text.starts_with("# FourBar: a screwfmu mechanism file (SPEC §5)"),
        "{text}"
    );
    assert!(text.contains("[[body]] # 3\nname = \"rocker\""), "{text}");
    assert!(text.contains("Cut joints"), "{text}");
    assert!(text.contains("[extra"), "{text}");
    for d in [
        builtin::sle3(&sle3::TripleSleParams::default()).unwrap(),
        builtin::double_hoop(&DoubleHoopParams::default(), Part::Hoop).unwrap(),
        builtin::double_hoop(&DoubleHoopParams::default(), Part::OneSector).unwrap(),
    ] {
        assert_round_trip(&d.file);
    }
}

/// Awkward doubles: subnormal, huge, negative zero, many digits.
fn awkward() -> impl Strategy<Value = f64> {
    prop_oneof![
        -1e15f64..1e15,
        -1.0f64..1.0,
        Just(-0.0),
        Just(5e-324),
        Just(1e-300),
        Just(0.1 + 0.2),
        Just(1e15),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn any_values_round_trip_bit_for_bit(
        com in (awkward(), awkward(), awkward()),
        point in (awkward(), awkward(), awkward()),
        g in (awkward(), awkward(), awkward()),
        mass in 1e-300f64..1e15,
        diag in 0.0f64..1e3,
    ) {
        let mut a = file::parse(FOUR_BAR, ORIGIN).unwrap().assembly().clone();
        a.bodies[2].com = Point3::new(com.0, com.1, com.2);
        a.bodies[2].mass = mass;
        a.bodies[2].inertia = Matrix3::from_diagonal_element(diag);
        a.joints[2].point = Point3::new(point.0, point.1, point.2);
        a.gravity = Vector3::new(g.0, g.1, g.2);
        let f = MechanismFile::new(a, None, toml::Table::new()).unwrap();
        assert_round_trip(&f);
    }
}

#[test]
fn values_made_in_code_are_checked_and_canonical() {
    let a = file::parse(FOUR_BAR, ORIGIN).unwrap().assembly().clone();
    // An inertia symmetric to rounding is made symmetric; a clearly asymmetric one is refused.
    let mut b = a.clone();
    b.bodies[1].inertia[(1, 0)] = -0.003 * (1.0 + 1e-15);
    let f = MechanismFile::new(b, None, toml::Table::new()).unwrap();
    let i = f.assembly().bodies[1].inertia;
    assert_eq!(i[(0, 1)], i[(1, 0)]);
    let mut b = a.clone();
    b.bodies[1].inertia[(1, 0)] = 0.5;
    let err = MechanismFile::new(b, None, toml::Table::new()).unwrap_err();
    assert_eq!(
        err.to_string(),
        "<in code>: the inertia of body 'crank' is not symmetric"
    );
    // A non-unit axis is normalized as the reader does.
    let mut b = a.clone();
    b.joints[2].axis = nalgebra::Unit::new_unchecked(Vector3::new(0.0, 0.0, 3.0));
    let f = MechanismFile::new(b, None, toml::Table::new()).unwrap();
    assert_eq!(f.assembly().joints[2].axis.into_inner(), Vector3::z());
    // The same checks as a file's, located in code.
    let mut b = a.clone();
    b.bodies[2].mass = -1.0;
    assert_eq!(
        MechanismFile::new(b, None, toml::Table::new())
            .unwrap_err()
            .to_string(),
        "<in code>: body 'coupler' has mass -1 kg; expected > 0"
    );
    let err = MechanismFile::new(
        a,
        Some(Scenario {
            to: 9.0,
            duration: 1.0,
        }),
        toml::Table::new(),
    )
    .unwrap_err();
    assert!(err.to_string().contains("scenario.to = 9"), "{err}");
}

#[test]
fn the_built_ins_as_files_have_the_spec_mobility() {
    let cases = [
        (
            builtin::sle3(&sle3::TripleSleParams::default()).unwrap(),
            (12, 15, 4, 14, 1),
        ),
        (
            builtin::double_hoop(&DoubleHoopParams::default(), Part::Hoop).unwrap(),
            (216, 324, 109, 323, 1),
        ),
        (
            builtin::double_hoop(&DoubleHoopParams::default(), Part::OneSector).unwrap(),
            (24, 32, 9, 31, 1),
        ),
        (
            builtin::double_hoop(&DoubleHoopParams::default(), Part::TwoSectors).unwrap(),
            (42, 59, 18, 58, 1),
        ),
    ];
    for (d, (bodies, joints, loops, rank, dof)) in cases {
        let f = file::parse(&d.to_toml(), "built-in.toml").unwrap();
        let model = f.build_for_motion().unwrap();
        let r = f.mobility(&model).unwrap();
        assert_eq!(
            (r.bodies, r.joints, r.loops, r.rank, r.dof),
            (bodies, joints, loops, rank, dof),
            "{}",
            f.assembly().name
        );
    }
}

/// Relative to its scale, how far a described number may be from the model's: the writer of
/// `describe` sets rounding noise below 4 ulps of the scale to 0.
const NOISE: f64 = 4.0 * f64::EPSILON;

#[test]
fn a_described_built_in_is_its_model_at_the_scenario_start() {
    let m = sle3::build(&sle3::TripleSleParams::default()).unwrap();
    let mut d = Data::new(&m);
    kinematics::update(&m, &mut d, 0.1).unwrap();
    let want = Assembly::from_model(&m, &d, 0.0, std::f64::consts::FRAC_PI_2);
    let got = builtin::sle3(&sle3::TripleSleParams::default())
        .unwrap()
        .file;
    let got = got.assembly();
    assert_eq!(got.drive_angle, 0.1);
    let scale = want.length_scale();
    for (g, w) in got.bodies.iter().zip(&want.bodies) {
        assert_eq!((g.name.as_str(), g.mass), (w.name.as_str(), w.mass));
        assert!((g.com - w.com).amax() <= NOISE * scale, "{}", g.name);
        assert!(
            (g.inertia - w.inertia).amax() <= NOISE * w.inertia.amax(),
            "{}",
            g.name
        );
    }
    for (g, w) in got.joints.iter().zip(&want.joints) {
        assert_eq!((g.parent, g.child), (w.parent, w.child));
        assert!((g.point - w.point).amax() <= NOISE * scale, "{}", g.name);
        assert!(
            (g.axis.into_inner() - w.axis.into_inner()).amax() <= NOISE,
            "{}",
            g.name
        );
    }
    // The scenarios: SPEC §1's end points in its 2 s; SPEC §2's cycloid, bit for bit.
    let f = builtin::sle3(&sle3::TripleSleParams::default())
        .unwrap()
        .file;
    assert_eq!(f.scenario().to, sle3::default_scenario(2.0).0);
    assert_eq!(f.scenario().duration, 2.0);
    let f = builtin::double_hoop(&DoubleHoopParams::default(), Part::Hoop)
        .unwrap()
        .file;
    for t in [0.0, 1.0, 30.0, 59.5, 119.0, 120.0] {
        assert_eq!(f.motion(t), dh::default_scenario(t), "t = {t}");
    }
    let names: Vec<&str> = f
        .assembly()
        .joints
        .iter()
        .map(|j| j.name.as_str())
        .collect();
    assert!(
        names.contains(&"CSa0_IB0") && names.contains(&"ISa11_IT0"),
        "{names:?}"
    );
}

fn examples_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/mechanisms")
}

/// Every example file: its path and its parsed content.
fn examples() -> Vec<(PathBuf, MechanismFile)> {
    let mut paths: Vec<PathBuf> = std::fs::read_dir(examples_dir())
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    paths.sort();
    paths
        .into_iter()
        .map(|p| {
            let text = std::fs::read_to_string(&p).unwrap();
            let f = file::parse(&text, &p.display().to_string()).unwrap_or_else(|e| panic!("{e}"));
            (p, f)
        })
        .collect()
}

#[test]
fn the_committed_built_in_examples_are_what_describe_writes_now() {
    let dir = examples_dir();
    for (name, d) in [
        (
            "sle3.toml",
            builtin::sle3(&sle3::TripleSleParams::default()).unwrap(),
        ),
        (
            "hoop12.toml",
            builtin::double_hoop(&DoubleHoopParams::default(), Part::Hoop).unwrap(),
        ),
    ] {
        let committed = std::fs::read_to_string(dir.join(name)).unwrap();
        assert!(
            committed == d.to_toml(),
            "examples/mechanisms/{name} is stale: regenerate it with \
             `screwfmu describe {} --out examples/mechanisms/{name}`",
            if name == "sle3.toml" { "sle3" } else { "hoop" }
        );
    }
}

#[test]
fn every_example_has_dof_1_and_a_sane_scenario() {
    let found = examples();
    let names: Vec<String> = found
        .iter()
        .map(|(p, _)| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    for want in [
        "bennett.toml",
        "hoberman_ring6.toml",
        "hoop12.toml",
        "lazy_tongs4.toml",
        "sle3.toml",
    ] {
        assert!(names.iter().any(|n| n == want), "{want} missing: {names:?}");
    }
    for (p, f) in &found {
        let a = f.assembly();
        let model = f.build_for_motion().unwrap_or_else(|e| panic!("{e}"));
        let r = f.mobility(&model).unwrap();
        assert!(r.dof == 1 && !r.singular, "{}: {r}", p.display());
        let s = f.scenario();
        assert!(
            s.to > a.min && s.to < a.max && s.to != a.drive_angle,
            "{}: scenario.to = {}",
            p.display(),
            s.to
        );
        assert!(s.duration > 0.0 && s.duration <= 600.0, "{}", p.display());
        assert!(file::is_valid_name(&a.name));
    }
}

/// Values a fuzzed field is replaced by: wrong types, non-finite, out of range, odd TOML.
const BAD_VALUES: &[&str] = &[
    "nan",
    "inf",
    "-inf",
    "+nan",
    "1e999",
    "-0.0",
    "0",
    "-1",
    "1e300",
    "\"text\"",
    "''",
    "true",
    "[]",
    "[1.0]",
    "[1.0, 2.0]",
    "[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]",
    "[\"a\", \"b\"]",
    "{}",
    "{ a = 1 }",
    "1979-05-27T07:32:00Z",
    "[[1.0]]",
    "0x10",
    "1_000.5",
    "[nan, 0.0, 0.0]",
    "[0.0, 0.0, 0.0]",
    "[1e16, 0.0, 0.0]",
    "\"ground\"",
    "\"A\"",
    "[\"ground\", \"ground\"]",
    "[\"crank\", \"nobody\"]",
    "\"\"",
    "\"a b\"",
    "\"\u{e9}t\u{e9}\"",
    "9223372036854775807",
    "-9223372036854775808",
    "1.7976931348623157e308",
    "[[]]",
    "\"\"\"multi\nline\"\"\"",
];

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    /// Random bytes: never a panic, always a one-line error naming the file.
    #[test]
    fn fuzz_random_bytes_give_an_error_never_a_panic(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        match file::parse_bytes(&bytes, "fuzz.toml") {
            Ok(f) => prop_assert!(f.build().is_ok()),
            Err(e) => {
                let msg = e.to_string();
                prop_assert!(msg.starts_with("fuzz.toml"), "{}", msg);
                prop_assert_eq!(msg.lines().count(), 1, "{}", msg);
            }
        }
    }

    /// The valid file with one line changed: a value replaced, the line deleted or duplicated,
    /// a key renamed. Either a valid file (which then round-trips and builds) or a one-line error.
    #[test]
    fn fuzz_one_broken_field_gives_an_error_never_a_panic(
        line in 0usize..80,
        how in 0usize..4,
        value in proptest::sample::select(BAD_VALUES),
        garbage in "[ -~]{0,12}",
    ) {
        let lines: Vec<&str> = FOUR_BAR.lines().collect();
        let k = line % lines.len();
        let mut out: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
        let target = lines[k];
        match how {
            0 => if let Some((key, _)) = target.split_once(" = ") {
                out[k] = format!("{key} = {value}");
            },
            1 => { out.remove(k); }
            2 => out.insert(k, target.to_string()),
            _ => out[k] = format!("{target}{garbage}"),
        }
        let text = out.join("\n");
        match file::parse(&text, "fuzz.toml") {
            Ok(f) => {
                assert_round_trip(&f);
                if let Ok(model) = f.build() {
                    let _ = f.mobility(&model).map(|r| r.dof);
                }
            }
            Err(e) => {
                let msg = e.to_string();
                prop_assert!(msg.starts_with("fuzz.toml"), "{}", msg);
                prop_assert_eq!(msg.lines().count(), 1, "{}", msg);
            }
        }
    }
}

/// Positions placed by loop closure (each cut joint closed to 1e-12 m) against a closed form:
/// a few joints' errors add up.
const CLOSED_FORM: f64 = 1e-11;

#[test]
fn the_hoberman_ring_deploys_radially_as_its_closed_form_says() {
    // Its pivots stay on a circle of radius ρ = r sin(q/2) / sin(π/N) (the rhombi of side r
    // have the half angle β = (π − q)/2 at the pivots and the chord 2 r cos β = 2ρ sin(π/N)).
    let path = examples_dir().join("hoberman_ring6.toml");
    let f = file::parse(&std::fs::read_to_string(&path).unwrap(), "ring").unwrap();
    let model = f.build_for_motion().unwrap();
    let (n, r) = (6.0, 0.5);
    let h = |k: usize| f.joint_id(&format!("H{k}")).unwrap().index();
    let mut d = Data::new(&model);
    for q in [0.3, 1.0, 1.6, 2.2, 2.9] {
        kinematics::update(&model, &mut d, q).unwrap();
        let rho = r * (q / 2.0).sin() / (std::f64::consts::PI / n).sin();
        let p = |k: usize| d.placement.joints[h(k)].point;
        // Opposite pivots are a diameter apart; neighbours a chord.
        let diameter = (p(3) - p(0)).norm();
        let chord = (p(1) - p(0)).norm();
        assert!(
            (diameter - 2.0 * rho).abs() < CLOSED_FORM,
            "q = {q}: {diameter} vs {}",
            2.0 * rho
        );
        let want = 2.0 * rho * (std::f64::consts::PI / n).sin();
        assert!(
            (chord - want).abs() < CLOSED_FORM,
            "q = {q}: chord {chord} vs {want}"
        );
    }
}
