//! Issue 8, item 3: bounded work per `fmi2DoStep`, and a clear error at initialization
//! for parameters too stiff to integrate at all. Counts, not timings: the budget is a
//! number of right-hand-side evaluations, which the discard message reports.

use std::cell::RefCell;
use std::rc::Rc;
use std::sync::LazyLock;

use stewart::fmi::instance::Instance;
use stewart::fmi::logging::{Category, LogSink};
use stewart::fmi::{Logger, Status};
use stewart::fmi::Definition;
use stewart::models::StewartPlatform;

static DEFINITION: LazyLock<std::sync::Arc<Definition<StewartPlatform>>> = LazyLock::new(|| std::sync::Arc::new(stewart::fmi2::definition()));

type Log = Rc<RefCell<Vec<(Status, String)>>>;

struct Capture(Log);

impl LogSink for Capture {
    fn log(&self, status: Status, _: Category, message: &str) {
        self.0.borrow_mut().push((status, message.to_string()));
    }
}

fn vr(name: &str) -> u32 {
    DEFINITION.variables.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("{name}")).value_reference
}

fn refs(base: &str) -> Vec<u32> {
    (1..=6).map(|k| vr(&format!("{base}[{k}]"))).collect()
}

/// An instance with these parameters, in Initialization Mode; the caller exits it.
fn instance(reals: &[(&str, f64)], integers: &[(&str, i32)]) -> (Instance<StewartPlatform>, Log) {
    let log: Log = Rc::new(RefCell::new(vec![]));
    let mut inst = Instance::new(&DEFINITION, &stewart::fmi2::RULES, Logger::new(Box::new(Capture(log.clone())), true));
    assert_eq!(inst.setup_experiment(None, 0.0, None), Status::Ok);
    for (name, value) in reals {
        assert_eq!(inst.set_real(&[vr(name)], &[*value]), Status::Ok, "{name}");
    }
    for (name, value) in integers {
        assert_eq!(inst.set_integer(&[vr(name)], &[*value]), Status::Ok, "{name}");
    }
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    (inst, log)
}

/// The plant of issue 8 item 3: a 3.8 mm stroke and a 0.16 cm³ dead volume B.
const PATHOLOGICAL: [(&str, f64); 2] = [("stroke", 0.0037617502863676083), ("V_0B", 1.6486926966122056e-07)];

/// The number in "work budget exhausted: N right-hand sides".
fn spent(message: &str) -> u64 {
    let tail = message.split("work budget exhausted: ").nth(1).unwrap_or_else(|| panic!("no budget message: {message}"));
    tail.split(' ').next().unwrap().parse().unwrap()
}

#[test]
fn the_pathological_plant_is_discarded_within_its_budget_with_the_reason_and_can_retry() {
    let budget = 2000;
    let (mut inst, log) = instance(&PATHOLOGICAL, &[("max_rhs_per_ms", budget)]);
    assert_eq!(inst.exit_initialization_mode(), Status::Ok, "{:?}", log.borrow());
    let (u, length) = (refs("u"), refs("length"));
    assert_eq!(inst.set_real(&u, &[10.0; 6]), Status::Ok);
    let dt = 1e-3;
    let mut k = 0;
    let (status, before, lengths_before) = loop {
        assert!(k < 100, "no step was discarded in 100 ms");
        let snapshot = inst.snapshot().unwrap();
        let mut l = [0.0; 6];
        inst.get_real(&length, &mut l);
        let status = inst.do_step(k as f64 * dt, dt);
        if status == Status::Discard {
            break (status, snapshot, l);
        }
        assert!(matches!(status, Status::Ok | Status::Warning), "step {k}: {status:?}");
        k += 1;
    };
    let t_fail = k as f64 * dt;
    let message = log.borrow().iter().rev().find(|(s, _)| *s == Status::Discard).unwrap().1.clone();
    println!("discarded the step at t = {t_fail} s: {message}");
    assert_eq!(status, Status::Discard);
    // What limited the step: a leg, its state, the sub-step, how far the step got.
    assert!(message.contains("work budget exhausted"), "{message}");
    assert!(message.contains("leg ") && (message.contains("pressure") || message.contains("spool")), "{message}");
    assert!(message.contains("sub-steps were down to"), "{message}");
    assert!(spent(&message) <= budget as u64, "spent more than the budget: {message}");
    // Left at its last good time, with its last good outputs.
    assert_eq!(inst.last_successful_time(), Ok(t_fail));
    let mut l = [0.0; 6];
    assert_eq!(inst.get_real(&length, &mut l), Status::Ok);
    assert_eq!(l, lengths_before);
    // A retry from the last good state with shorter steps gets further: each step has
    // at least one millisecond's budget.
    assert_eq!(inst.restore(&before), Status::Ok);
    assert_eq!(inst.set_real(&u, &[10.0; 6]), Status::Ok);
    let short = dt / 100.0;
    let mut t = t_fail;
    let mut ok_steps = 0;
    for _ in 0..20 {
        match inst.do_step(t, short) {
            Status::Ok | Status::Warning => {
                t += short;
                ok_steps += 1;
            }
            other => panic!("retry with {short} s steps at t = {t}: {other:?}: {:?}", log.borrow().last()),
        }
    }
    println!("retry: {ok_steps} steps of {short} s from t = {t_fail} s");
    assert!(t > t_fail + 10.0 * short);
}

#[test]
fn the_default_budget_holds_the_pathological_plant_now_that_its_stiffness_is_implicit() {
    // Same plant, default budget. Its slam was discarded within the first few steps while
    // every sub-step was explicit (≈ 0.1 µs sub-steps against the end stops); the
    // integrator's linearly implicit method (ROS34PW2 on the pressures and the pressed
    // legs' damping) takes that stiffness, so the first 100 ms now run within the default
    // budget (≈ 74 right-hand sides per ms on average, ≈ 4.6 k in the costliest ms;
    // plant::tests prints them), while the budget of 2000 above still stops it.
    let (mut inst, log) = instance(&PATHOLOGICAL, &[]);
    assert_eq!(inst.exit_initialization_mode(), Status::Ok, "{:?}", log.borrow());
    assert_eq!(inst.set_real(&refs("u"), &[10.0; 6]), Status::Ok);
    let length = refs("length");
    let mut first = [0.0; 6];
    inst.get_real(&length, &mut first);
    for k in 0..100 {
        let status = inst.do_step(k as f64 * 1e-3, 1e-3);
        assert!(matches!(status, Status::Ok | Status::Warning), "step {k}: {status:?} {:?}", log.borrow().last());
    }
    // It did slam: from mid-stroke the legs ran out the half of their 3.8 mm stroke
    // into the extended end stops.
    let mut last = [0.0; 6];
    inst.get_real(&length, &mut last);
    let half_stroke = 0.5 * PATHOLOGICAL[0].1;
    assert!((0..6).all(|i| last[i] - first[i] > half_stroke), "{first:?} -> {last:?}");
}

#[test]
fn the_default_plant_never_meets_the_budget_in_a_slam() {
    // Normal operation (valves slammed into the end stops is the costliest case) stays
    // far inside the default budget: the budget bounds pathological work only.
    let (mut inst, log) = instance(&[], &[]);
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    assert_eq!(inst.set_real(&refs("u"), &[10.0; 6]), Status::Ok);
    for k in 0..1500 {
        let status = inst.do_step(k as f64 * 1e-3, 1e-3);
        assert!(matches!(status, Status::Ok | Status::Warning), "step {k}: {status:?} {:?}", log.borrow().last());
    }
}

#[test]
fn parameters_too_stiff_to_integrate_are_refused_at_initialization_with_the_reason() {
    // A 0.1 cm³ dead volume with a ten times stiffer oil: the orifice mode at a wide-open
    // valve against a blocked piston is 2.5e8 1/s, beyond any budget.
    let (mut inst, log) = instance(&[("V_0B", 1e-7), ("E", 7e9)], &[]);
    assert_eq!(inst.exit_initialization_mode(), Status::Error);
    let messages: Vec<String> = log.borrow().iter().map(|m| m.1.clone()).collect();
    println!("{messages:?}");
    assert!(
        messages.iter().any(|m| m.contains("needlessly stiff") && m.contains("V_0B") && m.contains("1/s")),
        "{messages:?}"
    );
    // The plant, stiff but integrable, is accepted (its steps are bounded instead).
    let (mut inst, log) = instance(&PATHOLOGICAL, &[]);
    assert_eq!(inst.exit_initialization_mode(), Status::Ok, "{:?}", log.borrow());
}
