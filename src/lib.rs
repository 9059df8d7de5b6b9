//! Hydraulic 6-DOF Stewart platform and its controllers, exported as FMI 2.0 and FMI 3.0
//! FMUs: Co-Simulation for all, Model Exchange too for the plant, from one library per
//! FMU that exports both versions' functions.
//!
//! - [`fmi`]: the version-neutral FMI engine every FMU shares: the variable table, the
//!   `Model` trait, units, logging, the FMU-state format, the instance and its phases,
//!   and the C-boundary plumbing (handle, panic guard, pointers, FMU-state registry).
//! - [`fmi2`]: FMI 2.0 Co-Simulation and Model Exchange on that engine: its state
//!   tables and names, XML, C types and `fmi2*` functions.
//! - [`fmi3`]: FMI 3.0 Co-Simulation and Model Exchange on the same engine: arrays, its
//!   state tables and names, XML, C types and `fmi3*` functions in the same library.
//!   `unsafe` code lives only in the three `boundary` modules.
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

/// Export one model as an FMU of both versions: the `fmi2*` functions
/// ([`fmi2::boundary`]) and the `fmi3*` functions ([`fmi3::boundary`]) from one cdylib
/// (their names differ; which a host calls, the FMU's modelDescription.xml says). Use
/// once, in the model's cdylib crate: `stewart::export_fmu!(stewart::models::Trajectory);`
///
/// Each version's functions are one table, a row each: name and C signature, the
/// `fmi-sys` type that checks that signature, and the call into its boundary. They are
/// `macro_rules!` tables rather than a proc-macro or a build script because the rows are
/// all there is to generate: a proc-macro would need a crate of its own and a build
/// script generated code nobody reads, while these tables are the lists of the
/// standards' functions, checked by the compiler against their headers.
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        $crate::__fmi2_exports!($model);
        $crate::__fmi3_exports!($model);
    };
}
