//! `ebweld converge`: a case at several particle spacings, coarsest first (dx, dx/R, dx/R^2,
//! ...), each run as a sweep point is, with every weld answer's observed order, its Richardson
//! extrapolation and the estimated error of the finest level: the weld's speed against error.
//!
//! With three or more levels the order comes from the last three, p = ln(d1/d2) / ln R (d1, d2
//! the last two changes), the extrapolation is a + d2 / (R^p - 1), and the error of the finest
//! level is Roache's grid convergence index, 1.25 |d2| / (R^p - 1). Where the last two changes
//! differ in sign the answers are not in their asymptotic range: no order, and the error is
//! bounded by 3 |largest change| (Roache's safety factor for two grids). Two levels assume
//! first order with the same factor 3.

use super::{keys, run_point, Point};
use crate::error::{Error, Result};
use crate::gpu::Gpu;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The answers a level reports, by their summary keys.
pub const ANSWERS: [&str; 8] = [
    "penetration_depth_m",
    "width_m",
    "fusion_area_m2",
    "gap_bridged_fraction",
    "evaporated_mass_kg",
    "peak_temperature_K",
    "top_underfill_m",
    "bead_top_width_m",
];

/// Safety factors of the grid convergence index: three or more grids, two grids (or no order).
const SAFETY_ORDERED: f64 = 1.25;
const SAFETY_UNORDERED: f64 = 3.0;
/// Observed orders are used within these bounds: outside them the three levels are not in the
/// asymptotic range and an extrapolation with such an order would be wild.
const ORDER_RANGE: (f64, f64) = (0.5, 4.0);

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Level {
    pub dx_m: f64,
    pub particles: u64,
    pub wall_time_s: f64,
    pub answers: BTreeMap<String, f64>,
    /// the beam's spot radius over this level's dx
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cone_radius_spacings: Option<f64>,
}

#[derive(Debug, Clone, Serialize)]
pub struct Extrapolated {
    /// Richardson's extrapolation to dx -> 0
    pub value: f64,
    /// estimated error of the finest level (same unit as the answer)
    pub error: f64,
    /// the same relative to the extrapolated value
    pub relative_error: f64,
    /// observed order (absent with two levels or answers that are not monotone)
    pub order: Option<f64>,
    /// the three finest levels change in one direction
    pub monotone: bool,
    /// the observed order lies in the plausible range: the changes shrink as dx does, so the
    /// extrapolation and its error mean what they say. When false they are a rough bound only:
    /// refine further.
    pub asymptotic: bool,
}

#[derive(Debug, Clone, Serialize)]
pub struct Study {
    pub case: String,
    /// FNV-1a of the case text after --set: a re-run keeps the levels of the same study only
    pub case_hash: String,
    pub ratio: f64,
    pub levels: Vec<Level>,
    /// levels that failed, with their exit status and error (the others go on)
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub failed: Vec<FailedLevel>,
    pub extrapolated: BTreeMap<String, Extrapolated>,
    /// with --target-error: the spacing that meets it, if a level did
    #[serde(skip_serializing_if = "Option::is_none")]
    pub recommended_dx_m: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub target_error: Option<f64>,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct FailedLevel {
    pub dx_m: f64,
    pub exit_status: i32,
    pub error: String,
}

/// Extrapolation of one answer over levels of spacing ratio `ratio` (coarsest first).
pub fn extrapolate(values: &[f64], ratio: f64) -> Option<Extrapolated> {
    let n = values.len();
    if n < 2 {
        return None;
    }
    let fine = values[n - 1];
    let rel = |e: f64, v: f64| if v != 0.0 { e / v.abs() } else { e };
    let d2 = fine - values[n - 2];
    if n == 2 {
        let error = SAFETY_UNORDERED * d2.abs() / (ratio - 1.0);
        return Some(Extrapolated {
            value: fine + d2 / (ratio - 1.0),
            error,
            relative_error: rel(error, fine),
            order: None,
            monotone: true,
            asymptotic: false,
        });
    }
    let d1 = values[n - 2] - values[n - 3];
    if d2 == 0.0 {
        return Some(Extrapolated {
            value: fine,
            error: 0.0,
            relative_error: 0.0,
            order: None,
            monotone: d1 == 0.0 || d1.signum() == d2.signum(),
            asymptotic: d1 == 0.0,
        });
    }
    if d1 * d2 <= 0.0 {
        let error = SAFETY_UNORDERED * d1.abs().max(d2.abs());
        return Some(Extrapolated {
            value: fine,
            error,
            relative_error: rel(error, fine),
            order: None,
            monotone: false,
            asymptotic: false,
        });
    }
    let order = (d1 / d2).ln() / ratio.ln();
    let p = order.clamp(ORDER_RANGE.0, ORDER_RANGE.1);
    let scale = ratio.powf(p) - 1.0;
    let value = fine + d2 / scale;
    let error = SAFETY_ORDERED * d2.abs() / scale;
    Some(Extrapolated {
        value,
        error,
        relative_error: rel(error, value),
        order: Some(order),
        monotone: true,
        asymptotic: (ORDER_RANGE.0..=ORDER_RANGE.1).contains(&order),
    })
}

impl Study {
    /// Whether three levels or more give the depth within `target` (relative error).
    fn meets(&self, target: Option<f64>) -> bool {
        let e = self.extrapolated.get("penetration_depth_m");
        match (target, e) {
            (Some(t), Some(e)) => self.levels.len() >= 3 && e.relative_error <= t,
            _ => false,
        }
    }

    /// A warning when the finest level's cone is under [`RESOLVED_CONE_SPACINGS`] spacings:
    /// the depths then come from levels whose pool tip is narrower than a particle.
    pub fn narrow_cone_warning(&self) -> Option<String> {
        use crate::case::{cone_under_resolved, RESOLVED_CONE_SPACINGS};
        let finest = self.levels.last()?;
        let r = finest.cone_radius_spacings?;
        cone_under_resolved(r).then(|| {
            format!(
                "the beam's spot radius is {r:.2} spacings at the finest level (under \
                 {RESOLVED_CONE_SPACINGS}): the pool's tip is narrower than a particle and the \
                 depth converges slowly (order 0.71 on the narrow-cone plates); a finest level \
                 of dx <= {:.3e} m brings the radius to {RESOLVED_CONE_SPACINGS} spacings",
                finest.dx_m * r / RESOLVED_CONE_SPACINGS
            )
        })
    }

    fn analyse(&mut self) {
        self.extrapolated.clear();
        for key in ANSWERS {
            let values: Option<Vec<f64>> = self
                .levels
                .iter()
                .map(|l| l.answers.get(key).copied())
                .collect();
            if let Some(e) = values.and_then(|v| extrapolate(&v, self.ratio)) {
                self.extrapolated.insert(key.to_owned(), e);
            }
        }
    }

    /// The table printed at the end: every level's answers, then the extrapolation.
    pub fn table(&self) -> String {
        let keys: Vec<&str> = ANSWERS
            .iter()
            .copied()
            .filter(|k| self.levels.iter().any(|l| l.answers.contains_key(*k)))
            .collect();
        let mut s = format!("{:>10} {:>10} {:>10}", "dx (mm)", "particles", "wall (s)");
        for k in &keys {
            s += &format!(" {:>22}", k);
        }
        s += "\n";
        for l in &self.levels {
            s += &format!(
                "{:>10.4} {:>10} {:>10.1}",
                l.dx_m * 1e3,
                l.particles,
                l.wall_time_s
            );
            for k in &keys {
                s += &format!(" {:>22.6e}", l.answers.get(*k).copied().unwrap_or(f64::NAN));
            }
            s += "\n";
        }
        for (name, f) in [
            (
                "dx -> 0",
                &(|e: &Extrapolated| e.value) as &dyn Fn(&Extrapolated) -> f64,
            ),
            ("error", &|e: &Extrapolated| e.error),
            ("rel. error", &|e: &Extrapolated| e.relative_error),
            ("order", &|e: &Extrapolated| e.order.unwrap_or(f64::NAN)),
        ] {
            s += &format!("{:>32}", name);
            for k in &keys {
                match self.extrapolated.get(*k) {
                    Some(e) => s += &format!(" {:>22.6e}", f(e)),
                    None => s += &format!(" {:>22}", "-"),
                }
            }
            s += "\n";
        }
        s
    }

    fn write(&self, out: &Path) -> Result<()> {
        let json = out.join("converge.json");
        let mut value = serde_json::to_value(self).map_err(|e| Error::Other(e.to_string()))?;
        if let Some(w) = self.narrow_cone_warning() {
            value["narrow_cone_warning"] = w.into();
        }
        let text = serde_json::to_string_pretty(&value).map_err(|e| Error::Other(e.to_string()))?;
        crate::output::write_atomic(&json, text.as_bytes())?;
        let mut csv = String::from("level,dx_m,particles,wall_time_s");
        for k in ANSWERS {
            csv += &format!(",{k}");
        }
        csv += "\n";
        for (i, l) in self.levels.iter().enumerate() {
            csv += &format!("{i},{:e},{},{:.3}", l.dx_m, l.particles, l.wall_time_s);
            for k in ANSWERS {
                csv += &l
                    .answers
                    .get(k)
                    .map_or(",".to_owned(), |v| format!(",{v:.6e}"));
            }
            csv += "\n";
        }
        crate::output::write_atomic(&out.join("converge.csv"), csv.as_bytes())?;
        if self.levels.len() >= 2 {
            self.plot(&out.join("converge.png"))?;
        }
        self.page(out)
    }
}

pub struct Options {
    pub levels: usize,
    pub ratio: f64,
    pub target_error: Option<f64>,
    /// KEY=VALUE overrides for every level
    pub sets: Vec<String>,
    /// run only the K-th of N parts of the levels
    pub shard: Option<(usize, usize)>,
}

/// The spacings of the levels: dx, dx / R, dx / R^2, ...
pub fn spacings(dx: f64, ratio: f64, levels: usize) -> Vec<f64> {
    (0..levels).map(|k| dx / ratio.powi(k as i32)).collect()
}

/// `spot_radius`: the beam's, times numerics.dx over the spacing under the beam (m).
fn level_of(p: &Point, spot_radius: Option<f64>) -> Level {
    let w = &p.weld;
    let mut answers = BTreeMap::new();
    answers.insert("penetration_depth_m".into(), w.penetration_depth_m);
    answers.insert("width_m".into(), w.width_m);
    answers.insert("fusion_area_m2".into(), w.fusion_area_m2);
    if let Some(g) = w.gap_bridged_fraction {
        answers.insert("gap_bridged_fraction".into(), g);
    }
    answers.insert("evaporated_mass_kg".into(), w.evaporated_mass_kg);
    answers.insert("peak_temperature_K".into(), p.peak_temperature);
    if let Some(b) = &w.bead {
        answers.insert("top_underfill_m".into(), b.top_underfill_m);
        answers.insert("bead_top_width_m".into(), b.top_width_m);
    }
    Level {
        dx_m: p.values[0],
        particles: p.particles,
        wall_time_s: p.wall_s,
        answers,
        cone_radius_spacings: spot_radius.map(|r| r / p.values[0]),
    }
}

/// Runs the study (or its shard) and writes converge.json, .csv and .png under `out`.
pub fn converge(
    gpu: &Gpu,
    case_path: &str,
    opts: &Options,
    out: &Path,
    progress: &dyn Fn(&str),
) -> Result<Study> {
    opts.check()?;
    let text = super::case_text(case_path, &opts.sets)?;
    let base = crate::case::from_str(&text, case_path)?;
    std::fs::create_dir_all(out).map_err(|e| Error::Io {
        path: out.display().to_string(),
        source: e,
    })?;
    let dxs = spacings(base.dx(), opts.ratio, opts.levels);
    // Fail on a level that cannot be built before running any.
    for &dx in &dxs {
        crate::case::from_str(&keys::set(&text, "numerics.dx", dx)?, case_path)?;
    }
    let (k, n) = opts.shard.unwrap_or((1, 1));
    let case_hash = format!("{:016x}", crate::sim::checkpoint::fnv1a(text.as_bytes()));
    let before = finished_levels(out, &case_hash, opts.ratio);
    let mut study = Study {
        case: case_path.to_owned(),
        case_hash,
        ratio: opts.ratio,
        failed: Vec::new(),
        levels: Vec::new(),
        extrapolated: BTreeMap::new(),
        recommended_dx_m: None,
        target_error: opts.target_error,
    };
    let key = ["numerics.dx".to_owned()];
    for (i, &dx) in dxs.iter().enumerate().filter(|(i, _)| i % n == k - 1) {
        let tag = format!("level {}/{} (dx = {:.4} mm", i + 1, dxs.len(), dx * 1e3);
        if let Some(l) = before.iter().find(|l| (l.dx_m / dx - 1.0).abs() < 1e-9) {
            progress(&format!("{tag}): finished before, kept"));
            study.levels.push(l.clone());
            study.analyse();
            study.write(out)?;
            continue;
        }
        let dir = out.join("levels").join(format!("level_{i}"));
        let p = match run_point(gpu, &text, case_path, &key, &[dx], &dir) {
            Ok(p) => p,
            // Recorded; the other levels go on and the analysis takes those that ran.
            Err(e) => {
                progress(&format!("{tag}): failed (exit {}): {e}", e.exit_code()));
                study.failed.push(FailedLevel::of(dx, &e));
                study.write(out)?;
                continue;
            }
        };
        progress(&format!(
            "{tag}, {} particles): penetration {:.3} mm in {:.1} s",
            p.particles,
            p.weld.penetration_depth_m * 1e3,
            p.wall_s
        ));
        // The radius in the spacings under the beam: refined bodies along the joint halve them.
        let spacings_per_dx = base.dx() / base.beam_dx();
        study.levels.push(level_of(
            &p,
            base.beam().map(|b| b.spot_radius * spacings_per_dx),
        ));
        study.analyse();
        study.write(out)?;
        // With a target error (and not a shard), stop at the first level that meets it.
        if opts.shard.is_none() && study.meets(opts.target_error) {
            study.recommended_dx_m = Some(dx);
            study.write(out)?;
            break;
        }
    }
    Ok(study)
}

impl Options {
    fn check(&self) -> Result<()> {
        if self.levels < 2 {
            return Err(Error::invalid("--levels", "give at least 2 levels"));
        }
        if !(self.ratio > 1.0 && self.ratio.is_finite()) {
            return Err(Error::invalid(
                "--ratio",
                format!("must be > 1, got {}", self.ratio),
            ));
        }
        Ok(())
    }
}

impl FailedLevel {
    fn of(dx: f64, e: &Error) -> FailedLevel {
        FailedLevel {
            dx_m: dx,
            exit_status: e.exit_code(),
            error: e.to_string(),
        }
    }
}

/// The levels a run of the same study (same case text, same ratio) left in `out`.
fn finished_levels(out: &Path, case_hash: &str, ratio: f64) -> Vec<Level> {
    std::fs::read_to_string(out.join("converge.json"))
        .ok()
        .and_then(|t| serde_json::from_str::<Part>(&t).ok())
        .filter(|p| p.case_hash == case_hash && p.ratio == ratio)
        .map(|p| p.levels)
        .unwrap_or_default()
}

/// What `merge` reads of a shard's converge.json.
#[derive(Deserialize)]
struct Part {
    case: String,
    #[serde(default)]
    case_hash: String,
    ratio: f64,
    levels: Vec<Level>,
}

/// Joins the levels of a sharded study (their converge.json files) and analyses them.
pub fn merge(dirs: &[String], out: &Path) -> Result<Study> {
    let mut study: Option<Study> = None;
    for d in dirs {
        let path = PathBuf::from(d).join("converge.json");
        let text = std::fs::read_to_string(&path).map_err(|e| Error::Io {
            path: path.display().to_string(),
            source: e,
        })?;
        let part: Part = serde_json::from_str(&text)
            .map_err(|e| Error::Other(format!("{}: {e}", path.display())))?;
        let s = study.get_or_insert_with(|| Study {
            case: part.case,
            case_hash: part.case_hash,
            failed: Vec::new(),
            ratio: part.ratio,
            levels: Vec::new(),
            extrapolated: BTreeMap::new(),
            recommended_dx_m: None,
            target_error: None,
        });
        s.levels.extend(part.levels);
    }
    let mut s = study.ok_or_else(|| Error::invalid("--merge", "give the shards' directories"))?;
    s.levels.sort_by(|a, b| b.dx_m.total_cmp(&a.dx_m));
    s.levels
        .dedup_by(|a, b| (a.dx_m / b.dx_m - 1.0).abs() < 1e-9);
    s.analyse();
    std::fs::create_dir_all(out).map_err(|e| Error::Io {
        path: out.display().to_string(),
        source: e,
    })?;
    s.write(out)?;
    Ok(s)
}

#[cfg(test)]
mod tests {
    #[test]
    fn second_order_answers_extrapolate_exactly() {
        // a(dx) = 2 + 3 dx^2 at dx = 1, 1/2, 1/4.
        let v = [5.0, 2.75, 2.1875];
        let e = super::extrapolate(&v, 2.0).unwrap();
        assert!((e.order.unwrap() - 2.0).abs() < 1e-12);
        assert!((e.value - 2.0).abs() < 1e-12);
        assert!(e.monotone && e.asymptotic);
        // Changes that grow as dx shrinks: monotone, but not converging.
        let e = super::extrapolate(&[1.0, 1.1, 1.3], 2.0).unwrap();
        assert!(e.monotone && !e.asymptotic && e.order.unwrap() < 0.0);
        // Oscillating answers give no order and a conservative error.
        let e = super::extrapolate(&[1.0, 1.2, 1.1], 2.0).unwrap();
        assert!(e.order.is_none() && !e.monotone && !e.asymptotic && (e.error - 0.6).abs() < 1e-12);
    }
}
