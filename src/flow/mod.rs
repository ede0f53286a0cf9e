//! Melt flow: weakly compressible SPH (seed eq. 3) on the GPU.

pub mod gpu_types;
pub mod solver;
pub mod stages;

pub use solver::{BatchEnd, FlowFault, FlowInputs, FlowSolver};
