//! The real-time mode against the adaptive mode (its reference) in the scenarios of the
//! latency benchmark (`benches/common`, `benches/latency/host.c`), shortened: the P loop on
//! sinusoids and square steps at two gains (with a slam), open-loop drifts into the stops,
//! large forces in force mode, the valves slammed out.

use super::super::super::{leg_state, Flat, Inputs, Plant, PlantParams};
use super::super::{advance, Settings, Stepper, DEFAULT_FIXED_STEP};
use crate::physics::mechanics::PoseState;
use nalgebra::Vector6;
use std::f64::consts::TAU;

#[derive(Clone, Copy, Debug)]
enum Drive {
    /// `u = K (l_ref − l)` clamped to ±10 V; `l_ref` = 6 mm sinusoids at 0.7–2.3 Hz plus
    /// ±4 mm square steps every 2.5 s (here every 0.5 s, to have steps in a short run);
    /// `slam`: the valves at ±10 V (alternating legs) from 1.0 to 1.5 s.
    Loop { gain: f64, slam: bool },
    /// Open loop, 0.3 V sinusoids at 2–5 Hz: the legs drift into their stops.
    Drift,
    /// Force mode, holding forces plus 300 N sinusoids at 2–5 Hz.
    Forces,
    /// Every valve at +10 V.
    SlamOut,
}

struct Run {
    lengths: Vec<[f64; 6]>,
    pressures: Vec<[f64; 12]>,
    rhs: u64,
}

fn run(plant: &Plant, settings: &Settings, drive: Drive, steps: usize) -> Run {
    let home = PoseState::home();
    let mut y: Flat = plant.holding_state(&home, &Vector6::zeros()).unwrap().to_flat();
    let l0 = plant.mechanics.leg_kinematics(&home).unwrap().lengths();
    let holding = plant.mechanics.static_leg_forces(&home).unwrap();
    let mut stepper = Stepper::default();
    let mut out = Run { lengths: vec![], pressures: vec![], rhs: 0 };
    for k in 0..steps {
        let t = k as f64 * 1e-3;
        let l = plant.observe(&y, &Inputs::hydraulic([0.0; 6])).unwrap().lengths;
        let inputs = match drive {
            Drive::Loop { gain, slam } => {
                let square = if (t / 0.5).floor() as i64 % 2 == 0 { 4e-3 } else { -4e-3 };
                let u = std::array::from_fn(|i| {
                    let reference = l0[i] + 6e-3 * (TAU * (0.7 + 0.32 * i as f64) * t + i as f64).sin() + square;
                    if slam && (1.0..1.5).contains(&t) {
                        if i % 2 == 0 { 10.0 } else { -10.0 }
                    } else {
                        (gain * (reference - l[i])).clamp(-10.0, 10.0)
                    }
                });
                Inputs::hydraulic(u)
            }
            Drive::Drift => Inputs::hydraulic(std::array::from_fn(|i| 0.3 * (TAU * (2.0 + 0.6 * i as f64) * t + i as f64).sin())),
            Drive::Forces => Inputs::force(std::array::from_fn(|i| holding[i] + 300.0 * (TAU * (2.0 + 0.6 * i as f64) * t + i as f64).sin())),
            Drive::SlamOut => Inputs::hydraulic([10.0; 6]),
        };
        advance(plant, &mut y, &inputs, 1e-3, settings, &mut stepper).unwrap();
        out.lengths.push(plant.observe(&y, &inputs).unwrap().lengths);
        out.pressures.push(std::array::from_fn(|j| {
            let leg = leg_state(&y, j % 6);
            [leg.p_a, leg.p_b][j / 6]
        }));
    }
    out.rhs = stepper.stats.rhs;
    out
}

/// Worst leg-length error (m) and worst pressure error relative to `p_s`.
fn errors(a: &Run, b: &Run, p_s: f64) -> (f64, f64) {
    let dl = a.lengths.iter().zip(&b.lengths).flat_map(|(x, y)| (0..6).map(move |i| (x[i] - y[i]).abs())).fold(0.0, f64::max);
    let dp = a.pressures.iter().zip(&b.pressures).flat_map(|(x, y)| (0..12).map(move |i| (x[i] - y[i]).abs())).fold(0.0, f64::max);
    (dl, dp / p_s)
}

#[test]
fn the_real_time_mode_costs_the_same_every_step_and_meets_10_um_and_1_percent_of_p_s_in_the_loop_and_the_drift() {
    let plant = Plant::new(&PlantParams::default()).unwrap();
    let p_s = plant.leg.valve.p_s;
    let adaptive = Settings::default();
    let steps = 2000;
    let mut failures = vec![];
    // Whether the default step meets 10 µm / 1 % of p_s there. Not yet where a leg hits
    // its stop at speed (the slams: the impact needs shorter steps, 0.25 ms for the
    // slam's length) or where the force-driven platform has no feedback (large forces:
    // trajectories that differ by a step's error drift apart); the test prints those.
    for (drive, bounded) in [
        (Drive::Loop { gain: 100.0, slam: false }, true),
        (Drive::Loop { gain: 400.0, slam: true }, false),
        (Drive::Drift, true),
        (Drive::Forces, false),
        (Drive::SlamOut, false),
    ] {
        let reference = run(&plant, &adaptive, drive, steps);
        // How far the reference itself is from converged: the adaptive mode at a 100×
        // tighter tolerance. Where the two differ by as much as the fixed mode does, the
        // fixed mode's "error" is the reference's own.
        let tight = run(&plant, &Settings { tolerance: adaptive.tolerance * 1e-2, ..adaptive }, drive, steps);
        let (dl, dp) = errors(&reference, &tight, p_s);
        println!("{drive:?}, adaptive at its tolerance against 1/100 of it: max |Δl| {dl:.2e} m, max |Δp|/p_s {dp:.2e}");
        // Converged wherever feedback or the stops hold the platform, so there the errors
        // below are the fixed mode's own; not with open-loop forces, where two adaptive
        // runs drift ≈ 0.7 mm apart over 2 s (no sample-by-sample target can hold there).
        if !matches!(drive, Drive::Forces) {
            assert!(dl < 1e-6 && dp < 1e-3, "{drive:?}: the reference is not converged ({dl:e} m, {dp:e} of p_s)");
        }
        for h in [1e-3, DEFAULT_FIXED_STEP, 0.25e-3] {
            let fixed = run(&plant, &Settings { fixed_step: Some(h), ..adaptive }, drive, steps);
            let (dl, dp) = errors(&fixed, &reference, p_s);
            let (dl_tight, dp_tight) = errors(&fixed, &tight, p_s);
            println!("{drive:?}, h = {h:e} against the tight reference: max |Δl| {dl_tight:.2e} m, max |Δp|/p_s {dp_tight:.2e}");
            println!(
                "{drive:?}, h = {h:e}: max |Δl| {dl:.2e} m, max |Δp|/p_s {dp:.2e}; RHS/ms fixed {:.2}, adaptive {:.2}",
                fixed.rhs as f64 / steps as f64,
                reference.rhs as f64 / steps as f64
            );
            // The cost is the method's, not the motion's: 4 per sub-step (plus the first
            // step's first stage).
            let sub_steps = (1e-3 / h).round() as u64;
            assert_eq!(fixed.rhs, 4 * sub_steps * steps as u64 + 1, "{drive:?}");
            if bounded && h == DEFAULT_FIXED_STEP && (dl >= 10e-6 || dp >= 0.01) {
                failures.push(format!("{drive:?}, h = {h}: length error {dl:e} m, pressure error {dp:e} of p_s"));
            }
        }
        let moved = reference.lengths.iter().map(|l| (l[0] - reference.lengths[0][0]).abs()).fold(0.0, f64::max);
        assert!(moved > 2e-3, "{drive:?}: leg 1 moved only {moved} m");
    }
    assert!(failures.is_empty(), "{failures:#?}");
}
