//! The thin FMI 3.0 C boundary: the `fmi3*` functions of one model, beside the other
//! version's functions in the same library (the names differ, so one cdylib serves
//! both versions; each FMU's modelDescription.xml tells the host which to call).
//!
//! An `fmi3Instance` is the version-neutral [`Component`](core::Component) with this
//! version's array [`Layout`](super::Layout); the panic guard, the pointer helpers and
//! the FMU-state registry are [`crate::fmi::boundary`]'s, so `unsafe` is again only
//! where a raw pointer becomes a slice, string or reference.
#![allow(unsafe_code)]

use std::ffi::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::Arc;

use fmi_sys::fmi3::*;

use super::instance as i3;
use super::{Layout, RULES};
use crate::fmi::boundary::{self as core, c_text, slice, slice_mut, text};
use crate::fmi::instance::{Instance, InterfaceType, Op};
use crate::fmi::logging::{Category, LogSink, Logger, NoSink};
use crate::fmi::variables::VarType;
use crate::fmi::{Model, Status, TokenCache};

/// What `fmi3Instance` points to.
pub type Component<M> = core::Component<M, Arc<Layout>>;

fn status_to_c(status: Status) -> fmi3Status {
    match status {
        Status::Ok => fmi3Status_fmi3OK,
        Status::Warning => fmi3Status_fmi3Warning,
        Status::Discard => fmi3Status_fmi3Discard,
        Status::Error => fmi3Status_fmi3Error,
        // FMI 3.0 has no pending steps; nothing here returns one.
        Status::Fatal | Status::Pending => fmi3Status_fmi3Fatal,
    }
}

/// The host's `logMessage` callback (FMI 3.0 passes the message itself, no format).
struct HostSink {
    callback: fmi3LogMessageCallback,
    environment: fmi3InstanceEnvironment,
}

impl LogSink for HostSink {
    fn log(&self, status: Status, category: Category, message: &str) {
        let Some(callback) = self.callback else { return };
        let category = c_text(category.name());
        let message = c_text(message);
        // SAFETY: the host gave this callback and environment at instantiation and they
        // stay valid until fmi3FreeInstance; both strings are NUL-terminated.
        unsafe { callback(self.environment, status_to_c(status), category.as_ptr(), message.as_ptr()) };
    }
}

/// The component behind `c`.
///
/// # Safety
/// `c` is null or a live instance of `M` made by this module.
unsafe fn component<'a, M: Model>(c: fmi3Instance) -> Option<&'a mut Component<M>> {
    // SAFETY: the function's contract.
    unsafe { core::component::<M, Arc<Layout>>(c) }
}

/// [`core::guarded`], its status as `fmi3Status`.
fn with<M: Model>(component: Option<&mut Component<M>>, function: &str, body: impl FnOnce(&mut Component<M>) -> Status) -> fmi3Status {
    status_to_c(core::guarded(component, function, body))
}

pub fn get_version() -> *const c_char {
    c"3.0".as_ptr()
}

/// An instance of `kind` after the checks every instantiation makes (name, token), or
/// null with the reason logged.
fn instantiate<M: Model>(
    function: &str,
    name: &str,
    token: &str,
    kind: InterfaceType,
    logger: Logger,
    cache: &TokenCache,
) -> fmi3Instance {
    let refuse = |why: String| {
        logger.error(&format!("{function}: {why}"));
        std::ptr::null_mut()
    };
    if !core::valid_instance_name(name) {
        return refuse(format!(
            "instanceName {name:?} is missing or white space only: it needs a character that is not white space"
        ));
    }
    // Built per instance and owned by it: a static in a library the host unloads is
    // never dropped, so its heap would be lost at every unload. Only the token's 16
    // bytes are kept, in `cache`.
    let (definition, layout) = super::definition::<M>(cache);
    if kind == InterfaceType::ModelExchange && M::continuous_states(&definition.io).is_none() {
        return refuse(format!("{} provides Co-Simulation only", M::INFO.model_identifier));
    }
    if token != definition.token {
        return refuse(format!(
            "instantiationToken {token:?} does not match this FMU's {}; the modelDescription.xml is from another build",
            definition.token
        ));
    }
    let instance = Instance::of_type(&Arc::new(definition), &RULES, logger, kind);
    Component::<M>::new(instance, Arc::new(layout)).into_handle() as fmi3Instance
}

/// # Safety
/// The arguments follow `fmi3InstantiateModelExchange`'s contract: each string is null
/// or NUL-terminated.
pub unsafe fn instantiate_model_exchange<M: Model>(
    instance_name: fmi3String,
    token: fmi3String,
    logging_on: fmi3Boolean,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    cache: &TokenCache,
) -> fmi3Instance {
    let created = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: both are null or NUL-terminated (the contract).
        let (name, token) = unsafe { (text(instance_name), text(token)) };
        let sink: Box<dyn LogSink> = match log_message {
            Some(_) => Box::new(HostSink { callback: log_message, environment }),
            None => Box::new(NoSink),
        };
        let logger = Logger::new(sink, logging_on);
        instantiate::<M>(
            "fmi3InstantiateModelExchange",
            &name.unwrap_or_default(),
            &token.unwrap_or_default(),
            InterfaceType::ModelExchange,
            logger,
            cache,
        )
    }));
    created.unwrap_or(std::ptr::null_mut())
}

/// The Model Exchange calls without pointers.
#[derive(Clone, Copy)]
pub enum MeCall {
    EnterContinuousTimeMode,
    EnterEventMode,
    SetTime(fmi3Float64),
}

/// # Safety
/// `c` is null or a live instance of `M` made by this module.
pub unsafe fn me_call<M: Model>(c: fmi3Instance, call: MeCall) -> fmi3Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    let op = match call {
        MeCall::EnterContinuousTimeMode => Op::EnterContinuousTimeMode,
        MeCall::EnterEventMode => Op::EnterEventMode,
        MeCall::SetTime(_) => Op::SetTime,
    };
    with(component, super::rules::name(op), |comp| match call {
        MeCall::EnterContinuousTimeMode => comp.instance.enter_continuous_time_mode(),
        MeCall::EnterEventMode => comp.instance.enter_event_mode(),
        MeCall::SetTime(t) => comp.instance.set_time(t),
    })
}

/// # Safety
/// `c` is null or a live instance of `M`; the six out-arguments are null or writable.
#[allow(clippy::too_many_arguments)]
pub unsafe fn update_discrete_states<M: Model>(
    c: fmi3Instance,
    need_update: *mut fmi3Boolean,
    terminate: *mut fmi3Boolean,
    nominals_changed: *mut fmi3Boolean,
    values_changed: *mut fmi3Boolean,
    next_time_defined: *mut fmi3Boolean,
    next_time: *mut fmi3Float64,
) -> fmi3Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    with(component, "fmi3UpdateDiscreteStates", |comp| {
        // SAFETY: each is null or writable (the contract).
        let outs = unsafe {
            (need_update.as_mut(), terminate.as_mut(), nominals_changed.as_mut(), values_changed.as_mut(), next_time_defined.as_mut(), next_time.as_mut())
        };
        let (Some(a), Some(b), Some(c), Some(d), Some(e), Some(f)) = outs else {
            return comp.instance.reject(Op::UpdateDiscreteStates, "an output argument is a null pointer");
        };
        let status = comp.instance.new_discrete_states();
        if status <= Status::Warning {
            // No discrete states, no time events.
            (*a, *b, *c, *d, *e, *f) = (false, false, false, false, false, 0.0);
        }
        status
    })
}

/// # Safety
/// `c` is null or a live instance of `M`; the two flags are null or writable.
pub unsafe fn completed_integrator_step<M: Model>(c: fmi3Instance, enter_event_mode: *mut fmi3Boolean, terminate: *mut fmi3Boolean) -> fmi3Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    with(component, "fmi3CompletedIntegratorStep", |comp| {
        // SAFETY: both are null or writable (the contract).
        let (Some(event), Some(stop)) = (unsafe { (enter_event_mode.as_mut(), terminate.as_mut()) }) else {
            return comp.instance.reject(Op::CompletedIntegratorStep, "enterEventMode or terminateSimulation is a null pointer");
        };
        let status = comp.instance.completed_integrator_step();
        if status <= Status::Warning {
            (*event, *stop) = (false, false);
        }
        status
    })
}

/// The four ME getters of one real array and `fmi3SetContinuousStates`.
pub enum StateArray {
    Derivatives,
    EventIndicators,
    States,
    Nominals,
}

/// # Safety
/// `c` is null or a live instance of `M`; `out` points to `n` writable values.
pub unsafe fn get_state_array<M: Model>(c: fmi3Instance, which: StateArray, out: *mut fmi3Float64, n: usize) -> fmi3Status {
    let op = match which {
        StateArray::Derivatives => Op::GetDerivatives,
        StateArray::EventIndicators => Op::GetEventIndicators,
        StateArray::States => Op::GetContinuousStates,
        StateArray::Nominals => Op::GetNominalsOfContinuousStates,
    };
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    with(component, super::rules::name(op), |comp| {
        // SAFETY: `out` points to `n` writable values (the contract).
        let Some(out) = (unsafe { slice_mut(out, n) }) else {
            return comp.instance.reject(op, "the output array is a null pointer");
        };
        match which {
            StateArray::Derivatives => comp.instance.get_derivatives(out),
            StateArray::EventIndicators => comp.instance.get_event_indicators(out.len()),
            StateArray::States => comp.instance.get_continuous_states(out),
            StateArray::Nominals => comp.instance.get_nominals(out),
        }
    })
}

/// # Safety
/// `c` is null or a live instance of `M`; `x` points to `n` values.
pub unsafe fn set_continuous_states<M: Model>(c: fmi3Instance, x: *const fmi3Float64, n: usize) -> fmi3Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    with(component, "fmi3SetContinuousStates", |comp| {
        // SAFETY: `x` points to `n` values (the contract).
        let Some(x) = (unsafe { slice(x, n) }) else {
            return comp.instance.reject(Op::SetContinuousStates, "x is a null pointer");
        };
        comp.instance.set_continuous_states(x)
    })
}

/// `fmi3GetNumberOfContinuousStates` / `…EventIndicators` (Model Exchange only): from
/// the table.
///
/// # Safety
/// `c` is null or a live instance of `M`; `n` is null or writable.
pub unsafe fn get_count<M: Model>(c: fmi3Instance, states: bool, n: *mut usize) -> fmi3Status {
    let op = if states { Op::GetNumberOfContinuousStates } else { Op::GetNumberOfEventIndicators };
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    with(component, super::rules::name(op), |comp| {
        if let Err(status) = comp.instance.check_phase(op) {
            return status;
        }
        // SAFETY: `n` is null or writable (the contract).
        let Some(n) = (unsafe { n.as_mut() }) else {
            return comp.instance.reject(op, "the count is a null pointer");
        };
        let io = &comp.instance.definition().io;
        *n = if states { M::continuous_states(io).map_or(0, |c| c.states.len) } else { 0 };
        Status::Ok
    })
}

/// # Safety
/// The arguments follow `fmi3InstantiateCoSimulation`'s contract: each string is null
/// or NUL-terminated, `required` points to `n_required` value references.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_co_simulation<M: Model>(
    instance_name: fmi3String,
    token: fmi3String,
    _resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    early_return_allowed: fmi3Boolean,
    _required: *const fmi3ValueReference,
    n_required: usize,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    _intermediate_update: fmi3IntermediateUpdateCallback,
    cache: &TokenCache,
) -> fmi3Instance {
    let created = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `instanceName` is null or NUL-terminated (the contract).
        let name = unsafe { text(instance_name) }.unwrap_or_default();
        let sink: Box<dyn LogSink> = match log_message {
            Some(_) => Box::new(HostSink { callback: log_message, environment }),
            None => Box::new(NoSink),
        };
        let logger = Logger::new(sink, logging_on);
        if event_mode_used {
            logger.error(&format!(
                "fmi3InstantiateCoSimulation: {} has no event mode (hasEventMode=\"false\")",
                M::INFO.model_identifier
            ));
            return std::ptr::null_mut();
        }
        if early_return_allowed || n_required > 0 {
            logger.event("fmi3InstantiateCoSimulation: early return and intermediate variables are not provided; steps run whole");
        }
        // SAFETY: `instantiationToken` is null or NUL-terminated (the contract).
        let given = unsafe { text(token) }.unwrap_or_default();
        instantiate::<M>("fmi3InstantiateCoSimulation", &name, &given, InterfaceType::CoSimulation, logger, cache)
    }));
    created.unwrap_or(std::ptr::null_mut())
}

/// `fmi3InstantiateScheduledExecution`: not provided; says so through the callback if
/// there is one.
///
/// # Safety
/// `log_message`, if set, is callable with `environment`.
pub unsafe fn refuse_instantiation<M: Model>(
    function: &str,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    let sink = HostSink { callback: log_message, environment };
    let _ = catch_unwind(AssertUnwindSafe(|| {
        sink.log(
            Status::Error,
            Category::Error,
            &format!("{function}: {} provides no Scheduled Execution", M::INFO.model_identifier),
        )
    }));
    std::ptr::null_mut()
}

/// # Safety
/// `c` is null or a live instance of `M` made by this module.
#[allow(clippy::too_many_arguments)]
pub unsafe fn enter_initialization_mode<M: Model>(
    c: fmi3Instance,
    tolerance_defined: fmi3Boolean,
    tolerance: fmi3Float64,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> fmi3Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    with(component, "fmi3EnterInitializationMode", |comp| {
        i3::enter_initialization_mode(
            &mut comp.instance,
            tolerance_defined.then_some(tolerance),
            start_time,
            stop_time_defined.then_some(stop_time),
        )
    })
}

/// # Safety
/// `c` is null or a live instance of `M` made by this module.
pub unsafe fn simple_call<M: Model>(c: fmi3Instance, call: Op) -> fmi3Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    with(component, super::rules::name(call), |comp| {
        comp.instance.logger.call(|| super::rules::name(call).to_string());
        match call {
            Op::ExitInitializationMode => comp.instance.exit_initialization_mode(),
            Op::Terminate => comp.instance.terminate(),
            Op::Reset => comp.instance.reset(),
            other => comp.instance.reject(other, "not a simple call"),
        }
    })
}

/// `fmi3EnterStepMode`: this FMU has no event mode, so a Co-Simulation instance is in
/// Step Mode after initialization already; a Model Exchange instance has no Step Mode.
///
/// # Safety
/// `c` is null or a live instance of `M`.
pub unsafe fn enter_step_mode<M: Model>(c: fmi3Instance) -> fmi3Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    with(component, "fmi3EnterStepMode", |comp| {
        let why = match comp.instance.interface_type() {
            InterfaceType::CoSimulation => {
                "the FMU has no event mode (hasEventMode=\"false\"): a Co-Simulation instance is in Step Mode after fmi3ExitInitializationMode"
            }
            InterfaceType::ModelExchange => {
                "not a function of Model Exchange, and this instance was instantiated as Model Exchange"
            }
        };
        comp.instance.logger.error(&format!("fmi3EnterStepMode: {why}"));
        Status::Error
    })
}

/// The array layout of the instance.
fn layout<M: Model>(comp: &Component<M>) -> Arc<Layout> {
    Arc::clone(&comp.view)
}

macro_rules! accessor {
    (get $name:ident, $c:ty, $rust:ty, $var_type:expr, $engine:path, $to_c:expr) => {
        /// # Safety
        /// `c` is null or a live instance of `M`; `vr` points to `nvr` value references,
        /// `values` to `n_values` writable values.
        pub unsafe fn $name<M: Model>(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut $c, n_values: usize) -> fmi3Status {
            // SAFETY: `c`'s contract.
            let component = unsafe { component::<M>(c) };
            with(component, stringify!($name), |comp| {
                // SAFETY: the arrays' lengths are the contract's.
                let (Some(vr), Some(values)) = (unsafe { (slice(vr, nvr), slice_mut(values, n_values)) }) else {
                    return comp.instance.reject(Op::Get($var_type), "valueReferences or values is a null pointer");
                };
                let layout = layout(comp);
                let mut buffer: Vec<$rust> = vec![Default::default(); n_values];
                let status = $engine(&mut comp.instance, &layout, vr, &mut buffer);
                if status <= Status::Warning {
                    for (out, x) in values.iter_mut().zip(buffer) {
                        *out = $to_c(x);
                    }
                }
                status
            })
        }
    };
    (set $name:ident, $c:ty, $var_type:expr, $engine:path, $from_c:expr) => {
        /// # Safety
        /// `c` is null or a live instance of `M`; `vr` points to `nvr` value references,
        /// `values` to `n_values` values.
        pub unsafe fn $name<M: Model>(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const $c, n_values: usize) -> fmi3Status {
            // SAFETY: `c`'s contract.
            let component = unsafe { component::<M>(c) };
            with(component, stringify!($name), |comp| {
                // SAFETY: the arrays' lengths are the contract's.
                let (Some(vr), Some(values)) = (unsafe { (slice(vr, nvr), slice(values, n_values)) }) else {
                    return comp.instance.reject(Op::Set($var_type), "valueReferences or values is a null pointer");
                };
                comp.instance.logger.call(|| format!("{}(vr {vr:?})", stringify!($name)));
                let layout = layout(comp);
                let converted: Vec<_> = values.iter().map(|&x| $from_c(x)).collect();
                $engine(&mut comp.instance, &layout, vr, &converted)
            })
        }
    };
}

/// # Safety
/// `c` is null or a live instance of `M`; `unknowns` points to `n_unknowns` value
/// references, `knowns` to `n_knowns`, `seed` to `n_seed` values and `sensitivity` to
/// `n_sensitivity` writable ones.
#[allow(clippy::too_many_arguments)]
pub unsafe fn derivative<M: Model>(
    c: fmi3Instance,
    adjoint: bool,
    unknowns: *const fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const fmi3ValueReference,
    n_knowns: usize,
    seed: *const fmi3Float64,
    n_seed: usize,
    sensitivity: *mut fmi3Float64,
    n_sensitivity: usize,
) -> fmi3Status {
    let function = if adjoint { "fmi3GetAdjointDerivative" } else { "fmi3GetDirectionalDerivative" };
    let op = if adjoint { Op::GetAdjointDerivative } else { Op::GetDirectionalDerivative };
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    with(component, function, |comp| {
        // SAFETY: the arrays' lengths are the contract's.
        let arrays = unsafe {
            (slice(unknowns, n_unknowns), slice(knowns, n_knowns), slice(seed, n_seed), slice_mut(sensitivity, n_sensitivity))
        };
        let (Some(unknowns), Some(knowns), Some(seed), Some(sensitivity)) = arrays else {
            return comp.instance.reject(op, "unknowns, knowns, seed or sensitivity is a null pointer");
        };
        let layout = layout(comp);
        let mut buffer = vec![0.0; sensitivity.len()];
        let status = i3::derivative(&mut comp.instance, &layout, adjoint, unknowns, knowns, seed, &mut buffer);
        if status <= Status::Warning {
            sensitivity.copy_from_slice(&buffer);
        }
        status
    })
}

accessor!(get get_float64, fmi3Float64, f64, VarType::Real, i3::get_float64, |x| x);
accessor!(set set_float64, fmi3Float64, VarType::Real, i3::set_float64, |x| x);
accessor!(get get_int32, fmi3Int32, i32, VarType::Integer, i3::get_int32, |x| x);
accessor!(set set_int32, fmi3Int32, VarType::Integer, i3::set_int32, |x| x);
accessor!(get get_boolean, fmi3Boolean, bool, VarType::Boolean, i3::get_boolean, |x| x);
accessor!(set set_boolean, fmi3Boolean, VarType::Boolean, i3::set_boolean, |x| x);

/// # Safety
/// As for the other getters; the strings stay valid until the next call on the instance.
pub unsafe fn get_string<M: Model>(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *mut fmi3String, n_values: usize) -> fmi3Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    with(component, "fmi3GetString", |comp| {
        // SAFETY: the arrays' lengths are the contract's.
        let (Some(vr), Some(values)) = (unsafe { (slice(vr, nvr), slice_mut(values, n_values)) }) else {
            return comp.instance.reject(Op::Get(VarType::String), "valueReferences or values is a null pointer");
        };
        if vr.len() != n_values {
            return comp.instance.reject(Op::Get(VarType::String), format!("nValues = {n_values} for {} scalar strings", vr.len()));
        }
        let texts: Vec<String> = match comp.instance.get_string(vr) {
            Ok((texts, _)) => texts.iter().map(|t| t.to_string()).collect(),
            Err(status) => return status,
        };
        let refs: Vec<&str> = texts.iter().map(String::as_str).collect();
        for (out, p) in values.iter_mut().zip(comp.keep_strings(&refs)) {
            *out = p;
        }
        Status::Ok
    })
}

/// # Safety
/// `c` is null or a live instance of `M`; `values` points to `n_values` strings, each
/// null or NUL-terminated.
pub unsafe fn set_string<M: Model>(c: fmi3Instance, vr: *const fmi3ValueReference, nvr: usize, values: *const fmi3String, n_values: usize) -> fmi3Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    with(component, "fmi3SetString", |comp| {
        // SAFETY: the arrays' lengths are the contract's.
        let (Some(vr), Some(values)) = (unsafe { (slice(vr, nvr), slice(values, n_values)) }) else {
            return comp.instance.reject(Op::Set(VarType::String), "valueReferences or values is a null pointer");
        };
        if vr.len() != n_values {
            return comp.instance.reject(Op::Set(VarType::String), format!("nValues = {n_values} for {} scalar strings", vr.len()));
        }
        // SAFETY: each string is null or NUL-terminated (the contract).
        let owned: Vec<String> = values.iter().map(|&s| unsafe { text(s) }.unwrap_or_default()).collect();
        comp.instance.set_string(vr, &owned)
    })
}

/// The getters and setters of types this FMU has no variables of (Float32, the other
/// integer widths, Binary, Clock): an empty request is fine, any value reference is an
/// error naming the type.
///
/// # Safety
/// `c` is null or a live instance of `M`.
pub unsafe fn no_variables_of_type<M: Model>(c: fmi3Instance, function: &str, nvr: usize) -> fmi3Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    with(component, function, |comp| {
        if nvr == 0 {
            return Status::Ok;
        }
        let ty = function.trim_start_matches("fmi3Get").trim_start_matches("fmi3Set");
        comp.instance.logger.error(&format!("{function}: {} has no variable of type {ty}", M::INFO.model_identifier));
        Status::Error
    })
}

/// # Safety
/// `c` is null or a live instance of `M`; the four out-pointers are null or writable.
#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step<M: Model>(
    c: fmi3Instance,
    current_communication_point: fmi3Float64,
    communication_step_size: fmi3Float64,
    _no_set_fmu_state_prior: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    with(component, "fmi3DoStep", |comp| {
        // SAFETY: each is null or writable (the contract).
        let (Some(event), Some(terminate), Some(early), Some(last)) = (unsafe {
            (event_handling_needed.as_mut(), terminate_simulation.as_mut(), early_return.as_mut(), last_successful_time.as_mut())
        }) else {
            return comp.instance.reject(Op::DoStep, "an output argument is a null pointer");
        };
        comp.instance.logger.call(|| format!("fmi3DoStep(t = {current_communication_point}, h = {communication_step_size})"));
        let (status, outcome) = i3::do_step(&mut comp.instance, current_communication_point, communication_step_size);
        *event = false;
        *early = false;
        *terminate = outcome.terminate_simulation;
        *last = outcome.last_successful_time;
        status
    })
}

/// # Safety
/// `c` is null or a live instance of `M`.
pub unsafe fn unsupported<M: Model>(c: fmi3Instance, function: &str, why: &str) -> fmi3Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    with(component, function, |comp| {
        comp.instance.logger.error(&format!("{function}: {why}"));
        Status::Error
    })
}

/// # Safety
/// `c` is null or a live instance of `M`; `categories` points to `n` strings, each
/// null or NUL-terminated.
pub unsafe fn set_debug_logging<M: Model>(c: fmi3Instance, on: fmi3Boolean, n: usize, categories: *const fmi3String) -> fmi3Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    with(component, "fmi3SetDebugLogging", |comp| {
        // SAFETY: `categories` points to `n` strings (the contract).
        let names = unsafe { core::category_names(categories, n) };
        core::set_debug_logging(&mut comp.instance, on, names)
    })
}

/// The FMU-state functions: the neutral registry, under this version's names.
///
/// # Safety
/// As `fmi3GetFMUState` and its siblings: `c` a live instance of `M`, the state
/// pointers null or valid, byte arrays of the sizes given.
pub unsafe fn fmu_state<M: Model>(c: fmi3Instance, op: StateOp) -> fmi3Status {
    let name = match op {
        StateOp::Get(_) => "fmi3GetFMUState",
        StateOp::Set(_) => "fmi3SetFMUState",
        StateOp::Free(_) => "fmi3FreeFMUState",
        StateOp::Size(..) => "fmi3SerializedFMUStateSize",
        StateOp::Serialize(..) => "fmi3SerializeFMUState",
        StateOp::Deserialize(..) => "fmi3DeserializeFMUState",
    };
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    // SAFETY: each forwards the caller's contract on its pointers unchanged (fmi3Byte
    // is a byte, fmi3FMUState a void pointer).
    with(component, name, |comp| unsafe {
        match op {
            StateOp::Get(state) => core::get_fmu_state(comp, state),
            StateOp::Set(state) => core::set_fmu_state(comp, state),
            StateOp::Free(state) => core::free_fmu_state(comp, state),
            StateOp::Size(state, size) => core::serialized_fmu_state_size(comp, state, size),
            StateOp::Serialize(state, bytes, size) => core::serialize_fmu_state(comp, state, bytes, size),
            StateOp::Deserialize(bytes, size, state) => core::deserialize_fmu_state(comp, bytes, size, state),
        }
    })
}

/// One FMU-state call and its arguments.
pub enum StateOp {
    Get(*mut fmi3FMUState),
    Set(fmi3FMUState),
    Free(*mut fmi3FMUState),
    Size(fmi3FMUState, *mut usize),
    Serialize(fmi3FMUState, *mut fmi3Byte, usize),
    Deserialize(*const fmi3Byte, usize, *mut fmi3FMUState),
}

/// # Safety
/// `c` is null or a live instance of `M`; it is invalid afterwards.
pub unsafe fn free_instance<M: Model>(c: fmi3Instance) {
    // SAFETY: the contract.
    unsafe { core::free::<M, Arc<Layout>>(c) }
}

/// Export the FMI 3.0 functions of one model (all of the standard's, those of
/// interface types or features the FMU does not have answering with an error and a
/// message). Expanded by [`export_fmu!`](crate::export_fmu) beside the other version's table.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_exports {
    ($model:ty) => {
        mod fmi3_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
            use $crate::fmi::instance::Op;
            use $crate::fmi3::boundary as b;
            use $crate::fmi3::boundary::{MeCall, StateArray, StateOp};
            use $crate::fmi_sys::fmi3::*;
            type M = $model;
            type I = fmi3Instance;
            type Text = *const ::std::ffi::c_char;
            type VRs = *const fmi3ValueReference;
            type VR = fmi3ValueReference;
            type F64 = fmi3Float64;
            type Bool = fmi3Boolean;
            type Env = fmi3InstanceEnvironment;
            type Log = fmi3LogMessageCallback;
            const CLOCKS: &str = "the FMU has no clocks";
            /// The instantiation token, computed at the first instantiation after each load.
            static TOKEN: $crate::fmi::TokenCache = $crate::fmi::TokenCache::new();

            $crate::__export_rows! {
                safe fn fmi3GetVersion() -> Text, checked by fmi3GetVersionTYPE => b::get_version();
                unsafe fn fmi3SetDebugLogging(c: I, on: Bool, n: usize, categories: *const fmi3String) -> fmi3Status,
                    checked by fmi3SetDebugLoggingTYPE => b::set_debug_logging::<M>(c, on, n, categories);

                unsafe fn fmi3InstantiateModelExchange(
                    name: fmi3String, token: fmi3String, _resources: fmi3String, _visible: Bool, logging_on: Bool,
                    env: Env, log: Log,
                ) -> fmi3Instance,
                    checked by fmi3InstantiateModelExchangeTYPE => b::instantiate_model_exchange::<M>(name, token, logging_on, env, log, &TOKEN);
                unsafe fn fmi3InstantiateCoSimulation(
                    name: fmi3String, token: fmi3String, resources: fmi3String, visible: Bool, logging_on: Bool,
                    event_mode_used: Bool, early_return_allowed: Bool, required: VRs, n_required: usize,
                    env: Env, log: Log, intermediate: fmi3IntermediateUpdateCallback,
                ) -> fmi3Instance,
                    checked by fmi3InstantiateCoSimulationTYPE
                    => b::instantiate_co_simulation::<M>(name, token, resources, visible, logging_on, event_mode_used,
                        early_return_allowed, required, n_required, env, log, intermediate, &TOKEN);
                unsafe fn fmi3InstantiateScheduledExecution(
                    _name: fmi3String, _token: fmi3String, _resources: fmi3String, _visible: Bool, _logging_on: Bool,
                    env: Env, log: Log, _clock_update: fmi3ClockUpdateCallback,
                    _lock: fmi3LockPreemptionCallback, _unlock: fmi3UnlockPreemptionCallback,
                ) -> fmi3Instance,
                    checked by fmi3InstantiateScheduledExecutionTYPE => b::refuse_instantiation::<M>("fmi3InstantiateScheduledExecution", env, log);
                unsafe fn fmi3FreeInstance(c: I) -> (), checked by fmi3FreeInstanceTYPE => b::free_instance::<M>(c);

                unsafe fn fmi3EnterInitializationMode(c: I, tol_defined: Bool, tol: F64, start: F64, stop_defined: Bool, stop: F64) -> fmi3Status,
                    checked by fmi3EnterInitializationModeTYPE => b::enter_initialization_mode::<M>(c, tol_defined, tol, start, stop_defined, stop);
                unsafe fn fmi3ExitInitializationMode(c: I) -> fmi3Status,
                    checked by fmi3ExitInitializationModeTYPE => b::simple_call::<M>(c, Op::ExitInitializationMode);
                unsafe fn fmi3EnterEventMode(c: I) -> fmi3Status,
                    checked by fmi3EnterEventModeTYPE => b::me_call::<M>(c, MeCall::EnterEventMode);
                unsafe fn fmi3Terminate(c: I) -> fmi3Status, checked by fmi3TerminateTYPE => b::simple_call::<M>(c, Op::Terminate);
                unsafe fn fmi3Reset(c: I) -> fmi3Status, checked by fmi3ResetTYPE => b::simple_call::<M>(c, Op::Reset);

                unsafe fn fmi3GetFloat32(c: I, _vr: VRs, n: usize, _v: *mut fmi3Float32, _nv: usize) -> fmi3Status,
                    checked by fmi3GetFloat32TYPE => b::no_variables_of_type::<M>(c, "fmi3GetFloat32", n);
                unsafe fn fmi3GetFloat64(c: I, vr: VRs, n: usize, v: *mut fmi3Float64, nv: usize) -> fmi3Status,
                    checked by fmi3GetFloat64TYPE => b::get_float64::<M>(c, vr, n, v, nv);
                unsafe fn fmi3GetInt8(c: I, _vr: VRs, n: usize, _v: *mut fmi3Int8, _nv: usize) -> fmi3Status,
                    checked by fmi3GetInt8TYPE => b::no_variables_of_type::<M>(c, "fmi3GetInt8", n);
                unsafe fn fmi3GetUInt8(c: I, _vr: VRs, n: usize, _v: *mut fmi3UInt8, _nv: usize) -> fmi3Status,
                    checked by fmi3GetUInt8TYPE => b::no_variables_of_type::<M>(c, "fmi3GetUInt8", n);
                unsafe fn fmi3GetInt16(c: I, _vr: VRs, n: usize, _v: *mut fmi3Int16, _nv: usize) -> fmi3Status,
                    checked by fmi3GetInt16TYPE => b::no_variables_of_type::<M>(c, "fmi3GetInt16", n);
                unsafe fn fmi3GetUInt16(c: I, _vr: VRs, n: usize, _v: *mut fmi3UInt16, _nv: usize) -> fmi3Status,
                    checked by fmi3GetUInt16TYPE => b::no_variables_of_type::<M>(c, "fmi3GetUInt16", n);
                unsafe fn fmi3GetInt32(c: I, vr: VRs, n: usize, v: *mut fmi3Int32, nv: usize) -> fmi3Status,
                    checked by fmi3GetInt32TYPE => b::get_int32::<M>(c, vr, n, v, nv);
                unsafe fn fmi3GetUInt32(c: I, _vr: VRs, n: usize, _v: *mut fmi3UInt32, _nv: usize) -> fmi3Status,
                    checked by fmi3GetUInt32TYPE => b::no_variables_of_type::<M>(c, "fmi3GetUInt32", n);
                unsafe fn fmi3GetInt64(c: I, _vr: VRs, n: usize, _v: *mut fmi3Int64, _nv: usize) -> fmi3Status,
                    checked by fmi3GetInt64TYPE => b::no_variables_of_type::<M>(c, "fmi3GetInt64", n);
                unsafe fn fmi3GetUInt64(c: I, _vr: VRs, n: usize, _v: *mut fmi3UInt64, _nv: usize) -> fmi3Status,
                    checked by fmi3GetUInt64TYPE => b::no_variables_of_type::<M>(c, "fmi3GetUInt64", n);
                unsafe fn fmi3GetBoolean(c: I, vr: VRs, n: usize, v: *mut fmi3Boolean, nv: usize) -> fmi3Status,
                    checked by fmi3GetBooleanTYPE => b::get_boolean::<M>(c, vr, n, v, nv);
                unsafe fn fmi3GetString(c: I, vr: VRs, n: usize, v: *mut fmi3String, nv: usize) -> fmi3Status,
                    checked by fmi3GetStringTYPE => b::get_string::<M>(c, vr, n, v, nv);
                unsafe fn fmi3GetBinary(c: I, _vr: VRs, n: usize, _sizes: *mut usize, _v: *mut fmi3Binary, _nv: usize) -> fmi3Status,
                    checked by fmi3GetBinaryTYPE => b::no_variables_of_type::<M>(c, "fmi3GetBinary", n);
                unsafe fn fmi3GetClock(c: I, _vr: VRs, n: usize, _v: *mut fmi3Clock) -> fmi3Status,
                    checked by fmi3GetClockTYPE => b::no_variables_of_type::<M>(c, "fmi3GetClock", n);

                unsafe fn fmi3SetFloat32(c: I, _vr: VRs, n: usize, _v: *const fmi3Float32, _nv: usize) -> fmi3Status,
                    checked by fmi3SetFloat32TYPE => b::no_variables_of_type::<M>(c, "fmi3SetFloat32", n);
                unsafe fn fmi3SetFloat64(c: I, vr: VRs, n: usize, v: *const fmi3Float64, nv: usize) -> fmi3Status,
                    checked by fmi3SetFloat64TYPE => b::set_float64::<M>(c, vr, n, v, nv);
                unsafe fn fmi3SetInt8(c: I, _vr: VRs, n: usize, _v: *const fmi3Int8, _nv: usize) -> fmi3Status,
                    checked by fmi3SetInt8TYPE => b::no_variables_of_type::<M>(c, "fmi3SetInt8", n);
                unsafe fn fmi3SetUInt8(c: I, _vr: VRs, n: usize, _v: *const fmi3UInt8, _nv: usize) -> fmi3Status,
                    checked by fmi3SetUInt8TYPE => b::no_variables_of_type::<M>(c, "fmi3SetUInt8", n);
                unsafe fn fmi3SetInt16(c: I, _vr: VRs, n: usize, _v: *const fmi3Int16, _nv: usize) -> fmi3Status,
                    checked by fmi3SetInt16TYPE => b::no_variables_of_type::<M>(c, "fmi3SetInt16", n);
                unsafe fn fmi3SetUInt16(c: I, _vr: VRs, n: usize, _v: *const fmi3UInt16, _nv: usize) -> fmi3Status,
                    checked by fmi3SetUInt16TYPE => b::no_variables_of_type::<M>(c, "fmi3SetUInt16", n);
                unsafe fn fmi3SetInt32(c: I, vr: VRs, n: usize, v: *const fmi3Int32, nv: usize) -> fmi3Status,
                    checked by fmi3SetInt32TYPE => b::set_int32::<M>(c, vr, n, v, nv);
                unsafe fn fmi3SetUInt32(c: I, _vr: VRs, n: usize, _v: *const fmi3UInt32, _nv: usize) -> fmi3Status,
                    checked by fmi3SetUInt32TYPE => b::no_variables_of_type::<M>(c, "fmi3SetUInt32", n);
                unsafe fn fmi3SetInt64(c: I, _vr: VRs, n: usize, _v: *const fmi3Int64, _nv: usize) -> fmi3Status,
                    checked by fmi3SetInt64TYPE => b::no_variables_of_type::<M>(c, "fmi3SetInt64", n);
                unsafe fn fmi3SetUInt64(c: I, _vr: VRs, n: usize, _v: *const fmi3UInt64, _nv: usize) -> fmi3Status,
                    checked by fmi3SetUInt64TYPE => b::no_variables_of_type::<M>(c, "fmi3SetUInt64", n);
                unsafe fn fmi3SetBoolean(c: I, vr: VRs, n: usize, v: *const fmi3Boolean, nv: usize) -> fmi3Status,
                    checked by fmi3SetBooleanTYPE => b::set_boolean::<M>(c, vr, n, v, nv);
                unsafe fn fmi3SetString(c: I, vr: VRs, n: usize, v: *const fmi3String, nv: usize) -> fmi3Status,
                    checked by fmi3SetStringTYPE => b::set_string::<M>(c, vr, n, v, nv);
                unsafe fn fmi3SetBinary(c: I, _vr: VRs, n: usize, _sizes: *const usize, _v: *const fmi3Binary, _nv: usize) -> fmi3Status,
                    checked by fmi3SetBinaryTYPE => b::no_variables_of_type::<M>(c, "fmi3SetBinary", n);
                unsafe fn fmi3SetClock(c: I, _vr: VRs, n: usize, _v: *const fmi3Clock) -> fmi3Status,
                    checked by fmi3SetClockTYPE => b::no_variables_of_type::<M>(c, "fmi3SetClock", n);

                unsafe fn fmi3GetNumberOfVariableDependencies(c: I, _vr: VR, _n: *mut usize) -> fmi3Status,
                    checked by fmi3GetNumberOfVariableDependenciesTYPE
                    => b::unsupported::<M>(c, "fmi3GetNumberOfVariableDependencies", "the dependencies are in modelDescription.xml only");
                unsafe fn fmi3GetVariableDependencies(
                    c: I, _dependent: VR, _ed: *mut usize, _independents: *mut VR, _ei: *mut usize, _kinds: *mut fmi3DependencyKind, _n: usize,
                ) -> fmi3Status,
                    checked by fmi3GetVariableDependenciesTYPE
                    => b::unsupported::<M>(c, "fmi3GetVariableDependencies", "the dependencies are in modelDescription.xml only");

                unsafe fn fmi3GetFMUState(c: I, state: *mut fmi3FMUState) -> fmi3Status,
                    checked by fmi3GetFMUStateTYPE => b::fmu_state::<M>(c, StateOp::Get(state));
                unsafe fn fmi3SetFMUState(c: I, state: fmi3FMUState) -> fmi3Status,
                    checked by fmi3SetFMUStateTYPE => b::fmu_state::<M>(c, StateOp::Set(state));
                unsafe fn fmi3FreeFMUState(c: I, state: *mut fmi3FMUState) -> fmi3Status,
                    checked by fmi3FreeFMUStateTYPE => b::fmu_state::<M>(c, StateOp::Free(state));
                unsafe fn fmi3SerializedFMUStateSize(c: I, state: fmi3FMUState, size: *mut usize) -> fmi3Status,
                    checked by fmi3SerializedFMUStateSizeTYPE => b::fmu_state::<M>(c, StateOp::Size(state, size));
                unsafe fn fmi3SerializeFMUState(c: I, state: fmi3FMUState, bytes: *mut fmi3Byte, size: usize) -> fmi3Status,
                    checked by fmi3SerializeFMUStateTYPE => b::fmu_state::<M>(c, StateOp::Serialize(state, bytes, size));
                unsafe fn fmi3DeserializeFMUState(c: I, bytes: *const fmi3Byte, size: usize, state: *mut fmi3FMUState) -> fmi3Status,
                    checked by fmi3DeserializeFMUStateTYPE => b::fmu_state::<M>(c, StateOp::Deserialize(bytes, size, state));

                unsafe fn fmi3GetDirectionalDerivative(
                    c: I, u: VRs, nu: usize, k: VRs, nk: usize, seed: *const F64, ns: usize, s: *mut F64, nsens: usize,
                ) -> fmi3Status,
                    checked by fmi3GetDirectionalDerivativeTYPE
                    => b::derivative::<M>(c, false, u, nu, k, nk, seed, ns, s, nsens);
                unsafe fn fmi3GetAdjointDerivative(
                    c: I, u: VRs, nu: usize, k: VRs, nk: usize, seed: *const F64, ns: usize, s: *mut F64, nsens: usize,
                ) -> fmi3Status,
                    checked by fmi3GetAdjointDerivativeTYPE
                    => b::derivative::<M>(c, true, u, nu, k, nk, seed, ns, s, nsens);

                unsafe fn fmi3EnterConfigurationMode(c: I) -> fmi3Status,
                    checked by fmi3EnterConfigurationModeTYPE => b::unsupported::<M>(c, "fmi3EnterConfigurationMode", "the FMU has no structural parameters");
                unsafe fn fmi3ExitConfigurationMode(c: I) -> fmi3Status,
                    checked by fmi3ExitConfigurationModeTYPE => b::unsupported::<M>(c, "fmi3ExitConfigurationMode", "the FMU has no structural parameters");
                unsafe fn fmi3GetIntervalDecimal(c: I, _vr: VRs, _n: usize, _i: *mut F64, _q: *mut fmi3IntervalQualifier) -> fmi3Status,
                    checked by fmi3GetIntervalDecimalTYPE => b::unsupported::<M>(c, "fmi3GetIntervalDecimal", CLOCKS);
                unsafe fn fmi3GetIntervalFraction(c: I, _vr: VRs, _n: usize, _c: *mut fmi3UInt64, _r: *mut fmi3UInt64, _q: *mut fmi3IntervalQualifier) -> fmi3Status,
                    checked by fmi3GetIntervalFractionTYPE => b::unsupported::<M>(c, "fmi3GetIntervalFraction", CLOCKS);
                unsafe fn fmi3GetShiftDecimal(c: I, _vr: VRs, _n: usize, _s: *mut F64) -> fmi3Status,
                    checked by fmi3GetShiftDecimalTYPE => b::unsupported::<M>(c, "fmi3GetShiftDecimal", CLOCKS);
                unsafe fn fmi3GetShiftFraction(c: I, _vr: VRs, _n: usize, _c: *mut fmi3UInt64, _r: *mut fmi3UInt64) -> fmi3Status,
                    checked by fmi3GetShiftFractionTYPE => b::unsupported::<M>(c, "fmi3GetShiftFraction", CLOCKS);
                unsafe fn fmi3SetIntervalDecimal(c: I, _vr: VRs, _n: usize, _i: *const F64) -> fmi3Status,
                    checked by fmi3SetIntervalDecimalTYPE => b::unsupported::<M>(c, "fmi3SetIntervalDecimal", CLOCKS);
                unsafe fn fmi3SetIntervalFraction(c: I, _vr: VRs, _n: usize, _c: *const fmi3UInt64, _r: *const fmi3UInt64) -> fmi3Status,
                    checked by fmi3SetIntervalFractionTYPE => b::unsupported::<M>(c, "fmi3SetIntervalFraction", CLOCKS);
                unsafe fn fmi3SetShiftDecimal(c: I, _vr: VRs, _n: usize, _s: *const F64) -> fmi3Status,
                    checked by fmi3SetShiftDecimalTYPE => b::unsupported::<M>(c, "fmi3SetShiftDecimal", CLOCKS);
                unsafe fn fmi3SetShiftFraction(c: I, _vr: VRs, _n: usize, _c: *const fmi3UInt64, _r: *const fmi3UInt64) -> fmi3Status,
                    checked by fmi3SetShiftFractionTYPE => b::unsupported::<M>(c, "fmi3SetShiftFraction", CLOCKS);
                unsafe fn fmi3EvaluateDiscreteStates(c: I) -> fmi3Status,
                    checked by fmi3EvaluateDiscreteStatesTYPE => b::unsupported::<M>(c, "fmi3EvaluateDiscreteStates", CLOCKS);
                unsafe fn fmi3UpdateDiscreteStates(
                    c: I, need_update: *mut Bool, terminate: *mut Bool, nominals_changed: *mut Bool,
                    values_changed: *mut Bool, next_defined: *mut Bool, next: *mut F64,
                ) -> fmi3Status,
                    checked by fmi3UpdateDiscreteStatesTYPE
                    => b::update_discrete_states::<M>(c, need_update, terminate, nominals_changed, values_changed, next_defined, next);

                unsafe fn fmi3EnterContinuousTimeMode(c: I) -> fmi3Status,
                    checked by fmi3EnterContinuousTimeModeTYPE => b::me_call::<M>(c, MeCall::EnterContinuousTimeMode);
                unsafe fn fmi3CompletedIntegratorStep(c: I, _no_set_prior: Bool, event: *mut Bool, terminate: *mut Bool) -> fmi3Status,
                    checked by fmi3CompletedIntegratorStepTYPE => b::completed_integrator_step::<M>(c, event, terminate);
                unsafe fn fmi3SetTime(c: I, t: F64) -> fmi3Status, checked by fmi3SetTimeTYPE => b::me_call::<M>(c, MeCall::SetTime(t));
                unsafe fn fmi3SetContinuousStates(c: I, x: *const F64, n: usize) -> fmi3Status,
                    checked by fmi3SetContinuousStatesTYPE => b::set_continuous_states::<M>(c, x, n);
                unsafe fn fmi3GetContinuousStateDerivatives(c: I, dx: *mut F64, n: usize) -> fmi3Status,
                    checked by fmi3GetContinuousStateDerivativesTYPE => b::get_state_array::<M>(c, StateArray::Derivatives, dx, n);
                unsafe fn fmi3GetEventIndicators(c: I, z: *mut F64, n: usize) -> fmi3Status,
                    checked by fmi3GetEventIndicatorsTYPE => b::get_state_array::<M>(c, StateArray::EventIndicators, z, n);
                unsafe fn fmi3GetContinuousStates(c: I, x: *mut F64, n: usize) -> fmi3Status,
                    checked by fmi3GetContinuousStatesTYPE => b::get_state_array::<M>(c, StateArray::States, x, n);
                unsafe fn fmi3GetNominalsOfContinuousStates(c: I, x: *mut F64, n: usize) -> fmi3Status,
                    checked by fmi3GetNominalsOfContinuousStatesTYPE => b::get_state_array::<M>(c, StateArray::Nominals, x, n);
                unsafe fn fmi3GetNumberOfEventIndicators(c: I, n: *mut usize) -> fmi3Status,
                    checked by fmi3GetNumberOfEventIndicatorsTYPE => b::get_count::<M>(c, false, n);
                unsafe fn fmi3GetNumberOfContinuousStates(c: I, n: *mut usize) -> fmi3Status,
                    checked by fmi3GetNumberOfContinuousStatesTYPE => b::get_count::<M>(c, true, n);

                unsafe fn fmi3EnterStepMode(c: I) -> fmi3Status,
                    checked by fmi3EnterStepModeTYPE => b::enter_step_mode::<M>(c);
                unsafe fn fmi3GetOutputDerivatives(c: I, _vr: VRs, _n: usize, _orders: *const fmi3Int32, _v: *mut F64, _nv: usize) -> fmi3Status,
                    checked by fmi3GetOutputDerivativesTYPE => b::unsupported::<M>(c, "fmi3GetOutputDerivatives", "not provided (maxOutputDerivativeOrder=\"0\")");
                unsafe fn fmi3DoStep(
                    c: I, t: F64, h: F64, no_set_prior: Bool, event: *mut Bool, terminate: *mut Bool, early: *mut Bool, last: *mut F64,
                ) -> fmi3Status,
                    checked by fmi3DoStepTYPE => b::do_step::<M>(c, t, h, no_set_prior, event, terminate, early, last);
                unsafe fn fmi3ActivateModelPartition(c: I, _clock: VR, _t: F64) -> fmi3Status,
                    checked by fmi3ActivateModelPartitionTYPE => b::unsupported::<M>(c, "fmi3ActivateModelPartition", "not provided (no Scheduled Execution)");
            }
        }
    };
}
