//! The packaged FMUs, for the tests that load them with the `fmi` crate as a tool would
//! (`fmu_import.rs`, `plant_fmu.rs`; included with `#[path]`, so each takes only this).

use std::path::PathBuf;

use fmi::fmi2::import::Fmi2Import;
use fmi::traits::FmiImport;

/// `target/<folder>/<id>.fmu`, or `None` with the reason printed, so that a fresh clone's
/// `cargo test --release` skips what it has not packaged yet. Under
/// `STEWART_REQUIRE_FMUS=1` (`scripts/test.sh`) a missing FMU fails the test instead.
pub fn packaged_in(folder: &str, id: &str) -> Option<PathBuf> {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target").join(folder).join(format!("{id}.fmu"));
    if path.exists() {
        return Some(path);
    }
    let why = format!(
        "{} is missing: run `cargo run --release --bin fmu-package` (or `bash scripts/setup.sh`) first",
        path.display()
    );
    assert!(std::env::var_os("STEWART_REQUIRE_FMUS").is_none(), "{why}");
    eprintln!("SKIPPED: {why}");
    None
}

/// `target/fmu/<id>.fmu` (FMI 2.0), as [`packaged_in`].
#[allow(dead_code)]
pub fn packaged(id: &str) -> Option<PathBuf> {
    packaged_in("fmu", id)
}

#[allow(dead_code)]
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
