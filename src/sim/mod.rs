//! The glue between the pure engine and the FMI layer: the mechanism table and a [`Simulation`]
//! that evaluates every output of a mechanism at one motion state `(q, q̇, q̈)`.
//!
//! Nothing here knows FMI (no C types, no status codes, no logging): [`crate::variables`] names
//! what this module computes, and [`crate::fmi2`] serves it through the C ABI.
//!
//! # The mechanisms
//! A [`Mechanism`] ([`crate::mechanisms::catalogue`]) is everything the FMU needs to know about
//! one mechanism, as data: a built-in one from the registry [`MechanismKind`], or a user's from
//! a mechanism file. This module adds what is the same for all of them: the torque-driven
//! settings ([`settings`]), the output layout ([`outputs`]) and the [`Simulation`].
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
//! Then the coupling block of SPEC §4 ([`COUPLING_QUANTITIES`], then the mechanism's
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

pub mod cosim;
mod outputs;
mod settings;
mod simulation;
pub mod stepping;

pub use crate::mechanisms::catalogue::{
    DEFAULT_HOOP_SIDES, DeployedStop, Measure, Mechanism, MechanismKind, Source,
};
pub use crate::mechanisms::params::{ParamClass, ParamSpec};
pub use cosim::{CoSim, CoSimError, CoSimState};
pub use outputs::{
    BODY_QUANTITIES, BodyQuantity, COUPLING_LEN, COUPLING_QUANTITIES, OutputLayout, PER_BODY,
    STEP_MEAN_LEN, STEP_MEAN_QUANTITY, block_len, slot, step_mean_values,
};
pub use settings::{
    FORWARD_MAX_STEPS, FORWARD_PARAMS, ForwardParam, ForwardParamSpec, ForwardSettings, STOP_LATCH,
    STOP_REBOUND, TOLERANCE_RANGE,
};
pub use simulation::Simulation;

use crate::dynamics::forward::ForwardError;
use crate::kinematics::KinematicsError;
use crate::model::BuildError;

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
    /// Forward dynamics failed (torque-driven mode).
    #[error(transparent)]
    Forward(#[from] ForwardError),
    /// A torque-driven setting is invalid.
    #[error("{name} = {value}: {reason}")]
    Setting {
        /// Variable name.
        name: String,
        /// Its value.
        value: f64,
        /// Why it is rejected.
        reason: String,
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mechanisms::sle3;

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
