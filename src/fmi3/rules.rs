//! The FMI 3.0 state machines of Co-Simulation without event mode and of Model
//! Exchange (sections 3.2 and 4.2 of the standard, for an FMU without clocks) and
//! FMI 3.0's names of functions, states and types: the one table every call of an
//! `fmi3*` function is checked against.
//!
//! After an error (section 2.2.3: "If a function returns fmi3Error, it is possible to
//! restore a previously retrieved FMU state by calling fmi3SetFMUState. Otherwise
//! fmi3FreeInstance or fmi3Reset must be called.") an instance is in
//! [`Phase::Error`], where this table allows `fmi3SetFMUState`, `fmi3Reset` and
//! `fmi3FreeInstance` (and what only hands back memory or prepares a restore:
//! `fmi3FreeFMUState`, `fmi3DeserializeFMUState`); every other call answers fmi3Error.

use crate::fmi::instance::{InterfaceType, Op, Phase, Rules};
use crate::fmi::variables::VarType;

pub static RULES: Rules = Rules {
    allowed,
    name,
    phase_name,
    type_name,
    error_is_final: true,
    time_not_before_event: true,
    after_error: "illegal call after an fmi3Error: the simulation cannot be continued; only fmi3SetFMUState \
                  (restoring an earlier state), fmi3Reset or fmi3FreeInstance may follow",
};

/// May `op` be called in `phase` of an instance of `kind`?
pub fn allowed(op: Op, kind: InterfaceType, phase: Phase) -> bool {
    use Phase::*;
    let cs = kind == InterfaceType::CoSimulation;
    let me = !cs;
    // Step Mode: between steps, and after a discarded step (which asks the importer to
    // terminate, or to restore a state and retry).
    let step_mode = matches!(phase, Step | StepDiscarded);
    let usable = !matches!(phase, Error | Fatal);
    // Model Exchange after initialization.
    let me_mode = matches!(phase, Event | ContinuousTime);
    match op {
        Op::SetDebugLogging => usable,
        Op::Reset | Op::SetFmuState | Op::FreeFmuState | Op::DeserializeFmuState => phase != Fatal,
        Op::GetFmuState | Op::SerializedFmuStateSize | Op::SerializeFmuState => usable,
        Op::SetupExperiment | Op::EnterInitializationMode => phase == Instantiated,
        Op::ExitInitializationMode => phase == Initialization,
        Op::Terminate => (cs && step_mode) || (me && me_mode),
        // Section 2.3.2: in Instantiated the start values (or the values set) are read.
        Op::Get(_) => matches!(phase, Instantiated | Initialization | Terminated) || (cs && step_mode) || (me && me_mode),
        Op::Set(_) => matches!(phase, Instantiated | Initialization) || (cs && phase == Step) || (me && me_mode),
        Op::DoStep => cs && phase == Step,
        // FMI 3.0 reports a step's outcome through fmi3DoStep's arguments.
        Op::GetStatus => false,
        Op::EnterEventMode => me && matches!(phase, Event | ContinuousTime),
        Op::UpdateDiscreteStates | Op::EnterContinuousTimeMode => me && phase == Event,
        Op::CompletedIntegratorStep | Op::SetContinuousStates => me && phase == ContinuousTime,
        Op::SetTime => me && matches!(phase, Event | ContinuousTime),
        Op::GetDerivatives | Op::GetEventIndicators | Op::GetContinuousStates => {
            me && matches!(phase, Initialization | Event | ContinuousTime | Terminated)
        }
        Op::GetNominalsOfContinuousStates => me && matches!(phase, Instantiated | Event | ContinuousTime | Terminated),
        Op::GetNumberOfContinuousStates | Op::GetNumberOfEventIndicators => me && usable,
        // Section 3.2 / 4.2 tables: Initialization, Event, Continuous-Time and Step Mode,
        // and Terminated; not Instantiated (no model yet) nor after an error.
        Op::GetDirectionalDerivative | Op::GetAdjointDerivative => {
            matches!(phase, Initialization | Terminated) || (cs && step_mode) || (me && me_mode)
        }
    }
}

pub fn name(op: Op) -> &'static str {
    match op {
        Op::SetDebugLogging => "fmi3SetDebugLogging",
        Op::SetupExperiment | Op::EnterInitializationMode => "fmi3EnterInitializationMode",
        Op::ExitInitializationMode => "fmi3ExitInitializationMode",
        Op::Terminate => "fmi3Terminate",
        Op::Reset => "fmi3Reset",
        Op::Get(VarType::Real) => "fmi3GetFloat64",
        Op::Get(VarType::Integer) => "fmi3GetInt32",
        Op::Get(VarType::Boolean) => "fmi3GetBoolean",
        Op::Get(VarType::String) => "fmi3GetString",
        Op::Set(VarType::Real) => "fmi3SetFloat64",
        Op::Set(VarType::Integer) => "fmi3SetInt32",
        Op::Set(VarType::Boolean) => "fmi3SetBoolean",
        Op::Set(VarType::String) => "fmi3SetString",
        Op::GetFmuState => "fmi3GetFMUState",
        Op::SetFmuState => "fmi3SetFMUState",
        Op::FreeFmuState => "fmi3FreeFMUState",
        Op::SerializedFmuStateSize => "fmi3SerializedFMUStateSize",
        Op::SerializeFmuState => "fmi3SerializeFMUState",
        Op::DeserializeFmuState => "fmi3DeserializeFMUState",
        Op::DoStep => "fmi3DoStep",
        Op::GetStatus => "fmi3DoStep",
        Op::EnterEventMode => "fmi3EnterEventMode",
        Op::UpdateDiscreteStates => "fmi3UpdateDiscreteStates",
        Op::EnterContinuousTimeMode => "fmi3EnterContinuousTimeMode",
        Op::CompletedIntegratorStep => "fmi3CompletedIntegratorStep",
        Op::SetTime => "fmi3SetTime",
        Op::SetContinuousStates => "fmi3SetContinuousStates",
        Op::GetDerivatives => "fmi3GetContinuousStateDerivatives",
        Op::GetEventIndicators => "fmi3GetEventIndicators",
        Op::GetContinuousStates => "fmi3GetContinuousStates",
        Op::GetNominalsOfContinuousStates => "fmi3GetNominalsOfContinuousStates",
        Op::GetNumberOfContinuousStates => "fmi3GetNumberOfContinuousStates",
        Op::GetNumberOfEventIndicators => "fmi3GetNumberOfEventIndicators",
        Op::GetDirectionalDerivative => "fmi3GetDirectionalDerivative",
        Op::GetAdjointDerivative => "fmi3GetAdjointDerivative",
    }
}

/// The state names of the FMI 3.0 text.
pub fn phase_name(phase: Phase) -> &'static str {
    match phase {
        Phase::Instantiated => "Instantiated",
        Phase::Initialization => "Initialization Mode",
        Phase::Step => "Step Mode",
        Phase::StepDiscarded => "Step Mode (after a discarded step)",
        Phase::Event => "Event Mode",
        Phase::ContinuousTime => "Continuous-Time Mode",
        Phase::Terminated => "Terminated",
        Phase::Error => "an error state (after fmi3Error)",
        Phase::Fatal => "a fatal state (after fmi3Fatal)",
    }
}

pub fn type_name(var_type: VarType) -> &'static str {
    match var_type {
        VarType::Real => "Float64",
        VarType::Integer => "Int32",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}
