// Sets which particles move with the flow from their enthalpies (at the start of a run).
#import index
#import params
#import flow

@group(0) @binding(1) var<storage, read> enthalpy: array<vec2<f32>>;
@group(0) @binding(2) var<storage, read_write> info: array<u32>;

@compute @workgroup_size(WG)
fn main(@builtin(global_invocation_id) gid: vec3<u32>, @builtin(num_workgroups) nwg: vec3<u32>) {
    let i = thread_index(gid, nwg);
    if (i >= params.particles) {
        return;
    }
    let inf = info[i];
    if (is_mobile(materials[material_of(inf)], enthalpy[i].x, inf)) {
        info[i] = inf | MOBILE;
    } else {
        info[i] = inf & ~MOBILE;
    }
}
