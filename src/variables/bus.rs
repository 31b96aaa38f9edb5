//! The variable table of `SpacecraftBus.fmu`: the rigid bus of [`crate::bus`] as an FMU (issue
//! 6's contract, TEAM.md). One [`BusTable`] drives the get/set dispatch ([`BusRole`]), the
//! model description (`fmi2::description::render`, the same renderer as the mechanisms') and
//! so the GUID, and the FMU's documentation.
//!
//! # Frames and conventions
//! I is the inertial frame, B the bus's body frame: origin at the **attachment point** (where
//! a mechanism's base is mounted, SPEC §4's base frame), axes those of I at the start when
//! `quaternion_start` is the identity. The centre of mass is at `−attach` in B.
//! Vectors are `name[1..3]` = x, y, z components; the quaternion is `quaternion[1..4]` =
//! (w, x, y, z) of the rotation B → I (`v_I = R v_B`); the inertia is `inertia[1..6]` = tensor
//! elements I_xx, I_yy, I_zz, I_xy, I_yz, I_zx about the centre of mass in B (products of
//! inertia with the minus sign: I_xy = −Σ m x y), as the mechanisms' `inertia` output.
//!
//! - parameters: `mass`, `inertia[1..6]`, `attach[1..3]`, `omega_start[1..3]`, and
//!   `quaternion_start[1..4]` (initial attitude; added to the contract, default identity);
//! - inputs (B, about the attachment point): `force[1..3]`, `torque[1..3]`, and the mass
//!   properties of a rigid load the bus integrates with itself (state-effector coupling, see
//!   [`crate::bus`]): `load.mass`, `load.com[1..3]` (from the attachment point),
//!   `load.inertia[1..6]` (about the attachment point, tensor elements as `inertia`), all 0
//!   by default (no load: `force`/`torque` are the whole load);
//! - outputs: `omega`, `alpha`, `accel` (B; connect to a mechanism's `base.omega`,
//!   `base.alpha`, `base.accel`), `quaternion`, `position`, `velocity` (centre of mass, I),
//!   `attach.position`, `attach.velocity` (I), `momentum`, `angularMomentum` (about I's
//!   origin, I), `kineticEnergy`.
//!
//! ```
//! use screwfmu::variables::bus::BusTable;
//! let t = BusTable::new();
//! assert_eq!(t.by_name("inertia[2]").and_then(|v| v.start), Some(900.0));
//! assert_eq!(t.by_name("attach.velocity[3]").and_then(|v| v.unit), Some("m/s"));
//! ```

use super::{Causality, Initial, VarType, Variability, Variable};
use crate::bus::{BusLoad, BusParams, BusState, LoadInertia};
use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};

/// `modelIdentifier` (and file stem) of the FMU.
pub const MODEL_IDENTIFIER: &str = "SpacecraftBus";

/// The description's `description`.
pub const DESCRIPTION: &str = "Rigid spacecraft bus with quaternion attitude (RK4, substeps of at most 1 ms, \
     inputs held over each step) to couple with a deployable mechanism: force and torque in at \
     the attachment point, the attachment frame's angular velocity, angular acceleration and \
     acceleration out (SPEC section 4)";

/// Default experiment: start, stop, step (s).
pub const DEFAULT_EXPERIMENT: (f64, f64, f64) = (0.0, 10.0, 0.01);

/// An output quantity of the bus (see [`OUTPUTS`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// `omega[1..3]`.
    Omega,
    /// `alpha[1..3]`.
    Alpha,
    /// `accel[1..3]`.
    Accel,
    /// `quaternion[1..4]`.
    Quaternion,
    /// `position[1..3]`.
    Position,
    /// `velocity[1..3]`.
    Velocity,
    /// `attach.position[1..3]`.
    AttachPosition,
    /// `attach.velocity[1..3]`.
    AttachVelocity,
    /// `momentum[1..3]`.
    Momentum,
    /// `angularMomentum[1..3]`.
    AngularMomentum,
    /// `kineticEnergy`.
    KineticEnergy,
}

/// What a variable of the bus is inside an instance: the get/set dispatch.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BusRole {
    /// A parameter: index into the parameter vector ([`PARAMS`] in order, components
    /// flattened; see [`param::MASS`] …).
    Param(usize),
    /// An input: 0..3 `force`, 3..6 `torque`, 6 `load.mass`, 7..10 `load.com`, 10..16
    /// `load.inertia` (see [`input`]).
    Input(usize),
    /// An output: quantity and component (0-based).
    Output(Quantity, usize),
}

/// A group of scalar variables: `name` when `len == 1`, else `name[1]` … `name[len]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Group {
    /// Name (without the index).
    pub name: &'static str,
    /// Unit (`None`: dimensionless).
    pub unit: Option<&'static str>,
    /// Start values, one per component (parameters and inputs).
    pub start: &'static [f64],
    /// Minimum of every component (`None`: none).
    pub min: Option<f64>,
    /// Description of the whole group.
    pub description: &'static str,
}

/// The parameters, in the order of the parameter vector (all fixed, `initial="exact"`).
pub const PARAMS: [Group; 5] = [
    Group {
        name: "mass",
        unit: Some("kg"),
        start: &[1000.0],
        min: None,
        description: "Mass of the bus",
    },
    Group {
        name: "inertia",
        unit: Some("kg.m2"),
        start: &[800.0, 900.0, 600.0, 0.0, 0.0, 0.0],
        min: None,
        description: "Inertia tensor of the bus about its centre of mass, in B: elements I_xx, \
                      I_yy, I_zz, I_xy, I_yz, I_zx (tensor elements: products of inertia carry \
                      the minus sign); symmetric positive definite",
    },
    Group {
        name: "attach",
        unit: Some("m"),
        start: &[0.0, 0.0, 1.0],
        min: None,
        description: "Attachment point (origin of B, where the mechanism's base is mounted) \
                      relative to the bus's centre of mass, in B",
    },
    Group {
        name: "omega_start",
        unit: Some("rad/s"),
        start: &[0.0, 0.0, 0.0],
        min: None,
        description: "Initial angular velocity of B relative to I, in B",
    },
    Group {
        name: "quaternion_start",
        unit: None,
        start: &[1.0, 0.0, 0.0, 0.0],
        min: None,
        description: "Initial attitude (w, x, y, z): rotation from B to I; normalized at \
                      initialization (must be finite and non-zero)",
    },
];

/// Indices into the parameter vector.
pub mod param {
    /// `mass`.
    pub const MASS: usize = 0;
    /// `inertia[1]`; `inertia[k]` is `INERTIA + k - 1`.
    pub const INERTIA: usize = 1;
    /// `attach[1]`.
    pub const ATTACH: usize = 7;
    /// `omega_start[1]`.
    pub const OMEGA_START: usize = 10;
    /// `quaternion_start[1]` (w).
    pub const QUATERNION_START: usize = 13;
    /// Length of the parameter vector.
    pub const COUNT: usize = 17;
}

/// The inputs (continuous, start 0), in the order of the input vector.
pub const INPUTS: [Group; 5] = [
    Group {
        name: "force",
        unit: Some("N"),
        start: &[0.0, 0.0, 0.0],
        min: None,
        description: "Force applied to the bus at the attachment point, in B; held over each \
                      step, as the step's mean. Connect the mechanism's base.meanBiasForce when \
                      load.* carry its mean mass properties (momentum-exact), or its \
                      base.biasForce (sampled), or base.force with load.* = 0",
    },
    Group {
        name: "torque",
        unit: Some("N.m"),
        start: &[0.0, 0.0, 0.0],
        min: None,
        description: "Torque about the attachment point applied to the bus, in B; held over \
                      each step, as the step's mean. Connect the mechanism's \
                      base.meanBiasTorque when load.* carry its mean mass properties \
                      (momentum-exact), or its base.biasTorque (sampled), or base.torque with \
                      load.* = 0",
    },
    Group {
        name: "load.mass",
        unit: Some("kg"),
        start: &[0.0],
        min: Some(0.0),
        description: "Mass of a rigid load the bus integrates with itself (connect the \
                      mechanism's mass; then force/torque must be its bias wrench); held over \
                      each step; 0 with load.com and load.inertia 0: no load",
    },
    Group {
        name: "load.com",
        unit: Some("m"),
        start: &[0.0, 0.0, 0.0],
        min: None,
        description: "Centre of mass of the rigid load relative to the attachment point, in B \
                      (connect the mechanism's meanCom, or com); held over each step",
    },
    Group {
        name: "load.inertia",
        unit: Some("kg.m2"),
        start: &[0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        min: None,
        description: "Inertia tensor of the rigid load about the attachment point, in B: \
                      elements I_xx, I_yy, I_zz, I_xy, I_yz, I_zx (tensor elements, as the \
                      mechanism's meanInertia or inertia outputs, which connect to it); held \
                      over each step; \
                      bus + load must be positive definite",
    },
];

/// Indices into the input vector.
pub mod input {
    /// `force[1]`.
    pub const FORCE: usize = 0;
    /// `torque[1]`.
    pub const TORQUE: usize = 3;
    /// `load.mass`.
    pub const LOAD_MASS: usize = 6;
    /// `load.com[1]`.
    pub const LOAD_COM: usize = 7;
    /// `load.inertia[1]`; `load.inertia[k]` is `LOAD_INERTIA + k - 1`.
    pub const LOAD_INERTIA: usize = 10;
}

/// Number of inputs (force, torque and load components).
pub const INPUT_COUNT: usize = 16;

/// An output group and the groups (parameter or input names) its value at initialization
/// depends on (`<InitialUnknowns>`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OutputSpec {
    /// The quantity.
    pub quantity: Quantity,
    /// Number of components.
    pub len: usize,
    /// Name, unit, description (no start values).
    pub group: Group,
    /// Names of the parameter and input groups it depends on at initialization.
    pub depends_on: &'static [&'static str],
}

const fn out(
    quantity: Quantity,
    name: &'static str,
    len: usize,
    unit: Option<&'static str>,
    description: &'static str,
    depends_on: &'static [&'static str],
) -> OutputSpec {
    OutputSpec {
        quantity,
        len,
        group: Group {
            name,
            unit,
            start: &[],
            min: None,
            description,
        },
        depends_on,
    }
}

const LOADED: &[&str] = &[
    "mass",
    "inertia",
    "attach",
    "omega_start",
    "force",
    "torque",
    "load.mass",
    "load.com",
    "load.inertia",
];

/// The outputs (continuous, `initial="calculated"`), in table order.
pub const OUTPUTS: [OutputSpec; 11] = [
    out(
        Quantity::Omega,
        "omega",
        3,
        Some("rad/s"),
        "Angular velocity of B relative to I, in B (connect to the mechanism's base.omega)",
        &["omega_start"],
    ),
    out(
        Quantity::Alpha,
        "alpha",
        3,
        Some("rad/s2"),
        "Angular acceleration of B relative to I, in B, at this time under the inputs held over \
         the last step (at initialization: the start inputs), the load's mass properties \
         included; connect to base.alpha",
        LOADED,
    ),
    out(
        Quantity::Accel,
        "accel",
        3,
        Some("m/s2"),
        "Inertial acceleration of the attachment point, in B, at this time under the inputs \
         held over the last step (at initialization: the start inputs), the load's mass \
         properties included; connect to base.accel",
        LOADED,
    ),
    out(
        Quantity::Quaternion,
        "quaternion",
        4,
        None,
        "Attitude (w, x, y, z): unit quaternion of the rotation from B to I",
        &["quaternion_start"],
    ),
    out(
        Quantity::Position,
        "position",
        3,
        Some("m"),
        "Position of the bus's centre of mass, in I (the origin at the start time)",
        &[],
    ),
    out(
        Quantity::Velocity,
        "velocity",
        3,
        Some("m/s"),
        "Velocity of the bus's centre of mass, in I (zero at the start time)",
        &[],
    ),
    out(
        Quantity::AttachPosition,
        "attach.position",
        3,
        Some("m"),
        "Position of the attachment point (B's origin), in I",
        &["attach", "quaternion_start"],
    ),
    out(
        Quantity::AttachVelocity,
        "attach.velocity",
        3,
        Some("m/s"),
        "Velocity of the attachment point (B's origin), in I",
        &["attach", "omega_start", "quaternion_start"],
    ),
    out(
        Quantity::Momentum,
        "momentum",
        3,
        Some("kg.m/s"),
        "Linear momentum of the bus, in I",
        &["mass"],
    ),
    out(
        Quantity::AngularMomentum,
        "angularMomentum",
        3,
        Some("N.m.s"),
        "Angular momentum of the bus alone about I's origin, in I (add the mechanism's for the \
         total)",
        &["mass", "inertia", "omega_start", "quaternion_start"],
    ),
    out(
        Quantity::KineticEnergy,
        "kineticEnergy",
        1,
        Some("J"),
        "Kinetic energy of the bus alone (translation and rotation)",
        &["mass", "inertia", "omega_start"],
    ),
];

/// The variable table of the bus.
#[derive(Clone, Debug)]
pub struct BusTable {
    /// The variables; `vars[k].vr == k`.
    pub vars: Vec<Variable<BusRole>>,
}

impl Default for BusTable {
    fn default() -> Self {
        Self::new()
    }
}

/// `name` or `name[k]` (1-based) for component `i` (0-based) of a group of `len`.
fn scalar_name(name: &str, len: usize, i: usize) -> String {
    if len == 1 {
        name.to_string()
    } else {
        format!("{name}[{}]", i + 1)
    }
}

fn display_of(unit: Option<&str>) -> Option<&'static str> {
    match unit {
        Some("rad/s") => Some("deg/s"),
        Some("rad/s2") => Some("deg/s2"),
        _ => None,
    }
}

impl BusTable {
    /// The table: parameters, inputs, outputs, in [`PARAMS`], [`INPUTS`], [`OUTPUTS`] order.
    pub fn new() -> Self {
        let mut vars: Vec<Variable<BusRole>> = Vec::new();
        let mut push = |name: String,
                        g: &Group,
                        causality: Causality,
                        start: Option<f64>,
                        description: String,
                        role: BusRole| {
            let (variability, initial) = match causality {
                Causality::Parameter => (Variability::Fixed, Some(Initial::Exact)),
                Causality::Output => (Variability::Continuous, Some(Initial::Calculated)),
                _ => (Variability::Continuous, None),
            };
            vars.push(Variable {
                vr: vars.len() as u32,
                name,
                ty: VarType::Real,
                causality,
                variability,
                initial,
                start,
                unit: g.unit,
                display_unit: display_of(g.unit),
                min: g.min,
                max: None,
                description,
                role,
            });
        };
        let component = |g: &Group, len: usize, i: usize| {
            if len == 1 {
                g.description.to_string()
            } else {
                format!("{}; component {}", g.description, i + 1)
            }
        };
        let mut k = 0;
        for g in &PARAMS {
            for (i, &s) in g.start.iter().enumerate() {
                let len = g.start.len();
                push(
                    scalar_name(g.name, len, i),
                    g,
                    Causality::Parameter,
                    Some(s),
                    component(g, len, i),
                    BusRole::Param(k),
                );
                k += 1;
            }
        }
        let mut k = 0;
        for g in &INPUTS {
            for (i, &s) in g.start.iter().enumerate() {
                let len = g.start.len();
                push(
                    scalar_name(g.name, len, i),
                    g,
                    Causality::Input,
                    Some(s),
                    component(g, len, i),
                    BusRole::Input(k),
                );
                k += 1;
            }
        }
        for o in &OUTPUTS {
            for i in 0..o.len {
                push(
                    scalar_name(o.group.name, o.len, i),
                    &o.group,
                    Causality::Output,
                    None,
                    component(&o.group, o.len, i),
                    BusRole::Output(o.quantity, i),
                );
            }
        }
        Self { vars }
    }

    /// The variable with value reference `vr`.
    pub fn get(&self, vr: u32) -> Option<&Variable<BusRole>> {
        self.vars.get(vr as usize)
    }

    /// The variable called `name`.
    pub fn by_name(&self, name: &str) -> Option<&Variable<BusRole>> {
        self.vars.iter().find(|v| v.name == name)
    }

    /// The start values of the parameters (the parameter vector of a new instance).
    pub fn default_params(&self) -> Vec<f64> {
        PARAMS
            .iter()
            .flat_map(|g| g.start.iter().copied())
            .collect()
    }

    /// `<InitialUnknowns>`: every output with the parameters and inputs of its
    /// [`OutputSpec::depends_on`] groups (0-based indices).
    pub fn initial_unknowns(&self) -> Vec<(usize, Vec<usize>)> {
        let group_of = |name: &str| name.split('[').next().unwrap_or(name).to_string();
        self.vars
            .iter()
            .enumerate()
            .filter_map(|(k, v)| match v.role {
                BusRole::Output(q, _) => {
                    let deps = OUTPUTS
                        .iter()
                        .find(|o| o.quantity == q)
                        .map_or(&[][..], |o| o.depends_on);
                    let idx = self
                        .vars
                        .iter()
                        .enumerate()
                        .filter(|(_, d)| {
                            matches!(d.role, BusRole::Param(_) | BusRole::Input(_))
                                && deps.contains(&group_of(&d.name).as_str())
                        })
                        .map(|(j, _)| j)
                        .collect();
                    Some((k, idx))
                }
                _ => None,
            })
            .collect()
    }
}

/// The tensor `[[xx, xy, zx], [xy, yy, yz], [zx, yz, zz]]` of the elements
/// `(xx, yy, zz, xy, yz, zx)`.
fn tensor(e: [f64; 6]) -> Matrix3<f64> {
    let [ixx, iyy, izz, ixy, iyz, izx] = e;
    Matrix3::new(ixx, ixy, izx, ixy, iyy, iyz, izx, iyz, izz)
}

/// The bus's physical parameters from the parameter vector (`param::COUNT` values; missing
/// ones read as NaN, which [`crate::bus::Bus::new`] rejects).
pub fn bus_params(p: &[f64]) -> BusParams {
    let x = |k: usize| p.get(k).copied().unwrap_or(f64::NAN);
    let i = |k: usize| x(param::INERTIA + k);
    BusParams {
        mass: x(param::MASS),
        inertia: tensor([i(0), i(1), i(2), i(3), i(4), i(5)]),
        attach: Vector3::new(x(param::ATTACH), x(param::ATTACH + 1), x(param::ATTACH + 2)),
    }
}

/// The bus's state at `t0` from the parameter vector: at I's origin, at rest in translation,
/// turning at `omega_start`, attitude `quaternion_start` normalized. An error names the bad
/// parameter.
pub fn initial_state(p: &[f64], t0: f64) -> Result<BusState, String> {
    let x = |k: usize| p.get(k).copied().unwrap_or(f64::NAN);
    let q = param::QUATERNION_START;
    let quat = Quaternion::new(x(q), x(q + 1), x(q + 2), x(q + 3));
    let norm = quat.norm();
    if !(norm.is_finite() && norm > f64::MIN_POSITIVE) {
        return Err(format!(
            "quaternion_start = ({}, {}, {}, {}) must be finite and non-zero",
            quat.w, quat.i, quat.j, quat.k
        ));
    }
    let omega = Vector3::new(
        x(param::OMEGA_START),
        x(param::OMEGA_START + 1),
        x(param::OMEGA_START + 2),
    );
    if omega.iter().any(|w| !w.is_finite()) {
        return Err("omega_start must be finite".into());
    }
    Ok(BusState {
        t: t0,
        position: Vector3::zeros(),
        velocity: Vector3::zeros(),
        attitude: UnitQuaternion::from_quaternion(quat),
        omega,
    })
}

/// The load of the input vector: `force`, `torque`.
pub fn load(inputs: &[f64; INPUT_COUNT]) -> BusLoad {
    let v = |k: usize| Vector3::new(inputs[k], inputs[k + 1], inputs[k + 2]);
    BusLoad {
        force: v(input::FORCE),
        torque: v(input::TORQUE),
    }
}

/// The rigid load's mass properties of the input vector: `load.mass`, `load.com`,
/// `load.inertia`.
pub fn load_inertia(inputs: &[f64; INPUT_COUNT]) -> LoadInertia {
    let k = input::LOAD_COM;
    let i = |j: usize| inputs[input::LOAD_INERTIA + j];
    LoadInertia {
        mass: inputs[input::LOAD_MASS],
        com: Vector3::new(inputs[k], inputs[k + 1], inputs[k + 2]),
        inertia: tensor([i(0), i(1), i(2), i(3), i(4), i(5)]),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables::start_required;
    use std::collections::HashSet;

    #[test]
    fn names_unique_vrs_dense_combinations_legal_units_declared() {
        let t = BusTable::new();
        let names: HashSet<_> = t.vars.iter().map(|v| v.name.as_str()).collect();
        assert_eq!(names.len(), t.vars.len());
        for (k, v) in t.vars.iter().enumerate() {
            assert_eq!(v.vr as usize, k);
            let req = start_required(v.causality, v.variability, v.initial).unwrap();
            assert_eq!(v.start.is_some(), req, "{}", v.name);
            if let Some(u) = v.unit {
                let def = crate::variables::UNITS
                    .iter()
                    .find(|d| d.name == u)
                    .unwrap();
                if let Some(d) = v.display_unit {
                    assert!(def.display.iter().any(|(n, _)| *n == d));
                }
            }
        }
    }

    #[test]
    fn the_parameter_indices_match_the_groups() {
        let t = BusTable::new();
        let at = |name: &str| match t.by_name(name).unwrap().role {
            BusRole::Param(k) => k,
            r => panic!("{name}: {r:?}"),
        };
        assert_eq!(at("mass"), param::MASS);
        assert_eq!(at("inertia[1]"), param::INERTIA);
        assert_eq!(at("attach[1]"), param::ATTACH);
        assert_eq!(at("omega_start[1]"), param::OMEGA_START);
        assert_eq!(at("quaternion_start[1]"), param::QUATERNION_START);
        assert_eq!(t.default_params().len(), param::COUNT);
        let inputs = t
            .vars
            .iter()
            .filter(|v| matches!(v.role, BusRole::Input(_)))
            .count();
        assert_eq!(inputs, INPUT_COUNT);
    }

    #[test]
    fn the_input_indices_match_the_groups_and_the_load_tensor_is_symmetric() {
        let t = BusTable::new();
        let at = |name: &str| match t.by_name(name).unwrap().role {
            BusRole::Input(k) => k,
            r => panic!("{name}: {r:?}"),
        };
        assert_eq!(at("force[1]"), input::FORCE);
        assert_eq!(at("torque[1]"), input::TORQUE);
        assert_eq!(at("load.mass"), input::LOAD_MASS);
        assert_eq!(at("load.com[1]"), input::LOAD_COM);
        assert_eq!(at("load.inertia[1]"), input::LOAD_INERTIA);
        assert_eq!(at("load.inertia[6]"), INPUT_COUNT - 1);
        assert_eq!(t.by_name("load.mass").unwrap().min, Some(0.0));
        let mut x = [0.0; INPUT_COUNT];
        for (k, v) in x.iter_mut().enumerate() {
            *v = k as f64 + 1.0;
        }
        let l = load_inertia(&x);
        assert_eq!(l.mass, 7.0);
        assert_eq!(l.com, Vector3::new(8.0, 9.0, 10.0));
        // I_xx, I_yy, I_zz, I_xy, I_yz, I_zx = 11 … 16.
        assert_eq!(
            l.inertia,
            Matrix3::new(11.0, 14.0, 16.0, 14.0, 12.0, 15.0, 16.0, 15.0, 13.0)
        );
        let f = load(&x);
        assert_eq!(
            (f.force, f.torque),
            (Vector3::new(1.0, 2.0, 3.0), Vector3::new(4.0, 5.0, 6.0))
        );
        // Every input starts at 0: no load by default.
        let mut start = [f64::NAN; INPUT_COUNT];
        for v in &t.vars {
            if let BusRole::Input(k) = v.role {
                start[k] = v.start.unwrap();
            }
        }
        assert!(load_inertia(&start).is_zero());
    }

    #[test]
    fn the_contract_names_and_defaults_are_there() {
        let t = BusTable::new();
        let start = |n: &str| t.by_name(n).and_then(|v| v.start);
        assert_eq!(start("mass"), Some(1000.0));
        for (k, x) in [800.0, 900.0, 600.0, 0.0, 0.0, 0.0].iter().enumerate() {
            assert_eq!(start(&format!("inertia[{}]", k + 1)), Some(*x));
        }
        assert_eq!(start("attach[3]"), Some(1.0));
        for g in ["force", "torque", "omega_start"] {
            for i in 1..=3 {
                assert_eq!(start(&format!("{g}[{i}]")), Some(0.0));
            }
        }
        for (name, len) in [
            ("omega", 3),
            ("alpha", 3),
            ("accel", 3),
            ("quaternion", 4),
            ("position", 3),
            ("velocity", 3),
            ("attach.position", 3),
            ("attach.velocity", 3),
            ("momentum", 3),
            ("angularMomentum", 3),
        ] {
            for i in 1..=len {
                let v = t.by_name(&format!("{name}[{i}]")).unwrap();
                assert_eq!(v.causality, Causality::Output);
            }
        }
        assert_eq!(
            t.by_name("kineticEnergy").map(|v| v.causality),
            Some(Causality::Output)
        );
        // The defaults are the engine's defaults.
        assert_eq!(bus_params(&t.default_params()), BusParams::default());
    }

    #[test]
    fn initial_unknowns_depend_only_on_knowns() {
        let t = BusTable::new();
        let iu = t.initial_unknowns();
        assert_eq!(iu.len(), OUTPUTS.iter().map(|o| o.len).sum::<usize>());
        for (k, deps) in iu {
            assert_eq!(t.vars[k].causality, Causality::Output);
            for d in deps {
                assert!(matches!(
                    t.vars[d].role,
                    BusRole::Param(_) | BusRole::Input(_)
                ));
            }
        }
        let alpha = t.by_name("alpha[1]").unwrap().vr as usize;
        let torque = t.by_name("torque[2]").unwrap().vr as usize;
        let (_, deps) = t
            .initial_unknowns()
            .into_iter()
            .find(|x| x.0 == alpha)
            .unwrap();
        assert!(deps.contains(&torque));
    }
}
