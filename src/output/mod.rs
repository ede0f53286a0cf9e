//! Outputs: pictures and plots (PNG).

pub mod canvas;
pub mod plot;
