//! The `StewartLoop_AFLC` FMU: its model is `stewart::models::LoopAflc`.
// FMI names the library after the modelIdentifier.
#![allow(non_snake_case)]
stewart::export_fmu!(stewart::models::LoopAflc);
