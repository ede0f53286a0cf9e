// Thermal state of every particle from its enthalpy: temperature, dH/dT (the linearisation's
// heat capacity), conductivity and liquid fraction. Fixed particles are at their body's
// temperature. pair_state[i] repeats (T, chi) with the flags, for the conductances' gather
// (pair_state.wgsl).
#import index
#import params
#import flags
#import material
#import heat
#import particle_entry
#import pair_state

@group(0) @binding(1) var<storage, read> enthalpy: array<vec2<f32>>;
@group(0) @binding(2) var<storage, read> info: array<u32>;
@group(0) @binding(3) var<storage, read_write> thermal: array<vec4<f32>>;
@group(0) @binding(4) var<storage, read_write> pair_state: array<vec2<f32>>;

fn per_particle(i: u32) {
    let inf = info[i];
    let m = materials[material_of(inf)];
    let h = enthalpy[i].x;
    if (has(inf, FIXED)) {
        let tb = bodies[body_of(inf)].fixed_temperature;
        let chi = conductivity_at(m, tb);
        thermal[i] = vec4<f32>(tb, 1.0, chi, 0.0);
        pair_state[i] = pair_state_of(inf, tb, chi);
        return;
    }
    let t = temperature_of(m, h);
    let chi = conductivity_of(m, h);
    thermal[i] = vec4<f32>(t, capacity_of(m, h), chi, liquid_fraction(m, h));
    pair_state[i] = pair_state_of(inf, t, chi);
}
