//! The FMI 3.0 Co-Simulation state machine over the instance engine, in safe Rust.
//!
//! FMI 3.0 CS without event mode has the states of FMI 2.0 CS under other names
//! (Step Mode for stepComplete; a discarded step stays in Step Mode and reports
//! `terminateSimulation`), so the engine ([`crate::fmi2::instance::Instance`]) keeps
//! the phase, and this module decides with FMI 3.0's own table ([`Call3::allowed_in`])
//! which call is legal, before the engine does the work with every guarantee it has:
//! a rejected call changes nothing, a rejected set stores nothing, a failed step keeps
//! the last good state. What FMI 3.0 adds is here: value references of arrays (one
//! reference, `n` values), `nValues` checked against them, and the `time` variable.

use super::Layout;
use crate::fmi::Status;
use crate::fmi::Model;
use crate::fmi2::instance::{Instance, Phase};

/// The FMI 3.0 calls whose legality depends on the state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Call3 {
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    Get,
    Set,
    DoStep,
    FmuState,
    SetDebugLogging,
}

impl Call3 {
    /// FMI 3.0, sections 3.2 (Model Exchange) and 4.2 (Co-Simulation without event mode):
    /// which call each state allows. `StepFailed` is the engine's record of a discarded
    /// step; FMI 3.0 calls it Step Mode. The Model Exchange calls proper (set time and
    /// states, derivatives, the mode changes) are FMI 2.0's, checked by the engine.
    pub fn allowed_in(self, phase: Phase) -> bool {
        use Phase::*;
        let step_mode = matches!(phase, StepComplete | StepFailed);
        match self {
            Call3::EnterInitializationMode => phase == Instantiated,
            Call3::ExitInitializationMode => phase == InitializationMode,
            Call3::Terminate => step_mode || matches!(phase, EventMode | ContinuousTimeMode),
            Call3::Reset | Call3::FmuState | Call3::SetDebugLogging => phase != Fatal,
            Call3::Get => {
                phase == InitializationMode || step_mode || matches!(phase, EventMode | ContinuousTimeMode | Terminated | Error)
            }
            Call3::Set => matches!(phase, Instantiated | InitializationMode | StepComplete | EventMode | ContinuousTimeMode),
            Call3::DoStep => phase == StepComplete,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Call3::EnterInitializationMode => "fmi3EnterInitializationMode",
            Call3::ExitInitializationMode => "fmi3ExitInitializationMode",
            Call3::Terminate => "fmi3Terminate",
            Call3::Reset => "fmi3Reset",
            Call3::Get => "fmi3GetXXX",
            Call3::Set => "fmi3SetXXX",
            Call3::DoStep => "fmi3DoStep",
            Call3::FmuState => "fmi3GetFMUState/SetFMUState/...",
            Call3::SetDebugLogging => "fmi3SetDebugLogging",
        }
    }
}

/// `Ok(())` if `call` is legal in the engine's phase, else the logged `Error`.
pub fn check<M: Model>(instance: &Instance<M>, call: Call3) -> Result<(), Status> {
    if call.allowed_in(instance.phase()) {
        Ok(())
    } else {
        let phase = match instance.phase() {
            Phase::StepComplete | Phase::StepFailed => "StepMode".to_string(),
            other => format!("{other:?}"),
        };
        instance.logger.error(&format!("{}: illegal call in state {phase}", call.name()));
        Err(Status::Error)
    }
}

/// `fmi3EnterInitializationMode`: FMI 2.0's `fmi2SetupExperiment` and
/// `fmi2EnterInitializationMode` in one call.
pub fn enter_initialization_mode<M: Model>(
    instance: &mut Instance<M>,
    tolerance: Option<f64>,
    start_time: f64,
    stop_time: Option<f64>,
) -> Status {
    if let Err(status) = check(instance, Call3::EnterInitializationMode) {
        return status;
    }
    match instance.setup_experiment(tolerance, start_time, stop_time) {
        Status::Ok => instance.enter_initialization_mode(),
        refused => refused,
    }
}

/// The table's value references behind FMI 3.0 ones, or the logged `Error`: an unknown
/// reference, the independent `time` where it cannot be set, or `n_values` that are not
/// the variables' element count.
fn expand<M: Model>(instance: &Instance<M>, layout: &Layout, call: Call3, vrs: &[u32], n_values: usize) -> Result<Vec<u32>, Status> {
    let mut elements = Vec::with_capacity(n_values);
    for &vr in vrs {
        match layout.variable(vr) {
            Some(v) => elements.extend_from_slice(&v.elements),
            None if vr == layout.time => {
                instance.logger.error(&format!("{}: time (value reference {vr}) is the independent variable; the host sets it through the step", call.name()));
                return Err(Status::Error);
            }
            None => {
                instance.logger.error(&format!("{}: unknown value reference {vr}", call.name()));
                return Err(Status::Error);
            }
        }
    }
    if elements.len() != n_values {
        instance.logger.error(&format!(
            "{}: nValues = {n_values}, but the {} value references hold {} values",
            call.name(),
            vrs.len(),
            elements.len()
        ));
        return Err(Status::Error);
    }
    Ok(elements)
}

/// `fmi3GetFloat64`: each variable's values in element order; `time` reads the FMU's time.
pub fn get_float64<M: Model>(instance: &mut Instance<M>, layout: &Layout, vrs: &[u32], out: &mut [f64]) -> Status {
    if let Err(status) = check(instance, Call3::Get) {
        return status;
    }
    let mut at = 0;
    let mut worst = Status::Ok;
    for &vr in vrs {
        if vr == layout.time {
            let Some(slot) = out.get_mut(at) else { return too_few(instance, out.len()) };
            *slot = instance.time();
            at += 1;
            continue;
        }
        let elements = match expand(instance, layout, Call3::Get, &[vr], layout.variable(vr).map_or(0, |v| v.elements.len())) {
            Ok(e) => e,
            Err(status) => return status,
        };
        let Some(slice) = out.get_mut(at..at + elements.len()) else { return too_few(instance, out.len()) };
        let status = instance.get_real(&elements, slice);
        if status > Status::Warning {
            return status;
        }
        worst = worst.max(status);
        at += elements.len();
    }
    if at != out.len() {
        return too_few(instance, out.len());
    }
    worst
}

fn too_few<M: Model>(instance: &Instance<M>, n_values: usize) -> Status {
    instance.logger.error(&format!("fmi3GetFloat64: nValues = {n_values} does not match the variables' element count"));
    Status::Error
}

/// A get or set through the table's value references: `call` checked against the
/// phase, `vrs` expanded to their `n_values` elements, then `access` on the engine.
fn through_table<M: Model>(
    instance: &mut Instance<M>,
    layout: &Layout,
    call: Call3,
    vrs: &[u32],
    n_values: usize,
    access: impl FnOnce(&mut Instance<M>, &[u32]) -> Status,
) -> Status {
    if let Err(status) = check(instance, call) {
        return status;
    }
    match expand(instance, layout, call, vrs, n_values) {
        Ok(elements) => access(instance, &elements),
        Err(status) => status,
    }
}

/// `fmi3SetFloat64`: all or nothing, as the engine's set.
pub fn set_float64<M: Model>(instance: &mut Instance<M>, layout: &Layout, vrs: &[u32], values: &[f64]) -> Status {
    through_table(instance, layout, Call3::Set, vrs, values.len(), |i, elements| i.set_real(elements, values))
}

/// The getters and setters of the other types the table has: scalars only (no Int32,
/// Boolean or String arrays are declared), so the value references are the table's.
pub fn get_int32<M: Model>(instance: &mut Instance<M>, layout: &Layout, vrs: &[u32], out: &mut [i32]) -> Status {
    through_table(instance, layout, Call3::Get, vrs, out.len(), |i, elements| i.get_integer(elements, out))
}

pub fn set_int32<M: Model>(instance: &mut Instance<M>, layout: &Layout, vrs: &[u32], values: &[i32]) -> Status {
    through_table(instance, layout, Call3::Set, vrs, values.len(), |i, elements| i.set_integer(elements, values))
}

pub fn get_boolean<M: Model>(instance: &mut Instance<M>, layout: &Layout, vrs: &[u32], out: &mut [bool]) -> Status {
    through_table(instance, layout, Call3::Get, vrs, out.len(), |i, elements| i.get_boolean(elements, out))
}

pub fn set_boolean<M: Model>(instance: &mut Instance<M>, layout: &Layout, vrs: &[u32], values: &[bool]) -> Status {
    through_table(instance, layout, Call3::Set, vrs, values.len(), |i, elements| i.set_boolean(elements, values))
}

/// What `fmi3DoStep` reports besides its status.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepOutcome {
    pub terminate_simulation: bool,
    pub last_successful_time: f64,
}

/// `fmi3DoStep`: the engine's step; a discarded step asks the master to stop (it may
/// instead restore an FMU state and retry with a shorter step).
pub fn do_step<M: Model>(instance: &mut Instance<M>, communication_point: f64, step: f64) -> (Status, StepOutcome) {
    if let Err(status) = check(instance, Call3::DoStep) {
        return (status, StepOutcome { terminate_simulation: false, last_successful_time: instance.time() });
    }
    let status = instance.do_step(communication_point, step);
    let outcome = StepOutcome {
        terminate_simulation: status == Status::Discard,
        last_successful_time: instance.time(),
    };
    (status, outcome)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_phase_table_is_fmi3_co_simulation_without_event_mode() {
        use Phase::*;
        let expect = [
            (Call3::EnterInitializationMode, vec![Instantiated]),
            (Call3::ExitInitializationMode, vec![InitializationMode]),
            (Call3::DoStep, vec![StepComplete]),
            (Call3::Terminate, vec![StepComplete, StepFailed, EventMode, ContinuousTimeMode]),
            (Call3::Get, vec![InitializationMode, StepComplete, StepFailed, EventMode, ContinuousTimeMode, Terminated, Error]),
            (Call3::Set, vec![Instantiated, InitializationMode, StepComplete, EventMode, ContinuousTimeMode]),
            (Call3::Reset, vec![Instantiated, InitializationMode, StepComplete, StepFailed, EventMode, ContinuousTimeMode, Terminated, Error]),
        ];
        for (call, allowed) in expect {
            for phase in [Instantiated, InitializationMode, StepComplete, StepFailed, EventMode, ContinuousTimeMode, Terminated, Error, Fatal] {
                assert_eq!(call.allowed_in(phase), allowed.contains(&phase), "{call:?} in {phase:?}");
            }
        }
    }
}
