//! The one error type of mechanism files: every mistake is one line naming the file, the line and
//! column where they are known, the key or the body/joint name, and what was expected.

use crate::kinematics::MobilityReport;
use std::fmt;

/// Where in a mechanism file something is: the file's name (as the caller gave it: a path, or
/// "<built-in>" for a value made in code) and, when known, the 1-based line and column.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Location {
    /// The file's name.
    pub origin: String,
    /// 1-based line and column (in characters) of the offending text, when known.
    pub line_column: Option<(u32, u32)>,
}

impl Location {
    /// The whole file, no position.
    pub fn file(origin: &str) -> Self {
        Self {
            origin: origin.to_string(),
            line_column: None,
        }
    }

    /// The position of byte offset `offset` of `text` (clamped to the text).
    pub fn at(origin: &str, text: &str, offset: usize) -> Self {
        let mut offset = offset.min(text.len());
        while !text.is_char_boundary(offset) {
            offset -= 1;
        }
        let before = &text[..offset];
        let line = before.matches('\n').count() + 1;
        let line_start = before.rfind('\n').map_or(0, |k| k + 1);
        let column = text[line_start..offset].chars().count() + 1;
        let narrow = |n: usize| u32::try_from(n).unwrap_or(u32::MAX);
        Self {
            origin: origin.to_string(),
            line_column: Some((narrow(line), narrow(column))),
        }
    }

    /// The line, if known.
    pub fn line(&self) -> Option<u32> {
        self.line_column.map(|(l, _)| l)
    }
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // NOTE: a file name may hold control characters (a newline): escape them, so that a
        // message stays one line.
        for c in self.origin.chars() {
            if c.is_control() {
                write!(f, "{}", c.escape_debug())?;
            } else {
                write!(f, "{c}")?;
            }
        }
        match self.line_column {
            Some((l, c)) => write!(f, ":{l}:{c}"),
            None => Ok(()),
        }
    }
}

/// "at line 3, column 8" (or "elsewhere in the file").
struct Position(Option<(u32, u32)>);

impl fmt::Display for Position {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.0 {
            Some((l, c)) => write!(f, "at line {l}, column {c}"),
            None => f.write_str("elsewhere"),
        }
    }
}

/// A mechanism file that cannot be used. Every variant renders as one line
/// `FILE[:LINE:COLUMN]: what is wrong, and what was expected`.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum FileError {
    /// The file is larger than [`super::MAX_FILE_BYTES`].
    #[error("{at}: the file has {bytes} bytes; a mechanism file may have at most {limit} bytes")]
    TooLarge {
        /// The file.
        at: Location,
        /// Its size.
        bytes: usize,
        /// The limit.
        limit: usize,
    },
    /// The file is not UTF-8 text.
    #[error("{at}: the file is not UTF-8 text (invalid byte sequence here)")]
    NotText {
        /// Where the first invalid byte is.
        at: Location,
    },
    /// Unparsable TOML.
    #[error("{at}: not valid TOML: {message}")]
    Syntax {
        /// Where the parser stopped.
        at: Location,
        /// The parser's message.
        message: String,
    },
    /// Valid TOML that does not have the shape of a mechanism file: an unknown key, a value of
    /// the wrong type, a table where a value belongs.
    #[error("{at}: {message}{context}")]
    Schema {
        /// Where.
        at: Location,
        /// What is wrong and what was expected.
        message: String,
        /// " (in body 'bar1')" or empty.
        context: String,
    },
    /// A required key is missing.
    #[error("{at}: missing key '{key}'{context}: {expected}")]
    MissingKey {
        /// The table that lacks it.
        at: Location,
        /// Its full name, e.g. "drive.angle" or "mass".
        key: String,
        /// " of body 'bar1'" or empty.
        context: String,
        /// What it holds.
        expected: &'static str,
    },
    /// A list with the wrong length.
    #[error("{at}: '{key}'{context} has {found} {items}; expected {expected}")]
    Length {
        /// Where.
        at: Location,
        /// The key.
        key: &'static str,
        /// " of body 'bar1'" or empty.
        context: String,
        /// How many were given.
        found: usize,
        /// "numbers" or "names".
        items: &'static str,
        /// What was expected.
        expected: &'static str,
    },
    /// A name that is not `[A-Za-z_][A-Za-z0-9_]*`.
    #[error(
        "{at}: invalid {what} name {name:?}: expected a letter or '_' followed by letters, digits or '_'"
    )]
    InvalidName {
        /// Where.
        at: Location,
        /// "mechanism", "body" or "joint".
        what: &'static str,
        /// The name given.
        name: String,
    },
    /// Two bodies or joints with one name.
    #[error(
        "{at}: {what} name '{name}' is used twice (first by the {first_what} {first}); names of bodies and joints are unique", first = Position(*first)
    )]
    DuplicateName {
        /// The second use.
        at: Location,
        /// "body" or "joint".
        what: &'static str,
        /// The name.
        name: String,
        /// "body" or "joint": the first use.
        first_what: &'static str,
        /// Line and column of the first use, when known.
        first: Option<(u32, u32)>,
    },
    /// A name that refers to no body or joint of the file.
    #[error("{at}: {key} names {what} '{name}', but the file has no {what} of that name")]
    UnknownName {
        /// Where.
        at: Location,
        /// The key, e.g. "fixed", "drive.joint", "bodies of joint 'A'".
        key: String,
        /// "body" or "joint".
        what: &'static str,
        /// The name given.
        name: String,
    },
    /// A joint between a body and itself.
    #[error(
        "{at}: joint '{joint}' joins body '{body}' to itself; a joint joins two different bodies"
    )]
    SameBody {
        /// Where.
        at: Location,
        /// The joint.
        joint: String,
        /// The body.
        body: String,
    },
    /// A joint axis of zero length.
    #[error("{at}: the axis of joint '{joint}' is zero; expected a direction of any length > 0")]
    ZeroAxis {
        /// Where.
        at: Location,
        /// The joint.
        joint: String,
    },
    /// A number that is `nan` or `±inf`.
    #[error("{at}: {key}{context} is {value}; every number must be finite")]
    NonFinite {
        /// Where.
        at: Location,
        /// The key.
        key: String,
        /// " of body 'bar1'" or empty.
        context: String,
        /// The value.
        value: f64,
    },
    /// A number larger in magnitude than [`super::MAX_MAGNITUDE`].
    #[error(
        "{at}: {key}{context} = {value:e} is out of range: every number must be at most {limit:e} in magnitude"
    )]
    Magnitude {
        /// Where.
        at: Location,
        /// The key.
        key: String,
        /// " of body 'bar1'" or empty.
        context: String,
        /// The value.
        value: f64,
        /// The limit.
        limit: f64,
    },
    /// A moving body with a mass that is not positive (or a fixed body with a negative one).
    #[error("{at}: body '{body}' has mass {mass} kg; expected {expected}")]
    Mass {
        /// Where.
        at: Location,
        /// The body.
        body: String,
        /// The mass.
        mass: f64,
        /// "> 0" or ">= 0 (the fixed body)".
        expected: &'static str,
    },
    /// An inertia tensor that is not positive semi-definite.
    #[error(
        "{at}: the inertia of body '{body}' is not positive semi-definite (eigenvalue {eigenvalue:e} kg·m²); expected [I_xx, I_yy, I_zz, I_xy, I_yz, I_zx] of a symmetric positive semi-definite tensor about the centre of mass"
    )]
    Inertia {
        /// Where.
        at: Location,
        /// The body.
        body: String,
        /// The most negative eigenvalue.
        eigenvalue: f64,
    },
    /// An inertia tensor whose principal moments violate the triangle inequality: each
    /// principal moment is the sum of two of the three second moments of mass (`I_1 = ∫ y² + z²
    /// dm`, …), so `I_1 + I_2 ≥ I_3` for every rigid body.
    #[error(
        "{at}: the inertia of body '{body}' has principal moments [{}, {}, {}] kg·m², which violate the triangle inequality ({} + {} < {}): no rigid body has them; expected I_1 + I_2 >= I_3 for the principal moments I_1 <= I_2 <= I_3",
        moments[0], moments[1], moments[2], moments[0], moments[1], moments[2]
    )]
    Triangle {
        /// Where.
        at: Location,
        /// The body.
        body: String,
        /// The principal moments, ascending.
        moments: [f64; 3],
    },
    /// An inertia tensor (in a value made in code) that is not symmetric.
    #[error("{at}: the inertia of body '{body}' is not symmetric")]
    Asymmetric {
        /// Where.
        at: Location,
        /// The body.
        body: String,
    },
    /// A body with no chain of joints to the fixed body.
    #[error(
        "{at}: body '{body}' is not connected to the fixed body '{fixed}' by any chain of joints"
    )]
    Disconnected {
        /// Where.
        at: Location,
        /// The body.
        body: String,
        /// The fixed body.
        fixed: String,
    },
    /// `min < angle < max` does not hold.
    #[error(
        "{at}: drive.min < drive.angle < drive.max does not hold: min = {min}, angle = {angle}, max = {max} (rad)"
    )]
    DriveRange {
        /// Where.
        at: Location,
        /// `drive.min`.
        min: f64,
        /// `drive.angle`.
        angle: f64,
        /// `drive.max`.
        max: f64,
    },
    /// A `[scenario]` value out of its range.
    #[error("{at}: scenario.{key} = {value}: {expected}")]
    Scenario {
        /// Where.
        at: Location,
        /// "to" or "duration".
        key: &'static str,
        /// The value.
        value: f64,
        /// What is admissible.
        expected: String,
    },
    /// More bodies or joints than the limits allow.
    #[error(
        "{at}: the file has {count} {what}; a mechanism file may have at most {limit} (and at least {least})"
    )]
    Count {
        /// The file.
        at: Location,
        /// "bodies" or "joints".
        what: &'static str,
        /// How many it has.
        count: usize,
        /// The limit.
        limit: usize,
        /// The least admissible count.
        least: usize,
    },
    /// The engine refused the mechanism (should not happen after validation).
    #[error("{at}: {message}")]
    Build {
        /// The file.
        at: Location,
        /// The engine's message.
        message: String,
    },
    /// The engine cannot place the mechanism at a drive angle (a closure failure).
    #[error("{at}: cannot place the mechanism at drive angle q = {q} rad: {message}")]
    Placement {
        /// The file.
        at: Location,
        /// The drive angle.
        q: f64,
        /// The engine's message (it names the loop and the residual).
        message: String,
    },
    /// The mechanism's DOF at the described configuration is not 1 (motion and packaging need 1).
    #[error("{at}: the mechanism has DOF {dof} at the described configuration (drive.angle = {q} rad{singular}): screw constraint rank {rank} of {joints} joints, {redundant} redundant constraints of {rows}; motion and packaging need DOF 1 (see 'screwfmu mobility')", dof = report.dof, q = report.q, rank = report.rank, joints = report.joints, redundant = report.redundant, rows = report.rows, singular = if report.singular { ", a singular configuration" } else { "" })]
    Dof {
        /// The file.
        at: Location,
        /// The mobility report at the described configuration.
        report: Box<MobilityReport>,
    },
}
