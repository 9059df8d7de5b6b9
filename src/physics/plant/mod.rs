//! The whole plant: the 13-body mechanics driven by six valve-controlled cylinders
//! (MODEL.md sections 1–3), and the integrator that advances it ([`integrator`]).
//!
//! State ([`N_STATE`] = 37 numbers, [`PlantState`]): pose `(c, q)` with a unit quaternion,
//! twist `(ċ, ω)`, and per leg a [`LegState`] `(x_v, ẋ_v, p_A, p_B)`; where each lies in
//! the flat vector: [`POSE`], [`TWIST`], [`leg`]. The piston position and velocity come
//! from the mechanics, never from separate states, so they cannot drift apart:
//! `x_i = l_i − (l0 − S/2)`, `ẋ_i = l̇_i = J_l,i q̄̇`.
//!
//! Right-hand side, [`Plant::derivative`]:
//! - hydraulic mode: each leg's [`LegModel::evaluate`] at `(x_i, ẋ_i, u_i)` gives its
//!   state rate and the actuator force `F_i = A1 p_A − A2 p_B − F_f(ẋ) + F_stop(x, ẋ)`
//!   (all six at once in lanes, [`LegModel::evaluate_six`]; `l`, `J_l` likewise,
//!   [`JointLanes`]);
//! - force mode: `F_i = force_cmd_i + F_stop(x_i, ẋ_i)` (the commanded forces act
//!   directly; hydraulics and friction are bypassed and their states held; the end-stop
//!   cushion stays, since no force command can pull a rod out of its barrel);
//! - mechanics: `M q̄̈ = J_lᵀ F + G − C q̄̇ + W_ext`, pose rate `(ċ, ½ (0, ω) ⊗ q)`.
//!
//! [`MechanicsTerms`] is the expensive part of that (M⁻¹, `G − C q̄̇`); the integrator may
//! evaluate it once per macro step and reuse it (see [`integrator`] for why that is
//! accurate here).
//!
//! Files: [`layout`] (the flat state, its names), [`inputs`], [`error`], [`checks`]
//! (finiteness), [`mechanics_terms`], [`evaluation`] (the right-hand side and its
//! variants), [`state_derivative`] (the derivative kept for reuse), [`observation`]
//! (what the outputs need); here the plant itself, its parameters and its holding state.

pub mod integrator;

mod checks;
mod derivative;
mod error;
mod evaluation;
mod inputs;
mod layout;
mod mechanics_terms;
mod observation;
mod state_derivative;

pub use checks::first_non_finite;
pub use derivative::{EvaluatedIn, InputsIn};
pub use error::{PlantError, PlantParamError};
pub use inputs::{Actuation, Inputs};
pub use layout::{component_name, leg, leg_lanes, leg_state, set_leg_lanes, set_leg_state, Flat, PlantState, LEGS, N_LEGS, N_STATE, POSE, QUATERNION, RIGID, TWIST};
pub use mechanics_terms::MechanicsTerms;
pub use observation::Observation;
pub use state_derivative::StateDerivative;

// The integrator's own files read the unchecked pose of a state (`pose_and_twist`).
use checks::pose_and_twist;
#[cfg(test)]
use checks::check_state_and_rate;

use nalgebra::Vector6;

use super::hydraulics::{HydraulicParams, LegModel, LegState};
use super::mechanics::{Geometry, JointLanes, MassProperties, Mechanics, PoseState};

/// The fastest local rate of a leg ([`LegModel::stiffest_mode`], 1/s) that [`Plant::new`]
/// accepts. In the pressed end stops the integrator's Rosenbrock-W step takes that mode
/// implicitly, but it gets there through explicit steps, and every macro step that probes
/// with the explicit pair again, and every contact transient, needs sub-steps within the
/// explicit stability limit (≤ 3.3/rate = 33 ns): ≥ 2·10⁵ right-hand sides per simulated
/// ms, 20× the default work budget. Such a plant could not make or hold an end-stop
/// contact, so it is refused at initialization with the reason instead of discarding its
/// first such step. (At the defaults the rate is 2.5·10⁴ 1/s; a needlessly stiff
/// case, V_0B = 1.6e-7 m³ with a 3.8 mm stroke, is 1.5·10⁷ 1/s: accepted, and within the
/// default budget since the W-step: ≈ 74 right-hand sides per ms, tests/work_budget.rs.)
pub const MAX_STIFFEST_RATE: f64 = 1e8;

/// Mechanics + six identical legs, built from validated parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plant {
    pub mechanics: Mechanics,
    pub leg: LegModel,
    /// `l0 − S/2`: the leg length at which the piston is at its retracted end.
    pub retracted_length: f64,
    /// The mechanics' joints laid out for the right-hand side's kinematics.
    pub joint_lanes: JointLanes,
}

/// Parameter sets of the plant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlantParams {
    pub geometry: Geometry,
    pub mass: MassProperties,
    pub hydraulics: HydraulicParams,
}

impl Default for PlantParams {
    fn default() -> Self {
        Self { geometry: Geometry::default(), mass: MassProperties::default(), hydraulics: HydraulicParams::default() }
    }
}

impl Plant {
    /// Validates the parameters (mechanics and hydraulics) and that both agree on the stroke.
    pub fn new(p: &PlantParams) -> Result<Self, PlantParamError> {
        let leg = LegModel::new(&p.hydraulics).map_err(PlantParamError::Hydraulics)?;
        let mechanics = Mechanics::new(p.geometry, p.mass).map_err(PlantParamError::Mechanics)?;
        if p.geometry.stroke != p.hydraulics.stroke {
            return Err(PlantParamError::Combination(format!(
                "stroke: the geometry's {} m and the cylinder's {} m differ",
                p.geometry.stroke, p.hydraulics.stroke
            )));
        }
        let (rate, mode) = leg.stiffest_mode();
        if rate > MAX_STIFFEST_RATE {
            let dead = leg.cylinder.v_0a.min(leg.cylinder.v_0b);
            return Err(PlantParamError::Combination(format!(
                "needlessly stiff parameters: {mode} has a rate of {rate:.2e} 1/s (at most {MAX_STIFFEST_RATE:.0e} 1/s \
                 accepted): an explicit integrator needs sub-steps of {:.1e} s wherever a valve is wide open against \
                 a blocked piston. Dead volumes of real lines are cm³ (1e-6 m³ and more; smallest dead volume here \
                 {dead:.3e} m³)",
                3.3 / rate
            )));
        }
        Ok(Self { mechanics, leg, retracted_length: mechanics.joints.min_length(), joint_lanes: mechanics.joints.lanes() })
    }

    /// `M⁻¹` and `G − C q̄̇` at this state (one 13-body pass and a Cholesky factorization).
    #[inline(always)]
    /// At rest at `pose`, valves centred, chamber pressures that statically hold the
    /// platform there (`static_leg_forces`, external wrench included): the leak-free
    /// equilibrium `p_A = p_B` where it exists, else the pressures nearest mid-supply.
    /// Fails, naming the leg, if a leg is outside its stroke or cannot hold its load
    /// within `[p_t, p_s]`.
    pub fn holding_state(&self, pose: &PoseState, wrench: &Vector6<f64>) -> Result<PlantState, String> {
        let legs = self.mechanics.leg_kinematics(pose).map_err(|e| e.to_string())?;
        let (lo, hi) = (self.mechanics.joints.min_length(), self.mechanics.joints.max_length());
        for (i, leg) in legs.legs.iter().enumerate() {
            if !(lo..=hi).contains(&leg.length) {
                return Err(format!(
                    "leg {} would be {:.4} m long at this pose, outside its stroke [{lo:.4}, {hi:.4}] m",
                    i + 1,
                    leg.length
                ));
            }
        }
        let g = self.mechanics.gravity(&legs);
        let forces = legs.leg_forces_from_wrench(&-(g + wrench)).map_err(|e| e.to_string())?;
        let mut states = [LegState::default(); N_LEGS];
        for i in 0..N_LEGS {
            states[i] = self.leg.equilibrium_holding_state(forces[i]).unwrap_or_else(|| self.leg.holding_state(forces[i]));
            let held = self.leg.cylinder.pressure_force(states[i].p_a, states[i].p_b);
            if (held - forces[i]).abs() > 1e-6 * forces[i].abs().max(1.0) {
                return Err(format!(
                    "leg {} must carry {:.1} N at this pose, beyond what pressures in [p_t, p_s] can hold",
                    i + 1,
                    forces[i]
                ));
            }
        }
        Ok(PlantState { pose: *pose, twist: Vector6::zeros(), legs: states })
    }
}

#[cfg(test)]
mod tests;
