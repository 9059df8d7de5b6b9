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

use super::geometry::{check, Geometry, Joints};
use super::kinematics::{LegJacobian, LegKinematics, Legs};
#[cfg(test)]
use super::kinematics::Leg;
#[cfg(test)]
use super::pose::PoseRate;
use super::pose::PoseState;
use super::{MechanicsError, Result};
use crate::physics::params::{ParamSpec, Rule, SiUnit};
use nalgebra::{Matrix3, Matrix6, RealField, Vector3, Vector6};

/// `v` as a `T` (a constant of the generic pass).
#[inline(always)]
fn constant<T: RealField + Copy>(v: f64) -> T {
    nalgebra::convert(v)
}
#[cfg(test)]
use nalgebra::Matrix3x6;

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
    /// Number of scalar mass parameters (array elements counted one by one).
    pub const COUNT: usize = 13;

    /// Every mass parameter, one row per scalar, in the order the FMUs declare them (an
    /// array's elements `I_p[1..3]` consecutive): the one list the declarations, the
    /// validation and the FMU state's copy read. `default` is NaN here: the defaults are
    /// [`MassProperties::default`]'s (read through `get`).
    pub const TABLE: [ParamSpec<MassProperties>; Self::COUNT] = {
        use Rule::*;
        use SiUnit::*;
        [
            ParamSpec::row("m_p", "m_p", Kilogram, Positive, [1e-3, 1e6], "Platform mass with payload", |m| m.m_p, |m, v| m.m_p = v),
            ParamSpec::row("I_p[1]", "i_p", KilogramSquareMetre, Positive, [1e-6, 1e6], "Platform principal inertia about U x", |m| m.i_p[0], |m, v| m.i_p[0] = v),
            ParamSpec::row("I_p[2]", "i_p", KilogramSquareMetre, Positive, [1e-6, 1e6], "Platform principal inertia about U y", |m| m.i_p[1], |m, v| m.i_p[1] = v),
            ParamSpec::row("I_p[3]", "i_p", KilogramSquareMetre, Positive, [1e-6, 1e6], "Platform principal inertia about U z", |m| m.i_p[2], |m, v| m.i_p[2] = v),
            ParamSpec::row("m_a", "m_a", Kilogram, NonNegative, [0.0, 1e5], "Rod + piston mass", |m| m.m_a, |m, v| m.m_a = v),
            ParamSpec::row("e_a", "e_a", Metre, NonNegative, [0.0, 100.0], "Rod COM distance from the upper joint", |m| m.e_a, |m, v| m.e_a = v),
            ParamSpec::row("I_a[1]", "i_a", KilogramSquareMetre, NonNegative, [0.0, 1e5], "Rod inertia, axial", |m| m.i_a[0], |m, v| m.i_a[0] = v),
            ParamSpec::row("I_a[2]", "i_a", KilogramSquareMetre, NonNegative, [0.0, 1e5], "Rod inertia, transverse", |m| m.i_a[1], |m, v| m.i_a[1] = v),
            ParamSpec::row("m_b", "m_b", Kilogram, NonNegative, [0.0, 1e5], "Cylinder (barrel + valve) mass", |m| m.m_b, |m, v| m.m_b = v),
            ParamSpec::row("e_b", "e_b", Metre, NonNegative, [0.0, 100.0], "Cylinder COM distance from the lower joint", |m| m.e_b, |m, v| m.e_b = v),
            ParamSpec::row("I_b[1]", "i_b", KilogramSquareMetre, NonNegative, [0.0, 1e5], "Cylinder inertia, axial", |m| m.i_b[0], |m, v| m.i_b[0] = v),
            ParamSpec::row("I_b[2]", "i_b", KilogramSquareMetre, NonNegative, [0.0, 1e5], "Cylinder inertia, transverse", |m| m.i_b[1], |m, v| m.i_b[1] = v),
            // Gravity acts along −z of L; its magnitude is the parameter.
            ParamSpec::row("g", "gravity", MetrePerSecondSquared, Finite, [0.0, 100.0], "Gravitational acceleration, acting along −z of L", |m| -m.gravity.z, |m, v| m.gravity = Vector3::new(0.0, 0.0, -v)),
        ]
    };

    /// The parameters in [`Self::TABLE`]'s order.
    pub fn values(&self) -> [f64; Self::COUNT] {
        Self::TABLE.map(|spec| (spec.get)(self))
    }

    /// Inverse of [`Self::values`] (over the defaults, so every field is set).
    pub fn from_values(values: &[f64; Self::COUNT]) -> Self {
        let mut m = Self::default();
        for (spec, v) in Self::TABLE.iter().zip(values) {
            (spec.set)(&mut m, *v);
        }
        m
    }

    /// Each parameter against its rule (the platform must have mass and inertia, or `M`
    /// is singular; legs may be massless), and the gravity vector finite.
    pub fn validate(&self) -> Result<()> {
        for spec in &Self::TABLE {
            let value = (spec.get)(self);
            let reason = match spec.rule {
                Rule::Positive => "must be positive",
                Rule::NonNegative => "must be non-negative",
                Rule::Finite => "must be finite",
            };
            check(spec.symbol, value, spec.rule.violated_by(value).is_none(), reason)?;
        }
        for (name, g) in [("g[1]", self.gravity.x), ("g[2]", self.gravity.y), ("g[3]", self.gravity.z)] {
            check(name, g, true, "must be finite")?;
        }
        Ok(())
    }
}

/// `M(q)`, `C(q, q̄̇) q̄̇` and `G(q)` at one state, from one pass over the bodies.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DynamicsTerms<T: nalgebra::Scalar = f64> {
    pub mass_matrix: Matrix6<T>,
    pub velocity_product: Vector6<T>,
    pub gravity: Vector6<T>,
}

/// The platform's mechanics: joints plus mass properties.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mechanics {
    pub geometry: Geometry,
    pub joints: Joints,
    pub mass: MassProperties,
}

/// Velocity maps of one leg's bodies from the upper joint velocity `v_a` (all in L).
#[cfg(test)]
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
#[cfg(test)]
fn upper_joint_jacobian(upper_joint: &Vector3<f64>) -> Matrix3x6<f64> {
    let mut j = Matrix3x6::zeros();
    j.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&Matrix3::identity());
    j.fixed_view_mut::<3, 3>(0, 3)
        .copy_from(&(-upper_joint.cross_matrix()));
    j
}

/// Generalized force of a force `f` applied at the upper joint: `J_aiᵀ f = (f, R a_i × f)`.
#[cfg(test)]
fn at_upper_joint(upper_joint: &Vector3<f64>, force: &Vector3<f64>) -> Vector6<f64> {
    let torque = upper_joint.cross(force);
    Vector6::new(force.x, force.y, force.z, torque.x, torque.y, torque.z)
}

/// What the six legs add to the 13-body terms: `Σ a`, `Σ a r`, `Σ a |r|²`, `Σ c n nᵀ`,
/// `Σ c n mᵀ`, `Σ (a r rᵀ + c m mᵀ)`, their weights' force and moment and the velocity
/// product's force and moment.
struct LegSums<T: nalgebra::Scalar = f64> {
    sum_a: T,
    sum_a_r: Vector3<T>,
    sum_a_r2: T,
    translational: Symmetric3<T>,
    coupling: Matrix3<T>,
    rotational: Symmetric3<T>,
    weight_sum: Vector3<T>,
    weight_moment: Vector3<T>,
    bias_sum: Vector3<T>,
    bias_moment: Vector3<T>,
}

/// A symmetric 3×3 matrix by its upper triangle (`xx, xy, xz, yy, yz, zz`): sums of
/// outer products at six products each, exactly symmetric.
#[derive(Debug, Clone, Copy)]
struct Symmetric3<T = f64>([T; 6]);

impl<T: RealField + Copy> Symmetric3<T> {
    fn zeros() -> Self {
        Self([T::zero(); 6])
    }

    /// `self += u vᵀ` for `u` a multiple of `v` (so the product is symmetric).
    #[inline]
    fn add_outer(&mut self, u: &Vector3<T>, v: &Vector3<T>) {
        let e = &mut self.0;
        e[0] += u.x * v.x;
        e[1] += u.x * v.y;
        e[2] += u.x * v.z;
        e[3] += u.y * v.y;
        e[4] += u.y * v.z;
        e[5] += u.z * v.z;
    }

    #[inline]
    fn get(&self, i: usize, j: usize) -> T {
        const INDEX: [[usize; 3]; 3] = [[0, 1, 2], [1, 3, 4], [2, 4, 5]];
        self.0[INDEX[i][j]]
    }

    fn mul(&self, v: &Vector3<T>) -> Vector3<T> {
        let e = &self.0;
        Vector3::new(
            e[0] * v.x + e[1] * v.y + e[2] * v.z,
            e[1] * v.x + e[3] * v.y + e[4] * v.z,
            e[2] * v.x + e[4] * v.y + e[5] * v.z,
        )
    }
}

fn twist_parts<T: RealField + Copy>(twist: &Vector6<T>) -> (Vector3<T>, Vector3<T>) {
    (
        twist.fixed_rows::<3>(0).into(),
        twist.fixed_rows::<3>(3).into(),
    )
}

impl Mechanics {
    pub fn new(geometry: Geometry, mass: MassProperties) -> Result<Self> {
        mass.validate()?;
        Ok(Self {
            geometry,
            joints: geometry.joints()?,
            mass,
        })
    }

    /// Inverse kinematics at `pose` (see [`Joints::inverse_kinematics`]).
    pub fn leg_kinematics(&self, pose: &PoseState) -> Result<LegKinematics> {
        self.joints.inverse_kinematics(pose)
    }

    /// Platform inertia in L, `I_p = R I_p^U Rᵀ`.
    #[cfg(test)]
    fn platform_inertia(&self, rotation: &Matrix3<f64>) -> Matrix3<f64> {
        let i_p = &self.mass.i_p;
        rotation
            * Matrix3::from_diagonal(&Vector3::new(i_p[0], i_p[1], i_p[2]))
            * rotation.transpose()
    }

    #[cfg(test)]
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

    /// The platform body's own share of `M`, `C q̄̇` and `G`, which the legs' terms are
    /// added to (in the body-by-body reference).
    #[cfg(test)]
    fn platform_terms(&self, legs: &LegKinematics, omega: &Vector3<f64>) -> DynamicsTerms {
        let m = &self.mass;
        let platform_inertia = self.platform_inertia(&legs.rotation);
        let mut mass_matrix = Matrix6::zeros();
        mass_matrix
            .fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(Matrix3::identity() * m.m_p));
        mass_matrix
            .fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&platform_inertia);
        let gyroscopic = omega.cross(&(platform_inertia * omega));
        DynamicsTerms {
            mass_matrix,
            velocity_product: Vector6::new(0.0, 0.0, 0.0, gyroscopic.x, gyroscopic.y, gyroscopic.z),
            gravity: Vector6::new(m.m_p * m.gravity.x, m.m_p * m.gravity.y, m.m_p * m.gravity.z, 0.0, 0.0, 0.0),
        }
    }

    /// `M`, `C q̄̇` and `G` in one pass (what a computed-force controller needs).
    ///
    /// Per leg in closed form, with `P = I − n nᵀ` and `k = e/l`: the rod, cylinder and
    /// swing maps of `LegBodyJacobians` are all `α I + β P` or `[n]×/l`, so the leg's
    /// inertia at its upper joint is `m_a I + c P`,
    /// `c = m_a (k_a² − 2 k_a) + m_b k_b² + (I_ay + I_by)/l²` (the swing term
    /// `−[n]× I_leg [n]×/l² = (I_ay + I_by) P/l²`; the axial inertias drop out: the legs do
    /// not spin), and mapped by `J_ai = [I₃, −[R a_i]×]` it is
    /// `a J_aiᵀ J_ai − c j jᵀ`, `a = m_a + c`, `j = (n, m)`, `m = r × n`, `r = R a_i` (the
    /// leg's Jacobian row). Summed over the legs, one symmetric sum per block (so `M` is
    /// exactly symmetric):
    ///
    /// `M = [[(m_p + Σ a) I − Σ c n nᵀ, −[Σ a r]× − Σ c n mᵀ], [sym., I_p + Σ a (|r|² I − r rᵀ) − Σ c m mᵀ]]`.
    ///
    /// `C q̄̇` and `G` are the same map applied to the bodies' bias accelerations and
    /// weights. With the upper joint's velocity `v_a = ċ + ω × r` and bias acceleration
    /// `b = ω × (ω × r)`, `l̇ = n·v_a`, `|ṅ|² = (|v_a|² − l̇²)/l²` and `d = (c + m_a k_a)/l`,
    /// the rod's, cylinder's and swing's inertial forces at the joint add up to
    /// `a b − 2 l̇ d v_a + (m_a e_a |ṅ|² + 2 l̇² d − c n·b) n` (the swing's gyroscopic
    /// torque vanishes: its angular velocity is across the leg), and the weights to
    /// `(m_a + s) g − s (n·g) n`, `s = (m_b e_b − m_a e_a)/l`. Same terms as the
    /// body-by-body products (tested against them to 1e-12): 2.4 k instructions per call leg
    /// by leg (SSE2), against 4.3 k for the earlier closed form with a 6×6 outer product per
    /// leg; over lanes ([`Self::dynamics_terms_lanes`]) in the AVX2 loop about 1.2 k (force
    /// mode, which calls it at every stage, fell by 1.3 k instructions per call).
    #[inline(always)]
    pub fn dynamics_terms(&self, legs: &LegKinematics, twist: &Vector6<f64>) -> DynamicsTerms {
        let lanes = LegJacobian { lengths: legs.lengths(), jacobian: legs.jacobian };
        let upper_joint = std::array::from_fn(|k| std::array::from_fn(|i| legs.legs[i].upper_joint[k]));
        self.dynamics_terms_lanes(&legs.rotation, &lanes, &upper_joint, twist)
    }

    /// The 13-body terms from the legs' sums (both forms of the pass end here): the
    /// platform's own share (`m_p`, `I_p = R I_p^U Rᵀ`, its gyroscopic torque) added and
    /// `M` assembled in its blocks.
    #[inline(always)]
    fn with_platform<T: RealField + Copy>(&self, rotation: &Matrix3<T>, omega: &Vector3<T>, legs: LegSums<T>) -> DynamicsTerms<T> {
        let m = &self.mass;
        let k = constant::<T>;
        let LegSums { sum_a, sum_a_r, sum_a_r2, translational, coupling, rotational, weight_sum, weight_moment, bias_sum, bias_moment } = legs;
        let mut platform_inertia = Symmetric3::zeros();
        for (column, i_k) in rotation.column_iter().zip(m.i_p) {
            platform_inertia.add_outer(&(column * k(i_k)), &column.into_owned());
        }
        let gyroscopic = omega.cross(&platform_inertia.mul(&omega));

        let translational_diagonal = k(m.m_p) + sum_a;
        let cross = sum_a_r.cross_matrix();
        let mut mass_matrix = Matrix6::zeros();
        for i in 0..3 {
            for j in 0..3 {
                let identity = if i == j { T::one() } else { T::zero() };
                mass_matrix[(i, j)] = translational_diagonal * identity - translational.get(i, j);
                let upper_right = -cross[(i, j)] - coupling[(i, j)];
                mass_matrix[(i, j + 3)] = upper_right;
                mass_matrix[(j + 3, i)] = upper_right;
                mass_matrix[(i + 3, j + 3)] = platform_inertia.get(i, j) + sum_a_r2 * identity - rotational.get(i, j);
            }
        }
        let stack = |f: Vector3<T>, t: Vector3<T>| Vector6::new(f.x, f.y, f.z, t.x, t.y, t.z);
        DynamicsTerms {
            mass_matrix,
            velocity_product: stack(bias_sum, bias_moment + gyroscopic),
            gravity: stack(weight_sum + m.gravity.map(k) * k(m.m_p), weight_moment),
        }
    }

    /// [`Self::dynamics_terms`] from the inverse kinematics in lanes (one leg per lane, as
    /// [`JointLanes::leg_vectors_into`](super::JointLanes::leg_vectors_into) gives it):
    /// `R`, `l_i` and `J_l` (whose columns are `n_i` and `m_i = r_i × n_i`), and
    /// `r_i = R a_i` as `[coordinate][leg]`. The same operations in the same order as leg
    /// by leg, so the same numbers: each leg's summands over the lanes first (where they
    /// vectorize), then the sums over the legs in leg order.
    #[inline(always)]
    pub fn dynamics_terms_lanes(&self, rotation: &Matrix3<f64>, legs: &LegJacobian, upper_joint: &[[f64; 6]; 3], twist: &Vector6<f64>) -> DynamicsTerms {
        let m = &self.mass;
        let (velocity, omega) = twist_parts(twist);
        let transverse = m.i_a[1] + m.i_b[1];
        let (unbalance, rod_moment) = (m.m_b * m.e_b - m.m_a * m.e_a, m.m_a * m.e_a);
        let [nx, ny, nz, mx, my, mz] = &legs.jacobian.data.0;
        let [rx, ry, rz] = upper_joint;
        let g = m.gravity;

        // Each leg's summands, one leg per lane.
        let mut a = [0.0; 6];
        let mut a_r = [[0.0; 6]; 3];
        let mut a_r2 = [0.0; 6];
        let mut translational = [[0.0; 6]; 6]; // c n nᵀ, upper triangle
        let mut coupling = [[0.0; 6]; 9]; // c n mᵀ, row-major
        let mut rotational = [[[0.0; 6]; 6]; 2]; // a r rᵀ and c m mᵀ
        let mut weight = [[0.0; 6]; 3];
        let mut weight_moment = [[0.0; 6]; 3];
        let mut force = [[0.0; 6]; 3];
        let mut force_moment = [[0.0; 6]; 3];
        let cross = |u: [f64; 3], v: [f64; 3]| [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
        let dot = |u: [f64; 3], v: [f64; 3]| u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
        let upper = |u: [f64; 3], v: [f64; 3]| [u[0] * v[0], u[0] * v[1], u[0] * v[2], u[1] * v[1], u[1] * v[2], u[2] * v[2]];
        for i in 0..6 {
            let (n, l, r, moment) = ([nx[i], ny[i], nz[i]], legs.lengths[i], [rx[i], ry[i], rz[i]], [mx[i], my[i], mz[i]]);
            let inv_l = 1.0 / l;
            let (k_a, k_b) = (m.e_a * inv_l, m.e_b * inv_l);
            let c = m.m_a * (k_a * k_a - 2.0 * k_a) + m.m_b * k_b * k_b + transverse * inv_l * inv_l;
            a[i] = m.m_a + c;

            // Eq (13).
            let (c_n, ar) = (n.map(|v| v * c), r.map(|v| v * a[i]));
            for k in 0..3 {
                a_r[k][i] = ar[k];
                for j in 0..3 {
                    coupling[3 * k + j][i] = c_n[k] * moment[j];
                }
            }
            a_r2[i] = dot(ar, r);
            let (t, p, q) = (upper(c_n, n), upper(ar, r), upper(moment.map(|v| v * c), moment));
            for k in 0..6 {
                (translational[k][i], rotational[0][k][i], rotational[1][k][i]) = (t[k], p[k], q[k]);
            }

            // Eq (11) with the sum over legs.
            let s = unbalance * inv_l;
            let n_g = s * dot(n, [g.x, g.y, g.z]);
            let w = [g.x * (m.m_a + s) - n[0] * n_g, g.y * (m.m_a + s) - n[1] * n_g, g.z * (m.m_a + s) - n[2] * n_g];
            let w_moment = cross(r, w);

            // Eq (14): the bias accelerations (the part of each body's acceleration not ∝ q̄̈).
            let omega = [omega.x, omega.y, omega.z];
            let omega_r = cross(omega, r);
            let v_a = [velocity.x + omega_r[0], velocity.y + omega_r[1], velocity.z + omega_r[2]];
            let bias_joint = cross(omega, omega_r);
            let length_rate = dot(n, v_a);
            let n_dot_squared = (dot(v_a, v_a) - length_rate * length_rate) * inv_l * inv_l;
            let d = (c + m.m_a * k_a) * inv_l;
            let along = rod_moment * n_dot_squared + 2.0 * length_rate * length_rate * d - c * dot(n, bias_joint);
            let f: [f64; 3] = std::array::from_fn(|k| bias_joint[k] * a[i] - v_a[k] * (2.0 * length_rate * d) + n[k] * along);
            let f_moment = cross(r, f);
            for k in 0..3 {
                (weight[k][i], weight_moment[k][i], force[k][i], force_moment[k][i]) = (w[k], w_moment[k], f[k], f_moment[k]);
            }
        }

        // The sums over the legs, in leg order.
        let sum = |lanes: &[f64; 6]| lanes.iter().fold(0.0, |s, v| s + v);
        let sum3 = |lanes: &[[f64; 6]; 3]| Vector3::new(sum(&lanes[0]), sum(&lanes[1]), sum(&lanes[2]));
        let sum_a = sum(&a);
        let sum_a_r = sum3(&a_r);
        let sum_a_r2 = sum(&a_r2);
        let translational = Symmetric3(std::array::from_fn(|k| sum(&translational[k])));
        let coupling = Matrix3::from_fn(|k, j| sum(&coupling[3 * k + j]));
        // Both outer products of a leg before the next leg's.
        let rotational = Symmetric3(std::array::from_fn(|k| (0..6).fold(0.0, |s, i| s + rotational[0][k][i] + rotational[1][k][i])));
        let (weight_sum, weight_moment) = (sum3(&weight), sum3(&weight_moment));
        let (bias_sum, bias_moment) = (sum3(&force), sum3(&force_moment));

        self.with_platform(rotation, &omega, LegSums { sum_a, sum_a_r, sum_a_r2, translational, coupling, rotational, weight_sum, weight_moment, bias_sum, bias_moment })
    }

    /// [`Self::dynamics_terms`] leg by leg over [`LegKinematics`] (the form it had before
    /// the lanes): the oracle the lanes are tested against, bit for bit; through
    /// [`Self::dynamics_terms_in`], so that is the generic pass at `f64`.
    #[cfg(test)]
    fn dynamics_terms_leg_by_leg(&self, legs: &LegKinematics, twist: &Vector6<f64>) -> DynamicsTerms {
        let legs = Legs { rotation: legs.rotation, upper_joint: legs.legs.map(|l| l.upper_joint), vector: legs.legs.map(|l| l.vector), lengths: legs.lengths(), jacobian: legs.jacobian };
        self.dynamics_terms_in(&legs, twist)
    }

    /// `M`, `C q̄̇` and `G` ([`Self::dynamics_terms`]) leg by leg, for any scalar: in a
    /// dual number, their exact derivatives by forward-mode AD (the plant's directional
    /// derivatives). At `f64` the same operations in the same order as the lanes
    /// ([`Self::dynamics_terms_lanes`]), so the same numbers bit for bit (tested). `n_i`
    /// is read from `J_l`'s rows.
    pub fn dynamics_terms_in<T: RealField + Copy>(&self, legs: &Legs<T>, twist: &Vector6<T>) -> DynamicsTerms<T> {
        let m = &self.mass;
        let k = constant::<T>;
        let (velocity, omega) = twist_parts(twist);
        let gravity = m.gravity.map(k);
        let transverse = k(m.i_a[1] + m.i_b[1]);
        let (unbalance, rod_moment) = (k(m.m_b * m.e_b - m.m_a * m.e_a), k(m.m_a * m.e_a));
        let (m_a, m_b, e_a, e_b, two) = (k(m.m_a), k(m.m_b), k(m.e_a), k(m.e_b), k(2.0));

        // The sums over the legs of the blocks of M ...
        let mut sum_a = T::zero(); // Σ a
        let mut sum_a_r = Vector3::zeros(); // Σ a r
        let mut sum_a_r2 = T::zero(); // Σ a |r|²
        let mut translational = Symmetric3::zeros(); // Σ c n nᵀ
        let mut coupling = Matrix3::zeros(); // Σ c n mᵀ
        let mut rotational = Symmetric3::zeros(); // Σ (a r rᵀ + c m mᵀ)
        // ... and of the forces at the upper joints, with their moments about the COM.
        let (mut weight_sum, mut weight_moment) = (Vector3::zeros(), Vector3::zeros());
        let (mut bias_sum, mut bias_moment) = (Vector3::zeros(), Vector3::zeros());

        for i in 0..6 {
            let n: Vector3<T> = legs.jacobian.fixed_view::<1, 3>(i, 0).transpose();
            let (l, r) = (legs.lengths[i], legs.upper_joint[i]);
            let inv_l = T::one() / l;
            let (k_a, k_b) = (e_a * inv_l, e_b * inv_l);
            let c = m_a * (k_a * k_a - two * k_a) + m_b * k_b * k_b + transverse * inv_l * inv_l;
            let a = m_a + c;
            let moment = r.cross(&n);

            // Eq (13).
            let (c_n, a_r) = (n * c, r * a);
            sum_a += a;
            sum_a_r += a_r;
            sum_a_r2 += a_r.dot(&r);
            translational.add_outer(&c_n, &n);
            coupling += c_n * moment.transpose();
            rotational.add_outer(&a_r, &r);
            rotational.add_outer(&(moment * c), &moment);

            // Eq (11) with the sum over legs.
            let s = unbalance * inv_l;
            let weight = gravity * (m_a + s) - n * (s * n.dot(&gravity));
            weight_sum += weight;
            weight_moment += r.cross(&weight);

            // Eq (14): the bias accelerations (the part of each body's acceleration not ∝ q̄̈).
            let omega_r = omega.cross(&r);
            let v_a = velocity + omega_r;
            let bias_joint = omega.cross(&omega_r);
            let length_rate = n.dot(&v_a);
            let n_dot_squared = (v_a.norm_squared() - length_rate * length_rate) * inv_l * inv_l;
            let d = (c + m_a * k_a) * inv_l;
            let along = rod_moment * n_dot_squared + two * length_rate * length_rate * d - c * n.dot(&bias_joint);
            let force = bias_joint * a - v_a * (two * length_rate * d) + n * along;
            bias_sum += force;
            bias_moment += r.cross(&force);
        }

        self.with_platform(&legs.rotation, &omega, LegSums { sum_a, sum_a_r, sum_a_r2, translational, coupling, rotational, weight_sum, weight_moment, bias_sum, bias_moment })
    }

#[cfg(test)]
    /// The body-by-body products of `LegBodyJacobians`: the reference the closed form
    /// of [`Mechanics::dynamics_terms`] is tested against.
    pub(crate) fn dynamics_terms_by_body_jacobians(&self, legs: &LegKinematics, twist: &Vector6<f64>) -> DynamicsTerms {
        let m = &self.mass;
        let (velocity, omega) = twist_parts(twist);
        let DynamicsTerms { mut mass_matrix, mut velocity_product, mut gravity } = self.platform_terms(legs, &omega);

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
            let bias_n =
                b.across * bias_a / l - n_dot * (2.0 * length_rate / l) - n * n_dot.norm_squared();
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
        DynamicsTerms {
            mass_matrix,
            velocity_product,
            gravity,
        }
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
        if !twist
            .iter()
            .chain(leg_forces.iter())
            .chain(wrench.iter())
            .all(|v| v.is_finite())
        {
            return Err(MechanicsError::NonFiniteInput {
                what: "twist, leg forces or wrench",
            });
        }
        let terms = self.dynamics_terms(legs, twist);
        let rhs = legs.wrench_from_leg_forces(leg_forces) + terms.gravity - terms.velocity_product
            + wrench;
        terms
            .mass_matrix
            .cholesky()
            .map(|cholesky| cholesky.solve(&rhs))
            .ok_or(MechanicsError::MassMatrixNotPositiveDefinite)
    }

    /// Rigid-body state derivative for an integrator: the pose rate (`ċ` and the
    /// quaternion rate `½ (0, ω) ⊗ q`, ω in L) and the twist rate `(c̈, ω̇)`.
    #[cfg(test)]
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
    #[cfg(test)]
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
    #[cfg(test)]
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

#[cfg(test)]
mod tests;
