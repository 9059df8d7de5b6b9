//! The `StewartPlatform` FMU: its model is `stewart::models::StewartPlatform`.
// FMI names the library after the modelIdentifier, so the crate is CamelCase.
#![allow(non_snake_case)]
stewart::export_fmu!(stewart::models::StewartPlatform);
