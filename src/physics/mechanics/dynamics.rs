//! The 13-body dynamics, eqs (11)–(14) as corrected in MODEL.md section 2:
//! `M(q) q̄̈ + C(q, q̄̇) q̄̇ − G(q) = J_lᵀ F_a + W_ext`.
//!
//! Each leg is a cylinder (body b, universal joint at `b_i`, COM at `e_b` from `b_i`
//! along `n_i`) and a rod (body a, spherical joint at `a_i`, COM at `e_a` from `a_i`
//! along `−n_i`); spin about the leg axis is neglected, `ω_li = n_i × v_ai / l_i`.
//! Every body's velocity is a linear map of the upper joint's velocity `v_ai`,
//! itself `J_ai q̄̇` with `J_ai = [I₃, −[R a_i]×]`. Kane's equations then give
//! `M = Σ Jᵀ m J` and `C q̄̇ = Σ Jᵀ m (J̇ q̄̇)` (plus gyroscopic terms), where `J̇ q̄̇`
//! is each body's bias acceleration, derived analytically below.

use super::geometry::{Geometry, Joints};
use super::kinematics::{Leg, LegKinematics};
use super::pose::{PoseRate, PoseState};
use super::{MechanicsError, Result};
use nalgebra::{Matrix3, Matrix3x6, Matrix6, Vector3, Vector6};

/// Masses and inertias (MODEL.md section 5). Inertias about each body's COM.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassProperties {
    /// Platform (with payload) mass `m_p`, kg.
    pub m_p: f64,
    /// Platform principal inertia `I_p^U` about its COM in U, kg·m².
    pub i_p: [f64; 3],
    /// Rod + piston mass `m_a`.
    pub m_a: f64,
    /// Rod COM distance from the upper joint `a_i`, along `−n_i`.
    pub e_a: f64,
    /// Rod inertia `[axial I_ax, transverse I_ay]`.
    pub i_a: [f64; 2],
    /// Cylinder mass `m_b`.
    pub m_b: f64,
    /// Cylinder COM distance from the lower joint `b_i`, along `n_i`.
    pub e_b: f64,
    /// Cylinder inertia `[axial I_bx, transverse I_by]`.
    pub i_b: [f64; 2],
    /// Gravity in L, m/s².
    pub gravity: Vector3<f64>,
}

impl Default for MassProperties {
    fn default() -> Self {
        Self {
            m_p: 137.0,
            i_p: [12.0, 12.0, 21.0],
            m_a: 15.0,
            e_a: 0.5,
            i_a: [0.004, 1.3],
            m_b: 30.0,
            e_b: 0.5,
            i_b: [0.05, 2.5],
            gravity: Vector3::new(0.0, 0.0, -9.81),
        }
    }
}

impl MassProperties {
    pub fn validate(&self) -> Result<()> {
        let check = |name, value: f64, ok: bool, reason| {
            if value.is_finite() && ok {
                Ok(())
            } else {
                Err(MechanicsError::InvalidParameter { name, value, reason })
            }
        };
        // The platform must have mass and inertia, or M is singular; legs may be massless.
        check("m_p", self.m_p, self.m_p > 0.0, "must be positive")?;
        for (name, i) in [("I_p[1]", self.i_p[0]), ("I_p[2]", self.i_p[1]), ("I_p[3]", self.i_p[2])] {
            check(name, i, i > 0.0, "must be positive")?;
        }
        check("m_a", self.m_a, self.m_a >= 0.0, "must be non-negative")?;
        check("m_b", self.m_b, self.m_b >= 0.0, "must be non-negative")?;
        check("e_a", self.e_a, self.e_a >= 0.0, "must be non-negative")?;
        check("e_b", self.e_b, self.e_b >= 0.0, "must be non-negative")?;
        for (name, i) in [("I_a[1]", self.i_a[0]), ("I_a[2]", self.i_a[1]), ("I_b[1]", self.i_b[0]), ("I_b[2]", self.i_b[1])] {
            check(name, i, i >= 0.0, "must be non-negative")?;
        }
        for (name, g) in [("g[1]", self.gravity.x), ("g[2]", self.gravity.y), ("g[3]", self.gravity.z)] {
            check(name, g, true, "must be finite")?;
        }
        Ok(())
    }
}

/// `M(q)`, `C(q, q̄̇) q̄̇` and `G(q)` at one state, from one pass over the bodies.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DynamicsTerms {
    pub mass_matrix: Matrix6<f64>,
    pub velocity_product: Vector6<f64>,
    pub gravity: Vector6<f64>,
}

/// The platform's mechanics: joints plus mass properties.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mechanics {
    pub geometry: Geometry,
    pub joints: Joints,
    pub mass: MassProperties,
}

/// Velocity maps of one leg's bodies from the upper joint velocity `v_a` (all in L).
struct LegBodyJacobians {
    /// `P = I − n nᵀ`, projection across the leg.
    across: Matrix3<f64>,
    /// Rod COM: `v_ac = [I − (e_a/l) P] v_a`.
    rod: Matrix3<f64>,
    /// Cylinder COM: `v_bc = (e_b/l) P v_a`.
    cylinder: Matrix3<f64>,
    /// Leg angular velocity: `ω_l = ([n]×/l) v_a`.
    swing: Matrix3<f64>,
    /// Rod + cylinder inertia in L (eqs 4–5 corrected): `(I_ax+I_bx) n nᵀ + (I_ay+I_by) P`.
    inertia: Matrix3<f64>,
}

/// `J_ai = [I₃, −[R a_i]×]`: velocity of the upper joint from the twist.
fn upper_joint_jacobian(upper_joint: &Vector3<f64>) -> Matrix3x6<f64> {
    let mut j = Matrix3x6::zeros();
    j.fixed_view_mut::<3, 3>(0, 0).copy_from(&Matrix3::identity());
    j.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-upper_joint.cross_matrix()));
    j
}

/// Generalized force of a force `f` applied at the upper joint: `J_aiᵀ f = (f, R a_i × f)`.
fn at_upper_joint(upper_joint: &Vector3<f64>, force: &Vector3<f64>) -> Vector6<f64> {
    let torque = upper_joint.cross(force);
    Vector6::new(force.x, force.y, force.z, torque.x, torque.y, torque.z)
}

fn twist_parts(twist: &Vector6<f64>) -> (Vector3<f64>, Vector3<f64>) {
    (twist.fixed_rows::<3>(0).into(), twist.fixed_rows::<3>(3).into())
}

impl Mechanics {
    pub fn new(geometry: Geometry, mass: MassProperties) -> Result<Self> {
        mass.validate()?;
        Ok(Self { geometry, joints: geometry.joints()?, mass })
    }

    /// Inverse kinematics at `pose` (see [`Joints::inverse_kinematics`]).
    pub fn leg_kinematics(&self, pose: &PoseState) -> Result<LegKinematics> {
        self.joints.inverse_kinematics(pose)
    }

    /// Platform inertia in L, `I_p = R I_p^U Rᵀ`.
    fn platform_inertia(&self, rotation: &Matrix3<f64>) -> Matrix3<f64> {
        let i_p = &self.mass.i_p;
        rotation * Matrix3::from_diagonal(&Vector3::new(i_p[0], i_p[1], i_p[2])) * rotation.transpose()
    }

    fn leg_body_jacobians(&self, leg: &Leg) -> LegBodyJacobians {
        let (n, l) = (leg.unit, leg.length);
        let m = &self.mass;
        let along = n * n.transpose();
        let across = Matrix3::identity() - along;
        LegBodyJacobians {
            across,
            rod: Matrix3::identity() - across * (m.e_a / l),
            cylinder: across * (m.e_b / l),
            swing: n.cross_matrix() / l,
            inertia: along * (m.i_a[0] + m.i_b[0]) + across * (m.i_a[1] + m.i_b[1]),
        }
    }

    /// `M`, `C q̄̇` and `G` in one pass (what a computed-force controller needs).
    pub fn dynamics_terms(&self, legs: &LegKinematics, twist: &Vector6<f64>) -> DynamicsTerms {
        let m = &self.mass;
        let (velocity, omega) = twist_parts(twist);
        let platform_inertia = self.platform_inertia(&legs.rotation);

        let mut mass_matrix = Matrix6::zeros();
        mass_matrix.fixed_view_mut::<3, 3>(0, 0).copy_from(&(Matrix3::identity() * m.m_p));
        mass_matrix.fixed_view_mut::<3, 3>(3, 3).copy_from(&platform_inertia);
        let gyroscopic = omega.cross(&(platform_inertia * omega));
        let mut velocity_product = Vector6::new(0.0, 0.0, 0.0, gyroscopic.x, gyroscopic.y, gyroscopic.z);
        let mut gravity = Vector6::new(m.m_p * m.gravity.x, m.m_p * m.gravity.y, m.m_p * m.gravity.z, 0.0, 0.0, 0.0);

        for leg in &legs.legs {
            let b = self.leg_body_jacobians(leg);
            let (n, l, r) = (leg.unit, leg.length, leg.upper_joint);

            // Eq (13): the leg's inertia seen at the upper joint, mapped by J_ai.
            let at_joint = b.rod.transpose() * b.rod * m.m_a
                + b.cylinder.transpose() * b.cylinder * m.m_b
                + b.swing.transpose() * b.inertia * b.swing;
            let j_a = upper_joint_jacobian(&r);
            mass_matrix += j_a.transpose() * at_joint * j_a;

            // Eq (11) with the sum over legs.
            let weight = (b.rod.transpose() * m.m_a + b.cylinder.transpose() * m.m_b) * m.gravity;
            gravity += at_upper_joint(&r, &weight);

            // Bias accelerations (the part of each body's acceleration not ∝ q̄̈):
            let v_a = velocity + omega.cross(&r);
            let bias_a = omega.cross(&omega.cross(&r)); // d/dt(ω × r) at fixed ω
            let length_rate = n.dot(&v_a);
            let n_dot = b.across * v_a / l;
            let omega_leg = b.swing * v_a;
            // n̈ = P a_a / l − 2 ṅ l̇ / l − n |ṅ|²  (from ṅ = P v_a / l).
            let bias_n = b.across * bias_a / l - n_dot * (2.0 * length_rate / l) - n * n_dot.norm_squared();
            let bias_rod = bias_a - bias_n * m.e_a;
            let bias_cylinder = bias_n * m.e_b;
            // ω̇_l = (n × a_a − 2 l̇ ω_l) / l  (ṅ × v_a = −l̇ ω_l).
            let bias_swing = (n.cross(&bias_a) - omega_leg * (2.0 * length_rate)) / l;
            let swing_torque = b.inertia * bias_swing + omega_leg.cross(&(b.inertia * omega_leg));
            let bias_force = b.rod.transpose() * bias_rod * m.m_a
                + b.cylinder.transpose() * bias_cylinder * m.m_b
                + b.swing.transpose() * swing_torque;
            velocity_product += at_upper_joint(&r, &bias_force);
        }
        DynamicsTerms { mass_matrix, velocity_product, gravity }
    }

    /// Mass matrix `M(q)` (eq 13).
    pub fn mass_matrix(&self, legs: &LegKinematics) -> Matrix6<f64> {
        self.dynamics_terms(legs, &Vector6::zeros()).mass_matrix
    }

    /// Velocity-product term `C(q, q̄̇) q̄̇` (eq 14), centrifugal, Coriolis and gyroscopic.
    pub fn velocity_product(&self, legs: &LegKinematics, twist: &Vector6<f64>) -> Vector6<f64> {
        self.dynamics_terms(legs, twist).velocity_product
    }

    /// Generalized gravity force `G(q)` (eq 11 with the sum over legs).
    pub fn gravity(&self, legs: &LegKinematics) -> Vector6<f64> {
        self.dynamics_terms(legs, &Vector6::zeros()).gravity
    }

    /// Forward dynamics `q̄̈ = M⁻¹ (J_lᵀ F_a + G − C q̄̇ + W_ext)`, with `W_ext`
    /// (force, torque about the COM) in L.
    pub fn forward_dynamics(
        &self,
        pose: &PoseState,
        twist: &Vector6<f64>,
        leg_forces: &[f64; 6],
        wrench: &Vector6<f64>,
    ) -> Result<Vector6<f64>> {
        let legs = self.leg_kinematics(pose)?;
        self.forward_dynamics_at(&legs, twist, leg_forces, wrench)
    }

    /// [`forward_dynamics`](Self::forward_dynamics) reusing an inverse kinematics.
    pub fn forward_dynamics_at(
        &self,
        legs: &LegKinematics,
        twist: &Vector6<f64>,
        leg_forces: &[f64; 6],
        wrench: &Vector6<f64>,
    ) -> Result<Vector6<f64>> {
        if !twist.iter().chain(leg_forces.iter()).chain(wrench.iter()).all(|v| v.is_finite()) {
            return Err(MechanicsError::NonFiniteInput { what: "twist, leg forces or wrench" });
        }
        let terms = self.dynamics_terms(legs, twist);
        let rhs = legs.wrench_from_leg_forces(leg_forces) + terms.gravity - terms.velocity_product + wrench;
        terms
            .mass_matrix
            .cholesky()
            .map(|cholesky| cholesky.solve(&rhs))
            .ok_or(MechanicsError::MassMatrixNotPositiveDefinite)
    }

    /// Rigid-body state derivative for an integrator: the pose rate (`ċ` and the
    /// quaternion rate `½ (0, ω) ⊗ q`, ω in L) and the twist rate `(c̈, ω̇)`.
    pub fn rigid_body_derivative(
        &self,
        pose: &PoseState,
        twist: &Vector6<f64>,
        leg_forces: &[f64; 6],
        wrench: &Vector6<f64>,
    ) -> Result<(PoseRate, Vector6<f64>)> {
        let twist_rate = self.forward_dynamics(pose, twist, leg_forces, wrench)?;
        Ok((pose.rate(twist), twist_rate))
    }

    /// Leg forces `F = J_l⁻ᵀ (−G)` that hold the platform still at `pose`.
    pub fn static_leg_forces(&self, pose: &PoseState) -> Result<[f64; 6]> {
        let legs = self.leg_kinematics(pose)?;
        legs.leg_forces_from_wrench(&-self.gravity(&legs))
    }

    /// Kinetic energy of all 13 bodies, summed body by body from their own velocities
    /// (independent of `M`, so it can check it).
    pub fn kinetic_energy(&self, pose: &PoseState, twist: &Vector6<f64>) -> Result<f64> {
        let legs = self.leg_kinematics(pose)?;
        let m = &self.mass;
        let (velocity, omega) = twist_parts(twist);
        let mut energy = 0.5 * m.m_p * velocity.norm_squared()
            + 0.5 * omega.dot(&(self.platform_inertia(&legs.rotation) * omega));
        let body_inertia = |n: &Vector3<f64>, [axial, transverse]: [f64; 2]| {
            n * n.transpose() * axial + (Matrix3::identity() - n * n.transpose()) * transverse
        };
        for leg in &legs.legs {
            let (n, l) = (leg.unit, leg.length);
            let v_a = velocity + omega.cross(&leg.upper_joint);
            let n_dot = (v_a - n * n.dot(&v_a)) / l;
            let omega_leg = n.cross(&v_a) / l;
            let v_rod = v_a - n_dot * m.e_a;
            let v_cylinder = n_dot * m.e_b;
            energy += 0.5 * m.m_a * v_rod.norm_squared()
                + 0.5 * omega_leg.dot(&(body_inertia(&n, m.i_a) * omega_leg))
                + 0.5 * m.m_b * v_cylinder.norm_squared()
                + 0.5 * omega_leg.dot(&(body_inertia(&n, m.i_b) * omega_leg));
        }
        Ok(energy)
    }

    /// Potential energy `−g · Σ m_k p_k` of all 13 bodies (zero at the origin of L).
    pub fn potential_energy(&self, pose: &PoseState) -> Result<f64> {
        let legs = self.leg_kinematics(pose)?;
        let m = &self.mass;
        let mut weighted_position = pose.position * m.m_p;
        for (leg, lower) in legs.legs.iter().zip(&self.joints.lower) {
            let rod = pose.position + leg.upper_joint - leg.unit * m.e_a;
            let cylinder = lower + leg.unit * m.e_b;
            weighted_position += rod * m.m_a + cylinder * m.m_b;
        }
        Ok(-m.gravity.dot(&weighted_position))
    }
}
