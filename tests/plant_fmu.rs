//! The packaged StewartPlatform FMU, loaded by a Rust master (the `fmi` crate), follows the
//! same trajectory as the plant's physics run directly (issue 10, item 2): from the same
//! holding state at home, under the same constant and sinusoidal valve commands held over
//! each communication step, every output equals the direct run's. Both use the same
//! integrator, so they agree to rounding; a difference would be the FMU layer's (a
//! wrong state copy, a missed input, an output mapped to the wrong quantity).
//! Needs `target/fmu/StewartPlatform.fmu` (`bash scripts/setup.sh`).

use std::path::PathBuf;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiImport;
use nalgebra::Vector6;
use stewart::physics::mechanics::{pose_dot, PoseState};
use stewart::physics::plant::integrator::{advance, macro_steps, Settings, Stepper};
use stewart::physics::plant::{Inputs, Plant, PlantParams, PlantState, LEGS};

fn packaged(id: &str) -> PathBuf {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/fmu").join(format!("{id}.fmu"));
    assert!(path.exists(), "{} is missing: run `bash scripts/setup.sh` first", path.display());
    path
}

fn vrs(import: &Fmi2Import, base: &str) -> Vec<u32> {
    (1..=6)
        .map(|k| {
            let name = format!("{base}[{k}]");
            import
                .model_description()
                .model_variables
                .variables
                .iter()
                .find(|v| v.name == name)
                .unwrap_or_else(|| panic!("{name} is not in the model description"))
                .value_reference
        })
        .collect()
}

/// Outputs of one sample: length, length_dot, pA, pB, force, pose, pose_dot.
type Sample = [[f64; 6]; 7];
const OUTPUTS: [&str; 7] = ["length", "length_dot", "pA", "pB", "force", "pose", "pose_dot"];

/// The physics run directly, as the FMU's doStep does it: macro steps of at most 1 ms.
fn direct(command: &dyn Fn(f64) -> [f64; 6], steps: usize, h: f64) -> Vec<Sample> {
    let plant = Plant::new(&PlantParams::default()).unwrap();
    let mut y = plant.holding_state(&PoseState::home(), &Vector6::zeros()).unwrap().to_flat();
    let settings = Settings::default();
    let mut stepper = Stepper::default();
    let mut out = Vec::new();
    let sample = |y: &[f64; 37], u: [f64; 6]| -> Sample {
        let obs = plant.observe(y, &Inputs::hydraulic(u)).unwrap();
        let s = PlantState::from_flat(y).unwrap();
        let rates = pose_dot(&s.pose, &s.twist).unwrap();
        [
            obs.lengths,
            obs.length_rates,
            std::array::from_fn(|i| y[LEGS + 4 * i + 2]),
            std::array::from_fn(|i| y[LEGS + 4 * i + 3]),
            obs.forces,
            s.pose.pose().into(),
            rates.into(),
        ]
    };
    for k in 0..steps {
        let u = command(k as f64 * h);
        let n = macro_steps(h, settings.macro_step);
        for _ in 0..n {
            advance(&plant, &mut y, &Inputs::hydraulic(u), h / n as f64, &settings, &mut stepper).unwrap();
        }
        out.push(sample(&y, u));
    }
    out
}

fn through_the_fmu(command: &dyn Fn(f64) -> [f64; 6], steps: usize, h: f64) -> Vec<Sample> {
    let import: Fmi2Import = fmi::import::from_path(packaged("StewartPlatform")).expect("the FMU loads");
    let mut fmu = import.instantiate_cs("platform", false, true).expect("instantiates");
    let u_vrs = vrs(&import, "u");
    let out_vrs: Vec<Vec<u32>> = OUTPUTS.iter().map(|n| vrs(&import, n)).collect();
    fmu.setup_experiment(None, 0.0, None).expect("setup");
    Common::enter_initialization_mode(&mut fmu).expect("enter init");
    Common::exit_initialization_mode(&mut fmu).expect("exit init");
    let mut out = Vec::new();
    for k in 0..steps {
        let t = k as f64 * h;
        fmu.set_real(&u_vrs, &command(t)).expect("u is accepted");
        fmu.do_step(t, h, true).expect("step");
        let mut s: Sample = [[0.0; 6]; 7];
        for (row, v) in s.iter_mut().zip(&out_vrs) {
            fmu.get_real(v, row).expect("outputs");
        }
        out.push(s);
    }
    out
}

fn compare(command: &dyn Fn(f64) -> [f64; 6], steps: usize, h: f64) {
    let (a, b) = (direct(command, steps, h), through_the_fmu(command, steps, h));
    // The run must really move the platform, else equality proves little.
    let moved = (0..6).map(|i| (a[steps - 1][0][i] - a[0][0][i]).abs()).fold(0.0, f64::max);
    assert!(moved > 1e-3, "legs moved only {moved} m");
    for (k, (x, y)) in a.iter().zip(&b).enumerate() {
        for (q, name) in OUTPUTS.iter().enumerate() {
            for i in 0..6 {
                let tol = 1e-12 * x[q][i].abs().max(1.0);
                assert!(
                    (x[q][i] - y[q][i]).abs() <= tol,
                    "step {k} {name}[{}]: physics {} vs FMU {}",
                    i + 1,
                    x[q][i],
                    y[q][i]
                );
            }
        }
    }
}

#[test]
fn the_fmu_follows_the_physics_under_a_constant_command() {
    compare(&|_| [0.6, -0.4, 0.8, -0.2, 0.5, -0.7], 300, 1e-3);
}

#[test]
fn the_fmu_follows_the_physics_under_a_sinusoidal_command_and_a_coarse_step() {
    let u = |t: f64| std::array::from_fn(|i| (1.0 + 0.2 * i as f64) * (2.0 * std::f64::consts::PI * 4.0 * t + 0.9 * i as f64).sin());
    compare(&u, 300, 1e-3);
    // A 5 ms communication step: the FMU splits it into 1 ms macro steps as the direct run does.
    compare(&u, 60, 5e-3);
}
