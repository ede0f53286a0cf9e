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
    /// |absorbed + boundary - enthalpy_change - evaporated| / the largest of those terms
    pub balance_rel_error: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct HeatSummary {
    pub solver: String,
    /// linear-solver iterations over the whole run
    pub iterations_total: u64,
    /// most iterations one step took (all its nonlinear passes)
    pub iterations_max: u32,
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
    /// GPU time per kernel (s), where the adapter has timestamp queries
    #[serde(skip_serializing_if = "Option::is_none")]
    pub kernel_seconds: Option<std::collections::BTreeMap<String, f64>>,
}
