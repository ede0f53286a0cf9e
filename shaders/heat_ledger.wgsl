// One workgroup folds a heat step's partials into the clock and energy ledger.
// Modes (Rust: shared_constants::Ledger):
// LEDGER_BEAM_IN (before the solve): the beam. The particles' shares of the cone (beam_share.wgsl)
//   decide where the power goes; with no metal in the cone the beam's energy is booked as
//   transmitted.
// LEDGER_BOUNDARY (after the last pass): energy exchanged with fixed-temperature bodies.
// LEDGER_AFTER_STEP: evaporated energy and mass, the peak temperature; the clock
//   advances if heat owns it.
// LEDGER_FLOW_TIME (before a step that follows flow steps): the step covers the flow time since the last.
// LEDGER_TIME_ERROR (after the last pass): the step's estimated time error from heat_error.wgsl's partials.
#import params
#import fold
#import kahan
#import heat

override MODE: u32 = 0u;

@group(0) @binding(1) var<storage, read> partials: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read_write> sim: SimState;

@compute @workgroup_size(RWG)
fn main(@builtin(local_invocation_id) lid: vec3<u32>) {
    let s = fold(lid.x, partial_count(params.particles));
    if (lid.x != 0u) {
        return;
    }
    if (MODE == LEDGER_FLOW_TIME) {
        sim.dt_heat = sim.heat_elapsed;
        sim.heat_elapsed = 0.0;
        return;
    }
    if (MODE == LEDGER_TIME_ERROR) {
        sim.time_error = 0.0;
        if (sim.dt_heat_prev > 0.0 && s.y > 0.0) {
            sim.time_error = sqrt(s.x / s.y);
        }
        return;
    }
    let dt = sim.dt_heat;
    let t0 = step_start(sim.time, dt);
    if (MODE == LEDGER_BEAM_IN) {
        let power = heat.beam_power * beam_on_fraction(t0, dt);
        sim.beam_x = beam_axis_at(t0, dt);
        // The share of the cone's metal that has evaporated lets its part of the power through
        // with beam.void = "transmit"; with "share" the metal left in the cone takes it all.
        var absorbed = 0.0;
        if (s.x > 0.0) {
            absorbed = 1.0;
            if (heat.void_transmits == 1u) {
                absorbed = s.x / (s.x + s.y);
            }
        }
        sim.beam_mass = s.x;
        sim.beam_power = power * absorbed;
        sim.absorbed = kahan_add(sim.absorbed, power * absorbed * dt);
        sim.transmitted = kahan_add(sim.transmitted, power * (1.0 - absorbed) * dt);
    } else if (MODE == LEDGER_BOUNDARY) {
        // with BDF2 also the share of the last step's exchange the history carries (y)
        sim.boundary = kahan_add(sim.boundary, s.x + s.y);
    } else { // LEDGER_AFTER_STEP
        sim.evaporated = kahan_add(sim.evaporated, s.x);
        sim.evaporated_mass = kahan_add(sim.evaporated_mass, s.y);
        sim.removed = sim.removed + u32(round(s.z));
        sim.dt_heat_prev2 = sim.dt_heat_prev;
        sim.dt_heat_prev = dt;
        sim.dt_history = dt;
        if (s.z > 0.0) {
            sim.dt_history = 0.0;
        }
        sim.max_temperature = s.w;
        sim.peak_temperature = max(sim.peak_temperature, s.w);
        if (heat.owns_clock == 1u) {
            let tc = kahan_add(vec2<f32>(sim.time, sim.time_c), dt);
            sim.time = tc.x;
            sim.time_c = tc.y;
            sim.step = sim.step + 1u;
        }
    }
}
