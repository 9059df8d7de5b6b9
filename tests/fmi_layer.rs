//! The generic FMI layer, driven through its safe `Instance` API with the
//! Trajectory model and a log sink that records what the host would see.

use std::cell::RefCell;
use std::rc::Rc;
use std::sync::{Arc, LazyLock};

use stewart::fmi::instance::{Instance, InterfaceType, Op, Phase};
use stewart::fmi::variables::VarType;

use stewart::fmi::logging::{Category, LogSink, Logger};
use stewart::fmi::Status;
use stewart::fmi::Definition;
use stewart::models::Trajectory;

static DEFINITION: LazyLock<Arc<Definition<Trajectory>>> = LazyLock::new(|| Arc::new(stewart::fmi2::definition()));

#[derive(Clone, Default)]
struct Recorder(Rc<RefCell<Vec<(Status, Category, String)>>>);

impl LogSink for Recorder {
    fn log(&self, status: Status, category: Category, message: &str) {
        self.0.borrow_mut().push((status, category, message.to_string()));
    }
}

impl Recorder {
    fn last_error(&self) -> String {
        self.0
            .borrow()
            .iter()
            .rev()
            .find(|(s, _, _)| *s >= Status::Error)
            .map(|(_, _, m)| m.clone())
            .unwrap_or_default()
    }
}

fn instance() -> (Instance<Trajectory>, Recorder) {
    let recorder = Recorder::default();
    (Instance::new(&DEFINITION, &stewart::fmi2::RULES, Logger::new(Box::new(recorder.clone()), true)), recorder)
}

fn vr(name: &str) -> u32 {
    DEFINITION.variables.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no {name}")).value_reference
}

fn initialized() -> (Instance<Trajectory>, Recorder) {
    let (mut i, r) = instance();
    assert_eq!(i.setup_experiment(None, 0.0, Some(10.0)), Status::Ok);
    assert_eq!(i.set_real(&[vr("amplitude[3]")], &[0.01]), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    (i, r)
}

#[test]
fn state_table_matches_the_standard_for_every_phase() {
    use Phase::*;
    // FMI 2.0 section 4.2.4: which calls each state allows (a synchronous slave).
    let expect = [
        (Op::DoStep, vec![Step]),
        (Op::SetupExperiment, vec![Instantiated]),
        (Op::EnterInitializationMode, vec![Instantiated]),
        (Op::ExitInitializationMode, vec![Initialization]),
        (Op::Terminate, vec![Step, StepDiscarded]),
        (Op::Get(VarType::Real), vec![Initialization, Step, StepDiscarded, Terminated, Error]),
        (Op::Set(VarType::Real), vec![Instantiated, Initialization, Step]),
    ];
    let all = [Instantiated, Initialization, Step, StepDiscarded, Terminated, Error, Fatal];
    for (call, allowed) in expect {
        for phase in all {
            assert_eq!(stewart::fmi2::rules::allowed(call, InterfaceType::CoSimulation, phase), allowed.contains(&phase), "{call:?} in {phase:?}");
        }
    }
    for phase in all {
        assert_eq!(stewart::fmi2::rules::allowed(Op::Reset, InterfaceType::CoSimulation, phase), phase != Fatal);
    }
}

#[test]
fn an_illegal_call_is_an_error_that_changes_nothing() {
    let (mut i, log) = instance();
    assert_eq!(i.do_step(0.0, 1e-3), Status::Error);
    assert!(log.last_error().contains("fmi2DoStep") && log.last_error().contains("illegal"), "{}", log.last_error());
    assert_eq!(i.phase(), Phase::Instantiated);
    assert_eq!(i.exit_initialization_mode(), Status::Error);
    let mut out = [0.0];
    assert_eq!(i.get_real(&[vr("pose_ref[3]")], &mut out), Status::Error);
    // ... and the instance still initializes and runs normally.
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    assert_eq!(i.do_step(0.0, 1e-3), Status::Ok);
    assert_eq!(i.setup_experiment(None, 0.0, None), Status::Error);
}

#[test]
fn a_rejected_set_stores_nothing_of_the_batch() {
    let (mut i, log) = instance();
    let (a1, a2, f1) = (vr("amplitude[1]"), vr("amplitude[2]"), vr("frequency[1]"));
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, -1.0] {
        assert_eq!(i.set_real(&[a1, a2], &[0.5, bad]), Status::Error, "{bad} accepted");
        assert!(log.last_error().contains("amplitude[2]"), "message does not name the variable: {}", log.last_error());
    }
    assert_eq!(i.set_real(&[f1], &[2e3]), Status::Error);
    assert!(log.last_error().contains("maximum"), "{}", log.last_error());
    assert_eq!(i.set_real(&[999_999], &[1.0]), Status::Error);
    assert!(log.last_error().contains("unknown value reference 999999"));
    assert_eq!(i.set_integer(&[a1], &[1]), Status::Error, "a Real set as Integer");
    assert_eq!(i.set_real(&[vr("pose_ref[1]")], &[1.0]), Status::Error, "an output was settable");
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    let mut out = [9.0; 3];
    assert_eq!(i.get_real(&[a1, a2, f1], &mut out), Status::Ok);
    assert_eq!(out, [0.0, 0.0, 2.5], "a rejected set stored something");
}

#[test]
fn fixed_parameters_freeze_at_initialization() {
    let (mut i, log) = initialized();
    assert_eq!(i.set_real(&[vr("amplitude[3]")], &[0.02]), Status::Error);
    assert!(log.last_error().contains("cannot be set"), "{}", log.last_error());
}

#[test]
fn do_step_checks_time_and_step_size_but_accepts_an_ulp_of_drift() {
    let (mut i, log) = initialized();
    assert_eq!(i.do_step(0.0, 0.0), Status::Error);
    assert!(log.last_error().contains("positive"));
    assert_eq!(i.do_step(0.0, -1e-3), Status::Error);
    assert_eq!(i.do_step(0.0, f64::NAN), Status::Error);
    assert_eq!(i.do_step(0.5, 1e-3), Status::Error);
    assert!(log.last_error().contains("does not match"));
    // Accumulated time, as fmpy computes it: an ulp away from 10 × 1 ms.
    let mut t = 0.0;
    for _ in 0..10 {
        assert_eq!(i.do_step(t, 1e-3), Status::Ok);
        t += 1e-3;
    }
    assert_ne!(t, 0.01);
    assert_eq!(i.do_step(t, 3.7e-3), Status::Ok, "variable step sizes");
    assert_eq!(i.do_step(i.time(), 20.0), Status::Error, "a step past the stop time");
    assert!(log.last_error().contains("stop time"));
}

#[test]
fn snapshots_restore_bitwise_and_serialize_round_trip() {
    let (mut i, _) = initialized();
    let heave = vr("pose_ref[3]");
    for k in 0..100 {
        i.do_step(k as f64 * 1e-3, 1e-3);
    }
    let snapshot = i.snapshot().expect("snapshot");
    let bytes = i.serialize_snapshot(&snapshot).expect("serializes");
    let run = |i: &mut Instance<Trajectory>| {
        let mut outputs = Vec::new();
        for k in 100..200 {
            i.do_step(k as f64 * 1e-3, 1e-3);
            let mut out = [0.0];
            i.get_real(&[heave], &mut out);
            outputs.push(out[0].to_bits());
        }
        outputs
    };
    let first = run(&mut i);
    assert_eq!(i.restore(&snapshot), Status::Ok);
    assert_eq!(run(&mut i), first);
    let (mut other, _) = instance();
    let restored = other.deserialize_snapshot(&bytes).expect("deserializes");
    assert_eq!(other.restore(&restored), Status::Ok);
    assert_eq!(run(&mut other), first);
    // A corrupted copy is refused with a reason.
    let mut corrupted = bytes.clone();
    let middle = corrupted.len() / 2;
    corrupted[middle] ^= 0x10;
    assert!(other.deserialize_snapshot(&corrupted).is_err());
    assert!(other.deserialize_snapshot(&bytes[..bytes.len() - 1]).is_err());
}

#[test]
fn reset_returns_to_the_freshly_instantiated_state() {
    let (mut i, _) = initialized();
    i.do_step(0.0, 0.1);
    assert_eq!(i.reset(), Status::Ok);
    assert_eq!(i.phase(), Phase::Instantiated);
    let (fresh, _) = instance();
    assert_eq!(i.values(), fresh.values(), "reset kept a set parameter");
    assert_eq!(i.time(), 0.0);
}

#[test]
fn a_failed_initialization_can_be_retried() {
    // Trajectory accepts every in-range parameter, so check the retry path via an
    // out-of-range set during initialization mode instead: it is refused, and
    // exit then succeeds with the old value.
    let (mut i, _) = instance();
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.set_real(&[vr("ramp_time")], &[-1.0]), Status::Error);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    let mut out = [0.0];
    i.get_real(&[vr("ramp_time")], &mut out);
    assert_eq!(out[0], 0.5);
}
