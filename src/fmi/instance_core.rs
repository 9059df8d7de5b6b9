//! The instance core: what an instance does with its model and values, apart from
//! when a version's state machine allows it.
//!
//! Each function works on copies and commits them only on success, so that a
//! failure leaves the instance exactly as it was: a step that fails keeps the last
//! good time and outputs, a rejected parameter change stores nothing. The instance
//! ([`crate::fmi::instance`]) calls these after its version's phase checks.

use super::logging::Logger;
use super::{Model, ModelError, Values};

/// Build the model from the values (its parameters and start inputs) and write its
/// initial outputs. On failure `values` is unchanged.
pub fn initialize<M: Model>(io: &M::Io, values: &mut Values, start_time: f64, log: &Logger) -> Result<M, ModelError> {
    let mut trial = values.clone();
    let model = M::initialize(io, &mut trial, start_time, log)?;
    *values = trial;
    Ok(model)
}

/// Advance `model` from `time` by `step`; on failure the model and values stay at
/// their last good state. A model whose `do_step` keeps that rule itself
/// ([`Model::ATOMIC_DO_STEP`]) steps in place; any other on trial copies, which
/// become the model and values on success. `scratch` is a reused buffer, so a good
/// step allocates nothing either way.
#[allow(clippy::too_many_arguments)]
pub fn trial_step<M: Model>(
    io: &M::Io,
    model: &mut M,
    values: &mut Values,
    scratch: &mut Values,
    time: f64,
    step: f64,
    log: &Logger,
) -> Result<(), ModelError> {
    if M::ATOMIC_DO_STEP {
        return model.do_step(io, values, time, step, log);
    }
    let mut trial = model.clone();
    scratch.clone_from(values);
    trial.do_step(io, scratch, time, step, log)?;
    *model = trial;
    std::mem::swap(values, scratch);
    Ok(())
}

/// Recompute the outputs with direct feedthrough after inputs changed between
/// steps, without advancing the model, on a copy in the reused `scratch`. On failure
/// `values` is unchanged.
pub fn refresh_outputs<M: Model>(
    io: &M::Io,
    model: &M,
    values: &mut Values,
    scratch: &mut Values,
    time: f64,
    log: &Logger,
) -> Result<(), ModelError> {
    scratch.clone_from(values);
    model.update_outputs(io, scratch, time, log)?;
    std::mem::swap(values, scratch);
    Ok(())
}

/// Store new parameter values with `store` and let the model refresh what derives
/// from them, on copies: if the model refuses them, nothing is stored (the
/// all-or-nothing rule for tunable parameters set between steps).
pub fn change_parameters<M: Model>(
    io: &M::Io,
    model: &mut M,
    values: &mut Values,
    store: impl FnOnce(&mut Values),
    log: &Logger,
) -> Result<(), ModelError> {
    let (mut trial_model, mut trial_values) = (model.clone(), values.clone());
    store(&mut trial_values);
    trial_model.parameters_changed(io, &mut trial_values, log)?;
    *model = trial_model;
    *values = trial_values;
    Ok(())
}
