//! The leg's exact derivatives (forward-mode AD of [`LegModel::evaluate_in`]) against
//! Richardson-extrapolated central differences of the `f64` leg, at random operating
//! points and at every non-smooth feature's edge: command saturation, spool limit
//! spring, the orifice's laminar cubic, relief fade-in, cavitation band, end stops,
//! friction through zero velocity.

use num_dual::{Dual64, DualSVec64};

use super::*;
use crate::physics::scalar::finite_difference::richardson;

/// Inputs `z = [x_v, ẋ_v, p_A, p_B, u, x, ẋ]`; outputs `[ẋ_v, ẍ_v, ṗ_A, ṗ_B, F, Q_A, Q_B]`.
const N_IN: usize = 7;
const N_OUT: usize = 7;

fn values(leg: &LegModel, z: &[f64; N_IN]) -> [f64; N_OUT] {
    let (rate, force, (q_a, q_b)) = leg.evaluate_in([z[0], z[1], z[2], z[3]], z[4], z[5], z[6]);
    [rate[0], rate[1], rate[2], rate[3], force, q_a, q_b]
}

/// The whole 7×7 Jacobian in one pass of seven-seed dual numbers; also the values.
fn jacobian(leg: &LegModel, z: &[f64; N_IN]) -> ([f64; N_OUT], [[f64; N_IN]; N_OUT]) {
    let d: [DualSVec64<N_IN>; N_IN] = std::array::from_fn(|k| DualSVec64::from_re(z[k]).derivative(k));
    let (rate, force, (q_a, q_b)) = leg.evaluate_in([d[0], d[1], d[2], d[3]], d[4], d[5], d[6]);
    let out = [rate[0], rate[1], rate[2], rate[3], force, q_a, q_b];
    let grad = |x: &DualSVec64<N_IN>| -> [f64; N_IN] { std::array::from_fn(|k| x.eps.unwrap_generic(nalgebra::Const::<N_IN>, nalgebra::U1)[k]) };
    (out.map(|x| x.re), out.map(|x| grad(&x)))
}

/// Typical magnitudes of the inputs (the finite-difference step is a fraction of them).
fn input_scales(leg: &LegModel) -> [f64; N_IN] {
    let v = &leg.valve;
    [v.xv_max, v.xv_max * v.omega, v.p_s, v.p_s, v.u_max, leg.cylinder.stroke, 0.1]
}

/// Largest entrywise relative error of the exact Jacobian against the difference at `z`
/// (step `step`× each input's scale). An entry is compared relative to itself, or, where
/// it is below 1e-3 of its row's largest scaled entry, relative to that (a structurally
/// tiny entry is then held to 1e-9 of the row).
fn worst_error(leg: &LegModel, z: &[f64; N_IN], step: f64) -> f64 {
    let scales = input_scales(leg);
    let (value, exact) = jacobian(leg, z);
    // The same values (num-dual divides through the reciprocal: within an ulp or two).
    for (dual, plain) in value.iter().zip(values(leg, z)) {
        assert!((dual - plain).abs() <= 4.0 * f64::EPSILON * plain.abs(), "values at {z:?}: {dual} vs {plain}");
    }
    let mut worst: f64 = 0.0;
    for j in 0..N_IN {
        let seed: [f64; N_IN] = std::array::from_fn(|k| if k == j { scales[j] } else { 0.0 });
        let fd = richardson(|z| values(leg, z), z, &seed, step);
        for i in 0..N_OUT {
            let row = (0..N_IN).map(|k| (exact[i][k] * scales[k]).abs()).fold(0.0, f64::max);
            let (got, want) = (exact[i][j] * scales[j], fd[i]);
            let err = (got - want).abs() / got.abs().max(1e-3 * row).max(f64::MIN_POSITIVE);
            assert!(err <= 1e-6, "∂out{i}/∂in{j} at {z:?}: exact {got:e}, difference {want:e} (row {row:e})");
            worst = worst.max(err);
        }
    }
    worst
}

fn leg() -> LegModel {
    // Tank at 3 bar, so the tank land's laminar range lies above the cavitation band
    // (each feature is tested on its own); cavitation is tested at its own points.
    LegModel::new(&HydraulicParams { p_t: 3e5, c_ep: 1e-13, ..HydraulicParams::default() }).unwrap()
}

#[test]
fn leg_jacobian_matches_richardson_differences_at_random_operating_points() {
    let leg = leg();
    let (v, c) = (leg.valve, leg.cylinder);
    let mut state = 0x2545_f491_4f6c_dd1d_u64;
    let mut uniform = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut worst: f64 = 0.0;
    for _ in 0..300 {
        let mut r = |lo: f64, hi: f64| lo + (hi - lo) * uniform();
        let z = [
            r(-1.1, 1.1) * v.xv_max,
            r(-1.0, 1.0) * v.xv_max * v.omega,
            r(0.1, 1.05) * v.p_s,
            r(0.1, 1.05) * v.p_s,
            r(-1.3, 1.3) * v.u_max,
            r(-0.002, c.stroke + 0.002),
            r(-0.3, 0.3),
        ];
        worst = worst.max(worst_error(&leg, &z, 1e-5));
    }
    eprintln!("leg Jacobian, random points: worst relative error {worst:e}");
    assert!(worst <= 1e-6, "{worst}");
}

#[test]
fn leg_jacobian_matches_richardson_differences_at_the_non_smooth_features() {
    let leg = leg();
    let (v, c, f) = (leg.valve, leg.cylinder, leg.friction);
    let mid = 0.5 * c.stroke;
    let p_tr = v.p_transition;
    // Each case a little inside one branch (the difference must not straddle the kink).
    let cases: [[f64; N_IN]; 14] = [
        // Command just below and just above saturation (∂/∂u = 0 there).
        [0.5 * v.xv_max, 0.0, 3e6, 2e6, 0.999 * v.u_max, mid, 0.02],
        [0.5 * v.xv_max, 0.0, 3e6, 2e6, -1.001 * v.u_max, mid, 0.02],
        // Spool on its limit spring, the opening clamped.
        [1.01 * v.xv_max, 0.3, 3e6, 2e6, 5.0, mid, 0.02],
        [-1.02 * v.xv_max, -0.3, 3e6, 2e6, -5.0, mid, -0.02],
        // Orifice regularization: supply land and tank land inside p_tr, either direction.
        [0.8 * v.xv_max, 0.0, v.p_s - 0.4 * p_tr, v.p_t + 0.7 * p_tr, 3.0, mid, 0.0],
        [-0.6 * v.xv_max, 0.0, v.p_t - 0.3 * p_tr, v.p_s + 0.2 * p_tr, -3.0, mid, 0.0],
        // Small opening (near the closed centre) and a reversed flow.
        [1e-3 * v.xv_max, 0.0, v.p_s + 2.0 * p_tr, 2e6, 0.1, mid, 0.01],
        // Relief fading in and fully open.
        [0.2 * v.xv_max, 0.0, c.p_relief + 0.3 * c.relief_width, 2e6, 1.0, 0.2, -0.05],
        [0.05 * v.xv_max, 0.0, c.p_relief + 3.0 * c.relief_width, c.p_relief + 0.5 * c.relief_width, 0.0, 0.2, 0.0],
        // In both end stops: damping fading in, and full.
        [-0.05 * v.xv_max, 0.0, 3e6, 2e6, 0.0, -0.3 * c.stop_damping_depth, -1e-3],
        [-0.05 * v.xv_max, 0.0, 3e6, 2e6, 0.0, c.stroke + 5.0 * c.stop_damping_depth, 2e-3],
        // Friction at rest and through the Stribeck peak.
        [-0.05 * v.xv_max, 0.0, 3e6, 2e6, 0.0, mid, 0.0],
        [-0.05 * v.xv_max, 0.0, 3e6, 2e6, 0.0, mid, 0.7 * f.v_s],
        // A chamber in the cavitation band (expanding: softened modulus).
        [0.05 * v.xv_max, 0.0, c.p_cav + 0.4 * c.cavitation_band, 2e6, 0.0, mid, 0.05],
    ];
    for z in cases {
        // Steps well inside the narrowest feature near each case (p_tr, depth, v_ε).
        worst_error(&leg, &z, 1e-6);
    }
    // Saturation passes no derivative of the command; the limit spring's slope is there.
    let (_, saturated) = jacobian(&leg, &cases[1]);
    assert_eq!(saturated[1][4], 0.0);
    let (_, limit) = jacobian(&leg, &cases[2]);
    assert_eq!(limit[1][0], -(v.omega * v.omega) - v.omega_stop * v.omega_stop);
    assert_eq!(limit[2][0], 0.0, "the opening is clamped: no flow change with x_v");

    // The closed centre x_v = 0 joins the two lands' laws with different slopes: the
    // derivative there is the x_v ≥ 0 branch's, i.e. the one-sided difference from above.
    let centre = [0.0, 0.0, 4e6, 3e6, 0.0, mid, 0.01];
    let (_, at_centre) = jacobian(&leg, &centre);
    let h = 1e-9 * v.xv_max;
    let above = values(&leg, &[h, 0.0, 4e6, 3e6, 0.0, mid, 0.01]);
    let below = values(&leg, &[-h, 0.0, 4e6, 3e6, 0.0, mid, 0.01]);
    let here = values(&leg, &centre);
    for i in [2, 3, 5, 6] {
        let (from_above, from_below) = ((above[i] - here[i]) / h, (here[i] - below[i]) / h);
        assert!((at_centre[i][0] - from_above).abs() <= 1e-6 * from_above.abs(), "{i}: {} vs {from_above}", at_centre[i][0]);
        assert!((from_above - from_below).abs() > 1e-3 * from_above.abs(), "{i}: a kink indeed");
    }
}

#[test]
fn one_seed_dual_gives_the_many_seed_column() {
    let leg = leg();
    let z = [0.4e-3, 0.01, 4e6, 2.5e6, 3.0, 0.3, 0.05];
    let (_, full) = jacobian(&leg, &z);
    for j in 0..N_IN {
        let d: [Dual64; N_IN] = std::array::from_fn(|k| Dual64::new(z[k], if k == j { 1.0 } else { 0.0 }));
        let (rate, force, (q_a, q_b)) = leg.evaluate_in([d[0], d[1], d[2], d[3]], d[4], d[5], d[6]);
        let column = [rate[0], rate[1], rate[2], rate[3], force, q_a, q_b].map(|x| x.eps);
        for i in 0..N_OUT {
            assert_eq!(column[i], full[i][j], "∂out{i}/∂in{j}");
        }
    }
}
