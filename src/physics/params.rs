//! Parameters as plain data, each named once: [`parameter_table!`] writes a parameter
//! struct, its `Default`, and one [`ParamSpec`] per field (symbol, default, validity rule,
//! plausible range, SI unit, description, accessors), as a struct of specs (`SPECS.a1`:
//! a misspelt field is a compile error) and as a table in field order (`TABLE`).
//!
//! The physics knows no FMI: the symbol is MODEL.md's name for the quantity, which the
//! FMUs also use as the variable name; the unit is an [`SiUnit`], which the FMI layer maps
//! onto its declared units with an exhaustive `match` (so a new unit cannot go undeclared).

/// What a parameter must satisfy for the equations to make sense; [`ParamSpec::min`]..
/// [`ParamSpec::max`] is the narrower range an interface accepts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Rule {
    Finite,
    Positive,
    NonNegative,
}

impl Rule {
    /// What `value` fails to be, if it breaks the rule.
    pub fn violated_by(self, value: f64) -> Option<&'static str> {
        match self {
            _ if !value.is_finite() => Some("finite"),
            Rule::Positive if value <= 0.0 => Some("> 0"),
            Rule::NonNegative if value < 0.0 => Some(">= 0"),
            _ => None,
        }
    }
}

/// The SI unit of a parameter (coherent SI, no prefixes).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SiUnit {
    /// Dimensionless.
    One,
    Metre,
    SquareMetre,
    CubicMetre,
    Pascal,
    KilogramPerCubicMetre,
    MetrePerVolt,
    Volt,
    RadianPerSecond,
    /// m³/(s·Pa), a leakage or relief coefficient.
    CubicMetrePerSecondPascal,
    Newton,
    MetrePerSecond,
    NewtonSecondPerMetre,
    NewtonPerMetre,
    Radian,
    Kilogram,
    KilogramSquareMetre,
    MetrePerSecondSquared,
    PascalPerSecond,
}

/// One parameter of the struct `T`.
#[derive(Clone, Copy, Debug)]
pub struct ParamSpec<T> {
    /// MODEL.md's symbol, e.g. `E`, `V_0A` (the FMUs' variable name).
    pub symbol: &'static str,
    /// The field of `T`.
    pub field: &'static str,
    pub default: f64,
    pub rule: Rule,
    /// The range an interface accepts (within [`Self::rule`]): wide enough for any real
    /// machine, narrow enough to refuse a unit slip.
    pub min: f64,
    pub max: f64,
    pub unit: SiUnit,
    pub description: &'static str,
    pub get: fn(&T) -> f64,
    pub set: fn(&mut T, f64),
}

impl<T> ParamSpec<T> {
    /// A row of a hand-written table (the mass and geometry tables, whose array elements
    /// each get a row): the default is read through `get` from `T::default()`, so NaN here.
    #[allow(clippy::too_many_arguments)]
    pub const fn row(
        symbol: &'static str,
        field: &'static str,
        unit: SiUnit,
        rule: Rule,
        [min, max]: [f64; 2],
        description: &'static str,
        get: fn(&T) -> f64,
        set: fn(&mut T, f64),
    ) -> Self {
        ParamSpec { symbol, field, default: f64::NAN, rule, min, max, unit, description, get, set }
    }
}

/// Defines a struct of `f64` parameters from one table (see the module docs):
///
/// ```text
/// parameter_table! {
///     /// docs of the struct
///     #[derive(...)]
///     pub struct Name, specs NameSpecs {
///         /// docs of the field
///         field = default, "symbol", SiUnit variant, Rule variant, [min, max], "description";
///         ...
///     }
/// }
/// ```
macro_rules! parameter_table {
    (
        $(#[$meta:meta])*
        pub struct $name:ident, specs $specs:ident {
            $(
                $(#[$field_meta:meta])*
                $field:ident = $default:expr, $symbol:literal, $unit:ident, $rule:ident, [$min:expr, $max:expr], $text:literal;
            )*
        }
    ) => {
        $(#[$meta])*
        pub struct $name {
            $( $(#[$field_meta])* pub $field: f64, )*
        }

        impl Default for $name {
            fn default() -> Self {
                Self { $( $field: $default, )* }
            }
        }

        #[doc = concat!("The [`ParamSpec`](crate::physics::params::ParamSpec) of each field of [`", stringify!($name), "`], under the field's name.")]
        #[derive(Clone, Copy, Debug)]
        pub struct $specs {
            $( pub $field: $crate::physics::params::ParamSpec<$name>, )*
        }

        impl $name {
            /// Every parameter's spec, by field.
            pub const SPECS: $specs = $specs {
                $(
                    $field: $crate::physics::params::ParamSpec {
                        symbol: $symbol,
                        field: stringify!($field),
                        default: $default,
                        rule: $crate::physics::params::Rule::$rule,
                        min: $min,
                        max: $max,
                        unit: $crate::physics::params::SiUnit::$unit,
                        description: $text,
                        get: |p: &$name| p.$field,
                        set: |p: &mut $name, v: f64| p.$field = v,
                    },
                )*
            };

            /// Every parameter's spec, in field order.
            pub const TABLE: &'static [$crate::physics::params::ParamSpec<$name>] = &[ $( Self::SPECS.$field, )* ];
        }
    };
}

pub(crate) use parameter_table;
