//! Rust twin of shaders/shared/flow.wgsl's FlowParams, with its layout test.

use crate::case::{spec::DensityMethod, spec::Vapour, Case};
use crate::estimate;
use bytemuck::{Pod, Zeroable};

#[repr(C)]
#[derive(Clone, Copy, Debug, Default, Pod, Zeroable)]
pub struct FlowParams {
    pub sound: [f32; 4],
    pub gravity: [f32; 4],
    pub viscosity: [f32; 4],
    pub options: [f32; 4],
    pub relax: [f32; 4],
    pub counts: [u32; 4],
}

/// Tait exponent of the liquid.
pub const TAIT_GAMMA: f64 = 7.0;
/// Ratio of specific heats of a monatomic vapour.
pub const GAS_GAMMA: f64 = 5.0 / 3.0;

/// Range r0 of the Lennard-Jones force, in particle spacings. The wall pressure carries the
/// liquid; the LJ force only guards against penetration. At a full spacing (Monaghan's r0) it
/// kicks liquid that freezes beside liquid at the 0.7-0.9 dx a melt's particles keep: a
/// freezing drop threw particles out at 7 m/s.
pub const LJ_RANGE: f64 = 0.5;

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
    FlowParams {
        sound: [
            c0 as f32,
            case.spec.numerics.courant as f32,
            lennard_jones_strength(case) as f32,
            (LJ_RANGE * case.dx()) as f32,
        ],
        gravity: [
            0.0,
            0.0,
            g as f32,
            case.spec.physics.ambient_pressure as f32,
        ],
        viscosity: [
            case.spec.flow.alpha as f32,
            case.spec.flow.beta as f32,
            case.spec.flow.eps as f32,
            (0.5 * skin).powi(2) as f32,
        ],
        options: [
            (case.spec.flow.density == DensityMethod::Summation) as u32 as f32,
            (case.spec.physics.vapour == Vapour::Gas) as u32 as f32,
            TAIT_GAMMA as f32,
            GAS_GAMMA as f32,
        ],
        relax: [relax_time(case) as f32, 0.0, 0.0, 0.0],
        counts: [0; 4],
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn layout_matches_wgsl() {
        crate::assert_wgsl_layout!(
            super::FlowParams,
            "flow_forces",
            "FlowParams",
            [sound, gravity, viscosity, options, relax, counts]
        );
    }
}
