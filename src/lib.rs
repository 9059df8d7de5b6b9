//! Hydraulic 6-DOF Stewart platform and its controllers, exported as FMI 2.0
//! Co-Simulation FMUs.
//!
//! - [`physics`]: the plant's equations (MODEL.md), plain Rust, no FMI.
#![deny(unsafe_code)]

pub mod physics;
