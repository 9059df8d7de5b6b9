//! PDFC, the paper's baseline: joint-space PD with friction compensation (MODEL.md section 4).
//!
//! ```text
//! u_i = (A1 / k_q) [ K_p e_i + K_d ė_i + κ_ff l̇_d,i + q_f,i / A1 ]
//! q_f,i = (k_c + c_lc) Δp_f,i + C_v (Δp_f,i(t) − Δp_f,i(t − Δt)) / Δt,   Δp_f,i = F̂_f(l̇_d,i) / A1
//! ```
//! `e = l_d − l`, `ė = l̇_d − l̇` (filtered difference of the lengths), `κ_ff` the velocity
//! feed-forward weight (0 by default: the paper's baseline has none, 1 is full feed-forward).
//!
//! Friction compensation as a valve command: the seals take `F̂_f(l̇_d)` of the actuator
//! force, so the load pressure must carry an extra `Δp_f = F̂_f/A1` (eq 18). A valve does not
//! set a pressure, it sets a flow; the flow that produces and holds that extra pressure is,
//! by the nominal load-flow relation (17)/(21), `q_f = (k_c + c_lc) Δp_f + C_v d(Δp_f)/dt`:
//! the valve's pressure droop plus leakage, and the oil that must be compressed when the
//! friction reverses (the lost motion `C_v ΔΔp_f / A1 ≈ 0.08 mm` at a reversal with the
//! defaults). The derivative is the backward difference of a function of the exact
//! reference, so it needs no filter. `F̂_f` is the controller's nominal Stribeck model,
//! evaluated at the desired rate (the measured one would chatter at reversals).

//!
//! # Exact derivatives
//!
//! Generic over the scalar as AFLC ([`LawScalar`]): at `f64` the command, in dual numbers
//! its directional derivative with respect to this sample's inputs, the previous sample
//! held fixed; `F̂_f`, `k_c` and `C_v` enter with their analytic slopes ([`super::scalar`]).

use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

use super::scalar::{self, constants, load_pressure, LawScalar};
use super::{Command, ControlError, ControlLaw, DesiredLengths, Measurement, RateFilter, Reference, SensorMemory};
use crate::physics::hydraulics::{Friction, NominalHydraulics};
use crate::physics::mechanics::Joints;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PdfcParams {
    pub joints: Joints,
    pub nominal: NominalHydraulics,
    /// Nominal friction model `F̂_f`.
    pub friction: Friction,
    /// Nominal flow gain `k_q` (m³/(s·V)).
    pub k_q: f64,
    /// Proportional gain `K_p` (1/s).
    pub k_p: f64,
    /// Derivative gain `K_d` (–): `K_d ė` is a velocity.
    pub k_d: f64,
    /// Velocity feed-forward weight `κ_ff` (–), 0 = the paper's baseline.
    pub velocity_feedforward: f64,
    pub length_filter: RateFilter,
}

/// Defaults: `K_p` from a closed-loop gain scan (documented in the PDFC FMU's documentation
/// and `tests/closed_loop.rs`): the largest gain with margin before the surge/pitch hydraulic
/// mode goes unstable (≈ 25 /s).
pub const DEFAULT_K_P: f64 = 20.0;
pub const DEFAULT_K_D: f64 = 0.0;

impl PdfcParams {
    pub fn new(joints: Joints, nominal: NominalHydraulics, friction: Friction) -> Self {
        Self {
            joints,
            nominal,
            friction,
            k_q: nominal.k_q_extend(0.0),
            k_p: DEFAULT_K_P,
            k_d: DEFAULT_K_D,
            velocity_feedforward: 0.0,
            length_filter: RateFilter { corner: super::aflc::DEFAULT_FILTER_CORNER },
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(bound(serialize = "S: Serialize", deserialize = "S: DeserializeOwned"))]
pub struct PdfcMemory<S: LawScalar = f64> {
    pub sensors: SensorMemory<S>,
    /// `Δp_f = F̂_f(l̇_d)/A1` at the previous sample (Pa).
    pub friction_pressure: [S; 6],
}

impl PdfcMemory {
    /// This memory as constants in `S` (a derivative holds the previous sample fixed).
    pub fn constant<S: LawScalar>(&self) -> PdfcMemory<S> {
        PdfcMemory { sensors: self.sensors.constant(), friction_pressure: constants(&self.friction_pressure) }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pdfc {
    pub params: PdfcParams,
}

impl Pdfc {
    pub fn new(params: PdfcParams) -> Self {
        Self { params }
    }

    /// At rest: no friction before the first sample.
    pub fn memory_at_rest<S: LawScalar>(&self, m: &Measurement<S>) -> PdfcMemory<S> {
        let nh = &self.params.nominal;
        let p_l = std::array::from_fn(|i| load_pressure(nh, m.p_a[i], m.p_b[i]));
        PdfcMemory { sensors: SensorMemory::at_rest(m.length, p_l), friction_pressure: [S::zero(); 6] }
    }

    pub fn compute<S: LawScalar>(
        &self,
        memory: &PdfcMemory<S>,
        time: f64,
        reference: &Reference<S>,
        m: &Measurement<S>,
    ) -> Result<(Command<S>, PdfcMemory<S>), ControlError> {
        let p = &self.params;
        let nh = &p.nominal;
        let desired = DesiredLengths::new(&p.joints, reference)?;
        let p_l: [S; 6] = std::array::from_fn(|i| load_pressure(nh, m.p_a[i], m.p_b[i]));
        // The pressure rate is not used; the length filter serves for both.
        let (l_rate, _) = memory.sensors.rates(time, &m.length, &p_l, p.length_filter, p.length_filter);
        let dt = memory.sensors.time.filter(|&t| time > t).map(|t| time - t);
        let to_volts = nh.a1 / p.k_q;
        let x0 = p.joints.min_length();
        let mut out = Command { length_ref: desired.length, ..Command::zeros() };
        let mut friction_pressure = [S::zero(); 6];
        for i in 0..6 {
            let e = desired.length[i] - m.length[i];
            let e_dot = desired.rate[i] - l_rate[i];
            let dp_f = scalar::friction_force(&p.friction, desired.rate[i]) / nh.a1;
            let u_prev = memory.sensors.u[i];
            let k_c = scalar::k_c(nh, u_prev, p_l[i]);
            let build = match dt {
                Some(dt) => scalar::c_v(nh, m.length[i] - x0) * (dp_f - memory.friction_pressure[i]) / dt,
                None => S::zero(),
            };
            let q_f = (k_c + nh.c_lc) * dp_f + build;
            let v = e * p.k_p + e_dot * p.k_d + desired.rate[i] * p.velocity_feedforward + q_f / nh.a1;
            out.u[i] = (v * to_volts).saturate(nh.u_max);
            out.e[i] = e;
            friction_pressure[i] = dp_f;
        }
        let sensors = SensorMemory::after(time, m.length, l_rate, p_l, [S::zero(); 6], out.u);
        Ok((out, PdfcMemory { sensors, friction_pressure }))
    }
}

impl ControlLaw for Pdfc {
    type Memory = PdfcMemory;
    type Output = Command;

    fn memory_at_rest(&self, m: &Measurement) -> Result<PdfcMemory, ControlError> {
        Ok(Pdfc::memory_at_rest::<f64>(self, m))
    }

    fn compute(&self, memory: &PdfcMemory, time: f64, reference: &Reference, m: &Measurement) -> Result<(Command, PdfcMemory), ControlError> {
        Pdfc::compute(self, memory, time, reference, m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::DesiredLegs;
    use crate::physics::hydraulics::HydraulicParams;
    use crate::physics::mechanics::Geometry;
    use nalgebra::Vector6;

    fn pdfc(k_d: f64, ff: f64) -> Pdfc {
        let joints = Geometry::default().joints().unwrap();
        let hp = HydraulicParams::default();
        let nominal = NominalHydraulics::new(&hp).unwrap();
        let mut p = PdfcParams::new(joints, nominal, Friction::new(&hp));
        p.k_d = k_d;
        p.velocity_feedforward = ff;
        Pdfc::new(p)
    }

    /// At rest, the reference at rest: pure P on the leg error, no friction.
    #[test]
    fn p_part_by_hand() {
        let c = pdfc(0.0, 0.0);
        let m0 = Measurement { length: [1.830; 6], p_a: [3.0e6; 6], p_b: [4.0e6; 6] };
        let mut m = m0;
        m.length[4] = 1.8315; // e = −1.5 mm
        let (out, _) = c.compute(&c.memory_at_rest(&m0), 0.0, &Reference::home(), &m).unwrap();
        let n: f64 = 0.0015 / 0.0031;
        let k_q = 1e-4 * 0.61 * 0.0305 * (2.0 * 7.3e6 / (870.0 * (1.0 + n * n * n))).sqrt();
        let expected = 0.0031 / k_q * 20.0 * -1.5e-3;
        assert!((out.u[4] - expected).abs() < 1e-9, "{} vs {expected}", out.u[4]);
        assert!(out.u[0].abs() < 1e-12);
    }

    /// Second sample with a moving reference: D on the filtered rate, feed-forward, and the
    /// friction flow (leakage part plus the pressure build-up from the rest state).
    #[test]
    fn pd_feedforward_and_friction_by_hand() {
        let (k_d, ff) = (0.3, 0.5);
        let c = pdfc(k_d, ff);
        let dt = 1e-3;
        let m0 = Measurement { length: [1.830; 6], p_a: [3.0e6; 6], p_b: [4.0e6; 6] };
        let r = Reference { pose_dot: Vector6::new(0.0, 0.0, 0.05, 0.0, 0.0, 0.0), ..Reference::home() };
        let (_, mem) = c.compute(&c.memory_at_rest(&m0), 0.0, &Reference::home(), &m0).unwrap();
        let mut m1 = m0;
        m1.length[0] = 1.83002; // raw rate 0.02 m/s
        let (out, _) = c.compute(&mem, dt, &r, &m1).unwrap();
        let nh = &c.params.nominal;
        let i = 0;
        let d = DesiredLegs::new(&c.params.joints, &r).unwrap();
        let a = (-2.0 * std::f64::consts::PI * 100.0 * dt).exp();
        let l_rate = (1.0 - a) * 0.02;
        let e = 1.830 - 1.83002;
        let e_dot = d.rate[i] - l_rate;
        // Stribeck by hand: [F_c + (F_s − F_c) e^{−(v/v_s)²}] tanh(v/v_ε) + b v
        let v = d.rate[i];
        let f_f = (150.0 + 100.0 * (-(v / 0.01f64).powi(2)).exp()) * (v / 1e-3).tanh() + 800.0 * v;
        let dp_f = f_f / 0.0031;
        // k_c at the previous command (0 at rest) is 0; C_v at x = l − (l0 − S/2).
        let c_v = nh.c_v(1.83002 - (1.830 - 0.37));
        let q_f = nh.c_lc * dp_f + c_v * dp_f / dt;
        let expected = nh.a1 / c.params.k_q * (20.0 * e + k_d * e_dot + ff * v + q_f / 0.0031);
        assert!((out.u[i] - expected).abs() < 1e-9, "{} vs {expected}", out.u[i]);
    }
}
