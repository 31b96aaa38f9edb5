//! `screwfmu mobility FILE` and `screwfmu deploy FILE`: a user's mechanism file (SPEC §5).
//!
//! The file is read here (at most `MAX_FILE_BYTES` + 1 bytes, so that a huge file is refused
//! without reading it all) and parsed by the pure [`screwfmu::mechanisms::file`].

use crate::error::CliError;
use crate::plot::{self, Chart, Curve, Dash};
use crate::summary;
use crate::table::Table;
use nalgebra::Vector3;
use screwfmu::dynamics;
use screwfmu::graph::BodyId;
use screwfmu::kinematics::{self, MobilityReport};
use screwfmu::mechanisms::file::{self, MAX_FILE_BYTES, MechanismFile};
use screwfmu::model::{Data, Model};
use std::fmt::Write as _;
use std::io::Read as _;
use std::path::Path;

/// Output intervals of `deploy FILE` over the scenario: 201 output times (200 when the scenario
/// ends at an end stop).
pub const INTERVALS: usize = 200;

/// Bodies whose centre-of-mass speed `deploy FILE` plots: those with the largest peak speeds.
const PLOTTED_BODIES: usize = 8;

/// Reads and parses a mechanism file.
pub fn read(path: &Path) -> Result<MechanismFile, CliError> {
    let cannot = |e: std::io::Error| {
        CliError::Input(format!(
            "cannot read mechanism file '{}': {e}",
            path.display()
        ))
    };
    let f = std::fs::File::open(path).map_err(cannot)?;
    let mut bytes = Vec::new();
    f.take(MAX_FILE_BYTES as u64 + 1)
        .read_to_end(&mut bytes)
        .map_err(cannot)?;
    file::parse_bytes(&bytes, &path.display().to_string()).map_err(input)
}

/// A mechanism file's error as the CLI's.
fn input(e: file::FileError) -> CliError {
    CliError::Input(e.to_string())
}

/// The mobility report of a mechanism file at its `drive.angle` (or `angle`).
pub fn mobility(path: &Path, angle: Option<f64>) -> Result<String, CliError> {
    let f = read(path)?;
    let a = f.assembly();
    let q = angle.unwrap_or(a.drive_angle);
    if !(q > a.min && q < a.max) {
        return Err(CliError::usage(format!(
            "--angle {q}: outside the file's admissible drive angles (drive.min, drive.max) = \
             ({}, {}) rad",
            a.min, a.max
        )));
    }
    let model = f.build().map_err(input)?;
    // NOTE: a failure to place the mechanism at another angle is the computation's (exit 1);
    // at the described angle it cannot happen.
    let report = f
        .mobility_at(&model, q)
        .map_err(|e| CliError::Engine(e.to_string()))?;
    Ok(render_mobility(&f, &report))
}

fn render_mobility(f: &MechanismFile, r: &MobilityReport) -> String {
    let a = f.assembly();
    let mut s = format!(
        "mechanism file '{}': fixed body {}, drive joint {}, drive angles ({}, {}) rad\n",
        f.origin(),
        a.bodies[a.fixed.index()].name,
        a.joints[a.drive.index()].name,
        a.min,
        a.max
    );
    s.push_str(&r.to_string());
    if r.singular {
        let _ = writeln!(
            s,
            "configuration:          singular: rank {} here against {} at {:.9} rad nearby; the \
             instantaneous mobility {} is not the mechanism's DOF ({})",
            r.rank,
            r.joints - r.regular_dof,
            r.regular_q,
            r.dof,
            r.regular_dof
        );
    } else {
        let _ = writeln!(s, "configuration:          regular");
    }
    if r.dof == 1 && !r.singular {
        let _ = writeln!(
            s,
            "motion and packaging:   possible (DOF 1 at the described configuration)"
        );
    } else {
        let _ = writeln!(
            s,
            "motion and packaging:   not possible: they need DOF 1 at a regular described \
             configuration"
        );
    }
    s
}

/// Everything recorded at one output time.
struct Sample {
    t: f64,
    q: f64,
    qd: f64,
    qdd: f64,
    torque: f64,
    kinetic: f64,
    potential: f64,
    closure: f64,
    /// Per body: centre-of-mass position, angular velocity, centre-of-mass velocity, angular
    /// acceleration, centre-of-mass acceleration (world frame).
    bodies: Vec<[Vector3<f64>; 5]>,
}

fn sample(f: &MechanismFile, model: &Model, data: &mut Data, t: f64) -> Result<Sample, CliError> {
    let (q, qd, qdd) = f.motion(t);
    kinematics::update(model, data, q).map_err(|e| {
        CliError::Engine(format!(
            "{}: the default scenario stops at t = {t} s (drive angle {q} rad): {e}",
            f.origin()
        ))
    })?;
    let bodies = (0..model.nbodies())
        .map(|k| {
            let m = kinematics::body_motion(data, BodyId(k as u32), qd, qdd);
            [
                data.placement.poses[k].translation.vector,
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
        closure: data.closure_residual,
        bodies,
    })
}

/// The per-body vector quantities: CSV name stem and unit (as `deploy sle3`'s columns).
const BODY_QUANTITIES: [(&str, &str); 5] = [
    ("pos", "m"),
    ("omega", "rad/s"),
    ("vel", "m/s"),
    ("alpha", "rad/s^2"),
    ("acc", "m/s^2"),
];

fn table(f: &MechanismFile, samples: &[Sample]) -> Table {
    let mut cols: Vec<(String, &'static str)> = vec![
        ("time".into(), "s"),
        ("angle".into(), "rad"),
        ("speed".into(), "rad/s"),
        ("accel".into(), "rad/s^2"),
        ("torque".into(), "N*m"),
        ("kinetic_energy".into(), "J"),
        ("potential_energy".into(), "J"),
    ];
    for b in &f.assembly().bodies {
        for (q, unit) in BODY_QUANTITIES {
            for axis in ["x", "y", "z"] {
                cols.push((format!("{}.{q}_{axis}", b.name), unit));
            }
        }
    }
    let mut table = Table::new(cols);
    for s in samples {
        let mut row = vec![s.t, s.q, s.qd, s.qdd, s.torque, s.kinetic, s.potential];
        for body in &s.bodies {
            for v in body {
                row.extend(v.iter());
            }
        }
        table.push(row);
    }
    table
}

fn charts(f: &MechanismFile, samples: &[Sample]) -> Vec<(String, Chart)> {
    let a = f.assembly();
    let name = &a.name;
    let drive = &a.joints[a.drive.index()].name;
    let x: Vec<f64> = samples.iter().map(|s| s.t).collect();
    let series = |g: fn(&Sample) -> f64| samples.iter().map(g).collect::<Vec<f64>>();
    let curve = |label: &str, color: usize, dash: Dash, y: Vec<f64>| Curve {
        label: label.into(),
        color,
        dash,
        y,
    };
    let chart = |title: String, y_label: &str, curves: Vec<Curve>| Chart {
        title,
        x_label: "time t (s)".into(),
        y_label: y_label.into(),
        x: x.clone(),
        curves,
    };
    let kinetic = series(|s| s.kinetic);
    let potential = series(|s| s.potential);
    let total: Vec<f64> = kinetic.iter().zip(&potential).map(|(k, v)| k + v).collect();
    // The drive's work since t = 0 (trapezoid rule) plus the initial energy: it lies on K + V
    // when the power balance holds.
    let mut work = vec![total.first().copied().unwrap_or(0.0)];
    for w in samples.windows(2) {
        let p = 0.5 * (w[0].torque * w[0].qd + w[1].torque * w[1].qd);
        let last = work.last().copied().unwrap_or(0.0);
        work.push(last + p * (w[1].t - w[0].t));
    }
    // The bodies with the largest peak centre-of-mass speed.
    let mut peaks: Vec<(usize, f64)> = (0..a.bodies.len())
        .map(|k| {
            let peak = samples
                .iter()
                .map(|s| s.bodies[k][2].norm())
                .fold(0.0, f64::max);
            (k, peak)
        })
        .collect();
    peaks.sort_by(|x, y| y.1.total_cmp(&x.1).then(x.0.cmp(&y.0)));
    let speeds: Vec<Curve> = peaks
        .iter()
        .take(PLOTTED_BODIES)
        .enumerate()
        .map(|(color, &(k, _))| {
            curve(
                &format!("|v_{{{}}}|", a.bodies[k].name),
                color,
                Dash::Solid,
                samples.iter().map(|s| s.bodies[k][2].norm()).collect(),
            )
        })
        .collect();
    vec![
        (
            format!("{name}_drive.svg"),
            chart(
                format!("{name}: drive joint {drive}, default scenario"),
                "angle q (rad), rate (rad/s), acceleration (rad/s²)",
                vec![
                    curve("q", 0, Dash::Solid, series(|s| s.q)),
                    curve("dq/dt", 1, Dash::Dashed, series(|s| s.qd)),
                    curve("d²q/dt²", 2, Dash::Dotted, series(|s| s.qdd)),
                ],
            ),
        ),
        (
            format!("{name}_torque.svg"),
            chart(
                format!("{name}: drive torque at joint {drive}"),
                "torque T (N·m)",
                vec![curve(
                    &format!("T_{{{drive}}}"),
                    0,
                    Dash::Solid,
                    series(|s| s.torque),
                )],
            ),
        ),
        (
            format!("{name}_energy.svg"),
            chart(
                format!("{name}: kinetic K, potential V, and the drive's work"),
                "energy (J)",
                vec![
                    curve("K", 0, Dash::Solid, kinetic),
                    curve("V", 1, Dash::Solid, potential),
                    curve("K + V", 2, Dash::Solid, total),
                    curve("(K + V)(0) + ∫T dq", 3, Dash::Dashed, work),
                ],
            ),
        ),
        (
            format!("{name}_body_speeds.svg"),
            chart(
                format!("{name}: centre-of-mass speed of the fastest bodies (world frame)"),
                "speed |v| (m/s)",
                speeds,
            ),
        ),
    ]
}

/// Runs the file's default scenario, writes the CSV and the plots into `out`, returns the
/// summary.
pub fn deploy(path: &Path, out: &Path) -> Result<String, CliError> {
    let f = read(path)?;
    let model = f.build_for_motion().map_err(input)?;
    let name = &f.assembly().name;
    std::fs::create_dir_all(out).map_err(|e| CliError::output("create directory", out, e))?;
    let csv_path = out.join(format!("{name}_trajectory.csv"));
    // Fail on an unwritable directory before computing anything.
    std::fs::write(&csv_path, "").map_err(|e| CliError::output("write", &csv_path, e))?;
    let mut data = Data::new(&model);
    let computed: Result<Vec<Sample>, CliError> = f
        .output_times(INTERVALS)
        .into_iter()
        .map(|t| sample(&f, &model, &mut data, t))
        .collect();
    let samples = match computed {
        Ok(s) => s,
        Err(e) => {
            // NOTE: leave no empty CSV behind that looks like a result.
            let _ = std::fs::remove_file(&csv_path);
            return Err(e);
        }
    };
    let table = table(&f, &samples);
    table.write_csv(&csv_path)?;
    let mut written = vec![format!(
        "{} ({} rows, {} columns)",
        csv_path.display(),
        table.nrows(),
        table.ncols()
    )];
    for (file, chart) in charts(&f, &samples) {
        let path = out.join(file);
        plot::write_svg(&chart, &path)?;
        written.push(path.display().to_string());
    }
    Ok(deploy_summary(&f, &model, &samples, &written))
}

fn deploy_summary(
    f: &MechanismFile,
    model: &Model,
    samples: &[Sample],
    written: &[String],
) -> String {
    let a = f.assembly();
    let sc = f.scenario();
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{} (mechanism file '{}'): {} bodies, {} joints, DOF 1; default scenario: cycloidal, rest to \
         rest, from {} to {} rad in {} s; {} output times, dt = {} s",
        a.name,
        f.origin(),
        model.nbodies(),
        model.njoints(),
        a.drive_angle,
        sc.to,
        sc.duration,
        samples.len(),
        sc.duration / INTERVALS as f64
    );
    if f.ends_at_stop() {
        let _ = writeln!(
            s,
            "the scenario ends at an end stop of the range ({}, {}) rad, reached only at t = {} s \
             and not admissible: the last output time is one interval before it",
            a.min, a.max, sc.duration
        );
    }
    if let Some(mid) = samples.get(samples.len() / 2) {
        let _ = writeln!(
            s,
            "at t = {} s: q = {:.10} rad, drive torque T = {:.10} N·m, kinetic energy K = {:.10} J, \
             potential energy V = {:.10} J",
            mid.t, mid.q, mid.torque, mid.kinetic, mid.potential
        );
    }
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
    if samples.len() >= 3 {
        let (worst, max_power) = summary::power_balance(&points);
        let _ = writeln!(
            s,
            "power balance: max |T dq/dt − d(K+V)/dt| = {worst:.3e} W (central differences on the \
             output grid, O(dt²)); max |T dq/dt| = {max_power:.3e} W"
        );
    }
    let closure = samples.iter().map(|s| s.closure).fold(0.0f64, f64::max);
    let _ = writeln!(
        s,
        "loop closure: largest residual of the velocity equations {closure:.1e} (per unit drive rate)"
    );
    s.push_str("wrote:\n");
    for w in written {
        let _ = writeln!(s, "  {w}");
    }
    s
}
