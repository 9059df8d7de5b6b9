//! `StewartPlatform`: the plant FMU, 13-body mechanics + six valve-controlled
//! unsymmetrical cylinders (MODEL.md sections 1–3, 5; INTERFACE.md).

use nalgebra::Vector6;
use serde::{Deserialize, Serialize};

use crate::fmi::units;
use crate::fmi::variables::IntegerVar;
use crate::fmi::{ContinuousStates, Declarations, DefaultExperiment, Logger, Model, ModelError, ModelInfo, RealArray, RealVar, Spec, Values};
use crate::physics::hydraulics::{GaussianNoise, HydraulicParams};
use crate::physics::mechanics::{Geometry, MassProperties, PoseState};

use super::parameters::{self, hydraulic_error, mechanics_error, parameter_error, plant_hydraulics, largest_leg_force, GeometryIo, HydraulicIo, MassIo, HYDRAULIC};
use crate::physics::plant::integrator::{self, Settings, Stepper};
use crate::physics::hydraulics::LegState;
use crate::physics::plant::{self, component_name, Actuation, Flat, Inputs, Observation, Plant, PlantError, PlantParamError, PlantParams, PlantState, N_LEGS, N_STATE, RIGID};

const DOF: [&str; 6] = ["x", "y", "z", "roll", "pitch", "yaw"];

pub struct Io {
    u: RealArray,
    force_cmd: RealArray,
    wrench_ext: RealArray,
    length: RealArray,
    length_dot: RealArray,
    p_a: RealArray,
    p_b: RealArray,
    force: RealArray,
    spool: RealArray,
    pose: RealArray,
    pose_dot: RealArray,
    actuation: IntegerVar,
    // Geometry.
    geometry: GeometryIo,
    mass: MassIo,
    hydraulic: HydraulicIo,
    pose_start: RealArray,
    sigma_length: RealVar,
    sigma_pressure: RealVar,
    noise_seed: IntegerVar,
    tolerance: RealVar,
    macro_step: RealVar,
    max_rhs_per_ms: IntegerVar,
    integrator: IntegerVar,
    h_fixed: RealVar,
    /// The 37 states and their derivatives (Model Exchange; read-only in CS).
    continuous: ContinuousStates,
}

/// Name, unit, rate unit and nominal size of each of the plant's continuous states: the
/// one place that reads the plant's flat state layout (`physics::plant`: pose,
/// twist, each leg's states as `LegState::TABLE` names them) for the FMI table. Nominals are the integrator's
/// error scales at the default parameters (1 m, 1, 1 m/s, 1 rad/s, x_v,max,
/// ω_v x_v,max, p_s).
fn state_layout() -> Vec<(String, units::Unit, units::Unit, f64)> {
    use units::*;
    let nominal = integrator::scales(&Plant::new(&PlantParams::default()).expect("the default plant is valid"));
    (0..N_STATE)
        .map(|k| {
            let (name, unit, rate) = if plant::POSE.contains(&k) && !plant::QUATERNION.contains(&k) {
                (format!("position[{}]", k - plant::POSE.start + 1), M, M_PER_S)
            } else if plant::QUATERNION.contains(&k) {
                (format!("quaternion[{}]", k - plant::QUATERNION.start + 1), ONE, PER_S)
            } else if k < plant::TWIST.start + 3 {
                (format!("velocity[{}]", k - plant::TWIST.start + 1), M_PER_S, M_PER_S2)
            } else if plant::TWIST.contains(&k) {
                (format!("omega[{}]", k - plant::TWIST.start - 2), RAD_PER_S, RAD_PER_S2)
            } else {
                let (leg, j) = ((k - plant::LEGS.start) / LegState::LEN + 1, (k - plant::LEGS.start) % LegState::LEN);
                let spec = LegState::TABLE[j];
                (format!("leg[{leg}].{}", spec.fmi_name), parameters::unit(spec.unit), parameters::unit(spec.rate_unit))
            };
            (format!("state.{name}"), unit, rate, nominal[k])
        })
        .collect()
}

/// Declare the continuous states and, after them, their derivatives `der(…)`. The start
/// state reads the inputs `held` (the load it holds), the derivatives every input.
fn declare_continuous_states(d: &mut Declarations, held: &[RealArray], inputs: &[RealArray]) -> ContinuousStates {
    let layout = state_layout();
    let block = |vars: Vec<RealVar>| RealArray { first_slot: vars[0].slot, first_value_reference: vars[0].value_reference, len: vars.len() };
    let states: Vec<RealVar> = layout
        .iter()
        .enumerate()
        .map(|(k, (name, unit, _, nominal))| {
            let text = format!("Continuous state: {} (Model Exchange; in CS the state after the last step)", component_name(k));
            d.real(name, Spec::local().unit(*unit).nominal(*nominal).initial_depends_on(held).describe(text))
        })
        .collect();
    let derivatives: Vec<RealVar> = layout
        .iter()
        .zip(&states)
        .enumerate()
        .map(|(k, ((name, _, rate, _), state))| {
            let text = format!("Time derivative of {} (in CS: the integrator's last stage)", component_name(k));
            d.real(&format!("der({name})"), Spec::local().unit(*rate).derivative_of(*state).initial_depends_on(inputs).describe(text))
        })
        .collect();
    ContinuousStates { states: block(states), derivatives: block(derivatives) }
}

/// Plain-number copy of the parameters: serializable, rebuilds the [`Plant`].
#[derive(Clone, Debug, Serialize, Deserialize)]
struct Config {
    /// In `Geometry::values`' order.
    geometry: [f64; Geometry::COUNT],
    /// In `MassProperties::TABLE`'s order.
    mass: [f64; MassProperties::COUNT],
    hydraulics: HydraulicParams,
}

impl Config {
    fn params(&self) -> PlantParams {
        PlantParams {
            geometry: Geometry::from_values(&self.geometry),
            mass: MassProperties::from_values(&self.mass),
            hydraulics: self.hydraulics,
        }
    }

    /// The plant, or the refused parameter in the form every FMU uses.
    fn plant(&self) -> Result<Plant, ModelError> {
        Plant::new(&self.params()).map_err(|e| match e {
            PlantParamError::Hydraulics(e) => hydraulic_error(e),
            PlantParamError::Mechanics(e) => mechanics_error(e),
            PlantParamError::Combination(why) => ModelError::error(why),
        })
    }
}

/// The FMU's internal state: the plant's states, the integrator's step proposal, the
/// sensor-noise generators and which legs have already hit an end stop.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct StewartPlatform {
    config: Config,
    #[serde(skip)]
    plant: Option<Plant>,
    actuation: Actuation,
    settings: Settings,
    /// The plant's flat state in two parts, for serde (which derives arrays of at most
    /// 32): pose and twist ([`plant::RIGID`]) and the legs (serialized as the same flat
    /// numbers: a [`LegState`] is its fields in order).
    rigid: [f64; RIGID.end - RIGID.start],
    legs: [LegState; N_LEGS],
    stepper: Stepper,
    length_noise: GaussianNoise,
    pressure_noise: GaussianNoise,
    end_stop_warned: [bool; 6],
}

impl StewartPlatform {
    fn flat(&self) -> Flat {
        let mut y = [0.0; N_STATE];
        y[RIGID].copy_from_slice(&self.rigid);
        for (i, leg) in self.legs.iter().enumerate() {
            plant::set_leg_state(&mut y, i, leg);
        }
        y
    }

    fn store(&mut self, y: &Flat) {
        self.rigid.copy_from_slice(&y[RIGID]);
        self.legs = std::array::from_fn(|i| plant::leg_state(y, i));
    }

    /// Builds the plant from the parameters unless it is there (it is not after an FMU
    /// state was deserialized: only parameters are stored).
    fn ensure_plant(&mut self) -> Result<(), ModelError> {
        if self.plant.is_none() {
            self.plant = Some(self.config.plant()?);
        }
        Ok(())
    }

    /// A copy of the plant (for a step, [`Self::ensure_plant`] and a reference to the
    /// field save copying its ≈ 1 kB).
    fn plant(&mut self) -> Result<Plant, ModelError> {
        self.ensure_plant()?;
        Ok(self.plant.expect("built above"))
    }

    fn inputs(&self, io: &Io, values: &Values) -> Inputs {
        Inputs {
            u: values.array(io.u),
            force_cmd: values.array(io.force_cmd),
            wrench: Vector6::from(values.array(io.wrench_ext)),
            actuation: self.actuation,
        }
    }

    /// The outputs at state `y` (`s`, observed as `obs`), checked, with the sensor noise
    /// drawn from copies of the generators: computed without changing anything, so a
    /// step that fails here has written nothing ([`Self::write`] stores them). Refuses to
    /// output NaN.
    fn outputs(&self, plant: &Plant, y: &Flat, s: &PlantState, inputs: &Inputs, obs: &Observation) -> Result<Outputs, ModelError> {
        let (pose, pose_dot) = s.pose.pose_and_rate(&s.twist).map_err(|e| ModelError::discard(format!("pose_dot: {e}")))?;
        let xv_max = plant.leg.valve.xv_max;
        let (mut length_noise, mut pressure_noise) = (self.length_noise.clone(), self.pressure_noise.clone());
        let mut length = [0.0; 6];
        let mut p_a = [0.0; 6];
        let mut p_b = [0.0; 6];
        let mut spool = [0.0; 6];
        for (i, leg) in s.legs.iter().enumerate() {
            length[i] = sensed(&mut length_noise, obs.lengths[i]);
            p_a[i] = sensed(&mut pressure_noise, leg.p_a);
            p_b[i] = sensed(&mut pressure_noise, leg.p_b);
            spool[i] = leg.x_v / xv_max;
        }
        let all: [(&str, &[f64]); 8] = [
            ("length", &length),
            ("length_dot", &obs.length_rates),
            ("pA", &p_a),
            ("pB", &p_b),
            ("force", &obs.forces),
            ("spool", &spool),
            ("pose", pose.as_slice()),
            ("pose_dot", pose_dot.as_slice()),
        ];
        for (name, v) in all {
            if let Some(k) = v.iter().position(|x| !x.is_finite()) {
                return Err(ModelError::error(format!("output {name}[{}] is not finite", k + 1)));
            }
        }
        // The derivative the integrator ended its last step with (its 13-body terms held
        // over the macro step), or, before any step, a full evaluation.
        let rate = if same_state(&self.stepper.last.state, y) {
            None
        } else {
            Some(plant.derivative(y, inputs, None).map_err(|e| ModelError::error(format!("derivatives: {e}")))?)
        };
        Ok(Outputs { length, length_dot: obs.length_rates, p_a, p_b, force: obs.forces, spool, pose, pose_dot, rate, length_noise, pressure_noise })
    }

    /// Stores outputs made by [`Self::outputs`] at the model's current state: into the
    /// variables, and their noise generators, advanced, into the model. Cannot fail.
    fn write(&mut self, io: &Io, values: &mut Values, out: &Outputs) {
        values.set_array(io.length, &out.length);
        values.set_array(io.length_dot, &out.length_dot);
        values.set_array(io.p_a, &out.p_a);
        values.set_array(io.p_b, &out.p_b);
        values.set_array(io.force, &out.force);
        values.set_array(io.spool, &out.spool);
        values.set_array(io.pose, out.pose.as_slice());
        values.set_array(io.pose_dot, out.pose_dot.as_slice());
        values.set_array(io.continuous.states, &self.flat());
        values.set_array(io.continuous.derivatives, out.rate.as_ref().unwrap_or(&self.stepper.last.rate));
        self.length_noise = out.length_noise.clone();
        self.pressure_noise = out.pressure_noise.clone();
    }

    /// The outputs at the model's current state, observed here, into the variables
    /// (initialization, Model Exchange); on failure nothing is written.
    fn write_outputs(&mut self, plant: &Plant, io: &Io, values: &mut Values, inputs: &Inputs) -> Result<(), ModelError> {
        let y = self.flat();
        let outputs = |e: PlantError| ModelError::error(format!("outputs: {e}"));
        let s = PlantState::from_flat(&y).map_err(outputs)?;
        let obs = plant.observe(&y, inputs).map_err(outputs)?;
        let out = self.outputs(plant, &y, &s, inputs, &obs)?;
        self.write(io, values, &out);
        Ok(())
    }

    /// Advances `y` over one communication step, macro step by macro step (the grid
    /// `advance` would use), so that an end stop is noticed within one macro step of the
    /// contact ([`warn_at_end_stops`], into `warned`); returns the final state read and
    /// observed. Changes nothing but its arguments (on failure the caller puts `stepper`
    /// back: see `do_step` below).
    #[allow(clippy::too_many_arguments)]
    fn advance_watching_end_stops(
        plant: &Plant,
        settings: &Settings,
        stepper: &mut Stepper,
        y: &mut Flat,
        warned: &mut [bool; 6],
        inputs: &Inputs,
        time: f64,
        step: f64,
        log: &Logger,
    ) -> Result<(PlantState, Observation), ModelError> {
        let n = integrator::macro_steps(step, settings.macro_step);
        let h = step / n as f64;
        let mut observed = None;
        for k in 0..n {
            integrator::advance(plant, y, inputs, h, settings, stepper)
                .map_err(|e| ModelError::discard(format!("at t = {:.6} s: {e}", time + k as f64 * h)))?;
            let s = PlantState::from_flat(y).map_err(|e| ModelError::discard(e.to_string()))?;
            let obs = plant.observe_reusing(y, inputs, &stepper.last).map_err(|e| ModelError::discard(e.to_string()))?;
            warn_at_end_stops(plant, &obs, warned, time + (k + 1) as f64 * h, log);
            observed = Some((s, obs));
        }
        Ok(observed.expect("a communication step has at least one macro step"))
    }
}

/// What a step writes into the variables, computed and checked before any of it is
/// written ([`StewartPlatform::outputs`]).
struct Outputs {
    length: [f64; 6],
    length_dot: [f64; 6],
    p_a: [f64; 6],
    p_b: [f64; 6],
    force: [f64; 6],
    spool: [f64; 6],
    pose: Vector6<f64>,
    pose_dot: Vector6<f64>,
    /// The state derivative; `None`: the integrator's kept last stage (`stepper.last`).
    rate: Option<Flat>,
    /// The generators after this step's draws.
    length_noise: GaussianNoise,
    pressure_noise: GaussianNoise,
}

/// `a == b`, without stopping at the first difference: a branch-free pass the compiler
/// vectorizes (a few dozen instructions instead of ≈ 190); the answer is the same.
fn same_state(a: &Flat, b: &Flat) -> bool {
    a.iter().zip(b).fold(true, |same, (x, y)| same & (x == y))
}

/// `value` as the sensor reads it. An ideal sensor (σ = 0) reads `value` and leaves its
/// generator where it is: each generator serves one σ, fixed at initialization, so with
/// σ = 0 no draw of it is ever seen (`value + 0·z` is `value`, up to the sign of a
/// zero), and skipping the draws (a logarithm and a sine-cosine per pair) is a third of
/// the outputs' cost.
fn sensed(noise: &mut GaussianNoise, value: f64) -> f64 {
    if noise.sigma() == 0.0 { value } else { noise.measure(value) }
}

/// Warn once per leg the first time its piston leaves `[0, S]` (`warned`: the legs that
/// have). The legs that reach a stop in the same macro step share one message (one call of
/// the host's logger, clauses joined by "; "), rendered by integer arithmetic
/// ([`push_fixed`]): the warning is logged inside the `doStep` that returns fmi2Warning,
/// and in the real-time mode that step must not cost much more than any other.
fn warn_at_end_stops(plant: &Plant, obs: &Observation, warned: &mut [bool; 6], time: f64, log: &Logger) {
    let stroke = plant.leg.cylinder.stroke;
    let mut message: Option<String> = None;
    for i in 0..6 {
        let x = obs.pistons[i];
        if !warned[i] && !(0.0..=stroke).contains(&x) {
            warned[i] = true;
            let text = message.get_or_insert_with(|| String::with_capacity(6 * 100));
            if !text.is_empty() {
                text.push_str("; ");
            }
            text.push_str("leg ");
            text.push(char::from(b'1' + i as u8));
            text.push_str(if x < 0.0 { " reached its retracted end stop at t = " } else { " reached its extended end stop at t = " });
            push_fixed(text, time, 4);
            text.push_str(" s (piston at ");
            push_fixed(text, x, 5);
            text.push_str(" m, stroke ");
            push_fixed(text, stroke, 9);
            let trimmed = text.trim_end_matches('0').trim_end_matches('.').len();
            text.truncate(trimmed);
            text.push_str(" m)");
        }
    }
    if let Some(text) = message {
        log.warning(&text);
    }
}

/// `x` with `decimals` digits after the point, as `format!("{x:.decimals$}")` writes it
/// (up to the rounding of `x · 10^decimals` at an exact tie), without the float
/// formatting machinery (Grisu with a Dragon fallback: thousands of instructions, cold in
/// the one step that warns); non-finite and huge values take that machinery.
fn push_fixed(text: &mut String, x: f64, decimals: u32) {
    let scale = 10u64.pow(decimals);
    if !(x.abs() < 1e18 / scale as f64) {
        text.push_str(&format!("{x:.*}", decimals as usize));
        return;
    }
    let n = (x.abs() * scale as f64).round() as u64;
    if x.is_sign_negative() {
        text.push('-');
    }
    push_digits(text, n / scale, 1);
    if decimals > 0 {
        text.push('.');
        push_digits(text, n % scale, decimals as usize);
    }
}

/// The decimal digits of `n`, zero-padded to `width`.
fn push_digits(text: &mut String, mut n: u64, width: usize) {
    let mut digits = [b'0'; 20];
    let mut start = digits.len();
    while n > 0 || digits.len() - start < width {
        start -= 1;
        digits[start] = b'0' + (n % 10) as u8;
        n /= 10;
    }
    for &d in &digits[start..] {
        text.push(char::from(d));
    }
}

impl Model for StewartPlatform {
    type Io = Io;

    const ATOMIC_DO_STEP: bool = true;

    /// The plant's own FMU-state layout (the integrator's settings and what it holds
    /// between steps). 1: sub-steps held after a rejection, macro steps kept with the stiff
    /// pair, the linearly implicit method (ROS34PW2) it may switch to. 2: the real-time
    /// mode's fixed step. Bump it when a serialized field of the plant changes.
    const STATE_VERSION: u16 = 2;

    const INFO: ModelInfo = ModelInfo {
        model_identifier: "StewartPlatform",
        description: "Hydraulic 6-DOF Stewart platform: 13-body mechanics and six valve-controlled unsymmetrical cylinders",
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 2.0, step_size: 1e-3 },
        equations_html: r#"<p>State: platform pose (COM position, unit quaternion), twist (ċ, ω), and per leg
spool position and velocity and both chamber pressures. Piston position
<code>x_i = l_i − (l0 − stroke/2)</code>, velocity <code>ẋ_i = J_l,i q̄̇</code>.</p>
<pre>M(q) q̄̈ + C(q, q̄̇) q̄̇ − G(q) = J_lᵀ F + wrench_ext
ẍ_v = ω_v² (k_0 u_sat − x_v) − 2 ζ_v ω_v ẋ_v
ṗ_A = E/V_A (Q_A − A1 ẋ − C_ip (p_A − p_B) − C_ep p_A),  V_A = V_0A + A1 x
ṗ_B = E/V_B (Q_B + A2 ẋ + C_ip (p_A − p_B) − C_ep p_B),  V_B = V_0B + A2 (stroke − x)
F = A1 p_A − A2 p_B − F_f(ẋ) + F_stop(x, ẋ)           (actuation = 0)
F = force_cmd + F_stop(x, ẋ)                           (actuation = 1)</pre>
<p>Orifice flows of a critically centred four-way valve with a regularized root, smooth
Stribeck friction, cushioned end stops, cavitation barrier (the bulk modulus falls to 0 at p_cav) and port relief
valves (above p_s + relief_margin). Integrated inside each communication step by an error-controlled
Dormand–Prince 5(4) with the 13-body terms refreshed every <code>macro_step</code>
(any communication step works). Real-time mode: <code>integrator = 1</code> integrates with
the L-stable Rosenbrock-W method ROS34PW2 at fixed steps <code>h_fixed</code> (default 0.5 ms),
a constant cost per step (4 right-hand sides) and no rejection, for hardware-in-the-loop
rigs; against the adaptive mode it keeps leg lengths within 10 µm and pressures within 1 % of p_s in closed loop and smooth motion, not where a leg hits its end stop at speed (0.1–1 mm: take a shorter h_fixed there; docs/PERFORMANCE.md). Starts at rest at <code>pose_start</code> with chamber
pressures that hold it there. Outputs length, pA, pB are sensor values (seeded Gaussian
noise if its standard deviation is set).</p>"#,
    };

    fn declare(d: &mut Declarations) -> Io {
        use units::*;
        let p = |v: f64, unit: Unit, min: f64, max: f64, text: &str| Spec::parameter(v).unit(unit).range(min, max).describe(text);
        // Input ranges: what the model can mean, so a master gets a refusal with a reason
        // (not a silent saturation) for a value no parameter set makes physical. A valve
        // command up to the largest `u_max` accepted (the model saturates at the actual
        // `u_max`); a leg force up to the largest A1 p_s; an external wrench up to ten
        // such leg forces, its torques at the largest joint radius (100 m).
        let u_limit = HYDRAULIC.u_max.max;
        let force_limit = largest_leg_force();
        let u = d.real_array("u", 6, |k| {
            Spec::input(0.0)
                .unit(V)
                .range(-u_limit, u_limit)
                .describe(format!("Servo-valve command, leg {} (saturates at ±u_max)", k + 1))
        });
        let force_cmd = d.real_array("force_cmd", 6, |k| {
            Spec::input(0.0)
                .unit(N)
                .range(-force_limit, force_limit)
                .describe(format!("Actuator force along leg {}, used when actuation = 1", k + 1))
        });
        let wrench_ext = d.real_array("wrench_ext", 6, |k| {
            let what = ["force x", "force y", "force z", "torque x", "torque y", "torque z"][k];
            let limit = 10.0 * force_limit * if k < 3 { 1.0 } else { 100.0 };
            Spec::input(0.0)
                .unit(wrench(k))
                .range(-limit, limit)
                .describe(format!("External {what} on the platform at its COM, in L"))
        });
        // No output follows an input within a step, but the start state holds the load
        // (wrench_ext) and, in force mode, the force outputs are force_cmd.
        let at_init = [force_cmd, wrench_ext];
        let output = move || Spec::output().initial_depends_on(&at_init);
        let out = |text: &'static str, unit: fn(usize) -> Unit| {
            move |k: usize| output().unit(unit(k)).describe(format!("{text}, leg {}", k + 1))
        };
        Io {
            u,
            force_cmd,
            wrench_ext,
            length: d.real_array("length", 6, out("Joint-to-joint leg length (LVDT sensor value)", |_| M)),
            length_dot: d.real_array("length_dot", 6, out("Leg length rate", |_| M_PER_S)),
            p_a: d.real_array("pA", 6, out("Cap-side chamber pressure (sensor value)", |_| PA)),
            p_b: d.real_array("pB", 6, out("Rod-side chamber pressure (sensor value)", |_| PA)),
            force: d.real_array("force", 6, out("Actuator force along the leg (positive pushes the platform away)", |_| N)),
            spool: d.real_array("spool", 6, out("Spool position / xv_max", |_| ONE)),
            pose: d.real_array("pose", 6, |k| output().unit(pose(k)).describe(format!("True platform pose, {}", DOF[k]))),
            pose_dot: d.real_array("pose_dot", 6, |k| {
                output().unit(pose_rate(k)).describe(format!("True platform pose rate, {}", DOF[k]))
            }),
            actuation: d.integer(
                "actuation",
                Spec::parameter(0.0).range(0.0, 1.0).describe("0: hydraulic (valves drive the legs); 1: force_cmd drives the mechanics directly, bypassing hydraulics and friction"),
            ),
            geometry: GeometryIo::declare(d),
            mass: MassIo::declare(d),
            hydraulic: HydraulicIo::declare(d, &plant_hydraulics(), ""),
            pose_start: d.real_array("pose_start", 6, |k| {
                let limit = if k < 3 { 10.0 } else { std::f64::consts::PI };
                p(0.0, pose(k), -limit, limit, &format!("Initial pose (at rest, statically held), {}", DOF[k]))
            }),
            sigma_length: d.real("sigma_length", p(0.0, M, 0.0, 1e-2, "Standard deviation of the length sensor noise (0: ideal)")),
            sigma_pressure: d.real("sigma_pressure", p(0.0, PA, 0.0, 1e6, "Standard deviation of the pressure sensor noise (0: ideal)")),
            noise_seed: d.integer(
                "noise_seed",
                Spec::parameter(1.0).range(0.0, i32::MAX as f64).describe("Seed of the sensor noise: same seed, same noise"),
            ),
            tolerance: d.real(
                "tolerance",
                p(integrator::DEFAULT_TOLERANCE, ONE, 1e-12, 1e-2, "Integrator local error tolerance, relative to 1 m, 1 m/s, xv_max, p_s (1e-6 meets 1 µm / 0.1 % on the roll test with margins ≈ 17× / 16×)"),
            ),
            macro_step: d.real(
                "macro_step",
                p(1e-3, S, 1e-5, 1e-2, "Longest interval over which the 13-body mass matrix, Coriolis and gravity terms are held (hydraulic mode)"),
            ),
            max_rhs_per_ms: d.integer(
                "max_rhs_per_ms",
                Spec::parameter(integrator::DEFAULT_MAX_RHS_PER_MS as f64).range(100.0, i32::MAX as f64).describe("Work budget of {fmi}DoStep: right-hand-side evaluations per ms of communication step (the project's scenarios need 4-20, the valves slammed into the end stops 5.7); past it the step is discarded with a message naming what limited it"),
            ),
            integrator: d.integer(
                "integrator",
                Spec::parameter(0.0).range(0.0, 1.0).describe("0: adaptive (error-controlled, fastest on average, cost varies with the motion); 1: fixed, the real-time mode (ROS34PW2 at fixed steps h_fixed, no rejection: 4 right-hand sides per step whatever the motion; tolerance and max_rhs_per_ms then do not apply; accuracy in docs/PERFORMANCE.md)"),
            ),
            h_fixed: d.real(
                "h_fixed",
                p(integrator::DEFAULT_FIXED_STEP, S, 1e-5, 1e-2, "Step of the real-time mode (integrator = 1), default 0.5 ms (8 right-hand sides per ms); each macro_step is split into ceil(macro_step / h_fixed) equal steps, so steps longer than macro_step or the communication step are shortened to them"),
            ),
            // Last, so that every variable before keeps its value reference.
            continuous: declare_continuous_states(d, &at_init, &[u, force_cmd, wrench_ext]),
        }
    }

    fn initialize(io: &Io, values: &mut Values, _start_time: f64, log: &Logger) -> Result<Self, ModelError> {
        let v = |r: RealVar| values.get(r);
        let geometry = io.geometry.values(values);
        let stroke = geometry[6];
        let hydraulics = io.hydraulic.read(values, stroke);
        let config = Config {
            geometry,
            mass: io.mass.values(values),
            hydraulics,
        };
        let plant = config.plant()?;
        let actuation = match values.integer(io.actuation) {
            0 => Actuation::Hydraulic,
            1 => Actuation::Force,
            other => return Err(parameter_error("actuation", other.into(), "it must be 0 (hydraulic) or 1 (force)")),
        };
        let pose_start = Vector6::from(values.array(io.pose_start));
        let start = PoseState::from_pose(&pose_start).map_err(|e| ModelError::error(format!("pose_start: {e}")))?;
        let wrench = Vector6::from(values.array(io.wrench_ext));
        let held = plant
            .holding_state(&start, &wrench)
            .map_err(|e| ModelError::error(format!("pose_start cannot be held: {e}")))?;
        let seed = values.integer(io.noise_seed) as u64;
        let fixed_step = match values.integer(io.integrator) {
            0 => None,
            1 => Some(v(io.h_fixed)),
            other => return Err(parameter_error("integrator", other.into(), "it must be 0 (adaptive) or 1 (fixed, real-time)")),
        };
        let settings = Settings {
            tolerance: v(io.tolerance),
            macro_step: v(io.macro_step),
            max_rhs_per_ms: values.integer(io.max_rhs_per_ms) as u64,
            fixed_step,
            ..Settings::default()
        };
        let mut model = StewartPlatform {
            config,
            plant: Some(plant),
            actuation,
            settings,
            rigid: [0.0; RIGID.end - RIGID.start],
            legs: [LegState::default(); N_LEGS],
            stepper: Stepper::default(),
            // Two independent streams, so switching one noise on leaves the other unchanged.
            length_noise: GaussianNoise::new(seed.wrapping_mul(2), v(io.sigma_length)),
            pressure_noise: GaussianNoise::new(seed.wrapping_mul(2).wrapping_add(1), v(io.sigma_pressure)),
            end_stop_warned: [false; 6],
        };
        model.store(&held.to_flat());
        let inputs = model.inputs(io, values);
        model.write_outputs(&plant, io, values, &inputs)?;
        let p_a: Vec<String> = held.legs.iter().map(|l| format!("{:.2}", l.p_a * 1e-5)).collect();
        log.event(&format!(
            "StewartPlatform initialized: {} actuation, base height H = {:.4} m, holding pA = [{}] bar",
            if actuation == Actuation::Hydraulic { "hydraulic" } else { "force" },
            plant.mechanics.joints.base_height,
            p_a.join(", ")
        ));
        Ok(model)
    }

    /// All or nothing ([`Model::ATOMIC_DO_STEP`]): the step advances a copy of the state
    /// and of the end-stop flags, draws the noise from copies of the generators, and
    /// only once nothing can fail any more stores them and writes the variables. The
    /// one part it changes in place is the integrator's `stepper` (≈ 1.3 kB, most of it
    /// the kept last stage), which a failure puts back from a copy: otherwise the next
    /// step would evaluate the stage the failed one overwrote and count one more
    /// right-hand side than the instance restored from before the failure.
    fn do_step(&mut self, io: &Io, values: &mut Values, time: f64, step: f64, log: &Logger) -> Result<(), ModelError> {
        self.ensure_plant()?;
        let inputs = self.inputs(io, values);
        let finite = |v: &[f64]| v.iter().position(|x| !x.is_finite());
        let not_finite = finite(&inputs.u)
            .or_else(|| finite(&inputs.force_cmd).map(|k| k + 6))
            .or_else(|| finite(inputs.wrench.as_slice()).map(|k| k + 12));
        if let Some(k) = not_finite {
            return Err(ModelError::discard(format!("input {k} (u, force_cmd, wrench_ext in order) is not finite")));
        }
        let stepper = self.stepper.clone();
        let mut y = self.flat();
        let mut warned = self.end_stop_warned;
        let plant = self.plant.as_ref().expect("built above");
        let attempt = Self::advance_watching_end_stops(plant, &self.settings, &mut self.stepper, &mut y, &mut warned, &inputs, time, step, log)
            .and_then(|(s, obs)| self.outputs(plant, &y, &s, &inputs, &obs));
        match attempt {
            Ok(out) => {
                self.store(&y);
                self.end_stop_warned = warned;
                self.write(io, values, &out);
                Ok(())
            }
            Err(e) => {
                self.stepper = stepper;
                Err(e)
            }
        }
    }

    // Model Exchange: the same 37 states the CS integrator advances, the exact
    // right-hand side (no held 13-body terms). No events: the end stops, the
    // cavitation barrier and the relief valves are smooth functions of the state.

    fn continuous_states(io: &Io) -> Option<ContinuousStates> {
        Some(io.continuous)
    }

    fn get_continuous_states(&self, x: &mut [f64]) {
        x.copy_from_slice(&self.flat());
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), ModelError> {
        let y: Flat = x.try_into().map_err(|_| ModelError::error(format!("{} states given, the plant has {N_STATE}", x.len())))?;
        // The states must describe a pose (a quaternion of non-zero norm).
        PlantState::from_flat(&y).map_err(|e| ModelError::error(format!("states: {e}")))?;
        self.store(&y);
        Ok(())
    }

    /// Sensor noise is sampled once per communication step in CS; a host's solver
    /// evaluates the outputs at points of its own choosing, where noise would be a
    /// discontinuity at every evaluation. So ME outputs are the noise-free values.
    fn start_model_exchange(&mut self, io: &Io, values: &mut Values, log: &Logger) -> Result<(), ModelError> {
        let (sigma_length, sigma_pressure) = (values.get(io.sigma_length), values.get(io.sigma_pressure));
        if sigma_length != 0.0 || sigma_pressure != 0.0 {
            log.warning(&format!(
                "Model Exchange: sensor noise (sigma_length = {sigma_length} m, sigma_pressure = {sigma_pressure} Pa) is \
                 not applied: it is sampled per communication step, which Model Exchange has not; outputs are noise-free"
            ));
        }
        self.length_noise = GaussianNoise::new(0, 0.0);
        self.pressure_noise = GaussianNoise::new(0, 0.0);
        Ok(())
    }

    fn evaluate_derivatives(&mut self, io: &Io, values: &mut Values, _time: f64, _log: &Logger) -> Result<(), ModelError> {
        let plant = self.plant()?;
        let inputs = self.inputs(io, values);
        let y = self.flat();
        // Kept in the stepper, which `write_outputs` takes the derivatives from: one evaluation.
        plant.derivative_keeping(&y, &inputs, None, &mut self.stepper.last).map_err(|e| ModelError::error(e.to_string()))?;
        self.write_outputs(&plant, io, values, &inputs)
    }

    fn completed_integrator_step(&mut self, io: &Io, values: &Values, time: f64, log: &Logger) -> Result<(), ModelError> {
        let plant = self.plant()?;
        let inputs = self.inputs(io, values);
        let obs = plant.observe(&self.flat(), &inputs).map_err(|e| ModelError::discard(e.to_string()))?;
        warn_at_end_stops(&plant, &obs, &mut self.end_stop_warned, time, log);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::instance::Instance;
    use crate::fmi::logging::{Category, LogSink};
    use crate::fmi::Status;
    use crate::fmi::Definition;
    use std::cell::RefCell;
    use std::rc::Rc;
    use std::sync::LazyLock;

    static DEFINITION: LazyLock<std::sync::Arc<Definition<StewartPlatform>>> =
        LazyLock::new(|| std::sync::Arc::new(crate::fmi2::definition()));

    struct Capture(Rc<RefCell<Vec<(Status, String)>>>);

    impl LogSink for Capture {
        fn log(&self, status: Status, _: Category, message: &str) {
            self.0.borrow_mut().push((status, message.to_string()));
        }
    }

    fn vr(name: &str) -> u32 {
        DEFINITION.variables.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("{name}")).value_reference
    }

    fn instance(reals: &[(&str, f64)]) -> (Instance<StewartPlatform>, Rc<RefCell<Vec<(Status, String)>>>) {
        let log = Rc::new(RefCell::new(vec![]));
        let mut inst = Instance::new(&DEFINITION, &crate::fmi2::RULES, Logger::new(Box::new(Capture(log.clone())), true));
        assert_eq!(inst.setup_experiment(None, 0.0, None), Status::Ok);
        for (name, value) in reals {
            assert_eq!(inst.set_real(&[vr(name)], &[*value]), Status::Ok, "{name}");
        }
        assert_eq!(inst.enter_initialization_mode(), Status::Ok);
        assert_eq!(inst.exit_initialization_mode(), Status::Ok, "{:?}", log.borrow());
        (inst, log)
    }

    fn get(inst: &mut Instance<StewartPlatform>, name: &str) -> f64 {
        let mut out = [0.0];
        assert_eq!(inst.get_real(&[vr(name)], &mut out), Status::Ok);
        out[0]
    }

    #[test]
    fn every_interface_variable_is_declared() {
        for base in ["u", "force_cmd", "wrench_ext", "length", "length_dot", "pA", "pB", "force", "spool", "pose", "pose_dot", "pose_start"] {
            for k in 1..=6 {
                vr(&format!("{base}[{k}]"));
            }
        }
        for name in "R_u R_d alpha_u alpha_d z_a l0 stroke m_p I_p[1] I_p[2] I_p[3] m_a e_a I_a[1] I_a[2] m_b e_b I_b[1] I_b[2] A1 A2 p_s p_t E rho V_0A V_0B C_d w xv_max k_0 u_max omega_v zeta_v C_ip C_ep F_c F_s v_s v_eps b g actuation".split(' ') {
            vr(name);
        }
    }

    /// The model's variables with these parameters (by name), initialized.
    fn initialized(reals: &[(&str, f64)], integers: &[(&str, i32)]) -> (StewartPlatform, Values) {
        let mut values = Values::from_start(&DEFINITION.variables);
        let slot = |name: &str| DEFINITION.variables[vr(name) as usize].slot;
        for (name, v) in reals {
            values.real[slot(name)] = *v;
        }
        for (name, v) in integers {
            values.integer[slot(name)] = *v;
        }
        let model = StewartPlatform::initialize(&DEFINITION.io, &mut values, 0.0, &Logger::new(Box::new(crate::fmi::logging::NoSink), false));
        (model.expect("valid parameters"), values)
    }

    /// The model and values as bits: an FMU state's payload and the Reals' bit patterns.
    fn bits(model: &StewartPlatform, values: &Values) -> (Vec<u8>, Vec<u64>) {
        (postcard::to_allocvec(model).unwrap(), values.real.iter().map(|x| x.to_bits()).collect())
    }

    /// `ATOMIC_DO_STEP`, which lets the instance skip its trial copies: a step the
    /// integrator gives up on (a needlessly stiff plant, a small work budget, valves wide
    /// open into the end stops) leaves the model and every variable as they were, and
    /// from there the model steps on exactly as its copy taken before the failed step.
    #[test]
    fn a_failed_step_changes_nothing_and_the_model_steps_on_as_its_copy_from_before() {
        assert!(StewartPlatform::ATOMIC_DO_STEP);
        let stiff = [("stroke", 0.0037617502863676083), ("V_0B", 1.6486926966122056e-07), ("sigma_pressure", 1e4)];
        let (mut model, mut values) = initialized(&stiff, &[("max_rhs_per_ms", 2000)]);
        for k in 1..=6 {
            values.real[DEFINITION.variables[vr(&format!("u[{k}]")) as usize].slot] = 10.0;
        }
        let io = &DEFINITION.io;
        let (log, dt) = (Logger::new(Box::new(crate::fmi::logging::NoSink), false), 1e-3);
        let mut k = 0;
        let (copy, copied_values, error) = loop {
            assert!(k < 100, "no step failed in 100 ms");
            let (copy, copied_values) = (model.clone(), values.clone());
            match model.do_step(io, &mut values, k as f64 * dt, dt, &log) {
                Ok(()) => k += 1,
                Err(e) => break (copy, copied_values, e),
            }
        };
        println!("step {k} failed: {}", error.message);
        assert_eq!(error.status, Status::Discard);
        assert!(error.message.contains("work budget exhausted"), "{}", error.message);
        assert!(k > 0, "the first step failed: nothing to compare the failed one against");
        assert_eq!(bits(&model, &values), bits(&copy, &copied_values), "the failed step changed the model or a variable");
        // On by shorter steps (each has a millisecond's budget), the failed model as its
        // copy from before (also in the work counters of the FMU state).
        let (mut from_copy, mut copy_values) = (copy, copied_values);
        for j in 0..5 {
            let t = k as f64 * dt + j as f64 * dt / 100.0;
            model.do_step(io, &mut values, t, dt / 100.0, &log).unwrap();
            from_copy.do_step(io, &mut copy_values, t, dt / 100.0, &log).unwrap();
            assert_eq!(bits(&model, &values), bits(&from_copy, &copy_values), "retry step {j}");
        }
    }

    /// The sensor noise is the documented stream: at initialization and after each
    /// step, length `i` is the ideal reading plus the next draw of generator `2·seed`,
    /// the pressures pA[i], pB[i] in turn plus the next two of generator `2·seed + 1`;
    /// an ideal sensor (σ = 0) reads the state itself.
    #[test]
    fn sensor_noise_is_the_seeded_streams_in_leg_order_on_the_ideal_readings() {
        // noise_seed at its start value, 1.
        let (sigma_l, sigma_p, seed) = (1e-5, 1e4, 1);
        let (mut noisy, _) = instance(&[("sigma_length", sigma_l), ("sigma_pressure", sigma_p)]);
        let (mut ideal, _) = instance(&[]);
        let p_a0: Vec<f64> = (1..=6).map(|i| get(&mut ideal, &format!("pA[{i}]"))).collect();
        let mut lengths = GaussianNoise::new(2 * seed, sigma_l);
        let mut pressures = GaussianNoise::new(2 * seed + 1, sigma_p);
        let u: Vec<u32> = (1..=6).map(|k| vr(&format!("u[{k}]"))).collect();
        let command = [1.0, -0.5, 0.3, 0.8, -1.0, 0.2];
        let mut moved = 0.0f64;
        // The initial outputs, then those after each step.
        for k in 0..=20 {
            if k > 0 {
                for inst in [&mut noisy, &mut ideal] {
                    assert_eq!(inst.set_real(&u, &command), Status::Ok);
                    assert_eq!(inst.do_step((k - 1) as f64 * 1e-3, 1e-3), Status::Ok);
                }
            }
            for i in 1..=6 {
                let length = get(&mut ideal, &format!("length[{i}]"));
                assert_eq!(get(&mut noisy, &format!("length[{i}]")), length + lengths.sample(), "step {k}, length[{i}]");
                for p in ["pA", "pB"] {
                    let name = format!("{p}[{i}]");
                    assert_eq!(get(&mut noisy, &name), get(&mut ideal, &name) + pressures.sample(), "step {k}, {name}");
                }
                moved = moved.max((get(&mut ideal, &format!("pA[{i}]")) - p_a0[i - 1]).abs());
            }
        }
        // The ideal readings are the states themselves.
        let states: Vec<f64> = (1..=6).map(|i| get(&mut ideal, &format!("state.leg[{i}].pA"))).collect();
        let readings: Vec<f64> = (1..=6).map(|i| get(&mut ideal, &format!("pA[{i}]"))).collect();
        assert_eq!(states, readings);
        assert!(moved > 1e4, "the valves moved nothing: a test of constant readings ({moved} Pa)");
    }

    /// The warning's integer rendering writes what the float formatting would, over the
    /// values it shows (times, piston positions either side of a stop, strokes), with
    /// the signs, the zero padding and the carries of the rounding.
    #[test]
    fn the_warnings_fixed_point_rendering_matches_rusts_float_formatting() {
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut uniform = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut values = vec![0.0, -0.0, 1.0, 0.99999, 0.999996, -0.000004, 9.99995e-3, 123.45678, 0.2, 0.37, f64::NAN, f64::INFINITY, 1e300];
        for _ in 0..20_000 {
            let scale = 10f64.powi((uniform() * 8.0) as i32 - 5);
            values.push((uniform() - 0.3) * scale);
        }
        for x in values {
            for decimals in [0usize, 4, 5, 9] {
                let mut text = String::new();
                push_fixed(&mut text, x, decimals as u32);
                assert_eq!(text, format!("{x:.decimals$}"), "{x:e} with {decimals} decimals");
            }
        }
    }

    #[test]
    fn valve_slammed_open_against_the_end_stop_keeps_pressures_in_bounds_and_warns_once() {
        let (mut inst, log) = instance(&[]);
        let p = HydraulicParams::default();
        let dt = 1e-3;
        let (mut p_min, mut p_max) = (f64::INFINITY, f64::NEG_INFINITY);
        let mut warnings = 0;
        for k in 0..1500 {
            assert_eq!(inst.set_real(&[vr("u[1]")], &[p.u_max]), Status::Ok);
            let status = inst.do_step(k as f64 * dt, dt);
            assert!(matches!(status, Status::Ok | Status::Warning), "step {k}: {status:?} {:?}", log.borrow());
            if status == Status::Warning {
                warnings += 1;
            }
            for name in ["pA[1]", "pB[1]"] {
                let v = get(&mut inst, name);
                p_min = p_min.min(v);
                p_max = p_max.max(v);
            }
        }
        let length = get(&mut inst, "length[1]");
        let max_length = 1.830 + 0.5 * p.stroke;
        let messages: Vec<_> = log.borrow().iter().filter(|(s, _)| *s == Status::Warning).map(|(_, m)| m.clone()).collect();
        println!("slam: leg 1 at {length:.5} m (max {max_length}), pressures in [{p_min:.4e}, {p_max:.4e}] Pa; warnings {messages:?}");
        assert!(length > max_length - 1e-3, "leg 1 never reached its end stop ({length} m)");
        assert!(p_min >= p.p_cav, "pressure {p_min} below the cavitation limit");
        assert!(p_max <= p.p_s + p.relief_margin + 1e5, "pressure {p_max} beyond supply + relief");
        assert_eq!(warnings, 1, "{messages:?}");
        assert_eq!(messages.len(), 1);
        assert!(messages[0].contains("leg 1") && messages[0].contains("extended"), "{}", messages[0]);
    }

    #[test]
    fn force_mode_with_the_static_forces_stays_put() {
        let plant = Plant::new(&PlantParams::default()).unwrap();
        let forces = plant.mechanics.static_leg_forces(&PoseState::home()).unwrap();
        // actuation is an Integer, which `instance` does not set: build this one by hand.
        let log = Rc::new(RefCell::new(vec![]));
        let mut inst = Instance::new(&DEFINITION, &crate::fmi2::RULES, Logger::new(Box::new(Capture(log.clone())), true));
        inst.setup_experiment(None, 0.0, None);
        assert_eq!(inst.set_integer(&[vr("actuation")], &[1]), Status::Ok);
        inst.enter_initialization_mode();
        assert_eq!(inst.exit_initialization_mode(), Status::Ok);
        let refs: Vec<u32> = (1..=6).map(|k| vr(&format!("force_cmd[{k}]"))).collect();
        for k in 0..500 {
            assert_eq!(inst.set_real(&refs, &forces), Status::Ok);
            assert_eq!(inst.do_step(k as f64 * 1e-3, 1e-3), Status::Ok);
        }
        let drift = (1..=6).map(|k| get(&mut inst, &format!("pose[{k}]")).abs()).fold(0.0, f64::max);
        println!("force mode, static forces: max |pose| after 0.5 s = {drift:e}");
        assert!(drift < 1e-9, "{drift}");
    }

    #[test]
    fn bad_parameters_are_named_and_noise_is_reproducible() {
        let log = Rc::new(RefCell::new(vec![]));
        let mut inst = Instance::new(&DEFINITION, &crate::fmi2::RULES, Logger::new(Box::new(Capture(log.clone())), true));
        inst.setup_experiment(None, 0.0, None);
        inst.set_real(&[vr("A2")], &[0.005]);
        inst.enter_initialization_mode();
        assert_ne!(inst.exit_initialization_mode(), Status::Ok);
        assert!(log.borrow().iter().any(|(_, m)| m.contains("A2")), "{:?}", log.borrow());

        let log = Rc::new(RefCell::new(vec![]));
        let mut inst = Instance::new(&DEFINITION, &crate::fmi2::RULES, Logger::new(Box::new(Capture(log.clone())), true));
        inst.setup_experiment(None, 0.0, None);
        inst.set_real(&[vr("pose_start[3]")], &[0.5]);
        inst.enter_initialization_mode();
        assert_ne!(inst.exit_initialization_mode(), Status::Ok);
        assert!(log.borrow().iter().any(|(_, m)| m.contains("pose_start") && m.contains("stroke")), "{:?}", log.borrow());

        let noisy = || {
            let (mut inst, _) = instance(&[("sigma_length", 1e-5), ("sigma_pressure", 1e4)]);
            (0..5)
                .map(|k| {
                    inst.do_step(k as f64 * 1e-3, 1e-3);
                    (get(&mut inst, "length[2]"), get(&mut inst, "pB[4]"))
                })
                .collect::<Vec<_>>()
        };
        let (a, b) = (noisy(), noisy());
        assert_eq!(a, b);
        assert!((a[0].0 - a[1].0).abs() > 1e-7, "no length noise: {a:?}");
    }
}
