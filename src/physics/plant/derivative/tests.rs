//! The plant's exact directional derivatives against Richardson-extrapolated central
//! differences of the `f64` right-hand side, for every seed direction (each state and
//! input), at random operating points and in an end stop; the generic path's values
//! against the production lanes.

use super::*;
use crate::physics::mechanics::test_util::Prng;
use crate::physics::mechanics::PoseState;
use crate::physics::plant::{leg_state, set_leg_state, PlantParams};
use crate::physics::scalar::finite_difference::richardson;

/// Knowns: the 37 states then the six valve commands; unknowns: the 37 rates then the
/// lengths, length rates, pistons and forces (24).
const N_KNOWN: usize = N_STATE + N_LEGS;
const N_UNKNOWN: usize = N_STATE + 4 * N_LEGS;

fn plant() -> Plant {
    Plant::new(&PlantParams::default()).unwrap()
}

fn unknowns<T: Copy>(e: &EvaluatedIn<T>) -> [T; N_UNKNOWN] {
    let mut out = [e.rate[0]; N_UNKNOWN];
    out[..N_STATE].copy_from_slice(&e.rate);
    for (k, part) in [e.lengths, e.length_rates, e.pistons, e.forces].iter().enumerate() {
        out[N_STATE + k * N_LEGS..N_STATE + (k + 1) * N_LEGS].copy_from_slice(part);
    }
    out
}

fn values(plant: &Plant, z: &[f64; N_KNOWN], inputs: &Inputs) -> [f64; N_UNKNOWN] {
    let y: Flat = std::array::from_fn(|k| z[k]);
    let inputs = InputsIn { u: std::array::from_fn(|i| z[N_STATE + i]), ..InputsIn::constant(inputs) };
    unknowns(&plant.evaluate_in(&y, &inputs).unwrap())
}

/// A state off the holding point: random twist, spool positions and velocities,
/// pressures across the working range.
fn random_state(plant: &Plant, rng: &mut Prng, pose: &PoseState) -> Flat {
    let mut y = plant.holding_state(pose, &Vector6::zeros()).unwrap().to_flat();
    let twist = rng.vector6(0.2);
    y[TWIST].copy_from_slice(twist.as_slice());
    let v = &plant.leg.valve;
    for i in 0..N_LEGS {
        let mut s = leg_state(&y, i);
        let r = rng.vector6(1.0);
        s.x_v = 1.05 * v.xv_max * r[0];
        s.v_v = 0.3 * v.xv_max * v.omega * r[1];
        s.p_a = v.p_s * (0.55 + 0.45 * r[2]);
        s.p_b = v.p_s * (0.55 + 0.45 * r[3]);
        set_leg_state(&mut y, i, &s);
    }
    y
}

/// Worst relative error over every seed (each known, scaled by its typical size; the
/// step a fraction `step` of it: the twist rate is a small difference of large forces,
/// so a smaller step loses digits to rounding before it gains any from truncation):
/// entrywise, relative to the entry or, below 1e-3 of its row's largest scaled entry,
/// to that.
fn worst_error(plant: &Plant, y: &Flat, inputs: &Inputs, step: f64) -> f64 {
    let v = &plant.leg.valve;
    let scale = |k: usize| -> f64 {
        if k >= N_STATE {
            return v.u_max;
        }
        match k {
            0..=2 => 0.1,
            3..=6 => 1.0,
            7..=12 => 0.1,
            _ => [v.xv_max, v.xv_max * v.omega, v.p_s, v.p_s][(k - LEGS.start) % LegState::LEN],
        }
    };
    let z: [f64; N_KNOWN] = std::array::from_fn(|k| if k < N_STATE { y[k] } else { inputs.u[k - N_STATE] });
    let mut exact = [[0.0; N_KNOWN]; N_UNKNOWN];
    let mut fd = [[0.0; N_KNOWN]; N_UNKNOWN];
    for j in 0..N_KNOWN {
        let seed: [f64; N_KNOWN] = std::array::from_fn(|k| if k == j { scale(j) } else { 0.0 });
        let dy: Flat = std::array::from_fn(|k| seed[k]);
        let du: [f64; N_LEGS] = std::array::from_fn(|i| seed[N_STATE + i]);
        let e = plant.directional_derivative(y, inputs, &dy, &du, &[0.0; N_LEGS], &Vector6::zeros()).unwrap();
        let column = unknowns(&e).map(|d| d.eps);
        let difference = richardson(|z| values(plant, z, inputs), &z, &seed, step);
        for i in 0..N_UNKNOWN {
            (exact[i][j], fd[i][j]) = (column[i], difference[i]);
        }
    }
    let mut worst: f64 = 0.0;
    for i in 0..N_UNKNOWN {
        let row = exact[i].iter().fold(0.0f64, |s, v| s.max(v.abs()));
        for j in 0..N_KNOWN {
            let err = (exact[i][j] - fd[i][j]).abs() / exact[i][j].abs().max(1e-3 * row).max(f64::MIN_POSITIVE);
            assert!(err <= 1e-6, "∂unknown {i}/∂known {j}: exact {:e}, difference {:e}", exact[i][j], fd[i][j]);
            worst = worst.max(err);
        }
    }
    worst
}

#[test]
fn the_generic_path_computes_the_production_rate_and_observation() {
    let plant = plant();
    let mut rng = Prng::new(41);
    for _ in 0..50 {
        let pose = rng.pose_near_home();
        let y = random_state(&plant, &mut rng, &pose);
        let inputs = Inputs::hydraulic(rng.vector6(8.0).into());
        let production = plant.derivative(&y, &inputs, None).unwrap();
        let observed = plant.observe(&y, &inputs).unwrap();
        let generic = plant.evaluate_in(&y, &InputsIn::constant(&inputs)).unwrap();
        for k in 0..N_STATE {
            let tol = 1e-12 * production[k].abs().max(if k < TWIST.end { 1.0 } else { 1e3 });
            assert!((generic.rate[k] - production[k]).abs() <= tol, "rate {k}: {} vs {}", generic.rate[k], production[k]);
        }
        for i in 0..N_LEGS {
            assert!((generic.forces[i] - observed.forces[i]).abs() <= 1e-9 * observed.forces[i].abs().max(1.0));
            assert!((generic.lengths[i] - observed.lengths[i]).abs() <= 1e-15);
        }
    }
}

#[test]
fn plant_directional_derivatives_match_richardson_differences_at_random_operating_points() {
    let plant = plant();
    let mut rng = Prng::new(43);
    let mut worst: f64 = 0.0;
    for n in 0..6 {
        let pose = rng.pose_near_home();
        let y = random_state(&plant, &mut rng, &pose);
        // Commands inside the range, and one case just beyond saturation.
        let mut u: [f64; 6] = rng.vector6(6.0).into();
        if n == 5 {
            u[0] = 1.01 * plant.leg.valve.u_max;
            u[1] = 0.995 * plant.leg.valve.u_max;
        }
        worst = worst.max(worst_error(&plant, &y, &Inputs::hydraulic(u), 1e-4));
    }
    eprintln!("plant, random points: worst relative error {worst:e}");
}

#[test]
fn plant_directional_derivatives_match_richardson_differences_in_an_end_stop() {
    let plant = plant();
    let mut rng = Prng::new(47);
    // Raise the platform until the longest leg's piston is 0.3 mm into its end stop
    // (past the cushion's damping fade-in).
    let at = |z: f64| PoseState::from_pose(&Vector6::new(0.0, 0.0, z, 0.0, 0.0, 0.0)).unwrap();
    let piston = |z: f64| {
        let legs = plant.mechanics.leg_kinematics(&at(z)).unwrap();
        legs.lengths().iter().fold(f64::MIN, |m, l| m.max(l - plant.retracted_length))
    };
    let (mut lo, mut hi) = (0.0, 1.0);
    let target = plant.leg.cylinder.stroke + 3.0 * plant.leg.cylinder.stop_damping_depth;
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if piston(mid) < target { lo = mid } else { hi = mid }
    }
    let pose = at(lo);
    let mut y = random_state(&plant, &mut rng, &PoseState::home());
    y[POSE].copy_from_slice(&pose.coordinates());
    y[TWIST].fill(0.0);
    y[TWIST.start + 2] = 0.01; // moving deeper in
    let worst = worst_error(&plant, &y, &Inputs::hydraulic([2.0; 6]), 1e-4);
    let e = plant.evaluate_in(&y, &InputsIn::constant(&Inputs::hydraulic([2.0; 6]))).unwrap();
    assert!(e.pistons.iter().any(|&x| x > plant.leg.cylinder.stroke), "{:?}", e.pistons);
    eprintln!("plant, end stop: worst relative error {worst:e}");
}

