//! The C-boundary plumbing every FMI version needs, without any version's C types:
//! the component behind the host's handle, the panic guard, the pointer and string
//! helpers, and the registry of FMU states an instance handed out.
//!
//! A version's boundary (`crate::fmi2::boundary`, `crate::fmi3::boundary`) turns its
//! C arguments into what these take and their [`Status`] into its status type. `unsafe`
//! is kept to the raw-pointer work: each block turns one pointer (the handle, an
//! array, a string, an FMU state) into a reference, under the `// SAFETY:` comment
//! that says which part of the caller's contract makes it sound.
#![allow(unsafe_code)]

use std::ffi::{c_char, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::instance::{Instance, Op, Snapshot};
use super::{Model, Status};

/// What the host's handle (`fmi2Component`, `fmi3Instance`) points to: the instance,
/// what its version adds (`V`: FMI 3.0's array layout; nothing for FMI 2.0), the
/// strings last returned and the FMU states handed out.
pub struct Component<M: Model, V = ()> {
    pub instance: Instance<M>,
    pub view: V,
    /// Keeps the strings a string getter returned alive until the next call.
    strings: Vec<CString>,
    /// Every FMU state this instance handed out and the master has not freed. A state
    /// pointer is only ever dereferenced after it is found here, so a foreign, stale or
    /// already freed one is refused without being read; freeing the instance frees what
    /// is left (both versions: freeing the instance frees everything the FMU allocated).
    states: Vec<*mut StateBox<M>>,
}

impl<M: Model, V> Component<M, V> {
    pub fn new(instance: Instance<M>, view: V) -> Self {
        Component { instance, view, strings: Vec::new(), states: Vec::new() }
    }

    /// Keep `texts` alive as C strings until the next call, and return pointers to them.
    pub fn keep_strings(&mut self, texts: &[&str]) -> Vec<*const c_char> {
        self.strings = texts.iter().map(|t| c_text(t)).collect();
        self.strings.iter().map(|s| s.as_ptr()).collect()
    }

    /// Into a raw handle for the host.
    pub fn into_handle(self) -> *mut c_void {
        Box::into_raw(Box::new(self)) as *mut c_void
    }
}

impl<M: Model, V> Drop for Component<M, V> {
    fn drop(&mut self) {
        for state in self.states.drain(..) {
            // SAFETY: every pointer in `states` came from `Box::into_raw` in
            // `store_state` and was removed from the list when freed.
            drop(unsafe { Box::from_raw(state) });
        }
    }
}

/// What an FMU-state handle points to.
struct StateBox<M: Model> {
    snapshot: Snapshot<M>,
    /// The serialized bytes, cached between the size query and the serialization.
    serialized: Option<Vec<u8>>,
}

/// A C string of `text`, NULs replaced. Text without a NUL (every message the models
/// write) is copied once, not through `replace`'s copy and a reallocation: a warning is
/// logged inside the `doStep` that returns it, where the real-time mode's latency counts.
pub fn c_text(text: &str) -> CString {
    match CString::new(text) {
        Ok(c) => c,
        Err(_) => CString::new(text.replace('\0', " ")).expect("NULs were replaced"),
    }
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
/// `c` is null or a handle made by [`Component::into_handle`] for these `M` and `V`
/// and not yet freed, and no other reference to it is live: the host calls one
/// instance from one thread at a time (FMI 2.0 section 2.1.5, FMI 3.0 section 2.2.1).
pub unsafe fn component<'a, M: Model, V>(c: *mut c_void) -> Option<&'a mut Component<M, V>> {
    // SAFETY: the function's contract; `into_handle` made `c` from a `Box<Component<M, V>>`.
    unsafe { (c as *mut Component<M, V>).as_mut() }
}

/// Free the component behind `c` (nothing for a null handle).
///
/// # Safety
/// As [`component`]; `c` is invalid afterwards.
pub unsafe fn free<M: Model, V>(c: *mut c_void) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the contract: `c` came from `Box::into_raw` in `into_handle` and is
        // not used again.
        drop(unsafe { Box::from_raw(c as *mut Component<M, V>) });
    }));
}

/// Run `body` on the component (`Error` for a null handle), with no panic escaping: a
/// panic marks the instance fatal, is logged, and returns `Fatal`. The status it returns
/// settles the instance's phase under its version's rules ([`Instance::settle`]).
pub fn guarded<M: Model, V>(
    component: Option<&mut Component<M, V>>,
    function: &str,
    body: impl FnOnce(&mut Component<M, V>) -> Status,
) -> Status {
    let Some(component) = component else {
        return Status::Error;
    };
    match catch_unwind(AssertUnwindSafe(|| body(&mut *component))) {
        Ok(status) => {
            component.instance.settle(status);
            status
        }
        Err(payload) => {
            let message = format!("{function}: internal error, the instance cannot go on: {}", panic_message(&*payload));
            let _ = catch_unwind(AssertUnwindSafe(|| {
                component.instance.mark_fatal();
                component.instance.logger.fatal(&message);
            }));
            Status::Fatal
        }
    }
}

/// Run `body` on the component behind `c`, with no panic escaping.
///
/// # Safety
/// As [`component`].
pub unsafe fn with_component<M: Model, V>(
    c: *mut c_void,
    function: &str,
    body: impl FnOnce(&mut Component<M, V>) -> Status,
) -> Status {
    // SAFETY: the function's contract is `component`'s.
    guarded(unsafe { component::<M, V>(c) }, function, body)
}

/// A slice from a C array, or `None` if the pointer is null while `n > 0`.
///
/// # Safety
/// A non-null `ptr` points to `n` valid elements.
pub unsafe fn slice<'a, T>(ptr: *const T, n: usize) -> Option<&'a [T]> {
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
pub unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize) -> Option<&'a mut [T]> {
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
pub unsafe fn text(s: *const c_char) -> Option<String> {
    if s.is_null() {
        None
    } else {
        // SAFETY: the caller's contract.
        Some(unsafe { CStr::from_ptr(s) }.to_string_lossy().into_owned())
    }
}

pub fn null_argument<M: Model>(instance: &Instance<M>, op: Op, what: &str) -> Status {
    instance.reject(op, format!("{what} is a null pointer"))
}

/// `SetDebugLogging` of either version: all categories (`categories` empty) or the
/// named ones on or off; `None` for a null array of names.
pub fn set_debug_logging<M: Model>(instance: &mut Instance<M>, on: bool, categories: Option<Vec<String>>) -> Status {
    use super::logging::Category;
    let op = Op::SetDebugLogging;
    if let Err(status) = instance.check_phase(op) {
        return status;
    }
    let Some(names) = categories else {
        return null_argument(instance, op, "categories");
    };
    if names.is_empty() {
        instance.logger.enable_all(on);
        return Status::Ok;
    }
    let mut chosen = Vec::with_capacity(names.len());
    for name in &names {
        match Category::from_name(name) {
            Some(category) => chosen.push(category),
            None => {
                let known: Vec<_> = Category::ALL.iter().map(|c| c.name()).collect();
                return instance.reject(op, format!("unknown log category {name:?}; known: {}", known.join(", ")));
            }
        }
    }
    for category in chosen {
        instance.logger.set(category, on);
    }
    Status::Ok
}

/// The category names of a `SetDebugLogging` call, `None` if `categories` is null
/// while `n > 0`.
///
/// # Safety
/// A non-null `categories` points to `n` strings, each null or NUL-terminated.
pub unsafe fn category_names(categories: *const *const c_char, n: usize) -> Option<Vec<String>> {
    // SAFETY: the caller's contract.
    let names = unsafe { slice(categories, n) }?;
    // SAFETY: each name is null or NUL-terminated (the contract).
    Some(names.iter().map(|&name| unsafe { text(name) }.unwrap_or_default()).collect())
}

/// Is `name` an instance name both standards accept (FMI 3.0: at least one character
/// that is not white space)?
pub fn valid_instance_name(name: &str) -> bool {
    !name.trim().is_empty()
}

// The FMU-state registry. Both versions' state handles are `void*`, their byte types
// one byte wide; each version's boundary forwards its pointers here unchanged.

/// The host's FMU-state handle.
pub type StateHandle = *mut c_void;

/// Put `snapshot` into `*state`: a new box if it is null, else overwrite the one
/// there (both versions: the FMU reuses a state it allocated before).
fn store_state<M: Model, V>(comp: &mut Component<M, V>, state: &mut StateHandle, snapshot: Snapshot<M>, op: Op) -> Status {
    if state.is_null() {
        let fresh = Box::into_raw(Box::new(StateBox { snapshot, serialized: None }));
        comp.states.push(fresh);
        *state = fresh as StateHandle;
        return Status::Ok;
    }
    match state_box::<M, V>(comp, *state, op) {
        Ok(existing) => {
            existing.snapshot = snapshot;
            existing.serialized = None;
            Status::Ok
        }
        Err(status) => status,
    }
}

/// The state behind `state`, if this instance made it and it is not freed.
fn state_box<'a, M: Model, V>(comp: &Component<M, V>, state: StateHandle, op: Op) -> Result<&'a mut StateBox<M>, Status> {
    if state.is_null() {
        return Err(null_argument(&comp.instance, op, "the FMU state"));
    }
    let state = state as *mut StateBox<M>;
    if !comp.states.contains(&state) {
        return Err(comp.instance.reject(
            op,
            "the FMU state was not made by this instance (it belongs to another model or instance, or was freed)",
        ));
    }
    // SAFETY: found among the live states this instance allocated (`Box::into_raw`
    // in `store_state`, not yet freed), so it points to a valid `StateBox<M>`.
    Ok(unsafe { &mut *state })
}

/// Get the FMU state into `*state`.
///
/// # Safety
/// `state` is null or points to a writable handle (null, or one this instance made).
pub unsafe fn get_fmu_state<M: Model, V>(comp: &mut Component<M, V>, state: *mut StateHandle) -> Status {
    // SAFETY: `state` is null or writable (the contract).
    let Some(state) = (unsafe { state.as_mut() }) else {
        return null_argument(&comp.instance, Op::GetFmuState, "the FMU state");
    };
    let snapshot = match comp.instance.snapshot() {
        Ok(s) => s,
        Err(status) => return status,
    };
    store_state(comp, state, snapshot, Op::GetFmuState)
}

pub fn set_fmu_state<M: Model, V>(comp: &mut Component<M, V>, state: StateHandle) -> Status {
    match state_box::<M, V>(comp, state, Op::SetFmuState) {
        Ok(b) => {
            let snapshot = b.snapshot.clone();
            comp.instance.restore(&snapshot)
        }
        Err(status) => status,
    }
}

/// # Safety
/// `state` is null or points to a writable handle.
pub unsafe fn free_fmu_state<M: Model, V>(comp: &mut Component<M, V>, state: *mut StateHandle) -> Status {
    if let Err(status) = comp.instance.check_phase(Op::FreeFmuState) {
        return status;
    }
    // SAFETY: `state` is null or writable (the contract).
    let Some(state) = (unsafe { state.as_mut() }) else {
        return Status::Ok; // freeing nothing is a no-op, like free(NULL)
    };
    if state.is_null() {
        return Status::Ok;
    }
    match state_box::<M, V>(comp, *state, Op::FreeFmuState) {
        Ok(b) => {
            let b = b as *mut StateBox<M>;
            comp.states.retain(|&s| s != b);
            // SAFETY: `b` came from `Box::into_raw` in `store_state` and was live
            // (checked by `state_box`); it has just left the list, so it is freed
            // exactly once.
            drop(unsafe { Box::from_raw(b) });
            *state = std::ptr::null_mut();
            Status::Ok
        }
        Err(status) => status,
    }
}

/// # Safety
/// `size` is null or writable.
pub unsafe fn serialized_fmu_state_size<M: Model, V>(comp: &mut Component<M, V>, state: StateHandle, size: *mut usize) -> Status {
    let op = Op::SerializedFmuStateSize;
    // SAFETY: `size` is null or writable (the contract).
    let Some(size) = (unsafe { size.as_mut() }) else {
        return null_argument(&comp.instance, op, "size");
    };
    if let Err(status) = comp.instance.check_phase(op) {
        return status;
    }
    let b = match state_box::<M, V>(comp, state, op) {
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
}

/// # Safety
/// `out` is null or points to `size` writable bytes.
pub unsafe fn serialize_fmu_state<M: Model, V>(comp: &mut Component<M, V>, state: StateHandle, out: *mut u8, size: usize) -> Status {
    let op = Op::SerializeFmuState;
    let b = match state_box::<M, V>(comp, state, op) {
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
    // SAFETY: `out` points to `size` writable bytes (the contract).
    let result = match unsafe { slice_mut(out, size) } {
        None => null_argument(&comp.instance, op, "serializedState"),
        Some(_) if size < bytes.len() => comp.instance.reject(
            op,
            format!("buffer of {size} bytes is smaller than the state's {} bytes", bytes.len()),
        ),
        Some(out) => {
            out[..bytes.len()].copy_from_slice(&bytes);
            Status::Ok
        }
    };
    b.serialized = Some(bytes);
    result
}

/// # Safety
/// `bytes` is null or points to `size` bytes; `state` is null or points to a writable
/// handle.
pub unsafe fn deserialize_fmu_state<M: Model, V>(
    comp: &mut Component<M, V>,
    bytes: *const u8,
    size: usize,
    state: *mut StateHandle,
) -> Status {
    let op = Op::DeserializeFmuState;
    // SAFETY: `bytes` points to `size` bytes and `state` is null or writable (the contract).
    let (Some(bytes), Some(state)) = (unsafe { (slice(bytes, size), state.as_mut()) }) else {
        return null_argument(&comp.instance, op, "serializedState or the FMU state");
    };
    match comp.instance.deserialize_snapshot(bytes) {
        Ok(snapshot) => store_state(comp, state, snapshot, op),
        Err(status) => status,
    }
}

/// One exported function of a version's table: the `#[no_mangle]` symbol, and a
/// constant that fails to compile unless the symbol has exactly the type of the
/// standard's header (`fmi-sys`'s `<name>TYPE`).
///
/// `safe` rows take no pointers; `unsafe` rows are `unsafe extern "C"` and forward
/// the host's contract to the boundary function named in the row, whose `# Safety`
/// section states it.
#[doc(hidden)]
#[macro_export]
macro_rules! __export_rows {
    ($(
        $safety:ident fn $name:ident($($arg:ident: $ty:ty),* $(,)?) -> $ret:ty, checked by $check:ident => $body:expr;
    )*) => {
        $( $crate::__export_rows!(@one $safety $name ($($arg: $ty),*) $ret, $check, $body); )*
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
            // SAFETY: the host calls this symbol under the FMI contract of its name,
            // which is the `# Safety` contract of the function it forwards to.
            unsafe { $body }
        }
        const _: $check = Some($name);
    };
}

#[cfg(test)]
mod tests {
    use super::c_text;

    #[test]
    fn a_c_text_keeps_the_text_and_replaces_nuls_by_spaces() {
        assert_eq!(c_text("leg 1 reached its extended end stop").to_str(), Ok("leg 1 reached its extended end stop"));
        assert_eq!(c_text("a\0b\0").to_bytes_with_nul(), b"a b \0");
        assert_eq!(c_text("").to_bytes_with_nul(), b"\0");
    }
}
