//! The parts of `modelDescription.xml` that FMI 2.0 and FMI 3.0 spell alike: numbers,
//! `UnitDefinitions`, `LogCategories`, `DefaultExperiment`, and the names of causality,
//! variability and initial. Each version's writer (`fmi2::description`,
//! `fmi3::description`) holds only what its schema spells its own way.

use serde::Serialize;

use super::logging::Category;
use super::units::Unit;
use super::variables::{Causality, Initial, SearchRange, Variability, Variable};
use super::DefaultExperiment;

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

/// The tool name of the search-range annotation (docs/CONTROLLERS.md, "Tuning").
const TUNING_TOOL: &str = "org.stewart-cosim.tuning";

/// `<SearchRange min=".." max=".." log=".."/>`, with `coordinate`, `factor`, `exponent`
/// when the parameter is searched through a shared coordinate.
#[derive(Serialize)]
pub(crate) struct SearchRangeXml {
    #[serde(rename = "@min")]
    min: String,
    #[serde(rename = "@max")]
    max: String,
    #[serde(rename = "@log")]
    log: bool,
    #[serde(rename = "@coordinate", skip_serializing_if = "Option::is_none")]
    coordinate: Option<&'static str>,
    #[serde(rename = "@factor", skip_serializing_if = "Option::is_none")]
    factor: Option<String>,
    #[serde(rename = "@exponent", skip_serializing_if = "Option::is_none")]
    exponent: Option<i32>,
}

/// A variable's `<Annotations>`: FMI 2.0 names the tool in `<Tool name>`, FMI 3.0 in
/// `<Annotation type>`; both hold the same `<SearchRange>`.
#[derive(Serialize)]
pub(crate) struct AnnotationsXml {
    #[serde(rename = "$value")]
    entry: AnnotationXml,
}

#[derive(Serialize)]
enum AnnotationXml {
    Tool {
        #[serde(rename = "@name")]
        name: &'static str,
        #[serde(rename = "SearchRange")]
        search: SearchRangeXml,
    },
    Annotation {
        #[serde(rename = "@type")]
        kind: &'static str,
        #[serde(rename = "SearchRange")]
        search: SearchRangeXml,
    },
}

/// The search-range annotation of `v`, if it declares one, as FMI 2.0 (`fmi3 = false`) or 3.0 spells it.
pub(crate) fn annotations(v: &Variable, fmi3: bool) -> Option<AnnotationsXml> {
    let SearchRange { min, max, log, coordinate } = v.search?;
    let search = SearchRangeXml {
        min: real(min),
        max: real(max),
        log,
        coordinate: coordinate.map(|c| c.0),
        factor: coordinate.map(|c| real(c.1)),
        exponent: coordinate.map(|c| c.2),
    };
    let entry = if fmi3 {
        AnnotationXml::Annotation { kind: TUNING_TOOL, search }
    } else {
        AnnotationXml::Tool { name: TUNING_TOOL, search }
    };
    Some(AnnotationsXml { entry })
}
