//! The case file as written: TOML, parsed by serde, unknown keys refused. Units are SI and stated
//! on every field; `cases/README.md` documents the same keys.

use super::material::Row;
pub use super::spec_beam::{Beam, BeamVoid};
pub use super::spec_flow::{DensityMethod, Flow, FlowModel, Integrator};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CaseFile {
    /// free text shown in reports
    #[serde(default)]
    pub title: Option<String>,
    pub domain: Domain,
    #[serde(default)]
    pub materials: BTreeMap<String, MaterialSpec>,
    #[serde(rename = "body")]
    pub bodies: Vec<BodySpec>,
    #[serde(default)]
    pub beam: Option<Beam>,
    #[serde(default)]
    pub physics: Physics,
    pub numerics: Numerics,
    #[serde(default)]
    pub flow: Flow,
    #[serde(default)]
    pub output: Output,
    #[serde(default, rename = "probe")]
    pub probes: Vec<Probe>,
    #[serde(default)]
    pub weld: WeldAnalysis,
}

/// How the weld answers are measured.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WeldAnalysis {
    /// plate thickness for the 3/4 criterion (m); default: the body under the beam's start
    #[serde(default)]
    pub thickness: Option<f64>,
    /// x of the cross-section for the fused area (m); default: the middle of the beam's path
    #[serde(default)]
    pub section_x: Option<f64>,
    /// peak temperature (K) from which the macrosection shows the heat-affected zone
    #[serde(default = "default_haz_temperature")]
    pub haz_temperature: f64,
    /// how the fusion field is read between particles for the answers
    #[serde(default)]
    pub reading: Reading,
}

/// How the weld answers read the fusion field between particles (weld/fusion.rs): the
/// kernel-weighted mean of the neighbours (`shepard`, the default), or, more than a spacing
/// inside the material, the weighted least-squares quadratic through them, each particle's
/// value taken as its cell's mean (`quadratic`: exact for a quadratic field, where the mean
/// smooths a peak by its kernel's width).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Reading {
    #[default]
    Shepard,
    Quadratic,
}

impl Reading {
    /// The key's value as a case writes it.
    pub fn name(self) -> &'static str {
        match self {
            Reading::Shepard => "shepard",
            Reading::Quadratic => "quadratic",
        }
    }
}

fn default_haz_temperature() -> f64 {
    1000.0
}

impl Default for WeldAnalysis {
    fn default() -> WeldAnalysis {
        WeldAnalysis {
            thickness: None,
            section_x: None,
            haz_temperature: default_haz_temperature(),
            reading: Reading::default(),
        }
    }
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Domain {
    /// minimum corner (m)
    pub min: [f64; 3],
    /// maximum corner (m)
    pub max: [f64; 3],
    /// periodic axes: any of "x", "y", "z"
    #[serde(default)]
    pub periodic: Vec<String>,
    /// 3, or 2: a plane in x and z, one layer of particles thick in y (the domain's y extent)
    #[serde(default = "three")]
    pub dimensions: u32,
}

fn three() -> u32 {
    3
}

/// A material. With `base`, every other key is optional and overrides the base's value.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MaterialSpec {
    /// a built-in material to start from ("iron")
    pub base: Option<String>,
    /// kg/m^3
    pub solid_density: Option<f64>,
    /// rows { T (K), cp (J/(kg K)), conductivity (W/(m K)) }, strictly increasing in T
    pub solid: Option<Vec<Row>>,
    /// J/(kg K)
    pub liquid_cp: Option<f64>,
    /// W/(m K)
    pub liquid_conductivity: Option<f64>,
    /// density at the melting point (kg/m^3)
    pub liquid_density: Option<f64>,
    /// A (kg/(m^3 K)): rho_liquid(T) = liquid_density - A (T - T_m)
    pub liquid_density_slope: Option<f64>,
    /// K
    pub melting_temperature: Option<f64>,
    /// J/kg
    pub latent_heat_fusion: Option<f64>,
    /// K
    pub boiling_temperature: Option<f64>,
    /// J/kg
    pub latent_heat_vaporisation: Option<f64>,
    /// J/(kg K)
    pub gas_cp: Option<f64>,
    /// W/(m K)
    pub gas_conductivity: Option<f64>,
    /// kg/mol
    pub molar_mass: Option<f64>,
    /// dynamic viscosity of the liquid (Pa s); the laminar viscous term of `[flow] model =
    /// "metal"`
    pub liquid_viscosity: Option<f64>,
    /// surface tension of the liquid at the melting point (N/m), for `[flow] model = "metal"`
    pub surface_tension: Option<f64>,
    /// d sigma / dT (N/(m K)): the surface tension's temperature slope; default 0 (it scales
    /// the capillary force with temperature; the tangential Marangoni force is not modelled)
    pub surface_tension_slope: Option<f64>,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodySpec {
    #[serde(default)]
    pub name: Option<String>,
    /// minimum corner (m)
    pub min: [f64; 3],
    /// maximum corner (m)
    pub max: [f64; 3],
    pub material: String,
    /// K
    pub initial_temperature: f64,
    /// K; the body's particles are held at this temperature (a Dirichlet boundary)
    #[serde(default)]
    pub fixed_temperature: Option<f64>,
    /// never moves or melts, whatever its temperature (tank walls)
    #[serde(default)]
    pub rigid: bool,
    /// initial velocity of a liquid body (m/s)
    #[serde(default)]
    pub velocity: Option<[f64; 3]>,
    /// "box" (the default) or "ellipsoid": the ellipsoid inscribed in the box (a drop)
    #[serde(default)]
    pub shape: Shape,
    /// levels of refinement: the body's spacing is numerics.dx / 2^refine, and its particles'
    /// smoothing length shrinks with it (0 to MAX_REFINE; conduction-only cases)
    #[serde(default)]
    pub refine: u32,
}

/// Most levels a body may be refined by (`refine`): a particle's level is three bits of its
/// info word.
pub const MAX_REFINE: u32 = 3;

/// A body's shape within its box.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Shape {
    #[default]
    Box,
    Ellipsoid,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Vapour {
    /// evaporated particles leave; their mass and energy are booked
    Remove,
    /// evaporated particles stay as ideal-gas SPH particles
    Gas,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Physics {
    #[serde(default = "yes")]
    pub conduction: bool,
    #[serde(default)]
    pub flow: bool,
    /// g = 9.81 m/s^2 along -z; default on when flow is
    #[serde(default)]
    pub gravity: Option<bool>,
    #[serde(default = "remove")]
    pub vapour: Vapour,
    /// ambient (chamber) pressure p0 (Pa); the seed's chamber is pumped to 1 Pa
    #[serde(default = "default_p0")]
    pub ambient_pressure: f64,
}

fn default_p0() -> f64 {
    1.0
}

fn yes() -> bool {
    true
}
fn remove() -> Vapour {
    Vapour::Remove
}

impl Default for Physics {
    fn default() -> Self {
        Physics {
            conduction: true,
            flow: false,
            gravity: None,
            vapour: Vapour::Remove,
            ambient_pressure: default_p0(),
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum HeatSolver {
    /// Jacobi-preconditioned conjugate gradients
    Cg,
    /// Jacobi iteration
    Jacobi,
}

/// How a heat step advances in time.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TimeScheme {
    /// backward Euler: first order, every step on its own
    #[default]
    BackwardEuler,
    /// the two-step backward differentiation formula (variable step): second order, the last
    /// step's conducted change carried into the next
    Bdf2,
}

impl TimeScheme {
    /// The order in time: the local error estimate grows like dt^order relative to the
    /// step's change.
    pub fn order(self) -> u32 {
        match self {
            TimeScheme::BackwardEuler => 1,
            TimeScheme::Bdf2 => 2,
        }
    }
    /// The case file's word for it (summary.json too).
    pub fn key(self) -> &'static str {
        match self {
            TimeScheme::BackwardEuler => "backward_euler",
            TimeScheme::Bdf2 => "bdf2",
        }
    }
    /// Its name in text for people.
    pub fn label(self) -> &'static str {
        match self {
            TimeScheme::BackwardEuler => "backward Euler",
            TimeScheme::Bdf2 => "BDF2",
        }
    }
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Numerics {
    /// particle spacing (m)
    pub dx: f64,
    /// smoothing length over spacing, in [1, 2.5]
    #[serde(default = "default_h_over_dx")]
    pub h_over_dx: f64,
    /// Courant number K of the flow step
    #[serde(default = "default_courant")]
    pub courant: f64,
    /// simulated time (s)
    pub end_time: f64,
    #[serde(default = "default_solver")]
    pub heat_solver: HeatSolver,
    /// relative residual at which the linear heat solve stops
    #[serde(default = "default_tolerance")]
    pub tolerance: f64,
    /// iteration cap of one linear heat solve
    #[serde(default = "default_max_iterations")]
    pub max_iterations: u32,
    /// a fixed heat step (s); default: chosen by `time_error`, at most the limits of
    /// `diffusion_number` and `beam_step_fraction`
    #[serde(default)]
    pub heat_dt: Option<f64>,
    /// the relative error a heat step may add (its estimated local time error against the
    /// enthalpy change it makes); the heat step follows it unless `heat_dt` fixes the step
    #[serde(default = "default_time_error")]
    pub time_error: f64,
    /// the heat step's time scheme: "backward_euler" (default) or "bdf2"
    #[serde(default = "default_time_scheme")]
    pub time_scheme: TimeScheme,
    /// heat step limit as a multiple of dx^2 / (largest diffusivity)
    #[serde(default = "default_diffusion_number")]
    pub diffusion_number: f64,
    /// heat step limit: the beam moves at most this fraction of its spot radius per step
    #[serde(default = "default_beam_step_fraction")]
    pub beam_step_fraction: f64,
    /// nonlinear (Picard) passes per heat step, at most
    #[serde(default = "default_passes")]
    pub nonlinear_passes: u32,
    /// passes stop once T(H) and the solved temperature agree to this (K)
    #[serde(default = "default_pass_tolerance")]
    pub pass_tolerance: f64,
}

fn default_h_over_dx() -> f64 {
    1.3
}
fn default_courant() -> f64 {
    0.25
}
fn default_solver() -> HeatSolver {
    HeatSolver::Cg
}
fn default_tolerance() -> f64 {
    1e-6
}
fn default_max_iterations() -> u32 {
    500
}
fn default_diffusion_number() -> f64 {
    2.0
}
fn default_beam_step_fraction() -> f64 {
    0.25
}
fn default_time_scheme() -> TimeScheme {
    TimeScheme::default()
}
fn default_time_error() -> f64 {
    0.01
}
fn default_pass_tolerance() -> f64 {
    0.01
}
fn default_passes() -> u32 {
    4
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Output {
    /// simulated time between outputs (s); default: end_time / 10
    #[serde(default)]
    pub interval: Option<f64>,
    /// simulated time between rows of series.csv (s); default: interval / 10
    #[serde(default)]
    pub series_interval: Option<f64>,
    /// PNG slices of temperature and phase
    #[serde(default = "yes")]
    pub slices: bool,
    /// VTK particle files (.vtu)
    #[serde(default)]
    pub vtk: bool,
    /// width of the PNG slices (pixels)
    #[serde(default = "default_width")]
    pub image_width: u32,
    /// simulated time between checkpoints (s); default: the output interval
    #[serde(default)]
    pub checkpoint_interval: Option<f64>,
    /// wall time between checkpoints (minutes); 0: only by simulated time
    #[serde(default = "default_checkpoint_wall")]
    pub checkpoint_wall_minutes: f64,
}

fn default_checkpoint_wall() -> f64 {
    10.0
}

fn default_width() -> u32 {
    800
}

impl Default for Output {
    fn default() -> Self {
        Output {
            interval: None,
            series_interval: None,
            slices: true,
            vtk: false,
            image_width: default_width(),
            checkpoint_interval: None,
            checkpoint_wall_minutes: default_checkpoint_wall(),
        }
    }
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Probe {
    pub name: String,
    /// (m)
    pub position: [f64; 3],
}

#[cfg(test)]
mod tests {
    use super::TimeScheme;

    #[test]
    fn a_time_schemes_key_is_its_case_file_word() {
        for s in [TimeScheme::BackwardEuler, TimeScheme::Bdf2] {
            assert_eq!(serde_json::to_value(s).unwrap(), s.key());
        }
        assert_eq!(TimeScheme::default(), TimeScheme::BackwardEuler);
    }
}
