//! The `StewartLoop_PDFC` FMU: its model is `stewart::models::LoopPdfc`.
// FMI names the library after the modelIdentifier.
#![allow(non_snake_case)]
stewart::export_fmu!(stewart::models::LoopPdfc);
