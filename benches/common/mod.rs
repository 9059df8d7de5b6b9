//! The plant scenarios of issue 14, shared by `benches/scenarios.rs` (wall clock per
//! simulated ms, work counts, callgrind) and `benches/plant.rs` (criterion's doStep
//! medians): one definition of each drive, through the FMI `Instance` at 1 ms steps.
//!
//! - `roll`: the paper's roll test (5°, 1.5 Hz) under a proportional leg-space loop
//!   `u = 100 V/m (l_d − l)`, from t = 0.6 s (past the fade-in);
//! - `sines`: open loop, `u_i = 2 V sin(2π f_i t + i)` with `f_i` = 2, 2.6, …, 5 Hz: every
//!   leg reverses (and crosses the friction band) 4–10 times per second;
//! - `slam`: every valve at +u_max from rest: the legs run out at full speed and stay
//!   pressed into their extended end stops;
//! - `force`: force mode, the static holding forces plus 50 N at 5 Hz per leg;
//!
//! and beyond those four, the motions a test rig drives (the latency benchmark's,
//! `benches/latency/host.c`):
//! - `drift`: open loop, `u_i = 0.3 V sin(2π f_i t + i)`, `f_i` = 2 … 5 Hz: too small to
//!   reverse the legs against their drift, which carries one into its extended stop at
//!   ≈ 1.7 s;
//! - `forces`: force mode, the holding forces plus 300 N sinusoids at 2–5 Hz: the
//!   platform drifts into the stops;
//! - `k100`, `k400`: a P loop on the leg lengths, `u = K (l_ref − l)` clamped to ±10 V
//!   (K = 100, 400 V/m), `l_ref` = home + 6 mm sinusoids at 0.7–2.3 Hz + ±4 mm square
//!   steps every 2.5 s (the first at t = 0);
//! - `k400slam`: `k400`, and the valves at +10 V (legs 1, 3, 5) / −10 V (2, 4, 6) from
//!   1.0 to 2.0 s.
//!
//! `STEWART_INTEGRATOR=fixed` in the environment runs the FMU instances in the real-time
//! mode (`integrator = 1`, `h_fixed` at its default).

#![allow(dead_code)] // each bench uses its part

use std::f64::consts::TAU;
use std::sync::LazyLock;

use nalgebra::Vector6;
use stewart::fmi::logging::NoSink;
use stewart::fmi::{Logger, Status};
use stewart::fmi::instance::Instance;
use stewart::fmi::Definition;
use stewart::models::StewartPlatform;
use stewart::physics::mechanics::PoseState;
use stewart::physics::plant::Plant;
use stewart::signals::FadedSinusoid;

pub static DEFINITION: LazyLock<std::sync::Arc<Definition<StewartPlatform>>> =
    LazyLock::new(|| std::sync::Arc::new(stewart::fmi2::definition()));

/// Communication step (s).
pub const DT: f64 = 1e-3;

pub fn vr(name: &str) -> u32 {
    DEFINITION.variables.iter().find(|v| v.name == name).expect(name).value_reference
}

pub fn refs(base: &str) -> Vec<u32> {
    (1..=6).map(|k| vr(&format!("{base}[{k}]"))).collect()
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Scenario {
    Roll,
    Sines,
    Slam,
    Force,
    Drift,
    Forces,
    K100,
    K400,
    K400Slam,
}

impl Scenario {
    pub const ALL: [Scenario; 9] = [
        Scenario::Roll,
        Scenario::Sines,
        Scenario::Slam,
        Scenario::Force,
        Scenario::Drift,
        Scenario::Forces,
        Scenario::K100,
        Scenario::K400,
        Scenario::K400Slam,
    ];

    /// Force mode (`force_cmd` drives the legs) or hydraulic (`u`).
    pub fn force_mode(self) -> bool {
        matches!(self, Scenario::Force | Scenario::Forces)
    }

    pub fn name(self) -> &'static str {
        match self {
            Scenario::Roll => "roll",
            Scenario::Sines => "sines",
            Scenario::Slam => "slam",
            Scenario::Force => "force",
            Scenario::Drift => "drift",
            Scenario::Forces => "forces",
            Scenario::K100 => "k100",
            Scenario::K400 => "k400",
            Scenario::K400Slam => "k400slam",
        }
    }

    pub fn describe(self) -> &'static str {
        match self {
            Scenario::Roll => "roll test, closed loop (P, 100 V/m)",
            Scenario::Sines => "open-loop sines 2-5 Hz, all legs",
            Scenario::Slam => "all valves +u_max into the end stops",
            Scenario::Force => "force mode, static + 50 N at 5 Hz",
            Scenario::Drift => "open-loop 0.3 V sines 2-5 Hz, drifting into a stop",
            Scenario::Forces => "force mode, static + 300 N at 2-5 Hz, into the stops",
            Scenario::K100 => "P loop 100 V/m, 6 mm sines + 4 mm steps",
            Scenario::K400 => "P loop 400 V/m, 6 mm sines + 4 mm steps",
            Scenario::K400Slam => "P loop 400 V/m, valves slammed +-10 V for 1 s",
        }
    }

    /// Steps before the measured window (the roll test's fade-in) and measured steps.
    pub fn window(self) -> (usize, usize) {
        match self {
            Scenario::Roll => (600, 2000),
            Scenario::Sines => (0, 2000),
            Scenario::Slam => (0, 1500),
            Scenario::Force => (0, 2000),
            Scenario::Drift | Scenario::Forces => (0, 3000),
            Scenario::K100 | Scenario::K400 | Scenario::K400Slam => (0, 3000),
        }
    }
}

/// The command of step `k` given the measured lengths (closed loop).
pub struct Driver {
    pub scenario: Scenario,
    roll_lengths: Vec<[f64; 6]>,
    static_forces: [f64; 6],
    home_lengths: [f64; 6],
}

impl Driver {
    pub fn new(scenario: Scenario, plant: &Plant) -> Self {
        let roll = FadedSinusoid { amplitude: 5f64.to_radians(), frequency: 1.5, phase: 0.0, offset: 0.0, ramp_time: 0.5 };
        let (warm, n) = scenario.window();
        let roll_lengths = if scenario == Scenario::Roll {
            (0..warm + n)
                .map(|k| {
                    let pose = PoseState::from_pose(&Vector6::new(0.0, 0.0, 0.0, roll.sample(k as f64 * DT).value, 0.0, 0.0)).unwrap();
                    plant.mechanics.leg_kinematics(&pose).unwrap().lengths()
                })
                .collect()
        } else {
            vec![]
        };
        let static_forces = plant.mechanics.static_leg_forces(&PoseState::home()).unwrap();
        let home_lengths = plant.mechanics.leg_kinematics(&PoseState::home()).unwrap().lengths();
        Self { scenario, roll_lengths, static_forces, home_lengths }
    }

    pub fn command(&self, k: usize, lengths: &[f64; 6]) -> [f64; 6] {
        let t = k as f64 * DT;
        match self.scenario {
            Scenario::Roll => std::array::from_fn(|i| 100.0 * (self.roll_lengths[k][i] - lengths[i])),
            Scenario::Sines => std::array::from_fn(|i| 2.0 * (TAU * (2.0 + 0.6 * i as f64) * t + i as f64).sin()),
            Scenario::Slam => [10.0; 6],
            Scenario::Force => std::array::from_fn(|i| self.static_forces[i] + 50.0 * (TAU * 5.0 * t + i as f64).cos()),
            Scenario::Drift => std::array::from_fn(|i| 0.3 * (TAU * (2.0 + 0.6 * i as f64) * t + i as f64).sin()),
            Scenario::Forces => std::array::from_fn(|i| self.static_forces[i] + 300.0 * (TAU * (2.0 + 0.6 * i as f64) * t + i as f64).sin()),
            Scenario::K100 | Scenario::K400 | Scenario::K400Slam => {
                let gain = if self.scenario == Scenario::K100 { 100.0 } else { 400.0 };
                let square = if t % 5.0 < 2.5 { 4e-3 } else { -4e-3 };
                let slam = self.scenario == Scenario::K400Slam && (1.0..2.0).contains(&t);
                std::array::from_fn(|i| {
                    let reference = self.home_lengths[i] + 6e-3 * (TAU * (0.7 + 0.32 * i as f64) * t + i as f64).sin() + square;
                    if slam {
                        if i % 2 == 0 { 10.0 } else { -10.0 }
                    } else {
                        (gain * (reference - lengths[i])).clamp(-10.0, 10.0)
                    }
                })
            }
        }
    }
}

/// Whether `STEWART_INTEGRATOR=fixed` asks for the real-time mode.
pub fn fixed_mode() -> bool {
    std::env::var_os("STEWART_INTEGRATOR").is_some_and(|v| v == "fixed")
}

/// The integrator settings [`fixed_mode`] selects (for runs at the physics level).
pub fn settings() -> stewart::physics::plant::integrator::Settings {
    use stewart::physics::plant::integrator::{Settings, DEFAULT_FIXED_STEP};
    Settings { fixed_step: fixed_mode().then_some(DEFAULT_FIXED_STEP), ..Settings::default() }
}

/// One scenario through a fresh FMU instance, step by step.
pub struct FmuRun<'a> {
    pub driver: &'a Driver,
    pub inst: Instance<StewartPlatform>,
    /// Steps taken since the start (warm-up included).
    pub k: usize,
    input_refs: Vec<u32>,
    length_refs: Vec<u32>,
}

impl<'a> FmuRun<'a> {
    /// A fresh instance at home, initialized (no step taken).
    pub fn new(driver: &'a Driver) -> Self {
        let force = driver.scenario.force_mode();
        let mut inst = Instance::new(&DEFINITION, &stewart::fmi2::RULES, Logger::new(Box::new(NoSink), false));
        inst.setup_experiment(None, 0.0, None);
        inst.set_integer(&[vr("actuation")], &[force as i32]);
        inst.set_integer(&[vr("integrator")], &[fixed_mode() as i32]);
        inst.enter_initialization_mode();
        assert_eq!(inst.exit_initialization_mode(), Status::Ok);
        let input_refs = refs(if force { "force_cmd" } else { "u" });
        Self { driver, inst, k: 0, input_refs, length_refs: refs("length") }
    }

    /// A fresh instance past the scenario's warm-up.
    pub fn warmed_up(driver: &'a Driver) -> Self {
        let mut run = Self::new(driver);
        while run.k < driver.scenario.window().0 {
            run.step();
        }
        run
    }

    /// Whether the measured window is over.
    pub fn done(&self) -> bool {
        let (warm, n) = self.driver.scenario.window();
        self.k >= warm + n
    }

    /// One 1 ms doStep with the drive's command for this step.
    pub fn step(&mut self) {
        let mut l = [0.0; 6];
        self.inst.get_real(&self.length_refs, &mut l);
        self.inst.set_real(&self.input_refs, &self.driver.command(self.k, &l));
        let status = self.inst.do_step(self.k as f64 * DT, DT);
        assert!(matches!(status, Status::Ok | Status::Warning), "{:?} step {}: {status:?}", self.driver.scenario, self.k);
        self.k += 1;
    }
}
