//! The FMUs' models: each declares its variables once and maps them onto the
//! physics. One cdylib crate under `fmus/<Name>` exports each.

pub mod aflc;
pub mod controller;
pub mod parameters;
pub mod pdfc;
pub mod stewart_platform;
pub mod tfl;
pub mod trajectory;

pub use aflc::Aflc;
pub use pdfc::Pdfc;
pub use stewart_platform::StewartPlatform;
pub use tfl::Tfl;
pub use trajectory::Trajectory;

use crate::fmi::Model;
use crate::fmi2::{description, Definition};

/// What the packager needs of one FMU.
pub struct FmuDescription {
    pub model_identifier: &'static str,
    pub guid: String,
    pub model_description_xml: String,
    pub documentation_html: String,
}

pub fn describe<M: Model>() -> FmuDescription {
    let definition = Definition::<M>::new();
    FmuDescription {
        model_identifier: M::INFO.model_identifier,
        documentation_html: description::documentation_html::<M>(&definition.variables, &definition.guid),
        guid: definition.guid,
        model_description_xml: definition.model_description_xml,
    }
}

/// Every FMU of the project, in the order the packager builds them.
pub fn all() -> Vec<FmuDescription> {
    vec![
        describe::<Trajectory>(),
        describe::<StewartPlatform>(),
        describe::<Aflc>(),
        describe::<Pdfc>(),
        describe::<Tfl>(),
    ]
}
