//! FMI 2.0 Co-Simulation and Model Exchange on the version-neutral engine in
//! [`crate::fmi`].
//!
//! What is here is what FMI 2.0 alone defines: its state machines and names
//! ([`rules`]), the `modelDescription.xml` schema and its GUID ([`description`]), and
//! the C API with its types ([`boundary`]). The instance, the variable table, units,
//! logging, the FMU-state format and the C-boundary plumbing are [`crate::fmi`]'s.
//!
//! - [`rules`]: the FMI 2.0 CS and ME state tables, the one table a call is checked against.
//! - [`description`]: `modelDescription.xml` and the HTML documentation, generated
//!   from the table.
//! - [`boundary`]: the thin `extern "C"` layer and the table of the `fmi2*` functions
//!   that [`export_fmu!`](crate::export_fmu) expands.

pub mod boundary;
pub mod description;
pub mod rules;

pub use rules::RULES;

use crate::fmi::{Definition, Model};

/// The model's table with its FMI 2.0 GUID, computed now (tools and tests; the FMU's
/// library computes the GUID once per load, [`boundary::definition`]).
pub fn definition<M: Model>() -> Definition<M> {
    boundary::definition::<M>(&crate::fmi::TokenCache::new())
}
