//! The glue between the pure engine and the FMI layer: the mechanism table and a [`Simulation`]
//! that evaluates every output of a mechanism at one motion state `(q, q̇, q̈)`.
//!
//! Nothing here knows FMI (no C types, no status codes, no logging): [`crate::variables`] names
//! what this module computes, and [`crate::fmi2`] serves it through the C ABI.
//!
//! # The mechanism table
//! [`MechanismKind`] lists the mechanisms that can be packaged as FMUs. Each gives a
//! [`Mechanism`]: its `modelIdentifier`, its parameters (SPEC names, units, defaults, limits),
//! how to build the engine's [`Model`] from parameter values, its body names and its default
//! scenario. Adding the double hoop is one more variant of [`MechanismKind`] with its arms in
//! [`MechanismKind::mechanism`] and [`Mechanism::build_with_evaluator`], and one more
//! [`Evaluator`] (its fast path); the variable table, the description, the FMI layer and the
//! packaging follow from the table entry.
//!
//! # Outputs
//! [`Simulation::evaluate`] fills a flat slice laid out as [`OutputLayout`] describes: the drive
//! quantities first (angle, speed, accel, torque, kinetic and potential energy), then for every
//! body, in the model's body order, [`BODY_QUANTITIES`] (position, orientation, velocity, omega,
//! acceleration, alpha). All of them are in the world frame W (the fixed base's frame, SPEC §4),
//! SI units:
//! - `position` (m): the body's centre of mass;
//! - `orientation` (1): the unit quaternion `(w, x, y, z)` of the body's centre-of-mass frame in W,
//!   sign chosen so that `w ≥ 0`;
//! - `velocity` (m/s) and `acceleration` (m/s²): of the centre of mass;
//! - `omega` (rad/s) and `alpha` (rad/s²): the body's angular velocity and acceleration.
//!
//! Then the coupling block of SPEC §4 ([`COUPLING_QUANTITIES`] and the mechanism's two
//! deployment measures): base wrench, mass properties and their rates, momenta, in the base
//! frame B. On a moving base ([`Simulation::evaluate_moving`]) the kinematic outputs are
//! relative to B, and the torque and the base wrench include the base's inertial loads.
//!
//! ```
//! use screwfmu::sim::{MechanismKind, Simulation};
//! let mech = MechanismKind::TripleSle.mechanism();
//! let mut sim = Simulation::new(&mech, &mech.default_values(), 0.5).unwrap();
//! let mut out = vec![0.0; sim.layout().len()];
//! sim.evaluate(0.5, 0.1, 0.0, &mut out).unwrap();
//! assert_eq!(out[0], 0.5); // the angle output is the drive angle
//! assert_eq!(sim.dof(), 1);
//! ```

use crate::dynamics;
use crate::dynamics::base::{self, BaseMotion, CouplingSums, MassProperties};
use crate::dynamics::forward::{
    self, Coordinate, DriveInputs, DriveModel, EndStops, Event, ForwardConfig, ForwardError,
    ForwardState, StopMode,
};
use crate::dynamics::integrate::Tolerances;
use crate::graph::BodyId;
use crate::kinematics::{self, KinematicsError, MobilityReport};
use crate::mechanisms::double_hoop::{
    self, DoubleHoopParams, Part, fast::FastPath, fast::MotionError,
};
use crate::mechanisms::sle3;
use crate::model::{BuildError, Data, Model, Placement};
use crate::screw::Wrench;
use nalgebra::Vector3;

/// What a parameter influences, so that the model structure can state exact dependencies.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ParamClass {
    /// Sizes that change the placement (and so everything).
    Geometry,
    /// Sizes that change only the inertia tensors (not masses or placements).
    Section,
    /// Masses (change energies and torque, not kinematics).
    Mass,
    /// Gravity (changes potential energy and torque only).
    Gravity,
}

/// One design parameter of a mechanism.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamSpec {
    /// SPEC name, e.g. `l` or `g[3]`.
    pub name: &'static str,
    /// SI unit, as declared in the model description (`m`, `kg`, `m/s2`, `rad`).
    pub unit: &'static str,
    /// Default value (SI).
    pub default: f64,
    /// Inclusive lower limit declared to importers, if any (the builder may exclude it).
    pub min: Option<f64>,
    /// Inclusive upper limit declared to importers, if any.
    pub max: Option<f64>,
    /// One-line description.
    pub description: &'static str,
    /// What it influences.
    pub class: ParamClass,
}

/// The mechanisms that can be served as FMUs.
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

impl MechanismKind {
    /// Every mechanism with its default packaging options.
    pub const ALL: [MechanismKind; 2] = [
        MechanismKind::TripleSle,
        MechanismKind::DoubleHoop {
            n: DEFAULT_HOOP_SIDES,
        },
    ];

    /// The mechanism selected by a model identifier (the FMU's file stem).
    pub fn from_model_identifier(id: &str) -> Option<Self> {
        Self::ALL
            .into_iter()
            .find(|k| k.mechanism().model_identifier == id)
    }

    /// The table entry of this mechanism.
    pub fn mechanism(self) -> Mechanism {
        match self {
            MechanismKind::TripleSle => Mechanism {
                kind: self,
                model_identifier: "TripleSLE",
                description: "Triple scissor-like-element deployable unit (Sun et al. 2014), \
                              motion-driven inverse dynamics by screw theory",
                params: SLE3_PARAMS.to_vec(),
                body_names: sle3::BODY_NAMES.iter().map(|s| s.to_string()).collect(),
                fixed_body: 0,
                drive_symbol: "beta",
                drive_limits: (0.0, std::f64::consts::FRAC_PI_2),
                drive_range_doc: "(0, pi/2) rad",
                start_time: 0.0,
                stop_time: sle3::DEFAULT_STOP_TIME,
                step_size: 0.01,
                scenario: sle3::default_scenario,
                sketch: SLE3_SKETCH,
                measures: [
                    (
                        "triangle.side",
                        "Side of the equilateral triangle of hub centres, 2 l1 + 2 l sin(beta)",
                    ),
                    (
                        "triangle.height",
                        "Height between the bottom and the top hubs, 2 l cos(beta)",
                    ),
                ],
                measure: sle3::triangle,
            },
            MechanismKind::DoubleHoop { n } => {
                let p = DoubleHoopParams {
                    sides: n as usize,
                    ..DoubleHoopParams::default()
                };
                // The body names are the builder's (18 per sector); an invalid N has none and
                // fails at build time with the builder's message.
                let body_names = double_hoop::build(&p)
                    .map(|m| m.bodies.iter().map(|b| b.name.clone()).collect())
                    .unwrap_or_default();
                Mechanism {
                    kind: self,
                    model_identifier: "DoubleHoopTruss",
                    description: "Overconstrained scissors double-hoop truss deployable antenna \
                                  mechanism, motion-driven inverse dynamics by screw theory",
                    params: HOOP_PARAMS.to_vec(),
                    body_names,
                    fixed_body: 3,
                    drive_symbol: "theta",
                    // Declared limits of angle_in: (0, pi) holds for every phi; the engine checks
                    // the actual (0, phi].
                    drive_limits: (0.0, std::f64::consts::PI),
                    drive_range_doc: "(0, phi] rad, at phi only at rest",
                    start_time: 0.0,
                    stop_time: double_hoop::DEFAULT_STOP_TIME,
                    step_size: 1.0,
                    scenario: double_hoop::default_scenario,
                    sketch: HOOP_SKETCH,
                    measures: [
                        (
                            "aperture.diameter",
                            "Aperture diameter: diameter 2 R_out of the circle through the outer \
                             node centres",
                        ),
                        (
                            "aperture.height",
                            "Height of the hoop: outer top node above outer bottom node, \
                             2 L cos(theta/2)",
                        ),
                    ],
                    measure: double_hoop::aperture,
                }
            }
        }
    }
}

/// N of the double hoop when the packager is not told otherwise (SPEC §3).
pub const DEFAULT_HOOP_SIDES: u32 = 12;

/// A mechanism as the FMI layer needs it (see the module docs).
#[derive(Clone, Debug)]
pub struct Mechanism {
    /// Which mechanism.
    pub kind: MechanismKind,
    /// The FMU's `modelIdentifier` and file stem.
    pub model_identifier: &'static str,
    /// One-line description.
    pub description: &'static str,
    /// The design parameters, in the order [`Mechanism::build`] takes their values.
    pub params: Vec<ParamSpec>,
    /// Body names in the model's body order.
    pub body_names: Vec<String>,
    /// Index of the fixed body (the base) in `body_names`.
    pub fixed_body: usize,
    /// Name of the drive angle in words ("beta", "theta").
    pub drive_symbol: &'static str,
    /// Declared limits `(min, max)` (rad) of `angle_in` and `angle_start`, true for every
    /// parameter value; the engine checks the actual range.
    pub drive_limits: (f64, f64),
    /// The admissible drive angles in words (documentation).
    pub drive_range_doc: &'static str,
    /// Default experiment: start time (s).
    pub start_time: f64,
    /// Default experiment: stop time (s).
    pub stop_time: f64,
    /// Default experiment: communication step (s).
    pub step_size: f64,
    /// The default scenario `t ↦ (q, q̇, q̈)` (rad, rad/s, rad/s²).
    pub scenario: fn(f64) -> (f64, f64, f64),
    /// An ASCII sketch of the mechanism (documentation).
    pub sketch: &'static str,
    /// The two deployment measures (SPEC §4 outputs): name and description.
    pub measures: [(&'static str, &'static str); 2],
    /// Computes the deployment measures (m) from a placement of the mechanism.
    pub measure: fn(&Placement) -> (f64, f64),
}

impl Mechanism {
    /// The default parameter values, in [`Mechanism::params`] order.
    pub fn default_values(&self) -> Vec<f64> {
        self.params.iter().map(|p| p.default).collect()
    }

    /// Builds the engine's model from parameter values in [`Mechanism::params`] order.
    pub fn build(&self, values: &[f64]) -> Result<Model, SimError> {
        self.build_with_evaluator(values).map(|(m, _)| m)
    }

    /// Builds the model and the evaluator a [`Simulation`] uses for it.
    pub fn build_with_evaluator(&self, values: &[f64]) -> Result<(Model, Evaluator), SimError> {
        if values.len() != self.params.len() {
            return Err(SimError::ParameterCount {
                expected: self.params.len(),
                got: values.len(),
            });
        }
        match self.kind {
            MechanismKind::TripleSle => {
                let v = |k: usize| values.get(k).copied().unwrap_or(f64::NAN);
                let p = sle3::TripleSleParams {
                    l: v(0),
                    l1: v(1),
                    b: v(2),
                    h: v(3),
                    m_link: v(4),
                    m_hub: v(5),
                    g: Vector3::new(v(6), v(7), v(8)),
                };
                Ok((sle3::build(&p)?, Evaluator::General))
            }
            MechanismKind::DoubleHoop { n } => {
                let v = |k: usize| values.get(k).copied().unwrap_or(f64::NAN);
                let p = DoubleHoopParams {
                    sides: n as usize,
                    big_l: v(0),
                    node_n: v(1),
                    phi: v(2),
                    lambda: v(3),
                    m_inner_node: v(4),
                    m_outer_node: v(5),
                    g: Vector3::new(v(6), v(7), v(8)),
                };
                let model = double_hoop::build(&p)?;
                let fast = FastPath::new(&p, Part::Hoop)?;
                Ok((model, Evaluator::DoubleHoop(Box::new(fast))))
            }
        }
    }
}

/// The torque-driven settings (driveMode = 1), in their storage order (see
/// [`ForwardSettings::values`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ForwardParam {
    /// Viscous damping at the drive joint (N·m·s/rad).
    Damping = 0,
    /// Coulomb friction torque at the drive joint (N·m).
    Coulomb = 1,
    /// Torsion spring stiffness (N·m/rad).
    SpringStiffness = 2,
    /// Torsion spring preload (N·m) at `spring_reference`.
    SpringPreload = 3,
    /// Angle of the spring's preload (rad).
    SpringReference = 4,
    /// Coefficient of restitution of the rebounds (1).
    Restitution = 5,
    /// Folded stop (rad).
    AngleMin = 6,
    /// Deployment stop of the triple-SLE (rad); the hoop's is φ.
    BetaMax = 7,
}

/// Number of [`ForwardParam`] values.
pub const FORWARD_PARAMS: usize = 8;

/// One torque-driven setting as the variable table declares it.
#[derive(Clone, Debug, PartialEq)]
pub struct ForwardParamSpec {
    /// Which setting.
    pub param: ForwardParam,
    /// Variable name.
    pub name: &'static str,
    /// SI unit (a unit of the variable table; "" for dimensionless).
    pub unit: &'static str,
    /// Default value (SI).
    pub default: f64,
    /// Declared minimum.
    pub min: Option<f64>,
    /// Declared maximum.
    pub max: Option<f64>,
    /// Description.
    pub description: &'static str,
}

/// Default of `beta_max` (rad): below the flat singular position π/2 and above the default
/// scenario's largest angle 1.1 − cos 2 = 1.516 rad, so that the motion-driven default scenario
/// replayed in torque mode does not reach the stop.
pub const DEFAULT_BETA_MAX: f64 = 1.55;

/// `stopMode` value: latch at the deployment stop.
pub const STOP_LATCH: i32 = 0;
/// `stopMode` value: rebound at the deployment stop with `restitution`.
pub const STOP_REBOUND: i32 = 1;

/// The bounds of the integrator tolerance taken from `fmi2SetupExperiment`: below 1e-14 the
/// local error test is below the rounding of the stages; above 1e-3 the end-stop location and
/// the energy balance are no longer meaningful.
pub const TOLERANCE_RANGE: (f64, f64) = (1e-14, 1e-3);

/// The torque-driven settings of one instance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForwardSettings {
    /// Values in [`ForwardParam`] order.
    pub values: [f64; FORWARD_PARAMS],
    /// `stopMode` ([`STOP_LATCH`] or [`STOP_REBOUND`]).
    pub stop_mode: i32,
    /// `fmi2SetupExperiment`'s tolerance, when defined.
    pub tolerance: Option<f64>,
}

impl ForwardSettings {
    /// The value of `p`.
    pub fn get(&self, p: ForwardParam) -> f64 {
        self.values.get(p as usize).copied().unwrap_or(f64::NAN)
    }
}

impl Mechanism {
    /// The torque-driven settings this mechanism declares (`beta_max` for the triple-SLE only).
    pub fn forward_params(&self) -> Vec<ForwardParamSpec> {
        use ForwardParam as F;
        let angle_min = match self.kind {
            MechanismKind::TripleSle => 0.05,
            MechanismKind::DoubleHoop { .. } => 1f64.to_radians(),
        };
        let mut v = vec![
            ForwardParamSpec {
                param: F::Damping,
                name: "damping",
                unit: "N.m.s/rad",
                default: 0.0,
                min: Some(0.0),
                max: None,
                description: "Viscous damping at the drive joint: torque -damping*speed \
                              (driveMode = 1)",
            },
            ForwardParamSpec {
                param: F::Coulomb,
                name: "coulomb",
                unit: "N.m",
                default: 0.0,
                min: Some(0.0),
                max: None,
                description: "Coulomb friction torque at the drive joint: -coulomb*sign(speed) \
                              while moving, sticking at rest while the other torques are within \
                              +-coulomb (driveMode = 1)",
            },
            ForwardParamSpec {
                param: F::SpringStiffness,
                name: "spring_stiffness",
                unit: "N.m/rad",
                default: 0.0,
                min: Some(0.0),
                max: None,
                description: "Torsion spring at the drive joint: torque spring_preload - \
                              spring_stiffness*(angle - spring_reference) (driveMode = 1)",
            },
            ForwardParamSpec {
                param: F::SpringPreload,
                name: "spring_preload",
                unit: "N.m",
                default: 0.0,
                min: None,
                max: None,
                description: "Torsion spring torque at spring_reference (driveMode = 1)",
            },
            ForwardParamSpec {
                param: F::SpringReference,
                name: "spring_reference",
                unit: "rad",
                default: 0.0,
                min: None,
                max: None,
                description: "Drive angle at which the spring torque is spring_preload \
                              (driveMode = 1)",
            },
            ForwardParamSpec {
                param: F::Restitution,
                name: "restitution",
                unit: "",
                default: 0.5,
                min: Some(0.0),
                max: Some(1.0),
                description: "Coefficient of restitution at the stops: the rate reverses, scaled \
                              by it (the deployment stop when stopMode = 1, the folded stop \
                              always)",
            },
            ForwardParamSpec {
                param: F::AngleMin,
                name: "angle_min",
                unit: "rad",
                default: angle_min,
                min: Some(0.0),
                max: Some(self.drive_limits.1),
                description: match self.kind {
                    MechanismKind::TripleSle => {
                        "Folded end stop of beta (rebounds with restitution), in (0, beta_max) \
                         (driveMode = 1)"
                    }
                    MechanismKind::DoubleHoop { .. } => {
                        "Folded end stop of theta (rebounds with restitution), in (0, phi) \
                         (driveMode = 1)"
                    }
                },
            },
        ];
        if self.kind == MechanismKind::TripleSle {
            v.push(ForwardParamSpec {
                param: F::BetaMax,
                name: "beta_max",
                unit: "rad",
                default: DEFAULT_BETA_MAX,
                min: Some(0.0),
                max: Some(std::f64::consts::FRAC_PI_2),
                description: "Deployment end stop of beta (latch or rebound per stopMode), \
                              < pi/2 (driveMode = 1)",
            });
        }
        v
    }

    /// Default torque-driven settings (no tolerance given).
    pub fn forward_defaults(&self) -> ForwardSettings {
        let mut values = [0.0; FORWARD_PARAMS];
        values[ForwardParam::BetaMax as usize] = DEFAULT_BETA_MAX;
        for p in self.forward_params() {
            if let Some(x) = values.get_mut(p.param as usize) {
                *x = p.default;
            }
        }
        ForwardSettings {
            values,
            stop_mode: STOP_LATCH,
            tolerance: None,
        }
    }

    /// The engine's forward-dynamics configuration for design parameters `params` and the
    /// torque-driven `settings`. The deployment stop is `beta_max` (triple-SLE, integrated in
    /// the angle) or φ (the hoop, integrated in σ = √(φ − θ), see
    /// [`Coordinate::SqrtToDeployed`]). The integrator's relative and absolute tolerances are both
    /// `fmi2SetupExperiment`'s tolerance when defined, clamped to [`TOLERANCE_RANGE`] (the
    /// absolute one in rad and rad/s, σ units for the hoop), else the engine's default 1e-10.
    pub fn forward_config(
        &self,
        params: &[f64],
        settings: &ForwardSettings,
    ) -> Result<ForwardConfig, SimError> {
        use ForwardParam as F;
        let bad = |name, value, reason| {
            Err(SimError::Setting {
                name,
                value,
                reason,
            })
        };
        for p in self.forward_params() {
            let x = settings.get(p.param);
            if !x.is_finite() {
                return bad(p.name, x, "must be finite");
            }
        }
        for (p, name) in [
            (F::Damping, "damping"),
            (F::Coulomb, "coulomb"),
            (F::SpringStiffness, "spring_stiffness"),
        ] {
            if settings.get(p) < 0.0 {
                return bad(name, settings.get(p), "must be >= 0");
            }
        }
        let e = settings.get(F::Restitution);
        if !(0.0..=1.0).contains(&e) {
            return bad("restitution", e, "must be in [0, 1]");
        }
        let (deployed, coordinate) = match self.kind {
            MechanismKind::TripleSle => {
                let b = settings.get(F::BetaMax);
                if !(b > 0.0 && b < std::f64::consts::FRAC_PI_2) {
                    return bad("beta_max", b, "must be in (0, pi/2)");
                }
                (b, Coordinate::Angle)
            }
            MechanismKind::DoubleHoop { .. } => (
                params.get(2).copied().unwrap_or(f64::NAN),
                Coordinate::SqrtToDeployed,
            ),
        };
        let folded = settings.get(F::AngleMin);
        if !(folded > 0.0 && folded < deployed) {
            return bad(
                "angle_min",
                folded,
                "must be > 0 and below the deployment stop (beta_max, or phi for the hoop)",
            );
        }
        let mode = match settings.stop_mode {
            STOP_LATCH => StopMode::Latch,
            STOP_REBOUND => StopMode::Rebound(e),
            m => return bad("stopMode", f64::from(m), "must be 0 (latch) or 1 (rebound)"),
        };
        let mut tol = Tolerances::default();
        if let Some(t) = settings.tolerance {
            let t = if t.is_finite() {
                t.clamp(TOLERANCE_RANGE.0, TOLERANCE_RANGE.1)
            } else {
                tol.rtol
            };
            tol.rtol = t;
            tol.atol = t;
        }
        Ok(ForwardConfig {
            drive: DriveModel {
                damping: settings.get(F::Damping),
                coulomb: settings.get(F::Coulomb),
                spring_stiffness: settings.get(F::SpringStiffness),
                spring_preload: settings.get(F::SpringPreload),
                spring_reference: settings.get(F::SpringReference),
            },
            stops: EndStops {
                folded,
                deployed,
                mode,
            },
            tol,
            max_steps: FORWARD_MAX_STEPS,
            coordinate,
        })
    }
}

/// Most internal integrator steps in one `fmi2DoStep` (bounds the work of a call; a 33-minute
/// hoop deployment in one step takes a few thousand).
pub const FORWARD_MAX_STEPS: u32 = 10_000_000;

/// Gravity's x and y components, the same in both mechanisms' tables (z differs in default).
const GRAVITY_X: ParamSpec = ParamSpec {
    name: "g[1]",
    unit: "m/s2",
    default: 0.0,
    min: None,
    max: None,
    description: "Gravity, x component in the world frame",
    class: ParamClass::Gravity,
};
/// See [`GRAVITY_X`].
const GRAVITY_Y: ParamSpec = ParamSpec {
    name: "g[2]",
    unit: "m/s2",
    default: 0.0,
    min: None,
    max: None,
    description: "Gravity, y component in the world frame",
    class: ParamClass::Gravity,
};

/// SPEC §1 parameters of the triple-SLE, in the order of [`sle3::TripleSleParams`] fields.
const SLE3_PARAMS: [ParamSpec; 9] = [
    ParamSpec {
        name: "l",
        unit: "m",
        default: 2.0,
        min: Some(0.0),
        max: None,
        description: "Half link length (a link is 2l between its end joints), > 0",
        class: ParamClass::Geometry,
    },
    ParamSpec {
        name: "l1",
        unit: "m",
        default: 0.1,
        min: Some(0.0),
        max: None,
        description: "Hub offset: hub centre to its joints along the side",
        class: ParamClass::Geometry,
    },
    ParamSpec {
        name: "b",
        unit: "m",
        default: 0.02,
        min: Some(0.0),
        max: None,
        description: "Link section width along the joint axis, > 0",
        class: ParamClass::Section,
    },
    ParamSpec {
        name: "h",
        unit: "m",
        default: 0.05,
        min: Some(0.0),
        max: None,
        description: "Link section height in the plane of the SLE, > 0",
        class: ParamClass::Section,
    },
    ParamSpec {
        name: "m_link",
        unit: "kg",
        default: 0.5,
        min: Some(0.0),
        max: None,
        description: "Mass of one link (uniform bar), > 0",
        class: ParamClass::Mass,
    },
    ParamSpec {
        name: "m_hub",
        unit: "kg",
        default: 0.025,
        min: Some(0.0),
        max: None,
        description: "Mass of one hub (point mass)",
        class: ParamClass::Mass,
    },
    GRAVITY_X,
    GRAVITY_Y,
    ParamSpec {
        name: "g[3]",
        unit: "m/s2",
        default: -9.8,
        min: None,
        max: None,
        description: "Gravity, z component in the world frame",
        class: ParamClass::Gravity,
    },
];

/// SPEC §2 parameters of the double hoop, in the order of [`DoubleHoopParams`] fields (N is
/// fixed by the packaging).
const HOOP_PARAMS: [ParamSpec; 9] = [
    ParamSpec {
        name: "L",
        unit: "m",
        default: 1.0,
        min: Some(0.0),
        max: None,
        description: "Half length of an outer scissors rod (a rod is 2L), > 0",
        class: ParamClass::Geometry,
    },
    ParamSpec {
        name: "n",
        unit: "m",
        default: 0.05,
        min: Some(0.0),
        max: None,
        description: "Outer node offset: node centre to its rod joints, > 0",
        class: ParamClass::Geometry,
    },
    ParamSpec {
        name: "phi",
        unit: "rad",
        default: 2.0943951023931953,
        min: Some(0.0),
        max: Some(std::f64::consts::PI),
        description: "Full-deployment scissors angle, in (0, pi)",
        class: ParamClass::Geometry,
    },
    ParamSpec {
        name: "lambda",
        unit: "kg/m",
        default: 0.3,
        min: Some(0.0),
        max: None,
        description: "Linear density of every rod, > 0",
        class: ParamClass::Mass,
    },
    ParamSpec {
        name: "m_inner_node",
        unit: "kg",
        default: 0.10,
        min: Some(0.0),
        max: None,
        description: "Mass of an inner node (point mass)",
        class: ParamClass::Mass,
    },
    ParamSpec {
        name: "m_outer_node",
        unit: "kg",
        default: 0.15,
        min: Some(0.0),
        max: None,
        description: "Mass of an outer node (point mass)",
        class: ParamClass::Mass,
    },
    GRAVITY_X,
    GRAVITY_Y,
    ParamSpec {
        name: "g[3]",
        unit: "m/s2",
        default: 0.0,
        min: None,
        max: None,
        description: "Gravity, z component in the world frame (in orbit: 0)",
        class: ParamClass::Gravity,
    },
];

const HOOP_SKETCH: &str = r"  top view, sector j (vertex j + side j -> j+1); z out of the page
        vertex j+1
        OT/OB_j+1 o-----------o IT/IB_j+1        outer hoop (rods 2L)   inner hoop (rods 2l = 2 rho L)
                 /   outer    /  side j          each side: a scissors (rods Sa, Sb, hinge on the
                /    side j  /  (inner)          mid-plane) and two 3R chords (top, bottom)
   OT/OB_j o--CS_j--o IT/IB_j                    connected scissors CS_j (radial plane) at every vertex
  nodes (IT, IB, OT, OB) translate; OB0 is fixed; the drive is the hinge CH0 of the connected
  scissors at vertex 0, angle theta between the two rods of a scissors (0 folded, phi deployed).";

const SLE3_SKETCH: &str = r"           top hubs (height H = 2 l cos(beta))           plan view (z up)
    hub1 -C--+        +--L- hub2 -N--+                        V3 (hubs 4 top, 5 bottom)
             7 \    / 6              9 \  ...                 /  \
                 B                      P                W  /      \  P
             6 /    \ 7              8 /                    /        \
    hub0 -A--+        +--K- hub3 -Q--+             V1 ---------B-------- V2
        V1    side V1->V2     V2               (hubs 0 bottom, 1 top) (hubs 3 bottom, 2 top)
  hubs 0-5 translate (hub 0 fixed), links 6-11 rotate in the vertical plane of their side;
  drive: joint A (hub 0 - link 6), angle beta between a link and the z axis.";

/// Errors of the simulation layer.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SimError {
    /// The parameters do not make a valid mechanism.
    #[error(transparent)]
    Build(#[from] BuildError),
    /// The kinematic analysis failed (out-of-range drive angle, singular configuration).
    #[error(transparent)]
    Kinematics(#[from] KinematicsError),
    /// A motion value is not finite.
    #[error("{what} = {value} is not finite")]
    NonFinite {
        /// Which value.
        what: &'static str,
        /// The value.
        value: f64,
    },
    /// The double hoop's motion check or fast path failed (e.g. speed at full deployment).
    #[error(transparent)]
    Motion(#[from] MotionError),
    /// Forward dynamics failed (torque-driven mode).
    #[error(transparent)]
    Forward(#[from] ForwardError),
    /// A torque-driven setting is invalid.
    #[error("{name} = {value}: {reason}")]
    Setting {
        /// Variable name.
        name: &'static str,
        /// Its value.
        value: f64,
        /// Why it is rejected.
        reason: &'static str,
    },
    /// Wrong number of parameter values.
    #[error("expected {expected} parameter values, got {got}")]
    ParameterCount {
        /// Expected.
        expected: usize,
        /// Given.
        got: usize,
    },
}

/// One body quantity of the output layout: name suffix, number of components, unit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BodyQuantity {
    /// Name in `body.<body>.<name>[i]`.
    pub name: &'static str,
    /// Components.
    pub len: usize,
    /// SI unit ("" for dimensionless).
    pub unit: &'static str,
    /// Derivative order in the drive motion: 0 position level, 1 velocity, 2 acceleration.
    pub order: u8,
    /// Description (the component is appended).
    pub description: &'static str,
}

/// The per-body output quantities, in layout order.
pub const BODY_QUANTITIES: [BodyQuantity; 6] = [
    BodyQuantity {
        name: "position",
        len: 3,
        unit: "m",
        order: 0,
        description: "centre of mass position in the world frame",
    },
    BodyQuantity {
        name: "orientation",
        len: 4,
        unit: "",
        order: 0,
        description: "unit quaternion (w, x, y, z) of the body frame in the world frame, w >= 0",
    },
    BodyQuantity {
        name: "velocity",
        len: 3,
        unit: "m/s",
        order: 1,
        description: "centre of mass velocity in the world frame",
    },
    BodyQuantity {
        name: "omega",
        len: 3,
        unit: "rad/s",
        order: 1,
        description: "angular velocity in the world frame",
    },
    BodyQuantity {
        name: "acceleration",
        len: 3,
        unit: "m/s2",
        order: 2,
        description: "centre of mass acceleration in the world frame",
    },
    BodyQuantity {
        name: "alpha",
        len: 3,
        unit: "rad/s2",
        order: 2,
        description: "angular acceleration in the world frame",
    },
];

/// Values per body in the output layout (sum of [`BODY_QUANTITIES`] lengths).
pub const PER_BODY: usize = 19;

/// The coupling outputs of SPEC §4, in layout order after the bodies: in the base frame B,
/// about its origin, SI units (see [`crate::dynamics::base`]). The mechanism's two deployment
/// measures ([`Mechanism::measures`]) follow them.
pub const COUPLING_QUANTITIES: [BodyQuantity; 17] = [
    BodyQuantity {
        name: "base.force",
        len: 3,
        unit: "N",
        order: 2,
        description: "force the mechanism exerts on the base, base frame B",
    },
    BodyQuantity {
        name: "base.torque",
        len: 3,
        unit: "N.m",
        order: 2,
        description: "torque about B's origin the mechanism exerts on the base, base frame B",
    },
    BodyQuantity {
        name: "base.biasForce",
        len: 3,
        unit: "N",
        order: 2,
        description: "the part of base.force not proportional to the base's accelerations: \
                      base.force at base.alpha = 0, base.accel = 0 (for a bus that integrates \
                      the mechanism's rigid inertia with its own), base frame B",
    },
    BodyQuantity {
        name: "base.biasTorque",
        len: 3,
        unit: "N.m",
        order: 2,
        description: "the part of base.torque not proportional to the base's accelerations: \
                      base.torque at base.alpha = 0, base.accel = 0, base frame B",
    },
    BodyQuantity {
        name: "mass",
        len: 1,
        unit: "kg",
        order: 0,
        description: "mass of the mechanism (every body but the base)",
    },
    BodyQuantity {
        name: "com",
        len: 3,
        unit: "m",
        order: 0,
        description: "centre of mass of the mechanism, base frame B",
    },
    BodyQuantity {
        name: "comRate",
        len: 3,
        unit: "m/s",
        order: 1,
        description: "rate of the centre of mass relative to B, base frame B",
    },
    BodyQuantity {
        name: "inertia",
        len: 6,
        unit: "kg.m2",
        order: 0,
        description: "inertia tensor of the mechanism about B's origin, base frame B, elements \
                      (I_xx, I_yy, I_zz, I_xy, I_yz, I_zx) (products of inertia carry the minus \
                      sign)",
    },
    BodyQuantity {
        name: "inertiaRate",
        len: 6,
        unit: "kg.m2/s",
        order: 1,
        description: "rate of the inertia tensor relative to B, elements as inertia",
    },
    BodyQuantity {
        name: "momentum",
        len: 3,
        unit: "kg.m/s",
        order: 1,
        description: "linear momentum of the mechanism relative to B, base frame B",
    },
    BodyQuantity {
        name: "angularMomentum",
        len: 3,
        unit: "N.m.s",
        order: 1,
        description: "angular momentum of the mechanism about B's origin relative to B, base \
                      frame B",
    },
    BodyQuantity {
        name: "base.meanForce",
        len: 3,
        unit: "N",
        order: 2,
        description: "mean of base.force over the step just completed, end-stop impulses \
                      included (the momentum delivered to the base over the step divided by its \
                      length; base.force itself at initialization), base frame B",
    },
    BodyQuantity {
        name: "base.meanTorque",
        len: 3,
        unit: "N.m",
        order: 2,
        description: "mean of base.torque over the step just completed, end-stop impulses \
                      included (base.torque itself at initialization), base frame B",
    },
    BodyQuantity {
        name: "base.meanBiasForce",
        len: 3,
        unit: "N",
        order: 2,
        description: "mean of base.biasForce over the step just completed, end-stop impulses \
                      included (base.biasForce itself at initialization): connect to a bus's \
                      force in the momentum-exact effector wiring, base frame B",
    },
    BodyQuantity {
        name: "base.meanBiasTorque",
        len: 3,
        unit: "N.m",
        order: 2,
        description: "mean of base.biasTorque over the step just completed, end-stop impulses \
                      included (base.biasTorque itself at initialization), base frame B",
    },
    BodyQuantity {
        name: "meanCom",
        len: 3,
        unit: "m",
        order: 0,
        description: "mean centre of mass over the step just completed (com itself at \
                      initialization), base frame B",
    },
    BodyQuantity {
        name: "meanInertia",
        len: 6,
        unit: "kg.m2",
        order: 0,
        description: "mean inertia tensor about B's origin over the step just completed \
                      (inertia itself at initialization), elements as inertia",
    },
];

/// Index in [`COUPLING_QUANTITIES`] of the first step mean (`base.meanForce`); the step means
/// ([`base::StepMean`]) fill the rest of the table.
pub const STEP_MEAN_QUANTITY: usize = 11;

/// Number of values of the step means (the tail of [`COUPLING_QUANTITIES`]).
pub const STEP_MEAN_LEN: usize = 21;

/// Values of the coupling block: [`COUPLING_QUANTITIES`] then the two deployment measures.
pub const COUPLING_LEN: usize = 60;

/// Slots of the drive quantities at the start of the output layout.
pub mod slot {
    /// Drive angle (rad).
    pub const ANGLE: usize = 0;
    /// Drive rate (rad/s).
    pub const SPEED: usize = 1;
    /// Drive acceleration (rad/s²).
    pub const ACCEL: usize = 2;
    /// Drive torque (N·m).
    pub const TORQUE: usize = 3;
    /// Kinetic energy (J).
    pub const KINETIC: usize = 4;
    /// Potential energy (J).
    pub const POTENTIAL: usize = 5;
    /// Number of drive slots; the bodies follow.
    pub const DRIVE_SLOTS: usize = 6;
}

/// The layout of the flat output slice of a mechanism.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OutputLayout {
    /// Number of bodies.
    pub bodies: usize,
}

impl OutputLayout {
    /// Total number of output values.
    pub fn len(&self) -> usize {
        slot::DRIVE_SLOTS + PER_BODY * self.bodies + COUPLING_LEN
    }

    /// First slot of the coupling block ([`COUPLING_QUANTITIES`], then the measures).
    pub fn coupling_start(&self) -> usize {
        slot::DRIVE_SLOTS + PER_BODY * self.bodies
    }

    /// Slot of component `i` (0-based) of coupling quantity `q` (index into
    /// [`COUPLING_QUANTITIES`]; `q = COUPLING_QUANTITIES.len()` is the measures).
    pub fn coupling_slot(&self, q: usize, i: usize) -> usize {
        let offset: usize = COUPLING_QUANTITIES.iter().take(q).map(|x| x.len).sum();
        self.coupling_start() + offset + i
    }

    /// The slots of the step means ([`step_mean_values`] order).
    pub fn step_mean_slots(&self) -> std::ops::Range<usize> {
        let start = self.coupling_slot(STEP_MEAN_QUANTITY, 0);
        start..start + STEP_MEAN_LEN
    }

    /// Whether the layout is empty (never: the drive slots are always there).
    pub fn is_empty(&self) -> bool {
        false
    }

    /// Slot of component `i` (0-based) of quantity `q` (index into [`BODY_QUANTITIES`]) of
    /// body `b`.
    pub fn body_slot(&self, b: usize, q: usize, i: usize) -> usize {
        let offset: usize = BODY_QUANTITIES.iter().take(q).map(|x| x.len).sum();
        slot::DRIVE_SLOTS + PER_BODY * b + offset + i
    }
}

/// How a simulation brings its workspace to a drive angle: the engine's general screw solve,
/// or a mechanism's own fast path that fills the same [`Data`] fields.
#[derive(Debug)]
#[non_exhaustive]
pub enum Evaluator {
    /// [`kinematics::update`].
    General,
    /// The double hoop's symmetric fast path (paper 2 §IV.B).
    DoubleHoop(Box<FastPath>),
}

impl Evaluator {
    fn update(&self, model: &Model, data: &mut Data, q: f64, qd: f64) -> Result<(), SimError> {
        match self {
            Evaluator::General => Ok(kinematics::update(model, data, q)?),
            Evaluator::DoubleHoop(fast) => Ok(fast.update(model, data, q, qd)?),
        }
    }

    /// The same evaluator as the engine's [`kinematics::Evaluator`] (for forward dynamics).
    fn as_kinematics(&self) -> &dyn kinematics::Evaluator {
        match self {
            Evaluator::General => &kinematics::GeneralPath,
            Evaluator::DoubleHoop(fast) => fast.as_ref(),
        }
    }

    /// Whether the workspace at an unchanged angle can be reused (the hoop's fast path also
    /// checks the speed at the locked end, so it always runs).
    fn caches(&self) -> bool {
        matches!(self, Evaluator::General)
    }
}

/// A model and its workspace, evaluating outputs at motion states.
#[derive(Debug)]
pub struct Simulation {
    model: Model,
    data: Data,
    mobility: MobilityReport,
    evaluator: Evaluator,
    measure: fn(&Placement) -> (f64, f64),
}

impl Simulation {
    /// Builds the model from `values` and analyses its mobility at the initial drive angle
    /// `q0` (or, if `q0` is singular, at a regular configuration near it: see
    /// [`Simulation::mobility`]). Fails on invalid parameters or an inadmissible `q0`.
    pub fn new(mech: &Mechanism, values: &[f64], q0: f64) -> Result<Self, SimError> {
        let (model, evaluator) = mech.build_with_evaluator(values)?;
        let mut data = Data::new(&model);
        finite("angle", q0)?;
        if !model.drive_range.contains(q0) {
            return Err(KinematicsError::OutOfRange {
                symbol: model.drive_range.symbol,
                value: q0,
                range: model.drive_range.describe(),
            }
            .into());
        }
        let mobility = kinematics::mobility(&model, &data, q0);
        data.q = f64::NAN;
        let mut sim = Self {
            model,
            data,
            mobility,
            evaluator,
            measure: mech.measure,
        };
        // Leave the workspace at q0 when it is regular; a singular q0 is reported when a motion
        // state there is evaluated.
        let _ = sim.update(q0, 0.0);
        Ok(sim)
    }

    /// The engine's model.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The output layout of this simulation.
    pub fn layout(&self) -> OutputLayout {
        OutputLayout {
            bodies: self.model.nbodies(),
        }
    }

    /// The mobility report at the initial configuration.
    pub fn mobility(&self) -> &MobilityReport {
        &self.mobility
    }

    /// The mechanism's DOF from the screw rank at the initial configuration, or at a regular
    /// configuration near it when that one is singular (`mobility().singular`).
    #[allow(clippy::misnamed_getters)] // NOTE: intentionally the regular DOF, not `dof`.
    pub fn dof(&self) -> usize {
        self.mobility.regular_dof
    }

    /// Evaluates every output at drive angle `q` (rad), rate `qd` (rad/s) and acceleration
    /// `qdd` (rad/s²) on a fixed base into `out` (length [`OutputLayout::len`]). On error `out`
    /// is unchanged.
    pub fn evaluate(&mut self, q: f64, qd: f64, qdd: f64, out: &mut [f64]) -> Result<(), SimError> {
        self.evaluate_moving(q, qd, qdd, &BaseMotion::default(), out)
            .map(|_| ())
    }

    /// As [`Simulation::evaluate`] on a base moving with `base` (SPEC §4): the torque and the
    /// base wrench include the inertial loads of the base's motion; the kinematic outputs and
    /// the kinetic energy are relative to the base frame B. A zero `base` gives the fixed-base
    /// outputs bit for bit. Returns the mass properties and momenta relative to B with their
    /// rates (what [`base::step_mean`] takes at the ends of a step).
    pub fn evaluate_moving(
        &mut self,
        q: f64,
        qd: f64,
        qdd: f64,
        base: &BaseMotion,
        out: &mut [f64],
    ) -> Result<MassProperties, SimError> {
        finite("angle", q)?;
        finite("speed", qd)?;
        finite("accel", qdd)?;
        for v in base.omega.iter().chain(&base.alpha).chain(&base.accel) {
            finite("base motion", *v)?;
        }
        if out.len() != self.layout().len() {
            return Err(SimError::ParameterCount {
                expected: self.layout().len(),
                got: out.len(),
            });
        }
        self.update(q, qd)?;
        let (model, data) = (&self.model, &self.data);
        // The equation of motion T = m q̈ + c q̇² + g (the same torque as the Newton–Euler sum of
        // `dynamics::inverse_dynamics`, in one pass), and K = ½ m q̇².
        let eom = dynamics::eom_terms(model, data);
        let torque = if base.is_zero() {
            eom.torque(qd, qdd)
        } else {
            base::inverse_dynamics_moving(model, data, qd, qdd, base)
        };
        let kinetic = 0.5 * eom.m * qd * qd;
        let potential = dynamics::potential_energy(model, data);
        for (what, v) in [
            ("torque", torque),
            ("kineticEnergy", kinetic),
            ("potentialEnergy", potential),
        ] {
            finite(what, v)?;
        }
        let drive = [q, qd, qdd, torque, kinetic, potential];
        let (head, rest) = out.split_at_mut(slot::DRIVE_SLOTS);
        let (bodies, tail) = rest.split_at_mut(PER_BODY * model.nbodies());
        head.copy_from_slice(&drive);
        // The coupling sums visit the bodies with the motion computed for their outputs.
        let mut sums = CouplingSums::default();
        for (k, chunk) in bodies.chunks_exact_mut(PER_BODY).enumerate() {
            let b = BodyId(k as u32);
            let pose = &data.placement.poses[k];
            let p = pose.translation.vector;
            let mut quat = *pose.rotation.quaternion();
            if quat.w < 0.0 {
                quat = -quat;
            }
            let m = kinematics::body_motion(data, b, qd, qdd);
            if b != model.fixed {
                sums.add(model, &data.inertias[k], &m, base);
            }
            let (v, a) = (m.com_velocity, m.com_acceleration);
            let w = m.twist.angular();
            let al = m.twist_derivative.angular();
            let values: [f64; PER_BODY] = [
                p.x, p.y, p.z, quat.w, quat.i, quat.j, quat.k, v.x, v.y, v.z, w.x, w.y, w.z, a.x,
                a.y, a.z, al.x, al.y, al.z,
            ];
            chunk.copy_from_slice(&values);
        }
        let measures = (self.measure)(&data.placement);
        tail.copy_from_slice(&coupling_block(&sums, base, measures));
        Ok(sums.mass_properties())
    }

    /// A torque-driven state at time `t0`, angle `q0` (rad) and rate `qd0` (rad/s), under
    /// `inputs` (torque and base motion) held constant until the next change (see [`forward`]).
    pub fn forward_start(
        &mut self,
        cfg: &ForwardConfig,
        t0: f64,
        q0: f64,
        qd0: f64,
        inputs: DriveInputs,
    ) -> Result<ForwardState, SimError> {
        let kin = self.evaluator.as_kinematics();
        let r = ForwardState::new(&self.model, &mut self.data, kin, cfg, t0, q0, qd0, inputs);
        // NOTE: the integrator leaves the workspace at its last stage; drop the cache.
        self.data.q = f64::NAN;
        Ok(r?)
    }

    /// Advances `state` to `t1` under `inputs` held constant: the events passed. On error
    /// `state` is unchanged.
    pub fn forward_advance(
        &mut self,
        cfg: &ForwardConfig,
        state: &mut ForwardState,
        inputs: &DriveInputs,
        t1: f64,
    ) -> Result<Vec<Event>, SimError> {
        let kin = self.evaluator.as_kinematics();
        let r = forward::advance(&self.model, &mut self.data, kin, cfg, state, inputs, t1);
        self.data.q = f64::NAN;
        Ok(r?)
    }

    /// Brings the workspace to drive angle `q` (skipped when it is already there).
    fn update(&mut self, q: f64, qd: f64) -> Result<(), SimError> {
        if self.evaluator.caches() && self.data.q.to_bits() == q.to_bits() {
            return Ok(());
        }
        // NOTE: a failed update leaves `data.q` at the failed angle with stale rates; poison
        // the cache so that the next call recomputes.
        let r = self.evaluator.update(&self.model, &mut self.data, q, qd);
        if r.is_err() {
            self.data.q = f64::NAN;
        }
        r
    }
}

/// The coupling block of the outputs (SPEC §4) in [`COUPLING_QUANTITIES`] order, then the
/// deployment measures.
fn coupling_block(
    sums: &CouplingSums,
    base: &BaseMotion,
    (m1, m2): (f64, f64),
) -> [f64; COUPLING_LEN] {
    let w = sums.base_wrench();
    let mp = sums.mass_properties();
    let (f, n) = (w.force(), w.moment());
    // The base's accelerations enter the wrench as those of a rigid body with the mechanism's
    // mass properties: −[I_O α + m c × a_O; m (a_O + α × c)] (see `dynamics::base`).
    let (al, acc) = (base.alpha, base.accel);
    let mc = mp.com * mp.mass;
    let fb = f + acc * mp.mass + al.cross(&mc);
    let nb = n + mp.inertia * al + mc.cross(&acc);
    let (c, cr, p, h) = (mp.com, mp.com_rate, mp.momentum, mp.angular_momentum);
    let i6 = MassProperties::inertia6(&mp.inertia);
    let ir6 = MassProperties::inertia6(&mp.inertia_rate);
    let mut block = [0.0; COUPLING_LEN];
    let head = [
        f.x, f.y, f.z, n.x, n.y, n.z, fb.x, fb.y, fb.z, nb.x, nb.y, nb.z, mp.mass, c.x, c.y, c.z,
        cr.x, cr.y, cr.z, i6[0], i6[1], i6[2], i6[3], i6[4], i6[5], ir6[0], ir6[1], ir6[2], ir6[3],
        ir6[4], ir6[5], p.x, p.y, p.z, h.x, h.y, h.z,
    ];
    block[..head.len()].copy_from_slice(&head);
    // Before any step the step means are the instantaneous values.
    let mean = base::StepMean::instantaneous(&mp, &Wrench::new(n, f), &Wrench::new(nb, fb));
    block[head.len()..head.len() + STEP_MEAN_LEN].copy_from_slice(&step_mean_values(&mean));
    block[COUPLING_LEN - 2] = m1;
    block[COUPLING_LEN - 1] = m2;
    block
}

/// The step means in their output order (the tail of [`COUPLING_QUANTITIES`]).
pub fn step_mean_values(m: &base::StepMean) -> [f64; STEP_MEAN_LEN] {
    let i6 = MassProperties::inertia6(&m.inertia);
    let (f, n, bf, bn, c) = (m.force, m.torque, m.bias_force, m.bias_torque, m.com);
    [
        f.x, f.y, f.z, n.x, n.y, n.z, bf.x, bf.y, bf.z, bn.x, bn.y, bn.z, c.x, c.y, c.z, i6[0],
        i6[1], i6[2], i6[3], i6[4], i6[5],
    ]
}

fn finite(what: &'static str, value: f64) -> Result<(), SimError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(SimError::NonFinite { what, value })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layout_matches_quantities() {
        let n: usize = BODY_QUANTITIES.iter().map(|q| q.len).sum();
        assert_eq!(n, PER_BODY);
        let l = OutputLayout { bodies: 2 };
        assert_eq!(l.body_slot(1, 5, 2), l.coupling_start() - 1);
        assert_eq!(l.body_slot(0, 0, 0), slot::DRIVE_SLOTS);
        let c: usize = COUPLING_QUANTITIES.iter().map(|q| q.len).sum();
        assert_eq!(c + 2, COUPLING_LEN);
        let means: usize = COUPLING_QUANTITIES[STEP_MEAN_QUANTITY..]
            .iter()
            .map(|q| q.len)
            .sum();
        assert_eq!(means, STEP_MEAN_LEN);
        assert_eq!(
            COUPLING_QUANTITIES[STEP_MEAN_QUANTITY].name,
            "base.meanForce"
        );
        assert_eq!(l.coupling_slot(COUPLING_QUANTITIES.len(), 1), l.len() - 1);
    }

    #[test]
    fn params_match_defaults_of_the_engine() {
        let mech = MechanismKind::TripleSle.mechanism();
        let d = sle3::TripleSleParams::default();
        assert_eq!(
            mech.default_values(),
            vec![d.l, d.l1, d.b, d.h, d.m_link, d.m_hub, d.g.x, d.g.y, d.g.z]
        );
    }
}
