//! One FMU instance: the FMI 2.0 state machines of Co-Simulation and Model Exchange
//! and every check on the calls a master makes, in safe Rust. The C boundary only
//! translates pointers to slices and statuses to `fmi2Status`.
//!
//! The phase table ([`Call::allowed_in`]) and the rules for when a variable may be
//! set ([`settable_in`]) are FMI 2.0's; what the instance does once a call is legal
//! (trial step, parameters on copies, direct-feedthrough outputs) is the
//! version-independent [`crate::fmi::instance_core`]. Which interface type an
//! instance is, `fmi2Instantiate` decides ([`InterfaceType`]); the same variables,
//! getters, setters and FMU states serve both.
//!
//! Rules kept here: an illegal call for the current phase returns `Error` and logs
//! why, leaving the instance as it was; a rejected `set` stores nothing; a step
//! that fails leaves the instance at its last good time with its last good outputs.

use std::sync::Arc;

use serde::{Deserialize, Serialize};

use super::Definition;
use crate::fmi::instance_core;
use crate::fmi::fmu_state::{self, StateError};
use crate::fmi::logging::{Logger, NoSink};
use crate::fmi::variables::{Causality, Initial, VarType, Variability, Variable};
use crate::fmi::{Model, Status, Values};

/// Which of FMI 2.0's two interfaces an instance was made for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum InterfaceType {
    CoSimulation,
    ModelExchange,
}

/// The phases in which the FMI 2.0 state machines allow `fmi2SetXXX`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SetPhase {
    Instantiated,
    Initialization,
    /// CS between steps, ME in Event Mode.
    Stepping,
    /// ME in Continuous-Time Mode: only continuous inputs.
    ContinuousTime,
}

/// May `variable` be set in `phase` (FMI 2.0, sections 3.2.3 and 4.2.4)?
pub fn settable_in(variable: &Variable, phase: SetPhase) -> bool {
    if variable.variability == Variability::Constant {
        return false;
    }
    let input = variable.causality == Causality::Input;
    match phase {
        SetPhase::Instantiated => input || matches!(variable.initial, Some(Initial::Exact | Initial::Approx)),
        SetPhase::Initialization => input || variable.initial == Some(Initial::Exact),
        SetPhase::Stepping => {
            input || (variable.causality == Causality::Parameter && variable.variability == Variability::Tunable)
        }
        SetPhase::ContinuousTime => input && variable.variability == Variability::Continuous,
    }
}

/// The states of the FMI 2.0 state machines an instance can be in: CS's (a
/// synchronous slave is never `stepInProgress` or `stepCanceled`) and ME's
/// (`EventMode`, `ContinuousTimeMode`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Phase {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
    Fatal,
}

/// The FMI calls, for the state-machine table and the messages.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Call {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    Get,
    Set,
    GetFmuState,
    SetFmuState,
    FreeFmuState,
    SerializeFmuState,
    DeserializeFmuState,
    DoStep,
    GetStatus,
    // Model Exchange only.
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetDerivatives,
    GetEventIndicators,
    GetContinuousStates,
    GetNominalsOfContinuousStates,
}

impl Call {
    /// May this call be made in `phase` of an instance of `kind`? (FMI 2.0, the state
    /// tables of sections 3.2.3 (ME) and 4.2.4 (CS).)
    pub fn allowed_in(self, kind: InterfaceType, phase: Phase) -> bool {
        use Phase::*;
        let cs = kind == InterfaceType::CoSimulation;
        let me = !cs;
        // Where the model's equations can be evaluated (ME's getters).
        let evaluable = matches!(phase, InitializationMode | EventMode | ContinuousTimeMode | Terminated | Error);
        match self {
            Call::SetDebugLogging | Call::Reset | Call::FreeFmuState => phase != Fatal,
            Call::SetupExperiment | Call::EnterInitializationMode => phase == Instantiated,
            Call::ExitInitializationMode => phase == InitializationMode,
            Call::Terminate => matches!(phase, StepComplete | StepFailed | EventMode | ContinuousTimeMode),
            Call::Get => {
                matches!(phase, InitializationMode | StepComplete | StepFailed | EventMode | ContinuousTimeMode | Terminated | Error)
            }
            Call::Set => matches!(phase, Instantiated | InitializationMode | StepComplete | EventMode | ContinuousTimeMode),
            Call::GetFmuState | Call::SetFmuState | Call::SerializeFmuState | Call::DeserializeFmuState => {
                phase != Fatal
            }
            Call::DoStep => cs && phase == StepComplete,
            Call::GetStatus => cs && matches!(phase, StepComplete | StepFailed | Terminated),
            Call::EnterEventMode => me && matches!(phase, EventMode | ContinuousTimeMode),
            Call::NewDiscreteStates | Call::EnterContinuousTimeMode => me && phase == EventMode,
            Call::CompletedIntegratorStep | Call::SetContinuousStates => me && phase == ContinuousTimeMode,
            Call::SetTime => me && matches!(phase, EventMode | ContinuousTimeMode),
            Call::GetDerivatives | Call::GetEventIndicators | Call::GetContinuousStates => me && evaluable,
            Call::GetNominalsOfContinuousStates => {
                me && matches!(phase, Instantiated | EventMode | ContinuousTimeMode | Terminated | Error)
            }
        }
    }

    /// Is this call legal in some phase of an instance of `kind`?
    pub fn exists_in(self, kind: InterfaceType) -> bool {
        use Phase::*;
        [Instantiated, InitializationMode, StepComplete, StepFailed, EventMode, ContinuousTimeMode, Terminated, Error]
            .into_iter()
            .any(|phase| self.allowed_in(kind, phase))
    }

    pub fn name(self) -> &'static str {
        match self {
            Call::SetDebugLogging => "fmi2SetDebugLogging",
            Call::SetupExperiment => "fmi2SetupExperiment",
            Call::EnterInitializationMode => "fmi2EnterInitializationMode",
            Call::ExitInitializationMode => "fmi2ExitInitializationMode",
            Call::Terminate => "fmi2Terminate",
            Call::Reset => "fmi2Reset",
            Call::Get => "fmi2GetXXX",
            Call::Set => "fmi2SetXXX",
            Call::GetFmuState => "fmi2GetFMUstate",
            Call::SetFmuState => "fmi2SetFMUstate",
            Call::FreeFmuState => "fmi2FreeFMUstate",
            Call::SerializeFmuState => "fmi2SerializeFMUstate",
            Call::DeserializeFmuState => "fmi2DeSerializeFMUstate",
            Call::DoStep => "fmi2DoStep",
            Call::GetStatus => "fmi2GetXXXStatus",
            Call::EnterEventMode => "fmi2EnterEventMode",
            Call::NewDiscreteStates => "fmi2NewDiscreteStates",
            Call::EnterContinuousTimeMode => "fmi2EnterContinuousTimeMode",
            Call::CompletedIntegratorStep => "fmi2CompletedIntegratorStep",
            Call::SetTime => "fmi2SetTime",
            Call::SetContinuousStates => "fmi2SetContinuousStates",
            Call::GetDerivatives => "fmi2GetDerivatives",
            Call::GetEventIndicators => "fmi2GetEventIndicators",
            Call::GetContinuousStates => "fmi2GetContinuousStates",
            Call::GetNominalsOfContinuousStates => "fmi2GetNominalsOfContinuousStates",
        }
    }
}

/// Everything an FMU state holds: the instance less its logger and definition.
#[derive(Clone, Serialize, Deserialize)]
pub struct Snapshot<M> {
    kind: InterfaceType,
    phase: Phase,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    values: Values,
    model: Option<M>,
    outputs_current: bool,
    last_successful_time: f64,
}

/// An instance of model `M`, behind the FMI handle.
pub struct Instance<M: Model> {
    /// The variable table and GUID, shared by the instance and nothing static: the
    /// last instance freed frees it, so unloading the library leaves nothing behind.
    definition: Arc<Definition<M>>,
    pub logger: Logger,
    state: Snapshot<M>,
    /// Reused buffers for the trial step, so a failed step loses nothing and a
    /// good one allocates nothing.
    trial_values: Values,
}

/// Communication points may differ from the FMU's time by rounding (fmpy's steps
/// drift by an ulp); anything larger is a master bug.
fn time_tolerance(time: f64) -> f64 {
    1e-9 * time.abs().max(1.0)
}

impl<M: Model> Instance<M> {
    /// A Co-Simulation instance.
    pub fn new(definition: &Arc<Definition<M>>, logger: Logger) -> Self {
        Self::of_type(definition, logger, InterfaceType::CoSimulation)
    }

    /// An instance of either interface type (Model Exchange only for a model with
    /// continuous states, which `fmi2Instantiate` checks).
    pub fn of_type(definition: &Arc<Definition<M>>, logger: Logger, kind: InterfaceType) -> Self {
        let values = Values::from_start(&definition.variables);
        Instance {
            definition: Arc::clone(definition),
            logger,
            trial_values: values.clone(),
            state: Snapshot {
                kind,
                phase: Phase::Instantiated,
                time: 0.0,
                start_time: 0.0,
                stop_time: None,
                values,
                model: None,
                outputs_current: false,
                last_successful_time: 0.0,
            },
        }
    }

    pub fn phase(&self) -> Phase {
        self.state.phase
    }

    pub fn interface_type(&self) -> InterfaceType {
        self.state.kind
    }

    pub fn time(&self) -> f64 {
        self.state.time
    }

    pub fn definition(&self) -> &Definition<M> {
        &self.definition
    }

    pub fn values(&self) -> &Values {
        &self.state.values
    }

    /// Log and return `Error`: the one way a rejected call ends.
    pub fn reject(&self, call: Call, why: impl AsRef<str>) -> Status {
        self.logger.error(&format!("{}: {}", call.name(), why.as_ref()));
        Status::Error
    }

    /// `Ok(())` if `call` is legal now, else the logged `Error`.
    pub fn check_phase(&self, call: Call) -> Result<(), Status> {
        if call.allowed_in(self.state.kind, self.state.phase) {
            Ok(())
        } else if !call.exists_in(self.state.kind) {
            let kind = match self.state.kind {
                InterfaceType::CoSimulation => "Co-Simulation",
                InterfaceType::ModelExchange => "Model Exchange",
            };
            Err(self.reject(call, format!("not a function of {kind}, and this instance was instantiated as {kind}")))
        } else {
            Err(self.reject(call, format!("illegal call in state {:?}", self.state.phase)))
        }
    }

    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start_time: f64, stop_time: Option<f64>) -> Status {
        if let Err(status) = self.check_phase(Call::SetupExperiment) {
            return status;
        }
        if !start_time.is_finite() {
            return self.reject(Call::SetupExperiment, format!("start time {start_time} is not finite"));
        }
        if let Some(stop) = stop_time {
            if !(stop >= start_time) {
                return self.reject(
                    Call::SetupExperiment,
                    format!("stop time {stop} is not at or after start time {start_time}"),
                );
            }
        }
        if let Some(tol) = tolerance {
            if !(tol > 0.0 && tol.is_finite()) {
                return self.reject(Call::SetupExperiment, format!("tolerance {tol} is not positive"));
            }
        }
        self.state.start_time = start_time;
        self.state.time = start_time;
        self.state.last_successful_time = start_time;
        self.state.stop_time = stop_time;
        Status::Ok
    }

    pub fn enter_initialization_mode(&mut self) -> Status {
        if let Err(status) = self.check_phase(Call::EnterInitializationMode) {
            return status;
        }
        self.state.phase = Phase::InitializationMode;
        self.state.outputs_current = false;
        Status::Ok
    }

    /// The one form of a parameter refusal, for every model and call.
    fn invalid_parameters(why: &str) -> String {
        format!("{}: invalid parameters: {why}", M::INFO.model_identifier)
    }

    /// Build the model from the current parameters and write the initial outputs.
    /// On failure nothing changes and the master may correct a parameter and retry.
    ///
    /// Parameters are refused in one place for every FMU: `fmi2ExitInitializationMode`.
    /// A get in Initialization Mode (`call` = `Get`) that finds them invalid leaves the
    /// outputs at their present values and answers `fmi2Warning`, saying that the exit
    /// will refuse them: whether a master reads outputs before exiting does not move the
    /// error to another call.
    fn initialize_model(&mut self, call: Call) -> Result<(), Status> {
        match instance_core::initialize::<M>(&self.definition.io, &mut self.state.values, self.state.start_time, &self.logger) {
            Ok(model) => {
                self.state.model = Some(model);
                self.state.outputs_current = true;
                Ok(())
            }
            Err(e) if call == Call::Get => {
                self.logger.warning(&format!(
                    "{}: outputs not computed: {}; fmi2ExitInitializationMode will refuse them",
                    call.name(),
                    Self::invalid_parameters(&e.message)
                ));
                Ok(())
            }
            Err(e) => Err(self.reject(
                call,
                format!(
                    "{}; nothing changed: correct them and call {} again",
                    Self::invalid_parameters(&e.message),
                    call.name()
                ),
            )),
        }
    }

    pub fn exit_initialization_mode(&mut self) -> Status {
        if let Err(status) = self.check_phase(Call::ExitInitializationMode) {
            return status;
        }
        if !self.state.outputs_current {
            if let Err(status) = self.initialize_model(Call::ExitInitializationMode) {
                return status;
            }
        }
        match self.state.kind {
            InterfaceType::CoSimulation => self.state.phase = Phase::StepComplete,
            InterfaceType::ModelExchange => {
                let (definition, logger) = (&self.definition, &self.logger);
                if let Some(model) = self.state.model.as_mut() {
                    if let Err(e) = model.start_model_exchange(&definition.io, &mut self.state.values, logger) {
                        return self.reject(Call::ExitInitializationMode, e.message);
                    }
                }
                // The outputs are the model's at the solver's states from now on.
                self.state.outputs_current = false;
                self.state.phase = Phase::EventMode;
            }
        }
        self.warned_status()
    }

    pub fn terminate(&mut self) -> Status {
        if let Err(status) = self.check_phase(Call::Terminate) {
            return status;
        }
        self.state.phase = Phase::Terminated;
        Status::Ok
    }

    /// Back to the freshly instantiated state; the logger settings stay.
    pub fn reset(&mut self) -> Status {
        if let Err(status) = self.check_phase(Call::Reset) {
            return status;
        }
        let mut logger = std::mem::replace(&mut self.logger, Logger::new(Box::new(NoSink), false));
        logger.reset();
        *self = Instance::of_type(&self.definition, logger, self.state.kind);
        Status::Ok
    }

    /// Look up a value reference of the expected type. (Inline: it runs for every value
    /// a master gets or sets; the refusals are out of line.)
    #[inline]
    fn variable(&self, call: Call, value_reference: u32, var_type: VarType) -> Result<&Variable, Status> {
        match self.definition.variable(value_reference) {
            Some(v) if v.var_type == var_type => Ok(v),
            _ => Err(self.refuse_variable(call, value_reference, var_type)),
        }
    }

    #[cold]
    #[inline(never)]
    fn refuse_variable(&self, call: Call, value_reference: u32, var_type: VarType) -> Status {
        match self.definition.variable(value_reference) {
            Some(v) => self.reject(
                call,
                format!("value reference {value_reference} ({}) is a {:?}, not a {var_type:?}", v.name, v.var_type),
            ),
            None => self.reject(call, format!("unknown value reference {value_reference}")),
        }
    }

    /// Outputs read by the master reflect what it set before: during
    /// initialization they are the initial outputs; between steps, outputs with
    /// direct feedthrough follow the inputs just set (FMI 2.0 CS allows a master
    /// to set inputs, read outputs, then step).
    /// `Ok(Warning)` when computing the outputs logged a warning.
    fn prepare_get(&mut self) -> Result<Status, Status> {
        self.check_phase(Call::Get)?;
        if self.state.outputs_current {
            return Ok(Status::Ok);
        }
        match self.state.phase {
            Phase::InitializationMode => self.initialize_model(Call::Get)?,
            Phase::EventMode | Phase::ContinuousTimeMode => self.evaluate_continuous(Call::Get)?,
            Phase::StepComplete => {
                if let Some(model) = self.state.model.as_ref() {
                    let refreshed = instance_core::refresh_outputs(
                        &self.definition.io,
                        model,
                        &mut self.state.values,
                        &mut self.trial_values,
                        self.state.time,
                        &self.logger,
                    );
                    if let Err(e) = refreshed {
                        return Err(self.reject(Call::Get, e.message));
                    }
                }
                self.state.outputs_current = true;
            }
            _ => {}
        }
        Ok(self.warned_status())
    }

    fn get<T: Copy>(
        &mut self,
        value_references: &[u32],
        out: &mut [T],
        var_type: VarType,
        storage: fn(&Values) -> &[T],
    ) -> Status {
        let status = match self.prepare_get() {
            Ok(status) => status,
            Err(status) => return status,
        };
        for (k, &vr) in value_references.iter().enumerate() {
            match self.variable(Call::Get, vr, var_type) {
                Ok(v) => out[k] = storage(&self.state.values)[v.slot],
                Err(status) => return status,
            }
        }
        status
    }

    pub fn get_real(&mut self, value_references: &[u32], out: &mut [f64]) -> Status {
        self.get(value_references, out, VarType::Real, |v| &v.real)
    }

    pub fn get_integer(&mut self, value_references: &[u32], out: &mut [i32]) -> Status {
        self.get(value_references, out, VarType::Integer, |v| &v.integer)
    }

    pub fn get_boolean(&mut self, value_references: &[u32], out: &mut [bool]) -> Status {
        self.get(value_references, out, VarType::Boolean, |v| &v.boolean)
    }

    /// The strings, and `Warning` or `Ok` as for the other getters.
    pub fn get_string(&mut self, value_references: &[u32]) -> Result<(Vec<&str>, Status), Status> {
        let status = self.prepare_get()?;
        let mut out = Vec::with_capacity(value_references.len());
        for &vr in value_references {
            let v = self.variable(Call::Get, vr, VarType::String)?;
            out.push(self.state.values.string[v.slot].as_str());
        }
        Ok((out, status))
    }

    fn set_phase(&self) -> Result<SetPhase, Status> {
        self.check_phase(Call::Set)?;
        Ok(match self.state.phase {
            Phase::Instantiated => SetPhase::Instantiated,
            Phase::InitializationMode => SetPhase::Initialization,
            Phase::ContinuousTimeMode => SetPhase::ContinuousTime,
            _ => SetPhase::Stepping,
        })
    }

    /// Check every value first, then store them all: a rejected call stores nothing.
    fn set<T: Copy>(
        &mut self,
        value_references: &[u32],
        values_in: &[T],
        var_type: VarType,
        check: fn(&Variable, T) -> Result<(), String>,
        storage: fn(&mut Values) -> &mut [T],
    ) -> Status {
        let phase = match self.set_phase() {
            Ok(phase) => phase,
            Err(status) => return status,
        };
        let mut tunable_changed = false;
        let mut input_changed = false;
        for (&vr, &value) in value_references.iter().zip(values_in) {
            let v = match self.variable(Call::Set, vr, var_type) {
                Ok(v) => v,
                Err(status) => return status,
            };
            if !settable_in(v, phase) {
                return self.reject(
                    Call::Set,
                    format!(
                        "{} ({:?}, {:?}) cannot be set in state {:?}",
                        v.name, v.causality, v.variability, self.state.phase
                    ),
                );
            }
            if let Err(why) = check(v, value) {
                return self.reject(Call::Set, format!("{why}; nothing was set"));
            }
            tunable_changed |= v.causality == Causality::Parameter;
            input_changed |= v.causality == Causality::Input;
        }
        let store = |values: &mut Values| {
            for (&vr, &value) in value_references.iter().zip(values_in) {
                let slot = self.definition.variables[vr as usize].slot;
                storage(values)[slot] = value;
            }
        };
        if matches!(phase, SetPhase::Stepping | SetPhase::ContinuousTime) && tunable_changed {
            // The model may refuse the new parameters: try them on copies first.
            if let Some(model) = self.state.model.as_mut() {
                let changed =
                    instance_core::change_parameters(&self.definition.io, model, &mut self.state.values, store, &self.logger);
                if let Err(e) = changed {
                    return self.reject(Call::Set, format!("{}; nothing was set", Self::invalid_parameters(&e.message)));
                }
            }
        } else {
            store(&mut self.state.values);
        }
        // CS outputs change between steps only by direct feedthrough; ME's are
        // re-evaluated after any change.
        if phase != SetPhase::Stepping || input_changed || self.state.kind == InterfaceType::ModelExchange {
            self.state.outputs_current = false;
        }
        Status::Ok
    }

    pub fn set_real(&mut self, value_references: &[u32], values: &[f64]) -> Status {
        self.set(value_references, values, VarType::Real, Variable::check_real, |v| &mut v.real)
    }

    pub fn set_integer(&mut self, value_references: &[u32], values: &[i32]) -> Status {
        self.set(
            value_references,
            values,
            VarType::Integer,
            |v, x| v.check_range(f64::from(x)),
            |v| &mut v.integer,
        )
    }

    pub fn set_boolean(&mut self, value_references: &[u32], values: &[bool]) -> Status {
        self.set(value_references, values, VarType::Boolean, |_, _| Ok(()), |v| &mut v.boolean)
    }

    pub fn set_string(&mut self, value_references: &[u32], values: &[String]) -> Status {
        let phase = match self.set_phase() {
            Ok(phase) => phase,
            Err(status) => return status,
        };
        for &vr in value_references {
            match self.variable(Call::Set, vr, VarType::String) {
                Ok(v) if !settable_in(v, phase) => {
                    return self.reject(Call::Set, format!("{} cannot be set in state {:?}", v.name, self.state.phase))
                }
                Ok(_) => {}
                Err(status) => return status,
            }
        }
        for (&vr, value) in value_references.iter().zip(values) {
            let slot = self.definition.variables[vr as usize].slot;
            self.state.values.string[slot] = value.clone();
        }
        if phase != SetPhase::Stepping || self.state.kind == InterfaceType::ModelExchange {
            self.state.outputs_current = false;
        }
        Status::Ok
    }

    pub fn do_step(&mut self, communication_point: f64, step: f64) -> Status {
        if let Err(status) = self.check_phase(Call::DoStep) {
            return status;
        }
        let time = self.state.time;
        if !(step > 0.0 && step.is_finite()) {
            return self.reject(Call::DoStep, format!("communication step size {step} must be positive and finite"));
        }
        if !communication_point.is_finite() || (communication_point - time).abs() > time_tolerance(time) {
            return self.reject(
                Call::DoStep,
                format!("communication point {communication_point} does not match the FMU's time {time}"),
            );
        }
        if let Some(stop) = self.state.stop_time {
            if communication_point + step > stop + time_tolerance(stop) {
                return self.reject(
                    Call::DoStep,
                    format!("step to {} goes beyond the stop time {stop}", communication_point + step),
                );
            }
        }
        let Some(model) = self.state.model.as_mut() else {
            return self.reject(Call::DoStep, "the model was not initialized");
        };
        let outcome = instance_core::trial_step(
            &self.definition.io,
            model,
            &mut self.state.values,
            &mut self.trial_values,
            communication_point,
            step,
            &self.logger,
        );
        match outcome {
            Ok(()) => {
                // Follow the master's clock, so no drift builds up between the two.
                self.state.time = communication_point + step;
                self.state.last_successful_time = self.state.time;
                self.state.outputs_current = true;
                self.warned_status()
            }
            Err(e) => {
                let at = format!("step from t = {communication_point} s by {step} s");
                let status = e.status.max(Status::Discard);
                self.logger.failure(status, &format!("fmi2DoStep: {at}: {}", e.message));
                self.state.phase = if status == Status::Discard { Phase::StepFailed } else { Phase::Error };
                status
            }
        }
    }

    fn warned_status(&self) -> Status {
        if self.logger.take_warned() { Status::Warning } else { Status::Ok }
    }

    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`.
    pub fn last_successful_time(&self) -> Result<f64, Status> {
        self.check_phase(Call::GetStatus)?;
        Ok(self.state.last_successful_time)
    }

    /// `fmi2GetBooleanStatus(fmi2Terminated)`: after a discarded step, the slave
    /// cannot go on from where it stopped.
    pub fn terminated(&self) -> Result<bool, Status> {
        self.check_phase(Call::GetStatus)?;
        Ok(self.state.phase == Phase::StepFailed)
    }

    pub fn mark_fatal(&mut self) {
        self.state.phase = Phase::Fatal;
    }

    pub fn snapshot(&self) -> Result<Snapshot<M>, Status> {
        self.check_phase(Call::GetFmuState)?;
        Ok(self.state.clone())
    }

    pub fn restore(&mut self, snapshot: &Snapshot<M>) -> Status {
        if let Err(status) = self.check_phase(Call::SetFmuState) {
            return status;
        }
        self.state = snapshot.clone();
        Status::Ok
    }

    pub fn serialize_snapshot(&self, snapshot: &Snapshot<M>) -> Result<Vec<u8>, Status> {
        self.check_phase(Call::SerializeFmuState)?;
        fmu_state::serialize(&self.definition.guid, snapshot)
            .map_err(|e| self.reject(Call::SerializeFmuState, e.to_string()))
    }

    pub fn deserialize_snapshot(&self, bytes: &[u8]) -> Result<Snapshot<M>, Status> {
        self.check_phase(Call::DeserializeFmuState)?;
        let snapshot: Snapshot<M> = fmu_state::deserialize(&self.definition.guid, bytes)
            .map_err(|e: StateError| self.reject(Call::DeserializeFmuState, e.to_string()))?;
        if snapshot.kind != self.state.kind {
            return Err(self.reject(
                Call::DeserializeFmuState,
                format!("the state is of a {:?} instance, this one is {:?}", snapshot.kind, self.state.kind),
            ));
        }
        if snapshot.values.real.len() != self.state.values.real.len()
            || snapshot.values.integer.len() != self.state.values.integer.len()
            || snapshot.values.boolean.len() != self.state.values.boolean.len()
            || snapshot.values.string.len() != self.state.values.string.len()
        {
            return Err(self.reject(Call::DeserializeFmuState, "the state does not fit this model's variables"));
        }
        Ok(snapshot)
    }

    // Model Exchange (FMI 2.0, chapter 3). The host's solver owns time and states;
    // the instance evaluates the model at what it was given, on a copy of the values
    // so a failed evaluation changes nothing.

    fn continuous(&self, call: Call) -> Result<crate::fmi::ContinuousStates, Status> {
        M::continuous_states(&self.definition.io)
            .ok_or_else(|| self.reject(call, "this model has no continuous states"))
    }

    /// Derivatives and outputs at the current time, states and inputs (cached until
    /// one of them changes).
    fn evaluate_continuous(&mut self, call: Call) -> Result<(), Status> {
        if self.state.outputs_current {
            return Ok(());
        }
        let Some(model) = self.state.model.as_mut() else {
            return Err(self.reject(call, "the model was not initialized"));
        };
        self.trial_values.clone_from(&self.state.values);
        match model.evaluate_derivatives(&self.definition.io, &mut self.trial_values, self.state.time, &self.logger) {
            Ok(()) => {
                std::mem::swap(&mut self.state.values, &mut self.trial_values);
                self.state.outputs_current = true;
                Ok(())
            }
            Err(e) => Err(self.reject(call, format!("at t = {} s: {}", self.state.time, e.message))),
        }
    }

    /// Ensure the model exists: in Initialization Mode it is built from the
    /// parameters as a get would.
    fn initialized_for(&mut self, call: Call) -> Result<(), Status> {
        self.check_phase(call)?;
        if self.state.phase == Phase::InitializationMode && !self.state.outputs_current {
            self.initialize_model(Call::Get)?;
        }
        if self.state.model.is_none() {
            return Err(self.reject(call, "the model was not initialized (its parameters were refused)"));
        }
        Ok(())
    }

    pub fn set_time(&mut self, time: f64) -> Status {
        if let Err(status) = self.check_phase(Call::SetTime) {
            return status;
        }
        if !time.is_finite() {
            return self.reject(Call::SetTime, format!("time {time} is not finite"));
        }
        if time != self.state.time {
            self.state.time = time;
            self.state.outputs_current = false;
        }
        Status::Ok
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> Status {
        let call = Call::SetContinuousStates;
        if let Err(status) = self.check_phase(call) {
            return status;
        }
        let states = match self.continuous(call) {
            Ok(c) => c.states,
            Err(status) => return status,
        };
        if x.len() != states.len {
            return self.reject(call, format!("{} states given, the model has {}", x.len(), states.len));
        }
        if let Some(k) = x.iter().position(|v| !v.is_finite()) {
            let name = &self.definition.variables[states.at(k).value_reference as usize].name;
            return self.reject(call, format!("state {} ({name}) = {}: states must be finite; nothing was set", k + 1, x[k]));
        }
        let Some(model) = self.state.model.as_mut() else {
            return self.reject(call, "the model was not initialized");
        };
        let mut trial = model.clone();
        if let Err(e) = trial.set_continuous_states(x) {
            return self.reject(call, format!("{}; nothing was set", e.message));
        }
        *model = trial;
        self.state.outputs_current = false;
        Status::Ok
    }

    pub fn get_continuous_states(&mut self, out: &mut [f64]) -> Status {
        let call = Call::GetContinuousStates;
        if let Err(status) = self.initialized_for(call) {
            return status;
        }
        let states = match self.continuous(call) {
            Ok(c) => c.states,
            Err(status) => return status,
        };
        if out.len() != states.len {
            return self.reject(call, format!("room for {} states, the model has {}", out.len(), states.len));
        }
        if let Some(model) = self.state.model.as_ref() {
            model.get_continuous_states(out);
        }
        self.warned_status()
    }

    pub fn get_derivatives(&mut self, out: &mut [f64]) -> Status {
        let call = Call::GetDerivatives;
        if let Err(status) = self.initialized_for(call) {
            return status;
        }
        let derivatives = match self.continuous(call) {
            Ok(c) => c.derivatives,
            Err(status) => return status,
        };
        if out.len() != derivatives.len {
            return self.reject(call, format!("room for {} derivatives, the model has {}", out.len(), derivatives.len));
        }
        if self.state.phase != Phase::InitializationMode {
            if let Err(status) = self.evaluate_continuous(call) {
                return status;
            }
        } else if let Some(model) = self.state.model.as_mut() {
            // In Initialization Mode the values hold the initial outputs; evaluate on a copy.
            self.trial_values.clone_from(&self.state.values);
            if let Err(e) = model.evaluate_derivatives(&self.definition.io, &mut self.trial_values, self.state.time, &self.logger) {
                return self.reject(call, e.message);
            }
            out.copy_from_slice(self.trial_values.slice(derivatives));
            return self.warned_status();
        }
        out.copy_from_slice(self.state.values.slice(derivatives));
        self.warned_status()
    }

    /// The model has no event indicators: only `ni = 0` is a valid request.
    pub fn get_event_indicators(&mut self, ni: usize) -> Status {
        if let Err(status) = self.check_phase(Call::GetEventIndicators) {
            return status;
        }
        if ni != 0 {
            return self.reject(Call::GetEventIndicators, format!("{ni} event indicators asked for; the model has none"));
        }
        Status::Ok
    }

    /// The nominal value of each state, from the table.
    pub fn get_nominals(&self, out: &mut [f64]) -> Status {
        let call = Call::GetNominalsOfContinuousStates;
        if let Err(status) = self.check_phase(call) {
            return status;
        }
        let states = match self.continuous(call) {
            Ok(c) => c.states,
            Err(status) => return status,
        };
        if out.len() != states.len {
            return self.reject(call, format!("room for {} nominals, the model has {}", out.len(), states.len));
        }
        for (k, x) in out.iter_mut().enumerate() {
            *x = self.definition.variables[states.at(k).value_reference as usize].nominal.unwrap_or(1.0);
        }
        Status::Ok
    }

    pub fn enter_event_mode(&mut self) -> Status {
        if let Err(status) = self.check_phase(Call::EnterEventMode) {
            return status;
        }
        self.state.phase = Phase::EventMode;
        Status::Ok
    }

    /// The model has no discrete states and no time events: nothing to update, no
    /// next event (every field of `fmi2EventInfo` false).
    pub fn new_discrete_states(&mut self) -> Status {
        if let Err(status) = self.check_phase(Call::NewDiscreteStates) {
            return status;
        }
        Status::Ok
    }

    pub fn enter_continuous_time_mode(&mut self) -> Status {
        if let Err(status) = self.check_phase(Call::EnterContinuousTimeMode) {
            return status;
        }
        self.state.phase = Phase::ContinuousTimeMode;
        Status::Ok
    }

    /// The solver accepted a step; the model never asks for an event.
    pub fn completed_integrator_step(&mut self) -> Status {
        let call = Call::CompletedIntegratorStep;
        if let Err(status) = self.check_phase(call) {
            return status;
        }
        let Some(model) = self.state.model.as_mut() else {
            return self.reject(call, "the model was not initialized");
        };
        if let Err(e) = model.completed_integrator_step(&self.definition.io, &self.state.values, self.state.time, &self.logger) {
            return self.reject(call, e.message);
        }
        self.state.last_successful_time = self.state.time;
        self.warned_status()
    }

}
