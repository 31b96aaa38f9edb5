//! Screw-theory kinematics and dynamics of deployable scissor mechanisms, and FMI 2.0
//! co-simulation units of them.
//!
//! The core is pure: [`screw`] (twists, wrenches, Lie brackets, adjoints), [`graph`] (bodies,
//! revolute joints, spanning tree and loops), [`model`] (the immutable `Model` and its `Data`
//! workspace), [`kinematics`] (screw constraint matrix, mobility, velocities and accelerations),
//! [`dynamics`] (Newton–Euler, virtual work, the 1-DOF equation of motion) and [`mechanisms`]
//! (the triple-SLE unit and the double-hoop truss as data for the engine).
//!
//! ```
//! use screwfmu::{kinematics, dynamics, mechanisms::sle3, model::Data};
//! let model = sle3::build(&sle3::TripleSleParams::default()).unwrap();
//! let mut data = Data::new(&model);
//! kinematics::update(&model, &mut data, 0.5).unwrap();
//! let report = kinematics::mobility(&model, &data, 0.5).unwrap();
//! assert_eq!((report.rank, report.dof), (14, 1));
//! let torque = dynamics::inverse_dynamics(&model, &data, 0.3, 0.1);
//! assert!(torque.is_finite());
//! ```
#![deny(unsafe_code)]
#![warn(missing_docs)]

pub mod bus;
pub mod dynamics;
pub mod fmi2;
pub mod fnv;
pub mod graph;
pub mod kinematics;
pub mod mechanisms;
pub mod model;
pub mod screw;
pub mod sim;
pub mod variables;
pub mod view;
