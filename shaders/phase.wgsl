// Sets which particles move with the flow from their enthalpies (at the start of a run).
#import index
#import params
#import flow
#import particle_entry

@group(0) @binding(1) var<storage, read> enthalpy: array<vec2<f32>>;
@group(0) @binding(2) var<storage, read_write> info: array<u32>;

fn per_particle(i: u32) {
    let inf = info[i];
    if (is_mobile(materials[material_of(inf)], enthalpy[i].x, inf)) {
        info[i] = inf | MOBILE;
    } else {
        info[i] = inf & ~MOBILE;
    }
}
