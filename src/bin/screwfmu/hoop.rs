//! `screwfmu mobility hoop` and `screwfmu deploy hoop`: the double-hoop truss of paper 2 with
//! SPEC §2's default parameters and a chosen number of sides N.
//!
//! Interface (see `hoop_unavailable.rs` on the `cli` branch, which this file replaces):
//! [`AVAILABLE`], [`mobility`] (the report text) and [`deploy`] (writes the CSV and SVG files
//! into `args.out`, returns the summary text). Arguments come parsed by `args.rs`.
//!
//! `deploy` runs the default scenario (cycloidal 10° → 118° in 120 s) by the symmetric fast path,
//! checks it against the general screw solve at a few times, and writes:
//! - `hoop_trajectory.csv`: time, θ, its rate and acceleration, the drive torque, kinetic and
//!   potential energy, and for paper 2's selected components (node E = IT1, inner rod EG = ISa0,
//!   connected rod BH = CSb0, outer rod BD = OSa0, outer node D = OT1) the angular velocity, the
//!   centre-of-mass velocity, the angular acceleration and the centre-of-mass acceleration
//!   (world frame W, origin at OB0);
//! - `hoop_fig18_angular_velocity.svg` … `hoop_fig21_linear_acceleration.svg` and
//!   `hoop_fig22_torque.svg`, like paper 2's Figs. 18–22;
//! - `hoop_top_view.svg` and `hoop_side_view.svg`: the hoop at θ = 10°, 45°, 80° and φ.

use crate::args::{HoopDeployArgs, HoopMobilityArgs, HoopPart};
use crate::error::CliError;
use crate::plot::{self, Chart, Curve, Dash};
use crate::summary;
use crate::table::Table;
use nalgebra::Vector3;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use screwfmu::dynamics;
use screwfmu::graph::BodyId;
use screwfmu::kinematics::{self, MobilityReport};
use screwfmu::mechanisms::double_hoop::{
    self as dh, DEFAULT_STOP_TIME, DoubleHoopParams, Part, SELECTED_COMPONENTS, fast::FastPath,
};
use screwfmu::model::{Data, Model};
use std::fmt::Write as _;
use std::path::PathBuf;

/// The hoop commands work in this build.
pub const AVAILABLE: bool = true;

/// θ of `mobility hoop` without `--theta` (degrees): half-way to SPEC's φ = 120°.
pub const DEFAULT_THETA_DEG: f64 = 60.0;

/// Output interval of `deploy hoop` (s): 241 rows over the 120 s scenario.
pub const DEPLOY_DT: f64 = 0.5;

/// Times (s) at which `deploy` also runs the general path and compares.
const CHECK_TIMES: [f64; 5] = [0.0, 30.0, 60.0, 90.0, 120.0];

/// SPEC §2's check values at t = 30 s for N = 12.
const SPEC_CHECK: [(&str, f64); 3] = [
    ("θ (°)", 19.81126615),
    ("T (N·m)", 0.2992188985),
    ("K (J)", 0.04602580522),
];

/// Deployment angles (degrees) of the top and side views; the last is φ.
const VIEW_ANGLES: [f64; 4] = [10.0, 45.0, 80.0, 120.0];

fn params(n: Option<u32>) -> DoubleHoopParams {
    DoubleHoopParams {
        sides: n.map_or(12, |n| n as usize),
        ..DoubleHoopParams::default()
    }
}

fn part_of(p: HoopPart) -> Part {
    match p {
        HoopPart::Hoop => Part::Hoop,
        HoopPart::OneSector => Part::OneSector,
        HoopPart::TwoSectors => Part::TwoSectors,
    }
}

/// Degrees with at most 9 decimals, trailing zeros trimmed (120°, not 119.99999999999999°).
fn deg_text(deg: f64) -> String {
    let s = format!("{deg:.9}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

fn engine(e: impl std::fmt::Display) -> CliError {
    CliError::Engine(e.to_string())
}

/// The mobility report of the chosen assembly at `--theta` (degrees, in (0, φ]).
pub fn mobility(args: &HoopMobilityArgs) -> Result<String, CliError> {
    let p = params(args.n);
    let part = part_of(args.part);
    let model = dh::build_part(&p, part).map_err(|e| CliError::usage(e.to_string()))?;
    let deg = args.theta_deg.unwrap_or(DEFAULT_THETA_DEG);
    let phi_deg = p.phi.to_degrees();
    let phi_text = deg_text(phi_deg);
    let q = deg.to_radians();
    // NOTE: φ given in degrees maps to p.phi exactly only up to rounding; accept it as φ.
    let q = if (deg - phi_deg).abs() <= 1e-12 * phi_deg {
        p.phi
    } else {
        q
    };
    if !model.drive_range.contains(q) {
        return Err(CliError::usage(format!(
            "--theta {deg}: the scissors angle θ must be in (0, {phi_text}] degrees (φ = {phi_text}°)"
        )));
    }
    let data = Data::new(&model);
    let report =
        kinematics::mobility(&model, &data, q).map_err(|e| CliError::Engine(e.to_string()))?;
    Ok(render_mobility(&p, part, &report))
}

fn render_mobility(p: &DoubleHoopParams, part: Part, r: &MobilityReport) -> String {
    let what = match part {
        Part::Hoop => format!("the closed double hoop, N = {}", p.sides),
        Part::OneSector => format!(
            "one side of each hoop with the connected scissors at both ends (paper 2, Eq. 19), N = {}",
            p.sides
        ),
        Part::TwoSectors => format!("two sides (paper 2, Eq. 35), N = {}", p.sides),
    };
    let mut s = format!(
        "double-hoop truss (paper 2; SPEC §2 default parameters): {what}\nscissors angle θ = {}° (φ = {}°)\n",
        deg_text(r.q.to_degrees()),
        deg_text(p.phi.to_degrees())
    );
    s.push_str(&r.to_string());
    if r.singular {
        let regular_rank = r.joints - r.regular_dof;
        let _ = writeln!(
            s,
            "configuration:          singular: rank {} here against {} at θ = {:.6}° nearby; the \
             instantaneous mobility {} is not the mechanism's DOF ({}){}",
            r.rank,
            regular_rank,
            r.regular_q.to_degrees(),
            r.dof,
            r.regular_dof,
            if (r.q - p.phi).abs() < 1e-12 {
                "; at θ = φ every 3R chord is straight (fully deployed, locked)"
            } else {
                ""
            }
        );
    } else {
        let _ = writeln!(s, "configuration:          regular");
    }
    s
}

/// One output time of the deployment.
struct Sample {
    t: f64,
    q: f64,
    qd: f64,
    qdd: f64,
    torque: f64,
    kinetic: f64,
    potential: f64,
    /// Per selected component: ω, v_c, α, a_c.
    comp: Vec<[Vector3<f64>; 4]>,
}

fn sample(
    model: &Model,
    fast: &FastPath,
    data: &mut Data,
    ids: &[BodyId],
    t: f64,
) -> Result<Sample, CliError> {
    let (q, qd, qdd) = dh::default_scenario(t);
    fast.update(model, data, q, qd).map_err(engine)?;
    let comp = ids
        .iter()
        .map(|&b| {
            let m = kinematics::body_motion(data, b, qd, qdd);
            [
                m.twist.angular(),
                m.com_velocity,
                m.twist_derivative.angular(),
                m.com_acceleration,
            ]
        })
        .collect();
    Ok(Sample {
        t,
        q,
        qd,
        qdd,
        torque: dynamics::inverse_dynamics(model, data, qd, qdd),
        kinetic: dynamics::kinetic_energy(model, data, qd),
        potential: dynamics::potential_energy(model, data),
        comp,
    })
}

const QUANTITIES: [(&str, &str, &str, &str); 4] = [
    (
        "omega",
        "rad/s",
        "angular velocity",
        "fig18_angular_velocity",
    ),
    (
        "v",
        "m/s",
        "linear velocity of the centre of mass",
        "fig19_linear_velocity",
    ),
    (
        "alpha",
        "rad/s^2",
        "angular acceleration",
        "fig20_angular_acceleration",
    ),
    (
        "a",
        "m/s^2",
        "linear acceleration of the centre of mass",
        "fig21_linear_acceleration",
    ),
];

fn table(samples: &[Sample]) -> Table {
    let mut cols: Vec<(String, &'static str)> = vec![
        ("t".into(), "s"),
        ("theta".into(), "rad"),
        ("theta_dot".into(), "rad/s"),
        ("theta_ddot".into(), "rad/s^2"),
        ("torque".into(), "N*m"),
        ("kinetic_energy".into(), "J"),
        ("potential_energy".into(), "J"),
    ];
    for (_, ours) in SELECTED_COMPONENTS {
        for (q, unit, _, _) in QUANTITIES {
            for axis in ["x", "y", "z"] {
                cols.push((format!("{ours}.{q}_{axis}"), unit));
            }
        }
    }
    let mut t = Table::new(cols);
    for s in samples {
        let mut row = vec![s.t, s.q, s.qd, s.qdd, s.torque, s.kinetic, s.potential];
        for c in &s.comp {
            for v in c {
                row.extend_from_slice(v.as_slice());
            }
        }
        t.push(row);
    }
    t
}

fn charts(sides: usize, samples: &[Sample]) -> Vec<(String, Chart)> {
    let x: Vec<f64> = samples.iter().map(|s| s.t).collect();
    let mut out = Vec::new();
    for (qi, (sym, unit, what, file)) in QUANTITIES.iter().enumerate() {
        let mut curves = Vec::new();
        for (ci, (paper, ours)) in SELECTED_COMPONENTS.iter().enumerate() {
            let letters = paper.rsplit(' ').next().unwrap_or(ours);
            for (k, axis) in ["x", "y", "z"].iter().enumerate() {
                curves.push(Curve {
                    label: format!("{sym} {axis}_{{{letters}}} ({ours})"),
                    color: ci,
                    dash: Dash::of_component(k),
                    y: samples.iter().map(|s| s.comp[ci][qi][k]).collect(),
                });
            }
        }
        out.push((
            format!("hoop_{file}.svg"),
            Chart {
                title: format!(
                    "Double hoop (N = {sides}, default scenario): {what} of paper 2's selected components"
                ),
                x_label: "time t (s)".into(),
                y_label: format!("{what} ({unit})"),
                x: x.clone(),
                curves,
            },
        ));
    }
    out.push((
        "hoop_fig22_torque.svg".into(),
        Chart {
            title: "Double hoop: input driving torque at the connected-scissors hinge CH0".into(),
            x_label: "time t (s)".into(),
            y_label: "drive torque T (N·m)".into(),
            x,
            curves: vec![Curve {
                label: "T".into(),
                color: 0,
                dash: Dash::Solid,
                y: samples.iter().map(|s| s.torque).collect(),
            }],
        },
    ));
    out
}

/// Runs the default scenario, writes the CSV and plots into `args.out`, returns the summary.
pub fn deploy(args: &HoopDeployArgs) -> Result<String, CliError> {
    let out = &args.out;
    std::fs::create_dir_all(out).map_err(|e| CliError::output("create directory", out, e))?;
    let csv_path = out.join("hoop_trajectory.csv");
    // Fail on an unwritable directory before computing anything.
    std::fs::write(&csv_path, "").map_err(|e| CliError::output("write", &csv_path, e))?;

    let p = params(args.n);
    let model = dh::build(&p).map_err(|e| CliError::usage(e.to_string()))?;
    let fast = FastPath::new(&p, Part::Hoop).map_err(engine)?;
    let ids: Vec<BodyId> = SELECTED_COMPONENTS
        .iter()
        .map(|(_, ours)| {
            model
                .body_id(ours)
                .ok_or_else(|| engine(format!("no body {ours}")))
        })
        .collect::<Result<_, _>>()?;
    let mut data = Data::new(&model);
    let steps = (DEFAULT_STOP_TIME / DEPLOY_DT).round() as usize;
    let samples = (0..=steps)
        .map(|k| sample(&model, &fast, &mut data, &ids, DEPLOY_DT * k as f64))
        .collect::<Result<Vec<_>, _>>()?;
    let check = sample(&model, &fast, &mut data, &ids, 30.0)?;
    let compare = compare_paths(&model, &fast)?;

    let table = table(&samples);
    table.write_csv(&csv_path)?;
    let mut written = vec![format!(
        "{} ({} rows, {} columns)",
        csv_path.display(),
        table.nrows(),
        table.ncols()
    )];
    for (file, chart) in charts(p.sides, &samples) {
        let path: PathBuf = out.join(file);
        plot::write_svg(&chart, &path)?;
        written.push(path.display().to_string());
    }
    for (file, view) in [
        ("hoop_top_view.svg", View::Top),
        ("hoop_side_view.svg", View::Side),
    ] {
        let path = out.join(file);
        let svg = render_views(&model, &p, view)
            .map_err(|e| CliError::Engine(format!("plotting '{}' failed: {e}", path.display())))?;
        std::fs::write(&path, svg).map_err(|e| CliError::output("write", &path, e))?;
        written.push(path.display().to_string());
    }
    Ok(summary(&p, &samples, &check, compare, &written))
}

/// Largest differences between the fast and the general path at [`CHECK_TIMES`]: (rates and
/// Jacobians, relative; torque, relative).
fn compare_paths(model: &Model, fast: &FastPath) -> Result<(f64, f64), CliError> {
    let mut f = Data::new(model);
    let mut g = Data::new(model);
    let (mut worst, mut worst_t) = (0.0f64, 0.0f64);
    for t in CHECK_TIMES {
        let (q, qd, qdd) = dh::default_scenario(t);
        fast.update(model, &mut f, q, qd).map_err(engine)?;
        dh::fast::general_update(model, &mut g, q, qd).map_err(engine)?;
        for k in 0..model.njoints() {
            let (a, b) = (f.rate_ratios[k], g.rate_ratios[k]);
            worst = worst.max((a - b).abs() / (1.0 + b.abs()));
        }
        for k in 0..model.nbodies() {
            let d = (f.jacobians[k].as_vector() - g.jacobians[k].as_vector()).amax();
            worst = worst.max(d / (1.0 + g.jacobians[k].as_vector().amax()));
            let d = (f.kappa[k].as_vector() - g.kappa[k].as_vector()).amax();
            worst = worst.max(d / (1.0 + g.kappa[k].as_vector().amax()));
        }
        let (tf, tg) = (
            dynamics::inverse_dynamics(model, &f, qd, qdd),
            dynamics::inverse_dynamics(model, &g, qd, qdd),
        );
        worst_t = worst_t.max((tf - tg).abs() / tg.abs().max(1e-300));
    }
    Ok((worst, worst_t))
}

fn summary(
    p: &DoubleHoopParams,
    samples: &[Sample],
    check: &Sample,
    (paths, paths_t): (f64, f64),
    written: &[String],
) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "double-hoop truss, N = {}, default scenario (SPEC §2): θ from 10° to 118°, cycloidal, in \
         {DEFAULT_STOP_TIME} s; {} output times, dt = {DEPLOY_DT} s; symmetric fast path",
        p.sides,
        samples.len()
    );
    let _ = writeln!(
        s,
        "at t = 30 s: θ = {:.8}°, drive torque T = {:.10} N·m, kinetic energy K = {:.11} J",
        check.q.to_degrees(),
        check.torque,
        check.kinetic
    );
    if p.sides == 12 {
        let ours = [check.q.to_degrees(), check.torque, check.kinetic];
        let worst = SPEC_CHECK
            .iter()
            .zip(ours)
            .map(|((_, spec), x)| ((x - spec) / spec).abs())
            .fold(0.0f64, f64::max);
        let spec: Vec<String> = SPEC_CHECK
            .iter()
            .map(|(name, v)| format!("{name} {v}"))
            .collect();
        let _ = writeln!(
            s,
            "SPEC check values at t = 30 s: {}; largest relative deviation {worst:.1e} (SPEC gives 10 digits)",
            spec.join(", ")
        );
    }
    let _ = writeln!(
        s,
        "fast path vs general screw solve at t = {CHECK_TIMES:?} s: rates/Jacobians/κ differ by \
         at most {paths:.1e} (relative), torque by {paths_t:.1e}"
    );
    let points: Vec<summary::DrivePoint> = samples
        .iter()
        .map(|s| summary::DrivePoint {
            t: s.t,
            torque: s.torque,
            speed: s.qd,
            energy: s.kinetic + s.potential,
        })
        .collect();
    summary::torque_range(&mut s, &points);
    let (worst_power, max_power) = summary::power_balance(&points);
    let _ = writeln!(
        s,
        "power balance: max |T θ̇ − d(K+V)/dt| = {worst_power:.3e} W (central differences on the \
         output grid, O(dt²)); max |T θ̇| = {max_power:.3e} W"
    );
    let node_rot = samples
        .iter()
        .flat_map(|s| [s.comp[0][0].norm(), s.comp[4][0].norm()])
        .fold(0.0f64, f64::max);
    let _ = writeln!(
        s,
        "nodes E (IT1) and D (OT1): largest angular velocity {node_rot:.1e} rad/s (nodes translate only)"
    );
    s.push_str("wrote:\n");
    for w in written {
        let _ = writeln!(s, "  {w}");
    }
    s
}

#[derive(Clone, Copy, PartialEq)]
enum View {
    Top,
    Side,
}

const VIEW_W: u32 = 1100;
const VIEW_H: u32 = 900;
/// Drawn at 4× and displayed at 1× (as in `plot.rs`), so rounding to pixels is invisible.
const VS: u32 = 4;

/// A rod drawn as a segment: its class (0 inner scissors, 1 outer scissors, 2 connected,
/// 3 chord) and its end points (world frame, m).
type Segment = (usize, Vector3<f64>, Vector3<f64>);

/// The segments of every rod (its two farthest-apart joints) and the node centres, world frame,
/// at θ.
fn geometry_at(model: &Model, q: f64) -> Result<(Vec<Segment>, Vec<Vector3<f64>>), String> {
    let mut pl = screwfmu::model::Placement::default();
    kinematics::place(model, q, &mut pl).map_err(|e| e.to_string())?;
    let mut points: Vec<Vec<Vector3<f64>>> = vec![Vec::new(); model.nbodies()];
    for (k, j) in model.joints.iter().enumerate() {
        let p = pl.joints[k].point.coords;
        points[j.parent.index()].push(p);
        points[j.child.index()].push(p);
    }
    let mut rods = Vec::new();
    let mut nodes = Vec::new();
    for (b, body) in model.bodies.iter().enumerate() {
        let name = body.name.as_str();
        if body.inertia_b == nalgebra::Matrix3::zeros() {
            nodes.push(pl.poses[b].translation.vector);
            continue;
        }
        let class = if name.starts_with("CS") {
            2
        } else if name.contains('C') {
            3
        } else if name.starts_with('I') {
            0
        } else {
            1
        };
        let pts = &points[b];
        let mut best = (0.0, Vector3::zeros(), Vector3::zeros());
        for (i, a) in pts.iter().enumerate() {
            for c in &pts[i + 1..] {
                let d = (a - c).norm();
                if d > best.0 {
                    best = (d, *a, *c);
                }
            }
        }
        rods.push((class, best.1, best.2));
    }
    Ok((rods, nodes))
}

fn render_views(model: &Model, p: &DoubleHoopParams, view: View) -> Result<String, String> {
    let frames = VIEW_ANGLES
        .iter()
        .map(|&deg| {
            let q = if deg >= p.phi.to_degrees() {
                p.phi
            } else {
                deg.to_radians()
            };
            Ok((q, geometry_at(model, q)?))
        })
        .collect::<Result<Vec<_>, String>>()?;
    let project = |v: &Vector3<f64>| match view {
        View::Top => (v.x, v.y),
        View::Side => (v.x, v.z),
    };
    // Common, equal-aspect bounds over every frame.
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for (_, (rods, nodes)) in &frames {
        for v in rods
            .iter()
            .flat_map(|r| [r.1, r.2])
            .chain(nodes.iter().copied())
        {
            let (x, y) = project(&v);
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
    }
    let pad = 0.05 * (x1 - x0).max(y1 - y0).max(1e-9);
    let (x0, x1, y0, y1) = (x0 - pad, x1 + pad, y0 - pad, y1 + pad);
    let colors = [
        RGBColor(31, 119, 180),
        RGBColor(214, 39, 40),
        RGBColor(44, 160, 44),
        RGBColor(148, 103, 189),
    ];
    let mut svg = String::new();
    {
        let e = |err: DrawingAreaErrorKind<_>| err.to_string();
        let px = |v: u32| (v * VS) as i32;
        let root =
            SVGBackend::with_string(&mut svg, (VIEW_W * VS, VIEW_H * VS)).into_drawing_area();
        root.fill(&WHITE).map_err(e)?;
        let title = match view {
            View::Top => format!(
                "Double hoop, N = {}: top view (x–y plane of W, origin at node OB0)",
                p.sides
            ),
            View::Side => format!(
                "Double hoop, N = {}: side view (x–z plane of W, origin at node OB0)",
                p.sides
            ),
        };
        let root = root
            .margin(px(8), px(4), px(4), px(4))
            .titled(&title, ("sans-serif", px(22)).into_font().color(&BLACK))
            .map_err(e)?;
        let (area, legend) = root.split_vertically((VIEW_H - 70) * VS);
        let panels = area.split_evenly((2, 2));
        for (panel, (q, (rods, nodes))) in panels.iter().zip(&frames) {
            let (w, h) = panel.dim_in_pixel();
            // Equal aspect: widen the tighter range.
            let (sx, sy) = ((x1 - x0) / w as f64, (y1 - y0) / h as f64);
            let s = sx.max(sy);
            let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
            let (hx, hy) = (0.5 * s * w as f64, 0.5 * s * h as f64);
            let mut ctx = ChartBuilder::on(panel)
                .margin(px(6))
                .caption(
                    format!(
                        "θ = {:.0}°{}",
                        q.to_degrees(),
                        if (*q - p.phi).abs() < 1e-12 {
                            " = φ (fully deployed)"
                        } else {
                            ""
                        }
                    ),
                    ("sans-serif", px(18)),
                )
                .build_cartesian_2d(cx - hx..cx + hx, cy - hy..cy + hy)
                .map_err(e)?;
            for (class, a, b) in rods {
                let style = colors[*class].stroke_width(if *class == 3 { VS } else { 2 * VS });
                ctx.draw_series(std::iter::once(PathElement::new(
                    vec![project(a), project(b)],
                    style,
                )))
                .map_err(e)?;
            }
            ctx.draw_series(
                nodes
                    .iter()
                    .map(|v| Circle::new(project(v), px(3), BLACK.filled())),
            )
            .map_err(e)?;
        }
        let text = TextStyle::from(("sans-serif", px(17)).into_font())
            .pos(Pos::new(HPos::Left, VPos::Center));
        let labels = [
            "inner scissors rods",
            "outer scissors rods",
            "connected scissors rods",
            "3R chord rods",
        ];
        for (k, label) in labels.iter().enumerate() {
            let x = px(30 + 260 * k as u32);
            let y = px(30);
            legend
                .draw(&PathElement::new(
                    vec![(x, y), (x + px(40), y)],
                    colors[k].stroke_width(2 * VS),
                ))
                .map_err(e)?;
            legend
                .draw(&Text::new(label.to_string(), (x + px(50), y), text.clone()))
                .map_err(e)?;
        }
        root.present().map_err(e)?;
    }
    Ok(svg.replacen(
        &format!("<svg width=\"{}\" height=\"{}\"", VIEW_W * VS, VIEW_H * VS),
        &format!("<svg width=\"{VIEW_W}\" height=\"{VIEW_H}\""),
        1,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mob(n: Option<u32>, theta: Option<f64>, part: HoopPart) -> Result<String, CliError> {
        mobility(&HoopMobilityArgs {
            n,
            theta_deg: theta,
            part,
        })
    }

    #[test]
    fn mobility_reports_paper_2_figures() {
        let hoop = mob(None, None, HoopPart::Hoop).unwrap();
        assert!(hoop.contains("rank:                   323"), "{hoop}");
        assert!(hoop.contains("Grübler–Kutzbach:       -330"), "{hoop}");
        let one = mob(Some(12), Some(30.0), HoopPart::OneSector).unwrap();
        assert!(
            one.contains("joints:                 32")
                && one.contains("rank:                   31")
        );
        let two = mob(Some(12), Some(30.0), HoopPart::TwoSectors).unwrap();
        assert!(
            two.contains("joints:                 59")
                && two.contains("rank:                   58")
        );
        let locked = mob(None, Some(120.0), HoopPart::Hoop).unwrap();
        assert!(locked.contains("singular: rank 276"), "{locked}");
    }

    #[test]
    fn mobility_rejects_angles_outside_the_range() {
        for bad in [0.0, -5.0, 120.5, 400.0] {
            let e = mob(None, Some(bad), HoopPart::Hoop).unwrap_err();
            assert_eq!(e.exit_code(), crate::error::EXIT_USAGE);
            assert!(e.to_string().contains("(0, 120] degrees"), "{e}");
        }
    }

    #[test]
    fn deploy_writes_csv_plots_and_views() {
        let dir = std::env::temp_dir().join(format!("screwfmu-hoop-test-{}", std::process::id()));
        let text = deploy(&HoopDeployArgs {
            n: Some(12),
            out: dir.clone(),
        })
        .unwrap();
        assert!(text.contains("largest relative deviation"), "{text}");
        let csv = std::fs::read_to_string(dir.join("hoop_trajectory.csv")).unwrap();
        assert_eq!(csv.lines().count(), 242);
        assert!(csv.starts_with("t [s],theta [rad]"));
        for f in [
            "hoop_fig18_angular_velocity.svg",
            "hoop_fig22_torque.svg",
            "hoop_top_view.svg",
            "hoop_side_view.svg",
        ] {
            let svg = std::fs::read_to_string(dir.join(f)).unwrap();
            assert!(svg.starts_with("<svg") && svg.contains("</svg>"), "{f}");
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
}
