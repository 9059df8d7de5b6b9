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
//! Scenarios (each from a fresh instance at home): see `benches/common`.
//!
//! Wall-clock figures are medians over repeats on whatever else the machine is doing;
//! instruction counts (valgrind --tool=callgrind on the single-run form) do not depend
//! on load.

mod common;

use std::hint::black_box;
use std::time::Instant;

use common::{refs, Driver, FmuRun, Scenario, DT};
use nalgebra::Vector6;
use stewart::physics::mechanics::PoseState;
use stewart::physics::plant::integrator::{advance, Stepper};
use stewart::physics::plant::{Flat, Inputs, Plant, PlantParams};

/// Runs the scenario through a fresh FMU instance for its warm-up and `n` measured
/// steps; returns the seconds the measured steps took.
fn run_fmu(driver: &Driver, n: usize) -> f64 {
    let mut run = FmuRun::warmed_up(driver);
    // STEWART_DUMP=<file>: every measured step's lengths and pressures, to compare versions.
    let mut dump = std::env::var_os("STEWART_DUMP").map(|p| std::io::BufWriter::new(std::fs::File::create(p).unwrap()));
    let (length_refs, pressure_refs): (Vec<u32>, Vec<u32>) = (refs("length"), refs("pA").into_iter().chain(refs("pB")).collect());
    let start = Instant::now();
    for _ in 0..n {
        run.step();
        if let Some(out) = dump.as_mut() {
            use std::io::Write;
            let (mut l, mut p) = ([0.0; 6], [0.0; 12]);
            run.inst.get_real(&length_refs, &mut l);
            run.inst.get_real(&pressure_refs, &mut p);
            let row: Vec<String> = l.iter().chain(&p).map(|v| format!("{v:e}")).collect();
            writeln!(out, "{}", row.join(" ")).unwrap();
        }
    }
    let seconds = start.elapsed().as_secs_f64();
    black_box(&run.inst);
    seconds
}

/// The same run at the physics level, in the window: (RHS, rejected, accepted, 13-body
/// terms), and the per-step cost's spread ([`Spread`]).
fn run_counts(scenario: Scenario, plant: &Plant, driver: &Driver) -> ((u64, u64, u64, u64), Spread) {
    let settings = common::settings();
    let mut y = plant.holding_state(&PoseState::home(), &Vector6::zeros()).unwrap().to_flat();
    let mut stepper = Stepper::default();
    let (warm, n) = scenario.window();
    let mut at_start = stepper.stats;
    let mut per_step = Vec::with_capacity(n);
    // The costliest step: its RHS, time, and what it started from.
    let mut worst: Option<(u64, f64, Flat, Stepper, Inputs)> = None;
    for k in 0..warm + n {
        if k == warm {
            at_start = stepper.stats;
        }
        let probe = Inputs::hydraulic([0.0; 6]);
        let l = plant.observe(&y, &probe).unwrap().lengths;
        let c = driver.command(k, &l);
        let inputs = if scenario.force_mode() { Inputs::force(c) } else { Inputs::hydraulic(c) };
        let before = (y, stepper.clone(), stepper.stats.rhs);
        advance(plant, &mut y, &inputs, DT, &settings, &mut stepper).unwrap();
        if k >= warm {
            let spent = stepper.stats.rhs - before.2;
            per_step.push(spent as f64);
            if worst.as_ref().is_none_or(|w| spent > w.0) {
                worst = Some((spent, k as f64 * DT, before.0, before.1, inputs));
            }
        }
    }
    let s = stepper.stats;
    let counts = (s.rhs - at_start.rhs, s.rejected - at_start.rejected, s.accepted - at_start.accepted, s.mechanics_terms - at_start.mechanics_terms);
    // What held the costliest step's sub-steps down: the same step again under a work
    // budget it cannot meet, whose message names the component of the last error estimate.
    let (spent, t, mut y, mut stepper, inputs) = worst.expect("a measured step");
    let tight = stewart::physics::plant::integrator::Settings { max_rhs_per_ms: (spent / 2).max(7), ..settings };
    let limiter = match advance(plant, &mut y, &inputs, DT, &tight, &mut stepper) {
        Err(stewart::physics::plant::PlantError::WorkBudget { limiter, .. }) => limiter,
        _ => "-".to_string(),
    };
    per_step.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let at = |q: f64| per_step[((q * per_step.len() as f64).ceil() as usize).clamp(1, per_step.len()) - 1];
    (counts, Spread { median: at(0.5), p9999: at(0.9999), max: spent, at: t, limiter })
}

/// Right-hand sides per 1 ms step: median, p99.99, max, when the max was and the
/// component whose error estimate held its sub-steps down.
struct Spread {
    median: f64,
    p9999: f64,
    max: u64,
    at: f64,
    limiter: String,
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
            panic!("unknown scenario {name}; one of {:?}", Scenario::ALL.map(Scenario::name))
        });
        let driver = Driver::new(scenario, &plant);
        let n = args.get(1).map(|a| a.parse().expect("a number of ms")).unwrap_or(scenario.window().1);
        assert!(n <= scenario.window().1, "at most {} ms", scenario.window().1);
        let seconds = run_fmu(&driver, n);
        println!("{}: {:.3} µs per simulated ms (one run, {n} ms after {} ms warm-up)", scenario.name(), seconds / n as f64 * 1e6, scenario.window().0);
        return;
    }
    let repeats = 9;
    let mode = if common::fixed_mode() { "real-time mode (integrator = 1)" } else { "adaptive mode" };
    println!("plant, {mode}, 1 ms doStep through the FMI instance; medians of {repeats} runs (wall clock: depends on machine load)");
    println!("| scenario | µs per simulated ms | real-time factor | RHS per ms | rejected per s | sub-steps per ms | 13-body terms per ms | RHS per step: median / p99.99 / max | costliest step at, held down by |");
    println!("|---|---|---|---|---|---|---|---|---|");
    for scenario in Scenario::ALL {
        let driver = Driver::new(scenario, &plant);
        let steps = scenario.window().1;
        let n = steps as f64;
        let times: Vec<f64> = (0..repeats).map(|_| run_fmu(&driver, steps) / n).collect();
        let per_ms = median(times);
        let ((rhs, rejected, accepted, terms), spread) = run_counts(scenario, &plant, &driver);
        println!(
            "| {} | {:.2} | {:.0}× | {:.2} | {:.1} | {:.2} | {:.2} | {} / {} / {} | {:.3} s, {} |",
            scenario.describe(),
            per_ms * 1e6,
            DT / per_ms,
            rhs as f64 / n,
            rejected as f64 / (n * DT),
            accepted as f64 / n,
            terms as f64 / n,
            spread.median,
            spread.p9999,
            spread.max,
            spread.at,
            spread.limiter
        );
    }
}
