//! Unsymmetrical cylinder: chamber volumes, pressure build-up with leakage, cavitation and
//! port relief, piston force and the cushioned end stops (MODEL.md section 3).

use super::HydraulicParams;
use crate::physics::scalar::{c, Scalar};

/// Effective bulk modulus at gauge pressure `p`: `E` above `p_cav + band`, `E ξ(2 − ξ)`
/// with `ξ = (p − p_cav)/band` inside the band, 0 at and below `p_cav`.
///
/// Why: aerated oil stiffens with pressure and its gas phase makes the mixture's modulus
/// vanish as the absolute pressure goes to zero (for the isothermal gas `E_gas = p_abs`).
/// The collapse is linear at `p_cav`, so near the bound `ṗ ≈ (2E/(V band)) (p − p_cav) q`:
/// the pressure approaches `p_cav` exponentially and never crosses it, and an explicit
/// Runge–Kutta step keeps it above too (the stability polynomial of RK4 is positive on the
/// real axis). C¹ at the top of the band, so normal operation is unaffected.
#[inline]
pub fn effective_bulk_modulus<T: Scalar>(e: f64, p: T, p_cav: f64, band: f64) -> T {
    // Times the reciprocal, as the six-lane evaluation does with it precomputed.
    let xi = (p - p_cav) * (1.0 / band);
    if xi.value() >= 1.0 {
        c(e)
    } else if xi.value() > 0.0 {
        xi * e * (c::<T>(2.0) - xi)
    } else {
        c(0.0)
    }
}

/// Net inflow (m³/s) above which a chamber in the cavitation band is stiff again.
///
/// Why: the band's softened modulus stands for vapour and released gas. They limit
/// how far the pressure falls while a chamber expands, but a chamber being filled
/// (net inflow) collapses its vapour at once and builds pressure with the oil's own
/// modulus. Without this, `E_eff(p_cav) = 0` would make `p_cav` absorbing: a chamber
/// that ever reached it could never build pressure again, and a leg with both
/// chambers there would slide freely. Small against working flows (≈ 1e-3 m³/s).
pub const REFILL_FLOW: f64 = 1e-6;

/// The bulk modulus a chamber at pressure `p` with net inflow `net` (m³/s) responds
/// with: [`effective_bulk_modulus`] while it expands or holds (`net ≤ 0`), blending to
/// the full `E` as the inflow reaches [`REFILL_FLOW`] (a C¹ smoothstep in `net`).
#[inline]
pub fn chamber_bulk_modulus<T: Scalar>(e: f64, p: T, net: T, p_cav: f64, band: f64) -> T {
    let softened = effective_bulk_modulus(e, p, p_cav, band);
    if net.value() <= 0.0 {
        return softened;
    }
    let s = (net * (1.0 / REFILL_FLOW)).min_c(1.0);
    let refill = s * s * (c::<T>(3.0) - s * 2.0);
    softened + (c::<T>(e) - softened) * refill
}

/// Flow (m³/s) through a port relief valve to tank at chamber pressure `p`:
/// `gain · (p − p_crack)` above cracking, with a quadratic fade-in of width `width`, so
/// the flow is C¹ in `p`.
#[inline]
pub fn relief_flow<T: Scalar>(p: T, p_crack: f64, gain: f64, width: f64) -> T {
    let z = p - p_crack;
    if z.value() <= 0.0 {
        c(0.0)
    } else if z.value() < width {
        z * gain * z * (0.5 / width)
    } else {
        (z - 0.5 * width) * gain
    }
}

/// Magnitude (≥ 0) of a cushion's restoring force for `penetration` (m, > 0 in contact)
/// and its rate (m/s, > 0 going deeper): `k δ + c δ̇ min(δ/depth, 1)`, never pulling.
/// The damping fades in over `depth` so the force is continuous at first contact.
#[inline]
pub fn cushion_force<T: Scalar>(penetration: T, rate: T, k: f64, damping: f64, depth: f64) -> T {
    if penetration.value() <= 0.0 {
        return c(0.0);
    }
    let fade = (penetration * (1.0 / depth)).min_c(1.0);
    (penetration * k + rate * damping * fade).max_c(0.0)
}

/// The cylinder and its chambers, precomputed from [`HydraulicParams`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cylinder {
    pub a1: f64,
    pub a2: f64,
    pub stroke: f64,
    pub v_0a: f64,
    pub v_0b: f64,
    pub bulk_modulus: f64,
    pub c_ip: f64,
    pub c_ep: f64,
    pub p_cav: f64,
    pub cavitation_band: f64,
    /// Cracking pressure of the port relief valves, `p_s + relief_margin` (Pa).
    pub p_relief: f64,
    pub relief_gain: f64,
    /// Fade-in width of the relief valves (Pa); the laminar-transition pressure.
    pub relief_width: f64,
    pub k_stop: f64,
    pub c_stop: f64,
    pub stop_damping_depth: f64,
}

impl Cylinder {
    pub fn new(p: &HydraulicParams) -> Self {
        Self {
            a1: p.a1,
            a2: p.a2,
            stroke: p.stroke,
            v_0a: p.v_0a,
            v_0b: p.v_0b,
            bulk_modulus: p.bulk_modulus,
            c_ip: p.c_ip,
            c_ep: p.c_ep,
            p_cav: p.p_cav,
            cavitation_band: p.cavitation_band,
            p_relief: p.p_s + p.relief_margin,
            relief_gain: p.relief_gain,
            relief_width: p.p_transition,
            k_stop: p.k_stop,
            c_stop: p.c_stop,
            stop_damping_depth: p.stop_damping_depth,
        }
    }

    /// Chamber volumes `(V_A, V_B) = (V_0A + A1 x, V_0B + A2 (S − x))` (m³). Floored at a
    /// tenth of the dead volume: only reachable centimetres deep into an end stop, it
    /// keeps `E/V` finite for any finite `x`.
    #[inline]
    pub fn volumes<T: Scalar>(&self, x: T) -> (T, T) {
        let v_a = (c::<T>(self.v_0a) + x * self.a1).max_c(0.1 * self.v_0a);
        let v_b = (c::<T>(self.v_0b) + (c::<T>(self.stroke) - x) * self.a2).max_c(0.1 * self.v_0b);
        (v_a, v_b)
    }

    /// Pressure rates `(ṗ_A, ṗ_B)` (Pa/s) for orifice flows `q_a`, `q_b` into the chambers:
    /// `ṗ_A = E_eff(p_A)/V_A · (Q_A − A1 ẋ − C_ip (p_A − p_B) − C_ep p_A − Q_relief(p_A))`,
    /// `ṗ_B = E_eff(p_B)/V_B · (Q_B + A2 ẋ + C_ip (p_A − p_B) − C_ep p_B − Q_relief(p_B))`.
    #[inline]
    pub fn pressure_rates<T: Scalar>(&self, q_a: T, q_b: T, p_a: T, p_b: T, x: T, x_dot: T) -> (T, T) {
        let (v_a, v_b) = self.volumes(x);
        let internal = (p_a - p_b) * self.c_ip;
        let relief = |p: T| relief_flow(p, self.p_relief, self.relief_gain, self.relief_width);
        let net_a = q_a - x_dot * self.a1 - internal - p_a * self.c_ep - relief(p_a);
        let net_b = q_b + x_dot * self.a2 + internal - p_b * self.c_ep - relief(p_b);
        let e = |p: T, net: T| chamber_bulk_modulus(self.bulk_modulus, p, net, self.p_cav, self.cavitation_band);
        (e(p_a, net_a) / v_a * net_a, e(p_b, net_b) / v_b * net_b)
    }

    /// Net pressure force on the piston `A1 p_A − A2 p_B` (N).
    #[inline]
    pub fn pressure_force<T: Scalar>(&self, p_a: T, p_b: T) -> T {
        p_a * self.a1 - p_b * self.a2
    }

    /// End-stop cushion force `F_stop(x, ẋ)` (N): outward below `x = 0`, inward beyond `S`.
    #[inline]
    pub fn stop_force<T: Scalar>(&self, x: T, x_dot: T) -> T {
        let cushion = |depth: T, rate: T| cushion_force(depth, rate, self.k_stop, self.c_stop, self.stop_damping_depth);
        if x.value() < 0.0 {
            cushion(-x, -x_dot)
        } else if x.value() > self.stroke {
            -cushion(x - self.stroke, x_dot)
        } else {
            c(0.0)
        }
    }

    /// Hydraulic stiffness `K_h = E (A1²/V_A + A2²/V_B)` (N/m) at piston position `x`,
    /// closed valve, full bulk modulus.
    #[cfg(test)]
    pub fn hydraulic_stiffness(&self, x: f64) -> f64 {
        let (v_a, v_b) = self.volumes(x);
        self.bulk_modulus * (self.a1 * self.a1 / v_a + self.a2 * self.a2 / v_b)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bulk_modulus_collapses_continuously_to_zero_at_cavitation() {
        let (e, p_cav, band) = (7e8, -1e5, 2e5);
        assert_eq!(effective_bulk_modulus(e, 5e6, p_cav, band), e);
        assert_eq!(effective_bulk_modulus(e, p_cav, p_cav, band), 0.0);
        assert_eq!(effective_bulk_modulus(e, p_cav - 1.0, p_cav, band), 0.0);
        assert!((effective_bulk_modulus(e, 0.0, p_cav, band) - 0.75 * e).abs() < 1.0);
        // C¹ at the top of the band, linear at the bottom.
        let top = p_cav + band;
        let slope_below = (e - effective_bulk_modulus(e, top - 1.0, p_cav, band)) / 1.0;
        assert!(slope_below.abs() < 1e-3 * e / band);
        let slope_bottom = effective_bulk_modulus(e, p_cav + 1.0, p_cav, band);
        assert!((slope_bottom - 2.0 * e / band).abs() < 1e-3 * e / band);
    }

    #[test]
    fn a_cavitated_chamber_that_is_filled_builds_pressure_again() {
        let (e, p_cav, band) = (7e8, -1e5, 2e5);
        // Expanding or holding at the bound: the barrier stays (no pressure change).
        assert_eq!(chamber_bulk_modulus(e, p_cav, -1e-3, p_cav, band), 0.0);
        assert_eq!(chamber_bulk_modulus(e, p_cav, 0.0, p_cav, band), 0.0);
        // Filled: the full modulus once the inflow reaches REFILL_FLOW, continuously.
        assert_eq!(chamber_bulk_modulus(e, p_cav, REFILL_FLOW, p_cav, band), e);
        let half = chamber_bulk_modulus(e, p_cav, 0.5 * REFILL_FLOW, p_cav, band);
        assert!((half - 0.5 * e).abs() < 1e-6 * e, "{half}");
        assert!(chamber_bulk_modulus(e, p_cav, 1e-3 * REFILL_FLOW, p_cav, band) < 1e-5 * e);
        // Outside the band nothing changes.
        assert_eq!(chamber_bulk_modulus(e, 5e6, 1e-3, p_cav, band), e);
        assert_eq!(chamber_bulk_modulus(e, 5e6, -1e-3, p_cav, band), e);

        // A closed leg whose two chambers sit at p_cav: pushing the piston in must build
        // pressure in A (compressed) and so resist, not slide freely.
        let p = HydraulicParams::default();
        let c = Cylinder::new(&p);
        let (dp_a, dp_b) = c.pressure_rates(0.0, 0.0, p.p_cav, p.p_cav, 0.5 * p.stroke, -0.01);
        let (v_a, _) = c.volumes(0.5 * p.stroke);
        assert!((dp_a - e * c.a1 * 0.01 / v_a).abs() < 1e-6 * dp_a, "compressed chamber: {dp_a}");
        assert_eq!(dp_b, 0.0, "the expanding chamber stays at the bound");
    }

    #[test]
    fn relief_and_cushion_are_continuous_and_never_pull() {
        assert_eq!(relief_flow(7.8e6, 7.8e6, 1.67e-9, 1e5), 0.0);
        assert!((relief_flow(7.8e6 + 1e6, 7.8e6, 1.67e-9, 1e5) - 1.67e-9 * (1e6 - 5e4)).abs() < 1e-15);
        assert!((relief_flow(7.8e6 + 1e5 + 1e-3, 7.8e6, 1.0, 1e5) - relief_flow(7.8e6 + 1e5 - 1e-3, 7.8e6, 1.0, 1e5)).abs() < 1e-2);
        assert_eq!(cushion_force(0.0, 1.0, 1e8, 1e5, 1e-4), 0.0);
        assert!((cushion_force(1e-9, 1.0, 1e8, 1e5, 1e-4) - (0.1 + 1.0)).abs() < 1e-9); // k δ + c δ̇ δ/depth
        assert_eq!(cushion_force(1e-4, -10.0, 1e8, 1e5, 1e-4), 0.0); // leaving fast: no suction
        let c = Cylinder::new(&HydraulicParams::default());
        assert!(c.stop_force(-1e-3, 0.0) > 0.0 && c.stop_force(c.stroke + 1e-3, 0.0) < 0.0);
        assert_eq!(c.stop_force(0.3, 5.0), 0.0);
    }
}
