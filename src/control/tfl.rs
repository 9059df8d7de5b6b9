//! TFL, traditional feedback linearization (computed force, MODEL.md section 4, eq 19 with
//! the sign of G as in eq 12), realized through a pressure loop that inverts the nominal
//! hydraulics (eq 22):
//!
//! ```text
//! q  = FK(l_meas)  (Newton–Raphson from the last pose),   q̄̇ = J_l⁻¹ l̇   (l̇ filtered)
//! e_q = (c_d − c, rotvec(R_d Rᵀ)),   ė_q = q̄̇_d − q̄̇
//! F_Ld = J_l⁻ᵀ [ M(q)(q̄̈_d + K_d ė_q + K_p e_q) + C(q, q̄̇) q̄̇ − G(q) ] + F̂_f(l̇)      (19)
//! p_Ld = F_Ld / A1                                  (A1 p_L = A1 p_A − A2 p_B, eq 18)
//! ṗ_L,cmd = K_f (p_Ld − p_L)                         (first-order pressure loop)
//! q_Ld = A1 l̇ + c_lc p_L + c_lic p_s + C_v ṗ_L,cmd   (17)
//! u = q_Ld / k_q(p_L)                                (22)
//! ```
//! `k_q(p_L)` is the nominal orifice law's gain on the branch of `q_Ld`'s sign
//! (`k_0 C_d w √(Δ/(ρ(1+n³)))`, `Δ = p_s − p_L` or `n p_s + p_L`); since the law is linear
//! in `u` at fixed `p_L`, dividing by it is eq (22)'s `(k_c + c_lc) p_L` form without the
//! linearization error. A mis-tuned nominal `k_q` scales that law (see `k_q_scale`).
//! `G` here is the generalized gravity force (`[m_p g; 0] + …`, g pointing down), so
//! `−G` is the support the legs must supply, as in eq (12).
//!
//! Why `K_f` = 200 /s and `K_d` = 180 /s (ζ = 0.75), not 250 /s and 240 /s (ζ = 1): with
//! those, surge, sway and pitch held a limit cycle at 43–44 Hz, 15–18 bar RMS in the
//! chambers and 2.1–2.5 V on the valves (the worst leg's narrow RMS above 15 Hz, the
//! closed loop at 1 ms). It is the velocity loop `M K_d ė` closed through the pressure
//! loop: `ė` comes from the filtered difference of the sampled lengths, the force from a
//! pressure loop whose crossover (`K_f` ≈ 40 Hz) sits under the valve (80 Hz) and the 1 ms
//! hold, so at 43 Hz the loop has no phase left. Measured (surge, worst leg): `K_d` = 240,
//! `K_f` = 250: 17.5 bar at 43 Hz; `K_f` = 400: 27 bar at 49 Hz; `K_f` = 150: 0.6 bar (no
//! line); the sample time halved (0.5 ms): 1.7 bar at 46 Hz; `K_d` = 300 at `K_f` = 150: 23
//! bar again; `K_d` = 140 at `K_f` = 250: 0.4 bar on surge but a second line at 97 Hz (1.8
//! bar on a 3 Hz pitch sweep), the pressure loop against the valve. `K_f` = 200, `K_d` = 180
//! keeps both under 0.7 bar on the six tests and costs little tracking: the worst
//! first-harmonic error `|1 − G e^{−jφ}|` goes from 0.048 to 0.066 (heave; AFLC 0.118).
//!
//! Why the length-rate filter's corner is 200 Hz here, not the 100 Hz of AFLC and PDFC: at
//! 100 Hz, slow motion (a 0.5 Hz pitch sweep, leg rates around the Stribeck velocity
//! `v_s`) held bursts of a 96 Hz line, 1.3 bar RMS in the chambers and 0.42 V on the
//! valves, the pressure loop against the valve through the friction compensation's steep
//! slope near zero speed (`F_s / v_eps`) and the filter's lag; and roll at 5 Hz, whose
//! gain peaks at +2.8 dB, saturated a valve 14 % of the window. Measured (the fmpy sweep
//! point, worst leg): the 96 Hz line is 1.3 bar at 100 Hz, 0.54 at 150, 0.09 at 200, 0.05
//! at 300; it also goes with the compensation off (0.37) or a 10× smoother sign (0.12), it
//! does not with `K_d` or `K_p` (1.2–1.3), and grows with `K_f` (250 /s: 1.4). At 200 Hz
//! roll at 5 Hz peaks +2.4 dB without saturating. The price is twice the noise gain of
//! the rate; tracking does not suffer: on the six tests the lag moves by ≤ 0.2° and the
//! gain by ≤ 0.11 dB (heave's overshoot falls, +0.53 → +0.42 dB).

use nalgebra::Vector6;
use serde::{Deserialize, Serialize};

use super::{saturate, Command, ControlError, ControlLaw, DesiredLegs, LawOutput, Measurement, RateFilter, Reference, SensorMemory};
use crate::physics::hydraulics::{Friction, NominalHydraulics};
use crate::physics::mechanics::{twist_rate_from_pose_ddot, Mechanics, PoseState};

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TflParams {
    /// The controller's own model of the mechanics (geometry and mass properties).
    pub mechanics: Mechanics,
    pub nominal: NominalHydraulics,
    pub friction: Friction,
    /// Factor on the nominal valve law's flow gain: `k_q / k_q,extend(p_L = 0)` of the
    /// FMU's `k_q` parameter, so one `k_q` mis-tunes all three laws alike.
    pub k_q_scale: f64,
    /// `K_p` (1/s²), `K_d` (1/s) of eq (19), the same for all six DOFs.
    pub k_p: f64,
    pub k_d: f64,
    /// Pressure-loop gain `K_f` (1/s).
    pub k_f: f64,
    pub length_filter: RateFilter,
    /// Forward-kinematics tolerance on the lengths (m) and iteration limit.
    pub fk_tolerance: f64,
    pub fk_max_iterations: usize,
}

/// Defaults from the closed-loop scan (see the TFL FMU's documentation and the module's
/// doc): ω_n = 120 rad/s, ζ = 0.75, pressure loop 200 /s, length-rate filter at 200 Hz.
pub const DEFAULT_K_P: f64 = 14400.0;
pub const DEFAULT_K_D: f64 = 180.0;
pub const DEFAULT_K_F: f64 = 200.0;
pub const DEFAULT_FILTER_CORNER: f64 = 200.0;

impl TflParams {
    pub fn new(mechanics: Mechanics, nominal: NominalHydraulics, friction: Friction) -> Self {
        Self {
            mechanics,
            nominal,
            friction,
            k_q_scale: 1.0,
            k_p: DEFAULT_K_P,
            k_d: DEFAULT_K_D,
            k_f: DEFAULT_K_F,
            length_filter: RateFilter { corner: DEFAULT_FILTER_CORNER },
            fk_tolerance: 1e-10,
            fk_max_iterations: 12,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TflMemory {
    pub sensors: SensorMemory,
    /// The last forward-kinematics pose, `(x, y, z, q_w, q_i, q_j, q_k)` (the next guess).
    pub pose: [f64; 7],
}

/// Diagnostics of one TFL sample beyond the common ones.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TflCommand {
    pub command: Command,
    /// Desired actuator force `F_Ld` (N).
    pub force_ref: [f64; 6],
    /// Estimated pose from forward kinematics `(x, y, z, φ, θ, ψ)`.
    pub pose: [f64; 6],
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tfl {
    pub params: TflParams,
}

impl Tfl {
    pub fn new(params: TflParams) -> Self {
        Self { params }
    }

    /// At rest at the pose the lengths give (forward kinematics from home).
    pub fn memory_at_rest(&self, m: &Measurement) -> Result<TflMemory, ControlError> {
        let p = &self.params;
        let fk = p
            .mechanics
            .joints
            .forward_kinematics(&m.length, &PoseState::home(), p.fk_tolerance, 50)
            .map_err(ControlError::ForwardKinematics)?;
        let nh = &p.nominal;
        let p_l = std::array::from_fn(|i| nh.load_pressure(m.p_a[i], m.p_b[i]));
        Ok(TflMemory { sensors: SensorMemory::at_rest(m.length, p_l), pose: fk.pose.coordinates() })
    }

    pub fn compute(
        &self,
        memory: &TflMemory,
        time: f64,
        reference: &Reference,
        m: &Measurement,
    ) -> Result<(TflCommand, TflMemory), ControlError> {
        let p = &self.params;
        let nh = &p.nominal;
        let desired = DesiredLegs::new(&p.mechanics.joints, reference)?;
        let twist_rate_d = twist_rate_from_pose_ddot(&reference.pose, &reference.pose_dot, &reference.pose_ddot);
        let p_l: [f64; 6] = std::array::from_fn(|i| nh.load_pressure(m.p_a[i], m.p_b[i]));
        let (l_rate, _) = memory.sensors.rates(time, &m.length, &p_l, p.length_filter, p.length_filter);

        let guess = PoseState::from_coordinates(&memory.pose).map_err(ControlError::ForwardKinematics)?;
        let fk = p
            .mechanics
            .joints
            .forward_kinematics(&m.length, &guess, p.fk_tolerance, p.fk_max_iterations)
            .map_err(ControlError::ForwardKinematics)?;
        let legs = &fk.legs;
        let twist = legs.twist_from_length_rates(&l_rate).map_err(ControlError::Dynamics)?;

        let e_c = desired.pose.position - fk.pose.position;
        let e_r = (desired.pose.orientation * fk.pose.orientation.inverse()).scaled_axis();
        let e_q = Vector6::new(e_c.x, e_c.y, e_c.z, e_r.x, e_r.y, e_r.z);
        let e_q_dot = desired.twist - twist;
        let acceleration = twist_rate_d + e_q_dot * p.k_d + e_q * p.k_p;
        let terms = p.mechanics.dynamics_terms(legs, &twist);
        let wrench = terms.mass_matrix * acceleration + terms.velocity_product - terms.gravity;
        let forces = legs.leg_forces_from_wrench(&wrench).map_err(ControlError::Dynamics)?;

        let x0 = p.mechanics.joints.min_length();
        let mut out = TflCommand { command: Command { length_ref: desired.length, ..Command::default() }, ..TflCommand::default() };
        for i in 0..6 {
            let force_ref = forces[i] + p.friction.force(l_rate[i]);
            let p_l_dot = p.k_f * (force_ref / nh.a1 - p_l[i]);
            let extending = nh.a1 * l_rate[i] + nh.c_v(m.length[i] - x0) * p_l_dot >= 0.0;
            let q_l = nh.a1 * l_rate[i] + nh.c_lc * p_l[i] + nh.c_lic(extending) * nh.p_s + nh.c_v(m.length[i] - x0) * p_l_dot;
            let sign = if q_l >= 0.0 { 1.0 } else { -1.0 };
            let k_q = p.k_q_scale * nh.linearize(sign, p_l[i]).k_q;
            out.command.u[i] = saturate(q_l / k_q, nh.u_max);
            out.command.e[i] = desired.length[i] - m.length[i];
            out.force_ref[i] = force_ref;
        }
        out.pose = fk.pose.pose().into();
        let sensors = SensorMemory::after(time, m.length, l_rate, p_l, [0.0; 6], out.command.u);
        Ok((out, TflMemory { sensors, pose: fk.pose.coordinates() }))
    }
}

impl ControlLaw for Tfl {
    type Memory = TflMemory;
    type Output = TflCommand;

    fn memory_at_rest(&self, m: &Measurement) -> Result<TflMemory, ControlError> {
        Tfl::memory_at_rest(self, m)
    }

    fn compute(&self, memory: &TflMemory, time: f64, reference: &Reference, m: &Measurement) -> Result<(TflCommand, TflMemory), ControlError> {
        Tfl::compute(self, memory, time, reference, m)
    }
}

impl LawOutput for TflCommand {
    fn command(&self) -> &Command {
        &self.command
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::hydraulics::HydraulicParams;
    use crate::physics::mechanics::{Geometry, MassProperties};

    fn tfl() -> Tfl {
        let hp = HydraulicParams::default();
        let mech = Mechanics::new(Geometry::default(), MassProperties::default()).unwrap();
        Tfl::new(TflParams::new(mech, NominalHydraulics::new(&hp).unwrap(), Friction::new(&hp)))
    }

    /// At home, at rest, reference at rest: F_Ld is the static support force, so the
    /// pressure loop asks for `K_f C_v (F/A1 − p_L)` of flow (plus leakage), divided by the
    /// nominal gain on that flow's branch. Checked by hand from the static forces.
    #[test]
    fn at_rest_the_command_drives_the_pressure_to_the_static_support() {
        let c = tfl();
        let nh = c.params.nominal;
        let m = Measurement { length: [1.830; 6], p_a: [3.0e6; 6], p_b: [4.0e6; 6] };
        let mem = c.memory_at_rest(&m).unwrap();
        let (out, _) = c.compute(&mem, 0.0, &Reference::home(), &m).unwrap();
        // The static support comes from the mechanics' own statics (tested there).
        let statics = c.params.mechanics.static_leg_forces(&PoseState::home()).unwrap();
        assert!(statics.iter().all(|&f| f > 0.0), "every leg pushes up: {statics:?}");
        for i in 0..6 {
            assert!((out.force_ref[i] - statics[i]).abs() < 1e-6 * statics[i].abs(), "{}", out.force_ref[i]);
            let p_l = 3.0e6 - nh.n * 4.0e6;
            let c_v = nh.c_v(0.37);
            let dp = DEFAULT_K_F * (statics[i] / 0.0031 - p_l);
            let q = nh.c_lc * p_l + nh.c_lic(dp >= 0.0) * 7.3e6 + c_v * dp;
            let n: f64 = nh.n;
            let drop = if q >= 0.0 { 7.3e6 - p_l } else { n * 7.3e6 + p_l };
            let k_q = 1e-4 * 0.61 * 0.0305 * (2.0 / 870.0f64).sqrt() * (drop / (1.0 + n.powi(3))).sqrt();
            let expected = (q / k_q).clamp(-10.0, 10.0);
            assert!((out.command.u[i] - expected).abs() < 1e-9, "leg {i}: {} vs {expected}", out.command.u[i]);
        }
        assert!(out.pose.iter().all(|v| v.abs() < 1e-9));
    }

    #[test]
    fn unreachable_lengths_are_an_error_not_a_panic() {
        let c = tfl();
        let m = Measurement { length: [1.830; 6], p_a: [3.0e6; 6], p_b: [4.0e6; 6] };
        let mem = c.memory_at_rest(&m).unwrap();
        let mut bad = m;
        bad.length = [0.2, 5.0, 0.2, 5.0, 0.2, 5.0];
        match c.compute(&mem, 1e-3, &Reference::home(), &bad) {
            Err(ControlError::ForwardKinematics(_)) | Err(ControlError::Dynamics(_)) => {}
            other => panic!("expected a forward-kinematics failure, got {other:?}"),
        }
    }
}
