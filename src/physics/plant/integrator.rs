//! The integrator inside `fmi2DoStep`: multirate, error-controlled Dormand–Prince 5(4)
//! (hydraulic mode) and Bogacki–Shampine 3(2) (force mode), and, where the pistons are
//! pressed into their end stops, the Rosenbrock-W method ROS34PW2 linearly implicit in
//! the part that is stiff there (submodule `rosenbrock`).
//!
//! # What is stiff, and what limits the step
//!
//! At the defaults the plant's modes are: rigid-body motion (the drive, ≤ a few Hz),
//! the hydraulic mode (platform mass on the oil columns, ≈ 380 rad/s), the spool
//! (500 rad/s, ζ = 0.7), and three stiff but *local* effects: the friction `tanh` near
//! zero piston speed (slope `F_s/v_ε` = 2.5e5 N·s/m on a leg's share of the mass, a real
//! eigenvalue of a few 10³ 1/s, active only while |ẋ| ≲ v_ε), the orifice near zero land
//! drop (≤ 2.5e4 1/s, only with a wide-open valve and a nearly blocked piston, e.g.
//! against an end stop) and the end-stop cushion (≈ 1.4e3 rad/s, only in contact).
//!
//! None of them is stiff in the sense that matters, *accuracy-limited vs
//! stability-limited*: a friction reversal swings the force by ≈ 2 F_s = 500 N within
//! ≈ 0.5 ms, which through the hydraulic compliance (7.8e6 N/m) moves the leg by
//! tens of µm. Meeting 1 µm requires resolving that transient in time, which needs steps
//! of ~0.1 ms there whatever the method, implicit or not; an implicit method's large
//! step would be stable but would smear the reversal by more than the accuracy bound.
//! Away from reversals the fastest modes have `|λ| h ≈ 0.5` at h = 1 ms, where an
//! explicit 5th-order method is both stable and accurate. So the right tool is an
//! explicit embedded pair with step-size control, which takes ≈ 1 ms steps in smooth
//! motion, shrinks automatically at each reversal, end-stop contact or valve slam, and
//! never needs a Jacobian. Dormand–Prince 5(4) (FSAL, 6 evaluations per step) is used.
//!
//! The exception is a leg held in its end stop with its valve wide open (the slam): then
//! the orifice near zero land drop (≈ 2.5e4 1/s on the chamber) and the cushion's damping
//! with the friction's slope at rest (≈ 1e4 1/s on the platform's inertia) stay stiff for
//! as long as the leg stays pressed, while nothing moves: the explicit steps are set by
//! stability, ≈ 0.1 ms, where accuracy would allow the whole 1 ms. There (see
//! [`STIFF_MACRO_STEPS`]) the integrator switches to ROS34PW2, a W-method (its order holds
//! with any Jacobian) with just that part of the Jacobian: the chamber pressures' own
//! slopes and the pressed legs' damping in the twist block (analytic,
//! `hydraulics::jacobian`), so `I − h γ J` is twelve divisions and one 6×6 LU per step.
//! Friction reversals in free motion stay explicit: a transient the steps must resolve
//! anyway, and where a W-method with a lagging `J` would estimate its error poorly.
//!
//! # Multirate: the mechanics' expensive terms once per macro step
//!
//! One 13-body pass (`M`, `C q̄̇`, `G`) plus its L D Lᵀ factorization costs most of what
//! a cheap right-hand side does (inverse kinematics, six legs, two 6×6 products): ≈ 1.5 k
//! against ≈ 2 k instructions on the AVX2 path (2.8 k against 4.4 k when multirate was
//! introduced). Those terms vary on the time scale of the motion, not of the hydraulics:
//! `M(q)` changes by ≈ |q̄̇|·H/(1 m) ≈ 4e-4 relative over a 1 ms macro step. So per macro
//! step H (≤ `macro_step`, 1 ms by default, aligned with the communication step) the
//! integrator evaluates `M⁻¹` and `G − C q̄̇` once, at the macro step's start, and the
//! sub-steps use them frozen, while the kinematics (`l`, `J_l`, hence `x`, `ẋ` and
//! `J_lᵀ F`) and the hydraulics are exact at every stage. Freezing is an O(H) error in
//! the acceleration, but it acts like a small force error against the stiff oil columns:
//! δF ≈ δM·q̈ ≈ 0.2 N gives a deflection δF/K_h ≈ 3e-8 µm, far below the bound. The
//! force mode has no oil column to absorb it and is pure mechanics, so it evaluates the
//! full dynamics at every stage (energy conservation needs that), with the cheaper
//! Bogacki–Shampine 3(2) pair (3 evaluations per step; see [`Settings::force_method`]).
//!
//! # Convergence study (tests `plant::tests::convergence_*`, `roll_test_*`; defaults)
//!
//! Observed order, fixed steps, frictionless valve-step transient over 20 ms, against
//! h = 6.25 µs: DP5 at h = 0.2 / 0.1 / 0.05 ms gives |Δl| = 1.8e-12 / 5.7e-14 / 1.8e-15 m,
//! observed order 4.97 and 5.01 (theory 5). Freezing the 13-body terms over a macro step
//! H = 4 / 2 / 1 ms (25 µs sub-steps) gives |Δl| = 8.5e-8 / 4.4e-8 / 2.2e-8 m, observed
//! order 0.95 and 1.00 (theory 1: a zero-order hold of `M`, `G − C q̄̇`), i.e. 22 nm at
//! the default 1 ms, 45× below the bound.
//!
//! Error vs tolerance and cost, roll test (5°, 1.5 Hz, P loop u = 100 V/m·(l_d − l)
//! sampled at 1 ms), 1 s, against full-rate DP5 at tolerance 1e-10:
//!
//! | tolerance | multirate | max abs(Δl) | max abs(Δp)/p | RHS / ms | 13-body terms / ms |
//! |---|---|---|---|---|---|
//! | 1e-5 | yes | 1.6e-6 m | 1.7e-3 | 7.8 | 1 |
//! | **1e-6** (default) | yes | **5.7e-8 m** | **6.2e-5** | 9.0 | 1 |
//! | 1e-6 | no | 6.8e-8 m | 2.3e-4 | 9.0 | 9.0 |
//! | 1e-7 | yes | 4.6e-9 m | 1.3e-5 | 14.6 | 1 |
//! | 1e-8 | yes | 4.1e-9 m | 4.4e-6 | 19.4 | 1 |
//!
//! The default meets 1 µm / 0.1 % with margins 17× / 16× over 1 s, and over the 2 s of
//! `roll_test_*` (three full periods): abs(Δl) = 5.7e-8 m, abs(Δp)/p = 6.2e-5 (17× / 16×;
//! `every_cost_scenario_*` holds the other scenarios of the cost table below to the same
//! bounds).
//! The multirate error floor (≈ 4 nm) only shows below tolerance 1e-7. The floor is one
//! DP5 step per 1 ms communication step, 6 new evaluations: the first stage is kept from
//! the last one (first same as last) across macro steps and calls, see below; the rest
//! are the friction reversals (18 per second in this test) and rejected steps.
//!
//! # First same as last across steps
//!
//! A new communication step brings new inputs and a macro step new frozen terms, so the
//! last stage of the previous step is not `f(y)` any more. But the valve commands enter
//! only the spool accelerations, and the force commands, the wrench and the frozen
//! terms only `q̄̈ = M⁻¹ (J_lᵀ F + W + G − C q̄̇)`; [`StateDerivative`] keeps `J_l`, the
//! state-only leg forces (and, in force mode, the 13-body terms) of the last stage, and
//! rebuilds `f(y)` under the new inputs from them with the same operations on the same
//! numbers as a new evaluation: bit for bit equal (test
//! `first_same_as_last_across_steps_equals_a_new_evaluation_bit_for_bit`), so it is not
//! part of the FMU state and a restored state integrates identically. The FSAL stage is
//! evaluated at the renormalized solution for that (the quaternion projection moves it
//! by O(tolerance), far below what the error estimate resolves). One evaluation of
//! ≈ 7–9 per ms saved.
//!
//! # Work budget
//!
//! A valid but needlessly stiff plant (issue 8: a 3.8 mm stroke with a 0.16 cm³ dead
//! volume, every valve wide open) needs explicit sub-steps of ~0.04 µs against its end
//! stops: 10⁴–10⁵ evaluations per ms, for as long as it runs. (With the pressures
//! implicit it runs at ≈ 74 evaluations per ms over its first 100 ms, 4.6 k in the
//! costliest ms, test `the_implicit_method_integrates_the_issue_8_plant_*`; a stiffness
//! outside that part, or an explicit setting, can still need that many.) [`Settings::max_rhs_per_ms`]
//! bounds the work of one [`advance`] to that many evaluations per millisecond it covers
//! (at least one millisecond's worth, so a retry with a shorter step gets further per
//! simulated second); past it [`PlantError::WorkBudget`] says how far the step got, the
//! sub-step reached and the state component (leg, state) whose error estimate held it
//! down. The default, 10⁴, is ≈ 1000× the costliest normal case (the sines, ≈ 9 per ms).
//! Parameters whose fastest local mode exceeds [`super::MAX_STIFFEST_RATE`] (1e8 1/s,
//! sub-steps ≤ 33 ns: no budget could integrate them) are refused by [`Plant::new`].
//!
//! # Cost (issue 14; `cargo bench --bench plant -- doStep`, `bash scripts/bench_plant.sh`, `bash scripts/callgrind_plant.sh`)
//!
//! A 1 ms doStep through the FMI instance, per simulated ms, as issue 14 found the plant
//! (0382702) → after the lanes and the L D Lᵀ (e442469) → now. Wall clock: criterion
//! medians (now), `bench_plant.sh` medians (the earlier columns, quiet machine; its
//! run-to-run spread here is ±15 %); instructions: callgrind, the difference of a run and
//! one half as long, so start-up cancels (independent of load; the AVX2 path).
//!
//! | scenario | µs / ms | instructions / ms | RHS / ms | rejected / s |
//! |---|---|---|---|---|
//! | roll test, closed loop | 7.59 → 3.87 → 2.79 | 77.7 k → 38.2 k → 24.1 k | 8.29 → 7.25 → 7.25 | 64 → 51 → 51 |
//! | open-loop sines 2–5 Hz | 10.6 → 4.64 → 3.24 | 87.5 k → 44.6 k → 28.2 k | 10.0 → 9.0 → 9.0 | 158 → 133 → 133 |
//! | valves slammed into the end stops | 48.4 → 10.6 → 3.24 | 362 k → 134 k → 23.8 k | 35.8 → 21.8 → 5.68 | 1477 → 1137 → 25 |
//! | force mode, static + 50 N at 5 Hz | 8.94 → 2.93 → 2.31 | 112 k → 37.3 k → 24.6 k | 7.8 → 4.2 → 4.2 | 57 → 43 → 43 |
//!
//! Where it came from, in the order it was done:
//! - The six legs in `[f64; 6]` lanes, branch-free, reciprocals precomputed, `exp`/`tanh`
//!   our own and vectorizable (bit for bit the scalar leg model, the test oracle); the
//!   kinematics in lanes; the stage sums unrolled so they vectorize: one right-hand side
//!   4.4 k → 2.6 k instructions.
//! - The 13-body terms in closed-form blocks (4.3 k → 2.4 k), and later over the legs'
//!   lanes (≈ 1.2 k), from the inverse kinematics the last stage already did at the
//!   macro step's start; `M` factored as L D Lᵀ without square roots (nalgebra's
//!   Cholesky cost the same instructions but waited on six dependent roots and
//!   divisions: roll 4.9 → 3.9 µs).
//! - The step held for [`HOLD_AFTER_REJECTION`] sub-steps after a rejection.
//! - The pressed end stops linearly implicit (ROS34PW2, see "What is stiff"): the slam
//!   21.8 → 5.68 evaluations and 1137 → 25 rejections per ms and per s.
//! - The whole sub-step loop compiled a second time for AVX2 and chosen at run time
//!   ([`advance`]): 19–25 % fewer instructions than the SSE2 copy, 1.1–1.2× less time
//!   (`cargo bench --bench vector_paths` runs both in one process). AVX-512 was no faster
//!   than SSE2 (LLVM packs six lanes into eight with shuffles and masks), so it is not
//!   offered.
//! - Bookkeeping: observing a step's end state from its last stage, one finiteness pass
//!   per evaluation, the error norm a lane maximum, fewer copies.
//!
//! Where a roll-test millisecond went at 24.5 k (now 24.1 k; `PROFILE=1 bash
//! scripts/callgrind_plant.sh roll`): the sub-step loop with everything inlined 17.3 k
//! (7.25 right-hand sides, the stage sums, step control, the 13-body terms once),
//! copies 1.5 k, the L D Lᵀ solves 1.0 k (a call: inlined into every right-hand side
//! they cost more), the outputs and the FMI layer ≈ 2.2 k, `pow` of the step control
//! 0.3 k. (Force mode's 24.6 k is its AVX2 copy as of 6f71a92; valgrind 3.19 cannot
//! decode an instruction LLVM now emits there, so `callgrind_plant.sh` counts its
//! baseline copy since, 29.5 k, and says so.)
//!
//! What bounds it: the 2 µs target is not reached in the roll test (2.79 µs), the sines
//! and the slam (3.24 µs); the floor of this design is ≈ 2.5 µs.
//! - Evaluations. One Dormand–Prince step per 1 ms communication step is 6 new
//!   evaluations; the roll test needs 7.25 and the sines 9.0, for the friction reversals
//!   (18 and ≈ 40 per second) and the rejections around them. At a reversal the component
//!   whose error sets the sub-step is the platform's angular velocity (1035 of the roll
//!   test's 1085 short sub-steps and 220 of its 222 rejections): the transient is in the
//!   rigid body that couples all legs, so sub-stepping the reversing leg alone would not
//!   shorten it. Loosening the twist's error scale 3× saves 6 % of the evaluations but
//!   puts the sines' pressure error at 2.7e-3, over the 0.1 % bound; a cheaper pair needs
//!   more evaluations for the same accuracy (classical RK4 with a 3rd-order estimate
//!   matches DP5's cost only where the sines' pressure error is 12× the bound,
//!   Bogacki–Shampine 3(2) needs 11.2 per ms in the roll test).
//! - Per evaluation. ≈ 2 k instructions on the AVX2 path, ≈ 0.25 µs: the six legs'
//!   chains of dependent divisions and square roots (`1/V` per chamber, the orifice
//!   roots, `tanh`'s division) take as long at any vector width, which is why AVX2 saved
//!   less time than instructions and AVX-512 nothing.
//! - So 6 evaluations are ≈ 1.5 µs, and the rest of a step (stage sums and step control,
//!   the 13-body terms once, the outputs, the FMI layer: ≈ 7 k instructions) about 1 µs.
//!   Below that needs a cheaper model (fewer or smoother friction reversals: a model
//!   change, not an integration one) or steps longer than the communication step (not
//!   possible: the inputs change at every one).
//!
//! Every sub-step ends exactly on the macro grid, and the macro grid depends only on
//! the communication step's length (`ceil(Δt / macro_step)` equal parts), so a 1 s
//! communication step integrates the same way as a thousand 1 ms steps.

use super::{component_name, set_leg_state, Actuation, Flat, Inputs, MechanicsTerms, Plant, PlantError, StateDerivative, N_LEGS, N_STATE, QUATERNION};
use crate::physics::hydraulics::LegState;
use multiversion::multiversion;

#[cfg(test)]
mod tests;

mod fixed;
mod rosenbrock;

pub use fixed::DEFAULT_FIXED_STEP;

/// Integrator settings.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Settings {
    /// Local error tolerance, relative to each component's scale (see [`scales`]).
    pub tolerance: f64,
    /// Longest macro step (s): the mechanics' `M⁻¹`, `G − C q̄̇` are refreshed this often.
    pub macro_step: f64,
    /// Smallest sub-step before the integrator gives up (s).
    pub min_step: f64,
    /// Freeze the mechanics terms over each macro step (hydraulic mode only).
    pub multirate: bool,
    /// Work budget: right-hand sides allowed per millisecond of the interval one call of
    /// [`advance`] covers (at least one millisecond's worth). Past it, [`advance`] stops
    /// with [`PlantError::WorkBudget`], naming what held the sub-steps down.
    pub max_rhs_per_ms: u64,
    /// The embedded pair in hydraulic mode: Dormand–Prince 5(4), which meets 1 µm at
    /// friction reversals with ≈ 1 step per ms (Bogacki–Shampine 3(2) needs 25 % more
    /// evaluations there and comes within 1.4× of the 0.1 % pressure bound).
    pub hydraulic_method: Method,
    /// The pair in force mode: Bogacki–Shampine 3(2). The motion is smooth except at
    /// end-stop contact, so its 1 ms steps need 3 evaluations instead of 6, and through
    /// the contact's kink it is far more accurate at the same tolerance (0.2 µm against
    /// 140 µm for DP5; test `force_mode_into_the_end_stops_*`).
    pub force_method: Method,
    /// The pair in hydraulic mode where the step is bounded by stability, not accuracy,
    /// and [`Self::implicit_method`] would not help (see [`STIFF_MACRO_STEPS`]):
    /// Bogacki–Shampine 3(2), whose real stability interval per evaluation (2.5 / 3) is
    /// 1.5× Dormand–Prince's (3.3 / 6). `None`: the hydraulic pair there.
    pub stiff_method: Option<Method>,
    /// The method in hydraulic mode where the step is bounded by stability and what
    /// bounds it is the part of the Jacobian that [`Method::Ros34pw2`] treats implicitly
    /// (a chamber behind a wide-open valve near zero land drop, the damping of a leg
    /// pressed into its end stop; see [`STIFF_MACRO_STEPS`]): ROS34PW2, whose steps there
    /// are set by accuracy. `None`: the stiff explicit pair takes those stretches too.
    pub implicit_method: Option<Method>,
    /// The real-time mode: `Some(h)` integrates with ROS34PW2 at fixed sub-steps of at
    /// most `h` (s) and no error control, a cost independent of the motion (submodule
    /// `fixed`); `tolerance`, `min_step`, `max_rhs_per_ms` and the methods above then do
    /// not apply. `None`: the error-controlled methods above.
    pub fixed_step: Option<f64>,
}

impl Settings {
    fn method_for(&self, actuation: Actuation) -> Method {
        match actuation {
            Actuation::Hydraulic => self.hydraulic_method,
            Actuation::Force => self.force_method,
        }
    }
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            tolerance: DEFAULT_TOLERANCE,
            macro_step: 1e-3,
            min_step: 1e-10,
            multirate: true,
            max_rhs_per_ms: DEFAULT_MAX_RHS_PER_MS,
            hydraulic_method: Method::Dp5,
            stiff_method: Some(Method::Bs3),
            implicit_method: Some(Method::Ros34pw2),
            force_method: Method::Bs3,
            fixed_step: None,
        }
    }
}

/// Default work budget per simulated millisecond. Normal operation needs 4–9 (see the
/// module doc, "Cost"), a tolerance of 1e-10 about 60; 10⁴ is ≈ 5 ms of one core per
/// simulated ms, 1000× the worst normal case, and 50× below what a needlessly stiff
/// plant would spend (issue 8: ≈ 5·10⁵ per ms against an end stop).
pub const DEFAULT_MAX_RHS_PER_MS: u64 = 10_000;

/// Default local tolerance: the value at which the roll test meets 1 µm / 0.1 % with
/// margin (see the convergence study).
pub const DEFAULT_TOLERANCE: f64 = 1e-6;

/// Work counters (for the convergence study and the benchmark).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Stats {
    pub accepted: u64,
    pub rejected: u64,
    /// Cheap right-hand sides (mechanics terms frozen) or full ones (force mode).
    pub rhs: u64,
    /// Evaluations of the 13-body terms (`M⁻¹`, `G − C q̄̇`), inside the RHS or not.
    pub mechanics_terms: u64,
}

/// What the integrator carries from one call to the next (part of the FMU state).
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct Stepper {
    /// Proposed next sub-step (s).
    pub step: f64,
    /// Accepted sub-steps still to come that may not grow the step (see [`HOLD_AFTER_REJECTION`]).
    pub hold: u8,
    /// Macro steps still to integrate with a stiff method, [`Settings::implicit_method`] or
    /// [`Settings::stiff_method`] (see [`STIFF_MACRO_STEPS`]).
    pub stiff_for: u8,
    pub stats: Stats,
    /// The derivative at the last accepted state (first-same-as-last across macro steps
    /// and calls): the next macro step starts from it under its new inputs and frozen
    /// terms instead of a new evaluation. Not serialized: it equals a new evaluation bit
    /// for bit ([`StateDerivative::with_inputs`]), so a restored state integrates the same.
    /// (Written by every trial step's last stage; valid only while its state is the
    /// integrator's.)
    #[serde(skip)]
    pub last: StateDerivative,
}

impl Default for Stepper {
    fn default() -> Self {
        Self { step: 1e-4, hold: 0, stiff_for: 0, stats: Stats::default(), last: StateDerivative::default() }
    }
}

/// Error scale of each component: an error of `tolerance · scale` is acceptable per step.
/// Positions 1 m, quaternion 1, velocities 1 m/s or rad/s, spool `x_v,max` and
/// `ω_v x_v,max`, pressures `p_s`.
pub fn scales(plant: &Plant) -> Flat {
    let mut w = [1.0; N_STATE];
    let v = &plant.leg.valve;
    let leg = LegState { x_v: v.xv_max, v_v: v.xv_max * v.omega, p_a: v.p_s.max(1e5), p_b: v.p_s.max(1e5) };
    for i in 0..N_LEGS {
        set_leg_state(&mut w, i, &leg);
    }
    w
}

/// An explicit embedded Runge–Kutta pair with first same as last: `stages` stages (the
/// last at the solution), rows `a` (zero-padded), error weights `e` (higher- minus
/// lower-order weights) and the step-size exponent `1/(lower order + 1)`.
struct Tableau {
    stages: usize,
    /// Whether the last two stages are both at `c = 1` (DP5): then
    /// `h ‖k_n − k_{n−1}‖ / ‖y_n − y_{n−1}‖` estimates `h |λ|` of the dominant mode.
    stiffness_estimate: bool,
    a: [[f64; 6]; 7],
    e: [f64; 7],
    exponent: f64,
}

/// Dormand–Prince 5(4).
const DP5: Tableau = Tableau {
    stages: 7,
    stiffness_estimate: true,
    a: [
        [0.0; 6],
        [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
        [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
        [19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0, 0.0, 0.0],
        [9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0, 0.0],
        [35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0],
    ],
    e: [71.0 / 57600.0, 0.0, -71.0 / 16695.0, 71.0 / 1920.0, -17253.0 / 339200.0, 22.0 / 525.0, -1.0 / 40.0],
    exponent: 0.2,
};

/// Bogacki–Shampine 3(2).
const BS3: Tableau = Tableau {
    stages: 4,
    stiffness_estimate: false,
    a: [
        [0.0; 6],
        [1.0 / 2.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [0.0, 3.0 / 4.0, 0.0, 0.0, 0.0, 0.0],
        [2.0 / 9.0, 1.0 / 3.0, 4.0 / 9.0, 0.0, 0.0, 0.0],
        [0.0; 6],
        [0.0; 6],
        [0.0; 6],
    ],
    e: [2.0 / 9.0 - 7.0 / 24.0, 1.0 / 3.0 - 1.0 / 4.0, 4.0 / 9.0 - 1.0 / 3.0, -1.0 / 8.0, 0.0, 0.0, 0.0],
    exponent: 1.0 / 3.0,
};

/// Which embedded pair the integrator uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Method {
    /// Dormand–Prince 5(4): 6 new evaluations per step.
    Dp5,
    /// Bogacki–Shampine 3(2): 3 new evaluations per step.
    Bs3,
    /// The Rosenbrock-W method ROS34PW2, 3(2), linearly implicit in the chamber
    /// pressures and the damping of legs in an end stop (submodule `rosenbrock`): 4 new
    /// evaluations per step.
    Ros34pw2,
}

/// How a [`Method`] steps.
enum Scheme {
    Explicit(&'static Tableau),
    LinearlyImplicit(&'static rosenbrock::WTableau),
}

impl Method {
    fn scheme(self) -> Scheme {
        match self {
            Method::Dp5 => Scheme::Explicit(&DP5),
            Method::Bs3 => Scheme::Explicit(&BS3),
            Method::Ros34pw2 => Scheme::LinearlyImplicit(&rosenbrock::ROS34PW2),
        }
    }
}

impl Scheme {
    fn exponent(&self) -> f64 {
        match self {
            Scheme::Explicit(tab) => tab.exponent,
            Scheme::LinearlyImplicit(tab) => tab.exponent,
        }
    }
}

impl Stats {
    /// One right-hand side more, with the 13-body terms evaluated in it unless `terms`
    /// held them frozen.
    #[inline(always)]
    fn count_rhs(&mut self, terms: Option<&MechanicsTerms>) {
        self.rhs += 1;
        if terms.is_none() {
            self.mechanics_terms += 1;
        }
    }
}

/// One right-hand side, counting the work.
#[inline(always)]
fn rhs(plant: &Plant, y: &Flat, inputs: &Inputs, terms: Option<&MechanicsTerms>, stats: &mut Stats) -> Result<Flat, PlantError> {
    stats.count_rhs(terms);
    plant.derivative(y, inputs, terms)
}

/// `out = base + Σ_j w_j rows_j`, component by component, summed in row order (the
/// same operations as the textbook loop). `S` is a constant, so the row loop unrolls
/// and the component loop vectorizes (a zero `w_j` adds an exact 0: the rates are
/// finite).
#[inline(always)]
fn weighted_sum<const S: usize>(base: Option<&Flat>, w: &[f64; S], rows: [&Flat; S], out: &mut Flat) {
    for i in 0..N_STATE {
        let mut acc = match base {
            Some(b) => b[i],
            None => 0.0,
        };
        for j in 0..S {
            acc += w[j] * rows[j][i];
        }
        out[i] = acc;
    }
}

/// [`weighted_sum`] over the first `stages` rows of `k` (at most 7), dispatched to the
/// constant-size form.
#[inline(always)]
fn stage_sum(base: Option<&Flat>, w: &[f64; 7], k: &[&Flat; 7], stages: usize, out: &mut Flat) {
    macro_rules! sum {
        ($n:literal) => {{
            let w: &[f64; $n] = w[..$n].try_into().expect("length $n");
            let rows: [&Flat; $n] = std::array::from_fn(|j| k[j]);
            weighted_sum::<$n>(base, w, rows, out)
        }};
    }
    match stages {
        1 => sum!(1),
        2 => sum!(2),
        3 => sum!(3),
        4 => sum!(4),
        5 => sum!(5),
        6 => sum!(6),
        _ => sum!(7),
    }
}

/// One step of the pair `tab` of size `h` from `y` with `k1 = f(y)`: into `err` the error
/// estimate vector (written only on success), into `last` the solution (its quaternion
/// renormalized) and the derivative there (FSAL, evaluated after the projection, so it is
/// exactly the next step's `f(y)`); returns the `h |λ|` estimate where the pair has one.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn erk_step(
    tab: &Tableau,
    plant: &Plant,
    y: &Flat,
    k1: &Flat,
    h: f64,
    inputs: &Inputs,
    terms: Option<&MechanicsTerms>,
    stats: &mut Stats,
    last: &mut StateDerivative,
    weights: &Flat,
    err: &mut Flat,
) -> Result<Option<f64>, PlantError> {
    // Stages 2 … n−1 (the first is `k1`, the last is evaluated into `last.rate`).
    let mut k = [[0.0; N_STATE]; 5];
    let n = tab.stages;
    let mut ys = [0.0; N_STATE];
    // The stage before the last, kept for the stiffness estimate (summed straight into it).
    let mut before_last = [0.0; N_STATE];
    for s in 1..n {
        let keep_stage = tab.stiffness_estimate && s == n - 2;
        // y + h Σ a_sj k_j, summed in stage order per component.
        let mut a = [0.0; 7];
        for j in 0..s {
            a[j] = tab.a[s][j] * h;
        }
        {
            let rows: [&Flat; 7] = std::array::from_fn(|j| if j == 0 { k1 } else { &k[(j - 1).min(4)] });
            stage_sum(Some(y), &a, &rows, s, if keep_stage { &mut before_last } else { &mut ys });
        }
        if s < n - 1 {
            stats.count_rhs(terms);
            plant.derivative_into(if keep_stage { &before_last } else { &ys }, inputs, terms, &mut k[s - 1])?;
            continue;
        }
        // The last stage is evaluated at the solution (FSAL). The projection onto
        // unit quaternions moves it by the quaternion's drift, O(tolerance), which
        // changes the error estimate by far less than the tolerance.
        normalize_quaternion(&mut ys);
        stats.count_rhs(terms);
        plant.derivative_keeping(&ys, inputs, terms, last)?;
        let e: [f64; 7] = std::array::from_fn(|j| tab.e[j] * h);
        let rows: [&Flat; 7] = std::array::from_fn(|j| match j {
            0 => k1,
            j if j == n - 1 => &last.rate,
            j => &k[(j - 1).min(4)],
        });
        stage_sum(None, &e, &rows, n, err);
        let stiffness =
            if tab.stiffness_estimate { Some(stiffness_estimate(h, [&last.rate, &k[n - 3]], [&ys, &before_last], weights)) } else { None };
        return Ok(stiffness);
    }
    unreachable!("the loop returns at its last stage")
}

/// `h ‖k_n − k_{n−1}‖ / ‖y_n − y_{n−1}‖` (weighted): `h |λ|` of the dominant mode where
/// the last two stages are both at `c = 1`. The squares are summed in four interleaved
/// lanes so that it vectorizes (it is only compared with [`STABILITY_LIMIT`]: its last
/// bits do not matter, its order is fixed, the same on every path).
#[inline(always)]
fn stiffness_estimate(h: f64, [k_n, k_before]: [&Flat; 2], [y_n, y_before]: [&Flat; 2], weights: &Flat) -> f64 {
    let (mut dk, mut dy) = ([0.0f64; 4], [0.0f64; 4]);
    for c in 0..N_STATE / 4 {
        for lane in 0..4 {
            let i = 4 * c + lane;
            let (a, b) = ((k_n[i] - k_before[i]) * weights[i], (y_n[i] - y_before[i]) * weights[i]);
            dk[lane] += a * a;
            dy[lane] += b * b;
        }
    }
    for i in N_STATE / 4 * 4..N_STATE {
        let (a, b) = ((k_n[i] - k_before[i]) * weights[i], (y_n[i] - y_before[i]) * weights[i]);
        dk[0] += a * a;
        dy[0] += b * b;
    }
    let (dk, dy) = ((dk[0] + dk[1]) + (dk[2] + dk[3]), (dy[0] + dy[1]) + (dy[2] + dy[3]));
    if dy > 0.0 { h * (dk / dy).sqrt() } else { 0.0 }
}

/// The error norm: the largest `|err_i| / (tolerance · scale_i)`, NaN if any is NaN. A
/// maximum in four lanes (exact in any order, so it vectorizes); which component it is
/// only [`worst_component`] says, where it is needed (a rejection at the minimum step,
/// the work budget's message).
#[inline(always)]
fn error_norm(err: &Flat, inv_tolerance: &Flat) -> f64 {
    // The sum of the non-negative `e` is NaN exactly when one of them is.
    let (mut worst, mut sum) = ([0.0f64; 4], [0.0f64; 4]);
    for c in 0..N_STATE / 4 {
        for lane in 0..4 {
            let e = (err[4 * c + lane] * inv_tolerance[4 * c + lane]).abs();
            worst[lane] = if e > worst[lane] { e } else { worst[lane] };
            sum[lane] += e;
        }
    }
    for i in N_STATE / 4 * 4..N_STATE {
        let e = (err[i] * inv_tolerance[i]).abs();
        worst[0] = if e > worst[0] { e } else { worst[0] };
        sum[0] += e;
    }
    if (sum[0] + sum[1] + sum[2] + sum[3]).is_nan() {
        return f64::NAN;
    }
    worst[0].max(worst[1]).max(worst[2].max(worst[3]))
}

/// The component of [`error_norm`]'s maximum (the first such; a NaN one where any is).
fn worst_component(err: &Flat, inv_tolerance: &Flat) -> usize {
    let e = |i: usize| (err[i] * inv_tolerance[i]).abs();
    (0..N_STATE).find(|&i| e(i).is_nan()).unwrap_or_else(|| {
        (0..N_STATE).fold(0, |at, i| if e(i) > e(at) { i } else { at })
    })
}

/// `worst^(−exponent)`, the step-size factor before safety and clamps. Through the `libm`
/// crate (Rust, the same on every target) rather than the platform's `pow`: the right-hand
/// side uses no libm function, so with this the plant's sub-steps, hence its states, are
/// bit for bit the same on Linux and Windows for the same inputs (a last-bit difference in
/// a sub-step grows to ~1e-9 of the force where a leg's velocity crosses the friction's
/// steep zero, see tests/windows).
fn step_factor(worst: f64, exponent: f64) -> f64 {
    libm::pow(worst, -exponent)
}

fn normalize_quaternion(y: &mut Flat) {
    let q = &mut y[QUATERNION];
    let n = q.iter().map(|v| v * v).sum::<f64>().sqrt();
    if n > 0.0 && n.is_finite() {
        q.iter_mut().for_each(|v| *v /= n);
    }
}

/// After a rejected sub-step, this many accepted ones keep (or shrink) the step instead of
/// growing it. Where the step is bounded by stability rather than accuracy (the slam: a
/// wide-open valve against a blocked piston), the error estimate jumps from ≪ 1 to > 1
/// across the stability limit, so the plain controller grows the step straight back over
/// it and every third or fourth trial was rejected. Holding it three steps (Hairer's
/// DOPRI5 holds one) cut the slam's rejections from 1385 to 680 per second and its cost
/// from 34.2 to 29.3 evaluations per ms; at friction reversals, where the steps are
/// accuracy-limited, the roll test and the sines cost the same (8.36 and 9.00 per ms) and
/// their errors are unchanged or smaller (`tests::every_cost_scenario_*` prints them).
pub const HOLD_AFTER_REJECTION: u8 = 3;

/// `h |λ|` estimate (last two Dormand–Prince stages, both at `c = 1`) taken as "at the
/// stability limit": the region ends at 3.3 on the negative real axis, and the step
/// controller keeps the step a little inside it, where the error estimate starts to grow.
const STABILITY_LIMIT: f64 = 2.5;
/// Accepted sub-steps at the stability limit within one macro step that mark it stiff
/// (one alone can be a friction reversal's transient).
const STIFF_DETECTIONS: u32 = 2;
/// A macro step found stiff makes this many following ones use a stiff method: the
/// linearly implicit [`Settings::implicit_method`] if what it treats implicitly would
/// bound explicit steps of the macro step's length (`H · ‖J‖ > STABILITY_LIMIT`),
/// otherwise [`Settings::stiff_method`]; then one macro step with the hydraulic pair
/// probes again. A macro step is found stiff by two accepted explicit sub-steps at the
/// stability limit, or by one W-step longer than an explicit pair could take, so the
/// implicit method stays as long as the legs stay pressed.
///
/// Why: valves wide open against blocked pistons (the slam) put a pressure eigenvalue of
/// ≈ 2.5e4 1/s on a chamber and the pressed legs' damping ≈ 1e4 1/s on the platform, so
/// explicit sub-steps are set by stability for as long as the legs stay pressed.
/// Measured (`tests::every_cost_scenario_*`, evaluations per ms): slam out 29.3 → 21.8
/// with Bogacki–Shampine 3(2) (1.5× further per evaluation) → 5.68 with ROS34PW2
/// (rejections 1137 → 25 per s), slam in 23.1 → 18.4 → 5.59 (878 → 15), errors unchanged;
/// the roll test 8.36 → 8.12 with Bogacki–Shampine at its friction reversals (ROS34PW2
/// never chosen there: the stiffness is not its part), the sines unchanged (never stiff).
/// The count hardly matters any more: 2, 5, 10 or 30 give slam costs within 1 %, and
/// longer Bogacki–Shampine stretches cost the roll test accuracy (30 with one detection:
/// 5.6e-4 pressure error against 6.2e-5).
pub const STIFF_MACRO_STEPS: u8 = 10;

/// Number of equal macro steps for a communication step of length `duration`.
pub fn macro_steps(duration: f64, macro_step: f64) -> usize {
    ((duration / macro_step) * (1.0 - 1e-12)).ceil().max(1.0) as usize
}

/// Advances `y` by `duration` with inputs held constant: equal macro steps of at most
/// `settings.macro_step`, each sub-stepped with error control.
///
/// Run-time dispatch (the `multiversion` crate, which keeps the `unsafe` of calling a
/// `#[target_feature]` function): [`advance_baseline`]'s sub-step loop, with the
/// right-hand side and the stage arithmetic inlined into it, is compiled a second time
/// for AVX2, taken where the CPU has it (chosen at the first call). The lanes are
/// `[f64; 6]` (one per leg): a 256-bit and a 128-bit operation instead of three 128-bit
/// ones. Not AVX-512: its copy packs the six lanes (and the 37 states) into 512-bit
/// registers with shuffles and masks and measured no faster than the baseline (`cargo
/// bench --bench vector_paths`). The same numbers on every path, bit for bit: only IEEE
/// operations that round alike at any width (+ − × ÷ √, compare, select) in the same
/// order, and no `fma` target feature, so nothing can fuse a product into a sum (test
/// `integrator::tests::every_vector_unit_integrates_bit_for_bit_alike`).
///
/// `STEWART_VECTOR_PATH=baseline` in the environment (read at the first call) keeps
/// to the baseline path: for tools that emulate the CPU, where valgrind 3.19 stops at
/// an AVX encoding LLVM emits in the AVX2 copy (`tests/memory/run.sh` sets it; the
/// results are the same).
pub fn advance(
    plant: &Plant,
    y: &mut Flat,
    inputs: &Inputs,
    duration: f64,
    settings: &Settings,
    stepper: &mut Stepper,
) -> Result<(), PlantError> {
    if baseline_forced() {
        // Inlined here: this function's own copy is the baseline one.
        advance_baseline(plant, y, inputs, duration, settings, stepper)
    } else {
        advance_dispatched(plant, y, inputs, duration, settings, stepper)
    }
}

#[multiversion(targets("x86_64+avx2"))]
fn advance_dispatched(
    plant: &Plant,
    y: &mut Flat,
    inputs: &Inputs,
    duration: f64,
    settings: &Settings,
    stepper: &mut Stepper,
) -> Result<(), PlantError> {
    advance_baseline(plant, y, inputs, duration, settings, stepper)
}

/// Whether `STEWART_VECTOR_PATH=baseline` asks for the baseline path.
fn baseline_forced() -> bool {
    static FORCED: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *FORCED.get_or_init(|| std::env::var_os("STEWART_VECTOR_PATH").is_some_and(|v| v == "baseline"))
}

/// Which of [`advance`]'s paths runs here: `"avx2"` or `"baseline"` (SSE2 on x86-64,
/// the compile target's own elsewhere, or forced by `STEWART_VECTOR_PATH`).
pub fn vector_path() -> &'static str {
    if baseline_forced() {
        "baseline"
    } else {
        cpu_vector_path()
    }
}

#[multiversion(targets("x86_64+avx2"))]
fn cpu_vector_path() -> &'static str {
    multiversion::target::match_target! {
        "x86_64+avx2" => "avx2",
        _ => "baseline",
    }
}

/// [`advance`] on the compile target's baseline vector unit alone (SSE2 on x86-64): the
/// body that every path compiles, everything hot in it `#[inline(always)]` so that each
/// path's copy is compiled whole for its unit.
#[inline(always)]
pub fn advance_baseline(
    plant: &Plant,
    y: &mut Flat,
    inputs: &Inputs,
    duration: f64,
    settings: &Settings,
    stepper: &mut Stepper,
) -> Result<(), PlantError> {
    if let Some(h_fixed) = settings.fixed_step {
        return fixed::advance(plant, y, inputs, duration, settings, h_fixed, stepper);
    }
    let n = macro_steps(duration, settings.macro_step);
    let big_h = duration / n as f64;
    // The error norm multiplies by 1/(tolerance · scale) (a division per component
    // cost more than the rest of the norm).
    let inv_tolerance = scales(plant).map(|w| 1.0 / (settings.tolerance * w));
    let multirate = settings.multirate && inputs.actuation == Actuation::Hydraulic;
    let mut budget = Budget {
        limit: settings.max_rhs_per_ms.saturating_mul(macro_steps(duration, 1e-3) as u64),
        start: stepper.stats.rhs,
        duration,
        macro_start: 0.0,
    };
    for m in 0..n {
        budget.macro_start = m as f64 * big_h;
        let terms = if multirate {
            stepper.stats.mechanics_terms += 1;
            // At the last stage's state, normally: its kinematics serve the 13-body pass.
            Some(plant.mechanics_terms_reusing(y, &stepper.last)?)
        } else {
            None
        };
        macro_step(plant, y, inputs, big_h, terms.as_ref(), settings, &inv_tolerance, stepper, &budget)?;
    }
    Ok(())
}

/// The right-hand sides one call of [`advance`] may spend, and where it is.
struct Budget {
    limit: u64,
    /// `stats.rhs` when the call began.
    start: u64,
    duration: f64,
    /// Start of the current macro step, relative to the call's start (s).
    macro_start: f64,
}

impl Budget {
    /// `Err` if one more trial step (6 right-hand sides) would exceed the budget.
    /// `limiter`: the last error estimate of this macro step, and the error weights.
    fn check(&self, stats: &Stats, t: f64, h: f64, limiter: Option<(&Flat, &Flat)>) -> Result<(), PlantError> {
        let spent = stats.rhs - self.start;
        if spent + 6 <= self.limit {
            return Ok(());
        }
        Err(PlantError::WorkBudget {
            spent,
            reached: self.macro_start + t,
            duration: self.duration,
            step: h,
            limiter: limiter.map_or_else(|| "no component yet".to_string(), |(err, w)| component_name(worst_component(err, w))),
        })
    }
}

/// The method of a macro step of `big_h` from `y`: the hydraulic or force pair; in a stiff
/// stretch (`stiff_for > 0`, hydraulic mode) the linearly implicit method if what it treats
/// implicitly is what bounds explicit steps of `big_h` (see [`STIFF_MACRO_STEPS`]), else
/// the stiff explicit pair.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn stepping_method(
    plant: &Plant,
    y: &Flat,
    inputs: &Inputs,
    big_h: f64,
    terms: Option<&MechanicsTerms>,
    settings: &Settings,
    stiff_for: u8,
    stiff_part: &mut rosenbrock::StiffPartCache,
) -> Result<Method, PlantError> {
    if stiff_for == 0 || inputs.actuation != Actuation::Hydraulic {
        return Ok(settings.method_for(inputs.actuation));
    }
    if let Some(m) = settings.implicit_method {
        if big_h * stiff_part.at(plant, y, terms)?.stiffest_rate() > STABILITY_LIMIT {
            return Ok(m);
        }
    }
    Ok(settings.stiff_method.unwrap_or(settings.hydraulic_method))
}

#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn macro_step(
    plant: &Plant,
    y: &mut Flat,
    inputs: &Inputs,
    big_h: f64,
    terms: Option<&MechanicsTerms>,
    settings: &Settings,
    inv_tolerance: &Flat,
    stepper: &mut Stepper,
    budget: &Budget,
) -> Result<(), PlantError> {
    let mut t = 0.0;
    // First same as last across macro steps: the previous step's last stage under the
    // new inputs and terms, equal to a new evaluation (see `Stepper::last`).
    let reused = if stepper.last.state == *y { stepper.last.with_inputs(plant, inputs, terms) } else { None };
    let mut k1 = match reused {
        Some(k1) => k1?,
        None => rhs(plant, y, inputs, terms, &mut stepper.stats)?,
    };
    let mut h = stepper.step.min(big_h).max(settings.min_step);
    // The last error estimate (its worst component named in the budget's message), and
    // whether there was one in this macro step yet.
    let mut err = [0.0; N_STATE];
    let mut estimated = false;
    // The linearly implicit method's Jacobian, kept while the state stays (the decision
    // below and the first W-step, a retry after a rejection).
    let mut stiff_part = rosenbrock::StiffPartCache::default();
    let method = stepping_method(plant, y, inputs, big_h, terms, settings, stepper.stiff_for, &mut stiff_part)?;
    let scheme = method.scheme();
    let exponent = scheme.exponent();
    // Detections that mark this macro step stiff: two with an explicit pair (one can be a
    // friction reversal's transient); one with the linearly implicit method, whose steps
    // are long: one beyond the explicit limit means the explicit pair would be held down.
    let detections_needed = match scheme {
        Scheme::Explicit(_) => STIFF_DETECTIONS,
        Scheme::LinearlyImplicit(_) => 1,
    };
    // Accepted sub-steps whose `h |λ|` estimate lay at the stability limit.
    let mut at_stability_limit = 0;
    loop {
        let remaining = big_h - t;
        let last = h >= remaining * (1.0 - 1e-9);
        let h_try = if last { remaining } else { h };
        budget.check(&stepper.stats, t, h_try, estimated.then_some((&err, inv_tolerance)))?;
        let outcome = match scheme {
            Scheme::Explicit(tab) => {
                erk_step(tab, plant, y, &k1, h_try, inputs, terms, &mut stepper.stats, &mut stepper.last, inv_tolerance, &mut err)
            }
            Scheme::LinearlyImplicit(tab) => {
                rosenbrock::plant_step(tab, plant, y, &k1, h_try, inputs, terms, &mut stiff_part, &mut stepper.stats, &mut stepper.last, &mut err)
            }
        };
        let (factor, accepted) = match outcome {
            Ok(stiffness) => {
                estimated = true;
                let worst = error_norm(&err, inv_tolerance);
                if worst <= 1.0 {
                    if stiffness.is_some_and(|hl| hl > STABILITY_LIMIT) {
                        at_stability_limit += 1;
                    }
                    *y = stepper.last.state;
                    k1 = stepper.last.rate;
                    let f = if worst == 0.0 { 5.0 } else { (0.9 * step_factor(worst, exponent)).clamp(0.2, 5.0) };
                    let f = if stepper.hold > 0 { f.min(1.0) } else { f };
                    stepper.hold = stepper.hold.saturating_sub(1);
                    (f, true)
                } else {
                    if h_try <= settings.min_step {
                        let worst = component_name(worst_component(&err, inv_tolerance));
                        return Err(PlantError::StepTooSmall { time: t, step: h_try, worst });
                    }
                    let f = if worst.is_finite() { (0.9 * step_factor(worst, exponent)).clamp(0.1, 0.9) } else { 0.1 };
                    stepper.hold = HOLD_AFTER_REJECTION;
                    (f, false)
                }
            }
            Err(e) => {
                // A too-long trial step can throw a stage out of the domain (a non-finite
                // rate, a degenerate leg): retry shorter; give up at the minimum step.
                if h_try <= settings.min_step {
                    return Err(e);
                }
                stepper.hold = HOLD_AFTER_REJECTION;
                (0.1, false)
            }
        };
        if accepted {
            stepper.stats.accepted += 1;
            t += h_try;
            // A step clipped to hit the macro grid says nothing about the next one.
            h = if last { h.max(h_try * factor) } else { h_try * factor };
            if last {
                stepper.step = h;
                stepper.stiff_for = if at_stability_limit >= detections_needed {
                    STIFF_MACRO_STEPS
                } else {
                    stepper.stiff_for.saturating_sub(1)
                };
                return Ok(());
            }
        } else {
            stepper.stats.rejected += 1;
            h = (h_try * factor).max(settings.min_step);
        }
    }
}

/// Fixed-step Dormand–Prince (its 5th-order solution, no error control), for the
/// convergence study: `n` steps over `duration`, the mechanics terms frozen over each
/// macro step of `macro_step` if given (which must divide the sub-step grid).
#[cfg(test)]
pub fn fixed_steps(
    plant: &Plant,
    y: &mut Flat,
    inputs: &Inputs,
    duration: f64,
    n: usize,
    substeps_per_macro: Option<usize>,
    stats: &mut Stats,
) -> Result<(), PlantError> {
    let h = duration / n as f64;
    let mut terms = None;
    for step in 0..n {
        if let Some(m) = substeps_per_macro {
            if step % m == 0 {
                stats.mechanics_terms += 1;
                terms = Some(plant.mechanics_terms_at(y)?);
            }
        }
        let k1 = rhs(plant, y, inputs, terms.as_ref(), stats)?;
        let mut last = StateDerivative::default();
        erk_step(&DP5, plant, y, &k1, h, inputs, terms.as_ref(), stats, &mut last, &[1.0; N_STATE], &mut [0.0; N_STATE])?;
        *y = last.state;
        stats.accepted += 1;
    }
    Ok(())
}
