//! Validation cases with analytic references, shared by the tests and the benchmark.

pub mod cone;
pub mod dambreak;
pub mod dambreak3d;
pub mod erfc_bar;
pub mod materials;
pub mod melt;
pub mod special;
pub mod tank;
pub mod vapour;
