//! A run's `report.html`: the case, the answers (with the time-step error the run estimated;
//! the spacing's error comes from `ebweld converge`), the pictures and the time series.

use super::summary::{report, Summary};
use crate::error::Result;
use crate::output::report::Report;
use std::path::Path;

/// The pictures a run writes, in the order the page shows them, with captions.
const PICTURES: [(&str, &str); 7] = [
    (
        "side.png",
        "side view on the joint plane: temperature, melting isotherm, fusion line",
    ),
    ("top.png", "the top surface seen from above: temperature"),
    (
        "height.png",
        "height of the top surface against the original top",
    ),
    ("cross.png", "cross-section at the beam: temperature"),
    ("macro.png", "macrosection at the weld's section"),
    ("phase.png", "phases on the joint plane"),
    ("series.png", "time series"),
];

/// Writes `dir`/report.html for the run summarised in `s`.
pub fn write(dir: &Path, s: &Summary) -> Result<()> {
    let title = s.title.clone().unwrap_or_else(|| s.case.clone());
    let mut r = Report::new(&format!("ebweld: {title}"));
    r.paragraph(&format!(
        "Case {}, {} particles on {}; {} s simulated in {:.1} s wall. {}",
        s.case,
        s.particles,
        s.adapter,
        s.sim_time,
        s.wall_time,
        match (&s.error, s.complete) {
            (Some(e), _) => format!("The run stopped: {e}"),
            (None, true) => "The run is complete.".to_owned(),
            (None, false) =>
                "The run is still going (this page is rewritten at its end).".to_owned(),
        }
    ));
    if let Some(w) = &s.weld {
        r.heading("Weld answers");
        let mm = |v: f64| format!("{:.3} mm", v * 1e3);
        let mut rows = vec![vec!["answer".to_owned(), "value".to_owned()]];
        rows.push(vec!["penetration depth".into(), mm(w.penetration_depth_m)]);
        rows.push(vec!["thickness (3/4 criterion)".into(), mm(w.thickness_m)]);
        rows.push(vec![
            "criterion met".into(),
            if w.achieved { "yes" } else { "no" }.into(),
        ]);
        rows.push(vec!["fused width at the top".into(), mm(w.width_m)]);
        rows.push(vec![
            format!("fused area at x = {}", mm(w.section_x_m)),
            format!("{:.3} mm^2", w.fusion_area_m2 * 1e6),
        ]);
        if let Some(b) = &w.bead {
            rows.push(vec!["top underfill".into(), mm(b.top_underfill_m)]);
            rows.push(vec!["top reinforcement".into(), mm(b.top_reinforcement_m)]);
            rows.push(vec!["bead top width".into(), mm(b.top_width_m)]);
            rows.push(vec![
                "root sag below the bottom face".into(),
                b.root_sag_m.map_or("not fused through".into(), mm),
            ]);
        }
        if let Some(g) = w.gap_bridged_fraction {
            rows.push(vec![
                "gap bridged behind the beam".into(),
                format!("{:.1}%", g * 100.0),
            ]);
        }
        rows.push(vec![
            "evaporated mass".into(),
            format!("{:.3e} kg", w.evaporated_mass_kg),
        ]);
        r.table(&rows);
    }
    r.heading("Estimated errors");
    let te = &s.heat.time_error;
    r.table(&[
        vec!["source".into(), "estimate".into()],
        vec![
            "heat time step (relative temperature error a step adds)".into(),
            format!(
                "{:.2e} mean, {:.2e} at most{}",
                te.mean,
                te.max,
                te.target
                    .map_or(" (fixed step)".to_owned(), |t| format!(", target {t:.2e}"))
            ),
        ],
        vec![
            "energy balance (relative)".into(),
            format!("{:.2e}", s.energy.balance_rel_error),
        ],
        vec![
            "particle spacing".into(),
            "not estimated by a single run: ebweld converge CASE --out DIR".into(),
        ],
    ]);
    r.heading("Pictures");
    for (file, caption) in PICTURES {
        r.picture(&dir.join(file), caption)?;
    }
    r.heading("Report");
    r.text_block(&report(s, dir));
    if let Ok(text) = std::fs::read_to_string(&s.case) {
        r.heading("Case file");
        r.text_block(&text);
    }
    r.write(&dir.join("report.html"))
}
