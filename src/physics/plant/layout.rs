//! Where each state lies in the flat state vector the integrator works on, the names of
//! its components (for messages), and the structured form of the same state.

use std::ops::Range;

use nalgebra::Vector6;

use super::PlantError;
use crate::physics::hydraulics::{LegLanes, LegState};
use crate::physics::mechanics::PoseState;

// The flat state layout, `[c (3), q (4: w, i, j, k), ċ (3), ω (3), leg 1, …, leg 6]`,
// each leg a `LegState::to_array()`. Every offset and size below follows from the
// parts' own sizes, so a new leg state is a change of `LegState` alone.

/// Number of legs.
pub const N_LEGS: usize = 6;
/// The pose `(c, q)`: COM position, then the unit quaternion `(w, i, j, k)`.
pub const POSE: Range<usize> = 0..PoseState::COORDINATES;
/// The quaternion part of [`POSE`].
pub const QUATERNION: Range<usize> = POSE.start + 3..POSE.end;
/// The twist `(ċ, ω)`.
pub const TWIST: Range<usize> = POSE.end..POSE.end + 6;
/// The rigid-body states, pose and twist.
pub const RIGID: Range<usize> = POSE.start..TWIST.end;
/// The legs' states, leg after leg ([`leg`]).
pub const LEGS: Range<usize> = RIGID.end..RIGID.end + N_LEGS * LegState::LEN;
/// Number of scalar states.
pub const N_STATE: usize = LEGS.end;

/// Leg `i`'s [`LegState`] in the flat state (`0 ≤ i < N_LEGS`).
pub const fn leg(i: usize) -> Range<usize> {
    LEGS.start + i * LegState::LEN..LEGS.start + (i + 1) * LegState::LEN
}

pub type Flat = [f64; N_STATE];

/// Leg `i`'s state in a flat state (or state rate).
#[inline]
pub fn leg_state(y: &Flat, i: usize) -> LegState {
    let mut a = [0.0; LegState::LEN];
    a.copy_from_slice(&y[leg(i)]);
    LegState::from_array(a)
}

/// Writes leg `i`'s state into a flat state (or state rate).
#[inline]
pub fn set_leg_state(y: &mut Flat, i: usize, s: &LegState) {
    y[leg(i)].copy_from_slice(&s.to_array());
}

/// The six legs' states (or rates) of a flat state, in lanes.
#[inline]
pub fn leg_lanes(y: &Flat) -> LegLanes {
    let mut lanes = LegLanes::default();
    for i in 0..N_LEGS {
        let s = leg_state(y, i);
        (lanes.x_v[i], lanes.v_v[i], lanes.p_a[i], lanes.p_b[i]) = (s.x_v, s.v_v, s.p_a, s.p_b);
    }
    lanes
}

/// Writes the six legs' lanes into a flat state (or rate).
#[inline]
pub fn set_leg_lanes(y: &mut Flat, s: &LegLanes) {
    for i in 0..N_LEGS {
        set_leg_state(y, i, &LegState { x_v: s.x_v[i], v_v: s.v_v[i], p_a: s.p_a[i], p_b: s.p_b[i] });
    }
}

/// Human name of flat state component `k` (for error messages).
pub fn component_name(k: usize) -> String {
    const POSE_NAMES: [&str; POSE.end - POSE.start] =
        ["position x", "position y", "position z", "quaternion w", "quaternion i", "quaternion j", "quaternion k"];
    const TWIST_NAMES: [&str; TWIST.end - TWIST.start] =
        ["velocity x", "velocity y", "velocity z", "angular velocity x", "angular velocity y", "angular velocity z"];
    if POSE.contains(&k) {
        format!("platform {}", POSE_NAMES[k - POSE.start])
    } else if TWIST.contains(&k) {
        format!("platform {}", TWIST_NAMES[k - TWIST.start])
    } else if LEGS.contains(&k) {
        let j = k - LEGS.start;
        format!("leg {} {}", j / LegState::LEN + 1, LegState::NAMES[j % LegState::LEN])
    } else {
        format!("state {k}")
    }
}

/// The plant's state in structured form.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlantState {
    pub pose: PoseState,
    pub twist: Vector6<f64>,
    pub legs: [LegState; N_LEGS],
}

impl PlantState {
    pub fn to_flat(&self) -> Flat {
        let mut y = [0.0; N_STATE];
        y[POSE].copy_from_slice(&self.pose.coordinates());
        y[TWIST].copy_from_slice(self.twist.as_slice());
        for (i, leg) in self.legs.iter().enumerate() {
            set_leg_state(&mut y, i, leg);
        }
        y
    }

    pub fn from_flat(y: &Flat) -> Result<Self, PlantError> {
        if let Some(k) = y.iter().position(|v| !v.is_finite()) {
            return Err(PlantError::NonFinite { quantity: component_name(k) });
        }
        let mut c = [0.0; PoseState::COORDINATES];
        c.copy_from_slice(&y[POSE]);
        Ok(Self {
            pose: PoseState::from_coordinates(&c)?,
            twist: Vector6::from_column_slice(&y[TWIST]),
            legs: std::array::from_fn(|i| leg_state(y, i)),
        })
    }
}
