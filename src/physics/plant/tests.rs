//! Whole-plant tests: the integrator's convergence and accuracy, statics, the heave mode,
//! energy in force mode, communication-step independence.

use super::integrator::{advance, fixed_steps, Settings, Stats, Stepper};
use super::*;
use crate::signals::FadedSinusoid;
use nalgebra::Vector3;

fn plant_with(f: impl FnOnce(&mut PlantParams)) -> Plant {
    let mut p = PlantParams::default();
    f(&mut p);
    Plant::new(&p).unwrap()
}

fn home_state(plant: &Plant) -> Flat {
    plant.holding_state(&PoseState::home(), &Vector6::zeros()).unwrap().to_flat()
}

/// The paper's roll test (5°, 1.5 Hz, faded in over 0.5 s) driven by a proportional loop
/// in leg space, `u = K (l_d − l)`, sampled every 1 ms from the reference's inverse
/// kinematics. Returns the per-sample lengths and pressures, and the work done.
struct Run {
    lengths: Vec<[f64; 6]>,
    pressures: Vec<[f64; 12]>,
    stats: Stats,
    final_state: Flat,
}

/// V/m. A hydraulic servo with a lightly damped oil-column mode (ζ_h ≈ 0.02 at 380 rad/s)
/// tolerates a velocity gain K k_q/A1 of only ≈ 2 ζ_h ω_h ≈ 15 1/s; 100 V/m gives 7.4 1/s.
const ROLL_GAIN: f64 = 100.0;

fn roll_run(plant: &Plant, settings: &Settings, duration: f64) -> Run {
    let roll = FadedSinusoid { amplitude: 5f64.to_radians(), frequency: 1.5, phase: 0.0, offset: 0.0, ramp_time: 0.5 };
    let dt = 1e-3;
    let mut y = home_state(plant);
    let mut stepper = Stepper::default();
    let n = (duration / dt).round() as usize;
    let mut run = Run { lengths: vec![], pressures: vec![], stats: Stats::default(), final_state: y };
    for k in 0..n {
        let t = k as f64 * dt;
        let reference = PoseState::from_pose(&Vector6::new(0.0, 0.0, 0.0, roll.sample(t).value, 0.0, 0.0)).unwrap();
        let l_d = plant.mechanics.leg_kinematics(&reference).unwrap().lengths();
        let l = plant.observe(&y, &Inputs::hydraulic([0.0; 6])).unwrap().lengths;
        let u = std::array::from_fn(|i| ROLL_GAIN * (l_d[i] - l[i]));
        advance(plant, &mut y, &Inputs::hydraulic(u), dt, settings, &mut stepper).unwrap();
        let obs = plant.observe(&y, &Inputs::hydraulic(u)).unwrap();
        run.lengths.push(obs.lengths);
        run.pressures.push(std::array::from_fn(|j| y[LEGS + 4 * (j % 6) + 2 + j / 6]));
    }
    run.stats = stepper.stats;
    run.final_state = y;
    run
}

/// Worst length error (m) and worst relative pressure error over all samples.
fn compare(a: &Run, b: &Run) -> (f64, f64) {
    let mut dl: f64 = 0.0;
    let mut dp: f64 = 0.0;
    for (la, lb) in a.lengths.iter().zip(&b.lengths) {
        for i in 0..6 {
            dl = dl.max((la[i] - lb[i]).abs());
        }
    }
    for (pa, pb) in a.pressures.iter().zip(&b.pressures) {
        for j in 0..12 {
            dp = dp.max((pa[j] - pb[j]).abs() / pb[j].abs().max(1e5));
        }
    }
    (dl, dp)
}

fn reference_settings() -> Settings {
    Settings { tolerance: 1e-10, multirate: false, ..Settings::default() }
}

#[test]
fn roll_test_meets_1um_and_0_1_percent_against_a_1000x_tighter_full_rate_reference() {
    let plant = plant_with(|_| {});
    let duration = 2.0;
    let reference = roll_run(&plant, &reference_settings(), duration);
    let fast = roll_run(&plant, &Settings::default(), duration);
    let (dl, dp) = compare(&fast, &reference);
    // The platform actually rolls: peak leg excursion a few cm.
    let excursion = reference.lengths.iter().map(|l| (l[0] - plant.mechanics.geometry.l0).abs()).fold(0.0, f64::max);
    println!(
        "roll test 2 s: max |Δl| = {dl:.3e} m, max |Δp|/p = {dp:.3e}; default: {:?}; reference: {:?}; leg 1 excursion {excursion:.4} m",
        fast.stats, reference.stats
    );
    assert!(excursion > 0.02, "the roll test did not move the legs ({excursion} m)");
    assert!(dl < 1e-6, "leg length error {dl:e} m exceeds 1 µm");
    assert!(dp < 1e-3, "pressure error {dp:e} exceeds 0.1 %");
}

#[test]
fn convergence_study_error_vs_tolerance_and_cost() {
    let plant = plant_with(|_| {});
    let duration = 1.0;
    let reference = roll_run(&plant, &reference_settings(), duration);
    println!("tolerance  multirate  max|Δl| (m)  max|Δp|/p  RHS/ms  terms/ms  steps/ms  rejected");
    let mut errors = vec![];
    for tol in [1e-5, 1e-6, 1e-7, 1e-8] {
        for multirate in [true, false] {
            let s = Settings { tolerance: tol, multirate, ..Settings::default() };
            let run = roll_run(&plant, &s, duration);
            let (dl, dp) = compare(&run, &reference);
            let ms = duration * 1e3;
            println!(
                "{tol:9.0e}  {multirate:9}  {dl:11.3e}  {dp:9.3e}  {:6.2}  {:8.2}  {:8.2}  {}",
                run.stats.rhs as f64 / ms,
                run.stats.mechanics_terms as f64 / ms,
                run.stats.accepted as f64 / ms,
                run.stats.rejected
            );
            if multirate {
                errors.push((tol, dl));
            }
        }
    }
    // Tighter tolerance, smaller error (monotone within a factor 2 of noise).
    for w in errors.windows(2) {
        assert!(w[1].1 < 2.0 * w[0].1, "error did not fall with tolerance: {errors:?}");
    }
}

