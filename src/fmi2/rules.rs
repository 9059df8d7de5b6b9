//! The FMI 2.0 state machines of Co-Simulation and Model Exchange (the state tables
//! of sections 3.2.3 and 4.2.4) and FMI 2.0's names of calls, states and types: the
//! one table every call of an `fmi2*` function is checked against.

use crate::fmi::instance::{InterfaceType, Op, Phase, Rules};
use crate::fmi::variables::VarType;

pub static RULES: Rules = Rules {
    allowed,
    name,
    phase_name,
    type_name,
    // FMI 2.0 keeps an instance usable after an illegal call it refused (getters stay
    // available in its error state for diagnosis, section 2.1.3).
    error_is_final: false,
    time_not_before_event: false,
    after_error: "illegal call after an error: only fmi2GetXXX, fmi2SetFMUstate, fmi2Reset and fmi2FreeInstance may follow",
};

/// May `op` be called in `phase` of an instance of `kind`?
pub fn allowed(op: Op, kind: InterfaceType, phase: Phase) -> bool {
    use Phase::*;
    let cs = kind == InterfaceType::CoSimulation;
    let me = !cs;
    // Where the model's equations can be evaluated (ME's getters).
    let evaluable = matches!(phase, Initialization | Event | ContinuousTime | Terminated | Error);
    match op {
        Op::SetDebugLogging | Op::Reset | Op::FreeFmuState => phase != Fatal,
        Op::SetupExperiment | Op::EnterInitializationMode => phase == Instantiated,
        Op::ExitInitializationMode => phase == Initialization,
        Op::Terminate => matches!(phase, Step | StepDiscarded | Event | ContinuousTime),
        Op::Get(_) => matches!(phase, Initialization | Step | StepDiscarded | Event | ContinuousTime | Terminated | Error),
        Op::Set(_) => matches!(phase, Instantiated | Initialization | Step | Event | ContinuousTime),
        Op::GetFmuState
        | Op::SetFmuState
        | Op::SerializedFmuStateSize
        | Op::SerializeFmuState
        | Op::DeserializeFmuState => phase != Fatal,
        Op::DoStep => cs && phase == Step,
        Op::GetStatus => cs && matches!(phase, Step | StepDiscarded | Terminated),
        Op::EnterEventMode => me && matches!(phase, Event | ContinuousTime),
        Op::UpdateDiscreteStates | Op::EnterContinuousTimeMode => me && phase == Event,
        Op::CompletedIntegratorStep | Op::SetContinuousStates => me && phase == ContinuousTime,
        Op::SetTime => me && matches!(phase, Event | ContinuousTime),
        Op::GetDerivatives | Op::GetEventIndicators | Op::GetContinuousStates => me && evaluable,
        Op::GetNominalsOfContinuousStates => me && matches!(phase, Instantiated | Event | ContinuousTime | Terminated | Error),
        // FMI 2.0 has no such functions (the counts are in modelDescription.xml).
        Op::GetNumberOfContinuousStates | Op::GetNumberOfEventIndicators => false,
        // Section 3.2.3 and 4.2.4: wherever the getters are (the Jacobian at the values they read).
        Op::GetDirectionalDerivative => {
            matches!(phase, Initialization | Step | StepDiscarded | Event | ContinuousTime | Terminated | Error)
        }
        Op::GetAdjointDerivative => false,
    }
}

pub fn name(op: Op) -> &'static str {
    match op {
        Op::SetDebugLogging => "fmi2SetDebugLogging",
        Op::SetupExperiment => "fmi2SetupExperiment",
        Op::EnterInitializationMode => "fmi2EnterInitializationMode",
        Op::ExitInitializationMode => "fmi2ExitInitializationMode",
        Op::Terminate => "fmi2Terminate",
        Op::Reset => "fmi2Reset",
        Op::Get(VarType::Real) => "fmi2GetReal",
        Op::Get(VarType::Integer) => "fmi2GetInteger",
        Op::Get(VarType::Boolean) => "fmi2GetBoolean",
        Op::Get(VarType::String) => "fmi2GetString",
        Op::Set(VarType::Real) => "fmi2SetReal",
        Op::Set(VarType::Integer) => "fmi2SetInteger",
        Op::Set(VarType::Boolean) => "fmi2SetBoolean",
        Op::Set(VarType::String) => "fmi2SetString",
        Op::GetFmuState => "fmi2GetFMUstate",
        Op::SetFmuState => "fmi2SetFMUstate",
        Op::FreeFmuState => "fmi2FreeFMUstate",
        Op::SerializedFmuStateSize => "fmi2SerializedFMUstateSize",
        Op::SerializeFmuState => "fmi2SerializeFMUstate",
        Op::DeserializeFmuState => "fmi2DeSerializeFMUstate",
        Op::DoStep => "fmi2DoStep",
        Op::GetStatus => "fmi2GetXXXStatus",
        Op::EnterEventMode => "fmi2EnterEventMode",
        Op::UpdateDiscreteStates => "fmi2NewDiscreteStates",
        Op::EnterContinuousTimeMode => "fmi2EnterContinuousTimeMode",
        Op::CompletedIntegratorStep => "fmi2CompletedIntegratorStep",
        Op::SetTime => "fmi2SetTime",
        Op::SetContinuousStates => "fmi2SetContinuousStates",
        Op::GetDerivatives => "fmi2GetDerivatives",
        Op::GetEventIndicators => "fmi2GetEventIndicators",
        Op::GetContinuousStates => "fmi2GetContinuousStates",
        Op::GetNominalsOfContinuousStates => "fmi2GetNominalsOfContinuousStates",
        Op::GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
        Op::GetNumberOfContinuousStates | Op::GetNumberOfEventIndicators | Op::GetAdjointDerivative => {
            "(not an FMI 2.0 function)"
        }
    }
}

/// The state names of FMI 2.0's state machines.
pub fn phase_name(phase: Phase) -> &'static str {
    match phase {
        Phase::Instantiated => "Instantiated",
        Phase::Initialization => "InitializationMode",
        Phase::Step => "StepComplete",
        Phase::StepDiscarded => "StepFailed",
        Phase::Event => "EventMode",
        Phase::ContinuousTime => "ContinuousTimeMode",
        Phase::Terminated => "Terminated",
        Phase::Error => "Error",
        Phase::Fatal => "Fatal",
    }
}

pub fn type_name(var_type: VarType) -> &'static str {
    match var_type {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}
