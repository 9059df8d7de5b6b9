//! The work budget: how many right-hand sides one call may spend, and the error that
//! says how far it got and what held its sub-steps down.

use super::super::{component_name, Flat, PlantError};
use super::error_control::worst_component;
use super::Stats;

/// The right-hand sides one call of [`advance`] may spend, and where it is.
pub(super) struct Budget {
    pub(super) limit: u64,
    /// `stats.rhs` when the call began.
    pub(super) start: u64,
    pub(super) duration: f64,
    /// Start of the current macro step, relative to the call's start (s).
    pub(super) macro_start: f64,
}

impl Budget {
    /// `Err` if one more trial step (6 right-hand sides) would exceed the budget.
    /// `limiter`: the last error estimate of this macro step, and the error weights.
    pub(super) fn check(&self, stats: &Stats, t: f64, h: f64, limiter: Option<(&Flat, &Flat)>) -> Result<(), PlantError> {
        let spent = stats.rhs - self.start;
        if spent + 6 <= self.limit {
            return Ok(());
        }
        Err(PlantError::WorkBudget {
            spent,
            reached: self.macro_start + t,
            duration: self.duration,
            step: h,
            limiter: limiter.map_or_else(|| "no component yet".to_string(), |(err, w)| component_name(worst_component(err, w))),
        })
    }
}
