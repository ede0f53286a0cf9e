//! Melt flow: weakly compressible SPH (seed eq. 3) on the GPU.

pub mod batch;
pub mod gpu_types;
pub mod solver;
pub mod stages;
pub mod wall_list;

pub use batch::BatchEnd;
pub use solver::{FlowFault, FlowInputs, FlowSolver};
