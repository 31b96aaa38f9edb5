//! The integration tests, one binary.

mod assembly_builtins;
mod base;
mod bus;
mod cli;
mod closure;
mod double_hoop;
mod double_hoop_forward;
mod fmi2_abi;
mod fmi2_bus;
mod fmi2_coupling;
mod fmi2_golden;
mod fmi2_packaged;
mod fmi2_signatures;
mod fmi2_support;
mod fmi2_torque;
mod forward;
mod forward_singular;
mod free_floating;
mod golden_values;
mod mobility_cases;
mod screw_props;
mod sle3_kinematics;
mod strategies;
mod view;
