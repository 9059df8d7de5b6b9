//! `modelDescription.xml` and `documentation/index.html`, generated from a model's
//! variable table, so the XML can never disagree with what the FMU does.
//!
//! The XML is written through serde + quick-xml from structs that mirror the FMI
//! 2.0 schema. The GUID is a UUID v5 of the description itself (with an empty GUID
//! attribute), so it changes exactly when the description does.

use serde::Serialize;

use crate::fmi::variables::{Causality, Initial, Start, VarType, Variable};
use crate::fmi::xml::{
    self, causality_name, initial_name, real, units_used, variability_name, DefaultExperimentXml, LogCategories,
    SearchSpaceXml, UnitDefinitions, SEARCH_SPACE_TOOL,
};
use crate::fmi::Model;

const GENERATION_TOOL: &str = concat!("stewart ", env!("CARGO_PKG_VERSION"), " (Rust FMI 2.0 CS layer)");

/// Namespace for the GUIDs of this project's FMUs (a fixed, arbitrary UUID).
const GUID_NAMESPACE: uuid::Uuid = uuid::uuid!("6f1d3c2a-8b47-4e0c-9a55-3e0d51e2f0b1");

#[derive(Serialize)]
#[serde(rename = "fmiModelDescription")]
struct FmiModelDescription {
    #[serde(rename = "@fmiVersion")]
    fmi_version: &'static str,
    #[serde(rename = "@modelName")]
    model_name: &'static str,
    #[serde(rename = "@guid")]
    guid: String,
    #[serde(rename = "@description")]
    description: &'static str,
    #[serde(rename = "@version")]
    version: &'static str,
    #[serde(rename = "@generationTool")]
    generation_tool: &'static str,
    #[serde(rename = "@variableNamingConvention")]
    variable_naming_convention: &'static str,
    #[serde(rename = "@numberOfEventIndicators")]
    number_of_event_indicators: u32,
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
    #[serde(rename = "VendorAnnotations", skip_serializing_if = "Option::is_none")]
    vendor_annotations: Option<VendorAnnotations>,
    #[serde(rename = "ModelVariables")]
    model_variables: ModelVariables,
    #[serde(rename = "ModelStructure")]
    model_structure: ModelStructure,
}

/// `<VendorAnnotations>`: the search space of a robust tuning, as one tool's annotation
/// (the schema allows a Tool one element, so the space is one `<SearchSpace>`).
#[derive(Serialize)]
struct VendorAnnotations {
    #[serde(rename = "Tool")]
    tool: Tool,
}

#[derive(Serialize)]
struct Tool {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "SearchSpace")]
    search_space: SearchSpaceXml,
}

/// The capability flags: only what the layer really honours.
#[derive(Serialize)]
struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'static str,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    can_handle_variable_communication_step_size: bool,
    #[serde(rename = "@canInterpolateInputs")]
    can_interpolate_inputs: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: u32,
    #[serde(rename = "@canRunAsynchronuously")]
    can_run_asynchronuously: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    can_not_use_memory_management_functions: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivative")]
    provides_directional_derivative: bool,
}

/// Model Exchange, for a model with continuous states: the same instance layer, the
/// host's solver integrating.
#[derive(Serialize)]
struct ModelExchange {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'static str,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    /// Needed: it is where the model warns about a leg reaching its end stop.
    #[serde(rename = "@completedIntegratorStepNotNeeded")]
    completed_integrator_step_not_needed: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    can_not_use_memory_management_functions: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivative")]
    provides_directional_derivative: bool,
}

#[derive(Serialize)]
struct ModelVariables {
    #[serde(rename = "ScalarVariable")]
    variables: Vec<ScalarVariable>,
}

#[derive(Serialize)]
struct ScalarVariable {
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
    #[serde(rename = "$value")]
    type_element: TypeElement,
}

#[derive(Serialize)]
enum TypeElement {
    Real(RealXml),
    Integer(IntegerXml),
    Boolean(StartOnly),
    String(StartOnly),
}

#[derive(Serialize)]
struct RealXml {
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
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
    /// 1-based index of the state this is the derivative of.
    #[serde(rename = "@derivative", skip_serializing_if = "Option::is_none")]
    derivative: Option<usize>,
}

#[derive(Serialize)]
struct IntegerXml {
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<i64>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<i64>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<i32>,
}

#[derive(Serialize)]
struct StartOnly {
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
}

#[derive(Serialize)]
struct ModelStructure {
    #[serde(rename = "Outputs", skip_serializing_if = "Unknowns::is_empty")]
    outputs: Unknowns,
    #[serde(rename = "Derivatives", skip_serializing_if = "Unknowns::is_empty")]
    derivatives: Unknowns,
    #[serde(rename = "InitialUnknowns", skip_serializing_if = "Unknowns::is_empty")]
    initial_unknowns: Unknowns,
}

#[derive(Serialize)]
struct Unknowns {
    #[serde(rename = "Unknown")]
    unknowns: Vec<UnknownXml>,
}

impl Unknowns {
    fn is_empty(&self) -> bool {
        self.unknowns.is_empty()
    }
}

#[derive(Serialize)]
struct UnknownXml {
    #[serde(rename = "@index")]
    index: usize,
    #[serde(rename = "@dependencies", skip_serializing_if = "Option::is_none")]
    dependencies: Option<String>,
    /// One kind per dependency: `dependent`, the general (nonlinear) one, which is what
    /// the models' equations are (FMI 2.0 allows it everywhere).
    #[serde(rename = "@dependenciesKind", skip_serializing_if = "Option::is_none")]
    dependencies_kind: Option<String>,
}

fn type_element(v: &Variable) -> TypeElement {
    match v.var_type {
        VarType::Real => TypeElement::Real(RealXml {
            unit: v.unit.map(|u| u.name),
            display_unit: v.unit.and_then(|u| u.default_display()),
            min: v.min.map(real),
            max: v.max.map(real),
            nominal: v.nominal.map(real),
            start: match v.start {
                Some(Start::Real(x)) => Some(real(x)),
                _ => None,
            },
            derivative: v.derivative_of.map(|vr| vr as usize + 1),
        }),
        VarType::Integer => TypeElement::Integer(IntegerXml {
            min: v.min.map(|x| x as i64),
            max: v.max.map(|x| x as i64),
            start: match v.start {
                Some(Start::Integer(x)) => Some(x),
                _ => None,
            },
        }),
        VarType::Boolean => TypeElement::Boolean(StartOnly {
            start: match v.start {
                Some(Start::Boolean(x)) => Some(x.to_string()),
                _ => None,
            },
        }),
        VarType::String => TypeElement::String(StartOnly {
            start: match &v.start {
                Some(Start::String(x)) => Some(x.clone()),
                _ => None,
            },
        }),
    }
}

fn model_structure(variables: &[Variable]) -> ModelStructure {
    // `<Unknown index>` is the 1-based position in ModelVariables, which is the
    // value reference plus one (see `Declarations`).
    let index = |vr: u32| vr as usize + 1;
    let index_list = |vrs: &[u32]| Some(vrs.iter().map(|&d| index(d).to_string()).collect::<Vec<_>>().join(" "));
    let unknown = |vr: u32, knowns: &[u32]| UnknownXml {
        index: index(vr),
        dependencies: index_list(knowns),
        dependencies_kind: Some(vec!["dependent"; knowns.len()].join(" ")),
    };
    // Model Exchange: the continuous states are knowns too, and every output is a
    // function of them (a superset again: not every output reads every state).
    let states: Vec<u32> = variables.iter().filter_map(|v| v.derivative_of).collect();
    let outputs = variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| {
            let mut knowns: Vec<u32> = v.depends_on.iter().chain(&states).copied().collect();
            knowns.sort_unstable();
            unknown(v.value_reference, &knowns)
        })
        .collect();
    // A derivative may depend on every state and input: no dependencies attribute.
    let derivatives = variables
        .iter()
        .filter(|v| v.derivative_of.is_some())
        .map(|v| UnknownXml { index: index(v.value_reference), dependencies: None, dependencies_kind: None })
        .collect();
    // Initial unknowns depend on the knowns of Initialization Mode (FMI 2.0, 2.2.8):
    // inputs (those of direct feedthrough and those read only at initialization) and
    // the variables with initial="exact", i.e. every parameter. The tables do not say
    // which parameter an output reads, so all are listed (a superset is allowed; what
    // matters to a master is that an output without feedthrough names no input, so no
    // algebraic loop appears at initialization).
    let parameters: Vec<u32> = variables
        .iter()
        .filter(|v| v.causality == Causality::Parameter && v.initial != Some(Initial::Calculated))
        .map(|v| v.value_reference)
        .collect();
    // Continuous states and their derivatives are initial unknowns of Model Exchange
    // (FMI 2.0, 2.2.8): the start state is computed from the parameters and the load.
    let continuous = |v: &Variable| v.derivative_of.is_some() || states.contains(&v.value_reference);
    let initial_unknowns = variables
        .iter()
        .filter(|v| {
            (v.causality == Causality::Output && v.initial != Some(Initial::Exact))
                || v.causality == Causality::CalculatedParameter
                || continuous(v)
        })
        .map(|v| {
            let mut knowns: Vec<u32> =
                v.depends_on.iter().chain(&v.initial_depends_on).chain(&parameters).copied().collect();
            knowns.sort_unstable();
            knowns.dedup();
            unknown(v.value_reference, &knowns)
        })
        .collect();
    ModelStructure {
        outputs: Unknowns { unknowns: outputs },
        derivatives: Unknowns { unknowns: derivatives },
        initial_unknowns: Unknowns { unknowns: initial_unknowns },
    }
}

fn render(description: &FmiModelDescription) -> String {
    let mut body = String::new();
    let mut serializer = quick_xml::se::Serializer::new(&mut body);
    serializer.indent(' ', 2);
    description.serialize(serializer).expect("the model description serializes");
    format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n")
}

/// The GUID and the text of `modelDescription.xml` for model `M`.
pub fn model_description<M: Model>(variables: &[Variable]) -> (String, String) {
    let mut description = description_without_guid::<M>(variables);
    let guid = format!("{{{}}}", uuid_of(&description));
    description.guid = guid.clone();
    (guid, render(&description))
}

/// The GUID of model `M` as a UUID: v5 of its description rendered with an empty GUID.
pub fn guid_uuid<M: Model>(variables: &[Variable]) -> uuid::Uuid {
    uuid_of(&description_without_guid::<M>(variables))
}

fn uuid_of(without_guid: &FmiModelDescription) -> uuid::Uuid {
    uuid::Uuid::new_v5(&GUID_NAMESPACE, render(without_guid).as_bytes())
}

fn description_without_guid<M: Model>(variables: &[Variable]) -> FmiModelDescription {
    let info = &M::INFO;
    let has_states = variables.iter().any(|v| v.derivative_of.is_some());
    FmiModelDescription {
        fmi_version: "2.0",
        model_name: info.model_identifier,
        guid: String::new(),
        description: info.description,
        version: env!("CARGO_PKG_VERSION"),
        generation_tool: GENERATION_TOOL,
        variable_naming_convention: "structured",
        number_of_event_indicators: 0,
        model_exchange: has_states.then_some(ModelExchange {
            model_identifier: info.model_identifier,
            needs_execution_tool: false,
            completed_integrator_step_not_needed: false,
            can_be_instantiated_only_once_per_process: false,
            can_not_use_memory_management_functions: true,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            provides_directional_derivative: M::PROVIDES_DIRECTIONAL_DERIVATIVE,
        }),
        co_simulation: CoSimulation {
            model_identifier: info.model_identifier,
            needs_execution_tool: false,
            can_handle_variable_communication_step_size: true,
            can_interpolate_inputs: false,
            max_output_derivative_order: 0,
            can_run_asynchronuously: false,
            can_be_instantiated_only_once_per_process: false,
            // Memory comes from Rust's allocator, never the host's callbacks.
            can_not_use_memory_management_functions: true,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            provides_directional_derivative: M::PROVIDES_DIRECTIONAL_DERIVATIVE,
        },
        unit_definitions: UnitDefinitions::of(units_used(variables)),
        log_categories: LogCategories::all(),
        default_experiment: DefaultExperimentXml::of(&info.default_experiment),
        vendor_annotations: SearchSpaceXml::of(variables)
            .map(|search_space| VendorAnnotations { tool: Tool { name: SEARCH_SPACE_TOOL, search_space } }),
        model_variables: ModelVariables {
            variables: variables
                .iter()
                .map(|v| ScalarVariable {
                    name: v.name.clone(),
                    value_reference: v.value_reference,
                    description: xml::with_prefix(&v.description, "fmi2"),
                    causality: causality_name(v.causality),
                    variability: variability_name(v.variability),
                    initial: v.initial.map(initial_name),
                    type_element: type_element(v),
                })
                .collect(),
        },
        model_structure: model_structure(variables),
    }
}

/// What the FMU documentation says of FMI 2.0's calling rules.
const RULES_HTML: &str = r#"<h2>FMI 2.0 calling rules</h2>
<p>A call that is illegal in the instance's state, or whose arguments or values are refused, answers
<code>fmi2Error</code> with the reason through the logger and changes nothing: the instance stays where it was
(FMI 2.0, section 2.1.3, leaves what follows to the master). A step the model cannot complete answers
<code>fmi2Discard</code> (the instance keeps its last good time and outputs; <code>fmi2GetBooleanStatus</code>
(<code>fmi2Terminated</code>) says true) or <code>fmi2Error</code>: then the simulation cannot be continued, and
the instance accepts only <code>fmi2GetXXX</code> (to inquire values), <code>fmi2SetFMUstate</code> (restoring a
state taken before), <code>fmi2Reset</code> and <code>fmi2FreeInstance</code> (and the other FMU-state
functions and <code>fmi2SetDebugLogging</code>); any other call answers <code>fmi2Error</code>.</p>
"#;

/// What the documentation of an FMU with Model Exchange adds: `fmi2SetTime` and the stop time.
const SET_TIME_HTML: &str = r#"<p>In Model Exchange, <code>fmi2SetTime</code> accepts a time past the stop time: CVode as fmusim and fmpy run it
integrates past the end and interpolates back, and both stop at an error. On this plant, stop time 1 s,
fmusim's CVode (no tstop, no maximum step) set the time up to 1.016 s with a valve open and 3.81 s at rest,
fmpy's (maximum step (stop &minus; start)/50) up to 1.004 s. What would advance the FMU past the stop time,
<code>fmi2DoStep</code>, is refused.</p>
"#;

/// `documentation/index.html`: the variables with their units, the equations, and FMI 2.0's calling rules.
pub fn documentation_html<M: Model>(variables: &[Variable], guid: &str) -> String {
    let has_me = variables.iter().any(|v| v.derivative_of.is_some());
    let interfaces = if has_me {
        "Co-Simulation and Model Exchange (no events; sensor noise only in CS)"
    } else {
        "Co-Simulation"
    };
    xml::documentation_html::<M>(
        variables,
        &xml::DocPage {
            prefix: "fmi2",
            interface_line: format!("FMI 2.0 {interfaces}, GUID <code>{guid}</code>"),
            platforms: "<code>binaries/linux64</code> (Linux x86_64) and, where present, <code>binaries/win64</code>",
            rules: if has_me { format!("{RULES_HTML}{SET_TIME_HTML}") } else { RULES_HTML.to_string() },
            tool: GENERATION_TOOL,
        },
    )
}
