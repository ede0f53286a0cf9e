//! The `[flow]` table of a case file: the melt flow's model, integrator and numerics (part of
//! `spec`, which re-exports it).

use super::validate::Checker;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum DensityMethod {
    /// d rho/dt = sum_j m_j (u_i - u_j) . grad W_ij
    Continuity,
    /// rho_i = sum_j m_j W_ij
    Summation,
}

/// How a flow step advances the particles.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Integrator {
    /// the seed's predictor-corrector (Heun): rates at the step's start, an Euler predictor,
    /// rates at the predicted state, the trapezoidal corrector; two force evaluations a step
    Heun,
    /// velocity Verlet: positions to the step's end from the start's rates, one force
    /// evaluation there (with the velocity predicted by Euler), velocities by the trapezoidal
    /// rule; the rates carry to the next step, so one force evaluation a step
    Verlet,
}

/// Which melt physics the flow runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum FlowModel {
    /// the seed paper as printed: artificial viscosity alpha = 1, beta = 2, no laminar
    /// viscosity, no surface tension
    Seed,
    /// a physical melt: the materials' `liquid_viscosity` (Morris et al. 1997) and
    /// `surface_tension` (continuum surface force), artificial viscosity only as much as
    /// stability needs (alpha = 0.05, beta = 0)
    Metal,
}

/// Melt-flow numerics (used when `physics.flow`).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Flow {
    /// "seed" (the paper as printed) or "metal" (laminar viscosity and surface tension)
    #[serde(default = "default_model")]
    pub model: FlowModel,
    #[serde(default = "default_density")]
    pub density: DensityMethod,
    /// "heun" (the seed's predictor-corrector, two force evaluations a step) or "verlet" (one)
    #[serde(default = "default_integrator")]
    pub integrator: Integrator,
    /// fastest flow expected (m/s); the artificial sound speed is 10 times it
    #[serde(default)]
    pub expected_velocity: Option<f64>,
    /// artificial sound speed (m/s); overrides `expected_velocity`
    #[serde(default)]
    pub sound_speed: Option<f64>,
    /// the vapour's sound speed at boiling (m/s) with `physics.vapour = "gas"`: its gas
    /// constant is capped at vapour_sound_speed^2 / (gamma T_b); default the liquid's `sound_speed`
    #[serde(default)]
    pub vapour_sound_speed: Option<f64>,
    /// neighbour-list skin as a fraction of h
    #[serde(default = "default_skin")]
    pub skin: f64,
    /// a heat step after at most this many flow steps (1: heat follows every flow step); the
    /// heat step limits of [numerics] apply as well
    #[serde(default)]
    pub heat_every: Option<u32>,
    /// Monaghan's artificial viscosity (seed eq. 3): the linear coefficient alpha; default 1
    /// under model "seed", 0.05 under "metal"
    #[serde(default)]
    pub alpha: Option<f64>,
    /// its quadratic coefficient beta; default 2 under "seed", 0 under "metal"
    #[serde(default)]
    pub beta: Option<f64>,
    /// eps of mu_ij = h u.r / (r^2 + eps^2 h^2), which keeps it finite at r = 0
    #[serde(default = "default_eps")]
    pub eps: f64,
}

fn default_model() -> FlowModel {
    FlowModel::Seed
}

fn default_integrator() -> Integrator {
    Integrator::Heun
}

impl Flow {
    /// The artificial viscosity's alpha: as given, else the model's.
    pub fn alpha(&self) -> f64 {
        self.alpha.unwrap_or(match self.model {
            FlowModel::Seed => 1.0,
            FlowModel::Metal => 0.05,
        })
    }
    /// Its beta: as given, else the model's.
    pub fn beta(&self) -> f64 {
        self.beta.unwrap_or(match self.model {
            FlowModel::Seed => 2.0,
            FlowModel::Metal => 0.0,
        })
    }
    /// Whether the laminar viscous term and surface tension run.
    pub fn physical_melt(&self) -> bool {
        self.model == FlowModel::Metal
    }

    /// The ranges of the keys above (each error names its key; `case::validate` gathers them).
    pub(super) fn check(&self, c: &mut Checker) {
        c.non_negative("flow.alpha", self.alpha());
        c.non_negative("flow.beta", self.beta());
        c.positive("flow.eps", self.eps);
        if let Some(v) = self.expected_velocity {
            c.positive("flow.expected_velocity", v);
        }
        if let Some(v) = self.sound_speed {
            c.positive("flow.sound_speed", v);
        }
        if let Some(v) = self.vapour_sound_speed {
            c.positive("flow.vapour_sound_speed", v);
        }
        c.non_negative("flow.skin", self.skin);
        if self.heat_every == Some(0) {
            c.fail("flow.heat_every", "must be >= 1, got 0");
        }
    }
}

fn default_eps() -> f64 {
    0.1
}

fn default_density() -> DensityMethod {
    DensityMethod::Continuity
}
fn default_skin() -> f64 {
    0.25
}

impl Default for Flow {
    fn default() -> Self {
        Flow {
            model: default_model(),
            density: default_density(),
            integrator: default_integrator(),
            expected_velocity: None,
            sound_speed: None,
            vapour_sound_speed: None,
            skin: default_skin(),
            heat_every: None,
            alpha: None,
            beta: None,
            eps: default_eps(),
        }
    }
}
