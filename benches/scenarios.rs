//! The plant's cost per simulated millisecond in the scenarios of issue 14, through the
//! FMI `Instance` at 1 ms communication steps (what a master pays), with the work the
//! integrator did (right-hand sides and rejected sub-steps per ms) from the same
//! integration run at the physics level (`advance` + `observe`, what `doStep` calls).
//!
//! ```sh
//! cargo bench --bench scenarios                  # every scenario, wall-clock medians
//! cargo bench --bench scenarios -- roll 1000     # one scenario, 1000 ms, once (for callgrind)
//! bash scripts/callgrind_plant.sh                # instructions per simulated ms, load-independent
//! ```
//!
//! Scenarios (each from a fresh instance at home):
//! - `roll`: the paper's roll test (5°, 1.5 Hz) under a proportional leg-space loop
//!   `u = 100 V/m (l_d − l)`, from t = 0.6 s (past the fade-in);
//! - `sines`: open loop, `u_i = 2 V sin(2π f_i t + i)` with `f_i` = 2, 2.6, …, 5 Hz: every
//!   leg reverses (and crosses the friction band) 4–10 times per second;
//! - `slam`: every valve at +u_max from rest: the legs run out at full speed and stay
//!   pressed into their extended end stops;
//! - `force`: force mode, the static holding forces plus 50 N at 5 Hz per leg.
//!
//! Wall-clock figures are medians over repeats on whatever else the machine is doing;
//! instruction counts (valgrind --tool=callgrind on the single-run form) do not depend
//! on load.

use std::f64::consts::TAU;
use std::hint::black_box;
use std::sync::LazyLock;
use std::time::Instant;

use nalgebra::Vector6;
use stewart::fmi2::instance::Instance;
use stewart::fmi::logging::NoSink;
use stewart::fmi::{Logger, Status};
use stewart::fmi2::Definition;
use stewart::models::StewartPlatform;
use stewart::physics::mechanics::PoseState;
use stewart::physics::plant::integrator::{advance, Settings, Stepper};
use stewart::physics::plant::{Inputs, Plant, PlantParams};
use stewart::signals::FadedSinusoid;

static DEFINITION: LazyLock<std::sync::Arc<Definition<StewartPlatform>>> = LazyLock::new(Default::default);

const DT: f64 = 1e-3;

fn vr(name: &str) -> u32 {
    DEFINITION.variables.iter().find(|v| v.name == name).expect(name).value_reference
}

fn refs(base: &str) -> Vec<u32> {
    (1..=6).map(|k| vr(&format!("{base}[{k}]"))).collect()
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Scenario {
    Roll,
    Sines,
    Slam,
    Force,
}

impl Scenario {
    const ALL: [Scenario; 4] = [Scenario::Roll, Scenario::Sines, Scenario::Slam, Scenario::Force];

    fn name(self) -> &'static str {
        match self {
            Scenario::Roll => "roll",
            Scenario::Sines => "sines",
            Scenario::Slam => "slam",
            Scenario::Force => "force",
        }
    }

    fn describe(self) -> &'static str {
        match self {
            Scenario::Roll => "roll test, closed loop (P, 100 V/m)",
            Scenario::Sines => "open-loop sines 2-5 Hz, all legs",
            Scenario::Slam => "all valves +u_max into the end stops",
            Scenario::Force => "force mode, static + 50 N at 5 Hz",
        }
    }

    /// Steps before the measured window (the roll test's fade-in) and measured steps.
    fn window(self) -> (usize, usize) {
        match self {
            Scenario::Roll => (600, 2000),
            Scenario::Sines => (0, 2000),
            Scenario::Slam => (0, 1500),
            Scenario::Force => (0, 2000),
        }
    }
}

/// The command of step `k` given the measured lengths (closed loop) — the same for the
/// FMU run and the physics-level run.
struct Driver {
    scenario: Scenario,
    roll_lengths: Vec<[f64; 6]>,
    static_forces: [f64; 6],
}

impl Driver {
    fn new(scenario: Scenario, plant: &Plant) -> Self {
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

    fn command(&self, k: usize, lengths: &[f64; 6]) -> [f64; 6] {
        let t = k as f64 * DT;
        match self.scenario {
            Scenario::Roll => std::array::from_fn(|i| 100.0 * (self.roll_lengths[k][i] - lengths[i])),
            Scenario::Sines => std::array::from_fn(|i| 2.0 * (TAU * (2.0 + 0.6 * i as f64) * t + i as f64).sin()),
            Scenario::Slam => [10.0; 6],
            Scenario::Force => std::array::from_fn(|i| self.static_forces[i] + 50.0 * (TAU * 5.0 * t + i as f64).cos()),
        }
    }
}

/// Runs the scenario through a fresh FMU instance for its warm-up and `n` measured
/// steps; returns the seconds the measured steps took.
fn run_fmu(scenario: Scenario, driver: &Driver, n: usize) -> f64 {
    let mut inst = Instance::new(&DEFINITION, Logger::new(Box::new(NoSink), false));
    inst.setup_experiment(None, 0.0, None);
    inst.set_integer(&[vr("actuation")], &[(scenario == Scenario::Force) as i32]);
    inst.enter_initialization_mode();
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    let (u_refs, f_refs, l_refs) = (refs("u"), refs("force_cmd"), refs("length"));
    let input_refs = if scenario == Scenario::Force { &f_refs } else { &u_refs };
    let warm = scenario.window().0;
    // STEWART_DUMP=<file>: every step's lengths and pressures, to compare versions.
    let mut dump = std::env::var_os("STEWART_DUMP").map(|p| std::io::BufWriter::new(std::fs::File::create(p).unwrap()));
    let pressure_refs: Vec<u32> = refs("pA").into_iter().chain(refs("pB")).collect();
    let mut start = Instant::now();
    for k in 0..warm + n {
        if k == warm {
            start = Instant::now();
        }
        let mut l = [0.0; 6];
        inst.get_real(&l_refs, &mut l);
        inst.set_real(input_refs, &driver.command(k, &l));
        let status = inst.do_step(k as f64 * DT, DT);
        assert!(matches!(status, Status::Ok | Status::Warning), "{scenario:?} step {k}: {status:?}");
        if let Some(out) = dump.as_mut() {
            use std::io::Write;
            let mut p = [0.0; 12];
            inst.get_real(&l_refs, &mut l);
            inst.get_real(&pressure_refs, &mut p);
            let row: Vec<String> = l.iter().chain(&p).map(|v| format!("{v:e}")).collect();
            writeln!(out, "{}", row.join(" ")).unwrap();
        }
    }
    black_box(&inst);
    start.elapsed().as_secs_f64()
}

/// The same run at the physics level: (RHS, rejected, accepted, 13-body terms) in the window.
fn run_counts(scenario: Scenario, plant: &Plant, driver: &Driver) -> (u64, u64, u64, u64) {
    let settings = Settings::default();
    let mut y = plant.holding_state(&PoseState::home(), &Vector6::zeros()).unwrap().to_flat();
    let mut stepper = Stepper::default();
    let (warm, n) = scenario.window();
    let mut at_start = stepper.stats;
    for k in 0..warm + n {
        if k == warm {
            at_start = stepper.stats;
        }
        let probe = Inputs::hydraulic([0.0; 6]);
        let l = plant.observe(&y, &probe).unwrap().lengths;
        let c = driver.command(k, &l);
        let inputs = if scenario == Scenario::Force { Inputs::force(c) } else { Inputs::hydraulic(c) };
        advance(plant, &mut y, &inputs, DT, &settings, &mut stepper).unwrap();
    }
    let s = stepper.stats;
    (s.rhs - at_start.rhs, s.rejected - at_start.rejected, s.accepted - at_start.accepted, s.mechanics_terms - at_start.mechanics_terms)
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    v[v.len() / 2]
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).filter(|a| !a.starts_with("--")).collect();
    let plant = Plant::new(&PlantParams::default()).unwrap();
    if let Some(name) = args.first() {
        // One run, no repeats: the form to run under valgrind --tool=callgrind.
        let scenario = Scenario::ALL.iter().copied().find(|s| s.name() == name).unwrap_or_else(|| {
            panic!("unknown scenario {name}; one of roll, sines, slam, force")
        });
        let driver = Driver::new(scenario, &plant);
        let n = args.get(1).map(|a| a.parse().expect("a number of ms")).unwrap_or(scenario.window().1);
        assert!(n <= scenario.window().1, "at most {} ms", scenario.window().1);
        let seconds = run_fmu(scenario, &driver, n);
        println!("{}: {:.3} µs per simulated ms (one run, {n} ms after {} ms warm-up)", scenario.name(), seconds / n as f64 * 1e6, scenario.window().0);
        return;
    }
    let repeats = 9;
    println!("plant, 1 ms doStep through the FMI instance; medians of {repeats} runs (wall clock: depends on machine load)");
    println!("| scenario | µs per simulated ms | real-time factor | RHS per ms | rejected per s | sub-steps per ms | 13-body terms per ms |");
    println!("|---|---|---|---|---|---|---|");
    for scenario in Scenario::ALL {
        let driver = Driver::new(scenario, &plant);
        let steps = scenario.window().1;
        let n = steps as f64;
        let times: Vec<f64> = (0..repeats).map(|_| run_fmu(scenario, &driver, steps) / n).collect();
        let per_ms = median(times);
        let (rhs, rejected, accepted, terms) = run_counts(scenario, &plant, &driver);
        println!(
            "| {} | {:.2} | {:.0}× | {:.2} | {:.1} | {:.2} | {:.2} |",
            scenario.describe(),
            per_ms * 1e6,
            DT / per_ms,
            rhs as f64 / n,
            rejected as f64 / (n * DT),
            accepted as f64 / n,
            terms as f64 / n
        );
    }
}
