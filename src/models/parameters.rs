//! Parameters the plant and the controllers share, declared once here so one SSP
//! parameter set feeds them all under the same names, units and ranges: the
//! geometry, the mass properties and the hydraulic parameters (these from the physics'
//! own table, [`HydraulicParams::SPECS`]: symbol, default, range, unit, description).

use crate::fmi::units::{self, Unit};
use crate::fmi::{Declarations, RealVar, Spec, Values};
use crate::fmi::ModelError;
use crate::physics::hydraulics::{HydraulicParamError, HydraulicParams, HydraulicSpecs};
use crate::physics::params::{ParamSpec, SiUnit};
use crate::physics::mechanics::{Geometry, MassProperties, MechanicsError};

/// The one form of a refused parameter, in every FMU: `name = value is invalid: why`
/// (the FMI layer adds where and which FMU; see `Instance::invalid_parameters`).
pub fn parameter_error(name: &str, value: f64, why: &str) -> ModelError {
    ModelError::error(format!("{name} = {value} is invalid: {why}"))
}

/// A positive parameter, or its refusal.
pub fn positive(name: &str, value: f64) -> Result<f64, ModelError> {
    if value > 0.0 {
        Ok(value)
    } else {
        Err(parameter_error(name, value, "it must be > 0"))
    }
}

/// A refused hydraulic parameter, under its FMI name (its symbol).
pub fn hydraulic_error(e: HydraulicParamError) -> ModelError {
    parameter_error(e.symbol, e.value, &format!("it must be {}", e.requirement))
}

/// A refused geometry or mass parameter; other mechanics errors as they are.
pub fn mechanics_error(e: MechanicsError) -> ModelError {
    match e {
        MechanicsError::InvalidParameter { name, value, reason } => parameter_error(name, value, reason),
        other => ModelError::error(other.to_string()),
    }
}

fn parameter(start: f64, unit: Unit, min: f64, max: f64, text: &str) -> Spec {
    Spec::parameter(start).unit(unit).range(min, max).describe(text)
}

/// The geometric parameters, one FMI parameter per row of [`Geometry::TABLE`], then
/// `stroke` from the hydraulic parameters' spec (the cylinder's too).
pub struct GeometryIo([RealVar; Geometry::COUNT]);

impl GeometryIo {
    pub fn declare(d: &mut Declarations) -> Self {
        let defaults = Geometry::default();
        let mut vars = Geometry::TABLE
            .iter()
            .map(|spec| d.real(spec.symbol, parameter((spec.get)(&defaults), unit(spec.unit), spec.min, spec.max, spec.description)))
            .collect::<Vec<_>>();
        vars.push(declare_spec(d, &HYDRAULIC.stroke, HYDRAULIC.stroke.description.to_string()));
        GeometryIo(vars.try_into().expect("one variable per geometric parameter"))
    }

    /// The values in [`Geometry::values`]' order.
    pub fn values(&self, values: &Values) -> [f64; Geometry::COUNT] {
        self.0.map(|v| values.get(v))
    }

    pub fn read(&self, values: &Values) -> Geometry {
        Geometry::from_values(&self.values(values))
    }
}

/// The mass parameters, one FMI parameter per row of [`MassProperties::TABLE`] (start:
/// the default's value; `I_p[1..3]` and the like are consecutive, an array in FMI 3.0).
pub struct MassIo([RealVar; MassProperties::COUNT]);

impl MassIo {
    pub fn declare(d: &mut Declarations) -> Self {
        let defaults = MassProperties::default();
        MassIo(MassProperties::TABLE.map(|spec| {
            d.real(spec.symbol, parameter((spec.get)(&defaults), unit(spec.unit), spec.min, spec.max, spec.description))
        }))
    }

    /// The values in [`MassProperties::TABLE`]'s order.
    pub fn values(&self, values: &Values) -> [f64; MassProperties::COUNT] {
        self.0.map(|v| values.get(v))
    }

    pub fn read(&self, values: &Values) -> MassProperties {
        MassProperties::from_values(&self.values(values))
    }
}

/// The declared unit of a physics parameter's [`SiUnit`] (exhaustive: a new unit in the
/// physics does not compile until it is declared here).
pub fn unit(u: SiUnit) -> Unit {
    match u {
        SiUnit::One => units::ONE,
        SiUnit::Metre => units::M,
        SiUnit::SquareMetre => units::M2,
        SiUnit::CubicMetre => units::M3,
        SiUnit::Pascal => units::PA,
        SiUnit::KilogramPerCubicMetre => units::KG_PER_M3,
        SiUnit::MetrePerVolt => units::M_PER_V,
        SiUnit::Volt => units::V,
        SiUnit::RadianPerSecond => units::RAD_PER_S,
        SiUnit::CubicMetrePerSecondPascal => units::M3_PER_S_PA,
        SiUnit::Newton => units::N,
        SiUnit::MetrePerSecond => units::M_PER_S,
        SiUnit::NewtonSecondPerMetre => units::N_S_PER_M,
        SiUnit::NewtonPerMetre => units::N_PER_M,
        SiUnit::Radian => units::RAD,
        SiUnit::Kilogram => units::KG,
        SiUnit::KilogramSquareMetre => units::KG_M2,
        SiUnit::MetrePerSecondSquared => units::M_PER_S2,
        SiUnit::PascalPerSecond => units::PA_PER_S,
    }
}

/// A physics parameter as an FMI parameter: its symbol is the name; start, unit and range
/// are the spec's.
fn declare_spec<T>(d: &mut Declarations, spec: &ParamSpec<T>, description: String) -> RealVar {
    d.real(spec.symbol, Spec::parameter(spec.default).unit(unit(spec.unit)).range(spec.min, spec.max).describe(description))
}

/// The specs of the hydraulic parameters (`HYDRAULIC.p_s.max`, …).
pub const HYDRAULIC: HydraulicSpecs = HydraulicParams::SPECS;

/// Every hydraulic parameter but `stroke` (declared with the geometry, [`GeometryIo`]),
/// in field order: what the plant declares.
pub fn plant_hydraulics() -> Vec<ParamSpec<HydraulicParams>> {
    HydraulicParams::TABLE.iter().filter(|s| s.field != HYDRAULIC.stroke.field).copied().collect()
}

/// The largest leg force the parameter ranges allow, `A1 p_s` at both maxima (N): the
/// declared range of a commanded leg force, and the scale of the external wrench's.
pub fn largest_leg_force() -> f64 {
    HYDRAULIC.a1.max * HYDRAULIC.p_s.max
}

/// Hydraulic parameters declared from their specs ([`HydraulicParams::SPECS`]): all of
/// them for the plant, the nominal subset a controller needs for a controller.
pub struct HydraulicIo(Vec<(ParamSpec<HydraulicParams>, RealVar)>);

impl HydraulicIo {
    /// Declare `specs`, in that order; `role` prefixes the descriptions (the controllers'
    /// copies are nominal values).
    pub fn declare(d: &mut Declarations, specs: &[ParamSpec<HydraulicParams>], role: &str) -> Self {
        let described: Vec<_> = specs
            .iter()
            .map(|s| (*s, if role.is_empty() { s.description.to_string() } else { format!("{role}: {}", s.description) }))
            .collect();
        Self::declare_described(d, &described)
    }

    /// Declare each spec with its own description.
    pub fn declare_described(d: &mut Declarations, specs: &[(ParamSpec<HydraulicParams>, impl AsRef<str>)]) -> Self {
        HydraulicIo(specs.iter().map(|(spec, text)| (*spec, declare_spec(d, spec, text.as_ref().to_string()))).collect())
    }

    /// The declared parameters over the defaults, with the geometry's `stroke`.
    pub fn read(&self, values: &Values, stroke: f64) -> HydraulicParams {
        let mut p = HydraulicParams { stroke, ..HydraulicParams::default() };
        for (spec, var) in &self.0 {
            (spec.set)(&mut p, values.get(*var));
        }
        p
    }
}

#[cfg(test)]
mod tests {
    use crate::fmi::variables::Causality;
    use crate::fmi::Variable;
    use crate::fmi::Definition;
    use crate::models::{StewartPlatform, CONTROLLERS};

    fn parameters(variables: Vec<Variable>) -> Vec<Variable> {
        variables.into_iter().filter(|v| v.causality == Causality::Parameter).collect()
    }

    /// A parameter the plant and a controller share (geometry, nominal hydraulics,
    /// friction, mass) is one declaration: same unit, range and start in every FMU.
    #[test]
    fn parameters_shared_with_the_plant_are_declared_alike() {
        let plant = parameters(Definition::<StewartPlatform>::table().variables);
        for c in CONTROLLERS {
            let mut shared = 0;
            for v in parameters((c.variables)()) {
                let Some(p) = plant.iter().find(|p| p.name == v.name) else { continue };
                shared += 1;
                let unit = |v: &Variable| v.unit.map(|u| u.name);
                assert_eq!((unit(&v), v.min, v.max), (unit(p), p.min, p.max), "{}: {}", c.name, v.name);
                assert_eq!(format!("{:?}", v.start), format!("{:?}", p.start), "{}: start of {}", c.name, v.name);
            }
            // Geometry (7) and the nominal hydraulics (13) at least; friction for PDFC, TFL.
            assert!(shared >= 20, "{} shares only {shared} parameters with the plant", c.name);
        }
    }
}
