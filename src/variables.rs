//! THE variable table of an FMU: one [`VariableTable`] per mechanism drives the get/set dispatch
//! ([`Role`]), `modelDescription.xml` (`fmi2::description::render`) and so the GUID (a hash of
//! the rendered description).
//!
//! The table is generated from the mechanism ([`crate::sim::Mechanism`]) because the number of
//! bodies differs between mechanisms (and with the hoop's N); the value reference of a variable
//! is its index in the table, so dispatch is an index, and the model structure's 1-based
//! `index` is `vr + 1`.
//!
//! # Naming scheme (structured naming convention)
//! - SPEC §3: `driveMode`, `angle_in`, `speed_in`, `accel_in`, `torque_in`, `angle`, `speed`,
//!   `accel`, `torque`, `kineticEnergy`, `potentialEnergy`, `dof`, `angle_start`, `speed_start`.
//! - The mechanism's parameters under their SPEC names (`l`, `l1`, …, `g[1]`…`g[3]`).
//! - Body outputs `body.<body>.<quantity>[i]` with `<body>` a body name of the mechanism
//!   (`hub0`…`hub5`, `link6`…`link11` for the triple-SLE) and `<quantity>` one of
//!   [`crate::sim::BODY_QUANTITIES`]: `position[1..3]`, `orientation[1..4]`, `velocity[1..3]`,
//!   `omega[1..3]`, `acceleration[1..3]`, `alpha[1..3]`, world frame W, SI units (see
//!   [`crate::sim`]).
//! - SPEC §4 coupling ports: inputs `base.omega[1..3]`, `base.alpha[1..3]`, `base.accel[1..3]`
//!   (start 0: a fixed base); outputs [`crate::sim::COUPLING_QUANTITIES`] (`base.force[1..3]`,
//!   `base.torque[1..3]`, `base.biasForce[1..3]`, `base.biasTorque[1..3]`, `mass`, `com[1..3]`,
//!   `comRate[1..3]`, `inertia[1..6]`, `inertiaRate[1..6]`, `momentum[1..3]`,
//!   `angularMomentum[1..3]`) and the mechanism's two
//!   deployment measures (`triangle.side`, `triangle.height`; `aperture.diameter`,
//!   `aperture.height`), base frame B.
//!
//! ```
//! use screwfmu::{sim::MechanismKind, variables::VariableTable};
//! let table = VariableTable::new(MechanismKind::TripleSle.mechanism());
//! let v = table.by_name("body.link6.position[3]").unwrap();
//! assert_eq!(v.unit, Some("m"));
//! assert_eq!(table.get(v.vr).map(|x| &x.name), Some(&v.name));
//! ```

use crate::sim::{
    BODY_QUANTITIES, BodyQuantity, COUPLING_QUANTITIES, DeployedStop, ForwardParam, Mechanism,
    OutputLayout, ParamClass, STOP_LATCH, slot,
};

pub mod bus;

/// The FMI 2.0 base type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VarType {
    /// `fmi2Real`.
    Real,
    /// `fmi2Integer`.
    Integer,
    /// `fmi2Boolean`.
    Boolean,
}

/// FMI 2.0 causality.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    /// `parameter`.
    Parameter,
    /// `calculatedParameter`.
    CalculatedParameter,
    /// `input`.
    Input,
    /// `output`.
    Output,
    /// `local`.
    Local,
    /// `independent`.
    Independent,
}

/// FMI 2.0 variability.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// `constant`.
    Constant,
    /// `fixed`.
    Fixed,
    /// `tunable`.
    Tunable,
    /// `discrete`.
    Discrete,
    /// `continuous`.
    Continuous,
}

/// FMI 2.0 `initial` attribute.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    /// `exact`.
    Exact,
    /// `approx`.
    Approx,
    /// `calculated`.
    Calculated,
}

/// The motion inputs, in their storage order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InputSlot {
    /// `angle_in` (rad).
    Angle = 0,
    /// `speed_in` (rad/s).
    Speed = 1,
    /// `accel_in` (rad/s²).
    Accel = 2,
    /// `torque_in` (N·m).
    Torque = 3,
}

/// What a variable is inside an instance: the get/set dispatch.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    /// Mechanism parameter k (index into `Mechanism::params`).
    Param(usize),
    /// `driveMode`.
    DriveMode,
    /// `angle_start`.
    AngleStart,
    /// `speed_start`.
    SpeedStart,
    /// A motion input.
    Input(InputSlot),
    /// A base-motion input (SPEC §4): component k of `[base.omega; base.alpha; base.accel]`.
    BaseInput(usize),
    /// An output: slot in the simulation's output layout.
    Output(usize),
    /// `dof`.
    Dof,
    /// A torque-driven setting (`damping`, …, `beta_max`).
    Forward(ForwardParam),
    /// `stopMode`.
    StopMode,
    /// `deployed` (Boolean output).
    Deployed,
    /// `latchImpulse`.
    LatchImpulse,
    /// `latchEnergy`.
    LatchEnergy,
    /// `events` (Integer output).
    Events,
}

/// One scalar variable of the model description. `R` is what the variable is inside an
/// instance (the get/set dispatch): [`Role`] for a mechanism, another type for another unit
/// (`variables::bus`).
#[derive(Clone, Debug, PartialEq)]
pub struct Variable<R = Role> {
    /// Value reference (= index in the table).
    pub vr: u32,
    /// Structured name.
    pub name: String,
    /// Base type.
    pub ty: VarType,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// `initial`, when the attribute is written.
    pub initial: Option<Initial>,
    /// Start value, present iff FMI 2.0 requires one.
    pub start: Option<f64>,
    /// Unit (a name in [`UNITS`]).
    pub unit: Option<&'static str>,
    /// Display unit (a display unit of `unit`).
    pub display_unit: Option<&'static str>,
    /// Declared minimum.
    pub min: Option<f64>,
    /// Declared maximum.
    pub max: Option<f64>,
    /// Description.
    pub description: String,
    /// Dispatch role.
    pub role: R,
}

/// A unit definition: name, SI base-unit exponents `(kg, m, s, rad)`, display units
/// `(name, factor)` with `display = factor · value`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UnitDef {
    /// Unit name as used in `unit="…"`.
    pub name: &'static str,
    /// Exponents of kg, m, s, rad.
    pub exponents: [i8; 4],
    /// Display units.
    pub display: &'static [(&'static str, f64)],
}

/// Degrees per radian.
pub const DEG_PER_RAD: f64 = 180.0 / std::f64::consts::PI;

/// Every unit the tables use.
pub const UNITS: [UnitDef; 18] = [
    UnitDef {
        name: "J",
        exponents: [1, 2, -2, 0],
        display: &[],
    },
    UnitDef {
        name: "N",
        exponents: [1, 1, -2, 0],
        display: &[],
    },
    UnitDef {
        name: "N.m",
        exponents: [1, 2, -2, 0],
        display: &[],
    },
    UnitDef {
        name: "N.m.s",
        exponents: [1, 2, -1, 0],
        display: &[],
    },
    UnitDef {
        name: "N.m.s/rad",
        exponents: [1, 2, -1, -1],
        display: &[],
    },
    UnitDef {
        name: "N.m/rad",
        exponents: [1, 2, -2, -1],
        display: &[],
    },
    UnitDef {
        name: "kg",
        exponents: [1, 0, 0, 0],
        display: &[],
    },
    UnitDef {
        name: "kg.m/s",
        exponents: [1, 1, -1, 0],
        display: &[],
    },
    UnitDef {
        name: "kg.m2",
        exponents: [1, 2, 0, 0],
        display: &[],
    },
    UnitDef {
        name: "kg.m2/s",
        exponents: [1, 2, -1, 0],
        display: &[],
    },
    UnitDef {
        name: "kg/m",
        exponents: [1, -1, 0, 0],
        display: &[],
    },
    UnitDef {
        name: "m",
        exponents: [0, 1, 0, 0],
        display: &[("mm", 1000.0)],
    },
    UnitDef {
        name: "m/s",
        exponents: [0, 1, -1, 0],
        display: &[],
    },
    UnitDef {
        name: "m/s2",
        exponents: [0, 1, -2, 0],
        display: &[],
    },
    UnitDef {
        name: "rad",
        exponents: [0, 0, 0, 1],
        display: &[("deg", DEG_PER_RAD)],
    },
    UnitDef {
        name: "rad/s",
        exponents: [0, 0, -1, 1],
        display: &[("deg/s", DEG_PER_RAD)],
    },
    UnitDef {
        name: "rad/s2",
        exponents: [0, 0, -2, 1],
        display: &[("deg/s2", DEG_PER_RAD)],
    },
    UnitDef {
        name: "s",
        exponents: [0, 0, 1, 0],
        display: &[],
    },
];

/// The display unit used for a unit in the description, if any.
fn display_of(unit: &str) -> Option<&'static str> {
    match unit {
        "rad" => Some("deg"),
        "rad/s" => Some("deg/s"),
        "rad/s2" => Some("deg/s2"),
        _ => None,
    }
}

/// The variable table of one mechanism, with its model structure.
#[derive(Clone, Debug)]
pub struct VariableTable {
    /// The mechanism.
    pub mechanism: Mechanism,
    /// The variables; `vars[k].vr == k`.
    pub vars: Vec<Variable>,
    /// The output layout the `Role::Output` slots refer to.
    pub layout: OutputLayout,
}

impl VariableTable {
    /// Generates the table of `mechanism`.
    pub fn new(mechanism: Mechanism) -> Self {
        let mut vars: Vec<Variable> = Vec::new();
        let mut push = |name: String,
                        ty: VarType,
                        causality: Causality,
                        variability: Variability,
                        start: Option<f64>,
                        unit: Option<&'static str>,
                        minmax: (Option<f64>, Option<f64>),
                        description: String,
                        role: Role| {
            let initial = match causality {
                Causality::Parameter => Some(Initial::Exact),
                Causality::Output => Some(Initial::Calculated),
                _ => None,
            };
            vars.push(Variable {
                vr: vars.len() as u32,
                name,
                ty,
                causality,
                variability,
                initial,
                start,
                unit,
                display_unit: unit.and_then(display_of),
                min: minmax.0,
                max: minmax.1,
                description,
                role,
            });
        };
        use Causality as C;
        use Variability as V;
        push(
            "driveMode".into(),
            VarType::Integer,
            C::Parameter,
            V::Fixed,
            Some(0.0),
            None,
            (Some(0.0), Some(1.0)),
            "0: motion-driven (inverse dynamics); 1: torque-driven (forward dynamics under \
             torque_in and the drive model, with end stops)"
                .into(),
            Role::DriveMode,
        );
        for (k, p) in mechanism.params.iter().enumerate() {
            push(
                p.name.clone(),
                VarType::Real,
                C::Parameter,
                V::Fixed,
                Some(p.default),
                Some(p.unit),
                (p.min, p.max),
                p.description.clone(),
                Role::Param(k),
            );
        }
        let (s0, sd0, _) = (mechanism.scenario)(mechanism.start_time);
        let (qmin, qmax) = mechanism.drive_limits;
        let sym = mechanism.drive_symbol.clone();
        push(
            "angle_start".into(),
            VarType::Real,
            C::Parameter,
            V::Fixed,
            Some(s0),
            Some("rad"),
            (Some(qmin), Some(qmax)),
            format!("Initial drive angle {sym} when driveMode = 1"),
            Role::AngleStart,
        );
        push(
            "speed_start".into(),
            VarType::Real,
            C::Parameter,
            V::Fixed,
            Some(sd0),
            Some("rad/s"),
            (None, None),
            format!("Initial drive rate d{sym}/dt when driveMode = 1"),
            Role::SpeedStart,
        );
        for p in mechanism.forward_params() {
            push(
                p.name.clone(),
                VarType::Real,
                C::Parameter,
                V::Fixed,
                Some(p.default),
                (!p.unit.is_empty()).then_some(p.unit),
                (p.min, p.max),
                p.description.clone(),
                Role::Forward(p.param),
            );
        }
        push(
            "stopMode".into(),
            VarType::Integer,
            C::Parameter,
            V::Fixed,
            Some(f64::from(STOP_LATCH)),
            None,
            (Some(0.0), Some(1.0)),
            "At the deployment stop (driveMode = 1): 0 latch (stays deployed, deployed turns \
             true), 1 rebound with restitution"
                .into(),
            Role::StopMode,
        );
        let (a0, v0, acc0) = (mechanism.scenario)(mechanism.start_time);
        let inputs = [
            (
                "angle_in",
                "rad",
                a0,
                InputSlot::Angle,
                (Some(qmin), Some(qmax)),
                format!(
                    "Prescribed drive angle {sym} (driveMode = 0), admissible {}",
                    mechanism.drive_range_doc
                ),
            ),
            (
                "speed_in",
                "rad/s",
                v0,
                InputSlot::Speed,
                (None, None),
                format!("Prescribed drive rate d{sym}/dt (driveMode = 0)"),
            ),
            (
                "accel_in",
                "rad/s2",
                acc0,
                InputSlot::Accel,
                (None, None),
                "Prescribed drive acceleration (driveMode = 0)".to_string(),
            ),
            (
                "torque_in",
                "N.m",
                0.0,
                InputSlot::Torque,
                (None, None),
                "Applied drive torque (driveMode = 1)".to_string(),
            ),
        ];
        for (name, unit, start, s, mm, d) in inputs {
            push(
                name.into(),
                VarType::Real,
                C::Input,
                V::Continuous,
                Some(start),
                Some(unit),
                mm,
                d,
                Role::Input(s),
            );
        }
        for (k, (name, unit, what)) in BASE_INPUTS.iter().enumerate() {
            for i in 0..3 {
                push(
                    format!("{name}[{}]", i + 1),
                    VarType::Real,
                    C::Input,
                    V::Continuous,
                    Some(0.0),
                    Some(unit),
                    (None, None),
                    format!(
                        "{what}, relative to an inertial frame, base frame B, component {} \
                         (0: fixed base)",
                        i + 1
                    ),
                    Role::BaseInput(3 * k + i),
                );
            }
        }
        let drive_outputs = [
            (
                "angle",
                "rad",
                slot::ANGLE,
                format!("Drive angle {sym} (rad)"),
            ),
            (
                "speed",
                "rad/s",
                slot::SPEED,
                format!("Drive rate d{sym}/dt"),
            ),
            (
                "accel",
                "rad/s2",
                slot::ACCEL,
                "Drive acceleration".to_string(),
            ),
            (
                "torque",
                "N.m",
                slot::TORQUE,
                "Drive torque: required (driveMode = 0), or applied (driveMode = 1: torque_in \
                 plus the drive model's damping, friction and spring torques, without the end \
                 stops' impulses); power = torque * speed"
                    .to_string(),
            ),
            (
                "kineticEnergy",
                "J",
                slot::KINETIC,
                "Kinetic energy of the mechanism".to_string(),
            ),
            (
                "potentialEnergy",
                "J",
                slot::POTENTIAL,
                "Potential energy of gravity, zero at the base's origin (the drive spring's \
                 energy is not included)"
                    .to_string(),
            ),
        ];
        for (name, unit, s, d) in drive_outputs {
            push(
                name.into(),
                VarType::Real,
                C::Output,
                V::Continuous,
                None,
                Some(unit),
                (None, None),
                d,
                Role::Output(s),
            );
        }
        push(
            "dof".into(),
            VarType::Integer,
            C::Output,
            V::Discrete,
            None,
            None,
            (None, None),
            "Mobility from the screw constraint rank at the initial configuration (or a regular \
             one near it when that is singular)"
                .into(),
            Role::Dof,
        );
        push(
            "deployed".into(),
            VarType::Boolean,
            C::Output,
            V::Discrete,
            None,
            None,
            (None, None),
            "Latched at the deployment stop (driveMode = 1, stopMode = 0); false otherwise".into(),
            Role::Deployed,
        );
        let (impulse_unit, impulse_doc) = match &mechanism.stops.deployed {
            DeployedStop::Setting { .. } => (
                Some("N.m.s"),
                format!(
                    "Generalized impulse of the last end-stop event (latch or rebound), m({sym}) \
                     times the jump of d{sym}/dt (driveMode = 1); 0 before the first"
                ),
            ),
            DeployedStop::Parameter { name } => (
                None,
                format!(
                    "Generalized impulse of the last end-stop event (latch or rebound) in the \
                     integration coordinate sigma = sqrt({name} - {sym}): m_sigma times the jump \
                     of dsigma/dt, m_sigma = 4 sigma^2 m({sym}), unit N.m.s/sqrt(rad) (at {sym} \
                     = {name} the angle rate is 0 on both sides, so the impulse in {sym} is not \
                     defined); 0 before the first"
                ),
            ),
        };
        push(
            "latchImpulse".into(),
            VarType::Real,
            C::Output,
            V::Discrete,
            None,
            impulse_unit,
            (None, None),
            impulse_doc,
            Role::LatchImpulse,
        );
        push(
            "latchEnergy".into(),
            VarType::Real,
            C::Output,
            V::Discrete,
            None,
            Some("J"),
            (Some(0.0), None),
            "Kinetic energy dissipated at the last end-stop event (latch: all of it; rebound: \
             the fraction 1 - restitution^2) (driveMode = 1); 0 before the first"
                .into(),
            Role::LatchEnergy,
        );
        push(
            "events".into(),
            VarType::Integer,
            C::Output,
            V::Discrete,
            None,
            None,
            (None, None),
            "Number of events so far (driveMode = 1): latches, rebounds, and with Coulomb \
             friction the drive sticking or breaking loose inside a step (not at the start or at \
             a change of torque_in, where the integrator restarts in the right state)"
                .into(),
            Role::Events,
        );
        let layout = OutputLayout::of(&mechanism);
        for (b, body) in mechanism.body_names.iter().enumerate() {
            for (qi, q) in BODY_QUANTITIES.iter().enumerate() {
                for i in 0..q.len {
                    let unit = (!q.unit.is_empty()).then_some(q.unit);
                    push(
                        format!("body.{body}.{}[{}]", q.name, i + 1),
                        VarType::Real,
                        C::Output,
                        V::Continuous,
                        None,
                        unit,
                        (None, None),
                        format!("{body}: {}, component {}", q.description, i + 1),
                        Role::Output(layout.body_slot(b, qi, i)),
                    );
                }
            }
        }
        for (qi, q) in COUPLING_QUANTITIES.iter().enumerate() {
            for i in 0..q.len {
                let (name, description) = if q.len == 1 {
                    (
                        q.name.to_string(),
                        format!("{} ({})", q.description, q.unit),
                    )
                } else {
                    (
                        format!("{}[{}]", q.name, i + 1),
                        format!("{}, component {}", q.description, i + 1),
                    )
                };
                push(
                    name,
                    VarType::Real,
                    C::Output,
                    V::Continuous,
                    None,
                    Some(q.unit),
                    (None, None),
                    description,
                    Role::Output(layout.coupling_slot(qi, i)),
                );
            }
        }
        for (i, m) in mechanism.measures.iter().enumerate() {
            let (name, description) = (m.name, m.description);
            push(
                name.to_string(),
                VarType::Real,
                C::Output,
                V::Continuous,
                None,
                Some("m"),
                (None, None),
                format!("{description} (deployment measure)"),
                Role::Output(layout.coupling_slot(COUPLING_QUANTITIES.len(), i)),
            );
        }
        Self {
            mechanism,
            vars,
            layout,
        }
    }

    /// The variable with value reference `vr`.
    pub fn get(&self, vr: u32) -> Option<&Variable> {
        self.vars.get(vr as usize)
    }

    /// The variable called `name`.
    pub fn by_name(&self, name: &str) -> Option<&Variable> {
        self.vars.iter().find(|v| v.name == name)
    }

    /// The value reference of the variable with `role`.
    pub fn vr_of(&self, role: Role) -> Option<u32> {
        self.vars.iter().find(|v| v.role == role).map(|v| v.vr)
    }

    /// Indices (0-based) of the outputs, in table order: `<ModelStructure><Outputs>`.
    pub fn outputs(&self) -> Vec<usize> {
        self.vars
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Output)
            .map(|(k, _)| k)
            .collect()
    }

    /// The initial unknowns (0-based indices) with the 0-based indices of the knowns each
    /// depends on in Initialization Mode (inputs and parameters with `initial="exact"`).
    ///
    /// One static description serves both drive modes, so each list is the union of the
    /// dependencies in motion-driven mode (on `angle_in`, `speed_in`, `accel_in` and the
    /// parameters that matter) and in torque-driven mode (on `angle_start`, `speed_start`,
    /// `torque_in`, the drive model, the stops), plus `driveMode`, which selects between them.
    /// Each mode's own list is exact; the union over-states the dependencies of the mode not
    /// selected (FMI 2.0 has no per-mode dependencies).
    pub fn initial_unknowns(&self) -> Vec<(usize, Vec<usize>)> {
        let input = |s: InputSlot| self.vr_of(Role::Input(s)).map(|v| v as usize);
        let params = |classes: &[ParamClass]| -> Vec<usize> {
            self.vars
                .iter()
                .filter_map(|v| match v.role {
                    Role::Param(k) => self
                        .mechanism
                        .params
                        .get(k)
                        .filter(|p| classes.contains(&p.class))
                        .map(|_| v.vr as usize),
                    _ => None,
                })
                .collect()
        };
        let role = |r: Role| self.vr_of(r).map(|v| v as usize);
        // Torque-driven mode: the knowns of the start state.
        let start_angle: Vec<usize> = role(Role::AngleStart).into_iter().collect();
        // The rate is zeroed when the start is latched at the deployment stop.
        let deploy_stop: Vec<usize> = match &self.mechanism.stops.deployed {
            DeployedStop::Setting { .. } => role(Role::Forward(ForwardParam::AngleMax)),
            DeployedStop::Parameter { name } => self.by_name(name).map(|v| v.vr as usize),
        }
        .into_iter()
        .chain(role(Role::StopMode))
        .collect();
        let start_rate: Vec<usize> = start_angle
            .iter()
            .copied()
            .chain(role(Role::SpeedStart))
            .chain(deploy_stop.iter().copied())
            .collect();
        // The acceleration and the applied torque (with Coulomb friction, its sign at rest
        // depends on every torque) depend on everything that shapes the motion.
        let all_dynamic: Vec<usize> = self
            .vars
            .iter()
            .filter(|v| {
                matches!(
                    v.role,
                    Role::Param(_)
                        | Role::Forward(_)
                        | Role::StopMode
                        | Role::AngleStart
                        | Role::SpeedStart
                        | Role::Input(InputSlot::Torque)
                        | Role::BaseInput(_)
                )
            })
            .map(|v| v.vr as usize)
            .collect();
        let drive_mode: Vec<usize> = role(Role::DriveMode).into_iter().collect();
        // The base's motion enters the inertial loads: the torque (motion-driven) and the base
        // wrench (both modes); in torque-driven mode also the motion (through `all_dynamic`).
        let base_inputs: Vec<usize> = self
            .vars
            .iter()
            .filter(|v| matches!(v.role, Role::BaseInput(_)))
            .map(|v| v.vr as usize)
            .collect();
        let coupling_start = self.layout.coupling_start();
        use InputSlot::*;
        use ParamClass::*;
        let mut out = Vec::new();
        for k in self.outputs() {
            let v = &self.vars[k];
            let (ins, classes, torque_mode): (Vec<InputSlot>, Vec<ParamClass>, Vec<usize>) =
                match v.role {
                    Role::Output(slot::ANGLE) => (vec![Angle], vec![], start_angle.clone()),
                    Role::Output(slot::SPEED) => (vec![Speed], vec![], start_rate.clone()),
                    Role::Output(slot::ACCEL) => (vec![Accel], vec![], all_dynamic.clone()),
                    Role::Output(slot::TORQUE) => (
                        vec![Angle, Speed, Accel],
                        vec![Geometry, Section, Mass, Gravity],
                        all_dynamic.clone(),
                    ),
                    Role::Output(slot::KINETIC) => {
                        let mut d = start_rate.clone();
                        d.extend(params(&[Geometry, Section, Mass]));
                        (vec![Angle, Speed], vec![Geometry, Section, Mass], d)
                    }
                    Role::Output(slot::POTENTIAL) => {
                        let mut d = start_angle.clone();
                        d.extend(params(&[Geometry, Mass, Gravity]));
                        (vec![Angle], vec![Geometry, Mass, Gravity], d)
                    }
                    Role::Dof => {
                        let mut d = start_angle.clone();
                        d.extend(params(&[Geometry]));
                        (vec![Angle], vec![Geometry], d)
                    }
                    Role::Output(s) if s >= coupling_start => {
                        // `None`: a deployment measure (position level, geometry only).
                        let q = coupling_quantity(&self.layout, s);
                        let name = q.map_or("measure", |q| q.name);
                        let order = q.map_or(0, |q| q.order);
                        let classes = match name {
                            "base.force"
                            | "base.torque"
                            | "base.biasForce"
                            | "base.biasTorque"
                            | "base.meanForce"
                            | "base.meanTorque"
                            | "base.meanBiasForce"
                            | "base.meanBiasTorque" => vec![Geometry, Section, Mass, Gravity],
                            "inertia" | "inertiaRate" | "angularMomentum" | "meanInertia" => {
                                vec![Geometry, Section, Mass]
                            }
                            "measure" => vec![Geometry],
                            // mass (rods weigh lambda times their length), com, comRate, momentum
                            _ => vec![Geometry, Mass],
                        };
                        let (ins, mut d) = if name == "mass" {
                            (vec![], vec![])
                        } else {
                            let ins = [Angle, Speed, Accel]
                                .into_iter()
                                .take(order as usize + 1)
                                .collect();
                            let d = match order {
                                0 => start_angle.clone(),
                                1 => start_rate.clone(),
                                _ => all_dynamic.clone(),
                            };
                            (ins, d)
                        };
                        if order == 2 {
                            d.extend(base_inputs.iter().copied());
                        }
                        (ins, classes, d)
                    }
                    Role::Output(s) => {
                        let order = quantity_order(&self.layout, s);
                        let ins = [Angle, Speed, Accel]
                            .into_iter()
                            .take(order as usize + 1)
                            .collect();
                        let mut d = match order {
                            0 => start_angle.clone(),
                            1 => start_rate.clone(),
                            _ => all_dynamic.clone(),
                        };
                        d.extend(params(&[Geometry]));
                        (ins, vec![Geometry], d)
                    }
                    // Only in torque-driven mode (false in motion-driven mode).
                    Role::Deployed => {
                        let mut d = start_rate.clone();
                        d.extend(drive_mode.iter().copied());
                        (vec![], vec![], d)
                    }
                    // Zero at initialization in both modes.
                    _ => (vec![], vec![], vec![]),
                };
            let mut deps: Vec<usize> = ins.into_iter().filter_map(input).collect();
            deps.extend(params(&classes));
            if v.role == Role::Output(slot::TORQUE) {
                deps.extend(base_inputs.iter().copied());
            }
            if !torque_mode.is_empty() {
                deps.extend(torque_mode);
                deps.extend(drive_mode.iter().copied());
            }
            deps.sort_unstable();
            deps.dedup();
            out.push((k, deps));
        }
        out
    }
}

impl VariableTable {
    /// `<Outputs>` with their dependencies: the 0-based index of each output and the 0-based
    /// indices of the inputs it depends on at a communication point, where the outputs are
    /// direct feedthrough (an input set after `fmi2DoStep` is reflected by the outputs read
    /// next, see `fmi2::instance`). The union over both drive modes: motion-driven, the motion
    /// at the point is the motion inputs (so an output depends on `angle_in` at position level,
    /// on `speed_in` too at velocity level, on every motion and base input at acceleration
    /// level); torque-driven, the state is fixed and only the acceleration level responds (to
    /// `torque_in` and the base inputs), and the applied `torque` to `torque_in`. The step means
    /// describe the step just completed and depend on no input at the point; neither do `mass`,
    /// `dof` and the end-stop outputs.
    pub fn output_dependencies(&self) -> Vec<(usize, Vec<usize>)> {
        use InputSlot::*;
        let input = |s: InputSlot| self.vr_of(Role::Input(s)).map(|v| v as usize);
        let base_inputs = self
            .vars
            .iter()
            .filter(|v| matches!(v.role, Role::BaseInput(_)))
            .map(|v| v.vr as usize);
        let level = |order: u8| -> Vec<usize> {
            let mut d: Vec<usize> = [Angle, Speed, Accel]
                .into_iter()
                .take(order as usize + 1)
                .filter_map(input)
                .collect();
            if order == 2 {
                d.extend(input(Torque));
                d.extend(base_inputs.clone());
            }
            d
        };
        let coupling_start = self.layout.coupling_start();
        self.outputs()
            .into_iter()
            .map(|k| {
                let mut deps = match self.vars[k].role {
                    Role::Output(slot::ANGLE) | Role::Output(slot::POTENTIAL) => level(0),
                    Role::Output(slot::SPEED) => input(Speed).into_iter().collect(),
                    Role::Output(slot::KINETIC) => level(1),
                    Role::Output(slot::ACCEL) => {
                        let mut d: Vec<usize> = input(Accel).into_iter().collect();
                        d.extend(input(Torque));
                        d.extend(base_inputs.clone());
                        d
                    }
                    Role::Output(slot::TORQUE) => level(2),
                    Role::Output(s) if s >= coupling_start => {
                        match coupling_quantity(&self.layout, s) {
                            None => level(0),
                            Some(q) if q.name == "mass" => vec![],
                            Some(q)
                                if q.name.starts_with("base.mean")
                                    || q.name.starts_with("mean") =>
                            {
                                vec![]
                            }
                            Some(q) => level(q.order),
                        }
                    }
                    Role::Output(s) => level(quantity_order(&self.layout, s)),
                    _ => vec![],
                };
                deps.sort_unstable();
                deps.dedup();
                (k, deps)
            })
            .collect()
    }
}

/// The base-motion inputs (SPEC §4): name, unit, meaning; three components each.
pub const BASE_INPUTS: [(&str, &str, &str); 3] = [
    ("base.omega", "rad/s", "Angular velocity of the base"),
    ("base.alpha", "rad/s2", "Angular acceleration of the base"),
    (
        "base.accel",
        "m/s2",
        "Linear acceleration of the base frame's origin",
    ),
];

/// The coupling quantity stored in output slot `s` of the coupling block (`None` for the
/// deployment measures).
fn coupling_quantity(layout: &OutputLayout, s: usize) -> Option<&'static BodyQuantity> {
    let mut acc = layout.coupling_start();
    for q in &COUPLING_QUANTITIES {
        if s < acc + q.len {
            return Some(q);
        }
        acc += q.len;
    }
    None
}

/// Derivative order (0, 1, 2) of the body or coupling quantity stored in output slot `s`.
fn quantity_order(layout: &OutputLayout, s: usize) -> u8 {
    let start = layout.coupling_start();
    let (within, table): (usize, &[BodyQuantity]) = if s >= start {
        (s - start, &COUPLING_QUANTITIES)
    } else {
        (
            (s - slot::DRIVE_SLOTS) % crate::sim::PER_BODY,
            &BODY_QUANTITIES,
        )
    };
    let mut acc = 0;
    for q in table {
        if within < acc + q.len {
            return q.order;
        }
        acc += q.len;
    }
    // The deployment measures: position level.
    0
}

/// Whether a causality/variability/initial combination is legal in FMI 2.0 (the standard's
/// table of combinations and of allowed `initial` values), and whether a start value is then
/// required (`Some(true)`), forbidden (`Some(false)`); `None` when illegal.
pub fn start_required(c: Causality, v: Variability, i: Option<Initial>) -> Option<bool> {
    use Causality as C;
    use Initial as I;
    use Variability as V;
    let legal_cv = match c {
        C::Parameter | C::CalculatedParameter => matches!(v, V::Fixed | V::Tunable),
        C::Input => matches!(v, V::Discrete | V::Continuous),
        C::Output => !matches!(v, V::Fixed | V::Tunable),
        C::Local => true,
        C::Independent => v == V::Continuous,
    };
    if !legal_cv {
        return None;
    }
    match (c, v, i) {
        (C::Parameter, _, Some(I::Exact)) => Some(true),
        (C::CalculatedParameter, _, Some(I::Approx)) => Some(true),
        (C::CalculatedParameter, _, Some(I::Calculated)) => Some(false),
        (C::Input, _, None) => Some(true),
        (C::Independent, _, None) => Some(false),
        (C::Output | C::Local, V::Constant, Some(I::Exact)) => Some(true),
        (C::Output | C::Local, V::Constant, _) => None,
        (C::Output, _, Some(I::Calculated)) => Some(false),
        (C::Output, _, Some(I::Exact | I::Approx)) => Some(true),
        (C::Local, V::Fixed | V::Tunable, Some(I::Calculated)) => Some(false),
        (C::Local, V::Fixed | V::Tunable, Some(I::Approx)) => Some(true),
        (C::Local, V::Discrete | V::Continuous, Some(I::Calculated)) => Some(false),
        (C::Local, V::Discrete | V::Continuous, Some(I::Exact | I::Approx)) => Some(true),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::MechanismKind;
    use std::collections::HashSet;

    fn tables() -> Vec<VariableTable> {
        MechanismKind::ALL
            .into_iter()
            .map(|k| VariableTable::new(k.mechanism()))
            .collect()
    }

    #[test]
    fn names_and_value_references_are_unique_and_dense() {
        for t in tables() {
            let names: HashSet<_> = t.vars.iter().map(|v| v.name.as_str()).collect();
            assert_eq!(names.len(), t.vars.len());
            for (k, v) in t.vars.iter().enumerate() {
                assert_eq!(v.vr as usize, k, "{}", v.name);
            }
        }
    }

    #[test]
    fn combinations_are_legal_and_start_present_iff_required() {
        for t in tables() {
            for v in &t.vars {
                let req = start_required(v.causality, v.variability, v.initial)
                    .unwrap_or_else(|| panic!("illegal combination for {}", v.name));
                assert_eq!(v.start.is_some(), req, "{}", v.name);
                if v.ty == VarType::Integer {
                    assert_ne!(v.variability, Variability::Continuous, "{}", v.name);
                }
            }
        }
    }

    #[test]
    fn units_exist_and_display_units_belong_to_them() {
        for t in tables() {
            for v in &t.vars {
                if let Some(u) = v.unit {
                    let def = UNITS.iter().find(|d| d.name == u).unwrap();
                    if let Some(d) = v.display_unit {
                        assert!(def.display.iter().any(|(n, _)| *n == d), "{}", v.name);
                    }
                }
            }
        }
    }

    #[test]
    fn spec_variables_are_all_there() {
        for t in tables() {
            for name in [
                "driveMode",
                "angle_in",
                "speed_in",
                "accel_in",
                "torque_in",
                "angle",
                "speed",
                "accel",
                "torque",
                "kineticEnergy",
                "potentialEnergy",
                "dof",
                "angle_start",
                "speed_start",
            ] {
                assert!(t.by_name(name).is_some(), "{name}");
            }
            for p in &t.mechanism.params {
                assert!(t.by_name(&p.name).is_some(), "{}", p.name);
            }
        }
    }

    #[test]
    fn every_output_slot_appears_once_and_initial_unknowns_cover_the_outputs() {
        for t in tables() {
            let slots: Vec<usize> = t
                .vars
                .iter()
                .filter_map(|v| match v.role {
                    Role::Output(s) => Some(s),
                    _ => None,
                })
                .collect();
            let set: HashSet<_> = slots.iter().copied().collect();
            assert_eq!(set.len(), slots.len());
            assert_eq!(set.len(), t.layout.len());
            let iu: Vec<usize> = t.initial_unknowns().into_iter().map(|x| x.0).collect();
            assert_eq!(iu, t.outputs());
            for (_, deps) in t.initial_unknowns() {
                for d in deps {
                    let v = &t.vars[d];
                    assert!(
                        v.causality == Causality::Input || v.initial == Some(Initial::Exact),
                        "{}",
                        v.name
                    );
                }
            }
        }
    }

    #[test]
    fn inputs_start_at_the_default_scenario() {
        for t in tables() {
            let m = &t.mechanism;
            let (q, qd, qdd) = (m.scenario)(m.start_time);
            assert_eq!(t.by_name("angle_in").unwrap().start, Some(q));
            assert_eq!(t.by_name("speed_in").unwrap().start, Some(qd));
            assert_eq!(t.by_name("accel_in").unwrap().start, Some(qdd));
        }
    }
}
