//! The Trajectory FMU: all of it lives in `stewart::models::trajectory`.
