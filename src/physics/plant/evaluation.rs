//! The right-hand side, [`Plant::derivative`], and its variants: into a given array, keeping
//! what the inputs do not change ([`StateDerivative`]), with or without the 13-body terms
//! held; the finiteness checks after the evaluation.

use nalgebra::Vector6;

use super::checks::{check_state_and_rate, first_non_finite, pose_and_twist};
use super::{component_name, leg_lanes, set_leg_lanes, Actuation, Flat, Inputs, MechanicsTerms, Plant, PlantError, StateDerivative, LEGS, N_LEGS, N_STATE, POSE, TWIST};
use crate::physics::hydraulics::LegRateLanes;
use crate::physics::mechanics::{LegJacobian, LegVectors};

/// What one right-hand side computed besides the rate, for [`StateDerivative`] to keep:
/// `J_l` and `l`, the leg forces the state alone gives ([`Inputs::leg_forces`]), `l̇`, the 13-body terms if it evaluated them. (`R` and the leg vectors
/// it writes straight into the keeper.)
pub(super) struct Evaluated {
    pub(super) legs: LegJacobian,
    pub(super) state_forces: [f64; 6],
    pub(super) length_rates: [f64; 6],
    pub(super) own_terms: Option<MechanicsTerms>,
}

impl Plant {
    /// The leg forces the state alone gives (N; see [`Inputs::leg_forces`]) and the
    /// leg-state rates at one state (hydraulic or force mode): the six legs in lanes
    /// ([`LegModel::evaluate_six`]). Also the length rates (m/s).
    #[inline(always)]
    pub(super) fn state_leg_forces_at(&self, y: &Flat, twist: &Vector6<f64>, legs: &LegJacobian, inputs: &Inputs, dy: &mut Flat) -> ([f64; 6], [f64; 6]) {
        let length_rates = legs.length_rates(twist);
        let pistons = legs.lengths.map(|l| l - self.retracted_length);
        let mut forces = [0.0; 6];
        match inputs.actuation {
            Actuation::Hydraulic => {
                let mut r = LegRateLanes::default();
                self.leg.evaluate_six_into(&leg_lanes(y), &inputs.u, &pistons, &length_rates, &mut r);
                forces = r.force;
                set_leg_lanes(dy, &r.rate);
            }
            Actuation::Force => {
                for i in 0..N_LEGS {
                    forces[i] = self.leg.cylinder.stop_force(pistons[i], length_rates[i]);
                }
                dy[LEGS].fill(0.0);
            }
        }
        (forces, length_rates)
    }

    /// Time derivative of the flat state. With `terms`, the mechanics' `M⁻¹` and
    /// `G − C q̄̇` are taken from there (evaluated earlier); without, they are evaluated
    /// here, exactly. Kinematics (`l`, `J_l`) and hydraulics are always exact.
    pub fn derivative(&self, y: &Flat, inputs: &Inputs, terms: Option<&MechanicsTerms>) -> Result<Flat, PlantError> {
        let mut dy = [0.0; N_STATE];
        self.evaluate(y, inputs, terms, &mut dy, None, None::<fn(Evaluated)>)?;
        Ok(dy)
    }

    /// [`Self::derivative`] into `dy` (the integrator's form: no copy of the result).
    #[inline(always)]
    pub fn derivative_into(&self, y: &Flat, inputs: &Inputs, terms: Option<&MechanicsTerms>, dy: &mut Flat) -> Result<(), PlantError> {
        self.evaluate(y, inputs, terms, dy, None, None::<fn(Evaluated)>)
    }

    /// [`Self::derivative_into`], also keeping in `keep` the parts of it that the inputs
    /// do not change, so the derivative at the same state under new inputs can be had
    /// without a new evaluation ([`StateDerivative::with_inputs`]). `keep.rate` is the
    /// derivative; on an error `keep` matches no state.
    #[inline(always)]
    pub fn derivative_keeping(&self, y: &Flat, inputs: &Inputs, terms: Option<&MechanicsTerms>, keep: &mut StateDerivative) -> Result<(), PlantError> {
        keep.state[0] = f64::NAN;
        // The rate, `R` and the leg vectors are written in place, the closure captures
        // `keep`'s other fields.
        self.evaluate(
            y,
            inputs,
            terms,
            &mut keep.rate,
            Some((&mut keep.rotation, &mut keep.leg_vectors)),
            Some(
                #[inline(always)]
                |e: Evaluated| {
                    keep.state = *y;
                    keep.actuation = inputs.actuation;
                    keep.jacobian = e.legs.jacobian;
                    keep.lengths = e.legs.lengths;
                    keep.length_rates = e.length_rates;
                    keep.state_forces = e.state_forces;
                    keep.terms = e.own_terms;
                },
            ),
        )
    }

    /// The right-hand side into `dy`; on success, `keep` is given what [`StateDerivative`]
    /// keeps of it (`J_l` and `l`, the leg forces, `l̇`, the 13-body terms if evaluated). A
    /// non-finite state is reported as such (its first non-finite entry), whatever else
    /// its evaluation ran into; then a non-finite rate. Both are checked in one pass
    /// after the evaluation (nothing in it branches on a state value in a way that could
    /// loop or panic on a NaN), instead of one before and one after.
    #[inline(always)]
    pub(super) fn evaluate(
        &self,
        y: &Flat,
        inputs: &Inputs,
        terms: Option<&MechanicsTerms>,
        dy: &mut Flat,
        kept: Option<(&mut nalgebra::Matrix3<f64>, &mut LegVectors)>,
        keep: Option<impl FnOnce(Evaluated)>,
    ) -> Result<(), PlantError> {
        match self.evaluate_unchecked(y, inputs, terms, kept, dy) {
            Ok(evaluated) => {
                check_state_and_rate(y, dy)?;
                if let Some(keep) = keep {
                    keep(evaluated);
                }
                Ok(())
            }
            Err(e) => Err(match first_non_finite(y) {
                Some(k) => PlantError::NonFinite { quantity: component_name(k) },
                None => e,
            }),
        }
    }

    /// [`Self::evaluate`] without the finiteness checks: the right-hand side into `dy`,
    /// and what else it computed ([`Evaluated`]; into `kept`, if given, `R` and the leg
    /// vectors).
    #[inline(always)]
    pub(super) fn evaluate_unchecked(
        &self,
        y: &Flat,
        inputs: &Inputs,
        terms: Option<&MechanicsTerms>,
        kept: Option<(&mut nalgebra::Matrix3<f64>, &mut LegVectors)>,
        dy: &mut Flat,
    ) -> Result<Evaluated, PlantError> {
        let (pose, twist) = pose_and_twist(y)?;
        // With the 13-body terms frozen only `l` and `J_l` are needed; without, the
        // whole inverse kinematics (the same numbers) for the 13-body pass. Where the
        // caller keeps, `R` and the leg vectors go straight into its `kept`.
        let mut legs = LegJacobian::default();
        let mut own_terms = None;
        match (terms, kept) {
            (Some(_), None) => self.joint_lanes.leg_jacobian_into(&pose, &mut legs)?,
            (Some(_), Some((rotation, vectors))) => *rotation = self.joint_lanes.leg_vectors_into(&pose, &mut legs, vectors)?,
            (None, kept) => {
                let (mut own_rotation, mut own_vectors) = (nalgebra::Matrix3::zeros(), LegVectors::default());
                let (rotation, vectors) = kept.unwrap_or((&mut own_rotation, &mut own_vectors));
                *rotation = self.joint_lanes.leg_vectors_into(&pose, &mut legs, vectors)?;
                own_terms = Some(self.mechanics_terms_lanes(rotation, &legs, vectors, &twist)?);
            }
        }
        let (state_forces, length_rates) = self.state_leg_forces_at(y, &twist, &legs, inputs, dy);
        let generalized = legs.wrench_from_leg_forces(&inputs.leg_forces(state_forces)) + inputs.wrench;
        let twist_rate = terms.or(own_terms.as_ref()).expect("one of the two is set").acceleration(&generalized);
        dy[POSE].copy_from_slice(&pose.rate(&twist).coordinates());
        dy[TWIST].copy_from_slice(twist_rate.as_slice());
        Ok(Evaluated { legs, state_forces, length_rates, own_terms })
    }
}
