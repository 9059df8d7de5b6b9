//! Whole-plant tests: the integrator's convergence and accuracy, statics, the heave mode,
//! energy in force mode, communication-step independence.

use super::integrator::{advance, fixed_steps, Method, Settings, Stats, Stepper, DEFAULT_MAX_RHS_PER_MS};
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

/// Home, held with the pressures nearest mid-supply instead of the low equal-pressure
/// equilibrium: the orifices then work far from their laminar regularization and
/// the cavitation band, where the right-hand side is smooth.
fn mid_pressure_home_state(plant: &Plant) -> Flat {
    let mut y = home_state(plant);
    let forces = plant.mechanics.static_leg_forces(&PoseState::home()).unwrap();
    for (i, &f) in forces.iter().enumerate() {
        let mid = plant.leg.holding_state(f);
        let leg = LegState { p_a: mid.p_a, p_b: mid.p_b, ..leg_state(&y, i) };
        set_leg_state(&mut y, i, &leg);
    }
    y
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
    drive_run(plant, settings, Drive::Roll, duration)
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
fn roll_test_meets_1um_and_0_1_percent_against_a_10000x_tighter_full_rate_reference() {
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


fn frictionless(p: &mut PlantParams) {
    p.hydraulics.f_c = 0.0;
    p.hydraulics.f_s = 0.0;
    p.hydraulics.b = 0.0;
}

/// Max over lengths (m) and pressures (scaled by p_s) of the difference of two states.
fn state_error(plant: &Plant, a: &Flat, b: &Flat) -> (f64, f64) {
    let inputs = Inputs::hydraulic([0.0; 6]);
    let (la, lb) = (plant.observe(a, &inputs).unwrap().lengths, plant.observe(b, &inputs).unwrap().lengths);
    let dl = (0..6).map(|i| (la[i] - lb[i]).abs()).fold(0.0, f64::max);
    let dp = (0..6)
        .flat_map(|i| {
            let (a, b) = (leg_state(a, i), leg_state(b, i));
            [(a.p_a - b.p_a).abs(), (a.p_b - b.p_b).abs()]
        })
        .fold(0.0, f64::max);
    (dl, dp / plant.leg.valve.p_s)
}

#[test]
fn convergence_observed_orders_match_theory() {
    // Fixed-step Dormand–Prince (5th order) on a smooth transient: six different valve
    // steps from rest, frictionless (the order is the method's; friction only sets where
    // the asymptotic regime starts).
    let plant = plant_with(frictionless);
    let inputs = Inputs::hydraulic([2.0, -1.5, 1.0, 2.5, -2.0, 1.5]);
    let duration = 0.02;
    let run = |n: usize, per_macro: Option<usize>| {
        let mut y = mid_pressure_home_state(&plant);
        let mut stats = Stats::default();
        fixed_steps(&plant, &mut y, &inputs, duration, n, per_macro, &mut stats).unwrap();
        y
    };
    let reference = run(3200, None);
    let mut last: Option<(f64, f64)> = None;
    let mut orders = vec![];
    println!("full-rate DP5, fixed h: h (ms)  |Δl| (m)  |Δp|/p_s  observed order");
    for n in [100, 200, 400] {
        let (dl, dp) = state_error(&plant, &run(n, None), &reference);
        let order = last.map(|(l, _)| (l / dl).log2());
        println!("  {:.3}  {dl:.3e}  {dp:.3e}  {order:?}", duration / n as f64 * 1e3);
        if let Some(o) = order {
            orders.push(o);
        }
        last = Some((dl, dp));
    }
    assert!(orders.iter().all(|&o| (o - 5.0).abs() < 0.7), "DP5 observed orders {orders:?}, theory 5");

    // Multirate: the 13-body terms frozen over a macro step H (sub-steps fixed at 25 µs,
    // so the sub-step error is negligible): the freezing error is O(H) (theory: a
    // first-order hold of M⁻¹ and G − C q̄̇), its constant tiny.
    let fine = run(800, None);
    let mut last: Option<f64> = None;
    let mut orders = vec![];
    println!("multirate freezing error vs macro step: H (ms)  |Δl| (m)  |Δp|/p_s  observed order");
    for per_macro in [160, 80, 40] {
        let (dl, dp) = state_error(&plant, &run(800, Some(per_macro)), &fine);
        let order = last.map(|l| (l / dl).log2());
        println!("  {:.1}  {dl:.3e}  {dp:.3e}  {order:?}", per_macro as f64 * 0.025);
        if let Some(o) = order {
            orders.push(o);
        }
        last = Some(dl);
        assert!(dl < 1e-6, "freezing error {dl} at H = {} ms", per_macro as f64 * 0.025);
    }
    assert!(orders.iter().all(|&o| o > 0.7), "multirate observed orders {orders:?}, theory ≥ 1");
}

#[test]
fn statics_at_home_only_leakage_moves_the_platform() {
    // Without leakage the valve-centred holding state is an exact equilibrium.
    let plant = plant_with(|p| p.hydraulics.c_ip = 0.0);
    let mut y = home_state(&plant);
    let mut stepper = Stepper::default();
    advance(&plant, &mut y, &Inputs::hydraulic([0.0; 6]), 0.5, &Settings::default(), &mut stepper).unwrap();
    let drift = [0, 1, 2, 4, 5, 6].iter().map(|&k| y[k].abs()).fold(0.0, f64::max);
    println!("statics without leakage: max |pose| after 0.5 s = {drift:e}");
    assert!(drift < 1e-9, "{drift}");

    // With the default C_ip the start is the leak-free equilibrium p_A = p_B: still put.
    let plant = plant_with(|_| {});
    let mut y = home_state(&plant);
    assert_eq!(leg_state(&y, 0).p_a, leg_state(&y, 0).p_b, "the default start is not the equal-pressure equilibrium");
    advance(&plant, &mut y, &Inputs::hydraulic([0.0; 6]), 0.5, &Settings::default(), &mut Stepper::default()).unwrap();
    let drift = [0, 1, 2, 4, 5, 6].iter().map(|&k| y[k].abs()).fold(0.0, f64::max);
    println!("statics at the leak-free equilibrium: max |pose| after 0.5 s = {drift:e}");
    assert!(drift < 1e-6, "{drift}");

    // From the pressures nearest mid-supply (p_B > p_A) the cross-piston leak
    // extends every leg at the quasi-static rate of a closed cylinder:
    // ẋ = (Q − V_A A2 k/E)/A1, k = E Q (n − 1)/(V_B A1 + V_A A2 n), Q = C_ip (p_B − p_A).
    // (Frictionless here: at the leak speed ≈ 0.17 v_ε the seals' tanh friction, ≈ 40 N,
    // holds each leg back by a further F_f/K_h ≈ 5 µm, which the formula leaves out.)
    let plant = plant_with(frictionless);
    let mut y = mid_pressure_home_state(&plant);
    let c = plant.leg.cylinder;
    let LegState { p_a, p_b, .. } = leg_state(&y, 0);
    let (v_a, v_b) = c.volumes(0.5 * c.stroke);
    let (q, n, e) = (c.c_ip * (p_b - p_a), c.a2 / c.a1, c.bulk_modulus);
    let k = e * q * (n - 1.0) / (v_b * c.a1 + v_a * c.a2 * n);
    let x_dot = (q - v_a * c.a2 * k / e) / c.a1;
    let n_z = plant.mechanics.leg_kinematics(&PoseState::home()).unwrap().legs[0].unit.z;
    let predicted = x_dot / n_z * 0.5;
    advance(&plant, &mut y, &Inputs::hydraulic([0.0; 6]), 0.5, &Settings::default(), &mut Stepper::default()).unwrap();
    let lateral = [0, 1, 4, 5, 6].iter().map(|&k| y[k].abs()).fold(0.0, f64::max);
    println!("statics with leakage: heave after 0.5 s {:.3e} m, predicted {predicted:.3e} m; lateral {lateral:.1e}", y[2]);
    assert!((y[2] / predicted - 1.0).abs() < 0.03, "heave drift {} vs leakage prediction {predicted}", y[2]);
    assert!(lateral < 1e-9, "symmetric leakage moved the platform sideways: {lateral}");
}

#[test]
fn heave_natural_frequency_matches_sqrt_kh_over_m_eff() {
    // Valves closed, no leakage, no friction: a small heave velocity rings the oil columns.
    // K_heave = Σ K_h,i n_z,i² (the leg stiffness K_h = E (A1²/V_A + A2²/V_B) at mid-stroke
    // mapped through the leg Jacobian), m_eff = M_zz, the heave entry of the 13-body mass
    // matrix at home (heave decouples from the other DOFs by the D3 symmetry).
    let plant = plant_with(|p| {
        frictionless(p);
        p.hydraulics.c_ip = 0.0;
    });
    let legs = plant.mechanics.leg_kinematics(&PoseState::home()).unwrap();
    let k_h = plant.leg.cylinder.hydraulic_stiffness(0.5 * plant.leg.cylinder.stroke);
    let k_heave: f64 = legs.legs.iter().map(|l| k_h * l.unit.z * l.unit.z).sum();
    let m_eff = plant.mechanics.mass_matrix(&legs)[(2, 2)];
    let f_theory = (k_heave / m_eff).sqrt() / std::f64::consts::TAU;
    let mut y = home_state(&plant);
    y[TWIST.start + 2] = 0.01;
    let dt = 1e-5;
    let mut crossings = vec![];
    let mut prev = y[TWIST.start + 2];
    let mut stepper = Stepper::default();
    let s = Settings { tolerance: 1e-9, ..Settings::default() };
    for k in 0..10_000 {
        advance(&plant, &mut y, &Inputs::hydraulic([0.0; 6]), dt, &s, &mut stepper).unwrap();
        let v = y[TWIST.start + 2];
        if prev > 0.0 && v <= 0.0 {
            crossings.push((k as f64 + prev / (prev - v)) * dt);
        }
        prev = v;
    }
    let periods = crossings.len() - 1;
    let f = periods as f64 / (crossings[periods] - crossings[0]);
    println!("heave: K = {k_heave:.4e} N/m, m_eff = M_zz = {m_eff:.2} kg, theory {f_theory:.3} Hz, simulated {f:.3} Hz");
    assert!((55.0..70.0).contains(&f), "{f} Hz outside MODEL.md's 60–65 Hz neighbourhood");
    assert!((f / f_theory - 1.0).abs() < 0.02, "{f} vs {f_theory}");
}

#[test]
fn force_mode_conserves_kinetic_energy_without_forces_gravity_or_friction() {
    let plant = plant_with(|p| p.mass.gravity = Vector3::zeros());
    let mut y = home_state(&plant);
    let twist = Vector6::new(0.02, -0.01, 0.03, 0.05, -0.04, 0.06);
    y[TWIST].copy_from_slice(twist.as_slice());
    let energy = |y: &Flat| {
        let s = PlantState::from_flat(y).unwrap();
        plant.mechanics.kinetic_energy(&s.pose, &s.twist).unwrap()
    };
    let e0 = energy(&y);
    let mut stepper = Stepper::default();
    for _ in 0..1000 {
        advance(&plant, &mut y, &Inputs::force([0.0; 6]), 1e-3, &Settings::default(), &mut stepper).unwrap();
    }
    let drift = (energy(&y) / e0 - 1.0).abs();
    println!("force mode: kinetic energy {e0:.6e} J, relative drift over 1 s {drift:.2e}; {:?}", stepper.stats);
    assert!(drift < 1e-6, "{drift}");
    assert!((y[TWIST.start + 3] - twist[3]).abs() > 1e-6, "the twist never changed: no dynamics happened");
}

#[test]
fn one_ms_and_one_s_communication_steps_agree() {
    let plant = plant_with(|_| {});
    let inputs = Inputs::hydraulic([0.4, -0.3, 0.2, 0.5, -0.1, 0.3]);
    let s = Settings::default();
    let mut a = home_state(&plant);
    let mut b = a;
    let mut sa = Stepper::default();
    for _ in 0..1000 {
        advance(&plant, &mut a, &inputs, 1e-3, &s, &mut sa).unwrap();
    }
    advance(&plant, &mut b, &inputs, 1.0, &s, &mut Stepper::default()).unwrap();
    let (dl, dp) = state_error(&plant, &a, &b);
    let moved = a[2].abs();
    println!("1 ms vs 1 s steps: |Δl| = {dl:e} m, |Δp|/p_s = {dp:e}; heave moved {moved:.4} m");
    assert!(dl < 1e-6 && dp < 1e-3, "{dl} {dp}");
}

#[test]
fn first_same_as_last_across_steps_equals_a_new_evaluation_bit_for_bit() {
    // The derivative kept from the last stage, under new inputs and new frozen terms,
    // must equal a new evaluation exactly: a restored FMU state (which does not carry
    // it) then integrates like an uninterrupted run, in both actuation modes.
    let plant = plant_with(|_| {});
    let forces = plant.mechanics.static_leg_forces(&PoseState::home()).unwrap();
    for actuation in [Actuation::Hydraulic, Actuation::Force] {
        let inputs = |k: usize| {
            let t = k as f64 * 1e-3;
            let wave: [f64; 6] = std::array::from_fn(|i| (std::f64::consts::TAU * (2.0 + 0.6 * i as f64) * t + i as f64).sin());
            match actuation {
                Actuation::Hydraulic => Inputs::hydraulic(wave.map(|w| 2.0 * w)),
                Actuation::Force => Inputs::force(std::array::from_fn(|i| forces[i] + 50.0 * wave[i])),
            }
        };
        let s = Settings::default();
        let run = |forget_every: Option<usize>| {
            let mut y = home_state(&plant);
            let mut stepper = Stepper::default();
            for k in 0..300 {
                if forget_every.is_some_and(|n| k % n == 0) {
                    stepper.last = StateDerivative::default();
                }
                advance(&plant, &mut y, &inputs(k), 1e-3, &s, &mut stepper).unwrap();
            }
            (y, stepper.stats)
        };
        let (kept, kept_stats) = run(None);
        let (fresh, fresh_stats) = run(Some(1));
        println!("{actuation:?}: kept {kept_stats:?}, fresh {fresh_stats:?}");
        assert_eq!(kept, fresh, "{actuation:?}: reusing the last stage changed the result");
        assert!(kept_stats.rhs + 299 <= fresh_stats.rhs, "{actuation:?}: nothing was reused");
        assert!((kept[2] - home_state(&plant)[2]).abs() > 1e-7, "{actuation:?}: the platform did not move");
    }
    // And through the slam's pressed end stops, where ROS34PW2 steps (its last stage is
    // kept the same way).
    let s = Settings::default();
    let slam = |forget: bool| {
        let mut y = home_state(&plant);
        let mut stepper = Stepper::default();
        for _ in 0..1000 {
            if forget {
                stepper.last = StateDerivative::default();
            }
            advance(&plant, &mut y, &Inputs::hydraulic([10.0; 6]), 1e-3, &s, &mut stepper).unwrap();
        }
        (y, stepper.stats)
    };
    let ((kept, kept_stats), (fresh, fresh_stats)) = (slam(false), slam(true));
    assert_eq!(kept, fresh, "slam: reusing the last stage changed the result");
    assert!(kept_stats.rhs + 999 <= fresh_stats.rhs, "slam: nothing was reused");
    // (≈ 6 per ms with ROS34PW2 in the stops, ≈ 20 with the explicit pairs alone.)
    assert!(kept_stats.rhs < 10 * 1000, "slam: the implicit method did not take the pressed legs: {kept_stats:?}");
    let pistons = plant.observe(&kept, &Inputs::hydraulic([10.0; 6])).unwrap().pistons;
    assert!(pistons.iter().all(|&x| x > plant.leg.cylinder.stroke), "slam: not pressed into the stops: {pistons:?}");
}

#[test]
fn observing_after_a_step_reuses_the_last_stage_bit_for_bit() {
    // After a step the integrator's last stage was evaluated at the new state: its
    // lengths, rates and forces must be exactly what observing that state computes.
    let plant = plant_with(|_| {});
    let forces = plant.mechanics.static_leg_forces(&PoseState::home()).unwrap();
    for actuation in [Actuation::Hydraulic, Actuation::Force] {
        let mut y = home_state(&plant);
        let mut stepper = Stepper::default();
        let mut moved = 0.0f64;
        for k in 0..300 {
            let t = k as f64 * 1e-3;
            let wave: [f64; 6] = std::array::from_fn(|i| (std::f64::consts::TAU * (2.0 + 0.6 * i as f64) * t + i as f64).sin());
            let inputs = match actuation {
                Actuation::Hydraulic => Inputs::hydraulic(wave.map(|w| 2.0 * w)),
                Actuation::Force => Inputs::force(std::array::from_fn(|i| forces[i] + 50.0 * wave[i])),
            };
            advance(&plant, &mut y, &inputs, 1e-3, &Settings::default(), &mut stepper).unwrap();
            assert_eq!(stepper.last.state, y, "{actuation:?}: the last stage is not at the state");
            let observed = plant.observe(&y, &inputs).unwrap();
            assert_eq!(plant.observe_reusing(&y, &inputs, &stepper.last).unwrap(), observed, "{actuation:?}, step {k}");
            moved = moved.max(observed.length_rates.iter().fold(0.0, |m, v| m.max(v.abs())));
        }
        assert!(moved > 1e-3, "{actuation:?}: the legs did not move ({moved} m/s)");
        // Another state (or actuation) is observed anew.
        let other = Inputs::hydraulic([0.0; 6]);
        let mut z = y;
        z[2] += 1e-6;
        assert_eq!(plant.observe_reusing(&z, &other, &stepper.last).unwrap(), plant.observe(&z, &other).unwrap());
    }
}

#[test]
fn the_13_body_terms_from_the_last_stage_equal_a_new_evaluation_bit_for_bit() {
    // At a macro step's start the 13-body pass takes the inverse kinematics the last
    // stage computed there: the terms must be exactly those of a new evaluation, after
    // explicit steps (roll-like waves), W-steps (the slam) and in force mode.
    let plant = plant_with(|_| {});
    let forces = plant.mechanics.static_leg_forces(&PoseState::home()).unwrap();
    let drives: [(&str, fn(f64, &[f64; 6]) -> Inputs); 3] = [
        ("waves", |t, _| Inputs::hydraulic(std::array::from_fn(|i| 2.0 * (std::f64::consts::TAU * (2.0 + 0.6 * i as f64) * t + i as f64).sin()))),
        ("slam", |_, _| Inputs::hydraulic([10.0; 6])),
        ("force", |t, f| Inputs::force(std::array::from_fn(|i| f[i] + 50.0 * (std::f64::consts::TAU * 5.0 * t).sin()))),
    ];
    for (name, drive) in drives {
        let mut y = home_state(&plant);
        let mut stepper = Stepper::default();
        let mut rate = 0.0f64;
        for k in 0..300 {
            advance(&plant, &mut y, &drive(k as f64 * 1e-3, &forces), 1e-3, &Settings::default(), &mut stepper).unwrap();
            assert_eq!(stepper.last.state, y, "{name}: the last stage is not at the state");
            let terms = plant.mechanics_terms_at(&y).unwrap();
            assert_eq!(plant.mechanics_terms_reusing(&y, &stepper.last).unwrap(), terms, "{name}, step {k}");
            rate = rate.max(y[TWIST].iter().fold(0.0, |m, v| m.max(v.abs())));
        }
        assert!(rate > 1e-3, "{name}: the platform did not move ({rate})");
        // Elsewhere the terms are evaluated anew.
        let mut z = y;
        z[2] += 1e-6;
        assert_eq!(plant.mechanics_terms_reusing(&z, &stepper.last).unwrap(), plant.mechanics_terms_at(&z).unwrap());
        assert_ne!(plant.mechanics_terms_at(&z).unwrap(), plant.mechanics_terms_at(&y).unwrap(), "{name}: z is not another state");
    }
}

#[test]
fn force_mode_into_the_end_stops_meets_1um_against_a_10000x_tighter_reference() {
    // Static holding forces plus 50 N at 5 Hz per leg (the benchmark's force scenario):
    // the phase offsets leave a net impulse, so the legs drift into their cushioned end
    // stops, where the rate has a kink at first contact. The default pair of force mode
    // (Bogacki–Shampine 3(2)) at the default tolerance against Dormand–Prince at 1e-10.
    let plant = plant_with(|_| {});
    let forces = plant.mechanics.static_leg_forces(&PoseState::home()).unwrap();
    let stroke = plant.leg.cylinder.stroke;
    let run = |s: Settings| {
        let mut y = home_state(&plant);
        let mut stepper = Stepper::default();
        let (mut lengths, mut deepest) = (vec![], 0.0f64);
        for k in 0..2000 {
            let t = k as f64 * 1e-3;
            let f: [f64; 6] = std::array::from_fn(|i| forces[i] + 50.0 * (std::f64::consts::TAU * 5.0 * t + i as f64).cos());
            advance(&plant, &mut y, &Inputs::force(f), 1e-3, &s, &mut stepper).unwrap();
            let obs = plant.observe(&y, &Inputs::force(f)).unwrap();
            deepest = obs.pistons.iter().fold(deepest, |d, &x| d.max(-x).max(x - stroke));
            lengths.push(obs.lengths);
        }
        (lengths, deepest, stepper.stats)
    };
    let (reference, _, ref_stats) = run(Settings { tolerance: 1e-10, force_method: Method::Dp5, ..Settings::default() });
    let (default, deepest, stats) = run(Settings::default());
    let dl = default.iter().zip(&reference).flat_map(|(a, b)| (0..6).map(move |i| (a[i] - b[i]).abs())).fold(0.0, f64::max);
    println!("force mode into the end stops: max |Δl| = {dl:.3e} m, deepest contact {deepest:.2e} m; default {stats:?}; reference {ref_stats:?}");
    assert!(deepest > 0.0, "no leg reached an end stop");
    assert!(dl < 1e-6, "leg length error {dl:e} m exceeds 1 µm");
}


/// What drives the legs in [`drive_run`]: the roll test's P loop, open-loop sines on all
/// legs (two sets of frequencies and phases), or every valve slammed open, out or in.
#[derive(Clone, Copy, Debug)]
enum Drive {
    Roll,
    Sines,
    OtherSines,
    SlamOut,
    SlamIn,
}

fn drive_run(plant: &Plant, settings: &Settings, drive: Drive, duration: f64) -> Run {
    use std::f64::consts::TAU;
    let roll = FadedSinusoid { amplitude: 5f64.to_radians(), frequency: 1.5, phase: 0.0, offset: 0.0, ramp_time: 0.5 };
    let dt = 1e-3;
    let mut y = home_state(plant);
    let mut stepper = Stepper::default();
    let n = (duration / dt).round() as usize;
    let mut run = Run { lengths: vec![], pressures: vec![], stats: Stats::default(), final_state: y };
    for k in 0..n {
        let t = k as f64 * dt;
        let u: [f64; 6] = match drive {
            Drive::Roll => {
                let reference = PoseState::from_pose(&Vector6::new(0.0, 0.0, 0.0, roll.sample(t).value, 0.0, 0.0)).unwrap();
                let l_d = plant.mechanics.leg_kinematics(&reference).unwrap().lengths();
                let l = plant.observe(&y, &Inputs::hydraulic([0.0; 6])).unwrap().lengths;
                std::array::from_fn(|i| ROLL_GAIN * (l_d[i] - l[i]))
            }
            Drive::Sines => std::array::from_fn(|i| 2.0 * (TAU * (2.0 + 0.6 * i as f64) * t + i as f64).sin()),
            Drive::OtherSines => std::array::from_fn(|i| 3.0 * (TAU * (2.3 + 0.5 * i as f64) * t + 2.0 * i as f64 + 1.0).sin()),
            Drive::SlamOut => [10.0; 6],
            Drive::SlamIn => [-10.0; 6],
        };
        advance(plant, &mut y, &Inputs::hydraulic(u), dt, settings, &mut stepper).unwrap();
        let obs = plant.observe(&y, &Inputs::hydraulic(u)).unwrap();
        run.lengths.push(obs.lengths);
        run.pressures.push(std::array::from_fn(|j| {
            let leg = leg_state(&y, j % 6);
            [leg.p_a, leg.p_b][j / 6]
        }));
    }
    run.stats = stepper.stats;
    run.final_state = y;
    run
}

/// The bounds of the roll test in the other scenarios of the cost benchmark (benches/scenarios.rs),
/// with the work each costs. One exception, stated: slammed in, the pistons hit their
/// retracted stops at ≈ 0.5 m/s and a cap-side pressure falls from 31 to 4 bar within
/// 1 ms; 0.4 µs of timing there is a 0.3 % pressure difference at that sample (the
/// length differs by 6 nm), so that scenario's pressures are held to 1 %.
#[test]
fn every_cost_scenario_meets_1um_and_0_1_percent_against_a_10000x_tighter_reference() {
    let plant = plant_with(|_| {});
    for (drive, duration, pressure_bound) in [
        (Drive::Roll, 2.0, 1e-3),
        (Drive::Sines, 2.0, 1e-3),
        (Drive::OtherSines, 2.0, 1e-3),
        (Drive::SlamOut, 1.5, 1e-3),
        (Drive::SlamIn, 1.5, 1e-2),
    ] {
        let reference = drive_run(&plant, &reference_settings(), drive, duration);
        let run = drive_run(&plant, &Settings::default(), drive, duration);
        let (dl, dp) = compare(&run, &reference);
        let ms = duration * 1e3;
        println!(
            "{drive:?}: max |Δl| {dl:.2e} m, max |Δp|/p {dp:.2e}; RHS/ms {:.2}, sub-steps/ms {:.2}, rejected/s {:.0}",
            run.stats.rhs as f64 / ms,
            run.stats.accepted as f64 / ms,
            run.stats.rejected as f64 / duration
        );
        assert!(dl < 1e-6, "{drive:?}: leg length error {dl:e} m exceeds 1 µm");
        assert!(dp < pressure_bound, "{drive:?}: pressure error {dp:e} exceeds {pressure_bound}");
        // The scenario did what it is named for: the legs moved.
        let moved = run.lengths.iter().map(|l| (l[0] - run.lengths[0][0]).abs()).fold(0.0, f64::max);
        assert!(moved > 0.01, "{drive:?}: leg 1 moved only {moved} m");
    }
}

/// Where the sub-steps are bounded by stability (valves slammed open against the end
/// stops), the integrator notices and switches: to ROS34PW2, linearly implicit in what
/// holds the explicit steps down there (pressures behind wide-open valves, the damping of
/// the pressed legs), so its steps are set by accuracy; where they are bounded by
/// accuracy (the sines) it never switches, and where the stiffness is not that part (the
/// roll test's friction reversals) it keeps to the explicit pairs.
#[test]
fn the_stiff_pair_takes_over_where_stability_bounds_the_step() {
    let plant = plant_with(|_| {});
    let explicit = Settings { implicit_method: None, ..Settings::default() };
    let never = Settings { stiff_method: None, implicit_method: None, ..Settings::default() };
    for (drive, duration) in [(Drive::SlamOut, 1.0), (Drive::SlamIn, 1.0)] {
        let reference = drive_run(&plant, &reference_settings(), drive, duration);
        let switching = drive_run(&plant, &Settings::default(), drive, duration);
        let bs3 = drive_run(&plant, &explicit, drive, duration);
        let fixed = drive_run(&plant, &never, drive, duration);
        let ((dl_s, dp_s), (dl_f, dp_f)) = (compare(&switching, &reference), compare(&fixed, &reference));
        println!(
            "{drive:?}: RHS {} with ROS34PW2, {} with Bogacki-Shampine only, {} with neither; rejected {} / {} / {}; \
             errors {dl_s:.2e} m {dp_s:.2e} / {dl_f:.2e} m {dp_f:.2e} (neither)",
            switching.stats.rhs, bs3.stats.rhs, fixed.stats.rhs, switching.stats.rejected, bs3.stats.rejected, fixed.stats.rejected
        );
        assert!((switching.stats.rhs as f64) < 0.5 * bs3.stats.rhs as f64, "{drive:?}: the implicit method saved too little");
        assert!((bs3.stats.rhs as f64) < 0.85 * fixed.stats.rhs as f64, "{drive:?}: the explicit stiff pair saved too little");
        assert!(dl_s < 1e-6 && dl_s < 2.0 * dl_f.max(1e-8), "{drive:?}: length error {dl_s:e} m");
        assert!(dp_s < 2.0 * dp_f.max(1e-5), "{drive:?}: pressure error {dp_s:e}");
    }
    let sines = drive_run(&plant, &Settings::default(), Drive::Sines, 1.0);
    let sines_never = drive_run(&plant, &never, Drive::Sines, 1.0);
    assert_eq!(sines.final_state, sines_never.final_state, "the sines are accuracy-bound: no switch");
    let roll = drive_run(&plant, &Settings::default(), Drive::Roll, 1.0);
    let roll_explicit = drive_run(&plant, &explicit, Drive::Roll, 1.0);
    assert_eq!(roll.final_state, roll_explicit.final_state, "the roll test's stiffness is not the implicit part's");
}

/// A short-stroke plant (a 3.8 mm stroke, a 0.16 cm³ dead volume B) slammed into its
/// end stops: with explicit sub-steps alone it needs ≈ 0.04 µs ones and exhausts the work
/// budget within a few ms; with the pressures and the pressed legs' damping implicit
/// (ROS34PW2) it runs, inside the budget.
#[test]
fn the_implicit_method_integrates_the_issue_8_plant_inside_the_work_budget() {
    let stroke = 0.0037617502863676083;
    let plant = plant_with(|p| {
        (p.geometry.stroke, p.hydraulics.stroke, p.hydraulics.v_0b) = (stroke, stroke, 1.6486926966122056e-07);
    });
    let run = |s: Settings| {
        let mut y = home_state(&plant);
        let mut stepper = Stepper::default();
        let mut costliest = 0;
        for k in 0..100 {
            let before = stepper.stats.rhs;
            if let Err(e) = advance(&plant, &mut y, &Inputs::hydraulic([10.0; 6]), 1e-3, &s, &mut stepper) {
                return Err((k, e));
            }
            costliest = costliest.max(stepper.stats.rhs - before);
        }
        Ok((y, costliest, stepper.stats))
    };
    let (y, costliest, stats) = run(Settings::default()).expect("the implicit method integrates it");
    println!("short-stroke plant, 100 ms: {:.1} RHS per ms, costliest ms {costliest}; {stats:?}", stats.rhs as f64 / 100.0);
    assert!(costliest < DEFAULT_MAX_RHS_PER_MS, "{costliest}");
    let pistons = plant.observe(&y, &Inputs::hydraulic([10.0; 6])).unwrap().pistons;
    assert!(pistons.iter().all(|&x| x > stroke), "not in the extended end stops: {pistons:?}");
    match run(Settings { implicit_method: None, ..Settings::default() }) {
        Err((k, e)) => {
            println!("explicit only: {e} (ms {k})");
            assert!(matches!(e, PlantError::WorkBudget { .. }), "{e}");
        }
        Ok(_) => panic!("the explicit pairs alone integrated the short-stroke plant: it is no test of the implicit method"),
    }
}

/// In the pressed end stops ROS34PW2 at the default tolerance is as accurate as the
/// explicit pair at 1e-10, and it does not bias the references of the tests above (which
/// switch to it too): against a reference with Dormand–Prince alone, the references agree
/// to ≈ 2e-13 m and 2e-9 in pressure, and the default run after 0.8 s (legs pressed since
/// ≈ 0.5 s) to ≈ 1e-15 m and 1e-9 (the slam's larger errors are at the contact, explicit).
#[test]
fn the_implicit_method_is_as_accurate_as_the_reference_in_the_pressed_stops() {
    let plant = plant_with(|_| {});
    let explicit_reference = Settings { implicit_method: None, stiff_method: None, ..reference_settings() };
    let pressed = |r: &Run| Run { lengths: r.lengths[800..].to_vec(), pressures: r.pressures[800..].to_vec(), stats: r.stats, final_state: r.final_state };
    for drive in [Drive::SlamOut, Drive::SlamIn] {
        let (reference, dp5_only) = (drive_run(&plant, &reference_settings(), drive, 1.5), drive_run(&plant, &explicit_reference, drive, 1.5));
        let run = drive_run(&plant, &Settings::default(), drive, 1.5);
        let (dl_ref, dp_ref) = compare(&reference, &dp5_only);
        let (dl, dp) = compare(&pressed(&run), &pressed(&dp5_only));
        println!("{drive:?}: references {dl_ref:.1e} m {dp_ref:.1e}; default after 0.8 s {dl:.1e} m {dp:.1e}; reference RHS {} vs {}", reference.stats.rhs, dp5_only.stats.rhs);
        assert!(dl_ref < 1e-10 && dp_ref < 1e-7, "{drive:?}: the references differ by {dl_ref:e} m, {dp_ref:e}");
        assert!(dl < 1e-10 && dp < 1e-7, "{drive:?}: pressed, the default run is off by {dl:e} m, {dp:e}");
    }
}
