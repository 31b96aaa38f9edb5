//! The FMI 2.0 co-simulation interface: the only module with `unsafe` and `extern "C"`.
//!
//! - [`ffi`]: the standard's C types, hand-written.
//! - [`exports`]: the 25 common and 9 co-simulation functions, each one line into [`guard`].
//! - [`guard`]: handle check, state mask ([`call`]: the Reference FMUs' table), `catch_unwind`,
//!   status mapping, poisoning, logging through the importer's logger.
//! - [`handles`]: the one process-wide table behind `fmi2Component` and `fmi2FMUstate`
//!   (generational handles: nothing the host passes is dereferenced before it is known live);
//!   [`panics`]: the panic hook that sends a panic's message to the instance's logger.
//! - [`mod@unit`]: what an instance is — the [`unit::Unit`] trait the exports dispatch to, and the
//!   models a binary serves; [`common`]: what every unit shares (states, log, identity,
//!   argument checks, the FMU-state envelope).
//! - [`instance`]: the safe state machine of a mechanism over its co-simulation
//!   ([`crate::sim::CoSim`]); [`bus_instance`]: of the spacecraft bus; [`status`]: results and
//!   their `fmi2Status`.
//! - [`description`]: `modelDescription.xml` rendered from a variable table of
//!   [`crate::variables`] (pure).
//!
//! # Which model a binary is
//! One compiled binary per platform serves every FMU the packager makes: the packager copies it
//! into each `.fmu` as `binaries/<platform>/<modelIdentifier>.<ext>` and writes
//! `resources/model.toml` ([`unit::MODEL_FILE`]), which names the model the FMU is (and the
//! double hoop's N). At `fmi2Instantiate` the binary reads that file from the resource location
//! and accepts only that model's GUID (a hash of its rendered description), so an FMU's binary
//! and description can never be out of step. Without a resource location, or without the file
//! (the rlib the tests use), it accepts the GUID of any built-in model: the mechanisms of
//! [`crate::sim::MechanismKind::ALL`] and the spacecraft bus.
#![allow(unsafe_code)]

pub mod bus_instance;
pub mod call;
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
