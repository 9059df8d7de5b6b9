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

/// The error norm is the largest weighted component (any NaN makes it NaN), and the
/// component named for it is the first largest (the first NaN): what the step control and
/// the messages of `StepTooSmall` / `WorkBudget` see.
#[test]
fn the_error_norm_is_the_largest_weighted_component_and_names_it() {
    use super::{error_norm, worst_component, N_STATE};
    let weights: Flat = std::array::from_fn(|i| 1.0 + i as f64);
    let mut err: Flat = std::array::from_fn(|i| if i % 2 == 0 { 1e-3 } else { -2e-3 } / (1.0 + i as f64));
    // Component 36 (the remainder lane) and 17 tie at the maximum: 17 is named.
    err[17] = -0.5 / weights[17];
    err[36] = 0.5 / weights[36];
    assert_eq!(error_norm(&err, &weights), 0.5);
    assert_eq!(worst_component(&err, &weights), 17);
    err[36] = 0.7 / weights[36];
    assert_eq!(error_norm(&err, &weights), 0.7);
    assert_eq!(worst_component(&err, &weights), 36);
    // A NaN anywhere (here before and after the maximum) rejects the step: the norm is NaN.
    err[30] = f64::NAN;
    err[3] = f64::NAN;
    assert!(error_norm(&err, &weights).is_nan());
    assert_eq!(worst_component(&err, &weights), 3);
    // An infinite component is the maximum.
    let mut err = [0.0; N_STATE];
    assert_eq!((error_norm(&err, &weights), worst_component(&err, &weights)), (0.0, 0));
    err[9] = f64::NEG_INFINITY;
    assert_eq!((error_norm(&err, &weights), worst_component(&err, &weights)), (f64::INFINITY, 9));
}

/// The one pass over state and rate after an evaluation names the first non-finite state
/// entry before any rate entry, the first non-finite rate entry otherwise, and lets an
/// overflowing sum of finite entries pass.
#[test]
fn the_finiteness_check_names_a_state_before_a_rate() {
    use super::super::{check_state_and_rate, PlantError, N_STATE};
    let name = |r: Result<(), PlantError>| match r {
        Err(PlantError::NonFinite { quantity }) => quantity,
        other => panic!("{other:?}"),
    };
    let (mut y, mut dy) = ([1.0; N_STATE], [2.0; N_STATE]);
    assert_eq!(check_state_and_rate(&y, &dy), Ok(()));
    y.iter_mut().for_each(|v| *v = f64::MAX);
    dy.iter_mut().for_each(|v| *v = f64::MAX);
    assert_eq!(check_state_and_rate(&y, &dy), Ok(()), "an overflow of finite numbers is not an error");
    let (mut y, mut dy) = ([1.0; N_STATE], [2.0; N_STATE]);
    dy[36] = f64::INFINITY;
    assert_eq!(name(check_state_and_rate(&y, &dy)), "rate of leg 6 pressure pB");
    y[20] = f64::NAN;
    y[34] = f64::INFINITY;
    assert_eq!(name(check_state_and_rate(&y, &dy)), "leg 2 pressure pB");
}

/// `Plant::derivative` at a state with a NaN entry names that entry, whatever the
/// evaluation ran into with it (here a NaN quaternion, which the pose refuses).
#[test]
fn a_derivative_at_a_non_finite_state_names_the_state_entry() {
    use super::super::{component_name, PlantError, QUATERNION};
    let plant = Plant::new(&PlantParams::default()).unwrap();
    let y0 = plant.holding_state(&PoseState::home(), &Vector6::zeros()).unwrap().to_flat();
    let terms = plant.mechanics_terms_at(&y0).unwrap();
    for (k, terms) in [(QUATERNION.start + 1, Some(&terms)), (QUATERNION.start + 1, None), (30, Some(&terms)), (30, None)] {
        let mut y = y0;
        y[k] = f64::NAN;
        let expected = PlantError::NonFinite { quantity: component_name(k) };
        assert_eq!(plant.derivative(&y, &Inputs::hydraulic([0.0; 6]), terms), Err(expected));
    }
}
