//! Hydraulic 6-DOF Stewart platform and its controllers, exported as FMI 2.0
//! Co-Simulation FMUs.
//!
//! - [`fmi`]: the version-independent FMI core every FMU shares: the variable
//!   table, the `Model` trait, units, logging, the FMU-state format, the instance core.
//! - [`fmi2`]: FMI 2.0 Co-Simulation on that core: state machine, XML, the C
//!   boundary (the only `unsafe` code lives in its `boundary` module).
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
pub mod models;
pub mod physics;
pub mod signals;

/// Re-exported for [`export_fmu!`]'s expansion in the FMU crates.
pub use fmi_sys;
