//! FMI 3.0 by its own state machine, called as a host calls the `fmi3*` functions (the
//! boundary functions the export table forwards to, on all five models), and the
//! FMI 2.0 Model Exchange time rule. Each table row of the standard's rules the FMUs
//! once broke is a test here:
//!
//! - a get in Instantiated reads start values (FMI 3.0, section 2.3.2);
//! - `fmi3SetTime` before the last event is refused; a time past the stop time is
//!   accepted in both versions, as integrators that overshoot and interpolate need;
//! - the Model Exchange counts are refused on a Co-Simulation instance;
//! - an instance name of white space only is refused;
//! - after an `fmi3Error` only a state restore, `fmi3Reset` or `fmi3FreeInstance` goes on;
//! - messages name FMI 3.0's functions, states and types.
//!
//! No packaged FMU is needed: the functions are the ones each FMU's library exports.

use std::ffi::{c_void, CStr, CString};
use std::sync::Mutex;

use fmi_sys::fmi3::*;
use stewart::fmi::{Model, TokenCache};
use stewart::fmi3::boundary as b;
use stewart::fmi3::boundary::{MeCall, StateOp};
use stewart::models::{Aflc, Pdfc, StewartPlatform, Tfl, Trajectory};

/// Messages the FMUs logged, with the instance environment they came for.
static MESSAGES: Mutex<Vec<(usize, fmi3Status, String)>> = Mutex::new(Vec::new());
/// Each test uses its own environment value, so parallel tests read only their messages.
static NEXT_ENV: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(1);

unsafe extern "C" fn log_message(env: fmi3InstanceEnvironment, status: fmi3Status, _category: fmi3String, message: fmi3String) {
    // SAFETY: the FMU passes a NUL-terminated message.
    let text = unsafe { CStr::from_ptr(message) }.to_string_lossy().into_owned();
    MESSAGES.lock().unwrap().push((env as usize, status, text));
}

/// One FMI 3.0 instance of model `M` (Co-Simulation or Model Exchange).
struct Fmu<M: Model> {
    c: fmi3Instance,
    env: usize,
    _m: std::marker::PhantomData<M>,
}

const OK: fmi3Status = fmi3Status_fmi3OK;
const ERROR: fmi3Status = fmi3Status_fmi3Error;

fn token<M: Model>() -> CString {
    CString::new(stewart::fmi3::definition_now::<M>().0.token).unwrap()
}

impl<M: Model> Fmu<M> {
    fn try_new(name: &str, me: bool, cache: &TokenCache) -> (fmi3Instance, usize) {
        let env = NEXT_ENV.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let name = CString::new(name).unwrap();
        let token = token::<M>();
        // SAFETY: valid strings and callback, as a host passes them.
        let c = unsafe {
            if me {
                b::instantiate_model_exchange::<M>(name.as_ptr(), token.as_ptr(), true, env as *mut c_void, Some(log_message), cache)
            } else {
                b::instantiate_co_simulation::<M>(
                    name.as_ptr(), token.as_ptr(), std::ptr::null(), false, true, false, false,
                    std::ptr::null(), 0, env as *mut c_void, Some(log_message), None, cache,
                )
            }
        };
        (c, env)
    }

    fn new(me: bool) -> Self {
        let (c, env) = Self::try_new("instance", me, &TokenCache::new());
        assert!(!c.is_null(), "{}: instantiation failed: {:?}", M::INFO.model_identifier, messages(env));
        Fmu { c, env, _m: std::marker::PhantomData }
    }

    fn messages(&self) -> Vec<String> {
        messages(self.env)
    }

    /// The last message, which must exist.
    fn last(&self) -> String {
        self.messages().pop().expect("a message was logged")
    }

    fn get(&self, vr: u32, n: usize) -> (fmi3Status, Vec<f64>) {
        let mut out = vec![f64::NAN; n];
        // SAFETY: one value reference, `n` writable values.
        let status = unsafe { b::get_float64::<M>(self.c, &vr, 1, out.as_mut_ptr(), n) };
        (status, out)
    }

    fn set(&self, vr: u32, values: &[f64]) -> fmi3Status {
        // SAFETY: one value reference, its values.
        unsafe { b::set_float64::<M>(self.c, &vr, 1, values.as_ptr(), values.len()) }
    }

    fn enter_init(&self, stop: Option<f64>) -> fmi3Status {
        // SAFETY: a live instance.
        unsafe { b::enter_initialization_mode::<M>(self.c, false, 0.0, 0.0, stop.is_some(), stop.unwrap_or(0.0)) }
    }

    fn exit_init(&self) -> fmi3Status {
        // SAFETY: a live instance.
        unsafe { b::simple_call::<M>(self.c, stewart::fmi::instance::Op::ExitInitializationMode) }
    }

    fn init(&self, stop: Option<f64>) {
        assert_eq!(self.enter_init(stop), OK);
        assert_eq!(self.exit_init(), OK);
    }

    fn step(&self, t: f64, h: f64) -> fmi3Status {
        let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
        // SAFETY: a live instance, four writable out-arguments.
        unsafe { b::do_step::<M>(self.c, t, h, true, &mut event, &mut terminate, &mut early, &mut last) }
    }

    fn reset(&self) -> fmi3Status {
        // SAFETY: a live instance.
        unsafe { b::simple_call::<M>(self.c, stewart::fmi::instance::Op::Reset) }
    }

    fn me(&self, call: MeCall) -> fmi3Status {
        // SAFETY: a live instance.
        unsafe { b::me_call::<M>(self.c, call) }
    }

    fn count(&self, states: bool) -> (fmi3Status, usize) {
        let mut n = usize::MAX;
        // SAFETY: a live instance, a writable count.
        (unsafe { b::get_count::<M>(self.c, states, &mut n) }, n)
    }

    fn get_state(&self) -> fmi3FMUState {
        let mut s: fmi3FMUState = std::ptr::null_mut();
        // SAFETY: a live instance, a writable handle.
        assert_eq!(unsafe { b::fmu_state::<M>(self.c, StateOp::Get(&mut s)) }, OK);
        s
    }

    fn state(&self, op: StateOp) -> fmi3Status {
        // SAFETY: the pointers in `op` are valid for the call.
        unsafe { b::fmu_state::<M>(self.c, op) }
    }
}

impl<M: Model> Drop for Fmu<M> {
    fn drop(&mut self) {
        // SAFETY: the instance is live and not used again.
        unsafe { b::free_instance::<M>(self.c) };
    }
}

fn messages(env: usize) -> Vec<String> {
    MESSAGES.lock().unwrap().iter().filter(|(e, _, _)| *e == env).map(|(_, _, m)| m.clone()).collect()
}

/// The value reference and start value of the first real parameter of `M`.
fn first_parameter<M: Model>() -> (u32, f64) {
    let (definition, layout) = stewart::fmi3::definition_now::<M>();
    let v = definition
        .variables
        .iter()
        .find(|v| {
            v.causality == stewart::fmi::variables::Causality::Parameter
                && matches!(v.start, Some(stewart::fmi::variables::Start::Real(_)))
                && layout.variable(v.value_reference).is_some_and(|v3| v3.dimension.is_none())
        })
        .expect("a scalar real parameter");
    let Some(stewart::fmi::variables::Start::Real(x)) = v.start else { unreachable!() };
    (v.value_reference, x)
}

/// Run `check` on every model, as FMI 3.0 Co-Simulation.
fn for_all_models(check: &dyn Fn(&str, &dyn Fn() -> Box<dyn Probe>)) {
    check("Trajectory", &|| Box::new(Fmu::<Trajectory>::new(false)));
    check("StewartPlatform", &|| Box::new(Fmu::<StewartPlatform>::new(false)));
    check("AFLC", &|| Box::new(Fmu::<Aflc>::new(false)));
    check("PDFC", &|| Box::new(Fmu::<Pdfc>::new(false)));
    check("TFL", &|| Box::new(Fmu::<Tfl>::new(false)));
}

/// What the model-independent checks ask of an instance.
trait Probe {
    fn parameter_in_instantiated(&self) -> (fmi3Status, f64, f64);
    fn counts(&self) -> [(fmi3Status, usize); 2];
    fn step_after_error(&self) -> (fmi3Status, fmi3Status, fmi3Status, fmi3Status);
    fn last_message(&self) -> String;
}

impl<M: Model> Probe for Fmu<M> {
    fn parameter_in_instantiated(&self) -> (fmi3Status, f64, f64) {
        let (vr, start) = first_parameter::<M>();
        let (status, value) = self.get(vr, 1);
        (status, value[0], start)
    }

    fn counts(&self) -> [(fmi3Status, usize); 2] {
        [self.count(true), self.count(false)]
    }

    /// An illegal call (a step before initialization), then: a step after
    /// initialization is refused; after fmi3Reset the instance runs again.
    fn step_after_error(&self) -> (fmi3Status, fmi3Status, fmi3Status, fmi3Status) {
        let illegal = self.step(0.0, 1e-3);
        let init = self.enter_init(None);
        let reset = self.reset();
        self.init(None);
        (illegal, init, reset, self.step(0.0, 1e-3))
    }

    fn last_message(&self) -> String {
        self.last()
    }
}

#[test]
fn every_model_reads_its_start_values_in_instantiated() {
    for_all_models(&|id, make| {
        let fmu = make();
        let (status, value, start) = fmu.parameter_in_instantiated();
        assert_eq!(status, OK, "{id}: fmi3GetFloat64 in Instantiated: {}", fmu.last_message());
        assert_eq!(value, start, "{id}");
    });
    // The plant's Model Exchange instance too.
    let me = Fmu::<StewartPlatform>::new(true);
    let (vr, start) = first_parameter::<StewartPlatform>();
    assert_eq!(me.get(vr, 1), (OK, vec![start]));
}

#[test]
fn the_model_exchange_counts_are_refused_on_every_co_simulation_instance() {
    for_all_models(&|id, make| {
        let fmu = make();
        for (status, n) in fmu.counts() {
            assert_eq!(status, ERROR, "{id}");
            assert_eq!(n, usize::MAX, "{id}: the count was written");
        }
        let m = fmu.last_message();
        assert!(m.starts_with("fmi3GetNumberOfEventIndicators: not a function of Co-Simulation"), "{id}: {m}");
    });
    let me = Fmu::<StewartPlatform>::new(true);
    let states = stewart::fmi::Definition::<StewartPlatform>::table();
    let n = StewartPlatform::continuous_states(&states.io).expect("the plant has states").states.len;
    assert!(n > 0);
    assert_eq!(me.count(true), (OK, n));
    assert_eq!(me.count(false), (OK, 0));
}

#[test]
fn an_instance_name_of_white_space_only_is_refused_with_a_message() {
    fn refused<M: Model>() {
        for me in [false, true] {
            if me && M::INFO.model_identifier != "StewartPlatform" {
                continue;
            }
            let (c, env) = Fmu::<M>::try_new("  \t ", me, &TokenCache::new());
            assert!(c.is_null(), "{}: an instance named white space", M::INFO.model_identifier);
            let m = messages(env);
            assert!(m.iter().any(|m| m.contains("instanceName") && m.contains("white space")), "{m:?}");
        }
    }
    refused::<Trajectory>();
    refused::<StewartPlatform>();
    refused::<Aflc>();
    refused::<Pdfc>();
    refused::<Tfl>();
}

#[test]
fn after_an_fmi3_error_only_a_reset_or_a_state_restore_goes_on() {
    for_all_models(&|id, make| {
        let fmu = make();
        let (illegal, init, reset, step) = fmu.step_after_error();
        assert_eq!(illegal, ERROR, "{id}: fmi3DoStep in Instantiated");
        assert_eq!(init, ERROR, "{id}: fmi3EnterInitializationMode after an fmi3Error");
        assert_eq!(reset, OK, "{id}: fmi3Reset after an fmi3Error");
        assert_eq!(step, OK, "{id}: a step after the reset");
    });
    // A state restore: the plant steps, saves, meets an error, restores and goes on.
    let fmu = Fmu::<StewartPlatform>::new(false);
    fmu.init(None);
    assert_eq!(fmu.step(0.0, 1e-3), OK);
    let saved = fmu.get_state();
    assert_eq!(fmu.step(5.0, 1e-3), ERROR, "a wrong communication point");
    assert_eq!(fmu.step(1e-3, 1e-3), ERROR, "fmi3DoStep after an fmi3Error");
    let m = fmu.last();
    assert!(m.starts_with("fmi3DoStep: illegal call after an fmi3Error"), "{m}");
    assert!(m.contains("fmi3SetFMUState") && m.contains("fmi3Reset") && m.contains("fmi3FreeInstance"), "{m}");
    let (vr, _) = first_parameter::<StewartPlatform>();
    assert_eq!(fmu.get(vr, 1).0, ERROR, "a get after an fmi3Error");
    assert_eq!(fmu.state(StateOp::Set(saved)), OK);
    assert_eq!(fmu.step(1e-3, 1e-3), OK, "a step after the restore");
    // A refused set is an fmi3Error too.
    let u = stewart::fmi3::definition_now::<StewartPlatform>().1.variables.iter().find(|v| v.name == "u").unwrap().value_reference;
    assert_eq!(fmu.set(u, &[1.0; 5]), ERROR);
    assert_eq!(fmu.step(2e-3, 1e-3), ERROR);
}

#[test]
fn fmi3_set_time_refuses_times_before_the_last_event_and_accepts_an_overshoot_of_the_stop_time() {
    let fmu = Fmu::<StewartPlatform>::new(true);
    assert_eq!(fmu.enter_init(Some(1.0)), OK);
    assert_eq!(fmu.exit_init(), OK);
    assert_eq!(fmu.me(MeCall::EnterContinuousTimeMode), OK);
    assert_eq!(fmu.me(MeCall::SetTime(0.5)), OK);
    assert_eq!(fmu.me(MeCall::SetTime(0.25)), OK, "back within the interval since the last event");
    // Integrators (CVode in fmusim and fmpy) evaluate past the stop time and interpolate back.
    assert_eq!(fmu.me(MeCall::SetTime(1.5)), OK, "past the stop time");
    assert_eq!(fmu.reset(), OK);

    assert_eq!(fmu.enter_init(None), OK);
    assert_eq!(fmu.exit_init(), OK);
    assert_eq!(fmu.me(MeCall::EnterContinuousTimeMode), OK);
    assert_eq!(fmu.me(MeCall::SetTime(-0.1)), ERROR, "before the start (initialization is an event)");
    assert!(fmu.last().contains("before the last event at 0"), "{}", fmu.last());
    assert_eq!(fmu.reset(), OK);

    fmu.init(None);
    assert_eq!(fmu.me(MeCall::EnterContinuousTimeMode), OK);
    assert_eq!(fmu.me(MeCall::SetTime(0.3)), OK);
    assert_eq!(fmu.me(MeCall::EnterEventMode), OK);
    assert_eq!(fmu.me(MeCall::EnterContinuousTimeMode), OK);
    assert_eq!(fmu.me(MeCall::SetTime(0.2)), ERROR, "before the event at 0.3");
    assert!(fmu.last().contains("before the last event at 0.3"), "{}", fmu.last());
}

#[test]
fn fmi2_set_time_accepts_an_overshoot_of_the_stop_time() {
    use fmi_sys::fmi2::*;
    use stewart::fmi2::boundary as b2;
    let functions = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let name = CString::new("me").unwrap();
    let guid = CString::new(stewart::fmi2::definition::<StewartPlatform>().token).unwrap();
    let cache = TokenCache::new();
    // SAFETY: valid strings and callbacks; the instance is freed at the end.
    unsafe {
        let c = b2::instantiate::<StewartPlatform>(
            name.as_ptr(), fmi2Type_fmi2ModelExchange, guid.as_ptr(), std::ptr::null(), &functions, 0, 0, &cache,
        );
        assert!(!c.is_null());
        assert_eq!(b2::setup_experiment::<StewartPlatform>(c, 0, 0.0, 0.0, 1, 1.0), fmi2Status_fmi2OK);
        assert_eq!(b2::simple_call::<StewartPlatform>(c, stewart::fmi::instance::Op::EnterInitializationMode), fmi2Status_fmi2OK);
        assert_eq!(b2::simple_call::<StewartPlatform>(c, stewart::fmi::instance::Op::ExitInitializationMode), fmi2Status_fmi2OK);
        assert_eq!(b2::set_time::<StewartPlatform>(c, 0.5), fmi2Status_fmi2OK);
        // Integrators (CVode in fmusim and fmpy) evaluate past the stop time and interpolate back.
        assert_eq!(b2::set_time::<StewartPlatform>(c, 1.5), fmi2Status_fmi2OK, "past the stop time");
        assert_eq!(b2::set_time::<StewartPlatform>(c, 0.75), fmi2Status_fmi2OK);
        b2::free_instance::<StewartPlatform>(c);
    }
}

#[test]
fn messages_name_fmi3_functions_states_and_types() {
    let fmu = Fmu::<StewartPlatform>::new(false);
    fmu.init(None);
    // A Float64 variable read through Int32, in Step Mode.
    let (vr, _) = first_parameter::<StewartPlatform>();
    let mut out = [0i32];
    // SAFETY: one value reference, one writable value.
    assert_eq!(unsafe { b::get_int32::<StewartPlatform>(fmu.c, &vr, 1, out.as_mut_ptr(), 1) }, ERROR);
    let m = fmu.last();
    assert!(m.starts_with("fmi3GetInt32: ") && m.contains("is a Float64, not an Int32"), "{m}");
    assert_eq!(fmu.reset(), OK);
    fmu.init(None);
    assert_eq!(fmu.enter_init(None), ERROR);
    let m = fmu.last();
    assert_eq!(m, "fmi3EnterInitializationMode: illegal call in state Step Mode", "{m}");
    assert_eq!(fmu.reset(), OK);
    // The size query names itself; a bad serialized state names the deserializer.
    let state = fmu.get_state();
    assert_eq!(fmu.state(StateOp::Size(state, std::ptr::null_mut())), ERROR);
    assert_eq!(fmu.last(), "fmi3SerializedFMUStateSize: size is a null pointer");
    assert_eq!(fmu.reset(), OK);
    let mut restored: fmi3FMUState = std::ptr::null_mut();
    let junk = [0u8; 16];
    assert_eq!(fmu.state(StateOp::Deserialize(junk.as_ptr(), junk.len(), &mut restored)), ERROR);
    assert!(fmu.last().starts_with("fmi3DeserializeFMUState: "), "{}", fmu.last());
    assert!(fmu.messages().iter().all(|m| !m.contains("fmi2") && !m.contains("XXX")), "{:?}", fmu.messages());
    // fmi3EnterStepMode on Model Exchange is not "already in Step Mode".
    let me = Fmu::<StewartPlatform>::new(true);
    // SAFETY: a live instance.
    assert_eq!(unsafe { b::enter_step_mode::<StewartPlatform>(me.c) }, ERROR);
    assert!(me.last().contains("not a function of Model Exchange"), "{}", me.last());
}

#[test]
fn an_fmu_state_of_another_format_version_is_refused_naming_the_version() {
    let fmu = Fmu::<StewartPlatform>::new(false);
    fmu.init(None);
    let state = fmu.get_state();
    let mut size = 0;
    assert_eq!(fmu.state(StateOp::Size(state, &mut size)), OK);
    let mut bytes = vec![0u8; size];
    assert_eq!(fmu.state(StateOp::Serialize(state, bytes.as_mut_ptr(), size)), OK);
    // A state of a format this build does not know (the header's bytes 8..10).
    bytes[8] = 3;
    let mut restored: fmi3FMUState = std::ptr::null_mut();
    assert_eq!(fmu.state(StateOp::Deserialize(bytes.as_ptr(), size, &mut restored)), ERROR);
    assert!(fmu.last().contains("format version 3"), "{}", fmu.last());
}

#[test]
fn the_shipped_fmi3_descriptions_name_fmi3_functions_only() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription/fmi3");
    for entry in std::fs::read_dir(root).unwrap() {
        let path = entry.unwrap().path();
        let xml = std::fs::read_to_string(&path).unwrap();
        assert!(!xml.contains("fmi2"), "{} names an FMI 2.0 function", path.display());
    }
    let plant = stewart::models::describe_fmi3::<StewartPlatform>();
    assert!(plant.model_description_xml.contains("Work budget of fmi3DoStep"));
    assert!(plant.documentation_html.contains("fmi3Reset") && !plant.documentation_html.contains("fmi2"));
}

#[test]
fn the_documentation_of_both_versions_states_the_after_error_and_stop_time_rules() {
    let three = stewart::models::describe_fmi3::<StewartPlatform>().documentation_html;
    assert!(three.contains("FMI 3.0 calling rules") && three.contains("the simulation cannot be"), "{three}");
    assert!(three.contains("<code>fmi3SetFMUState</code> (restoring a state taken before), <code>fmi3Reset</code>"));
    assert!(three.contains("accepts a time past the stop time") && three.contains("<code>fmi3DoStep</code>, is refused"));
    let two = stewart::models::describe::<StewartPlatform>().documentation_html;
    assert!(two.contains("FMI 2.0 calling rules") && two.contains("the simulation cannot be continued"), "{two}");
    assert!(two.contains("<code>fmi2SetFMUstate</code> (restoring a") && two.contains("<code>fmi2Reset</code>"));
    assert!(two.contains("accepts a time past the stop time") && two.contains("<code>fmi2DoStep</code>, is refused"));
    // A Co-Simulation-only FMU states the rules, and no Model Exchange paragraph.
    for doc in [stewart::models::describe::<Aflc>().documentation_html, stewart::models::describe_fmi3::<Aflc>().documentation_html] {
        assert!(doc.contains("calling rules") && doc.contains("cannot be") && !doc.contains("SetTime"), "{doc}");
    }
}
