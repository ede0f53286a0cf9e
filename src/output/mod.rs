//! Outputs: pictures and plots (PNG).

pub mod canvas;
pub mod colormap;
pub mod plot;
pub mod slices;
pub mod vtk;
