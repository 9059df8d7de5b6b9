//! The expensive, slowly varying part of the mechanics (`M` factored, `G − C q̄̇`), which
//! the integrator may evaluate once per macro step and hold.

use nalgebra::Vector6;

use super::checks::checked_pose_and_twist;
use super::{Flat, Plant, PlantError, StateDerivative, TWIST};
use crate::physics::mechanics::{DynamicsTerms, Ldl6, LegJacobian, LegKinematics, LegVectors, MechanicsError};

/// The expensive, slowly varying part of the mechanics at one state: the `L D Lᵀ`
/// factors of `M` and `G − C q̄̇` (N, N·m). (Solving with the factors costs ≈ 70
/// operations; forming `M⁻¹` explicitly cost 1.4 µs, more than the 13-body pass itself.)
#[derive(Clone, Debug, PartialEq)]
pub struct MechanicsTerms {
    pub mass_factors: Ldl6,
    pub bias: Vector6<f64>,
}

impl MechanicsTerms {
    /// `q̄̈ = M⁻¹ (generalized force + G − C q̄̇)`.
    pub fn acceleration(&self, generalized: &Vector6<f64>) -> Vector6<f64> {
        self.mass_factors.solve(&(generalized + self.bias))
    }
}

impl Plant {
    /// `M⁻¹` and `G − C q̄̇` at this state (one 13-body pass and a Cholesky factorization).
    #[inline(always)]
    pub fn mechanics_terms(&self, legs: &LegKinematics, twist: &Vector6<f64>) -> Result<MechanicsTerms, PlantError> {
        Self::factored(self.mechanics.dynamics_terms(legs, twist))
    }

    /// [`Self::mechanics_terms`] from the inverse kinematics in lanes
    /// ([`Mechanics::dynamics_terms_lanes`]): `R`, `l`, `J_l` and the upper joints `R a_i`.
    #[inline(always)]
    pub(super) fn mechanics_terms_lanes(&self, rotation: &nalgebra::Matrix3<f64>, legs: &LegJacobian, vectors: &LegVectors, twist: &Vector6<f64>) -> Result<MechanicsTerms, PlantError> {
        Self::factored(self.mechanics.dynamics_terms_lanes(rotation, legs, &vectors.upper_joint, twist))
    }

    #[inline(always)]
    pub(super) fn factored(t: DynamicsTerms) -> Result<MechanicsTerms, PlantError> {
        let mass_factors = Ldl6::new(&t.mass_matrix).ok_or(MechanicsError::MassMatrixNotPositiveDefinite)?;
        Ok(MechanicsTerms { mass_factors, bias: t.gravity - t.velocity_product })
    }

    /// [`Self::mechanics_terms`] from a flat state.
    pub fn mechanics_terms_at(&self, y: &Flat) -> Result<MechanicsTerms, PlantError> {
        let (pose, twist) = checked_pose_and_twist(y)?;
        let legs = self.mechanics.leg_kinematics(&pose)?;
        self.mechanics_terms(&legs, &twist)
    }

    /// [`Self::mechanics_terms_at`], with the inverse kinematics taken from `last` where
    /// it was evaluated at `y` (the integrator's last stage, at a macro step's start):
    /// the same functions computed them from the same pose, so the terms are the same
    /// bit for bit, without the checks and the kinematics again.
    #[inline(always)]
    pub fn mechanics_terms_reusing(&self, y: &Flat, last: &StateDerivative) -> Result<MechanicsTerms, PlantError> {
        if last.state != *y {
            return self.mechanics_terms_at(y);
        }
        let legs = LegJacobian { lengths: last.lengths, jacobian: last.jacobian };
        self.mechanics_terms_lanes(&last.rotation, &legs, &last.leg_vectors, &Vector6::from_column_slice(&y[TWIST]))
    }
}
