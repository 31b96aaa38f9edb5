//! `screwfmu::view`: the drawing derived from the model, the keyframes' interpolation bound, the
//! page's stored poses decoded back, the page's self-containment, the icon. (The page in a real
//! browser: tests/python/test_view.py.)

use nalgebra::{Matrix3, Point3, Unit, Vector3};
use screwfmu::graph::{BodyId, JointId};
use screwfmu::mechanisms::assembly::{self, Assembly, AssemblyBody, AssemblyJoint};
use screwfmu::mechanisms::{double_hoop, sle3};
use screwfmu::model::Model;
use screwfmu::view::drawing::{Drawing, Role};
use screwfmu::view::trajectory::{KEYFRAME_TOLERANCE, interpolate};
use screwfmu::view::{self, Page, Trajectory, ViewError};

fn sle3_motion() -> (Model, Trajectory) {
    let m = sle3::build(&sle3::TripleSleParams::default()).unwrap();
    let times: Vec<f64> = (0..=200).map(|k| 0.01 * k as f64).collect();
    let angles: Vec<f64> = times.iter().map(|&t| sle3::default_scenario(t).0).collect();
    let traj = Trajectory::from_angles(&m, &times, &angles).unwrap();
    (m, traj)
}

fn hoop_motion() -> (Model, Trajectory) {
    let m = double_hoop::build(&double_hoop::DoubleHoopParams::default()).unwrap();
    let times: Vec<f64> = (0..=120).map(f64::from).collect();
    let angles: Vec<f64> = times
        .iter()
        .map(|&t| double_hoop::default_scenario(t).0)
        .collect();
    let traj = Trajectory::from_angles(&m, &times, &angles).unwrap();
    (m, traj)
}

fn solids_of(d: &Drawing, body: usize) -> Vec<Role> {
    d.solids
        .iter()
        .filter(|s| s.body == body)
        .map(|s| s.role)
        .collect()
}

#[test]
fn the_triple_sle_is_drawn_as_six_hubs_six_bars_on_its_base_with_the_drive_marked() {
    let (m, traj) = sle3_motion();
    let d = traj.drawing(&m);
    assert_eq!((d.hubs, d.bars), (6, 6));
    for (b, body) in m.bodies.iter().enumerate() {
        let roles = solids_of(&d, b);
        let want: &[Role] = if b == m.fixed.index() {
            &[Role::Base, Role::Ground]
        } else if body.name.starts_with("hub") {
            &[Role::Hub]
        } else if b == m.joints[m.drive.index()].child.index() {
            &[Role::Bar, Role::Drive]
        } else {
            &[Role::Bar]
        };
        assert_eq!(roles, want, "{}", body.name);
    }
    // Up is against gravity.
    assert!((d.up.into_inner() - Vector3::z()).norm() < 1e-15);
}

#[test]
fn the_hoop_is_drawn_as_four_nodes_and_fourteen_bars_per_sector() {
    let (m, traj) = hoop_motion();
    let d = traj.drawing(&m);
    let n = double_hoop::DoubleHoopParams::default().sides;
    assert_eq!((d.hubs, d.bars), (4 * n, 14 * n));
    for (b, body) in m.bodies.iter().enumerate() {
        let is_node = ["IT", "IB", "OT", "OB"].iter().any(|p| {
            body.name
                .strip_prefix(p)
                .is_some_and(|r| r.parse::<u32>().is_ok())
        });
        let roles = solids_of(&d, b);
        let main = roles[0];
        if b == m.fixed.index() {
            assert_eq!(main, Role::Base, "{}", body.name);
        } else {
            assert_eq!(
                main,
                if is_node { Role::Hub } else { Role::Bar },
                "{}",
                body.name
            );
        }
    }
}

/// Distance from `p` to the segment `a b`.
fn to_segment(p: &Point3<f64>, a: &Point3<f64>, b: &Point3<f64>) -> f64 {
    let d = b - a;
    let s = ((p - a).dot(&d) / d.norm_squared()).clamp(0.0, 1.0);
    (p - (a + s * d)).norm()
}

#[test]
fn every_bar_passes_through_the_joints_of_its_body_and_every_hub_contains_them() {
    for (m, traj) in [sle3_motion(), hoop_motion()] {
        let d = traj.drawing(&m);
        let r = &traj.reference;
        for (j, joint) in m.joints.iter().enumerate() {
            for b in [joint.parent.index(), joint.child.index()] {
                let p_b = r.poses[b].inverse_transform_point(&r.joints[j].point);
                let covered = d
                    .solids
                    .iter()
                    .filter(|s| s.body == b)
                    .any(|s| match s.role {
                        Role::Bar | Role::Base if s.vertices.len() == 12 => {
                            // The prism's axis: the centroids of its two end sections.
                            let c = |k: usize| {
                                Point3::from(
                                    s.vertices[6 * k..6 * k + 6]
                                        .iter()
                                        .map(|v| v.coords)
                                        .sum::<Vector3<f64>>()
                                        / 6.0,
                                )
                            };
                            to_segment(&p_b, &c(0), &c(1)) < 1e-9 * d.extent
                        }
                        Role::Hub | Role::Base if s.vertices.len() == 8 => {
                            let lo = s
                                .vertices
                                .iter()
                                .fold(Vector3::repeat(f64::INFINITY), |a, v| a.inf(&v.coords));
                            let hi = s
                                .vertices
                                .iter()
                                .fold(Vector3::repeat(f64::NEG_INFINITY), |a, v| a.sup(&v.coords));
                            (0..3).all(|i| lo[i] < p_b[i] && p_b[i] < hi[i])
                        }
                        _ => false,
                    });
                assert!(
                    covered,
                    "{}: joint {} not on body {}",
                    m.name, joint.name, m.bodies[b].name
                );
            }
        }
    }
}

/// A planar four-bar (ground, crank, coupler, rocker) with a pendulum hung on the coupler off
/// its line, assembled at one configuration (SPEC §5's form): the drawing knows no mechanism.
/// (Its DOF is 2: the drawing needs only the described configuration.)
fn four_bar_with_pendulum() -> (Model, Trajectory) {
    let body = |name: &str, com: [f64; 3]| AssemblyBody {
        name: name.into(),
        mass: 1.0,
        com: Point3::from(com),
        inertia: Matrix3::identity() * 0.01,
    };
    let joint = |name: &str, parent: u32, child: u32, p: [f64; 3]| AssemblyJoint {
        name: name.into(),
        parent: BodyId(parent),
        child: BodyId(child),
        point: Point3::from(p),
        axis: Unit::new_normalize(Vector3::y()),
        kind: screwfmu::graph::JointKind::Revolute,
        axis2: None,
    };
    let a = Assembly {
        name: "FourBar".into(),
        bodies: vec![
            body("ground", [0.5, 0.0, 0.0]),
            body("crank", [0.0, 0.0, 0.2]),
            body("coupler", [0.5, 0.0, 0.5]),
            body("rocker", [1.0, 0.0, 0.25]),
            body("pendulum", [0.5, 0.0, 0.1]),
        ],
        joints: vec![
            joint("A", 0, 1, [0.0, 0.0, 0.0]),
            joint("B", 1, 2, [0.0, 0.0, 0.4]),
            joint("C", 2, 3, [1.0, 0.0, 0.6]),
            joint("D", 3, 0, [1.0, 0.0, 0.0]),
            // Off the coupler's line B–C by 0.2 m.
            joint("E", 2, 4, [0.5, 0.0, 0.3]),
        ],
        fixed: BodyId(0),
        drive: JointId(0),
        drive_angle: 1.0,
        min: 0.5,
        max: 1.5,
        gravity: Vector3::new(0.0, 0.0, -9.81),
    };
    let model = assembly::build(&a).unwrap();
    let reference = assembly::reference_placement(&a);
    let traj = Trajectory::from_placements(&model, &[0.0], &[1.0], vec![reference]).unwrap();
    (model, traj)
}

#[test]
fn any_mechanism_is_drawn_from_its_joints_struts_for_off_line_joints_a_bar_to_the_com_for_one_joint()
 {
    let (m, traj) = four_bar_with_pendulum();
    let d = traj.drawing(&m);
    assert_eq!((d.hubs, d.bars), (0, 5));
    // The ground is the base bar A–D on its plate; the crank carries the drive pin.
    assert_eq!(solids_of(&d, 0), [Role::Base, Role::Ground]);
    assert_eq!(solids_of(&d, 1), [Role::Bar, Role::Drive]);
    // The coupler: the bar B–C and one strut to E.
    assert_eq!(solids_of(&d, 2), [Role::Bar, Role::Bar]);
    // The pendulum: one joint, a bar from E to its centre of mass.
    assert_eq!(solids_of(&d, 4), [Role::Bar]);
}

#[test]
fn keyframes_interpolate_every_frame_within_the_tolerance_with_far_fewer_frames() {
    for (m, traj) in [sle3_motion(), hoop_motion()] {
        let d = traj.drawing(&m);
        let keys = traj.keyframes(&d);
        assert_eq!(keys.first(), Some(&0));
        assert_eq!(keys.last(), Some(&(traj.len() - 1)));
        assert!(
            keys.len() * 4 < traj.len(),
            "{}: {} keyframes",
            m.name,
            keys.len()
        );
        let tol = KEYFRAME_TOLERANCE * d.extent;
        let mut worst = 0.0f64;
        for w in keys.windows(2) {
            let (a, b) = (w[0], w[1]);
            for k in a..=b {
                let s = (traj.times[k] - traj.times[a]) / (traj.times[b] - traj.times[a]);
                for solid in &d.solids {
                    let pose =
                        interpolate(&traj.poses[a][solid.body], &traj.poses[b][solid.body], s);
                    let exact = traj.poses[k][solid.body];
                    for v in &solid.vertices {
                        worst = worst.max((pose * v - exact * v).norm());
                    }
                }
            }
        }
        assert!(worst <= tol, "{}: {worst} m > {tol} m", m.name);
    }
}

/// The text between `key` and the next `end` in the page.
fn field<'a>(html: &'a str, key: &str, end: char) -> &'a str {
    let start = html.find(key).unwrap_or_else(|| panic!("no {key}")) + key.len();
    let len = html[start..].find(end).unwrap();
    &html[start..start + len]
}

fn numbers(s: &str) -> Vec<f64> {
    s.split(',').map(|x| x.trim().parse().unwrap()).collect()
}

#[test]
fn the_poses_the_page_stores_decode_to_the_keyframes_within_their_quanta() {
    for (m, traj) in [sle3_motion(), hoop_motion()] {
        let page = Page {
            title: "t",
            ..Page::default()
        };
        let html = view::html(&m, &traj, &page).unwrap();
        let res: Vec<i64> = field(&html, "\"poses\":\"", '"')
            .split(',')
            .map(|x| x.parse().unwrap())
            .collect();
        let times = numbers(field(&html, "\"t\":[", ']'));
        let origin = numbers(field(&html, "\"origin\":[", ']'));
        let pq: f64 = field(&html, "\"pq\":", ',').parse().unwrap();
        let rq: f64 = field(&html, "\"rq\":", ',').parse().unwrap();
        let keys = traj.keyframes(&traj.drawing(&m));
        let (nk, nb) = (keys.len(), m.nbodies());
        assert_eq!(times.len(), nk);
        assert_eq!(res.len(), nk * nb * 7);
        // The decoder of viewer.js: value = prediction from the two keyframes before + residual.
        let mut v = vec![0i64; nk * nb * 7];
        for i in 0..nk * nb * 7 {
            let (k, rest) = (i / (nb * 7), i % (nb * 7));
            let at = |k: usize| v[k * nb * 7 + rest] as f64;
            let p = match k {
                0 => 0.0,
                1 => at(0),
                _ => {
                    let r = (times[k] - times[k - 1]) / (times[k - 1] - times[k - 2]);
                    (at(k - 1) + (at(k - 1) - at(k - 2)) * r + 0.5).floor()
                }
            };
            v[i] = p as i64 + res[i];
        }
        for (kk, &k) in keys.iter().enumerate() {
            assert_eq!(times[kk], traj.times[k]);
            for b in 0..nb {
                let o = (kk * nb + b) * 7;
                let pos = Vector3::from_fn(|i, _| origin[i] + pq * v[o + i] as f64);
                let exact = traj.poses[k][b];
                assert!(
                    (pos - exact.translation.vector).norm() <= pq,
                    "{} {b}",
                    m.name
                );
                let q = [3, 4, 5, 6].map(|c| rq * v[o + c] as f64);
                let e = exact.rotation;
                let same = |s: f64| {
                    [e.w, e.i, e.j, e.k]
                        .iter()
                        .zip(&q)
                        .all(|(a, b)| (s * a - b).abs() <= rq)
                };
                assert!(same(1.0) || same(-1.0), "{} body {b} at {k}", m.name);
            }
        }
    }
}

#[test]
fn the_page_is_one_self_contained_document() {
    let (m, traj) = sle3_motion();
    let page = Page {
        title: "A <b>title</b>",
        summary: "x & y",
        motion: "The default scenario",
        sections: "<h2>More</h2>",
    };
    let html = view::html(&m, &traj, &page).unwrap();
    assert!(html.starts_with("<!DOCTYPE html>"));
    assert!(html.contains("<title>A &lt;b&gt;title&lt;/b&gt;</title>"));
    assert!(html.contains("<p>x &amp; y</p>"));
    assert!(html.contains("<h2>More</h2>"));
    for outside in [
        "http:",
        "https:",
        "//cdn",
        " src=",
        "<link",
        "import(",
        "fetch(",
        "XMLHttpRequest",
    ] {
        assert!(
            !html.contains(outside),
            "the page refers outside itself: {outside}"
        );
    }
    assert_eq!(html.matches("<canvas").count(), 1);
    assert_eq!(html.matches("window.SCREWFMU_VIEW = ").count(), 1);
    // The same inputs give the same page (the FMU stays byte-identical).
    assert_eq!(html, view::html(&m, &traj, &page).unwrap());
}

fn opaque_share(img: &view::raster::Image) -> f64 {
    img.rgba.chunks(4).filter(|p| p[3] > 0).count() as f64 / (img.width * img.height) as f64
}

fn has_colour(img: &view::raster::Image, role: Role) -> bool {
    let c = role.rgb().map(f64::from);
    img.rgba.chunks(4).any(|p| {
        if p[3] < 255 {
            return false;
        }
        // A shaded pixel of the role: its colour times one shade in [AMBIENT, 1].
        let s = f64::from(p[0]) / c[0];
        s > 0.35 && (0..3).all(|i| (f64::from(p[i]) - s * c[i]).abs() <= 3.0)
    })
}

#[test]
fn the_icon_is_deterministic_and_shows_bars_hubs_and_the_drive() {
    for (m, traj) in [sle3_motion(), hoop_motion()] {
        let a = view::icon(&m, &traj, 128).unwrap();
        assert_eq!(a, view::icon(&m, &traj, 128).unwrap());
        assert_eq!(a.rgba.len(), 4 * 128 * 128);
        let share = opaque_share(&a);
        assert!(share > 0.05 && share < 0.8, "{}: {share}", m.name);
        // The hoop's drive pin (as wide as 1.4 bars of 0.4 % of the hoop) is below a pixel at
        // 128 pixels for 216 bodies; the triple SLE's shows.
        let roles: &[Role] = if m.nbodies() < 20 {
            &[Role::Bar, Role::Hub, Role::Drive]
        } else {
            &[Role::Bar, Role::Hub]
        };
        for &role in roles {
            assert!(has_colour(&a, role), "{}: no {role:?} pixel", m.name);
        }
        // The corners are background.
        for &(x, y) in &[(0, 0), (127, 0), (0, 127), (127, 127)] {
            assert_eq!(a.rgba[4 * (y * 128 + x) + 3], 0);
        }
    }
}

#[test]
fn the_bus_icon_is_its_equivalent_box_with_the_attachment_marked() {
    let inertia = Matrix3::from_diagonal(&Vector3::new(800.0, 900.0, 600.0));
    let img = view::bus_icon(1000.0, &inertia, &Vector3::new(0.0, 0.0, 1.0), 64);
    assert!(has_colour(&img, Role::Hub) && has_colour(&img, Role::Drive));
    let d = Drawing::equivalent_box(1000.0, &inertia, &Vector3::new(0.0, 0.0, 1.0));
    // Sides a with I_1 = m (a_2² + a_3²) / 12: a² = 4.2, 3.0, 6.6 m² along x, y, z.
    let half = |axis: Vector3<f64>| {
        d.solids[0]
            .vertices
            .iter()
            .map(|v| v.coords.dot(&axis))
            .fold(f64::NEG_INFINITY, f64::max)
    };
    for (axis, a2) in [
        (Vector3::x(), 4.2f64),
        (Vector3::y(), 3.0),
        (Vector3::z(), 6.6),
    ] {
        assert!((half(axis) - a2.sqrt() / 2.0).abs() < 1e-9, "{axis:?}");
    }
}

#[test]
fn bad_motions_are_errors_not_panics() {
    let (m, _) = sle3_motion();
    assert_eq!(Trajectory::from_angles(&m, &[], &[]), Err(ViewError::Empty));
    assert!(matches!(
        Trajectory::from_angles(&m, &[0.0, 1.0], &[0.5]),
        Err(ViewError::Length { .. })
    ));
    assert!(matches!(
        Trajectory::from_angles(&m, &[1.0, 1.0], &[0.5, 0.6]),
        Err(ViewError::Times { .. })
    ));
    assert!(matches!(
        Trajectory::from_angles(&m, &[0.0, f64::NAN], &[0.5, 0.6]),
        Err(ViewError::Times { .. } | ViewError::NotFinite { .. })
    ));
    assert!(matches!(
        Trajectory::from_angles(&m, &[0.0, 1.0], &[0.5, 2.0]),
        Err(ViewError::Angle { .. })
    ));
    // A trajectory of another model.
    let (_, hoop) = hoop_motion();
    assert!(matches!(
        view::html(&m, &hoop, &Page::default()),
        Err(ViewError::Length { .. })
    ));
    assert!(matches!(
        view::icon(&m, &hoop, 16),
        Err(ViewError::Length { .. })
    ));
    // A single frame is a still picture.
    let still = Trajectory::from_angles(&m, &[0.0], &[0.5]).unwrap();
    assert!(view::html(&m, &still, &Page::default()).is_ok());
}

#[test]
fn a_mechanism_placed_by_loop_closure_is_drawn_and_moves_as_its_closed_form() {
    // The triple SLE written as an assembly (what `screwfmu describe` and a mechanism file
    // give) is placed by loop closure; its drawing and motion are the built-in's.
    let (m, closed) = sle3_motion();
    let mut data = screwfmu::model::Data::new(&m);
    screwfmu::kinematics::update(&m, &mut data, 0.4).unwrap();
    let a = Assembly::from_model(&m, &data, 0.05, 1.55);
    let fm = assembly::build(&a).unwrap();
    let k: Vec<usize> = (0..closed.len()).step_by(20).collect();
    let times: Vec<f64> = k.iter().map(|&i| closed.times[i]).collect();
    let angles: Vec<f64> = k.iter().map(|&i| closed.angles[i]).collect();
    let traj = Trajectory::from_angles(&fm, &times, &angles).unwrap();
    for (j, &i) in k.iter().enumerate() {
        for b in 0..m.nbodies() {
            let (p, q) = (
                traj.poses[j][b].translation.vector,
                closed.poses[i][b].translation.vector,
            );
            assert!((p - q).norm() < 1e-9, "body {b} at t = {}", closed.times[i]);
        }
    }
    let d = traj.drawing(&fm);
    assert_eq!((d.hubs, d.bars), (6, 6));
    let html = view::html(&fm, &traj, &Page::default()).unwrap();
    assert!(html.contains("12 bodies (6 bars, 6 hubs)"));
}

#[test]
fn screwfmu_view_writes_the_page_and_a_bad_csv_is_one_line_with_exit_2() {
    let dir = std::env::temp_dir().join(format!("screwfmu-view-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let run = |args: &[&str]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_screwfmu"))
            .args(args)
            .env("RUST_BACKTRACE", "1")
            .output()
            .unwrap()
    };
    let out = dir.join("sub/sle3.html");
    let o = run(&["view", "sle3", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let html = std::fs::read_to_string(&out).unwrap();
    assert!(html.contains("<canvas id=\"v3d-canvas\"") && html.contains("201 frames"));
    // A CSV's drive angles: the motion it holds.
    let csv = dir.join("m.csv");
    std::fs::write(&csv, "time [s],beta [rad]\n0,0.2\n0.5,0.4\n1,0.6\n").unwrap();
    let o = run(&[
        "view",
        "sle3",
        "--csv",
        csv.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(
        std::fs::read_to_string(&out)
            .unwrap()
            .contains("3 frames from t = 0 s to 1 s")
    );
    for (text, says) in [
        ("time,speed\n0,1\n", "no drive-angle column"),
        (
            "time,beta\n0,0.2\n1,x\n",
            "line 3: drive angle 'x' is not a finite number",
        ),
        ("time,beta\n0,0.2\n1,3\n", "outside the admissible range"),
        ("time,beta\n1,0.2\n0,0.3\n", "times must increase"),
    ] {
        std::fs::write(&csv, text).unwrap();
        let o = run(&[
            "view",
            "sle3",
            "--csv",
            csv.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{text}: {err}");
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.contains(says), "{text}: {err}");
    }
    let o = run(&["view", "hoop", "--n", "2"]);
    assert_eq!(o.status.code(), Some(2));
    let _ = std::fs::remove_dir_all(&dir);
}
