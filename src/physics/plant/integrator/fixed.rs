//! The real-time mode ([`Settings::fixed_step`]): the Rosenbrock-W method ROS34PW2 at a
//! fixed step, no error control, no rejection, so every step costs the same whatever the
//! motion: 4 right-hand sides and one linear part (below) per sub-step, the 13-body
//! terms once per macro step.
//!
//! Why it may take the whole millisecond: every mode faster than the motion is in the
//! part `J` it treats implicitly, and ROS34PW2 is L-stable and stiffly accurate, so they
//! are damped at any step instead of bounding it. Besides the adaptive method's part (the
//! chamber pressures' own slopes, `hydraulics::jacobian`), `J` here holds
//! - the oil columns: `∂ṗ/∂l̇` of each chamber (`∓A E_eff/V`) and `∂q̄̈/∂p` through
//!   `M⁻¹ J_lᵀ (A1, −A2)` (the hydraulic mode, ≈ 380 rad/s at mid-stroke, far more near a
//!   stop where a chamber's volume is small);
//! - every leg's damping, the friction's slope (`F_s/v_ε` at rest) and the cushion's,
//!   in the twist block `−M⁻¹ J_lᵀ diag(d) J_l` (the adaptive mode takes it only for
//!   legs in a stop, and resolves free reversals with short explicit steps instead);
//! - the cushion's stiffness `k_stop` through the pose: `∂q̄̈/∂pose = −M⁻¹ J_lᵀ K L`
//!   with `L = J_l T⁺` (`T` the pose rate's linear map from the twist, `T⁺` its
//!   pseudo-inverse: exact on unit quaternions), and `∂pose/∂t = T q̄̇`.
//!
//! - each spool's own linear block `∂(ẋ_v, ẍ_v)/∂(x_v, ẋ_v)`, with its limit spring
//!   (`omega_spool_stop`, 5000 rad/s at the defaults) beyond `x_v,max`: a slam throws the
//!   spool into it.
//!
//! The rigid-body motion and the valve flows' dependence on the spool stay explicit.
//! A W-method's order holds with any `J`, so what `J` leaves out (the slopes of `E_eff`,
//! of the friction's Stribeck term, of the cushion's fade-in) costs accuracy, not order.
//!
//! `I − h γ J` is solved by eliminating the pressures (diagonal) and the pose (`r_pose =
//! b_pose + h γ T r_twist`) into one 6×6 system in the twist,
//! `(I + M⁻¹ J_lᵀ diag(c) J_l) r_twist = b_twist + h γ M⁻¹ J_lᵀ w(b)`, with
//! `c_i = hγ d_i + (hγ)² (k_i + A1² E_A/V_A / (1 − hγ ∂ṗ_A/∂p_A) + A2² E_B/V_B / (1 − hγ ∂ṗ_B/∂p_B))`:
//! one LU of a 6×6 matrix per sub-step.
//!
//! What it costs in accuracy against the adaptive mode is in docs/PERFORMANCE.md
//! (test `fixed::tests::*` holds the bounds): a third-order method resolves a friction
//! reversal (≈ 0.5 ms) only roughly at 1 ms, so its error lies there.

use nalgebra::{Matrix6, Vector6};

use super::super::{leg, leg_lanes, pose_and_twist, Actuation, Flat, Inputs, MechanicsTerms, Plant, PlantError, StateDerivative, N_LEGS, POSE, TWIST};
use super::rosenbrock::{w_step, ROS34PW2};
use super::{macro_steps, normalize_quaternion, rhs, Settings, Stats, Stepper};
use crate::physics::mechanics::{LegJacobian, PoseState};

/// Default step of the real-time mode (s): two sub-steps per 1 ms communication step, 8
/// right-hand sides. At 1 ms (4) the P loop's friction reversals cost ≈ 20 µm of leg
/// length against the adaptive mode, over the 10 µm bound; at 0.5 ms ≈ 4 µm
/// (`tests::the_real_time_mode_*`).
pub const DEFAULT_FIXED_STEP: f64 = 5e-4;

/// Offsets of `p_A`, `p_B` within a leg's state (`LegState`: `x_v, ẋ_v, p_A, p_B`).
const X_V: usize = 0;
const V_V: usize = 1;
const P_A: usize = 2;
const P_B: usize = 3;

/// [`super::advance`] in the real-time mode: per macro step (≤ `settings.macro_step`) the
/// 13-body terms once (hydraulic mode, multirate), then `ceil(H / h_fixed)` equal W-steps.
#[inline(always)]
pub(super) fn advance(
    plant: &Plant,
    y: &mut Flat,
    inputs: &Inputs,
    duration: f64,
    settings: &Settings,
    h_fixed: f64,
    stepper: &mut Stepper,
) -> Result<(), PlantError> {
    let n = macro_steps(duration, settings.macro_step);
    let big_h = duration / n as f64;
    let sub = macro_steps(big_h, h_fixed);
    let h = big_h / sub as f64;
    let multirate = settings.multirate && inputs.actuation == Actuation::Hydraulic;
    for _ in 0..n {
        let terms = if multirate {
            stepper.stats.mechanics_terms += 1;
            Some(plant.mechanics_terms_reusing(y, &stepper.last)?)
        } else {
            None
        };
        let terms = terms.as_ref();
        // First same as last, as in the adaptive mode: the last stage under the new inputs.
        let reused = if stepper.last.state == *y { stepper.last.with_inputs(plant, inputs, terms) } else { None };
        let mut k1 = match reused {
            Some(k1) => k1?,
            None => rhs(plant, y, inputs, terms, &mut stepper.stats)?,
        };
        for _ in 0..sub {
            let linear = LinearPart::at(plant, y, inputs.actuation, terms, &stepper.last, h * ROS34PW2.gamma)?;
            let stats: &mut Stats = &mut stepper.stats;
            let (mut y1, _) = w_step(
                &ROS34PW2,
                y,
                &k1,
                h,
                #[inline(always)]
                |v, out| linear.times(v, out),
                #[inline(always)]
                |r| linear.solve(r),
                #[inline(always)]
                |stage, rate| {
                    stats.count_rhs(terms);
                    plant.derivative_into(stage, inputs, terms, rate)
                },
            )?;
            normalize_quaternion(&mut y1);
            stepper.stats.count_rhs(terms);
            plant.derivative_keeping(&y1, inputs, terms, &mut stepper.last)?;
            *y = y1;
            k1 = stepper.last.rate;
            stepper.stats.accepted += 1;
        }
    }
    Ok(())
}

/// The linear part `J` of one sub-step (module doc) and `I − hγ J` factored.
struct LinearPart {
    pose: PoseState,
    /// `J_l` (rows `∂l_i/∂q̄`).
    legs: Matrix6<f64>,
    /// `M⁻¹ J_lᵀ`: the twist rate per unit leg force.
    inverse_mass_legs: Matrix6<f64>,
    /// Orientation columns of `T` (the quaternion rate per unit angular velocity) and
    /// the reciprocals of their squared norms (for `T⁺`).
    rotation_columns: [[f64; 4]; 3],
    inverse_norms: [f64; 3],
    /// Per leg: cushion stiffness `k_i`, damping `d_i`.
    stiffness: [f64; N_LEGS],
    damping: [f64; N_LEGS],
    /// Per leg: `∂ṗ/∂p` of A and B, `∂ṗ_A/∂l̇ = −A1 E_A/V_A`, `∂ṗ_B/∂l̇ = A2 E_B/V_B`, and
    /// the areas through which the pressures push (zero in force mode).
    slope: [[f64; N_LEGS]; 2],
    coupling: [[f64; N_LEGS]; 2],
    areas: [f64; 2],
    /// Per leg: the spool's stiffness `ω_v² (+ ω_stop²)` and damping `2 ζ_v ω_v` (1/s², 1/s),
    /// zero in force mode.
    spool: [[f64; N_LEGS]; 2],
    /// `hγ`, `1 / (1 − hγ ∂ṗ/∂p)` of A and B.
    h_gamma: f64,
    inverse_diagonal: [[f64; N_LEGS]; 2],
    twist: nalgebra::LU<f64, nalgebra::U6, nalgebra::U6>,
}

impl LinearPart {
    /// At state `y`, with the mass matrix of `terms` (multirate), else that of the last
    /// stage if it is at `y` (force mode evaluates the 13-body terms in every stage), else
    /// its own.
    #[inline(always)]
    fn at(plant: &Plant, y: &Flat, actuation: Actuation, terms: Option<&MechanicsTerms>, last: &StateDerivative, h_gamma: f64) -> Result<Self, PlantError> {
        let (pose, twist) = pose_and_twist(y)?;
        let mut legs = LegJacobian::default();
        plant.joint_lanes.leg_jacobian_into(&pose, &mut legs)?;
        let pistons = legs.lengths.map(|l| l - plant.retracted_length);
        let rates = legs.length_rates(&twist);
        let (stiffness, cushion) = plant.leg.stop_slopes(&pistons, &rates);
        let c = &plant.leg.cylinder;
        let (damping, slope, coupling, areas) = match actuation {
            Actuation::Hydraulic => {
                let lanes = leg_lanes(y);
                let (slope_a, slope_b) = plant.leg.pressure_self_slopes(&lanes, &pistons);
                let (e_a, e_b) = plant.leg.chamber_stiffness(&lanes, &pistons);
                let coupling = [e_a.map(|e| -c.a1 * e), e_b.map(|e| c.a2 * e)];
                (plant.leg.leg_damping(&pistons, &rates), [slope_a, slope_b], coupling, [c.a1, -c.a2])
            }
            // Friction and hydraulics bypassed: the cushions alone.
            Actuation::Force => (cushion, [[0.0; N_LEGS]; 2], [[0.0; N_LEGS]; 2], [0.0; 2]),
        };
        let v = &plant.leg.valve;
        let spool = match actuation {
            Actuation::Hydraulic => [
                std::array::from_fn(|i| {
                    let x_v = y[leg(i).start + X_V];
                    v.omega * v.omega + if x_v.abs() > v.xv_max { v.omega_stop * v.omega_stop } else { 0.0 }
                }),
                [2.0 * v.zeta * v.omega; N_LEGS],
            ],
            Actuation::Force => [[0.0; N_LEGS]; 2],
        };
        let inverse_diagonal = slope.map(|s| s.map(|s| 1.0 / (1.0 - h_gamma * s)));
        let own_terms;
        let mass = match (terms, &last.terms) {
            (Some(t), _) => &t.mass_factors,
            (None, Some(t)) if last.state == *y => &t.mass_factors,
            _ => {
                own_terms = plant.mechanics_terms_at(y)?;
                &own_terms.mass_factors
            }
        };
        let jacobian = legs.jacobian;
        let mut inverse_mass_legs = Matrix6::zeros();
        for i in 0..N_LEGS {
            inverse_mass_legs.set_column(i, &mass.solve(&jacobian.row(i).transpose()));
        }
        // The effective leg stiffness of the eliminated system (module doc).
        let effective: [f64; N_LEGS] = std::array::from_fn(|i| {
            let oil = (0..2).map(|s| -areas[s] * coupling[s][i] * inverse_diagonal[s][i]).sum::<f64>();
            h_gamma * damping[i] + h_gamma * h_gamma * (stiffness[i] + oil)
        });
        let scaled = Matrix6::from_fn(|i, k| effective[i] * jacobian[(i, k)]);
        let twist_matrix = Matrix6::identity() + inverse_mass_legs * scaled;
        let mut rotation_columns = [[0.0; 4]; 3];
        let mut inverse_norms = [0.0; 3];
        for k in 0..3 {
            let mut unit = Vector6::zeros();
            unit[3 + k] = 1.0;
            let rate = pose.rate(&unit).coordinates();
            rotation_columns[k].copy_from_slice(&rate[3..7]);
            inverse_norms[k] = 1.0 / rotation_columns[k].iter().map(|t| t * t).sum::<f64>();
        }
        Ok(Self {
            pose,
            legs: jacobian,
            inverse_mass_legs,
            rotation_columns,
            inverse_norms,
            stiffness,
            damping,
            slope,
            coupling,
            areas,
            spool,
            h_gamma,
            inverse_diagonal,
            twist: twist_matrix.lu(),
        })
    }

    /// `L v_pose = J_l T⁺ v_pose`: the leg-length change a pose change makes.
    #[inline(always)]
    fn lengths_from_pose(&self, v: &Flat) -> Vector6<f64> {
        let mut generalized = Vector6::zeros();
        for k in 0..3 {
            generalized[k] = v[POSE.start + k];
            let q = &v[POSE.start + 3..POSE.end];
            generalized[3 + k] = (0..4).map(|j| self.rotation_columns[k][j] * q[j]).sum::<f64>() * self.inverse_norms[k];
        }
        self.legs * generalized
    }

    #[inline(always)]
    fn pressure(v: &Flat, side: usize, i: usize) -> f64 {
        v[leg(i).start + [P_A, P_B][side]]
    }

    /// `out = J v`.
    #[inline(always)]
    fn times(&self, v: &Flat, out: &mut Flat) {
        let twist = Vector6::from_column_slice(&v[TWIST]);
        let length_rates = self.legs * twist;
        let lengths = self.lengths_from_pose(v);
        let force: Vector6<f64> = Vector6::from_fn(|i, _| {
            let oil = (0..2).map(|s| self.areas[s] * Self::pressure(v, s, i)).sum::<f64>();
            oil - self.stiffness[i] * lengths[i] - self.damping[i] * length_rates[i]
        });
        out[POSE].copy_from_slice(&self.pose.rate(&twist).coordinates());
        out[TWIST].copy_from_slice((self.inverse_mass_legs * force).as_slice());
        for i in 0..N_LEGS {
            for s in 0..2 {
                out[leg(i).start + [P_A, P_B][s]] = self.slope[s][i] * Self::pressure(v, s, i) + self.coupling[s][i] * length_rates[i];
            }
            let (x_v, v_v) = (v[leg(i).start + X_V], v[leg(i).start + V_V]);
            out[leg(i).start + X_V] = v_v;
            out[leg(i).start + V_V] = -self.spool[0][i] * x_v - self.spool[1][i] * v_v;
        }
    }

    /// `r ← (I − hγ J)⁻¹ r` (module doc).
    #[inline(always)]
    fn solve(&self, r: &mut Flat) {
        let g = self.h_gamma;
        let lengths = self.lengths_from_pose(r);
        let force: Vector6<f64> = Vector6::from_fn(|i, _| {
            let oil = (0..2).map(|s| self.areas[s] * self.inverse_diagonal[s][i] * Self::pressure(r, s, i)).sum::<f64>();
            oil - self.stiffness[i] * lengths[i]
        });
        let mut twist = Vector6::from_column_slice(&r[TWIST]) + self.inverse_mass_legs * force * g;
        // `I + M⁻¹ J_lᵀ diag(c) J_l` is `M⁻¹ (M + J_lᵀ diag(c) J_l)`, nonsingular for c ≥ 0.
        if !self.twist.solve_mut(&mut twist) {
            return;
        }
        let length_rates = self.legs * twist;
        let pose_rate = self.pose.rate(&twist).coordinates();
        for k in 0..POSE.len() {
            r[POSE.start + k] += g * pose_rate[k];
        }
        r[TWIST].copy_from_slice(twist.as_slice());
        for i in 0..N_LEGS {
            for s in 0..2 {
                let at = leg(i).start + [P_A, P_B][s];
                r[at] = self.inverse_diagonal[s][i] * (r[at] + g * self.coupling[s][i] * length_rates[i]);
            }
            // The spool's 2×2 block `[[1, −g], [g k, 1 + g c]]`, by Cramer's rule.
            let (k, c) = (self.spool[0][i], self.spool[1][i]);
            let (b_x, b_v) = (r[leg(i).start + X_V], r[leg(i).start + V_V]);
            let det = 1.0 + g * c + g * g * k;
            r[leg(i).start + X_V] = ((1.0 + g * c) * b_x + g * b_v) / det;
            r[leg(i).start + V_V] = (b_v - g * k * b_x) / det;
        }
    }
}

#[cfg(test)]
mod tests;
