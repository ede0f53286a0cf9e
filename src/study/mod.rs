//! Studies over a case: process maps (`sweep`) and regime tuning (`tune`).

pub mod converge;
mod converge_report;
pub mod grid;
pub mod heatmap;
pub mod keys;
pub mod sweep;
pub mod tune;

use crate::error::Result;
use crate::gpu::Gpu;
use crate::sim::run::{run, RunOptions};
use crate::weld::WeldAnswers;
use std::path::Path;

/// The text of a case file with `sets` ("KEY=VALUE", as `--set` gives them) applied.
pub fn case_text(path: &str, sets: &[String]) -> Result<String> {
    let text = crate::case::read_text(path)?;
    keys::apply_sets(text, sets)
}

/// The answers of one run of a case with some keys set.
#[derive(Debug, Clone)]
pub struct Point {
    pub values: Vec<f64>,
    pub weld: WeldAnswers,
    pub peak_temperature: f64,
    pub wall_s: f64,
    pub particles: u64,
}

/// Runs `text` with `keys` set to `values`, writing its outputs (no pictures) under `out`.
pub fn run_point(
    gpu: &Gpu,
    text: &str,
    file: &str,
    keys: &[String],
    values: &[f64],
    out: &Path,
) -> Result<Point> {
    let mut t = text.to_owned();
    for (k, v) in keys.iter().zip(values) {
        t = keys::set(&t, k, *v)?;
    }
    let label: Vec<String> = keys
        .iter()
        .zip(values)
        .map(|(k, v)| format!("{k}={v}"))
        .collect();
    let name = format!("{file} [{}]", label.join(", "));
    let mut case = crate::case::from_str(&t, &name)?;
    case.spec.output.slices = false;
    case.spec.output.vtk = false;
    let opts = RunOptions {
        resume: false,
        out: out.to_owned(),
        quiet: true,
        profile: false,
    };
    let s = run(gpu, case, &opts)?;
    let weld = s
        .weld
        .ok_or_else(|| crate::Error::Other(format!("{file}: a study needs a case with a beam")))?;
    Ok(Point {
        values: values.to_vec(),
        weld,
        peak_temperature: s.peak_temperature,
        wall_s: s.wall_time,
        particles: s.particles as u64,
    })
}
