//! Shared by the plant tests that compare an FMU's outputs with the physics run directly
//! (`plant_fmu.rs`: the packaged library through the `fmi` crate; `plant_model.rs`: the
//! model in-process, so `cargo mutants` sees it without packaging).

use nalgebra::Vector6;
use stewart::physics::mechanics::{pose_dot, PoseState};
use stewart::physics::plant::integrator::{advance, macro_steps, Settings, Stepper};
use stewart::physics::plant::{Inputs, Plant, PlantParams, PlantState};

/// Outputs of one sample, in the order of [`OUTPUTS`].
pub type Sample = [[f64; 6]; 8];
pub const OUTPUTS: [&str; 8] = ["length", "length_dot", "pA", "pB", "force", "pose", "pose_dot", "spool"];

/// The commands both comparisons use: constant, and sinusoidal per leg (V).
pub fn constant(_: f64) -> [f64; 6] {
    [0.6, -0.4, 0.8, -0.2, 0.5, -0.7]
}

pub fn sinusoidal(t: f64) -> [f64; 6] {
    std::array::from_fn(|i| (1.0 + 0.2 * i as f64) * (2.0 * std::f64::consts::PI * 4.0 * t + 0.9 * i as f64).sin())
}

/// The physics run directly, as the FMU's doStep does it (macro steps of at most 1 ms),
/// from the holding state at home; the outputs after each communication step.
pub fn direct(command: &dyn Fn(f64) -> [f64; 6], steps: usize, h: f64) -> Vec<Sample> {
    direct_with(Settings::default(), command, steps, h)
}

/// [`direct`] with other integrator settings (the FMU's `tolerance` and `macro_step`).
pub fn direct_with(settings: Settings, command: &dyn Fn(f64) -> [f64; 6], steps: usize, h: f64) -> Vec<Sample> {
    let plant = Plant::new(&PlantParams::default()).unwrap();
    let mut y = plant.holding_state(&PoseState::home(), &Vector6::zeros()).unwrap().to_flat();
    let mut stepper = Stepper::default();
    let mut out = Vec::new();
    for k in 0..steps {
        let u = command(k as f64 * h);
        let inputs = Inputs::hydraulic(u);
        let n = macro_steps(h, settings.macro_step);
        for _ in 0..n {
            advance(&plant, &mut y, &inputs, h / n as f64, &settings, &mut stepper).unwrap();
        }
        let obs = plant.observe(&y, &inputs).unwrap();
        let s = PlantState::from_flat(&y).unwrap();
        out.push([
            obs.lengths,
            obs.length_rates,
            s.legs.map(|leg| leg.p_a),
            s.legs.map(|leg| leg.p_b),
            obs.forces,
            s.pose.pose().into(),
            pose_dot(&s.pose, &s.twist).unwrap().into(),
            s.legs.map(|leg| leg.x_v / plant.leg.valve.xv_max),
        ]);
    }
    out
}

/// Every output of every step equal to rounding; and the run really moved the legs.
pub fn assert_same(direct: &[Sample], fmu: &[Sample]) {
    assert_eq!(direct.len(), fmu.len());
    let last = direct.len() - 1;
    let moved = (0..6).map(|i| (direct[last][0][i] - direct[0][0][i]).abs()).fold(0.0, f64::max);
    assert!(moved > 1e-3, "legs moved only {moved} m");
    for (k, (x, y)) in direct.iter().zip(fmu).enumerate() {
        for (q, name) in OUTPUTS.iter().enumerate() {
            for i in 0..6 {
                let tol = 1e-12 * x[q][i].abs().max(1.0);
                assert!((x[q][i] - y[q][i]).abs() <= tol, "step {k} {name}[{}]: physics {} vs FMU {}", i + 1, x[q][i], y[q][i]);
            }
        }
    }
}
