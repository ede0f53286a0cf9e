// Thermal state of every particle from its enthalpy: temperature, dH/dT (the linearisation's
// heat capacity: the tangent, or at a step's first pass the secant, FIRST below), conductivity
// and liquid fraction. Fixed particles are at their body's temperature. At the first pass
// pair_state[i] repeats (T, chi) with the flags, for the conductances' gather (pair_state.wgsl);
// a later pass keeps the conductances and does not read it.
#import index
#import params
#import flags
#import material
#import heat
#import particle_entry
#import pair_state
#import heat_guess

// The step's first pass: the capacity is the secant of H(T) over the change the last steps
// predict (heat_guess.wgsl), not the tangent at the step's start, so that a particle about to
// cross a latent plateau is linearised across it and the pass lands near T(H).
override FIRST: bool = false;

@group(0) @binding(1) var<storage, read> enthalpy: array<vec2<f32>>;
@group(0) @binding(2) var<storage, read> info: array<u32>;
@group(0) @binding(3) var<storage, read_write> thermal: array<vec4<f32>>;
@group(0) @binding(4) var<storage, read_write> pair_state: array<vec2<f32>>;
@group(0) @binding(5) var<storage, read> pos: array<vec4<f32>>;
@group(0) @binding(6) var<storage, read> sim: SimState;
@group(0) @binding(7) var<storage, read> beam_share: array<f32>;
@group(0) @binding(8) var<storage, read> dh_prev: array<vec2<f32>>;

fn per_particle(i: u32) {
    let inf = info[i];
    let m = materials[material_of(inf)];
    let h = enthalpy[i].x;
    if (has(inf, FIXED)) {
        let tb = bodies[body_of(inf)].fixed_temperature;
        let chi = conductivity_at(m, tb);
        thermal[i] = vec4<f32>(tb, 1.0, chi, 0.0);
        if (FIRST) {
            pair_state[i] = pair_state_of(inf, tb, chi);
        }
        return;
    }
    let t = temperature_of(m, h);
    let chi = conductivity_of(m, h);
    var c = capacity_of(m, h);
    if (FIRST) {
        if (!has(inf, REMOVED)) {
            let dh = enthalpy_guess(i);
            let dt = temperature_of(m, h + dh) - t;
            if (abs(dt) > 1e-3) {
                c = dh / dt;
            }
        }
        pair_state[i] = pair_state_of(inf, t, chi);
    }
    thermal[i] = vec4<f32>(t, c, chi, liquid_fraction(m, h));
}
