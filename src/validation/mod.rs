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

/// The end of a flow-only validation case: no conduction, no ambient pressure, no pictures;
/// `physics` and `flow` are extra lines of those tables.
pub fn flow_only_tail(dx: f64, end: f64, physics: &str, flow: &str) -> String {
    format!(
        "[physics]\nconduction = false\nflow = true\nambient_pressure = 0.0\n{physics}\n\n\
         [numerics]\ndx = {dx}\nend_time = {end}\n\n[flow]\n{flow}\n\n[output]\nslices = false\n"
    )
}
