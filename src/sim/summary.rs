//! `summary.json`: what a run reports. Key names carry their units.

use super::probes::ProbeSeries;
use serde::Serialize;

#[derive(Debug, Clone, Serialize)]
pub struct EnergySummary {
    /// beam energy absorbed by particles in the cone (J)
    #[serde(rename = "absorbed_J")]
    pub absorbed: f64,
    /// beam energy that found no particle in the cone (J)
    #[serde(rename = "transmitted_J")]
    pub transmitted: f64,
    /// change of the enthalpy of the particles still present (J)
    #[serde(rename = "enthalpy_change_J")]
    pub enthalpy_change: f64,
    /// energy that fixed-temperature bodies gave the rest (J; negative: they took it)
    #[serde(rename = "boundary_J")]
    pub boundary: f64,
    /// per body, in case order (J)
    #[serde(rename = "boundary_by_body_J")]
    pub boundary_by_body: Vec<f64>,
    /// enthalpy carried off by evaporated particles (J)
    #[serde(rename = "evaporated_J")]
    pub evaporated: f64,
    #[serde(rename = "evaporated_mass_kg")]
    pub evaporated_mass: f64,
    /// enthalpy carried out of the domain by the flow (spatter, melt running out) (J)
    #[serde(rename = "outflow_J")]
    pub outflow: f64,
    #[serde(rename = "outflow_mass_kg")]
    pub outflow_mass: f64,
    /// |absorbed + boundary - enthalpy_change - evaporated - outflow| / the largest of those
    /// terms
    pub balance_rel_error: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct HeatSummary {
    pub solver: String,
    /// linear-solver iterations over the whole run
    pub iterations_total: u64,
    /// most iterations one step took (all its nonlinear passes)
    pub iterations_max: u32,
    /// nonlinear passes over the whole run (one linear solve each)
    pub passes_total: u64,
    /// heat steps taken
    pub steps: u64,
    /// mean heat step (s)
    #[serde(rename = "dt_s")]
    pub dt: f64,
    /// the time error: its tolerance, the steps' estimates and the range of steps
    pub time_error: crate::heat::step_control::TimeErrorSummary,
}

#[derive(Debug, Clone, Serialize)]
pub struct FlowSummary {
    /// artificial sound speed c0 (m/s)
    #[serde(rename = "sound_speed_m_s")]
    pub sound_speed: f64,
    /// the artificial viscosity's alpha that ran (`flow.alpha`, else the model's)
    pub alpha: f64,
    /// the last flow step (s)
    #[serde(rename = "dt_s")]
    pub dt: f64,
    /// the flow step at rest, K h / c0 (s)
    #[serde(rename = "dt_at_rest_s")]
    pub dt_at_rest: f64,
    /// mean flow step over the run (s)
    #[serde(rename = "dt_mean_s")]
    pub dt_mean: f64,
    pub steps: u64,
    pub neighbour_rebuilds: u64,
    /// "continuity" or "summation"
    pub density: String,
    /// heat steps taken (each covering several flow steps)
    pub heat_steps: u64,
    /// the largest speed of a moving particle at the start of any flow step (m/s), and the end
    /// of the batch of flow steps where it was (s)
    #[serde(rename = "peak_speed_m_s")]
    pub peak_speed: f64,
    #[serde(rename = "peak_speed_time_s")]
    pub peak_speed_time: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    /// false while the run goes on (summary.json is written at every output), true at its end
    pub complete: bool,
    /// what stopped the run early (a fault, a signal)
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
    pub case: String,
    pub title: Option<String>,
    pub adapter: String,
    pub particles: u32,
    pub steps: u64,
    #[serde(rename = "sim_time_s")]
    pub sim_time: f64,
    #[serde(rename = "wall_time_s")]
    pub wall_time: f64,
    pub particle_steps_per_second: f64,
    #[serde(rename = "peak_temperature_K")]
    pub peak_temperature: f64,
    pub fused_particles: u64,
    /// the weld answers, when there is a beam
    #[serde(skip_serializing_if = "Option::is_none")]
    pub weld: Option<crate::weld::WeldAnswers>,
    pub energy: EnergySummary,
    pub heat: HeatSummary,
    /// present when the melt flows
    #[serde(skip_serializing_if = "Option::is_none")]
    pub flow: Option<FlowSummary>,
    pub probes: Vec<ProbeSeries>,
    /// what went wrong without stopping the run
    pub warnings: super::fault::Warnings,
    /// the beam's spot radius in particle spacings, when there is a beam
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cone_radius_spacings: Option<f64>,
    /// when that radius is too few spacings to resolve the penetration depth: why and what to do
    #[serde(skip_serializing_if = "Option::is_none")]
    pub narrow_cone_warning: Option<String>,
    /// what the beam does where the cone's metal has boiled off (beam.void), when there is a
    /// beam
    #[serde(skip_serializing_if = "Option::is_none")]
    pub beam_void: Option<crate::case::spec::BeamVoid>,
    /// how the answers read the fusion field between particles (weld.reading), when there is
    /// a beam
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub weld_reading: Option<crate::case::spec::Reading>,
    /// GPU time per kernel (s), where the adapter has timestamp queries
    #[serde(skip_serializing_if = "Option::is_none")]
    pub kernel_seconds: Option<std::collections::BTreeMap<String, f64>>,
}

/// The weld's answers in the report: depth and width, the bead, the gap, evaporation, what
/// the beam does where the cone's metal boiled off (`void`) and, when it is not the default,
/// how the answers read the fusion field (`reading`).
fn weld_lines(
    w: &crate::weld::WeldAnswers,
    void: Option<crate::case::spec::BeamVoid>,
    reading: Option<crate::case::spec::Reading>,
) -> String {
    let mut r = String::new();
    r += &format!(
        "weld: penetration {:.3} mm of {:.3} mm ({}), width {:.3} mm, fused area {:.3} mm^2 at x = {:.2} mm{}\n",
        w.penetration_depth_m * 1e3,
        w.thickness_m * 1e3,
        if w.achieved { "achieved: >= 3/4 of the thickness" } else { "not achieved: < 3/4 of the thickness" },
        w.width_m * 1e3,
        w.fusion_area_m2 * 1e6,
        w.section_x_m * 1e3,
        match reading {
            Some(crate::case::spec::Reading::Quadratic) => " (weld.reading = \"quadratic\")",
            _ => "",
        }
    );
    if let Some(b) = &w.bead {
        r += &bead_line(b);
    }
    if let Some(g) = w.gap_bridged_fraction {
        r += &format!(
            "gap: {:.0}% of the gap plane in the fused zone behind the beam is filled; ahead of the beam it is {}\n",
            g * 100.0,
            match w.gap_open_ahead {
                Some(true) => "open",
                Some(false) => "not open",
                None => "not measured (the beam is at the end of the gap)",
            }
        );
    }
    r += &format!(
        "evaporated: {:.3e} kg, a layer of {:.4} mm; transmitted {:.3e} J{}\n",
        w.evaporated_mass_kg,
        w.evaporated_depth_m * 1e3,
        w.transmitted_j,
        void.map_or(String::new(), |v| format!(
            " (beam.void = \"{}\")",
            v.name()
        ))
    );
    r
}

/// The bead's shape in one line: top underfill or reinforcement, top width, root.
fn bead_line(b: &crate::weld::bead::Bead) -> String {
    format!(
        "bead (x = {:.2} to {:.2} mm): top {}, top width {:.3} mm, root {}\n",
        b.from_x_m * 1e3,
        b.to_x_m * 1e3,
        if b.top_underfill_m >= b.top_reinforcement_m.max(0.0) {
            format!(
                "underfill {:.3} mm (its highest point {:+.3} mm)",
                b.top_underfill_m * 1e3,
                b.top_reinforcement_m * 1e3
            )
        } else {
            format!(
                "reinforcement {:.3} mm (its lowest point {:+.3} mm)",
                b.top_reinforcement_m * 1e3,
                -b.top_underfill_m * 1e3
            )
        },
        b.top_width_m * 1e3,
        b.root_sag_m
            .map_or("not fused through".to_owned(), |s| if s >= 0.0 {
                format!("sag {:.3} mm below the bottom face", s * 1e3)
            } else {
                format!("{:.3} mm above the bottom face", -s * 1e3)
            })
    )
}

/// The short report printed at the end of a run.
pub fn report(s: &Summary, out: &std::path::Path) -> String {
    let e = &s.energy;
    let mut r = String::new();
    r += &format!("case: {}\n", s.case);
    r += &format!("adapter: {}\n", s.adapter);
    if let Some(w) = &s.weld {
        r += &weld_lines(w, s.beam_void, s.weld_reading);
    }
    if let Some(w) = &s.narrow_cone_warning {
        r += &format!("warning: {w}\n");
    }
    if s.energy.outflow_mass > 0.0 {
        r += &format!(
            "outflow: {:.3e} kg left the domain with the flow, carrying {:.3e} J\n",
            s.energy.outflow_mass, s.energy.outflow
        );
    }
    r += &format!(
        "particles {}, steps {}, simulated {:.4} s in {:.1} s wall ({:.3e} particle-steps/s)\n",
        s.particles, s.steps, s.sim_time, s.wall_time, s.particle_steps_per_second
    );
    r += &format!("peak temperature: {:.0} K\n", s.peak_temperature);
    r += &format!(
        "energy: absorbed {:.4e} J, stored {:.4e} J, boundary {:.4e} J, evaporated {:.4e} J, \
         transmitted {:.4e} J; balance error {:.2e}\n",
        e.absorbed, e.enthalpy_change, e.boundary, e.evaporated, e.transmitted, e.balance_rel_error
    );
    r += &format!(
        "heat solver ({}): {} iterations in all, at most {} in a step; {} nonlinear passes\n",
        s.heat.solver, s.heat.iterations_total, s.heat.iterations_max, s.heat.passes_total
    );
    let te = &s.heat.time_error;
    r += &format!(
        "heat steps ({}): {} of {:.3e} to {:.3e} s; time error per step {:.2e} mean, {:.2e} at most{}\n",
        te.scheme,
        s.heat.steps,
        te.dt_min_s,
        te.dt_max_s,
        te.mean,
        te.max,
        te.target.map_or(" (fixed step)".to_owned(), |t| format!(
            " (tolerance {t:.0e})"
        ))
    );
    if let Some(f) = &s.flow {
        r += &format!(
            "melt flow: sound speed {:.3} m/s, artificial viscosity alpha {:.3}, flow step {:.3e} s (at rest {:.3e} s, mean {:.3e} s), \
             {} flow steps, {} heat steps, {} list rebuilds, density by {}; peak speed {:.3} m/s \
             (at about t = {:.4} s)\n",
            f.sound_speed, f.alpha, f.dt, f.dt_at_rest, f.dt_mean, f.steps, f.heat_steps, f.neighbour_rebuilds, f.density,
            f.peak_speed, f.peak_speed_time
        );
    }
    r += &format!("outputs in {}\n", out.display());
    r
}
