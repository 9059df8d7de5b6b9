//! The version-independent FMI core: what every FMU of this project is, whichever
//! FMI version and interface type a host loads it through.
//!
//! The line between this module and [`crate::fmi2`] is drawn where the standards
//! differ. FMI 2.0 and FMI 3.0 (Co-Simulation and Model Exchange alike) share the
//! idea of a table of variables with causality, variability, units and ranges, a
//! model that is initialized and then advanced, and opaque FMU states; they differ
//! in the state machine (which call is legal when, and when a variable may be set),
//! the C API and the XML schema. So this module holds the first kind, and an FMI
//! version's layer ([`crate::fmi2`], and [`crate::fmi3`] beside it) holds the
//! second and reuses everything here unchanged:
//!
//! - [`variables`]: the table a model declares its variables in, once, and the
//!   per-type value store.
//! - [`units`]: SI units with their base exponents and display units.
//! - [`logging`]: log categories and the logger the models and instances write through.
//! - [`fmu_state`]: the byte format of serialized FMU states (version, GUID, CRC).
//! - [`xml`]: the pieces of `modelDescription.xml` both versions' schemas spell alike.
//! - [`instance_core`]: the steps of an instance that hold in every FMI version: the trial
//!   step that keeps the last good state on failure, parameters tried on copies so a
//!   rejected set stores nothing, and the recomputation of direct-feedthrough outputs.
//! - [`instance`]: the instance engine: phases in neutral terms, every argument check,
//!   all-or-nothing sets, snapshots, Model Exchange evaluation on copies; checked
//!   against one version's [`instance::Rules`].
//! - [`boundary`]: the C-boundary plumbing every version needs (component handle,
//!   panic guard, pointer and string helpers, the FMU-state registry); the only
//!   `unsafe` code of this module, each version's boundary adds its C types.
//!
//! A model implements [`Model`]; it knows its equations and nothing of FMI's
//! calling conventions.

pub mod boundary;
pub mod instance;
pub mod instance_core;
pub mod fmu_state;
pub mod logging;
pub mod units;
pub mod variables;
pub mod xml;
pub mod interface_doc;

use serde::{de::DeserializeOwned, Serialize};

pub use logging::{Category, Logger};
pub use variables::{Coordinate, Declarations, RealArray, RealVar, Scale, Search, Spec, Values, Variable};

/// Status codes, in order of severity: FMI 2.0's, which FMI 3.0 keeps except
/// `Pending` (FMI 2.0's asynchronous step, which no FMU here uses).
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

    /// The version of the model's own serialized state (`Self` in an FMU state): bump
    /// it when a field of `Self` (or of what it holds) changes, so a state saved by an
    /// earlier build is refused with its version named instead of misread.
    const STATE_VERSION: u16 = 1;

    /// Declare every variable once; value references follow declaration order.
    fn declare(declarations: &mut Declarations) -> Self::Io;

    /// Build the model from its parameters and start inputs at `start_time`, and
    /// write its initial outputs. Called when leaving initialization mode (and
    /// when outputs are read during it). Reject inconsistent parameters here.
    fn initialize(io: &Self::Io, values: &mut Values, start_time: f64, log: &Logger) -> Result<Self, ModelError>;

    /// Whether [`Model::do_step`] is all or nothing by itself: when it fails it has
    /// written no variable and changed nothing in `self` that a later call could tell
    /// (it works on copies and stores them only once nothing can fail any more). The
    /// instance then steps the model in place, without first copying the model and
    /// every value for the step to work on ([`instance_core::trial_step`]). The
    /// default, `false`, is right for any model.
    const ATOMIC_DO_STEP: bool = false;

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

    /// Whether [`Model::directional_derivative`] is implemented: the description's
    /// `providesDirectionalDerivative` (FMI 2.0) and `providesDirectionalDerivatives` /
    /// `providesAdjointDerivatives` (FMI 3.0; the engine builds the adjoint from it).
    const PROVIDES_DIRECTIONAL_DERIVATIVE: bool = false;

    /// The exact directional derivative of the outputs (and, in Model Exchange, of the
    /// state derivatives) with respect to the inputs, at the current values: `seed` and
    /// `sensitivity` are indexed like `values.real` (by slot); `seed` is zero except at
    /// the knowns the host named, and the model writes `sensitivity` at every output it
    /// declared dependencies for (the engine reads the unknowns the host asked for and
    /// has zeroed the rest). The model's state is not changed. Exact: analytic or
    /// automatic differentiation of the code that computes the values, never a
    /// difference; at a non-smooth point (a saturation, a switch) the derivative of
    /// the branch in force. The pattern must match the declared dependencies
    /// ([`Spec::depends_on`]): an entry not declared is zero.
    fn directional_derivative(
        &self,
        _io: &Self::Io,
        _values: &Values,
        _time: f64,
        _seed: &[f64],
        _sensitivity: &mut [f64],
        _log: &Logger,
    ) -> Result<(), ModelError> {
        Err(ModelError::error("directional derivatives are not provided by this model"))
    }

    // Model Exchange: a model that lets the host's solver integrate it implements the
    // rest. The defaults are a Co-Simulation-only model's: no continuous states.

    /// Where the continuous states and their derivatives are in the variable table,
    /// or `None` for a model offered as Co-Simulation only.
    fn continuous_states(_io: &Self::Io) -> Option<ContinuousStates> {
        None
    }

    /// The model's continuous states, in the order of [`ContinuousStates::states`].
    fn get_continuous_states(&self, _x: &mut [f64]) {}

    /// The host's solver sets the states. Refuse (and store nothing) what the model
    /// cannot be evaluated at.
    fn set_continuous_states(&mut self, _x: &[f64]) -> Result<(), ModelError> {
        Err(ModelError::error("this model has no continuous states"))
    }

    /// Model Exchange starts (after initialization): switch off what only a
    /// communication step gives a meaning to, saying so through `log`.
    fn start_model_exchange(&mut self, _io: &Self::Io, _values: &mut Values, _log: &Logger) -> Result<(), ModelError> {
        Ok(())
    }

    /// The derivatives and outputs at the current states, `time` and inputs, into
    /// `values` (Model Exchange). Must not change the model's state.
    fn evaluate_derivatives(&mut self, _io: &Self::Io, _values: &mut Values, _time: f64, _log: &Logger) -> Result<(), ModelError> {
        Err(ModelError::error("this model has no continuous states"))
    }

    /// The host's solver accepted a step to `time` (Model Exchange), e.g. to warn once
    /// about a leg that reached its end stop.
    fn completed_integrator_step(&mut self, _io: &Self::Io, _values: &Values, _time: f64, _log: &Logger) -> Result<(), ModelError> {
        Ok(())
    }
}

/// Where a Model Exchange model's continuous states and their derivatives are in its
/// variable table: two arrays of equal length, element `k` of `derivatives` declared
/// as the derivative of element `k` of `states`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ContinuousStates {
    pub states: RealArray,
    pub derivatives: RealArray,
}

/// A model's variable table and its version's identity (the FMI 2.0 GUID or the FMI 3.0
/// instantiation token), built per instance and shared by nothing static.
pub struct Definition<M: Model> {
    pub io: M::Io,
    pub variables: Vec<Variable>,
    /// The GUID or instantiation token this instance's FMU states carry.
    pub token: String,
}

impl<M: Model> Definition<M> {
    /// The table, with the token `token` derives from it.
    pub fn new(token: impl FnOnce(&[Variable]) -> String) -> Self {
        let mut declarations = Declarations::new();
        let io = M::declare(&mut declarations);
        let variables = declarations.finish();
        let token = token(&variables);
        Definition { io, variables, token }
    }

    /// The table alone, for tools and tests that need no identity.
    pub fn table() -> Self {
        Self::new(|_| String::new())
    }

    pub fn variable(&self, value_reference: u32) -> Option<&Variable> {
        // Value references are positions in the table (see `Declarations`).
        self.variables.get(value_reference as usize)
    }
}

/// A UUID computed once per library load and kept without heap memory: a `static` of
/// this type in the FMU's library holds 16 bytes inside the library image, so unloading
/// the library leaves nothing behind (a `String` there would be lost at every unload).
/// The GUID and the instantiation token are UUIDs of the model description, which
/// depends on nothing but the model's code: rendering it once per load is enough.
pub struct TokenCache(std::sync::OnceLock<uuid::Uuid>);

impl TokenCache {
    pub const fn new() -> Self {
        TokenCache(std::sync::OnceLock::new())
    }

    /// The cached UUID, computing it with `compute` on first use, in braces.
    pub fn get(&self, compute: impl FnOnce() -> uuid::Uuid) -> String {
        format!("{{{}}}", self.0.get_or_init(compute))
    }
}

impl Default for TokenCache {
    fn default() -> Self {
        Self::new()
    }
}
