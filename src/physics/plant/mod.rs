//! The whole plant: the 13-body mechanics driven by six valve-controlled cylinders
//! (MODEL.md sections 1–3), and the integrator that advances it ([`integrator`]).
//!
//! State ([`N_STATE`] = 37 numbers, [`PlantState`]): pose `(c, q)` with a unit quaternion,
//! twist `(ċ, ω)`, and per leg a [`LegState`] `(x_v, ẋ_v, p_A, p_B)`; where each lies in
//! the flat vector: [`POSE`], [`TWIST`], [`leg`]. The piston position and velocity come
//! from the mechanics, never from separate states, so they cannot drift apart:
//! `x_i = l_i − (l0 − S/2)`, `ẋ_i = l̇_i = J_l,i q̄̇`.
//!
//! Right-hand side, [`Plant::derivative`]:
//! - hydraulic mode: each leg's [`LegModel::evaluate`] at `(x_i, ẋ_i, u_i)` gives its
//!   state rate and the actuator force `F_i = A1 p_A − A2 p_B − F_f(ẋ) + F_stop(x, ẋ)`
//!   (all six at once in lanes, [`LegModel::evaluate_six`]; `l`, `J_l` likewise,
//!   [`JointLanes`]);
//! - force mode: `F_i = force_cmd_i + F_stop(x_i, ẋ_i)` (the commanded forces act
//!   directly; hydraulics and friction are bypassed and their states held; the end-stop
//!   cushion stays, since no force command can pull a rod out of its barrel);
//! - mechanics: `M q̄̈ = J_lᵀ F + G − C q̄̇ + W_ext`, pose rate `(ċ, ½ (0, ω) ⊗ q)`.
//!
//! [`MechanicsTerms`] is the expensive part of that (M⁻¹, `G − C q̄̇`); the integrator may
//! evaluate it once per macro step and reuse it (see [`integrator`] for why that is
//! accurate here).

pub mod integrator;

use std::ops::Range;

use nalgebra::Vector6;

use super::hydraulics::{HydraulicParamError, HydraulicParams, LegLanes, LegModel, LegRateLanes, LegState};
use super::mechanics::{Geometry, JointLanes, Ldl6, LegJacobian, LegKinematics, LegVectors, MassProperties, Mechanics, MechanicsError, PoseState};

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

/// How the leg forces are produced.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Actuation {
    /// Servo valves and chambers produce the force (the default).
    Hydraulic,
    /// The commanded forces drive the mechanics directly.
    Force,
}

/// Inputs, held constant over a communication step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inputs {
    /// Valve commands (V).
    pub u: [f64; 6],
    /// Actuator forces for [`Actuation::Force`] (N).
    pub force_cmd: [f64; 6],
    /// External force and torque on the platform at its COM, in L.
    pub wrench: Vector6<f64>,
    pub actuation: Actuation,
}

impl Inputs {
    /// The actuator forces (N) from the part of them the state alone gives (hydraulic:
    /// all of it; force mode: the end-stop cushion, to which the commands add).
    #[inline(always)]
    pub fn leg_forces(&self, state_forces: [f64; 6]) -> [f64; 6] {
        match self.actuation {
            Actuation::Hydraulic => state_forces,
            Actuation::Force => std::array::from_fn(|i| self.force_cmd[i] + state_forces[i]),
        }
    }

    pub fn hydraulic(u: [f64; 6]) -> Self {
        Self { u, force_cmd: [0.0; 6], wrench: Vector6::zeros(), actuation: Actuation::Hydraulic }
    }

    pub fn force(force_cmd: [f64; 6]) -> Self {
        Self { u: [0.0; 6], force_cmd, wrench: Vector6::zeros(), actuation: Actuation::Force }
    }
}

/// Everything that can go wrong in the plant.
#[derive(Clone, Debug, PartialEq)]
pub enum PlantError {
    Mechanics(MechanicsError),
    /// A state component became NaN or infinite.
    NonFinite { quantity: String },
    /// The integrator could not meet its tolerance with the smallest allowed step.
    StepTooSmall { time: f64, step: f64, worst: String },
    /// The work budget (`Settings::max_rhs_per_ms`) ran out: `spent` right-hand sides
    /// had brought the state `reached` s into the `duration` s interval, with sub-steps
    /// down to `step` s, set by the error estimate of `limiter`.
    WorkBudget { spent: u64, reached: f64, duration: f64, step: f64, limiter: String },
}

impl std::fmt::Display for PlantError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PlantError::Mechanics(e) => write!(f, "mechanics: {e}"),
            PlantError::NonFinite { quantity } => write!(f, "{quantity} is not finite"),
            PlantError::StepTooSmall { time, step, worst } => write!(
                f,
                "integrator step fell to {step:e} s at t = {time} s without meeting the tolerance (worst component: {worst})"
            ),
            PlantError::WorkBudget { spent, reached, duration, step, limiter } => write!(
                f,
                "work budget exhausted: {spent} right-hand sides took the plant only {reached:.3e} s into the \
                 {duration:e} s step; sub-steps were down to {step:.2e} s, limited by the error of {limiter}. \
                 The plant is stiff there (a small dead volume or a fast mode against an end stop); \
                 retry with a shorter step, or raise max_rhs_per_ms"
            ),
        }
    }
}

impl std::error::Error for PlantError {}

/// Why [`Plant::new`] refused its parameters: one of them, or a combination.
#[derive(Debug, Clone, PartialEq)]
pub enum PlantParamError {
    Hydraulics(HydraulicParamError),
    Mechanics(MechanicsError),
    /// Each value valid, the combination not (a stroke that differs, parameters too
    /// stiff to integrate).
    Combination(String),
}

impl std::fmt::Display for PlantParamError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PlantParamError::Hydraulics(e) => write!(f, "{e}"),
            PlantParamError::Mechanics(e) => write!(f, "{e}"),
            PlantParamError::Combination(why) => f.write_str(why),
        }
    }
}

impl From<MechanicsError> for PlantError {
    fn from(e: MechanicsError) -> Self {
        PlantError::Mechanics(e)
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
fn checked_pose_and_twist(y: &Flat) -> Result<(PoseState, Vector6<f64>), PlantError> {
    if let Some(k) = first_non_finite(y) {
        return Err(PlantError::NonFinite { quantity: component_name(k) });
    }
    pose_and_twist(y)
}

/// The pose and twist of a flat state, its finiteness not checked (the caller does).
#[inline(always)]
fn pose_and_twist(y: &Flat) -> Result<(PoseState, Vector6<f64>), PlantError> {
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
fn check_state_and_rate(y: &Flat, dy: &Flat) -> Result<(), PlantError> {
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

/// What one right-hand side computed besides the rate, for [`StateDerivative`] to keep:
/// `J_l` and `l`, the leg forces the state alone gives ([`Inputs::leg_forces`]), `l̇`, the 13-body terms if it evaluated them. (`R` and the leg vectors
/// it writes straight into the keeper.)
struct Evaluated {
    legs: LegJacobian,
    state_forces: [f64; 6],
    length_rates: [f64; 6],
    own_terms: Option<MechanicsTerms>,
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

/// The expensive, slowly varying part of the mechanics at one state: the `L D Lᵀ`
/// factors of `M` and `G − C q̄̇` (N, N·m). (Solving with the factors costs ≈ 70
/// operations; forming `M⁻¹` explicitly cost 1.4 µs, more than the 13-body pass itself.)
#[derive(Clone, Debug, PartialEq)]
pub struct MechanicsTerms {
    pub mass_factors: Ldl6,
    pub bias: Vector6<f64>,
}

impl MechanicsTerms {
    /// `q̄̈ = M⁻¹ (generalized force + G − C q̄̇)`.
    pub fn acceleration(&self, generalized: &Vector6<f64>) -> Vector6<f64> {
        self.mass_factors.solve(&(generalized + self.bias))
    }
}

/// A right-hand side at one state with what the inputs do not change: the leg forces
/// from the state alone (hydraulic: all of it; force mode: the end-stop cushion), `J_l`,
/// and the 13-body terms if it evaluated them. The valve commands enter only the spool
/// accelerations, the forces and wrench only `J_lᵀ F + W`, so the derivative at the same
/// state under new inputs (and new frozen terms) is a few operations away, and equal to
/// a new evaluation bit for bit (the same operations on the same numbers).
#[derive(Clone, Debug)]
pub struct StateDerivative {
    /// The state it was evaluated at (NaN when nothing was: matches no state).
    pub state: Flat,
    pub rate: Flat,
    pub actuation: Actuation,
    jacobian: nalgebra::Matrix6<f64>,
    state_forces: [f64; 6],
    /// Leg lengths and their rates at [`Self::state`]: with `state_forces`, what
    /// [`Plant::observe`] would compute there ([`Plant::observe_reusing`]).
    lengths: [f64; 6],
    length_rates: [f64; 6],
    /// `R` and the leg vectors at [`Self::state`]: with `lengths` and `jacobian`, the
    /// whole inverse kinematics there, for the 13-body pass at the next macro step's
    /// start ([`Plant::mechanics_terms_reusing`]).
    rotation: nalgebra::Matrix3<f64>,
    leg_vectors: LegVectors,
    terms: Option<MechanicsTerms>,
}

impl Default for StateDerivative {
    fn default() -> Self {
        Self {
            state: [f64::NAN; N_STATE],
            rate: [0.0; N_STATE],
            actuation: Actuation::Hydraulic,
            jacobian: nalgebra::Matrix6::zeros(),
            state_forces: [0.0; 6],
            lengths: [0.0; 6],
            length_rates: [0.0; 6],
            rotation: nalgebra::Matrix3::zeros(),
            leg_vectors: LegVectors::default(),
            terms: None,
        }
    }
}

impl StateDerivative {
    /// The derivative at [`Self::state`] under `inputs` and mechanics `terms` (as
    /// [`Plant::derivative`] takes them); `None` if it cannot be had without a new
    /// evaluation (other actuation, or the 13-body terms are needed and were not kept).
    #[inline(always)]
    pub fn with_inputs(&self, plant: &Plant, inputs: &Inputs, terms: Option<&MechanicsTerms>) -> Option<Result<Flat, PlantError>> {
        if inputs.actuation != self.actuation {
            return None;
        }
        let terms = terms.or(self.terms.as_ref())?;
        let mut dy = self.rate;
        if inputs.actuation == Actuation::Hydraulic {
            // The same lanes as a new evaluation's (`LegModel::evaluate_six`).
            let s = leg_lanes(&self.state);
            let mut rates = leg_lanes(&dy);
            rates.v_v = plant.leg.spool_accelerations(&inputs.u, &s.x_v, &s.v_v);
            set_leg_lanes(&mut dy, &rates);
        }
        let generalized = self.jacobian.transpose() * Vector6::from(inputs.leg_forces(self.state_forces)) + inputs.wrench;
        dy[TWIST].copy_from_slice(terms.acceleration(&generalized).as_slice());
        Some(match first_non_finite(&dy) {
            Some(k) => Err(PlantError::NonFinite { quantity: format!("rate of {}", component_name(k)) }),
            None => Ok(dy),
        })
    }
}

/// Everything derived from one state that outputs need.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Observation {
    pub lengths: [f64; 6],
    pub length_rates: [f64; 6],
    /// Piston positions `x_i` (m, 0 = retracted end).
    pub pistons: [f64; 6],
    pub forces: [f64; 6],
}

/// The fastest local rate of a leg ([`LegModel::stiffest_mode`], 1/s) that [`Plant::new`]
/// accepts. In the pressed end stops the integrator's Rosenbrock-W step takes that mode
/// implicitly, but it gets there through explicit steps, and every macro step that probes
/// with the explicit pair again, and every contact transient, needs sub-steps within the
/// explicit stability limit (≤ 3.3/rate = 33 ns): ≥ 2·10⁵ right-hand sides per simulated
/// ms, 20× the default work budget. Such a plant could not make or hold an end-stop
/// contact, so it is refused at initialization with the reason instead of discarding its
/// first such step. (At the defaults the rate is 2.5·10⁴ 1/s; the issue-8 case,
/// V_0B = 1.6e-7 m³ with a 3.8 mm stroke, is 1.5·10⁷ 1/s: accepted, and within the
/// default budget since the W-step: ≈ 74 right-hand sides per ms, tests/work_budget.rs.)
pub const MAX_STIFFEST_RATE: f64 = 1e8;

/// Mechanics + six identical legs, built from validated parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plant {
    pub mechanics: Mechanics,
    pub leg: LegModel,
    /// `l0 − S/2`: the leg length at which the piston is at its retracted end.
    pub retracted_length: f64,
    /// The mechanics' joints laid out for the right-hand side's kinematics.
    pub joint_lanes: JointLanes,
}

/// Parameter sets of the plant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlantParams {
    pub geometry: Geometry,
    pub mass: MassProperties,
    pub hydraulics: HydraulicParams,
}

impl Default for PlantParams {
    fn default() -> Self {
        Self { geometry: Geometry::default(), mass: MassProperties::default(), hydraulics: HydraulicParams::default() }
    }
}

impl Plant {
    /// Validates the parameters (mechanics and hydraulics) and that both agree on the stroke.
    pub fn new(p: &PlantParams) -> Result<Self, PlantParamError> {
        let leg = LegModel::new(&p.hydraulics).map_err(PlantParamError::Hydraulics)?;
        let mechanics = Mechanics::new(p.geometry, p.mass).map_err(PlantParamError::Mechanics)?;
        if p.geometry.stroke != p.hydraulics.stroke {
            return Err(PlantParamError::Combination(format!(
                "stroke: the geometry's {} m and the cylinder's {} m differ",
                p.geometry.stroke, p.hydraulics.stroke
            )));
        }
        let (rate, mode) = leg.stiffest_mode();
        if rate > MAX_STIFFEST_RATE {
            let dead = leg.cylinder.v_0a.min(leg.cylinder.v_0b);
            return Err(PlantParamError::Combination(format!(
                "needlessly stiff parameters: {mode} has a rate of {rate:.2e} 1/s (at most {MAX_STIFFEST_RATE:.0e} 1/s \
                 accepted): an explicit integrator needs sub-steps of {:.1e} s wherever a valve is wide open against \
                 a blocked piston. Dead volumes of real lines are cm³ (1e-6 m³ and more; smallest dead volume here \
                 {dead:.3e} m³)",
                3.3 / rate
            )));
        }
        Ok(Self { mechanics, leg, retracted_length: mechanics.joints.min_length(), joint_lanes: mechanics.joints.lanes() })
    }

    /// `M⁻¹` and `G − C q̄̇` at this state (one 13-body pass and a Cholesky factorization).
    #[inline(always)]
    pub fn mechanics_terms(&self, legs: &LegKinematics, twist: &Vector6<f64>) -> Result<MechanicsTerms, PlantError> {
        Self::factored(self.mechanics.dynamics_terms(legs, twist))
    }

    /// [`Self::mechanics_terms`] from the inverse kinematics in lanes
    /// ([`Mechanics::dynamics_terms_lanes`]): `R`, `l`, `J_l` and the upper joints `R a_i`.
    #[inline(always)]
    fn mechanics_terms_lanes(&self, rotation: &nalgebra::Matrix3<f64>, legs: &LegJacobian, vectors: &LegVectors, twist: &Vector6<f64>) -> Result<MechanicsTerms, PlantError> {
        Self::factored(self.mechanics.dynamics_terms_lanes(rotation, legs, &vectors.upper_joint, twist))
    }

    #[inline(always)]
    fn factored(t: super::mechanics::DynamicsTerms) -> Result<MechanicsTerms, PlantError> {
        let mass_factors = Ldl6::new(&t.mass_matrix).ok_or(MechanicsError::MassMatrixNotPositiveDefinite)?;
        Ok(MechanicsTerms { mass_factors, bias: t.gravity - t.velocity_product })
    }

    /// [`Self::mechanics_terms`] from a flat state.
    pub fn mechanics_terms_at(&self, y: &Flat) -> Result<MechanicsTerms, PlantError> {
        let (pose, twist) = checked_pose_and_twist(y)?;
        let legs = self.mechanics.leg_kinematics(&pose)?;
        self.mechanics_terms(&legs, &twist)
    }

    /// [`Self::mechanics_terms_at`], with the inverse kinematics taken from `last` where
    /// it was evaluated at `y` (the integrator's last stage, at a macro step's start):
    /// the same functions computed them from the same pose, so the terms are the same
    /// bit for bit, without the checks and the kinematics again.
    #[inline(always)]
    pub fn mechanics_terms_reusing(&self, y: &Flat, last: &StateDerivative) -> Result<MechanicsTerms, PlantError> {
        if last.state != *y {
            return self.mechanics_terms_at(y);
        }
        let legs = LegJacobian { lengths: last.lengths, jacobian: last.jacobian };
        self.mechanics_terms_lanes(&last.rotation, &legs, &last.leg_vectors, &Vector6::from_column_slice(&y[TWIST]))
    }

    /// The leg forces the state alone gives (N; see [`Inputs::leg_forces`]) and the
    /// leg-state rates at one state (hydraulic or force mode): the six legs in lanes
    /// ([`LegModel::evaluate_six`]). Also the length rates (m/s).
    #[inline(always)]
    fn state_leg_forces_at(&self, y: &Flat, twist: &Vector6<f64>, legs: &LegJacobian, inputs: &Inputs, dy: &mut Flat) -> ([f64; 6], [f64; 6]) {
        let length_rates = legs.length_rates(twist);
        let pistons = legs.lengths.map(|l| l - self.retracted_length);
        let mut forces = [0.0; 6];
        match inputs.actuation {
            Actuation::Hydraulic => {
                let mut r = LegRateLanes::default();
                self.leg.evaluate_six_into(&leg_lanes(y), &inputs.u, &pistons, &length_rates, &mut r);
                forces = r.force;
                set_leg_lanes(dy, &r.rate);
            }
            Actuation::Force => {
                for i in 0..N_LEGS {
                    forces[i] = self.leg.cylinder.stop_force(pistons[i], length_rates[i]);
                }
                dy[LEGS].fill(0.0);
            }
        }
        (forces, length_rates)
    }

    /// Time derivative of the flat state. With `terms`, the mechanics' `M⁻¹` and
    /// `G − C q̄̇` are taken from there (evaluated earlier); without, they are evaluated
    /// here, exactly. Kinematics (`l`, `J_l`) and hydraulics are always exact.
    pub fn derivative(&self, y: &Flat, inputs: &Inputs, terms: Option<&MechanicsTerms>) -> Result<Flat, PlantError> {
        let mut dy = [0.0; N_STATE];
        self.evaluate(y, inputs, terms, &mut dy, None, None::<fn(Evaluated)>)?;
        Ok(dy)
    }

    /// [`Self::derivative`] into `dy` (the integrator's form: no copy of the result).
    #[inline(always)]
    pub fn derivative_into(&self, y: &Flat, inputs: &Inputs, terms: Option<&MechanicsTerms>, dy: &mut Flat) -> Result<(), PlantError> {
        self.evaluate(y, inputs, terms, dy, None, None::<fn(Evaluated)>)
    }

    /// [`Self::derivative_into`], also keeping in `keep` the parts of it that the inputs
    /// do not change, so the derivative at the same state under new inputs can be had
    /// without a new evaluation ([`StateDerivative::with_inputs`]). `keep.rate` is the
    /// derivative; on an error `keep` matches no state.
    #[inline(always)]
    pub fn derivative_keeping(&self, y: &Flat, inputs: &Inputs, terms: Option<&MechanicsTerms>, keep: &mut StateDerivative) -> Result<(), PlantError> {
        keep.state[0] = f64::NAN;
        // The rate, `R` and the leg vectors are written in place, the closure captures
        // `keep`'s other fields.
        self.evaluate(
            y,
            inputs,
            terms,
            &mut keep.rate,
            Some((&mut keep.rotation, &mut keep.leg_vectors)),
            Some(
                #[inline(always)]
                |e: Evaluated| {
                    keep.state = *y;
                    keep.actuation = inputs.actuation;
                    keep.jacobian = e.legs.jacobian;
                    keep.lengths = e.legs.lengths;
                    keep.length_rates = e.length_rates;
                    keep.state_forces = e.state_forces;
                    keep.terms = e.own_terms;
                },
            ),
        )
    }

    /// The right-hand side into `dy`; on success, `keep` is given what [`StateDerivative`]
    /// keeps of it (`J_l` and `l`, the leg forces, `l̇`, the 13-body terms if evaluated). A
    /// non-finite state is reported as such (its first non-finite entry), whatever else
    /// its evaluation ran into; then a non-finite rate. Both are checked in one pass
    /// after the evaluation (nothing in it branches on a state value in a way that could
    /// loop or panic on a NaN), instead of one before and one after.
    #[inline(always)]
    fn evaluate(
        &self,
        y: &Flat,
        inputs: &Inputs,
        terms: Option<&MechanicsTerms>,
        dy: &mut Flat,
        kept: Option<(&mut nalgebra::Matrix3<f64>, &mut LegVectors)>,
        keep: Option<impl FnOnce(Evaluated)>,
    ) -> Result<(), PlantError> {
        match self.evaluate_unchecked(y, inputs, terms, kept, dy) {
            Ok(evaluated) => {
                check_state_and_rate(y, dy)?;
                if let Some(keep) = keep {
                    keep(evaluated);
                }
                Ok(())
            }
            Err(e) => Err(match first_non_finite(y) {
                Some(k) => PlantError::NonFinite { quantity: component_name(k) },
                None => e,
            }),
        }
    }

    /// [`Self::evaluate`] without the finiteness checks: the right-hand side into `dy`,
    /// and what else it computed ([`Evaluated`]; into `kept`, if given, `R` and the leg
    /// vectors).
    #[inline(always)]
    fn evaluate_unchecked(
        &self,
        y: &Flat,
        inputs: &Inputs,
        terms: Option<&MechanicsTerms>,
        kept: Option<(&mut nalgebra::Matrix3<f64>, &mut LegVectors)>,
        dy: &mut Flat,
    ) -> Result<Evaluated, PlantError> {
        let (pose, twist) = pose_and_twist(y)?;
        // With the 13-body terms frozen only `l` and `J_l` are needed; without, the
        // whole inverse kinematics (the same numbers) for the 13-body pass. Where the
        // caller keeps, `R` and the leg vectors go straight into its `kept`.
        let mut legs = LegJacobian::default();
        let mut own_terms = None;
        match (terms, kept) {
            (Some(_), None) => self.joint_lanes.leg_jacobian_into(&pose, &mut legs)?,
            (Some(_), Some((rotation, vectors))) => *rotation = self.joint_lanes.leg_vectors_into(&pose, &mut legs, vectors)?,
            (None, kept) => {
                let (mut own_rotation, mut own_vectors) = (nalgebra::Matrix3::zeros(), LegVectors::default());
                let (rotation, vectors) = kept.unwrap_or((&mut own_rotation, &mut own_vectors));
                *rotation = self.joint_lanes.leg_vectors_into(&pose, &mut legs, vectors)?;
                own_terms = Some(self.mechanics_terms_lanes(rotation, &legs, vectors, &twist)?);
            }
        }
        let (state_forces, length_rates) = self.state_leg_forces_at(y, &twist, &legs, inputs, dy);
        let generalized = legs.wrench_from_leg_forces(&inputs.leg_forces(state_forces)) + inputs.wrench;
        let twist_rate = terms.or(own_terms.as_ref()).expect("one of the two is set").acceleration(&generalized);
        dy[POSE].copy_from_slice(&pose.rate(&twist).coordinates());
        dy[TWIST].copy_from_slice(twist_rate.as_slice());
        Ok(Evaluated { legs, state_forces, length_rates, own_terms })
    }

    /// Lengths, rates, piston positions and actuator forces at a state: the same
    /// kinematics and forces as a right-hand side's ([`LegModel::actuator_forces_six`]).
    pub fn observe(&self, y: &Flat, inputs: &Inputs) -> Result<Observation, PlantError> {
        let (pose, twist) = checked_pose_and_twist(y)?;
        let mut legs = LegJacobian::default();
        self.joint_lanes.leg_jacobian_into(&pose, &mut legs)?;
        let length_rates = legs.length_rates(&twist);
        let pistons = legs.lengths.map(|l| l - self.retracted_length);
        let state_forces = match inputs.actuation {
            Actuation::Hydraulic => self.leg.actuator_forces_six(&leg_lanes(y), &pistons, &length_rates),
            Actuation::Force => std::array::from_fn(|i| self.leg.cylinder.stop_force(pistons[i], length_rates[i])),
        };
        let forces = inputs.leg_forces(state_forces);
        Ok(Observation { lengths: legs.lengths, length_rates, pistons, forces })
    }

    /// [`Self::observe`], taken from `last` where it was evaluated at `y` under the same
    /// actuation (the integrator's last stage, after a step): the same numbers from the
    /// same operations, without evaluating the kinematics and forces again.
    pub fn observe_reusing(&self, y: &Flat, inputs: &Inputs, last: &StateDerivative) -> Result<Observation, PlantError> {
        if last.state != *y || last.actuation != inputs.actuation {
            return self.observe(y, inputs);
        }
        let pistons = last.lengths.map(|l| l - self.retracted_length);
        Ok(Observation { lengths: last.lengths, length_rates: last.length_rates, pistons, forces: inputs.leg_forces(last.state_forces) })
    }

    /// At rest at `pose`, valves centred, chamber pressures that statically hold the
    /// platform there (`static_leg_forces`, external wrench included): the leak-free
    /// equilibrium `p_A = p_B` where it exists, else the pressures nearest mid-supply.
    /// Fails, naming the leg, if a leg is outside its stroke or cannot hold its load
    /// within `[p_t, p_s]`.
    pub fn holding_state(&self, pose: &PoseState, wrench: &Vector6<f64>) -> Result<PlantState, String> {
        let legs = self.mechanics.leg_kinematics(pose).map_err(|e| e.to_string())?;
        let (lo, hi) = (self.mechanics.joints.min_length(), self.mechanics.joints.max_length());
        for (i, leg) in legs.legs.iter().enumerate() {
            if !(lo..=hi).contains(&leg.length) {
                return Err(format!(
                    "leg {} would be {:.4} m long at this pose, outside its stroke [{lo:.4}, {hi:.4}] m",
                    i + 1,
                    leg.length
                ));
            }
        }
        let g = self.mechanics.gravity(&legs);
        let forces = legs.leg_forces_from_wrench(&-(g + wrench)).map_err(|e| e.to_string())?;
        let mut states = [LegState::default(); N_LEGS];
        for i in 0..N_LEGS {
            states[i] = self.leg.equilibrium_holding_state(forces[i]).unwrap_or_else(|| self.leg.holding_state(forces[i]));
            let held = self.leg.cylinder.pressure_force(states[i].p_a, states[i].p_b);
            if (held - forces[i]).abs() > 1e-6 * forces[i].abs().max(1.0) {
                return Err(format!(
                    "leg {} must carry {:.1} N at this pose, beyond what pressures in [p_t, p_s] can hold",
                    i + 1,
                    forces[i]
                ));
            }
        }
        Ok(PlantState { pose: *pose, twist: Vector6::zeros(), legs: states })
    }
}

#[cfg(test)]
mod tests;
