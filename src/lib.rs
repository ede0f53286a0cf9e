//! ebweld: electron beam welding simulated with Smoothed Particle Hydrodynamics on the GPU.

pub mod bench;
pub mod case;
pub mod error;
pub mod estimate;
pub mod flow;
pub mod gpu;
pub mod heat;
pub mod neighbours;
pub mod output;
pub mod shared_constants;
pub mod sim;
pub mod sizes;
pub mod sph;
pub mod state;
pub mod study;
pub mod validation;
pub mod weld;

pub use error::{Error, Result};
