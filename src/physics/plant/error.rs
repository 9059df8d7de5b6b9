//! What can go wrong: in a step ([`PlantError`]) and in the parameters ([`PlantParamError`]).

use crate::physics::hydraulics::HydraulicParamError;
use crate::physics::mechanics::MechanicsError;

/// Everything that can go wrong in the plant.
#[derive(Clone, Debug, PartialEq)]
pub enum PlantError {
    Mechanics(MechanicsError),
    /// A state component became NaN or infinite.
    NonFinite { quantity: String },
    /// The integrator could not meet its tolerance with the smallest allowed step.
    StepTooSmall { time: f64, step: f64, worst: String },
    /// The work budget (`Settings::max_rhs_per_ms`) ran out: `spent` right-hand sides
    /// had brought the state `reached` s into the `duration` s interval, with sub-steps
    /// down to `step` s, set by the error estimate of `limiter`.
    WorkBudget { spent: u64, reached: f64, duration: f64, step: f64, limiter: String },
}

impl std::fmt::Display for PlantError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PlantError::Mechanics(e) => write!(f, "mechanics: {e}"),
            PlantError::NonFinite { quantity } => write!(f, "{quantity} is not finite"),
            PlantError::StepTooSmall { time, step, worst } => write!(
                f,
                "integrator step fell to {step:e} s at t = {time} s without meeting the tolerance (worst component: {worst})"
            ),
            PlantError::WorkBudget { spent, reached, duration, step, limiter } => write!(
                f,
                "work budget exhausted: {spent} right-hand sides took the plant only {reached:.3e} s into the \
                 {duration:e} s step; sub-steps were down to {step:.2e} s, limited by the error of {limiter}. \
                 The plant is stiff there (a small dead volume or a fast mode against an end stop); \
                 retry with a shorter step, or raise max_rhs_per_ms"
            ),
        }
    }
}

impl std::error::Error for PlantError {}

/// Why [`Plant::new`] refused its parameters: one of them, or a combination.
#[derive(Debug, Clone, PartialEq)]
pub enum PlantParamError {
    Hydraulics(HydraulicParamError),
    Mechanics(MechanicsError),
    /// Each value valid, the combination not (a stroke that differs, parameters too
    /// stiff to integrate).
    Combination(String),
}

impl std::fmt::Display for PlantParamError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PlantParamError::Hydraulics(e) => write!(f, "{e}"),
            PlantParamError::Mechanics(e) => write!(f, "{e}"),
            PlantParamError::Combination(why) => f.write_str(why),
        }
    }
}

impl From<MechanicsError> for PlantError {
    fn from(e: MechanicsError) -> Self {
        PlantError::Mechanics(e)
    }
}
