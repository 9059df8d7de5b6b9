//! Pose `q = (x, y, z, φ, θ, ψ)` with `R = Rz(ψ)·Ry(θ)·Rx(φ)` (MODEL.md section 1),
//! its singularity-free state (COM position + unit quaternion), and Euler-rate conversions.

//!
//! The conversions a controller differentiates (Euler rates to the twist and its rate,
//! the rotation of a pose 6-vector) are generic over the scalar `T: RealField + Copy`:
//! `f64` for the values, a dual number (`num_dual::Dual64`) for their exact derivatives
//! by forward-mode automatic differentiation of the same code. At `f64` they are the
//! same operations in the same order as before, so bit for bit the old results.

use super::{MechanicsError, Result};
use nalgebra::{Matrix3, Quaternion, RealField, UnitQuaternion, Vector3, Vector6};

/// The platform's configuration without Euler singularities: COM position `c` in L
/// (relative to home) and orientation `R` (U → L) as a unit quaternion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PoseState {
    pub position: Vector3<f64>,
    pub orientation: UnitQuaternion<f64>,
}

/// Time derivative of a [`PoseState`]: `ċ` and the quaternion rate `q̇ = ½ (0, ω) ⊗ q`
/// (ω in L). An integrator may add `h·q̇` to the quaternion's four coordinates and
/// renormalize (see [`PoseState::from_coordinates`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PoseRate {
    pub velocity: Vector3<f64>,
    pub orientation_rate: Quaternion<f64>,
}

impl PoseRate {
    /// `(ẋ, ẏ, ż, q̇_w, q̇_i, q̇_j, q̇_k)`, matching [`PoseState::coordinates`].
    pub fn coordinates(&self) -> [f64; PoseState::COORDINATES] {
        let q = &self.orientation_rate;
        [
            self.velocity.x,
            self.velocity.y,
            self.velocity.z,
            q.w,
            q.i,
            q.j,
            q.k,
        ]
    }
}

impl Default for PoseState {
    fn default() -> Self {
        Self::home()
    }
}

impl PoseState {
    /// The home pose: COM at the origin of L, axes of U parallel to L.
    pub fn home() -> Self {
        Self {
            position: Vector3::zeros(),
            orientation: UnitQuaternion::identity(),
        }
    }

    /// From the 6-vector `(x, y, z, roll φ, pitch θ, yaw ψ)`.
    pub fn from_pose(pose: &Vector6<f64>) -> Result<Self> {
        if !pose.iter().all(|v| v.is_finite()) {
            return Err(MechanicsError::NonFiniteInput { what: "pose" });
        }
        Ok(Self {
            position: pose.fixed_rows::<3>(0).into(),
            // nalgebra's (roll, pitch, yaw) is exactly R = Rz(ψ)·Ry(θ)·Rx(φ).
            orientation: UnitQuaternion::from_euler_angles(pose[3], pose[4], pose[5]),
        })
    }

    /// The 6-vector `(x, y, z, φ, θ, ψ)`; θ in [−90°, 90°], φ, ψ in (−180°, 180°].
    pub fn pose(&self) -> Vector6<f64> {
        let (roll, pitch, yaw) = self.orientation.euler_angles();
        let c = &self.position;
        Vector6::new(c.x, c.y, c.z, roll, pitch, yaw)
    }

    /// [`Self::pose`] and [`pose_dot`] at `twist` together, the Euler angles computed
    /// once for both (bit for bit what the two give separately): what an output step
    /// needs, at half the cost of the two calls.
    pub fn pose_and_rate(&self, twist: &Vector6<f64>) -> Result<(Vector6<f64>, Vector6<f64>)> {
        let pose = self.pose();
        let euler: Vector3<f64> = pose.fixed_rows::<3>(3).into();
        Ok((pose, pose_dot_at(&euler, twist)?))
    }

    /// The Euler angles `(φ, θ, ψ)` alone.
    pub fn euler_angles(&self) -> Vector3<f64> {
        let (roll, pitch, yaw) = self.orientation.euler_angles();
        Vector3::new(roll, pitch, yaw)
    }

    /// Rotation matrix `R` (U → L).
    pub fn rotation(&self) -> Matrix3<f64> {
        self.orientation.to_rotation_matrix().into_inner()
    }

    /// The pose after a displacement `(δc, δθ)` in twist coordinates:
    /// `c + δc`, `R ← exp([δθ]×)·R` (rotation about an axis fixed in L).
    pub fn displaced(&self, displacement: &Vector6<f64>) -> Self {
        let translation: Vector3<f64> = displacement.fixed_rows::<3>(0).into();
        let rotation: Vector3<f64> = displacement.fixed_rows::<3>(3).into();
        Self {
            position: self.position + translation,
            orientation: UnitQuaternion::from_scaled_axis(rotation) * self.orientation,
        }
    }

    /// Length of [`Self::coordinates`].
    pub const COORDINATES: usize = 7;

    /// `(x, y, z, q_w, q_i, q_j, q_k)`, a flat state for integrators.
    pub fn coordinates(&self) -> [f64; Self::COORDINATES] {
        let q = self.orientation.quaternion();
        [
            self.position.x,
            self.position.y,
            self.position.z,
            q.w,
            q.i,
            q.j,
            q.k,
        ]
    }

    /// Inverse of [`coordinates`](Self::coordinates); the quaternion is renormalized
    /// (integrators drift off the unit sphere), which fails only on a (near) zero quaternion.
    pub fn from_coordinates(coordinates: &[f64; Self::COORDINATES]) -> Result<Self> {
        if !coordinates.iter().all(|v| v.is_finite()) {
            return Err(MechanicsError::NonFiniteInput {
                what: "pose coordinates",
            });
        }
        let [x, y, z, w, i, j, k] = *coordinates;
        let quaternion = Quaternion::new(w, i, j, k);
        if quaternion.norm() < 1e-6 {
            return Err(MechanicsError::InvalidParameter {
                name: "quaternion",
                value: quaternion.norm(),
                reason: "norm is (near) zero: orientation undefined",
            });
        }
        Ok(Self {
            position: Vector3::new(x, y, z),
            orientation: UnitQuaternion::from_quaternion(quaternion),
        })
    }

    /// `(ċ, q̇)` for the twist `(ċ, ω)`, ω in L: `q̇ = ½ (0, ω) ⊗ q`.
    pub fn rate(&self, twist: &Vector6<f64>) -> PoseRate {
        let omega: Vector3<f64> = twist.fixed_rows::<3>(3).into();
        PoseRate {
            velocity: twist.fixed_rows::<3>(0).into(),
            orientation_rate: Quaternion::from_imag(omega) * self.orientation.quaternion() * 0.5,
        }
    }
}

/// `E(φ, θ, ψ)` with `ω = E · (φ̇, θ̇, ψ̇)` for `R = Rz(ψ)Ry(θ)Rx(φ)`:
/// `ω = ψ̇ e_z + θ̇ Rz e_y + φ̇ Rz Ry e_x`.
fn euler_rate_matrix<T: RealField + Copy>(euler: &Vector3<T>) -> Matrix3<T> {
    let (sp, cp) = euler[1].sin_cos();
    let (sy, cy) = euler[2].sin_cos();
    let (zero, one) = (T::zero(), T::one());
    Matrix3::new(
        cy * cp,
        -sy,
        zero, //
        sy * cp,
        cy,
        zero, //
        -sp,
        zero,
        one,
    )
}

/// Angular velocity `ω` in L from Euler angles `(φ, θ, ψ)` and their rates.
pub fn angular_velocity_from_euler_rates<T: RealField + Copy>(
    euler: &Vector3<T>,
    euler_rates: &Vector3<T>,
) -> Vector3<T> {
    euler_rate_matrix(euler) * euler_rates
}

/// Euler rates `(φ̇, θ̇, ψ̇)` from `ω` in L; fails at pitch ±90° (gimbal lock).
pub fn euler_rates_from_angular_velocity(
    euler: &Vector3<f64>,
    omega: &Vector3<f64>,
) -> Result<Vector3<f64>> {
    let (sp, cp) = euler[1].sin_cos();
    let (sy, cy) = euler[2].sin_cos();
    if cp.abs() < 1e-9 {
        return Err(MechanicsError::GimbalLock { pitch: euler[1] });
    }
    // Closed-form inverse of `euler_rate_matrix`.
    let roll_rate = (cy * omega.x + sy * omega.y) / cp;
    let pitch_rate = -sy * omega.x + cy * omega.y;
    let yaw_rate = omega.z + sp * roll_rate;
    Ok(Vector3::new(roll_rate, pitch_rate, yaw_rate))
}

/// Angular acceleration `ω̇ = E ë + Ė ė` in L from Euler angles and their first two
/// derivatives (e.g. for a computed-force controller's `q̄̈_d`).
pub fn angular_acceleration_from_euler<T: RealField + Copy>(
    euler: &Vector3<T>,
    euler_rates: &Vector3<T>,
    euler_accelerations: &Vector3<T>,
) -> Vector3<T> {
    let (sp, cp) = euler[1].sin_cos();
    let (sy, cy) = euler[2].sin_cos();
    let (pitch_rate, yaw_rate) = (euler_rates[1], euler_rates[2]);
    let zero = T::zero();
    let e_dot = Matrix3::new(
        -sy * cp * yaw_rate - cy * sp * pitch_rate,
        -cy * yaw_rate,
        zero, //
        cy * cp * yaw_rate - sy * sp * pitch_rate,
        -sy * yaw_rate,
        zero, //
        -cp * pitch_rate,
        zero,
        zero,
    );
    euler_rate_matrix(euler) * euler_accelerations + e_dot * euler_rates
}

/// `pose_dot = (ċ, φ̇, θ̇, ψ̇)` from the state and the twist `(ċ, ω)`.
pub fn pose_dot(pose: &PoseState, twist: &Vector6<f64>) -> Result<Vector6<f64>> {
    pose_dot_at(&pose.euler_angles(), twist)
}

/// [`pose_dot`] at the pose's Euler angles `euler`.
fn pose_dot_at(euler: &Vector3<f64>, twist: &Vector6<f64>) -> Result<Vector6<f64>> {
    let omega: Vector3<f64> = twist.fixed_rows::<3>(3).into();
    let rates = euler_rates_from_angular_velocity(euler, &omega)?;
    Ok(Vector6::new(
        twist[0], twist[1], twist[2], rates[0], rates[1], rates[2],
    ))
}

/// Twist `(ċ, ω)` from the pose 6-vector and its derivative `(ċ, φ̇, θ̇, ψ̇)`.
pub fn twist_from_pose_dot<T: RealField + Copy>(pose: &Vector6<T>, pose_dot: &Vector6<T>) -> Vector6<T> {
    let euler: Vector3<T> = pose.fixed_rows::<3>(3).into();
    let rates: Vector3<T> = pose_dot.fixed_rows::<3>(3).into();
    let omega = angular_velocity_from_euler_rates(&euler, &rates);
    Vector6::new(
        pose_dot[0],
        pose_dot[1],
        pose_dot[2],
        omega.x,
        omega.y,
        omega.z,
    )
}

/// Twist rate `(c̈, ω̇)` from the pose 6-vector and its first two derivatives.
pub fn twist_rate_from_pose_ddot<T: RealField + Copy>(
    pose: &Vector6<T>,
    pose_dot: &Vector6<T>,
    pose_ddot: &Vector6<T>,
) -> Vector6<T> {
    let euler: Vector3<T> = pose.fixed_rows::<3>(3).into();
    let rates: Vector3<T> = pose_dot.fixed_rows::<3>(3).into();
    let accelerations: Vector3<T> = pose_ddot.fixed_rows::<3>(3).into();
    let alpha = angular_acceleration_from_euler(&euler, &rates, &accelerations);
    Vector6::new(
        pose_ddot[0],
        pose_ddot[1],
        pose_ddot[2],
        alpha.x,
        alpha.y,
        alpha.z,
    )
}

/// The rotation `R = Rz(ψ)·Ry(θ)·Rx(φ)` of the Euler angles `(φ, θ, ψ)`, through the unit
/// quaternion as [`PoseState::from_pose`] and [`PoseState::rotation`] compute it (at `f64`
/// bit for bit the same matrix), for any scalar.
pub fn rotation_from_euler<T: RealField + Copy>(euler: &Vector3<T>) -> Matrix3<T> {
    UnitQuaternion::from_euler_angles(euler[0], euler[1], euler[2]).to_rotation_matrix().into_inner()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::mechanics::test_util::Prng;
    use nalgebra::Rotation3;

    #[test]
    fn rotation_is_rz_ry_rx() {
        let (roll, pitch, yaw) = (0.1, -0.2, 0.3);
        let state = PoseState::from_pose(&Vector6::new(0.0, 0.0, 0.0, roll, pitch, yaw)).unwrap();
        let expected = Rotation3::from_axis_angle(&Vector3::z_axis(), yaw)
            * Rotation3::from_axis_angle(&Vector3::y_axis(), pitch)
            * Rotation3::from_axis_angle(&Vector3::x_axis(), roll);
        assert!((state.rotation() - expected.into_inner()).norm() < 1e-14);
    }

    #[test]
    fn pose_vector_round_trips() {
        let mut rng = Prng::new(7);
        for _ in 0..200 {
            let q = rng.vector6(1.0);
            let back = PoseState::from_pose(&q).unwrap().pose();
            assert!((back - q).norm() < 1e-12, "{q} -> {back}");
            let state = PoseState::from_pose(&q).unwrap();
            let flat = PoseState::from_coordinates(&state.coordinates()).unwrap();
            assert!((flat.pose() - q).norm() < 1e-12);
        }
    }

    #[test]
    fn euler_rates_invert_and_match_finite_differences() {
        let mut rng = Prng::new(11);
        for _ in 0..100 {
            let q = rng.vector6(0.8);
            let q_dot = rng.vector6(1.0);
            let twist = twist_from_pose_dot(&q, &q_dot);
            let state = PoseState::from_pose(&q).unwrap();
            let back = pose_dot(&state, &twist).unwrap();
            assert!((back - q_dot).norm() < 1e-12);
            // ω from Euler rates must be the rotation's actual rate: Ṙ Rᵀ = [ω]×.
            let h = 1e-6;
            let r_plus = PoseState::from_pose(&(q + h * q_dot)).unwrap().rotation();
            let r_minus = PoseState::from_pose(&(q - h * q_dot)).unwrap().rotation();
            let skew = (r_plus - r_minus) / (2.0 * h) * state.rotation().transpose();
            let omega = Vector3::new(skew[(2, 1)], skew[(0, 2)], skew[(1, 0)]);
            assert!((omega - twist.fixed_rows::<3>(3)).norm() < 1e-8);
            // ω̇ from Euler accelerations vs the derivative of ω along the path.
            let q_ddot = rng.vector6(1.0);
            let alpha = twist_rate_from_pose_ddot(&q, &q_dot, &q_ddot);
            let w = |t: f64| {
                let qt = q + t * q_dot + 0.5 * t * t * q_ddot;
                twist_from_pose_dot(&qt, &(q_dot + t * q_ddot))
            };
            let alpha_fd = (w(h) - w(-h)) / (2.0 * h);
            assert!((alpha - alpha_fd).norm() < 1e-7, "{alpha} vs {alpha_fd}");
        }
    }

    #[test]
    fn pose_and_rate_is_pose_and_pose_dot_bit_for_bit() {
        let mut rng = Prng::new(13);
        for _ in 0..200 {
            let state = PoseState::from_pose(&rng.vector6(1.2)).unwrap();
            let twist = rng.vector6(2.0);
            let (pose, rate) = state.pose_and_rate(&twist).unwrap();
            let bits = |v: &Vector6<f64>| v.map(f64::to_bits);
            assert_eq!(bits(&pose), bits(&state.pose()));
            assert_eq!(bits(&rate), bits(&pose_dot(&state, &twist).unwrap()));
        }
        let locked = PoseState::from_pose(&Vector6::new(0.0, 0.0, 0.0, 0.0, std::f64::consts::FRAC_PI_2, 0.0)).unwrap();
        assert!(locked.pose_and_rate(&Vector6::new(0.0, 0.0, 0.0, 1.0, 0.0, 0.0)).is_err());
    }

    #[test]
    fn rotation_from_euler_is_the_states_rotation_bit_for_bit_and_differentiates() {
        use num_dual::Dual64;
        let mut rng = Prng::new(19);
        for _ in 0..200 {
            let q = rng.vector6(1.0);
            let euler: Vector3<f64> = q.fixed_rows::<3>(3).into();
            assert_eq!(rotation_from_euler(&euler), PoseState::from_pose(&q).unwrap().rotation());
            // Along a direction d: the dual part is dR/ds, and Ṙ Rᵀ = [ω]× with ω = E d.
            let d = rng.vector6(1.0).fixed_rows::<3>(3).into_owned();
            let dual = Vector3::from_fn(|k, _| Dual64::new(euler[k], d[k]));
            let r = rotation_from_euler(&dual);
            let (value, slope) = (r.map(|x| x.re), r.map(|x| x.eps));
            let skew = slope * value.transpose();
            let omega = angular_velocity_from_euler_rates(&euler, &d);
            assert!((Vector3::new(skew[(2, 1)], skew[(0, 2)], skew[(1, 0)]) - omega).norm() < 1e-13);
        }
    }

    #[test]
    fn gimbal_lock_and_bad_input_are_errors() {
        let euler = Vector3::new(0.0, std::f64::consts::FRAC_PI_2, 0.0);
        assert!(euler_rates_from_angular_velocity(&euler, &Vector3::x()).is_err());
        assert!(PoseState::from_pose(&Vector6::new(f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0)).is_err());
        assert!(PoseState::from_coordinates(&[0.0; 7]).is_err());
    }

    #[test]
    fn quaternion_rate_matches_displacement() {
        let state = PoseState::from_pose(&Vector6::new(0.1, 0.0, -0.1, 0.2, 0.1, -0.3)).unwrap();
        let twist = Vector6::new(0.1, -0.2, 0.3, 0.4, -0.5, 0.6);
        let h = 1e-6;
        let rate = state.rate(&twist).coordinates();
        let plus = state.displaced(&(h * twist)).coordinates();
        let minus = state.displaced(&(-h * twist)).coordinates();
        for k in 0..7 {
            assert!(((plus[k] - minus[k]) / (2.0 * h) - rate[k]).abs() < 1e-9);
        }
    }
}
