//! `ebweld tune`: the value of one key that gives a target penetration depth. The depth grows
//! with the beam power and falls with its speed, so it is monotonic in such a key: regula falsi
//! with the Illinois correction between the two ends, stopping when the depth is within the
//! tolerance.

use super::{keys, run_point, Point};
use crate::error::{Error, Result};
use crate::gpu::Gpu;
use std::path::Path;

pub struct Tuned {
    pub value: f64,
    pub depth: f64,
    pub runs: Vec<Point>,
    pub converged: bool,
}

#[allow(clippy::too_many_arguments)]
pub fn tune(
    gpu: &Gpu,
    case_path: &str,
    sets: &[String],
    vary: &str,
    target: f64,
    tolerance: f64,
    max_runs: usize,
    out: &Path,
    progress: &dyn Fn(&str),
) -> Result<Tuned> {
    check_target(target, tolerance)?;
    let (key, lo, hi, _) = keys::parse_vary(vary, false)?;
    let text = super::case_text(case_path, sets)?;
    let keys = vec![key.clone()];
    let mut runs: Vec<Point> = Vec::new();
    let eval = |v: f64, runs: &mut Vec<Point>| -> Result<f64> {
        let dir = out.join("runs").join(format!("run_{:02}", runs.len()));
        let p = run_point(gpu, &text, case_path, &keys, &[v], &dir)?;
        let d = p.weld.penetration_depth_m;
        progress(&format!(
            "run {}: {key} = {v:.6}: penetration {:.3} mm (target {:.3} +- {:.3} mm)",
            runs.len() + 1,
            d * 1e3,
            target * 1e3,
            tolerance * 1e3
        ));
        runs.push(p);
        Ok(d - target)
    };
    let (mut a, mut b) = (lo, hi);
    let mut fa = eval(a, &mut runs)?;
    let mut fb = eval(b, &mut runs)?;
    if fa * fb > 0.0 {
        let (v, d) = closest(&runs, target);
        progress(&format!(
            "the target depth is not between the depths at the ends ({:.3} and {:.3} mm): widen the range",
            (fa + target) * 1e3,
            (fb + target) * 1e3
        ));
        return Ok(Tuned {
            value: v,
            depth: d,
            runs,
            converged: false,
        });
    }
    while runs.len() < max_runs {
        if fa.abs() <= tolerance || fb.abs() <= tolerance {
            break;
        }
        let c = (a * fb - b * fa) / (fb - fa);
        let fc = eval(c, &mut runs)?;
        if fc.abs() <= tolerance {
            break;
        }
        // Keep a bracket; halve the weight of an end that stays (Illinois), so it converges
        // from both sides.
        if fc * fb < 0.0 {
            (a, fa) = (b, fb);
        } else {
            fa *= 0.5;
        }
        (b, fb) = (c, fc);
    }
    let (value, depth) = closest(&runs, target);
    let converged = (depth - target).abs() <= tolerance;
    write_runs(out, &key, &runs)?;
    Ok(Tuned {
        value,
        depth,
        runs,
        converged,
    })
}

fn check_target(target: f64, tolerance: f64) -> Result<()> {
    if target.is_nan() || target <= 0.0 {
        return Err(Error::invalid(
            "--target-depth",
            format!("must be > 0, got {target}"),
        ));
    }
    if tolerance.is_nan() || tolerance <= 0.0 {
        return Err(Error::invalid(
            "--tolerance",
            format!("must be > 0, got {tolerance}"),
        ));
    }
    Ok(())
}

/// The run's value and depth that came closest to the target.
fn closest(runs: &[Point], target: f64) -> (f64, f64) {
    runs.iter()
        .min_by(|x, y| {
            (x.weld.penetration_depth_m - target)
                .abs()
                .total_cmp(&(y.weld.penetration_depth_m - target).abs())
        })
        .map(|p| (p.values[0], p.weld.penetration_depth_m))
        .unwrap()
}

/// tune.csv: each run's value and depth.
fn write_runs(out: &Path, key: &str, runs: &[Point]) -> Result<()> {
    let mut csv = format!("run,{key},penetration_depth_m\n");
    for (k, p) in runs.iter().enumerate() {
        csv += &format!(
            "{},{:e},{:.6e}\n",
            k + 1,
            p.values[0],
            p.weld.penetration_depth_m
        );
    }
    std::fs::create_dir_all(out).map_err(|e| Error::Io {
        path: out.display().to_string(),
        source: e,
    })?;
    let path = out.join("tune.csv");
    crate::output::write_atomic(&path, csv.as_bytes())?;
    Ok(())
}
