//! FMI 2.0 Co-Simulation on top of the version-independent core in [`crate::fmi`].
//!
//! What is here is what FMI 2.0 defines and FMI 3.0 or Model Exchange replace: the
//! CS state machine (which call is legal in which phase, and in which phase a
//! variable may be set), the `modelDescription.xml` schema and its GUID, and the
//! C API with its types. A sibling layer for another version or interface type
//! reuses the variable table, [`Model`], units, logging, the FMU-state format and
//! the instance core of [`crate::fmi`], and writes its own of these:
//!
//! - [`instance`]: the FMI 2.0 CS state machine and every check on a call, in safe Rust.
//! - [`description`]: `modelDescription.xml` and the HTML documentation, generated
//!   from the table.
//! - [`boundary`]: the thin `extern "C"` layer (the only `unsafe` code) and the
//!   [`export_fmu!`](crate::export_fmu) macro that gives a cdylib its `fmi2*` symbols,
//!   generated from one table of the 34 functions.

pub mod boundary;
pub mod description;
pub mod instance;

use crate::fmi::{Declarations, Model, Variable};

/// A model's variable table and generated description, built once per process.
pub struct Definition<M: Model> {
    pub io: M::Io,
    pub variables: Vec<Variable>,
    pub guid: String,
    pub model_description_xml: String,
}

impl<M: Model> Definition<M> {
    pub fn new() -> Self {
        let mut declarations = Declarations::new();
        let io = M::declare(&mut declarations);
        let variables = declarations.finish();
        let (guid, model_description_xml) = description::model_description::<M>(&variables);
        Definition { io, variables, guid, model_description_xml }
    }

    pub fn variable(&self, value_reference: u32) -> Option<&Variable> {
        // Value references are positions in the table (see `Declarations`).
        self.variables.get(value_reference as usize)
    }
}

impl<M: Model> Default for Definition<M> {
    fn default() -> Self {
        Self::new()
    }
}
