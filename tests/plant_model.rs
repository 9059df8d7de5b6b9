//! The StewartPlatform model in-process (the FMI layer's `Instance`, no packaging), while it
//! moves (issue 10, item 2): every output equals the plant's physics run directly, and the
//! outputs agree with each other by physics written out here: `pose_dot`, `length_dot`
//! are the derivatives of `pose`, `length` (central differences on a 0.1 ms grid), and
//! `force` is eq (18) on the output pressures and rate. `plant_fmu.rs` repeats the first
//! check through the packaged library; this one lets `cargo mutants` reach
//! `src/models/stewart_platform.rs` without repackaging the FMU.

mod common;

use std::sync::LazyLock;

use common::{assert_same, constant, direct, sinusoidal, Sample, OUTPUTS};
use stewart::fmi::instance::Instance;
use stewart::fmi::logging::LogSink;
use stewart::fmi::{Category, Logger, Status};
use stewart::fmi::Definition;
use stewart::models::StewartPlatform;

static DEFINITION: LazyLock<std::sync::Arc<Definition<StewartPlatform>>> = LazyLock::new(|| std::sync::Arc::new(stewart::fmi2::definition()));

struct Quiet;

impl LogSink for Quiet {
    fn log(&self, status: Status, _: Category, message: &str) {
        assert!(status != Status::Error && status != Status::Fatal, "{message}");
    }
}

fn vrs(base: &str) -> Vec<u32> {
    (1..=6)
        .map(|k| {
            let name = format!("{base}[{k}]");
            DEFINITION.variables.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("{name}")).value_reference
        })
        .collect()
}

/// The outputs at t = 0 and after each of `steps` steps of `h`, `u = command(t)` held.
fn in_process(command: &dyn Fn(f64) -> [f64; 6], steps: usize, h: f64) -> Vec<Sample> {
    in_process_with(&[], command, steps, h)
}

/// [`in_process`] with Real parameters set before initialization.
fn in_process_with(params: &[(&str, f64)], command: &dyn Fn(f64) -> [f64; 6], steps: usize, h: f64) -> Vec<Sample> {
    let mut inst = Instance::new(&DEFINITION, &stewart::fmi2::RULES, Logger::new(Box::new(Quiet), false));
    assert_eq!(inst.setup_experiment(None, 0.0, None), Status::Ok);
    for (name, value) in params {
        let vr = DEFINITION.variables.iter().find(|v| v.name == *name).unwrap().value_reference;
        assert_eq!(inst.set_real(&[vr], &[*value]), Status::Ok, "{name}");
    }
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    let u_vrs = vrs("u");
    let out_vrs: Vec<Vec<u32>> = OUTPUTS.iter().map(|n| vrs(n)).collect();
    let read = |inst: &mut Instance<StewartPlatform>| {
        let mut s: Sample = [[0.0; 6]; 8];
        for (row, v) in s.iter_mut().zip(&out_vrs) {
            assert_eq!(inst.get_real(v, row), Status::Ok);
        }
        s
    };
    let mut out = vec![read(&mut inst)];
    for k in 0..steps {
        let t = k as f64 * h;
        assert_eq!(inst.set_real(&u_vrs, &command(t)), Status::Ok);
        assert!(matches!(inst.do_step(t, h), Status::Ok | Status::Warning));
        out.push(read(&mut inst));
    }
    out
}

#[test]
fn stewart_platform_model_follows_the_physics_under_constant_and_sinusoidal_commands() {
    assert_same(&direct(&constant, 300, 1e-3), &in_process(&constant, 300, 1e-3)[1..]);
    assert_same(&direct(&sinusoidal, 300, 1e-3), &in_process(&sinusoidal, 300, 1e-3)[1..]);
    assert_same(&direct(&sinusoidal, 60, 5e-3), &in_process(&sinusoidal, 60, 5e-3)[1..]);
}

/// The integrator parameters reach the integrator: with a looser tolerance and a shorter
/// macro step the model still equals the direct run with those settings (and not the
/// default one, which differs by more than rounding).
#[test]
fn stewart_platform_model_uses_its_tolerance_and_macro_step() {
    use stewart::physics::plant::integrator::Settings;
    let settings = Settings { tolerance: 1e-3, macro_step: 2.5e-4, ..Settings::default() };
    let fmu = in_process_with(&[("tolerance", 1e-3), ("macro_step", 2.5e-4)], &sinusoidal, 100, 1e-3);
    assert_same(&common::direct_with(settings, &sinusoidal, 100, 1e-3), &fmu[1..]);
    let default = direct(&sinusoidal, 100, 1e-3);
    let differs = default.iter().zip(&fmu[1..]).any(|(a, b)| (a[2][0] - b[2][0]).abs() > 1e-6 * a[2][0].abs());
    assert!(differs, "the settings made no difference, so this test proves nothing");
}

const A1: f64 = 0.0031;
const A2: f64 = 0.0015;

fn stribeck(v: f64) -> f64 {
    (150.0 + 100.0 * (-(v / 0.01f64).powi(2)).exp()) * (v / 1e-3).tanh() + 800.0 * v
}

/// Rates against central differences (bounded by the difference's own truncation error,
/// `h²/6 |y'''|` with `y'''` from the data) and force against eq (18) inside the stroke.
#[test]
fn stewart_platform_model_rates_are_the_derivatives_and_force_is_eq_18() {
    let h = 1e-4;
    for command in [&constant as &dyn Fn(f64) -> [f64; 6], &sinusoidal] {
        let r = in_process(command, 1000, h);
        for (value, rate) in [(0, 1), (5, 6)] {
            for i in 0..6 {
                let y: Vec<f64> = r.iter().map(|s| s[value][i]).collect();
                let third = y.windows(4).map(|w| (w[3] - 3.0 * w[2] + 3.0 * w[1] - w[0]).abs()).fold(0.0, f64::max) / h.powi(3);
                let scale = r.iter().map(|s| s[rate][i].abs()).fold(0.0, f64::max);
                assert!(scale > 1e-3, "{} {i} does not move", OUTPUTS[rate]);
                for k in 1..r.len() - 1 {
                    let fd = (y[k + 1] - y[k - 1]) / (2.0 * h);
                    let bound = 1.5 * h * h / 6.0 * third + 1e-4 * scale;
                    assert!((fd - r[k][rate][i]).abs() <= bound, "{}[{}] at step {k}: {} vs difference {fd}", OUTPUTS[rate], i + 1, r[k][rate][i]);
                }
            }
        }
        for s in &r {
            for i in 0..6 {
                let expected = A1 * s[2][i] - A2 * s[3][i] - stribeck(s[1][i]);
                assert!((s[4][i] - expected).abs() <= 1e-9 * (A1 * s[2][i]).abs(), "force[{}]: {} vs {expected}", i + 1, s[4][i]);
            }
        }
    }
}

/// `pose_start` is declared with the ranges of a position (±10 m) and an angle (±π).
#[test]
fn stewart_platform_model_declares_pose_start_ranges() {
    for k in 1..=6 {
        let v = DEFINITION.variables.iter().find(|v| v.name == format!("pose_start[{k}]")).unwrap();
        let limit = if k <= 3 { 10.0 } else { std::f64::consts::PI };
        assert_eq!((v.min, v.max), (Some(-limit), Some(limit)), "pose_start[{k}]");
    }
}

struct Record(std::rc::Rc<std::cell::RefCell<Vec<(Status, String)>>>);

impl LogSink for Record {
    fn log(&self, status: Status, _: Category, message: &str) {
        self.0.borrow_mut().push((status, message.to_string()));
    }
}

/// Driven into the retracted end stop, the plant warns once per leg and names that end.
#[test]
fn stewart_platform_model_names_the_retracted_end_stop() {
    let log = std::rc::Rc::new(std::cell::RefCell::new(vec![]));
    let mut inst = Instance::new(&DEFINITION, &stewart::fmi2::RULES, Logger::new(Box::new(Record(log.clone())), true));
    assert_eq!(inst.setup_experiment(None, 0.0, None), Status::Ok);
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    assert_eq!(inst.set_real(&vrs("u"), &[-8.0; 6]), Status::Ok);
    // Steps of 5 ms (5 macro steps each): each warning names the end of the macro step in
    // which the contact was noticed, inside the communication step that logged it.
    let h = 5e-3;
    let mut stamped = Vec::new();
    for k in 0..500 {
        let before = log.borrow().len();
        assert!(matches!(inst.do_step(k as f64 * h, h), Status::Ok | Status::Warning));
        for (status, message) in &log.borrow()[before..] {
            if *status == Status::Warning {
                // The legs that reach their stops in the same macro step share one message.
                stamped.extend(message.split("; ").map(|clause| (k as f64 * h, clause.to_string())));
            }
        }
    }
    assert_eq!(stamped.len(), 6, "{stamped:?}");
    // When each piston passes 0, from the direct run on the same 1 ms macro-step grid.
    let run = direct(&|_| [-8.0; 6], 2500, 1e-3);
    for (t0, message) in &stamped {
        assert!(message.contains("reached its retracted end stop at t = "), "{message}");
        let leg: usize = message.split("leg ").nth(1).unwrap().split(' ').next().unwrap().parse().unwrap();
        let t: f64 = message.split("at t = ").nth(1).unwrap().split(' ').next().unwrap().parse().unwrap();
        let k = run.iter().position(|s| s[0][leg - 1] < 1.830 - 0.37).expect("the direct run reaches the stop");
        let contact = (k + 1) as f64 * 1e-3;
        assert!((t - contact).abs() < 6e-5, "{message}: the direct run reaches the stop at {contact} s");
        assert!(t > *t0 && t <= t0 + h + 1e-4, "{message}: logged in the step from {t0} s");
    }
}
