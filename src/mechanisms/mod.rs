//! The mechanisms of the project, as data for the engine: parameter structs and builders that
//! return a [`crate::model::Model`].
//!
//! - [`sle3`]: the triple scissor-like-element unit (paper 1, SPEC §1).
//! - [`double_hoop`]: the overconstrained scissors double-hoop truss (paper 2, SPEC §2).
//! - [`catalogue`]: the mechanisms that can be served as FMUs, as data ([`catalogue::Mechanism`]),
//!   and the registry of the built-ins ([`catalogue::MechanismKind`]).
//! - [`params`]: design parameters declared once ([`crate::parameters!`]).
//! - [`assembly`]: any mechanism described assembled at one drive angle (SPEC §5).
//! - [`file`]: mechanism files (SPEC §5), TOML text read into an assembly and written back.

pub mod assembly;
pub mod catalogue;
pub mod double_hoop;
pub mod file;
pub mod params;
pub mod sle3;
