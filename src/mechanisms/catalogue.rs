//! The mechanisms that can be served as FMUs, as data: a [`Mechanism`] says everything the
//! simulation, the variable table, the model description, the CLI and the packaging need about
//! one mechanism — its identity, its parameters (declared once with [`crate::parameters!`]),
//! how to build the engine's [`Model`] from their values, its bodies, its drive, its default
//! scenario and experiment, its deployment measures and its end stops in torque-driven mode.
//! Nothing downstream matches on which mechanism it is.
//!
//! # Where mechanisms come from
//! - The built-ins, registered in [`MechanismKind`]: each is one file of [`super`] (parameters,
//!   builder, and a `catalogue` function returning its [`Mechanism`]) plus one arm in
//!   [`MechanismKind::mechanism`].
//! - A user's mechanism file (SPEC §5), through [`Mechanism::from_file`]: an [`Assembly`]
//!   placed by loop closure, parameters `g[1..3]`, no deployment measures.

use super::assembly::Assembly;
use super::file::{self, MechanismFile};
use super::params::{ParamSpec, Parameters};
use super::{double_hoop, sle3};
use crate::kinematics::{self, Evaluator};
use crate::model::{BuildError, Model, Placement};
use nalgebra::Vector3;
use std::fmt;
use std::sync::Arc;

/// The built-in mechanisms (the registry: one arm each in [`MechanismKind::mechanism`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum MechanismKind {
    /// The triple-SLE unit (SPEC §1), `TripleSLE.fmu`.
    TripleSle,
    /// The double-hoop truss with `n` sides (SPEC §2), `DoubleHoopTruss.fmu`; N is fixed when
    /// the FMU is packaged.
    DoubleHoop {
        /// Number of sides N (≥ 3).
        n: u32,
    },
}

/// N of the double hoop when the packager is not told otherwise (SPEC §3).
pub const DEFAULT_HOOP_SIDES: u32 = 12;

impl MechanismKind {
    /// Every built-in mechanism with its default packaging options.
    pub const ALL: [MechanismKind; 2] = [
        MechanismKind::TripleSle,
        MechanismKind::DoubleHoop {
            n: DEFAULT_HOOP_SIDES,
        },
    ];

    /// The built-in mechanism with this model identifier (the FMU's file stem), default options.
    pub fn from_model_identifier(id: &str) -> Option<Self> {
        Self::ALL
            .into_iter()
            .find(|k| k.mechanism().model_identifier == id)
    }

    /// The table entry of this mechanism.
    pub fn mechanism(self) -> Mechanism {
        let mut m = match self {
            MechanismKind::TripleSle => sle3::catalogue(),
            MechanismKind::DoubleHoop { n } => double_hoop::catalogue(n),
        };
        m.source = Source::BuiltIn(self);
        m
    }
}

/// Where a [`Mechanism`] comes from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Source {
    /// A built-in mechanism.
    BuiltIn(MechanismKind),
    /// A mechanism file; `digest` identifies its content (it enters the model description, so
    /// the FMU's GUID covers the file).
    File {
        /// Content digest of the file.
        digest: String,
    },
}

/// One deployment measure output (SPEC §4), in metres.
#[derive(Clone, Copy, Debug)]
pub struct Measure {
    /// Variable name, e.g. `triangle.side`.
    pub name: &'static str,
    /// Description.
    pub description: &'static str,
    /// Its value (m) from a placement of the mechanism.
    pub eval: fn(&Placement) -> f64,
}

/// The deployment end stop in torque-driven mode.
#[derive(Clone, Debug, PartialEq)]
pub enum DeployedStop {
    /// A torque-driven setting of its own (`beta_max` of the triple-SLE, `angle_max` of a
    /// mechanism file), integrated in the drive angle.
    Setting {
        /// Variable name.
        name: String,
        /// Default (rad).
        default: f64,
        /// Declared upper limit (rad).
        max: f64,
        /// The admissible values in words, e.g. "(0, pi/2)".
        range: String,
        /// Description.
        description: String,
    },
    /// A design parameter at which the mechanism is singular and locks (the double hoop's
    /// `phi`), integrated in `σ = √(q_d − q)` ([`crate::dynamics::forward::Coordinate`]).
    Parameter {
        /// The parameter's name in [`Mechanism::params`].
        name: String,
    },
}

/// The end stops of torque-driven mode.
#[derive(Clone, Debug, PartialEq)]
pub struct StopDecl {
    /// Default of `angle_min`, the folded stop (rad).
    pub folded_default: f64,
    /// Description of `angle_min`.
    pub folded_description: String,
    /// The deployment stop.
    pub deployed: DeployedStop,
}

/// The engine's model of a mechanism and how a simulation brings its workspace to an angle.
pub struct Built {
    /// The model.
    pub model: Model,
    /// The general screw solve ([`kinematics::GeneralPath`]) or the mechanism's fast path.
    pub evaluator: Box<dyn Evaluator>,
}

/// The builder of a [`Mechanism`]: parameter values in [`Mechanism::params`] order to model.
type Builder = dyn Fn(&[f64]) -> Result<Built, BuildError> + Send + Sync;

/// A mechanism as the rest of the project needs it (see the module docs).
#[derive(Clone)]
pub struct Mechanism {
    /// Where it comes from.
    pub source: Source,
    /// The FMU's `modelIdentifier` and file stem.
    pub model_identifier: String,
    /// One-line description.
    pub description: String,
    /// The design parameters, in the order [`Mechanism::build`] takes their values.
    pub params: Vec<ParamSpec>,
    /// Body names in the model's body order.
    pub body_names: Vec<String>,
    /// Index of the fixed body (the base) in `body_names`.
    pub fixed_body: usize,
    /// Name of the drive angle in words ("beta", "theta", "q").
    pub drive_symbol: String,
    /// Declared limits `(min, max)` (rad) of `angle_in` and `angle_start`, true for every
    /// parameter value; the engine checks the actual range.
    pub drive_limits: (f64, f64),
    /// The admissible drive angles in words (documentation).
    pub drive_range_doc: String,
    /// Default experiment: start time (s).
    pub start_time: f64,
    /// Default experiment: stop time (s).
    pub stop_time: f64,
    /// Default experiment: communication step (s).
    pub step_size: f64,
    /// The default scenario `t ↦ (q, q̇, q̈)` (rad, rad/s, rad/s²).
    pub scenario: Arc<dyn Fn(f64) -> (f64, f64, f64) + Send + Sync>,
    /// An ASCII sketch of the mechanism (documentation).
    pub sketch: String,
    /// The deployment measures (SPEC §4 outputs).
    pub measures: Vec<Measure>,
    /// The end stops of torque-driven mode.
    pub stops: StopDecl,
    builder: Arc<Builder>,
}

impl fmt::Debug for Mechanism {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Mechanism")
            .field("source", &self.source)
            .field("model_identifier", &self.model_identifier)
            .field("params", &self.params)
            .field("bodies", &self.body_names.len())
            .finish_non_exhaustive()
    }
}

/// The parts of a [`Mechanism`] that are plain data, for [`Mechanism::new`].
pub struct MechanismDecl {
    /// See [`Mechanism::model_identifier`].
    pub model_identifier: String,
    /// See [`Mechanism::description`].
    pub description: String,
    /// See [`Mechanism::params`].
    pub params: Vec<ParamSpec>,
    /// See [`Mechanism::body_names`].
    pub body_names: Vec<String>,
    /// See [`Mechanism::fixed_body`].
    pub fixed_body: usize,
    /// See [`Mechanism::drive_symbol`].
    pub drive_symbol: String,
    /// See [`Mechanism::drive_limits`].
    pub drive_limits: (f64, f64),
    /// See [`Mechanism::drive_range_doc`].
    pub drive_range_doc: String,
    /// Default experiment `(start, stop, step)` (s).
    pub experiment: (f64, f64, f64),
    /// See [`Mechanism::sketch`].
    pub sketch: String,
    /// See [`Mechanism::measures`].
    pub measures: Vec<Measure>,
    /// See [`Mechanism::stops`].
    pub stops: StopDecl,
}

impl Mechanism {
    /// A mechanism from its declaration, its default scenario and its builder.
    pub fn new(
        decl: MechanismDecl,
        scenario: impl Fn(f64) -> (f64, f64, f64) + Send + Sync + 'static,
        builder: impl Fn(&[f64]) -> Result<Built, BuildError> + Send + Sync + 'static,
    ) -> Self {
        let (start_time, stop_time, step_size) = decl.experiment;
        Self {
            source: Source::File {
                digest: String::new(),
            },
            model_identifier: decl.model_identifier,
            description: decl.description,
            params: decl.params,
            body_names: decl.body_names,
            fixed_body: decl.fixed_body,
            drive_symbol: decl.drive_symbol,
            drive_limits: decl.drive_limits,
            drive_range_doc: decl.drive_range_doc,
            start_time,
            stop_time,
            step_size,
            scenario: Arc::new(scenario),
            sketch: decl.sketch,
            measures: decl.measures,
            stops: decl.stops,
            builder: Arc::new(builder),
        }
    }

    /// The built-in kind, if it is one.
    pub fn kind(&self) -> Option<MechanismKind> {
        match self.source {
            Source::BuiltIn(k) => Some(k),
            Source::File { .. } => None,
        }
    }

    /// The default parameter values, in [`Mechanism::params`] order.
    pub fn default_values(&self) -> Vec<f64> {
        self.params.iter().map(|p| p.default).collect()
    }

    /// Index in [`Mechanism::params`] of the parameter named `name`.
    pub fn param_index(&self, name: &str) -> Option<usize> {
        self.params.iter().position(|p| p.name == name)
    }

    /// Builds the engine's model from parameter values in [`Mechanism::params`] order.
    pub fn build(&self, values: &[f64]) -> Result<Model, BuildError> {
        self.build_with_evaluator(values).map(|b| b.model)
    }

    /// Builds the engine's model and its evaluator from parameter values in
    /// [`Mechanism::params`] order.
    pub fn build_with_evaluator(&self, values: &[f64]) -> Result<Built, BuildError> {
        if values.len() != self.params.len() {
            return Err(BuildError::Parameter {
                name: "parameter values",
                value: values.len() as f64,
                reason: format!("expected {} values", self.params.len()),
            });
        }
        (self.builder)(values)
    }

    /// A user's mechanism from the bytes of its file, as the FMU's binary reads it from
    /// `resources/` and the packaging from disk: parsed ([`file::parse_bytes`], errors naming
    /// `origin`), checked for motion ([`MechanismFile::build_for_motion`]: DOF 1 at the described
    /// configuration) and made a mechanism with the digest of exactly these bytes.
    pub fn from_file_bytes(bytes: &[u8], origin: &str) -> Result<Self, file::FileError> {
        let f = file::parse_bytes(bytes, origin)?;
        let model = f.build_for_motion()?;
        Ok(Self::from_file(&f, model, content_digest(bytes)))
    }

    /// A user's mechanism (SPEC §5) from its checked file: the assembly placed by loop closure,
    /// parameters `g[1..3]` (starting at the file's gravity), the default scenario the file's
    /// (its default experiment stops one communication step early when the scenario ends at an
    /// end of the drive range, which is not an admissible configuration), no deployment
    /// measures. `digest` identifies the file's content ([`content_digest`]); it enters the
    /// description, so the FMU's GUID covers the file. `model` is the file's model
    /// ([`MechanismFile::build_for_motion`]): the continuation that places it ran once, and every
    /// build of the mechanism is a clone (sharing its anchors) with the gravity of the values,
    /// the only parameter (the placement does not depend on it).
    pub fn from_file(file: &MechanismFile, model: Model, digest: String) -> Self {
        let a = file.assembly();
        let scenario = *file.scenario();
        let from = a.drive_angle;
        let (min, max) = (a.min, a.max);
        let params = FileParams { g: a.gravity }.specs_with_defaults();
        let step = scenario.duration / FILE_EXPERIMENT_STEPS as f64;
        let stop = if file.ends_at_stop() {
            scenario.duration - step
        } else {
            scenario.duration
        };
        let drive = a
            .joints
            .get(a.drive.index())
            .map_or("?", |j| j.name.as_str());
        let decl = MechanismDecl {
            model_identifier: a.name.clone(),
            description: format!(
                "{} from a mechanism file ({} bodies, {} revolute joints, drive {drive}; file \
                 digest {digest}), motion-driven (inverse dynamics) or torque-driven (forward dynamics) by \
                 screw theory",
                a.name,
                a.bodies.len(),
                a.joints.len(),
            ),
            params,
            body_names: a.bodies.iter().map(|b| b.name.clone()).collect(),
            fixed_body: a.fixed.index(),
            drive_symbol: "q".into(),
            drive_limits: (min, max),
            drive_range_doc: format!("[{min}, {max}] rad (the ends are the end stops)"),
            experiment: (0.0, stop, step),
            sketch: assembly_sketch(a),
            measures: Vec::new(),
            stops: StopDecl {
                folded_default: min,
                folded_description: format!(
                    "Folded end stop of the drive angle (rebounds with restitution), in [{min}, \
                     angle_max) (driveMode = 1)"
                ),
                deployed: DeployedStop::Setting {
                    name: "angle_max".into(),
                    default: max,
                    max,
                    range: format!("({min}, {max}]"),
                    description: format!(
                        "Deployment end stop of the drive angle (latch or rebound per stopMode), \
                         in (angle_min, {max}] (driveMode = 1)"
                    ),
                },
            },
        };
        // A mechanism whose joint angles are linear in the drive (the triple-SLE written as a
        // file) is evaluated without solving its loop equations for the rates, as the built-in.
        let rates = kinematics::closure::constant_rates(&model);
        let model = Arc::new(model);
        let mut m = Self::new(
            decl,
            move |t| file::cycloid(from, scenario.to, scenario.duration, t),
            move |values| {
                let mut model = (*model).clone();
                model.gravity = FileParams::default()
                    .with_values(values)
                    .map_err(|e| BuildError::Parameter {
                        name: "g",
                        value: values.len() as f64,
                        reason: e.to_string(),
                    })?
                    .g;
                if let Some(&g) = model.gravity.iter().find(|g| !g.is_finite()) {
                    return Err(BuildError::Parameter {
                        name: "g",
                        value: g,
                        reason: "must be finite".into(),
                    });
                }
                let evaluator: Box<dyn kinematics::Evaluator> = match &rates {
                    Some(r) => Box::new(kinematics::ConstantRates::new(r.clone())),
                    None => Box::new(kinematics::GeneralPath),
                };
                Ok(Built { model, evaluator })
            },
        );
        m.source = Source::File { digest };
        m
    }
}

/// Communication steps of a mechanism file's default experiment.
pub const FILE_EXPERIMENT_STEPS: usize = 100;

/// A content digest of a file: its 128-bit FNV-1a hash (two 64-bit FNV-1a with different
/// offsets, as the GUID of a description) in hexadecimal.
pub fn content_digest(bytes: &[u8]) -> String {
    format!("{:032x}", fnv1a_128(bytes))
}

pub use crate::fnv::fnv1a_128;

crate::parameters! {
    /// The parameters of a mechanism file's FMU (SPEC §5): gravity, starting at the file's.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct FileParams {
        /// Gravity
        pub g: Vector3<f64> = Vector3::zeros() => ("g", "m/s2", None, None, Gravity),
    }
}

/// A text sketch of an assembly for its documentation: its bodies and joints.
fn assembly_sketch(a: &Assembly) -> String {
    let mut s = String::new();
    let name = |b: crate::graph::BodyId| {
        a.bodies
            .get(b.index())
            .map_or("?", |b| b.name.as_str())
            .to_string()
    };
    s.push_str(&format!(
        "  {} bodies (fixed: {}), {} revolute joints (drive: {}), drive angle {} rad as described\n",
        a.bodies.len(),
        name(a.fixed),
        a.joints.len(),
        a.joints.get(a.drive.index()).map_or("?", |j| j.name.as_str()),
        a.drive_angle
    ));
    for j in &a.joints {
        s.push_str(&format!(
            "  joint {:<12} {} -> {}\n",
            j.name,
            name(j.parent),
            name(j.child)
        ));
    }
    s
}
