//! The `AFLC` FMU: its model is `stewart::models::Aflc`.
// FMI names the library after the modelIdentifier, so the crate is upper case.
#![allow(non_snake_case)]
stewart::export_fmu!(stewart::models::Aflc);
