//! The plant's physics, as in `../shared/MODEL.md`: no FMI knowledge here.

pub mod hydraulics;
pub mod mechanics;
pub mod plant;
