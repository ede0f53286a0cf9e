//! The state every stage shares: the particle lattice built from the case, the particles' GPU
//! buffers, the clock and ledger, and the CPU snapshot read back for outputs and answers.
//! Below heat, flow and the outputs: it depends only on the case and the GPU layer.

pub mod clock;
pub mod lattice;
pub mod particle_state;
pub mod snapshot;

pub use clock::SimState;
pub use lattice::{flags, ParticleSet};
pub use particle_state::ParticleState;
pub use snapshot::Snapshot;
