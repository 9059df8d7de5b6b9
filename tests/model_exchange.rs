//! FMI 2.0 Model Exchange of the plant, through the safe `Instance` API: the ME state
//! table, the guarantees of the CS layer (illegal call → Error with a message that
//! changes nothing, a rejected set stores nothing), the states and derivatives against
//! the physics, and FMU states. fmpy's CVode against the CS integrator is
//! `tests/python/fmu/test_model_exchange.py`.

use std::cell::RefCell;
use std::rc::Rc;
use std::sync::{Arc, LazyLock};

use stewart::fmi::logging::{Category, LogSink, Logger};
use stewart::fmi::{Model, Status};
use stewart::fmi::instance::{Instance, InterfaceType, Op, Phase};
use stewart::fmi::variables::VarType;
use stewart::fmi::Definition;
use stewart::models::StewartPlatform;

static DEFINITION: LazyLock<Arc<Definition<StewartPlatform>>> = LazyLock::new(|| Arc::new(stewart::fmi2::definition()));
const NX: usize = 37;

#[derive(Clone, Default)]
struct Recorder(Rc<RefCell<Vec<(Status, String)>>>);

impl LogSink for Recorder {
    fn log(&self, status: Status, _: Category, message: &str) {
        self.0.borrow_mut().push((status, message.to_string()));
    }
}

impl Recorder {
    fn last(&self, at_least: Status) -> String {
        self.0.borrow().iter().rev().find(|(s, _)| *s >= at_least).map(|(_, m)| m.clone()).unwrap_or_default()
    }
}

fn vr(name: &str) -> u32 {
    DEFINITION.variables.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no {name}")).value_reference
}

fn instance(kind: InterfaceType) -> (Instance<StewartPlatform>, Recorder) {
    let recorder = Recorder::default();
    (Instance::of_type(&DEFINITION, &stewart::fmi2::RULES, Logger::new(Box::new(recorder.clone()), true), kind), recorder)
}

/// An ME instance in Continuous-Time Mode, as a host's solver gets it.
fn continuous_time(reals: &[(&str, f64)]) -> (Instance<StewartPlatform>, Recorder) {
    let (mut i, r) = instance(InterfaceType::ModelExchange);
    assert_eq!(i.setup_experiment(None, 0.0, None), Status::Ok);
    for (name, value) in reals {
        assert_eq!(i.set_real(&[vr(name)], &[*value]), Status::Ok, "{name}");
    }
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert!(i.exit_initialization_mode() <= Status::Warning, "{:?}", r.0.borrow());
    assert_eq!(i.phase(), Phase::Event);
    assert_eq!(i.new_discrete_states(), Status::Ok);
    assert_eq!(i.enter_continuous_time_mode(), Status::Ok);
    (i, r)
}

fn states(i: &mut Instance<StewartPlatform>) -> Vec<f64> {
    let mut x = vec![0.0; NX];
    assert_eq!(i.get_continuous_states(&mut x), Status::Ok);
    x
}

fn derivatives(i: &mut Instance<StewartPlatform>) -> Vec<f64> {
    let mut dx = vec![0.0; NX];
    assert_eq!(i.get_derivatives(&mut dx), Status::Ok);
    dx
}

#[test]
fn the_model_exchange_state_table_matches_the_standard() {
    use Phase::*;
    let me = InterfaceType::ModelExchange;
    // FMI 2.0 section 3.2.3: the ME calls and the phases that allow them.
    let expect = [
        (Op::SetTime, vec![Event, ContinuousTime]),
        (Op::SetContinuousStates, vec![ContinuousTime]),
        (Op::CompletedIntegratorStep, vec![ContinuousTime]),
        (Op::EnterEventMode, vec![Event, ContinuousTime]),
        (Op::UpdateDiscreteStates, vec![Event]),
        (Op::EnterContinuousTimeMode, vec![Event]),
        (Op::GetDerivatives, vec![Initialization, Event, ContinuousTime, Terminated, Error]),
        (Op::GetContinuousStates, vec![Initialization, Event, ContinuousTime, Terminated, Error]),
        (Op::GetNominalsOfContinuousStates, vec![Instantiated, Event, ContinuousTime, Terminated, Error]),
        (Op::Terminate, vec![Event, ContinuousTime]),
        (Op::Set(VarType::Real), vec![Instantiated, Initialization, Event, ContinuousTime]),
        (Op::DoStep, vec![]),
        (Op::GetStatus, vec![]),
    ];
    let all = [Instantiated, Initialization, Event, ContinuousTime, Terminated, Error, Fatal];
    for (call, allowed) in expect {
        for phase in all {
            assert_eq!(stewart::fmi2::rules::allowed(call, me, phase), allowed.contains(&phase), "{call:?} in {phase:?}");
        }
    }
    // And no ME call in a Co-Simulation instance.
    for call in [Op::SetTime, Op::SetContinuousStates, Op::GetDerivatives, Op::EnterEventMode] {
        assert!(!stewart::fmi2::RULES.exists_in(call, InterfaceType::CoSimulation), "{call:?}");
    }
}

#[test]
fn a_call_of_the_other_interface_is_an_error_that_says_so() {
    let (mut i, r) = continuous_time(&[]);
    let before = states(&mut i);
    assert_eq!(i.do_step(0.0, 1e-3), Status::Error);
    assert!(r.last(Status::Error).contains("not a function of Model Exchange"), "{}", r.last(Status::Error));
    assert_eq!(states(&mut i), before);
    assert_eq!(i.phase(), Phase::ContinuousTime);

    let (mut cs, r) = instance(InterfaceType::CoSimulation);
    cs.setup_experiment(None, 0.0, None);
    cs.enter_initialization_mode();
    assert_eq!(cs.exit_initialization_mode(), Status::Ok);
    assert_eq!(cs.set_time(0.5), Status::Error);
    assert!(r.last(Status::Error).contains("fmi2SetTime: not a function of Co-Simulation"), "{}", r.last(Status::Error));
    assert_eq!(cs.phase(), Phase::Step);
}

#[test]
fn illegal_calls_in_the_wrong_mode_change_nothing() {
    let (mut i, r) = continuous_time(&[]);
    // New discrete states only in Event Mode.
    assert_eq!(i.new_discrete_states(), Status::Error);
    assert!(r.last(Status::Error).contains("illegal call in state ContinuousTime"));
    assert_eq!(i.enter_event_mode(), Status::Ok);
    let x = states(&mut i);
    assert_eq!(i.set_continuous_states(&x), Status::Error, "states are set in Continuous-Time Mode only");
    assert_eq!(i.completed_integrator_step(), Status::Error);
    assert_eq!(i.phase(), Phase::Event);
}

#[test]
fn rejected_states_store_nothing() {
    let (mut i, r) = continuous_time(&[]);
    let before = states(&mut i);
    let mut bad = before.clone();
    bad[20] = 1e7;
    bad[30] = f64::NAN;
    assert_eq!(i.set_continuous_states(&bad), Status::Error);
    assert!(r.last(Status::Error).contains("state.leg[5].pA") || r.last(Status::Error).contains("state 31"), "{}", r.last(Status::Error));
    assert_eq!(states(&mut i), before, "the valid values of the rejected call were stored");
    // A quaternion of zero norm describes no pose.
    let mut no_pose = before.clone();
    no_pose[3..7].fill(0.0);
    assert_eq!(i.set_continuous_states(&no_pose), Status::Error);
    assert_eq!(states(&mut i), before);
    assert_eq!(i.set_continuous_states(&before[..36]), Status::Error, "36 states for 37");
    let mut short = vec![0.0; 36];
    assert_eq!(i.get_derivatives(&mut short), Status::Error);
}

#[test]
fn only_continuous_inputs_are_set_in_continuous_time_mode() {
    let (mut i, r) = continuous_time(&[]);
    assert_eq!(i.set_real(&[vr("u[1]"), vr("tolerance")], &[1.0, 1e-7]), Status::Error);
    assert!(r.last(Status::Error).contains("tolerance"), "{}", r.last(Status::Error));
    let du_before = derivatives(&mut i)[13 + 1];
    assert_eq!(du_before, 0.0, "at rest with the valve centred the spool does not accelerate");
    assert_eq!(i.set_real(&[vr("u[1]")], &[1.0]), Status::Ok);
    // The valve command drives the spool: its acceleration follows at once.
    assert!(derivatives(&mut i)[13 + 1] > 0.0);
}

#[test]
fn at_rest_the_derivatives_vanish_and_the_states_are_the_tables() {
    let (mut i, _) = continuous_time(&[]);
    let x = states(&mut i);
    let dx = derivatives(&mut i);
    // The start state holds the platform: nothing moves.
    let scale: Vec<f64> = (0..NX).map(|k| DEFINITION.variables[vr("state.position[1]") as usize + k].nominal.unwrap()).collect();
    let worst = dx.iter().zip(&scale).map(|(d, s)| (d / s).abs()).fold(0.0, f64::max);
    assert!(worst < 1e-6, "largest scaled rate at rest {worst}");
    // The state variables read what the solver sees; pose z is the position's.
    let mut read = [0.0; 2];
    assert_eq!(i.get_real(&[vr("state.position[3]"), vr("pose[3]")], &mut read), Status::Ok);
    assert_eq!(read[0], x[2]);
    assert_eq!(read[1], x[2]);
    let mut nominals = vec![0.0; NX];
    assert_eq!(i.get_nominals(&mut nominals), Status::Ok);
    let p_s = stewart::physics::hydraulics::HydraulicParams::default().p_s;
    assert_eq!(nominals[13 + 2], p_s, "a chamber pressure's nominal is the supply pressure");
}

#[test]
fn the_position_rate_is_the_velocity_state() {
    let (mut i, _) = continuous_time(&[]);
    let mut x = states(&mut i);
    x[7..10].copy_from_slice(&[0.01, -0.02, 0.03]);
    assert_eq!(i.set_continuous_states(&x), Status::Ok);
    let dx = derivatives(&mut i);
    assert_eq!(&dx[0..3], &[0.01, -0.02, 0.03]);
    // The derivative variables read the same numbers.
    let mut read = [0.0; 1];
    assert_eq!(i.get_real(&[vr("der(state.position[2])")], &mut read), Status::Ok);
    assert_eq!(read[0], -0.02);
}

#[test]
fn fmu_states_restore_the_continuous_states_and_refuse_the_other_interface() {
    let (mut i, r) = continuous_time(&[]);
    let snapshot = i.snapshot().unwrap();
    let before = states(&mut i);
    let mut moved = before.clone();
    moved[9] = 0.1;
    assert_eq!(i.set_continuous_states(&moved), Status::Ok);
    assert_eq!(i.restore(&snapshot), Status::Ok);
    assert_eq!(states(&mut i), before);
    let bytes = i.serialize_snapshot(&snapshot).unwrap();
    assert!(i.deserialize_snapshot(&bytes).is_ok());
    let (cs, _) = instance(InterfaceType::CoSimulation);
    assert!(cs.deserialize_snapshot(&bytes).is_err());
    let _ = r;
}

#[test]
fn sensor_noise_is_off_in_model_exchange_and_the_master_is_told() {
    let (mut i, r) = instance(InterfaceType::ModelExchange);
    i.setup_experiment(None, 0.0, None);
    assert_eq!(i.set_real(&[vr("sigma_length")], &[1e-5]), Status::Ok);
    i.enter_initialization_mode();
    assert_eq!(i.exit_initialization_mode(), Status::Warning);
    assert!(r.last(Status::Warning).contains("sensor noise"), "{}", r.last(Status::Warning));
    i.new_discrete_states();
    i.enter_continuous_time_mode();
    let x = states(&mut i);
    let mut read = [0.0; 2];
    for _ in 0..2 {
        i.get_real(&[vr("length[1]"), vr("length[1]")], &mut read);
        assert_eq!(read[0], read[1]);
    }
    // The length output is the true length: with the states set back it reads the same.
    assert_eq!(i.set_continuous_states(&x), Status::Ok);
    let mut again = [0.0; 1];
    i.get_real(&[vr("length[1]")], &mut again);
    assert_eq!(again[0], read[0]);
}

#[test]
fn only_the_plant_offers_model_exchange() {
    use stewart::models::{Aflc, Trajectory};
    assert!(StewartPlatform::continuous_states(&DEFINITION.io).is_some());
    assert!(Trajectory::continuous_states(&Definition::<Trajectory>::table().io).is_none());
    assert!(Aflc::continuous_states(&Definition::<Aflc>::table().io).is_none());
    assert!(stewart::models::describe::<StewartPlatform>().model_description_xml.contains("<ModelExchange "));
    assert!(!stewart::models::describe::<Trajectory>().model_description_xml.contains("<ModelExchange"));
}

/// Two instances in Continuous-Time Mode at the rest point, one to be set through
/// `fmi2SetReal`, the other through `fmi2SetContinuousStates`.
fn twins() -> ((Instance<StewartPlatform>, Recorder), (Instance<StewartPlatform>, Recorder)) {
    (continuous_time(&[]), continuous_time(&[]))
}

fn bits(x: &[f64]) -> Vec<u64> {
    x.iter().map(|v| v.to_bits()).collect()
}

/// A displaced state: a leg's pressures, the heave velocity, a spool position, a rate
/// of roll, each in the units of its variable.
const DISPLACED: [(&str, usize, f64); 5] = [
    ("state.leg[3].pA", 13 + 2 * 4 + 2, 1.5e6),
    ("state.leg[3].pB", 13 + 2 * 4 + 3, -0.7e6),
    ("state.velocity[3]", 9, 0.02),
    ("state.leg[5].x_v", 13 + 4 * 4, 1e-4),
    ("state.omega[1]", 10, -0.05),
];

#[test]
fn a_state_set_through_set_real_is_a_state_set_through_set_continuous_states() {
    let ((mut by_name, _), (mut by_vector, _)) = twins();
    // Read first, so an evaluation is cached that the set must invalidate.
    let rest = derivatives(&mut by_name);
    assert_eq!(bits(&rest), bits(&derivatives(&mut by_vector)));
    let mut x = states(&mut by_vector);
    let (mut vrs, mut values) = (Vec::new(), Vec::new());
    for (name, k, change) in DISPLACED {
        x[k] += change;
        vrs.push(vr(name));
        values.push(x[k]);
    }
    assert_eq!(by_name.set_real(&vrs, &values), Status::Ok);
    assert_eq!(by_vector.set_continuous_states(&x), Status::Ok);
    assert_eq!(bits(&states(&mut by_name)), bits(&x), "the states set by name are not the states");
    let moved = derivatives(&mut by_name);
    assert_eq!(bits(&moved), bits(&derivatives(&mut by_vector)), "derivatives differ between the two ways of setting");
    assert_ne!(bits(&moved), bits(&rest), "the cached derivatives of the rest point were read back");
    // The heave velocity set reaches the position rate at once.
    assert_eq!(moved[2], x[9]);
    // The outputs follow too: the state variables read the states, the lengths move.
    let mut read = [0.0; 2];
    assert_eq!(by_name.get_real(&[vr("state.leg[3].pA"), vr("der(state.position[3])")], &mut read), Status::Ok);
    assert_eq!(read, [x[13 + 2 * 4 + 2], x[9]]);
}

#[test]
fn a_state_set_in_event_mode_holds_into_continuous_time_mode() {
    let (mut by_name, r) = instance(InterfaceType::ModelExchange);
    assert_eq!(by_name.setup_experiment(None, 0.0, None), Status::Ok);
    assert_eq!(by_name.enter_initialization_mode(), Status::Ok);
    assert!(by_name.exit_initialization_mode() <= Status::Warning, "{:?}", r.0.borrow());
    assert_eq!(by_name.phase(), Phase::Event);
    let (name, k, change) = DISPLACED[0];
    let mut x = states(&mut by_name);
    x[k] += change;
    assert_eq!(by_name.set_real(&[vr(name)], &[x[k]]), Status::Ok, "{}", r.last(Status::Error));
    assert_eq!(by_name.new_discrete_states(), Status::Ok);
    assert_eq!(by_name.enter_continuous_time_mode(), Status::Ok);
    let (mut by_vector, _) = continuous_time(&[]);
    assert_eq!(by_vector.set_continuous_states(&x), Status::Ok);
    assert_eq!(bits(&states(&mut by_name)), bits(&x));
    assert_eq!(bits(&derivatives(&mut by_name)), bits(&derivatives(&mut by_vector)));
}

#[test]
fn only_the_states_among_the_locals_are_settable_and_only_in_model_exchange() {
    let (mut i, r) = continuous_time(&[]);
    let before = derivatives(&mut i);
    for name in ["der(state.position[3])", "der(state.leg[1].pA)"] {
        assert_eq!(i.set_real(&[vr(name)], &[1.0]), Status::Error, "{name} was settable");
        let message = r.last(Status::Error);
        assert!(message.contains(name) && message.contains("cannot be set"), "{message}");
    }
    // A state beside a refused variable: nothing of the call is stored.
    assert_eq!(i.set_real(&[vr("state.velocity[3]"), vr("der(state.velocity[3])")], &[0.5, 0.0]), Status::Error);
    assert_eq!(bits(&derivatives(&mut i)), bits(&before), "a refused call stored its state");
    // A state the model cannot be evaluated at (no pose: a quaternion of zero norm).
    let q: Vec<u32> = (1..=4).map(|k| vr(&format!("state.quaternion[{k}]"))).collect();
    assert_eq!(i.set_real(&q, &[0.0; 4]), Status::Error);
    assert!(r.last(Status::Error).contains("nothing was set"), "{}", r.last(Status::Error));
    assert_eq!(i.set_real(&[vr("state.leg[2].pA")], &[f64::NAN]), Status::Error);
    assert!(r.last(Status::Error).contains("finite"), "{}", r.last(Status::Error));
    assert_eq!(bits(&derivatives(&mut i)), bits(&before));

    // In Co-Simulation the state is the FMU's integrator's: a local as the table says.
    let (mut cs, r) = instance(InterfaceType::CoSimulation);
    assert_eq!(cs.setup_experiment(None, 0.0, None), Status::Ok);
    assert_eq!(cs.enter_initialization_mode(), Status::Ok);
    assert!(cs.exit_initialization_mode() <= Status::Warning);
    assert_eq!(cs.set_real(&[vr("state.velocity[3]")], &[0.5]), Status::Error);
    assert!(r.last(Status::Error).contains("cannot be set in state StepComplete"), "{}", r.last(Status::Error));
    // Nor before Model Exchange's modes: in Initialization Mode the states are calculated.
    let (mut me, r) = instance(InterfaceType::ModelExchange);
    assert_eq!(me.setup_experiment(None, 0.0, None), Status::Ok);
    assert_eq!(me.enter_initialization_mode(), Status::Ok);
    assert_eq!(me.set_real(&[vr("state.velocity[3]")], &[0.5]), Status::Error);
    assert!(r.last(Status::Error).contains("cannot be set in state InitializationMode"), "{}", r.last(Status::Error));
}
