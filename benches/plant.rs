//! Plant benchmarks (not timed tests): one 13-body forward-dynamics evaluation, one plant
//! right-hand side (cheap: 13-body terms frozen; full), and one 1 ms `doStep` through the
//! FMI `Instance` in each scenario of issue 14 (`benches/common`: the roll test under a
//! proportional loop, open-loop sines, the valves slammed into the end stops, force
//! mode), averaged over the scenario's measured window, so friction reversals, end-stop
//! contact and rejected sub-steps are in the median as they come.

mod common;

use std::hint::black_box;
use std::time::{Duration, Instant};

use common::{Driver, FmuRun, Scenario};
use criterion::{criterion_group, criterion_main, Criterion};
use nalgebra::Vector6;
use stewart::physics::mechanics::PoseState;
use num_dual::DualSVec64;
use stewart::physics::plant::{Inputs, InputsIn, Plant, PlantParams};

fn mechanics(c: &mut Criterion) {
    let plant = Plant::new(&PlantParams::default()).unwrap();
    let pose = PoseState::from_pose(&Vector6::new(0.01, -0.02, 0.03, 0.05, -0.03, 0.04)).unwrap();
    let twist = Vector6::new(0.1, -0.05, 0.08, 0.3, -0.2, 0.25);
    let forces = [900.0, 1100.0, 950.0, 1000.0, 1050.0, 980.0];
    c.bench_function("mechanics forward_dynamics (IK + 13-body M, C, G + Cholesky)", |b| {
        b.iter(|| plant.mechanics.forward_dynamics(black_box(&pose), black_box(&twist), &forces, &Vector6::zeros()).unwrap())
    });
    let mut state = plant.holding_state(&pose, &Vector6::zeros()).unwrap();
    state.twist = twist;
    let y = state.to_flat();
    let inputs = Inputs::hydraulic([1.0, -2.0, 0.5, 3.0, -1.0, 2.0]);
    let terms = plant.mechanics_terms_at(&y).unwrap();
    c.bench_function("plant RHS, cheap (IK + 6 legs, 13-body terms frozen)", |b| {
        b.iter(|| plant.derivative(black_box(&y), &inputs, Some(&terms)).unwrap())
    });
    c.bench_function("plant RHS, full (IK + 6 legs + 13-body terms)", |b| {
        b.iter(|| plant.derivative(black_box(&y), &inputs, None).unwrap())
    });
    c.bench_function("13-body terms (M^-1, G - C qdot)", |b| b.iter(|| plant.mechanics_terms_at(black_box(&y)).unwrap()));
    // The exact directional derivative of all 37 rates and the outputs for one seed (one
    // Dual64 pass of the scalar reference path), against the RHS above and that path in f64.
    let seed: [f64; 37] = std::array::from_fn(|k| 1.0 / (1.0 + k as f64));
    c.bench_function("plant directional derivative, one seed (Dual64, rates + outputs)", |b| {
        b.iter(|| plant.directional_derivative(black_box(&y), &inputs, black_box(&seed), &[0.1; 6], &[0.0; 6], &Vector6::zeros()).unwrap())
    });
    // Eight seeds in one pass (DualSVec64<8>): the Jacobian's cost per seed in bulk.
    let y8: [DualSVec64<8>; 37] = std::array::from_fn(|k| DualSVec64::from_re(y[k]).derivative(k % 8));
    c.bench_function("plant directional derivatives, eight seeds in one pass (DualSVec64<8>)", |b| {
        b.iter(|| plant.evaluate_in(black_box(&y8), &InputsIn::constant(&inputs)).unwrap())
    });
    c.bench_function("plant RHS, scalar reference path in f64 (evaluate_in)", |b| {
        b.iter(|| plant.evaluate_in(black_box(&y), &InputsIn::constant(&inputs)).unwrap())
    });
}

fn do_step(c: &mut Criterion) {
    let plant = Plant::new(&PlantParams::default()).unwrap();
    for scenario in Scenario::ALL {
        let driver = Driver::new(scenario, &plant);
        let mut run = FmuRun::warmed_up(&driver);
        // Only the scenario's measured window is timed: past it, a fresh instance is
        // warmed up untimed (without the restart, the slam and force averages would be
        // those of a platform pressed into its stops for minutes).
        c.bench_function(&format!("doStep 1 ms, {}", scenario.describe()), |b| {
            b.iter_custom(|iters| {
                let mut timed = Duration::ZERO;
                let mut start = Instant::now();
                for _ in 0..iters {
                    if run.done() {
                        timed += start.elapsed();
                        run = FmuRun::warmed_up(&driver);
                        start = Instant::now();
                    }
                    run.step();
                }
                timed + start.elapsed()
            })
        });
    }
}

criterion_group!(benches, mechanics, do_step);
criterion_main!(benches);
