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
//! - `force`: force mode, the static holding forces plus 50 N at 5 Hz per leg.

#![allow(dead_code)] // each bench uses its part

use std::f64::consts::TAU;
use std::sync::LazyLock;

use nalgebra::Vector6;
use stewart::fmi::logging::NoSink;
use stewart::fmi::{Logger, Status};
use stewart::fmi2::instance::Instance;
use stewart::fmi2::Definition;
use stewart::models::StewartPlatform;
use stewart::physics::mechanics::PoseState;
use stewart::physics::plant::Plant;
use stewart::signals::FadedSinusoid;

pub static DEFINITION: LazyLock<std::sync::Arc<Definition<StewartPlatform>>> = LazyLock::new(Default::default);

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
}

impl Scenario {
    pub const ALL: [Scenario; 4] = [Scenario::Roll, Scenario::Sines, Scenario::Slam, Scenario::Force];

    pub fn name(self) -> &'static str {
        match self {
            Scenario::Roll => "roll",
            Scenario::Sines => "sines",
            Scenario::Slam => "slam",
            Scenario::Force => "force",
        }
    }

    pub fn describe(self) -> &'static str {
        match self {
            Scenario::Roll => "roll test, closed loop (P, 100 V/m)",
            Scenario::Sines => "open-loop sines 2-5 Hz, all legs",
            Scenario::Slam => "all valves +u_max into the end stops",
            Scenario::Force => "force mode, static + 50 N at 5 Hz",
        }
    }

    /// Steps before the measured window (the roll test's fade-in) and measured steps.
    pub fn window(self) -> (usize, usize) {
        match self {
            Scenario::Roll => (600, 2000),
            Scenario::Sines => (0, 2000),
            Scenario::Slam => (0, 1500),
            Scenario::Force => (0, 2000),
        }
    }
}

/// The command of step `k` given the measured lengths (closed loop).
pub struct Driver {
    pub scenario: Scenario,
    roll_lengths: Vec<[f64; 6]>,
    static_forces: [f64; 6],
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
        Self { scenario, roll_lengths, static_forces }
    }

    pub fn command(&self, k: usize, lengths: &[f64; 6]) -> [f64; 6] {
        let t = k as f64 * DT;
        match self.scenario {
            Scenario::Roll => std::array::from_fn(|i| 100.0 * (self.roll_lengths[k][i] - lengths[i])),
            Scenario::Sines => std::array::from_fn(|i| 2.0 * (TAU * (2.0 + 0.6 * i as f64) * t + i as f64).sin()),
            Scenario::Slam => [10.0; 6],
            Scenario::Force => std::array::from_fn(|i| self.static_forces[i] + 50.0 * (TAU * 5.0 * t + i as f64).cos()),
        }
    }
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
        let force = driver.scenario == Scenario::Force;
        let mut inst = Instance::new(&DEFINITION, Logger::new(Box::new(NoSink), false));
        inst.setup_experiment(None, 0.0, None);
        inst.set_integer(&[vr("actuation")], &[force as i32]);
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
