//! One generic FMI 2.0 Co-Simulation layer that every FMU of this project shares.
//!
//! - [`variables`]: the table a model declares its variables in, once.
//! - [`instance`]: the FMI 2.0 CS state machine and every check, in safe Rust.
//! - [`fmu_state`]: the byte format of serialized FMU states.
//! - [`description`]: `modelDescription.xml` and the HTML documentation, generated
//!   from the table.
//! - [`boundary`]: the thin `extern "C"` layer (the only `unsafe` code) and the
//!   [`export_fmu!`](crate::export_fmu) macro that gives a cdylib its `fmi2*` symbols.
//!
//! A model implements [`Model`]; it knows its equations and nothing of FMI's
//! calling conventions.

pub mod boundary;
pub mod description;
pub mod fmu_state;
pub mod instance;
pub mod logging;
pub mod units;
pub mod variables;

use serde::{de::DeserializeOwned, Serialize};

pub use logging::{Category, Logger};
pub use variables::{Declarations, RealArray, RealVar, Spec, Values, Variable};

/// FMI 2.0 status codes, in the standard's order of severity.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
    Pending,
}

/// Why a model could not do what was asked. `Discard` means the step was refused
/// and the FMU stays at its last good time; `Error` that the instance cannot go on.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelError {
    pub status: Status,
    pub message: String,
}

impl ModelError {
    pub fn discard(message: impl Into<String>) -> Self {
        ModelError { status: Status::Discard, message: message.into() }
    }

    pub fn error(message: impl Into<String>) -> Self {
        ModelError { status: Status::Error, message: message.into() }
    }
}

/// The default experiment a tool proposes for the FMU.
#[derive(Clone, Copy, Debug)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub step_size: f64,
}

/// What a model says about itself beyond its variables.
pub struct ModelInfo {
    /// The C identifier of the FMU's shared library and its `modelIdentifier`.
    pub model_identifier: &'static str,
    pub description: &'static str,
    pub default_experiment: DefaultExperiment,
    /// HTML fragment with the model's equations, for `documentation/index.html`.
    pub equations_html: &'static str,
}

/// A model an FMU can be built from.
///
/// The layer owns the values of all variables ([`Values`]); the model holds its
/// internal state (`Self`) and reads its parameters and inputs from the values.
/// `Self` must be serializable, since it is part of every FMU state.
pub trait Model: Clone + Serialize + DeserializeOwned + 'static {
    /// Where each declared variable lives, as returned by [`Model::declare`].
    type Io: Send + Sync + 'static;

    const INFO: ModelInfo;

    /// Declare every variable once; value references follow declaration order.
    fn declare(declarations: &mut Declarations) -> Self::Io;

    /// Build the model from its parameters and start inputs at `start_time`, and
    /// write its initial outputs. Called when leaving initialization mode (and
    /// when outputs are read during it). Reject inconsistent parameters here.
    fn initialize(io: &Self::Io, values: &mut Values, start_time: f64, log: &Logger) -> Result<Self, ModelError>;

    /// Advance from `time` to `time + step` with inputs held constant, and write
    /// the outputs at the new time.
    fn do_step(&mut self, io: &Self::Io, values: &mut Values, time: f64, step: f64, log: &Logger) -> Result<(), ModelError>;

    /// Recompute the outputs that depend directly on inputs (declared with
    /// [`Spec::depends_on`]) after the master set new inputs between steps, without
    /// advancing the model: a master that sets inputs and reads outputs before
    /// `fmi2DoStep` sees the same-instant value. Models without direct
    /// feedthrough keep the default.
    fn update_outputs(&self, _io: &Self::Io, _values: &mut Values, _time: f64, _log: &Logger) -> Result<(), ModelError> {
        Ok(())
    }

    /// A tunable parameter changed between steps; refresh whatever derives from it.
    fn parameters_changed(&mut self, _io: &Self::Io, _values: &mut Values, _log: &Logger) -> Result<(), ModelError> {
        Ok(())
    }
}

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
