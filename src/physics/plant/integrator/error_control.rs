//! Step-size control: each component's error scale, the error norm and the component
//! that sets it, the step factor, and the hold after a rejection.

use super::super::{set_leg_state, Flat, Plant, N_LEGS, N_STATE};
use crate::physics::hydraulics::LegState;

/// Error scale of each component: an error of `tolerance · scale` is acceptable per step.
/// Positions 1 m, quaternion 1, velocities 1 m/s or rad/s; each leg state its
/// [`LegState::TABLE`] scale (spool `x_v,max` and `ω_v x_v,max`, pressures `p_s`).
pub fn scales(plant: &Plant) -> Flat {
    let mut w = [1.0; N_STATE];
    let v = &plant.leg.valve;
    let leg = LegState::error_scales(v);
    for i in 0..N_LEGS {
        set_leg_state(&mut w, i, &leg);
    }
    w
}

/// The error norm: the largest `|err_i| / (tolerance · scale_i)`, NaN if any is NaN. A
/// maximum in four lanes (exact in any order, so it vectorizes); which component it is
/// only [`worst_component`] says, where it is needed (a rejection at the minimum step,
/// the work budget's message).
#[inline(always)]
pub(super) fn error_norm(err: &Flat, inv_tolerance: &Flat) -> f64 {
    // The sum of the non-negative `e` is NaN exactly when one of them is.
    let (mut worst, mut sum) = ([0.0f64; 4], [0.0f64; 4]);
    for c in 0..N_STATE / 4 {
        for lane in 0..4 {
            let e = (err[4 * c + lane] * inv_tolerance[4 * c + lane]).abs();
            worst[lane] = if e > worst[lane] { e } else { worst[lane] };
            sum[lane] += e;
        }
    }
    for i in N_STATE / 4 * 4..N_STATE {
        let e = (err[i] * inv_tolerance[i]).abs();
        worst[0] = if e > worst[0] { e } else { worst[0] };
        sum[0] += e;
    }
    if (sum[0] + sum[1] + sum[2] + sum[3]).is_nan() {
        return f64::NAN;
    }
    worst[0].max(worst[1]).max(worst[2].max(worst[3]))
}

/// The component of [`error_norm`]'s maximum (the first such; a NaN one where any is).
pub(super) fn worst_component(err: &Flat, inv_tolerance: &Flat) -> usize {
    let e = |i: usize| (err[i] * inv_tolerance[i]).abs();
    (0..N_STATE).find(|&i| e(i).is_nan()).unwrap_or_else(|| {
        (0..N_STATE).fold(0, |at, i| if e(i) > e(at) { i } else { at })
    })
}

/// `worst^(−exponent)`, the step-size factor before safety and clamps. Through the `libm`
/// crate (Rust, the same on every target) rather than the platform's `pow`: the right-hand
/// side uses no libm function, so with this the plant's sub-steps, hence its states, are
/// bit for bit the same on Linux and Windows for the same inputs (a last-bit difference in
/// a sub-step grows to ~1e-9 of the force where a leg's velocity crosses the friction's
/// steep zero, see tests/windows).
pub(super) fn step_factor(worst: f64, exponent: f64) -> f64 {
    libm::pow(worst, -exponent)
}

/// After a rejected sub-step, this many accepted ones keep (or shrink) the step instead of
/// growing it. Where the step is bounded by stability (the slam), the error estimate jumps
/// from ≪ 1 to > 1 across the stability limit, and the plain controller would grow the step
/// straight back over it; at friction reversals (accuracy-limited) it costs nothing
/// (figures: docs/PERFORMANCE.md).
pub const HOLD_AFTER_REJECTION: u8 = 3;
