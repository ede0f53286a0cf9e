//! The last rule of a valid case: it must be able to give an answer in a sensible time. The
//! step counts come from the same estimates `check` prints; a case past the limits is refused
//! with what it would take and the key that makes it so.

use super::steps;
use super::validate::{Case, Checker};

/// Most heat steps a case may need: at ~1 ms a step on the fastest GPU, about three hours.
pub const MAX_HEAT_STEPS: f64 = 1e7;
/// Most flow steps a case may need.
pub const MAX_FLOW_STEPS: f64 = 1e8;
/// Most particle-steps (particles x steps): at 1e9 a second, more than a day.
pub const MAX_PARTICLE_STEPS: f64 = 1e14;

pub(super) fn check_cost(c: &mut Checker, case: &Case) {
    let n = &case.spec.numerics;
    let particles = case.particles() as f64;
    let mut steps = 0.0f64;
    if case.spec.physics.conduction {
        let (dt, limit) = steps::heat_dt_and_limit(case);
        let heat = (n.end_time / dt).ceil();
        steps = heat;
        if heat > MAX_HEAT_STEPS {
            let key = heat_step_key(case, limit);
            c.fail(
                key,
                format!(
                    "gives a heat step of {dt:.3e} s: {heat:.3e} steps to numerics.end_time = {} s, \
                     more than the {MAX_HEAT_STEPS:e} a run may take",
                    n.end_time
                ),
            );
        }
    }
    if case.spec.physics.flow {
        let dt = steps::flow_dt(case);
        let flow = (n.end_time / dt).ceil();
        steps = steps.max(flow);
        if flow > MAX_FLOW_STEPS {
            let key = if case.spec.flow.sound_speed.is_some() {
                "flow.sound_speed"
            } else {
                "numerics.dx"
            };
            c.fail(
                key,
                format!(
                    "gives a flow step of {dt:.3e} s (sound speed {:.3e} m/s): {flow:.3e} steps \
                     to numerics.end_time = {} s, more than the {MAX_FLOW_STEPS:e} a run may take",
                    steps::sound_speed(case),
                    n.end_time
                ),
            );
        }
    }
    let work = particles * steps;
    if work > MAX_PARTICLE_STEPS && steps <= MAX_HEAT_STEPS.max(MAX_FLOW_STEPS) {
        c.fail(
            "numerics.dx",
            format!(
                "{particles:.3e} particles x {steps:.3e} steps = {work:.3e} particle-steps, more \
                 than the {MAX_PARTICLE_STEPS:e} a run may take (days on the fastest GPU)"
            ),
        );
    }
}

/// The key that sets a heat step limited by `limit`.
fn heat_step_key(case: &Case, limit: steps::HeatStepLimit) -> &'static str {
    use steps::HeatStepLimit::*;
    match limit {
        Fixed => "numerics.heat_dt",
        // The axis moves beam_step_fraction of the spot radius per step.
        Beam if case.beam().is_some_and(|b| b.speed > 1.0) => "beam.speed",
        Beam => "beam.spot_radius",
        Output => "output.interval",
        End => "numerics.end_time",
        Diffusion => "numerics.dx",
    }
}
