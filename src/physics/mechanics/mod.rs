//! Rigid-body kinematics and the 13-body dynamics (MODEL.md sections 1-2).
//!
//! - [`geometry`]: parameters, joint positions `a_i` (in U) and `b_i` (in L), the home height `H`.
//! - [`pose`]: the pose `q = (x, y, z, φ, θ, ψ)`, its singularity-free state
//!   (position + unit quaternion) and the Euler-rate conversions.
//! - [`kinematics`]: closed-form inverse kinematics, the leg Jacobian `J_l`,
//!   Newton–Raphson forward kinematics.
//! - [`dynamics`]: mass properties and the equations of motion (12)–(14):
//!   `M(q) q̄̈ + C(q, q̄̇) q̄̇ − G(q) = J_lᵀ F_a + W_ext`.
//! - [`ldl`]: `M = L D Lᵀ` and solves with it, for the forward dynamics.
//!
//! Conventions: the generalized velocity ("twist") is `q̄̇ = (ċ, ω)` with `ω` the
//! platform's angular velocity in L; a small displacement of the same shape
//! `(δc, δθ)` moves the pose to `c + δc`, `R ← exp([δθ]×) R`.

use std::fmt;

pub mod dynamics;
pub mod geometry;
pub mod kinematics;
pub mod ldl;
pub mod pose;

pub use dynamics::{DynamicsTerms, MassProperties, Mechanics};
pub use geometry::{Geometry, Joints};
pub use kinematics::{ForwardKinematics, JointLanes, Leg, LegJacobian, LegKinematics, LegVectors, Legs};
pub use ldl::Ldl6;
pub use pose::{
    angular_acceleration_from_euler, angular_velocity_from_euler_rates,
    euler_rates_from_angular_velocity, pose_dot, rotation_from_euler, twist_from_pose_dot,
    twist_rate_from_pose_ddot, PoseRate, PoseState,
};

/// Everything that can go wrong in this module; no function here panics on bad input.
#[derive(Debug, Clone, PartialEq)]
pub enum MechanicsError {
    /// A parameter is out of its physical range.
    InvalidParameter {
        name: &'static str,
        value: f64,
        reason: &'static str,
    },
    /// An input (pose, twist, force, length) is NaN or infinite.
    NonFiniteInput { what: &'static str },
    /// A leg has (near) zero length, so its direction is undefined.
    DegenerateLeg { leg: usize, length: f64 },
    /// The leg Jacobian cannot be inverted at this pose (kinematic singularity).
    SingularJacobian,
    /// Forward kinematics did not reach the tolerance within the allowed iterations.
    NotConverged { iterations: usize, residual: f64 },
    /// A Newton step of forward kinematics was not finite.
    Diverged { iteration: usize, step: f64 },
    /// The mass matrix failed its Cholesky factorization (bad mass properties).
    MassMatrixNotPositiveDefinite,
    /// The Euler-angle rates are undefined at pitch = ±90°.
    GimbalLock { pitch: f64 },
}

impl fmt::Display for MechanicsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::InvalidParameter {
                name,
                value,
                reason,
            } => {
                write!(f, "invalid parameter {name} = {value}: {reason}")
            }
            Self::NonFiniteInput { what } => write!(f, "{what} contains NaN or infinity"),
            Self::DegenerateLeg { leg, length } => {
                write!(
                    f,
                    "leg {leg} has degenerate length {length} m (direction undefined)"
                )
            }
            Self::SingularJacobian => write!(f, "leg Jacobian is singular at this pose"),
            Self::NotConverged {
                iterations,
                residual,
            } => write!(
                f,
                "forward kinematics did not converge in {iterations} iterations \
                 (max length residual {residual:e} m)"
            ),
            Self::Diverged { iteration, step } => write!(
                f,
                "forward kinematics diverged at iteration {iteration} (Newton step {step:e})"
            ),
            Self::MassMatrixNotPositiveDefinite => {
                write!(
                    f,
                    "mass matrix is not positive definite (check mass properties)"
                )
            }
            Self::GimbalLock { pitch } => {
                write!(
                    f,
                    "Euler rates undefined at pitch {pitch} rad (gimbal lock)"
                )
            }
        }
    }
}

impl std::error::Error for MechanicsError {}

pub type Result<T> = std::result::Result<T, MechanicsError>;

/// Shared test helpers: a fixed-seed PRNG (no dev-dependency needed) and random poses.
#[cfg(test)]
pub(crate) mod test_util {
    use super::pose::PoseState;
    use nalgebra::Vector6;

    /// SplitMix64: tiny, deterministic, good enough to sample test poses.
    pub struct Prng(u64);

    impl Prng {
        pub fn new(seed: u64) -> Self {
            Self(seed)
        }
        pub fn next_u64(&mut self) -> u64 {
            self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^ (z >> 31)
        }
        /// Uniform in [-1, 1).
        pub fn symmetric(&mut self) -> f64 {
            (self.next_u64() >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        }
        /// A pose within ±0.1 m and ±10° of home.
        pub fn pose_near_home(&mut self) -> PoseState {
            let deg = std::f64::consts::PI / 180.0;
            let q = Vector6::new(
                0.1 * self.symmetric(),
                0.1 * self.symmetric(),
                0.1 * self.symmetric(),
                10.0 * deg * self.symmetric(),
                10.0 * deg * self.symmetric(),
                10.0 * deg * self.symmetric(),
            );
            PoseState::from_pose(&q).expect("finite pose")
        }
        pub fn vector6(&mut self, scale: f64) -> Vector6<f64> {
            Vector6::from_fn(|_, _| scale * self.symmetric())
        }
    }
}
