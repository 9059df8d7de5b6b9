//! Parameters the plant and the controllers share, declared once here so one SSP
//! parameter set feeds them all under the same names, units and ranges: the
//! geometry, the mass properties and the hydraulic parameters (these from the physics'
//! own table, [`HydraulicParams::SPECS`]: symbol, default, range, unit, description).

use crate::fmi::units::{self, Unit, KG, KG_M2, M, M_PER_S2, RAD};
use crate::fmi::{Declarations, RealArray, RealVar, Spec, Values};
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

/// `R_u R_d alpha_u alpha_d z_a l0 stroke`.
pub struct GeometryIo([RealVar; 7]);

impl GeometryIo {
    pub fn declare(d: &mut Declarations) -> Self {
        let g = Geometry::default();
        let third = std::f64::consts::FRAC_PI_3;
        GeometryIo([
            d.real("R_u", parameter(g.r_u, M, 1e-3, 100.0, "Upper joint radius")),
            d.real("R_d", parameter(g.r_d, M, 1e-3, 100.0, "Lower joint radius")),
            d.real("alpha_u", parameter(g.alpha_u, RAD, 0.0, third, "Upper joint pair half-spacing")),
            d.real("alpha_d", parameter(g.alpha_d, RAD, 0.0, third, "Lower joint pair half-spacing")),
            d.real("z_a", parameter(g.z_a, M, -10.0, 10.0, "Upper joint plane above the platform COM")),
            d.real("l0", parameter(g.l0, M, 1e-3, 100.0, "Joint-to-joint leg length at home (mid-stroke)")),
            declare_spec(d, &HYDRAULIC.stroke, HYDRAULIC.stroke.description.to_string()),
        ])
    }

    /// The values in [`Geometry`]'s field order.
    pub fn values(&self, values: &Values) -> [f64; 7] {
        self.0.map(|v| values.get(v))
    }

    pub fn read(&self, values: &Values) -> Geometry {
        let [r_u, r_d, alpha_u, alpha_d, z_a, l0, stroke] = self.values(values);
        Geometry { r_u, r_d, alpha_u, alpha_d, z_a, l0, stroke }
    }
}

/// `m_p I_p[1..3] m_a e_a I_a[1..2] m_b e_b I_b[1..2] g` (`I_x[1]` axial, `I_x[2]` transverse).
pub struct MassIo {
    m_p: RealVar,
    i_p: RealArray,
    m_a: RealVar,
    e_a: RealVar,
    i_a: RealArray,
    m_b: RealVar,
    e_b: RealVar,
    i_b: RealArray,
    g: RealVar,
}

impl MassIo {
    pub fn declare(d: &mut Declarations) -> Self {
        let m = MassProperties::default();
        let axes = ["Platform principal inertia about U x", "Platform principal inertia about U y", "Platform principal inertia about U z"];
        MassIo {
            m_p: d.real("m_p", parameter(m.m_p, KG, 1e-3, 1e6, "Platform mass with payload")),
            i_p: d.real_array("I_p", 3, |k| parameter(m.i_p[k], KG_M2, 1e-6, 1e6, axes[k])),
            m_a: d.real("m_a", parameter(m.m_a, KG, 0.0, 1e5, "Rod + piston mass")),
            e_a: d.real("e_a", parameter(m.e_a, M, 0.0, 100.0, "Rod COM distance from the upper joint")),
            i_a: d.real_array("I_a", 2, |k| {
                parameter(m.i_a[k], KG_M2, 0.0, 1e5, ["Rod inertia, axial", "Rod inertia, transverse"][k])
            }),
            m_b: d.real("m_b", parameter(m.m_b, KG, 0.0, 1e5, "Cylinder (barrel + valve) mass")),
            e_b: d.real("e_b", parameter(m.e_b, M, 0.0, 100.0, "Cylinder COM distance from the lower joint")),
            i_b: d.real_array("I_b", 2, |k| {
                parameter(m.i_b[k], KG_M2, 0.0, 1e5, ["Cylinder inertia, axial", "Cylinder inertia, transverse"][k])
            }),
            g: d.real("g", parameter(-m.gravity.z, M_PER_S2, 0.0, 100.0, "Gravitational acceleration, acting along −z of L")),
        }
    }

    /// The values in declaration order.
    pub fn values(&self, values: &Values) -> [f64; 13] {
        let v = |r: RealVar| values.get(r);
        let a = |r: RealArray, k: usize| values.get(r.at(k));
        [
            v(self.m_p),
            a(self.i_p, 0),
            a(self.i_p, 1),
            a(self.i_p, 2),
            v(self.m_a),
            v(self.e_a),
            a(self.i_a, 0),
            a(self.i_a, 1),
            v(self.m_b),
            v(self.e_b),
            a(self.i_b, 0),
            a(self.i_b, 1),
            v(self.g),
        ]
    }

    pub fn read(&self, values: &Values) -> MassProperties {
        mass_properties(&self.values(values))
    }
}

/// [`MassProperties`] from [`MassIo::values`].
pub fn mass_properties(m: &[f64; 13]) -> MassProperties {
    MassProperties {
        m_p: m[0],
        i_p: [m[1], m[2], m[3]],
        m_a: m[4],
        e_a: m[5],
        i_a: [m[6], m[7]],
        m_b: m[8],
        e_b: m[9],
        i_b: [m[10], m[11]],
        gravity: nalgebra::Vector3::new(0.0, 0.0, -m[12]),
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
