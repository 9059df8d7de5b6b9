//! AFLC, the paper's approximate feedback linearization (MODEL.md section 4):
//!
//! ```text
//! u_i = (A1 / k_q) [ l̇_d,i + K_p1 e_i + h_i(t) ]                          (23)
//! h_i(t) = k_i H_i(t − Δt)                                                 (27)
//! H_i = [ (k_c + c_lc) p_L,i + c_lic p_s + C_v ṗ_L,i ] / A1      (m/s)     (25)
//! k_i = exp(−(|e_i|/e_max + |ė_i|/ė_max))                                  (29)
//! k_i = 1 if |e_i| < ε and |ė_i| < ε̇, else 0                               (28, "and")
//! ```
//! `e = l_d − l`, `ė = l̇_d − l̇` with `l̇` the filtered difference of the measured lengths.
//! `H(t − Δt)` is evaluated at the previous sample, from that sample's measured pressures:
//! `p_L = p_A − n p_B`, `ṗ_L` its filtered difference, `k_c` the slope of the controller's
//! nominal valve law at the previous command and load pressure, `c_lic` of the branch that
//! command was in, `C_v` at the measured piston position.
//!
//! The time-delay-estimation form ([`HForm::TimeDelay`], Youcef-Toumi & Ito 1990) uses
//! the same command relation backwards, `(k_q/A1) u = l̇ + H`, over the last interval:
//! `H(t − Δt) = (k_q/A1) u(t − Δt) − l̇(t − Δt)`, where `u(t − Δt)` is the command held over
//! `[t − Δt, t)` and `l̇(t − Δt)` the filtered rate over that same interval (the difference
//! `l(t) − l(t − Δt)`: the motion that command produced). It absorbs any flow-gain error
//! (the valve's extend/retract asymmetry, a mis-tuned `k_q`) that eq (25) cannot see.
//!
//! Every coefficient is the controller's own nominal value (`k_q` and [`NominalHydraulics`]),
//! not the plant's.
//!
//! # Two additions the plant needs at 1 ms (findings, not in the paper; 0 turns each off)
//!
//! Used as printed (`h = k H(t − Δt)`), both forms destabilize the plant of MODEL.md at
//! 1 ms within a second on surge, sway, roll and pitch, for any `K_p1` from 6 to 25 /s
//! (closed-loop scan, `tests/closed_loop.rs`, `scan`). Eq (25)'s `k_c p_L` term cancels the
//! valve's flow–pressure droop, which is the main damping of the lightly damped hydraulic
//! modes (the surge/pitch modes are the softest: PDFC alone goes unstable there at
//! `K_p` ≈ 25 /s), and `C_v ṗ_L` cancels the oil compliance a sample late; the time-delay
//! form is a velocity integrator of gain `1/Δt` behind the 80 Hz valve. Hence:
//!
//! - `h_filter`: `H` passes a first-order low-pass (exact discretization, default 20 Hz):
//!   the slowly varying part of `H` (load pressure, leakage, flow-gain error) survives, the
//!   part at the hydraulic modes does not;
//! - `pressure_damping` `K_pf` (default 1e-7 (m/s)/Pa, with its 5 Hz high-pass): active
//!   damping, `−K_pf (p_L − p̄_L)` inside the bracket of eq (23): the classical dynamic
//!   pressure feedback, a larger `k_c` at high frequency only. 1e-7 is ≈ `ζ_h` 0.3 by the
//!   linear estimate `k_c = 2 ζ A1² / √(K_h m)` with `K_pf = k_c/A1`; 3e-7 overdamps
//!   (errors of tens of mm).
//!
//! With the low-pass alone, 2 Hz is needed for stability, and then the time-delay estimate
//! adapts to a flow-gain error too slowly for the 2.5–3 Hz drives (a +20 % `k_q` error moved
//! the lag by 6.5°). With the damping, 20 Hz is stable on all six tests in both forms and
//! the time-delay form keeps its lag within 2° under a ±20 % `k_q` error.

//!
//! # Exact derivatives
//!
//! The law is generic over the scalar ([`LawScalar`]): at `f64` the command, in dual
//! numbers its directional derivative with respect to the inputs of this sample, the
//! memory (the previous sample) held fixed, or, before the first sample, the memory at
//! rest at these same inputs differentiated with them (what the FMU's outputs follow
//! there). See [`super::scalar`] for the branches at the non-smooth points.

use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

use super::scalar::{self, constants, load_pressure, LawScalar};
use super::{Command, ControlError, ControlLaw, DesiredLengths, LawOutput, Measurement, RateFilter, Reference, SensorMemory};
use crate::physics::hydraulics::NominalHydraulics;
use crate::physics::mechanics::Joints;

/// Which gain factor `k_i` scales `H`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Switch {
    /// Eq (29): `k = exp(−(|e|/e_max + |ė|/ė_max))`.
    Continuous { e_max: f64, e_dot_max: f64 },
    /// Eq (28) with "and": `k = 1` if `|e| < ε` and `|ė| < ε̇`, else 0.
    Hard { eps: f64, eps_dot: f64 },
}

impl Switch {
    #[inline]
    pub fn factor<S: LawScalar>(&self, e: S, e_dot: S) -> S {
        match *self {
            Switch::Continuous { e_max, e_dot_max } => (-(e.abs() / e_max + e_dot.abs() / e_dot_max)).exp(),
            Switch::Hard { eps, eps_dot } => {
                if e.value().abs() < eps && e_dot.value().abs() < eps_dot {
                    S::constant(1.0)
                } else {
                    S::constant(0.0)
                }
            }
        }
    }
}

/// How `H(t − Δt)` is estimated.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum HForm {
    /// Eq (25) from the previous sample's measured pressures (the paper's).
    Pressure,
    /// Time-delay estimation: `(k_q/A1) u(t − Δt) − l̇(t − Δt)`.
    TimeDelay,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AflcParams {
    pub joints: Joints,
    /// The controller's nominal hydraulics (`A1`, `n`, `p_s`, `c_lc`, `c_lic`, `C_v`, valve law).
    pub nominal: NominalHydraulics,
    /// Nominal flow gain `k_q` of eq (23) (m³/(s·V)).
    pub k_q: f64,
    /// `K_p1` (1/s), the same for every leg.
    pub k_p1: f64,
    pub switch: Switch,
    pub h_form: HForm,
    pub length_filter: RateFilter,
    pub pressure_filter: RateFilter,
    /// Low-pass on the estimate `H(t − Δt)` before it is used (corner in Hz; `∞` = none,
    /// the paper's exact form). See the module docs for why it is needed.
    pub h_filter: RateFilter,
    /// Optional active damping (not in the paper): `−K_pf (p_L − p̄_L)` added to the bracket
    /// of eq (23), `p̄_L` a first-order low-pass of `p_L` at `damping_filter` (so only the
    /// fast part of the load pressure feeds back, like a valve with a larger `k_c` at high
    /// frequency). `K_pf` in (m/s)/Pa; 0 = off (the paper's law).
    pub pressure_damping: f64,
    pub damping_filter: RateFilter,
}

/// Defaults (see the FMU documentation for how they were chosen).
pub const DEFAULT_K_P1: f64 = 20.0;
pub const DEFAULT_E_MAX: f64 = 0.02;
pub const DEFAULT_E_DOT_MAX: f64 = 0.2;
pub const DEFAULT_FILTER_CORNER: f64 = 100.0;
pub const DEFAULT_H_FILTER_CORNER: f64 = 20.0;
pub const DEFAULT_PRESSURE_DAMPING: f64 = 1e-7;
pub const DEFAULT_DAMPING_FILTER_CORNER: f64 = 5.0;

impl AflcParams {
    /// The defaults on the given geometry and nominal hydraulics; `k_q` is the nominal valve's
    /// extending flow gain at `p_L = 0`.
    pub fn new(joints: Joints, nominal: NominalHydraulics) -> Self {
        Self {
            joints,
            nominal,
            k_q: nominal.k_q_extend(0.0),
            k_p1: DEFAULT_K_P1,
            switch: Switch::Continuous { e_max: DEFAULT_E_MAX, e_dot_max: DEFAULT_E_DOT_MAX },
            h_form: HForm::Pressure,
            length_filter: RateFilter { corner: DEFAULT_FILTER_CORNER },
            pressure_filter: RateFilter { corner: DEFAULT_FILTER_CORNER },
            h_filter: RateFilter { corner: DEFAULT_H_FILTER_CORNER },
            pressure_damping: DEFAULT_PRESSURE_DAMPING,
            damping_filter: RateFilter { corner: DEFAULT_DAMPING_FILTER_CORNER },
        }
    }
}

/// AFLC's memory: the shared sensor memory and eq (25)'s `H` at the previous sample.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(bound(serialize = "S: Serialize", deserialize = "S: DeserializeOwned"))]
pub struct AflcMemory<S: LawScalar = f64> {
    pub sensors: SensorMemory<S>,
    /// `H` of eq (25) evaluated at the previous sample (m/s).
    pub h_pressure: [S; 6],
    /// The low-passed estimate of `H` used at the previous sample (m/s).
    pub h_filtered: [S; 6],
    /// Low-passed load pressure `p̄_L` of the optional damping term (Pa).
    pub p_l_slow: [S; 6],
}

impl AflcMemory {
    /// This memory as constants in `S` (a derivative holds the previous sample fixed).
    pub fn constant<S: LawScalar>(&self) -> AflcMemory<S> {
        AflcMemory {
            sensors: self.sensors.constant(),
            h_pressure: constants(&self.h_pressure),
            h_filtered: constants(&self.h_filtered),
            p_l_slow: constants(&self.p_l_slow),
        }
    }
}

/// One AFLC sample: the command and its diagnostics.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AflcCommand<S: LawScalar = f64> {
    pub command: Command<S>,
    /// `h = k H(t − Δt)` (m/s).
    pub h: [S; 6],
    /// Switch factor `k` (–).
    pub k: [S; 6],
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aflc {
    pub params: AflcParams,
}

impl Aflc {
    pub fn new(params: AflcParams) -> Self {
        Self { params }
    }

    /// Eq (25) at one leg: `[(k_c + c_lc) p_L + c_lic p_s + C_v ṗ_L] / A1`, with `k_c` and the
    /// `c_lic` branch at the command `u` the valve was given, `C_v` at piston position `x`.
    #[inline]
    pub fn h_eq25<S: LawScalar>(&self, u: S, p_l: S, p_l_rate: S, x: S) -> S {
        let nh = &self.params.nominal;
        let k_c = scalar::k_c(nh, u, p_l);
        ((k_c + nh.c_lc) * p_l + S::constant(nh.c_lic(u.value() >= 0.0) * nh.p_s) + scalar::c_v(nh, x) * p_l_rate) / nh.a1
    }

    /// The memory before the first sample: at rest with these measurements (no command yet).
    pub fn memory_at_rest<S: LawScalar>(&self, m: &Measurement<S>) -> AflcMemory<S> {
        let nh = &self.params.nominal;
        let p_l: [S; 6] = std::array::from_fn(|i| load_pressure(nh, m.p_a[i], m.p_b[i]));
        let x0 = self.params.joints.min_length();
        let h_pressure = std::array::from_fn(|i| self.h_eq25(S::zero(), p_l[i], S::zero(), m.length[i] - x0));
        let h_filtered = match self.params.h_form {
            HForm::Pressure => h_pressure,
            HForm::TimeDelay => [S::zero(); 6],
        };
        AflcMemory { sensors: SensorMemory::at_rest(m.length, p_l), h_pressure, h_filtered, p_l_slow: p_l }
    }

    /// The command for the inputs at `time` and the memory after this sample.
    pub fn compute<S: LawScalar>(
        &self,
        memory: &AflcMemory<S>,
        time: f64,
        reference: &Reference<S>,
        m: &Measurement<S>,
    ) -> Result<(AflcCommand<S>, AflcMemory<S>), ControlError> {
        let p = &self.params;
        let nh = &p.nominal;
        let desired = DesiredLengths::new(&p.joints, reference)?;
        let p_l: [S; 6] = std::array::from_fn(|i| load_pressure(nh, m.p_a[i], m.p_b[i]));
        let (l_rate, p_l_rate) = memory.sensors.rates(time, &m.length, &p_l, p.length_filter, p.pressure_filter);
        let to_volts = nh.a1 / p.k_q;
        let x0 = p.joints.min_length();
        let mut out = AflcCommand { command: Command::zeros(), h: [S::zero(); 6], k: [S::zero(); 6] };
        let mut h_pressure = [S::zero(); 6];
        let mut h_filtered = [S::zero(); 6];
        // The H filter's pole for this sample; before the first sample the estimate is
        // taken as steady (the filter state equals it).
        let h_pole = match memory.sensors.time {
            Some(t) if time > t && p.h_filter.corner.is_finite() => p.h_filter.pole(time - t),
            _ => 0.0,
        };
        let d_pole = match memory.sensors.time {
            Some(t) if time > t => p.damping_filter.pole(time - t),
            _ => 1.0,
        };
        let mut p_l_slow = [S::zero(); 6];
        for i in 0..6 {
            let e = desired.length[i] - m.length[i];
            let e_dot = desired.rate[i] - l_rate[i];
            let u_prev = memory.sensors.u[i];
            p_l_slow[i] = memory.p_l_slow[i] * d_pole + p_l[i] * (1.0 - d_pole);
            let damping = (p_l[i] - p_l_slow[i]) * p.pressure_damping;
            let h_raw = match p.h_form {
                HForm::Pressure => memory.h_pressure[i],
                HForm::TimeDelay => u_prev / to_volts - l_rate[i],
            };
            h_filtered[i] = memory.h_filtered[i] * h_pole + h_raw * (1.0 - h_pole);
            let k = p.switch.factor(e, e_dot);
            let h = k * h_filtered[i];
            let u = ((desired.rate[i] + e * p.k_p1 + h - damping) * to_volts).saturate(nh.u_max);
            h_pressure[i] = self.h_eq25(u_prev, p_l[i], p_l_rate[i], m.length[i] - x0);
            out.command.u[i] = u;
            out.command.e[i] = e;
            out.h[i] = h;
            out.k[i] = k;
        }
        out.command.length_ref = desired.length;
        let sensors = SensorMemory::after(time, m.length, l_rate, p_l, p_l_rate, out.command.u);
        Ok((out, AflcMemory { sensors, h_pressure, h_filtered, p_l_slow }))
    }
}

impl ControlLaw for Aflc {
    type Memory = AflcMemory;
    type Output = AflcCommand;

    fn memory_at_rest(&self, m: &Measurement) -> Result<AflcMemory, ControlError> {
        Ok(Aflc::memory_at_rest::<f64>(self, m))
    }

    fn compute(&self, memory: &AflcMemory, time: f64, reference: &Reference, m: &Measurement) -> Result<(AflcCommand, AflcMemory), ControlError> {
        Aflc::compute(self, memory, time, reference, m)
    }
}

impl LawOutput for AflcCommand {
    fn command(&self) -> &Command {
        &self.command
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::DesiredLegs;
    use crate::physics::hydraulics::HydraulicParams;
    use crate::physics::mechanics::Geometry;
    use nalgebra::Vector6;

    fn aflc(h_form: HForm) -> Aflc {
        let joints = Geometry::default().joints().unwrap();
        let nominal = NominalHydraulics::new(&HydraulicParams::default()).unwrap();
        Aflc::new(AflcParams { h_form, ..AflcParams::new(joints, nominal) })
    }

    /// Hand computation of one sample at home with the reference at rest, so `l_d = 1.830`
    /// and `l̇_d = 0` for every leg; legs 1 and 4 are displaced.
    #[test]
    fn first_sample_matches_eq23_by_hand() {
        let c = aflc(HForm::Pressure);
        let m0 = Measurement { length: [1.830; 6], p_a: [3.0e6; 6], p_b: [4.0e6; 6] };
        let memory = c.memory_at_rest(&m0);
        let mut m = m0;
        m.length[0] = 1.829; // e = +1 mm
        m.length[3] = 1.8325; // e = −2.5 mm
        let (out, _) = c.compute(&memory, 0.0, &Reference::home(), &m).unwrap();
        // A1/k_q with k_q = k_0 C_d w √(2 p_s/(ρ(1+n³))) (MODEL.md: ≈ 2.28e-4)
        let n: f64 = 0.0015 / 0.0031;
        let k_q = 1e-4 * 0.61 * 0.0305 * (2.0 * 7.3e6 / (870.0 * (1.0 + n * n * n))).sqrt();
        let to_v = 0.0031 / k_q;
        // H from the start pressures at rest: k_c(u = 0) = 0, ṗ_L = 0:
        // H = [c_lc p_L + c_lic p_s]/A1, p_L = 3e6 − n 4e6.
        let c_ip: f64 = 2e-13;
        let c_lc = (1.0 + n) * c_ip / (1.0 + n.powi(3));
        let c_lic = -n * n * (1.0 - n * n) * c_ip / ((1.0 + n * n) * (1.0 + n.powi(3)));
        let big_h = (c_lc * (3e6 - n * 4e6) + c_lic * 7.3e6) / 0.0031;
        // The first sample: ė = 0 (at rest), so k = exp(−|e|/0.02).
        for (i, e) in [(0, 1e-3), (1, 0.0), (3, -2.5e-3)] {
            let k = (-(f64::abs(e) / 0.02)).exp();
            let expected = to_v * (20.0 * e + k * big_h);
            assert!((out.command.u[i] - expected).abs() < 1e-9, "leg {i}: {} vs {expected}", out.command.u[i]);
            assert!((out.command.e[i] - e).abs() < 1e-12);
            assert!((out.k[i] - k).abs() < 1e-12);
        }
        // 1 mm at K_p1 = 20/s is 0.02 m/s, about 0.27 V.
        assert!((out.command.u[0] - 0.272).abs() < 0.002, "{}", out.command.u[0]);
    }

    /// Second sample: the filtered rates, `H(t − Δt)` from the first sample's pressures,
    /// and the time-delay form from the first sample's command.
    #[test]
    fn second_sample_uses_the_previous_pressures_and_command() {
        let dt = 1e-3;
        let m0 = Measurement { length: [1.830; 6], p_a: [3.0e6; 6], p_b: [4.0e6; 6] };
        let r = Reference { pose_dot: Vector6::new(0.0, 0.0, 0.1, 0.0, 0.0, 0.0), ..Reference::home() };
        let mut m1 = m0;
        m1.p_a[2] = 3.2e6; // ṗ_L raw = 2e8 Pa/s on leg 3
        m1.length[2] = 1.83005; // l̇ raw = 0.05 m/s
        for form in [HForm::Pressure, HForm::TimeDelay] {
            let c = aflc(form);
            let (first, mem1) = c.compute(&c.memory_at_rest(&m0), 0.0, &r, &m0).unwrap();
            let (second, _) = c.compute(&mem1, dt, &r, &m1).unwrap();
            let nh = &c.params.nominal;
            let to_v = nh.a1 / c.params.k_q;
            let a = (-2.0 * std::f64::consts::PI * 100.0 * dt).exp();
            let i = 2;
            // l_d, l̇_d by the shared inverse kinematics (tested on its own).
            let d1 = DesiredLegs::new(&c.params.joints, &r).unwrap();
            let l_rate = (1.0 - a) * 0.05;
            let e = d1.length[i] - m1.length[i];
            let e_dot = d1.rate[i] - l_rate;
            let k = (-(e.abs() / 0.02 + e_dot.abs() / 0.2)).exp();
            let u0 = first.command.u[i];
            // The H low-pass (20 Hz): h uses a_h H_f(prev) + (1 − a_h) H_raw.
            let a_h = (-2.0 * std::f64::consts::PI * 20.0 * dt).exp();
            // The damping: K_pf (p_L − p̄_L), p̄_L low-passed at 5 Hz from its rest value;
            // p_L moved by 2e5 Pa on this leg.
            let a_d = (-2.0 * std::f64::consts::PI * 5.0 * dt).exp();
            let damping = 1e-7 * (2e5 - (1.0 - a_d) * 2e5);
            let big_h = match form {
                // H at sample 1 (t = 0): k_c at the rest command 0 and p_L(0), ṗ_L(0) = 0;
                // the filter state was that same value (steady at rest), so it passes.
                HForm::Pressure => (nh.c_lc * (3e6 - nh.n * 4e6) + nh.c_lic(true) * 7.3e6) / nh.a1,
                // The first sample's estimate was 0 (at rest, no command yet).
                HForm::TimeDelay => a_h * 0.0 + (1.0 - a_h) * (u0 / to_v - l_rate),
            };
            let expected = to_v * (d1.rate[i] + 20.0 * e + k * big_h - damping);
            assert!((second.command.u[i] - expected).abs() < 1e-9, "{form:?}: {} vs {expected}", second.command.u[i]);
            assert!((second.h[i] - k * big_h).abs() < 1e-12);
        }
    }

    #[test]
    fn hard_switch_needs_both_small_and_output_saturates() {
        let s = Switch::Hard { eps: 1e-3, eps_dot: 1e-2 };
        assert_eq!(s.factor(5e-4, 5e-3), 1.0);
        assert_eq!(s.factor(5e-4, 2e-2), 0.0); // "and", not "or"
        assert_eq!(s.factor(2e-3, 5e-3), 0.0);
        let c = aflc(HForm::Pressure);
        let m = Measurement { length: [1.5; 6], p_a: [3.0e6; 6], p_b: [4.0e6; 6] };
        let (out, _) = c.compute(&c.memory_at_rest(&m), 0.0, &Reference::home(), &m).unwrap();
        assert_eq!(out.command.u, [10.0; 6]);
    }

    /// Every form and switch in dual numbers against Richardson differences of the `f64`
    /// law, after a sample (the memory held fixed), along a random direction of all inputs.
    #[test]
    fn dual_numbers_give_the_derivative_in_every_form_and_switch() {
        use num_dual::Dual64;
        let m0 = Measurement { length: [1.830; 6], p_a: [3.0e6; 6], p_b: [4.0e6; 6] };
        let r0 = Reference { pose_dot: Vector6::new(0.0, 0.0, 0.05, 0.1, 0.0, 0.0), ..Reference::home() };
        let dir: Vec<f64> = (0..36).map(|k| ((k * 7919) % 13) as f64 / 6.0 - 1.0).collect();
        let scale = |k: usize| match k / 6 {
            0 | 1 => 1e-3,
            2 => 1.0,
            3 => 1e-5,
            _ => 1e3,
        };
        let at = |x: &[f64]| {
            let v = |i: usize| Vector6::from_fn(|k, _| x[6 * i + k]);
            let a = |i: usize| std::array::from_fn::<f64, 6, _>(|k| x[6 * i + k]);
            (Reference { pose: v(0), pose_dot: v(1), pose_ddot: v(2) }, Measurement { length: a(3), p_a: a(4), p_b: a(5) })
        };
        let mut x0 = vec![0.0; 36];
        for i in 0..6 {
            x0[i] = [0.004, -0.003, 0.006, 0.01, -0.02, 0.015][i];
            x0[6 + i] = 0.05 * (i as f64 - 2.5);
            x0[18 + i] = 1.830 + 1e-3 * (i as f64 - 2.5) + 2e-3;
            x0[24 + i] = 3.0e6 + 1e5 * i as f64;
            x0[30 + i] = 4.0e6 - 1e5 * i as f64;
        }
        for (form, switch) in [
            (HForm::Pressure, Switch::Continuous { e_max: 0.02, e_dot_max: 0.2 }),
            (HForm::TimeDelay, Switch::Continuous { e_max: 0.02, e_dot_max: 0.2 }),
            (HForm::TimeDelay, Switch::Hard { eps: 0.05, eps_dot: 5.0 }),
        ] {
            let mut c = aflc(form);
            c.params.switch = switch;
            let (_, memory) = c.compute(&c.memory_at_rest(&m0), 0.0, &r0, &m0).unwrap();
            let outputs = |x: &[f64]| {
                let (r, m) = at(x);
                let out = c.compute(&memory, 1e-3, &r, &m).unwrap().0;
                [out.command.u, out.command.e, out.h, out.k].concat()
            };
            let (r, m) = at(&x0);
            let dual = |v: &Vector6<f64>, i: usize| Vector6::from_fn(|k, _| Dual64::new(v[k], dir[6 * i + k] * scale(6 * i + k)));
            let dual6 = |v: &[f64; 6], i: usize| std::array::from_fn(|k| Dual64::new(v[k], dir[6 * i + k] * scale(6 * i + k)));
            let rd = Reference { pose: dual(&r.pose, 0), pose_dot: dual(&r.pose_dot, 1), pose_ddot: dual(&r.pose_ddot, 2) };
            let md = Measurement { length: dual6(&m.length, 3), p_a: dual6(&m.p_a, 4), p_b: dual6(&m.p_b, 5) };
            let out = c.compute(&memory.constant(), 1e-3, &rd, &md).unwrap().0;
            let exact: Vec<f64> = [out.command.u, out.command.e, out.h, out.k].concat().iter().map(|d| d.eps).collect();
            let along = |s: f64| outputs(&x0.iter().enumerate().map(|(k, x)| x + s * dir[k] * scale(k)).collect::<Vec<_>>());
            let central = |h: f64| along(h).iter().zip(along(-h)).map(|(p, m)| (p - m) / (2.0 * h)).collect::<Vec<_>>();
            let (coarse, fine) = (central(1e-2), central(5e-3));
            let fd: Vec<f64> = fine.iter().zip(&coarse).map(|(f, c)| (4.0 * f - c) / 3.0).collect();
            let worst = exact.iter().zip(&fd).map(|(e, f)| (e - f).abs()).fold(0.0, f64::max);
            let size = exact.iter().fold(1e-8_f64, |m, e| m.max(e.abs()));
            assert!(worst <= 1e-6 * size, "{form:?} {switch:?}: {exact:?} vs {fd:?}");
            if let Switch::Hard { .. } = switch {
                assert!(out.k.iter().all(|k| k.eps == 0.0 && k.re == 1.0));
            }
        }
    }

    #[test]
    fn compute_is_pure_the_same_inputs_give_the_same_command() {
        let c = aflc(HForm::TimeDelay);
        let m = Measurement { length: [1.8301; 6], p_a: [3.0e6; 6], p_b: [4.0e6; 6] };
        let mem = c.memory_at_rest(&m);
        let (a, ma) = c.compute(&mem, 0.0, &Reference::home(), &m).unwrap();
        let (b, mb) = c.compute(&mem, 0.0, &Reference::home(), &m).unwrap();
        assert_eq!((a, ma), (b, mb));
    }
}
