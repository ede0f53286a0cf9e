// One workgroup folds a heat step's partials into the clock and energy ledger.
// MODE 0 (before the solve): the beam. The cone's mass decides where the power goes; with no
//   particle in the cone the beam's energy is booked as transmitted.
// MODE 1 (after the last pass): energy exchanged with fixed-temperature bodies.
// MODE 2 (after the step): evaporated energy and mass, the peak temperature; the clock
//   advances if heat owns it.
// MODE 3 (before a step that follows flow steps): the step covers the flow time since the last.
#import params
#import fold
#import kahan
#import heat

override MODE: u32 = 0u;

@group(0) @binding(1) var<storage, read> partials: array<vec4<f32>>;
@group(0) @binding(2) var<storage, read_write> sim: SimState;

@compute @workgroup_size(RWG)
fn main(@builtin(local_invocation_id) lid: vec3<u32>) {
    let s = fold(lid.x, partial_count(params.counts.x));
    if (lid.x != 0u) {
        return;
    }
    if (MODE == 3u) {
        if (lid.x == 0u) {
            sim.dt_heat = sim.heat_elapsed;
            sim.heat_elapsed = 0.0;
        }
        return;
    }
    let dt = sim.dt_heat;
    let t0 = step_start(sim.time, dt);
    if (MODE == 0u) {
        let power = heat.beam.z * beam_on_fraction(t0, dt);
        sim.beam_x = beam_axis_at(t0, dt);
        if (s.x > 0.0) {
            sim.beam_mass = s.x;
            sim.beam_power = power;
            sim.absorbed = kahan_add(sim.absorbed, power * dt);
        } else {
            sim.beam_mass = 0.0;
            sim.beam_power = 0.0;
            sim.transmitted = kahan_add(sim.transmitted, power * dt);
        }
    } else if (MODE == 1u) {
        sim.boundary = kahan_add(sim.boundary, s.x);
    } else {
        sim.evaporated = kahan_add(sim.evaporated, s.x);
        sim.evaporated_mass = kahan_add(sim.evaporated_mass, s.y);
        sim.max_temperature = s.w;
        sim.peak_temperature = max(sim.peak_temperature, s.w);
        if (heat.options.z == 1u) {
            let tc = kahan_add(vec2<f32>(sim.time, sim.time_c), dt);
            sim.time = tc.x;
            sim.time_c = tc.y;
            sim.step = sim.step + 1u;
        }
    }
}
