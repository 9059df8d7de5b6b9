//! What drives the plant over a communication step: valve commands or leg forces, and
//! the external wrench.

use nalgebra::Vector6;

/// How the leg forces are produced.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Actuation {
    /// Servo valves and chambers produce the force (the default).
    Hydraulic,
    /// The commanded forces drive the mechanics directly.
    Force,
}

/// Inputs, held constant over a communication step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inputs {
    /// Valve commands (V).
    pub u: [f64; 6],
    /// Actuator forces for [`Actuation::Force`] (N).
    pub force_cmd: [f64; 6],
    /// External force and torque on the platform at its COM, in L.
    pub wrench: Vector6<f64>,
    pub actuation: Actuation,
}

impl Inputs {
    /// The actuator forces (N) from the part of them the state alone gives (hydraulic:
    /// all of it; force mode: the end-stop cushion, to which the commands add).
    #[inline(always)]
    pub fn leg_forces(&self, state_forces: [f64; 6]) -> [f64; 6] {
        match self.actuation {
            Actuation::Hydraulic => state_forces,
            Actuation::Force => std::array::from_fn(|i| self.force_cmd[i] + state_forces[i]),
        }
    }

    pub fn hydraulic(u: [f64; 6]) -> Self {
        Self { u, force_cmd: [0.0; 6], wrench: Vector6::zeros(), actuation: Actuation::Hydraulic }
    }

    pub fn force(force_cmd: [f64; 6]) -> Self {
        Self { u: [0.0; 6], force_cmd, wrench: Vector6::zeros(), actuation: Actuation::Force }
    }
}
