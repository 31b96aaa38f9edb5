//! `screwfmu view sle3|hoop|FILE [--n N] [--csv CSV] [--out X.html]`: the self-contained page
//! with the 3D view of a mechanism moving ([`screwfmu::view`], the view of the FMUs'
//! documentation); FILE is a mechanism file (SPEC §5), placed by loop closure.
//!
//! The motion is the mechanism's default scenario at the output times of `deploy`, or the rows
//! of a CSV that `screwfmu deploy` or an FMU run wrote: its time column (`time` or `t`) and its
//! drive-angle column (the mechanism's symbol `beta`/`theta`, or `angle`, `q`; a ` [unit]` after
//! the name is ignored) place the mechanism at every row.

use crate::error::CliError;
use screwfmu::mechanisms::{double_hoop, sle3};
use screwfmu::model::Model;
use screwfmu::view::{self, Page, Trajectory, escape};
use std::path::{Path, PathBuf};

/// Output interval (s) of `view sle3`'s default scenario: `deploy sle3`'s default.
pub const SLE3_DT: f64 = 0.01;

/// Which mechanism `view` shows.
#[derive(Clone, Debug, PartialEq)]
pub enum Source {
    /// The triple-SLE unit (SPEC §1).
    Sle3,
    /// The double hoop of `n` sides (SPEC §2); `None`: 12.
    Hoop(Option<u32>),
    /// A mechanism file (SPEC §5); it must have DOF 1, as for `deploy FILE`.
    File(PathBuf),
}

/// Arguments of `screwfmu view`.
#[derive(Clone, Debug, PartialEq)]
pub struct ViewArgs {
    /// The mechanism.
    pub source: Source,
    /// A CSV whose drive angles to follow instead of the default scenario.
    pub csv: Option<PathBuf>,
    /// The page to write.
    pub out: PathBuf,
}

/// The model, its default motion `(times, angles)`, a line on what it is and the names of its
/// drive-angle column in a CSV (besides `angle` and `q`).
type Built = (Model, Vec<f64>, Vec<f64>, String, &'static [&'static str]);

fn build(source: &Source) -> Result<Built, CliError> {
    let engine = |e: &dyn std::fmt::Display| CliError::Engine(e.to_string());
    match source {
        Source::Sle3 => {
            let model = sle3::build(&sle3::TripleSleParams::default()).map_err(|e| engine(&e))?;
            let n = crate::args::steps(sle3::DEFAULT_STOP_TIME, SLE3_DT).unwrap_or(200);
            let times: Vec<f64> = (0..=n).map(|k| SLE3_DT * k as f64).collect();
            let angles = times.iter().map(|&t| sle3::default_scenario(t).0).collect();
            let about = "triple scissor-like-element unit (paper 1; SPEC §1 default parameters)";
            Ok((model, times, angles, about.into(), &["beta"]))
        }
        Source::Hoop(n) => {
            let p = double_hoop::DoubleHoopParams {
                sides: n.map_or(double_hoop::DoubleHoopParams::default().sides, |n| {
                    n as usize
                }),
                ..double_hoop::DoubleHoopParams::default()
            };
            let model = double_hoop::build(&p).map_err(|e| engine(&e))?;
            let dt = crate::hoop::DEPLOY_DT;
            let steps = (double_hoop::DEFAULT_STOP_TIME / dt).round() as usize;
            let times: Vec<f64> = (0..=steps).map(|k| dt * k as f64).collect();
            let angles = times
                .iter()
                .map(|&t| double_hoop::default_scenario(t).0)
                .collect();
            let about = format!(
                "double-hoop truss of {} sides (paper 2; SPEC §2 default parameters)",
                p.sides
            );
            Ok((model, times, angles, about, &["theta"]))
        }
        Source::File(path) => {
            let f = crate::file::read(path)?;
            let model = f
                .build_for_motion()
                .map_err(|e| CliError::Input(e.to_string()))?;
            let times = f.output_times(crate::file::INTERVALS);
            let angles = times.iter().map(|&t| f.motion(t).0).collect();
            let a = f.assembly();
            let about = format!(
                "mechanism file '{}' ({} bodies, {} revolute joints, drive joint {}, DOF 1)",
                f.origin(),
                a.bodies.len(),
                a.joints.len(),
                a.joints[a.drive.index()].name
            );
            Ok((model, times, angles, about, &[]))
        }
    }
}

/// Reads the time and drive-angle columns of a CSV.
fn read_csv(path: &Path, names: &[&str]) -> Result<(Vec<f64>, Vec<f64>), CliError> {
    let bad = |msg: String| CliError::usage(format!("--csv '{}': {msg}", path.display()));
    let text = std::fs::read_to_string(path).map_err(|e| bad(format!("cannot read it: {e}")))?;
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty() && !l.starts_with('#'));
    let Some((_, header)) = lines.next() else {
        return Err(bad("no header line".into()));
    };
    let cols: Vec<String> = header
        .split(',')
        .map(|c| {
            let c = c.trim().trim_matches('"');
            c.split(" [").next().unwrap_or(c).trim().to_string()
        })
        .collect();
    let find = |wanted: &[&str]| wanted.iter().find_map(|w| cols.iter().position(|c| c == w));
    let Some(tc) = find(&["time", "t"]) else {
        return Err(bad("no 'time' or 't' column".into()));
    };
    let angle_names: Vec<&str> = names.iter().copied().chain(["angle", "q"]).collect();
    let Some(ac) = find(&angle_names) else {
        return Err(bad(format!(
            "no drive-angle column: expected one of {}",
            angle_names.join(", ")
        )));
    };
    let (mut times, mut angles) = (Vec::new(), Vec::new());
    for (k, line) in lines {
        let cells: Vec<&str> = line.split(',').collect();
        let value = |c: usize, what: &str| -> Result<f64, CliError> {
            let cell = cells.get(c).map_or("", |s| s.trim());
            cell.parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| {
                    bad(format!(
                        "line {}: {what} '{cell}' is not a finite number",
                        k + 1
                    ))
                })
        };
        times.push(value(tc, "time")?);
        angles.push(value(ac, "drive angle")?);
    }
    if times.is_empty() {
        return Err(bad("no data rows".into()));
    }
    Ok((times, angles))
}

/// Writes the page; returns the line for stdout.
pub fn view(a: &ViewArgs) -> Result<String, CliError> {
    let (model, mut times, mut angles, about, names) = build(&a.source)?;
    let motion = match &a.csv {
        Some(csv) => {
            (times, angles) = read_csv(csv, names)?;
            format!("The motion of {}", csv.display())
        }
        None => "The default scenario (the output times of screwfmu deploy)".to_string(),
    };
    let traj = Trajectory::from_angles(&model, &times, &angles).map_err(|e| match a.csv {
        Some(ref csv) => CliError::usage(format!("--csv '{}': {e}", csv.display())),
        None => CliError::Engine(e.to_string()),
    })?;
    let sections = format!(
        "<p>Written by <code>screwfmu view</code> {} from the {}.</p>\n",
        env!("CARGO_PKG_VERSION"),
        escape(&about)
    );
    let page = Page {
        title: &model.name,
        summary: &about,
        motion: &motion,
        sections: &sections,
    };
    let html = view::html(&model, &traj, &page).map_err(|e| CliError::Engine(e.to_string()))?;
    if let Some(dir) = a.out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| CliError::output("create", dir, e))?;
    }
    std::fs::write(&a.out, &html).map_err(|e| CliError::output("write", &a.out, e))?;
    Ok(format!(
        "wrote {}: the 3D view of {} ({} bodies), {} frames from t = {} s to {} s ({} bytes)\n",
        a.out.display(),
        model.name,
        model.nbodies(),
        traj.len(),
        traj.times[0],
        traj.times[traj.len() - 1],
        html.len()
    ))
}
