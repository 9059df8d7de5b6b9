//! The `Trajectory` FMU: its model is `stewart::models::Trajectory`.
// FMI names the library after the modelIdentifier, so the crate is CamelCase.
#![allow(non_snake_case)]
stewart::export_fmu!(stewart::models::Trajectory);
