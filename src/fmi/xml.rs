//! The parts of `modelDescription.xml` that FMI 2.0 and FMI 3.0 spell alike: numbers,
//! `UnitDefinitions`, `LogCategories`, `DefaultExperiment`, and the names of causality,
//! variability and initial. Each version's writer (`fmi2::description`,
//! `fmi3::description`) holds only what its schema spells its own way.

use serde::Serialize;

use super::logging::Category;
use super::units::Unit;
use super::variables::{Causality, Coordinate, Initial, Scale, Search, Start, Variability, Variable};
use super::{DefaultExperiment, Model};

/// Numbers as the XML shows them: shortest round-trip form, exponent for the
/// very small and very large.
pub(crate) fn real(x: f64) -> String {
    let a = x.abs();
    if a == 0.0 || (1e-4..1e15).contains(&a) { format!("{x}") } else { format!("{x:e}") }
}

#[derive(Serialize)]
pub(crate) struct UnitDefinitions {
    #[serde(rename = "Unit")]
    units: Vec<UnitXml>,
}

impl UnitDefinitions {
    /// The declarations of `units`, with their SI base exponents and display units.
    pub(crate) fn of(units: Vec<Unit>) -> Self {
        let units = units
            .into_iter()
            .map(|u| UnitXml {
                name: u.name,
                base_unit: BaseUnitXml { kg: u.base.kg, m: u.base.m, s: u.base.s, a: u.base.a, rad: u.base.rad },
                display_units: u.display.iter().map(|d| DisplayUnitXml { name: d.name, factor: real(d.factor) }).collect(),
            })
            .collect();
        UnitDefinitions { units }
    }
}

#[derive(Serialize)]
struct UnitXml {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "BaseUnit")]
    base_unit: BaseUnitXml,
    #[serde(rename = "DisplayUnit")]
    display_units: Vec<DisplayUnitXml>,
}

#[derive(Serialize)]
struct BaseUnitXml {
    #[serde(rename = "@kg", skip_serializing_if = "is_zero")]
    kg: i32,
    #[serde(rename = "@m", skip_serializing_if = "is_zero")]
    m: i32,
    #[serde(rename = "@s", skip_serializing_if = "is_zero")]
    s: i32,
    #[serde(rename = "@A", skip_serializing_if = "is_zero")]
    a: i32,
    #[serde(rename = "@rad", skip_serializing_if = "is_zero")]
    rad: i32,
}

fn is_zero(x: &i32) -> bool {
    *x == 0
}

#[derive(Serialize)]
struct DisplayUnitXml {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@factor")]
    factor: String,
}

#[derive(Serialize)]
pub(crate) struct LogCategories {
    #[serde(rename = "Category")]
    categories: Vec<CategoryXml>,
}

impl LogCategories {
    /// Every category the FMU logs under ([`Category::ALL`]).
    pub(crate) fn all() -> Self {
        LogCategories {
            categories: Category::ALL.iter().map(|c| CategoryXml { name: c.name(), description: c.description() }).collect(),
        }
    }
}

#[derive(Serialize)]
struct CategoryXml {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@description")]
    description: &'static str,
}

#[derive(Serialize)]
pub(crate) struct DefaultExperimentXml {
    #[serde(rename = "@startTime")]
    start_time: String,
    #[serde(rename = "@stopTime")]
    stop_time: String,
    #[serde(rename = "@stepSize")]
    step_size: String,
}

impl DefaultExperimentXml {
    pub(crate) fn of(e: &DefaultExperiment) -> Self {
        DefaultExperimentXml { start_time: real(e.start_time), stop_time: real(e.stop_time), step_size: real(e.step_size) }
    }
}

/// The tool annotation that carries the search space: FMI 2.0's
/// `<VendorAnnotations><Tool name=…>` and FMI 3.0's `<Annotations><Annotation type=…>`
/// hold one `<SearchSpace>` under this name.
pub const SEARCH_SPACE_TOOL: &str = "org.stewart-cosim.tuning";

/// `<SearchSpace>`: where a robust tuning searches the parameters, in declaration order
/// (a coordinate at the place of the first parameter it sets). Top-level, not per
/// variable: FMI 2.0 allows no annotation inside a ScalarVariable.
#[derive(Serialize)]
pub(crate) struct SearchSpaceXml {
    #[serde(rename = "$value")]
    entries: Vec<SearchEntry>,
}

#[derive(Serialize)]
enum SearchEntry {
    /// One parameter searched over its own range.
    Gain(GainXml),
    /// A coordinate that sets parameters (`Sets`).
    Coordinate(CoordinateXml),
}

#[derive(Serialize)]
struct GainXml {
    #[serde(rename = "@variable")]
    variable: String,
    #[serde(rename = "@min")]
    min: String,
    #[serde(rename = "@max")]
    max: String,
    #[serde(rename = "@scale")]
    scale: &'static str,
}

#[derive(Serialize)]
struct CoordinateXml {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@min")]
    min: String,
    #[serde(rename = "@max")]
    max: String,
    #[serde(rename = "@start")]
    start: String,
    #[serde(rename = "@scale")]
    scale: &'static str,
    #[serde(rename = "@description")]
    description: &'static str,
    #[serde(rename = "Sets")]
    sets: Vec<SetsXml>,
}

/// `variable = factor · coordinate^power`.
#[derive(Serialize)]
struct SetsXml {
    #[serde(rename = "@variable")]
    variable: String,
    #[serde(rename = "@factor")]
    factor: String,
    #[serde(rename = "@power")]
    power: i32,
}

fn scale_name(scale: Scale) -> &'static str {
    match scale {
        Scale::Linear => "linear",
        Scale::Log => "log",
    }
}

impl SearchSpaceXml {
    /// The search space the variables declare (`Spec::search`); `None` if they declare none.
    pub(crate) fn of(variables: &[Variable]) -> Option<Self> {
        let mut entries: Vec<SearchEntry> = Vec::new();
        for v in variables {
            match v.search {
                None => {}
                Some(Search::Range { min, max, scale }) => entries.push(SearchEntry::Gain(GainXml {
                    variable: v.name.clone(),
                    min: real(min),
                    max: real(max),
                    scale: scale_name(scale),
                })),
                Some(Search::Through { coordinate, factor, power }) => {
                    let sets = SetsXml { variable: v.name.clone(), factor: real(factor), power };
                    let known = entries.iter_mut().find_map(|e| match e {
                        SearchEntry::Coordinate(c) if c.name == coordinate.name => Some(c),
                        _ => None,
                    });
                    match known {
                        Some(c) => c.sets.push(sets),
                        None => entries.push(SearchEntry::Coordinate(coordinate_xml(coordinate, sets))),
                    }
                }
            }
        }
        (!entries.is_empty()).then_some(SearchSpaceXml { entries })
    }
}

fn coordinate_xml(c: &Coordinate, first: SetsXml) -> CoordinateXml {
    CoordinateXml {
        name: c.name,
        min: real(c.min),
        max: real(c.max),
        start: real(c.start),
        scale: scale_name(c.scale),
        description: c.description,
        sets: vec![first],
    }
}

/// The units the variables use, each once, in order of first use.
pub fn units_used(variables: &[Variable]) -> Vec<Unit> {
    let mut units: Vec<Unit> = Vec::new();
    for u in variables.iter().filter_map(|v| v.unit) {
        if !units.iter().any(|known| known.name == u.name) {
            units.push(u);
        }
    }
    units
}

pub(crate) fn causality_name(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    }
}

pub(crate) fn variability_name(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

pub(crate) fn initial_name(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

/// Model texts (variable descriptions, the equations page) name an FMI function without
/// its version, as `{fmi}DoStep`; each version's writer puts its own prefix in.
pub const FUNCTION_PREFIX: &str = "{fmi}";

/// `text` with the version's function prefix (`fmi2`, `fmi3`) in place of [`FUNCTION_PREFIX`].
pub fn with_prefix(text: &str, prefix: &str) -> String {
    text.replace(FUNCTION_PREFIX, prefix)
}

pub(crate) fn escape(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// What a version's documentation page says of itself.
pub struct DocPage {
    /// The version's function prefix, for [`with_prefix`].
    pub prefix: &'static str,
    /// "FMI x.y <interfaces>, <identity>" (HTML).
    pub interface_line: String,
    /// The binaries folders (HTML).
    pub platforms: &'static str,
    /// The version's calling rules worth a user's knowing (HTML paragraphs, or empty).
    pub rules: String,
    /// The generator, for "generated by".
    pub tool: &'static str,
}

/// `documentation/index.html`: the variables with their units, and the equations.
pub fn documentation_html<M: Model>(variables: &[Variable], page: &DocPage) -> String {
    let info = &M::INFO;
    let mut rows = String::new();
    for v in variables {
        let start = match &v.start {
            Some(Start::Real(x)) => real(*x),
            Some(Start::Integer(x)) => x.to_string(),
            Some(Start::Boolean(x)) => x.to_string(),
            Some(Start::String(x)) => escape(x),
            None => String::new(),
        };
        let range = match (v.min, v.max) {
            (None, None) => String::new(),
            (min, max) => format!(
                "{} … {}",
                min.map(real).unwrap_or_else(|| "−∞".into()),
                max.map(real).unwrap_or_else(|| "∞".into())
            ),
        };
        rows.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            escape(&v.name),
            v.value_reference,
            causality_name(v.causality),
            variability_name(v.variability),
            v.unit.map(|u| u.name).unwrap_or(""),
            start,
            range,
            escape(&with_prefix(&v.description, page.prefix))
        ));
    }
    format!(
        r#"<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>{id}</title>
<style>
body {{ font-family: sans-serif; max-width: 70em; margin: 2em auto; line-height: 1.4; }}
table {{ border-collapse: collapse; font-size: 90%; }}
td, th {{ border: 1px solid #ccc; padding: 0.2em 0.5em; text-align: left; }}
code {{ white-space: nowrap; }}
</style>
</head>
<body>
<h1>{id}</h1>
<p>{description}</p>
<p>{interface_line}, generated by {tool}.
Units are SI throughout; angles in radians (display unit deg).</p>
<p>Platforms: {platforms}
(Windows x86_64): the DLL needs Windows 10 or later, and no runtime beyond the system's own DLLs.</p>
{rules}<h2>Equations</h2>
{equations}
<h2>Variables</h2>
<table>
<tr><th>name</th><th>value reference</th><th>causality</th><th>variability</th><th>unit</th><th>start</th><th>range</th><th>description</th></tr>
{rows}</table>
</body>
</html>
"#,
        id = info.model_identifier,
        interface_line = page.interface_line,
        platforms = page.platforms,
        rules = page.rules,
        description = escape(info.description),
        tool = page.tool,
        equations = with_prefix(info.equations_html, page.prefix),
    )
}
