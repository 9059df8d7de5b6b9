//! The C boundary itself, called as a host would call it: panics never escape,
//! null pointers are refused, FMU states are checked. Uses a small probe model
//! whose step panics on request, which no shipped FMU can be made to do.
//!
//! `unsafe` here only calls the boundary's `extern "C"`-style functions with the
//! pointers a host would pass.

#[path = "common/log_recorder.rs"]
mod log_recorder;

use std::ffi::CString;
use std::sync::LazyLock;

use fmi_sys::fmi2::*;
use serde::{Deserialize, Serialize};
use stewart::fmi2::boundary as b;
use stewart::fmi::instance::Op as Call;
use stewart::fmi::{Declarations, DefaultExperiment, Logger, Model, ModelError, ModelInfo, RealVar, Spec, Values};
use stewart::fmi::{Definition, TokenCache};

/// `y = x` after each step; a step with `x = 13` panics, one with `x = 7` is discarded.
#[derive(Clone, Serialize, Deserialize)]
struct Probe;

struct ProbeIo {
    x: RealVar,
    y: RealVar,
}

impl Model for Probe {
    type Io = ProbeIo;
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "Probe",
        description: "test probe",
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 1.0, step_size: 1e-3 },
        equations_html: "",
    };

    fn declare(d: &mut Declarations) -> ProbeIo {
        ProbeIo { x: d.real("x", Spec::input(0.0)), y: d.real("y", Spec::output()) }
    }

    fn initialize(_: &ProbeIo, _: &mut Values, _: f64, _: &Logger) -> Result<Self, ModelError> {
        Ok(Probe)
    }

    fn do_step(&mut self, io: &ProbeIo, v: &mut Values, _: f64, _: f64, _: &Logger) -> Result<(), ModelError> {
        let x = v.get(io.x);
        if x == 13.0 {
            panic!("probe asked to panic");
        }
        if x == 7.0 {
            return Err(ModelError::discard("probe refuses x = 7"));
        }
        if x == 5.0 {
            return Err(ModelError::error("probe fails at x = 5"));
        }
        v.set(io.y, x);
        Ok(())
    }
}

static DEFINITION: LazyLock<Definition<Probe>> = LazyLock::new(stewart::fmi2::definition);
/// The GUID cache a cdylib keeps in a static (`export_fmu!`).
static GUID: TokenCache = TokenCache::new();

fn instantiate(name: &str) -> fmi2Component {
    let functions = log_recorder::callbacks();
    let name = CString::new(name).unwrap();
    let guid = CString::new(DEFINITION.token.as_str()).unwrap();
    // SAFETY: valid strings and callbacks, as a host passes them.
    unsafe {
        b::instantiate::<Probe>(
            name.as_ptr(),
            fmi2Type_fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &functions,
            0,
            1,
            &GUID,
        )
    }
}

fn ready(name: &str) -> fmi2Component {
    let c = instantiate(name);
    assert!(!c.is_null());
    // SAFETY: `c` is a live probe component.
    unsafe {
        assert_eq!(b::simple_call::<Probe>(c, Call::EnterInitializationMode), fmi2Status_fmi2OK);
        assert_eq!(b::simple_call::<Probe>(c, Call::ExitInitializationMode), fmi2Status_fmi2OK);
    }
    c
}

fn set_x(c: fmi2Component, x: f64) -> fmi2Status {
    let vr = [DEFINITION.io.x.value_reference];
    // SAFETY: one value reference and one value.
    unsafe { b::set_real::<Probe>(c, vr.as_ptr(), 1, [x].as_ptr()) }
}

#[test]
fn a_panic_becomes_fmi2_fatal_with_a_message_and_the_process_lives_on() {
    let c = ready("panicking");
    assert_eq!(set_x(c, 13.0), fmi2Status_fmi2OK);
    // SAFETY: `c` is live.
    let status = unsafe { b::do_step::<Probe>(c, 0.0, 1e-3, 0) };
    assert_eq!(status, fmi2Status_fmi2Fatal);
    assert!(log_recorder::logged("internal error") && log_recorder::logged("probe asked to panic"));
    // Fatal: nothing but freeing is allowed any more.
    assert_eq!(set_x(c, 1.0), fmi2Status_fmi2Error);
    // SAFETY: `c` is live until freed here.
    unsafe { b::free_instance::<Probe>(c) };
    // Another instance in the same process works.
    let other = ready("after the panic");
    assert_eq!(set_x(other, 1.0), fmi2Status_fmi2OK);
    // SAFETY: `other` is live.
    unsafe {
        assert_eq!(b::do_step::<Probe>(other, 0.0, 1e-3, 0), fmi2Status_fmi2OK);
        b::free_instance::<Probe>(other);
    }
}

#[test]
fn a_discarded_step_keeps_the_last_good_outputs_and_reports_terminated() {
    let c = ready("discarding");
    let y = [DEFINITION.io.y.value_reference];
    let mut out = [0.0];
    // SAFETY: `c` is live; arrays of one element.
    unsafe {
        set_x(c, 2.0);
        assert_eq!(b::do_step::<Probe>(c, 0.0, 1e-3, 0), fmi2Status_fmi2OK);
        set_x(c, 7.0);
        assert_eq!(b::do_step::<Probe>(c, 1e-3, 1e-3, 0), fmi2Status_fmi2Discard);
        assert!(log_recorder::logged("probe refuses x = 7"));
        assert_eq!(b::get_real::<Probe>(c, y.as_ptr(), 1, out.as_mut_ptr()), fmi2Status_fmi2OK);
        assert_eq!(out[0], 2.0, "a discarded step changed the outputs");
        let mut time = 0.0;
        let status = b::get_status::<Probe, f64>(c, "fmi2GetRealStatus", fmi2StatusKind_fmi2LastSuccessfulTime, &mut time, b::real_status);
        assert_eq!((status, time), (fmi2Status_fmi2OK, 1e-3));
        let mut terminated = 0;
        let status = b::get_status::<Probe, fmi2Boolean>(c, "fmi2GetBooleanStatus", fmi2StatusKind_fmi2Terminated, &mut terminated, b::boolean_status);
        assert_eq!((status, terminated), (fmi2Status_fmi2OK, 1));
        b::free_instance::<Probe>(c);
    }
}

/// FMI 2.0's after-error rule, as the FMU documentation states it: after a step that
/// failed with fmi2Error only getters, the FMU-state functions, fmi2SetDebugLogging,
/// fmi2Reset and fmi2FreeInstance are accepted; a state restored goes on.
#[test]
fn after_a_step_failed_with_an_error_only_getters_a_restore_or_a_reset_go_on() {
    let c = ready("failing");
    let y = [DEFINITION.io.y.value_reference];
    let mut out = [0.0];
    // SAFETY: `c` is live; arrays of one element; the state handle is written by the FMU.
    unsafe {
        set_x(c, 2.0);
        assert_eq!(b::do_step::<Probe>(c, 0.0, 1e-3, 0), fmi2Status_fmi2OK);
        let mut saved: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(b::get_fmu_state::<Probe>(c, &mut saved), fmi2Status_fmi2OK);
        set_x(c, 5.0);
        assert_eq!(b::do_step::<Probe>(c, 1e-3, 1e-3, 0), fmi2Status_fmi2Error);
        assert!(log_recorder::logged("probe fails at x = 5"));
        assert_eq!(b::get_real::<Probe>(c, y.as_ptr(), 1, out.as_mut_ptr()), fmi2Status_fmi2OK, "values can be inquired");
        assert_eq!(out[0], 2.0, "the failed step changed the outputs");
        assert_eq!(b::do_step::<Probe>(c, 1e-3, 1e-3, 0), fmi2Status_fmi2Error);
        assert!(log_recorder::logged("fmi2DoStep: illegal call in state Error"));
        assert_eq!(set_x(c, 1.0), fmi2Status_fmi2Error);
        assert_eq!(b::simple_call::<Probe>(c, stewart::fmi::instance::Op::Terminate), fmi2Status_fmi2Error);
        assert_eq!(b::set_fmu_state::<Probe>(c, saved), fmi2Status_fmi2OK);
        set_x(c, 3.0);
        assert_eq!(b::do_step::<Probe>(c, 1e-3, 1e-3, 0), fmi2Status_fmi2OK, "a step after the restore");
        assert_eq!(b::free_fmu_state::<Probe>(c, &mut saved), fmi2Status_fmi2OK);
        b::free_instance::<Probe>(c);
    }
}

#[test]
fn null_pointers_and_foreign_handles_are_refused() {
    let c = ready("nulls");
    // SAFETY: deliberately null pointers where the standard wants arrays.
    unsafe {
        assert_eq!(b::get_real::<Probe>(c, std::ptr::null(), 1, std::ptr::null_mut()), fmi2Status_fmi2Error);
        assert!(log_recorder::logged("null pointer"));
        assert_eq!(b::do_step::<Probe>(std::ptr::null_mut(), 0.0, 1e-3, 0), fmi2Status_fmi2Error);
        assert_eq!(b::set_fmu_state::<Probe>(c, std::ptr::null_mut()), fmi2Status_fmi2Error);
        // A "state" that is some other object is not among the instance's states:
        // refused without being read.
        let mut not_a_state: [*const (); 4] = [std::ptr::null(); 4];
        assert_eq!(b::set_fmu_state::<Probe>(c, not_a_state.as_mut_ptr() as fmi2FMUstate), fmi2Status_fmi2Error);
        assert!(log_recorder::logged("not made by this instance"));
        // Nor is a state of another instance of the same model, or one already freed.
        let other = ready("nulls, other");
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(b::get_fmu_state::<Probe>(other, &mut state), fmi2Status_fmi2OK);
        assert_eq!(b::set_fmu_state::<Probe>(c, state), fmi2Status_fmi2Error);
        let stale = state;
        assert_eq!(b::free_fmu_state::<Probe>(other, &mut state), fmi2Status_fmi2OK);
        assert!(state.is_null());
        assert_eq!(b::set_fmu_state::<Probe>(other, stale), fmi2Status_fmi2Error);
        b::free_instance::<Probe>(other);
        b::free_instance::<Probe>(c);
    }
}

#[test]
fn instantiate_refuses_a_wrong_guid_model_exchange_or_no_name() {
    let functions = log_recorder::callbacks();
    let name = CString::new("x").unwrap();
    let good = CString::new(DEFINITION.token.as_str()).unwrap();
    let bad = CString::new("{not-the-guid}").unwrap();
    let empty = CString::new("").unwrap();
    let make = |name: &CString, kind, guid: &CString| {
        // SAFETY: valid strings and callbacks.
        unsafe { b::instantiate::<Probe>(name.as_ptr(), kind, guid.as_ptr(), std::ptr::null(), &functions, 0, 0, &GUID) }
    };
    assert!(make(&name, fmi2Type_fmi2CoSimulation, &bad).is_null());
    assert!(log_recorder::logged("does not match"));
    assert!(make(&name, fmi2Type_fmi2ModelExchange, &good).is_null());
    assert!(log_recorder::logged("Model Exchange is not provided"));
    assert!(make(&empty, fmi2Type_fmi2CoSimulation, &good).is_null());
    // FMI 2.0 asks for a character that is not white space, as FMI 3.0 does.
    let blank = CString::new(" \t ").unwrap();
    assert!(make(&blank, fmi2Type_fmi2CoSimulation, &good).is_null());
    assert!(log_recorder::logged("instanceName \" \\t \" is missing or white space only"));
    let c = make(&name, fmi2Type_fmi2CoSimulation, &good);
    assert!(!c.is_null());
    // SAFETY: live.
    unsafe { b::free_instance::<Probe>(c) };
}

#[test]
fn log_messages_with_percent_signs_arrive_verbatim() {
    let c = ready("percent %s %d %n");
    // An unknown category whose name has format specifiers: the message must reach
    // the host unformatted (the layer passes it through "%s").
    let category = CString::new("log%s%n%d").unwrap();
    let categories = [category.as_ptr()];
    // SAFETY: one valid category string.
    let status = unsafe { b::set_debug_logging::<Probe>(c, 1, 1, categories.as_ptr()) };
    assert_eq!(status, fmi2Status_fmi2Error);
    assert!(log_recorder::logged("unknown log category \"log%s%n%d\""));
    // SAFETY: live.
    unsafe { b::free_instance::<Probe>(c) };
}
