//! The derivative cache: a right-hand side kept with what the inputs do not change, so
//! the next step's first stage and the outputs come from it without a new evaluation.

use nalgebra::Vector6;

use super::checks::first_non_finite;
use super::{component_name, leg_lanes, set_leg_lanes, Actuation, Flat, Inputs, MechanicsTerms, Plant, PlantError, N_STATE, TWIST};
use crate::physics::mechanics::LegVectors;

/// A right-hand side at one state with what the inputs do not change: the leg forces
/// from the state alone (hydraulic: all of it; force mode: the end-stop cushion), `J_l`,
/// and the 13-body terms if it evaluated them. The valve commands enter only the spool
/// accelerations, the forces and wrench only `J_lᵀ F + W`, so the derivative at the same
/// state under new inputs (and new frozen terms) is a few operations away, and equal to
/// a new evaluation bit for bit (the same operations on the same numbers).
#[derive(Clone, Debug)]
pub struct StateDerivative {
    /// The state it was evaluated at (NaN when nothing was: matches no state).
    pub state: Flat,
    pub rate: Flat,
    pub actuation: Actuation,
    pub(super) jacobian: nalgebra::Matrix6<f64>,
    pub(super) state_forces: [f64; 6],
    /// Leg lengths and their rates at [`Self::state`]: with `state_forces`, what
    /// [`Plant::observe`] would compute there ([`Plant::observe_reusing`]).
    pub(super) lengths: [f64; 6],
    pub(super) length_rates: [f64; 6],
    /// `R` and the leg vectors at [`Self::state`]: with `lengths` and `jacobian`, the
    /// whole inverse kinematics there, for the 13-body pass at the next macro step's
    /// start ([`Plant::mechanics_terms_reusing`]).
    pub(super) rotation: nalgebra::Matrix3<f64>,
    pub(super) leg_vectors: LegVectors,
    pub(super) terms: Option<MechanicsTerms>,
}

impl Default for StateDerivative {
    fn default() -> Self {
        Self {
            state: [f64::NAN; N_STATE],
            rate: [0.0; N_STATE],
            actuation: Actuation::Hydraulic,
            jacobian: nalgebra::Matrix6::zeros(),
            state_forces: [0.0; 6],
            lengths: [0.0; 6],
            length_rates: [0.0; 6],
            rotation: nalgebra::Matrix3::zeros(),
            leg_vectors: LegVectors::default(),
            terms: None,
        }
    }
}

impl StateDerivative {
    /// The derivative at [`Self::state`] under `inputs` and mechanics `terms` (as
    /// [`Plant::derivative`] takes them); `None` if it cannot be had without a new
    /// evaluation (other actuation, or the 13-body terms are needed and were not kept).
    #[inline(always)]
    pub fn with_inputs(&self, plant: &Plant, inputs: &Inputs, terms: Option<&MechanicsTerms>) -> Option<Result<Flat, PlantError>> {
        if inputs.actuation != self.actuation {
            return None;
        }
        let terms = terms.or(self.terms.as_ref())?;
        let mut dy = self.rate;
        if inputs.actuation == Actuation::Hydraulic {
            // The same lanes as a new evaluation's (`LegModel::evaluate_six`).
            let s = leg_lanes(&self.state);
            let mut rates = leg_lanes(&dy);
            rates.v_v = plant.leg.spool_accelerations(&inputs.u, &s.x_v, &s.v_v);
            set_leg_lanes(&mut dy, &rates);
        }
        let generalized = self.jacobian.transpose() * Vector6::from(inputs.leg_forces(self.state_forces)) + inputs.wrench;
        dy[TWIST].copy_from_slice(terms.acceleration(&generalized).as_slice());
        Some(match first_non_finite(&dy) {
            Some(k) => Err(PlantError::NonFinite { quantity: format!("rate of {}", component_name(k)) }),
            None => Ok(dy),
        })
    }
}
