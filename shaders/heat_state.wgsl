// Thermal state of every particle from its enthalpy: temperature, dH/dT (the linearisation's
// heat capacity), conductivity and liquid fraction. Fixed particles are at their body's
// temperature.
#import index
#import params
#import flags
#import material
#import heat
#import particle_entry

@group(0) @binding(1) var<storage, read> enthalpy: array<vec2<f32>>;
@group(0) @binding(2) var<storage, read> info: array<u32>;
@group(0) @binding(3) var<storage, read_write> thermal: array<vec4<f32>>;

fn per_particle(i: u32) {
    let inf = info[i];
    let m = materials[material_of(inf)];
    let h = enthalpy[i].x;
    if (has(inf, FIXED)) {
        let tb = bodies[body_of(inf)].fixed_temperature;
        thermal[i] = vec4<f32>(tb, 1.0, conductivity_at(m, tb), 0.0);
        return;
    }
    thermal[i] = vec4<f32>(temperature_of(m, h), capacity_of(m, h), conductivity_of(m, h),
                           liquid_fraction(m, h));
}
