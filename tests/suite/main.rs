//! Every integration test, in one binary so that wgpu is linked once: physics against
//! analytic solutions and experiments, the GPU kernels against CPU references, the command
//! line as a user runs it. `cargo test --release --test suite MODULE` runs one file's tests.

mod case_errors;
mod checkpoint;
mod common;
mod density_lattice;
mod faults;
mod flow_dambreak;
mod flow_freezing;
mod flow_melt;
mod flow_multirate;
mod flow_tank;
mod flow_vapour;
mod heat_1d;
mod heat_beam;
mod heat_stefan;
mod heat_surface;
mod independent_readers;
mod limits;
mod memory_estimate;
mod neighbour_search;
mod pictures;
mod weld_cases;
