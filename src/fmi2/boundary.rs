//! The thin FMI 2.0 C boundary: the `fmi2*` functions of one model.
//!
//! Each function here turns the host's raw pointers into safe slices, calls the
//! version-neutral [`Instance`] (checked against FMI 2.0's [`RULES`]), and turns its
//! [`Status`] back into `fmi2Status`. The component handle, the panic guard, the
//! pointer helpers and the FMU-state registry are [`crate::fmi::boundary`]'s; what is
//! here is FMI 2.0's C types, its logger callback and its export table
//! ([`__fmi2_exports!`](crate::__fmi2_exports), expanded by
//! [`export_fmu!`](crate::export_fmu)).
#![allow(unsafe_code)]

use std::ffi::{c_char, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::Arc;

use fmi_sys::fmi2::*;

use super::rules::RULES;
use crate::fmi::boundary::{self as core, c_text, slice, slice_mut, text};
use crate::fmi::instance::{Instance, InterfaceType, Op};
use crate::fmi::logging::{Category, LogSink, Logger, NoSink};
use crate::fmi::variables::VarType;
use crate::fmi::{Definition, Model, Status, TokenCache};

/// What `fmi2Component` points to.
pub type Component<M> = core::Component<M, ()>;

pub fn status_to_c(status: Status) -> fmi2Status {
    match status {
        Status::Ok => fmi2Status_fmi2OK,
        Status::Warning => fmi2Status_fmi2Warning,
        Status::Discard => fmi2Status_fmi2Discard,
        Status::Error => fmi2Status_fmi2Error,
        Status::Fatal => fmi2Status_fmi2Fatal,
        Status::Pending => fmi2Status_fmi2Pending,
    }
}

/// The host's logger callback, called with a fixed `"%s"` format so a message
/// with a `%` in it is never read as a format string.
struct HostSink {
    callback: fmi2CallbackLogger,
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
}

impl LogSink for HostSink {
    fn log(&self, status: Status, category: Category, message: &str) {
        let Some(callback) = self.callback else { return };
        let category = c_text(category.name());
        let message = c_text(message);
        // SAFETY: the host gave this callback and environment at instantiation and
        // they stay valid until fmi2FreeInstance; all strings are NUL-terminated.
        unsafe {
            callback(
                self.environment,
                self.instance_name.as_ptr(),
                status_to_c(status),
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            );
        }
    }
}


/// The component behind the handle `c`, or `None` for a null handle.
///
/// # Safety
/// `c` is null or a handle `instantiate::<M>` returned and not yet freed (see
/// [`core::component`]).
unsafe fn component<'a, M: Model>(c: fmi2Component) -> Option<&'a mut Component<M>> {
    // SAFETY: the function's contract.
    unsafe { core::component::<M, ()>(c) }
}

/// [`core::guarded`], its status as `fmi2Status`.
fn guarded<M: Model>(component: Option<&mut Component<M>>, function: &str, body: impl FnOnce(&mut Component<M>) -> Status) -> fmi2Status {
    status_to_c(core::guarded(component, function, body))
}

fn null_argument<M: Model>(instance: &Instance<M>, op: Op, what: &str) -> Status {
    core::null_argument(instance, op, what)
}

/// The model's table with the GUID: a UUID v5 of its FMI 2.0 description, rendered
/// once per library load (`guid`, a static of the FMU's library).
pub fn definition<M: Model>(guid: &TokenCache) -> Definition<M> {
    Definition::new(|variables| guid.get(|| super::description::guid_uuid::<M>(variables)))
}

pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// # Safety
/// The arguments follow `fmi2Instantiate`'s contract: each string is null or
/// NUL-terminated, `functions` is null or points to a valid callback struct.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    _fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
    guid_cache: &TokenCache,
) -> fmi2Component {
    let created = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `instanceName` is null or NUL-terminated (the contract).
        let name = unsafe { text(instance_name) }.unwrap_or_default();
        // SAFETY: `functions` is null or points to a valid struct (the contract).
        let callbacks = unsafe { functions.as_ref() };
        let sink: Box<dyn LogSink> = match callbacks {
            Some(f) => Box::new(HostSink {
                callback: f.logger,
                environment: f.componentEnvironment,
                instance_name: c_text(if name.trim().is_empty() { M::INFO.model_identifier } else { &name }),
            }),
            None => Box::new(NoSink),
        };
        let logger = Logger::new(sink, logging_on != 0);
        // FMI 2.0, fmi2Instantiate: "must have at least one character that is no white space".
        if !core::valid_instance_name(&name) {
            logger.error(&format!(
                "fmi2Instantiate: instanceName {name:?} is missing or white space only: it needs a character that is not white space"
            ));
            return std::ptr::null_mut();
        }
        if callbacks.is_none() {
            return std::ptr::null_mut();
        }
        // Built per instance and owned by it: a static in a library that the host
        // unloads (fmpy does, at fmi2FreeInstance) is never dropped, so its heap would be
        // lost at every unload. Only the GUID's 16 bytes are kept, in `guid_cache`.
        let definition = Arc::new(definition::<M>(guid_cache));
        let kind = if fmu_type == fmi2Type_fmi2CoSimulation {
            InterfaceType::CoSimulation
        } else if fmu_type == fmi2Type_fmi2ModelExchange && M::continuous_states(&definition.io).is_some() {
            InterfaceType::ModelExchange
        } else if fmu_type != fmi2Type_fmi2ModelExchange {
            logger.error(&format!(
                "fmi2Instantiate: fmuType {fmu_type} is neither fmi2ModelExchange ({fmi2Type_fmi2ModelExchange}) nor fmi2CoSimulation ({fmi2Type_fmi2CoSimulation})"
            ));
            return std::ptr::null_mut();
        } else {
            logger.error(&format!(
                "fmi2Instantiate: fmuType {fmu_type}: {} is a Co-Simulation FMU only; Model Exchange is not provided",
                M::INFO.model_identifier
            ));
            return std::ptr::null_mut();
        };
        // SAFETY: `fmuGUID` is null or NUL-terminated (the contract).
        let guid = unsafe { text(fmu_guid) }.unwrap_or_default();
        if guid != definition.token {
            logger.error(&format!(
                "fmi2Instantiate: GUID {guid:?} does not match this FMU's {}; the modelDescription.xml is from another build",
                definition.token
            ));
            return std::ptr::null_mut();
        }
        let component = Component::<M>::new(Instance::of_type(&definition, &RULES, logger, kind), ());
        component.into_handle() as fmi2Component
    }));
    created.unwrap_or(std::ptr::null_mut())
}

/// # Safety
/// `c` is null or a live component of model `M`; it is invalid afterwards.
pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the contract: `c` came from `Box::into_raw` in `instantiate` and is
        // not used again.
        drop(unsafe { Box::from_raw(c as *mut Component<M>) });
    }));
}

/// # Safety
/// `c` is null or a live component of `M`; `categories` is null or points to
/// `n_categories` strings, each null or NUL-terminated.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    guarded(component, "fmi2SetDebugLogging", |comp| {
        // SAFETY: `categories` points to `n_categories` strings (the contract).
        let names = unsafe { core::category_names(categories, n_categories) };
        core::set_debug_logging(&mut comp.instance, logging_on != 0, names)
    })
}

/// # Safety
/// `c` is null or a live component of `M`.
pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    guarded(component, "fmi2SetupExperiment", |comp| {
        comp.instance.logger.call(|| {
            format!("fmi2SetupExperiment(tolerance {tolerance_defined}:{tolerance}, start {start_time}, stop {stop_time_defined}:{stop_time})")
        });
        comp.instance.setup_experiment(
            (tolerance_defined != 0).then_some(tolerance),
            start_time,
            (stop_time_defined != 0).then_some(stop_time),
        )
    })
}

/// # Safety
/// `c` is null or a live component of model `M`.
pub unsafe fn simple_call<M: Model>(c: fmi2Component, call: Op) -> fmi2Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    guarded(component, super::rules::name(call), |comp| {
        comp.instance.logger.call(|| super::rules::name(call).to_string());
        match call {
            Op::EnterInitializationMode => comp.instance.enter_initialization_mode(),
            Op::ExitInitializationMode => comp.instance.exit_initialization_mode(),
            Op::Terminate => comp.instance.terminate(),
            Op::Reset => comp.instance.reset(),
            Op::EnterEventMode => comp.instance.enter_event_mode(),
            Op::EnterContinuousTimeMode => comp.instance.enter_continuous_time_mode(),
            other => comp.instance.reject(other, "not a simple call"),
        }
    })
}

macro_rules! getter {
    ($name:ident, $c_type:ty, $rust:ty, $var_type:expr, $method:ident, $to_c:expr) => {
        /// # Safety
        /// `c` is null or a live component of `M`; `vr` and `value` are null or
        /// point to `nvr` elements, `value`'s writable.
        pub unsafe fn $name<M: Model>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut $c_type,
        ) -> fmi2Status {
            // SAFETY: `c`'s contract.
            let component = unsafe { component::<M>(c) };
            guarded(component, stringify!($name), |comp| {
                let instance = &mut comp.instance;
                // SAFETY: `vr` and `value` point to `nvr` elements (the contract).
                let (Some(vr), Some(value)) = (unsafe { (slice(vr, nvr), slice_mut(value, nvr)) }) else {
                    return null_argument(instance, Op::Get($var_type), "vr or value");
                };
                let mut buffer: Vec<$rust> = vec![Default::default(); nvr];
                let status = instance.$method(vr, &mut buffer);
                if status <= Status::Warning {
                    for (out, x) in value.iter_mut().zip(buffer) {
                        *out = $to_c(x);
                    }
                }
                status
            })
        }
    };
}

getter!(get_real, fmi2Real, f64, VarType::Real, get_real, |x| x);
getter!(get_integer, fmi2Integer, i32, VarType::Integer, get_integer, |x| x);
getter!(get_boolean, fmi2Boolean, bool, VarType::Boolean, get_boolean, |x: bool| x as fmi2Boolean);

/// # Safety
/// `c` is null or a live component of `M`; `unknowns` and `dv_unknown` are null or point
/// to `n_unknowns` elements (`dv_unknown` writable), `knowns` and `dv_known` to `n_knowns`.
pub unsafe fn directional_derivative<M: Model>(
    c: fmi2Component,
    unknowns: *const fmi2ValueReference,
    n_unknowns: usize,
    knowns: *const fmi2ValueReference,
    n_knowns: usize,
    dv_known: *const fmi2Real,
    dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    guarded(component, "fmi2GetDirectionalDerivative", |comp| {
        let instance = &mut comp.instance;
        // SAFETY: the four arrays have the sizes the contract names.
        let arrays = unsafe {
            (slice(unknowns, n_unknowns), slice(knowns, n_knowns), slice(dv_known, n_knowns), slice_mut(dv_unknown, n_unknowns))
        };
        let (Some(unknowns), Some(knowns), Some(seed), Some(out)) = arrays else {
            return null_argument(instance, Op::GetDirectionalDerivative, "vUnknown_ref, vKnown_ref, dvKnown or dvUnknown");
        };
        let mut buffer = vec![0.0; out.len()];
        let status = instance.directional_derivative(unknowns, knowns, seed, &mut buffer);
        if status <= Status::Warning {
            out.copy_from_slice(&buffer);
        }
        status
    })
}

/// # Safety
/// As for the other getters; the strings returned stay valid until the next call
/// on this instance.
pub unsafe fn get_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    guarded(component, "fmi2GetString", |comp| {
        // SAFETY: `vr` and `value` point to `nvr` elements (the contract).
        let (Some(vr), Some(value)) = (unsafe { (slice(vr, nvr), slice_mut(value, nvr)) }) else {
            return null_argument(&comp.instance, Op::Get(VarType::String), "vr or value");
        };
        match comp.instance.get_string(vr) {
            Ok((texts, status)) => {
                let texts: Vec<String> = texts.iter().map(|t| t.to_string()).collect();
                let refs: Vec<&str> = texts.iter().map(String::as_str).collect();
                for (out, p) in value.iter_mut().zip(comp.keep_strings(&refs)) {
                    *out = p;
                }
                status
            }
            Err(status) => status,
        }
    })
}

macro_rules! setter {
    ($name:ident, $c_type:ty, $var_type:expr, $method:ident, $from_c:expr) => {
        /// # Safety
        /// `c` is null or a live component of `M`; `vr` and `value` are null or
        /// point to `nvr` elements (for strings: each null or NUL-terminated).
        pub unsafe fn $name<M: Model>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const $c_type,
        ) -> fmi2Status {
            // SAFETY: `c`'s contract.
            let component = unsafe { component::<M>(c) };
            guarded(component, stringify!($name), |comp| {
                let instance = &mut comp.instance;
                // SAFETY: `vr` and `value` point to `nvr` elements (the contract).
                let (Some(vr), Some(value)) = (unsafe { (slice(vr, nvr), slice(value, nvr)) }) else {
                    return null_argument(instance, Op::Set($var_type), "vr or value");
                };
                instance.logger.call(|| format!("{}(vr {vr:?})", stringify!($name)));
                let converted: Vec<_> = value.iter().map(|&x| $from_c(x)).collect();
                instance.$method(vr, &converted)
            })
        }
    };
}

setter!(set_real, fmi2Real, VarType::Real, set_real, |x| x);
setter!(set_integer, fmi2Integer, VarType::Integer, set_integer, |x| x);
setter!(set_boolean, fmi2Boolean, VarType::Boolean, set_boolean, |x: fmi2Boolean| x != 0);
// SAFETY: each string is null or NUL-terminated (`fmi2SetString`'s contract).
setter!(set_string, fmi2String, VarType::String, set_string, |x: fmi2String| unsafe { text(x) }.unwrap_or_default());

/// # Safety
/// `c` is null or a live component of `M`.
pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
) -> fmi2Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    guarded(component, "fmi2DoStep", |comp| {
        comp.instance.logger.call(|| {
            format!("fmi2DoStep(t = {current_communication_point}, h = {communication_step_size})")
        });
        comp.instance.do_step(current_communication_point, communication_step_size)
    })
}

/// # Safety
/// `c` is null or a live component of `M`; `state` is null or points to a
/// writable `fmi2FMUstate` (null, or a state this instance handed out).
pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    // SAFETY: `state`'s contract is `core::get_fmu_state`'s.
    guarded(component, "fmi2GetFMUstate", |comp| unsafe { core::get_fmu_state(comp, state) })
}

/// # Safety
/// `c` is null or a live component of `M`.
pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    guarded(component, "fmi2SetFMUstate", |comp| core::set_fmu_state(comp, state))
}

/// # Safety
/// `c` is null or a live component of `M`; `state` is null or points to a
/// writable `fmi2FMUstate`.
pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    // SAFETY: `state`'s contract is `core::free_fmu_state`'s.
    guarded(component, "fmi2FreeFMUstate", |comp| unsafe { core::free_fmu_state(comp, state) })
}

/// # Safety
/// `c` is null or a live component of `M`; `size` is null or writable.
pub unsafe fn serialized_fmu_state_size<M: Model>(c: fmi2Component, state: fmi2FMUstate, size: *mut usize) -> fmi2Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    // SAFETY: `size`'s contract is `core::serialized_fmu_state_size`'s.
    guarded(component, "fmi2SerializedFMUstateSize", |comp| unsafe { core::serialized_fmu_state_size(comp, state, size) })
}

/// # Safety
/// `c` is null or a live component of `M`; `serialized_state` is null or points to
/// `size` writable bytes.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    serialized_state: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    // SAFETY: the buffer's contract is `core::serialize_fmu_state`'s (fmi2Byte is one byte).
    guarded(component, "fmi2SerializeFMUstate", |comp| unsafe {
        core::serialize_fmu_state(comp, state, serialized_state as *mut u8, size)
    })
}

/// # Safety
/// `c` is null or a live component of `M`; `serialized_state` is null or points to
/// `size` bytes; `state` is null or points to a writable `fmi2FMUstate`.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    serialized_state: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    // SAFETY: the pointers' contract is `core::deserialize_fmu_state`'s (fmi2Byte is one byte).
    guarded(component, "fmi2DeSerializeFMUstate", |comp| unsafe {
        core::deserialize_fmu_state(comp, serialized_state as *const u8, size, state)
    })
}

/// # Safety
/// `c` is null or a live component of model `M`.
pub unsafe fn unsupported<M: Model>(c: fmi2Component, function: &str, why: &str) -> fmi2Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    guarded(component, function, |comp| {
        comp.instance.logger.error(&format!("{function}: {why}"));
        Status::Error
    })
}

/// # Safety
/// `c` is null or a live component of `M`; `value` is null or writable, and is
/// written on success.
pub unsafe fn get_status<M: Model, T>(
    c: fmi2Component,
    function: &str,
    kind: fmi2StatusKind,
    value: *mut T,
    read: impl FnOnce(&Instance<M>, fmi2StatusKind) -> Result<T, Status>,
) -> fmi2Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    guarded(component, function, |comp| {
        // SAFETY: `value` is null or writable (the contract).
        let Some(value) = (unsafe { value.as_mut() }) else {
            return null_argument(&comp.instance, Op::GetStatus, "value");
        };
        match read(&comp.instance, kind) {
            Ok(x) => {
                *value = x;
                Status::Ok
            }
            Err(status) => status,
        }
    })
}

/// `fmi2GetRealStatus`: only `fmi2LastSuccessfulTime` has a meaning here.
pub fn real_status<M: Model>(instance: &Instance<M>, kind: fmi2StatusKind) -> Result<f64, Status> {
    if kind == fmi2StatusKind_fmi2LastSuccessfulTime {
        instance.last_successful_time()
    } else {
        no_status(instance, kind)
    }
}

/// `fmi2GetBooleanStatus`: only `fmi2Terminated` has a meaning here.
pub fn boolean_status<M: Model>(instance: &Instance<M>, kind: fmi2StatusKind) -> Result<fmi2Boolean, Status> {
    if kind == fmi2StatusKind_fmi2Terminated {
        instance.terminated().map(|t| t as fmi2Boolean)
    } else {
        no_status(instance, kind)
    }
}

/// A status the slave cannot give is `fmi2Discard` (FMI 2.0, section 4.2.3):
/// a synchronous slave never has a pending step to report on.
pub fn no_status<M: Model, T>(instance: &Instance<M>, kind: fmi2StatusKind) -> Result<T, Status> {
    instance.check_phase(Op::GetStatus)?;
    instance.logger.failure(Status::Discard, &format!(
        "fmi2GetXXXStatus: status kind {kind} is not available: this slave runs synchronously (no fmi2Pending)"
    ));
    Err(Status::Discard)
}

// Model Exchange.

/// # Safety
/// `c` is null or a live component of `M`; `event_info` is null or writable.
pub unsafe fn new_discrete_states<M: Model>(c: fmi2Component, event_info: *mut fmi2EventInfo) -> fmi2Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    guarded(component, "fmi2NewDiscreteStates", |comp| {
        // SAFETY: `event_info` is null or writable (the contract).
        let Some(info) = (unsafe { event_info.as_mut() }) else {
            return null_argument(&comp.instance, Op::UpdateDiscreteStates, "eventInfo");
        };
        let status = comp.instance.new_discrete_states();
        if status <= Status::Warning {
            *info = fmi2EventInfo::default();
        }
        status
    })
}

/// # Safety
/// `c` is null or a live component of `M`; the two flags are null or writable.
pub unsafe fn completed_integrator_step<M: Model>(
    c: fmi2Component,
    _no_set_fmu_state_prior: fmi2Boolean,
    enter_event_mode: *mut fmi2Boolean,
    terminate_simulation: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    guarded(component, "fmi2CompletedIntegratorStep", |comp| {
        // SAFETY: both are null or writable (the contract).
        let (Some(event), Some(terminate)) = (unsafe { (enter_event_mode.as_mut(), terminate_simulation.as_mut()) }) else {
            return null_argument(&comp.instance, Op::CompletedIntegratorStep, "enterEventMode or terminateSimulation");
        };
        let status = comp.instance.completed_integrator_step();
        if status <= Status::Warning {
            (*event, *terminate) = (0, 0);
        }
        status
    })
}

/// # Safety
/// `c` is null or a live component of `M`.
pub unsafe fn set_time<M: Model>(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    guarded(component, "fmi2SetTime", |comp| comp.instance.set_time(time))
}

/// # Safety
/// `c` is null or a live component of `M`; `x` is null or points to `nx` values.
pub unsafe fn set_continuous_states<M: Model>(c: fmi2Component, x: *const fmi2Real, nx: usize) -> fmi2Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    guarded(component, "fmi2SetContinuousStates", |comp| {
        // SAFETY: `x` points to `nx` values (the contract).
        let Some(x) = (unsafe { slice(x, nx) }) else {
            return null_argument(&comp.instance, Op::SetContinuousStates, "x");
        };
        comp.instance.set_continuous_states(x)
    })
}

/// The ME getters that fill one array of `n` reals.
#[derive(Clone, Copy)]
pub enum StateArray {
    Derivatives,
    EventIndicators,
    States,
    Nominals,
}

/// # Safety
/// `c` is null or a live component of `M`; `out` is null or points to `n` writable values.
pub unsafe fn get_state_array<M: Model>(c: fmi2Component, which: StateArray, out: *mut fmi2Real, n: usize) -> fmi2Status {
    let call = match which {
        StateArray::Derivatives => Op::GetDerivatives,
        StateArray::EventIndicators => Op::GetEventIndicators,
        StateArray::States => Op::GetContinuousStates,
        StateArray::Nominals => Op::GetNominalsOfContinuousStates,
    };
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    guarded(component, super::rules::name(call), |comp| {
        // SAFETY: `out` points to `n` writable values (the contract).
        let Some(out) = (unsafe { slice_mut(out, n) }) else {
            return null_argument(&comp.instance, call, "the output array");
        };
        match which {
            StateArray::Derivatives => comp.instance.get_derivatives(out),
            StateArray::EventIndicators => comp.instance.get_event_indicators(out.len()),
            StateArray::States => comp.instance.get_continuous_states(out),
            StateArray::Nominals => comp.instance.get_nominals(out),
        }
    })
}

/// Export the FMI 2.0 functions for one model: the 34 of Co-Simulation (every FMU)
/// and the 10 of Model Exchange (which refuse, with a message, on a CS instance; an
/// ME instance exists only for a model with continuous states). Expanded by
/// [`export_fmu!`](crate::export_fmu).
///
/// The functions are one table, a row each: name and C signature, the `fmi-sys`
/// type that checks that signature, and the call into this module
/// ([`__export_rows!`](crate::__export_rows)).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_exports {
    ($model:ty) => {
        mod fmi2_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc)]
            use $crate::fmi::instance::Op;
            use $crate::fmi2::boundary as b;
            use $crate::fmi_sys::fmi2::*;
            type M = $model;
            /// The GUID, computed at the first instantiation after each load.
            static GUID: $crate::fmi::TokenCache = $crate::fmi::TokenCache::new();
            type Text = *const ::std::ffi::c_char;
            type VRs = *const fmi2ValueReference;
            type Kind = fmi2StatusKind;

            $crate::__export_rows! {
                safe fn fmi2GetTypesPlatform() -> Text, checked by fmi2GetTypesPlatformTYPE => b::get_types_platform();
                safe fn fmi2GetVersion() -> Text, checked by fmi2GetVersionTYPE => b::get_version();
                unsafe fn fmi2SetDebugLogging(c: fmi2Component, on: fmi2Boolean, n: usize, categories: *const fmi2String) -> fmi2Status,
                    checked by fmi2SetDebugLoggingTYPE => b::set_debug_logging::<M>(c, on, n, categories);

                unsafe fn fmi2Instantiate(
                    name: fmi2String, fmu_type: fmi2Type, guid: fmi2String, resources: fmi2String,
                    functions: *const fmi2CallbackFunctions, visible: fmi2Boolean, logging_on: fmi2Boolean,
                ) -> fmi2Component,
                    checked by fmi2InstantiateTYPE => b::instantiate::<M>(name, fmu_type, guid, resources, functions, visible, logging_on, &GUID);
                unsafe fn fmi2FreeInstance(c: fmi2Component) -> (), checked by fmi2FreeInstanceTYPE => b::free_instance::<M>(c);

                unsafe fn fmi2SetupExperiment(
                    c: fmi2Component, tolerance_defined: fmi2Boolean, tolerance: fmi2Real,
                    start_time: fmi2Real, stop_time_defined: fmi2Boolean, stop_time: fmi2Real,
                ) -> fmi2Status,
                    checked by fmi2SetupExperimentTYPE
                    => b::setup_experiment::<M>(c, tolerance_defined, tolerance, start_time, stop_time_defined, stop_time);
                unsafe fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status,
                    checked by fmi2EnterInitializationModeTYPE => b::simple_call::<M>(c, Op::EnterInitializationMode);
                unsafe fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status,
                    checked by fmi2ExitInitializationModeTYPE => b::simple_call::<M>(c, Op::ExitInitializationMode);
                unsafe fn fmi2Terminate(c: fmi2Component) -> fmi2Status,
                    checked by fmi2TerminateTYPE => b::simple_call::<M>(c, Op::Terminate);
                unsafe fn fmi2Reset(c: fmi2Component) -> fmi2Status, checked by fmi2ResetTYPE => b::simple_call::<M>(c, Op::Reset);

                unsafe fn fmi2GetReal(c: fmi2Component, vr: VRs, n: usize, value: *mut fmi2Real) -> fmi2Status,
                    checked by fmi2GetRealTYPE => b::get_real::<M>(c, vr, n, value);
                unsafe fn fmi2GetInteger(c: fmi2Component, vr: VRs, n: usize, value: *mut fmi2Integer) -> fmi2Status,
                    checked by fmi2GetIntegerTYPE => b::get_integer::<M>(c, vr, n, value);
                unsafe fn fmi2GetBoolean(c: fmi2Component, vr: VRs, n: usize, value: *mut fmi2Boolean) -> fmi2Status,
                    checked by fmi2GetBooleanTYPE => b::get_boolean::<M>(c, vr, n, value);
                unsafe fn fmi2GetString(c: fmi2Component, vr: VRs, n: usize, value: *mut fmi2String) -> fmi2Status,
                    checked by fmi2GetStringTYPE => b::get_string::<M>(c, vr, n, value);
                unsafe fn fmi2SetReal(c: fmi2Component, vr: VRs, n: usize, value: *const fmi2Real) -> fmi2Status,
                    checked by fmi2SetRealTYPE => b::set_real::<M>(c, vr, n, value);
                unsafe fn fmi2SetInteger(c: fmi2Component, vr: VRs, n: usize, value: *const fmi2Integer) -> fmi2Status,
                    checked by fmi2SetIntegerTYPE => b::set_integer::<M>(c, vr, n, value);
                unsafe fn fmi2SetBoolean(c: fmi2Component, vr: VRs, n: usize, value: *const fmi2Boolean) -> fmi2Status,
                    checked by fmi2SetBooleanTYPE => b::set_boolean::<M>(c, vr, n, value);
                unsafe fn fmi2SetString(c: fmi2Component, vr: VRs, n: usize, value: *const fmi2String) -> fmi2Status,
                    checked by fmi2SetStringTYPE => b::set_string::<M>(c, vr, n, value);

                unsafe fn fmi2GetFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status,
                    checked by fmi2GetFMUstateTYPE => b::get_fmu_state::<M>(c, state);
                unsafe fn fmi2SetFMUstate(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status,
                    checked by fmi2SetFMUstateTYPE => b::set_fmu_state::<M>(c, state);
                unsafe fn fmi2FreeFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status,
                    checked by fmi2FreeFMUstateTYPE => b::free_fmu_state::<M>(c, state);
                unsafe fn fmi2SerializedFMUstateSize(c: fmi2Component, state: fmi2FMUstate, size: *mut usize) -> fmi2Status,
                    checked by fmi2SerializedFMUstateSizeTYPE => b::serialized_fmu_state_size::<M>(c, state, size);
                unsafe fn fmi2SerializeFMUstate(c: fmi2Component, state: fmi2FMUstate, bytes: *mut fmi2Byte, size: usize) -> fmi2Status,
                    checked by fmi2SerializeFMUstateTYPE => b::serialize_fmu_state::<M>(c, state, bytes, size);
                unsafe fn fmi2DeSerializeFMUstate(c: fmi2Component, bytes: *const fmi2Byte, size: usize, state: *mut fmi2FMUstate) -> fmi2Status,
                    checked by fmi2DeSerializeFMUstateTYPE => b::deserialize_fmu_state::<M>(c, bytes, size, state);

                unsafe fn fmi2GetDirectionalDerivative(
                    c: fmi2Component, unknowns: VRs, n_unknowns: usize, knowns: VRs, n_knowns: usize,
                    dv_known: *const fmi2Real, dv_unknown: *mut fmi2Real,
                ) -> fmi2Status,
                    checked by fmi2GetDirectionalDerivativeTYPE
                    => b::directional_derivative::<M>(c, unknowns, n_unknowns, knowns, n_knowns, dv_known, dv_unknown);
                unsafe fn fmi2SetRealInputDerivatives(
                    c: fmi2Component, _vr: VRs, _n: usize, _order: *const fmi2Integer, _value: *const fmi2Real,
                ) -> fmi2Status,
                    checked by fmi2SetRealInputDerivativesTYPE
                    => b::unsupported::<M>(c, "fmi2SetRealInputDerivatives", "inputs are held constant over a step (canInterpolateInputs=\"false\")");
                unsafe fn fmi2GetRealOutputDerivatives(
                    c: fmi2Component, _vr: VRs, _n: usize, _order: *const fmi2Integer, _value: *mut fmi2Real,
                ) -> fmi2Status,
                    checked by fmi2GetRealOutputDerivativesTYPE
                    => b::unsupported::<M>(c, "fmi2GetRealOutputDerivatives", "not provided (maxOutputDerivativeOrder=\"0\")");

                unsafe fn fmi2DoStep(c: fmi2Component, t: fmi2Real, h: fmi2Real, no_set_prior: fmi2Boolean) -> fmi2Status,
                    checked by fmi2DoStepTYPE => b::do_step::<M>(c, t, h, no_set_prior);
                unsafe fn fmi2CancelStep(c: fmi2Component) -> fmi2Status,
                    checked by fmi2CancelStepTYPE => b::unsupported::<M>(c, "fmi2CancelStep", "steps run synchronously and are never pending");
                unsafe fn fmi2GetStatus(c: fmi2Component, s: Kind, value: *mut fmi2Status) -> fmi2Status,
                    checked by fmi2GetStatusTYPE => b::get_status::<M, fmi2Status>(c, "fmi2GetStatus", s, value, b::no_status);
                unsafe fn fmi2GetRealStatus(c: fmi2Component, s: Kind, value: *mut fmi2Real) -> fmi2Status,
                    checked by fmi2GetRealStatusTYPE => b::get_status::<M, fmi2Real>(c, "fmi2GetRealStatus", s, value, b::real_status);
                unsafe fn fmi2GetIntegerStatus(c: fmi2Component, s: Kind, value: *mut fmi2Integer) -> fmi2Status,
                    checked by fmi2GetIntegerStatusTYPE
                    => b::get_status::<M, fmi2Integer>(c, "fmi2GetIntegerStatus", s, value, b::no_status);
                unsafe fn fmi2GetBooleanStatus(c: fmi2Component, s: Kind, value: *mut fmi2Boolean) -> fmi2Status,
                    checked by fmi2GetBooleanStatusTYPE
                    => b::get_status::<M, fmi2Boolean>(c, "fmi2GetBooleanStatus", s, value, b::boolean_status);
                unsafe fn fmi2GetStringStatus(c: fmi2Component, s: Kind, value: *mut fmi2String) -> fmi2Status,
                    checked by fmi2GetStringStatusTYPE
                    => b::get_status::<M, fmi2String>(c, "fmi2GetStringStatus", s, value, b::no_status);

                unsafe fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status,
                    checked by fmi2EnterEventModeTYPE => b::simple_call::<M>(c, Op::EnterEventMode);
                unsafe fn fmi2NewDiscreteStates(c: fmi2Component, info: *mut fmi2EventInfo) -> fmi2Status,
                    checked by fmi2NewDiscreteStatesTYPE => b::new_discrete_states::<M>(c, info);
                unsafe fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status,
                    checked by fmi2EnterContinuousTimeModeTYPE => b::simple_call::<M>(c, Op::EnterContinuousTimeMode);
                unsafe fn fmi2CompletedIntegratorStep(
                    c: fmi2Component, no_set_prior: fmi2Boolean, enter_event_mode: *mut fmi2Boolean, terminate: *mut fmi2Boolean,
                ) -> fmi2Status,
                    checked by fmi2CompletedIntegratorStepTYPE
                    => b::completed_integrator_step::<M>(c, no_set_prior, enter_event_mode, terminate);
                unsafe fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status,
                    checked by fmi2SetTimeTYPE => b::set_time::<M>(c, time);
                unsafe fn fmi2SetContinuousStates(c: fmi2Component, x: *const fmi2Real, nx: usize) -> fmi2Status,
                    checked by fmi2SetContinuousStatesTYPE => b::set_continuous_states::<M>(c, x, nx);
                unsafe fn fmi2GetDerivatives(c: fmi2Component, dx: *mut fmi2Real, nx: usize) -> fmi2Status,
                    checked by fmi2GetDerivativesTYPE => b::get_state_array::<M>(c, b::StateArray::Derivatives, dx, nx);
                unsafe fn fmi2GetEventIndicators(c: fmi2Component, z: *mut fmi2Real, ni: usize) -> fmi2Status,
                    checked by fmi2GetEventIndicatorsTYPE => b::get_state_array::<M>(c, b::StateArray::EventIndicators, z, ni);
                unsafe fn fmi2GetContinuousStates(c: fmi2Component, x: *mut fmi2Real, nx: usize) -> fmi2Status,
                    checked by fmi2GetContinuousStatesTYPE => b::get_state_array::<M>(c, b::StateArray::States, x, nx);
                unsafe fn fmi2GetNominalsOfContinuousStates(c: fmi2Component, x: *mut fmi2Real, nx: usize) -> fmi2Status,
                    checked by fmi2GetNominalsOfContinuousStatesTYPE => b::get_state_array::<M>(c, b::StateArray::Nominals, x, nx);
            }
        }
    };
}
