//! The integrator's run-time dispatched path (`advance`: AVX2 where the CPU has it)
//! against its baseline path (`advance_baseline`: SSE2 on x86-64) in the hydraulic
//! scenarios of issue 14, at the physics level (`advance` at 1 ms steps, no FMI layer).
//! Both run alternately in one process, so machine load hits both alike; per path the
//! median and the fastest of the rounds (on a loaded machine the fastest is the steadier
//! figure: load only adds time).
//!
//! ```sh
//! cargo bench --bench vector_paths             # µs per simulated ms, both paths
//! ```

use std::f64::consts::TAU;
use std::hint::black_box;
use std::time::Instant;

use nalgebra::Vector6;
use stewart::physics::mechanics::PoseState;
use stewart::physics::plant::integrator::{advance, advance_baseline, vector_path, Settings, Stepper};
use stewart::physics::plant::{Flat, Inputs, Plant, PlantError, PlantParams};
use stewart::signals::FadedSinusoid;

type Advance = fn(&Plant, &mut Flat, &Inputs, f64, &Settings, &mut Stepper) -> Result<(), PlantError>;

const DT: f64 = 1e-3;
const ROUNDS: usize = 15;

/// The hydraulic scenarios of benches/scenarios.rs: roll test (P loop, measured after
/// its 0.6 s fade-in), open-loop sines on all legs, every valve slammed open.
#[derive(Clone, Copy, PartialEq)]
enum Scenario {
    Roll,
    Sines,
    Slam,
}

impl Scenario {
    fn describe(self) -> &'static str {
        match self {
            Scenario::Roll => "roll test, closed loop (P, 100 V/m)",
            Scenario::Sines => "open-loop sines 2-5 Hz, all legs",
            Scenario::Slam => "all valves +u_max into the end stops",
        }
    }

    /// Steps before the measured window and measured steps.
    fn window(self) -> (usize, usize) {
        match self {
            Scenario::Roll => (600, 2000),
            Scenario::Sines => (0, 2000),
            Scenario::Slam => (0, 1500),
        }
    }
}

/// Seconds per simulated ms over the measured window, and the final state (to check that
/// both paths integrated alike).
fn run(scenario: Scenario, plant: &Plant, advance: Advance) -> (f64, Flat) {
    let roll = FadedSinusoid { amplitude: 5f64.to_radians(), frequency: 1.5, phase: 0.0, offset: 0.0, ramp_time: 0.5 };
    let settings = Settings::default();
    let mut y = plant.holding_state(&PoseState::home(), &Vector6::zeros()).unwrap().to_flat();
    let mut stepper = Stepper::default();
    let (warm, n) = scenario.window();
    // The roll test's references before the clock starts (not the integrator's cost).
    let references: Vec<[f64; 6]> = (0..warm + n)
        .map(|k| match scenario {
            Scenario::Roll => {
                let pose = PoseState::from_pose(&Vector6::new(0.0, 0.0, 0.0, roll.sample(k as f64 * DT).value, 0.0, 0.0)).unwrap();
                plant.mechanics.leg_kinematics(&pose).unwrap().lengths()
            }
            _ => [0.0; 6],
        })
        .collect();
    let mut start = Instant::now();
    for k in 0..warm + n {
        if k == warm {
            start = Instant::now();
        }
        let t = k as f64 * DT;
        let u: [f64; 6] = match scenario {
            Scenario::Roll => {
                let l = plant.observe(&y, &Inputs::hydraulic([0.0; 6])).unwrap().lengths;
                std::array::from_fn(|i| 100.0 * (references[k][i] - l[i]))
            }
            Scenario::Sines => std::array::from_fn(|i| 2.0 * (TAU * (2.0 + 0.6 * i as f64) * t + i as f64).sin()),
            Scenario::Slam => [10.0; 6],
        };
        advance(plant, &mut y, &Inputs::hydraulic(u), DT, &settings, &mut stepper).unwrap();
    }
    (start.elapsed().as_secs_f64() / n as f64, black_box(y))
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    v[v.len() / 2]
}

fn main() {
    let plant = Plant::new(&PlantParams::default()).unwrap();
    let path = vector_path();
    println!("plant integration alone (advance at 1 ms steps), {ROUNDS} alternating runs; dispatched path: {path}");
    println!("| scenario | baseline (SSE2) µs per simulated ms: median, fastest | {path}: median, fastest | speed-up: medians, fastest |");
    println!("|---|---|---|---|");
    for scenario in [Scenario::Roll, Scenario::Sines, Scenario::Slam] {
        let (mut base, mut wide) = (vec![], vec![]);
        for _ in 0..ROUNDS {
            let (b, yb) = run(scenario, &plant, advance_baseline);
            let (w, yw) = run(scenario, &plant, advance);
            assert!(yb.iter().zip(&yw).all(|(a, b)| a.to_bits() == b.to_bits()), "the paths integrated differently");
            base.push(b * 1e6);
            wide.push(w * 1e6);
        }
        let fastest = |v: &[f64]| v.iter().fold(f64::INFINITY, |a, &b| a.min(b));
        let (mb, mw, fb, fw) = (median(base.clone()), median(wide.clone()), fastest(&base), fastest(&wide));
        println!("| {} | {mb:.2}, {fb:.2} | {mw:.2}, {fw:.2} | {:.2}×, {:.2}× |", scenario.describe(), mb / mw, fb / fw);
    }
}
