//! The `StewartLoop_TFL` FMU: its model is `stewart::models::LoopTfl`.
// FMI names the library after the modelIdentifier.
#![allow(non_snake_case)]
stewart::export_fmu!(stewart::models::LoopTfl);
