//! One FMU instance: the FMI 2.0 Co-Simulation state machine and every check on
//! the calls a master makes, in safe Rust. The C boundary only translates
//! pointers to slices and statuses to `fmi2Status`.
//!
//! The phase table ([`Call::allowed_in`]) and the rules for when a variable may be
//! set ([`settable_in`]) are FMI 2.0's; what the instance does once a call is legal
//! (trial step, parameters on copies, direct-feedthrough outputs) is the
//! version-independent [`crate::fmi::instance_core`].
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

/// The phases in which the FMI 2.0 CS state machine allows `fmi2SetXXX`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SetPhase {
    Instantiated,
    Initialization,
    Stepping,
}

/// May `variable` be set in `phase` (FMI 2.0, section 4.2.4)?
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
    }
}

/// The states of the FMI 2.0 CS state machine an instance can be in (a
/// synchronous slave is never `stepInProgress` or `stepCanceled`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Phase {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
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
}

impl Call {
    /// May this call be made in `phase`? (FMI 2.0, section 4.2.4, the CS state table.)
    pub fn allowed_in(self, phase: Phase) -> bool {
        use Phase::*;
        match self {
            Call::SetDebugLogging | Call::Reset | Call::FreeFmuState => phase != Fatal,
            Call::SetupExperiment | Call::EnterInitializationMode => phase == Instantiated,
            Call::ExitInitializationMode => phase == InitializationMode,
            Call::Terminate => matches!(phase, StepComplete | StepFailed),
            Call::Get => matches!(phase, InitializationMode | StepComplete | StepFailed | Terminated | Error),
            Call::Set => matches!(phase, Instantiated | InitializationMode | StepComplete),
            Call::GetFmuState | Call::SetFmuState | Call::SerializeFmuState | Call::DeserializeFmuState => {
                phase != Fatal
            }
            Call::DoStep => phase == StepComplete,
            Call::GetStatus => matches!(phase, StepComplete | StepFailed | Terminated),
        }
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
        }
    }
}

/// Everything an FMU state holds: the instance less its logger and definition.
#[derive(Clone, Serialize, Deserialize)]
pub struct Snapshot<M> {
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
    pub fn new(definition: &Arc<Definition<M>>, logger: Logger) -> Self {
        let values = Values::from_start(&definition.variables);
        Instance {
            definition: Arc::clone(definition),
            logger,
            trial_values: values.clone(),
            state: Snapshot {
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
        if call.allowed_in(self.state.phase) {
            Ok(())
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
        self.state.phase = Phase::StepComplete;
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
        *self = Instance::new(&self.definition, logger);
        Status::Ok
    }

    /// Look up a value reference of the expected type.
    fn variable(&self, call: Call, value_reference: u32, var_type: VarType) -> Result<&Variable, Status> {
        match self.definition.variable(value_reference) {
            Some(v) if v.var_type == var_type => Ok(v),
            Some(v) => Err(self.reject(
                call,
                format!("value reference {value_reference} ({}) is a {:?}, not a {var_type:?}", v.name, v.var_type),
            )),
            None => Err(self.reject(call, format!("unknown value reference {value_reference}"))),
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
            Phase::StepComplete => {
                if let Some(model) = self.state.model.as_ref() {
                    let refreshed =
                        instance_core::refresh_outputs(&self.definition.io, model, &mut self.state.values, self.state.time, &self.logger);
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
        if phase == SetPhase::Stepping && tunable_changed {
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
        if phase != SetPhase::Stepping || input_changed {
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
        if phase != SetPhase::Stepping {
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
        if snapshot.values.real.len() != self.state.values.real.len()
            || snapshot.values.integer.len() != self.state.values.integer.len()
            || snapshot.values.boolean.len() != self.state.values.boolean.len()
            || snapshot.values.string.len() != self.state.values.string.len()
        {
            return Err(self.reject(Call::DeserializeFmuState, "the state does not fit this model's variables"));
        }
        Ok(snapshot)
    }
}
