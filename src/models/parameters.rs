//! Parameters the plant and the controllers share, declared once here so one SSP
//! parameter set feeds them all under the same names, units and ranges: the
//! geometry, the mass properties and the hydraulic parameters.

use crate::fmi::units::{self, Unit, KG, KG_M2, M, M_PER_S2, RAD};
use crate::fmi::{Declarations, RealArray, RealVar, Spec, Values};
use crate::fmi::ModelError;
use crate::physics::hydraulics::{HydraulicParamError, HydraulicParams};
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

/// A refused hydraulic parameter, under its FMI name.
pub fn hydraulic_error(e: HydraulicParamError) -> ModelError {
    parameter_error(hydraulic_fmi_name(e.name), e.value, &format!("it must be {}", e.requirement))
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
            d.real("stroke", parameter(g.stroke, M, 1e-3, 100.0, "Full piston stroke (legs range over l0 ± stroke/2)")),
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

/// One hydraulic parameter: FMI name, field name in [`HydraulicParams`], unit, range, text.
pub struct HydraulicSpec {
    pub name: &'static str,
    pub field: &'static str,
    pub unit: Unit,
    pub min: f64,
    pub max: f64,
    pub description: &'static str,
}

macro_rules! hyd {
    ($name:literal, $field:ident, $unit:expr, $min:expr, $max:expr, $desc:literal) => {
        HydraulicSpec { name: $name, field: stringify!($field), unit: $unit, min: $min, max: $max, description: $desc }
    };
}

/// Every hydraulic parameter except `stroke` (shared with the geometry), in the order
/// [`hydraulic_params`] reads them.
pub const HYDRAULIC: [HydraulicSpec; 31] = [
    hyd!("A1", a1, units::M2, 1e-6, 1.0, "Cap-side piston area"),
    hyd!("A2", a2, units::M2, 1e-6, 1.0, "Rod-side annulus area (<= A1)"),
    hyd!("p_s", p_s, units::PA, 1e5, 1e8, "Supply pressure (gauge)"),
    hyd!("p_t", p_t, units::PA, -1e5, 1e7, "Tank pressure (gauge)"),
    hyd!("E", bulk_modulus, units::PA, 1e7, 1e10, "Effective bulk modulus of the oil"),
    hyd!("rho", rho, units::KG_PER_M3, 500.0, 1500.0, "Oil density"),
    hyd!("V_0A", v_0a, units::M3, 1e-7, 1.0, "Dead volume of chamber A incl. line"),
    hyd!("V_0B", v_0b, units::M3, 1e-7, 1.0, "Dead volume of chamber B incl. line"),
    hyd!("C_d", c_d, units::ONE, 0.1, 1.0, "Orifice discharge coefficient"),
    hyd!("w", w, units::M, 1e-4, 1.0, "Area gradient of each valve land"),
    hyd!("xv_max", xv_max, units::M, 1e-5, 0.1, "Spool travel to its limit"),
    hyd!("k_0", k_0, units::M_PER_V, 1e-7, 0.1, "Static spool gain"),
    hyd!("u_max", u_max, units::V, 0.1, 100.0, "Valve command saturation"),
    hyd!("omega_v", omega_v, units::RAD_PER_S, 1.0, 1e5, "Spool natural frequency"),
    hyd!("zeta_v", zeta_v, units::ONE, 0.01, 10.0, "Spool damping ratio"),
    hyd!("C_ip", c_ip, units::M3_PER_S_PA, 0.0, 1e-6, "Internal (cross-piston) leakage coefficient"),
    hyd!("C_ep", c_ep, units::M3_PER_S_PA, 0.0, 1e-6, "External leakage coefficient per chamber"),
    hyd!("F_c", f_c, units::N, 0.0, 1e5, "Coulomb friction"),
    hyd!("F_s", f_s, units::N, 0.0, 1e5, "Static (breakaway) friction"),
    hyd!("v_s", v_s, units::M_PER_S, 1e-5, 10.0, "Stribeck velocity"),
    hyd!("v_eps", v_eps, units::M_PER_S, 1e-6, 1.0, "Velocity scale of the tanh smoothing the Coulomb sign"),
    hyd!("b", b, units::N_S_PER_M, 0.0, 1e6, "Viscous friction"),
    hyd!("p_transition", p_transition, units::PA, 1e2, 1e6, "Laminar-transition pressure drop of a valve land (orifice root regularized below it; proposed)"),
    hyd!("p_cav", p_cav, units::PA, -101325.0, 0.0, "Cavitation pressure (gauge): the bulk modulus vanishes there (proposed)"),
    hyd!("cavitation_band", cavitation_band, units::PA, 1e3, 1e6, "Band above p_cav in which the bulk modulus falls from E to 0 (proposed)"),
    hyd!("relief_margin", relief_margin, units::PA, 0.0, 1e7, "Port relief valves crack at p_s + relief_margin (proposed)"),
    hyd!("relief_gain", relief_gain, units::M3_PER_S_PA, 0.0, 1e-6, "Relief flow per pressure above cracking; 0 disables (proposed)"),
    hyd!("k_stop", k_stop, units::N_PER_M, 1e5, 1e10, "End-stop cushion stiffness outside [0, stroke] (proposed)"),
    hyd!("c_stop", c_stop, units::N_S_PER_M, 0.0, 1e8, "End-stop cushion damping (proposed)"),
    hyd!("stop_damping_depth", stop_damping_depth, units::M, 1e-6, 1e-2, "Penetration over which the cushion damping fades in (proposed)"),
    hyd!("omega_spool_stop", omega_spool_stop, units::RAD_PER_S, 1.0, 1e6, "Natural frequency of the spool's limit spring beyond xv_max (proposed)"),
];

/// The one place that maps a [`HydraulicSpec::field`] name onto [`HydraulicParams`].
fn hydraulic_field<'a>(p: &'a mut HydraulicParams, field: &str) -> &'a mut f64 {
    match field {
        "a1" => &mut p.a1,
        "a2" => &mut p.a2,
        "p_s" => &mut p.p_s,
        "p_t" => &mut p.p_t,
        "bulk_modulus" => &mut p.bulk_modulus,
        "rho" => &mut p.rho,
        "v_0a" => &mut p.v_0a,
        "v_0b" => &mut p.v_0b,
        "c_d" => &mut p.c_d,
        "w" => &mut p.w,
        "xv_max" => &mut p.xv_max,
        "k_0" => &mut p.k_0,
        "u_max" => &mut p.u_max,
        "omega_v" => &mut p.omega_v,
        "zeta_v" => &mut p.zeta_v,
        "c_ip" => &mut p.c_ip,
        "c_ep" => &mut p.c_ep,
        "f_c" => &mut p.f_c,
        "f_s" => &mut p.f_s,
        "v_s" => &mut p.v_s,
        "v_eps" => &mut p.v_eps,
        "b" => &mut p.b,
        "p_transition" => &mut p.p_transition,
        "p_cav" => &mut p.p_cav,
        "cavitation_band" => &mut p.cavitation_band,
        "relief_margin" => &mut p.relief_margin,
        "relief_gain" => &mut p.relief_gain,
        "k_stop" => &mut p.k_stop,
        "c_stop" => &mut p.c_stop,
        "stop_damping_depth" => &mut p.stop_damping_depth,
        "omega_spool_stop" => &mut p.omega_spool_stop,
        _ => unreachable!("unknown hydraulic field {field}"),
    }
}

pub fn hydraulic_default(field: &str) -> f64 {
    *hydraulic_field(&mut HydraulicParams::default(), field)
}

/// The FMI name of a [`HydraulicParams`] field, for error messages.
pub fn hydraulic_fmi_name(field: &str) -> &'static str {
    if field == "stroke" {
        return "stroke";
    }
    HYDRAULIC.iter().find(|s| s.field == field).map(|s| s.name).unwrap_or("a hydraulic parameter")
}


/// The declared range of the hydraulic parameter `name` (FMI name), so an input whose
/// physical range follows from a parameter's (the valve command from `u_max`'s) is
/// declared from the same numbers.
pub fn hydraulic_range(name: &str) -> (f64, f64) {
    let spec = hydraulic_spec(name);
    (spec.min, spec.max)
}

/// The entry of [`HYDRAULIC`] with the FMI name `name`; a name not in it is a bug in a
/// model's declarations.
fn hydraulic_spec(name: &str) -> &'static HydraulicSpec {
    HYDRAULIC.iter().find(|s| s.name == name).unwrap_or_else(|| panic!("no hydraulic parameter {name}"))
}

/// The largest leg force the parameter ranges allow, `A1 p_s` at both maxima (N): the
/// declared range of a commanded leg force, and the scale of the external wrench's.
pub fn largest_leg_force() -> f64 {
    hydraulic_range("A1").1 * hydraulic_range("p_s").1
}

/// Hydraulic parameters of [`HYDRAULIC`], declared with their units and ranges: all
/// of them for the plant, the nominal subset a controller needs for a controller.
pub struct HydraulicIo(Vec<(&'static str, RealVar)>);

impl HydraulicIo {
    /// Declare the parameters `names` (FMI names), in that order; `role` prefixes the
    /// descriptions (the controllers' copies are nominal values).
    pub fn declare(d: &mut Declarations, names: &[&str], role: &str) -> Self {
        HydraulicIo(
            names
                .iter()
                .map(|&name| {
                    let spec = hydraulic_spec(name);
                    let text = if role.is_empty() { spec.description.to_string() } else { format!("{role}: {}", spec.description) };
                    let start = hydraulic_default(spec.field);
                    (spec.field, d.real(spec.name, Spec::parameter(start).unit(spec.unit).range(spec.min, spec.max).describe(text)))
                })
                .collect(),
        )
    }

    /// Every name of [`HYDRAULIC`], in its order.
    pub fn all_names() -> Vec<&'static str> {
        HYDRAULIC.iter().map(|s| s.name).collect()
    }

    /// The declared parameters over the defaults, with the geometry's `stroke`.
    pub fn read(&self, values: &Values, stroke: f64) -> HydraulicParams {
        let mut p = HydraulicParams { stroke, ..HydraulicParams::default() };
        for &(field, var) in &self.0 {
            *hydraulic_field(&mut p, field) = values.get(var);
        }
        p
    }
}
