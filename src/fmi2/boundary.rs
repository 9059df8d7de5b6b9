//! The thin C boundary: the only `unsafe` code of the project.
//!
//! Each function here turns the host's raw pointers into safe slices, calls the
//! [`Instance`] state machine, and turns its [`Status`] back into `fmi2Status`.
//! Every entry runs under `catch_unwind` ([`guarded`]): a panic never crosses into
//! the host; it becomes `fmi2Fatal` with a logged message. [`export_fmu!`](crate::export_fmu)
//! generates the `#[no_mangle]` symbols of one model from one table, each checked at
//! compile time against the `fmi-sys` function-pointer type of its name.
//!
//! `unsafe` is kept to the raw-pointer work: each block turns one pointer (the
//! component handle, an array, a string, an FMU state) into a reference, under the
//! `// SAFETY:` comment that says which part of the caller's contract makes it
//! sound; everything after that is safe Rust. An FMI 3.0 boundary would be a
//! sibling of this file with its own C types, reusing the same instance core.
#![allow(unsafe_code)]

use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::Arc;

use fmi_sys::fmi2::*;

use super::instance::{Call, Instance, Snapshot};
use super::Definition;
use crate::fmi::logging::{Category, LogSink, Logger, NoSink};
use crate::fmi::{Model, Status};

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

fn c_text(text: &str) -> CString {
    CString::new(text.replace('\0', " ")).expect("NULs were replaced")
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

/// What `fmi2Component` points to.
pub struct Component<M: Model> {
    pub instance: Instance<M>,
    /// Keeps the strings `fmi2GetString` returned alive until the next call.
    strings: Vec<CString>,
    /// Every FMU state this instance handed out and the master has not freed. A state
    /// pointer is only ever dereferenced after it is found here, so a foreign, stale or
    /// already freed one is refused without being read; `fmi2FreeInstance` frees what is
    /// left (FMI 2.0: freeing the instance frees everything the FMU allocated for it).
    states: Vec<*mut StateBox<M>>,
}

impl<M: Model> Drop for Component<M> {
    fn drop(&mut self) {
        for state in self.states.drain(..) {
            // SAFETY: every pointer in `states` came from `Box::into_raw` in
            // `store_state` and was removed from the list when freed.
            drop(unsafe { Box::from_raw(state) });
        }
    }
}

/// What `fmi2FMUstate` points to.
struct StateBox<M: Model> {
    snapshot: Snapshot<M>,
    /// The serialized bytes, cached between `fmi2SerializedFMUstateSize` and
    /// `fmi2SerializeFMUstate`.
    serialized: Option<Vec<u8>>,
}

fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".to_string()
    }
}

/// The component behind the handle `c`, or `None` for a null handle.
///
/// # Safety
/// `c` is null or a pointer returned by `instantiate::<M>` and not yet freed, and no
/// other reference to it is live: the host calls one instance from one thread at a
/// time (FMI 2.0, section 2.1.5).
unsafe fn component<'a, M: Model>(c: fmi2Component) -> Option<&'a mut Component<M>> {
    // SAFETY: the function's contract; `instantiate` made `c` from a `Box<Component<M>>`.
    unsafe { (c as *mut Component<M>).as_mut() }
}

/// Run `body` on the component (an `fmi2Error` for a null handle), with no panic
/// escaping: a panic marks the instance fatal, is logged, and returns `fmi2Fatal`.
fn guarded<M: Model>(
    component: Option<&mut Component<M>>,
    function: &str,
    body: impl FnOnce(&mut Component<M>) -> Status,
) -> fmi2Status {
    let Some(component) = component else {
        return fmi2Status_fmi2Error;
    };
    match catch_unwind(AssertUnwindSafe(|| body(&mut *component))) {
        Ok(status) => status_to_c(status),
        Err(payload) => {
            let message = format!("{function}: internal error, the instance cannot go on: {}", panic_message(&*payload));
            let _ = catch_unwind(AssertUnwindSafe(|| {
                component.instance.mark_fatal();
                component.instance.logger.fatal(&message);
            }));
            fmi2Status_fmi2Fatal
        }
    }
}

/// Run `body` on the instance behind `c`, with no panic escaping.
///
/// # Safety
/// `c` is null or a pointer returned by `instantiate::<M>` and not yet freed.
pub unsafe fn with_component<M: Model>(
    c: fmi2Component,
    function: &str,
    body: impl FnOnce(&mut Component<M>) -> Status,
) -> fmi2Status {
    // SAFETY: the function's contract is `component`'s.
    guarded(unsafe { component::<M>(c) }, function, body)
}

/// A slice from a C array, or `None` if the pointer is null while `n > 0`.
///
/// # Safety
/// A non-null `ptr` points to `n` valid elements.
unsafe fn slice<'a, T>(ptr: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if ptr.is_null() {
        None
    } else {
        // SAFETY: the caller's contract.
        Some(unsafe { std::slice::from_raw_parts(ptr, n) })
    }
}

/// # Safety
/// A non-null `ptr` points to `n` valid, writable elements.
unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if ptr.is_null() {
        None
    } else {
        // SAFETY: the caller's contract.
        Some(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
    }
}

/// # Safety
/// A non-null `s` is a NUL-terminated string.
unsafe fn text(s: fmi2String) -> Option<String> {
    if s.is_null() {
        None
    } else {
        // SAFETY: the caller's contract.
        Some(unsafe { CStr::from_ptr(s) }.to_string_lossy().into_owned())
    }
}

fn null_argument<M: Model>(instance: &Instance<M>, call: Call, what: &str) -> Status {
    instance.reject(call, format!("{what} is a null pointer"))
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
                instance_name: c_text(if name.is_empty() { M::INFO.model_identifier } else { &name }),
            }),
            None => Box::new(NoSink),
        };
        let logger = Logger::new(sink, logging_on != 0);
        if name.is_empty() {
            logger.error("fmi2Instantiate: instanceName is missing or empty");
            return std::ptr::null_mut();
        }
        if callbacks.is_none() {
            return std::ptr::null_mut();
        }
        if fmu_type != fmi2Type_fmi2CoSimulation {
            logger.error(&format!(
                "fmi2Instantiate: {} is a Co-Simulation FMU only; Model Exchange is not provided",
                M::INFO.model_identifier
            ));
            return std::ptr::null_mut();
        }
        // Built per instance and owned by it, never kept in a static: a static in a
        // library that the host unloads (fmpy does, at fmi2FreeInstance) is never
        // dropped, so its heap would be lost at every unload.
        let definition = Arc::new(Definition::<M>::new());
        // SAFETY: `fmuGUID` is null or NUL-terminated (the contract).
        let guid = unsafe { text(fmu_guid) }.unwrap_or_default();
        if guid != definition.guid {
            logger.error(&format!(
                "fmi2Instantiate: GUID {guid:?} does not match this FMU's {}; the modelDescription.xml is from another build",
                definition.guid
            ));
            return std::ptr::null_mut();
        }
        let component =
            Box::new(Component { instance: Instance::new(&definition, logger), strings: Vec::new(), states: Vec::new() });
        Box::into_raw(component) as fmi2Component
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
        let instance = &mut comp.instance;
        if let Err(status) = instance.check_phase(Call::SetDebugLogging) {
            return status;
        }
        let on = logging_on != 0;
        if n_categories == 0 {
            instance.logger.enable_all(on);
            return Status::Ok;
        }
        // SAFETY: `categories` points to `n_categories` strings (the contract).
        let Some(names) = (unsafe { slice(categories, n_categories) }) else {
            return null_argument(instance, Call::SetDebugLogging, "categories");
        };
        let mut chosen = Vec::with_capacity(names.len());
        for &name in names {
            // SAFETY: each category name is null or NUL-terminated (the contract).
            let name = unsafe { text(name) }.unwrap_or_default();
            match Category::from_name(&name) {
                Some(category) => chosen.push(category),
                None => {
                    let known: Vec<_> = Category::ALL.iter().map(|c| c.name()).collect();
                    return instance.reject(
                        Call::SetDebugLogging,
                        format!("unknown log category {name:?}; known: {}", known.join(", ")),
                    );
                }
            }
        }
        for category in chosen {
            instance.logger.set(category, on);
        }
        Status::Ok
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
pub unsafe fn simple_call<M: Model>(c: fmi2Component, call: Call) -> fmi2Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    guarded(component, call.name(), |comp| {
        comp.instance.logger.call(|| call.name().to_string());
        match call {
            Call::EnterInitializationMode => comp.instance.enter_initialization_mode(),
            Call::ExitInitializationMode => comp.instance.exit_initialization_mode(),
            Call::Terminate => comp.instance.terminate(),
            Call::Reset => comp.instance.reset(),
            other => comp.instance.reject(other, "not a simple call"),
        }
    })
}

macro_rules! getter {
    ($name:ident, $c_type:ty, $rust:ty, $method:ident, $to_c:expr) => {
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
                    return null_argument(instance, Call::Get, "vr or value");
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

getter!(get_real, fmi2Real, f64, get_real, |x| x);
getter!(get_integer, fmi2Integer, i32, get_integer, |x| x);
getter!(get_boolean, fmi2Boolean, bool, get_boolean, |x: bool| x as fmi2Boolean);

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
            return null_argument(&comp.instance, Call::Get, "vr or value");
        };
        match comp.instance.get_string(vr) {
            Ok((texts, status)) => {
                comp.strings = texts.iter().map(|t| c_text(t)).collect();
                for (out, s) in value.iter_mut().zip(&comp.strings) {
                    *out = s.as_ptr();
                }
                status
            }
            Err(status) => status,
        }
    })
}

macro_rules! setter {
    ($name:ident, $c_type:ty, $method:ident, $from_c:expr) => {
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
                    return null_argument(instance, Call::Set, "vr or value");
                };
                instance.logger.call(|| format!("{}(vr {vr:?})", stringify!($name)));
                let converted: Vec<_> = value.iter().map(|&x| $from_c(x)).collect();
                instance.$method(vr, &converted)
            })
        }
    };
}

setter!(set_real, fmi2Real, set_real, |x| x);
setter!(set_integer, fmi2Integer, set_integer, |x| x);
setter!(set_boolean, fmi2Boolean, set_boolean, |x: fmi2Boolean| x != 0);
// SAFETY: each string is null or NUL-terminated (`fmi2SetString`'s contract).
setter!(set_string, fmi2String, set_string, |x: fmi2String| unsafe { text(x) }.unwrap_or_default());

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
    guarded(component, "fmi2GetFMUstate", |comp| {
        // SAFETY: `state` is null or writable (the contract).
        let Some(state) = (unsafe { state.as_mut() }) else {
            return null_argument(&comp.instance, Call::GetFmuState, "FMUstate");
        };
        let snapshot = match comp.instance.snapshot() {
            Ok(s) => s,
            Err(status) => return status,
        };
        store_state(comp, state, snapshot)
    })
}

/// Put `snapshot` into `*state`: a new box if it is null, else overwrite the one
/// there (FMI 2.0: the FMU reuses a state it allocated before).
fn store_state<M: Model>(comp: &mut Component<M>, state: &mut fmi2FMUstate, snapshot: Snapshot<M>) -> Status {
    if state.is_null() {
        let fresh = Box::into_raw(Box::new(StateBox { snapshot, serialized: None }));
        comp.states.push(fresh);
        *state = fresh as fmi2FMUstate;
        return Status::Ok;
    }
    match state_box::<M>(comp, *state, Call::GetFmuState) {
        Ok(existing) => {
            existing.snapshot = snapshot;
            existing.serialized = None;
            Status::Ok
        }
        Err(status) => status,
    }
}

/// The state behind `state`, if this instance made it and it is not freed.
fn state_box<'a, M: Model>(comp: &Component<M>, state: fmi2FMUstate, call: Call) -> Result<&'a mut StateBox<M>, Status> {
    if state.is_null() {
        return Err(null_argument(&comp.instance, call, "FMUstate"));
    }
    let state = state as *mut StateBox<M>;
    if !comp.states.contains(&state) {
        return Err(comp.instance.reject(
            call,
            "the FMU state was not made by this instance (it belongs to another model or instance, or was freed)",
        ));
    }
    // SAFETY: found among the live states this instance allocated (`Box::into_raw`
    // in `store_state`, not yet freed), so it points to a valid `StateBox<M>`.
    Ok(unsafe { &mut *state })
}

/// # Safety
/// `c` is null or a live component of `M`.
pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    guarded(component, "fmi2SetFMUstate", |comp| match state_box::<M>(comp, state, Call::SetFmuState) {
        Ok(b) => {
            let snapshot = b.snapshot.clone();
            comp.instance.restore(&snapshot)
        }
        Err(status) => status,
    })
}

/// # Safety
/// `c` is null or a live component of `M`; `state` is null or points to a
/// writable `fmi2FMUstate`.
pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    guarded(component, "fmi2FreeFMUstate", |comp| {
        if let Err(status) = comp.instance.check_phase(Call::FreeFmuState) {
            return status;
        }
        // SAFETY: `state` is null or writable (the contract).
        let Some(state) = (unsafe { state.as_mut() }) else {
            return Status::Ok; // freeing nothing is a no-op, like free(NULL)
        };
        if state.is_null() {
            return Status::Ok;
        }
        match state_box::<M>(comp, *state, Call::FreeFmuState) {
            Ok(b) => {
                let b = b as *mut StateBox<M>;
                comp.states.retain(|&s| s != b);
                // SAFETY: `b` came from `Box::into_raw` in `store_state` and was
                // live (checked by `state_box`); it has just left the list, so it is
                // freed exactly once.
                drop(unsafe { Box::from_raw(b) });
                *state = std::ptr::null_mut();
                Status::Ok
            }
            Err(status) => status,
        }
    })
}

/// # Safety
/// `c` is null or a live component of `M`; `size` is null or writable.
pub unsafe fn serialized_fmu_state_size<M: Model>(c: fmi2Component, state: fmi2FMUstate, size: *mut usize) -> fmi2Status {
    // SAFETY: `c`'s contract.
    let component = unsafe { component::<M>(c) };
    guarded(component, "fmi2SerializedFMUstateSize", |comp| {
        // SAFETY: `size` is null or writable (the contract).
        let Some(size) = (unsafe { size.as_mut() }) else {
            return null_argument(&comp.instance, Call::SerializeFmuState, "size");
        };
        let b = match state_box::<M>(comp, state, Call::SerializeFmuState) {
            Ok(b) => b,
            Err(status) => return status,
        };
        if b.serialized.is_none() {
            match comp.instance.serialize_snapshot(&b.snapshot) {
                Ok(bytes) => b.serialized = Some(bytes),
                Err(status) => return status,
            }
        }
        *size = b.serialized.as_ref().map_or(0, Vec::len);
        Status::Ok
    })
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
    guarded(component, "fmi2SerializeFMUstate", |comp| {
        let b = match state_box::<M>(comp, state, Call::SerializeFmuState) {
            Ok(b) => b,
            Err(status) => return status,
        };
        let bytes = match b.serialized.take() {
            Some(bytes) => bytes,
            None => match comp.instance.serialize_snapshot(&b.snapshot) {
                Ok(bytes) => bytes,
                Err(status) => return status,
            },
        };
        // SAFETY: `serialized_state` points to `size` writable bytes (the contract).
        let result = match unsafe { slice_mut(serialized_state as *mut u8, size) } {
            None => null_argument(&comp.instance, Call::SerializeFmuState, "serializedState"),
            Some(_) if size < bytes.len() => comp.instance.reject(
                Call::SerializeFmuState,
                format!("buffer of {size} bytes is smaller than the state's {} bytes", bytes.len()),
            ),
            Some(out) => {
                out[..bytes.len()].copy_from_slice(&bytes);
                Status::Ok
            }
        };
        b.serialized = Some(bytes);
        result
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
    guarded(component, "fmi2DeSerializeFMUstate", |comp| {
        // SAFETY: `serialized_state` points to `size` bytes and `state` is null or
        // writable (the contract).
        let (Some(bytes), Some(state)) = (unsafe { (slice(serialized_state as *const u8, size), state.as_mut()) }) else {
            return null_argument(&comp.instance, Call::DeserializeFmuState, "serializedState or FMUstate");
        };
        match comp.instance.deserialize_snapshot(bytes) {
            Ok(snapshot) => store_state(comp, state, snapshot),
            Err(status) => status,
        }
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
            return null_argument(&comp.instance, Call::GetStatus, "value");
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
    instance.check_phase(Call::GetStatus)?;
    instance.logger.failure(Status::Discard, &format!(
        "fmi2GetXXXStatus: status kind {kind} is not available: this slave runs synchronously (no fmi2Pending)"
    ));
    Err(Status::Discard)
}

/// One exported function of the table in [`export_fmu!`](crate::export_fmu): the
/// `#[no_mangle]` symbol, and a constant that fails to compile unless the symbol has
/// exactly the type of the standard's header (`fmi-sys`'s `fmi2XTYPE`).
///
/// `safe` rows take no pointers; `unsafe` rows are `unsafe extern "C"` and forward
/// the host's contract to the [`boundary`](crate::fmi2::boundary) function named in
/// the row, whose `# Safety` section states it.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_export {
    ($(
        $safety:ident fn $name:ident($($arg:ident: $ty:ty),* $(,)?) -> $ret:ty, checked by $check:ident => $body:expr;
    )*) => {
        $( $crate::__fmi2_export!(@one $safety $name ($($arg: $ty),*) $ret, $check, $body); )*
    };
    (@one safe $name:ident ($($arg:ident: $ty:ty),*) $ret:ty, $check:ident, $body:expr) => {
        #[no_mangle]
        pub extern "C" fn $name($($arg: $ty),*) -> $ret {
            $body
        }
        const _: $check = Some($name);
    };
    (@one unsafe $name:ident ($($arg:ident: $ty:ty),*) $ret:ty, $check:ident, $body:expr) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name($($arg: $ty),*) -> $ret {
            // SAFETY: the host calls this symbol under the FMI 2.0 contract of its
            // name, which is the `# Safety` contract of the function it forwards to.
            unsafe { $body }
        }
        const _: $check = Some($name);
    };
}

/// Export the 34 FMI 2.0 Co-Simulation functions for one model. Use once, in the
/// model's cdylib crate: `stewart::export_fmu!(stewart::models::Trajectory);`
///
/// The functions are one table, a row each: name and C signature, the `fmi-sys`
/// type that checks that signature, and the call into this module. It is a
/// `macro_rules!` table rather than a proc-macro or a build script because the
/// rows are all there is to generate: a proc-macro would need a crate of its own
/// and a build script generated code nobody reads, while this table is the list of
/// the standard's functions, checked by the compiler against its header.
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        mod fmi2_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc)]
            use $crate::fmi2::boundary as b;
            use $crate::fmi2::instance::Call;
            use $crate::fmi_sys::fmi2::*;
            type M = $model;
            type Text = *const ::std::ffi::c_char;
            type VRs = *const fmi2ValueReference;
            type Kind = fmi2StatusKind;

            $crate::__fmi2_export! {
                safe fn fmi2GetTypesPlatform() -> Text, checked by fmi2GetTypesPlatformTYPE => b::get_types_platform();
                safe fn fmi2GetVersion() -> Text, checked by fmi2GetVersionTYPE => b::get_version();
                unsafe fn fmi2SetDebugLogging(c: fmi2Component, on: fmi2Boolean, n: usize, categories: *const fmi2String) -> fmi2Status,
                    checked by fmi2SetDebugLoggingTYPE => b::set_debug_logging::<M>(c, on, n, categories);

                unsafe fn fmi2Instantiate(
                    name: fmi2String, fmu_type: fmi2Type, guid: fmi2String, resources: fmi2String,
                    functions: *const fmi2CallbackFunctions, visible: fmi2Boolean, logging_on: fmi2Boolean,
                ) -> fmi2Component,
                    checked by fmi2InstantiateTYPE => b::instantiate::<M>(name, fmu_type, guid, resources, functions, visible, logging_on);
                unsafe fn fmi2FreeInstance(c: fmi2Component) -> (), checked by fmi2FreeInstanceTYPE => b::free_instance::<M>(c);

                unsafe fn fmi2SetupExperiment(
                    c: fmi2Component, tolerance_defined: fmi2Boolean, tolerance: fmi2Real,
                    start_time: fmi2Real, stop_time_defined: fmi2Boolean, stop_time: fmi2Real,
                ) -> fmi2Status,
                    checked by fmi2SetupExperimentTYPE
                    => b::setup_experiment::<M>(c, tolerance_defined, tolerance, start_time, stop_time_defined, stop_time);
                unsafe fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status,
                    checked by fmi2EnterInitializationModeTYPE => b::simple_call::<M>(c, Call::EnterInitializationMode);
                unsafe fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status,
                    checked by fmi2ExitInitializationModeTYPE => b::simple_call::<M>(c, Call::ExitInitializationMode);
                unsafe fn fmi2Terminate(c: fmi2Component) -> fmi2Status,
                    checked by fmi2TerminateTYPE => b::simple_call::<M>(c, Call::Terminate);
                unsafe fn fmi2Reset(c: fmi2Component) -> fmi2Status, checked by fmi2ResetTYPE => b::simple_call::<M>(c, Call::Reset);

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
                    c: fmi2Component, _unknowns: VRs, _n_unknowns: usize, _knowns: VRs, _n_knowns: usize,
                    _dv_known: *const fmi2Real, _dv_unknown: *mut fmi2Real,
                ) -> fmi2Status,
                    checked by fmi2GetDirectionalDerivativeTYPE
                    => b::unsupported::<M>(c, "fmi2GetDirectionalDerivative", "not provided (providesDirectionalDerivative=\"false\")");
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
            }
        }
    };
}
