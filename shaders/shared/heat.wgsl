// The heat solver's parameters and body boxes. Importing this file binds the heat
// parameters at group 0 binding 22 and the body boxes at 23.
#import cone
#import flags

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

// The mass of a particle's lattice cell inside the cone of the heat step of length dt that the
// clock's `time` belongs to (kg): m |cell and cone| / |cell|, its share of the beam whether it is
// present or has evaporated; 0 in a body held at a fixed temperature.
fn cone_cell_mass(p: vec4<f32>, inf: u32, time: f32, dt: f32) -> f32 {
    if (has(inf, FIXED)) {
        return 0.0;
    }
    let xc = beam_axis_at(step_start(time, dt), dt);
    let cell = bodies[body_of(inf)].spacing;
    return p.w * cone_share(p.xyz, cell, xc) / (cell.x * cell.y * cell.z);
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

// The time scheme's weights (beta, gamma) for the step dt after one of dt_prev (0: none, or no
// usable history: SimState.dt_history):
//   H^{n+1} - H^n = deposit + beta dt C(T^{n+1}) + gamma c_prev,
// C the conduction rate and c_prev the last step's conducted change (dh_prev.x). Backward
// Euler is (1, 0); variable-step BDF2, with w = dt / dt_prev, ((1 + w) / (1 + 2w), w^2 / (1 + 2w))
// (its first step, without a history, is backward Euler). The conductances carry beta dt.
fn time_weights(dt: f32, dt_prev: f32) -> vec2<f32> {
    if (heat.bdf2 == 0u || dt_prev <= 0.0) {
        return vec2<f32>(1.0, 0.0);
    }
    let w = dt / dt_prev;
    return vec2<f32>((1.0 + w) / (1.0 + 2.0 * w), w * w / (1.0 + 2.0 * w));
}
