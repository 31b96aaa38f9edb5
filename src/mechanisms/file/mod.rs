//! Mechanism files (SPEC §5): a user's own mechanism as TOML text, read into an [`Assembly`]
//! with its default scenario, and written back.
//!
//! This module is pure: text in, values out ([`parse`], [`parse_bytes`]), values in, text out
//! ([`MechanismFile::to_toml`]). Reading a file from disk is the caller's (the CLI, the
//! packager, the FMU), with [`MAX_FILE_BYTES`] as the bound on what it reads.
//!
//! ```
//! use screwfmu::mechanisms::file;
//! let text = r#"
//! name = "Pendulum"
//! fixed = "ground"
//! gravity = [0.0, 0.0, -9.8]
//! [drive]
//! joint = "A"
//! angle = 0.5
//! min = -3.0
//! max = 3.0
//! [[body]]
//! name = "ground"
//! [[body]]
//! name = "bar"
//! mass = 1.0
//! com = [0.5, 0.0, 0.0]
//! inertia = [0.0, 0.0833, 0.0833, 0.0, 0.0, 0.0]
//! [[joint]]
//! name = "A"
//! bodies = ["ground", "bar"]
//! point = [0.0, 0.0, 0.0]
//! axis = [0.0, 1.0, 0.0]
//! "#;
//! let f = file::parse(text, "pendulum.toml").unwrap();
//! assert_eq!(f.assembly().bodies.len(), 2);
//! assert_eq!(f.scenario().to, 3.0); // the default: drive.max
//! assert_eq!(file::parse(&f.to_toml(), "again").unwrap(), f.with_origin("again"));
//!
//! let err = file::parse(&text.replace("mass = 1.0", "mass = -1.0"), "pendulum.toml");
//! assert_eq!(
//!     err.unwrap_err().to_string(),
//!     "pendulum.toml:14:8: body 'bar' has mass -1 kg; expected > 0"
//! );
//! ```
//!
//! # What is checked
//! [`parse`] refuses, each with one [`FileError`] line naming the file, line and column, the key
//! or the body/joint name and what was expected: text that is not TOML, unknown keys (outside
//! `[extra]`), missing keys, values of the wrong type or length, invalid or duplicate names,
//! joints naming unknown bodies or one body twice, zero axes, non-finite numbers, numbers beyond
//! [`MAX_MAGNITUDE`], masses ≤ 0, inertias that are not symmetric positive semi-definite or whose
//! principal moments violate the triangle inequality (`I_1 + I_2 ≥ I_3`: no rigid body), bodies
//! not connected to the fixed body, `min < angle < max` violated, a scenario out of range, more
//! than [`MAX_BODIES`] bodies or [`MAX_JOINTS`] joints, more than [`MAX_FILE_BYTES`] bytes.
//! The mobility is not checked by [`parse`] (`screwfmu mobility` reports any DOF):
//! [`MechanismFile::build_for_motion`] adds the check that motion and packaging need, DOF 1 at
//! the described configuration.
//!
//! # Choices where SPEC §5 is silent
//! - The fixed body may omit `mass`, `com` and `inertia` (mass 0, at the origin); if it gives
//!   them they are checked like any body's, except that its mass may be 0.
//! - Names are unique across bodies and joints together (so that a message's name is never
//!   ambiguous).
//! - `[scenario]`: `to` defaults to `drive.max` and may be any angle in `[min, max]` (below
//!   `drive.angle` folds the mechanism); `duration` (s) defaults to 10 and must be > 0. When
//!   `to` is an end of the range (the default `to = max`), the motion runs into the end stop,
//!   which is not an admissible configuration (typically singular or locked: the SLE's flat
//!   position, the hoop's θ = φ): it is reached only at `t = duration`, at rest, and
//!   [`MechanismFile::output_times`] stops one output interval before it.
//! - An axis whose length is 1 to within [`UNIT_AXIS_TOLERANCE`] is kept as written, any other is
//!   divided by its length, so that a file written by [`MechanismFile::to_toml`] reads back bit
//!   for bit.
//! - `[extra]` is kept as TOML values and not checked.
//! - An integer where a number is expected (`mass = 2`) is read as that number.

pub mod builtin;
mod error;
mod raw;
mod read;
mod write;

pub use error::{FileError, Location};

use crate::graph::{BodyId, JointId};
use crate::kinematics::{self, MobilityReport};
use crate::mechanisms::assembly::{self, Assembly};
use crate::model::{Data, Model};
use nalgebra::{Matrix3, Unit, Vector3};
use std::collections::HashMap;
use std::f64::consts::PI;

/// The largest mechanism file read (bytes): 4 MiB, about seven times the double hoop with
/// N = 48 written by `screwfmu describe` (864 bodies, 1296 joints).
pub const MAX_FILE_BYTES: usize = 4 << 20;

/// The most bodies and joints a file may have are the engine's ([`assembly::MAX_BODIES`] = 4096,
/// almost five times the double hoop with N = 48, 864 bodies; [`assembly::MAX_JOINTS`] = 8192,
/// six times its 1296 joints), checked before any work per body or joint.
pub use assembly::{MAX_BODIES, MAX_JOINTS};

/// The largest magnitude of any number in a file (SI units): products and sums of thousands of
/// such numbers (≤ 1e30 each) stay far from f64 overflow (1.8e308), so no computation on a valid
/// file overflows, while any real mechanism (1e15 m is 7000 AU) fits.
pub const MAX_MAGNITUDE: f64 = 1e15;

/// The default `scenario.duration` (s), SPEC §5.
pub const DEFAULT_DURATION: f64 = 10.0;

/// An axis whose length differs from 1 by at most this is already a unit vector to rounding
/// (a few ulps) and is kept as written.
pub const UNIT_AXIS_TOLERANCE: f64 = 4.0 * f64::EPSILON;

/// An eigenvalue of an inertia tensor down to `−PSD_TOLERANCE` times its largest magnitude
/// counts as zero: a tensor typed with 10 significant digits is positive semi-definite to its
/// rounding (5e-11 relative), and a rotated one to a few ulps.
pub const PSD_TOLERANCE: f64 = 1e-9;

/// Products of inertia of a value made in code may differ from their transposes by this much
/// relative to the tensor's largest element (the rounding of `R I Rᵀ`); they are then averaged.
pub const SYMMETRY_TOLERANCE: f64 = 1e-12;

/// The origin of a value made in code rather than read from a file.
pub const IN_CODE: &str = "<in code>";

/// The default motion of a mechanism file: rest-to-rest cycloidal from `drive.angle` to `to` in
/// `duration` seconds (SPEC §5's `[scenario]`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scenario {
    /// Final drive angle (rad), in `[min, max]`.
    pub to: f64,
    /// Duration (s), > 0.
    pub duration: f64,
}

/// A mechanism file's content, checked: the [`Assembly`], its default [`Scenario`] and the
/// free-form `[extra]` table. Make one with [`parse`] or [`MechanismFile::new`].
#[derive(Clone, Debug, PartialEq)]
pub struct MechanismFile {
    origin: String,
    assembly: Assembly,
    scenario: Scenario,
    extra: toml::Table,
}

/// Reads a mechanism file from its bytes (at most [`MAX_FILE_BYTES`]: read at most one byte
/// more than that from a file and let this function refuse it). `origin` names the file in
/// messages.
pub fn parse_bytes(bytes: &[u8], origin: &str) -> Result<MechanismFile, FileError> {
    check_size(bytes.len(), origin)?;
    match std::str::from_utf8(bytes) {
        Ok(text) => parse(text, origin),
        Err(e) => {
            let good = e.valid_up_to();
            // The valid prefix locates the bad byte.
            let text = std::str::from_utf8(&bytes[..good]).unwrap_or("");
            Err(FileError::NotText {
                at: Location::at(origin, text, good),
            })
        }
    }
}

/// Reads a mechanism file from its text. `origin` names the file in messages.
pub fn parse(text: &str, origin: &str) -> Result<MechanismFile, FileError> {
    check_size(text.len(), origin)?;
    let (file, spans) = read::read(text, origin)?;
    let src = Source::Text {
        origin,
        text,
        spans: &spans,
    };
    check(&file.assembly, &file.scenario, &src)?;
    Ok(file)
}

fn check_size(bytes: usize, origin: &str) -> Result<(), FileError> {
    if bytes > MAX_FILE_BYTES {
        Err(FileError::TooLarge {
            at: Location::file(origin),
            bytes,
            limit: MAX_FILE_BYTES,
        })
    } else {
        Ok(())
    }
}

/// # Construction and access
impl MechanismFile {
    /// Checks a mechanism made in code as [`parse`] checks a file (messages name
    /// [`IN_CODE`] as the file), with its scenario (`None`: the default) and `[extra]` table.
    /// Axes are normalized as the reader does, and an inertia tensor that is symmetric to
    /// [`SYMMETRY_TOLERANCE`] is made exactly symmetric (what a file can hold).
    pub fn new(
        mut assembly: Assembly,
        scenario: Option<Scenario>,
        extra: toml::Table,
    ) -> Result<Self, FileError> {
        let scenario = scenario.unwrap_or(Scenario {
            to: assembly.max,
            duration: DEFAULT_DURATION,
        });
        let src = Source::Code;
        for (k, j) in assembly.joints.iter_mut().enumerate() {
            let v = j.axis.into_inner();
            for (c, x) in v.iter().enumerate() {
                let context = format!(" of joint '{}'", j.name);
                finite(&src, Item::Axis(k, c), *x, format!("axis[{c}]"), context)?;
            }
            j.axis = unit_axis(v).ok_or_else(|| FileError::ZeroAxis {
                at: src.loc(Item::Joint(k)),
                joint: j.name.clone(),
            })?;
        }
        for (k, b) in assembly.bodies.iter_mut().enumerate() {
            let m = &mut b.inertia;
            let scale = m.amax();
            for (r, c) in [(0, 1), (1, 2), (2, 0)] {
                let (a, t) = (m[(r, c)], m[(c, r)]);
                if a.to_bits() == t.to_bits() {
                    continue;
                }
                // NOTE: a non-finite element falls through and is reported by `check`.
                if (a - t).abs() > SYMMETRY_TOLERANCE * scale {
                    return Err(FileError::Asymmetric {
                        at: src.loc(Item::Body(k)),
                        body: b.name.clone(),
                    });
                }
                let mean = 0.5 * a + 0.5 * t;
                m[(r, c)] = mean;
                m[(c, r)] = mean;
            }
        }
        check(&assembly, &scenario, &src)?;
        Ok(Self {
            origin: IN_CODE.to_string(),
            assembly,
            scenario,
            extra,
        })
    }

    /// The same content, named `origin` in later messages.
    pub fn with_origin(mut self, origin: &str) -> Self {
        self.origin = origin.to_string();
        self
    }

    /// The file's name as given to [`parse`] ([`IN_CODE`] for [`MechanismFile::new`]).
    pub fn origin(&self) -> &str {
        &self.origin
    }

    /// The mechanism, assembled at `drive.angle`.
    pub fn assembly(&self) -> &Assembly {
        &self.assembly
    }

    /// The default scenario (`[scenario]`, defaults filled in).
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// The `[extra]` table (empty when the file has none).
    pub fn extra(&self) -> &toml::Table {
        &self.extra
    }
}

/// # Engine
impl MechanismFile {
    /// The engine's model of the mechanism ([`assembly::build`]), whatever its DOF.
    pub fn build(&self) -> Result<Model, FileError> {
        assembly::build(&self.assembly).map_err(|e| FileError::Build {
            at: Location::file(&self.origin),
            message: e.to_string(),
        })
    }

    /// The mobility report of `model` (built by [`MechanismFile::build`]) at the described
    /// configuration.
    pub fn mobility(&self, model: &Model) -> Result<MobilityReport, FileError> {
        self.mobility_at(model, self.assembly.drive_angle)
    }

    /// The mobility report of `model` at drive angle `q`, placed there by loop closure.
    pub fn mobility_at(&self, model: &Model, q: f64) -> Result<MobilityReport, FileError> {
        let data = Data::new(model);
        kinematics::mobility(model, &data, q).map_err(|e| FileError::Placement {
            at: Location::file(&self.origin),
            q,
            message: e.to_string(),
        })
    }

    /// The model for motion and packaging: [`MechanismFile::build`], then DOF 1 at the described
    /// configuration (and not a singular one), or [`FileError::Dof`] with the mobility report.
    pub fn build_for_motion(&self) -> Result<Model, FileError> {
        let model = self.build()?;
        let report = self.mobility(&model)?;
        if report.dof == 1 && !report.singular {
            Ok(model)
        } else {
            Err(FileError::Dof {
                at: Location::file(&self.origin),
                report: Box::new(report),
            })
        }
    }

    /// The default scenario's motion at time `t` (s): drive angle, rate and acceleration
    /// `(q, q̇, q̈)` of the rest-to-rest cycloid from `drive.angle` to `scenario.to` in
    /// `scenario.duration` s, `q(t) = q0 + (q1 − q0)(t/T − sin(2πt/T)/(2π))` (SPEC §2's form);
    /// at rest at `q0` before 0 and at `q1` after T.
    pub fn motion(&self, t: f64) -> (f64, f64, f64) {
        cycloid(
            self.assembly.drive_angle,
            self.scenario.to,
            self.scenario.duration,
            t,
        )
    }

    /// Whether the scenario ends at an end of the admissible range (`to` = `min` or `max`).
    pub fn ends_at_stop(&self) -> bool {
        self.scenario.to == self.assembly.min || self.scenario.to == self.assembly.max
    }

    /// The output times of the default scenario with `intervals` equal intervals (at least 1):
    /// `0, T/n, …, T`, without `T` itself when the motion ends at an end stop
    /// ([`MechanismFile::ends_at_stop`]), where the drive angle is not admissible.
    pub fn output_times(&self, intervals: usize) -> Vec<f64> {
        let n = intervals.max(1);
        let last = if self.ends_at_stop() { n - 1 } else { n };
        let big_t = self.scenario.duration;
        (0..=last).map(|k| big_t * k as f64 / n as f64).collect()
    }

    /// The body of a name.
    pub fn body_id(&self, name: &str) -> Option<BodyId> {
        self.assembly
            .bodies
            .iter()
            .position(|b| b.name == name)
            .map(|k| BodyId(k as u32))
    }

    /// The joint of a name.
    pub fn joint_id(&self, name: &str) -> Option<JointId> {
        self.assembly
            .joints
            .iter()
            .position(|j| j.name == name)
            .map(|k| JointId(k as u32))
    }
}

/// The rest-to-rest cycloid from `q0` to `q1` in `big_t` s at time `t`: `(q, q̇, q̈)`.
pub fn cycloid(q0: f64, q1: f64, big_t: f64, t: f64) -> (f64, f64, f64) {
    let span = q1 - q0;
    if t <= 0.0 {
        return (q0, 0.0, 0.0);
    }
    if t >= big_t {
        return (q1, 0.0, 0.0);
    }
    // NOTE: the same operations in the same order as `double_hoop::default_scenario`, so that
    // the hoop's file gives its default scenario bit for bit.
    let w = 2.0 * PI / big_t;
    (
        q0 + span * (t / big_t - (w * t).sin() / (2.0 * PI)),
        span / big_t * (1.0 - (w * t).cos()),
        span / big_t * w * (w * t).sin(),
    )
}

/// Whether `name` is `[A-Za-z_][A-Za-z0-9_]*`.
pub fn is_valid_name(name: &str) -> bool {
    let mut chars = name.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// `v` as a unit axis: as written when its length is 1 to [`UNIT_AXIS_TOLERANCE`], otherwise
/// divided by its length (computed on `v` scaled by its largest component, so that neither
/// tiny nor huge components overflow); `None` for a zero vector.
pub(crate) fn unit_axis(v: Vector3<f64>) -> Option<Unit<Vector3<f64>>> {
    let scale = v.amax();
    if !(scale > 0.0 && scale.is_finite()) {
        return None;
    }
    let norm = v.norm();
    if (norm - 1.0).abs() <= UNIT_AXIS_TOLERANCE {
        return Some(Unit::new_unchecked(v));
    }
    let w = v / scale;
    let n = w.norm();
    (n > 0.0 && n.is_finite()).then(|| Unit::new_unchecked(w / n))
}

/// The most negative eigenvalue of a symmetric tensor if it is below `−PSD_TOLERANCE` times
/// the largest magnitude (the tensor is then not positive semi-definite), else `None`.
fn negative_eigenvalue(m: &Matrix3<f64>) -> Option<f64> {
    let scale = m.amax();
    if scale <= 0.0 || !scale.is_finite() {
        return None;
    }
    let eig = (m / scale).try_symmetric_eigen(f64::EPSILON, 1000)?;
    let lo = eig.eigenvalues.min();
    let hi = eig.eigenvalues.amax();
    (lo < -PSD_TOLERANCE * hi).then_some(lo * scale)
}

/// The principal moments (ascending) of a positive semi-definite inertia tensor if they violate
/// the triangle inequality `I_1 + I_2 ≥ I_3` by more than `PSD_TOLERANCE` times `I_3` (the same
/// rounding allowance as [`negative_eigenvalue`]: a slender rod, `[0, I, I]`, is on the boundary
/// and accepted), else `None`.
fn triangle_violation(m: &Matrix3<f64>) -> Option<[f64; 3]> {
    let scale = m.amax();
    if scale <= 0.0 || !scale.is_finite() {
        return None;
    }
    let eig = (m / scale).try_symmetric_eigen(f64::EPSILON, 1000)?;
    let mut l = [eig.eigenvalues[0], eig.eigenvalues[1], eig.eigenvalues[2]];
    l.sort_by(f64::total_cmp);
    let [a, b, c] = l;
    (a + b < c - PSD_TOLERANCE * c).then(|| l.map(|x| x * scale))
}

/// What a location refers to.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Item {
    Name,
    Fixed,
    Gravity(usize),
    DriveJoint,
    DriveAngle,
    DriveMin,
    DriveMax,
    ScenarioTo,
    ScenarioDuration,
    Body(usize),
    BodyName(usize),
    Mass(usize),
    Com(usize, usize),
    Inertia(usize, usize),
    Joint(usize),
    JointName(usize),
    JointBodies(usize),
    Point(usize, usize),
    Axis(usize, usize),
}

/// Where the checks' values come from: a parsed file (with the byte ranges of its values) or
/// code.
pub(crate) enum Source<'a> {
    Code,
    Text {
        origin: &'a str,
        text: &'a str,
        spans: &'a read::Spans,
    },
}

impl Source<'_> {
    fn origin(&self) -> &str {
        match self {
            Source::Code => IN_CODE,
            Source::Text { origin, .. } => origin,
        }
    }

    /// The location of `item`.
    pub(crate) fn loc(&self, item: Item) -> Location {
        match self {
            Source::Code => Location::file(IN_CODE),
            Source::Text {
                origin,
                text,
                spans,
            } => match spans.offset(item) {
                Some(o) => Location::at(origin, text, o),
                None => Location::file(origin),
            },
        }
    }
}

/// The key and the " in body 'x'" context of a numeric item.
fn key_of(item: Item, a: Option<&Assembly>) -> (String, String) {
    let body = |k: usize| {
        a.and_then(|a| a.bodies.get(k))
            .map_or(String::new(), |b| format!(" of body '{}'", b.name))
    };
    let joint = |k: usize| {
        a.and_then(|a| a.joints.get(k))
            .map_or(String::new(), |j| format!(" of joint '{}'", j.name))
    };
    match item {
        Item::Gravity(c) => (format!("gravity[{c}]"), String::new()),
        Item::DriveAngle => ("drive.angle".into(), String::new()),
        Item::DriveMin => ("drive.min".into(), String::new()),
        Item::DriveMax => ("drive.max".into(), String::new()),
        Item::ScenarioTo => ("scenario.to".into(), String::new()),
        Item::ScenarioDuration => ("scenario.duration".into(), String::new()),
        Item::Mass(k) => ("mass".into(), body(k)),
        Item::Com(k, c) => (format!("com[{c}]"), body(k)),
        Item::Inertia(k, c) => (format!("inertia[{c}]"), body(k)),
        Item::Point(k, c) => (format!("point[{c}]"), joint(k)),
        Item::Axis(k, c) => (format!("axis[{c}]"), joint(k)),
        _ => ("value".into(), String::new()),
    }
}

fn number_in(src: &Source, item: Item, x: f64, a: Option<&Assembly>) -> Result<(), FileError> {
    if x.is_finite() && x.abs() <= MAX_MAGNITUDE {
        return Ok(());
    }
    let (key, context) = key_of(item, a);
    finite(src, item, x, key, context)
}

/// Checks that a number is finite and within [`MAX_MAGNITUDE`]; `key` and `context` name it.
pub(crate) fn finite(
    src: &Source,
    item: Item,
    x: f64,
    key: String,
    context: String,
) -> Result<(), FileError> {
    if x.is_finite() && x.abs() <= MAX_MAGNITUDE {
        return Ok(());
    }
    let at = src.loc(item);
    if x.is_finite() {
        Err(FileError::Magnitude {
            at,
            key,
            context,
            value: x,
            limit: MAX_MAGNITUDE,
        })
    } else {
        Err(FileError::NonFinite {
            at,
            key,
            context,
            value: x,
        })
    }
}

/// The checks every mechanism file passes (see the module docs), in the file's order where it
/// matters: the first failure is returned.
fn check(a: &Assembly, s: &Scenario, src: &Source) -> Result<(), FileError> {
    let file = || Location::file(src.origin());
    let count = |what, count, limit, least| {
        if count > limit || count < least {
            Err(FileError::Count {
                at: file(),
                what,
                count,
                limit,
                least,
            })
        } else {
            Ok(())
        }
    };
    count("bodies", a.bodies.len(), MAX_BODIES, 2)?;
    count("joints", a.joints.len(), MAX_JOINTS, 1)?;
    if !is_valid_name(&a.name) {
        return Err(FileError::InvalidName {
            at: src.loc(Item::Name),
            what: "mechanism",
            name: a.name.clone(),
        });
    }
    // Names: valid and unique across bodies and joints.
    let mut seen: HashMap<&str, (&'static str, Item)> = HashMap::new();
    let named = a
        .bodies
        .iter()
        .enumerate()
        .map(|(k, b)| (b.name.as_str(), "body", Item::BodyName(k)))
        .chain(
            a.joints
                .iter()
                .enumerate()
                .map(|(k, j)| (j.name.as_str(), "joint", Item::JointName(k))),
        );
    for (name, what, item) in named {
        if !is_valid_name(name) {
            return Err(FileError::InvalidName {
                at: src.loc(item),
                what,
                name: name.to_string(),
            });
        }
        if let Some((first_what, first)) = seen.insert(name, (what, item)) {
            return Err(FileError::DuplicateName {
                at: src.loc(item),
                what,
                name: name.to_string(),
                first_what,
                first: src.loc(first).line_column,
            });
        }
    }
    let num = |item, x| number_in(src, item, x, Some(a));
    for (c, g) in a.gravity.iter().enumerate() {
        num(Item::Gravity(c), *g)?;
    }
    let Some(fixed) = a.bodies.get(a.fixed.index()) else {
        return Err(FileError::UnknownName {
            at: src.loc(Item::Fixed),
            key: "fixed".into(),
            what: "body",
            name: format!("#{}", a.fixed.0),
        });
    };
    for (k, b) in a.bodies.iter().enumerate() {
        num(Item::Mass(k), b.mass)?;
        for (c, x) in b.com.coords.iter().enumerate() {
            num(Item::Com(k, c), *x)?;
        }
        let m = &b.inertia;
        let six = [
            m[(0, 0)],
            m[(1, 1)],
            m[(2, 2)],
            m[(0, 1)],
            m[(1, 2)],
            m[(2, 0)],
        ];
        for (c, x) in six.iter().enumerate() {
            num(Item::Inertia(k, c), *x)?;
        }
        let is_fixed = k == a.fixed.index();
        if !(b.mass > 0.0 || (is_fixed && b.mass == 0.0)) {
            return Err(FileError::Mass {
                at: src.loc(Item::Mass(k)),
                body: b.name.clone(),
                mass: b.mass,
                expected: if is_fixed {
                    ">= 0 (the fixed body)"
                } else {
                    "> 0"
                },
            });
        }
        if m != &m.transpose() {
            return Err(FileError::Asymmetric {
                at: src.loc(Item::Body(k)),
                body: b.name.clone(),
            });
        }
        if let Some(eigenvalue) = negative_eigenvalue(m) {
            return Err(FileError::Inertia {
                at: src.loc(Item::Inertia(k, 0)),
                body: b.name.clone(),
                eigenvalue,
            });
        }
        if let Some(moments) = triangle_violation(m) {
            return Err(FileError::Triangle {
                at: src.loc(Item::Inertia(k, 0)),
                body: b.name.clone(),
                moments,
            });
        }
    }
    let nb = a.bodies.len();
    for (k, j) in a.joints.iter().enumerate() {
        for b in [j.parent, j.child] {
            if b.index() >= nb {
                return Err(FileError::UnknownName {
                    at: src.loc(Item::JointBodies(k)),
                    key: format!("bodies of joint '{}'", j.name),
                    what: "body",
                    name: format!("#{}", b.0),
                });
            }
        }
        if j.parent == j.child {
            return Err(FileError::SameBody {
                at: src.loc(Item::JointBodies(k)),
                joint: j.name.clone(),
                body: a.bodies[j.parent.index()].name.clone(),
            });
        }
        for (c, x) in j.point.coords.iter().enumerate() {
            num(Item::Point(k, c), *x)?;
        }
        for (c, x) in j.axis.iter().enumerate() {
            num(Item::Axis(k, c), *x)?;
        }
    }
    // Every body reachable from the fixed one.
    let mut adjacency: Vec<Vec<usize>> = vec![Vec::new(); nb];
    for j in &a.joints {
        adjacency[j.parent.index()].push(j.child.index());
        adjacency[j.child.index()].push(j.parent.index());
    }
    let mut reached = vec![false; nb];
    let mut stack = vec![a.fixed.index()];
    reached[a.fixed.index()] = true;
    while let Some(b) = stack.pop() {
        for &o in &adjacency[b] {
            if !reached[o] {
                reached[o] = true;
                stack.push(o);
            }
        }
    }
    if let Some(k) = reached.iter().position(|r| !r) {
        return Err(FileError::Disconnected {
            at: src.loc(Item::Body(k)),
            body: a.bodies[k].name.clone(),
            fixed: fixed.name.clone(),
        });
    }
    if a.drive.index() >= a.joints.len() {
        return Err(FileError::UnknownName {
            at: src.loc(Item::DriveJoint),
            key: "drive.joint".into(),
            what: "joint",
            name: format!("#{}", a.drive.0),
        });
    }
    num(Item::DriveAngle, a.drive_angle)?;
    num(Item::DriveMin, a.min)?;
    num(Item::DriveMax, a.max)?;
    if !(a.min < a.drive_angle && a.drive_angle < a.max) {
        return Err(FileError::DriveRange {
            at: src.loc(Item::DriveAngle),
            min: a.min,
            angle: a.drive_angle,
            max: a.max,
        });
    }
    num(Item::ScenarioTo, s.to)?;
    num(Item::ScenarioDuration, s.duration)?;
    if !(s.to >= a.min && s.to <= a.max) {
        return Err(FileError::Scenario {
            at: src.loc(Item::ScenarioTo),
            key: "to",
            value: s.to,
            expected: format!(
                "expected a drive angle in [drive.min, drive.max] = [{}, {}] rad",
                a.min, a.max
            ),
        });
    }
    // NOTE: finite, checked above.
    if s.duration <= 0.0 {
        return Err(FileError::Scenario {
            at: src.loc(Item::ScenarioDuration),
            key: "duration",
            value: s.duration,
            expected: "expected a duration in s > 0".into(),
        });
    }
    Ok(())
}
