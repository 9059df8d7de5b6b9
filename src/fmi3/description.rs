//! `modelDescription.xml` in the FMI 3.0 schema, generated from the model's one
//! table through its FMI 3.0 [`Layout`], so it can never disagree with what the
//! FMU does. Serde + quick-xml from structs that mirror the schema, as for FMI 2.0.
//! The instantiation token is a UUID v5 of the description itself (with an empty
//! token), so it changes exactly when the description does.

use serde::Serialize;

use super::{Layout, Variable3};
use crate::fmi::variables::{Causality, Initial, Start, VarType, Variable};
use crate::fmi::xml::{
    causality_name, initial_name, real, units_used, variability_name, DefaultExperimentXml, LogCategories,
    SearchSpaceXml, UnitDefinitions, SEARCH_SPACE_TOOL,
};
use crate::fmi::Model;

const GENERATION_TOOL: &str = concat!("stewart ", env!("CARGO_PKG_VERSION"), " (Rust FMI 3.0 layer)");

/// Namespace for the instantiation tokens (a fixed, arbitrary UUID, not FMI 2.0's).
const TOKEN_NAMESPACE: uuid::Uuid = uuid::uuid!("2b0f3c9e-5d1a-4e8b-a7c6-93f4e1d2b0a8");

#[derive(Serialize)]
#[serde(rename = "fmiModelDescription")]
struct FmiModelDescription {
    #[serde(rename = "@fmiVersion")]
    fmi_version: &'static str,
    #[serde(rename = "@modelName")]
    model_name: &'static str,
    #[serde(rename = "@instantiationToken")]
    instantiation_token: String,
    #[serde(rename = "@description")]
    description: &'static str,
    #[serde(rename = "@version")]
    version: &'static str,
    #[serde(rename = "@generationTool")]
    generation_tool: &'static str,
    #[serde(rename = "@variableNamingConvention")]
    variable_naming_convention: &'static str,
    #[serde(rename = "ModelExchange", skip_serializing_if = "Option::is_none")]
    model_exchange: Option<ModelExchange>,
    #[serde(rename = "CoSimulation")]
    co_simulation: CoSimulation,
    #[serde(rename = "UnitDefinitions")]
    unit_definitions: UnitDefinitions,
    #[serde(rename = "LogCategories")]
    log_categories: LogCategories,
    #[serde(rename = "DefaultExperiment")]
    default_experiment: DefaultExperimentXml,
    #[serde(rename = "ModelVariables")]
    model_variables: ModelVariables,
    #[serde(rename = "ModelStructure")]
    model_structure: ModelStructure,
    #[serde(rename = "Annotations", skip_serializing_if = "Option::is_none")]
    annotations: Option<Annotations>,
}

/// `<Annotations>`: the search space of a robust tuning, as one tool's annotation.
#[derive(Serialize)]
struct Annotations {
    #[serde(rename = "Annotation")]
    annotation: Annotation,
}

#[derive(Serialize)]
struct Annotation {
    #[serde(rename = "@type")]
    kind: &'static str,
    #[serde(rename = "SearchSpace")]
    search_space: SearchSpaceXml,
}

/// The capability flags: only what the layer honours (no event mode, no
/// intermediate updates, no early return, no directional derivatives).
#[derive(Serialize)]
struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'static str,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canGetAndSetFMUState")]
    can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUState")]
    can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivatives")]
    provides_directional_derivatives: bool,
    #[serde(rename = "@providesAdjointDerivatives")]
    provides_adjoint_derivatives: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    can_handle_variable_communication_step_size: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: u32,
    #[serde(rename = "@providesIntermediateUpdate")]
    provides_intermediate_update: bool,
    #[serde(rename = "@canReturnEarlyAfterIntermediateUpdate")]
    can_return_early_after_intermediate_update: bool,
    #[serde(rename = "@hasEventMode")]
    has_event_mode: bool,
}

/// FMI 3.0 Model Exchange, for a model with continuous states (the plant).
#[derive(Serialize)]
struct ModelExchange {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'static str,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canGetAndSetFMUState")]
    can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUState")]
    can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivatives")]
    provides_directional_derivatives: bool,
    #[serde(rename = "@providesAdjointDerivatives")]
    provides_adjoint_derivatives: bool,
    /// Needed: it is where the model warns about a leg reaching its end stop.
    #[serde(rename = "@needsCompletedIntegratorStep")]
    needs_completed_integrator_step: bool,
}

#[derive(Serialize)]
struct ModelVariables {
    #[serde(rename = "$value")]
    variables: Vec<VariableXml>,
}

/// One `<Float64>`, `<Int32>`, `<Boolean>` or `<String>` element.
#[derive(Serialize)]
enum VariableXml {
    Float64(Float64Xml),
    Int32(Int32Xml),
    Boolean(Common),
    String(Common),
}

#[derive(Serialize)]
struct Common {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@description", skip_serializing_if = "String::is_empty")]
    description: String,
    #[serde(rename = "@causality")]
    causality: &'static str,
    #[serde(rename = "@variability")]
    variability: &'static str,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    initial: Option<&'static str>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
}

#[derive(Serialize)]
struct Float64Xml {
    #[serde(flatten)]
    common: Common,
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
    unit: Option<&'static str>,
    #[serde(rename = "@displayUnit", skip_serializing_if = "Option::is_none")]
    display_unit: Option<&'static str>,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<String>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<String>,
    #[serde(rename = "@nominal", skip_serializing_if = "Option::is_none")]
    nominal: Option<String>,
    /// Value reference of the state this is the derivative of.
    #[serde(rename = "@derivative", skip_serializing_if = "Option::is_none")]
    derivative: Option<u32>,
    #[serde(rename = "Dimension", skip_serializing_if = "Option::is_none")]
    dimension: Option<DimensionXml>,
}

#[derive(Serialize)]
struct Int32Xml {
    #[serde(flatten)]
    common: Common,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<i64>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<i64>,
}

#[derive(Serialize)]
struct DimensionXml {
    #[serde(rename = "@start")]
    start: usize,
}

#[derive(Serialize)]
struct ModelStructure {
    #[serde(rename = "$value")]
    unknowns: Vec<UnknownXml>,
}

#[derive(Serialize)]
enum UnknownXml {
    Output(Unknown),
    ContinuousStateDerivative(Unknown),
    InitialUnknown(Unknown),
}

#[derive(Serialize)]
struct Unknown {
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@dependencies", skip_serializing_if = "Option::is_none")]
    dependencies: Option<String>,
    /// One kind per dependency: `dependent`, the general (nonlinear) one.
    #[serde(rename = "@dependenciesKind", skip_serializing_if = "Option::is_none")]
    dependencies_kind: Option<String>,
}

impl Unknown {
    /// With `dependenciesKind` of the same length as `dependencies`, every one `dependent`.
    fn new(value_reference: u32, dependencies: Option<String>) -> Self {
        let dependencies_kind =
            dependencies.as_ref().map(|d| vec!["dependent"; d.split_whitespace().count()].join(" "));
        Unknown { value_reference, dependencies, dependencies_kind }
    }
}

/// The description of an array: the elements' common text before their last ", "
/// (", leg 3", ", x"), or the first element's.
fn array_description(elements: &[&Variable]) -> String {
    let first = &elements[0].description;
    match first.rfind(", ") {
        Some(cut) if elements.iter().all(|e| e.description.get(..cut) == Some(&first[..cut])) => first[..cut].to_string(),
        _ => first.clone(),
    }
}

fn variable_xml(elements: &[&Variable], name: &str, value_reference: u32, dimension: Option<usize>) -> VariableXml {
    let v = elements[0];
    let start = match &v.start {
        Some(Start::Real(_)) => Some(
            elements
                .iter()
                .map(|e| match e.start {
                    Some(Start::Real(x)) => real(x),
                    _ => unreachable!("an array's elements all have real starts (Layout)"),
                })
                .collect::<Vec<_>>()
                .join(" "),
        ),
        Some(Start::Integer(x)) => Some(x.to_string()),
        Some(Start::Boolean(x)) => Some(x.to_string()),
        Some(Start::String(x)) => Some(x.clone()),
        None => None,
    };
    let common = Common {
        name: name.to_string(),
        value_reference,
        description: crate::fmi::xml::with_prefix(&if dimension.is_some() { array_description(elements) } else { v.description.clone() }, "fmi3"),
        causality: causality_name(v.causality),
        variability: variability_name(v.variability),
        initial: v.initial.map(initial_name),
        start,
    };
    match v.var_type {
        VarType::Real => VariableXml::Float64(Float64Xml {
            common,
            unit: v.unit.map(|u| u.name),
            display_unit: v.unit.and_then(|u| u.default_display()),
            min: v.min.map(real),
            max: v.max.map(real),
            nominal: v.nominal.map(real),
            derivative: v.derivative_of,
            dimension: dimension.map(|n| DimensionXml { start: n }),
        }),
        VarType::Integer => VariableXml::Int32(Int32Xml {
            common,
            min: v.min.map(|x| x as i64),
            max: v.max.map(|x| x as i64),
        }),
        VarType::Boolean => VariableXml::Boolean(common),
        VarType::String => VariableXml::String(common),
    }
}

/// Outputs and initial unknowns, as for FMI 2.0, but
/// by value reference of the FMI 3.0 variables, an array once.
fn model_structure(variables: &[Variable], layout: &Layout) -> ModelStructure {
    let knowns = |vrs: &mut dyn Iterator<Item = u32>| {
        let mut list: Vec<u32> = vrs.map(|vr| layout.containing(vr).value_reference).collect();
        list.sort_unstable();
        list.dedup();
        Some(list.iter().map(u32::to_string).collect::<Vec<_>>().join(" "))
    };
    let parameters: Vec<u32> = variables
        .iter()
        .filter(|v| v.causality == Causality::Parameter && v.initial != Some(Initial::Calculated))
        .map(|v| v.value_reference)
        .collect();
    // Model Exchange: the states are knowns of the outputs (a superset, as for FMI 2.0).
    let states: Vec<u32> = variables.iter().filter_map(|v| v.derivative_of).collect();
    let mut unknowns = Vec::new();
    // An array's dependencies: the union of its elements'.
    let depends_on = |v3: &Variable3| v3.elements.iter().flat_map(|&e| variables[e as usize].depends_on.iter().copied()).collect::<Vec<u32>>();
    let initial_depends_on =
        |v3: &Variable3| v3.elements.iter().flat_map(|&e| variables[e as usize].initial_depends_on.iter().copied()).collect::<Vec<u32>>();
    for v3 in layout.variables.iter().filter(|v| variables[v.value_reference as usize].causality == Causality::Output) {
        unknowns.push(UnknownXml::Output(Unknown::new(
            v3.value_reference,
            knowns(&mut depends_on(v3).into_iter().chain(states.iter().copied())),
        )));
    }
    // A derivative may depend on every state and input: no dependencies attribute.
    for v3 in layout.variables.iter().filter(|v| variables[v.value_reference as usize].derivative_of.is_some()) {
        unknowns.push(UnknownXml::ContinuousStateDerivative(Unknown::new(v3.value_reference, None)));
    }
    for v3 in &layout.variables {
        let v = &variables[v3.value_reference as usize];
        let continuous = v.derivative_of.is_some() || states.contains(&v.value_reference);
        let unknown = (v.causality == Causality::Output && v.initial != Some(Initial::Exact))
            || v.causality == Causality::CalculatedParameter
            || continuous;
        if unknown {
            unknowns.push(UnknownXml::InitialUnknown(Unknown::new(
                v3.value_reference,
                knowns(&mut depends_on(v3).into_iter().chain(initial_depends_on(v3)).chain(parameters.iter().copied())),
            )));
        }
    }
    ModelStructure { unknowns }
}

fn render(description: &FmiModelDescription) -> String {
    let mut body = String::new();
    let mut serializer = quick_xml::se::Serializer::new(&mut body);
    serializer.indent(' ', 2);
    description.serialize(serializer).expect("the model description serializes");
    format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n")
}

/// The instantiation token and the text of the FMI 3.0 `modelDescription.xml` for `M`.
///
/// Co-Simulation for every model; Model Exchange too for one with continuous states.
pub fn model_description<M: Model>(variables: &[Variable], layout: &Layout) -> (String, String) {
    let mut description = description_without_token::<M>(variables, layout);
    description.instantiation_token = format!("{{{}}}", uuid_of(&description));
    let token = description.instantiation_token.clone();
    (token, render(&description))
}

/// The instantiation token of `M` as a UUID: v5 of its description rendered with an
/// empty token.
pub fn token_uuid<M: Model>(variables: &[Variable], layout: &Layout) -> uuid::Uuid {
    uuid_of(&description_without_token::<M>(variables, layout))
}

fn uuid_of(without_token: &FmiModelDescription) -> uuid::Uuid {
    uuid::Uuid::new_v5(&TOKEN_NAMESPACE, render(without_token).as_bytes())
}

fn description_without_token<M: Model>(variables: &[Variable], layout: &Layout) -> FmiModelDescription {
    let info = &M::INFO;
    let mut model_variables: Vec<VariableXml> = vec![VariableXml::Float64(Float64Xml {
        common: Common {
            name: "time".into(),
            value_reference: layout.time,
            description: "Simulation time".into(),
            causality: "independent",
            variability: "continuous",
            initial: None,
            start: None,
        },
        unit: Some("s"),
        display_unit: None,
        min: None,
        max: None,
        nominal: None,
        derivative: None,
        dimension: None,
    })];
    for v3 in &layout.variables {
        let elements: Vec<&Variable> = v3.elements.iter().map(|&vr| &variables[vr as usize]).collect();
        model_variables.push(variable_xml(&elements, &v3.name, v3.value_reference, v3.dimension));
    }
    let mut units = units_used(variables);
    if !units.iter().any(|u| u.name == "s") {
        units.push(crate::fmi::units::S);
    }
    FmiModelDescription {
        fmi_version: "3.0",
        model_name: info.model_identifier,
        instantiation_token: String::new(),
        description: info.description,
        version: env!("CARGO_PKG_VERSION"),
        generation_tool: GENERATION_TOOL,
        variable_naming_convention: "structured",
        model_exchange: variables.iter().any(|v| v.derivative_of.is_some()).then_some(ModelExchange {
            model_identifier: info.model_identifier,
            can_be_instantiated_only_once_per_process: false,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            provides_directional_derivatives: M::PROVIDES_DIRECTIONAL_DERIVATIVE,
            provides_adjoint_derivatives: M::PROVIDES_DIRECTIONAL_DERIVATIVE,
            needs_completed_integrator_step: true,
        }),
        co_simulation: CoSimulation {
            model_identifier: info.model_identifier,
            can_be_instantiated_only_once_per_process: false,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            provides_directional_derivatives: M::PROVIDES_DIRECTIONAL_DERIVATIVE,
            provides_adjoint_derivatives: M::PROVIDES_DIRECTIONAL_DERIVATIVE,
            can_handle_variable_communication_step_size: true,
            max_output_derivative_order: 0,
            provides_intermediate_update: false,
            can_return_early_after_intermediate_update: false,
            has_event_mode: false,
        },
        unit_definitions: UnitDefinitions::of(units),
        log_categories: LogCategories::all(),
        default_experiment: DefaultExperimentXml::of(&info.default_experiment),
        model_variables: ModelVariables { variables: model_variables },
        model_structure: model_structure(variables, layout),
        annotations: SearchSpaceXml::of(variables)
            .map(|search_space| Annotations { annotation: Annotation { kind: SEARCH_SPACE_TOOL, search_space } }),
    }
}

/// What the FMU documentation says of FMI 3.0's calling rules.
const RULES_HTML: &str = r#"<h2>FMI 3.0 calling rules</h2>
<p>Variables can be read from <code>fmi3InstantiateCoSimulation</code> / <code>fmi3InstantiateModelExchange</code>
on (in Instantiated, the start values or the values set). After any call returned <code>fmi3Error</code>
(an illegal call for the state, a refused argument or parameter, a failed step) the simulation cannot be
continued (FMI 3.0, section 2.2.3): the instance answers <code>fmi3Error</code> to every call but
<code>fmi3SetFMUState</code> (restoring a state taken before), <code>fmi3Reset</code> and
<code>fmi3FreeInstance</code> (and <code>fmi3FreeFMUState</code>, <code>fmi3DeserializeFMUState</code>, which only hand
back memory or prepare the restore). A discarded <code>fmi3DoStep</code> (<code>fmi3Discard</code>,
terminateSimulation = true) is not an error: the instance keeps its last good state, and an FMU state restored
then lets the importer retry with a shorter step.</p>
"#;

/// What the documentation of an FMU with Model Exchange adds: `fmi3SetTime` and the stop time.
const SET_TIME_HTML: &str = r#"<p>In Model Exchange, <code>fmi3SetTime</code> refuses a time before the last event (initialization counts as
one) and accepts a time past the stop time: CVode as fmusim and fmpy run it integrates past the end and
interpolates back, and both stop at an error. On this plant, stop time 1 s, fmusim's CVode (no tstop, no maximum
step) set the time up to 1.016 s with a valve open and 3.81 s at rest, fmpy's (maximum step (stop &minus;
start)/50) up to 1.004 s. What would advance the FMU past the stop time, <code>fmi3DoStep</code>, is refused.</p>
"#;

/// `documentation/index.html` of the FMI 3.0 FMU: the variables with their units, the
/// equations, and FMI 3.0's calling rules.
pub fn documentation_html<M: Model>(variables: &[Variable], token: &str) -> String {
    let has_me = variables.iter().any(|v| v.derivative_of.is_some());
    let interfaces = if has_me {
        "Co-Simulation and Model Exchange"
    } else {
        "Co-Simulation"
    };
    crate::fmi::xml::documentation_html::<M>(
        variables,
        &crate::fmi::xml::DocPage {
            prefix: "fmi3",
            interface_line: format!(
                "FMI 3.0 {interfaces} (groups x[1..n] of one unit and range are arrays x), instantiation token <code>{token}</code>"
            ),
            platforms: "<code>binaries/x86_64-linux</code> (Linux x86_64) and, where present, <code>binaries/x86_64-windows</code>",
            rules: if has_me { format!("{RULES_HTML}{SET_TIME_HTML}") } else { RULES_HTML.to_string() },
            tool: GENERATION_TOOL,
        },
    )
}
