//! The generated model descriptions: consistent with the FMI 2.0 schema's rules
//! and identical to the checked-in `modelDescription/*.xml`.

use stewart::fmi::variables::{Causality, Initial};
use stewart::fmi::Definition;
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
    let definition = Definition::<Trajectory>::table();
    let xml = &models::describe::<Trajectory>().model_description_xml;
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

/// The `<ScalarVariable>` names and causalities in order (index k + 1), and the
/// `<InitialUnknowns>` as (index, dependencies), read back from the generated XML.
fn variables_and_initial_unknowns(xml: &str) -> (Vec<(String, String)>, Vec<(usize, Option<Vec<usize>>)>) {
    let attr = |tag: &str, name: &str| -> Option<String> {
        let start = tag.find(&format!(" {name}=\""))? + name.len() + 3;
        Some(tag[start..].split('"').next()?.to_string())
    };
    let variables = xml
        .split("<ScalarVariable ")
        .skip(1)
        .map(|t| {
            let tag = &t[..t.find('>').unwrap()];
            let tag = format!(" {tag}");
            (attr(&tag, "name").unwrap(), attr(&tag, "causality").unwrap_or_else(|| "local".into()))
        })
        .collect();
    let section = &xml[xml.find("<InitialUnknowns>").expect("no InitialUnknowns")..xml.find("</InitialUnknowns>").unwrap()];
    let unknowns = section
        .split("<Unknown ")
        .skip(1)
        .map(|t| {
            let tag = format!(" {}", &t[..t.find("/>").unwrap()]);
            let index = attr(&tag, "index").unwrap().parse().unwrap();
            let deps = attr(&tag, "dependencies").map(|d| d.split_whitespace().map(|x| x.parse().unwrap()).collect());
            (index, deps)
        })
        .collect();
    (variables, unknowns)
}

#[test]
fn initial_unknowns_name_their_knowns_so_the_loop_has_no_initialization_cycle() {
    for fmu in models::all() {
        let (vars, unknowns) = variables_and_initial_unknowns(&fmu.model_description_xml);
        let id = fmu.model_identifier;
        assert!(!unknowns.is_empty(), "{id}: no InitialUnknowns");
        let name = |k: usize| vars[k - 1].0.as_str();
        for (index, deps) in &unknowns {
            // Absent means "depends on every known, inputs included" (FMI 2.0): a master
            // then sees a loop through every FMU with inputs.
            let deps = deps.as_ref().unwrap_or_else(|| panic!("{id}: {} has no dependencies attribute", name(*index)));
            for &d in deps {
                let causality = vars[d - 1].1.as_str();
                assert!(
                    causality == "input" || causality == "parameter",
                    "{id}: {} depends on {} ({causality}), not a known of Initialization Mode",
                    name(*index),
                    name(d)
                );
            }
            let inputs: Vec<&str> = deps.iter().map(|&d| name(d)).filter(|n| vars.iter().any(|v| v.0 == *n && v.1 == "input")).collect();
            match id {
                // The derivatives of Model Exchange read every input (the valve command
                // drives the spool): no output depends on them, so no loop comes of it.
                "StewartPlatform" if name(*index).starts_with("der(") => {}
                // The plant has no feedthrough: its start state reads only the load inputs.
                "StewartPlatform" => assert!(
                    inputs.iter().all(|n| n.starts_with("wrench_ext[") || n.starts_with("force_cmd[")),
                    "{id}: {} depends on {inputs:?} at initialization",
                    name(*index)
                ),
                "Trajectory" => assert!(inputs.is_empty()),
                // The loop as one FMU has no inputs: its outputs start from parameters only.
                _ if id.starts_with("StewartLoop_") => assert!(inputs.is_empty()),
                // TFL's command follows every input of INTERFACE.md (its legs are coupled
                // through the dynamics); AFLC's and PDFC's, leg by leg, the reference pose
                // and rate and the leg's own measurements, exactly what their directional
                // derivatives are (tests/controller_derivatives.rs).
                "TFL" if name(*index).starts_with("u[") => {
                    for s in ["pose_ref[1]", "pose_ref_dot[3]", "pose_ref_ddot[6]", "length[2]", "pA[4]", "pB[5]"] {
                        assert!(inputs.contains(&s), "{id}: {} does not depend on {s}", name(*index));
                    }
                }
                _ if name(*index).starts_with("u[") => {
                    let leg = &name(*index)[2..];
                    let mut expected: Vec<String> = ["pose_ref", "pose_ref_dot"].iter().flat_map(|a| (1..=6).map(move |k| format!("{a}[{k}]"))).collect();
                    expected.extend(["length", "pA", "pB"].iter().map(|a| format!("{a}[{leg}")));
                    let mut got: Vec<String> = inputs.iter().map(|s| s.to_string()).collect();
                    expected.sort();
                    got.sort();
                    assert_eq!(got, expected, "{id}: {}", name(*index));
                }
                _ => {}
            }
        }
        if id == "StewartPlatform" {
            let p_a1 = vars.iter().position(|v| v.0 == "pA[1]").unwrap() + 1;
            let deps = unknowns.iter().find(|u| u.0 == p_a1).and_then(|u| u.1.clone()).unwrap();
            assert!(deps.iter().any(|&d| name(d) == "wrench_ext[3]"), "the held pressure must depend on the load");
        }
    }
}
