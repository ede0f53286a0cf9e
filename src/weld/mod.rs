//! Weld answers: what a technologist would otherwise cut and polish a sample for.

pub mod bead;
pub mod fusion;
pub mod metrics;

pub use metrics::{measure, BeamTrack, WeldAnswers};
