//! Servo valve: second-order spool and the four-way, critically centred, matched orifice
//! bridge (MODEL.md section 3).

use super::HydraulicParams;
use crate::physics::scalar::{c, Scalar};

/// `sign(Δp) √|Δp|`, with the root near zero drop replaced by the odd cubic
/// `√p_tr (5r − r³)/4`, `r = Δp/p_tr`, for `|Δp| < p_tr` (laminar transition).
///
/// The cubic matches the root's value and slope at `|Δp| = p_tr`, so the result is C¹,
/// monotone, and Lipschitz with constant `1.25/√p_tr` (the slope at zero). Beyond `p_tr`
/// it is the exact turbulent root, so the orifice law holds exactly at working drops.
/// `p_tr <= 0` gives the plain signed root.
///
/// `1/p_tr` and `√p_tr` are precomputed (the right-hand side takes two roots per leg).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RegularizedRoot {
    pub p_tr: f64,
    pub inv_p_tr: f64,
    pub sqrt_p_tr: f64,
}

impl RegularizedRoot {
    /// The root for the transition pressure `p_tr` (Pa).
    pub fn new(p_tr: f64) -> Self {
        Self { p_tr, inv_p_tr: 1.0 / p_tr, sqrt_p_tr: p_tr.max(0.0).sqrt() }
    }

    /// The regularized `sign(Δp) √|Δp|` (Pa^½).
    #[inline]
    pub fn eval<T: Scalar>(&self, dp: T) -> T {
        let a = dp.abs();
        if a.value() >= self.p_tr {
            // `signum(Δp) √|Δp|` as a choice of sign (the same bits for f64).
            if dp.value() >= 0.0 {
                a.sqrt()
            } else {
                -a.sqrt()
            }
        } else {
            let r = dp * self.inv_p_tr;
            (r * 1.25 - r * 0.25 * r * r) * self.sqrt_p_tr
        }
    }
}

/// Spool dynamics and orifice flows of one valve, precomputed from [`HydraulicParams`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ServoValve {
    pub omega: f64,
    pub zeta: f64,
    pub k_0: f64,
    pub u_max: f64,
    pub xv_max: f64,
    /// Natural frequency of the spool's limit spring (rad/s).
    pub omega_stop: f64,
    /// `C_d w √(2/ρ)`.
    pub flow_gain: f64,
    pub p_s: f64,
    pub p_t: f64,
    pub p_transition: f64,
    /// The regularized root at `p_transition`.
    pub root: RegularizedRoot,
}

impl ServoValve {
    pub fn new(p: &HydraulicParams) -> Self {
        Self {
            omega: p.omega_v,
            zeta: p.zeta_v,
            k_0: p.k_0,
            u_max: p.u_max,
            xv_max: p.xv_max,
            omega_stop: p.omega_spool_stop,
            flow_gain: p.orifice_gain(),
            p_s: p.p_s,
            p_t: p.p_t,
            p_transition: p.p_transition,
            root: RegularizedRoot::new(p.p_transition),
        }
    }

    /// Spool acceleration `ẍ_v = ω_v² (k_0 u_sat − x_v) − 2 ζ_v ω_v ẋ_v` plus the limit spring.
    ///
    /// The command saturates at `±u_max` (a hard clamp: `u` is an input, constant over an
    /// integration step, so the kink never reaches the integrator). With the defaults
    /// `k_0 u_max = x_v,max`, so the spool is driven at most to its limit; the ζ_v < 1
    /// overshoot is caught by a stiff linear spring `−ω_stop² (|x_v| − x_v,max)` beyond
    /// the limit — continuous and piecewise linear in the state, so any ODE integrator
    /// handles it, with no state projection the integrator would have to know about.
    #[inline]
    pub fn spool_acceleration<T: Scalar>(&self, u: T, x_v: T, v_v: T) -> T {
        // `clamp` would propagate NaN anyway; max/min keep a NaN command from panicking.
        let u_sat = u.max_c(-self.u_max).min_c(self.u_max);
        let drive = (u_sat * self.k_0 - x_v) * (self.omega * self.omega) - v_v * (2.0 * self.zeta * self.omega);
        let over = if x_v.value() > self.xv_max {
            x_v - self.xv_max
        } else if x_v.value() < -self.xv_max {
            x_v + self.xv_max
        } else {
            c(0.0)
        };
        drive - over * (self.omega_stop * self.omega_stop)
    }

    /// Orifice flows `(Q_A, Q_B)` into chambers A and B (m³/s), MODEL.md section 3:
    /// - `x_v ≥ 0`: `Q_A = K x_v √(p_s − p_A)`, `Q_B = −K x_v √(p_B − p_t)`
    /// - `x_v < 0`: `Q_A = K x_v √(p_A − p_t)`, `Q_B = −K x_v √(p_s − p_B)`
    ///
    /// with `K = C_d w √(2/ρ)`, the opening clamped to `±x_v,max` (the ports are fully
    /// uncovered there), and the regularized signed root, so a negative drop reverses
    /// the flow. Both branches vanish at `x_v = 0`: continuous and Lipschitz in `x_v`.
    #[inline]
    pub fn flows<T: Scalar>(&self, x_v: T, p_a: T, p_b: T) -> (T, T) {
        let opening = x_v.max_c(-self.xv_max).min_c(self.xv_max);
        let k = opening * self.flow_gain;
        let root = |dp: T| self.root.eval(dp);
        if opening.value() >= 0.0 {
            (k * root(c::<T>(self.p_s) - p_a), -k * root(p_b - self.p_t))
        } else {
            (k * root(p_a - self.p_t), -k * root(c::<T>(self.p_s) - p_b))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn valve() -> ServoValve {
        ServoValve::new(&HydraulicParams::default())
    }

    #[test]
    fn rated_flow_is_100_lpm_at_7_mpa_total_drop() {
        let v = valve();
        // Full spool, 3.5 MPa across each land: p_A = p_s − 3.5 MPa, p_B = p_t + 3.5 MPa.
        let (q_a, q_b) = v.flows(1e-3, v.p_s - 3.5e6, v.p_t + 3.5e6);
        let lpm = 100.0 / 60_000.0;
        assert!((q_a / lpm - 1.0).abs() < 0.02, "Q_A = {} L/min", q_a * 60_000.0);
        assert!((-q_b / lpm - 1.0).abs() < 0.02, "Q_B = {} L/min", q_b * 60_000.0);
        // Beyond the limit the opening does not grow.
        assert_eq!(v.flows(1.2e-3, v.p_s - 3.5e6, 3.5e6), (q_a, q_b));
    }

    #[test]
    fn regularized_root_is_exact_beyond_transition_and_c1_at_it() {
        let p = 1e5;
        for dp in [1e5, 2e5, 3.5e6, -4e5] {
            let exact = f64::signum(dp) * f64::abs(dp).sqrt();
            assert!((RegularizedRoot::new(p).eval(dp) - exact).abs() < 1e-9 * exact.abs());
        }
        // Value and slope continuous at the joint (one-sided differences).
        let h = 1.0;
        let inside = (RegularizedRoot::new(p).eval(p) - RegularizedRoot::new(p).eval(p - h)) / h;
        let outside = (RegularizedRoot::new(p).eval(p + h) - RegularizedRoot::new(p).eval(p)) / h;
        assert!((inside - outside).abs() < 1e-3 * outside, "{inside} vs {outside}");
        assert!((RegularizedRoot::new(p).eval(p - 1e-9) - p.sqrt()).abs() < 1e-6);
        // Odd and monotone.
        let mut prev = f64::NEG_INFINITY;
        for i in -2000..=2000 {
            let dp = i as f64 * 150.0;
            let f = RegularizedRoot::new(p).eval(dp);
            assert_eq!(f, -RegularizedRoot::new(p).eval(-dp));
            assert!(f > prev);
            prev = f;
        }
    }

    #[test]
    fn orifice_flow_is_lipschitz_across_zero_drop_and_zero_opening() {
        let v = valve();
        // Across zero drop on the supply land (p_A → p_s) at full opening: the slope
        // dQ_A/dp_A must stay bounded by the regularization's 1.25 K x_v / √p_tr.
        let bound = 1.25 * v.flow_gain * v.xv_max / v.p_transition.sqrt();
        let h = 50.0;
        let mut max_slope: f64 = 0.0;
        let mut p_a = v.p_s - 3e5;
        while p_a < v.p_s + 3e5 {
            let s = (v.flows(v.xv_max, p_a + h, 2e6).0 - v.flows(v.xv_max, p_a, 2e6).0).abs() / h;
            max_slope = max_slope.max(s);
            p_a += 777.0;
        }
        assert!(max_slope <= bound * 1.0001, "{max_slope} > {bound}");
        assert!(max_slope > 0.9 * bound, "slope near zero drop should reach the bound");
        // Across zero drop on the tank land (p_B → p_t), same bound; reverse flow below.
        let below = v.flows(v.xv_max, 3e6, v.p_t - 1e3).1;
        assert!(below > 0.0, "p_B below tank must draw oil in from tank");
        // Across x_v = 0 at large drops: continuous (both branches → 0) and the slope
        // dQ/dx_v bounded by K √(largest drop).
        let (p_a, p_b) = (5e6, 2e6);
        let kmax = v.flow_gain * (v.p_s - v.p_t).sqrt();
        let hx = 1e-9;
        let mut x = -2e-6;
        while x < 2e-6 {
            let (a0, b0) = v.flows(x, p_a, p_b);
            let (a1, b1) = v.flows(x + hx, p_a, p_b);
            assert!(((a1 - a0) / hx).abs() <= kmax && ((b1 - b0) / hx).abs() <= kmax);
            x += 1.3e-8;
        }
        assert_eq!(v.flows(0.0, p_a, p_b), (0.0, 0.0));
        let (qa, qb) = v.flows(-1e-15, p_a, p_b);
        assert!(qa.abs() <= kmax * 1e-15 && qb.abs() <= kmax * 1e-15);
    }

    #[test]
    fn spool_settles_at_k0_u_and_saturates() {
        let v = valve();
        // Static: ẍ_v = 0 at x_v = k_0 u for |u| ≤ u_max, and at k_0 u_max beyond.
        assert!(v.spool_acceleration(3.0, 3e-4, 0.0).abs() < 1e-9);
        assert!(v.spool_acceleration(50.0, 1e-3, 0.0).abs() < 1e-9);
        // Step from −u_max to +u_max: RK4 on the spool alone; the limit spring keeps the
        // overshoot (ζ = 0.7 would give 4.6 % of the 2 mm step = 9 % of x_v,max) small.
        let dt = 1e-6;
        let (mut x, mut vv) = (-1e-3, 0.0);
        let mut x_peak: f64 = 0.0;
        for _ in 0..50_000 {
            let f = |x: f64, vv: f64| (vv, v.spool_acceleration(10.0, x, vv));
            let k1 = f(x, vv);
            let k2 = f(x + 0.5 * dt * k1.0, vv + 0.5 * dt * k1.1);
            let k3 = f(x + 0.5 * dt * k2.0, vv + 0.5 * dt * k2.1);
            let k4 = f(x + dt * k3.0, vv + dt * k3.1);
            x += dt / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
            vv += dt / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
            x_peak = x_peak.max(x);
        }
        assert!(x_peak < 1.02e-3, "spool overshoot to {x_peak}");
        assert!((x - 1e-3).abs() < 1e-8);
    }
}
