//! SPH sums over neighbour lists.

pub mod density;
pub mod kernel;
