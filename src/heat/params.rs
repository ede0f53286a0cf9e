//! The heat solver's uniform parameters and body boxes, built from the case.

use super::gpu_types::{BodyBox, HeatParams};
use crate::case::{spec::BeamVoid, spec::TimeScheme, spec::Vapour, Case};

/// The heat parameters of a case (positions relative to the domain minimum).
pub fn heat_params(case: &Case, owns_clock: bool) -> HeatParams {
    let o = case.domain_min;
    let n = &case.spec.numerics;
    let mut p = HeatParams {
        tolerance2: (n.tolerance * n.tolerance) as f32,
        max_iterations: n.max_iterations,
        vapour_gas: (case.spec.physics.vapour == Vapour::Gas) as u32,
        owns_clock: owns_clock as u32,
        void_transmits: case.beam().is_some_and(|b| b.void == BeamVoid::Transmit) as u32,
        bdf2: (n.time_scheme == TimeScheme::Bdf2) as u32,
        beam_stop_x: f32::MAX,
        beam_stop_time: f32::MAX,
        ..Default::default()
    };
    if let Some(b) = case.beam() {
        let surface = b.surface_z.unwrap_or_else(|| case.top());
        p.beam_start = [
            (b.start[0] - o[0]) as f32,
            (b.start[1] - o[1]) as f32,
            (surface - o[2]) as f32,
        ];
        p.beam_depth = b.depth as f32;
        p.beam_speed = b.speed as f32;
        p.beam_radius = b.spot_radius as f32;
        p.beam_power = (b.power * b.efficiency) as f32;
        p.beam_on = 1;
        if let Some(x) = b.stop_x {
            p.beam_stop_x = (x - o[0]) as f32;
        }
        if let Some(t) = b.stop_time {
            p.beam_stop_time = t as f32;
        }
    }
    p
}

/// Body boxes relative to the domain minimum.
pub fn body_boxes(case: &Case) -> Vec<BodyBox> {
    let o = case.domain_min;
    case.bodies
        .iter()
        .map(|b| {
            let rel = |v: [f64; 3]| [0, 1, 2].map(|a| (v[a] - o[a]) as f32);
            BodyBox {
                min: rel(b.min),
                fixed_temperature: b.fixed_temperature.unwrap_or(-1.0) as f32,
                max: rel(b.max),
                _pad0: 0.0,
                spacing: b.spacing.map(|s| s as f32),
                _pad1: 0.0,
            }
        })
        .collect()
}
