//! The plant's right-hand side and observation in any scalar ([`Plant::evaluate_in`]),
//! for its exact derivatives: evaluated in `num_dual`'s dual numbers it is forward-mode
//! automatic differentiation of the scalar reference path — the generic inverse
//! kinematics ([`Joints::legs`](crate::physics::mechanics::Joints::legs)), the legs
//! ([`LegModel::evaluate_in`](crate::physics::hydraulics::LegModel::evaluate_in)) and the
//! 13-body terms ([`Mechanics::dynamics_terms_in`](crate::physics::mechanics::Mechanics::dynamics_terms_in)),
//! each tested bit for bit (or to an ulp, the quaternion normalization and the `M`
//! solve) against the lanes the integrator runs. Directional derivative
//! [`Plant::directional_derivative`]: one pass in [`Dual64`] per seed.
//!
//! Non-smooth points give the derivative of the branch in force (see the legs' and
//! [`crate::physics::scalar`]'s notes). The quaternion enters normalized, as in the values
//! (`R(q/|q|)`, `½ (0, ω) ⊗ q/|q|`), so the derivative along `q` itself is zero for `R`.

use nalgebra::{Quaternion, RealField, UnitQuaternion, Vector3, Vector6};
use num_dual::Dual64;

use super::{Actuation, Flat, Inputs, Plant, PlantError, LEGS, N_LEGS, N_STATE, POSE, TWIST};
use crate::physics::hydraulics::LegState;
use crate::physics::mechanics::MechanicsError;
use crate::physics::scalar::Scalar;

/// What [`Plant::evaluate_in`] gives: the state rate and what the outputs need.
#[derive(Clone, Copy, Debug)]
pub struct EvaluatedIn<T> {
    pub rate: [T; N_STATE],
    /// Leg lengths `l_i` (m), rates `l̇_i` (m/s), piston positions (m), leg forces (N).
    pub lengths: [T; N_LEGS],
    pub length_rates: [T; N_LEGS],
    pub pistons: [T; N_LEGS],
    pub forces: [T; N_LEGS],
}

/// The plant's inputs in any scalar (valve commands, force commands, external wrench).
#[derive(Clone, Copy, Debug)]
pub struct InputsIn<T: nalgebra::Scalar> {
    pub u: [T; N_LEGS],
    pub force_cmd: [T; N_LEGS],
    pub wrench: Vector6<T>,
    pub actuation: Actuation,
}

impl<T: Scalar + RealField> InputsIn<T> {
    /// `inputs` as constants.
    pub fn constant(inputs: &Inputs) -> Self {
        let k = |v: f64| T::from(v);
        Self { u: inputs.u.map(k), force_cmd: inputs.force_cmd.map(k), wrench: inputs.wrench.map(k), actuation: inputs.actuation }
    }
}

impl Plant {
    /// The right-hand side ([`Plant::derivative`]) and the observation
    /// ([`Plant::observe`]) by the scalar reference path, in any scalar.
    pub fn evaluate_in<T: Scalar + RealField>(&self, y: &[T; N_STATE], inputs: &InputsIn<T>) -> Result<EvaluatedIn<T>, PlantError> {
        let k = |v: f64| T::from(v);
        let position = Vector3::new(y[0], y[1], y[2]);
        let quaternion = Quaternion::new(y[3], y[4], y[5], y[6]);
        if !(quaternion.norm().value() >= 1e-6) {
            return Err(MechanicsError::InvalidParameter { name: "quaternion", value: quaternion.norm().value(), reason: "norm is (near) zero: orientation undefined" }.into());
        }
        let orientation = UnitQuaternion::from_quaternion(quaternion);
        let rotation = orientation.to_rotation_matrix().into_inner();
        let legs = self.mechanics.joints.legs(&position, &rotation)?;
        let twist = Vector6::from_fn(|i, _| y[TWIST.start + i]);
        let length_rates = legs.length_rates(&twist);
        let pistons = legs.lengths.map(|l| l - self.retracted_length);

        let mut rate = [T::zero(); N_STATE];
        let mut forces = [T::zero(); N_LEGS];
        for i in 0..N_LEGS {
            match inputs.actuation {
                Actuation::Hydraulic => {
                    let at = LEGS.start + i * LegState::LEN;
                    let state = std::array::from_fn(|j| y[at + j]);
                    let (leg_rate, force, _) = self.leg.evaluate_in(state, inputs.u[i], pistons[i], length_rates[i]);
                    rate[at..at + LegState::LEN].copy_from_slice(&leg_rate);
                    forces[i] = force;
                }
                Actuation::Force => forces[i] = inputs.force_cmd[i] + self.leg.cylinder.stop_force(pistons[i], length_rates[i]),
            }
        }
        let generalized = legs.jacobian.transpose() * Vector6::from_fn(|i, _| forces[i]) + inputs.wrench;
        let terms = self.mechanics.dynamics_terms_in(&legs, &twist);
        let twist_rate = terms
            .mass_matrix
            .cholesky()
            .map(|m| m.solve(&(generalized + (terms.gravity - terms.velocity_product))))
            .ok_or(MechanicsError::MassMatrixNotPositiveDefinite)?;
        let omega = Vector3::new(twist[3], twist[4], twist[5]);
        let quaternion_rate = Quaternion::from_imag(omega) * *orientation.quaternion() * k(0.5);
        let pose_rate = [twist[0], twist[1], twist[2], quaternion_rate.w, quaternion_rate.i, quaternion_rate.j, quaternion_rate.k];
        rate[POSE].copy_from_slice(&pose_rate);
        rate[TWIST].copy_from_slice(twist_rate.as_slice());
        Ok(EvaluatedIn { rate, lengths: legs.lengths, length_rates, pistons, forces })
    }

    /// The exact directional derivative of the state rate and the observation at state
    /// `y` under `inputs`, along the state direction `dy` and the input direction
    /// `du` (valve commands), `d_force` (force commands), `d_wrench`: one pass of the
    /// reference path in [`Dual64`]. Returns the values (`re`) and the derivatives (`eps`).
    pub fn directional_derivative(&self, y: &Flat, inputs: &Inputs, dy: &Flat, du: &[f64; N_LEGS], d_force: &[f64; N_LEGS], d_wrench: &Vector6<f64>) -> Result<EvaluatedIn<Dual64>, PlantError> {
        let y: [Dual64; N_STATE] = std::array::from_fn(|k| Dual64::new(y[k], dy[k]));
        let inputs = InputsIn {
            u: std::array::from_fn(|i| Dual64::new(inputs.u[i], du[i])),
            force_cmd: std::array::from_fn(|i| Dual64::new(inputs.force_cmd[i], d_force[i])),
            wrench: Vector6::from_fn(|i, _| Dual64::new(inputs.wrench[i], d_wrench[i])),
            actuation: inputs.actuation,
        };
        self.evaluate_in(&y, &inputs)
    }
}

#[cfg(test)]
mod tests;
