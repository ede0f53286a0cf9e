//! ebweld: electron beam welding simulated with Smoothed Particle Hydrodynamics on the GPU.

pub mod error;
pub mod gpu;
pub mod neighbours;
pub mod params;
pub mod sph;

pub use error::{Error, Result};
