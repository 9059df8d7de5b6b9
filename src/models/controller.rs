//! What the three controller FMUs (AFLC, PDFC, TFL) share: the one interface of
//! INTERFACE.md, declared once here so the names cannot drift, the geometry and nominal
//! hydraulic parameters under the plant's names, and the sampled-controller timing.
//!
//! # Timing (all three)
//!
//! A controller is sampled at the communication step Δt. `u` and `length_ref` (and the
//! diagnostics) depend directly on the inputs. Between steps, when the master sets inputs
//! and reads an output, the FMU computes the command for those inputs at the current time
//! from its memory (previous sample's lengths, pressures, filter states, command) without
//! changing the memory. `fmi2DoStep(t, Δt)` computes the same command from the inputs held
//! at `t`, commits the memory (so the next sample sees `H(t − Δt)`, the last command, …) and
//! writes the outputs. A Gauss–Seidel master (set inputs → get `u` → step) therefore sees no
//! extra delay; a Jacobi master sees one step.

use std::cell::Cell;

use nalgebra::Vector6;
use num_dual::Dual64;
use serde::{Deserialize, Serialize};

use crate::control::{Command, ControlLaw, LawOutput, Measurement, RateFilter, Reference};
use crate::fmi::units::{self, HZ, M, M3_PER_S_V, PA, V};
use crate::fmi::{Declarations, Logger, Model, ModelError, ModelInfo, RealArray, RealVar, Spec, Values};
use crate::physics::hydraulics::{Friction, HydraulicParams, NominalHydraulics};
use crate::physics::plant::{Plant, PlantParams};
use crate::physics::mechanics::{Geometry, Joints, PoseState};

use super::parameters::{hydraulic_error, mechanics_error, positive, GeometryIo, HydraulicIo, HYDRAULIC};

pub const DOF: [&str; 6] = ["surge x", "sway y", "heave z", "roll", "pitch", "yaw"];

/// The declared range (±) of the reference inputs `pose_ref`, `pose_ref_dot`,
/// `pose_ref_ddot`: `[positions, angles][order]`. Positions within the largest geometry
/// the parameters accept (100 m), angles within ±2π, rates and accelerations far above
/// any the Trajectory source makes at its 1 kHz frequency limit.
pub const REFERENCE_LIMIT: [[f64; 3]; 2] = [[100.0, 1e3, 1e6], [std::f64::consts::TAU, 1e3, 1e6]];

/// Which inputs a law's outputs depend on within a sample, for the description's
/// dependencies (which must match the directional derivatives where a law declares them).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Feedthrough {
    /// Every output on every input (a law whose legs are coupled through the dynamics).
    All,
    /// Leg by leg: the command of leg `i` on the whole reference pose and its rate and on
    /// leg `i`'s own length and pressures; `length_ref` on the pose alone; `e` on the pose
    /// and leg `i`'s length. The reference acceleration enters no output.
    PerLeg,
}

/// Element `k` of `a` as a one-element array, for the dependencies of one element.
pub fn element(a: RealArray, k: usize) -> RealArray {
    let v = a.at(k);
    RealArray { first_slot: v.slot, first_value_reference: v.value_reference, len: 1 }
}

/// The controller interface of INTERFACE.md plus the parameters every law has.
pub struct CommonIo {
    pub pose_ref: RealArray,
    pub pose_ref_dot: RealArray,
    pub pose_ref_ddot: RealArray,
    pub length: RealArray,
    pub p_a: RealArray,
    pub p_b: RealArray,
    pub u: RealArray,
    pub length_ref: RealArray,
    pub e: RealArray,
    geometry: GeometryIo,
    hydraulics: HydraulicIo,
    pub k_q: RealVar,
    pub rate_filter_corner: RealVar,
}

/// The values of the common parameters, checked.
#[derive(Clone, Copy, Debug)]
pub struct CommonParams {
    pub geometry: Geometry,
    pub joints: Joints,
    pub hydraulics: HydraulicParams,
    pub nominal: NominalHydraulics,
    pub k_q: f64,
    pub filter: RateFilter,
}

/// The plant's home state, from the plant's own `holding_state`: every leg `l0` long,
/// chambers at the pressures the plant starts in to hold the platform still with the valves
/// centred, so an unconnected controller sees a platform at rest where it wants it and
/// commands ~0.
pub fn home_inputs() -> Measurement {
    let plant = Plant::new(&PlantParams::default()).expect("default plant is valid");
    let home = plant.holding_state(&PoseState::home(), &nalgebra::Vector6::zeros()).expect("home holds");
    Measurement {
        length: [plant.mechanics.joints.l0; 6],
        p_a: home.legs.map(|s| s.p_a),
        p_b: home.legs.map(|s| s.p_b),
    }
}

impl CommonIo {
    /// Declares the interface: inputs, then `u`, `length_ref`, `e`, then the common parameters
    /// (`rate_filter_corner`: the law's default corner, Hz).
    pub fn declare(d: &mut Declarations, rate_filter_corner: f64, feedthrough: Feedthrough) -> Self {
        let home = home_inputs();
        // Input ranges: bounds no parameter set makes physical, so a master gets a
        // refusal with a reason for a wrong value (a unit slip, garbage) instead of a
        // command computed from it: the reference within REFERENCE_LIMIT; lengths up to
        // l0 + stroke/2 at their maxima; pressures within ten times the largest supply
        // pressure (sensor noise and the relief valves stay far inside).
        let pressure_limit = 10.0 * HYDRAULIC.p_s.max;
        let pose_in = |what: &'static str, unit: fn(usize) -> units::Unit, order: usize| {
            move |k: usize| {
                let limit = REFERENCE_LIMIT[usize::from(k >= 3)][order];
                Spec::input(0.0).unit(unit(k)).range(-limit, limit).describe(format!("{what}, {}", DOF[k]))
            }
        };
        let pose_ref = d.real_array("pose_ref", 6, pose_in("Reference pose", units::pose, 0));
        let pose_ref_dot = d.real_array("pose_ref_dot", 6, pose_in("Reference pose rate", units::pose_rate, 1));
        let pose_ref_ddot =
            d.real_array("pose_ref_ddot", 6, pose_in("Reference pose acceleration", units::pose_acceleration, 2));
        let length = d.real_array("length", 6, |k| {
            Spec::input(home.length[k]).unit(M).range(0.0, 150.0).describe(format!("Measured length of leg {}", k + 1))
        });
        let p_a = d.real_array("pA", 6, |k| {
            Spec::input(home.p_a[k])
                .unit(PA)
                .range(-pressure_limit, pressure_limit)
                .describe(format!("Measured cap-side pressure of leg {}", k + 1))
        });
        let p_b = d.real_array("pB", 6, |k| {
            Spec::input(home.p_b[k])
                .unit(PA)
                .range(-pressure_limit, pressure_limit)
                .describe(format!("Measured rod-side pressure of leg {}", k + 1))
        });
        let inputs = [pose_ref, pose_ref_dot, pose_ref_ddot, length, p_a, p_b];
        let per_leg = feedthrough == Feedthrough::PerLeg;
        let depends = |spec: Spec, per_leg_inputs: &[RealArray]| {
            if per_leg {
                spec.depends_on(per_leg_inputs)
            } else {
                spec.depends_on(&inputs)
            }
        };
        // Saturated at the controller's own u_max, at most the largest u_max accepted:
        // the same range as the plant's input `u`.
        let u_limit = HYDRAULIC.u_max.max;
        let u = d.real_array("u", 6, |k| {
            depends(
                Spec::discrete_output().unit(V).range(-u_limit, u_limit),
                &[pose_ref, pose_ref_dot, element(length, k), element(p_a, k), element(p_b, k)],
            )
            .describe(format!("Valve command of leg {}", k + 1))
        });
        let length_ref = d.real_array("length_ref", 6, |k| {
            depends(Spec::discrete_output().unit(M), &[pose_ref])
                .describe(format!("Desired length of leg {} (inverse kinematics of the reference)", k + 1))
        });
        let e = d.real_array("e", 6, |k| {
            depends(Spec::discrete_output().unit(M), &[pose_ref, element(length, k)])
                .describe(format!("Leg error l_d - l of leg {}", k + 1))
        });

        let geometry = GeometryIo::declare(d);
        let s = HYDRAULIC;
        let hydraulics = HydraulicIo::declare(
            d,
            &[s.a1, s.a2, s.p_s, s.bulk_modulus, s.rho, s.v_0a, s.v_0b, s.c_d, s.w, s.k_0, s.u_max, s.c_ip, s.c_ep],
            "Controller's nominal value",
        );
        let h = HydraulicParams::default();
        let k_q_default = NominalHydraulics::new(&h).expect("defaults").k_q_extend(0.0);
        let k_q = d.real(
            "k_q",
            Spec::tunable(k_q_default).unit(M3_PER_S_V).min(0.0).describe(
                "Nominal valve flow gain of eqs (21)-(23); default: the nominal valve's extending gain at p_L = 0, \
                 k_0 C_d w sqrt(2 p_s/(rho (1+n^3))); change it with C_d, w, k_0, p_s, or on purpose to mis-tune",
            ),
        );
        let rate_filter_corner = d.real(
            "rate_filter_corner",
            Spec::tunable(rate_filter_corner)
                .unit(HZ)
                .min(0.0)
                .describe("Corner of the first-order low-pass on the differences of measured lengths and pressures"),
        );
        CommonIo {
            pose_ref,
            pose_ref_dot,
            pose_ref_ddot,
            length,
            p_a,
            p_b,
            u,
            length_ref,
            e,
            geometry,
            hydraulics,
            k_q,
            rate_filter_corner,
        }
    }

    /// The six inputs, for `depends_on` of a law's own diagnostics.
    pub fn inputs(&self) -> [RealArray; 6] {
        [self.pose_ref, self.pose_ref_dot, self.pose_ref_ddot, self.length, self.p_a, self.p_b]
    }

    pub fn params(&self, values: &Values) -> Result<CommonParams, ModelError> {
        let geometry = self.geometry.read(values);
        let stroke = geometry.stroke;
        let joints = geometry.joints().map_err(mechanics_error)?;
        let hydraulics = self.hydraulics.read(values, stroke);
        let nominal = NominalHydraulics::new(&hydraulics).map_err(hydraulic_error)?;
        let k_q = positive("k_q", values.get(self.k_q))?;
        let corner = positive("rate_filter_corner", values.get(self.rate_filter_corner))?;
        Ok(CommonParams { geometry, joints, hydraulics, nominal, k_q, filter: RateFilter { corner } })
    }

    pub fn reference(&self, values: &Values) -> Reference {
        Reference {
            pose: values.array(self.pose_ref).into(),
            pose_dot: values.array(self.pose_ref_dot).into(),
            pose_ddot: values.array(self.pose_ref_ddot).into(),
        }
    }

    pub fn measurement(&self, values: &Values) -> Measurement {
        Measurement { length: values.array(self.length), p_a: values.array(self.p_a), p_b: values.array(self.p_b) }
    }

    pub fn write(&self, values: &mut Values, c: &Command) {
        values.set_array(self.u, &c.u);
        values.set_array(self.length_ref, &c.length_ref);
        values.set_array(self.e, &c.e);
    }
}

/// The nominal friction parameters (PDFC, TFL): the plant's specs (names, units, ranges,
/// defaults), each described as the controller's nominal value.
pub struct FrictionIo(HydraulicIo);

impl FrictionIo {
    pub fn declare(d: &mut Declarations) -> Self {
        let s = HYDRAULIC;
        FrictionIo(HydraulicIo::declare_described(
            d,
            &[
                (s.f_c, "Nominal Coulomb friction"),
                (s.f_s, "Nominal static friction"),
                (s.v_s, "Nominal Stribeck velocity"),
                (s.v_eps, s.v_eps.description),
                (s.b, "Nominal viscous friction"),
            ],
        ))
    }

    /// The declared values over the plant's defaults, checked as the plant checks them.
    pub fn friction(&self, values: &Values) -> Result<Friction, ModelError> {
        let p = self.0.read(values, HydraulicParams::default().stroke);
        p.validate().map_err(hydraulic_error)?;
        Ok(Friction::new(&p))
    }
}

/// A control law as an FMU: what it declares beyond the common interface, and how it is
/// built from the values. Implemented on the law itself (`control::Aflc`, …); the FMU is
/// [`Controller<L>`], listed once in the registry `models::CONTROLLERS`.
pub trait ControllerModel: ControlLaw + Clone + Send + Sized + 'static {
    /// The law's own parameters and diagnostic outputs.
    type Io: Send + Sync + 'static;
    const INFO: ModelInfo;
    /// Which inputs the outputs depend on (the description's dependencies).
    const FEEDTHROUGH: Feedthrough = Feedthrough::All;
    /// Whether [`Self::derivative`] is implemented: the FMU then declares directional
    /// (and, FMI 3.0, adjoint) derivatives.
    const DIFFERENTIABLE: bool = false;

    /// The exact directional derivative of one sample's outputs: `reference` and `m` in
    /// dual numbers, their dual parts the seed; `memory` the previous sample, held fixed,
    /// or `None` before the first sample (then the memory at rest at these inputs, as the
    /// outputs follow it there). Writes the law's diagnostics' derivatives into
    /// `sensitivity` (by slot) and returns the command in dual numbers.
    fn derivative(
        &self,
        _io: &Self::Io,
        _memory: Option<&Self::Memory>,
        _time: f64,
        _reference: &Reference<Dual64>,
        _m: &Measurement<Dual64>,
        _sensitivity: &mut [f64],
    ) -> Result<Command<Dual64>, crate::control::ControlError> {
        unreachable!("called only where DIFFERENTIABLE")
    }
    /// What the law is, in a few words: its loop FMU's description names it.
    const LAW_NAME: &'static str = Self::INFO.description;
    /// The default corner of the rate filter on the measured lengths and pressures (Hz).
    const RATE_FILTER_CORNER: f64 = crate::control::aflc::DEFAULT_FILTER_CORNER;

    /// Declared after the common interface.
    fn declare(d: &mut Declarations, common: &CommonIo) -> Self::Io;
    fn build(io: &Self::Io, common: CommonParams, values: &Values) -> Result<Self, ModelError>;
    /// Writes the law's own diagnostics of one sample (beyond `u`, `length_ref`, `e`).
    fn write_diagnostics(_io: &Self::Io, _values: &mut Values, _output: &Self::Output) {}
}

pub struct ControllerIo<L: ControllerModel> {
    pub common: CommonIo,
    pub law: L::Io,
}

/// A controller FMU: its memory (serialized in FMU states) and the law rebuilt from the
/// parameters (not serialized: it is a function of the values, which the state holds).
///
/// # Start-up: the memory comes from the first sample after initialization
///
/// The memory (previous lengths and pressures, filter states, last command) is `None`
/// until the first sample in Step Mode, which takes it "at rest" from the inputs set
/// then: the first `fmi2GetReal` of an output after `fmi2ExitInitializationMode`, or the
/// first `fmi2DoStep`, whichever comes first (both see the same inputs, so both give the
/// same command). The inputs seen in Initialization Mode give the initial outputs
/// only. Why: FMI 2.0 lets a master leave inputs at their start values, set zeros or
/// propagate the loop there, and masters differ (fmpy-based ones propagate, container
/// and SSP tools often do not); a memory taken from those values started AFLC and PDFC
/// with a transient (0.2–1 mm of heave, gone after ≈ 1.3 s) that depended on the master.
/// The inputs at the first sample are the first that a master must have set from the
/// plant, so the trajectory no longer depends on what it did before.
///
/// Until that first sample the command is `u = 0`: the initial value of the zero-order
/// hold, and the command that holds the plant, which starts at rest with its valves
/// centred. A Jacobi master reads `u` at t_0 before it sets the controller's inputs, so
/// a command computed from the values of Initialization Mode (zeros, say: a full-open
/// valve for the first step, ≈ 1 mm of heave) would reach the plant; `u = 0` is what
/// every master gets there, whatever it set. `length_ref`, `e` and the law's
/// diagnostics are computed from the inputs held, as after any sample.
///
/// # Directional derivatives
///
/// Where the law provides them ([`ControllerModel::DIFFERENTIABLE`]) they are those of the
/// outputs a getter reads: of the sample `update_outputs` computes, the memory held fixed.
/// Before the first sample `u` is the constant 0 (derivative 0) until the outputs first
/// follow inputs set in Step Mode; from then on the command of the memory at rest at
/// those inputs is differentiated with that memory.
#[derive(Clone, Serialize, Deserialize)]
#[serde(bound = "")]
pub struct Controller<L: ControllerModel> {
    memory: Option<L::Memory>,
    #[serde(skip)]
    law: Option<L>,
    /// Whether the outputs have followed the inputs in Step Mode (`update_outputs` or
    /// `do_step` ran): before that `u` is the initial 0. Not in the FMU state: a state is
    /// taken of a stepping instance, whose outputs follow its inputs.
    #[serde(skip)]
    follows_inputs: Cell<bool>,
}

fn build<L: ControllerModel>(io: &ControllerIo<L>, values: &Values) -> Result<L, ModelError> {
    L::build(&io.law, io.common.params(values)?, values)
}

impl<L: ControllerModel> Controller<L> {
    /// The law kept, or, where none is kept yet, one built from the values now (into
    /// `rebuilt`, which the caller holds for as long as it uses it).
    fn law_or_rebuilt<'a>(&'a self, io: &ControllerIo<L>, values: &Values, rebuilt: &'a mut Option<L>) -> Result<&'a L, ModelError> {
        match &self.law {
            Some(law) => Ok(law),
            None => Ok(rebuilt.insert(build(io, values)?)),
        }
    }

    /// The memory of the previous sample, or, before the first one, the memory at rest
    /// at the inputs held now (see the type's docs).
    fn memory_or_rest(&self, law: &L, io: &ControllerIo<L>, values: &Values) -> Result<L::Memory, ModelError> {
        match &self.memory {
            Some(memory) => Ok(memory.clone()),
            None => Self::memory_at_rest(law, io, values),
        }
    }

    /// The memory at rest at the inputs held now.
    fn memory_at_rest(law: &L, io: &ControllerIo<L>, values: &Values) -> Result<L::Memory, ModelError> {
        law.memory_at_rest(&io.common.measurement(values)).map_err(|e| {
            ModelError::discard(format!("{}: the first inputs after initialization: {e}", L::INFO.model_identifier))
        })
    }

    fn sample(
        law: &L,
        io: &ControllerIo<L>,
        values: &mut Values,
        memory: &L::Memory,
        time: f64,
    ) -> Result<L::Memory, ModelError> {
        let reference = io.common.reference(values);
        let m = io.common.measurement(values);
        let (output, next) = law
            .compute(memory, time, &reference, &m)
            .map_err(|e| ModelError::discard(format!("{} at t = {time} s: {e}", L::INFO.model_identifier)))?;
        L::write_diagnostics(&io.law, values, &output);
        io.common.write(values, output.command());
        Ok(next)
    }
}

impl<L: ControllerModel> Model for Controller<L> {
    type Io = ControllerIo<L>;
    const INFO: ModelInfo = L::INFO;

    fn declare(d: &mut Declarations) -> Self::Io {
        let common = CommonIo::declare(d, L::RATE_FILTER_CORNER, L::FEEDTHROUGH);
        let law = L::declare(d, &common);
        ControllerIo { common, law }
    }

    fn initialize(io: &Self::Io, values: &mut Values, start_time: f64, log: &Logger) -> Result<Self, ModelError> {
        let law = build(io, values)?;
        // The initial outputs: u = 0 before the first sample (see the type's docs), the
        // diagnostics for the inputs held now, at rest; no memory is kept from them.
        // Inputs a master left unset or zero may admit no diagnostics (TFL's forward
        // kinematics of zero lengths): then they are 0 too. That is no fault (a master
        // need not propagate the loop during initialization, and the first sample does
        // not use these inputs), so the call stays OK and says why as an event: a warning
        // would stop masters that treat any non-OK status at start-up as a failure
        // (fmucontainer's does).
        let mut trial = values.clone();
        match Self::memory_at_rest(&law, io, &trial).and_then(|m| Self::sample(&law, io, &mut trial, &m, start_time)) {
            Ok(_) => {
                trial.set_array(io.common.u, &[0.0; 6]);
                *values = trial;
            }
            Err(e) => {
                io.common.write(values, &Command::default());
                log.event(&format!(
                    "initial outputs not computed from the inputs set in Initialization Mode ({}); \
                     they are 0 until the first sample after initialization",
                    e.message
                ));
            }
        }
        Ok(Controller { memory: None, law: Some(law), follows_inputs: Cell::new(false) })
    }

    fn do_step(&mut self, io: &Self::Io, values: &mut Values, time: f64, _step: f64, _log: &Logger) -> Result<(), ModelError> {
        if self.law.is_none() {
            self.law = Some(build(io, values)?);
        }
        let law = self.law.as_ref().expect("just built");
        let memory = self.memory_or_rest(law, io, values)?;
        self.memory = Some(Self::sample(law, io, values, &memory, time)?);
        self.follows_inputs.set(true);
        Ok(())
    }

    fn update_outputs(&self, io: &Self::Io, values: &mut Values, time: f64, _log: &Logger) -> Result<(), ModelError> {
        let mut rebuilt = None;
        let law = self.law_or_rebuilt(io, values, &mut rebuilt)?;
        let memory = self.memory_or_rest(law, io, values)?;
        Self::sample(law, io, values, &memory, time)?;
        self.follows_inputs.set(true);
        Ok(())
    }

    const PROVIDES_DIRECTIONAL_DERIVATIVE: bool = L::DIFFERENTIABLE;

    fn directional_derivative(
        &self,
        io: &Self::Io,
        values: &Values,
        time: f64,
        seed: &[f64],
        sensitivity: &mut [f64],
        _log: &Logger,
    ) -> Result<(), ModelError> {
        let mut rebuilt = None;
        let law = self.law_or_rebuilt(io, values, &mut rebuilt)?;
        let c = &io.common;
        let dual = |a: RealArray| -> [Dual64; 6] { std::array::from_fn(|k| Dual64::new(values.get(a.at(k)), seed[a.at(k).slot])) };
        let reference = Reference {
            pose: Vector6::from(dual(c.pose_ref)),
            pose_dot: Vector6::from(dual(c.pose_ref_dot)),
            pose_ddot: Vector6::from(dual(c.pose_ref_ddot)),
        };
        let m = Measurement { length: dual(c.length), p_a: dual(c.p_a), p_b: dual(c.p_b) };
        let command = law
            .derivative(&io.law, self.memory.as_ref(), time, &reference, &m, sensitivity)
            .map_err(|e| ModelError::error(format!("{} at t = {time} s: {e}", L::INFO.model_identifier)))?;
        let write = |sensitivity: &mut [f64], a: RealArray, x: &[Dual64; 6]| {
            for (k, x) in x.iter().enumerate() {
                sensitivity[a.at(k).slot] = x.eps;
            }
        };
        let initial_zero = self.memory.is_none() && !self.follows_inputs.get();
        write(sensitivity, c.u, &if initial_zero { [Dual64::from_re(0.0); 6] } else { command.u });
        write(sensitivity, c.length_ref, &command.length_ref);
        write(sensitivity, c.e, &command.e);
        Ok(())
    }

    fn parameters_changed(&mut self, io: &Self::Io, values: &mut Values, _log: &Logger) -> Result<(), ModelError> {
        self.law = Some(build(io, values)?);
        Ok(())
    }
}

/// The timing paragraph every controller's documentation carries (a literal, for `concat!`).
#[macro_export]
#[doc(hidden)]
macro_rules! controller_timing_html {
    () => {
        r#"<h3>Timing</h3>
<p>The controller is sampled at the communication step &Delta;t (1 ms in the paper). The outputs
<code>u</code>, <code>length_ref</code> and the diagnostics depend directly on the inputs (declared
in <code>ModelStructure</code>). Between steps, after the master sets inputs, reading an output gives
the command for those inputs at the current time, computed from the controller's memory (previous
sample's lengths, pressures, filter states and command) <em>without</em> changing that memory.
<code>{fmi}DoStep(t, &Delta;t)</code> computes the same command from the inputs held at t, commits the
memory (so the next sample has H(t&minus;&Delta;t), the last command, &hellip;) and writes the outputs.
A Gauss&ndash;Seidel master (set inputs &rarr; get u &rarr; step) sees no extra delay; a Jacobi master
(exchange, then step all) sees one step of delay.</p>
<h3>Rates from measurements</h3>
<p>l&#775; and p&#775;<sub>L</sub> are the backward differences of the measured lengths and load pressures
p<sub>L</sub> = p<sub>A</sub> &minus; n p<sub>B</sub> (n = A2/A1) through a first-order low-pass with corner
<code>rate_filter_corner</code> (default 100 Hz; TFL 200 Hz), discretized exactly for a difference held over the sample:
y<sub>k</sub> = a y<sub>k&minus;1</sub> + (1&minus;a)(x<sub>k</sub> &minus; x<sub>k&minus;1</sub>)/&Delta;t, a = exp(&minus;2&pi; f<sub>c</sub> &Delta;t).
It limits the noise gain of the bare difference and the hydraulic resonance in p&#775;<sub>L</sub>, at a cost
of &asymp;1.7&deg; + half a sample at 3 Hz. Before the first sample the controller assumes rest (rates 0).
Inputs start at the plant's home: lengths l0, chamber pressures that hold the platform with the valve centred.</p>
<h3>Start-up</h3>
<p>The memory is taken at rest from the inputs of the first sample after
<code>{fmi}ExitInitializationMode</code> (the first read of an output after an input was set, or the first
<code>{fmi}DoStep</code>), not from the inputs seen in Initialization Mode. Until that sample the command is
<code>u</code> = 0, the zero-order hold's initial value and the command that holds the plant (it starts at rest
with its valves centred); <code>length_ref</code>, <code>e</code> and the diagnostics follow the inputs held. So
the trajectory is the same whether a master propagates the loop during initialization, leaves the start values
or sets zeros, Gauss&ndash;Seidel or Jacobi. If the inputs of Initialization Mode admit no diagnostics, those are 0
too and an event message (category logEvents) says why.</p>
<p>All hydraulic coefficients are the controller's own nominal parameters (named as the plant's where they
mean the same thing; defaults = the plant's defaults), so they can be mis-tuned on purpose.
If the inputs admit no command (a reference pose without inverse kinematics; for TFL, measured lengths
without forward kinematics), the step is discarded with a message.</p>"#
    };
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::fmi::logging::NoSink;
    use crate::fmi::Definition;
    use crate::models::CONTROLLERS;

    /// The timing contract on the model of law `L`: `update_outputs` gives the command for
    /// the inputs just set without touching the memory (asking twice, or asking and then
    /// stepping, gives the same numbers), and `do_step` commits it, so the next sample uses
    /// it. Run for every entry of the registry (`ControllerEntry::check_timing`).
    pub(crate) fn timing_contract<L: ControllerModel>() {
        type M<L> = Controller<L>;
        let def = Definition::<M<L>>::table();
        let io = &def.io;
        let log = Logger::new(Box::new(NoSink), false);
        let mut values = Values::from_start(&def.variables);
        let mut model = M::<L>::initialize(io, &mut values, 0.0, &log).unwrap();
        // Unconnected at the start values (the plant's home at rest): a benign command.
        let u0 = values.array::<6>(io.common.u);
        assert!(u0.iter().all(|u| u.abs() < 0.05), "{} at home: {u0:?}", L::INFO.model_identifier);
        let mut t = 0.0;
        model.do_step(io, &mut values, t, 1e-3, &log).unwrap();
        t += 1e-3;
        for k in 0..3 {
            // New inputs at t: leg 2 longer, a pressure change, a reference rate.
            let mut length = values.array::<6>(io.common.length);
            length[1] += 2e-4 * (k + 1) as f64;
            values.set_array(io.common.length, &length);
            let mut p_a = values.array::<6>(io.common.p_a);
            p_a[1] += 1e4;
            values.set_array(io.common.p_a, &p_a);
            values.set(io.common.pose_ref_dot.at(2), 0.01);
            let mut asked = values.clone();
            model.update_outputs(io, &mut asked, t, &log).unwrap();
            let mut again = values.clone();
            model.update_outputs(io, &mut again, t, &log).unwrap();
            assert_eq!(asked.real, again.real, "asking twice gives the same outputs");
            model.do_step(io, &mut values, t, 1e-3, &log).unwrap();
            assert_eq!(values.array::<6>(io.common.u), asked.array::<6>(io.common.u), "do_step sends what was read before it");
            t += 1e-3;
        }
        // After the commits, the same inputs at the next time give a different command
        // (the memory moved on: rates, H(t − Δt), the last command).
        let mut next = values.clone();
        model.update_outputs(io, &mut next, t, &log).unwrap();
        assert_ne!(next.array::<6>(io.common.u), values.array::<6>(io.common.u));
    }

    #[test]
    fn update_outputs_does_not_commit_and_do_step_sends_the_same_command() {
        assert!(CONTROLLERS.len() >= 3);
        for c in CONTROLLERS {
            (c.check_timing)();
        }
    }

    #[test]
    fn every_controller_shares_the_interface_names() {
        let contract: Vec<String> = ["pose_ref", "pose_ref_dot", "pose_ref_ddot", "length", "pA", "pB", "u", "length_ref", "e"]
            .iter()
            .flat_map(|n| (1..=6).map(move |k| format!("{n}[{k}]")))
            .chain(["R_u", "R_d", "alpha_u", "alpha_d", "z_a", "l0", "stroke"].map(String::from))
            .collect();
        for c in CONTROLLERS {
            let all: Vec<String> = (c.variables)().into_iter().map(|v| v.name).collect();
            // Same names, same order (so also the same value references).
            assert_eq!(all[..contract.len() - 7], contract[..contract.len() - 7], "{}", c.name);
            for name in &contract {
                assert!(all.contains(name), "{}: {name} missing", c.name);
            }
        }
    }
}
