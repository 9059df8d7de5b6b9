//! The one table of a model's variables.
//!
//! A model declares each variable once, through [`Declarations`]; the table that
//! results drives get/set dispatch, the checks on every set, the generated
//! `modelDescription.xml` and the HTML documentation. Value references are assigned
//! in declaration order, one space for all types, so a value reference alone says
//! which variable is meant.

use serde::{Deserialize, Serialize};

use super::units::Unit;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
}

/// A start value, of the variable's own type.
#[derive(Clone, Debug, PartialEq)]
pub enum Start {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

/// One scalar variable, as the model description lists it.
#[derive(Clone, Debug)]
pub struct Variable {
    pub name: String,
    pub value_reference: u32,
    pub var_type: VarType,
    /// Position in the per-type storage of [`Values`].
    pub slot: usize,
    pub causality: Causality,
    pub variability: Variability,
    /// `None` where the standard forbids the attribute (inputs).
    pub initial: Option<Initial>,
    pub start: Option<Start>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub unit: Option<Unit>,
    pub description: String,
    /// Value references of the inputs an output depends on directly (within the
    /// same communication step); empty for outputs without direct feedthrough.
    pub depends_on: Vec<u32>,
    /// Value references of further inputs the output's *initial* value depends on
    /// (read in Initialization Mode only, e.g. a load the start state must hold).
    pub initial_depends_on: Vec<u32>,
    /// The size a solver should scale this variable by (continuous states).
    pub nominal: Option<f64>,
    /// For the derivative of a continuous state: the state's value reference.
    pub derivative_of: Option<u32>,
    /// Where a robust tuning searches this parameter (the description's search space).
    pub search: Option<Search>,
}

/// The scale a tuning searches a range on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scale {
    Linear,
    Log,
}

/// A search coordinate that is not a variable: it sets parameters through
/// `parameter = factor · coordinate^power` (TFL's ω_n: K_p = ω_n², K_d = 1.5 ω_n).
#[derive(Debug, PartialEq)]
pub struct Coordinate {
    pub name: &'static str,
    pub min: f64,
    pub max: f64,
    pub start: f64,
    pub scale: Scale,
    pub description: &'static str,
}

/// Where a robust tuning searches a parameter. The declared `min`/`max` say what the
/// model accepts; this says where a search is worth making, so it is declared apart
/// (written into the description as a tool annotation, `fmi::xml::SearchSpaceXml`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Search {
    /// The parameter itself, from `min` to `max`, starting at its start value.
    Range { min: f64, max: f64, scale: Scale },
    /// The parameter is `factor · coordinate^power`.
    Through { coordinate: &'static Coordinate, factor: f64, power: i32 },
}

impl Search {
    pub const fn log(min: f64, max: f64) -> Self {
        Search::Range { min, max, scale: Scale::Log }
    }

    pub const fn linear(min: f64, max: f64) -> Self {
        Search::Range { min, max, scale: Scale::Linear }
    }

    pub const fn through(coordinate: &'static Coordinate, factor: f64, power: i32) -> Self {
        Search::Through { coordinate, factor, power }
    }
}

impl Variable {
    /// Check a candidate real value against this variable's declared range.
    #[inline]
    pub fn check_real(&self, value: f64) -> Result<(), String> {
        if !value.is_finite() {
            return Err(self.not_finite(value));
        }
        self.check_range(value)
    }

    #[cold]
    #[inline(never)]
    fn not_finite(&self, value: f64) -> String {
        format!("{} = {value}: the value must be finite", self.name)
    }

    /// (Inline: it runs for every value a master sets; the messages are built out of line.)
    #[inline]
    pub fn check_range(&self, value: f64) -> Result<(), String> {
        let below = self.min.is_some_and(|min| value < min);
        let above = self.max.is_some_and(|max| value > max);
        if below || above {
            return Err(self.out_of_range(value));
        }
        Ok(())
    }

    #[cold]
    #[inline(never)]
    fn out_of_range(&self, value: f64) -> String {
        let unit = self.unit.map(|u| u.name).unwrap_or("");
        match (self.min, self.max) {
            (Some(min), _) if value < min => format!("{} = {value} {unit} is below its minimum {min}", self.name),
            (_, Some(max)) => format!("{} = {value} {unit} is above its maximum {max}", self.name),
            _ => unreachable!("called for a value out of its range"),
        }
    }
}

/// What a model says about one variable (or each element of an array) when it
/// declares it. Built with the constructors below and the chained setters.
#[derive(Clone, Debug)]
pub struct Spec {
    causality: Causality,
    variability: Variability,
    initial: Option<Initial>,
    start: Option<f64>,
    min: Option<f64>,
    max: Option<f64>,
    unit: Option<Unit>,
    description: String,
    depends_on: Vec<u32>,
    initial_depends_on: Vec<u32>,
    nominal: Option<f64>,
    derivative_of: Option<u32>,
    search: Option<Search>,
}

impl Spec {
    fn new(causality: Causality, variability: Variability, initial: Option<Initial>) -> Self {
        Spec {
            causality,
            variability,
            initial,
            start: None,
            min: None,
            max: None,
            unit: None,
            description: String::new(),
            depends_on: Vec::new(),
            initial_depends_on: Vec::new(),
            nominal: None,
            derivative_of: None,
            search: None,
        }
    }

    /// A fixed parameter: set before initialization, then constant.
    pub fn parameter(start: f64) -> Self {
        Spec::new(Causality::Parameter, Variability::Fixed, Some(Initial::Exact)).start(start)
    }

    /// A tunable parameter: may also change between communication steps.
    pub fn tunable(start: f64) -> Self {
        Spec::new(Causality::Parameter, Variability::Tunable, Some(Initial::Exact)).start(start)
    }

    /// A continuous input, held constant over each communication step.
    pub fn input(start: f64) -> Self {
        Spec::new(Causality::Input, Variability::Continuous, None).start(start)
    }

    /// A continuous output, calculated by the model.
    pub fn output() -> Self {
        Spec::new(Causality::Output, Variability::Continuous, Some(Initial::Calculated))
    }

    /// A discrete output (changes only at communication points, e.g. a sampled command).
    pub fn discrete_output() -> Self {
        Spec::new(Causality::Output, Variability::Discrete, Some(Initial::Calculated))
    }

    /// A continuous local variable the model calculates: a continuous state or a
    /// state derivative (Model Exchange), readable in every interface type.
    pub fn local() -> Self {
        Spec::new(Causality::Local, Variability::Continuous, Some(Initial::Calculated))
    }

    /// The nominal size of a continuous state (the host's solver scales its error by it).
    pub fn nominal(mut self, nominal: f64) -> Self {
        self.nominal = Some(nominal);
        self
    }

    /// This variable is the time derivative of `state`.
    pub fn derivative_of(mut self, state: RealVar) -> Self {
        self.derivative_of = Some(state.value_reference);
        self
    }

    pub fn start(mut self, start: f64) -> Self {
        self.start = Some(start);
        self
    }

    pub fn unit(mut self, unit: Unit) -> Self {
        self.unit = Some(unit);
        self
    }

    pub fn min(mut self, min: f64) -> Self {
        self.min = Some(min);
        self
    }

    pub fn max(mut self, max: f64) -> Self {
        self.max = Some(max);
        self
    }

    pub fn range(self, min: f64, max: f64) -> Self {
        self.min(min).max(max)
    }

    /// Where a robust tuning searches this parameter.
    pub fn search(mut self, search: Search) -> Self {
        self.search = Some(search);
        self
    }

    pub fn describe(mut self, description: impl Into<String>) -> Self {
        self.description = description.into();
        self
    }

    /// Direct feedthrough: the output depends on these inputs within one step.
    pub fn depends_on(mut self, inputs: &[RealArray]) -> Self {
        self.depends_on = inputs.iter().flat_map(|a| a.value_references()).collect();
        self
    }

    /// The output's initial value (in Initialization Mode) also depends on these
    /// inputs, which it does not follow during steps.
    pub fn initial_depends_on(mut self, inputs: &[RealArray]) -> Self {
        self.initial_depends_on = inputs.iter().flat_map(|a| a.value_references()).collect();
        self
    }
}

/// Where a scalar Real lives in [`Values`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RealVar {
    pub slot: usize,
    pub value_reference: u32,
}

/// A block of consecutive Reals declared as one array `name[1..len]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RealArray {
    pub first_slot: usize,
    pub first_value_reference: u32,
    pub len: usize,
}

impl RealArray {
    pub fn value_references(&self) -> impl Iterator<Item = u32> {
        let first = self.first_value_reference;
        (0..self.len as u32).map(move |k| first + k)
    }

    /// Element `k`, 0-based (the FMI name is 1-based).
    pub fn at(&self, k: usize) -> RealVar {
        assert!(k < self.len, "array element {k} out of 0..{}", self.len);
        RealVar {
            slot: self.first_slot + k,
            value_reference: self.first_value_reference + k as u32,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct IntegerVar {
    pub slot: usize,
    pub value_reference: u32,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BooleanVar {
    pub slot: usize,
    pub value_reference: u32,
}

/// Builds a model's variable table; value references follow declaration order.
#[derive(Default)]
pub struct Declarations {
    variables: Vec<Variable>,
    counts: [usize; 4],
}

impl Declarations {
    pub fn new() -> Self {
        Self::default()
    }

    fn push(&mut self, name: String, var_type: VarType, start: Option<Start>, spec: Spec) -> (usize, u32) {
        assert!(
            self.variables.iter().all(|v| v.name != name),
            "variable {name} declared twice"
        );
        let slot = self.counts[var_type as usize];
        self.counts[var_type as usize] += 1;
        let value_reference = self.variables.len() as u32;
        self.variables.push(Variable {
            name,
            value_reference,
            var_type,
            slot,
            causality: spec.causality,
            variability: spec.variability,
            initial: spec.initial,
            start,
            min: spec.min,
            max: spec.max,
            unit: spec.unit,
            description: spec.description,
            depends_on: spec.depends_on,
            initial_depends_on: spec.initial_depends_on,
            nominal: spec.nominal,
            derivative_of: spec.derivative_of,
            search: spec.search,
        });
        (slot, value_reference)
    }

    pub fn real(&mut self, name: &str, spec: Spec) -> RealVar {
        let start = spec.start.map(Start::Real);
        let (slot, value_reference) = self.push(name.to_string(), VarType::Real, start, spec);
        RealVar { slot, value_reference }
    }

    /// `name[1]` .. `name[len]`; `spec(k)` gives element k (0-based).
    pub fn real_array(&mut self, name: &str, len: usize, spec: impl Fn(usize) -> Spec) -> RealArray {
        let first = self.real(&format!("{name}[1]"), spec(0));
        for k in 1..len {
            self.real(&format!("{name}[{}]", k + 1), spec(k));
        }
        RealArray {
            first_slot: first.slot,
            first_value_reference: first.value_reference,
            len,
        }
    }

    /// An Integer parameter (or input); its start value is the spec's, which must
    /// be a whole number in `i32`'s range (the spec is shared with Reals, so it holds
    /// it as an `f64`, which represents every `i32` exactly).
    pub fn integer(&mut self, name: &str, spec: Spec) -> IntegerVar {
        let start = spec.start.map(|x| {
            assert!(
                x.fract() == 0.0 && x >= f64::from(i32::MIN) && x <= f64::from(i32::MAX),
                "integer variable {name}: start value {x} is not an i32"
            );
            Start::Integer(x as i32)
        });
        let (slot, value_reference) = self.push(name.to_string(), VarType::Integer, start, spec);
        IntegerVar { slot, value_reference }
    }

    pub fn boolean(&mut self, name: &str, start: bool, spec: Spec) -> BooleanVar {
        let (slot, value_reference) =
            self.push(name.to_string(), VarType::Boolean, Some(Start::Boolean(start)), spec);
        BooleanVar { slot, value_reference }
    }

    /// `variable` of another table again, here under `name`: a composite model exposing a
    /// component's variable as its own. Same type, causality, variability, unit, range,
    /// start and description; a new value reference and slot; no dependencies (what an
    /// output depends on is the composite's to say). Returns (slot, value reference).
    pub fn like(&mut self, name: &str, variable: &Variable) -> (usize, u32) {
        let spec = Spec {
            causality: variable.causality,
            variability: variable.variability,
            initial: variable.initial,
            start: None,
            min: variable.min,
            max: variable.max,
            unit: variable.unit,
            description: variable.description.clone(),
            depends_on: Vec::new(),
            initial_depends_on: Vec::new(),
            nominal: variable.nominal,
            derivative_of: None,
            // The component's search space is its own FMU's, under the component's names.
            search: None,
        };
        self.push(name.to_string(), variable.var_type, variable.start.clone(), spec)
    }

    pub fn finish(self) -> Vec<Variable> {
        self.variables
    }
}

/// The current values of all variables, stored per type and indexed by slot.
#[derive(Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Values {
    pub real: Vec<f64>,
    pub integer: Vec<i32>,
    pub boolean: Vec<bool>,
    pub string: Vec<String>,
}

impl Clone for Values {
    fn clone(&self) -> Self {
        Values { real: self.real.clone(), integer: self.integer.clone(), boolean: self.boolean.clone(), string: self.string.clone() }
    }

    /// Field by field into the buffers `self` has (the derived one would build new
    /// ones): a trial copy into a reused scratch `Values` allocates nothing.
    fn clone_from(&mut self, source: &Self) {
        self.real.clone_from(&source.real);
        self.integer.clone_from(&source.integer);
        self.boolean.clone_from(&source.boolean);
        self.string.clone_from(&source.string);
    }
}

impl Values {
    /// Every variable at its start value (zero where it has none, e.g. calculated outputs).
    pub fn from_start(variables: &[Variable]) -> Self {
        let mut values = Values::default();
        for v in variables {
            match (&v.var_type, &v.start) {
                (VarType::Real, Some(Start::Real(x))) => values.real.push(*x),
                (VarType::Real, _) => values.real.push(0.0),
                (VarType::Integer, Some(Start::Integer(x))) => values.integer.push(*x),
                (VarType::Integer, _) => values.integer.push(0),
                (VarType::Boolean, Some(Start::Boolean(x))) => values.boolean.push(*x),
                (VarType::Boolean, _) => values.boolean.push(false),
                (VarType::String, Some(Start::String(x))) => values.string.push(x.clone()),
                (VarType::String, _) => values.string.push(String::new()),
            }
        }
        values
    }

    pub fn get(&self, var: RealVar) -> f64 {
        self.real[var.slot]
    }

    pub fn set(&mut self, var: RealVar, value: f64) {
        self.real[var.slot] = value;
    }

    /// The array's values as a fixed-size array; the caller names the length
    /// (`values.array::<6>(io.u)`), which must be the declared one.
    pub fn array<const N: usize>(&self, array: RealArray) -> [f64; N] {
        assert_eq!(array.len, N, "array of {} elements read as [f64; {N}]", array.len);
        let mut out = [0.0; N];
        out.copy_from_slice(self.slice(array));
        out
    }

    /// The array's values, as many as were declared.
    pub fn slice(&self, array: RealArray) -> &[f64] {
        &self.real[array.first_slot..array.first_slot + array.len]
    }

    #[inline]
    pub fn set_array(&mut self, array: RealArray, value: &[f64]) {
        assert_eq!(array.len, value.len(), "array length mismatch");
        self.real[array.first_slot..array.first_slot + array.len].copy_from_slice(value);
    }

    pub fn integer(&self, var: IntegerVar) -> i32 {
        self.integer[var.slot]
    }

    pub fn boolean(&self, var: BooleanVar) -> bool {
        self.boolean[var.slot]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_integer_takes_its_start_value_from_its_spec() {
        let mut d = Declarations::new();
        let n = d.integer("n", Spec::parameter(7.0).range(0.0, 10.0));
        let variables = d.finish();
        assert_eq!(variables[0].start, Some(Start::Integer(7)));
        assert_eq!(Values::from_start(&variables).integer(n), 7);
    }

    #[test]
    #[should_panic(expected = "is not an i32")]
    fn an_integer_refuses_a_fractional_start_value() {
        Declarations::new().integer("n", Spec::parameter(0.5));
    }

    #[test]
    fn arrays_are_read_with_the_length_the_caller_names() {
        let mut d = Declarations::new();
        let a = d.real_array("a", 3, |k| Spec::parameter(k as f64 + 1.0));
        let values = Values::from_start(&d.finish());
        assert_eq!(values.array::<3>(a), [1.0, 2.0, 3.0]);
        assert_eq!(values.slice(a), &[1.0, 2.0, 3.0]);
        let wrong = std::panic::catch_unwind(|| values.array::<6>(a));
        assert!(wrong.is_err(), "a 3-element array read as [f64; 6] must panic");
    }
}
