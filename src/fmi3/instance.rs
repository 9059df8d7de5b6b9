//! What FMI 3.0 adds to the engine's get, set and step, in safe Rust: value
//! references of arrays (one reference, `n` values), `nValues` checked against them,
//! the `time` variable, and `fmi3DoStep`'s out-arguments.
//!
//! Every call is checked once, by the engine ([`Instance`], made with FMI 3.0's
//! [`RULES`](super::RULES)), which also keeps its guarantees: a rejected call changes
//! nothing, a rejected set stores nothing, a failed step keeps the last good state.

use super::Layout;
use crate::fmi::instance::{Instance, Op};
use crate::fmi::variables::VarType;
use crate::fmi::{Model, Status};

/// `fmi3EnterInitializationMode`: the experiment's times, and Initialization Mode, in
/// one call.
pub fn enter_initialization_mode<M: Model>(
    instance: &mut Instance<M>,
    tolerance: Option<f64>,
    start_time: f64,
    stop_time: Option<f64>,
) -> Status {
    match instance.setup_experiment(tolerance, start_time, stop_time) {
        Status::Ok => instance.enter_initialization_mode(),
        refused => refused,
    }
}

/// The table's value references behind FMI 3.0 ones, or the logged `Error`: an unknown
/// reference, the independent `time` where it cannot be set, or `n_values` that are not
/// the variables' element count.
fn expand<M: Model>(instance: &Instance<M>, layout: &Layout, op: Op, vrs: &[u32], n_values: usize) -> Result<Vec<u32>, Status> {
    let mut elements = Vec::with_capacity(n_values);
    for &vr in vrs {
        match layout.variable(vr) {
            Some(v) => elements.extend_from_slice(&v.elements),
            None if vr == layout.time => {
                return Err(instance.reject(
                    op,
                    format!("time (value reference {vr}) is the independent variable; the host sets it through the step or fmi3SetTime"),
                ));
            }
            None => return Err(instance.reject(op, format!("unknown value reference {vr}"))),
        }
    }
    if elements.len() != n_values {
        return Err(instance.reject(
            op,
            format!("nValues = {n_values}, but the {} value references hold {} values", vrs.len(), elements.len()),
        ));
    }
    Ok(elements)
}

/// `fmi3GetFloat64`: each variable's values in element order; `time` reads the FMU's time.
pub fn get_float64<M: Model>(instance: &mut Instance<M>, layout: &Layout, vrs: &[u32], out: &mut [f64]) -> Status {
    let op = Op::Get(VarType::Real);
    let mut at = 0;
    let mut worst = Status::Ok;
    for &vr in vrs {
        if vr == layout.time {
            // Read without the engine: the phase is checked here.
            if let Err(status) = instance.check_phase(op) {
                return status;
            }
            let Some(slot) = out.get_mut(at) else { return too_few(instance, out.len()) };
            *slot = instance.time();
            at += 1;
            continue;
        }
        let n = layout.variable(vr).map_or(0, |v| v.elements.len());
        let elements = match expand(instance, layout, op, &[vr], n) {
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

/// `fmi3GetDirectionalDerivative` (`adjoint` false) and `fmi3GetAdjointDerivative`
/// (`adjoint` true): the value references expanded to their elements (an array is
/// all of its elements, in order), the sizes and the rest checked by the engine.
pub fn derivative<M: Model>(
    instance: &mut Instance<M>,
    layout: &Layout,
    adjoint: bool,
    unknowns: &[u32],
    knowns: &[u32],
    seed: &[f64],
    sensitivity: &mut [f64],
) -> Status {
    let op = if adjoint { Op::GetAdjointDerivative } else { Op::GetDirectionalDerivative };
    let count = |vrs: &[u32]| vrs.iter().map(|&vr| layout.variable(vr).map_or(0, |v| v.elements.len())).sum();
    let (n_unknowns, n_knowns) = (count(unknowns), count(knowns));
    let unknowns = match expand(instance, layout, op, unknowns, n_unknowns) {
        Ok(e) => e,
        Err(status) => return status,
    };
    let knowns = match expand(instance, layout, op, knowns, n_knowns) {
        Ok(e) => e,
        Err(status) => return status,
    };
    if adjoint {
        instance.adjoint_derivative(&unknowns, &knowns, seed, sensitivity)
    } else {
        instance.directional_derivative(&unknowns, &knowns, seed, sensitivity)
    }
}

fn too_few<M: Model>(instance: &Instance<M>, n_values: usize) -> Status {
    instance.reject(Op::Get(VarType::Real), format!("nValues = {n_values} does not match the variables' element count"))
}

/// A get or set through the table's value references: `vrs` expanded to their
/// `n_values` elements, then `access` on the engine (which checks the phase).
fn through_table<M: Model>(
    instance: &mut Instance<M>,
    layout: &Layout,
    op: Op,
    vrs: &[u32],
    n_values: usize,
    access: impl FnOnce(&mut Instance<M>, &[u32]) -> Status,
) -> Status {
    match expand(instance, layout, op, vrs, n_values) {
        Ok(elements) => access(instance, &elements),
        Err(status) => status,
    }
}

/// `fmi3SetFloat64`: all or nothing, as the engine's set.
pub fn set_float64<M: Model>(instance: &mut Instance<M>, layout: &Layout, vrs: &[u32], values: &[f64]) -> Status {
    through_table(instance, layout, Op::Set(VarType::Real), vrs, values.len(), |i, elements| i.set_real(elements, values))
}

/// The getters and setters of the other types the table has: scalars only (no Int32,
/// Boolean or String arrays are declared), so the value references are the table's.
pub fn get_int32<M: Model>(instance: &mut Instance<M>, layout: &Layout, vrs: &[u32], out: &mut [i32]) -> Status {
    through_table(instance, layout, Op::Get(VarType::Integer), vrs, out.len(), |i, elements| i.get_integer(elements, out))
}

pub fn set_int32<M: Model>(instance: &mut Instance<M>, layout: &Layout, vrs: &[u32], values: &[i32]) -> Status {
    through_table(instance, layout, Op::Set(VarType::Integer), vrs, values.len(), |i, elements| i.set_integer(elements, values))
}

pub fn get_boolean<M: Model>(instance: &mut Instance<M>, layout: &Layout, vrs: &[u32], out: &mut [bool]) -> Status {
    through_table(instance, layout, Op::Get(VarType::Boolean), vrs, out.len(), |i, elements| i.get_boolean(elements, out))
}

pub fn set_boolean<M: Model>(instance: &mut Instance<M>, layout: &Layout, vrs: &[u32], values: &[bool]) -> Status {
    through_table(instance, layout, Op::Set(VarType::Boolean), vrs, values.len(), |i, elements| i.set_boolean(elements, values))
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
    let status = instance.do_step(communication_point, step);
    let outcome = StepOutcome {
        terminate_simulation: status == Status::Discard,
        last_successful_time: instance.time(),
    };
    (status, outcome)
}

#[cfg(test)]
mod tests {
    use crate::fmi::instance::{InterfaceType, Op, Phase};
    use crate::fmi::variables::VarType;
    use crate::fmi3::rules::allowed;

    #[test]
    fn the_phase_table_is_fmi3_co_simulation_without_event_mode() {
        use Phase::*;
        let cs = InterfaceType::CoSimulation;
        let expect = [
            (Op::EnterInitializationMode, vec![Instantiated]),
            (Op::ExitInitializationMode, vec![Initialization]),
            (Op::DoStep, vec![Step]),
            (Op::Terminate, vec![Step, StepDiscarded]),
            (Op::Get(VarType::Real), vec![Instantiated, Initialization, Step, StepDiscarded, Terminated]),
            (Op::Set(VarType::Real), vec![Instantiated, Initialization, Step]),
            (Op::Reset, vec![Instantiated, Initialization, Step, StepDiscarded, Event, ContinuousTime, Terminated, Error]),
            (Op::SetFmuState, vec![Instantiated, Initialization, Step, StepDiscarded, Event, ContinuousTime, Terminated, Error]),
            (Op::GetFmuState, vec![Instantiated, Initialization, Step, StepDiscarded, Event, ContinuousTime, Terminated]),
            (Op::GetNumberOfContinuousStates, vec![]),
            (Op::GetNumberOfEventIndicators, vec![]),
            (Op::SetTime, vec![]),
        ];
        for (op, allowed_in) in expect {
            for phase in Phase::ALL {
                assert_eq!(allowed(op, cs, phase), allowed_in.contains(&phase), "{op:?} in {phase:?}");
            }
        }
    }
}
