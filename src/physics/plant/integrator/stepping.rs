//! The loop: a communication step cut into equal macro steps (the 13-body terms once
//! per macro step), each sub-stepped with error control, accepted or rejected.

use super::super::{component_name, Actuation, Flat, Inputs, MechanicsTerms, Plant, PlantError, N_STATE};
use super::budget::Budget;
use super::error_control::{error_norm, step_factor, worst_component, HOLD_AFTER_REJECTION};
use super::explicit::{erk_step, rhs};
use super::stiffness::{stepping_method, STABILITY_LIMIT, STIFF_DETECTIONS, STIFF_MACRO_STEPS};
use super::tableaus::Scheme;
use super::{fixed, rosenbrock, scales, Settings, Stepper};
#[cfg(test)]
use super::super::StateDerivative;
#[cfg(test)]
use super::tableaus::DP5;
#[cfg(test)]
use super::Stats;

/// Number of equal macro steps for a communication step of length `duration`.
pub fn macro_steps(duration: f64, macro_step: f64) -> usize {
    ((duration / macro_step) * (1.0 - 1e-12)).ceil().max(1.0) as usize
}

/// [`advance`] on the compile target's baseline vector unit alone (SSE2 on x86-64): the
/// body that every path compiles, everything hot in it `#[inline(always)]` so that each
/// path's copy is compiled whole for its unit.
#[inline(always)]
pub fn advance_baseline(
    plant: &Plant,
    y: &mut Flat,
    inputs: &Inputs,
    duration: f64,
    settings: &Settings,
    stepper: &mut Stepper,
) -> Result<(), PlantError> {
    if let Some(h_fixed) = settings.fixed_step {
        return fixed::advance(plant, y, inputs, duration, settings, h_fixed, stepper);
    }
    let n = macro_steps(duration, settings.macro_step);
    let big_h = duration / n as f64;
    // The error norm multiplies by 1/(tolerance · scale) (a division per component
    // cost more than the rest of the norm); in place, not through `map` (a copy of the
    // state-sized array per step).
    let mut inv_tolerance = scales(plant);
    for w in inv_tolerance.iter_mut() {
        *w = 1.0 / (settings.tolerance * *w);
    }
    let multirate = settings.multirate && inputs.actuation == Actuation::Hydraulic;
    let mut budget = Budget {
        limit: settings.max_rhs_per_ms.saturating_mul(macro_steps(duration, 1e-3) as u64),
        start: stepper.stats.rhs,
        duration,
        macro_start: 0.0,
    };
    for m in 0..n {
        budget.macro_start = m as f64 * big_h;
        let terms = if multirate {
            stepper.stats.mechanics_terms += 1;
            // At the last stage's state, normally: its kinematics serve the 13-body pass.
            Some(plant.mechanics_terms_reusing(y, &stepper.last)?)
        } else {
            None
        };
        macro_step(plant, y, inputs, big_h, terms.as_ref(), settings, &inv_tolerance, stepper, &budget)?;
    }
    Ok(())
}

#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(super) fn macro_step(
    plant: &Plant,
    y: &mut Flat,
    inputs: &Inputs,
    big_h: f64,
    terms: Option<&MechanicsTerms>,
    settings: &Settings,
    inv_tolerance: &Flat,
    stepper: &mut Stepper,
    budget: &Budget,
) -> Result<(), PlantError> {
    let mut t = 0.0;
    // First same as last across macro steps: the previous step's last stage under the
    // new inputs and terms, equal to a new evaluation (see `Stepper::last`).
    let reused = if stepper.last.state == *y { stepper.last.with_inputs(plant, inputs, terms) } else { None };
    let mut k1 = match reused {
        Some(k1) => k1?,
        None => rhs(plant, y, inputs, terms, &mut stepper.stats)?,
    };
    let mut h = stepper.step.min(big_h).max(settings.min_step);
    // The last error estimate (its worst component named in the budget's message), and
    // whether there was one in this macro step yet.
    let mut err = [0.0; N_STATE];
    let mut estimated = false;
    // The linearly implicit method's Jacobian, kept while the state stays (the decision
    // below and the first W-step, a retry after a rejection).
    let mut stiff_part = rosenbrock::StiffPartCache::default();
    let method = stepping_method(plant, y, inputs, big_h, terms, settings, stepper.stiff_for, &mut stiff_part)?;
    let scheme = method.scheme();
    let exponent = scheme.exponent();
    // Detections that mark this macro step stiff: two with an explicit pair (one can be a
    // friction reversal's transient); one with the linearly implicit method, whose steps
    // are long: one beyond the explicit limit means the explicit pair would be held down.
    let detections_needed = match scheme {
        Scheme::Explicit(_) => STIFF_DETECTIONS,
        Scheme::LinearlyImplicit(_) => 1,
    };
    // Accepted sub-steps whose `h |λ|` estimate lay at the stability limit.
    let mut at_stability_limit = 0;
    loop {
        let remaining = big_h - t;
        let last = h >= remaining * (1.0 - 1e-9);
        let h_try = if last { remaining } else { h };
        budget.check(&stepper.stats, t, h_try, estimated.then_some((&err, inv_tolerance)))?;
        let outcome = match scheme {
            Scheme::Explicit(tab) => {
                erk_step(tab, plant, y, &k1, h_try, inputs, terms, &mut stepper.stats, &mut stepper.last, inv_tolerance, &mut err)
            }
            Scheme::LinearlyImplicit(tab) => {
                rosenbrock::plant_step(tab, plant, y, &k1, h_try, inputs, terms, &mut stiff_part, &mut stepper.stats, &mut stepper.last, &mut err)
            }
        };
        let (factor, accepted) = match outcome {
            Ok(stiffness) => {
                estimated = true;
                let worst = error_norm(&err, inv_tolerance);
                if worst <= 1.0 {
                    if stiffness.is_some_and(|hl| hl > STABILITY_LIMIT) {
                        at_stability_limit += 1;
                    }
                    *y = stepper.last.state;
                    k1 = stepper.last.rate;
                    let f = if worst == 0.0 { 5.0 } else { (0.9 * step_factor(worst, exponent)).clamp(0.2, 5.0) };
                    let f = if stepper.hold > 0 { f.min(1.0) } else { f };
                    stepper.hold = stepper.hold.saturating_sub(1);
                    (f, true)
                } else {
                    if h_try <= settings.min_step {
                        let worst = component_name(worst_component(&err, inv_tolerance));
                        return Err(PlantError::StepTooSmall { time: t, step: h_try, worst });
                    }
                    let f = if worst.is_finite() { (0.9 * step_factor(worst, exponent)).clamp(0.1, 0.9) } else { 0.1 };
                    stepper.hold = HOLD_AFTER_REJECTION;
                    (f, false)
                }
            }
            Err(e) => {
                // A too-long trial step can throw a stage out of the domain (a non-finite
                // rate, a degenerate leg): retry shorter; give up at the minimum step.
                if h_try <= settings.min_step {
                    return Err(e);
                }
                stepper.hold = HOLD_AFTER_REJECTION;
                (0.1, false)
            }
        };
        if accepted {
            stepper.stats.accepted += 1;
            t += h_try;
            // A step clipped to hit the macro grid says nothing about the next one.
            h = if last { h.max(h_try * factor) } else { h_try * factor };
            if last {
                stepper.step = h;
                stepper.stiff_for = if at_stability_limit >= detections_needed {
                    STIFF_MACRO_STEPS
                } else {
                    stepper.stiff_for.saturating_sub(1)
                };
                return Ok(());
            }
        } else {
            stepper.stats.rejected += 1;
            h = (h_try * factor).max(settings.min_step);
        }
    }
}

/// Fixed-step Dormand–Prince (its 5th-order solution, no error control), for the
/// convergence study: `n` steps over `duration`, the mechanics terms frozen over each
/// macro step of `macro_step` if given (which must divide the sub-step grid).
#[cfg(test)]
pub fn fixed_steps(
    plant: &Plant,
    y: &mut Flat,
    inputs: &Inputs,
    duration: f64,
    n: usize,
    substeps_per_macro: Option<usize>,
    stats: &mut Stats,
) -> Result<(), PlantError> {
    let h = duration / n as f64;
    let mut terms = None;
    for step in 0..n {
        if let Some(m) = substeps_per_macro {
            if step % m == 0 {
                stats.mechanics_terms += 1;
                terms = Some(plant.mechanics_terms_at(y)?);
            }
        }
        let k1 = rhs(plant, y, inputs, terms.as_ref(), stats)?;
        let mut last = StateDerivative::default();
        erk_step(&DP5, plant, y, &k1, h, inputs, terms.as_ref(), stats, &mut last, &[1.0; N_STATE], &mut [0.0; N_STATE])?;
        *y = last.state;
        stats.accepted += 1;
    }
    Ok(())
}
