//! The thin C boundary: the only `unsafe` code of the project.
//!
//! Each function here turns the host's raw pointers into safe slices, calls the
//! [`Instance`] state machine, and turns its [`Status`] back into `fmi2Status`.
//! Every entry runs under `catch_unwind`: a panic never crosses into the host; it
//! becomes `fmi2Fatal` with a logged message. [`export_fmu!`](crate::export_fmu)
//! generates the `#[no_mangle]` symbols of one model, each checked at compile time
//! against the `fmi-sys` function-pointer type of its name.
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

/// Run `body` on the instance behind `c`, with no panic escaping.
///
/// # Safety
/// `c` is null or a pointer returned by `instantiate::<M>` and not yet freed.
pub unsafe fn with_component<M: Model>(
    c: fmi2Component,
    function: &str,
    body: impl FnOnce(&mut Component<M>) -> Status,
) -> fmi2Status {
    if c.is_null() {
        return fmi2Status_fmi2Error;
    }
    let component = c as *mut Component<M>;
    // SAFETY: see the function's contract; the host calls one instance from one
    // thread at a time (FMI 2.0, section 2.1.5).
    let outcome = catch_unwind(AssertUnwindSafe(|| body(unsafe { &mut *component })));
    match outcome {
        Ok(status) => status_to_c(status),
        Err(payload) => {
            let message = format!("{function}: internal error, the instance cannot go on: {}", panic_message(&*payload));
            let _ = catch_unwind(AssertUnwindSafe(|| {
                // SAFETY: as above; the panicking borrow has ended.
                let component = unsafe { &mut *component };
                component.instance.mark_fatal();
                component.instance.logger.fatal(&message);
            }));
            fmi2Status_fmi2Fatal
        }
    }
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
/// The arguments follow `fmi2Instantiate`'s contract.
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
        // SAFETY: the host passes NUL-terminated strings and a valid struct.
        let name = unsafe { text(instance_name) }.unwrap_or_default();
        let sink: Box<dyn LogSink> = match unsafe { functions.as_ref() } {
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
        if functions.is_null() {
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
        // SAFETY: the contract: `c` came from `Box::into_raw` in `instantiate`.
        drop(unsafe { Box::from_raw(c as *mut Component<M>) });
    }));
}

/// # Safety
/// `fmi2SetDebugLogging`'s contract.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    unsafe {
        with_component::<M>(c, "fmi2SetDebugLogging", |comp| {
            let instance = &mut comp.instance;
            if let Err(status) = instance.check_phase(Call::SetDebugLogging) {
                return status;
            }
            let on = logging_on != 0;
            if n_categories == 0 {
                instance.logger.enable_all(on);
                return Status::Ok;
            }
            let Some(names) = slice(categories, n_categories) else {
                return null_argument(instance, Call::SetDebugLogging, "categories");
            };
            let mut chosen = Vec::with_capacity(names.len());
            for &name in names {
                let name = text(name).unwrap_or_default();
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
}

/// # Safety
/// `fmi2SetupExperiment`'s contract.
pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    unsafe {
        with_component::<M>(c, "fmi2SetupExperiment", |comp| {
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
}

/// # Safety
/// `c` is null or a live component of model `M`.
pub unsafe fn simple_call<M: Model>(c: fmi2Component, call: Call) -> fmi2Status {
    unsafe {
        with_component::<M>(c, call.name(), |comp| {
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
}

macro_rules! getter {
    ($name:ident, $c_type:ty, $rust:ty, $method:ident, $to_c:expr) => {
        /// # Safety
        /// The FMI contract of the corresponding `fmi2GetXXX`.
        pub unsafe fn $name<M: Model>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut $c_type,
        ) -> fmi2Status {
            unsafe {
                with_component::<M>(c, stringify!($name), |comp| {
                    let instance = &mut comp.instance;
                    let (Some(vr), Some(value)) = (slice(vr, nvr), slice_mut(value, nvr)) else {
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
        }
    };
}

getter!(get_real, fmi2Real, f64, get_real, |x| x);
getter!(get_integer, fmi2Integer, i32, get_integer, |x| x);
getter!(get_boolean, fmi2Boolean, bool, get_boolean, |x: bool| x as fmi2Boolean);

/// # Safety
/// `fmi2GetString`'s contract.
pub unsafe fn get_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe {
        with_component::<M>(c, "fmi2GetString", |comp| {
            let (Some(vr), Some(value)) = (slice(vr, nvr), slice_mut(value, nvr)) else {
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
}

macro_rules! setter {
    ($name:ident, $c_type:ty, $method:ident, $from_c:expr) => {
        /// # Safety
        /// The FMI contract of the corresponding `fmi2SetXXX`.
        pub unsafe fn $name<M: Model>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const $c_type,
        ) -> fmi2Status {
            unsafe {
                with_component::<M>(c, stringify!($name), |comp| {
                    let instance = &mut comp.instance;
                    let (Some(vr), Some(value)) = (slice(vr, nvr), slice(value, nvr)) else {
                        return null_argument(instance, Call::Set, "vr or value");
                    };
                    instance.logger.call(|| format!("{}(vr {vr:?})", stringify!($name)));
                    let converted: Vec<_> = value.iter().map(|&x| $from_c(x)).collect();
                    instance.$method(vr, &converted)
                })
            }
        }
    };
}

setter!(set_real, fmi2Real, set_real, |x| x);
setter!(set_integer, fmi2Integer, set_integer, |x| x);
setter!(set_boolean, fmi2Boolean, set_boolean, |x: fmi2Boolean| x != 0);
setter!(set_string, fmi2String, set_string, |x: fmi2String| text(x).unwrap_or_default());

/// # Safety
/// `fmi2DoStep`'s contract.
pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with_component::<M>(c, "fmi2DoStep", |comp| {
            comp.instance.logger.call(|| {
                format!("fmi2DoStep(t = {current_communication_point}, h = {communication_step_size})")
            });
            comp.instance.do_step(current_communication_point, communication_step_size)
        })
    }
}

/// # Safety
/// `fmi2GetFMUstate`'s contract.
pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    unsafe {
        with_component::<M>(c, "fmi2GetFMUstate", |comp| {
            if state.is_null() {
                return null_argument(&comp.instance, Call::GetFmuState, "FMUstate");
            }
            let snapshot = match comp.instance.snapshot() {
                Ok(s) => s,
                Err(status) => return status,
            };
            store_state(comp, state, snapshot)
        })
    }
}

/// Put `snapshot` into `*state`: a new box if it is null, else overwrite the one
/// there (FMI 2.0: the FMU reuses a state it allocated before).
///
/// # Safety
/// `state` points to a writable `fmi2FMUstate`.
unsafe fn store_state<M: Model>(comp: &mut Component<M>, state: *mut fmi2FMUstate, snapshot: Snapshot<M>) -> Status {
    unsafe {
        if (*state).is_null() {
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
    // SAFETY: found among the live states this instance allocated.
    Ok(unsafe { &mut *state })
}

/// # Safety
/// `fmi2SetFMUstate`'s contract.
pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    unsafe {
        with_component::<M>(c, "fmi2SetFMUstate", |comp| match state_box::<M>(comp, state, Call::SetFmuState) {
            Ok(b) => {
                let snapshot = b.snapshot.clone();
                comp.instance.restore(&snapshot)
            }
            Err(status) => status,
        })
    }
}

/// # Safety
/// `fmi2FreeFMUstate`'s contract.
pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    unsafe {
        with_component::<M>(c, "fmi2FreeFMUstate", |comp| {
            if let Err(status) = comp.instance.check_phase(Call::FreeFmuState) {
                return status;
            }
            if state.is_null() || (*state).is_null() {
                return Status::Ok; // freeing nothing is a no-op, like free(NULL)
            }
            match state_box::<M>(comp, *state, Call::FreeFmuState) {
                Ok(b) => {
                    let b = b as *mut StateBox<M>;
                    comp.states.retain(|&s| s != b);
                    drop(Box::from_raw(b));
                    *state = std::ptr::null_mut();
                    Status::Ok
                }
                Err(status) => status,
            }
        })
    }
}

/// # Safety
/// `fmi2SerializedFMUstateSize`'s contract.
pub unsafe fn serialized_fmu_state_size<M: Model>(c: fmi2Component, state: fmi2FMUstate, size: *mut usize) -> fmi2Status {
    unsafe {
        with_component::<M>(c, "fmi2SerializedFMUstateSize", |comp| {
            if size.is_null() {
                return null_argument(&comp.instance, Call::SerializeFmuState, "size");
            }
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
}

/// # Safety
/// `fmi2SerializeFMUstate`'s contract.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    serialized_state: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    unsafe {
        with_component::<M>(c, "fmi2SerializeFMUstate", |comp| {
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
            let result = match slice_mut(serialized_state as *mut u8, size) {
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
}

/// # Safety
/// `fmi2DeSerializeFMUstate`'s contract.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    serialized_state: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        with_component::<M>(c, "fmi2DeSerializeFMUstate", |comp| {
            let (Some(bytes), false) = (slice(serialized_state as *const u8, size), state.is_null()) else {
                return null_argument(&comp.instance, Call::DeserializeFmuState, "serializedState or FMUstate");
            };
            match comp.instance.deserialize_snapshot(bytes) {
                Ok(snapshot) => store_state(comp, state, snapshot),
                Err(status) => status,
            }
        })
    }
}

/// # Safety
/// `c` is null or a live component of model `M`.
pub unsafe fn unsupported<M: Model>(c: fmi2Component, function: &str, why: &str) -> fmi2Status {
    unsafe {
        with_component::<M>(c, function, |comp| {
            comp.instance.logger.error(&format!("{function}: {why}"));
            Status::Error
        })
    }
}

/// # Safety
/// `fmi2GetStatus`-family contract; `value` is written on success.
pub unsafe fn get_status<M: Model, T>(
    c: fmi2Component,
    function: &str,
    kind: fmi2StatusKind,
    value: *mut T,
    read: impl FnOnce(&Instance<M>, fmi2StatusKind) -> Result<T, Status>,
) -> fmi2Status {
    unsafe {
        with_component::<M>(c, function, |comp| {
            if value.is_null() {
                return null_argument(&comp.instance, Call::GetStatus, "value");
            }
            match read(&comp.instance, kind) {
                Ok(x) => {
                    *value = x;
                    Status::Ok
                }
                Err(status) => status,
            }
        })
    }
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

/// Export the 34 FMI 2.0 Co-Simulation functions for one model. Use once, in the
/// model's cdylib crate: `stewart::export_fmu!(stewart::models::Trajectory);`
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        mod fmi2_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc)]
            use $crate::fmi2::boundary as b;
            use $crate::fmi2::instance::Call;
            use $crate::fmi_sys::fmi2::*;
            type M = $model;

            // Each `const _: fmi2XTYPE = Some(fmi2X)` below fails to compile unless the
            // exported function has exactly the type of the standard's header.

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const ::std::ffi::c_char {
                b::get_types_platform()
            }
            const _: fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);

            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const ::std::ffi::c_char {
                b::get_version()
            }
            const _: fmi2GetVersionTYPE = Some(fmi2GetVersion);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                on: fmi2Boolean,
                n: usize,
                categories: *const fmi2String,
            ) -> fmi2Status {
                unsafe { b::set_debug_logging::<M>(c, on, n, categories) }
            }
            const _: fmi2SetDebugLoggingTYPE = Some(fmi2SetDebugLogging);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: fmi2String,
                fmu_type: fmi2Type,
                guid: fmi2String,
                resources: fmi2String,
                functions: *const fmi2CallbackFunctions,
                visible: fmi2Boolean,
                logging_on: fmi2Boolean,
            ) -> fmi2Component {
                unsafe { b::instantiate::<M>(name, fmu_type, guid, resources, functions, visible, logging_on) }
            }
            const _: fmi2InstantiateTYPE = Some(fmi2Instantiate);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                unsafe { b::free_instance::<M>(c) }
            }
            const _: fmi2FreeInstanceTYPE = Some(fmi2FreeInstance);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                tolerance_defined: fmi2Boolean,
                tolerance: fmi2Real,
                start_time: fmi2Real,
                stop_time_defined: fmi2Boolean,
                stop_time: fmi2Real,
            ) -> fmi2Status {
                unsafe { b::setup_experiment::<M>(c, tolerance_defined, tolerance, start_time, stop_time_defined, stop_time) }
            }
            const _: fmi2SetupExperimentTYPE = Some(fmi2SetupExperiment);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                unsafe { b::simple_call::<M>(c, Call::EnterInitializationMode) }
            }
            const _: fmi2EnterInitializationModeTYPE = Some(fmi2EnterInitializationMode);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                unsafe { b::simple_call::<M>(c, Call::ExitInitializationMode) }
            }
            const _: fmi2ExitInitializationModeTYPE = Some(fmi2ExitInitializationMode);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                unsafe { b::simple_call::<M>(c, Call::Terminate) }
            }
            const _: fmi2TerminateTYPE = Some(fmi2Terminate);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                unsafe { b::simple_call::<M>(c, Call::Reset) }
            }
            const _: fmi2ResetTYPE = Some(fmi2Reset);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { b::get_real::<M>(c, vr, n, value) }
            }
            const _: fmi2GetRealTYPE = Some(fmi2GetReal);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                value: *mut fmi2Integer,
            ) -> fmi2Status {
                unsafe { b::get_integer::<M>(c, vr, n, value) }
            }
            const _: fmi2GetIntegerTYPE = Some(fmi2GetInteger);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                value: *mut fmi2Boolean,
            ) -> fmi2Status {
                unsafe { b::get_boolean::<M>(c, vr, n, value) }
            }
            const _: fmi2GetBooleanTYPE = Some(fmi2GetBoolean);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                value: *mut fmi2String,
            ) -> fmi2Status {
                unsafe { b::get_string::<M>(c, vr, n, value) }
            }
            const _: fmi2GetStringTYPE = Some(fmi2GetString);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                value: *const fmi2Real,
            ) -> fmi2Status {
                unsafe { b::set_real::<M>(c, vr, n, value) }
            }
            const _: fmi2SetRealTYPE = Some(fmi2SetReal);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                value: *const fmi2Integer,
            ) -> fmi2Status {
                unsafe { b::set_integer::<M>(c, vr, n, value) }
            }
            const _: fmi2SetIntegerTYPE = Some(fmi2SetInteger);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                value: *const fmi2Boolean,
            ) -> fmi2Status {
                unsafe { b::set_boolean::<M>(c, vr, n, value) }
            }
            const _: fmi2SetBooleanTYPE = Some(fmi2SetBoolean);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                value: *const fmi2String,
            ) -> fmi2Status {
                unsafe { b::set_string::<M>(c, vr, n, value) }
            }
            const _: fmi2SetStringTYPE = Some(fmi2SetString);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
                unsafe { b::get_fmu_state::<M>(c, state) }
            }
            const _: fmi2GetFMUstateTYPE = Some(fmi2GetFMUstate);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
                unsafe { b::set_fmu_state::<M>(c, state) }
            }
            const _: fmi2SetFMUstateTYPE = Some(fmi2SetFMUstate);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
                unsafe { b::free_fmu_state::<M>(c, state) }
            }
            const _: fmi2FreeFMUstateTYPE = Some(fmi2FreeFMUstate);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                state: fmi2FMUstate,
                size: *mut usize,
            ) -> fmi2Status {
                unsafe { b::serialized_fmu_state_size::<M>(c, state, size) }
            }
            const _: fmi2SerializedFMUstateSizeTYPE = Some(fmi2SerializedFMUstateSize);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                state: fmi2FMUstate,
                bytes: *mut fmi2Byte,
                size: usize,
            ) -> fmi2Status {
                unsafe { b::serialize_fmu_state::<M>(c, state, bytes, size) }
            }
            const _: fmi2SerializeFMUstateTYPE = Some(fmi2SerializeFMUstate);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                bytes: *const fmi2Byte,
                size: usize,
                state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { b::deserialize_fmu_state::<M>(c, bytes, size, state) }
            }
            const _: fmi2DeSerializeFMUstateTYPE = Some(fmi2DeSerializeFMUstate);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                _unknowns: *const fmi2ValueReference,
                _n_unknowns: usize,
                _knowns: *const fmi2ValueReference,
                _n_knowns: usize,
                _dv_known: *const fmi2Real,
                _dv_unknown: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe {
                    b::unsupported::<M>(c, "fmi2GetDirectionalDerivative", "not provided (providesDirectionalDerivative=\"false\")")
                }
            }
            const _: fmi2GetDirectionalDerivativeTYPE = Some(fmi2GetDirectionalDerivative);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: usize,
                _order: *const fmi2Integer,
                _value: *const fmi2Real,
            ) -> fmi2Status {
                unsafe {
                    b::unsupported::<M>(c, "fmi2SetRealInputDerivatives", "inputs are held constant over a step (canInterpolateInputs=\"false\")")
                }
            }
            const _: fmi2SetRealInputDerivativesTYPE = Some(fmi2SetRealInputDerivatives);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: usize,
                _order: *const fmi2Integer,
                _value: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe {
                    b::unsupported::<M>(c, "fmi2GetRealOutputDerivatives", "not provided (maxOutputDerivativeOrder=\"0\")")
                }
            }
            const _: fmi2GetRealOutputDerivativesTYPE = Some(fmi2GetRealOutputDerivatives);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                t: fmi2Real,
                h: fmi2Real,
                no_set_prior: fmi2Boolean,
            ) -> fmi2Status {
                unsafe { b::do_step::<M>(c, t, h, no_set_prior) }
            }
            const _: fmi2DoStepTYPE = Some(fmi2DoStep);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                unsafe { b::unsupported::<M>(c, "fmi2CancelStep", "steps run synchronously and are never pending") }
            }
            const _: fmi2CancelStepTYPE = Some(fmi2CancelStep);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Status) -> fmi2Status {
                unsafe { b::get_status::<M, fmi2Status>(c, "fmi2GetStatus", s, value, b::no_status) }
            }
            const _: fmi2GetStatusTYPE = Some(fmi2GetStatus);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status {
                unsafe { b::get_status::<M, fmi2Real>(c, "fmi2GetRealStatus", s, value, b::real_status) }
            }
            const _: fmi2GetRealStatusTYPE = Some(fmi2GetRealStatus);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component,
                s: fmi2StatusKind,
                value: *mut fmi2Integer,
            ) -> fmi2Status {
                unsafe { b::get_status::<M, fmi2Integer>(c, "fmi2GetIntegerStatus", s, value, b::no_status) }
            }
            const _: fmi2GetIntegerStatusTYPE = Some(fmi2GetIntegerStatus);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component,
                s: fmi2StatusKind,
                value: *mut fmi2Boolean,
            ) -> fmi2Status {
                unsafe { b::get_status::<M, fmi2Boolean>(c, "fmi2GetBooleanStatus", s, value, b::boolean_status) }
            }
            const _: fmi2GetBooleanStatusTYPE = Some(fmi2GetBooleanStatus);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component,
                s: fmi2StatusKind,
                value: *mut fmi2String,
            ) -> fmi2Status {
                unsafe { b::get_status::<M, fmi2String>(c, "fmi2GetStringStatus", s, value, b::no_status) }
            }
            const _: fmi2GetStringStatusTYPE = Some(fmi2GetStringStatus);
        }
    };
}
