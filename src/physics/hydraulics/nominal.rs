//! The controllers' nominal hydraulics (MODEL.md section 4, "Nominal hydraulic relations").
//!
//! # Derivation (checked against MODEL.md; it agrees, and adds the retraction branch)
//!
//! Per-chamber model, without the cavitation/relief extras: with `Q_B,out = −Q_B`,
//! ```text
//! Q_A     = A1 ẋ + C_ip (p_A − p_B) + C_ep p_A + (V_A/E) ṗ_A
//! Q_B,out = A2 ẋ + C_ip (p_A − p_B) − C_ep p_B − (V_B/E) ṗ_B
//! ```
//! Load flow `q_L = (Q_A + n Q_B,out)/(1 + n²)` with `n = A2/A1`:
//! ```text
//! q_L = A1 ẋ + [ (1+n) C_ip (p_A − p_B) + C_ep (p_A − n p_B) + (V_A ṗ_A − n V_B ṗ_B)/E ] / (1+n²)
//! ```
//! exactly (`A2 = n A1`, so `A1 ẋ (1+n²)/(1+n²)`), and `C_ep (p_A − n p_B) = C_ep p_L`.
//! To write it in `p_L = p_A − n p_B` alone, use the steady, leak-free pressure relation
//! the two lands impose (`Q_B,out = n Q_A` with matched lands, `p_t = 0`):
//! - extending (`x_v ≥ 0`): `p_B = n² (p_s − p_A)`, hence
//!   `p_A = (p_L + n³ p_s)/(1+n³)`, `p_B = n² (p_s − p_L)/(1+n³)`,
//!   `p_A − p_B = [(1+n²) p_L − n² (1−n) p_s]/(1+n³)`;
//! - retracting (`x_v < 0`): `p_s − p_B = n² p_A`, hence
//!   `p_A = (p_L + n p_s)/(1+n³)`, `p_B = (p_s − n² p_L)/(1+n³)`,
//!   `p_A − p_B = [(1+n²) p_L − (1−n) p_s]/(1+n³)`.
//!
//! Substituting, with `(1+n)(1−n) = 1−n²`:
//! ```text
//! c_lc            = (1+n) C_ip/(1+n³) + C_ep/(1+n²)                 (both branches)
//! c_lic (extend)  = −n² (1−n²) C_ip / ((1+n²)(1+n³))               (= MODEL.md)
//! c_lic (retract) = −(1−n²) C_ip / ((1+n²)(1+n³))  = c_lic(extend)/n²
//! ```
//! In both branches `p_s` is constant, so `ṗ_A = ṗ_L/(1+n³)` and `ṗ_B = −n² ṗ_L/(1+n³)`,
//! and `(V_A ṗ_A − n V_B ṗ_B)/E = (V_A + n³ V_B) ṗ_L/((1+n³) E)`:
//! ```text
//! C_v = (V_A + n³ V_B) / ((1+n²)(1+n³) E)                          (both branches, = MODEL.md)
//! ```
//! and at mid-stroke without dead volumes (`V_A = A1 S/2`, `V_B = n A1 S/2`):
//! `C_v = (1+n⁴) A1 S / (2 (1+n²)(1+n³) E)`, the paper's eq (17) coefficient.
//!
//! Orifice law in `p_L`: extending, `q_L = Q_A = C_d w x_v √(2/ρ (p_s − p_A))` with
//! `p_s − p_A = (p_s − p_L)/(1+n³)`; retracting, `p_A = (n p_s + p_L)/(1+n³)`; this is
//! MODEL.md's law. Its slopes: `k_q = ∂q_L/∂u = k_0 C_d w √(2 Δ/(ρ(1+n³)))` and
//! `k_c = −∂q_L/∂p_L = |q_L| / (2 Δ)`, where `Δ = p_s − p_L` (extending) or `n p_s + p_L`
//! (retracting). At `p_L = 0` the retracting `k_q` is `√n` times the extending one.

use super::{HydraulicParamError, HydraulicParams};

/// Slopes of the linearized valve, eq (21): `q_L ≈ k_q u − k_c p_L` (around the point).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ValveGains {
    /// Flow gain `∂q_L/∂u` (m³/(s·V)).
    pub k_q: f64,
    /// Flow–pressure coefficient `−∂q_L/∂p_L` (m³/(s·Pa)), ≥ 0.
    pub k_c: f64,
}

/// Nominal load-flow model of one leg, as a controller holds it (its own parameters,
/// which need not equal the plant's). The section-4 relations assume `p_t = 0`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NominalHydraulics {
    pub a1: f64,
    pub a2: f64,
    /// `n = A2/A1`.
    pub n: f64,
    pub p_s: f64,
    pub bulk_modulus: f64,
    pub stroke: f64,
    pub v_0a: f64,
    pub v_0b: f64,
    pub k_0: f64,
    pub u_max: f64,
    /// `C_d w √(2/ρ)`.
    pub flow_gain: f64,
    /// Floor on the land drop used in the gains (Pa): keeps `k_q > 0` and `k_c` finite
    /// when `p_L` reaches the stall pressure.
    pub min_drop: f64,
    /// `c_lc` (m³/(s·Pa)), both branches.
    pub c_lc: f64,
    /// `c_lic` of the extending branch (MODEL.md's).
    pub c_lic_extend: f64,
    /// `c_lic` of the retracting branch.
    pub c_lic_retract: f64,
}

impl NominalHydraulics {
    pub fn new(p: &HydraulicParams) -> Result<Self, HydraulicParamError> {
        p.validate()?;
        let n = p.area_ratio();
        let (n2, n3) = (n * n, n * n * n);
        Ok(Self {
            a1: p.a1,
            a2: p.a2,
            n,
            p_s: p.p_s,
            bulk_modulus: p.bulk_modulus,
            stroke: p.stroke,
            v_0a: p.v_0a,
            v_0b: p.v_0b,
            k_0: p.k_0,
            u_max: p.u_max,
            flow_gain: p.orifice_gain(),
            min_drop: p.p_transition,
            c_lc: (1.0 + n) * p.c_ip / (1.0 + n3) + p.c_ep / (1.0 + n2),
            c_lic_extend: -n2 * (1.0 - n2) * p.c_ip / ((1.0 + n2) * (1.0 + n3)),
            c_lic_retract: -(1.0 - n2) * p.c_ip / ((1.0 + n2) * (1.0 + n3)),
        })
    }

    /// `p_L = p_A − n p_B` (Pa).
    #[inline]
    pub fn load_pressure(&self, p_a: f64, p_b: f64) -> f64 {
        p_a - self.n * p_b
    }

    /// `q_L = (Q_A + n Q_B,out)/(1+n²)` from the flows into the chambers (`Q_B,out = −Q_B`).
    #[inline]
    #[cfg(test)]
    pub fn load_flow(&self, q_a: f64, q_b: f64) -> f64 {
        (q_a - self.n * q_b) / (1.0 + self.n * self.n)
    }

    /// `c_lic` of the branch the motion is in (`extending`: `x_v ≥ 0`).
    #[inline]
    pub fn c_lic(&self, extending: bool) -> f64 {
        if extending {
            self.c_lic_extend
        } else {
            self.c_lic_retract
        }
    }

    /// `C_v = (V_A + n³ V_B)/((1+n²)(1+n³)E)` at piston position `x` (m from the retracted
    /// end), with the dead volumes.
    #[inline]
    pub fn c_v(&self, x: f64) -> f64 {
        let x = x.max(0.0).min(self.stroke);
        let v_a = self.v_0a + self.a1 * x;
        let v_b = self.v_0b + self.a2 * (self.stroke - x);
        let (n2, n3) = (self.n * self.n, self.n * self.n * self.n);
        (v_a + n3 * v_b) / ((1.0 + n2) * (1.0 + n3) * self.bulk_modulus)
    }

    /// `C_v` at mid-stroke with the dead volumes.
    #[cfg(test)]
    pub fn c_v_mid_stroke(&self) -> f64 {
        self.c_v(0.5 * self.stroke)
    }

    /// The paper's `C_v = (1+n⁴) A1 S/(2(1+n²)(1+n³)E)`: mid-stroke, no dead volumes.
    #[cfg(test)]
    pub fn c_v_paper(&self) -> f64 {
        let n = self.n;
        (1.0 + n.powi(4)) * self.a1 * self.stroke / (2.0 * (1.0 + n * n) * (1.0 + n.powi(3)) * self.bulk_modulus)
    }

    /// Land drop `Δ` of the branch: `p_s − p_L` extending, `n p_s + p_L` retracting
    /// (may be ≤ 0 beyond stall).
    #[inline]
    fn drop(&self, extending: bool, p_l: f64) -> f64 {
        if extending {
            self.p_s - p_l
        } else {
            self.n * self.p_s + p_l
        }
    }

    /// Section-4 orifice law `q_L(u, p_L)` (m³/s), command saturated at `±u_max`; zero
    /// beyond stall (negative drop) instead of a reverse flow.
    #[cfg(test)]
    pub fn valve_load_flow(&self, u: f64, p_l: f64) -> f64 {
        let u = u.max(-self.u_max).min(self.u_max);
        let x_v = self.k_0 * u;
        let drop = self.drop(x_v >= 0.0, p_l).max(0.0);
        self.flow_gain * x_v * (drop / (1.0 + self.n.powi(3))).sqrt()
    }

    /// Flow gain `k_q` of the extending branch at load pressure `p_L` (m³/(s·V)).
    pub fn k_q_extend(&self, p_l: f64) -> f64 {
        self.linearize(1.0, p_l).k_q
    }

    /// Flow gain `k_q` of the retracting branch at load pressure `p_L` (m³/(s·V)).
    #[cfg(test)]
    pub fn k_q_retract(&self, p_l: f64) -> f64 {
        self.linearize(-1.0, p_l).k_q
    }

    /// `k_q`, `k_c` of the orifice law at command `u` (its sign picks the branch; `u = 0`
    /// gives the extending `k_q` and `k_c = 0`, the critically centred null) and load
    /// pressure `p_L`. The drop is floored at `min_drop`, so `k_q > 0` always.
    pub fn linearize(&self, u: f64, p_l: f64) -> ValveGains {
        let u = u.max(-self.u_max).min(self.u_max);
        let drop = self.drop(u >= 0.0, p_l).max(self.min_drop);
        let root = (drop / (1.0 + self.n.powi(3))).sqrt();
        let k_q = self.k_0 * self.flow_gain * root;
        let k_c = (k_q * u).abs() / (2.0 * drop);
        ValveGains { k_q, k_c }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::hydraulics::{LegModel, LegState};

    fn nominal() -> NominalHydraulics {
        NominalHydraulics::new(&HydraulicParams::default()).unwrap()
    }

    #[test]
    fn k_q_matches_model_md_numbers() {
        let nh = nominal();
        let ext = nh.k_q_extend(0.0);
        let ret = nh.k_q_retract(0.0);
        assert!((ext / 2.28e-4 - 1.0).abs() < 0.005, "k_q extend {ext}");
        assert!((ret / ext - (0.0015f64 / 0.0031).sqrt()).abs() < 1e-12);
        assert!((ret / 1.59e-4 - 1.0).abs() < 0.005, "k_q retract {ret}");
        // The symmetric-cylinder value lies between: k_0 C_d w √(p_s/ρ) ≈ 1.70e-4.
        let sym = 1e-4 * 0.61 * 0.0305 * (7.3e6f64 / 870.0).sqrt();
        assert!(ret < sym && sym < ext && (sym / 1.70e-4 - 1.0).abs() < 0.005);
        // At p_L = 0 the null has k_c = 0 (critically centred).
        assert_eq!(nh.linearize(0.0, 0.0).k_c, 0.0);
    }

    /// `k_q`, `k_c` must be the slopes of the plant's own orifice model, evaluated with the
    /// chamber pressures the load pressure implies (steady relation of each branch).
    #[test]
    fn k_q_and_k_c_are_the_slopes_of_the_plant_orifice_law() {
        let p = HydraulicParams::default();
        let nh = nominal();
        let leg = LegModel::new(&p).unwrap();
        let n = nh.n;
        let n3 = n * n * n;
        let plant_q_l = |u: f64, p_l: f64| {
            let (p_a, p_b) = if u >= 0.0 {
                ((p_l + n3 * p.p_s) / (1.0 + n3), n * n * (p.p_s - p_l) / (1.0 + n3))
            } else {
                ((p_l + n * p.p_s) / (1.0 + n3), (p.p_s - n * n * p_l) / (1.0 + n3))
            };
            let (q_a, q_b) = leg.valve.flows(p.k_0 * u, p_a, p_b);
            nh.load_flow(q_a, q_b)
        };
        for (u, p_l) in [(3.0, 1e6), (8.0, -2e6), (-3.0, 1e6), (-6.0, -5e5)] {
            let (du, dp) = (1e-4, 10.0);
            let fd_kq = (plant_q_l(u + du, p_l) - plant_q_l(u - du, p_l)) / (2.0 * du);
            let fd_kc = -(plant_q_l(u, p_l + dp) - plant_q_l(u, p_l - dp)) / (2.0 * dp);
            let g = nh.linearize(u, p_l);
            assert!((g.k_q / fd_kq - 1.0).abs() < 1e-6, "u {u} p_L {p_l}: {} vs {fd_kq}", g.k_q);
            assert!((g.k_c / fd_kc - 1.0).abs() < 1e-5, "u {u} p_L {p_l}: {} vs {fd_kc}", g.k_c);
            // And the nominal law itself equals the plant's flow there.
            assert!((nh.valve_load_flow(u, p_l) / plant_q_l(u, p_l) - 1.0).abs() < 1e-12);
        }
    }

    /// The leakage coefficients must reproduce the plant's chamber model: with the valve
    /// closed and the piston at rest, the plant's pressure rates are pure leakage, and
    /// `−(V_A ṗ_A − n V_B ṗ_B)/(E (1+n²))` is then the leakage part of `q_L`, which eq (17)
    /// writes `c_lc p_L + c_lic p_s` on each branch's pressure relation.
    #[test]
    fn leakage_coefficients_reproduce_the_chamber_model() {
        // Larger leakages than the defaults, and external leakage, to exercise every term.
        let p = HydraulicParams { c_ep: 5e-14, c_ip: 3e-12, ..HydraulicParams::default() };
        let nh = NominalHydraulics::new(&p).unwrap();
        let leg = LegModel::new(&p).unwrap();
        let n = nh.n;
        let x = 0.2;
        let (v_a, v_b) = leg.cylinder.volumes(x);
        for extending in [true, false] {
            // (p_L keeps both chambers above the cavitation band, where E_eff = E)
            for p_l in [-4e5, 0.0, 2e6] {
                let n3 = n * n * n;
                let (p_a, p_b) = if extending {
                    ((p_l + n3 * p.p_s) / (1.0 + n3), n * n * (p.p_s - p_l) / (1.0 + n3))
                } else {
                    ((p_l + n * p.p_s) / (1.0 + n3), (p.p_s - n * n * p_l) / (1.0 + n3))
                };
                let s = LegState { x_v: 0.0, v_v: 0.0, p_a, p_b };
                let d = leg.derivative(&s, 0.0, x, 0.0);
                let leak_q_l = -(v_a * d.p_a - n * v_b * d.p_b) / (p.bulk_modulus * (1.0 + n * n));
                let nominal = nh.c_lc * nh.load_pressure(p_a, p_b) + nh.c_lic(extending) * p.p_s;
                assert!((leak_q_l - nominal).abs() < 1e-9 * leak_q_l.abs().max(1e-12), "{extending} {p_l}: {leak_q_l} vs {nominal}");
            }
        }
        // MODEL.md's printed extending-branch c_lic, evaluated independently.
        let n2 = n * n;
        let model_md = -n2 * (1.0 - n2) * p.c_ip / ((1.0 + n2) * (1.0 + n * n2));
        assert!((nh.c_lic_extend - model_md).abs() < 1e-12 * model_md.abs());
        assert!((nh.c_lic_retract * n2 - model_md).abs() < 1e-12 * model_md.abs());
    }

    #[test]
    fn c_v_general_form_reduces_to_the_papers_without_dead_volumes() {
        let mut p = HydraulicParams::default();
        let with_dead = NominalHydraulics::new(&p).unwrap();
        p.v_0a = 1e-12;
        p.v_0b = 1e-12;
        let nh = NominalHydraulics::new(&p).unwrap();
        assert!((nh.c_v_mid_stroke() / nh.c_v_paper() - 1.0).abs() < 1e-6);
        // Paper's value at the defaults, by hand: n = 0.48387, (1+n⁴) = 1.05482,
        // (1+n²) = 1.23413, (1+n³) = 1.11329 → 1.05482·0.0031·0.74/(2·1.23413·1.11329·7e8) = 1.2580e-12
        assert!((nh.c_v_paper() / 1.2580e-12 - 1.0).abs() < 1e-3, "{}", nh.c_v_paper());
        // Dead volumes add (V_0A + n³ V_0B)/((1+n²)(1+n³)E).
        let n = nh.n;
        let extra = (1e-4 + n.powi(3) * 1e-4) / ((1.0 + n * n) * (1.0 + n.powi(3)) * 7e8);
        assert!((with_dead.c_v_mid_stroke() - nh.c_v_paper() - extra).abs() < 1e-6 * extra);
    }
}
