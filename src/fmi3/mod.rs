//! FMI 3.0 Co-Simulation (and Model Exchange, for a model with continuous states) on
//! the version-neutral engine in [`crate::fmi`], beside the FMI 2.0 layer.
//!
//! The same variable table, seen through FMI 3.0's eyes ([`Layout`]): a group
//! `x[1..n]` whose elements agree in everything but their start value and description
//! becomes one array variable `x` with a `<Dimension>`, named and valued as FMI 3.0
//! wants; a group whose elements differ in unit or range (the pose: m and rad) stays
//! `n` scalars with the table's names, because an FMI 3.0 array has one unit and one
//! range. Every variable keeps the value reference of its (first) element, so a value
//! reference means the same variable in both versions. FMI 3.0 adds the independent
//! variable `time`, after the table's. Continuous states stay scalars, so that each
//! derivative names its state by value reference.
//!
//! What an instance does is the engine's ([`crate::fmi::instance`]: the trial step,
//! all-or-nothing sets, FMU states), checked against this version's own state machine
//! ([`rules`]) and reached through its C boundary ([`boundary`]), with the FMI 3.0
//! instantiation token in every serialized FMU state.
//!
//! - [`rules`]: the FMI 3.0 CS and ME state tables and names, the one table a call is checked against.
//! - [`description`]: `modelDescription.xml` in the FMI 3.0 schema and the documentation page.
//! - [`instance`]: the array-aware get/set over the engine.
//! - [`boundary`]: the `fmi3*` functions and their export table (their names differ
//!   from the other version's, so one library serves both; which one a host uses, the
//!   FMU's modelDescription says).

pub mod boundary;
pub mod description;
pub mod instance;
pub mod rules;

pub use rules::RULES;

use crate::fmi::variables::{Start, VarType, Variable};
use crate::fmi::{Definition, Model, TokenCache};
#[cfg(test)]
use crate::fmi::Declarations;

/// One FMI 3.0 variable: a scalar of the table or an array of consecutive ones.
#[derive(Clone, Debug)]
pub struct Variable3 {
    pub name: String,
    pub value_reference: u32,
    /// The table's variables it stands for (value references), in element order.
    pub elements: Vec<u32>,
    /// `Some(n)` for an array of `n` elements (`<Dimension start="n"/>`).
    pub dimension: Option<usize>,
}

/// The FMI 3.0 view of a model's table.
#[derive(Clone, Debug)]
pub struct Layout {
    pub variables: Vec<Variable3>,
    /// The value reference of the independent variable `time`.
    pub time: u32,
}

/// `("x", k)` for a name `x[k]`.
fn array_element(name: &str) -> Option<(&str, usize)> {
    let open = name.rfind('[')?;
    let inner = name.strip_suffix(']')?.get(open + 1..)?;
    Some((&name[..open], inner.parse().ok()?))
}

/// May `a` and `b` be elements of one FMI 3.0 array (all attributes but start,
/// description and dependencies equal; an array's dependencies are its elements' union,
/// FMI 3.0's dependencies being between whole variables)?
fn same_but_start(a: &Variable, b: &Variable) -> bool {
    a.var_type == b.var_type
        && a.causality == b.causality
        && a.variability == b.variability
        && a.initial == b.initial
        && a.min == b.min
        && a.max == b.max
        && a.unit.map(|u| u.name) == b.unit.map(|u| u.name)
        && a.nominal == b.nominal
        && a.derivative_of.is_none()
        && b.derivative_of.is_none()
        && matches!((&a.start, &b.start), (None, None) | (Some(Start::Real(_)), Some(Start::Real(_))))
}

impl Layout {
    pub fn of(variables: &[Variable]) -> Self {
        // A continuous state stays a scalar: its derivative names it by value reference,
        // and an array state would need an array derivative of the same shape.
        let states: Vec<u32> = variables.iter().filter_map(|v| v.derivative_of).collect();
        let mut out: Vec<Variable3> = Vec::new();
        let mut k = 0;
        while k < variables.len() {
            let v = &variables[k];
            let mut end = k + 1;
            let is_state = states.contains(&v.value_reference);
            if let (Some((base, 1)), false) = (array_element(&v.name), is_state) {
                while end < variables.len()
                    && array_element(&variables[end].name) == Some((base, end - k + 1))
                    && same_but_start(v, &variables[end])
                {
                    end += 1;
                }
                // The whole group `base[1..n]` or nothing: a partial array would rename
                // some elements and not others.
                let group_end = (k + 1..variables.len())
                    .find(|&j| array_element(&variables[j].name).map(|(b, _)| b) != Some(base))
                    .unwrap_or(variables.len());
                if end == group_end && end - k > 1 && v.var_type == VarType::Real {
                    out.push(Variable3 {
                        name: base.to_string(),
                        value_reference: v.value_reference,
                        elements: variables[k..end].iter().map(|e| e.value_reference).collect(),
                        dimension: Some(end - k),
                    });
                    k = end;
                    continue;
                }
            }
            out.push(Variable3 {
                name: v.name.clone(),
                value_reference: v.value_reference,
                elements: vec![v.value_reference],
                dimension: None,
            });
            k += 1;
        }
        Layout { variables: out, time: variables.len() as u32 }
    }

    /// The FMI 3.0 variable with this value reference.
    pub fn variable(&self, value_reference: u32) -> Option<&Variable3> {
        // Sorted by value reference: the table's order.
        self.variables
            .binary_search_by_key(&value_reference, |v| v.value_reference)
            .ok()
            .map(|i| &self.variables[i])
    }

    /// The FMI 3.0 variable a table variable belongs to.
    pub fn containing(&self, table_value_reference: u32) -> &Variable3 {
        let i = self.variables.partition_point(|v| v.value_reference <= table_value_reference);
        &self.variables[i - 1]
    }
}

/// The model's table with its instantiation token and its FMI 3.0 layout; the token
/// is rendered once per library load into `cache` (a static of the FMU's library).
pub fn definition<M: Model>(cache: &TokenCache) -> (Definition<M>, Layout) {
    let mut layout = None;
    let definition = Definition::new(|variables| {
        let l = Layout::of(variables);
        let token = cache.get(|| description::token_uuid::<M>(variables, &l));
        layout = Some(l);
        token
    });
    (definition, layout.expect("the token closure ran"))
}

/// The model's table with its token, computed now (tools and tests).
pub fn definition_now<M: Model>() -> (Definition<M>, Layout) {
    definition::<M>(&TokenCache::new())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::units;
    use crate::fmi::Spec;

    #[test]
    fn uniform_groups_become_arrays_and_mixed_ones_stay_scalars() {
        let mut d = Declarations::new();
        d.real_array("u", 6, |_| Spec::input(0.0).unit(units::V).range(-10.0, 10.0));
        d.real_array("pose", 6, |k| Spec::output().unit(units::pose(k)));
        d.real("g", Spec::parameter(9.81));
        d.real_array("a", 2, |k| Spec::parameter(k as f64));
        let layout = Layout::of(&d.finish());
        let names: Vec<_> = layout.variables.iter().map(|v| (v.name.as_str(), v.dimension)).collect();
        assert_eq!(names[0], ("u", Some(6)));
        assert_eq!(names[1], ("pose[1]", None), "m and rad cannot share one array's unit");
        assert_eq!(names[7], ("g", None));
        assert_eq!(names[8], ("a", Some(2)));
        assert_eq!(layout.variable(0).unwrap().elements, vec![0, 1, 2, 3, 4, 5]);
        assert_eq!(layout.variable(1).map(|v| v.name.as_str()), None, "inside an array");
        assert_eq!(layout.containing(4).name, "u");
        assert_eq!(layout.containing(7).name, "pose[2]");
        assert_eq!(layout.time, 15);
    }
}

