//! The stiff method of hydraulic mode: the Rosenbrock-W method ROS34PW2 (Rang &
//! Angermann 2005; Hairer–Wanner II, section IV.7 for the form and the W-conditions)
//! with only the chamber pressures treated implicitly, through their analytic diagonal
//! Jacobian ([`LegModel::pressure_self_slopes`](crate::physics::hydraulics::LegModel::pressure_self_slopes)).
//!
//! Why a W-method: a Rosenbrock method's order conditions assume the exact Jacobian; a
//! W-method's hold for any matrix in its place. ROS34PW2 is order 3 (embedded 2) as a
//! W-method, L-stable and stiffly accurate, in 4 stages. So the approximation here, zero
//! everywhere but the twelve `∂ṗ/∂p` on the diagonal, costs no accuracy, only stability
//! for what it leaves out (rigid body, spool, end-stop cushion: explicit, treated as by the
//! underlying 4-stage 3rd-order explicit method); and `W = I − h γ J` is diagonal, so
//! "solving" is one division per component per step and a multiplication per stage.
//!
//! In the form used (autonomous: the inputs are constant over a step)
//!
//! `W k_i = h f(y + Σ_{j<i} α_ij k_j) + h J Σ_{j<i} γ_ij k_j`,  `y₁ = y + Σ b_j k_j`,
//! error estimate `Σ (b_j − b̂_j) k_j`.
//!
//! Each step evaluates stages 2–4 and, as the explicit pairs do, the derivative at the
//! accepted solution (first same as last: the next step's first stage); 4 new
//! evaluations per step, against Dormand–Prince's 6, and the steps are set by accuracy
//! where an explicit pair's are set by the pressures' stability (`h ≤ 3.3 / 2.5e4 s`).

use nalgebra::{Matrix6, Vector6};

use super::super::{leg_lanes, set_leg_state, Flat, Inputs, MechanicsTerms, Plant, PlantError, StateDerivative, LEGS, N_LEGS, N_STATE, TWIST};
use super::{normalize_quaternion, weighted_sum, Stats};
use crate::physics::hydraulics::LegState;
use crate::physics::mechanics::LegJacobian;

/// A Rosenbrock-W method of four stages, in the (α, γ) form above.
pub(super) struct WTableau {
    /// The diagonal `γ_ii` (all equal).
    pub(super) gamma: f64,
    /// `α_ij`, `j < i` (row 0 empty).
    alpha: [[f64; 3]; 4],
    /// `γ_ij`, `j < i`.
    coupling: [[f64; 3]; 4],
    b: [f64; 4],
    /// `b − b̂` (the embedded solution's weights `b̂`).
    e: [f64; 4],
    /// Step-size exponent, `1 / (embedded order + 1)`.
    pub(super) exponent: f64,
}

/// ROS34PW2, Rang & Angermann, BIT 45 (2005) 761–787: 4 stages, W-order 3(2),
/// L-stable, stiffly accurate (`b_j = α_4j + γ_4j`, `b_4 = γ`).
#[allow(clippy::excessive_precision)] // the digits as published
pub(super) const ROS34PW2: WTableau = {
    const GAMMA: f64 = 4.3586652150845900e-1;
    const B: [f64; 4] = [2.4212380706095346e-1, -1.2232505839045147, 1.5452602553351020, GAMMA];
    const B_HAT: [f64; 4] = [3.7810903145819369e-1, -9.6042292212423178e-2, 0.5, 2.1793326075422950e-1];
    WTableau {
        gamma: GAMMA,
        alpha: [
            [0.0; 3],
            [8.7173304301691801e-1, 0.0, 0.0],
            [8.4457060015369423e-1, -1.1299064236484185e-1, 0.0],
            [0.0, 0.0, 1.0],
        ],
        coupling: [
            [0.0; 3],
            [-8.7173304301691801e-1, 0.0, 0.0],
            [-9.0338057013044082e-1, 5.4180672388095326e-2, 0.0],
            [2.4212380706095346e-1, -1.2232505839045147, 5.4526025533510214e-1],
        ],
        b: B,
        e: [B[0] - B_HAT[0], B[1] - B_HAT[1], B[2] - B_HAT[2], B[3] - B_HAT[3]],
        exponent: 1.0 / 3.0,
    }
};

/// One step of `tab` of size `h` from `y` with `fy = f(y)`. `jacobian(v, out)` writes
/// `J v` for the matrix `J` that stands for `∂f/∂y` (it may leave the components where
/// `J` has zero rows alone: `out` is zero there), `solve(r)` overwrites `r` with
/// `(I − h γ J)⁻¹ r`, and `f(stage, rate)` evaluates the other stages. Returns the
/// solution and the error estimate vector. The sums are [`weighted_sum`]'s: in stage
/// order per component, unrolled over the stages.
#[inline(always)]
pub(super) fn w_step<E>(
    tab: &WTableau,
    y: &Flat,
    fy: &Flat,
    h: f64,
    jacobian: impl Fn(&Flat, &mut Flat),
    solve: impl Fn(&mut Flat),
    mut f: impl FnMut(&Flat, &mut Flat) -> Result<(), E>,
) -> Result<(Flat, Flat), E> {
    let mut k = [[0.0; N_STATE]; 4];
    let mut stage = [0.0; N_STATE];
    let mut rate = [0.0; N_STATE];
    let mut coupled = [0.0; N_STATE];
    let mut j_coupled = [0.0; N_STATE];
    // k_1 = W⁻¹ h f(y).
    for i in 0..N_STATE {
        k[0][i] = h * fy[i];
    }
    solve(&mut k[0]);
    macro_rules! stage {
        ($s:literal) => {{
            let alpha: [f64; $s] = std::array::from_fn(|j| tab.alpha[$s][j]);
            let coupling: [f64; $s] = std::array::from_fn(|j| tab.coupling[$s][j]);
            let (done, rest) = k.split_at_mut($s);
            let rows: [&Flat; $s] = std::array::from_fn(|j| &done[j]);
            weighted_sum::<$s>(Some(y), &alpha, rows, &mut stage);
            weighted_sum::<$s>(None, &coupling, rows, &mut coupled);
            f(&stage, &mut rate)?;
            jacobian(&coupled, &mut j_coupled);
            let k_s = &mut rest[0];
            for i in 0..N_STATE {
                k_s[i] = h * (rate[i] + j_coupled[i]);
            }
            solve(k_s);
        }};
    }
    stage!(1);
    stage!(2);
    stage!(3);
    let rows: [&Flat; 4] = std::array::from_fn(|j| &k[j]);
    let (mut y1, mut err) = ([0.0; N_STATE], [0.0; N_STATE]);
    weighted_sum::<4>(Some(y), &tab.b, rows, &mut y1);
    weighted_sum::<4>(None, &tab.e, rows, &mut err);
    Ok((y1, err))
}

/// The part of the plant's Jacobian the W-steps use: the chamber pressures' own slopes
/// (diagonal) and the twist block `∂q̄̈/∂q̄̇ = −M⁻¹ J_lᵀ diag(d) J_l` of the damping of
/// the legs in an end stop (cushion and friction); zero elsewhere.
pub(super) struct StiffPart {
    /// `∂ṗ/∂p` at the pressures' places in the flat state, 0 elsewhere.
    pressure: Flat,
    twist: Matrix6<f64>,
}

impl StiffPart {
    #[inline(always)]
    fn at(plant: &Plant, y: &Flat, terms: Option<&MechanicsTerms>) -> Result<Self, PlantError> {
        let (pose, twist) = super::super::pose_and_twist(y)?;
        let mut legs = LegJacobian::default();
        plant.joint_lanes.leg_jacobian_into(&pose, &mut legs)?;
        let pistons = legs.lengths.map(|l| l - plant.retracted_length);
        let (slope_a, slope_b) = plant.leg.pressure_self_slopes(&leg_lanes(y), &pistons);
        let mut pressure = [0.0; N_STATE];
        for i in 0..N_LEGS {
            set_leg_state(&mut pressure, i, &LegState { x_v: 0.0, v_v: 0.0, p_a: slope_a[i], p_b: slope_b[i] });
        }
        // Only the legs in an end stop: there the piston is held at rest, the damping
        // (friction at rest + cushion) is stiff for as long as it stays pressed, and
        // explicit steps are set by its stability. A friction reversal in free motion
        // is a transient that the steps must resolve anyway (module doc of the
        // integrator), and a W-method's error estimate is poor where `h J` is large but
        // `J` off the true slope, as it is across a reversal's narrow `tanh`.
        let stroke = plant.leg.cylinder.stroke;
        let all = plant.leg.leg_damping(&pistons, &legs.length_rates(&twist));
        let damping: [f64; N_LEGS] = std::array::from_fn(|i| if pistons[i] < 0.0 || pistons[i] > stroke { all[i] } else { 0.0 });
        let own_terms = match terms {
            Some(_) => None,
            None => Some(plant.mechanics_terms_at(y)?),
        };
        let mass = &terms.or(own_terms.as_ref()).expect("one of the two is set").mass_factors;
        let damped = Matrix6::from_fn(|i, k| damping[i] * legs.jacobian[(i, k)]);
        let generalized = legs.jacobian.tr_mul(&damped);
        let mut block = Matrix6::zeros();
        for k in 0..6 {
            block.set_column(k, &-mass.solve(&generalized.column(k).into_owned()));
        }
        Ok(Self { pressure, twist: block })
    }

    /// `out = J v` on the rows where `J` is not zero (the others are left alone).
    #[inline(always)]
    fn times(&self, v: &Flat, out: &mut Flat) {
        for i in LEGS {
            out[i] = self.pressure[i] * v[i];
        }
        let t = self.twist * Vector6::from_column_slice(&v[TWIST]);
        out[TWIST].copy_from_slice(t.as_slice());
    }

    /// An upper bound of `J`'s spectral radius (1/s): the stiffest pressure slope, or
    /// the twist block's largest absolute row sum.
    pub(super) fn stiffest_rate(&self) -> f64 {
        let pressure = self.pressure.iter().fold(0.0f64, |m, j| m.max(-j));
        let twist = self.twist.row_iter().map(|r| r.abs().sum()).fold(0.0f64, f64::max);
        pressure.max(twist)
    }
}

/// `I − h γ J` of a [`StiffPart`], factored: reciprocals of the diagonal, the twist
/// block's LU factors.
struct Factored {
    inverse_diagonal: Flat,
    twist: nalgebra::LU<f64, nalgebra::U6, nalgebra::U6>,
}

impl Factored {
    #[inline(always)]
    fn new(part: &StiffPart, h_gamma: f64) -> Self {
        let inverse_diagonal = std::array::from_fn(|i| 1.0 / (1.0 - h_gamma * part.pressure[i]));
        Self { inverse_diagonal, twist: (Matrix6::identity() - part.twist * h_gamma).lu() }
    }

    #[inline(always)]
    fn solve(&self, r: &mut Flat) {
        for i in LEGS {
            r[i] *= self.inverse_diagonal[i];
        }
        let mut t = Vector6::from_column_slice(&r[TWIST]);
        // `I − h γ J_twist` is `M⁻¹ (M + h γ Jᵀ D J)`, nonsingular for D ≥ 0.
        if self.twist.solve_mut(&mut t) {
            r[TWIST].copy_from_slice(t.as_slice());
        }
    }
}

/// The [`StiffPart`] at the last state it was asked for.
#[derive(Default)]
pub(super) struct StiffPartCache(Option<(Flat, StiffPart)>);

impl StiffPartCache {
    /// The stiff part at `y` (with the mass matrix of `terms`, or `y`'s own), computed
    /// unless it was at this very state.
    #[inline(always)]
    pub(super) fn at(&mut self, plant: &Plant, y: &Flat, terms: Option<&MechanicsTerms>) -> Result<&StiffPart, PlantError> {
        if !matches!(&self.0, Some((state, _)) if state == y) {
            self.0 = Some((*y, StiffPart::at(plant, y, terms)?));
        }
        Ok(&self.0.as_ref().expect("just set").1)
    }
}

/// [`w_step`] on the plant, in the form of the explicit pairs' step: into `err` the error
/// estimate (only on success) and into `last` the solution (its quaternion renormalized) and the derivative there.
/// Also `h` times [`StiffPart::stiffest_rate`], the `h |λ|` an explicit pair would face.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(super) fn plant_step(
    tab: &WTableau,
    plant: &Plant,
    y: &Flat,
    k1: &Flat,
    h: f64,
    inputs: &Inputs,
    terms: Option<&MechanicsTerms>,
    stiff_part: &mut StiffPartCache,
    stats: &mut Stats,
    last: &mut StateDerivative,
    err: &mut Flat,
) -> Result<Option<f64>, PlantError> {
    let part = stiff_part.at(plant, y, terms)?;
    let factored = Factored::new(part, h * tab.gamma);
    // The closures `#[inline(always)]` like everything else the sub-step loop calls, so
    // that they are compiled into each vector unit's copy of it (else the right-hand side
    // here ran as a baseline function, called three times per W-step).
    let (mut y1, estimate) = w_step(
        tab,
        y,
        k1,
        h,
        #[inline(always)]
        |v, out| part.times(v, out),
        #[inline(always)]
        |r| factored.solve(r),
        #[inline(always)]
        |stage, rate| {
            stats.count_rhs(terms);
            plant.derivative_into(stage, inputs, terms, rate)
        },
    )?;
    normalize_quaternion(&mut y1);
    stats.count_rhs(terms);
    plant.derivative_keeping(&y1, inputs, terms, last)?;
    *err = estimate;
    Ok(Some(h * part.stiffest_rate()))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A nonlinear, mildly stiff two-component test problem (a stiff decay towards a
    /// moving slow manifold) with its exact solution unknown: errors against a fine run.
    /// In the first two components of a flat state, the rest at rest.
    fn f(y: &Flat, dy: &mut Flat) -> Result<(), ()> {
        *dy = [0.0; N_STATE];
        dy[0] = y[1];
        dy[1] = -50.0 * (y[1] - y[0].cos()) - 0.3 * y[0] * y[1] * y[1];
        Ok(())
    }

    fn flat(head: &[f64]) -> Flat {
        let mut y = [0.0; N_STATE];
        y[..head.len()].copy_from_slice(head);
        y
    }

    /// A W-step with a diagonal `J`.
    fn diagonal_step(y: &Flat, h: f64, jacobian: &Flat, mut f: impl FnMut(&Flat, &mut Flat) -> Result<(), ()>) -> (Flat, Flat) {
        let mut fy = [0.0; N_STATE];
        f(y, &mut fy).unwrap();
        let times = |v: &Flat, out: &mut Flat| (0..N_STATE).for_each(|i| out[i] = jacobian[i] * v[i]);
        let solve = |r: &mut Flat| (0..N_STATE).for_each(|i| r[i] /= 1.0 - h * ROS34PW2.gamma * jacobian[i]);
        w_step(&ROS34PW2, y, &fy, h, times, solve, f).unwrap()
    }

    fn run(n: usize, jacobian: &[f64; 2]) -> [f64; 2] {
        let (mut y, h) = (flat(&[0.5, 0.2]), 1.0 / n as f64);
        for _ in 0..n {
            y = diagonal_step(&y, h, &flat(jacobian), f).0;
        }
        [y[0], y[1]]
    }

    #[test]
    fn ros34pw2_is_third_order_with_any_jacobian() {
        // The exact diagonal, a wrong one and none (the explicit method underneath):
        // the observed order stays 3, which is what makes it a W-method.
        for jacobian in [[0.0, -50.0], [-7.0, -200.0], [0.0, 0.0]] {
            let reference = run(65536, &jacobian);
            let errors: Vec<f64> = [1024, 2048, 4096].iter().map(|&n| {
                let y = run(n, &jacobian);
                (y[0] - reference[0]).abs().max((y[1] - reference[1]).abs())
            }).collect();
            let orders: Vec<f64> = errors.windows(2).map(|e| (e[0] / e[1]).log2()).collect();
            println!("J = {jacobian:?}: errors {errors:?}, orders {orders:.2?}");
            for p in orders {
                assert!((2.7..3.4).contains(&p), "J = {jacobian:?}: observed order {p}");
            }
        }
    }

    #[test]
    fn ros34pw2_damps_a_stiff_decay_in_one_long_step_and_estimates_its_error() {
        // y' = λ y, h λ = −10⁶: L-stable and stiffly accurate, so the step lands at ≈ 0
        // (an explicit method would blow up by ≈ 10²⁴). The embedded solution is only
        // A-stable (R̂(∞) ≈ −0.48), so the estimate is about half the distance still to
        // go: it asks for short steps only while a stiff component is far from its
        // quasi-steady value.
        let g = |y: &Flat, dy: &mut Flat| -> Result<(), ()> {
            *dy = [0.0; N_STATE];
            dy[0] = -1e6 * y[0];
            Ok(())
        };
        let (y1, err) = diagonal_step(&flat(&[1.0]), 1.0, &flat(&[-1e6]), g);
        assert!(y1[0].abs() < 1e-5, "{}", y1[0]);
        assert!((0.4..0.55).contains(&err[0].abs()), "{}", err[0]);
        // The error weights are b − b̂ of two consistent methods: they sum to zero.
        assert!(ROS34PW2.e.iter().sum::<f64>().abs() < 1e-15);
    }
}
