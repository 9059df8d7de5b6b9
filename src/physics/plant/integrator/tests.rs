//! The dispatched integrator ([`advance`]: AVX2 where the CPU has it) against the
//! baseline one ([`advance_baseline`]), bit for bit.

use super::super::{Flat, Inputs, Plant, PlantParams};
use super::{advance, advance_baseline, vector_path, Settings, Stepper};
use crate::physics::mechanics::PoseState;
use crate::signals::FadedSinusoid;
use nalgebra::Vector6;
use std::io::Write;

type Advance = fn(&Plant, &mut Flat, &Inputs, f64, &Settings, &mut Stepper) -> Result<(), super::PlantError>;

/// What drives the legs at time `t` from state `y`.
#[derive(Clone, Copy, Debug)]
enum Drive {
    /// The paper's roll test (5°, 1.5 Hz, faded in over 0.5 s) under `u = 100 V/m (l_d − l)`.
    Roll,
    /// Open loop, every leg reversing and crossing the friction band.
    Sines,
    /// Every valve fully open, out: the legs run into their extended end stops.
    SlamOut,
    /// Force mode: the holding forces plus 50 N at 5 Hz.
    Force,
}

/// The state after every 1 ms step, and the integrator's counters at the end.
fn run(plant: &Plant, advance: Advance, drive: Drive, steps: usize) -> (Vec<Flat>, Stepper) {
    let roll = FadedSinusoid { amplitude: 5f64.to_radians(), frequency: 1.5, phase: 0.0, offset: 0.0, ramp_time: 0.5 };
    let mut y = plant.holding_state(&PoseState::home(), &Vector6::zeros()).unwrap().to_flat();
    let holding = plant.mechanics.static_leg_forces(&PoseState::home()).unwrap();
    let mut stepper = Stepper::default();
    let mut states = Vec::with_capacity(steps);
    for k in 0..steps {
        let t = k as f64 * 1e-3;
        let inputs = match drive {
            Drive::Roll => {
                let reference = PoseState::from_pose(&Vector6::new(0.0, 0.0, 0.0, roll.sample(t).value, 0.0, 0.0)).unwrap();
                let l_d = plant.mechanics.leg_kinematics(&reference).unwrap().lengths();
                let l = plant.observe(&y, &Inputs::hydraulic([0.0; 6])).unwrap().lengths;
                Inputs::hydraulic(std::array::from_fn(|i| 100.0 * (l_d[i] - l[i])))
            }
            Drive::Sines => Inputs::hydraulic(std::array::from_fn(|i| 2.0 * (std::f64::consts::TAU * (2.0 + 0.6 * i as f64) * t + i as f64).sin())),
            Drive::SlamOut => Inputs::hydraulic([10.0; 6]),
            Drive::Force => Inputs::force(std::array::from_fn(|i| holding[i] + 50.0 * (std::f64::consts::TAU * 5.0 * t + i as f64).cos())),
        };
        advance(plant, &mut y, &inputs, 1e-3, &Settings::default(), &mut stepper).unwrap();
        states.push(y);
    }
    (states, stepper)
}

#[test]
fn every_vector_unit_integrates_bit_for_bit_alike() {
    let path = vector_path();
    let mut stderr = std::io::stderr(); // not captured: says which path this run compared
    if path == "baseline" {
        writeln!(stderr, "every_vector_unit_integrates_bit_for_bit_alike: SKIPPED, this CPU has no vector unit wider than the baseline").ok();
        return;
    }
    let plant = Plant::new(&PlantParams::default()).unwrap();
    for (drive, steps) in [(Drive::Roll, 800), (Drive::Sines, 300), (Drive::SlamOut, 1000), (Drive::Force, 300)] {
        let (wide, wide_stepper) = run(&plant, advance, drive, steps);
        let (baseline, baseline_stepper) = run(&plant, advance_baseline, drive, steps);
        for (k, (a, b)) in wide.iter().zip(&baseline).enumerate() {
            let differs = a.iter().zip(b).position(|(a, b)| a.to_bits() != b.to_bits());
            assert_eq!(differs, None, "{drive:?}, {path} against baseline: state component differs after {} ms", k + 1);
        }
        assert_eq!(wide_stepper.stats, baseline_stepper.stats, "{drive:?}: the same sub-steps");
        assert_eq!(wide_stepper.step.to_bits(), baseline_stepper.step.to_bits(), "{drive:?}: the same next step");
        // The scenario exercised what it is named for: the legs moved (and the slam
        // reached its stops, where the cushion and the regularized pressures act).
        let lengths: Vec<f64> = wide.iter().map(|y| plant.observe(y, &Inputs::hydraulic([0.0; 6])).unwrap().lengths[0]).collect();
        let span = lengths.iter().fold(f64::NEG_INFINITY, |a, &b| a.max(b)) - lengths.iter().fold(f64::INFINITY, |a, &b| a.min(b));
        assert!(span > 1e-6, "{drive:?}: leg 1 moved only {span:e} m");
        if let Drive::SlamOut = drive {
            let pistons = plant.observe(&wide[steps - 1], &Inputs::hydraulic([10.0; 6])).unwrap().pistons;
            assert!(pistons.iter().all(|&x| x > plant.leg.cylinder.stroke), "slam: not in the end stops: {pistons:?}");
        }
    }
    writeln!(stderr, "every_vector_unit_integrates_bit_for_bit_alike: {path} and baseline agree bit for bit").ok();
}
