//! Rigid-body kinematics and the 13-body dynamics (MODEL.md sections 1-2).
