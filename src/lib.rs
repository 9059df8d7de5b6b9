//! Hydraulic 6-DOF Stewart platform and its controllers, exported as FMI 2.0
//! Co-Simulation FMUs.
//!
//! - [`fmi`]: the version-independent FMI core every FMU shares: the variable
//!   table, the `Model` trait, units, logging, the FMU-state format, the instance core.
//! - [`fmi2`]: FMI 2.0 Co-Simulation and Model Exchange on that core: state machines,
//!   XML, the C boundary (`unsafe` code lives only in its `boundary` module and FMI 3.0's).
//! - [`fmi3`]: FMI 3.0 Co-Simulation from the same tables (arrays, phase table, XML, the
//!   `fmi3*` functions in the same library).
//! - [`models`]: one module per FMU, declaring its variables and wiring them to
//!   the physics.
//! - [`physics`], [`signals`]: the equations, plain Rust, no FMI.
//! - [`analysis`]: phase lag and amplitude ratio of a tracking run (DFT over whole periods).
//! - [`control`]: the controllers' laws (AFLC, PDFC, TFL), plain Rust, no FMI.
#![deny(unsafe_code)]

pub mod analysis;
pub mod control;
pub mod fmi;
pub mod fmi2;
pub mod fmi3;
pub mod models;
pub mod physics;
pub mod signals;

/// Re-exported for [`export_fmu!`]'s expansion in the FMU crates.
pub use fmi_sys;
