//! Stiffness switching: where the step is held down by stability rather than accuracy
//! (the slam), the next macro steps take a stiff method; the `h |λ|` estimate that
//! detects it.

use super::super::{Actuation, Flat, Inputs, MechanicsTerms, Plant, PlantError, N_STATE};
use super::{rosenbrock, Method, Settings};

/// `h ‖k_n − k_{n−1}‖ / ‖y_n − y_{n−1}‖` (weighted): `h |λ|` of the dominant mode where
/// the last two stages are both at `c = 1`. The squares are summed in four interleaved
/// lanes so that it vectorizes (it is only compared with [`STABILITY_LIMIT`]: its last
/// bits do not matter, its order is fixed, the same on every path).
#[inline(always)]
pub(super) fn stiffness_estimate(h: f64, [k_n, k_before]: [&Flat; 2], [y_n, y_before]: [&Flat; 2], weights: &Flat) -> f64 {
    let (mut dk, mut dy) = ([0.0f64; 4], [0.0f64; 4]);
    for c in 0..N_STATE / 4 {
        for lane in 0..4 {
            let i = 4 * c + lane;
            let (a, b) = ((k_n[i] - k_before[i]) * weights[i], (y_n[i] - y_before[i]) * weights[i]);
            dk[lane] += a * a;
            dy[lane] += b * b;
        }
    }
    for i in N_STATE / 4 * 4..N_STATE {
        let (a, b) = ((k_n[i] - k_before[i]) * weights[i], (y_n[i] - y_before[i]) * weights[i]);
        dk[0] += a * a;
        dy[0] += b * b;
    }
    let (dk, dy) = ((dk[0] + dk[1]) + (dk[2] + dk[3]), (dy[0] + dy[1]) + (dy[2] + dy[3]));
    if dy > 0.0 { h * (dk / dy).sqrt() } else { 0.0 }
}

/// `h |λ|` estimate (last two Dormand–Prince stages, both at `c = 1`) taken as "at the
/// stability limit": the region ends at 3.3 on the negative real axis, and the step
/// controller keeps the step a little inside it, where the error estimate starts to grow.
pub(super) const STABILITY_LIMIT: f64 = 2.5;
/// Accepted sub-steps at the stability limit within one macro step that mark it stiff
/// (one alone can be a friction reversal's transient).
pub(super) const STIFF_DETECTIONS: u32 = 2;
/// A macro step found stiff makes this many following ones use a stiff method: the
/// linearly implicit [`Settings::implicit_method`] if what it treats implicitly would
/// bound explicit steps of the macro step's length (`H · ‖J‖ > STABILITY_LIMIT`),
/// otherwise [`Settings::stiff_method`]; then one macro step with the hydraulic pair
/// probes again. A macro step is found stiff by two accepted explicit sub-steps at the
/// stability limit, or by one W-step longer than an explicit pair could take, so the
/// implicit method stays as long as the legs stay pressed.
///
/// Why: valves wide open against blocked pistons (the slam) put a pressure eigenvalue of
/// ≈ 2.5e4 1/s on a chamber and the pressed legs' damping ≈ 1e4 1/s on the platform, so
/// explicit sub-steps are set by stability for as long as the legs stay pressed (the
/// measured costs: docs/PERFORMANCE.md).
pub const STIFF_MACRO_STEPS: u8 = 10;

/// The method of a macro step of `big_h` from `y`: the hydraulic or force pair; in a stiff
/// stretch (`stiff_for > 0`, hydraulic mode) the linearly implicit method if what it treats
/// implicitly is what bounds explicit steps of `big_h` (see [`STIFF_MACRO_STEPS`]), else
/// the stiff explicit pair.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(super) fn stepping_method(
    plant: &Plant,
    y: &Flat,
    inputs: &Inputs,
    big_h: f64,
    terms: Option<&MechanicsTerms>,
    settings: &Settings,
    stiff_for: u8,
    stiff_part: &mut rosenbrock::StiffPartCache,
) -> Result<Method, PlantError> {
    if stiff_for == 0 || inputs.actuation != Actuation::Hydraulic {
        return Ok(settings.method_for(inputs.actuation));
    }
    if let Some(m) = settings.implicit_method {
        if big_h * stiff_part.at(plant, y, terms)?.stiffest_rate() > STABILITY_LIMIT {
            return Ok(m);
        }
    }
    Ok(settings.stiff_method.unwrap_or(settings.hydraulic_method))
}
