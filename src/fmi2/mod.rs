//! The FMI 2.0 co-simulation interface: the only module with `unsafe` and `extern "C"`.
//!
//! - [`ffi`]: the standard's C types, hand-written.
//! - [`exports`]: the 25 common and 9 co-simulation functions, each one line into [`guard`].
//! - [`guard`]: handle check, state mask (the Reference FMUs' table), `catch_unwind`, status
//!   mapping, poisoning, logging through the importer's logger.
//! - [`handles`]: the one process-wide table behind `fmi2Component` and `fmi2FMUstate`
//!   (generational handles: nothing the host passes is dereferenced before it is known live);
//!   [`panics`]: the panic hook that sends a panic's message to the instance's logger.
//! - [`mod@unit`]: what an instance is — the [`unit::Unit`] trait the exports dispatch to, and the
//!   models a binary serves; [`common`]: what every unit shares (states, log, identity,
//!   argument checks, the FMU-state envelope).
//! - [`instance`]: the safe state machine of a mechanism; [`bus_instance`]: of the spacecraft
//!   bus; [`status`]: results and their `fmi2Status`.
//! - [`description`]: `modelDescription.xml` rendered from a variable table of
//!   [`crate::variables`] (pure).
//!
//! # Which model a binary is
//! `fmi2Instantiate` accepts the GUID of every model in [`served`]: all of
//! [`crate::sim::MechanismKind::ALL`] and the spacecraft bus for an ordinary build (the rlib the
//! tests use can instantiate any model without rebuilding), or only the one whose
//! `modelIdentifier` was
//! given in the environment variable `SCREWFMU_MODEL` at compile time, which is how the
//! packager builds each FMU's binary (one `--target-dir` per FMU; `SCREWFMU_HOOP_N` chooses
//! the hoop's N). A binary never accepts a GUID other than those of the descriptions it was
//! built with.
#![allow(unsafe_code)]

pub mod bus_instance;
pub mod common;
pub mod description;
pub mod exports;
pub mod ffi;
pub mod guard;
pub mod handles;
pub mod instance;
pub mod panics;
pub mod status;
pub mod unit;

use crate::sim::MechanismKind;
use unit::Served;

/// The model identifier this binary was built for, if the packager chose one.
pub const BUILT_FOR: Option<&str> = option_env!("SCREWFMU_MODEL");

/// N of the double hoop this binary was built for, if the packager chose one (default 12).
pub const BUILT_FOR_HOOP_N: Option<&str> = option_env!("SCREWFMU_HOOP_N");

/// The models this binary instantiates (see the module docs).
pub fn served() -> Vec<Served> {
    let with_n = |k: MechanismKind| match (k, BUILT_FOR_HOOP_N.and_then(|s| s.parse().ok())) {
        (MechanismKind::DoubleHoop { .. }, Some(n)) => MechanismKind::DoubleHoop { n },
        _ => k,
    };
    match BUILT_FOR {
        Some(crate::variables::bus::MODEL_IDENTIFIER) => vec![Served::Bus],
        Some(id) => MechanismKind::from_model_identifier(id)
            .map(|k| vec![Served::Mechanism(Box::new(with_n(k).mechanism()))])
            .unwrap_or_default(),
        None => MechanismKind::ALL
            .iter()
            .map(|k| Served::Mechanism(Box::new(k.mechanism())))
            .chain([Served::Bus])
            .collect(),
    }
}
