//! `StewartLoop_<CTRL>`: the closed loop Trajectory → controller → StewartPlatform as one
//! FMU, composed here from the same three models the separate FMUs export.
//!
//! Why a model and not an FMU of FMUs: the three models are in this crate, so the loop
//! steps them by plain calls, with no FMU unpacked, loaded or called through FMI inside;
//! its variables are declared like any model's (one table: get/set, checks, XML,
//! documentation), so it reads start values in every window the FMI layer allows, for
//! FMI 2.0 and 3.0 and every platform the project builds.
//!
//! Inside each communication step, at every `h_inner` (the sample time of the
//! controller) from t_k to t_k + h_inner, the order of the Gauss–Seidel master
//! (`stewart_cosim.master`): the controller samples the reference and the measurements
//! at t_k and commits its command, the plant steps with that command held, the
//! Trajectory steps. The inner time grid is kept as the master keeps its own: t_k =
//! (t_0 + k·h_inner) in integer nanoseconds / 1e9, each step t_{k+1} − t_k, so the loop
//! is bit for bit the master's run of the three FMUs. Every value passed from one model
//! to another is checked against the range the receiving FMU declares, as an FMU's set
//! would check it.
//!
//! Variables, as the public contract of INTERFACE.md names them: the outputs `pose`,
//! `length`, `pA`, `pB` (the plant's), `u` (the controller's), `pose_ref` (the
//! reference), then `spool`, `force` (the plant's) and `length_ref` (the controller's),
//! what the study's analysis reads, and every parameter of the three models as `<model>.<name>` with the
//! model's lower-cased name (`trajectory.amplitude[3]`, `stewartplatform.m_p`,
//! `aflc.K_p1`); the trajectory's defaults are the paper's heave test, as in the SSP
//! files.

use serde::{Deserialize, Serialize};

use crate::fmi::units::S;
use crate::fmi::variables::{Causality, Start, VarType, Variable};
use crate::fmi::{Declarations, DefaultExperiment, Logger, Model, ModelError, ModelInfo, RealArray, RealVar, Spec, Values};

use super::controller::{Controller, ControllerModel};
use super::{StewartPlatform, Trajectory};

/// The start values of the loop's trajectory: the paper's heave test, the SSP files'
/// default experiment (`stewart_cosim.ssp.DEFAULT_TRAJECTORY`).
const TRAJECTORY_START: [(&str, f64); 3] = [("amplitude[3]", 0.010), ("frequency[3]", 3.0), ("ramp_time", 0.5)];

/// Text built at compile time from other constants (the loop's modelIdentifier, its
/// prefix and description come from the controller's), at most `N` bytes.
struct ConstText<const N: usize> {
    bytes: [u8; N],
    len: usize,
}

impl<const N: usize> ConstText<N> {
    /// `parts` one after the other, lower-cased if `lower`.
    const fn of(parts: &[&str], lower: bool) -> Self {
        let (mut bytes, mut len, mut p) = ([0u8; N], 0, 0);
        while p < parts.len() {
            let part = parts[p].as_bytes();
            let mut i = 0;
            while i < part.len() {
                assert!(len < N, "loop FMU text too long");
                bytes[len] = if lower { part[i].to_ascii_lowercase() } else { part[i] };
                (len, i) = (len + 1, i + 1);
            }
            p += 1;
        }
        ConstText { bytes, len }
    }

    const fn as_str(&'static self) -> &'static str {
        match std::str::from_utf8(self.bytes.split_at(self.len).0) {
            Ok(text) => text,
            Err(_) => panic!("loop FMU text is not UTF-8"),
        }
    }
}

impl<L: ControllerModel> StewartLoop<L> {
    /// The prefix of the controller's parameters in the loop: its modelIdentifier, lower-cased.
    const PREFIX: &'static ConstText<64> = &ConstText::of(&[L::INFO.model_identifier], true);
    const IDENTIFIER: &'static ConstText<64> = &ConstText::of(&["StewartLoop_", L::INFO.model_identifier], false);
    const DESCRIPTION: &'static ConstText<512> = &ConstText::of(
        &[
            "The closed loop Trajectory -> ",
            L::INFO.model_identifier,
            " (",
            L::LAW_NAME,
            ") -> StewartPlatform as one Co-Simulation FMU, Gauss-Seidel at h_inner",
        ],
        false,
    );

    fn prefix() -> &'static str {
        Self::PREFIX.as_str()
    }
}

const LOOP_HTML: &str = r#"<p>Three models in one FMU, the same code as the separate FMUs
<code>Trajectory</code>, the controller and <code>StewartPlatform</code> (see their documentation for the
equations), connected as in the project's SSP files:</p>
<pre>Trajectory.pose_ref, pose_ref_dot, pose_ref_ddot → controller.pose_ref, pose_ref_dot, pose_ref_ddot
StewartPlatform.length, pA, pB                 → controller.length, pA, pB
controller.u                                   → StewartPlatform.u</pre>
<p>Inside each communication step (a whole multiple of <code>h_inner</code>, default 1 ms), at every
t<sub>k</sub> = t<sub>0</sub> + k·h_inner: the controller samples the reference and the measurements at
t<sub>k</sub> and holds its command u(t<sub>k</sub>) over the step; the plant steps from t<sub>k</sub> to
t<sub>k+1</sub> with it; the trajectory steps (Gauss&ndash;Seidel, no delay beyond the zero-order hold).
Time is kept in integer nanoseconds (t<sub>k</sub> = (t<sub>0</sub> + k·h_inner) ns / 10<sup>9</sup>), as the
project's Python master keeps it, so the loop equals that master's run of the three FMUs bit for bit. In
Initialization Mode the controller sees the loop's values; its memory is taken at rest at the first
sample. Every parameter of the three models is a parameter here, named <code>&lt;model&gt;.&lt;name&gt;</code>
with the model's lower-cased name (<code>trajectory.amplitude[3]</code>, <code>stewartplatform.m_p</code>,
<code>aflc.K_p1</code>); tunable ones may change between steps. The trajectory's defaults are the paper's heave
test (amplitude[3] = 10 mm at 3 Hz, 0.5 s fade-in).</p>"#;

/// A parameter of a component exposed by the loop: its type, slot in the loop's values
/// and slot in the component's.
#[derive(Clone, Copy)]
struct Link {
    var_type: VarType,
    outer: usize,
    inner: usize,
}

/// One model inside the loop: its variable table and start values, and which loop
/// variables are its parameters.
pub struct Part<M: Model> {
    io: M::Io,
    variables: Vec<Variable>,
    start: Values,
    parameters: Vec<Link>,
}

impl<M: Model> Part<M> {
    /// The model's own table; none of its parameters exposed yet.
    fn new() -> Self {
        let mut inner = Declarations::new();
        let io = M::declare(&mut inner);
        let variables = inner.finish();
        let start = Values::from_start(&variables);
        Part { io, variables, start, parameters: Vec::new() }
    }

    /// Declares every parameter of `M` in `d` as `<prefix>.<name>` (with the start
    /// values `starts` instead of the model's own).
    fn expose(mut self, d: &mut Declarations, prefix: &str, starts: &[(&str, f64)]) -> Self {
        for v in self.variables.iter().filter(|v| v.causality == Causality::Parameter) {
            let mut v = v.clone();
            if let Some(&(_, x)) = starts.iter().find(|(name, _)| *name == v.name) {
                v.start = Some(Start::Real(x));
                self.start.real[v.slot] = x;
            }
            let (outer, _) = d.like(&format!("{prefix}.{}", v.name), &v);
            self.parameters.push(Link { var_type: v.var_type, outer, inner: v.slot });
        }
        self
    }

    /// The array `name[1..len]` of this model's table.
    fn array(&self, name: &str, len: usize) -> RealArray {
        let element = |k: usize| {
            let name = format!("{name}[{k}]");
            self.variables.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("{}: no {name}", M::INFO.model_identifier))
        };
        let first = element(1);
        for k in 2..=len {
            assert_eq!(element(k).slot, first.slot + k - 1, "{name} is not one block");
        }
        RealArray { first_slot: first.slot, first_value_reference: first.value_reference, len }
    }

    /// The declared ranges of the elements of `array`, for the checks on what it receives.
    fn ranges(&self, array: RealArray) -> Vec<(f64, f64)> {
        (0..array.len)
            .map(|k| {
                let v = self.variables.iter().find(|v| v.var_type == VarType::Real && v.slot == array.first_slot + k).expect("in the table");
                (v.min.unwrap_or(f64::NEG_INFINITY), v.max.unwrap_or(f64::INFINITY))
            })
            .collect()
    }

    /// The component's values: its start values with the loop's parameters.
    fn values(&self, outer: &Values) -> Values {
        let mut values = self.start.clone();
        self.copy_parameters(outer, &mut values);
        values
    }

    fn copy_parameters(&self, outer: &Values, values: &mut Values) {
        for p in &self.parameters {
            match p.var_type {
                VarType::Real => values.real[p.inner] = outer.real[p.outer],
                VarType::Integer => values.integer[p.inner] = outer.integer[p.outer],
                VarType::Boolean => values.boolean[p.inner] = outer.boolean[p.outer],
                VarType::String => values.string[p.inner].clone_from(&outer.string[p.outer]),
            }
        }
    }
}

/// One connection: an array of one model's outputs into another's inputs, checked
/// against the receiver's declared ranges.
struct Wire {
    from: RealArray,
    to: RealArray,
    /// The receiving variable's name (for the message) and range, per element.
    to_name: &'static str,
    range: Vec<(f64, f64)>,
}

impl Wire {
    fn new<A: Model, B: Model>(from: &Part<A>, to: &Part<B>, name: &'static str) -> Self {
        let to_array = to.array(name, 6);
        Wire { from: from.array(name, 6), to: to_array, to_name: name, range: to.ranges(to_array) }
    }

    #[inline]
    fn pass(&self, from: &Values, to: &mut Values, receiver: &str, time: f64) -> Result<(), ModelError> {
        let source = from.slice(self.from);
        for (k, (&x, &(min, max))) in source.iter().zip(&self.range).enumerate() {
            // NaN fails both comparisons: refused too.
            if !(x >= min && x <= max) {
                return Err(ModelError::discard(format!(
                    "at t = {time} s the loop passed {receiver}.{}[{}] = {x}, outside its range {min} .. {max}",
                    self.to_name,
                    k + 1
                )));
            }
        }
        to.set_array(self.to, source);
        Ok(())
    }
}

/// Where the loop's variables live.
pub struct LoopIo<L: ControllerModel> {
    trajectory: Part<Trajectory>,
    controller: Part<Controller<L>>,
    plant: Part<StewartPlatform>,
    /// Into the controller: the reference (from the trajectory), the measurements (plant).
    reference: [Wire; 3],
    measurement: [Wire; 3],
    /// Into the plant: the command.
    command: Wire,
    /// The loop's outputs, each a copy of one model's output: (loop array, model's array).
    plant_outputs: Vec<(RealArray, RealArray)>,
    controller_outputs: Vec<(RealArray, RealArray)>,
    pose_ref: (RealArray, RealArray),
    h_inner: RealVar,
}

/// The loop's state: the three models with their values, and the inner time grid.
#[derive(Clone, Serialize, Deserialize)]
#[serde(bound = "")]
pub struct StewartLoop<L: ControllerModel> {
    trajectory: Trajectory,
    controller: Controller<L>,
    plant: StewartPlatform,
    trajectory_values: Values,
    controller_values: Values,
    plant_values: Values,
    /// t_0 and h_inner in integer nanoseconds.
    start_ns: i64,
    h_ns: i64,
}

/// The loop output `name[1..6]`, declared like the component's own.
fn output_like<M: Model>(d: &mut Declarations, part: &Part<M>, name: &str) -> (RealArray, RealArray) {
    let inner = part.array(name, 6);
    let mut first = None;
    for k in 0..6 {
        let v = part.variables.iter().find(|v| v.name == format!("{name}[{}]", k + 1)).expect("declared");
        let declared = d.like(&v.name, v);
        first.get_or_insert(declared);
    }
    let (first_slot, first_value_reference) = first.expect("six elements");
    (RealArray { first_slot, first_value_reference, len: 6 }, inner)
}

fn in_part(part: &str) -> impl Fn(ModelError) -> ModelError + '_ {
    move |e| ModelError { status: e.status, message: format!("{part}: {}", e.message) }
}

impl<L: ControllerModel> StewartLoop<L> {
    /// t_k of the inner grid, as the master computes it.
    #[inline]
    fn time(&self, k: i64) -> f64 {
        (self.start_ns + k * self.h_ns) as f64 / 1e9
    }

    /// The loop's outputs at t_k (the end of a step, or the start): the controller's are
    /// its sample at t_k from the inputs there, not yet committed (the next step's first
    /// sample commits the same), so `u` is the command held over [t_k, t_k + h_inner], as
    /// a master that reads the controller after setting its inputs records it.
    fn write_outputs(&mut self, io: &LoopIo<L>, values: &mut Values, time: f64, log: &Logger) -> Result<(), ModelError> {
        Self::feed_controller(io, &self.trajectory_values, &self.plant_values, &mut self.controller_values, time)?;
        self.controller.update_outputs(&io.controller.io, &mut self.controller_values, time, log)?;
        for &(outer, inner) in &io.plant_outputs {
            values.set_array(outer, self.plant_values.slice(inner));
        }
        for &(outer, inner) in &io.controller_outputs {
            values.set_array(outer, self.controller_values.slice(inner));
        }
        values.set_array(io.pose_ref.0, self.trajectory_values.slice(io.pose_ref.1));
        Ok(())
    }

    /// The controller's inputs from the trajectory's and the plant's outputs.
    #[inline]
    fn feed_controller(io: &LoopIo<L>, trajectory: &Values, plant: &Values, controller: &mut Values, time: f64) -> Result<(), ModelError> {
        for wire in &io.reference {
            wire.pass(trajectory, controller, Self::prefix(), time)?;
        }
        for wire in &io.measurement {
            wire.pass(plant, controller, Self::prefix(), time)?;
        }
        Ok(())
    }

    /// One inner step from t_k: sample, then the plant and the trajectory.
    #[inline]
    fn inner_step(&mut self, io: &LoopIo<L>, k: i64, log: &Logger) -> Result<(), ModelError> {
        let (t, t_next) = (self.time(k), self.time(k + 1));
        let h = t_next - t;
        Self::feed_controller(io, &self.trajectory_values, &self.plant_values, &mut self.controller_values, t)?;
        self.controller.do_step(&io.controller.io, &mut self.controller_values, t, h, log)?;
        io.command.pass(&self.controller_values, &mut self.plant_values, "stewartplatform", t)?;
        self.plant.do_step(&io.plant.io, &mut self.plant_values, t, h, log).map_err(in_part("stewartplatform"))?;
        self.trajectory.do_step(&io.trajectory.io, &mut self.trajectory_values, t, h, log).map_err(in_part("trajectory"))
    }
}

impl<L: ControllerModel> Model for StewartLoop<L> {
    type Io = LoopIo<L>;
    const INFO: ModelInfo = ModelInfo {
        model_identifier: Self::IDENTIFIER.as_str(),
        description: Self::DESCRIPTION.as_str(),
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 3.0, step_size: 1e-3 },
        equations_html: LOOP_HTML,
    };

    fn declare(d: &mut Declarations) -> LoopIo<L> {
        let trajectory = Part::<Trajectory>::new();
        let controller = Part::<Controller<L>>::new();
        let plant = Part::<StewartPlatform>::new();
        // The outputs first, then h_inner, then the parameters of each model.
        let plant_outputs = ["pose", "length", "pA", "pB"].iter().map(|n| output_like(d, &plant, n)).collect::<Vec<_>>();
        let mut controller_outputs = vec![output_like(d, &controller, "u")];
        let pose_ref = output_like(d, &trajectory, "pose_ref");
        // Beyond the signals of the loop: what the study's analysis reads (valve
        // saturation, leg errors), after them so their value references stay.
        let mut plant_outputs = plant_outputs;
        plant_outputs.extend(["spool", "force"].iter().map(|n| output_like(d, &plant, n)));
        controller_outputs.push(output_like(d, &controller, "length_ref"));
        let h_inner = d.real(
            "h_inner",
            Spec::parameter(1e-3)
                .unit(S)
                .range(1e-6, 1.0)
                .describe("Inner step: the controller's sample time and the plant's step; communication steps are whole multiples of it"),
        );
        let trajectory = trajectory.expose(d, "trajectory", &TRAJECTORY_START);
        let controller = controller.expose(d, Self::prefix(), &[]);
        let plant = plant.expose(d, "stewartplatform", &[]);
        let reference = ["pose_ref", "pose_ref_dot", "pose_ref_ddot"].map(|n| Wire::new(&trajectory, &controller, n));
        let measurement = ["length", "pA", "pB"].map(|n| Wire::new(&plant, &controller, n));
        let command = Wire::new(&controller, &plant, "u");
        LoopIo { trajectory, controller, plant, reference, measurement, command, plant_outputs, controller_outputs, pose_ref, h_inner }
    }

    fn initialize(io: &LoopIo<L>, values: &mut Values, start_time: f64, log: &Logger) -> Result<Self, ModelError> {
        let h_ns = (values.get(io.h_inner) * 1e9).round() as i64;
        if h_ns < 1 {
            return Err(ModelError::error(format!("h_inner = {} s: it must be at least 1 ns", values.get(io.h_inner))));
        }
        let mut trajectory_values = io.trajectory.values(values);
        let mut plant_values = io.plant.values(values);
        let mut controller_values = io.controller.values(values);
        let trajectory = Trajectory::initialize(&io.trajectory.io, &mut trajectory_values, start_time, log)
            .map_err(in_part("trajectory"))?;
        let plant = StewartPlatform::initialize(&io.plant.io, &mut plant_values, start_time, log)
            .map_err(in_part("stewartplatform"))?;
        // In Initialization Mode the controller sees the loop's values (its memory comes
        // from the first sample anyway).
        Self::feed_controller(io, &trajectory_values, &plant_values, &mut controller_values, start_time)?;
        let controller = Controller::<L>::initialize(&io.controller.io, &mut controller_values, start_time, log)?;
        let mut model = StewartLoop {
            trajectory,
            controller,
            plant,
            trajectory_values,
            controller_values,
            plant_values,
            start_ns: (start_time * 1e9).round() as i64,
            h_ns,
        };
        let t0 = model.time(0);
        model.write_outputs(io, values, t0, log)?;
        Ok(model)
    }

    fn do_step(&mut self, io: &LoopIo<L>, values: &mut Values, time: f64, step: f64, log: &Logger) -> Result<(), ModelError> {
        // Where on the inner grid the step starts and how many inner steps it holds; a
        // master's own clock may be an ulp off the grid, not a sizeable part of a step.
        let h = self.h_ns as f64;
        let from = (time * 1e9 - self.start_ns as f64) / h;
        let n = step * 1e9 / h;
        let (k, n_inner) = (from.round(), n.round());
        if (from - k).abs() > 1e-6 || (n - n_inner).abs() > 1e-6 || n_inner < 1.0 {
            return Err(ModelError::error(format!(
                "fmi doStep at t = {time} s by {step} s: the loop steps on a grid of h_inner = {} s from t0 = {} s, \
                 so a communication step must start on it and be a whole multiple of it",
                h / 1e9,
                self.start_ns as f64 / 1e9
            )));
        }
        let k = k as i64;
        for j in 0..n_inner as i64 {
            self.inner_step(io, k + j, log)?;
        }
        let end = self.time(k + n_inner as i64);
        self.write_outputs(io, values, end, log)
    }

    fn parameters_changed(&mut self, io: &LoopIo<L>, values: &mut Values, log: &Logger) -> Result<(), ModelError> {
        io.trajectory.copy_parameters(values, &mut self.trajectory_values);
        io.controller.copy_parameters(values, &mut self.controller_values);
        io.plant.copy_parameters(values, &mut self.plant_values);
        self.trajectory.parameters_changed(&io.trajectory.io, &mut self.trajectory_values, log).map_err(in_part("trajectory"))?;
        self.controller.parameters_changed(&io.controller.io, &mut self.controller_values, log)?;
        self.plant.parameters_changed(&io.plant.io, &mut self.plant_values, log).map_err(in_part("stewartplatform"))
    }
}


#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::logging::NoSink;
    use crate::fmi::Definition;

    type LoopAflc = StewartLoop<crate::control::Aflc>;

    fn log() -> Logger {
        Logger::new(Box::new(NoSink), false)
    }

    fn slot(def: &Definition<LoopAflc>, name: &str) -> usize {
        def.variables.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no {name}")).slot
    }

    /// The names are a public contract (INTERFACE.md): every parameter of the three models
    /// under its model's prefix, with its unit and range, and the loop's outputs.
    #[test]
    fn the_loop_exposes_every_parameter_of_its_models_and_the_loop_signals() {
        let def = Definition::<LoopAflc>::table();
        let names: Vec<&str> = def.variables.iter().map(|v| v.name.as_str()).collect();
        let parts: [(&str, Vec<Variable>); 3] = [
            ("trajectory", Definition::<Trajectory>::table().variables),
            ("aflc", Definition::<crate::models::Aflc>::table().variables),
            ("stewartplatform", Definition::<StewartPlatform>::table().variables),
        ];
        let mut expected = 0;
        for (prefix, variables) in &parts {
            for v in variables.iter().filter(|v| v.causality == Causality::Parameter) {
                let name = format!("{prefix}.{}", v.name);
                let mine = def.variables.iter().find(|w| w.name == name).unwrap_or_else(|| panic!("{name} missing"));
                assert_eq!((mine.variability, mine.unit.map(|u| u.name), mine.min, mine.max), (v.variability, v.unit.map(|u| u.name), v.min, v.max), "{name}");
                expected += 1;
            }
        }
        for signal in ["pose", "length", "pA", "pB", "u", "pose_ref", "spool", "force", "length_ref"] {
            for k in 1..=6 {
                let name = format!("{signal}[{k}]");
                let v = def.variables.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("{name} missing"));
                assert_eq!(v.causality, Causality::Output);
                assert!(v.depends_on.is_empty(), "{name}: the loop has no inputs");
                expected += 1;
            }
        }
        assert!(names.contains(&"h_inner"));
        assert_eq!(def.variables.len(), expected + 1, "nothing beyond the parameters, the signals and h_inner");
        let values = Values::from_start(&def.variables);
        assert_eq!(values.real[slot(&def, "trajectory.amplitude[3]")], 0.010);
        assert_eq!(values.real[slot(&def, "trajectory.frequency[3]")], 3.0);
    }

    /// The loop's name, prefix and description come from its controller's, built at
    /// compile time (the descriptions and so the GUIDs are the checked-in ones).
    #[test]
    fn each_registered_controller_has_its_loop_named_after_it() {
        for c in crate::models::CONTROLLERS {
            assert_eq!(c.loop_name, format!("StewartLoop_{}", c.name));
            let fmu = (c.describe_loop)();
            assert_eq!(fmu.model_identifier, c.loop_name);
            let prefixed = format!("{}.", c.name.to_lowercase());
            assert!(fmu.variables.iter().any(|v| v.name.starts_with(&prefixed)), "{}: no {prefixed}* parameter", c.loop_name);
        }
        assert_eq!(LoopAflc::prefix(), "aflc");
        assert!(LoopAflc::INFO.description.starts_with("The closed loop Trajectory -> AFLC (approximate feedback linearization) -> "));
    }

    #[test]
    fn a_communication_step_off_the_inner_grid_is_refused_and_a_tunable_acts_from_the_next_step() {
        let def = Definition::<LoopAflc>::table();
        let log = log();
        let mut values = Values::from_start(&def.variables);
        let mut model = LoopAflc::initialize(&def.io, &mut values, 0.0, &log).unwrap();
        let e = model.clone().do_step(&def.io, &mut values.clone(), 0.0, 1.5e-3, &log).unwrap_err();
        assert_eq!(e.status, crate::fmi::Status::Error);
        assert!(e.message.contains("whole multiple"), "{}", e.message);
        model.do_step(&def.io, &mut values, 0.0, 0.2, &log).unwrap();
        let (mut a, mut va) = (model.clone(), values.clone());
        let (mut b, mut vb) = (model, values);
        vb.real[slot(&def, "aflc.K_p1")] = 40.0;
        b.parameters_changed(&def.io, &mut vb, &log).unwrap();
        a.do_step(&def.io, &mut va, 0.2, 0.1, &log).unwrap();
        b.do_step(&def.io, &mut vb, 0.2, 0.1, &log).unwrap();
        let z = slot(&def, "pose[3]");
        assert!(va.real[z].abs() > 1e-4, "the heave test moves the platform");
        assert_ne!(va.real[z], vb.real[z], "K_p1 changed nothing");
    }

    #[test]
    fn a_value_outside_the_receivers_range_is_refused_with_its_name() {
        let def = Definition::<LoopAflc>::table();
        let log = log();
        let mut values = Values::from_start(&def.variables);
        let mut model = LoopAflc::initialize(&def.io, &mut values, 0.0, &log).unwrap();
        let length = def.io.measurement[0].from;
        model.plant_values.real[length.first_slot + 1] = f64::NAN;
        let e = model.do_step(&def.io, &mut values, 0.0, 1e-3, &log).unwrap_err();
        assert!(e.message.contains("aflc.length[2]"), "{}", e.message);
    }
}
