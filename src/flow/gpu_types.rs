//! The flow's uniform block `FlowParams` (declared here once for Rust and WGSL) and the values a
//! case gives it.

use crate::case::{spec::DensityMethod, spec::Vapour, Case, Material};
use crate::estimate;

crate::shared_struct! {
    pub struct FlowParams as "FlowParams" {
        /// artificial sound speed c0 (m/s), Courant number K
        pub sound_speed: f32,
        pub courant: f32,
        /// Lennard-Jones strength D (m^2/s^2) and range r0 (m)
        pub lj_strength: f32,
        pub lj_range: f32,
        /// (m/s^2); ambient pressure p0 (Pa)
        pub gravity: [f32; 3],
        pub ambient_pressure: f32,
        /// the artificial viscosity's alpha, beta, eps
        pub alpha: f32,
        pub beta: f32,
        pub eps: f32,
        /// (skin / 2)^2: the squared displacement after which neighbour lists are rebuilt (m^2)
        pub rebuild_displacement2: f32,
        /// density by summation (1) or continuity (0); vapour as gas (1)
        pub summation: u32,
        pub vapour_gas: u32,
        /// Tait exponent of the liquid; ratio of specific heats of the vapour
        pub tait_gamma: f32,
        pub gas_gamma: f32,
        /// time over which a particle's reference density follows a change of its thermal state
        /// (s): 20 acoustic times h / c0, whatever the heat step
        pub relax_time: f32,
        /// moving particles, solid particles next to them (the lengths of the index lists the flow
        /// kernels run over)
        pub mobile: u32,
        pub walls: u32,
        /// the viscous and capillary step limit (s), 0: none (model "metal": 0.125 h^2 / nu and
        /// 0.25 sqrt(rho h^3 / (2 pi sigma)))
        pub dt_limit: f32,
        /// the vapour's squared sound speed at boiling (m^2/s^2): its gas constant is capped at
        /// vapour_c2 / (gamma T_b)
        pub vapour_c2: f32,
        pub _pad0: u32,
        pub _pad1: u32,
        pub _pad2: u32,
    }
}

pub use crate::estimate::TAIT_GAMMA;
/// Ratio of specific heats of a monatomic vapour.
pub const GAS_GAMMA: f64 = 5.0 / 3.0;

/// Range r0 of the Lennard-Jones force, in particle spacings. The wall pressure carries the
/// liquid; the LJ force only guards against penetration, so it must close the holes of the
/// solid's cubic lattice: a face's centre lies 0.71 dx from its four corners. At 0.5 dx it did
/// not, and a liquid particle wandered through the supports and the floor of the slot case
/// (tests/suite/flow_melt.rs, 1.36 dx deep), where the wall pressure, mirrored from the
/// intruder, neither pushed nor pulled. At 0.8 dx a face's centre stands a barrier of
/// 4 x 0.1 D (2 m/s at D = 5 m^2/s^2), and liquid at rest (1 dx from the wall) does not feel
/// it. A wider range slowed the dam break's front along its floor (5.2% RMS at 0.5 dx, 5.9% at
/// 0.8, 7.0% at 0.9); the seed's r0 of one spacing would act on liquid at rest.
pub const LJ_RANGE: f64 = 0.8;

/// Lennard-Jones strength D (m^2/s^2): of the order of the squared fastest expected flow, as
/// Monaghan (1994) sizes it (he takes 5 g H for a column of height H); we take 5 v^2.
pub fn lennard_jones_strength(case: &Case) -> f64 {
    5.0 * estimate::expected_velocity(case).powi(2)
}

/// Time over which a moving particle's reference density follows its thermal state (s): 20
/// acoustic times h / c0, so what a heat step melts swells without a pressure shock. It must not
/// follow the heat step: tied to it, the melt's expansion (and with it the weld's temperatures,
/// by 4% in the multi-rate study) changed with the step length; this way it converges with h.
pub fn relax_time(case: &Case) -> f64 {
    20.0 * case.h / estimate::sound_speed(case)
}

pub fn flow_params(case: &Case) -> FlowParams {
    let c0 = estimate::sound_speed(case);
    let skin = case.spec.flow.skin * case.h;
    let g = if case.gravity {
        -estimate::GRAVITY
    } else {
        0.0
    };
    let f = &case.spec.flow;
    FlowParams {
        sound_speed: c0 as f32,
        courant: case.spec.numerics.courant as f32,
        lj_strength: lennard_jones_strength(case) as f32,
        lj_range: (LJ_RANGE * case.dx()) as f32,
        gravity: [0.0, 0.0, g as f32],
        ambient_pressure: case.spec.physics.ambient_pressure as f32,
        alpha: f.alpha() as f32,
        beta: f.beta() as f32,
        eps: f.eps as f32,
        rebuild_displacement2: (0.5 * skin).powi(2) as f32,
        summation: (f.density == DensityMethod::Summation) as u32,
        vapour_gas: (case.spec.physics.vapour == Vapour::Gas) as u32,
        tait_gamma: TAIT_GAMMA as f32,
        gas_gamma: GAS_GAMMA as f32,
        relax_time: relax_time(case) as f32,
        mobile: 0,
        walls: 0,
        dt_limit: melt_dt_limit(case).map_or(0.0, |l| l.0 as f32),
        vapour_c2: vapour_sound_speed(case).powi(2) as f32,
        _pad0: 0,
        _pad1: 0,
        _pad2: 0,
    }
}

/// The vapour's sound speed at boiling (m/s) with `vapour = "gas"`: `flow.vapour_sound_speed`,
/// else the liquid's artificial sound speed c0, so that vapour does not shorten the step.
pub fn vapour_sound_speed(case: &Case) -> f64 {
    case.spec
        .flow
        .vapour_sound_speed
        .unwrap_or_else(|| estimate::sound_speed(case))
}

/// The step limit of model "metal" (s) and what sets it: viscous diffusion over a smoothing
/// length, 0.125 h^2 / nu (Morris et al. 1997), or the capillary wave across it,
/// 0.25 sqrt(rho h^3 / (2 pi sigma)) (Brackbill et al. 1992), for the most viscous and most
/// tense of the materials that can flow, at their lightest liquid density. None under "seed".
pub fn melt_dt_limit(case: &Case) -> Option<(f64, &'static str)> {
    if !case.spec.flow.physical_melt() {
        return None;
    }
    let h = case.h;
    let mut best: Option<(f64, &'static str)> = None;
    let mut take = |dt: f64, what: &'static str| {
        if dt.is_finite() && dt > 0.0 && best.is_none_or(|b| dt < b.0) {
            best = Some((dt, what));
        }
    };
    for melt in flowing_melts(case) {
        let (rho, sigma) = (melt.density, melt.surface_tension);
        let mu = melt.material.liquid_viscosity.unwrap_or(0.0);
        if mu > 0.0 {
            take(0.125 * h * h * rho / mu, "viscous");
        }
        if sigma > 0.0 {
            take(
                0.25 * (rho * h.powi(3) / (2.0 * std::f64::consts::PI * sigma)).sqrt(),
                "capillary",
            );
        }
    }
    best
}

/// A material that can flow, with what the melt's limits take of it.
pub struct FlowingMelt<'a> {
    pub material: &'a Material,
    /// its lightest liquid density, at boiling (kg/m^3)
    pub density: f64,
    /// its largest surface tension over the liquid range (N/m)
    pub surface_tension: f64,
}

/// The density swing weakly compressible flow assumes: about 1%.
pub const WEAKLY_COMPRESSIBLE_SWING: f64 = 0.01;

impl FlowingMelt<'_> {
    /// The capillary pressure at the curvature's clamp of the surface force, 2 sigma / h (Pa).
    pub fn capillary_pressure(&self, h: f64) -> f64 {
        2.0 * self.surface_tension / h
    }

    /// The sound speed at which that pressure swings the density by `swing` (m/s):
    /// sqrt(2 sigma / (h rho swing)), rho c0^2 being the equation of state's stiffness near rest.
    pub fn capillary_sound_speed(&self, h: f64, swing: f64) -> f64 {
        (self.capillary_pressure(h) / (swing * self.density)).sqrt()
    }
}

/// The sound speed that keeps every flowing melt's capillary compression within
/// [`WEAKLY_COMPRESSIBLE_SWING`] (what `ebweld check` advises); None without surface tension.
pub fn capillary_sound_speed(case: &Case) -> Option<f64> {
    flowing_melts(case)
        .iter()
        .filter(|m| m.surface_tension > 0.0)
        .map(|m| m.capillary_sound_speed(case.h, WEAKLY_COMPRESSIBLE_SWING))
        .reduce(f64::max)
}

/// The materials of the bodies that are not rigid, each once.
pub fn flowing_melts(case: &Case) -> Vec<FlowingMelt<'_>> {
    let mut used: Vec<usize> = case
        .bodies
        .iter()
        .filter(|b| !b.rigid)
        .map(|b| b.material)
        .collect();
    used.sort_unstable();
    used.dedup();
    used.into_iter()
        .map(|k| {
            let m = &case.materials[k];
            FlowingMelt {
                material: m,
                density: m.reference_density(m.boiling_temperature, 1.0).max(1e-9),
                surface_tension: m
                    .surface_tension_at(m.melting_temperature)
                    .max(m.surface_tension_at(m.boiling_temperature)),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    #[test]
    fn layout_matches_wgsl() {
        crate::gpu::shared_struct::assert_shared_layout::<super::FlowParams>("flow_forces");
    }
}
