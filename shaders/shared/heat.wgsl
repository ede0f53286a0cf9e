// Structures of the heat solver (Rust: heat::gpu_types). Importing this file binds the heat
// parameters at group 0 binding 22 and the body boxes at 23.
#import cone

struct HeatParams {
    // the beam axis at t = 0 and the surface the cone hangs from (m, relative to the domain's
    // minimum corner); absorption depth L (m)
    beam_start: vec3<f32>,
    beam_depth: f32,
    // travel speed (m/s), spot radius R (m), absorbed power eta P (W), 1 with a beam
    beam_speed: f32,
    beam_radius: f32,
    beam_power: f32,
    beam_on: u32,
    // the beam is off once its axis passes this x (m), or after this time (s)
    beam_stop_x: f32,
    beam_stop_time: f32,
    // relative residual tolerance squared of the linear solve; its iteration cap
    tolerance2: f32,
    max_iterations: u32,
    // vapour mode (0 remove, 1 gas); 1 if the heat step advances the clock; beam.void (0 share,
    // 1 transmit)
    vapour_gas: u32,
    owns_clock: u32,
    void_transmits: u32,
    _pad: u32,
}

// A body's box; min.w holds its fixed temperature (K), or a negative value if it has none.
// spacing.xyz: the body's lattice spacing (m), the size of each of its particles' cells.
struct BodyBox {
    min: vec4<f32>,
    max: vec4<f32>,
    spacing: vec4<f32>,
}

// Simulation clock and energy ledger, on the GPU so no step needs a readback. Ledger entries
// are Kahan pairs (sum, compensation).
struct SimState {
    time: f32,
    time_c: f32,
    dt_heat: f32,
    dt_flow: f32,
    heat_elapsed: f32,
    step: u32,
    halt: u32,
    // mass of the particles in the beam cone this heat step (kg)
    beam_mass: f32,
    // power into the cone this heat step (W), averaged over the step
    beam_power: f32,
    // beam axis x at the middle of the step's beam-on time (m, domain-relative)
    beam_x: f32,
    // highest temperature of any present particle: over the run, and after the last step (K)
    peak_temperature: f32,
    max_temperature: f32,
    absorbed: vec2<f32>,
    transmitted: vec2<f32>,
    boundary: vec2<f32>,
    evaporated: vec2<f32>,
    evaporated_mass: vec2<f32>,
    // the flow step the stability criteria allowed last, before any cut to land on a target (s)
    dt_allowed: f32,
    // particles evaporated (removed) so far
    removed: u32,
    // flow: the clock stops at this time (s), flow steps taken, kinetic energy of the moving
    // particles (J) and their number, after the last flow step
    target_time: f32,
    flow_steps: u32,
    kinetic: f32,
    mobile: f32,
    // the last heat step's estimated time error: the backward-Euler local error against the
    // step's own enthalpy change (heat_error.wgsl), 0 when not known yet; that step's length (s)
    time_error: f32,
    dt_heat_prev: f32,
}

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
