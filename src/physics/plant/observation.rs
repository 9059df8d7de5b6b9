//! What the outputs need of a state (leg lengths and rates, piston positions, forces),
//! computed or taken from the integrator's last stage.

use super::checks::checked_pose_and_twist;
use super::{leg_lanes, Actuation, Flat, Inputs, Plant, PlantError, StateDerivative};
use crate::physics::mechanics::LegJacobian;

/// Everything derived from one state that outputs need.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Observation {
    pub lengths: [f64; 6],
    pub length_rates: [f64; 6],
    /// Piston positions `x_i` (m, 0 = retracted end).
    pub pistons: [f64; 6],
    pub forces: [f64; 6],
}

impl Plant {
    /// Lengths, rates, piston positions and actuator forces at a state: the same
    /// kinematics and forces as a right-hand side's ([`LegModel::actuator_forces_six`]).
    pub fn observe(&self, y: &Flat, inputs: &Inputs) -> Result<Observation, PlantError> {
        let (pose, twist) = checked_pose_and_twist(y)?;
        let mut legs = LegJacobian::default();
        self.joint_lanes.leg_jacobian_into(&pose, &mut legs)?;
        let length_rates = legs.length_rates(&twist);
        let pistons = legs.lengths.map(|l| l - self.retracted_length);
        let state_forces = match inputs.actuation {
            Actuation::Hydraulic => self.leg.actuator_forces_six(&leg_lanes(y), &pistons, &length_rates),
            Actuation::Force => std::array::from_fn(|i| self.leg.cylinder.stop_force(pistons[i], length_rates[i])),
        };
        let forces = inputs.leg_forces(state_forces);
        Ok(Observation { lengths: legs.lengths, length_rates, pistons, forces })
    }

    /// [`Self::observe`], taken from `last` where it was evaluated at `y` under the same
    /// actuation (the integrator's last stage, after a step): the same numbers from the
    /// same operations, without evaluating the kinematics and forces again.
    pub fn observe_reusing(&self, y: &Flat, inputs: &Inputs, last: &StateDerivative) -> Result<Observation, PlantError> {
        if last.state != *y || last.actuation != inputs.actuation {
            return self.observe(y, inputs);
        }
        let pistons = last.lengths.map(|l| l - self.retracted_length);
        Ok(Observation { lengths: last.lengths, length_rates: last.length_rates, pistons, forces: inputs.leg_forces(last.state_forces) })
    }
}
