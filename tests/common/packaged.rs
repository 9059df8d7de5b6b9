//! The packaged FMUs, for the tests that load them with the `fmi` crate as a tool would
//! (`fmu_import.rs`, `plant_fmu.rs`; included with `#[path]`, so each takes only this).

use std::path::PathBuf;

use fmi::fmi2::import::Fmi2Import;
use fmi::traits::FmiImport;

/// `target/fmu/<id>.fmu`, which must exist (`bash scripts/setup.sh` packages it).
pub fn packaged(id: &str) -> PathBuf {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/fmu").join(format!("{id}.fmu"));
    assert!(path.exists(), "{} is missing: run `bash scripts/setup.sh` first", path.display());
    path
}

/// The value reference of the variable `name` in the FMU's model description.
pub fn value_reference(import: &Fmi2Import, name: &str) -> u32 {
    import
        .model_description()
        .model_variables
        .variables
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("{name} is not in the model description"))
        .value_reference
}
