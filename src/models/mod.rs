//! The FMUs' models: each declares its variables once and maps them onto the
//! physics. One cdylib crate under `fmus/<Name>` exports each.

pub mod controller;
pub mod parameters;
pub mod stewart_loop;
pub mod stewart_platform;
pub mod trajectory;

pub use stewart_loop::StewartLoop;
pub use stewart_platform::StewartPlatform;
pub use trajectory::Trajectory;

/// The controllers, once: a row `module: Type` is the law `crate::control::module::Type`
/// (`src/control/module.rs`) and its model (`src/models/module.rs`, which defines
/// `models::Type`). The row declares both modules and their `pub use`, the registry
/// entry in [`CONTROLLERS`] and with it the loop FMU `StewartLoop_<ID>`; `fmu-package`
/// writes the loop's crate. `crate::controllers!(m)` calls the macro `m` with the rows.
#[doc(hidden)]
#[macro_export]
macro_rules! controllers {
    ($then:ident) => {
        $then! {
            aflc: Aflc,
            pdfc: Pdfc,
            tfl: Tfl,
        }
    };
}

macro_rules! controller_models {
    ($($module:ident: $Type:ident,)*) => {
        $( pub mod $module; pub use $module::$Type; )*

        /// Every controller FMU, in the order the packager builds them (the rows of
        /// [`controllers!`](crate::controllers)). SSP files and the report (Python) find
        /// the controllers from the generated `modelDescription/*.xml`.
        pub const CONTROLLERS: &[ControllerEntry] = &[
            $( ControllerEntry::of::<crate::control::$module::$Type>(stringify!($Type)), )*
        ];
    };
}
crate::controllers!(controller_models);

use crate::control::{Loop, Sampled};
use crate::fmi::variables::{Start, VarType};
use crate::fmi::{Model, ModelError, Values, Variable};
use crate::fmi::Definition;
use controller::{Controller, ControllerModel};

/// What the packager needs of one FMU.
pub struct FmuDescription {
    pub model_identifier: &'static str,
    pub guid: String,
    pub model_description_xml: String,
    pub documentation_html: String,
    /// Its variable table (docs/INTERFACE.md's lists are generated from it).
    pub variables: Vec<Variable>,
}

pub fn describe<M: Model>() -> FmuDescription {
    let definition = Definition::<M>::table();
    let (guid, model_description_xml) = crate::fmi2::description::model_description::<M>(&definition.variables);
    FmuDescription {
        model_identifier: M::INFO.model_identifier,
        documentation_html: crate::fmi2::description::documentation_html::<M>(&definition.variables, &guid),
        guid,
        model_description_xml,
        variables: definition.variables,
    }
}

/// The FMI 3.0 description of one FMU (`guid` holds its instantiation token).
pub fn describe_fmi3<M: Model>() -> FmuDescription {
    let definition = Definition::<M>::table();
    let layout = crate::fmi3::Layout::of(&definition.variables);
    let (token, model_description_xml) = crate::fmi3::description::model_description::<M>(&definition.variables, &layout);
    FmuDescription {
        model_identifier: M::INFO.model_identifier,
        documentation_html: crate::fmi3::description::documentation_html::<M>(&definition.variables, &token),
        guid: token,
        model_description_xml,
        variables: definition.variables,
    }
}

/// One controller FMU, as the packager, the tests and tools see it without its type.
/// A new controller is its law (`src/control/`), its model (a [`ControllerModel`]
/// impl in `src/models/`), one row in [`controllers!`](crate::controllers) and its
/// crate under `fmus/`.
pub struct ControllerEntry {
    /// The modelIdentifier: the FMU's name, its crate under `fmus/` and its library.
    pub name: &'static str,
    /// The law's type as `crate::control` exports it (the loop crate names it).
    pub law_type: &'static str,
    /// The modelIdentifier of its closed loop as one FMU, `StewartLoop_<name>`.
    pub loop_name: &'static str,
    /// The loop FMU's descriptions, FMI 2.0 and 3.0.
    pub describe_loop: fn() -> FmuDescription,
    pub describe_loop_fmi3: fn() -> FmuDescription,
    /// One line on what the law is (the modelDescription's `description`).
    pub description: &'static str,
    /// Its model description and documentation (for `fmu-package`).
    pub describe: fn() -> FmuDescription,
    /// The same for FMI 3.0.
    pub describe_fmi3: fn() -> FmuDescription,
    /// Its declared variables.
    pub variables: fn() -> Vec<Variable>,
    /// The law the FMU builds from its start values with the parameters `set` (by FMI
    /// name; integers as their value) changed, in a [`Loop`] a master without FMI (the
    /// closed-loop tests) samples. Values are not range-checked as an FMU would; the
    /// law's own checks hold.
    pub law: fn(set: &[(&str, f64)]) -> Result<Box<dyn Sampled>, ModelError>,
    /// The timing contract of `models::controller` on this model (a unit test).
    #[cfg(test)]
    pub(crate) check_timing: fn(),
}

impl ControllerEntry {
    pub const fn of<L: ControllerModel>(law_type: &'static str) -> Self {
        ControllerEntry {
            name: L::INFO.model_identifier,
            law_type,
            loop_name: <StewartLoop<L> as Model>::INFO.model_identifier,
            describe_loop: describe::<StewartLoop<L>>,
            describe_loop_fmi3: describe_fmi3::<StewartLoop<L>>,
            description: L::INFO.description,
            describe: describe::<Controller<L>>,
            describe_fmi3: describe_fmi3::<Controller<L>>,
            variables: variables::<Controller<L>>,
            law: law::<L>,
            #[cfg(test)]
            check_timing: controller::tests::timing_contract::<L>,
        }
    }

    /// The start value of the real or integer variable `name`.
    pub fn start(&self, name: &str) -> Option<f64> {
        (self.variables)().into_iter().find(|v| v.name == name).and_then(|v| match v.start {
            Some(Start::Real(x)) => Some(x),
            Some(Start::Integer(k)) => Some(k.into()),
            _ => None,
        })
    }
}

/// The registry entry of the controller `name`.
pub fn controller(name: &str) -> Option<&'static ControllerEntry> {
    CONTROLLERS.iter().find(|c| c.name == name)
}

fn variables<M: Model>() -> Vec<Variable> {
    Definition::<M>::table().variables
}

fn law<L: ControllerModel>(set: &[(&str, f64)]) -> Result<Box<dyn Sampled>, ModelError> {
    let definition = Definition::<Controller<L>>::table();
    let mut values = Values::from_start(&definition.variables);
    for &(name, value) in set {
        let unknown = || ModelError::error(format!("{}: no parameter {name}", L::INFO.model_identifier));
        let v = definition.variables.iter().find(|v| v.name == name).ok_or_else(unknown)?;
        match v.var_type {
            VarType::Real => values.real[v.slot] = value,
            VarType::Integer => values.integer[v.slot] = value as i32,
            _ => return Err(unknown()),
        }
    }
    let io = &definition.io;
    let law = L::build(&io.law, io.common.params(&values)?, &values)?;
    Ok(Box::new(Loop::new(law)))
}

/// Every FMU of the project, in the order the packager builds them: the models, then the
/// closed loop of each controller as one FMU (`StewartLoop_<CTRL>`).
pub fn all() -> Vec<FmuDescription> {
    let mut all = vec![describe::<Trajectory>(), describe::<StewartPlatform>()];
    all.extend(CONTROLLERS.iter().map(|c| (c.describe)()));
    all.extend(CONTROLLERS.iter().map(|c| (c.describe_loop)()));
    all
}

/// Every FMU of the project as FMI 3.0 (the plant: Co-Simulation and Model Exchange), same order.
pub fn all_fmi3() -> Vec<FmuDescription> {
    let mut all = vec![describe_fmi3::<Trajectory>(), describe_fmi3::<StewartPlatform>()];
    all.extend(CONTROLLERS.iter().map(|c| (c.describe_fmi3)()));
    all.extend(CONTROLLERS.iter().map(|c| (c.describe_loop_fmi3)()));
    all
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each registry entry is an FMU: a crate under `fmus/` whose library is named after
    /// it and exports its model, a checked-in description, a law that runs from its start
    /// values and refuses a parameter it does not have.
    #[test]
    fn every_registered_controller_has_its_crate_description_and_law() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
        let mut names: Vec<&str> = CONTROLLERS.iter().map(|c| c.name).collect();
        names.dedup();
        assert_eq!(names.len(), CONTROLLERS.len(), "a controller is registered twice");
        for c in CONTROLLERS {
            let manifest = std::fs::read_to_string(root.join("fmus").join(c.name).join("Cargo.toml")).unwrap_or_default();
            assert!(manifest.contains(&format!("name = \"{}\"", c.name)), "fmus/{}/Cargo.toml: no crate named {}", c.name, c.name);
            let lib = std::fs::read_to_string(root.join("fmus").join(c.name).join("src/lib.rs")).unwrap_or_default();
            assert!(lib.contains("export_fmu!"), "fmus/{}/src/lib.rs exports no FMU", c.name);
            let xml = std::fs::read_to_string(root.join("modelDescription").join(format!("{}.xml", c.name))).unwrap_or_default();
            assert!(xml.contains(&format!("modelName=\"{}\"", c.name)), "modelDescription/{}.xml missing", c.name);
            assert!(all().iter().any(|f| f.model_identifier == c.name));
            let loop_lib = std::fs::read_to_string(root.join("fmus").join(c.loop_name).join("src/lib.rs")).unwrap_or_default();
            assert!(loop_lib.contains(&format!("StewartLoop<stewart::control::{}>", c.law_type)), "fmus/{}: run fmu-package to write the loop's crate", c.loop_name);
            assert!(all().iter().any(|f| f.model_identifier == c.loop_name));
            let home = controller::home_inputs();
            let mut law = (c.law)(&[]).unwrap_or_else(|e| panic!("{}: {}", c.name, e.message));
            let u = law.sample(0.0, &crate::control::Reference::home(), &home).unwrap().u;
            assert!(u.iter().all(|u| u.abs() < 0.05), "{} at home: {u:?}", c.name);
            assert!((c.law)(&[("no_such_parameter", 1.0)]).is_err());
        }
    }
}
