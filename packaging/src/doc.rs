//! `documentation/index.html` of an FMU: the 3D view of the mechanism moving through its
//! default scenario (`screwfmu::view`), ports, parameters, platforms, the mechanism sketch and a
//! plot of the default run (inline SVG computed by the engine); and its `model.png` icon.

use plotters::prelude::*;
use screwfmu::fmi2::description;
use screwfmu::fmi2::unit::MECHANISM_FILE;
use screwfmu::kinematics;
use screwfmu::mechanisms::catalogue::Source;
use screwfmu::model::{Data, Model};
use screwfmu::sim::{BODY_QUANTITIES, Simulation, slot};
use screwfmu::variables::{Causality, VarType, VariableTable};
use screwfmu::view::{self, Page, Trajectory, escape as esc};
use std::fmt::Write as _;

/// Side (pixels) of `model.png`: FMI 2.0 asks for a square icon; 128 px stays sharp at the
/// sizes importers show it and weighs a few kilobytes.
pub const ICON_SIZE: usize = 128;

fn opt(x: Option<f64>) -> String {
    x.map(|v| format!("{v}")).unwrap_or_default()
}

/// The default run sampled at the default experiment's step: (t, angle, torque, K, V).
fn default_run(table: &VariableTable) -> Result<Vec<[f64; 5]>, String> {
    let m = &table.mechanism;
    let (q0, _, _) = (m.scenario)(m.start_time);
    let mut sim = Simulation::new(m, &m.default_values(), q0).map_err(|e| e.to_string())?;
    let mut out = vec![0.0; sim.layout().len()];
    let n = ((m.stop_time - m.start_time) / m.step_size).round() as usize;
    let mut rows = Vec::with_capacity(n + 1);
    for k in 0..=n {
        let t = m.start_time + k as f64 * m.step_size;
        let (q, qd, qdd) = (m.scenario)(t);
        sim.evaluate(q, qd, qdd, &mut out)
            .map_err(|e| e.to_string())?;
        rows.push([
            t,
            out[slot::ANGLE],
            out[slot::TORQUE],
            out[slot::KINETIC],
            out[slot::POTENTIAL],
        ]);
    }
    Ok(rows)
}

fn range(rows: &[[f64; 5]], cols: &[usize]) -> (f64, f64) {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for r in rows {
        for &c in cols {
            lo = lo.min(r[c]);
            hi = hi.max(r[c]);
        }
    }
    let pad = 0.05 * (hi - lo).max(1e-9);
    (lo - pad, hi + pad)
}

/// A plot panel: title, unit, series (column, label, colour).
type Panel<'a> = (&'a str, &'a str, Vec<(usize, &'a str, RGBColor)>);

fn plot_svg(rows: &[[f64; 5]], symbol: &str) -> Result<String, String> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (800, 720)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let panels = root.split_evenly((3, 1));
        let t0 = rows.first().map_or(0.0, |r| r[0]);
        let t1 = rows.last().map_or(1.0, |r| r[0]);
        let specs: [Panel<'_>; 3] = [
            ("drive angle", "rad", vec![(1, symbol, BLUE)]),
            ("drive torque", "N·m", vec![(2, "torque", RED)]),
            (
                "energy",
                "J",
                vec![(3, "kinetic", GREEN), (4, "potential", MAGENTA)],
            ),
        ];
        for (area, (title, unit, series)) in panels.iter().zip(specs) {
            let cols: Vec<usize> = series.iter().map(|s| s.0).collect();
            let (lo, hi) = range(rows, &cols);
            let mut chart = ChartBuilder::on(area)
                .caption(format!("{title} ({unit})"), ("sans-serif", 18))
                .margin(8)
                .margin_right(28)
                .x_label_area_size(30)
                .y_label_area_size(60)
                .build_cartesian_2d(t0..t1, lo..hi)
                .map_err(|e| e.to_string())?;
            chart
                .configure_mesh()
                .x_desc("time (s)")
                .draw()
                .map_err(|e| e.to_string())?;
            for (c, label, color) in series {
                chart
                    .draw_series(LineSeries::new(rows.iter().map(|r| (r[0], r[c])), &color))
                    .map_err(|e| e.to_string())?
                    .label(label)
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color));
            }
            chart
                .configure_series_labels()
                .border_style(BLACK)
                .background_style(WHITE)
                .draw()
                .map_err(|e| e.to_string())?;
        }
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(svg)
}

/// The default scenario's motion at the default experiment's output points.
fn default_motion(table: &VariableTable) -> Result<(Model, Trajectory), String> {
    let m = &table.mechanism;
    let model = m.build(&m.default_values()).map_err(|e| e.to_string())?;
    let n = ((m.stop_time - m.start_time) / m.step_size).round() as usize;
    let times: Vec<f64> = (0..=n)
        .map(|k| m.start_time + k as f64 * m.step_size)
        .collect();
    let angles: Vec<f64> = times.iter().map(|&t| (m.scenario)(t).0).collect();
    let traj = Trajectory::from_angles(&model, &times, &angles).map_err(|e| e.to_string())?;
    Ok((model, traj))
}

/// The platforms of the binaries among an FMU's entries (`binaries/<platform>/…`), sorted.
pub fn platforms<'a>(entries: impl IntoIterator<Item = &'a str>) -> Vec<String> {
    let mut p: Vec<String> = entries
        .into_iter()
        .filter_map(|e| e.strip_prefix("binaries/"))
        .filter_map(|e| e.split('/').next())
        .map(String::from)
        .collect();
    p.sort();
    p.dedup();
    p
}

fn platforms_html(platforms: &[String]) -> String {
    format!(
        "<p>Platforms (binaries in this FMU): {}.</p>",
        platforms
            .iter()
            .map(|p| format!("<code>{}</code>", esc(p)))
            .collect::<Vec<_>>()
            .join(", ")
    )
}

/// A mechanism file's bodies (mass, the joints that touch them) and joints (the two bodies,
/// the drive).
fn bodies_and_joints_html(model: &Model) -> String {
    let mut h = String::new();
    let name = |b: screwfmu::graph::BodyId| esc(&model.bodies[b.index()].name);
    let _ = writeln!(
        h,
        "<h3>Bodies ({})</h3><table><tr><th>body</th><th>mass (kg)</th>\
         <th>joints</th></tr>",
        model.nbodies()
    );
    for (k, b) in model.bodies.iter().enumerate() {
        let joints: Vec<String> = model
            .joints
            .iter()
            .filter(|j| j.parent.index() == k || j.child.index() == k)
            .map(|j| format!("<code>{}</code>", esc(&j.name)))
            .collect();
        let fixed = if k == model.fixed.index() {
            " (fixed: the base)"
        } else {
            ""
        };
        let _ = writeln!(
            h,
            "<tr><td><code>{}</code>{fixed}</td><td>{}</td><td>{}</td></tr>",
            esc(&b.name),
            b.mass,
            joints.join(", ")
        );
    }
    let _ = writeln!(h, "</table>");
    let _ = writeln!(
        h,
        "<h3>Revolute joints ({})</h3><table><tr><th>joint</th><th>first body</th>\
         <th>second body (turns relative to the first)</th></tr>",
        model.njoints()
    );
    for (k, j) in model.joints.iter().enumerate() {
        let drive = if k == model.drive.index() {
            " (drive)"
        } else {
            ""
        };
        let _ = writeln!(
            h,
            "<tr><td><code>{}</code>{drive}</td><td><code>{}</code></td><td><code>{}</code></td></tr>",
            esc(&j.name),
            name(j.parent),
            name(j.child)
        );
    }
    let _ = writeln!(h, "</table>");
    h
}

/// The mobility at drive angle `q` by the rank of the screw constraint matrix (SPEC §1's
/// method), in words and as `screwfmu mobility` prints it.
fn mobility_html(model: &Model, q: f64) -> Result<String, String> {
    let data = Data::new(model);
    let r =
        kinematics::mobility(model, &data, q).map_err(|e| format!("mobility at q = {q}: {e}"))?;
    let mut h = String::new();
    let _ = writeln!(
        h,
        "<h2>Mobility</h2><p>At the default scenario's start (drive angle {q} rad): {} bodies, \
         {} revolute joints, {} independent loop{}; the screw constraint matrix of the loops \
         ({} rows × {} joints) has rank {}, so the DOF is {} − {} = <b>{}</b> with {} redundant \
         constraints (the Grübler–Kutzbach count, blind to the special geometry, is {}). This \
         is the <code>dof</code> output.</p><pre>{}</pre>",
        r.bodies,
        r.joints,
        r.loops,
        if r.loops == 1 { "" } else { "s" },
        r.rows,
        r.joints,
        r.rank,
        r.joints,
        r.rank,
        r.dof,
        r.redundant,
        r.gruebler_kutzbach,
        esc(&r.to_string())
    );
    Ok(h)
}

/// The page: the 3D view of the default scenario, then the description of the model.
pub fn index_html(table: &VariableTable, platforms: &[String]) -> Result<String, String> {
    let m = &table.mechanism;
    let rows = default_run(table)?;
    let svg = plot_svg(&rows, &m.drive_symbol)?;
    let (model, traj) = default_motion(table)?;
    let mut h = String::new();
    let _ = writeln!(
        h,
        "<p>FMI 2.0 co-simulation FMU generated by {} — GUID <code>{}</code>.</p>",
        esc(description::GENERATION_TOOL),
        esc(&description::guid(table))
    );
    let _ = writeln!(h, "{}", platforms_html(platforms));
    let _ = writeln!(h, "<h2>Mechanism</h2>");
    match &m.source {
        Source::File { digest } => {
            let _ = writeln!(
                h,
                "<p>From a mechanism file (SPEC §5), shipped verbatim as \
                 <code>resources/{}</code> (content digest <code>{}</code>, covered by the GUID), \
                 which the binary reads at <code>fmi2Instantiate</code>; every configuration is \
                 placed by loop closure from the one the file describes.</p>",
                esc(MECHANISM_FILE),
                esc(digest)
            );
            h.push_str(&bodies_and_joints_html(&model));
        }
        Source::BuiltIn(_) => {
            let _ = writeln!(h, "<pre>{}</pre>", esc(&m.sketch));
        }
    }
    h.push_str(&mobility_html(&model, (m.scenario)(m.start_time).0)?);
    let _ = writeln!(
        h,
        "<h2>How it steps</h2><p>Motion-driven (<code>driveMode = 0</code>, the default): set \
         <code>angle_in</code>, <code>speed_in</code>, <code>accel_in</code> at the start of a \
         step (time t<sub>c</sub>); <code>fmi2DoStep(t<sub>c</sub>, h)</code> carries that motion \
         to t<sub>c</sub> + h as its Taylor polynomial q = angle_in + speed_in·h + \
         accel_in·h²/2 + j·h³/6 + s·h⁴/24 and evaluates every output there. The jerk j and snap \
         s are the derivatives of <code>accel_in</code> given by \
         <code>fmi2SetRealInputDerivatives</code> (exact for inputs of degree ≤ 4), else j is \
         estimated from the previous step's inputs (s = 0; none at the first step, after \
         <code>fmi2Reset</code> or a jump of the inputs), so the output angle matches a smooth \
         command to O(h⁴), <code>accel</code> and <code>torque</code> to O(h²). Inputs set \
         after a step are direct feedthrough: the outputs read next are evaluated at them (a \
         host that sets the exact inputs at t reads the exact outputs at t); the step means \
         <code>base.mean*</code> describe the step just completed. Drive angle {}: admissible \
         {}. Positive torque does positive work when the angle grows.</p>",
        m.drive_symbol, m.drive_range_doc
    );
    let _ = writeln!(
        h,
        "<p>Torque-driven (<code>driveMode = 1</code>): the motion starts at \
         <code>angle_start</code>, <code>speed_start</code> and is integrated inside \
         <code>fmi2DoStep</code> (Dormand–Prince 5(4) with dense output; relative and absolute \
         tolerance = the <code>fmi2SetupExperiment</code> tolerance when defined, clamped to \
         [1e-14, 1e-3], else 1e-10) under <code>torque_in</code>, held over the step, plus the \
         drive model: <code>damping</code>, <code>coulomb</code> friction and a torsion spring \
         (<code>spring_preload</code> at <code>spring_reference</code>, \
         <code>spring_stiffness</code>). Internal steps do not depend on the communication \
         points while <code>torque_in</code> is unchanged. End stops: <code>angle_min</code> \
         (rebound with <code>restitution</code>) and full deployment ({}), where the mechanism \
         latches (<code>stopMode = 0</code>: <code>deployed</code> turns true) or rebounds \
         (<code>stopMode = 1</code>); events are located inside the step, <code>latchImpulse</code>, \
         <code>latchEnergy</code> and <code>events</code> report them. The <code>torque</code> \
         output is the applied torque (torque_in plus the drive model's). FMU states carry the \
         integrator state: restoring one continues bit-identically.</p>",
        match &m.stops.deployed {
            screwfmu::sim::DeployedStop::Parameter { name } => format!(
                "{name}, a singular position reached without NaN by integrating σ = √({name} − q)"
            ),
            screwfmu::sim::DeployedStop::Setting { name, max, .. } => {
                format!("<code>{}</code> ≤ {max}", esc(name))
            }
        }
    );
    let _ = writeln!(
        h,
        "<p>Default experiment: t = {} … {} s, step {} s; inputs' start values are the default \
         scenario at t = {}.</p>",
        m.start_time, m.stop_time, m.step_size, m.start_time
    );
    let _ = writeln!(h, "<h2>Default run</h2>{svg}");
    let _ = writeln!(
        h,
        "<h2>Parameters</h2><table><tr><th>name</th><th>unit</th><th>default</th><th>min</th>\
         <th>max</th><th>description</th></tr>"
    );
    for v in table
        .vars
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
    {
        let _ = writeln!(
            h,
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            esc(&v.name),
            esc(v.unit.unwrap_or(if v.ty == VarType::Integer {
                "(Integer)"
            } else {
                ""
            })),
            opt(v.start),
            opt(v.min),
            opt(v.max),
            esc(&v.description)
        );
    }
    let _ = writeln!(h, "</table>");
    let _ = writeln!(
        h,
        "<h2>Inputs and drive outputs</h2><table><tr><th>name</th><th>causality</th><th>unit</th>\
         <th>start</th><th>description</th></tr>"
    );
    for v in table.vars.iter().filter(|v| {
        v.causality == Causality::Input
            || (v.causality == Causality::Output && !v.name.starts_with("body."))
    }) {
        let _ = writeln!(
            h,
            "<tr><td><code>{}</code></td><td>{:?}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            esc(&v.name),
            v.causality,
            esc(v.unit.unwrap_or("")),
            opt(v.start),
            esc(&v.description)
        );
    }
    let _ = writeln!(h, "</table>");
    let _ = writeln!(
        h,
        "<h2>Body outputs</h2><p>For every body <code>B</code> in {}: \
         <code>body.B.&lt;quantity&gt;[i]</code>, world frame W (the fixed base's), SI units:</p><ul>",
        m.body_names
            .iter()
            .map(|b| format!("<code>{}</code>", esc(b)))
            .collect::<Vec<_>>()
            .join(", ")
    );
    for q in BODY_QUANTITIES {
        let _ = writeln!(
            h,
            "<li><code>{}[1..{}]</code> ({}): {}</li>",
            q.name,
            q.len,
            if q.unit.is_empty() { "1" } else { q.unit },
            esc(q.description)
        );
    }
    let _ = writeln!(h, "</ul>");
    let page = Page {
        title: &m.model_identifier,
        summary: &m.description,
        motion: "The default scenario (the default experiment's output points)",
        sections: &h,
    };
    view::html(&model, &traj, &page).map_err(|e| e.to_string())
}

/// `model.png`: the mechanism at the middle of its default scenario (PNG, RGBA).
pub fn icon_png(table: &VariableTable) -> Result<Vec<u8>, String> {
    let (model, traj) = default_motion(table)?;
    let image = view::icon(&model, &traj, ICON_SIZE).map_err(|e| e.to_string())?;
    encode_png(&image)
}

/// The spacecraft bus's `model.png`: its equivalent uniform box (the default mass and principal
/// inertia) with the attachment point marked.
pub fn bus_icon_png() -> Result<Vec<u8>, String> {
    let p = screwfmu::bus::BusParams::default();
    let image = view::bus_icon(p.mass, &p.inertia, &p.attach, ICON_SIZE);
    encode_png(&image)
}

/// A PNG of `image`: 8-bit RGBA, default compression, no time or text chunk (deterministic).
fn encode_png(image: &view::raster::Image) -> Result<Vec<u8>, String> {
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, image.width as u32, image.height as u32);
        enc.set_color(png::ColorType::Rgba);
        enc.set_depth(png::BitDepth::Eight);
        let mut w = enc.write_header().map_err(|e| format!("model.png: {e}"))?;
        w.write_image_data(&image.rgba)
            .map_err(|e| format!("model.png: {e}"))?;
        w.finish().map_err(|e| format!("model.png: {e}"))?;
    }
    Ok(out)
}

/// The page of the spacecraft bus: conventions, how it steps, platforms, every variable (from
/// the table). It has no 3D view: its default experiment is at rest (the bus moves in the
/// coupled runs, `examples/attitude_coupling.py`).
pub fn bus_index_html(table: &screwfmu::variables::bus::BusTable, platforms: &[String]) -> String {
    use screwfmu::variables::bus as b;
    let mut h = String::new();
    let id = b::MODEL_IDENTIFIER;
    let (t0, t1, dt) = b::DEFAULT_EXPERIMENT;
    let _ = writeln!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{id}</title>\
         <style>{}</style></head><body>",
        view::STYLE
    );
    let _ = writeln!(h, "<h1>{id}</h1><p>{}</p>", esc(b::DESCRIPTION));
    let _ = writeln!(
        h,
        "<p>FMI 2.0 co-simulation FMU generated by {} — GUID <code>{}</code>.</p>",
        esc(description::GENERATION_TOOL),
        esc(&description::guid(table))
    );
    let _ = writeln!(h, "{}", platforms_html(platforms));
    let _ = writeln!(
        h,
        "<h2>Frames and conventions</h2><p>I is the inertial frame, B the bus's body frame. \
         B's origin is the <b>attachment point</b>, where a mechanism's base is mounted (SPEC \
         §4's base frame); the bus's centre of mass is at <code>−attach</code> in B. At the \
         start, B's attitude is <code>quaternion_start</code> (default: the axes of I). \
         Vectors <code>v[1..3]</code> are x, y, z components in the frame the description \
         names; <code>quaternion[1..4]</code> is (w, x, y, z) of the rotation B → I \
         (v<sub>I</sub> = R v<sub>B</sub>); <code>inertia[1..6]</code> are the tensor elements \
         I<sub>xx</sub>, I<sub>yy</sub>, I<sub>zz</sub>, I<sub>xy</sub>, I<sub>yz</sub>, \
         I<sub>zx</sub> about the centre of mass in B (products of inertia with the minus \
         sign). SI units, radians.</p>"
    );
    let _ = writeln!(
        h,
        "<h2>How it steps</h2><p>Euler's equations about the centre of mass with the load \
         moved there (τ<sub>c</sub> = τ + attach × F), m a<sub>c</sub> = R F, \
         q̇ = ½ q ⊗ (0, ω). <code>fmi2DoStep(t<sub>c</sub>, h)</code> integrates from \
         t<sub>c</sub> to t<sub>c</sub> + h by classical Runge–Kutta 4 with ⌈h / 1 ms⌉ equal \
         substeps, <code>force</code> and <code>torque</code> held at their values at \
         t<sub>c</sub>, the quaternion renormalized after each substep; the \
         <code>fmi2SetupExperiment</code> tolerance is not used. Outputs change only in \
         <code>fmi2DoStep</code>: <code>alpha</code> and <code>accel</code> at t are the bus's \
         at t under the inputs held over the step that ended at t (at initialization: under \
         the start inputs), so a master forwards <code>omega</code>, <code>alpha</code>, \
         <code>accel</code> to a mechanism's <code>base.omega</code>, <code>base.alpha</code>, \
         <code>base.accel</code> and the mechanism's <code>base.force</code>, \
         <code>base.torque</code> to <code>force</code>, <code>torque</code>. FMU states \
         (get, set, serialize) continue bit-identically.</p>"
    );
    let _ = writeln!(
        h,
        "<h2>A rigid load integrated with the bus</h2><p>With <code>load.mass</code>, \
         <code>load.com</code>, <code>load.inertia</code> not all 0 (the mass, the centre of \
         mass from the attachment point O and the inertia about O of a mechanism, in B, held \
         over the step) the bus solves at every RK4 stage (M<sub>bus,O</sub> + \
         M<sub>L,O</sub>) [α; a<sub>O</sub>] = [τ; F] − b<sub>bus</sub>(ω), with \
         M<sub>O</sub> = [[I<sub>O</sub>, m [c]×], [−m [c]×, m E]] the spatial inertia about O \
         and b<sub>bus</sub> = [ω × I<sub>O</sub> ω; m ω × (ω × c)] the bus's velocity terms \
         (c = −attach); the 6×6 matrix is factored once per step (Cholesky). \
         <code>force</code>, <code>torque</code> are then the rest of the mechanism's wrench: \
         wire them from its <code>base.biasForce</code>, <code>base.biasTorque</code> and \
         <code>load.*</code> from its <code>mass</code>, <code>com</code>, \
         <code>inertia</code> (the state-effector wiring, stable under any explicit master). \
         With <code>load.*</code> = 0 (the default) wire <code>base.force</code>, \
         <code>base.torque</code>: the bus is then exactly the plain one. A negative \
         <code>load.mass</code> is refused by <code>fmi2SetReal</code>; a load that makes bus \
         + load not positive definite is an <code>fmi2Error</code> of the step (or of \
         <code>fmi2ExitInitializationMode</code>) that changes nothing. \
         <code>momentum</code>, <code>angularMomentum</code>, <code>kineticEnergy</code> stay \
         the bus's own.</p>"
    );
    let _ = writeln!(
        h,
        "<p>Default experiment: t = {t0} … {t1} s, step {dt} s (at rest with the default \
         inputs).</p>"
    );
    for (title, causality) in [
        ("Parameters (fixed)", Causality::Parameter),
        ("Inputs", Causality::Input),
        ("Outputs", Causality::Output),
    ] {
        let _ = writeln!(
            h,
            "<h2>{title}</h2><table><tr><th>name</th><th>unit</th><th>start</th>\
             <th>description</th></tr>"
        );
        for v in table.vars.iter().filter(|v| v.causality == causality) {
            let _ = writeln!(
                h,
                "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td></tr>",
                esc(&v.name),
                esc(v.unit.unwrap_or("1")),
                opt(v.start),
                esc(&v.description)
            );
        }
        let _ = writeln!(h, "</table>");
    }
    let _ = writeln!(h, "</body></html>");
    h
}
