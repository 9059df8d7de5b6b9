//! Inverse kinematics (closed form), the leg Jacobian `J_l`, and Newton–Raphson
//! forward kinematics (MODEL.md sections 1-2).
//!
//! Two forms of the same closed-form inverse kinematics: over lanes in `f64`
//! ([`JointLanes`], the plant's hot path, laid out so it vectorizes), and for any scalar
//! `T: RealField + Copy` ([`Joints::legs`], [`Legs`]) so that a controller's exact
//! derivatives with respect to the reference pose come from forward-mode automatic
//! differentiation of the very code that computes its values (a dual number for `T`).
//! At `f64` the generic form does the lanes' operations in their order, so it gives the
//! same numbers bit for bit (tested).

use super::geometry::Joints;
use super::pose::{rotation_from_euler, PoseState};
use super::{MechanicsError, Result};
use nalgebra::{Matrix3, Matrix6, RealField, Vector3, Vector6};

/// Shorter legs than this have no usable direction.
const MIN_LEG_LENGTH: f64 = 1e-9;

/// One leg at one pose, all in L.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Leg {
    /// Upper joint relative to the platform COM, `R a_i`.
    pub upper_joint: Vector3<f64>,
    /// Leg vector `L_i = c + R a_i − b_i`.
    pub vector: Vector3<f64>,
    /// Length `l_i = |L_i|`.
    pub length: f64,
    /// Unit vector `n_i = L_i / l_i`, pointing from base to platform.
    pub unit: Vector3<f64>,
}

/// Inverse kinematics of one pose, computed once and reused by the dynamics.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LegKinematics {
    /// Platform rotation `R` (U → L).
    pub rotation: Matrix3<f64>,
    pub legs: [Leg; 6],
    /// Leg Jacobian `J_l`, rows `[n_iᵀ, ((R a_i) × n_i)ᵀ]`: `l̇ = J_l (ċ, ω)`.
    pub jacobian: Matrix6<f64>,
}

impl Default for LegKinematics {
    /// All zeros (no pose): a buffer for [`Joints::inverse_kinematics_into`].
    fn default() -> Self {
        let leg = Leg { upper_joint: Vector3::zeros(), vector: Vector3::zeros(), length: 0.0, unit: Vector3::zeros() };
        Self { rotation: Matrix3::zeros(), legs: [leg; 6], jacobian: Matrix6::zeros() }
    }
}

impl LegKinematics {
    /// The inverse kinematics from its parts over lanes ([`JointLanes::leg_vectors_into`]).
    #[inline(always)]
    pub fn from_lanes(rotation: Matrix3<f64>, vectors: &LegVectors, legs: &LegJacobian) -> Self {
        let at = |v: &[[f64; 6]; 3], i: usize| Vector3::new(v[0][i], v[1][i], v[2][i]);
        let legs_at = std::array::from_fn(|i| Leg {
            upper_joint: at(&vectors.upper_joint, i),
            vector: at(&vectors.vector, i),
            length: legs.lengths[i],
            unit: legs.jacobian.fixed_view::<1, 3>(i, 0).transpose(),
        });
        Self { rotation, legs: legs_at, jacobian: legs.jacobian }
    }

    pub fn lengths(&self) -> [f64; 6] {
        self.legs.map(|leg| leg.length)
    }

    /// `l̇ = J_l q̄̇`.
    pub fn length_rates(&self, twist: &Vector6<f64>) -> [f64; 6] {
        let rates = self.jacobian * twist;
        rates.into()
    }

    /// `q̄̇ = J_l⁻¹ l̇`; fails at a kinematic singularity.
    pub fn twist_from_length_rates(&self, length_rates: &[f64; 6]) -> Result<Vector6<f64>> {
        self.jacobian
            .lu()
            .solve(&Vector6::from(*length_rates))
            .filter(|v| v.iter().all(|x| x.is_finite()))
            .ok_or(MechanicsError::SingularJacobian)
    }

    /// Generalized force of the leg forces, `J_lᵀ F` (force and torque about the COM, in L).
    pub fn wrench_from_leg_forces(&self, forces: &[f64; 6]) -> Vector6<f64> {
        self.jacobian.transpose() * Vector6::from(*forces)
    }

    /// Leg forces `F = J_l⁻ᵀ W` that produce the wrench `W`; fails at a singularity.
    pub fn leg_forces_from_wrench(&self, wrench: &Vector6<f64>) -> Result<[f64; 6]> {
        self.jacobian
            .transpose()
            .lu()
            .solve(wrench)
            .filter(|v| v.iter().all(|x| x.is_finite()))
            .map(Into::into)
            .ok_or(MechanicsError::SingularJacobian)
    }
}

/// Lengths `l_i` and the leg Jacobian `J_l` at one pose ([`JointLanes::leg_jacobian_into`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LegJacobian {
    pub lengths: [f64; 6],
    /// Rows `[n_iᵀ, ((R a_i) × n_i)ᵀ]`, as [`LegKinematics::jacobian`].
    pub jacobian: Matrix6<f64>,
}

impl Default for LegJacobian {
    /// All zeros (no pose): a buffer for [`JointLanes::leg_jacobian_into`].
    fn default() -> Self {
        Self { lengths: [0.0; 6], jacobian: Matrix6::zeros() }
    }
}

impl LegJacobian {
    /// `l̇ = J_l q̄̇`, column by column over the six legs.
    #[inline(always)]
    pub fn length_rates(&self, twist: &Vector6<f64>) -> [f64; 6] {
        let mut rates = [0.0; 6];
        for (k, column) in self.jacobian.column_iter().enumerate() {
            for i in 0..6 {
                rates[i] += column[i] * twist[k];
            }
        }
        rates
    }

    /// `J_lᵀ F`, as [`LegKinematics::wrench_from_leg_forces`].
    #[inline(always)]
    pub fn wrench_from_leg_forces(&self, forces: &[f64; 6]) -> Vector6<f64> {
        self.jacobian.tr_mul(&Vector6::from(*forces))
    }
}

/// The joints `a_i` (in U) and `b_i` (in L) over lanes, `[coordinate][leg]`: the
/// layout in which the six legs' kinematics vectorizes (one leg per lane; `J_l`'s
/// columns are such lanes). [`Joints::lanes`] makes it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointLanes {
    upper: [[f64; 6]; 3],
    lower: [[f64; 6]; 3],
}

/// `R a_i` and `L_i` over lanes, `[coordinate][leg]`: with `R`, what [`LegKinematics`]
/// keeps beyond `l` and `J_l` ([`JointLanes::leg_vectors_into`] makes them,
/// [`LegKinematics::from_lanes`] assembles the whole).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct LegVectors {
    pub upper_joint: [[f64; 6]; 3],
    pub vector: [[f64; 6]; 3],
}

impl JointLanes {
    /// Lengths and `J_l` alone (what a right-hand side with the 13-body terms frozen
    /// needs), the same numbers as [`Joints::inverse_kinematics`].
    #[inline(always)]
    pub fn leg_jacobian_into(&self, pose: &PoseState, out: &mut LegJacobian) -> Result<()> {
        self.legs_into(pose, &mut LegVectors::default(), &mut out.lengths, &mut out.jacobian.data.0)?;
        Ok(())
    }

    /// [`Self::leg_jacobian_into`], also keeping `R a_i` and `L_i` in `vectors`, and
    /// returning `R`: everything [`Joints::inverse_kinematics`] computes, in lanes
    /// ([`LegKinematics::from_lanes`] makes it of them, the same numbers).
    #[inline(always)]
    pub fn leg_vectors_into(&self, pose: &PoseState, out: &mut LegJacobian, vectors: &mut LegVectors) -> Result<Matrix3<f64>> {
        self.legs_into(pose, vectors, &mut out.lengths, &mut out.jacobian.data.0)
    }

    /// The closed-form inverse kinematics over lanes: `R a_i`, `L_i = c + R a_i − b_i`,
    /// `l_i = |L_i|`, `n_i = L_i / l_i` and `(R a_i) × n_i`, the last two as `J_l`'s
    /// columns. Returns `R`.
    #[inline(always)]
    fn legs_into(&self, pose: &PoseState, v: &mut LegVectors, lengths: &mut [f64; 6], columns: &mut [[f64; 6]; 6]) -> Result<Matrix3<f64>> {
        let rotation = pose.rotation();
        let c = pose.position;
        if !c.iter().chain(rotation.iter()).all(|v| v.is_finite()) {
            return Err(MechanicsError::NonFiniteInput { what: "pose" });
        }
        let [ax, ay, az] = &self.upper;
        for row in 0..3 {
            let (r0, r1, r2) = (rotation[(row, 0)], rotation[(row, 1)], rotation[(row, 2)]);
            for i in 0..6 {
                v.upper_joint[row][i] = r0 * ax[i] + r1 * ay[i] + r2 * az[i];
                v.vector[row][i] = c[row] + v.upper_joint[row][i] - self.lower[row][i];
            }
        }
        let [lx, ly, lz] = &v.vector;
        let [ux, uy, uz] = &v.upper_joint;
        let [nx, ny, nz, mx, my, mz] = columns;
        for i in 0..6 {
            lengths[i] = (lx[i] * lx[i] + ly[i] * ly[i] + lz[i] * lz[i]).sqrt();
            let inv = 1.0 / lengths[i];
            (nx[i], ny[i], nz[i]) = (lx[i] * inv, ly[i] * inv, lz[i] * inv);
            mx[i] = uy[i] * nz[i] - uz[i] * ny[i];
            my[i] = uz[i] * nx[i] - ux[i] * nz[i];
            mz[i] = ux[i] * ny[i] - uy[i] * nx[i];
        }
        if let Some(i) = lengths.iter().position(|&length| length.is_nan() || length <= MIN_LEG_LENGTH) {
            return Err(MechanicsError::DegenerateLeg { leg: i + 1, length: lengths[i] });
        }
        Ok(rotation)
    }
}

/// The closed-form inverse kinematics of one pose for any scalar ([`Joints::legs`]):
/// what [`LegKinematics`] holds, leg by leg.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Legs<T: RealField + Copy> {
    /// Platform rotation `R` (U → L).
    pub rotation: Matrix3<T>,
    /// `R a_i`, the upper joints relative to the COM.
    pub upper_joint: [Vector3<T>; 6],
    /// `L_i = c + R a_i − b_i`.
    pub vector: [Vector3<T>; 6],
    /// `l_i = |L_i|`.
    pub lengths: [T; 6],
    /// `J_l`, rows `[n_iᵀ, ((R a_i) × n_i)ᵀ]`: `l̇ = J_l (ċ, ω)`.
    pub jacobian: Matrix6<T>,
}

impl<T: RealField + Copy> Legs<T> {
    /// `l̇ = J_l q̄̇`, as [`LegKinematics::length_rates`].
    pub fn length_rates(&self, twist: &Vector6<T>) -> [T; 6] {
        let rates = self.jacobian * twist;
        rates.into()
    }
}

impl Legs<f64> {
    /// The same numbers as a [`LegKinematics`].
    pub fn kinematics(&self) -> LegKinematics {
        let legs = std::array::from_fn(|i| Leg {
            upper_joint: self.upper_joint[i],
            vector: self.vector[i],
            length: self.lengths[i],
            unit: self.jacobian.fixed_view::<1, 3>(i, 0).transpose(),
        });
        LegKinematics { rotation: self.rotation, legs, jacobian: self.jacobian }
    }
}

impl Joints {
    /// The closed-form inverse kinematics at COM position `position` and rotation
    /// `rotation`, for any scalar: the lanes' arithmetic ([`JointLanes`]) leg by leg, so at
    /// `f64` bit for bit [`Joints::inverse_kinematics`] of that pose. The same errors.
    pub fn legs<T: RealField + Copy>(&self, position: &Vector3<T>, rotation: &Matrix3<T>) -> Result<Legs<T>> {
        if !position.iter().chain(rotation.iter()).all(|v| v.is_finite()) {
            return Err(MechanicsError::NonFiniteInput { what: "pose" });
        }
        let scalar = |v: f64| T::from_f64(v).expect("every RealField holds an f64");
        let mut upper_joint = [Vector3::zeros(); 6];
        let mut vector = [Vector3::zeros(); 6];
        for i in 0..6 {
            let (a, b) = (self.upper[i].map(scalar), self.lower[i].map(scalar));
            for row in 0..3 {
                let (r0, r1, r2) = (rotation[(row, 0)], rotation[(row, 1)], rotation[(row, 2)]);
                upper_joint[i][row] = r0 * a[0] + r1 * a[1] + r2 * a[2];
                vector[i][row] = position[row] + upper_joint[i][row] - b[row];
            }
        }
        let mut lengths = [T::zero(); 6];
        let mut jacobian = Matrix6::zeros();
        for i in 0..6 {
            let (l, u) = (&vector[i], &upper_joint[i]);
            lengths[i] = (l[0] * l[0] + l[1] * l[1] + l[2] * l[2]).sqrt();
            let inv = T::one() / lengths[i];
            let n = [l[0] * inv, l[1] * inv, l[2] * inv];
            let m = [u[1] * n[2] - u[2] * n[1], u[2] * n[0] - u[0] * n[2], u[0] * n[1] - u[1] * n[0]];
            for k in 0..3 {
                jacobian[(i, k)] = n[k];
                jacobian[(i, 3 + k)] = m[k];
            }
        }
        let min = scalar(MIN_LEG_LENGTH);
        if let Some(i) = lengths.iter().position(|&length| !(length > min)) {
            let length = lengths[i].to_subset().unwrap_or(f64::NAN);
            return Err(MechanicsError::DegenerateLeg { leg: i + 1, length });
        }
        Ok(Legs { rotation: *rotation, upper_joint, vector, lengths, jacobian })
    }

    /// [`Self::legs`] at the pose 6-vector `(x, y, z, φ, θ, ψ)` (`R = Rz(ψ)·Ry(θ)·Rx(φ)`
    /// through the quaternion, as [`PoseState::from_pose`]).
    pub fn legs_at_pose<T: RealField + Copy>(&self, pose: &Vector6<T>) -> Result<Legs<T>> {
        if !pose.iter().all(|v| v.is_finite()) {
            return Err(MechanicsError::NonFiniteInput { what: "pose" });
        }
        let position: Vector3<T> = pose.fixed_rows::<3>(0).into();
        let euler: Vector3<T> = pose.fixed_rows::<3>(3).into();
        self.legs(&position, &rotation_from_euler(&euler))
    }
}

/// Result of [`Joints::forward_kinematics`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ForwardKinematics {
    pub pose: PoseState,
    /// Inverse kinematics at the solution (reuse it: it is already computed).
    pub legs: LegKinematics,
    /// Newton iterations taken (0 if the guess already met the tolerance).
    pub iterations: usize,
    /// `max_i |l_i(q) − l_meas,i|` at the solution, m.
    pub residual: f64,
}

impl Joints {
    /// Closed-form inverse kinematics: leg vectors, lengths, unit vectors and `J_l`.
    pub fn inverse_kinematics(&self, pose: &PoseState) -> Result<LegKinematics> {
        let mut out = LegKinematics::default();
        self.inverse_kinematics_into(pose, &mut out)?;
        Ok(out)
    }

    /// [`Self::inverse_kinematics`] into `out` (no copy of the result).
    pub fn inverse_kinematics_into(&self, pose: &PoseState, out: &mut LegKinematics) -> Result<()> {
        let mut vectors = LegVectors::default();
        let mut legs = LegJacobian::default();
        let rotation = self.lanes().leg_vectors_into(pose, &mut legs, &mut vectors)?;
        *out = LegKinematics::from_lanes(rotation, &vectors, &legs);
        Ok(())
    }

    /// The joints as lanes, for [`JointLanes::leg_jacobian_into`].
    pub fn lanes(&self) -> JointLanes {
        let coordinate = |v: &[Vector3<f64>; 6], k: usize| -> [f64; 6] { std::array::from_fn(|i| v[i][k]) };
        JointLanes {
            upper: std::array::from_fn(|k| coordinate(&self.upper, k)),
            lower: std::array::from_fn(|k| coordinate(&self.lower, k)),
        }
    }

    /// Pose from six measured lengths: Newton–Raphson on `l(q) − l_meas`, starting at
    /// `guess` (use the last pose: then 1–3 iterations suffice). Steps are twists
    /// `δq = J_l⁻¹ (l_meas − l(q))` applied with [`PoseState::displaced`].
    ///
    /// Errors: non-finite or non-positive lengths, bad tolerance, singular Jacobian,
    /// a non-finite step (`Diverged`), or no convergence in `max_iterations` (what
    /// unreachable lengths give; the cost is bounded by `max_iterations`).
    pub fn forward_kinematics(
        &self,
        lengths: &[f64; 6],
        guess: &PoseState,
        tolerance: f64,
        max_iterations: usize,
    ) -> Result<ForwardKinematics> {
        if !lengths.iter().all(|l| l.is_finite()) {
            return Err(MechanicsError::NonFiniteInput {
                what: "leg lengths",
            });
        }
        if let Some(i) = lengths.iter().position(|&l| l <= MIN_LEG_LENGTH) {
            return Err(MechanicsError::DegenerateLeg {
                leg: i + 1,
                length: lengths[i],
            });
        }
        if !(tolerance > 0.0 && tolerance.is_finite()) {
            return Err(MechanicsError::InvalidParameter {
                name: "tolerance",
                value: tolerance,
                reason: "must be positive and finite",
            });
        }
        let target = Vector6::from(*lengths);
        let mut pose = *guess;
        let mut iteration = 0;
        loop {
            let legs = self.inverse_kinematics(&pose)?;
            let error = target - Vector6::from(legs.lengths());
            let residual = error.amax();
            if residual <= tolerance {
                return Ok(ForwardKinematics {
                    pose,
                    legs,
                    iterations: iteration,
                    residual,
                });
            }
            if iteration >= max_iterations {
                return Err(MechanicsError::NotConverged {
                    iterations: iteration,
                    residual,
                });
            }
            iteration += 1;
            let step = legs.twist_from_length_rates(&error.into())?;
            // Trust region: a linearized step longer than a quarter leg (or a quarter
            // radian) overshoots; shorten it so far guesses still converge. Tracking steps
            // (1 ms apart) are far smaller and keep Newton's quadratic convergence.
            let size = step
                .fixed_rows::<3>(0)
                .norm()
                .max(step.fixed_rows::<3>(3).norm() * self.l0);
            if !size.is_finite() {
                return Err(MechanicsError::Diverged {
                    iteration,
                    step: size,
                });
            }
            let limit = 0.25 * self.l0;
            let step = if size > limit {
                step * (limit / size)
            } else {
                step
            };
            pose = pose.displaced(&step);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::mechanics::geometry::Geometry;
    use crate::physics::mechanics::test_util::Prng;

    fn joints() -> Joints {
        Geometry::default().joints().unwrap()
    }

    #[test]
    fn home_lengths_are_l0() {
        let j = joints();
        let legs = j.inverse_kinematics(&PoseState::home()).unwrap();
        for l in legs.lengths() {
            assert!((l - j.l0).abs() < 1e-12);
        }
    }

    #[test]
    fn leg_jacobian_matches_finite_differences() {
        let j = joints();
        let mut rng = Prng::new(3);
        let h = 1e-6;
        let mut worst: f64 = 0.0;
        for _ in 0..50 {
            let pose = rng.pose_near_home();
            let legs = j.inverse_kinematics(&pose).unwrap();
            for k in 0..6 {
                let mut e = Vector6::zeros();
                e[k] = h;
                let plus = j.inverse_kinematics(&pose.displaced(&e)).unwrap().lengths();
                let minus = j
                    .inverse_kinematics(&pose.displaced(&-e))
                    .unwrap()
                    .lengths();
                for i in 0..6 {
                    let fd = (plus[i] - minus[i]) / (2.0 * h);
                    worst = worst.max((fd - legs.jacobian[(i, k)]).abs());
                }
            }
        }
        assert!(worst < 1e-8, "worst Jacobian error {worst:e}");
    }

    #[test]
    fn scalar_generic_legs_are_the_lanes_bit_for_bit() {
        let j = joints();
        let mut rng = Prng::new(17);
        for _ in 0..200 {
            let pose = rng.pose_near_home();
            let lanes = j.inverse_kinematics(&pose).unwrap();
            let generic = j.legs_at_pose(&pose.pose()).unwrap();
            // The 6-vector round trip is not exact, so compare at the state itself too.
            let at_state = j.legs(&pose.position, &pose.rotation()).unwrap().kinematics();
            assert_eq!(at_state, lanes);
            let again = PoseState::from_pose(&pose.pose()).unwrap();
            assert_eq!(generic.kinematics(), j.inverse_kinematics(&again).unwrap());
            let twist = rng.vector6(0.5);
            let bits = |r: [f64; 6]| r.map(f64::to_bits);
            assert_eq!(bits(generic.length_rates(&twist)), bits(j.inverse_kinematics(&again).unwrap().length_rates(&twist)));
        }
        let bad = Vector6::new(f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0);
        assert_eq!(j.legs_at_pose(&bad).unwrap_err(), MechanicsError::NonFiniteInput { what: "pose" });
        // A pose that puts the upper joint of leg 1 on its lower joint.
        let a1 = j.upper[0];
        let b1 = j.lower[0];
        let degenerate = j.legs(&(b1 - a1), &Matrix3::identity());
        assert!(matches!(degenerate, Err(MechanicsError::DegenerateLeg { leg: 1, .. })), "{degenerate:?}");
    }

    #[test]
    fn dual_numbers_give_the_exact_derivative_of_lengths_and_rates() {
        use num_dual::Dual64;
        let j = joints();
        let mut rng = Prng::new(23);
        for _ in 0..50 {
            let (pose, pose_dot) = (rng.pose_near_home().pose(), rng.vector6(0.5));
            let (d_pose, d_pose_dot) = (rng.vector6(1.0), rng.vector6(1.0));
            let dual = |x: &Vector6<f64>, dx: &Vector6<f64>| Vector6::from_fn(|k, _| Dual64::new(x[k], dx[k]));
            let (p, pd) = (dual(&pose, &d_pose), dual(&pose_dot, &d_pose_dot));
            let legs = j.legs_at_pose(&p).unwrap();
            let rates = legs.length_rates(&crate::physics::mechanics::twist_from_pose_dot(&p, &pd));
            let at = |s: f64| {
                let (q, qd) = (pose + s * d_pose, pose_dot + s * d_pose_dot);
                let legs = j.legs_at_pose(&q).unwrap();
                (legs.lengths, legs.length_rates(&crate::physics::mechanics::twist_from_pose_dot(&q, &qd)))
            };
            // Richardson-extrapolated central differences, error O(h⁴).
            let central = |h: f64| {
                let ((lp, rp), (lm, rm)) = (at(h), at(-h));
                (std::array::from_fn::<f64, 6, _>(|i| (lp[i] - lm[i]) / (2.0 * h)), std::array::from_fn::<f64, 6, _>(|i| (rp[i] - rm[i]) / (2.0 * h)))
            };
            let ((lc, rc), (lf, rf)) = (central(1e-3), central(5e-4));
            for i in 0..6 {
                let (fd_l, fd_r) = ((4.0 * lf[i] - lc[i]) / 3.0, (4.0 * rf[i] - rc[i]) / 3.0);
                assert!((legs.lengths[i].eps - fd_l).abs() <= 1e-9 * fd_l.abs().max(1.0), "{} vs {fd_l}", legs.lengths[i].eps);
                assert!((rates[i].eps - fd_r).abs() <= 1e-9 * fd_r.abs().max(1.0), "{} vs {fd_r}", rates[i].eps);
                assert_eq!(legs.lengths[i].re, at(0.0).0[i]);
            }
        }
    }

    #[test]
    fn forward_kinematics_inverts_inverse_kinematics() {
        let j = joints();
        let mut rng = Prng::new(42);
        let (mut worst_pose, mut worst_length, mut max_iter, mut tested) = (0.0f64, 0.0f64, 0, 0);
        while tested < 500 {
            let truth = rng.pose_near_home();
            let lengths = j.inverse_kinematics(&truth).unwrap().lengths();
            if !j.within_stroke(&lengths) {
                continue;
            }
            tested += 1;
            let fk = j
                .forward_kinematics(&lengths, &PoseState::home(), 1e-12, 20)
                .unwrap();
            let back = j.inverse_kinematics(&fk.pose).unwrap().lengths();
            for i in 0..6 {
                worst_length = worst_length.max((back[i] - lengths[i]).abs());
            }
            worst_pose = worst_pose.max((fk.pose.pose() - truth.pose()).amax());
            max_iter = max_iter.max(fk.iterations);
        }
        eprintln!("FK from home: worst pose error {worst_pose:e}, length residual {worst_length:e}, max iterations {max_iter}");
        assert!(worst_pose <= 1e-10 && worst_length <= 1e-10);
    }

    #[test]
    fn forward_kinematics_tracks_in_few_iterations() {
        // A controller calls FK every 1 ms from the previous pose along a fast motion
        // (roll 5° at 1.5 Hz plus heave 10 mm at 3 Hz, the paper's largest rates).
        let j = joints();
        let (dt, mut previous, mut max_iter) = (1e-3, PoseState::home(), 0);
        for step in 1..=2000 {
            let t = step as f64 * dt;
            let w = 2.0 * std::f64::consts::PI;
            let q = Vector6::new(
                0.0,
                0.0,
                0.01 * (3.0 * w * t).sin(),
                5f64.to_radians() * (1.5 * w * t).sin(),
                0.0,
                0.0,
            );
            let truth = PoseState::from_pose(&q).unwrap();
            let lengths = j.inverse_kinematics(&truth).unwrap().lengths();
            let fk = j
                .forward_kinematics(&lengths, &previous, 1e-10, 10)
                .unwrap();
            assert!((fk.pose.pose() - q).amax() < 1e-9);
            max_iter = max_iter.max(fk.iterations);
            previous = fk.pose;
        }
        eprintln!("FK tracking: max iterations {max_iter}");
        assert!(max_iter <= 3, "took {max_iter} iterations");
    }

    #[test]
    fn forward_kinematics_rejects_unreachable_lengths() {
        let j = joints();
        let unreachable = [
            [0.05; 6],                          // far below any assembly
            [0.5, 3.0, 1.83, 1.83, 1.83, 1.83], // adjacent legs violate the triangle inequality
            [10.0, 0.2, 10.0, 0.2, 10.0, 0.2],
        ];
        for lengths in unreachable {
            let result = j.forward_kinematics(&lengths, &PoseState::home(), 1e-10, 50);
            assert!(result.is_err(), "{lengths:?} gave {result:?}");
            eprintln!("{lengths:?}: {}", result.unwrap_err());
        }
        // A reachable target with too few iterations is reported, not silently accepted.
        let far = j
            .inverse_kinematics(
                &PoseState::from_pose(&Vector6::new(0.1, 0.0, 0.1, 0.0, 0.1, 0.0)).unwrap(),
            )
            .unwrap();
        assert!(matches!(
            j.forward_kinematics(&far.lengths(), &PoseState::home(), 1e-12, 1),
            Err(MechanicsError::NotConverged { iterations: 1, .. })
        ));
        assert!(matches!(
            j.forward_kinematics(&[f64::NAN; 6], &PoseState::home(), 1e-10, 50),
            Err(MechanicsError::NonFiniteInput { .. })
        ));
        assert!(j
            .forward_kinematics(&[-1.0; 6], &PoseState::home(), 1e-10, 50)
            .is_err());
        assert!(j
            .forward_kinematics(&[1.83; 6], &PoseState::home(), 0.0, 50)
            .is_err());
    }

    #[test]
    fn stroke_limit_poses_are_found() {
        let j = joints();
        for lengths in [[j.min_length(); 6], [j.max_length(); 6]] {
            let fk = j
                .forward_kinematics(&lengths, &PoseState::home(), 1e-12, 30)
                .unwrap();
            let q = fk.pose.pose();
            // Equal lengths keep the 3-fold symmetry: pure heave.
            assert!(
                q.fixed_rows::<2>(0).amax() < 1e-10 && q.fixed_rows::<3>(3).amax() < 1e-10,
                "{q}"
            );
        }
    }
}
