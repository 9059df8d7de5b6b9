//! The stiff part of a leg's Jacobian, analytically: each chamber pressure's rate with
//! respect to that pressure, `∂ṗ_A/∂p_A` and `∂ṗ_B/∂p_B` (1/s), for the six legs in lanes.
//!
//! Why only these: the one stiff mode of normal operation is a chamber pressure behind a
//! wide-open orifice near zero land drop (the slope of the regularized root,
//! `1.25 K x_v/√p_tr`, on `E/V`: ≈ 2.5e4 1/s at the defaults), or behind an open relief
//! valve (`E/V · relief_gain`). Both act on the chamber's own pressure; the couplings
//! (`C_ip` between the chambers, `A ẋ` to the mechanics) are slow. A Rosenbrock-W
//! method keeps its order with any approximation of the Jacobian, so this diagonal is
//! enough to take the slam's stiffness out of the step size (see
//! `plant::integrator::rosenbrock`).
//!
//! The second stiff effect is mechanical and appears in the slam, once the pistons are
//! pressed into their end stops: the cushion's damping `c_stop` (2e5 N·s/m) and the
//! friction's slope at rest (`F_s/v_ε`, 2.5e5 N·s/m) on a leg's share of the platform's
//! inertia, real eigenvalues of ≈ 1e4 1/s. [`LegModel::leg_damping`] gives
//! `d_i = −∂F_i/∂ẋ_i`, from which the integrator forms the twist block
//! `−M⁻¹ J_lᵀ diag(d) J_l` of the Jacobian.
//!
//! From `ṗ = E_eff/V · net(p)` with
//! `net_A = Q_A(p_A) − A1 ẋ − C_ip (p_A − p_B) − C_ep p_A − Q_relief(p_A)`:
//! `∂ṗ_A/∂p_A ≈ E_eff/V_A · (∂Q_A/∂p_A − C_ip − C_ep − Q_relief'(p_A))`, where
//! `∂Q_A/∂p_A = −K |x_v| root'(Δp_A)` (a higher chamber pressure lowers the inflow on
//! either land) and the same for B. The slope of `E_eff` itself (cavitation band,
//! refill) is left out: it only matters in a cavitated chamber, where `E_eff` and with
//! it the whole entry are small; `E_eff` is taken from the pressure alone (no refill).

use super::lanes::{land_drops, max, min, select, Lanes, LegLanes, LANES};
use super::{lane_math, LegModel};

impl LegModel {
    /// `(∂ṗ_A/∂p_A, ∂ṗ_B/∂p_B)` (1/s) of the six legs at states `s`, piston positions
    /// `x` (m): always ≤ 0.
    #[inline(always)]
    pub fn pressure_self_slopes(&self, s: &LegLanes, x: &Lanes) -> (Lanes, Lanes) {
        let (v, c) = (&self.valve, &self.cylinder);
        let root = &v.root;
        let (v_a_floor, v_b_floor) = (0.1 * c.v_0a, 0.1 * c.v_0b);
        let inv_band = 1.0 / c.cavitation_band;
        let inv_relief_width = 1.0 / c.relief_width;
        let (mut slope_a, mut slope_b) = ([0.0; LANES], [0.0; LANES]);
        for i in 0..LANES {
            let (p_a, p_b, xi) = (s.p_a[i], s.p_b[i], x[i]);
            let opening = min(max(s.x_v[i], -v.xv_max), v.xv_max);
            let k = v.flow_gain * opening.abs();
            let (drop_a, drop_b) = land_drops(v, opening >= 0.0, p_a, p_b);
            // d/dΔp of the regularized signed root (valve::RegularizedRoot).
            let root_slope = |dp: f64| {
                let a = dp.abs();
                let r = dp * root.inv_p_tr;
                select(a >= root.p_tr, 0.5 / a.sqrt(), root.sqrt_p_tr * root.inv_p_tr * (1.25 - 0.75 * r * r))
            };
            let relief_slope = |p: f64| {
                let z = p - c.p_relief;
                select(z <= 0.0, 0.0, select(z < c.relief_width, c.relief_gain * z * inv_relief_width, c.relief_gain))
            };
            let modulus = |p: f64| {
                let e = c.bulk_modulus;
                let xi = (p - c.p_cav) * inv_band;
                select(xi >= 1.0, e, select(xi > 0.0, e * xi * (2.0 - xi), 0.0))
            };
            let v_a = max(c.v_0a + c.a1 * xi, v_a_floor);
            let v_b = max(c.v_0b + c.a2 * (c.stroke - xi), v_b_floor);
            let leak = c.c_ip + c.c_ep;
            slope_a[i] = -modulus(p_a) / v_a * (k * root_slope(drop_a) + leak + relief_slope(p_a));
            slope_b[i] = -modulus(p_b) / v_b * (k * root_slope(drop_b) + leak + relief_slope(p_b));
        }
        (slope_a, slope_b)
    }
}

impl LegModel {
    /// `d_i = −∂F_i/∂ẋ_i` (N·s/m) of the six legs' actuator forces at piston positions
    /// `x` and velocities `x_dot`: the friction's slope plus, in an end stop, the
    /// cushion's damping. Where the Stribeck decay makes the friction's slope negative it
    /// is taken as 0 (the integrator needs only an approximation, and `I + h γ M⁻¹ Jᵀ D J`
    /// then stays invertible).
    #[inline(always)]
    pub fn leg_damping(&self, x: &Lanes, x_dot: &Lanes) -> Lanes {
        let (c, f) = (&self.cylinder, &self.friction);
        let stribeck_amplitude = f.f_s - f.f_c;
        let inv_depth = 1.0 / c.stop_damping_depth;
        let mut damping = [0.0; LANES];
        for i in 0..LANES {
            let (xi, vi) = (x[i], x_dot[i]);
            // d/dv of Friction::force.
            let r = vi * f.inv_v_s;
            let decay = lane_math::exp_nonpositive(-r * r);
            let sign = lane_math::tanh(vi * f.inv_v_eps);
            let level = f.f_c + stribeck_amplitude * decay;
            let friction = level * (1.0 - sign * sign) * f.inv_v_eps - 2.0 * stribeck_amplitude * decay * r * f.inv_v_s * sign + f.b;
            damping[i] = max(friction, 0.0) + cushion_slopes(c, inv_depth, xi, vi).1;
        }
        damping
    }

    /// The end-stop cushions' `(k_i, d_i) = (−∂F_stop/∂x, −∂F_stop/∂ẋ)` (N/m, N·s/m) at
    /// piston positions `x` and velocities `x_dot` (zero outside contact; the slope of the
    /// damping's fade-in left out).
    #[inline(always)]
    pub fn stop_slopes(&self, x: &Lanes, x_dot: &Lanes) -> (Lanes, Lanes) {
        let c = &self.cylinder;
        let inv_depth = 1.0 / c.stop_damping_depth;
        let (mut stiffness, mut damping) = ([0.0; LANES], [0.0; LANES]);
        for i in 0..LANES {
            (stiffness[i], damping[i]) = cushion_slopes(c, inv_depth, x[i], x_dot[i]);
        }
        (stiffness, damping)
    }

    /// `E_eff/V` of each chamber (Pa/m³): the pressure rise per unit of volume pressed
    /// into it, `∂ṗ_A/∂ẋ = −A1 E_eff/V_A`, `∂ṗ_B/∂ẋ = A2 E_eff/V_B` (the couplings of the
    /// oil columns to the mechanics; the same floors and cavitation fade as the model).
    #[inline(always)]
    pub fn chamber_stiffness(&self, s: &LegLanes, x: &Lanes) -> (Lanes, Lanes) {
        let c = &self.cylinder;
        let inv_band = 1.0 / c.cavitation_band;
        let modulus = |p: f64| {
            let xi = (p - c.p_cav) * inv_band;
            select(xi >= 1.0, c.bulk_modulus, select(xi > 0.0, c.bulk_modulus * xi * (2.0 - xi), 0.0))
        };
        let (mut a, mut b) = ([0.0; LANES], [0.0; LANES]);
        for i in 0..LANES {
            a[i] = modulus(s.p_a[i]) / max(c.v_0a + c.a1 * x[i], 0.1 * c.v_0a);
            b[i] = modulus(s.p_b[i]) / max(c.v_0b + c.a2 * (c.stroke - x[i]), 0.1 * c.v_0b);
        }
        (a, b)
    }
}

/// `(−∂F_stop/∂x, −∂F_stop/∂ẋ)` of one leg's cushion, where it pushes.
#[inline(always)]
fn cushion_slopes(c: &super::Cylinder, inv_depth: f64, xi: f64, vi: f64) -> (f64, f64) {
    let below = xi < 0.0;
    let depth = select(below, -xi, xi - c.stroke);
    let rate = select(below, -vi, vi);
    let fade = min(depth * inv_depth, 1.0);
    let pushing = (depth > 0.0) & (c.k_stop * depth + c.c_stop * rate * fade > 0.0);
    (select(pushing, c.k_stop, 0.0), select(pushing, c.c_stop * fade, 0.0))
}

#[cfg(test)]
mod tests {
    use super::super::{HydraulicParams, LegState};
    use super::*;

    /// Central difference of the scalar leg's pressure rates (the readable reference).
    fn numeric(leg: &LegModel, s: &LegState, x: f64, x_dot: f64) -> (f64, f64) {
        let rate = |s: LegState| leg.evaluate(&s, 0.0, x, x_dot).d_state;
        let h = 1.0; // Pa: ≪ p_tr, the narrowest feature of the rates in p.
        let a = (rate(LegState { p_a: s.p_a + h, ..*s }).p_a - rate(LegState { p_a: s.p_a - h, ..*s }).p_a) / (2.0 * h);
        let b = (rate(LegState { p_b: s.p_b + h, ..*s }).p_b - rate(LegState { p_b: s.p_b - h, ..*s }).p_b) / (2.0 * h);
        (a, b)
    }

    #[test]
    fn pressure_self_slopes_match_finite_differences_of_the_scalar_leg() {
        // Tank at 3 bar: the tank land's laminar range then lies above the cavitation
        // band, whose modulus slope the entries leave out (and the difference checks).
        let leg = LegModel::new(&HydraulicParams { p_t: 3e5, ..HydraulicParams::default() }).unwrap();
        let (v, c) = (leg.valve, leg.cylinder);
        // Turbulent and laminar land drops on both lands and both spool directions,
        // the relief valve fading in and open, a chamber near its floor volume.
        let cases = [
            (v.xv_max, 0.5 * v.p_s, 0.3 * v.p_s, 0.3),
            (v.xv_max, v.p_s - 3e4, v.p_t + 2e4, c.stroke),
            (-0.4 * v.xv_max, v.p_t + 5e4, v.p_s - 7e4, 0.0),
            (-v.xv_max, 3e6, 4e6, 0.1),
            (0.2 * v.xv_max, c.p_relief + 0.3 * c.relief_width, 2e6, 0.2),
            (0.0, c.p_relief + 3.0 * c.relief_width, c.p_relief + 0.5 * c.relief_width, 0.2),
            (1.3 * v.xv_max, v.p_s - 1e3, 5e5, -0.01),
        ];
        let mut stiffest: f64 = 0.0;
        for (x_v, p_a, p_b, x) in cases {
            let s = LegState { x_v, v_v: 0.0, p_a, p_b };
            let (want_a, want_b) = numeric(&leg, &s, x, 0.02);
            let lanes = LegLanes::from_states(&[s; LANES]);
            let (got_a, got_b) = leg.pressure_self_slopes(&lanes, &[x; LANES]);
            for (got, want) in [(got_a[0], want_a), (got_b[0], want_b)] {
                assert!(got <= 0.0, "{got}");
                assert!((got - want).abs() <= 1e-5 * want.abs() + 1e-9, "{x_v} {p_a} {p_b} {x}: {got} vs {want}");
            }
            stiffest = stiffest.max(-got_a[0]).max(-got_b[0]);
        }
        // The wide-open valve near zero drop is the stiff mode the module doc names.
        assert!(stiffest > 1e4, "{stiffest}");
    }

    #[test]
    fn leg_damping_matches_finite_differences_of_the_actuator_force() {
        let leg = LegModel::new(&HydraulicParams::default()).unwrap();
        let (c, f) = (leg.cylinder, leg.friction);
        let s = LegState { x_v: 0.0, v_v: 0.0, p_a: 3e6, p_b: 2e6 };
        // At rest and sliding, free and pressed into either end stop (fading in, full).
        let cases = [
            (0.2, 0.0),
            (0.2, 0.3 * f.v_eps),
            (0.2, -2.0 * f.v_eps),
            (0.2, 0.05),
            (c.stroke + 0.3 * c.stop_damping_depth, 1e-4),
            (c.stroke + 5.0 * c.stop_damping_depth, -1e-4),
            (-2.0 * c.stop_damping_depth, -2e-3),
        ];
        for (x, v) in cases {
            let h = 1e-7 * f.v_eps;
            let want = -(leg.actuator_force(&s, x, v + h) - leg.actuator_force(&s, x, v - h)) / (2.0 * h);
            let got = leg.leg_damping(&[x; LANES], &[v; LANES])[0];
            assert!((got - want.max(0.0)).abs() <= 1e-5 * want.abs() + 1.0, "x {x} v {v}: {got} vs {want}");
        }
        let pressed = leg.leg_damping(&[c.stroke + 5.0 * c.stop_damping_depth; LANES], &[0.0; LANES])[0];
        assert!(pressed >= c.c_stop + f.f_s / f.v_eps * 0.99, "{pressed}");
    }
}
