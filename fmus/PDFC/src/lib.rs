//! The `PDFC` FMU: its model is `stewart::models::Pdfc`.
// FMI names the library after the modelIdentifier, so the crate is upper case.
#![allow(non_snake_case)]
stewart::export_fmu!(stewart::models::Pdfc);
