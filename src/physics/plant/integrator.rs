//! The integrator inside a doStep: error-controlled Dormand–Prince 5(4) in hydraulic mode,
//! Bogacki–Shampine 3(2) in force mode, and, where the pistons are pressed into their end
//! stops, the Rosenbrock-W method ROS34PW2, linearly implicit in just the part that is
//! stiff there ([`rosenbrock`]); a fixed-step real-time mode beside it ([`fixed`]).
//!
//! Why explicit: the plant's fast effects (friction reversals, the orifice near zero land
//! drop, the end-stop cushion) are local transients that 1 µm accuracy must resolve in
//! time anyway, so steps are set by accuracy, not stability, everywhere but in a pressed
//! end stop with a wide-open valve; there the macro steps switch to the W-method
//! ([`stiffness`]). Multirate: the 13-body terms (`M`, `G − C q̄̇`) vary with the motion,
//! not the hydraulics, so they are evaluated once per macro step and held over its
//! sub-steps in hydraulic mode (a zero-order hold, O(H), far below the bound); force mode
//! has no oil column to absorb that and evaluates them at every stage. The last stage of
//! a step is rebuilt under the next step's inputs instead of evaluated again, bit for bit
//! equal ([`StateDerivative`](super::StateDerivative)). Every sub-step ends on the macro
//! grid, which depends only on the communication step's length, so one 1 s step
//! integrates as a thousand 1 ms steps.
//!
//! Files: [`settings`] (what it is told), [`stepper`] (what it carries between calls),
//! [`tableaus`], [`explicit`] (one explicit step), [`error_control`] (error scales, norm,
//! step factor), [`stiffness`] (when to switch method), [`budget`] (the work budget),
//! [`stepping`] (the loop), [`dispatch`] (the AVX2 copy chosen at run time).
//! The convergence study, the cost figures and how they came about: docs/PERFORMANCE.md.

mod budget;
mod dispatch;
mod error_control;
mod explicit;
mod fixed;
mod rosenbrock;
mod settings;
mod stepper;
mod stepping;
mod stiffness;
mod tableaus;

#[cfg(test)]
mod tests;

pub use dispatch::{advance, vector_path};
pub use error_control::{scales, HOLD_AFTER_REJECTION};
pub use fixed::DEFAULT_FIXED_STEP;
pub use settings::{Method, Settings, DEFAULT_MAX_RHS_PER_MS, DEFAULT_TOLERANCE};
pub use stepper::{Stats, Stepper};
#[cfg(test)]
pub use stepping::fixed_steps;
pub use stepping::{advance_baseline, macro_steps};
pub use stiffness::STIFF_MACRO_STEPS;

// What the methods' own files ([`fixed`], [`rosenbrock`]) share of the explicit step.
use explicit::{normalize_quaternion, rhs, weighted_sum};
#[cfg(test)]
use {
    super::{PlantError, N_STATE},
    error_control::{error_norm, worst_component},
};
