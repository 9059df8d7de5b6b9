//! The parts of `modelDescription.xml` that FMI 2.0 and FMI 3.0 spell alike: numbers,
//! `UnitDefinitions`, `LogCategories`, `DefaultExperiment`, and the names of causality,
//! variability and initial. Each version's writer (`fmi2::description`,
//! `fmi3::description`) holds only what its schema spells its own way.

use serde::Serialize;

use super::logging::Category;
use super::units::Unit;
use super::variables::{Causality, Initial, Variability, Variable};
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
