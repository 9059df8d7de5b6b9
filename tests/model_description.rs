//! The generated model descriptions: consistent with the FMI 2.0 schema's rules
//! and identical to the checked-in `modelDescription/*.xml`.

use stewart::fmi2::variables::{Causality, Initial};
use stewart::fmi2::Definition;
use stewart::models::{self, Trajectory};

#[test]
fn checked_in_model_descriptions_are_current() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription");
    for fmu in models::all() {
        let path = dir.join(format!("{}.xml", fmu.model_identifier));
        let checked_in = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            checked_in == fmu.model_description_xml,
            "{} is stale: run `cargo run --release --bin fmu-package` and commit it",
            path.display()
        );
    }
}

#[test]
fn the_guid_is_deterministic_and_follows_the_description() {
    let (a, b) = (models::describe::<Trajectory>(), models::describe::<Trajectory>());
    assert_eq!(a.guid, b.guid);
    assert_eq!(a.model_description_xml, b.model_description_xml);
    let guids: std::collections::HashSet<_> = models::all().into_iter().map(|f| f.guid).collect();
    assert_eq!(guids.len(), models::all().len(), "two FMUs share a GUID");
}

#[test]
fn model_structure_lists_every_output_with_its_one_based_index() {
    let definition = Definition::<Trajectory>::new();
    let xml = &definition.model_description_xml;
    let outputs: Vec<usize> = definition
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(k, _)| k + 1)
        .collect();
    assert!(!outputs.is_empty());
    let section = |tag: &str| {
        let start = xml.find(&format!("<{tag}>")).unwrap_or_else(|| panic!("no <{tag}>"));
        let end = xml.find(&format!("</{tag}>")).unwrap();
        xml[start..end].to_string()
    };
    let listed = |text: &str| -> Vec<usize> {
        text.split("<Unknown index=\"").skip(1).map(|s| s.split('"').next().unwrap().parse().unwrap()).collect()
    };
    assert_eq!(listed(&section("Outputs")), outputs);
    let initial: Vec<usize> = definition
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output && v.initial != Some(Initial::Exact))
        .map(|(k, _)| k + 1)
        .collect();
    assert_eq!(listed(&section("InitialUnknowns")), initial);
    // ScalarVariable k (1-based) is the one with value reference k - 1.
    for (k, v) in definition.variables.iter().enumerate() {
        assert_eq!(v.value_reference as usize, k);
    }
}

#[test]
fn every_unit_used_is_defined_with_its_display_units() {
    for fmu in models::all() {
        let xml = &fmu.model_description_xml;
        for used in xml.split(" unit=\"").skip(1).map(|s| s.split('"').next().unwrap()) {
            assert!(xml.contains(&format!("<Unit name=\"{used}\">")), "{}: unit {used} undefined", fmu.model_identifier);
        }
        for shown in xml.split(" displayUnit=\"").skip(1).map(|s| s.split('"').next().unwrap()) {
            assert!(xml.contains(&format!("<DisplayUnit name=\"{shown}\"")), "display unit {shown} undefined");
        }
    }
}
