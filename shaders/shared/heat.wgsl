// The heat solver's parameters and body boxes. Importing this file binds the heat
// parameters at group 0 binding 22 and the body boxes at 23.
#import cone

// structs HeatParams, BodyBox (src/heat/gpu_types.rs) and SimState (src/state/clock.rs):
// declared in Rust, emitted by the composer.

@group(0) @binding(22) var<uniform> heat: HeatParams;
@group(0) @binding(23) var<storage, read> bodies: array<BodyBox>;

// Fraction of the step [t, t + dt] during which the beam is on.
fn beam_on_fraction(t: f32, dt: f32) -> f32 {
    if (heat.beam_on == 0u || dt <= 0.0) {
        return 0.0;
    }
    var t_off = heat.beam_stop_time;
    if (heat.beam_speed > 0.0) {
        t_off = min(t_off, (heat.beam_stop_x - heat.beam_start.x) / heat.beam_speed);
    }
    return clamp((t_off - t) / dt, 0.0, 1.0);
}

// The volume a particle's lattice cell (centre p, edges `cell`) shares with the cone whose
// axis passes through (xc, beam_origin.y) (m^3).
fn cone_share(p: vec3<f32>, cell: vec3<f32>, xc: f32) -> f32 {
    let axis = vec3<f32>(xc, heat.beam_start.y, heat.beam_start.z);
    let c = p - axis;
    return cone_box_volume(heat.beam_radius, heat.beam_depth, c - 0.5 * cell, c + 0.5 * cell);
}

// Start of the time interval a heat step covers: the step advances the clock itself (heat
// only) or catches up with flow steps that already did.
fn step_start(time: f32, dt: f32) -> f32 {
    if (heat.owns_clock == 1u) {
        return time;
    }
    return time - dt;
}

// Beam axis x for the step starting at t: the middle of the part of the step the beam is on.
fn beam_axis_at(t: f32, dt: f32) -> f32 {
    let f = beam_on_fraction(t, dt);
    return heat.beam_start.x + heat.beam_speed * (t + 0.5 * f * dt);
}
