//! What the integrator carries from one call to the next (the FMU state's part of it)
//! and the work it counts.

use super::super::{MechanicsTerms, StateDerivative};

/// Work counters (for the convergence study and the benchmark).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Stats {
    pub accepted: u64,
    pub rejected: u64,
    /// Cheap right-hand sides (mechanics terms frozen) or full ones (force mode).
    pub rhs: u64,
    /// Evaluations of the 13-body terms (`M⁻¹`, `G − C q̄̇`), inside the RHS or not.
    pub mechanics_terms: u64,
}

/// What the integrator carries from one call to the next (part of the FMU state).
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct Stepper {
    /// Proposed next sub-step (s).
    pub step: f64,
    /// Accepted sub-steps still to come that may not grow the step (see [`HOLD_AFTER_REJECTION`]).
    pub hold: u8,
    /// Macro steps still to integrate with a stiff method, [`Settings::implicit_method`] or
    /// [`Settings::stiff_method`] (see [`STIFF_MACRO_STEPS`]).
    pub stiff_for: u8,
    pub stats: Stats,
    /// The derivative at the last accepted state (first-same-as-last across macro steps
    /// and calls): the next macro step starts from it under its new inputs and frozen
    /// terms instead of a new evaluation. Not serialized: it equals a new evaluation bit
    /// for bit ([`StateDerivative::with_inputs`]), so a restored state integrates the same.
    /// (Written by every trial step's last stage; valid only while its state is the
    /// integrator's.)
    #[serde(skip)]
    pub last: StateDerivative,
}

impl Default for Stepper {
    fn default() -> Self {
        Self { step: 1e-4, hold: 0, stiff_for: 0, stats: Stats::default(), last: StateDerivative::default() }
    }
}

impl Stats {
    /// One right-hand side more, with the 13-body terms evaluated in it unless `terms`
    /// held them frozen.
    #[inline(always)]
    pub(super) fn count_rhs(&mut self, terms: Option<&MechanicsTerms>) {
        self.rhs += 1;
        if terms.is_none() {
            self.mechanics_terms += 1;
        }
    }
}
