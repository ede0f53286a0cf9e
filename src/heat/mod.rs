//! Implicit SPH heat conduction with latent heat, on the GPU (seed eq. 5, backward Euler on the
//! enthalpy form).

pub mod gpu_types;
pub mod params;
pub mod solver;
pub mod step_control;

pub use solver::{HeatSolver, StepStats, PASS_TOLERANCE_K};
pub use step_control::StepControl;
