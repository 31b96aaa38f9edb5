//! The mechanisms of the project, as data for the engine: parameter structs and builders that
//! return a [`crate::model::Model`].
//!
//! - [`sle3`]: the triple scissor-like-element unit (paper 1, SPEC §1).
//! - [`double_hoop`]: the overconstrained scissors double-hoop truss (paper 2, SPEC §2).
//! - [`assembly`]: any mechanism described assembled at one drive angle (SPEC §5).

pub mod assembly;
pub mod double_hoop;
pub mod sle3;
