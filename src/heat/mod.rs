//! Implicit SPH heat conduction with latent heat, on the GPU (seed eq. 5, backward Euler on the
//! enthalpy form).

pub mod gpu_types;
pub mod params;
pub mod solver;
pub mod stages;
pub mod step_control;

pub use solver::HeatSolver;
pub use step_control::StepControl;

/// What one heat step reports.
#[derive(Debug, Clone, Copy, Default, serde::Serialize, serde::Deserialize)]
pub struct StepStats {
    /// linear-solver iterations over all passes
    pub iterations: u32,
    pub passes: u32,
    /// |T(H) - solved T| after the last pass (K)
    pub mismatch: f32,
    /// relative residual of the last linear solve
    pub residual: f32,
    /// estimated relative time error of the step (0 when not known: the first step)
    pub time_error: f32,
    /// particles evaporated so far
    pub removed: u32,
    /// the step's length (s)
    pub dt: f32,
    /// linear solves that stopped at `max_iterations` above the tolerance
    pub unconverged_solves: u32,
    /// hottest remaining particle after the step (K); NOT_FINITE_MARK when a value is not finite
    pub max_temperature: f32,
}
