//! One FMU instance, whichever FMI version a host loads it through: the phases in
//! neutral terms, every check on a call's arguments, and what the instance does once
//! a call is legal, in safe Rust. The C boundaries only translate pointers to slices
//! and statuses to their version's C type.
//!
//! Which call is legal in which phase, and how a call, a phase or a type is named in
//! messages, is a version's [`Rules`] (FMI 2.0's in `crate::fmi2::rules`, FMI 3.0's in
//! `crate::fmi3::rules`): each instance is made with one table and checks every call
//! once, against it. The work is shared ([`crate::fmi::instance_core`]: the trial
//! step, parameters tried on copies, direct-feedthrough outputs; here: all-or-nothing
//! sets, the snapshot of an FMU state, Model Exchange evaluation on copies). Which
//! interface type an instance is, instantiation decides ([`InterfaceType`]); the same
//! variables, getters, setters and FMU states serve both.
//!
//! Rules kept here: an illegal call for the current phase returns `Error` and logs
//! why, leaving the instance as it was (and, where the version says an error ends the
//! simulation, in [`Phase::Error`]); a rejected `set` stores nothing; a step that
//! fails leaves the instance at its last good time with its last good outputs.

use std::sync::Arc;

use serde::{Deserialize, Serialize};

use super::instance_core;
use super::fmu_state::{self, StateError};
use super::logging::{Logger, NoSink};
use super::variables::{Causality, Initial, VarType, Variability, Variable};
use super::{Definition, Model, Status, Values};

/// Which interface an instance was made for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum InterfaceType {
    CoSimulation,
    ModelExchange,
}

impl InterfaceType {
    pub fn name(self) -> &'static str {
        match self {
            InterfaceType::CoSimulation => "Co-Simulation",
            InterfaceType::ModelExchange => "Model Exchange",
        }
    }
}

/// The phases in which a variable may be set, for [`settable_in`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SetPhase {
    Instantiated,
    Initialization,
    /// CS between steps, ME in Event Mode.
    Stepping,
    /// ME in Continuous-Time Mode: only continuous inputs.
    ContinuousTime,
}

/// May `variable` be set in `phase`? (The same in FMI 2.0, sections 3.2.3 and 4.2.4,
/// and FMI 3.0, sections 2.3 and 3.2, for variables without clocks.)
pub fn settable_in(variable: &Variable, phase: SetPhase) -> bool {
    if variable.variability == Variability::Constant {
        return false;
    }
    let input = variable.causality == Causality::Input;
    match phase {
        SetPhase::Instantiated => input || matches!(variable.initial, Some(Initial::Exact | Initial::Approx)),
        SetPhase::Initialization => input || variable.initial == Some(Initial::Exact),
        SetPhase::Stepping => {
            input || (variable.causality == Causality::Parameter && variable.variability == Variability::Tunable)
        }
        SetPhase::ContinuousTime => input && variable.variability == Variability::Continuous,
    }
}

/// May a continuous-time state be set through a setter (`fmi2SetReal`, `fmi3SetFloat64`),
/// as `SetContinuousStates` sets it? In Model Exchange, in Continuous-Time Mode (FMI 3.0.2,
/// section 3.2.1; FMI 2.0's mathematical description, section 3.1) and in Event Mode (FMI
/// 3.0.2, section 2.3.5, for states with `reinit = false`, which every state here is; FMI
/// 2.0, section 3.1 again). Never in Co-Simulation: there the state is the FMU's own
/// integrator's, and the variable reports it.
pub fn states_settable_in(kind: InterfaceType, phase: SetPhase) -> bool {
    kind == InterfaceType::ModelExchange && matches!(phase, SetPhase::Stepping | SetPhase::ContinuousTime)
}

/// The phases of an instance, in neutral terms (a version names them its own way in
/// [`Rules::phase_name`]). Co-Simulation: `Step` between steps, `StepDiscarded` after a
/// discarded step (a synchronous FMU is never pending). Model Exchange: `Event` and
/// `ContinuousTime`. The order is the serialized FMU states' (postcard numbers the
/// variants), so a variant is only ever added at the end.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Phase {
    Instantiated,
    Initialization,
    Step,
    StepDiscarded,
    Event,
    ContinuousTime,
    Terminated,
    Error,
    Fatal,
}

impl Phase {
    /// Every phase, for the tables' tests and [`Rules::exists_in`].
    pub const ALL: [Phase; 9] = [
        Phase::Instantiated,
        Phase::Initialization,
        Phase::Step,
        Phase::StepDiscarded,
        Phase::Event,
        Phase::ContinuousTime,
        Phase::Terminated,
        Phase::Error,
        Phase::Fatal,
    ];
}

/// What a host asks of an instance, whichever version's function it calls. A version
/// names each ([`Rules::name`]) and says where it is legal ([`Rules::allowed`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Op {
    SetDebugLogging,
    /// FMI 2.0's `fmi2SetupExperiment`; in FMI 3.0 part of entering initialization.
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    /// A getter of variables of one type.
    Get(VarType),
    Set(VarType),
    GetFmuState,
    SetFmuState,
    FreeFmuState,
    SerializedFmuStateSize,
    SerializeFmuState,
    DeserializeFmuState,
    DoStep,
    GetStatus,
    // Model Exchange only.
    EnterEventMode,
    UpdateDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetDerivatives,
    GetEventIndicators,
    GetContinuousStates,
    GetNominalsOfContinuousStates,
    GetNumberOfContinuousStates,
    GetNumberOfEventIndicators,
    /// The Jacobian times a seed (`fmi2GetDirectionalDerivative`, `fmi3GetDirectionalDerivative`).
    GetDirectionalDerivative,
    /// A seed times the Jacobian (`fmi3GetAdjointDerivative`; FMI 2.0 has none).
    GetAdjointDerivative,
}

impl Op {
    /// Every call, each once: what [`Legal`] expands a version's table over.
    pub const ALL: [Op; 36] = {
        use Op::*;
        use VarType::*;
        [
            SetDebugLogging, SetupExperiment, EnterInitializationMode, ExitInitializationMode, Terminate, Reset,
            Get(Real), Get(Integer), Get(Boolean), Get(VarType::String),
            Set(Real), Set(Integer), Set(Boolean), Set(VarType::String),
            GetFmuState, SetFmuState, FreeFmuState, SerializedFmuStateSize, SerializeFmuState, DeserializeFmuState,
            DoStep, GetStatus, EnterEventMode, UpdateDiscreteStates, EnterContinuousTimeMode, CompletedIntegratorStep,
            SetTime, SetContinuousStates, GetDerivatives, GetEventIndicators, GetContinuousStates,
            GetNominalsOfContinuousStates, GetNumberOfContinuousStates, GetNumberOfEventIndicators,
            GetDirectionalDerivative, GetAdjointDerivative,
        ]
    };

    /// The call's bit in a [`Legal`] mask: its position in [`Op::ALL`]. (A match, not a
    /// search: at a call site `op` is a constant, and so is its bit.)
    #[inline]
    fn bit(self) -> u64 {
        use Op::*;
        let type_offset = |t: VarType| match t {
            VarType::Real => 0,
            VarType::Integer => 1,
            VarType::Boolean => 2,
            VarType::String => 3,
        };
        let index = match self {
            SetDebugLogging => 0,
            SetupExperiment => 1,
            EnterInitializationMode => 2,
            ExitInitializationMode => 3,
            Terminate => 4,
            Reset => 5,
            Get(t) => 6 + type_offset(t),
            Set(t) => 10 + type_offset(t),
            GetFmuState => 14,
            SetFmuState => 15,
            FreeFmuState => 16,
            SerializedFmuStateSize => 17,
            SerializeFmuState => 18,
            DeserializeFmuState => 19,
            DoStep => 20,
            GetStatus => 21,
            EnterEventMode => 22,
            UpdateDiscreteStates => 23,
            EnterContinuousTimeMode => 24,
            CompletedIntegratorStep => 25,
            SetTime => 26,
            SetContinuousStates => 27,
            GetDerivatives => 28,
            GetEventIndicators => 29,
            GetContinuousStates => 30,
            GetNominalsOfContinuousStates => 31,
            GetNumberOfContinuousStates => 32,
            GetNumberOfEventIndicators => 33,
            GetDirectionalDerivative => 34,
            GetAdjointDerivative => 35,
        };
        1 << index
    }
}

/// A version's [`Rules::allowed`] expanded into one bit mask of the legal calls per
/// interface type and phase, when an instance is made: every call checks its phase,
/// the getters and setters once per call, and a bit test costs less than the table's
/// call through a function pointer.
#[derive(Clone, Copy, Debug)]
struct Legal([[u64; Phase::ALL.len()]; 2]);

impl Legal {
    fn of(rules: &Rules) -> Self {
        let mut masks = [[0; Phase::ALL.len()]; 2];
        for kind in [InterfaceType::CoSimulation, InterfaceType::ModelExchange] {
            for phase in Phase::ALL {
                for op in Op::ALL {
                    if (rules.allowed)(op, kind, phase) {
                        masks[kind as usize][phase as usize] |= op.bit();
                    }
                }
            }
        }
        Legal(masks)
    }

    #[inline]
    fn allows(&self, op: Op, kind: InterfaceType, phase: Phase) -> bool {
        self.0[kind as usize][phase as usize] & op.bit() != 0
    }
}

/// One FMI version's state machine and vocabulary: the only table a call is checked
/// against, and the names its messages use.
pub struct Rules {
    /// May `op` be called on an instance of this interface type in this phase?
    pub allowed: fn(Op, InterfaceType, Phase) -> bool,
    /// The version's function for `op` (`fmi2DoStep`, `fmi3GetFloat64`).
    pub name: fn(Op) -> &'static str,
    /// The version's name of a phase (`StepComplete`, `Step Mode`).
    pub phase_name: fn(Phase) -> &'static str,
    /// The version's name of a variable type (`Real`, `Float64`).
    pub type_name: fn(VarType) -> &'static str,
    /// An `Error` ends the simulation: the instance moves to [`Phase::Error`], where
    /// only what [`Rules::allowed`] permits there may follow (FMI 3.0, section 2.2.3).
    pub error_is_final: bool,
    /// Time may not be set back past the last event (FMI 3.0, `fmi3SetTime`).
    pub time_not_before_event: bool,
    /// What the message of a call refused in [`Phase::Error`] adds.
    pub after_error: &'static str,
}

impl Rules {
    /// Is `op` legal in some phase of an instance of `kind`?
    pub fn exists_in(&self, op: Op, kind: InterfaceType) -> bool {
        Phase::ALL.into_iter().any(|phase| (self.allowed)(op, kind, phase))
    }
}

/// Everything an FMU state holds: the instance less its logger, rules and definition.
/// Its layout is the FMU-state format's ([`fmu_state::FORMAT_VERSION`]).
#[derive(Clone, Serialize, Deserialize)]
pub struct Snapshot<M> {
    kind: InterfaceType,
    phase: Phase,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    values: Values,
    model: Option<M>,
    outputs_current: bool,
    /// Co-Simulation: the last successful communication point. Model Exchange: the
    /// time of the last event (initialization counts as one), before which a version
    /// with [`Rules::time_not_before_event`] refuses to set time back.
    last_successful_time: f64,
}

/// An instance of model `M`, behind the FMI handle.
pub struct Instance<M: Model> {
    /// The variable table and token, shared by the instance and nothing static: the
    /// last instance freed frees it, so unloading the library leaves nothing behind.
    definition: Arc<Definition<M>>,
    rules: &'static Rules,
    /// `rules.allowed`, as bit masks.
    legal: Legal,
    pub logger: Logger,
    state: Snapshot<M>,
    /// Reused buffers for the trial step, so a failed step loses nothing and a
    /// good one allocates nothing.
    trial_values: Values,
}

/// "a Real", "an Int32": a type name with its indefinite article, for messages.
fn with_article(type_name: &str) -> String {
    let vowel = type_name.starts_with(['A', 'E', 'I', 'O', 'U']);
    format!("{} {type_name}", if vowel { "an" } else { "a" })
}

/// Communication points may differ from the FMU's time by rounding (fmpy's steps
/// drift by an ulp); anything larger is a master bug.
fn time_tolerance(time: f64) -> f64 {
    1e-9 * time.abs().max(1.0)
}

impl<M: Model> Instance<M> {
    /// A Co-Simulation instance under `rules`.
    pub fn new(definition: &Arc<Definition<M>>, rules: &'static Rules, logger: Logger) -> Self {
        Self::of_type(definition, rules, logger, InterfaceType::CoSimulation)
    }

    /// An instance of either interface type (Model Exchange only for a model with
    /// continuous states, which instantiation checks).
    pub fn of_type(definition: &Arc<Definition<M>>, rules: &'static Rules, logger: Logger, kind: InterfaceType) -> Self {
        let values = Values::from_start(&definition.variables);
        Instance {
            definition: Arc::clone(definition),
            rules,
            legal: Legal::of(rules),
            logger,
            trial_values: values.clone(),
            state: Snapshot {
                kind,
                phase: Phase::Instantiated,
                time: 0.0,
                start_time: 0.0,
                stop_time: None,
                values,
                model: None,
                outputs_current: false,
                last_successful_time: 0.0,
            },
        }
    }

    pub fn phase(&self) -> Phase {
        self.state.phase
    }

    pub fn interface_type(&self) -> InterfaceType {
        self.state.kind
    }

    pub fn time(&self) -> f64 {
        self.state.time
    }

    pub fn definition(&self) -> &Definition<M> {
        &self.definition
    }

    pub fn rules(&self) -> &'static Rules {
        self.rules
    }

    pub fn values(&self) -> &Values {
        &self.state.values
    }

    /// The version's name of `op`, for messages.
    pub fn name(&self, op: Op) -> &'static str {
        (self.rules.name)(op)
    }

    /// Log and return `Error`: the one way a rejected call ends.
    pub fn reject(&self, op: Op, why: impl AsRef<str>) -> Status {
        self.logger.error(&format!("{}: {}", self.name(op), why.as_ref()));
        Status::Error
    }

    /// A call returned `status`: under rules where an error ends the simulation, an
    /// `Error` moves the instance to [`Phase::Error`] (the boundary calls this once per
    /// call, after it).
    pub fn settle(&mut self, status: Status) {
        if status == Status::Error && self.rules.error_is_final && self.state.phase != Phase::Fatal {
            self.state.phase = Phase::Error;
        }
    }

    /// `Ok(())` if `op` is legal now, else the logged `Error`.
    #[inline]
    pub fn check_phase(&self, op: Op) -> Result<(), Status> {
        if self.legal.allows(op, self.state.kind, self.state.phase) {
            Ok(())
        } else {
            Err(self.refuse_phase(op))
        }
    }

    #[cold]
    #[inline(never)]
    fn refuse_phase(&self, op: Op) -> Status {
        let (kind, phase) = (self.state.kind, self.state.phase);
        if !self.rules.exists_in(op, kind) {
            let kind = kind.name();
            self.reject(op, format!("not a function of {kind}, and this instance was instantiated as {kind}"))
        } else if phase == Phase::Error && self.rules.error_is_final {
            self.reject(op, self.rules.after_error)
        } else {
            self.reject(op, format!("illegal call in state {}", (self.rules.phase_name)(phase)))
        }
    }

    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start_time: f64, stop_time: Option<f64>) -> Status {
        if let Err(status) = self.check_phase(Op::SetupExperiment) {
            return status;
        }
        if !start_time.is_finite() {
            return self.reject(Op::SetupExperiment, format!("start time {start_time} is not finite"));
        }
        if let Some(stop) = stop_time {
            if !(stop >= start_time) {
                return self.reject(
                    Op::SetupExperiment,
                    format!("stop time {stop} is not at or after start time {start_time}"),
                );
            }
        }
        if let Some(tol) = tolerance {
            if !(tol > 0.0 && tol.is_finite()) {
                return self.reject(Op::SetupExperiment, format!("tolerance {tol} is not positive"));
            }
        }
        self.state.start_time = start_time;
        self.state.time = start_time;
        self.state.last_successful_time = start_time;
        self.state.stop_time = stop_time;
        Status::Ok
    }

    pub fn enter_initialization_mode(&mut self) -> Status {
        if let Err(status) = self.check_phase(Op::EnterInitializationMode) {
            return status;
        }
        self.state.phase = Phase::Initialization;
        self.state.outputs_current = false;
        Status::Ok
    }

    /// The one form of a parameter refusal, for every model and call.
    fn invalid_parameters(why: &str) -> String {
        format!("{}: invalid parameters: {why}", M::INFO.model_identifier)
    }

    /// Build the model from the current parameters and write the initial outputs.
    /// On failure nothing changes and the master may correct a parameter and retry.
    ///
    /// Parameters are refused in one place for every FMU: leaving initialization.
    /// A read in Initialization Mode (any `call` but the exit: a get, or a Model Exchange
    /// getter) that finds them invalid leaves the
    /// outputs at their present values and answers `Warning`, saying that the exit
    /// will refuse them: whether a master reads outputs before exiting does not move the
    /// error to another call.
    fn initialize_model(&mut self, call: Op) -> Result<(), Status> {
        match instance_core::initialize::<M>(&self.definition.io, &mut self.state.values, self.state.start_time, &self.logger) {
            Ok(model) => {
                self.state.model = Some(model);
                self.state.outputs_current = true;
                Ok(())
            }
            Err(e) if call != Op::ExitInitializationMode => {
                self.logger.warning(&format!(
                    "{}: outputs not computed: {}; {} will refuse them",
                    self.name(call),
                    Self::invalid_parameters(&e.message),
                    self.name(Op::ExitInitializationMode)
                ));
                Ok(())
            }
            Err(e) => Err(self.reject(
                call,
                format!(
                    "{}; nothing changed: correct them and call {} again",
                    Self::invalid_parameters(&e.message),
                    self.name(call)
                ),
            )),
        }
    }

    pub fn exit_initialization_mode(&mut self) -> Status {
        if let Err(status) = self.check_phase(Op::ExitInitializationMode) {
            return status;
        }
        if !self.state.outputs_current {
            if let Err(status) = self.initialize_model(Op::ExitInitializationMode) {
                return status;
            }
        }
        match self.state.kind {
            InterfaceType::CoSimulation => self.state.phase = Phase::Step,
            InterfaceType::ModelExchange => {
                let (definition, logger) = (&self.definition, &self.logger);
                if let Some(model) = self.state.model.as_mut() {
                    if let Err(e) = model.start_model_exchange(&definition.io, &mut self.state.values, logger) {
                        return self.reject(Op::ExitInitializationMode, e.message);
                    }
                }
                // The outputs are the model's at the solver's states from now on.
                self.state.outputs_current = false;
                self.state.phase = Phase::Event;
                // Initialization is the first event: time may not go back before it.
                self.state.last_successful_time = self.state.time;
            }
        }
        self.warned_status()
    }

    pub fn terminate(&mut self) -> Status {
        if let Err(status) = self.check_phase(Op::Terminate) {
            return status;
        }
        self.state.phase = Phase::Terminated;
        Status::Ok
    }

    /// Back to the freshly instantiated state; the logger settings stay.
    pub fn reset(&mut self) -> Status {
        if let Err(status) = self.check_phase(Op::Reset) {
            return status;
        }
        let mut logger = std::mem::replace(&mut self.logger, Logger::new(Box::new(NoSink), false));
        logger.reset();
        *self = Instance::of_type(&self.definition, self.rules, logger, self.state.kind);
        Status::Ok
    }

    /// Look up a value reference of the expected type. (Inline: it runs for every value
    /// a master gets or sets; the refusals are out of line.)
    #[inline]
    fn variable(&self, call: Op, value_reference: u32, var_type: VarType) -> Result<&Variable, Status> {
        match self.definition.variable(value_reference) {
            Some(v) if v.var_type == var_type => Ok(v),
            _ => Err(self.refuse_variable(call, value_reference, var_type)),
        }
    }

    #[cold]
    #[inline(never)]
    fn refuse_variable(&self, call: Op, value_reference: u32, var_type: VarType) -> Status {
        match self.definition.variable(value_reference) {
            Some(v) => self.reject(
                call,
                format!(
                    "value reference {value_reference} ({}) is {}, not {}",
                    v.name,
                    with_article((self.rules.type_name)(v.var_type)),
                    with_article((self.rules.type_name)(var_type))
                ),
            ),
            None => self.reject(call, format!("unknown value reference {value_reference}")),
        }
    }

    /// Outputs read by the master reflect what it set before: during
    /// initialization they are the initial outputs; between steps, outputs with
    /// direct feedthrough follow the inputs just set (FMI 2.0 CS allows a master
    /// to set inputs, read outputs, then step).
    /// `Ok(Warning)` when computing the outputs logged a warning.
    fn prepare_get(&mut self, op: Op) -> Result<Status, Status> {
        self.check_phase(op)?;
        if self.state.outputs_current {
            return Ok(Status::Ok);
        }
        match self.state.phase {
            Phase::Initialization => self.initialize_model(op)?,
            Phase::Event | Phase::ContinuousTime => self.evaluate_continuous(op)?,
            Phase::Step => {
                if let Some(model) = self.state.model.as_ref() {
                    let refreshed = instance_core::refresh_outputs(
                        &self.definition.io,
                        model,
                        &mut self.state.values,
                        &mut self.trial_values,
                        self.state.time,
                        &self.logger,
                    );
                    if let Err(e) = refreshed {
                        return Err(self.reject(op, e.message));
                    }
                }
                self.state.outputs_current = true;
            }
            _ => {}
        }
        Ok(self.warned_status())
    }

    fn get<T: Copy>(
        &mut self,
        value_references: &[u32],
        out: &mut [T],
        var_type: VarType,
        storage: impl Fn(&Values) -> &[T],
    ) -> Status {
        let status = match self.prepare_get(Op::Get(var_type)) {
            Ok(status) => status,
            Err(status) => return status,
        };
        for (k, &vr) in value_references.iter().enumerate() {
            match self.variable(Op::Get(var_type), vr, var_type) {
                Ok(v) => out[k] = storage(&self.state.values)[v.slot],
                Err(status) => return status,
            }
        }
        status
    }

    pub fn get_real(&mut self, value_references: &[u32], out: &mut [f64]) -> Status {
        self.get(value_references, out, VarType::Real, |v| &v.real)
    }

    pub fn get_integer(&mut self, value_references: &[u32], out: &mut [i32]) -> Status {
        self.get(value_references, out, VarType::Integer, |v| &v.integer)
    }

    pub fn get_boolean(&mut self, value_references: &[u32], out: &mut [bool]) -> Status {
        self.get(value_references, out, VarType::Boolean, |v| &v.boolean)
    }

    /// `sensitivity = J · seed`: the exact directional derivative of the `unknowns`
    /// (outputs, or state derivatives) with respect to the `knowns` (inputs, or
    /// continuous states) along `seed`, at the values a getter would read now.
    pub fn directional_derivative(&mut self, unknowns: &[u32], knowns: &[u32], seed: &[f64], sensitivity: &mut [f64]) -> Status {
        let op = Op::GetDirectionalDerivative;
        let (unknown_slots, known_slots, status) = match self.derivative_arguments(op, unknowns, knowns) {
            Ok(found) => found,
            Err(status) => return status,
        };
        if seed.len() != known_slots.len() || sensitivity.len() != unknown_slots.len() {
            return self.reject(
                op,
                format!(
                    "{} seed values for {} knowns and {} sensitivities for {} unknowns: the sizes must match",
                    seed.len(),
                    known_slots.len(),
                    sensitivity.len(),
                    unknown_slots.len()
                ),
            );
        }
        match self.jacobian_times(op, &known_slots, seed, &unknown_slots, sensitivity) {
            Ok(()) => status,
            Err(status) => status,
        }
    }

    /// `sensitivity = seedᵀ · J` (FMI 3.0's adjoint): `seed` over the unknowns,
    /// `sensitivity` over the knowns, from one exact directional derivative per known
    /// (a column of `J`), so it is the transpose of what
    /// [`Self::directional_derivative`] gives, to rounding.
    pub fn adjoint_derivative(&mut self, unknowns: &[u32], knowns: &[u32], seed: &[f64], sensitivity: &mut [f64]) -> Status {
        let op = Op::GetAdjointDerivative;
        let (unknown_slots, known_slots, status) = match self.derivative_arguments(op, unknowns, knowns) {
            Ok(found) => found,
            Err(status) => return status,
        };
        if seed.len() != unknown_slots.len() || sensitivity.len() != known_slots.len() {
            return self.reject(
                op,
                format!(
                    "{} seed values for {} unknowns and {} sensitivities for {} knowns: the sizes must match",
                    seed.len(),
                    unknown_slots.len(),
                    sensitivity.len(),
                    known_slots.len()
                ),
            );
        }
        let mut unit = vec![0.0; known_slots.len()];
        let mut column = vec![0.0; unknown_slots.len()];
        let mut result = vec![0.0; known_slots.len()];
        for j in 0..known_slots.len() {
            unit.iter_mut().for_each(|u| *u = 0.0);
            unit[j] = 1.0;
            if let Err(status) = self.jacobian_times(op, &known_slots, &unit, &unknown_slots, &mut column) {
                return status;
            }
            result[j] = seed.iter().zip(&column).map(|(s, c)| s * c).sum();
        }
        sensitivity.copy_from_slice(&result);
        status
    }

    /// The slots of the unknowns and knowns of a derivative call, checked: the model
    /// provides derivatives, the phase allows the call, every unknown is a Real output
    /// or state derivative, every known a Real input or continuous state, named once.
    fn derivative_arguments(&mut self, op: Op, unknowns: &[u32], knowns: &[u32]) -> Result<(Vec<usize>, Vec<usize>, Status), Status> {
        if !M::PROVIDES_DIRECTIONAL_DERIVATIVE {
            self.check_phase(op)?;
            return Err(self.reject(op, "not provided by this model (its modelDescription.xml declares no directional derivatives)"));
        }
        let status = self.prepare_get(op)?;
        if self.state.model.is_none() {
            return Err(self.reject(op, "the model could not be built from its parameters (see the earlier message)"));
        }
        let is_state = |vr: u32| self.definition.variables.iter().any(|v| v.derivative_of == Some(vr));
        let mut unknown_slots = Vec::with_capacity(unknowns.len());
        for &vr in unknowns {
            let v = self.variable(op, vr, VarType::Real)?;
            if !(v.causality == Causality::Output || v.derivative_of.is_some()) {
                let name = v.name.clone();
                return Err(self.reject(op, format!("unknown {vr} ({name}) is neither an output nor a state derivative")));
            }
            unknown_slots.push(v.slot);
        }
        let mut known_slots = Vec::with_capacity(knowns.len());
        for &vr in knowns {
            let v = self.variable(op, vr, VarType::Real)?;
            let (name, slot, causality) = (v.name.clone(), v.slot, v.causality);
            if !(causality == Causality::Input || is_state(vr)) {
                return Err(self.reject(op, format!("known {vr} ({name}) is neither an input nor a continuous state")));
            }
            if known_slots.contains(&slot) {
                return Err(self.reject(op, format!("known {vr} ({name}) is named twice")));
            }
            known_slots.push(slot);
        }
        Ok((unknown_slots, known_slots, status))
    }

    /// `J · seed` at the unknowns' slots, through the model.
    fn jacobian_times(&self, op: Op, known_slots: &[usize], seed: &[f64], unknown_slots: &[usize], out: &mut [f64]) -> Result<(), Status> {
        let n = self.state.values.real.len();
        let mut full_seed = vec![0.0; n];
        for (&slot, &s) in known_slots.iter().zip(seed) {
            if !s.is_finite() {
                return Err(self.reject(op, format!("seed value {s}: the seed must be finite")));
            }
            full_seed[slot] = s;
        }
        let mut full_sensitivity = vec![0.0; n];
        let model = self.state.model.as_ref().expect("checked by derivative_arguments");
        let evaluated = model.directional_derivative(
            &self.definition.io,
            &self.state.values,
            self.state.time,
            &full_seed,
            &mut full_sensitivity,
            &self.logger,
        );
        if let Err(e) = evaluated {
            return Err(self.reject(op, e.message));
        }
        for (o, &slot) in out.iter_mut().zip(unknown_slots) {
            *o = full_sensitivity[slot];
        }
        Ok(())
    }

    /// The strings, and `Warning` or `Ok` as for the other getters.
    pub fn get_string(&mut self, value_references: &[u32]) -> Result<(Vec<&str>, Status), Status> {
        let status = self.prepare_get(Op::Get(VarType::String))?;
        let mut out = Vec::with_capacity(value_references.len());
        for &vr in value_references {
            let v = self.variable(Op::Get(VarType::String), vr, VarType::String)?;
            out.push(self.state.values.string[v.slot].as_str());
        }
        Ok((out, status))
    }

    fn set_phase(&self, op: Op) -> Result<SetPhase, Status> {
        self.check_phase(op)?;
        Ok(match self.state.phase {
            Phase::Instantiated => SetPhase::Instantiated,
            Phase::Initialization => SetPhase::Initialization,
            Phase::ContinuousTime => SetPhase::ContinuousTime,
            _ => SetPhase::Stepping,
        })
    }

    /// Check every value first, then store them all: a rejected call stores nothing.
    /// `as_state` gives a value as a continuous state's (Reals only), for the states a
    /// Model Exchange instance lets a setter set ([`states_settable_in`]).
    fn set<T: Copy>(
        &mut self,
        value_references: &[u32],
        values_in: &[T],
        var_type: VarType,
        check: impl Fn(&Variable, T) -> Result<(), String>,
        storage: impl Fn(&mut Values) -> &mut [T],
        as_state: impl Fn(T) -> Option<f64>,
    ) -> Status {
        let phase = match self.set_phase(Op::Set(var_type)) {
            Ok(phase) => phase,
            Err(status) => return status,
        };
        let settable_states = if states_settable_in(self.state.kind, phase) {
            M::continuous_states(&self.definition.io).map(|c| c.states)
        } else {
            None
        };
        // The model's states with the ones set here, when a state is set.
        let mut new_states: Option<Vec<f64>> = None;
        let mut tunable_changed = false;
        let mut input_changed = false;
        for (&vr, &value) in value_references.iter().zip(values_in) {
            let v = match self.variable(Op::Set(var_type), vr, var_type) {
                Ok(v) => v,
                Err(status) => return status,
            };
            let state_index = settable_states.and_then(|states| {
                let k = vr.wrapping_sub(states.first_value_reference) as usize;
                (k < states.len).then_some(k)
            });
            if let (Some(k), Some(x), Some(model)) = (state_index, as_state(value), self.state.model.as_ref()) {
                if let Err(why) = check(v, value) {
                    return self.reject(Op::Set(var_type), format!("{why}; nothing was set"));
                }
                let x_all = new_states.get_or_insert_with(|| {
                    let mut x_all = vec![0.0; settable_states.map_or(0, |states| states.len)];
                    model.get_continuous_states(&mut x_all);
                    x_all
                });
                x_all[k] = x;
                continue;
            }
            if !settable_in(v, phase) {
                return self.reject(
                    Op::Set(var_type),
                    format!(
                        "{} ({:?}, {:?}) cannot be set in state {}",
                        v.name,
                        v.causality,
                        v.variability,
                        (self.rules.phase_name)(self.state.phase)
                    ),
                );
            }
            if let Err(why) = check(v, value) {
                return self.reject(Op::Set(var_type), format!("{why}; nothing was set"));
            }
            tunable_changed |= v.causality == Causality::Parameter;
            input_changed |= v.causality == Causality::Input;
        }
        // States go to the model as SetContinuousStates would, on a copy: it may refuse
        // them (a quaternion of zero norm describes no pose).
        let mut trial_model = None;
        if let (Some(x), Some(model)) = (&new_states, self.state.model.as_ref()) {
            let mut trial = model.clone();
            if let Err(e) = trial.set_continuous_states(x) {
                return self.reject(Op::Set(var_type), format!("{}; nothing was set", e.message));
            }
            trial_model = Some(trial);
        }
        let store = |values: &mut Values| {
            for (&vr, &value) in value_references.iter().zip(values_in) {
                let slot = self.definition.variables[vr as usize].slot;
                storage(values)[slot] = value;
            }
        };
        if matches!(phase, SetPhase::Stepping | SetPhase::ContinuousTime) && tunable_changed {
            // The model may refuse the new parameters: try them on copies first.
            if let Some(model) = trial_model.as_mut().or(self.state.model.as_mut()) {
                let changed =
                    instance_core::change_parameters(&self.definition.io, model, &mut self.state.values, store, &self.logger);
                if let Err(e) = changed {
                    return self.reject(Op::Set(var_type), format!("{}; nothing was set", Self::invalid_parameters(&e.message)));
                }
            }
        } else {
            store(&mut self.state.values);
        }
        if let Some(trial) = trial_model {
            self.state.model = Some(trial);
        }
        // CS outputs change between steps only by direct feedthrough; ME's are
        // re-evaluated after any change.
        if phase != SetPhase::Stepping || input_changed || self.state.kind == InterfaceType::ModelExchange {
            self.state.outputs_current = false;
        }
        Status::Ok
    }

    pub fn set_real(&mut self, value_references: &[u32], values: &[f64]) -> Status {
        self.set(value_references, values, VarType::Real, Variable::check_real, |v| &mut v.real, Some)
    }

    pub fn set_integer(&mut self, value_references: &[u32], values: &[i32]) -> Status {
        self.set(
            value_references,
            values,
            VarType::Integer,
            |v, x| v.check_range(f64::from(x)),
            |v| &mut v.integer,
            |_| None,
        )
    }

    pub fn set_boolean(&mut self, value_references: &[u32], values: &[bool]) -> Status {
        self.set(value_references, values, VarType::Boolean, |_, _| Ok(()), |v| &mut v.boolean, |_| None)
    }

    pub fn set_string(&mut self, value_references: &[u32], values: &[String]) -> Status {
        let phase = match self.set_phase(Op::Set(VarType::String)) {
            Ok(phase) => phase,
            Err(status) => return status,
        };
        for &vr in value_references {
            match self.variable(Op::Set(VarType::String), vr, VarType::String) {
                Ok(v) if !settable_in(v, phase) => {
                    return self.reject(Op::Set(VarType::String), format!("{} cannot be set in state {}", v.name, (self.rules.phase_name)(self.state.phase)))
                }
                Ok(_) => {}
                Err(status) => return status,
            }
        }
        for (&vr, value) in value_references.iter().zip(values) {
            let slot = self.definition.variables[vr as usize].slot;
            self.state.values.string[slot] = value.clone();
        }
        if phase != SetPhase::Stepping || self.state.kind == InterfaceType::ModelExchange {
            self.state.outputs_current = false;
        }
        Status::Ok
    }

    pub fn do_step(&mut self, communication_point: f64, step: f64) -> Status {
        if let Err(status) = self.check_phase(Op::DoStep) {
            return status;
        }
        let time = self.state.time;
        if !(step > 0.0 && step.is_finite()) {
            return self.reject(Op::DoStep, format!("communication step size {step} must be positive and finite"));
        }
        if !communication_point.is_finite() || (communication_point - time).abs() > time_tolerance(time) {
            return self.reject(
                Op::DoStep,
                format!("communication point {communication_point} does not match the FMU's time {time}"),
            );
        }
        if let Some(stop) = self.state.stop_time {
            if communication_point + step > stop + time_tolerance(stop) {
                return self.reject(
                    Op::DoStep,
                    format!("step to {} goes beyond the stop time {stop}", communication_point + step),
                );
            }
        }
        let Some(model) = self.state.model.as_mut() else {
            return self.reject(Op::DoStep, "the model was not initialized");
        };
        let outcome = instance_core::trial_step(
            &self.definition.io,
            model,
            &mut self.state.values,
            &mut self.trial_values,
            communication_point,
            step,
            &self.logger,
        );
        match outcome {
            Ok(()) => {
                // Follow the master's clock, so no drift builds up between the two.
                self.state.time = communication_point + step;
                self.state.last_successful_time = self.state.time;
                self.state.outputs_current = true;
                self.warned_status()
            }
            Err(e) => {
                let at = format!("step from t = {communication_point} s by {step} s");
                let status = e.status.max(Status::Discard);
                self.logger.failure(status, &format!("{}: {at}: {}", self.name(Op::DoStep), e.message));
                self.state.phase = if status == Status::Discard { Phase::StepDiscarded } else { Phase::Error };
                status
            }
        }
    }

    fn warned_status(&self) -> Status {
        if self.logger.take_warned() { Status::Warning } else { Status::Ok }
    }

    /// The last successful communication point (FMI 2.0's `fmi2LastSuccessfulTime` status).
    pub fn last_successful_time(&self) -> Result<f64, Status> {
        self.check_phase(Op::GetStatus)?;
        Ok(self.state.last_successful_time)
    }

    /// FMI 2.0's `fmi2Terminated` status: after a discarded step, the slave
    /// cannot go on from where it stopped.
    pub fn terminated(&self) -> Result<bool, Status> {
        self.check_phase(Op::GetStatus)?;
        Ok(self.state.phase == Phase::StepDiscarded)
    }

    pub fn mark_fatal(&mut self) {
        self.state.phase = Phase::Fatal;
    }

    pub fn snapshot(&self) -> Result<Snapshot<M>, Status> {
        self.check_phase(Op::GetFmuState)?;
        Ok(self.state.clone())
    }

    pub fn restore(&mut self, snapshot: &Snapshot<M>) -> Status {
        if let Err(status) = self.check_phase(Op::SetFmuState) {
            return status;
        }
        self.state = snapshot.clone();
        Status::Ok
    }

    pub fn serialize_snapshot(&self, snapshot: &Snapshot<M>) -> Result<Vec<u8>, Status> {
        self.check_phase(Op::SerializeFmuState)?;
        fmu_state::serialize(&self.definition.token, M::STATE_VERSION, snapshot)
            .map_err(|e| self.reject(Op::SerializeFmuState, e.to_string()))
    }

    pub fn deserialize_snapshot(&self, bytes: &[u8]) -> Result<Snapshot<M>, Status> {
        self.check_phase(Op::DeserializeFmuState)?;
        let snapshot: Snapshot<M> = fmu_state::deserialize(&self.definition.token, M::STATE_VERSION, bytes)
            .map_err(|e: StateError| self.reject(Op::DeserializeFmuState, e.to_string()))?;
        if snapshot.kind != self.state.kind {
            return Err(self.reject(
                Op::DeserializeFmuState,
                format!("the state is of a {} instance, this one is {}", snapshot.kind.name(), self.state.kind.name()),
            ));
        }
        if snapshot.values.real.len() != self.state.values.real.len()
            || snapshot.values.integer.len() != self.state.values.integer.len()
            || snapshot.values.boolean.len() != self.state.values.boolean.len()
            || snapshot.values.string.len() != self.state.values.string.len()
        {
            return Err(self.reject(Op::DeserializeFmuState, "the state does not fit this model's variables"));
        }
        Ok(snapshot)
    }

    // Model Exchange (FMI 2.0, chapter 3). The host's solver owns time and states;
    // the instance evaluates the model at what it was given, on a copy of the values
    // so a failed evaluation changes nothing.

    fn continuous(&self, call: Op) -> Result<crate::fmi::ContinuousStates, Status> {
        M::continuous_states(&self.definition.io)
            .ok_or_else(|| self.reject(call, "this model has no continuous states"))
    }

    /// Derivatives and outputs at the current time, states and inputs (cached until
    /// one of them changes).
    fn evaluate_continuous(&mut self, call: Op) -> Result<(), Status> {
        if self.state.outputs_current {
            return Ok(());
        }
        let Some(model) = self.state.model.as_mut() else {
            return Err(self.reject(call, "the model was not initialized"));
        };
        self.trial_values.clone_from(&self.state.values);
        match model.evaluate_derivatives(&self.definition.io, &mut self.trial_values, self.state.time, &self.logger) {
            Ok(()) => {
                std::mem::swap(&mut self.state.values, &mut self.trial_values);
                self.state.outputs_current = true;
                Ok(())
            }
            Err(e) => Err(self.reject(call, format!("at t = {} s: {}", self.state.time, e.message))),
        }
    }

    /// Ensure the model exists: in Initialization Mode it is built from the
    /// parameters as a get would.
    fn initialized_for(&mut self, call: Op) -> Result<(), Status> {
        self.check_phase(call)?;
        if self.state.phase == Phase::Initialization && !self.state.outputs_current {
            self.initialize_model(call)?;
        }
        if self.state.model.is_none() {
            return Err(self.reject(call, "the model was not initialized (its parameters were refused)"));
        }
        Ok(())
    }

    pub fn set_time(&mut self, time: f64) -> Status {
        if let Err(status) = self.check_phase(Op::SetTime) {
            return status;
        }
        if !time.is_finite() {
            return self.reject(Op::SetTime, format!("time {time} is not finite"));
        }
        // A time past the stop time is accepted: the integrators of fmusim and fmpy (CVode)
        // evaluate past the end and interpolate back, and refusing it fails their runs.
        // What advances past it, a doStep, is refused.
        let event = self.state.last_successful_time;
        if self.rules.time_not_before_event && time < event {
            return self.reject(
                Op::SetTime,
                format!("time {time} is before the last event at {event}: time may not go back past an event; nothing was set"),
            );
        }
        if time != self.state.time {
            self.state.time = time;
            self.state.outputs_current = false;
        }
        Status::Ok
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> Status {
        let call = Op::SetContinuousStates;
        if let Err(status) = self.check_phase(call) {
            return status;
        }
        let states = match self.continuous(call) {
            Ok(c) => c.states,
            Err(status) => return status,
        };
        if x.len() != states.len {
            return self.reject(call, format!("{} states given, the model has {}", x.len(), states.len));
        }
        if let Some(k) = x.iter().position(|v| !v.is_finite()) {
            let name = &self.definition.variables[states.at(k).value_reference as usize].name;
            return self.reject(call, format!("state {} ({name}) = {}: states must be finite; nothing was set", k + 1, x[k]));
        }
        let Some(model) = self.state.model.as_mut() else {
            return self.reject(call, "the model was not initialized");
        };
        let mut trial = model.clone();
        if let Err(e) = trial.set_continuous_states(x) {
            return self.reject(call, format!("{}; nothing was set", e.message));
        }
        *model = trial;
        self.state.outputs_current = false;
        Status::Ok
    }

    pub fn get_continuous_states(&mut self, out: &mut [f64]) -> Status {
        let call = Op::GetContinuousStates;
        if let Err(status) = self.initialized_for(call) {
            return status;
        }
        let states = match self.continuous(call) {
            Ok(c) => c.states,
            Err(status) => return status,
        };
        if out.len() != states.len {
            return self.reject(call, format!("room for {} states, the model has {}", out.len(), states.len));
        }
        if let Some(model) = self.state.model.as_ref() {
            model.get_continuous_states(out);
        }
        self.warned_status()
    }

    pub fn get_derivatives(&mut self, out: &mut [f64]) -> Status {
        let call = Op::GetDerivatives;
        if let Err(status) = self.initialized_for(call) {
            return status;
        }
        let derivatives = match self.continuous(call) {
            Ok(c) => c.derivatives,
            Err(status) => return status,
        };
        if out.len() != derivatives.len {
            return self.reject(call, format!("room for {} derivatives, the model has {}", out.len(), derivatives.len));
        }
        if self.state.phase != Phase::Initialization {
            if let Err(status) = self.evaluate_continuous(call) {
                return status;
            }
        } else if let Some(model) = self.state.model.as_mut() {
            // In Initialization Mode the values hold the initial outputs; evaluate on a copy.
            self.trial_values.clone_from(&self.state.values);
            if let Err(e) = model.evaluate_derivatives(&self.definition.io, &mut self.trial_values, self.state.time, &self.logger) {
                return self.reject(call, e.message);
            }
            out.copy_from_slice(self.trial_values.slice(derivatives));
            return self.warned_status();
        }
        out.copy_from_slice(self.state.values.slice(derivatives));
        self.warned_status()
    }

    /// The model has no event indicators: only `ni = 0` is a valid request.
    pub fn get_event_indicators(&mut self, ni: usize) -> Status {
        if let Err(status) = self.check_phase(Op::GetEventIndicators) {
            return status;
        }
        if ni != 0 {
            return self.reject(Op::GetEventIndicators, format!("{ni} event indicators asked for; the model has none"));
        }
        Status::Ok
    }

    /// The nominal value of each state, from the table.
    pub fn get_nominals(&self, out: &mut [f64]) -> Status {
        let call = Op::GetNominalsOfContinuousStates;
        if let Err(status) = self.check_phase(call) {
            return status;
        }
        let states = match self.continuous(call) {
            Ok(c) => c.states,
            Err(status) => return status,
        };
        if out.len() != states.len {
            return self.reject(call, format!("room for {} nominals, the model has {}", out.len(), states.len));
        }
        for (k, x) in out.iter_mut().enumerate() {
            *x = self.definition.variables[states.at(k).value_reference as usize].nominal.unwrap_or(1.0);
        }
        Status::Ok
    }

    pub fn enter_event_mode(&mut self) -> Status {
        if let Err(status) = self.check_phase(Op::EnterEventMode) {
            return status;
        }
        self.state.phase = Phase::Event;
        self.state.last_successful_time = self.state.time;
        Status::Ok
    }

    /// The model has no discrete states and no time events: nothing to update, no
    /// next event (every flag of the event information false).
    pub fn new_discrete_states(&mut self) -> Status {
        if let Err(status) = self.check_phase(Op::UpdateDiscreteStates) {
            return status;
        }
        Status::Ok
    }

    pub fn enter_continuous_time_mode(&mut self) -> Status {
        if let Err(status) = self.check_phase(Op::EnterContinuousTimeMode) {
            return status;
        }
        self.state.phase = Phase::ContinuousTime;
        Status::Ok
    }

    /// The solver accepted a step; the model never asks for an event.
    pub fn completed_integrator_step(&mut self) -> Status {
        let call = Op::CompletedIntegratorStep;
        if let Err(status) = self.check_phase(call) {
            return status;
        }
        let Some(model) = self.state.model.as_mut() else {
            return self.reject(call, "the model was not initialized");
        };
        if let Err(e) = model.completed_integrator_step(&self.definition.io, &self.state.values, self.state.time, &self.logger) {
            return self.reject(call, e.message);
        }
        self.warned_status()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_call_has_its_own_bit() {
        let bits: Vec<u64> = Op::ALL.iter().map(|op| op.bit()).collect();
        for (k, bit) in bits.iter().enumerate() {
            assert_eq!(bit.count_ones(), 1, "{:?}", Op::ALL[k]);
            assert!(!bits[..k].contains(bit), "{:?} shares its bit", Op::ALL[k]);
        }
        // The bits are the positions in Op::ALL: no call left out between them.
        assert_eq!(bits.iter().fold(0, |all, bit| all | bit), (1u64 << Op::ALL.len()) - 1);
    }

    #[test]
    fn the_masks_say_what_each_versions_table_says() {
        for rules in [&crate::fmi2::rules::RULES, &crate::fmi3::rules::RULES] {
            let legal = Legal::of(rules);
            for kind in [InterfaceType::CoSimulation, InterfaceType::ModelExchange] {
                for phase in Phase::ALL {
                    for op in Op::ALL {
                        assert_eq!(legal.allows(op, kind, phase), (rules.allowed)(op, kind, phase), "{op:?} in {phase:?} of {kind:?}");
                    }
                }
            }
        }
    }
}
