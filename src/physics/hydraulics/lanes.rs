//! The six legs in one pass: [`LegModel::evaluate`]'s equations over `[f64; 6]` lanes.
//!
//! Why: the scalar leg takes ≈ 30 data-dependent branches (saturations, the spool
//! limit, the flow direction, the laminar root, relief, cavitation band, refill, end
//! stops) and two libm calls; over six legs that was ≈ 2.4 k instructions per
//! right-hand side. Here every branch is computed and selected (`if c { a } else { b }`
//! on values already computed, which LLVM turns into compare-and-mask), so the pass
//! vectorizes two legs per instruction on the x86-64 baseline (SSE2, so no CPU the
//! FMUs ship for lacks an instruction) and as NEON on aarch64, and four per instruction
//! where the CPU has AVX2: the integrator compiles its whole sub-step loop, this pass
//! inlined (hence the `#[inline(always)]`s), a second time for AVX2 and picks it at run
//! time, with the same results bit for bit (see [`crate::physics::plant::integrator::advance`]).
//!
//! It is the same arithmetic as the scalar [`LegModel::evaluate`], operation for
//! operation (reciprocals are precomputed as `1/x` and the scalar functions multiply
//! by the same `1/x`), so the two agree bit for bit (test
//! `six_lanes_equal_the_scalar_legs_bit_for_bit`); the scalar one stays the readable
//! reference.
//! `max`/`min` here are `a > b ? a : b`, which differ from `f64::max` only for NaN
//! operands; every input is finite (the plant checks its state, a command is clamped
//! the same way for NaN).
//!
//! The friction's `exp(−(v/v_s)²)` and `tanh(v/v_ε)` are the vectorizable
//! [`lane_math`] functions (in [`super::Friction::force`] too) instead of two libm calls
//! per leg.

use super::{lane_math, LegModel, LegState};

/// Number of lanes: the plant's legs.
pub const LANES: usize = 6;

/// One value per leg.
pub type Lanes = [f64; LANES];

/// The six legs' states, one field per lane vector.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LegLanes {
    pub x_v: Lanes,
    pub v_v: Lanes,
    pub p_a: Lanes,
    pub p_b: Lanes,
}

impl LegLanes {
    /// Six legs' states, lane `i` from leg `i`.
    #[inline]
    pub fn from_states(legs: &[LegState; LANES]) -> Self {
        Self { x_v: legs.map(|s| s.x_v), v_v: legs.map(|s| s.v_v), p_a: legs.map(|s| s.p_a), p_b: legs.map(|s| s.p_b) }
    }

    /// Inverse of [`Self::from_states`].
    #[inline]
    pub fn to_states(&self) -> [LegState; LANES] {
        std::array::from_fn(|i| LegState { x_v: self.x_v[i], v_v: self.v_v[i], p_a: self.p_a[i], p_b: self.p_b[i] })
    }
}

/// What one six-lane evaluation yields: the state rates and the actuator forces (N).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LegRateLanes {
    pub rate: LegLanes,
    pub force: Lanes,
}

#[inline(always)]
pub(crate) fn select(c: bool, a: f64, b: f64) -> f64 {
    if c {
        a
    } else {
        b
    }
}

#[inline(always)]
pub(crate) fn max(a: f64, b: f64) -> f64 {
    select(a > b, a, b)
}

#[inline(always)]
pub(crate) fn min(a: f64, b: f64) -> f64 {
    select(a < b, a, b)
}

/// The pressure drops across the A and B lands the spool opens
/// ([`ServoValve::flows`](super::valve::ServoValve::flows)): supply to A and B to tank
/// when `extending` (`x_v ≥ 0`), A to tank and supply to B otherwise.
#[inline(always)]
pub(crate) fn land_drops(v: &super::valve::ServoValve, extending: bool, p_a: f64, p_b: f64) -> (f64, f64) {
    (select(extending, v.p_s - p_a, p_a - v.p_t), select(extending, p_b - v.p_t, v.p_s - p_b))
}

impl LegModel {
    /// Spool accelerations of the six legs ([`super::ServoValve::spool_acceleration`]).
    #[inline(always)]
    pub fn spool_accelerations(&self, u: &Lanes, x_v: &Lanes, v_v: &Lanes) -> Lanes {
        let v = &self.valve;
        let omega2 = v.omega * v.omega;
        let damping = 2.0 * v.zeta * v.omega;
        let stop2 = v.omega_stop * v.omega_stop;
        let mut a = [0.0; LANES];
        for i in 0..LANES {
            let u_sat = min(max(u[i], -v.u_max), v.u_max);
            let drive = omega2 * (v.k_0 * u_sat - x_v[i]) - damping * v_v[i];
            let over = select(x_v[i] > v.xv_max, x_v[i] - v.xv_max, select(x_v[i] < -v.xv_max, x_v[i] + v.xv_max, 0.0));
            a[i] = drive - stop2 * over;
        }
        a
    }

    /// [`LegModel::evaluate`] for six legs at once (commands `u`, piston positions `x`
    /// and velocities `x_dot`), without the orifice flows.
    pub fn evaluate_six(&self, s: &LegLanes, u: &Lanes, x: &Lanes, x_dot: &Lanes) -> LegRateLanes {
        let mut out = LegRateLanes::default();
        self.evaluate_six_into(s, u, x, x_dot, &mut out);
        out
    }

    /// [`Self::evaluate_six`] into `out` (the right-hand side's form: no copy).
    #[inline(always)]
    pub fn evaluate_six_into(&self, s: &LegLanes, u: &Lanes, x: &Lanes, x_dot: &Lanes, out: &mut LegRateLanes) {
        out.rate.x_v = s.v_v;
        out.rate.v_v = self.spool_accelerations(u, &s.x_v, &s.v_v);
        let stop = if self.in_working_range(s, x) {
            self.working_pressure_rates(s, x, x_dot, &mut out.rate);
            [0.0; LANES]
        } else {
            self.pressure_rates(s, x, x_dot, &mut out.rate);
            self.stop_forces(x, x_dot)
        };
        self.forces_with_stops(s, x_dot, &stop, &mut out.force);
    }

    /// The actuator forces alone (N), as [`Self::evaluate_six`] gives them
    /// ([`LegModel::actuator_force`] for six legs).
    pub fn actuator_forces_six(&self, s: &LegLanes, x: &Lanes, x_dot: &Lanes) -> Lanes {
        let mut forces = [0.0; LANES];
        self.forces_with_stops(s, x_dot, &self.stop_forces(x, x_dot), &mut forces);
        forces
    }

    /// `A1 p_A − A2 p_B − F_f(ẋ) + F_stop`, the friction's exp and tanh vectorized.
    #[inline(always)]
    fn forces_with_stops(&self, s: &LegLanes, x_dot: &Lanes, stop: &Lanes, forces: &mut Lanes) {
        let (c, f) = (&self.cylinder, &self.friction);
        let stribeck_amplitude = f.f_s - f.f_c;
        for i in 0..LANES {
            // Friction::force
            let r = x_dot[i] * f.inv_v_s;
            let decay = lane_math::exp_nonpositive(-r * r);
            let sign = lane_math::tanh(x_dot[i] * f.inv_v_eps);
            let friction = (f.f_c + stribeck_amplitude * decay) * sign + f.b * x_dot[i];
            // Cylinder::pressure_force − friction + Cylinder::stop_force
            forces[i] = c.a1 * s.p_a[i] - c.a2 * s.p_b[i] - friction + stop[i];
        }
    }

    /// End-stop cushion forces (N) ([`super::Cylinder::stop_force`]).
    #[inline(always)]
    fn stop_forces(&self, x: &Lanes, x_dot: &Lanes) -> Lanes {
        let c = &self.cylinder;
        let inv_depth = 1.0 / c.stop_damping_depth;
        let mut stop = [0.0; LANES];
        for i in 0..LANES {
            let (xi, vi) = (x[i], x_dot[i]);
            let below = xi < 0.0;
            let depth = select(below, -xi, xi - c.stroke);
            let rate = select(below, -vi, vi);
            let fade = min(depth * inv_depth, 1.0);
            let cushion = max(c.k_stop * depth + c.c_stop * rate * fade, 0.0);
            stop[i] = select(below, cushion, select(xi > c.stroke, -cushion, 0.0));
        }
        stop
    }

    /// Whether every leg is where the regularizations are idle: spool within its limit,
    /// both land drops beyond the laminar transition, both chambers above the
    /// cavitation band and below the relief valves' cracking pressure, piston off its end
    /// stops. There the general pass's selects all pick the plain law, so
    /// [`Self::working_pressure_rates`] gives the same numbers with a third of the work.
    #[inline(always)]
    fn in_working_range(&self, s: &LegLanes, x: &Lanes) -> bool {
        let (v, c) = (&self.valve, &self.cylinder);
        let inv_band = 1.0 / c.cavitation_band;
        let mut working = true;
        for i in 0..LANES {
            let (p_a, p_b) = (s.p_a[i], s.p_b[i]);
            let (drop_a, drop_b) = land_drops(v, s.x_v[i] >= 0.0, p_a, p_b);
            working &= (s.x_v[i].abs() <= v.xv_max)
                & (drop_a.abs() >= v.root.p_tr)
                & (drop_b.abs() >= v.root.p_tr)
                & ((p_a - c.p_cav) * inv_band >= 1.0)
                & ((p_b - c.p_cav) * inv_band >= 1.0)
                & (p_a - c.p_relief <= 0.0)
                & (p_b - c.p_relief <= 0.0)
                & (x[i] >= 0.0)
                & (x[i] <= c.stroke);
        }
        working
    }

    /// The pressure rates where [`Self::in_working_range`] holds: turbulent orifices,
    /// the full bulk modulus, no relief flow, chamber volumes above their floor.
    #[inline(always)]
    fn working_pressure_rates(&self, s: &LegLanes, x: &Lanes, x_dot: &Lanes, rate: &mut LegLanes) {
        let (v, c) = (&self.valve, &self.cylinder);
        for i in 0..LANES {
            let (p_a, p_b, vi) = (s.p_a[i], s.p_b[i], x_dot[i]);
            let k = v.flow_gain * s.x_v[i];
            let (drop_a, drop_b) = land_drops(v, s.x_v[i] >= 0.0, p_a, p_b);
            let q_a = k * drop_a.abs().sqrt().copysign(drop_a);
            let q_b = -k * drop_b.abs().sqrt().copysign(drop_b);
            let v_a = c.v_0a + c.a1 * x[i];
            let v_b = c.v_0b + c.a2 * (c.stroke - x[i]);
            let internal = c.c_ip * (p_a - p_b);
            let net_a = q_a - c.a1 * vi - internal - c.c_ep * p_a;
            let net_b = q_b + c.a2 * vi + internal - c.c_ep * p_b;
            rate.p_a[i] = c.bulk_modulus / v_a * net_a;
            rate.p_b[i] = c.bulk_modulus / v_b * net_b;
        }
    }

    /// The pressure rates with every regularization.
    #[inline(always)]
    fn pressure_rates(&self, s: &LegLanes, x: &Lanes, x_dot: &Lanes, rate: &mut LegLanes) {
        let (v, c) = (&self.valve, &self.cylinder);
        let root = &v.root;
        let (v_a_floor, v_b_floor) = (0.1 * c.v_0a, 0.1 * c.v_0b);
        let inv_band = 1.0 / c.cavitation_band;
        let relief_half_inv_width = 0.5 / c.relief_width;
        let inv_refill = 1.0 / super::cylinder::REFILL_FLOW;
        for i in 0..LANES {
            let (p_a, p_b, xi, vi) = (s.p_a[i], s.p_b[i], x[i], x_dot[i]);
            // Orifices (ServoValve::flows).
            let opening = min(max(s.x_v[i], -v.xv_max), v.xv_max);
            let k = v.flow_gain * opening;
            let (drop_a, drop_b) = land_drops(v, opening >= 0.0, p_a, p_b);
            let signed_root = |dp: f64| {
                let a = dp.abs();
                let r = dp * root.inv_p_tr;
                select(a >= root.p_tr, a.sqrt().copysign(dp), root.sqrt_p_tr * (1.25 * r - 0.25 * r * r * r))
            };
            let q_a = k * signed_root(drop_a);
            let q_b = -k * signed_root(drop_b);
            // Chambers (Cylinder::pressure_rates).
            let v_a = max(c.v_0a + c.a1 * xi, v_a_floor);
            let v_b = max(c.v_0b + c.a2 * (c.stroke - xi), v_b_floor);
            let internal = c.c_ip * (p_a - p_b);
            let relief = |p: f64| {
                let z = p - c.p_relief;
                let fade_in = c.relief_gain * z * z * relief_half_inv_width;
                let open = c.relief_gain * (z - 0.5 * c.relief_width);
                select(z <= 0.0, 0.0, select(z < c.relief_width, fade_in, open))
            };
            let net_a = q_a - c.a1 * vi - internal - c.c_ep * p_a - relief(p_a);
            let net_b = q_b + c.a2 * vi + internal - c.c_ep * p_b - relief(p_b);
            let modulus = |p: f64, net: f64| {
                let e = c.bulk_modulus;
                let xi = (p - c.p_cav) * inv_band;
                let softened = select(xi >= 1.0, e, select(xi > 0.0, e * xi * (2.0 - xi), 0.0));
                let s = min(net * inv_refill, 1.0);
                let refill = s * s * (3.0 - 2.0 * s);
                select(net <= 0.0, softened, softened + (e - softened) * refill)
            };
            rate.p_a[i] = modulus(p_a, net_a) / v_a * net_a;
            rate.p_b[i] = modulus(p_b, net_b) / v_b * net_b;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::HydraulicParams;
    use super::*;

    /// A small reproducible generator (xorshift), uniform in [0, 1).
    struct Uniform(u64);
    impl Uniform {
        fn next(&mut self) -> f64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
        fn within(&mut self, lo: f64, hi: f64) -> f64 {
            lo + (hi - lo) * self.next()
        }
        /// Mostly working values, but often right at a branch's edge.
        fn around(&mut self, lo: f64, hi: f64, edges: &[f64]) -> f64 {
            if self.next() < 0.3 {
                let e = edges[(self.next() * edges.len() as f64) as usize];
                e + (hi - lo) * 1e-6 * (self.next() - 0.5) * if self.next() < 0.3 { 0.0 } else { 1.0 }
            } else {
                self.within(lo, hi)
            }
        }
    }

    /// Compares `rounds` random six-leg evaluations with the scalar leg, every other one
    /// with all six legs in the working range (so both passes are held to it); returns
    /// how many took the working-range pass.
    fn assert_six_equal_scalar(leg: &LegModel, rng: &mut Uniform, rounds: usize) -> usize {
        let (v, c, f) = (leg.valve, leg.cylinder, leg.friction);
        let mut working_rounds = 0;
        for round in 0..rounds {
            let mut s = LegLanes::default();
            let (mut u, mut x, mut x_dot) = ([0.0; LANES], [0.0; LANES], [0.0; LANES]);
            for i in 0..LANES {
                let xm = v.xv_max;
                s.x_v[i] = rng.around(-1.1 * xm, 1.1 * xm, &[-xm, 0.0, xm]);
                s.v_v[i] = rng.within(-1.0, 1.0);
                let band_top = c.p_cav + c.cavitation_band;
                let edges = [c.p_cav, band_top, v.p_t, v.p_s, c.p_relief, c.p_relief + c.relief_width, v.p_t + v.p_transition, v.p_s - v.p_transition];
                s.p_a[i] = rng.around(c.p_cav - 1e5, c.p_relief + 1e6, &edges);
                s.p_b[i] = rng.around(c.p_cav - 1e5, c.p_relief + 1e6, &edges);
                u[i] = rng.around(-1.5 * v.u_max, 1.5 * v.u_max, &[-v.u_max, 0.0, v.u_max]);
                x[i] = rng.around(-2e-3, c.stroke + 2e-3, &[0.0, c.stroke, -c.stop_damping_depth, c.stroke + c.stop_damping_depth]);
                let tanh_edge = 20.0 * f.v_eps;
                x_dot[i] = rng.around(-0.5, 0.5, &[0.0, -tanh_edge, tanh_edge, -f.v_s, f.v_s]);
                if round % 2 == 1 {
                    s.x_v[i] = rng.within(-xm, xm);
                    s.p_a[i] = rng.within(band_top + v.p_transition, v.p_s - v.p_transition);
                    s.p_b[i] = rng.within(band_top + v.p_transition, v.p_s - v.p_transition);
                    x[i] = rng.within(0.0, c.stroke);
                }
            }
            working_rounds += leg.in_working_range(&s, &x) as usize;
            let six = leg.evaluate_six(&s, &u, &x, &x_dot);
            assert_eq!(leg.actuator_forces_six(&s, &x, &x_dot), six.force, "the forces alone are the evaluation's");
            for i in 0..LANES {
                let state = LegState { x_v: s.x_v[i], v_v: s.v_v[i], p_a: s.p_a[i], p_b: s.p_b[i] };
                let one = leg.evaluate(&state, u[i], x[i], x_dot[i]);
                let lane = [six.rate.x_v[i], six.rate.v_v[i], six.rate.p_a[i], six.rate.p_b[i], six.force[i]];
                let scalar = [one.d_state.x_v, one.d_state.v_v, one.d_state.p_a, one.d_state.p_b, one.force];
                assert_eq!(lane, scalar, "lane {i}: {state:?}, u {}, x {}, x_dot {}", u[i], x[i], x_dot[i]);
            }
        }
        working_rounds
    }

    #[test]
    fn six_lanes_equal_the_scalar_legs_bit_for_bit() {
        let mut rng = Uniform(0x9e37_79b9_7f4a_7c15);
        let working = assert_six_equal_scalar(&LegModel::new(&HydraulicParams::default()).unwrap(), &mut rng, 20_000);
        assert!((9_000..=10_100).contains(&working), "{working} of 20000 rounds in the working range");
        // Other friction levels (none, no Stribeck peak, a dip instead of a peak, huge).
        for (f_c, f_s) in [(0.0, 250.0), (150.0, 150.0), (128.0, 250.0), (300.0, 100.0), (1e-3, 1e5)] {
            let p = HydraulicParams { f_c, f_s, ..HydraulicParams::default() };
            assert_six_equal_scalar(&LegModel::new(&p).unwrap(), &mut rng, 2_000);
        }
    }

}
