//! Finiteness checks of states and rates, one branch-free pass in the common case, and
//! the pose and twist of a flat state.

use nalgebra::Vector6;

use super::{component_name, Flat, PlantError, N_STATE, POSE, TWIST};
use crate::physics::mechanics::PoseState;

/// The first entry of `v` that is NaN or infinite. A sum of finite numbers is finite
/// unless it overflows, so one branch-free sum (in four independent lanes, so that it
/// vectorizes: one addition per entry) answers for the common case, and only a
/// non-finite sum is searched (an overflow alone finds nothing).
#[inline(always)]
pub fn first_non_finite(v: &[f64]) -> Option<usize> {
    let mut probe = [0.0f64; 4];
    let chunks = v.chunks_exact(4);
    for (p, x) in probe.iter_mut().zip(chunks.remainder()) {
        *p += x;
    }
    for chunk in chunks {
        for k in 0..4 {
            probe[k] += chunk[k];
        }
    }
    if probe.iter().sum::<f64>().is_finite() {
        None
    } else {
        v.iter().position(|x| !x.is_finite())
    }
}

/// The pose and twist of a flat state whose every entry is finite (else the first
/// that is not, named).
#[inline(always)]
pub(super) fn checked_pose_and_twist(y: &Flat) -> Result<(PoseState, Vector6<f64>), PlantError> {
    if let Some(k) = first_non_finite(y) {
        return Err(PlantError::NonFinite { quantity: component_name(k) });
    }
    pose_and_twist(y)
}

/// The pose and twist of a flat state, its finiteness not checked (the caller does).
#[inline(always)]
pub(super) fn pose_and_twist(y: &Flat) -> Result<(PoseState, Vector6<f64>), PlantError> {
    let mut pose = [0.0; PoseState::COORDINATES];
    pose.copy_from_slice(&y[POSE]);
    Ok((PoseState::from_coordinates(&pose)?, Vector6::from_column_slice(&y[TWIST])))
}

/// The first non-finite entry of a state `y` and then of the rate `dy` evaluated there,
/// named as [`Plant::derivative`] names it. One branch-free sum over both (in four
/// independent lanes, so that it vectorizes: one addition per entry) is finite unless an
/// entry is not or the sum overflows; only then are the two searched, in that order (an
/// overflow alone passes).
#[inline(always)]
pub(super) fn check_state_and_rate(y: &Flat, dy: &Flat) -> Result<(), PlantError> {
    let mut probe = [0.0f64; 4];
    for c in (0..N_STATE - 3).step_by(4) {
        let (a, b) = (&y[c..c + 4], &dy[c..c + 4]);
        for k in 0..4 {
            probe[k] = probe[k] + a[k] + b[k];
        }
    }
    for i in N_STATE / 4 * 4..N_STATE {
        probe[0] = probe[0] + y[i] + dy[i];
    }
    if probe.iter().sum::<f64>().is_finite() {
        return Ok(());
    }
    if let Some(k) = y.iter().position(|x| !x.is_finite()) {
        return Err(PlantError::NonFinite { quantity: component_name(k) });
    }
    match dy.iter().position(|x| !x.is_finite()) {
        Some(k) => Err(PlantError::NonFinite { quantity: format!("rate of {}", component_name(k)) }),
        None => Ok(()),
    }
}
