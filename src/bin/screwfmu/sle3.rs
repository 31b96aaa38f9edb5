//! `screwfmu mobility sle3` and `screwfmu deploy sle3`: the triple-SLE unit of paper 1 with
//! SPEC §1's default parameters.

use crate::error::CliError;
use crate::plot::{self, Chart, Curve, Dash};
use crate::summary;
use crate::table::Table;
use nalgebra::Vector3;
use screwfmu::graph::BodyId;
use screwfmu::kinematics::{self, MobilityReport};
use screwfmu::mechanisms::sle3::{self, BODY_NAMES, DEFAULT_STOP_TIME, JOINT_NAMES};
use screwfmu::model::{Data, Model};
use screwfmu::{dynamics, screw::Twist};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// A smallest kept singular value (relative to the largest) below this marks a configuration
/// close to a singular one: the rates are then amplified by more than 1e6 over the drive rate's
/// rounding, which an engineer should be told even though the rank is full.
pub const NEAR_SINGULAR: f64 = 1e-6;

/// SPEC §1's check values at t = 1 s (computed there by two independent implementations),
/// printed beside ours so that a reader sees the agreement.
const SPEC_CHECK: [(&str, f64); 3] = [
    ("β (rad)", 0.5596976941),
    ("T (N·m)", -22.90293045),
    ("K (J)", 8.225255781),
];

fn model() -> Result<Model, CliError> {
    sle3::build(&sle3::TripleSleParams::default())
        .map_err(|e| CliError::Engine(format!("cannot build the triple-SLE model: {e}")))
}

/// The mobility report at drive angle `beta` (rad, in (0, π/2]) as text.
pub fn mobility(beta: f64) -> Result<String, CliError> {
    let model = model()?;
    let data = Data::new(&model);
    let report =
        kinematics::mobility(&model, &data, beta).map_err(|e| CliError::Engine(e.to_string()))?;
    Ok(render_mobility(&report))
}

fn render_mobility(r: &MobilityReport) -> String {
    let mut s = String::from("triple-SLE unit (paper 1; SPEC §1 default parameters)\n");
    s.push_str(&r.to_string());
    if r.singular {
        let regular_rank = r.joints - r.regular_dof;
        let _ = writeln!(
            s,
            "configuration:          singular: rank {} here against {} at β = {:.9} rad nearby; \
             the instantaneous mobility {} is not the mechanism's DOF ({})",
            r.rank, regular_rank, r.regular_q, r.dof, r.regular_dof
        );
    } else {
        let _ = writeln!(s, "configuration:          regular");
        if r.sigma_gap.0 < NEAR_SINGULAR {
            let _ = writeln!(
                s,
                "note: the smallest non-zero singular value is {:.3e} of the largest: this \
                 configuration is close to a singular one and its rates are ill-conditioned",
                r.sigma_gap.0
            );
        }
    }
    s
}

/// Everything recorded at one output time.
struct Sample {
    t: f64,
    beta: f64,
    rates: Vec<f64>,
    accels: Vec<f64>,
    /// Unit axis of every joint, world frame.
    axes: Vec<Vector3<f64>>,
    /// Per body: centre of mass position, angular velocity, velocity of the centre of mass,
    /// angular acceleration, acceleration of the centre of mass (world frame).
    bodies: Vec<[Vector3<f64>; 5]>,
    kinetic: f64,
    potential: f64,
    torque: f64,
    closure: f64,
}

fn sample(model: &Model, data: &mut Data, t: f64) -> Result<Sample, CliError> {
    let (q, qd, qdd) = sle3::default_scenario(t);
    kinematics::update(model, data, q)
        .map_err(|e| CliError::Engine(format!("at t = {t} s: {e}")))?;
    let bodies = (0..model.nbodies())
        .map(|k| {
            let b = BodyId(k as u32);
            let twist: Twist = kinematics::body_twist(data, b, qd);
            let accel = kinematics::body_twist_derivative(data, b, qd, qdd);
            [
                data.placement.poses[k].translation.vector,
                twist.angular(),
                kinematics::com_velocity(data, b, qd),
                accel.angular(),
                kinematics::com_acceleration(data, b, qd, qdd),
            ]
        })
        .collect();
    Ok(Sample {
        t,
        beta: q,
        rates: data.rate_ratios.iter().map(|u| u * qd).collect(),
        accels: data
            .rate_ratios
            .iter()
            .zip(&data.accel_bias)
            .map(|(u, w)| u * qdd + w * qd * qd)
            .collect(),
        axes: data
            .placement
            .joints
            .iter()
            .map(|j| j.axis.into_inner())
            .collect(),
        bodies,
        kinetic: dynamics::kinetic_energy(model, data, qd),
        potential: dynamics::potential_energy(model, data),
        torque: dynamics::inverse_dynamics(model, data, qd, qdd),
        closure: data.closure_residual,
    })
}

/// The five per-body vector quantities: CSV name stem and unit.
const BODY_QUANTITIES: [(&str, &str); 5] = [
    ("pos", "m"),
    ("omega", "rad/s"),
    ("vel", "m/s"),
    ("alpha", "rad/s^2"),
    ("acc", "m/s^2"),
];

const AXES: [&str; 3] = ["x", "y", "z"];

/// The CSV table of the samples.
fn table(samples: &[Sample]) -> Table {
    let mut cols: Vec<(String, &'static str)> = vec![("time".into(), "s"), ("beta".into(), "rad")];
    cols.extend(JOINT_NAMES.iter().map(|j| (format!("rate_{j}"), "rad/s")));
    cols.extend(
        JOINT_NAMES
            .iter()
            .map(|j| (format!("accel_{j}"), "rad/s^2")),
    );
    for b in BODY_NAMES {
        for (q, unit) in BODY_QUANTITIES {
            for a in AXES {
                cols.push((format!("{b}.{q}_{a}"), unit));
            }
        }
    }
    cols.push(("kinetic_energy".into(), "J"));
    cols.push(("potential_energy".into(), "J"));
    cols.push(("torque".into(), "N*m"));
    let mut table = Table::new(cols);
    for s in samples {
        let mut row = vec![s.t, s.beta];
        row.extend(&s.rates);
        row.extend(&s.accels);
        for body in &s.bodies {
            for v in body {
                row.extend(v.iter());
            }
        }
        row.extend([s.kinetic, s.potential, s.torque]);
        table.push(row);
    }
    table
}

/// The joints whose angular velocity and acceleration paper 1 discusses: the drive A (link on
/// hub) and the three SLE hinges B, P, W (link on link, twice the rate).
const PLOT_JOINTS: [&str; 4] = ["A", "B", "P", "W"];

/// The moving hubs, whose centres' velocities and accelerations are plotted.
const PLOT_HUBS: [usize; 5] = [1, 2, 3, 4, 5];

fn joint_vector_chart(
    samples: &[Sample],
    title: &str,
    y_label: &str,
    value: impl Fn(&Sample, usize) -> Vector3<f64>,
) -> Chart {
    let mut curves = Vec::new();
    for (color, name) in PLOT_JOINTS.iter().enumerate() {
        let Some(j) = JOINT_NAMES.iter().position(|n| n == name) else {
            continue;
        };
        for (k, a) in AXES.iter().enumerate() {
            curves.push(Curve {
                label: format!("{a}_{{{name}}}"),
                color,
                dash: Dash::of_component(k),
                y: samples.iter().map(|s| value(s, j)[k]).collect(),
            });
        }
    }
    Chart {
        title: title.into(),
        x_label: "time t (s)".into(),
        y_label: y_label.into(),
        x: samples.iter().map(|s| s.t).collect(),
        curves,
    }
}

fn hub_vector_chart(samples: &[Sample], title: &str, y_label: &str, quantity: usize) -> Chart {
    let mut curves = Vec::new();
    for (color, &hub) in PLOT_HUBS.iter().enumerate() {
        for (k, a) in AXES.iter().enumerate() {
            curves.push(Curve {
                label: format!("{a}_{{{hub}}}"),
                color,
                dash: Dash::of_component(k),
                y: samples.iter().map(|s| s.bodies[hub][quantity][k]).collect(),
            });
        }
    }
    Chart {
        title: title.into(),
        x_label: "time t (s)".into(),
        y_label: y_label.into(),
        x: samples.iter().map(|s| s.t).collect(),
        curves,
    }
}

/// The charts and their file names: paper 1's Figs. 6–10 and an energy chart.
fn charts(samples: &[Sample]) -> Vec<(&'static str, Chart)> {
    let x: Vec<f64> = samples.iter().map(|s| s.t).collect();
    let torque: Vec<f64> = samples.iter().map(|s| s.torque).collect();
    let kinetic: Vec<f64> = samples.iter().map(|s| s.kinetic).collect();
    let potential: Vec<f64> = samples.iter().map(|s| s.potential).collect();
    let total: Vec<f64> = kinetic.iter().zip(&potential).map(|(k, v)| k + v).collect();
    // The drive's work since t = 0 (trapezoid rule) plus the initial energy: it must lie on
    // K + V (the power balance), which the chart lets one see.
    let mut work = vec![total.first().copied().unwrap_or(0.0)];
    for w in samples.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        let p = 0.5 * (a.torque * a.rates[0] + b.torque * b.rates[0]);
        let last = work.last().copied().unwrap_or(0.0);
        work.push(last + p * (b.t - a.t));
    }
    vec![
        (
            "sle3_angular_velocity.svg",
            joint_vector_chart(
                samples,
                "Angular velocity of joints A, B, P, W (world frame)",
                "angular velocity ω (rad/s)",
                |s, j| s.axes[j] * s.rates[j],
            ),
        ),
        (
            "sle3_linear_velocity.svg",
            hub_vector_chart(
                samples,
                "Linear velocity of hub centres 1-5 (world frame)",
                "linear velocity v (m/s)",
                2,
            ),
        ),
        (
            "sle3_angular_acceleration.svg",
            joint_vector_chart(
                samples,
                "Angular acceleration of joints A, B, P, W (world frame)",
                "angular acceleration α (rad/s²)",
                |s, j| s.axes[j] * s.accels[j],
            ),
        ),
        (
            "sle3_linear_acceleration.svg",
            hub_vector_chart(
                samples,
                "Linear acceleration of hub centres 1-5 (world frame)",
                "linear acceleration a (m/s²)",
                4,
            ),
        ),
        (
            "sle3_input_torque.svg",
            Chart {
                title: "Input torque at the drive joint A".into(),
                x_label: "time t (s)".into(),
                y_label: "torque T (N·m)".into(),
                x: x.clone(),
                curves: vec![Curve {
                    label: "T_{A}".into(),
                    color: 0,
                    dash: Dash::Solid,
                    y: torque,
                }],
            },
        ),
        (
            "sle3_energy.svg",
            Chart {
                title: "Energy: kinetic K, potential V, and the drive's work".into(),
                x_label: "time t (s)".into(),
                y_label: "energy (J)".into(),
                x,
                curves: vec![
                    Curve {
                        label: "K".into(),
                        color: 0,
                        dash: Dash::Solid,
                        y: kinetic,
                    },
                    Curve {
                        label: "V".into(),
                        color: 1,
                        dash: Dash::Solid,
                        y: potential,
                    },
                    Curve {
                        label: "K + V".into(),
                        color: 2,
                        dash: Dash::Solid,
                        y: total,
                    },
                    Curve {
                        label: "(K + V)(0) + ∫T ω_{A} dt".into(),
                        color: 3,
                        dash: Dash::Dashed,
                        y: work,
                    },
                ],
            },
        ),
    ]
}

/// Runs the default scenario at output interval `dt` (s), writes the CSV and the plots into
/// `out`, and returns the summary.
pub fn deploy(out: &Path, dt: f64) -> Result<String, CliError> {
    std::fs::create_dir_all(out).map_err(|e| CliError::output("create directory", out, e))?;
    let csv_path = out.join("sle3_trajectory.csv");
    // Fail on an unwritable directory before computing anything.
    std::fs::write(&csv_path, "").map_err(|e| CliError::output("write", &csv_path, e))?;

    let computed = compute(dt);
    if computed.is_err() {
        // NOTE: leave no empty CSV behind that looks like a result.
        let _ = std::fs::remove_file(&csv_path);
    }
    let (samples, check) = computed?;

    let table = table(&samples);
    table.write_csv(&csv_path)?;
    let mut written = vec![format!(
        "{} ({} rows, {} columns)",
        csv_path.display(),
        table.nrows(),
        table.ncols()
    )];
    for (file, chart) in charts(&samples) {
        let path: PathBuf = out.join(file);
        plot::write_svg(&chart, &path)?;
        written.push(path.display().to_string());
    }
    Ok(summary(&samples, &check, dt, &written))
}

/// The samples of the default scenario at output interval `dt`, and the sample at t = 1 s.
fn compute(dt: f64) -> Result<(Vec<Sample>, Sample), CliError> {
    let model = model()?;
    let mut data = Data::new(&model);
    let n = crate::args::steps(DEFAULT_STOP_TIME, dt).ok_or_else(|| {
        CliError::usage(format!(
            "--dt {dt}: the scenario's {DEFAULT_STOP_TIME} s is not a whole number of intervals"
        ))
    })?;
    let samples = (0..=n)
        .map(|k| sample(&model, &mut data, DEFAULT_STOP_TIME * k as f64 / n as f64))
        .collect::<Result<Vec<_>, _>>()?;
    let check = sample(&model, &mut data, 1.0)?;
    Ok((samples, check))
}

fn summary(samples: &[Sample], check: &Sample, dt: f64, written: &[String]) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "triple-SLE unit, default scenario (SPEC §1): ω_A = sin t, β(0) = 0.1 rad, t in [0, {DEFAULT_STOP_TIME}] s, \
         {} output times, dt = {dt} s",
        samples.len()
    );
    let ours = [check.beta, check.torque, check.kinetic];
    let _ = writeln!(
        s,
        "at t = 1 s: β = {:.10} rad, drive torque T = {:.10} N·m, kinetic energy K = {:.10} J, \
         potential energy V = {:.10} J",
        check.beta, check.torque, check.kinetic, check.potential
    );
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
        "SPEC check values at t = 1 s: {}; largest relative deviation {worst:.1e} (SPEC gives 10 digits)",
        spec.join(", ")
    );
    let points: Vec<summary::DrivePoint> = samples
        .iter()
        .map(|s| summary::DrivePoint {
            t: s.t,
            torque: s.torque,
            speed: s.rates[0],
            energy: s.kinetic + s.potential,
        })
        .collect();
    summary::torque_range(&mut s, &points);
    let (worst_power, max_power) = summary::power_balance(&points);
    if samples.len() >= 3 {
        let _ = writeln!(
            s,
            "power balance: max |T ω_A − d(K+V)/dt| = {worst_power:.3e} W (central differences on the \
             output grid, O(dt²)); max |T ω_A| = {max_power:.3} W"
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
