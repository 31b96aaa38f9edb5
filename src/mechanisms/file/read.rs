//! TOML text → [`MechanismFile`] and the byte offsets of its values: the structural part of the
//! checks (syntax, unknown and missing keys, types, lengths, names that refer to nothing, zero
//! axes). The checks on the values themselves are `super::check`'s.

use super::raw::{Numbers, Outline, RawBody, RawFile, RawJoint};
use super::{
    DEFAULT_DURATION, FileError, Item, Location, MechanismFile, Scenario, Source, finite, unit_axis,
};
use crate::graph::{BodyId, JointId, JointKind};
use crate::mechanisms::assembly::{Assembly, AssemblyBody, AssemblyJoint};
use nalgebra::{Matrix3, Point3, Vector3};
use std::collections::HashMap;
use toml::Spanned;

/// Byte offsets of a body's values.
#[derive(Clone, Debug, Default)]
pub(crate) struct BodySpans {
    table: usize,
    name: Option<usize>,
    mass: Option<usize>,
    com: Vec<usize>,
    inertia: Vec<usize>,
}

/// Byte offsets of a joint's values.
#[derive(Clone, Debug, Default)]
pub(crate) struct JointSpans {
    table: usize,
    name: Option<usize>,
    bodies: Option<usize>,
    point: Vec<usize>,
    axis: Vec<usize>,
}

/// Byte offsets (start) of the values of a parsed file, for the messages of the checks.
#[derive(Clone, Debug, Default)]
pub(crate) struct Spans {
    name: Option<usize>,
    fixed: Option<usize>,
    gravity: Vec<usize>,
    drive: Option<usize>,
    drive_joint: Option<usize>,
    angle: Option<usize>,
    min: Option<usize>,
    max: Option<usize>,
    scenario: Option<usize>,
    to: Option<usize>,
    duration: Option<usize>,
    bodies: Vec<BodySpans>,
    joints: Vec<JointSpans>,
}

impl Spans {
    /// The offset of `item`, or of the table around it when the item itself is not in the file.
    pub(crate) fn offset(&self, item: Item) -> Option<usize> {
        let body = |k: usize| self.bodies.get(k);
        let joint = |k: usize| self.joints.get(k);
        match item {
            Item::Name => self.name,
            Item::Fixed => self.fixed,
            Item::Gravity(c) => self.gravity.get(c).copied(),
            Item::DriveJoint => self.drive_joint.or(self.drive),
            Item::DriveAngle => self.angle.or(self.drive),
            Item::DriveMin => self.min.or(self.drive),
            Item::DriveMax => self.max.or(self.drive),
            Item::ScenarioTo => self.to.or(self.scenario),
            Item::ScenarioDuration => self.duration.or(self.scenario),
            Item::Body(k) => body(k).map(|b| b.table),
            Item::BodyName(k) => body(k).and_then(|b| b.name.or(Some(b.table))),
            Item::Mass(k) => body(k).and_then(|b| b.mass.or(Some(b.table))),
            Item::Com(k, c) => body(k).and_then(|b| b.com.get(c).copied().or(Some(b.table))),
            Item::Inertia(k, c) => {
                body(k).and_then(|b| b.inertia.get(c).copied().or(Some(b.table)))
            }
            Item::Joint(k) => joint(k).map(|j| j.table),
            Item::JointName(k) => joint(k).and_then(|j| j.name.or(Some(j.table))),
            Item::JointBodies(k) => joint(k).and_then(|j| j.bodies.or(Some(j.table))),
            Item::Point(k, c) => joint(k).and_then(|j| j.point.get(c).copied().or(Some(j.table))),
            Item::Axis(k, c) => joint(k).and_then(|j| j.axis.get(c).copied().or(Some(j.table))),
        }
    }
}

/// Parses and converts; the value checks are left to the caller.
pub(super) fn read(text: &str, origin: &str) -> Result<(MechanismFile, Spans), FileError> {
    let at = |offset: usize| Location::at(origin, text, offset);
    let raw: RawFile = toml::from_str(text).map_err(|e| {
        // NOTE: parsed again only on failure, to tell a TOML error from a schema one.
        if let Err(syntax) = toml::from_str::<toml::Table>(text) {
            return FileError::Syntax {
                at: syntax
                    .span()
                    .map_or_else(|| Location::file(origin), |s| at(s.start)),
                message: one_line(syntax.message()),
            };
        }
        let offset = e.span().map(|s| s.start);
        let key = offset.and_then(|o| key_before(text, o));
        FileError::Schema {
            at: offset.map_or_else(|| Location::file(origin), at),
            message: match key {
                Some(k) => format!("'{}': {}", shown(k), friendly(e.message())),
                None => friendly(e.message()),
            },
            context: offset.map_or(String::new(), |o| enclosing(text, o)),
        }
    })?;
    Reader {
        origin,
        text,
        spans: Spans::default(),
    }
    .convert(raw)
}

/// The key of `key = value` when `offset` is where the value starts on that line.
fn key_before(text: &str, offset: usize) -> Option<&str> {
    let line_start = text.get(..offset)?.rfind('\n').map_or(0, |k| k + 1);
    let (key, rest) = text.get(line_start..offset)?.split_once('=')?;
    let key = key.trim();
    (rest.trim().is_empty() && !key.is_empty() && !key.starts_with('[')).then_some(key)
}

/// serde's message in the file's words, on one line.
fn friendly(message: &str) -> String {
    let mut m = one_line(message);
    for (from, to) in [
        ("struct RawFile", "a mechanism file"),
        ("struct RawDrive", "a [drive] table"),
        ("struct RawScenario", "a [scenario] table"),
        ("struct RawBody", "a [[body]] table"),
        ("struct RawJoint", "a [[joint]] table"),
        ("expected f64", "expected a number"),
        ("expected a sequence", "expected an array"),
    ] {
        m = m.replace(from, to);
    }
    m
}

/// The message on one line.
fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// " (in body 'bar1')" when `offset` lies in a `[[body]]` or `[[joint]]` table (the last table
/// whose header starts before it), else "".
fn enclosing(text: &str, offset: usize) -> String {
    let Ok(outline) = toml::from_str::<Outline>(text) else {
        return String::new();
    };
    let mut best: Option<(usize, String)> = None;
    let mut consider = |start: usize, context: String| {
        if start <= offset && best.as_ref().is_none_or(|b| start >= b.0) {
            best = Some((start, context));
        }
    };
    for t in [&outline.drive, &outline.scenario, &outline.extra]
        .into_iter()
        .flatten()
    {
        consider(t.span().start, String::new());
    }
    for (what, items) in [("body", &outline.body), ("joint", &outline.joint)] {
        for (k, item) in items.iter().enumerate() {
            let context = match item.get_ref().name.as_ref().and_then(|n| n.as_str()) {
                Some(name) => format!(" (in {what} '{}')", shown(name)),
                None => format!(" (in [[{what}]] #{k}, counting from 0)"),
            };
            consider(item.span().start, context);
        }
    }
    best.map_or(String::new(), |b| b.1)
}

/// A name from the file as a message shows it: on one line (control characters escaped) and at
/// most [`SHOWN_NAME`] characters.
pub(super) fn shown(name: &str) -> String {
    let escaped: String = name.escape_debug().collect();
    if escaped.chars().count() > SHOWN_NAME {
        let cut: String = escaped.chars().take(SHOWN_NAME).collect();
        format!("{cut}…")
    } else {
        escaped
    }
}

/// Longest name a message shows in full (characters).
const SHOWN_NAME: usize = 64;

fn missing(
    origin: &str,
    text: &str,
    offset: Option<usize>,
    key: &str,
    context: String,
    expected: &'static str,
) -> FileError {
    FileError::MissingKey {
        at: offset.map_or_else(|| Location::file(origin), |o| Location::at(origin, text, o)),
        key: key.to_string(),
        context,
        expected,
    }
}

struct Reader<'a> {
    origin: &'a str,
    text: &'a str,
    spans: Spans,
}

impl Reader<'_> {
    fn at(&self, offset: usize) -> Location {
        Location::at(self.origin, self.text, offset)
    }

    fn missing(
        &self,
        offset: Option<usize>,
        key: &str,
        context: String,
        expected: &'static str,
    ) -> FileError {
        missing(self.origin, self.text, offset, key, context, expected)
    }

    /// A list of `n` numbers, with the offsets of its elements.
    fn numbers<const N: usize>(
        &self,
        v: Numbers,
        key: &'static str,
        context: &str,
        expected: &'static str,
    ) -> Result<([f64; N], Vec<usize>), FileError> {
        let span = v.span();
        let v = v.into_inner();
        if v.len() != N {
            return Err(FileError::Length {
                at: self.at(span.start),
                key,
                context: context.to_string(),
                found: v.len(),
                items: "numbers",
                expected,
            });
        }
        let mut out = [0.0; N];
        let mut offsets = Vec::with_capacity(N);
        for (o, x) in out.iter_mut().zip(v) {
            offsets.push(x.span().start);
            *o = x.into_inner();
        }
        Ok((out, offsets))
    }

    fn convert(mut self, raw: RawFile) -> Result<(MechanismFile, Spans), FileError> {
        let name = raw.name.ok_or_else(|| {
            self.missing(
                None,
                "name",
                String::new(),
                "the mechanism's name (its FMU's modelIdentifier)",
            )
        })?;
        self.spans.name = Some(name.span().start);
        let fixed = raw.fixed.ok_or_else(|| {
            self.missing(None, "fixed", String::new(), "the name of the fixed body")
        })?;
        self.spans.fixed = Some(fixed.span().start);
        let gravity = match raw.gravity {
            None => Vector3::zeros(),
            Some(g) => {
                let (g, offsets) =
                    self.numbers::<3>(g, "gravity", "", "3 numbers [x, y, z] (m/s²)")?;
                self.spans.gravity = offsets;
                Vector3::from(g)
            }
        };
        let drive = raw.drive.ok_or_else(|| {
            self.missing(
                None,
                "drive",
                String::new(),
                "a [drive] table with joint, angle, min and max",
            )
        })?;
        self.spans.drive = Some(drive.span().start);
        let raw_bodies = raw.body.ok_or_else(|| {
            self.missing(
                None,
                "body",
                String::new(),
                "[[body]] tables, the fixed body's among them",
            )
        })?;
        let raw_joints = raw
            .joint
            .ok_or_else(|| self.missing(None, "joint", String::new(), "[[joint]] tables"))?;
        // Limits before any work per body or joint.
        let (nb, nj) = (raw_bodies.get_ref().len(), raw_joints.get_ref().len());
        for (what, count, limit, least) in [
            ("bodies", nb, super::MAX_BODIES, 2),
            ("joints", nj, super::MAX_JOINTS, 1),
        ] {
            if count > limit || count < least {
                return Err(FileError::Count {
                    at: Location::file(self.origin),
                    what,
                    count,
                    limit,
                    least,
                });
            }
        }

        // Body names first: the fixed body and the joints refer to them.
        let mut body_names: Vec<String> = Vec::with_capacity(nb);
        for (k, b) in raw_bodies.get_ref().iter().enumerate() {
            let table = b.span().start;
            let Some(n) = &b.get_ref().name else {
                return Err(self.missing(
                    Some(table),
                    "name",
                    format!(" in [[body]] #{k} (counting from 0)"),
                    "the body's name",
                ));
            };
            body_names.push(n.get_ref().clone());
            self.spans.bodies.push(BodySpans {
                table,
                name: Some(n.span().start),
                ..BodySpans::default()
            });
        }
        let mut body_index: HashMap<&str, usize> = HashMap::with_capacity(nb);
        for (k, n) in body_names.iter().enumerate().rev() {
            body_index.insert(n.as_str(), k);
        }
        let Some(&fixed_k) = body_index.get(fixed.get_ref().as_str()) else {
            return Err(FileError::UnknownName {
                at: self.at(fixed.span().start),
                key: "fixed".into(),
                what: "body",
                name: shown(fixed.get_ref()),
            });
        };
        let mut bodies = Vec::with_capacity(nb);
        for (k, b) in raw_bodies.into_inner().into_iter().enumerate() {
            bodies.push(self.body(k, b, k == fixed_k)?);
        }

        let mut joints = Vec::with_capacity(nj);
        for (k, j) in raw_joints.into_inner().into_iter().enumerate() {
            joints.push(self.joint(k, j, &body_index)?);
        }

        let drive_span = drive.span().start;
        let d = drive.into_inner();
        let ctx = || String::new();
        let dj = d.joint.ok_or_else(|| {
            self.missing(
                Some(drive_span),
                "drive.joint",
                ctx(),
                "the name of the driven joint",
            )
        })?;
        self.spans.drive_joint = Some(dj.span().start);
        let Some(drive_k) = joints
            .iter()
            .position(|j: &AssemblyJoint| &j.name == dj.get_ref())
        else {
            return Err(FileError::UnknownName {
                at: self.at(dj.span().start),
                key: "drive.joint".into(),
                what: "joint",
                name: shown(dj.get_ref()),
            });
        };
        // NOTE: one drive, an angle (rad): its FMU ports are §3's. A drive on a translation or
        // on a joint of several coordinates is SPEC §6's next step (issue 20).
        let drive_kind = joints[drive_k].kind;
        if !matches!(drive_kind, JointKind::Revolute | JointKind::Helical { .. }) {
            return Err(FileError::Schema {
                at: self.at(dj.span().start),
                message: format!(
                    "drive.joint '{}' is a {} joint; a drive is the angle of a revolute or \
                     helical joint",
                    shown(dj.get_ref()),
                    drive_kind.name()
                ),
                context: String::new(),
            });
        }
        let mut angle_of = |v: Option<Spanned<f64>>,
                            key: &str,
                            expected: &'static str,
                            slot: fn(&mut Spans) -> &mut Option<usize>| {
            let v =
                v.ok_or_else(|| self.missing(Some(drive_span), key, String::new(), expected))?;
            *slot(&mut self.spans) = Some(v.span().start);
            Ok::<f64, FileError>(v.into_inner())
        };
        let angle = angle_of(
            d.angle,
            "drive.angle",
            "the drive angle (rad) of the described configuration",
            |s| &mut s.angle,
        )?;
        let min = angle_of(
            d.min,
            "drive.min",
            "the smallest admissible drive angle (rad), excluded",
            |s| &mut s.min,
        )?;
        let max = angle_of(
            d.max,
            "drive.max",
            "the largest admissible drive angle (rad), excluded",
            |s| &mut s.max,
        )?;

        let mut scenario = Scenario {
            to: max,
            duration: DEFAULT_DURATION,
        };
        if let Some(s) = raw.scenario {
            self.spans.scenario = Some(s.span().start);
            let s = s.into_inner();
            if let Some(to) = s.to {
                self.spans.to = Some(to.span().start);
                scenario.to = to.into_inner();
            }
            if let Some(d) = s.duration {
                self.spans.duration = Some(d.span().start);
                scenario.duration = d.into_inner();
            }
        }

        let assembly = Assembly {
            name: name.into_inner(),
            bodies,
            joints,
            fixed: BodyId(fixed_k as u32),
            drive: JointId(drive_k as u32),
            drive_angle: angle,
            min,
            max,
            gravity,
        };
        let file = MechanismFile {
            origin: self.origin.to_string(),
            assembly,
            scenario,
            extra: raw.extra.unwrap_or_default(),
        };
        Ok((file, self.spans))
    }

    fn body(
        &mut self,
        k: usize,
        b: Spanned<RawBody>,
        fixed: bool,
    ) -> Result<AssemblyBody, FileError> {
        let table = b.span().start;
        let b = b.into_inner();
        let name = b.name.map(Spanned::into_inner).unwrap_or_default();
        let ctx = format!(" of body '{}'", shown(&name));
        let (origin, text) = (self.origin, self.text);
        let missing = |key: &str, expected| {
            missing(
                origin,
                text,
                Some(table),
                key,
                format!(" in body '{}'", shown(&name)),
                expected,
            )
        };
        let mass = match b.mass {
            Some(m) => {
                self.spans.bodies[k].mass = Some(m.span().start);
                m.into_inner()
            }
            None if fixed => 0.0,
            None => return Err(missing("mass", "the body's mass in kg, > 0")),
        };
        let com = match b.com {
            Some(c) => {
                let (c, o) = self.numbers::<3>(c, "com", &ctx, "3 numbers [x, y, z] (m)")?;
                self.spans.bodies[k].com = o;
                Point3::from(c)
            }
            None if fixed => Point3::origin(),
            None => {
                return Err(missing(
                    "com",
                    "the centre of mass [x, y, z] in m, world frame",
                ));
            }
        };
        let inertia = match b.inertia {
            Some(i) => {
                let (i, o) = self.numbers::<6>(
                    i,
                    "inertia",
                    &ctx,
                    "6 numbers [I_xx, I_yy, I_zz, I_xy, I_yz, I_zx] (kg·m²)",
                )?;
                self.spans.bodies[k].inertia = o;
                let [xx, yy, zz, xy, yz, zx] = i;
                Matrix3::new(xx, xy, zx, xy, yy, yz, zx, yz, zz)
            }
            None if fixed => Matrix3::zeros(),
            None => {
                return Err(missing(
                    "inertia",
                    "[I_xx, I_yy, I_zz, I_xy, I_yz, I_zx] in kg·m² about the centre of mass, world axes",
                ));
            }
        };
        Ok(AssemblyBody {
            name,
            mass,
            com,
            inertia,
        })
    }

    fn joint(
        &mut self,
        k: usize,
        j: Spanned<RawJoint>,
        body_index: &HashMap<&str, usize>,
    ) -> Result<AssemblyJoint, FileError> {
        let table = j.span().start;
        let j = j.into_inner();
        let Some(name) = j.name else {
            return Err(self.missing(
                Some(table),
                "name",
                format!(" in [[joint]] #{k} (counting from 0)"),
                "the joint's name",
            ));
        };
        self.spans.joints.push(JointSpans {
            table,
            name: Some(name.span().start),
            ..JointSpans::default()
        });
        let name = name.into_inner();
        let ctx = format!(" of joint '{}'", shown(&name));
        let (origin, text) = (self.origin, self.text);
        let missing = |key: &str, expected| {
            missing(
                origin,
                text,
                Some(table),
                key,
                format!(" in joint '{}'", shown(&name)),
                expected,
            )
        };
        let Some(bodies) = j.bodies else {
            return Err(missing(
                "bodies",
                "[\"first\", \"second\"]: the second body turns relative to the first",
            ));
        };
        let bodies_at = bodies.span().start;
        self.spans.joints[k].bodies = Some(bodies_at);
        let bodies = bodies.into_inner();
        if bodies.len() != 2 {
            return Err(FileError::Length {
                at: self.at(bodies_at),
                key: "bodies",
                context: ctx,
                found: bodies.len(),
                items: "names",
                expected: "2 body names [\"first\", \"second\"]",
            });
        }
        let mut ids = [BodyId(0); 2];
        for (id, b) in ids.iter_mut().zip(bodies) {
            match body_index.get(b.get_ref().as_str()) {
                Some(&i) => *id = BodyId(i as u32),
                None => {
                    return Err(FileError::UnknownName {
                        at: self.at(b.span().start),
                        key: format!("bodies of joint '{}'", shown(&name)),
                        what: "body",
                        name: shown(b.get_ref()),
                    });
                }
            }
        }
        let kind = self.kind(&j.kind, j.pitch, &name, table)?;
        // SPEC §6: a prismatic joint's point is only for drawing (default: the origin); a
        // spherical joint has a point and no axis (its rotation has no preferred axis: the
        // engine's z, for drawing).
        let point = match (j.point, kind) {
            (Some(point), _) => {
                let (point, o) =
                    self.numbers::<3>(point, "point", &ctx, "3 numbers [x, y, z] (m)")?;
                self.spans.joints[k].point = o;
                point
            }
            (None, JointKind::Prismatic) => [0.0; 3],
            (None, _) => {
                return Err(missing(
                    "point",
                    "a point [x, y, z] on the axis, in m, world frame",
                ));
            }
        };
        let axis = match (j.axis, kind) {
            (Some(axis), JointKind::Spherical) => {
                return Err(FileError::Schema {
                    at: self.at(axis.span().start),
                    message: format!(
                        "'axis' of joint '{}': a spherical joint has no axis (only 'point')",
                        shown(&name)
                    ),
                    context: String::new(),
                });
            }
            (Some(axis), _) => {
                let (axis, o) =
                    self.numbers::<3>(axis, "axis", &ctx, "3 numbers [x, y, z], a direction")?;
                self.spans.joints[k].axis = o;
                axis
            }
            (None, JointKind::Spherical) => [0.0, 0.0, 1.0],
            (None, _) => {
                return Err(missing(
                    "axis",
                    "the axis direction [x, y, z], any length > 0",
                ));
            }
        };
        let src = Source::Text {
            origin: self.origin,
            text: self.text,
            spans: &self.spans,
        };
        for (c, x) in axis.iter().enumerate() {
            finite(
                &src,
                Item::Axis(k, c),
                *x,
                format!("axis[{c}]"),
                ctx.clone(),
            )?;
        }
        let Some(axis) = unit_axis(Vector3::from(axis)) else {
            return Err(FileError::ZeroAxis {
                at: src.loc(Item::Axis(k, 0)),
                joint: shown(&name),
            });
        };
        let axis2 = self.axis2(j.axis2, kind, &axis, &name, &ctx)?;
        Ok(AssemblyJoint {
            name,
            parent: ids[0],
            child: ids[1],
            point: Point3::from(point),
            axis,
            kind,
            axis2,
        })
    }

    /// A joint's `kind` (default revolute) and a helical joint's `pitch`.
    fn kind(
        &self,
        kind: &Option<Spanned<String>>,
        pitch: Option<Spanned<f64>>,
        name: &str,
        table: usize,
    ) -> Result<JointKind, FileError> {
        let schema = |offset: usize, message: String| FileError::Schema {
            at: self.at(offset),
            message,
            context: String::new(),
        };
        let kind_at = kind.as_ref().map_or(table, |k| k.span().start);
        let kind = match kind.as_ref().map(|k| k.get_ref().as_str()) {
            None | Some("revolute") => JointKind::Revolute,
            Some("prismatic") => JointKind::Prismatic,
            Some("cylindrical") => JointKind::Cylindrical,
            Some("universal") => JointKind::Universal,
            Some("spherical") => JointKind::Spherical,
            Some("helical") => {
                let Some(p) = &pitch else {
                    return Err(self.missing(
                        Some(table),
                        "pitch",
                        format!(" in joint '{}'", shown(name)),
                        "the helical joint's translation per radian (m/rad, not 0; > 0 right-handed)",
                    ));
                };
                let v = *p.get_ref();
                if !(v.is_finite() && v != 0.0 && v.abs() <= super::MAX_MAGNITUDE) {
                    return Err(schema(
                        p.span().start,
                        format!(
                            "'pitch' of joint '{}' is {v}; expected a finite translation per radian (m/rad), not 0, of magnitude at most {:e}",
                            shown(name),
                            super::MAX_MAGNITUDE
                        ),
                    ));
                }
                JointKind::Helical { pitch: v }
            }
            Some(other) => {
                return Err(schema(
                    kind_at,
                    format!(
                        "'kind' of joint '{}' is '{}'; expected one of revolute, prismatic, helical, cylindrical, universal, spherical",
                        shown(name),
                        shown(other)
                    ),
                ));
            }
        };
        if let (Some(p), false) = (&pitch, matches!(kind, JointKind::Helical { .. })) {
            return Err(schema(
                p.span().start,
                format!(
                    "'pitch' of joint '{}': only a helical joint has a pitch (this one is {})",
                    shown(name),
                    kind.name()
                ),
            ));
        }
        Ok(kind)
    }

    /// A universal joint's `axis2`: required there, perpendicular to `axis`; refused elsewhere.
    fn axis2(
        &self,
        axis2: Option<Numbers>,
        kind: JointKind,
        axis: &nalgebra::Unit<Vector3<f64>>,
        name: &str,
        ctx: &str,
    ) -> Result<Option<nalgebra::Unit<Vector3<f64>>>, FileError> {
        let schema = |offset: usize, message: String| FileError::Schema {
            at: self.at(offset),
            message,
            context: String::new(),
        };
        let Some(raw) = axis2 else {
            if kind == JointKind::Universal {
                let table = self.spans.joints.last().map(|j| j.table);
                return Err(self.missing(
                    table,
                    "axis2",
                    format!(" in joint '{}'", shown(name)),
                    "the universal joint's second axis [x, y, z], perpendicular to axis",
                ));
            }
            return Ok(None);
        };
        let at = raw.span().start;
        if kind != JointKind::Universal {
            return Err(schema(
                at,
                format!(
                    "'axis2' of joint '{}': only a universal joint has a second axis (this one is {})",
                    shown(name),
                    kind.name()
                ),
            ));
        }
        let (v, _) = self.numbers::<3>(raw, "axis2", ctx, "3 numbers [x, y, z], a direction")?;
        let v = Vector3::from(v);
        let Some(u2) = v
            .iter()
            .all(|x| x.is_finite() && x.abs() <= super::MAX_MAGNITUDE)
            .then(|| unit_axis(v))
            .flatten()
        else {
            return Err(schema(
                at,
                format!(
                    "'axis2' of joint '{}' is {v:?}; expected a finite direction of length > 0",
                    shown(name)
                ),
            ));
        };
        let cos = axis.dot(&u2);
        if cos.abs() > crate::mechanisms::assembly::PERPENDICULAR_TOLERANCE {
            return Err(schema(
                at,
                format!(
                    "'axis2' of joint '{}' is not perpendicular to its axis (cosine {cos:.3e}, at most {:e} accepted)",
                    shown(name),
                    crate::mechanisms::assembly::PERPENDICULAR_TOLERANCE
                ),
            ));
        }
        Ok(Some(u2))
    }
}
