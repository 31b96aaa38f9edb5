//! The HTML page: a self-contained document (no network at view time) with the 3D view of a
//! mechanism moving along a trajectory, then the caller's sections.
//!
//! The data the script reads is one object `SCREWFMU_VIEW`: the drawing's solids (vertices in
//! the body frame, in units of the position quantum `pq`), the keyframes' times and drive
//! angles, and their poses as one string of integers (per keyframe, per body: position in units
//! of `pq` from `origin`, quaternion `(w, x, y, z)` in units of `rq`), each the difference from
//! the same value at the previous keyframe, so that the numbers stay short.

use super::drawing::{Drawing, Role};
use super::raster::{self, AMBIENT, DIFFUSE, FIELD_OF_VIEW, FILL, LIGHT};
use super::trajectory::{KEYFRAME_TOLERANCE, Trajectory, continuous};
use super::{ViewError, check};
use crate::model::Model;
use nalgebra::{Point3, Vector3};
use std::fmt::Write as _;

/// Position quantum as a fraction of the drawing's extent: a quarter of the keyframe
/// tolerance, so that rounding adds little to the interpolation error.
const POSITION_QUANTUM: f64 = KEYFRAME_TOLERANCE / 4.0;

/// Quaternion quantum: 2⁻¹⁴ turns a unit quaternion component into an integer of at most five
/// digits; the rotation it loses (~1e-4 rad) moves a vertex at the extent by 1e-4 × extent.
const ROTATION_QUANTUM: f64 = 1.0 / 16384.0;

/// Playback lasts the trajectory's duration, but at least this long (s) …
const MIN_PLAYBACK: f64 = 4.0;
/// … and at most this long (s).
const MAX_PLAYBACK: f64 = 12.0;

/// What the page says around the view.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Page<'a> {
    /// The title (plain text).
    pub title: &'a str,
    /// One paragraph under the title (plain text).
    pub summary: &'a str,
    /// What the motion is, under the view (plain text), e.g. "the default scenario".
    pub motion: &'a str,
    /// HTML sections after the view (trusted: inserted as is).
    pub sections: &'a str,
}

/// Escapes text for HTML.
pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// A JSON string literal that is also safe inside a `<script>` element.
fn json_string(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '<' => out.push_str("\\u003c"),
            '>' => out.push_str("\\u003e"),
            '&' => out.push_str("\\u0026"),
            c if (c as u32) < 0x20 || c == '\u{2028}' || c == '\u{2029}' => {
                let _ = write!(out, "\\u{:04x}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

fn vec3(v: &Vector3<f64>) -> String {
    format!("[{:?},{:?},{:?}]", v.x, v.y, v.z)
}

fn list(values: impl IntoIterator<Item = String>) -> String {
    let v: Vec<String> = values.into_iter().collect();
    format!("[{}]", v.join(","))
}

/// The prediction of a value at keyframe `k` from the two before it (linear in time), as the
/// script computes it: the same IEEE operations in the same order, rounded half up.
fn predict(v: &[i64], k: usize, times: &[f64]) -> i64 {
    match k {
        0 => 0,
        1 => v[0],
        _ => {
            let r = (times[k] - times[k - 1]) / (times[k - 1] - times[k - 2]);
            let (a, b) = (v[k - 2] as f64, v[k - 1] as f64);
            (b + (b - a) * r + 0.5).floor() as i64
        }
    }
}

/// What the page stores of the quantized poses `values` (keyframe-major, `nb` bodies of seven
/// channels): each value less its prediction from the two keyframes before ([`predict`]): small
/// integers for a smooth motion.
fn residuals(values: &[[i64; 7]], nb: usize, times: &[f64]) -> Vec<i64> {
    let nk = times.len();
    let mut out = vec![0; nk * nb * 7];
    let mut channel = vec![0i64; nk];
    for b in 0..nb {
        for c in 0..7 {
            for (k, x) in channel.iter_mut().enumerate() {
                *x = values[k * nb + b][c];
            }
            for k in 0..nk {
                out[(k * nb + b) * 7 + c] = channel[k] - predict(&channel, k, times);
            }
        }
    }
    out
}

/// The `SCREWFMU_VIEW` object.
fn data(model: &Model, traj: &Trajectory, drawing: &Drawing, keys: &[usize]) -> String {
    let times: Vec<f64> = keys.iter().map(|&k| traj.times[k]).collect();
    let pq = POSITION_QUANTUM * drawing.extent;
    // Every vertex at every keyframe: the view's target, radius and floor.
    let mut points: Vec<Point3<f64>> = Vec::new();
    for &k in keys {
        for s in &drawing.solids {
            if let Some(pose) = traj.poses[k].get(s.body) {
                points.extend(s.vertices.iter().map(|v| pose * v));
            }
        }
    }
    let camera = raster::fit(&points, drawing.up);
    let floor = points
        .iter()
        .map(|p| p.coords.dot(&drawing.up))
        .fold(f64::INFINITY, f64::min);
    let origin = camera.target.coords;
    let mut values: Vec<[i64; 7]> = Vec::with_capacity(keys.len() * model.nbodies());
    let mut hemisphere: Vec<Option<[f64; 4]>> = vec![None; model.nbodies()];
    for &k in keys {
        for (b, pose) in traj.poses[k].iter().enumerate() {
            let p = (pose.translation.vector - origin) / pq;
            let q = continuous(&pose.rotation, hemisphere[b]);
            hemisphere[b] = Some(q);
            values.push([
                p.x.round() as i64,
                p.y.round() as i64,
                p.z.round() as i64,
                (q[0] / ROTATION_QUANTUM).round() as i64,
                (q[1] / ROTATION_QUANTUM).round() as i64,
                (q[2] / ROTATION_QUANTUM).round() as i64,
                (q[3] / ROTATION_QUANTUM).round() as i64,
            ]);
        }
    }
    let ints = residuals(&values, model.nbodies(), &times);
    let poses: Vec<String> = ints.iter().map(i64::to_string).collect();
    let solids = list(drawing.solids.iter().map(|s| {
        let v = list(
            s.vertices
                .iter()
                .flat_map(|p| [p.x, p.y, p.z].map(|c| ((c / pq).round() as i64).to_string())),
        );
        let f = list(s.faces.iter().map(|f| list(f.iter().map(usize::to_string))));
        format!("[{},{},{v},{f}]", s.body, s.role.index())
    }));
    let palette = list(Role::ALL.iter().map(|r| {
        let [a, b, c] = r.rgb();
        format!("[{a},{b},{c}]")
    }));
    let (e1, _) = raster::horizontal_axes(&drawing.up);
    let t0 = traj.times[0];
    let t1 = traj.times[traj.len() - 1];
    let duration = t1 - t0;
    let rate = if duration > 0.0 {
        duration / duration.clamp(MIN_PLAYBACK, MAX_PLAYBACK)
    } else {
        1.0
    };
    // Enough digits to tell the keyframes' times apart in the readout.
    let step = traj
        .times
        .windows(2)
        .map(|w| w[1] - w[0])
        .fold(f64::INFINITY, f64::min);
    let digits = if step.is_finite() {
        (-step.log10()).ceil().clamp(0.0, 6.0) as usize
    } else {
        0
    };
    let drive = model
        .joints
        .get(model.drive.index())
        .map_or("", |j| j.name.as_str());
    format!(
        "{{\"bodies\":{nb},\"names\":{names},\"t\":{t},\"q\":{q},\"poses\":\"{poses}\",\"origin\":{origin},\
         \"pq\":{pq:?},\"rq\":{rq:?},\"solids\":{solids},\"palette\":{palette},\
         \"driveRole\":{drive_role},\"drive\":{drive},\"symbol\":{symbol},\"up\":{up},\"e1\":{e1},\
         \"target\":{target},\"radius\":{radius:?},\"floor\":{floor:?},\"view\":[{az:?},{el:?}],\
         \"fov\":{fov:?},\"fill\":{fill:?},\"light\":{light},\"ambient\":{AMBIENT:?},\
         \"diffuse\":{DIFFUSE:?},\"rate\":{rate:?},\"digits\":{digits}}}",
        nb = model.nbodies(),
        names = list(model.bodies.iter().map(|b| json_string(&b.name))),
        t = list(times.iter().map(|t| format!("{t:?}"))),
        q = list(keys.iter().map(|&k| format!("{:?}", traj.angles[k]))),
        poses = poses.join(","),
        origin = vec3(&origin),
        rq = ROTATION_QUANTUM,
        drive_role = Role::Drive.index(),
        drive = json_string(drive),
        symbol = json_string(model.drive_range.symbol),
        up = vec3(&drawing.up),
        e1 = vec3(&e1),
        target = vec3(&camera.target.coords),
        radius = camera.radius,
        az = camera.azimuth,
        el = camera.elevation,
        fov = FIELD_OF_VIEW,
        fill = FILL,
        light = list(LIGHT.iter().map(|x| format!("{x:?}"))),
    )
}

/// The style of every page of the project.
pub const STYLE: &str = "body{font-family:sans-serif;max-width:60em;margin:auto;padding:0 1em}\
table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 6px;text-align:left}\
pre{background:#f6f6f6;padding:6px;overflow-x:auto}\
.v3d{position:relative;border:1px solid #ccc;touch-action:none}\
#v3d-canvas{display:block;cursor:grab}\
.v3d-controls{display:flex;gap:.6em;align-items:center;margin:.4em 0}\
#v3d-time{flex:1}#v3d-readout{font-family:monospace;white-space:pre;min-width:18em}\
.v3d-key span{display:inline-block;width:.9em;height:.9em;margin:0 .3em 0 .8em;vertical-align:middle}";

/// The 3D view section: canvas, controls, key and the script with its data.
pub fn view_section(model: &Model, traj: &Trajectory, motion: &str) -> Result<String, ViewError> {
    check(model, traj)?;
    let drawing = traj.drawing(model);
    let keys = traj.keyframes(&drawing);
    let mut h = String::new();
    let key: String = [
        (Role::Bar, "bar"),
        (Role::Hub, "hub"),
        (Role::Base, "fixed body (base)"),
        (Role::Drive, "drive joint"),
    ]
    .iter()
    .map(|(r, name)| {
        let [a, b, c] = r.rgb();
        format!("<span style=\"background:#{a:02x}{b:02x}{c:02x}\"></span>{name}")
    })
    .collect();
    let fixed = model
        .bodies
        .get(model.fixed.index())
        .map_or("", |b| b.name.as_str());
    let drive = model
        .joints
        .get(model.drive.index())
        .map_or("", |j| j.name.as_str());
    let _ = write!(
        h,
        "<h2>3D view</h2>\n<div class=\"v3d\"><canvas id=\"v3d-canvas\" tabindex=\"0\" \
         aria-label=\"3D view of {name}\"></canvas></div>\n<div class=\"v3d-controls\">\
         <button id=\"v3d-play\" type=\"button\">Pause</button>\
         <input id=\"v3d-time\" type=\"range\" aria-label=\"time\">\
         <span id=\"v3d-readout\"></span>\
         <select id=\"v3d-speed\" aria-label=\"speed\"><option value=\"0.25\">×¼</option>\
         <option value=\"0.5\">×½</option><option value=\"1\" selected>×1</option>\
         <option value=\"2\">×2</option><option value=\"4\">×4</option></select>\
         <button id=\"v3d-reset\" type=\"button\">Reset view</button></div>\n\
         <p class=\"v3d-key\">{key}</p>\n<p>{motion}: {n} frames from t = {t0} s to {t1} s, \
         drawn from {keys} keyframes. {bodies} bodies ({bars} bars, {hubs} hubs), {joints} \
         revolute joints; the fixed body <code>{fixed}</code> is the base, the drive joint is \
         <code>{drive}</code>. Drag to rotate, shift-drag (or right-drag) to pan, wheel to zoom; \
         space plays or pauses.</p>\n",
        name = escape(&model.name),
        motion = escape(motion),
        n = traj.len(),
        t0 = traj.times[0],
        t1 = traj.times[traj.len() - 1],
        keys = keys.len(),
        bodies = model.nbodies(),
        bars = drawing.bars,
        hubs = drawing.hubs,
        joints = model.njoints(),
        fixed = escape(fixed),
        drive = escape(drive),
    );
    let _ = write!(
        h,
        "<script>window.SCREWFMU_VIEW = {};</script>\n<script>\n{}</script>\n",
        data(model, traj, &drawing, &keys),
        include_str!("viewer.js")
    );
    Ok(h)
}

/// The whole page: title, summary, the 3D view of `model` along `traj`, the caller's sections.
pub fn html(model: &Model, traj: &Trajectory, page: &Page<'_>) -> Result<String, ViewError> {
    let view = view_section(model, traj, page.motion)?;
    Ok(format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\
         <title>{title}</title><style>{STYLE}</style></head><body>\n<h1>{title}</h1>\n\
         <p>{summary}</p>\n{view}{sections}</body></html>\n",
        title = escape(page.title),
        summary = escape(page.summary),
        sections = page.sections,
    ))
}
