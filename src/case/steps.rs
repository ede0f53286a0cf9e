//! The time steps a case asks for, from its keys alone: the heat step and what limits it, the
//! flow's sound speed and step at rest (`estimate` re-exports them with the memory estimate).

use super::Case;

/// Standard gravity (m/s^2), along -z.
pub const GRAVITY: f64 = 9.81;

/// What sets the heat step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HeatStepLimit {
    /// `numerics.heat_dt`
    Fixed,
    /// the beam's axis moves `beam_step_fraction` of the spot radius per step
    Beam,
    Output,
    End,
    /// `diffusion_number` dx^2 / largest diffusivity
    Diffusion,
}

/// The heat step (s): a fixed `numerics.heat_dt`, else the smaller of the diffusion limit
/// (`diffusion_number` dx^2 / largest diffusivity) and the beam limit (the axis moves
/// `beam_step_fraction` of the spot radius per step), capped at the output interval.
pub fn heat_dt(case: &Case) -> f64 {
    heat_dt_and_limit(case).0
}

/// The heat step and the limit that sets it (the first of beam, output, end, diffusion at the
/// step).
pub fn heat_dt_and_limit(case: &Case) -> (f64, HeatStepLimit) {
    let n = &case.spec.numerics;
    if let Some(dt) = n.heat_dt {
        return (dt, HeatStepLimit::Fixed);
    }
    let alpha = case
        .materials
        .iter()
        .map(|m| m.max_diffusivity())
        .fold(0.0, f64::max);
    let diffusion = n.diffusion_number * n.dx * n.dx / alpha.max(1e-30);
    let beam = case
        .beam()
        .filter(|b| b.speed > 0.0)
        .map_or(f64::INFINITY, |b| {
            n.beam_step_fraction * b.spot_radius / b.speed
        });
    let limits = [
        (beam, HeatStepLimit::Beam),
        (case.output_interval(), HeatStepLimit::Output),
        (n.end_time, HeatStepLimit::End),
        (diffusion, HeatStepLimit::Diffusion),
    ];
    let dt = limits.iter().map(|l| l.0).fold(f64::INFINITY, f64::min);
    let by = limits
        .iter()
        .find(|l| l.0 <= dt * (1.0 + 1e-9))
        .map_or(HeatStepLimit::Diffusion, |l| l.1);
    (dt, by)
}

/// The fastest flow expected (m/s): `flow.expected_velocity`, else free fall over the height
/// of the liquid (or of the domain), at least 1 m/s.
pub fn expected_velocity(case: &Case) -> f64 {
    if let Some(v) = case.spec.flow.expected_velocity {
        return v;
    }
    let height = case.domain_length()[2];
    (2.0 * GRAVITY * height).sqrt().max(1.0)
}

/// Artificial sound speed c0 (m/s): `flow.sound_speed`, else 10 x the expected velocity.
pub fn sound_speed(case: &Case) -> f64 {
    case.spec
        .flow
        .sound_speed
        .unwrap_or_else(|| 10.0 * expected_velocity(case))
}

/// The flow step at rest (s): Courant K h / c0.
pub fn flow_dt(case: &Case) -> f64 {
    case.spec.numerics.courant * case.h / sound_speed(case)
}
