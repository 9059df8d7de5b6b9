//! Valve-controlled unsymmetrical cylinders, per chamber (MODEL.md section 3), and the
//! controllers' nominal load-flow relations (MODEL.md section 4).
//!
//! - [`HydraulicParams`]: every hydraulic symbol of MODEL.md section 5, plus the proposed
//!   regularization and end-stop values; [`HydraulicParams::validate`] checks them.
//! - [`LegModel`]: one leg (servo valve + cylinder + friction), built once from validated
//!   parameters; [`LegModel::evaluate`] gives the time derivative of a [`LegState`] and
//!   the actuator force. No allocation, no panics, no NaN for finite inputs.
//!   [`LegModel::evaluate_six`] ([`lanes`]) is the same for the plant's six legs at once,
//!   vectorized, with the friction's `exp`/`tanh` from [`lane_math`]; the scalar one is
//!   its reference.
//! - [`NominalHydraulics`]: `n`, `p_L`, `c_lc`, `c_lic`, `C_v`, `k_q`, `k_c` for controllers.
//! - [`GaussianNoise`]: seeded, reproducible sensor noise.
//!
//! Pressures are gauge (Pa), the piston position `x` is measured from the retracted end
//! (`x ∈ [0, S]`), positive `ẋ` extends the leg, positive force pushes the platform away
//! from the base.

mod cylinder;
mod friction;
mod jacobian;
pub mod lane_math;
pub mod lanes;
mod noise;
mod nominal;
mod valve;

pub use cylinder::Cylinder;
pub use friction::Friction;
pub use lanes::{LegLanes, LegRateLanes, Lanes};
pub use noise::GaussianNoise;
pub use nominal::{NominalHydraulics, ValveGains};
pub use valve::ServoValve;

use std::fmt;

use crate::physics::params::{parameter_table, ParamSpec, SiUnit};
use crate::physics::scalar::Scalar;

/// `ω_v` of MODEL.md section 5, 80 Hz (rad/s); the spool's limit spring is 10 ω_v.
const SPOOL_NATURAL_FREQUENCY: f64 = 2.0 * std::f64::consts::PI * 80.0;

parameter_table! {
    /// Hydraulic parameters of one leg, each named once here: field, default, rule the
    /// equations need, accepted range, unit and description ([`HydraulicParams::SPECS`],
    /// [`HydraulicParams::TABLE`]; the FMUs declare them from there). Field names follow
    /// MODEL.md's symbols (snake case); `Default` is MODEL.md section 5 plus the proposed
    /// values documented per field. `stroke` is also the geometry's (the plant checks
    /// that both agree), so the FMUs declare it once, with the geometry.
    #[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
    pub struct HydraulicParams, specs HydraulicSpecs {
    /// `A1`, cap-side piston area (m²).
        a1 = 0.0031, "A1", SquareMetre, Positive, [1e-6, 1.0], "Cap-side piston area";
    /// `A2`, rod-side annulus area (m²).
        a2 = 0.0015, "A2", SquareMetre, Positive, [1e-6, 1.0], "Rod-side annulus area (<= A1)";
    /// `S`, full stroke (m).
        stroke = 0.74, "stroke", Metre, Positive, [1e-3, 100.0], "Full piston stroke (legs range over l0 ± stroke/2)";
    /// `p_s`, supply pressure (Pa gauge).
        p_s = 7.3e6, "p_s", Pascal, Finite, [1e5, 1e8], "Supply pressure (gauge)";
    /// `p_t`, tank pressure (Pa gauge).
        p_t = 0.0, "p_t", Pascal, Finite, [-1e5, 1e7], "Tank pressure (gauge)";
    /// `E`, effective bulk modulus of the oil in the chambers (Pa).
        bulk_modulus = 7.0e8, "E", Pascal, Positive, [1e7, 1e10], "Effective bulk modulus of the oil";
    /// `ρ`, oil density (kg/m³).
        rho = 870.0, "rho", KilogramPerCubicMetre, Positive, [500.0, 1500.0], "Oil density";
    /// `V_0A`, dead volume of chamber A incl. its line (m³).
        v_0a = 1e-4, "V_0A", CubicMetre, Positive, [1e-7, 1.0], "Dead volume of chamber A incl. line";
    /// `V_0B`, dead volume of chamber B incl. its line (m³).
        v_0b = 1e-4, "V_0B", CubicMetre, Positive, [1e-7, 1.0], "Dead volume of chamber B incl. line";
    /// `C_d`, orifice discharge coefficient (–).
        c_d = 0.61, "C_d", One, Positive, [0.1, 1.0], "Orifice discharge coefficient";
    /// `w`, area gradient of each valve land (m).
        w = 0.0305, "w", Metre, Positive, [1e-4, 1.0], "Area gradient of each valve land";
    /// `x_v,max`, spool travel to the mechanical limit (m).
        xv_max = 1e-3, "xv_max", Metre, Positive, [1e-5, 0.1], "Spool travel to its limit";
    /// `k_0`, static spool gain (m/V).
        k_0 = 1e-4, "k_0", MetrePerVolt, Positive, [1e-7, 0.1], "Static spool gain";
    /// `u_max`, command saturation (V).
        u_max = 10.0, "u_max", Volt, Positive, [0.1, 100.0], "Valve command saturation";
    /// `ω_v`, spool natural frequency (rad/s).
        omega_v = SPOOL_NATURAL_FREQUENCY, "omega_v", RadianPerSecond, Positive, [1.0, 1e5], "Spool natural frequency";
    /// `ζ_v`, spool damping ratio (–).
        zeta_v = 0.7, "zeta_v", One, Positive, [0.01, 10.0], "Spool damping ratio";
    /// `C_ip`, internal (cross-piston) leakage coefficient (m³/(s·Pa)).
        c_ip = 2e-13, "C_ip", CubicMetrePerSecondPascal, NonNegative, [0.0, 1e-6], "Internal (cross-piston) leakage coefficient";
    /// `C_ep`, external leakage coefficient per chamber (m³/(s·Pa)).
        c_ep = 0.0, "C_ep", CubicMetrePerSecondPascal, NonNegative, [0.0, 1e-6], "External leakage coefficient per chamber";
    /// `F_c`, Coulomb friction (N).
        f_c = 150.0, "F_c", Newton, NonNegative, [0.0, 1e5], "Coulomb friction";
    /// `F_s`, static (breakaway) friction (N).
        f_s = 250.0, "F_s", Newton, NonNegative, [0.0, 1e5], "Static (breakaway) friction";
    /// `v_s`, Stribeck velocity (m/s).
        v_s = 0.01, "v_s", MetrePerSecond, Positive, [1e-5, 10.0], "Stribeck velocity";
    /// `v_ε`, velocity scale of the `tanh` that smooths the Coulomb sign (m/s).
        v_eps = 1e-3, "v_eps", MetrePerSecond, Positive, [1e-6, 1.0], "Velocity scale of the tanh smoothing the Coulomb sign";
    /// `b`, viscous friction (N·s/m).
        b = 800.0, "b", NewtonSecondPerMetre, NonNegative, [0.0, 1e6], "Viscous friction";
    /// Laminar-transition pressure drop of a valve land (Pa). *Proposed* 1e5 (1 bar,
    /// 1.4 % of `p_s`): below it the orifice root is replaced by a C¹ odd cubic, so the
    /// flow is Lipschitz at zero drop. The physical transition (Re ≈ 100 in a slot of
    /// hydraulic diameter 2 x_v, VG46) is ~1e4 Pa at full opening and higher at small
    /// openings; 1 bar is a conservative choice that costs < 0.1 % flow at the rated
    /// 35 bar drop and keeps the fastest pressure eigenvalue (`E/V_0 · ∂Q/∂Δp` at zero
    /// drop) ≈ 2.5e4 1/s instead of ~8e4 1/s at 1e4 Pa.
        p_transition = 1e5, "p_transition", Pascal, Positive, [1e2, 1e6], "Laminar-transition pressure drop of a valve land (orifice root regularized below it; proposed)";
    /// Pressure at which the oil cavitates (Pa gauge). *Proposed* −1e5 (absolute
    /// ≈ 1.3 kPa: vacuum, where dissolved air and vapour come out). The effective bulk
    /// modulus collapses linearly to zero there (see `cavitation_band`), which makes this
    /// value a barrier the pressure approaches but never crosses.
        p_cav = -1e5, "p_cav", Pascal, Finite, [-101325.0, 0.0], "Cavitation pressure (gauge): the bulk modulus vanishes there (proposed)";
    /// Width of the pressure band above `p_cav` in which the effective bulk modulus
    /// falls from `E` to 0 (Pa). *Proposed* 2e5: full stiffness from +1 bar gauge, i.e.
    /// anywhere a working chamber normally is; at tank pressure (0 gauge) `E_eff = 0.75 E`,
    /// in line with measured bulk-modulus curves of aerated oil at low pressure.
        cavitation_band = 2e5, "cavitation_band", Pascal, Positive, [1e3, 1e6], "Band above p_cav in which the bulk modulus falls from E to 0 (proposed)";
    /// Cracking pressure margin of each chamber's port relief valve above `p_s` (Pa).
    /// *Proposed* 5e5 (relief set 7 % over supply, a usual setting). It bounds chamber
    /// pressure when the load compresses a chamber against a closed valve (a chamber
    /// can exceed `p_s` only that way); it never opens in normal operation.
        relief_margin = 5e5, "relief_margin", Pascal, NonNegative, [0.0, 1e7], "Port relief valves crack at p_s + relief_margin (proposed)";
    /// Relief flow per pressure above cracking (m³/(s·Pa)). *Proposed* 1.67e-9:
    /// 100 L/min at 10 bar override. 0 disables the relief valves.
        relief_gain = 1.67e-9, "relief_gain", CubicMetrePerSecondPascal, NonNegative, [0.0, 1e-6], "Relief flow per pressure above cracking; 0 disables (proposed)";
    /// Stiffness of the cushioned end stops outside `[0, S]` (N/m). *Proposed* 1e8: a
    /// full-pressure force `p_s A1` ≈ 23 kN penetrates only 0.23 mm.
        k_stop = 1e8, "k_stop", NewtonPerMetre, Positive, [1e5, 1e10], "End-stop cushion stiffness outside [0, stroke] (proposed)";
    /// Damping of the end-stop cushion (N·s/m). *Proposed* 2e5: ζ = c/(2√(k m)) ≈ 1.4 for
    /// m = 50 kg (a leg with its share of the platform), 1 at 100 kg and still 0.5 if the
    /// whole 400 kg moving mass hung on one leg: a well-damped contact with little rebound
    /// (rebound pushes oil back through the open supply land, the only way a chamber
    /// exceeds `p_s` there).
        c_stop = 2e5, "c_stop", NewtonSecondPerMetre, NonNegative, [0.0, 1e8], "End-stop cushion damping (proposed)";
    /// Penetration over which the cushion damping fades in (m). *Proposed* 1e-4, so the
    /// contact force starts at zero (continuous, Lipschitz) instead of jumping to `c ẋ`.
        stop_damping_depth = 1e-4, "stop_damping_depth", Metre, Positive, [1e-6, 1e-2], "Penetration over which the cushion damping fades in (proposed)";
    /// Natural frequency of the spool's mechanical limit spring beyond `±x_v,max` (rad/s).
    /// *Proposed* 10 ω_v = 2π·800: `k_0 u_max = x_v,max`, so the saturated command only
    /// reaches the limit; the spring catches the ζ_v = 0.7 overshoot within ~2 % of
    /// `x_v,max`, and the orifice opening itself is clamped to `±x_v,max`.
        omega_spool_stop = 10.0 * SPOOL_NATURAL_FREQUENCY, "omega_spool_stop", RadianPerSecond, Positive, [1.0, 1e6], "Natural frequency of the spool's limit spring beyond xv_max (proposed)";
    }
}

/// A hydraulic parameter that cannot describe a working leg.
#[derive(Clone, Debug, PartialEq)]
pub struct HydraulicParamError {
    /// Field name in [`HydraulicParams`].
    pub name: &'static str,
    /// Its symbol ([`ParamSpec::symbol`]).
    pub symbol: &'static str,
    /// The offending value.
    pub value: f64,
    /// What it must satisfy.
    pub requirement: &'static str,
}

impl fmt::Display for HydraulicParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "hydraulic parameter `{}` = {} is invalid: it must be {}", self.name, self.value, self.requirement)
    }
}

impl std::error::Error for HydraulicParamError {}

impl HydraulicParams {
    /// `n = A2 / A1`.
    pub fn area_ratio(&self) -> f64 {
        self.a2 / self.a1
    }

    /// Orifice gain `C_d w √(2/ρ)`: a land passes `gain · x_v · √Δp`.
    pub fn orifice_gain(&self) -> f64 {
        self.c_d * self.w * (2.0 / self.rho).sqrt()
    }

    /// Checks every value against its rule ([`ParamSpec::rule`], in field order), then the
    /// combinations; the first violation wins.
    pub fn validate(&self) -> Result<(), HydraulicParamError> {
        let err = |spec: &ParamSpec<Self>, requirement| {
            Err(HydraulicParamError { name: spec.field, symbol: spec.symbol, value: (spec.get)(self), requirement })
        };
        for spec in Self::TABLE {
            if let Some(requirement) = spec.rule.violated_by((spec.get)(self)) {
                return err(spec, requirement);
            }
        }
        let s = &Self::SPECS;
        if self.a2 > self.a1 {
            return err(&s.a2, "<= a1 (the rod side is the annulus A1 minus the rod)");
        }
        if self.p_cav < -101_325.0 {
            return err(&s.p_cav, ">= -101325 Pa gauge (absolute vacuum)");
        }
        if self.p_t <= self.p_cav {
            return err(&s.p_t, "> p_cav (a tank below the cavitation pressure cannot refill a chamber)");
        }
        if self.p_s <= self.p_t {
            return err(&s.p_s, "> p_t");
        }
        if self.p_transition > 0.1 * (self.p_s - self.p_t) {
            return err(&s.p_transition, "<= 0.1 (p_s - p_t) (it is a regularization, not the flow law)");
        }
        Ok(())
    }
}

/// The hydraulic state of one leg. Also used for its time derivative (same fields, per s).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct LegState {
    /// Spool position `x_v` (m), positive connects A to supply (extends).
    pub x_v: f64,
    /// Spool velocity `ẋ_v` (m/s).
    pub v_v: f64,
    /// Cap-side chamber pressure `p_A` (Pa gauge).
    pub p_a: f64,
    /// Rod-side chamber pressure `p_B` (Pa gauge).
    pub p_b: f64,
}

impl LegState {
    /// Number of states, the length of [`Self::to_array`]: every flat layout of legs
    /// (the plant's state vector, the FMU state) takes its size from here.
    pub const LEN: usize = 4;
    /// Each entry of [`Self::to_array`]: the one list of the leg's states that the messages,
    /// the FMUs' state variables and the integrator's error scales read.
    pub const TABLE: [LegStateSpec; Self::LEN] = {
        use SiUnit::*;
        [
            LegStateSpec { name: "spool position x_v", fmi_name: "x_v", unit: Metre, rate_unit: MetrePerSecond, error_scale: ErrorScale::SpoolStroke },
            LegStateSpec { name: "spool velocity", fmi_name: "v_v", unit: MetrePerSecond, rate_unit: MetrePerSecondSquared, error_scale: ErrorScale::SpoolSpeed },
            LegStateSpec { name: "pressure pA", fmi_name: "pA", unit: Pascal, rate_unit: PascalPerSecond, error_scale: ErrorScale::Supply },
            LegStateSpec { name: "pressure pB", fmi_name: "pB", unit: Pascal, rate_unit: PascalPerSecond, error_scale: ErrorScale::Supply },
        ]
    };
    /// What each entry of [`Self::to_array`] is (for messages), from [`Self::TABLE`].
    pub const NAMES: [&'static str; Self::LEN] = {
        let mut names = [""; Self::LEN];
        let mut k = 0;
        while k < Self::LEN {
            names[k] = Self::TABLE[k].name;
            k += 1;
        }
        names
    };

    /// Each state's [`LegStateSpec::error_scale`] for `valve`, from [`Self::TABLE`].
    #[inline]
    pub fn error_scales(valve: &ServoValve) -> Self {
        Self::from_array(std::array::from_fn(|k| Self::TABLE[k].error_scale.of(valve)))
    }

    /// `[x_v, ẋ_v, p_A, p_B]`, for integrators that work on flat arrays.
    pub fn to_array(self) -> [f64; Self::LEN] {
        [self.x_v, self.v_v, self.p_a, self.p_b]
    }

    /// Inverse of [`Self::to_array`].
    pub fn from_array(a: [f64; Self::LEN]) -> Self {
        let [x_v, v_v, p_a, p_b] = a;
        Self { x_v, v_v, p_a, p_b }
    }
}

/// One of a leg's states ([`LegState::TABLE`]): its name in messages and in the FMUs
/// (`state.leg[i].<fmi_name>`), its SI unit and its rate's, and the integrator's error
/// scale for it (an error of `tolerance · scale` is acceptable per step).
#[derive(Clone, Copy, Debug)]
pub struct LegStateSpec {
    pub name: &'static str,
    pub fmi_name: &'static str,
    pub unit: SiUnit,
    pub rate_unit: SiUnit,
    pub error_scale: ErrorScale,
}

/// A leg state's error scale, named rather than a function: the integrator reads the
/// table once per step, and a match on a constant folds into the step where a call
/// through a function pointer stays a call.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ErrorScale {
    /// The spool's stroke `x_v,max`.
    SpoolStroke,
    /// The spool's speed at its bandwidth, `ω_v x_v,max`.
    SpoolSpeed,
    /// The supply pressure `p_s` (at least 1 bar).
    Supply,
}

impl ErrorScale {
    #[inline]
    pub fn of(self, valve: &ServoValve) -> f64 {
        match self {
            ErrorScale::SpoolStroke => valve.xv_max,
            ErrorScale::SpoolSpeed => valve.xv_max * valve.omega,
            ErrorScale::Supply => valve.p_s.max(1e5),
        }
    }
}

/// Everything one right-hand-side evaluation of a leg yields.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LegRates {
    /// Time derivative of the leg's [`LegState`].
    pub d_state: LegState,
    /// Actuator force along the leg (N), eq (18): `A1 p_A − A2 p_B − F_f(ẋ) + F_stop(x, ẋ)`.
    pub force: f64,
    /// Orifice flow into chamber A (m³/s).
    pub q_a: f64,
    /// Orifice flow into chamber B (m³/s).
    pub q_b: f64,
}

/// One leg: servo valve, cylinder with its two chambers, friction. Built from validated
/// parameters, so evaluation needs no checks; cheap to copy.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LegModel {
    pub valve: ServoValve,
    pub cylinder: Cylinder,
    pub friction: Friction,
}

impl LegModel {
    pub fn new(params: &HydraulicParams) -> Result<Self, HydraulicParamError> {
        params.validate()?;
        Ok(Self {
            valve: ServoValve::new(params),
            cylinder: Cylinder::new(params),
            friction: Friction::new(params),
        })
    }

    /// Time derivative of the leg state and the actuator force, for valve command `u` (V),
    /// piston position `x` (m, 0 = retracted end) and velocity `x_dot` (m/s).
    pub fn evaluate(&self, s: &LegState, u: f64, x: f64, x_dot: f64) -> LegRates {
        let (rate, force, (q_a, q_b)) = self.evaluate_in(s.to_array(), u, x, x_dot);
        LegRates { d_state: LegState::from_array(rate), force, q_a, q_b }
    }

    /// [`Self::evaluate`] in any [`Scalar`]: the leg-state rate `[ẋ_v, ẍ_v, ṗ_A, ṗ_B]`,
    /// the actuator force and the orifice flows `(Q_A, Q_B)`, from the leg state
    /// `[x_v, ẋ_v, p_A, p_B]`. In dual numbers it gives their exact derivatives with
    /// respect to whatever the inputs were seeded with (at a branch point, the branch's).
    #[inline]
    pub fn evaluate_in<T: Scalar>(&self, s: [T; LegState::LEN], u: T, x: T, x_dot: T) -> ([T; LegState::LEN], T, (T, T)) {
        let [x_v, v_v, p_a, p_b] = s;
        let a_v = self.valve.spool_acceleration(u, x_v, v_v);
        let (q_a, q_b) = self.valve.flows(x_v, p_a, p_b);
        let (dp_a, dp_b) = self.cylinder.pressure_rates(q_a, q_b, p_a, p_b, x, x_dot);
        let force = self.actuator_force_in(p_a, p_b, x, x_dot);
        ([v_v, a_v, dp_a, dp_b], force, (q_a, q_b))
    }

    /// Time derivative of the leg state only.
    #[cfg(test)]
    pub fn derivative(&self, s: &LegState, u: f64, x: f64, x_dot: f64) -> LegState {
        self.evaluate(s, u, x, x_dot).d_state
    }

    /// Actuator force (18): `A1 p_A − A2 p_B − F_f(ẋ) + F_stop(x, ẋ)` (N).
    pub fn actuator_force(&self, s: &LegState, x: f64, x_dot: f64) -> f64 {
        self.actuator_force_in(s.p_a, s.p_b, x, x_dot)
    }

    /// [`Self::actuator_force`] in any [`Scalar`].
    #[inline]
    pub fn actuator_force_in<T: Scalar>(&self, p_a: T, p_b: T, x: T, x_dot: T) -> T {
        self.cylinder.pressure_force(p_a, p_b) - self.friction.force(x_dot) + self.cylinder.stop_force(x, x_dot)
    }

    /// The state at rest, valve centred, that this model itself settles in while
    /// holding `force` (N): the cross-piston leak vanishes only at `p_A = p_B`, so
    /// `p_A = p_B = force / (A1 − A2)`. It exists when nothing leaks to the drain
    /// (`C_ep = 0`) and that pressure lies above the cavitation band and below supply;
    /// otherwise `None` (use [`LegModel::holding_state`]). Starting here, an
    /// uncommanded plant stays put instead of creeping at the leak rate.
    pub fn equilibrium_holding_state(&self, force: f64) -> Option<LegState> {
        let c = &self.cylinder;
        let p = force / (c.a1 - c.a2);
        let feasible = c.c_ep == 0.0 && c.a1 > c.a2 && p >= c.p_cav + c.cavitation_band && p <= self.valve.p_s;
        feasible.then_some(LegState { x_v: 0.0, v_v: 0.0, p_a: p, p_b: p })
    }

    /// A state at rest that holds `force` (N) with the valve centred. A real "critically
    /// centred" valve leaks a little across all four lands at null, which pulls both
    /// chambers towards `(p_s + p_t)/2`; so the pressures are the ones nearest to that
    /// mid pressure (least squares) with `A1 p_A − A2 p_B = force`, limited to `[p_t, p_s]`.
    pub fn holding_state(&self, force: f64) -> LegState {
        let c = &self.cylinder;
        let (p_s, p_t) = (self.valve.p_s, self.valve.p_t);
        let mid = 0.5 * (p_s + p_t);
        // p_A = mid + A1 λ, p_B = mid − A2 λ (the normal of the constraint line).
        let lambda = (force - (c.a1 - c.a2) * mid) / (c.a1 * c.a1 + c.a2 * c.a2);
        let p_a = (mid + c.a1 * lambda).max(p_t).min(p_s);
        let p_b = (mid - c.a2 * lambda).max(p_t).min(p_s);
        LegState { x_v: 0.0, v_v: 0.0, p_a, p_b }
    }

    /// Upper bound of the fastest rate (1/s) of the leg's own dynamics: an explicit
    /// Runge–Kutta sub-step is stable only while `dt · rate` stays below ≈ 3.3
    /// (Dormand–Prince 5(4), the hydraulic integrator; ≈ 2.5 for Bogacki–Shampine 3(2))
    /// on the real axis. It is the largest of the
    /// pressure eigenvalue at zero land drop and full opening at the smaller dead volume
    /// (`E/V_0 · 1.25 C_d w x_v,max √(2/ρ) / √p_tr`), the relief valve, and the spool
    /// limit spring. (The cavitation barrier adds `2 E/(V band) · |A ẋ|` when a chamber
    /// cavitates near its end; that mode is a pure decay towards `p_cav`.) Returned with
    /// which parameters set it (for messages).
    pub fn stiffest_mode(&self) -> (f64, &'static str) {
        let c = &self.cylinder;
        let e_over_v = c.bulk_modulus / c.v_0a.min(c.v_0b);
        let orifice = e_over_v * 1.25 * self.valve.flow_gain * self.valve.xv_max / self.valve.p_transition.sqrt();
        let relief = e_over_v * c.relief_gain;
        let orifice_mode = if c.v_0a <= c.v_0b {
            "the orifice at zero land drop on the dead volume V_0A (E, C_d, w, xv_max, p_transition)"
        } else {
            "the orifice at zero land drop on the dead volume V_0B (E, C_d, w, xv_max, p_transition)"
        };
        let modes = [
            (orifice, orifice_mode),
            (relief, "the port relief valve on the smaller dead volume (relief_gain, E, V_0A/V_0B)"),
            (self.valve.omega_stop, "the spool's limit spring (omega_spool_stop)"),
        ];
        modes.into_iter().fold((0.0, ""), |best, m| if m.0 > best.0 { m } else { best })
    }
}

#[cfg(test)]
mod tests;
#[cfg(test)]
mod derivative_tests;
