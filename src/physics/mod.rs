//! The plant's physics, as in `docs/MODEL.md`: no FMI knowledge here.

pub mod hydraulics;
pub mod mechanics;
pub mod params;
pub mod plant;
pub mod scalar;
