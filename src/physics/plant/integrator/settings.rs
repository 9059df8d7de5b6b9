//! What the integrator is told: the tolerance, the macro step, the work budget, and which
//! method runs in each regime (hydraulic, force, stiff, the pressed end stops, real time).

use super::super::Actuation;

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
    pub(super) fn method_for(&self, actuation: Actuation) -> Method {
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

/// Default work budget per simulated millisecond. Normal operation needs 4–9 (the costs
/// in docs/PERFORMANCE.md), a tolerance of 1e-10 about 60; 10⁴ is ≈ 5 ms of one core per
/// simulated ms, 1000× the worst normal case, and 50× below what a needlessly stiff
/// plant (a tiny dead volume against an end stop) would spend explicitly, ≈ 5·10⁵ per ms.
pub const DEFAULT_MAX_RHS_PER_MS: u64 = 10_000;

/// Default local tolerance: the value at which the roll test meets 1 µm / 0.1 % with
/// margin (see the convergence study).
pub const DEFAULT_TOLERANCE: f64 = 1e-6;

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
